# The suites of `lucent bench`: SDL scenes on Lucent and POV-Ray (the sweep
# of sweep.SDL_SWEEP against a converged POV-Ray reference), glTF scenes on
# Lucent's path tracer (samples per pixel against a high-spp Lucent
# reference; no POV-Ray), and the mesh throughput harness (bench_mesh, Lucent
# against bare Embree). Each returns plain rows for report.py.
"""bench_sdl_scene, bench_gltf_scene, bench_mesh."""

import json
import os
import statistics
import subprocess
import sys

import measure
import sweep
from measure import BenchError

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(BENCH_DIR))
CYCLES_DIR = os.path.join(REPO_ROOT, "reference", "cycles")


def _median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def _row(scene, suite, renderer, setting, switches, size, args, runs):
    return {"scene": scene, "suite": suite, "renderer": renderer, "setting": setting.name,
            "method": setting.method, "switches": " ".join(switches),
            "width": size[0], "height": size[1], "threads": args.threads,
            "repeats": len(runs), "time_s": _median([r["wall"] for r in runs]),
            "times_s": [r["wall"] for r in runs],
            "render_s": _median([r["render"] for r in runs]),
            "build_s": _median([r["build"] for r in runs]),
            "peak_rss_mib": max(r["rss_mib"] for r in runs)}


def _print(row):
    psnr = row["psnr_db"] if row["psnr_db"] is not None else float("inf")
    render = f"{row['render_s']:7.3f}" if row["render_s"] is not None else "    n/a"
    print(f"  {row['renderer']:7s} {row['setting']:13s} wall {row['time_s']:7.3f} s  "
          f"render {render} s  relMSE {row['rel_mse']:.3e}  PSNR {psnr:6.2f} dB  "
          f"{row['peak_rss_mib']:6.1f} MiB", flush=True)


# ---- SDL: Lucent against POV-Ray --------------------------------------------
def sdl_reference(args, scene, size):
    """The converged POV-Ray image (cached) and its mean square value."""
    ref_dir = os.path.join(args.out, "ref")
    os.makedirs(ref_dir, exist_ok=True)
    png = os.path.join(ref_dir, f"{scene['name']}_{size[0]}x{size[1]}.png")
    if not os.path.exists(png):
        tmp = png + ".tmp.png"
        cmd = measure.sdl_command("povray", args.lucent, scene, size, args.threads,
                                  sweep.SDL_REFERENCE, tmp)
        run = measure.run_measured(cmd, os.path.dirname(scene["pov"]))
        os.replace(tmp, png)
        print(f"  reference {os.path.basename(png)}: {run['wall']:.2f} s", flush=True)
    return png, measure.mean_square(args.lucent, png, size, ref_dir)


def bench_sdl_scene(args, scene, size, settings):
    ref, ref_ms = sdl_reference(args, scene, size)
    work = os.path.join(args.out, "renders", scene["name"])
    os.makedirs(work, exist_ok=True)
    cwd = os.path.dirname(scene["pov"])
    rows = []
    for s in settings:
        runs = {r: [] for r in s.renderers}
        for _ in range(args.repeats):
            for r in s.renderers:  # interleaved: A B A B ...
                png = os.path.join(work, f"{r}_{s.name}.png")
                stats = os.path.join(work, f"{r}_{s.name}.json") if r == "lucent" else None
                cmd = measure.sdl_command(r, args.lucent, scene, size, args.threads, s.switches,
                                          png, stats)
                runs[r].append(measure.run_measured(cmd, cwd, stats))
        for r in s.renderers:
            row = _row(scene["name"], "pov", r, s, s.switches, size, args, runs[r])
            row.update(measure.error_columns(args.lucent, os.path.join(work, f"{r}_{s.name}.png"),
                                             ref, ref_ms))
            rows.append(row)
            _print(row)
    return rows


# ---- glTF: the path tracer --------------------------------------------------
def gltf_catalogue():
    """{name: scenes.json entry} of reference/cycles, or {} when absent."""
    path = os.path.join(CYCLES_DIR, "scenes.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f)["scenes"]


def _gltf_options(entry):
    if CYCLES_DIR not in sys.path:
        sys.path.insert(0, CYCLES_DIR)
    import check  # noqa: E402  (reference/cycles: the depth limits and environment given to Cycles)
    return check.BOUNCES + check.env_options(entry)


def gltf_command(args, entry, size, spp, seed, out_png, stats_json):
    return ([args.lucent, "render", os.path.join(CYCLES_DIR, entry["file"]), "--integrator",
             "path", "--spp", str(spp), "--width", str(size[0]), "--height", str(size[1]),
             "--threads", str(args.threads), "--seed", str(seed), "--quiet",
             "--stats-json", stats_json, "-o", out_png] + _gltf_options(entry))


REFERENCE_SEED = 1000003  # the reference's samples must not be the sweep's


def gltf_reference(args, name, entry, size):
    ref_dir = os.path.join(args.out, "ref")
    os.makedirs(ref_dir, exist_ok=True)
    png = os.path.join(ref_dir, f"gltf_{name}_{size[0]}x{size[1]}_{args.ref_spp}spp.png")
    if not os.path.exists(png):
        tmp = png + ".tmp.png"
        stats = png + ".json"
        cmd = gltf_command(args, entry, size, args.ref_spp, REFERENCE_SEED, tmp, stats)
        run = measure.run_measured(cmd, REPO_ROOT, stats)
        os.replace(tmp, png)
        print(f"  reference {os.path.basename(png)}: {run['wall']:.1f} s", flush=True)
    return png, measure.mean_square(args.lucent, png, size, ref_dir)


def bench_gltf_scene(args, name, entry, size, settings):
    ref, ref_ms = gltf_reference(args, name, entry, size)
    work = os.path.join(args.out, "renders", f"gltf_{name}")
    os.makedirs(work, exist_ok=True)
    rows = []
    for s in settings:
        if s.cheap and rows and rows[-1]["time_s"] > sweep.CHEAP_SECONDS:
            print(f"  skip {s.name}: the previous setting took {rows[-1]['time_s']:.1f} s "
                  f"(> {sweep.CHEAP_SECONDS} s)", flush=True)
            continue
        if s.spp * 4 > args.ref_spp:
            print(f"  skip {s.name}: the reference has {args.ref_spp} spp, under 4x {s.spp}",
                  flush=True)
            continue
        png, stats = os.path.join(work, f"{s.name}.png"), os.path.join(work, f"{s.name}.json")
        cmd = gltf_command(args, entry, size, s.spp, 1, png, stats)
        runs = [measure.run_measured(cmd, REPO_ROOT, stats) for _ in range(args.repeats)]
        row = _row(name, "gltf", "lucent", s, [f"--spp {s.spp}"], size, args, runs)
        row.update(measure.error_columns(args.lucent, png, ref, ref_ms))
        rows.append(row)
        _print(row)
    return rows


# ---- Mesh throughput: Lucent against bare Embree ----------------------------
def find_bench_mesh(args):
    if args.bench_mesh:
        return args.bench_mesh
    here = os.path.join(os.path.dirname(args.lucent), "bench_mesh")
    return here if os.path.exists(here) else None


def bench_mesh(args):
    """The harness's JSON record, or None (with a message) when it is not built."""
    harness = find_bench_mesh(args)
    if not harness:
        print("mesh: bench_mesh is not built (cmake --build build --target bench_mesh); "
              "skipped", flush=True)
        return None
    out = os.path.join(args.out, "bench_mesh.json")
    cmd = [harness, "--triangles", str(args.mesh_triangles), "--threads", str(args.threads),
           "--repeats", str(max(args.repeats, 7)), "--json", out]
    if args.quick:
        cmd += ["--width", "256", "--height", "256"]
    print(f"mesh: {' '.join(cmd)}", flush=True)
    r = subprocess.run(cmd)
    if r.returncode != 0:
        raise BenchError(f"{' '.join(cmd)} exited with {r.returncode}")
    with open(out) as f:
        return json.load(f)

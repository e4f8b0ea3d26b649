#!/usr/bin/env python3
# `lucent bench`: speed against accuracy. The driver: parses the options, runs
# the chosen suites (suites.py) over the sweep tables (sweep.py), computes the
# figures (analysis.py) and writes bench.csv, bench.json, one SVG chart per
# scene (charts.py) and index.html (report.py).
"""lucent bench: error against time, Lucent against POV-Ray and bare Embree.

  lucent bench [--suite pov|gltf|mesh|all] [--scenes A B ... | --scenes all]
               [--repeats N] [--out DIR] [--quick] [--width W --height H]
               [--threads T] [--ref-spp N] [--mesh-triangles N]

Suites:
  pov   SDL scenes (reference/pov/suite.py; default five of them) on Lucent and
        POV-Ray: AA off; +AM1 +R3 at 0.3, 0.1; +AM2 +R3 at 0.3, 0.1, 0.03; +AM2
        +R4 at 0.1, 0.03; Lucent's --auto when `lucent render --help` lists it.
        Error against POV-Ray +A0.0 +AM2 +R5 (cached in OUT/ref). Interleaved
        A B A B, --repeats times; medians of wall time, of the renderers' own
        render and build times (Lucent --stats-json, POV-Ray's Parse and Trace
        Time) and the largest child peak RSS. Headline: POV-Ray time / Lucent
        time at equal relative MSE, on wall time and on trace time.
  gltf  glTF scenes of reference/cycles on the path tracer: --spp 1, 4, 16, 64
        (256 when cheap) against a --ref-spp (1024) Lucent reference. No POV-Ray.
  mesh  bench_mesh (built next to lucent): Lucent's Scene::intersect against a
        bare Embree rtcIntersect1 loop on a --mesh-triangles mesh.
  all   the three.
--quick: 160x120, a short subset of each sweep, a small mesh (smoke tests).
Exit status: 0 ok, 1 a render failed, 2 bad arguments, 77 povray missing (pov).
"""

import argparse
import os
import shutil
import sys

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(BENCH_DIR))
sys.path.insert(0, BENCH_DIR)
sys.path.insert(0, os.path.join(REPO_ROOT, "reference", "pov"))
import analysis  # noqa: E402
import charts  # noqa: E402
import measure  # noqa: E402
import report  # noqa: E402
import suite  # noqa: E402  (the scene catalogue of the POV-Ray reference suite)
import suites  # noqa: E402
import sweep  # noqa: E402
from measure import BenchError  # noqa: E402

SKIP = 77


def pick_sdl_scenes(ap, args):
    scenes = [s for s in suite.catalogue() if s["installed"]]
    if args.scenes == ["all"]:
        return scenes
    by_name = {s["name"]: s for s in scenes}
    names = args.scenes or [n for n in sweep.DEFAULT_SDL_SCENES if n in by_name]
    missing = [n for n in names if n not in by_name]
    if missing:
        ap.error(f"no installed scene named {', '.join(missing)} (reference/pov/suite.py list)")
    return [by_name[n] for n in names]


def run_sdl(ap, args, size, rows):
    settings, skipped = sweep.sdl_settings(
        args.quick, lambda opt: measure.lucent_help_mentions(args.lucent, opt))
    for s, why in skipped:
        print(f"lucent bench: setting {s.name} skipped: {why}", flush=True)
    out = {"scenes": {}, "skipped": [(s.name, why) for s, why in skipped]}
    for scene in pick_sdl_scenes(ap, args):
        print(f"{scene['name']} ({size[0]}x{size[1]}, {args.threads} threads)", flush=True)
        mine = suites.bench_sdl_scene(args, scene, size, settings)
        rows.extend(mine)
        ratio, levels = analysis.speed_ratio(mine, "time_s")
        trace_ratio, _ = analysis.speed_ratio(mine, "render_s")
        auto = analysis.auto_figure(mine)
        chart = f"{scene['name']}.svg"
        sub = f" (POV-Ray/Lucent at equal error: {ratio:.2f}x)" if ratio else ""
        charts.svg_chart(scene["name"], mine, os.path.join(args.out, chart), sub)
        out["scenes"][scene["name"]] = {
            "speed_ratio": ratio, "trace_speed_ratio": trace_ratio, "error_levels": levels,
            "auto": auto, "chart": chart,
            "peak_rss_mib": {r: max(x["peak_rss_mib"] for x in mine if x["renderer"] == r)
                             for r in ("lucent", "povray")}}
        auto_text = (f", auto/front {auto['ratio']:.2f} ({'on' if auto['on_front'] else 'off'} "
                     "the front)" if auto else "")
        print(f"  speed ratio at equal error: wall {report._fmt(ratio, missing='none')}, "
              f"trace {report._fmt(trace_ratio, missing='none')}{auto_text}", flush=True)
    scenes = out["scenes"].values()
    out["speed_ratio_geomean"] = analysis.geomean(s["speed_ratio"] for s in scenes)
    out["trace_speed_ratio_geomean"] = analysis.geomean(s["trace_speed_ratio"] for s in scenes)
    autos = [s["auto"] for s in scenes if s["auto"]]
    out["auto_summary"] = (f"auto on the front in {sum(a['on_front'] for a in autos)} of "
                           f"{len(autos)}" if autos else None)
    return out


def run_gltf(args, size_override, rows):
    cat = suites.gltf_catalogue()
    out = {"scenes": {}, "reference_spp": args.ref_spp, "note": None}
    names = [n for n in sweep.GLTF_SCENES if n in cat]
    if args.quick:
        names = names[:1]
    absent = [n for n in sweep.GLTF_SCENES if n not in cat]
    if absent:
        out["note"] = f"glTF scenes absent (reference/cycles/scenes.json): {', '.join(absent)}"
        print(f"gltf: skipped {', '.join(absent)}: not in reference/cycles", flush=True)
    for name in names:
        entry = cat[name]
        if not os.path.exists(os.path.join(suites.CYCLES_DIR, entry["file"])):
            print(f"gltf: skipped {name}: {entry['file']} is absent", flush=True)
            continue
        size = size_override or (entry["width"], entry["height"])
        print(f"gltf {name} ({size[0]}x{size[1]}, {args.threads} threads, path tracer)",
              flush=True)
        mine = suites.bench_gltf_scene(args, name, entry, size, sweep.gltf_settings(args.quick))
        rows.extend(mine)
        chart = f"gltf_{name}.svg"
        charts.svg_chart(f"{name} (glTF, path tracer)", mine, os.path.join(args.out, chart))
        out["scenes"][name] = {"chart": chart,
                               "peak_rss_mib": {"lucent": max(x["peak_rss_mib"] for x in mine)}}
    return out


def main():
    ap = argparse.ArgumentParser(prog="lucent bench", description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--lucent", required=True, help="the lucent executable")
    ap.add_argument("--suite", default="pov", choices=["pov", "gltf", "mesh", "all"],
                    help="which suite (default pov)")
    ap.add_argument("--scenes", nargs="+", help="SDL scene names, or all (default: five)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per setting (default 3)")
    ap.add_argument("--out", default="bench-out", help="output folder (default bench-out)")
    ap.add_argument("--quick", action="store_true", help="160x120, short sweeps: smoke tests")
    ap.add_argument("--width", type=int)
    ap.add_argument("--height", type=int)
    ap.add_argument("--threads", type=int, default=2, help="render threads (default 2)")
    ap.add_argument("--ref-spp", type=int, default=None,
                    help=f"glTF reference spp (default {sweep.GLTF_REFERENCE_SPP}; --quick 64)")
    ap.add_argument("--mesh-triangles", type=int, default=None,
                    help="bench_mesh triangles (default 1000000; --quick 20000)")
    ap.add_argument("--bench-mesh", help="the bench_mesh executable (default: next to lucent)")
    args = ap.parse_args()
    if args.repeats < 1 or args.threads < 1:
        ap.error("--repeats and --threads must be at least 1")
    if args.ref_spp is None:
        args.ref_spp = 64 if args.quick else sweep.GLTF_REFERENCE_SPP
    if args.mesh_triangles is None:
        args.mesh_triangles = 20000 if args.quick else 1000000
    run = {"pov", "gltf", "mesh"} if args.suite == "all" else {args.suite}
    if "pov" in run and shutil.which("povray") is None:
        print("lucent bench: povray is not on PATH (Debian: apt-get install povray)",
              file=sys.stderr)
        if args.suite == "pov":
            return SKIP
        run.discard("pov")
    override = (args.width, args.height) if args.width and args.height else None
    size = override or ((160, 120) if args.quick else (320, 240))
    args.lucent = os.path.abspath(args.lucent)
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    rows = []
    doc = {"suites": sorted(run), "sdl": {"scenes": {}}, "gltf": {"scenes": {}}, "mesh": None}
    try:
        if "pov" in run:
            doc["sdl"] = run_sdl(ap, args, size, rows)
        if "gltf" in run:
            doc["gltf"] = run_gltf(args, override or ((80, 60) if args.quick else None), rows)
        if "mesh" in run:
            doc["mesh"] = suites.bench_mesh(args) or {"note": "bench_mesh is not built"}
    except BenchError as e:
        print(f"lucent bench: {e}", file=sys.stderr)
        return 1
    doc["rows"] = rows
    report.write_outputs(args, doc)
    sdl = doc["sdl"]
    if sdl["scenes"]:
        n = sum(1 for s in sdl["scenes"].values() if s["speed_ratio"])
        print(f"geometric mean speed ratio: wall {report._fmt(sdl['speed_ratio_geomean'])}, "
              f"trace {report._fmt(sdl['trace_speed_ratio_geomean'])} over {n} of "
              f"{len(sdl['scenes'])} scenes")
    if doc["mesh"] and "rows" in doc["mesh"]:
        for r in doc["mesh"]["rows"]:
            print(f"mesh {r['rays']}: Lucent {r['lucent_mrays']:.2f} Mrays/s, bare Embree "
                  f"{r['bare_mrays']:.2f} Mrays/s: {100 * r['ratio']:.0f}%")
    print(f"wrote {args.out}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
# `lucent bench`: speed against accuracy. The driver: parses the options, runs
# the chosen suites (suites.py) over the sweep tables (sweep.py), computes the
# figures (analysis.py) and writes bench.csv, bench.json, one SVG chart per
# scene (charts.py) and index.html (report.py).
"""lucent bench: error against time, Lucent against POV-Ray and bare Embree.

  lucent bench [--suite pov|corpus|gltf|mesh|all] [--scenes A B ... | --scenes all]
               [--repeats N] [--out DIR] [--quick] [--width W --height H]
               [--threads T] [--ref-spp N] [--mesh-triangles N]
               [--max-scenes N] [--corpus-list FILE ...] [--slowest N] [--no-profile]
               [--timeout S] [--resume]

Suites:
  pov   SDL scenes (reference/pov/suite.py; default five of them) on Lucent and
        POV-Ray: AA off; +AM1 +R3 at 0.3, 0.1; +AM2 +R3 at 0.3, 0.1, 0.03; +AM2
        +R4 at 0.1, 0.03; Lucent's --auto when `lucent render --help` lists it.
        1280x960. Error against POV-Ray +A0.0 +AM2 +R5 (cached in OUT/ref). Interleaved
        A B A B, --repeats times; medians of wall time, of the renderers' own
        render and build times (Lucent --stats-json, POV-Ray's Parse and Trace
        Time) and the largest child peak RSS. Headline: POV-Ray time / Lucent
        time at equal relative MSE, on wall time and on trace time.
  corpus  POV-Ray's sample scenes that meet the suite's bar (reference/pov/
        examples.txt, plus the matching scenes of sweep_examples.py's summary.json
        when build/reference/examples has one; --corpus-list to choose; --scenes
        filters by name or path part; --max-scenes N keeps the first N), 640x480,
        +A0.3 -J and -A on both renderers, interleaved, --repeats medians. Error
        against POV-Ray +A0.1 +AM2 +R3 -J (cached); the ratio at equal error per
        mode from POV-Ray's line through its two points; the bar checked again at
        -A; peak RSS; the ratio charts; the --slowest (20) scenes with the top
        entry of a perf profile of Lucent (--no-profile: none).
  gltf  glTF scenes of reference/cycles on the path tracer: --spp 1, 4, 16, 64
        (256 when cheap) against a --ref-spp (1024) Lucent reference. No POV-Ray.
  mesh  bench_mesh (built next to lucent): Lucent's Scene::intersect against a
        bare Embree rtcIntersect1 loop on a --mesh-triangles mesh.
  all   pov, gltf and mesh (not corpus: it takes hours).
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
import corpus  # noqa: E402
import corpus_report  # noqa: E402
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


def run_corpus(args, size, rows):
    scenes, notes = corpus.corpus_scenes(args)
    for n in notes:
        print(f"corpus: {n}", flush=True)
    print(f"corpus: {len(scenes)} scenes at {size[0]}x{size[1]}, {args.threads} threads, "
          f"{args.repeats} repeats", flush=True)
    records, scene_rows = [], {}
    for i, scene in enumerate(scenes, 1):
        print(f"[{i}/{len(scenes)}] {scene['name']}", flush=True)
        saved = corpus.load_record(args, scene, size) if args.resume else None
        if saved:
            mine, rec = saved
            print("  (resumed)", flush=True)
        else:
            mine, rec = corpus.bench_corpus_scene(args, scene, size)
            corpus.save_record(args, scene, mine, rec)
        corpus.print_record(rec)
        rows.extend(mine)
        records.append(rec)
        scene_rows[scene["name"]] = mine
    out = {"notes": notes, "size": list(size), "modes": [m._asdict() for m in sweep.CORPUS_MODES],
           "reference": sweep.CORPUS_REFERENCE, "scenes": {r["scene"]: r for r in records}}
    out["summary"] = corpus.summarise(records, args.slowest)
    why = None if args.no_profile else corpus.perf_available()
    out["profile"] = "off (--no-profile)" if args.no_profile else (why or "perf record -F 999")
    if why:
        print(f"corpus: profiles skipped: {why}", flush=True)
    elif not args.no_profile:
        by_key = {s["name"]: s for s in scenes}
        for name in out["summary"]["slowest"]:
            rec = out["scenes"][name]
            if "top" not in rec.get("profile", {}):  # --resume keeps earlier profiles
                corpus.profile_scene(args, by_key[name], size, rec)
                corpus.save_record(args, by_key[name], scene_rows[name], rec)
            print(f"profile {name}: {corpus.top_entry(rec)}", flush=True)
    bar = {r["scene"] for r in records if not r["failed"] and r["meets_bar"]}
    out["charts"] = {}
    for m in sweep.CORPUS_MODES:
        fig = out["summary"]["modes"][m.name]
        floors = corpus.FLOORS if m.name == sweep.CORPUS_MODES[0].name else {}
        panels = [(f"{metric} time, {m.label}", {n: out["scenes"][n]["modes"][m.name][
            f"{metric}_ratio"] for n in bar}, fig[metric]["geomean"], floors.get(metric))
            for metric in ("wall", "trace")]
        chart = f"corpus_{m.name}.svg"
        charts.svg_ratio_bars(f"Corpus, {m.label}, {size[0]}x{size[1]}: {len(bar)} scenes, "
                              "one bar each, sorted", panels, os.path.join(args.out, chart))
        out["charts"][m.name] = chart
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
    ap.add_argument("--suite", default="pov", choices=["pov", "corpus", "gltf", "mesh", "all"],
                    help="which suite (default pov; all: pov, gltf and mesh)")
    ap.add_argument("--scenes", nargs="+", help="SDL scene names, or all (default: five); "
                    "corpus: names or parts of paths under the sample folder (filters)")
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
    ap.add_argument("--max-scenes", type=int, help="corpus: only the first N scenes")
    ap.add_argument("--corpus-list", nargs="+", metavar="FILE",
                    help="corpus: the scene lists (sweep_examples.py summary.json or files in "
                    "examples.txt's format) instead of the default")
    ap.add_argument("--slowest", type=int, default=sweep.CORPUS_SLOWEST,
                    help="corpus: how many slowest scenes to list and profile (default "
                    f"{sweep.CORPUS_SLOWEST})")
    ap.add_argument("--no-profile", action="store_true",
                    help="corpus: no perf profile of the slowest scenes")
    ap.add_argument("--timeout", type=float, default=900.0,
                    help="corpus: seconds one render may take (default 900); past it the scene "
                    "is listed as failed")
    ap.add_argument("--resume", action="store_true",
                    help="corpus: keep the scenes an earlier run into the same --out finished")
    args = ap.parse_args()
    if args.repeats < 1 or args.threads < 1:
        ap.error("--repeats and --threads must be at least 1")
    if args.ref_spp is None:
        args.ref_spp = 64 if args.quick else sweep.GLTF_REFERENCE_SPP
    if args.mesh_triangles is None:
        args.mesh_triangles = 20000 if args.quick else 1000000
    run = {"pov", "gltf", "mesh"} if args.suite == "all" else {args.suite}
    if run & {"pov", "corpus"} and shutil.which("povray") is None:
        print("lucent bench: povray is not on PATH (Debian: apt-get install povray)",
              file=sys.stderr)
        if args.suite in ("pov", "corpus"):
            return SKIP
        run.discard("pov")
    if "corpus" in run and not os.path.isdir(corpus.SAMPLES):
        print(f"lucent bench: {corpus.SAMPLES} is missing (Debian: apt-get install "
              "povray-examples)", file=sys.stderr)
        return SKIP
    override = (args.width, args.height) if args.width and args.height else None
    quick = (160, 120) if args.quick else None
    size = override or quick or sweep.SDL_SIZE
    args.lucent = os.path.abspath(args.lucent)
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    rows = []
    doc = {"suites": sorted(run), "sdl": {"scenes": {}}, "gltf": {"scenes": {}}, "mesh": None,
           "corpus": None}
    try:
        if "pov" in run:
            doc["sdl"] = run_sdl(ap, args, size, rows)
        if "corpus" in run:
            doc["corpus"] = run_corpus(args, override or quick or sweep.CORPUS_SIZE, rows)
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
    if doc["corpus"]:
        for line in corpus_report.corpus_headline(doc["corpus"]):
            print(line)
    if doc["mesh"] and "rows" in doc["mesh"]:
        for r in doc["mesh"]["rows"]:
            print(f"mesh {r['rays']}: Lucent {r['lucent_mrays']:.2f} Mrays/s, bare Embree "
                  f"{r['bare_mrays']:.2f} Mrays/s: {100 * r['ratio']:.0f}%")
    print(f"wrote {args.out}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())

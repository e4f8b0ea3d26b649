# The corpus suite of `lucent bench` (--suite corpus): POV-Ray's own sample
# scenes (Debian povray-examples) that meet the reference suite's bar, each
# rendered from its own folder by both renderers in the modes of
# sweep.CORPUS_MODES (+A0.3 -J and -A), interleaved, --repeats medians, with
# each renderer's error against a cached POV-Ray reference, the speed ratios
# at equal error (analysis.equal_error_ratio), the bar checked again at the
# bench's size, peak RSS, and a perf profile of the slowest scenes.
"""corpus_scenes, bench_corpus_scene, summarise, profile_slowest."""

import json
import math
import os
import re
import shutil
import subprocess

import analysis
import measure
import sweep
from measure import BenchError

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(BENCH_DIR))
SAMPLES = "/usr/share/povray-3.7/scenes"
EXAMPLES_TXT = os.path.join(REPO_ROOT, "reference", "pov", "examples.txt")
CORPUS_TXT = os.path.join(BENCH_DIR, "corpus.txt")  # the scenes found to meet the bar
# Where reference/pov/sweep_examples.py writes its summary by default.
SWEEP_SUMMARY = os.path.join(REPO_ROOT, "build", "reference", "examples", "summary.json")
MIN_PSNR, MAX_PIXELS_OVER_2 = 40.0, 0.005  # the suite's bar (reference/pov/suite.py)
RENDERERS = ("lucent", "povray")  # interleaved in this order
FLOORS = {"wall": 3.0, "trace": 2.5}  # issue 17, +A0.3 mode: geometric means
# The ratios computed per mode: wall time (the headline), the renderers' own
# trace time, and the processes' CPU time (user + system: steadier than wall
# time on a loaded machine, but it counts every thread's spinning too).
METRICS = (("wall", "time_s"), ("trace", "render_s"), ("cpu", "cpu_s"))


# ---- the scene list ----------------------------------------------------------
def _read_list(path):
    """Relative paths under SAMPLES from a sweep_examples.py summary.json (its
    matching_scenes) or from a file in examples.txt's format (NAME PATH [aa])."""
    if path.endswith(".json"):
        with open(path) as f:
            return list(json.load(f)["matching_scenes"])
    rels = []
    with open(path) as f:
        for line in f:
            words = line.split("#", 1)[0].split()
            if words:
                rels.append(words[1] if len(words) > 1 else words[0])
    return rels


def _all_samples():
    """Every installed sample scene (--corpus-list all): the bar is then checked
    by the first -A renders of each."""
    out = []
    for root, _dirs, files in os.walk(SAMPLES, followlinks=True):
        out += [os.path.relpath(os.path.join(root, f), SAMPLES) for f in files
                if f.endswith(".pov")]
    return out


def corpus_scenes(args):
    """(scenes, notes): dicts with name (the path under SAMPLES without .pov),
    pov and key (a file name), in path order, after --scenes and --max-scenes."""
    if args.corpus_list:
        sources = list(args.corpus_list)
    else:
        sources = [EXAMPLES_TXT, CORPUS_TXT] + (
            [SWEEP_SUMMARY] if os.path.exists(SWEEP_SUMMARY) else [])
    rels, notes = set(), []
    for src in sources:
        got = _all_samples() if src == "all" else _read_list(src)
        where = ("every installed sample scene" if src == "all" else
                 os.path.relpath(src, REPO_ROOT) if src.startswith(REPO_ROOT) else src)
        notes.append(f"{len(got)} scenes from {where}")
        rels.update(got)
    missing = sorted(r for r in rels if not os.path.isfile(os.path.join(SAMPLES, r)))
    if missing:
        notes.append(f"{len(missing)} not installed under {SAMPLES}: {', '.join(missing[:5])}"
                     + (" ..." if len(missing) > 5 else ""))
    scenes = [{"name": r[:-4], "rel": r, "pov": os.path.join(SAMPLES, r),
               "key": r[:-4].replace("/", "__")}
              for r in sorted(rels - set(missing))]
    if args.scenes:
        unmatched = [w for w in args.scenes if not any(w == s["name"] or w in s["rel"]
                                                       for s in scenes)]
        if unmatched:
            notes.append(f"--scenes matched nothing for {', '.join(unmatched)}")
        scenes = [s for s in scenes if any(w == s["name"] or w in s["rel"] for w in args.scenes)]
    if args.max_scenes is not None:
        scenes = scenes[:args.max_scenes]
    return scenes, notes


# ---- one scene -----------------------------------------------------------------
def _reference(args, scene, size):
    """POV-Ray's reference image (sweep.CORPUS_REFERENCE, cached in OUT/ref),
    its mean square value and the seconds it took (0 when cached)."""
    ref_dir = os.path.join(args.out, "ref")
    os.makedirs(ref_dir, exist_ok=True)
    png = os.path.join(ref_dir, f"corpus_{scene['key']}_{size[0]}x{size[1]}.png")
    secs = 0.0
    if not os.path.exists(png):
        tmp = png + ".tmp.png"
        cmd = measure.sdl_command("povray", args.lucent, scene, size, args.threads,
                                  sweep.CORPUS_REFERENCE, tmp)
        secs = measure.run_measured(cmd, os.path.dirname(scene["pov"]),
                                    timeout=args.timeout)["wall"]
        os.replace(tmp, png)
    return png, measure.mean_square(args.lucent, png, size, ref_dir), secs


def _command(args, renderer, scene, size, mode, png, stats):
    return measure.sdl_command(renderer, args.lucent, scene, size, args.threads, mode.switches,
                               png, stats)


def _median(values):
    values = sorted(v for v in values if v is not None)
    if not values:
        return None
    n = len(values)
    return values[n // 2] if n % 2 else 0.5 * (values[n // 2 - 1] + values[n // 2])


def _failure(message, cmd):
    """A render's failure in a line: how it ended and the renderer's first
    error line (or its last line), without the command line."""
    text = message.replace(" ".join(cmd), "").strip()
    head, _, rest = text.partition("\n")
    lines = [x.strip() for x in rest.splitlines() if x.strip()]
    said = next((x for x in lines if "error" in x.lower()), lines[-1] if lines else "")
    return f"{head.rstrip(':')}{': ' + said if said else ''}"[:300]


def bench_corpus_scene(args, scene, size):
    """Renders one scene; returns (rows for bench.csv, the scene's record).
    The first -A pair checks the suite's bar at this size: a scene off it is
    recorded with its figures and not timed further (it is not in the corpus).
    A render that fails or runs past --timeout makes the record's `failed`."""
    work = os.path.join(args.out, "corpus", "renders", scene["key"])
    os.makedirs(work, exist_ok=True)
    cwd = os.path.dirname(scene["pov"])
    rec = {"scene": scene["name"], "width": size[0], "height": size[1],
           "threads": args.threads, "repeats": args.repeats, "failed": None}
    modes_in_order = sorted(sweep.CORPUS_MODES, key=lambda m: m.name != "noaa")  # -A first
    runs = {(m.name, r): [] for m in sweep.CORPUS_MODES for r in RENDERERS}

    def render(m, r):
        png = os.path.join(work, f"{r}_{m.name}.png")
        stats = os.path.join(work, f"{r}_{m.name}.json") if r == "lucent" else None
        cmd = _command(args, r, scene, size, m, png, stats)
        try:
            runs[(m.name, r)].append(measure.run_measured(cmd, cwd, stats, args.timeout))
        except BenchError as e:
            raise BenchError(f"{r} {m.label}: {_failure(str(e), cmd)}") from e

    try:
        for rep in range(args.repeats):
            for m in modes_in_order:
                for r in RENDERERS:  # interleaved: A B A B ...
                    render(m, r)
                if rep == 0 and m.name == "noaa":
                    d = measure.diff(args.lucent, os.path.join(work, "lucent_noaa.png"),
                                     os.path.join(work, "povray_noaa.png"))
                    rec["psnr_db"], rec["pixels_over_2"] = d["psnr"], d["pixels_over_2"]
                    rec["meets_bar"] = ((d["psnr"] is None or d["psnr"] >= MIN_PSNR) and
                                        d["pixels_over_2"] <= MAX_PIXELS_OVER_2)
                    if not rec["meets_bar"]:
                        return [], rec
        ref, ref_ms, rec["reference_s"] = _reference(args, scene, size)
        return _figures(args, scene, size, work, runs, ref, ref_ms, rec)
    except BenchError as e:
        rec["failed"] = str(e).splitlines()[0][:300]
        return [], rec


def _figures(args, scene, size, work, runs, ref, ref_ms, rec):
    """The rows and the record's figures of a scene that meets the bar."""
    rows, modes = [], {}
    for m in sweep.CORPUS_MODES:
        per = {}
        for r in RENDERERS:
            rr = runs[(m.name, r)]
            png = os.path.join(work, f"{r}_{m.name}.png")
            row = {"scene": scene["name"], "suite": "corpus", "renderer": r, "setting": m.name,
                   "method": m.label, "switches": " ".join(m.switches), "width": size[0],
                   "height": size[1], "threads": args.threads, "repeats": len(rr),
                   "time_s": _median([x["wall"] for x in rr]),
                   "times_s": [x["wall"] for x in rr],
                   "render_s": _median([x["render"] for x in rr]),
                   "build_s": _median([x["build"] for x in rr]),
                   "cpu_s": _median([x["cpu"] for x in rr]),
                   "peak_rss_mib": max(x["rss_mib"] for x in rr)}
            row.update(measure.error_columns(args.lucent, png, ref, ref_ms))
            rows.append(row)
            per[r] = row
        d = measure.diff(args.lucent, os.path.join(work, f"lucent_{m.name}.png"),
                         os.path.join(work, f"povray_{m.name}.png"))
        modes[m.name] = {"lucent": per["lucent"], "povray": per["povray"],
                         "psnr_db": d["psnr"], "pixels_over_2": d["pixels_over_2"]}
    for m in sweep.CORPUS_MODES:
        x = modes[m.name]
        for metric, key in METRICS:
            pov = {n: (modes[n]["povray"][key], modes[n]["povray"]["rel_mse"]) for n in modes}
            ratio, how = analysis.equal_error_ratio(
                pov, m.name, (x["lucent"][key], x["lucent"]["rel_mse"]))
            x[f"{metric}_ratio"], x[f"{metric}_how"] = ratio, how
            lt, pt = x["lucent"][key], x["povray"][key]
            x[f"{metric}_ratio_same_setting"] = pt / lt if lt and pt else None
        x["error_ratio"] = x["lucent"]["rel_mse"] / x["povray"]["rel_mse"]
    rec["peak_rss_mib"] = {r: max(modes[n][r]["peak_rss_mib"] for n in modes) for r in RENDERERS}
    rec["modes"] = {n: {k: v for k, v in x.items() if k not in RENDERERS} | {
        "lucent_time_s": x["lucent"]["time_s"], "povray_time_s": x["povray"]["time_s"],
        "lucent_render_s": x["lucent"]["render_s"], "povray_render_s": x["povray"]["render_s"],
        "lucent_rel_mse": x["lucent"]["rel_mse"], "povray_rel_mse": x["povray"]["rel_mse"],
        "lucent_cpu_s": x["lucent"]["cpu_s"], "povray_cpu_s": x["povray"]["cpu_s"]}
        for n, x in modes.items()}
    return rows, rec


def print_record(rec):
    if rec["failed"]:
        print(f"  FAILED: {rec['failed']}", flush=True)
        return
    if not rec["meets_bar"]:
        print(f"  off the bar at this size (Lucent against POV-Ray at -A: "
              f"{rec['psnr_db']:.1f} dB, {100 * rec['pixels_over_2']:.2f}% of pixels over "
              "2/255): not timed further", flush=True)
        return
    for n, x in rec["modes"].items():
        psnr = x["psnr_db"] if x["psnr_db"] is not None else float("inf")
        print(f"  {n:5s} lucent {x['lucent_time_s']:7.2f} s  povray {x['povray_time_s']:7.2f} s"
              f"  ratio wall {_fmt(x['wall_ratio'])} trace {_fmt(x['trace_ratio'])}"
              f"  error L/P {x['error_ratio']:.3f}  PSNR L-P {psnr:.1f} dB", flush=True)
    rss = rec["peak_rss_mib"]
    print(f"  peak RSS lucent {rss['lucent']:.1f} MiB, povray {rss['povray']:.1f} MiB"
          f"{'' if rec['meets_bar'] else '  (OFF THE BAR at this size)'}", flush=True)


def _fmt(v):
    return f"{v:.2f}x" if isinstance(v, (int, float)) else "n/a"


# ---- resuming a long run ---------------------------------------------------------
def _record_path(args, scene):
    return os.path.join(args.out, "corpus", "records", scene["key"] + ".json")


def load_record(args, scene, size):
    """The saved record (and rows) of a scene from an earlier run with the same
    size, threads and repeats, for --resume; None when there is none."""
    try:
        with open(_record_path(args, scene)) as f:
            saved = json.load(f)
    except (OSError, ValueError):
        return None
    rec = saved["record"]
    if (rec["width"], rec["height"], rec["threads"], rec["repeats"]) != (
            size[0], size[1], args.threads, args.repeats):
        return None
    return saved["rows"], rec


def save_record(args, scene, rows, rec):
    path = _record_path(args, scene)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        json.dump({"rows": rows, "record": rec}, f, indent=1)
    os.replace(path + ".tmp", path)


# ---- the figures ---------------------------------------------------------------
def summarise(records, slowest):
    """The headline: counts, geometric means per mode and metric over the scenes
    that meet the bar, the lowest ratio, the number below 1x, and the slowest
    scenes (lowest +A0.3 wall ratio first)."""
    ok = [r for r in records if not r["failed"]]
    bar = [r for r in ok if r["meets_bar"]]
    out = {"candidates": len(records), "rendered": len(ok), "meets_bar": len(bar),
           "failed": [{"scene": r["scene"], "reason": r["failed"]} for r in records
                      if r["failed"]],
           "off_bar": [r["scene"] for r in ok if not r["meets_bar"]], "modes": {}}
    for m in sweep.CORPUS_MODES:
        fig = {}
        for metric, _ in METRICS:
            vals = [r["modes"][m.name][f"{metric}_ratio"] for r in bar]
            vals = [v for v in vals if v]
            fig[metric] = {"geomean": analysis.geomean(vals), "scenes": len(vals),
                           "min": min(vals) if vals else None,
                           "below_1x": sum(1 for v in vals if v < 1.0)}
        out["modes"][m.name] = fig
    aa = sweep.CORPUS_MODES[0].name

    def key(r):
        v = r["modes"][aa]["wall_ratio"]
        return v if v else math.inf
    out["slowest"] = [r["scene"] for r in sorted(bar, key=key)[:slowest]]
    f = out["modes"][aa]
    out["floors"] = {
        "wall_geomean": FLOORS["wall"], "trace_geomean": FLOORS["trace"], "min": 1.0,
        "met": bool(f["wall"]["geomean"] and f["wall"]["geomean"] >= FLOORS["wall"] and
                    f["trace"]["geomean"] and f["trace"]["geomean"] >= FLOORS["trace"] and
                    f["wall"]["below_1x"] == 0 and f["trace"]["below_1x"] == 0)}
    return out


# ---- profiles ------------------------------------------------------------------
_PERF_LINE = re.compile(r"^\s*([\d.]+)%\s+(\S+)\s+\[(.)\]\s+(.*?)\s*$")


def parse_perf_report(text, top=5):
    """(entries, kernel_percent) from `perf report --stdio --no-children -F
    overhead,dso,sym`: the first `top` user-space entries [{percent, dso,
    symbol}] and the share of all samples that fell in the kernel (in a
    paravirtualised guest such as this bench's machines, where the sampling
    timer's interrupts land, e.g. pvm_irq_enable, as well as page faults)."""
    out, kernel = [], 0.0
    for line in text.splitlines():
        m = None if line.startswith("#") else _PERF_LINE.match(line)
        if not m:
            continue
        if m.group(3) == "k":
            kernel += float(m.group(1))
        elif len(out) < top:
            out.append({"percent": float(m.group(1)), "dso": m.group(2),
                        "symbol": m.group(4)})
    return out, kernel


def perf_available():
    """None when `perf record` works here, else why not."""
    perf = shutil.which("perf")
    if not perf:
        return "perf is not on PATH (Debian: apt-get install linux-perf)"
    r = subprocess.run([perf, "record", "-q", "-F", "99", "-o", os.devnull, "--", "true"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        return f"perf record does not work here: {(r.stderr or r.stdout).strip()[:200]}"
    return None


def profile_scene(args, scene, size, rec):
    """perf record of Lucent's +A0.3 render of the scene (the same command as
    the timed runs); fills rec['profile'] with the top self-time entries."""
    mode = sweep.CORPUS_MODES[0]
    work = os.path.join(args.out, "corpus", "profiles")
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, scene["key"] + ".perf.data")
    png = os.path.join(work, scene["key"] + ".png")
    cmd = ["perf", "record", "-q", "-F", "999", "-o", data, "--"] + _command(
        args, "lucent", scene, size, mode, png, None)
    r = subprocess.run(cmd, cwd=os.path.dirname(scene["pov"]), capture_output=True, text=True,
                       timeout=args.timeout)
    if r.returncode != 0:
        rec["profile"] = {"error": f"perf record exited with {r.returncode}: "
                                   f"{r.stderr.strip()[-200:]}"}
        return
    rep = subprocess.run(["perf", "report", "-i", data, "--stdio", "--no-children",
                          "-F", "overhead,dso,sym"], capture_output=True, text=True)
    top, kernel = parse_perf_report(rep.stdout)
    rec["profile"] = ({"top": top, "kernel_percent": kernel,
                       "data": os.path.relpath(data, args.out)} if top else
                      {"error": f"perf report gave no entries: {rep.stderr.strip()[-200:]}"})


def top_entry(rec, width=140):
    """'12.3% symbol (dso)' of a record's top user-space profile entry, or why
    there is none."""
    p = rec.get("profile")
    if not p:
        return "not profiled"
    if "error" in p:
        return p["error"]
    t = p["top"][0]
    sym = t["symbol"] if len(t["symbol"]) <= width else t["symbol"][:width - 3] + "..."
    return f"{t['percent']:.1f}% {sym} ({t['dso']}; kernel {p['kernel_percent']:.0f}%)"

#!/usr/bin/env python3
# Report generator: renders the reference scenes with POV-Ray and Lucent,
# times both and compares the images (HTML, JSON, CSV under --out).
"""Lucent against POV-Ray 3.7 on the reference scenes: accuracy and speed.

For every reference/scenes/*.pov (checker_mirror.pov once per trace depth,
Declare=Depth=N, for its twins checker_mirror_d1..d6) this renders

  POV-Ray  -A                  and   Lucent --aa none
  POV-Ray  +A0.3 +AM1 +R3 -J   and   Lucent --aa adaptive --aa-threshold 0.3 --aa-depth 3

with the flags of reference/render_povray.sh (-D -V +FN8 +W +H) plus
+WT<threads>, from the scene's folder (POV-Ray looks for includes there).
Each pair is timed interleaved (POV-Ray, Lucent, POV-Ray, Lucent, ...),
--repeats times each, on the same thread count, and only medians are
reported. Two times per run:

  wall    the whole process, measured here (start-up, parse/build, render,
          PNG output);
  render  the renderer's own figure: Lucent's stats JSON `seconds` (the
          render, not the scene build), POV-Ray's "Trace Time" from its
          statistics stream (the render, not parsing or bounding).

POV-Ray prints its statistics on stderr even with -V; +GA/-GA is not used
because -GA turns the statistics stream off. Its console output goes to
<out>/logs/ instead. POV-Ray's own ray counts ("Rays", "Shadow Ray Tests",
"Reflected Rays", "Refracted Rays", ...) are recorded from the same text.

Then `lucent diff` compares each pair (POV-Ray's image first) and writes a
heatmap. Everything goes under --out: povray/, lucent/, heatmaps/, logs/,
stats/, results.json, results.csv and index.html (which embeds
reference/known_differences.md). A plain-text summary goes to stdout,
progress to stderr.

Usage: reference/make_report.py [--width 320 --height 240] [--repeats 5]
           [--threads 2] [--out build/reference/report]
           [--lucent build/bin/lucent-ref] [--povray povray] [--scenes NAME ...]
       reference/make_report.py --html-only [--out DIR]
"""

import argparse
import csv
import datetime
import hashlib
import html
import json
import os
import platform
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time
import zlib

SCRIPT_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(SCRIPT_DIR)
SCENE_DIR = os.path.join(SCRIPT_DIR, "scenes")
KNOWN_DIFFERENCES = os.path.join(SCRIPT_DIR, "known_differences.md")

RUN_TIMEOUT_S = 900  # one render; far above anything the suite needs

# mode key -> (label, POV-Ray options, Lucent options, file suffix)
MODES = [
    ("noaa", "-A / none", ["-A"], ["--aa", "none"], ""),
    ("aa", "+A0.3 / adaptive", ["+A0.3", "+AM1", "+R3", "-J"],
     ["--aa", "adaptive", "--aa-threshold", "0.3", "--aa-depth", "3"], "_aa"),
]

CSV_COLUMNS = [
    "scene", "mode", "psnr", "max_abs", "max_abs_255", "frac_over_1", "ssim",
    "differing_pixels", "lucent_wall_median_s", "lucent_render_median_s",
    "povray_wall_median_s", "povray_render_median_s", "speedup_wall",
    "speedup_render", "lucent_mrays_s",
    # extras after the requested columns
    "max_x", "max_y", "rmse", "mean_abs", "frac_over_2",
    "lucent_build_median_s", "povray_parse_median_s",
    "lucent_rays_total", "lucent_rays_camera", "lucent_rays_reflected",
    "lucent_rays_refracted", "lucent_rays_shadow", "lucent_pov_pixels",
    "lucent_pov_samples", "povray_pixels", "povray_samples", "povray_rays",
    "povray_rays_saved", "povray_shadow_ray_tests", "povray_reflected_rays",
    "povray_refracted_rays", "povray_transmitted_rays", "povray_mrays_s",
    "povray_deterministic", "lucent_deterministic", "repeats",
]


class ReportError(Exception):
    """A failure that ends the report with a message and exit status 1."""


def die(message, status=2):
    print(f"make_report.py: error: {message}", file=sys.stderr)
    sys.exit(status)


def progress(message):
    print(f"make_report.py: {message}", file=sys.stderr, flush=True)


def parse_args():
    p = argparse.ArgumentParser(
        description="Render the reference scenes with POV-Ray and Lucent, "
                    "compare them and time them; write an HTML report.")
    p.add_argument("--width", type=int, default=320)
    p.add_argument("--height", type=int, default=240)
    p.add_argument("--repeats", type=int, default=5,
                   help="timed runs of each renderer per scene and mode (default 5)")
    p.add_argument("--threads", type=int, default=2,
                   help="threads for both renderers (default 2)")
    p.add_argument("--out", default=None,
                   help="report folder (default build/reference/report in the repository)")
    p.add_argument("--lucent", default=None,
                   help="the lucent-ref binary: the command line with the reference scenes "
                        "built in (default build/bin/lucent-ref in the repository)")
    p.add_argument("--povray", default=os.environ.get("POVRAY", "povray"),
                   help="the POV-Ray binary (default $POVRAY or povray on PATH)")
    p.add_argument("--scenes", nargs="+", metavar="NAME",
                   help="only these: .pov stems (checker_mirror = all its depths) "
                        "or twin names (checker_mirror_d3)")
    p.add_argument("--html-only", action="store_true",
                   help="render nothing: rewrite index.html (with the current "
                        "known_differences.md) from the results.json already in --out")
    a = p.parse_args()
    if a.width < 1 or a.height < 1:
        p.error("--width and --height must be positive")
    if a.repeats < 1:
        p.error("--repeats must be at least 1")
    if a.threads < 1:
        p.error("--threads must be at least 1")
    a.out = os.path.abspath(a.out or os.path.join(REPO_ROOT, "build", "reference", "report"))
    a.lucent = os.path.abspath(a.lucent or os.path.join(REPO_ROOT, "build", "bin", "lucent-ref"))
    return a


def find_tools(args):
    if not (os.path.isfile(args.lucent) and os.access(args.lucent, os.X_OK)):
        die(f"lucent binary '{args.lucent}' not found or not executable; "
            "build it first (make build) or pass --lucent")
    found = shutil.which(args.povray)
    if not found:
        die(f"POV-Ray binary '{args.povray}' not found; install POV-Ray 3.7 "
            "(Debian: apt-get install povray povray-includes) or pass --povray / set POVRAY")
    args.povray = found


def list_builtins(lucent):
    try:
        r = subprocess.run([lucent, "render", "--list-builtins"], capture_output=True,
                           text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as err:
        die(f"cannot run '{lucent} render --list-builtins': {err}")
    if r.returncode != 0:
        die(f"'{lucent} render --list-builtins' failed: {r.stderr.strip()}")
    return {line.split()[0] for line in r.stdout.splitlines() if line.strip()}


def discover_cases(builtins, wanted, skipped):
    """(name, pov file, extra POV-Ray options) for each scene/twin pair; the
    .pov files without a twin are appended to skipped."""
    if not os.path.isdir(SCENE_DIR):
        die(f"no scene folder {SCENE_DIR}")
    povs = sorted(f for f in os.listdir(SCENE_DIR) if f.endswith(".pov"))
    if not povs:
        die(f"no .pov files in {SCENE_DIR}")
    cases = []
    for pov in povs:
        stem = pov[:-4]
        if stem in builtins:
            cases.append({"name": stem, "stem": stem, "pov": pov, "declares": []})
            continue
        depth_twins = sorted((int(m.group(1)), b) for b in builtins
                             for m in [re.fullmatch(re.escape(stem) + r"_d(\d+)", b)] if m)
        if not depth_twins:
            # Kept visible (stderr, stdout, the page) rather than fatal, so a
            # scene whose twin is still being written does not block the rest.
            progress(f"warning: {pov} has no Lucent twin ('{stem}' or '{stem}_dN' in "
                     "--list-builtins); skipped")
            skipped.append(pov)
            continue
        for depth, name in depth_twins:
            cases.append({"name": name, "stem": stem, "pov": pov,
                          "declares": [f"Declare=Depth={depth}"]})
    if wanted:
        known = {c["name"] for c in cases} | {c["stem"] for c in cases}
        unknown = [w for w in wanted if w not in known]
        if unknown:
            die(f"unknown scene(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        cases = [c for c in cases if c["name"] in wanted or c["stem"] in wanted]
        skipped[:] = [p for p in skipped if p[:-4] in wanted]
        if not cases:
            die("none of the requested scenes has a Lucent twin")
    return cases


def binary_digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def pixel_digest(path):
    """A hash of a PNG's header and decompressed image data: the pixels, not
    the file bytes (POV-Ray's PNGs differ run to run in their metadata)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ReportError(f"{path} is not a PNG")
    pos, header, idat = 8, b"", []
    while pos + 8 <= len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    h = hashlib.sha256(header)
    h.update(zlib.decompress(b"".join(idat)))
    return h.hexdigest()


def timed_run(cmd, cwd, log_path):
    """Runs cmd; returns (wall seconds, CPU seconds, combined output)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    try:
        r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, errors="replace", timeout=RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise ReportError(f"timed out after {RUN_TIMEOUT_S} s: {' '.join(cmd)}")
    except OSError as err:
        raise ReportError(f"cannot run {cmd[0]}: {err}")
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(log_path, "w") as f:
        f.write(r.stdout)
    if r.returncode != 0:
        tail = "\n".join(r.stdout.splitlines()[-15:])
        raise ReportError(f"exit status {r.returncode}: {' '.join(cmd)}\n{tail}\n(log: {log_path})")
    return wall, cpu, r.stdout


def seconds_in(text, label):
    m = re.search(label + r":[^(\n]*\(([\d.]+) seconds\)", text)
    return float(m.group(1)) if m else None


def parse_povray_stats(text):
    """POV-Ray 3.7's render statistics, from its console text."""
    s = {"trace_seconds": seconds_in(text, "Trace Time"),
         "parse_seconds": seconds_in(text, "Parse Time"),
         "bounding_seconds": seconds_in(text, "Bounding Time")}
    if s["trace_seconds"] is None:
        raise ReportError("no 'Trace Time' in POV-Ray's statistics")
    patterns = {
        "pixels": r"Pixels:\s+(\d+)", "samples": r"Samples:\s+(\d+)",
        "rays": r"^Rays:\s+(\d+)", "rays_saved": r"Saved:\s+(\d+)",
        "shadow_ray_tests": r"Shadow Ray Tests:\s+(\d+)",
        "shadow_ray_succeeded": r"Shadow Ray Tests:\s+\d+\s+Succeeded:\s+(\d+)",
        "reflected_rays": r"Reflected Rays:\s+(\d+)",
        "total_internal": r"Total Internal:\s+(\d+)",
        "refracted_rays": r"Refracted Rays:\s+(\d+)",
        "transmitted_rays": r"Transmitted Rays:\s+(\d+)",
    }
    for key, pat in patterns.items():
        m = re.search(pat, text, re.M)
        s[key] = int(m.group(1)) if m else 0
    return s


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def ratio(a, b):
    return a / b if a is not None and b else None


def run_case(args, case, mode, dirs):
    key, _label, pov_opts, lucent_opts, suffix = mode
    name = case["name"]
    pov_png = os.path.join(dirs["povray"], f"{name}{suffix}.png")
    lucent_png = os.path.join(dirs["lucent"], f"{name}{suffix}.png")
    heat_png = os.path.join(dirs["heatmaps"], f"{name}{suffix}.png")
    pov_cmd = ([args.povray, "-D", "-V", "+FN8", f"+W{args.width}", f"+H{args.height}",
                f"+WT{args.threads}"] + pov_opts + case["declares"] +
               [f"+I{case['pov']}", f"+O{pov_png}"])
    stats_json = os.path.join(dirs["stats"], f"{name}_{key}.json")
    lucent_cmd = ([args.lucent, "render", "--builtin", name, "-o", lucent_png,
                   "--width", str(args.width), "--height", str(args.height)] + lucent_opts +
                  ["--threads", str(args.threads), "--stats-json", stats_json, "--quiet"])

    pov_runs, lucent_runs = [], []
    pov_digests, lucent_digests = set(), set()
    for rep in range(args.repeats):
        for path in (pov_png, lucent_png, stats_json):
            if os.path.exists(path):
                os.remove(path)
        wall, cpu, text = timed_run(pov_cmd, SCENE_DIR,
                                    os.path.join(dirs["logs"], f"{name}_{key}_povray.log"))
        if not os.path.isfile(pov_png):
            raise ReportError(f"POV-Ray wrote no {pov_png}")
        st = parse_povray_stats(text)
        pov_runs.append({"wall_s": wall, "cpu_s": cpu, **st})
        pov_digests.add(pixel_digest(pov_png))

        wall, cpu, _ = timed_run(lucent_cmd, dirs["root"],
                                 os.path.join(dirs["logs"], f"{name}_{key}_lucent.log"))
        if not (os.path.isfile(lucent_png) and os.path.isfile(stats_json)):
            raise ReportError(f"Lucent wrote no {lucent_png} or {stats_json}")
        with open(stats_json) as f:
            ls = json.load(f)
        lucent_runs.append({"wall_s": wall, "cpu_s": cpu, "seconds": ls["seconds"],
                            "build_seconds": ls["build_seconds"],
                            "mrays_per_second": ls["mrays_per_second"],
                            "rays": ls["rays"], "pov_pixels": ls.get("pov_pixels"),
                            "pov_samples": ls.get("pov_samples")})
        lucent_digests.add(pixel_digest(lucent_png))

    r = subprocess.run([args.lucent, "diff", pov_png, lucent_png, "--json", "--heatmap", heat_png],
                       capture_output=True, text=True, timeout=RUN_TIMEOUT_S)
    if r.returncode != 0:
        raise ReportError(f"lucent diff failed ({r.returncode}): {r.stderr.strip()}")
    d = json.loads(r.stdout)

    last_pov, last_lucent = pov_runs[-1], lucent_runs[-1]
    row = {
        "scene": name, "mode": key, "psnr": d["psnr"], "max_abs": d["max_abs"],
        "max_abs_255": d["max_abs"] * 255.0, "frac_over_1": d["frac_over_1"],
        "ssim": d["ssim"], "differing_pixels": d["differing_pixels"],
        "lucent_wall_median_s": median(x["wall_s"] for x in lucent_runs),
        "lucent_render_median_s": median(x["seconds"] for x in lucent_runs),
        "povray_wall_median_s": median(x["wall_s"] for x in pov_runs),
        "povray_render_median_s": median(x["trace_seconds"] for x in pov_runs),
        "lucent_mrays_s": median(x["mrays_per_second"] for x in lucent_runs),
        "max_x": d.get("max_x"), "max_y": d.get("max_y"), "rmse": d["rmse"],
        "mean_abs": d["mean_abs"], "frac_over_2": d["frac_over_2"],
        "lucent_build_median_s": median(x["build_seconds"] for x in lucent_runs),
        "povray_parse_median_s": median(x["parse_seconds"] for x in pov_runs),
        "lucent_rays_total": last_lucent["rays"]["total"],
        "lucent_rays_camera": last_lucent["rays"]["camera"],
        "lucent_rays_reflected": last_lucent["rays"]["reflected"],
        "lucent_rays_refracted": last_lucent["rays"]["refracted"],
        "lucent_rays_shadow": last_lucent["rays"]["shadow"],
        "lucent_pov_pixels": last_lucent["pov_pixels"],
        "lucent_pov_samples": last_lucent["pov_samples"],
        "povray_pixels": last_pov["pixels"], "povray_samples": last_pov["samples"],
        "povray_rays": last_pov["rays"], "povray_rays_saved": last_pov["rays_saved"],
        "povray_shadow_ray_tests": last_pov["shadow_ray_tests"],
        "povray_reflected_rays": last_pov["reflected_rays"],
        "povray_refracted_rays": last_pov["refracted_rays"],
        "povray_transmitted_rays": last_pov["transmitted_rays"],
        # POV-Ray's "Rays" (camera, reflected, refracted) plus its shadow ray
        # tests, over its trace time: the nearest match to Lucent's total.
        "povray_mrays_s": median(
            (x["rays"] + x["shadow_ray_tests"]) / x["trace_seconds"] * 1e-6
            if x["trace_seconds"] > 0 else None for x in pov_runs),
        "povray_deterministic": len(pov_digests) == 1,
        "lucent_deterministic": len(lucent_digests) == 1,
        "repeats": args.repeats,
    }
    row["speedup_wall"] = ratio(row["povray_wall_median_s"], row["lucent_wall_median_s"])
    row["speedup_render"] = ratio(row["povray_render_median_s"], row["lucent_render_median_s"])
    row["images"] = {k: os.path.relpath(v, dirs["root"]) for k, v in
                     (("povray", pov_png), ("lucent", lucent_png), ("heatmap", heat_png))}
    row["commands"] = {"povray": " ".join(pov_cmd[1:]), "lucent": " ".join(lucent_cmd[1:])}
    row["runs"] = {"povray": pov_runs, "lucent": lucent_runs}
    return row


def machine_info(args, source_lucent, lucent_digest):
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        nproc = len(os.sched_getaffinity(0))
    except AttributeError:
        nproc = os.cpu_count()
    pv = subprocess.run([args.povray, "--version"], capture_output=True, text=True, timeout=60)
    m = re.search(r"POV-Ray\s+(\d[\w.]*)", pv.stdout + pv.stderr)
    povray_version = m.group(1) if m else "unknown"

    def git(*a):
        r = subprocess.run(["git", "--no-optional-locks", "-C", REPO_ROOT] + list(a),
                           capture_output=True, text=True, timeout=60)
        return r.stdout.strip() if r.returncode == 0 else None

    def startup(cmd, n=5):
        times = []
        for _ in range(n):
            t0 = time.perf_counter()
            subprocess.run(cmd, capture_output=True, timeout=60)
            times.append(time.perf_counter() - t0)
        return statistics.median(times)

    rev = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no")
    if dirty:
        rev += " (with uncommitted changes in the tree)"
    lucent_mtime = datetime.datetime.fromtimestamp(os.path.getmtime(source_lucent)).astimezone()
    return {
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "host": platform.node(), "nproc": nproc, "cpu_model": model,
        "os": platform.platform(), "povray_version": povray_version,
        "povray_binary": args.povray, "lucent_git_revision": rev,
        "lucent_binary": source_lucent, "lucent_binary_sha256": lucent_digest[:16],
        "lucent_binary_mtime": lucent_mtime.isoformat(timespec="seconds"),
        "loadavg_start": os.getloadavg(),
        # a process that renders nothing: the fixed part of each wall time
        "lucent_startup_median_s": startup([args.lucent, "render", "--list-builtins"]),
        "povray_startup_median_s": startup([args.povray, "--version"]),
        "width": args.width, "height": args.height, "threads": args.threads,
        "repeats": args.repeats, "command": " ".join([os.path.relpath(sys.argv[0])] + sys.argv[1:]),
    }


def fmt(value, spec):
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "NO"
    return format(value, spec)


def psnr_text(row):
    if row["psnr"] is None:
        return "identical" if row["differing_pixels"] == 0 else "-"
    return f"{row['psnr']:.2f}"


SUMMARY_COLUMNS = [
    # header, width, value
    ("scene", 20, lambda r: r["scene"]),
    ("mode", 5, lambda r: r["mode"]),
    ("PSNR dB", 9, psnr_text),
    ("max/255", 7, lambda r: fmt(r["max_abs_255"], ".1f")),
    ("diff px", 7, lambda r: str(r["differing_pixels"])),
    ("SSIM", 7, lambda r: fmt(r["ssim"], ".5f")),
    ("L wall", 7, lambda r: fmt(r["lucent_wall_median_s"], ".3f")),
    ("P wall", 7, lambda r: fmt(r["povray_wall_median_s"], ".3f")),
    ("L rend", 7, lambda r: fmt(r["lucent_render_median_s"], ".3f")),
    ("P rend", 7, lambda r: fmt(r["povray_render_median_s"], ".3f")),
    ("x wall", 6, lambda r: fmt(r["speedup_wall"], ".2f")),
    ("x rend", 6, lambda r: fmt(r["speedup_render"], ".2f")),
    ("L Mray/s", 8, lambda r: fmt(r["lucent_mrays_s"], ".2f")),
]


def summary_text(info, rows):
    lines = [f"Lucent vs POV-Ray {info['povray_version']}, {info['width']}x{info['height']}, "
             f"{info['threads']} thread(s), median of {info['repeats']} run(s); "
             f"{info['cpu_model']}, nproc {info['nproc']}, {info['date']}",
             "times in seconds (L = Lucent, P = POV-Ray; wall = whole process, rend = render "
             "only); x = POV-Ray time / Lucent time"]
    if info.get("skipped_scenes"):
        lines.append("skipped (no Lucent twin): " + ", ".join(info["skipped_scenes"]))
    if info.get("lucent_binary_changed_during_run"):
        lines.append("note: the lucent binary was rebuilt during the run; the copy taken "
                     "at the start was measured")
    lines.append("  ".join(h.rjust(w) if i > 1 else h.ljust(w)
                           for i, (h, w, _) in enumerate(SUMMARY_COLUMNS)))
    for r in rows:
        lines.append("  ".join(f(r).rjust(w) if i > 1 else f(r).ljust(w)
                               for i, (_, w, f) in enumerate(SUMMARY_COLUMNS)))
    return "\n".join(lines)


def write_csv(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for r in rows:
            w.writerow(["" if r.get(c) is None else r.get(c) for c in CSV_COLUMNS])
    os.replace(tmp, path)


def write_json(path, info, rows):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump({"machine": info, "notes": {
            "lucent_render": "stats JSON 'seconds': the render, without the scene build",
            "povray_render": "'Trace Time' of POV-Ray's render statistics (no parse or bounding)",
            "wall": "whole process, measured by make_report.py",
            "speedup": "POV-Ray median / Lucent median (above 1: Lucent is faster)",
            "povray_mrays_s": "(POV-Ray 'Rays' + 'Shadow Ray Tests') / Trace Time",
            "diff": "lucent diff POVRAY.png LUCENT.png; values on 0-1, max_abs_255 = max_abs*255",
        }, "results": rows}, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)


HTML_STYLE = """
body { font-family: sans-serif; margin: 1.5em; }
table { border-collapse: collapse; }
td, th { border: 1px solid #bbb; padding: 3px 6px; vertical-align: top; }
th { background: #eee; }
td.num { text-align: right; font-family: monospace; }
img { image-rendering: pixelated; display: block; }
.bad { background: #fdd; } .ok { background: #dfd; }
pre { background: #f6f6f6; padding: 0.8em; white-space: pre-wrap; }
"""


def write_html(path, info, rows, summary):
    e = html.escape
    thumb = min(info["width"], 320)
    out = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
           "<title>Lucent vs POV-Ray reference report</title>",
           f"<style>{HTML_STYLE}</style></head><body>",
           "<h1>Lucent vs POV-Ray: reference scenes</h1>", "<table>"]
    for label, key in [("date", "date"), ("host", "host"), ("CPU", "cpu_model"),
                       ("nproc", "nproc"), ("OS", "os"), ("POV-Ray", "povray_version"),
                       ("Lucent git revision", "lucent_git_revision"),
                       ("Lucent binary", "lucent_binary"),
                       ("Lucent binary built", "lucent_binary_mtime"),
                       ("Lucent binary sha256 (first 16)", "lucent_binary_sha256"),
                       ("image size", None), ("threads (both renderers)", "threads"),
                       ("repeats (interleaved, medians)", "repeats"),
                       ("start-up, lucent render --list-builtins (median, s)",
                        "lucent_startup_median_s"),
                       ("start-up, povray --version (median, s)", "povray_startup_median_s"),
                       ("load average at start", "loadavg_start"),
                       ("load average at end", "loadavg_end"), ("command", "command")]:
        if key is None:
            value = f"{info['width']} x {info['height']}"
        elif key.startswith("loadavg"):
            value = " ".join(f"{v:.2f}" for v in info[key])
        elif key.endswith("_s"):
            value = f"{info[key]:.3f}"
        else:
            value = str(info[key])
        out.append(f"<tr><th style='text-align:left'>{e(label)}</th><td>{e(value)}</td></tr>")
    out.append("</table>")
    out.append("<p>Wall: the whole process. Render: Lucent's own <code>seconds</code> (render "
               "without scene build), POV-Ray's <i>Trace Time</i> (without parsing and bounding). "
               "Speed-up: POV-Ray median over Lucent median. Errors are on 0-255 per channel; "
               "the diff is <code>lucent diff POVRAY.png LUCENT.png</code>. POV-Ray's ray "
               "count is its <i>Rays</i> (camera, reflected, refracted) + <i>Shadow Ray "
               "Tests</i>.</p>")
    out.append("<h2>Summary</h2><pre>" + e(summary) + "</pre>")
    out.append("<h2>Scenes</h2><table>")
    out.append("<tr><th>scene / mode</th><th>POV-Ray</th><th>Lucent</th><th>heatmap</th>"
               "<th>accuracy</th><th>times (median, s)</th><th>rays</th></tr>")
    for r in rows:
        label = next(m[1] for m in MODES if m[0] == r["mode"])
        cls = "ok" if r["differing_pixels"] == 0 else ("bad" if (r["psnr"] or 99) < 40 else "")
        imgs = "".join(
            f"<td><a href='{e(r['images'][k])}'><img src='{e(r['images'][k])}' "
            f"width='{thumb}' alt='{k}'></a></td>" for k in ("povray", "lucent", "heatmap"))
        acc = (f"PSNR {e(psnr_text(r))} dB<br>max {fmt(r['max_abs_255'], '.1f')}/255"
               f" at ({fmt(r['max_x'], 'd')}, {fmt(r['max_y'], 'd')})<br>"
               f"differing px {r['differing_pixels']}<br>&gt;1/255 {fmt(r['frac_over_1'], '.5f')}"
               f"<br>SSIM {fmt(r['ssim'], '.5f')}<br>deterministic: POV-Ray "
               f"{fmt(r['povray_deterministic'], '')}, Lucent {fmt(r['lucent_deterministic'], '')}")
        tim = (f"<table><tr><th></th><th>wall</th><th>render</th></tr>"
               f"<tr><th>POV-Ray</th><td class='num'>{fmt(r['povray_wall_median_s'], '.3f')}</td>"
               f"<td class='num'>{fmt(r['povray_render_median_s'], '.3f')}</td></tr>"
               f"<tr><th>Lucent</th><td class='num'>{fmt(r['lucent_wall_median_s'], '.3f')}</td>"
               f"<td class='num'>{fmt(r['lucent_render_median_s'], '.3f')}</td></tr>"
               f"<tr><th>speed-up</th><td class='num'>{fmt(r['speedup_wall'], '.2f')}</td>"
               f"<td class='num'>{fmt(r['speedup_render'], '.2f')}</td></tr></table>"
               f"Lucent {fmt(r['lucent_mrays_s'], '.2f')} Mrays/s<br>"
               f"POV-Ray {fmt(r['povray_mrays_s'], '.2f')} Mrays/s")
        rays = (f"Lucent: {r['lucent_rays_total']} = camera {r['lucent_rays_camera']}"
                f" + refl {r['lucent_rays_reflected']} + refr {r['lucent_rays_refracted']}"
                f" + shadow {r['lucent_rays_shadow']}; POV pixels/samples "
                f"{r['lucent_pov_pixels']}/{r['lucent_pov_samples']}<br>"
                f"POV-Ray: Rays {r['povray_rays']} (saved {r['povray_rays_saved']}),"
                f" reflected {r['povray_reflected_rays']}, refracted {r['povray_refracted_rays']}"
                f", shadow tests {r['povray_shadow_ray_tests']}; pixels/samples "
                f"{r['povray_pixels']}/{r['povray_samples']}")
        out.append(f"<tr class='{cls}'><td><b>{e(r['scene'])}</b><br>{e(label)}</td>{imgs}"
                   f"<td>{acc}</td><td>{tim}</td><td style='max-width:16em'>{rays}</td></tr>")
    out.append("</table>")
    out.append("<h2>Known differences (reference/known_differences.md)</h2>")
    try:
        with open(KNOWN_DIFFERENCES) as f:
            out.append("<pre>" + e(f.read()) + "</pre>")
    except OSError:
        out.append("<p>reference/known_differences.md not found.</p>")
    out.append("</body></html>")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(tmp, path)


def rewrite_html(out):
    path = os.path.join(out, "results.json")
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as err:
        die(f"--html-only needs {path} from an earlier run: {err}")
    info, rows = data["machine"], data["results"]
    summary = summary_text(info, rows)
    write_html(os.path.join(out, "index.html"), info, rows, summary)
    print(summary)
    print(f"\nreport: {os.path.join(out, 'index.html')} (page rewritten, nothing rendered)")


def main():
    args = parse_args()
    if args.html_only:
        rewrite_html(args.out)
        return
    find_tools(args)
    skipped = []
    cases = discover_cases(list_builtins(args.lucent), args.scenes, skipped)
    dirs = {"root": args.out}
    for sub in ("povray", "lucent", "heatmaps", "logs", "stats", "bin"):
        dirs[sub] = os.path.join(args.out, sub)
        os.makedirs(dirs[sub], exist_ok=True)
    # Render with a copy of the binary, so a rebuild of the original during the
    # run (the tree is shared) cannot mix two builds or break a run.
    source_lucent = args.lucent
    lucent_digest = binary_digest(source_lucent)
    args.lucent = os.path.join(dirs["bin"], "lucent")
    try:
        shutil.copy2(source_lucent, args.lucent)
    except OSError as err:
        die(f"cannot copy {source_lucent} to {args.lucent}: {err}")
    info = machine_info(args, source_lucent, lucent_digest)
    progress(f"{len(cases)} scene(s) x {len(MODES)} modes, {args.repeats} interleaved "
             f"repeat(s) each, {args.width}x{args.height}, {args.threads} thread(s) -> {args.out}")
    rows = []
    try:
        for case in cases:
            for mode in MODES:
                row = run_case(args, case, mode, dirs)
                rows.append(row)
                progress(f"{row['scene']:<22} {row['mode']:<5} PSNR {psnr_text(row):>9}  "
                         f"POV-Ray {row['povray_wall_median_s']:.3f} s  "
                         f"Lucent {row['lucent_wall_median_s']:.3f} s")
    except ReportError as err:
        die(str(err), 1)
    info["loadavg_end"] = os.getloadavg()
    info["skipped_scenes"] = skipped
    try:
        info["lucent_binary_changed_during_run"] = binary_digest(source_lucent) != lucent_digest
    except OSError:
        info["lucent_binary_changed_during_run"] = True
    if info["lucent_binary_changed_during_run"]:
        progress(f"note: {source_lucent} was rebuilt during the run; the report used the "
                 f"copy taken at the start ({args.lucent})")
    summary = summary_text(info, rows)
    write_json(os.path.join(args.out, "results.json"), info, rows)
    write_csv(os.path.join(args.out, "results.csv"), rows)
    write_html(os.path.join(args.out, "index.html"), info, rows, summary)
    print(summary)
    print(f"\nreport: {os.path.join(args.out, 'index.html')}")


if __name__ == "__main__":
    main()

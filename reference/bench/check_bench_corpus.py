#!/usr/bin/env python3
# The ctest of the bench's corpus suite (label bench): `lucent bench --suite
# corpus` on two small sample scenes at a small size, then checks its files:
# corpus.csv's columns and figures, the rows in bench.csv, the ratio charts
# (one bar per scene and panel, a 1x line), the slowest list with a profile's
# top entry (or the reason the profile was skipped) and index.html. Exit 77
# (skip) without povray or the sample scenes (povray-examples).
"""check_bench_corpus.py LUCENT OUT: run the corpus suite on two scenes and check its files."""

import csv
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

SCENES = ["objects/polygon", "language/macros/macro1"]  # in examples.txt; fast in both
SAMPLES = "/usr/share/povray-3.7/scenes"
SVG = "{http://www.w3.org/2000/svg}"
# corpus.csv must keep these (corpus_report.CSV_COLUMNS has more).
NEEDED = ["scene", "status", "meets_bar", "psnr_db", "pixels_over_2", "aa_wall_ratio",
          "aa_trace_ratio", "noaa_wall_ratio", "noaa_trace_ratio", "aa_error_ratio",
          "noaa_error_ratio", "aa_lucent_time_s", "aa_povray_time_s", "aa_lucent_render_s",
          "aa_povray_render_s", "lucent_peak_rss_mib", "povray_peak_rss_mib", "profile_top"]


def fail(message):
    print(f"FAIL: {message}")
    return 1


def positive(v):
    try:
        return math.isfinite(float(v)) and float(v) > 0
    except (TypeError, ValueError):
        return False


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    lucent, out = sys.argv[1], sys.argv[2]
    if shutil.which("povray") is None:
        print("SKIP: povray is not on PATH")
        return 77
    if not all(os.path.isfile(os.path.join(SAMPLES, s + ".pov")) for s in SCENES):
        print(f"SKIP: the sample scenes {SCENES} are not installed (povray-examples)")
        return 77
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [lucent, "bench", "--suite", "corpus", "--scenes"] + SCENES + [
        "--width", "160", "--height", "120", "--repeats", "1", "--slowest", "1",
        "--corpus-list", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pov",
                                      "examples.txt"), "--out", out]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout[-3000:], r.stderr[-2000:], sep="\n")
    if r.returncode != 0:
        return fail(f"lucent bench --suite corpus exited with {r.returncode}")
    for name in ("bench.csv", "bench.json", "index.html", "corpus.csv", "corpus_aa.svg",
                 "corpus_noaa.svg"):
        if not os.path.isfile(os.path.join(out, name)):
            return fail(f"{name} was not written")
    with open(os.path.join(out, "corpus.csv")) as f:
        reader = csv.DictReader(f)
        missing = [c for c in NEEDED if c not in reader.fieldnames]
        scenes = list(reader)
    if missing:
        return fail(f"corpus.csv lacks the columns {missing}")
    if sorted(s["scene"] for s in scenes) != sorted(SCENES):
        return fail(f"corpus.csv has the scenes {[s['scene'] for s in scenes]}, not {SCENES}")
    for s in scenes:
        if s["status"] != "ok" or s["meets_bar"] != "True":
            return fail(f"{s['scene']}: status {s['status']}, meets the bar {s['meets_bar']}")
        for c in NEEDED[5:-1]:
            if not positive(s[c]):
                return fail(f"{s['scene']}: {c} = {s[c]!r} is not a positive number")
        if not float(s["lucent_peak_rss_mib"]) > 1 or not float(s["povray_peak_rss_mib"]) > 1:
            return fail(f"{s['scene']}: implausible peak RSS")
    with open(os.path.join(out, "bench.csv")) as f:
        rows = [x for x in csv.DictReader(f) if x["suite"] == "corpus"]
    got = sorted((x["scene"], x["renderer"], x["setting"]) for x in rows)
    want = sorted((s, r, m) for s in SCENES for r in ("lucent", "povray") for m in ("aa", "noaa"))
    if got != want:
        return fail(f"bench.csv's corpus rows are {got}, not {want}")
    for name in ("corpus_aa.svg", "corpus_noaa.svg"):
        svg = ET.parse(os.path.join(out, name)).getroot()
        bars = [e for e in svg.iter(f"{SVG}rect") if e.get("class") == "bar"]
        if len(bars) != 2 * len(SCENES):  # two panels: wall and trace
            return fail(f"{name} has {len(bars)} bars, not {2 * len(SCENES)}")
        texts = ["".join(e.itertext()) for e in svg.iter(f"{SVG}text")]
        if "1x" not in texts or not any("geomean" in t for t in texts):
            return fail(f"{name} has no 1x line or no geometric mean")
    with open(os.path.join(out, "bench.json")) as f:
        c = json.load(f)["corpus"]
    slowest = c["summary"]["slowest"]
    if len(slowest) != 1 or slowest[0] not in SCENES:
        return fail(f"the slowest list is {slowest}")
    rec = c["scenes"][slowest[0]]
    profiled = c["profile"].startswith("perf record")
    if profiled and not (rec.get("profile", {}).get("top") or rec.get("profile", {}).get("error")):
        return fail(f"perf is there but {slowest[0]} has no profile: {rec.get('profile')}")
    if not profiled and "skipped" not in r.stdout:
        return fail(f"no profile ({c['profile']}) and the bench did not say it skipped it")
    for s in scenes:
        if s["scene"] == slowest[0] and profiled and not s["profile_top"]:
            return fail("corpus.csv has no profile entry for the slowest scene")
    page = open(os.path.join(out, "index.html")).read()
    if "id='slowest'" not in page or "corpus_aa.svg" not in page or "geomean wall" not in page:
        return fail("index.html lacks the corpus table, the slowest list or the chart")
    g = c["summary"]["modes"]["aa"]
    print(f"PASS: corpus suite on {len(SCENES)} scenes: +A0.3 geomean wall "
          f"{g['wall']['geomean']:.2f}x, trace {g['trace']['geomean']:.2f}x; slowest "
          f"{slowest[0]}: {rec.get('profile', {}).get('top', [{}])[0].get('symbol', c['profile'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

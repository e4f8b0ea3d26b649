#!/usr/bin/env python3
# The ctest of `lucent bench` (label bench): one quick run on one small scene,
# then checks that the outputs exist and make sense. Exit 77 (skip) without
# povray. With --gltf: the path-tracer suite, quick (skips without its scenes).
"""check_bench.py LUCENT OUT [SCENE | --gltf]: run `lucent bench --quick` and check its files."""

import csv
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET


def fail(message):
    print(f"FAIL: {message}")
    return 1


def check_gltf(lucent, out):
    """`lucent bench --suite gltf --quick`: the path tracer's spp rows, with
    error falling as spp grows, and the chart; skips without the scenes."""
    if os.path.isdir(out):
        shutil.rmtree(out)
    r = subprocess.run([lucent, "bench", "--quick", "--suite", "gltf", "--repeats", "1",
                        "--out", out])
    if r.returncode != 0:
        return fail(f"lucent bench --suite gltf exited with {r.returncode}")
    with open(os.path.join(out, "bench.json")) as f:
        doc = json.load(f)
    if not doc["gltf"]["scenes"]:
        print(f"SKIP: no glTF scene ran: {doc['gltf'].get('note')}")
        return 77
    rows = doc["rows"]
    if {x["renderer"] for x in rows} != {"lucent"}:
        return fail("the glTF suite ran something other than Lucent")
    by_scene = {}
    for x in rows:
        by_scene.setdefault(x["scene"], []).append(x)
    for scene, mine in by_scene.items():
        mine.sort(key=lambda x: int(x["setting"][3:]))
        errs = [x["rel_mse"] for x in mine]
        if len(mine) < 2 or not all(a > b for a, b in zip(errs, errs[1:])):
            return fail(f"{scene}: relative MSE {errs} does not fall as spp grows")
        if not all(x["render_s"] and x["render_s"] > 0 for x in mine):
            return fail(f"{scene}: no render time from --stats-json")
        if not os.path.isfile(os.path.join(out, doc["gltf"]["scenes"][scene]["chart"])):
            return fail(f"{scene}: no chart")
    if "no POV-Ray" not in open(os.path.join(out, "index.html")).read().replace(
            "POV-Ray does not read glTF", "no POV-Ray"):
        return fail("index.html does not say the glTF suite has no POV-Ray")
    print(f"PASS: glTF suite, {len(rows)} rows over {sorted(by_scene)}")
    return 0


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    lucent, out = sys.argv[1], sys.argv[2]
    if len(sys.argv) > 3 and sys.argv[3] == "--gltf":
        return check_gltf(lucent, out)
    scene = sys.argv[3] if len(sys.argv) > 3 else "quadric_shapes"
    if shutil.which("povray") is None:
        print("SKIP: povray is not on PATH")
        return 77
    if os.path.isdir(out):
        shutil.rmtree(out)
    r = subprocess.run([lucent, "bench", "--quick", "--scenes", scene, "--repeats", "1",
                        "--out", out])
    if r.returncode != 0:
        return fail(f"lucent bench exited with {r.returncode}")
    for name in ("bench.csv", "bench.json", "index.html", f"{scene}.svg"):
        if not os.path.isfile(os.path.join(out, name)):
            return fail(f"{name} was not written")
    with open(os.path.join(out, "bench.csv")) as f:
        rows = list(csv.DictReader(f))
    renderers = {row["renderer"] for row in rows if row["scene"] == scene}
    if renderers != {"lucent", "povray"}:
        return fail(f"bench.csv has rows for {sorted(renderers)}, not lucent and povray")
    for row in rows:
        if not float(row["time_s"]) > 0 or not float(row["rel_mse"]) >= 0:
            return fail(f"bad time or error in {row}")
        # The renderers' own times (Lucent --stats-json, POV-Ray's statistics)
        # and the child's peak RSS.
        for key in ("render_s", "build_s", "peak_rss_mib"):
            if not row[key] or not float(row[key]) >= 0:
                return fail(f"{key} missing for {row['renderer']} {row['setting']}")
        if not float(row["render_s"]) <= float(row["time_s"]):
            return fail(f"render time {row['render_s']} exceeds wall time {row['time_s']}")
        if not float(row["peak_rss_mib"]) > 1:
            return fail(f"peak RSS {row['peak_rss_mib']} MiB is not plausible")
    methods = {row["method"] for row in rows}
    if not {"AA off", "AM1 +R3", "AM2 +R3"} <= methods:
        return fail(f"the quick sweep has methods {sorted(methods)}, not AA off, AM1 and AM2")
    svg = ET.parse(os.path.join(out, f"{scene}.svg")).getroot()
    texts = {e.get("id"): "".join(e.itertext()) for e in svg.iter("{http://www.w3.org/2000/svg}text")}
    if "(s" not in texts.get("x-label", "") or "MSE" not in texts.get("y-label", ""):
        return fail(f"the chart's axes are not labelled: {texts.get('x-label')!r}, "
                    f"{texts.get('y-label')!r}")
    with open(os.path.join(out, "bench.json")) as f:
        doc = json.load(f)
    ratio = doc["sdl"]["scenes"][scene]["speed_ratio"]
    if not isinstance(ratio, (int, float)) or not math.isfinite(ratio) or ratio <= 0:
        return fail(f"speed ratio {ratio!r} is not a positive finite number")
    trace = doc["sdl"]["scenes"][scene]["trace_speed_ratio"]
    if not isinstance(trace, (int, float)) or not math.isfinite(trace) or trace <= 0:
        return fail(f"trace-time speed ratio {trace!r} is not a positive finite number")
    page = open(os.path.join(out, "index.html")).read()
    if f"{scene}.svg" not in page:
        return fail("index.html does not show the chart")
    if "ratio (trace)" not in page:
        return fail("index.html has no trace-time ratio column")
    auto_rows = [row for row in rows if row["setting"] == "auto"]
    skipped = [name for name, _ in doc["sdl"].get("skipped", [])]
    if not auto_rows and "auto" not in skipped:
        return fail("no auto row, and the bench does not say it skipped it")
    if auto_rows and doc["sdl"]["scenes"][scene]["auto"] is None:
        return fail("an auto row but no auto figure")
    print(f"PASS: {len(rows)} rows, speed ratio {ratio:.2f}x (wall), {trace:.2f}x (trace)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

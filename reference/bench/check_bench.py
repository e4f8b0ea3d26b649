#!/usr/bin/env python3
# The ctest of `lucent bench` (label bench): one quick run on one small scene,
# then checks that the outputs exist and make sense. Exit 77 (skip) without
# povray.
"""check_bench.py LUCENT OUT [SCENE]: run `lucent bench --quick` and check its files."""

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


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    lucent, out = sys.argv[1], sys.argv[2]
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
    svg = ET.parse(os.path.join(out, f"{scene}.svg")).getroot()
    texts = {e.get("id"): "".join(e.itertext()) for e in svg.iter("{http://www.w3.org/2000/svg}text")}
    if "(s" not in texts.get("x-label", "") or "MSE" not in texts.get("y-label", ""):
        return fail(f"the chart's axes are not labelled: {texts.get('x-label')!r}, "
                    f"{texts.get('y-label')!r}")
    with open(os.path.join(out, "bench.json")) as f:
        doc = json.load(f)
    ratio = doc["scenes"][scene]["speed_ratio"]
    if not isinstance(ratio, (int, float)) or not math.isfinite(ratio) or ratio <= 0:
        return fail(f"speed ratio {ratio!r} is not a positive finite number")
    if f"{scene}.svg" not in open(os.path.join(out, "index.html")).read():
        return fail("index.html does not show the chart")
    print(f"PASS: {len(rows)} rows, speed ratio {ratio:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())

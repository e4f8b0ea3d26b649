#!/usr/bin/env python3
# The ctest of the mesh throughput harness (label bench): runs bench_mesh on a
# small mesh and checks that its JSON record is sane: both programs traced
# every ray set at a positive rate and found the same hits at the same
# distances. No speed is asserted (the bench measures speed).
"""check_bench_mesh.py BENCH_MESH OUT: run bench_mesh small and check its record."""

import json
import math
import os
import subprocess
import sys


def fail(message):
    print(f"FAIL: {message}")
    return 1


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    harness, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    record = os.path.join(out, "bench_mesh.json")
    if os.path.exists(record):
        os.remove(record)
    r = subprocess.run([harness, "--triangles", "20000", "--width", "160", "--height", "120",
                        "--repeats", "2", "--json", record])
    if r.returncode != 0:
        return fail(f"bench_mesh exited with {r.returncode}")
    with open(record) as f:
        doc = json.load(f)
    if not doc.get("triangles", 0) >= 10000:
        return fail(f"the mesh has {doc.get('triangles')} triangles, not about 20000")
    kinds = [row["rays"] for row in doc["rows"]]
    if kinds != ["camera", "secondary"]:
        return fail(f"ray sets {kinds}, not camera and secondary")
    for row in doc["rows"]:
        name = row["rays"]
        if row["count"] != 160 * 120:
            return fail(f"{name}: {row['count']} rays, not {160 * 120}")
        for key in ("bare_mrays", "lucent_mrays", "surface_mrays"):
            if not (math.isfinite(row[key]) and row[key] > 0):
                return fail(f"{name}: {key} = {row[key]!r} is not a positive rate")
        if not 0 < row["bare_hits"] < row["count"]:
            return fail(f"{name}: {row['bare_hits']} hits of {row['count']}: the rays should "
                        "hit the mesh and miss it")
        if not row["bare_hits"] == row["lucent_hits"] == row["surface_hits"]:
            return fail(f"{name}: hit counts differ: bare {row['bare_hits']}, Lucent "
                        f"{row['lucent_hits']}, with surface {row['surface_hits']}")
        if not math.isclose(row["bare_t_sum"], row["lucent_t_sum"], rel_tol=1e-6):
            return fail(f"{name}: hit distances differ: sums {row['bare_t_sum']} and "
                        f"{row['lucent_t_sum']}")
    rates = ", ".join(f"{row['rays']} {row['lucent_mrays']:.2f}/{row['bare_mrays']:.2f}"
                      for row in doc["rows"])
    print(f"PASS: Lucent/bare Mrays/s {rates}; hit counts equal")
    return 0


if __name__ == "__main__":
    sys.exit(main())

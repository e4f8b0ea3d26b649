#!/usr/bin/env python3
# The Cycles reference suite: its scene list, the per-scene check that ctest
# runs (Lucent's path tracer against the committed Cycles EXR), and the
# harness self-test (Cycles against Cycles, and a perturbed image).
"""Lucent's Cycles reference suite (reference/cycles).

  check.py list                               scene names, one per line
  check.py check NAME [--lucent BIN] [--out DIR] [--spp N] [--reference gltf|principled]
                                              render NAME with Lucent's path tracer and
                                              compare with refs/NAME.exr (what ctest runs;
                                              --reference principled: with
                                              refs/principled/NAME.exr, for the figures only)
  check.py selftest [--lucent BIN] [--out DIR] [--spp N] [NAME...]
                                              validate the statistic without Lucent's
                                              renderer: Cycles at another seed and N spp
                                              must pass, a perturbed reference must fail

The statistic: both images are box-averaged over BLOCK x BLOCK pixel squares
(4 x 4: 200x150 becomes 50x38), then the relative L1 error
sum |lucent - cycles| / sum |cycles| over all R, G, B values (lucent diff
--block 4 --fail-relative TOL). Averaging 16 pixels cuts Monte Carlo noise
by about 4, so a moderate sample count (CI_SPP) is enough. TOLERANCE holds
each scene's bar and README.md says where it comes from. The references are
Cycles with the glTF BRDF built from nodes (render_cycles.py --brdf gltf);
refs/principled/ holds Cycles with the importer's Principled BSDF, compared
for the record only. A scene listed in known-differences must stay within
its recorded figure and fails once it meets the bar (then remove it).
Lucent gets the depth limits Cycles was given (BOUNCES, not Cycles' defaults).
Exit status: 0 pass, 1 fail, 77 skipped (no reference, or this Lucent has no
path tracer / glTF importer yet), 2 usage or setup error.
"""

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(HERE))
SIDECAR = os.path.join(HERE, "scenes.json")
REF_DIR = os.path.join(HERE, "refs")
PRINCIPLED_DIR = os.path.join(REF_DIR, "principled")
KNOWN_DIFFERENCES = os.path.join(HERE, "known-differences")
SKIP = 77
BLOCK = 4
CI_SPP = 64
# Relative L1 bar per scene (4x4 blocks): Lucent's measured error at CI_SPP
# against the glTF-BRDF reference plus a margin, max(1.5 x, + 0.02), never
# above 0.06. See README.md, "The statistic and the tolerance".
TOLERANCE = {
    "area": 0.035,      # measured 0.0145
    "cornell": 0.040,   # measured 0.0196 (0.0255 before the grazing shadow-ray fix)
    "glass": 0.024,     # measured 0.0039
    "spheres": 0.033,   # measured 0.0129
    "textured": 0.032,  # measured 0.0120
}
# The perturbation the self-test applies to a reference: 10% brighter (a
# relative L1 of 0.1); it must fail every bar.
PERTURB = "1.1"
# The path depth limits render_cycles.py gives Cycles (not Cycles' defaults).
BOUNCES = ["--max-bounces", "16", "--max-diffuse", "8", "--max-glossy", "8",
           "--max-transmission", "16", "--max-transparent", "8"]
# Lucent's message for a scene format it cannot load yet (before the glTF importer).
NO_IMPORTER = "no importer for this file type"


class CheckError(Exception):
    pass


def scenes():
    with open(SIDECAR) as f:
        return json.load(f)["scenes"]


def scene(name):
    all_scenes = scenes()
    if name not in all_scenes:
        raise CheckError(f"no scene named '{name}' (see check.py list)")
    return all_scenes[name]


def reference(name, brdf="gltf"):
    return os.path.join(REF_DIR if brdf == "gltf" else PRINCIPLED_DIR, name + ".exr")


def load_known_differences(path=KNOWN_DIFFERENCES):
    """{scene: {"relative_l1": limit, "reason": text}} from known-differences:
    one scene a line, `NAME  RELATIVE_L1  reason`, '#' comments."""
    known = {}
    if not os.path.exists(path):
        return known
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            words = line.split(None, 2)
            try:
                if len(words) < 3:
                    raise ValueError("expected NAME RELATIVE_L1 reason")
                limit = float(words[1])
            except ValueError as e:
                raise CheckError(f"{path}:{number}:1: error: {e}")
            if words[0] in known:
                raise CheckError(f"{path}:{number}:1: error: {words[0]} is listed twice")
            known[words[0]] = {"relative_l1": limit, "reason": words[2]}
    return known


def verdict(name, d, known):
    """('pass' | 'known' | 'fail', why) for lucent diff results d."""
    rel = d["relative_l1"]
    k = known.get(name)
    if k is None:
        return ("pass", "") if d["pass"] else ("fail", "")
    if d["pass"]:
        return "fail", (f"meets the bar {TOLERANCE[name]} but is listed in "
                        f"{os.path.relpath(KNOWN_DIFFERENCES, REPO_ROOT)}: remove it there")
    if rel is None or rel > k["relative_l1"]:
        return "fail", f"worse than its known-difference figure {k['relative_l1']}"
    return "known", f"known difference within {k['relative_l1']}: {k['reason']}"


def env_options(entry):
    env = entry.get("environment", {"type": "none"})
    kind = env.get("type", "none")
    if kind == "none":
        return ["--env-color", "0,0,0"]
    if kind == "color":
        return ["--env-color", ",".join(repr(float(c)) for c in env["color"])]
    if kind == "hdr":
        return ["--env", os.path.join(HERE, "scenes", env["file"]),
                "--env-strength", repr(float(env.get("strength", 1.0)))]
    raise CheckError(f"unknown environment type '{kind}' in scenes.json")


def lucent_command(lucent, name, entry, out_exr, spp):
    return ([lucent, "render", os.path.join(HERE, entry["file"]), "--integrator", "path",
             "--spp", str(spp), "--width", str(entry["width"]), "--height", str(entry["height"])]
            + BOUNCES + env_options(entry) + ["-o", out_exr])


def missing_options(lucent, cmd):
    """The options of cmd that `lucent render --help` does not list (a Lucent
    from before the path tracer or the environment options)."""
    r = subprocess.run([lucent, "render", "--help"], capture_output=True, text=True)
    words = set((r.stdout + r.stderr).replace(",", " ").split())
    return [a for a in cmd if a.startswith("--") and a not in words]


def diff(lucent, test_exr, ref_exr, tolerance, heatmap=None):
    cmd = [lucent, "diff", test_exr, ref_exr, "--json", "--block", str(BLOCK),
           "--fail-relative", repr(tolerance)]
    if heatmap:
        cmd += ["--heatmap", heatmap]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, 1):
        raise CheckError(f"lucent diff failed: {r.stderr.strip()}")
    return json.loads(r.stdout)


def figures(d):
    rel = d["relative_l1"]
    rel_text = "inf" if rel is None else f"{rel:.4f}"
    return (f"relative L1 {rel_text} ({BLOCK}x{BLOCK} blocks), mean relative "
            f"{d['mean_relative']:.4f}, bias {d['bias']:+.4f}")


def render_lucent(lucent, name, entry, out_exr, spp):
    """Renders with Lucent; returns ({seconds, cpu_seconds}, None) or (None, failure)."""
    if os.path.exists(out_exr):
        os.remove(out_exr)
    cmd = lucent_command(lucent, name, entry, out_exr, spp)
    t0 = time.time()
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run(cmd, capture_output=True, text=True)
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    seconds = time.time() - t0
    if r.returncode != 0 or not os.path.exists(out_exr):
        return None, (f"lucent exited with {r.returncode}\n{' '.join(cmd)}\n"
                      f"{(r.stderr or r.stdout)[-3000:]}")
    cpu = (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)
    return {"seconds": seconds, "cpu_seconds": cpu}, None


def check(args):
    entry = scene(args.name)
    ref = reference(args.name, args.reference)
    if not os.path.exists(ref):
        print(f"SKIP {args.name}: no reference {ref} (run reference/cycles/regenerate.sh)")
        return SKIP
    out_dir = args.out or os.path.join(REPO_ROOT, "build", "reference", "cycles", "check")
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, args.name + ".exr")
    heat = os.path.join(out_dir, args.name + "_heat.png")
    spp = args.spp or CI_SPP
    missing = missing_options(args.lucent, lucent_command(args.lucent, args.name, entry, out, spp))
    if missing:
        print(f"SKIP {args.name}: `lucent render --help` has no {', '.join(missing)} yet")
        return SKIP
    timing, failure = render_lucent(args.lucent, args.name, entry, out, spp)
    if failure and NO_IMPORTER in failure:
        print(f"SKIP {args.name}: this Lucent cannot load glTF yet:\n{failure}")
        return SKIP
    if failure:
        print(f"FAIL {args.name}: {failure}")
        return 1
    tol = TOLERANCE[args.name]
    d = diff(args.lucent, out, ref, tol, heat)
    if args.reference == "gltf":
        status, why = verdict(args.name, d, load_known_differences())
    else:
        status, why = ("pass" if d["pass"] else "fail"), "Principled reference, for the record"
    print(f"{status.upper()} {args.name}: {figures(d)}; bar {tol}{'; ' + why if why else ''}; "
          f"lucent {spp} spp in {timing['seconds']:.1f} s ({timing['cpu_seconds']:.1f} s CPU)\n"
          f"  lucent: {out}\n  cycles: {ref}\n  heatmap: {heat}")
    return 1 if status == "fail" else 0


def selftest(args):
    blender = shutil.which("blender")
    if blender is None:
        print("SKIP selftest: blender is not on PATH")
        return SKIP
    out_dir = args.out or os.path.join(REPO_ROOT, "build", "reference", "cycles", "selftest")
    os.makedirs(out_dir, exist_ok=True)
    spp = args.spp or CI_SPP
    ok = True
    for name in args.names or sorted(scenes()):
        ref = reference(name)
        if not os.path.exists(ref):
            print(f"SKIP {name}: no reference {ref}")
            continue
        tol = TOLERANCE[name]
        other = os.path.join(out_dir, f"{name}_seed1_{spp}spp.exr")
        t0 = time.time()
        r = subprocess.run([blender, "-b", "--factory-startup", "--python",
                            os.path.join(HERE, "render_cycles.py"), "--",
                            os.path.join(HERE, "scenes", name + ".glb"), other,
                            "--spp", str(spp), "--seed", "1", "--brdf", "gltf"],
                           capture_output=True, text=True)
        seconds = time.time() - t0
        if r.returncode != 0 or not os.path.exists(other):
            raise CheckError(f"render_cycles.py failed on {name}:\n{r.stdout[-2000:]}")
        d = diff(args.lucent, other, ref, tol)
        perturbed = os.path.join(out_dir, f"{name}_perturbed.exr")
        p = subprocess.run(["oiiotool", ref, "--mulc", PERTURB, "-d", "half", "-o", perturbed],
                           capture_output=True, text=True)
        if p.returncode != 0:
            raise CheckError(f"oiiotool failed: {p.stderr.strip()}")
        dp = diff(args.lucent, perturbed, ref, tol)
        verdict = "ok" if d["pass"] and not dp["pass"] else "WRONG"
        ok = ok and verdict == "ok"
        print(f"{verdict} {name}: Cycles seed 1 at {spp} spp ({seconds:.1f} s): {figures(d)} "
              f"-> {'pass' if d['pass'] else 'fail'}; perturbed x({PERTURB}): {figures(dp)} "
              f"-> {'pass' if dp['pass'] else 'fail'}; bar {tol}", flush=True)
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("list")
    default_lucent = os.path.join(REPO_ROOT, "build", "bin", "lucent")
    p = sub.add_parser("check")
    p.add_argument("name")
    p.add_argument("--lucent", default=default_lucent)
    p.add_argument("--out")
    p.add_argument("--spp", type=int)
    p.add_argument("--reference", choices=("gltf", "principled"), default="gltf")
    p = sub.add_parser("selftest")
    p.add_argument("names", nargs="*")
    p.add_argument("--lucent", default=default_lucent)
    p.add_argument("--out")
    p.add_argument("--spp", type=int)
    args = ap.parse_args()
    try:
        if args.command == "list":
            for name in sorted(scenes()):
                print(name)
            return 0
        if not os.path.exists(args.lucent):
            raise CheckError(f"{args.lucent} is not built")
        return {"check": check, "selftest": selftest}[args.command](args)
    except CheckError as e:
        print(f"check.py: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
# The POV-Ray reference suite: its scene catalogue, the known differences, the
# per-scene check that ctest runs, and regeneration of POV-Ray's references.
"""Lucent's POV-Ray 3.7 reference suite (reference/pov).

  suite.py list [--cases]                  scene names (or NAME[_aa] cases, one per line)
  suite.py check CASE [--lucent BIN]       render CASE with Lucent, compare with the
                                           committed POV-Ray image (what ctest runs)
  suite.py regenerate [NAME...]            render the POV-Ray references again
                                           (all scenes, or the ones named)

Scenes come from three places:
  scenes/*.pov      hand-written scenes (scenes/*.inc are their shared parts)
  ../scenes/*.pov   the scenes that also have a C++ twin (reference/scenes)
  blender/*.pov     exported by Blender 3.4's render_povray (blender/export.sh)
  examples.txt      POV-Ray's own sample scenes, used where povray-examples is
                    installed (/usr/share/povray-3.7/scenes), never copied
A line `// suite: aa` in a scene's first 10 lines (or `aa` after an
examples.txt entry) adds an antialiased case NAME_aa.

Each case is rendered at 320x240 from the scene's own folder, POV-Ray's way:
  NAME     povray -A -J        lucent SCENE +W320 +H240 -A
  NAME_aa  povray +A0.3 +AM1 +R3 -J      lucent ... +A0.3 +AM1 +R3 -J
References: povray/NAME.png and povray/NAME_aa.png (committed).
The bar: PSNR >= 40 dB and at most 0.5% of pixels more than 2/255 off.
A case listed in known-differences must stay within its recorded figures
(PSNR no more than 1 dB lower, no more than 1.25x the pixels over 2/255
plus 0.1 percentage points); a listed case that meets the bar fails too,
so that the list only shrinks.
Exit status of check: 0 pass, 1 fail, 77 skipped (the sample scene or the
reference is not installed).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

SUITE_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(SUITE_DIR))
REF_DIR = os.path.join(SUITE_DIR, "povray")
SAMPLES = "/usr/share/povray-3.7/scenes"
KNOWN_DIFFERENCES = os.path.join(SUITE_DIR, "known-differences")
WIDTH, HEIGHT = 320, 240
MIN_PSNR = 40.0
MAX_PIXELS_OVER_2 = 0.005
SKIP = 77

NOAA_SWITCHES = ["-A", "-J"]
AA_SWITCHES = ["+A0.3", "+AM1", "+R3", "-J"]


class SuiteError(Exception):
    pass


def scene_header_flags(path):
    flags = set()
    with open(path, errors="replace") as f:
        for _ in range(10):
            line = f.readline()
            if line.startswith("// suite:"):
                flags.update(line[len("// suite:"):].split())
    return flags


def catalogue():
    """All scenes: dicts with name, pov (absolute path), origin, aa, installed."""
    scenes = []
    for origin, folder in (("scenes", os.path.join(SUITE_DIR, "scenes")),
                           ("twins", os.path.join(REPO_ROOT, "reference", "scenes")),
                           ("blender", os.path.join(SUITE_DIR, "blender"))):
        if not os.path.isdir(folder):
            continue
        for f in sorted(os.listdir(folder)):
            if f.endswith(".pov"):
                path = os.path.join(folder, f)
                scenes.append({"name": f[:-4], "pov": path, "origin": origin,
                               "aa": "aa" in scene_header_flags(path), "installed": True})
    with open(os.path.join(SUITE_DIR, "examples.txt")) as f:
        for lineno, line in enumerate(f, 1):
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            if len(words) < 2:
                raise SuiteError(f"examples.txt:{lineno}: expected 'NAME RELATIVE_PATH [aa]'")
            path = os.path.join(SAMPLES, words[1])
            scenes.append({"name": words[0], "pov": path, "origin": "examples",
                           "aa": "aa" in words[2:], "installed": os.path.isfile(path)})
    names = [s["name"] for s in scenes]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SuiteError(f"scene names used twice: {', '.join(sorted(dup))}")
    return scenes


def cases(scenes):
    out = []
    for s in scenes:
        out.append({"case": s["name"], "scene": s, "aa": False})
        if s["aa"]:
            out.append({"case": s["name"] + "_aa", "scene": s, "aa": True})
    return out


def find_case(name):
    for c in cases(catalogue()):
        if c["case"] == name:
            return c
    raise SuiteError(f"no suite case named '{name}' (see suite.py list --cases)")


def load_known_differences(path=KNOWN_DIFFERENCES):
    """CASE -> {psnr, pixels_over_2_pct, reason}: lines 'CASE PSNR PCT% reason...'."""
    known = {}
    if not os.path.exists(path):
        return known
    with open(path) as f:
        for lineno, line in enumerate(f, 1):
            text = line.strip()
            if not text or text.startswith("#"):
                continue
            words = text.split(None, 3)
            try:
                if len(words) < 4 or not words[2].endswith("%"):
                    raise ValueError
                psnr = float("inf") if words[1] == "inf" else float(words[1])
                known[words[0]] = {"psnr": psnr, "pixels_over_2_pct": float(words[2][:-1]),
                                   "reason": words[3]}
            except ValueError:
                raise SuiteError(f"{path}:{lineno}: expected 'CASE PSNR_DB PIXELS_OVER_2% reason', "
                                 f"got '{text}'")
    return known


def povray_command(case, out_png, threads=None):
    sw = AA_SWITCHES if case["aa"] else NOAA_SWITCHES
    cmd = ["povray", "-D", "-V", "+FN8", f"+W{WIDTH}", f"+H{HEIGHT}"] + sw
    if threads:
        cmd.append(f"+WT{threads}")
    return cmd + [f"+I{os.path.basename(case['scene']['pov'])}", f"+O{out_png}"]


def lucent_command(lucent, case, out_png, threads=None, extra=()):
    sw = AA_SWITCHES if case["aa"] else NOAA_SWITCHES
    cmd = [lucent, case["scene"]["pov"], f"+W{WIDTH}", f"+H{HEIGHT}"] + sw
    if threads:
        cmd.append(f"+WT{threads}")
    return cmd + list(extra) + [f"+O{out_png}"]


def reference_png(case):
    return os.path.join(REF_DIR, case["case"] + ".png")


def diff(lucent, ref, png, heatmap=None):
    cmd = [lucent, "diff", ref, png, "--json"]
    if heatmap:
        cmd += ["--heatmap", heatmap]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SuiteError(f"lucent diff failed: {r.stderr.strip()}")
    return json.loads(r.stdout)


def meets_bar(d):
    return (d["psnr"] is None or d["psnr"] >= MIN_PSNR) and d["pixels_over_2"] <= MAX_PIXELS_OVER_2


def verdict(case_name, d, known):
    """('pass'|'known'|'fail', message) for diff results d."""
    psnr = float("inf") if d["psnr"] is None else d["psnr"]
    pct = 100.0 * d["pixels_over_2"]
    figures = f"PSNR {psnr:.2f} dB, {pct:.3f}% of pixels over 2/255, max {d['max_abs'] * 255:.1f}/255"
    k = known.get(case_name)
    if meets_bar(d):
        if k:
            return "fail", (f"{figures}: meets the bar now, so remove '{case_name}' from "
                            "reference/pov/known-differences")
        return "pass", figures
    if not k:
        return "fail", (f"{figures}: below the bar (PSNR >= {MIN_PSNR} dB, <= "
                        f"{100 * MAX_PIXELS_OVER_2}% of pixels over 2/255)")
    if psnr < k["psnr"] - 1.0 or pct > 1.25 * k["pixels_over_2_pct"] + 0.1:
        return "fail", (f"{figures}: worse than the known difference recorded "
                        f"(PSNR {k['psnr']} dB, {k['pixels_over_2_pct']}%)")
    return "known", f"{figures}: known difference ({k['reason']})"


def check(args):
    case = find_case(args.case)
    scene = case["scene"]
    if not scene["installed"]:
        print(f"SKIP {args.case}: {scene['pov']} is not installed (Debian package povray-examples)")
        return SKIP
    ref = reference_png(case)
    if not os.path.exists(ref):
        print(f"FAIL {args.case}: no reference {ref} (run reference/pov/regenerate.sh "
              f"{scene['name']})")
        return 1
    out_dir = args.out or os.path.join(REPO_ROOT, "build", "reference", "pov", "check")
    os.makedirs(out_dir, exist_ok=True)
    png = os.path.join(out_dir, args.case + ".png")
    heat = os.path.join(out_dir, args.case + "_heat.png")
    if os.path.exists(png):
        os.remove(png)
    cmd = lucent_command(args.lucent, case, png)
    r = subprocess.run(cmd, cwd=os.path.dirname(scene["pov"]), capture_output=True, text=True)
    if r.returncode != 0 or not os.path.exists(png):
        print(f"FAIL {args.case}: lucent exited with {r.returncode}\n{' '.join(cmd)}\n"
              f"{r.stderr[-3000:]}")
        return 1
    d = diff(args.lucent, ref, png, heat)
    status, message = verdict(args.case, d, load_known_differences())
    print(f"{status.upper()} {args.case}: {message}\n  lucent: {png}\n  povray: {ref}\n"
          f"  heatmap: {heat}")
    return 1 if status == "fail" else 0


def regenerate(args):
    if shutil.which("povray") is None:
        raise SuiteError("povray is not on PATH (Debian: apt-get install povray povray-includes)")
    wanted = set(args.names)
    chosen = [c for c in cases(catalogue())
              if not wanted or c["scene"]["name"] in wanted or c["case"] in wanted]
    known = {c["scene"]["name"] for c in chosen} | {c["case"] for c in chosen}
    if wanted - known:
        raise SuiteError(f"no such scene: {', '.join(sorted(wanted - known))}")
    os.makedirs(REF_DIR, exist_ok=True)
    for c in chosen:
        scene = c["scene"]
        if not scene["installed"]:
            print(f"skip {c['case']}: {scene['pov']} is not installed")
            continue
        with tempfile.TemporaryDirectory() as tmp:
            png = os.path.join(tmp, "out.png")
            r = subprocess.run(povray_command(c, png), cwd=os.path.dirname(scene["pov"]),
                               capture_output=True, text=True, errors="replace")
            if r.returncode != 0 or not os.path.exists(png):
                raise SuiteError(f"povray failed on {scene['pov']}:\n{r.stderr[-2000:]}")
            shutil.move(png, reference_png(c))
        print(f"povray -> {os.path.relpath(reference_png(c), REPO_ROOT)}", flush=True)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("list")
    p.add_argument("--cases", action="store_true")
    p = sub.add_parser("check")
    p.add_argument("case")
    p.add_argument("--lucent", default=os.path.join(REPO_ROOT, "build", "bin", "lucent"))
    p.add_argument("--out")
    p = sub.add_parser("regenerate")
    p.add_argument("names", nargs="*")
    args = ap.parse_args()
    try:
        if args.command == "list":
            for c in (cases(catalogue()) if args.cases else catalogue()):
                print(c["case"] if args.cases else c["name"])
            return 0
        return {"check": check, "regenerate": regenerate}[args.command](args)
    except SuiteError as e:
        print(f"suite.py: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

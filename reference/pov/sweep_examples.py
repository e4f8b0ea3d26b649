#!/usr/bin/env python3
# Sweeps every POV-Ray sample scene (Debian povray-examples) through real
# POV-Ray 3.7 and Lucent and counts how many parse, render and match.
"""Every installed POV-Ray sample scene, rendered by POV-Ray and by Lucent.

  reference/pov/sweep_examples.py povray  [--out DIR] [--only SUBSTR]
  reference/pov/sweep_examples.py lucent  [--out DIR] [--lucent BIN] [--only SUBSTR]
  reference/pov/sweep_examples.py summary [--out DIR]

`povray` renders each scene (from its own folder, as POV-Ray needs) at
320x240 -A -J into DIR/povray/, with a time limit, and records its status.
It keeps images it already has unless --force. `lucent` renders each scene
with `lucent SCENE.pov +W320 +H240 -A` (the povray-style command line) and
compares with POV-Ray's image by `lucent diff` against the suite's bar
(PSNR >= 40 dB, at most 0.5% of pixels more than 2/255 off). `summary`
prints the counts and the reasons for failure (Lucent's first error line,
or the features it warned were not rendered) and writes DIR/summary.json.
Default DIR: build/reference/examples.
"""

import argparse
import collections
import json
import os
import re
import subprocess
import sys
import time

SCRIPT_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(SCRIPT_DIR))
SAMPLES = "/usr/share/povray-3.7/scenes"
WIDTH, HEIGHT = 320, 240
MIN_PSNR, MAX_PIXELS_OVER_2 = 40.0, 0.005


def scene_list(only):
    out = []
    for root, _dirs, files in os.walk(SAMPLES):
        for f in files:
            if f.endswith(".pov"):
                rel = os.path.relpath(os.path.join(root, f), SAMPLES)
                if not only or only in rel:
                    out.append(rel)
    return sorted(out)


def key_of(rel):
    return rel[:-4].replace("/", "__")


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def save_json(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
    os.replace(tmp, path)


def run(cmd, cwd, timeout):
    t0 = time.perf_counter()
    try:
        r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, errors="replace", timeout=timeout)
        return r.returncode, r.stdout, time.perf_counter() - t0
    except subprocess.TimeoutExpired as e:
        text = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        return None, text, time.perf_counter() - t0


def sweep_povray(args):
    out = os.path.join(args.out, "povray")
    os.makedirs(out, exist_ok=True)
    status_path = os.path.join(args.out, "povray.json")
    status = load_json(status_path)
    for rel in scene_list(args.only):
        key = key_of(rel)
        png = os.path.join(out, key + ".png")
        if not args.force and key in status and (status[key]["ok"] is False or os.path.exists(png)):
            continue
        scene = os.path.join(SAMPLES, rel)
        cmd = ["povray", "-D", "-V", "+FN8", f"+W{WIDTH}", f"+H{HEIGHT}", "-A", "-J",
               f"+WT{args.threads}", f"+I{os.path.basename(scene)}", f"+O{png}"]
        rc, text, secs = run(cmd, os.path.dirname(scene), args.timeout)
        ok = rc == 0 and os.path.exists(png)
        status[key] = {"rel": rel, "ok": ok, "seconds": round(secs, 3),
                       "reason": None if ok else ("timeout" if rc is None else
                                                  last_error(text, "povray"))}
        save_json(status_path, status)
        print(f"povray {'ok  ' if ok else 'FAIL'} {secs:7.2f}s {rel}", flush=True)


def last_error(text, who):
    lines = [l for l in text.splitlines() if l.strip()]
    for l in lines:
        if "error" in l.lower():
            return l.strip()[:200]
    return (lines[-1].strip()[:200] if lines else f"{who} exited without output")


WARNING_RE = re.compile(r"warning: (.*?) (?:is|are) not (?:supported|rendered)")


def sweep_lucent(args):
    out = os.path.join(args.out, "lucent")
    os.makedirs(out, exist_ok=True)
    pov_status = load_json(os.path.join(args.out, "povray.json"))
    status_path = os.path.join(args.out, "lucent.json")
    status = {} if args.force else load_json(status_path)
    for rel in scene_list(args.only):
        key = key_of(rel)
        scene = os.path.join(SAMPLES, rel)
        png = os.path.join(out, key + ".png")
        if os.path.exists(png):
            os.remove(png)
        cmd = [args.lucent, scene, f"+W{WIDTH}", f"+H{HEIGHT}", "-A", f"+O{png}",
               f"+WT{args.threads}"]
        rc, text, secs = run(cmd, os.path.dirname(scene), args.timeout)
        warnings = sorted(set(m.group(1) for m in WARNING_RE.finditer(text)))
        entry = {"rel": rel, "seconds": round(secs, 3), "warnings": warnings}
        if rc is None:
            entry.update(stage="render", ok=False, reason="timeout")
        elif rc != 0 or not os.path.exists(png):
            parsed = "error" in text and re.search(r"\.(pov|inc|mcr):\d+:\d+: error", text)
            entry.update(stage="parse" if parsed or rc == 2 else "render", ok=False,
                         reason=last_error(text, "lucent"))
        else:
            entry.update(stage="rendered", ok=True, reason=None)
            pov = pov_status.get(key)
            ref = os.path.join(args.out, "povray", key + ".png")
            if pov and pov["ok"] and os.path.exists(ref):
                r = subprocess.run([args.lucent, "diff", ref, png, "--json"],
                                   capture_output=True, text=True)
                if r.returncode == 0:
                    d = json.loads(r.stdout)
                    entry["psnr"] = d["psnr"]
                    entry["pixels_over_2"] = d["pixels_over_2"]
                    entry["match"] = ((d["psnr"] is None or d["psnr"] >= MIN_PSNR) and
                                      d["pixels_over_2"] <= MAX_PIXELS_OVER_2)
                else:
                    entry["match"] = False
                    entry["diff_error"] = r.stderr.strip()[:200]
        status[key] = entry
        save_json(status_path, status)
        tag = ("MATCH" if entry.get("match") else "diff " if entry["ok"] else
               entry["stage"][:5].upper())
        print(f"lucent {tag} {secs:7.2f}s {rel} {entry.get('psnr') or ''} {entry['reason'] or ''}",
              flush=True)


def summary(args):
    pov = load_json(os.path.join(args.out, "povray.json"))
    luc = load_json(os.path.join(args.out, "lucent.json"))
    total = len(scene_list(None))
    parse_fail = [v for v in luc.values() if v["stage"] == "parse"]
    render_fail = [v for v in luc.values() if v["stage"] == "render"]
    rendered = [v for v in luc.values() if v["ok"]]
    pov_ok = {k for k, v in pov.items() if v["ok"]}
    comparable = [v for k, v in luc.items() if v["ok"] and k in pov_ok]
    matches = [v for v in comparable if v.get("match")]
    reasons = collections.Counter()
    for v in parse_fail + render_fail:
        reasons[re.sub(r"^.*?error: ", "", v["reason"] or "?")[:90]] += 1
    unrendered = collections.Counter(w for v in comparable if not v.get("match")
                                     for w in v["warnings"])
    out = {
        "scenes": total, "povray_renders": len(pov_ok), "lucent_swept": len(luc),
        "parse_ok": len(luc) - len(parse_fail), "parse_failures": len(parse_fail),
        "render_ok": len(rendered), "render_failures": len(render_fail),
        "compared": len(comparable), "match": len(matches),
        "matching_scenes": sorted(v["rel"] for v in matches),
        "failure_reasons": reasons.most_common(),
        "warned_features_in_mismatches": unrendered.most_common(),
        "mismatch_no_warning": sorted(v["rel"] for v in comparable
                                      if not v.get("match") and not v["warnings"]),
    }
    save_json(os.path.join(args.out, "summary.json"), out)
    print(f"{total} sample scenes; POV-Ray rendered {len(pov_ok)}.")
    print(f"Lucent: {out['parse_ok']} parse, {len(rendered)} render, "
          f"{len(matches)} of {len(comparable)} comparable match the bar.")
    print("Failure reasons (parse or render):")
    for r, n in reasons.most_common(25):
        print(f"  {n:4d}  {r}")
    print("Features warned about in scenes that do not match:")
    for r, n in unrendered.most_common(25):
        print(f"  {n:4d}  {r}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("phase", choices=["povray", "lucent", "summary"])
    ap.add_argument("--out", default=os.path.join(REPO_ROOT, "build", "reference", "examples"))
    ap.add_argument("--lucent", default=os.path.join(REPO_ROOT, "build", "bin", "lucent"))
    ap.add_argument("--only", help="only scenes whose path contains this")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--force", action="store_true", help="render again what is already there")
    args = ap.parse_args()
    if not os.path.isdir(SAMPLES):
        sys.exit(f"sweep_examples.py: {SAMPLES} is missing (Debian package povray-examples)")
    os.makedirs(args.out, exist_ok=True)
    {"povray": sweep_povray, "lucent": sweep_lucent, "summary": summary}[args.phase](args)


if __name__ == "__main__":
    main()

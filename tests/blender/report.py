#!/usr/bin/env python3
"""The Blender addon's page of the reference report (`make reference-report`).

Reads what the headless-Blender tests (`ctest -L blender`) left in
build/tests/blender/out/TEST/figures.json (written by harness.py whether a
test passed or failed: its status, its FIGURE lines and its images) and
writes OUT/index.html: for every comparison (Lucent through the addon against
Cycles, and Lucent's Whitted against Blender's render_povray export rendered
by POV-Ray) the two images side by side with the error heatmap and the
figures, then a table of the robustness figures (cancel, memory, library
errors, bad material, export speed, animation). EXRs are shown tone-mapped
to sRGB PNG (oiiotool, values clipped at 1). Runs outside Blender.

Usage: tests/blender/report.py [--results build/tests/blender/out]
                               [--out build/reference/blender/report]
"""

import argparse
import datetime
import html
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def load_results(folder):
    """{test name: figures.json contents} for every test folder that has one."""
    results = {}
    if not os.path.isdir(folder):
        return results
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name, "figures.json")
        if os.path.isfile(path):
            with open(path) as f:
                results[name] = json.load(f)
    return results


def as_png(src, out_dir, stem):
    """A PNG of image `src` under out_dir (EXR tone-mapped), its name, or None."""
    if not src or not os.path.isfile(src):
        return None
    png = stem + ".png"
    dst = os.path.join(out_dir, png)
    if src.endswith(".png"):
        shutil.copyfile(src, dst)
        return png
    r = subprocess.run(["oiiotool", src, "--ch", "R,G,B", "--colorconvert", "linear", "sRGB",
                        "-d", "uint8", "-o", dst], capture_output=True, text=True)
    return png if r.returncode == 0 else None


def comparison_rows(results, out_dir):
    rows = []
    for name, r in results.items():
        imgs = r.get("images", {})
        if not imgs:
            continue
        kind = "Cycles" if name.startswith("cycles.") else "POV-Ray"
        pngs = {k: as_png(imgs.get(k), out_dir, f"{name}_{k}") for k in ("lucent", "reference", "heatmap")}
        rows.append((name, kind, r, pngs))
    return rows


def cell_img(png, caption):
    if not png:
        return "<td>(missing)</td>"
    return (f'<td><img src="{html.escape(png)}" width="240"><br>'
            f"<small>{html.escape(caption)}</small></td>")


def figures_list(figures):
    items = "".join(f"<li><code>{html.escape(k)}</code>: {html.escape(v)}</li>"
                    for k, v in figures.items())
    return f"<ul>{items}</ul>"


def write_html(path, results, rows):
    passed = sum(1 for r in results.values() if r.get("status") == "pass")
    out = ["<!doctype html><meta charset='utf-8'><title>Lucent in Blender: reference report</title>",
           "<style>body{font-family:sans-serif;margin:1.5em} td{vertical-align:top;padding:4px}"
           " .fail{color:#b00;font-weight:bold} .pass{color:#070}</style>",
           "<h1>Lucent in Blender 3.4.1 (headless): against Cycles and POV-Ray</h1>",
           f"<p>{passed} of {len(results)} recorded tests passed; generated "
           f"{html.escape(datetime.datetime.now().isoformat(timespec='seconds'))}. Error: relative "
           "L1 of 4x4-pixel blocks (tests/blender/README.md). Heatmap: largest block error.</p>",
           "<h2>Comparisons</h2><table>",
           "<tr><th>test</th><th>Lucent (addon)</th><th>reference</th><th>heatmap</th><th>figures</th></tr>"]
    for name, kind, r, pngs in rows:
        status = r.get("status", "?")
        out.append(f"<tr><td><b>{html.escape(name)}</b><br><span class='{status}'>{status}</span>"
                   f"<br><small>{html.escape(r.get('message', ''))}</small></td>"
                   + cell_img(pngs["lucent"], "Lucent") + cell_img(pngs["reference"], kind)
                   + cell_img(pngs["heatmap"], "error") + f"<td>{figures_list(r.get('figures', {}))}</td></tr>")
    out.append("</table><h2>Robustness and speed</h2><table>")
    out.append("<tr><th>test</th><th>status</th><th>figures</th></tr>")
    for name, r in results.items():
        if r.get("images"):
            continue
        status = r.get("status", "?")
        out.append(f"<tr><td><b>{html.escape(name)}</b></td><td class='{status}'>{status} "
                   f"<small>{html.escape(r.get('message', ''))}</small></td>"
                   f"<td>{figures_list(r.get('figures', {}))}</td></tr>")
    out.append("</table>")
    with open(path, "w") as f:
        f.write("\n".join(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--results", default=os.path.join(ROOT, "build", "tests", "blender", "out"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "reference", "blender", "report"))
    args = ap.parse_args()
    results = load_results(args.results)
    if not results:
        print(f"report.py: no results under {args.results}: run `ctest -L blender` first "
              "(tests skip without Blender)")
        return 1
    os.makedirs(args.out, exist_ok=True)
    rows = comparison_rows(results, args.out)
    page = os.path.join(args.out, "index.html")
    write_html(page, results, rows)
    failed = [n for n, r in results.items() if r.get("status") != "pass"]
    print(f"report.py: {page} ({len(results)} tests, {len(rows)} comparisons, "
          f"{len(failed)} failed{': ' + ', '.join(failed) if failed else ''})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

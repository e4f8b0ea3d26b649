#!/usr/bin/env python3
# `make reference-report` (Cycles part): renders every glTF scene of the Cycles
# suite with Lucent, compares with the committed Cycles references and writes
# an HTML page with the images side by side, the errors and both times.
"""The Cycles reference suite report (reference/cycles).

For every scene of reference/cycles/check.py:
  Cycles   the committed refs/NAME.exr (Cycles with the glTF BRDF built from
           nodes, the suite's reference); its time and samples come from
           refs/times.json (written by regenerate.sh)
  Principled  refs/principled/NAME.exr (Cycles with the importer's
           Principled BSDF v1): each Lucent image's error against it is an
           extra column, for the record (README.md, known model differences)
  Lucent   check.py's command at the suite's sample count (CI_SPP), and again
           at the Cycles reference's sample count ("equal samples", unless
           --no-equal), timed here (wall time of the process)
Each Lucent image is compared with Cycles' as ctest does (4x4 block average,
relative L1, the scene's bar). EXRs are shown tone-mapped to sRGB PNG
(oiiotool --colorconvert linear sRGB, values clipped at 1); the heatmap shows
the per-block largest error of the suite-spp render (white = 16/255 linear).

Writes OUT/index.html, OUT/results.json and the images under OUT/.
Usage: reference/cycles/report.py [--out build/reference/cycles/report]
           [--lucent build/bin/lucent] [--no-equal] [--scenes NAME ...]
"""

import argparse
import datetime
import html
import json
import os
import platform
import subprocess
import sys

import check

TIMES = os.path.join(check.REF_DIR, "times.json")


def to_png(exr, png):
    r = subprocess.run(["oiiotool", exr, "--ch", "R,G,B", "--colorconvert", "linear", "sRGB",
                        "-d", "uint8", "-o", png], capture_output=True, text=True)
    if r.returncode != 0:
        raise check.CheckError(f"oiiotool could not convert {exr}: {r.stderr.strip()}")


def lucent_row(args, name, entry, out, spp, tag, heatmap=None):
    exr = os.path.join(out, "lucent", f"{name}_{tag}.exr")
    timing, failure = check.render_lucent(args.lucent, name, entry, exr, spp)
    if failure:
        return {"spp": spp, "error": failure}
    d = check.diff(args.lucent, exr, check.reference(name), check.TOLERANCE[name], heatmap)
    status, why = check.verdict(name, d, check.load_known_differences())
    principled = None
    if os.path.exists(check.reference(name, "principled")):
        dp = check.diff(args.lucent, exr, check.reference(name, "principled"),
                        check.TOLERANCE[name])
        principled = {"relative_l1": dp["relative_l1"], "mean_relative": dp["mean_relative"],
                      "bias": dp["bias"]}
    png = os.path.join(out, "lucent", f"{name}_{tag}.png")
    to_png(exr, png)
    return {"spp": spp, "seconds": timing["seconds"], "cpu_seconds": timing["cpu_seconds"],
            "relative_l1": d["relative_l1"],
            "mean_relative": d["mean_relative"], "bias": d["bias"], "pass": d["pass"],
            "status": status, "why": why, "principled": principled,
            "image": os.path.relpath(png, out),
            "command": " ".join(check.lucent_command(args.lucent, name, entry, exr, spp))}


def run_scene(args, name, times, out):
    entry = check.scene(name)
    ref = check.reference(name)
    if not os.path.exists(ref):
        return {"scene": name, "status": "error", "message": f"no reference {ref}"}
    cycles_png = os.path.join(out, "cycles", name + ".png")
    to_png(ref, cycles_png)
    t = times.get(name, {})
    row = {"scene": name, "tolerance": check.TOLERANCE[name],
           "cycles": {"spp": t.get("spp", entry["spp"]), "seconds": t.get("seconds"),
                      "cpu_seconds": t.get("cpu_seconds"), "load_average": t.get("load_average"),
                      "threads": t.get("threads"), "image": os.path.relpath(cycles_png, out)}}
    heat = os.path.join(out, "heatmap", name + ".png")
    row["lucent"] = lucent_row(args, name, entry, out, check.CI_SPP, "suite", heat)
    row["heatmap"] = os.path.relpath(heat, out) if os.path.exists(heat) else None
    if not args.no_equal:
        row["lucent_equal"] = lucent_row(args, name, entry, out, row["cycles"]["spp"], "equal")
    luc = row["lucent"]
    row["status"] = "error" if "error" in luc else luc["status"]
    return row


def fmt(v, spec, none="-"):
    return none if v is None else format(v, spec)


def lucent_figures(r):
    if r is None:
        return "not run"
    if "error" in r:
        return f"<b>error</b> at {r['spp']} spp<pre>{html.escape(r['error'][-1500:])}</pre>"
    why = f" ({html.escape(r['why'])})" if r.get("why") else ""
    return (f"{r['spp']} spp, {fmt(r['seconds'], '.1f')} s ({fmt(r['cpu_seconds'], '.1f')} s "
            f"CPU)<br>relative L1 "
            f"{fmt(r['relative_l1'], '.4f', 'inf')}<br>mean relative {r['mean_relative']:.4f}<br>"
            f"bias {r['bias']:+.4f}<br>{r['status'] if r['status'] != 'fail' else '<b>fail</b>'}"
            f"{why}")


def principled_figures(r):
    if r is None or "error" in r or r.get("principled") is None:
        return "-"
    p = r["principled"]
    return (f"{r['spp']} spp: relative L1 {fmt(p['relative_l1'], '.4f', 'inf')}<br>"
            f"mean relative {p['mean_relative']:.4f}<br>bias {p['bias']:+.4f}")


def write_html(path, info, rows):
    e = html.escape
    parts = [
        "<!doctype html><meta charset='utf-8'><title>Lucent vs Cycles: glTF reference suite</title>",
        "<style>body{font:14px sans-serif;margin:1.5em}table{border-collapse:collapse}"
        "td,th{border:1px solid #ccc;padding:4px 6px;vertical-align:top}"
        "img{width:240px;image-rendering:pixelated}.pass{background:#dfd}.known{background:#ffd}"
        ".fail,.error{background:#fdd}code{font-size:12px}</style>",
        "<h1>Lucent's path tracer against Blender 3.4 Cycles: the glTF reference suite</h1>",
        f"<p>{e(info['date'])} on {e(info['machine'])}. Each scene is the same glTF file "
        "(reference/cycles/scenes), imported into Cycles by Blender's bundled importer. Error: "
        f"relative L1 = &sum;|Lucent &minus; Cycles| / &sum;Cycles over {check.BLOCK}x"
        f"{check.BLOCK}-pixel block averages; bias = &sum;Lucent / &sum;Cycles &minus; 1. "
        "Cycles' time is its render time from regenerate.sh (on the threads noted); "
        "Lucent's is the wall time of the whole process here. Images are tone-mapped linear "
        "to sRGB, clipped at 1.</p>",
        "<table><tr><th>scene</th><th>Cycles (glTF BRDF)</th><th>Lucent (suite spp)</th>"
        "<th>heatmap (white = 16/255)</th><th>Lucent at equal samples</th><th>figures "
        "(against Cycles, glTF BRDF)</th><th>Lucent against Cycles' Principled BSDF "
        "(refs/principled, for the record)</th></tr>",
    ]
    for r in rows:
        if r["status"] == "error" and "cycles" not in r:
            parts.append(f"<tr class='error'><td>{e(r['scene'])}</td><td colspan=6><pre>"
                         f"{e(r['message'])}</pre></td></tr>")
            continue
        cyc, luc, eq = r["cycles"], r["lucent"], r.get("lucent_equal")

        def img(x):
            return f"<img src='{e(x['image'])}'>" if x and "image" in x else "-"

        heat = f"<img src='{e(r['heatmap'])}'>" if r.get("heatmap") else "-"
        figures = (f"<b>{r['status']}</b> (bar {r['tolerance']})<br><u>Cycles</u>: "
                   f"{cyc['spp']} spp, {fmt(cyc['seconds'], '.1f')} s on {cyc['threads']} "
                   f"threads ({fmt(cyc['cpu_seconds'], '.1f')} s CPU, load "
                   f"{fmt(cyc['load_average'], '.1f')})<br><u>Lucent, suite</u>: {lucent_figures(luc)}<br>"
                   f"<u>Lucent, equal samples</u>: {lucent_figures(eq)}")
        parts.append(f"<tr class='{r['status']}'><td>{e(r['scene'])}</td><td>{img(cyc)}</td>"
                     f"<td>{img(luc)}</td><td>{heat}</td><td>{img(eq)}</td>"
                     f"<td>{figures}</td><td>{principled_figures(luc)}<br><br>"
                     f"{principled_figures(eq)}</td></tr>")
    parts.append("</table><p>Where Principled BSDF and glTF differ, and the tolerance: "
                 "reference/cycles/README.md.</p>")
    with open(path, "w") as f:
        f.write("\n".join(parts))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default=os.path.join(check.REPO_ROOT, "build", "reference", "cycles",
                                                  "report"))
    ap.add_argument("--lucent", default=os.path.join(check.REPO_ROOT, "build", "bin", "lucent"))
    ap.add_argument("--no-equal", action="store_true")
    ap.add_argument("--scenes", nargs="*")
    args = ap.parse_args()
    args.lucent = os.path.abspath(args.lucent)
    out = os.path.abspath(args.out)
    for sub in ("cycles", "lucent", "heatmap"):
        os.makedirs(os.path.join(out, sub), exist_ok=True)
    times = {}
    if os.path.exists(TIMES):
        with open(TIMES) as f:
            times = json.load(f)
    names = args.scenes or sorted(check.scenes())
    rows = []
    for i, name in enumerate(names, 1):
        print(f"[{i}/{len(names)}] {name}", file=sys.stderr, flush=True)
        try:
            rows.append(run_scene(args, name, times, out))
        except (check.CheckError, OSError, KeyError, ValueError) as err:
            rows.append({"scene": name, "status": "error", "message": str(err)})
    info = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "machine": f"{platform.node()} ({platform.processor() or platform.machine()}, "
                       f"{os.cpu_count()} cores)",
            "lucent": args.lucent}
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump({"info": info, "rows": rows}, f, indent=1)
    write_html(os.path.join(out, "index.html"), info, rows)
    for r in rows:
        luc = r.get("lucent", {})
        print(f"{r['scene']}: {r['status']} relative L1 {luc.get('relative_l1')}")
    print(f"report: {os.path.join(out, 'index.html')}")
    return 0 if all(r["status"] in ("pass", "known") for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
# `make reference-report`: renders every suite case with real POV-Ray and with
# Lucent in one run, times both, compares the images and writes an HTML page.
"""The POV-Ray reference suite report (reference/pov).

For every case of reference/pov/suite.py this renders, from the scene's own
folder and on the same thread count,

  POV-Ray  povray -D -V +FN8 +W320 +H240 (-A -J | +A0.3 +AM1 +R3 -J) +WT<n>
  Lucent   lucent render SCENE --width 320 --height 240 (--aa none |
           --aa adaptive --aa-threshold 0.3 --aa-depth 3) --threads <n>

alternately, --repeats times each, and keeps the medians of the wall time
(the whole process) and of the render time (POV-Ray's "Trace Time", Lucent's
stats `seconds`). The fresh POV-Ray image is compared with Lucent's (PSNR,
SSIM, max error, pixels over 2/255, heatmap) and with the committed
reference (it should be the same pixels). Scenes whose sample file is not
installed are listed as skipped. The verdict uses the suite's bar and
reference/pov/known-differences, as ctest does.

Writes OUT/index.html, OUT/results.json and the images under OUT/.
Usage: reference/pov/suite_report.py [--out build/reference/pov/report]
           [--lucent build/bin/lucent] [--repeats 1] [--threads N] [--cases CASE ...]
"""

import argparse
import datetime
import html
import json
import os
import platform
import statistics
import subprocess
import sys

import suite

sys.path.insert(0, os.path.join(suite.REPO_ROOT, "reference"))
import make_report  # noqa: E402  (timed_run, parse_povray_stats, pixel_digest, median)


def lucent_render_command(lucent, case, png, threads, stats):
    aa = (["--aa", "adaptive", "--aa-threshold", "0.3", "--aa-depth", "3"] if case["aa"]
          else ["--aa", "none"])
    return ([lucent, "render", case["scene"]["pov"], "-o", png, "--width", str(suite.WIDTH),
             "--height", str(suite.HEIGHT)] + aa +
            ["--threads", str(threads), "--stats-json", stats, "--quiet"])


def run_case(args, case, known, out):
    name, scene = case["case"], case["scene"]
    cwd = os.path.dirname(scene["pov"])
    paths = {k: os.path.join(out, k, name + ".png") for k in ("povray", "lucent", "heatmap")}
    stats = os.path.join(out, "logs", name + "_stats.json")
    pov_cmd = suite.povray_command(case, paths["povray"], args.threads)
    luc_cmd = lucent_render_command(args.lucent, case, paths["lucent"], args.threads, stats)
    pov_runs, luc_runs = [], []
    for _ in range(args.repeats):
        wall, _cpu, text = make_report.timed_run(pov_cmd, cwd, os.path.join(out, "logs", name +
                                                                           "_povray.log"))
        pov_runs.append({"wall": wall,
                         "render": make_report.parse_povray_stats(text)["trace_seconds"]})
        wall, _cpu, _text = make_report.timed_run(luc_cmd, cwd, os.path.join(out, "logs", name +
                                                                            "_lucent.log"))
        with open(stats) as f:
            luc_runs.append({"wall": wall, "render": json.load(f)["seconds"]})
    d = suite.diff(args.lucent, paths["povray"], paths["lucent"], paths["heatmap"])
    status, message = suite.verdict(name, d, known)
    ref = suite.reference_png(case)
    same_as_committed = (os.path.exists(ref) and
                         make_report.pixel_digest(ref) == make_report.pixel_digest(paths["povray"]))
    med = make_report.median
    row = {
        "case": name, "origin": scene["origin"], "scene": scene["pov"], "status": status,
        "message": message, "psnr": d["psnr"], "ssim": d["ssim"], "max_255": d["max_abs"] * 255,
        "pixels_over_2_pct": 100 * d["pixels_over_2"],
        "povray_wall_s": med(r["wall"] for r in pov_runs),
        "lucent_wall_s": med(r["wall"] for r in luc_runs),
        "povray_render_s": med(r["render"] for r in pov_runs),
        "lucent_render_s": med(r["render"] for r in luc_runs),
        "povray_matches_committed_reference": same_as_committed,
        "images": {k: os.path.relpath(v, out) for k, v in paths.items()},
        "commands": {"povray": " ".join(pov_cmd), "lucent": " ".join(luc_cmd)},
    }
    row["speed_ratio_wall"] = make_report.ratio(row["povray_wall_s"], row["lucent_wall_s"])
    row["speed_ratio_render"] = make_report.ratio(row["povray_render_s"], row["lucent_render_s"])
    return row


def summarize(rows, skipped):
    ran = [r for r in rows if r["status"] != "error"]
    ratios_wall = [r["speed_ratio_wall"] for r in ran if r["speed_ratio_wall"]]
    ratios_render = [r["speed_ratio_render"] for r in ran if r["speed_ratio_render"]]
    return {
        "cases_total": len(rows) + len(skipped), "cases_run": len(ran),
        "matching": sum(r["status"] == "pass" for r in rows),
        "known_differences": sum(r["status"] == "known" for r in rows),
        "failing": sum(r["status"] in ("fail", "error") for r in rows),
        "skipped": len(skipped),
        "median_speed_ratio_wall": statistics.median(ratios_wall) if ratios_wall else None,
        "median_speed_ratio_render": statistics.median(ratios_render) if ratios_render else None,
    }


def fmt(v, spec, none="-"):
    return none if v is None else format(v, spec)


def write_html(path, info, summary, rows, skipped):
    e = html.escape
    parts = [
        "<!doctype html><meta charset='utf-8'><title>Lucent vs POV-Ray 3.7: reference suite</title>",
        "<style>body{font:14px sans-serif;margin:1.5em}table{border-collapse:collapse}"
        "td,th{border:1px solid #ccc;padding:4px 6px;vertical-align:top}"
        "img{width:240px;image-rendering:pixelated}.pass{background:#dfd}.known{background:#ffd}"
        ".fail,.error{background:#fdd}code{font-size:12px}</style>",
        "<h1>Lucent against POV-Ray 3.7: the reference suite</h1>",
        f"<p>{e(info['date'])} on {e(info['machine'])}, {info['threads']} threads, "
        f"{info['repeats']} run(s) per renderer per case, medians. Bar: PSNR &ge; "
        f"{suite.MIN_PSNR} dB and &le; {100 * suite.MAX_PIXELS_OVER_2}% of pixels more than "
        "2/255 off. Speed ratio = POV-Ray time / Lucent time (above 1: Lucent is faster).</p>",
        "<p>The glTF scenes against Blender's Cycles: "
        "<a href='../../cycles/report/index.html'>the Cycles reference suite</a>.</p>",
        "<table><tr><th>cases</th><th>matching</th><th>known differences</th><th>failing</th>"
        "<th>skipped</th><th>median speed ratio (wall)</th><th>median speed ratio (render)</th></tr>",
        f"<tr><td>{summary['cases_total']}</td><td>{summary['matching']}</td>"
        f"<td>{summary['known_differences']}</td><td>{summary['failing']}</td>"
        f"<td>{summary['skipped']}</td><td>{fmt(summary['median_speed_ratio_wall'], '.2f')}</td>"
        f"<td>{fmt(summary['median_speed_ratio_render'], '.2f')}</td></tr></table>",
        "<h2>Cases</h2><table><tr><th>case</th><th>POV-Ray</th><th>Lucent</th><th>heatmap "
        "(white = 16/255)</th><th>figures</th></tr>",
    ]
    for r in rows:
        if r["status"] == "error":
            parts.append(f"<tr class='error'><td>{e(r['case'])}</td><td colspan=4><pre>"
                         f"{e(r['message'])}</pre></td></tr>")
            continue
        img = r["images"]
        figures = (f"<b>{r['status']}</b><br>PSNR {fmt(r['psnr'], '.2f', 'inf')} dB<br>"
                   f"SSIM {r['ssim']:.5f}<br>max error {r['max_255']:.1f}/255<br>"
                   f"px over 2/255: {r['pixels_over_2_pct']:.3f}%<br>"
                   f"POV-Ray {fmt(r['povray_wall_s'], '.2f')} s (render "
                   f"{fmt(r['povray_render_s'], '.3f')} s)<br>Lucent {fmt(r['lucent_wall_s'], '.2f')}"
                   f" s (render {fmt(r['lucent_render_s'], '.3f')} s)<br>ratio "
                   f"{fmt(r['speed_ratio_wall'], '.2f')} wall, {fmt(r['speed_ratio_render'], '.2f')}"
                   f" render<br>{e(r['message'])}"
                   + ("" if r["povray_matches_committed_reference"] else
                      "<br><b>POV-Ray's image differs from the committed reference</b>"))
        parts.append(
            f"<tr class='{r['status']}'><td>{e(r['case'])}<br><small>{e(r['origin'])}</small></td>"
            f"<td><img src='{e(img['povray'])}'></td><td><img src='{e(img['lucent'])}'></td>"
            f"<td><img src='{e(img['heatmap'])}'></td><td>{figures}</td></tr>")
    parts.append("</table>")
    if skipped:
        parts.append("<h2>Skipped</h2><ul>" + "".join(
            f"<li>{e(c)}: {e(why)}</li>" for c, why in skipped) + "</ul>")
    parts.append("<h2>Known differences</h2><pre>")
    if os.path.exists(suite.KNOWN_DIFFERENCES):
        with open(suite.KNOWN_DIFFERENCES) as f:
            parts.append(e(f.read()))
    parts.append("</pre>")
    with open(path, "w") as f:
        f.write("\n".join(parts))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default=os.path.join(suite.REPO_ROOT, "build", "reference", "pov",
                                                  "report"))
    ap.add_argument("--lucent", default=os.path.join(suite.REPO_ROOT, "build", "bin", "lucent"))
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--threads", type=int, default=os.cpu_count())
    ap.add_argument("--cases", nargs="*")
    args = ap.parse_args()
    args.lucent = os.path.abspath(args.lucent)
    out = os.path.abspath(args.out)
    for sub in ("povray", "lucent", "heatmap", "logs"):
        os.makedirs(os.path.join(out, sub), exist_ok=True)
    try:
        known = suite.load_known_differences()
        all_cases = suite.cases(suite.catalogue())
    except suite.SuiteError as err:
        sys.exit(f"suite_report.py: error: {err}")
    if args.cases:
        all_cases = [c for c in all_cases if c["case"] in args.cases]
    rows, skipped = [], []
    for i, case in enumerate(all_cases, 1):
        if not case["scene"]["installed"]:
            skipped.append((case["case"], f"{case['scene']['pov']} is not installed"))
            continue
        print(f"[{i}/{len(all_cases)}] {case['case']}", file=sys.stderr, flush=True)
        try:
            rows.append(run_case(args, case, known, out))
        except (make_report.ReportError, suite.SuiteError, OSError, KeyError) as err:
            rows.append({"case": case["case"], "status": "error", "message": str(err)})
    summary = summarize(rows, skipped)
    info = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "machine": f"{platform.node()} ({platform.processor() or platform.machine()}, "
                       f"{os.cpu_count()} cores)",
            "threads": args.threads, "repeats": args.repeats,
            "lucent": args.lucent,
            "povray": subprocess.run(["povray", "--version"], capture_output=True,
                                     text=True).stderr.splitlines()[0:1]}
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump({"info": info, "summary": summary, "rows": rows, "skipped": skipped}, f,
                  indent=1)
    write_html(os.path.join(out, "index.html"), info, summary, rows, skipped)
    print(json.dumps(summary, indent=1))
    print(f"report: {os.path.join(out, 'index.html')}")
    return 0 if summary["failing"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())

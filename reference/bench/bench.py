#!/usr/bin/env python3
# `lucent bench`: speed against accuracy, Lucent against POV-Ray, on the SDL
# scenes of the POV-Ray reference suite (reference/pov). Renders a converged
# POV-Ray reference per scene, sweeps the antialiasing settings on both
# renderers (interleaved, repeated, medians), measures the error against the
# reference with `lucent diff --json`, and writes bench.csv, bench.json, one SVG
# chart per scene and index.html, with the speed ratio at equal error.
"""lucent bench: error against time for Lucent and POV-Ray.

  bench.py --lucent BIN [--suite pov] [--scenes A B ...] [--repeats N]
           [--out DIR] [--quick] [--width W --height H] [--threads T]

Per scene: a reference by POV-Ray at +A0.0 +AM2 +R5 (cached in OUT/ref), then
the sweep (AA off; +AM2 +R3 at +A0.3, +A0.1, +A0.03) for both renderers, run
A B A B ... --repeats times each; the median wall time and the largest child
peak RSS are kept. Error: PSNR, SSIM (from lucent diff) and relative MSE =
MSE / mean(reference^2) over the R, G, B values. The headline: POV-Ray's time
over Lucent's at equal relative MSE, log-time interpolated along each
renderer's Pareto front at shared error levels; per scene and geometric mean.
Exit status: 0 ok, 1 a render failed, 2 bad arguments, 77 povray missing.
"""

import argparse
import csv
import html
import json
import math
import os
import platform
import shutil
import statistics
import struct
import subprocess
import sys
import time
import zlib

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(BENCH_DIR))
sys.path.insert(0, os.path.join(REPO_ROOT, "reference", "pov"))
import suite  # noqa: E402  (the scene catalogue of the reference suite)

REFERENCE_SWITCHES = ["+A0.0", "+AM2", "+R5", "-J"]
SWEEP = [("aa-off", ["-A", "-J"]),
         ("am2-t0.3", ["+A0.3", "+AM2", "+R3", "-J"]),
         ("am2-t0.1", ["+A0.1", "+AM2", "+R3", "-J"]),
         ("am2-t0.03", ["+A0.03", "+AM2", "+R3", "-J"])]
RENDERERS = ("lucent", "povray")
ERROR_FLOOR = 1e-9  # relative MSE of identical images, so that log axes work
SKIP = 77


class BenchError(Exception):
    pass


def run_measured(cmd, cwd):
    """Runs cmd; returns (wall seconds, child peak RSS in MiB); raises on failure."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise BenchError(f"{' '.join(cmd)} exited with {p.returncode}:\n"
                         f"{err.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_maxrss / 1024.0


def command(renderer, lucent, scene, size, threads, switches, out_png):
    w, h = size
    common = [f"+W{w}", f"+H{h}", f"+WT{threads}"] + switches
    if renderer == "povray":
        return ["povray", "-D", "-V", "+FN8"] + common + [
            f"+I{os.path.basename(scene['pov'])}", f"+O{out_png}"]
    return [lucent, scene["pov"]] + common + [f"+O{out_png}"]


def write_black_png(path, w, h):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    raw = b"".join(b"\0" + b"\0" * (3 * w) for _ in range(h))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def diff(lucent, a, b):
    r = subprocess.run([lucent, "diff", a, b, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        raise BenchError(f"lucent diff {a} {b} failed: {r.stderr.strip()}")
    return json.loads(r.stdout)


def reference(args, scene, size):
    """The converged POV-Ray image (cached) and its mean square value."""
    ref_dir = os.path.join(args.out, "ref")
    os.makedirs(ref_dir, exist_ok=True)
    png = os.path.join(ref_dir, f"{scene['name']}_{size[0]}x{size[1]}.png")
    if not os.path.exists(png):
        tmp = png + ".tmp.png"
        cmd = command("povray", args.lucent, scene, size, args.threads, REFERENCE_SWITCHES, tmp)
        wall, _ = run_measured(cmd, os.path.dirname(scene["pov"]))
        os.replace(tmp, png)
        print(f"  reference {os.path.basename(png)}: {wall:.2f} s", flush=True)
    black = os.path.join(ref_dir, f"black_{size[0]}x{size[1]}.png")
    if not os.path.exists(black):
        write_black_png(black, *size)
    mean_square = diff(args.lucent, black, png)["rmse"] ** 2
    return png, mean_square


def bench_scene(args, scene, size):
    ref, ref_ms = reference(args, scene, size)
    work = os.path.join(args.out, "renders", scene["name"])
    os.makedirs(work, exist_ok=True)
    cwd = os.path.dirname(scene["pov"])
    rows = []
    for name, switches in SWEEP:
        times = {r: [] for r in RENDERERS}
        rss = {r: 0.0 for r in RENDERERS}
        for _ in range(args.repeats):
            for r in RENDERERS:  # interleaved: A B A B ...
                png = os.path.join(work, f"{r}_{name}.png")
                cmd = command(r, args.lucent, scene, size, args.threads, switches, png)
                wall, peak = run_measured(cmd, cwd)
                times[r].append(wall)
                rss[r] = max(rss[r], peak)
        for r in RENDERERS:
            d = diff(args.lucent, os.path.join(work, f"{r}_{name}.png"), ref)
            rel_mse = d["rmse"] ** 2 / ref_ms if ref_ms > 0 else float("nan")
            rows.append({"scene": scene["name"], "renderer": r, "setting": name,
                         "switches": " ".join(switches), "width": size[0], "height": size[1],
                         "threads": args.threads, "repeats": args.repeats,
                         "time_s": statistics.median(times[r]), "times_s": times[r],
                         "peak_rss_mib": rss[r], "psnr_db": d["psnr"],
                         "rel_mse": max(rel_mse, ERROR_FLOOR), "ssim": d["ssim"]})
            print(f"  {r:7s} {name:10s} {rows[-1]['time_s']:7.3f} s  "
                  f"relMSE {rows[-1]['rel_mse']:.3e}  PSNR {d['psnr'] or float('inf'):6.2f} dB  "
                  f"{rss[r]:6.1f} MiB", flush=True)
    return rows


def pareto(points):
    """The (time, error) points no other point beats on both, by increasing time."""
    front, best = [], float("inf")
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


def log_time_at(front, err):
    """log(time) at error err along a front (error decreasing with time), or None."""
    for (t0, e0), (t1, e1) in zip(front, front[1:]):
        if e1 <= err <= e0:
            if e0 == e1:
                return math.log(t0)
            f = (math.log(e0) - math.log(err)) / (math.log(e0) - math.log(e1))
            return math.log(t0) + f * (math.log(t1) - math.log(t0))
    if front and math.isclose(err, front[0][1]):
        return math.log(front[0][0])
    return None


def speed_ratio(rows, levels=9):
    """POV-Ray time / Lucent time at equal relative MSE, geometric mean over shared
    error levels; None when the two error ranges do not overlap."""
    fronts = {r: pareto([(x["time_s"], x["rel_mse"]) for x in rows if x["renderer"] == r])
              for r in RENDERERS}
    lo = max(min(e for _, e in f) for f in fronts.values())
    hi = min(max(e for _, e in f) for f in fronts.values())
    if lo > hi:
        return None, []
    errs = [lo] if math.isclose(lo, hi) else [
        math.exp(math.log(hi) + i / (levels - 1) * (math.log(lo) - math.log(hi)))
        for i in range(levels)]
    logs = []
    for e in errs:
        a, b = log_time_at(fronts["povray"], e), log_time_at(fronts["lucent"], e)
        if a is not None and b is not None:
            logs.append((e, a - b))
    if not logs:
        return None, []
    return math.exp(sum(d for _, d in logs) / len(logs)), [e for e, _ in logs]


def ticks(k0, k1):
    """Tick values over decades 10^k0..10^k1: 1, 2, 5 per decade when few decades."""
    steps = (1, 2, 5) if k1 - k0 <= 2 else (1,)
    return [m * 10.0 ** k for k in range(k0, k1) for m in steps] + [10.0 ** k1]


def svg_chart(scene, rows, ratio, path):
    """Log-log chart of relative MSE against wall time, a curve per renderer and
    method, the Pareto front over all points dashed and ringed."""
    W, H, L, R, T, B = 640, 420, 80, 160, 40, 60
    ts = [x["time_s"] for x in rows]
    es = [x["rel_mse"] for x in rows]
    x0, x1 = math.floor(math.log10(min(ts))), math.ceil(math.log10(max(ts)))
    y0, y1 = math.floor(math.log10(min(es))), math.ceil(math.log10(max(es)))
    x1, y1 = max(x1, x0 + 1), max(y1, y0 + 1)

    def px(t):
        return L + (math.log10(t) - x0) / (x1 - x0) * (W - L - R)

    def py(e):
        return H - B - (math.log10(e) - y0) / (y1 - y0) * (H - T - B)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           f'viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="22" text-anchor="middle" font-size="15">'
           f'{html.escape(scene)}: error against time'
           + (f' (POV-Ray/Lucent at equal error: {ratio:.2f}x)' if ratio else '') + '</text>']
    for v in ticks(x0, x1):
        x = px(v)
        out.append(f'<line x1="{x:.1f}" y1="{T}" x2="{x:.1f}" y2="{H - B}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{H - B + 16}" text-anchor="middle">{v:g}</text>')
    for v in ticks(y0, y1):
        y = py(v)
        out.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{L - 6}" y="{y + 4:.1f}" text-anchor="end">{v:.0e}</text>')
    out.append(f'<rect x="{L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="none" '
               'stroke="black"/>')
    out.append(f'<text id="x-label" x="{(L + W - R) / 2}" y="{H - 18}" text-anchor="middle">'
               'wall time (s, log scale, median)</text>')
    out.append(f'<text id="y-label" transform="translate(22 {(T + H - B) / 2}) rotate(-90)" '
               'text-anchor="middle">relative MSE vs reference (log scale)</text>')
    colours = {"lucent": "#d62728", "povray": "#1f77b4"}
    curves = []
    for r in RENDERERS:
        mine = [x for x in rows if x["renderer"] == r]
        off = [x for x in mine if x["setting"] == "aa-off"]
        am2 = sorted((x for x in mine if x["setting"].startswith("am2")), key=lambda x: x["time_s"])
        curves.append((f"{r} AM2 +R3", colours[r], am2, "circle"))
        curves.append((f"{r} AA off", colours[r], off, "square"))
    legend_y = T + 10
    for label, colour, pts, marker in curves:
        if len(pts) > 1:
            d = " ".join(f"{px(x['time_s']):.1f},{py(x['rel_mse']):.1f}" for x in pts)
            out.append(f'<polyline points="{d}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for x in pts:
            cx, cy = px(x["time_s"]), py(x["rel_mse"])
            tip = f'<title>{x["renderer"]} {x["setting"]}: {x["time_s"]:.3f} s, {x["rel_mse"]:.3g}</title>'
            if marker == "circle":
                out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="4" fill="{colour}">{tip}</circle>')
            else:
                out.append(f'<rect x="{cx - 4:.1f}" y="{cy - 4:.1f}" width="8" height="8" '
                           f'fill="{colour}">{tip}</rect>')
        mk = (f'<circle cx="{W - R + 18}" cy="{legend_y - 4}" r="4" fill="{colour}"/>'
              if marker == "circle" else
              f'<rect x="{W - R + 14}" y="{legend_y - 8}" width="8" height="8" fill="{colour}"/>')
        out.append(mk + f'<text x="{W - R + 28}" y="{legend_y}">{html.escape(label)}</text>')
        legend_y += 18
    front = pareto([(x["time_s"], x["rel_mse"]) for x in rows])
    d = " ".join(f"{px(t):.1f},{py(e):.1f}" for t, e in front)
    out.append(f'<polyline points="{d}" fill="none" stroke="black" stroke-dasharray="5,4"/>')
    for t, e in front:
        out.append(f'<circle cx="{px(t):.1f}" cy="{py(e):.1f}" r="7" fill="none" stroke="black"/>')
    out.append(f'<line x1="{W - R + 10}" y1="{legend_y - 4}" x2="{W - R + 26}" y2="{legend_y - 4}" '
               f'stroke="black" stroke-dasharray="5,4"/><text x="{W - R + 28}" y="{legend_y}">'
               'Pareto front</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


COLUMNS = ["scene", "renderer", "setting", "switches", "width", "height", "threads", "repeats",
           "time_s", "peak_rss_mib", "psnr_db", "rel_mse", "ssim"]


def write_outputs(args, results, geomean):
    rows = [x for s in results.values() for x in s["rows"]]
    with open(os.path.join(args.out, "bench.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    doc = {"machine": {"host": platform.node(), "cpus": os.cpu_count(),
                       "python": platform.python_version()},
           "reference_switches": " ".join(REFERENCE_SWITCHES), "threads": args.threads,
           "repeats": args.repeats, "error_metric": "relative MSE = MSE / mean(reference^2)",
           "speed_ratio_geomean": geomean, "scenes": results}
    with open(os.path.join(args.out, "bench.json"), "w") as f:
        json.dump(doc, f, indent=1)
    page = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>lucent bench</title>",
            "<style>body{font-family:sans-serif}td,th{padding:2px 8px;text-align:right}"
            "table{border-collapse:collapse}tr:nth-child(even){background:#f4f4f4}</style>",
            "</head><body><h1>lucent bench: Lucent against POV-Ray</h1>",
            f"<p>Reference: POV-Ray {html.escape(' '.join(REFERENCE_SWITCHES))}; "
            f"{args.threads} threads; median of {args.repeats} interleaved runs; "
            "error is relative MSE (MSE / mean(reference²)).</p>",
            "<h2>Speed ratio at equal error (POV-Ray time / Lucent time)</h2><table>"
            "<tr><th>scene</th><th>ratio</th><th>Lucent peak RSS (MiB)</th>"
            "<th>POV-Ray peak RSS (MiB)</th></tr>"]
    for name, s in results.items():
        ratio = f"{s['speed_ratio']:.2f}x" if s["speed_ratio"] else "no shared error range"
        page.append(f"<tr><td>{html.escape(name)}</td><td>{ratio}</td>"
                    f"<td>{s['peak_rss_mib']['lucent']:.1f}</td>"
                    f"<td>{s['peak_rss_mib']['povray']:.1f}</td></tr>")
    page.append(f"<tr><th>geometric mean</th><th>"
                f"{f'{geomean:.2f}x' if geomean else 'n/a'}</th><td></td><td></td></tr></table>")
    for name, s in results.items():
        page.append(f"<h2>{html.escape(name)}</h2><img src='{html.escape(s['chart'])}' alt='chart'>")
    page.append("<h2>All runs</h2><table><tr>" + "".join(f"<th>{c}</th>" for c in COLUMNS) + "</tr>")
    for x in rows:
        cells = []
        for c in COLUMNS:
            v = x[c]
            cells.append(f"{v:.4g}" if isinstance(v, float) else html.escape(str(v)))
        page.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    page.append("</table></body></html>")
    with open(os.path.join(args.out, "index.html"), "w") as f:
        f.write("\n".join(page) + "\n")


def main():
    ap = argparse.ArgumentParser(prog="lucent bench", description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--lucent", required=True, help="the lucent executable")
    ap.add_argument("--suite", default="pov", choices=["pov"], help="scene suite (default pov)")
    ap.add_argument("--scenes", nargs="+", help="scene names of the suite (default: all installed)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per setting (default 3)")
    ap.add_argument("--out", default="bench-out", help="output folder (default bench-out)")
    ap.add_argument("--quick", action="store_true", help="160x120 images, for smoke tests")
    ap.add_argument("--width", type=int)
    ap.add_argument("--height", type=int)
    ap.add_argument("--threads", type=int, default=2, help="render threads (default 2)")
    args = ap.parse_args()
    if args.repeats < 1 or args.threads < 1:
        ap.error("--repeats and --threads must be at least 1")
    if shutil.which("povray") is None:
        print("lucent bench: povray is not on PATH (Debian: apt-get install povray)",
              file=sys.stderr)
        return SKIP
    size = (args.width or (160 if args.quick else 320), args.height or (120 if args.quick else 240))
    args.lucent = os.path.abspath(args.lucent)
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    scenes = [s for s in suite.catalogue() if s["installed"]]
    if args.scenes:
        by_name = {s["name"]: s for s in scenes}
        missing = [n for n in args.scenes if n not in by_name]
        if missing:
            ap.error(f"no installed scene named {', '.join(missing)} (reference/pov/suite.py list)")
        scenes = [by_name[n] for n in args.scenes]
    results = {}
    try:
        for scene in scenes:
            print(f"{scene['name']} ({size[0]}x{size[1]}, {args.threads} threads)", flush=True)
            rows = bench_scene(args, scene, size)
            ratio, levels = speed_ratio(rows)
            chart = f"{scene['name']}.svg"
            svg_chart(scene["name"], rows, ratio, os.path.join(args.out, chart))
            results[scene["name"]] = {
                "rows": rows, "speed_ratio": ratio, "error_levels": levels, "chart": chart,
                "peak_rss_mib": {r: max(x["peak_rss_mib"] for x in rows if x["renderer"] == r)
                                 for r in RENDERERS}}
            print(f"  speed ratio at equal error: "
                  f"{f'{ratio:.2f}x' if ratio else 'none (error ranges do not overlap)'}",
                  flush=True)
    except BenchError as e:
        print(f"lucent bench: {e}", file=sys.stderr)
        return 1
    ratios = [s["speed_ratio"] for s in results.values() if s["speed_ratio"]]
    geomean = math.exp(sum(map(math.log, ratios)) / len(ratios)) if ratios else None
    write_outputs(args, results, geomean)
    print(f"geometric mean speed ratio: {f'{geomean:.2f}x' if geomean else 'n/a'} "
          f"over {len(ratios)} of {len(results)} scenes\nwrote {args.out}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())

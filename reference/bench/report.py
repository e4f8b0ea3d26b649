# The outputs of `lucent bench`: bench.csv (one row per renderer, scene and
# setting), bench.json (everything, with the per-scene figures) and
# index.html (the speed ratios on wall and trace time, peak memory, where
# auto lands, the charts, the corpus suite (corpus_report.py, which also
# writes corpus.csv), the path-tracer suite, the mesh throughput table).
"""write_outputs: CSV, JSON and the HTML page."""

import csv
import html
import json
import os
import platform
import subprocess

import corpus_report
import sweep

COLUMNS = ["suite", "scene", "renderer", "setting", "method", "switches", "width", "height",
           "threads", "repeats", "time_s", "render_s", "build_s", "peak_rss_mib", "psnr_db",
           "rel_mse", "ssim"]


def _fmt(v, spec=".2f", suffix="x", missing="n/a"):
    return f"{v:{spec}}{suffix}" if isinstance(v, (int, float)) else missing


def _cell(v):
    if v is None:
        return ""
    return f"{v:.4g}" if isinstance(v, float) else html.escape(str(v))


def _sdl_section(doc, page):
    sdl = doc["sdl"]
    if not sdl["scenes"]:
        return
    page.append("<h2>SDL scenes: Lucent against POV-Ray at equal error</h2>"
                f"<p>Reference: POV-Ray {html.escape(' '.join(sweep.SDL_REFERENCE))}. Ratio = "
                "POV-Ray time / Lucent time at equal relative MSE, log-time interpolated along "
                "each renderer's Pareto front. <b>Wall</b> is what a user waits for (start-up "
                "and parsing included); <b>trace</b> is the renderers' own render time (Lucent "
                "--stats-json \"seconds\", POV-Ray's Trace Time). Auto: Lucent's --auto time "
                "over the time of the front of all swept points at auto's error (&le; "
                "1.1 is on the front).</p>")
    for s, why in sdl.get("skipped", []):
        page.append(f"<p><i>Setting {html.escape(s)} skipped: {html.escape(why)}.</i></p>")
    page.append("<table><tr><th>scene</th><th>ratio (wall)</th><th>ratio (trace)</th>"
                "<th>auto / front</th><th>Lucent peak RSS (MiB)</th>"
                "<th>POV-Ray peak RSS (MiB)</th></tr>")
    for name, s in sdl["scenes"].items():
        a = s.get("auto")
        auto = (f"{a['ratio']:.2f} ({'on' if a['on_front'] else 'off'} the front)"
                if a else "no auto row")
        page.append(f"<tr><td>{html.escape(name)}</td>"
                    f"<td>{_fmt(s['speed_ratio'], missing='no shared error range')}</td>"
                    f"<td>{_fmt(s['trace_speed_ratio'], missing='n/a')}</td><td>{auto}</td>"
                    f"<td>{s['peak_rss_mib'].get('lucent', 0):.1f}</td>"
                    f"<td>{s['peak_rss_mib'].get('povray', 0):.1f}</td></tr>")
    page.append(f"<tr><th>geometric mean</th><th>{_fmt(sdl['speed_ratio_geomean'])}</th>"
                f"<th>{_fmt(sdl['trace_speed_ratio_geomean'])}</th>"
                f"<th>{html.escape(sdl.get('auto_summary') or '')}</th><td></td><td></td></tr>"
                "</table>")
    for name, s in sdl["scenes"].items():
        page.append(f"<h3>{html.escape(name)}</h3><img src='{html.escape(s['chart'])}' "
                    "alt='error against time chart'>")


def _gltf_section(doc, page):
    g = doc["gltf"]
    if not g["scenes"] and not g.get("note"):
        return
    page.append("<h2>glTF scenes: the path tracer</h2>"
                f"<p>Samples per pixel swept against a {g.get('reference_spp')}-spp Lucent "
                "reference (another seed). POV-Ray does not read glTF, so these charts have "
                "Lucent only; the reference's own noise adds about spp/reference_spp to a "
                "point's relative MSE.</p>")
    if g.get("note"):
        page.append(f"<p><i>{html.escape(g['note'])}</i></p>")
    if g["scenes"]:
        page.append("<table><tr><th>scene</th><th>Lucent peak RSS (MiB)</th>"
                    "<th>POV-Ray peak RSS (MiB)</th></tr>")
        for name, s in g["scenes"].items():
            rss = s.get("peak_rss_mib", {}).get("lucent")
            page.append(f"<tr><td>{html.escape(name)}</td><td>{_fmt(rss, '.1f', '')}</td>"
                        "<td>n/a (no glTF)</td></tr>")
        page.append("</table>")
    for name, s in g["scenes"].items():
        page.append(f"<h3>{html.escape(name)}</h3><img src='{html.escape(s['chart'])}' "
                    "alt='error against time chart'>")


def _mesh_section(doc, page):
    m = doc.get("mesh")
    if m is None:
        return
    page.append("<h2>Mesh throughput: Lucent against bare Embree</h2>")
    if "rows" not in m:
        page.append(f"<p><i>{html.escape(m.get('note', 'not run'))}</i></p>")
        return
    page.append(f"<p>bench_mesh: {m['triangles']} triangles, {m['threads']} threads, median of "
                f"{m['repeats']} interleaved repeats. Bare: one Embree scene "
                "(RTC_SCENE_FLAG_ROBUST), one triangle geometry, rtcIntersect1 over TBB. "
                "Lucent: Scene::intersect (the nearest-hit phase); +surface: "
                "Scene::intersect then Scene::surface. Issue floor: Lucent &ge; 80% of bare."
                "</p><table><tr><th>rays</th><th>count</th><th>bare Mrays/s</th>"
                "<th>Lucent Mrays/s</th><th>Lucent / bare</th><th>+surface Mrays/s</th>"
                "<th>hits (bare = Lucent)</th></tr>")
    for r in m["rows"]:
        page.append(f"<tr><td>{html.escape(r['rays'])}</td><td>{r['count']}</td>"
                    f"<td>{r['bare_mrays']:.2f}</td><td>{r['lucent_mrays']:.2f}</td>"
                    f"<td>{100 * r['ratio']:.0f}%</td><td>{r['surface_mrays']:.2f}</td>"
                    f"<td>{r['bare_hits']} = {r['lucent_hits']}</td></tr>")
    page.append("</table>")


def _git_head():
    """The commit of the tree the bench's scripts are in (the binary may be
    built from another: bench.json keeps its path and time too), or None."""
    try:
        r = subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)),
                            "rev-parse", "HEAD"], capture_output=True, text=True)
    except OSError:
        return None
    return r.stdout.strip() or None


def write_outputs(args, doc):
    rows = doc["rows"]
    with open(os.path.join(args.out, "bench.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    doc = dict(doc, machine={"host": platform.node(), "cpus": os.cpu_count(),
                             "load_average": os.getloadavg(),
                             "python": platform.python_version()},
               lucent={"executable": args.lucent, "built": os.path.getmtime(args.lucent),
                       "bench_tree_commit": _git_head()},
               threads=args.threads, repeats=args.repeats,
               error_metric="relative MSE = MSE / mean(reference^2)")
    with open(os.path.join(args.out, "bench.json"), "w") as f:
        json.dump(doc, f, indent=1)
    load = ", ".join(f"{v:.1f}" for v in os.getloadavg())
    page = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>lucent bench</title>",
            "<style>body{font-family:sans-serif}td,th{padding:2px 8px;text-align:right}"
            "table{border-collapse:collapse}tr:nth-child(even){background:#f4f4f4}</style>",
            "</head><body><h1>lucent bench</h1>",
            f"<p>{args.threads} threads; median of {args.repeats} interleaved runs; error is "
            f"relative MSE (MSE / mean(reference²)); {os.cpu_count()} CPUs, load average "
            f"{load} at the end.</p>"]
    _sdl_section(doc, page)
    corpus_report.write(args, doc, page)
    _gltf_section(doc, page)
    _mesh_section(doc, page)
    if rows:
        page.append("<h2>All runs</h2><table><tr>" +
                    "".join(f"<th>{c}</th>" for c in COLUMNS) + "</tr>")
        for x in rows:
            page.append("<tr>" + "".join(f"<td>{_cell(x.get(c))}</td>" for c in COLUMNS) + "</tr>")
        page.append("</table>")
    page.append("</body></html>")
    with open(os.path.join(args.out, "index.html"), "w") as f:
        f.write("\n".join(page) + "\n")

# The corpus suite's outputs: corpus.csv (one row per scene with its figures),
# the headline lines the driver prints, and the index.html section (the
# geometric means against the floors, the ratio charts, the slowest
# scenes with their profile's top entry, every scene, the failures).
"""corpus_headline, write_csv, html_section."""

import csv
import html
import os

import corpus
import sweep

CSV_COLUMNS = ["scene", "status", "meets_bar", "psnr_db", "pixels_over_2"] + [
    f"{m}_{c}" for m in ("aa", "noaa") for c in (
        "wall_ratio", "trace_ratio", "cpu_ratio", "wall_ratio_same_setting",
        "trace_ratio_same_setting", "wall_how", "error_ratio", "lucent_time_s", "povray_time_s",
        "lucent_render_s", "povray_render_s", "lucent_cpu_s", "povray_cpu_s", "lucent_rel_mse",
        "povray_rel_mse", "psnr_db")] + [
    "lucent_peak_rss_mib", "povray_peak_rss_mib", "reference_s", "profile_top"]


def _f(v, spec=".2f", suffix="x"):
    return f"{v:{spec}}{suffix}" if isinstance(v, (int, float)) else "n/a"


def csv_row(rec):
    out = {"scene": rec["scene"], "status": "failed" if rec["failed"] else "ok",
           "reference_s": rec.get("reference_s")}
    if rec["failed"]:
        out["profile_top"] = rec["failed"]
        return out
    out.update(meets_bar=rec["meets_bar"], psnr_db=rec["psnr_db"],
               pixels_over_2=rec["pixels_over_2"])
    if not rec["meets_bar"]:
        out["status"] = "off the bar"
        return out
    out.update(lucent_peak_rss_mib=rec["peak_rss_mib"]["lucent"],
               povray_peak_rss_mib=rec["peak_rss_mib"]["povray"],
               profile_top=corpus.top_entry(rec) if rec.get("profile") else "")
    for m, x in rec["modes"].items():
        for k, v in x.items():
            if f"{m}_{k}" in CSV_COLUMNS:
                out[f"{m}_{k}"] = v
    return out


def write_csv(path, c):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for rec in c["scenes"].values():
            w.writerow(csv_row(rec))


def corpus_headline(c):
    """The lines the driver prints at the end of a corpus run."""
    s = c["summary"]
    lines = [f"corpus: {s['candidates']} scenes, {s['rendered']} rendered by both, "
             f"{s['meets_bar']} meet the bar at {c['size'][0]}x{c['size'][1]}"
             f" ({len(s['failed'])} failed, {len(s['off_bar'])} off the bar)"]
    for m in sweep.CORPUS_MODES:
        f = s["modes"][m.name]
        lines.append(f"corpus {m.label}: geometric mean POV-Ray/Lucent at equal error: wall "
                     f"{_f(f['wall']['geomean'])} (lowest {_f(f['wall']['min'])}, "
                     f"{f['wall']['below_1x']} below 1x), trace {_f(f['trace']['geomean'])} "
                     f"(lowest {_f(f['trace']['min'])}, {f['trace']['below_1x']} below 1x), "
                     f"CPU {_f(f['cpu']['geomean'])}")
    fl = s["floors"]
    lines.append(f"corpus floors (+A0.3: wall >= {fl['wall_geomean']:g}x, trace >= "
                 f"{fl['trace_geomean']:g}x, none below 1x): {'met' if fl['met'] else 'not met'}")
    return lines


def _bar_text(r):
    psnr = "inf" if r["psnr_db"] is None else f"{r['psnr_db']:.1f}"
    return f"{'yes' if r['meets_bar'] else 'no'} ({psnr} dB, {100 * r['pixels_over_2']:.2f}%)"


def _mode_cells(x):
    return (f"<td>{_f(x['wall_ratio'])}</td><td>{_f(x['trace_ratio'])}</td>"
            f"<td>{_f(x['lucent_time_s'], '.2f', '')} / {_f(x['povray_time_s'], '.2f', '')}</td>"
            f"<td>{_f(x['error_ratio'], '.3f', '')}</td>")


def html_section(doc, page):
    c = doc.get("corpus")
    if not c:
        return
    s = c["summary"]
    aa, noaa = (m.name for m in sweep.CORPUS_MODES)
    page.append(
        "<h2>Corpus: POV-Ray's sample scenes</h2>"
        f"<p>{html.escape('; '.join(c['notes']))}. {c['size'][0]}x{c['size'][1]}, each scene "
        "from its own folder, both renderers in each mode (" +
        ", ".join(html.escape(f"{m.label} = {' '.join(m.switches)}") for m in sweep.CORPUS_MODES)
        + f"), interleaved. Error: relative MSE against POV-Ray "
        f"{html.escape(' '.join(c['reference']))} (cached). Ratio = POV-Ray time / Lucent "
        "time at equal error: POV-Ray's time at Lucent's error on the log-log line through "
        "POV-Ray's two points (-A and +A0.3), from its point in the same mode; error L/P is "
        "Lucent's relative MSE over POV-Ray's in that mode (1 = equal error, and the ratio is "
        "the plain time ratio). Geometric means over the scenes that meet the suite's bar "
        "(PSNR &ge; 40 dB, &le; 0.5% pixels over 2/255, Lucent against POV-Ray at -A) at this "
        "size. CPU time: the processes' user + system seconds over all threads, steadier "
        f"than wall time on a loaded machine. Profiles: {html.escape(c['profile'])}.</p>")
    page.append("<table><tr><th>mode</th><th>scenes</th><th>geomean wall</th><th>lowest wall"
                "</th><th>below 1x</th><th>geomean trace</th><th>lowest trace</th>"
                "<th>below 1x</th><th>geomean CPU time</th></tr>")
    for m in sweep.CORPUS_MODES:
        f = s["modes"][m.name]
        page.append(f"<tr><td>{html.escape(m.label)}</td><td>{f['wall']['scenes']}</td>"
                    f"<td><b>{_f(f['wall']['geomean'])}</b></td><td>{_f(f['wall']['min'])}</td>"
                    f"<td>{f['wall']['below_1x']}</td><td><b>{_f(f['trace']['geomean'])}</b>"
                    f"</td><td>{_f(f['trace']['min'])}</td><td>{f['trace']['below_1x']}</td>"
                    f"<td>{_f(f['cpu']['geomean'])}</td></tr>")
    fl = s["floors"]
    page.append(f"</table><p>Issue 17's floors at +A0.3: geometric mean &ge; "
                f"{fl['wall_geomean']:g}x wall and &ge; {fl['trace_geomean']:g}x trace, no "
                f"scene below 1x: <b>{'met' if fl['met'] else 'not met'}</b>. "
                f"{s['candidates']} scenes, {s['rendered']} rendered by both, "
                f"{s['meets_bar']} meet the bar.</p>")
    for chart in c["charts"].values():
        page.append(f"<img src='{html.escape(chart)}' alt='ratio distribution'>")
    page.append(f"<h3>The slowest {len(s['slowest'])} (lowest +A0.3 wall ratio)</h3>"
                "<table id='slowest'><tr><th>scene</th><th>+A0.3 wall</th><th>+A0.3 trace</th>"
                "<th>-A wall</th><th>-A trace</th><th>Lucent / POV-Ray peak RSS (MiB)</th>"
                "<th style='text-align:left'>profile's top entry (Lucent, +A0.3, self time)"
                "</th></tr>")
    for name in s["slowest"]:
        r = c["scenes"][name]
        page.append(f"<tr><td>{html.escape(name)}</td>"
                    f"<td>{_f(r['modes'][aa]['wall_ratio'])}</td>"
                    f"<td>{_f(r['modes'][aa]['trace_ratio'])}</td>"
                    f"<td>{_f(r['modes'][noaa]['wall_ratio'])}</td>"
                    f"<td>{_f(r['modes'][noaa]['trace_ratio'])}</td>"
                    f"<td>{r['peak_rss_mib']['lucent']:.1f} / {r['peak_rss_mib']['povray']:.1f}"
                    f"</td><td style='text-align:left'>{html.escape(corpus.top_entry(r))}</td>"
                    "</tr>")
    page.append("</table><h3>Every scene</h3><table><tr><th>scene</th><th>bar (PSNR dB, "
                "px &gt; 2/255)</th>" + "".join(
                    f"<th>{html.escape(m.label)} wall</th><th>trace</th><th>time L / P (s)</th>"
                    "<th>error L/P</th>" for m in sweep.CORPUS_MODES) +
                "<th>peak RSS L / P (MiB)</th></tr>")
    timed = [r for r in c["scenes"].values() if not r["failed"] and r["meets_bar"]]
    for r in sorted(timed, key=lambda r: r["modes"][aa]["wall_ratio"] or 0):
        page.append(f"<tr><td>{html.escape(r['scene'])}</td><td>{_bar_text(r)}</td>" +
                    "".join(_mode_cells(r["modes"][m.name]) for m in sweep.CORPUS_MODES) +
                    f"<td>{r['peak_rss_mib']['lucent']:.1f} / {r['peak_rss_mib']['povray']:.1f}"
                    "</td></tr>")
    page.append("</table>")
    if s["off_bar"]:
        page.append("<h3>Off the bar at this size (not timed, not in the means)</h3><ul>" +
                    "".join(f"<li>{html.escape(n)}: {_bar_text(c['scenes'][n])}</li>"
                            for n in s["off_bar"]) + "</ul>")
    if s["failed"]:
        page.append("<h3>Failed</h3><ul>" + "".join(
            f"<li>{html.escape(f['scene'])}: {html.escape(f['reason'])}</li>"
            for f in s["failed"]) + "</ul>")


def write(args, doc, page):
    """corpus.csv and the HTML section, when the corpus suite ran."""
    if doc.get("corpus"):
        write_csv(os.path.join(args.out, "corpus.csv"), doc["corpus"])
        html_section(doc, page)

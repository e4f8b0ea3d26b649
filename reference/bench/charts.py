# The charts of `lucent bench`, written as SVG directly: relative MSE against
# median wall time on log-log axes, one curve per renderer and method (AA off,
# AM1, AM2 per depth, the path tracer's spp), Lucent's auto as a lone point,
# and the Pareto front over all points dashed and ringed.
"""svg_chart: one scene's error-against-time chart."""

import html
import math

from analysis import pareto

COLOURS = {"lucent": "#d62728", "povray": "#1f77b4"}
# Per method: marker shape and line dash (AA off and auto are single points).
STYLES = {"AA off": ("square", None), "AM1 +R3": ("triangle", "2,3"),
          "AM2 +R3": ("circle", None),
          "AM2 +R4": ("diamond", "8,3"), "auto": ("star", None), "path tracer": ("circle", None)}


def ticks(k0, k1):
    """Tick values over decades 10^k0..10^k1: 1, 2, 5 per decade when few decades."""
    steps = (1, 2, 5) if k1 - k0 <= 2 else (1,)
    return [m * 10.0 ** k for k in range(k0, k1) for m in steps] + [10.0 ** k1]


def marker(shape, cx, cy, colour, tip=""):
    if shape == "square":
        return (f'<rect x="{cx - 4:.1f}" y="{cy - 4:.1f}" width="8" height="8" fill="{colour}">'
                f'{tip}</rect>')
    if shape in ("triangle", "diamond", "star"):
        if shape == "triangle":
            pts = [(0, -5), (4.5, 4), (-4.5, 4)]
        elif shape == "diamond":
            pts = [(0, -5), (5, 0), (0, 5), (-5, 0)]
        else:
            pts = [(7 * (1 if k % 2 == 0 else 0.45) * math.sin(k * math.pi / 5),
                    -7 * (1 if k % 2 == 0 else 0.45) * math.cos(k * math.pi / 5)) for k in range(10)]
        d = " ".join(f"{cx + x:.1f},{cy + y:.1f}" for x, y in pts)
        stroke = ' stroke="black"' if shape == "star" else ""
        return f'<polygon points="{d}" fill="{colour}"{stroke}>{tip}</polygon>'
    return f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="4" fill="{colour}">{tip}</circle>'


def svg_chart(title, rows, path, subtitle=""):
    """Writes the chart of rows (one scene) to path."""
    W, H, L, R, T, B = 680, 440, 80, 200, 40, 60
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
           f'<text x="{(W - R + L) / 2}" y="22" text-anchor="middle" font-size="15">'
           f'{html.escape(title)}: error against time{html.escape(subtitle)}</text>']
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
    curves = {}
    for x in rows:
        curves.setdefault((x["renderer"], x["method"]), []).append(x)
    legend_y = T + 10
    for (renderer, method), pts in curves.items():
        colour = COLOURS.get(renderer, "#2ca02c")
        shape, dash = STYLES.get(method, ("circle", None))
        pts = sorted(pts, key=lambda x: x["time_s"])
        if len(pts) > 1:
            d = " ".join(f"{px(x['time_s']):.1f},{py(x['rel_mse']):.1f}" for x in pts)
            dash_attr = f' stroke-dasharray="{dash}"' if dash else ""
            out.append(f'<polyline points="{d}" fill="none" stroke="{colour}" stroke-width="2"'
                       f'{dash_attr}/>')
        for x in pts:
            tip = (f'<title>{x["renderer"]} {x["setting"]}: {x["time_s"]:.3f} s, '
                   f'{x["rel_mse"]:.3g}</title>')
            out.append(marker(shape, px(x["time_s"]), py(x["rel_mse"]), colour, tip))
        out.append(marker(shape, W - R + 18, legend_y - 4, colour) +
                   f'<text x="{W - R + 30}" y="{legend_y}">{html.escape(renderer)} '
                   f'{html.escape(method)}</text>')
        legend_y += 18
    front = pareto([(x["time_s"], x["rel_mse"]) for x in rows if x["setting"] != "auto"])
    d = " ".join(f"{px(t):.1f},{py(e):.1f}" for t, e in front)
    out.append(f'<polyline points="{d}" fill="none" stroke="black" stroke-dasharray="5,4"/>')
    for t, e in front:
        out.append(f'<circle cx="{px(t):.1f}" cy="{py(e):.1f}" r="7" fill="none" stroke="black"/>')
    out.append(f'<line x1="{W - R + 10}" y1="{legend_y - 4}" x2="{W - R + 26}" y2="{legend_y - 4}" '
               f'stroke="black" stroke-dasharray="5,4"/><text x="{W - R + 30}" y="{legend_y}">'
               'Pareto front (auto aside)</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def _bar_panel(out, top, height, W, L, R, title, bars, lines):
    """One panel of svg_ratio_bars: bars [(scene, ratio)] sorted, log y."""
    B = 34 if len(bars) > 40 else 120  # room for the scene names when few
    vals = [v for _, v in bars] + [v for v, _, _ in lines] + [1.0]
    k0 = math.floor(math.log10(min(vals) / 1.05))
    k1 = math.ceil(math.log10(max(vals) * 1.05))
    k1 = max(k1, k0 + 1)

    def py(v):
        return top + height - B - (math.log10(v) - k0) / (k1 - k0) * (height - 30 - B)

    out.append(f'<text x="{(L + W - R) / 2}" y="{top + 18}" text-anchor="middle" '
               f'font-size="14">{html.escape(title)}</text>')
    for v in ticks(k0, k1):
        y = py(v)
        out.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{L - 6}" y="{y + 4:.1f}" text-anchor="end">{v:g}x</text>')
    n = max(len(bars), 1)
    step = (W - L - R) / n
    y1 = py(1.0)
    for i, (scene, v) in enumerate(bars):
        x, y = L + i * step, py(v)
        colour = "#2ca02c" if v >= 1.0 else "#d62728"
        out.append(f'<rect class="bar" data-scene="{html.escape(scene)}" data-ratio="{v:.4g}" '
                   f'x="{x + 0.1 * step:.2f}" y="{min(y, y1):.2f}" width="{0.8 * step:.2f}" '
                   f'height="{max(abs(y1 - y), 0.5):.2f}" fill="{colour}">'
                   f'<title>{html.escape(scene)}: {v:.2f}x</title></rect>')
        if len(bars) <= 40:
            out.append(f'<text x="{x + 0.5 * step:.1f}" y="{top + height - B + 8}" '
                       f'font-size="9" text-anchor="end" transform="rotate(-60 '
                       f'{x + 0.5 * step:.1f} {top + height - B + 8})">'
                       f'{html.escape(scene)}</text>')
    out.append(f'<line x1="{L}" y1="{y1:.1f}" x2="{W - R}" y2="{y1:.1f}" stroke="black" '
               'stroke-width="1.5"/>')
    out.append(f'<text x="{W - R + 6}" y="{y1 + 4:.1f}">1x</text>')
    used = [y1]  # label heights taken: a label near another moves down a line
    for v, label, dash in lines:
        y = py(v)
        ly = y
        while any(abs(ly - u) < 13 for u in used):
            ly += 13
        used.append(ly)
        out.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="#333" '
                   f'stroke-dasharray="{dash}"/><text x="{W - R + 6}" y="{ly + 4:.1f}">'
                   f'{html.escape(label)}</text>')
    out.append(f'<rect x="{L}" y="{top + 30}" width="{W - L - R}" height="{height - 30 - B}" '
               'fill="none" stroke="black"/>')
    if len(bars) > 40:
        out.append(f'<text x="{(L + W - R) / 2}" y="{top + height - B + 18}" '
                   f'text-anchor="middle">{len(bars)} scenes, sorted by ratio</text>')


def svg_ratio_bars(title, panels, path):
    """The corpus suite's ratio distribution: one panel per metric, each a bar
    per scene (POV-Ray time / Lucent time at equal error), sorted, on a log
    scale, with a line at 1x and dashed lines for the geometric mean (and the
    floor where given). panels: [(subtitle, {scene: ratio}, geomean, floor)]."""
    W, L, R, PH = 960, 70, 150, 380
    H = 40 + PH * len(panels)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           f'viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="22" text-anchor="middle" font-size="15">'
           f'{html.escape(title)}</text>',
           f'<text id="y-label" transform="translate(16 {H / 2}) rotate(-90)" '
           'text-anchor="middle">POV-Ray time / Lucent time at equal error (log scale)</text>']
    for i, (sub, ratios, gm, floor) in enumerate(panels):
        bars = sorted(((s, v) for s, v in ratios.items() if v), key=lambda sv: sv[1])
        lines = ([(gm, f"geomean {gm:.2f}x", "6,3")] if gm else []) + (
            [(floor, f"floor {floor:g}x", "2,3")] if floor else [])
        _bar_panel(out, 30 + i * PH, PH, W, L, R, sub, bars, lines)
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")

#!/usr/bin/env python3
"""The stability suite's report (issue 6, "where methods fail").

Reads the figure records that the tests in tests/stability write, one JSON
object per case in build/stability/figures/<case>.json (the format is at the
top of tests/stability/stability_support.h), and writes
build/reference/stability/index.html and figures.md: per group and case the
metric, Lucent's figure, POV-Ray's (or "not SDL"), the bound the test
asserts, and which renderer fails where the other does not.

--check also verifies that the page lists every figure file and every
tests/stability/test_stability_*.cpp (through the test suites that recorded
figures); it exits 1 when something is missing (the ctest stability.report).
"""

import argparse
import html
import json
import math
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def load_figures(folder):
    """The figure records, sorted by group and case; malformed files are errors."""
    figures, errors = [], []
    for path in sorted(Path(folder).glob("*.json")):
        try:
            rec = json.loads(path.read_text())
            for key in ("case", "group", "title", "metric", "lucent", "bound"):
                if key not in rec:
                    raise ValueError("no '%s'" % key)
        except ValueError as e:
            errors.append("%s: %s" % (path, e))
            continue
        rec["file"] = path.name
        figures.append(rec)
    figures.sort(key=lambda r: (r["group"], r["case"]))
    return figures, errors


def number(v):
    """A figure as the report writes it: integers plainly, others to 4 digits."""
    if v is None:
        return None
    if isinstance(v, float) and not math.isfinite(v):
        return "n/a"
    if float(v) == int(v) and abs(v) < 1e12:
        return str(int(v))
    return "%.4g" % v


def verdict(rec):
    """Which renderer meets the case's bound (the bound asserted on Lucent)."""
    lucent, pov, bound = rec["lucent"], rec.get("povray"), rec["bound"]
    if lucent is None or bound is None:
        return "no figure"
    kind = rec.get("bound_kind", "max")
    meets = {"min": lambda v: v >= bound, "equal": lambda v: v == bound}.get(kind, lambda v: v <= bound)
    lucent_ok = meets(lucent)
    if pov is None:
        return "Lucent within its bound" if lucent_ok else "Lucent over its bound"
    pov_ok = meets(pov)
    if lucent_ok and not pov_ok:
        return "POV-Ray fails, Lucent does not"
    if pov_ok and not lucent_ok:
        return "Lucent fails, POV-Ray does not"
    return "both within the bound" if lucent_ok else "both over the bound"


def pov_text(rec):
    pov = rec.get("povray")
    if pov is not None:
        return number(pov)
    note = rec.get("note", "").lower()
    if "not sdl" in note:
        return "not SDL"
    return "reference" if "povray is the reference" in note.replace("-", "") else "not run"


def with_samples(v, rec):
    s = rec.get("samples") or 0
    return "%s of %s" % (v, number(s)) if s and v not in ("not SDL", "not run", "reference") else v


def bound_text(rec):
    sign = {"min": ">= ", "equal": "= "}.get(rec.get("bound_kind", "max"), "<= ")
    return sign + number(rec["bound"])


def suite_of(rec):
    """The gtest suite of a record's test; parameterised tests are named
    "Instantiation/Suite.Test/param"."""
    return rec.get("test", "").split(".")[0].split("/")[-1]


def test_files(tests_dir):
    """Each tests/stability/test_stability_*.cpp with the test suites it defines."""
    files = {}
    for path in sorted(Path(tests_dir).glob("test_stability_*.cpp")):
        suites = set(re.findall(r"^TEST(?:_F|_P)?\(\s*(\w+)\s*,", path.read_text(), re.M))
        files[path.name] = suites
    return files


def files_of(rec, files):
    suite = suite_of(rec)
    return [name for name, suites in files.items() if suite in suites]


def markdown(figures, files):
    lines = ["# Stability suite: figures", "",
             "Each case's figure on Lucent and, where the case is SDL, on POV-Ray 3.7; "
             "the bound is what the test asserts on Lucent's figure.", ""]
    group = None
    for rec in figures:
        if rec["group"] != group:
            if group is not None:
                lines.append("")
            group = rec["group"]
            lines += ["## " + group, "",
                      "| case | metric | Lucent | POV-Ray | bound | verdict | test file |",
                      "|---|---|---|---|---|---|---|"]
        cells = [rec["title"] + " (`" + rec["case"] + "`)", rec["metric"],
                 with_samples(number(rec["lucent"]), rec), with_samples(pov_text(rec), rec),
                 bound_text(rec), verdict(rec), ", ".join(files_of(rec, files)) or "?"]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    lines += ["", "## Notes", ""]
    for rec in figures:
        if rec.get("note"):
            lines.append("- `%s`: %s" % (rec["case"], rec["note"]))
    return "\n".join(lines) + "\n"


def page(figures, files, errors):
    e = html.escape
    out = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Lucent stability suite</title>",
           "<style>body{font-family:sans-serif;margin:2em;max-width:80em}"
           "table{border-collapse:collapse;margin-bottom:1.5em}"
           "td,th{border:1px solid #ccc;padding:.3em .6em;vertical-align:top}"
           "th{background:#eee}.pf{color:#063}.lf{color:#a00;font-weight:bold}"
           ".note{font-size:85%;color:#444}</style></head><body>",
           "<h1>Stability suite: where methods fail</h1>",
           "<p>Figures from <code>build/stability/figures/*.json</code>, written by "
           "<code>ctest -L stability</code>. Lucent's figure is asserted against the bound; "
           "POV-Ray 3.7 runs the same SDL where the case is SDL.</p>"]
    if errors:
        out.append("<p class='lf'>Unreadable figure files: " + e("; ".join(errors)) + "</p>")
    groups = []
    for rec in figures:
        if not groups or groups[-1][0] != rec["group"]:
            groups.append((rec["group"], []))
        groups[-1][1].append(rec)
    for group, recs in groups:
        out.append("<h2>%s</h2><table><tr><th>case</th><th>metric</th><th>Lucent</th>"
                   "<th>POV-Ray</th><th>bound</th><th>verdict</th></tr>" % e(group))
        for rec in recs:
            v = verdict(rec)
            cls = "pf" if v.startswith("POV-Ray fails") else "lf" if "Lucent fails" in v or "Lucent over" in v else ""
            out.append("<tr><td>%s<br><code>%s</code> <span class='note'>(%s)</span></td><td>%s</td>"
                       "<td>%s</td><td>%s</td><td>%s</td><td class='%s'>%s</td></tr>" % (
                           e(rec["title"]), e(rec["case"]), e(", ".join(files_of(rec, files)) or "?"),
                           e(rec["metric"]), e(with_samples(number(rec["lucent"]), rec)),
                           e(with_samples(pov_text(rec), rec)), e(bound_text(rec)), cls, e(v)))
            if rec.get("note"):
                out.append("<tr><td colspan='6' class='note'>%s</td></tr>" % e(rec["note"]))
        out.append("</table>")
    out.append("<h2>Test files</h2><ul>")
    for name, suites in files.items():
        n = sum(1 for rec in figures if suite_of(rec) in suites)
        out.append("<li><code>%s</code>: %d figure%s</li>" % (e(name), n, "" if n == 1 else "s"))
    out.append("</ul><p>Known differences: <code>reference/stability_known_differences.md</code>.</p>"
               "</body></html>")
    return "\n".join(out) + "\n"


def check(figures, files, html_text, md_text):
    """Every figure file and every test file must be on the page."""
    missing = []
    for rec in figures:
        for name, text in (("index.html", html_text), ("figures.md", md_text)):
            if rec["case"] not in text:
                missing.append("%s not in %s" % (rec["case"], name))
    for name, suites in files.items():
        if not any(suite_of(rec) in suites for rec in figures):
            missing.append("%s recorded no figure (run ctest -L stability first)" % name)
    return missing


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--figures", default=str(ROOT / "build" / "stability" / "figures"))
    ap.add_argument("--out", default=str(ROOT / "build" / "reference" / "stability"))
    ap.add_argument("--tests", default=str(ROOT / "tests" / "stability"))
    ap.add_argument("--check", action="store_true", help="fail unless every case and test file is listed")
    args = ap.parse_args()
    figures, errors = load_figures(args.figures)
    if not figures:
        print("make_report: no figures in %s (run ctest -L stability first)" % args.figures, file=sys.stderr)
        return 1
    files = test_files(args.tests)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    html_text, md_text = page(figures, files, errors), markdown(figures, files)
    (out / "index.html").write_text(html_text)
    (out / "figures.md").write_text(md_text)
    print("make_report: %d figures in %d groups -> %s" % (
        len(figures), len({r["group"] for r in figures}), out / "index.html"))
    if args.check:
        problems = errors + check(figures, files, html_text, md_text)
        for p in problems:
            print("make_report: " + p, file=sys.stderr)
        return 1 if problems else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
# The ctest of the bench's figures (label bench), on made-up rows with known
# answers: the Pareto front, the speed ratio at equal error (wall and trace
# columns), the auto-to-front figure, the corpus suite's two-point equal-error
# ratio, POV-Ray's statistics parser, and the sweep table's auto row skipped
# when Lucent lacks --auto. No renders.
"""check_bench_analysis.py: unit checks of analysis.py, measure.py, sweep.py."""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analysis  # noqa: E402
import measure  # noqa: E402
import sweep  # noqa: E402

FAILURES = []


def expect(ok, message):
    if not ok:
        FAILURES.append(message)


def row(renderer, setting, t, err, render=None):
    return {"renderer": renderer, "setting": setting, "time_s": t, "rel_mse": err,
            "render_s": render if render is not None else t / 2}


def main():
    # Lucent twice as fast as POV-Ray at every error on wall time, four times on
    # render time; a dominated Lucent point that must not count.
    rows = []
    for t, e in ((1.0, 1e-2), (2.0, 1e-3), (4.0, 1e-4)):
        rows.append(row("povray", f"p{t}", t, e, render=t))
        rows.append(row("lucent", f"l{t}", t / 2, e, render=t / 4))
    rows.append(row("lucent", "dominated", 3.0, 5e-3))
    front = analysis.pareto([(x["time_s"], x["rel_mse"]) for x in rows
                             if x["renderer"] == "lucent"])
    expect((3.0, 5e-3) not in front, f"a dominated point on the front: {front}")
    ratio, levels = analysis.speed_ratio(rows, "time_s")
    expect(ratio is not None and math.isclose(ratio, 2.0, rel_tol=1e-9),
           f"wall speed ratio {ratio}, expected 2")
    expect(len(levels) >= 2, f"error levels {levels}")
    trace, _ = analysis.speed_ratio(rows, "render_s")
    expect(trace is not None and math.isclose(trace, 4.0, rel_tol=1e-9),
           f"trace speed ratio {trace}, expected 4")
    disjoint = [row("povray", "a", 1.0, 1e-2), row("povray", "b", 2.0, 5e-3),
                row("lucent", "c", 1.0, 1e-5), row("lucent", "d", 2.0, 1e-6)]
    expect(analysis.speed_ratio(disjoint)[0] is None, "a ratio for disjoint error ranges")

    expect(analysis.auto_figure(rows) is None, "an auto figure without an auto row")
    # The joint front (Lucent's points) has time 1.0 at error 1e-3; auto there
    # at 1.05 s is on the front, at 3 s it is 3x off.
    on = analysis.auto_figure(rows + [row("lucent", "auto", 1.05, 1e-3)])
    expect(on and math.isclose(on["ratio"], 1.05) and on["on_front"], f"auto on the front: {on}")
    off = analysis.auto_figure(rows + [row("lucent", "auto", 3.0, 1e-3)])
    expect(off and math.isclose(off["ratio"], 3.0) and not off["on_front"], f"auto off: {off}")
    beyond = analysis.auto_figure(rows + [row("lucent", "auto", 1.0, 1e-6)])
    expect(beyond and beyond["beyond_front"] and beyond["ratio"] == 0.5,
           f"auto below the front's error: {beyond}")
    expect(analysis.speed_ratio(rows + [row("lucent", "auto", 0.01, 1e-9)])[0] == ratio,
           "the auto row changed Lucent's curve")

    # The corpus suite's two-point figure: POV-Ray -A (1 s, error 1e-2) and
    # +A0.3 (4 s, 1e-3): time ~ error^-0.602 along its line.
    pov = {"noaa": (1.0, 1e-2), "aa": (4.0, 1e-3)}
    r, how = analysis.equal_error_ratio(pov, "aa", (2.0, 1e-3))
    expect(how == "line" and math.isclose(r, 2.0), f"equal errors: plain ratio 2, got {r} {how}")
    r, _ = analysis.equal_error_ratio(pov, "aa", (2.0, math.sqrt(1e-5)))  # half-way in log error
    expect(math.isclose(r, 1.0), f"Lucent's error half-way: POV-Ray's 2 s over 2 s, got {r}")
    r, _ = analysis.equal_error_ratio(pov, "noaa", (0.5, 1e-1))  # 10x worse: capped at 2x
    expect(math.isclose(r, 2.0 * 2.0 ** -math.log10(4.0)),
           f"extrapolation past -A capped at 2x the error, got {r}")
    r, how = analysis.equal_error_ratio({"noaa": (1.0, 1e-3), "aa": (4.0, 1e-3)}, "aa", (2.0, 5e-4))
    expect(how == "same setting" and math.isclose(r, 2.0), f"degenerate line: {r} {how}")
    expect(analysis.equal_error_ratio(pov, "aa", (None, 1e-3))[0] is None, "a ratio without time")

    stats = ("Parser Time\n  Parse Time:       0 hours  0 minutes  0 seconds (0.002 seconds)\n"
             "  Bounding Time:    0 hours  0 minutes  0 seconds (0.010 seconds)\n"
             "Render Time:\n  Photon Time:      No photons\n"
             "  Trace Time:       0 hours  1 minutes  2 seconds (62.125 seconds)\n")
    t = measure.povray_times(stats)
    expect(t == {"parse": 0.002, "bounding": 0.01, "trace": 62.125}, f"POV-Ray times {t}")

    # Rows that need a Lucent option (auto; the contrast sampler's) run only
    # when `lucent render --help` mentions it.
    needing = [s.name for s in sweep.SDL_SWEEP if s.needs]
    run, skipped = sweep.sdl_settings(False, lambda opt: False)
    expect("auto" in needing and [s.name for s, _ in skipped] == needing and
           all(not s.needs for s in run), "a row runs although Lucent lacks its option")
    run, skipped = sweep.sdl_settings(False, lambda opt: opt == "--auto")
    auto = [s for s in run if s.name == "auto"]
    expect(auto and auto[0].renderers == ("lucent",) and
           all(s.needs != "--auto" for s, _ in skipped) and
           [s.name for s, _ in skipped] == [n for n in needing if n != "auto"],
           "the auto row is missing, or POV-Ray runs it, or another row ran without its option")
    names = [s.name for s in sweep.SDL_SWEEP]
    expect(len(names) == len(set(names)), f"duplicate setting names {names}")
    quick = [s.name for s in sweep.sdl_settings(True, lambda opt: True)[0]]
    expect(0 < len(quick) < len(names), f"--quick keeps {quick}")

    for f in FAILURES:
        print(f"FAIL: {f}")
    if not FAILURES:
        print("PASS: pareto, speed ratios (wall 2x, trace 4x), auto figure, the corpus's "
              "two-point ratio, POV-Ray statistics, sweep table")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())

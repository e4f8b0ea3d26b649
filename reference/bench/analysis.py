# The figures of `lucent bench` from its rows: Pareto fronts of (time, error),
# the speed ratio against POV-Ray at equal error (on wall time, the headline,
# and on the renderers' own trace time), and where Lucent's `auto` setting
# lands against the front of the swept settings.
"""Pareto fronts, speed ratios at equal error, the auto figure."""

import math

ON_FRONT = 1.1  # auto is "on the front" when its time is within 10% of the front's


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


def points(rows, renderer, key, exclude=("auto",)):
    return [(x[key], x["rel_mse"]) for x in rows
            if x["renderer"] == renderer and x["setting"] not in exclude
            and x.get(key) is not None and x[key] > 0]


def speed_ratio(rows, key="time_s", levels=9):
    """POV-Ray time / Lucent time at equal relative MSE (time column `key`),
    geometric mean over shared error levels; (None, []) when the two error
    ranges do not overlap. Lucent's auto row is not part of its curve."""
    fronts = {r: pareto(points(rows, r, key)) for r in ("lucent", "povray")}
    if not all(fronts.values()):
        return None, []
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


def front_time_at(front, err):
    """The front's time at error err, clamped to its ends: beyond the most
    accurate point, that point's time; above the fastest point's error, the
    fastest point's time."""
    lt = log_time_at(front, err)
    if lt is not None:
        return math.exp(lt)
    if err < front[-1][1]:
        return front[-1][0]
    return front[0][0]


def auto_figure(rows):
    """Where Lucent's auto setting lands: its time over the time of the front of
    all swept points (both renderers, auto excluded) at auto's error. <= 1.1 is
    "on the front"; below 1 it moves the front. None when there is no auto row."""
    auto = [x for x in rows if x["renderer"] == "lucent" and x["setting"] == "auto"]
    if not auto:
        return None
    a = auto[0]
    front = pareto([(x["time_s"], x["rel_mse"]) for x in rows if x["setting"] != "auto"])
    if not front:
        return None
    t = front_time_at(front, a["rel_mse"])
    ratio = a["time_s"] / t
    return {"time_s": a["time_s"], "rel_mse": a["rel_mse"], "front_time_s": t,
            "ratio": ratio, "on_front": ratio <= ON_FRONT,
            "beyond_front": a["rel_mse"] < front[-1][1] or a["rel_mse"] > front[0][1]}


EXTRAPOLATE = 2.0  # equal_error_ratio: how far past POV-Ray's two errors its line is used


def equal_error_ratio(pov, mode, lucent):
    """The corpus suite's speed ratio at equal error, from two points per
    renderer: POV-Ray's time at Lucent's error over Lucent's time. pov maps a
    mode to POV-Ray's (time, error) in it, lucent is Lucent's (time, error) in
    `mode`. POV-Ray's time at an error comes from the log-log line through its
    two points (its -A and +A0.3 renders), taken from its point in the same
    mode, so when the errors are equal the ratio is the plain time ratio; past
    the two points the line is used at most EXTRAPOLATE times further in error.
    When the line is degenerate (the finer mode is not more accurate, or not
    slower) the plain time ratio of the same mode. Returns (ratio, how) with
    how 'line' or 'same setting'; (None, reason) without times."""
    t_l, e_l = lucent
    t_p, e_p = pov[mode]
    if not (t_l and t_p and t_l > 0 and t_p > 0):
        return None, "no time"
    (ta, ea), (tb, eb) = sorted(pov.values(), key=lambda p: p[1])  # a: the more accurate
    if not (ea > 0 and eb > ea and ta > tb > 0 and e_l > 0 and e_p > 0):
        return t_p / t_l, "same setting"
    slope = (math.log(ta) - math.log(tb)) / (math.log(ea) - math.log(eb))  # < 0
    e = min(max(e_l, ea / EXTRAPOLATE), eb * EXTRAPOLATE)
    return math.exp(math.log(t_p) + slope * (math.log(e) - math.log(e_p))) / t_l, "line"


def geomean(values):
    vs = [v for v in values if v]
    return math.exp(sum(map(math.log, vs)) / len(vs)) if vs else None

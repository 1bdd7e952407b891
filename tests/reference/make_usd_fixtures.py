"""Generate OpenUSD Ts (spline) reference fixtures for motioncurves.

Run (needs the real OpenUSD Python module; CI does not have it and only reads the JSON):

    python3.11 -m venv /tmp/refenv
    /tmp/refenv/bin/pip install bpy==4.5.15 usd-core numpy
    /tmp/refenv/bin/python tests/reference/make_usd_fixtures.py

Produces ``tests/data/reference/usd_ts.json``: for every case, a description of what was authored
with ``pxr.Ts`` (knots, curve type, extrapolations, anti-regression authoring mode), the knots as
Ts stored them (after its authoring-time anti-regression), the same curve in our channel format,
and ``spline.Eval(t)`` at a few hundred times (full double precision).  See
``tests/reference/README.md`` for the format and the Ts behaviours the cases expose.

Deterministic (fixed seeds); rerunnable; overwrites the JSON.
"""

from __future__ import annotations

import json
import math
import sys
import zlib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import check_blender_usd_fixtures as check_fixtures  # noqa: E402  (independent numpy re-evaluation, used for the suggested rtol)

try:
    from pxr import Ts, Usd
except ImportError:  # pragma: no cover
    sys.exit("make_usd_fixtures.py needs the pxr module (pip install usd-core)")

DEFAULT_RTOL = 1e-9


def suggested_rtol(case):
    """max(DEFAULT_RTOL, 4 x the deviation of an independent float64 re-evaluation), 1 digit."""
    scale = max(case["value_range"], 1e-3)
    dev = max(
        abs(check_fixtures.usd_eval(case, t) - v) / scale
        for t, v in zip(case["times"], case["values"], strict=True)
    )
    r = max(DEFAULT_RTOL, 4 * dev)
    return float(f"{r:.0e}") if float(f"{r:.0e}") >= r else float(f"{r * 1.5:.0e}")


OUT = Path(__file__).resolve().parents[1] / "data" / "reference" / "usd_ts.json"

INTERP = {"held": Ts.InterpHeld, "linear": Ts.InterpLinear, "curve": Ts.InterpCurve}
INTERP_NAME = {v: k for k, v in INTERP.items()}
INTERP_TO_OURS = {"held": "constant", "linear": "linear", "curve": "bezier"}
EXTRAP = {
    "held": Ts.ExtrapHeld,
    "linear": Ts.ExtrapLinear,
    "sloped": Ts.ExtrapSloped,
    "loopRepeat": Ts.ExtrapLoopRepeat,
    "loopReset": Ts.ExtrapLoopReset,
    "loopOscillate": Ts.ExtrapLoopOscillate,
}
LOOP_TO_OURS = {"loopRepeat": "cycle_offset", "loopReset": "cycle", "loopOscillate": "oscillate"}
CURVE = {"bezier": Ts.CurveTypeBezier, "hermite": Ts.CurveTypeHermite}
ANTI = {
    "none": Ts.AntiRegressionNone,
    "contain": Ts.AntiRegressionContain,
    "keepRatio": Ts.AntiRegressionKeepRatio,
    "keepStart": Ts.AntiRegressionKeepStart,
}
ANTI_TO_OURS = {
    "none": "keep_ratio",
    "contain": "contain",
    "keepRatio": "keep_ratio",
    "keepStart": "keep_start",
}


def N(t, v, interp="curve", pre=None, post=None, pre_value=None):
    """A knot: pre/post = (slope, width)."""
    return {
        "time": float(t),
        "value": float(v),
        "interp": interp,
        "pre": pre,
        "post": post,
        "preValue": None if pre_value is None else float(pre_value),
    }


CASES: list[dict] = []


def case(
    name, description, knots, *, curve="bezier", pre="held", post="held", anti="keepRatio", span_factor=1.5
):
    """pre/post: extrapolation mode name, or (\"sloped\", slope)."""
    assert not any(c["name"] == name for c in CASES), name
    CASES.append(
        dict(
            name=name,
            description=description,
            knots=knots,
            curve=curve,
            pre=pre,
            post=post,
            anti=anti,
            span_factor=span_factor,
        )
    )


def extrap_spec(x):
    if isinstance(x, tuple):
        return {"mode": x[0], "slope": float(x[1])}
    return {"mode": x, "slope": 0.0}


def build(spec):
    s = Ts.Spline()
    s.SetCurveType(CURVE[spec["curve"]])
    with Ts.AntiRegressionAuthoringSelector(ANTI[spec["anti"]]):
        for k in spec["knots"]:
            kn = Ts.Knot()
            kn.SetTime(k["time"])
            kn.SetValue(k["value"])
            kn.SetNextInterpolation(INTERP[k["interp"]])
            if k["preValue"] is not None:
                kn.SetPreValue(k["preValue"])
            if k["pre"] is not None:
                kn.SetPreTanSlope(float(k["pre"][0]))
                kn.SetPreTanWidth(float(k["pre"][1]))
            if k["post"] is not None:
                kn.SetPostTanSlope(float(k["post"][0]))
                kn.SetPostTanWidth(float(k["post"][1]))
            s.SetKnot(kn)
        for side, setter in (("pre", s.SetPreExtrapolation), ("post", s.SetPostExtrapolation)):
            e = extrap_spec(spec[side])
            ex = Ts.Extrapolation(EXTRAP[e["mode"]])
            if e["mode"] == "sloped":
                ex.slope = e["slope"]
            setter(ex)
    return s


def stored_knots(s):
    out = []
    for k in s.GetKnots().values():
        out.append(
            {
                "time": k.GetTime(),
                "value": k.GetValue(),
                "preValue": k.GetPreValue() if k.IsDualValued() else None,
                "interp": INTERP_NAME[k.GetNextInterpolation()],
                "preTanSlope": k.GetPreTanSlope(),
                "preTanWidth": k.GetPreTanWidth(),
                "postTanSlope": k.GetPostTanSlope(),
                "postTanWidth": k.GetPostTanWidth(),
            }
        )
    return out


def natural_linear_slope(knots, pre):
    """The slope motioncurves' own 'linear' rule takes (Blender's): decided by the END key's
    interpolation: held -> flat; linear -> the chord to the neighbouring key; curve -> the slope
    of the OUTWARD tangent (first knot's pre tangent, last knot's post tangent), flat when that
    tangent has no width. A single knot: flat unless curve."""

    def outward(slope, width):
        return slope if (width or 0.0) > 0 and slope is not None else 0.0

    if pre:
        k = knots[0]
        if k["interp"] == "held":
            return 0.0
        if k["interp"] == "linear":
            if len(knots) < 2:
                return 0.0
            nb = knots[1]
            v1 = nb["preValue"] if nb["preValue"] is not None else nb["value"]
            return (v1 - k["value"]) / (nb["time"] - k["time"])
        return outward(k["preTanSlope"], k["preTanWidth"])
    k = knots[-1]
    if k["interp"] == "held":
        return 0.0
    if k["interp"] == "linear":
        if len(knots) < 2:
            return 0.0
        pv = knots[-2]
        v1 = k["preValue"] if k["preValue"] is not None else k["value"]
        return (v1 - pv["value"]) / (k["time"] - pv["time"])
    return outward(k["postTanSlope"], k["postTanWidth"])


def our_extrap(spec, s, knots, side, notes):
    e = extrap_spec(spec[side])
    m = e["mode"]
    if m == "held":
        return "constant"
    if m == "sloped":
        return {"mode": "linear", "slope": e["slope"]}
    if m in LOOP_TO_OURS:
        if len(knots) < 2:
            notes.append(f"{side}: a loop with a single knot is held by Ts")
            return "constant"
        # Ts's repetitions own their start (right-continuous at every boundary): seam "start"
        return {"mode": LOOP_TO_OURS[m], "seam": "start"}
    # linear: find the slope Ts really uses, by a derivative just outside the knot range
    t = knots[0]["time"] - 1.0 if side == "pre" else knots[-1]["time"] + 1.0
    ts_slope = s.EvalDerivative(t)
    nat = natural_linear_slope(knots, side == "pre")
    if nat is not None and math.isclose(nat, ts_slope, rel_tol=1e-12, abs_tol=1e-12):
        return "linear"
    notes.append(
        f"{side}: Ts 'linear' extrapolates with slope {ts_slope!r} here, not the end segment's "
        f"handle/segment slope ({nat!r}); the channel states it explicitly"
    )
    return {"mode": "linear", "slope": ts_slope}


def our_channel(spec, s, knots, notes):
    hermite = spec["curve"] == "hermite"
    keys = []
    for k in knots:
        key = {"t": k["time"], "v": k["value"]}
        if k["preValue"] is not None:
            key["v_in"] = k["preValue"]
        key["interp"] = INTERP_TO_OURS[k["interp"]]
        key["tangent"] = "free"
        # Handles from the AUTHORED tangents (before Ts' anti-regression, which our channel's
        # anti_regression setting re-applies); Hermite widths are the ones Ts stores (1/3 of the
        # segment; unweighted curves ignore them anyway).
        src = next(a for a in spec["knots"] if a["time"] == k["time"])
        pre_w = k["preTanWidth"] if hermite or src["pre"] is None else float(src["pre"][1])
        post_w = k["postTanWidth"] if hermite or src["post"] is None else float(src["post"][1])
        key["in"] = [-pre_w, -k["preTanSlope"] * pre_w]
        key["out"] = [post_w, k["postTanSlope"] * post_w]
        keys.append(key)
    return {
        "keys": keys,
        "weighted": not hermite,
        "auto_smoothing": "none",
        "anti_regression": ANTI_TO_OURS[spec["anti"]],
        "pre": our_extrap(spec, s, knots, "pre", notes),
        "post": our_extrap(spec, s, knots, "post", notes),
        "time_unit": "frame",
        "fps": 24,
    }


def sample_times(spec, knots, n_grid=160, n_random=100):
    kt = np.array([k["time"] for k in knots])
    t0, t1 = float(kt[0]), float(kt[-1])
    span = max(t1 - t0, abs(t0) * 1e-9, 1e-9)
    loops = any(extrap_spec(spec[x])["mode"] in LOOP_TO_OURS for x in ("pre", "post"))
    f = 3.5 if loops else spec["span_factor"]
    lo, hi = t0 - f * span - (0 if span < 1e-3 else 1.0), t1 + f * span + (0 if span < 1e-3 else 1.0)
    special = set(kt.tolist()) | {lo, hi}
    for k in range(1, 4 if loops else 2):
        for t in kt:
            for tt in (t - k * span, t + k * span):
                if lo <= tt <= hi:
                    special.add(float(tt))
    for a, b in zip(kt[:-1], kt[1:], strict=True):
        for fr in (0.25, 0.5, 0.75, 1e-6, 1 - 1e-6):
            special.add(float(a + fr * (b - a)))
    rng = np.random.default_rng(zlib.crc32(spec["name"].encode()))
    cand = list(np.linspace(lo, hi, n_grid)) + list(rng.uniform(lo, hi, n_random))
    cand += list(rng.uniform(t0, t1, n_random // 2))
    return sorted(special | {float(t) for t in cand})


def describe(spec):
    return {
        "curveType": spec["curve"],
        "antiRegressionAuthoringMode": spec["anti"],
        "knots": [
            {
                "time": k["time"],
                "value": k["value"],
                "preValue": k["preValue"],
                "interp": k["interp"],
                "preTanSlope": None if k["pre"] is None else float(k["pre"][0]),
                "preTanWidth": None if k["pre"] is None else float(k["pre"][1]),
                "postTanSlope": None if k["post"] is None else float(k["post"][0]),
                "postTanWidth": None if k["post"] is None else float(k["post"][1]),
            }
            for k in spec["knots"]
        ],
        "preExtrapolation": extrap_spec(spec["pre"]),
        "postExtrapolation": extrap_spec(spec["post"]),
    }


# ---------------------------------------------------------------------------------------------


def define_cases():
    two = [N(1, 1, post=(1, 0.5)), N(5, 2, pre=(0, 0.5))]
    case(
        "two_knot_bezier",
        "TsTestBaseline TwoKnotBezier: (t=1, v=1, post slope 1 width 0.5), "
        "(t=5, v=2, pre slope 0 width 0.5); held extrapolation.",
        two,
    )
    case(
        "two_knot_hermite",
        "TwoKnotBezier's knots on a Hermite spline: Ts stores every tangent width as "
        "1/3 of its segment, so only the slopes matter.",
        two,
        curve="hermite",
    )
    multi = [
        N(0, 0, post=(2, 1)),
        N(3, 4, pre=(0.5, 1), post=(-1, 0.7)),
        N(4, 2, pre=(-3, 0.3), post=(0, 2)),
        N(10, 1, pre=(1, 3), post=(5, 0.2)),
        N(11, 3, pre=(0, 0.4), post=(-2, 1.5)),
        N(16, -2, pre=(1, 2)),
    ]
    case("multi_knot_bezier", "Six curve knots, irregular slopes, widths and spacing.", multi)
    case("multi_knot_hermite", "The same six knots on a Hermite spline.", multi, curve="hermite")
    case(
        "held_knots",
        "Held (step) interpolation on every knot.",
        [N(0, 0, "held"), N(2, 3, "held"), N(5, -1, "held"), N(6, 2, "held")],
    )
    case(
        "linear_knots",
        "Linear interpolation on every knot, linear extrapolation both sides.",
        [N(0, 0, "linear"), N(2, 3, "linear"), N(5, -1, "linear"), N(6, 2, "linear")],
        pre="linear",
        post="linear",
    )
    case(
        "mixed_interp",
        "Held, linear and curve segments in one spline.",
        [
            N(0, 0, "held", post=(1, 1)),
            N(2, 3, "linear"),
            N(5, -1, "curve", post=(0, 1)),
            N(7, 2, "curve", pre=(0, 0.5), post=(3, 0.5)),
            N(10, 0, "held", pre=(-1, 1)),
        ],
        pre="linear",
        post="linear",
    )

    # dual values
    case(
        "dual_values_curve",
        "Dual-valued knots (preValue != value) inside curve segments: the segment "
        "ending at a knot ends at its preValue; Eval at the knot time gives the value (right side).",
        [
            N(0, 0, post=(1, 1)),
            N(4, 3, pre=(0, 1), post=(-1, 1), pre_value=1),
            N(8, -1, pre=(2, 1), post=(0, 1), pre_value=2),
            N(12, 0, pre=(0, 1)),
        ],
    )
    case(
        "dual_values_linear_held",
        "Dual values at the end of linear and held segments. After a HELD "
        "segment Ts ignores the next knot's preValue: the segment (and EvalPreValue at that knot) keeps "
        "the held value (knot t=5 has preValue -1, but the value just before t=5 is 4).",
        [
            N(0, 0, "linear"),
            N(2, 4, "held", pre_value=1),
            N(5, 2, "linear", pre_value=-1),
            N(7, 3, "linear", pre_value=0),
        ],
        pre="linear",
        post="linear",
    )
    case(
        "dual_first_knot_extrap",
        "Dual-valued FIRST knot: Ts extrapolates before it from its preValue "
        "(held at preValue; linear pre-extrapolation from a dual-valued knot is flat).",
        [N(0, 1, post=(1, 1), pre_value=3), N(4, 2, pre=(0.5, 1))],
        pre="linear",
        post="linear",
    )
    case(
        "dual_last_knot_linear",
        "Dual-valued LAST knot with linear post-extrapolation: Ts makes the "
        "slope 0 (flat at the knot's value) instead of the tangent slope.",
        [N(0, 0, post=(1, 1)), N(4, 2, pre=(0.5, 1), pre_value=1)],
        pre="linear",
        post="linear",
    )

    # extrapolation
    ex_knots = [
        N(0, 0, pre=(-3, 1), post=(1, 1)),
        N(3, 2, pre=(0, 1), post=(0, 1)),
        N(6, 1, pre=(0.5, 1), post=(4, 1)),
    ]
    case(
        "extrap_linear_curve",
        "Linear extrapolation after curve segments: Ts uses the INWARD tangent "
        "slope of the end knot (first knot's post slope, last knot's pre slope); the outward tangents "
        "(first knot's pre, last knot's post) are authored with different slopes and are ignored.",
        ex_knots,
        pre="linear",
        post="linear",
    )
    case("extrap_held", "Held extrapolation both sides.", ex_knots)
    case(
        "extrap_sloped",
        "Sloped extrapolation: pre slope -0.5, post slope 2.",
        ex_knots,
        pre=("sloped", -0.5),
        post=("sloped", 2.0),
    )
    case(
        "extrap_linear_after_linear_held",
        "Linear extrapolation after a linear first segment (segment slope) and a held last segment (flat).",
        [N(0, 0, "linear"), N(2, 2, "curve", post=(0, 0.5)), N(4, 1, "held"), N(6, 3, "held")],
        pre="linear",
        post="linear",
    )
    case(
        "extrap_linear_zero_width",
        "Curve knots with zero-width tangents (the segment is a straight line "
        "in value) but non-zero slopes: Ts' linear extrapolation still uses the slopes, which our "
        "channel handles ([0, 0]) cannot carry, so the channel states the slopes explicitly.",
        [N(0, 0, pre=(5, 0), post=(3, 0)), N(4, 2, pre=(-1, 0), post=(7, 0))],
        pre="linear",
        post="linear",
    )
    loop_knots = [
        N(0, 0, post=(1, 1)),
        N(2, 3, pre=(0, 0.5), post=(0, 0.5)),
        N(5, 1, pre=(-1, 1), post=(0, 1)),
        N(6, 2, pre=(1, 0.3)),
    ]
    for m in ("loopRepeat", "loopReset", "loopOscillate"):
        case(
            f"extrap_{m}_both",
            f"{m} before and after. Ts evaluates right-continuously at iteration "
            f"boundaries, INCLUDING the last knot time itself (which already belongs to the first "
            f"post-iteration).",
            loop_knots,
            pre=m,
            post=m,
        )
    case(
        "extrap_loopRepeat_post_held_pre",
        "loopRepeat after only (held before).",
        loop_knots,
        post="loopRepeat",
    )
    case(
        "extrap_loopReset_pre_linear_post",
        "loopReset before, linear after.",
        loop_knots,
        pre="loopReset",
        post="linear",
    )
    case(
        "extrap_loopOscillate_pre_sloped_post",
        "loopOscillate before, sloped (-1) after.",
        loop_knots,
        pre="loopOscillate",
        post=("sloped", -1.0),
    )
    case(
        "extrap_loops_linear_knots",
        "Linear knots with loopRepeat before and loopReset after: discontinuous "
        "loop boundaries, exact boundary times included.",
        [N(0, 0, "linear"), N(2, 1, "linear"), N(4, 3, "linear")],
        pre="loopRepeat",
        post="loopReset",
    )
    case(
        "extrap_loops_held_knots",
        "Held knots with loopOscillate before and loopRepeat after.",
        [N(0, 0, "held"), N(1, 2, "held"), N(3, 1, "held")],
        pre="loopOscillate",
        post="loopRepeat",
    )
    case(
        "extrap_loopRepeat_dual_first",
        "loopRepeat with a dual-valued first knot. Ts' per-iteration value "
        "offset differs per side: AFTER the knots it is last.value - first.value (continuous on the right "
        "side), BEFORE them it is last.preValue - first.preValue (continuous with the first knot's "
        "preValue on the left); here 1 after, 2 before.",
        [N(0, 1, post=(1, 1), pre_value=0), N(2, 3, pre=(0, 0.5), post=(0, 0.5)), N(4, 2, pre=(-1, 1))],
        pre="loopRepeat",
        post="loopRepeat",
    )
    case(
        "extrap_loopRepeat_dual_last",
        "loopRepeat with dual-valued first AND last knots (offset 1 after = "
        "last.value - first.value, 5 before = last.preValue - first.preValue).",
        [N(0, 1, "linear", pre_value=0), N(2, 3, "linear"), N(4, 2, "linear", pre_value=5)],
        pre="loopRepeat",
        post="loopRepeat",
    )
    case(
        "single_knot_linear",
        "A single knot: linear extrapolation is flat.",
        [N(2, 1.5, pre=(1, 1), post=(1, 1))],
        pre="linear",
        post="linear",
    )
    case(
        "single_knot_sloped",
        "A single knot with sloped extrapolation (0.5 before, -2 after).",
        [N(2, 1.5)],
        pre=("sloped", 0.5),
        post=("sloped", -2.0),
    )

    # anti-regression: widths normalised to the unit interval (segment 0..1, then scaled by 4)
    shapes = {
        "both_long": ((1.5, 0.9), "both tangents long (1.5, 0.9 of the interval): regressive"),
        "bold": ((1.2, 0.2), "a 'bold' tangent (1.2, 0.2): outside the interval but NOT regressive"),
        "end_long": ((0.5, 2.0), "long end tangent (0.5, 2.0): regressive"),
        "start_only": ((2.0, 0.0), "long start tangent, zero end tangent (2.0, 0)"),
    }
    for sname, ((a, b), sdesc) in shapes.items():
        for anti in ("none", "contain", "keepRatio", "keepStart"):
            L = 4.0
            how = {
                "none": "no authoring-time fix: Ts stores the regressive widths and de-regresses "
                "each segment with Keep Ratio at EVALUATION time",
                "contain": "Contain: each width clamped to the interval at SetKnot time",
                "keepRatio": "Keep Ratio: both widths scaled to the non-regression ellipse, minus "
                "1e-5 of the interval, at SetKnot time",
                "keepStart": "Keep Start: end width shortened to the ellipse (start width capped at "
                "4/3, end then 1/3), minus 1e-5, at SetKnot time",
            }[anti]
            case(
                f"antiregression_{sname}_{anti}",
                f"{sdesc}; mode {anti}: {how}. 'resolved' has the stored widths.",
                [
                    N(0, 0, pre=(1, 1), post=(3, a * L)),
                    N(L, 2, pre=(-1, b * L), post=(0, 1)),
                    N(L + 3, 0, pre=(0, 1)),
                ],
                anti=anti,
            )

    # near-vertical / extreme tangents
    case(
        "near_vertical_tangents",
        "Very steep tangents (slopes 1e4 and -1e4) with widths at the interval.",
        [N(0, 0, post=(1e4, 1)), N(1, 1, pre=(1e4, 1), post=(-1e4, 0.5)), N(3, 0, pre=(0, 1))],
    )
    case(
        "single_vertical_limit",
        "Both tangents exactly the interval long (ellipse point (1, 1)): a "
        "single vertical in the middle, not regressive.",
        [N(0, 0, post=(0, 2)), N(2, 1, pre=(0, 2))],
        anti="none",
    )
    case(
        "vertical_at_start",
        "Start tangent 4/3 and end 1/3 of the interval (the longest non-regressive "
        "pair): vertical at 1/9 of the segment.",
        [N(0, 0, post=(0, 4 / 3 * 3)), N(3, 2, pre=(0, 1 / 3 * 3))],
        anti="none",
    )
    case(
        "tiny_times",
        "Knots 1e-6 apart.",
        [
            N(0, 0, post=(1e6, 3e-7)),
            N(1e-6, 1, pre=(0, 3e-7), post=(0, 5e-7)),
            N(2.5e-6, -1, pre=(-2e6, 5e-7)),
        ],
        pre="linear",
        post="linear",
    )
    case(
        "huge_times",
        "Knots near t = 1e7 frames.",
        [N(1e7, 0, post=(0.5, 4)), N(1e7 + 10, 5, pre=(0, 3), post=(0, 3)), N(1e7 + 40, 2, pre=(-0.2, 10))],
        pre="linear",
        post="linear",
    )
    case(
        "huge_times_1e9",
        "Knots near t = 1e9 with a loopRepeat after.",
        [N(1e9, 0, post=(1, 1)), N(1e9 + 8, 2, pre=(0, 2))],
        post="loopRepeat",
    )
    rng = np.random.default_rng(7)
    rk, t = [], 0.0
    for i in range(10):
        w1, w2 = rng.uniform(0.2, 1.0, 2)
        rk.append(
            N(
                t,
                float(np.round(rng.normal(0, 2), 3)),
                ["curve", "curve", "linear", "held"][i % 4] if i % 3 else "curve",
                pre=(float(np.round(rng.normal(0, 2), 3)), float(np.round(w1, 3))),
                post=(float(np.round(rng.normal(0, 2), 3)), float(np.round(w2, 3))),
            )
        )
        t += float(np.round(rng.uniform(0.5, 4), 2))
    case(
        "random_ten_knots_bezier",
        "Ten knots with random values, slopes, widths and interpolations.",
        rk,
        pre="linear",
        post="loopOscillate",
    )
    case(
        "random_ten_knots_hermite",
        "The same ten knots on a Hermite spline.",
        rk,
        curve="hermite",
        pre="loopRepeat",
        post="linear",
    )


def main():
    define_cases()
    out = []
    for spec in CASES:
        s = build(spec)
        knots = stored_knots(s)
        notes = []
        channel = our_channel(spec, s, knots, notes)
        times = sample_times(spec, knots)
        values = [s.Eval(t) for t in times]
        pre_values = [[k["time"], s.EvalPreValue(k["time"])] for k in knots]
        desc = spec["description"]
        if spec["anti"] == "none":
            desc += " (channel anti_regression keep_ratio = what Ts applies at evaluation time.)"
        if notes:
            desc += " NOTE: " + "; ".join(notes) + "."
        out.append(
            {
                "name": spec["name"],
                "description": desc,
                "usd": describe(spec),
                "resolved": knots,
                "has_regressive_tangents": bool(s.HasRegressiveTangents()),
                "channel": channel,
                "times": times,
                "values": values,
                "pre_values_at_knots": pre_values,
                "value_range": max(values) - min(values),
            }
        )
        out[-1]["rtol"] = suggested_rtol(out[-1])
    v = Usd.GetVersion()
    doc = {
        "generator": "tests/reference/make_usd_fixtures.py",
        "usd_version": ".".join(str(x) for x in v),
        "ts_default_anti_regression_mode": str(Ts.Spline.GetAntiRegressionAuthoringMode()),
        "precision": "Ts evaluates in double precision; all numbers are full-precision doubles.",
        "time_unit": "frame",
        "fps": 24,
        "cases": out,
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(doc, separators=(",", ":")) + "\n")
    print(f"wrote {OUT} with {len(out)} cases, {OUT.stat().st_size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()

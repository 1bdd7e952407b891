"""Analysis (derivatives, extrema, continuity, discontinuities) and the motion report."""

from __future__ import annotations

import json

import numpy as np
import pytest

from motioncurves import Clip, Curve, Key
from motioncurves import analysis as A
from motioncurves.report import Threshold, format_text, motion_report


def sine_keys(step: float = 5.0, frames: float = 240.0) -> list[Key]:
    t = np.arange(0, frames + 1, step)
    return [Key(float(a), float(10 * np.sin(2 * np.pi * a / 60)), tangent="auto") for a in t]


def smooth_curve() -> Curve:
    return Curve(sine_keys(), pre="cycle", post="cycle", unit="cm")


def kinked_curve(at: int = 12, scale: float = 0.7) -> Curve:
    """The smooth curve with a velocity discontinuity at key ``at`` (frame 5 * at)."""
    keys = sine_keys()
    c = Curve(keys, pre="cycle", post="cycle")
    hin, hout = c.handles
    keys[at] = keys[at].replace(tangent=("free", "free"), in_handle=tuple(hin[at]),
                                out_handle=(float(hout[at][0]), float(hout[at][1] * scale)))
    return Curve(keys, pre="cycle", post="cycle", unit="cm")


def test_derivatives_match_finite_differences() -> None:
    c = smooth_curve()
    t = np.linspace(10, 200, 400) + 0.37  # off the knots, where jerk jumps
    t = t[np.abs(t / 5 - np.round(t / 5)) > 1e-3]
    h = 1e-4
    for d, f in ((1, A.velocity), (2, A.acceleration), (3, A.jerk)):
        num = (np.asarray(c(t + h, d - 1)) - np.asarray(c(t - h, d - 1))) / (2 * h)
        np.testing.assert_allclose(f(c, t), num, rtol=1e-5, atol=1e-6)
    with pytest.raises(ValueError):
        A.derivative(c, t, -1)


def test_extrema_and_continuity() -> None:
    c = smooth_curve()
    ex = A.extrema(c)
    maxima = [e.t for e in ex if e.kind == "max"]
    minima = [e.t for e in ex if e.kind == "min"]
    np.testing.assert_allclose(maxima, [15, 75, 135, 195], atol=1e-6)
    np.testing.assert_allclose(minima, [45, 105, 165, 225], atol=1e-6)
    cont = A.continuity(c)
    assert all(k.order >= 1 for k in cont)
    kinked = A.continuity(kinked_curve())
    assert [k.t for k in kinked if k.order == 0] == [60.0]
    steps = Curve([Key(0, 0, interp="constant"), Key(10, 1, interp="linear"), Key(20, 3)])
    assert [k.name for k in A.continuity(steps)] == ["C-1 (jump)"]


def test_discontinuities_lowest_order_only_and_significance() -> None:
    d = A.discontinuities(kinked_curve())
    assert [(x.t, x.what) for x in d] == [(60.0, "velocity")]
    assert d[0].jump < 0
    # a densely keyed linear channel: every knot has a small velocity jump; only outliers count
    t = np.arange(0, 200.0)
    y = np.sin(t / 10)
    y[100:] += 0.0  # smooth
    lin = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, y, strict=True)])
    assert A.discontinuities(lin) == []
    y2 = y.copy()
    y2[150:] += np.arange(50) * 0.2  # a sudden change of speed at frame 150
    lin2 = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, y2, strict=True)])
    assert [(x.t, x.what) for x in A.discontinuities(lin2)] == [(150.0, "velocity")]


def test_a_lone_cusp_or_jump_is_a_discontinuity() -> None:
    """With few knots there is no distribution of jumps to stand out of: one cusp is one flag."""
    from motioncurves import museum

    assert [(d.t, d.order) for d in A.discontinuities(museum.get("cusp"))] == [(6.0, 1)]
    assert [(d.t, d.order) for d in A.discontinuities(museum.get("dual_valued_jump"))] == [(10.0, 0)]
    assert [d.t for d in A.discontinuities(museum.get("steps")) if d.order == 0] == [6.0, 12.0, 24.0]


def test_jumps_where_the_keys_meet_the_extrapolation() -> None:
    from motioncurves import museum
    from motioncurves.extrapolation import Extrapolation

    saw = A.discontinuities(museum.get("sawtooth_cycle"))  # the cycle's seam, at both ends
    assert [(d.t, d.order, d.left, d.right) for d in saw] == [(0.0, 0, 1.0, 0.0), (24.0, 0, 1.0, 0.0)]
    # a step into the last key; a dual-valued first key whose pre-value is held before it
    step = Curve([Key(0, 0.0, "linear"), Key(10, 1.0, "constant"), Key(20, 3.0)])
    assert [(d.t, d.order, d.left, d.right) for d in A.discontinuities(step)] == [(10.0, 1, 0.1, 0.0),
                                                                                  (20.0, 0, 1.0, 3.0)]
    dual = Curve([Key(0, 1.0, "linear", v_in=4.0), Key(10, 2.0)])
    assert [(d.t, d.left, d.right) for d in A.discontinuities(dual)] == [(0.0, 4.0, 1.0)]
    # smooth ends: nothing (held, straight, a cycle whose ends meet, an offset cycle)
    for pre, post in (("constant", "constant"), ("linear", "linear"), ("cycle", "cycle"),
                      ("cycle_offset", "cycle_offset")):
        c = Curve([Key(0, 0.0), Key(10, 2.0), Key(20, 0.0 if pre == "cycle" else 4.0)], pre=pre, post=post)
        assert not [d for d in A.discontinuities(c) if d.order == 0], (pre, post)
    loop = Curve([Key(0, 0.0, "linear"), Key(10, 1.0)], pre=Extrapolation("cycle_offset"),
                 post=Extrapolation("oscillate"))
    assert not A.discontinuities(loop)


def test_report_flags_injected_velocity_discontinuity_and_nothing_else() -> None:
    clip = Clip({"smooth": smooth_curve(), "kinked": kinked_curve(at=12)}, fps=24)
    rep = motion_report(clip)
    assert len(rep.flags) == 1, [f.to_dict() for f in rep.flags]
    f = rep.flags[0]
    assert (f.kind, f.channel, f.frames) == ("discontinuity", "kinked", (60, 60))
    assert "velocity" in f.detail
    # the jump in the report is per second
    left = float(kinked_curve().piecewise.one_sided(np.array([60.0]), 1, "left")[0])
    right = float(kinked_curve().piecewise.one_sided(np.array([60.0]), 1, "right")[0])
    assert f.peak == pytest.approx((right - left) * 24)
    # elsewhere: the same kink at another key is found there
    rep2 = motion_report(Clip({"k": kinked_curve(at=31)}, fps=24))
    assert [(x.kind, x.frames) for x in rep2.flags] == [("discontinuity", (155, 155))]


def test_report_speed_hold_overshoot_and_value_jump() -> None:
    keys = [Key(0, 0, interp="linear"), Key(10, 0, interp="linear"), Key(20, 0, tangent="auto"),
            Key(30, 10, tangent="auto"), Key(40, 10.5, tangent="auto"), Key(50, 0, interp="constant"),
            Key(60, 50, interp="linear"), Key(70, 40, interp="linear"), Key(72, 0, interp="linear"), Key(90,
                                                                                                         1)]
    c = Curve(keys, unit="deg")
    rep = motion_report(Clip({"a": c}, fps=30), speed="300", hold_frames=8)
    kinds = {f.kind for f in rep.flags}
    assert {"hold", "overshoot", "speed", "discontinuity"} <= kinds
    hold = next(f for f in rep.flags if f.kind == "hold")
    assert hold.frames[0] == 0 and hold.frames[1] >= 19
    jump = [f for f in rep.flags if f.kind == "discontinuity" and "value" in f.detail]
    assert jump and jump[0].frames == (60, 60)
    fast = [f for f in rep.flags if f.kind == "speed"]
    assert [x.frames for x in fast] == [(70, 71)]  # 20 deg per frame = 600 deg/s
    text = format_text(rep)
    assert "hold" in text and "frames 0-" in text
    doc = rep.to_dict()
    json.dumps(doc, allow_nan=False)
    assert [f["frames"] for f in doc["flags"] if f["kind"] == "hold"] == [[0, 20], [50, 59]]


def test_report_thresholds() -> None:
    assert Threshold.parse("4sigma") == Threshold(4.0, True)
    assert Threshold.parse("12.5") == Threshold(12.5, False)
    assert Threshold.parse("off").resolve(np.ones(3)) is None
    with pytest.raises(ValueError):
        Threshold.parse("fast")
    x = np.concatenate([np.ones(100), [50.0]])
    lim = Threshold.parse("10sigma").resolve(x)
    assert lim is not None and 1.0 <= lim < 50.0


def test_relative_thresholds_ignore_holds() -> None:
    # a foot planted for half the cycle, then one step: the step is not an outlier of the channel
    t = np.arange(60, dtype=float)
    v = np.where(t < 30, 0.0, 0.2 * np.sin(np.pi * (t - 30) / 30) ** 2)
    step = Clip({"foot.ty": Curve([Key(a, b, "linear") for a, b in zip(t, v, strict=True)])}, fps=30)
    flags = motion_report(step).flags
    assert {f.kind for f in flags} == {"hold"}, [f.detail for f in flags]
    # a real spike during the moving part still is
    v2 = v.copy()
    v2[45] += 0.2
    spiked = Clip({"foot.ty": Curve([Key(a, b, "linear") for a, b in zip(t, v2, strict=True)])}, fps=30)
    kinds = {f.kind for f in motion_report(spiked).flags if f.t0 <= 45 <= f.t1}
    assert kinds & {"speed", "acceleration", "jerk", "discontinuity"}, kinds


def test_raw_samples_flag_their_jumps_not_their_kinks() -> None:
    t = np.arange(120, dtype=float)
    v = 30 * np.sin(t / 12) + np.random.default_rng(5).normal(0, 0.05, len(t))
    v[70:] += 180.0  # an Euler flip from frame 70 on
    c = Clip({"hips.rz": Curve([Key(a, b, "linear") for a, b in zip(t, v, strict=True)], unit="degree")}, fps=120)
    flags = [f for f in motion_report(c).flags if f.kind == "discontinuity"]
    assert [f.frames for f in flags] == [(69, 70)] and "value jumps by +1" in flags[0].detail
    assert all(f.kind == "discontinuity" or not (66 <= f.t0 <= 73) for f in motion_report(c).flags), \
        "derivative spans beside the jump are folded into it"


def test_raw_samples_flag_an_injected_kink_and_nothing_else() -> None:
    t = np.arange(0, 240, dtype=float)
    v = 10 * np.sin(t / 40) + np.random.default_rng(2).normal(0, 1e-3, len(t))
    v[120:] += 0.4 * (t[120:] - 120)  # the velocity jumps at frame 120
    c = Clip({"a": Curve([Key(a, b, "linear") for a, b in zip(t, v, strict=True)])}, fps=24)
    flags = motion_report(c).flags
    assert [(f.kind, f.frames) for f in flags] == [("discontinuity", (120, 120))], [f.detail for f in flags]
    assert flags[0].peak == pytest.approx(0.4 * 24, rel=0.05) and "velocity jumps" in flags[0].detail


def test_report_on_dense_samples_uses_sample_derivatives() -> None:
    t = np.arange(0, 240.0)
    y = 5 * np.sin(t / 15)
    y[120] += 3.0  # a one-frame glitch
    c = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, y, strict=True)])
    rep = motion_report(Clip({"m": c}, fps=120))
    assert rep.channels[0].derivatives == "from samples"
    assert rep.flags and all(115 <= f.frames[0] <= 125 for f in rep.flags)

"""Editing: insert (shape exact), delete (refit), move, retime, snap, fps, units, bake, modes."""

from __future__ import annotations

import numpy as np
import pytest

from motioncurves import Clip, Curve, Extrapolation, Key
from motioncurves import edit as E
from motioncurves.bspline import BSplineCurve
from motioncurves.quaternion import QuaternionCurve, QuaternionKey

RNG = np.random.default_rng(20240608)


def random_keys(n: int, interp: str, mode: str = "free", seed: int = 0) -> list[Key]:
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(2.0, 12.0, n))
    v = rng.normal(0.0, 5.0, n)
    keys = []
    for i in range(n):
        left = t[i] - t[i - 1] if i else 4.0
        right = t[i + 1] - t[i] if i + 1 < n else 4.0
        a, b = rng.uniform(0.05, 0.95) * left, rng.uniform(0.05, 0.95) * right
        keys.append(Key(t[i], v[i], interp=interp, tangent=mode, in_handle=(-a, rng.normal() * a),
                        out_handle=(b, rng.normal() * b)))
    return keys


def assert_same_shape(a: Curve, b: Curve, n: int = 1000, pad: float = 5.0, rtol: float = 1e-12) -> None:
    lo, hi = a.times[0] - pad, a.times[-1] + pad
    ts = np.sort(np.concatenate([np.linspace(lo, hi, n), RNG.uniform(lo, hi, n)]))
    va, vb = np.asarray(a(ts)), np.asarray(b(ts))
    scale = max(1.0, float(np.max(np.abs(va))))
    err = float(np.max(np.abs(va - vb)))
    assert err <= rtol * scale, f"shape changed by {err:.3g}"


# -------------------------------------------------------------------------------------------------
# insert
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("weighted", [True, False])
@pytest.mark.parametrize("interp", ["bezier", "linear", "constant", "step_next"])
def test_insert_keeps_shape_1000_times(weighted: bool, interp: str) -> None:
    c = Curve(random_keys(8, interp, seed=3), weighted=weighted)
    lo, hi = c.times[0], c.times[-1]
    times = np.random.default_rng(7).uniform(lo, hi, 1000)
    for t in times[:40]:  # 40 insertions into one curve: errors must not accumulate
        c2 = E.insert_key(c, float(t))
        assert len(c2.keys) == len(c.keys) + 1
        assert_same_shape(c, c2)
        c = c2
    ts = np.linspace(lo, hi, 1000)
    base = Curve(random_keys(8, interp, seed=3), weighted=weighted)
    np.testing.assert_allclose(np.asarray(c(ts)), np.asarray(base(ts)), rtol=0, atol=1e-12 * 20)


def test_insert_at_1000_random_times_each_exact() -> None:
    base = Curve(random_keys(6, "bezier", seed=11))
    lo, hi = base.times[0], base.times[-1]
    ts = np.linspace(lo, hi, 1000)
    ref = np.asarray(base(ts))
    for t in np.random.default_rng(1).uniform(lo, hi, 1000):
        c2 = E.insert_key(base, float(t))
        # the new key sits on the curve, and the curve is unchanged
        assert abs(float(c2(float(t))) - float(base(float(t)))) <= 1e-12 * 10
        np.testing.assert_allclose(np.asarray(c2(ts)), ref, rtol=0, atol=1e-11)


@pytest.mark.parametrize("mode", ["auto_clamped", "auto", "vector", "flat", "catmull_rom", "natural",
                                  "aligned"])
def test_insert_with_automatic_modes_pins_what_would_move(mode: str) -> None:
    keys = random_keys(7, "bezier", mode="free", seed=5)
    if mode != "aligned":
        keys = [k.replace(tangent=mode, in_handle=None, out_handle=None) for k in keys]
    c = Curve(keys)
    c2 = E.insert_keys(c, [c.times[1] + 0.3, (c.times[3] + c.times[4]) / 2, c.times[-1] - 0.1])
    assert_same_shape(c, c2)
    new = [k for k in c2.keys if k.t not in set(c.times.tolist())]
    assert all(k.tangent == ("aligned", "aligned") for k in new)


def test_insert_neighbours_become_explicit() -> None:
    c = Curve([Key(0, 0, tangent="auto_clamped"), Key(10, 5, tangent="auto_clamped"), Key(20, 1,
                                                                                          tangent="auto_clamped")],
              auto_smoothing="none")
    c2 = E.insert_key(c, 4.0)
    assert c2.keys[0].tangent[1] in ("free", "aligned") and c2.keys[0].out_handle is not None
    assert c2.keys[2].tangent[0] in ("free", "aligned") and c2.keys[2].in_handle is not None
    assert_same_shape(c, c2)


def test_insert_existing_time_and_outside() -> None:
    c = Curve([Key(0, 1, interp="linear"), Key(10, 3, interp="linear")], pre="linear", post="constant")
    assert E.insert_key(c, 10.0) is c
    before = E.insert_key(c, -5.0)
    after = E.insert_key(c, 25.0)
    assert before.times[0] == -5.0 and after.times[-1] == 25.0
    assert_same_shape(c, before, pad=20)
    assert_same_shape(c, after, pad=20)
    cyc = c.replace(post="cycle")
    with pytest.raises(ValueError, match="cycles"):
        E.insert_key(cyc, 30.0)


def test_insert_easing_says_why() -> None:
    c = Curve([Key(0, 0, interp="bounce"), Key(10, 1)])
    with pytest.raises(ValueError, match="easing"):
        E.insert_key(c, 3.0)


def test_insert_dual_valued_and_step_next() -> None:
    keys = [Key(0, 0, interp="step_next"), Key(5, 2, v_in=1.0, interp="bezier", tangent="free",
                                               in_handle=(-1, 0), out_handle=(1, 1)), Key(9, 0)]
    c = Curve(keys)
    c2 = E.insert_keys(c, [2.5, 7.0])
    assert_same_shape(c, c2)
    assert c2.keys[1].v == 2.0 and c2.keys[1].interp == "step_next"


def test_insert_bspline_knot_and_quaternion() -> None:
    b = BSplineCurve(3, (0, 0, 0, 0, 2, 5, 5, 5, 5), (0, 1, 3, -1, 2))
    b2 = E.insert_key(b, 3.3)
    ts = np.linspace(0, 5, 300)
    np.testing.assert_allclose(b2(ts), b(ts), atol=1e-12)
    assert len(b2.knots) == len(b.knots) + 1
    r = 0.7071067811865476
    q = QuaternionCurve((QuaternionKey(0, (0, 0, 0, 1)), QuaternionKey(10, (0, r, 0, r))))
    q2 = E.insert_key(q, 4.0)
    np.testing.assert_allclose(q2.evaluate(ts * 2), q.evaluate(ts * 2), atol=1e-12)


# -------------------------------------------------------------------------------------------------
# delete
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("weighted", [True, False])
def test_delete_what_insert_added_is_exact(weighted: bool) -> None:
    t = np.linspace(0, 96, 9)
    c = Curve([Key(a, b, tangent="auto_clamped") for a, b in zip(t, 10 * np.sin(t / 15), strict=True)],
              weighted=weighted)
    c2 = E.insert_keys(c, [13.0, 47.3, 80.1])
    idx = [i for i, k in enumerate(c2.keys) if k.t in (13.0, 47.3, 80.1)]
    c3, dev = E.delete_keys(c2, idx)
    assert len(c3.keys) == len(c.keys)
    assert dev < 1e-9
    assert_same_shape(c, c3, rtol=1e-9)


def test_delete_refits_and_reports_deviation() -> None:
    t = np.linspace(0, 96, 9)
    c = Curve([Key(a, b, tangent="auto_clamped") for a, b in zip(t, 10 * np.sin(t / 15), strict=True)])
    naive = c.with_keys([k for i, k in enumerate(c.keys) if i not in (3, 4)])
    c2, dev = E.delete_keys(c, [3, 4])
    ts = np.linspace(0, 96, 2001)
    measured = float(np.max(np.abs(np.asarray(c(ts)) - np.asarray(c2(ts)))))
    assert abs(measured - dev) <= 0.05 * dev + 1e-9
    naive_dev = float(np.max(np.abs(np.asarray(c(ts)) - np.asarray(naive(ts)))))
    assert dev < naive_dev  # the least-squares handles beat leaving the modes to recompute
    free, dev_free = E.delete_keys(c, [3, 4], keep_smooth=False)
    assert dev_free <= dev + 1e-12
    # the smooth neighbours stay smooth by default
    k2 = c2.keys[2]
    assert k2.tangent == ("aligned", "aligned")


def test_delete_errors() -> None:
    c = Curve([Key(0, 0), Key(1, 1)])
    with pytest.raises(ValueError, match="every key"):
        E.delete_keys(c, [0, 1])
    with pytest.raises(ValueError, match="out of range"):
        E.delete_keys(c, [5])


# -------------------------------------------------------------------------------------------------
# move, retime
# -------------------------------------------------------------------------------------------------


def test_move_keys_handles_follow_and_order_kept() -> None:
    c = Curve(random_keys(5, "bezier", seed=2))
    m = E.move_keys(c, [2], dt=0.5, dv=3.0)
    assert m.keys[2].t == c.keys[2].t + 0.5 and m.keys[2].v == c.keys[2].v + 3.0
    assert m.keys[2].out_handle == c.keys[2].out_handle
    passes = r"key 1 \(t=\S+ \u2192 \S+\) would pass key 2 \(t=\S+\), which is not selected"
    with pytest.raises(ValueError, match=passes):
        E.move_keys(c, [1], dt=1000.0)


def mixed_curve() -> Curve:
    return Curve([Key(0, 0, interp="constant"), Key(5, 2, interp="bezier", tangent="auto"),
                  Key(9, 1, interp="step_next"), Key(12, 4, interp="quad", easing="in"),
                  Key(20, -1, interp="linear"), Key(25, 3, tangent="free", in_handle=(-2, 1), out_handle=(1,
                                                                                                          1))],
                 pre=Extrapolation("linear", slope=0.5), post="linear")


def test_retime_scale_offset_reverse_exact() -> None:
    c = mixed_curve()
    ts = np.linspace(-5, 30, 3501)
    s = E.retime(c, scale=2.0, pivot=5.0, offset=3.0)
    np.testing.assert_allclose(np.asarray(s(5 + 2 * (ts - 5) + 3)), np.asarray(c(ts)), atol=1e-12)
    r = E.retime(c, reverse=True, pivot=10.0)
    on_keys = np.isin(np.round(ts, 9), c.times)
    np.testing.assert_allclose(np.asarray(r(20 - ts))[~on_keys], np.asarray(c(ts))[~on_keys], atol=1e-12)
    rr = E.retime(r, reverse=True, pivot=10.0)
    np.testing.assert_allclose(np.asarray(rr(ts)), np.asarray(c(ts)), atol=1e-12)
    with pytest.raises(ValueError):
        E.retime(c, scale=0.0)


def test_retime_warp() -> None:
    c = Curve(random_keys(6, "bezier", seed=9))
    lo, hi = c.times[0], c.times[-1]
    # linear warp new -> old: t_old = 2 T + 1
    warp = Curve([Key(0, 1, interp="linear"), Key(100, 201, interp="linear")], pre="linear", post="linear")
    w = E.retime(c, warp=warp)
    T = np.linspace((lo - 1) / 2, (hi - 1) / 2, 500)
    np.testing.assert_allclose(np.asarray(w(T)), np.asarray(c(2 * T + 1)), atol=1e-9)
    # a curved warp: keys land where warp(T) = t, with the same values
    bend = Curve([Key(0, 0, tangent="free", in_handle=(-10, -5), out_handle=(10, 5)),
                  Key(200, 200, tangent="free", in_handle=(-10, -20), out_handle=(10, 20))])
    w2 = E.retime(c, warp=bend)
    np.testing.assert_allclose(np.asarray(bend(w2.times)), c.times, atol=1e-9)
    np.testing.assert_allclose(w2.values, c.values)
    with pytest.raises(ValueError, match="increasing"):
        E.retime(c, warp=Curve([Key(0, 100, interp="linear"), Key(100, 0, interp="linear")]))


def test_snap_fps_units_roundtrip() -> None:
    c = Curve([Key(0.2, 0, interp="linear"), Key(4.6, 1, interp="linear"), Key(9.4, 3)])
    clip = Clip({"a": c}, fps=24)
    s = E.snap_to_frames(clip)
    assert s["a"].times.tolist() == [0.0, 5.0, 9.0]
    with pytest.raises(ValueError, match="same frame"):
        E.snap_to_frames(Curve([Key(0.2, 0), Key(0.4, 1)]))
    assert E.snap_to_frames(Curve([Key(0.2, 0), Key(0.4, 1)]), on_collision="keep_last").keys[0].v == 1
    sec = E.to_seconds(clip)
    assert sec.time_unit == "second"
    np.testing.assert_allclose(np.asarray(sec["a"](np.linspace(0, 0.4, 50))),
                               np.asarray(c(np.linspace(0, 0.4, 50) * 24)), atol=1e-12)
    back = E.to_frames(sec)
    np.testing.assert_allclose(back["a"].times, c.times, atol=1e-12)
    f30 = E.change_fps(clip, 30)  # same seconds: frame numbers scale by 30/24
    np.testing.assert_allclose(f30["a"].times, c.times * 30 / 24)
    assert f30.fps == 30
    same_frames = E.change_fps(clip, 30, keep="frames")
    np.testing.assert_allclose(same_frames["a"].times, c.times)
    sec30 = E.change_fps(sec, 30)
    np.testing.assert_allclose(sec30["a"].times, sec["a"].times)


def test_bake_linear_and_auto() -> None:
    c = Curve(random_keys(4, "bezier", seed=4))
    clip = Clip({"a": c}, fps=24)
    b = E.bake(clip)
    fr = b["a"].times
    # the end keys where they are (between frames), whole frames between
    assert fr[0] == c.times[0] and fr[-1] == c.times[-1]
    np.testing.assert_array_equal(fr[1:-1], np.arange(np.ceil(c.times[0]), np.floor(c.times[-1]) + 1))
    np.testing.assert_allclose(b["a"].values, np.asarray(c(fr)))
    assert all(k.interp == "linear" for k in b["a"].keys)
    half = E.bake(clip, step=0.5, interp="auto")
    assert np.allclose(np.diff(half["a"].times)[1:-1], 0.5) and half["a"].times[-1] == c.times[-1]
    assert all(k.interp == "bezier" and k.tangent == ("auto_clamped", "auto_clamped") for k in half["a"].keys)
    sub = E.bake(c, step=0.25, start=c.times[0], stop=c.times[0] + 2)
    t0 = c.times[0]  # the window's ends, the multiples of 0.25 between
    np.testing.assert_array_equal(sub.times, np.concatenate([[t0], np.arange(11.5, 13.26, 0.25), [t0 + 2]]))


def test_set_interpolation_and_tangents() -> None:
    c = Curve([Key(0, 0, tangent="auto_clamped"), Key(10, 5, tangent="auto_clamped"), Key(20, 1,
                                                                                          tangent="auto_clamped")])
    free = E.set_tangents(c, [1], "free")
    assert free.keys[1].tangent == ("free", "free")
    assert_same_shape(c, free)  # switching to free keeps the resolved handles
    vec = E.set_tangents(c, None, "vector", side="out")
    assert vec.keys[0].tangent == ("auto_clamped", "vector")
    lin = E.set_interpolation(c, slice(0, 1), "linear")
    assert lin.keys[0].interp == "linear" and lin.keys[1].interp == "bezier"
    assert float(lin(5.0)) == pytest.approx(2.5)
    with pytest.raises(ValueError):
        E.set_interpolation(c, [0], "wobbly")

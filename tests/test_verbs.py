"""The verb functions ``edit.insert``, ``edit.delete``, ``fit.smooth`` and ``fit.euler_filter``.

Every claim is measured on the continuous curve with :mod:`motioncurves.measure` (every break of
input and output, >= 8 points per interval, one-sided limits, two periods into each
extrapolation): inserting keys leaves the curve the same function of time to 1e-12 everywhere,
extrapolation included, on the museum's curves and on seeded random curves of every
interpolation, tangent mode, weighting and extrapolation.
"""

from __future__ import annotations

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import edit, fit, measure, museum
from motioncurves.keys import EASING_INTERPS, TANGENTS
from motioncurves.quaternion import QuaternionCurve, quaternion_keys

#: exhibits with a weighted segment whose x(u) is (nearly) stationary inside: some halves would
#: need handles that anti-regression repairs, so insert refuses there
EDGE_OF_REGRESSION = {"near_vertical_handles", "overreaching_handles"}
MODES = ("constant", "linear", "cycle", "cycle_offset", "oscillate")
INTERPS = ("bezier", "linear", "constant", "step_next")


def random_curve(seed: int) -> mc.Curve:
    """Keys of random interpolations and tangent modes, weighted or not, random extrapolation."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 9))
    t = np.cumsum(rng.uniform(0.5, 8.0, n)) - 3.0
    v = rng.normal(0.0, 4.0, n)
    keys = []
    for i in range(n):
        mode = str(rng.choice(TANGENTS))
        a, b = rng.uniform(0.05, 0.95, 2)
        left = t[i] - t[i - 1] if i else 2.0
        right = t[i + 1] - t[i] if i + 1 < n else 2.0
        hin = (-a * left, float(rng.normal() * left)) if mode in ("free", "aligned") else None
        hout = (b * right, float(rng.normal() * right)) if mode in ("free", "aligned") else None
        keys.append(mc.Key(float(t[i]), float(v[i]), interp=str(rng.choice(INTERPS)), tangent=mode,
                           in_handle=hin, out_handle=hout))
    pre, post = (mc.Extrapolation(str(rng.choice(MODES))) for _ in range(2))
    return mc.Curve(keys, weighted=bool(rng.integers(0, 2)), pre=pre, post=post)


def scale_of(c: object) -> float:
    t = measure.dense_times(c)
    return max(1.0, float(np.max(np.abs(np.asarray(c(t))))))  # type: ignore[operator]


def assert_identical(a: object, b: object) -> None:
    """``b`` is ``a`` on the dense grid of both: within 1e-12 of the value scale, plus what one
    rounding of the time moves the value where the curve is near vertical: a Bezier segment is
    evaluated by solving x(u) = t, x's control points of the size T of the key times, so time is
    resolved to about eps T and the value to |a'(t)| eps T."""
    grid = measure.dense_times(a, b)
    va, vb = np.asarray(a(grid)), np.asarray(b(grid))  # type: ignore[operator]
    slope = np.nan_to_num(np.abs(np.asarray(a(grid, 1))), nan=0.0, posinf=0.0)  # type: ignore[operator]
    span = max(1.0, float(np.max(np.abs(grid[np.isfinite(grid)]))))
    tol = 1e-12 * scale_of(a) + 8 * np.finfo(float).eps * span * slope
    bad = np.flatnonzero(~(np.abs(va - vb) <= tol))
    assert not len(bad), f"differs by {abs(va[bad[0]] - vb[bad[0]]):.3g} at t={grid[bad[0]]!r} (tol {tol[bad[0]]:.3g})"
    d = measure.deviation(a, b)  # the figure a user would see, on the same grid
    assert d.value <= float(np.max(tol)), d


def insertable_times(c: mc.Curve, rng: np.random.Generator, k: int = 6) -> np.ndarray:
    """Random times inside the keys, off easing segments (which no keys reproduce exactly)."""
    t = c.times
    ok = [i for i in range(len(t) - 1) if c.keys[i].interp not in EASING_INTERPS]
    if not ok:
        return np.zeros(0)
    seg = rng.choice(ok, k)
    return t[seg] + rng.uniform(0.02, 0.98, k) * (t[seg + 1] - t[seg])


# -------------------------------------------------------------------------------------------------
# insert
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(40))
def test_insert_keeps_random_curves_identical(seed: int) -> None:
    c = random_curve(seed)
    ts = insertable_times(c, np.random.default_rng(1000 + seed))
    # and keys outside the keys where neither side cycles (a cycle repeats the keyed range)
    if not (c.pre.cyclic or c.post.cyclic):
        ts = np.append(ts, [c.times[0] - 1.5, c.times[-1] + 2.5])
    elif not c.pre.cyclic or not c.post.cyclic:
        side = "pre" if c.pre.cyclic else "post"
        with pytest.raises(ValueError, match=rf"{side} extrapolation cycles"):
            edit.insert(c, c.times[0] - 1.5 if not c.pre.cyclic else c.times[-1] + 2.5)
    c2 = edit.insert(c, ts)
    assert len(c2.keys) == len(c.keys) + len(np.unique(ts))
    assert_identical(c, c2)
    assert measure.deviation(c, c2).points >= 8 * (len(c2.keys) - 1)


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_insert_keeps_the_museum_identical(name: str) -> None:
    ch = museum.exhibits()[name]()
    if isinstance(ch, mc.Curve):
        ts = insertable_times(ch, np.random.default_rng(7))
        if len(ts):  # and every segment's middle (the overreaching exhibit's vertical tangent)
            ts = np.concatenate([ts, 0.5 * (ch.times[:-1] + ch.times[1:])[
                [ch.keys[i].interp not in EASING_INTERPS for i in range(len(ch.keys) - 1)]]])
        easing = [i for i in range(len(ch.keys) - 1) if ch.keys[i].interp in EASING_INTERPS]
        if easing:  # an easing segment refuses, naming itself
            i = easing[0]
            with pytest.raises(ValueError, match=rf"segment {i} uses the '{ch.keys[i].interp}' easing"):
                edit.insert(ch, 0.5 * (ch.times[i] + ch.times[i + 1]))
        if not len(ts):
            return
    else:  # a B-spline: a knot anywhere inside
        lo, hi = ch.piecewise.domain
        ts = lo + (hi - lo) * np.array([0.13, 0.5, 0.77])
    refused = []
    for t in ts:  # each insertion keeps the curve, or is refused saying why (never a silent change)
        try:
            out = edit.insert(ch, t)
        except ValueError as e:
            assert "edge of regression" in str(e), e
            refused.append(t)
            continue
        assert_identical(ch, out)
    # only the exhibits with a vertical tangent inside a weighted segment refuse, and not everywhere
    assert not refused or (name in EDGE_OF_REGRESSION and len(refused) < len(ts)), (name, refused)


def test_insert_into_a_clip_every_channel_or_some() -> None:
    clip = mc.load_example("bouncing_ball")
    times = [3.3, 11.0, 17.25]
    out = edit.insert(clip, times)
    for n in clip.channels:
        assert set(times) <= set(out[n].times.tolist())
        assert_identical(clip[n], out[n])
    one = edit.insert(clip, 5.0, channels=["ball.ty"])
    assert 5.0 in one["ball.ty"].times and 5.0 not in one["ball.tx"].times
    assert one["ball.tx"] is clip["ball.tx"]


def test_insert_into_rotation_and_bspline_channels() -> None:
    q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0)), (20, (1, 0, 0, 0))]))
    q2 = edit.insert(q, [4.0, 15.0])
    assert len(q2.keys) == 5
    assert measure.angle_deviation(q, q2).value <= 1e-12
    b = mc.BSplineCurve(t=[0, 0, 0, 0, 2, 5, 9, 9, 9, 9], c=[0, 3, -1, 2, 4, 0], k=3)
    b2 = edit.insert(b, np.array([1.0, 7.5]))
    assert len(b2.knots) == len(b.knots) + 2
    assert_identical(b, b2)


def test_insert_errors_name_what_is_wrong() -> None:
    clip = mc.Clip({"a": mc.Curve([mc.Key(0, 0.0, interp="sine"), mc.Key(10, 1.0)]),
                    "b": mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])})
    with pytest.raises(ValueError, match=r"^channel a: cannot insert a key at t=5"):
        edit.insert(clip, 5.0)
    with pytest.raises(ValueError, match=r"no channel 'c'"):
        edit.insert(clip, 5.0, channels=["c"])
    with pytest.raises(TypeError, match=r"write channels=\['b'\]"):
        edit.insert(clip, 5.0, channels="b")
    with pytest.raises(ValueError, match=r"times\[1\] is nan"):
        edit.insert(clip["b"], [1.0, np.nan])
    with pytest.raises(TypeError, match=r"^times must be real numbers, got None"):
        edit.insert(clip["b"], None)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"single channel"):
        edit.insert(clip["b"], 1.0, channels=["b"])
    cyc = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)], post="cycle")
    with pytest.raises(ValueError, match=r"post extrapolation cycles"):
        edit.insert(cyc, 15.0)


# -------------------------------------------------------------------------------------------------
# delete
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(12))
def test_delete_what_insert_added_gives_the_curve_back(seed: int, numpy_path: None) -> None:
    # (numpy_path: the deviation edit.delete measured and the one measured here evaluate the curves in
    # separate calls, compared exactly; with fast=None the kernels may load between them)
    rng = np.random.default_rng(seed)
    # smooth unweighted keys: the refit of one Hermite segment over an inserted key is exact
    t = np.cumsum(rng.uniform(1.0, 6.0, 6))
    c = mc.Curve([mc.Key(float(a), float(b), tangent="auto_clamped") for a, b in zip(t, rng.normal(0, 3, 6),
                                                                                     strict=True)],
                 pre=str(rng.choice(["constant", "linear"])), post=str(rng.choice(["constant", "linear", "cycle"])))
    ts = t[1:4] + rng.uniform(0.2, 0.8, 3) * np.diff(t)[1:4]
    busy = edit.insert(c, ts)
    back, dev = edit.delete(busy, times=ts, full_output=True)
    assert len(back.keys) == len(c.keys)
    np.testing.assert_array_equal(back.times, c.times)
    assert dev.value == measure.deviation(busy, back).value
    assert dev.value <= 1e-9 * scale_of(c)


@pytest.mark.parametrize("seed", range(10))
def test_delete_reports_the_measured_deviation_and_refits(seed: int, numpy_path: None) -> None:
    # (numpy_path: the deviation edit.delete measured and the one measured here evaluate the curves in
    # separate calls, compared exactly; with fast=None the kernels may load between them)
    c = random_curve(500 + seed)
    if len(c.keys) < 4:
        c = edit.insert(c, 0.5 * (c.times[0] + c.times[1]))
    kill = [1, len(c.keys) - 2]
    new, dev = edit.delete(c, kill, full_output=True)
    assert len(new.keys) == len(c.keys) - len(set(kill))
    assert dev == measure.deviation(c, new)
    plain, plain_dev = edit.delete(c, kill, refit=False, full_output=True)
    assert plain_dev == measure.deviation(c, plain)
    keep = np.ones(len(c.keys), bool)
    keep[kill] = False
    np.testing.assert_array_equal(new.times, c.times[keep])
    np.testing.assert_array_equal(plain.values, c.values[keep])


def test_delete_refit_beats_plain_removal_on_a_dense_take() -> None:
    t = np.arange(0.0, 49.0, 2.0)
    c = mc.Curve([mc.Key(float(x), float(np.sin(x / 6)), tangent="auto_clamped") for x in t], weighted=True)
    odd = np.arange(1, len(t) - 1, 2)
    refit = edit.delete(c, odd, full_output=True)[1]
    plain = edit.delete(c, odd, refit=False, full_output=True)[1]
    assert refit.value < plain.value
    assert refit.value < 0.01


def test_delete_in_a_clip(numpy_path: None) -> None:
    # (numpy_path: the deviation edit.delete measured and the one measured here evaluate the curves in
    # separate calls, compared exactly; with fast=None the kernels may load between them)
    clip = mc.load_example("bouncing_ball")
    kt = clip["ball.tz" if "ball.tz" in clip.channels else "ball.ty"].times
    t0 = float(kt[1])
    out, devs = edit.delete(clip, times=[t0], full_output=True)
    for n, d in devs.items():
        assert t0 not in out[n].times
        assert d == measure.deviation(clip[n], out[n])
    untouched = [n for n in clip.channels if n not in devs]
    assert all(out[n] is clip[n] for n in untouched)
    with pytest.raises(ValueError, match=r"^channel ball.tx: the curve has|^channel ball.tx: has no key"):
        edit.delete(clip, times=[t0 + 0.123], channels=["ball.tx"])
    with pytest.raises(ValueError, match=r"no key matched"):
        edit.delete(clip, times=[t0 + 0.123])


def test_delete_errors() -> None:
    c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    with pytest.raises(ValueError, match=r"say which keys"):
        edit.delete(c)
    with pytest.raises(ValueError, match=r"cannot delete every key"):
        edit.delete(c, slice(None))
    with pytest.raises(ValueError, match=r"has no key at t=5"):
        edit.delete(c, times=5.0)
    with pytest.raises(ValueError, match=r"key index 3 is out of range"):
        edit.delete(c, 3)
    with pytest.raises(TypeError, match=r"single curve"):
        edit.delete(c, 1, channels=["x"])
    assert len(edit.delete(c, -1).keys) == 2


# -------------------------------------------------------------------------------------------------
# smooth
# -------------------------------------------------------------------------------------------------


def noisy_take(seed: int = 0, n: int = 240) -> tuple[mc.Curve, np.ndarray]:
    rng = np.random.default_rng(seed)
    t = np.arange(float(n))
    clean = 2.0 * np.sin(2 * np.pi * 0.5 * t / 24)  # 0.5 Hz at 24 fps: far below a 6 Hz cut-off
    y = clean + rng.normal(0, 0.1, n)
    return mc.Curve([mc.Key(float(a), float(b), interp="linear") for a, b in zip(t, y, strict=True)]), clean


@pytest.mark.parametrize("method", ["butterworth", "gaussian", "spline"])
@pytest.mark.parametrize("keys", ["resample", "keep"])
def test_smooth_removes_noise_and_keeps_the_motion(method: str, keys: str) -> None:
    c, clean = noisy_take()
    out = fit.smooth(c, method=method, keys=keys, cutoff=3.0)  # type: ignore[arg-type]
    t = np.arange(240.0)
    truth = mc.Curve([mc.Key(float(a), float(b), interp="linear") for a, b in zip(t, clean, strict=True)])
    before = measure.deviation(truth, c, t[10:-10])
    after = measure.deviation(truth, out, t[10:-10])
    assert after.value < 0.6 * before.value, (before, after)
    if keys == "keep":
        np.testing.assert_array_equal(out.times, c.times)
        assert [k.interp for k in out.keys] == [k.interp for k in c.keys]


def test_smooth_keep_moves_only_key_values_and_blends() -> None:
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 97.0, 4.0)
    c = mc.Curve([mc.Key(float(a), float(np.sin(a / 9) + rng.normal(0, 0.1)), tangent="auto_clamped") for a in t])
    full = fit.smooth(c, keys="keep", method="gaussian", sigma=3.0)
    half = fit.smooth(c, keys="keep", method="gaussian", sigma=3.0, blend=0.5)
    none = fit.smooth(c, keys="keep", method="gaussian", sigma=3.0, blend=0.0)
    np.testing.assert_array_equal(full.times, c.times)
    np.testing.assert_allclose(half.values - c.values, 0.5 * (full.values - c.values), rtol=0, atol=1e-12)
    assert none is c or np.array_equal(none.values, c.values)
    # the filter is that of the samples: a key on a sample moves to the filtered sample
    grid = np.arange(0.0, 97.0)
    y = fit.smooth_values(np.asarray(c(grid)), method="gaussian", sigma=3.0)
    np.testing.assert_allclose(full.values, y[t.astype(int)], rtol=0, atol=1e-12)


def test_smooth_resample_is_a_key_per_sample_and_arrays_pass_through() -> None:
    c, _ = noisy_take(n=48)
    out = fit.smooth(c, keys="resample", step=0.5)
    np.testing.assert_allclose(out.times, np.arange(0.0, 47.5, 0.5))
    y = np.asarray(c(np.arange(48.0)))
    np.testing.assert_array_equal(fit.smooth(y, fps=24.0), fit.smooth_values(y, fps=24.0))
    clip = mc.Clip({"a": c, "b": c.replace(pre="linear")}, fps=30.0)
    both = fit.smooth(clip, method="gaussian")
    np.testing.assert_allclose(both["a"].values, both["b"].values)


def test_smooth_errors() -> None:
    c, _ = noisy_take(n=48)
    clip = mc.Clip({"a": c, "q": QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0))]))})
    with pytest.raises(TypeError, match=r"its own fps"):
        fit.smooth(clip, fps=30.0)  # type: ignore[call-overload]
    with pytest.raises(ValueError, match=r"channel q is not a keyed scalar channel"):
        fit.smooth(clip, channels=["q"])
    with pytest.raises(ValueError, match=r"keys must be 'resample' or 'keep'"):
        fit.smooth(c, keys="both")  # type: ignore[call-overload]
    with pytest.raises(ValueError, match=r"blend must be between 0 and 1"):
        fit.smooth(c, keys="keep", blend=1.5)
    with pytest.raises(ValueError, match=r"cutoff must be between 0 and the Nyquist frequency 12"):
        fit.smooth(c, cutoff=20.0)
    with pytest.raises(TypeError, match=r"keys= and blend= are for curves and clips"):
        fit.smooth(np.zeros(10), keys="keep", fps=24.0)  # type: ignore[call-overload]
    assert fit.smooth(clip)["q"] is clip["q"]  # rotation channels pass through


# -------------------------------------------------------------------------------------------------
# euler filter
# -------------------------------------------------------------------------------------------------


def test_euler_filter_on_a_curve_moves_whole_turns_only() -> None:
    rng = np.random.default_rng(11)
    t = np.arange(0.0, 60.0, 3.0)
    smooth = np.cumsum(rng.normal(0, 40, len(t)))  # a turning joint, steps below half a turn
    wrapped = (smooth + 180.0) % 360.0 - 180.0
    c = mc.Curve([mc.Key(float(a), float(b), tangent="auto_clamped") for a, b in zip(t, wrapped, strict=True)],
                 rotation_order="XYZ")
    out = fit.euler_filter(c)
    assert isinstance(out, mc.Curve)
    np.testing.assert_allclose(out.values - out.values[0], smooth - smooth[0], atol=1e-9)
    grid = measure.dense_times(c, out)
    turns = (np.asarray(out(grid)) - np.asarray(c(grid))) / 360.0
    # between keys the curve is the old one moved by whole turns (automatic handles recompute)
    assert np.all(np.abs(np.diff(out.values)) <= 180.0)
    assert np.all(np.abs(turns[np.isin(grid, t)] - np.round(turns[np.isin(grid, t)])) <= 1e-9)


def test_euler_filter_dispatches_and_keeps_the_array_behaviour() -> None:
    assert fit.euler_filter([10, 350, 20, 370]).tolist() == [10.0, -10.0, 20.0, 10.0]
    assert fit.euler_filter(np.array([0.0, 6.0]), 2 * np.pi).tolist() == [0.0, 6.0 - 2 * np.pi]
    rad = mc.Curve([mc.Key(0, 3.0), mc.Key(1, -3.0)], unit="rad")
    assert fit.euler_filter(rad).values.tolist() == [3.0, -3.0 + 2 * np.pi]
    clip = mc.Clip({"Hips.Xrotation": mc.Curve([mc.Key(0, 170.0), mc.Key(1, -170.0)]),
                    "Hips.Xposition": mc.Curve([mc.Key(0, 170.0), mc.Key(1, -170.0)])})
    out, changed = fit.euler_filter(clip, full_output=True)
    assert changed == ["Hips.Xrotation"]
    assert out["Hips.Xposition"] is clip["Hips.Xposition"]
    assert fit.euler_filter(clip, channels=["Hips.Xposition"])["Hips.Xposition"].values.tolist() == [170.0, 190.0]
    with pytest.raises(TypeError, match=r"are for a clip"):
        fit.euler_filter(rad, flips=True)  # type: ignore[call-overload]
    with pytest.raises(ValueError, match=r"period must be > 0"):
        fit.euler_filter([1.0, 2.0], 0.0)


def random_rotation_curve(seed: int) -> mc.Curve:
    """A wrapped random rotation: keys of every interpolation and tangent mode, some dual-valued,
    random extrapolation, values folded into [-180, 180) so that the filter has jumps to undo."""
    c = random_curve(seed)
    rng = np.random.default_rng(seed + 1000)
    walk = np.cumsum(rng.normal(0.0, 70.0, len(c.keys)))
    keys = []
    for k, w in zip(c.keys, walk, strict=True):
        v = float((w + 180.0) % 360.0 - 180.0)
        vin = float(v + rng.normal(0, 3.0)) if rng.random() < 0.15 else None
        keys.append(k.replace(v=v, v_in=vin))
    return c.with_keys(keys).replace(rotation_order="XYZ")


@pytest.mark.parametrize("seed", range(40))
def test_euler_filter_keeps_every_segment_whose_ends_move_alike(seed: int) -> None:
    c = random_rotation_curve(seed)
    out = fit.euler_filter(c)
    assert isinstance(out, mc.Curve)
    sin = np.array([(o.v_in if o.v_in is not None else o.v) - (k.v_in if k.v_in is not None else k.v)
                    for k, o in zip(c.keys, out.keys, strict=True)])
    sout = np.array([o.v - k.v for k, o in zip(c.keys, out.keys, strict=True)])
    assert np.all(np.abs(sin / 360 - np.round(sin / 360)) < 1e-12)
    grid = measure.dense_times(c, out)
    t = c.times
    tol = 1e-9 * max(1.0, float(np.abs(out.values).max()))
    for i in range(len(t) - 1):
        if sout[i] != sin[i + 1]:
            continue
        g = grid[(grid > t[i]) & (grid < t[i + 1])]
        d = measure.deviation(lambda x, s=sout[i]: np.asarray(c(x)) + s, out, g)
        assert d.value <= tol, (i, d)
    for end, s, mode in ((grid < t[0], sin[0], c.pre.mode), (grid > t[-1], sout[-1], c.post.mode)):
        if mode in ("constant", "linear"):
            d = measure.deviation(lambda x, s=s: np.asarray(c(x)) + s, out, grid[end])
            assert d.value <= tol, (mode, d)


def test_euler_filter_keeps_the_auto_tangent_segment_after_a_jump() -> None:
    c = mc.Curve([mc.Key(0, 170.0), mc.Key(5, -175.0), mc.Key(10, -160.0)])
    out = fit.euler_filter(c)
    g = measure.dense_times(c, out)
    g = g[(g >= 5) & (g <= 10)]
    assert measure.deviation(lambda x: np.asarray(c(x)) + 360.0, out, g).value <= 1e-12


def test_smooth_resample_keeps_a_step_sharp() -> None:
    K = mc.Key
    c = mc.Curve([K(0, 0.0), K(10, 5.0, interp="constant"), K(20, 10.0), K(30, 0.0)])
    out = fit.smooth(c)
    g = measure.dense_times(c, out)
    held = g[(g >= 10) & (g < 20)]
    assert measure.deviation(c, out, held).value == 0.0  # the held value up to the step
    assert abs(float(out(20.0)) - 10.0) < 0.05  # and the jump at 20 is a jump, not a ramp


@pytest.mark.parametrize("seed", range(30))
def test_smooth_resample_keeps_step_segments_and_jumps(seed: int) -> None:
    c = random_curve(seed)
    rng = np.random.default_rng(seed)
    c = c.with_keys([k.replace(v_in=k.v + 5.0) if 0 < i < len(c.keys) - 1 and rng.random() < 0.2 else k
                     for i, k in enumerate(c.keys)])
    out = fit.smooth(c, method=str(rng.choice(["butterworth", "gaussian", "spline"])), cutoff=3.0)  # type: ignore[arg-type]
    assert isinstance(out, mc.Curve)
    g = measure.dense_times(c, out)
    t = c.times
    for i in range(len(t) - 1):
        if c.keys[i].interp in ("constant", "step_next"):
            inside = g[(g > t[i]) & (g < t[i + 1])]
            assert measure.deviation(c, out, inside).value <= 1e-12, i
    for i, k in enumerate(c.keys):
        if k.v_in is not None and 0 < i < len(t) - 1 and c.keys[i - 1].interp not in ("constant", "step_next"):
            # the jump at a dual-valued key after a moving segment stays a jump at that key
            j = int(np.flatnonzero(out.times == t[i])[0])
            assert out.keys[j].v_in is not None and out.keys[j].v_in != out.keys[j].v


@pytest.mark.parametrize("seed", range(60))
def test_delete_of_inserted_keys_restores_random_curves_to_rounding(seed: int) -> None:
    """Insert inside the keys (off easing segments) and past the ends where extrapolation allows,
    then delete those keys: the curve is the old one to rounding, measured densely (two periods
    of each extrapolation)."""
    c = random_curve(seed)
    rng = np.random.default_rng(seed + 77)
    ts = list(insertable_times(c, rng, 3))
    span = float(c.times[-1] - c.times[0])
    if not (c.pre.cyclic or c.post.cyclic):
        ts += [float(c.times[-1] + rng.uniform(1, 20)), float(c.times[0] - rng.uniform(1, 20))]
    ts = sorted(set(ts) - set(c.times.tolist()))
    try:
        busy = edit.insert(c, ts)
    except ValueError:
        pytest.skip("insert refuses here (edge of regression)")
    back, dev = edit.delete(busy, times=ts, full_output=True)
    np.testing.assert_array_equal(back.times, c.times)
    far = np.linspace(c.times[0] - 2 * span - 25, c.times[-1] + 2 * span + 25, 401)
    grid = measure.dense_times(c, back, busy, times=far)
    assert_identical(c, back)
    slope = np.nan_to_num(np.abs(np.asarray(c(grid, 1))), nan=0.0, posinf=0.0)
    tol = 1e-12 * scale_of(c) + 8 * np.finfo(float).eps * max(1.0, float(np.abs(grid).max())) * slope
    assert np.all(np.abs(np.asarray(c(grid)) - np.asarray(back(grid))) <= tol)
    assert dev.value <= 1e-9 * scale_of(c)


def test_delete_of_a_key_inserted_past_a_linear_end_keeps_the_extrapolation() -> None:
    K = mc.Key
    c = mc.Curve([K(0, 0.0, tangent="free", in_handle=(-2, 0), out_handle=(6, 3)),
                  K(10, 1.0, tangent="free", in_handle=(-1, -2), out_handle=(8, 0)),
                  K(20, 0.0, tangent="free", in_handle=(-9, 1), out_handle=(1, 1))], pre="linear", post="linear")
    back, dev = edit.delete(edit.insert(c, [40.0]), times=[40.0], full_output=True)
    grid = measure.dense_times(c, back, times=np.linspace(-60, 90, 3001))
    assert measure.deviation(c, back, grid).value <= 1e-12
    assert dev.value <= 1e-12

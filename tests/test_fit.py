"""Fitting, simplifying, smoothing and the Euler filter."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motioncurves import Clip, Curve, Key
from motioncurves import fit as F
from motioncurves.measure import dense_times, deviation


def known_curve() -> Curve:
    """Keys with corners (vector and broken free tangents, some between frames) and a step."""
    rng = np.random.default_rng(5)
    kt = [0, 17, 41.5, 60, 83.25, 110, 131, 160.7, 200]
    kv = [0, 10, -4, 6, 6, -8, 3, 12, 0]
    keys = []
    for i, (t, v) in enumerate(zip(kt, kv, strict=True)):
        keys.append(Key(t, v, interp="constant" if i == 4 else "bezier",
                        tangent=("vector", "vector") if i % 2 else ("free", "free"),
                        in_handle=(-4, float(rng.normal() * 3)), out_handle=(5, float(rng.normal() * 3))))
    return Curve(keys)


# -------------------------------------------------------------------------------------------------
# fit
# -------------------------------------------------------------------------------------------------


def test_fit_recovers_known_keys_within_a_frame() -> None:
    c = known_curve()
    frames = np.arange(0, 201.0)
    y = np.asarray(c(frames))
    tol = 0.001 * float(np.ptp(y))
    (cv,), (stat,) = F.fit_arrays(frames, y[None], [tol])
    # the samples stand for the curve straight between them: the reported error is measured
    # on the continuous curve (the honest grid), and within the tolerance
    lin = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(frames, y, strict=True)])
    grid = dense_times(lin, cv)
    err = np.abs(np.asarray(cv(grid)) - np.asarray(lin(grid)))
    assert err.max() <= tol * (1 + 1e-9)
    # the report is the supremum (the grid's peaks refined, measure.deviation), never below the grid
    assert stat.max_error >= err.max() * (1 - 1e-12)
    assert stat.max_error == pytest.approx(deviation(lin, cv).value, rel=1e-9, abs=1e-12)
    assert stat.max_error <= tol * (1 + 1e-9)
    for t in c.times:
        assert np.min(np.abs(cv.times - t)) <= 1.0, f"no fitted key within a frame of {t}"
    assert len(cv.keys) <= 4 * len(c.keys)
    # the jump between frames 109 and 110 stays a one-frame ramp (a linear key at 109)
    by_t = {k.t: k for k in cv.keys}
    assert by_t[109.0].interp == "linear" and 110.0 in by_t
    assert not any(k.interp == "constant" for k in cv.keys)
    # asked for steps, it is held until 110, and the error says what the step costs
    (cs,), (ss,) = F.fit_arrays(frames, y[None], [tol], steps=True)
    held = [k for k in cs.keys if k.interp == "constant"]
    assert [k.t for k in held] == [109.0]
    jump = abs(y[110] - y[109])
    assert ss.step_cost == pytest.approx(ss.max_error) and ss.max_error > 0.99 * jump - tol
    assert ss.at == pytest.approx(110.0)


def test_fit_smooth_keys_few_and_within_tolerance() -> None:
    t = np.arange(0, 480.0)
    y = 30 * np.sin(t / 40) + 8 * np.sin(t / 11 + 1)
    for rel in (0.01, 0.001):
        tol = rel * float(np.ptp(y))
        (cv,), _ = F.fit_arrays(t, y[None], [tol])
        assert np.abs(np.asarray(cv(t)) - y).max() <= tol * (1 + 1e-9)
        assert len(cv.keys) < 0.1 * len(t)
        assert all(k.tangent == ("aligned", "aligned") for k in cv.keys)  # smooth: C1


def test_fit_noisy_samples_with_and_without_smoothing() -> None:
    rng = np.random.default_rng(0)
    t = np.arange(0, 600.0)
    clean = 20 * np.sin(t / 50)
    y = clean + rng.normal(0, 0.05, len(t))
    tol = 0.005 * float(np.ptp(y))
    (cv,), _ = F.fit_arrays(t, y[None], [tol])
    assert np.abs(np.asarray(cv(t)) - y).max() <= tol * (1 + 1e-9)
    sm = F.smooth_values(y, method="butterworth", fps=120, cutoff=6.0)
    assert np.sqrt(np.mean((sm - clean) ** 2)) < 0.5 * np.sqrt(np.mean((y - clean) ** 2))
    (cs,), _ = F.fit_arrays(t, sm[None], [tol])
    assert len(cs.keys) <= len(cv.keys)


def test_constant_channels_are_exact() -> None:
    t = np.arange(10.0)
    y = np.full((2, 10), 0.1 + 0.2)
    y[1] = -0.0
    curves, stats = F.fit_arrays(t, y, [0.0, 0.0])
    for cv, row, s in zip(curves, y, stats, strict=True):
        assert len(cv.keys) == 1 and s.constant
        assert np.array_equal(np.asarray(cv(t)), row)


def test_fit_exact_with_zero_tolerance() -> None:
    t = np.arange(40.0)
    y = np.random.default_rng(1).normal(size=40)
    (cv,), _ = F.fit_arrays(t, y[None], [0.0])
    np.testing.assert_allclose(np.asarray(cv(t)), y, atol=1e-12)


def test_fit_errors() -> None:
    with pytest.raises(ValueError, match="finite"):
        F.fit_arrays([0, 1, 2], [[0, np.nan, 1]], [0.1])
    with pytest.raises(ValueError, match="increasing"):
        F.fit_arrays([0, 2, 1], [[0, 1, 1]], [0.1])
    with pytest.raises(ValueError, match="tolerance"):
        F.parse_tolerance("half")
    assert F.parse_tolerance("0.5%") == (0.005, True)
    assert F.parse_tolerance("2") == (2.0, False)


def test_fit_clip_relative_tolerance_and_passthrough() -> None:
    from motioncurves.quaternion import QuaternionCurve, QuaternionKey

    t = np.arange(0, 200.0)
    a = Curve([Key(float(x), float(np.sin(x / 9) * 50), interp="linear") for x in t])
    b = Curve([Key(float(x), 3.0, interp="linear") for x in t])
    q = QuaternionCurve((QuaternionKey(0, (0, 0, 0, 1)), QuaternionKey(199, (0, 0, 1, 0))))
    clip = Clip({"a": a, "b": b, "rot": q}, fps=30)
    out, stats = F.fit_clip(clip, "0.5%")
    by = {s.name: s for s in stats}
    assert by["rot"].skipped is None and out.channels["rot"] is q  # two keys: nothing to remove
    assert by["b"].constant and len(out["b"].keys) == 1 and float(out["b"](57.0)) == 3.0
    err = np.abs(np.asarray(out["a"](t)) - np.asarray(a(t)))
    assert err.max() <= 0.005 * 100 * (1 + 1e-6)
    assert by["a"].keys < 20


# -------------------------------------------------------------------------------------------------
# simplify
# -------------------------------------------------------------------------------------------------

interps = st.sampled_from(["bezier", "bezier", "linear", "constant", "step_next"])
modes = st.sampled_from(["auto_clamped", "auto", "vector", "flat", "free"])


@st.composite
def random_curves(draw: st.DrawFn) -> Curve:
    n = draw(st.integers(3, 14))
    gaps = draw(st.lists(st.floats(0.5, 20.0), min_size=n - 1, max_size=n - 1))
    t = np.concatenate([[0.0], np.cumsum(gaps)])
    v = draw(st.lists(st.floats(-50.0, 50.0), min_size=n, max_size=n))
    keys = []
    for i in range(n):
        mode = draw(modes)
        kw: dict[str, Any] = {}
        if mode == "free":
            left = t[i] - t[i - 1] if i else 1.0
            right = t[i + 1] - t[i] if i + 1 < n else 1.0
            kw = {"in_handle": (-left * draw(st.floats(0.05, 0.6)), draw(st.floats(-20, 20))),
                  "out_handle": (right * draw(st.floats(0.05, 0.6)), draw(st.floats(-20, 20)))}
        keys.append(Key(float(t[i]), v[i], interp=draw(interps), tangent=mode, **kw))
    return Curve(keys, weighted=draw(st.booleans()))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_curves(), st.floats(0.0, 0.2))
def test_simplify_never_exceeds_its_tolerance(c: Curve, rel: float) -> None:
    lo, hi = c.times[0], c.times[-1]
    tol = rel * max(1.0, float(np.ptp(c.values)))
    s = F.simplify(c, tol)
    rng = np.random.default_rng(len(c.keys))
    ts = np.concatenate([np.linspace(lo, hi, 4001), rng.uniform(lo, hi, 2000), c.times])
    err = np.abs(np.asarray(s(ts)) - np.asarray(c(ts)))
    assert err.max() <= tol * (1 + 1e-9) + 1e-9 * max(1.0, float(np.max(np.abs(c.values))))
    assert set(s.times.tolist()) <= set(c.times.tolist())  # keys are removed, never moved
    assert len(s.keys) <= len(c.keys)


def test_simplify_keeps_extrema_and_steps() -> None:
    t = np.arange(0, 100.0, 2.0)
    v = 10 * np.sin(t / 8)
    keys = [Key(float(a), float(b), tangent="auto_clamped") for a, b in zip(t, v, strict=True)]
    keys[20] = keys[20].replace(interp="constant")  # a hold then a jump
    keys[21] = keys[21].replace(v=30.0)
    c = Curve(keys)
    s = F.simplify(c, 0.05)
    assert len(s.keys) < len(c.keys) / 2
    kept = {k.t: k for k in s.keys}
    assert 40.0 in kept and kept[40.0].interp == "constant" and 42.0 in kept and kept[42.0].v == 30.0
    vals = c.values
    for i in range(1, len(vals) - 1):
        a, b = vals[i] - vals[i - 1], vals[i + 1] - vals[i]
        if a * b <= 0 and min(abs(a), abs(b)) > 0.05:  # an extremum standing out by the tolerance
            assert t[i] in kept and kept[t[i]].v == vals[i], f"extremum at {t[i]} lost"
    # a wiggle within the tolerance is not an extremum to keep
    wiggle = Curve([Key(float(x), float(x / 10 + 0.01 * (-1) ** int(x)), interp="linear") for x in range(40)])
    assert len(F.simplify(wiggle, 0.05).keys) <= 4


def test_simplify_to_a_key_count() -> None:
    t = np.arange(0, 200.0, 1.0)
    c = Curve([Key(float(a), float(np.sin(a / 13) * 5 + a / 20), interp="linear") for a in t])
    s = F.simplify(c, n_keys=25)
    assert len(s.keys) <= 25
    ts = np.linspace(0, 199, 3000)
    assert np.abs(np.asarray(s(ts)) - np.asarray(c(ts))).max() < 0.2
    with pytest.raises(ValueError, match="exactly one"):
        F.simplify(c)


# -------------------------------------------------------------------------------------------------
# smoothing and the Euler filter
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("method,kw", [("gaussian", {"sigma": 2.0}), ("butterworth", {"cutoff": 5.0,
                                                                                      "fps": 60}),
                                       ("spline", {})])
def test_smoothing_keeps_steps(method: str, kw: dict) -> None:
    rng = np.random.default_rng(3)
    t = np.arange(300.0)
    clean = np.where(t < 150, np.sin(t / 20), 40 + np.sin(t / 20))
    y = clean + rng.normal(0, 0.05, len(t))
    sm = F.smooth_values(y, method=method, times=t, **kw)
    assert abs(sm[151] - sm[149]) > 35  # the step stays sharp
    assert np.sqrt(np.mean((sm - clean) ** 2)) < np.sqrt(np.mean((y - clean) ** 2))
    with pytest.raises(ValueError):
        F.smooth_values(y, method="median")


def test_euler_filter_spinning_channel() -> None:
    t = np.arange(0, 240.0)
    true = 7.3 * t - 100  # a steady spin: 1750 degrees
    wrapped = (true + 180) % 360 - 180
    assert np.max(np.abs(np.diff(wrapped))) > 300
    fixed = F.euler_filter(wrapped)
    np.testing.assert_allclose(np.diff(fixed), 7.3, atol=1e-9)
    assert fixed[0] == wrapped[0]
    c = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, wrapped, strict=True)],
              unit="degree", rotation_order="XYZ")
    clip = Clip({"Hips.Xrotation": c, "Hips.Xposition": Curve([Key(0, 0), Key(1, 400)])}, fps=30)
    out, changed = F.euler_filter_clip(clip)
    assert changed == ["Hips.Xrotation"]
    np.testing.assert_allclose(np.diff(np.asarray(out["Hips.Xrotation"](t))), 7.3, atol=1e-9)
    assert out.channels["Hips.Xposition"] is clip.channels["Hips.Xposition"]
    rad = Curve([Key(0, 3.0), Key(1, -3.0)], unit="rad")
    assert F.euler_filter_curve(rad).keys[1].v == pytest.approx(-3.0 + 2 * np.pi)


def test_rotation_channel_names() -> None:
    c = Curve([Key(0, 0)])
    for name in ("Hips.Xrotation", "cube.rotation.x", "rotateY", "joint:rz", "arm.rot.z"):
        assert F.is_rotation_channel(name, c), name
    for name in ("Hips.Xposition", "scale.x", "rotation_speed", "weight"):
        assert not F.is_rotation_channel(name, c), name


@pytest.mark.parametrize("order", ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "ZXZ"])
def test_euler_filter_undoes_flips_and_turns(order: str) -> None:
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(sum(map(ord, order)))
    t = np.linspace(0, 1, 240)
    rot = Rotation.from_rotvec(np.stack([2 * np.sin(3 * t), 1.4 * np.cos(2 * t), 1.0 * t], axis=1))
    clean = np.unwrap(rot.as_euler(order, degrees=True), period=360, axis=0)
    bad = clean.copy()
    idx = rng.choice(np.arange(1, 240), 40, replace=False)  # the other Euler solution here and there
    bad[idx, 0] += 180
    bad[idx, 1] = (180 - bad[idx, 1]) if order[0] != order[2] else -bad[idx, 1]
    bad[idx, 2] += 180
    bad += 360 * rng.integers(-2, 3, bad.shape)  # and whole turns
    assert np.allclose(Rotation.from_euler(order, bad, degrees=True).as_matrix(), rot.as_matrix(), atol=1e-12)
    states = F.euler_flip_states(bad, order)
    assert set(np.flatnonzero(states).tolist()) == set(idx.tolist()), "exactly the flipped rows"
    if order[0] == order[2]:
        return  # the clip path groups joints by channel names X/Y/Z; proper Euler orders repeat an axis
    cols = {a: bad[:, order.index(a)] for a in "XYZ"}
    clip = Clip({f"j.{a}rotation": Curve([Key(float(i), float(v), "linear") for i, v in enumerate(cols[a])],
                                         rotation_order=order, unit="degree") for a in "XYZ"})
    out, changed = F.euler_filter_clip(clip, flips=True)
    assert sorted(changed) == sorted(clip.names)
    fixed = np.stack([out[f"j.{a}rotation"].values for a in order], axis=1)
    np.testing.assert_allclose(Rotation.from_euler(order, fixed, degrees=True).as_matrix(), rot.as_matrix(),
                               atol=1e-12)
    # continuous again: the same steps as the clean sequence, up to a whole turn of the start
    np.testing.assert_allclose(np.diff(fixed, axis=0), np.diff(clean, axis=0), atol=1e-9)
    out2, _ = F.euler_filter_clip(clip)  # whole turns only (the default)
    assert np.abs(np.diff(np.stack([out2[f"j.{a}rotation"].values for a in order], axis=1), axis=0)).max() > 90


def test_euler_filter_on_a_mocap_take_keeps_every_rotation() -> None:
    from scipy.spatial.transform import Rotation

    from motioncurves.io.bvh import read_bvh

    clip = read_bvh(Path(__file__).parent / "data" / "bvh" / "bvh-python_test_mocapbank.bvh")
    out, changed = F.euler_filter_clip(clip, flips=True)
    assert "LeftKnee.Zrotation" in changed
    order = clip["LeftKnee.Xrotation"].rotation_order
    b = np.stack([clip[f"LeftKnee.{a}rotation"].values for a in order], axis=1)
    a = np.stack([out[f"LeftKnee.{a}rotation"].values for a in order], axis=1)
    np.testing.assert_allclose(Rotation.from_euler(order, a, degrees=True).as_matrix(),
                               Rotation.from_euler(order, b, degrees=True).as_matrix(), atol=1e-12)
    assert np.abs(np.diff(a, axis=0)).max() < 0.5 * np.abs(np.diff(b, axis=0)).max()


def test_simplify_rotation_keeps_what_slerp_needs() -> None:
    from scipy.spatial.transform import Rotation

    from motioncurves.quaternion import QuaternionCurve, QuaternionKey

    t = np.arange(0, 240.0)
    # one turn about a fixed axis, keyed every frame: two keys per half turn are enough for slerp
    straight = Rotation.from_rotvec(np.outer(t / 239 * 1.2, [0.0, 0.6, 0.8])).as_quat()
    c = QuaternionCurve(tuple(QuaternionKey(x, tuple(q)) for x, q in zip(t, straight, strict=True)))
    s, err = F.simplify_rotation(c, 0.01)
    assert len(s.keys) == 2 and err < 1e-6
    # a wobbling rotation: within the angle at every original key, far fewer keys
    wob = Rotation.from_rotvec(np.stack([0.5 * np.sin(t / 17), 0.3 * np.cos(t / 11), t / 100], axis=1)).as_quat()
    keys = [QuaternionKey(x, tuple(q), "constant" if 100 <= x < 110 else "linear") for x, q in zip(t, wob, strict=True)]
    c = QuaternionCurve(tuple(keys))
    s, err = F.simplify_rotation(c, 0.2)
    assert 10 < len(s.keys) < 120 and err <= 0.2
    got = np.asarray(s.evaluate(t)).T
    ang = np.degrees(2 * np.arccos(np.clip(np.abs(np.einsum("ij,ij->i", got, wob)), 0, 1)))
    assert ang.max() <= 0.2 + 1e-9
    kt = set(s.times.tolist())
    assert all(x in kt for x in range(100, 111)), "held keys stay"
    # through the clip: cubic keys are passed through
    cubic = QuaternionCurve(tuple(QuaternionKey(x, tuple(q), "cubic", (0, 0, 0, 0), (0, 0, 0, 0))
                                  for x, q in zip(t[:5], wob[:5], strict=True)))
    out, stats = F.simplify_clip(Clip({"r": c, "k": cubic}, fps=30), "1%", max_angle=0.2)
    by = {st.name: st for st in stats}
    assert by["k"].skipped and out.channels["k"] is cubic and len(out["r"].keys) == len(s.keys)


def test_redundant_hold_keys_are_dropped_exactly() -> None:
    from motioncurves.fit import drop_redundant_holds

    c = Curve([Key(0, 1.0, "constant"), Key(5, 1.0, "constant"), Key(8, 1.0, "constant"),
                  Key(10, 2.0, "step_next"), Key(12, 3.0, "step_next"), Key(14, 3.0, "linear"),
                  Key(20, 0.0)])
    slim = drop_redundant_holds(c)
    assert [k.t for k in slim.keys] == [0, 10, 14, 20]
    t = np.linspace(-5, 25, 3001)
    np.testing.assert_array_equal(slim(np.concatenate([t, c.times])), c(np.concatenate([t, c.times])))
    # a dual-valued key is a jump, not a repeat
    d = Curve([Key(0, 1.0, "constant"), Key(5, 1.0, "constant", v_in=3.0), Key(9, 0.0)])
    assert len(drop_redundant_holds(d).keys) == 3


def test_a_hold_key_an_automatic_neighbour_leans_on_is_kept() -> None:
    """Blender's automatic handle of the key after a hold looks at the key before it: removing that
    key would change the next segment, so nothing is dropped."""
    from motioncurves.fit import drop_redundant_holds

    c = Curve([Key(0, 1.0, "constant"), Key(4, 1.0, "constant"), Key(6, 3.0, tangent="auto"),
                  Key(9, 0.0, tangent="auto")])
    t = np.linspace(-2, 11, 1301)
    naive = c.replace(keys=(c.keys[0], c.keys[2], c.keys[3]))
    assert not np.allclose(naive(t), c(t))  # the key matters to its neighbour's handle
    slim = drop_redundant_holds(c)
    assert [k.t for k in slim.keys] == [0, 4, 6, 9]


def test_simplify_report_at_is_null_where_the_error_is_zero() -> None:
    """A channel simplified exactly (a BVH joint's constant rotation) has no time of
    its largest error: ``at`` is None (JSON null), not the first time of the grid, which lies two
    periods out in the extrapolation. A channel with an error names a time inside the data where
    the measured error is that maximum."""
    import json

    from motioncurves.fit import simplify_clip

    t = np.arange(75.0)
    clip = Clip({"flat": Curve([Key(float(x), 0.0, "linear") for x in t]),
                    "ramp": Curve([Key(float(x), 2.0 * x, "linear") for x in t]),
                    "wave": Curve([Key(float(x), np.sin(x / 7.0), "linear") for x in t])})
    new, stats = simplify_clip(clip, "0.5%")
    by = {s.name: s for s in stats}
    assert by["flat"].max_error == 0.0 and by["flat"].at is None
    assert json.loads(json.dumps(by["flat"].to_dict()))["at"] is None
    assert 0.0 <= by["ramp"].at <= 74.0  # a rounding error: a time inside the data
    wave = by["wave"]
    assert wave.max_error > 0 and 0.0 <= wave.at <= 74.0
    err = abs(float(clip["wave"](wave.at)) - float(new["wave"](wave.at)))
    assert err == pytest.approx(wave.max_error, rel=1e-9, abs=1e-15)

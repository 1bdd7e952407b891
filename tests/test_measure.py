"""The honest-error measurement: the grid visits what a reader sees between samples."""

from __future__ import annotations

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.measure import angle_deviation, dense_times, deviation
from motioncurves.quaternion import QuaternionCurve, quaternion_keys


def test_grid_has_every_break_eight_points_per_interval_and_one_sided_limits() -> None:
    c = mc.Curve([mc.Key(0, 0.0), mc.Key(3, 1.0), mc.Key(10, 0.0)])
    t = dense_times(c)
    for k in (0.0, 3.0, 10.0):
        assert k in t
    inner = t[(t > 0) & (t < 3)]
    assert len(inner) >= 8
    assert inner.min() - 0 < 1e-6 and 3 - inner.max() < 1e-6


def test_grid_reaches_two_periods_of_each_extrapolation_and_their_boundaries() -> None:
    c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)], pre="oscillate", post="cycle")
    t = dense_times(c)
    assert t.min() <= -20 and t.max() >= 30
    for b in (-20.0, -10.0, 20.0, 30.0):
        assert b in t
    counted = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)],
                       post=mc.Extrapolation("cycle", count=5, beyond="linear"))
    tc = dense_times(counted)
    assert 60.0 in tc and tc.max() >= 70


def test_an_error_between_samples_is_found() -> None:
    """Two curves equal at every key but different between: the measurement sees it."""
    a = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(1, 1.0, interp="linear"), mc.Key(2, 0.0)])
    b = mc.Curve([mc.Key(0, 0.0, interp="bezier", tangent="flat"), mc.Key(1, 1.0, tangent="flat"),
                  mc.Key(2, 0.0, tangent="flat")])
    keys = np.array([0.0, 1.0, 2.0])
    assert np.max(np.abs(a(keys) - b(keys))) == 0
    d = deviation(a, b)
    assert d.value > 0.09 and 0 < d.at < 2  # the true maximum is 0.0962


def test_a_ramp_in_the_output_is_measured_inside_the_ramp() -> None:
    """A jump replaced by a steep ramp: the output's own breaks put points inside the ramp."""
    a = mc.Curve([mc.Key(0, 0.0, interp="constant"), mc.Key(1, 1.0, interp="constant"), mc.Key(2, 1.0)])
    b = mc.Curve([mc.Key(0, 0.0, interp="constant"), mc.Key(1 - 1e-3, 0.0, interp="linear"),
                  mc.Key(1, 1.0, interp="constant"), mc.Key(2, 1.0)])
    d = deviation(a, b)
    assert d.value > 0.8 and 1 - 1e-3 < d.at < 1


def test_errors_in_the_extrapolation_count() -> None:
    a = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)], post="cycle")
    b = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)], post="constant")
    assert deviation(a, b).value > 0.5


def test_nan_in_a_reader_counts_as_infinite() -> None:
    a = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    assert deviation(a, lambda t: np.where(np.asarray(t) > 5, np.nan, a(t))).value == np.inf


def test_per_below_eight_is_refused() -> None:
    with pytest.raises(ValueError, match="at least 8"):
        dense_times(mc.Curve([mc.Key(0, 0.0), mc.Key(1, 1.0)]), per=4)


def test_rotation_angle_on_the_dense_grid() -> None:
    s = np.sqrt(0.5)
    q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, s, s))]))
    r = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, s, s))], interp="constant"))
    d = angle_deviation(q, r)
    assert abs(d.value - np.pi / 2) < 1e-6
    assert angle_deviation(q, q).value < 1e-12


def test_a_peak_between_grid_points_is_refined_to_the_supremum() -> None:
    """An error whose peak lies between two grid points: the grid alone reports 0.0938 of the true
    0.0962 (sqrt(3)/18 at t = 10 (1/2 -+ sqrt(3)/6)); the reported figure is the supremum."""
    a = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    b = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)])
    d = deviation(a, b)
    assert abs(d.value - np.sqrt(3) / 18) <= 1e-9 * d.value
    assert min(abs(d.at - 10 * (0.5 - np.sqrt(3) / 6)), abs(d.at - 10 * (0.5 + np.sqrt(3) / 6))) < 1e-5
    # never below what a very fine grid finds, on seeded random curves of several kinds
    rng = np.random.default_rng(15)
    for _ in range(12):
        n = int(rng.integers(3, 7))
        t = np.cumsum(rng.uniform(0.5, 3.0, n))
        v = rng.normal(size=n)
        interp = str(rng.choice(["bezier", "linear", "cubic"]))
        tang = str(rng.choice(["auto", "auto_clamped", "flat", "catmull_rom"]))
        a = mc.Curve([mc.Key(float(x), float(y), interp=interp, tangent=tang) for x, y in zip(t, v, strict=True)])
        b = mc.Curve([mc.Key(float(x), float(y) + 1e-3 * rng.normal(), interp="bezier", tangent="auto")
                      for x, y in zip(t, v, strict=True)])
        fine = np.linspace(t[0], t[-1], 200_001)
        sup = float(np.max(np.abs(a(fine) - b(fine))))
        assert deviation(a, b).value >= sup * (1 - 1e-9)


def test_an_angle_peak_between_grid_points_is_refined() -> None:
    s = np.sqrt(0.5)
    q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, s, s))], interp="linear"))
    r = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, s, s))], interp="cubic"))
    fine = np.linspace(0, 10, 400_001)
    from motioncurves.quaternion import rotation_angle
    sup = float(np.max(rotation_angle(q.evaluate(fine).T, r.evaluate(fine).T)))
    d = angle_deviation(q, r)
    assert d.value >= sup * (1 - 1e-9)
    assert d.value <= sup * (1 + 1e-6)


def test_refinement_without_scipy_finds_the_same_supremum(monkeypatch: pytest.MonkeyPatch) -> None:
    """Blender's Python has numpy alone: the golden-section fallback refines the peaks too."""
    import sys

    a = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    b = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)])
    with_scipy = deviation(a, b).value
    monkeypatch.setitem(sys.modules, "scipy.optimize", None)
    alone = deviation(a, b).value
    assert abs(alone - np.sqrt(3) / 18) <= 1e-9 * alone and abs(alone - with_scipy) <= 1e-9 * alone


def _random_pairs(seed: int) -> list[tuple[QuaternionCurve, QuaternionCurve]]:
    """Seeded random rotation channels and a copy of each with its keys nudged (cubic and linear)."""
    rng = np.random.default_rng(seed)
    pairs = []
    for k in range(12):
        n = int(rng.integers(3, 9))
        t = np.cumsum(rng.uniform(1.0, 6.0, n))
        q = rng.normal(size=(n, 4))
        q /= np.linalg.norm(q, axis=1)[:, None]
        nudged = q + rng.normal(scale=1e-2, size=q.shape)
        nudged /= np.linalg.norm(nudged, axis=1)[:, None]
        interp = ("cubic", "linear")[k % 2]
        pairs.append((QuaternionCurve(quaternion_keys(list(zip(t, q, strict=True)), interp=interp)),
                      QuaternionCurve(quaternion_keys(list(zip(t, nudged, strict=True)), interp="linear"))))
    return pairs


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_many_measurements_refined_in_one_search_report_what_each_alone_does(seed: int,
                                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    """angle_deviations (one find_minimum over every pair's peaks, a pair measured on several grids
    sharing its evaluations) reports, to 1e-12, what a search per measurement reports."""
    from scipy.optimize import elementwise

    from motioncurves import measure

    pairs = _random_pairs(seed)
    items = []
    for a, b in pairs:
        grid = dense_times(a, b)
        inner = grid[(grid >= a.times[0]) & (grid <= a.times[-1])]
        items += [(a, b, None), (a, b, inner), (a, b, inner[::3])]  # one pair, three grids
    calls = []
    real = elementwise.find_minimum
    monkeypatch.setattr(elementwise, "find_minimum", lambda *a, **k: calls.append(1) or real(*a, **k))
    together = measure.angle_deviations(items)
    assert len(calls) == 1  # one search for all 36 measurements
    alone = []
    for a, b, times in items:  # each measured alone: its own search (refine, as angle_deviation did)
        from motioncurves.quaternion import rotation_angle

        t = dense_times(a, b) if times is None else times

        def angle(tt: np.ndarray, a: QuaternionCurve = a, b: QuaternionCurve = b) -> np.ndarray:
            return np.asarray(rotation_angle(a.evaluate(tt).T, b.evaluate(tt).T), float)

        err = angle(t)
        i = int(np.argmax(err))
        x, v = measure.refine(angle, t, err, noise=measure.NOISE)
        j = int(np.argmax(v)) if len(v) else -1
        alone.append((float(v[j]), float(x[j])) if j >= 0 and v[j] > err[i] else (float(err[i]), float(t[i])))
    refined = 0
    for d, (value, at) in zip(together, alone, strict=True):
        assert d.value == pytest.approx(value, rel=1e-12, abs=1e-15) and d.at == pytest.approx(at, rel=1e-12)
        refined += d.value > 0
    assert refined >= 30  # (the nudged copies differ: a peak to refine in nearly every measurement)


def test_refine_many_keeps_each_problems_own_peaks_and_limits() -> None:
    """Problems with their own keep masks, floors and noise: each gets what refine gives it alone."""
    from motioncurves.measure import refine, refine_many

    rng = np.random.default_rng(7)
    problems = []
    for k in range(6):
        w = rng.uniform(0.5, 3.0)
        t = np.sort(rng.uniform(0.0, 10.0, 40))
        def f(x: np.ndarray, w: float = w, k: int = k) -> np.ndarray:
            return np.abs(np.sin(w * x + k)) * (1 + 0.1 * x)
        keep = rng.uniform(size=len(t)) > 0.3 if k % 2 else None
        floor = 0.9 if k % 3 == 0 else None
        problems.append((f, t, f(t), keep, floor, 1e-3 * k))
    problems.append((problems[0][0], problems[0][1][::2], problems[0][2][::2], None, None, 0.0))  # shared f
    problems.append((problems[1][0], np.array([0.0, 1.0]), np.array([0.0, 0.0]), None, None, 0.0))  # no peak
    got = refine_many(problems)
    assert len(got) == len(problems)
    for (f, t, e, keep, floor, noise), (x, v) in zip(problems, got, strict=True):
        x0, v0 = refine(f, t, e, keep=keep, floor=floor, noise=noise)
        np.testing.assert_allclose(x, x0, rtol=1e-12, atol=0)
        np.testing.assert_allclose(v, v0, rtol=1e-12, atol=0)
    assert sum(len(x) for x, _ in got) >= 20 and len(got[-1][0]) == 0

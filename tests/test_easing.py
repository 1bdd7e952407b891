"""Easing functions (Blender's Penner variants): exact ends, derivatives, symmetry, Blender fixtures."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from conftest import REFERENCE, load_reference
from hypothesis import given, settings
from hypothesis import strategies as st

from motioncurves import easing
from motioncurves.keys import DEFAULT_AMPLITUDE, DEFAULT_BACK, DEFAULT_PERIOD

FAMILIES = easing.FAMILIES
DIRECTIONS = easing.DIRECTIONS
MONOTONE = ("sine", "quad", "cubic", "quart", "quint", "expo", "circ")
#: (back, amplitude, period): defaults, zeros (Blender's fallbacks), large, mixed.
PARAMS = [
    (DEFAULT_BACK, DEFAULT_AMPLITUDE, DEFAULT_PERIOD),
    (0.0, 0.0, 0.0),
    (4.0, 8.0, 20.0),
    (1.0, 1.5, 2.0),
]


def ev(family: str, direction: str, time: Any, duration: float = 10.0, begin: float = 1.0,
       change: float = 3.0, back: float = DEFAULT_BACK, amplitude: float = DEFAULT_AMPLITUDE,
       period: float = DEFAULT_PERIOD, derivative: int = 0) -> np.ndarray:
    time = np.asarray(time, dtype=float)
    fam = np.full(time.shape, FAMILIES.index(family))
    dirn = np.full(time.shape, DIRECTIONS.index(direction))
    return easing.evaluate(fam, dirn, time, duration, begin, change, back, amplitude, period, derivative)


def test_direction_codes() -> None:
    for fam in FAMILIES:
        want = 1 if fam in ("back", "bounce", "elastic") else 0
        assert easing.direction_code(fam, "auto") == want
        for i, d in enumerate(DIRECTIONS):
            assert easing.direction_code(fam, d) == i
    with pytest.raises(ValueError):
        easing.direction_code("sine", "sideways")
    with pytest.raises(ValueError):
        easing.direction_code("linear", "in")


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("direction", DIRECTIONS)
@pytest.mark.parametrize("params", PARAMS)
@pytest.mark.parametrize("segment", [(10.0, 1.0, 3.0), (0.37, -2.0, 0.25), (250.0, 5.0, -40.0),
                                     (3.0, 2.0, 0.0)])
def test_endpoints_exact(family: str, direction: str, params: tuple[float, float, float],
                         segment: tuple[float, float, float]) -> None:
    duration, begin, change = segment
    back, amp, per = params
    got = ev(family, direction, [0.0, duration], duration, begin, change, back, amp, per)
    assert got[0] == begin
    assert got[1] == begin + change


def test_broadcasting_and_mixed_samples() -> None:
    fam = np.array([[0, 9], [7, 8]])
    dirn = np.array([[2, 1], [0, 2]])
    t = np.array([[1.0, 2.0], [3.0, 4.0]])
    out = easing.evaluate(fam, dirn, t, 10.0, 0.0, 1.0, DEFAULT_BACK, DEFAULT_AMPLITUDE, DEFAULT_PERIOD)
    assert out.shape == (2, 2)
    for i in range(2):
        for j in range(2):
            one = ev(FAMILIES[fam[i, j]], DIRECTIONS[dirn[i, j]], [t[i, j]], 10.0, 0.0, 1.0)
            assert out[i, j] == pytest.approx(float(one[0]), abs=1e-15)


def test_derivative_order_checked() -> None:
    with pytest.raises(ValueError):
        ev("quad", "in", [1.0], derivative=4)
    with pytest.raises(ValueError):
        ev("quad", "in", [1.0], derivative=-1)


def _kinks(family: str, direction: str, duration: float, change: float, amplitude: float,
           period: float) -> list[float]:
    """Times where a derivative of order <= 3 may jump (excluded from finite differences)."""
    ks = [0.0, duration]
    if direction == "in_out":
        ks.append(duration / 2)
    if family == "bounce":
        for b in (1 / 2.75, 2 / 2.75, 2.5 / 2.75):
            for u in (b, 1 - b):
                if direction == "in_out":
                    ks += [u * duration / 2, duration / 2 + u * duration / 2]
                else:
                    ks.append(u * duration)
    if family == "elastic":
        p = period or duration * (0.45 if direction == "in_out" else 0.3)
        s = abs(p / 4)
        ks += [s, duration - s, duration / 2 - s / 2, duration / 2 + s / 2]
    return ks


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("direction", DIRECTIONS)
@pytest.mark.parametrize("params", PARAMS)
def test_derivatives_match_finite_differences(family: str, direction: str,
                                              params: tuple[float, float, float]) -> None:
    duration, begin, change = 7.0, -1.0, 2.5
    back, amp, per = params
    rng = np.random.default_rng(FAMILIES.index(family) * 10 + DIRECTIONS.index(direction))
    t = rng.uniform(0.02, 0.98, 60) * duration
    kinks = np.array(_kinks(family, direction, duration, change, amp, per))
    h = 1e-4 * duration
    t = t[np.min(np.abs(t[:, None] - kinks[None, :]), axis=1) > 20 * h]
    if family == "circ":
        t = t[(t > 0.05 * duration) & (t < 0.95 * duration)]  # infinite slope at the far end
    for d in (1, 2, 3):
        lo = ev(family, direction, t - h, duration, begin, change, back, amp, per, d - 1)
        hi = ev(family, direction, t + h, duration, begin, change, back, amp, per, d - 1)
        fd = (hi - lo) / (2 * h)
        got = ev(family, direction, t, duration, begin, change, back, amp, per, d)
        scale = np.maximum(np.abs(got), np.max(np.abs(got)) * 1e-3 + abs(change) / duration**d)
        assert np.all(np.abs(got - fd) <= 1e-4 * scale + 1e-9), (family, direction, d,
                                                               float(np.max(np.abs(got - fd) / scale)))


@settings(max_examples=60, deadline=None)
@given(
    family=st.sampled_from(FAMILIES),
    u=st.floats(1e-6, 1.0 - 1e-6),  # the exact ends are pinned (elastic misses them by 2^-10)
    duration=st.floats(0.1, 100.0),
    begin=st.floats(-50, 50),
    change=st.floats(-50, 50),
    params=st.sampled_from(PARAMS),
)
def test_in_out_is_point_symmetric(family: str, u: float, duration: float, begin: float, change: float,
                                   params: tuple[float, float, float]) -> None:
    """in_out(t) and in_out(d - t) add up to begin + (begin + change)."""
    back, amp, per = params
    a = ev(family, "in_out", [u * duration], duration, begin, change, back, amp, per)[0]
    b = ev(family, "in_out", [duration - u * duration], duration, begin, change, back, amp, per)[0]
    mag = abs(begin) + abs(change) * (1 + back + amp)
    assert a + b == pytest.approx(2 * begin + change, abs=1e-9 * (1 + mag))


@settings(max_examples=60, deadline=None)
@given(
    family=st.sampled_from(FAMILIES),
    u=st.floats(0.0, 1.0),
    change=st.floats(-20, 20),
    params=st.sampled_from(PARAMS),
)
def test_out_mirrors_in(family: str, u: float, change: float, params: tuple[float, float, float]) -> None:
    """out(t) = begin + change - (in(d - t) - begin) for every family but elastic (Blender's own)."""
    if family == "elastic":
        return
    back, amp, per = params
    d = 4.0
    a = ev(family, "out", [u * d], d, 0.0, change, back, amp, per)[0]
    b = ev(family, "in", [d - u * d], d, 0.0, change, back, amp, per)[0]
    assert a == pytest.approx(change - b, abs=1e-9 * (1 + abs(change) * (1 + back)))


@pytest.mark.parametrize("family", MONOTONE)
@pytest.mark.parametrize("direction", DIRECTIONS)
@pytest.mark.parametrize("change", [4.0, -4.0])
def test_monotone_families_stay_in_range(family: str, direction: str, change: float) -> None:
    t = np.linspace(0, 10, 2001)
    v = ev(family, direction, t, 10.0, 1.0, change)
    lo, hi = sorted((1.0, 1.0 + change))
    assert np.all(v >= lo - 1e-12) and np.all(v <= hi + 1e-12)
    steps = np.diff(v) * np.sign(change)
    assert np.all(steps >= -1e-12)


def test_overshooting_families_leave_the_range() -> None:
    t = np.linspace(0, 10, 2001)
    assert ev("back", "in", t, 10.0, 0.0, 1.0).min() < -0.05
    assert ev("back", "out", t, 10.0, 0.0, 1.0).max() > 1.05
    assert ev("elastic", "out", t, 10.0, 0.0, 1.0).max() > 1.05
    b = ev("bounce", "out", t, 10.0, 0.0, 1.0)
    assert b.min() >= -1e-12 and b.max() <= 1 + 1e-12 and np.any(np.diff(b) < 0)


def test_back_zero_is_cubic() -> None:
    t = np.linspace(0, 5, 101)
    np.testing.assert_allclose(ev("back", "in", t, 5.0, 0.0, 2.0, back=0.0),
                               ev("cubic", "in", t, 5.0, 0.0, 2.0), atol=1e-14)
    np.testing.assert_allclose(ev("back", "out", t, 5.0, 0.0, 2.0, back=0.0),
                               ev("cubic", "out", t, 5.0, 0.0, 2.0), atol=1e-14)


def test_back_in_out_uses_penners_1525_factor() -> None:
    # In the first half, in_out is the in curve at twice the speed with overshoot 1.525 s.
    t = np.linspace(0, 5, 51)
    a = ev("back", "in_out", t, 10.0, 0.0, 2.0, back=1.2)
    b = ev("back", "in", 2 * t, 10.0, 0.0, 1.0, back=1.2 * 1.525)
    np.testing.assert_allclose(a, b, atol=1e-12)


def test_elastic_period_zero_means_blender_default() -> None:
    t = np.linspace(0, 10, 201)
    for direction, frac in (("in", 0.3), ("out", 0.3), ("in_out", 0.45)):
        a = ev("elastic", direction, t, 10.0, 0.0, 1.0, amplitude=2.0, period=0.0)
        b = ev("elastic", direction, t, 10.0, 0.0, 1.0, amplitude=2.0, period=10.0 * frac)
        np.testing.assert_allclose(a, b, atol=1e-14)


def test_elastic_blended_variant_below_the_change() -> None:
    """amplitude < |change|: oscillation scaled by amplitude/|change|, blended to 1 near the end."""
    d, change, amp, per = 10.0, 4.0, 1.0, 3.0
    t = np.linspace(0.001, 9.999, 997)
    got = ev("elastic", "out", t, d, 0.0, change, amplitude=amp, period=per)
    s = per / 4
    f = np.where(t < s, (amp / change) * (t / s) + (1 - t / s), amp / change)
    want = change - f * change * 2.0 ** (-10 * t / d) * np.sin((t + s) * 2 * math.pi / per)
    np.testing.assert_allclose(got, want, atol=1e-12)
    classic = ev("elastic", "out", t, d, 0.0, change, amplitude=8.0, period=per)
    s2 = per / (2 * math.pi) * math.asin(change / 8.0)
    want2 = change - 8.0 * 2.0 ** (-10 * t / d) * np.sin((t + s2) * 2 * math.pi / per)
    np.testing.assert_allclose(classic, want2, atol=1e-12)


def test_expo_is_rescaled_to_hit_both_ends() -> None:
    t = np.array([1e-9, 10 - 1e-9])
    v = ev("expo", "in", t, 10.0, 0.0, 1.0)
    assert abs(v[0]) < 1e-9 and abs(v[1] - 1) < 1e-8


# -- Blender fixtures ------------------------------------------------------------------------------

BLENDER = REFERENCE / "blender_fcurves.json"


def _easing_cases() -> list[dict[str, Any]]:
    if not BLENDER.exists():
        return []
    data = load_reference("blender_fcurves.json")
    out = []
    for case in data["cases"]:
        keys = case["channel"]["keys"]
        if any(k.get("interp") in FAMILIES for k in keys[:-1]):
            out.append(case)
    return out


@pytest.mark.skipif(not BLENDER.exists(), reason="tests/data/reference/blender_fcurves.json is not there yet")
@pytest.mark.parametrize("case", _easing_cases(), ids=lambda c: str(c["name"]))
def test_matches_blender_fcurve_evaluate(case: dict[str, Any]) -> None:
    keys = case["channel"]["keys"]
    times = np.asarray(case["times"], dtype=float)
    values = np.asarray(case["values"], dtype=float)
    scale = max(float(case.get("value_range") or 0.0), float(np.ptp(values)), 1e-6)
    checked = 0
    for k0, k1 in zip(keys[:-1], keys[1:], strict=True):
        fam = k0.get("interp")
        if fam not in FAMILIES:
            continue
        # Blender returns a key's own value within 1e-4 frames of it: stay clear of the keys.
        inside = (times > k0["t"] + 1e-3) & (times < k1["t"] - 1e-3)
        t = times[inside]
        n = len(t)
        got = easing.evaluate(
            np.full(n, FAMILIES.index(fam)), np.full(n, easing.direction_code(fam, k0.get("easing", "auto"))),
            t - k0["t"], k1["t"] - k0["t"], k0["v"], k1["v"] - k0["v"],
            k0.get("back", DEFAULT_BACK), k0.get("amplitude", DEFAULT_AMPLITUDE),
            k0.get("period", DEFAULT_PERIOD),
        )
        err = np.abs(got - values[inside]) / scale
        assert n == 0 or err.max() <= 2e-4, (case["name"], float(t[np.argmax(err)]), float(err.max()))
        checked += n
    assert checked >= 20

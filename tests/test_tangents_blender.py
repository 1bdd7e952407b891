"""Blender's automatic handles: conformance with Blender 4.5 and the properties each mode promises."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from conftest import REFERENCE, channel_doc, load_reference
from hypothesis import given, settings
from hypothesis import strategies as st

import motioncurves as mc
from motioncurves import tangents
from motioncurves.curve import Curve
from motioncurves.extrapolation import Extrapolation
from motioncurves.keys import Key
from motioncurves.tangents import blender, explicit

F = 2.5614
FLOAT32_EPS = 2.0**-23
BLENDER = REFERENCE / "blender_fcurves.json"
#: Which of two aligned handles wins follows Blender's selection state, which keys do not carry.
SELECTION_DEPENDENT = {"aligned_left_selected_left_wins"}
AUTO = ("auto", "auto_clamped")
SMOOTHINGS = ("none", "continuous_acceleration")


def resolve(keys: list[Key], smoothing: str = "none", pre: Any = "constant", post: Any = "constant"
            ) -> tuple[np.ndarray, np.ndarray]:
    return tangents.resolve(keys, pre=Extrapolation.of(pre), post=Extrapolation.of(post),
                            auto_smoothing=smoothing)


def keys_of(points: list[tuple[float, float]], tangent: Any = "auto") -> list[Key]:
    return [Key(t, v, tangent=tangent) for t, v in points]


# -- conformance with Blender ----------------------------------------------------------------------


def _fixture_cases() -> list[dict[str, Any]]:
    if not BLENDER.exists():
        return []
    return [c for c in load_reference("blender_fcurves.json")["cases"] if c.get("resolved")]


def _has_auto(case: dict[str, Any]) -> bool:
    for k in case["channel"]["keys"]:
        tg = k.get("tangent", "auto_clamped")
        if any(m in AUTO for m in ([tg] if isinstance(tg, str) else tg)):
            return True
    return False


CASES = _fixture_cases()
AUTO_CASES = [c for c in CASES if _has_auto(c)]
needs_fixture = pytest.mark.skipif(not BLENDER.exists(),
                                   reason="tests/data/reference/blender_fcurves.json is not there yet")


def _curve(case: dict[str, Any]) -> Curve:
    return mc.Clip.from_dict(channel_doc(case["channel"]))["c"]


def _handle_tolerance(ref: dict[str, Any], exp: np.ndarray) -> float:
    # 1e-4 of the handle (at least 1e-4), plus Blender's float32 rounding of absolute positions:
    # at frame 1e5 one float32 step is 0.0078 frames.
    return 1e-4 * max(1.0, float(np.max(np.abs(exp)))) + 2 * FLOAT32_EPS * max(abs(ref["t"]), abs(ref["v"]))


@needs_fixture
def test_fixture_covers_the_automatic_modes() -> None:
    names = {c["name"] for c in AUTO_CASES}
    assert len(AUTO_CASES) >= 40
    for needle in ("contaccel", "clamped", "cyclic_aware", "mixed_vector_auto", "next_to_vector",
                   "linear_extrap", "large", "tiny", "nonuniform"):
        assert any(needle in n for n in names), needle


@needs_fixture
@pytest.mark.parametrize("case", CASES, ids=lambda c: str(c["name"]))
def test_resolved_handles_match_blender(case: dict[str, Any]) -> None:
    if case["name"] in SELECTION_DEPENDENT:
        pytest.skip("Blender turns the unselected aligned handle; keys carry no selection state")
    curve = _curve(case)
    hin, hout = tangents.resolve(curve.keys, pre=curve.pre, post=curve.post,
                                 auto_smoothing=curve.auto_smoothing)
    assert len(case["resolved"]) == len(curve.keys)
    for i, ref in enumerate(case["resolved"]):
        for side, got in (("in", hin[i]), ("out", hout[i])):
            exp = np.asarray(ref[side], dtype=float)
            err = float(np.max(np.abs(got - exp)))
            assert err <= _handle_tolerance(ref, exp), (
                f"{case['name']}: key {i} {side} {got.tolist()} vs Blender {exp.tolist()} (error {err:.2e})")


@needs_fixture
@pytest.mark.parametrize("case", AUTO_CASES, ids=lambda c: str(c["name"]))
def test_evaluation_with_automatic_handles_matches_blender(case: dict[str, Any]) -> None:
    curve = _curve(case)
    times = np.asarray(case["times"], dtype=float)
    values = np.asarray(case["values"], dtype=float)
    scale = max(float(case.get("value_range") or 0.0), float(np.ptp(values)), 1e-6)
    err = np.abs(np.asarray(curve(times)) - values) / scale
    assert err.max() <= 2e-4, (case["name"], float(times[np.argmax(err)]), float(err.max()))


# -- the local rule: 2.5614, the 5x cap, thirds under continuous acceleration ----------------------


def test_handle_extent_is_interval_over_2_5614_and_slope_is_mean_chord_slope() -> None:
    keys = keys_of([(0, 0), (2, 4), (5, 1)])
    hin, hout = resolve(keys, "none", "linear", "linear")
    slope = (4 / 2 + (1 - 4) / 3) / 2
    assert hin[1, 0] == pytest.approx(-2 / F) and hout[1, 0] == pytest.approx(3 / F)
    assert hin[1, 1] / hin[1, 0] == pytest.approx(slope) and hout[1, 1] / hout[1, 0] == pytest.approx(slope)


@pytest.mark.parametrize("dts", [(1.0, 9.0), (9.0, 1.0), (0.5, 7.0), (2.0, 2.0), (1.0, 5.0)])
def test_each_side_capped_at_five_times_the_other(dts: tuple[float, float]) -> None:
    a, b = dts
    keys = keys_of([(0, 0), (a, 3), (a + b, -1)])
    hin, hout = resolve(keys, "none", "linear", "linear")
    assert -hin[1, 0] == pytest.approx(min(a, 5 * b) / F)
    assert hout[1, 0] == pytest.approx(min(b, 5 * min(a, 5 * b)) / F)
    # The direction is the uncapped mean of the chord slopes.
    slope = (3 / a + (-4) / b) / 2
    assert hout[1, 1] / hout[1, 0] == pytest.approx(slope)
    assert hin[1, 1] / hin[1, 0] == pytest.approx(slope)


def test_continuous_acceleration_uses_thirds_without_cap() -> None:
    keys = keys_of([(0, 0), (1, 3), (10, -1), (11, 0)])
    hin, hout = resolve(keys, "continuous_acceleration", "linear", "linear")
    dt = np.diff([0, 1, 10, 11])
    np.testing.assert_allclose(hout[:-1, 0], dt / 3)
    np.testing.assert_allclose(hin[1:, 0], -dt / 3)


# -- end keys and cycles ---------------------------------------------------------------------------


@pytest.mark.parametrize("smoothing", SMOOTHINGS)
@pytest.mark.parametrize("mode", AUTO)
def test_end_keys_flat_under_constant_extrapolation(smoothing: str, mode: str) -> None:
    keys = keys_of([(0, 0), (3, 6), (5, 2)], mode)
    hin, hout = resolve(keys, smoothing)
    for i in (0, 2):
        assert hin[i, 1] == 0 and hout[i, 1] == 0


def test_end_keys_follow_the_chord_under_linear_extrapolation() -> None:
    keys = keys_of([(0, 0), (3, 6)])
    hin, hout = resolve(keys, "none", "linear", "linear")
    np.testing.assert_allclose(hout[0], [3 / F, 6 / F])
    np.testing.assert_allclose(hin[0], -hout[0])  # the outer handle mirrors the inner one
    np.testing.assert_allclose(hin[1], [-3 / F, -6 / F])
    np.testing.assert_allclose(hout[1], -hin[1])


def test_end_flattening_follows_each_sides_base_mode() -> None:
    keys = keys_of([(0, 0), (3, 6), (5, 2)])
    hin, hout = resolve(keys, "none", Extrapolation("cycle", count=2, beyond="linear"), "constant")
    assert hout[0, 1] != 0 and hin[2, 1] == 0 and hout[2, 1] == 0


@pytest.mark.parametrize("mode", ["cycle", "cycle_offset"])
def test_cycle_aware_end_keys_use_the_shifted_wrapped_neighbours(mode: str) -> None:
    """Key n-2 shifted by one period and by (v_first - v_last), even for plain cycle."""
    keys = keys_of([(0, 0), (1, 1), (3, 5)])
    hin, hout = resolve(keys, "none", mode, mode)
    # First key: previous point (1 - 3, 1 + (0 - 5)) = (-2, -4): chords (2, 4) and (1, 1).
    tx, ty = 2.0, 4 / 2 + 1 / 1
    np.testing.assert_allclose(hin[0], [-tx * 2 / (F * tx), -ty * 2 / (F * tx)])
    np.testing.assert_allclose(hout[0], [tx * 1 / (F * tx), ty * 1 / (F * tx)])
    # Last key: next point (1 + 3, 1 + 5): the same chords.
    np.testing.assert_allclose(hin[2], hin[0])
    np.testing.assert_allclose(hout[2], hout[0])
    # With a repetition count the cycle is not seamless: ends flattened (beyond constant).
    hin2, hout2 = resolve(keys, "none", Extrapolation(mode, count=3), Extrapolation(mode, count=3))
    assert hin2[0, 1] == hout2[0, 1] == hin2[2, 1] == hout2[2, 1] == 0


def test_cycle_awareness_needs_automatic_end_keys() -> None:
    keys = keys_of([(0, 0), (1, 1), (3, 5)])
    keys[2] = keys[2].replace(tangent=("auto", "vector"))
    assert not blender.is_cycle_aware(keys, Extrapolation("cycle"), Extrapolation("cycle"))
    hin, hout = resolve(keys, "none", "cycle", "cycle")
    assert hin[0, 1] == 0 and hout[0, 1] == 0  # beyond constant: flattened as a plain end key


def test_a_locked_cyclic_end_flattens_both_ends() -> None:
    keys = [Key(0, 0, tangent="auto_clamped"), Key(1, 5, tangent="auto"), Key(2, 3, tangent="auto")]
    hin, hout = resolve(keys, "none", "cycle", "cycle")
    for i in (0, 2):
        assert hin[i, 1] == 0 and hout[i, 1] == 0
    assert hout[1, 1] != 0


# -- mixed sides and neighbours --------------------------------------------------------------------


def test_vector_in_auto_out() -> None:
    keys = [Key(0, 0), Key(2, 4, tangent=("vector", "auto")), Key(5, 1)]
    hin, hout = resolve(keys, "none", "linear", "linear")
    np.testing.assert_allclose(hin[1], [-2 / 3, -4 / 3])
    slope = (4 / 2 - 3 / 3) / 2
    assert hout[1, 0] == pytest.approx(3 / F) and hout[1, 1] == pytest.approx(3 / F * slope)


def test_aligned_side_turns_to_the_automatic_one() -> None:
    keys = [Key(0, 0), Key(2, 4, tangent=("auto", "aligned"), out_handle=(3.0, -4.0)), Key(5, 1)]
    hin, hout = resolve(keys, "none", "linear", "linear")
    cross = hin[1, 0] * hout[1, 1] - hin[1, 1] * hout[1, 0]
    assert abs(cross) < 1e-12 and hin[1] @ hout[1] < 0
    assert np.hypot(*hout[1]) == pytest.approx(5.0)  # its length is kept


def test_continuous_acceleration_resolves_a_vector_side_next_to_a_run() -> None:
    """Blender re-solves a vector handle bounding a run (zero acceleration there)."""
    keys = [Key(0, 0, tangent="vector"),
            Key(3, 10, tangent="free", in_handle=(-1.0, 0.0), out_handle=(1.0, 0.0))]
    t = np.array([0.0, 3.0])
    v = np.array([0.0, 10.0])
    hin = np.full((2, 2), np.nan)
    hout = np.full((2, 2), np.nan)
    explicit.resolve_explicit(keys, t, v, v, hin, hout)
    blender.resolve_auto(keys, t, v, v, hin, hout, pre=Extrapolation(), post=Extrapolation(),
                         smoothing="continuous_acceleration")
    # 2 h0 + h1 = dy with h1 = 0 (the free handle is flat and a third long): h0 = 5 (Blender 4.5).
    np.testing.assert_allclose(hout[0], [1.0, 5.0])
    np.testing.assert_allclose(hin[0], [-1.0, -5.0])


def test_single_key_gets_flat_handles() -> None:
    hin, hout = resolve([Key(4, 2)], "continuous_acceleration", "linear", "linear")
    assert hin[0, 1] == 0 and hout[0, 1] == 0 and hin[0, 0] < 0 < hout[0, 0]


def test_unknown_smoothing_is_rejected() -> None:
    with pytest.raises(ValueError):
        resolve(keys_of([(0, 0), (1, 1)]), "sometimes")


# -- properties ------------------------------------------------------------------------------------


#: Key values in thousandths (no subnormal noise that would defeat relative tolerances).
VALUES = st.integers(-100_000, 100_000).map(lambda k: k / 1000)


@st.composite
def curves(draw: st.DrawFn, n_min: int = 3, n_max: int = 9) -> tuple[np.ndarray, np.ndarray]:
    n = draw(st.integers(n_min, n_max))
    gaps = draw(st.lists(st.floats(0.05, 20.0), min_size=n - 1, max_size=n - 1))
    t0 = draw(st.integers(-50_000, 50_000)) / 1000
    t = np.concatenate([[t0], t0 + np.cumsum(gaps)])
    kind = draw(st.sampled_from(["random", "steps", "spike"]))
    if kind == "random":
        v = np.array(draw(st.lists(VALUES, min_size=n, max_size=n)))
    elif kind == "steps":
        v = np.array(draw(st.lists(st.sampled_from([-1.0, 0.0, 2.0]), min_size=n, max_size=n)))
    else:
        v = np.zeros(n)
        v[draw(st.integers(0, n - 1))] = draw(VALUES)
    return t, v


EXTRAPOLATIONS = st.sampled_from(["constant", "linear", "cycle", "cycle_offset"])


@settings(max_examples=150, deadline=None)
@given(tv=curves(), smoothing=st.sampled_from(SMOOTHINGS), ex=EXTRAPOLATIONS)
def test_auto_clamped_never_overshoots_the_neighbours(tv: tuple[np.ndarray, np.ndarray], smoothing: str,
                                                      ex: str) -> None:
    t, v = tv
    keys = [Key(a, b, tangent="auto_clamped") for a, b in zip(t, v, strict=True)]
    hin, hout = resolve(keys, smoothing, ex, ex)
    tol = 1e-9 * (1 + np.ptp(v))
    lo = np.minimum(v[:-1], v[1:]) - tol
    hi = np.maximum(v[:-1], v[1:]) + tol
    out_y = v[:-1] + hout[:-1, 1]
    in_y = v[1:] + hin[1:, 1]
    assert np.all((out_y >= lo) & (out_y <= hi)), (out_y, lo, hi)
    assert np.all((in_y >= lo) & (in_y <= hi)), (in_y, lo, hi)
    # Hence the curve itself stays between each pair of neighbouring keys.
    curve = Curve(keys, auto_smoothing=smoothing, pre=ex, post=ex)
    u = np.linspace(0, 1, 41)[1:-1]
    samples = t[:-1, None] + u[None, :] * np.diff(t)[:, None]
    y = np.asarray(curve(samples.ravel())).reshape(samples.shape)
    assert np.all(y >= lo[:, None] - tol) and np.all(y <= hi[:, None] + tol)


@settings(max_examples=150, deadline=None)
@given(tv=curves(), smoothing=st.sampled_from(SMOOTHINGS), ex=EXTRAPOLATIONS,
       modes=st.lists(st.sampled_from(AUTO), min_size=9, max_size=9))
def test_automatic_keys_are_c1(tv: tuple[np.ndarray, np.ndarray], smoothing: str, ex: str,
                               modes: list[str]) -> None:
    t, v = tv
    keys = [Key(a, b, tangent=m) for a, b, m in zip(t, v, modes, strict=False)]
    hin, hout = resolve(keys, smoothing, ex, ex)
    # Resolved handles are collinear and point away from each other.
    cross = hin[:, 0] * hout[:, 1] - hin[:, 1] * hout[:, 0]
    norm = np.hypot(*hin.T) * np.hypot(*hout.T)
    assert np.all(np.abs(cross) <= 1e-9 * norm)
    assert np.all(hin[:, 0] < 0) and np.all(hout[:, 0] > 0)
    # The engine's continuity report agrees at every interior key.
    curve = Curve(keys, auto_smoothing=smoothing, pre=ex, post=ex)
    assert np.all(curve.piecewise.continuity(tol=1e-7, max_order=1) >= 1)


def _second_derivatives(t: np.ndarray, v: np.ndarray, hin: np.ndarray, hout: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray]:
    """y'' at the right end of segment i-1 and the left end of segment i (handles a third long)."""
    dx = np.diff(t)
    y0, y1 = v[:-1], v[:-1] + hout[:-1, 1]
    y2, y3 = v[1:] + hin[1:, 1], v[1:]
    left_end = 6 * (y1 - 2 * y2 + y3) / dx**2  # segment's end, u = 1
    right_start = 6 * (y0 - 2 * y1 + y2) / dx**2  # segment's start, u = 0
    return left_end[:-1], right_start[1:]


@settings(max_examples=150, deadline=None)
@given(tv=curves(), ex=st.sampled_from(["constant", "linear", "cycle", "cycle_offset"]))
def test_continuous_acceleration_is_c2_within_runs(tv: tuple[np.ndarray, np.ndarray], ex: str) -> None:
    t, v = tv
    keys = [Key(a, b, tangent="auto") for a, b in zip(t, v, strict=True)]
    hin, hout = resolve(keys, "continuous_acceleration", ex, ex)
    dx = np.diff(t)
    np.testing.assert_allclose(hout[:-1, 0], dx / 3, rtol=1e-12)
    np.testing.assert_allclose(hin[1:, 0], -dx / 3, rtol=1e-12)
    a, b = _second_derivatives(t, v, hin, hout)
    scale = np.maximum(np.abs(a), np.abs(b)) + np.ptp(v) / np.mean(dx) ** 2 + 1e-12
    assert np.all(np.abs(a - b) <= 1e-7 * scale), np.max(np.abs(a - b) / scale)
    curve = Curve(keys, auto_smoothing="continuous_acceleration", pre=ex, post=ex)
    assert np.all(curve.piecewise.continuity(tol=1e-6, max_order=2) >= 2)
    if ex == "linear":
        # Free end keys: zero acceleration at the curve's ends.
        y0, y1, y2 = v[0], v[0] + hout[0, 1], v[1] + hin[1, 1]
        assert abs(y0 - 2 * y1 + y2) <= 1e-9 * (1 + np.ptp(v))


def test_c2_across_the_cycle_when_every_key_is_free() -> None:
    t = np.array([0.0, 1.0, 2.5, 4.0, 7.0])
    v = np.array([0.0, 3.0, -1.0, 2.0, 0.0])
    keys = [Key(a, b, tangent="auto") for a, b in zip(t, v, strict=True)]
    hin, hout = resolve(keys, "continuous_acceleration", "cycle", "cycle")
    # The last segment's end joins the first segment's start with the same acceleration.
    a, _ = _second_derivatives(t, v, hin, hout)
    dx = np.diff(t)
    end = 6 * ((v[-2] + hout[-2, 1]) - 2 * (v[-1] + hin[-1, 1]) + v[-1]) / dx[-1] ** 2
    start = 6 * (v[0] - 2 * (v[0] + hout[0, 1]) + (v[1] + hin[1, 1])) / dx[0] ** 2
    assert end == pytest.approx(start, rel=1e-9, abs=1e-9)
    slope_in = hin[-1, 1] / hin[-1, 0]
    slope_out = hout[0, 1] / hout[0, 0]
    assert slope_in == pytest.approx(slope_out)
    assert len(a) == 3


@pytest.mark.parametrize("smoothing", SMOOTHINGS)
@pytest.mark.parametrize("mode", AUTO)
def test_collinear_keys_give_the_straight_line(smoothing: str, mode: str) -> None:
    t = np.array([0.0, 1.0, 3.0, 3.5, 8.0])
    v = 2 * t - 1
    keys = [Key(a, b, tangent=mode) for a, b in zip(t, v, strict=True)]
    curve = Curve(keys, auto_smoothing=smoothing, pre="linear", post="linear")
    x = np.linspace(0, 8, 161)
    np.testing.assert_allclose(curve(x), 2 * x - 1, atol=1e-9)


def test_many_runs_are_solved_like_one_at_a_time() -> None:
    """Batched runs give the same handles as solving each run on its own."""
    rng = np.random.default_rng(7)
    n = 300
    t = np.cumsum(rng.uniform(0.3, 4.0, n))
    v = rng.normal(0, 5, n)
    modes = rng.choice(["auto", "auto_clamped", "vector", "free", "aligned"], n, p=[.4, .3, .1, .1, .1])
    keys = []
    for a, b, m in zip(t, v, modes, strict=True):
        h = (-0.5, float(rng.normal())), (0.5, float(rng.normal()))
        keys.append(Key(a, b, tangent=str(m), in_handle=h[0], out_handle=h[1]))
    hin, hout = resolve(keys, "continuous_acceleration", "linear", "linear")
    setup = blender._setup_runs
    sizes: list[int] = []

    def one_at_a_time(ctx: Any, runs: np.ndarray) -> tuple[Any, int]:
        sizes.append(len(runs))
        batch, _ = setup(ctx, runs[:1])
        return batch, 1

    blender._setup_runs = one_at_a_time  # type: ignore[assignment]
    try:
        hin2, hout2 = resolve(keys, "continuous_acceleration", "linear", "linear")
    finally:
        blender._setup_runs = setup  # type: ignore[assignment]
    assert len(sizes) > 20
    np.testing.assert_allclose(hin2, hin, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(hout2, hout, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("smoothing", SMOOTHINGS)
def test_dual_valued_keys_use_the_values_the_segments_reach(smoothing: str) -> None:
    keys = [Key(0, 0), Key(2, 5, v_in=1.0, tangent="auto"), Key(4, 2), Key(6, 3)]
    hin, hout = resolve(keys, smoothing, "linear", "linear")
    assert np.all(np.isfinite(hin)) and np.all(np.isfinite(hout))
    # The chords are 0 -> 1 (into the key) and 5 -> 2 (out of it): same slope on both sides.
    assert hin[1, 1] / hin[1, 0] == pytest.approx(hout[1, 1] / hout[1, 0])
    if smoothing == "none":
        assert hout[1, 1] / hout[1, 0] == pytest.approx((1 / 2 + (2 - 5) / 2) / 2)

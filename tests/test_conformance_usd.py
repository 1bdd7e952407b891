"""Conformance with OpenUSD's Ts splines (``pxr.Ts.Spline.Eval``).

The fixture ``tests/data/reference/usd_ts.json`` was made by ``tests/reference/make_usd_fixtures.py``
with usd-core; each case holds the spline as authored in USD and the same curve in motioncurves'
format. Values must agree to 1e-9 of the value range (1e-4 where Ts itself is approximate near
vertical tangents: Ts solves the Bezier with a fixed-iteration method there).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import channel_doc, load_reference

import motioncurves as mc

sys.path.insert(0, str(Path(__file__).parent / "reference"))
from check_blender_usd_fixtures import ts_hop  # noqa: E402  (Ts's loop hop, as the fixtures' checker does it)

DATA = load_reference("usd_ts.json")
CASES = DATA["cases"]
#: 200 random splines mixing every feature (tests/reference/make_usd_random_fixtures.py). Random
#: tangents often meet anti-regression, whose repairs sit on the edge of monotonicity, where x(u)
#: is nearly vertical and Ts's root finder approximate: each case may differ by twice the deviation
#: of an independent float64 re-evaluation from Ts (its rtol; most agree to 1e-13), and by 1e-7
#: anywhere: a contained segment whose handles both span it has a vertical inflection, where u is
#: determined by a float64 time only to about cbrt(eps) (each evaluator lands elsewhere there).
RANDOM = load_reference("usd_random.json")["cases"]
#: Cases where Ts's own Bezier root finder is approximate (near-vertical tangents, including the
#: tangents that anti-regression leaves just inside the monotonicity limit): 1e-4 of the range.
APPROXIMATE = ("vertical", "antiregression")
#: Ts's root finder on a ten-knot spline evaluated backwards under loopOscillate: 1e-6.
LOOSE = {"random_ten_knots_bezier": 1e-6}
#: Differences motioncurves keeps on purpose (docs/format.md):
#: a zero-width tangent carries no slope in motioncurves (it is an offset [0, 0]); Ts keeps the
#: slope and keepStart may lengthen such a tangent along it.
UNREPRESENTABLE = {"antiregression_start_only_keepStart"}


def hop_rounds_outside(case: dict[str, Any], times: np.ndarray) -> np.ndarray:
    """Times where Ts's own floating-point hop into the keyed range lands outside it.

    Ts maps a looping time by ``t + hop P`` (and reflects with ``t0 + (P - (t - t0))``). At a time
    within an ulp of a repetition boundary (not on it) that sum can fall an ulp before the first
    knot, where Ts then evaluates its pre-extrapolation (the first knot's pre-value, held), or a
    reflection can round onto the first knot, where Ts reads its pre side. motioncurves keeps the
    mapped time inside the keys, on the side the repetition approaches from; the seam rule itself
    (``start``: every repetition owns its start) is what the exact boundary times check.
    """
    usd = case["usd"]
    knots = usd["knots"]
    t0, t1 = knots[0]["time"], knots[-1]["time"]
    modes = usd["preExtrapolation"]["mode"], usd["postExtrapolation"]["mode"]
    out = np.zeros(len(times), bool)
    for i, t in enumerate(times):
        tm, hop, mode = ts_hop(float(t), t0, t1, *modes)
        if mode is None:
            continue
        reflected = mode == "loopOscillate" and hop % 2 != 0
        # outside the knots, or reflected onto the first knot, whose side Ts then reads is the
        # pre side (the reflection flips Ts's evaluation side): its pre-value
        out[i] = not (t0 <= tm <= t1) or (reflected and tm == t0)
    return out


@pytest.mark.parametrize("case", CASES, ids=lambda c: str(c["name"]))
def test_evaluation_matches_usd_ts(case: dict[str, Any]) -> None:
    if case["name"] in UNREPRESENTABLE:
        pytest.skip("a zero-width tangent has no slope in motioncurves' handles")
    clip = mc.Clip.from_dict(channel_doc(case["channel"]))
    curve = clip["c"]
    times = np.asarray(case["times"], dtype=float)
    expected = np.asarray(case["values"], dtype=float)
    got = np.asarray(curve(times))
    scale = max(float(case.get("value_range") or 0.0), float(np.ptp(expected)), 1e-12)
    tol = 1e-4 if any(w in case["name"] for w in APPROXIMATE) else LOOSE.get(case["name"], 1e-9)
    err = np.abs(got - expected) / scale
    worst = int(np.argmax(err))
    assert err[worst] <= tol, (
        f"{case['name']}: at t={times[worst]!r} motioncurves {got[worst]!r}, Ts {expected[worst]!r} "
        f"(error {err[worst]:.2e} of the range)"
    )


@pytest.mark.parametrize("case", RANDOM, ids=lambda c: str(c["name"]))
def test_random_splines_match_usd_ts(case: dict[str, Any]) -> None:
    curve = mc.Clip.from_dict(channel_doc(case["channel"]))["c"]
    times = np.asarray(case["times"], dtype=float)
    expected = np.asarray(case["values"], dtype=float)
    keep = ~hop_rounds_outside(case, times)
    times, expected = times[keep], expected[keep]
    got = np.asarray(curve(times))
    scale = max(float(case["value_range"]), 1e-12)
    err = np.abs(got - expected) / scale
    worst = int(np.argmax(err))
    assert err[worst] <= max(2 * case["rtol"], 1e-7), (
        f"{case['name']}: at t={times[worst]!r} motioncurves {got[worst]!r}, Ts {expected[worst]!r} "
        f"(error {err[worst]:.2e} of the range, rtol {case['rtol']})"
    )


def test_random_splines_mostly_agree_to_rounding() -> None:
    errs = []
    for case in RANDOM:
        curve = mc.Clip.from_dict(channel_doc(case["channel"]))["c"]
        times = np.asarray(case["times"], dtype=float)
        keep = ~hop_rounds_outside(case, times)
        got = np.asarray(curve(times[keep]))
        errs.append(float(np.max(np.abs(got - np.asarray(case["values"])[keep]))) / max(case["value_range"], 1e-12))
    assert np.median(errs) < 1e-12

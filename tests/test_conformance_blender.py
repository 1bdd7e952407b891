"""Conformance with the real Blender 4.5: F-curves evaluated by ``fcurve.evaluate``.

The fixtures ``tests/data/reference/blender_fcurves.json`` (hand-made cases) and
``blender_random.json`` (300 random F-curves) were made by ``tests/reference/make_blender_fixtures.py``
and ``make_blender_random_fixtures.py`` with ``bpy==4.5.15``. Every case is rebuilt from its
channel description in motioncurves' format and evaluated at the same times; the values must
agree to 2e-4 of the case's value range (Blender evaluates in float32).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from conftest import channel_doc, load_reference

import motioncurves as mc

DATA = load_reference("blender_fcurves.json")
#: hand-made cases, one behaviour each, then random F-curves mixing them all
#: (tests/reference/make_blender_random_fixtures.py)
CASES = DATA["cases"] + load_reference("blender_random.json")["cases"]
#: Blender behaviour that depends on editor state motioncurves' data model does not hold.
SELECTION_DEPENDENT = {"aligned_left_selected_left_wins"}  # which aligned handle wins follows selection
FLOAT32_EPS = 2.0**-23


def ids(case: dict[str, Any]) -> str:
    return str(case["name"])


@pytest.mark.parametrize("case", CASES, ids=ids)
def test_evaluation_matches_blender(case: dict[str, Any]) -> None:
    if case["name"] in SELECTION_DEPENDENT:
        pytest.skip("Blender rotates the unselected aligned handle; motioncurves keys carry no selection")
    clip = mc.Clip.from_dict(channel_doc(case["channel"]))
    curve = clip["c"]
    times = np.asarray(case["times"], dtype=float)
    expected = np.asarray(case["values"], dtype=float)
    got = np.asarray(curve(times))
    scale = max(float(case.get("value_range") or 0.0), float(np.ptp(expected)), 1e-6)
    err = np.abs(got - expected) / scale
    worst = int(np.argmax(err))
    assert err[worst] <= 2e-4, (
        f"{case['name']}: at t={times[worst]!r} motioncurves {got[worst]!r}, Blender {expected[worst]!r} "
        f"(error {err[worst]:.2e} of the range)"
    )




def cases_for_handles() -> list[dict[str, Any]]:
    return [c for c in CASES if c.get("resolved")]


@pytest.mark.parametrize("case", cases_for_handles(), ids=ids)
def test_resolved_handles_match_blender(case: dict[str, Any]) -> None:
    if case["name"] in SELECTION_DEPENDENT:
        pytest.skip("Blender rotates the unselected aligned handle; motioncurves keys carry no selection")
    clip = mc.Clip.from_dict(channel_doc(case["channel"]))
    curve = clip["c"]
    hin, hout = curve.handles
    for i, ref in enumerate(case["resolved"]):
        # Blender stores absolute handle positions in float32: offsets carry its rounding of the
        # key's own coordinates.
        pos32 = 2 * FLOAT32_EPS * max(abs(ref["t"]), abs(ref["v"]))
        for side, got in (("in", hin[i]), ("out", hout[i])):
            exp = np.asarray(ref[side], dtype=float)
            tol = 1e-4 * max(1.0, float(np.max(np.abs(exp)))) + pos32
            assert np.max(np.abs(got - exp)) <= tol, (
                f"{case['name']}: key {i} {side} handle {got.tolist()} vs Blender {exp.tolist()}"
            )

"""Conformance with the real Blender 4.5: F-curves evaluated by ``fcurve.evaluate``.

The fixture ``tests/data/reference/blender_fcurves.json`` was made by
``tests/reference/make_blender_fixtures.py`` with ``bpy==4.5.15``. Every case is rebuilt from its
channel description in motioncurves' format and evaluated at the same times; the values must
agree to 2e-4 of the case's value range (Blender evaluates in float32).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import motioncurves as mc

from conftest import channel_doc, load_reference

DATA = load_reference("blender_fcurves.json")
CASES = DATA["cases"]


def ids(case: dict[str, Any]) -> str:
    return str(case["name"])


@pytest.mark.parametrize("case", CASES, ids=ids)
def test_evaluation_matches_blender(case: dict[str, Any]) -> None:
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


@pytest.mark.parametrize("case", [c for c in CASES if c.get("resolved")], ids=ids)
def test_resolved_handles_match_blender(case: dict[str, Any]) -> None:
    clip = mc.Clip.from_dict(channel_doc(case["channel"]))
    curve = clip["c"]
    hin, hout = curve.handles
    for i, ref in enumerate(case["resolved"]):
        for side, got in (("in", hin[i]), ("out", hout[i])):
            exp = np.asarray(ref[side], dtype=float)
            assert np.max(np.abs(got - exp)) <= 1e-4 * max(1.0, float(np.max(np.abs(exp)))), (
                f"{case['name']}: key {i} {side} handle {got.tolist()} vs Blender {exp.tolist()}"
            )

"""Conformance with OpenUSD's Ts splines (``pxr.Ts.Spline.Eval``).

The fixture ``tests/data/reference/usd_ts.json`` was made by ``tests/reference/make_usd_fixtures.py``
with usd-core; each case holds the spline as authored in USD and the same curve in motioncurves'
format. Values must agree to 1e-9 of the value range (1e-4 where Ts itself is approximate near
vertical tangents: Ts solves the Bezier with a fixed-iteration method there).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from conftest import channel_doc, load_reference

import motioncurves as mc

DATA = load_reference("usd_ts.json")
CASES = DATA["cases"]
APPROXIMATE = ("vertical",)


@pytest.mark.parametrize("case", CASES, ids=lambda c: str(c["name"]))
def test_evaluation_matches_usd_ts(case: dict[str, Any]) -> None:
    clip = mc.Clip.from_dict(channel_doc(case["channel"]))
    curve = clip["c"]
    times = np.asarray(case["times"], dtype=float)
    expected = np.asarray(case["values"], dtype=float)
    got = np.asarray(curve(times))
    scale = max(float(case.get("value_range") or 0.0), float(np.ptp(expected)), 1e-12)
    tol = 1e-4 if any(w in case["name"] for w in APPROXIMATE) else 1e-9
    err = np.abs(got - expected) / scale
    worst = int(np.argmax(err))
    assert err[worst] <= tol, (
        f"{case['name']}: at t={times[worst]!r} motioncurves {got[worst]!r}, Ts {expected[worst]!r} "
        f"(error {err[worst]:.2e} of the range)"
    )

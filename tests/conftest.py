"""Shared test helpers: fixture data locations and loaders."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from editor_support import browser, open_editor  # noqa: F401 - the editor's browser-test fixtures

DATA = Path(__file__).parent / "data"
REFERENCE = DATA / "reference"
EXTERNAL = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "external"


def load_reference(name: str) -> dict[str, Any]:
    path = REFERENCE / name
    if not path.exists():
        pytest.skip(f"reference data {path} is missing")
    data = json.loads(path.read_text())
    return data if isinstance(data, dict) else {"cases": data}


def channel_doc(channel: dict[str, Any], fps: float = 24, time_unit: str = "frame") -> dict[str, Any]:
    """A one-channel motioncurves document around a fixture's channel object."""
    ch = {k: v for k, v in channel.items() if k not in ("time_unit", "fps")}
    return {"motioncurves": 1, "fps": channel.get("fps", fps), "time_unit": channel.get("time_unit", time_unit),
            "channels": {"c": ch}}


#: Two evaluation paths of one curve (the compiled kernels and numpy) agree to ~1e-15 relative.
PATHS_RTOL = 1e-12


def assert_same_values(got: Any, want: Any, rtol: float = PATHS_RTOL) -> None:
    """Two evaluations of the same curves, either of which may have run in the compiled kernels
    and the other in numpy: ``evaluate(fast=None)`` takes the kernels once their background load
    is done, which may happen between two calls, and the paths agree to ~1e-15 relative, not bit
    for bit. Equal to ``rtol`` of each value, or of the largest magnitude (a value near a zero
    crossing); NaN where NaN, the same infinities, the same shape."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape, (got.shape, want.shape)
    finite = np.abs(want[np.isfinite(want)])
    scale = float(finite.max()) if finite.size else 0.0
    np.testing.assert_allclose(got, want, rtol=rtol, atol=rtol * scale, equal_nan=True)


@pytest.fixture
def numpy_path(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every array evaluation of the test on the numpy path, the reference (what ``fast=False``
    gives), for tests that compare two evaluations bit for bit through calls without a ``fast=``
    argument (a BSplineCurve, a clip's channel by name): with ``fast=None`` the kernels take over
    once their background load is done, which may happen between the two calls."""
    from motioncurves import _kernels

    real = _kernels.evaluate_into

    def numpy_only(table: Any, t: Any, derivative: int, out: Any, required: bool = False) -> bool:
        return bool(required) and real(table, t, derivative, out, required=True)

    monkeypatch.setattr(_kernels, "evaluate_into", numpy_only)
    monkeypatch.setattr(_kernels, "scalar_evaluator", lambda table: None)


@pytest.fixture
def settled_kernels() -> None:
    """The kernels' background load finished (ready, or failed: then numpy throughout) before the
    test, so every ``fast=None`` evaluation in it takes one path: for tests that compare two
    evaluations bit for bit and evaluate too much for :func:`numpy_path` (the numpy path is 10-40
    times slower on Bezier segments: test_roundtrip_writers took 2m24 on it, 1m02 on the kernels)."""
    from motioncurves import _kernels

    if _kernels.enabled():
        _kernels.start()
        assert _kernels._State.done.wait(900), "the kernels' background load did not finish in 15 min"

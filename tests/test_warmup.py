"""``motioncurves.warmup``: the public in-program warm-up of the compiled kernels (docs/performance.md)."""

from __future__ import annotations

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import _kernels, museum
from motioncurves.piecewise import evaluate


def test_warmup_loads_the_kernels_and_is_idempotent() -> None:
    assert "warmup" in mc.__all__
    ok = mc.warmup()
    assert ok is _kernels.stats()["loaded"]
    if not _kernels.enabled():
        pytest.skip("kernels disabled in this environment (MOTIONCURVES_NO_NUMBA)")
    assert ok is True
    assert _kernels.stats()["phase"] == "ready"
    assert mc.warmup(wait=False) is True      # already loaded: no second load, same answer
    c = museum.get("bouncing_ball")
    t = np.linspace(-5.0, 60.0, 1001)
    np.testing.assert_allclose(evaluate(c.piecewise.table, t, fast=True),
                               evaluate(c.piecewise.table, t, fast=False), rtol=0, atol=1e-10)

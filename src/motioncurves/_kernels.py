"""Compiled evaluation kernels (numba), used by :func:`motioncurves.piecewise.evaluate`.

The numpy code in :mod:`motioncurves.piecewise` is the reference; these kernels must agree with
it to 1e-12. ``evaluate_into`` returns False when no kernel applies, and the caller falls back.
"""

from __future__ import annotations

import numpy as np


def evaluate_into(table: object, t: np.ndarray, derivative: int, out: np.ndarray, required: bool = False) -> bool:
    if required:
        raise RuntimeError("compiled kernels are not available in this build")
    return False

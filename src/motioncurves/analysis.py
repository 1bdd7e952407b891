"""Analysis of motion curves: continuity at keys, overshoot, extrema, derivatives.

The seed: "looking at that plot could instantly clue us in to moments where it might be too
jerky". These functions answer the questions behind such a look, on the engine's exact segments.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .piecewise import Piecewise


@dataclass(frozen=True)
class Overshoot:
    """A segment whose curve leaves the value range of the two keys that bound it."""

    segment: int  # index of the key that starts the segment
    t: float  # where the excursion is largest
    value: float
    low: float  # the neighbouring keys' range
    high: float
    amount: float  # how far outside the range (> 0)

    def to_dict(self) -> dict[str, Any]:
        return {"segment": self.segment, "t": self.t, "value": self.value, "low": self.low,
                "high": self.high, "amount": self.amount}


def overshoots(pw: Piecewise, tol: float = 1e-9) -> list[Overshoot]:
    """Segments whose values leave [min, max] of their end values by more than ``tol`` times the
    curve's value span (extrema found exactly for polynomial and Bezier segments)."""
    b = pw.breaks
    ends_l = np.asarray(pw(b[:-1]))
    # value arriving at the right end of each segment (left limit)
    ends_r = pw.one_sided(b[1:], 0, "left")
    lo = np.minimum(ends_l, ends_r)
    hi = np.maximum(ends_l, ends_r)
    span = float(np.ptp(np.concatenate([ends_l, ends_r]))) or 1.0
    t_ext, v_ext = pw.extrema()
    seg = np.clip(np.searchsorted(b, t_ext, side="right") - 1, 0, pw.n_segments - 1)
    out: dict[int, Overshoot] = {}
    for tx, vx, s in zip(t_ext, v_ext, seg, strict=True):
        if tx <= b[s] or tx >= b[s + 1]:
            continue
        amount = max(vx - hi[s], lo[s] - vx)
        if amount > tol * span and (s not in out or amount > out[s].amount):
            out[int(s)] = Overshoot(int(s), float(tx), float(vx), float(lo[s]), float(hi[s]), float(amount))
    return [out[k] for k in sorted(out)]


CONTINUITY_NAMES = {-1: "C-1 (jump)", 0: "C0", 1: "C1", 2: "C2"}


def continuity_name(order: int) -> str:
    return CONTINUITY_NAMES.get(order, f"C{order}")

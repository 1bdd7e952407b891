"""Analysis of motion curves: continuity at keys, overshoot, extrema, derivatives.

The seed: "looking at that plot could instantly clue us in to moments where it might be too
jerky". These functions answer the questions behind such a look, on the engine's exact segments.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .piecewise import Piecewise

__all__ = [
    "Overshoot", "overshoots", "continuity_name", "derivative", "velocity", "acceleration", "jerk",
    "Extremum", "extrema", "KnotContinuity", "continuity", "Discontinuity", "discontinuities",
    "spans_where", "robust_level", "frame_grid", "key_range",
]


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


# -------------------------------------------------------------------------------------------------
# derivatives, extrema, continuity, discontinuities
# -------------------------------------------------------------------------------------------------

DERIVATIVE_NAMES = {0: "value", 1: "velocity", 2: "acceleration", 3: "jerk"}


def derivative(channel: Any, times: Any, order: int = 1) -> np.ndarray:
    """The ``order``-th derivative of a channel (per time unit of the channel) at ``times``."""
    if int(order) != order or order < 0:
        raise ValueError(f"derivative order must be an integer >= 0, got {order!r}")
    return np.asarray(channel(np.asarray(times, dtype=float), int(order)), dtype=float)


def velocity(channel: Any, times: Any) -> np.ndarray:
    """First derivative (value units per time unit)."""
    return derivative(channel, times, 1)


def acceleration(channel: Any, times: Any) -> np.ndarray:
    """Second derivative (value units per time unit squared)."""
    return derivative(channel, times, 2)


def jerk(channel: Any, times: Any) -> np.ndarray:
    """Third derivative (value units per time unit cubed)."""
    return derivative(channel, times, 3)


@dataclass(frozen=True)
class Extremum:
    """A local maximum or minimum of a channel inside its keyed range."""

    t: float
    value: float
    kind: str  # "max" or "min"

    def to_dict(self) -> dict[str, Any]:
        return {"t": self.t, "value": self.value, "kind": self.kind}


def extrema(channel: Any) -> list[Extremum]:
    """Local extrema inside the keyed range (the engine's exact derivative roots), each tagged
    ``max`` or ``min`` by the sign change of the slope."""
    pw = channel.piecewise if hasattr(channel, "piecewise") else channel
    t, v = pw.extrema()
    lo, hi = pw.domain
    inner = (t > lo) & (t < np.nextafter(hi, -np.inf))
    t, v = t[inner], v[inner]
    if not len(t):
        return []
    eps = 1e-7 * max(1.0, hi - lo)
    d_left = np.asarray(pw(np.maximum(t - eps, lo), 1))
    return [Extremum(float(a), float(b), "max" if dl > 0 else "min")
            for a, b, dl in zip(t, v, d_left, strict=True)]


@dataclass(frozen=True)
class KnotContinuity:
    t: float
    order: int  # -1 value jump, 0 C0, 1 C1, 2 C2, ...
    name: str

    def to_dict(self) -> dict[str, Any]:
        return {"t": self.t, "order": self.order, "class": self.name}


def continuity(channel: Any, max_order: int = 2, tol: float = 1e-9) -> list[KnotContinuity]:
    """The continuity class at every interior knot (see :meth:`Piecewise.continuity`)."""
    pw = channel.piecewise if hasattr(channel, "piecewise") else channel
    orders = pw.continuity(tol=tol, max_order=max_order)
    return [KnotContinuity(float(t), int(o), continuity_name(int(o))) for t, o in zip(pw.breaks[1:-1], orders,
                                                                                       strict=True)]


@dataclass(frozen=True)
class Discontinuity:
    """A jump of the value (order 0), velocity (1) or acceleration (2) at a knot."""

    t: float
    order: int
    left: float
    right: float

    @property
    def jump(self) -> float:
        return self.right - self.left

    @property
    def what(self) -> str:
        return DERIVATIVE_NAMES[self.order]

    def to_dict(self) -> dict[str, Any]:
        return {"t": self.t, "order": self.order, "what": self.what, "left": self.left, "right": self.right,
                "jump": self.jump}


#: Smallest reported jump of the velocity and acceleration, as a fraction of the channel's
#: largest |velocity| / |acceleration|: every C1 key has some acceleration jump, only large ones
#: are felt.
MIN_JUMP = (0.0, 0.1, 0.5)


#: fewest interior knots for which a jump must also stand out of the channel's own jumps
RELATIVE_MIN_KNOTS = 8


def discontinuities(channel: Any, *, max_order: int = 2, significance: float = 10.0,
                    floor: float = 1e-6, min_jump: Sequence[float] = MIN_JUMP) -> list[Discontinuity]:
    """Significant jumps at the knots, the lowest order only at each knot.

    The jump of derivative d at a knot counts when it exceeds ``significance`` times the median
    jump of that order over the channel's knots (so that a densely keyed linear channel, where every
    knot has a small velocity jump, reports only the outliers; with fewer than
    ``RELATIVE_MIN_KNOTS`` interior knots there is no distribution to stand out of, and this test
    is skipped: a single cusp or jump is a discontinuity), ``floor`` times the scale of that
    derivative (the channel's value range over its mean segment length to the d-th power) and
    ``min_jump[d]`` times the largest ``|d-th derivative|`` (16 samples per segment and both sides of
    every knot).
    """
    pw = channel.piecewise if hasattr(channel, "piecewise") else channel
    knots = pw.breaks[1:-1]
    vals = np.asarray(pw(pw.breaks))
    span = float(np.ptp(vals))
    if pw.knot_values is not None:
        kv = pw.knot_values[np.isfinite(pw.knot_values)]
        span = max(span, float(np.ptp(np.concatenate([vals, kv]))))
    span = span or max(1.0, float(np.max(np.abs(vals))))
    hmean = float(np.mean(np.diff(pw.breaks)))
    if not len(knots):
        return _end_jumps(pw, span, hmean, floor)
    decided = np.zeros(len(knots), bool)
    out: list[Discontinuity] = []
    b = pw.breaks
    dense = (b[:-1, None] + np.diff(b)[:, None] * (np.arange(16) / 16.0)[None, :]).ravel()
    for d in range(max_order + 1):
        left, right = pw.knot_limits(d)
        jump = np.abs(right - left)
        scale = span / hmean ** d
        level = significance * float(np.median(jump)) if len(knots) >= RELATIVE_MIN_KNOTS else 0.0
        frac = float(min_jump[d]) if d < len(min_jump) else 0.0
        peak = float(np.max(np.abs(np.asarray(pw(dense, d))))) if d > 0 and frac > 0 else 0.0
        peak = max(peak, float(np.max(np.maximum(np.abs(left), np.abs(right))))) if d > 0 else 0.0
        sig = (jump > max(level, floor * scale, frac * peak)) & ~decided
        for i in np.flatnonzero(sig):
            out.append(Discontinuity(float(knots[i]), d, float(left[i]), float(right[i])))
        decided |= sig
    out.extend(_end_jumps(pw, span, hmean, floor))
    out.sort(key=lambda x: x.t)
    return out


def _end_jumps(pw: Any, span: float, hmean: float, floor: float) -> list[Discontinuity]:
    """Value jumps at the first and last knots, where the keys meet the extrapolation: a step into
    the last key, a held value that is not the end value, the seam of a cycle whose ends differ."""
    from .extrapolation import CONSTANT, CYCLE, CYCLE_OFFSET, LINEAR, OSCILLATE

    b = pw.breaks
    t0, t1 = np.array([b[0]]), np.array([b[-1]])
    start = float(pw.one_sided(t0, 0, "right")[0])  # the keys' own values at their ends
    end = float(pw.one_sided(t1, 0, "left")[0])
    if pw.knot_values is not None and np.isfinite(pw.knot_values[0]):
        start = float(pw.knot_values[0])
    pre_delta = pw.cycle_delta if pw.pre_cycle_delta is None else pw.pre_cycle_delta

    def outside(rule: Any, pre: bool) -> float | None:
        """The limit from outside the keys, or None where the curve runs on (EXTEND, one key)."""
        if rule.mode in (CONSTANT, LINEAR):
            return float(rule.value)
        if rule.mode == CYCLE:
            return end if pre else start
        if rule.mode == CYCLE_OFFSET:
            return end - pre_delta if pre else start + pw.cycle_delta
        if rule.mode == OSCILLATE:
            return start if pre else end
        return None

    out: list[Discontinuity] = []
    for t, left, right in ((float(b[0]), outside(pw.pre, True), start), (float(b[-1]), end, outside(pw.post, False))):
        if left is None or right is None:
            continue
        if abs(right - left) > max(floor, 1e-6) * span:
            out.append(Discontinuity(t, 0, left, right))
    return out


def spans_where(times: np.ndarray, mask: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges [i0, i1] (inclusive) of the runs of True in ``mask``."""
    m = np.asarray(mask, bool)
    if not m.any():
        return []
    d = np.diff(np.concatenate([[0], m.astype(np.int8), [0]]))
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1) - 1
    return [(int(a), int(b)) for a, b in zip(starts, ends, strict=True)]


def robust_level(x: np.ndarray) -> tuple[float, float]:
    """(median, robust standard deviation 1.4826 MAD) of ``|x|``."""
    a = np.abs(np.asarray(x, dtype=float))
    a = a[np.isfinite(a)]
    if not len(a):
        return 0.0, 0.0
    med = float(np.median(a))
    return med, 1.4826 * float(np.median(np.abs(a - med)))


def frame_grid(clip: Any, step: float = 1.0, frames: tuple[float, float] | None = None) -> np.ndarray:
    """Times (in the clip's unit) of every ``step`` frames: the multiples of ``step`` within the
    clip's keyed range (or from ``frames[0]`` to ``frames[1]``)."""
    if not step > 0:
        raise ValueError(f"the frame step must be > 0, got {step!r}")
    if frames is None:
        lo, hi = key_range(clip)
        per = clip.fps if clip.time_unit == "second" else 1.0
        f0 = math.ceil(lo * per / step - 1e-9) * step
        f1 = math.floor(hi * per / step + 1e-9) * step
        if f1 < f0:  # a range shorter than one step: its start
            f0 = f1 = lo * per
    else:
        f0, f1 = frames
    n = int(math.floor((f1 - f0) / step * (1 + 1e-12) + 1e-9)) + 1
    return np.asarray(clip.frames_to_times(f0 + np.arange(max(n, 1)) * step), dtype=float)


def key_range(clip: Any) -> tuple[float, float]:
    """First and last key time over a clip's channels (as ``Clip.time_range``, without compiling
    the channels: keyed and rotation channels answer from their keys)."""
    lo, hi = math.inf, -math.inf
    for ch in clip.channels.values():
        keys = getattr(ch, "keys", None)
        if keys is not None and len(keys) and hasattr(keys[0], "t"):
            a, b = float(keys[0].t), float(keys[-1].t)
        else:
            a, b = (float(x) for x in ch.piecewise.domain)
        lo, hi = min(lo, a), max(hi, b)
    return lo, hi

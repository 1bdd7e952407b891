"""Analysis of motion curves: continuity at keys, overshoot, extrema, derivatives.

The seed: "looking at that plot could instantly clue us in to moments where it might be too
jerky". These functions answer the questions behind such a look, on the engine's exact segments.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np
from numpy.typing import ArrayLike

from .piecewise import Piecewise

if TYPE_CHECKING:
    from .clip import Clip, ScalarChannel

#: What the analyses take: a scalar channel (a Curve, a BSplineCurve, a quaternion's component) or
#: its engine segments.
Channel: TypeAlias = "ScalarChannel | Piecewise"

__all__ = [
    "Overshoot", "overshoots", "continuity_name", "derivative", "velocity", "acceleration", "jerk",
    "Extremum", "extrema", "KnotContinuity", "continuity", "Discontinuity", "discontinuities",
    "spans_where", "robust_level", "frame_grid", "key_range",
]


@dataclass(frozen=True)
class Overshoot:
    r"""A segment whose curve leaves the value range of the two keys that bound it.

    Parameters
    ----------
    segment : int
        The index of the key that starts the segment.
    t : float
        Where the excursion is largest.
    value : float
        The value there.
    low, high : float
        The range of the segment's two end values.
    amount : float
        How far outside the range (> 0).

    Notes
    -----
    Overshoot is what animators call a curve that swings past its keys: in a Bézier segment it
    happens when a handle's height exceeds the value change (a cubic's extremum inside the
    segment); automatic clamped tangents (``auto_clamped``, ``monotone``, ``plateau``) prevent it.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> bulge = mc.Curve([mc.Key(0, 0.0, tangent="free", in_handle=(-3, -3), out_handle=(3, 3)),
    ...                   mc.Key(10, 1.0, tangent="free", in_handle=(-3, 3), out_handle=(3, -3))])
    >>> analysis.overshoots(bulge.piecewise)[0].amount > 1
    True
    """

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
    r"""The segments whose values leave the range of their end values.

    Parameters
    ----------
    pw : Piecewise
        The compiled channel.
    tol : float, default 1e-09
        Overshoots smaller than ``tol`` times the curve's value span are ignored.

    Returns
    -------
    list of Overshoot
        One per overshooting segment (its largest excursion), in order.

    Notes
    -----
    The extrema are the exact real roots of the derivative for polynomial segments and of
    :math:`y'(u)` for Bézier segments (:meth:`Piecewise.extrema`); a segment overshoots where an
    extremum inside it lies outside :math:`[\min(v_0, v_1), \max(v_0, v_1)]` of its end values
    (the left limit at its right end).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> bulge = mc.Curve([mc.Key(0, 0.0, tangent="free", in_handle=(-3, -3), out_handle=(3, 3)),
    ...                   mc.Key(10, 1.0, tangent="free", in_handle=(-3, 3), out_handle=(3, -3))])
    >>> o = analysis.overshoots(bulge.piecewise)[0]
    >>> o.segment, round(o.t, 3), round(o.value, 3)
    (0, 5.851, 2.811)
    """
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
    r"""The name of a continuity class: ``C-1 (jump)``, ``C0``, ``C1``, ``C2`` ...

    Parameters
    ----------
    order : int
        The highest order whose one-sided limits agree (-1: the value jumps).

    Returns
    -------
    str
        The name.

    Notes
    -----
    A curve is :math:`C^k` at a knot when :math:`f, f', \dots, f^{(k)}` have equal one-sided limits
    there; :math:`C^{-1}` marks a jump in value.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> from motioncurves.analysis import continuity_name
    >>> continuity_name(1), continuity_name(-1)
    ('C1', 'C-1 (jump)')
    """
    return CONTINUITY_NAMES.get(order, f"C{order}")


# -------------------------------------------------------------------------------------------------
# derivatives, extrema, continuity, discontinuities
# -------------------------------------------------------------------------------------------------

DERIVATIVE_NAMES = {0: "value", 1: "velocity", 2: "acceleration", 3: "jerk"}


def derivative(channel: Channel, times: ArrayLike, order: int = 1) -> np.ndarray:
    r"""A derivative of a channel at given times, per time unit of the channel.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionComponent or Piecewise
        The channel.
    times : array_like
        The times.
    order : int, default 1
        The derivative order, >= 0 (0: the value).

    Returns
    -------
    numpy.ndarray
        The derivative at ``times``, in value units per time unit to the ``order``.

    Raises
    ------
    ValueError
        For an order that is not a non-negative integer.

    Notes
    -----
    Exact (analytic) for every segment kind: polynomials differentiated term by term, Bézier
    segments by the chain rule :math:`dy/dt = y'(u)/x'(u)`, easings in closed form; at a knot the
    right-hand derivative (segments are right-continuous).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.derivative(tent, [5.0, 15.0])
    array([ 0.1, -0.1])
    """
    if int(order) != order or order < 0:
        raise ValueError(f"derivative order must be an integer >= 0, got {order!r}")
    return np.asarray(channel(np.asarray(times, dtype=float), int(order)), dtype=float)


def velocity(channel: Channel, times: ArrayLike) -> np.ndarray:
    r"""The first derivative of a channel, value units per time unit.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionComponent or Piecewise
        The channel.
    times : array_like
        The times.

    Returns
    -------
    numpy.ndarray
        :math:`f'(t)` at ``times``.

    Notes
    -----
    :func:`derivative` of order 1; per frame for a clip in frames, per second in seconds.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.velocity(tent, [5.0, 15.0])
    array([ 0.1, -0.1])
    """
    return derivative(channel, times, 1)


def acceleration(channel: Channel, times: ArrayLike) -> np.ndarray:
    r"""The second derivative of a channel, value units per time unit squared.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionComponent or Piecewise
        The channel.
    times : array_like
        The times.

    Returns
    -------
    numpy.ndarray
        :math:`f''(t)` at ``times``.

    Notes
    -----
    :func:`derivative` of order 2. A jump of acceleration at a key is felt as a jolt; Blender's
    continuous-acceleration auto handles remove it.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.acceleration(tent, [5.0])
    array([0.])
    """
    return derivative(channel, times, 2)


def jerk(channel: Channel, times: ArrayLike) -> np.ndarray:
    r"""The third derivative of a channel, value units per time unit cubed.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionComponent or Piecewise
        The channel.
    times : array_like
        The times.

    Returns
    -------
    numpy.ndarray
        :math:`f'''(t)` at ``times``.

    Notes
    -----
    :func:`derivative` of order 3; the motion report flags spans of large jerk (a shaky camera).
    Smooth human motion minimises the integral of squared jerk (Flash and Hogan).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.jerk(tent, [5.0])
    array([0.])
    """
    return derivative(channel, times, 3)


@dataclass(frozen=True)
class Extremum:
    r"""A local maximum or minimum of a channel inside its keyed range.

    Parameters
    ----------
    t : float
        Where it is.
    value : float
        The value there.
    kind : {"max", "min"}
        Which.

    Notes
    -----
    Found by :func:`extrema` as an exact root of the derivative.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.Extremum(10.0, 1.0, "max").kind
    'max'
    """

    t: float
    value: float
    kind: str  # "max" or "min"

    def to_dict(self) -> dict[str, Any]:
        return {"t": self.t, "value": self.value, "kind": self.kind}


def extrema(channel: Channel) -> list[Extremum]:
    r"""The local extrema of a channel inside its keyed range.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionComponent or Piecewise
        The channel.

    Returns
    -------
    list of Extremum
        In time order, each tagged ``max`` or ``min`` by the sign change of the slope.

    Notes
    -----
    The roots of :math:`f'` from :meth:`Piecewise.extrema`: exact for polynomial segments (the
    real roots of the derivative polynomial) and Bézier segments (of :math:`y'(u)`), numerical for
    easings; the ends of the keyed range are not extrema here.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.extrema(mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)]))
    [Extremum(t=10.0, value=1.0, kind='max')]
    """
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
    r"""The continuity class of a channel at one interior knot.

    Parameters
    ----------
    t : float
        The knot.
    order : int
        The highest derivative order whose one-sided limits agree (-1: the value jumps).
    name : str
        Its name (:func:`continuity_name`).

    Notes
    -----
    Produced by :func:`continuity`.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.continuity(tent)
    [KnotContinuity(t=10.0, order=0, name='C0')]
    """

    t: float
    order: int  # -1 value jump, 0 C0, 1 C1, 2 C2, ...
    name: str

    def to_dict(self) -> dict[str, Any]:
        return {"t": self.t, "order": self.order, "class": self.name}


def continuity(channel: Channel, max_order: int = 2, tol: float = 1e-9) -> list[KnotContinuity]:
    r"""The continuity class of a channel at every interior knot.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionComponent or Piecewise
        The channel.
    max_order : int, default 2
        The highest order tested.
    tol : float, default 1e-09
        Relative tolerance of equal one-sided limits.

    Returns
    -------
    list of KnotContinuity
        One per interior knot, in order.

    Notes
    -----
    At a knot :math:`t_k` the class is the largest :math:`k \le` ``max_order`` with
    :math:`|f^{(j)}(t_k^+) - f^{(j)}(t_k^-)| \le \mathrm{tol} \cdot \mathrm{scale}_j` for every
    :math:`j \le k`, where :math:`\mathrm{scale}_j` is the larger of the two limits and the value
    range over the mean segment length to the :math:`j`-th power (:meth:`Piecewise.continuity`);
    the exact one-sided limits of each segment's derivatives are compared, not samples.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.continuity(tent)  # the velocity jumps at t = 10
    [KnotContinuity(t=10.0, order=0, name='C0')]
    """
    pw = channel.piecewise if hasattr(channel, "piecewise") else channel
    orders = pw.continuity(tol=tol, max_order=max_order)
    return [KnotContinuity(float(t), int(o), continuity_name(int(o))) for t, o in zip(pw.breaks[1:-1], orders,
                                                                                       strict=True)]


@dataclass(frozen=True)
class Discontinuity:
    r"""A jump of the value (order 0), velocity (1) or acceleration (2) at a knot.

    Parameters
    ----------
    t : float
        The knot.
    order : int
        0, 1 or 2.
    left, right : float
        The one-sided limits of that derivative.

    Notes
    -----
    ``jump`` is ``right - left``; ``what`` names the order (value, velocity, acceleration).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> d = analysis.discontinuities(tent)[0]
    >>> d.what, d.jump
    ('velocity', -0.2)
    """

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


def discontinuities(channel: Channel, *, max_order: int = 2, significance: float = 10.0,
                    floor: float = 1e-6, min_jump: Sequence[float] = MIN_JUMP) -> list[Discontinuity]:
    r"""The significant jumps of a channel at its knots, the lowest order at each knot.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionComponent or Piecewise
        The channel.
    max_order : int, default 2
        The highest derivative order examined.
    significance : float, default 10.0
        How many times the median jump of its order a jump must exceed (with enough knots).
    floor : float, default 1e-06
        The smallest jump, relative to the derivative's scale.
    min_jump : sequence of float, default (0.0, 0.1, 0.5)
        Per order, the smallest jump as a fraction of the largest ``|d-th derivative|``.

    Returns
    -------
    list of Discontinuity
        In time order.

    Notes
    -----
    The jump of derivative d at a knot counts when it exceeds ``significance`` times the median
    jump of that order over the channel's knots (so that a densely keyed linear channel, where every
    knot has a small velocity jump, reports only the outliers; with fewer than
    ``RELATIVE_MIN_KNOTS`` interior knots there is no distribution to stand out of, and this test
    is skipped: a single cusp or jump is a discontinuity), ``floor`` times the scale of that
    derivative (the channel's value range over its mean segment length to the d-th power) and
    ``min_jump[d]`` times the largest ``|d-th derivative|`` (16 samples per segment and both sides of
    every knot).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import analysis
    >>> tent = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    >>> analysis.discontinuities(tent)
    [Discontinuity(t=10.0, order=1, left=0.1, right=-0.1)]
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
            return float(end - pre_delta if pre else start + pw.cycle_delta)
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
    r"""The index ranges of the runs of True in a mask.

    Parameters
    ----------
    times : numpy.ndarray
        The sample times (the mask's positions).
    mask : numpy.ndarray
        Booleans, one per time.

    Returns
    -------
    list of (int, int)
        ``(i0, i1)``, both inclusive, per run.

    Notes
    -----
    Vectorised with ``numpy.diff`` of the padded mask; the motion report turns the runs into
    flagged time spans.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.analysis import spans_where
    >>> spans_where(np.arange(6.0), np.array([0, 1, 1, 0, 1, 1], bool))
    [(1, 2), (4, 5)]
    """
    m = np.asarray(mask, bool)
    if not m.any():
        return []
    d = np.diff(np.concatenate([[0], m.astype(np.int8), [0]]))
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1) - 1
    return [(int(a), int(b)) for a, b in zip(starts, ends, strict=True)]


def robust_level(x: np.ndarray) -> tuple[float, float]:
    r"""The median and robust standard deviation of ``|x|``.

    Parameters
    ----------
    x : numpy.ndarray
        Values (non-finite ones ignored).

    Returns
    -------
    median : float
        The median of ``|x|``.
    sigma : float
        :math:`1.4826\,\mathrm{MAD}`, the median absolute deviation scaled to estimate a normal
        distribution's standard deviation.

    Notes
    -----
    Robust to the outliers it is used to find (a jerky frame among smooth ones), unlike the mean
    and standard deviation.

    References
    ----------
    .. [1] Rousseeuw, P. J. and C. Croux, "Alternatives to the median absolute deviation",
       *J. American Statistical Association* 88(424), pp. 1273-1283, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.analysis import robust_level
    >>> robust_level(np.array([1.0, 2, 3, 4, 100]))
    (3.0, 1.4826)
    """
    a = np.abs(np.asarray(x, dtype=float))
    a = a[np.isfinite(a)]
    if not len(a):
        return 0.0, 0.0
    med = float(np.median(a))
    return med, 1.4826 * float(np.median(np.abs(a - med)))


def frame_grid(clip: Clip, step: float = 1.0, frames: tuple[float, float] | None = None) -> np.ndarray:
    r"""The times of every ``step`` frames over a clip's keyed range, in the clip's unit.

    Parameters
    ----------
    clip : Clip
        The clip.
    step : float, default 1.0
        The grid step, frames.
    frames : (float, float), optional
        First and last frame (default the multiples of ``step`` within the keyed range).

    Returns
    -------
    numpy.ndarray
        The times, in frames or seconds as the clip is.

    Raises
    ------
    ValueError
        For a step <= 0.

    Notes
    -----
    The grid the motion report, the bake and the smoothing sample on: whole multiples of
    ``step``, so that frames of different clips line up.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.analysis import frame_grid
    >>> frame_grid(mc.Clip({"a": mc.Curve([mc.Key(0, 0.0), mc.Key(20, 1.0)])}), 5)
    array([ 0.,  5., 10., 15., 20.])
    """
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


def key_range(clip: Clip) -> tuple[float, float]:
    r"""The first and last key time over a clip's channels, without compiling them.

    Parameters
    ----------
    clip : Clip
        The clip.

    Returns
    -------
    (float, float)
        The range.

    Notes
    -----
    As :attr:`Clip.time_range`, but keyed and rotation channels answer from their keys (no
    handle resolution), so it is cheap on a clip just loaded.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] Flash, T. and N. Hogan, "The coordination of arm movements: an experimentally confirmed
       mathematical model", *J. Neuroscience* 5(7), pp. 1688-1703, 1985 (minimum jerk).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.analysis import key_range
    >>> key_range(mc.Clip({"a": mc.Curve([mc.Key(0, 0.0), mc.Key(20, 1.0)])}))
    (0.0, 20.0)
    """
    lo, hi = math.inf, -math.inf
    for ch in clip.channels.values():
        keys = getattr(ch, "keys", None)
        if keys is not None and len(keys) and hasattr(keys[0], "t"):
            a, b = float(keys[0].t), float(keys[-1].t)
        else:
            a, b = (float(x) for x in ch.piecewise.domain)
        lo, hi = min(lo, a), max(hi, b)
    return lo, hi

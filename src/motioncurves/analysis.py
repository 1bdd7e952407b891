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
    from .piecewise import SegmentTable

#: What the analyses take: a scalar channel (a Curve, a BSplineCurve, a quaternion's component) or
#: its engine segments.
Channel: TypeAlias = "ScalarChannel | Piecewise"

__all__ = [
    "Overshoot", "overshoots", "continuity_name", "derivative", "velocity", "acceleration", "jerk",
    "Extremum", "extrema", "KnotContinuity", "continuity", "Discontinuity", "discontinuities",
    "spans_where", "robust_level", "frame_grid", "key_range", "describe_clip",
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


# -------------------------------------------------------------------------------------------------
# a clip's facts, every channel at once (motioncurves info)
# -------------------------------------------------------------------------------------------------

#: Bézier and easing segments whose slope roots are searched in one batch (513 samples each)
_NUMERIC_CHUNK = 256


def describe_clip(clip: Clip) -> dict[str, Any]:
    r"""The facts ``motioncurves info`` prints about a clip: per channel its keys, ranges,
    extrapolation, continuity at every knot and overshoots.

    Parameters
    ----------
    clip : Clip
        The clip.

    Returns
    -------
    dict
        ``{"fps", "time_unit", "channels": {NAME: facts}}``. A keyed channel's facts are ``kind``
        (``keys``), ``keys`` (the count), ``time_range`` (first and last key), ``interps`` (the
        interpolations of its segments, sorted), ``value_range`` (minimum and maximum over the
        keyed range), ``pre`` and ``post`` (extrapolation modes), ``extrapolation`` (as the file
        format writes them), ``unit`` (where set), ``continuity`` (``{"t", "class"}`` at every
        interior knot, :func:`continuity_name`) and ``overshoot`` (:meth:`Overshoot.to_dict`
        of each overshooting segment); a B-spline channel has ``control_points`` and its domain
        instead of keys and interpolations; a rotation channel only ``kind`` (``quaternion``),
        ``keys`` and ``time_range``.

    Notes
    -----
    The facts are those of :meth:`Piecewise.value_range`, :meth:`Piecewise.continuity` (up to
    C2) and :func:`overshoots` on each channel's engine segments, number for number, but
    computed for every channel of the clip's engine table (:attr:`Clip.table`) at once: the
    slope roots of all polynomial segments in one batch of companion matrices, those of Bézier
    and easing segments on one sample grid, the one-sided limits at every knot and the
    evaluations by the engine's reference path, and the per-channel reductions (ranges, means,
    spans, de-duplication) as array operations; key counts and interpolations come from the
    key columns (:func:`motioncurves.columns.table_of`), without making key objects. The
    continuity test at a knot compares the jump of the k-th derivative with ``1e-9`` times the
    larger of its one-sided limits and the channel's value span over the mean segment length to
    the k-th power.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (continuity at knots, overshoot, velocity, acceleration and jerk).
    .. [2] NumPy, ``numpy.ufunc.reduceat``,
       https://numpy.org/doc/stable/reference/generated/numpy.ufunc.reduceat.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.analysis import describe_clip
    >>> facts = describe_clip(mc.load_example("bouncing_ball"))
    >>> ty = facts["channels"]["ball.ty"]
    >>> ty["keys"], ty["value_range"], ty["continuity"][0]
    (9, [0.0, 2.0], {'t': 12.0, 'class': 'C0'})
    """
    from .curve import Curve
    from .format import extrapolation_to_json
    from .quaternion import QuaternionCurve

    table = clip.table
    seg = _table_facts(table) if table is not None else None
    curves = [ch for ch in clip.channels.values() if isinstance(ch, Curve)]
    counts, first, last, interps = _key_facts(curves)
    chans: dict[str, Any] = {}
    i = j = 0  # the row of the engine table, the index among the keyed curves
    for name, ch in clip.channels.items():
        if isinstance(ch, QuaternionCurve):
            chans[name] = {"kind": "quaternion", "keys": len(ch.keys),
                           "time_range": [ch.keys[0].t, ch.keys[-1].t]}
            continue
        assert seg is not None  # (a scalar channel: the clip has a table)
        d: dict[str, Any] = {"kind": "keys" if isinstance(ch, Curve) else "bspline"}
        if isinstance(ch, Curve):
            d["keys"] = counts[j]
            d["time_range"] = [first[j], last[j]]
            d["interps"] = list(interps[j])
            j += 1
        else:
            d["control_points"] = len(ch.control)
            d["time_range"] = [seg.domain_lo[i], seg.domain_hi[i]]
        d["value_range"] = [seg.value_lo[i], seg.value_hi[i]]
        d["pre"], d["post"] = ch.pre.mode, ch.post.mode
        d["extrapolation"] = {"pre": extrapolation_to_json(ch.pre), "post": extrapolation_to_json(ch.post)}
        if getattr(ch, "unit", None):
            d["unit"] = ch.unit
        a, b = seg.knot_offsets[i], seg.knot_offsets[i + 1]
        d["continuity"] = [{"t": t, "class": c} for t, c in zip(seg.knot_t[a:b], seg.knot_class[a:b], strict=True)]
        d["overshoot"] = seg.overshoots.get(i, [])
        chans[name] = d
        i += 1
    return {"fps": clip.fps, "time_unit": clip.time_unit, "channels": chans}


@dataclass
class _Facts:
    """Per channel of an engine table, as Python numbers: what :func:`describe_clip` reports."""

    domain_lo: list[float]
    domain_hi: list[float]
    value_lo: list[float]
    value_hi: list[float]
    knot_offsets: list[int]  # channel c's interior knots are knot_t[knot_offsets[c]:knot_offsets[c + 1]]
    knot_t: list[float]
    knot_class: list[str]
    overshoots: dict[int, list[dict[str, Any]]]  # by channel, in segment order


def _table_facts(table: SegmentTable, tol: float = 1e-9) -> _Facts:
    """Value ranges, continuity (to C2) and overshoots of every channel of ``table`` at once.

    Each step is the per-channel one of :meth:`Piecewise.value_range`,
    :meth:`Piecewise.continuity` and :func:`overshoots` (operation for operation, so that the
    numbers agree bit for bit), on flat arrays with a channel index instead of one channel."""
    from .piecewise import _evaluate_pairs, _evaluate_table_segments, _locate

    C = table.n_channels
    so = np.asarray(table.seg_offsets, dtype=np.int64)
    nseg = np.diff(so)
    S = int(so[-1])
    bo = np.asarray(table.break_offsets, dtype=np.int64)
    breaks = table.breaks
    seg_ch = np.repeat(np.arange(C, dtype=np.int64), nseg)
    seg_idx = np.arange(S, dtype=np.int64)
    left = breaks[seg_idx + seg_ch]  # each segment's breakpoints
    right = breaks[seg_idx + seg_ch + 1]
    widths = right - left
    lo, hi = np.asarray(table.t_first), np.asarray(table.t_last)

    def value(ch: np.ndarray, t: np.ndarray, d: int) -> np.ndarray:
        """Channel ch[i] at t[i], as the channel's own call gives it (the reference path)."""
        return _evaluate_pairs(table, ch, t, d) if len(t) else np.zeros(0)

    def segment(s: np.ndarray, t: np.ndarray, d: int) -> np.ndarray:
        """Segment s[i] at t[i] (a one-sided limit at a breakpoint)."""
        return _evaluate_table_segments(table, s, t, d, seg_ch[s]) if len(t) else np.zeros(0)

    # interior knots: between segment kl (ending there) and kl + 1 of the same channel
    last = np.zeros(S, bool)
    last[so[1:] - 1] = True
    kl = np.flatnonzero(~last)
    kr = kl + 1
    kch = seg_ch[kl]
    kt = right[kl]

    # -- continuity (Piecewise.continuity, max_order=2) -----------------------------------------
    bch = np.asarray(table.break_channel, dtype=np.int64)
    at_breaks = value(bch, breaks, 0)
    span = np.maximum.reduceat(at_breaks, bo[:-1]) - np.minimum.reduceat(at_breaks, bo[:-1])
    span = np.where(span == 0, 1.0, span)  # (float(np.ptp(values)) or 1.0)
    hmean = np.ones(C)
    for n in np.unique(nseg[nseg >= 2]).tolist():  # np.mean of equal-length rows: the 1-D mean's digits
        rows = np.flatnonzero(nseg == n)
        hmean[rows] = widths[so[rows][:, None] + np.arange(n)].mean(axis=1)
    # span / hmean**d; the square as Python's float power (C pow) computes it, not numpy's x*x
    floor = [span, span / hmean, span / np.array([h ** 2 for h in hmean.tolist()])]
    order = np.full(len(kt), 2, dtype=np.int64)
    decided = np.zeros(len(kt), bool)
    limits = []
    for d in range(3):
        lft, rgt = segment(kl, kt, d), segment(kr, kt, d)
        if d == 0:  # the right value at a knot with a knot value (a step-next key) is that value
            kv = table.knot_values[kr]
            rgt = np.where(np.isfinite(kv), kv, rgt)
        limits.append((lft, rgt))
        scale = np.maximum(np.maximum(np.abs(lft), np.abs(rgt)), floor[d][kch])
        jump = ~(np.abs(lft - rgt) <= tol * scale)
        order[jump & ~decided] = d - 1
        decided |= jump

    # -- extrema (Piecewise.extrema) ------------------------------------------------------------
    r, rch = _slope_roots(table, seg_ch, left, right, value)
    eps = 1e-9 * np.maximum(1.0, hi - lo)
    top = np.nextafter(hi, -np.inf)
    if len(r):
        d_left = value(rch, np.maximum(r - eps[rch], lo[rch]), 1)
        d_right = value(rch, np.minimum(r + eps[rch], top[rch]), 1)
        keep = np.sign(d_left) * np.sign(d_right) < 0
        r, rch = r[keep], rch[keep]
    h = 1e-4
    with np.errstate(invalid="ignore"):
        at_left, at_right = limits[0]
        before = value(kch, kt - h * widths[kl], 0)
        after = value(kch, kt + h * widths[kr], 0)
        scale = np.maximum(np.abs(at_left), np.abs(at_right)) + 1.0
        continuous = np.abs(at_left - at_right) <= 1e-12 * scale
        corner = continuous & (((at_left > before) & (at_right > after)) | ((at_left < before) & (at_right < after)))
    ct, cch = kt[corner], kch[corner]
    if len(r) and len(ct):  # a knot the root finder found already (within eps)
        near = _nearest(cch, ct, rch, r) <= eps[cch]
        keep = _nearest(rch, r, cch[near], ct[near]) > eps[rch]
        r, rch = r[keep], rch[keep]
    every = np.arange(C, dtype=np.int64)
    t_ext, t_ch = _unique_per_channel(np.concatenate([lo, r, ct, top]), np.concatenate([every, rch, cch, every]))
    v_ext = value(t_ch, t_ext, 0)

    # -- value range (Piecewise.value_range) ----------------------------------------------------
    kvals = table.knot_values
    fin = np.isfinite(kvals)
    allv = np.concatenate([v_ext, at_breaks, kvals[fin]])
    allc = np.concatenate([t_ch, bch, seg_ch[fin]])
    o = np.argsort(allc, kind="stable")
    starts = np.searchsorted(allc[o], every)
    vmin = np.minimum.reduceat(allv[o], starts)
    vmax = np.maximum.reduceat(allv[o], starts)

    # -- overshoots (analysis.overshoots) -------------------------------------------------------
    ends_l = value(seg_ch, left, 0)
    ends_r = segment(seg_idx, right, 0)  # the value arriving at each segment's right end
    seg_lo, seg_hi = np.minimum(ends_l, ends_r), np.maximum(ends_l, ends_r)
    first_seg = so[:-1]
    ospan = np.maximum(np.maximum.reduceat(ends_l, first_seg), np.maximum.reduceat(ends_r, first_seg)) \
        - np.minimum(np.minimum.reduceat(ends_l, first_seg), np.minimum.reduceat(ends_r, first_seg))
    ospan = np.where(ospan == 0, 1.0, ospan)
    s_ext = _locate(table, t_ch, t_ext) if len(t_ext) else np.zeros(0, np.int64)
    amount = np.maximum(v_ext - seg_hi[s_ext], seg_lo[s_ext] - v_ext)
    cand = np.flatnonzero((t_ext > left[s_ext]) & (t_ext < right[s_ext]) & (amount > tol * ospan[t_ch]))
    # per segment its largest excursion (the earliest of equal ones), in segment order
    cand = cand[np.lexsort((cand, -amount[cand], s_ext[cand]))]
    cand = cand[np.concatenate([[True], s_ext[cand][1:] != s_ext[cand][:-1]])] if len(cand) else cand
    overs: dict[int, list[dict[str, Any]]] = {}
    for c, s, t, v, a, b, x in zip(t_ch[cand].tolist(), (s_ext[cand] - so[t_ch[cand]]).tolist(),
                                   t_ext[cand].tolist(), v_ext[cand].tolist(), seg_lo[s_ext[cand]].tolist(),
                                   seg_hi[s_ext[cand]].tolist(), amount[cand].tolist(), strict=True):
        overs.setdefault(c, []).append(Overshoot(s, t, v, a, b, x).to_dict())

    names = np.array([continuity_name(k) for k in range(-1, 3)], dtype=object)
    koff = np.zeros(C + 1, np.int64)
    np.cumsum(np.maximum(nseg - 1, 0), out=koff[1:])
    return _Facts(lo.tolist(), hi.tolist(), vmin.tolist(), vmax.tolist(), koff.tolist(), kt.tolist(),
                  names[order + 1].tolist(), overs)


def _slope_roots(table: SegmentTable, seg_ch: np.ndarray, left: np.ndarray, right: np.ndarray,
                 value: Any) -> tuple[np.ndarray, np.ndarray]:
    """Every channel's sorted distinct zeros of the slope in its domain (``Piecewise._roots(0, 1)``):
    times and channels, sorted by channel and time."""
    from .piecewise import POLY, _poly_derivative_rows, _real_roots_rows

    times: list[np.ndarray] = []
    chans: list[np.ndarray] = []
    kinds = table.kinds
    poly = np.flatnonzero(kinds == POLY)
    if len(poly):  # companion-matrix eigenvalues of the derivative rows
        c = _poly_derivative_rows(table.coef[poly], 1)
        u = _real_roots_rows(c, 0.0, right[poly] - left[poly])
        times.append((left[poly][:, None] + u).ravel())
        chans.append(np.repeat(seg_ch[poly], u.shape[1]))
    other = np.flatnonzero(kinds != POLY)  # Bézier and easing: sign changes on 513 samples, bisection
    m = 512
    s = np.linspace(0.0, 1.0, m + 1)
    for i0 in range(0, len(other), _NUMERIC_CHUNK):
        segs = other[i0:i0 + _NUMERIC_CHUNK]
        ts = left[segs][:, None] + (right[segs] - left[segs])[:, None] * s[None, :]
        ts[:, -1] = np.nextafter(right[segs], -np.inf)
        f = value(np.repeat(seg_ch[segs], m + 1), ts.ravel(), 1).reshape(ts.shape) - 0.0
        lo_i, hi_i = np.nonzero((f[:, :-1] == 0) | (np.sign(f[:, :-1]) * np.sign(f[:, 1:]) < 0))
        ch = seg_ch[segs][lo_i]
        lo, hi, flo = ts[lo_i, hi_i], ts[lo_i, hi_i + 1], f[lo_i, hi_i]
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            fm = value(ch, mid, 1) - 0.0
            on_left = np.sign(fm) == np.sign(flo)
            lo = np.where(on_left, mid, lo)
            flo = np.where(on_left, fm, flo)
            hi = np.where(on_left, hi, mid)
        times.append(np.where(f[lo_i, hi_i] == 0, ts[lo_i, hi_i], 0.5 * (lo + hi)))
        chans.append(ch)
    r = np.concatenate(times) if times else np.zeros(0)
    rc = np.concatenate(chans) if chans else np.zeros(0, np.int64)
    fin = np.isfinite(r)
    r, rc = r[fin], rc[fin]
    o = np.lexsort((r, rc))
    r, rc = r[o], rc[o]
    if len(r) > 1:  # roots closer than 1e-12 of the channel's time scale are one
        bo = np.asarray(table.break_offsets, dtype=np.int64)
        scale = np.maximum(1.0, np.maximum.reduceat(np.abs(table.breaks), bo[:-1]))
        keep = np.concatenate([[True], (rc[1:] != rc[:-1]) | (np.diff(r) > 1e-12 * scale[rc[1:]])])
        r, rc = r[keep], rc[keep]
    return r, rc


def _nearest(q_ch: np.ndarray, q: np.ndarray, p_ch: np.ndarray, p: np.ndarray) -> np.ndarray:
    """For each query q[i], the distance ``abs(q[i] - p[j])`` to the nearest p[j] of the same
    channel (inf if there is none); ``p`` sorted by channel, then value."""
    out = np.full(len(q), np.inf)
    if not len(p) or not len(q):
        return out
    values = np.unique(np.concatenate([q, p]))  # exact ranks: (channel, rank) keys sort as (channel, value)
    width = np.int64(len(values) + 1)
    pk = p_ch * width + np.searchsorted(values, p)
    qk = q_ch * width + np.searchsorted(values, q)
    pos = np.searchsorted(pk, qk)
    for cand in (pos - 1, pos):
        ok = (cand >= 0) & (cand < len(p))
        cand = np.clip(cand, 0, len(p) - 1)
        ok &= p_ch[cand] == q_ch
        out = np.where(ok, np.minimum(out, np.abs(q - p[cand])), out)
    return out


def _unique_per_channel(t: np.ndarray, ch: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each channel's distinct times, sorted (``np.unique`` per channel), channels in order."""
    o = np.lexsort((t, ch))
    t, ch = t[o], ch[o]
    keep = np.concatenate([[True], (ch[1:] != ch[:-1]) | (t[1:] != t[:-1])])
    return t[keep], ch[keep]


def _key_facts(curves: Sequence[Any]) -> tuple[list[int], list[float], list[float], list[tuple[str, ...]]]:
    """Key counts, first and last key times, and the sorted interpolations of the segments (every
    key's but the last) of keyed curves, from their key columns."""
    from .columns import table_of
    from .keys import INTERPS

    n = len(curves)
    counts = np.zeros(n, np.int64)
    first, last = np.zeros(n), np.zeros(n)
    present = np.zeros((n, len(INTERPS)), bool)
    plain = [i for i, c in enumerate(curves) if c.inner_loop is None]
    if plain:
        kt = table_of([curves[i] for i in plain])
        ko = np.asarray(kt.key_offsets, dtype=np.int64)
        rows = np.asarray(plain, dtype=np.int64)
        counts[rows] = np.diff(ko)
        first[rows], last[rows] = kt.t[ko[:-1]], kt.t[ko[1:] - 1]
        inner = np.ones(int(ko[-1]), bool)
        inner[ko[1:] - 1] = False  # the last key starts no segment
        key_row = np.repeat(rows, np.diff(ko))
        present[key_row[inner], kt.interp[inner]] = True
    code = {name: k for k, name in enumerate(INTERPS)}
    for i, c in enumerate(curves):
        if c.inner_loop is not None:  # (its keys as given, the loop not written out)
            cols = c.columns
            counts[i], first[i], last[i] = len(cols.t), cols.t[0], cols.t[-1]
            present[i, [code[x] for x in cols.interp[:-1]]] = True
    alpha = sorted(range(len(INTERPS)), key=INTERPS.__getitem__)
    kinds, which = np.unique(present[:, alpha], axis=0, return_inverse=True)
    sets = [tuple(INTERPS[alpha[k]] for k in np.flatnonzero(row)) for row in kinds]
    return counts.tolist(), first.tolist(), last.tolist(), [sets[w] for w in np.ravel(which).tolist()]

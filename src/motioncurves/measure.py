"""Honest errors: the largest difference between two channels, measured on the continuous curve.

Every lossy operation (fit, simplify, bake, every writer and conversion) reports the error a
reader of its output really sees. That error is a *measurement* of

.. math::

    E = \\max_{t \\in G} |a(t) - b(t)|

(for rotation channels the angle :math:`2\\arccos|\\langle q_a(t), q_b(t)\\rangle|`) over the grid
:math:`G` given by :func:`dense_times`:

* every breakpoint (key, seam) of **either** channel, so an output's own extra knots (a ramp that
  replaces a jump, a resampled key) are visited;
* in every interval between consecutive breakpoints of the union, ``per`` (>= 8) evenly spaced
  points, plus two points a relative ``1e-9`` of the interval inside each end (the one-sided
  limits, where a jump or a ramp lives);
* every repetition boundary of a cycling side and the same grid mapped into the first two
  repetitions on each side (reflected too, for ``oscillate``); with a ``count``, also the last
  two counted repetitions and two periods of what lies beyond them;
* for ``constant``/``linear`` sides, two spans of the keyed range beyond each end.

The grid never depends on the output alone: it is built from the input's and the output's
breakpoints together, so a writer cannot hide an error between points it chose itself.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np

from .extrapolation import CYCLIC_MODES, Extrapolation

if TYPE_CHECKING:
    from .clip import ScalarChannel
    from .piecewise import Piecewise
    from .quaternion import QuaternionComponent, QuaternionCurve

#: What is measured: a scalar channel (Curve, BSplineCurve), a QuaternionCurve, engine segments,
#: or a reader's evaluator (a callable of an array of times; it contributes no breakpoints).
Measurable: TypeAlias = ("ScalarChannel | QuaternionCurve | QuaternionComponent | Piecewise"
                         " | Callable[[np.ndarray], np.ndarray]")

__all__ = ["Deviation", "dense_times", "breaks_of", "deviation", "angle_deviation", "PER_INTERVAL"]

#: points per interval of the union of breakpoints (the rule asks for at least 8)
PER_INTERVAL = 8
#: one-sided limit offset, relative to the interval's length
_LIMIT = 1e-9
#: periods of each extrapolation side that are measured
PERIODS = 2


@dataclass(frozen=True, slots=True)
class Deviation:
    """A measured error: the largest difference, where it occurs, and how many times were measured.

    Parameters
    ----------
    value : float
        The largest difference (``inf`` where one side evaluated to NaN or infinity).
    at : float
        The time where it occurs (NaN when nothing was measured).
    points : int
        The number of times measured.

    Notes
    -----
    ``float(d)`` is ``d.value``, so a deviation compares with a tolerance directly.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> from motioncurves.measure import Deviation
    >>> d = Deviation(0.25, 12.0, 400)
    >>> float(d) <= 0.5
    True
    """

    value: float
    at: float
    points: int

    def __float__(self) -> float:
        return self.value


def breaks_of(channel: Measurable) -> np.ndarray:
    """The breakpoints of a channel: its key times, or its engine breakpoints.

    Parameters
    ----------
    channel : Curve, BSplineCurve, QuaternionCurve or Piecewise
        Anything with a ``piecewise`` (its breakpoints) or ``times`` (key times); a curve's inner
        loop is written out first.

    Returns
    -------
    numpy.ndarray
        The breakpoints, increasing, shape ``(n,)``.

    Raises
    ------
    TypeError
        When the channel has neither.

    Notes
    -----
    A keyed curve's engine breakpoints are its key times plus the knots that compiling adds
    (none for keys; an inner loop's copies), so both readings agree for every channel kind.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.measure import breaks_of
    >>> breaks_of(mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)]))
    array([ 0., 10.])
    """
    expanded = getattr(channel, "expanded", None)
    if expanded is not None and getattr(channel, "inner_loop", None) is not None:
        channel = expanded
    pw = getattr(channel, "piecewise", None)
    if pw is not None:
        return np.asarray(pw.breaks, dtype=float)
    times = getattr(channel, "times", None)
    if times is not None:
        return np.asarray(times, dtype=float)
    raise TypeError(f"cannot find the breakpoints of {type(channel).__name__}")


def _sides(channel: Any) -> tuple[Extrapolation, Extrapolation]:
    pre, post = getattr(channel, "pre", None), getattr(channel, "post", None)
    return (pre if isinstance(pre, Extrapolation) else Extrapolation(),
            post if isinstance(post, Extrapolation) else Extrapolation())


def _interval_grid(b: np.ndarray, per: int) -> np.ndarray:
    if len(b) < 2:
        return b.copy()
    h = np.diff(b)
    s = np.concatenate([np.arange(per) / per, [_LIMIT, 1.0 - _LIMIT]])
    inner = (b[:-1, None] + h[:, None] * s[None, :]).ravel()
    return np.concatenate([inner, b])


def _repetitions(count: int | None) -> list[int]:
    """Which repetitions (1 = nearest the keys) a cycling side is measured in."""
    if count is None:
        return list(range(1, PERIODS + 1))
    reps = set(range(1, min(count, PERIODS) + 1)) | set(range(max(1, count - PERIODS + 1), count + 1))
    return sorted(reps)


def dense_times(*channels: Measurable, per: int = PER_INTERVAL, times: Iterable[float] | None = None) -> np.ndarray:
    r"""The sorted, unique times where ``channels`` (input first, then outputs) are compared.

    Parameters
    ----------
    *channels : Curve, BSplineCurve, QuaternionCurve, Piecewise or callable
        The input channel first, then its outputs. Plain callables (a reader's evaluator)
        contribute no breakpoints and are skipped.
    per : int, default 8
        Evenly spaced points per interval of the union of breakpoints (at least 8).
    times : iterable of float, optional
        Times to add (a sampling grid, the frames a file stores).

    Returns
    -------
    numpy.ndarray
        Sorted unique finite times, shape ``(m,)``.

    Raises
    ------
    ValueError
        For ``per < 8`` or no channel.
    TypeError
        When the first channel is not a curve (it sets the periods of the extrapolation).

    Notes
    -----
    With :math:`b_0 < \dots < b_n` the union of every channel's breakpoints, the grid holds each
    :math:`b_i`, the points :math:`b_i + (k/p)(b_{i+1} - b_i)` for :math:`k < p`, and
    :math:`b_i + \epsilon h_i`, :math:`b_{i+1} - \epsilon h_i` with :math:`\epsilon = 10^{-9}`
    (the one-sided limits); then, per side and channel, the keyed part of that grid shifted into
    the first two repetitions (reflected for ``oscillate``; the last two and two periods beyond
    for a counted cycle), or two spans of the keyed range beyond the end for ``constant`` and
    ``linear``. The period is the input's keyed span. See the module docstring.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.measure import dense_times
    >>> a = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)], post="cycle")
    >>> t = dense_times(a)
    >>> bool(t.min() <= -20 and t.max() >= 30 and 10 in t)
    True
    """
    if per < 8:
        raise ValueError(f"per must be at least 8 points per interval, got {per}")
    if not channels:
        raise ValueError("dense_times needs at least one channel")
    # a plain function (a reader's evaluator) has no breakpoints of its own
    known = [c for c in channels if hasattr(c, "piecewise") or hasattr(c, "times")]
    if not known or known[0] is not channels[0]:
        raise TypeError("dense_times needs the input channel (a curve) first")
    channels = tuple(known)
    all_b = np.unique(np.concatenate([breaks_of(c) for c in channels]))
    all_b = all_b[np.isfinite(all_b)]
    lo0, hi0 = (float(x) for x in (breaks_of(channels[0])[[0, -1]]))
    grid = _interval_grid(all_b, per)
    inside = grid[(grid >= lo0) & (grid <= hi0)]
    span = hi0 - lo0
    period = span if span > 0 else 1.0
    extra: list[np.ndarray] = [grid]
    base = inside if len(inside) > 1 else np.linspace(lo0, lo0 + period, 4 * per + 1)
    for ch in channels:
        pre, post = _sides(ch)
        for side, ext in (("pre", pre), ("post", post)):
            sign = -1.0 if side == "pre" else 1.0
            anchor = lo0 if side == "pre" else hi0
            if ext.mode in CYCLIC_MODES and span > 0:
                reps = _repetitions(ext.count)
                for k in reps:
                    shifted = base + sign * k * period
                    extra.append(shifted)
                    if ext.mode == "oscillate":
                        extra.append((lo0 + hi0) - base + sign * (k - 1) * period + sign * period)
                    extra.append(np.array([anchor + sign * k * period]))
                if ext.count is not None:
                    end = anchor + sign * ext.count * period
                    extra.append(end + sign * np.linspace(0.0, PERIODS * period, 4 * per + 1))
            else:
                extra.append(anchor + sign * np.linspace(0.0, PERIODS * period, 4 * per + 1))
                extra.append(anchor + sign * (base - lo0) * PERIODS)
    if times is not None:
        extra.append(np.asarray(list(times), dtype=float).ravel())
    out = np.unique(np.concatenate(extra))
    return np.asarray(out[np.isfinite(out)])


def _argmax(err: np.ndarray, t: np.ndarray) -> Deviation:
    if not len(err):
        return Deviation(0.0, float("nan"), 0)
    bad = ~np.isfinite(err)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        return Deviation(float("inf"), float(t[i]), len(t))
    i = int(np.argmax(err))
    return Deviation(float(err[i]), float(t[i]), len(t))


def _values(channel: Any, t: np.ndarray) -> np.ndarray:
    return np.asarray(channel(t), dtype=float).reshape(-1)


def deviation(reference: Measurable, candidate: Measurable, times: np.ndarray | None = None, *,
              per: int = PER_INTERVAL, chunk: int = 1 << 20) -> Deviation:
    r"""The largest difference between two channels, measured on the dense grid.

    Parameters
    ----------
    reference : Curve, BSplineCurve, Piecewise or callable
        The input: anything callable on an array of times.
    candidate : Curve, BSplineCurve, Piecewise or callable
        The output to measure (a curve read back, a reader's evaluator wrapped in a function).
    times : numpy.ndarray, optional
        The times to compare at (default: :func:`dense_times` of both).
    per : int, default 8
        Points per interval of the default grid.
    chunk : int, default 2**20
        Times evaluated per call (bounds the memory).

    Returns
    -------
    Deviation
        The largest :math:`|a(t) - b(t)|`, where, and over how many times.

    Notes
    -----
    :math:`E = \max_{t \in G} |a(t) - b(t)|`. A NaN or infinite difference counts as infinite: a
    reader that evaluates to NaN where the input has a value is infinitely wrong.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.measure import deviation
    >>> a = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    >>> b = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)])
    >>> d = deviation(a, b)
    >>> round(d.value, 4), d.at in (2.5, 7.5), d.points  # symmetric: rounding picks one of the two
    (0.0938, True, 79)

    The true maximum, 0.0962 at :math:`t = 10(1/2 - \sqrt{3}/6)`, lies between grid points; a
    finer grid approaches it:

    >>> round(deviation(a, b, per=256).value, 4)
    0.0962
    """
    t = dense_times(reference, candidate, per=per) if times is None else np.asarray(times, float).ravel()
    best = Deviation(0.0, float("nan"), 0)
    for s in range(0, len(t), chunk):
        tt = t[s:s + chunk]
        d = _argmax(np.abs(_values(reference, tt) - _values(candidate, tt)), tt)
        if d.value > best.value or best.points == 0:
            best = Deviation(d.value, d.at, best.points + d.points)
        else:
            best = Deviation(best.value, best.at, best.points + d.points)
    return best


def angle_deviation(reference: Measurable, candidate: Measurable, times: np.ndarray | None = None, *,
                    per: int = PER_INTERVAL) -> Deviation:
    r"""The largest rotation angle (radians) between two rotation channels, on the dense grid.

    Parameters
    ----------
    reference, candidate : QuaternionCurve or callable
        Rotation channels: a :class:`~motioncurves.quaternion.QuaternionCurve` (its
        ``evaluate`` gives shape ``(4, n)``) or a callable giving unit quaternions of shape
        ``(n, 4)``.
    times : numpy.ndarray, optional
        The times to compare at (default: :func:`dense_times` of both).
    per : int, default 8
        Points per interval of the default grid.

    Returns
    -------
    Deviation
        The largest angle in radians, where, and over how many times.

    Notes
    -----
    The angle between unit quaternions :math:`p, q` is :math:`2 \arccos |p \cdot q|`, computed
    as :math:`4 \arcsin(|p - q'| / 2)` with :math:`q'` the sign of :math:`q` in :math:`p`'s
    hemisphere (accurate for small angles); :math:`q` and :math:`-q` are the same rotation.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.
    .. [2] Shoemake, K., "Animating rotation with quaternion curves", SIGGRAPH 1985.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.quaternion import QuaternionCurve, quaternion_keys
    >>> from motioncurves.measure import angle_deviation
    >>> half = np.sqrt(0.5)
    >>> a = QuaternionCurve(quaternion_keys([(0, [0, 0, 0, 1]), (10, [0, 0, half, half])], "linear"))
    >>> b = QuaternionCurve(quaternion_keys([(0, [0, 0, 0, 1]), (10, [0, 0, half, half])], "constant"))
    >>> round(float(np.degrees(angle_deviation(a, b).value)), 6)
    90.0
    """
    from .quaternion import rotation_angle

    t = dense_times(reference, candidate, per=per) if times is None else np.asarray(times, float).ravel()

    def quats(ch: Any) -> np.ndarray:
        if hasattr(ch, "evaluate"):  # a QuaternionCurve: shape (4, n)
            return np.asarray(ch.evaluate(t), dtype=float).T
        return np.asarray(ch(t), dtype=float).reshape(len(t), 4)

    return _argmax(np.asarray(rotation_angle(quats(reference), quats(candidate)), float), t)

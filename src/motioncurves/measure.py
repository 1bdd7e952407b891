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

A grid alone reports a little less than the supremum when a peak of :math:`|a - b|` lies between
two of its points (a smooth peak of width :math:`h` seen at spacing :math:`h/8` loses up to about
1 %). So every local maximum of the grid's difference that matters (:func:`peaks`) is refined by a
bounded search inside its two neighbours (:func:`refine`, Chandrupatla's bracketing minimiser,
``scipy.optimize.elementwise.find_minimum``, vectorised over all the candidates at once): the
reported figure is the supremum to about ``1e-10`` of its value.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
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

__all__ = ["Deviation", "dense_times", "breaks_of", "deviation", "angle_deviation", "angle_deviations",
           "PER_INTERVAL", "peaks", "refine", "refine_many", "peaks_rows", "refine_rows", "noise_floor", "NOISE"]

#: points per interval of the union of breakpoints (the rule asks for at least 8)
PER_INTERVAL = 8
#: one-sided limit offset, relative to the interval's length
_LIMIT = 1e-9
#: periods of each extrapolation side that are measured
PERIODS = 2
#: a grid peak is refined when it is at least this share of the largest difference (or of the floor)
PEAK_SHARE = 0.5
#: at most this many peaks are refined per measurement (the largest first)
PEAKS = 512
#: relative tolerance of a refined peak's value
PEAK_RTOL = 1e-10
#: float noise: a difference below this share of the channels' magnitude (the largest absolute value) is
#: rounding (two evaluation paths of one curve differ by a few units in the last place) and is not
#: refined; :func:`noise_floor`
NOISE = 2.0 ** -36


def noise_floor(*values: np.ndarray | Sequence[float] | float) -> float:
    r"""The float-noise floor of a difference between channels with these values.

    Parameters
    ----------
    *values : array_like
        The channels' values (on the measure's grid).

    Returns
    -------
    float
        :data:`NOISE` times the largest finite magnitude among them (0 for channels that are
        identically zero).

    Notes
    -----
    Two evaluations of one curve by different paths (a file's reader, re-solved handles) differ by
    a few units in the last place of the values, :math:`\approx 2^{-52} |v|` per operation;
    :math:`2^{-36} \max |v|` leaves room for the few hundred operations of a Bezier solve. A
    difference below it is rounding: not refined, and reported as exact by ``simplify``.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> from motioncurves.measure import noise_floor
    >>> noise_floor([0.0, 360.0], [-1.0]) == 360 * 2.0 ** -36
    True
    """
    m = 0.0
    for v in values:
        a = np.abs(np.asarray(v, dtype=float))
        a = a[np.isfinite(a)]
        if a.size:
            m = max(m, float(a.max()))
    return NOISE * m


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


def peaks(t: np.ndarray, err: np.ndarray, *, keep: np.ndarray | None = None, floor: float | None = None,
          share: float = PEAK_SHARE, top: int = PEAKS, noise: float = 0.0) -> np.ndarray:
    r"""The grid indices of the local maxima of a difference worth refining.

    Parameters
    ----------
    t : numpy.ndarray
        The grid, sorted, shape ``(n,)``.
    err : numpy.ndarray
        The difference at each grid time, shape ``(n,)``.
    keep : numpy.ndarray, optional
        A boolean mask: only these times are candidates, and the largest difference among them sets
        the threshold (a writer's measure away from single instants).
    floor : float, optional
        A tolerance: peaks of at least ``share * floor`` are refined too (they might cross it).
    share : float, default 0.5
        The share of the largest difference (or of ``floor``) a peak must reach.
    top : int, default 512
        At most this many, the largest first.
    noise : float, default 0
        Peaks at or below this (float noise, :func:`noise_floor`) are not refined.

    Returns
    -------
    numpy.ndarray
        Indices ``i`` with ``0 < i < n - 1``, finite ``err[i-1:i+2]``, ``err[i] >= err[i-1]``,
        ``err[i] >= err[i+1]`` (one strictly) and ``err[i] >= share * min(E, floor)``, where
        :math:`E` is the largest kept difference.

    Notes
    -----
    The three times :math:`t_{i-1} < t_i < t_{i+1}` bracket a local maximum of the continuous
    difference when it is continuous there: the bracket a bounded search needs. A peak lower than
    half the largest cannot overtake it unless the difference more than doubles within an eighth of
    an interval, which only happens at breakpoints, and those are grid times.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.measure import peaks
    >>> peaks(np.arange(6.0), np.array([0.0, 1.0, 0.5, 0.2, 0.9, 0.0]))
    array([1, 4])
    """
    rows, idx = peaks_rows(t, np.asarray(err, dtype=float)[None, :], keep=None if keep is None else
                           np.asarray(keep, bool)[None, :], floor=None if floor is None else np.array([floor]),
                           share=share, top=top, noise=np.array([noise]))
    return idx


def peaks_rows(t: np.ndarray, err: np.ndarray, *, keep: np.ndarray | None = None, floor: np.ndarray | None = None,
               share: float = PEAK_SHARE, top: int = PEAKS,
               noise: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """:func:`peaks` of every row of ``err`` (one channel per row) at once.

    Parameters
    ----------
    t : numpy.ndarray
        The grid, sorted, shape ``(n,)``.
    err : numpy.ndarray
        The differences, shape ``(C, n)``.
    keep : numpy.ndarray, optional
        Boolean, the shape of ``err``: the candidate times of each row.
    floor : numpy.ndarray, optional
        One tolerance per row (NaN for none).
    share : float, default 0.5
        As in :func:`peaks`.
    top : int, default 512
        At most this many per row, the largest first.
    noise : numpy.ndarray, optional
        One float-noise floor per row (:func:`noise_floor`).

    Returns
    -------
    rows, idx : numpy.ndarray
        The row and grid index of each peak, sorted by row then time.

    Notes
    -----
    The rule of :func:`peaks`, row by row, in array operations over all rows.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.measure import peaks_rows
    >>> peaks_rows(np.arange(5.0), np.array([[0, 1, 0, 2, 0], [0, 0, 3, 0, 0]], float))
    (array([0, 0, 1]), array([1, 3, 2]))
    """
    t = np.asarray(t, dtype=float)
    err = np.asarray(err, dtype=float)
    C, n = err.shape
    none = np.zeros(0, np.int64)
    if n < 3 or C == 0:
        return none, none
    ok = np.isfinite(err)
    kept = ok if keep is None else ok & np.asarray(keep, bool)
    largest = np.max(np.where(kept, err, -np.inf), axis=1)
    level = largest if floor is None else np.fmin(largest, np.asarray(floor, dtype=float))
    left, mid, right = err[:, :-2], err[:, 1:-1], err[:, 2:]
    with np.errstate(invalid="ignore"):
        peak = ((mid >= left) & (mid >= right) & ((mid > left) | (mid > right))
                & ok[:, :-2] & ok[:, 2:] & kept[:, 1:-1] & (mid > 0) & (mid >= share * level[:, None]))
        if noise is not None:
            peak &= mid > np.asarray(noise, dtype=float).reshape(-1)[:, None]
    rows, idx = np.nonzero(peak)
    idx = idx + 1
    counts = np.bincount(rows, minlength=C)
    if counts.max(initial=0) > top:  # keep each row's largest
        order = np.lexsort((-err[rows, idx], rows))
        rows, idx = rows[order], idx[order]
        rank = np.arange(len(rows)) - np.repeat(np.cumsum(counts) - counts, counts)
        sel = rank < top
        rows, idx = rows[sel], idx[sel]
        order = np.lexsort((idx, rows))
        rows, idx = rows[order], idx[order]
    return rows.astype(np.int64), idx.astype(np.int64)


def refine(difference: Callable[[np.ndarray], np.ndarray], t: np.ndarray, err: np.ndarray, *,
           keep: np.ndarray | None = None,
           floor: float | None = None, rtol: float = PEAK_RTOL, noise: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    r"""Refine the grid's peaks of a difference by a bounded search between their neighbours.

    Parameters
    ----------
    difference : callable
        ``difference(times) -> |a - b|`` on a 1-D array of times (vectorised).
    t : numpy.ndarray
        The grid, sorted.
    err : numpy.ndarray
        ``difference(t)``.
    keep, floor, noise
        As in :func:`peaks`.
    rtol : float, default 1e-10
        Relative tolerance of the value at a refined peak.

    Returns
    -------
    times : numpy.ndarray
        The refined times that exceed their grid peak (strictly inside its bracket).
    values : numpy.ndarray
        The difference there.

    Notes
    -----
    For each peak :math:`i` of :func:`peaks`, :math:`-|a - b|` is minimised on
    :math:`[t_{i-1}, t_{i+1}]` from the bracket :math:`(t_{i-1}, t_i, t_{i+1})` with Chandrupatla's
    method (``scipy.optimize.elementwise.find_minimum``): all brackets advance together, each step one
    vectorised call of ``difference``. It stops when the bracket's curvature term is below ``rtol``
    of the value, so a smooth peak's value is found to about ``rtol`` relative. The search never
    reports less than the grid: only improvements are returned.

    References
    ----------
    .. [1] Chandrupatla, T. R., "An efficient quadratic fit-sectioning algorithm for minimization
       without derivatives", Computer Methods in Applied Mechanics and Engineering 152, 1998.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.measure import refine
    >>> f = lambda x: np.sin(x) ** 2
    >>> t = np.linspace(0.0, 3.0, 4)
    >>> x, v = refine(f, t, f(t))
    >>> round(float(x[0]), 6), round(float(v[0]), 9)
    (1.570796, 1.0)
    """
    t = np.asarray(t, dtype=float)
    err = np.asarray(err, dtype=float)
    _, x, v = refine_rows(lambda x, rows: difference(x), t, err[None, :],
                          keep=None if keep is None else np.asarray(keep, bool)[None, :],
                          floor=None if floor is None else np.array([floor]), rtol=rtol,
                          noise=np.array([noise]))
    return x, v


def refine_rows(difference: Callable[[np.ndarray, np.ndarray], np.ndarray], t: np.ndarray, err: np.ndarray, *,
                keep: np.ndarray | None = None,
                floor: np.ndarray | None = None, rtol: float = PEAK_RTOL,
                noise: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`refine` for many channels sharing one grid, in one vectorised search.

    Parameters
    ----------
    difference : callable
        ``difference(times, rows)``: channel ``rows[i]``'s difference at ``times[i]``.
    t : numpy.ndarray
        The grid, sorted, shape ``(n,)``.
    err : numpy.ndarray
        The differences on the grid, shape ``(C, n)``.
    keep, floor, noise
        As in :func:`peaks_rows`.
    rtol : float, default 1e-10
        Relative tolerance of a refined peak's value.

    Returns
    -------
    rows, times, values : numpy.ndarray
        The refined peaks that exceed their grid value: their row, time and difference.

    Notes
    -----
    One ``scipy.optimize.elementwise.find_minimum`` over every row's peaks (Chandrupatla's method,
    the bracket of each peak its two grid neighbours); where scipy is not installed (Blender's
    Python) a golden-section search of 64 steps, also vectorised over all peaks.

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.measure import refine_rows
    >>> t = np.linspace(0.0, 3.0, 4)
    >>> f = lambda x, rows: np.sin(x + rows) ** 2
    >>> rows, x, v = refine_rows(f, t, np.stack([f(t, 0), f(t, 1)]))
    >>> rows.tolist(), np.round(x, 6).tolist(), np.round(v, 9).tolist()
    ([0, 1], [1.570796, 0.570796], [1.0, 1.0])
    """
    rows, idx = peaks_rows(t, err, keep=keep, floor=floor, noise=noise)
    if not len(idx):
        return rows, np.zeros(0), np.zeros(0)

    def negative(x: np.ndarray, r: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        r = np.broadcast_to(np.asarray(r), x.shape)
        v = np.asarray(difference(x.ravel(), r.ravel()), dtype=float).reshape(x.shape)
        return -v

    # an improvement must exceed the float noise: a rounding-level gain is not a higher peak
    gain = 0.0 if noise is None else np.asarray(noise, dtype=float).reshape(-1)[rows]
    x, v, better = _maximise(negative, t[idx - 1], t[idx], t[idx + 1], rows, err[rows, idx] + gain, rtol)
    return rows[better], x[better], v[better]


def _maximise(negative: Any, a: np.ndarray, m: np.ndarray, b: np.ndarray, which: np.ndarray, floor: np.ndarray,
              rtol: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every bracket ``(a, m, b)`` searched at once for the maximum of ``-negative(x, which)``
    (scipy's elementwise Chandrupatla; golden sections where scipy is missing: Blender's Python).
    Returns the times, the values and which of them beat ``floor`` strictly inside their bracket."""
    try:
        from scipy.optimize import elementwise
    except ImportError:  # Blender's Python has numpy alone: the same search by golden sections
        x, fx = _golden(negative, a, b, which)
    else:
        with np.errstate(all="ignore"):
            res = elementwise.find_minimum(negative, (a, m, b), args=(which,), maxiter=60,
                                           tolerances={"xatol": 0.0, "xrtol": 4 * np.finfo(float).eps,
                                                       "fatol": 1e-300, "frtol": rtol})
        x, fx = np.asarray(res.x, dtype=float), np.asarray(res.f_x, dtype=float)
    v = -fx
    return x, v, np.isfinite(v) & np.isfinite(x) & (v > floor) & (x > a) & (x < b)


#: What :func:`refine_many` refines: ``(difference, t, err, keep, floor, noise)``, as :func:`refine` takes them.
Problem: TypeAlias = ("tuple[Callable[[np.ndarray], np.ndarray], np.ndarray, np.ndarray, np.ndarray | None, "
                      "float | None, float]")


def refine_many(problems: Sequence[Problem], *, rtol: float = PEAK_RTOL) -> list[tuple[np.ndarray, np.ndarray]]:
    r""":func:`refine` of many differences (channels, each on its own grid) in one vectorised search.

    Parameters
    ----------
    problems : sequence of tuple
        ``(difference, t, err, keep, floor, noise)`` per problem, the arguments of :func:`refine`
        (``keep`` and ``floor`` may be None). Problems that share a ``difference`` (the same
        object: one channel measured on several grids) share its calls.
    rtol : float, default 1e-10
        Relative tolerance of a refined peak's value.

    Returns
    -------
    list of tuple of numpy.ndarray
        Per problem, what :func:`refine` returns for it: the refined times that exceed their
        grid peak, and the difference there.

    Notes
    -----
    Every problem's peaks (:func:`peaks`) are bracketed by their grid neighbours, and all the
    brackets of all the problems go to **one** ``scipy.optimize.elementwise.find_minimum``
    (Chandrupatla's method, elementwise: a bracket's iterates do not depend on the others). Each
    step calls each distinct ``difference`` once, on its own brackets' points in increasing
    time. A take of 31 rotation channels measured on three grids each was 93 searches of a few
    peaks each, where scipy's per-call work outweighed the evaluations.

    References
    ----------
    .. [1] Chandrupatla, T. R., "An efficient quadratic fit-sectioning algorithm for minimization
       without derivatives", Computer Methods in Applied Mechanics and Engineering 152, 1998.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.measure import refine_many
    >>> f = lambda x: np.sin(x) ** 2
    >>> g = lambda x: np.cos(x - 0.3) ** 2
    >>> t, u = np.linspace(0.0, 3.0, 4), np.linspace(-1.0, 2.0, 4)
    >>> [(np.round(x, 6).tolist(), np.round(v, 9).tolist())
    ...  for x, v in refine_many([(f, t, f(t), None, None, 0.0), (g, u, g(u), None, None, 0.0)])]
    [([1.570796], [1.0]), ([0.3], [1.0])]
    """
    out: list[tuple[np.ndarray, np.ndarray]] = [(np.zeros(0), np.zeros(0))] * len(problems)
    funs: list[Callable[[np.ndarray], np.ndarray]] = []
    fun_of: dict[int, int] = {}
    lo, mid, hi, grid_v, gain, owner, fun = [], [], [], [], [], [], []
    for k, (difference, t, err, keep, floor, noise) in enumerate(problems):
        t = np.asarray(t, dtype=float)
        err = np.asarray(err, dtype=float)
        _, idx = peaks_rows(t, err[None, :], keep=None if keep is None else np.asarray(keep, bool)[None, :],
                            floor=None if floor is None else np.array([floor]), noise=np.array([noise]))
        if not len(idx):
            continue
        f = fun_of.setdefault(id(difference), len(funs))
        if f == len(funs):
            funs.append(difference)
        lo.append(t[idx - 1])
        mid.append(t[idx])
        hi.append(t[idx + 1])
        grid_v.append(err[idx])
        gain.append(np.full(len(idx), float(noise)))
        owner.append(np.full(len(idx), k))
        fun.append(np.full(len(idx), f))
    if not owner:
        return out
    a, m, b = np.concatenate(lo), np.concatenate(mid), np.concatenate(hi)
    who, which = np.concatenate(owner), np.concatenate(fun)
    nfun = len(funs)

    def negative(x: np.ndarray, w: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        xf = x.ravel()
        wf = np.broadcast_to(np.asarray(w), x.shape).ravel()
        v = np.empty(len(xf))
        order = np.lexsort((xf, wf))  # by difference, then time
        cut = np.searchsorted(wf[order], np.arange(nfun + 1))
        for f in range(nfun):
            sel = order[cut[f]:cut[f + 1]]
            if len(sel):
                v[sel] = np.asarray(funs[f](xf[sel]), dtype=float).reshape(-1)
        return -v.reshape(x.shape)

    x, v, better = _maximise(negative, a, m, b, which, np.concatenate(grid_v) + np.concatenate(gain), rtol)
    cut = np.searchsorted(who, np.arange(len(problems) + 1))  # (problems in order: who is sorted)
    for k in range(len(problems)):
        sl = slice(cut[k], cut[k + 1])
        keep_k = better[sl]
        if cut[k + 1] > cut[k]:
            out[k] = (x[sl][keep_k], v[sl][keep_k])
    return out


def _golden(f: Any, a: np.ndarray, b: np.ndarray, rows: np.ndarray, steps: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Golden-section minimisation of ``f(x, rows)`` on every ``[a, b]`` at once (numpy alone): each
    step shrinks every bracket by 0.618 with one vectorised call, 64 steps to ~1e-13 of the bracket.
    The fallback of :func:`refine_rows` where scipy is not installed (Blender's Python)."""
    g = (np.sqrt(5.0) - 1.0) / 2.0
    a, b = a.astype(float).copy(), b.astype(float).copy()
    c, d = b - g * (b - a), a + g * (b - a)
    with np.errstate(all="ignore"):
        fc, fd = f(c, rows), f(d, rows)
        for _ in range(steps):
            left = ~(fc > fd)  # the minimum is in [a, d]: keep c as the new d
            b = np.where(left, d, b)
            a = np.where(left, a, c)
            new = np.where(left, b - g * (b - a), a + g * (b - a))
            fn = f(new, rows)
            d, fd, c, fc = (np.where(left, c, new), np.where(left, fc, fn),
                            np.where(left, new, d), np.where(left, fn, fd))
    better = fc <= fd
    return np.where(better, c, d), np.where(better, fc, fd)


def _argmax(err: np.ndarray, t: np.ndarray) -> Deviation:
    if not len(err):
        return Deviation(0.0, float("nan"), 0)
    bad = ~np.isfinite(err)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        return Deviation(float("inf"), float(t[i]), len(t))
    i = int(np.argmax(err))
    return Deviation(float(err[i]), float(t[i]), len(t))


def _refined(difference: Any, t: np.ndarray, err: np.ndarray, noise: float) -> Deviation:
    """The grid's worst, raised to the supremum where a refined peak exceeds it."""
    return _refined_many([(difference, t, err, noise)])[0]


def _refined_many(items: Sequence[tuple[Any, np.ndarray, np.ndarray, float]]) -> list[Deviation]:
    """:func:`_refined` of every ``(difference, t, err, noise)``, their peaks in one search (:func:`refine_many`)."""
    bests = [_argmax(err, t) for _, t, err, _ in items]
    todo = [k for k, b in enumerate(bests) if np.isfinite(b.value)]
    found = refine_many([(items[k][0], items[k][1], items[k][2], None, None, items[k][3]) for k in todo])
    out = list(bests)
    for k, (x, v) in zip(todo, found, strict=True):
        best, n = bests[k], len(items[k][1]) + len(x)
        j = int(np.argmax(v)) if len(v) else -1
        out[k] = (Deviation(float(v[j]), float(x[j]), n) if j >= 0 and v[j] > best.value
                  else Deviation(best.value, best.at, n))
    return out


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
    :math:`E = \max_{t \in G} |a(t) - b(t)|`, then each local maximum of the grid's difference that
    reaches half of :math:`E` is refined by a bounded search between its neighbours
    (:func:`refine`), so :math:`E` is the supremum on the continuous curve to about ``1e-10``
    relative. A NaN or infinite difference counts as infinite: a reader that evaluates to NaN where
    the input has a value is infinitely wrong.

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
    >>> round(d.value, 10), min(abs(d.at - 2.113248654), abs(d.at - 7.886751346)) < 1e-6
    (0.0962250449, True)

    The grid alone sees 0.0938 (at :math:`t = 2.5` and 7.5); the true maximum,
    :math:`\sqrt{3}/18 = 0.0962250449` at :math:`t = 10(1/2 \pm \sqrt{3}/6)`, lies between grid
    points and is found by refining the grid's peaks (:func:`refine`).
    """
    t = dense_times(reference, candidate, per=per) if times is None else np.asarray(times, float).ravel()
    if times is not None and len(t) > 1 and np.any(np.diff(t) <= 0):
        t = np.unique(t)

    def difference(tt: np.ndarray) -> np.ndarray:
        return np.asarray(np.abs(_values(reference, tt) - _values(candidate, tt)), dtype=float)

    err = np.zeros(0)
    noise = 0.0
    for s in range(0, len(t), chunk):
        va, vb = _values(reference, t[s:s + chunk]), _values(candidate, t[s:s + chunk])
        err = np.concatenate([err, np.abs(va - vb)])
        noise = max(noise, noise_floor(va, vb))
    return _refined(difference, t, err, noise)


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
    hemisphere (accurate for small angles); :math:`q` and :math:`-q` are the same rotation. The
    grid's peaks of the angle are refined as in :func:`deviation`.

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
    return angle_deviations([(reference, candidate, times)], per=per)[0]


def angle_deviations(pairs: Sequence[tuple[Measurable, Measurable, np.ndarray | None]], *,
                     per: int = PER_INTERVAL) -> list[Deviation]:
    r""":func:`angle_deviation` of many pairs of rotation channels, their peaks refined in one search.

    Parameters
    ----------
    pairs : sequence of tuple
        ``(reference, candidate, times)`` per measurement, the arguments of
        :func:`angle_deviation` (``times`` None for the default grid). A pair may come back with
        other times (the same objects): its evaluations are shared in the search.
    per : int, default 8
        Points per interval of the default grids.

    Returns
    -------
    list of Deviation
        Per pair, what :func:`angle_deviation` returns for it.

    Notes
    -----
    Each pair's grid is measured as :func:`angle_deviation` does, then the peaks of every grid
    are refined together (:func:`refine_many`: one ``scipy.optimize.elementwise.find_minimum``),
    instead of one search per pair (whose fixed cost outweighed the evaluations in a take of a
    few dozen joints, each measured on three grids).

    References
    ----------
    .. [1] The project's measurement rule, ``docs/architecture.md`` and this module's docstring:
       errors are measured on the continuous curve a reader evaluates, never predicted.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.quaternion import QuaternionCurve, quaternion_keys
    >>> from motioncurves.measure import angle_deviations
    >>> half = np.sqrt(0.5)
    >>> keys = [(0, [0, 0, 0, 1]), (10, [0, 0, half, half])]
    >>> a = QuaternionCurve(quaternion_keys(keys, "linear"))
    >>> b = QuaternionCurve(quaternion_keys(keys, "constant"))
    >>> [round(float(np.degrees(d.value)), 6) for d in angle_deviations([(a, b, None), (a, a, None)])]
    [90.0, 0.0]
    """
    from .quaternion import rotation_angle

    def quats(ch: Any, tt: np.ndarray) -> np.ndarray:
        if hasattr(ch, "evaluate"):  # a QuaternionCurve: shape (4, n)
            return np.asarray(ch.evaluate(tt), dtype=float).T
        return np.asarray(ch(tt), dtype=float).reshape(len(tt), 4)

    def angle_of(reference: Any, candidate: Any) -> Callable[[np.ndarray], np.ndarray]:
        def angle(tt: np.ndarray) -> np.ndarray:
            return np.asarray(rotation_angle(quats(reference, tt), quats(candidate, tt)), float)
        return angle

    angles: dict[tuple[int, int], Callable[[np.ndarray], np.ndarray]] = {}
    items = []
    for reference, candidate, times in pairs:
        t = dense_times(reference, candidate, per=per) if times is None else np.asarray(times, float).ravel()
        if times is not None and len(t) > 1 and np.any(np.diff(t) <= 0):
            t = np.unique(t)
        angle = angles.setdefault((id(reference), id(candidate)), angle_of(reference, candidate))
        items.append((angle, t, angle(t), NOISE))
    return _refined_many(items)

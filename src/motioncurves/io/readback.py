"""What the reader of a written file evaluates: the measured errors every writer reports.

A writer's ``max_error`` is never a prediction. After writing, the file is read back with the
reader a user would use (this package's own reader of the format, and for USD ``pxr.Ts`` too)
and compared with the written channel on :func:`motioncurves.measure.dense_times` of both:

.. math::

    E = \\max_{r \\in R} \\max_{t \\in G(c, r)} |c_s(t) - r(t)|

where :math:`c_s` is the channel under the format's own seam rule :math:`s` (the repetition
that owns an exact repetition boundary, :mod:`motioncurves.extrapolation`; the change that rule
makes is stated in a note, never hidden in the figure) and :math:`R` the readers.

Functions here are small and format-neutral; each writer decides what to refine when a channel
is over its tolerance.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, TypeAlias, cast

import numpy as np
from numpy.typing import ArrayLike

from ..measure import NOISE, Deviation, angle_deviation, breaks_of, dense_times, deviation, noise_floor, refine

if TYPE_CHECKING:
    from ..bspline import BSplineCurve
    from ..clip import Clip
    from ..curve import Curve
    from ..quaternion import QuaternionCurve

if TYPE_CHECKING:
    from ..bspline import BSplineCurve
    from ..clip import Channel, Clip
    from ..curve import Curve

#: What a reader evaluates: a channel read back, or an :class:`Evaluator` of a reader's own.
Reader: TypeAlias = "Channel | Evaluator | Scaled"

__all__ = ["with_seam", "in_frames", "value_range", "measure", "seam_change", "Evaluator", "at_instants_only",
           "tolerance_of", "report_entry", "read_back", "Measured", "images", "near_marks", "instants_of", "in_windows",
           "Scaled", "sensitive", "regressed", "report_of_file",
           "name_in_file", "note_renames"]


def with_seam(channel: Curve | BSplineCurve, seam: str) -> Curve | BSplineCurve:
    r"""A channel with every cycling side following another seam rule (the target format's).

    Parameters
    ----------
    channel : Curve or BSplineCurve
        The channel.
    seam : {"near", "far", "start"}
        The rule: Blender's, Maya's, USD's.

    Returns
    -------
    Curve
        The channel with its cycling sides' ``seam`` set (itself when nothing cycles).

    Notes
    -----
    The seam decides which repetition owns an exact repetition boundary
    (:mod:`motioncurves.extrapolation`); a writer measures the channel under its format's rule and
    states the change in a note (:func:`seam_change`).

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.with_seam(ref, "far").post.seam
    'far'
    """
    pre, post = getattr(channel, "pre", None), getattr(channel, "post", None)
    changes = {side: replace(e, seam=seam) for side, e in (("pre", pre), ("post", post))
               if e is not None and getattr(e, "cyclic", False) and e.seam != seam}
    return channel.replace(**changes) if changes else channel


def in_frames(channel: Curve, fps: float) -> Curve:
    r"""A channel in seconds converted to frames (times and handles scaled by ``fps``).

    Parameters
    ----------
    channel : Curve
        The channel, in seconds.
    fps : float
        Frames per second (1: returned as is).

    Returns
    -------
    Curve
        The same motion in frames: :func:`motioncurves.edit.retime` with ``scale=fps``.

    Notes
    -----
    Lets a file read in seconds (glTF, USD time codes) be compared with a clip in frames.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.in_frames(mc.Curve([mc.Key(0, 0.0), mc.Key(1, 1.0)]), 24.0)
    Curve(2 keys, t=[0, 24], pre=constant, post=constant)
    """
    if fps == 1.0:
        return channel
    from ..edit import retime

    return retime(channel, scale=fps, pivot=0.0)


def value_range(channel: Channel) -> float:
    r"""A channel's value range over its dense grid: what relative tolerances are fractions of.

    Parameters
    ----------
    channel : Curve, BSplineCurve or QuaternionCurve
        The channel.

    Returns
    -------
    float
        :math:`\max v - \min v` over :func:`motioncurves.measure.dense_times` (keys, segments, two
        periods of each extrapolation).

    Notes
    -----
    Measured on the curve, not the keys: an overshooting segment or a cycle offset widens it.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.value_range(ref)
    1.0
    """
    t = dense_times(channel)
    v = np.asarray(channel(t), dtype=float).reshape(-1)
    v = v[np.isfinite(v)]
    return float(np.ptp(v)) if len(v) else 0.0


def tolerance_of(channel: Channel, relative: float) -> float:
    r"""The absolute tolerance a relative one stands for, for one channel.

    Parameters
    ----------
    channel : Curve, BSplineCurve or QuaternionCurve
        The channel.
    relative : float
        The fraction of its value range.

    Returns
    -------
    float
        ``relative * value_range(channel)``, at least 1e-12.

    Notes
    -----
    The floor keeps a constant channel's tolerance above float64 rounding of its value.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.tolerance_of(ref, 1e-6)
    1e-06
    """
    return max(relative * value_range(channel), 1e-12)


class Evaluator:
    r"""A reader's evaluation as a callable on arrays, with the breakpoints of the channel it evaluates.

    Parameters
    ----------
    fn : callable
        The reader's evaluation at one float time (``pxr.Ts``'s ``Eval``, Blender's ``evaluate``).
    like : Curve, BSplineCurve or QuaternionCurve
        The channel it evaluates, whose breakpoints the dense grid must visit.

    Notes
    -----
    A time where ``fn`` raises evaluates to NaN, infinitely wrong in :func:`measure`; ``failures``
    lists those times and ``failure`` is the first with its message. Evaluation is one call per
    time (a foreign reader's API evaluates one time at a time).

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> ev = readback.Evaluator(lambda t: float(ref(t)), ref)
    >>> ev(np.array([5.0]))
    array([0.5])
    """

    def __init__(self, fn: Callable[[float], float], like: Channel) -> None:
        self._fn = fn
        self.like = like
        self.pre, self.post = getattr(like, "pre", None), getattr(like, "post", None)
        self.failures: list[float] = []
        #: the first failure of the reader (time, message), if it failed to evaluate somewhere
        self.failure: tuple[float, str] | None = None

    @property
    def piecewise(self) -> Any:
        return _Breaks(breaks_of(self.like))

    def _one(self, x: float) -> float:
        try:
            return float(self._fn(x))
        except Exception as e:  # a reader that cannot evaluate there is infinitely wrong there
            if self.failure is None:
                self.failure = (x, " ".join(str(e).split())[:200])
            self.failures.append(x)
            return float("nan")

    def __call__(self, t: ArrayLike) -> np.ndarray:
        tt = np.atleast_1d(np.asarray(t, dtype=float)).ravel()
        return np.fromiter(map(self._one, tt.tolist()), dtype=float, count=len(tt))


class Scaled:
    r"""A reader's channel in another time unit: ``Scaled(ch, k)(t) = ch(t / k)``.

    Parameters
    ----------
    channel : Curve, BSplineCurve or QuaternionCurve
        The channel read back.
    scale : float
        :math:`k`: a glTF file read in seconds against a clip in frames has :math:`k` = fps.

    Notes
    -----
    Its breakpoints are ``channel``'s times :math:`k`, so the dense grid visits them.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> s = readback.Scaled(mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(1, 1.0)]), 24.0)
    >>> s(np.array([12.0]))
    array([0.5])
    """

    def __init__(self, channel: Channel, scale: float) -> None:
        self.channel = channel
        self.scale = float(scale)
        self.pre, self.post = getattr(channel, "pre", None), getattr(channel, "post", None)
        if hasattr(channel, "evaluate"):
            self.evaluate = lambda t: channel.evaluate(np.asarray(t, dtype=float) / self.scale)

    @property
    def piecewise(self) -> Any:
        return _Breaks(breaks_of(self.channel) * self.scale)

    def __call__(self, t: ArrayLike) -> np.ndarray:
        return np.asarray(self.channel(np.asarray(t, dtype=float) / self.scale), dtype=float)


class _Breaks:
    def __init__(self, b: np.ndarray) -> None:
        self.breaks = b


def measure(reference: Channel, readers: Mapping[str, Reader], *, times: np.ndarray | None = None,
            rotation: bool = False) -> tuple[Deviation, dict[str, float]]:
    r"""The worst deviation of a channel from every reader, on the dense grid.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    readers : mapping of str to channel or Evaluator
        Reader name to what it evaluates.
    times : numpy.ndarray, optional
        More times for the grid.
    rotation : bool, default False
        Compare quaternions by rotation angle.

    Returns
    -------
    worst : Deviation
        The largest deviation over every reader, where and on how many points.
    each : dict of str to float
        Each reader's largest deviation.

    Notes
    -----
    On :func:`motioncurves.measure.dense_times` of the reference and every reader's breakpoints:
    every break, at least 8 points per interval, one-sided limits, two periods of each
    extrapolation;

    .. math:: E = \max_{r \in R} \max_{t \in G} |c(t) - r(t)|.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> worst, each = readback.measure(ref, {"mine": back})
    >>> round(worst.value, 6), worst.at
    (0.001, 10.0)
    """
    chans = [r.like if isinstance(r, Evaluator) else r for r in readers.values()]
    grid = dense_times(reference, *chans, times=times)
    worst = Deviation(0.0, float("nan"), len(grid))
    each: dict[str, float] = {}
    for name, r in readers.items():
        d = angle_deviation(reference, r, grid) if rotation else deviation(reference, r, grid)
        each[name] = d.value
        if d.value > worst.value or np.isnan(worst.at):
            worst = d
    return worst, each


def seam_change(channel: Curve | BSplineCurve, seam: str) -> float:
    r"""How much a channel's value changes anywhere when its cycling sides follow another seam rule.

    Parameters
    ----------
    channel : Curve or BSplineCurve
        The channel.
    seam : {"near", "far", "start"}
        The other rule.

    Returns
    -------
    float
        The largest change, at exact repetition boundaries and images of jumps in backward
        repetitions (0 when the curve is continuous there).

    Notes
    -----
    What a writer notes when its format's seam rule differs from the channel's.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> from motioncurves import museum
    >>> readback.seam_change(museum.sawtooth_cycle(), "near")  # a sawtooth jumps by its height
    1.0
    """
    other = with_seam(channel, seam)
    if other is channel:
        return 0.0
    return deviation(channel, other).value


def images(reference: Channel, marks: np.ndarray, lo: float, hi: float, unique: bool = True) -> np.ndarray:
    r"""Times inside the keyed range and their images in every repetition that reaches a window.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    marks : numpy.ndarray
        Times inside the keyed range (jumps, instants).
    lo, hi : float
        The window.
    unique : bool, default True
        Sort and drop repeats.

    Returns
    -------
    numpy.ndarray
        The marks and their images.

    Notes
    -----
    ``marks`` (times inside the keyed range of ``reference``) and their images in every
    repetition of its cycling sides that reaches into [lo, hi] (counted sides: their count), in
    reflected repetitions too: a jump at t_j repeats at t_j + k P, and at t_n + k P - (t_j -
    t_0) in the odd repetitions of ``oscillate``.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.images(ref, np.array([5.0]), 0, 30)
    array([ 5., 15., 25., 35.])
    """
    own = np.asarray(breaks_of(reference), dtype=float)
    t0, tn = float(own[0]), float(own[-1])
    marks = np.asarray(marks, dtype=float).ravel()
    period = tn - t0
    out = [marks]
    if period > 0:
        for side, e in (("pre", getattr(reference, "pre", None)), ("post", getattr(reference, "post", None))):
            if e is None or not getattr(e, "cyclic", False):
                continue
            reach = (t0 - lo) if side == "pre" else (hi - tn)
            k_max = min(int(np.ceil(max(reach, 0.0) / period)) + 1, 100_000)
            if e.count is not None:
                k_max = min(k_max, int(e.count))
            k = np.arange(1, k_max + 1, dtype=float)[:, None]
            if side == "post":
                fwd = marks[None, :] + k * period
                bwd = tn + k * period - (marks[None, :] - t0)
            else:
                fwd = marks[None, :] - k * period
                bwd = t0 - (k - 1) * period - (marks[None, :] - t0)
            odd = (np.arange(1, k_max + 1) % 2 == 1)[:, None] & (e.mode == "oscillate")
            out.append(np.where(odd, bwd, fwd).ravel())
    both = np.concatenate(out)
    return np.unique(both) if unique else both


def near_marks(grid: np.ndarray, times: np.ndarray, before: float = 0.0, after: float = 0.0,
               slack: np.ndarray | float | None = None) -> np.ndarray:
    r"""Which grid times lie within a window around some mark.

    Parameters
    ----------
    grid : numpy.ndarray
        The times to classify.
    times : numpy.ndarray
        The marks, sorted.
    before, after : float, default 0.0
        The window :math:`[m - \text{before}, m + \text{after}]` around each mark.
    slack : float or numpy.ndarray, optional
        Added either side (default a few float64 steps: images are computed in another order than the
        grid's own times).

    Returns
    -------
    numpy.ndarray
        A boolean mask over ``grid``.

    Notes
    -----
    One ``searchsorted`` of the grid in the marks, vectorised.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.near_marks(np.array([0.0, 1, 2, 3]), np.array([1.0]), after=1)
    array([False,  True,  True, False])
    """
    grid = np.asarray(grid, dtype=float)
    if not len(times) or not len(grid):
        return np.zeros(len(grid), bool)
    if slack is None:
        slack = 8 * np.spacing(np.maximum(np.abs(grid), 1.0))
    # the nearest mark at or after g - after - slack
    j = np.searchsorted(times, grid - after - slack, side="left")
    j = np.minimum(j, len(times) - 1)
    m = times[j]
    return cast(np.ndarray, (m <= grid + before + slack) & (m >= grid - after - slack))


def in_windows(reference: Channel, grid: np.ndarray, windows: list[tuple[float, float]]) -> np.ndarray:
    r"""Which grid times lie in one of some windows or in their images in the repetitions.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    grid : numpy.ndarray
        The times to classify.
    windows : list of (float, float)
        Windows inside the keyed range.

    Returns
    -------
    numpy.ndarray
        A boolean mask over ``grid``.

    Notes
    -----
    The windows' images are those of :func:`images`: a window at :math:`[a, b]` repeats at
    :math:`[a + kP, b + kP]` (reflected in ``oscillate``).

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.in_windows(ref, np.array([1.0, 4.0, 11.0, 14.0]), [(0.0, 2.0)])
    array([ True, False,  True, False])
    """
    grid = np.asarray(grid, dtype=float)
    mask = np.zeros(len(grid), bool)
    if not windows or not len(grid):
        return mask
    lo, hi = float(grid[0]), float(grid[-1])
    for a, b in windows:
        ia = images(reference, np.array([a]), lo, hi, unique=False)
        ib = images(reference, np.array([b]), lo, hi, unique=False)
        for x, y in zip(ia, ib, strict=True):
            u, w = min(x, y), max(x, y)
            slack = 8 * np.spacing(max(abs(u), abs(w), 1.0))
            mask |= (grid >= u - slack) & (grid <= w + slack)
    return mask


def regressed(reference: Channel, reader: Reader) -> list[tuple[float, float]]:
    r"""The segments a reader's anti-regression rule reshapes: handles at the limit of monotone time.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    reader : Curve
        The channel read back.

    Returns
    -------
    list of (float, float)
        ``(t_s, t_{s+1})`` of each such segment.

    Notes
    -----
    A pair at the limit of monotone time (a vertical tangent inside the segment, :math:`x'(u) = 0`)
    that the reader's rule shortens; near that point the value goes as the cube root of the
    handles' change.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> from motioncurves import museum
    >>> c = museum.overreaching_handles()
    >>> readback.regressed(c, c.replace(anti_regression="keep_ratio"))
    [(0.0, 10.0)]
    """
    from ..piecewise import BEZIER

    pa, pb = getattr(reference, "piecewise", None), getattr(reader, "piecewise", None)
    if pa is None or pb is None or not hasattr(pa, "kinds") or not hasattr(pb, "kinds"):
        return []
    out = []
    ba, bb = np.asarray(pa.breaks), np.asarray(pb.breaks)
    for s in np.flatnonzero(np.asarray(pb.kinds) == BEZIER):
        i = int(np.searchsorted(ba, bb[s]))
        if i >= len(ba) - 1 or ba[i] != bb[s] or ba[i + 1] != bb[s + 1] or int(pa.kinds[i]) != BEZIER:
            continue
        ca, cb = np.asarray(pa.coef[i][:8], float), np.asarray(pb.coef[s][:8], float)
        x = ca[:4]
        # the pair at the monotone limit: (1 - a - b)^2 <= a b within 1e-6 (a, b the handles' shares)
        h = x[3] - x[0]
        a, b = (x[1] - x[0]) / h, (x[3] - x[2]) / h
        at_limit = abs((1 - a - b) ** 2 - a * b) <= 1e-6 and a + b > 1
        if at_limit and not np.allclose(ca, cb, rtol=1e-12, atol=1e-12 * max(1.0, float(np.max(np.abs(ca))))):
            out.append((float(bb[s]), float(bb[s + 1])))
    return out


def instants_of(reference: Channel, grid: np.ndarray) -> np.ndarray:
    r"""The grid times that are breakpoints of a channel or their images in its repetitions.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    grid : numpy.ndarray
        The grid.

    Returns
    -------
    numpy.ndarray
        A boolean mask over ``grid``: the instants a format may be unable to hold.

    Notes
    -----
    Under the ``far`` seam a time within ``FAR_SNAP`` of a repetition boundary is on it (Maya's and
    FBX's integer ticks).

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> readback.instants_of(ref, np.array([0.0, 5.0, 10.0, 20.0]))
    array([ True, False,  True,  True])
    """
    from ..extrapolation import FAR_SNAP

    grid = np.asarray(grid, dtype=float)
    if not len(grid):
        return np.zeros(0, bool)
    own = np.asarray(breaks_of(reference), dtype=float)
    marks = images(reference, own, float(grid[0]), float(grid[-1]))
    slack = 8 * np.spacing(np.maximum(np.abs(grid), 1.0))
    period = float(own[-1] - own[0])
    if period > 0 and any(getattr(e, "seam", None) == "far" and getattr(e, "cyclic", False)
                          for e in (getattr(reference, "pre", None), getattr(reference, "post", None))):
        q = np.maximum(own[0] - grid, grid - own[-1]) / period
        slack = slack + 2 * FAR_SNAP * np.maximum(1.0, q) * period
    return near_marks(grid, marks, slack=slack)


@dataclass(frozen=True)
class Measured:
    r"""What the readers of a written file evaluate, against the reference, on a grid.

    Parameters
    ----------
    grid : numpy.ndarray
        The grid times.
    errors : numpy.ndarray
        The largest difference over every reader at each grid time (a time a reader cannot
        evaluate counts as infinitely wrong).
    each : dict of str to float
        Each reader's figure.
    failures : dict of str to list of float
        Each failing reader's times where it raised.
    excluded : numpy.ndarray
        The grid times that are instants (by default the reference's breakpoints and their images):
        an error only there is a value at a single instant.
    per : dict of str to numpy.ndarray
        Each reader's difference at every grid time.

    Notes
    -----
    Made by :func:`read_back`; a writer reports the error away from the excluded instants and
    notes what happens at them.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> m = readback.read_back(ref, {"mine": back})
    >>> round(m.each["mine"], 6), int(m.excluded.sum())
    (0.001, 4)
    """

    grid: np.ndarray
    errors: np.ndarray
    each: dict[str, float]
    failures: dict[str, list[float]]
    excluded: np.ndarray
    per: dict[str, np.ndarray]

    def where(self, keep: np.ndarray, reader: str | None = None) -> Deviation:
        """The worst over the grid times ``keep`` selects (of one reader, or of all)."""
        err = self.errors if reader is None else self.per[reader]
        err, t = err[keep], self.grid[keep]
        if not len(err):
            return Deviation(0.0, float("nan"), 0)
        bad = ~np.isfinite(err)
        i = int(np.flatnonzero(bad)[0]) if bad.any() else int(np.argmax(err))
        return Deviation(float("inf") if bad.any() else float(err[i]), float(t[i]), len(t))

    @property
    def worst(self) -> Deviation:
        """The worst over every grid time."""
        return self.where(np.ones(len(self.grid), bool))

    @property
    def between(self) -> Deviation:
        """The worst away from the excluded instants."""
        return self.where(~self.excluded)

    @property
    def failed(self) -> np.ndarray:
        """The grid times where some reader failed to evaluate."""
        bad = np.zeros(len(self.grid), bool)
        for times in self.failures.values():
            bad |= np.isin(self.grid, np.asarray(times, dtype=float))
        return bad

    def evaluable(self) -> Deviation:
        """The worst over the grid times where every reader evaluates."""
        return self.where(~self.failed)


def sensitive(reference: Channel, grid: np.ndarray, tol: float, steps: int = 8) -> np.ndarray:
    r"""The grid times where a channel itself changes by more than a tolerance within a few float64 steps.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    grid : numpy.ndarray
        The grid.
    tol : float
        The tolerance.
    steps : int, default 8
        How many float64 steps of the time either side.

    Returns
    -------
    numpy.ndarray
        A boolean mask over ``grid``.

    Notes
    -----
    The ``grid`` times where ``reference`` itself changes by more than ``tol`` within ``steps``
    float64 steps of the time: a jump (a value at a single instant) or a vertical tangent (a
    Bezier x(u) with x'(u) = 0 inside a segment, where the value goes as the cube root of the
    time and no two evaluations that differ by rounding agree). No reader can be held to the
    tolerance there.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> from motioncurves import museum
    >>> readback.sensitive(museum.steps(), np.array([3.0, 6.0]), 1e-6)  # the step at frame 6
    array([False,  True])
    """
    grid = np.asarray(grid, dtype=float)
    if not len(grid):
        return np.zeros(0, bool)
    dt = steps * np.spacing(np.maximum(np.abs(grid), 1.0))
    v = np.asarray(reference(grid), dtype=float).reshape(-1)
    lo = np.asarray(reference(grid - dt), dtype=float).reshape(-1)
    hi = np.asarray(reference(grid + dt), dtype=float).reshape(-1)
    with np.errstate(invalid="ignore"):
        return cast(np.ndarray, (np.abs(lo - v) > tol) | (np.abs(hi - v) > tol))


def read_back(reference: Channel, readers: Mapping[str, Reader], *, times: np.ndarray | None = None,
              rotation: bool = False, excluded: np.ndarray | None = None, tol: float | None = None) -> Measured:
    r"""Measure every reader of a written file against the channel, on the dense grid.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    readers : mapping of str to channel or Evaluator
        Reader name to what it evaluates.
    times : numpy.ndarray, optional
        More grid times.
    rotation : bool, default False
        Compare quaternions by rotation angle.
    excluded : numpy.ndarray, optional
        A boolean mask of grid times that are instants (default :func:`instants_of`, and with ``tol``
        the times where the reference is :func:`sensitive`).
    tol : float, optional
        The tolerance of the sensitivity test.

    Returns
    -------
    Measured
        The errors per time and reader.

    Notes
    -----
    The grid is :func:`motioncurves.measure.dense_times` of the reference and every reader's
    breakpoints (plus ``times``), and the supremum of each reader's difference near each of the
    grid's peaks away from the instants (:func:`motioncurves.measure.refine`, peaks of at least half
    the largest or of ``tol``): a peak between grid points is measured where it is.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> m = readback.read_back(ref, {"mine": back})
    >>> type(m).__name__, len(m.grid) > 8
    ('Measured', True)
    """
    chans = [r.like if isinstance(r, Evaluator) else r for r in readers.values()]
    grid = dense_times(reference, *chans, times=times)

    def errors_at(g: np.ndarray) -> list[np.ndarray]:
        if rotation:
            return [np.asarray(_angles(reference, r, g), float) for r in readers.values()]
        rv = np.asarray(reference(g), dtype=float).reshape(-1)
        return [np.abs(rv - np.asarray(r(g), dtype=float).reshape(-1)) for r in readers.values()]

    def instants(g: np.ndarray) -> np.ndarray:
        mask = instants_of(reference, g)
        if tol is not None and not rotation:
            mask |= sensitive(reference, g, tol)
        return mask

    errs = errors_at(grid)
    mask = np.asarray(excluded, bool) if excluded is not None else instants(grid)
    noise = NOISE if rotation else noise_floor(reference(grid))
    # the grid's peaks away from the instants, refined to the supremum between their neighbours
    found = []
    for r, e in zip(readers.values(), errs, strict=True):
        if rotation:
            def diff(g: np.ndarray, r: Any = r) -> np.ndarray:
                return np.asarray(_angles(reference, r, g), float)
        else:
            def diff(g: np.ndarray, r: Any = r) -> np.ndarray:
                d = np.asarray(reference(g), dtype=float).reshape(-1) - np.asarray(r(g), dtype=float).reshape(-1)
                return np.asarray(np.abs(d), dtype=float)
        found.append(refine(diff, grid, e, keep=~mask, floor=tol, noise=noise)[0])
    extra = np.setdiff1d(np.concatenate(found), grid) if found else np.zeros(0)
    if len(extra):
        order = np.argsort(np.concatenate([grid, extra]), kind="stable")
        grid = np.concatenate([grid, extra])[order]
        errs = [np.concatenate([e, x])[order] for e, x in zip(errs, errors_at(extra), strict=True)]
        mask = (np.concatenate([mask, np.zeros(len(extra), bool)])[order] if excluded is not None
                else instants(grid))
    each: dict[str, float] = {}
    per: dict[str, np.ndarray] = {}
    err = np.zeros(len(grid))
    for name, e in zip(readers, errs, strict=True):
        e = np.where(np.isnan(e), np.inf, e)
        per[name] = e
        each[name] = float(np.max(e)) if len(e) else 0.0
        err = np.maximum(err, e)
    failures = {name: list(r.failures) for name, r in readers.items()
                if isinstance(r, Evaluator) and r.failures}
    return Measured(grid, err, each, failures, mask, per)


def _angles(reference: Any, reader: Any, grid: np.ndarray) -> np.ndarray:
    from ..quaternion import rotation_angle

    def quats(ch: Any) -> np.ndarray:
        if hasattr(ch, "evaluate"):
            return np.asarray(ch.evaluate(grid), dtype=float).T
        return np.asarray(ch(grid), dtype=float).reshape(len(grid), 4)

    return np.asarray(rotation_angle(quats(reference), quats(reader)), float)


def at_instants_only(reference: Channel, reader: Reader, tol: float) -> bool:
    r"""Whether a reader is within a tolerance everywhere but at the reference's instants.

    Parameters
    ----------
    reference : Curve, BSplineCurve or QuaternionCurve
        The channel that was written.
    reader : Curve
        The channel read back.
    tol : float
        The tolerance.

    Returns
    -------
    bool
        True when the only errors above ``tol`` are at the reference's breakpoints and their images
        (a value a format cannot hold for a single instant).

    Notes
    -----
    Such an error is reported as a note about that instant, not as the channel's error.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> from motioncurves import museum
    >>> saw = museum.sawtooth_cycle()  # Maya's seam: the jump's instant differs under Blender's
    >>> readback.at_instants_only(saw, readback.with_seam(saw, "near"), 1e-9)
    True
    """
    return read_back(reference, {"r": reader}).between.value <= tol


def report_entry(worst: Deviation, each: Mapping[str, float], *, keys: int, fitted: bool,
                 notes: list[str], **extra: Any) -> dict[str, Any]:
    r"""One channel's entry of a writer's report.

    Parameters
    ----------
    worst : Deviation
        The worst deviation (:func:`measure`).
    each : mapping of str to float
        Each reader's figure.
    keys : int
        Keys written.
    fitted : bool
        Whether segments were fitted.
    notes : list of str
        What changed.
    **extra
        More fields.

    Returns
    -------
    dict
        ``keys``, ``max_error`` (absolute, the worst reader), ``at`` (its time; None where the
        error is 0, which every time attains, or nothing was measured, as in
        :meth:`motioncurves.fit.ChannelFit.to_dict`), ``readers``, ``fitted``, ``notes`` and ``extra``.

    Notes
    -----
    The shape every writer's report shares, so the command line's ``--report`` is one format.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> worst, each = readback.measure(ref, {"mine": back})
    >>> sorted(readback.report_entry(worst, each, keys=2, fitted=False, notes=[]))
    ['at', 'fitted', 'keys', 'max_error', 'notes', 'readers']
    """
    at = None if np.isnan(worst.at) or worst.value == 0 else float(worst.at)  # no maximum to place at 0
    return {"keys": keys, "max_error": float(worst.value), "at": at,
            "readers": {k: float(v) for k, v in each.items()}, "fitted": fitted, "notes": list(notes), **extra}


def report_of_file(clip: Clip, back: Clip, *, target: str, holds: str, relative: float = 1e-6,
                   names: Mapping[str, str] | None = None) -> dict[str, dict[str, Any]]:
    r"""The report of a writer whose file our reader reads back as a clip.

    Parameters
    ----------
    clip : Clip
        The clip written.
    back : Clip
        The file read back with our reader.
    target : str
        The format's name, for notes.
    holds : str
        What the format holds, for notes (``"samples at its rows, read back as linear keys"``).
    relative : float, default 1e-06
        Errors above this fraction of a channel's range get a note saying where.
    names : mapping of str to str, optional
        A channel's name in ``back`` where it differs.

    Returns
    -------
    dict of str to dict
        Per channel of ``clip``, :func:`report_entry` of the dense measure against the channel read
        back.

    Notes
    -----
    Times are matched through the clips' time units (a file in seconds against a clip in frames).
    CSV, BVH and Lottie writers report this way.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.
    .. [2] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io import readback
    >>> ref = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> back = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.001)], post="cycle")
    >>> report = readback.report_of_file(mc.Clip({"a": ref}), mc.Clip({"a": back}), target="CSV",
    ...                                   holds="samples at its rows")
    >>> round(report["a"]["max_error"], 6), report["a"]["readers"].keys()
    (0.001, dict_keys(['motioncurves']))
    """
    scale = _units_per_frame(back) / _units_per_frame(clip)
    out: dict[str, dict[str, Any]] = {}
    for name, ch in clip.channels.items():
        other = back.channels.get((names or {}).get(name, name))
        if other is None:
            out[name] = report_entry(Deviation(float("inf"), float("nan"), 0), {"motioncurves": float("inf")},
                                     keys=0, fitted=False, notes=[f"{target} kept no channel {name!r}"])
            continue
        from ..quaternion import QuaternionCurve

        rot = isinstance(ch, QuaternionCurve)
        reader = other if scale == 1.0 else Scaled(other, 1.0 / scale)
        tol = tolerance_of(ch, relative) if not rot else relative
        m = read_back(ch, {"motioncurves": reader}, rotation=rot, tol=None if rot else tol)
        w = m.worst
        notes: list[str] = []
        if w.value > tol:
            lo, hi = (float(x) for x in breaks_of(ch)[[0, -1]])
            inside = (m.grid >= lo) & (m.grid <= hi)
            notes.append(f"error {w.value:.3g} at t={w.at:g}: {target} holds {holds} (over the keys' range: "
                         f"{m.where(inside).value:.3g})")
        n_keys = len(getattr(other, "keys", ()) or ())
        out[name] = report_entry(w, m.each, keys=n_keys, fitted=False, notes=notes)
    return out


def _units_per_frame(clip: Any) -> float:
    """Time units per frame of a clip (1 in frame time, 1/fps in seconds)."""
    return 1.0 if getattr(clip, "time_unit", "frame") == "frame" else 1.0 / float(clip.fps)


def name_in_file(fmt: str, path: str | os.PathLike[str], name: str,
                 channel: Curve | BSplineCurve | QuaternionCurve | None = None) -> str | list[str]:
    r"""The name this package's reader gives a channel written as ``name`` to a ``fmt`` file.

    Parameters
    ----------
    fmt : str
        The target format (:func:`motioncurves.io.format_of`).
    path : str or os.PathLike
        The file (its extension tells a Maya ``.ma`` scene from an ``.anim`` file).
    name : str
        The channel's name in the clip.
    channel : Curve or QuaternionCurve, optional
        The channel (a quaternion channel is four columns of a CSV file).

    Returns
    -------
    str or list of str
        Its name read back: the same, except where the format's naming forces a change (a list
        where one channel is read back as several).

    Notes
    -----
    The writers' naming rules, which the readers invert only partly:

    * USD: ``PRIM.ATTR`` is the attribute ``ATTR`` of the prim at the absolute path ``/PRIM``, read
      back as ``/PRIM.ATTR``;
    * Maya: a channel is written to Maya's attribute (``Hips.Xposition`` as ``Hips.translateX``,
      :func:`motioncurves.io.maya.write_maya`) with its own name recorded in the file, which our
      reader gives back: the name is kept (the report's ``maya_name`` is Maya's);
    * CSV: a quaternion channel ``NAME`` is the four columns ``NAME.x`` .. ``NAME.w``;
    * USD and Maya: a quaternion channel is three Euler-angle channels
      (:func:`motioncurves.io.rotations.euler_names`);
    * every other format keeps the name.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.

    Examples
    --------
    >>> from motioncurves.io.readback import name_in_file
    >>> name_in_file("usd", "ball.usda", "ball.tx"), name_in_file("maya", "ball.ma", "ball.tx")
    ('/ball.tx', 'ball.tx')
    >>> name_in_file("maya", "ball.anim", "ball.tx"), name_in_file("csv", "ball.csv", "ball.tx")
    ('ball.tx', 'ball.tx')
    """

    from ..quaternion import QuaternionCurve

    if fmt == "csv" and isinstance(channel, QuaternionCurve):
        return [f"{name}.{c}" for c in "xyzw"]
    if fmt in ("usd", "maya") and isinstance(channel, QuaternionCurve):  # as Euler angles
        from .rotations import euler_names

        return list(euler_names(fmt, name))
    if fmt == "usd":
        from .usd import usd_name

        prim, attr = usd_name(name)  # collisions are suffixed by write_usd, which reports its own names
        return f"{prim}.{attr}"
    return name


#: why a format renames a channel, for the report's note
_RENAMED_BECAUSE = {"usd": "USD names a channel by its prim's absolute path and the attribute",
                    "maya": "Maya's animCurves are scalar: a rotation is its three Euler-angle curves",
                    "csv": "a CSV file holds a quaternion as one column per component"}


def note_scene_not_kept(report: dict[str, dict[str, Any]], clip: Any, target: str) -> dict[str, dict[str, Any]]:
    """Say once, on the report's first channel, the scene a curves-only target does not keep: a BVH
    source's skeleton (hierarchy, OFFSETs) or a glTF source's node tree (hierarchy, rest transforms),
    and the length unit where one is known (``meta["bvh"]["length_unit"]``; glTF's metres).

    ``report`` is changed in place and returned; nothing is added for a clip without a skeleton,
    nor twice (a writer that calls itself, as the Euler split does)."""
    meta = clip.meta if isinstance(clip.meta, Mapping) else {}
    bvh, gltf = meta.get("bvh"), meta.get("gltf")
    note = None
    if isinstance(bvh, Mapping) and isinstance(bvh.get("joints"), list) and bvh["joints"]:
        n = len(bvh["joints"])
        unit = bvh.get("length_unit")
        note = (f"the BVH skeleton is not written: the hierarchy and OFFSETs of its {n} joint{'s' if n != 1 else ''}"
                + (f" and the length unit ({unit})" if isinstance(unit, str) and unit else "")
                + f"; {target} holds the curves only")
    elif isinstance(gltf, Mapping) and isinstance(gltf.get("skeleton"), Mapping) \
            and isinstance(gltf["skeleton"].get("nodes"), list) and gltf["skeleton"]["nodes"]:
        n = len(gltf["skeleton"]["nodes"])
        note = (f"the glTF node tree is not written: the hierarchy and rest transforms of its {n} node"
                f"{'s' if n != 1 else ''} and the length unit (metres, glTF's); {target} holds the curves only")
    if note is None or not report:
        return report
    if any(note in (e.get("notes") or []) for e in report.values() if isinstance(e, dict)):
        return report
    first = next(iter(report))
    report[first] = {**report[first], "notes": [*report[first].get("notes", []), note]}
    return report


def note_renames(report: dict[str, dict[str, Any]] | None, fmt: str, path: str | os.PathLike[str],
                 clip: Clip | Mapping[str, Clip] | None = None) -> dict[str, dict[str, Any]] | None:
    r"""Say in a writer's report which channels the file renames (nothing silently).

    Parameters
    ----------
    report : dict of str to dict
        The writer's report, per channel of the clip (:func:`report_entry`).
    fmt : str
        The target format.
    path : str or os.PathLike
        The file written.
    clip : Clip, optional
        The clip written (its channels' kinds).

    Returns
    -------
    dict
        The report: each renamed channel's entry gains ``name_in_file`` (its name read back) and a
        note saying so and why. Other shapes (glTF's per-animation report) are returned as they are.

    Notes
    -----
    The names are those of :func:`name_in_file`: a user who reads the file back with this package's
    reader finds each channel under that name; the report says so rather than rename silently.

    References
    ----------
    .. [1] motioncurves documentation, "Interchange" (``docs/interchange.md``): every writer's error
       is measured on the file read back, on the dense grid.

    Examples
    --------
    >>> from motioncurves.io.readback import note_renames
    >>> r = note_renames({"ball.tx": {"max_error": 0.0, "notes": []}}, "usd", "b.usda")
    >>> r["ball.tx"]["name_in_file"], r["ball.tx"]["notes"][0][:31]
    ('/ball.tx', "read back as '/ball.tx' (USD na")
    """
    if not isinstance(report, dict) or fmt not in _RENAMED_BECAUSE:
        return report
    for name, entry in report.items():
        if not isinstance(entry, dict) or not isinstance(name, str):
            continue
        channels = getattr(clip, "channels", None) or {}
        other = entry.get("name_in_file") or name_in_file(fmt, path, name, channels.get(name))
        if other != name:
            entry["name_in_file"] = other
            said = other if isinstance(other, str) else " ".join(other)
            entry["notes"] = [*entry.get("notes", []), f"read back as {said!r} ({_RENAMED_BECAUSE[fmt]})"]
    return report

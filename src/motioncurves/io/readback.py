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

from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..measure import Deviation, angle_deviation, breaks_of, dense_times, deviation

__all__ = ["with_seam", "in_frames", "value_range", "measure", "seam_change", "Evaluator", "at_instants_only",
           "tolerance_of", "report_entry", "read_back", "Measured", "images", "near_marks", "instants_of", "in_windows",
           "Scaled", "sensitive", "regressed", "report_of_file"]


def with_seam(channel: Any, seam: str) -> Any:
    """``channel`` with every cycling side following ``seam`` (the target format's rule)."""
    pre, post = getattr(channel, "pre", None), getattr(channel, "post", None)
    changes = {side: replace(e, seam=seam) for side, e in (("pre", pre), ("post", post))
               if e is not None and getattr(e, "cyclic", False) and e.seam != seam}
    return channel.replace(**changes) if changes else channel


def in_frames(channel: Any, fps: float) -> Any:
    """A second-time channel in frames (times and handles scaled by ``fps``); ``fps == 1`` as is."""
    if fps == 1.0:
        return channel
    from ..edit import retime

    return retime(channel, scale=fps, pivot=0.0)


def value_range(channel: Any) -> float:
    """The channel's value range over its dense grid (keys, segments and two periods of each
    extrapolation): what writers' relative tolerances are fractions of."""
    t = dense_times(channel)
    v = np.asarray(channel(t), dtype=float).reshape(-1)
    v = v[np.isfinite(v)]
    return float(np.ptp(v)) if len(v) else 0.0


def tolerance_of(channel: Any, relative: float) -> float:
    """The absolute tolerance ``relative`` of the channel's range stands for (floor 1e-12)."""
    return max(relative * value_range(channel), 1e-12)


class Evaluator:
    """A reader's evaluation as a callable on arrays (``fn`` takes one float time), with the
    breakpoints of the channel it evaluates (so that the dense grid visits them).

    A time where ``fn`` raises evaluates to NaN (infinitely wrong, :func:`measure`); ``failures``
    lists those times and ``failure`` is the first with its message."""

    def __init__(self, fn: Callable[[float], float], like: Any) -> None:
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

    def __call__(self, t: Any) -> np.ndarray:
        tt = np.atleast_1d(np.asarray(t, dtype=float)).ravel()
        return np.fromiter(map(self._one, tt.tolist()), dtype=float, count=len(tt))


class Scaled:
    """A reader's channel in another time unit: ``Scaled(ch, k)(t) = ch(t / k)`` (a glTF file read
    in seconds, measured against a clip in frames with ``k = fps``); its breakpoints are ``ch``'s
    times ``k``."""

    def __init__(self, channel: Any, scale: float) -> None:
        self.channel = channel
        self.scale = float(scale)
        self.pre, self.post = getattr(channel, "pre", None), getattr(channel, "post", None)
        if hasattr(channel, "evaluate"):
            self.evaluate = lambda t: channel.evaluate(np.asarray(t, dtype=float) / self.scale)

    @property
    def piecewise(self) -> Any:
        return _Breaks(breaks_of(self.channel) * self.scale)

    def __call__(self, t: Any) -> np.ndarray:
        return np.asarray(self.channel(np.asarray(t, dtype=float) / self.scale), dtype=float)


class _Breaks:
    def __init__(self, b: np.ndarray) -> None:
        self.breaks = b


def measure(reference: Any, readers: Mapping[str, Any], *, times: np.ndarray | None = None,
            rotation: bool = False) -> tuple[Deviation, dict[str, float]]:
    """The worst deviation of ``reference`` from every reader (name -> channel or
    :class:`Evaluator`) on the dense grid of the reference and every reader's breakpoints (plus
    ``times``); returns the worst and each reader's figure."""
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


def seam_change(channel: Any, seam: str) -> float:
    """How much the value changes anywhere (exact repetition boundaries, images of jumps in
    backward repetitions) when ``channel``'s cycling sides follow ``seam`` instead of their own."""
    other = with_seam(channel, seam)
    if other is channel:
        return 0.0
    return deviation(channel, other).value


def images(reference: Any, marks: np.ndarray, lo: float, hi: float, unique: bool = True) -> np.ndarray:
    """``marks`` (times inside the keyed range of ``reference``) and their images in every
    repetition of its cycling sides that reaches into [lo, hi] (counted sides: their count), in
    reflected repetitions too: a jump at t_j repeats at t_j + k P, and at t_n + k P - (t_j - t_0)
    in the odd repetitions of ``oscillate``."""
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
    """Which ``grid`` times lie in [m - before, m + after] of some ``m`` in ``times`` (sorted), up to
    ``slack`` (default a few float64 steps: images are computed in another order than the grid's
    own times)."""
    grid = np.asarray(grid, dtype=float)
    if not len(times) or not len(grid):
        return np.zeros(len(grid), bool)
    if slack is None:
        slack = 8 * np.spacing(np.maximum(np.abs(grid), 1.0))
    # the nearest mark at or after g - after - slack
    j = np.searchsorted(times, grid - after - slack, side="left")
    j = np.minimum(j, len(times) - 1)
    m = times[j]
    return (m <= grid + before + slack) & (m >= grid - after - slack)


def in_windows(reference: Any, grid: np.ndarray, windows: list[tuple[float, float]]) -> np.ndarray:
    """Which ``grid`` times lie in one of ``windows`` ((a, b) inside the keyed range of
    ``reference``) or in one of their images in its repetitions (:func:`images`)."""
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


def regressed(reference: Any, reader: Any) -> list[tuple[float, float]]:
    """The segments (t_s, t_s+1) where ``reader`` (a channel read back) has the reference's
    Bezier segment with other handles: a pair at the limit of monotone time (a vertical tangent
    inside the segment, x'(u) = 0) that the reader's anti-regression rule shortens. Near that
    vertical point the value goes as the cube root of the handles' change."""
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


def instants_of(reference: Any, grid: np.ndarray) -> np.ndarray:
    """The ``grid`` times that are breakpoints of ``reference`` or their images in its
    repetitions: instants a format may be unable to hold (a value at a single instant). Under the
    ``far`` seam a time within :data:`~motioncurves.extrapolation.FAR_SNAP` of a repetition
    boundary is on it (Maya's and FBX's integer ticks), so that neighbourhood is the instant."""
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
    """What the readers of a written file evaluate, against the reference, on ``grid``.

    ``errors`` is the largest difference over every reader at each grid time (a time a reader
    cannot evaluate counts as infinitely wrong), ``each`` each reader's figure, ``failures`` each
    failing reader's times where it raised, ``excluded`` the grid times that are instants (by
    default the reference's breakpoints and their images in its repetitions: an error only there
    is a value at a single instant)."""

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


def sensitive(reference: Any, grid: np.ndarray, tol: float, steps: int = 8) -> np.ndarray:
    """The ``grid`` times where ``reference`` itself changes by more than ``tol`` within ``steps``
    float64 steps of the time: a jump (a value at a single instant) or a vertical tangent (a
    Bezier x(u) with x'(u) = 0 inside a segment, where the value goes as the cube root of the time
    and no two evaluations that differ by rounding agree). No reader can be held to the tolerance
    there."""
    grid = np.asarray(grid, dtype=float)
    if not len(grid):
        return np.zeros(0, bool)
    dt = steps * np.spacing(np.maximum(np.abs(grid), 1.0))
    v = np.asarray(reference(grid), dtype=float).reshape(-1)
    lo = np.asarray(reference(grid - dt), dtype=float).reshape(-1)
    hi = np.asarray(reference(grid + dt), dtype=float).reshape(-1)
    with np.errstate(invalid="ignore"):
        return (np.abs(lo - v) > tol) | (np.abs(hi - v) > tol)


def read_back(reference: Any, readers: Mapping[str, Any], *, times: np.ndarray | None = None,
              rotation: bool = False, excluded: np.ndarray | None = None, tol: float | None = None) -> Measured:
    """Measure every reader (name -> channel or :class:`Evaluator`) against ``reference`` on the
    dense grid of the reference and every reader's breakpoints (plus ``times``): see
    :class:`Measured`. ``excluded``: a boolean mask over that grid, or None for
    :func:`instants_of` the reference and, given ``tol``, the times where the reference itself is
    that :func:`sensitive`."""
    chans = [r.like if isinstance(r, Evaluator) else r for r in readers.values()]
    grid = dense_times(reference, *chans, times=times)
    if rotation:
        errs = [np.asarray(_angles(reference, r, grid), float) for r in readers.values()]
    else:
        rv = np.asarray(reference(grid), dtype=float).reshape(-1)
        errs = [np.abs(rv - np.asarray(r(grid), dtype=float).reshape(-1)) for r in readers.values()]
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
    if excluded is not None:
        mask = np.asarray(excluded, bool)
    else:
        mask = instants_of(reference, grid)
        if tol is not None and not rotation:
            mask |= sensitive(reference, grid, tol)
    return Measured(grid, err, each, failures, mask, per)


def _angles(reference: Any, reader: Any, grid: np.ndarray) -> np.ndarray:
    from ..quaternion import rotation_angle

    def quats(ch: Any) -> np.ndarray:
        if hasattr(ch, "evaluate"):
            return np.asarray(ch.evaluate(grid), dtype=float).T
        return np.asarray(ch(grid), dtype=float).reshape(len(grid), 4)

    return np.asarray(rotation_angle(quats(reference), quats(reader)), float)


def at_instants_only(reference: Any, reader: Any, tol: float) -> bool:
    """Whether ``reader`` is within ``tol`` of ``reference`` everywhere but exactly at the
    reference's breakpoints and their images (a value a format cannot hold for a single instant)."""
    return read_back(reference, {"r": reader}).between.value <= tol


def report_entry(worst: Deviation, each: Mapping[str, float], *, keys: int, fitted: bool,
                 notes: list[str], **extra: Any) -> dict[str, Any]:
    """One channel's entry of a writer's report: ``keys``, ``max_error`` (absolute, the worst
    reader), ``at`` (the time of the worst error), ``readers`` (each reader's figure), ``fitted``,
    ``notes``."""
    return {"keys": keys, "max_error": float(worst.value), "at": None if np.isnan(worst.at) else float(worst.at),
            "readers": {k: float(v) for k, v in each.items()}, "fitted": fitted, "notes": list(notes), **extra}


def report_of_file(clip: Any, back: Any, *, target: str, holds: str, relative: float = 1e-6,
                   names: Mapping[str, str] | None = None) -> dict[str, dict[str, Any]]:
    """The report of a writer whose file our reader reads back as ``back`` (a clip): per channel
    of ``clip``, :func:`report_entry` of the dense measure against the read-back channel
    (``names`` maps a channel to its name in ``back``; times are matched through the clips' time
    units), with a note where it is over ``relative`` of the channel's range saying where and
    what ``target`` holds (``holds``, e.g. "samples at its rows, read back as linear keys")."""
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

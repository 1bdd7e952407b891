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
from dataclasses import replace
from typing import Any

import numpy as np

from ..measure import Deviation, angle_deviation, breaks_of, dense_times, deviation

__all__ = ["with_seam", "in_frames", "value_range", "measure", "seam_change", "Evaluator", "at_instants_only",
           "tolerance_of", "report_entry"]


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
    breakpoints of the channel it evaluates (so that the dense grid visits them)."""

    def __init__(self, fn: Callable[[float], float], like: Any) -> None:
        self._fn = fn
        self.like = like
        self.pre, self.post = getattr(like, "pre", None), getattr(like, "post", None)

    @property
    def piecewise(self) -> Any:
        return _Breaks(breaks_of(self.like))

    #: the first failure of the reader (time, message), if it failed to evaluate somewhere
    failure: tuple[float, str] | None = None

    def _one(self, x: float) -> float:
        try:
            return float(self._fn(x))
        except Exception as e:  # a reader that cannot evaluate there is infinitely wrong there
            if self.failure is None:
                self.failure = (x, " ".join(str(e).split())[:200])
            return float("nan")

    def __call__(self, t: Any) -> np.ndarray:
        tt = np.atleast_1d(np.asarray(t, dtype=float)).ravel()
        return np.fromiter((self._one(float(x)) for x in tt), dtype=float, count=len(tt))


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


def at_instants_only(reference: Any, reader: Any, tol: float) -> bool:
    """Whether ``reader`` is within ``tol`` of ``reference`` everywhere but exactly at the
    reference's breakpoints (a value a format cannot hold for a single instant)."""
    grid = dense_times(reference, reader.like if isinstance(reader, Evaluator) else reader)
    own = np.asarray(breaks_of(reference), dtype=float)
    lo, hi = float(own[0]), float(own[-1])
    span = hi - lo if hi > lo else 1.0
    # the instants: the breakpoints and their images in the measured repetitions
    images = np.concatenate([own + k * span for k in range(-4, 5)] + [lo + hi - own + k * span for k in range(-4, 5)])
    keep = ~np.isin(grid, images)
    return bool(deviation(reference, reader, grid[keep]).value <= tol)


def report_entry(worst: Deviation, each: Mapping[str, float], *, keys: int, fitted: bool,
                 notes: list[str]) -> dict[str, Any]:
    """One channel's entry of a writer's report: ``keys``, ``max_error`` (absolute, the worst
    reader), ``at`` (the time of the worst error), ``readers`` (each reader's figure), ``fitted``,
    ``notes``."""
    return {"keys": keys, "max_error": float(worst.value), "at": None if np.isnan(worst.at) else float(worst.at),
            "readers": {k: float(v) for k, v in each.items()}, "fitted": fitted, "notes": list(notes)}

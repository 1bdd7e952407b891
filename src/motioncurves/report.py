"""The motion report: where a clip moves too fast, too abruptly, not at all, or leaves its keys.

:func:`motion_report` samples every channel at every frame and flags, per channel:

* ``speed`` / ``acceleration`` / ``jerk``: spans of frames where the first, second or third
  derivative (per second) exceeds a threshold, absolute (``"250"``) or relative to the channel's
  own distribution (``"10sigma"``, the default: above the median of ``|x|`` by ten robust standard deviations,
  1.4826 times the median absolute deviation, over the frames where the channel moves, so that
  holds do not make every motion an outlier; ``"off"`` disables);
* ``discontinuity``: a significant jump of the value, velocity or acceleration at a knot
  (:func:`motioncurves.analysis.discontinuities`, the lowest order at each knot);
* ``overshoot``: a segment that leaves the value range of its two keys by more than
  ``overshoot_tolerance`` (default 0.1%) of the channel's range (:func:`motioncurves.analysis.overshoots`),
  by default only where a handle of the segment is automatic (``overshoot="automatic"``: the
  surprise of automatic tangents; explicit handles, such as a fit's, put extremes between keys on
  purpose), ``"all"`` or ``"off"``;
* ``hold``: at least ``hold_frames`` frames over which the value changes by no more than
  ``hold_tolerance`` per frame (default 1e-6 of the channel's range): a dead hold.

Channels that do not move (a value range below 1e-6 of their magnitude: constant, or rounding
noise of single-precision storage) are listed as constant and not flagged.

Densely keyed linear channels (raw samples) have no exact acceleration between their keys; their
derivatives are taken from the frame samples (Savitzky-Golay cubic fits over about 1/15 s, at
least 5 frames, so sensor noise is not amplified three times over); their discontinuities are
the value jumps and the kinks (velocity jumps) that stand out among the samples' steps and
changes of step (every key of such a channel is a small kink).

Derivative spans that only restate a discontinuity (they lie within the two segments that touch
a flagged discontinuity of lower order on the same channel) are folded into it (its detail says
so). The report renders as text
(:func:`format_text`), JSON (:meth:`MotionReport.to_dict`) and a plot (:func:`motioncurves.plot.
plot_clip` with ``report=``).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from .analysis import discontinuities, overshoots, robust_level, spans_where

if TYPE_CHECKING:
    from .clip import Clip

__all__ = ["Threshold", "Flag", "ChannelSummary", "MotionReport", "motion_report", "format_text",
           "FLAG_KINDS", "DEFAULT_THRESHOLD"]

FLAG_KINDS = ("speed", "acceleration", "jerk", "discontinuity", "overshoot", "hold")
DEFAULT_THRESHOLD = "10sigma"
_DERIV = {"speed": 1, "acceleration": 2, "jerk": 3}


@dataclass(frozen=True)
class Threshold:
    r"""A limit on a derivative: absolute, or relative to the channel's own distribution.

    Parameters
    ----------
    value : float or None
        The limit, in channel units per second to the derivative's order (absolute), or in robust
        standard deviations above the median of ``|x|`` (relative); ``None``: off.
    relative : bool, default False
        Whether ``value`` is relative.

    Raises
    ------
    ValueError
        From :meth:`parse`, for text that is neither a number, ``Nsigma`` nor ``off``, or a negative
        or non-finite value.

    Notes
    -----
    A relative threshold resolves to :math:`\mathrm{median}|x| + N \cdot 1.4826\,\mathrm{MAD}`
    over the frames where the channel moves (holds excluded, so a planted foot does not make every
    step an outlier); :meth:`parse` reads ``"250"``, ``"10sigma"`` and ``"off"``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011 (what
       a plot of a curve's derivatives reveals: jerky motion).
    .. [2] Savitzky, A. and M. J. E. Golay, "Smoothing and differentiation of data by simplified
       least squares procedures", *Analytical Chemistry* 36(8), pp. 1627-1639, 1964.
    .. [3] Rousseeuw, P. J. and C. Croux, "Alternatives to the median absolute deviation",
       *J. American Statistical Association* 88(424), pp. 1273-1283, 1993.

    Examples
    --------
    >>> from motioncurves.report import Threshold
    >>> Threshold.parse("10sigma"), Threshold.parse(250), Threshold.parse("off").value is None
    (Threshold(value=10.0, relative=True), Threshold(value=250.0, relative=False), True)
    """

    value: float | None
    relative: bool = False

    @classmethod
    def parse(cls, spec: str | float | Threshold | None) -> Threshold:
        if isinstance(spec, Threshold):
            return spec
        if spec is None:
            return cls(None)
        if isinstance(spec, (int, float)):
            v = float(spec)
            rel = False
        else:
            s = str(spec).strip().lower()
            if s in ("off", "none", ""):
                return cls(None)
            m = re.fullmatch(r"([0-9.eE+-]+)\s*(sigma|σ)?", s)
            if not m:
                raise ValueError("a threshold is a number (absolute, per second) or Nsigma (relative), "
                                 f"got {spec!r}")
            try:
                v = float(m.group(1))
            except ValueError:
                raise ValueError(f"a threshold is a number or Nsigma, got {spec!r}") from None
            rel = m.group(2) is not None
        if not math.isfinite(v) or v < 0:
            raise ValueError(f"a threshold must be a finite number >= 0, got {spec!r}")
        return cls(v, rel)

    def resolve(self, x: np.ndarray) -> float | None:
        """The absolute limit for samples ``x`` (None: off)."""
        if self.value is None:
            return None
        if not self.relative:
            return self.value
        # the distribution of the channel while it moves: samples of a hold (a foot planted for
        # half a walk cycle) would otherwise pull the median and its spread to zero, and every
        # step would count as an outlier
        a = np.abs(np.asarray(x, dtype=float))
        a = a[np.isfinite(a)]
        moving = a[a > 1e-6 * a.max()] if len(a) else a
        med, sigma = robust_level(moving if len(moving) >= 8 else a)
        return med + self.value * sigma

    def __str__(self) -> str:
        if self.value is None:
            return "off"
        return f"{self.value:g}sigma" if self.relative else f"{self.value:g}"


@dataclass(frozen=True)
class Flag:
    r"""One finding of a motion report: a span (or instant) of one channel, with the frames affected.

    Parameters
    ----------
    kind : str
        ``speed``, ``acceleration``, ``jerk``, ``discontinuity``, ``overshoot`` or ``hold``.
    channel : str
        The sampled channel name.
    t0, t1 : float
        The span, in the clip's time unit.
    frames : (int, int)
        First and last frame affected.
    peak_t : float
        Where the flagged quantity peaks.
    peak : float
        Its value there: a derivative (per second to its order), a jump, an overshoot amount or the
        held value.
    threshold : float or None
        The limit it passed.
    detail : str
        A sentence for people.

    Notes
    -----
    Flags are what :func:`format_text` lists and the plot marks; ``to_dict`` gives the JSON.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011 (what
       a plot of a curve's derivatives reveals: jerky motion).
    .. [2] Savitzky, A. and M. J. E. Golay, "Smoothing and differentiation of data by simplified
       least squares procedures", *Analytical Chemistry* 36(8), pp. 1627-1639, 1964.
    .. [3] Rousseeuw, P. J. and C. Croux, "Alternatives to the median absolute deviation",
       *J. American Statistical Association* 88(424), pp. 1273-1283, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.report import format_text, motion_report
    >>> t = np.arange(49.0)
    >>> x = np.minimum(t / 24, 1.0) + np.where(t == 30, 0.2, 0.0)  # a dolly, then a one-frame bump
    >>> camera = mc.Clip({"camera.tx": mc.Curve([mc.Key(a, float(b), interp="linear") for a, b in zip(t, x)])})
    >>> report = motion_report(camera)
    >>> [(f.kind, f.frames) for f in report.flags][:3]
    [('speed', (23, 23)), ('discontinuity', (24, 24)), ('hold', (24, 29))]
    """

    kind: str
    channel: str
    t0: float  # in the clip's time unit
    t1: float
    frames: tuple[int, int]  # first and last frame affected
    peak_t: float
    peak: float  # derivative (per second^d), jump, overshoot amount or held value
    threshold: float | None
    detail: str

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "channel": self.channel, "t0": self.t0, "t1": self.t1,
                "frames": list(self.frames), "peak_t": self.peak_t, "peak": self.peak,
                "threshold": self.threshold, "detail": self.detail}


@dataclass(frozen=True)
class ChannelSummary:
    r"""One channel's line of a motion report: range, peaks, thresholds used, flag count.

    Parameters
    ----------
    name : str
        The sampled channel name.
    unit : str or None
        Its unit.
    constant : bool
        Whether it does not move (then it is not flagged).
    value_range : (float, float)
        Its smallest and largest value over the frames.
    peak : dict of str to float
        The largest ``|derivative|`` per second to its order, for ``speed``, ``acceleration``,
        ``jerk``.
    thresholds : dict of str to float or None
        The absolute limits the thresholds resolved to.
    flags : int
        The number of flags.
    derivatives : {"exact", "from samples"}, default "exact"
        How the derivatives were taken: from the curve, or (densely keyed linear channels) from
        Savitzky-Golay cubic fits to the frame samples.

    Notes
    -----
    Raw samples have no acceleration between their keys (linear segments), so their derivatives
    come from local cubic least-squares fits over about 1/15 s, which do not amplify sensor
    noise as repeated differences would.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011 (what
       a plot of a curve's derivatives reveals: jerky motion).
    .. [2] Savitzky, A. and M. J. E. Golay, "Smoothing and differentiation of data by simplified
       least squares procedures", *Analytical Chemistry* 36(8), pp. 1627-1639, 1964.
    .. [3] Rousseeuw, P. J. and C. Croux, "Alternatives to the median absolute deviation",
       *J. American Statistical Association* 88(424), pp. 1273-1283, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.report import format_text, motion_report
    >>> t = np.arange(49.0)
    >>> x = np.minimum(t / 24, 1.0) + np.where(t == 30, 0.2, 0.0)  # a dolly, then a one-frame bump
    >>> camera = mc.Clip({"camera.tx": mc.Curve([mc.Key(a, float(b), interp="linear") for a, b in zip(t, x)])})
    >>> report = motion_report(camera)
    >>> s = report.channels[0]
    >>> s.name, s.value_range, s.derivatives
    ('camera.tx', (0.0, 1.2), 'from samples')
    """

    name: str
    unit: str | None
    constant: bool
    value_range: tuple[float, float]
    peak: dict[str, float]  # speed/acceleration/jerk: largest |derivative| per second^d
    thresholds: dict[str, float | None]
    flags: int
    derivatives: str = "exact"  # or "from samples" (densely keyed linear channels)

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "unit": self.unit, "constant": self.constant,
                "value_range": list(self.value_range), "peak": dict(self.peak),
                "thresholds": dict(self.thresholds), "flags": self.flags, "derivatives": self.derivatives}


@dataclass(frozen=True)
class MotionReport:
    r"""Where a clip moves too fast, too abruptly, not at all, or leaves its keys.

    Parameters
    ----------
    source : str or None
        The file the clip came from.
    fps : float
        The clip's frame rate.
    time_unit : str
        The clip's time unit.
    frame_range : (float, float)
        First and last frame examined.
    n_frames : int
        The number of frames.
    settings : dict
        The thresholds and options used.
    channels : list of ChannelSummary
        One per sampled channel.
    flags : list of Flag, optional
        The findings, in channel and time order.

    Notes
    -----
    Built by :func:`motion_report`; renders as text (:func:`format_text`), JSON (``to_dict``) and a
    plot (:func:`motioncurves.plot.plot_clip` with ``report=``).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011 (what
       a plot of a curve's derivatives reveals: jerky motion).
    .. [2] Savitzky, A. and M. J. E. Golay, "Smoothing and differentiation of data by simplified
       least squares procedures", *Analytical Chemistry* 36(8), pp. 1627-1639, 1964.
    .. [3] Rousseeuw, P. J. and C. Croux, "Alternatives to the median absolute deviation",
       *J. American Statistical Association* 88(424), pp. 1273-1283, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.report import format_text, motion_report
    >>> t = np.arange(49.0)
    >>> x = np.minimum(t / 24, 1.0) + np.where(t == 30, 0.2, 0.0)  # a dolly, then a one-frame bump
    >>> camera = mc.Clip({"camera.tx": mc.Curve([mc.Key(a, float(b), interp="linear") for a, b in zip(t, x)])})
    >>> report = motion_report(camera)
    >>> report.n_frames, len(report.flags)
    (49, 6)
    """

    source: str | None
    fps: float
    time_unit: str
    frame_range: tuple[float, float]
    n_frames: int
    settings: dict[str, Any]
    channels: list[ChannelSummary]
    flags: list[Flag] = field(default_factory=list)

    def flags_for(self, channel: str) -> list[Flag]:
        return [f for f in self.flags if f.channel == channel]

    def to_dict(self) -> dict[str, Any]:
        return {"source": self.source, "fps": self.fps, "time_unit": self.time_unit,
                "frame_range": list(self.frame_range), "frames": self.n_frames,
                "settings": dict(self.settings),
                "summary": {k: sum(1 for f in self.flags if f.kind == k) for k in FLAG_KINDS},
                "channels": [c.to_dict() for c in self.channels], "flags": [f.to_dict() for f in self.flags]}


def _unit_label(unit: str | None, d: int) -> str:
    u = unit or "units"
    return u if d == 0 else f"{u}/s" if d == 1 else f"{u}/s^{d}"


def motion_report(clip: Clip, *, channels: Sequence[str] | None = None,
                  speed: str | float | Threshold = DEFAULT_THRESHOLD,
                  acceleration: str | float | Threshold = DEFAULT_THRESHOLD,
                  jerk: str | float | Threshold = DEFAULT_THRESHOLD, hold_frames: int = 6,
                  hold_tolerance: float | None = None, significance: float = 10.0,
                  overshoot_tolerance: float = 1e-3, overshoot: str = "automatic",
                  frames: tuple[float, float] | None = None, source: str | None = None,
                  progress: Callable[[float], None] | None = None) -> MotionReport:
    r"""The motion report of a clip: every channel sampled at every frame and its problems flagged.

    Parameters
    ----------
    clip : Clip
        The clip.
    channels : sequence of str, optional
        Sampled channel names to examine (rotations as ``NAME.x`` ... ``NAME.w``; default all).
    speed, acceleration, jerk : str, float or Threshold, default "10sigma"
        Limits on the first, second and third derivative (per second): absolute (``250``),
        relative (``"10sigma"``) or ``"off"``.
    hold_frames : int, default 6
        The shortest flagged hold, frames.
    hold_tolerance : float, optional
        The largest change per frame of a hold (default 1e-6 of the channel's range).
    significance : float, default 10.0
        Of discontinuities (:func:`motioncurves.analysis.discontinuities`).
    overshoot_tolerance : float, default 0.001
        The smallest flagged overshoot, as a fraction of the channel's range.
    overshoot : {"automatic", "all", "off"}, default "automatic"
        Which segments' overshoots count (``automatic``: where a handle is automatic).
    frames : (float, float), optional
        A (first, last) frame window (default the keyed range).
    source : str, optional
        The file name to record.
    progress : callable, optional
        Called with the fraction done, 0 to 1.

    Returns
    -------
    MotionReport
        The findings.

    Raises
    ------
    ValueError
        For an unknown ``overshoot`` mode, a ``hold_frames`` below 2, or thresholds that cannot be
        parsed.
    KeyError
        For a channel name the clip does not have.

    Notes
    -----
    Every channel is sampled at every frame. Speed, acceleration and jerk (per second) are flagged
    over the spans of frames where they pass their threshold; a relative threshold ``Nsigma`` is
    :math:`\mathrm{median}|x| + N \cdot 1.4826\,\mathrm{MAD}` over the frames where the channel
    moves. Discontinuities are the significant jumps of value, velocity or acceleration at knots
    (:func:`motioncurves.analysis.discontinuities`), overshoots the segments that leave their keys'
    range (:func:`motioncurves.analysis.overshoots`), holds the runs of ``hold_frames`` frames that
    change by at most ``hold_tolerance`` per frame. Densely keyed linear channels (raw samples) take
    their derivatives from Savitzky-Golay cubic fits over about 1/15 s (at least 5 frames), so
    sensor noise is not amplified three times over. Derivative spans that only restate a flagged
    discontinuity are folded into it. See the module docstring for the details.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011 (what
       a plot of a curve's derivatives reveals: jerky motion).
    .. [2] Savitzky, A. and M. J. E. Golay, "Smoothing and differentiation of data by simplified
       least squares procedures", *Analytical Chemistry* 36(8), pp. 1627-1639, 1964.
    .. [3] Rousseeuw, P. J. and C. Croux, "Alternatives to the median absolute deviation",
       *J. American Statistical Association* 88(424), pp. 1273-1283, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.report import format_text, motion_report
    >>> t = np.arange(49.0)
    >>> x = np.minimum(t / 24, 1.0) + np.where(t == 30, 0.2, 0.0)  # a dolly, then a one-frame bump
    >>> camera = mc.Clip({"camera.tx": mc.Curve([mc.Key(a, float(b), interp="linear") for a, b in zip(t, x)])})
    >>> report = motion_report(camera)
    >>> print(format_text(report).splitlines()[0])
    clip: 1 channels, 49 frames (0-48) at 24 fps; 6 flags in 1 channel
    """
    from .analysis import frame_grid

    if overshoot not in ("automatic", "all", "off"):
        raise ValueError(f"overshoot must be automatic, all or off, got {overshoot!r}")
    thr = {"speed": Threshold.parse(speed), "acceleration": Threshold.parse(acceleration),
           "jerk": Threshold.parse(jerk)}
    if int(hold_frames) != hold_frames or hold_frames < 2:
        raise ValueError(f"hold_frames must be an integer >= 2, got {hold_frames!r}")
    names = list(clip.names) if not channels else list(channels)
    for n in names:
        if n not in clip:
            raise KeyError(f"no channel {n!r} in this clip")
    per = clip.fps if clip.time_unit == "frame" else 1.0  # time units -> seconds factor for derivatives
    to_frame = 1.0 if clip.time_unit == "frame" else clip.fps
    times = frame_grid(clip, 1.0, frames)
    fr = times * to_frame
    # densely keyed linear channels (raw samples: mocap, simulation, bakes): their exact
    # acceleration is zero between keys, so take derivatives of the frame samples instead
    sampled = [_is_sampled(clip[n], len(times)) for n in names]
    win = max(5, int(round(clip.fps / 15.0)) | 1)
    # channels are sampled a block at a time: values and three derivatives of every frame of a
    # long clip (a channel keyed near frame 1e7) would otherwise take 32 bytes per frame each
    block = max(1, BLOCK_SAMPLES // max(1, len(times)))
    cache: dict[int, dict[int, np.ndarray]] = {}

    def rows_of(j: int) -> tuple[dict[int, np.ndarray], int]:
        b0 = j - j % block
        if b0 not in cache:
            cache.clear()
            cache[b0] = _derivative_rows(clip, names[b0:b0 + block], sampled[b0:b0 + block], times, per, win)
        return cache[b0], j - b0

    flags: list[Flag] = []
    summaries: list[ChannelSummary] = []
    lo_f, hi_f = float(fr[0]), float(fr[-1])

    def fspan(t0: float, t1: float) -> tuple[int, int]:
        a, b = t0 * to_frame, t1 * to_frame
        return int(math.floor(a + 1e-9)), int(math.ceil(b - 1e-9))

    for j, name in enumerate(names):
        if progress is not None:
            progress(j / max(1, len(names)))
        ch = clip[name]
        unit = getattr(ch, "unit", None)
        data, jj = rows_of(j)
        v = data[0][jj]
        vr = (float(np.min(v)), float(np.max(v)))
        rng = vr[1] - vr[0]
        # constant, or only rounding noise (float32 storage): nothing to report
        constant = rng <= 1e-6 * max(1.0, float(np.max(np.abs(v))))
        peaks = {k: float(np.max(np.abs(data[d][jj]))) for k, d in _DERIV.items()}
        used: dict[str, float | None] = {}
        mine: list[Flag] = []
        if not constant:
            # discontinuities and overshoots on the exact segments (keyed and B-spline channels)
            pw = getattr(ch, "piecewise", None)
            # per discontinuity: its order, its flag's index and its footprint (the two segments
            # that touch the knot, in frames)
            discs: list[tuple[int, int, float, float]] = []
            if pw is not None:
                br = pw.breaks
                for dsc in discontinuities(pw, significance=significance):
                    t = dsc.t
                    if not (lo_f - 1e-9 <= t * to_frame <= hi_f + 1e-9):
                        continue
                    if sampled[j] and dsc.order > 0:
                        continue  # raw samples kink at every key: their derivatives come from the samples
                    jump = dsc.jump * per ** dsc.order
                    f0, f1 = fspan(t, t)
                    k = int(np.searchsorted(br, t))
                    a = float(br[max(k - 1, 0)]) * to_frame
                    b = float(br[min(k + 1, len(br) - 1)]) * to_frame
                    discs.append((dsc.order, len(mine), a, b))
                    mine.append(Flag("discontinuity", name, t, t, (f0, f1), t, jump, None,
                                     f"{dsc.what} jumps by {jump:+.4g} {_unit_label(unit, dsc.order)} "
                                     f"({dsc.left * per ** dsc.order:.4g} -> "
                                     f"{dsc.right * per ** dsc.order:.4g})"))
                if sampled[j]:
                    _sample_jumps(name, unit, v, times, fr, discs, mine, reach=win // 2, per=per)
                from .curve import Curve

                if isinstance(ch, Curve) and overshoot != "off":
                    kt = ch.times
                    for o in overshoots(pw):
                        if o.amount <= overshoot_tolerance * rng:
                            continue
                        if overshoot == "automatic" and not _automatic(ch, o.segment):
                            continue
                        t0, t1 = float(kt[o.segment]), float(kt[o.segment + 1])
                        if not (lo_f - 1e-9 <= o.t * to_frame <= hi_f + 1e-9):
                            continue
                        mine.append(Flag("overshoot", name, t0, t1, fspan(t0, t1), o.t, o.amount, None,
                                         f"reaches {o.value:.4g} {unit or ''}".rstrip()
                                         + f", {o.amount:.4g} outside its keys' range "
                                         f"[{o.low:.4g}, {o.high:.4g}]"))
            for kind, d in _DERIV.items():
                x = data[d][jj]
                limit = thr[kind].resolve(x)
                used[kind] = limit
                if limit is None:
                    continue
                floor = 1e-9 * max(peaks[kind], 1e-300)
                mask = np.abs(x) > max(limit, floor)
                for i0, i1 in spans_where(fr, mask):
                    ip = i0 + int(np.argmax(np.abs(x[i0:i1 + 1])))
                    host = next((q for q in discs
                                 if q[0] < d and q[2] - 1e-9 <= fr[i0] and fr[i1] <= q[3] + 1e-9), None)
                    if host is not None:  # the footprint of a discontinuity: say so there
                        hf = mine[host[1]]
                        mine[host[1]] = replace(hf, detail=hf.detail + f"; {kind} up to {abs(x[ip]):.4g} "
                                                f"{_unit_label(unit, d)} beside it")
                        continue
                    mine.append(Flag(kind, name, float(times[i0]), float(times[i1]),
                                     (int(round(fr[i0])), int(round(fr[i1]))),
                                     float(times[ip]), float(x[ip]), limit,
                                     f"{kind} up to {abs(x[ip]):.4g} {_unit_label(unit, d)} "
                                     f"(limit {limit:.4g}"
                                     f"{', ' + str(thr[kind]) if thr[kind].relative else ''})"))
            # dead holds, within the channel's keyed range (or its repetitions): before its first
            # key and after its last one a held or straight extrapolation is not a finding
            if len(v) >= hold_frames:
                eps = hold_tolerance if hold_tolerance is not None else 1e-6 * rng
                still = np.abs(np.diff(v)) <= eps
                first, last = _held_range(ch, times)
                for i0, i1 in spans_where(fr[:-1], still):
                    a, b = max(i0, first), min(i1 + 1, last)
                    if b - a + 1 >= hold_frames:
                        mine.append(Flag("hold", name, float(times[a]), float(times[b]),
                                         (int(round(fr[a])), int(round(fr[b]))),
                                         float(times[a]), float(v[a]), eps,
                                         f"holds at {v[a]:.4g} {unit or ''}".rstrip()
                                         + f" for {b - a + 1} frames"))
        mine.sort(key=lambda f: (f.t0, FLAG_KINDS.index(f.kind)))
        flags.extend(mine)
        summaries.append(ChannelSummary(name, unit, bool(constant), vr, peaks, used, len(mine),
                                        "from samples" if sampled[j] else "exact"))
    if progress is not None:
        progress(1.0)
    settings = {"speed": str(thr["speed"]), "acceleration": str(thr["acceleration"]),
                "jerk": str(thr["jerk"]), "hold_frames": int(hold_frames), "hold_tolerance": hold_tolerance,
                "significance": significance,
                "overshoot_tolerance": overshoot_tolerance, "overshoot": overshoot,
                "derivatives": "per second"}
    return MotionReport(source, clip.fps, clip.time_unit, (lo_f, hi_f), len(times), settings, summaries,
                        flags)


def _held_range(ch: Any, times: np.ndarray) -> tuple[int, int]:
    """Indices of ``times`` where a hold counts: from the first key to the last, extended over a
    side whose extrapolation cycles (its repetitions move like the keys)."""
    rot = getattr(ch, "rotation", None)  # a rotation channel's component
    src = rot if rot is not None else ch
    pw = getattr(src, "piecewise", None)
    if pw is not None:
        t0, t1 = pw.domain
    else:
        kt = [k.t for k in src.keys]
        t0, t1 = kt[0], kt[-1]
    pre, post = getattr(src, "pre", None), getattr(src, "post", None)
    first = 0 if pre is not None and pre.cyclic else int(np.searchsorted(times, t0, side="left"))
    last = len(times) - 1 if post is not None and post.cyclic else int(np.searchsorted(times, t1, side="right")) - 1
    return first, last


#: samples (channels x frames) of one block of channels the report holds at once, per derivative
BLOCK_SAMPLES = 1 << 22


def _derivative_rows(clip: Any, names: Sequence[str], sampled: Sequence[bool], times: np.ndarray, per: float,
                     win: int) -> dict[int, np.ndarray]:
    """Values and derivatives 1..3 (per second) of ``names`` at ``times``; for raw sampled channels
    the derivatives come from a Savitzky-Golay fit of the frame samples."""
    if len(names) < len(clip.names):  # a block: sample only its channels (a rotation's components together)
        bases = dict.fromkeys(n if n in clip.channels else n.rpartition(".")[0] for n in names)
        clip = clip.replace(channels={b: clip.channels[b] for b in bases})
    rows = [clip.names.index(n) for n in names]
    data = {d: clip.sample(times, d)[rows] * (per ** d) for d in range(4)}
    if any(sampled) and len(times) >= win:
        from .errors import require

        savgol_filter = require("scipy.signal", None, "the motion report of sampled channels").savgol_filter

        js = np.flatnonzero(sampled)
        for d in (1, 2, 3):
            data[d][js] = savgol_filter(data[0][js], win, 3, deriv=d, delta=1.0 / clip.fps, axis=-1, mode="interp")
    return data


def _automatic(ch: Any, seg: int) -> bool:
    """Whether segment ``seg`` of a keyed curve has an automatically computed handle."""
    from .keys import GIVEN_TANGENTS

    k0, k1 = ch.keys[seg], ch.keys[seg + 1]
    return k0.interp == "bezier" and (k0.out_mode not in GIVEN_TANGENTS or k1.in_mode not in GIVEN_TANGENTS)


def _is_sampled(ch: Any, n_frames: int) -> bool:
    """A keyed channel of linear keys at (about) every frame: raw samples rather than animation."""
    from .curve import Curve

    if not isinstance(ch, Curve) or len(ch.keys) < max(8, n_frames // 2):
        return False
    return all(k.interp == "linear" for k in ch.keys[:-1])


def _frames(f: Flag) -> str:
    a, b = f.frames
    return f"frame {a}" if a == b else f"frames {a}-{b}"


def _sample_jumps(name: str, unit: str | None, v: np.ndarray, times: np.ndarray, fr: np.ndarray,
                  discs: list[tuple[int, int, float, float]], mine: list[Flag], reach: int, per: float) -> None:
    """Jumps between consecutive frame samples of a raw channel (an Euler flip, a swapped
    marker): a step both larger than a tenth of the channel's range and ten robust standard
    deviations above its typical frame-to-frame step; and kinks (velocity jumps) that stand out
    likewise among the changes of step. A flag's footprint (where derivative spans are
    folded into it) reaches ``reach`` frames on each side: the derivative filter's half window."""
    if len(v) < 3:
        return
    d = np.diff(v)
    a = np.abs(d)
    moving = a[a > 1e-6 * a.max()] if a.max() > 0 else a
    med, sigma = robust_level(moving if len(moving) >= 8 else a)
    limit = max(med + 10 * sigma, 0.1 * float(np.ptp(v)))
    jumps = np.flatnonzero(a > limit)
    for i in jumps:
        f0, f1 = int(round(fr[i])), int(round(fr[i + 1]))
        discs.append((0, len(mine), float(fr[i]) - reach, float(fr[i + 1]) + reach))
        mine.append(Flag("discontinuity", name, float(times[i]), float(times[i + 1]), (f0, f1),
                         float(times[i + 1]), float(d[i]), limit,
                         f"value jumps by {d[i]:+.4g} {unit or ''} between frames {f0} and {f1} "
                         f"({a[i] / max(med, 1e-300):.3g}x the typical step)".replace("  ", " ")))
    # a kink: the change of step at a sample that stands out the same way (ten robust sigma above
    # the typical change, and at least 2% of the largest step), away from the value jumps
    if len(v) < 5 or a.max() == 0:
        return
    dd = np.diff(d)  # at samples 1 .. n-2
    b = np.abs(dd)
    moving2 = b[b > 1e-6 * b.max()] if b.max() > 0 else b
    med2, sigma2 = robust_level(moving2 if len(moving2) >= 8 else b)
    limit2 = max(med2 + 10 * sigma2, 0.02 * float(a.max()))
    kinks = np.flatnonzero(b > limit2)
    if len(jumps):
        kinks = kinks[np.min(np.abs(kinks[:, None] - jumps[None, :]), axis=1) > 1]  # not a jump's sides
    # consecutive kinks (a burst of glitches) make one flag, at its largest
    for k0, k1 in _consecutive(kinks):
        k = k0 + int(np.argmax(b[k0:k1 + 1]))
        m = k + 1  # the sample where the step changes most
        vl = d[k] / (times[m] - times[m - 1]) * per
        vr = d[k + 1] / (times[m + 1] - times[m]) * per
        fa, fb = int(round(fr[k0 + 1])), int(round(fr[k1 + 1]))
        discs.append((1, len(mine), float(fr[k0 + 1]) - reach, float(fr[k1 + 1]) + reach))
        where = f"at frame {fa}" if fa == fb else f"in frames {fa}-{fb}, largest at frame {int(round(fr[m]))}"
        mine.append(Flag("discontinuity", name, float(times[k0 + 1]), float(times[k1 + 1]), (fa, fb),
                         float(times[m]), float(vr - vl), limit2,
                         f"velocity jumps by {vr - vl:+.4g} {_unit_label(unit, 1)} ({vl:.4g} -> {vr:.4g}) {where}"))


def _consecutive(idx: np.ndarray) -> list[tuple[int, int]]:
    """Runs of consecutive integers in sorted ``idx``, as (first, last)."""
    if not len(idx):
        return []
    cut = np.flatnonzero(np.diff(idx) > 1)
    starts = np.concatenate(([idx[0]], idx[cut + 1]))
    ends = np.concatenate((idx[cut], [idx[-1]]))
    return [(int(a), int(z)) for a, z in zip(starts, ends, strict=True)]


def format_text(rep: MotionReport, max_per_kind: int | None = 6) -> str:
    r"""A motion report as readable text.

    Parameters
    ----------
    rep : MotionReport
        The report.
    max_per_kind : int, optional
        At most this many flags of each kind per channel (the largest, in time order; default 6;
        ``None``: all). The JSON has them all.

    Returns
    -------
    str
        A summary line, the thresholds, the counts per kind, then per channel its range, peaks and
        flags.

    Notes
    -----
    What ``motioncurves report`` prints; frames are numbered as the clip's frames.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011 (what
       a plot of a curve's derivatives reveals: jerky motion).
    .. [2] Savitzky, A. and M. J. E. Golay, "Smoothing and differentiation of data by simplified
       least squares procedures", *Analytical Chemistry* 36(8), pp. 1627-1639, 1964.
    .. [3] Rousseeuw, P. J. and C. Croux, "Alternatives to the median absolute deviation",
       *J. American Statistical Association* 88(424), pp. 1273-1283, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.report import format_text, motion_report
    >>> t = np.arange(49.0)
    >>> x = np.minimum(t / 24, 1.0) + np.where(t == 30, 0.2, 0.0)  # a dolly, then a one-frame bump
    >>> camera = mc.Clip({"camera.tx": mc.Curve([mc.Key(a, float(b), interp="linear") for a, b in zip(t, x)])})
    >>> report = motion_report(camera)
    >>> print(format_text(report).splitlines()[2])
    found: 1 speed, 0 acceleration, 0 jerk, 3 discontinuity, 0 overshoot, 2 hold
    """
    lines = []
    n_ch = len({f.channel for f in rep.flags})
    head = rep.source or "clip"
    lines.append(f"{head}: {len(rep.channels)} channels, {rep.n_frames} frames "
                 f"({rep.frame_range[0]:g}-{rep.frame_range[1]:g}) at {rep.fps:g} fps; "
                 f"{len(rep.flags)} flag{'s' if len(rep.flags) != 1 else ''} "
                 f"in {n_ch} channel{'s' if n_ch != 1 else ''}")
    s = rep.settings
    lines.append(f"thresholds: speed {s['speed']}, acceleration {s['acceleration']}, jerk {s['jerk']} "
                 "(per second; Nsigma = median + N robust sigma of the channel); "
                 f"holds >= {s['hold_frames']} frames")
    counts = {k: sum(1 for f in rep.flags if f.kind == k) for k in FLAG_KINDS}
    lines.append("found: " + ", ".join(f"{v} {k}" for k, v in counts.items()))
    const = [c.name for c in rep.channels if c.constant]
    for c in rep.channels:
        fl = rep.flags_for(c.name)
        if not fl:
            continue
        lo, hi = c.value_range
        lines.append(f"  {c.name}{' (' + c.unit + ')' if c.unit else ''}: values {lo:.4g}..{hi:.4g}, "
                     f"peak speed {c.peak['speed']:.4g}/s, acceleration {c.peak['acceleration']:.4g}/s^2, "
                     f"jerk {c.peak['jerk']:.4g}/s^3")
        shown = fl
        hidden: dict[str, int] = {}
        if max_per_kind is not None:
            keep: list[Flag] = []
            for kind in FLAG_KINDS:
                of = [f for f in fl if f.kind == kind]
                if len(of) > max_per_kind:
                    top = sorted(of, key=lambda f: -abs(f.peak))[:max_per_kind]
                    hidden[kind] = len(of) - max_per_kind
                    of = top
                keep.extend(of)
            shown = sorted(keep, key=lambda f: (f.t0, FLAG_KINDS.index(f.kind)))
        for f in shown:
            lines.append(f"    {_frames(f):<16} {f.kind:<13} {f.detail}")
        for kind, n in hidden.items():
            lines.append(f"    ... and {n} more {kind} flag{'s' if n != 1 else ''} (the largest are shown; "
                         "--format json lists all)")
    quiet = [c.name for c in rep.channels if not c.constant and not rep.flags_for(c.name)]
    if quiet:
        lines.append(f"  no flags: {len(quiet)} channel{'s' if len(quiet) != 1 else ''}")
    if const:
        lines.append(f"  constant: {len(const)} channel{'s' if len(const) != 1 else ''}"
                     + (f" ({', '.join(const[:6])}{', ...' if len(const) > 6 else ''})" if const else ""))
    return "\n".join(lines) + "\n"

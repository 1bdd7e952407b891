"""Fitting and simplifying: dense samples to a few cubic keys, within a maximum error on the whole curve.

* :func:`fit` (and :func:`fit_clip`, :func:`fit_arrays`, :func:`fit_samples`): dense samples (mocap
  at 30-240 fps, simulation output, a baked channel) to few cubic keys that stay within a maximum
  error of the input *curve*: samples stand for the curve straight between them (as BVH and CSV
  are read), a keyed channel for its own curve. Keys go where the motion needs them; a one-sample
  jump stays a one-sample ramp (a ``linear`` key) unless steps are asked for (``steps``: a
  ``constant`` key, whose cost is reported); the input's holds stay holds; keys are smooth
  (``aligned`` handles, C1) except where the input turns by more than the tolerance at one sample
  (broken, ``free`` tangents). Constant channels become one exact key.
* :func:`simplify` (and :func:`simplify_clip`): remove keys of a keyed curve while it stays within
  a maximum error of the original (or down to a target key count), keeping extrema that stand
  out from their neighbours by more than the tolerance, and the ends of holds (kept with their
  exact values, and flat when they were flat), and steps (constant, step-next and easing segments
  are kept as they are, with their keys).
* :func:`simplify_rotation`: the keys of a quaternion channel that slerp needs within an angle.
* :func:`smooth_values` / :func:`smooth_clip`: Gaussian, zero-phase Butterworth or smoothing-spline
  filtering of noisy samples before fitting, piece by piece between detected steps.
* :func:`euler_filter` / :func:`euler_filter_clip`: remove 360-degree (2 pi) jumps between
  neighbouring keys of Euler rotation channels.

Every error these report (:class:`ChannelFit` ``max_error``, the command line's "largest error") is
measured between the input and the result on the grid of :func:`motioncurves.measure.dense_times`
(every key of both, 8 points per interval and the one-sided limits, two periods of each
extrapolation), in degrees of rotation for quaternion channels.

The fitting method
------------------
The model is a piecewise cubic Hermite spline (value and slope at every key; C0 at corners),
straight over ramps and held over steps: each key is two numbers plus its time, the handles a
third of the neighbouring intervals, so the keys are ordinary ``bezier`` keys that compile to
exact polynomial segments. The input between two consecutive samples is a line (or held), so on
each sample interval the difference of the fit and the input is a cubic, whose largest magnitude
is at an end of the interval or at a root of its derivative: every segment is checked against the
input *exactly* on the whole interval, not at points (:func:`_interval_errors`).

1. Jumps and corners are detected from first and second differences that stand out from both the
   tolerance and the channel's own noise level (its median departure); a jump's two samples
   become the ends of a ramp (or of a step, with ``steps``).
2. Least squares on fixed knots is linear: the values and slopes of all knots of all channels are
   solved in one banded system (upper bandwidth 4), assembled from per-segment power moments, with
   a small bending energy (``BENDING`` times the integral of f''^2, in cubed sample intervals) so
   that of the fits of the samples the smoother is taken: it keeps the fit from bending harder
   than the motion between two keys.
3. Knots are inserted top-down (starting from a coarse grid) into every segment whose largest
   error on the continuous curve exceeds the tolerance, more than one where it is far out (cubic
   error ~ h^4), re-solving only the channels still out of tolerance. A segment of one sample
   interval that is out (its slopes, shared with its neighbours, make it bulge) gets its
   neighbours split; where they cannot be, it becomes a ramp, which is within tolerance wherever
   its two knots are. So every sample interval ends within the tolerance.
4. Knots are then removed bottom-up: every fourth knot at once, each removal refitting the values
   and slopes of its two neighbours on the three segments they touch (a 4x4 least-squares problem
   per window, the outer knots fixed, so the rest of the curve is unchanged; up to ``LAWSON``
   reweighted solves towards the minimax refit, then, where the input turns there by more than
   the tolerance, with the neighbours as corners, again towards the minimax refit: the corner
   of a sample-scale zig-zag is a ``|t|`` whose best cubic is 1/8 of the turn off, the least
   squares' about 3/16) and kept only when that window stays within
   tolerance on the continuous curve. The curve is within tolerance after every step, so the result
   is guaranteed within tolerance; the measure on the honest grid confirms it.
5. Channels of which that fit still keeps more than ``SEGMENT_DENSE`` (20%) of the samples,
   and whose samples turn by more than ``SEGMENT_TURNS`` (2) tolerances (capture noise far above
   the tolerance, where pruning converges on knots that each bought their place; where the noise
   is at the tolerance's scale, segments through the samples would follow it and add jerk) are
   also segmented globally (:func:`_segmentation`): every sample may be a key,
   a candidate segment [i, j] is one cubic Hermite through the values of samples i and j with
   free end slopes, accepted only when it is within the tolerance on every sample interval,
   exactly; the keys are a shortest path over the accepted segments (a breadth-first search),
   the fewest segments of this kind, globally rather than greedily. Jumps stay one-interval
   ramps (steps with ``steps``) that no segment crosses. The slopes are then the least-squares
   C1 spline's with the bending energy where it keeps each segment within the tolerance, each
   remaining segment's own accepted slopes (its keys broken, C0: the input kinks there by more
   than a C1 key can absorb) and, where one slope keeps both segments of a broken key within
   the tolerance, that slope. The channel keeps whichever of the two results has fewer keys.

A channel that is curved between its keys (bezier, easing, B-spline) is sampled every frame, at
its keys, and more densely where the straight line between two samples would leave it by more than
an eighth of the tolerance; it is split where it jumps (dual-valued keys, the ends of held
segments, which are kept exactly), and refitted within a tighter tolerance where the measure still
finds it out. A ``linear`` side of the extrapolation continues with the input's slope, a
``cycle_offset`` side from the input's end values.

Figures (``benchmarks/bench_fit.py``, 0.5% of each channel's value range, on the 1/8-frame grid and
the measure's grid): see docs/editing.md. The 120 fps walk keeps 7.4% of its samples as keys, the
30 fps MocapBank take 8.2%, the Mixamo take 19.0%, the CMU example 24.8% (28.6% with step 4
alone, 34.2% before the bending weight followed the input's turns): its samples turn by 8-60 tolerances a
frame (capture noise), a turn of more than 16 tolerances at a sample needs a key at that very
sample (the best cubic across it is 1/16 of the turn off: 11.3% of the take's samples), and the
greedy longest segments under a linear program without continuity between them (a lower bound
for any keys of cubic segments; ``bench_fit --bound``) need 21.8%.
Least-squares C2 cubic B-splines (:func:`scipy.interpolate.make_lsq_spline`) need more
breakpoints than the fit has keys (a C2 spline has one degree of freedom per knot where a C1
Hermite key has two), and with as many uniform breakpoints their largest error is many times the
tolerance.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from typing import TYPE_CHECKING, Any, Literal, cast, overload

import numpy as np
from numpy.typing import ArrayLike

from .analysis import frame_grid, spans_where
from .curve import Curve
from .errors import require
from .extrapolation import Extrapolation
from .keys import Key
from .piecewise import Piecewise

if TYPE_CHECKING:
    from .clip import Channel, Clip
    from .quaternion import QuaternionCurve

__all__ = [
    "ChannelFit", "parse_tolerance", "fit", "fit_samples", "fit_arrays", "fit_clip", "simplify", "simplify_clip",
    "measured_error",
    "smooth", "smooth_values", "smooth_clip", "euler_filter", "euler_filter_curve", "euler_filter_clip",
    "simplify_rotation", "euler_flip_states", "DEFAULT_MAX_ANGLE",
    "is_rotation_channel", "SMOOTHING_METHODS",
]

#: Default largest rotation error of simplified or fitted quaternion channels, in degrees.
DEFAULT_MAX_ANGLE = 0.1
BAND = 4  # upper bandwidth of the normal matrix (columns vL, mL, vR, mR of a segment)
RIDGE = 1e-9  # slopes without data are pulled towards finite differences with this weight
SPLIT_EXP = 0.35  # pieces per bad segment: (error / tolerance) ** SPLIT_EXP, 2..8
PENALTY = 1e10  # weight that pins fixed values and slopes (then set exactly)
GRID = 32  # initial knot spacing in samples
CORNER_KINK = 1.0  # a knot may become a corner where the input turns by more than this many tolerances
THREADS = min(2, os.cpu_count() or 1)  # channels are fitted in this many groups at once
SMOOTHING_METHODS = ("gaussian", "butterworth", "spline")

Progress = Callable[[float], None]


def parse_tolerance(text: str | float) -> tuple[float, bool]:
    r"""A tolerance as given on the command line: a number, or a percentage of each channel's range.

    Parameters
    ----------
    text : str or float
        ``0.1``, ``"0.1"`` or ``"0.5%"``.

    Returns
    -------
    value : float
        The number (a fraction for a percentage: ``"0.5%"`` gives 0.005).
    relative : bool
        Whether it is relative to each channel's value range.

    Raises
    ------
    ValueError
        For text that is not a number or a percentage, a negative or non-finite value, or a
        percentage above 100%.

    Notes
    -----
    A relative tolerance :math:`r` becomes :math:`r\,(\max v - \min v)` per channel, so one
    setting suits channels of different units (metres, degrees), as animators state fitting
    tolerances. A percentage is a fraction of the range, so it lies in [0%, 100%]: ``"150%"``
    would let a flat line through the middle stand for any curve and is refused as a slip
    (``"1.5%"`` was likely meant); an absolute tolerance of any size is a plain number.

    References
    ----------
    .. [1] de Boor, C. and J. R. Rice, "Least squares cubic spline approximation II: variable
       knots", Purdue University, CSD TR 21, 1968.
    .. [2] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626.
    .. [3] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (fitting motion capture, measuring the error on the curve).

    Examples
    --------
    >>> from motioncurves.fit import parse_tolerance
    >>> parse_tolerance("0.5%"), parse_tolerance(0.1)
    ((0.005, True), (0.1, False))
    """
    if isinstance(text, (int, float)):
        value, rel = float(text), False
    else:
        s = str(text).strip()
        rel = s.endswith("%")
        try:
            value = float(s[:-1] if rel else s)
        except ValueError:
            raise ValueError("a tolerance must be a number or a percentage such as 0.5%, "
                             f"got {text!r}") from None
        if rel:
            value /= 100.0
    if not math.isfinite(value) or value < 0:
        raise ValueError(f"a tolerance must be a finite number >= 0, got {text!r}")
    if rel and value > 1.0:
        raise ValueError(f"a percentage tolerance is a fraction of each channel's value range, at most 100%, "
                         f"got {text!r} (did you mean {value:g}%? an absolute tolerance is a plain number)")
    return value, rel


@dataclass(frozen=True)
class ChannelFit:
    """What fitting (or simplifying) did to one channel, with the error measured on the curve.

    Parameters
    ----------
    name : str
        The channel's name.
    samples : int
        Samples fitted (keys before, for a simplification).
    keys : int
        Keys in the result.
    tolerance : float
        The absolute tolerance used, in the channel's units.
    max_error : float
        The largest difference between input and result on the measure's grid.
    rms_error : float
        The RMS difference on the same grid.
    steps, corners, ramps : int, default 0
        Steps (``constant`` keys), broken-tangent corners and one-sample ramps in the result.
    constant : bool, default False
        The channel was constant (one exact key).
    skipped : str, optional
        Why the channel was passed through unchanged.
    step_cost : float, default 0.0
        The largest error on the steps the fit was asked to make.
    at : float, optional
        The time of ``max_error``; None (JSON ``null`` in :meth:`to_dict`) where the error is 0
        (every time attains it: no time to name) or nothing was measured.

    Notes
    -----

    ``max_error`` is measured between the input channel and the result on the grid of
    :func:`motioncurves.measure.dense_times` (every key of both, 8+ points per interval, one-sided
    limits, two periods of each extrapolation), in the channel's units (degrees for quaternion
    channels), ``at`` the time where it is largest; ``rms_error`` is the RMS on the same grid.
    ``step_cost`` is the largest error on the steps a fit was asked to make (``steps=True``).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (measuring an approximation on the continuous curve).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.fit import fit
    >>> t = np.arange(120.0)
    >>> curve, report = fit(np.sin(t / 10), 0.01, times=t, full_output=True)
    >>> report.keys, report.max_error <= report.tolerance
    (8, True)
    """

    name: str
    samples: int  # samples fitted (keys before, for simplify)
    keys: int
    tolerance: float
    max_error: float
    rms_error: float
    steps: int = 0
    corners: int = 0
    constant: bool = False
    skipped: str | None = None  # why a channel was passed through unchanged
    ramps: int = 0
    step_cost: float = 0.0
    at: float | None = None

    def __post_init__(self) -> None:
        if self.at is not None and (not math.isfinite(self.at) or self.max_error == 0):
            object.__setattr__(self, "at", None)  # no maximum to place (see ``at``)

    def to_dict(self) -> dict[str, Any]:
        at = self.at
        return {"name": self.name, "samples": self.samples, "keys": self.keys, "tolerance": self.tolerance,
                "max_error": self.max_error, "at": at, "rms_error": self.rms_error, "steps": self.steps,
                "step_cost": self.step_cost, "ramps": self.ramps, "corners": self.corners,
                "constant": self.constant, "skipped": self.skipped}


# ================================================================================================
# The core: many channels' samples, flattened, fitted at once
# ================================================================================================


@dataclass
class _Samples:
    """Samples of many channels, flattened: channel c owns t[off[c]:off[c+1]] (sorted)."""

    t: np.ndarray
    y: np.ndarray
    off: np.ndarray
    tol: np.ndarray  # (C,)
    #: per sample: the input holds ``y`` until the next sample and jumps there (a ``constant``
    #: segment); otherwise it is linear to the next sample. None: linear everywhere.
    held: np.ndarray | None = None
    kink: np.ndarray | None = None  # per sample, :func:`_kinks` (computed when needed)
    bend: np.ndarray | None = None  # per channel, :func:`_bending_weight`
    dt: np.ndarray | None = None  # per channel, :func:`_typical_dt`

    @property
    def n_channels(self) -> int:
        return len(self.off) - 1

    def channel_of(self, g: np.ndarray) -> np.ndarray:
        return np.searchsorted(self.off, g, side="right") - 1

    def subset(self, chans: np.ndarray) -> tuple[_Samples, np.ndarray]:
        """The samples of some channels, and the global sample index of each of their samples."""
        idx = np.concatenate([np.arange(self.off[c], self.off[c + 1]) for c in chans])
        lens = self.off[chans + 1] - self.off[chans]
        off = np.concatenate([[0], np.cumsum(lens)])
        held = None if self.held is None else self.held[idx]
        return _Samples(self.t[idx], self.y[idx], off, self.tol[chans], held), idx


@dataclass
class _State:
    """A C1 cubic Hermite spline per channel (C0 at corners, held over step segments, straight
    over ramp segments).

    ``fix_v``/``fix_m`` knots keep the value/slope held in ``v``/``mi``/``mo``; ``protect``ed knots
    are never removed. Step and ramp segments span one sample interval."""

    knots: np.ndarray  # global sample indices, sorted; every channel's first and last sample
    corner: np.ndarray  # bool per knot: separate in/out slopes
    step: np.ndarray  # bool per knot: the segment starting here is a step (held value)
    v: np.ndarray
    mi: np.ndarray
    mo: np.ndarray
    fix_v: np.ndarray
    fix_m: np.ndarray
    protect: np.ndarray
    ramp: np.ndarray  # bool per knot: the segment starting here is straight (a one-sample ramp)

    def take(self, sel: np.ndarray) -> _State:
        return _State(*(getattr(self, f)[sel] for f in _STATE_FIELDS))


_STATE_FIELDS = ("knots", "corner", "step", "v", "mi", "mo", "fix_v", "fix_m", "protect", "ramp")


def _new_state(knots: np.ndarray, corner: np.ndarray | None = None, step: np.ndarray | None = None,
               ramp: np.ndarray | None = None) -> _State:
    n = len(knots)
    z = np.zeros(n, bool)
    return _State(knots, z.copy() if corner is None else corner, z.copy() if step is None else step,
                  np.zeros(n), np.zeros(n), np.zeros(n), z.copy(), z.copy(), z.copy(),
                  z.copy() if ramp is None else ramp)


def _merge(st: _State, add: np.ndarray) -> _State:
    """``st`` with new free knots at the sample indices ``add`` (not already knots)."""
    k2 = np.concatenate([st.knots, add])
    order = np.argsort(k2, kind="stable")
    extra = _new_state(add)
    return _State(*(np.concatenate([getattr(st, f), getattr(extra, f)])[order] for f in _STATE_FIELDS))


def _layout(p: _Samples, knots: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(last, seglen, seg): whether each knot is its channel's last, the number of samples of the
    segment starting at each knot (the channel's last sample counted in its last segment), and for
    every sample the knot index starting its segment."""
    nk = len(knots)
    kc = p.channel_of(knots)
    last = np.ones(nk, bool)
    last[:-1] = kc[1:] != kc[:-1]
    seglen = np.zeros(nk, np.int64)
    inner = np.flatnonzero(~last)
    seglen[inner] = knots[inner + 1] - knots[inner]
    ends = inner[last[inner + 1]]
    seglen[ends] += 1
    # a channel with a single knot (one sample): its sample belongs to that knot
    single = last & np.concatenate([[True], last[:-1]])
    seglen[single] = 1
    seg = np.repeat(np.arange(nk), seglen)
    return last, seglen, seg


def _hermite(u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    u2 = u * u
    u3 = u2 * u
    h01 = 3 * u2 - 2 * u3
    return 1.0 - h01, u3 - 2 * u2 + u, h01, u3 - u2


def _segment_poly(p: _Samples, st: _State, seg: np.ndarray, last: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """For samples in segments ``seg`` (knot indices): the segment's polynomial in its parameter
    u = (t - t_left) / h, lowest power first (a0..a3), its left time and length h. Step segments
    hold the left value, ramps are straight."""
    kt = p.t[st.knots]
    r = np.where(last[seg], seg, seg + 1)  # a channel's last knot: a one-sample channel
    tl = kt[seg]
    h = kt[r] - tl
    h = np.where(h > 0, h, 1.0)
    v0, v1 = st.v[seg], st.v[r]
    m0, m1 = h * st.mo[seg], h * st.mi[r]
    a2 = -3.0 * v0 - 2.0 * m0 + 3.0 * v1 - m1
    a3 = 2.0 * v0 + m0 - 2.0 * v1 + m1
    a1 = m0
    step, ramp = st.step[seg], st.ramp[seg]
    flat = step | ramp
    a1 = np.where(step, 0.0, np.where(ramp, v1 - v0, a1))
    a2 = np.where(flat, 0.0, a2)
    a3 = np.where(flat, 0.0, a3)
    return v0, a1, a2, a3, tl, h


def _evaluate(p: _Samples, st: _State, seg: np.ndarray | None = None) -> np.ndarray:
    """The fitted values at every sample."""
    last, _, seg_ = _layout(p, st.knots)
    seg = seg_ if seg is None else seg
    a0, a1, a2, a3, tl, h = _segment_poly(p, st, seg, last)
    u = (p.t - tl) / h
    return cast(np.ndarray, ((a3 * u + a2) * u + a1) * u + a0)


def _cubic_absmax(b0: np.ndarray, b1: np.ndarray, b2: np.ndarray, b3: np.ndarray) -> np.ndarray:
    """max over x in [0, 1] of |b0 + b1 x + b2 x^2 + b3 x^3|, exactly: the ends and the roots of
    the derivative 3 b3 x^2 + 2 b2 x + b1 inside (the stable quadratic formula)."""
    out = np.maximum(np.abs(b0), np.abs(b0 + b1 + b2 + b3))
    A, B, C = 3.0 * b3, 2.0 * b2, b1
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        disc = B * B - 4.0 * A * C
        sq = np.sqrt(np.maximum(disc, 0.0))
        q = -0.5 * (B + np.where(B >= 0, sq, -sq))
        x1 = np.where(A != 0, q / A, np.where(B != 0, -C / B, np.nan))
        x2 = np.where(q != 0, C / q, np.nan)
        real = disc >= 0
        for x in (x1, x2):
            ok = real & (x > 0) & (x < 1)
            val = ((b3 * x + b2) * x + b1) * x + b0
            out = np.where(ok & np.isfinite(val), np.maximum(out, np.abs(val)), out)
    return cast(np.ndarray, out)


def _interval_errors(p: _Samples, st: _State) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The fit against the input taken continuously: linear between consecutive samples (held
    where ``p.held``), the fit's own steps and ramps as they are.

    Returns (per sample i: the largest |fit - input| over [t_i, t_i+1], one-sided limit included;
    for a channel's last sample its own error), and per knot the largest of those over its
    segment and the largest that more knots could reduce (a step segment's jump is what the step
    costs: only the error at its sample counts there); 0 for a channel's last knot.

    On an interval the difference of the segment's cubic and the input's line is a cubic in the
    interval's own parameter x in [0, 1], whose largest magnitude is at an end or a root of its
    derivative (:func:`_cubic_absmax`): the error is exact, not sampled.
    """
    last, seglen, seg = _layout(p, st.knots)
    t, y = p.t, p.y
    n = len(t)
    a0, a1, a2, a3, tl, h = _segment_poly(p, st, seg, last)
    u0 = (t - tl) / h
    ch = p.channel_of(np.arange(n))
    has_next = np.zeros(n, bool)
    has_next[:-1] = ch[1:] == ch[:-1]
    nxt = np.minimum(np.arange(n) + 1, n - 1)
    u1 = np.where(has_next, (t[nxt] - tl) / h, u0)
    w = u1 - u0
    # Taylor coefficients of the segment's polynomial at u0, scaled to x = (u - u0) / w
    P0 = ((a3 * u0 + a2) * u0 + a1) * u0 + a0
    P1 = (3.0 * a3 * u0 + 2.0 * a2) * u0 + a1
    P2 = 3.0 * a3 * u0 + a2
    held = np.zeros(n, bool) if p.held is None else p.held
    dy = np.where(has_next & ~held, y[nxt] - y, 0.0)
    err = _cubic_absmax(P0 - y, P1 * w - dy, P2 * w * w, a3 * w * w * w)
    err = np.where(has_next, err, np.abs(P0 - y))
    point = np.abs(P0 - y)
    starts = np.concatenate([[0], np.cumsum(seglen)[:-1]])
    nk = len(st.knots)
    seg_err = np.zeros(nk)
    fixable = np.zeros(nk)
    inner = np.flatnonzero(~last)
    if len(inner):
        seg_err[inner] = np.maximum.reduceat(err, starts[inner])
        # a step segment (one sample interval): its jump is its cost, its sample's error is not
        fix = np.where(st.step[seg], point, err)
        fixable[inner] = np.maximum.reduceat(fix, starts[inner])
    return err, seg_err, fixable


def _segment_errors(p: _Samples, st: _State) -> tuple[np.ndarray, np.ndarray]:
    """(continuous error per sample interval, the part more knots can reduce per segment)."""
    err, _, fixable = _interval_errors(p, st)
    return err, fixable


def _slope_guess(p: _Samples, knots: np.ndarray, last: np.ndarray) -> np.ndarray:
    """Finite-difference slopes at the knots (neighbouring samples), for the ridge term."""
    g = knots
    first = np.ones(len(g), bool)
    first[1:] = last[:-1]
    lo = np.where(first, g, g - 1)
    hi = np.where(last, g, g + 1)
    same = hi > lo
    dt = p.t[hi] - p.t[lo]
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (p.y[hi] - p.y[lo]) / np.where(dt > 0, dt, 1.0)
    return np.where(same, s, 0.0)


#: The Hermite basis as polynomials in u (lowest power first): h00, h10, h01, h11; the slope
#: columns (1, 3) carry a factor h (the segment's length).
_HB = np.array([[1.0, 0.0, -3.0, 2.0], [0.0, 1.0, -2.0, 1.0], [0.0, 0.0, 3.0, -2.0], [0.0, 0.0, -1.0, 1.0]])
#: _HB products: _HP[a, b] = coefficients (degree 6) of h_a(u) h_b(u)
_HP = np.array([[np.convolve(_HB[a], _HB[b]) for b in range(4)] for a in range(4)])


#: integral over [0, 1] of the products of the Hermite basis' second derivatives
_HG = np.array([[12.0, 6.0, -12.0, 6.0], [6.0, 4.0, -6.0, 2.0], [-12.0, -6.0, 12.0, -6.0], [6.0, 2.0, -6.0, 4.0]])
#: the same in the power basis (a0..a3): integral of (2 a2 + 6 a3 u)^2
_PE = np.array([[0.0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 4.0, 6.0], [0, 0, 6.0, 12.0]])
#: weight of the bending energy (integral of f''^2) against the squared residuals, in cubed
#: sample intervals: the fit is the smoothest least-squares fit of its knots at this weight
#: (less where the input turns by more than ``TURNS`` tolerances a sample: see _bending_weight)
BENDING = 0.3
#: the typical turn of the input at a sample (twice its median distance from the chord of its
#: neighbours), in tolerances, above which the bending weight falls as its inverse square
TURNS = 2.0
#: Lawson iterations (weighted least squares towards the minimax refit) of a pruning window that
#: the least-squares refit leaves out of tolerance, smooth and then with its neighbours as corners
LAWSON = 10


def _bending_weight(p: _Samples) -> np.ndarray:
    r"""Per channel: the weight of the bending energy against the squared residuals,
    ``BENDING`` times the cube of the channel's typical sample interval, times
    :math:`\min(1, (\tau\,\varepsilon / \kappa)^2)` with :math:`\varepsilon` the tolerance,
    :math:`\kappa` the input's typical turn at a sample (twice the median distance of a sample
    from the chord of its neighbours) and :math:`\tau` = ``TURNS``.

    The bending energy :math:`\lambda \int f''^2` trades smoothness against residuals of the
    tolerance's scale, :math:`\varepsilon^2` a sample. Where the input itself turns by
    :math:`\kappa \gg \varepsilon` at every sample (capture noise far above the tolerance: the
    CMU take turns by 8-60 tolerances a sample), every fit within the tolerance bends like the
    input between its keys, and a fixed :math:`\lambda` pulls the least squares out of the
    tolerance and costs keys (the CMU take kept 34% of its samples at the fixed weight, 28%
    with this scaling); where the input is smooth or its noise is at the tolerance's scale the full
    weight keeps the fit from following the noise with bulging segments (jerk the motion
    never had)."""
    if p.bend is None:
        if p.kink is None:
            p.kink = _kinks(p)
        n = len(p.t)
        ch = p.channel_of(np.arange(n))
        inner = np.zeros(n, bool)
        inner[1:-1] = (ch[:-2] == ch[1:-1]) & (ch[2:] == ch[1:-1])
        turn = 2.0 * _channel_median(p.kink, ch, inner, p.n_channels)
        kc = np.searchsorted(ch, np.arange(p.n_channels))  # a sample of each channel
        turn_c = np.where(kc < n, turn[np.minimum(kc, n - 1)], 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = np.where(turn_c > TURNS * p.tol, (TURNS * p.tol / turn_c) ** 2, 1.0)
        p.bend = BENDING * _typical_dt(p) ** 3 * scale
    return p.bend


def _moments(seg: np.ndarray, u: np.ndarray, y: np.ndarray, n: int,
             weight: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Per group: sum of w u^q (q = 0..6) and of w y u^q (q = 0..3) (w = ``weight``, default 1):
    shapes (n, 7) and (n, 4)."""
    m = np.empty((n, 7))
    yq = np.empty((n, 4))
    m[:, 0] = np.bincount(seg, weights=weight, minlength=n)
    w = u.copy() if weight is None else u * weight
    yw = y * w
    yq[:, 0] = np.bincount(seg, weights=y if weight is None else y * weight, minlength=n)
    for q in range(1, 7):
        m[:, q] = np.bincount(seg, weights=w, minlength=n)
        if q < 4:
            yq[:, q] = np.bincount(seg, weights=yw, minlength=n)
            if q < 3:
                yw *= u
        if q < 6:
            w *= u
    return m, yq


def _solve(p: _Samples, st: _State) -> _State:
    """The least-squares C1 Hermite spline on the knots of ``st`` (all channels in one banded
    solve); fixed values and slopes are pinned by a penalty, then set exactly."""
    t, y = p.t, p.y
    knots, corner = st.knots, st.corner
    nk = len(knots)
    last, seglen, seg = _layout(p, knots)
    ncol = np.where(corner, 3, 2)
    col0 = np.concatenate([[0], np.cumsum(ncol)[:-1]])
    n_unknown = int(ncol.sum())
    c_mi = col0 + 1
    c_mo = col0 + 1 + corner.astype(np.int64)
    kt = t[knots]
    hseg = np.zeros(nk)
    inner = np.flatnonzero(~last)
    hseg[inner] = kt[inner + 1] - kt[inner]
    hs = np.where(hseg > 0, hseg, 1.0)
    u = (t - kt[seg]) / hs[seg]
    mom, ymom = _moments(seg, u, y, nk)
    rhs = np.zeros(n_unknown)
    vals: list[np.ndarray] = []
    idx: list[np.ndarray] = []
    # channels of one knot (one sample): the value only
    single = last & np.concatenate([[True], last[:-1]])
    if single.any():
        vals.append(mom[single, 0])
        idx.append(BAND * n_unknown + col0[single])
        np.add.at(rhs, col0[single], ymom[single, 0])
    mom, ymom, h = mom[inner], ymom[inner], hs[inner]
    # the right knot's own sample at u = 1 (it belongs to the next segment otherwise)
    add = ~last[inner + 1]
    mom = mom + add[:, None]
    ymom = ymom + (add * y[knots[inner + 1]])[:, None]
    hpow = np.stack([np.ones_like(h), h, np.ones_like(h), h])  # (4, S)
    cols = (col0[inner], c_mo[inner], col0[inner + 1], c_mi[inner + 1])
    # the bending energy lam * integral of f''^2 over each smooth segment: (lam / h^3) c^T G c
    kci = p.channel_of(knots[inner])
    lam = _bending_weight(p)[kci] / np.maximum(h, 1e-2 * _typical_dt(p)[kci]) ** 3
    lam = np.where(st.step[inner] | st.ramp[inner], 0.0, lam)
    for a in range(4):
        np.add.at(rhs, cols[a], hpow[a] * (ymom @ _HB[a]))
        for b in range(a, 4):
            vals.append(hpow[a] * hpow[b] * (mom @ _HP[a, b] + lam * _HG[a, b]))
            idx.append((BAND + cols[a] - cols[b]) * n_unknown + cols[b])
    # ridge on slopes towards finite differences: keeps slopes without data determined
    hl = np.concatenate([[0.0], hseg[:-1]])
    first = np.ones(nk, bool)
    first[1:] = last[:-1]
    hl = np.where(first, hseg, hl)
    hr = np.where(last, hl, hseg)
    guess = _slope_guess(p, knots, last)
    lam_in = RIDGE * hl * hl
    lam_out = RIDGE * hr * hr
    vals += [np.where(corner, lam_in, lam_in + lam_out), lam_out[corner]]
    idx += [BAND * n_unknown + c_mi, BAND * n_unknown + c_mo[corner]]
    np.add.at(rhs, c_mi, np.where(corner, lam_in, lam_in + lam_out) * guess)
    np.add.at(rhs, c_mo[corner], lam_out[corner] * guess[corner])
    ab = np.bincount(np.concatenate(idx), weights=np.concatenate(vals),
                     minlength=(BAND + 1) * n_unknown).reshape(BAND + 1, n_unknown)
    fv, fm = st.fix_v, st.fix_m
    if fv.any() or fm.any():
        diag = ab[BAND]
        pen_cols = [col0[fv], c_mi[fm], c_mo[fm & corner]]
        pen_vals = [st.v[fv], st.mi[fm], st.mo[fm & corner]]
        for cc, vv in zip(pen_cols, pen_vals, strict=True):
            w = PENALTY * np.maximum(diag[cc], 1.0)
            diag[cc] += w
            rhs[cc] += w * vv
    x = require("scipy.linalg", None, "fitting").solveh_banded(ab, rhs, check_finite=False)
    v, mi, mo = x[col0], x[c_mi], x[c_mo]
    v = np.where(fv, st.v, v)
    mi = np.where(fm, st.mi, mi)
    mo = np.where(fm, st.mo, mo)
    return _State(knots, corner, st.step, v, mi, mo, fv, fm, st.protect, st.ramp)


def _detect(p: _Samples) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Feature knots: steps (both samples around a jump) and corners (slope breaks), per sample.

    With d the first differences (per typical sample interval): a step is a difference that
    departs from what both sides predict (each side's linear extrapolation of its differences) by
    more than ten times the tolerance, twenty times the channel's median departure and ten times
    the local motion per sample (the median |d| of three differences either side), so smooth fast
    motion, sensor jitter and slope changes are not steps. A corner is a sample whose second
    difference departs from the curvature two samples either side (more than twice the tolerance
    and twenty times the channel's median departure), the larger of a pair. Returns
    (is_step_start, is_corner, channel id) as per-sample arrays.
    """
    t, y = p.t, p.y
    n = len(t)
    step = np.zeros(n, bool)
    corner = np.zeros(n, bool)
    ch = p.channel_of(np.arange(n))
    if n < 5:
        return step, corner, ch
    d = np.diff(y) / np.maximum(np.diff(t), 1e-300) * _typical_dt(p)[ch[:-1]]
    same = ch[1:] == ch[:-1]
    r = _departure(d, same)
    tol = p.tol[ch[:-1]]
    noise = _channel_median(r, ch[:-1], same, p.n_channels)
    # ... and is a jump: ten times the local motion per sample (the median |d| of the three
    # differences either side), so that sensor jitter, which zig-zags, is not a step
    ad = np.abs(np.where(same, d, 0.0))
    m = len(d)
    cols = []
    for k in (-3, -2, -1, 1, 2, 3):
        idx = np.clip(np.arange(m) + k, 0, m - 1)
        cols.append(np.where(ch[:-1][idx] == ch[:-1], ad[idx], 0.0))
    local = np.median(np.stack(cols, axis=1), axis=1)
    step[:-1] = (same & (r > np.maximum(10 * tol, 20 * noise)) & (np.abs(d) > 2 * tol) & (tol > 0)
                 & (r > 10.0 * local))
    # corners: second differences (at samples 1..n-2) that stand out from both neighbours
    d2 = np.diff(d)
    same2 = same[1:] & same[:-1]
    r2 = _curvature_departure(d2, same2)
    s2 = np.zeros(n)
    s2[1:-1] = r2
    ok2 = np.zeros(n, bool)
    ok2[1:-1] = same2
    noise2 = _channel_median(s2, ch, ok2, p.n_channels)
    tol_s = p.tol[ch]
    near = np.zeros(n, bool)
    js = np.flatnonzero(step)
    for k in (-1, 0, 1, 2):
        i = js + k
        near[i[(i >= 0) & (i < n)]] = True
    mag = np.zeros(n)
    mag[1:-1] = np.abs(d2)
    cand = ok2 & (s2 > np.maximum(2 * tol_s, 20 * noise2)) & (mag > 2 * tol_s) & ~near & (tol_s > 0)
    # the strongest within two samples either side (a break shows in its neighbours' scores too)
    pad = np.concatenate([[0.0, 0.0], s2, [0.0, 0.0]])
    strongest = np.ones(n, bool)
    for k in (-2, -1, 1, 2):
        other = pad[2 + k:2 + k + n]
        strongest &= (s2 > other) if k > 0 else (s2 >= other)
    corner = cand & strongest
    return step, corner, ch


def _curvature_departure(d2: np.ndarray, same2: np.ndarray) -> np.ndarray:
    """|d2[j] - mean(d2[j-2], d2[j+2])|: a slope break, even between two samples (where it shows
    in two neighbouring second differences), against the curvature around it."""
    n = len(d2)
    ok = same2.copy()
    okl = np.zeros(n, bool)
    okr = np.zeros(n, bool)
    okl[2:] = ok[2:] & ok[1:-1] & ok[:-2]
    okr[:-2] = ok[:-2] & ok[1:-1] & ok[2:]
    left = np.concatenate([[0.0, 0.0], d2[:-2]])
    right = np.concatenate([d2[2:], [0.0, 0.0]])
    ref = np.where(okl & okr, 0.5 * (left + right), np.where(okl, left, np.where(okr, right, d2)))
    return np.where(ok, np.abs(d2 - ref), 0.0)


def _departure(d: np.ndarray, same: np.ndarray) -> np.ndarray:
    """Per entry: how far d lies outside the interval between the two one-sided linear predictions
    (2 d[j-1] - d[j-2] from the left, 2 d[j+1] - d[j+2] from the right; constant predictions
    where only one neighbour is in the same channel, then the distance to the one there is)."""
    n = len(d)
    big = np.inf
    ok1 = np.zeros(n, bool)  # d[j-1] usable
    ok1[1:] = same[1:] & same[:-1]
    ok2 = np.zeros(n, bool)  # d[j-2] usable too
    ok2[2:] = ok1[2:] & ok1[1:-1]
    ok1r = np.zeros(n, bool)
    ok1r[:-1] = same[:-1] & same[1:]
    ok2r = np.zeros(n, bool)
    ok2r[:-2] = ok1r[:-2] & ok1r[1:-1]
    prev1 = np.concatenate([[0.0], d[:-1]])
    prev2 = np.concatenate([[0.0, 0.0], d[:-2]])
    next1 = np.concatenate([d[1:], [0.0]])
    next2 = np.concatenate([d[2:], [0.0, 0.0]])
    pl = np.where(ok2, 2 * prev1 - prev2, prev1)
    pr = np.where(ok2r, 2 * next1 - next2, next1)
    one = np.minimum(np.where(ok1, np.abs(d - pl), big), np.where(ok1r, np.abs(d - pr), big))
    # both sides known: the distance from the interval between the two predictions (a value in
    # between is a blend of the two sides: a slope change between the samples, not a jump)
    lo, hi = np.minimum(pl, pr), np.maximum(pl, pr)
    two = np.maximum(0.0, np.maximum(d - hi, lo - d))
    r = np.where(ok1 & ok1r, two, one)
    return np.where(same & np.isfinite(r), r, 0.0)


def _typical_dt(p: _Samples) -> np.ndarray:
    """Per channel: the median sample interval (cached on ``p``)."""
    if p.dt is not None:
        return p.dt
    out = np.ones(p.n_channels)
    for c in range(p.n_channels):
        tt = p.t[p.off[c]:p.off[c + 1]]
        if len(tt) > 1:
            out[c] = float(np.median(np.diff(tt)))
    p.dt = out
    return out


def _channel_median(r: np.ndarray, ch: np.ndarray, ok: np.ndarray, C: int) -> np.ndarray:
    """The median of r over each channel's ok entries, broadcast back to the entries."""
    out = np.zeros(C)
    bounds = np.searchsorted(ch, np.arange(C + 1))
    for c in range(C):
        sel = r[bounds[c]:bounds[c + 1]][ok[bounds[c]:bounds[c + 1]]]
        if len(sel):
            out[c] = float(np.median(sel))
    return cast(np.ndarray, out[ch])


def _split_points(k: np.ndarray, b: np.ndarray, pieces: np.ndarray, allowed: np.ndarray | None) -> np.ndarray:
    """New knots splitting segments ``b`` (knot index) into ``pieces``; with ``allowed`` (sorted
    sample indices that may become knots) the nearest allowed sample inside each segment, or -1
    where there is none."""
    pc = pieces
    rep = np.repeat(np.arange(len(b)), pc - 1)
    j = np.arange(len(rep)) - np.repeat(np.cumsum(pc - 1) - (pc - 1), pc - 1) + 1
    L = k[b][rep]
    R = k[b + 1][rep]
    q = L + (j * (R - L)) // pc[rep]
    if allowed is None or not len(allowed):
        return cast(np.ndarray, q)
    pos = np.searchsorted(allowed, q)
    lo = allowed[np.clip(pos - 1, 0, len(allowed) - 1)]
    hi = allowed[np.clip(pos, 0, len(allowed) - 1)]
    lo_ok = (lo > L) & (lo < R)
    hi_ok = (hi > L) & (hi < R)
    pick = np.where(lo_ok & hi_ok, np.where(q - lo <= hi - q, lo, hi),
                    np.where(lo_ok, lo, np.where(hi_ok, hi, -1)))
    return pick


def _fit_insert(p: _Samples, st: _State, slack: np.ndarray, allowed: np.ndarray | None = None,
                max_rounds: int = 200, progress: Progress | None = None, ramps: bool = True) -> _State:
    """Insert knots until every segment is within tolerance on the continuous curve
    (:func:`_interval_errors`), re-solving only the channels that still have segments out of
    tolerance. A segment between consecutive samples that is out of tolerance gets its
    neighbours split; where they cannot be (one sample interval too), it becomes a ramp (straight,
    as the input is there; with ``ramps``), which is within tolerance wherever its two knots are."""
    st = _solve(p, st)
    for r in range(max_rounds):
        err, seg_err = _segment_errors(p, st)
        kc = p.channel_of(st.knots)
        bad = seg_err > p.tol[kc] + slack[kc]
        if progress is not None:
            progress(min(0.9, 1.0 - 0.5 ** (r + 1)))
        if not bad.any():
            return st
        k = st.knots
        nk = len(k)
        b = np.flatnonzero(bad)
        length = k[np.minimum(b + 1, nk - 1)] - k[b]
        ratio = seg_err[b] / np.maximum(p.tol[kc[b]], 1e-300)
        pieces = np.clip(np.ceil(ratio ** SPLIT_EXP), 2, 8).astype(np.int64)
        pieces = np.minimum(pieces, length)
        sel = length >= 2
        new = [_split_points(k, b[sel], pieces[sel], allowed)]
        nb = b[~sel]
        changed: np.ndarray | None = None
        if len(nb):  # a bad segment between consecutive samples: split its neighbours
            splittable = np.zeros(nk, bool)
            splittable[:-1] = (kc[1:] == kc[:-1]) & (k[1:] - k[:-1] >= 2)
            left = np.where(nb > 0, splittable[np.maximum(nb - 1, 0)], False)
            right = np.where(nb + 1 < nk, splittable[np.minimum(nb + 1, nk - 1)], False)
            cand = np.concatenate([nb[left] - 1, nb[right] + 1])
            new.append(_split_points(k, cand, np.full(len(cand), 2), allowed))
            if ramps:
                stuck = nb[~left & ~right & ~st.step[nb] & ~st.ramp[nb]]
                if len(stuck):
                    st = st.take(np.arange(nk))
                    st.ramp[stuck] = True
                    changed = np.unique(kc[stuck])
        add = np.unique(np.concatenate(new))
        add = add[(add >= 0) & ~np.isin(add, k)]
        if not len(add) and changed is None:
            return st
        active = np.unique(np.concatenate([p.channel_of(add), [] if changed is None else changed])).astype(np.int64)
        st2 = _merge(st, add) if len(add) else st
        st = _resolve_channels(p, st2, st, active)
    return st


def _resolve_channels(p: _Samples, new: _State, old: _State, active: np.ndarray) -> _State:
    """Solve the channels in ``active`` on the knots of ``new``; the others keep ``old``'s solution
    (their knots are unchanged)."""
    if len(active) == p.n_channels:
        return _solve(p, new)
    kc_new = p.channel_of(new.knots)
    kc_old = p.channel_of(old.knots)
    keep_old = ~np.isin(kc_old, active)
    is_new = np.isin(kc_new, active)
    out = new.take(np.arange(len(new.knots)))
    for f in ("v", "mi", "mo"):
        getattr(out, f)[~is_new] = getattr(old, f)[keep_old]
    sub, idx = p.subset(active)
    pos = np.empty(len(p.t), np.int64)
    pos[idx] = np.arange(len(idx))
    part = new.take(is_new)
    part.knots = pos[part.knots]
    s = _solve(sub, part)
    for f in ("v", "mi", "mo"):
        getattr(out, f)[is_new] = getattr(s, f)
    return out


def _budget_insert(p: _Samples, st: _State, budget: int, allowed: np.ndarray | None) -> _State:
    """Insert up to ``budget`` knots, worst segments first (for a target key count)."""
    st = _solve(p, st)
    while budget > 0:
        err, seg_err = _segment_errors(p, st)
        k = st.knots
        kc = p.channel_of(k)
        splittable = np.zeros(len(k), bool)
        splittable[:-1] = (kc[1:] == kc[:-1]) & (k[1:] - k[:-1] >= 2)
        cand = np.flatnonzero(splittable & (seg_err > 1e-15 * (1 + np.abs(st.v))))
        if not len(cand):
            break
        take = max(1, (budget + 1) // 2)
        order = cand[np.argsort(-seg_err[cand], kind="stable")][:take]
        add = np.unique(_split_points(k, order, np.full(len(order), 2), allowed))
        add = add[(add >= 0) & ~np.isin(add, k)]
        if not len(add):
            break
        add = add[:budget]
        st = _solve(p, _merge(st, add))
        budget -= len(add)
    return st


_HANKEL = np.add.outer(np.arange(4), np.arange(4))


def _prune_phase(p: _Samples, st: _State, phase: int, slack: np.ndarray, dirty: np.ndarray,
                 corners: bool = True) -> tuple[_State, int, np.ndarray]:
    """Remove knots (every fourth candidate, by ``phase``) whose removal keeps the curve within
    tolerance on the continuous curve after refitting the two neighbouring knots' values and
    slopes on the window of the three segments they touch (the outer knots fixed: the rest of the
    curve is unchanged). A window the least-squares refit leaves out of tolerance, by less than
    twice, is refitted by up to ``LAWSON`` reweighted solves towards the minimax refit; where it
    is still out and ``corners`` is true, the neighbours may become corners (their slopes inside
    the window independent of those outside) where the input turns by more than the tolerance;
    the merged segment is smooth. A step segment is never merged; a ramp that is not protected
    (one made where a one-sample segment could not be smooth) may be.

    Windows of candidates four knots apart share no segment, so all are decided at once; each is
    a 4x4 least-squares problem assembled from power moments of its three parts, whose outer
    parts may be smooth, ramps or steps; the retries are made on the windows that need them."""
    k = st.knots
    nk = len(k)
    kc_all = p.channel_of(k)
    last = np.ones(nk, bool)
    last[:-1] = kc_all[1:] != kc_all[:-1]
    first = np.ones(nk, bool)
    first[1:] = last[:-1]
    chan_first = np.maximum.accumulate(np.where(first, np.arange(nk), 0))
    pos = np.arange(nk) - chan_first
    step_before = np.concatenate([[False], st.step[:-1]])
    cand = (~first & ~last & (pos % 4 == phase) & ~st.step & ~step_before & dirty & ~st.protect
            & ~st.fix_v & ~st.fix_m)
    c = np.flatnonzero(cand)
    if not len(c):
        return st, 0, dirty
    cor1, cor2 = st.corner[c - 1].copy(), st.corner[c + 1].copy()
    x, ok, ratio, _ = _refit_windows(p, st, c, cor1, cor2, slack, first, last)
    if LAWSON:
        # Lawson's iteration towards the minimax refit, where that can bring a window within
        retry = np.flatnonzero(~ok & (ratio < 2.0))
        if len(retry):
            x2, ok2, _, _ = _refit_windows(p, st, c[retry], cor1[retry], cor2[retry], slack, first, last,
                                           lawson=LAWSON)
            x[retry] = np.where(ok2[:, None], x2, x[retry])
            ok[retry] |= ok2
    if corners and not ok.all():
        # the neighbours as corners where they are not yet, and where the input itself turns
        # there by more than the tolerance (its sample is farther than that from the chord of
        # the samples either side): the input has a corner at the tolerance's scale
        if p.kink is None:
            p.kink = _kinks(p)
        tol = p.tol[kc_all[c]]
        c1 = cor1 | (~ok & (p.kink[k[c - 1]] > CORNER_KINK * tol))
        c2 = cor2 | (~ok & (p.kink[k[c + 1]] > CORNER_KINK * tol))
        retry = np.flatnonzero(~ok & ((c1 != cor1) | (c2 != cor2)))
        if len(retry):
            x2, ok2, _, _ = _refit_windows(p, st, c[retry], c1[retry], c2[retry], slack, first, last,
                                           lawson=LAWSON)
            x[retry] = np.where(ok2[:, None], x2, x[retry])
            cor1[retry] = np.where(ok2, c1[retry], cor1[retry])
            cor2[retry] = np.where(ok2, c2[retry], cor2[retry])
            ok[retry] |= ok2
    dirty = dirty.copy()
    dirty[c[~ok]] = False
    if not ok.any():
        return st, 0, dirty
    acc = c[ok]
    xa = x[ok]
    ca, cb = cor1[ok], cor2[ok]
    out = st.take(np.arange(nk))
    j1, j2 = acc - 1, acc + 1
    out.corner[j1] = ca
    out.corner[j2] = cb
    out.v[j1] = xa[:, 0]
    out.mo[j1] = xa[:, 1]
    out.mi[j1] = np.where(ca, st.mi[j1], xa[:, 1])
    out.v[j2] = xa[:, 2]
    out.mi[j2] = xa[:, 3]
    out.mo[j2] = np.where(cb, st.mo[j2], xa[:, 3])
    out.ramp[j1] = False  # the merged segment is smooth
    keep = np.ones(nk, bool)
    keep[acc] = False
    for d in range(-3, 4):
        j = acc + d
        dirty[j[(j >= 0) & (j < nk)]] = True
    return out.take(keep), len(acc), dirty[keep]


def _refit_windows(p: _Samples, st: _State, c: np.ndarray, cor1: np.ndarray, cor2: np.ndarray, slack: np.ndarray,
                   first: np.ndarray, last: np.ndarray,
                   lawson: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The windows of removing knots ``c``: the refit (v1, m1, v2, m2) of the two neighbours
    (their other-side slopes kept where ``cor1``/``cor2``), whether each window is within
    tolerance on the continuous curve, its largest error over the tolerance, and the error of
    every sample interval; with ``lawson``, that many Lawson reweightings after the first solve
    (each window keeps its first refit within tolerance)."""
    k = st.knots
    nw = len(c)
    kc = p.channel_of(k[c])
    i1, i2 = c - 1, c + 1
    a_has = ~first[i1]
    b_has = ~last[i2]
    ia = np.where(a_has, c - 2, i1)
    ib = np.where(b_has, c + 2, i2)
    t, y = p.t, p.y
    # the three parts of each window: [k_a, k_1), [k_1, k_2), [k_2, k_b) (+ the channel's last sample)
    b_left = k[ia]
    b_mid = k[i1]
    b_right = k[i2]
    b_end = k[ib] + last[ib]
    mid_end = np.where(b_has, b_right, b_right + 1)  # no right part: the last sample ends the middle one
    lens = np.stack([b_mid - b_left, mid_end - b_mid, b_end - mid_end], axis=1).ravel()  # (3 nw,)
    starts = np.stack([b_left, b_mid, mid_end], axis=1).ravel()
    part = np.repeat(np.arange(3 * nw), lens)
    pstart = np.cumsum(lens) - lens
    gi = np.arange(int(lens.sum())) - pstart[part] + starts[part]
    kt = t[k]
    hp = np.stack([kt[i1] - kt[ia], kt[i2] - kt[i1], kt[ib] - kt[i2]], axis=1)
    hp = np.where(hp > 0, hp, 1.0)
    tl = np.stack([kt[ia], kt[i1], kt[i2]], axis=1).ravel()
    u = (t[gi] - tl[part]) / hp.ravel()[part]
    yy = y[gi]
    # the outer parts' kinds: smooth, straight (ramp) or held (step)
    ramp_a = (a_has & st.ramp[ia])[:, None]
    step_a = (a_has & st.step[ia])[:, None]
    ramp_b = (b_has & st.ramp[i2])[:, None]
    step_b = (b_has & st.step[i2])[:, None]
    hl, hm, hr = hp[:, 0:1], hp[:, 1:2], hp[:, 2:3]
    # the window's continuous error: each sample interval of a part against the input's line
    n_all = len(t)
    nxt = np.minimum(gi + 1, n_all - 1)
    has_next = (gi + 1 < n_all) & (p.channel_of(nxt) == p.channel_of(gi))
    u1 = np.where(has_next, (t[nxt] - tl[part]) / hp.ravel()[part], u)
    w = u1 - u
    held = np.zeros(len(gi), bool) if p.held is None else p.held[gi]
    dy = np.where(has_next & ~held, y[nxt] - yy, 0.0)
    wstart = pstart.reshape(nw, 3)[:, 0]
    bend = _bending_weight(p)[kc][:, None] / np.maximum(hp, 1e-2 * _typical_dt(p)[kc][:, None]) ** 3  # per part
    lin_u = np.array([0.0, 1.0, 0.0, 0.0])
    lin_1mu = np.array([1.0, -1.0, 0.0, 0.0])
    one = np.array([1.0, 0.0, 0.0, 0.0])
    c1, c2 = cor1[:, None], cor2[:, None]
    Q = np.zeros((nw, 3, 4, 4))
    K = np.zeros((nw, 3, 4))
    va, vb = st.v[ia][:, None], st.v[ib][:, None]
    Q[:, 0, 0] = np.where(step_a, 0.0, np.where(ramp_a, lin_u, _HB[2]))
    Q[:, 0, 1] = np.where(c1 | ramp_a | step_a, 0.0, hl * _HB[3])
    K[:, 0] = np.where(step_a, va * one, np.where(
        ramp_a, va * lin_1mu,
        va * _HB[0] + (hl * st.mo[ia][:, None]) * _HB[1] + np.where(c1, hl * st.mi[i1][:, None], 0.0) * _HB[3]))
    Q[:, 1, 0] = _HB[0]
    Q[:, 1, 1] = hm * _HB[1]
    Q[:, 1, 2] = _HB[2]
    Q[:, 1, 3] = hm * _HB[3]
    Q[:, 2, 2] = np.where(step_b, one, np.where(ramp_b, lin_1mu, _HB[0]))
    Q[:, 2, 3] = np.where(c2 | ramp_b | step_b, 0.0, hr * _HB[1])
    K[:, 2] = np.where(step_b, 0.0, np.where(
        ramp_b, vb * lin_u,
        vb * _HB[2] + (hr * st.mi[ib][:, None]) * _HB[3] + np.where(c2, hr * st.mo[i2][:, None], 0.0) * _HB[1]))
    targets = np.stack([st.v[i1], st.mo[i1], st.v[i2], st.mi[i2]], axis=1)
    fixed = np.stack([st.fix_v[i1], st.fix_m[i1], st.fix_v[i2], st.fix_m[i2]], axis=1)
    lam = RIDGE * hm[:, 0] ** 2
    win = part // 3
    limit = p.tol[kc] + slack[kc]

    def solve(weight: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        mom, ymom = _moments(part, u, yy, 3 * nw, weight)
        hank = mom.reshape(nw, 3, 7)[:, :, _HANKEL]  # sums of u^(r+s)
        QW = Q @ hank + bend[:, :, None, None] * (Q @ _PE)
        M = (QW @ Q.transpose(0, 1, 3, 2)).sum(axis=1)
        rhs = ((Q @ ymom.reshape(nw, 3, 4)[..., None]) - (QW @ K[..., None]))[..., 0].sum(axis=1)
        M[:, 1, 1] += lam
        M[:, 3, 3] += lam
        rhs[:, 1] += lam * st.mo[i1]
        rhs[:, 3] += lam * st.mi[i2]
        if fixed.any():  # fixed values/slopes of the two neighbours
            diag = np.diagonal(M, axis1=1, axis2=2)
            wt = np.where(fixed, PENALTY * np.maximum(diag, 1.0), 0.0)
            M = M + wt[:, :, None] * np.eye(4)[None]
            rhs = rhs + wt * targets
        with np.errstate(all="ignore"):
            try:
                x = np.linalg.solve(M, rhs[..., None])[..., 0]
            except np.linalg.LinAlgError:
                return np.zeros((nw, 4)), np.full(nw, np.inf), np.full(len(gi), np.inf)
            x = np.where(fixed, targets, x)
            coef = ((x[:, None, None, :] @ Q)[:, :, 0, :] + K).reshape(3 * nw, 4)
            cf = coef[part]
            a0, a1, a2, a3 = cf[:, 0], cf[:, 1], cf[:, 2], cf[:, 3]
            P0 = ((a3 * u + a2) * u + a1) * u + a0
            P1 = (3.0 * a3 * u + 2.0 * a2) * u + a1
            P2 = 3.0 * a3 * u + a2
            res = np.where(has_next, _cubic_absmax(P0 - yy, P1 * w - dy, P2 * w * w, a3 * w * w * w),
                           np.abs(P0 - yy))
            wmax = np.maximum.reduceat(res, wstart) if len(res) else np.zeros(nw)
        wmax = np.where(np.all(np.isfinite(x), axis=1), wmax, np.inf)
        return x, wmax, res

    x, wmax, res = solve(None)
    ok = wmax <= limit
    weight = np.ones(len(gi))
    for _ in range(lawson):
        if ok.all():
            break
        weight = weight * (res + 1e-3 * p.tol[kc][win])
        weight /= (np.bincount(win, weights=weight, minlength=nw) / np.maximum(np.bincount(win, minlength=nw), 1))[win]
        x2, wmax2, res = solve(weight)
        now = (wmax2 <= limit) & ~ok
        x = np.where(now[:, None], x2, x)
        wmax = np.where(now, wmax2, wmax)
        ok |= now
    return x, ok, wmax / np.maximum(p.tol[kc], 1e-300), res


def _kinks(p: _Samples) -> np.ndarray:
    """Per sample: how far it lies from the chord of its two neighbours (0 at a channel's ends and
    beside a held interval): the corner the input (straight between samples) turns there."""
    n = len(p.t)
    out = np.zeros(n)
    if n < 3:
        return out
    ch = p.channel_of(np.arange(n))
    ok = np.zeros(n, bool)
    ok[1:-1] = (ch[:-2] == ch[1:-1]) & (ch[2:] == ch[1:-1])
    if p.held is not None:
        ok[1:-1] &= ~p.held[:-2] & ~p.held[1:-1]
    t, y = p.t, p.y
    with np.errstate(divide="ignore", invalid="ignore"):  # rows of other channels meet at equal times
        u = (t[1:-1] - t[:-2]) / (t[2:] - t[:-2])
        out[1:-1] = np.where(ok[1:-1], np.abs(y[1:-1] - (y[:-2] + u * (y[2:] - y[:-2]))), 0.0)
    return out


def _prune(p: _Samples, st: _State, slack: np.ndarray, max_cycles: int = 8,
           progress: Progress | None = None, corners: bool = True) -> _State:
    dirty = np.ones(len(st.knots), bool)
    for cycle in range(max_cycles):
        for phase in range(4):
            st, _, dirty = _prune_phase(p, st, phase, slack, dirty, corners)
        if progress is not None:
            progress(min(1.0, (cycle + 1) / 4))
        if not dirty.any():
            break
    return st


def _slack(p: _Samples) -> np.ndarray:
    """Rounding allowance per channel (1e-12 of its magnitude)."""
    C = p.n_channels
    mags = np.zeros(C)
    if len(p.y):
        ch = p.channel_of(np.arange(len(p.y)))
        np.maximum.at(mags, ch, np.abs(p.y))
    return 1e-12 * np.maximum(mags, 1.0)


def _initial_state(p: _Samples, *, corners: bool, steps: bool, grid: int) -> _State:
    """Knots on a coarse grid plus the features: both samples of every jump (a step with
    ``steps``, else a ramp, as the input has it: straight over its one sample interval), of every
    held input interval (a step: the input holds there) and the corners (with ``corners``)."""
    step_s, corner_s, ch = _detect(p)
    if not corners:
        corner_s[:] = False
    jump_s = step_s.copy()
    held = np.zeros(len(p.t), bool) if p.held is None else p.held.copy()
    step_s = held | (jump_s if steps else False)
    ramp_s = jump_s & ~step_s
    parts = [p.off[:-1], p.off[1:] - 1]
    js = np.flatnonzero(step_s | ramp_s)
    parts += [js, js + 1, np.flatnonzero(corner_s)]
    if grid > 1:
        local = np.arange(len(p.t)) - p.off[ch]
        parts.append(np.flatnonzero(local % grid == 0))
    knots = np.unique(np.concatenate(parts)).astype(np.int64)
    st = _new_state(knots, corner_s[knots], step_s[knots], ramp_s[knots])
    st.protect = st.corner | st.step | st.ramp | np.isin(knots, js + 1)
    return st


def _keys_from_fit(t: np.ndarray, v: np.ndarray, mi: np.ndarray, mo: np.ndarray, corner: np.ndarray,
                   step: np.ndarray, ramp: np.ndarray | None = None) -> list[Key]:
    """Bezier keys with handles a third of the neighbouring intervals (exact polynomial segments);
    ``constant`` keys start steps, ``linear`` keys ramps (their handles on the ramp's chord);
    keys whose two slopes differ have broken (``free``) tangents."""
    n = len(t)
    if n == 1:
        return [Key(float(t[0]), float(v[0]), interp="constant", tangent="flat")]
    ramp = np.zeros(n, bool) if ramp is None else np.asarray(ramp, bool)
    h = np.diff(t)
    hin = np.concatenate([[h[0]], h]) / 3.0
    hout = np.concatenate([h, [h[-1]]]) / 3.0
    mi, mo = np.array(mi, dtype=float), np.array(mo, dtype=float)
    r = np.flatnonzero(ramp[:-1])
    chord = (v[r + 1] - v[r]) / h[r]
    mo[r] = chord
    mi[r + 1] = chord
    broken = corner | (mi != mo)
    interp = np.where(step, "constant", np.where(ramp, "linear", "bezier"))
    keys = []
    for i in range(n):
        keys.append(Key(float(t[i]), float(v[i]), interp=str(interp[i]),
                        tangent=("free", "free") if broken[i] else ("aligned", "aligned"),
                        in_handle=(-float(hin[i]), -float(mi[i] * hin[i])),
                        out_handle=(float(hout[i]), float(mo[i] * hout[i]))))
    return keys


def _settings(template: Any) -> dict[str, Any]:
    """The channel settings a fitted curve keeps from the channel it replaces."""
    if template is None:
        return {}
    out: dict[str, Any] = {"pre": template.pre, "post": template.post}
    for name in ("unit", "rotation_order", "meta", "frames_per_unit"):
        val = getattr(template, name, None)
        if val is not None:
            out[name] = val
    return out


# ------------------------------------------------------------------------------------------------
# Segmentation: the fewest cubic segments over the samples (a shortest path)
# ------------------------------------------------------------------------------------------------

#: Channels whose fit keeps more than this share of their samples are also segmented
#: (:func:`_segment_dense`), and take the segmentation where it needs fewer keys.
SEGMENT_DENSE = 0.2
#: ... and whose samples turn by more than this many tolerances (the typical turn, as
#: :func:`_bending_weight` reads it: capture noise far above the tolerance; where the noise is at
#: the tolerance's scale, the segments' slopes would follow it and add jerk the motion never had).
SEGMENT_TURNS = 2.0
#: The longest segment the segmentation tries, in sample intervals: at most this many times the
#: channel's mean segment in the fit, and at most ``SEGMENT_SPAN``, ...
SEGMENT_REACH = 3.0
SEGMENT_SPAN = 64
#: ... and a start is not extended further once the best cubic from it is this many tolerances
#: off at the points (a heuristic: it can only cost keys, never the bound).
SEGMENT_GIVE_UP = 1.5
#: Points per sample interval for the minimax iteration (the acceptance itself is exact).
SEGMENT_POINTS = 8
#: Lawson iterations towards each candidate segment's minimax slopes.
SEGMENT_LAWSON = 12
#: Sweeps over the keys that join broken tangents where both segments allow one slope.
SEGMENT_JOIN = 6
_SEGMENT_BLOCK = 1 << 20  # candidate points per block


def _interval_absmax(y0: np.ndarray, y1: np.ndarray, m0h: np.ndarray, m1h: np.ndarray, u0: np.ndarray,
                     u1: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact max over u in [u0, u1] of |H(u) - line(u)|, H the cubic Hermite with values y0, y1 and
    scaled slopes m0h, m1h at u = 0, 1, the line from ``a`` at u0 to ``b`` at u1 (as
    :func:`_interval_errors`: the Taylor coefficients at u0, :func:`_cubic_absmax`)."""
    a2 = -3.0 * y0 - 2.0 * m0h + 3.0 * y1 - m1h
    a3 = 2.0 * y0 + m0h - 2.0 * y1 + m1h
    w = u1 - u0
    P0 = ((a3 * u0 + a2) * u0 + m0h) * u0 + y0
    P1 = (3.0 * a3 * u0 + 2.0 * a2) * u0 + m0h
    P2 = 3.0 * a3 * u0 + a2
    return _cubic_absmax(P0 - a, P1 * w - (b - a), P2 * w * w, a3 * w * w * w)


def _segment_candidates(p: _Samples, i: np.ndarray, w: int, tol: np.ndarray, slack: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    r"""For segments [i, i + w] (global sample indices of one channel each, w >= 2): whether some
    cubic Hermite through the samples' values at both ends stays within the tolerance of the
    input (linear between samples) on the whole segment, with its end slopes, and the best error
    found at the points (for giving up on a start).

    The error :math:`e(u) = r(u) + m_0 A(u) + m_1 B(u)` (:math:`r` the Hermite of the end values
    less the input, :math:`A = h\,h_{10}`, :math:`B = h\,h_{11}`) is linear in the two slopes. The
    unweighted least squares on ``SEGMENT_POINTS`` points per interval decides most candidates:
    its root-mean-square error is a lower bound of any slopes' largest error (out if above the
    tolerance), and it is often within it at every point already. The rest take ``SEGMENT_LAWSON``
    reweighted solves towards the minimax slopes (Lawson). A candidate is accepted only when
    its exact largest error over every sample interval (:func:`_interval_absmax`) is within the
    tolerance.
    """
    t, y = p.t, p.y
    G = SEGMENT_POINTS
    N = len(i)
    ok = np.zeros(N, bool)
    M0 = np.zeros(N)
    M1 = np.zeros(N)
    best = np.full(N, np.inf)
    q = np.arange(w)
    s = np.arange(G) / G
    step = max(1, _SEGMENT_BLOCK // (w * G))
    for b0 in range(0, N, step):
        ib = i[b0:b0 + step]
        n = len(ib)
        iq = ib[:, None] + q[None, :]  # (n, w): the intervals' first samples
        tq, yq = t[iq], y[iq]
        dtq, dyq = t[iq + 1] - tq, y[iq + 1] - yq
        tt = (tq[:, :, None] + dtq[:, :, None] * s).reshape(n, -1)[:, 1:]
        line = (yq[:, :, None] + dyq[:, :, None] * s).reshape(n, -1)[:, 1:]
        t0, y0, y1 = t[ib][:, None], y[ib][:, None], y[ib + w][:, None]
        h = t[ib + w][:, None] - t0
        u = (tt - t0) / h
        h00, h10, h01, h11 = _hermite(u)
        r = y0 * h00 + y1 * h01 - line
        A, B = h * h10, h * h11
        tl = (tol + slack)[b0:b0 + step]
        m0 = np.zeros(n)
        m1 = np.zeros(n)
        e_best = np.full(n, np.inf)
        live = np.arange(n)  # rows of A, B, r, wt: the candidates still iterating
        wt = np.ones_like(u)
        for it in range(SEGMENT_LAWSON + 1):
            saa, sab, sbb = (wt * A * A).sum(1), (wt * A * B).sum(1), (wt * B * B).sum(1)
            sar, sbr = (wt * A * r).sum(1), (wt * B * r).sum(1)
            with np.errstate(divide="ignore", invalid="ignore"):
                det = saa * sbb - sab * sab
                x0 = (sab * sbr - sbb * sar) / det
                x1 = (sab * sar - saa * sbr) / det
            e = r + x0[:, None] * A + x1[:, None] * B
            ae = np.abs(e)
            emax = ae.max(1)
            better = emax < e_best[live]
            bl = live[better]
            e_best[bl], m0[bl], m1[bl] = emax[better], x0[better], x1[better]
            tol_l = tl[live]
            if it == 0:
                # the least squares' rms error bounds every slopes' largest error from below
                go = (np.sqrt((e * e).mean(1)) <= tol_l) & (emax > tol_l)
            else:
                # within the tolerance, or (a heuristic) still far out after a few solves
                go = (e_best[live] > tol_l) & ((it < 4) | (e_best[live] < 2.0 * tol_l))
            if it == SEGMENT_LAWSON or not go.any():
                break
            nw = (wt * ae)[go] + 1e-300
            wt = nw / nw.sum(1, keepdims=True)
            A, B, r = A[go], B[go], r[go]
            live = live[go]
        # the exact check of the best slopes found, on every sample interval
        hb = h[:, 0]
        uq0 = (tq - t0) / h
        uq1 = (tq + dtq - t0) / h
        err = _interval_absmax(y0, y1, (m0 * hb)[:, None], (m1 * hb)[:, None], uq0, uq1, yq, yq + dyq).max(1)
        ok[b0:b0 + n] = err <= tl
        M0[b0:b0 + n], M1[b0:b0 + n] = m0, m1
        best[b0:b0 + n] = e_best
    return ok, M0, M1, best


def _segmentation(p: _Samples, slack: np.ndarray, steps: bool, span: np.ndarray) -> _State:
    r"""The fewest cubic segments within the tolerance, per channel: a shortest path over the
    samples.

    Every sample may be a key. A candidate segment [i, j] is one cubic Hermite through the values
    of samples i and j with free end slopes (:func:`_segment_candidates`: accepted only when
    within the tolerance on the continuous curve, exactly); the one-interval segments are always
    in (the chord: the input itself). The keys are the shortest path from a channel's first
    sample to its last in the graph of accepted segments (a breadth-first search,
    :func:`scipy.sparse.csgraph.breadth_first_order`, all channels in one graph behind one
    source): the fewest segments of this kind, globally, not greedily. Jumps (:func:`_detect`)
    are both ends of a one-interval ramp (a step with ``steps``) that no segment crosses. The
    keys' slopes are then joined (C1) wherever both segments allow one slope
    (:func:`_join_tangents`); the others stay broken (C0), where the input turns at the key by
    more than the two segments can absorb.

    Candidates are tried for every start and every length up to ``span`` sample intervals (per
    channel), all starts of one length at once; a start is given up once its best cubic is
    ``SEGMENT_GIVE_UP`` tolerances off.
    """
    csgraph = require("scipy.sparse.csgraph", None, "fitting")
    sparse = require("scipy.sparse", None, "fitting")
    t, y = p.t, p.y
    n = len(t)
    C = p.n_channels
    jump, _, ch = _detect(p)
    forced = np.zeros(n, bool)
    forced[p.off[:-1]] = True
    forced[p.off[1:] - 1] = True
    js = np.flatnonzero(jump)
    forced[js] = True
    forced[js + 1] = True
    F = np.cumsum(forced)
    end = p.off[1:][ch] - 1  # each sample's channel's last sample
    tol = p.tol[ch] + slack[ch]
    # one-interval segments: the chord
    i1 = np.flatnonzero(np.arange(n) < end)
    chord = (y[i1 + 1] - y[i1]) / np.where(t[i1 + 1] > t[i1], t[i1 + 1] - t[i1], 1.0)
    src, dst, em0, em1 = [i1], [i1 + 1], [chord], [chord]
    alive = i1[~forced[i1 + 1]]  # starts that can grow past one interval
    reach = np.asarray(span, np.int64)[ch]
    for w in range(2, int(np.max(span, initial=1)) + 1):
        alive = alive[(alive + w <= end[alive]) & (w <= reach[alive])]
        alive = alive[F[alive + w - 1] - F[alive] == 0]  # no forced key strictly inside
        if not len(alive):
            break
        ok, m0, m1, best = _segment_candidates(p, alive, w, tol[alive], np.zeros(len(alive)))
        src.append(alive[ok])
        dst.append(alive[ok] + w)
        em0.append(m0[ok])
        em1.append(m1[ok])
        alive = alive[best <= SEGMENT_GIVE_UP * (p.tol[ch[alive]] + slack[ch[alive]])]
    S = np.concatenate(src)
    D = np.concatenate(dst)
    E0 = np.concatenate(em0)
    E1 = np.concatenate(em1)
    # one graph for all channels: node n is the source, joined to every channel's first sample
    rows = np.concatenate([S, np.full(C, n)])
    cols = np.concatenate([D, p.off[:-1]])
    g = sparse.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n + 1, n + 1))
    _, pred = csgraph.breadth_first_order(g, n, directed=True, return_predecessors=True)
    key = np.zeros(n, bool)
    cur = p.off[1:] - 1
    while len(cur):
        key[cur] = True
        cur = pred[cur]
        cur = cur[(cur >= 0) & (cur < n)]
    knots = np.flatnonzero(key).astype(np.int64)
    # each segment's slopes: look the edge (knot, next knot) up
    kc = ch[knots]
    last = np.ones(len(knots), bool)
    last[:-1] = kc[1:] != kc[:-1]
    code = S * (SEGMENT_SPAN + 1) + (D - S)
    order = np.argsort(code, kind="stable")
    inner = np.flatnonzero(~last)
    want = knots[inner] * (SEGMENT_SPAN + 1) + (knots[inner + 1] - knots[inner])
    at = order[np.searchsorted(code, want, sorter=order)]
    mo = np.zeros(len(knots))
    mi = np.zeros(len(knots))
    mo[inner] = E0[at]
    mi[inner + 1] = E1[at]
    first = np.ones(len(knots), bool)
    first[1:] = last[:-1]
    mi[first] = mo[first]
    mo[last] = mi[last]
    jk = jump[knots] & ~last
    st = _new_state(knots, corner=mi != mo, step=jk if steps else None, ramp=None if steps else jk)
    st.v = y[knots].astype(float)
    st.mi, st.mo = mi, mo
    return _join_tangents(p, _smooth_slopes(p, st, slack), slack)


def _smooth_slopes(p: _Samples, dp: _State, slack: np.ndarray, rounds: int = 4) -> _State:
    """C1 slopes on the segmentation's keys wherever they keep its segments within the tolerance.

    The values stay the samples'; the slopes are the least-squares C1 Hermite's with the bending
    energy (:func:`_solve`); the keys of a segment that is then out of tolerance (exactly, on
    every sample interval) become corners and the channel is solved again, up to ``rounds``
    times; a segment still out then takes the segmentation's own slopes (accepted within the
    tolerance), which it alone uses, its two keys being corners."""
    st = dp.take(np.arange(len(dp.knots)))
    st.corner = np.zeros(len(st.knots), bool)
    st.fix_v = np.ones(len(st.knots), bool)
    kc = p.channel_of(st.knots)
    lim = p.tol[kc] + slack[kc]
    for _ in range(rounds):
        st = _solve(p, st)
        _, seg_err, _ = _interval_errors(p, st)
        bad = np.flatnonzero(seg_err > lim)
        if not len(bad):
            return st
        st.corner[bad] = True
        st.corner[bad + 1] = True
    st = _solve(p, st)
    _, seg_err, _ = _interval_errors(p, st)
    bad = np.flatnonzero(seg_err > lim)
    st.corner[bad] = True
    st.corner[bad + 1] = True
    st.mo[bad] = dp.mo[bad]
    st.mi[bad + 1] = dp.mi[bad + 1]
    return st


def _join_tangents(p: _Samples, st: _State, slack: np.ndarray) -> _State:
    """Join the broken tangents of ``st`` where one slope keeps both neighbouring segments within
    the tolerance (on every sample interval, exactly).

    For a key k between segments L and R (their other slopes held), the error of L at each of
    ``SEGMENT_POINTS`` points per interval is affine in L's right slope, of R in R's left slope:
    each point allows an interval of slopes, and the key joins where the intersection over both
    segments is not empty, at its middle. Keys of one parity are done at once (no two share a
    segment), ``SEGMENT_JOIN`` sweeps in turn; a key that cannot join has each slope moved to the
    middle of what its own segment allows (leaving its neighbours room to join). A change that
    the exact check of its two segments refuses is undone.
    """
    t, y = p.t, p.y
    G = SEGMENT_POINTS
    for sweep in range(SEGMENT_JOIN):
        k = st.knots
        nk = len(k)
        kc = p.channel_of(k)
        inner = np.zeros(nk, bool)
        inner[1:-1] = (kc[:-2] == kc[1:-1]) & (kc[2:] == kc[1:-1])
        flat = st.step | st.ramp
        cand = inner & (st.mi != st.mo)
        cand[1:-1] &= ~flat[:-2] & ~flat[1:-1]
        cand &= (np.arange(nk) % 2) == (sweep % 2)
        K = np.flatnonzero(cand)
        if not len(K):
            continue
        lo_s = np.full((2, len(K)), -np.inf)
        hi_s = np.full((2, len(K)), np.inf)
        for side in (0, 1):  # 0: L = (K-1, K), the slope at its right end; 1: R = (K, K+1), at its left end
            a, b = (K - 1, K) if side == 0 else (K, K + 1)
            ka, kb = k[a], k[b]
            nint = kb - ka
            sid = np.repeat(np.arange(len(K)), nint * G)
            iv = np.repeat(ka - np.cumsum(nint) + nint, nint) + np.arange(int(nint.sum()))
            iv = np.repeat(iv, G)
            s = np.tile(np.arange(G) / G, int(nint.sum()))
            keep = ~((iv == ka[sid]) & (s == 0.0))
            sid, iv, s = sid[keep], iv[keep], s[keep]
            tt = t[iv] + (t[iv + 1] - t[iv]) * s
            line = y[iv] + (y[iv + 1] - y[iv]) * s
            h = (t[kb] - t[ka])[sid]
            u = (tt - t[ka][sid]) / h
            h00, h10, h01, h11 = _hermite(u)
            base = st.v[a][sid] * h00 + st.v[b][sid] * h01 - line
            if side == 0:
                base = base + h * st.mo[a][sid] * h10
                c = h * h11
            else:
                base = base + h * st.mi[b][sid] * h11
                c = h * h10
            tl = (p.tol[kc[K]] + slack[kc[K]])[sid]
            with np.errstate(divide="ignore", invalid="ignore"):
                e1, e2 = (tl - base) / c, (-tl - base) / c
            lo_p, hi_p = np.minimum(e1, e2), np.maximum(e1, e2)
            np.maximum.at(lo_s[side], sid, lo_p)
            np.minimum.at(hi_s[side], sid, hi_p)
        lo, hi = lo_s.max(0), hi_s.min(0)
        can = np.isfinite(lo) & np.isfinite(hi) & (lo <= hi)
        # a key that cannot join: each of its slopes to the middle of what its own segment
        # allows, which leaves the neighbouring keys the most room to join
        own = ~can & np.isfinite(lo_s).all(0) & np.isfinite(hi_s).all(0) & (lo_s <= hi_s).all(0)
        J = K[can | own]
        if not len(J):
            continue
        new = st.take(np.arange(nk))
        m = 0.5 * (lo[can] + hi[can])
        new.mi[K[can]] = m
        new.mo[K[can]] = m
        new.mi[K[own]] = 0.5 * (lo_s[0, own] + hi_s[0, own])
        new.mo[K[own]] = 0.5 * (lo_s[1, own] + hi_s[1, own])
        _, seg_err, _ = _interval_errors(p, new)
        lim = p.tol[kc] + slack[kc]
        bad = (seg_err[J - 1] > lim[J - 1]) | (seg_err[J] > lim[J])
        back = J[bad]
        new.mi[back] = st.mi[back]
        new.mo[back] = st.mo[back]
        new.corner = new.mi != new.mo
        st = new
    return st


def _segment_dense(p: _Samples, st: _State, slack: np.ndarray, steps: bool) -> _State:
    """Where the fit keeps more than ``SEGMENT_DENSE`` of a channel's samples and they turn by more
    than ``SEGMENT_TURNS`` tolerances (capture noise far above the tolerance), also segment it
    (:func:`_segmentation`) and keep whichever needs fewer keys. Channels with held input
    intervals or fixed end values or slopes keep the fit."""
    C = p.n_channels
    kc = p.channel_of(st.knots)
    count = np.bincount(kc, minlength=C)
    lens = np.diff(p.off)
    pinned = np.bincount(kc, weights=(st.fix_v | st.fix_m).astype(float), minlength=C) > 0
    held = np.zeros(C, bool)
    if p.held is not None:
        held = np.bincount(p.channel_of(np.arange(len(p.t))), weights=p.held.astype(float), minlength=C) > 0
    if p.kink is None:
        p.kink = _kinks(p)
    ch = p.channel_of(np.arange(len(p.t)))
    inner = np.zeros(len(p.t), bool)
    inner[1:-1] = (ch[:-2] == ch[1:-1]) & (ch[2:] == ch[1:-1])
    turn = 2.0 * _channel_median(p.kink, ch, inner, C)[p.off[:-1]]  # per channel
    chans = np.flatnonzero((count > SEGMENT_DENSE * lens) & (turn > SEGMENT_TURNS * p.tol) & (lens >= 3)
                           & ~pinned & ~held)
    if not len(chans):
        return st
    sub, idx = p.subset(chans)
    span = np.clip(np.ceil(SEGMENT_REACH * (lens[chans] - 1) / np.maximum(count[chans] - 1, 1)), 2,
                   SEGMENT_SPAN).astype(np.int64)
    seg = _segmentation(sub, slack[chans], steps, span)
    _, seg_err, _ = _interval_errors(sub, seg)
    skc = sub.channel_of(seg.knots)
    out_of = np.bincount(skc, weights=(seg_err > sub.tol[skc] + slack[chans][skc]).astype(float),
                         minlength=len(chans)) > 0
    count2 = np.bincount(skc, minlength=len(chans))
    take = (count2 < count[chans]) & ~out_of
    if not take.any():
        return st
    replaced = np.zeros(C, bool)
    replaced[chans[take]] = True
    keep_old = ~replaced[kc]
    keep_new = take[skc]
    new = seg.take(keep_new)
    new.knots = idx[new.knots]
    old = st.take(keep_old)
    knots = np.concatenate([old.knots, new.knots])
    order = np.argsort(knots, kind="stable")
    return _State(*(np.concatenate([getattr(old, f), getattr(new, f)])[order] for f in _STATE_FIELDS))


# ------------------------------------------------------------------------------------------------
# The fit of many channels' rows (each with its own sample times)
# ------------------------------------------------------------------------------------------------


@dataclass
class _RowFit:
    """One channel's fit: knot sample indices, values, in/out slopes, corner/step/ramp flags, and
    the continuous error of every sample interval (:func:`_interval_errors`)."""

    knots: np.ndarray
    v: np.ndarray
    mi: np.ndarray
    mo: np.ndarray
    corner: np.ndarray
    step: np.ndarray
    ramp: np.ndarray
    err: np.ndarray
    step_cost: float  # the largest error over the step segments (what --steps costs)


def _fit_rows(ts: Sequence[np.ndarray], ys: Sequence[np.ndarray], helds: Sequence[np.ndarray | None],
              tol: np.ndarray, pins: np.ndarray, corners: bool, steps: bool, prune: bool,
              progress: Progress | None) -> list[_RowFit]:
    """Fit moving channels (each at least two samples): ``pins`` (C, 4) are the value and slope of
    the first and of the last knot kept exactly (NaN: free). Channels are fitted in up to
    ``THREADS`` groups at once (numpy releases the GIL in the heavy loops) when there is enough
    work for it to pay."""
    C = len(ts)
    chans = np.arange(C)
    groups = [chans]
    total = sum(len(t) for t in ts)
    if THREADS > 1 and C >= 8 and total >= 100_000:
        groups = [g for g in np.array_split(chans, THREADS) if len(g)]

    def run(g: np.ndarray, prog: Progress | None) -> list[_RowFit]:
        return _fit_group([ts[i] for i in g], [ys[i] for i in g], [helds[i] for i in g], tol[g], pins[g],
                          corners, steps, prune, prog)

    if len(groups) > 1:
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(len(groups)) as pool:
            futs = [pool.submit(run, g, progress if i == 0 else None) for i, g in enumerate(groups)]
            results = [f.result() for f in futs]
    else:
        results = [run(groups[0], progress)]
    out: list[_RowFit | None] = [None] * C
    for g, res in zip(groups, results, strict=True):
        for c, r in zip(g, res, strict=True):
            out[c] = r
    return out  # type: ignore[return-value]


def _fit_group(ts: Sequence[np.ndarray], ys: Sequence[np.ndarray], helds: Sequence[np.ndarray | None],
               tol: np.ndarray, pins: np.ndarray, corners: bool, steps: bool, prune: bool,
               progress: Progress | None) -> list[_RowFit]:
    """Fit channels in one problem (their samples flattened)."""
    C = len(ts)
    lens = np.array([len(t) for t in ts], np.int64)
    off = np.concatenate([[0], np.cumsum(lens)])
    held = None
    if any(h is not None and h.any() for h in helds):
        held = np.concatenate([np.zeros(n, bool) if h is None else h for h, n in zip(helds, lens, strict=True)])
    p = _Samples(np.concatenate(ts), np.concatenate(ys), off, np.asarray(tol, float), held)
    slack = _slack(p)
    st = _initial_state(p, corners=corners, steps=steps, grid=GRID)
    _pin_ends(p, st, pins)

    def part(a: float, b: float) -> Progress | None:
        return None if progress is None else (lambda f: progress(a + (b - a) * f))

    st = _fit_insert(p, st, slack, progress=part(0.0, 0.6), ramps=corners)
    if prune:
        st = _prune(p, st, slack, progress=part(0.6, 0.9), corners=corners)
        if corners:
            st = _segment_dense(p, st, slack, steps)
    err, seg_err, _ = _interval_errors(p, st)
    kc = p.channel_of(st.knots)
    bounds = np.searchsorted(kc, np.arange(C + 1))
    out: list[_RowFit] = []
    for i in range(C):
        sl = slice(bounds[i], bounds[i + 1])
        cost = seg_err[sl][st.step[sl]]
        out.append(_RowFit(np.asarray(st.knots[sl] - p.off[i]), st.v[sl], st.mi[sl], st.mo[sl], st.corner[sl],
                           st.step[sl], st.ramp[sl], err[p.off[i]:p.off[i + 1]],
                           float(cost.max()) if len(cost) else 0.0))
    return out


def _pin_ends(p: _Samples, st: _State, pins: np.ndarray) -> None:
    """Keep the first/last knot's value and slope where ``pins`` gives them (a linear or
    offset-cycling extrapolation continues from them: the fit must end as the input does)."""
    if not np.isfinite(pins).any():
        return
    first = np.searchsorted(st.knots, p.off[:-1])
    last = np.searchsorted(st.knots, p.off[1:] - 1)
    for col, idx in ((0, first), (2, last)):
        vv, mm = pins[:, col], pins[:, col + 1]
        fv, fm = np.isfinite(vv), np.isfinite(mm)
        st.v[idx[fv]] = vv[fv]
        st.fix_v[idx[fv]] = True
        st.mi[idx[fm]] = mm[fm]
        st.mo[idx[fm]] = mm[fm]
        st.fix_m[idx[fm]] = True


def _curve_from(t: np.ndarray, r: _RowFit, template: Any) -> Curve:
    kk = r.knots
    return Curve(_keys_from_fit(t[kk], r.v, r.mi, r.mo, r.corner, r.step, r.ramp), **_settings(template))


@dataclass(frozen=True, eq=False)
class _Polyline:
    """Samples as the curve they stand for, straight between them, with a template's
    extrapolation (the curve of :func:`_linear_curve`, compiled from the arrays without keys)."""

    times: np.ndarray
    values: np.ndarray
    pre: Extrapolation
    post: Extrapolation

    @cached_property
    def piecewise(self) -> Piecewise:
        from .curve import _end_rule

        t, y = self.times, self.values
        slope = np.diff(y) / np.diff(t)
        coef = np.stack([y[:-1], slope], axis=1)
        pre = _end_rule(self.pre, float(y[0]), float(slope[0]) if self.pre.slope is None else self.pre.slope, False)
        post = _end_rule(self.post, float(y[-1]), float(slope[-1]) if self.post.slope is None else self.post.slope,
                         False)
        delta = float(y[-1] - y[0])
        return Piecewise(t, np.zeros(len(t) - 1, np.int8), coef, pre, post, delta, None, delta)

    def __call__(self, times: ArrayLike, derivative: int = 0) -> np.ndarray | float:
        return self.piecewise(times, derivative)


def _reference(t: np.ndarray, y: np.ndarray, template: Any = None) -> Any:
    """The input curve of samples (straight between them, the template's extrapolation)."""
    if len(t) < 2:
        return _linear_curve(t, y, template)
    pre, post = getattr(template, "pre", None), getattr(template, "post", None)
    return _Polyline(np.asarray(t, float), np.asarray(y, float),
                     pre if isinstance(pre, Extrapolation) else Extrapolation(),
                     post if isinstance(post, Extrapolation) else Extrapolation())


def _linear_curve(t: np.ndarray, y: np.ndarray, template: Any = None, held: np.ndarray | None = None) -> Curve:
    """The samples as the curve they stand for: linear keys (``constant`` where ``held``)."""
    hd = np.zeros(len(t), bool) if held is None else held
    keys = tuple(Key.plain(float(a), float(b), "constant" if h else "linear", ("vector", "vector"))
                 for a, b, h in zip(t, y, hd, strict=True))
    return Curve.of_checked_keys(keys, **_settings(template))


def measured_error(reference: Channel, result: Channel) -> tuple[float, float, float]:
    """The difference of a result from a reference channel, measured on the continuous curve.

    Parameters
    ----------
    reference, result : Curve, BSplineCurve or QuaternionCurve
        The two channels (both scalar, or both rotations).

    Returns
    -------
    largest : float
        The largest absolute difference (degrees of rotation for quaternion channels).
    at : float
        The time where it is largest.
    rms : float
        The RMS difference on the same grid.

    Notes
    -----
    On the grid of :func:`motioncurves.measure.dense_times`: every break of both channels, at
    least 8 points per interval, the one-sided limits at every break, two periods into each
    extrapolation (:func:`motioncurves.measure.deviation`); for rotations the angle of
    :math:`p^{-1}q` (:func:`motioncurves.measure.angle_deviation`). The errors every fit and
    simplification reports are this measurement.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (measuring an approximation on the continuous curve).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.fit import measured_error
    >>> a = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)])
    >>> b = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.5)])
    >>> measured_error(a, b)[:2]
    (0.5, 10.0)
    """
    return _measure_all([reference], [result])[0]


def _measure_all(refs: Sequence[Any], outs: Sequence[Any]) -> list[tuple[float, float, float]]:
    """:func:`measured_error` of many pairs. Scalar pairs sharing their grid (an output whose
    breakpoints are among its input's and whose extrapolation modes are its input's has the
    grid of :func:`~motioncurves.measure.dense_times` of its input: the union of breakpoints and
    the sides visited are the same) are evaluated together, in one packed engine call per side;
    a NaN or infinite difference counts as infinite, as in :func:`~motioncurves.measure.deviation`."""
    from .measure import NOISE, angle_deviation, breaks_of, dense_times, refine_rows
    from .piecewise import SegmentTable, _evaluate_pairs, evaluate
    from .quaternion import QuaternionCurve, rotation_angle

    out: list[tuple[float, float, float] | None] = [None] * len(refs)
    grids: dict[tuple[Any, ...], np.ndarray] = {}
    groups: dict[int, list[int]] = {}
    by_id: dict[int, np.ndarray] = {}
    for i, (a, b) in enumerate(zip(refs, outs, strict=True)):
        if isinstance(a, QuaternionCurve):
            grid = dense_times(a, b)
            d = angle_deviation(a, b, grid)
            ang = rotation_angle(np.asarray(a.evaluate(grid)).T, np.asarray(b.evaluate(grid)).T)
            out[i] = (math.degrees(d.value), d.at, math.degrees(float(np.sqrt(np.mean(ang * ang)))))
            continue
        ba, bb = breaks_of(a), breaks_of(b)
        sides = tuple((getattr(c, "pre", None), getattr(c, "post", None)) for c in (a, b))
        same = sides[0] == sides[1] and bool(np.all(np.isin(bb, ba)))
        if same:
            key = (len(ba), float(ba[0]), float(ba[-1]), hash(ba.tobytes()), sides[0])
            cached = grids.get(key)
            if cached is None:
                cached = grids[key] = dense_times(a)
            grid = cached
        else:
            grid = dense_times(a, b)
        by_id[id(grid)] = grid
        groups.setdefault(id(grid), []).append(i)
    from . import _kernels

    # the compiled kernels only where they are loaded already: loading them (numba's import and
    # the cached code, ~1.5-2 s of CPU) costs more than the numpy path takes for one measurement
    # of a take (the walk: 4.6 million evaluations, ~0.7 s)
    packed = bool(_kernels.stats()["loaded"])
    for gid, idx in groups.items():
        grid = by_id[gid]
        if packed:  # one packed call per side, in the compiled kernels (the engine loads them)
            va = evaluate(SegmentTable.pack([refs[i].piecewise for i in idx]), grid)
            vb = evaluate(SegmentTable.pack([outs[i].piecewise for i in idx]), grid)
        else:  # the numpy path, channel by channel (its search is cheapest for one channel)
            va = np.array([evaluate(refs[i].piecewise.table, grid, fast=False)[0] for i in idx])
            vb = np.array([evaluate(outs[i].piecewise.table, grid, fast=False)[0] for i in idx])
        e = np.abs(va - vb)
        e = np.where(np.isfinite(e), e, np.inf)
        if not len(grid):
            for i in idx:
                out[i] = (0.0, float("nan"), 0.0)
            continue
        j = np.argmax(e, axis=1)
        rr = np.arange(len(idx))
        worst = e[rr, j]
        at = grid[j]
        with np.errstate(over="ignore", invalid="ignore"):
            rms = np.sqrt(np.mean(e * e, axis=1))
        # the grid's peaks refined to the supremum between their neighbours (measure.refine), every
        # channel of the group in one search; channel-time pairs through the engine
        ta = SegmentTable.pack([refs[i].piecewise for i in idx])
        tb = SegmentTable.pack([outs[i].piecewise for i in idx])

        def difference(x: np.ndarray, rows: np.ndarray, ta: Any = ta, tb: Any = tb) -> np.ndarray:
            rows = rows.astype(np.int64)
            return np.asarray(np.abs(_evaluate_pairs(ta, rows, x, 0) - _evaluate_pairs(tb, rows, x, 0)), dtype=float)

        finite = np.isfinite(worst)
        with np.errstate(invalid="ignore"):
            noise = NOISE * np.nanmax(np.where(np.isfinite(va), np.abs(va), np.nan), axis=1, initial=0.0)
        rows, x, v = (refine_rows(difference, grid, e[finite], noise=noise[finite]) if finite.any()
                      else (rr[:0], grid[:0], grid[:0]))
        if len(v):
            rows = rr[finite][rows]
            order = np.lexsort((-v, rows))  # each row's largest first
            rows, x, v = rows[order], x[order], v[order]
            first = np.r_[True, rows[1:] != rows[:-1]]
            rows, x, v = rows[first], x[first], v[first]
            up = v > worst[rows]
            worst[rows[up]], at[rows[up]] = v[up], x[up]
        for r, i in enumerate(idx):
            out[i] = (float(worst[r]), float(at[r]), float(rms[r]))
    return out  # type: ignore[return-value]


def _check_samples(t: np.ndarray, Y: np.ndarray, names: Sequence[str] | None) -> None:
    if not np.all(np.isfinite(t)) or (len(t) > 1 and not np.all(np.diff(t) > 0)):
        raise ValueError("sample times must be finite and strictly increasing")
    bad = np.argwhere(~np.isfinite(Y))
    if len(bad):
        c, j = bad[0]
        who = names[c] if names is not None else f"channel {c}"
        raise ValueError(f"{who}: sample {j} (t={t[j]:g}) is {Y[c, j]!r}; samples must be finite")


def _end_pins(template: Any, t: np.ndarray, y: np.ndarray, reference: Any = None) -> np.ndarray:
    """(v0, m0, v1, m1) the fit must keep at its ends (NaN: free) for the channel's extrapolation:
    a ``cycle_offset`` side adds the input's end-to-end change per period, so both end values are
    the input's. (A ``linear`` side continues with the input's own slope: the end keys' outward
    handles are set to it, see :func:`_outward_slopes`.)"""
    out = np.full(4, np.nan)
    if template is None or len(t) < 2:
        return out
    modes = (getattr(getattr(template, "pre", None), "mode", "constant"),
             getattr(getattr(template, "post", None), "mode", "constant"))
    if "cycle_offset" in modes:
        out[0], out[2] = y[0], y[-1]
    return out


def _outward_slopes(curve: Curve, reference: Any) -> Curve:
    """``curve`` with the input's linear extrapolation slopes (its end rules) where a side is
    ``linear``: the first key's in-handle or the last key's out-handle along it where that key is
    a bezier key, else the slope given on the side itself. The fit's lines then run parallel to
    the input's, apart by the end values' difference (within the tolerance)."""
    pw = getattr(reference, "piecewise", None)
    keys = list(curve.keys)
    if pw is None or len(keys) < 2:
        return curve
    from .extrapolation import LINEAR

    mine = curve.piecewise
    sides = {}
    for i, rule, own, side in ((0, pw.pre, mine.pre, "pre"), (-1, pw.post, mine.post, "post")):
        if rule.mode != LINEAR or own.slope == rule.slope:
            continue
        k = keys[i]
        if k.interp == "bezier" and k.in_handle is not None and k.out_handle is not None:
            if side == "pre":
                dt = k.in_handle[0] or -1.0
                keys[i] = k.replace(tangent=("free", "free"), in_handle=(dt, dt * rule.slope))
            else:
                dt = k.out_handle[0] or 1.0
                keys[i] = k.replace(tangent=("free", "free"), out_handle=(dt, dt * rule.slope))
        else:
            sides[side] = replace(getattr(curve, side), slope=float(rule.slope))
    return curve.replace(keys=tuple(keys), **sides)


def fit_arrays(times: ArrayLike, values: ArrayLike, tolerances: ArrayLike, *, names: Sequence[str] | None = None,
               templates: Sequence[Any] | None = None, corners: bool = True, steps: bool = False,
               prune: bool = True, progress: Progress | None = None) -> tuple[list[Curve], list[ChannelFit]]:
    r"""Fit every row of sampled values with few cubic keys, within absolute tolerances; all rows at once.

    Parameters
    ----------
    times : array_like
        Shape (N,): sample times, finite and strictly increasing.
    values : array_like
        Shape (C, N): one row per channel, finite.
    tolerances : array_like
        Shape (C,): the largest error of each channel, absolute, >= 0.
    names : sequence of str, optional
        Channel names for the reports (default ``channel 0``, ...).
    templates : sequence of Curve, optional
        Channels whose settings (extrapolation, unit, rotation order) the results take.
    corners : bool, default True
        Allow broken tangents where the input turns by more than the tolerance at a sample.
    steps : bool, default False
        Make one-sample jumps steps (``constant`` keys) instead of ramps.
    prune : bool, default True
        Remove knots bottom-up after the top-down insertion (fewer keys).
    progress : callable, optional
        Called with the fraction done, 0 to 1 (the command line's progress bar).

    Returns
    -------
    curves : list of Curve
        The fitted curves, one per row.
    reports : list of ChannelFit
        What was done to each, with the error measured on the curve.

    Raises
    ------
    ValueError
        For times and values of different lengths, no samples, non-finite or negative
        tolerances, or samples that are not finite or not increasing in time.

    Notes
    -----

    The input is the curve the samples stand for: linear between them (as BVH and CSV are read),
    with the ``templates``' extrapolation. The fit stays within the tolerance of it on the
    continuous curve, and each :class:`ChannelFit`'s ``max_error`` is the difference measured on
    the grid of :func:`motioncurves.measure.dense_times` between that curve and the fit. With
    ``steps``, a one-sample jump becomes a step (a ``constant`` key) instead of a ramp, and the
    error reports what it costs.

    The model is a piecewise cubic Hermite spline (value and slope per key, handles a third of
    each interval); on each sample interval its difference from the straight input is a cubic,
    whose largest magnitude is found exactly (at an end or a root of its derivative), so the
    tolerance holds on the whole interval, not only at samples. Least squares on fixed knots (a
    banded system, with a small bending energy :math:`\int f''^2`), top-down knot insertion
    where a segment is out, bottom-up removal where the refit window stays in (see the module
    docstring).

    References
    ----------
    .. [1] de Boor, C. and J. R. Rice, "Least squares cubic spline approximation II: variable
       knots", Purdue University, CSD TR 21, 1968.
    .. [2] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626.
    .. [3] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (fitting motion capture, measuring the error on the curve).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.fit import fit_arrays
    >>> t = np.arange(120.0)
    >>> curves, reports = fit_arrays(t, np.vstack([np.sin(t / 10), np.cos(t / 10)]), [0.01, 0.01])
    >>> [len(c.keys) for c in curves], all(r.max_error <= r.tolerance for r in reports)
    ([8, 9], True)
    """
    t = np.asarray(times, dtype=float).ravel()
    Y = np.atleast_2d(np.asarray(values, dtype=float))
    C, N = Y.shape
    if len(t) != N:
        raise ValueError(f"times has {len(t)} entries but values have {N} samples per channel")
    if N == 0:
        raise ValueError("nothing to fit: no samples")
    _check_samples(t, Y, names)
    tol = np.broadcast_to(np.asarray(tolerances, dtype=float), (C,)).copy()
    if np.any(~np.isfinite(tol) | (tol < 0)):
        raise ValueError("tolerances must be finite and >= 0")
    names = list(names) if names is not None else [f"channel {c}" for c in range(C)]
    templates = list(templates) if templates is not None else [None] * C
    refs = [_reference(t, Y[c], templates[c]) for c in range(C)]
    rows = [_Row(t, Y[c], None, c) for c in range(C)]
    return _fit_and_measure(rows, tol, names, templates, refs, corners, steps, prune, progress)


@dataclass
class _Row:
    """One continuous piece of one channel's input, as samples (straight between them, held
    where ``held``); ``owner`` is its channel, pieces of a channel in time order."""

    t: np.ndarray
    y: np.ndarray
    held: np.ndarray | None
    owner: int
    start: float | None = None  # the input's own value at t[0] where the piece starts after it (step_next)
    pin_start: bool = False  # the first/last value is kept exactly (a continuous joint with a neighbour)
    pin_end: bool = False


def _fit_and_measure(rows: Sequence[_Row], tol: np.ndarray, names: Sequence[str], templates: Sequence[Any],
                     refs: Sequence[Any], corners: bool, steps: bool, prune: bool, progress: Progress | None,
                     retry: Sequence[bool] | None = None) -> tuple[list[Curve], list[ChannelFit]]:
    """Fit the rows, build each channel's curve from its pieces (joined by dual-valued keys where
    the input jumps) and measure it against its reference (the input curve) with
    :func:`_measure_all`. Channels marked in ``retry`` (inputs curved between their samples) are
    refitted, with the tolerance reduced by the measured excess, where the measure breaks it."""
    C = len(names)
    R = len(rows)
    owner = np.array([r.owner for r in rows], np.int64)
    by_channel: list[list[int]] = [[] for _ in range(C)]
    for i, r in enumerate(rows):
        by_channel[r.owner].append(i)
    constant = np.array([len(r.y) < 2 or np.ptp(r.y) == 0 for r in rows], bool)
    pins = np.full((R, 4), np.nan)
    for c, idx in enumerate(by_channel):
        first, last = rows[idx[0]], rows[idx[-1]]
        pins[idx[0], :2] = _end_pins(templates[c], first.t, first.y, refs[c])[:2]
        pins[idx[-1], 2:] = _end_pins(templates[c], last.t, last.y, refs[c])[2:]
    for i, r in enumerate(rows):
        if r.pin_start:
            pins[i, 0] = r.y[0]
        if r.pin_end:
            pins[i, 2] = r.y[-1]
    work_tol = tol[owner].astype(float)
    fits: dict[int, _RowFit] = {}
    curves: list[Curve | None] = [None] * C
    todo = [int(i) for i in np.flatnonzero(~constant)]
    redo = list(range(C))
    for attempt in range(3):
        if todo:
            res = _fit_rows([rows[i].t for i in todo], [rows[i].y for i in todo], [rows[i].held for i in todo],
                            work_tol[todo], pins[todo], corners, steps, prune, progress if attempt == 0 else None)
            fits.update(zip(todo, res, strict=True))
        for c in redo:
            curves[c] = _assemble([rows[i] for i in by_channel[c]], [fits.get(i) for i in by_channel[c]],
                                  templates[c])
        if attempt == 2 or retry is None:
            break
        again = [c for c in redo if retry[c]]
        errs = _measure_all([refs[c] for c in again], [curves[c] for c in again]) if again else []
        redo = []
        for c, (err, _, _) in zip(again, errs, strict=True):
            if err > tol[c] * (1 + 1e-9) + _slack_of(rows[by_channel[c][0]].y):
                for i in by_channel[c]:
                    work_tol[i] *= max(0.25, 0.95 * tol[c] / err) if err > 0 else 1.0
                redo.append(c)
        todo = [i for c in redo for i in by_channel[c] if not constant[i]]
        if not redo:
            break
    measured = _measure_all(refs, curves)
    stats: list[ChannelFit] = []
    for c in range(C):
        cv = curves[c]
        assert cv is not None
        err, at, rms = measured[c]
        idx = by_channel[c]
        n_samples = sum(len(rows[i].t) for i in idx) - (len(idx) - 1)
        rf = [fits[i] for i in idx if i in fits]
        if not rf:
            stats.append(ChannelFit(names[c], n_samples, len(cv.keys), float(tol[c]), err, rms,
                                    constant=len(cv.keys) == 1, at=None if err == 0 else at))
            continue
        stats.append(ChannelFit(names[c], n_samples, len(cv.keys), float(tol[c]), err, rms,
                                steps=sum(int(r.step.sum()) for r in rf),
                                corners=sum(int((r.corner | r.ramp).sum()) for r in rf),
                                ramps=sum(int(r.ramp.sum()) for r in rf),
                                step_cost=max(r.step_cost for r in rf) if steps else 0.0, at=at))
    if progress is not None:
        progress(1.0)
    return curves, stats  # type: ignore[return-value]


def _assemble(rows: Sequence[_Row], fits: Sequence[_RowFit | None], template: Any) -> Curve:
    """A channel's curve from the fits of its pieces: consecutive pieces share their boundary
    time, where one dual-valued key joins them (``v_in`` the left piece's end, ``v`` the right
    piece's start; broken tangents). A constant piece is held; a channel of one constant piece
    is one key."""
    ends_differ = False
    if isinstance(template, Curve) and template.n_keys > 1:
        cols = template.columns
        ends_differ = bool(np.ptp(np.concatenate([cols.v, cols.vin])) > 0)
    if len(rows) == 1 and fits[0] is None and rows[0].start is None and not ends_differ:
        r = rows[0]
        return Curve([Key(float(r.t[0]), float(r.y[0]), interp="constant", tangent="flat")], **_settings(template))
    keys: list[Key] = []
    for r, f in zip(rows, fits, strict=True):
        if f is None:  # a constant piece (two samples at least)
            part = [Key(float(r.t[0]), float(r.y[0]), interp="constant", tangent="flat"),
                    Key(float(r.t[-1]), float(r.y[0]), interp="constant", tangent="flat")]
            if r.start is not None:  # after its own start value: step_next to the next sample
                part[:1] = [Key(float(r.t[0]), r.start, interp="step_next", tangent="flat")] + (
                    [Key(float(r.t[1]), float(r.y[0]), interp="constant", tangent="flat")] if len(r.t) > 2 else [])
        else:
            part = _keys_from_fit(r.t[f.knots], f.v, f.mi, f.mo, f.corner, f.step, f.ramp)
        if keys:
            left, right = keys[-1], part[0]
            modes = ("free" if left.in_handle is not None else left.tangent[0],
                     "free" if right.out_handle is not None else right.tangent[1])
            # a held segment runs into the joint by itself (its key's value, then the jump)
            held = len(keys) >= 2 and keys[-2].interp == "constant"
            keys[-1] = right.replace(v_in=None if held or left.v == right.v else float(left.v), tangent=modes,
                                     in_handle=left.in_handle)
            part = part[1:]
        keys.extend(part)
    ends = template.columns if isinstance(template, Curve) else None  # (no Key objects of the input)
    if ends is not None and len(ends.t):
        cols = ends
        # the input's own end values where they are not its one-sided limits: a dual-valued first
        # key (the pre side holds its v_in), a jump into the last key (its v, after a hold)
        if cols.vin[0] != cols.v[0] and len(keys) > 1:
            keys[0] = keys[0].replace(v_in=float(cols.vin[0]))
        t1, v1, vin1 = float(cols.t[-1]), float(cols.v[-1]), float(cols.vin[-1])
        left_end = float(template.piecewise.one_sided(np.array([t1]), 0, "left")[0])
        scale = 1e-12 * max(1.0, abs(left_end), abs(v1))
        if len(keys) > 1 and keys[-1].t == t1 and (abs(v1 - left_end) > scale or vin1 != v1):
            # a held segment runs into the jump by itself, unless the input's key is dual valued
            # (its v_in is what the repetitions before the keys join: USD's and Blender's offsets)
            held = keys[-2].interp in ("constant", "step_next")
            v_in = (None if vin1 == v1 else vin1) if held else float(keys[-1].v)
            keys[-1] = keys[-1].replace(v=v1, v_in=v_in)
    return _outward_slopes(Curve(keys, **_settings(template)), template)


def _slack_of(y: np.ndarray) -> float:
    return 1e-12 * max(1.0, float(np.max(np.abs(y)))) if len(y) else 0.0


def fit_samples(times: ArrayLike, values: ArrayLike, max_error: float | str, **kw: Any) -> Curve:
    """One channel's samples to a fitted curve (:func:`fit` on arrays).

    Parameters
    ----------
    times : array_like
        Shape (N,): sample times, strictly increasing.
    values : array_like
        Shape (N,): the samples.
    max_error : float or str
        The largest error, absolute, or ``"0.5%"`` of the samples' range.
    **kw
        Keywords of :func:`fit_arrays` (``corners``, ``steps``, ``templates`` ...).

    Returns
    -------
    Curve
        The fitted curve, within ``max_error`` of the samples' straight-line curve everywhere.

    Notes
    -----
    The samples stand for the curve straight between them, as BVH and CSV are read; see
    :func:`fit_arrays` for the method.

    References
    ----------
    .. [1] de Boor, C. and J. R. Rice, "Least squares cubic spline approximation II: variable
       knots", Purdue University, CSD TR 21, 1968.
    .. [2] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626.
    .. [3] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (fitting motion capture, measuring the error on the curve).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.fit import fit_samples
    >>> t = np.arange(120.0)
    >>> len(fit_samples(t, np.sin(t / 10), 0.01).keys)
    8
    """
    value, rel = parse_tolerance(max_error)
    y = np.asarray(values, dtype=float).ravel()
    tol = value * float(np.ptp(y)) if rel and len(y) else value
    curves, _ = fit_arrays(times, y[None], [tol], **kw)
    return curves[0]


def _fittable(clip: Any, channels: Sequence[str] | None) -> tuple[list[str], list[str]]:
    """(scalar channels to fit, channels passed through) among ``channels`` (default all)."""
    from .quaternion import QuaternionCurve

    names = list(clip.channels) if not channels else list(channels)
    for n in names:
        if n not in clip.channels:
            raise KeyError(f"no channel {n!r} in this clip")
    fit = [n for n in names if not isinstance(clip.channels[n], QuaternionCurve)]
    skipped = [n for n in names if isinstance(clip.channels[n], QuaternionCurve)]
    return fit, skipped


def _sample_channels(clip: Any, names: Sequence[str], times: np.ndarray) -> np.ndarray:
    """The channels at ``times``; a keyed channel with a key at every one of them (raw samples:
    mocap, bakes) gives its key values directly, which is what evaluation would give."""
    out = np.empty((len(names), len(times)))
    rest = []
    for j, n in enumerate(names):
        ch = clip.channels[n]
        if isinstance(ch, Curve) and len(ch.keys) == len(times):
            kt = np.fromiter((k.t for k in ch.keys), float, len(ch.keys))
            if np.array_equal(kt, times):
                out[j] = np.fromiter((k.v for k in ch.keys), float, len(ch.keys))
                continue
        rest.append(j)
    if rest:
        if len(rest) == len(names) and len(names) == len(clip.names):
            out[:] = clip.sample(times)
        else:
            for j in rest:
                out[j] = np.asarray(clip[names[j]](times), dtype=float)
    return out


def _piecewise_linear(ch: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(times, values, held) of a keyed channel that is straight or held between its keys (raw
    samples: BVH, CSV, baked or stepped channels): its keys are exactly the curve; None otherwise."""
    if not isinstance(ch, Curve) or ch.inner_loop is not None:
        return None
    cols = ch.columns
    if len(cols.t) < 2:
        return None
    interp = cols.interp[:-1]
    if not np.all((interp == "linear") | (interp == "constant")) or not np.array_equal(cols.vin, cols.v):
        return None
    t = np.asarray(cols.t, float)
    y = np.asarray(cols.v, float)
    held = np.zeros(len(t), bool)
    held[:-1] = (interp == "constant") & (y[1:] != y[:-1])
    return t, y, held


#: the share of the tolerance the straight lines between the samples of a curved input may take
CHORD_SHARE = 0.125
#: where the straight line between two samples is compared with a curved input (the middle one,
#: index 2, is the new sample where the interval is halved)
_PROBES = np.array([0.125, 0.25, 0.5, 0.75, 0.875])
#: rounds of halving the sample intervals of a curved input where its chords are too far out
DENSE_ROUNDS = 40


def _curved_pieces(ch: Any, grid: np.ndarray, rel: float | None, tol_abs: float) -> tuple[list[_Row], float]:
    """Samples of a channel that is curved between its keys, as pieces (rows of channel 0): split
    where the channel jumps (a dual-valued key, the end of a ``constant`` segment) and around
    every held segment (``constant``, ``step_next``: a piece of its own, two samples, with the
    key's own value where that is neither one-sided limit: a ``step_next`` key), and the
    channel's value range over them. A piece's end samples are the one-sided limits there, pinned
    where the channel is continuous. A curved piece holds ``grid`` within its span, the channel's
    breakpoints, and more samples where the straight line between two samples leaves the curve by
    more than ``CHORD_SHARE`` of the tolerance (intervals halved, at most ``DENSE_ROUNDS`` times,
    down to a millionth of the grid's step)."""
    from .measure import breaks_of
    from .piecewise import POLY

    b = breaks_of(ch)
    lo, hi = float(b[0]), float(b[-1])
    pw = ch.piecewise
    if len(b) < 2:
        y0 = float(np.asarray(ch(lo)))
        return [_Row(np.array([lo]), np.array([y0]), None, 0)], 0.0
    left = pw.one_sided(b, 0, "left")
    right = pw.one_sided(b, 0, "right")
    here = np.asarray(pw(b), float)
    scale = 1e-12 * max(1.0, float(np.max(np.abs(here))))
    held = (pw.kinds == POLY) & np.all(pw.coef[:, 1:] == 0, axis=1)  # per segment
    jump = np.zeros(len(b), bool)
    jump[1:-1] = np.abs(right[1:-1] - left[1:-1]) > scale
    cut = jump.copy()
    cut[:-1] |= held
    cut[1:] |= held
    cut[0] = cut[-1] = True
    edges = np.flatnonzero(cut)
    pieces: list[_Row] = []
    step = float(np.median(np.diff(grid))) if len(grid) > 1 else max(hi - lo, 1.0)
    for ia, iz in zip(edges[:-1], edges[1:], strict=True):
        a, z = float(b[ia]), float(b[iz])
        const = iz == ia + 1 and bool(held[ia])
        if const:
            t = np.array([a, z])
        else:
            t = np.unique(np.concatenate([[a, z], grid[(grid > a) & (grid < z)], b[ia + 1:iz]]))
        y = np.asarray(ch(t), float)
        y[0] = right[ia] if ia > 0 or const else here[ia]
        y[-1] = left[iz]
        start = float(here[ia]) if const and abs(here[ia] - right[ia]) > scale else None
        pieces.append(_Row(t, y, None, 0, start, pin_start=ia > 0 and not jump[ia] and not const,
                           pin_end=iz < len(b) - 1 and not jump[iz] and not const))
    rng = float(np.ptp(np.concatenate([r.y for r in pieces] + [here])))
    for _ in range(DENSE_ROUNDS):
        tol = rel * rng if rel is not None else tol_abs
        grew = False
        for r in pieces:
            if len(r.t) < 2 or (len(r.t) == 2 and r.start is not None) or np.ptp(r.y) == 0:
                continue
            h = np.diff(r.t)
            probe = (r.t[:-1, None] + h[:, None] * _PROBES[None, :])
            yp = np.asarray(ch(probe.ravel()), float).reshape(probe.shape)
            chord = r.y[:-1, None] + (r.y[1:] - r.y[:-1])[:, None] * _PROBES[None, :]
            far = (np.max(np.abs(yp - chord), axis=1) > CHORD_SHARE * tol) & (h > 1e-6 * step)
            mid = 0.5 * (r.t[:-1] + r.t[1:])
            ym = yp[:, 2]
            if far.any():
                t2 = np.concatenate([r.t, mid[far]])
                order = np.argsort(t2, kind="stable")
                r.t, r.y = t2[order], np.concatenate([r.y, ym[far]])[order]
                grew = True
        if not grew:
            break
        if rel is not None:
            rng = float(np.ptp(np.concatenate([r.y for r in pieces] + [here])))
    return pieces, rng


def fit_clip(clip: Clip, max_error: float | str, *, channels: Sequence[str] | None = None,
             smooth: dict[str, Any] | None = None, step: float = 1.0, corners: bool = True,
             steps: bool = False, max_angle: float = DEFAULT_MAX_ANGLE,
             progress: Progress | None = None) -> tuple[Any, list[ChannelFit]]:
    """Fit a clip's channels with few cubic keys within a maximum error.

    Parameters
    ----------
    clip : Clip
        The clip.
    max_error : float or str
        Absolute in each channel's units, or ``"0.5%"`` of each channel's value range.
    channels : sequence of str, optional
        The channels to fit (default all); the others are passed through.
    smooth : dict, optional
        Keywords of :func:`smooth_values` to filter the samples first.
    step : float, default 1.0
        Sampling step, in frames, of channels curved between their keys.
    corners : bool, default True
        Allow broken tangents where the input turns by more than the tolerance.
    steps : bool, default False
        Make one-sample jumps steps instead of ramps.
    max_angle : float, default 0.1
        Largest rotation error of quaternion channels, degrees.
    progress : callable, optional
        Called with the fraction done, 0 to 1 (the command line's progress bar).

    Returns
    -------
    clip : Clip
        The fitted clip.
    reports : list of ChannelFit
        One per channel; ``max_error`` is measured between the channel and its fit on the grid
        of :func:`motioncurves.measure.dense_times`.

    Notes
    -----

    A channel straight (or held) between its keys (raw samples: BVH, CSV, bakes) is fitted to
    its keys, which are exactly the curve; any other is sampled every ``step`` frames within its
    keyed span, at its keys, and more densely where the straight line between two samples would
    leave it by more than an eighth of the tolerance (a fit that still misses is refitted within
    a tighter tolerance). Quaternion channels keep the keys slerp needs to stay within
    ``max_angle`` degrees (:func:`simplify_rotation`). ``smooth`` (keywords of
    :func:`smooth_values`) filters samples every ``step`` frames first; the error is then
    measured against the smoothed samples. ``steps``: one-sample jumps become steps.

    References
    ----------
    .. [1] de Boor, C. and J. R. Rice, "Least squares cubic spline approximation II: variable
       knots", Purdue University, CSD TR 21, 1968.
    .. [2] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626.
    .. [3] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (fitting motion capture, measuring the error on the curve).

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.fit import fit_clip
    >>> t = np.arange(120.0)
    >>> take = mc.Clip({"a": mc.Curve([mc.Key(x, float(np.sin(x / 10)), interp="linear") for x in t])})
    >>> fitted, reports = fit_clip(take, "1%")
    >>> len(fitted["a"].keys), reports[0].max_error <= reports[0].tolerance
    (6, True)
    """
    value, rel = parse_tolerance(max_error)
    names, rotations = _fittable(clip, channels)
    rot_chans, stats = _simplify_rotations(clip, rotations, max_angle)
    if not names:
        return (clip.replace(channels={**clip.channels, **rot_chans}) if rot_chans else clip), stats
    templates = [clip.channels[n] for n in names]
    rows: list[_Row] = []
    refs: list[Any] = []
    retry: list[bool] = []
    tol = np.zeros(len(names))
    if smooth:
        times = frame_grid(clip, step)
        Y = smooth_values(_sample_channels(clip, names, times), fps=clip.fps / step, times=times, **smooth)
        for c, (n, y) in enumerate(zip(names, Y, strict=True)):
            rows.append(_Row(times, y, None, c))
            refs.append(_reference(times, y, clip.channels[n]))
            retry.append(False)
            tol[c] = value * float(np.ptp(y)) if rel else value
    else:
        grid = None
        for c, n in enumerate(names):
            ch = clip.channels[n]
            lin = _piecewise_linear(ch)
            if lin is not None:
                rows.append(_Row(lin[0], lin[1], lin[2] if lin[2].any() else None, c))
                retry.append(False)
                tol[c] = value * float(np.ptp(lin[1])) if rel else value
            else:
                if grid is None:
                    grid = frame_grid(clip, step)
                pieces, rng = _curved_pieces(ch, grid, value if rel else None, value)
                for r in pieces:
                    r.owner = c
                rows.extend(pieces)
                retry.append(True)
                tol[c] = value * rng if rel else value
            refs.append(ch)
    curves, st = _fit_and_measure(rows, tol, names, templates, refs, corners, steps, True, progress, retry=retry)
    chans = dict(clip.channels)
    chans.update(rot_chans)
    for n, cv in zip(names, curves, strict=True):
        chans[n] = cv
    return clip.replace(channels=chans), st + stats


# ================================================================================================
# Simplify: remove keys of keyed curves
# ================================================================================================

_FITTABLE = ("bezier", "linear")


@dataclass
class _Plan:
    """How one curve is simplified: its runs of fittable segments, as problem channels."""

    curve: Curve
    runs: list[tuple[int, int]]  # (first key, last key) of each run
    fixed: np.ndarray  # per key: value kept exactly (run ends, extrema)
    flat: np.ndarray  # per key: slope kept at 0 (flat extrema)


def _plan(curve: Curve, prominence: float = 0.0) -> _Plan:
    """The runs of a curve's fittable segments (``bezier``, ``linear``; a run ends at a key
    where the curve jumps) and its keys kept exactly, from its key columns (no Key objects)."""
    cols = curve.columns
    n = len(cols.t)
    v = np.asarray(cols.v, float)
    fit_seg = np.isin(cols.interp[:-1], _FITTABLE)
    dual = np.asarray(cols.vin != cols.v, bool)
    # segment i continues the run of segment i - 1 unless key i jumps
    cont = np.zeros(max(n - 1, 0), bool)
    cont[1:] = fit_seg[1:] & fit_seg[:-1] & ~dual[1:-1]
    first = np.flatnonzero(fit_seg & ~cont)
    last = np.flatnonzero(fit_seg & ~np.concatenate([cont[1:], [False]])) if n > 1 else first
    runs = [(int(a), int(b) + 1) for a, b in zip(first, last, strict=True)]
    fixed = np.zeros(n, bool)
    flat = np.zeros(n, bool)
    fixed[first] = True
    fixed[last + 1] = True
    if n > 2:
        pw = curve.piecewise
        tk = curve.times[1:-1]
        s_in = np.asarray(pw.one_sided(tk, 1, "left"))
        s_out = np.asarray(pw.one_sided(tk, 1, "right"))
        d_prev = v[1:-1] - v[:-2]
        d_next = v[2:] - v[1:-1]
        # an extremum of the key values that stands out from both neighbours by more than the
        # tolerance (a wiggle within it is noise the simplified curve may smooth over)
        ext = (d_prev * d_next <= 0) & (np.minimum(np.abs(d_prev), np.abs(d_next)) > prominence)
        # a hold (equal neighbouring keys) keeps its ends
        ext |= ((d_prev == 0) != (d_next == 0))
        scale = max(1.0, float(np.max(np.abs(v))))
        span = max(curve.times[-1] - curve.times[0], 1e-300)
        zero = (np.abs(s_in) * span <= 1e-9 * scale) & (np.abs(s_out) * span <= 1e-9 * scale)
        fixed[1:-1] |= ext
        flat[1:-1] = ext & zero
    return _Plan(curve, runs, fixed, flat)


def _run_samples(plan: _Plan,
                 per_segment: int) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """Per run: sample times, values of the original curve, and the key sample positions.

    A ``bezier`` segment gets ``per_segment`` samples (the fit takes the curve straight between
    them); a ``linear`` one only its key: the samples stand for the curve straight between them, so
    a linear segment is one sample interval, exactly (raw samples, mocap: a key per frame, were
    sampled 24 times per frame, 1.8 million samples for the walk, and cost 7 times the fit)."""
    c = plan.curve
    cols = c.columns
    t = np.asarray(cols.t, float)
    out_t, out_y, out_k = [], [], []
    for a, b in plan.runs:
        counts = np.where(cols.interp[a:b] == "linear", 4, per_segment).astype(np.int64)
        starts = np.concatenate([[0], np.cumsum(counts)])
        seg = np.repeat(np.arange(a, b), counts)
        frac = (np.arange(int(starts[-1])) - np.repeat(starts[:-1], counts)) / np.repeat(counts, counts)
        tt = np.concatenate([t[seg] + (t[seg + 1] - t[seg]) * frac, [t[b]]])
        yy = np.asarray(c(tt), dtype=float)
        yy[-1] = float(cols.vin[b])
        out_t.append(tt)
        out_y.append(yy)
        out_k.append(starts)
    return out_t, out_y, out_k


def _simplify_plans(plans: list[_Plan], tols: Sequence[float | None], n_keys: Sequence[int | None],
                    per_segment: int) -> list[tuple[Curve, tuple[float, float | None, float]]]:
    """Simplify each plan's curve; returns (curve, (largest error, where, RMS) measured against
    the original by :func:`measured_error`) per plan."""
    results: list[tuple[Curve, tuple[float, float | None, float]] | None] = [None] * len(plans)
    todo = [i for i, pl in enumerate(plans) if pl.runs and len(pl.curve.keys) > 2]
    for i, pl in enumerate(plans):
        if i not in todo:
            results[i] = _unchanged(pl.curve)
    sps = per_segment
    for _attempt in range(3):
        if not todo:
            break
        # tolerance mode: all such plans in one problem; key-count mode: one problem per plan
        groups = [[i for i in todo if n_keys[i] is None]] + [[i] for i in todo if n_keys[i] is not None]
        retry: list[int] = []
        for group in groups:
            if not group:
                continue
            done = _simplify_group([plans[i] for i in group], [tols[i] for i in group],
                                   [n_keys[i] for i in group], sps)
            for i, (cv, err, ok) in zip(group, done, strict=True):
                if ok:
                    results[i] = (cv, err)
                else:
                    retry.append(i)
        todo = retry
        sps *= 2
    for i in todo:  # could not stay within tolerance even with more samples: keep the original
        results[i] = _unchanged(plans[i].curve)
    return results  # type: ignore[return-value]


def _unchanged(curve: Curve) -> tuple[Curve, tuple[float, float | None, float]]:
    """A curve whose runs are not refitted: only its redundant hold keys go (checked exact)."""
    slim = drop_redundant_holds(curve)
    return (slim, (0.0, None, 0.0)) if slim is curve else (slim, measured_error(curve, slim))


def _simplify_group(plans: list[_Plan], tols: list[float | None], n_keys: list[int | None],
                    sps: int) -> list[tuple[Curve, tuple[float, float | None, float], bool]]:
    ts, ys, tol_list, allowed_all, fixed_all, flat_all = [], [], [], [], [], []
    off = 0
    for pi, pl in enumerate(plans):
        rt, ry, rk = _run_samples(pl, sps)
        for (a, _b), tt, yy, kk in zip(pl.runs, rt, ry, rk, strict=True):
            ts.append(tt)
            ys.append(yy)
            tol = tols[pi]
            tol_list.append(0.99 * tol if tol is not None else 0.0)
            allowed_all.append(kk + off)
            idx = a + np.arange(len(kk))
            fixed_all.append(kk[pl.fixed[idx]] + off)
            # a run that holds one value stays flat at its kept keys: exactly constant, not
            # least-squares slopes of 1e-14 (an error of "inf of the tolerance" 0)
            flat_all.append(kk[pl.flat[idx] | (pl.fixed[idx] & (np.ptp(yy) == 0))] + off)
            off += len(tt)
    lens = [len(x) for x in ts]
    p = _Samples(np.concatenate(ts), np.concatenate(ys), np.concatenate([[0], np.cumsum(lens)]),
                 np.array(tol_list))
    allowed = np.concatenate(allowed_all)
    fixed = np.concatenate(fixed_all).astype(np.int64)
    st = _new_state(fixed)
    st.fix_v[:] = True
    st.protect[:] = True
    st.v = p.y[fixed].copy()
    st.fix_m = np.isin(fixed, np.concatenate(flat_all))
    slack = _slack(p)
    frozen = np.zeros(0, np.int64)  # sample index of the first key of segments kept as they were
    if n_keys[0] is not None:
        pl = plans[0]
        base = _outside_keys(pl) + len({i for a, b in pl.runs for i in range(a, b + 1) if pl.fixed[i]})
        st = _budget_insert(p, st, max(0, int(n_keys[0]) - base), allowed)
    else:
        for _ in range(8):
            st = _fit_insert(p, st, slack, allowed=allowed, ramps=False)
            new_frozen = _unfittable(p, st, slack, allowed, frozen)
            if not len(new_frozen):
                break
            frozen = np.union1d(frozen, new_frozen)
            st = _freeze_segments(p, st, frozen, plans)
        st = _prune(p, st, slack, corners=False)
    # the result measured against the original on the honest grid (motioncurves.measure)
    kc = p.channel_of(st.knots)
    built: list[Curve] = []
    run_i = 0
    for pl in plans:
        fits: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
        frozen_times: list[tuple[float, float]] = []
        for _run in pl.runs:
            c = run_i
            run_i += 1
            sel = kc == c
            tt = p.t[p.off[c]:p.off[c + 1]]
            tk = tt[st.knots[sel] - p.off[c]]
            fits.append((tk, st.v[sel], st.mi[sel], st.mo[sel]))
            fz = frozen[(frozen >= p.off[c]) & (frozen < p.off[c + 1])] - p.off[c]
            kpos = allowed_all[c] - p.off[c]  # the run's key sample positions
            nxt = kpos[np.minimum(np.searchsorted(kpos, fz, side="right"), len(kpos) - 1)]
            frozen_times.extend(zip(tt[fz].tolist(), tt[nxt].tolist(), strict=True))
        built.append(drop_redundant_holds(_rebuild(pl, fits, frozen_times)))
    measured = _measure_all([pl.curve for pl in plans], built)
    out: list[tuple[Curve, tuple[float, float | None, float], bool]] = []
    for pl, cv, tol, m in zip(plans, built, tols, measured, strict=True):
        scale = 1e-12 * max(1.0, float(np.max(np.abs(pl.curve.values))))
        out.append((cv, m, tol is None or m[0] <= tol + scale))
    return out


def _unfittable(p: _Samples, st: _State, slack: np.ndarray, allowed: np.ndarray,
                frozen: np.ndarray) -> np.ndarray:
    """First samples of the segments out of tolerance that no allowed knot can split."""
    _, seg_err = _segment_errors(p, st)
    k = st.knots
    kc = p.channel_of(k)
    bad = np.flatnonzero(seg_err > p.tol[kc] + slack[kc])
    bad = bad[~np.isin(k[bad], frozen)]
    if not len(bad):
        return np.zeros(0, np.int64)
    pos = np.searchsorted(allowed, k[bad], side="right")
    nxt = allowed[np.clip(pos, 0, len(allowed) - 1)]
    inside = (pos < len(allowed)) & (nxt < k[bad + 1])
    return k[bad[~inside]].astype(np.int64)


def _freeze_segments(p: _Samples, st: _State, frozen: np.ndarray, plans: list[_Plan]) -> _State:
    """Pin the ends of segments kept as they were (their original values and one-sided slopes)
    and replace their samples by the Hermite through those ends, so the fit ignores them."""
    out = st.take(np.arange(len(st.knots)))
    t = p.t
    for g0 in frozen:
        i0 = int(np.searchsorted(out.knots, g0))
        i1 = i0 + 1
        c = int(p.channel_of(np.array([g0]))[0])
        curve = _run_owner(plans, c)
        g1 = int(out.knots[i1])
        ta, tb = float(t[g0]), float(t[g1])
        pw = curve.piecewise
        for i, tt in ((i0, ta), (i1, tb)):
            if not out.fix_m[i]:
                out.mi[i] = float(pw.one_sided(np.array([tt]), 1, "left")[0]) if tt > pw.domain[0] else \
                    float(pw.one_sided(np.array([tt]), 1, "right")[0])
                out.mo[i] = float(pw.one_sided(np.array([tt]), 1, "right")[0])
                out.corner[i] = out.mi[i] != out.mo[i]
                out.fix_m[i] = True
            if not out.fix_v[i]:
                out.v[i] = float(p.y[out.knots[i]])
                out.fix_v[i] = True
            out.protect[i] = True
        # the samples inside: the Hermite through the pinned ends (the kept segment is exact)
        gi = np.arange(g0, g1 + 1)
        h = tb - ta
        u = (t[gi] - ta) / h
        b0, b1, b2, b3 = _hermite(u)
        p.y[gi] = out.v[i0] * b0 + h * out.mo[i0] * b1 + out.v[i1] * b2 + h * out.mi[i1] * b3
        p.y[g0], p.y[g1] = out.v[i0], out.v[i1]
    return out


def _run_owner(plans: list[_Plan], channel: int) -> Curve:
    i = 0
    for pl in plans:
        for _ in pl.runs:
            if i == channel:
                return pl.curve
            i += 1
    raise IndexError(channel)  # pragma: no cover


def _outside_keys(pl: _Plan) -> int:
    """Keys of a plan's curve that are in no run (kept as they are)."""
    inside = np.zeros(len(pl.curve.keys), bool)
    for a, b in pl.runs:
        inside[a:b + 1] = True
    return int((~inside).sum())


def _rebuild(pl: _Plan, fits: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]],
             kept: Sequence[tuple[float, float]] = ()) -> Curve:
    """The simplified curve: fitted runs, the other segments (and the ``kept`` spans of runs) with
    their keys and handles as they were."""
    c = pl.curve
    keys = c.keys
    times = c.times
    hin, hout = c.handles
    kept_starts = {float(a) for a, _ in kept}
    kept_ends = {float(b) for _, b in kept}
    left: dict[float, tuple[float, float, float]] = {}  # time -> (value, slope in, interval before)
    right: dict[float, tuple[float, float, float]] = {}  # time -> (value, slope out, interval after)
    for tk, fv, fmi, fmo in fits:
        for j in range(len(tk)):
            if j > 0:
                left[float(tk[j])] = (float(fv[j]), float(fmi[j]), float(tk[j] - tk[j - 1]))
            if j + 1 < len(tk):
                right[float(tk[j])] = (float(fv[j]), float(fmo[j]), float(tk[j + 1] - tk[j]))
    inside = np.zeros(len(keys), bool)
    for a, b in pl.runs:
        inside[a + 1:b] = True
    by_time = {float(t): i for i, t in enumerate(times)}
    out: list[Key] = []
    for tt in sorted(set(by_time) | set(left) | set(right)):
        i = by_time.get(tt)
        lf, rt = left.get(tt), right.get(tt)
        if lf is None and rt is None:
            if i is not None and not inside[i]:
                out.append(keys[i])  # untouched
            continue
        k = keys[i] if i is not None else Key(tt, 0.0)
        v_in: float | None
        if i is not None and pl.fixed[i]:
            v, v_in = k.v, k.v_in
        else:
            side = rt if rt is not None else lf
            assert side is not None
            v, v_in = side[0], None
        if i is not None and tt in kept_ends:
            in_h = (float(hin[i, 0]), float(hin[i, 1]))
        elif lf is not None:
            in_h = (-lf[2] / 3.0, -lf[1] * lf[2] / 3.0)
        elif i is not None:
            in_h = (float(hin[i, 0]), float(hin[i, 1]))
        else:  # pragma: no cover - a fitted knot always has a side
            in_h = (0.0, 0.0)
        if i is not None and tt in kept_starts:
            out_h = (float(hout[i, 0]), float(hout[i, 1]))
        elif rt is not None:
            out_h = (rt[2] / 3.0, rt[1] * rt[2] / 3.0)
        elif i is not None:
            out_h = (float(hout[i, 0]), float(hout[i, 1]))
        else:  # pragma: no cover
            out_h = (0.0, 0.0)
        if lf is None and i == 0:
            in_h = (float(hin[0, 0]), float(hin[0, 1]))  # keeps the pre-extrapolation slope
        if rt is None and i == len(keys) - 1:
            out_h = (float(hout[-1, 0]), float(hout[-1, 1]))
        smooth = lf is not None and rt is not None and v_in is None and tt not in kept_starts | kept_ends
        fitted_after = rt is not None and tt not in kept_starts
        out.append(k.replace(v=float(v), v_in=v_in, interp="bezier" if fitted_after else k.interp,
                             tangent=("aligned", "aligned") if smooth else ("free", "free"),
                             in_handle=in_h, out_handle=out_h))
    return c.with_keys(out)


def drop_redundant_holds(curve: Curve) -> Curve:
    """``curve`` without the keys that only repeat a held value: a ``constant`` key with the value
    of the ``constant`` key before it, or a ``step_next`` key after a ``step_next`` one with the
    value of the key after it (not dual valued), changes nothing where it stands. The
    result is checked to evaluate exactly as ``curve`` (automatic handles of neighbouring bezier
    keys can depend on a key's position); where it does not, ``curve`` is returned."""
    cols = curve.columns
    n = len(cols.t)
    if n < 3:
        return curve
    held = cols.interp == "constant"
    nxt = cols.interp == "step_next"
    single = cols.vin == cols.v
    same = cols.v[1:] == cols.v[:-1]  # key k+1 repeats key k
    drop = np.zeros(n, bool)
    # constant after constant, same value: the hold runs on through it
    drop[1:-1] = held[:-2] & held[1:-1] & same[:-1] & single[1:-1]
    # step_next after step_next, holding the value of the key after it: the same
    drop[1:-1] |= nxt[:-2] & nxt[1:-1] & same[1:] & single[1:-1]
    if not drop.any():
        return curve
    slim = curve.replace(keys=tuple(k for k, d in zip(curve.keys, drop, strict=True) if not d))
    b = np.asarray(curve.piecewise.breaks, dtype=float)
    lo, hi = float(b[0]), float(b[-1])
    span = hi - lo if hi > lo else 1.0
    check = np.unique(np.concatenate([b, 0.5 * (b[:-1] + b[1:]), np.linspace(lo - span, hi + span, 257)]))
    for d in (0, 1):
        a, z = np.asarray(curve(check, d), dtype=float), np.asarray(slim(check, d), dtype=float)
        if not np.array_equal(a, z) and not np.allclose(a, z, rtol=1e-12, atol=1e-12 * max(1.0, float(np.ptp(a)))):
            return curve
    return slim


def simplify_clip(clip: Clip, max_error: float | str | None = None, *, n_keys: int | None = None,
                  channels: Sequence[str] | None = None, max_angle: float = DEFAULT_MAX_ANGLE,
                  progress: Progress | None = None) -> tuple[Any, list[ChannelFit]]:
    """Simplify every channel of a clip: fewer keys, within a maximum error of the original.

    Parameters
    ----------
    clip : Clip
        The clip.
    max_error : float or str, optional
        Absolute, or ``"0.5%"`` of each channel's range; give this or ``n_keys``.
    n_keys : int, optional
        Keys to keep per channel instead.
    channels : sequence of str, optional
        The channels to simplify (default all).
    max_angle : float, default 0.1
        Largest rotation error of quaternion channels, degrees.
    progress : callable, optional
        Called with the fraction done, 0 to 1 (the command line's progress bar).

    Returns
    -------
    clip : Clip
        The simplified clip.
    reports : list of ChannelFit
        One per channel, the error measured on the curve.

    Raises
    ------
    ValueError
        Unless exactly one of ``max_error`` and ``n_keys`` is given.

    Notes
    -----
    :func:`simplify` on every keyed channel and :func:`simplify_rotation` on every quaternion
    channel; the kept keys are a subset of the original keys.

    References
    ----------
    .. [1] de Boor, C. and J. R. Rice, "Least squares cubic spline approximation II: variable
       knots", Purdue University, CSD TR 21, 1968.
    .. [2] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626.
    .. [3] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (fitting motion capture, measuring the error on the curve).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.fit import simplify_clip
    >>> c = mc.Curve([mc.Key(float(t), float(t % 7), interp="linear") for t in range(50)])
    >>> out, reports = simplify_clip(mc.Clip({"saw": c}), "1%")
    >>> reports[0].keys < reports[0].samples
    True"""
    from .quaternion import QuaternionCurve

    if (max_error is None) == (n_keys is None):
        raise ValueError("give exactly one of max_error and n_keys")
    rot_names = [n for n in (channels or list(clip.channels)) if isinstance(clip.channels[n], QuaternionCurve)]
    rot_chans, rot_stats = _simplify_rotations(clip, rot_names, max_angle)
    names = [n for n in (channels or list(clip.channels)) if isinstance(clip.channels[n], Curve)]
    tols: list[float | None] = []
    if max_error is not None:
        value, rel = parse_tolerance(max_error)
        for n in names:
            lo, hi = _value_range(clip.channels[n]) if rel else (0.0, 0.0)
            tols.append(value * (hi - lo) if rel else value)
    else:
        tols = [None] * len(names)
    plans = [_plan(clip.channels[n],
                   tol if tol is not None else 0.01 * float(np.ptp(clip.channels[n].values)))
             for n, tol in zip(names, tols, strict=True)]
    res = _simplify_plans(plans, tols, [n_keys] * len(names), 24)
    chans = dict(clip.channels)
    chans.update(rot_chans)
    stats = rot_stats
    for n, pl, tol, (cv, (err, at, rms)) in zip(names, plans, tols, res, strict=True):
        chans[n] = cv
        stats.append(ChannelFit(n, len(pl.curve.keys), len(cv.keys), float(tol or 0.0), err, rms, at=at))
    for n in (channels or list(clip.channels)):
        if not isinstance(clip.channels[n], (Curve, QuaternionCurve)):
            stats.append(ChannelFit(n, 0, 0, 0.0, 0.0, 0.0,
                                    skipped=f"a {type(clip.channels[n]).__name__} channel has no keys to remove"))
    if progress is not None:
        progress(1.0)
    return clip.replace(channels=chans), stats


# ================================================================================================
# One function per verb: fit and simplify, on a curve, a clip or arrays
# ================================================================================================


def _as_rows(values: Any, times: Any) -> tuple[np.ndarray, np.ndarray, bool]:
    """(times (N,), values (C, N), one row given) of array input; ``times`` defaults to the
    sample indices (frames 0, 1, ...)."""
    Y = np.asarray(values, dtype=float)
    if Y.ndim not in (1, 2):
        raise ValueError(f"values must have shape (N,) or (channels, N), got {Y.shape}")
    one = Y.ndim == 1
    Y2 = np.atleast_2d(Y)
    t = np.arange(Y2.shape[1], dtype=float) if times is None else np.asarray(times, dtype=float).ravel()
    return t, Y2, one


def _tolerances(max_error: float | str, rows: np.ndarray) -> np.ndarray:
    value, rel = parse_tolerance(max_error)
    return value * np.ptp(rows, axis=1) if rel and rows.shape[1] else np.full(len(rows), value)


def fit(data: Clip | Channel | ArrayLike, max_error: float | str, *, times: ArrayLike | None = None,
        channels: Sequence[str] | None = None,
        step: float = 1.0, smooth: dict[str, Any] | None = None, corners: bool = True, steps: bool = False,
        max_angle: float = DEFAULT_MAX_ANGLE, full_output: bool = False,
        progress: Progress | None = None) -> Any:
    """Fit dense samples (mocap, simulation, a bake) with few cubic keys within ``max_error``:
    the ``motioncurves fit`` verb.

    Parameters
    ----------
    data : Clip, Curve, QuaternionCurve or array_like
        A clip (its scalar channels fitted, quaternion channels simplified within ``max_angle``),
        one channel, or samples: ``values`` of shape (N,) or (C, N) at ``times``.
    max_error : float or str
        The largest error, absolute in the channel's units, or ``"0.5%"`` of each channel's
        value range.
    times : array_like, optional
        Sample times of array input (default ``0, 1, ..., N - 1``).
    channels : sequence of str, optional
        The clip's channels to fit (default all).
    step, smooth : optional
        Sampling step (frames) of channels that are curved between their keys, and smoothing
        of the samples first (keywords of :func:`smooth_values`); see :func:`fit_clip`.
    corners : bool
        Allow broken tangents where the input turns by more than the tolerance at a sample.
    steps : bool
        One-sample jumps become steps (``constant`` keys) instead of one-sample ramps, as the
        input has them; the reported error then includes what the steps cost.
    max_angle : float
        Largest rotation error of quaternion channels, in degrees.
    full_output : bool
        Also return what was done: a :class:`ChannelFit` (one channel) or a list of them.
    progress : callable, optional
        Called with the fraction done, 0 to 1 (the command line's progress bar).

    Returns
    -------
    fitted : same kind as ``data``
        A clip, a curve, or a curve (a list of curves for 2-D ``values``).
    report : ChannelFit or list of ChannelFit
        Only with ``full_output``.

    Notes
    -----
    The input is the continuous curve: samples (BVH, CSV) are straight between them, as they are
    read. The fit stays within ``max_error`` of it everywhere (each fitted segment is checked
    against the input between samples exactly, as the largest magnitude of a cubic on every
    sample interval, and refined where it is out), and the reported ``max_error`` is measured on
    the grid of :func:`motioncurves.measure.dense_times`. See the module docstring for the method.

    References
    ----------
    .. [1] de Boor, C. and J. R. Rice, "Least squares cubic spline approximation II: variable
       knots", Purdue University, CSD TR 21, 1968.
    .. [2] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626.
    .. [3] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (fitting motion capture, measuring the error on the curve).

    Examples
    --------
    >>> from motioncurves.fit import fit
    >>> import numpy as np
    >>> t = np.arange(240.0)
    >>> curve, report = fit(np.sin(t / 20), "0.5%", times=t, full_output=True)
    >>> len(curve.keys) < 24 and report.max_error <= report.tolerance * (1 + 1e-9)
    True
    """
    from .clip import Clip
    from .quaternion import QuaternionCurve

    if isinstance(data, Clip):
        out, stats = fit_clip(data, max_error, channels=channels, smooth=smooth, step=step, corners=corners,
                              steps=steps, max_angle=max_angle, progress=progress)
        return (out, stats) if full_output else out
    if isinstance(data, QuaternionCurve):
        new, _ = simplify_rotation(data, max_angle)
        err, at, rms = measured_error(data, new) if new is not data else (0.0, None, 0.0)
        stat = ChannelFit("rotation", len(data.keys), len(new.keys), max_angle, err, rms, at=at)
        return (new, stat) if full_output else new
    if hasattr(data, "piecewise"):  # one scalar channel: a one-channel clip in frames
        clip = Clip({"curve": data})
        out, stats = fit_clip(clip, max_error, smooth=smooth, step=step, corners=corners, steps=steps,
                              progress=progress)
        cv = out.channels["curve"]
        return (cv, replace(stats[0], name="curve")) if full_output else cv
    t, Y, one = _as_rows(data, times)
    curves, stats = fit_arrays(t, Y, _tolerances(max_error, Y), corners=corners, steps=steps, progress=progress)
    if one:
        return (curves[0], stats[0]) if full_output else curves[0]
    return (curves, stats) if full_output else curves


def simplify(data: Clip | Channel | ArrayLike, max_error: float | str | None = None, *, n_keys: int | None = None,
             times: ArrayLike | None = None, channels: Sequence[str] | None = None,
             max_angle: float = DEFAULT_MAX_ANGLE,
             samples_per_segment: int = 24, full_output: bool = False, progress: Progress | None = None) -> Any:
    """Remove keys while the curve stays within ``max_error`` of the original, or down to
    ``n_keys`` keys: the ``motioncurves simplify`` verb.

    Parameters
    ----------
    data : Curve, Clip, QuaternionCurve or array_like
        A keyed curve, a clip (every keyed channel, and every quaternion channel within
        ``max_angle``), a quaternion channel, or samples (``values`` (N,) or (C, N) at ``times``,
        straight between them) whose keys are to be thinned.
    max_error : float or str, optional
        The largest deviation, absolute, or ``"1%"`` of each channel's value range (degrees for
        a quaternion channel given alone; default ``max_angle``).
    n_keys : int, optional
        Instead of ``max_error``: keep this many keys per channel (the worst segments get keys
        first; the error is then what it is, and reported).
    times : array_like, optional
        Sample times of array input (default ``0, 1, ..., N - 1``).
    channels : sequence of str, optional
        The clip's channels to simplify (default all).
    max_angle : float, default 0.1
        Largest rotation error of quaternion channels, degrees.
    samples_per_segment : int, default 24
        Samples per original segment of the refit.
    full_output : bool
        Also return what was done: a :class:`ChannelFit` or a list of them.
    progress : callable, optional
        Called with the fraction done, 0 to 1 (the command line's progress bar).

    Returns
    -------
    simplified : same kind as ``data``
        The simplified curve, clip or quaternion channel (a list of curves for 2-D values).
    report : ChannelFit or list of ChannelFit
        Only with ``full_output``; ``max_error`` is measured between the original and the result
        on the grid of :func:`motioncurves.measure.dense_times`.

    Raises
    ------
    ValueError
        Unless exactly one of ``max_error`` and ``n_keys`` is given, for an ``n_keys`` below 1, or a
        percentage for a quaternion channel given alone (its tolerance is an angle).
    TypeError
        For a ``max_error`` that is neither a number nor a percentage string.

    Notes
    -----
    The kept keys are a subset of the original keys (their times unchanged). Runs of ``bezier``
    and ``linear`` segments are refitted as smooth (C1, ``aligned``) bezier segments; extrema of
    the key values that differ from both neighbours by more than ``max_error`` (1% of the range
    with ``n_keys``) and the ends of holds are kept with their exact values (and flat tangents if
    they were flat); ``constant``, ``step_next`` and easing segments are kept with their keys, and
    so are dual-valued keys. The refit is made on ``samples_per_segment`` samples per original
    segment; the result is then measured on the honest grid, and where that breaks the tolerance
    it is refitted on twice and four times as many samples, then the original is kept.

    References
    ----------
    .. [1] de Boor, C. and J. R. Rice, "Least squares cubic spline approximation II: variable
       knots", Purdue University, CSD TR 21, 1968.
    .. [2] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626.
    .. [3] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (fitting motion capture, measuring the error on the curve).

    Examples
    --------
    >>> from motioncurves.fit import simplify
    >>> from motioncurves import Curve, Key
    >>> c = Curve([Key(float(t), float(t % 7), interp="linear") for t in range(50)])
    >>> s, report = simplify(c, "1%", full_output=True)
    >>> report.keys < report.samples and report.max_error <= report.tolerance * (1 + 1e-9)
    True
    """
    from .clip import Clip
    from .quaternion import QuaternionCurve

    if isinstance(data, Clip):
        out, stats = simplify_clip(data, max_error, n_keys=n_keys, channels=channels, max_angle=max_angle,
                                   progress=progress)
        return (out, stats) if full_output else out
    if isinstance(data, QuaternionCurve):
        angle = max_angle if max_error is None else parse_tolerance(max_error)[0]
        if isinstance(max_error, str) and parse_tolerance(max_error)[1]:
            raise ValueError("a quaternion channel's tolerance is an angle in degrees, not a percentage")
        new, _ = simplify_rotation(data, angle)
        err, at, rms = measured_error(data, new) if new is not data else (0.0, None, 0.0)
        stat = ChannelFit("rotation", len(data.keys), len(new.keys), angle, err, rms, at=at)
        return (new, stat) if full_output else new
    if isinstance(data, Curve):
        cv, stat = _simplify_curve(data, max_error, n_keys, samples_per_segment)
        return (cv, stat) if full_output else cv
    t, Y, one = _as_rows(data, times)
    _check_samples(t, Y, None)
    results = [_simplify_curve(_linear_curve(t, row), max_error, n_keys, samples_per_segment) for row in Y]
    curves = [r[0] for r in results]
    stats = [replace(r[1], name=f"channel {i}") for i, r in enumerate(results)]
    if one:
        return (curves[0], stats[0]) if full_output else curves[0]
    return (curves, stats) if full_output else curves


def _value_range(curve: Curve) -> tuple[float, float]:
    """A curve's value range over its keys' span: its key values where it is straight or held
    between them (raw samples: the extremes of a polyline are at its corners), else
    :meth:`~motioncurves.piecewise.Piecewise.value_range` (extrema between keys)."""
    lin = _piecewise_linear(curve)
    if lin is not None:
        return float(np.min(lin[1])), float(np.max(lin[1]))
    return curve.piecewise.value_range()


def _simplify_curve(curve: Curve, max_error: float | str | None, n_keys: int | None,
                    samples_per_segment: int) -> tuple[Curve, ChannelFit]:
    if (max_error is None) == (n_keys is None):
        raise ValueError("give exactly one of max_error and n_keys")
    tol: float | None = None
    if max_error is not None:
        if isinstance(max_error, bool) or not isinstance(max_error, (int, float, str, np.floating, np.integer)):
            raise TypeError(f"max_error must be a number or a percentage such as '1%', got {max_error!r}")
        value, rel = parse_tolerance(max_error if isinstance(max_error, str) else float(max_error))
        if rel:
            lo, hi = _value_range(curve)
            tol = value * (hi - lo)
        else:
            tol = value
    if n_keys is not None and (int(n_keys) != n_keys or n_keys < 1):
        raise ValueError(f"n_keys must be an integer >= 1, got {n_keys!r}")
    prom = tol if tol is not None else 0.01 * float(np.ptp(curve.values))
    (cv, (err, at, rms)), = _simplify_plans([_plan(curve, prom)], [tol], [n_keys], samples_per_segment)
    return cv, ChannelFit("curve", len(curve.keys), len(cv.keys), float(tol or 0.0), err, rms, at=at)


# ================================================================================================
# Rotation channels: keep the keys slerp needs
# ================================================================================================

def simplify_rotation(curve: QuaternionCurve, max_angle: float = DEFAULT_MAX_ANGLE) -> tuple[QuaternionCurve, float]:
    """A quaternion channel with the keys slerp can do without, within an angle of the original.

    Parameters
    ----------
    curve : QuaternionCurve
        The rotation channel.
    max_angle : float, default 0.1
        The largest rotation angle from the original, degrees.

    Returns
    -------
    curve : QuaternionCurve
        The channel with a subset of its keys.
    angle : float
        Its largest rotation angle from the original, degrees, measured on the grid of
        :func:`motioncurves.measure.dense_times`.

    Raises
    ------
    ValueError
        For a channel that is not a quaternion channel, or a negative or non-finite angle.

    Notes
    -----
    Douglas-Peucker on each run of ``linear`` keys, checked
    at every original key and ``motioncurves.measure.PER_INTERVAL`` points of every original
    interval (a run keeps its end keys and, recursively, the interior key nearest to where the
    slerp between the kept ones is farthest from the original, while that is above the
    tolerance). ``constant`` segments and ``cubic`` keys are kept as they are. Returns the
    channel and its largest rotation angle (degrees) from the original, measured on the grid of
    :func:`motioncurves.measure.dense_times`. The angle is that of :math:`p^{-1} q`
    (:func:`~motioncurves.quaternion.rotation_angle`), the same for :math:`q` and :math:`-q`.

    References
    ----------
    .. [1] Douglas, D. H. and T. K. Peucker, "Algorithms for the reduction of the number of points
       required to represent a digitized line or its caricature", *Cartographica* 10(2),
       pp. 112-122, 1973.
    .. [2] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, 1985.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.fit import simplify_rotation
    >>> from motioncurves.quaternion import QuaternionCurve, quaternion_keys, slerp
    >>> q = slerp(np.array([0, 0, 0, 1.0]), np.array([0, 0, 1, 0.0]), np.linspace(0, 1, 11))
    >>> turn = QuaternionCurve(quaternion_keys([(float(i), tuple(r)) for i, r in enumerate(q)]))
    >>> simple, angle = simplify_rotation(turn, 0.1)  # one slerp: two keys are exact
    >>> len(simple.keys), angle < 1e-9
    (2, True)
    """
    from .measure import PER_INTERVAL
    from .quaternion import QuaternionCurve, rotation_angle, slerp

    if not isinstance(curve, QuaternionCurve):
        raise ValueError("simplify_rotation takes a quaternion channel")
    if not (math.isfinite(max_angle) and max_angle >= 0):
        raise ValueError(f"max_angle must be a finite number of degrees >= 0, got {max_angle!r}")
    keys = curve.keys
    n = len(keys)
    if n < 3:
        return curve, 0.0
    t = curve.times
    q = np.array([k.q for k in keys], dtype=float)
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    lin = np.array([k.interp == "linear" for k in keys[:-1]], bool)
    keep = np.ones(n, bool)
    # the check grid: every key and PER_INTERVAL points of every interval, with the original there
    s = np.arange(PER_INTERVAL) / PER_INTERVAL
    grid = np.concatenate([(t[:-1, None] + np.diff(t)[:, None] * s[None, :]).ravel(), t[-1:]])
    key_at = np.arange(n) * PER_INTERVAL  # index of each key in grid
    orig = np.asarray(curve.evaluate(grid), dtype=float).T
    orig /= np.linalg.norm(orig, axis=1, keepdims=True)
    for i, last in spans_where(t[:-1], lin):  # one pass per run of linear segments: keys i..j
        j = last + 1
        keep[i + 1:j] = False
        stack = [(i, j)]
        while stack:  # one step per kept key: the split is vectorised over the span
            a, b = stack.pop()
            if b - a < 2:
                continue
            g0, g1 = key_at[a], key_at[b]
            tt = grid[g0:g1 + 1]
            u = (tt - t[a]) / (t[b] - t[a])
            err = np.degrees(rotation_angle(slerp(q[a], q[b], u), orig[g0:g1 + 1]))
            m = int(np.argmax(err))
            if err[m] > max_angle:
                # the interior key nearest the worst point
                kk = a + int(np.clip(np.rint(m / PER_INTERVAL), 1, b - a - 1))
                keep[kk] = True
                stack.extend(((a, kk), (kk, b)))
    if keep.all():
        return curve, 0.0
    out = replace(curve, keys=tuple(k for k, kp in zip(keys, keep, strict=True) if kp))
    return out, measured_error(curve, out)[0]


def _simplify_rotations(clip: Any, names: Sequence[str], max_angle: float) -> tuple[dict[str, Any], list[ChannelFit]]:
    chans: dict[str, Any] = {}
    stats: list[ChannelFit] = []
    for n in names:
        ch = clip.channels[n]
        if any(k.interp == "cubic" for k in ch.keys):
            stats.append(ChannelFit(n, len(ch.keys), len(ch.keys), max_angle, 0.0, 0.0,
                                    skipped="cubic rotation keys are kept as they are"))
            continue
        new, _ = simplify_rotation(ch, max_angle)
        chans[n] = new
        err, at, rms = measured_error(ch, new) if new is not ch else (0.0, None, 0.0)
        stats.append(ChannelFit(n, len(ch.keys), len(new.keys), max_angle, err, rms, at=at))
    return chans, stats


# ================================================================================================
# Smoothing
# ================================================================================================


def _step_pieces(y: np.ndarray, times: np.ndarray) -> list[slice]:
    """Pieces of one channel between detected steps (jumps of 5% of its range far above its noise)."""
    n = len(y)
    rng = float(np.ptp(y)) if n else 0.0
    if n < 4 or rng == 0:
        return [slice(0, n)]
    p = _Samples(times, y, np.array([0, n]), np.array([0.0125 * rng]))
    step, _, _ = _detect(p)
    cuts = np.flatnonzero(step) + 1
    edges = np.concatenate([[0], cuts, [n]])
    return [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:], strict=True) if b > a]


def smooth_values(values: ArrayLike, *, method: str = "butterworth", fps: float | None = None,
                  times: ArrayLike | None = None,
                  cutoff: float = 6.0, order: int = 2, sigma: float = 2.0, lam: float | None = None,
                  keep_steps: bool = True) -> np.ndarray:
    """Smooth uniformly sampled values: one channel (N,) or many (C, N).

    Parameters
    ----------
    values : array_like
        Shape (N,) or (C, N).
    method : {"butterworth", "gaussian", "spline"}, default "butterworth"
        The filter.
    fps : float, optional
        The sampling rate, Hz (needed by ``butterworth``).
    times : array_like, optional
        Sample times of ``spline`` (default ``0, 1, ...``).
    cutoff : float, default 6.0
        The Butterworth cut-off, Hz, below the Nyquist frequency ``fps / 2``.
    order : int, default 2
        The Butterworth order.
    sigma : float, default 2.0
        The Gaussian's standard deviation, in samples.
    lam : float, optional
        The smoothing spline's penalty (default: generalised cross-validation).
    keep_steps : bool, default True
        Keep steps sharp: samples are filtered piece by piece between detected steps, and a
        curve's constant (and ``step_next``) segments are kept as they are, each run of the curve
        between them (or a dual-valued key) resampled and filtered on its own, the jump kept as a
        dual-valued key.

    Returns
    -------
    numpy.ndarray
        The smoothed values, the shape of ``values``.

    Raises
    ------
    ValueError
        For an unknown method, ``butterworth`` without ``fps`` or with a cut-off outside
        (0, fps/2), an order below 1, or a ``sigma`` <= 0.

    Notes
    -----

    * ``gaussian``: a Gaussian filter of ``sigma`` samples (:func:`scipy.ndimage.gaussian_filter1d`,
      the ends held);
    * ``butterworth``: a zero-phase low-pass Butterworth filter of ``order`` at ``cutoff`` Hz
      (:func:`scipy.signal.sosfiltfilt`; ``fps`` is the sampling rate; 6 Hz is the usual choice
      for human motion capture);
    * ``spline``: a cubic smoothing spline (:func:`scipy.interpolate.make_smoothing_spline`,
      ``lam`` chosen by generalised cross-validation when not given) at ``times``.

    With ``keep_steps`` each channel is filtered piece by piece between detected steps (a jump of
    5% of its range standing far out of its noise), so steps stay sharp. ``sosfiltfilt`` runs the
    filter forwards and backwards: zero phase (no lag), the magnitude response squared.

    References
    ----------
    .. [1] Winter, D. A., *Biomechanics and Motor Control of Human Movement*, 4th ed., Wiley,
       2009, chapter 3 (low-pass filtering of motion data, the 6 Hz cut-off).
    .. [2] SciPy, ``scipy.signal.sosfiltfilt``, ``scipy.ndimage.gaussian_filter1d`` and
       ``scipy.interpolate.make_smoothing_spline``, https://docs.scipy.org/doc/scipy/reference/

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.fit import smooth_values
    >>> t = np.arange(120.0)
    >>> clean = np.sin(t / 10)
    >>> noisy = clean + np.random.default_rng(0).normal(0, 0.05, t.shape)
    >>> smooth = smooth_values(noisy, fps=24)
    >>> bool(np.abs(smooth - clean).max() < np.abs(noisy - clean).max())
    True
    """
    if method not in SMOOTHING_METHODS:
        raise ValueError(f"unknown smoothing method {method!r}; expected one of "
                         f"{', '.join(SMOOTHING_METHODS)}")
    Y = np.asarray(values, dtype=float)
    one = Y.ndim == 1
    Y2 = np.atleast_2d(Y).copy()
    N = Y2.shape[1]
    t = np.arange(N, dtype=float) if times is None else np.asarray(times, dtype=float)
    if method == "butterworth":
        if fps is None or not fps > 0:
            raise ValueError("the butterworth filter needs the sampling rate fps")
        if not (0 < cutoff < fps / 2):
            raise ValueError(f"cutoff must be between 0 and the Nyquist frequency {fps / 2:g} Hz, "
                             f"got {cutoff:g}")
        if int(order) != order or order < 1:
            raise ValueError(f"order must be an integer >= 1, got {order!r}")
    if method == "gaussian" and not sigma > 0:
        raise ValueError(f"sigma must be > 0 samples, got {sigma!r}")
    for c in range(Y2.shape[0]):
        pieces = _step_pieces(Y2[c], t) if keep_steps else [slice(0, N)]
        for sl in pieces:
            Y2[c, sl] = _smooth_piece(Y2[c, sl], t[sl], method, fps, cutoff, int(order), sigma, lam)
    return Y2[0] if one else Y2


def _smooth_piece(y: np.ndarray, t: np.ndarray, method: str, fps: float | None, cutoff: float, order: int,
                  sigma: float, lam: float | None) -> np.ndarray:
    n = len(y)
    if n < 3 or np.ptp(y) == 0:
        return y
    if method == "gaussian":
        gaussian_filter1d = require("scipy.ndimage", None, "Gaussian smoothing").gaussian_filter1d

        return np.asarray(gaussian_filter1d(y, sigma, mode="nearest"))
    if method == "butterworth":
        signal = require("scipy.signal", None, "Butterworth smoothing")
        butter, sosfiltfilt = signal.butter, signal.sosfiltfilt

        sos = butter(order, cutoff, fs=fps, output="sos")
        padlen = min(3 * (2 * len(sos) + 1), n - 1)
        if n <= 2 * len(sos) + 1:
            return y
        return np.asarray(sosfiltfilt(sos, y, padlen=padlen))
    make_smoothing_spline = require("scipy.interpolate", None, "spline smoothing").make_smoothing_spline

    if n < 5:
        return y
    spl = make_smoothing_spline(t, y, lam=lam)
    return np.asarray(spl(t))


def smooth_clip(clip: Clip, *, channels: Sequence[str] | None = None, step: float = 1.0,
                **options: Any) -> Clip:
    """A clip's scalar channels sampled, smoothed, and stored as linear keys at the samples.

    Parameters
    ----------
    clip : Clip
        The clip.
    channels : sequence of str, optional
        The channels to smooth (default every scalar channel).
    step : float, default 1.0
        The sampling step, in frames.
    **options
        Keywords of :func:`smooth_values` (``method``, ``cutoff``, ``sigma`` ...); its ``fps`` is
        the clip's divided by ``step``.

    Returns
    -------
    Clip
        The clip with the smoothed channels.

    Notes
    -----
    Each channel is sampled every ``step`` frames over the clip's frame range and filtered by
    :func:`smooth_values`; the result is the samples' straight-line curve, ready for
    :func:`fit_clip`.

    References
    ----------
    .. [1] Winter, D. A., *Biomechanics and Motor Control of Human Movement*, 4th ed., Wiley,
       2009, chapter 3 (low-pass filtering of motion data, the 6 Hz cut-off).
    .. [2] SciPy, ``scipy.signal.sosfiltfilt``, ``scipy.ndimage.gaussian_filter1d`` and
       ``scipy.interpolate.make_smoothing_spline``, https://docs.scipy.org/doc/scipy/reference/

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.fit import smooth_clip
    >>> t = np.arange(120.0)
    >>> take = mc.Clip({"a": mc.Curve([mc.Key(x, float(np.sin(x / 10)), interp="linear") for x in t])})
    >>> len(smooth_clip(take)["a"].keys)
    120"""
    names, _ = _fittable(clip, channels)
    if not names:
        return clip
    times = frame_grid(clip, step)
    rows = [clip.names.index(n) for n in names]
    Y = smooth_values(clip.sample(times)[rows], fps=clip.fps / step, times=times, **options)
    chans = dict(clip.channels)
    for n, y in zip(names, Y, strict=True):
        c = clip.channels[n]
        stepped = _smooth_stepped(c, times, clip.fps / step, options) if options.get("keep_steps", True) else None
        keys = stepped if stepped is not None else [Key(float(a), float(b), interp="linear", tangent="vector")
                                                     for a, b in zip(times, y, strict=True)]
        chans[n] = Curve(keys, **_settings(c))
    return clip.replace(channels=chans)


_STEP_INTERPS = ("constant", "step_next")


def _smooth_stepped(c: Any, times: np.ndarray, fps: float, options: dict[str, Any]) -> list[Key] | None:
    """The keys of :func:`smooth_clip` for a curve with steps, or None when it has none.

    A step is a constant (or ``step_next``) segment or a dual-valued key. Each run of the curve
    between steps is sampled on ``times`` plus its two ends (one-sided values there) and filtered
    on its own; each step segment is kept as a constant key of its value, and a run's filtered
    end becomes the ``v_in`` of the key that starts the next piece, so the steps stay sharp.
    """
    if not isinstance(c, Curve) or c.inner_loop is not None:
        return None
    ks = c.keys
    n = len(ks)
    step_seg = [i for i in range(n - 1) if ks[i].interp in _STEP_INTERPS]
    dual = [i for i, k in enumerate(ks) if k.v_in is not None and k.v_in != k.v]
    if not step_seg and not dual:
        return None
    kt = c.times
    breaks = sorted({float(kt[i]) for i in step_seg} | {float(kt[i + 1]) for i in step_seg}
                    | {float(kt[i]) for i in dual})
    index = {float(t): i for i, t in enumerate(kt)}
    edges = [-math.inf, *breaks, math.inf]
    out: list[Key] = []
    pending: float | None = None
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        i = index.get(lo)
        if i is not None and i < n - 1 and ks[i].interp in _STEP_INTERPS and float(kt[i + 1]) == hi:
            held = float(c(0.5 * (lo + hi)))
            out.append(Key(lo, held, interp="constant", v_in=None if pending in (None, held) else pending))
            pending = None
            continue
        inner = times[(times > lo) & (times < hi)]
        if not math.isfinite(lo) and not len(inner):
            continue
        if not math.isfinite(hi) and not len(inner) and math.isfinite(lo):
            out.append(Key(lo, float(ks[i].v) if i is not None else float(c(lo)), interp="linear",
                           tangent="vector", v_in=pending))
            pending = None
            continue
        ts = np.concatenate([[lo] if math.isfinite(lo) else [], inner, [hi] if math.isfinite(hi) else []])
        ys = np.asarray(c(ts), dtype=float)
        if math.isfinite(lo) and i is not None:
            ys[0] = ks[i].v
        j = index.get(hi)
        if math.isfinite(hi) and j is not None and j > 0:
            kj = ks[j]
            ys[-1] = kj.v if kj.v_in is None else kj.v_in
        yf = smooth_values(ys, fps=fps, times=ts, **options)
        last = len(ts) - 1 if math.isfinite(hi) else len(ts)
        for m in range(last):
            vin = pending if m == 0 else None
            out.append(Key(float(ts[m]), float(yf[m]), interp="linear", tangent="vector",
                           v_in=None if vin is None or vin == float(yf[m]) else vin))
            pending = None
        if math.isfinite(hi):
            pending = float(yf[-1])
    if pending is not None:  # the curve ends on a break: its last key closes the last run
        out.append(Key(breaks[-1], float(c(breaks[-1])), interp="linear", tangent="vector", v_in=pending))
    return out


# ================================================================================================
# Euler filter
# ================================================================================================

_ROT_NAME = re.compile(r"(?:^|[._:\s])(?:[xyz]\s*rot(?:ation)?|rot(?:ation|ate)?\s*[._]?\s*[xyz]|r[xyz])$",
                       re.I)
_DEG_UNITS = ("deg", "degree", "degrees", "°")
_RAD_UNITS = ("rad", "radian", "radians")


def is_rotation_channel(name: str, channel: Channel) -> bool:
    """Whether a channel holds an Euler angle, by its settings or its name.

    Parameters
    ----------
    name : str
        The channel's name.
    channel : object
        The channel.

    Returns
    -------
    bool
        True for a keyed :class:`~motioncurves.curve.Curve` with a ``rotation_order``, an angle
        unit (degrees or radians), or a name such as ``Hips.Xrotation`` (BVH),
        ``cube.rotation.x``, ``rotateY`` (Maya) or ``rz``.

    Notes
    -----
    The channels :func:`euler_filter_clip` filters by default; names follow the conventions of
    BVH, Maya, Blender and glTF exports.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Discontinuity (Euler) Filter",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/channels/editing.html
    .. [2] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.fit import is_rotation_channel
    >>> c = mc.Curve([mc.Key(0, 0.0)])
    >>> is_rotation_channel("Hips.Xrotation", c), is_rotation_channel("ball.tx", c)
    (True, False)
    """
    if not isinstance(channel, Curve):
        return False
    if channel.rotation_order is not None:
        return True
    if channel.unit is not None and channel.unit.lower() in _DEG_UNITS + _RAD_UNITS:
        return True
    return bool(_ROT_NAME.search(name))


def _period(channel: Any, period: float | None) -> float:
    if period is not None:
        return float(period)
    unit = (getattr(channel, "unit", None) or "").lower()
    return 2 * math.pi if unit in _RAD_UNITS else 360.0


@overload
def euler_filter(data: Clip, period: float | None = ..., *, channels: Sequence[str] | None = ...,
                 flips: bool = ..., full_output: Literal[False] = ...) -> Clip: ...
@overload
def euler_filter(data: Clip, period: float | None = ..., *, channels: Sequence[str] | None = ...,
                 flips: bool = ..., full_output: Literal[True]) -> tuple[Clip, list[str]]: ...
@overload
def euler_filter(data: Curve, period: float | None = ..., *, channels: None = ..., flips: bool = ...,
                 full_output: Literal[False] = ...) -> Curve: ...
@overload
def euler_filter(data: ArrayLike, period: float | None = ..., *, channels: None = ..., flips: bool = ...,
                 full_output: Literal[False] = ...) -> np.ndarray: ...
def euler_filter(data: Clip | Curve | ArrayLike, period: float | None = None, *,
                 channels: Sequence[str] | None = None, flips: bool = False, full_output: bool = False) -> Any:
    r"""Remove whole-turn jumps from Euler angles: the ``motioncurves euler-filter`` verb.

    Parameters
    ----------
    data : Clip, Curve or array_like
        A clip (its rotation channels, or those of ``channels``), one Euler angle channel (its
        key values), or angles of any shape (filtered along the last axis).
    period : float, optional
        One turn: 360 (degrees) by default, ``2 pi`` for radians; a channel whose unit is
        radians defaults to ``2 pi``.
    channels : sequence of str, optional
        A clip's channels to filter (default those :func:`is_rotation_channel` recognises).
    flips : bool, default False
        A clip's joints whose three rotation channels share their key times also lose their
        gimbal flips (:func:`euler_filter_clip`).
    full_output : bool, default False
        A clip: also return the names of the channels that changed.

    Returns
    -------
    filtered : Clip, Curve or numpy.ndarray
        The same kind as ``data``: every value moved by a multiple of ``period`` to within half
        a turn of the previous one (the first kept).
    changed : list of str
        Only for a clip with ``full_output``.

    Raises
    ------
    ValueError
        For a period <= 0, or a named channel that is not a keyed scalar channel.
    TypeError
        For ``channels``, ``flips`` or ``full_output`` given with a single channel or an array.

    Notes
    -----
    :math:`y_i' = y_i - P \sum_{j \le i} \mathrm{round}((y_j - y_{j-1})/P)`: one vectorised
    cumulative sum. On a curve it moves each key (a dual-valued key's ``v_in`` first) and its
    handles, which are offsets, with it: every segment keeps its shape, moved by whole turns
    (:func:`euler_filter_curve`). Blender's discontinuity (Euler) filter does the same on
    F-curve keys; Maya's Euler filter on its rotation curves.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Discontinuity (Euler) Filter",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/channels/editing.html
    .. [2] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.

    Examples
    --------
    >>> from motioncurves.fit import euler_filter
    >>> euler_filter([10, 350, 20, 370])
    array([ 10., -10.,  20.,  10.])
    >>> import motioncurves as mc
    >>> clip = mc.Clip({"Hips.Xrotation": mc.Curve([mc.Key(0, 170.0), mc.Key(1, -170.0)])})
    >>> [k.v for k in euler_filter(clip)["Hips.Xrotation"].keys]
    [170.0, 190.0]
    """
    from .clip import Clip

    if isinstance(data, Clip):
        out, changed = euler_filter_clip(data, channels, period=period, flips=flips)
        return (out, changed) if full_output else out
    if channels is not None or flips or full_output:
        raise TypeError("channels, flips and full_output are for a clip")
    if isinstance(data, Curve):
        return euler_filter_curve(data, period)
    return _euler_filter_values(data, 360.0 if period is None else period)


def _euler_filter_values(values: ArrayLike, period: float) -> np.ndarray:
    y = np.asarray(values, dtype=float)
    if not period > 0:
        raise ValueError(f"period must be > 0, got {period!r}")
    if y.shape[-1] < 2:
        return y.copy()
    d = np.diff(y, axis=-1)
    turns = np.round(d / period)
    shift = -period * np.cumsum(turns, axis=-1)
    out = y.copy()
    out[..., 1:] += shift
    return out


def euler_filter_curve(curve: Curve, period: float | None = None) -> Curve:
    """A rotation curve with each key moved by whole turns so that neighbouring keys are within half a turn.

    Parameters
    ----------
    curve : Curve
        An Euler angle channel.
    period : float, optional
        One turn (default 360, or ``2 pi`` when the curve's unit is radians).

    Returns
    -------
    Curve
        The filtered curve (the same object when nothing moved).

    Notes
    -----
    :func:`euler_filter` on the sequence of key values (a dual-valued key's ``v_in`` first).
    Handles are offsets, so a segment whose two ends move by the same number of turns keeps its
    shape exactly, moved by those turns, and so do the extrapolations. Automatic tangents
    (``auto``, ``auto_clamped``, the classic and Maya modes) resolve from the neighbouring keys, so
    a key next to a segment whose ends moved by *different* turns would change the handle it
    gives the unchanged side: such a key becomes ``free``, its handle on the unchanged side
    frozen as the original curve resolved it, its handle on the other side as its mode resolves
    it on the moved keys (repeated until no kept segment changes, for the global splines). The
    segments between keys moved by different turns are the ones the filter is meant to change.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Discontinuity (Euler) Filter",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/channels/editing.html
    .. [2] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.fit import euler_filter_curve
    >>> c = euler_filter_curve(mc.Curve([mc.Key(0, 170.0), mc.Key(1, -170.0)]))
    >>> [k.v for k in c.keys]
    [170.0, 190.0]
    """
    per = _period(curve, period)
    seq = []
    for k in curve.keys:
        if k.v_in is not None:
            seq.append(k.v_in)
        seq.append(k.v)
    new = _euler_filter_values(np.array(seq), per)
    shift = new - np.array(seq)
    out = []
    i = 0
    changed = False
    for k in curve.keys:
        if k.v_in is not None:
            vin = k.v_in + shift[i]
            i += 1
        else:
            vin = None
        v = k.v + shift[i]
        i += 1
        if shift[i - 1] != 0 or (vin is not None and vin != k.v_in):
            changed = True
        out.append(k.replace(v=float(v), v_in=None if vin is None else float(vin)))
    if not changed:
        return curve
    return _keep_segment_shapes(curve, out, shift)


def _keep_segment_shapes(curve: Curve, out: list[Key], shift: np.ndarray) -> Curve:
    """Freeze the handles that moving keys by different turns would change (see :func:`euler_filter_curve`).

    ``shift`` holds the turns added to each value of the key sequence (a dual-valued key's
    ``v_in`` first). A key side facing a segment whose two ends moved by the same amount (or the
    extrapolation) takes its handle from ``curve``; the other side takes the handle its mode
    resolves to on the moved keys. Keys whose resolved handles are unchanged keep their modes.
    """
    n = len(out)
    s_in = np.empty(n)
    s_out = np.empty(n)
    i = 0
    for j, k in enumerate(curve.keys):
        if k.v_in is not None:
            s_in[j] = shift[i]
            i += 1
        s_out[j] = shift[i]
        if k.v_in is None:
            s_in[j] = shift[i]
        i += 1
    same_in = np.ones(n, bool)
    same_out = np.ones(n, bool)
    same_in[1:] = s_out[:-1] == s_in[1:]
    same_out[:-1] = same_in[1:]
    hin0, hout0 = curve.handles
    keys = list(out)
    frozen = np.zeros(n, bool)
    # freezing a key can change the handles other modes resolve to (global splines): repeat
    for _ in range(n + 1):
        new = curve.with_keys(keys)
        hin1, hout1 = new.handles
        tol = 1e-12 * (1.0 + np.abs(hin0).max(initial=0.0) + np.abs(hout0).max(initial=0.0))
        bad = ((same_in & (np.abs(hin1 - hin0) > tol).any(axis=1))
               | (same_out & (np.abs(hout1 - hout0) > tol).any(axis=1))) & ~frozen
        if not bad.any():
            return new
        for m in np.flatnonzero(bad).tolist():
            hi = hin0[m] if same_in[m] else hin1[m]
            ho = hout0[m] if same_out[m] else hout1[m]
            keys[m] = keys[m].replace(tangent="free", in_handle=(float(hi[0]), float(hi[1])),
                                      out_handle=(float(ho[0]), float(ho[1])))
        frozen |= bad
    return curve.with_keys(keys)


def _wrapped(d: np.ndarray, period: float) -> np.ndarray:
    """Differences folded into [-period/2, period/2)."""
    return cast(np.ndarray, (d + period / 2) % period - period / 2)


def euler_flip_states(angles: ArrayLike, order: str, period: float = 360.0) -> np.ndarray:
    """Which rows of Euler triples are best written as their other solution (gimbal flips undone).

    Parameters
    ----------
    angles : array_like
        Shape (m, 3): angles about ``order[0]``, ``order[1]``, ``order[2]``.
    order : str
        Three axes, composed in that order (``XYZ``, ``ZXY``, ``ZXZ`` ...; the first two differ).
    period : float, default 360.0
        One turn.

    Returns
    -------
    numpy.ndarray
        Shape (m,) bool: whether each row should take its other solution.

    Raises
    ------
    ValueError
        For rows that are not triples or an order that is not three axes.

    Notes
    -----
    The other solution of a row: for three distinct axes (a, b, c) -> (a + half, half - b,
    c + half), for a repeated first axis (a, b, c) -> (a + half, -b, c + half), half a turn being
    ``period / 2``; both give the same rotation matrix.

    Greedy, as animators' Euler filters are: each row takes the solution nearer (summed
    whole-turn-folded distance) to the previous row as written; the first row stays. Vectorised: the
    choice at row i, given the previous state, is one of keep / switch / force 0 / force 1, and
    the states follow from those by a parity count since the last forced row.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Discontinuity (Euler) Filter",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/channels/editing.html
    .. [2] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.

    Examples
    --------
    >>> from motioncurves.fit import euler_flip_states
    >>> euler_flip_states([[10, 170, 20], [190, 10, 200]], "XYZ")  # the second row is a flip of the first
    array([False,  True])
    """
    e = np.asarray(angles, dtype=float)
    order = order.upper()
    if e.ndim != 2 or e.shape[1] != 3 or len(order) != 3 or set(order) - set("XYZ") or order[0] == order[1] \
            or order[1] == order[2]:
        raise ValueError(f"Euler flips need rows of three angles and an order of three axes (XYZ, ZXY, ZXZ, ...), "
                         f"got {e.shape} and {order!r}")
    n = len(e)
    if n < 2:
        return np.zeros(n, bool)
    half = period / 2
    alt = e.copy()
    alt[:, 0] += half
    alt[:, 1] = (half - e[:, 1]) if order[0] != order[2] else -e[:, 1]
    alt[:, 2] += half
    cand = (e, alt)
    # cost[sp][sc][i-1]: from row i-1 in state sp to row i in state sc
    cost = [[np.abs(_wrapped(cand[sc][1:] - cand[sp][:-1], period)).sum(axis=1) for sc in (0, 1)]
            for sp in (0, 1)]
    nxt0 = cost[0][1] < cost[0][0]  # the state after a row in state 0 (ties keep the state)
    nxt1 = ~(cost[1][0] < cost[1][1])  # ... after a row in state 1
    forced = nxt0 == nxt1
    switch = nxt0 & ~nxt1
    idx = np.arange(1, n)
    last = np.maximum.accumulate(np.where(forced, idx, 0))  # the last forced row (0: none)
    base = np.where(last > 0, nxt0[np.maximum(last - 1, 0)], False)
    flips = np.concatenate(([0], np.cumsum(switch & ~forced)))
    parity = (flips[idx] - flips[last]) % 2 == 1
    return np.concatenate(([False], base ^ parity))


_AXIS_TOKEN = re.compile(r"^(?P<pre>.*?)(?:(?P<a>[xyz])rotation|rotation[._]?(?P<b>[xyz])|rotate(?P<c>[xyz])"
                         r"|r(?P<d>[xyz]))$", re.I)


def _euler_triples(clip: Any, names: Sequence[str]) -> list[tuple[str, str, str, str]]:
    """(channel about order[0], order[1], order[2], order) for each joint whose three rotation
    channels share a known rotation order and their key times (per-frame keys, as BVH)."""
    groups: dict[str, dict[str, str]] = {}
    for n in names:
        m = _AXIS_TOKEN.match(n)
        if m is None:
            continue
        axis = next(g for g in (m.group("a"), m.group("b"), m.group("c"), m.group("d")) if g).upper()
        groups.setdefault(m.group("pre"), {})[axis] = n
    out = []
    for axes in groups.values():
        if len(axes) != 3:
            continue
        chans = [clip.channels[axes[a]] for a in "XYZ"]
        orders = {getattr(c, "rotation_order", None) for c in chans}
        if len(orders) != 1 or not all(isinstance(c, Curve) for c in chans):
            continue
        order = next(iter(orders))
        if not isinstance(order, str) or sorted(order.upper()) != ["X", "Y", "Z"]:
            continue
        if not all(np.array_equal(chans[0].times, c.times) for c in chans[1:]):
            continue
        if any(k.v_in is not None for c in chans for k in c.keys):
            continue
        order = order.upper()
        out.append((axes[order[0]], axes[order[1]], axes[order[2]], order))
    return out


def _flip_curves(curves: list[Curve], flips: np.ndarray, period: float, distinct: bool) -> list[Curve]:
    """The three channels with the flipped keys rewritten as the other Euler solution (the middle
    angle's handles mirrored: its value runs the other way)."""
    half = period / 2
    out = []
    for j, c in enumerate(curves):
        keys = list(c.keys)
        for i in np.flatnonzero(flips):
            k = keys[i]
            if j == 1:
                mirror = {"in_handle": None if k.in_handle is None else (k.in_handle[0], -k.in_handle[1]),
                          "out_handle": None if k.out_handle is None else (k.out_handle[0], -k.out_handle[1])}
                keys[i] = k.replace(v=(half - k.v) if distinct else -k.v, **mirror)
            else:
                keys[i] = k.replace(v=k.v + half)
        out.append(c.with_keys(keys))
    return out


def euler_filter_clip(clip: Clip, channels: Sequence[str] | None = None,
                      period: float | None = None, flips: bool = False) -> tuple[Clip, list[str]]:
    """Euler-filter a clip's rotation channels: whole-turn jumps removed, optionally gimbal flips.

    Parameters
    ----------
    clip : Clip
        The clip.
    channels : sequence of str, optional
        The channels to filter (default those :func:`is_rotation_channel` recognises).
    period : float, optional
        One turn (default by each channel's unit: 360, or ``2 pi`` for radians).
    flips : bool, default False
        Also undo gimbal flips of joints whose three rotation channels share their key times.

    Returns
    -------
    clip : Clip
        The filtered clip.
    changed : list of str
        The names of the channels that changed.

    Raises
    ------
    ValueError
        For a named channel that is not a keyed scalar channel.

    Notes
    -----

    Every channel loses its whole-turn jumps (:func:`euler_filter_curve`). With ``flips``, each
    joint whose three rotation channels carry a rotation order
    and share their key times (mocap: a key per frame) first has every key written as whichever of
    its two Euler solutions is nearer the previous key (:func:`euler_flip_states`: gimbal flips
    such as (10, 170, 20) -> (190, 10, 200) undone, the rotation unchanged) before that.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Discontinuity (Euler) Filter",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/channels/editing.html
    .. [2] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.fit import euler_filter_clip
    >>> clip = mc.Clip({"Hips.Xrotation": mc.Curve([mc.Key(0, 170.0), mc.Key(1, -170.0)])})
    >>> out, changed = euler_filter_clip(clip)
    >>> changed, [k.v for k in out["Hips.Xrotation"].keys]
    (['Hips.Xrotation'], [170.0, 190.0])
    """
    names = list(channels) if channels else [n for n, ch in clip.channels.items()
                                             if is_rotation_channel(n, ch)]
    chans = dict(clip.channels)
    changed = []
    for n in names:
        if not isinstance(clip.channels[n], Curve):
            raise ValueError(f"channel {n!r} is not a keyed scalar channel; the Euler filter needs keys")
    if flips:
        for a, b, c, order in _euler_triples(clip, names):
            curves = [chans[a], chans[b], chans[c]]
            per = _period(curves[0], period)
            states = euler_flip_states(np.stack([cv.values for cv in curves], axis=1), order, per)
            if states.any():
                for nm, cv in zip((a, b, c), _flip_curves(curves, states, per, order[0] != order[2]), strict=True):
                    chans[nm] = cv
                    changed.append(nm)
    for n in names:
        ch = chans[n]
        new = euler_filter_curve(ch, period)
        if new is not ch:
            chans[n] = new
            if n not in changed:
                changed.append(n)
    return (clip.replace(channels=chans) if changed else clip), changed


# ================================================================================================
# The smooth verb (``motioncurves smooth``): a curve, a clip or samples
# ================================================================================================


@overload
def smooth(data: Clip, *, method: Literal["butterworth", "gaussian", "spline"] = ..., cutoff: float = ...,
           order: int = ..., sigma: float = ..., lam: float | None = ..., fps: None = ..., step: float = ...,
           keys: Literal["resample", "keep"] = ..., blend: float = ..., channels: Sequence[str] | None = ...,
           times: None = ..., keep_steps: bool = ...) -> Clip: ...
@overload
def smooth(data: Curve, *, method: Literal["butterworth", "gaussian", "spline"] = ..., cutoff: float = ...,
           order: int = ..., sigma: float = ..., lam: float | None = ..., fps: float | None = ..., step: float = ...,
           keys: Literal["resample", "keep"] = ..., blend: float = ..., channels: None = ...,
           times: None = ..., keep_steps: bool = ...) -> Curve: ...
@overload
def smooth(data: ArrayLike, *, method: Literal["butterworth", "gaussian", "spline"] = ..., cutoff: float = ...,
           order: int = ..., sigma: float = ..., lam: float | None = ..., fps: float | None = ..., step: float = ...,
           keys: Literal["resample"] = ..., blend: float = ..., channels: None = ...,
           times: ArrayLike | None = ..., keep_steps: bool = ...) -> np.ndarray: ...
def smooth(data: Clip | Curve | ArrayLike, *, method: Literal["butterworth", "gaussian", "spline"] = "butterworth",
           cutoff: float = 6.0, order: int = 2, sigma: float = 2.0, lam: float | None = None,
           fps: float | None = None, step: float = 1.0, keys: Literal["resample", "keep"] = "resample",
           blend: float = 1.0, channels: Sequence[str] | None = None, times: ArrayLike | None = None,
           keep_steps: bool = True) -> Any:
    r"""A low-pass filter on a curve, a clip or samples: the ``motioncurves smooth`` verb.

    Parameters
    ----------
    data : Clip, Curve or array_like
        A clip (its keyed scalar channels, or those of ``channels``), one keyed curve, or
        uniformly sampled values of shape (N,) or (C, N).
    method : {"butterworth", "gaussian", "spline"}, default "butterworth"
        The filter (:func:`smooth_values`).
    cutoff : float, default 6.0
        The Butterworth cut-off, Hz, below the Nyquist frequency of the sampling.
    order : int, default 2
        The Butterworth order.
    sigma : float, default 2.0
        The Gaussian's standard deviation, in samples.
    lam : float, optional
        The smoothing spline's penalty (default: generalised cross-validation).
    fps : float, optional
        The sampling rate of samples, or the frame rate of a single curve (default 24, a clip's
        own); a clip uses its ``fps``.
    step : float, default 1.0
        A curve's or clip's sampling step, in frames (the filter runs at ``fps / step`` Hz).
    keys : {"resample", "keep"}, default "resample"
        ``"resample"`` (Maya's *Smooth Filter (Butterworth)*): the result has a linear key per
        sample; ``"keep"`` (Blender's *Butterworth Smooth* and *Smooth (Gaussian)*): the keys stay
        where they are and only their values move to the filtered curve.
    blend : float, default 1.0
        With ``keys="keep"``: how far each key moves, 0 (not at all) to 1 (onto the filtered
        curve), Blender's *Blend*.
    channels : sequence of str, optional
        A clip's channels to smooth (default every keyed scalar channel).
    times : array_like, optional
        Sample times of array input, for the ``spline`` method (default ``0, 1, ...``).
    keep_steps : bool, default True
        Keep steps sharp: samples are filtered piece by piece between detected steps, and a
        curve's constant (and ``step_next``) segments are kept as they are, each run of the curve
        between them (or a dual-valued key) resampled and filtered on its own, the jump kept as a
        dual-valued key.

    Returns
    -------
    Clip, Curve or numpy.ndarray
        The same kind as ``data`` (an array of the shape of ``values``).

    Raises
    ------
    ValueError
        For an unknown method or ``keys``, a Butterworth cut-off outside (0, Nyquist), an order
        below 1, a ``sigma`` <= 0, a ``step`` <= 0, a ``blend`` outside [0, 1], or a named
        channel that is not a keyed scalar channel.
    TypeError
        For ``fps`` given with a clip (its own rate is used), ``channels`` without a clip,
        ``keys="keep"`` or ``blend`` with samples, or a curve that is not a keyed ``Curve``.

    Notes
    -----
    The curve is sampled every ``step`` frames over its keys, :math:`y_j = c(t_j)`, and the
    samples are filtered (:func:`smooth_values`): the zero-phase Butterworth filter of order
    :math:`n` run forwards and backwards (``scipy.signal.sosfiltfilt``), whose magnitude
    response is

    .. math::

        |H(f)|^2 = \frac{1}{1 + (f / f_c)^{4n}},

    a Gaussian of :math:`\sigma` samples (``scipy.ndimage.gaussian_filter1d``), or a cubic
    smoothing spline. With ``keys="resample"`` the result is the filtered samples' polyline
    (:func:`smooth_clip`; fit it to few keys with :func:`fit`). With ``keys="keep"`` each key
    :math:`i` moves by :math:`\delta_i = b\,(\tilde y(t_i) - y(t_i))`, :math:`\tilde y` and
    :math:`y` the filtered and the unfiltered samples joined by straight lines (at a key on a
    sample, :math:`y(t_i) = c(t_i)`) and :math:`b` the blend; a dual-valued key's two
    values move together, explicit handles are offsets and move with their key, automatic ones
    are recomputed by their modes. This is how Blender's Butterworth and Gaussian smooth
    operators treat an F-curve's keys (they sample the curve, filter, and write the filtered
    value back to each key); Maya's Butterworth filter instead writes a key per sample.

    References
    ----------
    .. [1] Winter, D. A., *Biomechanics and Motor Control of Human Movement*, 4th ed., Wiley,
       2009, chapter 3 (low-pass filtering of motion data, the 6 Hz cut-off).
    .. [2] Blender Python API, ``bpy.ops.graph.butterworth_smooth`` and
       ``bpy.ops.graph.gaussian_smooth``, https://docs.blender.org/api/current/bpy.ops.graph.html
    .. [3] Autodesk Maya help, "Smooth Filter (Butterworth) options" and the ``filterCurve``
       command (cut-off frequency, sampling rate, a key per sample).

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.fit import smooth
    >>> rng = np.random.default_rng(0)
    >>> noisy = mc.Curve([mc.Key(float(t), float(np.sin(t / 8) + rng.normal(0, 0.05)), interp="linear")
    ...                   for t in range(96)])
    >>> clean = np.sin(np.arange(96) / 8)
    >>> kept = smooth(noisy, keys="keep")
    >>> len(kept.keys), bool(np.abs(kept.values - clean).max() < np.abs(noisy.values - clean).max())
    (96, True)
    >>> smooth(np.array([0.0, 1, 0, 1, 0, 1, 0, 1]), method="gaussian", sigma=1.0).round(2)
    array([0.25, 0.45, 0.49, 0.51, 0.49, 0.51, 0.55, 0.75])
    """
    from .clip import Clip

    if keys not in ("resample", "keep"):
        raise ValueError(f"keys must be 'resample' or 'keep', got {keys!r}")
    if not (math.isfinite(blend) and 0.0 <= blend <= 1.0):
        raise ValueError(f"blend must be between 0 and 1, got {blend!r}")
    if not (isinstance(step, (int, float)) and math.isfinite(step) and step > 0):
        raise ValueError(f"step must be > 0 frames, got {step!r}")
    options: dict[str, Any] = {"method": method, "cutoff": cutoff, "order": order, "sigma": sigma, "lam": lam,
                               "keep_steps": keep_steps}
    if isinstance(data, Clip):
        if fps is not None:
            raise TypeError("a clip is sampled at its own fps; fps= is for samples and single curves")
        return _smooth_clip_verb(data, channels, step, keys, blend, options)
    if channels is not None:
        raise TypeError("channels= names a clip's channels")
    if isinstance(data, Curve):
        clip = Clip({"curve": data}, fps=24.0 if fps is None else fps)
        return _smooth_clip_verb(clip, None, step, keys, blend, options).channels["curve"]
    if hasattr(data, "piecewise"):
        raise TypeError(f"smooth works on a keyed Curve, a Clip or samples, got a {type(data).__name__} "
                        "(bake it to keys first: motioncurves.edit.bake)")
    if keys != "resample" or blend != 1.0:
        raise TypeError("keys= and blend= are for curves and clips; samples are filtered as they are")
    return smooth_values(data, fps=fps, times=times, **options)


def _smooth_clip_verb(clip: Clip, channels: Sequence[str] | None, step: float, keys: str, blend: float,
                      options: dict[str, Any]) -> Clip:
    names = list(clip.channels) if channels is None else list(channels)
    for n in names:
        if n not in clip.channels:
            raise ValueError(f"the clip has no channel {n!r}")
        if channels is not None and not isinstance(clip.channels[n], Curve):
            raise ValueError(f"channel {n} is not a keyed scalar channel (it is a "
                             f"{type(clip.channels[n]).__name__}); smooth needs keys")
    names = [n for n in names if isinstance(clip.channels[n], Curve)]
    if not names:
        return clip
    if keys == "resample":
        return smooth_clip(clip, channels=names, step=step, **options)
    grid = frame_grid(clip, step)
    rows = [clip.names.index(n) for n in names]
    sampled = clip.sample(grid)[rows]
    filtered = smooth_values(sampled, fps=clip.fps / step, times=grid, **options)
    chans = dict(clip.channels)
    for n, y, yf in zip(names, sampled, filtered, strict=True):
        c = clip.channels[n]
        kt = c.times
        delta = blend * (np.interp(kt, grid, yf) - np.interp(kt, grid, y))
        if not np.any(delta):
            continue
        chans[n] = c.with_keys([k.replace(v=k.v + float(d), v_in=None if k.v_in is None else k.v_in + float(d))
                                for k, d in zip(c.keys, delta, strict=True)])
    return clip.replace(channels=chans)

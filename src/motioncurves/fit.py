"""Fitting and simplifying: dense samples to a few cubic keys, within a maximum error.

* :func:`fit_clip` / :func:`fit_samples`: dense samples (mocap at 30-240 fps, simulation output, a
  baked channel) to few cubic keys whose curve stays within a maximum absolute error of every
  sample, with keys placed where the motion needs them; steps (a jump between two samples) become
  ``constant`` keys and corners (a slope break at a sample) keys with broken (``free``) tangents;
  every other key is smooth (``aligned`` handles, C1). Constant channels become one exact key.
* :func:`simplify`: remove keys of a keyed curve while it stays within a maximum error of the
  original (or down to a target key count), keeping extrema that stand out from their neighbours
  by more than the tolerance, and the ends of holds (kept with their exact values, and flat when
  they were flat), and steps (constant, step-next and easing segments are kept as they
  are, with their keys).
* :func:`smooth_values` / :func:`smooth_clip`: Gaussian, zero-phase Butterworth or smoothing-spline
  filtering of noisy samples before fitting, piece by piece between detected steps.
* :func:`euler_filter` / :func:`euler_filter_clip`: remove 360-degree (2 pi) jumps between
  neighbouring keys of Euler rotation channels.

The fitting method
------------------
The model is a C1 piecewise cubic Hermite spline (value and slope at every key; C0 at detected
corners): each key is two numbers plus its time, the handles a third of the neighbouring
intervals, so the keys are ordinary ``bezier`` keys that compile to exact polynomial segments.

1. Steps and corners are detected from first and second differences that stand out from both the
   tolerance and the channel's own noise level (its median departure).
2. Least squares on fixed knots is linear: the values and slopes of all knots of all channels are
   solved in one banded system (upper bandwidth 4), assembled from per-segment power moments.
3. Knots are inserted top-down (starting from a coarse grid) into every segment whose largest
   error exceeds the tolerance, more than one where it is far out (cubic error ~ h^4), re-solving
   only the channels still out of tolerance, until every sample is within tolerance.
4. Knots are then removed bottom-up: every fourth knot at once, each removal refitting the values
   and slopes of its two neighbours on the three segments they touch (a 4x4 least-squares problem
   per window, the outer knots fixed, so the rest of the curve is unchanged) and kept only when
   that window stays within tolerance. Only windows that changed are tried again. The curve is
   within tolerance after every step, so the result is guaranteed within tolerance.

Why this and not least-squares B-splines: measured with ``benchmarks/bench_fit.py`` on the 120 fps,
72-channel walk (PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh; 52 channels move) at 0.5% of each channel's
value range. Top-down insertion alone keeps 10.9% of the samples as keys, and the bottom-up pass
brings that to 8.6% (8.5% on the walk repeated to 60 s, fitted in about a second). Least-squares C2
cubic B-splines (:func:`scipy.interpolate.make_lsq_spline`) with the same top-down placement need
20% on the walk, and 29% on the 60 s take, whose loop seams are steps a C2 spline can only follow
with a knot at every sample: a C2 spline has one degree of freedom per knot where a C1 Hermite
key has two, and cannot follow noisy capture within a tight tolerance without dense knots. With
as many uniform knots as the fit has keys, their largest error is 5 to 100 times the tolerance.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from scipy.linalg import solveh_banded

from .analysis import frame_grid, spans_where
from .curve import Curve
from .keys import Key

__all__ = [
    "ChannelFit", "parse_tolerance", "fit_samples", "fit_arrays", "fit_clip", "simplify", "simplify_clip",
    "smooth_values", "smooth_clip", "euler_filter", "euler_filter_curve", "euler_filter_clip",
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
THREADS = min(2, os.cpu_count() or 1)  # channels are fitted in this many groups at once
SMOOTHING_METHODS = ("gaussian", "butterworth", "spline")

Progress = Callable[[float], None]


def parse_tolerance(text: str | float) -> tuple[float, bool]:
    """``"0.5%"`` -> (0.005, True): relative to each channel's value range; ``"0.1"`` -> (0.1, False)."""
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
    return value, rel


@dataclass(frozen=True)
class ChannelFit:
    """What fitting (or simplifying) did to one channel."""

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

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "samples": self.samples, "keys": self.keys, "tolerance": self.tolerance,
                "max_error": self.max_error, "rms_error": self.rms_error, "steps": self.steps,
                "corners": self.corners, "constant": self.constant, "skipped": self.skipped}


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
        return _Samples(self.t[idx], self.y[idx], off, self.tol[chans]), idx


@dataclass
class _State:
    """A C1 cubic Hermite spline per channel (C0 at corners, held over step segments).

    ``fix_v``/``fix_m`` knots keep the value/slope held in ``v``/``mi``/``mo``; ``protect``ed knots
    are never removed."""

    knots: np.ndarray  # global sample indices, sorted; every channel's first and last sample
    corner: np.ndarray  # bool per knot: separate in/out slopes
    step: np.ndarray  # bool per knot: the segment starting here is a step (held value)
    v: np.ndarray
    mi: np.ndarray
    mo: np.ndarray
    fix_v: np.ndarray
    fix_m: np.ndarray
    protect: np.ndarray

    def take(self, sel: np.ndarray) -> _State:
        return _State(*(getattr(self, f)[sel] for f in _STATE_FIELDS))


_STATE_FIELDS = ("knots", "corner", "step", "v", "mi", "mo", "fix_v", "fix_m", "protect")


def _new_state(knots: np.ndarray, corner: np.ndarray | None = None, step: np.ndarray | None = None) -> _State:
    n = len(knots)
    z = np.zeros(n, bool)
    return _State(knots, z.copy() if corner is None else corner, z.copy() if step is None else step,
                  np.zeros(n), np.zeros(n), np.zeros(n), z.copy(), z.copy(), z.copy())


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


def _evaluate(p: _Samples, st: _State, seg: np.ndarray | None = None) -> np.ndarray:
    """The fitted values at every sample."""
    if seg is None:
        seg = _layout(p, st.knots)[2]
    kt = p.t[st.knots]
    r = np.minimum(seg + 1, len(kt) - 1)
    tl = kt[seg]
    h = kt[r] - tl
    h = np.where(h > 0, h, 1.0)
    u = (p.t - tl) / h
    b0, b1, b2, b3 = _hermite(u)
    return st.v[seg] * b0 + (h * st.mo[seg]) * b1 + st.v[r] * b2 + (h * st.mi[r]) * b3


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


def _moments(seg: np.ndarray, u: np.ndarray, y: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Per group: sum of u^q (q = 0..6) and of y u^q (q = 0..3): shapes (n, 7) and (n, 4)."""
    m = np.empty((n, 7))
    yq = np.empty((n, 4))
    m[:, 0] = np.bincount(seg, minlength=n)
    w = u.copy()
    yw = y * u
    yq[:, 0] = np.bincount(seg, weights=y, minlength=n)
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
    for a in range(4):
        np.add.at(rhs, cols[a], hpow[a] * (ymom @ _HB[a]))
        for b in range(a, 4):
            vals.append(hpow[a] * hpow[b] * (mom @ _HP[a, b]))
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
    x = solveh_banded(ab, rhs, check_finite=False)
    v, mi, mo = x[col0], x[c_mi], x[c_mo]
    v = np.where(fv, st.v, v)
    mi = np.where(fm, st.mi, mi)
    mo = np.where(fm, st.mo, mo)
    return _State(knots, corner, st.step, v, mi, mo, fv, fm, st.protect)


def _segment_errors(p: _Samples, st: _State) -> tuple[np.ndarray, np.ndarray]:
    """(|fit - y| per sample, max of it per segment: per knot, 0 for a channel's last knot)."""
    last, seglen, seg = _layout(p, st.knots)
    err = np.abs(_evaluate(p, st, seg) - p.y)
    starts = np.concatenate([[0], np.cumsum(seglen)[:-1]])
    seg_err = np.zeros(len(st.knots))
    inner = np.flatnonzero(~last)
    if len(inner):
        seg_err[inner] = np.maximum.reduceat(err, starts[inner])
    return err, seg_err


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
    out = np.ones(p.n_channels)
    for c in range(p.n_channels):
        tt = p.t[p.off[c]:p.off[c + 1]]
        if len(tt) > 1:
            out[c] = float(np.median(np.diff(tt)))
    return out


def _channel_median(r: np.ndarray, ch: np.ndarray, ok: np.ndarray, C: int) -> np.ndarray:
    """The median of r over each channel's ok entries, broadcast back to the entries."""
    out = np.zeros(C)
    bounds = np.searchsorted(ch, np.arange(C + 1))
    for c in range(C):
        sel = r[bounds[c]:bounds[c + 1]][ok[bounds[c]:bounds[c + 1]]]
        if len(sel):
            out[c] = float(np.median(sel))
    return out[ch]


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
        return q
    pos = np.searchsorted(allowed, q)
    lo = allowed[np.clip(pos - 1, 0, len(allowed) - 1)]
    hi = allowed[np.clip(pos, 0, len(allowed) - 1)]
    lo_ok = (lo > L) & (lo < R)
    hi_ok = (hi > L) & (hi < R)
    pick = np.where(lo_ok & hi_ok, np.where(q - lo <= hi - q, lo, hi),
                    np.where(lo_ok, lo, np.where(hi_ok, hi, -1)))
    return pick


def _fit_insert(p: _Samples, st: _State, slack: np.ndarray, allowed: np.ndarray | None = None,
                max_rounds: int = 200, progress: Progress | None = None) -> _State:
    """Insert knots until every segment is within tolerance, re-solving only the channels that
    still have segments out of tolerance."""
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
        b = np.flatnonzero(bad)
        length = k[np.minimum(b + 1, len(k) - 1)] - k[b]
        ratio = seg_err[b] / np.maximum(p.tol[kc[b]], 1e-300)
        pieces = np.clip(np.ceil(ratio ** SPLIT_EXP), 2, 8).astype(np.int64)
        pieces = np.minimum(pieces, length)
        sel = length >= 2
        new = [_split_points(k, b[sel], pieces[sel], allowed)]
        nb = b[~sel]
        if len(nb):  # a bad segment between consecutive samples: split its neighbours
            cand = np.concatenate([nb - 1, nb + 1])
            cand = cand[(cand >= 0) & (cand < len(k) - 1)]
            cand = cand[kc[cand] == kc[cand + 1]]
            cand = cand[k[cand + 1] - k[cand] >= 2]
            new.append(_split_points(k, cand, np.full(len(cand), 2), allowed))
        add = np.unique(np.concatenate(new))
        add = add[(add >= 0) & ~np.isin(add, k)]
        if not len(add):
            return st
        st2 = _merge(st, add)
        active = np.unique(p.channel_of(add))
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


def _prune_phase(p: _Samples, st: _State, phase: int, slack: np.ndarray,
                 dirty: np.ndarray) -> tuple[_State, int, np.ndarray]:
    """Remove knots (every fourth candidate, by ``phase``) whose removal keeps the curve within
    tolerance after refitting the two neighbouring knots' values and slopes on the window of the
    three segments they touch (the outer knots fixed: the rest of the curve is unchanged).

    Windows of candidates four knots apart share no segment, so all are decided at once; each is
    a 4x4 least-squares problem assembled from power moments of its three parts."""
    k = st.knots
    nk = len(k)
    kc_all = p.channel_of(k)
    last = np.ones(nk, bool)
    last[:-1] = kc_all[1:] != kc_all[:-1]
    first = np.ones(nk, bool)
    first[1:] = last[:-1]
    chan_first = np.maximum.accumulate(np.where(first, np.arange(nk), 0))
    pos = np.arange(nk) - chan_first
    step_end = np.concatenate([[False], st.step[:-1]])
    cand = (~first & ~last & (pos % 4 == phase) & ~st.corner & ~st.step & ~step_end & dirty & ~st.protect
            & ~st.fix_v & ~st.fix_m)
    c = np.flatnonzero(cand)
    if not len(c):
        return st, 0, dirty
    nw = len(c)
    kc = kc_all[c]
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
    mom, ymom = _moments(part, u, yy, 3 * nw)
    # polynomial coefficients of each unknown's column (v1, m1, v2, m2) and of the fixed part
    Q = np.zeros((nw, 3, 4, 4))
    K = np.zeros((nw, 3, 4))
    cor1 = st.corner[i1][:, None]
    cor2 = st.corner[i2][:, None]
    hl, hm, hr = hp[:, 0:1], hp[:, 1:2], hp[:, 2:3]
    Q[:, 0, 0] = _HB[2]
    Q[:, 0, 1] = np.where(cor1, 0.0, hl * _HB[3])
    K[:, 0] = (st.v[ia][:, None] * _HB[0] + (hl * st.mo[ia][:, None]) * _HB[1]
               + np.where(cor1, hl * st.mi[i1][:, None], 0.0) * _HB[3])
    Q[:, 1, 0] = _HB[0]
    Q[:, 1, 1] = hm * _HB[1]
    Q[:, 1, 2] = _HB[2]
    Q[:, 1, 3] = hm * _HB[3]
    Q[:, 2, 2] = _HB[0]
    Q[:, 2, 3] = np.where(cor2, 0.0, hr * _HB[1])
    K[:, 2] = (st.v[ib][:, None] * _HB[2] + (hr * st.mi[ib][:, None]) * _HB[3]
               + np.where(cor2, hr * st.mo[i2][:, None], 0.0) * _HB[1])
    mom = mom.reshape(nw, 3, 7)
    ymom = ymom.reshape(nw, 3, 4)
    hank = mom[:, :, _HANKEL]  # (nw, 3, 4, 4): sums of u^(r+s)
    QW = Q @ hank
    M = (QW @ Q.transpose(0, 1, 3, 2)).sum(axis=1)
    rhs = ((Q @ ymom[..., None]) - (QW @ K[..., None]))[..., 0].sum(axis=1)
    lam = RIDGE * hm[:, 0] ** 2
    M[:, 1, 1] += lam
    M[:, 3, 3] += lam
    rhs[:, 1] += lam * st.mo[i1]
    rhs[:, 3] += lam * st.mi[i2]
    # fixed values/slopes of the two neighbours
    targets = np.stack([st.v[i1], st.mo[i1], st.v[i2], st.mi[i2]], axis=1)
    fixed = np.stack([st.fix_v[i1], st.fix_m[i1], st.fix_v[i2], st.fix_m[i2]], axis=1)
    if fixed.any():
        diag = np.diagonal(M, axis1=1, axis2=2)
        w = np.where(fixed, PENALTY * np.maximum(diag, 1.0), 0.0)
        M += w[:, :, None] * np.eye(4)[None]
        rhs += w * targets
    try:
        x = np.linalg.solve(M, rhs[..., None])[..., 0]
    except np.linalg.LinAlgError:
        return st, 0, dirty
    x = np.where(fixed, targets, x)
    coef = ((x[:, None, None, :] @ Q)[:, :, 0, :] + K).reshape(3 * nw, 4)
    cf = coef[part]
    fit = ((cf[:, 3] * u + cf[:, 2]) * u + cf[:, 1]) * u + cf[:, 0]
    res = np.abs(fit - yy)
    wstart = pstart.reshape(nw, 3)[:, 0]
    wmax = np.maximum.reduceat(res, wstart) if len(res) else np.zeros(nw)
    ok = (wmax <= p.tol[kc] + slack[kc]) & np.all(np.isfinite(x), axis=1)
    dirty = dirty.copy()
    dirty[c[~ok]] = False
    if not ok.any():
        return st, 0, dirty
    acc = c[ok]
    xa = x[ok]
    out = st.take(np.arange(nk))
    j1, j2 = acc - 1, acc + 1
    out.v[j1] = xa[:, 0]
    out.mo[j1] = xa[:, 1]
    out.mi[j1] = np.where(st.corner[j1], st.mi[j1], xa[:, 1])
    out.v[j2] = xa[:, 2]
    out.mi[j2] = xa[:, 3]
    out.mo[j2] = np.where(st.corner[j2], st.mo[j2], xa[:, 3])
    keep = np.ones(nk, bool)
    keep[acc] = False
    for d in range(-3, 4):
        j = acc + d
        dirty[j[(j >= 0) & (j < nk)]] = True
    return out.take(keep), len(acc), dirty[keep]


def _prune(p: _Samples, st: _State, slack: np.ndarray, max_cycles: int = 8,
           progress: Progress | None = None) -> _State:
    dirty = np.ones(len(st.knots), bool)
    for cycle in range(max_cycles):
        for phase in range(4):
            st, _, dirty = _prune_phase(p, st, phase, slack, dirty)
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
    step_s, corner_s, ch = _detect(p)
    if not steps:
        step_s[:] = False
    if not corners:
        corner_s[:] = False
    parts = [p.off[:-1], p.off[1:] - 1]
    js = np.flatnonzero(step_s)
    parts += [js, js + 1, np.flatnonzero(corner_s)]
    if grid > 1:
        local = np.arange(len(p.t)) - p.off[ch]
        parts.append(np.flatnonzero(local % grid == 0))
    knots = np.unique(np.concatenate(parts)).astype(np.int64)
    st = _new_state(knots, corner_s[knots], step_s[knots])
    st.protect = st.corner | st.step | np.isin(knots, js + 1)
    return st


def _keys_from_fit(t: np.ndarray, v: np.ndarray, mi: np.ndarray, mo: np.ndarray, corner: np.ndarray,
                   step: np.ndarray) -> list[Key]:
    """Bezier keys with handles a third of the neighbouring intervals (exact polynomial segments)."""
    n = len(t)
    if n == 1:
        return [Key(float(t[0]), float(v[0]), interp="constant", tangent="flat")]
    h = np.diff(t)
    hin = np.concatenate([[h[0]], h]) / 3.0
    hout = np.concatenate([h, [h[-1]]]) / 3.0
    keys = []
    for i in range(n):
        keys.append(Key(float(t[i]), float(v[i]), interp="constant" if step[i] else "bezier",
                        tangent=("free", "free") if corner[i] else ("aligned", "aligned"),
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


def fit_arrays(times: Any, values: Any, tolerances: Any, *, names: Sequence[str] | None = None,
               templates: Sequence[Any] | None = None, corners: bool = True, steps: bool = True,
               prune: bool = True, progress: Progress | None = None) -> tuple[list[Curve], list[ChannelFit]]:
    """Fit every row of ``values`` (C, N), sampled at ``times`` (N,), within ``tolerances`` (C,)
    absolute errors; returns the curves and what was done. All channels are fitted together."""
    t = np.asarray(times, dtype=float).ravel()
    Y = np.atleast_2d(np.asarray(values, dtype=float))
    C, N = Y.shape
    if len(t) != N:
        raise ValueError(f"times has {len(t)} entries but values have {N} samples per channel")
    if N == 0:
        raise ValueError("nothing to fit: no samples")
    if not np.all(np.isfinite(t)) or (N > 1 and not np.all(np.diff(t) > 0)):
        raise ValueError("sample times must be finite and strictly increasing")
    bad = np.argwhere(~np.isfinite(Y))
    if len(bad):
        c, j = bad[0]
        who = names[c] if names is not None else f"channel {c}"
        raise ValueError(f"{who}: sample {j} (t={t[j]:g}) is {Y[c, j]!r}; samples must be finite")
    tol = np.broadcast_to(np.asarray(tolerances, dtype=float), (C,)).copy()
    if np.any(~np.isfinite(tol) | (tol < 0)):
        raise ValueError("tolerances must be finite and >= 0")
    names = list(names) if names is not None else [f"channel {c}" for c in range(C)]
    templates = list(templates) if templates is not None else [None] * C
    constant = np.ptp(Y, axis=1) == 0 if N > 1 else np.ones(C, bool)
    moving = np.flatnonzero(~constant)
    curves: list[Curve | None] = [None] * C
    stats: list[ChannelFit | None] = [None] * C
    for c in np.flatnonzero(constant):
        curves[c] = Curve([Key(float(t[0]), float(Y[c, 0]), interp="constant", tangent="flat")],
                          **_settings(templates[c]))
        stats[c] = ChannelFit(names[c], N, 1, float(tol[c]), 0.0, 0.0, constant=True)
    if len(moving):
        # two halves of the channels in two threads (numpy releases the GIL in the heavy loops)
        # when there is enough work for it to pay
        groups = [moving]
        if THREADS > 1 and len(moving) >= 8 and len(moving) * N >= 100_000:
            groups = [g for g in np.array_split(moving, THREADS) if len(g)]
        if len(groups) > 1:
            from concurrent.futures import ThreadPoolExecutor

            with ThreadPoolExecutor(len(groups)) as pool:
                futs = [pool.submit(_fit_group, t, Y[g], tol[g], corners, steps, prune,
                                    progress if i == 0 else None) for i, g in enumerate(groups)]
                results = [f.result() for f in futs]
        else:
            results = [_fit_group(t, Y[moving], tol[moving], corners, steps, prune, progress)]
        for g, res in zip(groups, results, strict=True):
            for c, (kk, v, mi, mo, corner, step, e) in zip(g, res, strict=True):
                keys = _keys_from_fit(t[kk], v, mi, mo, corner, step)
                curves[c] = Curve(keys, **_settings(templates[c]))
                stats[c] = ChannelFit(names[c], N, len(keys), float(tol[c]), float(e.max()),
                                      float(np.sqrt(np.mean(e * e))), steps=int(step.sum()),
                                      corners=int(corner.sum()))
    if progress is not None:
        progress(1.0)
    return curves, stats  # type: ignore[return-value]


def _fit_group(t: np.ndarray, Y: np.ndarray, tol: np.ndarray, corners: bool, steps: bool, prune: bool,
               progress: Progress | None) -> list[tuple[np.ndarray, ...]]:
    """Fit channels sharing the sample times ``t``: per channel (knot sample indices, values,
    in slopes, out slopes, corner flags, step flags, |error| per sample)."""
    C, N = Y.shape
    p = _Samples(np.tile(t, C), Y.ravel(), np.arange(C + 1) * N, tol)
    slack = _slack(p)
    st = _initial_state(p, corners=corners, steps=steps, grid=GRID)

    def part(a: float, b: float) -> Progress | None:
        return None if progress is None else (lambda f: progress(a + (b - a) * f))

    st = _fit_insert(p, st, slack, progress=part(0.0, 0.6))
    if prune:
        st = _prune(p, st, slack, progress=part(0.6, 0.9))
    err, _ = _segment_errors(p, st)
    kc = p.channel_of(st.knots)
    bounds = np.searchsorted(kc, np.arange(C + 1))
    out: list[tuple[np.ndarray, ...]] = []
    for i in range(C):
        sl = slice(bounds[i], bounds[i + 1])
        out.append((np.asarray(st.knots[sl] - p.off[i]), st.v[sl], st.mi[sl], st.mo[sl], st.corner[sl],
                    st.step[sl], err[p.off[i]:p.off[i + 1]]))
    return out


def fit_samples(times: Any, values: Any, max_error: float | str, **kw: Any) -> Curve:
    """One channel's samples to a fitted curve; ``max_error`` absolute, or ``"0.5%"`` of the range."""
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


def fit_clip(clip: Any, max_error: float | str, *, channels: Sequence[str] | None = None,
             smooth: dict[str, Any] | None = None, step: float = 1.0, corners: bool = True,
             max_angle: float = DEFAULT_MAX_ANGLE,
             progress: Progress | None = None) -> tuple[Any, list[ChannelFit]]:
    """Fit the clip's scalar channels, sampled every ``step`` frames, within ``max_error``
    (absolute in each channel's units, or ``"0.5%"`` of each channel's value range over the
    samples). Quaternion channels keep the keys slerp needs to stay within ``max_angle`` degrees
    (:func:`simplify_rotation`). ``smooth`` (keywords of :func:`smooth_values`) filters the
    samples first."""
    value, rel = parse_tolerance(max_error)
    names, rotations = _fittable(clip, channels)
    times = frame_grid(clip, step)
    rot_chans, stats = _simplify_rotations(clip, rotations, max_angle)
    if not names:
        return (clip.replace(channels={**clip.channels, **rot_chans}) if rot_chans else clip), stats
    Y = _sample_channels(clip, names, times)
    if smooth:
        Y = smooth_values(Y, fps=clip.fps / step, times=times, **smooth)
    tol = value * np.ptp(Y, axis=1) if rel else np.full(len(names), value)
    curves, st = fit_arrays(times, Y, tol, names=names, templates=[clip.channels[n] for n in names],
                            corners=corners, progress=progress)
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
    keys = curve.keys
    n = len(keys)
    v = np.array([k.v for k in keys])
    fit_seg = np.array([k.interp in _FITTABLE for k in keys[:-1]], bool)
    dual = np.array([k.v_in is not None for k in keys], bool)
    runs: list[tuple[int, int]] = []
    i = 0
    while i < n - 1:
        if not fit_seg[i]:
            i += 1
            continue
        j = i
        while j < n - 1 and fit_seg[j] and (j == i or not dual[j]):
            j += 1
        runs.append((i, j))
        i = j
    fixed = np.zeros(n, bool)
    flat = np.zeros(n, bool)
    for a, b in runs:
        fixed[a] = fixed[b] = True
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
    """Per run: sample times, values of the original curve, and the key sample positions."""
    c = plan.curve
    t = c.times
    out_t, out_y, out_k = [], [], []
    for a, b in plan.runs:
        s = np.arange(per_segment) / per_segment
        tt = (t[a:b, None] + np.diff(t[a:b + 1])[:, None] * s[None, :]).ravel()
        tt = np.concatenate([tt, [t[b]]])
        yy = np.asarray(c(tt), dtype=float)
        yy[-1] = c.keys[b].value_in
        out_t.append(tt)
        out_y.append(yy)
        out_k.append(np.arange(b - a + 1) * per_segment)
    return out_t, out_y, out_k


def _simplify_plans(plans: list[_Plan], tols: Sequence[float | None], n_keys: Sequence[int | None],
                    per_segment: int) -> list[tuple[Curve, float]]:
    """Simplify each plan's curve; returns (curve, max error on the check grid) per plan."""
    results: list[tuple[Curve, float] | None] = [None] * len(plans)
    todo = [i for i, pl in enumerate(plans) if pl.runs and len(pl.curve.keys) > 2]
    for i, pl in enumerate(plans):
        if i not in todo:
            results[i] = (pl.curve, 0.0)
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
        results[i] = (plans[i].curve, 0.0)
    return results  # type: ignore[return-value]


def _simplify_group(plans: list[_Plan], tols: list[float | None], n_keys: list[int | None],
                    sps: int) -> list[tuple[Curve, float, bool]]:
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
            flat_all.append(kk[pl.flat[idx]] + off)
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
            st = _fit_insert(p, st, slack, allowed=allowed)
            new_frozen = _unfittable(p, st, slack, allowed, frozen)
            if not len(new_frozen):
                break
            frozen = np.union1d(frozen, new_frozen)
            st = _freeze_segments(p, st, frozen, plans)
        st = _prune(p, st, slack)
    # check on the samples and the midpoints between them, against the original curves
    kc = p.channel_of(st.knots)
    out: list[tuple[Curve, float, bool]] = []
    run_i = 0
    for pi, pl in enumerate(plans):
        fits: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
        frozen_times: list[tuple[float, float]] = []
        worst = 0.0
        ok = True
        for _a, b in pl.runs:
            c = run_i
            run_i += 1
            sel = kc == c
            tt = p.t[p.off[c]:p.off[c + 1]]
            tk = tt[st.knots[sel] - p.off[c]]
            fits.append((tk, st.v[sel], st.mi[sel], st.mo[sel]))
            fz = frozen[(frozen >= p.off[c]) & (frozen < p.off[c + 1])] - p.off[c]
            spans = [(tt[i], tt[i + sps]) for i in fz]
            frozen_times.extend(spans)
            e = _max_deviation(pl.curve, b, tt, tk, st.v[sel], st.mi[sel], st.mo[sel], spans, tols[pi])
            worst = max(worst, e)
            tol = tols[pi]
            if tol is not None and e > tol + slack[c]:
                ok = False
        out.append((_rebuild(pl, fits, frozen_times), worst, ok))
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


def _max_deviation(curve: Curve, last_key: int, tt: np.ndarray, tk: np.ndarray, v: np.ndarray,
                   mi: np.ndarray, mo: np.ndarray, skip: Sequence[tuple[float, float]] = (),
                   tol: float | None = None) -> float:
    """The largest |fit - curve| over a run: on four points per sample interval, then (when that
    comes within half the tolerance) refined around the largest ones by golden-section search (the
    deviation is smooth between knots, which the grid includes)."""
    sub = (tt[:-1, None] + np.diff(tt)[:, None] * (np.arange(4) / 4.0)[None, :]).ravel()
    grid = np.concatenate([sub, tt[-1:]])

    def dev(x: np.ndarray) -> np.ndarray:
        ref = np.asarray(curve(x), dtype=float)
        ref = np.where(x >= tt[-1], curve.keys[last_key].value_in, ref)
        d = np.abs(_hermite_eval(tk, v, mi, mo, x) - ref)
        for a, b in skip:  # segments kept as they were
            d = np.where((x > a) & (x < b), 0.0, d)
        return d

    e = dev(grid)
    worst = float(e.max())
    if len(grid) < 3 or (tol is not None and worst < 0.5 * tol):
        return worst
    # refine the eight largest local maxima inside their neighbouring intervals
    interior = np.flatnonzero((e[1:-1] >= e[:-2]) & (e[1:-1] >= e[2:])) + 1
    top = interior[np.argsort(-e[interior])[:8]]
    if not len(top):
        return worst
    a, b = grid[top - 1], grid[top + 1]
    g = (np.sqrt(5.0) - 1) / 2
    for _ in range(24):
        c1 = b - g * (b - a)
        c2 = a + g * (b - a)
        both = dev(np.concatenate([c1, c2]))
        f1, f2 = both[:len(c1)], both[len(c1):]
        left = f1 >= f2
        b = np.where(left, c2, b)
        a = np.where(left, a, c1)
        worst = max(worst, float(f1.max()), float(f2.max()))
    return worst


def _outside_keys(pl: _Plan) -> int:
    """Keys of a plan's curve that are in no run (kept as they are)."""
    inside = np.zeros(len(pl.curve.keys), bool)
    for a, b in pl.runs:
        inside[a:b + 1] = True
    return int((~inside).sum())


def _hermite_eval(tk: np.ndarray, v: np.ndarray, mi: np.ndarray, mo: np.ndarray, t: np.ndarray) -> np.ndarray:
    s = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, len(tk) - 2)
    h = tk[s + 1] - tk[s]
    u = (t - tk[s]) / h
    b0, b1, b2, b3 = _hermite(u)
    return v[s] * b0 + h * mo[s] * b1 + v[s + 1] * b2 + h * mi[s + 1] * b3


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


def simplify(curve: Curve, max_error: float | None = None, *, n_keys: int | None = None,
             samples_per_segment: int = 24) -> Curve:
    """Remove keys while the curve stays within ``max_error`` (absolute) of the original, or down to
    ``n_keys`` keys (the worst segments get keys first; the error is then whatever it is).

    The kept keys are a subset of the original keys (their times unchanged). Runs of ``bezier``
    and ``linear`` segments are refitted as smooth (C1, ``aligned``) bezier segments; extrema of the
    key values that differ from both neighbours by more than ``max_error`` (1% of the range with
    ``n_keys``) and the ends of holds are kept with their exact values (and flat tangents if they
    were flat); ``constant``,
    ``step_next`` and easing segments are kept with their keys, and so are dual-valued keys.
    The error is checked on ``samples_per_segment`` samples per original segment and the midpoints
    between them; where that is not met with twice and four times as many samples the original
    curve is returned.
    """
    if (max_error is None) == (n_keys is None):
        raise ValueError("give exactly one of max_error and n_keys")
    if max_error is not None and (not math.isfinite(max_error) or max_error < 0):
        raise ValueError(f"max_error must be a finite number >= 0, got {max_error!r}")
    if n_keys is not None and (int(n_keys) != n_keys or n_keys < 1):
        raise ValueError(f"n_keys must be an integer >= 1, got {n_keys!r}")
    prom = max_error if max_error is not None else 0.01 * float(np.ptp(curve.values))
    (cv, _), = _simplify_plans([_plan(curve, prom)], [max_error], [n_keys], samples_per_segment)
    return drop_redundant_holds(cv)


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


def simplify_clip(clip: Any, max_error: float | str | None = None, *, n_keys: int | None = None,
                  channels: Sequence[str] | None = None, max_angle: float = DEFAULT_MAX_ANGLE,
                  progress: Progress | None = None) -> tuple[Any, list[ChannelFit]]:
    """:func:`simplify` every keyed channel (``max_error`` may be ``"0.5%"`` of each channel's range)
    and :func:`simplify_rotation` every quaternion channel (within ``max_angle`` degrees)."""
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
            lo, hi = clip.channels[n].piecewise.value_range() if rel else (0.0, 0.0)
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
    for n, pl, tol, (cv, err) in zip(names, plans, tols, res, strict=True):
        cv = drop_redundant_holds(cv)
        chans[n] = cv
        stats.append(ChannelFit(n, len(pl.curve.keys), len(cv.keys), float(tol or 0.0), err, float("nan")))
    if progress is not None:
        progress(1.0)
    return clip.replace(channels=chans), stats


# ================================================================================================
# Rotation channels: keep the keys slerp needs
# ================================================================================================

def simplify_rotation(curve: Any, max_angle: float = DEFAULT_MAX_ANGLE) -> tuple[Any, float]:
    """A quaternion channel with the keys slerp can do without: within ``max_angle`` degrees of
    every original key (Douglas-Peucker on the runs of ``linear`` keys: a run keeps its end keys
    and, recursively, the key farthest from the slerp between the kept ones while that is above
    the tolerance). ``constant`` segments and ``cubic`` keys are kept as they are. Returns the
    channel and the largest angle (degrees) between an original key and the simplified channel.
    """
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
    worst = 0.0
    for i, last in spans_where(t[:-1], lin):  # one pass per run of linear segments: keys i..j
        j = last + 1
        keep[i + 1:j] = False
        stack = [(i, j)]
        while stack:  # one step per kept key: the split is vectorised over the span
            a, b = stack.pop()
            if b - a < 2:
                continue
            u = (t[a + 1:b] - t[a]) / (t[b] - t[a])
            err = np.degrees(rotation_angle(slerp(q[a], q[b], u), q[a + 1:b]))
            m = int(np.argmax(err))
            if err[m] > max_angle:
                keep[a + 1 + m] = True
                stack.extend(((a, a + 1 + m), (a + 1 + m, b)))
            else:
                worst = max(worst, float(err[m]))
    if keep.all():
        return curve, 0.0
    return replace(curve, keys=tuple(k for k, kp in zip(keys, keep, strict=True) if kp)), worst


def _simplify_rotations(clip: Any, names: Sequence[str], max_angle: float) -> tuple[dict[str, Any], list[ChannelFit]]:
    chans: dict[str, Any] = {}
    stats: list[ChannelFit] = []
    for n in names:
        ch = clip.channels[n]
        if any(k.interp == "cubic" for k in ch.keys):
            stats.append(ChannelFit(n, len(ch.keys), len(ch.keys), max_angle, 0.0, float("nan"),
                                    skipped="cubic rotation keys are kept as they are"))
            continue
        new, err = simplify_rotation(ch, max_angle)
        chans[n] = new
        stats.append(ChannelFit(n, len(ch.keys), len(new.keys), max_angle, err, float("nan")))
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


def smooth_values(values: Any, *, method: str = "butterworth", fps: float | None = None, times: Any = None,
                  cutoff: float = 6.0, order: int = 2, sigma: float = 2.0, lam: float | None = None,
                  keep_steps: bool = True) -> np.ndarray:
    """Smooth uniformly sampled values (one channel (N,) or many (C, N)).

    * ``gaussian``: a Gaussian filter of ``sigma`` samples (:func:`scipy.ndimage.gaussian_filter1d`,
      the ends held);
    * ``butterworth``: a zero-phase low-pass Butterworth filter of ``order`` at ``cutoff`` Hz
      (:func:`scipy.signal.sosfiltfilt`; ``fps`` is the sampling rate; 6 Hz is the usual choice
      for human motion capture);
    * ``spline``: a cubic smoothing spline (:func:`scipy.interpolate.make_smoothing_spline`,
      ``lam`` chosen by generalised cross-validation when not given) at ``times``.

    With ``keep_steps`` each channel is filtered piece by piece between detected steps (a jump of
    5% of its range standing far out of its noise), so steps stay sharp.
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
        from scipy.ndimage import gaussian_filter1d

        return np.asarray(gaussian_filter1d(y, sigma, mode="nearest"))
    if method == "butterworth":
        from scipy.signal import butter, sosfiltfilt

        sos = butter(order, cutoff, fs=fps, output="sos")
        padlen = min(3 * (2 * len(sos) + 1), n - 1)
        if n <= 2 * len(sos) + 1:
            return y
        return np.asarray(sosfiltfilt(sos, y, padlen=padlen))
    from scipy.interpolate import make_smoothing_spline

    if n < 5:
        return y
    spl = make_smoothing_spline(t, y, lam=lam)
    return np.asarray(spl(t))


def smooth_clip(clip: Any, *, channels: Sequence[str] | None = None, step: float = 1.0,
                **options: Any) -> Any:
    """The clip with its scalar channels sampled every ``step`` frames, smoothed
    (:func:`smooth_values` options) and stored as linear keys at the samples."""
    names, _ = _fittable(clip, channels)
    if not names:
        return clip
    times = frame_grid(clip, step)
    rows = [clip.names.index(n) for n in names]
    Y = smooth_values(clip.sample(times)[rows], fps=clip.fps / step, times=times, **options)
    chans = dict(clip.channels)
    for n, y in zip(names, Y, strict=True):
        keys = [Key(float(a), float(b), interp="linear", tangent="vector")
                for a, b in zip(times, y, strict=True)]
        chans[n] = Curve(keys, **_settings(clip.channels[n]))
    return clip.replace(channels=chans)


# ================================================================================================
# Euler filter
# ================================================================================================

_ROT_NAME = re.compile(r"(?:^|[._:\s])(?:[xyz]\s*rot(?:ation)?|rot(?:ation|ate)?\s*[._]?\s*[xyz]|r[xyz])$",
                       re.I)
_DEG_UNITS = ("deg", "degree", "degrees", "°")
_RAD_UNITS = ("rad", "radian", "radians")


def is_rotation_channel(name: str, channel: Any) -> bool:
    """Whether a channel holds an Euler angle: a ``rotation_order``, an angle unit, or a name such as
    ``Hips.Xrotation``, ``cube.rotation.x``, ``rotateY`` or ``rz``."""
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


def euler_filter(values: Any, period: float = 360.0) -> np.ndarray:
    """Values with whole turns removed between neighbours: each value moves by a multiple of
    ``period`` to within half a turn of the previous one (along the last axis)."""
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
    """The curve with each key (and its ``v_in``) moved by whole turns so that neighbouring keys
    are within half a turn; handles are offsets, so segments keep their shape."""
    per = _period(curve, period)
    seq = []
    for k in curve.keys:
        if k.v_in is not None:
            seq.append(k.v_in)
        seq.append(k.v)
    new = euler_filter(np.array(seq), per)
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
    return curve.with_keys(out) if changed else curve


def _wrapped(d: np.ndarray, period: float) -> np.ndarray:
    """Differences folded into [-period/2, period/2)."""
    return (d + period / 2) % period - period / 2


def euler_flip_states(angles: Any, order: str, period: float = 360.0) -> np.ndarray:
    """For rows of Euler triples (angles about ``order[0]``, ``order[1]``, ``order[2]``, composed in
    that order), whether each row is best written as its other solution: for three distinct axes
    (a, b, c) -> (a + half, half - b, c + half), for a repeated first axis (a, b, c) -> (a + half,
    -b, c + half), half a turn being ``period / 2``; both give the same rotation matrix.

    Greedy, as animators' Euler filters are: each row takes the solution nearer (summed
    whole-turn-folded distance) to the previous row as written; the first row stays. Vectorised: the
    choice at row i, given the previous state, is one of keep / switch / force 0 / force 1, and
    the states follow from those by a parity count since the last forced row.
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


def euler_filter_clip(clip: Any, channels: Sequence[str] | None = None,
                      period: float | None = None, flips: bool = False) -> tuple[Any, list[str]]:
    """Euler-filter the rotation channels (``channels``, default those :func:`is_rotation_channel`
    recognises); returns the clip and the names of the channels that changed.

    Every channel loses its whole-turn jumps (:func:`euler_filter_curve`). With ``flips``, each
    joint whose three rotation channels carry a rotation order
    and share their key times (mocap: a key per frame) first has every key written as whichever of
    its two Euler solutions is nearer the previous key (:func:`euler_flip_states`: gimbal flips
    such as (10, 170, 20) -> (190, 10, 200) undone, the rotation unchanged) before that.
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

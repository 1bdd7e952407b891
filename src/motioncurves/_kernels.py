"""Compiled evaluation kernels (numba), used by :func:`motioncurves.piecewise.evaluate`.

The numpy code in :mod:`motioncurves.piecewise` is the reference and the specification: these
kernels implement the semantics of ``piecewise._evaluate_pairs`` (every extrapolation mode with
counts and beyond rules, ``EXTEND``, knot values, the post rule's value at the exact last key,
NaN in -> NaN out, derivatives of any order for polynomial segments and up to the third for
Bezier segments) and agree with it to 1e-12 (tests/test_kernels.py). ``evaluate_into`` returns
False when it does not apply, and the caller takes the numpy path.

How the work is done (docs/performance.md has the measurements):

* one call evaluates every channel of a packed table. Work of more than :data:`PARALLEL_WORK`
  samples is split into tasks (channel blocks, or time blocks for few channels) that the calling
  thread and pool threads take in turn, each running the same nogil kernel; the caller waits
  only for tasks that were started, and if a started one kept it waiting (the machine busy
  elsewhere) the next calls run on the calling thread alone for a while;
* times are taken in blocks of :data:`TIME_BLOCK`. A block that 33 spread order checks do not
  find unsorted is presumed sorted: its first channel is evaluated segment by segment checking
  every pair of times in the same loops (one read of the times), and evaluated again as unsorted
  if a pair is out of order (or a time NaN); the other channels then take the order found. Sorted
  times are evaluated segment by segment: the end of the run of samples in the current segment
  is found by arithmetic as if the times were uniform (frames), corrected against the times,
  and the run goes through a branch-free loop that LLVM vectorises (Horner with the segment's
  coefficients, already scaled for the derivative). Constant and linear end rules are filled
  the same way; cycles and ``EXTEND`` go sample by sample, with the previous segment as a hint;
* unsorted times: a per-channel bucket table (2n equal buckets over the keyed range, each
  knowing the segments it meets) finds a sample's segment in O(1) for any spacing. A block of at
  least :data:`_GROUP_MIN` unsorted times (and two per segment) of a channel that is not mostly
  plain polynomial segments (those take one comparison and a Horner each) is grouped by segment
  (:func:`_grouped`): a counting sort by segment, O(m + n), then per segment one branch-free loop
  over its samples with the segment's constants in registers, which LLVM vectorises (random
  times otherwise leave it only gathers, which it does not vectorise here), then a scatter back.
  Large blocks of a channel of (mostly) plain polynomial segments instead go through
  :func:`_rows_lookup`: the channel's segments as rows (breakpoints and coefficients side by
  side) and a table of a power of two >= 4n buckets, each naming the segment at its left edge,
  built per call (:func:`_rows_build`); a sample costs one multiply, a table read, one compare
  for the step forward and a Horner, without a branch, and is accepted only inside the segment
  found (else the sample-by-sample path). Smaller blocks go sample by sample
  (:func:`_random_run`, :func:`_bez_random`). A weighted
  Bezier segment's parameter starts from its node row, 17 nodes of u(s) made once per table by
  the first call with unsorted times (found so by spread probes, :func:`_nodes`;
  :func:`_build_nodes`): sample by sample the Hermite guess
  between the two nodes about s; grouped, that of the quarter of the segment holding s, picked
  without a branch, then the steps of the sorted path's short runs (:func:`_bez_coarse`);
* a weighted Bezier run solves x(u) = s (s the normalised time) per sample without branches.
  Where the cubic Hermite guess of u(s) over the whole segment (from u' = 1 / x' at its ends, no
  solve) is good (:func:`_direct_guess`), one loop over the run: that guess, 2 to 7 Newton steps
  (as many as a trial at 16 points needs, :func:`_direct_steps`; fused multiply-adds) and the
  acceptance test below (:func:`_bez_direct4`), values in the same loop. Elsewhere (uneven handles): a
  few nodes u(k/K) per segment (K = 1..16 by run length), a cubic Hermite guess between them,
  a Newton step and chord steps (one division per sample), vectorised; a sample whose last step
  is above :data:`_NEWTON_ACCEPT` is re-solved by the reference's own safeguarded iteration, as
  are all samples of a segment whose x'(u) comes near 0 (near-vertical handles, where any other
  solver would differ from the reference by more than 1e-12) and of short runs;
* easing segments are evaluated sample by sample with the formulas of :mod:`motioncurves.easing`
  written out for one sample (Penner's families as Blender defines them, derivatives to the third);
* a one-channel table also gets a scalar kernel (``scalar_evaluator``) on one packed array, so
  that ``curve(3.5)`` costs one compiled call;
* :mod:`motioncurves.tridiagonal`'s batch of Thomas solves is compiled, cached and loaded with
  these kernels, under the same policy (:func:`serves`): a large solve never waits for a compile.

numba is imported lazily: ``import motioncurves`` and the CLI on small files never import it.
With ``evaluate(..., fast=None)`` a call never waits for a compile: once a call has
:data:`LOAD_WORK` samples or the numpy path has taken :data:`LOAD_SECONDS`, the kernels start
loading in the background (:func:`start`: from numba's cache, or compiled into it by a child
process, or compiled in memory where no cache location is usable) and calls take the numpy
path until they are ready; ``fast=True`` and :func:`load` load them now and wait
(``motioncurves warmup`` does so ahead of time). The policy is in docs/performance.md.
Each entry point is compiled for one signature only and then closed to compiling
(``disable_compile``): an argument of another type (a writeable array where the signature says
read-only) is converted to it, never compiled anew inside a user's call.
``MOTIONCURVES_KERNELS=0`` disables the kernels; ``MOTIONCURVES_THREADS=N`` sets the number of
threads (default: the CPUs this process may use).
"""

from __future__ import annotations

import functools
import logging
import math
import os
import threading
import time
from typing import Any

import numpy as np

# Engine codes, repeated here as compile-time constants of the kernels (checked against the
# engine's own at load time: the compile cache must not outlive a change of them).
_POLY, _BEZIER, _EASING = 0, 1, 2
_CONSTANT, _LINEAR, _CYCLE, _CYCLE_OFFSET, _OSCILLATE, _EXTEND = 0, 1, 2, 3, 4, 5
_SEAM_NEAR, _SEAM_FAR, _SEAM_START = 0, 1, 2
_FAR_SNAP = 1e-12  # motioncurves.extrapolation.FAR_SNAP

# Per-channel parameter rows ("ext", float64 (C, _NEXT)).
_T0, _T1 = 0, 1
_PRE_MODE, _POST_MODE, _PRE_VALUE, _POST_VALUE, _PRE_SLOPE, _POST_SLOPE = 2, 3, 4, 5, 6, 7
_PRE_COUNT, _POST_COUNT, _PRE_BEYOND, _POST_BEYOND, _DELTA, _INV_W, _FLAGS = 8, 9, 10, 11, 12, 13, 14
_PRE_DELTA, _PRE_SEAM, _POST_SEAM, _BFLAGS = 15, 16, 17, 18
_NEXT = 19

#: With ``fast=None`` the kernels start loading in the background (numba imported, the compiled
#: code loaded from its cache: ~0.3-0.8 s, or compiled) once the process has spent this long in
#: the numpy path...
LOAD_SECONDS = 0.1
#: ... or for a call of this many samples (channels x times; numpy: ~25 ms or more).
LOAD_WORK = 1 << 18
#: A call of this many samples (numpy: ~0.4 s or more) waits for kernels that load from the cache.
WAIT_WORK = 1 << 22
#: The same two thresholds for the other modules' compiled loops (:func:`serves`), as the numpy
#: path's estimated time in seconds: about what LOAD_WORK samples take in numpy, and a call long
#: enough that waiting for the load from the cache (importing numba and probing the cache: 0.5-1 s,
#: 2-3 s on a busy machine) is worth it.
LOAD_CALL_SECONDS, WAIT_SECONDS = 0.025, 2.0
#: Below this many samples a call runs on the calling thread only (handing work to another
#: thread costs ~20-50 us).
PARALLEL_WORK = 1 << 16
#: Times are taken in blocks of this many; each block's order is found once, for all channels.
TIME_BLOCK = 1 << 16
#: A vectorised Bezier sample whose last (chord) step is larger than this is re-solved by the
#: reference iteration (after it the error is ~ step * C * e0, below 1e-15 for the segments that
#: take this path, x'(u) / h >= _WELL_CONDITIONED).
_NEWTON_ACCEPT = 1e-11
#: Bezier segments whose x'(u) / (x3 - x0) falls below this somewhere use the reference's solver.
_WELL_CONDITIONED = 0.05
#: Sorted runs in a Bezier segment take a direct solver (:func:`_bez_direct4` and its siblings: a
#: guess over the whole segment, then a fixed number of Newton steps) where that guess is good: its
#: largest residual |s(u(v)) - v| at 16 points (:func:`_direct_guess`) at most _DIRECT_GUESS times
#: the least normalised x'(u) q (about that error in u). How many steps (2 to _DIRECT_MAX) the
#: segment takes is found by a trial (:func:`_direct_steps`): at the same 16 points, the steps after
#: which the next is at most _DIRECT_TRIAL. Measured over 20,000 random handle pairs (a, b uniform
#: in [0, 1]) at 1,001 times each, with the solver as it is (fused multiply-adds, no clipping
#: between the steps): no sample of a segment that takes this path then needs the reference's
#: solver; 4.40 steps on average (the earlier fixed classes by the residual alone: 4.77), 3.44 on
#: the benchmark's segments (4.33). The others (steeper or more uneven handles, or a trial that
#: needs more steps) keep the node table of :func:`_bez_run`.
_DIRECT_GUESS = 1.0
_DIRECT_TRIAL = 1e-13
_DIRECT_MAX = 7
_NAN = math.nan
#: Unsorted blocks of at least this many times, and of at least _GROUP_PER_SEGMENT times per
#: segment of the channel, are grouped by segment (:func:`_grouped`), in pieces of _GROUP_BLOCK
#: (their scratch, 24 bytes a time, stays in a core's L2), unless most of the channel's buckets
#: take the one-comparison polynomial path; smaller ones go sample by sample.
_GROUP_MIN = 2048
_GROUP_PER_SEGMENT = 2
_GROUP_BLOCK = 1 << 15
#: Unsorted blocks of at least _ROWS_MIN times, and _ROWS_PER_SEGMENT per segment, of a channel of
#: (mostly) polynomial segments go through :func:`_rows_lookup`: per call the channel's segments as
#: rows (breakpoints and coefficients side by side) and a table of a power of two >=
#: _ROWS_BUCKETS x n buckets, finer than the 2 n of the bucket table, so that a bucket rarely holds
#: two breakpoints (those samples leave the loop).
_ROWS_MIN = 2048
_ROWS_PER_SEGMENT = 2
_ROWS_BUCKETS = 4
#: Bezier node rows (random times, see _bez_random): x0, h, c1, c2, c3, then u at s = q / _KB and
#: the Hermite slopes (1 / _KB) / x'(u) there, q = 0.._KB.
_KB = 16
_BU = 5
#: The node rows are made by the first call in whose times one of this many neighbouring pairs,
#: spread evenly over them, is out of order (:func:`_nodes`).
_NODE_PROBES = 1024
_BM = _BU + _KB + 1
_BW = _BM + _KB + 1


# ------------------------------------------------------------------------------------------------
# kernel code (plain Python until load() compiles it with numba)
# ------------------------------------------------------------------------------------------------


def _find(breaks, b0, n, x, hint, bstart, bo, t0, inv_w):  # type: ignore[no-untyped-def]
    """Local segment j in [0, n) with breaks[b0+j] <= x < breaks[b0+j+1] (clipped to the ends).

    Tries the hint (the previous sample's segment) and its successor first, then the channel's
    bucket table: bucket k of 2n equal buckets over [t0, t1] meets the segments
    bstart[bo+k] .. bstart[bo+k+1] (usually one or two), searched by bisection; the result is
    corrected against the breakpoints themselves, so rounding in the bucket index is harmless.
    """
    if hint >= 0:
        if breaks[b0 + hint] <= x:
            if x < breaks[b0 + hint + 1]:
                return hint
            if hint + 2 <= n and x < breaks[b0 + hint + 2]:
                return hint + 1
    nb = 2 * n
    qb = (x - t0) * inv_w
    if not qb >= 0.0:
        qb = 0.0
    if qb > nb - 1:
        qb = nb - 1.0
    kb = int(qb)
    lo = int(bstart[bo + kb])
    hi = int(bstart[bo + kb + 1])
    while lo < hi:
        mid = (lo + hi + 1) >> 1
        if breaks[b0 + mid] <= x:
            lo = mid
        else:
            hi = mid - 1
    while lo > 0 and x < breaks[b0 + lo]:
        lo -= 1
    while lo < n - 1 and x >= breaks[b0 + lo + 1]:
        lo += 1
    return lo


def _build_buckets(breaks, seg_offsets, boffs, bstart):  # type: ignore[no-untyped-def]
    """bstart[boffs[c] + k] = the segment of channel c holding t0 + k (t1 - t0) / (2 n), k <= 2n."""
    nc = seg_offsets.shape[0] - 1
    for c in range(nc):
        s0 = seg_offsets[c]
        n = seg_offsets[c + 1] - s0
        b0 = s0 + c
        t0 = breaks[b0]
        t1 = breaks[b0 + n]
        nb = 2 * n
        w = (t1 - t0) / nb
        bo = boffs[c]
        j = 0
        for k in range(nb + 1):
            edge = t0 + k * w
            while j < n - 1 and breaks[b0 + j + 1] <= edge:
                j += 1
            bstart[bo + k] = j
        bstart[bo + nb] = n - 1


def _first_ge(t, lo, hi, v):  # type: ignore[no-untyped-def]
    """First index in [lo, hi) with t[i] >= v (t sorted), hi if none."""
    while lo < hi:
        mid = (lo + hi) >> 1
        if t[mid] < v:
            lo = mid + 1
        else:
            hi = mid
    return lo


def _first_ge_u(t, lo, hi, v, ta, ia, inv_dt):  # type: ignore[no-untyped-def]
    """``_first_ge`` guessing the index as if t were uniform, t[i] ~ ta + (i - ia) / inv_dt, then
    walking a few steps from the guess, then bisecting what is left: exact for any sorted t, and
    O(1) for (near) uniform times such as frames."""
    g = (v - ta) * inv_dt + ia
    if not g > lo:
        k = lo
    elif g >= hi:
        k = hi
    else:
        k = int(np.ceil(g))
        k = hi if k > hi else k
    for _ in range(4):
        if k > lo and t[k - 1] >= v:
            k -= 1
        elif k < hi and t[k] < v:
            k += 1
        else:
            return k
    if k > lo and t[k - 1] >= v:
        return _first_ge(t, lo, k - 1, v)
    if k < hi and t[k] < v:
        return _first_ge(t, k + 1, hi, v)
    return k


def _probe_unsorted(t, i0, i1):  # type: ignore[no-untyped-def]
    """True when one of 33 order checks spread over t[i0:i1] (the first pair, the last, and 31
    evenly between) fails, or t[i0:i1] is one NaN: the block is then certainly not sorted (random
    times fail here almost surely). False says nothing for sure: the sorted path checks every pair
    as it goes (:func:`_order_bad` and the polynomial loop of :func:`_item`)."""
    m = i1 - i0
    if m < 2:
        return m == 1 and not t[i0] == t[i0]
    for q in range(33):
        k = i0 + 1 + (q * (m - 2)) // 32
        if not t[k] >= t[k - 1]:
            return True
    return False


def _order_bad(t, a, b, i0):  # type: ignore[no-untyped-def]
    """The order violations of t[a:b] in its block t[i0:...]: pairs (t[k - 1], t[k]) with
    max(a, i0 + 1) <= k < b where t[k] >= t[k - 1] fails, plus one if a = i0 and t[i0] is NaN.
    0 for each piece of a block (pieces meeting end to end) means the block is non-decreasing and
    free of NaN. A branch-free loop (vectorised) after the first pair."""
    if b <= a:
        return 0
    bad = 0
    if a > i0:
        bad += 0 if t[a] >= t[a - 1] else 1
    else:
        bad += 0 if t[a] == t[a] else 1
    if b - a > 1:
        x = t[a + 1:b]
        y = t[a:b - 1]
        for k in range(np.uint64(x.shape[0])):
            bad += 0 if x[k] >= y[k] else 1
    return bad


def _fall_weights(pw, d):  # type: ignore[no-untyped-def]
    """fw[j] = j! / (j - d)! for d <= j < pw (the factors of the d-th derivative's Horner)."""
    fw = np.zeros(max(pw, 1))
    for j in range(d, pw):
        f = 1.0
        for i in range(d):
            f *= j - i
        fw[j] = f
    return fw


def _newton_ref(s, c1, c2, c3, u):  # type: ignore[no-untyped-def]
    """The reference's safeguarded Newton iteration for x(u) = s (normalised), from u."""
    lo = 0.0
    hi = 1.0
    c3x3 = 3 * c3
    c2x2 = 2 * c2
    for _ in range(100):
        f = ((c3 * u + c2) * u + c1) * u - s
        fp = (c3x3 * u + c2x2) * u + c1
        if f > 0:
            hi = u
        else:
            lo = u
        un = u - f / fp
        if not (un > lo and un < hi):
            un = 0.5 * (lo + hi)
        if abs(f) <= 1e-15:
            return u
        if abs(un - u) <= 1e-16 or hi - lo <= 1e-16:
            return un
        u = un
    return u


def _node_u(v, c1, c2, c3):  # type: ignore[no-untyped-def]
    """A node of u(s): the u in [0, 1] with c1 u + c2 u^2 + c3 u^3 = v, by six fixed Newton steps
    from u = v (independent from node to node, so they pipeline), or where those have not settled
    to 1e-9 by the reference's safeguarded iteration (:func:`_newton_ref`). Nodes only seed the
    guesses of :func:`_bez_run` and :func:`_bez_node_solve`. Inlined (numba ``inline="always"``)."""
    c3x3 = 3 * c3
    c2x2 = 2 * c2
    u = v
    step = 0.0
    for _ in range(6):
        un = u - (((c3 * u + c2) * u + c1) * u - v) / ((c3x3 * u + c2x2) * u + c1)
        un = 0.0 if un < 0.0 else (1.0 if un > 1.0 else un)
        step = abs(un - u)
        u = un
    return u if step <= 1e-9 else _newton_ref(v, c1, c2, c3, v)


def _bez_consts(x0, x1, x2, x3):  # type: ignore[no-untyped-def]
    """h = x3 - x0 and the normalised x cubic s(u) = c1 u + c2 u^2 + c3 u^3, as the reference."""
    h = x3 - x0
    a = (x1 - x0) / h
    b = (x2 - x0) / h
    return h, 3 * a, 3 * b - 6 * a, 1 + 3 * a - 3 * b


def _bez_y(u, d, py0, py1, py2, py3, px1, px2, px3):  # type: ignore[no-untyped-def]
    """y (d = 0) or d y / d t^d (chain rule through x(u)) at parameter u, the reference's way."""
    if d == 0:
        return ((py3 * u + py2) * u + py1) * u + py0
    x1 = (px3 * 3 * u + px2 * 2) * u + px1
    y1 = (py3 * 3 * u + py2 * 2) * u + py1
    if d == 1:
        return y1 / x1
    x2 = px3 * 6 * u + px2 * 2
    y2 = py3 * 6 * u + py2 * 2
    nn = y2 * x1 - y1 * x2
    if d == 2:
        return nn / (x1 * x1 * x1)
    x3 = px3 * 6
    y3 = py3 * 6
    n_u = y3 * x1 - y1 * x3
    return (n_u * x1 - 3 * nn * x2) / (x1 * x1 * x1 * x1 * x1)


def _bez_eval(coef, s, x, d):  # type: ignore[no-untyped-def]
    """Bezier row s at time x the reference's way: Newton from s = (x - x0) / h clipped to [0, 1].

    Columns 8..15 of a kernel coefficient row hold the power coefficients of y and x in u,
    computed by the reference's own ``_bezier_power`` (so that even where they lose digits to
    cancellation, near-vertical handles far from t = 0, they are the reference's digits).
    """
    x0 = coef[s, 0]
    h, c1, c2, c3 = _bez_consts(x0, coef[s, 1], coef[s, 2], coef[s, 3])
    v = (x - x0) / h
    v = 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)
    u = _newton_ref(v, c1, c2, c3, v)
    return _bez_y(u, d, coef[s, 8], coef[s, 9], coef[s, 10], coef[s, 11], coef[s, 13], coef[s, 14],
                  coef[s, 15])


# Easing segments: motioncurves.easing's formulas, one sample at a time (same ids and order).
_E_SINE, _E_EXPO, _E_CIRC, _E_BACK, _E_BOUNCE, _E_ELASTIC = 0, 5, 6, 7, 8, 9
_E_IN, _E_OUT, _E_IN_OUT = 0, 1, 2
_POW_MIN = 2.0**-10
_POW_SCALE = 1.0 / (1.0 - _POW_MIN)
_LN2_10 = 10.0 * math.log(2.0)


def _bounce_out(u, k):  # type: ignore[no-untyped-def]
    """Penner's bounce-out parabolas 7.5625 (u - c)^2 + h and their derivatives."""
    if u < 1 / 2.75:
        c, h = 0.0, 0.0
    elif u < 2 / 2.75:
        c, h = 1.5 / 2.75, 0.75
    elif u < 2.5 / 2.75:
        c, h = 2.25 / 2.75, 0.9375
    else:
        c, h = 2.625 / 2.75, 0.984375
    w = u - c
    if k == 0:
        return 7.5625 * w * w + h
    if k == 1:
        return 2.0 * 7.5625 * w
    if k == 2:
        return 2.0 * 7.5625
    return 0.0


def _g_in(fam, u, k, s):  # type: ignore[no-untyped-def]
    """k-th derivative of a family's ``in`` curve at u (s: back overshoot)."""
    if fam == _E_SINE:
        a = 0.5 * math.pi
        if k == 0:
            return 1.0 - math.cos(a * u)
        if k == 1:
            return a * math.sin(a * u)
        if k == 2:
            return a * a * math.cos(a * u)
        return -(a * a * a) * math.sin(a * u)
    if 1 <= fam <= 4:  # quad, cubic, quart, quint
        n = fam + 1
        if k > n:
            return 0.0
        f = 1.0
        for j in range(k):
            f *= n - j
        return f * u ** (n - k)
    if fam == _E_EXPO:
        e = 2.0 ** (10.0 * (u - 1.0))
        if k == 0:
            return (e - _POW_MIN) * _POW_SCALE
        return _POW_SCALE * _LN2_10**k * e
    if fam == _E_CIRC:
        q = 1.0 - u * u
        if k == 0:
            return 1.0 - math.sqrt(q) if q >= 0 else _NAN
        if q <= 0:
            return math.inf if q == 0 else _NAN
        if k == 1:
            return u / math.sqrt(q)
        if k == 2:
            return q**-1.5
        return 3.0 * u * q**-2.5
    if fam == _E_BACK:
        if k == 0:
            return u * u * ((s + 1.0) * u - s)
        if k == 1:
            return 3.0 * (s + 1.0) * u * u - 2.0 * s * u
        if k == 2:
            return 6.0 * (s + 1.0) * u - 2.0 * s
        return 6.0 * (s + 1.0)
    # bounce
    b = _bounce_out(1.0 - u, k)
    return 1.0 - b if k == 0 else -((-1.0) ** k) * b


def _g_ease(fam, direction, u, k, back):  # type: ignore[no-untyped-def]
    """k-th derivative of the normalised easing curve g(u), as easing._g."""
    if direction == _E_IN:
        return _g_in(fam, u, k, back)
    if direction == _E_OUT:
        r = _g_in(fam, 1.0 - u, k, back)
        return 1.0 - r if k == 0 else -((-1.0) ** k) * r
    s = back * 1.525 if fam == _E_BACK else back
    if u < 0.5:
        return 0.5 * 2.0**k * _g_in(fam, 2.0 * u, k, s)
    r = _g_in(fam, 2.0 - 2.0 * u, k, s)
    return 1.0 - 0.5 * r if k == 0 else -0.5 * (-2.0) ** k * r


def _elastic(direction, time, duration, begin, change, amplitude, period, k):  # type: ignore[no-untyped-def]
    """Blender's elastic easing and its derivatives, as easing._elastic."""
    p = period
    if period == 0.0:
        p = duration * (0.45 if direction == _E_IN_OUT else 0.3)
    abs_change = abs(change)
    blended = amplitude == 0.0 or amplitude < abs_change
    if blended:
        s = p / 4.0
        amp = change
    else:
        ratio = change / amplitude
        ratio = -1.0 if ratio < -1.0 else (1.0 if ratio > 1.0 else ratio)
        s = p / (2.0 * math.pi) * math.asin(ratio)
        amp = amplitude
    use_blend = blended and change != 0.0
    f0 = 1.0
    if use_blend:
        f0 = amplitude / abs_change if amplitude != 0.0 else 0.0
    if direction == _E_OUT:
        x, alpha, kk, const = -time, -1.0, 1.0, change
    elif direction == _E_IN:
        x, alpha, kk, const = time - duration, 1.0, -1.0, 0.0
    elif 2.0 * time < duration:
        x, alpha, kk, const = 2.0 * time - duration, 2.0, -0.5, 0.0
    else:
        x, alpha, kk, const = duration - 2.0 * time, -2.0, 0.5, change
    abs_s = abs(s)
    f = f0
    df = 0.0
    if use_blend and abs(x) < abs_s:
        lam = abs(x) / abs_s
        f = f0 * lam + (1.0 - lam)
        sign = 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)
        df = -(1.0 - f0) * sign / abs_s
    mu = _LN2_10 / duration
    omega = 2.0 * math.pi / p
    z = complex(mu, omega)
    base = 2.0 ** (10.0 * x / duration)
    ph = omega * (x - s)
    phase = complex(math.cos(ph), math.sin(ph))
    term = f * base * (z**k * phase).imag
    if k >= 1:
        term = term + k * df * base * (z ** (k - 1) * phase).imag
    term = kk * amp * term * alpha**k
    if k == 0:
        return begin + const + term
    return term


def _ease_eval(coef, s, left, right, x, d):  # type: ignore[no-untyped-def]
    """EASING row s (from ``left`` to ``right``) at time x: easing.evaluate for one sample."""
    fam = int(coef[s, 0])
    direction = int(coef[s, 1])
    begin = coef[s, 2]
    change = coef[s, 3] - coef[s, 2]
    duration = right - left
    time = (x if x < right else right) - left
    if time < 0.0:
        time = 0.0
    if d == 0:
        if time == 0.0:
            return begin
        if time == duration:
            return begin + change
    if fam == _E_ELASTIC:
        return _elastic(direction, time, duration, begin, change, coef[s, 5], coef[s, 6], d)
    g = _g_ease(fam, direction, time / duration, d, coef[s, 4])
    return begin + change * g if d == 0 else change * g / duration**d


def _map(x, d, t0, t1, post, mode, value, slope, count, beyond, delta, seam):  # type: ignore[no-untyped-def]
    """The end rule of a sample outside [t0, t1): (direct, value, mapped time, sign, offset, left).

    The repetition index follows :func:`motioncurves.extrapolation.repetition_index`.

    ``direct``: the rule gives the value itself (constant, linear, or past a cycle count);
    otherwise the sample is the segment value at the mapped time, times sign, plus offset.
    ``left``: reflected into a repetition that owns its start (seam start), where time runs
    backwards: at t1, and at the image of every breakpoint, the keyed curve's left limit (the
    segment ending there), not the key's own value.
    """
    rule = mode
    if post:
        dist = x - t1
        anchor = t1
    else:
        dist = t0 - x
        anchor = t0
    if mode == _CYCLE or mode == _CYCLE_OFFSET or mode == _OSCILLATE:
        period = t1 - t0
        if period > 0:
            q = dist / period
            if seam == _SEAM_FAR:
                whole = np.round(q)
                k = np.floor(whole if abs(q - whole) <= _FAR_SNAP * max(1.0, abs(q)) else q) + 1.0
            elif seam == _SEAM_START and post:
                k = np.floor(q) + 1.0
            else:
                k = np.ceil(q)
            if post and q == 0 and seam != _SEAM_START:
                k = 0.0
            if k < 0.0:
                k = 0.0
            if count > 0 and k > count:
                rule = _LINEAR if beyond == _LINEAR else _CONSTANT
            elif not dist < np.inf:  # +-inf: a cycle has no limit
                return True, np.nan, x, 1.0, 0.0, False
            else:
                r = dist - (k - 1) * period
                refl = mode == _OSCILLATE and np.fmod(k, 2.0) == 1.0
                if refl:
                    tm = t1 - r if post else t0 + r
                else:
                    tm = x - k * period if post else x + k * period
                if tm < t0:
                    tm = t0
                elif tm > t1:
                    tm = t1
                sgn = -1.0 if (refl and d % 2 == 1) else 1.0
                off = ((k if post else -k) * delta) if mode == _CYCLE_OFFSET else 0.0
                return False, 0.0, tm, sgn, off, refl and seam == _SEAM_START
        else:
            rule = _CONSTANT
    if rule == _CONSTANT:
        return True, (value if d == 0 else 0.0), x, 1.0, 0.0, False
    if rule == _LINEAR:
        if d == 0:
            return True, (value + slope * (x - anchor) if slope != 0.0 else value), x, 1.0, 0.0, False
        return True, (slope if d == 1 else 0.0), x, 1.0, 0.0, False
    return False, 0.0, x, 1.0, 0.0, False  # EXTEND: the end segment, continued


def _samples(c, i0, i1, use_hint, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw,
             fw):  # type: ignore[no-untyped-def]
    """Channel c at t[i0:i1], sample by sample (any order, NaN, outside the keyed range)."""
    t0 = ext[c, _T0]
    t1 = ext[c, _T1]
    inv_w = ext[c, _INV_W]
    post_mode = int(ext[c, _POST_MODE])
    post_value = ext[c, _POST_VALUE]
    post_seam = int(ext[c, _POST_SEAM])
    # the last key's time belongs to the first repetition (for every derivative) with seam start
    start_owns_t1 = post_seam == _SEAM_START and (post_mode == _CYCLE or post_mode == _CYCLE_OFFSET
                                                  or post_mode == _OSCILLATE)
    hint = -1
    for i in range(i0, i1):
        x = t[i]
        tm = x
        sgn = 1.0
        off = 0.0
        left_end = False
        if not (t0 <= x < t1):
            if x != x:
                orow[i] = _NAN
                continue
            direct = False
            v = 0.0
            if x > t1 or (x == t1 and (d == 0 or start_owns_t1)):
                # (the last key's value is the post rule's; its derivatives the last segment's)
                direct, v, tm, sgn, off, left_end = _map(
                    x, d, t0, t1, True, post_mode, post_value, ext[c, _POST_SLOPE], ext[c, _POST_COUNT],
                    int(ext[c, _POST_BEYOND]), ext[c, _DELTA], post_seam)
            elif x < t0:
                direct, v, tm, sgn, off, left_end = _map(
                    x, d, t0, t1, False, int(ext[c, _PRE_MODE]), ext[c, _PRE_VALUE], ext[c, _PRE_SLOPE],
                    ext[c, _PRE_COUNT], int(ext[c, _PRE_BEYOND]), ext[c, _PRE_DELTA], int(ext[c, _PRE_SEAM]))
            if direct:
                orow[i] = v
                continue
        # the segment holding tm: the previous one or its successor, else the bucket table (_find
        # is inlined: as a call it cost 60 % more on 10^6 random times)
        j = _find(breaks, b0, n, tm, hint, bstart, bo, t0, inv_w)
        if left_end and j > 0 and tm == breaks[b0 + j]:
            j -= 1  # reflected, seam start: the left limit at the image of a breakpoint
        s = s0 + j
        left = breaks[b0 + j]
        if kinds[s] == _BEZIER:
            val = _bez_eval(coef, s, tm, d)
        elif kinds[s] == _EASING:
            val = _ease_eval(coef, s, left, breaks[b0 + j + 1], tm, d)
        else:
            u = tm - left
            val = 0.0
            for jj in range(pw - 1, d - 1, -1):
                val = val * u + coef[s, jj] * fw[jj]
        if d == 0:
            if tm == t1 and post_mode != _EXTEND and not left_end:
                val = post_value
            kvs = kv[s]
            if tm == left and math.isfinite(kvs):
                val = kvs
            orow[i] = val * sgn + off
        else:
            orow[i] = val * sgn + 0.0
        if use_hint:
            hint = j


def _grouped(c, i0, i1, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw, bnodes, brow,
             key, perm, st, sv):  # type: ignore[no-untyped-def]
    """Channel c at unsorted times t[i0:i1], grouped by segment: a counting sort, a branch-free
    loop per segment over its samples, a scatter back to the callers' order.

    1. each sample's segment from the bucket table (one comparison where the bucket holds at most
       one breakpoint, else a bisection), confirmed against the breakpoints; its key is that
       segment where the segment is *plain* (a polynomial of at most 4 coefficients, without a
       knot value unless d > 0; for d <= 1 a weighted Bezier segment with a node row), else n
       (outside the keys, NaN, any other segment): counted per key;
    2. the counting sort: the times in key order (``st``) and where each came from (``perm``),
       O(m + n);
    3. per plain segment, its samples in one loop with the segment's constants in registers: the
       polynomial's Horner (the arithmetic of :func:`_random_run`'s loop) or the Bezier node
       guess and chord steps of :func:`_bez_node_solve` (those of :func:`_bez_random`), so that
       every sample gets the value the sample-by-sample paths give it, bit for bit;
    4. the values scattered back; a Bezier sample whose last step was not accepted, and every
       sample of key n, goes to :func:`_samples`, as before.

    ``key``, ``perm`` (int32), ``st``, ``sv`` (float64): scratch of at least i1 - i0 entries.
    """
    t0 = ext[c, _T0]
    t1 = ext[c, _T1]
    inv_w = ext[c, _INV_W]
    nb1 = float(2 * n - 1)
    m = i1 - i0
    last = n - 1
    # per segment: plain (1 polynomial, 2 Bezier) or not (0), then the counts
    plain = np.zeros(n, np.int8)
    with_nodes = d <= 1 and bnodes.shape[0] > 0
    nplain = 0
    for j in range(n):
        sg = s0 + j
        if kinds[sg] == _POLY and pw <= 4 and (d > 0 or not math.isfinite(kv[sg])):
            plain[j] = 1
        elif kinds[sg] == _BEZIER and with_nodes and brow[sg] >= 0 and not math.isfinite(kv[sg]):
            if bnodes[brow[sg], 1] == bnodes[brow[sg], 1]:  # (h NaN: ill-conditioned)
                plain[j] = 2
        nplain += 1 if plain[j] else 0
    if nplain == 0:
        _samples(c, i0, i1, False, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw)
        return
    cnt = np.zeros(n + 1, np.int64)
    for i in range(np.uint64(m)):
        x = t[i0 + i]
        qb = (x - t0) * inv_w
        qb = qb if qb > 0.0 else 0.0
        qb = qb if qb < nb1 else nb1
        kb = int(qb)
        lo = bstart[bo + kb]
        hi = bstart[bo + kb + 1]
        if hi > lo + 1:  # (a bucket holding several breakpoints: rare)
            j = _find(breaks, b0, n, x, -1, bstart, bo, t0, inv_w)
        else:  # (integer arithmetic, not selects: LLVM makes those branches, mispredicted half the time)
            j = lo + np.int64(x >= breaks[b0 + lo + 1])
            j -= np.int64(j > last)
        ok = (np.int64(x >= breaks[b0 + j]) & np.int64(x < breaks[b0 + j + 1]) & np.int64(x >= t0)
              & np.int64(x < t1) & np.int64(plain[j] > 0))
        k = j + (n - j) * (1 - ok)
        key[i] = k
        cnt[k] += 1
    acc = 0
    for k in range(n + 1):
        w = cnt[k]
        cnt[k] = acc
        acc += w
    for i in range(np.uint64(m)):
        k = key[i]
        q = cnt[k]
        cnt[k] = q + 1
        perm[q] = i
        st[q] = t[i0 + i]
    # now cnt[k] is the end of key k's samples in st
    a = 0
    if pw <= 4:
        f0 = fw[d] if d < pw else 0.0
        f1 = fw[d + 1] if d + 1 < pw else 0.0
        f2 = fw[d + 2] if d + 2 < pw else 0.0
        f3 = fw[d + 3] if d + 3 < pw else 0.0
    else:
        f0 = f1 = f2 = f3 = 0.0
    wc = coef.shape[1]
    k0 = d if d < wc else wc - 1
    k1 = d + 1 if d + 1 < wc else wc - 1
    k2 = d + 2 if d + 2 < wc else wc - 1
    k3 = d + 3 if d + 3 < wc else wc - 1
    for j in range(n):
        b = cnt[j]
        if b > a:
            sg = s0 + j
            if plain[j] == 1:
                left = breaks[b0 + j]
                a0 = coef[sg, k0] * f0
                a1 = coef[sg, k1] * f1
                a2 = coef[sg, k2] * f2
                a3 = coef[sg, k3] * f3
                for q in range(np.uint64(a), np.uint64(b)):
                    u = st[q] - left
                    sv[q] = ((a3 * u + a2) * u + a1) * u + a0 + 0.0
            else:
                # the coarse guess of 4 node intervals, picked per sample without a branch or a
                # gather (so that the loop vectorises), then _bez_run's steps and its y pass
                r = brow[sg]
                x0 = bnodes[r, 0]
                h = bnodes[r, 1]
                c1 = bnodes[r, 2]
                c2 = bnodes[r, 3]
                c3 = bnodes[r, 4]
                ua, ma, ga2, ga3, sa = _quarter(bnodes, r, 0)
                ub, mb, gb2, gb3, sb = _quarter(bnodes, r, 1)
                uc, mc, gc2, gc3, sc = _quarter(bnodes, r, 2)
                ud, md, gd2, gd3, sd = _quarter(bnodes, r, 3)
                for q in range(np.uint64(a), np.uint64(b)):
                    v = (st[q] - x0) / h  # (as the reference: the same s, bit for bit)
                    v = 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)
                    q1 = v >= 0.25
                    q2 = v >= 0.5
                    q3 = v >= 0.75
                    u0 = ud if q3 else (uc if q2 else (ub if q1 else ua))
                    m0 = md if q3 else (mc if q2 else (mb if q1 else ma))
                    g2 = gd2 if q3 else (gc2 if q2 else (gb2 if q1 else ga2))
                    g3 = gd3 if q3 else (gc3 if q2 else (gb3 if q1 else ga3))
                    sq = sd if q3 else (sc if q2 else (sb if q1 else sa))
                    un, good = _bez_coarse(v, (v - sq) * 4.0, u0, m0, g2, g3, c1, c2, c3)
                    sv[q] = un if good else _NAN
                _bez_y_run(sv, a, b, d, coef[sg, 8], coef[sg, 9], coef[sg, 10], coef[sg, 11], coef[sg, 13],
                           coef[sg, 14], coef[sg, 15])
        a = b
    for q in range(np.uint64(a)):
        orow[i0 + perm[q]] = sv[q]
    for q in range(a):
        if sv[q] != sv[q]:
            i = i0 + perm[q]
            _samples(c, i, i + 1, False, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw)
    for q in range(a, m):
        i = i0 + perm[q]
        _samples(c, i, i + 1, False, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw)


def _random_run(c, i0, i1, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw, bnodes,
                brow, gbuf):  # type: ignore[no-untyped-def]
    """Channel c at unsorted times t[i0:i1]: the samples inside the keys without a search.

    The second third of ``bstart`` holds, per bucket k of the channel's 2n equal buckets, the
    segment lo where the bucket starts when the bucket holds at most one breakpoint and lo and
    lo + 1 are polynomial segments without knot values, else -1 - lo. The segment of x is then lo
    or lo + 1, decided by one comparison, and a polynomial segment's value is computed without a
    branch (a loop LLVM vectorises with gathers: random times have no locality to exploit). A
    sample that is not certainly in that segment (outside the keys, NaN, rounding at a bucket
    edge) or whose bucket is not of that kind is marked NaN and then evaluated by
    :func:`_samples`, exactly as before.
    """
    key, perm, st, sv = gbuf
    # grouped: large blocks of channels that are not mostly polynomial buckets (those are as fast
    # sample by sample below: one comparison and a Horner, no solve to vectorise)
    if (i1 - i0 >= _GROUP_MIN and i1 - i0 >= _GROUP_PER_SEGMENT * n and st.shape[0] > 0
            and ext[c, _FLAGS] < 0.5):
        for g0 in range(i0, i1, st.shape[0]):
            g1 = min(i1, g0 + st.shape[0])
            _grouped(c, g0, g1, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw, bnodes,
                     brow, key, perm, st, sv)
        return
    t0 = ext[c, _T0]
    t1 = ext[c, _T1]
    inv_w = ext[c, _INV_W]
    nb1 = float(2 * n - 1)
    fo = bstart.shape[0] // 3 + bo
    last = n - 1
    todo = 0
    if ext[c, _FLAGS] < 0.5:  # most buckets not of that kind (Bezier, easing): the general loop
        if d <= 1 and bnodes.shape[0] > 0 and ext[c, _BFLAGS] >= 0.5:
            _bez_random(c, i0, i1, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw,
                        bnodes, brow)
        else:
            _samples(c, i0, i1, False, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw)
        return
    if pw <= 4:
        a0c = d
        f0 = fw[a0c] if a0c < pw else 0.0
        f1 = fw[a0c + 1] if a0c + 1 < pw else 0.0
        f2 = fw[a0c + 2] if a0c + 2 < pw else 0.0
        f3 = fw[a0c + 3] if a0c + 3 < pw else 0.0
        w = coef.shape[1]
        k1 = a0c + 1 if a0c + 1 < w else w - 1
        k2 = a0c + 2 if a0c + 2 < w else w - 1
        k3 = a0c + 3 if a0c + 3 < w else w - 1
        k0 = a0c if a0c < w else w - 1
        if i1 - i0 >= _ROWS_MIN and i1 - i0 >= _ROWS_PER_SEGMENT * n:
            # a large block: the channel's rows and a finer bucket table, then one lookup loop
            nbk = _rows_buckets(n)
            rows = np.empty((n, 8))
            tab = np.empty(nbk, np.int64)
            _rows_build(rows, tab, d, breaks, kinds, coef, kv, s0, n, b0, k0, k1, k2, k3, f0, f1, f2, f3)
            todo = _rows_lookup(t, i0, i1, orow, rows, tab, t0, nbk / (t1 - t0), float(nbk - 1), n - 1)
            if todo:
                for i in range(i0, i1):
                    if orow[i] != orow[i]:
                        _samples(c, i, i + 1, False, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart,
                                 bo, pw, fw)
            return
        for i in range(np.uint64(i0), np.uint64(i1)):
            x = t[i]
            qb = (x - t0) * inv_w
            qb = qb if qb > 0.0 else 0.0
            qb = qb if qb < nb1 else nb1
            code = bstart[fo + int(qb)]
            lo = code if code >= 0 else -1 - code
            j = lo + 1 if x >= breaks[b0 + lo + 1] else lo
            j = j if j < last else last
            left = breaks[b0 + j]
            right = breaks[b0 + j + 1]
            sg = s0 + j
            u = x - left
            val = (((coef[sg, k3] * f3) * u + coef[sg, k2] * f2) * u + coef[sg, k1] * f1) * u + coef[sg, k0] * f0
            ok = (code >= 0) & (x >= left) & (x < right) & (x >= t0) & (x < t1)
            orow[i] = val + 0.0 if ok else _NAN
            todo += 0 if ok else 1
    else:
        todo = i1 - i0
        for i in range(i0, i1):
            orow[i] = _NAN
    if todo:
        for i in range(i0, i1):
            if orow[i] != orow[i]:
                _samples(c, i, i + 1, False, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw,
                         fw)


def _rows_buckets(n):  # type: ignore[no-untyped-def]
    """The bucket count of :func:`_rows_build`'s table: the power of two >= _ROWS_BUCKETS n."""
    nb = 1
    while nb < _ROWS_BUCKETS * n:
        nb *= 2
    return nb


def _rows_build(rows, tab, d, breaks, kinds, coef, kv, s0, n, b0, k0, k1, k2, k3, f0, f1, f2,  # type: ignore[no-untyped-def]
               f3):
    """A channel's lookup rows and bucket table for :func:`_rows_lookup` (polynomial segments of
    at most 4 coefficients, derivative d), built in one pass each.

    ``rows[j]`` = left breakpoint, right breakpoint, then the coefficients of the d-th derivative
    (``coef[s, k] * f``: the products :func:`_random_run`'s loop forms, so the values are the
    same bit for bit); a segment the loop must not evaluate (not polynomial, or with a knot value
    when d = 0) gets left = NaN, so that no sample is accepted in it. ``tab[k]`` is the segment
    holding the left edge t0 + k (t1 - t0) / B of bucket k of the B = len(tab) equal buckets (a
    merge walk over the breakpoints).
    """
    for j in range(n):
        sg = s0 + j
        plain = kinds[sg] == _POLY and (d > 0 or not math.isfinite(kv[sg]))
        rows[j, 0] = breaks[b0 + j] if plain else _NAN
        rows[j, 1] = breaks[b0 + j + 1]
        rows[j, 2] = coef[sg, k0] * f0
        rows[j, 3] = coef[sg, k1] * f1
        rows[j, 4] = coef[sg, k2] * f2
        rows[j, 5] = coef[sg, k3] * f3
        rows[j, 6] = 0.0
        rows[j, 7] = 0.0
    nbk = tab.shape[0]
    t0 = breaks[b0]
    w = (breaks[b0 + n] - t0) / nbk
    j = 0
    for k in range(nbk):
        edge = t0 + k * w
        while j < n - 1 and breaks[b0 + j + 1] <= edge:
            j += 1
        tab[k] = j


def _rows_lookup(t, i0, i1, orow, rows, tab, t0, inv, fb, last):  # type: ignore[no-untyped-def]
    """orow[i] for t[i0:i1] from :func:`_rows_build`'s rows and table, without a branch: the
    bucket (one multiply, clipped), its first segment, one step forward if x is past that
    segment's right end, then the Horner of :func:`_random_run`. A sample is accepted only if
    left <= x < right of the segment found, so a bucket holding two breakpoints, rounding at a
    bucket edge, a time outside the keys, NaN, or a segment marked NaN all leave NaN for the
    caller's sample-by-sample path. Returns the number of such samples."""
    todo = 0
    for i in range(np.uint64(i0), np.uint64(i1)):
        x = t[i]
        qb = (x - t0) * inv
        qb = qb if qb > 0.0 else 0.0  # (NaN -> 0: the test below rejects it)
        qb = qb if qb < fb else fb
        lo = tab[np.int64(qb)]
        j = min(lo + np.int64(x >= rows[lo, 1]), last)
        left = rows[j, 0]
        u = x - left
        val = ((rows[j, 5] * u + rows[j, 4]) * u + rows[j, 3]) * u + rows[j, 2]
        ok = (x >= left) and (x < rows[j, 1])
        orow[i] = val + 0.0 if ok else _NAN
        todo += 0 if ok else 1
    return todo


def _bez_node_solve(x, bnodes, r, x0, h, c1, c2, c3):  # type: ignore[no-untyped-def]
    """u(s) at s = (x - x0) / h on the segment of node row r (x0, h, c1, c2, c3: that row's first
    columns, passed so that a loop over one segment loads them once): the cubic Hermite
    interpolant between the nodes about s (good to ~1e-6), a slope, then three chord steps and a
    fourth whose size decides acceptance. Returns (u, accepted: last step <= _NEWTON_ACCEPT).
    Shared by the random-time paths (:func:`_bez_random`, :func:`_grouped`); inlined."""
    v = (x - x0) / h  # (as the reference: the same s, bit for bit)
    v = 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)
    g = v * float(_KB)
    q = int(g)
    q = q if q < _KB - 1 else _KB - 1
    rq = g - q
    u0 = bnodes[r, _BU + q]
    u1 = bnodes[r, _BU + q + 1]
    m0 = bnodes[r, _BM + q]
    m1 = bnodes[r, _BM + q + 1]
    u = (((2 * (u0 - u1) + m0 + m1) * rq + (3 * (u1 - u0) - 2 * m0 - m1)) * rq + m0) * rq + u0
    return _chords(u, v, c1, c2, c3, 3)


def _bez_y01(u, d, py0, py1, py2, py3, px1, px2, px3):  # type: ignore[no-untyped-def]
    """y(u) (d = 0) or dy/dt = y'(u) / x'(u) (d = 1), the formulas of :func:`_bez_y`; inlined."""
    if d == 0:
        return ((py3 * u + py2) * u + py1) * u + py0
    return ((py3 * 3 * u + py2 * 2) * u + py1) / ((px3 * 3 * u + px2 * 2) * u + px1)


def _bez_coarse(v, r, u0, m0, g2, g3, c1, c2, c3):  # type: ignore[no-untyped-def]
    """u with s(u) = v from a coarse guess: the cubic Hermite u0 + m0 r + g2 r^2 + g3 r^3 over a
    node interval (r in [0, 1] across it), a Newton step, the slope again, two chord steps with it
    and a third whose size decides acceptance. Returns (u, accepted). The sorted path's runs of
    fewer than 512 samples (:func:`_bez_run`) and the grouped random path (:func:`_grouped`)
    share it; inlined, so that both loops vectorise."""
    u = ((g3 * r + g2) * r + m0) * r + u0
    u = u - (((c3 * u + c2) * u + c1) * u - v) / ((3 * c3 * u + 2 * c2) * u + c1)
    u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
    return _chords(u, v, c1, c2, c3, 2)


def _chords(u, v, c1, c2, c3, steps):  # type: ignore[no-untyped-def]
    """``steps`` chord steps for c1 u + c2 u^2 + c3 u^3 = v with the slope at u (one division),
    each clipped to [0, 1], then one more whose size decides acceptance: (u, step <=
    :data:`_NEWTON_ACCEPT`). After a guess good to e0 the error goes as e_{n+1} ~ e_n C e0. Inlined."""
    rp = 1.0 / ((3 * c3 * u + 2 * c2) * u + c1)
    for _ in range(steps):
        u = u - (((c3 * u + c2) * u + c1) * u - v) * rp
        u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
    un = u - (((c3 * u + c2) * u + c1) * u - v) * rp
    un = 0.0 if un < 0.0 else (1.0 if un > 1.0 else un)
    return un, abs(un - u) <= _NEWTON_ACCEPT


def _quarter(bnodes, r, q):  # type: ignore[no-untyped-def]
    """The Hermite guess of node interval q of 4 (s in [q / 4, (q + 1) / 4]) of node row r:
    (u0, m0, g2, g3, q / 4), from every fourth of its 17 nodes (the values :func:`_bez_run` computes
    for a run of 32..127 samples, bit for bit: its nodes are the same, its slopes 4x ours). Inlined."""
    u0 = bnodes[r, _BU + 4 * q]
    u1 = bnodes[r, _BU + 4 * q + 4]
    m0 = 4.0 * bnodes[r, _BM + 4 * q]
    m1 = 4.0 * bnodes[r, _BM + 4 * q + 4]
    return u0, m0, 3 * (u1 - u0) - 2 * m0 - m1, 2 * (u0 - u1) + m0 + m1, q * 0.25


def _bez_random(c, i0, i1, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw, bnodes,
                brow):  # type: ignore[no-untyped-def]
    """Channel c at unsorted times t[i0:i1], its weighted Bezier segments without a search or a
    branch (values and first derivatives).

    As :func:`_random_run` finds a sample's segment; a Bezier segment's node row (``brow``,
    ``bnodes``, made by :func:`_build_nodes`) then gives the guess of u(s): the cubic Hermite
    interpolant between the nodes about s, good to ~1e-6; then the steps of :func:`_bez_run`
    (one division for the slope, chord steps with it) and the acceptance test. A sample that is
    not certainly in a well-conditioned Bezier segment, or whose last step is not accepted, is
    evaluated by :func:`_samples`, as before.
    """
    t0 = ext[c, _T0]
    t1 = ext[c, _T1]
    inv_w = ext[c, _INV_W]
    nb1 = float(2 * n - 1)
    fo = 2 * (bstart.shape[0] // 3) + bo  # (the Bezier codes: the last third)
    last = n - 1
    todo = 0
    for i in range(np.uint64(i0), np.uint64(i1)):
        x = t[i]
        qb = (x - t0) * inv_w
        qb = qb if qb > 0.0 else 0.0
        qb = qb if qb < nb1 else nb1
        code = bstart[fo + int(qb)]
        lo = code if code >= 0 else -1 - code
        j = lo + 1 if x >= breaks[b0 + lo + 1] else lo
        j = j if j < last else last
        sg = s0 + j
        r = brow[sg]
        ok = (code >= 0) & (x >= breaks[b0 + j]) & (x < breaks[b0 + j + 1]) & (x >= t0) & (x < t1) & (r >= 0)
        r = r if r >= 0 else 0
        un, good = _bez_node_solve(x, bnodes, r, bnodes[r, 0], bnodes[r, 1], bnodes[r, 2], bnodes[r, 3],
                                   bnodes[r, 4])
        val = _bez_y01(un, d, coef[sg, 8], coef[sg, 9], coef[sg, 10], coef[sg, 11], coef[sg, 13], coef[sg, 14],
                       coef[sg, 15])
        ok = ok & good
        orow[i] = val if ok else _NAN
        todo += 0 if ok else 1
    if todo:
        for i in range(i0, i1):
            if orow[i] != orow[i]:
                _samples(c, i, i + 1, False, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw,
                         fw)


def _build_nodes(coef, brow, bnodes):  # type: ignore[no-untyped-def]
    """The node rows of :func:`_bez_random`: row brow[s] for each Bezier segment s (brow[s] >= 0).

    u(q / _KB) by fixed Newton steps from u = s, the few that have not settled by the reference's
    safeguarded iteration (as :func:`_bez_run`'s nodes: they only seed guesses). A segment whose
    x'(u) / h comes below :data:`_WELL_CONDITIONED` gets h = NaN: its samples are never accepted
    and go to the reference's solver.
    """
    w = 1.0 / _KB
    for s in range(brow.shape[0]):
        r = brow[s]
        if r < 0:
            continue
        x0 = coef[s, 0]
        h, c1, c2, c3 = _bez_consts(x0, coef[s, 1], coef[s, 2], coef[s, 3])
        qmin = min(c1, c1 + 2 * c2 + 3 * c3)
        if c3 > 0:
            uv = -c2 / (3 * c3)
            if 0 < uv < 1:
                qmin = min(qmin, c1 - c2 * c2 / (3 * c3))
        bnodes[r, 0] = x0
        bnodes[r, 1] = h if qmin >= _WELL_CONDITIONED else _NAN
        bnodes[r, 2] = c1
        bnodes[r, 3] = c2
        bnodes[r, 4] = c3
        c3x3 = 3 * c3
        c2x2 = 2 * c2
        for q in range(_KB + 1):
            u = _node_u(q * w, c1, c2, c3)
            bnodes[r, _BU + q] = u
            bnodes[r, _BM + q] = w / (c1 + (c2x2 + c3x3 * u) * u)


def _d4(coef, s, pw, d, fw):  # type: ignore[no-untyped-def]
    """The d-th derivative's coefficients (a0, a1, a2, a3) of POLY row s of at most 4 (pw <= 4),
    scaled by the falling factorials ``fw``. Inlined."""
    a0 = coef[s, d] * fw[d] if d < pw else 0.0
    a1 = coef[s, d + 1] * fw[d + 1] if d + 1 < pw else 0.0
    a2 = coef[s, d + 2] * fw[d + 2] if d + 2 < pw else 0.0
    a3 = coef[s, d + 3] * fw[d + 3] if d + 3 < pw else 0.0
    return a0, a1, a2, a3


def _d4_run(t, orow, i, e, left, coef, s, pw, d, fw):  # type: ignore[no-untyped-def]
    """orow[i:e] = the d-th derivative of POLY row s (pw <= 4) at t[i:e] - left: the coefficients of
    :func:`_d4`, then a branch-free Horner loop that vectorises. Inlined (the sorted path's runs and
    :func:`_poly_span`)."""
    a0, a1, a2, a3 = _d4(coef, s, pw, d, fw)
    for k in range(np.uint64(i), np.uint64(e)):
        u = t[k] - left
        orow[k] = ((a3 * u + a2) * u + a1) * u + a0


def _poly_span(t, orow, i, e, left, coef, s, pw, d, fw):  # type: ignore[no-untyped-def]
    """POLY segment s (left breakpoint ``left``) at t[i:e], wherever those are (EXTEND)."""
    if pw <= 4:
        _d4_run(t, orow, i, e, left, coef, s, pw, d, fw)
    else:
        for k in range(np.uint64(i), np.uint64(e)):
            u = t[k] - left
            acc = 0.0
            for jj in range(pw - 1, d - 1, -1):
                acc = acc * u + coef[s, jj] * fw[jj]
            orow[k] = acc


def _fill_rule(t, orow, i, e, d, mode, anchor, value, slope):  # type: ignore[no-untyped-def]
    """A constant or linear end rule over t[i:e] (sorted, no NaN, all on that side)."""
    if mode == _LINEAR and d == 0 and slope != 0.0:  # (a flat line holds its value, at +-inf too)
        for k in range(np.uint64(i), np.uint64(e)):
            orow[k] = value + slope * (t[k] - anchor)
    else:
        v = value if d == 0 else (slope if (d == 1 and mode == _LINEAR) else 0.0)
        for k in range(np.uint64(i), np.uint64(e)):
            orow[k] = v


def _bez_y_run(orow, lo, hi, d, py0, py1, py2, py3, px1, px2, px3):  # type: ignore[no-untyped-def]
    """orow[lo:hi] holds parameters u: replace them by y(u) or its d-th time derivative, one loop
    per order (a branch on d inside the loop would be if-converted: every order's divisions)."""
    if d == 0:
        for k in range(np.uint64(lo), np.uint64(hi)):
            u = orow[k]
            orow[k] = ((py3 * u + py2) * u + py1) * u + py0
    elif d == 1:
        for k in range(np.uint64(lo), np.uint64(hi)):
            u = orow[k]
            orow[k] = ((py3 * 3 * u + py2 * 2) * u + py1) / ((px3 * 3 * u + px2 * 2) * u + px1)
    elif d == 2:
        for k in range(np.uint64(lo), np.uint64(hi)):
            orow[k] = _bez_y(orow[k], 2, py0, py1, py2, py3, px1, px2, px3)
    else:
        for k in range(np.uint64(lo), np.uint64(hi)):
            orow[k] = _bez_y(orow[k], 3, py0, py1, py2, py3, px1, px2, px3)


def _direct_guess(c1, c2, c3):  # type: ignore[no-untyped-def]
    """The largest residual |s(u(v)) - v| of :func:`_bez_direct`'s guess u(v) at v = (k + 1/2) / 16."""
    m0 = 1.0 / c1
    m1 = 1.0 / (c1 + 2 * c2 + 3 * c3)
    g2 = 3.0 - 2 * m0 - m1
    g3 = m0 + m1 - 2.0
    worst = 0.0
    for k in range(16):
        v = (k + 0.5) / 16
        u = ((g3 * v + g2) * v + m0) * v
        u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
        r = abs(((c3 * u + c2) * u + c1) * u - v)
        worst = r if r > worst else worst
    return worst if worst == worst else np.inf


def _direct_steps(c1, c2, c3):  # type: ignore[no-untyped-def]
    """How many Newton steps the direct solver takes on a segment: from its guess at the points of
    :func:`_direct_guess`, 8 steps of the solver's own arithmetic without a branch (so the loop over
    the points vectorises), per point the number of steps larger than :data:`_DIRECT_TRIAL`; the
    most over the points, at least 2. More than :data:`_DIRECT_MAX`: the node table instead."""
    m0 = 1.0 / c1
    m1 = 1.0 / (c1 + 2 * c2 + 3 * c3)
    g2 = 3.0 - 2 * m0 - m1
    g3 = m0 + m1 - 2.0
    c3x3 = 3 * c3
    c2x2 = 2 * c2
    need = 2
    for k in range(16):
        v = (k + 0.5) / 16
        u = ((g3 * v + g2) * v + m0) * v
        u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
        n = 0
        for _ in range(8):
            rp = 1.0 / ((c3x3 * u + c2x2) * u + c1)
            un = u - (((c3 * u + c2) * u + c1) * u - v) * rp
            n += 0 if abs(un - u) <= _DIRECT_TRIAL else 1
            u = un
        need = n if n > need else need
    return need


def _direct_solver(steps):  # type: ignore[no-untyped-def]
    """The direct solver with ``steps`` Newton steps (a constant of the compiled loop, unrolled)."""

    def direct(t, orow, i, e, coef, s, d, h, c1, c2, c3, i0):  # type: ignore[no-untyped-def]
        """Samples t[i:e], all inside BEZIER segment s (h, c1, c2, c3: :func:`_bez_consts`), where
        the guess below is good (:data:`_DIRECT_GUESS`): one branch-free loop over the run.

        The guess is the cubic Hermite interpolant of u(s) over the whole segment, from what is known
        without solving: u(0) = 0, u(1) = 1, u'(0) = 1 / s'(0) = 1 / c1, u'(1) = 1 / s'(1), clipped to
        [0, 1]; then ``steps`` Newton steps (one division each, not clipped: in [0, 1] s(u) is monotone
        and a step that leaves it fails the test below), and a chord step with the last slope whose
        size decides acceptance, as elsewhere (:data:`_NEWTON_ACCEPT`; the result clipped to [0, 1]).
        s is (t - x0) times 1 / h (within an ulp of the reference's quotient). Compiled with fused
        multiply-adds (``fastmath={"contract"}`` only: no reassociation), which halve the loop's
        floating-point operations. Values (d = 0) are computed in the same loop; a derivative from u
        by :func:`_bez_y_run`. No nodes, no sub-runs. Rejected samples (NaN) are re-solved by the
        reference's iteration. The same loop counts the order violations of t[i:e] in its block
        from t[i0], as :func:`_order_bad` (so that a presumed-sorted block's times are read once).
        Returns (how many samples were rejected, the order violations).
        """
        x0 = coef[s, 0]
        ih = 1.0 / h
        m0 = 1.0 / c1
        m1 = 1.0 / (c1 + 2 * c2 + 3 * c3)
        g2 = 3.0 - 2 * m0 - m1
        g3 = m0 + m1 - 2.0
        c3x3 = 3 * c3
        c2x2 = 2 * c2
        py0 = coef[s, 8]
        py1 = coef[s, 9]
        py2 = coef[s, 10]
        py3 = coef[s, 11]
        values = d == 0
        nbad = 0
        order = 0
        # each time against its predecessor (the first, in t[i - 1]; at i = 0 against itself, and
        # the pairs are counted again below)
        ip = i - 1 if i > 0 else 0
        tx = t[i:e]
        tp = t[ip:ip + (e - i)]
        ox = orow[i:e]
        for k in range(np.uint64(e - i)):
            x = tx[k]
            order += 0 if x >= tp[k] else 1
            v = (x - x0) * ih
            v = 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)
            u = ((g3 * v + g2) * v + m0) * v
            u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
            rp = 1.0
            for _ in range(steps):
                rp = 1.0 / ((c3x3 * u + c2x2) * u + c1)
                u = u - (((c3 * u + c2) * u + c1) * u - v) * rp
            un = u - (((c3 * u + c2) * u + c1) * u - v) * rp
            un = 0.0 if un < 0.0 else (1.0 if un > 1.0 else un)
            ok = abs(un - u) <= _NEWTON_ACCEPT
            w = ((py3 * un + py2) * un + py1) * un + py0 if values else un
            ox[k] = w if ok else _NAN
            nbad += 0 if ok else 1
        if i == 0 or i == i0:  # (the block's first time: NaN is the violation, as _order_bad)
            order = _order_bad(t, i, e, i0) if i == 0 else order - (0 if t[i] >= t[i - 1] else 1) + (
                0 if t[i] == t[i] else 1)
        if not values:
            _bez_y_run(orow, i, e, d, py0, py1, py2, py3, coef[s, 13], coef[s, 14], coef[s, 15])
        if nbad:
            for k in range(i, e):
                if orow[k] != orow[k]:
                    orow[k] = _bez_eval(coef, s, t[k], d)
        return nbad, order

    direct.__name__ = direct.__qualname__ = f"_bez_direct{steps}"  # (distinct names for numba)
    return direct


_bez_direct2 = _direct_solver(2)
_bez_direct3 = _direct_solver(3)
_bez_direct4 = _direct_solver(4)
_bez_direct5 = _direct_solver(5)
_bez_direct6 = _direct_solver(6)
_bez_direct7 = _direct_solver(7)
#: The direct solvers, by their number of steps (2 .. :data:`_DIRECT_MAX`).
_DIRECT = tuple(f"_bez_direct{k}" for k in range(2, _DIRECT_MAX + 1))
#: Compiled with fused multiply-adds (``fastmath={"contract"}``): the direct solvers and their trial.
_FMA = (*_DIRECT, "_direct_steps")


def _bez_run(t, orow, i, e, coef, s, d, nodes, chk, i0):  # type: ignore[no-untyped-def]
    """Samples t[i:e], all inside BEZIER segment s: node table + fixed Newton steps (see top).
    Returns the order violations of t[i:e] in its block from t[i0] (:func:`_order_bad`) when
    ``chk``, else 0 (the direct solvers count them in their loop).

    (Hot loops run over unsigned indices: with signed ones numba must allow for negative
    indices, and LLVM then vectorises the loads and stores as gathers and scatters.)
    """
    x0 = coef[s, 0]
    h, c1, c2, c3 = _bez_consts(x0, coef[s, 1], coef[s, 2], coef[s, 3])
    py0 = coef[s, 8]
    py1 = coef[s, 9]
    py2 = coef[s, 10]
    py3 = coef[s, 11]
    px1 = coef[s, 13]
    px2 = coef[s, 14]
    px3 = coef[s, 15]
    n = e - i
    # min over [0, 1] of x'(u) / h = c1 + 2 c2 u + 3 c3 u^2: near 0 (a near-vertical handle, a
    # cusp in x) the result is ill-conditioned and any other solver would differ from the
    # reference by more than 1e-12: there, the reference's own iteration, sample by sample
    qmin = min(c1, c1 + 2 * c2 + 3 * c3)
    if c3 > 0:
        uv = -c2 / (3 * c3)
        if 0 < uv < 1:
            qmin = min(qmin, c1 - c2 * c2 / (3 * c3))
    if n < 8 or not qmin >= _WELL_CONDITIONED:
        for k in range(i, e):
            orow[k] = _bez_eval(coef, s, t[k], d)
        return _order_bad(t, i, e, i0) if chk else 0
    steps = _direct_steps(c1, c2, c3) if _direct_guess(c1, c2, c3) <= _DIRECT_GUESS * qmin else _DIRECT_MAX + 1
    if steps <= _DIRECT_MAX:
        if steps <= 2:
            order = _bez_direct2(t, orow, i, e, coef, s, d, h, c1, c2, c3, i0)[1]
        elif steps == 3:
            order = _bez_direct3(t, orow, i, e, coef, s, d, h, c1, c2, c3, i0)[1]
        elif steps == 4:
            order = _bez_direct4(t, orow, i, e, coef, s, d, h, c1, c2, c3, i0)[1]
        elif steps == 5:
            order = _bez_direct5(t, orow, i, e, coef, s, d, h, c1, c2, c3, i0)[1]
        elif steps == 6:
            order = _bez_direct6(t, orow, i, e, coef, s, d, h, c1, c2, c3, i0)[1]
        else:
            order = _bez_direct7(t, orow, i, e, coef, s, d, h, c1, c2, c3, i0)[1]
        return order if chk else 0
    # nodes: u at s = q / kn, by fixed Newton steps from u = s (independent: they pipeline);
    # the few that have not settled by then by the safeguarded iteration (they only seed guesses)
    kn = 16 if n >= 512 else (8 if n >= 128 else (4 if n >= 32 else (2 if n >= 16 else 1)))
    w = 1.0 / kn
    c3x3 = 3 * c3
    c2x2 = 2 * c2
    for q in range(kn + 1):
        nodes[q] = _node_u(q * w, c1, c2, c3)
    lo = i
    for q in range(kn):
        # the sub-run of samples with s about in [q w, (q + 1) w) (only the guess depends on it)
        hi = e if q == kn - 1 else _first_ge(t, lo, e, x0 + h * ((q + 1) * w))
        # initial guess: the cubic Hermite interpolant of u(s) over the node interval, in
        # r = (s - q w) / w: u0 + m0 r + g2 r^2 + g3 r^3 with m = w / x'(u) (normalised)
        u0 = nodes[q]
        u1 = nodes[q + 1]
        m0 = w / (c1 + (c2x2 + c3x3 * u0) * u0)
        m1 = w / (c1 + (c2x2 + c3x3 * u1) * u1)
        g2 = 3 * (u1 - u0) - 2 * m0 - m1
        g3 = 2 * (u0 - u1) + m0 + m1
        sq = q * w
        nbad = 0
        if kn >= 16:
            # guess good to ~1e-6: a Newton step, then chord steps with the same slope
            # (e_{n+1} ~ e_n * C e_0): one division per sample
            for k in range(np.uint64(lo), np.uint64(hi)):
                v = (t[k] - x0) / h  # (as the reference: the same s, bit for bit)
                v = 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)
                r = (v - sq) * kn
                u = ((g3 * r + g2) * r + m0) * r + u0
                rp = 1.0 / ((c3x3 * u + c2x2) * u + c1)
                for _ in range(3):
                    u = u - (((c3 * u + c2) * u + c1) * u - v) * rp
                    u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
                un = u - (((c3 * u + c2) * u + c1) * u - v) * rp
                un = 0.0 if un < 0.0 else (1.0 if un > 1.0 else un)
                ok = abs(un - u) <= _NEWTON_ACCEPT
                orow[k] = un if ok else _NAN
                nbad += 0 if ok else 1
        else:
            # coarser guess: a Newton step, the slope again, then chord steps with it
            for k in range(np.uint64(lo), np.uint64(hi)):
                v = (t[k] - x0) / h  # (as the reference: the same s, bit for bit)
                v = 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)
                un, ok = _bez_coarse(v, (v - sq) * kn, u0, m0, g2, g3, c1, c2, c3)
                orow[k] = un if ok else _NAN
                nbad += 0 if ok else 1
        # orow[lo:hi] holds u (NaN: not accepted): y or its derivative, then the rejected samples
        _bez_y_run(orow, lo, hi, d, py0, py1, py2, py3, px1, px2, px3)
        if nbad:
            for k in range(lo, hi):
                if orow[k] != orow[k]:
                    orow[k] = _bez_eval(coef, s, t[k], d)
        lo = hi
    return _order_bad(t, i, e, i0) if chk else 0


def _item(c, i0, i1, srt, chk, inv_dt, t, out, d, ext, breaks, kinds, coef, kv, seg_offsets, bstart, boffs, pw,
          fw, nodes, bnodes, brow, gbuf):  # type: ignore[no-untyped-def]
    """Channel c at times t[i0:i1] into out[c, i0:i1]; sorted times segment by segment (run ends
    guessed as if the times were uniform with 1 / step = ``inv_dt`` > 0, else by galloping).

    ``chk``: the times are only presumed sorted: check every pair on the way (the polynomial
    runs in their own loop, which then reads each time once; every other piece by
    :func:`_order_bad`) and return the number of violations (the caller then evaluates the
    block again as unsorted: whatever was written here is overwritten). Unsorted input cannot
    make this path read or write outside t[i0:i1] and out[c, i0:i1], nor loop without end: every
    search is bounded by its range. Returns 0 when not checking."""
    orow = out[c]
    s0 = seg_offsets[c]
    n = seg_offsets[c + 1] - s0
    b0 = s0 + c
    bo = boffs[c]
    if not srt:
        _random_run(c, i0, i1, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw, bnodes,
                    brow, gbuf)
        return 0
    bad = 0
    t0 = ext[c, _T0]
    t1 = ext[c, _T1]
    ta = t[i0]
    if inv_dt > 0:
        p = _first_ge_u(t, i0, i1, t0, ta, i0, inv_dt)
        q = _first_ge_u(t, p, i1, t1, ta, i0, inv_dt)
    else:
        p = _first_ge(t, i0, i1, t0)
        q = _first_ge(t, p, i1, t1)
    if p > i0:
        mode = int(ext[c, _PRE_MODE])
        if mode == _CONSTANT or mode == _LINEAR:
            _fill_rule(t, orow, i0, p, d, mode, t0, ext[c, _PRE_VALUE], ext[c, _PRE_SLOPE])
        elif mode == _EXTEND and kinds[s0] == _POLY:
            _poly_span(t, orow, i0, p, t0, coef, s0, pw, d, fw)  # the first polynomial, continued
        else:
            _samples(c, i0, p, True, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw)
        if chk:
            bad += _order_bad(t, i0, p, i0)
    if p < q:
        j = _find(breaks, b0, n, t[p], -1, bstart, bo, t0, ext[c, _INV_W])
        i = p
        while i < q:
            # e: the end of the run of samples in segment j (galloping search)
            if j >= n - 1:
                e = q
            elif inv_dt > 0:
                e = _first_ge_u(t, i, q, breaks[b0 + j + 1], ta, i0, inv_dt)
            else:
                right = breaks[b0 + j + 1]
                if t[i] >= right:
                    e = i
                else:
                    lo = i
                    step = 1
                    hi = q
                    while True:
                        nxt = lo + step
                        if nxt >= q:
                            break
                        if t[nxt] >= right:
                            hi = nxt
                            break
                        lo = nxt
                        step *= 2
                    lo += 1
                    while lo < hi:
                        mid = (lo + hi) >> 1
                        if t[mid] < right:
                            lo = mid + 1
                        else:
                            hi = mid
                    e = lo
            if e > i:
                s = s0 + j
                left = breaks[b0 + j]
                if kinds[s] == _POLY and pw <= 4:
                    # the derivative's coefficients, then a loop that vectorises
                    if chk:
                        a0, a1, a2, a3 = _d4(coef, s, pw, d, fw)
                        # the order check in the same loop (one read of the times): each time
                        # against its predecessor, the block's first against itself (NaN)
                        k1 = i
                        if i == i0:
                            bad += 0 if t[i] == t[i] else 1
                            u = t[i] - left
                            orow[i] = ((a3 * u + a2) * u + a1) * u + a0
                            k1 = i + 1
                        if e > k1:
                            tx = t[k1:e]
                            tp = t[k1 - 1:e - 1]
                            ox = orow[k1:e]
                            for k in range(np.uint64(e - k1)):
                                x = tx[k]
                                u = x - left
                                ox[k] = ((a3 * u + a2) * u + a1) * u + a0
                                bad += 0 if x >= tp[k] else 1
                    else:
                        _d4_run(t, orow, i, e, left, coef, s, pw, d, fw)
                elif kinds[s] == _BEZIER:
                    bad += _bez_run(t, orow, i, e, coef, s, d, nodes, chk, i0)  # (it checks the order)
                else:
                    if chk:
                        bad += _order_bad(t, i, e, i0)
                    if kinds[s] == _EASING:
                        right = breaks[b0 + j + 1]
                        for k in range(np.uint64(i), np.uint64(e)):
                            orow[k] = _ease_eval(coef, s, left, right, t[k], d)
                    else:
                        for k in range(np.uint64(i), np.uint64(e)):
                            u = t[k] - left
                            acc = 0.0
                            for jj in range(pw - 1, d - 1, -1):
                                acc = acc * u + coef[s, jj] * fw[jj]
                            orow[k] = acc
                if d == 0:
                    kvs = kv[s]
                    if math.isfinite(kvs):
                        k = i
                        while k < e and t[k] == left:
                            orow[k] = kvs
                            k += 1
            i = e
            j += 1
    if q < i1:
        mode = int(ext[c, _POST_MODE])
        if mode == _CONSTANT or mode == _LINEAR:
            # (at t1 itself a derivative is the last segment's: those few go sample by sample)
            r = q
            if d > 0:
                while r < i1 and t[r] == t1:
                    r += 1
                if r > q:
                    _samples(c, q, r, True, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo,
                             pw, fw)
            _fill_rule(t, orow, r, i1, d, mode, t1, ext[c, _POST_VALUE], ext[c, _POST_SLOPE])
        elif mode == _EXTEND and kinds[s0 + n - 1] == _POLY:
            # the last polynomial, continued (at t1 too: EXTEND has no post value)
            _poly_span(t, orow, q, i1, breaks[b0 + n - 1], coef, s0 + n - 1, pw, d, fw)
        else:
            _samples(c, q, i1, True, t, orow, d, ext, breaks, kinds, coef, kv, s0, n, b0, bstart, bo, pw, fw)
        if chk:
            bad += _order_bad(t, q, i1, i0)
    return bad


def _drive(t, out, d, ext, breaks, kinds, coef, kv, seg_offsets, bstart, boffs, pw, bnodes, brow, c0, c1, i0, i1,
           chunk):  # type: ignore[no-untyped-def]
    """Channels c0..c1 at times t[i0:i1] into out: blocks of ``chunk`` times, each evaluated for
    every channel, sorted or not.

    A block that a few spread checks do not find unsorted (:func:`_probe_unsorted`) is presumed
    sorted: its first channel takes the sorted path checking every pair as it reads the times
    (so that sorted times are read once, not once for a check and again for the values); if it
    finds the block unsorted after all, that channel is evaluated again as unsorted, and so are
    the others. The other channels take the order found."""
    fw = _fall_weights(pw, d)
    nodes = np.empty(17)
    # scratch of the grouped random-time path (_grouped), made by the first unsorted block that
    # can use it
    gbuf = (np.empty(0, np.int32), np.empty(0, np.int32), np.empty(0), np.empty(0))
    for j0 in range(i0, i1, chunk):
        j1 = min(i1, j0 + chunk)
        srt = not _probe_unsorted(t, j0, j1)
        inv_dt = 0.0
        if srt and j1 - j0 > 1 and t[j1 - 1] > t[j0]:
            inv_dt = (j1 - j0 - 1) / (t[j1 - 1] - t[j0])
        ca = c0
        if srt and c0 < c1:
            if _item(c0, j0, j1, True, True, inv_dt, t, out, d, ext, breaks, kinds, coef, kv, seg_offsets, bstart,
                     boffs, pw, fw, nodes, bnodes, brow, gbuf) == 0:
                ca = c0 + 1
            else:
                srt = False  # (and channel c0 again, below)
        if not srt and j1 - j0 >= _GROUP_MIN and gbuf[2].shape[0] == 0:
            g = min(j1 - j0, _GROUP_BLOCK)
            gbuf = (np.empty(g, np.int32), np.empty(g, np.int32), np.empty(g), np.empty(g))
        for c in range(ca, c1):
            _item(c, j0, j1, srt, False, inv_dt, t, out, d, ext, breaks, kinds, coef, kv, seg_offsets, bstart,
                  boffs, pw, fw, nodes, bnodes, brow, gbuf)


def _scalar(pk, x, d):  # type: ignore[no-untyped-def]
    """One channel packed in one array (see _pack_scalar) at one time; holds the GIL (it uses
    the array's last two slots as the sample's input and output)."""
    n = int(pk[0])
    w = int(pk[1])
    pw = int(pk[2])
    o = 3 + max(pw, 1)
    fw = pk[3:o]
    ext = pk[o:o + _NEXT].reshape((1, _NEXT))
    o += _NEXT
    breaks = pk[o:o + n + 1]
    o += n + 1
    kinds = pk[o:o + n]
    o += n
    kv = pk[o:o + n]
    o += n
    bstart = pk[o:o + 2 * n + 1]
    o += 2 * n + 1
    coef = pk[o:o + n * w].reshape((n, w))
    o += n * w
    io = pk[o:o + 2]
    io[0] = x
    if d > 0:
        fw = _fall_weights(pw, d)
    _samples(0, 0, 1, False, io, io[1:], d, ext, breaks, kinds, coef, kv, 0, n, 0, bstart, 0, pw, fw)
    return io[1]


_HELPERS = ("_node_u", "_bez_node_solve", "_bez_y01", "_bez_coarse", "_chords", "_quarter", "_find", "_first_ge",
            "_first_ge_u", "_probe_unsorted", "_order_bad", "_fall_weights", "_newton_ref", "_bez_consts", "_bez_y",
            "_bez_eval", "_bounce_out", "_g_in", "_g_ease", "_elastic", "_ease_eval", "_map", "_samples", "_grouped",
            "_rows_buckets", "_rows_build", "_rows_lookup", "_random_run", "_bez_random", "_d4", "_d4_run",
            "_poly_span", "_fill_rule", "_bez_y_run", "_direct_guess", "_direct_steps", *_DIRECT, "_bez_run", "_item")
#: Helpers numba inlines into their callers (its IR, ``inline="always"``): the per-sample pieces
#: of the hot loops, which LLVM then sees whole.
_INLINE = ("_node_u", "_bez_node_solve", "_bez_y01", "_bez_coarse", "_chords", "_quarter", "_find", "_d4", "_d4_run")


# ------------------------------------------------------------------------------------------------
# loading
# ------------------------------------------------------------------------------------------------


class _State:
    loaded = False
    failed: str | None = None
    load_seconds = 0.0
    numpy_seconds = 0.0
    drive: Any = None
    pool: Any = None
    pool_pid = 0
    serial_until = 0.0  # perf_counter time before which calls run on the calling thread only
    backoff = 0.05
    scalar: Any = None
    buckets: Any = None
    nodes: Any = None
    tridiagonal: Any = None  # motioncurves.tridiagonal's batch of Thomas solves, compiled
    threads = 1
    # loading (see "When the kernels load" in docs/performance.md)
    phase = "idle"  # idle -> probing -> loading (from the cache) | compiling -> ready | failed
    cache: str | None = None  # the directory holding the compiled code; None: compiled in memory
    compiled = False  # True when this process (or its compile child) compiled them
    compile_child: Any = None  # the Popen of the background compile, if one was started
    waited = False  # True when another process held the compile lock and this one waited for it
    thread: threading.Thread | None = None
    probed = threading.Event()  # set once the phase after "probing" is known
    done = threading.Event()  # set when loading ended (ready or failed)
    start_pending = False  # a call asked for the load: start it when its numpy path is done


_LOAD_LOCK = threading.Lock()

#: Held by the background load while it imports numba (which imports llvmlite, scipy and
#: subprocess: native libraries opened by the dynamic loader), and by motioncurves' first import
#: of usd-core (:func:`motioncurves.io._tf.import_pxr`), whose C++ initialisers call back into
#: Python while the loader's lock is held. Both at once in two threads deadlock (one holds the
#: loader's lock and waits for the GIL, the other the reverse): a ``sample`` call (which starts
#: the load) followed by a first USD read hung in 8 of 10 fresh processes.
NATIVE_IMPORT_LOCK = threading.RLock()
_log = logging.getLogger("motioncurves.kernels")

#: The entry points numba compiles (and caches); the helpers are compiled into them. The last
#: is :mod:`motioncurves.tridiagonal`'s loop (its source stays beside the numpy sweep it mirrors).
_ENTRIES = ("_drive", "_scalar", "_build_buckets", "_build_nodes", "_tridiagonal")


def enabled() -> bool:
    """False when ``MOTIONCURVES_KERNELS=0`` (or numba's JIT is disabled)."""
    return os.environ.get("MOTIONCURVES_KERNELS", "auto").strip().lower() not in ("0", "off", "false", "no")


def start() -> None:
    """Start loading the kernels in the background (a daemon thread) and return at once.

    Idempotent. Where the compiled code is in the cache, the thread loads it (0.3-0.8 s);
    otherwise a child process compiles it into the cache (once per installation; the calling
    process keeps working, its numpy path unslowed, and the child finishes even if this process
    exits first) and the thread then loads it; with no writable cache location at all it
    compiles in this process, in memory. Meanwhile every call takes the numpy path.
    """
    if _State.phase != "idle" or not enabled():
        return
    with _LOAD_LOCK:
        if _State.phase != "idle":
            return
        _State.phase = "probing"
        th = threading.Thread(target=_load_quietly, args=(True,), name="motioncurves-kernels-load", daemon=True)
        _State.thread = th
    th.start()


def load(timeout: float | None = None) -> bool:
    """Load the kernels now (compile them if need be) and wait; True when they are available.

    Idempotent and thread safe; joins a background load already under way. The time loading
    took is :func:`stats`\\ ``()["load_seconds"]``. ``timeout``: give up waiting after this many
    seconds (the load goes on in the background) and return False.
    """
    if _State.loaded:
        return True
    if _State.failed is not None or not enabled():
        return False
    run_here = False
    with _LOAD_LOCK:
        if _State.phase == "idle":
            _State.phase = "probing"
            run_here = True
    if run_here:
        _load_quietly(False)
    else:
        _State.done.wait(timeout)
    return _State.loaded


def _load_quietly(background: bool) -> None:
    start_time = time.perf_counter()
    try:
        _compile(background)
    except Exception as e:  # pragma: no cover - depends on the installation
        first = str(e).strip().splitlines()[0] if str(e).strip() else ""
        _State.failed = f"{type(e).__name__}: {first}"[:300]
        _State.phase = "failed"
        _log.debug("compiled kernels unavailable: %s", _State.failed)
    else:
        _State.load_seconds = time.perf_counter() - start_time
        _State.phase = "ready"
        _State.loaded = True
        _log.debug("kernels ready in %.2f s (%s)", _State.load_seconds,
                   "compiled" if _State.compiled else "from the cache")
    finally:
        _State.probed.set()
        _State.done.set()


def _signatures(numba: Any) -> dict[str, Any]:
    f8, i8 = numba.float64, numba.int64

    def ro(dtype: Any, ndim: int = 1, layout: str = "C") -> Any:  # the tables' arrays are read-only
        return numba.types.Array(dtype, ndim, layout, readonly=True)

    # tridiagonal's arguments are any float64/int64 arrays (a writeable or contiguous one
    # converts to these types: no second compile)
    tri = numba.void(ro(f8, 1, "A"), ro(f8, 1, "A"), ro(f8, 1, "A"), ro(f8, 2, "A"), f8[:, :], ro(i8, 1, "A"),
                     ro(i8, 1, "A"))

    return {"_drive": numba.void(ro(f8), f8[:, ::1], i8, f8[:, ::1], ro(f8), ro(numba.int8), ro(f8, 2),
                                 ro(f8), ro(i8), i8[::1], i8[::1], i8, f8[:, ::1], i8[::1], i8, i8, i8, i8, i8),
            "_scalar": f8(f8[::1], f8, i8),
            "_build_nodes": numba.void(ro(f8, 2), i8[::1], f8[:, ::1]),
            "_build_buckets": numba.void(ro(f8), ro(i8), i8[::1], i8[::1]),
            "_tridiagonal": tri}


def _dispatchers(numba: Any) -> tuple[dict[str, Any], str | None]:
    """The helpers jitted (module globals, so that the entry points call them compiled) and the
    entry points as lazy dispatchers with their on-disk cache attached: ({name: dispatcher},
    cache directory or None when there is no usable location: compile in memory)."""
    from . import extrapolation as ex
    from . import piecewise as pw
    from . import tridiagonal

    if getattr(numba.config, "DISABLE_JIT", False):
        raise RuntimeError("numba's JIT is disabled (NUMBA_DISABLE_JIT)")
    codes = (pw.POLY, pw.BEZIER, pw.EASING, ex.CONSTANT, ex.LINEAR, ex.CYCLE, ex.CYCLE_OFFSET, ex.OSCILLATE,
             ex.EXTEND, ex.SEAM_NEAR, ex.SEAM_FAR, ex.SEAM_START)
    if codes != (_POLY, _BEZIER, _EASING, _CONSTANT, _LINEAR, _CYCLE, _CYCLE_OFFSET, _OSCILLATE, _EXTEND,
                 _SEAM_NEAR, _SEAM_FAR, _SEAM_START) or ex.FAR_SNAP != _FAR_SNAP:
        raise RuntimeError("engine codes changed: update motioncurves._kernels")
    g = globals()
    opts: dict[str, Any] = {"error_model": "numpy", "nogil": True}
    for name in _HELPERS:
        if not isinstance(g[name], numba.core.registry.CPUDispatcher):
            more = {"inline": "always"} if name in _INLINE else ({"fastmath": {"contract"}} if name in _FMA else {})
            g[name] = numba.njit(**opts, **more)(g[name])
    disps = {"_drive": numba.njit(**opts)(_drive), "_scalar": numba.njit(error_model="numpy")(_scalar),
             "_build_buckets": numba.njit(**opts)(_build_buckets), "_build_nodes": numba.njit(**opts)(_build_nodes),
             "_tridiagonal": numba.njit(**opts)(tridiagonal._systems_kernel)}
    where: str | None = None
    try:
        from ._kernel_cache import function_cache

        for d in disps.values():
            d._cache = function_cache(d.py_func)
        where = disps["_drive"]._cache._cache_path
    except Exception as e:  # no writable (or warm read-only) location: compile in memory
        from numba.core.caching import NullCache

        for d in disps.values():
            d._cache = NullCache()
        _log.debug("no cache location for the kernels (%s): compiling in memory", e)
    return disps, where


def _cached(disps: dict[str, Any], sigs: dict[str, Any]) -> bool:
    """Is every entry point's compiled code in its cache (fresh for this source)? Reads the
    cache's index only (numba's own key and index; False when anything about it is unexpected)."""
    try:
        for name, d in disps.items():
            d.targetctx.refresh()
            key = d._cache._index_key(sigs[name], d.targetctx.codegen())
            if key not in d._cache._cache_file._load_index():
                return False
        return True
    except Exception:
        return False


def _guarded_cached(disps: dict[str, Any], sigs: dict[str, Any]) -> bool:
    with NATIVE_IMPORT_LOCK:
        return _cached(disps, sigs)


def _compile(background: bool) -> None:
    with NATIVE_IMPORT_LOCK:  # every native library the load opens, opened before it is let go
        import subprocess  # noqa: F401  (for _compile_in_child)

        import numba

        disps, where = _dispatchers(numba)
        sigs = _signatures(numba)
        _State.cache = where
        warm = where is not None and _cached(disps, sigs)  # refreshes numba's typing: native imports
    writable = where is not None and os.access(where, os.W_OK)
    _State.phase = "loading" if warm else "compiling"
    _State.probed.set()
    if not warm:
        _State.compiled = True
        if background and writable:
            _log.info("compiling the evaluation kernels in the background, once per installation "
                      "(about 10-20 s; `motioncurves warmup` does it ahead of time)")
            _compile_in_child(where)  # type: ignore[arg-type]
        elif background:
            _log.info("compiling the evaluation kernels in the background, in memory (no writable "
                      "cache location; set NUMBA_CACHE_DIR to keep them)")
    with _compile_lock(where if (writable and not warm) else None) as waited:
        if waited and _guarded_cached(disps, sigs):  # the process we waited for compiled them: load them
            _State.compiled = False
            _State.phase = "loading"
        elif not warm and not background:
            _log.info("compiling the evaluation kernels now, once per installation (about 10-20 s of CPU, "
                      "minutes on a busy machine; `motioncurves warmup` does it ahead of time)" if writable else
                      "compiling the evaluation kernels now, in memory (no writable cache location: once per "
                      "process; set NUMBA_CACHE_DIR to keep them)")
        # loading (or compiling) opens native libraries too (scipy.linalg's, cffi's, cmath: 20
        # extension modules numba's typing imports lazily), so it holds the import lock as well: a
        # first USD import beside it deadlocked (CI of a59712c, a read 0.25 s after start()). A
        # USD import waits for it: 0.6 s from a warm cache, the compile itself when compiling in
        # memory (no writable cache); never for another process's compile (the lock above).
        with NATIVE_IMPORT_LOCK:
            for name, d in disps.items():
                d.compile(sigs[name])
                # these signatures only: a call whose argument types differ (a writeable array for a
                # read-only one) is converted to them, never compiled anew in the foreground (each
                # such compile took 10-20 s, minutes on a busy machine, inside some user's call)
                d.disable_compile()
    _State.drive = disps["_drive"]
    _State.scalar = disps["_scalar"]
    _State.buckets = disps["_build_buckets"]
    _State.nodes = disps["_build_nodes"]
    _State.tridiagonal = disps["_tridiagonal"]
    _State.threads = _threads()


class _compile_lock:
    """An exclusive lock on the cache directory while compiling into it, so that processes
    starting together (batch workers) compile once: the others then load from the cache."""

    def __init__(self, where: str | None) -> None:
        self.where = where
        self.fd: int | None = None

    def __enter__(self) -> bool:
        """Take the lock; True when another process held it (this one waited for it)."""
        if self.where is None:
            return False
        try:
            import fcntl

            self.fd = os.open(os.path.join(self.where, "motioncurves-kernels.lock"), os.O_RDWR | os.O_CREAT, 0o600)
            try:
                fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                return False
            except BlockingIOError:
                _log.info("waiting for another process that is compiling the evaluation kernels into %s",
                          self.where)
                _State.waited = True
                fcntl.flock(self.fd, fcntl.LOCK_EX)
                return True
        except (ImportError, OSError):  # pragma: no cover - not POSIX, or the lock file refused
            self.fd = None
            return False

    def __exit__(self, *exc: object) -> None:
        if self.fd is not None:
            os.close(self.fd)  # (closing releases the lock)


def _compile_in_child(where: str) -> None:
    """Compile the kernels into the cache in a child process and wait for it (this thread only).

    The child is its own session, so it finishes (and fills the cache for the next process) even
    when this process exits or is interrupted first. It imports this very package (the parent
    directory of this file first on its path), so that it compiles the same source.
    """
    import subprocess
    import sys

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    code = f"import sys; sys.path.insert(0, {root!r}); from motioncurves import _kernels; _kernels._child()"
    try:
        proc = subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True, close_fds=True)
    except OSError as e:  # pragma: no cover - cannot start a process: compile here instead
        _log.debug("cannot start the compile process (%s): compiling in this process", e)
        return
    _State.compile_child = proc
    proc.wait()
    if proc.returncode != 0:  # pragma: no cover - then this process compiles (or fails) itself
        _log.debug("the compile process exited with %s: compiling in this process", proc.returncode)


def _child() -> None:
    """The compile child's work: compile into the cache (under the cache directory's lock)."""
    import numba

    disps, where = _dispatchers(numba)
    if where is None:
        raise SystemExit(3)
    sigs = _signatures(numba)
    with _compile_lock(where):
        for name, d in disps.items():
            d.compile(sigs[name])


def stats() -> dict[str, Any]:
    """Whether the kernels are loaded, why not, where their compiled code lives and what loading
    them cost. ``phase``: idle, probing, loading (from the cache), compiling, ready or failed;
    ``waited``: another process was compiling them into the same cache and this one waited for it."""
    child = _State.compile_child
    return {"enabled": enabled(), "loaded": _State.loaded, "failed": _State.failed, "phase": _State.phase,
            "cache": _State.cache, "compiled": _State.compiled,
            "compile_pid": None if child is None else child.pid, "waited": _State.waited,
            "load_seconds": _State.load_seconds, "numpy_seconds": _State.numpy_seconds,
            "threads": _State.threads}


def note_numpy_seconds(seconds: float) -> None:
    """``evaluate(fast=None)`` reports the time its numpy path took (see LOAD_SECONDS); the
    background load a call asked for starts here, once that call is done (so that importing
    numba does not compete with it for the GIL)."""
    _State.numpy_seconds += seconds
    if _State.start_pending or _State.numpy_seconds >= LOAD_SECONDS:
        _State.start_pending = False
        start()


def _want(work: int, required: bool) -> bool:
    """Decide, once for a whole call, whether it runs in the kernels (loading them if need be).

    ``required`` (``fast=True``): load them now and wait. Otherwise start loading them in the
    background once a call has :data:`LOAD_WORK` samples or the numpy path has taken
    :data:`LOAD_SECONDS`, and use the numpy path until they are ready; a call of
    :data:`WAIT_WORK` samples or more waits for them when they come from the cache (about what
    the numpy path would take), never for a compile.
    """
    return _decide(work >= LOAD_WORK, work >= WAIT_WORK, required)


def serves(seconds: float) -> bool:
    """The same decision for another module's compiled loop (:data:`_State` holds it), for a
    call whose numpy path is estimated to take ``seconds``: True when the kernels are loaded;
    else the load starts in the background (at :data:`LOAD_CALL_SECONDS`, once the caller has
    reported its numpy time to :func:`note_numpy_seconds`) and the numpy path serves; from
    :data:`WAIT_SECONDS` on the call waits for kernels that load from the cache, never for a
    compile. ``motioncurves.tridiagonal`` decides its large solves here.
    """
    return _decide(seconds >= LOAD_CALL_SECONDS, seconds >= WAIT_SECONDS, False)


def _decide(large: bool, huge: bool, required: bool) -> bool:
    if not enabled():
        if required:
            raise RuntimeError("compiled kernels are disabled (MOTIONCURVES_KERNELS=0)")
        return False
    if _State.loaded:
        return True
    if required:
        if not load():
            raise RuntimeError(f"compiled kernels are not available: {_State.failed}")
        return True
    if _State.failed is not None:
        return False
    if large or _State.numpy_seconds >= LOAD_SECONDS:
        if not huge:
            _State.start_pending = True  # started when this call's numpy path is done
            return _State.loaded
        start()
        _State.probed.wait(5.0)
        if _State.phase == "loading":
            return load(timeout=5.0)
    return _State.loaded


# ------------------------------------------------------------------------------------------------
# per-table preparation (cached in table.extras)
# ------------------------------------------------------------------------------------------------


class _Prep:
    """A table's arrays as the kernels take them (``tb``), and what the dispatch needs."""

    __slots__ = ("tb", "skip", "any_run", "n_channels", "want_nodes")

    def __init__(self, table: Any) -> None:
        seg_offsets = np.ascontiguousarray(table.seg_offsets, dtype=np.int64)
        breaks = np.ascontiguousarray(table.breaks, dtype=np.float64)
        kinds = np.ascontiguousarray(table.kinds, dtype=np.int8)
        coef = np.ascontiguousarray(table.coef, dtype=np.float64)
        if coef.ndim != 2:
            coef = coef.reshape(len(kinds), -1)
        C = len(seg_offsets) - 1
        counts = np.diff(seg_offsets)
        boff = seg_offsets + np.arange(C + 1)
        t0 = breaks[boff[:-1]]
        t1 = breaks[boff[1:] - 1]
        ext = np.zeros((C, _NEXT))
        ext[:, _T0] = t0
        ext[:, _T1] = t1
        for col, name in ((_PRE_MODE, "pre_mode"), (_POST_MODE, "post_mode"), (_PRE_VALUE, "pre_value"),
                          (_POST_VALUE, "post_value"), (_PRE_SLOPE, "pre_slope"), (_POST_SLOPE, "post_slope"),
                          (_PRE_COUNT, "pre_count"), (_POST_COUNT, "post_count"), (_PRE_BEYOND, "pre_beyond"),
                          (_POST_BEYOND, "post_beyond"), (_DELTA, "cycle_delta")):
            ext[:, col] = np.asarray(getattr(table, name), dtype=np.float64)
        pre_delta = getattr(table, "pre_cycle_delta", None)
        ext[:, _PRE_DELTA] = ext[:, _DELTA] if pre_delta is None else np.asarray(pre_delta, dtype=np.float64)
        ext[:, _PRE_SEAM] = table.seams("pre")
        ext[:, _POST_SEAM] = table.seams("post")
        starts = seg_offsets[:-1]
        has_bez = np.maximum.reduceat((kinds == _BEZIER).astype(np.int8), starts) > 0

        ext[:, _INV_W] = 2 * counts / (t1 - t0)
        # bucket tables: 2 n + 1 entries per channel
        boffs = np.concatenate([[0], np.cumsum(2 * counts + 1)]).astype(np.int64)
        bstart = np.zeros(int(boffs[-1]), dtype=np.int64)
        _State.buckets(breaks, seg_offsets, boffs, bstart)
        kvt = np.asarray(table.knot_values, dtype=np.float64)
        no_kv = ~np.isfinite(kvt) if len(kvt) == len(kinds) else np.ones(len(kinds), bool)
        bez_fast = (kinds == _BEZIER) & no_kv & _well_conditioned(coef, kinds)
        fast = _fast_buckets(bstart, boffs, seg_offsets, (kinds == _POLY) & no_kv)
        bfast = _fast_buckets(bstart, boffs, seg_offsets, bez_fast)
        bstart = np.concatenate([bstart, fast, bfast])
        # per channel: the fraction of its buckets that take _random_run's one-comparison path
        # (polynomial segments) or _bez_random's (Bezier segments)
        nbk = (2 * counts + 1).astype(np.float64)
        ext[:, _FLAGS] = np.add.reduceat((fast >= 0).astype(np.float64), boffs[:-1]) / nbk
        ext[:, _BFLAGS] = np.add.reduceat((bfast >= 0).astype(np.float64), boffs[:-1]) / nbk
        brow = np.where(bez_fast, np.cumsum(bez_fast) - 1, -1).astype(np.int64)
        poly = kinds == _POLY
        pw = 1
        if poly.any():
            nz = np.flatnonzero(np.any(coef[poly] != 0, axis=0))
            pw = int(nz[-1]) + 1 if len(nz) else 1
        if has_bez.any():
            # kernel rows: columns 8..15 of a Bezier row are the reference's power coefficients
            from .piecewise import _bezier_power

            wide = np.zeros((len(kinds), max(coef.shape[1], 16)))
            wide[:, :coef.shape[1]] = coef
            bez = np.flatnonzero(kinds == _BEZIER)
            wide[bez, 8:12] = _bezier_power(coef[bez, 4:8])
            wide[bez, 12:16] = _bezier_power(coef[bez, 0:4])
            wide.flags.writeable = False  # (the kernels' signatures take the tables read-only)
            coef = wide
        kv = np.ascontiguousarray(table.knot_values, dtype=np.float64)
        # the kernels' arguments; the Bezier node rows are made by the first call with unsorted times
        self.tb = (ext, breaks, kinds, coef, kv, seg_offsets, bstart, boffs, pw, np.zeros((0, _BW)), brow)
        self.want_nodes = bool(bez_fast.any())  # (_grouped uses them in any channel)
        self.skip = np.zeros(0, np.int64)  # (every channel runs in the kernels, easing ones too)
        self.any_run = C > 0
        self.n_channels = C


def _well_conditioned(coef: np.ndarray, kinds: np.ndarray) -> np.ndarray:
    """Per segment: a Bezier row whose min over [0, 1] of x'(u) / (x3 - x0) is at least
    :data:`_WELL_CONDITIONED` (as :func:`_bez_run` decides, vectorised; False for other kinds)."""
    ok = np.zeros(len(kinds), bool)
    bez = np.flatnonzero(kinds == _BEZIER)
    if len(bez) == 0:
        return ok
    x = coef[bez, 0:4]
    with np.errstate(divide="ignore", invalid="ignore"):
        h = x[:, 3] - x[:, 0]
        a = (x[:, 1] - x[:, 0]) / h
        b = (x[:, 2] - x[:, 0]) / h
        c1, c2, c3 = 3 * a, 3 * b - 6 * a, 1 + 3 * a - 3 * b
        qmin = np.minimum(c1, c1 + 2 * c2 + 3 * c3)
        uv = -c2 / (3 * c3)
        inner = (c3 > 0) & (uv > 0) & (uv < 1)
        qmin = np.where(inner, np.minimum(qmin, c1 - c2 * c2 / (3 * c3)), qmin)
    ok[bez] = qmin >= _WELL_CONDITIONED
    return ok


def _fast_buckets(bstart: np.ndarray, boffs: np.ndarray, seg_offsets: np.ndarray, plain: np.ndarray) -> np.ndarray:
    """The second (or third) part of ``bstart`` (see :func:`_random_run`, :func:`_bez_random`):
    per bucket its first segment lo, or -1 - lo unless the bucket holds at most one breakpoint
    and lo and lo + 1 (within the channel) are ``plain`` (polynomial segments without knot
    values; for the third part well-conditioned Bezier segments without knot values).
    Vectorised over every bucket."""
    L = len(bstart)
    nbk = np.diff(boffs)  # 2 n + 1 per channel
    chan = np.repeat(np.arange(len(nbk)), nbk)
    local = np.arange(L) - np.repeat(boffs[:-1], nbk)
    is_last = local == nbk[chan] - 1  # the closing entry of each channel (never a bucket)
    nxt = np.where(is_last, bstart, np.roll(bstart, -1))
    lo = bstart
    n = np.diff(seg_offsets)[chan]
    s_lo = seg_offsets[:-1][chan] + lo
    s_hi = seg_offsets[:-1][chan] + np.minimum(lo + 1, n - 1)
    ok = (nxt <= lo + 1) & plain[s_lo] & plain[s_hi] & ~is_last
    return np.where(ok, lo, -1 - lo).astype(np.int64)


def _nodes(p: _Prep, t: np.ndarray) -> None:
    """Give ``p`` its Bezier node rows once a call has unsorted times (see :func:`_bez_random`):
    times in which one of :data:`_NODE_PROBES` neighbouring pairs spread over them is out of order
    (random times, almost surely). Not a pass over all the times, which cost every sorted call of a
    Bezier table ~0.5 ms per 10^6 (15 % of the call): times sorted but for a few pairs may get no
    node rows, and their unsorted blocks' Bezier samples then take the per-sample path (the same
    values, slower)."""
    if not p.want_nodes or len(t) < 64:
        return
    k = np.linspace(0, len(t) - 2, min(_NODE_PROBES, len(t) - 1)).astype(np.intp)
    if not bool(np.any(t[k + 1] < t[k])):
        return
    tb = p.tb
    brow = tb[10]
    bnodes = np.zeros((int(brow.max()) + 1, _BW))
    _State.nodes(tb[3], brow, bnodes)
    p.tb = (*tb[:9], bnodes, brow)
    p.want_nodes = False


def _prep(table: Any) -> _Prep:
    p = table.extras.get("_kernels_prep")
    if p is None:
        p = _Prep(table)
        table.extras["_kernels_prep"] = p
    return p  # type: ignore[no-any-return]


# ------------------------------------------------------------------------------------------------
# entry points
# ------------------------------------------------------------------------------------------------


def _threads() -> int:
    env = os.environ.get("MOTIONCURVES_THREADS", "").strip()
    if env.isdigit():
        return max(1, int(env))
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


class _Job:
    """Tasks shared by the calling thread and pool threads.

    Each thread takes the next task until none is left; the caller then waits only for the
    tasks that were started. A pool thread that wakes up late (its core busy with another
    process) finds nothing left and costs nothing: a parallel call is never slower than a serial
    one by more than the hand-off, unlike a fork-join parallel loop, whose barrier waits for every
    worker to be scheduled (milliseconds on a loaded machine).
    """

    __slots__ = ("args", "tasks", "next", "running", "cond", "error")

    def __init__(self, args: tuple[Any, ...], tasks: list[tuple[int, int, int, int]]) -> None:
        self.args = args
        self.tasks = tasks
        self.next = 0
        self.running = 0
        self.cond = threading.Condition()
        self.error: BaseException | None = None

    def work(self) -> None:
        drive = _State.drive
        while True:
            with self.cond:
                if self.next >= len(self.tasks) or self.error is not None:
                    return
                task = self.tasks[self.next]
                self.next += 1
                self.running += 1
            try:
                drive(*self.args, *task, TIME_BLOCK)
            except BaseException as e:  # pragma: no cover - the kernels do not raise
                with self.cond:
                    self.error = e
            finally:
                with self.cond:
                    self.running -= 1
                    self.cond.notify_all()

    def run(self, pool: Any, helpers: int) -> None:
        start = time.perf_counter()
        for _ in range(helpers):
            pool.submit(self.work)
        self.work()
        mine = time.perf_counter()
        with self.cond:
            while self.running:
                self.cond.wait()
        late = time.perf_counter() - mine
        # a helper that took a task and was then preempted (the machine busy with other
        # processes) made us wait: run serially for a while (doubling while it recurs)
        if late > max(0.25 * (mine - start), 2e-4):
            _State.serial_until = time.perf_counter() + _State.backoff
            _State.backoff = min(2.0 * _State.backoff, 5.0)
        else:
            _State.backoff = max(0.5 * _State.backoff, 0.05)
        if self.error is not None:  # pragma: no cover
            raise self.error


def _pool() -> Any:
    pid = os.getpid()
    if _State.pool is None or _State.pool_pid != pid:
        from concurrent.futures import ThreadPoolExecutor

        _State.pool = ThreadPoolExecutor(max_workers=max(1, _State.threads - 1),
                                         thread_name_prefix="motioncurves-kernels")
        _State.pool_pid = pid
    return _State.pool


def _tasks(C: int, m: int, nth: int) -> list[tuple[int, int, int, int]]:
    """Split C channels x m times into about 8 tasks per thread (channel blocks, or time blocks
    of at least 8192 samples when there are few channels)."""
    want = 8 * nth
    if C >= want:
        edges = np.linspace(0, C, want + 1).astype(np.int64)
        return [(int(a), int(b), 0, m) for a, b in zip(edges[:-1], edges[1:], strict=True) if b > a]
    pieces = max(1, min(-(-want // C), m // 8192))
    edges = np.linspace(0, m, pieces + 1).astype(np.int64)
    return [(c, c + 1, int(a), int(b)) for c in range(C) for a, b in zip(edges[:-1], edges[1:], strict=True)
            if b > a]


def evaluate_into(table: Any, t: np.ndarray, derivative: int, out: np.ndarray,
                  required: bool = False) -> bool:
    """Fill ``out`` (C, m) with every channel of ``table`` at ``t`` (m,); False: not done here.

    ``t`` must be contiguous float64 and ``derivative`` valid (``evaluate`` checks both).
    """
    C, m = out.shape
    if not _want(C * m, required):
        return False
    p = _prep(table)
    d = int(derivative)
    if p.want_nodes:
        _nodes(p, t)
    if p.any_run:
        target = out if out.flags.c_contiguous else np.empty((C, m))
        tr = t.view()
        tr.flags.writeable = False  # (the type of the compiled signature: no other is ever compiled)
        args = (tr, target, d, *p.tb)
        nth = _State.threads
        if C * m < PARALLEL_WORK or nth == 1 or time.perf_counter() < _State.serial_until:
            _State.drive(*args, 0, C, 0, m, TIME_BLOCK)
        else:
            tasks = _tasks(C, m, nth)
            if len(tasks) == 1:
                _State.drive(*args, *tasks[0], TIME_BLOCK)
            else:
                _Job(args, tasks).run(_pool(), nth - 1)
        if target is not out:
            out[...] = target
    if len(p.skip):
        from .piecewise import CHUNK, _evaluate_pairs

        for c in p.skip:
            for i0 in range(0, m, CHUNK):
                tt = t[i0:i0 + CHUNK]
                out[c, i0:i0 + CHUNK] = _evaluate_pairs(table, np.full(len(tt), c, np.int64), tt, d)
    return True


class _Scalar(functools.partial):  # type: ignore[type-arg]
    """``f(time, derivative)`` for one channel: the compiled scalar kernel bound to its data."""

    def __reduce__(self) -> tuple[Any, ...]:
        return _rebuild_scalar, (self.args[0],)


def _rebuild_scalar(pk: np.ndarray) -> None:
    """Unpickled as None: ``scalar_evaluator`` rebuilds it on the first scalar call (so that
    unpickling never loads the kernels)."""
    return None


def _pack_scalar(p: _Prep) -> np.ndarray:
    """One channel's arrays in one float64 array (the layout ``_scalar`` unpacks), plus two
    slots for the sample's time and value."""
    ext, breaks, kinds, coef, kv, seg_offsets, bstart, boffs, pw = p.tb[:9]
    n, w = coef.shape
    return np.concatenate([np.array([n, w, pw], dtype=np.float64), np.ones(max(pw, 1)), ext[0], breaks,
                           kinds.astype(np.float64), kv, bstart[:len(bstart) // 3].astype(np.float64), coef.ravel(),
                           np.zeros(2)])


def scalar_evaluator(table: Any) -> Any:
    """A fast ``f(time, derivative)`` for a one-channel table, False if there is none for it,
    None if there is none yet (the kernels are not loaded; the call counts towards loading them).

    The result is cached in ``table.extras["scalar"]`` (except None). ``f`` takes a float time
    and a derivative order 0..3 and returns a float, as ``evaluate`` would.
    """
    ex = table.extras
    sc = ex.get("scalar")
    if sc is not None:
        return sc
    if not _State.loaded and not _want(1, False):
        return False if (_State.failed is not None or not enabled()) else None
    p = _prep(table)
    if table.n_channels != 1 or len(p.skip):
        ex["scalar"] = False
        return False
    sc = _Scalar(_State.scalar, _pack_scalar(p))
    ex["scalar"] = sc
    return sc

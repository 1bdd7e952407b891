"""Blender's automatic handles: ``auto``, ``auto_clamped``, continuous acceleration, cycles.

This reproduces what Blender 4.5 computes when an F-Curve is updated (``fcurve.update()``,
``BKE_fcurve_handles_recalc``): a first, local pass per key (``calchandleNurb_intern``), the
F-Curve rules for the end keys and for cycles, and, with ``smoothing="continuous_acceleration"``
(Blender's *Continuous Acceleration* auto smoothing), a second pass that solves a tridiagonal
system over each run of automatic keys (``BKE_nurb_handle_smooth_fcurve``).

Notation: key i is the point ``P_i = (t_i, v_i)``; ``a = P_i - P_{i-1}`` and ``b = P_{i+1} - P_i``
are the vectors to the neighbouring keys, ``a_t``, ``b_t`` their time extents (1 where zero).

Pass 1: the local rule
----------------------
The handle direction is the sum of the two unit-time chords,
``T = b / b_t + a / a_t = (2, a_v / a_t + b_v / b_t)``: the handle slope is the mean of the two
chord slopes. The handles are

    in  = -T * a_t / L,        out = T * b_t / L

* ``smoothing="none"``: ``L = 2.5614 * T_t = 5.1228``, so the handles reach ``a_t / 2.5614`` and
  ``b_t / 2.5614`` in time; before that, each side's extent is capped at 5 times the other's:
  ``a_t <- min(a_t, 5 b_t)``, then ``b_t <- min(b_t, 5 a_t)`` (the direction ``T`` uses the
  uncapped extents).
* ``smoothing="continuous_acceleration"``: ``L = 6``: the handles reach a third of the adjacent
  interval (so the time component of each Bezier segment is linear in its parameter) and there is
  no cap.

An end key has one neighbour only: the missing one is its mirror image through the key
(``a = b`` at the first key, ``b = a`` at the last), so the handles point along the chord.

``auto_clamped`` (Blender's *Auto Clamped*, ``HD_AUTO_ANIM``) then, at keys with both neighbours:

* flattens the side at a local extremum or plateau (``v_{i-1} - v_i`` and ``v_{i+1} - v_i``
  both <= 0 or both >= 0): that handle's value offset becomes 0 and the key counts as *locked*;
* otherwise keeps each handle's value between the key's and the neighbour's; when a side had to
  be clamped, the other side is turned to the clamped side's slope (keeping its time extent),
  so the key stays smooth (Blender does this even when the other side is a free handle; sides in
  modes Blender does not have, such as ``flat`` or the classic ones, are left alone). Modes other
  than Blender's act on the automatic keys only through their resolved handles, like free ones.

A key whose one side is automatic (or ``vector``) and the other ``aligned`` gets the aligned
handle turned to line up with it, keeping its length (Blender's align step; a ``free`` side is
left alone); keys aligned on both sides are aligned first (:func:`.explicit.align`), as Blender
does before it smooths. ``vector`` sides keep their vector handle (a third of the way to the
neighbour).

The F-Curve rules
-----------------
* End keys automatic on both sides are flattened (both handles horizontal, key locked) when
  that side's extrapolation is constant: ``pre.base`` for the first key, ``post.base`` for the
  last (``base`` is the ``beyond`` mode of a cycling side). Under linear extrapolation they keep
  the chord direction, the outer handle mirroring the inner one.
* Cycle-aware handles: when both sides cycle forever (``cycle`` or ``cycle_offset``, no count;
  Blender: a Cycles modifier first in the stack, without restricted range, influence or counts,
  before and after in Repeat or Repeat with Offset) and both end keys are automatic on both
  sides, the end keys take the wrapped neighbour instead of a mirror: key ``n-2`` shifted by
  ``(t_0 - t_{n-1}, v_0 - v_{n-1})`` before the first key, key 1 shifted by
  ``(t_{n-1} - t_0, v_{n-1} - v_0)`` after the last. The value shift applies even to plain
  ``cycle`` (as in Blender). Auto clamping then applies to the end keys too, and if it locks one
  of them (an extremum), both end keys are flattened.

Pass 2: continuous acceleration
-------------------------------
Keys automatic on both sides and not locked are *free*. Runs of consecutive free keys are
bounded by the non-free keys on either side (which break runs: free, aligned and vector
handles, locked automatic keys); in a cycle the runs wrap around, and when every key is free the
whole cycle is one periodic system. With ``h_i`` the value offset of key i's out handle,
``dx_i = t_i - t_{i-1}``, ``dy_i = v_i - v_{i-1}`` and ``l_i = dx_{i+1} / dx_i``, every handle
extends a third of its interval and key i's in handle offset is ``-h_i / l_i`` (C1). Equal
second derivatives of the two segments at each interior key (C2) give

    l_i^2 h_{i-1} + 2 (l_i + 1) h_i + h_{i+1} / l_{i+1} = l_i^2 dy_i + dy_{i+1}

and at a run's ends either the bounding key's own handle (a locked unknown; if that handle's time
extent is not a third of the interval the diagonal gets Blender's correction
``(1 - 3 x / dx)``, after scaling a handle longer than ``2/3 dx``), or zero acceleration:
``2 h_0 + h_1 / l_1 = dy_1`` at a free first key of the curve, ``l^2 h_{n-2} + 2 l h_{n-1} =
l^2 dy_{n-1}`` at a free last one, and likewise at a ``vector`` side, whose height is then
re-solved as well (Blender overwrites vector handles next to a run). ``auto_clamped`` keys bound
the solution (``h`` between 0 and the adjacent ``dy`` on each side) with Blender's iterative
lock/relax scheme: unknowns that leave their range are locked at the bound and the system is
re-solved; locked unknowns that want to move back inside are released (at most twice each).

The runs are independent linear systems: they are stacked into one block-tridiagonal system
(:func:`motioncurves.tridiagonal.solve`, the Thomas algorithm as Blender's; the periodic case by
Sherman-Morrison as Blender splits it) and
the lock/relax iteration runs on all of them at once, which ends where Blender's run-by-run
solve ends. Where a run reads a boundary handle the run before it wrote (an aligned twin or an
end mirror), the stack is cut there and the rest is set up again from the updated handles.

Continuity
----------
``auto`` and ``auto_clamped`` handles of a key are collinear, so the slope ``dv/dt`` is the same
on both sides: the curve is C1 at every key automatic on both sides (whatever the two time
extents). Under continuous acceleration it is also C2 at the interior keys of a run wherever no
clamp is active (and at a free curve end the acceleration is zero).

Differences from Blender
------------------------
* Precision: Blender stores key and handle positions and computes in float32 (relative
  rounding about 6e-8: at frame 1e5 one float32 step is 0.0078 frames, so Blender's handle times
  there are rounded by up to 0.004 frames, and continuous acceleration sees those rounded time
  extents through its correction term); motioncurves computes in float64 from the keys as
  given. Against Blender 4.5 the handles agree to float32 rounding (see
  ``tests/test_tangents_blender.py``).
* Blender's ``fcurve.evaluate`` returns a key's own value within 1e-4 frames of it, and its key
  insertion merges keys less than 0.01 frames apart; motioncurves keeps keys as given (strictly
  increasing times) and evaluates the curve itself.
* Blender modifies a stored handle in place: a ``free`` or ``aligned`` side turned by the
  auto-clamp rule keeps that change, so its next update starts from it (the result depends on
  the editing history); motioncurves always starts from the handle as given in the file.
* Dual-valued keys (which Blender has not) use the value the segment reaches: chords run from
  ``v_{i-1}`` to ``v_in_i``, in handles hang from ``v_in_i`` and out handles from ``v_i``.
* A single key gets flat handles one time unit long (Blender's insertion default, which
  ``update()`` leaves alone).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .. import tridiagonal
from ..extrapolation import Extrapolation
from ..keys import Key, key_columns
from . import explicit

__all__ = ["resolve_auto", "is_cycle_aware", "SMOOTHINGS"]

SMOOTHINGS = ("none", "continuous_acceleration")
_AUTO = ("auto", "auto_clamped")
_FACTOR = 2.5614
_CAP = 5.0
_EPS_ALIGN = 1e-5
#: Sides the auto-clamp rule may turn on a key with an auto-clamped other side (Blender's types).
_TURNABLE = ("auto", "auto_clamped", "free", "aligned")


def is_cycle_aware(keys: Sequence[Key], pre: Extrapolation, post: Extrapolation) -> bool:
    """Whether the end keys' automatic handles are computed through the cycle, as Blender does.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys.
    pre, post : Extrapolation
        The curve's extrapolation on each side.

    Returns
    -------
    bool
        True when both sides cycle forever (``cycle`` or ``cycle_offset``, no ``count``), the
        curve has at least two keys, and both end keys are ``auto``/``auto_clamped`` on both sides.

    Notes
    -----
    Blender's cycle-aware handles (a Cycles modifier first in the stack, unrestricted, in Repeat
    or Repeat with Offset on both sides): the first key then takes key :math:`n-2` shifted by
    :math:`(t_0 - t_{n-1}, v_0 - v_{n-1})` as its left neighbour, and the last key takes key 1
    shifted by :math:`(t_{n-1} - t_0, v_{n-1} - v_0)` as its right one, so the seam is as smooth
    as any interior key (:math:`C^1`, and :math:`C^2` under continuous acceleration). Blender
    applies the value shift even to plain ``cycle``; so does motioncurves.

    References
    ----------
    .. [1] Blender source, ``BKE_nurb_handle_calc`` (``calchandleNurb_intern``) and
       ``BKE_nurb_handle_smooth_fcurve`` in ``source/blender/blenkernel/intern/curve.cc``,
       ``BKE_fcurve_handles_recalc`` in ``fcurve.cc``, https://projects.blender.org/blender/blender
    .. [2] Blender manual, "F-Curves: Handle Types" and "Auto Handle Smoothing",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/properties.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.extrapolation import Extrapolation
    >>> from motioncurves.tangents.blender import is_cycle_aware
    >>> keys = [mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)]
    >>> is_cycle_aware(keys, Extrapolation("cycle"), Extrapolation("cycle"))
    True
    >>> is_cycle_aware(keys, Extrapolation("cycle"), Extrapolation("cycle", count=2))
    False
    """
    if len(keys) < 2:
        return False
    forever = all(e.mode in ("cycle", "cycle_offset") and e.count is None for e in (pre, post))
    ends = all(m in _AUTO for k in (keys[0], keys[-1]) for m in k.tangent)
    return forever and ends


def resolve_auto(
    keys: Sequence[Key],
    t: np.ndarray,
    v: np.ndarray,
    vin: np.ndarray,
    hin: np.ndarray,
    hout: np.ndarray,
    *,
    pre: Extrapolation,
    post: Extrapolation,
    smoothing: str,
    modes: tuple[np.ndarray, np.ndarray] | None = None,
) -> None:
    r"""Fill the handles of every ``auto``/``auto_clamped`` side in place, as Blender does.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys.
    t, v, vin : numpy.ndarray
        Their times, values and arriving values (:func:`~motioncurves.keys.key_columns`).
    hin, hout : numpy.ndarray
        The (n, 2) in and out handle offsets, written in place.
    pre, post : Extrapolation
        The curve's extrapolation (flat or chord-directed end keys; cycle-aware handles).
    smoothing : {"continuous_acceleration", "none"}
        Blender's auto handle smoothing.
    modes : (numpy.ndarray, numpy.ndarray), optional
        The keys' in and out tangent mode columns, if the caller has them.

    Raises
    ------
    ValueError
        For an unknown ``smoothing``.

    Notes
    -----
    Pass 1 is Blender's local rule: the handle direction :math:`T = (2, a_v/a_t + b_v/b_t)` is
    the mean of the two chord slopes, the handles :math:`-T a_t / L` and :math:`T b_t / L` with
    :math:`L = 6` under continuous acceleration (a third of each interval) or
    :math:`L = 2.5614\,T_t` without smoothing; ``auto_clamped`` flattens extrema and keeps each
    handle's value between the key's and its neighbour's. Pass 2 (continuous acceleration) solves,
    over each run of free automatic keys, the tridiagonal system for equal second derivatives at
    every interior key,

    .. math::
        l_i^2 h_{i-1} + 2(l_i + 1) h_i + h_{i+1}/l_{i+1} = l_i^2 \Delta y_i + \Delta y_{i+1},

        l_i = \Delta x_{i+1}/\Delta x_i,

    for the out-handle heights :math:`h_i` (zero acceleration at free curve ends), with Blender's
    lock/relax iteration for clamped keys; all runs are stacked into one banded solve. The result
    is :math:`C^1` at every automatic key and :math:`C^2` inside a run where no clamp acts. Other
    sides are read as already resolved. As in Blender, a few of them change too: an
    ``aligned`` side of a key whose other side is automatic is turned to line up with it, a
    ``free`` side is turned to keep an auto-clamped key smooth, and under continuous acceleration
    a ``vector`` side bounding a run of automatic keys gets the run's zero-acceleration height.
    Against Blender 4.5 the handles agree to float32 rounding (Blender computes in float32).

    References
    ----------
    .. [1] Blender source, ``BKE_nurb_handle_calc`` (``calchandleNurb_intern``) and
       ``BKE_nurb_handle_smooth_fcurve`` in ``source/blender/blenkernel/intern/curve.cc``,
       ``BKE_fcurve_handles_recalc`` in ``fcurve.cc``, https://projects.blender.org/blender/blender
    .. [2] Blender manual, "F-Curves: Handle Types" and "Auto Handle Smoothing",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/properties.html

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.extrapolation import Extrapolation
    >>> from motioncurves.keys import key_columns
    >>> from motioncurves.tangents.blender import resolve_auto
    >>> keys = [mc.Key(0, 0.0, tangent="auto"), mc.Key(10, 1.0, tangent="auto"),
    ...         mc.Key(20, 3.0, tangent="auto")]
    >>> c = key_columns(keys)
    >>> hin, hout = np.full((3, 2), np.nan), np.full((3, 2), np.nan)
    >>> resolve_auto(keys, c.t, c.v, c.vin, hin, hout, pre=Extrapolation(), post=Extrapolation(),
    ...              smoothing="continuous_acceleration")
    >>> hout  # flat ends (constant extrapolation); a third of each interval
    array([[3.33333333, 0.        ],
           [3.33333333, 0.75      ],
           [3.33333333, 0.        ]])
    """
    if smoothing not in SMOOTHINGS:
        raise ValueError(f"unknown auto smoothing {smoothing!r}; expected none or continuous_acceleration")
    n = len(keys)
    if n == 0:
        return
    if modes is None:
        cols = key_columns(keys)
        modes = (cols.m_in, cols.m_out)
    m_in, m_out = modes
    auto_in = (m_in == "auto") | (m_in == "auto_clamped")
    auto_out = (m_out == "auto") | (m_out == "auto_clamped")
    smooth = smoothing == "continuous_acceleration"
    # Without automatic sides Blender still aligns an aligned side to a vector side, and its
    # continuous acceleration re-solves vector sides next to a fixed handle.
    vec_in = m_in == "vector"
    vec_out = m_out == "vector"
    vec_aligned = (vec_in & (m_out == "aligned")) | (vec_out & (m_in == "aligned"))
    vec_any = bool(vec_in.any() or vec_out.any())
    if not (auto_in.any() or auto_out.any() or vec_aligned.any() or (smooth and vec_any)):
        return
    if n == 1:
        if auto_in[0]:
            hin[0] = (-1.0, 0.0)
        if auto_out[0]:
            hout[0] = (1.0, 0.0)
        return
    # Blender aligns keys aligned on both sides before it smooths (they bound runs).
    explicit.align(keys, hin, hout, m_in, m_out)
    cycle = is_cycle_aware(keys, pre, post)
    locked = _local_pass(t, v, vin, hin, hout, m_in, m_out, auto_in, auto_out, cycle, smooth)
    both = auto_in & auto_out
    if not cycle:
        ends = ((0, pre.base), (n - 1, post.base))
        for i, base in ends:
            if both[i] and base == "constant":
                hin[i, 1] = hout[i, 1] = 0.0
                locked[i] = True
    # Keys on top of each other (not produced by valid curves) would break the smoothing.
    dup = np.nonzero(t[1:] <= t[:-1])[0]
    locked[dup] = True
    locked[dup + 1] = True
    if cycle and (locked[0] or locked[n - 1]):
        for i in (0, n - 1):
            hin[i, 1] = hout[i, 1] = 0.0
            locked[i] = True
    if smooth:
        _smooth(t, v, vin, hin, hout, m_in, m_out, ~locked, both & ~locked, cycle)


def _local_pass(
    t: np.ndarray, v: np.ndarray, vin: np.ndarray, hin: np.ndarray, hout: np.ndarray,
    m_in: np.ndarray, m_out: np.ndarray, auto_in: np.ndarray, auto_out: np.ndarray,
    cycle: bool, smooth: bool,
) -> np.ndarray:
    """Blender's per-key handle rule for all keys at once; returns the keys it locked."""
    n = len(t)
    # Vectors to the previous and next key points (segment values: a segment ends at v_in).
    at = np.empty(n)
    av = np.empty(n)
    bt = np.empty(n)
    bv = np.empty(n)
    at[1:] = t[1:] - t[:-1]
    av[1:] = vin[1:] - v[:-1]
    bt[:-1] = at[1:]
    bv[:-1] = av[1:]
    has_prev = np.ones(n, bool)
    has_next = np.ones(n, bool)
    if cycle:
        # The wrapped neighbours: key n-2 shifted back by one period, key 1 forward.
        at[0], av[0] = at[n - 1], av[n - 1]
        bt[n - 1], bv[n - 1] = bt[0], bv[0]
    else:
        at[0], av[0] = bt[0], bv[0]
        bt[n - 1], bv[n - 1] = at[n - 1], av[n - 1]
        has_prev[0] = False
        has_next[n - 1] = False
    la = np.where(at == 0.0, 1.0, at)
    lb = np.where(bt == 0.0, 1.0, bt)
    tx = bt / lb + at / la
    ty = bv / lb + av / la
    length = np.full(n, 6.0) if smooth else _FACTOR * tx
    ok = length != 0.0
    if not smooth:
        la = np.minimum(la, _CAP * lb)
        lb = np.minimum(lb, _CAP * la)
    safe = np.where(ok, length, 1.0)
    new_in = np.stack([-tx * la / safe, -ty * la / safe], axis=1)
    new_out = np.stack([tx * lb / safe, ty * lb / safe], axis=1)
    set_in = auto_in & ok
    set_out = auto_out & ok
    hin[set_in] = new_in[set_in]
    hout[set_out] = new_out[set_out]

    locked = np.zeros(n, bool)
    inner = has_prev & has_next & ok
    clamp_in = inner & (m_in == "auto_clamped")
    clamp_out = inner & (m_out == "auto_clamped")
    if clamp_in.any() or clamp_out.any():
        yd1 = -av  # previous value minus this key's
        yd2 = bv  # next value minus this key's
        extremum = ((yd1 <= 0) & (yd2 <= 0)) | ((yd1 >= 0) & (yd2 >= 0))
        flat_in = clamp_in & extremum
        flat_out = clamp_out & extremum
        hin[flat_in, 1] = 0.0
        hout[flat_out, 1] = 0.0
        locked |= flat_in | flat_out
        # Not an extremum: keep each handle between the key's value and the neighbour's.
        rising = yd1 <= 0  # the previous key is below: the curve rises through the key
        lv = clamp_in & ~extremum & np.where(rising, hin[:, 1] < yd1, hin[:, 1] > yd1)
        rv = clamp_out & ~extremum & np.where(rising, hout[:, 1] > yd2, hout[:, 1] < yd2)
        hin[lv, 1] = yd1[lv]
        hout[rv, 1] = yd2[rv]
        # Keep the key smooth: the other side follows the clamped side's slope (left wins). Blender
        # does this to any handle type (a vector side is recomputed after); modes Blender does not
        # have (flat, classic, Maya) are left as their own module resolved them.
        fix_out = lv & np.isin(m_out, _TURNABLE)
        fix_in = rv & ~lv & np.isin(m_in, _TURNABLE)
        with np.errstate(divide="ignore", invalid="ignore"):
            hout[fix_out, 1] = hin[fix_out, 1] / hin[fix_out, 0] * hout[fix_out, 0]
            hin[fix_in, 1] = hout[fix_in, 1] / hout[fix_in, 0] * hin[fix_in, 0]

    # Align step: an aligned side follows the automatic or vector side of its key.
    lead_in = auto_in | (m_in == "vector")
    lead_out = auto_out | (m_out == "vector")
    for side_lead, side_aligned, src, dst in ((lead_in, m_out, hin, hout), (lead_out, m_in, hout, hin)):
        mask = side_lead & (side_aligned == "aligned")
        for i in np.nonzero(mask)[0]:
            _align_to(src, dst, int(i))
    return locked


def _align_to(src: np.ndarray, dst: np.ndarray, i: int) -> None:
    """Turn dst[i] opposite to src[i], keeping dst's length (Blender's align step)."""
    ls = float(np.hypot(*src[i]))
    ld = float(np.hypot(*dst[i]))
    if ls <= _EPS_ALIGN:
        return
    ld = ld if ld != 0.0 else 1.0
    dst[i] = -src[i] * (ld / ls)


# --------------------------------------------------------------------------------------------
# Pass 2: continuous acceleration.


def _smooth(
    t: np.ndarray, v: np.ndarray, vin: np.ndarray, hin: np.ndarray, hout: np.ndarray,
    m_in: np.ndarray, m_out: np.ndarray, normal: np.ndarray, free: np.ndarray, cycle: bool,
) -> None:
    """Blender's second pass: find the runs of free keys and solve them."""
    n = len(t)
    cyclic = bool(cycle and free[0] and free[n - 1])
    ctx = _Ctx(t, v, vin, hin, hout, m_in, m_out, normal, free, cyclic)
    search_base = 0
    if cyclic:
        inner = np.nonzero(~free[1 : n - 1])[0]
        if len(inner) == 0:
            full = _setup_run(ctx, 0, n)
            if full is not None:
                _solve_batch(ctx, full)
            return
        search_base = int(inner[0]) + 1
    runs = _find_runs(free, search_base, cyclic)
    # Blender solves the runs one after the other. They are independent unless one reads a
    # boundary handle that the one before it wrote: solve them together (one block-tridiagonal
    # system) up to such a run, then set the rest up again from the updated handles.
    while len(runs):
        batch, used = _setup_runs(ctx, runs)
        if batch is not None:
            _solve_batch(ctx, batch)
        runs = runs[used:]


def _find_runs(free: np.ndarray, search_base: int, cyclic: bool) -> np.ndarray:
    """Runs (start, count) of free keys with their bounding keys, in Blender's order, as an
    ``(m, 2)`` array: run j starts at the key before it (a bound) and counts both bounds."""
    n = len(free)
    # The walk visits keys search_base+1, ..., in a cycle skipping n-1 (it is key 0).
    if cyclic:
        seq = (search_base + 1 + np.arange(n - 1)) % (n - 1)
    else:
        seq = np.arange(search_base + 1, n)
    breaks = np.nonzero(~free[seq])[0]
    # a run ends at each bound; the next one starts there
    prev = np.concatenate(([-1], breaks))
    starts = np.concatenate(([search_base], seq[breaks]))
    counts = np.concatenate((breaks - prev[:-1] + 1, [len(seq) - prev[-1]]))
    runs = np.stack((starts, counts), axis=1).astype(np.int64)
    return runs if runs[-1, 1] > 1 else runs[:-1]


class _Ctx:
    __slots__ = ("t", "v", "vin", "hin", "hout", "m_in", "m_out", "normal", "free", "cyclic", "n", "clamped",
                 "auto_in", "auto_out")

    def __init__(self, t: np.ndarray, v: np.ndarray, vin: np.ndarray, hin: np.ndarray, hout: np.ndarray,
                 m_in: np.ndarray, m_out: np.ndarray, normal: np.ndarray, free: np.ndarray,
                 cyclic: bool) -> None:
        self.t, self.v, self.vin, self.hin, self.hout = t, v, vin, hin, hout
        self.m_in, self.m_out, self.normal, self.free, self.cyclic = m_in, m_out, normal, free, cyclic
        self.n = len(t)
        self.clamped = (m_in == "auto_clamped") | (m_out == "auto_clamped")
        self.auto_in = (m_in == "auto") | (m_in == "auto_clamped")
        self.auto_out = (m_out == "auto") | (m_out == "auto_clamped")


@dataclass(slots=True)
class _Batch:
    """The equations of one or more runs, stacked (element e is key ``idx[e]`` of its run)."""

    idx: np.ndarray
    lr: np.ndarray
    starts: np.ndarray
    counts: np.ndarray
    offsets: np.ndarray
    solve_first: np.ndarray
    solve_last: np.ndarray
    full: bool
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: np.ndarray
    hmin: np.ndarray
    hmax: np.ndarray


def _handle_adj(hx: np.ndarray, hy: np.ndarray, dx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A fixed handle's value offset (scaled if it overlaps in time) and its diagonal correction."""
    fac = dx / (hx + dx / 3.0)
    scale = np.where(fac < 1.0, fac, 1.0)
    hx = hx * scale
    return hy * scale, 1.0 - 3.0 * hx / dx


def _setup_run(ctx: _Ctx, start: int, count: int) -> _Batch | None:
    """One run's equations (any run, including the periodic full cycle)."""
    n = ctx.n
    if not (start == 0 and count == n and ctx.cyclic):
        batch, _ = _setup_runs(ctx, np.array([[start, count]], dtype=np.int64))
        return batch
    idx = np.arange(n)
    dx = np.empty(n)
    dy = np.empty(n)
    dx[1:] = ctx.t[1:] - ctx.t[:-1]
    dy[1:] = ctx.vin[1:] - ctx.v[:-1]
    dx[0], dy[0] = dx[-1], dy[-1]
    lr = np.ones(n)
    lr[0] = lr[-1] = dx[1] / dx[0]
    lr[1:-1] = dx[2:] / dx[1:-1]
    clamped = ctx.clamped.copy()
    clamped[n - 1] |= ctx.clamped[0]
    pos = np.arange(n)
    hmin, hmax = _clamp_ranges(clamped, dy, lr, pos <= n - 2, pos >= 1)
    hmin[0] = max(hmin[0], hmin[n - 1])
    hmax[0] = min(hmax[0], hmax[n - 1])
    # The periodic system over keys 0..n-2 (key n-1 is key 0): row i couples h_{i-1}, h_i, h_{i+1}.
    ii = np.arange(n - 1)
    a = lr[ii] ** 2
    b = 2.0 * (lr[ii] + 1.0)
    c = 1.0 / lr[ii + 1]
    d = dy[ii] * lr[ii] ** 2 + dy[ii + 1]
    one = np.ones(1, bool)
    zero = np.zeros(1, np.int64)
    return _Batch(idx=idx, lr=lr, starts=zero, counts=np.full(1, n), offsets=zero, solve_first=one,
                  solve_last=one, full=True, a=a, b=b, c=c, d=d, hmin=hmin[:-1], hmax=hmax[:-1])


def _clamp_ranges(clamped: np.ndarray, dy: np.ndarray, lr: np.ndarray, has_right: np.ndarray,
                  has_left: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bounds of h for auto_clamped elements: no reversal, no overshoot of the neighbours.

    Each side gives the range ``[min(q, 0), max(q, 0)]`` (the intersection is taken): the out
    handle ``q = dy_{i+1}``, the in handle scaled to h, ``q = l_i dy_i``.
    """
    m = len(dy)
    hmin = np.full(m, -np.inf)
    hmax = np.full(m, np.inf)
    q_right = np.empty(m)
    q_right[:-1] = dy[1:]
    q_right[-1] = np.nan
    q_left = dy * lr
    r = clamped & has_right
    lft = clamped & has_left
    hmin[r] = np.minimum(q_right[r], 0.0)
    hmax[r] = np.maximum(q_right[r], 0.0)
    hmin[lft] = np.maximum(hmin[lft], np.minimum(q_left[lft], 0.0))
    hmax[lft] = np.minimum(hmax[lft], np.maximum(q_left[lft], 0.0))
    return hmin, hmax


def _setup_runs(ctx: _Ctx, runs: np.ndarray) -> tuple[_Batch | None, int]:
    """Equations of consecutive (non-periodic) runs, vectorised over all of them.

    Returns the batch and how many of ``runs`` it covers: it stops before a run that reads a
    boundary handle the run before it writes (an aligned twin or an end mirror).
    """
    n = ctx.n
    starts = runs[:, 0]
    counts = runs[:, 1]
    first = starts.copy()
    last = starts + counts - 1
    if ctx.cyclic:
        last = np.where(last > n - 1, last - (n - 1), last)
    at_start = starts == 0
    at_end = starts + counts == n
    m_first = ctx.m_out[first]
    m_last = ctx.m_in[last]
    solve_first = (m_first == "vector") | (at_start & ctx.auto_out[first] & ctx.normal[first])
    solve_last = (m_last == "vector") | (at_end & ctx.auto_in[last] & ctx.normal[last])
    active = ~((counts == 2) & (solve_first == solve_last)) & (counts >= 2)
    # Cut before a run that reads a handle its predecessor writes.
    writes_out = solve_last & ((ctx.m_out[last] == "aligned")
                               | (at_end & (ctx.auto_out[last] | (ctx.m_out[last] == "vector"))))
    reads_out = ~solve_first
    dep = np.zeros(len(runs), bool)
    act = np.nonzero(active)[0]
    if len(act) > 1:
        prev, cur = act[:-1], act[1:]
        dep[cur] = writes_out[prev] & reads_out[cur] & (last[prev] == first[cur])
    if ctx.cyclic and len(act) > 1:
        r0, rl = act[0], act[-1]
        twin = ctx.m_in[first[r0]] == "aligned" or (at_start[r0] and (ctx.auto_in[first[r0]]
                                                                    or ctx.m_in[first[r0]] == "vector"))
        if solve_first[r0] and twin and not solve_last[rl] and last[rl] == first[r0]:
            dep[rl] = True
    cut = np.nonzero(dep)[0]
    used = int(cut[0]) if len(cut) else len(runs)
    sel = np.nonzero(active[:used])[0]
    if len(sel) == 0:
        return None, used
    starts, counts, first, last = starts[sel], counts[sel], first[sel], last[sel]
    solve_first, solve_last = solve_first[sel], solve_last[sel]
    offsets = np.cumsum(counts) - counts
    total = int(counts.sum())
    run_of = np.repeat(np.arange(len(sel)), counts)
    pos = np.arange(total) - offsets[run_of]
    idx = starts[run_of] + pos
    if ctx.cyclic:
        idx = np.where(idx > n - 1, idx - (n - 1), idx)
    cnt = counts[run_of]
    has_left = pos >= 1
    has_right = pos <= cnt - 2
    jj = np.where(has_left, idx, 1)
    dx = np.where(has_left, ctx.t[jj] - ctx.t[jj - 1], np.nan)
    dy = np.where(has_left, ctx.vin[jj] - ctx.v[jj - 1], np.nan)
    interior = has_left & has_right
    lr = np.ones(total)
    nxt = np.minimum(np.arange(total) + 1, total - 1)
    lr[interior] = dx[nxt[interior]] / dx[interior]
    clamped = ctx.clamped[idx].copy()
    if ctx.cyclic:
        clamped |= has_left & (idx == n - 1) & ctx.clamped[0]
    hmin, hmax = _clamp_ranges(clamped, dy, lr, has_right, has_left)

    a = np.zeros(total)
    b = np.zeros(total)
    c = np.zeros(total)
    d = np.zeros(total)
    e = np.nonzero(interior)[0]
    a[e] = lr[e] ** 2
    b[e] = 2.0 * (lr[e] + 1.0)
    c[e] = 1.0 / lr[e + 1]
    d[e] = dy[e] * lr[e] ** 2 + dy[e + 1]
    fe = offsets
    le = offsets + counts - 1
    # Run starts: zero acceleration, or the bounding key's own out handle (locked).
    first_adj = np.zeros(len(sel))
    last_adj = np.zeros(len(sel))
    sf, lk = fe[solve_first], fe[~solve_first]
    b[sf] = 2.0
    c[sf] = 1.0 / lr[sf + 1]
    d[sf] = dy[sf + 1]
    fixed = first[~solve_first]
    hy, first_adj[~solve_first] = _handle_adj(ctx.hout[fixed, 0], ctx.hout[fixed, 1], dx[lk + 1])
    b[lk] = 1.0
    d[lk] = hy
    # Run ends: zero acceleration, or the bounding key's own in handle (locked).
    sl, lk = le[solve_last], le[~solve_last]
    a[sl] = lr[sl] ** 2
    b[sl] = 2.0 * lr[sl]
    d[sl] = dy[sl] * lr[sl] ** 2
    fixed = last[~solve_last]
    hy, last_adj[~solve_last] = _handle_adj(-ctx.hin[fixed, 0], -ctx.hin[fixed, 1], dx[lk])
    b[lk] = 1.0
    d[lk] = hy
    # Blender's correction for fixed handles whose time extent is not a third of the interval.
    many = counts > 2
    use_f = many | solve_last
    use_l = many | solve_first
    b[fe[use_f] + 1] += lr[fe[use_f] + 1] * first_adj[use_f]
    b[le[use_l] - 1] += last_adj[use_l]
    batch = _Batch(idx=idx, lr=lr, starts=starts, counts=counts, offsets=offsets, solve_first=solve_first,
                   solve_last=solve_last, full=False, a=a, b=b, c=c, d=d, hmin=hmin, hmax=hmax)
    return batch, used


def _solve_batch(ctx: _Ctx, batch: _Batch) -> None:
    """Solve a batch (its runs' equations are decoupled) and write the handles, run by run."""
    h = _solve_with_limits(batch.a, batch.b, batch.c, batch.d, batch.hmin, batch.hmax, cyclic=batch.full)
    if h is None:
        # Blender gives up on a failed solve and keeps the first pass' handles: do so per run.
        if len(batch.starts) > 1:
            for start, count in zip(batch.starts, batch.counts, strict=True):
                one = _setup_run(ctx, int(start), int(count))
                if one is not None:
                    _solve_batch(ctx, one)
        return
    n = ctx.n
    if batch.full:
        h = np.append(h, h[0])
    idx, lr = batch.idx, batch.lr
    fe = batch.offsets
    le = batch.offsets + batch.counts - 1
    inner = np.ones(len(idx), bool)
    inner[fe] = False
    inner[le] = False
    e = np.nonzero(inner)[0]
    if len(e):
        # Interior keys are free (automatic on both sides): write both handles at once.
        keys = idx[e]
        right = np.where(keys == n - 1, 0, keys)
        ctx.hin[keys, 1] = -h[e] / lr[e]
        ctx.hout[right, 1] = h[e]
        if ctx.cyclic and (keys == n - 1).any():
            # The wrap point: Blender mirrors the last key's out and the first key's in handle.
            ctx.hout[n - 1] = -ctx.hin[n - 1]
            ctx.hin[0] = -ctx.hout[0]
    # Boundary handles in Blender's order (neighbouring runs share their bounding key).
    for r in range(len(batch.starts)):
        start, count = int(batch.starts[r]), int(batch.counts[r])
        if batch.solve_first[r]:
            _output(ctx, int(idx[fe[r]]), True, float(h[fe[r]]), start == 0)
        if batch.solve_last[r]:
            _output(ctx, int(idx[le[r]]), False, float(-h[le[r]] / lr[le[r]]), start + count == n)


def _output(ctx: _Ctx, key: int, right: bool, dy: float, endpoint: bool) -> None:
    """Write a solved handle height (Blender: only into automatic and vector sides)."""
    mode = ctx.m_out[key] if right else ctx.m_in[key]
    other_mode = ctx.m_in[key] if right else ctx.m_out[key]
    if mode not in ("auto", "auto_clamped", "vector"):
        return
    this, other = (ctx.hout, ctx.hin) if right else (ctx.hin, ctx.hout)
    this[key, 1] = dy
    if other_mode == "aligned":
        lo = float(np.hypot(*other[key]))
        lt = float(np.hypot(*this[key]))
        if lt != 0.0:
            other[key] = -this[key] * (lo / lt)
    elif endpoint and other_mode in ("auto", "auto_clamped", "vector"):
        other[key] = -this[key]


def _solve_cyclic(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, cyclic: bool) -> np.ndarray:
    """Solve the (cyclic) tridiagonal system a x[i-1] + b x[i] + c x[i+1] = d.

    The Thomas algorithm of :mod:`motioncurves.tridiagonal` (numpy alone, as Blender solves it);
    the periodic case by Sherman-Morrison as Blender splits it: A = T2 + u w^T with
    u = a0 e_0 + cn e_{m-1}, w = e_0 + e_{m-1}, T2 the tridiagonal part with b_0 - a0 and
    b_{m-1} - cn on the diagonal.
    """
    m = len(b)
    off = np.array([0, m])
    if not cyclic or (a[0] == 0.0 and c[-1] == 0.0):
        return tridiagonal.solve(a, b, c, d, off)
    return tridiagonal.periodic_solve(a, b, c, d, off, split=(a[:1], np.ones(1)))


def _solve_with_limits(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, hmin: np.ndarray,
                       hmax: np.ndarray, *, cyclic: bool) -> np.ndarray | None:
    """Blender's bounded tridiagonal solve: lock unknowns outside their range, relax them back."""
    a0, b0, c0, d0 = a.copy(), b.copy(), c.copy(), d.copy()
    a, b, c, d = a.copy(), b.copy(), c.copy(), d.copy()
    m = len(b)
    is_locked = np.zeros(m, bool)
    unlocks = np.zeros(m, np.int64)
    while True:
        with np.errstate(all="ignore"):
            try:
                h = _solve_cyclic(a, b, c, d, cyclic)
            except (np.linalg.LinAlgError, ValueError):
                return None
        if not np.all(np.isfinite(h)):
            return None
        # Locked rows (a = c = 0, b = 1) hold their value exactly, as Blender's Thomas solve does.
        fixed = (a == 0.0) & (c == 0.0) & (b == 1.0)
        h[fixed] = d[fixed]
        out = ~((h >= hmin) & (h <= hmax))
        overshoot = bool(out.any())
        locked = False
        if overshoot:
            target = np.where(h > hmax, hmax, hmin)
            # Prefer locking unknowns that go in the right direction (non-zero bound), if any.
            lock = out & (target != 0.0)
            if not lock.any():
                lock = out
            is_locked |= lock
            a[lock] = 0.0
            c[lock] = 0.0
            b[lock] = 1.0
            d[lock] = target[lock]
            locked = True
        unlocked = False
        if not locked:
            cand = is_locked & (unlocks < 2)
            if cand.any():
                hp = np.roll(h, 1)
                hn = np.roll(h, -1)
                state = a0 * hp + b0 * h + c0 * hn - d0
                relax = -state * b0
                rel = cand & (((relax > 0) & (h < hmax)) | ((relax < 0) & (h > hmin)))
                if rel.any():
                    a[rel], b[rel], c[rel], d[rel] = a0[rel], b0[rel], c0[rel], d0[rel]
                    is_locked[rel] = False
                    unlocks[rel] += 1
                    unlocked = True
        if not (overshoot or unlocked):
            return h

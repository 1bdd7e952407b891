"""Blender's automatic handles for every channel of a key table at once.

:func:`resolve_auto` is :func:`.blender.resolve_auto` (whose docstring states the rules: the local
pass, the F-Curve end and cycle rules, continuous acceleration) on the flat arrays of a
:class:`~motioncurves.columns.KeyTable`: every step is one array operation over all keys of all
channels, gated per channel exactly where the per-channel code returns early.

Continuous acceleration finds the runs of free keys of every channel (Blender's order within a
channel, cycles wrapping) and solves them as one batch of independent tridiagonal systems
(:mod:`motioncurves.tridiagonal`), Blender's lock/relax iteration running per system (a system
that has settled stops being solved). The per-channel code stacks a channel's runs into one
system and iterates on the stack; the two end in the same place (the runs are decoupled, and the
Thomas algorithm on the stack does, row for row, what it does on each run), and a run whose solve
fails keeps its first-pass handles in both. Where a run reads a boundary handle the run before it
in its channel writes, the channel's later runs wait for the next round, as in the per-channel
code; handles written at the same key by two runs are written in Blender's order.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import numpy as np

from .. import tridiagonal
from ..extrapolation import CONSTANT
from .blender import _CAP, _EPS_ALIGN, _FACTOR, _clamp_ranges, _handle_adj
from .bulk import ALIGNED, AUTO, AUTO_CLAMPED, FREE, VECTOR, align

if TYPE_CHECKING:
    from ..columns import KeyTable, Layout

__all__ = ["resolve_auto"]

_TURNABLE = np.array([AUTO, AUTO_CLAMPED, FREE, ALIGNED], np.int8)
_BLENDERISH = np.array([AUTO, AUTO_CLAMPED, VECTOR], np.int8)


def _any_per_channel(mask: np.ndarray, lay: Layout) -> np.ndarray:
    out = np.zeros(len(lay.n), bool)
    out[lay.ch[mask]] = True
    return out


def resolve_auto(table: KeyTable, lay: Layout, hin: np.ndarray, hout: np.ndarray) -> None:
    """Fill every ``auto``/``auto_clamped`` side of every channel as Blender does (and the
    ``aligned``, ``free`` and ``vector`` sides Blender changes too), in place.

    Parameters
    ----------
    table : KeyTable
        Checked channels.
    lay : Layout
        The table's per-key layout (channel of each key, first/last flags, neighbours).
    hin, hout : (K, 2) float arrays
        The handles resolved so far; the sides Blender computes are written in place.

    Notes
    -----
    :func:`.blender.resolve_auto` over every channel at once: the local pass (Blender's
    ``BKE_nurb_handle_calc``: handles along the neighbours' chord, a third of each interval,
    clamped for ``auto_clamped``), the ends held flat where the extrapolation is constant, and
    continuous acceleration: every run of free automatic keys of every channel becomes one
    tridiagonal system (periodic where the channel cycles), all solved in one batch
    (:mod:`motioncurves.tridiagonal`) and, for clamped keys, re-solved with the unknowns locked
    at their bounds until they settle. Results are the per-channel path's bit for bit.

    References
    ----------
    .. [1] Blender, ``BKE_nurb_handle_calc``, ``BKE_nurb_handle_smooth_fcurve``
       (``blenkernel/intern/curve.cc``).

    Examples
    --------
    >>> from motioncurves.tangents.blender_bulk import resolve_auto
    >>> import numpy as np
    >>> from motioncurves.columns import KeyTable, Layout
    >>> table = KeyTable.of_arrays([{"t": np.arange(3.0), "v": np.array([0.0, 1.0, 0.0]),
    ...                              "tangent": "auto_clamped"}])
    >>> hin, hout = np.full((3, 2), np.nan), np.full((3, 2), np.nan)
    >>> resolve_auto(table, Layout(table.key_offsets), hin, hout)
    >>> hout[1].tolist()
    [0.3333333333333333, 0.0]
    """
    m_in, m_out = table.m_in, table.m_out
    auto_in = (m_in == AUTO) | (m_in == AUTO_CLAMPED)
    auto_out = (m_out == AUTO) | (m_out == AUTO_CLAMPED)
    smooth_c = table.smoothing == 1
    vec_in, vec_out = m_in == VECTOR, m_out == VECTOR
    vec_aligned = (vec_in & (m_out == ALIGNED)) | (vec_out & (m_in == ALIGNED))
    go_c = _any_per_channel(auto_in | auto_out | vec_aligned, lay) | (smooth_c & _any_per_channel(vec_in | vec_out,
                                                                                                  lay))
    if not go_c.any():
        return
    one = go_c[lay.ch] & (lay.nk == 1)
    hin[one & auto_in] = (-1.0, 0.0)
    hout[one & auto_out] = (1.0, 0.0)
    go_c &= lay.n >= 2
    if not go_c.any():
        return
    go = go_c[lay.ch]
    align(m_in, m_out, hin, hout, go)
    ko = table.key_offsets
    f_idx, l_idx = ko[:-1], ko[1:] - 1
    cycle_c = go_c & _cycle_aware(table, lay, auto_in, auto_out)
    cycle = cycle_c[lay.ch]
    smooth = smooth_c[lay.ch]
    locked = _local_pass(table, lay, hin, hout, auto_in & go, auto_out & go, cycle, smooth, go)
    both = auto_in & auto_out
    pre_const = table.pre_ends.base == CONSTANT
    post_const = table.post_ends.base == CONSTANT
    ends = go & ~cycle & both & ((lay.first & pre_const[lay.ch]) | (lay.last & post_const[lay.ch]))
    hin[ends, 1] = 0.0
    hout[ends, 1] = 0.0
    locked |= ends
    # keys on top of each other (not produced by valid curves) would break the smoothing
    dup = np.flatnonzero(go[1:] & ~lay.first[1:] & (table.t[1:] <= table.t[:-1]))
    locked[dup] = True
    locked[dup + 1] = True
    cyc_lock = cycle_c & (locked[f_idx] | locked[l_idx])
    for idx in (f_idx[cyc_lock], l_idx[cyc_lock]):
        hin[idx, 1] = 0.0
        hout[idx, 1] = 0.0
        locked[idx] = True
    sm_c = go_c & smooth_c
    if sm_c.any():
        _smooth(table, lay, hin, hout, ~locked, both & ~locked, cycle_c, sm_c)


def _cycle_aware(table: KeyTable, lay: Layout, auto_in: np.ndarray, auto_out: np.ndarray) -> np.ndarray:
    """Per channel :func:`.blender.is_cycle_aware`: both sides cycle forever, end keys automatic."""
    forever = table.pre_ends.forever & table.post_ends.forever
    ko = table.key_offsets
    f_idx, l_idx = ko[:-1], np.maximum(ko[1:] - 1, 0)
    both = auto_in & auto_out
    return cast(np.ndarray, forever & (lay.n >= 2) & both[np.minimum(f_idx, len(both) - 1)] & both[l_idx])


def _local_pass(table: KeyTable, lay: Layout, hin: np.ndarray, hout: np.ndarray, auto_in: np.ndarray,
                auto_out: np.ndarray, cycle: np.ndarray, smooth: np.ndarray, go: np.ndarray) -> np.ndarray:
    """Blender's per-key rule (:func:`.blender._local_pass`) on the keys ``go``; returns the keys
    it locked."""
    t, v, vin = table.t, table.v, table.vin
    m_in, m_out = table.m_in, table.m_out
    K = len(t)
    at = np.empty(K)
    av = np.empty(K)
    at[1:] = t[1:] - t[:-1]
    av[1:] = vin[1:] - v[:-1]
    at[0] = av[0] = np.nan
    bt = np.empty(K)
    bv = np.empty(K)
    bt[:-1] = at[1:]
    bv[:-1] = av[1:]
    bt[-1] = bv[-1] = np.nan
    f, e = lay.first, lay.last
    fi, li = np.flatnonzero(f), np.flatnonzero(e)
    cf, cl = cycle[fi], cycle[li]
    # the wrapped neighbours in a cycle (key n-2 shifted back a period, key 1 forward), else the
    # end key's one neighbour mirrored through it
    at_last, av_last = at[li], av[li]
    bt_first, bv_first = bt[fi], bv[fi]
    at[fi] = np.where(cf, at_last, bt_first)
    av[fi] = np.where(cf, av_last, bv_first)
    bt[li] = np.where(cl, bt_first, at[li])
    bv[li] = np.where(cl, bv_first, av[li])
    # (a channel of two keys: its last key's "at" is the first key's "bt", unchanged above)
    has_prev = ~(f & ~cycle)
    has_next = ~(e & ~cycle)
    all_smooth, no_smooth = bool(smooth.all()), not smooth.any()
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        la = np.where(at == 0.0, 1.0, at)
        lb = np.where(bt == 0.0, 1.0, bt)
        tx = bt / lb
        tx += at / la
        ty = bv / lb
        ty += av / la
        if all_smooth:
            length = np.full(K, 6.0)
            ok = np.ones(K, bool)
            safe = length
        else:
            length = np.where(smooth, 6.0, _FACTOR * tx)
            ok = length != 0.0
            if no_smooth:
                la = np.minimum(la, _CAP * lb)
                lb = np.minimum(lb, _CAP * la)
            else:
                la = np.where(smooth, la, np.minimum(la, _CAP * lb))
                lb = np.where(smooth, lb, np.minimum(lb, _CAP * la))
            safe = np.where(ok, length, 1.0)
        set_in = auto_in & ok
        set_out = auto_out & ok
        # the same expressions as the per-channel pass: -tx * la / safe is (-tx * la) / safe
        np.copyto(hin[:, 0], -tx * la / safe, where=set_in)
        np.copyto(hin[:, 1], -ty * la / safe, where=set_in)
        np.copyto(hout[:, 0], tx * lb / safe, where=set_out)
        np.copyto(hout[:, 1], ty * lb / safe, where=set_out)
    locked = np.zeros(K, bool)
    inner = has_prev & has_next & ok & go
    clamp_in = inner & (m_in == AUTO_CLAMPED)
    clamp_out = inner & (m_out == AUTO_CLAMPED)
    if clamp_in.any() or clamp_out.any():
        yd1 = -av
        yd2 = bv
        extremum = ((yd1 <= 0) & (yd2 <= 0)) | ((yd1 >= 0) & (yd2 >= 0))
        flat_in = clamp_in & extremum
        flat_out = clamp_out & extremum
        hin[flat_in, 1] = 0.0
        hout[flat_out, 1] = 0.0
        locked |= flat_in | flat_out
        rising = yd1 <= 0
        lv = clamp_in & ~extremum & np.where(rising, hin[:, 1] < yd1, hin[:, 1] > yd1)
        rv = clamp_out & ~extremum & np.where(rising, hout[:, 1] > yd2, hout[:, 1] < yd2)
        hin[lv, 1] = yd1[lv]
        hout[rv, 1] = yd2[rv]
        fix_out = lv & np.isin(m_out, _TURNABLE)
        fix_in = rv & ~lv & np.isin(m_in, _TURNABLE)
        with np.errstate(divide="ignore", invalid="ignore"):
            hout[fix_out, 1] = hin[fix_out, 1] / hin[fix_out, 0] * hout[fix_out, 0]
            hin[fix_in, 1] = hout[fix_in, 1] / hout[fix_in, 0] * hin[fix_in, 0]
    # align step: an aligned side follows the automatic or vector side of its key
    lead_in = (auto_in | (m_in == VECTOR)) & go
    lead_out = (auto_out | (m_out == VECTOR)) & go
    for side_lead, side_aligned, src, dst in ((lead_in, m_out, hin, hout), (lead_out, m_in, hout, hin)):
        i = np.flatnonzero(side_lead & (side_aligned == ALIGNED))
        if len(i):
            ls = np.hypot(src[i, 0], src[i, 1])
            ld = np.hypot(dst[i, 0], dst[i, 1])
            keep = ls > _EPS_ALIGN
            i, ls, ld = i[keep], ls[keep], ld[keep]
            ld = np.where(ld != 0.0, ld, 1.0)
            dst[i] = -src[i] * (ld / ls)[:, None]
    return locked


# ------------------------------------------------------------------------------------------------
# continuous acceleration
# ------------------------------------------------------------------------------------------------


class _Ctx:
    """What the run setup reads: the keys, the handles and the per-key/per-channel flags."""

    __slots__ = ("table", "lay", "hin", "hout", "normal", "free", "cyclic_c", "clamped", "auto_in", "auto_out")

    def __init__(self, table: KeyTable, lay: Layout, hin: np.ndarray, hout: np.ndarray, normal: np.ndarray,
                 free: np.ndarray, cyclic_c: np.ndarray) -> None:
        self.table, self.lay, self.hin, self.hout = table, lay, hin, hout
        self.normal, self.free, self.cyclic_c = normal, free, cyclic_c
        m_in, m_out = table.m_in, table.m_out
        self.clamped = (m_in == AUTO_CLAMPED) | (m_out == AUTO_CLAMPED)
        self.auto_in = (m_in == AUTO) | (m_in == AUTO_CLAMPED)
        self.auto_out = (m_out == AUTO) | (m_out == AUTO_CLAMPED)


def _smooth(table: KeyTable, lay: Layout, hin: np.ndarray, hout: np.ndarray, normal: np.ndarray,
            free: np.ndarray, cycle_c: np.ndarray, sm_c: np.ndarray) -> None:
    """Blender's second pass on the channels ``sm_c`` (:func:`.blender._smooth`)."""
    ko = table.key_offsets
    n = lay.n
    f_idx, l_idx = ko[:-1], ko[1:] - 1
    cyclic_c = sm_c & cycle_c & free[f_idx] & free[l_idx]
    ctx = _Ctx(table, lay, hin, hout, normal, free, cyclic_c)
    # search base: 0, or in a cycle the first non-free interior key (none: the whole cycle is free)
    interior_break = ~free & ~lay.first & ~lay.last & cyclic_c[lay.ch]
    sb = np.full(len(n), -1, np.int64)
    kb = np.flatnonzero(interior_break)
    if len(kb):
        chs = lay.ch[kb]
        firsts = np.unique(chs, return_index=True)
        sb[firsts[0]] = lay.pos[kb[firsts[1]]]
    full_c = cyclic_c & (sb < 0)
    if full_c.any():
        _solve_full(ctx, np.flatnonzero(full_c))
    walk_c = sm_c & ~full_c
    if not walk_c.any():
        return
    sb = np.where(walk_c & cyclic_c, sb, 0)
    runs = _find_runs(ctx, np.flatnonzero(walk_c), sb)
    if len(runs.ch):
        _solve_rounds(ctx, runs)


class _Runs:
    """Runs of free keys with their bounds, in Blender's order per channel (arrays over runs)."""

    __slots__ = ("ch", "start", "count")

    def __init__(self, ch: np.ndarray, start: np.ndarray, count: np.ndarray) -> None:
        self.ch, self.start, self.count = ch, start, count


def _find_runs(ctx: _Ctx, chans: np.ndarray, sb: np.ndarray) -> _Runs:
    """:func:`.blender._find_runs` for every channel of ``chans``: the walk visits keys
    search_base+1, ... (in a cycle wrapping, skipping key n-1, which is key 0); a run starts at
    the search base or at a non-free key and counts the keys up to and including the next
    non-free one. Runs come grouped by channel, in channel order, Blender's order within each."""
    cyc = ctx.cyclic_c[chans]
    if not cyc.any():
        return _runs_of_walks(ctx, chans, _open_walks(ctx, chans))
    parts = [_runs_of_walks(ctx, cs, walk(ctx, cs, sb)) for cs, walk in
             ((chans[~cyc], lambda c, cs, _: _open_walks(c, cs)), (chans[cyc], _cyclic_walks)) if len(cs)]
    ch = np.concatenate([p.ch for p in parts])
    order = np.argsort(ch, kind="stable")
    return _Runs(ch[order], np.concatenate([p.start for p in parts])[order],
                 np.concatenate([p.count for p in parts])[order])


_Walks = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _open_walks(ctx: _Ctx, chans: np.ndarray) -> _Walks:
    """The walks of channels without a cycle (``chans`` ascending): keys 1..n-1 of each, from
    search base 0. Returns per channel the search base and the walk length, and for every
    non-free key met its channel (index into ``chans``), walk index and key position."""
    lay = ctx.lay
    on = np.zeros(len(lay.n), bool)
    on[chans] = True
    brk = np.flatnonzero(on[lay.ch] & ~lay.first & ~ctx.free)
    pos = lay.pos[brk]
    return np.zeros(len(chans), np.int64), lay.n[chans] - 1, np.searchsorted(chans, lay.ch[brk]), pos - 1, pos


def _cyclic_walks(ctx: _Ctx, chans: np.ndarray, sb: np.ndarray) -> _Walks:
    """:func:`_open_walks` for cyclic channels: from the search base, wrapping, key n-1 skipped."""
    from ..columns import _ranges

    lay = ctx.lay
    n = lay.n[chans]
    base = lay.ko[:-1][chans]
    s = sb[chans]
    L = n - 1
    run_of = np.repeat(np.arange(len(chans)), L)
    i = _ranges(np.zeros(len(chans), np.int64), L)
    seq = (s[run_of] + 1 + i) % (n - 1)[run_of]
    brk = ~ctx.free[base[run_of] + seq]
    return s, L, run_of[brk], i[brk], seq[brk]


def _runs_of_walks(ctx: _Ctx, chans: np.ndarray, walks: _Walks) -> _Runs:
    """Runs from walks: per channel one run from the search base, then one from each non-free
    key met (grouped by channel in the order of ``chans``, walk indices increasing)."""
    s, L, owner, at, key = walks
    C = len(chans)
    nb = np.bincount(owner, minlength=C)
    # entries: per channel its start (walk index -1) then its breaks
    first_entry = np.zeros(C + 1, np.int64)
    np.cumsum(nb + 1, out=first_entry[1:])
    E = int(first_entry[-1])
    b_at = np.empty(E, np.int64)
    start = np.empty(E, np.int64)
    b_ch = np.repeat(np.arange(C), nb + 1)
    starters = first_entry[:-1]
    b_at[starters] = -1
    start[starters] = s
    is_brk = np.ones(E, bool)
    is_brk[starters] = False
    b_at[is_brk] = at
    start[is_brk] = key
    nxt = np.empty(E, np.int64)
    nxt[:-1] = b_at[1:]
    last_entry = first_entry[1:] - 1
    nxt[last_entry] = L - 1
    count = nxt - b_at + 1
    keep = np.ones(E, bool)
    keep[last_entry] = count[last_entry] > 1  # a final run of one key is no run
    return _Runs(chans[b_ch[keep]], start[keep], count[keep])


def _solve_rounds(ctx: _Ctx, runs: _Runs) -> None:
    """Set up and solve the runs, round by round: in each round every channel's runs up to the
    first that reads a handle an earlier run of this round writes (:func:`.blender._setup_runs`)."""
    lay = ctx.lay
    table = ctx.table
    m_in, m_out = table.m_in, table.m_out
    R = len(runs.ch)
    n = lay.n[runs.ch]
    base = lay.ko[:-1][runs.ch]
    cyc = ctx.cyclic_c[runs.ch]
    first = runs.start
    last = runs.start + runs.count - 1
    last = np.where(cyc & (last > n - 1), last - (n - 1), last)
    gf, gl = base + first, base + last
    at_start = runs.start == 0
    at_end = runs.start + runs.count == n
    solve_first = (m_out[gf] == VECTOR) | (at_start & ctx.auto_out[gf] & ctx.normal[gf])
    solve_last = (m_in[gl] == VECTOR) | (at_end & ctx.auto_in[gl] & ctx.normal[gl])
    active = ~((runs.count == 2) & (solve_first == solve_last)) & (runs.count >= 2)
    writes_out = solve_last & ((m_out[gl] == ALIGNED) | (at_end & (ctx.auto_out[gl] | (m_out[gl] == VECTOR))))
    reads_out = ~solve_first
    # dependencies between consecutive active runs of a channel
    act = np.flatnonzero(active)
    pair_dep = np.zeros(R, bool)
    if len(act) > 1:
        p, c = act[:-1], act[1:]
        same = runs.ch[p] == runs.ch[c]
        pair_dep[c] = same & writes_out[p] & reads_out[c] & (last[p] == first[c])
    twin_ok = (m_in[gf] == ALIGNED) | (at_start & (ctx.auto_in[gf] | (m_in[gf] == VECTOR)))
    # per channel: its run range, its last active run
    chans, c_start = np.unique(runs.ch, return_index=True)
    c_end = np.append(c_start[1:], R)
    idx = np.arange(R)
    # next active run at or after r (R if none), next pair dependency at or after r
    next_act = np.minimum.accumulate(np.where(active, idx, R)[::-1])[::-1]
    next_dep = np.minimum.accumulate(np.where(pair_dep, idx, R)[::-1])[::-1]
    next_act = np.append(next_act, R)
    next_dep = np.append(next_dep, R)
    last_act = np.full(len(chans), -1, np.int64)
    if len(act):
        np.maximum.at(last_act, np.searchsorted(chans, runs.ch[act]), act)
    ptr = c_start.copy()
    while True:
        left = ptr < c_end
        if not left.any():
            return
        r0 = next_act[ptr]
        has = left & (r0 < c_end)
        cut = np.where(has, next_dep[np.minimum(r0 + 1, R)], R)
        cut = np.minimum(cut, c_end)
        rl = last_act
        twin = has & cyc[np.minimum(r0, R - 1)] & (rl > r0)
        r0c, rlc = np.minimum(r0, R - 1), np.maximum(rl, 0)
        twin &= solve_first[r0c] & twin_ok[r0c] & ~solve_last[rlc] & (last[rlc] == first[r0c])
        cut = np.where(twin, np.minimum(cut, rl), cut)
        used = np.where(left, np.where(has, cut, c_end), ptr)
        # this round: the active runs of each channel in [ptr, used)
        in_round = np.zeros(R + 1, np.int64)
        np.add.at(in_round, ptr[left], 1)
        np.add.at(in_round, used[left], -1)
        sel = (np.cumsum(in_round)[:R] > 0) & active
        if sel.any():
            _solve_runs(ctx, runs, np.flatnonzero(sel), solve_first, solve_last, first, last, gf, gl, n, base,
                        cyc)
        ptr = np.where(left, used, ptr)


def _solve_runs(ctx: _Ctx, runs: _Runs, sel: np.ndarray, solve_first: np.ndarray, solve_last: np.ndarray,
                first: np.ndarray, last: np.ndarray, gf: np.ndarray, gl: np.ndarray, n_run: np.ndarray,
                base_run: np.ndarray, cyc_run: np.ndarray) -> None:
    """Set up the equations of the runs ``sel`` (all at once), solve and write them."""

    table = ctx.table
    t, v, vin = table.t, table.v, table.vin
    hin, hout = ctx.hin, ctx.hout
    starts = runs.start[sel]
    counts = runs.count[sel]
    sf_r, sl_r = solve_first[sel], solve_last[sel]
    n_r, base_r, cyc_r = n_run[sel], base_run[sel], cyc_run[sel]
    R = len(sel)
    offsets = np.zeros(R + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    total = int(offsets[-1])
    fe = offsets[:-1]
    le = offsets[1:] - 1
    run_of = np.repeat(np.arange(R), counts)
    pos = np.arange(total) - fe[run_of]
    any_cyc = bool(cyc_r.any())
    if any_cyc:
        idx = starts[run_of] + pos
        nn = n_r[run_of]
        idx = np.where(cyc_r[run_of] & (idx > nn - 1), idx - (nn - 1), idx)
        bb = base_r[run_of]
        g = bb + idx
    else:
        g = (base_r + starts)[run_of] + pos
    has_left = np.ones(total, bool)
    has_left[fe] = False
    has_right = np.ones(total, bool)
    has_right[le] = False
    interior = has_left & has_right
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # (a run's first element has no interval before it: NaN, as the per-channel setup)
        dx = t[g] - t[g - 1]
        dy = vin[g] - v[g - 1]
        dx[fe] = np.nan
        dy[fe] = np.nan
        ratio = np.empty(total)
        np.divide(dx[1:], dx[:-1], out=ratio[:-1])
        ratio[-1] = 1.0
        lr = np.where(interior, ratio, 1.0)
        clamped = ctx.clamped[g]
        if any_cyc:
            clamped = clamped | (cyc_r[run_of] & has_left & (idx == nn - 1) & ctx.clamped[bb])
        hmin, hmax = _clamp_ranges(clamped, dy, lr, has_right, has_left)
        lr2 = lr ** 2
        inv_next = np.empty(total)
        np.divide(1.0, lr[1:], out=inv_next[:-1])
        inv_next[-1] = 0.0
        dy_next = np.empty(total)
        dy_next[:-1] = dy[1:]
        dy_next[-1] = 0.0
        a = np.where(interior, lr2, 0.0)
        b = np.where(interior, 2.0 * (lr + 1.0), 0.0)
        c = np.where(interior, inv_next, 0.0)
        d = np.where(interior, dy * lr2 + dy_next, 0.0)
        first_adj = np.zeros(R)
        last_adj = np.zeros(R)
        sf, lk = fe[sf_r], fe[~sf_r]
        b[sf] = 2.0
        c[sf] = 1.0 / lr[sf + 1]
        d[sf] = dy[sf + 1]
        fixed = gf[sel][~sf_r]
        hy, first_adj[~sf_r] = _handle_adj(hout[fixed, 0], hout[fixed, 1], dx[lk + 1])
        b[lk] = 1.0
        d[lk] = hy
        sl, lk = le[sl_r], le[~sl_r]
        a[sl] = lr[sl] ** 2
        b[sl] = 2.0 * lr[sl]
        d[sl] = dy[sl] * lr[sl] ** 2
        fixed = gl[sel][~sl_r]
        hy, last_adj[~sl_r] = _handle_adj(-hin[fixed, 0], -hin[fixed, 1], dx[lk])
        b[lk] = 1.0
        d[lk] = hy
        many = counts > 2
        use_f = many | sl_r
        use_l = many | sf_r
        b[fe[use_f] + 1] += lr[fe[use_f] + 1] * first_adj[use_f]
        b[le[use_l] - 1] += last_adj[use_l]
    h, ok = _solve_with_limits(a, b, c, d, hmin, hmax, offsets, np.zeros(R, bool))
    # interior keys (free on both sides): both handles
    ei = np.flatnonzero(interior & ok[run_of]) if not ok.all() else np.flatnonzero(interior)
    if len(ei):
        wrapkey = cyc_r[run_of[ei]] & (idx[ei] == nn[ei] - 1) if any_cyc else np.zeros(len(ei), bool)
        right = np.where(wrapkey, bb[ei], g[ei]) if any_cyc else g[ei]
        hin[g[ei], 1] = -h[ei] / lr[ei]
        hout[right, 1] = h[ei]
        if wrapkey.any():
            # the wrap point: Blender mirrors the last key's out and the first key's in handle
            wb = np.unique(bb[ei][wrapkey])
            wl = _last_of(ctx, wb)
            hout[wl] = -hin[wl]
            hin[wb] = -hout[wb]
    # boundary handles in Blender's order (neighbouring runs share their bounding key)
    okr = ok
    keys, right_side, val, endpoint, order = [], [], [], [], []
    ofs = np.arange(R) * 2
    m1 = sf_r & okr
    keys.append(g[fe[m1]])
    right_side.append(np.ones(int(m1.sum()), bool))
    val.append(h[fe[m1]])
    endpoint.append(starts[m1] == 0)
    order.append(ofs[m1])
    m2 = sl_r & okr
    keys.append(g[le[m2]])
    right_side.append(np.zeros(int(m2.sum()), bool))
    with np.errstate(divide="ignore", invalid="ignore"):
        val.append(-h[le[m2]] / lr[le[m2]])
    endpoint.append(starts[m2] + counts[m2] == n_r[m2])
    order.append(ofs[m2] + 1)
    _outputs(ctx, np.concatenate(keys), np.concatenate(right_side), np.concatenate(val),
             np.concatenate(endpoint), np.concatenate(order))


def _last_of(ctx: _Ctx, first_keys: np.ndarray) -> np.ndarray:
    """The last key of the channels whose first keys are ``first_keys``."""
    lay = ctx.lay
    return cast(np.ndarray, first_keys + lay.n[lay.ch[first_keys]] - 1)


def _outputs(ctx: _Ctx, keys: np.ndarray, right: np.ndarray, dy: np.ndarray, endpoint: np.ndarray,
             order: np.ndarray) -> None:
    """Write solved handle heights (:func:`.blender._output`, only into automatic and vector
    sides), writes at the same key in ``order``."""
    if not len(keys):
        return
    m_in, m_out = ctx.table.m_in, ctx.table.m_out
    o = np.lexsort((order, keys))
    keys, right, dy, endpoint = keys[o], right[o], dy[o], endpoint[o]
    newkey = np.ones(len(keys), bool)
    newkey[1:] = keys[1:] != keys[:-1]
    grp = np.cumsum(newkey) - 1
    rank = np.arange(len(keys)) - np.flatnonzero(newkey)[grp]
    for r in range(int(rank.max()) + 1):
        at = rank == r
        for side in (True, False):
            s = at & (right == side)
            if not s.any():
                continue
            k = keys[s]
            mode = (m_out if side else m_in)[k]
            other_mode = (m_in if side else m_out)[k]
            this, other = (ctx.hout, ctx.hin) if side else (ctx.hin, ctx.hout)
            w = np.isin(mode, _BLENDERISH)
            k, other_mode, ep, val = k[w], other_mode[w], endpoint[s][w], dy[s][w]
            this[k, 1] = val
            al = other_mode == ALIGNED
            if al.any():
                ka = k[al]
                lo = np.hypot(other[ka, 0], other[ka, 1])
                lt = np.hypot(this[ka, 0], this[ka, 1])
                nz = lt != 0.0
                ka, lo, lt = ka[nz], lo[nz], lt[nz]
                other[ka] = -this[ka] * (lo / lt)[:, None]
            mirror = ~al & ep & np.isin(other_mode, _BLENDERISH)
            if mirror.any():
                km = k[mirror]
                other[km] = -this[km]


def _solve_full(ctx: _Ctx, chans: np.ndarray) -> None:
    """The periodic system of channels whose every key is free in a cycle
    (:func:`.blender._setup_run`, full case), solved and written."""
    from ..columns import _ranges

    table, lay = ctx.table, ctx.lay
    t, v, vin = table.t, table.v, table.vin
    n = lay.n[chans]
    base = lay.ko[:-1][chans]
    g = _ranges(base, n)  # every key of those channels
    C = len(chans)
    off = np.zeros(C + 1, np.int64)
    np.cumsum(n, out=off[1:])
    f, e = off[:-1], off[1:] - 1
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        dx = np.empty(len(g))
        dy = np.empty(len(g))
        dx[1:] = t[g[1:]] - t[g[:-1]]
        dy[1:] = vin[g[1:]] - v[g[:-1]]
        dx[f] = dx[e]
        dy[f] = dy[e]
        lr = np.ones(len(g))
        lr[1:-1] = dx[2:] / dx[1:-1]
        lr[f] = lr[e] = dx[f + 1] / dx[f]
        clamped = ctx.clamped[g].copy()
        clamped[e] |= ctx.clamped[g[f]]
        p = np.arange(len(g)) - np.repeat(f, n)
        hmin, hmax = _clamp_ranges(clamped, dy, lr, p <= np.repeat(n, n) - 2, p >= 1)
        hmin[f] = np.where(hmin[e] > hmin[f], hmin[e], hmin[f])
        hmax[f] = np.where(hmax[e] < hmax[f], hmax[e], hmax[f])
        # the periodic system over keys 0..n-2 of each channel (key n-1 is key 0)
        rows = np.flatnonzero(p <= np.repeat(n, n) - 2)
        nxt = rows + 1
        a = lr[rows] ** 2
        b = 2.0 * (lr[rows] + 1.0)
        c = 1.0 / lr[nxt]
        d = dy[rows] * lr[rows] ** 2 + dy[nxt]
    soff = np.zeros(C + 1, np.int64)
    np.cumsum(n - 1, out=soff[1:])
    h_sys, ok = _solve_with_limits(a, b, c, d, hmin[rows], hmax[rows], soff, np.ones(C, bool))
    if not ok.any():
        return
    # h over all n keys per channel: key n-1 takes key 0's
    h = np.empty(len(g))
    h[rows] = h_sys
    h[e] = h[f]
    good = ok
    okk = np.repeat(good, n)
    inner = okk & (p >= 1) & (p <= np.repeat(n, n) - 2)
    ei = np.flatnonzero(inner)
    ctx.hin[g[ei], 1] = -h[ei] / lr[ei]
    ctx.hout[g[ei], 1] = h[ei]
    keys = np.concatenate([g[f[good]], g[e[good]]])
    right = np.concatenate([np.ones(int(good.sum()), bool), np.zeros(int(good.sum()), bool)])
    with np.errstate(divide="ignore", invalid="ignore"):
        val = np.concatenate([h[f[good]], -h[e[good]] / lr[e[good]]])
    endpoint = np.ones(len(keys), bool)
    order = np.concatenate([np.zeros(int(good.sum()), np.int64), np.ones(int(good.sum()), np.int64)])
    _outputs(ctx, keys, right, val, endpoint, order)


def _solve_with_limits(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, hmin: np.ndarray,
                       hmax: np.ndarray, offsets: np.ndarray, periodic: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray]:
    """Blender's bounded solve (:func:`.blender._solve_with_limits`) of every system of a batch:
    each locks its unknowns outside their range and relaxes them back on its own, until it
    settles. Returns the solutions and, per system, whether it was solved (a failed solve keeps
    Blender's first-pass handles).

    The systems still going are solved together each round; the tests and updates touch only
    the unknowns out of range and the locked ones. (A locked row, a = c = 0 and b = 1, comes out
    of the Thomas algorithm as exactly its d; it is assigned all the same, as the per-channel code
    does, so that no solver's rounding can keep a system from settling.)"""
    S = len(offsets) - 1
    lengths = np.diff(offsets)
    sys_of = np.repeat(np.arange(S), lengths)
    a0, b0, c0, d0 = a, b, c, d
    a, b, c, d = a.copy(), b.copy(), c.copy(), d.copy()
    N = len(b)
    h = np.zeros(N)
    is_locked = np.zeros(N, bool)
    unlocks = np.zeros(N, np.int64)
    going = lengths > 0
    ok = np.ones(S, bool)
    first = offsets[:-1]
    last = offsets[1:] - 1
    rows = np.arange(N)
    sub_off = offsets
    gs = np.arange(S)
    with np.errstate(all="ignore"):
        while True:
            ar, br, cr, dr = a[rows], b[rows], c[rows], d[rows]
            x = _solve_systems(ar, br, cr, dr, sub_off, periodic[gs])
            # Locked rows (a = c = 0, b = 1) hold their value exactly, as in the per-channel code:
            # a solver that perturbs them (a periodic split, another library) would otherwise
            # leave a locked unknown a rounding error past its bound, and the round never settle.
            fixed = (ar == 0.0) & (cr == 0.0) & (br == 1.0)
            x[fixed] = dr[fixed]
            h[rows] = x
            bad = ~np.isfinite(x)
            if bad.any():
                failed = np.unique(sys_of[rows[bad]])
                ok[failed] = False
                going[failed] = False
            # unknowns out of their range (in systems still going)
            hr = h[rows]
            out_at = np.flatnonzero(~((hr >= hmin[rows]) & (hr <= hmax[rows])))
            oi = rows[out_at]
            oi = oi[going[sys_of[oi]]]
            overshoot = np.zeros(S, bool)
            overshoot[sys_of[oi]] = True
            if len(oi):
                target = np.where(h[oi] > hmax[oi], hmax[oi], hmin[oi])
                pref = target != 0.0
                has_pref = np.zeros(S, bool)
                has_pref[sys_of[oi[pref]]] = True
                lock = np.where(has_pref[sys_of[oi]], pref, True)
                li = oi[lock]
                is_locked[li] = True
                a[li] = 0.0
                c[li] = 0.0
                b[li] = 1.0
                d[li] = target[lock]
            unlocked = np.zeros(S, bool)
            ci = np.flatnonzero(is_locked)
            if len(ci):
                ci = ci[(unlocks[ci] < 2) & going[sys_of[ci]] & ~overshoot[sys_of[ci]]]
            if len(ci):
                s_of = sys_of[ci]
                prv = np.where(ci == first[s_of], last[s_of], ci - 1)
                nxt = np.where(ci == last[s_of], first[s_of], ci + 1)
                hc = h[ci]
                state = a0[ci] * h[prv] + b0[ci] * hc + c0[ci] * h[nxt] - d0[ci]
                relax = -state * b0[ci]
                rel = ((relax > 0) & (hc < hmax[ci])) | ((relax < 0) & (hc > hmin[ci]))
                if rel.any():
                    rr = ci[rel]
                    a[rr], b[rr], c[rr], d[rr] = a0[rr], b0[rr], c0[rr], d0[rr]
                    is_locked[rr] = False
                    unlocks[rr] += 1
                    unlocked[sys_of[rr]] = True
            going &= overshoot | unlocked
            if not going.any():
                break
            gs = np.flatnonzero(going)
            rows = _rows_of(offsets, gs)
            sub_off = np.zeros(len(gs) + 1, np.int64)
            np.cumsum(lengths[gs], out=sub_off[1:])
    return h, ok


def _rows_of(offsets: np.ndarray, systems: np.ndarray) -> np.ndarray:
    from ..columns import _ranges

    return _ranges(offsets[:-1][systems], np.diff(offsets)[systems])


def _solve_systems(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, offsets: np.ndarray,
                   periodic: np.ndarray) -> np.ndarray:
    """Tridiagonal systems, the periodic ones (with a corner term) by Blender's Sherman-Morrison
    split (:func:`.blender._solve_cyclic`)."""
    first, last = offsets[:-1], offsets[1:] - 1
    per = periodic & ((a[first] != 0.0) | (c[last] != 0.0))
    if not per.any():
        return tridiagonal.solve(a, b, c, d, offsets)
    x = np.empty(len(b))
    lengths = np.diff(offsets)
    for mask in (~per, per):
        if not mask.any():
            continue
        st, ln = first[mask], lengths[mask]
        rows = _rows_of(offsets, np.flatnonzero(mask))
        so = np.zeros(len(st) + 1, np.int64)
        np.cumsum(ln, out=so[1:])
        if mask is per:
            x[rows] = tridiagonal.periodic_solve(a[rows], b[rows], c[rows], d[rows], so,
                                                 split=(a[st], np.ones(len(st))))
        else:
            x[rows] = tridiagonal.solve(a[rows], b[rows], c[rows], d[rows], so)
    return x

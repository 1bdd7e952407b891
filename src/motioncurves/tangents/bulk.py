"""Handle resolution for every channel of a :class:`~motioncurves.columns.KeyTable` at once.

:func:`resolve` is :func:`motioncurves.tangents.resolve` for many channels: the same families in
the same order (explicit, classic, Maya, Blender's automatic handles, then the final alignment),
each written on flat arrays of every key of every channel, where a key's neighbours are found
from the channel offsets (an end key has none on one side; a cyclic channel wraps). The
formulas are those of the per-channel modules (:mod:`motioncurves.tangents.explicit`,
:mod:`motioncurves.tangents.classic`, :mod:`motioncurves.tangents.maya`,
:mod:`motioncurves.tangents.blender`, whose docstrings state them), operation for operation, so
that the handles agree
bit for bit with the per-channel path; the runs of the natural spline and of Blender's continuous
acceleration are solved together, one batch of tridiagonal systems
(:mod:`motioncurves.tridiagonal`) for all runs of all channels.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import numpy as np

from .. import tridiagonal
from ..keys import CLASSIC_TANGENTS, MAYA_TANGENTS, TANGENTS
from .maya import CLAMP_THRESHOLD

if TYPE_CHECKING:
    from ..columns import KeyTable, Layout

__all__ = ["resolve"]


def code(name: str) -> int:
    """The int8 code of a tangent mode."""
    return TANGENTS.index(name)


FREE, ALIGNED, VECTOR, FLAT = code("free"), code("aligned"), code("vector"), code("flat")
AUTO, AUTO_CLAMPED = code("auto"), code("auto_clamped")
CATMULL, CARDINAL, TCB, MONOTONE, NATURAL, PLATEAU = (code(m) for m in CLASSIC_TANGENTS)
MAYA_SPLINE, MAYA_CLAMPED, MAYA_AUTO = (code(m) for m in MAYA_TANGENTS)
_CLASSIC = np.array([code(m) for m in CLASSIC_TANGENTS], np.int8)
_MAYA = np.array([code(m) for m in MAYA_TANGENTS], np.int8)
_BLENDERISH = np.array([AUTO, AUTO_CLAMPED, VECTOR], np.int8)


def resolve(table: KeyTable) -> tuple[np.ndarray, np.ndarray]:
    """Resolved (in, out) handle offsets of every key of every channel, (K, 2) each.

    Parameters
    ----------
    table : KeyTable
        Checked channels (:func:`motioncurves.columns.check`).

    Returns
    -------
    hin, hout : (K, 2) float arrays
        The in and out handle of every key, (dt, dv) relative to the key.

    Notes
    -----
    :func:`motioncurves.tangents.resolve` for every channel at once, family by family in its
    order: explicit (free/aligned as given, vector a third of the chord to the neighbour, flat),
    classic (Catmull-Rom, cardinal, TCB, monotone, natural, plateau), Maya's, Blender's automatic
    handles with continuous acceleration, then the alignment of ``aligned`` sides. A key's
    neighbours come from the channel offsets; the natural spline's runs of all channels are one
    batch of tridiagonal solves. The arithmetic is the per-channel modules', so the handles are
    theirs bit for bit.

    References
    ----------
    .. [1] Blender, ``BKE_nurb_handle_calc`` and ``BKE_fcurve_handles_recalc``
       (``blenkernel/intern/curve.cc``, ``fcurve.cc``).
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", SIGGRAPH 1984.

    Examples
    --------
    >>> from motioncurves.tangents.bulk import resolve
    >>> import numpy as np
    >>> from motioncurves.columns import KeyTable
    >>> table = KeyTable.of_arrays([{"t": np.arange(3.0), "v": np.array([0.0, 1.0, 0.0]),
    ...                              "tangent": "catmull_rom"}])
    >>> hin, hout = resolve(table)
    >>> hout[1].tolist()
    [0.3333333333333333, 0.0]
    """
    from ..columns import Layout

    K = table.n_keys
    lay = Layout(table.key_offsets)
    hin = np.full((K, 2), np.nan)
    hout = np.full((K, 2), np.nan)
    if K == 0:
        return hin, hout
    m_in, m_out = table.m_in, table.m_out
    seg = _Segments(table, lay)
    resolve_explicit(table, lay, seg, hin, hout)
    if np.isin(m_in, _CLASSIC).any() or np.isin(m_out, _CLASSIC).any():
        resolve_classic(table, lay, seg, hin, hout)
    if np.isin(m_in, _MAYA).any() or np.isin(m_out, _MAYA).any():
        resolve_maya(table, lay, hin, hout)
    if np.isin(m_in, _BLENDERISH).any() or np.isin(m_out, _BLENDERISH).any():
        from . import blender_bulk

        blender_bulk.resolve_auto(table, lay, hin, hout)
    align(m_in, m_out, hin, hout, np.ones(K, bool))
    return hin, hout


class _Segments:
    """Per key k < K-1: the segment to the next key (garbage where k is a channel's last key)."""

    __slots__ = ("dt", "dv", "secant")

    def __init__(self, table: KeyTable, lay: Layout) -> None:
        t, v, vin = table.t, table.v, table.vin
        dt = np.empty(len(t))
        dv = np.empty(len(t))
        dt[:-1] = t[1:] - t[:-1]
        dv[:-1] = vin[1:] - v[:-1]
        dt[-1] = dv[-1] = np.nan
        dt[lay.last] = np.nan
        dv[lay.last] = np.nan
        self.dt, self.dv = dt, dv
        with np.errstate(divide="ignore", invalid="ignore"):
            self.secant = dv / dt


def _prev(x: np.ndarray, lay: Layout, fill: np.ndarray | float) -> np.ndarray:
    """x[k - 1] for every key (``fill`` at a channel's first key)."""
    out = np.empty_like(x)
    out[1:] = x[:-1]
    out[lay.first] = fill if np.ndim(fill) == 0 else np.asarray(fill)[lay.first]
    return out


# ------------------------------------------------------------------------------------------------
# explicit (tangents.explicit)
# ------------------------------------------------------------------------------------------------


def resolve_explicit(table: KeyTable, lay: Layout, seg: _Segments, hin: np.ndarray, hout: np.ndarray) -> None:
    """free/aligned as given, vector and flat (:func:`.explicit.resolve_explicit`)."""
    m_in, m_out = table.m_in, table.m_out
    for modes, given, h in ((m_in, table.hin, hin), (m_out, table.hout, hout)):
        sel = ((modes == FREE) | (modes == ALIGNED)) & ~np.isnan(given[:, 0])
        h[sel] = given[sel]
    vec_in, vec_out = m_in == VECTOR, m_out == VECTOR
    flat_in, flat_out = m_in == FLAT, m_out == FLAT
    if not (vec_in.any() or vec_out.any() or flat_in.any() or flat_out.any()):
        return
    one = lay.nk == 1
    hin[(vec_in | flat_in) & one] = 0.0
    hout[(vec_out | flat_out) & one] = 0.0
    many = ~one
    # the segment after a key (the last key: the one before it), and before it (the first: after)
    dt_next = np.where(lay.last, _prev(seg.dt, lay, np.nan), seg.dt)
    dv_next = np.where(lay.last, _prev(seg.dv, lay, np.nan), seg.dv)
    dt_prev = np.where(lay.first, seg.dt, _prev(seg.dt, lay, np.nan))
    dv_prev = np.where(lay.first, seg.dv, _prev(seg.dv, lay, np.nan))
    s = vec_out & many
    hout[s, 0] = dt_next[s] / 3.0
    hout[s, 1] = dv_next[s] / 3.0
    s = vec_in & many
    hin[s, 0] = -dt_prev[s] / 3.0
    hin[s, 1] = -dv_prev[s] / 3.0
    s = flat_out & many
    hout[s, 0] = dt_next[s] / 3.0
    hout[s, 1] = 0.0
    s = flat_in & many
    hin[s, 0] = -dt_prev[s] / 3.0
    hin[s, 1] = 0.0


def align(m_in: np.ndarray, m_out: np.ndarray, hin: np.ndarray, hout: np.ndarray, where: np.ndarray) -> None:
    """Turn the in handle of keys aligned on both sides (among ``where``) to line up with their
    out handle (:func:`.explicit.align`)."""
    idx = np.flatnonzero((m_in == ALIGNED) & (m_out == ALIGNED) & where)
    if not len(idx):
        return
    ox, oy = hout[idx, 0], hout[idx, 1]
    ix, iy = hin[idx, 0], hin[idx, 1]
    lo = np.hypot(ox, oy)
    li = np.hypot(ix, iy)
    keep = (lo == 0.0) | (li == 0.0) | ((np.abs(ix * oy - iy * ox) <= 1e-12 * lo * li) & (ix * ox + iy * oy < 0))
    turn = idx[~keep]
    if len(turn):
        li, lo = li[~keep], lo[~keep]
        hin[turn, 0] = -ox[~keep] * li / lo
        hin[turn, 1] = -oy[~keep] * li / lo


# ------------------------------------------------------------------------------------------------
# Maya (tangents.maya)
# ------------------------------------------------------------------------------------------------


def _sign(x: np.ndarray) -> np.ndarray:
    return np.where(x < 0, -1.0, 1.0)


def maya_slopes(mode: int, table: KeyTable, lay: Layout) -> np.ndarray:
    """Every key's slope under Maya tangent type ``mode`` (:func:`.maya.maya_slopes`)."""
    t, v, vin = table.t, table.v, table.vin
    K = len(t)
    m = np.zeros(K)
    many = lay.nk >= 2
    nxt = np.minimum(np.arange(K) + 1, K - 1)
    prv = np.maximum(np.arange(K) - 1, 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        if mode != MAYA_AUTO:
            f = lay.first & many
            s = (vin[nxt] - v) / (t[nxt] - t)
            near = np.abs(vin[nxt] - v) <= CLAMP_THRESHOLD
            m[f] = np.where((mode == MAYA_CLAMPED) & near, 0.0, s)[f]
            e = lay.last & many
            s = (vin - v[prv]) / (t - t[prv])
            near = np.abs(vin - v[prv]) <= CLAMP_THRESHOLD
            m[e] = np.where((mode == MAYA_CLAMPED) & near, 0.0, s)[e]
        inner = ~lay.first & ~lay.last
        py, y, ny = v[prv], vin, vin[nxt]
        px, x, nx = t[prv], t, t[nxt]
        s = (ny - py) / (nx - px)
        if mode == MAYA_SPLINE:
            r = s
        elif mode == MAYA_CLAMPED:
            near = (np.abs(y - py) <= CLAMP_THRESHOLD) | (np.abs(ny - y) <= CLAMP_THRESHOLD)
            r = np.where(near, 0.0, s)
        else:
            p3 = 3.0 * (y - py) / (x - px)
            n3 = 3.0 * (ny - y) / (nx - x)
            # Python's min/max keep the first of equal values
            lo = np.where(n3 < s, n3, s)
            lo = np.where(p3 < lo, p3, lo)
            hi = np.where(n3 > s, n3, s)
            hi = np.where(p3 > hi, p3, hi)
            r = np.where((_sign(p3) != _sign(n3)) | (_sign(s) != _sign(n3)), 0.0, np.where(n3 >= 0, lo, hi))
        m[inner] = r[inner]
    return m


def resolve_maya(table: KeyTable, lay: Layout, hin: np.ndarray, hout: np.ndarray) -> None:
    """Fill every Maya side (:func:`.maya.resolve_maya`)."""
    t = table.t
    K = len(t)
    nxt = np.minimum(np.arange(K) + 1, K - 1)
    prv = np.maximum(np.arange(K) - 1, 0)
    one = lay.nk == 1
    h_in = np.where(one, 1.0, np.where(lay.first, t[nxt] - t, t - t[prv]))
    h_out = np.where(one, 1.0, np.where(lay.last, t - t[prv], t[nxt] - t))
    for mode in (MAYA_SPLINE, MAYA_CLAMPED, MAYA_AUTO):
        sel_in, sel_out = table.m_in == mode, table.m_out == mode
        if not (sel_in.any() or sel_out.any()):
            continue
        m = maya_slopes(mode, table, lay)
        hin[sel_in, 0] = -h_in[sel_in] / 3.0
        hin[sel_in, 1] = -m[sel_in] * h_in[sel_in] / 3.0
        hout[sel_out, 0] = h_out[sel_out] / 3.0
        hout[sel_out, 1] = m[sel_out] * h_out[sel_out] / 3.0


# ------------------------------------------------------------------------------------------------
# classic (tangents.classic)
# ------------------------------------------------------------------------------------------------


def _periodic_channels(table: KeyTable) -> np.ndarray:
    """Per channel :func:`.classic.is_cyclic`: both sides cycle (or cycle with offset) forever."""
    return cast(np.ndarray, table.pre_ends.forever & table.post_ends.forever)


class _Neighbours:
    """Per key: h and secant of the interval before (hp, dp) and after (hn, dn); NaN where a key
    has none, the wrapped interval in a periodic channel."""

    __slots__ = ("hp", "dp", "hn", "dn")

    def __init__(self, lay: Layout, seg: _Segments, periodic_key: np.ndarray) -> None:
        ko = lay.ko
        last_seg = np.maximum(ko[1:] - 2, 0)[lay.ch]  # a channel's last interval
        first_seg = lay.base
        hp = _prev(seg.dt, lay, np.nan)
        dp = _prev(seg.secant, lay, np.nan)
        wrap = lay.first & periodic_key
        hp[wrap] = seg.dt[last_seg[wrap]]
        dp[wrap] = seg.secant[last_seg[wrap]]
        hn = seg.dt.copy()
        dn = seg.secant.copy()
        wrap = lay.last & periodic_key
        hn[wrap] = seg.dt[first_seg[wrap]]
        dn[wrap] = seg.secant[first_seg[wrap]]
        self.hp, self.dp, self.hn, self.dn = hp, dp, hn, dn


def _end_fill(m: np.ndarray, nb: _Neighbours, scale: np.ndarray) -> None:
    first = np.isnan(nb.dp) & ~np.isnan(nb.dn)
    last = np.isnan(nb.dn) & ~np.isnan(nb.dp)
    m[first] = (scale * nb.dn)[first]
    m[last] = (scale * nb.dp)[last]


def _pchip_edge(h0: np.ndarray, h1: np.ndarray, m0: np.ndarray, m1: np.ndarray) -> np.ndarray:
    """scipy's one-sided three-point PCHIP end slope, for arrays (:func:`.classic._pchip_edge`)."""
    d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    return np.where(np.sign(d) != np.sign(m0), 0.0,
                    np.where((np.sign(m0) != np.sign(m1)) & (np.abs(d) > 3.0 * np.abs(m0)), 3.0 * m0, d))


def resolve_classic(table: KeyTable, lay: Layout, seg: _Segments, hin: np.ndarray, hout: np.ndarray) -> None:
    """Fill every classic side (:func:`.classic.resolve_classic`)."""
    m_in, m_out = table.m_in, table.m_out
    K = len(table.t)
    periodic = _periodic_channels(table)[lay.ch]
    one = lay.nk == 1
    nb = _Neighbours(lay, seg, periodic)
    present = set(np.unique(m_in[np.isin(m_in, _CLASSIC)]).tolist()) | set(
        np.unique(m_out[np.isin(m_out, _CLASSIC)]).tolist())
    params = table.params
    slopes: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for mode in sorted(present):
            if mode in (CATMULL, CARDINAL):
                scale = 1.0 - (np.zeros(K) if mode == CATMULL else _param(params, "tension", K))
                m = scale * (nb.hp * nb.dp + nb.hn * nb.dn) / (nb.hp + nb.hn)
                _end_fill(m, nb, scale)
                slopes[mode] = (m, m)
            elif mode == TCB:
                s = 1.0 - _param(params, "tension", K)
                c = _param(params, "continuity", K)
                b = _param(params, "bias", K)
                a_prev = nb.hp * nb.dp
                a_next = nb.hn * nb.dn
                big_h = nb.hp + nb.hn
                mo = s * ((1 + b) * (1 + c) * a_prev + (1 - b) * (1 - c) * a_next) / big_h
                mi = s * ((1 + b) * (1 - c) * a_prev + (1 - b) * (1 + c) * a_next) / big_h
                _end_fill(mo, nb, s)
                _end_fill(mi, nb, s)
                slopes[mode] = (mi, mo)
            elif mode == MONOTONE:
                slopes[mode] = (m := _monotone(lay, seg, nb, periodic), m)
            elif mode == PLATEAU:
                s = (nb.hp * nb.dp + nb.hn * nb.dn) / (nb.hp + nb.hn)
                smooth = (nb.dp * nb.dn > 0) & ~(np.abs(s) > 3.0 * np.minimum(np.abs(nb.dp), np.abs(nb.dn)))
                m = np.where(smooth, s, 0.0)
                m[lay.first | lay.last | (lay.nk < 3)] = 0.0
                slopes[mode] = (m, m)
            else:
                slopes[mode] = _natural_sides(table, lay, seg, periodic)
    for mode, (s_in, s_out) in slopes.items():
        sel = (m_in == mode) & ~one
        hh = np.where(lay.first, seg.dt, _prev(seg.dt, lay, np.nan))[sel]
        hin[sel, 0] = -hh / 3.0
        hin[sel, 1] = -s_in[sel] * hh / 3.0
        sel = (m_out == mode) & ~one
        hh = np.where(lay.last, _prev(seg.dt, lay, np.nan), seg.dt)[sel]
        hout[sel, 0] = hh / 3.0
        hout[sel, 1] = s_out[sel] * hh / 3.0
    hin[np.isin(m_in, _CLASSIC) & one] = 0.0
    hout[np.isin(m_out, _CLASSIC) & one] = 0.0


def _param(params: np.ndarray | None, name: str, K: int) -> np.ndarray:
    from ..columns import PARAMS

    return np.zeros(K) if params is None else params[:, PARAMS.index(name)]


def _monotone(lay: Layout, seg: _Segments, nb: _Neighbours, periodic: np.ndarray) -> np.ndarray:
    """PCHIP slopes (:func:`.classic.monotone_slopes`)."""
    w1 = 2.0 * nb.hn + nb.hp
    w2 = nb.hn + 2.0 * nb.hp
    zero = (np.sign(nb.dp) != np.sign(nb.dn)) | (nb.dp == 0) | (nb.dn == 0)
    m = (w1 + w2) / (w1 / nb.dp + w2 / nb.dn)
    m = np.where(zero, 0.0, m)
    K = len(m)
    nxt = np.minimum(np.arange(K) + 1, K - 1)
    prv = np.maximum(np.arange(K) - 1, 0)
    big = (lay.nk >= 3) & ~periodic
    f = lay.first & big
    m[f] = _pchip_edge(seg.dt, seg.dt[nxt], seg.secant, seg.secant[nxt])[f]
    e = lay.last & big
    p2 = np.maximum(np.arange(K) - 2, 0)
    m[e] = _pchip_edge(seg.dt[prv], seg.dt[p2], seg.secant[prv], seg.secant[p2])[e]
    two = (lay.nk == 2) & ~periodic
    m[two] = np.where(lay.first, seg.secant, seg.secant[prv])[two]
    return m


def _natural_sides(table: KeyTable, lay: Layout, seg: _Segments, periodic: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Slopes (m_in, m_out) of every natural side, by runs (:func:`.classic._natural_sides`)."""
    from ..columns import INTERP_CODE, _ranges

    K = len(table.t)
    m_in, m_out = table.m_in, table.m_out
    nxt = np.minimum(np.arange(K) + 1, K - 1)
    in_run = (table.interp == INTERP_CODE["bezier"]) & (m_out == NATURAL) & (m_in[nxt] == NATURAL) & ~lay.last
    run_in = np.full(K, np.nan)
    run_out = np.full(K, np.nan)
    # runs: maximal chains of in-run segments (segment k: keys k, k+1)
    # (a channel's last key starts no segment, so no run crosses into the next channel)
    starts = np.flatnonzero(in_run & ~np.concatenate([[False], in_run[:-1]]))
    ends = np.flatnonzero(in_run & ~np.concatenate([in_run[1:], [False]]))
    nseg = ends - starts + 1  # intervals per run
    ch = lay.ch[starts]
    whole = periodic[starts] & (nseg == lay.n[ch] - 1)
    # periodic channels whose one run covers every interval: the periodic spline
    if whole.any():
        st, ln = starts[whole], nseg[whole]
        rows = _ranges(st, ln)
        off = np.zeros(len(st) + 1, np.int64)
        np.cumsum(ln, out=off[1:])
        h, d = seg.dt[rows], seg.secant[rows]
        first = off[:-1]
        last = off[1:] - 1
        hp = np.empty_like(h)
        dp = np.empty_like(d)
        hp[1:], dp[1:] = h[:-1], d[:-1]
        hp[first], dp[first] = h[last], d[last]
        a, b, c, r = hn_rows(hp, dp, h, d)
        m = tridiagonal.periodic_solve(a, b, c, r, off)
        run_in[rows] = m
        run_out[rows] = m
        lastkey = st + ln  # the channel's last key takes m_N = m_0
        run_in[lastkey] = m[first]
        run_out[lastkey] = m[first]
    open_ = ~whole
    if open_.any():
        st, ln = starts[open_], nseg[open_]
        two = ln == 1
        # a run of one interval (two keys): the straight line
        s2 = st[two]
        run_out[s2] = seg.secant[s2]
        run_in[s2 + 1] = seg.secant[s2]
        st, ln = st[~two], ln[~two]
        if len(st):
            nk = ln + 1  # keys per run
            rows = _ranges(st, nk)
            off = np.zeros(len(st) + 1, np.int64)
            np.cumsum(nk, out=off[1:])
            f, e = off[:-1], off[1:] - 1
            h = seg.dt[rows]
            d = seg.secant[rows]
            sub = np.zeros(len(rows))
            diag = np.zeros(len(rows))
            sup = np.zeros(len(rows))
            rhs = np.zeros(len(rows))
            inner = np.ones(len(rows), bool)
            inner[f] = False
            inner[e] = False
            ii = np.flatnonzero(inner)
            a, b, c, r = hn_rows(h[ii - 1], d[ii - 1], h[ii], d[ii])
            sub[ii], diag[ii], sup[ii], rhs[ii] = a, b, c, r
            diag[f], sup[f], rhs[f] = 2.0 * h[f], h[f], 3.0 * h[f] * d[f]
            sub[e], diag[e], rhs[e] = h[e - 1], 2.0 * h[e - 1], 3.0 * h[e - 1] * d[e - 1]
            m = tridiagonal.solve(sub, diag, sup, rhs, off)
            out_rows = np.ones(len(rows), bool)
            out_rows[e] = False
            in_rows = np.ones(len(rows), bool)
            in_rows[f] = False
            run_out[rows[out_rows]] = m[out_rows]
            run_in[rows[in_rows]] = m[in_rows]
    d = seg.secant
    prv = np.maximum(np.arange(K) - 1, 0)
    si = run_in.copy()
    so = run_out.copy()
    miss = (m_in == NATURAL) & np.isnan(run_in)
    use = miss & (m_out == NATURAL) & ~np.isnan(run_out)
    si[use] = run_out[use]
    rest = miss & ~use
    si[rest] = np.where(lay.first, d, d[prv])[rest]
    miss = (m_out == NATURAL) & np.isnan(run_out)
    use = miss & (m_in == NATURAL) & ~np.isnan(run_in)
    so[use] = run_in[use]
    rest = miss & ~use
    so[rest] = np.where(lay.last, d[prv], d)[rest]
    return si, so


def hn_rows(hp: np.ndarray, dp: np.ndarray, hn: np.ndarray, dn: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The natural spline's C2 rows (:func:`.classic._c2_rows`)."""
    return hn, 2.0 * (hp + hn), hp, 3.0 * (hn * dp + hp * dn)

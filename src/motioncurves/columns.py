"""Many keyed channels at once: their keys as columns, checked, resolved and compiled in bulk.

A clip of 10^4 channels built key object by key object, and compiled channel by channel, spends
almost all its time in Python. A :class:`KeyTable` holds the keys of every keyed channel of a clip
in one set of flat arrays instead, channel c owning the keys ``key_offsets[c]:key_offsets[c+1]``:

====================  ==========  ===========================================================
array                 shape       meaning
====================  ==========  ===========================================================
``key_offsets``       (C+1,)      int64 channel offsets into the key arrays
``t``, ``v``          (K,)        key times (strictly increasing per channel) and values
``vin``               (K,)        the value each key is approached with (``v_in``, else ``v``)
``interp``            (K,)        int8 index into :data:`~motioncurves.keys.INTERPS`
``m_in``, ``m_out``   (K,)        int8 index into :data:`~motioncurves.keys.TANGENTS`
``hin``, ``hout``     (K, 2)      handles as given (dt, dv); NaN where a key gives none
``dual``              (K,)        bool, the key has ``v_in`` (None: no key has)
``easing``            (K,)        int8 index into :data:`~motioncurves.keys.EASINGS` (None: all auto)
``params``            (K, 6)      back, amplitude, period, tension, continuity, bias (None: defaults)
``key_meta``          K           per-key ``meta`` (None: no key has any)
====================  ==========  ===========================================================

and one entry per channel of its settings (``weighted``, ``auto_smoothing``, ``anti_regression``,
``pre``, ``post``, ``frames_per_unit``). :func:`check` validates every key of every channel with
array operations (the first problem is then named by the key-by-key check of
:class:`~motioncurves.curve.Curve`, with its message); :func:`resolve_handles`
(:func:`motioncurves.tangents.bulk.resolve`) finds every handle of every channel at once, and
:func:`compile_table` packs the engine's :class:`~motioncurves.piecewise.SegmentTable` straight
from the arrays, without a step per channel in Python. Both follow the per-channel path
(:class:`~motioncurves.curve.Curve` compiled alone, which stays the reference) operation for
operation, so the two agree bit for bit (tests/test_columns.py).

Inner loops are not handled here: a channel with one is compiled on its own.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from itertools import repeat
from operator import attrgetter, is_not
from typing import Any

import numpy as np

from .errors import FormatError
from .extrapolation import MODE_CODES, SEAM_CODES, Extrapolation
from .keys import (
    BASIC_INTERPS,
    DEFAULT_AMPLITUDE,
    DEFAULT_BACK,
    DEFAULT_PERIOD,
    EASING_INTERPS,
    EASINGS,
    GIVEN_TANGENTS,
    INTERPS,
    TANGENTS,
    Key,
    KeyColumns,
)
from .piecewise import BEZIER, EASING, MIN_WIDTH, POLY, SegmentTable

__all__ = ["KeyTable", "check", "resolve_handles", "compile_table", "INTERP_CODE", "TANGENT_CODE", "EASING_CODE",
           "PARAMS", "PARAM_DEFAULTS"]

INTERP_CODE = {name: i for i, name in enumerate(INTERPS)}
TANGENT_CODE = {name: i for i, name in enumerate(TANGENTS)}
EASING_CODE = {name: i for i, name in enumerate(EASINGS)}
#: the per-key parameters of ``params``, in column order, and their defaults
PARAMS = ("back", "amplitude", "period", "tension", "continuity", "bias")
PARAM_DEFAULTS = (DEFAULT_BACK, DEFAULT_AMPLITUDE, DEFAULT_PERIOD, 0.0, 0.0, 0.0)
SMOOTHINGS = ("none", "continuous_acceleration")
ANTI_REGRESSIONS = ("contain", "keep_ratio", "keep_start")
_GIVEN = np.array([TANGENT_CODE[m] for m in GIVEN_TANGENTS], np.int8)
_N_BASIC = len(BASIC_INTERPS)
_HOLD = Extrapolation()
#: the Key fields :meth:`KeyTable.of_curves` reads (the rare ones in one fetch, compared with their defaults)
(_GET_T, _GET_V, _GET_V_IN, _GET_INTERP, _GET_TANGENT, _GET_IN, _GET_OUT) = map(
    attrgetter, ("t", "v", "v_in", "interp", "tangent", "in_handle", "out_handle"))
_GET_RARE = attrgetter("easing", *PARAMS, "meta")
_RARE_DEFAULTS = ("auto", *PARAM_DEFAULTS, None)


class Ends:
    """One side's extrapolation of every channel as arrays (engine codes; ``slope`` NaN where the
    end key decides it). Built through a cache of the distinct :class:`Extrapolation` values, so
    that 10^5 channels sharing a few cost 10^5 dictionary look-ups."""

    __slots__ = ("mode", "base", "count", "beyond", "seam", "slope", "forever", "cyclic")
    mode: np.ndarray
    base: np.ndarray
    count: np.ndarray
    beyond: np.ndarray
    seam: np.ndarray
    slope: np.ndarray
    forever: np.ndarray
    cyclic: np.ndarray

    def __init__(self, sides: Sequence[Extrapolation]) -> None:
        by_id: dict[int, int] = {}
        cache: dict[Extrapolation, int] = {}
        rows: list[tuple[int, int, int, int, int, float, bool, bool]] = []
        ids = list(map(id, sides))
        for i, e in zip(ids, sides, strict=True):
            if i not in by_id:
                by_id[i] = cache.setdefault(e, len(cache))
        which = np.fromiter(map(by_id.__getitem__, ids), np.int64, len(ids))
        for e in cache:
            rows.append((MODE_CODES[e.mode], MODE_CODES[e.base], int(e.count or 0), MODE_CODES[e.beyond],
                         SEAM_CODES[e.seam], math.nan if e.slope is None else float(e.slope),
                         e.mode in ("cycle", "cycle_offset") and e.count is None, e.cyclic))
        cols = list(zip(*rows, strict=True)) if rows else [()] * 8
        for name, col, dt in zip(self.__slots__, cols, (np.int8, np.int8, np.int64, np.int8, np.int8, float, bool,
                                                         bool), strict=True):
            setattr(self, name, np.asarray(col, dtype=dt)[which] if len(which) else np.zeros(0, dt))


@dataclass(frozen=True, eq=False)
class KeyTable:
    """The keys and settings of C keyed channels as flat columns (see the module docstring).

    Immutable by convention: the arrays are made read-only. Build one with :meth:`of_arrays`
    (the readers), :meth:`of_curves`, or the loader's own parse (:mod:`motioncurves.format`).

    Parameters
    ----------
    key_offsets : (C+1,) int64 array
        Channel c owns the keys ``key_offsets[c]:key_offsets[c+1]``.
    t, v, vin : (K,) float arrays
        Key times, values, and the values keys are approached with (``v_in``, else ``v``).
    interp, m_in, m_out : (K,) int8 arrays
        Codes of the interpolation (:data:`INTERP_CODE`) and of the in and out tangent modes
        (:data:`TANGENT_CODE`).
    hin, hout : (K, 2) float arrays
        Handles (dt, dv) as given; NaN rows where a key gives none.
    weighted : (C,) bool array
        Whether each channel's Bezier handles are weighted.
    smoothing, anti_regression : (C,) int8 arrays
        Indices into ``SMOOTHINGS`` (``none``, ``continuous_acceleration``) and
        ``ANTI_REGRESSIONS`` (``contain``, ``keep_ratio``, ``keep_start``).
    pre, post : tuple of Extrapolation
        Each channel's extrapolation before its first and after its last key.
    frames_per_unit : (C,) float array
        Frames per unit of the channel's time (easing periods are in frames).
    dual : (K,) bool array or None
        Whether each key has ``v_in`` (None: no key has).
    easing : (K,) int8 array or None
        :data:`EASING_CODE` of each key (None: all ``auto``).
    params : (K, 6) float array or None
        The :data:`PARAMS` of each key (None: all at :data:`PARAM_DEFAULTS`).
    key_meta : tuple or None
        Each key's ``meta`` mapping or None (None: no key has any).

    Notes
    -----
    Channel c's keys are rows ``key_offsets[c] <= k < key_offsets[c+1]`` of every per-key
    array, so a key's neighbours within its channel are k - 1 and k + 1 except at the channel's
    ends; every bulk pass (:func:`check`, :func:`resolve_handles`, :func:`compile_table`) works
    on whole columns and finds the ends from the offsets. The optional columns are None when
    every key has the default, so plain documents carry no per-key parameters at all.

    References
    ----------
    .. [1] The motioncurves file format, ``docs/format.md`` (the fields the columns hold).

    Examples
    --------
    >>> from motioncurves.columns import KeyTable
    >>> import numpy as np
    >>> table = KeyTable.of_arrays([{"t": np.arange(3.0), "v": np.zeros(3)},
    ...                             {"t": np.arange(2.0), "v": np.ones(2), "interp": "linear"}])
    >>> table.n_channels, table.n_keys, table.counts().tolist()
    (2, 5, [3, 2])
    """

    key_offsets: np.ndarray
    t: np.ndarray
    v: np.ndarray
    vin: np.ndarray
    interp: np.ndarray
    m_in: np.ndarray
    m_out: np.ndarray
    hin: np.ndarray
    hout: np.ndarray
    weighted: np.ndarray
    smoothing: np.ndarray
    anti_regression: np.ndarray
    pre: tuple[Extrapolation, ...]
    post: tuple[Extrapolation, ...]
    frames_per_unit: np.ndarray
    dual: np.ndarray | None = None
    easing: np.ndarray | None = None
    params: np.ndarray | None = None
    key_meta: tuple[Mapping[str, Any] | None, ...] | None = None

    @property
    def pre_ends(self) -> Ends:
        """The ``pre`` sides as arrays (cached)."""
        e = self.__dict__.get("_pre_ends")
        if e is None:
            e = self.__dict__["_pre_ends"] = Ends(self.pre)
        return e

    @property
    def post_ends(self) -> Ends:
        """The ``post`` sides as arrays (cached)."""
        e = self.__dict__.get("_post_ends")
        if e is None:
            e = self.__dict__["_post_ends"] = Ends(self.post)
        return e

    def __post_init__(self) -> None:
        for name in ("key_offsets", "t", "v", "vin", "interp", "m_in", "m_out", "hin", "hout", "weighted",
                     "smoothing", "anti_regression", "frames_per_unit", "dual", "easing", "params"):
            a = getattr(self, name)
            if a is not None:
                a.setflags(write=False)

    @property
    def n_channels(self) -> int:
        return len(self.key_offsets) - 1

    @property
    def n_keys(self) -> int:
        return len(self.t)

    def counts(self) -> np.ndarray:
        """Keys per channel."""
        return np.diff(self.key_offsets)

    # -- building ------------------------------------------------------------------------------
    @classmethod
    def of_arrays(cls, channels: Sequence[Mapping[str, Any]]) -> KeyTable:
        """A table from per-channel arrays, one mapping per channel (the readers' constructor).

        Each mapping gives ``t`` and ``v`` (length n) and optionally ``interp`` and ``tangent``
        (a name for every key, or one per key; a tangent as a name or an (in, out) pair; an
        integer array gives the codes, :data:`INTERP_CODE` or :data:`TANGENT_CODE`, of each key),
        ``in``/``out`` handles ((n, 2), NaN rows for none), ``v_in`` (length n, NaN where a key is
        not dual valued), ``key_meta`` (length n, each key's ``meta`` or None) and the channel
        settings ``weighted``, ``auto_smoothing``,
        ``anti_regression``, ``pre``, ``post``, ``frames_per_unit``. Nothing is checked here
        (see :func:`check`).
        """
        counts = np.array([len(ch["t"]) for ch in channels], np.int64)
        C = len(channels)
        ko = np.zeros(C + 1, np.int64)
        np.cumsum(counts, out=ko[1:])
        k = int(ko[-1])

        def cat(name: str) -> np.ndarray | None:
            if not any(name in ch and ch[name] is not None for ch in channels):
                return None
            return np.concatenate([np.asarray(ch[name], dtype=float).reshape(n, *((2,) if name in ("in", "out")
                                                                                     else ()))
                                   if ch.get(name) is not None else
                                   np.full((n, 2) if name in ("in", "out") else n, np.nan)
                                   for ch, n in zip(channels, counts.tolist(), strict=True)])

        def codes(values: list[Any], table: Mapping[str, int], side: int) -> np.ndarray:
            if all(isinstance(x, str) for x in values):
                return np.repeat(np.array([table[x] for x in values], np.int8), counts)
            out = np.empty(k, np.int8)
            for x, a, b in zip(values, ko[:-1].tolist(), ko[1:].tolist(), strict=True):
                if isinstance(x, str):
                    out[a:b] = table[x]
                elif isinstance(x, np.ndarray) and x.dtype.kind in "iu":
                    out[a:b] = x  # the codes themselves
                elif len(x) == 2 and all(isinstance(y, str) for y in x) and b - a != 2 and side >= 0:
                    out[a:b] = table[x[side]]
                else:
                    out[a:b] = [table[y if isinstance(y, str) else y[max(side, 0)]] for y in x]
            return out

        t = cat("t")
        v = cat("v")
        t = np.zeros(0) if t is None else t
        v = np.zeros(0) if v is None else v
        vin_raw = cat("v_in")
        dual = None if vin_raw is None else ~np.isnan(vin_raw)
        if dual is not None and not dual.any():
            dual = None
        vin = v if dual is None or vin_raw is None else np.where(dual, vin_raw, v)
        tangents = [ch.get("tangent", "auto_clamped") for ch in channels]
        hin, hout = cat("in"), cat("out")
        key_meta: tuple[Any, ...] | None = None
        if any(ch.get("key_meta") is not None for ch in channels):
            key_meta = tuple(m for ch, n in zip(channels, counts.tolist(), strict=True)
                             for m in (ch.get("key_meta") or (None,) * n))
            if all(m is None for m in key_meta):
                key_meta = None
        return cls(
            key_offsets=ko, t=t, v=v, vin=vin,
            interp=codes([ch.get("interp", "bezier") for ch in channels], INTERP_CODE, -1),
            m_in=codes(tangents, TANGENT_CODE, 0), m_out=codes(tangents, TANGENT_CODE, 1),
            hin=_no_handles(k) if hin is None else hin, hout=_no_handles(k) if hout is None else hout,
            weighted=np.array([bool(ch.get("weighted", True)) for ch in channels], bool),
            smoothing=np.array([SMOOTHINGS.index(ch.get("auto_smoothing", "continuous_acceleration"))
                                for ch in channels], np.int8),
            anti_regression=np.array([ANTI_REGRESSIONS.index(ch.get("anti_regression", "contain"))
                                      for ch in channels], np.int8),
            pre=tuple(Extrapolation.of(ch.get("pre", _HOLD)) for ch in channels),
            post=tuple(Extrapolation.of(ch.get("post", _HOLD)) for ch in channels),
            frames_per_unit=np.array([float(ch.get("frames_per_unit", 1.0)) for ch in channels]),
            dual=dual, key_meta=key_meta,
        )

    @classmethod
    def of_curves(cls, curves: Sequence[Any]) -> KeyTable:
        """The table of keyed curves (:class:`~motioncurves.curve.Curve`, without inner loops)."""
        keys = [k for c in curves for k in c.keys]
        counts = [len(c.keys) for c in curves]
        ko = np.zeros(len(curves) + 1, np.int64)
        np.cumsum(counts, out=ko[1:])
        K = len(keys)
        # a pass per common field, and one over the rare ones (all at their defaults in most clips)
        t = np.fromiter(map(_GET_T, keys), float, K)
        v = np.fromiter(map(_GET_V, keys), float, K)
        v_in = list(map(_GET_V_IN, keys))
        dual = np.fromiter(map(is_not, v_in, repeat(None)), bool, K)
        vin = np.where(dual, np.array([math.nan if x is None else x for x in v_in], dtype=float), v) \
            if dual.any() else v
        nan2 = (math.nan, math.nan)
        hin = np.array([nan2 if h is None else h for h in map(_GET_IN, keys)], dtype=float).reshape(-1, 2)
        hout = np.array([nan2 if h is None else h for h in map(_GET_OUT, keys)], dtype=float).reshape(-1, 2)
        pair_code: dict[tuple[str, str], int] = {}
        pairs = np.fromiter((pair_code.setdefault(p, len(pair_code)) for p in map(_GET_TANGENT, keys)), np.int64, K)
        pair_in = np.array([TANGENT_CODE[p[0]] for p in pair_code], np.int8)
        pair_out = np.array([TANGENT_CODE[p[1]] for p in pair_code], np.int8)
        rare = list(map(_GET_RARE, keys))
        easing: np.ndarray | None = None
        params: np.ndarray | None = None
        meta: tuple[Any, ...] | None = None
        if rare.count(_RARE_DEFAULTS) != K:
            cols = list(zip(*rare, strict=True))
            easing = np.fromiter(map(EASING_CODE.__getitem__, cols[0]), np.int8, K)
            params = np.array(cols[1:1 + len(PARAMS)], dtype=float).T.reshape(-1, len(PARAMS))
            meta = cols[-1]
        if easing is not None and not easing.any():
            easing = None
        if params is not None and np.array_equal(params, np.broadcast_to(PARAM_DEFAULTS, params.shape)):
            params = None
        if meta is not None and all(m is None for m in meta):
            meta = None
        return cls(
            key_offsets=ko, t=t, v=v, vin=vin,
            interp=np.fromiter(map(INTERP_CODE.__getitem__, map(_GET_INTERP, keys)), np.int8, K),
            m_in=pair_in[pairs] if K else np.zeros(0, np.int8), m_out=pair_out[pairs] if K else np.zeros(0, np.int8),
            hin=hin, hout=hout,
            weighted=np.array([c.weighted for c in curves], bool),
            smoothing=np.array([SMOOTHINGS.index(c.auto_smoothing) for c in curves], np.int8),
            anti_regression=np.array([ANTI_REGRESSIONS.index(c.anti_regression) for c in curves], np.int8),
            pre=tuple(c.pre for c in curves), post=tuple(c.post for c in curves),
            frames_per_unit=np.array([c.frames_per_unit for c in curves], dtype=float),
            dual=dual if dual.any() else None, easing=easing, params=params, key_meta=meta,
        )

    def select(self, rows: np.ndarray) -> KeyTable:
        """The table of channels ``rows`` (in that order)."""
        rows = np.asarray(rows, dtype=np.int64)
        counts = self.counts()[rows]
        ko = np.zeros(len(rows) + 1, np.int64)
        np.cumsum(counts, out=ko[1:])
        idx = _ranges(self.key_offsets[rows], counts)
        pick = [int(r) for r in rows]
        return KeyTable(
            key_offsets=ko, t=self.t[idx], v=self.v[idx], vin=self.vin[idx], interp=self.interp[idx],
            m_in=self.m_in[idx], m_out=self.m_out[idx], hin=self.hin[idx], hout=self.hout[idx],
            weighted=self.weighted[rows], smoothing=self.smoothing[rows],
            anti_regression=self.anti_regression[rows], pre=tuple(self.pre[r] for r in pick),
            post=tuple(self.post[r] for r in pick), frames_per_unit=self.frames_per_unit[rows],
            dual=None if self.dual is None else self.dual[idx],
            easing=None if self.easing is None else self.easing[idx],
            params=None if self.params is None else self.params[idx],
            key_meta=None if self.key_meta is None else tuple(self.key_meta[int(i)] for i in idx),
        )

    # -- per channel ---------------------------------------------------------------------------
    def key_columns(self, c: int) -> KeyColumns:
        """Channel c's :class:`~motioncurves.keys.KeyColumns` (read-only arrays)."""
        a, b = int(self.key_offsets[c]), int(self.key_offsets[c + 1])
        names_t = np.array(TANGENTS, dtype=object)
        names_i = np.array(INTERPS, dtype=object)
        cols = KeyColumns(self.t[a:b].copy(), self.v[a:b].copy(), self.vin[a:b].copy(), names_t[self.m_in[a:b]],
                          names_t[self.m_out[a:b]], names_i[self.interp[a:b]])
        for x in cols:
            x.setflags(write=False)
        return cols

    def keys(self, c: int) -> tuple[Key, ...]:
        """Channel c's keys as :class:`~motioncurves.keys.Key` objects (what the file said: handles
        only where given)."""
        a, b = int(self.key_offsets[c]), int(self.key_offsets[c + 1])
        t = self.t[a:b].tolist()
        v = self.v[a:b].tolist()
        interp = [INTERPS[i] for i in self.interp[a:b].tolist()]
        tg = [(TANGENTS[i], TANGENTS[o]) for i, o in zip(self.m_in[a:b].tolist(), self.m_out[a:b].tolist(),
                                                          strict=True)]
        hin = [None if x != x else (x, y) for x, y in self.hin[a:b].tolist()]
        hout = [None if x != x else (x, y) for x, y in self.hout[a:b].tolist()]
        if self.dual is None and self.easing is None and self.params is None and self.key_meta is None:
            return tuple(map(Key.plain, t, v, interp, tg, hin, hout))
        out = []
        for j in range(b - a):
            kw: dict[str, Any] = {}
            if self.dual is not None and self.dual[a + j]:
                kw["v_in"] = float(self.vin[a + j])
            if self.easing is not None:
                kw["easing"] = EASINGS[int(self.easing[a + j])]
            if self.params is not None:
                kw.update(zip(PARAMS, self.params[a + j].tolist(), strict=True))
            if self.key_meta is not None:
                kw["meta"] = self.key_meta[a + j]
            out.append(Key(t[j], v[j], interp[j], tg[j], hin[j], hout[j], **kw))
        return tuple(out)


def table_of(curves: Sequence[Any]) -> KeyTable:
    """The key table of keyed curves (:class:`~motioncurves.curve.Curve` without inner loops), with
    each curve's own settings: the key columns of table-backed curves are taken from their tables
    (no Key objects are made), the others' from their keys."""
    from .curve import ANTI_REGRESSION, AUTO_SMOOTHING

    srcs: list[KeyTable] = []
    where: dict[int, int] = {}
    tab = np.empty(len(curves), np.int64)
    row = np.empty(len(curves), np.int64)
    fresh = []
    for i, c in enumerate(curves):
        src = c.__dict__.get("_src")
        if src is None:
            fresh.append(i)
            continue
        j = where.setdefault(id(src[0]), len(srcs))
        if j == len(srcs):
            srcs.append(src[0])
        tab[i], row[i] = j, src[1]
    if fresh:
        tab[fresh] = len(srcs)
        row[fresh] = np.arange(len(fresh))
        srcs.append(KeyTable.of_curves([curves[i] for i in fresh]))
    counts = np.empty(len(curves), np.int64)
    for j, s in enumerate(srcs):
        m = tab == j
        counts[m] = s.counts()[row[m]]
    ko = np.zeros(len(curves) + 1, np.int64)
    np.cumsum(counts, out=ko[1:])
    K = int(ko[-1])
    single = len(srcs) == 1 and np.array_equal(row, np.arange(srcs[0].n_channels)) if srcs else False
    if single:
        s0 = srcs[0]
        cols: dict[str, Any] = {name: getattr(s0, name) for name in ("t", "v", "vin", "interp", "m_in", "m_out", "hin",
                                                                  "hout", "dual", "easing", "params")}
        key_meta = s0.key_meta
    else:
        cols = {"t": np.empty(K), "v": np.empty(K), "vin": np.empty(K), "interp": np.empty(K, np.int8),
                "m_in": np.empty(K, np.int8), "m_out": np.empty(K, np.int8), "hin": np.empty((K, 2)),
                "hout": np.empty((K, 2)), "dual": None, "easing": None, "params": None}
        if any(s.dual is not None for s in srcs):
            cols["dual"] = np.zeros(K, bool)
        if any(s.easing is not None for s in srcs):
            cols["easing"] = np.zeros(K, np.int8)
        if any(s.params is not None for s in srcs):
            cols["params"] = np.tile(np.array(PARAM_DEFAULTS), (K, 1))
        meta_list: list[Any] | None = [None] * K if any(s.key_meta is not None for s in srcs) else None
        for j, s in enumerate(srcs):
            m = np.flatnonzero(tab == j)
            dst = _ranges(ko[:-1][m], counts[m])
            src_idx = _ranges(s.key_offsets[row[m]], counts[m])
            for name in ("t", "v", "vin", "interp", "m_in", "m_out", "hin", "hout"):
                cols[name][dst] = getattr(s, name)[src_idx]
            for name in ("dual", "easing", "params"):
                if getattr(s, name) is not None:
                    cols[name][dst] = getattr(s, name)[src_idx]
            if meta_list is not None and s.key_meta is not None:
                for a, b in zip(dst.tolist(), src_idx.tolist(), strict=True):
                    meta_list[a] = s.key_meta[b]
        key_meta = None if meta_list is None else tuple(meta_list)
    return KeyTable(
        key_offsets=ko, **cols, key_meta=key_meta,
        weighted=np.array([c.weighted for c in curves], bool),
        smoothing=np.array([AUTO_SMOOTHING.index(c.auto_smoothing) for c in curves], np.int8),
        anti_regression=np.array([ANTI_REGRESSION.index(c.anti_regression) for c in curves], np.int8),
        pre=tuple(c.pre for c in curves), post=tuple(c.post for c in curves),
        frames_per_unit=np.array([c.frames_per_unit for c in curves], dtype=float),
    )


def _no_handles(k: int) -> np.ndarray:
    """``hin`` or ``hout`` of k keys none of which gives a handle: a read-only (k, 2) array of NaN
    that takes no memory (one row, broadcast)."""
    return np.broadcast_to(np.array([math.nan, math.nan]), (k, 2))


def _ranges(starts: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """The concatenation of ``arange(s, s + m)`` for every (s, m), vectorised."""
    lengths = np.asarray(lengths, dtype=np.int64)
    total = int(lengths.sum())
    off = np.cumsum(lengths) - lengths
    out: np.ndarray = np.repeat(np.asarray(starts, dtype=np.int64) - off, lengths) + np.arange(total)
    return out


class Layout:
    """Where each key sits in its channel (arrays of K): channel, position, first/last flags."""

    __slots__ = ("ko", "n", "ch", "pos", "first", "last", "base", "nk")

    def __init__(self, key_offsets: np.ndarray) -> None:
        self.ko = key_offsets
        self.n = np.diff(key_offsets)
        self.ch = np.repeat(np.arange(len(self.n)), self.n)
        self.base = key_offsets[:-1][self.ch]
        self.pos = np.arange(int(key_offsets[-1])) - self.base
        self.nk = self.n[self.ch]
        self.first = self.pos == 0
        self.last = self.pos == self.nk - 1


# ------------------------------------------------------------------------------------------------
# checking
# ------------------------------------------------------------------------------------------------


def bad_channels(table: KeyTable) -> np.ndarray:
    """Per channel, whether any key breaks a rule :class:`~motioncurves.curve.Curve` checks
    (numbers finite, times strictly increasing, handles present and pointing the right way;
    codes are valid by construction). Array operations only."""
    ko = table.key_offsets
    C = table.n_channels
    t = table.t
    bad_key = ~np.isfinite(t)
    bad_key |= ~np.isfinite(table.v)
    if table.dual is not None:
        bad_key |= table.dual & ~np.isfinite(table.vin)
    if table.params is not None:
        bad_key |= ~np.isfinite(table.params).all(axis=1)
    if len(t) > 1:
        dec = np.zeros(len(t), bool)
        dec[1:] = ~(t[1:] > t[:-1])
        dec[ko[:-1][ko[:-1] < len(t)]] = False  # a channel's first key follows no key of its own
        bad_key |= dec
    for modes, h, sign in ((table.m_in, table.hin, -1.0), (table.m_out, table.hout, 1.0)):
        absent = np.isnan(h[:, 0])
        bad_key |= absent & ((modes == _GIVEN[0]) | (modes == _GIVEN[1]))
        if not absent.all():
            given = ~absent
            bad_key |= given & ~(np.isfinite(h).all(axis=1) & (h[:, 0] * sign >= 0))
    bad = np.zeros(C, bool)
    hit = np.flatnonzero(bad_key)
    if len(hit):
        bad[np.searchsorted(ko, hit, side="right") - 1] = True
    bad |= np.diff(ko) == 0
    return bad


def check(table: KeyTable, names: Sequence[str] | None = None, file: str | None = None) -> None:
    """Raise the :class:`~motioncurves.errors.FormatError` the per-channel path would raise for
    the first channel whose keys break a rule (named by ``names``), or return.

    Parameters
    ----------
    table : KeyTable
        The channels to check.
    names : sequence of str, optional
        The channels' names, for the error message.
    file : str, optional
        The file they were read from, for the error message.

    Raises
    ------
    FormatError
        For the first channel with a non-finite number, times not strictly increasing, a
        ``free``/``aligned`` side without its handle or a handle pointing the wrong way in
        time, or no keys: the message :class:`~motioncurves.curve.Curve` gives, naming the
        file, channel, key index and field.

    Notes
    -----
    The test is array operations over every key (:func:`bad_channels`): finiteness of t, v,
    ``v_in`` and the key parameters, :math:`t_k > t_{k-1}` within each channel, and for given
    handles dt <= 0 on the in side and dt >= 0 on the out side. Only a channel that fails is
    rebuilt key by key, so that its message is exactly the per-channel path's.

    References
    ----------
    .. [1] The motioncurves file format, ``docs/format.md`` (the rules a key obeys).

    Examples
    --------
    >>> from motioncurves import FormatError
    >>> from motioncurves.columns import KeyTable, check
    >>> import numpy as np
    >>> table = KeyTable.of_arrays([{"t": np.array([0.0, 2.0, 1.0]), "v": np.zeros(3)}])
    >>> try:
    ...     check(table, ["x"], "a.json")
    ... except FormatError as e:
    ...     print(e.channel, e.key, e.field)
    x 2 t
    """
    bad = np.flatnonzero(bad_channels(table))
    if not len(bad):
        return
    from .curve import Curve

    c = int(bad[0])
    try:
        Curve(table.keys(c))
    except FormatError as e:
        raise e.within(file=file, channel=None if names is None else names[c]) from None
    raise AssertionError("a channel failed the bulk check and passed the key-by-key one")  # pragma: no cover


# ------------------------------------------------------------------------------------------------
# handles and compiling
# ------------------------------------------------------------------------------------------------


def resolve_handles(table: KeyTable) -> tuple[np.ndarray, np.ndarray]:
    """Every channel's resolved (in, out) handle offsets, (K, 2) each
    (:func:`motioncurves.tangents.bulk.resolve`).

    Parameters
    ----------
    table : KeyTable
        Checked channels (:func:`check`).

    Returns
    -------
    hin, hout : (K, 2) float arrays
        The in and out handle of every key, (dt, dv) relative to the key.

    Notes
    -----
    The tangent families resolve in the per-channel order (explicit, classic, Maya, Blender's
    automatic handles, then alignment), each over every key of every channel at once; the
    handles equal those of each :class:`~motioncurves.curve.Curve` resolved alone bit for bit.

    References
    ----------
    .. [1] Blender, ``BKE_nurb_handle_calc`` and ``BKE_fcurve_handles_recalc``
       (``blenkernel/intern/curve.cc``, ``fcurve.cc``), the automatic handles.

    Examples
    --------
    >>> from motioncurves.columns import KeyTable, resolve_handles
    >>> import numpy as np
    >>> table = KeyTable.of_arrays([{"t": np.arange(3.0), "v": np.array([0.0, 1.0, 0.0]),
    ...                              "tangent": "vector"}])
    >>> hin, hout = resolve_handles(table)
    >>> hout[0].round(6).tolist()
    [0.333333, 0.333333]
    """
    from .tangents import bulk

    return bulk.resolve(table)


def _end_slopes(table: KeyTable, n: np.ndarray, hin: np.ndarray, hout: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per channel, the slopes of linear extrapolation (:func:`motioncurves.curve.end_slopes`)."""
    ko = table.key_offsets
    f, l = ko[:-1], ko[1:] - 1
    t, v, vin = table.t, table.v, table.vin
    code = table.interp
    out = []
    for side, key, other, h in (("pre", f, np.minimum(f + 1, l), hin), ("post", l, np.maximum(l - 1, f), hout)):
        lo, hi = np.minimum(key, other), np.maximum(key, other)
        with np.errstate(divide="ignore", invalid="ignore"):
            chord = (vin[hi] - v[lo]) / (t[hi] - t[lo])
            hx, hy = h[key, 0], h[key, 1]
            handle = np.where(hx != 0, hy / np.where(hx != 0, hx, 1.0), 0.0)
        k = code[key]
        slope = np.where((k == INTERP_CODE["constant"]) | (k == INTERP_CODE["step_next"]), 0.0,
                         np.where(k == INTERP_CODE["linear"], np.where(n > 1, chord, 0.0), handle))
        given = (table.pre_ends if side == "pre" else table.post_ends).slope
        out.append(np.where(np.isnan(given), slope, given))
    return out[0], out[1]


def _rule_arrays(ends: Ends, single: np.ndarray) -> dict[str, np.ndarray]:
    """Engine end-rule codes per channel (a single key that cycles uses its base mode)."""
    return {
        "mode": np.where(single & ends.cyclic, ends.base, ends.mode).astype(np.int8),
        "count": ends.count.copy(),
        "beyond": ends.beyond.copy(),
        "seam": ends.seam.copy(),
        "linear_base": ends.base == MODE_CODES["linear"],
    }


def compile_table(table: KeyTable, hin: np.ndarray, hout: np.ndarray, names: Sequence[str] | None = None,
                  file: str | None = None) -> SegmentTable:
    """The engine table of every channel, packed straight from the columns.

    Segment by segment what :func:`motioncurves.curve._compile` does for one channel (the
    interpolation of the key that starts a segment decides its kind; weighted Bezier segments
    repaired by the channel's anti-regression rule and kept as Bezier unless both handles are a
    third of the interval; unweighted ones as Hermite polynomials; easing segments), the end rules
    from the extrapolation, and a single key as one unit segment carrying its post line.

    Parameters
    ----------
    table : KeyTable
        Checked channels (:func:`check`).
    hin, hout : (K, 2) float arrays
        Their resolved handles (:func:`resolve_handles`).
    names : sequence of str, optional
        The channels' names, for error messages.
    file : str, optional
        The file they were read from, for error messages.

    Returns
    -------
    SegmentTable
        One row per channel, in the table's order.

    Raises
    ------
    FormatError
        The per-channel path's error (a vertical handle in an unweighted channel) or, for a
        channel whose segments cannot be represented (non-finite coefficients), the error the
        per-channel compile gives, naming the channel by ``names``.

    Notes
    -----
    An unweighted Bezier segment from (t_0, v_0) with out handle (a, p) to (t_1, v_1) with
    in handle (-b, q) is the cubic Hermite polynomial with end slopes p / a and q / b; a
    weighted one keeps its four control points, after the anti-regression rule makes its time
    monotone, unless both handles are a third of the interval (then it is a polynomial too).
    Linear extrapolation continues with the end segment's slope (the chord of a linear end
    key, the handle's slope of a Bezier one) unless the side gives its own.

    References
    ----------
    .. [1] Farin, G., *Curves and Surfaces for CAGD*, 5th ed., Morgan Kaufmann, 2002, ch. 4
       (Bezier curves) and 7 (Hermite interpolation).

    Examples
    --------
    >>> from motioncurves.columns import KeyTable, compile_table, resolve_handles
    >>> import numpy as np
    >>> from motioncurves.piecewise import evaluate
    >>> table = KeyTable.of_arrays([{"t": np.arange(3.0), "v": np.array([0.0, 2.0, 0.0]),
    ...                              "interp": "linear"}])
    >>> st = compile_table(table, *resolve_handles(table))
    >>> evaluate(st, np.array([0.5, 1.5])).ravel().tolist()
    [1.0, 1.0]
    """
    from .curve import _rescale_rows, anti_regression_arrays, hermite_power_rows

    C = table.n_channels
    ko = table.key_offsets
    n = np.diff(ko)
    t, v, vin = table.t, table.v, table.vin
    K = len(t)
    single = n == 1
    any_single = bool(single.any())
    seg_counts = np.where(single, 1, n - 1)
    seg_offsets = np.zeros(C + 1, np.int64)
    np.cumsum(seg_counts, out=seg_offsets[1:])
    S = int(seg_offsets[-1])
    # segment s starts at key i0[s] (every key but a channel's last; a single key has its unit
    # segment) and ends at key i1[s]
    if any_single:
        last = np.zeros(K, bool)
        last[ko[1:] - 1] = True
        last[ko[:-1][single]] = False
        i0 = np.flatnonzero(~last)
        i1 = np.minimum(i0 + 1, K - 1)
        seg_ch = np.repeat(np.arange(C), seg_counts)
        multi = ~single[seg_ch]
    else:
        keep = np.ones(K, bool)
        keep[ko[1:] - 1] = False
        i0 = np.flatnonzero(keep)
        i1 = i0 + 1
        seg_ch = None
        multi = None
    def chan_of(segs: np.ndarray) -> np.ndarray:
        if seg_ch is not None:
            return np.asarray(seg_ch[segs])
        return np.asarray(np.searchsorted(seg_offsets, segs, "right") - 1)

    code = table.interp[i0]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        h = t[i1] - t[i0]
    v0 = v[i0]
    v1 = vin[i1]
    kinds = np.zeros(S, np.int8)
    knot_values = np.full(S, np.nan)
    bez_code = INTERP_CODE["bezier"]
    is_bez = code == bez_code
    if multi is not None:
        is_bez &= multi
    all_bez = bool(is_bez.all())
    other = None if all_bez else ~is_bez if multi is None else ~is_bez & multi
    # per segment: power rows (S, 4) and, for Bezier and easing segments, the wide rows
    coef4 = np.zeros((S, 4))
    wide: list[tuple[np.ndarray, np.ndarray]] = []
    if other is not None and other.any():
        for name in ("constant", "step_next", "linear"):
            sel = other & (code == INTERP_CODE[name])
            if not sel.any():
                continue
            if name == "constant":
                coef4[sel, 0] = v0[sel]
            elif name == "step_next":
                coef4[sel, 0] = v[i1[sel]]
                knot_values[sel] = v0[sel]
            else:
                coef4[sel, 0] = v0[sel]
                with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                    coef4[sel, 1] = ((v1 - v0) / h)[sel]
    if is_bez.any():
        idx = None if all_bez else np.flatnonzero(is_bez)
        ho = hout[i0] if idx is None else hout[i0[idx]]
        hi = hin[i1] if idx is None else hin[i1[idx]]
        hh = h if idx is None else h[idx]
        nb = len(hh)
        bch = chan_of(np.arange(S) if idx is None else idx)
        w = table.weighted[bch]
        poly = np.ones(nb, bool)
        m0 = np.empty(nb)
        m1 = np.empty(nb)
        if w.any():
            all_w = bool(w.all())
            wi = slice(None) if all_w else np.flatnonzero(w)
            hw = hh[wi]
            how, hiw = ho[wi], hi[wi]
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                a = how[:, 0] / hw
                b = -hiw[:, 0] / hw
            rule = table.anti_regression[bch[wi]]
            rules = np.unique(table.anti_regression[np.unique(bch)]) if C > 1 else table.anti_regression
            if len(rules) == 1:
                a2, b2 = anti_regression_arrays(a, b, ANTI_REGRESSIONS[int(rules[0])])
            else:
                a2, b2 = a.copy(), b.copy()
                for r, name in enumerate(ANTI_REGRESSIONS):
                    sel = rule == r
                    if sel.any():
                        a2[sel], b2[sel] = anti_regression_arrays(a[sel], b[sel], name)
            how = _rescale_rows(how, a, a2, hw, 1.0)
            hiw = _rescale_rows(hiw, b, b2, hw, -1.0)
            third = 1.0 / 3.0
            pw = (np.abs(a2 - third) <= 1e-12) & (np.abs(b2 - third) <= 1e-12)
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                mw0 = how[:, 1] / how[:, 0]
                mw1 = hiw[:, 1] / hiw[:, 0]
            if all_w:
                ho, hi, poly, m0, m1 = how, hiw, pw, mw0, mw1
            else:
                ho, hi = ho.copy(), hi.copy()
                ho[wi], hi[wi], poly[wi], m0[wi], m1[wi] = how, hiw, pw, mw0, mw1
        if not w.all():
            ui = np.flatnonzero(~w)
            hs_out, hs_in = ho[ui], hi[ui]
            vertical = ((hs_out[:, 0] == 0) & (hs_out[:, 1] != 0)) | ((hs_in[:, 0] == 0) & (hs_in[:, 1] != 0))
            if vertical.any():  # the per-channel compile names it (first channel, first key)
                _raise_like_alone(table, int(bch[ui[vertical]].min()), names, file)
            with np.errstate(divide="ignore", invalid="ignore"):
                m0[ui] = np.where(hs_out[:, 0] != 0, hs_out[:, 1] / hs_out[:, 0], 0.0)
                m1[ui] = np.where(hs_in[:, 0] != 0, hs_in[:, 1] / hs_in[:, 0], 0.0)
        all_poly = bool(poly.all())
        if all_poly:
            rows = hermite_power_rows(v0 if idx is None else v0[idx], v1 if idx is None else v1[idx], m0, m1, hh)
            if idx is None:
                coef4 = rows
            else:
                coef4[idx] = rows
        else:
            p = np.flatnonzero(poly)
            sp = p if idx is None else idx[p]
            coef4[sp] = hermite_power_rows(v0[sp], v1[sp], m0[p], m1[p], hh[p])
            q = np.flatnonzero(~poly)
            sq = q if idx is None else idx[q]
            kinds[sq] = BEZIER
            hq, iq = ho[q], hi[q]
            tq, tq1 = t[i0[sq]], t[i1[sq]]
            wide.append((sq, np.stack([tq, tq + hq[:, 0], tq1 + iq[:, 0], tq1,
                                       v0[sq], v0[sq] + hq[:, 1], v1[sq] + iq[:, 1], v1[sq]], axis=1)))
    is_ease = None if other is None else other & (code >= _N_BASIC)
    if is_ease is not None and is_ease.any():
        from . import easing as _easing

        e = np.flatnonzero(is_ease)
        fam = code[e].astype(np.int64) - _N_BASIC
        ez = np.zeros(len(e), np.int64) if table.easing is None else table.easing[i0[e]].astype(np.int64)
        dcode = np.empty(len(e))
        for f in np.unique(fam).tolist():
            for z in np.unique(ez[fam == f]).tolist():
                sel = (fam == f) & (ez == z)
                dcode[sel] = _easing.direction_code(EASING_INTERPS[f], EASINGS[z])
        par = np.broadcast_to(np.array(PARAM_DEFAULTS), (K, len(PARAMS))) if table.params is None else table.params
        kinds[e] = EASING
        rows8 = np.zeros((len(e), MIN_WIDTH))
        rows8[:, 0] = fam
        rows8[:, 1] = dcode
        rows8[:, 2] = v0[e]
        rows8[:, 3] = v1[e]
        rows8[:, 4] = par[i0[e], 0]
        rows8[:, 5] = par[i0[e], 1]
        rows8[:, 6] = par[i0[e], 2] / table.frames_per_unit[chan_of(e)]
        wide.append((e, rows8))
    # end rules
    lay_first, lay_last = ko[:-1], ko[1:] - 1
    pre_slope, post_slope = _end_slopes(table, n, hin, hout)
    pre = _rule_arrays(table.pre_ends, single)
    post = _rule_arrays(table.post_ends, single)
    pre_value = vin[lay_first].copy()
    post_value = v[lay_last].copy()
    delta = v[lay_last] - v[lay_first]
    pre_delta = vin[lay_last] - vin[lay_first]
    # breaks: the key times; a single key's unit segment ends one time unit after it
    if any_single:
        extra = np.flatnonzero(single)
        bpos = seg_offsets[:-1] + np.arange(C)  # where each channel's breaks start
        breaks = np.empty(S + C)
        ch = np.repeat(np.arange(C), n)
        breaks[bpos[ch] + np.arange(K) - ko[:-1][ch]] = t
        breaks[bpos[extra] + 1] = t[lay_first[extra]] + 1.0
        s_single = seg_offsets[:-1][extra]
        line = np.where(post["linear_base"][extra], post_slope[extra], 0.0)
        coef4[s_single] = 0.0
        coef4[s_single, 0] = v[lay_first[extra]]
        coef4[s_single, 1] = line
        post_value[extra] = v[lay_first[extra]] + line
        kinds[s_single] = POLY
        knot_values[s_single] = np.nan
    else:
        breaks = t.copy()
    if wide:
        coef = np.zeros((S, MIN_WIDTH))
        coef[:, :4] = coef4
        for rows_at, vals in wide:
            coef[rows_at] = vals
    else:
        coef = coef4
    if not np.isfinite(coef).all():
        bad = ~np.isfinite(coef).all(axis=1)
        _raise_like_alone(table, int(chan_of(np.flatnonzero(bad)[:1])[0]), names, file)
    return SegmentTable(
        seg_offsets=seg_offsets, breaks=breaks, kinds=kinds, coef=coef, knot_values=knot_values,
        pre_mode=pre["mode"], post_mode=post["mode"], pre_value=pre_value, post_value=post_value,
        pre_slope=np.asarray(pre_slope, dtype=float), post_slope=np.asarray(post_slope, dtype=float),
        pre_count=pre["count"], post_count=post["count"], pre_beyond=pre["beyond"], post_beyond=post["beyond"],
        cycle_delta=delta, pre_cycle_delta=pre_delta, pre_seam=pre["seam"], post_seam=post["seam"],
    )


def _raise_like_alone(table: KeyTable, c: int, names: Sequence[str] | None, file: str | None) -> None:
    """Compile channel c on its own, for the exact error the per-channel path gives."""
    curve = curve_of(table, c)
    chan = None if names is None else names[c]
    try:
        curve.piecewise  # noqa: B018
    except FormatError as e:
        raise e.within(file=file, channel=chan) from None
    except OverflowError:
        raise FormatError("a number is too large for a float64", file=file, channel=chan) from None
    except ValueError as e:
        raise FormatError(str(e), file=file, channel=chan) from None
    raise FormatError("the channel's segments cannot be represented in floating point", file=file,
                      channel=chan)  # pragma: no cover - the alone compile raises first


def curve_of(table: KeyTable, c: int, **fields: Any) -> Any:
    """Channel c as a :class:`~motioncurves.curve.Curve` of Key objects (the per-channel path)."""
    from .curve import Curve

    kw: dict[str, Any] = {"weighted": bool(table.weighted[c]), "auto_smoothing": SMOOTHINGS[int(table.smoothing[c])],
          "anti_regression": ANTI_REGRESSIONS[int(table.anti_regression[c])], "pre": table.pre[c],
          "post": table.post[c], "frames_per_unit": float(table.frames_per_unit[c])}
    kw.update(fields)
    return Curve(table.keys(c), **kw)


# ------------------------------------------------------------------------------------------------
# engine tables
# ------------------------------------------------------------------------------------------------

_CHANNEL_ARRAYS = ("pre_mode", "post_mode", "pre_value", "post_value", "pre_slope", "post_slope", "pre_count",
                   "post_count", "pre_beyond", "post_beyond", "cycle_delta")


def stack_tables(tables: Sequence[SegmentTable], which: np.ndarray, rows: np.ndarray) -> SegmentTable:
    """One engine table whose channel c is channel ``rows[c]`` of ``tables[which[c]]`` (array
    operations only; coefficient rows padded to the widest)."""
    which = np.asarray(which, dtype=np.int64)
    rows = np.asarray(rows, dtype=np.int64)
    C = len(rows)
    if len(tables) == 1 and np.array_equal(rows, np.arange(tables[0].n_channels)):
        return tables[0]
    nseg = np.empty(C, np.int64)
    for j, tb in enumerate(tables):
        m = which == j
        nseg[m] = np.diff(tb.seg_offsets)[rows[m]]
    seg_offsets = np.zeros(C + 1, np.int64)
    np.cumsum(nseg, out=seg_offsets[1:])
    S = int(seg_offsets[-1])
    width = max(tb.coef.shape[1] for tb in tables)
    coef = np.zeros((S, width))
    kinds = np.empty(S, np.int8)
    kv = np.empty(S)
    breaks = np.empty(S + C)
    bo = seg_offsets + np.arange(C + 1)
    per: dict[str, Any] = {}
    for name in _CHANNEL_ARRAYS + ("pre_cycle_delta", "pre_seam", "post_seam"):
        ref = getattr(tables[0], name)
        per[name] = np.empty(C, dtype=np.float64 if ref is None else ref.dtype)
    for j, tb in enumerate(tables):
        m = np.flatnonzero(which == j)
        if not len(m):
            continue
        r = rows[m]
        dst = _ranges(seg_offsets[:-1][m], nseg[m])
        src = _ranges(tb.seg_offsets[r], nseg[m])
        coef[dst, :tb.coef.shape[1]] = tb.coef[src]
        kinds[dst] = tb.kinds[src]
        kv[dst] = tb.knot_values[src]
        breaks[_ranges(bo[:-1][m], nseg[m] + 1)] = tb.breaks[_ranges(tb.break_offsets[r], nseg[m] + 1)]
        for name in _CHANNEL_ARRAYS:
            per[name][m] = getattr(tb, name)[r]
        per["pre_cycle_delta"][m] = (tb.cycle_delta if tb.pre_cycle_delta is None else tb.pre_cycle_delta)[r]
        per["pre_seam"][m] = tb.seams("pre")[r]
        per["post_seam"][m] = tb.seams("post")[r]
    return SegmentTable(seg_offsets=seg_offsets, breaks=breaks, kinds=kinds, coef=coef, knot_values=kv, **per)


def compile_curves(curves: Sequence[Any], names: Sequence[str] | None = None) -> SegmentTable:
    """The engine table of keyed curves (no inner loops), compiled in bulk; each curve keeps the
    result (its handles and its channel of the table), so that a clip built from it later reuses
    them."""
    from .curve import Bulk

    table = table_of(curves)
    hin, hout = resolve_handles(table)
    st = compile_table(table, hin, hout, names)
    hin.setflags(write=False)
    hout.setflags(write=False)
    for i, c in enumerate(curves):
        c.__dict__["_bulk"] = Bulk(hin, hout, st, table, i)
    return st


def curves(channels: Sequence[Mapping[str, Any]], names: Sequence[str] | None = None,
           file: str | None = None) -> list[Any]:
    """Keyed curves from per-channel arrays, all backed by one key table: the readers' bulk
    constructor.

    ``channels`` are :meth:`KeyTable.of_arrays` mappings (``t``, ``v`` and optionally ``interp``,
    ``tangent``, ``in``, ``out``, ``v_in`` and the channel settings), each also giving the
    curve's ``unit``, ``rotation_order`` and ``meta`` if any. Every key of every channel is
    checked at once (:func:`check`: a FormatError names the channel by ``names``, the key and
    the field, as :class:`~motioncurves.curve.Curve` does); no Key objects are made, and the
    clip these curves go into resolves and compiles them all together on first use.

    Examples
    --------
    >>> from motioncurves.columns import curves
    >>> import numpy as np
    >>> from motioncurves import Clip
    >>> t = np.arange(4.0)
    >>> cs = curves([{"t": t, "v": t ** 2, "interp": "linear"}, {"t": t, "v": -t, "interp": "linear"}])
    >>> Clip(dict(zip(["a", "b"], cs))).sample([1.5]).ravel().tolist()
    [2.5, -1.5]
    """
    from .curve import Curve

    table = KeyTable.of_arrays(channels)
    check(table, names, file)
    extras = [{k: ch[k] for k in ("unit", "rotation_order", "meta") if ch.get(k) is not None} for ch in channels]
    return Curve.all_of_table(table, extras)

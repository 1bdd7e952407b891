"""The bulk USD read that ``read_usd`` used up to 2026-12-21 (src/motioncurves/io/usd.py, commit
5f66d13): every knot read into per-channel column mappings (``splines_columns``), then joined into
one key table by :func:`motioncurves.columns.curves`; kept as it was, as the reference the current
reader is compared with (tests/test_usd_bulk_read.py) and the "before" of benchmarks/bench_load.py.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from motioncurves.clip import Clip
from motioncurves.curve import Curve
from motioncurves.errors import FormatError
from motioncurves.format import require_file
from motioncurves.io import _tf
from motioncurves.io._tf import message as tf_message
from motioncurves.io._tf import quieted
from motioncurves.io.usd import (
    _SCALAR_TYPES,
    _extrap_of,
    _interp_name,
    _pxr,
    _time_samples_curve,
    _under,
    spline_to_curve,
)


def splines_columns(splines: list[Any], names: list[str | None], *, file: str | None = None,
                    metas: list[dict[str, Any] | None] | None = None) -> list[dict[str, Any] | Curve]:
    """Ts splines as key columns for :func:`motioncurves.columns.curves`: what
    :func:`spline_to_curve` makes knot by knot (the reference), with no Python step per knot.

    Parameters
    ----------
    splines : list of pxr.Ts.Spline
        The splines, one per channel.
    names : list of str or None
        Each spline's channel name (for errors).
    file : str, optional
        The file they come from (for errors).
    metas : list of dict or None, optional
        Merged into each curve's ``meta["usd"]``.

    Returns
    -------
    list of dict or Curve
        Per spline, the :meth:`~motioncurves.columns.KeyTable.of_arrays` mapping of its keys; a
        spline with inner loops is made by :func:`spline_to_curve` (loops compile channel by
        channel) and returned as its Curve.

    Raises
    ------
    FormatError
        As :func:`spline_to_curve` would, for the first spline (in order) it refuses: no knots, a
        value-block segment (naming the knot), a value-block extrapolation.

    Notes
    -----
    Ts has no bulk accessor for knots, so every knot of every spline goes into one list and each
    field (time, value, the slopes and widths, dual value, next interpolation, tangent algorithms)
    is read over the whole list by one ``map`` of the unbound ``Ts.Knot`` getter into a numpy
    array: about ten pxr calls a knot, no Python bytecode a knot. Hermite widths are a third of
    the adjacent interval, ``(t[i] - t[i-1]) / 3`` (0 outside the knots), the same float64
    operations as :func:`spline_to_curve`, so the two agree bit for bit. Keys with per-key
    metadata (a named tangent algorithm, a slope on a zero-width side) are found by array masks;
    only those get a dict.
    """
    import warnings
    from operator import attrgetter

    _tf.import_pxr()
    from pxr import Ts

    from motioncurves.columns import INTERP_CODE

    metas = metas if metas is not None else [None] * len(splines)
    K = Ts.Knot
    value = attrgetter("value")
    with warnings.catch_warnings():  # (inner loops are deprecated in 26.11: Ts warns on asking)
        warnings.simplefilter("ignore")
        looped = [bool(sp.HasInnerLoops()) for sp in splines]
    knot_lists = [[] if lp else list(sp.GetKnots().values()) for sp, lp in zip(splines, looped, strict=True)]
    counts = np.array([len(k) for k in knot_lists], np.int64)
    offsets = np.zeros(len(splines) + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    knots = [kn for ks in knot_lists for kn in ks]
    n_all = len(knots)
    weighted = [sp.GetCurveType() != Ts.CurveTypeHermite for sp in splines]

    def floats(get: Any, ks: list[Any]) -> np.ndarray:
        return np.fromiter(map(get, ks), float, len(ks))

    t = floats(K.GetTime, knots)
    v = floats(K.GetValue, knots)
    ss = floats(K.GetPreTanSlope, knots)
    so = floats(K.GetPostTanSlope, knots)
    dual = np.fromiter(map(K.IsDualValued, knots), bool, n_all)
    vin = np.full(n_all, math.nan)
    if dual.any():
        idx = np.flatnonzero(dual)
        vin[idx] = floats(K.GetPreValue, [knots[i] for i in idx.tolist()])
    # widths: stored on weighted (Bezier) splines; a third of the adjacent interval on Hermite ones
    ws = np.zeros(n_all)
    wo = np.zeros(n_all)
    first = offsets[:-1][counts > 0]
    last = offsets[1:][counts > 0] - 1
    is_first = np.zeros(n_all, bool)
    is_first[first] = True
    is_last = np.zeros(n_all, bool)
    is_last[last] = True
    w_key = np.repeat(np.array(weighted, bool), counts)
    if w_key.any():
        wi = np.flatnonzero(w_key)
        wk = [knots[i] for i in wi.tolist()]
        ws[wi] = floats(K.GetPreTanWidth, wk)
        wo[wi] = floats(K.GetPostTanWidth, wk)
    if not w_key.all():
        h = ~w_key
        dt = np.diff(t) / 3.0
        hs = h & ~is_first
        ws[hs] = dt[np.flatnonzero(hs) - 1]
        ho = h & ~is_last
        wo[ho] = dt[np.flatnonzero(ho)]
    # next interpolation: held/linear/curve; the last knot's starts no segment (anything else: bezier)
    mode = np.fromiter(map(value, map(K.GetNextInterpolation, knots)), np.int64, n_all)
    interp = np.full(n_all, INTERP_CODE["bezier"], np.int8)
    interp[mode == Ts.InterpHeld.value] = INTERP_CODE["constant"]
    interp[mode == Ts.InterpLinear.value] = INTERP_CODE["linear"]
    known = (mode == Ts.InterpHeld.value) | (mode == Ts.InterpLinear.value) | (mode == Ts.InterpCurve.value)
    bad_knot = np.flatnonzero(~known & ~is_last)
    bad_channel = np.searchsorted(offsets, bad_knot, side="right") - 1
    # per-key metadata: a named tangent algorithm, a slope on a zero-width side
    named: list[tuple[str, np.ndarray, dict[int, str]]] = []
    if n_all and hasattr(K, "GetPreTanAlgorithm"):
        algo_name = {Ts.TangentAlgorithmAutoEase.value: "autoEase", Ts.TangentAlgorithmCustom.value: "custom"}
        for side, get in (("pre_algorithm", K.GetPreTanAlgorithm), ("post_algorithm", K.GetPostTanAlgorithm)):
            codes = np.fromiter(map(value, map(get, knots)), np.int64, n_all)
            named.append((side, codes, algo_name))
    pre_slope = (ws == 0) & (ss != 0)
    post_slope = (wo == 0) & (so != 0)
    has_meta = pre_slope | post_slope
    for _, codes, names_of in named:
        has_meta |= np.isin(codes, list(names_of))
    key_meta: list[Mapping[str, Any] | None] = [None] * n_all
    for i in np.flatnonzero(has_meta).tolist():
        km: dict[str, Any] = {}
        for side, codes, names_of in named:
            name = names_of.get(int(codes[i]))
            if name is not None:
                km[side] = name
        if pre_slope[i]:
            km["pre_slope"] = float(ss[i])
        if post_slope[i]:
            km["post_slope"] = float(so[i])
        key_meta[i] = {"usd": km}
    meta_channels = set(np.searchsorted(offsets, np.flatnonzero(has_meta), side="right").tolist())
    hin = np.stack([-ws, -ss * ws], axis=1)
    hout = np.stack([wo, so * wo], axis=1)
    bad = dict(zip(bad_channel.tolist()[::-1], bad_knot.tolist()[::-1], strict=True))  # each channel's first
    out: list[dict[str, Any] | Curve] = []
    for c, (spline, name, meta) in enumerate(zip(splines, names, metas, strict=True)):
        ctx: dict[str, Any] = {"file": file, "channel": name}
        if looped[c]:
            cv = spline_to_curve(spline, file=file, channel=name)
            if meta:
                m = dict(cv.meta or {})
                m["usd"] = {**m.get("usd", {}), **meta}
                cv = cv.replace(meta=m)
            out.append(cv)
            continue
        a, b = int(offsets[c]), int(offsets[c + 1])
        if a == b:
            raise FormatError("the spline has no knots", **ctx)
        if c in bad:
            k = bad[c]
            _interp_name(Ts, knots[k].GetNextInterpolation(), {**ctx, "key": k - a})  # raises
        cmeta: dict[str, Any] = {}
        sides = {}
        for side, ex in (("pre", spline.GetPreExtrapolation()), ("post", spline.GetPostExtrapolation())):
            sides[side] = _extrap_of(Ts, spline, ex, side, float(t[a]), float(t[b - 1]), b - a, cmeta, ctx)
        cmeta.update(meta or {})
        d = dual[a:b]
        out.append({"t": t[a:b], "v": v[a:b], "interp": interp[a:b], "tangent": "free", "in": hin[a:b],
                    "out": hout[a:b], "v_in": vin[a:b] if d.any() else None,
                    "key_meta": key_meta[a:b] if c + 1 in meta_channels else None, "weighted": weighted[c],
                    "auto_smoothing": "none", "anti_regression": "keep_ratio", "pre": sides["pre"],
                    "post": sides["post"], "meta": {"usd": cmeta} if cmeta else None})
    return out




@quieted(file_arg=0)
def read_usd_before(path: str | os.PathLike[str], prims: Iterable[str] | None = None, *, per_key: bool = False) -> Clip:
    """``read_usd`` as it was (``per_key=True``: its per-knot path, Key objects and a Curve per spline)."""
    file = str(path)
    require_file(path)
    Usd, Sdf, Ts = _pxr(file)
    prim_list = None if prims is None else [str(x) for x in ([prims] if isinstance(prims, str) else prims)]
    try:
        cached = Sdf.Layer.Find(file)
        if cached is not None:  # a layer still open from earlier: read the file as it is now
            cached.Reload(force=True)
        stage = Usd.Stage.Open(file, Usd.Stage.LoadNone)
    except Exception as e:
        raise FormatError(f"not a readable USD file: {tf_message(e)}", file=file) from None
    if stage is None:
        raise FormatError("not a readable USD file", file=file)
    fps = float(stage.GetTimeCodesPerSecond()) or 24.0
    held = stage.GetInterpolationType() == Usd.InterpolationTypeHeld
    has_splines = hasattr(Usd.Attribute, "HasSpline")
    channels: dict[str, Any] = {}
    found = set()
    splines: list[tuple[str, Any, str]] = []  # (channel, spline, type name) read in bulk, in order

    def flush() -> None:
        names = [n for n, _, _ in splines]
        channels.update(zip(names, splines_columns([sp for _, sp, _ in splines], list(names), file=file,
                                                   metas=[{"type": ty} for _, _, ty in splines]), strict=True))
        splines.clear()

    for prim in stage.TraverseAll():
        ppath = str(prim.GetPath())
        if not _under(ppath, prim_list):
            continue
        found.add(ppath)
        for attr in prim.GetAttributes():
            name = f"{ppath}.{attr.GetName()}"
            ctx = {"file": file, "channel": name}
            if has_splines and attr.HasSpline() and not per_key:
                splines.append((name, attr.GetSpline(), str(attr.GetTypeName())))
                channels[name] = None  # (its place in the channel order)
            elif has_splines and attr.HasSpline():
                spline = attr.GetSpline()
                curve = spline_to_curve(spline, file=file, channel=name)
                m = dict(curve.meta or {})
                usd = dict(m.get("usd", {}))
                usd["type"] = str(attr.GetTypeName())
                m["usd"] = usd
                channels[name] = curve.replace(meta=m)
            elif str(attr.GetTypeName()) in _SCALAR_TYPES and attr.GetNumTimeSamples() > 0:
                flush()  # (a spline before it refuses first, as read knot by knot)
                c = _time_samples_curve(attr, held, ctx)
                if c is not None:
                    channels[name] = c
    flush()
    if prim_list is not None:
        missing = [q for q in prim_list if not any(_under(f, [q]) for f in found)]
        if missing:
            raise FormatError(f"no prim {missing[0]!r} in the stage", file=file)
    names = [name for name, ch in channels.items() if isinstance(ch, dict)]
    if names:  # every spline's knots in one key table
        from motioncurves import columns

        channels.update(zip(names, columns.curves([channels[n] for n in names], names, file), strict=True))
    meta = {"usd": {"timeCodesPerSecond": fps, "framesPerSecond": float(stage.GetFramesPerSecond())}}
    return Clip(channels, fps=fps, time_unit="frame", meta=meta)

"""Draw models: every scalar channel of a clip as cubic Bézier segments in time, for the browser.

The Python engine decides what a curve is; the browser only draws and evaluates what this module
sends it. Each scalar channel becomes a list of parametric cubic Bézier segments
``(x0, x1, x2, x3, y0, y1, y2, y3)`` with ``x0`` and ``x3`` the segment's ends in time:

* weighted Bézier segments of the engine (``BEZIER``) are sent exactly as compiled (handles
  already repaired by the channel's anti-regression rule);
* polynomial segments of degree <= 3 (``POLY``: constant, linear, unweighted Hermite, classic
  tangent modes, B-splines up to cubic) are converted exactly to their Bernstein form on the
  segment, with ``x`` control points at thirds (so ``x(u)`` is linear in u);
* everything else (easing segments, polynomials above degree 3, rotation components) is
  approximated by adaptively subdivided cubic Hermite pieces built from the engine's own values
  and first derivatives, until the error at several test points per piece is below
  ``APPROX_TOL`` times the channel's value span, within a budget of ``MAX_PIECES`` pieces per
  channel (at least 32 per segment): a curve that would need more (an elastic easing with a
  period of a hundredth of a frame over a long segment) is drawn with that many pieces, coarser
  than the tolerance, rather than costing unbounded time and memory;
  rotation components (of unit quaternions) to ``QUATERNION_TOL`` absolute (the 3-D preview
  turns objects by them: 1e-11 keeps rotations within 1e-10 rad), or 1e-7 of the component's span
  when that is tighter, the four components of a channel sharing their pieces.

End rules (extrapolation) are sent as the engine's :class:`~motioncurves.piecewise.EndRule`
fields, so the browser maps times outside the keyed range exactly as
:func:`motioncurves.piecewise.evaluate` does. Key data (times, values, resolved handles, modes)
travel as float64 columns; the document sends them in a compact layout the page rebuilds bit
for bit (:func:`compact_parts`: times at thirds, ids and one-byte codes derived).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from operator import attrgetter
from typing import Any

import numpy as np

from .. import basis
from ..bspline import BSplineCurve
from ..columns import KeyTable
from ..curve import Curve
from ..extrapolation import CONSTANT, CYCLE, OSCILLATE, SEAM_CODES
from ..format import extrapolation_to_json
from ..keys import DEFAULT_AMPLITUDE, DEFAULT_BACK, DEFAULT_PERIOD, EASINGS, INTERPS, TANGENTS, Key
from ..piecewise import BEZIER, POLY, EndRule, Piecewise
from ..quaternion import COMPONENTS, QuaternionCurve

#: Relative error allowed in approximated segments (the browser must agree with the engine to
#: 1e-6 of the value range; this leaves a wide margin).
APPROX_TOL = 1e-9
#: The most approximating pieces one channel's drawing may have (the work one edit can cause).
MAX_PIECES = 100_000
#: Absolute error allowed in approximated rotation components (unit quaternions).
QUATERNION_TOL = 1e-11
#: Key columns, in order, in the float64 key block of every channel.
KEY_COLUMNS = ("t", "v", "v_in", "in_dt", "in_dv", "out_dt", "out_dv", "interp", "in_mode", "out_mode", "easing",
               "id")
SEG_COLUMNS = ("x0", "x1", "x2", "x3", "y0", "y1", "y2", "y3")
#: Code in the mode columns of keys that cannot be edited (B-spline knots, rotation keys).
READ_ONLY = 255.0

_PARAM_NAMES = ("back", "amplitude", "period", "tension", "continuity", "bias")
_PARAM_DEFAULTS = (DEFAULT_BACK, DEFAULT_AMPLITUDE, DEFAULT_PERIOD, 0.0, 0.0, 0.0)
_PARAMS_OF = attrgetter(*_PARAM_NAMES)


@dataclass
class ChannelModel:
    """What the browser needs to draw, evaluate and edit one scalar channel."""

    name: str  # scalar name (rotation components expanded: NAME.x)
    channel: str  # the channel's name in the clip
    kind: str  # "keys", "bspline" or "quaternion"
    editable: bool
    keys: np.ndarray  # (n, len(KEY_COLUMNS)) float64
    segs: np.ndarray  # (m, 8) float64
    ends: dict[str, Any]
    value_range: tuple[float, float]
    info: dict[str, Any] = field(default_factory=dict)
    knot_values: list[list[float]] = field(default_factory=list)  # [segment index, value]

    def descriptor(self) -> dict[str, Any]:
        """The JSON part (the arrays travel in the binary block)."""
        return {
            "name": self.name, "channel": self.channel, "kind": self.kind, "editable": self.editable,
            "nkeys": int(self.keys.shape[0]), "nseg": int(self.segs.shape[0]), "ends": self.ends,
            "range": [self.value_range[0], self.value_range[1]], "kv": self.knot_values, **self.info,
        }


def tables() -> dict[str, Any]:
    """The name tables the key code columns index into."""
    return {"interps": list(INTERPS), "tangents": list(TANGENTS), "easings": list(EASINGS),
            "key_columns": list(KEY_COLUMNS), "read_only": READ_ONLY}


# -------------------------------------------------------------------------------------------------
# building
# -------------------------------------------------------------------------------------------------


def channel_models(name: str, channel: Any, ids: np.ndarray | None = None) -> list[ChannelModel]:
    """The draw models of one channel of a clip (four for a rotation channel); ``ids``: the
    keys' stable ids (the ``id`` column; -1 without them)."""
    if isinstance(channel, Curve):
        models = [_keyed_model(name, channel)]
    elif isinstance(channel, QuaternionCurve):
        models = _quaternion_models(name, channel)
    elif isinstance(channel, BSplineCurve):
        models = [_bspline_model(name, channel)]
    else:
        raise TypeError(f"cannot draw a channel of type {type(channel).__name__}")
    col = KEY_COLUMNS.index("id")
    for m in models:
        m.keys[:, col] = -1 if ids is None or len(ids) != m.keys.shape[0] else ids
    return models


def _rule(r: EndRule) -> dict[str, Any]:
    return {"mode": int(r.mode), "value": float(r.value), "slope": float(r.slope), "count": int(r.count),
            "beyond": int(r.beyond), "seam": int(r.seam)}


def _ends(pw: Piecewise) -> dict[str, Any]:
    pre_delta = pw.cycle_delta if pw.pre_cycle_delta is None else pw.pre_cycle_delta
    return {"t0": float(pw.breaks[0]), "t1": float(pw.breaks[-1]), "pre": _rule(pw.pre), "post": _rule(pw.post),
            "delta": float(pw.cycle_delta), "pre_delta": float(pre_delta)}


def _keyed_model(name: str, c: Curve) -> ChannelModel:
    pw = c.piecewise
    hin, hout = c.handles
    src = c.__dict__.get("_src")
    if src is not None and "keys" not in c.__dict__:
        # a loaded curve backed by its file's key table: the columns as they are (no Key objects)
        keys, params = _table_key_block(*src)
    else:
        n = len(c.keys)
        keys = np.empty((n, len(KEY_COLUMNS)))
        keys[:, 0] = c.times
        keys[:, 1] = c.values
        keys[:, 2] = [np.nan if k.v_in is None else k.v_in for k in c.keys]
        tan_index = {m: i for i, m in enumerate(TANGENTS)}
        interp_index = {m: i for i, m in enumerate(INTERPS)}
        easing_index = {m: i for i, m in enumerate(EASINGS)}
        keys[:, 7] = [interp_index[k.interp] for k in c.keys]
        keys[:, 8] = [tan_index[k.tangent[0]] for k in c.keys]
        keys[:, 9] = [tan_index[k.tangent[1]] for k in c.keys]
        keys[:, 10] = [easing_index[k.easing] for k in c.keys]
        params = _key_params(c.keys)
    keys[:, 3:5] = hin
    keys[:, 5:7] = hout
    segs, kv = _segments(pw)
    info = {
        "weighted": c.weighted, "auto_smoothing": c.auto_smoothing, "anti_regression": c.anti_regression,
        "pre": extrapolation_to_json(c.pre), "post": extrapolation_to_json(c.post), "unit": c.unit,
        "rotation_order": c.rotation_order, "params": params,
    }
    ends = _ends(pw)
    return ChannelModel(name, name, "keys", True, keys, segs, ends, _seg_range(segs, kv, ends), info, kv)


def _table_key_block(table: KeyTable, row: int) -> tuple[np.ndarray, dict[str, dict[str, float]]]:
    """The key block (all columns but the handles and ids) and the non-default key parameters of
    channel ``row`` of a key table, from its columns (the same as :func:`_key_params` and the
    per-key columns give for its Key objects)."""
    a, b = int(table.key_offsets[row]), int(table.key_offsets[row + 1])
    keys = np.empty((b - a, len(KEY_COLUMNS)))
    keys[:, 0] = table.t[a:b]
    keys[:, 1] = table.v[a:b]
    keys[:, 2] = np.nan if table.dual is None else np.where(table.dual[a:b], table.vin[a:b], np.nan)
    keys[:, 7] = table.interp[a:b]
    keys[:, 8] = table.m_in[a:b]
    keys[:, 9] = table.m_out[a:b]
    keys[:, 10] = 0 if table.easing is None else table.easing[a:b]
    params: dict[str, dict[str, float]] = {}
    if table.params is not None:
        par = table.params[a:b]
        for i in np.flatnonzero(np.any(par != np.asarray(_PARAM_DEFAULTS), axis=1)).tolist():
            params[str(i)] = {p: x for p, x, d in zip(_PARAM_NAMES, par[i].tolist(), _PARAM_DEFAULTS, strict=True)
                              if x != d}
    return keys, params


def _key_params(keys: tuple[Key, ...]) -> dict[str, dict[str, float]]:
    """The easing and TCB parameters of the keys that do not keep the defaults, by key index."""
    out: dict[str, dict[str, float]] = {}
    for i, vals in enumerate(map(_PARAMS_OF, keys)):
        if vals != _PARAM_DEFAULTS:
            out[str(i)] = {p: x for p, x, d in zip(_PARAM_NAMES, vals, _PARAM_DEFAULTS, strict=True) if x != d}
    return out


def _bspline_model(name: str, c: BSplineCurve) -> ChannelModel:
    pw = c.piecewise
    segs, kv = _segments(pw)
    b = pw.breaks
    keys = _marker_keys(b, np.asarray(pw(b), dtype=float))
    info = {"pre": extrapolation_to_json(c.pre), "post": extrapolation_to_json(c.post),
            "unit": getattr(c, "unit", None), "degree": int(c.degree)}
    ends = _ends(pw)
    return ChannelModel(name, name, "bspline", False, keys, segs, ends, _seg_range(segs, kv, ends), info, kv)


def _marker_keys(t: np.ndarray, v: np.ndarray) -> np.ndarray:
    keys = np.zeros((len(t), len(KEY_COLUMNS)))
    keys[:, 0] = t
    keys[:, 1] = v
    keys[:, 2] = np.nan
    keys[:, 7:11] = READ_ONLY
    return keys


def _quaternion_models(name: str, q: QuaternionCurve) -> list[ChannelModel]:
    """The four component models of a rotation channel (x, y, z, w), approximated together."""
    t = q.times
    qs = np.array([k.q for k in q.keys])
    codes = {"constant": CONSTANT, "cycle": CYCLE, "oscillate": OSCILLATE}
    if len(t) > 1:
        comp_segs = _quaternion_segments(q, qs)
    out = []
    for comp in range(4):
        if len(t) == 1:
            breaks = np.array([t[0], t[0] + 1.0])
            segs = np.zeros((1, 8))
            segs[0, :4] = (breaks[0], breaks[0] + 1 / 3, breaks[1] - 1 / 3, breaks[1])
            segs[0, 4:] = qs[0, comp]
            pre = post = {"mode": CONSTANT, "value": float(qs[0, comp]), "slope": 0.0, "count": 0,
                          "beyond": CONSTANT}
            ends = {"t0": float(breaks[0]), "t1": float(breaks[1]), "pre": pre, "post": post, "delta": 0.0,
                    "pre_delta": 0.0}
        else:
            segs = comp_segs[comp]
            ends = {"t0": float(t[0]), "t1": float(t[-1]),
                    "pre": {"mode": codes[q.pre.mode], "value": float(qs[0, comp]), "slope": 0.0, "count": 0,
                            "beyond": CONSTANT, "seam": SEAM_CODES[q.pre.seam]},
                    "post": {"mode": codes[q.post.mode], "value": float(qs[-1, comp]), "slope": 0.0, "count": 0,
                             "beyond": CONSTANT, "seam": SEAM_CODES[q.post.seam]},
                    "delta": 0.0, "pre_delta": 0.0}
        keys = _marker_keys(t, qs[:, comp])
        info = {"pre": extrapolation_to_json(q.pre), "post": extrapolation_to_json(q.post),
                "component": COMPONENTS[comp]}
        out.append(ChannelModel(f"{name}.{COMPONENTS[comp]}", name, "quaternion", False, keys, segs, ends,
                                _seg_range(segs, [], ends), info, []))
    return out


def _quaternion_segments(q: QuaternionCurve, qs: np.ndarray, initial: int = 4,
                         max_depth: int = 48) -> list[np.ndarray]:
    """Bézier rows of the four components over every key interval: held intervals exactly, the
    others by cubic Hermite pieces of the engine's values and derivatives, subdivided (all
    intervals and components at once) until every component is within its tolerance
    (:func:`_quaternion_tol`) at the test points of each piece. Pieces are shared by the four
    components; each interval's right end is evaluated just inside it."""
    t = q.times
    a, b = t[:-1], t[1:]
    held = np.array([k.interp == "constant" for k in q.keys[:-1]])
    tol = np.array([_quaternion_tol(qs[:, c]) for c in range(4)])
    frac = np.linspace(0.0, 1.0, initial + 1)
    sa, sb = a[~held], b[~held]
    lo = (sa[:, None] + (sb - sa)[:, None] * frac[None, :-1]).ravel()
    hi = (sa[:, None] + (sb - sa)[:, None] * frac[None, 1:]).ravel()
    top = np.repeat(sb, initial)
    hi[np.arange(len(hi)) % initial == initial - 1] = top[np.arange(len(hi)) % initial == initial - 1]
    probe = np.array([0.1, 0.25, 0.5, 0.75, 0.9])
    u = probe[None, :]
    h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
    h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
    done: list[np.ndarray] = []  # rows (lo, hi, y0[4], y1[4], m0[4], m1[4])
    depth, kept = 0, 0
    while len(lo):
        n = len(lo)
        end = np.where(hi >= top, np.nextafter(top, -np.inf), hi)
        hh = hi - lo
        tp = (lo[:, None] + hh[:, None] * probe[None, :]).ravel()
        pts = np.concatenate([lo, end, tp])
        v = np.asarray(q.evaluate(pts, 0), dtype=float)
        dv = np.asarray(q.evaluate(np.concatenate([lo, end]), 1), dtype=float)
        y0, y1, exact = v[:, :n], v[:, n:2 * n], v[:, 2 * n:].reshape(4, n, len(probe))
        m0, m1 = dv[:, :n], dv[:, n:]
        approx = (h00 * y0[..., None] + h10 * (hh * m0)[..., None] + h01 * y1[..., None]
                  + h11 * (hh * m1)[..., None])
        err = np.max(np.abs(approx - exact) / tol[:, None, None], axis=(0, 2))
        ok = (err <= 1.0) | ~np.isfinite(err) | (depth >= max_depth) | (hh <= 1e-12 * np.maximum(1.0, np.abs(top)))
        if kept + len(lo) + int((~ok).sum()) > MAX_PIECES:  # the budget: keep these pieces, coarser
            ok[:] = True
        kept += int(ok.sum())
        if ok.any():
            done.append(np.column_stack([lo[ok], hi[ok], y0[:, ok].T, y1[:, ok].T, m0[:, ok].T, m1[:, ok].T]))
        bad = ~ok
        mid = 0.5 * (lo[bad] + hi[bad])
        lo, hi, top = np.concatenate([lo[bad], mid]), np.concatenate([mid, hi[bad]]), np.concatenate([top[bad]] * 2)
        depth += 1
    pieces = np.concatenate(done) if done else np.zeros((0, 18))
    out = []
    for c in range(4):
        r = np.empty((len(pieces) + int(held.sum()), 8))
        k = len(pieces)
        p0, p1 = pieces[:, 0], pieces[:, 1]
        h = p1 - p0
        r[:k, 0], r[:k, 1], r[:k, 2], r[:k, 3] = p0, p0 + h / 3, p1 - h / 3, p1
        r[:k, 4] = pieces[:, 2 + c]
        r[:k, 5] = pieces[:, 2 + c] + pieces[:, 10 + c] * h / 3
        r[:k, 6] = pieces[:, 6 + c] - pieces[:, 14 + c] * h / 3
        r[:k, 7] = pieces[:, 6 + c]
        ha, hb = a[held], b[held]
        hh = hb - ha
        r[k:, 0], r[k:, 1], r[k:, 2], r[k:, 3] = ha, ha + hh / 3, hb - hh / 3, hb
        r[k:, 4:] = qs[:-1][held, c][:, None]
        out.append(r[np.argsort(r[:, 0], kind="stable")])
    return out


# -------------------------------------------------------------------------------------------------
# segments
# -------------------------------------------------------------------------------------------------


def _seg_eval(pw: Piecewise, a: float, t: np.ndarray, d: int) -> np.ndarray:
    """Values (or derivatives) of the segment starting at ``a``, at times inside it: the right
    limit at ``a`` itself, the left limit everywhere else (so its right end belongs to it)."""
    t = np.asarray(t, dtype=float)
    right = np.asarray(pw.one_sided(t, d, "right"), dtype=float)
    left = np.asarray(pw.one_sided(t, d, "left"), dtype=float)
    return np.where(t <= a, right, left)


def _tol(values: np.ndarray) -> float:
    v = np.asarray(values, dtype=float)
    span = float(np.ptp(v)) if len(v) else 0.0
    scale = max(span, float(np.max(np.abs(v))) * 1e-3 if len(v) else 0.0, 1e-12)
    return APPROX_TOL * scale


def _quaternion_tol(values: np.ndarray) -> float:
    span = float(np.ptp(values)) if len(values) else 0.0
    return max(min(QUATERNION_TOL, 1e-7 * span), 1e-14)


def _segments(pw: Piecewise) -> tuple[np.ndarray, list[list[float]]]:
    """Bézier rows for every engine segment (several rows for approximated ones), and the knot
    values ([row index, value]) of segments whose value at their left end differs."""
    b = pw.breaks
    n = pw.n_segments
    kinds = pw.kinds
    coef = pw.coef
    h = np.diff(b)
    rows = np.zeros((n, 8))
    rows[:, 0] = b[:-1]
    rows[:, 1] = b[:-1] + h / 3
    rows[:, 2] = b[1:] - h / 3
    rows[:, 3] = b[1:]
    poly = kinds == POLY
    if coef.shape[1] > 4:
        high = poly & np.any(coef[:, 4:] != 0, axis=1)
    else:
        high = np.zeros(n, bool)
    exact_poly = poly & ~high
    if exact_poly.any():
        c = np.zeros((int(exact_poly.sum()), 4))
        w = min(4, coef.shape[1])
        c[:, :w] = coef[exact_poly, :w]
        hh = h[exact_poly]
        p = c * hh[:, None] ** np.arange(4)  # coefficients in u = (t - t_s) / h
        rows[exact_poly, 4:] = p @ basis.power_to_bernstein(3).T
    bez = kinds == BEZIER
    if bez.any():
        rows[bez] = coef[bez, :8]
    approx = ~exact_poly & ~bez
    kv_raw = pw.knot_values
    kv: list[list[float]]
    if not approx.any():
        kv = [] if kv_raw is None else [[int(s), float(kv_raw[s])] for s in np.flatnonzero(np.isfinite(kv_raw))]
        return rows, kv
    # some segments need several rows: rebuild the list in order
    tol = _tol(np.concatenate([rows[~approx, 4], rows[~approx, 7], np.asarray(pw(b), dtype=float)]))
    out: list[np.ndarray] = []
    kv = []
    count = 0
    share = max(32, MAX_PIECES // int(approx.sum()))
    for s in range(n):
        if kv_raw is not None and math.isfinite(kv_raw[s]):
            kv.append([count, float(kv_raw[s])])
        if approx[s]:
            a = float(b[s])
            piece = _approximate(lambda t, d, a=a: _seg_eval(pw, a, t, d), a, float(b[s + 1]), tol,
                                 max_pieces=share)
        else:
            piece = rows[s:s + 1]
        out.append(piece)
        count += len(piece)
    return np.concatenate(out), kv


def _approximate(f: Any, a: float, b: float, tol: float, *, inside_left: bool = False,
                 max_depth: int = 48, initial: int = 4, max_pieces: int = MAX_PIECES) -> np.ndarray:
    """Cubic Hermite pieces (as Bézier rows) approximating f on [a, b] within ``tol``, at most
    ``max_pieces`` of them (beyond, the pieces reached are kept, coarser than ``tol``).

    ``f(t, d)`` evaluates the function (d = 0) or its first derivative (d = 1) inside the segment.
    ``inside_left``: evaluate the right end slightly inside (for callables that are
    right-continuous at b and have no left-limit evaluation).
    """
    end = np.nextafter(b, -math.inf) if inside_left else b

    def ev(t: np.ndarray, d: int) -> np.ndarray:
        tt = np.where(t >= b, end, t)
        return np.asarray(f(tt, d), dtype=float)

    edges = np.linspace(a, b, initial + 1)
    lo, hi = edges[:-1], edges[1:]
    depth = 0
    done: list[np.ndarray] = []
    finished = 0
    probe = np.array([0.1, 0.25, 0.5, 0.75, 0.9])
    while len(lo):
        grid = np.unique(np.concatenate([lo, hi]))
        vals = ev(grid, 0)
        ders = ev(grid, 1)
        i0 = np.searchsorted(grid, lo)
        i1 = np.searchsorted(grid, hi)
        y0, y1, m0, m1 = vals[i0], vals[i1], ders[i0], ders[i1]
        hh = hi - lo
        tp = lo[:, None] + hh[:, None] * probe[None, :]
        exact = ev(tp.ravel(), 0).reshape(tp.shape)
        u = probe[None, :]
        h00 = 2 * u**3 - 3 * u**2 + 1
        h10 = u**3 - 2 * u**2 + u
        h01 = -2 * u**3 + 3 * u**2
        h11 = u**3 - u**2
        approx = (h00 * y0[:, None] + h10 * (hh * m0)[:, None] + h01 * y1[:, None] + h11 * (hh * m1)[:, None])
        err = np.max(np.abs(approx - exact), axis=1)
        ok = (err <= tol) | ~np.isfinite(err) | (depth >= max_depth) | (hh <= 1e-12 * max(1.0, abs(b - a)))
        if finished + len(lo) + int((~ok).sum()) > max_pieces:
            ok[:] = True  # out of budget: keep these pieces as they are
        finished += int(ok.sum())
        if ok.any():
            r = np.empty((int(ok.sum()), 8))
            lo_ok, hi_ok, h_ok = lo[ok], hi[ok], hh[ok]
            r[:, 0] = lo_ok
            r[:, 1] = lo_ok + h_ok / 3
            r[:, 2] = hi_ok - h_ok / 3
            r[:, 3] = hi_ok
            r[:, 4] = y0[ok]
            r[:, 5] = y0[ok] + m0[ok] * h_ok / 3
            r[:, 6] = y1[ok] - m1[ok] * h_ok / 3
            r[:, 7] = y1[ok]
            done.append(r)
        bad = ~ok
        mid = 0.5 * (lo[bad] + hi[bad])
        lo, hi = np.concatenate([lo[bad], mid]), np.concatenate([mid, hi[bad]])
        depth += 1
    rows = np.concatenate(done)
    rows = rows[np.argsort(rows[:, 0], kind="stable")]
    # make the pieces join exactly in time
    rows[0, 0] = a
    rows[-1, 3] = b
    return rows


def _seg_range(segs: np.ndarray, kv: list[list[float]], ends: dict[str, Any] | None = None) -> tuple[float, float]:
    """Exact minimum and maximum of the drawn Bézier segments (interior extrema, knot values and
    the end values included)."""
    if len(segs) == 0:
        return (0.0, 0.0)
    y0, y1, y2, y3 = (segs[:, 4 + i] for i in range(4))
    cand = [y0, y3]
    if ends is not None:
        cand.append(np.array([ends["pre"]["value"], ends["post"]["value"]]))
    # dy/du = 3[(y1-y0)(1-u)^2 + 2(y2-y1)(1-u)u + (y3-y2)u^2] = A u^2 + B u + C
    a = y1 - y0
    b = y2 - y1
    c = y3 - y2
    qa = a - 2 * b + c
    qb = 2 * (b - a)
    qc = a
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = qb * qb - 4 * qa * qc
        sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
        r1 = np.where(np.abs(qa) > 1e-300, (-qb + sq) / (2 * qa), -qc / qb)
        r2 = np.where(np.abs(qa) > 1e-300, (-qb - sq) / (2 * qa), np.nan)
    for r in (r1, r2):
        ok = np.isfinite(r) & (r > 0) & (r < 1)
        if ok.any():
            u = r[ok]
            mu = 1 - u
            cand.append(mu**3 * y0[ok] + 3 * mu * mu * u * y1[ok] + 3 * mu * u * u * y2[ok] + u**3 * y3[ok])
    if kv:
        cand.append(np.array([v for _, v in kv]))
    allv = np.concatenate(cand)
    return float(np.min(allv)), float(np.max(allv))


# -------------------------------------------------------------------------------------------------
# packing for the wire
# -------------------------------------------------------------------------------------------------


def pack(models: list[ChannelModel], compact: bool | Sequence[bool] = False) -> tuple[list[dict[str, Any]], bytes]:
    """Descriptors (with offsets into the block, in float64 units) and the float64 block.

    Parameters
    ----------
    models : list of ChannelModel
        The channels' draw models.
    compact : bool or sequence of bool, optional
        Send each model (or those flagged, one flag per model) in its compact layout
        (:func:`compact_parts`, the descriptor's ``pack``) instead of its whole key and segment
        rows (``keyOff``, ``segOff``): what the page rebuilds from it is the same rows, bit for
        bit (model.js ``unpackModel``).

    Returns
    -------
    descs : list of dict
        One descriptor per model (:meth:`ChannelModel.descriptor` and the offsets).
    data : bytes
        The block, little-endian float64 (and, compact, the key codes as bytes, 8-byte aligned).

    Notes
    -----
    The whole layout is ``(n, 12)`` key rows (:data:`KEY_COLUMNS`) and ``(m, 8)`` segment rows
    (:data:`SEG_COLUMNS`): 96 n + 64 m bytes. The compact layout of a channel of automatic
    tangents is 52 n + 16 to 32 m bytes (see :func:`compact_parts`).
    """
    descs = []
    blocks: list[np.ndarray] = []
    off = 0
    flags = [compact] * len(models) if isinstance(compact, bool) else list(compact)
    for m, small in zip(models, flags, strict=True):
        d = m.descriptor()
        if small:
            parts, layout = compact_parts(m)
            offsets: dict[str, Any] = dict(layout)
            for name, a in parts:
                offsets[name] = off
                off += a.size
                blocks.append(a)
            d["pack"] = offsets
        else:
            k = np.ascontiguousarray(m.keys, dtype="<f8")
            s = np.ascontiguousarray(m.segs, dtype="<f8")
            d["keyOff"] = off
            off += k.size
            d["segOff"] = off
            off += s.size
            blocks.append(k.ravel())
            blocks.append(s.ravel())
        descs.append(d)
    data = np.concatenate(blocks).astype("<f8").tobytes() if blocks else b""
    return descs, data


#: Key columns a compact model sends as float64 columns, and those it sends as one byte each.
_FLOAT_KEYS = (0, 1, 3, 4, 5, 6)
_CODE_KEYS = (7, 8, 9, 10)


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two float64 arrays are equal bit for bit (NaN payloads and -0.0 included)."""
    a, b = np.ascontiguousarray(a, "<f8"), np.ascontiguousarray(b, "<f8")
    return a.shape == b.shape and bool(np.array_equal(a.view("<i8"), b.view("<i8")))


def compact_parts(m: ChannelModel) -> tuple[list[tuple[str, np.ndarray]], dict[str, Any]]:
    """A model's compact layout: the float64 arrays to send (by name) and the values that
    replace the rest, each part kept only where the page rebuilds the same bits from less.

    Parameters
    ----------
    m : ChannelModel
        The model.

    Returns
    -------
    parts : list of (str, ndarray)
        1-D little-endian float64 arrays, in order: ``kf`` (the key columns t, v, in_dt, in_dv,
        out_dt, out_dv, one after the other, ``6 n``); ``vin`` (the ``v_in`` column) unless every
        key has NaN there; ``codes`` (interp, in_mode, out_mode, easing as ``4 n`` bytes, one
        column after the other, padded to 8 bytes) when every code is an integer 0..255, else
        ``kc`` (the same as float64); ``ids`` unless ``id`` holds; and the segments: ``segs``
        (the whole ``(m, 8)`` rows), or (``seg`` ``"thirds"``) ``ys``: the columns y0, y1, y2,
        y3 but those ``yk`` derives, one after the other.
    layout : dict
        ``id``: ``[id0, step]`` when the key ids are ``id0 + step * i`` (step 0 or 1);
        ``seg``: ``"rows"`` or ``"thirds"``; ``yk``: ``[y0 is v_i, y3 is v_{i+1}]`` (thirds).

    Notes
    -----
    Segments are sent without their times when there is one per key interval and
    ``x0 = t_i``, ``x3 = t_{i+1}``, ``x1 = x0 + h / 3``, ``x2 = x3 - h / 3`` with
    ``h = x3 - x0`` (the exact polynomial segments, :func:`_segments`), bit for bit as the page
    computes them (IEEE double arithmetic, round to nearest, in numpy and JavaScript alike);
    also without ``y0`` (``y3``) when it is the key's value ``v_i`` (``v_{i+1}``) in every segment. Every
    such rule is checked here on the arrays themselves: a model that does not keep it is sent
    as it is.
    """
    k = np.ascontiguousarray(m.keys, "<f8")
    s = np.ascontiguousarray(m.segs, "<f8")
    n, ns = k.shape[0], s.shape[0]
    parts: list[tuple[str, np.ndarray]] = [("kf", k[:, _FLOAT_KEYS].T.ravel())]
    layout: dict[str, Any] = {}
    if not np.isnan(k[:, 2]).all() or not _same_bits(k[:, 2], np.full(n, np.nan)):
        parts.append(("vin", k[:, 2].copy()))
    codes = k[:, _CODE_KEYS]
    if np.all((codes >= 0) & (codes <= 255) & (codes == np.floor(codes))):
        raw = codes.astype(np.uint8).T.ravel()
        raw = np.concatenate([raw, np.zeros(-len(raw) % 8, np.uint8)])
        parts.append(("codes", raw.view("<f8")))
    else:
        parts.append(("kc", codes.T.ravel()))
    ids = k[:, 11]
    for step in (1.0, 0.0):
        if n and _same_bits(ids, ids[0] + step * np.arange(n)):
            layout["id"] = [float(ids[0]), step]
            break
    else:
        if n:
            parts.append(("ids", ids.copy()))
    layout["seg"] = "rows"
    if ns and ns == n - 1:
        x0, x3 = s[:, 0], s[:, 3]
        h = x3 - x0
        if (_same_bits(x0, k[:-1, 0]) and _same_bits(x3, k[1:, 0]) and _same_bits(s[:, 1], x0 + h / 3)
                and _same_bits(s[:, 2], x3 - h / 3)):
            yk = [_same_bits(s[:, 4], k[:-1, 1]), _same_bits(s[:, 7], k[1:, 1])]
            cols = [c for c, derived in zip((4, 5, 6, 7), (yk[0], False, False, yk[1]), strict=True) if not derived]
            layout.update(seg="thirds", yk=yk)
            parts.append(("ys", s[:, cols].T.ravel()))
    if layout["seg"] == "rows":
        parts.append(("segs", s.ravel()))
    return parts, layout


def unpack(descs: list[dict[str, Any]], data: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The key and segment rows of every model of a packed block (whole or compact, as
    :func:`pack` made it): ``{name: (keys (n, 12), segs (m, 8))}``, the page's reading of it
    (model.js ``unpackModel``) in numpy.

    Parameters
    ----------
    descs : list of dict
        The descriptors :func:`pack` returned.
    data : ndarray
        The block as float64.

    Returns
    -------
    dict
        Each model's rows, by scalar name.
    """
    out: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    nk = len(KEY_COLUMNS)
    for d in descs:
        n, ns = int(d["nkeys"]), int(d["nseg"])
        p = d.get("pack")
        if p is None:
            out[d["name"]] = (data[d["keyOff"]:d["keyOff"] + n * nk].reshape(n, nk),
                              data[d["segOff"]:d["segOff"] + ns * 8].reshape(ns, 8))
            continue
        keys = np.empty((n, nk))
        keys[:, _FLOAT_KEYS] = data[p["kf"]:p["kf"] + 6 * n].reshape(6, n).T
        keys[:, 2] = data[p["vin"]:p["vin"] + n] if "vin" in p else np.nan
        if "codes" in p:
            raw = data[p["codes"]:p["codes"] + (4 * n + 7) // 8].view(np.uint8)[:4 * n]
            keys[:, _CODE_KEYS] = raw.reshape(4, n).T
        else:
            keys[:, _CODE_KEYS] = data[p["kc"]:p["kc"] + 4 * n].reshape(4, n).T
        if "id" in p:
            keys[:, 11] = p["id"][0] + p["id"][1] * np.arange(n)
        elif n:
            keys[:, 11] = data[p["ids"]:p["ids"] + n]
        if p["seg"] == "rows":
            segs = data[p["segs"]:p["segs"] + 8 * ns].reshape(ns, 8).copy()
        else:
            segs = np.empty((ns, 8))
            x0, x3 = keys[:-1, 0], keys[1:, 0]
            h = x3 - x0
            segs[:, 0], segs[:, 1], segs[:, 2], segs[:, 3] = x0, x0 + h / 3, x3 - h / 3, x3
            y0k, y3k = p["yk"]
            cols = [c for c, derived in zip((4, 5, 6, 7), (y0k, False, False, y3k), strict=True) if not derived]
            segs[:, cols] = data[p["ys"]:p["ys"] + len(cols) * ns].reshape(len(cols), ns).T
            if y0k:
                segs[:, 4] = keys[:-1, 1]
            if y3k:
                segs[:, 7] = keys[1:, 1]
        out[d["name"]] = (keys, segs)
    return out

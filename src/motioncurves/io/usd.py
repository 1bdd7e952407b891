"""OpenUSD splines (``pxr.Ts``): ``read_usd`` and ``write_usd`` for .usda, .usdc and .usd files.

Needs usd-core (``pip install usd-core``; 26.11 is what the tests were made with).

Reading: every spline-valued attribute (``attr.HasSpline()``) becomes a channel named
``PRIM_PATH.ATTRIBUTE`` (``/World/Cube.xformOp:translateX``); ``prims`` restricts the prims read
(paths, their descendants included). Scalar float/double/half attributes with time samples but no
spline (and every attribute on a USD without splines) become ``linear`` keys (``constant`` where
the stage interpolates held). Times are USD time codes: the clip is in ``frame`` time with
``fps = timeCodesPerSecond`` (``framesPerSecond`` is kept in the clip's meta).

The mapping (knot <-> key), exactly as the USD conformance tests establish it:

* knot time/value -> ``t``/``v``; a dual-valued knot's ``preValue`` -> ``v_in``;
* next interpolation held/linear/curve -> ``constant``/``linear``/``bezier``;
* tangents (slope s, width w) -> ``free`` handles ``out = [w, s w]``, ``in = [-w, -s w]``; the
  Bezier curve type -> ``weighted: true``, Hermite -> ``weighted: false``. Ts applies
  anti-regression when the knots are authored, so stored widths are already safe: channels are
  imported with ``anti_regression: "keep_ratio"`` (what Ts applies to regressive stored widths);
* extrapolation held -> ``constant``; sloped -> ``{"mode": "linear", "slope": s}``; linear ->
  ``{"mode": "linear", "slope": s}`` with Ts's slope (the INWARD tangent slope after a curve
  segment, the segment's slope after a linear one, 0 after a held one, at a dual-valued end knot
  or for one knot; ``meta.usd`` remembers it was "linear"); loopRepeat -> ``cycle_offset``,
  loopReset -> ``cycle``, loopOscillate -> ``oscillate``, each with ``seam: "start"`` (Ts's
  repetitions own their start time: loopReset returns the first knot's value at the last knot's
  time and at every later boundary);
* tangent algorithm autoEase: Ts stores the tangents it computed, which are imported as they are
  (exact); ``meta.usd`` on the key remembers the algorithm, and writing restores it when the
  handles still are what Ts computes;
* inner loops (``Ts.LoopParams``: proto start/end, loops before/after, value offset; deprecated
  in 26.11 but still read) become the channel's ``inner_loop`` (:mod:`motioncurves.loops`), with
  the authored knots as keys; motioncurves evaluates it by writing it out as keys (what Ts's
  ``GetKnotsWithInnerLoopsBaked`` gives), and writing restores the loop. An authored end knot
  exactly on the looped interval's end is hidden but extrapolated from, as Ts does
  (:func:`motioncurves.loops.hidden_end_keys`; written back with the loop; docs/interchange.md,
  "USD Ts at its edges");
* value blocks (``InterpValueBlock``, ``ExtrapValueBlock``, blocked time samples) have no
  equivalent (a motion curve has a value everywhere): refused with a FormatError naming the file,
  channel and key.

Writing: each channel ``PRIM.ATTR`` becomes a double-valued spline attribute on prim ``PRIM``
(typeless ``def``; a name without a leading ``/`` gets one). Keys are written with their resolved
handles after the channel's anti-regression rule (so Ts evaluates exactly what motioncurves
evaluates; authoring happens with Ts anti-regression off). Frame-time clips are written with
``timeCodesPerSecond = framesPerSecond = fps``; second-time clips are converted to frames. What
USD cannot hold is converted and reported by the returned dict (channel -> ``{"keys",
"max_error", "at", "readers", "fitted", "notes"}``): easing segments and B-splines of degree > 3
are fitted by cubic Hermite pieces (from the formula's one-sided limits, so a jump at an easing's
end is a dual-valued knot; toward a vertical tangent, circ's, the pieces shrink geometrically);
``step_next`` segments become held segments ending in a dual-valued knot (identical except at the
key instant itself, where USD takes the next value); counted cycles are written out as knots
(exact). ``max_error`` is measured on the file written, read back with :func:`read_usd` and with
``pxr.Ts``, on the dense grid (:mod:`motioncurves.measure`) against the channel under USD's seam
rule; a channel over its tolerance (relative to its range, default 1e-6) is written again (see
:func:`write_usd`). Refused, in one line "USD cannot hold ...": rotation channels, and a counted
side next to a side that cycles forever.
The file is written atomically (a temporary file in the same folder, then renamed).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, cast

import numpy as np

from ..bspline import BSplineCurve
from ..clip import Clip
from ..curve import Curve, anti_regression, end_slopes, rescale_handle
from ..errors import FormatError
from ..extrapolation import EXTEND, Extrapolation
from ..format import require_file
from ..keys import EASING_INTERPS, Key
from ..loops import InnerLoop, expand_inner_loop, hidden_end_keys, left_limit, set_value, unroll_repetitions
from ..piecewise import BEZIER, EASING, POLY, EndRule, Piecewise
from ..quaternion import QuaternionCurve
from . import _tf
from ._notes import Note, record
from ._tf import message as tf_message
from ._tf import quieted

__all__ = ["read_usd", "write_usd", "expand_inner_loop", "prepare", "Prepared", "fit_segment",
           "unroll_counted", "DEFAULT_TOLERANCE", "USD_PIP"]

#: The pip line that installs what this module needs.
USD_PIP = "usd-core"

# -------------------------------------------------------------------------------------------------
# Preparing channels for formats that hold less than motioncurves (used by USD and Maya export)
# -------------------------------------------------------------------------------------------------
#: Default fitting tolerance, relative to the channel's value range (absolute floor 1e-12).
DEFAULT_TOLERANCE = 1e-6


@dataclass
class Prepared:
    r"""A channel ready for export: plain free keys, extrapolation with explicit slopes, and a report.

    Parameters
    ----------
    keys : list of Key
        Free keys (handles resolved and safe for the target's anti-regression rule).
    weighted : bool
        Whether the handles are weighted.
    pre, post : Extrapolation
        The extrapolation, slopes explicit.
    notes : list of str, optional
        What the preparation changed.
    max_error : float, default 0.0
        The dense measure of the prepared keys against the channel.
    fitted : bool, default False
        Whether segments were fitted.
    tolerance : float, default 0.0
        The absolute tolerance (the relative one times the channel's range).

    Notes
    -----
    ``curve()`` is the prepared keys as this package evaluates them (``keep_ratio``
    anti-regression, Ts's default); ``report()`` the report entry. Writers replace ``max_error``
    by the measure of the file they wrote.

    References
    ----------
    .. [1] OpenUSD, "Ts: Splines" (knots, tangents, extrapolation, loops),
       https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.usd import prepare
    >>> p = prepare(mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)]), "ramp")
    >>> p.report()
    {'keys': 2, 'max_error': 0.0, 'fitted': False, 'notes': []}
    """

    keys: list[Key]
    weighted: bool
    pre: Extrapolation
    post: Extrapolation
    notes: list[str] = field(default_factory=list)
    max_error: float = 0.0
    fitted: bool = False
    tolerance: float = 0.0  # absolute: the relative tolerance times the channel's range

    def report(self) -> dict[str, Any]:
        return {"keys": len(self.keys), "max_error": self.max_error, "fitted": self.fitted, "notes": list(self.notes)}

    def curve(self) -> Curve:
        """The prepared keys as this package evaluates them (the handles are already safe)."""
        return Curve(self.keys, weighted=self.weighted, anti_regression="keep_ratio", pre=self.pre, post=self.post)


def _segment_fn(pw: Piecewise, s: int) -> Piecewise:
    """Segment ``s`` of ``pw`` alone, continued beyond its ends (gives exact one-sided limits)."""
    return Piecewise(pw.breaks[s:s + 2], pw.kinds[s:s + 1], pw.coef[s:s + 1], EndRule(mode=EXTEND),
                     EndRule(mode=EXTEND))


def _raw_segment(pw: Piecewise, s: int) -> Any:
    """Segment ``s`` as a function ``f(t, d)`` whose values at the segment's ends are its one-sided
    limits there (an easing formula without its exact-end rule: elastic misses its ends by
    ``2^-10`` of its amplitude, a jump the written curve must keep)."""
    if int(pw.kinds[s]) != EASING:
        fn = _segment_fn(pw, s)
        return lambda t, d=0: np.asarray(fn(np.asarray(t, float), d), float)
    from .. import easing

    a, e = float(pw.breaks[s]), float(pw.breaks[s + 1])
    row = pw.coef[s]

    def f(t: Any, d: int = 0) -> np.ndarray:
        tt = np.clip(np.asarray(t, float), a, e) - a
        return np.asarray(easing.evaluate(int(row[0]), int(row[1]), tt, e - a, row[2], row[3] - row[2], row[4],
                                          row[5], row[6], d, exact_ends=False), float)

    return f


@dataclass(frozen=True, slots=True)
class HermitePiece:
    """One cubic Hermite piece: from (lo, v0) with slope m0 to (hi, v1) with slope m1."""

    lo: float
    hi: float
    v0: float
    v1: float
    m0: float
    m1: float


def _hermite(t: np.ndarray, a: float, b: float, va: float, vb: float, ma: float, mb: float) -> np.ndarray:
    h = b - a
    u = (t - a) / h
    h00 = 2 * u**3 - 3 * u**2 + 1
    h10 = u**3 - 2 * u**2 + u
    h01 = -2 * u**3 + 3 * u**2
    h11 = u**3 - u**2
    return cast(np.ndarray, h00 * va + h10 * h * ma + h01 * vb + h11 * h * mb)


#: where a piece is checked, as fractions of it: 32 interior points and the one-sided approaches
#: the dense measure visits (a square-root end, circ's vertical tangent, lives there)
_CHECK = np.unique(np.concatenate([np.linspace(0, 1, 34)[1:-1], [1e-9, 1e-6, 1e-3, 1 - 1e-3, 1 - 1e-6, 1 - 1e-9]]))


def _piece(f: Any, lo: float, hi: float) -> tuple[HermitePiece, float]:
    """The Hermite piece of ``f`` over [lo, hi] (values and slopes at the ends; an infinite slope,
    a vertical tangent, is replaced by the least-squares slope over the check points) and its
    largest error at them."""
    v = f(np.array([lo, hi]))
    m = f(np.array([lo, hi]), 1)
    tc = lo + (hi - lo) * _CHECK
    y = f(tc)
    h = hi - lo
    u = _CHECK
    bad = ~np.isfinite(m)
    if bad.any():
        mm = np.where(bad, 0.0, m)
        base = _hermite(tc, lo, hi, float(v[0]), float(v[1]), float(mm[0]), float(mm[1]))
        cols = [h * (u**3 - 2 * u**2 + u), h * (u**3 - u**2)]
        a = np.stack([cols[j] for j in (0, 1) if bad[j]], axis=1)
        sol = np.linalg.lstsq(a, y - base, rcond=None)[0]
        it = iter(sol)
        m = np.array([float(next(it)) if bad[j] else float(m[j]) for j in (0, 1)])
    p = HermitePiece(lo, hi, float(v[0]), float(v[1]), float(m[0]), float(m[1]))
    err = float(np.max(np.abs(y - _hermite(tc, lo, hi, p.v0, p.v1, p.m0, p.m1))))
    return p, err if np.isfinite(err) else float("inf")


def hermite_pieces(f: Any, a: float, b: float, tol: float, max_depth: int = 64,
                   min_width: float = 0.0) -> tuple[list[HermitePiece], float]:
    """Cubic Hermite pieces matching ``f(t, d)`` on [a, b] within ``tol`` at the check points,
    bisecting where they do not (toward a vertical tangent the pieces shrink geometrically, down
    to 64 float64 steps of the time, or ``min_width``), and the largest error found."""
    out: list[HermitePiece] = []
    worst = 0.0
    todo = [(a, b, max_depth)]  # a stack of pieces to try, leftmost on top
    while todo:
        lo, hi, depth = todo.pop()
        p, err = _piece(f, lo, hi)
        tiny = (hi - lo) <= max(64 * np.spacing(max(abs(lo), abs(hi), 1e-300)), 2 * min_width)
        if err <= tol or depth == 0 or tiny:
            out.append(p)
            worst = max(worst, err)
            continue
        mid = 0.5 * (lo + hi)
        todo.append((mid, hi, depth - 1))
        todo.append((lo, mid, depth - 1))
    return out, worst


def fit_segment(fn: Callable[[np.ndarray, int], np.ndarray], a: float, b: float, tol: float,
                depth: int = 64) -> tuple[list[float], float]:
    r"""Times splitting an interval into cubic Hermite pieces that match a function within a tolerance.

    Parameters
    ----------
    fn : callable
        ``fn(t, d)``: the value (``d = 0``) or the d-th derivative at times ``t`` (arrays).
    a, b : float
        The interval.
    tol : float
        The absolute tolerance at the check points.
    depth : int, default 64
        The deepest bisection.

    Returns
    -------
    times : list of float
        The breakpoints, ``a`` first and ``b`` last.
    worst : float
        The largest error found.

    Notes
    -----
    Each piece is the cubic Hermite interpolant of ``fn``'s values and first derivatives at its ends
    (:func:`hermite_pieces`), checked at interior points and bisected where it misses; towards a
    vertical tangent the pieces shrink geometrically. How segments a Ts knot cannot hold (easings,
    B-splines above cubic) become Bézier knots.

    References
    ----------
    .. [1] OpenUSD, "Ts: Splines" (knots, tangents, extrapolation, loops),
       https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.io.usd import fit_segment
    >>> def sine(t, d=0):
    ...     return [np.sin, np.cos, lambda x: -np.sin(x)][d](t)
    >>> times, worst = fit_segment(sine, 0.0, 3.0, 1e-6)
    >>> len(times), worst < 1e-6
    (30, True)
    """
    pieces, worst = hermite_pieces(lambda t, d=0: np.asarray(fn(np.asarray(t, float), d), float), a, b, tol, depth)
    return [pieces[0].lo] + [p.hi for p in pieces], worst


def _third(h: float, m: float, side: str) -> tuple[float, float]:
    return (h / 3.0, m * h / 3.0) if side == "out" else (-h / 3.0, -m * h / 3.0)


def _pieces_to_keys(pw: Piecewise, tol: float) -> tuple[list[Key], float, bool]:
    """Keys (free, third-length handles) reproducing every segment of ``pw``: exactly for cubic
    polynomials, Bezier and constant segments, by Hermite fitting otherwise."""
    b = pw.breaks
    keys: list[Key] = []
    worst = 0.0
    fitted = False
    n = len(b) - 1
    pending_in: tuple[float, float] | None = None
    pending_vin: float | None = None
    # pieces of a continuous curve meet to rounding (1e-16): that is not a jump (a dual value)
    same = 1e-12 * max(1.0, float(np.max(np.abs(np.asarray(pw(b), dtype=float)))))
    for s in range(n):
        a, e = float(b[s]), float(b[s + 1])
        kind = int(pw.kinds[s])
        fn = _raw_segment(pw, s)
        row = pw.coef[s]
        deg = int(np.max(np.nonzero(row)[0])) if kind == POLY and np.any(row) else 0
        kv = None if pw.knot_values is None or not np.isfinite(pw.knot_values[s]) else float(pw.knot_values[s])
        start_v = float(fn(np.array([a]))[0])
        seg: list[tuple[Any, ...]]
        if kind == BEZIER:
            x0, x1, x2, x3, y0, y1, y2, y3 = (float(x) for x in row[:8])
            seg = [(a, y0, "bezier", (x1 - x0, y1 - y0))]
            end_in = (x2 - x3, y2 - y3)
            end_v = y3
        elif kind == POLY and deg == 0:
            if kv is not None:  # a step-next segment: holds the next value, passes through its key
                seg = [(a, kv, "step_next", (0.0, 0.0))]
            else:
                seg = [(a, start_v, "constant", (0.0, 0.0))]
            end_in = (0.0, 0.0)
            end_v = float(fn(np.array([e]))[0])
        elif kind == POLY and deg == 1:
            seg = [(a, start_v, "linear", (0.0, 0.0))]
            end_in = (0.0, 0.0)
            end_v = float(fn(np.array([e]))[0])
        else:
            if kind == POLY and deg <= 3:
                tv, tm = fn(np.array([a, e])), fn(np.array([a, e]), 1)
                pieces = [HermitePiece(a, e, float(tv[0]), float(tv[1]), float(tm[0]), float(tm[1]))]
            else:
                pieces, err = hermite_pieces(fn, a, e, tol)
                worst = max(worst, err)
                fitted = True
            seg = []
            for j, p in enumerate(pieces):
                hin = _third(pieces[j - 1].hi - pieces[j - 1].lo, pieces[j - 1].m1, "in") if j else None
                item: tuple[Any, ...] = (p.lo, p.v0, "bezier", _third(p.hi - p.lo, p.m0, "out"))
                seg.append(item + ((hin,) if hin is not None else ()))
            last = pieces[-1]
            end_in = _third(last.hi - last.lo, last.m1, "in")
            end_v = last.v1
        for j, item in enumerate(seg):
            t0, v0, interp, hout = item[0], item[1], item[2], item[3]
            hin = item[4] if len(item) > 4 else (0.0, 0.0)
            if j == 0:
                hin = pending_in if pending_in is not None else (0.0, 0.0)
                vin = pending_vin if pending_vin is not None and abs(pending_vin - v0) > same else None
            else:
                vin = None
            keys.append(Key(t0, v0, interp=interp, tangent="free", in_handle=hin, out_handle=hout, v_in=vin))
        pending_in, pending_vin = end_in, end_v
    last_v = float(np.asarray(pw(np.array([b[-1]])))[0]) if pw.post.mode != EXTEND else pending_vin
    keys.append(Key(float(b[-1]), float(last_v if last_v is not None else 0.0), interp="bezier", tangent="free",
                    in_handle=pending_in or (0.0, 0.0), out_handle=(0.0, 0.0),
                    v_in=pending_vin if pending_vin is not None and last_v is not None
                    and abs(pending_vin - last_v) > same else None))
    return keys, worst, fitted


def _resolved_keys(c: Curve) -> list[Key]:
    """The curve's keys as free keys with the handles the engine evaluates (anti-regression applied)."""
    hin, hout = (h.copy() for h in c.handles)
    keys = c.keys
    if c.weighted:
        for i in range(len(keys) - 1):
            if keys[i].interp != "bezier":
                continue
            h = keys[i + 1].t - keys[i].t
            a, b = hout[i][0] / h, -hin[i + 1][0] / h
            a2, b2 = anti_regression(a, b, c.anti_regression)
            hout[i] = rescale_handle(hout[i], a, a2, h, 1.0)
            hin[i + 1] = rescale_handle(hin[i + 1], b, b2, h, -1.0)
    return [k.replace(tangent="free", in_handle=(float(hin[i, 0]), float(hin[i, 1])),
                      out_handle=(float(hout[i, 0]), float(hout[i, 1])))
            for i, k in enumerate(keys)]


#: Ts cannot evaluate Bezier (weighted) segments narrower than about 1e-10 time codes
#: (``_FindMonotonicZero`` fails): fitted pieces of a channel that stays weighted are no narrower
BEZIER_MIN_WIDTH = 1e-9


def _thirds(keys: list[Key], skip: set[int] | None = None) -> bool:
    """Whether every bezier segment of ``keys`` (but those in ``skip``) has both handles a third
    of its interval in time: a Hermite in t, the same curve weighted or not."""
    for i in range(len(keys) - 1):
        k, n = keys[i], keys[i + 1]
        if k.interp != "bezier" or (skip and i in skip):
            continue
        h = n.t - k.t
        if not (math.isclose((k.out_handle or (0, 0))[0], h / 3, rel_tol=1e-12)
                and math.isclose(-(n.in_handle or (0, 0))[0], h / 3, rel_tol=1e-12)):
            return False
    return True


def _fit_easing(c: Curve, keys: list[Key], tol: float, notes: list[str],
                min_width: float = 0.0) -> tuple[list[Key], float]:
    """Easing segments as Hermite pieces within ``tol``: from the formula's one-sided limits at the
    segment's ends, so that a jump there (elastic misses an end by ``2^-10`` of its amplitude)
    becomes a dual-valued key; a vertical end tangent (circ) is approached by pieces that shrink
    toward it. Where the key's own value differs from the value just after it (elastic ``in``),
    a format whose knots hold the value after a jump cannot keep that instant: noted."""
    pw = c.piecewise
    out: list[Key] = []
    worst = 0.0
    n = len(keys)
    same = 1e-12 * max(1.0, max(abs(k.v) for k in keys))
    for i in range(n):
        k = keys[i]
        if k.interp not in EASING_INTERPS or i == n - 1:
            out.append(k)
            continue
        fn = _raw_segment(pw, i)
        pieces, err = hermite_pieces(fn, k.t, keys[i + 1].t, tol, min_width=min_width)
        worst = max(worst, err)
        vertical = _vertical_ends(fn, pieces, tol) if min_width > 0 else {}
        first = pieces[0]
        start = k
        if abs(first.v0 - k.v) > same:  # the formula leaves its key with a jump (elastic in)
            out = set_value([*out, k], len(out), first.v0)  # what arrives at the key is kept
            start = out.pop()
            notes.append(f"key {i} (t={k.t:g}): the {k.interp} segment leaves its value {k.v:g} at once for "
                         f"{first.v0:g}; the key's own instant takes the value after it")
        handles = [vertical.get(j) or (_third(q.hi - q.lo, q.m0, "out"), _third(q.hi - q.lo, q.m1, "in"))
                   for j, q in enumerate(pieces)]
        for j, p in enumerate(pieces):
            hout = handles[j][0]
            if j == 0:
                out.append(start.replace(interp="bezier", out_handle=hout))
            else:
                out.append(Key(p.lo, p.v0, interp="bezier", tangent="free", in_handle=handles[j - 1][1],
                               out_handle=hout))
        nxt = keys[i + 1].replace(in_handle=handles[-1][1])
        last = pieces[-1]
        if abs(last.v1 - nxt.value_in) > same:  # the formula arrives beside its end key (elastic out)
            nxt = nxt.replace(v_in=last.v1)
        keys[i + 1] = nxt
    return out, worst


def _vertical_ends(f: Any, pieces: list[HermitePiece], tol: float
                   ) -> dict[int, tuple[tuple[float, float], tuple[float, float]]]:
    r"""Weighted Bezier handles (out, in) for the end pieces of ``pieces`` that meet a vertical
    tangent of ``f`` (an infinite end slope, circ's) and that no Hermite piece fits within ``tol``.

    Pieces shrink toward a vertical end only down to a width a format's reader evaluates
    (:data:`BEZIER_MIN_WIDTH`); there ``f`` still moves as :math:`A\sqrt{t_e - t}` by
    :math:`A\sqrt{w}` over the last piece's width :math:`w`, which a cubic in :math:`t` cannot
    follow. A Bezier whose handle at that end is short in time, :math:`\epsilon w`, but long in
    value, :math:`d`, has :math:`x(u) \approx t_e - 3 \epsilon w (1 - u) - c (1 - u)^2`: a square
    root down to :math:`\epsilon^2 w` of the end. :math:`d` (and the other handle's length along
    the known slope) are chosen to minimise the largest error at the piece's check points; the
    result is used only where it is within ``tol``.
    """
    from scipy.optimize import minimize_scalar

    out: dict[int, tuple[tuple[float, float], tuple[float, float]]] = {}
    for j, side in ((0, "lo"), (len(pieces) - 1, "hi")):
        p = pieces[j]
        w, dv = p.hi - p.lo, p.v1 - p.v0
        slopes = f(np.array([p.lo, p.hi]), 1)
        if np.isfinite(slopes[0 if side == "lo" else 1]) or dv == 0 or j in out:
            continue
        if _piece(f, p.lo, p.hi)[1] <= tol:
            continue
        tc = p.lo + w * _CHECK
        y = f(tc)
        sign = math.copysign(1.0, dv)
        best: tuple[float, tuple[tuple[float, float], tuple[float, float]]] | None = None
        for eps in (1e-3, 1e-4):
            for a in (1 / 3, 0.5, 0.2):
                args = (p, side, a, eps, sign, tc, y)
                r = minimize_scalar(_vertical_error, bounds=(0.0, 1.5 * abs(dv)), args=args, method="bounded",
                                    options={"xatol": 1e-12 * abs(dv)})
                e = _vertical_error(float(r.x), *args)
                if best is None or e < best[0]:
                    best = (e, _vertical_handles(float(r.x), p, side, a, eps, sign))
        if best is not None and best[0] <= tol:
            out[j] = best[1]
    return out


def _vertical_handles(d: float, p: HermitePiece, side: str, a: float, eps: float, sign: float
                      ) -> tuple[tuple[float, float], tuple[float, float]]:
    """(out, in) handles of piece ``p`` with the end ``side`` near-vertical: ``eps`` of the width in
    time, ``sign * d`` in value; the other handle ``a`` of the width along the piece's slope."""
    w = p.hi - p.lo
    if side == "hi":
        return (a * w, p.m0 * a * w), (-eps * w, -sign * d)
    return (eps * w, sign * d), (-a * w, -p.m1 * a * w)


def _vertical_error(d: float, p: HermitePiece, side: str, a: float, eps: float, sign: float, tc: np.ndarray,
                    y: np.ndarray) -> float:
    """The largest error at ``tc`` (values ``y``) of the weighted Bezier of :func:`_vertical_handles`."""
    w = p.hi - p.lo
    hout, hin = _vertical_handles(d, p, side, a, eps, sign)
    c = Curve([Key(p.lo, p.v0, interp="bezier", tangent="free", in_handle=(-w / 3, 0.0), out_handle=hout),
               Key(p.hi, p.v1, tangent="free", in_handle=hin, out_handle=(w / 3, 0.0))],
              weighted=True, anti_regression="keep_ratio")
    e = float(np.max(np.abs(np.asarray(c(tc), dtype=float) - y)))
    return e if np.isfinite(e) else math.inf


def unroll_counted(keys: list[Key], pre: Extrapolation, post: Extrapolation, pre_slope: float,
                   post_slope: float, pre_delta: float, post_delta: float
                   ) -> tuple[list[Key], Extrapolation, Extrapolation]:
    r"""Counted cycles written out as keys, with the engine's meaning.

    Parameters
    ----------
    keys : list of Key
        The channel's keys.
    pre, post : Extrapolation
        Its extrapolation (a side with ``count`` is unrolled).
    pre_slope, post_slope : float
        The end slopes, for a ``linear`` ``beyond``.
    pre_delta, post_delta : float
        The value offsets per repetition of ``cycle_offset``.

    Returns
    -------
    keys : list of Key
        The keys with the repetitions written out.
    pre, post : Extrapolation
        The counted sides replaced by their ``beyond`` (with the slope for ``linear``).

    Notes
    -----
    :func:`motioncurves.loops.unroll_repetitions`: N repetitions, then ``beyond`` from the ORIGINAL
    end key (the jump becomes a dual-valued end key). Ts's extrapolation loops repeat forever
    (they have no count), so counted repetitions are written as knots.

    References
    ----------
    .. [1] OpenUSD, "Ts: Splines" (knots, tangents, extrapolation, loops),
       https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.extrapolation import Extrapolation
    >>> from motioncurves.io.usd import unroll_counted
    >>> keys = [mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear")]
    >>> out, pre, post = unroll_counted(keys, Extrapolation(), Extrapolation("cycle", count=1, beyond="linear"),
    ...                                 0.0, 0.1, 0.0, 0.0)
    >>> [(k.t, k.v, k.v_in) for k in out], post.mode
    ([(0.0, 0.0, None), (10.0, 0.0, 1.0), (20.0, 2.0, 1.0)], 'linear')
    """
    out = unroll_repetitions(keys, pre, post, pre_delta=pre_delta, post_delta=post_delta, pre_slope=pre_slope,
                             post_slope=post_slope)
    if post.count:
        post = Extrapolation("linear", slope=post_slope) if post.beyond == "linear" else Extrapolation()
    if pre.count:
        pre = Extrapolation("linear", slope=pre_slope) if pre.beyond == "linear" else Extrapolation()
    return out, pre, post


def keep_cycle_offsets(keys: list[Key], pre: Extrapolation, post: Extrapolation, pre_delta: float,
                       post_delta: float) -> list[Key]:
    """End keys that give ``cycle_offset`` sides the channel's own offsets per repetition.

    A format's offset is literal: last value - first value after the keys, and the last key's
    ``v_in`` - the first key's before them (USD's loopRepeat; the engine's rule). When writing
    changed an end key (an easing that leaves its first key with a jump makes that key dual
    valued, its value the one after the jump), the offsets move with it. Values that no segment
    uses carry the channel's offsets instead: after the keys, the last key's own value (a
    repetition owns that instant under seam ``start``), dual valued so that the segment still
    arrives where it did; before them, the first key's ``v_in``.
    """
    keys = list(keys)
    if len(keys) < 2:
        return keys
    same = 1e-15 * max(1.0, max(abs(k.v) for k in keys))
    if post.mode == "cycle_offset" and post.count is None:
        last = keys[-1]
        want = keys[0].v + post_delta
        if abs((last.v - keys[0].v) - post_delta) > same:
            keys = set_value(keys, len(keys) - 1, want)
    if pre.mode == "cycle_offset" and pre.count is None:
        first = keys[0]
        want = keys[-1].value_in - pre_delta
        if abs((keys[-1].value_in - first.value_in) - pre_delta) > same:
            keys[0] = first.replace(v_in=want if want != first.v else None)
    return keys


def prepare(channel: Curve | BSplineCurve, name: str, *, tolerance: float | None = None, target: str = "the target",
            seam: str | None = None, fit_share: float = 0.5, dual_offsets: bool = True) -> Prepared:
    r"""A channel as plain free keys a spline format can hold, or a one-line refusal.

    Parameters
    ----------
    channel : Curve or BSplineCurve
        The channel.
    name : str
        Its name, for messages.
    tolerance : float, optional
        Relative to the channel's value range (:func:`motioncurves.io.readback.value_range`), where
        segments must be fitted.
    target : str, default "the target"
        The format's name, for messages.
    seam : str, optional
        The target's own seam rule, noted where it changes any value.
    fit_share : float, default 0.5
        The share of the tolerance fitted segments aim at.
    dual_offsets : bool, default True
        The target's cycle offsets follow dual values as the engine's do (USD).

    Returns
    -------
    Prepared
        The keys, extrapolation and report.

    Raises
    ------
    FormatError
        For what the target cannot hold (``<target> cannot hold ...``): quaternion channels, channel
        kinds it has no keys for, one side cycling forever with the other counted.

    Notes
    -----
    ``tolerance`` is relative to the channel's value range (:func:`readback.value_range`); fitted
    segments aim at ``fit_share`` of it (the writer measures the file it wrote and asks for a
    smaller share where that is over the tolerance). ``seam``: the target's own seam rule
    (:mod:`motioncurves.extrapolation`), noted where it changes any value. ``max_error`` is the
    dense measure of the prepared keys as this package evaluates them, against the channel under
    ``seam``; writers replace it by the measure of the file they wrote. ``dual_offsets``: the
    target's cycle offsets follow dual values as the engine's do (USD), so end keys are adjusted
    to keep them (:func:`keep_cycle_offsets`); a target with single-valued keys does its own.

    References
    ----------
    .. [1] OpenUSD, "Ts: Splines" (knots, tangents, extrapolation, loops),
       https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> from motioncurves import museum
    >>> from motioncurves.io.usd import prepare
    >>> p = prepare(museum.elastic_settle(), "settle", tolerance=1e-4)  # an easing: fitted knots
    >>> p.fitted, p.max_error <= p.tolerance
    (True, True)
    """
    from .readback import measure, seam_change, with_seam

    if isinstance(channel, QuaternionCurve):
        raise FormatError(f"{target} cannot hold rotation (quaternion) channels; split it into scalar channels "
                          "first", channel=name)
    rel = DEFAULT_TOLERANCE if tolerance is None else float(tolerance)
    notes: list[str] = []
    source = channel
    pw = channel.piecewise
    post_delta = float(pw.cycle_delta)
    pre_delta = float(pw.cycle_delta if pw.pre_cycle_delta is None else pw.pre_cycle_delta)
    vrange = _range(channel)
    tol_abs = max(rel * vrange, 1e-12)
    tol = tol_abs * fit_share
    fitted = False
    worst = 0.0
    if isinstance(channel, BSplineCurve):
        keys, worst, fitted = _pieces_to_keys(pw, tol)
        weighted = True
        pre_slope, post_slope = pw.pre.slope, pw.post.slope
        notes.append(f"B-spline of degree {channel.degree} written as {len(keys)} keys"
                     + (" (fitted)" if fitted else " (exact)"))
        pre, post = channel.pre, channel.post
    elif isinstance(channel, Curve):
        looped = channel if channel.inner_loop is not None else None
        channel = channel.expanded  # an inner loop as explicit keys (the USD writer restores it)
        keys = _resolved_keys(channel)
        weighted = channel.weighted
        hin, hout = channel.handles
        pre_slope, post_slope = end_slopes(channel, hin, hout)
        easing_at = {i for i, k in enumerate(keys[:-1]) if k.interp in EASING_INTERPS}
        if weighted and easing_at and _thirds(keys, easing_at):
            weighted = False  # every bezier segment is a Hermite in t (as fitted pieces are): Ts's Hermite
        if easing_at:
            n0 = len(keys)
            keys, worst = _fit_easing(channel, keys, tol, notes, BEZIER_MIN_WIDTH if weighted else 0.0)
            fitted = True
            extra = len(keys) - n0
            notes.insert(0, f"easing segments fitted with {extra} extra keys" if extra else
                         "easing segments written as Bezier segments within the tolerance (no extra keys)")
        if keys[-1].interp in EASING_INTERPS:
            keys[-1] = keys[-1].replace(interp="bezier")
        pre, post = channel.pre, channel.post
        if looped is not None and target == "USD":
            keys, pre_slope, post_slope = _hidden_end_knots(looped, keys, pre_slope, post_slope, notes)
    else:
        raise FormatError(f"{target} cannot hold a {type(channel).__name__} channel", channel=name)
    pre = Extrapolation("linear", slope=float(pre_slope)) if pre.mode == "linear" else pre
    post = Extrapolation("linear", slope=float(post_slope)) if post.mode == "linear" else post
    if len(keys) == 1:
        pre = pre if pre.mode == "linear" else Extrapolation()
        post = post if post.mode == "linear" else Extrapolation()
    if (pre.count or post.count) and len(keys) > 1:
        if (pre.count and post.forever_cyclic) or (post.count and pre.forever_cyclic):
            raise FormatError(f"{target} cannot hold a channel that cycles forever on one side and a counted "
                              "number of times on the other (no cycle counts: the repetitions cannot be written out "
                              "as keys without changing the other side's period); remove the count or count both "
                              "sides", channel=name)
        keys, pre, post = unroll_counted(keys, pre, post, float(pre_slope), float(post_slope), pre_delta,
                                         post_delta)
        notes.append("counted cycles written out as keys")
    elif len(keys) > 1 and dual_offsets:
        keys = keep_cycle_offsets(keys, pre, post, pre_delta, post_delta)
    reference = source  # (an inner loop's ends are the loop's, not its written-out keys')
    if seam is not None and len(keys) > 1:
        reference = with_seam(source, seam)
        change = seam_change(source, seam)
        if change > 0:
            notes.append(f"{target} gives an exact repetition boundary to a different repetition (seam {seam!r}, "
                         f"not the channel's): where the cycle jumps, the value at those instants (and at the "
                         f"images of jumps in repetitions that run backwards) changes by up to {change:.3g}; "
                         f"max_error is measured under {target}'s rule")
    prepared = Prepared(keys, weighted, pre, post, notes, 0.0, fitted)
    prepared.max_error = measure(reference, {"keys": prepared.curve()})[0].value
    prepared.tolerance = tol_abs
    return prepared


HIDDEN_ENDS_NOTE = ("the authored end keys the inner loop hides (Ts extrapolates from them) written as held "
                    "knots one float step beyond the loop's ends")


def _hidden_end_knots(looped: Curve, keys: list[Key], pre_slope: float, post_slope: float,
                      notes: list[str]) -> tuple[list[Key], float, float]:
    """Baked inner-loop keys with the authored end keys the loop hides (Ts extrapolates from them,
    :func:`motioncurves.loops.hidden_end_keys`) as held knots one float step beyond the loop's
    ends, so the written knots evaluate as the loop does on both sides of each end; the sides'
    slopes are the loop's. Only where neither side cycles (a cycle's period would change)."""
    assert looped.inner_loop is not None
    first, last = hidden_end_keys(looped.keys, looped.inner_loop)
    if (first is None and last is None) or looped.pre.cyclic or looped.post.cyclic:
        return keys, pre_slope, post_slope
    pw = looped.piecewise
    def held(t: float, v: float) -> Key:
        return Key(t, v, interp="constant", tangent="free", in_handle=(0.0, 0.0), out_handle=(0.0, 0.0))

    keys = list(keys)
    if first is not None:
        keys.insert(0, held(float(np.nextafter(keys[0].t, -np.inf)), first.value_in))
        pre_slope = float(pw.pre.slope)
    if last is not None:
        keys[-1] = keys[-1].replace(interp="constant")
        keys.append(held(float(np.nextafter(keys[-1].t, np.inf)), last.v))
        post_slope = float(pw.post.slope)
    notes.append(HIDDEN_ENDS_NOTE)
    return keys, pre_slope, post_slope


def _range(channel: Any) -> float:
    from .readback import value_range

    return value_range(channel.expanded if isinstance(channel, Curve) else channel)


# -------------------------------------------------------------------------------------------------
# Inner loops
# -------------------------------------------------------------------------------------------------


def _loop_meta(lp: Any) -> dict[str, Any]:
    return {"proto_start": float(lp.protoStart), "proto_end": float(lp.protoEnd),
            "num_pre_loops": int(lp.numPreLoops), "num_post_loops": int(lp.numPostLoops),
            "value_offset": float(lp.valueOffset)}


# -------------------------------------------------------------------------------------------------
# Reading
# -------------------------------------------------------------------------------------------------


_HELD = Extrapolation()


def _pxr(file: str) -> Any:
    from ..errors import require

    require("pxr", "usd", "reading and writing USD")
    _tf.import_pxr()
    from pxr import Sdf, Ts, Usd

    return Usd, Sdf, Ts


def _quiet(fn: Any, *args: Any) -> Any:
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fn(*args)


def _interp_name(Ts: Any, mode: Any, ctx: dict[str, Any]) -> str:
    if mode == Ts.InterpHeld:
        return "constant"
    if mode == Ts.InterpLinear:
        return "linear"
    if mode == Ts.InterpCurve:
        return "bezier"
    raise FormatError("a USD value block (a segment with no value) has no motioncurves equivalent", **ctx,
                      field="interp")


def _algo(Ts: Any, a: Any) -> str | None:
    if a == Ts.TangentAlgorithmAutoEase:
        return "autoEase"
    if a == Ts.TangentAlgorithmNone:
        return None
    return "custom" if a == Ts.TangentAlgorithmCustom else None


def _widths(kn: Any, knots: list[Any], i: int, weighted: bool) -> tuple[float, float]:
    """A knot's tangent widths. Hermite widths are a third of the adjacent interval (0 outside
    the knots), as Ts reports them; the Ts of USD 25.02 (Blender 4.5's) refuses to report them."""
    if weighted:
        return float(kn.GetPreTanWidth()), float(kn.GetPostTanWidth())
    t = float(kn.GetTime())
    ws = (t - float(knots[i - 1].GetTime())) / 3.0 if i > 0 else 0.0
    wo = (float(knots[i + 1].GetTime()) - t) / 3.0 if i + 1 < len(knots) else 0.0
    return ws, wo


def spline_to_curve(spline: Any, *, file: str | None = None, channel: str | None = None) -> Curve:
    """One Ts spline as a motioncurves curve (see the module docstring for the mapping)."""
    _tf.import_pxr()
    from pxr import Ts

    ctx: dict[str, Any] = {"file": file, "channel": channel}
    weighted = spline.GetCurveType() != Ts.CurveTypeHermite
    knots = list(spline.GetKnots().values())
    if not knots:
        raise FormatError("the spline has no knots", **ctx)
    keys: list[Key] = []
    for i, kn in enumerate(knots):
        c = {**ctx, "key": i}
        t, v = float(kn.GetTime()), float(kn.GetValue())
        interp = _interp_name(Ts, kn.GetNextInterpolation(), c) if i < len(knots) - 1 else \
            _last_interp(Ts, kn)
        ss, so = float(kn.GetPreTanSlope()), float(kn.GetPostTanSlope())
        ws, wo = _widths(kn, knots, i, weighted)
        meta: dict[str, Any] = {}
        # (tangent algorithms came with USD 25.05; Blender 4.5's Ts has none)
        algorithms = (("pre_algorithm", getattr(kn, "GetPreTanAlgorithm", None)),
                      ("post_algorithm", getattr(kn, "GetPostTanAlgorithm", None)))
        for side, get in algorithms:
            name = None if get is None else _algo(Ts, get())
            if name is not None:
                meta[side] = name
        if ws == 0 and ss != 0:
            meta["pre_slope"] = ss
        if wo == 0 and so != 0:
            meta["post_slope"] = so
        keys.append(Key(t, v, interp=interp, tangent="free", in_handle=(-ws, -ss * ws), out_handle=(wo, so * wo),
                        v_in=float(kn.GetPreValue()) if kn.IsDualValued() else None,
                        meta={"usd": meta} if meta else None))
    cmeta: dict[str, Any] = {}
    loop: InnerLoop | None = None
    baked = keys
    if _quiet(spline.HasInnerLoops):
        try:
            loop = InnerLoop.of(_loop_meta(_quiet(spline.GetInnerLoopParams)))
            baked = expand_inner_loop(keys, loop)
        except FormatError as e:
            raise e.within(file=file, channel=channel) from None
    sides = {}
    for side, ex in (("pre", spline.GetPreExtrapolation()), ("post", spline.GetPostExtrapolation())):
        sides[side] = _extrap(Ts, spline, ex, side, baked, cmeta, ctx)
    try:
        return Curve(keys, weighted=weighted, auto_smoothing="none", anti_regression="keep_ratio",
                     pre=sides["pre"], post=sides["post"], meta={"usd": cmeta} if cmeta else None,
                     inner_loop=loop)
    except FormatError as e:
        raise e.within(file=file, channel=channel) from None


class _Knots:
    """Every knot of many Ts splines read at once (``read_usd``'s bulk path): each knot field over
    all of them into one numpy column, and the channels that need more than the columns found by
    array masks.

    Ts has no bulk accessor for knots, so every knot of every spline goes into one list and each
    field (time, value, the slopes and widths, dual value, next interpolation, tangent algorithms)
    is read over the whole list by one ``map`` of the unbound ``Ts.Knot`` getter: about ten pxr
    calls a knot, no Python bytecode a knot. Enum-valued fields are told apart by identity (Ts
    returns its registered enum objects; anything else is read by its ``value``). Hermite widths are
    a third of the adjacent interval, ``(t[i] - t[i-1]) / 3`` (0 outside the knots), the float64
    operations of :func:`spline_to_curve`, so the two agree bit for bit. Keys with per-key metadata
    (a named tangent algorithm, a slope on a zero-width side) are found by masks; only those get a
    dict. A channel is visited in Python only where it is not plain (inner loops, no knots, a
    value-block segment, an extrapolation other than held): :meth:`channel` does that, in file
    order, and raises what :func:`spline_to_curve` raises; :meth:`curves` makes the rest one key
    table (checked at once by :func:`motioncurves.columns.check`) and a curve per row.
    """

    def __init__(self, splines: list[Any]) -> None:
        import warnings
        from itertools import chain
        from operator import attrgetter, methodcaller

        _tf.import_pxr()
        from pxr import Ts

        from ..columns import INTERP_CODE

        S, K = Ts.Spline, Ts.Knot
        n = len(splines)
        self.splines = splines
        with warnings.catch_warnings():  # (inner loops are deprecated in 26.11: Ts warns on asking)
            warnings.simplefilter("ignore")
            self.looped = np.fromiter(map(S.HasInnerLoops, splines), bool, n)
        lists = list(map(methodcaller("values"), map(S.GetKnots, splines)))
        if self.looped.any():  # (their knots are read by spline_to_curve)
            lists = [[] if lp else ks for ks, lp in zip(lists, self.looped.tolist(), strict=True)]
        counts = np.fromiter(map(len, lists), np.int64, n)
        offsets = np.zeros(n + 1, np.int64)
        np.cumsum(counts, out=offsets[1:])
        self.knots = knots = list(chain.from_iterable(lists))
        self.counts, self.offsets = counts, offsets
        N = len(knots)
        hermite = Ts.CurveTypeHermite
        self.weighted = [ct != hermite for ct in map(S.GetCurveType, splines)]

        def floats(get: Any, ks: list[Any]) -> np.ndarray:
            return np.fromiter(map(get, ks), float, len(ks))

        def codes(get: Any, known: tuple[Any, ...]) -> np.ndarray:
            """Each knot's enum ``value``, by the identity of the enum object Ts returns."""
            ids = np.fromiter(map(id, map(get, knots)), np.int64, N)
            out = np.full(N, -1, np.int64)
            for e in known:
                out[ids == id(e)] = e.value
            for i in np.flatnonzero(out == -1).tolist():  # (an object Ts made afresh)
                out[i] = get(knots[i]).value
            return out

        self.t = t = floats(K.GetTime, knots)
        self.v = floats(K.GetValue, knots)
        ss = floats(K.GetPreTanSlope, knots)
        so = floats(K.GetPostTanSlope, knots)
        self.dual = dual = np.fromiter(map(K.IsDualValued, knots), bool, N)
        self.vin = self.v
        if dual.any():
            idx = np.flatnonzero(dual)
            self.vin = self.v.copy()
            self.vin[idx] = floats(K.GetPreValue, [knots[i] for i in idx.tolist()])
        # widths: stored on weighted (Bezier) splines; a third of the adjacent interval on Hermite ones
        ws = np.zeros(N)
        wo = np.zeros(N)
        nonempty = counts > 0
        is_first = np.zeros(N, bool)
        is_first[offsets[:-1][nonempty]] = True
        is_last = np.zeros(N, bool)
        is_last[offsets[1:][nonempty] - 1] = True
        w_key = np.repeat(np.array(self.weighted, bool), counts)
        if w_key.any():
            wi = np.flatnonzero(w_key)
            wk = knots if len(wi) == N else [knots[i] for i in wi.tolist()]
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
        mode = codes(K.GetNextInterpolation, (Ts.InterpCurve, Ts.InterpHeld, Ts.InterpLinear, Ts.InterpValueBlock))
        interp = np.full(N, INTERP_CODE["bezier"], np.int8)
        interp[mode == Ts.InterpHeld.value] = INTERP_CODE["constant"]
        interp[mode == Ts.InterpLinear.value] = INTERP_CODE["linear"]
        self.interp = interp
        known = (mode == Ts.InterpHeld.value) | (mode == Ts.InterpLinear.value) | (mode == Ts.InterpCurve.value)
        bad_knot = np.flatnonzero(~known & ~is_last)
        bad_channel = np.searchsorted(offsets, bad_knot, side="right") - 1
        self.bad = dict(zip(bad_channel.tolist()[::-1], bad_knot.tolist()[::-1], strict=True))  # each channel's first
        # per-key metadata: a named tangent algorithm, a slope on a zero-width side
        named: list[tuple[str, np.ndarray, dict[int, str]]] = []
        if N and hasattr(K, "GetPreTanAlgorithm"):
            algo_name = {Ts.TangentAlgorithmAutoEase.value: "autoEase", Ts.TangentAlgorithmCustom.value: "custom"}
            algos = (Ts.TangentAlgorithmNone, Ts.TangentAlgorithmCustom, Ts.TangentAlgorithmAutoEase)
            for side, get in (("pre_algorithm", K.GetPreTanAlgorithm), ("post_algorithm", K.GetPostTanAlgorithm)):
                named.append((side, codes(get, algos), algo_name))
        pre_slope = (ws == 0) & (ss != 0)
        post_slope = (wo == 0) & (so != 0)
        has_meta = pre_slope | post_slope
        for _, cs, names_of in named:
            has_meta |= np.isin(cs, list(names_of))
        self.key_meta: list[Mapping[str, Any] | None] | None = None
        if has_meta.any():
            key_meta: list[Mapping[str, Any] | None] = [None] * N
            for i in np.flatnonzero(has_meta).tolist():
                km: dict[str, Any] = {}
                for side, cs, names_of in named:
                    name = names_of.get(int(cs[i]))
                    if name is not None:
                        km[side] = name
                if pre_slope[i]:
                    km["pre_slope"] = float(ss[i])
                if post_slope[i]:
                    km["post_slope"] = float(so[i])
                key_meta[i] = {"usd": km}
            self.key_meta = key_meta
        self.hin = np.stack([-ws, -ss * ws], axis=1)
        self.hout = np.stack([wo, so * wo], axis=1)
        # extrapolation: held on both sides needs no Python step; the rest is visited by channel()
        self.pre_ex = list(map(S.GetPreExtrapolation, splines))
        self.post_ex = list(map(S.GetPostExtrapolation, splines))
        mode_of = attrgetter("mode")
        held = id(Ts.ExtrapHeld)
        plain = (np.fromiter(map(id, map(mode_of, self.pre_ex)), np.int64, n) == held)
        plain &= np.fromiter(map(id, map(mode_of, self.post_ex)), np.int64, n) == held
        plain &= ~self.looped & nonempty
        if self.bad:
            plain[list(self.bad)] = False
        self.plain = plain
        self.pre: list[Extrapolation] = [_HELD] * n
        self.post: list[Extrapolation] = [_HELD] * n
        self.cmeta: list[dict[str, Any] | None] = [None] * n

    def channel(self, c: int, name: str, type_name: str, file: str) -> Curve | None:
        """Spline ``c``'s curve if it has inner loops (made by :func:`spline_to_curve`), else None
        (its keys are row ``c`` of the table :meth:`curves` makes); raises what
        :func:`spline_to_curve` raises for it."""
        if self.plain[c]:
            return None
        from pxr import Ts

        ctx: dict[str, Any] = {"file": file, "channel": name}
        spline = self.splines[c]
        if self.looped[c]:
            cv = spline_to_curve(spline, file=file, channel=name)
            m = dict(cv.meta or {})
            m["usd"] = {**m.get("usd", {}), "type": type_name}
            return cv.replace(meta=m)
        a, b = int(self.offsets[c]), int(self.offsets[c + 1])
        if a == b:
            raise FormatError("the spline has no knots", **ctx)
        if c in self.bad:
            k = self.bad[c]
            _interp_name(Ts, self.knots[k].GetNextInterpolation(), {**ctx, "key": k - a})  # raises
        cmeta: dict[str, Any] = {}
        t0, tn = float(self.t[a]), float(self.t[b - 1])
        self.pre[c] = _extrap_of(Ts, spline, self.pre_ex[c], "pre", t0, tn, b - a, cmeta, ctx)
        self.post[c] = _extrap_of(Ts, spline, self.post_ex[c], "post", t0, tn, b - a, cmeta, ctx)
        self.cmeta[c] = cmeta
        return None

    def curves(self, types: list[str], names: list[str], file: str, samples: list[dict[str, Any]]) -> list[Curve]:
        """The curves of the splines without inner loops (in order; ``types`` and ``names`` are
        theirs), then of the time-sampled ``samples`` (:func:`_samples_columns`), all rows of one
        key table, checked at once."""
        from .. import columns
        from ..columns import ANTI_REGRESSIONS, TANGENT_CODE, KeyTable

        rows = np.flatnonzero(~self.looped)
        n = len(rows)
        counts = self.counts[rows]
        metas: list[dict[str, Any]] = []
        for c, ty in zip(rows.tolist(), types, strict=True):
            cm = self.cmeta[c]
            metas.append({"usd": {**cm, "type": ty} if cm else {"type": ty}})
        pre = [self.pre[c] for c in rows.tolist()] if len(rows) < len(self.pre) else self.pre
        post = [self.post[c] for c in rows.tolist()] if len(rows) < len(self.post) else self.post
        t, v, vin, interp, hin, hout = self.t, self.v, self.vin, self.interp, self.hin, self.hout
        dual: np.ndarray | None = self.dual
        key_meta = self.key_meta
        weighted = [self.weighted[c] for c in rows.tolist()]
        smoothing = [0] * n
        anti = [ANTI_REGRESSIONS.index("keep_ratio")] * n
        if samples:  # (a curve of time samples: default settings, held or linear keys, flat handles)
            st = np.concatenate([s["t"] for s in samples])
            sv = np.concatenate([s["v"] for s in samples])
            m = len(st)
            counts = np.concatenate([counts, [len(s["t"]) for s in samples]]).astype(np.int64)
            t, v, vin = np.concatenate([t, st]), np.concatenate([v, sv]), np.concatenate([vin, sv])
            interp = np.concatenate([interp, np.concatenate([s["interp"] for s in samples])])
            hin = np.concatenate([hin, np.zeros((m, 2))])
            hout = np.concatenate([hout, np.zeros((m, 2))])
            dual = np.concatenate([dual, np.zeros(m, bool)])
            if key_meta is not None:
                key_meta = key_meta + [None] * m
            weighted += [True] * len(samples)
            smoothing += [1] * len(samples)
            anti += [ANTI_REGRESSIONS.index("contain")] * len(samples)
            pre, post = list(pre) + [_HELD] * len(samples), list(post) + [_HELD] * len(samples)
            metas += [{"usd": {"source": "timeSamples"}} for _ in samples]
        C = len(counts)
        ko = np.zeros(C + 1, np.int64)
        np.cumsum(counts, out=ko[1:])
        K = len(t)
        free = np.full(K, TANGENT_CODE["free"], np.int8)
        table = KeyTable(
            key_offsets=ko, t=t, v=v, vin=vin, interp=interp, m_in=free, m_out=free.copy(), hin=hin, hout=hout,
            weighted=np.array(weighted, bool), smoothing=np.array(smoothing, np.int8),
            anti_regression=np.array(anti, np.int8), pre=tuple(pre), post=tuple(post), frames_per_unit=np.ones(C),
            dual=dual if dual is not None and dual.any() else None,
            key_meta=None if key_meta is None else tuple(key_meta))
        columns.check(table, names, file)
        return Curve.all_of_table(table, [{"meta": m} for m in metas])


def _samples_columns(attr: Any, held: bool, ctx: dict[str, Any]) -> dict[str, Any] | Curve | None:
    """A scalar attribute's time samples as key columns (``t``, ``v``, ``interp``) for
    :meth:`_Knots.curves`; where a sample is blocked, not a number or not finite, what
    :func:`_time_samples_curve` (the per-key reference) returns or raises for it."""
    from ..columns import INTERP_CODE

    times = attr.GetTimeSamples()
    if not times:
        return None
    values = list(map(attr.Get, times))
    try:
        v = None if None in values else np.array(values, dtype=float)
    except (TypeError, ValueError):
        v = None
    t = np.array(times, dtype=float)
    if v is None or v.shape != t.shape or not np.isfinite(v).all() or not np.isfinite(t).all():
        return _time_samples_curve(attr, held, ctx)
    return {"t": t, "v": v, "interp": np.full(len(t), INTERP_CODE["constant" if held else "linear"], np.int8)}


def _last_interp(Ts: Any, kn: Any) -> str:
    m = kn.GetNextInterpolation()
    return {Ts.InterpHeld: "constant", Ts.InterpLinear: "linear"}.get(m, "bezier")


def _extrap(Ts: Any, spline: Any, ex: Any, side: str, keys: list[Key], cmeta: dict[str, Any],
            ctx: dict[str, Any]) -> Extrapolation:
    return _extrap_of(Ts, spline, ex, side, keys[0].t, keys[-1].t, len(keys), cmeta, ctx)


def _extrap_of(Ts: Any, spline: Any, ex: Any, side: str, t_first: float, t_last: float, n: int,
               cmeta: dict[str, Any], ctx: dict[str, Any]) -> Extrapolation:
    """One side's extrapolation of a spline whose (baked) keys span [t_first, t_last], n of them."""
    mode = ex.mode
    if mode == Ts.ExtrapValueBlock:
        raise FormatError(f"{side}-extrapolation is a USD value block (no value): no motioncurves equivalent",
                          **ctx, field=side)
    if mode == Ts.ExtrapHeld:
        return Extrapolation()
    if mode == Ts.ExtrapSloped:
        return Extrapolation("linear", slope=float(ex.slope))
    if mode == Ts.ExtrapLinear:
        t = t_first - 1.0 if side == "pre" else t_last + 1.0
        cmeta[f"{side}_extrapolation"] = "linear"
        return Extrapolation("linear", slope=float(spline.EvalDerivative(t)))
    name = {Ts.ExtrapLoopRepeat: "cycle_offset", Ts.ExtrapLoopReset: "cycle",
            Ts.ExtrapLoopOscillate: "oscillate"}.get(mode)
    if name is None:
        raise FormatError(f"unknown USD extrapolation mode {mode}", **ctx, field=side)
    if n < 2:
        return Extrapolation()
    return Extrapolation(name, seam="start")  # Ts's repetitions are half-open, [start, end)


def _time_samples_curve(attr: Any, held: bool, ctx: dict[str, Any]) -> Curve | None:
    times = attr.GetTimeSamples()
    if not times:
        return None
    keys = []
    for i, t in enumerate(times):
        val = attr.Get(t)
        if val is None:
            raise FormatError(f"a USD value block at time {t!r} (no value) has no motioncurves equivalent",
                              **ctx, key=i)
        try:
            v = float(val)
        except (TypeError, ValueError):
            return None
        keys.append(Key(float(t), v, interp="constant" if held else "linear", tangent="free",
                        in_handle=(0.0, 0.0), out_handle=(0.0, 0.0)))
    try:
        return Curve(keys, meta={"usd": {"source": "timeSamples"}})
    except FormatError as e:  # (a sample that is not a finite number: the file and attribute named)
        raise e.within(file=ctx.get("file"), channel=ctx.get("channel")) from None


_SCALAR_TYPES = ("double", "float", "half")


def _under(path: str, prims: Iterable[str] | None) -> bool:
    if prims is None:
        return True
    for p in prims:
        p = p.rstrip("/") or "/"
        if path == p or path.startswith(p + "/") or p == "/":
            return True
    return False


@quieted(file_arg=0)
def read_usd(path: str | os.PathLike[str], prims: Iterable[str] | None = None, *, per_key: bool = False) -> Clip:
    r"""The spline-valued (and time-sampled scalar) attributes of a USD file as one clip.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.usda``, ``.usdc`` or ``.usd`` file.
    prims : iterable of str, optional
        Prim paths to read (default all).
    per_key : bool, optional
        Make every curve Key object by Key object (:func:`spline_to_curve`, the reference path,
        for tests); by default every spline's knots (and every time-sampled attribute's samples)
        are read field by field into the columns of one key table, checked at once, with no
        Key objects (:class:`motioncurves.columns.KeyTable`).

    Returns
    -------
    Clip
        One channel per attribute, named ``PRIM_PATH.ATTRIBUTE``, in time codes (frames) at the
        stage's time codes per second.

    Raises
    ------
    FormatError
        For a file USD cannot open, or a spline motioncurves cannot represent (naming the attribute).
    ImportError
        When ``usd-core`` (the ``[usd]`` extra) is not installed.

    Notes
    -----
    Ts knots become keys with their tangents as handles (width and slope), the curve types,
    extrapolation, loops and dual values (pre-values) kept; the seam rule is Ts's (``start``).
    Reading uses ``pxr``; the values motioncurves evaluates agree with ``pxr.Ts``.

    References
    ----------
    .. [1] OpenUSD, "Ts: Splines" (knots, tangents, extrapolation, loops),
       https://openusd.org/release/api/ts_page_front.html
    .. [2] OpenUSD, ``UsdAttribute::SetSpline`` / ``GetSpline``,
       https://openusd.org/release/api/class_usd_attribute.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.usd import read_usd, write_usd
    >>> _ = write_usd(mc.Clip({"/Ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])}), "ball.usda")
    >>> read_usd("ball.usda").names
    ('/Ball.tz',)
    """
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
    found = set()
    notes: list[Note] = []  # what is not read (the time samples of other types), as the read finds it
    # the attributes read, in file order: (channel, spline, type name) or (channel, None, attribute)
    entries: list[tuple[str, Any, Any]] = []
    for prim in stage.TraverseAll():
        ppath = str(prim.GetPath())
        if prim_list is not None and not _under(ppath, prim_list):
            continue
        found.add(ppath)
        for attr in prim.GetAttributes():
            if has_splines and attr.HasSpline():
                entries.append((f"{ppath}.{attr.GetName()}", attr.GetSpline(), str(attr.GetTypeName())))
                continue
            ty = str(attr.GetTypeName())
            if attr.GetNumTimeSamples() == 0:
                continue
            if ty in _SCALAR_TYPES:
                entries.append((f"{ppath}.{attr.GetName()}", None, attr))
            else:  # time samples of a type motioncurves does not read (xformOp:translate, orient ...)
                notes.append(_samples_note(file, f"{ppath}.{attr.GetName()}", ty))
    # every spline's knots read at once; then each attribute in file order (the first refusal in
    # the file is the one raised, as knot by knot), and one key table of every plain channel
    bulk = None if per_key else _Knots([sp for _, sp, _ in entries if sp is not None])
    channels: dict[str, Any] = {}
    table_names: list[str] = []
    table_types: list[str] = []
    sample_names: list[str] = []
    samples: list[dict[str, Any]] = []
    c = 0
    for name, spline, x in entries:
        ctx = {"file": file, "channel": name}
        if spline is None:
            got = _time_samples_curve(x, held, ctx) if per_key else _samples_columns(x, held, ctx)
            if isinstance(got, dict):
                sample_names.append(name)
                samples.append(got)
                channels[name] = None  # (its place in the channel order)
            elif got is not None:
                channels[name] = got
            else:
                notes.append(_samples_note(file, name, str(x.GetTypeName())))
        elif bulk is None:
            curve = spline_to_curve(spline, file=file, channel=name)
            m = dict(curve.meta or {})
            m["usd"] = {**m.get("usd", {}), "type": x}
            channels[name] = curve.replace(meta=m)
        else:
            channels[name] = bulk.channel(c, name, x, file)
            if channels[name] is None:
                table_names.append(name)
                table_types.append(x)
            c += 1
    if prim_list is not None:
        missing = [q for q in prim_list if not any(_under(f, [q]) for f in found)]
        if missing:
            raise FormatError(f"no prim {missing[0]!r} in the stage", file=file)
    if table_names or samples:
        assert bulk is not None
        names = table_names + sample_names
        channels.update(zip(names, bulk.curves(table_types, names, file, samples), strict=True))
    meta = {"usd": {"timeCodesPerSecond": fps, "framesPerSecond": float(stage.GetFramesPerSecond())}}
    clip = Clip(channels, fps=fps, time_unit="frame", meta=meta)
    record(notes)
    return clip


def _samples_note(file: str, channel: str, type_name: str) -> Note:
    """The note (``usd.samples-not-read``) of an attribute whose time samples are not read."""
    why = "" if type_name in _SCALAR_TYPES else \
        f": motioncurves reads spline-valued attributes and time-sampled {', '.join(_SCALAR_TYPES)} ones"
    return Note("usd.samples-not-read", f"time samples of type {type_name} not read{why}", file=file, channel=channel)


# -------------------------------------------------------------------------------------------------
# Writing
# -------------------------------------------------------------------------------------------------


def _scaled(p: Prepared, scale: float) -> Prepared:
    """Times multiplied by ``scale`` (seconds -> frames); slopes divided by it."""
    if scale == 1.0:
        return p
    keys = [k.replace(t=k.t * scale, in_handle=(k.in_handle[0] * scale, k.in_handle[1]) if k.in_handle else None,
                      out_handle=(k.out_handle[0] * scale, k.out_handle[1]) if k.out_handle else None)
            for k in p.keys]

    def ex(e: Extrapolation) -> Extrapolation:
        return Extrapolation("linear", slope=e.slope / scale) if e.slope is not None else e

    return Prepared(keys, p.weighted, ex(p.pre), ex(p.post), p.notes, p.max_error, p.fitted)


def _step_next_to_held(keys: list[Key], notes: list[str]) -> list[Key]:
    """``step_next`` segments as held segments from a dual-valued knot: the knot takes the value
    the segment holds (the next key's own) and is approached with its old left limit; USD takes
    the held value at the key instant itself (noted)."""
    if not any(k.interp == "step_next" for k in keys):
        return keys
    out = list(keys)
    for i in range(len(keys) - 1):
        if keys[i].interp == "step_next":
            held = keys[i + 1].v
            arrive = left_limit(keys, i) if i > 0 else keys[i].value_in
            out[i] = keys[i].replace(v=held, v_in=arrive if arrive != held else None, interp="constant")
    if out[-1].interp == "step_next":  # the last key's own interpolation starts no segment
        out[-1] = out[-1].replace(interp="constant")
    if any(k.interp == "step_next" for k in keys[:-1]):
        notes.append("step_next segments written as held segments from a dual-valued knot (USD takes the next "
                     "value at the key instant itself)")
    return out


def curve_to_spline(p: Prepared, *, meta: Mapping[str, Any] | None = None, type_name: str = "double") -> Any:
    """A Ts spline holding prepared keys (Ts anti-regression off: the handles are already safe)."""
    _tf.import_pxr()
    from pxr import Ts

    usd = dict((meta or {}).get("usd", {})) if meta else {}
    s = Ts.Spline(type_name)
    s.SetCurveType(Ts.CurveTypeBezier if p.weighted else Ts.CurveTypeHermite)
    keys = p.keys
    loop = usd.get("inner_loop")
    if loop is not None:
        hidden = usd.get("_hidden_ends") or (None, None)
        if any(k is not None for k in hidden) and not p.pre.cyclic and not p.post.cyclic:
            # the baked keys carry them as held knots a float step beyond the ends
            # (_hidden_end_knots, under the same condition): not the loop's
            keys = keys[int(hidden[0] is not None):len(keys) - int(hidden[1] is not None)]
        proto_keys = _inner_loop_source(keys, loop, ends_free=any(k is not None for k in hidden))
        if proto_keys is not None:
            first, last = hidden
            p.notes[:] = [n for n in p.notes if n != HIDDEN_ENDS_NOTE]  # (written as the loop after all)
            proto_keys = ([first] if first is not None else []) + proto_keys + ([last] if last is not None else [])
        if proto_keys is None:
            loop = None
            p.notes.append("the keys are no longer the expansion of the USD inner loop: written as explicit knots")
        else:
            keys = proto_keys
    interp = {"constant": Ts.InterpHeld, "linear": Ts.InterpLinear, "bezier": Ts.InterpCurve}
    with Ts.AntiRegressionAuthoringSelector(Ts.AntiRegressionNone):
        for k in keys:
            kn = Ts.Knot(type_name)
            kn.SetTime(k.t)
            kn.SetValue(k.v)
            if k.v_in is not None:
                kn.SetPreValue(k.v_in)
            kn.SetNextInterpolation(interp[k.interp])
            hin = k.in_handle or (0.0, 0.0)
            hout = k.out_handle or (0.0, 0.0)
            kmeta = dict((k.meta or {}).get("usd", {})) if k.meta else {}
            w_in, w_out = -hin[0], hout[0]
            kn.SetPreTanWidth(w_in)
            kn.SetPreTanSlope(hin[1] / hin[0] if w_in > 0 else float(kmeta.get("pre_slope", 0.0)))
            kn.SetPostTanWidth(w_out)
            kn.SetPostTanSlope(hout[1] / hout[0] if w_out > 0 else float(kmeta.get("post_slope", 0.0)))
            if (w_in == 0 and hin[1] != 0) or (w_out == 0 and hout[1] != 0):
                raise FormatError("a vertical handle (no time extent, a value offset) has no USD equivalent",
                                  key=keys.index(k), field="in" if w_in == 0 and hin[1] != 0 else "out")
            s.SetKnot(kn)
        if loop is not None:
            lp = Ts.LoopParams()
            lp.protoStart, lp.protoEnd = loop["proto_start"], loop["proto_end"]
            lp.numPreLoops, lp.numPostLoops = loop["num_pre_loops"], loop["num_post_loops"]
            lp.valueOffset = loop["value_offset"]
            _quiet(s.SetInnerLoopParams, lp)
        for side, e, setter in (("pre", p.pre, s.SetPreExtrapolation), ("post", p.post, s.SetPostExtrapolation)):
            setter(_ts_extrap(Ts, s, e, side, usd))
    _restore_algorithms(Ts, s, keys)
    return s


def _inner_loop_source(keys: list[Key], loop: Mapping[str, Any], ends_free: bool = False) -> list[Key] | None:
    """The keys to author with the inner loop ``loop`` (prototype plus keys outside the looped
    interval), or None when ``keys`` are not its expansion. ``ends_free``: the first and last
    keys' values may differ (set to carry cycle offsets the hidden end knots give: Ts takes those
    from the knots themselves once they are written)."""
    ps, pe = float(loop["proto_start"]), float(loop["proto_end"])
    period = pe - ps
    lo, hi = ps - loop["num_pre_loops"] * period, pe + loop["num_post_loops"] * period
    src = [k for k in keys if k.t < lo or ps <= k.t < pe or k.t > hi]
    try:
        again = expand_inner_loop(src, loop)
    except FormatError:
        return None
    if len(again) != len(keys):
        return None
    for i, (a, b) in enumerate(zip(again, keys, strict=True)):
        free = ends_free and i in (0, len(keys) - 1)
        same_v = free or math.isclose(a.v, b.v, rel_tol=1e-12, abs_tol=1e-12)
        if not (math.isclose(a.t, b.t, abs_tol=1e-9) and same_v):
            return None
    return src


def _ts_extrap(Ts: Any, s: Any, e: Extrapolation, side: str, usd: Mapping[str, Any]) -> Any:
    if e.mode == "constant":
        return Ts.Extrapolation(Ts.ExtrapHeld)
    if e.mode == "linear":
        slope = float(e.slope or 0.0)
        if usd.get(f"{side}_extrapolation") == "linear":
            # Ts's own linear rule: keep it when it gives this slope
            lin = Ts.Extrapolation(Ts.ExtrapLinear)
            (s.SetPreExtrapolation if side == "pre" else s.SetPostExtrapolation)(lin)
            knots = list(s.GetKnots().values())
            t = knots[0].GetTime() - 1.0 if side == "pre" else knots[-1].GetTime() + 1.0
            if math.isclose(float(s.EvalDerivative(t)), slope, rel_tol=1e-12, abs_tol=1e-12):
                return lin
        ex = Ts.Extrapolation(Ts.ExtrapSloped)
        ex.slope = slope
        return ex
    mode = {"cycle": Ts.ExtrapLoopReset, "cycle_offset": Ts.ExtrapLoopRepeat, "oscillate": Ts.ExtrapLoopOscillate}
    return Ts.Extrapolation(mode[e.mode])


def _restore_algorithms(Ts: Any, s: Any, keys: list[Key]) -> None:
    """Put back Ts's autoEase on keys imported with it, where Ts then computes the same tangents."""
    wanted = [(k.t, (k.meta or {}).get("usd", {})) for k in keys if k.meta and "usd" in k.meta]
    if not any(m.get("pre_algorithm") == "autoEase" or m.get("post_algorithm") == "autoEase" for _, m in wanted):
        return
    for t, m in wanted:
        kn = s.GetKnot(t)
        if kn is None:
            continue
        trial = Ts.Knot(kn)
        if m.get("pre_algorithm") == "autoEase":
            trial.SetPreTanAlgorithm(Ts.TangentAlgorithmAutoEase)
        if m.get("post_algorithm") == "autoEase":
            trial.SetPostTanAlgorithm(Ts.TangentAlgorithmAutoEase)
        before = (kn.GetPreTanSlope(), kn.GetPreTanWidth(), kn.GetPostTanSlope(), kn.GetPostTanWidth())
        with Ts.AntiRegressionAuthoringSelector(Ts.AntiRegressionNone):
            s.SetKnot(trial)
        after_kn = s.GetKnot(t)
        after = (after_kn.GetPreTanSlope(), after_kn.GetPreTanWidth(), after_kn.GetPostTanSlope(),
                 after_kn.GetPostTanWidth())
        if not all(math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) for a, b in zip(before, after, strict=True)):
            with Ts.AntiRegressionAuthoringSelector(Ts.AntiRegressionNone):
                s.SetKnot(kn)


def usd_name(name: str) -> tuple[str, str]:
    """The USD prim path and attribute a channel named ``name`` is written to.

    Parameters
    ----------
    name : str
        The channel's name: ``PRIM_PATH.ATTRIBUTE`` for USD's own channels, or any other name
        (``node2.translation.x`` from glTF, ``pCube1.Lcl Translation.x`` from FBX, ``CURVE1``).

    Returns
    -------
    (str, str)
        The prim path (absolute) and the attribute name.

    Notes
    -----
    The prim path is everything before the first ``.`` after the last ``/``; the attribute is the
    rest, its ``.`` separators becoming USD's namespace separator ``:``. Every prim name and
    every namespace component is made an identifier with ``Tf.MakeValidIdentifier`` (invalid
    characters become ``_``; a leading digit gets a ``_`` before it, so ``weights.0`` and
    ``weights.1`` stay apart). A name without ``.``
    is a prim of that name with the attribute ``value``. A valid ``PRIM_PATH.ATTRIBUTE`` maps to
    itself, so USD's own channels round-trip unchanged; collisions between channels are
    resolved by :func:`write_usd` with a numbered suffix.

    Examples
    --------
    >>> from motioncurves.io.usd import usd_name
    >>> usd_name("/World/Cube.xformOp:translateX")
    ('/World/Cube', 'xformOp:translateX')
    >>> usd_name("node2.translation.x")
    ('/node2', 'translation:x')
    >>> usd_name("pCube1.Lcl Translation.x")
    ('/pCube1', 'Lcl_Translation:x')
    """
    _tf.import_pxr()
    from pxr import Tf  # type: ignore[import-untyped]

    def ident(x: str) -> str:
        return str(Tf.MakeValidIdentifier("_" + x if x[0].isdigit() else x))

    head, slash, tail = name.rpartition("/")
    prim_tail, dot, attr = tail.partition(".")
    parts = [x for x in (head + slash + prim_tail).split("/") if x]
    prim = "/" + "/".join(ident(x) for x in parts) if parts else "/channels"
    comps = [x for x in attr.split(":") for x in x.split(".") if x] if dot else []
    attr_name = ":".join(ident(x) for x in comps) if comps else "value"
    return prim, attr_name


#: rounds of writing, measuring and refining before a channel's figure is reported as it is
MAX_ROUNDS = 6


@dataclass
class _Plan:
    """How one channel is being written: its share of the tolerance for fitting, and whether an
    inner loop is authored as a loop (else as the knots it bakes to)."""

    name: str
    channel: Any
    prim: str
    attr: str
    type_name: str
    fit_share: float = 0.5
    loop: bool = True
    prepared: Prepared | None = None
    looped: bool = False
    history: list[str] = field(default_factory=list)
    fit_error: float = math.inf  # the error between instants the last fit left


def _author(plan: _Plan, scale: float, tolerance: float | None) -> Any:
    ch = plan.channel
    try:
        prepared = _scaled(prepare(ch, plan.name, tolerance=tolerance, target="USD", seam="start",
                                   fit_share=plan.fit_share), scale)
        held = _step_next_to_held(prepared.keys, prepared.notes)
        if held is not prepared.keys and len(held) > 1:
            # a step_next first key now holds the next key's value: Ts's cycle offset (last - first
            # value) moves with it, so the end keys are set again to carry the channel's offsets
            pw = ch.piecewise
            held = keep_cycle_offsets(held, prepared.pre, prepared.post,
                                      float(pw.cycle_delta if pw.pre_cycle_delta is None else pw.pre_cycle_delta),
                                      float(pw.cycle_delta))
        prepared.keys = held
        meta = getattr(ch, "meta", None)
        if isinstance(ch, Curve) and ch.inner_loop is not None and plan.loop:
            usd_meta = dict((meta or {}).get("usd", {}))
            usd_meta["inner_loop"] = ch.inner_loop.to_dict()
            first, last = hidden_end_keys(ch.keys, ch.inner_loop)
            if first is not None or last is not None:
                # the authored end keys the loop hides: Ts extrapolates from them, so they are
                # written too (with their own handles); the sides' slopes are the channel's
                rk = ch.resolved_keys()
                usd_meta["_hidden_ends"] = (rk[0] if first is not None else None,
                                            rk[-1] if last is not None else None)
                pw = ch.piecewise
                for side, rule in (("pre", pw.pre), ("post", pw.post)):
                    e = getattr(prepared, side)
                    if e.mode == "linear":
                        setattr(prepared, side, replace(e, slope=float(rule.slope)))
            meta = {**(meta or {}), "usd": usd_meta}
        elif meta and "inner_loop" in (meta.get("usd") or {}):
            meta = {**meta, "usd": {k: v for k, v in meta["usd"].items() if k != "inner_loop"}}
        spline = curve_to_spline(prepared, meta=meta, type_name=plan.type_name)
    except FormatError as e:
        raise e.within(channel=plan.name) from None
    plan.prepared = prepared
    plan.looped = bool(_quiet(spline.HasInnerLoops))
    return spline


def _ts_spline(stage: Any, prim: str, attr: str) -> Any:
    p = stage.GetPrimAtPath(prim)
    a = p.GetAttribute(attr) if p else None
    return a.GetSpline() if a and a.HasSpline() else None


@quieted(file_arg=1)
def write_usd(clip: Clip, path: str | os.PathLike[str], *, tolerance: float | None = None,
              type_name: str = "double", max_angle: float | None = None) -> dict[str, dict[str, Any]]:
    r"""Write a clip as spline-valued USD attributes, atomically; report what Ts evaluates.

    Parameters
    ----------
    clip : Clip
        The clip; channels named ``PRIM_PATH.ATTRIBUTE``.
    path : str or os.PathLike
        The file to write.
    tolerance : float, optional
        Relative to each channel's value range (default 1e-6), where segments must be fitted.
    type_name : str, default "double"
        The attributes' value type.
    max_angle : float, optional
        Rotation (quaternion) channels: the largest rotation error of their Euler angles, in
        degrees (default :data:`motioncurves.euler.DEFAULT_MAX_ANGLE`; when given, a rotation
        measured over it is refused).

    Returns
    -------
    dict
        Per channel: ``keys`` written, ``max_error`` measured on the file read back on the grid of
        :func:`motioncurves.measure.dense_times`, ``at`` (its time), ``readers`` (the error as
        ``motioncurves`` and as ``pxr.Ts`` read it), ``fitted`` (whether segments had to be
        fitted) and ``notes`` (what changed).

    Raises
    ------
    FormatError
        For what the format cannot hold (``<format> cannot hold ...``) or a file that cannot be
        written; an existing file is then left as it was.
    ImportError
        When ``usd-core`` (the ``[usd]`` extra) is not installed.

    Notes
    -----
    Each channel's ``max_error`` is measured on the file written: read back both with
    :func:`read_usd` and with ``pxr.Ts`` itself, on the dense grid (:mod:`motioncurves.measure`)
    against the channel under USD's seam rule (``start``). A channel over its tolerance (relative
    to its range, default 1e-6) is written again: fitted segments with a smaller share of the
    tolerance, an inner loop Ts evaluates otherwise (an in-handle longer than the segment that
    reuses it, a slope ``.usda`` does not keep after a held segment, a pre-loop hiding the first
    knot) as the knots it bakes to. What no knot can hold (a value at a single instant) is
    reported, with a note saying where.

    A rotation (quaternion) channel ``NODE.rotation`` is written as the three spline attributes
    ``xformOp:rotateX``, ``xformOp:rotateY``, ``xformOp:rotateZ`` of the prim (degrees, composed as
    ``rotateXYZ``: X acts first), continuous Euler angles keyed at its keys plus what the tolerance
    needs (:func:`motioncurves.io.rotations.write_as_euler`); its ``max_error`` is the rotation
    angle (radians) read back with :func:`read_usd` and with ``pxr.Ts``.

    References
    ----------
    .. [1] OpenUSD, "Ts: Splines" (knots, tangents, extrapolation, loops),
       https://openusd.org/release/api/ts_page_front.html
    .. [2] OpenUSD, ``UsdAttribute::SetSpline`` / ``GetSpline``,
       https://openusd.org/release/api/class_usd_attribute.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.usd import write_usd
    >>> report = write_usd(mc.Clip({"/Ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])}), "ball.usda")
    >>> report["/Ball.tz"]["readers"]["pxr.Ts"] < 1e-12
    True
    """
    from .readback import Evaluator, in_frames, in_windows, read_back, regressed, report_entry, with_seam

    file = str(path)
    Usd, Sdf, Ts = _pxr(file)
    if any(isinstance(ch, QuaternionCurve) for ch in clip.channels.values()):
        from .readback import note_scene_not_kept
        from .rotations import write_as_euler

        return note_scene_not_kept(write_as_euler(clip, file, fmt="usd", write=write_usd, max_angle=max_angle,
                                                  tolerance=tolerance, type_name=type_name), clip, "USD")
    suffix = Path(file).suffix.lower()
    if suffix not in (".usda", ".usdc", ".usd"):
        raise FormatError(f"a USD file ends in .usda, .usdc or .usd, not {suffix!r}", file=file)
    scale = 1.0 if clip.time_unit == "frame" else clip.fps
    stage = Usd.Stage.CreateInMemory()
    stage.SetTimeCodesPerSecond(clip.fps)
    stage.SetFramesPerSecond(clip.fps)
    plans: list[_Plan] = []
    taken: set[str] = set()
    renamed: dict[str, str] = {}
    for name, ch in clip.channels.items():
        prim_path, attr_name = usd_name(name)
        base, n = attr_name, 1
        while f"{prim_path}.{attr_name}" in taken:  # collision: a numbered suffix, in channel order
            n += 1
            attr_name = f"{base}_{n}"
        written_name = f"{prim_path}.{attr_name}"
        if not Sdf.Path.IsValidPathString(prim_path) or not Sdf.Path.IsValidNamespacedIdentifier(attr_name):
            raise FormatError(f"{prim_path!r}.{attr_name!r} is not a valid USD prim path and attribute name",
                              file=file, channel=name)
        taken.add(written_name)
        if written_name != name:
            renamed[name] = written_name
        meta_type = ((getattr(ch, "meta", None) or {}).get("usd", {}) or {}).get("type")
        plans.append(_Plan(name, ch, prim_path, attr_name, meta_type if meta_type in _SCALAR_TYPES else type_name))
    attrs: dict[str, Any] = {}
    todo = list(plans)
    report: dict[str, dict[str, Any]] = {}
    tmp: str | None = None
    try:
        for rnd in range(MAX_ROUNDS):
            for plan in todo:
                try:
                    spline = _author(plan, scale, tolerance)
                except FormatError as e:
                    raise e.within(file=file, channel=plan.name) from None
                if plan.name not in attrs:
                    prim = stage.GetPrimAtPath(plan.prim) or stage.DefinePrim(plan.prim)
                    attrs[plan.name] = prim.CreateAttribute(plan.attr,
                                                            getattr(Sdf.ValueTypeNames, plan.type_name.capitalize()))
                if not attrs[plan.name].SetSpline(spline):
                    raise FormatError("USD refused the spline", file=file, channel=plan.name)
            lo = min(p.prepared.keys[0].t for p in plans if p.prepared)
            hi = max(p.prepared.keys[-1].t for p in plans if p.prepared)
            stage.SetStartTimeCode(lo)
            stage.SetEndTimeCode(hi)
            if tmp is not None:
                _unlink(tmp)
            tmp = _export_temporary(stage, file, suffix)
            back = read_usd(tmp)
            written = Usd.Stage.Open(tmp)
            again: list[_Plan] = []
            for plan in todo:
                p = plan.prepared
                assert p is not None
                ref = with_seam(in_frames(plan.channel, scale), "start")
                ours = back.channels[f"{plan.prim}.{plan.attr}"]
                spline = _ts_spline(written, plan.prim, plan.attr)
                readers = {"motioncurves": ours, "pxr.Ts": Evaluator(spline.Eval, ours)}
                m = read_back(ref, readers, times=np.array([k.t for k in p.keys]), tol=p.tolerance)
                ok = ~m.failed
                tol = p.tolerance
                worst = m.where(ok)
                shortened = regressed(ref, ours)  # pairs at Ts's regression limit, shortened as Ts does
                limit = in_windows(ref, m.grid, shortened) & (m.errors > tol)
                between = m.where(ok & ~m.excluded & ~limit)
                tol = p.tolerance
                last = rnd + 1 == MAX_ROUNDS
                if worst.value > tol and plan.looped and not last:
                    plan.loop = False
                    plan.history.append(f"the inner loop written as the knots it bakes to: as a loop, Ts evaluates "
                                        f"the written file {worst.value:.3g} away (at t={worst.at:g})")
                    again.append(plan)
                    continue
                # a tighter fit helps only where the error lies between the instants, and only
                # while it keeps helping (what no fit can change is reported as it is)
                if (between.value > tol and p.fitted and plan.fit_share > 1e-5 and not last
                        and between.value < 0.5 * plan.fit_error):
                    plan.fit_error = between.value
                    plan.fit_share /= 16.0
                    again.append(plan)
                    continue
                each = {name: m.where(ok, name).value for name in readers}
                notes = list(p.notes) + plan.history
                extra: dict[str, Any] = {}
                failed = readers["pxr.Ts"].failure
                if failed is not None:
                    times = sorted(set(readers["pxr.Ts"].failures))
                    extra["unevaluable"] = {"pxr.Ts": times}
                    notes.append(f"pxr.Ts cannot evaluate the written spline at {len(times)} instant"
                                 f"{'s' if len(times) > 1 else ''} (first t={failed[0]:.17g}: {_ts_message(failed[1])}"
                                 f"){_hop_note(times, p.keys)}; max_error is measured at every other time "
                                 "(the instants are listed in 'unevaluable')")
                if worst.value > tol and between.value <= tol:
                    ts_only = (" (Ts's float64 loop hop gives some exact repetition boundaries to the other "
                               "repetition)") if each["motioncurves"] <= tol else ""
                    notes.append(f"error {worst.value:.3g} at t={worst.at:g}, only at single instants: USD's knots "
                                 "take the value after a jump at its own time, a value held for an instant alone has "
                                 "no knot, and where the curve is vertical its value is defined only to rounding"
                                 f"{ts_only} (between those instants: {between.value:.3g})")
                    if limit.any():
                        notes.append(_limit_note("Ts", shortened, m.where(limit).value))
                elif worst.value > tol and m.where(ok & ~m.excluded, "motioncurves").value <= tol:
                    ts_between = m.where(ok & ~m.excluded, "pxr.Ts").value
                    notes.append(f"Ts's own evaluation is approximate here (its Bezier root finder, near a vertical "
                                 f"x(u)): Ts reads the written knots {ts_between:.3g} away from the exact curve, "
                                 f"which motioncurves' reader gives within {each['motioncurves']:.3g}")
                elif worst.value > tol:
                    notes.append(f"error {worst.value:.3g} at t={worst.at:g} is over the tolerance {tol:.3g}")
                report[plan.name] = report_entry(worst, each, keys=len(p.keys), fitted=p.fitted, notes=notes,
                                                 **extra)
                if plan.name in renamed:  # write_any's note_renames says so in the notes
                    report[plan.name]["name_in_file"] = renamed[plan.name]
            del written
            todo = again
            if not todo:
                break
        assert tmp is not None
        from ..format import settle_temporary

        settle_temporary(tmp, file)
        os.replace(tmp, file)
        tmp = None
    except OSError as e:
        raise FormatError(f"cannot write: {e.strerror or e}", file=file) from None
    finally:
        if tmp is not None:
            _unlink(tmp)
    from .readback import note_scene_not_kept

    return note_scene_not_kept({name: report[name] for name in clip.channels}, clip, "USD")


def _limit_note(reader: str, segments: list[tuple[float, float]], err: float) -> str:
    """The note on segments whose handle pair sits at the limit of monotone time."""
    where = ", ".join(f"[{a:g}, {b:g}]" for a, b in segments[:4]) + (", ..." if len(segments) > 4 else "")
    return (f"and near the vertical tangent inside segment{'s' if len(segments) > 1 else ''} {where} (handles at the "
            f"limit of monotone time, which {reader}'s anti-regression shortens) the curve moves by up to {err:.3g}")


def _ts_message(msg: str) -> str:
    """Ts's error text without its build paths and internal namespaces."""
    import re

    msg = re.sub(r"pxrInternal_[A-Za-z0-9_]*::", "", msg)
    msg = re.sub(r" at line \d+ in file \S+", "", msg)
    return msg.strip()


def _hop_note(times: list[float], keys: list[Key]) -> str:
    """Where Ts fails, when those are exact repetition boundaries: its float64 loop hop."""
    t0, tn = keys[0].t, keys[-1].t
    period = tn - t0
    if period <= 0:
        return ""
    q = (np.asarray(times) - t0) / period
    if np.all(np.abs(q - np.round(q)) <= 1e-12 * np.maximum(1.0, np.abs(q))):
        return (", all exact repetition boundaries: Ts's float64 hop by whole periods lands one step outside the "
                "knots there and then fails its own check")
    return ""


def _unlink(path: str) -> None:
    try:
        os.unlink(path)
    except FileNotFoundError:
        pass


def _export_temporary(stage: Any, file: str, suffix: str) -> str:
    """The stage exported to a new temporary file beside ``file`` (same format); its path."""
    from ..format import temporary_for

    target = Path(file)
    fd, tmp = temporary_for(target, suffix if suffix != ".usd" else ".usdc")
    os.close(fd)
    try:
        if suffix == ".usda":
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(stage.GetRootLayer().ExportToString())
                f.flush()
                os.fsync(f.fileno())
        else:
            if not stage.GetRootLayer().Export(tmp):
                raise FormatError("USD could not export the layer", file=file)
            with open(tmp, "rb") as f:
                os.fsync(f.fileno())
    except BaseException:
        _unlink(tmp)
        raise
    return tmp

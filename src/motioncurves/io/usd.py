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
  the authored knots as keys; motioncurves evaluates it exactly by writing it out as keys (what
  Ts's ``GetKnotsWithInnerLoopsBaked`` gives), and writing restores the loop;
* value blocks (``InterpValueBlock``, ``ExtrapValueBlock``, blocked time samples) have no
  equivalent (a motion curve has a value everywhere): refused with a FormatError naming the file,
  channel and key.

Ts's ``Eval`` before a first knot hidden by an inner pre-loop holds the hidden knot's value; the baked
knots (and motioncurves) hold the first baked knot's.

Writing: each channel ``PRIM.ATTR`` becomes a double-valued spline attribute on prim ``PRIM``
(typeless ``def``; a name without a leading ``/`` gets one). Keys are written with their resolved
handles after the channel's anti-regression rule (so Ts evaluates exactly what motioncurves
evaluates; authoring happens with Ts anti-regression off). Frame-time clips are written with
``timeCodesPerSecond = framesPerSecond = fps``; second-time clips are converted to frames. What
USD cannot hold is converted and reported by the returned dict (channel -> ``{"keys",
"max_error", "fitted", "notes"}``): easing segments and B-splines of degree > 3 are fitted within
``tolerance`` (relative to the channel's value range, default 1e-6) with the measured error;
``step_next`` segments become held segments ending in a dual-valued knot (identical except at the
key instant itself, where USD takes the next value); counted cycles are written out as knots
(exact); rotation channels, and a counted side next to a side that cycles forever, are refused.
The file is written atomically (a temporary file in the same folder, then renamed).
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..bspline import BSplineCurve
from ..clip import Clip
from ..curve import Curve, anti_regression, end_slopes, rescale_handle
from ..errors import FormatError
from ..extrapolation import EXTEND, Extrapolation, seam_note
from ..format import require_file
from ..keys import EASING_INTERPS, Key
from ..loops import InnerLoop, expand_inner_loop
from ..piecewise import BEZIER, POLY, EndRule, Piecewise
from ..quaternion import QuaternionCurve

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
    """A channel ready for export: free keys, extrapolation with explicit slopes, and a report."""

    keys: list[Key]
    weighted: bool
    pre: Extrapolation
    post: Extrapolation
    notes: list[str] = field(default_factory=list)
    max_error: float = 0.0
    fitted: bool = False

    def report(self) -> dict[str, Any]:
        return {"keys": len(self.keys), "max_error": self.max_error, "fitted": self.fitted, "notes": list(self.notes)}


def _segment_fn(pw: Piecewise, s: int) -> Piecewise:
    """Segment ``s`` of ``pw`` alone, continued beyond its ends (gives exact one-sided limits)."""
    return Piecewise(pw.breaks[s:s + 2], pw.kinds[s:s + 1], pw.coef[s:s + 1], EndRule(mode=EXTEND),
                     EndRule(mode=EXTEND))


def _hermite(t: np.ndarray, a: float, b: float, va: float, vb: float, ma: float, mb: float) -> np.ndarray:
    h = b - a
    u = (t - a) / h
    h00 = 2 * u**3 - 3 * u**2 + 1
    h10 = u**3 - 2 * u**2 + u
    h01 = -2 * u**3 + 3 * u**2
    h11 = u**3 - u**2
    return h00 * va + h10 * h * ma + h01 * vb + h11 * h * mb


def fit_segment(fn: Piecewise, a: float, b: float, tol: float, depth: int = 18) -> tuple[list[float], float]:
    """Times splitting [a, b] into cubic Hermite pieces that match ``fn`` within ``tol``, and the
    largest error measured (32 interior points per piece)."""
    out: list[float] = [a]
    worst = 0.0

    def rec(lo: float, hi: float, d: int) -> None:
        nonlocal worst
        v = np.asarray(fn(np.array([lo, hi])), float)
        m = np.asarray(fn(np.array([lo, hi]), 1), float)
        ts = np.linspace(lo, hi, 34)[1:-1]
        err = float(np.max(np.abs(np.asarray(fn(ts), float) - _hermite(ts, lo, hi, v[0], v[1], m[0], m[1]))))
        if err <= tol or d == 0 or (hi - lo) <= 1e-9 * max(1.0, abs(hi)):
            worst = max(worst, err)
            out.append(hi)
            return
        mid = 0.5 * (lo + hi)
        rec(lo, mid, d - 1)
        rec(mid, hi, d - 1)

    rec(a, b, depth)
    return out, worst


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
        fn = _segment_fn(pw, s)
        row = pw.coef[s]
        deg = int(np.max(np.nonzero(row)[0])) if kind == POLY and np.any(row) else 0
        kv = None if pw.knot_values is None or not np.isfinite(pw.knot_values[s]) else float(pw.knot_values[s])
        start_v = float(np.asarray(fn(np.array([a])))[0])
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
            end_v = float(np.asarray(fn(np.array([e])))[0])
        elif kind == POLY and deg == 1:
            seg = [(a, start_v, "linear", (0.0, 0.0))]
            end_in = (0.0, 0.0)
            end_v = float(np.asarray(fn(np.array([e])))[0])
        else:
            if kind == POLY and deg <= 3:
                times = [a, e]
            else:
                times, err = fit_segment(fn, a, e, tol)
                worst = max(worst, err)
                fitted = True
            tv = np.asarray(fn(np.array(times)), float)
            tm = np.asarray(fn(np.array(times), 1), float)
            seg = []
            for j in range(len(times) - 1):
                h = times[j + 1] - times[j]
                seg.append((times[j], float(tv[j]), "bezier", _third(h, float(tm[j]), "out")))
            h = times[-1] - times[-2]
            end_in = _third(h, float(tm[-1]), "in")
            end_v = float(tv[-1])
            # inner keys' in handles
            for j in range(1, len(times) - 1):
                hp = times[j] - times[j - 1]
                seg[j] = seg[j] + (_third(hp, float(tm[j]), "in"),)  # type: ignore[assignment]
        for j, item in enumerate(seg):
            t0, v0, interp, hout = item[0], item[1], item[2], item[3]
            hin = item[4] if len(item) > 4 else (0.0, 0.0)  # type: ignore[misc]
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


def _fit_easing(c: Curve, keys: list[Key], tol: float) -> tuple[list[Key], float]:
    pw = c.piecewise
    out: list[Key] = []
    worst = 0.0
    n = len(keys)
    for i, k in enumerate(keys):
        if k.interp not in EASING_INTERPS or i == n - 1:
            out.append(k)
            continue
        fn = _segment_fn(pw, i)
        a, e = k.t, keys[i + 1].t
        times, err = fit_segment(fn, a, e, tol)
        worst = max(worst, err)
        tv = np.asarray(fn(np.array(times)), float)
        tm = np.asarray(fn(np.array(times), 1), float)
        for j in range(len(times) - 1):
            h = times[j + 1] - times[j]
            hout = _third(h, float(tm[j]), "out")
            if j == 0:
                out.append(k.replace(interp="bezier", out_handle=hout))
            else:
                hp = times[j] - times[j - 1]
                out.append(Key(times[j], float(tv[j]), interp="bezier", tangent="free",
                               in_handle=_third(hp, float(tm[j]), "in"), out_handle=hout))
        keys[i + 1] = keys[i + 1].replace(in_handle=_third(times[-1] - times[-2], float(tm[-1]), "in"))
    return out, worst


def unroll_counted(keys: list[Key], pre: Extrapolation, post: Extrapolation, pre_slope: float,
                   post_slope: float) -> tuple[list[Key], Extrapolation, Extrapolation]:
    """Counted cycles written out as keys with the engine's meaning: N repetitions, then ``beyond``
    from the ORIGINAL end key (the jump becomes a dual-valued end key)."""
    from .fbx import unroll

    t0, t1 = keys[0].t, keys[-1].t
    period = t1 - t0
    out = unroll(keys, pre if pre.count else Extrapolation(), post if post.count else Extrapolation())
    if post.count:
        target = keys[-1].v + (post_slope * post.count * period if post.beyond == "linear" else 0.0)
        last = out[-1]
        reached = last.v
        out[-1] = last.replace(v=target, v_in=reached if reached != target else None)
        post = Extrapolation("linear", slope=post_slope) if post.beyond == "linear" else Extrapolation()
    if pre.count:
        target = keys[0].value_in - (pre_slope * pre.count * period if pre.beyond == "linear" else 0.0)
        first = out[0]
        out[0] = first.replace(v_in=target if target != first.v else None)
        pre = Extrapolation("linear", slope=pre_slope) if pre.beyond == "linear" else Extrapolation()
    return out, pre, post


def _explicit_linear(e: Extrapolation, slope: float) -> Extrapolation:
    if e.mode == "linear":
        return Extrapolation("linear", slope=slope)
    if e.cyclic and e.count is not None and e.beyond == "linear":
        return e
    return e


def prepare(channel: Any, name: str, *, tolerance: float | None = None, target: str = "the target",
            seam: str | None = None) -> Prepared:
    """A channel as plain free keys (see the module docstring); FormatError where impossible.

    ``seam``: the target's own seam rule (:mod:`motioncurves.extrapolation`), noted where a
    cycling side follows another one.
    """
    if isinstance(channel, QuaternionCurve):
        raise FormatError(f"{target} has no rotation (quaternion) channels; split it into scalar channels first",
                          channel=name)
    rel = DEFAULT_TOLERANCE if tolerance is None else float(tolerance)
    notes: list[str] = []
    pw = channel.piecewise
    grid = _check_times(channel)
    ref = np.asarray(channel(grid), float)
    vrange = float(np.ptp(ref)) if len(ref) else 0.0
    tol = max(rel * vrange, 1e-12)
    fitted = False
    worst = 0.0
    if isinstance(channel, BSplineCurve):
        keys, worst, fitted = _pieces_to_keys(pw, tol)
        weighted = True
        pre_slope, post_slope = pw.pre.slope, pw.post.slope
        notes.append(f"B-spline of degree {channel.degree} written as {len(keys)} keys"
                     + (f" (fitted, max error {worst:.3g})" if fitted else " (exact)"))
        pre, post = channel.pre, channel.post
    elif isinstance(channel, Curve):
        channel = channel.expanded  # an inner loop as explicit keys (the USD writer restores it)
        keys = _resolved_keys(channel)
        weighted = channel.weighted
        hin, hout = channel.handles
        pre_slope, post_slope = end_slopes(channel, hin, hout)
        if any(k.interp in EASING_INTERPS for k in keys[:-1]):
            n0 = len(keys)
            keys, worst = _fit_easing(channel, keys, tol)
            fitted = True
            notes.append(f"easing segments fitted with {len(keys) - n0} extra keys (max error {worst:.3g})")
        if keys[-1].interp in EASING_INTERPS:
            keys[-1] = keys[-1].replace(interp="bezier")
        pre, post = channel.pre, channel.post
    else:
        raise FormatError(f"cannot export a {type(channel).__name__} channel", channel=name)
    pre = Extrapolation("linear", slope=float(pre_slope)) if pre.mode == "linear" else pre
    post = Extrapolation("linear", slope=float(post_slope)) if post.mode == "linear" else post
    if len(keys) == 1:
        pre = pre if pre.mode == "linear" else Extrapolation()
        post = post if post.mode == "linear" else Extrapolation()
    if (pre.count or post.count) and len(keys) > 1:
        if (pre.count and post.forever_cyclic) or (post.count and pre.forever_cyclic):
            raise FormatError(f"{target} has no cycle counts and this channel cycles forever on one side and a "
                              "counted number of times on the other: the repetitions cannot be written out as keys "
                              "without changing the other side's period; remove the count or make both sides counted",
                              channel=name)
        keys, pre, post = unroll_counted(keys, pre, post, float(pre_slope), float(post_slope))
        notes.append("counted cycles written out as keys")
    if seam is not None and len(keys) > 1:
        note = seam_note(channel.replace(pre=pre, post=post), seam, target)
        if note:
            notes.append(note)
    prepared = Prepared(keys, weighted, pre, post, notes, 0.0, fitted)
    prepared.max_error = _verify(channel, prepared, grid, ref)
    return prepared


def _check_times(channel: Any) -> np.ndarray:
    lo, hi = channel.piecewise.domain
    span = hi - lo if hi > lo else 1.0
    ext = [channel.pre, channel.post]
    reps = max([(e.count or 2) + 1 if e.cyclic else 1 for e in ext])
    bk = np.asarray(channel.piecewise.breaks, float)
    inner = np.concatenate([np.linspace(a, b, 12)[1:-1] for a, b in zip(bk[:-1], bk[1:], strict=True)]) \
        if len(bk) > 1 else np.array([])
    outer = np.linspace(lo - reps * span, hi + reps * span, 400)
    return np.unique(np.concatenate([inner, outer]))


def _verify(channel: Any, p: Prepared, grid: np.ndarray, ref: np.ndarray) -> float:
    c = Curve(p.keys, weighted=p.weighted, anti_regression="keep_ratio", pre=p.pre, post=p.post)
    got = np.asarray(c(grid), float)
    # exact repetition boundaries: one-sided values may legitimately differ; compare off them
    err = np.abs(got - ref)
    bk = set(np.asarray(channel.piecewise.breaks, float).tolist())
    mask = np.array([t not in bk for t in grid.tolist()])
    e = float(np.max(err[mask])) if mask.any() else 0.0
    return 0.0 if not math.isfinite(e) else e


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


def _pxr(file: str) -> Any:
    from ..errors import require

    require("pxr", "usd", "reading and writing USD")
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


def spline_to_curve(spline: Any, *, file: str | None = None, channel: str | None = None) -> Curve:
    """One Ts spline as a motioncurves curve (see the module docstring for the mapping)."""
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
        ws, ss = float(kn.GetPreTanWidth()), float(kn.GetPreTanSlope())
        wo, so = float(kn.GetPostTanWidth()), float(kn.GetPostTanSlope())
        meta: dict[str, Any] = {}
        for side, a in (("pre_algorithm", kn.GetPreTanAlgorithm()), ("post_algorithm", kn.GetPostTanAlgorithm())):
            name = _algo(Ts, a)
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


def _last_interp(Ts: Any, kn: Any) -> str:
    m = kn.GetNextInterpolation()
    return {Ts.InterpHeld: "constant", Ts.InterpLinear: "linear"}.get(m, "bezier")


def _extrap(Ts: Any, spline: Any, ex: Any, side: str, keys: list[Key], cmeta: dict[str, Any],
            ctx: dict[str, Any]) -> Extrapolation:
    mode = ex.mode
    if mode == Ts.ExtrapValueBlock:
        raise FormatError(f"{side}-extrapolation is a USD value block (no value): no motioncurves equivalent",
                          **ctx, field=side)
    if mode == Ts.ExtrapHeld:
        return Extrapolation()
    if mode == Ts.ExtrapSloped:
        return Extrapolation("linear", slope=float(ex.slope))
    if mode == Ts.ExtrapLinear:
        t = keys[0].t - 1.0 if side == "pre" else keys[-1].t + 1.0
        cmeta[f"{side}_extrapolation"] = "linear"
        return Extrapolation("linear", slope=float(spline.EvalDerivative(t)))
    name = {Ts.ExtrapLoopRepeat: "cycle_offset", Ts.ExtrapLoopReset: "cycle",
            Ts.ExtrapLoopOscillate: "oscillate"}.get(mode)
    if name is None:
        raise FormatError(f"unknown USD extrapolation mode {mode}", **ctx, field=side)
    if len(keys) < 2:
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
    return Curve(keys, meta={"usd": {"source": "timeSamples"}})


_SCALAR_TYPES = ("double", "float", "half")


def _under(path: str, prims: Iterable[str] | None) -> bool:
    if prims is None:
        return True
    for p in prims:
        p = p.rstrip("/") or "/"
        if path == p or path.startswith(p + "/") or p == "/":
            return True
    return False


def read_usd(path: str | os.PathLike[str], prims: Iterable[str] | None = None) -> Clip:
    """The spline-valued (and time-sampled scalar) attributes of a USD file as one clip."""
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
        msg = " ".join(str(e).split())[:300]
        raise FormatError(f"not a readable USD file: {msg}", file=file) from None
    if stage is None:
        raise FormatError("not a readable USD file", file=file)
    fps = float(stage.GetTimeCodesPerSecond()) or 24.0
    held = stage.GetInterpolationType() == Usd.InterpolationTypeHeld
    has_splines = hasattr(Usd.Attribute, "HasSpline")
    channels: dict[str, Curve] = {}
    found = set()
    for prim in stage.TraverseAll():
        ppath = str(prim.GetPath())
        if not _under(ppath, prim_list):
            continue
        found.add(ppath)
        for attr in prim.GetAttributes():
            name = f"{ppath}.{attr.GetName()}"
            ctx = {"file": file, "channel": name}
            if has_splines and attr.HasSpline():
                spline = attr.GetSpline()
                curve = spline_to_curve(spline, file=file, channel=name)
                m = dict(curve.meta or {})
                usd = dict(m.get("usd", {}))
                usd["type"] = str(attr.GetTypeName())
                m["usd"] = usd
                channels[name] = curve.replace(meta=m)
            elif str(attr.GetTypeName()) in _SCALAR_TYPES and attr.GetNumTimeSamples() > 0:
                c = _time_samples_curve(attr, held, ctx)
                if c is not None:
                    channels[name] = c
    if prim_list is not None:
        missing = [q for q in prim_list if not any(_under(f, [q]) for f in found)]
        if missing:
            raise FormatError(f"no prim {missing[0]!r} in the stage", file=file)
    meta = {"usd": {"timeCodesPerSecond": fps, "framesPerSecond": float(stage.GetFramesPerSecond())}}
    return Clip(channels, fps=fps, time_unit="frame", meta=meta)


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
    if not any(k.interp == "step_next" for k in keys[:-1]):
        return keys
    out = list(keys)
    for i in range(len(out) - 1):
        if out[i].interp == "step_next":
            nxt = out[i + 1]
            # held at the next value from just after t_i: the key itself takes the next value and the
            # previous segment arrives at its own value (dual valued)
            k = out[i]
            arrive = k.value_in
            out[i] = k.replace(v=nxt.value_in, v_in=arrive if arrive != nxt.value_in else None, interp="constant")
    notes.append("step_next segments written as held segments from a dual-valued knot (USD takes the next "
                 "value at the key instant itself)")
    return out


def curve_to_spline(p: Prepared, *, meta: Mapping[str, Any] | None = None, type_name: str = "double") -> Any:
    """A Ts spline holding prepared keys (Ts anti-regression off: the handles are already safe)."""
    from pxr import Ts

    usd = dict((meta or {}).get("usd", {})) if meta else {}
    s = Ts.Spline(type_name)
    s.SetCurveType(Ts.CurveTypeBezier if p.weighted else Ts.CurveTypeHermite)
    keys = p.keys
    loop = usd.get("inner_loop")
    if loop is not None:
        proto_keys = _inner_loop_source(keys, loop)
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


def _inner_loop_source(keys: list[Key], loop: Mapping[str, Any]) -> list[Key] | None:
    """The keys to author with the inner loop ``loop`` (prototype plus keys outside the looped
    interval), or None when ``keys`` are not its expansion."""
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
    for a, b in zip(again, keys, strict=True):
        if not (math.isclose(a.t, b.t, abs_tol=1e-9) and math.isclose(a.v, b.v, rel_tol=1e-12, abs_tol=1e-12)):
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


def _prim_and_attr(name: str) -> tuple[str, str]:
    prim, dot, attr = name.rpartition(".")
    if not dot or not prim or not attr:
        raise FormatError("a USD channel is named PRIM_PATH.ATTRIBUTE (e.g. /World/Cube.xformOp:translateX)",
                          channel=name)
    if not prim.startswith("/"):
        prim = "/" + prim
    return prim, attr


def write_usd(clip: Clip, path: str | os.PathLike[str], *, tolerance: float | None = None,
              type_name: str = "double") -> dict[str, dict[str, Any]]:
    """Write ``clip`` as spline-valued attributes (atomically); returns the conversion report."""
    file = str(path)
    Usd, Sdf, Ts = _pxr(file)
    suffix = Path(file).suffix.lower()
    if suffix not in (".usda", ".usdc", ".usd"):
        raise FormatError(f"a USD file ends in .usda, .usdc or .usd, not {suffix!r}", file=file)
    scale = 1.0 if clip.time_unit == "frame" else clip.fps
    stage = Usd.Stage.CreateInMemory()
    stage.SetTimeCodesPerSecond(clip.fps)
    stage.SetFramesPerSecond(clip.fps)
    report: dict[str, dict[str, Any]] = {}
    lo, hi = math.inf, -math.inf
    for name, ch in clip.channels.items():
        try:
            prim_path, attr_name = _prim_and_attr(name)
            if not Sdf.Path.IsValidPathString(prim_path) or not Sdf.Path.IsValidNamespacedIdentifier(attr_name):
                raise FormatError(f"{prim_path!r}.{attr_name!r} is not a valid USD prim path and attribute name",
                                  channel=name)
            prepared = _scaled(prepare(ch, name, tolerance=tolerance, target="USD", seam="start"), scale)
            prepared.keys = _step_next_to_held(prepared.keys, prepared.notes)
            meta_type = ((getattr(ch, "meta", None) or {}).get("usd", {}) or {}).get("type")
            tname = meta_type if meta_type in _SCALAR_TYPES else type_name
            meta = getattr(ch, "meta", None)
            if isinstance(ch, Curve) and ch.inner_loop is not None:
                usd_meta = dict((meta or {}).get("usd", {}))
                usd_meta["inner_loop"] = ch.inner_loop.to_dict()
                meta = {**(meta or {}), "usd": usd_meta}
            spline = curve_to_spline(prepared, meta=meta, type_name=tname)
        except FormatError as e:
            raise e.within(file=file, channel=name) from None
        prim = stage.GetPrimAtPath(prim_path) or stage.DefinePrim(prim_path)
        attr = prim.CreateAttribute(attr_name, getattr(Sdf.ValueTypeNames, tname.capitalize()))
        if not attr.SetSpline(spline):
            raise FormatError("USD refused the spline", file=file, channel=name)
        report[name] = prepared.report()
        lo, hi = min(lo, prepared.keys[0].t), max(hi, prepared.keys[-1].t)
    if math.isfinite(lo):
        stage.SetStartTimeCode(lo)
        stage.SetEndTimeCode(hi)
    _export_atomic(stage, file, suffix)
    return report


def _export_atomic(stage: Any, file: str, suffix: str) -> None:
    from ..format import temporary_for, write_atomic

    if suffix == ".usda":
        try:
            write_atomic(file, stage.GetRootLayer().ExportToString())
        except OSError as e:
            raise FormatError(f"cannot write: {e.strerror or e}", file=file) from None
        return
    target = Path(file)
    fd, tmp = temporary_for(target, ".usdc")
    os.close(fd)
    try:
        if not stage.GetRootLayer().Export(tmp):
            raise FormatError("USD could not export the layer", file=file)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except OSError as e:
        raise FormatError(f"cannot write: {e.strerror or e}", file=file) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)

"""Editing keyed curves and clips: every operation returns a new value (undo is keeping the old one).

* :func:`insert` and :func:`delete`: the ``motioncurves insert`` / ``delete`` verbs, on a curve,
  a B-spline or rotation channel, or a clip (keys at times in every channel, or a selection).
* :func:`insert_key`: a key at any time without changing the curve's shape. A bezier segment is
  split by de Casteljau (weighted) or at the Hermite polynomial's value and slope (unweighted);
  ``linear``, ``constant`` and ``step_next`` segments insert trivially (a weighted segment with
  overlapping handles switches a ``contain`` channel to ``keep_ratio`` anti-regression, with the
  compiled handles made explicit, where a half needs a handle longer than itself); outside the keys the
  extrapolation is continued (constant and linear sides). Easing segments cannot be split into
  keys exactly (a ``ValueError`` says so); B-spline channels get a knot (Boehm's insertion) and
  linear/constant quaternion channels a slerp/held key. Neighbouring handles that change, and any
  automatic handle elsewhere that the new key would make the modes recompute differently, become
  explicit (``aligned`` where the key was smooth, else ``free``), so nothing else moves.
* :func:`delete_keys`: remove keys; each gap is bridged by one segment whose handles (the facing
  handles of the surviving neighbours) are refitted by least squares to the old curve; returns the
  new curve and the maximum deviation.
* :func:`move_keys`, :func:`scale_keys` (a selection scaled in time about a pivot time and in
  value about a pivot value, handles with it), :func:`set_keys` (typed times or values for a
  selection), :func:`duplicate_keys`, :func:`retime` (offset, scale about a pivot, reverse, a time warp),
  :func:`snap_to_frames`, :func:`change_fps`, :func:`to_seconds` / :func:`to_frames`.
* :func:`bake`: a curve or clip sampled at every frame (or sub-frame) into linear or automatic keys.
* :func:`set_interpolation`, :func:`set_tangents`: change a selection of keys.

Selections of keys are an index, a sequence of indices, a slice, a boolean mask, or ``None`` (all).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any, Literal, TypeAlias, TypeVar, cast, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import basis
from .curve import Curve
from .extrapolation import Extrapolation
from .keys import (
    BLENDER_TANGENTS,
    CLASSIC_TANGENTS,
    EASING_INTERPS,
    GIVEN_TANGENTS,
    INTERPS,
    TANGENTS,
    Key,
)
from .piecewise import BEZIER, POLY, solve_bezier_x

if TYPE_CHECKING:
    from .bspline import BSplineCurve
    from .clip import Clip
    from .measure import Deviation
    from .quaternion import QuaternionCurve

__all__ = [
    "insert", "delete", "insert_key", "insert_keys", "delete_keys", "move_keys", "scale_keys", "set_keys",
    "duplicate_keys",
    "retime", "snap_to_frames", "change_fps", "to_seconds", "to_frames", "bake", "set_interpolation",
    "set_tangents", "select_keys", "Selection",
]

#: A selection of keys: an index, indices, a slice, a boolean mask, or ``None`` (every key).
Selection: TypeAlias = "int | Sequence[int] | slice | NDArray[np.bool_] | NDArray[np.integer[Any]] | None"
#: A channel that keys can be inserted into or retimed (the result is of the same kind).
ChannelT = TypeVar("ChannelT", Curve, "BSplineCurve", "QuaternionCurve")
#: A channel or a clip (the result is of the same kind).
EditableT = TypeVar("EditableT", Curve, "BSplineCurve", "QuaternionCurve", "Clip")

AUTOMATIC = BLENDER_TANGENTS + CLASSIC_TANGENTS + ("vector", "flat")
SMOOTH_MODES = BLENDER_TANGENTS + CLASSIC_TANGENTS + ("aligned",)


# -------------------------------------------------------------------------------------------------
# selections and small helpers
# -------------------------------------------------------------------------------------------------


def select_keys(curve: Curve, sel: Selection = None) -> np.ndarray:
    r"""The sorted unique key indices of a selection.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys (default all): an index, indices, a slice, a boolean mask, or ``None`` (all).

    Returns
    -------
    numpy.ndarray
        The indices, int64, sorted, without repeats.

    Raises
    ------
    ValueError
        For a mask of the wrong length, indices that are not integers, or an index out of range.

    Notes
    -----
    Negative indices count from the end, as Python's do; every edit takes a selection this way,
    as the editor's and the command line's selections are passed.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> edit.select_keys(c, slice(1, None)), edit.select_keys(c, np.array([True, False, True]))
    (array([1, 2]), array([0, 2]))
    """
    n = len(curve.keys)
    if sel is None:
        return np.arange(n)
    if isinstance(sel, slice):
        return np.arange(n)[sel]
    a = np.asarray(sel)
    if a.dtype == bool:
        if a.shape != (n,):
            raise ValueError(f"a boolean key mask must have {n} entries, got {a.shape}")
        return np.flatnonzero(a)
    a = np.atleast_1d(a)
    if a.size and not np.issubdtype(a.dtype, np.integer):
        if np.all(np.mod(a, 1) == 0):
            a = a.astype(np.int64)
        else:
            raise ValueError(f"key indices must be integers, got {sel!r}")
    a = a.astype(np.int64)
    bad = a[(a < -n) | (a >= n)]
    if len(bad):
        raise ValueError(f"key index {int(bad[0])} is out of range: the curve has {n} keys")
    return np.unique(np.where(a < 0, a + n, a))


def _de_casteljau(p: np.ndarray, u: float) -> tuple[np.ndarray, np.ndarray]:
    """The two halves' control points of a cubic split at parameter u."""
    a = np.asarray(p, dtype=float)
    left, right = [a[0]], [a[-1]]
    while len(a) > 1:
        a = (1 - u) * a[:-1] + u * a[1:]
        left.append(a[0])
        right.append(a[-1])
    return np.array(left), np.array(right[::-1])


def _slope(h: np.ndarray | tuple[float, float]) -> float:
    return float(h[1] / h[0]) if h[0] != 0 else 0.0


def _scale(curve: Curve) -> float:
    v = curve.values
    return max(1.0, float(np.max(np.abs(v))),
               float(np.max(np.abs(np.diff(curve.times)))) if len(v) > 1 else 1.0)


def _collinear(hi: np.ndarray, ho: np.ndarray) -> bool:
    li, lo = float(np.hypot(*hi)), float(np.hypot(*ho))
    if li == 0 or lo == 0:
        return False
    return abs(hi[0] * ho[1] - hi[1] * ho[0]) <= 1e-12 * li * lo and float(np.dot(hi, ho)) < 0


def _pin(keys: list[Key], i: int, hin: np.ndarray, hout: np.ndarray) -> None:
    """Make key i's handles explicit (both sides, so that no automatic rule touches them again):
    ``aligned`` when the key was smooth and the handles are collinear, else ``free``."""
    k = keys[i]
    hi = (float(hin[0]), float(hin[1]))
    ho = (float(hout[0]), float(hout[1]))
    smooth = k.in_mode in SMOOTH_MODES and k.out_mode in SMOOTH_MODES
    mode = "aligned" if smooth and _collinear(np.asarray(hi), np.asarray(ho)) else "free"
    keys[i] = k.replace(tangent=(mode, mode), in_handle=hi, out_handle=ho)


def _handle_use(curve: Curve, keys: Sequence[Key]) -> tuple[np.ndarray, np.ndarray]:
    """Per key: whether its in / out handle shapes the curve (a bezier segment on that side, or the
    slope of linear extrapolation taken from it)."""
    n = len(keys)
    bez = np.array([k.interp == "bezier" for k in keys], bool)
    use_in = np.zeros(n, bool)
    use_out = np.zeros(n, bool)
    use_in[1:] = bez[:-1]
    use_out[:-1] = bez[:-1]
    not_line = ("constant", "step_next", "linear")
    if curve.pre.base == "linear" and curve.pre.slope is None and keys[0].interp not in not_line:
        use_in[0] = True
    if curve.post.base == "linear" and curve.post.slope is None and keys[-1].interp not in not_line:
        use_out[-1] = True
    return use_in, use_out


def _wrong(h: np.ndarray, target: np.ndarray, use: np.ndarray, weighted: bool, scale: float) -> np.ndarray:
    known = np.all(np.isfinite(target), axis=1)
    t = np.where(known[:, None], target, 0.0)
    if weighted:
        bad = np.any(np.abs(h - t) > 1e-12 * np.maximum(np.abs(t), scale), axis=1)
    else:
        with np.errstate(divide="ignore", invalid="ignore"):
            sh = np.where(h[:, 0] != 0, h[:, 1] / h[:, 0], 0.0)
            st = np.where(t[:, 0] != 0, t[:, 1] / t[:, 0], 0.0)
        bad = np.abs(sh - st) > 1e-12 * np.maximum(np.abs(st), scale)
    return np.asarray(use & known & bad)


def _settle(curve: Curve, keys: list[Key], hin_t: np.ndarray, hout_t: np.ndarray) -> Curve:
    """``curve`` with ``keys``, where every key whose handles matter is pinned to the target handles
    (``hin_t``/``hout_t``, NaN = don't care) if its modes would resolve them otherwise."""
    scale = 1e-300
    for _ in range(len(keys) + 2):
        cand = curve.with_keys(keys)
        hin, hout = cand.handles
        scale = max(scale, 1e-3 * float(np.max(np.abs(np.concatenate([hin, hout])), initial=0.0)))
        use_in, use_out = _handle_use(cand, keys)
        w_in = _wrong(hin, hin_t, use_in, cand.weighted, scale)
        w_out = _wrong(hout, hout_t, use_out, cand.weighted, scale)
        bad = np.flatnonzero(w_in | w_out)
        if not len(bad):
            return cand
        for i in bad:
            ti = hin_t[i] if np.all(np.isfinite(hin_t[i])) else hin[i]
            to = hout_t[i] if np.all(np.isfinite(hout_t[i])) else hout[i]
            _pin(keys, int(i), ti, to)
    return curve.with_keys(keys)  # pragma: no cover - every pass pins at least one key


def _check_same(old: Curve, new: Curve, lo: float, hi: float, what: str, tol: float = 1e-9) -> None:
    """Raise if ``new`` differs from ``old`` on [lo, hi] (a guard: shape must be preserved)."""
    if hi <= lo:
        return
    ts = np.linspace(lo, hi, int(min(20000, max(257, 16 * len(new.keys)))))
    a = np.asarray(old(ts))
    b = np.asarray(new(ts))
    scale = max(1.0, float(np.max(np.abs(a))))
    err = float(np.max(np.abs(a - b)))
    if err > tol * scale:
        raise ValueError(f"{what} would change the curve's shape (by {err:.3g}); "
                         "the curve was left as it was")


# -------------------------------------------------------------------------------------------------
# insert
# -------------------------------------------------------------------------------------------------


def insert_key(channel: ChannelT, t: float) -> ChannelT:
    r"""A channel with a new key at a time, its shape unchanged.

    Parameters
    ----------
    channel : Curve, BSplineCurve or QuaternionCurve
        The channel.
    t : float
        The time of the new key (a key already there leaves the channel as it is).

    Returns
    -------
    Curve, BSplineCurve or QuaternionCurve
        The channel with the key (a B-spline: with the knot).

    Raises
    ------
    ValueError
        Where the shape cannot be kept: easing segments, a time outside the keys when either
        side cycles (the cycle repeats the keyed range), cubic quaternion segments, a weighted
        segment at the edge of regression (a vertical tangent inside: its halves need handles
        the anti-regression rule would repair), a time that is not finite.
    TypeError
        For a channel that has no keys to insert into.

    Notes
    -----
    A weighted Bézier segment is split at the parameter :math:`u^*` with :math:`x(u^*) = t` by
    de Casteljau's construction: with :math:`P_{ij} = (1-u^*) P_{i,j-1} + u^* P_{i+1,j-1}`, the
    left half has control points :math:`P_{00}, P_{01}, P_{02}, P_{03}` and the right half
    :math:`P_{03}, P_{12}, P_{21}, P_{30}`, exactly the same curve. An unweighted (Hermite)
    segment is split at the polynomial's value and slope there, a third of each half. The new key
    is smooth (``aligned``), and the neighbouring handles that change, or automatic handles the
    new key would make the modes recompute differently, become explicit, so nothing else moves.
    Blender's insert keyframe also subdivides the handles; Maya's insert key does too.

    References
    ----------
    .. [1] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan
       Kaufmann, 2002 (the de Casteljau algorithm, subdivision).
    .. [2] Blender source, ``BKE_fcurve_bezt_subdivide_handles`` in ``fcurve.cc`` (inserting a
       key keeps the shape), https://projects.blender.org/blender/blender

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> c2 = edit.insert_key(c, 5.0)
    >>> t = np.linspace(0, 20, 41)
    >>> len(c2.keys), float(np.abs(c2(t) - c(t)).max()) < 1e-12
    (4, True)
    """
    from .bspline import BSplineCurve
    from .quaternion import QuaternionCurve

    t = float(t)
    if not math.isfinite(t):
        raise ValueError(f"cannot insert a key at t={t!r}")
    if isinstance(channel, BSplineCurve):
        if any(k == t for k in channel.knots[channel.degree:len(channel.control) + 1]):
            return channel
        return channel.insert_knot(t)  # type: ignore[return-value]  # (a subclass of both, says mypy)
    if isinstance(channel, QuaternionCurve):
        return _insert_quaternion(channel, t)
    if not isinstance(channel, Curve):
        raise TypeError(f"cannot insert keys into a {type(channel).__name__}")
    return _insert_curve(channel, t)


def insert_keys(channel: ChannelT, times: Sequence[float] | NDArray[np.float64]) -> ChannelT:
    r"""A channel with new keys at several times, its shape unchanged.

    Parameters
    ----------
    channel : Curve, BSplineCurve or QuaternionCurve
        The channel.
    times : sequence of float
        The times of the new keys.

    Returns
    -------
    Curve, BSplineCurve or QuaternionCurve
        The channel with the keys.

    Notes
    -----
    :func:`insert_key` at each time in turn; each insertion keeps the shape exactly, so the
    order does not matter to the curve.

    References
    ----------
    .. [1] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan
       Kaufmann, 2002 (the de Casteljau algorithm, subdivision).
    .. [2] Blender source, ``BKE_fcurve_bezt_subdivide_handles`` in ``fcurve.cc`` (inserting a
       key keeps the shape), https://projects.blender.org/blender/blender

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> len(edit.insert_keys(c, [5.0, 15.0]).keys)
    5
    """
    for t in times:
        channel = insert_key(channel, t)
    return channel


def _insert_curve(c: Curve, t: float) -> Curve:
    original = c
    keys = list(c.keys)
    times = c.times
    n = len(keys)
    if np.any(times == t):
        return c
    hin, hout = c.handles
    hin_t = np.asarray(hin, dtype=float).copy()
    hout_t = np.asarray(hout, dtype=float).copy()
    if n == 1 or t < times[0] or t > times[-1]:
        return _insert_outside(c, t)
    i = int(np.searchsorted(times, t) - 1)
    k0, k1 = keys[i], keys[i + 1]
    t0, t1 = k0.t, k1.t
    interp = k0.interp
    pw = c.piecewise
    if interp in EASING_INTERPS:
        raise ValueError(f"cannot insert a key at t={t:g} without changing the curve: segment {i} uses the "
                         f"{interp!r} easing, which no keyed segments reproduce exactly; bake the segment or "
                         "change its interpolation first")
    new_in = np.array([np.nan, np.nan])
    new_out = np.array([np.nan, np.nan])
    if interp == "constant":
        new = Key(t, k0.v, interp="constant", tangent=("vector", "vector"))
    elif interp == "step_next":
        new = Key(t, k1.v, interp="step_next", tangent=("vector", "vector"))
    elif interp == "linear":
        v = k0.v + (k1.value_in - k0.v) * (t - t0) / (t1 - t0)
        new = Key(t, float(v), interp="linear", tangent=("vector", "vector"))
    else:  # bezier
        s = i
        kind = pw.kinds[s]
        row = pw.coef[s]
        if kind == BEZIER:
            u = float(solve_bezier_x(row[None, :4], np.array([t]))[0])
            lx, rx = _de_casteljau(row[0:4], u)
            ly, ry = _de_casteljau(row[4:8], u)
            mx, my = t, float(ly[3])
            ext = max((lx[1] - lx[0]) / (t - t0), (lx[3] - lx[2]) / (t - t0),
                      (rx[1] - rx[0]) / (t1 - t), (rx[3] - rx[2]) / (t1 - t))
            if c.anti_regression == "contain" and ext > 1.0 + 1e-12:
                # the halves of a segment with overlapping handles may need handles longer than
                # their own segment, which "contain" would shorten; "keep_ratio" leaves monotone
                # segments (all halves of a monotone one are) as they are, so switch to it with
                # every handle pinned at what "contain" compiled
                c, hin_t, hout_t = _as_keep_ratio(c, hin_t, hout_t)
            hout_t[i] = (lx[1] - lx[0], ly[1] - ly[0])
            hin_t[i + 1] = (rx[2] - rx[3], ry[2] - ry[3])
            new_in = np.array([lx[2] - mx, ly[2] - my])
            new_out = np.array([rx[1] - mx, ry[1] - my])
            v = my
        else:  # a polynomial (Hermite) segment: value and slope at t, handles a third of each side
            assert kind == POLY
            d = t - t0
            v = float(basis.horner(row, np.array([d]))[0])
            m = float(basis.horner(row, np.array([d]), 1)[0])
            m0 = float(row[1])
            m1 = float(basis.horner(row, np.array([t1 - t0]), 1)[0])
            hl, hr = (t - t0) / 3.0, (t1 - t) / 3.0
            new_in = np.array([-hl, -m * hl])
            new_out = np.array([hr, m * hr])
            if c.weighted:
                hout_t[i] = (hl, m0 * hl)
                hin_t[i + 1] = (-hr, -m1 * hr)
            # unweighted: only slopes matter, the neighbours keep their handles (slopes m0, m1)
        new = Key(t, v, interp="bezier", tangent=("aligned", "aligned"),
                  in_handle=(float(new_in[0]), float(new_in[1])),
                  out_handle=(float(new_out[0]), float(new_out[1])))
    keys.insert(i + 1, new)
    hin_t = np.insert(hin_t, i + 1, new_in, axis=0)
    hout_t = np.insert(hout_t, i + 1, new_out, axis=0)
    out = _settle(c, keys, hin_t, hout_t)
    lo, hi = original.times[0], original.times[-1]
    try:
        _check_same(original, out, lo, hi, f"inserting a key at t={t:g}")
    except ValueError as e:
        if interp == "bezier" and pw.kinds[i] == BEZIER:
            raise ValueError(f"{e}: segment {i}'s time x(u) is at the edge of regression (a vertical tangent "
                             f"inside), so a half needs handles the channel's anti_regression rule "
                             f"({c.anti_regression}) would repair") from None
        raise
    return _keep_end_slope(original, out)


def _keep_end_slope(old: Curve, new: Curve) -> Curve:
    """Keep the slope of linear post extrapolation after a key inserted in the last segment.

    After a ``linear`` last key, linear extrapolation follows the chord of the last segment
    (:func:`motioncurves.curve.end_slopes`), which a key inserted there changes; the last key's
    own interpolation shapes no segment, so it becomes ``bezier`` with a free out-handle of the
    old slope, which extrapolation follows instead.
    """
    from .curve import end_slopes

    if old.post.mode != "linear" or old.post.slope is not None or new.keys[-1].interp != "linear":
        return new
    s_old = end_slopes(old, *old.handles)[1]
    hin, _ = new.handles
    if end_slopes(new, *new.handles)[1] == s_old:
        return new
    dt = max(float(new.times[-1] - new.times[-2]) / 3.0, 1e-12)
    keys = list(new.keys)
    keys[-1] = keys[-1].replace(interp="bezier", tangent="free", in_handle=(float(hin[-1][0]), float(hin[-1][1])),
                                out_handle=(dt, s_old * dt))
    return new.with_keys(keys)


def _as_keep_ratio(c: Curve, hin_t: np.ndarray, hout_t: np.ndarray) -> tuple[Curve, np.ndarray, np.ndarray]:
    """The same curve under ``keep_ratio`` anti-regression: targets are the compiled handles."""
    pw = c.piecewise
    hin_t, hout_t = hin_t.copy(), hout_t.copy()
    for s in np.flatnonzero(pw.kinds == BEZIER):
        row = pw.coef[s]
        hout_t[s] = (row[1] - row[0], row[5] - row[4])
        hin_t[s + 1] = (row[2] - row[3], row[6] - row[7])
    return c.replace(anti_regression="keep_ratio"), hin_t, hout_t


def _insert_outside(c: Curve, t: float) -> Curve:
    """A key outside the keyed range, on the extrapolation (constant and linear sides only)."""
    keys = list(c.keys)
    hin, hout = c.handles
    hin_t, hout_t = np.asarray(hin, float).copy(), np.asarray(hout, float).copy()
    before = t < keys[0].t
    side = c.pre if before else c.post
    if side.cyclic:
        raise ValueError(f"cannot insert a key at t={t:g} outside the keys of a curve whose "
                         f"{'pre' if before else 'post'} extrapolation cycles: the cycle would change")
    other = c.post if before else c.pre
    if other.cyclic:  # the cycle repeats the keyed range: a key outside it changes the period
        raise ValueError(f"cannot insert a key at t={t:g} outside the keys of a curve whose "
                         f"{'post' if before else 'pre'} extrapolation cycles: the cycle repeats the keyed "
                         "range, which the key would lengthen")
    pw = c.piecewise
    v = float(pw(t))
    nan2 = np.array([[np.nan, np.nan]])
    if before:
        interp = "linear" if side.mode == "linear" else "constant"
        if len(keys) == 1 and side.mode != "linear":
            interp = "constant"
        new = Key(t, v, interp=interp, tangent=("vector", "vector"))
        keys.insert(0, new)
        hin_t = np.concatenate([nan2, hin_t])
        hout_t = np.concatenate([nan2, hout_t])
    else:
        last = keys[-1]
        keys[-1] = last.replace(interp="linear" if side.mode == "linear" else "constant")
        if last.interp in EASING_INTERPS:
            keys[-1] = keys[-1].replace(easing="auto")
        keys.append(Key(t, v, interp="linear" if side.mode == "linear" else "constant",
                        tangent=("vector", "vector")))
        hin_t = np.concatenate([hin_t, nan2])
        hout_t = np.concatenate([hout_t, nan2])
    # the new end key is on the extrapolation line and linear: the derived slope is the same line
    out = _settle(c, keys, hin_t, hout_t)
    lo = min(t, c.times[0]) - 1.0
    hi = max(t, c.times[-1]) + 1.0
    _check_same(c, out, lo, hi, f"inserting a key at t={t:g}")
    return out


def _insert_quaternion(q: QuaternionCurve, t: float) -> QuaternionCurve:
    from .quaternion import QuaternionKey

    keys = list(q.keys)
    times = np.array([k.t for k in keys])
    if np.any(times == t):
        return q
    if t < times[0] or t > times[-1]:
        if q.pre.mode != "constant" or q.post.mode != "constant":
            # this side would change, or the other side's cycle, which repeats the keyed range
            raise ValueError("cannot insert a rotation key outside the keys of a cycling channel")
    i = int(np.clip(np.searchsorted(times, t) - 1, -1, len(keys) - 1))
    seg = keys[i] if 0 <= i < len(keys) - 1 else None
    if seg is not None and seg.interp == "cubic":
        raise ValueError(f"cannot insert a rotation key at t={t:g} exactly: segment {i} is a "
                         "normalised cubic")
    val = q.evaluate(np.array([t]))[:, 0]
    interp = seg.interp if seg is not None else (keys[0].interp if t < times[0] else "constant")
    q4 = (float(val[0]), float(val[1]), float(val[2]), float(val[3]))
    new = QuaternionKey(t, q4, interp=interp if interp != "cubic" else "linear")
    keys.insert(i + 1, new)
    return replace(q, keys=tuple(keys))


# -------------------------------------------------------------------------------------------------
# delete
# -------------------------------------------------------------------------------------------------


def delete_keys(curve: Curve, sel: Selection, *, refit: bool = True, keep_smooth: bool = True,
                samples_per_segment: int = 32) -> tuple[Curve, float]:
    r"""A curve without the selected keys, the gaps bridged by refitted segments.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys: an index, indices, a slice, a boolean mask, or ``None`` (all).
    refit : bool, default True
        Refit the bridging segments' handles to the old curve (else only remove the keys).
    keep_smooth : bool, default True
        Keep a smooth surviving key's handle direction (only its length is fitted).
    samples_per_segment : int, default 32
        Samples per old segment of the least-squares refit.

    Returns
    -------
    curve : Curve
        The new curve.
    deviation : float
        The largest deviation from the old curve over the old keyed range.

    Raises
    ------
    ValueError
        When every key would be deleted.

    Notes
    -----

    ``refit=False``: the keys are removed and nothing else changes: every surviving key keeps its
    tangent modes (and explicit handles); automatic handles are recomputed by their modes over the
    new neighbours, as Blender's and Maya's delete does.

    ``refit=True`` (the default): each gap is bridged by the segment of the surviving key before
    it; if that is a bezier segment, its two handles are refitted by least squares to the old
    curve over the gap (``scipy.optimize.least_squares``, handles kept inside the gap so time
    never runs backwards). With
    ``keep_smooth`` a surviving key that was smooth (collinear handles) keeps its handle direction
    and only the length is fitted (weighted channels), so it stays smooth; otherwise the handle is
    free. Automatic handles elsewhere that would change are pinned (as for :func:`insert_key`).

    The refit minimises :math:`\sum_j (y(u_j) - f(t_j))^2 / \mathrm{span}^2` over the handle
    lengths (and heights of free handles), :math:`y` the bridging Bézier at the sample times
    :math:`t_j` of the gap and :math:`f` the old curve, with the time extents bounded to the gap.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> dense = edit.insert_keys(c, [5.0, 15.0])
    >>> fewer, deviation = edit.delete_keys(dense, [1])  # the inserted key: the old shape refits exactly
    >>> len(fewer.keys), deviation < 1e-6
    (4, True)
    """
    idx = select_keys(curve, sel)
    n = len(curve.keys)
    if len(idx) == 0:
        return curve, 0.0
    if len(idx) >= n:
        raise ValueError("cannot delete every key: a curve needs at least one key")
    keep = np.ones(n, bool)
    keep[idx] = False
    if not refit:
        plain = curve.with_keys([k for k, kept in zip(curve.keys, keep, strict=True) if kept])
        ts = _dense(curve.times, samples_per_segment)
        dev = float(np.max(np.abs(np.asarray(curve(ts)) - np.asarray(plain(ts))))) if n > 1 else 0.0
        return plain, dev
    old_keys = curve.keys
    hin, hout = (np.asarray(a, float).copy() for a in curve.handles)
    survivors = np.flatnonzero(keep)
    keys = [old_keys[i] for i in survivors]
    hin_t, hout_t = hin[survivors].copy(), hout[survivors].copy()
    fitted: list[tuple[int, np.ndarray, np.ndarray]] = []
    for j in range(len(survivors) - 1):
        a, b = survivors[j], survivors[j + 1]
        if b == a + 1 or old_keys[a].interp != "bezier":
            continue
        merged = _merge_gap(curve, a, b, samples_per_segment)
        ho, hi = merged if merged is not None else _refit_gap(curve, a, b, keep_smooth, samples_per_segment)
        hout_t[j], hin_t[j + 1] = ho, hi
        fitted.append((j, ho, hi))
    base = curve
    # pin the fitted handles (the settle pass pins anything else that would move)
    for j, _ho, _hi in fitted:
        _pin(keys, j, hin_t[j], hout_t[j])
        _pin(keys, j + 1, hin_t[j + 1], hout_t[j + 1])
    new = _settle(base, keys, hin_t, hout_t)
    if not keep[-1] and curve.post.mode == "linear":
        new = _restore_end(curve, new)
    lo, hi_t = curve.times[0], curve.times[-1]
    ts = _dense(curve.times, samples_per_segment)
    dev = float(np.max(np.abs(np.asarray(curve(ts)) - np.asarray(new(ts))))) if hi_t > lo else 0.0
    return new, dev


def _bezier_gap_values(c: Curve, a: int, b: int, ho: np.ndarray, hi: np.ndarray, ts: np.ndarray) -> np.ndarray:
    """The one segment from key a to key b with handles ho, hi, at times ts (weighted or not)."""
    t0, t1 = c.keys[a].t, c.keys[b].t
    v0, v1 = c.keys[a].v, c.keys[b].value_in
    if not c.weighted:
        h = t1 - t0
        u = (ts - t0) / h
        sa, sb = _slope(ho), _slope(hi)
        return np.asarray(v0 * (1 - 3 * u * u + 2 * u ** 3) + h * sa * (u ** 3 - 2 * u * u + u)
                          + v1 * (3 * u * u - 2 * u ** 3) + h * sb * (u ** 3 - u * u))
    u = solve_bezier_x(np.repeat(np.array([[t0, t0 + ho[0], t1 + hi[0], t1]]), len(ts), axis=0), ts)
    return np.asarray((1 - u) ** 3 * v0 + 3 * u * (1 - u) ** 2 * (v0 + ho[1])
                      + 3 * u * u * (1 - u) * (v1 + hi[1]) + u ** 3 * v1)


def _merge_gap(c: Curve, a: int, b: int, per: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The exact handles of one Bezier that keys a+1..b-1 split (de Casteljau reversed), or None.

    A split at parameter :math:`u` leaves the left half's outer handle :math:`u (P_1 - P_0)`,
    the right half's :math:`(1 - u)(P_2 - P_3)`, and the middle handles in the ratio
    :math:`u : (1 - u)`; so :math:`u = |h^{in}_m| / (|h^{in}_m| + |h^{out}_m|)` (time extents)
    and the merged handles are the halves' outer ones divided by :math:`u` and :math:`1 - u`
    (an unweighted segment keeps its end slopes). Accepted only when the merged segment is the
    old curve over the gap to 1e-12 of its scale, so a refit is used wherever it is not exact.
    """
    keys = c.keys
    if any(keys[i].interp != "bezier" for i in range(a, b)):
        return None
    hin, hout = (np.asarray(x, float) for x in c.handles)
    ho = hout[a].copy()
    hi = hin[a + 1].copy()
    for m in range(a + 1, b):
        if c.weighted:
            left, right = -hi[0], hout[m][0]
            if not (left > 0 and right > 0):
                return None
            u = left / (left + right)
            ho, hi = ho / u, hin[m + 1] / (1 - u)
        else:
            hi = hin[m + 1].copy()
    if not c.weighted:
        third = (keys[b].t - keys[a].t) / 3.0
        ho = np.array([third, _slope(hout[a]) * third])
        hi = np.array([-third, -_slope(hin[b]) * third])
    if not (0 < ho[0] <= keys[b].t - keys[a].t and 0 < -hi[0] <= keys[b].t - keys[a].t):
        return None
    ts = _dense(c.times[a:b + 1], per)[1:]
    target = np.asarray(c(ts), float)
    scale = max(1.0, float(np.abs(target).max()), _scale(c))
    if not np.all(np.abs(_bezier_gap_values(c, a, b, ho, hi, ts) - target) <= 1e-12 * scale):
        return None
    return ho, hi


def _restore_end(old: Curve, new: Curve) -> Curve:
    """Give the new last key the linear extrapolation the old curve had after it, if that helps.

    Deleting end keys leaves the new last key with the interpolation and handles it had inside
    the curve (an inserted end key made it ``linear``); where the old curve from that key on is
    one line (an end key :func:`insert` added on the extrapolation), a Bezier last key whose
    out-handle follows that line gives the old curve back exactly.
    """
    from .measure import deviation

    t_end = float(new.times[-1])
    span = max(float(old.times[-1]) - float(new.times[0]), 1.0)
    grid = np.linspace(t_end, float(old.times[-1]) + 2 * span, 257)
    slope = float(np.asarray(old(np.array([float(old.times[-1]) + 1.0]), 1))[0])
    hin, hout = (np.asarray(x, float) for x in new.handles)
    dt = float(hout[-1][0]) if hout[-1][0] > 0 else 1.0
    keys = list(new.keys)
    keys[-1] = keys[-1].replace(interp="bezier", tangent="free",
                                in_handle=(float(hin[-1][0]), float(hin[-1][1])), out_handle=(dt, slope * dt))
    if keys[-1].interp != new.keys[-1].interp and new.keys[-1].interp in EASING_INTERPS:
        return new
    cand = new.with_keys(keys)
    return cand if deviation(old, cand, grid).value < deviation(old, new, grid).value else new


def _dense(times: np.ndarray, per: int) -> np.ndarray:
    if len(times) < 2:
        return times.copy()
    s = np.arange(per) / per
    ts = (times[:-1, None] + np.diff(times)[:, None] * s[None, :]).ravel()
    return np.concatenate([ts, times[-1:]])


def _refit_gap(c: Curve, a: int, b: int, keep_smooth: bool, per: int) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares handles (out of key a, in of key b) for one segment replacing keys a+1..b-1."""
    keys = c.keys
    hin, hout = c.handles
    t0, t1 = keys[a].t, keys[b].t
    v0, v1 = keys[a].v, keys[b].value_in
    h = t1 - t0
    third = h / 3.0
    ts = _dense(c.times[a:b + 1], per)[1:-1]
    target = np.asarray(c(ts), dtype=float)
    ho0, hi0 = np.asarray(hout[a], float), np.asarray(hin[b], float)
    smooth_a = keep_smooth and a > 0 and _collinear(np.asarray(hin[a], float), ho0) and ho0[0] > 0
    smooth_b = (keep_smooth and b < len(keys) - 1 and _collinear(hi0, np.asarray(hout[b], float))
                and hi0[0] < 0)
    sa, sb = _slope(ho0), _slope(hi0)
    if not c.weighted:
        # a Hermite segment: linear least squares in the slopes that are free
        u = (ts - t0) / h
        b0, b1, b2, b3 = (1 - 3 * u * u + 2 * u ** 3, u ** 3 - 2 * u * u + u, 3 * u * u - 2 * u ** 3,
                          u ** 3 - u * u)
        base = v0 * b0 + v1 * b2
        cols, names = [], []
        if smooth_a:
            base = base + h * sa * b1
        else:
            cols.append(h * b1)
            names.append("a")
        if smooth_b:
            base = base + h * sb * b3
        else:
            cols.append(h * b3)
            names.append("b")
        m = {"a": sa, "b": sb}
        if cols and len(ts):
            sol = np.linalg.lstsq(np.stack(cols, axis=1), target - base, rcond=None)[0]
            m.update(zip(names, (float(x) for x in sol), strict=True))
        return np.array([third, m["a"] * third]), np.array([-third, -m["b"] * third])
    from .errors import require

    least_squares = require("scipy.optimize", None, "refitting the keys around a deleted key").least_squares

    span = max(float(np.ptp(np.concatenate([target, [v0, v1]]))), 1e-12)
    da = ho0 / ho0[0] if smooth_a else None  # (1, slope): the handle for a unit time extent
    db = hi0 / -hi0[0] if smooth_b else None

    def handles(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        i = 0
        if da is not None:
            ho = da * x[0]
            i = 1
        else:
            ho = np.array([x[0], x[1]])
            i = 2
        hi = db * x[i] if db is not None else np.array([-x[i], x[i + 1]])
        return ho, hi

    def resid(x: np.ndarray) -> np.ndarray:
        ho, hi = handles(x)
        u = solve_bezier_x(np.repeat(np.array([[t0, t0 + ho[0], t1 + hi[0], t1]]), len(ts), axis=0), ts)
        y = (1 - u) ** 3 * v0 + 3 * u * (1 - u) ** 2 * (v0 + ho[1]) + 3 * u * u * (1 - u) * (v1 + hi[1]) \
            + u ** 3 * v1
        return np.asarray((y - target) / span)

    x0: list[float] = [third] if da is not None else [third, sa * third]
    lo: list[float] = [1e-6 * h] if da is not None else [1e-6 * h, -np.inf]
    hi_: list[float] = [h] if da is not None else [h, np.inf]
    x0 += [third] if db is not None else [third, -sb * third]
    lo += [1e-6 * h] if db is not None else [1e-6 * h, -np.inf]
    hi_ += [h] if db is not None else [h, np.inf]
    if not len(ts):
        return handles(np.array(x0))
    res = least_squares(resid, np.array(x0), bounds=(np.array(lo), np.array(hi_)))
    return handles(res.x)


# -------------------------------------------------------------------------------------------------
# move, retime
# -------------------------------------------------------------------------------------------------


def move_keys(curve: Curve, sel: Selection, dt: float = 0.0, dv: float = 0.0) -> Curve:
    r"""The selected keys moved in time and value; their handles follow.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys: an index, indices, a slice, a boolean mask, or ``None`` (all).
    dt, dv : float, default 0.0
        The move in time and in value.

    Returns
    -------
    Curve
        The curve with the keys moved.

    Raises
    ------
    ValueError
        For a move that is not finite, or that would put a key at or past an unselected
        neighbour.

    Notes
    -----
    Handles are offsets from their key, so explicit handles move with it; automatic handles
    are recomputed by their modes from the new neighbours, as in Blender's and Maya's graph
    editors. A dual-valued key's ``v_in`` moves by ``dv`` too.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> [(k.t, k.v) for k in edit.move_keys(c, 1, dt=2, dv=0.5).keys]
    [(0.0, 0.0), (12.0, 1.5), (20.0, 0.0)]
    """
    idx = select_keys(curve, sel)
    if not (math.isfinite(dt) and math.isfinite(dv)):
        raise ValueError("dt and dv must be finite numbers")
    mask = np.zeros(len(curve.keys), bool)
    mask[idx] = True
    keys = []
    for i, k in enumerate(curve.keys):
        if mask[i]:
            k = k.replace(t=k.t + dt, v=k.v + dv, v_in=None if k.v_in is None else k.v_in + dv)
        keys.append(k)
    _check_order(curve.keys, keys, f"moving by dt={dt:g}")
    return curve.with_keys(keys)


def _check_order(old: Sequence[Key], keys: Sequence[Key], what: str) -> None:
    """Raise if ``keys`` (``old`` with some keys retimed) are no longer in strictly increasing time.

    The message speaks from the moved key's side: which key, from what time to what time, and
    which neighbour it would reach or pass (named as unselected when it did not move).
    """
    t0 = np.array([k.t for k in old])
    t = np.array([k.t for k in keys])
    bad = np.flatnonzero(np.diff(t) <= 0)
    if not len(bad):
        return
    j = int(bad[0])
    moved = t != t0
    # the key that travelled: the earlier one if it moved, else the later one (moving back)
    m, o = (j, j + 1) if moved[j] else (j + 1, j)
    verb = "reach or pass" if t[m] == t[o] else "pass"
    if moved[o]:
        other = f"key {o} (t={t0[o]:g} \u2192 {t[o]:g})"
        rule = "keys must keep their order"
    else:
        other = f"key {o} (t={t[o]:g}), which is not selected"
        rule = "keys cannot pass their unselected neighbours"
    raise ValueError(f"{what}: key {m} (t={t0[m]:g} \u2192 {t[m]:g}) would {verb} {other}; {rule}")


def scale_keys(curve: Curve, sel: Selection, *, time_scale: float = 1.0, time_pivot: float = 0.0,
               value_scale: float = 1.0, value_pivot: float = 0.0) -> Curve:
    r"""The selected keys scaled in time about one pivot and in value about another.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys: an index, indices, a slice, a boolean mask, or ``None`` (all).
    time_scale : float, default 1.0
        :math:`s > 0`.
    time_pivot : float, default 0.0
        :math:`p`.
    value_scale : float, default 1.0
        :math:`k`, any finite number (negative mirrors).
    value_pivot : float, default 0.0
        :math:`q`.

    Returns
    -------
    Curve
        The curve with the keys and their handles scaled.

    Raises
    ------
    ValueError
        For numbers that are not finite, a ``time_scale`` <= 0, or keys that would pass
        unselected ones.

    Notes
    -----
    A selected key moves to ``t s + (p - s p)``, ``v k + (q - k q)`` (s = ``time_scale`` > 0,
    p = ``time_pivot``, k = ``value_scale``, any finite number: negative mirrors, q =
    ``value_pivot``; the dual value ``v_in`` too). Its explicit handles become ``(dt s, dv k)``;
    automatic handles are recomputed by their modes. Easing periods of segments whose two keys
    are both selected (and of a selected last key) scale by s. With every key selected, the
    time part is exactly :func:`retime` (``scale=s, pivot=p``: the same arithmetic, explicit
    linear extrapolation slopes divided by s) and the value part multiplies those slopes by k.
    Keys may not pass unselected ones (``ValueError``).

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> [(k.t, k.v) for k in edit.scale_keys(c, None, time_scale=2.0, value_scale=3.0).keys]
    [(0.0, 0.0), (20.0, 3.0), (40.0, 0.0)]
    """
    for name, x in (("time_scale", time_scale), ("time_pivot", time_pivot), ("value_scale", value_scale),
                    ("value_pivot", value_pivot)):
        if not math.isfinite(x):
            raise ValueError(f"{name} must be a finite number, got {x!r}")
    if not time_scale > 0:
        raise ValueError(f"time_scale must be > 0 (keys must stay in order), got {time_scale:g}")
    idx = select_keys(curve, sel)
    n = len(curve.keys)
    mask = np.zeros(n, bool)
    mask[idx] = True
    s, k = float(time_scale), float(value_scale)
    toff, voff = time_pivot - s * time_pivot, value_pivot - k * value_pivot

    def h(x: tuple[float, float] | None) -> tuple[float, float] | None:
        return None if x is None else (x[0] * s, x[1] * k)

    keys = list(curve.keys)
    for i in idx:
        key = keys[i]
        uniform = i == n - 1 or mask[i + 1]
        keys[i] = key.replace(t=key.t * s + toff, v=key.v * k + voff,
                              v_in=None if key.v_in is None else key.v_in * k + voff,
                              in_handle=h(key.in_handle), out_handle=h(key.out_handle),
                              period=key.period * s if uniform else key.period)
    _check_order(curve.keys, keys, f"scaling by {s:g} about t={time_pivot:g}")
    pre, post = curve.pre, curve.post
    if mask.all():
        def slope(e: Extrapolation) -> Extrapolation:
            return e if e.slope is None else replace(e, slope=e.slope / s * k)
        pre, post = slope(pre), slope(post)
    return curve.replace(keys=tuple(keys), pre=pre, post=post)


def set_keys(curve: Curve, sel: Selection, *, times: Sequence[float] | np.ndarray | None = None,
             values: Sequence[float] | np.ndarray | None = None) -> Curve:
    r"""The selected keys put at typed times and/or values, one per selected key.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys: an index, indices, a slice, a boolean mask, or ``None`` (all).
    times, values : array_like, optional
        The new times and values, in the selection's index order.

    Returns
    -------
    Curve
        The curve with the keys set.

    Raises
    ------
    ValueError
        For the wrong number of times or values, numbers that are not finite, or keys out of
        order.

    Notes
    -----
    Handles are offsets, so they follow their keys; a dual-valued key's ``v_in`` moves by as
    much as its value; automatic handles are recomputed. This is the editor's typed key
    fields.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> [k.v for k in edit.set_keys(c, [0, 2], values=[1.0, 1.0]).keys]
    [1.0, 1.0, 1.0]
    """
    idx = select_keys(curve, sel)
    keys = list(curve.keys)
    for what, arr in (("times", times), ("values", values)):
        if arr is None:
            continue
        a = np.asarray(arr, dtype=float)
        if a.shape != (len(idx),):
            raise ValueError(f"{what}: expected {len(idx)} numbers (one per selected key), got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{what} must be finite numbers")
    for j, i in enumerate(idx):
        key = keys[i]
        t = key.t if times is None else float(times[j])
        v = key.v if values is None else float(values[j])
        keys[i] = key.replace(t=t, v=v, v_in=None if key.v_in is None else key.v_in + (v - key.v))
    _check_order(curve.keys, keys, "these times")
    return curve.with_keys(keys)


def duplicate_keys(curve: Curve, sel: Selection, dt: float) -> Curve:
    r"""The curve with copies of the selected keys added, shifted in time.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys: an index, indices, a slice, a boolean mask, or ``None`` (all).
    dt : float
        The copies' shift in time, finite and non-zero (negative: earlier).

    Returns
    -------
    Curve
        The curve with the copies; a copy on an existing key's time replaces that key, as
        pasting does.

    Raises
    ------
    ValueError
        For a ``dt`` that is zero or not finite.

    Notes
    -----
    Copies keep their values, modes and explicit handles; automatic handles are recomputed
    over the new neighbours (Blender's duplicate and Maya's copy/paste of keys).

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> [(k.t, k.v) for k in edit.duplicate_keys(c, 1, 15).keys]
    [(0.0, 0.0), (10.0, 1.0), (20.0, 0.0), (25.0, 1.0)]
    """
    if not math.isfinite(dt) or dt == 0:
        raise ValueError(f"dt must be a finite non-zero time, got {dt!r}")
    idx = select_keys(curve, sel)
    copies = [curve.keys[i].replace(t=curve.keys[i].t + dt) for i in idx]
    times = {k.t for k in copies}
    merged = sorted([k for k in curve.keys if k.t not in times] + copies, key=lambda k: k.t)
    return curve.with_keys(merged)


def _reverse_interp(k: Key) -> tuple[str, str]:
    """(interp, easing) of the segment ``k`` starts, run backwards."""
    from . import easing as easing_mod

    if k.interp == "constant":
        return "step_next", k.easing
    if k.interp == "step_next":
        return "constant", k.easing
    if k.interp in EASING_INTERPS:
        code = easing_mod.direction_code(k.interp, k.easing)
        return k.interp, ("out", "in", "in_out")[code]
    return k.interp, k.easing


def _flip_extrapolation(e: Extrapolation, s: float) -> Extrapolation:
    return e if e.slope is None else replace(e, slope=e.slope / s)


def _affine_curve(c: Curve, s: float, offset: float, period_scale: float) -> Curve:
    """Keys at s t + offset (s != 0); s < 0 runs the curve backwards."""
    def h(x: tuple[float, float] | None) -> tuple[float, float] | None:
        return None if x is None else (x[0] * s, x[1])

    if s > 0:
        keys = [k.replace(t=k.t * s + offset, in_handle=h(k.in_handle), out_handle=h(k.out_handle),
                          period=k.period * period_scale) for k in c.keys]
        return c.replace(keys=tuple(keys), pre=_flip_extrapolation(c.pre, s),
                         post=_flip_extrapolation(c.post, s))
    old = c.keys
    n = len(old)
    keys = []
    for j in range(n):
        i = n - 1 - j
        k = old[i]
        src = old[i - 1] if i > 0 else k  # the segment that now starts at this key
        interp, easing = _reverse_interp(src)
        v, v_in = (k.v_in, k.v) if k.v_in is not None else (k.v, None)
        keys.append(k.replace(t=k.t * s + offset, v=v, v_in=v_in, tangent=(k.out_mode, k.in_mode),
                              in_handle=h(k.out_handle), out_handle=h(k.in_handle), interp=interp,
                              easing=easing, back=src.back, amplitude=src.amplitude,
                              period=src.period * period_scale))
    # a derived linear-extrapolation slope comes from the end key's interpolation, which changes
    # when the curve runs backwards: keep the line by making its slope explicit
    pw = c.piecewise
    pre, post = c.pre, c.post
    if pre.mode == "linear" and pre.slope is None:
        pre = replace(pre, slope=float(pw.pre.slope))
    if post.mode == "linear" and post.slope is None:
        post = replace(post, slope=float(pw.post.slope))
    return c.replace(keys=tuple(keys), pre=_flip_extrapolation(post, s), post=_flip_extrapolation(pre, s))


def _affine_channel(ch: Any, s: float, offset: float, period_scale: float) -> Any:
    from .bspline import BSplineCurve
    from .quaternion import QuaternionCurve

    if isinstance(ch, Curve):
        return _affine_curve(ch, s, offset, period_scale)
    if isinstance(ch, BSplineCurve):
        knots = np.asarray(ch.knots) * s + offset
        ctrl = np.asarray(ch.control)
        pre, post = ch.pre, ch.post
        if s < 0:
            knots, ctrl, pre, post = knots[::-1], ctrl[::-1], post, pre
        return replace(ch, knots=tuple(knots.tolist()), control=tuple(ctrl.tolist()),
                       pre=_flip_extrapolation(pre, s), post=_flip_extrapolation(post, s))
    if isinstance(ch, QuaternionCurve):
        def tan(x: Any) -> Any:
            return None if x is None else tuple(float(a) / s for a in x)

        ks = list(ch.keys)
        if s > 0:
            new = [replace(k, t=k.t * s + offset, in_tangent=tan(k.in_tangent),
                           out_tangent=tan(k.out_tangent))
                   for k in ks]
            return replace(ch, keys=tuple(new))
        n = len(ks)
        new = []
        for j in range(n):
            i = n - 1 - j
            k = ks[i]
            src = ks[i - 1] if i > 0 else k
            if src.interp == "constant" and i > 0:
                raise ValueError("cannot reverse a rotation channel with constant segments exactly")
            new.append(replace(k, t=k.t * s + offset, interp=src.interp, in_tangent=tan(k.out_tangent),
                               out_tangent=tan(k.in_tangent)))
        return replace(ch, keys=tuple(new), pre=ch.post, post=ch.pre)
    raise TypeError(f"cannot retime a {type(ch).__name__}")


def retime(obj: EditableT, *, offset: float = 0.0, scale: float = 1.0, pivot: float = 0.0, reverse: bool = False,
           warp: Curve | None = None) -> EditableT:
    r"""A curve, channel or clip retimed: offset, scaled about a pivot, reversed, or time-warped.

    Parameters
    ----------
    obj : Curve, BSplineCurve, QuaternionCurve or Clip
        What to retime.
    offset : float, default 0.0
        Added to every time.
    scale : float, default 1.0
        :math:`s > 0`, about ``pivot``.
    pivot : float, default 0.0
        The fixed time :math:`p` of the scaling.
    reverse : bool, default False
        Run backwards about the pivot (:math:`s \to -s`).
    warp : Curve, optional
        A strictly increasing curve from new time to old time (Maya's time warp), instead of the
        other arguments.

    Returns
    -------
    Curve, BSplineCurve, QuaternionCurve or Clip
        The retimed value.

    Raises
    ------
    ValueError
        For a warp given with other arguments, numbers that are not finite, or a ``scale`` <= 0.

    Notes
    -----
    :math:`t \mapsto p + s(t - p) + \text{offset}`. Handles scale with time (their slopes by
    :math:`1/s`), easing periods and explicit linear extrapolation slopes too; pre and post
    extrapolation swap when reversed.

    ``warp`` (a curve mapping new time to old time, strictly increasing, as Maya's time warp) moves
    every key to the new time T with warp(T) = its old time, and scales its explicit handles by
    1 / warp'(T): the result equals old(warp(T)) at every key with the same slope; between keys it
    is the keyed approximation of that composition (bake the composition for exactness).

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> [k.t for k in edit.retime(c, scale=0.5, pivot=10).keys]
    [5.0, 10.0, 15.0]
    """
    from .clip import Clip

    if warp is not None:
        if offset != 0 or scale != 1 or reverse:
            raise ValueError("give either a time warp or offset/scale/reverse, not both")
        if isinstance(obj, Clip):
            return obj.replace(  # type: ignore[return-value]
                channels={n: _warp_channel(ch, warp) for n, ch in obj.channels.items()})
        return cast(EditableT, _warp_channel(obj, warp))
    if not (math.isfinite(offset) and math.isfinite(scale) and math.isfinite(pivot)):
        raise ValueError("offset, scale and pivot must be finite numbers")
    if scale <= 0:
        raise ValueError(f"scale must be > 0 (use reverse to run backwards), got {scale:g}")
    s = -scale if reverse else scale
    off = pivot - s * pivot + offset
    if isinstance(obj, Clip):
        return obj.replace(  # type: ignore[return-value]
            channels={n: _affine_channel(ch, s, off, scale) for n, ch in obj.channels.items()})
    return cast(EditableT, _affine_channel(obj, s, off, scale))


def _invert_warp(warp: Curve, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times T with warp(T) = targets, and warp'(T); warp must be strictly increasing."""
    pw = warp.piecewise
    lo, hi = pw.domain
    span = max(hi - lo, 1.0)
    grid = np.linspace(lo, hi, max(64 * pw.n_segments, 256))
    vals = np.asarray(warp(grid))
    slopes = np.asarray(warp(grid, 1))
    if np.any(np.diff(vals) <= 0) or np.any(slopes < -1e-12):
        raise ValueError("the time warp must be strictly increasing over its keys")
    out = np.empty(len(targets))
    for j, y in enumerate(targets):
        if y < vals[0] or y > vals[-1]:
            s = float(warp(lo if y < vals[0] else hi, 1))
            side = warp.pre if y < vals[0] else warp.post
            if side.base != "linear" or not s > 0:
                raise ValueError(f"time {y:g} lies outside the time warp's range [{vals[0]:g}, {vals[-1]:g}] "
                                 "and the warp does not extrapolate linearly upwards there")
            out[j] = (lo if y < vals[0] else hi) + (y - (vals[0] if y < vals[0] else vals[-1])) / s
        else:
            x = float(np.interp(y, vals, grid))
            for _ in range(50):
                f = float(warp(x)) - y
                d = float(warp(x, 1))
                if abs(f) <= 1e-13 * span or d <= 0:
                    break
                x = min(max(x - f / d, lo), hi)
            out[j] = x
    return out, np.asarray(warp(out, 1))


def _warp_channel(ch: Any, warp: Curve) -> Any:
    from .quaternion import QuaternionCurve

    if isinstance(ch, QuaternionCurve):
        tk = np.array([k.t for k in ch.keys])
        new_t, d = _invert_warp(warp, tk)
        def scaled(v: Any, f: float) -> Any:
            return None if v is None else tuple(x * f for x in v)

        return replace(ch, keys=tuple(replace(k, t=float(T), in_tangent=scaled(k.in_tangent, float(di)),
                                              out_tangent=scaled(k.out_tangent, float(di)))
                                      for k, T, di in zip(ch.keys, new_t, d, strict=True)))
    if not isinstance(ch, Curve):
        raise ValueError(f"a time warp applies to keyed channels; bake the {type(ch).__name__} first")
    new_t, d = _invert_warp(warp, ch.times)
    if np.any(d <= 0):
        raise ValueError("the time warp's slope must be positive at every key")

    def h(x: tuple[float, float] | None, di: float) -> tuple[float, float] | None:
        return None if x is None else (x[0] / di, x[1])

    keys = [k.replace(t=float(T), in_handle=h(k.in_handle, float(di)), out_handle=h(k.out_handle, float(di)))
            for k, T, di in zip(ch.keys, new_t, d, strict=True)]
    return ch.with_keys(keys)


# -------------------------------------------------------------------------------------------------
# frames and seconds
# -------------------------------------------------------------------------------------------------


def snap_to_frames(obj: EditableT, *, frame: float | None = None,
                   on_collision: Literal["error", "keep_first", "keep_last"] = "error") -> EditableT:
    r"""Key times rounded to whole frames.

    Parameters
    ----------
    obj : Curve or Clip
        What to snap.
    frame : float, optional
        The length of one frame in a curve's time unit (default 1; a clip's follows from its fps
        and time unit).
    on_collision : {"error", "keep_first", "keep_last"}, default "error"
        What to do with keys that land on the same frame.

    Returns
    -------
    Curve or Clip
        The snapped value.

    Raises
    ------
    ValueError
        For an unknown ``on_collision``, or keys that collide with ``"error"`` (naming the
        channel).

    Notes
    -----
    Each key time becomes :math:`\mathrm{round}(t / f) f`; handles keep their offsets, so each
    segment keeps its shape moved with its keys (Blender's snap to nearest frame).
    Keys that land on the same frame: ``on_collision`` ``"error"`` (default), ``"keep_first"`` or
    ``"keep_last"``.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> [k.t for k in edit.snap_to_frames(mc.Curve([mc.Key(0.2, 0.0), mc.Key(9.7, 1.0)])).keys]
    [0.0, 10.0]
    """
    from .clip import Clip

    if on_collision not in ("error", "keep_first", "keep_last"):
        raise ValueError(f"on_collision must be error, keep_first or keep_last, got {on_collision!r}")
    if isinstance(obj, Clip):
        fr = 1.0 if obj.time_unit == "frame" else 1.0 / obj.fps
        chans = {}
        for n, ch in obj.channels.items():
            try:
                chans[n] = _snap_channel(ch, fr, on_collision)
            except ValueError as e:
                raise ValueError(f"channel {n}: {e}") from None
        return obj.replace(channels=chans)  # type: ignore[return-value]
    return cast(EditableT, _snap_channel(obj, 1.0 if frame is None else float(frame), on_collision))


def _snap_channel(ch: Any, fr: float, on_collision: str) -> Any:
    from .quaternion import QuaternionCurve

    if not (isinstance(ch, (Curve, QuaternionCurve))):
        return ch
    keys: list[Any] = list(ch.keys)
    snapped = [round(k.t / fr) * fr for k in keys]
    out: list[Any] = []
    for k, t in zip(keys, snapped, strict=True):
        k2 = k.replace(t=float(t)) if isinstance(k, Key) else replace(k, t=float(t))
        if out and out[-1].t == t:
            if on_collision == "error":
                raise ValueError(f"keys at t={out[-1].t:g} and t={k.t:g} snap to the same frame; pass "
                                 "on_collision='keep_first' or 'keep_last'")
            if on_collision == "keep_last":
                out[-1] = k2
            continue
        out.append(k2)
    return ch.with_keys(out) if isinstance(ch, Curve) else replace(ch, keys=tuple(out))


def change_fps(clip: Clip, fps: float, *, keep: Literal["time", "frames"] = "time") -> Clip:
    r"""A clip at a new frame rate.

    Parameters
    ----------
    clip : Clip
        The clip.
    fps : float
        The new frame rate, > 0.
    keep : {"time", "frames"}, default "time"
        What stays: the moments in seconds, or the frame numbers.

    Returns
    -------
    Clip
        The clip at ``fps``.

    Raises
    ------
    ValueError
        For an fps that is not a positive number, or an unknown ``keep``.

    Notes
    -----
    ``keep="time"``: keys stay at the same moments in seconds, so a frame-unit clip's key
    frames scale by :math:`\text{new}/\text{old}` (retimed about 0, handles and slopes with
    them); ``keep="frames"``: keys stay on their frame numbers and the motion plays faster or
    slower. Blender's "Time Stretching" and Maya's "Change time unit (keep keys at current
    frames)" are the two choices.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> clip = mc.Clip({"a": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 1.0)])}, fps=24)
    >>> [k.t for k in edit.change_fps(clip, 48)["a"].keys]
    [0.0, 48.0]
    """
    if not (isinstance(fps, (int, float)) and math.isfinite(fps) and fps > 0):
        raise ValueError(f"fps must be a positive number, got {fps!r}")
    if keep not in ("time", "frames"):
        raise ValueError(f"keep must be time or frames, got {keep!r}")
    r = fps / clip.fps
    if (keep == "time") == (clip.time_unit == "frame"):
        s = r if keep == "time" else 1.0 / r
        # frame clip keeping time: frame numbers scale, easing periods (frames) too;
        # second clip keeping frames: seconds scale by old/new, periods (frames) stay
        ps = r if keep == "time" else 1.0
        clip = clip.replace(channels={n: _affine_channel(ch, s, 0.0, ps) for n, ch in clip.channels.items()})
    return clip.replace(fps=float(fps))


def to_seconds(clip: Clip) -> Clip:
    r"""A frame-unit clip converted to seconds.

    Parameters
    ----------
    clip : Clip
        The clip, in frames (a clip in seconds is returned as it is).

    Returns
    -------
    Clip
        The same motion with times in seconds.

    Notes
    -----
    Times become :math:`t / \mathrm{fps}`; handles' time extents scale with them and slopes
    (derivatives, linear extrapolation) by :math:`\mathrm{fps}`; the curve's values at the same
    moments are unchanged. USD and glTF keep time in seconds (or time codes), Blender and Maya in
    frames.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> clip = mc.Clip({"a": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 1.0)])}, fps=24)
    >>> [k.t for k in edit.to_seconds(clip)["a"].keys]
    [0.0, 1.0]
    """
    if clip.time_unit == "second":
        return clip
    s = 1.0 / clip.fps
    return clip.replace(time_unit="second",
                        channels={n: _affine_channel(ch, s, 0.0, 1.0) for n, ch in clip.channels.items()})


def to_frames(clip: Clip) -> Clip:
    r"""A second-unit clip converted to frames.

    Parameters
    ----------
    clip : Clip
        The clip, in seconds (a clip in frames is returned as it is).

    Returns
    -------
    Clip
        The same motion with times in frames.

    Notes
    -----
    Times become :math:`t\,\mathrm{fps}`; handles and slopes follow (the inverse of
    :func:`to_seconds`).

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> clip = mc.Clip({"a": mc.Curve([mc.Key(0, 0.0), mc.Key(1, 1.0)])}, fps=24, time_unit="second")
    >>> [k.t for k in edit.to_frames(clip)["a"].keys]
    [0.0, 24.0]
    """
    if clip.time_unit == "frame":
        return clip
    s = clip.fps
    return clip.replace(time_unit="frame",
                        channels={n: _affine_channel(ch, s, 0.0, 1.0) for n, ch in clip.channels.items()})


# -------------------------------------------------------------------------------------------------
# bake
# -------------------------------------------------------------------------------------------------


@overload
def bake(obj: Clip, *, step: float = ..., start: float | None = ..., stop: float | None = ...,
         interp: Literal["linear", "auto"] = ..., tangent: str = ...,
         channels: Sequence[str] | None = ...) -> Clip: ...
@overload
def bake(obj: Curve | BSplineCurve, *, step: float = ..., start: float | None = ..., stop: float | None = ...,
         interp: Literal["linear", "auto"] = ..., tangent: str = ...,
         channels: Sequence[str] | None = ...) -> Curve: ...
def bake(obj: Curve | BSplineCurve | Clip, *, step: float = 1.0, start: float | None = None,
         stop: float | None = None, interp: Literal["linear", "auto"] = "linear", tangent: str = "auto_clamped",
         channels: Sequence[str] | None = None) -> Curve | Clip:
    r"""A curve or clip sampled at every ``step`` frames into keys (the ``bake`` verb).

    Parameters
    ----------
    obj : Curve or Clip
        What to bake.
    step : float, default 1.0
        The sampling step, in frames (< 1: sub-frames; a curve's own time unit for a curve).
    start, stop : float, optional
        The window (default the keyed range).
    interp : {"linear", "auto"}, default "linear"
        Linear keys, or bezier keys with ``tangent``.
    tangent : str, default "auto_clamped"
        The automatic tangent mode of ``interp="auto"``.
    channels : sequence of str, optional
        A clip's channels to bake (default all).

    Returns
    -------
    Curve or Clip
        The baked value.

    Raises
    ------
    ValueError
        For an unknown ``interp`` or non-automatic ``tangent``, a ``step`` <= 0, or a window that
        is not finite or ends before it starts.

    Notes
    -----

    ``interp="linear"``: linear keys; ``interp="auto"``: bezier keys with ``tangent`` (an automatic
    mode, by default Blender's ``auto_clamped``). ``start``/``stop`` are frames (for a clip) or
    times (for a curve, where ``step`` is in its time unit too); by default the keyed range.

    The keys are the window's ends, every end time of the original (each channel's first and
    last key, where they fall inside the window) and the multiples of ``step`` between: an end key
    between frames is kept where it is, so the baked curve ends where the original does. Where a
    side cycles, a channel is baked up to its own end key only (the cycle then repeats exactly
    what it repeated); a ``linear`` side whose end key is baked keeps the original's slope.
    Rotation channels are baked as linear (slerp) keys; the extrapolation is kept. Between the
    samples a linear bake is the chord, so its error is at most :math:`h^2 \max|f''|/8` for a
    step :math:`h` (Blender's bake and Maya's bake simulation key every frame the same way).

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> [(k.t, round(k.v, 4)) for k in edit.bake(c, step=5).keys]
    [(0.0, 0.0), (5.0, 0.5), (10.0, 1.0), (15.0, 0.5), (20.0, 0.0)]
    """
    from .clip import Clip

    if interp not in ("linear", "auto"):
        raise ValueError(f"interp must be linear or auto, got {interp!r}")
    if interp == "auto" and tangent not in AUTOMATIC:
        raise ValueError(f"tangent must be an automatic mode ({', '.join(AUTOMATIC)}), got {tangent!r}")
    if not (isinstance(step, (int, float)) and math.isfinite(step) and step > 0):
        raise ValueError(f"step must be > 0, got {step!r}")
    if isinstance(obj, Clip):
        from .analysis import key_range
        from .quaternion import QuaternionCurve

        per = obj.fps if obj.time_unit == "second" else 1.0
        lo, hi = key_range(obj)
        f0 = lo * per if start is None else float(start)
        f1 = hi * per if stop is None else float(stop)
        if not (math.isfinite(f0) and math.isfinite(f1)):
            raise ValueError(f"the bake window must be finite, got {f0!r}..{f1!r}")
        if f1 < f0:
            raise ValueError(f"stop ({f1:g}) is before start ({f0:g})")
        t0 = lo if start is None else float(np.asarray(obj.frames_to_times([f0]))[0])
        t1 = hi if stop is None else float(np.asarray(obj.frames_to_times([f1]))[0])
        grid = np.asarray(obj.frames_to_times(_multiples(f0, f1, step)), dtype=float)
        names = list(channels) if channels else list(obj.channels)
        spans = {n: _bake_span(obj.channels[n], t0, t1) for n in names}
        every = np.unique(np.concatenate([grid, [t0, t1], *(np.array(sp[2]) for sp in spans.values())]))
        vals = obj.sample(every)
        chans = dict(obj.channels)
        for n in names:
            ch = obj.channels[n]
            a, b, ends = spans[n]
            times = _bake_times(grid, a, b, ends)
            idx = np.searchsorted(every, times)
            if isinstance(ch, QuaternionCurve):
                r = obj.names.index(f"{n}.x")
                chans[n] = _bake_quat(ch, times, vals[r:r + 4, idx])
            else:
                chans[n] = _bake_values(ch, times, vals[obj.names.index(n), idx], interp, tangent)
        return obj.replace(channels=chans)
    lo, hi = (float(x) for x in obj.piecewise.domain)
    if isinstance(obj, Curve) and len(obj.keys) == 1:
        hi = lo
    c0 = lo if start is None else float(start)
    c1 = hi if stop is None else float(stop)
    if c1 < c0:
        raise ValueError(f"stop ({c1:g}) is before start ({c0:g})")
    a, b, ends = _bake_span(obj, c0, c1)
    times = _bake_times(_multiples(c0, c1, step), a, b, ends)
    return _bake_values(obj, times, np.asarray(obj(times), dtype=float), interp, tangent)


def _multiples(a: float, b: float, step: float) -> np.ndarray:
    """The multiples of ``step`` in [a, b] (whole frames for step 1)."""
    k0 = math.ceil(a / step - 1e-9)
    k1 = math.floor(b / step + 1e-9)
    return np.arange(k0, k1 + 1, dtype=float) * step if k1 >= k0 else np.zeros(0)


def _bake_span(ch: Any, t0: float, t1: float) -> tuple[float, float, list[float]]:
    """The interval a channel is baked over (the window, cut at the channel's own end keys on a
    side that cycles) and its end key times inside it."""
    keys = getattr(ch, "keys", None)
    if keys is not None and len(keys) and hasattr(keys[0], "t"):
        first, last = float(keys[0].t), float(keys[-1].t)
    else:
        first, last = (float(x) for x in ch.piecewise.domain)
    a = max(t0, first) if ch.pre.cyclic and first < t1 else t0
    b = min(t1, last) if ch.post.cyclic and last > a else t1
    return a, b, [t for t in (first, last) if a <= t <= b]


def _bake_times(grid: np.ndarray, a: float, b: float, ends: list[float]) -> np.ndarray:
    """``a``, ``b``, the end times and the grid strictly between them; a grid time within rounding
    of an end time gives way to it."""
    ends_all = np.unique(np.array([a, b, *ends]))
    inner = grid[(grid > a) & (grid < b)]
    scale = 1e-9 * max(1.0, abs(a), abs(b))
    near = np.any(np.abs(inner[:, None] - ends_all[None, :]) <= scale, axis=1) if len(inner) else np.zeros(0, bool)
    return np.unique(np.concatenate([ends_all, inner[~near]]))


def _bake_values(ch: Any, times: np.ndarray, values: np.ndarray, interp: str, tangent: str) -> Curve:
    if interp == "linear":
        keys = [Key(float(t), float(v), interp="linear", tangent="vector")
                for t, v in zip(times, values, strict=True)]
    else:
        keys = [Key(float(t), float(v), interp="bezier", tangent=tangent)
                for t, v in zip(times, values, strict=True)]
    pre, post = ch.pre, ch.post
    pw = getattr(ch, "piecewise", None)
    if pw is not None:  # a line continues with the original's slope from an end that was baked
        lo, hi = (float(x) for x in pw.domain)
        if pre.mode == "linear" and pre.slope is None and times[0] <= lo:
            pre = Extrapolation("linear", slope=float(pw.pre.slope))
        if post.mode == "linear" and post.slope is None and times[-1] >= hi:
            post = Extrapolation("linear", slope=float(pw.post.slope))
    kw: dict[str, Any] = {"pre": pre, "post": post}
    for name in ("unit", "rotation_order", "meta", "weighted", "frames_per_unit"):
        if getattr(ch, name, None) is not None:
            kw[name] = getattr(ch, name)
    return Curve(keys, **kw)


def _bake_quat(ch: Any, times: np.ndarray, q: np.ndarray) -> Any:
    from .quaternion import QuaternionKey

    q = q / np.linalg.norm(q, axis=0, keepdims=True)
    keys = tuple(QuaternionKey(float(t), (float(q[0, i]), float(q[1, i]), float(q[2, i]), float(q[3, i])),
                              interp="linear") for i, t in enumerate(times))
    return replace(ch, keys=keys)


# -------------------------------------------------------------------------------------------------
# interpolation and tangent modes
# -------------------------------------------------------------------------------------------------


def set_interpolation(curve: Curve, sel: Selection, interp: str, *, easing: str | None = None) -> Curve:
    r"""The selected keys' segments given another interpolation.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys: an index, indices, a slice, a boolean mask, or ``None`` (all).
    interp : str
        ``constant``, ``step_next``, ``linear``, ``bezier`` or an easing family.
    easing : {"auto", "in", "out", "in_out"}, optional
        The easing direction for easing families (default: unchanged).

    Returns
    -------
    Curve
        The curve with the segments changed.

    Raises
    ------
    ValueError
        For an unknown interpolation.

    Notes
    -----
    A key's interpolation is that of the segment it starts (Blender's per-keyframe
    interpolation); the keys and handles are kept, so switching back restores the shape.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> [k.interp for k in edit.set_interpolation(c, [0], "linear").keys]
    ['linear', 'bezier', 'bezier']
    """
    if interp not in INTERPS:
        raise ValueError(f"unknown interp {interp!r}; expected one of {', '.join(INTERPS)}")
    idx = set(select_keys(curve, sel).tolist())
    keys = [k.replace(interp=interp, easing=easing if easing is not None else k.easing) if i in idx else k
            for i, k in enumerate(curve.keys)]
    return curve.with_keys(keys)


def set_tangents(curve: Curve, sel: Selection, mode: str, *, side: str = "both") -> Curve:
    r"""The selected keys given another tangent mode.

    Parameters
    ----------
    curve : Curve
        The curve.
    sel : int, sequence of int, slice, bool array or None
        The keys: an index, indices, a slice, a boolean mask, or ``None`` (all).
    mode : str
        A tangent mode (:class:`~motioncurves.keys.Key`).
    side : {"both", "in", "out"}, default "both"
        The side(s) to change.

    Returns
    -------
    Curve
        The curve with the modes changed.

    Raises
    ------
    ValueError
        For an unknown mode or side.

    Notes
    -----
    Switching to ``free``/``aligned`` keeps the current resolved handles, so the shape does not
    jump (Blender's handle-type change does the same); other modes compute their handles,
    automatic modes from the neighbouring keys.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (insert, delete, transform, snap, bake keys),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (insert key, scale keys, retime, time warp).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> edit.set_tangents(c, 1, "flat").keys[1].tangent
    ('flat', 'flat')
    """
    if mode not in TANGENTS:
        raise ValueError(f"unknown tangent mode {mode!r}; expected one of {', '.join(TANGENTS)}")
    if side not in ("in", "out", "both"):
        raise ValueError(f"side must be in, out or both, got {side!r}")
    hin, hout = curve.handles
    idx = set(select_keys(curve, sel).tolist())
    keys = []
    for i, k in enumerate(curve.keys):
        if i in idx:
            m_in, m_out = k.tangent
            if side in ("in", "both"):
                m_in = mode
            if side in ("out", "both"):
                m_out = mode
            keys.append(k.replace(
                tangent=(m_in, m_out),
                in_handle=(float(hin[i, 0]), float(hin[i, 1])) if m_in in GIVEN_TANGENTS else None,
                out_handle=(float(hout[i, 0]), float(hout[i, 1])) if m_out in GIVEN_TANGENTS else None))
        else:
            keys.append(k)
    return curve.with_keys(keys)



# -------------------------------------------------------------------------------------------------
# the insert and delete verbs (``motioncurves insert``, ``motioncurves delete``)
# -------------------------------------------------------------------------------------------------

#: What :func:`delete` takes: a keyed curve or a clip (the result is of the same kind).
DeleteT = TypeVar("DeleteT", Curve, "Clip")


def _verb_times(times: float | ArrayLike, name: str = "times") -> NDArray[np.float64]:
    from .piecewise import as_times

    ts = as_times(times, name).ravel()
    bad = np.flatnonzero(~np.isfinite(ts))
    if len(bad):
        raise ValueError(f"{name}[{int(bad[0])}] is {float(ts[bad[0]])!r}: key times must be finite")
    return ts


def _channel_names(clip: Clip, channels: Sequence[str] | None) -> list[str]:
    if channels is None:
        return list(clip.channels)
    if isinstance(channels, str):
        raise TypeError(f"channels must be a sequence of channel names, got the string {channels!r} "
                        f"(write channels=[{channels!r}])")
    names = list(channels)
    unknown = [n for n in names if n not in clip.channels]
    if unknown:
        raise ValueError(f"the clip has no channel {unknown[0]!r} (channels: {', '.join(list(clip.channels)[:8])}"
                         f"{', ...' if len(clip.channels) > 8 else ''})")
    return names


def insert(data: EditableT, times: float | ArrayLike, *, channels: Sequence[str] | None = None) -> EditableT:
    r"""Keys at ``times`` without changing the shape: the ``motioncurves insert`` verb.

    Parameters
    ----------
    data : Curve, BSplineCurve, QuaternionCurve or Clip
        One channel, or a clip (every channel, or those of ``channels``, gets the keys).
    times : float or array_like
        The times of the new keys, in the channel's (the clip's) time unit; for frames of a clip
        in seconds, ``clip.frames_to_times(frames)``. A time where a key is already leaves it.
    channels : sequence of str, optional
        A clip's channels to insert into (default all).

    Returns
    -------
    Curve, BSplineCurve, QuaternionCurve or Clip
        The same kind as ``data``, with the keys (a B-spline: with the knots).

    Raises
    ------
    ValueError
        Where a key cannot be inserted without changing the shape (:func:`insert_key`: an easing
        segment, outside the keys of a cycling side, a cubic rotation segment), a time that is
        not finite, or a channel the clip does not have; a clip's message names the channel.
    TypeError
        For times that are not real numbers, ``channels`` given for a single channel, or a
        string for ``channels``.

    Notes
    -----
    Each key is :func:`insert_key`: a Bézier segment :math:`P_0 P_1 P_2 P_3` (weighted) is
    split at the parameter :math:`u^*` where :math:`x(u^*) = t` by de Casteljau's construction,

    .. math::

        P_{i}^{(r)} = (1 - u^*)\,P_i^{(r-1)} + u^* P_{i+1}^{(r-1)}, \qquad
        \text{left} = P_0, P_0^{(1)}, P_0^{(2)}, P_0^{(3)}, \quad
        \text{right} = P_0^{(3)}, P_1^{(2)}, P_2^{(1)}, P_3,

    the same point set as the segment; an unweighted (Hermite) segment at the polynomial's value
    :math:`p(t)` and slope :math:`p'(t)` with handles a third of each half, the same cubic on
    each half. The handles that change, and automatic handles the new key would make their
    modes recompute differently, become explicit, so the curve is the same function of time
    everywhere, extrapolation included (the first and last keys, hence every cycle, stay):
    the tests measure it on :func:`motioncurves.measure.dense_times` to 1e-12. Outside the keys a
    constant or linear side gets a key on its line. Blender's *Insert Keyframe* on an F-curve
    and Maya's *Insert Key* subdivide the same way.

    References
    ----------
    .. [1] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan
       Kaufmann, 2002 (the de Casteljau algorithm, subdivision).
    .. [2] Blender manual, "Graph Editor: Editing" (insert, delete keyframes),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [3] Autodesk Maya help, "Insert Keys tool" (keys added without changing the curve).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit, measure
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)], post="cycle")
    >>> c2 = edit.insert(c, [2.5, 13.0])
    >>> len(c2.keys), measure.deviation(c, c2).value < 1e-12
    (5, True)
    >>> clip = edit.insert(mc.load_example("bouncing_ball"), 5.0)
    >>> [5.0 in clip[name].times for name in clip.channels]
    [True, True, True]
    """
    from .clip import Clip

    ts = _verb_times(times)
    if isinstance(data, Clip):
        chans = dict(data.channels)
        for n in _channel_names(data, channels):
            try:
                chans[n] = insert_keys(chans[n], ts)
            except (ValueError, TypeError) as e:
                raise ValueError(f"channel {n}: {e}") from None
        return data.replace(channels=chans)  # type: ignore[return-value]
    if channels is not None:
        raise TypeError("channels= names a clip's channels; this is a single channel")
    return insert_keys(data, ts)


def _time_selection(curve: Curve, ts: np.ndarray, what: str, strict: bool) -> np.ndarray:
    """A mask of the keys at ``ts`` (within 1e-9 of the key times' scale); a ValueError for a time
    with no key when ``strict``."""
    kt = curve.times
    if not len(ts):
        return np.zeros(len(kt), bool)
    hit = np.isclose(kt[:, None], ts[None, :], rtol=0, atol=1e-9 * max(1.0, float(np.max(np.abs(kt)))))
    missing = ts[~hit.any(axis=0)]
    if strict and len(missing):
        raise ValueError(f"{what}has no key at t={float(missing[0]):g} (keys at "
                         f"{', '.join(f'{x:g}' for x in kt[:8])}{', ...' if len(kt) > 8 else ''})")
    return np.asarray(hit.any(axis=1))


def _delete_curve(curve: Curve, sel: np.ndarray, refit: bool, keep_smooth: bool, what: str) -> tuple[Curve, Deviation]:
    from .measure import Deviation, deviation

    if not sel.any():
        return curve, Deviation(0.0, float(curve.times[0]), 0)
    if sel.all():
        raise ValueError(f"{what}cannot delete every key: a curve needs at least one key")
    new, _ = delete_keys(curve, sel, refit=refit, keep_smooth=keep_smooth)
    return new, deviation(curve, new)


@overload
def delete(data: DeleteT, keys: Selection = ..., *, times: float | ArrayLike | None = ...,
           channels: Sequence[str] | None = ..., refit: bool = ..., keep_smooth: bool = ...,
           full_output: Literal[False] = ...) -> DeleteT: ...
@overload
def delete(data: Curve, keys: Selection = ..., *, times: float | ArrayLike | None = ...,
           channels: Sequence[str] | None = ..., refit: bool = ..., keep_smooth: bool = ...,
           full_output: Literal[True]) -> tuple[Curve, Deviation]: ...
@overload
def delete(data: Clip, keys: Selection = ..., *, times: float | ArrayLike | None = ...,
           channels: Sequence[str] | None = ..., refit: bool = ..., keep_smooth: bool = ...,
           full_output: Literal[True]) -> tuple[Clip, dict[str, Deviation]]: ...
def delete(data: Curve | Clip, keys: Selection = None, *, times: float | ArrayLike | None = None,
           channels: Sequence[str] | None = None, refit: bool = True, keep_smooth: bool = True,
           full_output: bool = False) -> Any:
    r"""Delete keys, refitting the neighbouring handles to keep the shape: the ``motioncurves delete`` verb.

    Parameters
    ----------
    data : Curve or Clip
        A keyed curve, or a clip (its keyed channels, or those of ``channels``).
    keys : int, sequence of int, slice, bool array or None
        The keys by index (each channel's own indices for a clip; negative from the end).
    times : float or array_like, optional
        The keys by time (the channel's, the clip's time unit), instead of or beside ``keys``.
        A clip's channel without a key at a time is left alone unless ``channels`` names it.
    channels : sequence of str, optional
        A clip's channels (default its keyed ``Curve`` channels).
    refit : bool, default True
        Refit the handles that face each gap to the old curve (least squares); ``False`` only
        removes the keys (automatic handles recompute over the new neighbours, as Blender's and
        Maya's *Delete* do).
    keep_smooth : bool, default True
        A surviving smooth key keeps its handle direction (only lengths are refitted).
    full_output : bool, default False
        Also return the deviation from the old curve, measured.

    Returns
    -------
    deleted : Curve or Clip
        The same kind as ``data``.
    deviation : Deviation or dict of str to Deviation
        Only with ``full_output``: :func:`motioncurves.measure.deviation` of the new curve from
        the old (per changed channel of a clip), on the dense grid, extrapolation included.

    Raises
    ------
    ValueError
        Neither ``keys`` nor ``times`` given, a time with no key (a curve, or a named channel),
        an index out of range, every key of a channel selected, a named channel that is not a
        keyed curve, or (a clip) no key matched at all; a clip's message names the channel.
    TypeError
        ``channels`` given for a single curve, or keys/times that are not numbers.

    Notes
    -----
    Each run of deleted keys between surviving keys :math:`a < b` becomes one segment. With
    ``refit`` its two facing handles :math:`h_a^{out}, h_b^{in}` minimise

    .. math::

        \sum_j \bigl(y(t_j) - f(t_j)\bigr)^2

    over samples :math:`t_j` of the gap, :math:`f` the old curve and :math:`y` the bridging
    segment: a linear least-squares problem in the two slopes for an unweighted (Hermite)
    segment, a bounded nonlinear one in the handle lengths (and heights of free handles) for a
    weighted Bézier segment (``scipy.optimize.least_squares``, time extents kept inside the gap
    so time never runs backwards); see :func:`delete_keys`. What cannot be kept is reported,
    not hidden: ``full_output`` gives the measured deviation.

    Before refitting, a gap of Bézier segments is merged exactly where the deleted keys split
    one Bézier (de Casteljau reversed: a split at :math:`u` leaves the halves' outer handles
    :math:`u (P_1 - P_0)` and :math:`(1 - u)(P_2 - P_3)` and the middle handles in the ratio
    :math:`u : (1 - u)`); the merge is kept only when it is the old curve over the gap to
    :math:`10^{-12}` of its scale. Deleting the last keys of a ``linear`` post extrapolation
    gives the new last key a Bézier out-handle along the old curve's line when that keeps the
    extrapolation better. So deleting keys that :func:`insert` added gives the old curve back
    to rounding, extrapolation included, wherever insert kept the shape (on Bézier, linear and
    step segments, and keys past the ends); anywhere else (deleting keys the curve was keyed
    with, or a gap of easing segments) the gap is a least-squares refit, and the deviation
    ``full_output`` returns is what it changed.

    References
    ----------
    .. [1] Blender manual, "Graph Editor: Editing" (delete keyframes; *Decimate* refits),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/editing.html
    .. [2] Autodesk Maya help, "Graph Editor" (delete keys).
    .. [3] Schneider, P. J., "An algorithm for automatically fitting digitized curves", in
       *Graphics Gems*, Academic Press, 1990, pp. 612-626 (least-squares handle lengths).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import edit
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])
    >>> busy = edit.insert(c, [4.0, 15.0])
    >>> back, dev = edit.delete(busy, times=[4.0, 15.0], full_output=True)
    >>> len(back.keys), dev.value < 1e-9
    (3, True)
    >>> len(edit.delete(c, 1, refit=False).keys)
    2
    """
    from .clip import Clip

    if keys is None and times is None:
        raise ValueError("say which keys to delete: keys= (indices, a slice or a boolean mask) or times=")
    ts = None if times is None else _verb_times(times)
    if not isinstance(data, Clip):
        if channels is not None:
            raise TypeError("channels= names a clip's channels; this is a single curve")
        if not isinstance(data, Curve):
            raise TypeError(f"delete works on a keyed Curve or a Clip, got a {type(data).__name__}")
        sel = np.zeros(len(data.keys), bool)
        if keys is not None:
            sel[select_keys(data, keys)] = True
        if ts is not None:
            sel |= _time_selection(data, ts, "the curve ", True)
        new, dev = _delete_curve(data, sel, refit, keep_smooth, "")
        return (new, dev) if full_output else new
    named = channels is not None
    names = _channel_names(data, channels)
    chans = dict(data.channels)
    devs: dict[str, Deviation] = {}
    for n in names:
        ch = chans[n]
        if not isinstance(ch, Curve):
            if named:
                raise ValueError(f"channel {n} has no keys to delete (it is a {type(ch).__name__})")
            continue
        sel = np.zeros(len(ch.keys), bool)
        try:
            if keys is not None:
                sel[select_keys(ch, keys)] = True
            if ts is not None:
                sel |= _time_selection(ch, ts, "", named)
            if sel.any():
                chans[n], devs[n] = _delete_curve(ch, sel, refit, keep_smooth, "")
        except ValueError as e:
            raise ValueError(f"channel {n}: {e}") from None
    if not devs:
        raise ValueError("no key matched: nothing to delete")
    out = data.replace(channels=chans)
    return (out, devs) if full_output else out

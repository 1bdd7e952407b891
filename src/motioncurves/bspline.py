"""B-spline channels: a knot vector, control values and a degree, evaluated through exact
conversion to the engine's polynomial segments.

A channel ``{"bspline": {"degree": k, "knots": [...], "control": [...]}}`` is the spline
``sum_i c_i B_{i,k}(t)`` with scipy's conventions (:class:`scipy.interpolate.BSpline`): the full
knot vector ``t`` (non-decreasing, ``len(knots) == len(control) + k + 1``), any degree from 0,
uniform or not, clamped (end knots of multiplicity ``k + 1``) or not. The curve is defined on the
base interval ``[knots[k], knots[n]]`` (``n = len(control)``); outside it the channel's ``pre`` and
``post`` extrapolation apply. At a knot where the curve jumps (degree 0, or a knot of multiplicity
``k + 1``) it takes the value from the right, as scipy does (and as the engine's segments do).

* :func:`bspline_to_pieces` converts exactly to polynomial pieces over the distinct knot intervals
  inside the base interval (rows lowest power first in ``t - breaks[i]``): the Taylor coefficients
  from de Boor evaluations of the derivatives at each interval's left end (the right-hand
  polynomial), as scipy's ``PPoly.from_spline`` gives them, computed in numpy alone. The engine
  evaluates those pieces, so "de Boor evaluation" is this exact conversion.
* :func:`insert_knot` is Boehm's knot insertion: the same curve with one more knot.
* :func:`from_pieces` is the reverse conversion: piecewise polynomials (for example a natural
  cubic spline compiled from keys) to the B-spline with a knot at every breakpoint, its
  multiplicity given by the continuity there (``degree - r`` for a C^r join, at least 1), the
  control values from the polar form (blossom) of the pieces. A C2 keyed cubic curve becomes a
  cubic B-spline with simple interior knots; ``bspline_to_pieces`` brings it back.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property
from math import comb, factorial
from typing import TYPE_CHECKING, Any, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import shown
from .extrapolation import MODE_CODES, SEAM_CODES, Extrapolation

if TYPE_CHECKING:
    from scipy.interpolate import BSpline

    from .curve import Curve
    from .piecewise import ArrayTimes, Piecewise, ScalarTime

__all__ = ["BSplineCurve", "bspline_to_pieces", "insert_knot", "from_pieces", "from_curve"]

_HOLD = Extrapolation()


# -- validation ---------------------------------------------------------------------------------


def _validate(knots: object, control: object, degree: object,
              names: tuple[str, str, str] = ("knots", "control", "degree")) -> tuple[np.ndarray, np.ndarray, int]:
    """Checked (knots, control, degree) as float arrays; ValueError naming the field and index (by the
    names the caller used: scipy's ``t``, ``c``, ``k`` where given so)."""
    nt, nc, nd = names
    if isinstance(degree, bool) or not isinstance(degree, int | np.integer):
        raise ValueError(f"{nd} must be an integer >= 0, got {shown(degree)}")
    k = int(degree)
    if k < 0:
        raise ValueError(f"{nd} must be an integer >= 0, got {k}")
    t = np.asarray(knots, dtype=float)
    c = np.asarray(control, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"{nt} must be a flat list of numbers, got shape {t.shape}")
    if c.ndim != 1:
        raise ValueError(f"{nc} must be a flat list of numbers, got shape {c.shape}")
    if len(c) < k + 1:
        raise ValueError(f"{nc}: a degree {k} B-spline needs at least {k + 1} control values, "
                         f"got {len(c)}")
    if len(t) != len(c) + k + 1:
        raise ValueError(
            f"{nt}: a degree {k} B-spline with {len(c)} control values needs len(control) + degree + 1 = "
            f"{len(c) + k + 1} knots, got {len(t)}"
        )
    bad = np.flatnonzero(~np.isfinite(t))
    if len(bad):
        raise ValueError(f"{nt}[{bad[0]}] is {float(t[bad[0]])!r}: knots must be finite")
    bad = np.flatnonzero(~np.isfinite(c))
    if len(bad):
        raise ValueError(f"{nc}[{bad[0]}] is {float(c[bad[0]])!r}: control values must be finite")
    bad = np.flatnonzero(np.diff(t) < 0)
    if len(bad):
        i = int(bad[0]) + 1
        raise ValueError(f"{nt}[{i}] = {float(t[i])!r} is unsorted: knots must be non-decreasing "
                         f"(previous {float(t[i - 1])!r})")
    n = len(c)
    if not t[k] < t[n]:
        raise ValueError(
            f"{nt}: the base interval [{nt}[{k}], {nt}[{n}]] = [{float(t[k])!r}, {float(t[n])!r}] is empty"
        )
    # multiplicity above k + 1 would make some basis functions vanish identically
    start = np.flatnonzero(np.concatenate([[True], np.diff(t) > 0]))
    mult = np.diff(np.concatenate([start, [len(t)]]))
    bad = np.flatnonzero(mult > k + 1)
    if len(bad):
        i = int(start[bad[0]])
        raise ValueError(
            f"{nt}[{i}] = {float(t[i])!r} has multiplicity {int(mult[bad[0]])}: "
            f"at most degree + 1 = {k + 1} allowed"
        )
    return t, c, k


# -- exact conversion ---------------------------------------------------------------------------


def bspline_to_pieces(knots: ArrayLike, control: ArrayLike, degree: int) -> tuple[np.ndarray, np.ndarray]:
    r"""Exact polynomial pieces of a B-spline over its base interval ``[knots[k], knots[n]]``.

    Parameters
    ----------
    knots : array_like
        scipy's full knot vector :math:`t_0 \le \dots \le t_{n+k}`.
    control : array_like
        The n control values :math:`c_i`.
    degree : int
        The degree :math:`k`.

    Returns
    -------
    breaks : numpy.ndarray
        The distinct knots inside the base interval, strictly increasing.
    coef : numpy.ndarray
        Shape (n_pieces, degree + 1): per interval the coefficients in
        :math:`(t - \mathrm{breaks}_i)`, lowest power first.

    Raises
    ------
    ValueError
        When a knot interval is too short to convert in float64 (the message names it).

    Notes
    -----
    The spline is :math:`s(t) = \sum_i c_i B_{i,k}(t)` (Cox-de Boor recursion). On each interval
    the row holds the Taylor coefficients :math:`s^{(j)}(\mathrm{breaks}_i^+)/j!`, from de Boor
    evaluations of the derivatives at the interval's left end (what scipy's
    ``PPoly.from_spline`` gives, reordered, zero-length intervals dropped), so each row is the
    right-hand polynomial at a knot where the spline jumps. Exact up to rounding; computed in
    numpy alone, all intervals at once: the m-th derivative is the degree :math:`k - m` spline
    with control values
    :math:`c^{(m)}_i = (k - m + 1) (c^{(m-1)}_i - c^{(m-1)}_{i-1}) / (t_{i+k-m+1} - t_i)`
    (0 over an empty span), evaluated at the interval's left knot by de Boor's triangle.

    References
    ----------
    .. [1] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001.
    .. [2] Piegl, L. and W. Tiller, *The NURBS Book*, 2nd ed., Springer, 1997 (knot insertion,
       section 5.2).
    .. [3] SciPy, ``scipy.interpolate.BSpline`` and ``PPoly.from_spline``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.BSpline.html

    Examples
    --------
    >>> from motioncurves.bspline import bspline_to_pieces
    >>> breaks, coef = bspline_to_pieces([0, 0, 0, 0, 1, 2, 2, 2, 2], [0, 1, 3, 2, 0], 3)
    >>> breaks
    array([0., 1., 2.])
    >>> coef
    array([[ 0.  ,  3.  ,  0.  , -0.75],
           [ 2.25,  0.75, -2.25, -0.75]])
    """
    t, c, k = _validate(knots, control, degree)
    n = len(c)
    j = np.arange(k, n)
    j = j[t[j + 1] > t[j]]
    breaks = np.concatenate([t[j], [t[n]]])
    x = t[j]
    coef = np.empty((len(j), k + 1))
    deriv = c  # control values of the m-th derivative, indexed as c (entries below m unused)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for m in range(k + 1):
            p = k - m  # degree of the m-th derivative
            if m:
                ii = np.arange(m, n)
                span = t[ii + p + 1] - t[ii]
                nxt = np.zeros(n)
                nxt[m:] = np.where(span > 0, (p + 1) * (deriv[ii] - deriv[ii - 1]) / span, 0.0)
                deriv = nxt
            # de Boor at x in [t_j, t_{j+1}): d_r = deriv[j - p + r], r = 0..p
            dd = deriv[j[:, None] - p + np.arange(p + 1)[None, :]]
            for level in range(1, p + 1):
                for r in range(p, level - 1, -1):
                    left = t[j - p + r]
                    right = t[j + 1 + r - level]
                    alpha = (x - left) / (right - left)
                    dd[:, r] = (1.0 - alpha) * dd[:, r - 1] + alpha * dd[:, r]
            coef[:, m] = dd[:, p] / factorial(m)
    bad = np.flatnonzero(~np.all(np.isfinite(coef), axis=1))
    if len(bad):
        i = int(bad[0])
        raise ValueError(f"knots: the interval [{float(breaks[i])!r}, {float(breaks[i + 1])!r}] is too short "
                         "for its polynomial piece to be represented in floating point")
    return breaks, coef


def _elementary_symmetric(u: np.ndarray) -> np.ndarray:
    """Rows of e_0..e_k of the k arguments in each row of ``u`` (shape (m, k)) -> (m, k + 1)."""
    m, k = u.shape
    e = np.zeros((m, k + 1))
    e[:, 0] = 1.0
    for i in range(k):
        e[:, 1:] = e[:, 1:] + u[:, i : i + 1] * e[:, :-1]
    return e


def _blossom(coef: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Polar form of each row's polynomial (lowest power first, degree k) at the k arguments of ``u``."""
    k = u.shape[1]
    e = _elementary_symmetric(u)
    w = np.array([1.0 / comb(k, p) for p in range(k + 1)])
    return np.asarray(np.sum(coef[:, : k + 1] * e * w, axis=1), dtype=float)


def _continuity_orders(breaks: np.ndarray, coef: np.ndarray, k: int, tol: float) -> np.ndarray:
    """For each interior breakpoint the number r of derivatives 0..r-1 that match (k + 1: same polynomial)."""
    h = np.diff(breaks)
    if len(h) < 2:
        return np.zeros(0, dtype=int)
    left_c, hl = coef[:-1], h[:-1]
    right_c = coef[1:]
    hloc = np.minimum(h[:-1], h[1:])
    vals = np.concatenate([coef[:, 0], [np.sum(coef[-1] * h[-1] ** np.arange(k + 1))]])
    vscale = max(float(np.max(np.abs(vals))), float(np.ptp(vals)), np.finfo(float).tiny)
    orders = np.full(len(hl), k + 1)
    still = np.ones(len(hl), dtype=bool)
    for r in range(k + 1):
        p = np.arange(r, k + 1)
        fall = np.array([factorial(q) / factorial(q - r) for q in p])
        left = np.sum(left_c[:, r:] * fall * hl[:, None] ** (p - r), axis=1)
        right = right_c[:, r] * factorial(r)
        scale = np.maximum(np.abs(left), np.abs(right)) + vscale * factorial(r) / hloc**r
        ok = np.abs(left - right) <= tol * scale
        newly_broken = still & ~ok
        orders[newly_broken] = r
        still &= ok
    return orders


def from_pieces(
    breaks: ArrayLike,
    coef: ArrayLike,
    degree: int = 3,
    *,
    tol: float = 1e-9,
    pre: Extrapolation | str = _HOLD,
    post: Extrapolation | str = _HOLD,
    unit: str | None = None,
    meta: Mapping[str, Any] | None = None,
) -> BSplineCurve:
    r"""The B-spline of a degree equal to given piecewise polynomials (the reverse of :func:`bspline_to_pieces`).

    Parameters
    ----------
    breaks : array_like
        Strictly increasing breakpoints, at least 2.
    coef : array_like
        One row per piece, coefficients in ``t - breaks[i]`` lowest power first; columns beyond
        ``degree`` must be zero.
    degree : int, default 3
        The B-spline's degree.
    tol : float, default 1e-9
        Relative tolerance of the continuity detection at each breakpoint.
    pre, post : Extrapolation or str, default "constant"
        The result's extrapolation.
    unit : str, optional
        The result's value unit.
    meta : mapping, optional
        The result's metadata.

    Returns
    -------
    BSplineCurve
        Clamped, with a knot at every breakpoint.

    Raises
    ------
    ValueError
        For a negative degree, breakpoints not finite or not increasing, a ``coef`` of the wrong
        shape, non-zero coefficients above ``degree``, or pieces that are not a spline of that
        degree with knots at the breakpoints.

    Notes
    -----

    Every breakpoint becomes a knot; its multiplicity is ``degree - r`` where the pieces join with
    C^r continuity there (detected to ``tol`` relative to the derivative's size), at least 1 (so
    the breakpoints survive a round trip) and ``degree + 1`` where the value jumps; the end knots
    have multiplicity ``degree + 1`` (clamped). The control values are the blossoms of the pieces
    at the knots (de Boor-Fix), exact for any function of that spline space. Columns of ``coef``
    beyond ``degree`` must be zero (ValueError otherwise).

    A degree-:math:`k` spline with a knot of multiplicity :math:`m` is :math:`C^{k-m}` there, so
    the multiplicity :math:`k - r` keeps exactly the :math:`C^r` join the pieces have; the
    control value :math:`c_i` is the blossom (polar form) of the piece over
    :math:`[t_i, t_{i+k+1}]` at :math:`(t_{i+1}, \dots, t_{i+k})`.

    References
    ----------
    .. [1] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001.
    .. [2] Piegl, L. and W. Tiller, *The NURBS Book*, 2nd ed., Springer, 1997 (knot insertion,
       section 5.2).
    .. [3] SciPy, ``scipy.interpolate.BSpline`` and ``PPoly.from_spline``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.BSpline.html

    Examples
    --------
    >>> from motioncurves.bspline import bspline_to_pieces, from_pieces
    >>> breaks, coef = bspline_to_pieces([0, 0, 0, 0, 1, 2, 2, 2, 2], [0, 1, 3, 2, 0], 3)
    >>> b = from_pieces(breaks, coef)
    >>> b.knots, b.control
    ((0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0), (0.0, 1.0, 3.0, 2.0, 0.0))
    """
    b = np.asarray(breaks, dtype=float)
    c = np.atleast_2d(np.asarray(coef, dtype=float))
    if isinstance(degree, bool) or not isinstance(degree, int | np.integer) or degree < 0:
        raise ValueError(f"degree must be an integer >= 0, got {shown(degree)}")
    k = int(degree)
    if b.ndim != 1 or len(b) < 2:
        raise ValueError(f"breaks must be a 1-D array of at least 2 breakpoints, got shape {b.shape}")
    if c.shape[0] != len(b) - 1:
        raise ValueError(f"coef must have one row per piece ({len(b) - 1}), got shape {c.shape}")
    if not np.all(np.isfinite(b)) or not np.all(np.isfinite(c)):
        raise ValueError("breaks and coef must be finite")
    bad = np.flatnonzero(np.diff(b) <= 0)
    if len(bad):
        raise ValueError(f"breaks[{bad[0] + 1}] = {float(b[bad[0] + 1])!r}: breakpoints must be strictly "
                         "increasing")
    if c.shape[1] > k + 1:
        extra = c[:, k + 1 :]
        if np.any(np.abs(extra) > 0):
            s, p = np.argwhere(np.abs(extra) > 0)[0]
            raise ValueError(f"coef[{s}, {p + k + 1}] = {float(extra[s, p])!r}: a degree {k} B-spline needs "
                             f"zero coefficients above power {k}")
        c = c[:, : k + 1]
    elif c.shape[1] < k + 1:
        c = np.pad(c, ((0, 0), (0, k + 1 - c.shape[1])))
    orders = _continuity_orders(b, c, k, tol)
    mult = np.clip(k + 1 - orders, 1, k + 1)
    knots = np.concatenate([np.full(k + 1, b[0]), np.repeat(b[1:-1], mult), np.full(k + 1, b[-1])])
    n = len(knots) - k - 1
    # For control i pick a non-empty knot interval m in [i, i + k] (nearest the middle) and its piece.
    piece_of = np.searchsorted(b, knots, side="right") - 1  # piece starting at knots[m] (if non-empty)
    nonempty = knots[1:] > knots[:-1]
    cand = np.arange(n)[:, None] + np.arange(k + 1)[None, :]
    valid = nonempty[cand]
    dist = np.where(valid, np.abs(cand - (np.arange(n)[:, None] + k / 2.0)), np.inf)
    m = cand[np.arange(n), np.argmin(dist, axis=1)]
    j = np.clip(piece_of[m], 0, len(b) - 2)
    u = knots[np.arange(n)[:, None] + 1 + np.arange(k)[None, :]] - b[j][:, None]
    control = _blossom(c[j], u)
    # the pieces must lie in the spline space chosen: check the values back at three points per piece
    got_b, got_c = bspline_to_pieces(knots, control, k)
    x = np.concatenate([b[:-1], 0.5 * (b[:-1] + b[1:]), b[1:]])
    seg = np.tile(np.arange(len(b) - 1), 3)
    want = np.polynomial.polynomial.polyval(x - b[seg], c[seg].T, tensor=False)
    have = np.polynomial.polynomial.polyval(x - got_b[seg], got_c[seg].T, tensor=False)
    vscale = max(float(np.max(np.abs(want))), float(np.ptp(want)), 1e-300)
    if not np.max(np.abs(have - want)) <= max(1e3 * tol, 1e-9) * vscale:
        raise ValueError(f"the pieces are not a degree {k} spline with knots at the breakpoints (continuity "
                         "detection failed: raise tol or check the coefficients)")
    return BSplineCurve(k, tuple(knots.tolist()), tuple(control.tolist()), pre=Extrapolation.of(pre),
                        post=Extrapolation.of(post), unit=unit, meta=meta)


def from_curve(curve: Curve, degree: int = 3, *, tol: float = 1e-9) -> BSplineCurve:
    """A keyed curve whose segments are all polynomials, as the equal B-spline.

    Parameters
    ----------
    curve : Curve
        A keyed :class:`~motioncurves.curve.Curve` compiled to polynomial segments only (natural
        keys, Hermite/unweighted or third-length handles, linear, constant keys).
    degree : int, default 3
        The B-spline's degree (at least the pieces' degree).
    tol : float, default 1e-9
        Relative tolerance of the continuity detection (:func:`from_pieces`).

    Returns
    -------
    BSplineCurve
        The same curve on the keyed range; extrapolation, unit and meta kept.

    Raises
    ------
    ValueError
        For Bézier or easing segments, ``step_next`` segments, or a curve that jumps at its first
        or last key.

    Notes
    -----
    A :math:`C^2` keyed cubic curve (``natural`` keys) becomes a cubic B-spline with simple
    interior knots, and :func:`bspline_to_pieces` brings it back; a :math:`C^1` Hermite join
    becomes a double knot, a :math:`C^0` one a triple knot. Blender and Maya have no B-spline
    channels: this is how a keyed curve's smoothness shows as knot multiplicities.

    References
    ----------
    .. [1] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001.
    .. [2] Piegl, L. and W. Tiller, *The NURBS Book*, 2nd ed., Springer, 1997 (knot insertion,
       section 5.2).
    .. [3] SciPy, ``scipy.interpolate.BSpline`` and ``PPoly.from_spline``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.BSpline.html

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.bspline import from_curve
    >>> curve = mc.Curve([mc.Key(0, 0.0, tangent="natural"), mc.Key(1, 2.0, tangent="natural"),
    ...                   mc.Key(3, 1.0, tangent="natural")])
    >>> b = from_curve(curve)
    >>> b.knots  # C2 at t = 1: a simple knot
    (0.0, 0.0, 0.0, 0.0, 1.0, 3.0, 3.0, 3.0, 3.0)
    >>> t = np.linspace(0, 3, 13)
    >>> np.allclose(b(t), curve(t))
    True
    """
    pw = curve.piecewise
    if not pw.is_polynomial:
        raise ValueError("only curves compiled to polynomial segments convert to B-splines "
                         "(weighted bezier segments with handles other than a third, easing segments do not)")
    if pw.knot_values is not None:
        raise ValueError("step_next segments do not convert to B-splines")
    keys = curve.keys
    first = float(pw.coef[0, 0])
    h = pw.breaks[-1] - pw.breaks[-2]
    last = float(np.polynomial.polynomial.polyval(h, pw.coef[-1]))
    scale = tol * max(float(np.ptp(pw.coef[:, 0])), abs(first), abs(last), 1.0)
    if abs(keys[0].value_in - first) > scale or abs(keys[-1].v - last) > scale:
        raise ValueError("the curve jumps at its first or last key (a dual-valued end key, or constant "
                         "interpolation into the last key): a B-spline cannot jump at the ends of its base "
                         "interval")
    return from_pieces(pw.breaks, pw.coef, degree, tol=tol, pre=curve.pre, post=curve.post,
                       unit=curve.unit, meta=curve.meta)


# -- knot insertion -----------------------------------------------------------------------------


def _boehm(t: np.ndarray, c: np.ndarray, k: int, x: float) -> tuple[np.ndarray, np.ndarray]:
    """Insert x once (Boehm 1980): Q_i = a_i P_i + (1 - a_i) P_{i-1}, a_i = (x - t_i) / (t_{i+k} - t_i)."""
    n = len(c)
    ell = int(np.searchsorted(t, x, side="right")) - 1
    ell = min(ell, n - 1)
    while t[ell] == t[ell + 1]:  # x at the right end of the base interval: its last non-empty span
        ell -= 1
    i = np.arange(n + 1)
    alpha = np.zeros(n + 1)
    alpha[i <= ell - k] = 1.0
    mid = (i >= ell - k + 1) & (i <= ell)
    im = i[mid]
    alpha[mid] = (x - t[im]) / (t[im + k] - t[im])
    p_i = np.concatenate([c, [0.0]])
    p_im1 = np.concatenate([[0.0], c])
    q = alpha * p_i + (1.0 - alpha) * p_im1
    return np.insert(t, ell + 1, x), q


def insert_knot(curve: BSplineCurve, x: float, times: int = 1) -> BSplineCurve:
    r"""The same curve with the knot ``x`` inserted ``times`` times (Boehm's algorithm).

    Parameters
    ----------
    curve : BSplineCurve
        The spline.
    x : float
        The new knot, in the base interval.
    times : int, default 1
        How many times to insert it.

    Returns
    -------
    BSplineCurve
        The same curve (to rounding, about 1e-15 relative) with ``times`` more knots and control
        values.

    Raises
    ------
    ValueError
        For ``times`` < 1, ``x`` outside the base interval, or a resulting multiplicity above
        ``degree + 1``.

    Notes
    -----
    With :math:`x \in [t_\ell, t_{\ell+1})`, the new control values are
    :math:`Q_i = (1 - a_i) c_{i-1} + a_i c_i`, :math:`a_i = (x - t_i)/(t_{i+k} - t_i)` for
    :math:`\ell - k + 1 \le i \le \ell`, :math:`Q_i = c_i` before and :math:`Q_i = c_{i-1}` after.
    Each insertion lowers the continuity at :math:`x` by one order without changing the curve;
    :math:`k` insertions make :math:`x` a point where the curve could be split.

    References
    ----------
    .. [1] Boehm, W., "Inserting new knots into B-spline curves", *Computer-Aided Design* 12(4),
       pp. 199-201, 1980.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001.
    .. [5] Piegl, L. and W. Tiller, *The NURBS Book*, 2nd ed., Springer, 1997 (knot insertion,
       section 5.2).
    .. [6] SciPy, ``scipy.interpolate.BSpline`` and ``PPoly.from_spline``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.BSpline.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.bspline import insert_knot
    >>> from motioncurves.bspline import BSplineCurve
    >>> knots, control = [0, 0, 0, 0, 1, 2, 2, 2, 2], [0, 1, 3, 2, 0]
    >>> b = BSplineCurve(3, knots, control)
    >>> b2 = insert_knot(b, 0.5)
    >>> b2.knots
    (0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 2.0, 2.0, 2.0, 2.0)
    >>> t = np.linspace(0, 2, 9)
    >>> np.allclose(b2(t), b(t))
    True
    """
    t = np.asarray(curve.knots, dtype=float)
    c = np.asarray(curve.control, dtype=float)
    k = curve.degree
    x = float(x)
    if isinstance(times, bool) or int(times) != times or times < 1:
        raise ValueError(f"times must be an integer >= 1, got {times!r}")
    lo, hi = curve.domain
    if not (np.isfinite(x) and lo <= x <= hi):
        raise ValueError(f"x = {shown(x)} must lie in the base interval [{lo!r}, {hi!r}]")
    have = int(np.sum(t == x))
    if have + times > k + 1:
        raise ValueError(f"x = {shown(x)} already has multiplicity {have}: inserting it {times} more time(s) "
                         f"exceeds degree + 1 = {k + 1}")
    for _ in range(int(times)):
        t, c = _boehm(t, c, k, x)
    return replace(curve, knots=tuple(t.tolist()), control=tuple(c.tolist()))


# -- the channel --------------------------------------------------------------------------------


@dataclass(frozen=True, init=False)
class BSplineCurve:
    r"""A B-spline channel (see the module docstring): immutable, validated on construction.

    ``knots`` is scipy's full knot vector, ``control`` the control values; both are stored as
    tuples of floats. ``pre``/``post`` extrapolate outside the base interval
    ``[knots[degree], knots[len(control)]]`` as for keyed curves, from the spline's end values and
    end slopes (``linear`` without an explicit slope continues the end tangent). ``piecewise`` is
    the compiled single-channel engine table (POLY segments) and calling the curve evaluates it.

    Parameters
    ----------
    degree : int
        The degree :math:`k \ge 0`.
    knots : sequence of float
        scipy's full knot vector :math:`t_0 \le \dots \le t_{n+k}`, finite,
        ``len(knots) == len(control) + degree + 1``.
    control : sequence of float
        The :math:`n \ge k + 1` control values :math:`c_i`.
    pre, post : Extrapolation or str, default "constant"
        Extrapolation outside the base interval :math:`[t_k, t_n]`.
    unit : str, optional
        The value's unit.
    meta : mapping, optional
        Free metadata.
    t, c, k : optional, keyword only
        scipy's names for ``knots``, ``control`` and ``degree``:
        ``BSplineCurve(t=knots, c=control, k=degree)`` reads as ``scipy.interpolate.BSpline(t, c, k)``.
        Each field is given one way or the other.

    Raises
    ------
    ValueError
        For knots, control values or a degree that do not make a B-spline (the message names the
        field and index).
    TypeError
        For a field given both ways (``degree`` and ``k``, ...) or not at all.

    Notes
    -----
    The channel is :math:`s(t) = \sum_{i=0}^{n-1} c_i B_{i,k}(t)` with the Cox-de Boor basis

    .. math::
        B_{i,0}(t) = [t_i \le t < t_{i+1}],

        B_{i,k}(t) = \frac{t - t_i}{t_{i+k} - t_i} B_{i,k-1}(t)
                   + \frac{t_{i+k+1} - t}{t_{i+k+1} - t_{i+1}} B_{i+1,k-1}(t),

    scipy's conventions (``scipy.interpolate.BSpline(t, c, k)``, here in the order degree, knots,
    control). A knot of multiplicity :math:`m` makes the curve :math:`C^{k-m}` there (a jump at
    :math:`m = k + 1`, where it takes the value from the right, as scipy does). It is evaluated
    through its exact conversion to polynomial pieces (:func:`bspline_to_pieces`). Blender and
    Maya have no B-spline channels; writers fit them (:func:`from_curve` goes the other way).

    References
    ----------
    .. [1] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001.
    .. [2] SciPy, ``scipy.interpolate.BSpline``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.BSpline.html

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import BSpline
    >>> from motioncurves.bspline import BSplineCurve
    >>> b = BSplineCurve(3, [0, 0, 0, 0, 1, 2, 2, 2, 2], [0, 1, 3, 2, 0], post="linear")
    >>> t = np.linspace(0, 2, 5)
    >>> b(t)
    array([0.     , 1.40625, 2.25   , 1.96875, 0.     ])
    >>> np.allclose(b(t), BSpline(np.array(b.knots), np.array(b.control), 3)(t))
    True
    >>> b(3.0)  # the end tangent continued
    -6.0
    >>> BSplineCurve(t=b.knots, c=b.control, k=3, post="linear") == b   # scipy's order, by keyword
    True
    """

    degree: int
    knots: tuple[float, ...]
    control: tuple[float, ...]
    pre: Extrapolation = Extrapolation()
    post: Extrapolation = Extrapolation()
    unit: str | None = None
    meta: Mapping[str, Any] | None = field(default=None)

    def __init__(self, degree: int | None = None, knots: ArrayLike | None = None, control: ArrayLike | None = None,
                 pre: Extrapolation | str = _HOLD, post: Extrapolation | str = _HOLD, unit: str | None = None,
                 meta: Mapping[str, Any] | None = None, *, t: ArrayLike | None = None, c: ArrayLike | None = None,
                 k: int | None = None) -> None:
        given = {}
        used = []
        for ours, scipys, a, b in (("degree", "k", degree, k), ("knots", "t", knots, t), ("control", "c", control, c)):
            if a is not None and b is not None:
                raise TypeError(f"BSplineCurve got both {ours} and {scipys} (scipy's name for it); give one")
            if a is None and b is None:
                raise TypeError(f"BSplineCurve needs {ours} (or {scipys}, as scipy's BSpline(t, c, k) names it)")
            given[ours] = a if a is not None else b
            used.append(ours if a is not None else scipys)
        object.__setattr__(self, "degree", given["degree"])
        object.__setattr__(self, "knots", given["knots"])
        object.__setattr__(self, "control", given["control"])
        object.__setattr__(self, "pre", pre)
        object.__setattr__(self, "post", post)
        object.__setattr__(self, "unit", unit)
        object.__setattr__(self, "meta", meta)
        self.__post_init__((used[1], used[2], used[0]))

    def __post_init__(self, names: tuple[str, str, str] = ("knots", "control", "degree")) -> None:
        t, c, k = _validate(self.knots, self.control, self.degree, names)
        object.__setattr__(self, "degree", k)
        object.__setattr__(self, "knots", tuple(t.tolist()))
        object.__setattr__(self, "control", tuple(c.tolist()))
        object.__setattr__(self, "pre", Extrapolation.of(self.pre))
        object.__setattr__(self, "post", Extrapolation.of(self.post))

    # -- derived data --------------------------------------------------------------------------
    @property
    def n_control(self) -> int:
        return len(self.control)

    @property
    def domain(self) -> tuple[float, float]:
        """The base interval ``[knots[degree], knots[n]]`` on which the spline is defined."""
        return self.knots[self.degree], self.knots[len(self.control)]

    @property
    def clamped(self) -> bool:
        """Whether both end knots have multiplicity degree + 1 (it starts and ends at control values)."""
        k, t = self.degree, self.knots
        return len(set(t[: k + 1])) == 1 and len(set(t[-k - 1 :])) == 1

    @cached_property
    def pieces(self) -> tuple[np.ndarray, np.ndarray]:
        """``bspline_to_pieces`` of this curve: (breaks, coef lowest power first), read-only."""
        breaks, coef = bspline_to_pieces(self.knots, self.control, self.degree)
        breaks, coef = np.array(breaks, dtype=float), np.array(coef, dtype=float)
        breaks.flags.writeable = False
        coef.flags.writeable = False
        return breaks, coef

    def to_scipy(self, extrapolate: bool = False) -> BSpline:
        """The equivalent ``scipy.interpolate.BSpline`` (no extrapolation rules)."""
        from .errors import require

        BSpline = require("scipy.interpolate", None, "conversion to scipy's BSpline").BSpline
        return BSpline(np.array(self.knots), np.array(self.control), self.degree, extrapolate=extrapolate)

    @classmethod
    def from_scipy(cls, spline: BSpline, *, pre: Extrapolation | str | None = None,
                   post: Extrapolation | str | None = None, unit: str | None = None,
                   meta: Mapping[str, Any] | None = None) -> BSplineCurve:
        """From ``scipy.interpolate.BSpline`` (scalar valued): the same knots, coefficients and degree.

        Parameters
        ----------
        spline : scipy.interpolate.BSpline
            A scalar-valued spline (``c`` one-dimensional; trailing coefficients beyond
            ``len(t) - k - 1``, which scipy ignores, are dropped).
        pre, post : Extrapolation or str, optional
            The channel's extrapolation on each side (default ``constant``: a channel holds its
            end values; ``spline.extrapolate`` is not carried, the channel's rules are
            :class:`~motioncurves.extrapolation.Extrapolation` modes).
        unit, meta
            As the constructor's.

        Returns
        -------
        BSplineCurve

        Raises
        ------
        ValueError
            for a vector-valued spline.

        Examples
        --------
        >>> from motioncurves import BSplineCurve
        >>> from scipy.interpolate import make_interp_spline
        >>> sp = make_interp_spline([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 0.0, 1.0], k=3)
        >>> ch = BSplineCurve.from_scipy(sp)
        >>> abs(ch(1.5) - float(sp(1.5))) < 1e-12
        True
        """
        t, c, k = spline.tck
        c = np.asarray(c, dtype=float)
        if c.ndim != 1:
            raise ValueError("only scalar-valued B-splines can be converted")
        n = len(t) - k - 1
        return cls(int(k), tuple(np.asarray(t, float).tolist()), tuple(c[:n].tolist()),
                   pre=_HOLD if pre is None else pre, post=_HOLD if post is None else post,
                   unit=unit, meta=meta)

    @cached_property
    def piecewise(self) -> Piecewise:
        """The compiled engine segments (one channel, POLY segments, the end rules of pre/post)."""
        from .piecewise import Piecewise

        breaks, coef = self.pieces
        h_last = breaks[-1] - breaks[-2]
        k = self.degree
        p = np.arange(k + 1)
        v_start = float(coef[0, 0])
        s_start = float(coef[0, 1]) if k >= 1 else 0.0
        v_end = float(np.sum(coef[-1] * h_last ** p))
        s_end = float(np.sum(coef[-1, 1:] * p[1:] * h_last ** (p[1:] - 1))) if k >= 1 else 0.0
        pre = _end_rule(self.pre, v_start, self.pre.slope if self.pre.slope is not None else s_start)
        post = _end_rule(self.post, v_end, self.post.slope if self.post.slope is not None else s_end)
        return Piecewise.from_poly(breaks, coef, pre=pre, post=post, cycle_delta=v_end - v_start)

    @overload
    def __call__(self, times: ScalarTime, derivative: int = 0, out: None = None) -> float: ...
    @overload
    def __call__(self, times: ArrayTimes, derivative: int = 0,
                 out: NDArray[np.float64] | None = None) -> NDArray[np.float64]: ...
    @overload
    def __call__(self, times: ArrayLike, derivative: int = 0,
                 out: NDArray[np.float64] | None = None) -> NDArray[np.float64] | float: ...
    def __call__(self, times: ArrayLike, derivative: int = 0,
                 out: NDArray[np.float64] | None = None) -> NDArray[np.float64] | float:
        """Value (or a derivative, per time unit) at ``times``, shaped as
        :meth:`motioncurves.piecewise.Piecewise.__call__` shapes it (float for a scalar, an
        array of ``times``' shape otherwise, ``out=`` as numpy's)."""
        return self.piecewise(times, derivative, out)

    def insert_knot(self, x: float, times: int = 1) -> BSplineCurve:
        """See :func:`insert_knot`."""
        return insert_knot(self, x, times)

    def replace(self, **changes: Any) -> BSplineCurve:
        """A copy with some fields changed (curves are immutable values)."""
        return replace(self, **changes)

    def __repr__(self) -> str:
        lo, hi = self.domain
        return (f"BSplineCurve(degree {self.degree}, {self.n_control} control values, t=[{lo:g}, {hi:g}], "
                f"pre={self.pre.mode}, post={self.post.mode})")


def _end_rule(side: Extrapolation, value: float, slope: float) -> Any:
    """The engine's end rule for one side (as :mod:`motioncurves.curve` builds it for keyed curves)."""
    from .piecewise import EndRule

    return EndRule(mode=MODE_CODES[side.mode], value=value, slope=slope, count=int(side.count or 0),
                   beyond=MODE_CODES[side.beyond], seam=SEAM_CODES[side.seam])


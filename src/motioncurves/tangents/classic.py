"""Classic spline tangent modes: ``catmull_rom``, ``cardinal``, ``tcb``, ``monotone``, ``natural``,
``plateau``.

Every mode chooses a slope ``m`` per key side; the handles are then a third of the adjacent interval,

    out_i = (h_i / 3, m_i h_i / 3),   in_i = (-h_{i-1} / 3, -m_i h_{i-1} / 3),   h_i = t_{i+1} - t_i,

so each bezier segment between two such handles is exactly the cubic Hermite polynomial in t with
end slopes ``m_i`` and ``m_{i+1}`` (the engine compiles it as a POLY segment). The outer sides of
the end keys (the first key's ``in``, the last key's ``out``) have no interval of their own: they
take the key's slope and the length of the other side's interval (they only matter to linear
extrapolation). A single key gets zero handles.

Notation. All formulas are written with the segment secants

    delta_i = (vin_{i+1} - v_i) / h_i,

where ``vin`` is the value arriving at a key (``Key.value_in``: ``v_in`` for a dual-valued key,
else ``v``). A segment runs from its key's value ``v_i`` to the next key's arriving value
``vin_{i+1}``, so a dual-valued key simply has a jump that no slope formula sees: for keys that
are not dual valued, ``h_{i-1} delta_{i-1} + h_i delta_i = v_{i+1} - v_{i-1}`` and the formulas
reduce to the textbook ones.

Cyclic channels. When both sides of the channel cycle forever (``pre`` and ``post`` in ``cycle`` or
``cycle_offset``, ``count`` None) the curve has no ends: the key before the first is the
second-to-last one, one period earlier, and the key after the last is the second one, one period
later. In secant terms ``delta_{-1} = delta_{n-2}`` and ``delta_{n-1} = delta_0`` (also with
``cycle_offset``: the offset cancels in a secant). ``catmull_rom``, ``cardinal``, ``tcb`` and
``monotone`` then use their interior formula at the end keys, and ``natural`` becomes the periodic
spline, so the seam is as smooth as any other key. ``plateau`` keeps flat end keys (Maya), which is
C1 at the seam anyway. Otherwise end keys use the one-sided rules below.

The modes (``T``, ``C``, ``B`` are the key's ``tension``, ``continuity``, ``bias``):

* ``catmull_rom``: ``cardinal`` with ``T = 0``.
* ``cardinal``: ``m_i = (1 - T_i) (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1})``, i.e.
  ``(1 - T_i)(h_{i-1} delta_{i-1} + h_i delta_i) / (h_{i-1} + h_i)``; at an end key the one-sided
  difference ``(1 - T_i) delta`` of its only interval. ``T = 1`` gives flat keys. C1.
* ``tcb``: Kochanek-Bartels (SIGGRAPH 1984) with their adjustment for uneven key spacing. With
  ``A = h_{i-1} delta_{i-1}`` and ``D = h_i delta_i`` (the value changes over the two intervals)
  and ``H = h_{i-1} + h_i``::

      m_out_i = (1 - T) [(1 + B)(1 + C) A + (1 - B)(1 - C) D] / H     (leaves key i)
      m_in_i  = (1 - T) [(1 + B)(1 - C) A + (1 - B)(1 + C) D] / H     (arrives at key i)

  Kochanek and Bartels write the tangents per unit of each segment's own parameter, ``TD_i`` and
  ``TS_i`` = ``(1-T)/2 [...]`` above, and adjust them by ``2 h_i / H`` and ``2 h_{i-1} / H`` so
  that a key between a short and a long interval keeps its speed; dividing by the interval to
  get a slope in t gives the ``1 / H`` above. ``C = B = 0`` is exactly ``cardinal``. End keys:
  ``(1 - T) delta`` on both sides (continuity and bias need both neighbours). C1 when
  ``C = 0``, only C0 otherwise (``m_in != m_out``).
* ``monotone``: the slopes of scipy's ``PchipInterpolator`` (Fritsch-Butland): zero where the
  secants change sign or one is zero, else the weighted harmonic mean
  ``(w1 + w2) / m_i = w1 / delta_{i-1} + w2 / delta_i``, ``w1 = 2 h_i + h_{i-1}``,
  ``w2 = h_i + 2 h_{i-1}``; at an end key scipy's three-point rule
  ``m = ((2 h_0 + h_1) delta_0 - h_0 delta_1) / (h_0 + h_1)``, set to 0 if its sign differs from
  ``delta_0`` and to ``3 delta_0`` if the secants change sign and ``|m| > 3 |delta_0|``; two keys
  are joined by a straight line. Every slope lies in ``[0, 3 delta]`` (same sign) on both of its
  intervals, so each segment is monotone between its keys: no overshoot. C1.
* ``natural``: the C2 cubic spline. Keys are grouped in *runs*: maximal chains of consecutive
  bezier segments whose two end sides (the key's ``out`` and the next key's ``in``) are both
  ``natural``. Each run is the interpolating cubic spline through its keys with continuous first
  and second derivatives at its interior keys and zero second derivative at the run's two end
  keys (scipy's ``bc_type='natural'`` on the run's keys), whatever the neighbouring segments do:
  a run never depends on the handles of other modes. One tridiagonal solve per run
  (:func:`motioncurves.tridiagonal.solve`, the Thomas algorithm, O(n)). A natural side that is in
  no run takes the slope of the key's other side if that one is in a run (C1 at the key, e.g. the
  first key's ``in``), else the secant of its interval (a single segment with zero second derivative at both ends is the
  straight line). Periodic case: when the channel is cyclic (above) and every segment is in one
  run, the periodic spline: C2 everywhere including the seam (``CubicSpline(bc_type='periodic')``,
  a cyclic tridiagonal system solved by Sherman-Morrison around the Thomas algorithm). scipy requires
  the first and last values to be equal; here they may differ, and the seam is then treated as a
  dual-valued key: first and second derivatives are periodic while the value jumps from the last
  key's value to the first's, as the cycle extrapolation itself does. A dual-valued key inside a
  run is C2 in its derivatives, with the jump in value. C2.
* ``plateau``: Maya's plateau tangent, as described by Autodesk (spline-like, but flat at local
  extrema and at the first and last keys, and never overshooting the neighbouring keys) and as
  reconstructed in OpenDCC's AnimX-based animation engine (``AnimCurve::clump_spline_plateau``):
  an end key is flat; an interior key whose secants do not have the same strict sign
  (``delta_{i-1} delta_i <= 0``: an extremum or a key level with a neighbour) is flat; otherwise
  the spline slope ``s = (h_{i-1} delta_{i-1} + h_i delta_i) / (h_{i-1} + h_i)`` (Maya's smooth
  tangent, the Catmull-Rom slope) is kept unless its handle would pass the neighbouring key's
  value, measured against the gentler of the two sides (Maya scales the steeper side's value
  change to the gentler slope before comparing): ``|s| > 3 min(|delta_{i-1}|, |delta_i|)``, in
  which case the key is made flat. The test is the same for both sides of a key, so a plateau key
  is either flat or smooth on both. Every segment between plateau sides then has end slopes in
  ``[0, 3 delta]``, hence is monotone: it never leaves the range of its two keys. C1.

Dual-valued keys (``v_in != v``): ``v_in`` is the value arriving at the key (see Notation); the
curve is discontinuous there whatever the mode, and the continuity statements above are about the
derivatives.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import cast

import numpy as np
from numpy.typing import ArrayLike

from .. import tridiagonal
from ..extrapolation import Extrapolation
from ..keys import CLASSIC_TANGENTS, Key

__all__ = [
    "resolve_classic",
    "cardinal_slopes",
    "tcb_slopes",
    "monotone_slopes",
    "natural_slopes",
    "plateau_slopes",
    "natural_runs",
    "is_cyclic",
]

_CLASSIC = frozenset(CLASSIC_TANGENTS)
_CYCLIC_SEAM_MODES = ("cycle", "cycle_offset")


# -- helpers ------------------------------------------------------------------------------------


def is_cyclic(pre: Extrapolation, post: Extrapolation) -> bool:
    r"""Whether a channel has no ends: both sides repeat forever with ``cycle`` or ``cycle_offset``.

    Parameters
    ----------
    pre, post : Extrapolation
        The channel's extrapolation on each side.

    Returns
    -------
    bool
        True when both modes are ``cycle`` or ``cycle_offset`` with no ``count``.

    Notes
    -----
    A cyclic channel's classic tangents use their interior formula at the end keys with the
    wrapped neighbours (:math:`\delta_{-1} = \delta_{n-2}`, :math:`\delta_{n-1} = \delta_0`; the
    offset of ``cycle_offset`` cancels in a secant), and ``natural`` becomes the periodic spline,
    so the seam is as smooth as any other key. ``oscillate`` is not cyclic in this sense: it
    mirrors the curve, whose end slope reverses at the seam.

    References
    ----------
    .. [1] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974, pp. 317-326.
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", *SIGGRAPH '84*, pp. 33-41, 1984.
    .. [3] Fritsch, F. N. and J. Butland, "A method for constructing local monotone piecewise
       cubic interpolants", *SIAM J. Sci. Stat. Comput.* 5(2), pp. 300-304, 1984.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the natural
       and periodic cubic spline).

    Examples
    --------
    >>> from motioncurves.extrapolation import Extrapolation
    >>> from motioncurves.tangents.classic import is_cyclic
    >>> is_cyclic(Extrapolation("cycle"), Extrapolation("cycle_offset"))
    True
    >>> is_cyclic(Extrapolation("cycle"), Extrapolation("constant"))
    False
    """
    return (
        pre.mode in _CYCLIC_SEAM_MODES
        and post.mode in _CYCLIC_SEAM_MODES
        and pre.count is None
        and post.count is None
    )


def _prepare(t: object, v: object, vin: object | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    tt = np.asarray(t, dtype=float)
    vv = np.asarray(v, dtype=float)
    if tt.ndim != 1 or vv.shape != tt.shape:
        raise ValueError(f"t and v must be 1-D arrays of the same length, got shapes {tt.shape} and "
                         f"{vv.shape}")
    vi = vv if vin is None else np.asarray(vin, dtype=float)
    if vi.shape != tt.shape:
        raise ValueError(f"vin must have the shape of t {tt.shape}, got {vi.shape}")
    if len(tt) > 1:
        bad = np.flatnonzero(~(np.diff(tt) > 0))
        if len(bad):
            i = int(bad[0])
            raise ValueError(
                f"key times must be strictly increasing: t[{i + 1}] = {float(tt[i + 1])!r} after "
                f"t[{i}] = {float(tt[i])!r}"
            )
    return tt, vv, vi


def _secants(t: np.ndarray, v: np.ndarray, vin: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Interval lengths ``h_i`` and secants ``delta_i = (vin_{i+1} - v_i) / h_i``."""
    h = np.diff(t)
    return h, (vin[1:] - v[:-1]) / h


def _neighbours(
    h: np.ndarray, d: np.ndarray, periodic: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per key: (h_prev, d_prev, h_next, d_next); NaN where a key has no such interval."""
    nan = np.array([np.nan])
    hp = np.concatenate([h[-1:] if periodic else nan, h])
    dp = np.concatenate([d[-1:] if periodic else nan, d])
    hn = np.concatenate([h, h[:1] if periodic else nan])
    dn = np.concatenate([d, d[:1] if periodic else nan])
    return hp, dp, hn, dn


def _per_key(x: object, n: int, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name} must be a scalar or have one value per key ({n}), got shape {a.shape}")
    return a


def _end_fill(m: np.ndarray, dp: np.ndarray, dn: np.ndarray, scale: np.ndarray) -> None:
    """One-sided ends: ``scale * delta`` of the key's only interval."""
    first = np.isnan(dp) & ~np.isnan(dn)
    last = np.isnan(dn) & ~np.isnan(dp)
    m[first] = (scale * dn)[first]
    m[last] = (scale * dp)[last]


# -- pure slope functions -------------------------------------------------------------------------


def cardinal_slopes(
    t: ArrayLike, v: ArrayLike, tension: ArrayLike = 0.0, *, vin: ArrayLike | None = None, periodic: bool = False
) -> np.ndarray:
    r"""Cardinal spline slopes at every key (``tension = 0``: Catmull-Rom).

    Parameters
    ----------
    t, v : array_like
        Key times (strictly increasing) and values, 1-D of one length.
    tension : float or array_like, default 0.0
        :math:`T`, a scalar or one per key; 1 gives flat keys.
    vin : array_like, optional
        The values arriving at the keys (dual-valued keys); default ``v``.
    periodic : bool, default False
        Use the interior formula at the end keys with the wrapped neighbours (a cyclic channel).

    Returns
    -------
    numpy.ndarray
        One slope :math:`m_i` (value per time unit) per key.

    Raises
    ------
    ValueError
        For arrays of different shapes, times not strictly increasing, or a ``tension`` with
        the wrong number of values.

    Notes
    -----
    .. math:: m_i = (1 - T_i)\,\frac{v_{i+1} - v_{i-1}}{t_{i+1} - t_{i-1}}
              = (1 - T_i)\,\frac{h_{i-1}\delta_{i-1} + h_i\delta_i}{h_{i-1} + h_i},

    with :math:`h_i = t_{i+1} - t_i` and secants :math:`\delta_i = (v^{in}_{i+1} - v_i)/h_i`;
    an end key takes :math:`(1 - T)\,\delta` of its only interval. With handles a third of each
    interval the curve is the cubic Hermite spline through the keys: :math:`C^1`, not
    :math:`C^2`. This is the non-uniform form (slopes in :math:`t`); the textbook uniform
    Catmull-Rom assumes equally spaced keys.

    References
    ----------
    .. [1] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974, pp. 317-326.
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", *SIGGRAPH '84*, pp. 33-41, 1984.
    .. [3] Fritsch, F. N. and J. Butland, "A method for constructing local monotone piecewise
       cubic interpolants", *SIAM J. Sci. Stat. Comput.* 5(2), pp. 300-304, 1984.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the natural
       and periodic cubic spline).

    Examples
    --------
    >>> from motioncurves.tangents.classic import cardinal_slopes
    >>> cardinal_slopes([0, 1, 3, 4], [0, 2, 1, 3])
    array([2.        , 0.33333333, 0.33333333, 2.        ])
    >>> cardinal_slopes([0, 1, 3, 4], [0, 2, 1, 3], tension=0.5)
    array([1.        , 0.16666667, 0.16666667, 1.        ])
    """
    tt, vv, vi = _prepare(t, v, vin)
    n = len(tt)
    if n < 2:
        return np.zeros(n)
    scale = 1.0 - _per_key(tension, n, "tension")
    h, d = _secants(tt, vv, vi)
    hp, dp, hn, dn = _neighbours(h, d, periodic)
    with np.errstate(invalid="ignore"):
        m = scale * (hp * dp + hn * dn) / (hp + hn)
    _end_fill(m, dp, dn, scale)
    return cast(np.ndarray, m)


def tcb_slopes(
    t: ArrayLike,
    v: ArrayLike,
    tension: ArrayLike = 0.0,
    continuity: ArrayLike = 0.0,
    bias: ArrayLike = 0.0,
    *,
    vin: ArrayLike | None = None,
    periodic: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    r"""Kochanek-Bartels (TCB) slopes arriving at and leaving each key.

    Parameters
    ----------
    t, v : array_like
        Key times (strictly increasing) and values, 1-D of one length.
    tension, continuity, bias : float or array_like, default 0.0
        :math:`T`, :math:`C`, :math:`B`, scalars or one per key.
    vin : array_like, optional
        The values arriving at the keys (dual-valued keys); default ``v``.
    periodic : bool, default False
        Use the interior formula at the end keys with the wrapped neighbours.

    Returns
    -------
    m_in, m_out : numpy.ndarray
        The slope arriving at and the slope leaving each key.

    Raises
    ------
    ValueError
        For arrays of different shapes, times not strictly increasing, or parameters with the
        wrong number of values.

    Notes
    -----
    With :math:`A = h_{i-1}\delta_{i-1}`, :math:`D = h_i\delta_i` (the value changes over the
    two intervals) and :math:`H = h_{i-1} + h_i`,

    .. math::
        m^{out}_i = (1-T)\,[(1+B)(1+C)A + (1-B)(1-C)D]/H,

        m^{in}_i = (1-T)\,[(1+B)(1-C)A + (1-B)(1+C)D]/H,

    Kochanek and Bartels' tangents with their adjustment for uneven key spacing, written as
    slopes in :math:`t`. :math:`C = B = 0` is :func:`cardinal_slopes`. End keys take
    :math:`(1 - T)\,\delta` on both sides. :math:`C^1` where :math:`C = 0`, only :math:`C^0`
    otherwise (:math:`m^{in} \ne m^{out}`).

    References
    ----------
    .. [1] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974, pp. 317-326.
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", *SIGGRAPH '84*, pp. 33-41, 1984.
    .. [3] Fritsch, F. N. and J. Butland, "A method for constructing local monotone piecewise
       cubic interpolants", *SIAM J. Sci. Stat. Comput.* 5(2), pp. 300-304, 1984.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the natural
       and periodic cubic spline).

    Examples
    --------
    >>> from motioncurves.tangents.classic import tcb_slopes
    >>> m_in, m_out = tcb_slopes([0, 1, 3, 4], [0, 2, 1, 3], continuity=0.5)
    >>> m_in.round(4), m_out.round(4)
    (array([ 2.    , -0.1667,  0.8333,  2.    ]), array([ 2.    ,  0.8333, -0.1667,  2.    ]))
    """
    tt, vv, vi = _prepare(t, v, vin)
    n = len(tt)
    if n < 2:
        return np.zeros(n), np.zeros(n)
    s = 1.0 - _per_key(tension, n, "tension")
    c = _per_key(continuity, n, "continuity")
    b = _per_key(bias, n, "bias")
    h, d = _secants(tt, vv, vi)
    hp, dp, hn, dn = _neighbours(h, d, periodic)
    a_prev = hp * dp
    a_next = hn * dn
    with np.errstate(invalid="ignore"):
        big_h = hp + hn
        m_out = s * ((1 + b) * (1 + c) * a_prev + (1 - b) * (1 - c) * a_next) / big_h
        m_in = s * ((1 + b) * (1 - c) * a_prev + (1 - b) * (1 + c) * a_next) / big_h
    _end_fill(m_out, dp, dn, s)
    _end_fill(m_in, dp, dn, s)
    return m_in, m_out


def _pchip_edge(h0: float, h1: float, m0: float, m1: float) -> float:
    """scipy's one-sided three-point end slope for PCHIP (shape preserving)."""
    d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    if np.sign(d) != np.sign(m0):
        return 0.0
    if np.sign(m0) != np.sign(m1) and abs(d) > 3.0 * abs(m0):
        return 3.0 * m0
    return float(d)


def monotone_slopes(t: ArrayLike, v: ArrayLike, *, vin: ArrayLike | None = None, periodic: bool = False) -> np.ndarray:
    r"""Monotone (PCHIP) slopes, as scipy's ``PchipInterpolator``: :math:`C^1`, no overshoot.

    Parameters
    ----------
    t, v : array_like
        Key times (strictly increasing) and values, 1-D of one length.
    vin : array_like, optional
        The values arriving at the keys (dual-valued keys); default ``v``.
    periodic : bool, default False
        The interior rule at the end keys too, with the wrapped neighbours.

    Returns
    -------
    numpy.ndarray
        One slope per key.

    Raises
    ------
    ValueError
        For arrays of different shapes or times not strictly increasing.

    Notes
    -----
    Fritsch-Butland: :math:`m_i = 0` where the secants change sign or one is zero, else the
    weighted harmonic mean

    .. math::
        \frac{w_1 + w_2}{m_i} = \frac{w_1}{\delta_{i-1}} + \frac{w_2}{\delta_i},

        w_1 = 2h_i + h_{i-1}, \quad w_2 = h_i + 2h_{i-1};

    at an end key scipy's three-point rule
    :math:`m = ((2h_0 + h_1)\delta_0 - h_0\delta_1)/(h_0 + h_1)`, set to 0 if its sign differs
    from :math:`\delta_0` and to :math:`3\delta_0` if the secants change sign and
    :math:`|m| > 3|\delta_0|`. Every slope lies in :math:`[0, 3\delta]` on both its intervals, so
    each segment is monotone between its keys. Agrees with scipy to rounding.

    References
    ----------
    .. [1] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974, pp. 317-326.
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", *SIGGRAPH '84*, pp. 33-41, 1984.
    .. [3] Fritsch, F. N. and J. Butland, "A method for constructing local monotone piecewise
       cubic interpolants", *SIAM J. Sci. Stat. Comput.* 5(2), pp. 300-304, 1984.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the natural
       and periodic cubic spline).
    .. [5] SciPy, ``scipy.interpolate.PchipInterpolator``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.PchipInterpolator.html

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import PchipInterpolator
    >>> from motioncurves.tangents.classic import monotone_slopes
    >>> t, v = np.array([0.0, 1, 3, 4]), np.array([0.0, 2, 1, 3])
    >>> monotone_slopes(t, v)
    array([2.83333333, 0.        , 0.        , 2.83333333])
    >>> np.allclose(monotone_slopes(t, v), PchipInterpolator(t, v).derivative()(t))
    True
    """
    tt, vv, vi = _prepare(t, v, vin)
    n = len(tt)
    if n < 2:
        return np.zeros(n)
    h, d = _secants(tt, vv, vi)
    if n == 2 and not periodic:
        return np.array([d[0], d[0]])
    hp, dp, hn, dn = _neighbours(h, d, periodic)
    w1 = 2.0 * hn + hp
    w2 = hn + 2.0 * hp
    zero = (np.sign(dp) != np.sign(dn)) | (dp == 0) | (dn == 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        m = (w1 + w2) / (w1 / dp + w2 / dn)
    m = np.where(zero, 0.0, m)
    if not periodic:
        m[0] = _pchip_edge(h[0], h[1], d[0], d[1])
        m[-1] = _pchip_edge(h[-1], h[-2], d[-1], d[-2])
    return m


def plateau_slopes(t: ArrayLike, v: ArrayLike, *, vin: ArrayLike | None = None) -> np.ndarray:
    r"""Maya's plateau slopes: flat at the ends and at extrema, else the spline slope unless it overshoots.

    Parameters
    ----------
    t, v : array_like
        Key times (strictly increasing) and values, 1-D of one length.
    vin : array_like, optional
        The values arriving at the keys (dual-valued keys); default ``v``.

    Returns
    -------
    numpy.ndarray
        One slope per key.

    Raises
    ------
    ValueError
        For arrays of different shapes or times not strictly increasing.

    Notes
    -----
    An end key is flat; an interior key with :math:`\delta_{i-1}\delta_i \le 0` (an extremum or a
    key level with a neighbour) is flat; otherwise the spline (Catmull-Rom) slope
    :math:`s = (h_{i-1}\delta_{i-1} + h_i\delta_i)/(h_{i-1} + h_i)` is kept unless
    :math:`|s| > 3\min(|\delta_{i-1}|, |\delta_i|)`, where its handle would pass a neighbour's
    value, and then the key is flat. Every segment then has end slopes in :math:`[0, 3\delta]`:
    monotone, never leaving the range of its two keys; :math:`C^1`. As Autodesk describes the
    plateau tangent and OpenDCC's AnimX-based engine reconstructs it
    (``AnimCurve::clump_spline_plateau``); Maya itself is closed source.

    References
    ----------
    .. [1] Autodesk Maya help, "Tangent types" (spline, clamped, auto, plateau).
    .. [2] Autodesk AnimX, ``autoTangent`` and the clamped and spline tangents,
       https://github.com/Autodesk/animx

    Examples
    --------
    >>> from motioncurves.tangents.classic import plateau_slopes
    >>> plateau_slopes([0, 1, 2, 3], [0, 1, 3, 4])  # rising: the spline slope inside
    array([0. , 1.5, 1.5, 0. ])
    >>> plateau_slopes([0, 1, 3, 4], [0, 2, 1, 3])  # extrema: flat
    array([0., 0., 0., 0.])
    """
    tt, vv, vi = _prepare(t, v, vin)
    n = len(tt)
    m = np.zeros(n)
    if n < 3:
        return m
    h, d = _secants(tt, vv, vi)
    hp, dp, hn, dn = h[:-1], d[:-1], h[1:], d[1:]
    s = (hp * dp + hn * dn) / (hp + hn)
    smooth = (dp * dn > 0) & ~(np.abs(s) > 3.0 * np.minimum(np.abs(dp), np.abs(dn)))
    m[1:-1] = np.where(smooth, s, 0.0)
    return m


def _c2_rows(
    hp: np.ndarray, dp: np.ndarray, hn: np.ndarray, dn: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """C2 rows ``hn m_{i-1} + 2 (hp + hn) m_i + hp m_{i+1} = 3 (hn dp + hp dn)`` (sub, diag, super, rhs)."""
    return hn, 2.0 * (hp + hn), hp, 3.0 * (hn * dp + hp * dn)


def natural_slopes(t: ArrayLike, v: ArrayLike, periodic: bool = False, *, vin: ArrayLike | None = None) -> np.ndarray:
    r"""Slopes of the :math:`C^2` cubic spline through the keys (natural or periodic).

    Parameters
    ----------
    t, v : array_like
        Key times (strictly increasing) and values, 1-D of one length.
    periodic : bool, default False
        Periodic first and second derivatives instead of zero second derivative at the ends.
    vin : array_like, optional
        The values arriving at the keys (dual-valued keys); default ``v``.

    Returns
    -------
    numpy.ndarray
        One slope per key.

    Raises
    ------
    ValueError
        For arrays of different shapes or times not strictly increasing.

    Notes
    -----
    Equal second derivatives of the two Hermite cubics meeting at each interior key give the
    tridiagonal system

    .. math:: h_i m_{i-1} + 2(h_{i-1} + h_i) m_i + h_{i-1} m_{i+1}
              = 3(h_i\delta_{i-1} + h_{i-1}\delta_i),

    closed by :math:`2m_0 + m_1 = 3\delta_0` and :math:`m_{n-2} + 2m_{n-1} = 3\delta_{n-2}`
    (zero second derivative at the ends) or, periodic, by wrapping (a cyclic system solved by
    Sherman-Morrison). One banded solve, :math:`O(n)`.

    Not periodic: zero second derivative at both ends (``CubicSpline(bc_type='natural')``).
    Periodic: first and second derivatives periodic (``CubicSpline(bc_type='periodic')`` when the
    first and last values are equal; otherwise the value jumps at the seam, see the module
    docstring). One banded solve (two for the periodic case), O(n). C2.

    References
    ----------
    .. [1] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974, pp. 317-326.
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", *SIGGRAPH '84*, pp. 33-41, 1984.
    .. [3] Fritsch, F. N. and J. Butland, "A method for constructing local monotone piecewise
       cubic interpolants", *SIAM J. Sci. Stat. Comput.* 5(2), pp. 300-304, 1984.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the natural
       and periodic cubic spline).
    .. [5] SciPy, ``scipy.interpolate.CubicSpline``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.CubicSpline.html

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.interpolate import CubicSpline
    >>> from motioncurves.tangents.classic import natural_slopes
    >>> t, v = np.array([0.0, 1, 3, 4]), np.array([0.0, 2, 1, 3])
    >>> natural_slopes(t, v)
    array([2.625, 0.75 , 0.75 , 2.625])
    >>> np.allclose(natural_slopes(t, v), CubicSpline(t, v, bc_type="natural")(t, 1))
    True
    """
    tt, vv, vi = _prepare(t, v, vin)
    n = len(tt)
    if n < 2:
        return np.zeros(n)
    h, d = _secants(tt, vv, vi)
    if periodic:
        return _periodic_natural(h, d)
    if n == 2:
        return np.array([d[0], d[0]])
    sub = np.empty(n)
    diag = np.empty(n)
    sup = np.empty(n)
    rhs = np.empty(n)
    a, b, c, r = _c2_rows(h[:-1], d[:-1], h[1:], d[1:])
    sub[1:-1], diag[1:-1], sup[1:-1], rhs[1:-1] = a, b, c, r
    # Natural ends (rows scaled by the interval): 2 h m_0 + h m_1 = 3 h delta_0, and alike at the end.
    diag[0], sup[0], rhs[0] = 2.0 * h[0], h[0], 3.0 * h[0] * d[0]
    sub[-1], diag[-1], rhs[-1] = h[-1], 2.0 * h[-1], 3.0 * h[-1] * d[-1]
    return tridiagonal.solve(sub, diag, sup, rhs, np.array([0, n]))


def _periodic_natural(h: np.ndarray, d: np.ndarray) -> np.ndarray:
    """The periodic C2 spline's slopes; unknowns m_0..m_{N-1}, m_N = m_0 (N = number of intervals).

    One cyclic tridiagonal system (:func:`motioncurves.tridiagonal.periodic_solve`: Sherman-Morrison
    around the Thomas algorithm)."""
    big_n = len(h)
    a, b, c, r = _c2_rows(np.roll(h, 1), np.roll(d, 1), h, d)  # a_i m_{i-1} + b_i m_i + c_i m_{i+1} = r_i
    m = tridiagonal.periodic_solve(a, b, c, r, np.array([0, big_n]))
    return np.concatenate([m, m[:1]])


# -- entry point ----------------------------------------------------------------------------------


def natural_runs(keys: Sequence[Key]) -> list[tuple[int, int]]:
    """The natural runs: maximal chains of ``bezier`` segments whose two end sides are ``natural``.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys.

    Returns
    -------
    list of (int, int)
        ``(first key, last key)`` of each run, in order.

    Notes
    -----
    A segment belongs to a run when it is ``bezier`` and both its sides (its key's ``out`` and
    the next key's ``in``) are ``natural``. Each run is solved on its own as the natural spline
    through its keys (:func:`natural_slopes`), whatever the neighbouring segments do, so a run is
    :math:`C^2` inside and never depends on the handles of other modes.

    References
    ----------
    .. [1] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974, pp. 317-326.
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", *SIGGRAPH '84*, pp. 33-41, 1984.
    .. [3] Fritsch, F. N. and J. Butland, "A method for constructing local monotone piecewise
       cubic interpolants", *SIAM J. Sci. Stat. Comput.* 5(2), pp. 300-304, 1984.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the natural
       and periodic cubic spline).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.tangents.classic import natural_runs
    >>> keys = [mc.Key(0, 0.0, tangent="natural"), mc.Key(1, 2.0, tangent="natural"),
    ...         mc.Key(3, 1.0, tangent="natural"), mc.Key(4, 3.0, interp="linear")]
    >>> natural_runs(keys)
    [(0, 2)]
    """
    n = len(keys)
    in_run = [
        keys[k].interp == "bezier" and keys[k].out_mode == "natural" and keys[k + 1].in_mode == "natural"
        for k in range(n - 1)
    ]
    runs = []
    k = 0
    while k < n - 1:
        if not in_run[k]:
            k += 1
            continue
        j = k
        while j < n - 1 and in_run[j]:
            j += 1
        runs.append((k, j))
        k = j
    return runs


def _natural_sides(
    keys: Sequence[Key], t: np.ndarray, v: np.ndarray, vin: np.ndarray, periodic: bool
) -> tuple[np.ndarray, np.ndarray]:
    """Slopes (m_in, m_out) for every natural side (NaN elsewhere), by runs; see the module docstring."""
    n = len(keys)
    run_in = np.full(n, np.nan)
    run_out = np.full(n, np.nan)
    runs = natural_runs(keys)
    if periodic and runs == [(0, n - 1)]:
        m = natural_slopes(t, v, periodic=True, vin=vin)
        run_in[:] = m
        run_out[:] = m
    else:
        for a, b in runs:
            m = natural_slopes(t[a : b + 1], v[a : b + 1], vin=vin[a : b + 1])
            run_out[a:b] = m[:-1]
            run_in[a + 1 : b + 1] = m[1:]
    _, d = _secants(t, v, vin)
    m_in = run_in.copy()
    m_out = run_out.copy()
    for i, key in enumerate(keys):
        if key.in_mode == "natural" and np.isnan(run_in[i]):
            if key.out_mode == "natural" and not np.isnan(run_out[i]):
                m_in[i] = run_out[i]
            else:
                m_in[i] = d[i - 1] if i > 0 else d[0]
        if key.out_mode == "natural" and np.isnan(run_out[i]):
            if key.in_mode == "natural" and not np.isnan(run_in[i]):
                m_out[i] = run_in[i]
            else:
                m_out[i] = d[i] if i < n - 1 else d[-1]
    return m_in, m_out


def resolve_classic(
    keys: Sequence[Key],
    t: np.ndarray,
    v: np.ndarray,
    vin: np.ndarray,
    hin: np.ndarray,
    hout: np.ndarray,
    *,
    pre: Extrapolation,
    post: Extrapolation,
) -> None:
    r"""Fill the handles of every side whose mode is a classic one, in place.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys.
    t, v, vin : numpy.ndarray
        Their times, values and arriving values (:func:`~motioncurves.keys.key_columns`).
    hin, hout : numpy.ndarray
        The (n, 2) in and out handle offsets, written in place.
    pre, post : Extrapolation
        The curve's extrapolation (a cyclic channel wraps the neighbours, :func:`is_cyclic`).

    Notes
    -----
    Each mode gives a slope :math:`m_i` per side; the handles are a third of the adjacent
    interval, :math:`out_i = (h_i/3,\ m_i h_i/3)`, :math:`in_i = (-h_{i-1}/3,\ -m_i h_{i-1}/3)`,
    so each segment between two such handles is exactly the cubic Hermite polynomial in
    :math:`t` with end slopes :math:`m_i, m_{i+1}` (compiled as a polynomial). The outer sides
    of the end keys take the key's slope and the other side's interval; sides of other modes are
    left untouched.

    References
    ----------
    .. [1] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974, pp. 317-326.
    .. [2] Kochanek, D. and R. Bartels, "Interpolating splines with local tension, continuity,
       and bias control", *SIGGRAPH '84*, pp. 33-41, 1984.
    .. [3] Fritsch, F. N. and J. Butland, "A method for constructing local monotone piecewise
       cubic interpolants", *SIAM J. Sci. Stat. Comput.* 5(2), pp. 300-304, 1984.
    .. [4] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the natural
       and periodic cubic spline).

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.extrapolation import Extrapolation
    >>> from motioncurves.keys import key_columns
    >>> from motioncurves.tangents.classic import resolve_classic
    >>> keys = [mc.Key(0, 0.0, tangent="catmull_rom"), mc.Key(1, 2.0, tangent="catmull_rom"),
    ...         mc.Key(3, 1.0, tangent="catmull_rom")]
    >>> c = key_columns(keys)
    >>> hin, hout = np.full((3, 2), np.nan), np.full((3, 2), np.nan)
    >>> resolve_classic(keys, c.t, c.v, c.vin, hin, hout, pre=Extrapolation(), post=Extrapolation())
    >>> hout[1]  # a third of the next interval, with the slope (1 - 0) / (3 - 0)
    array([0.66666667, 0.22222222])
    """
    n = len(keys)
    present = {m for k in keys for m in k.tangent} & _CLASSIC
    if n == 0 or not present:
        return
    if n == 1:
        for side, mode in zip((hin, hout), keys[0].tangent, strict=True):
            if mode in _CLASSIC:
                side[0] = (0.0, 0.0)
        return
    t = np.asarray(t, dtype=float)
    v = np.asarray(v, dtype=float)
    vin = np.asarray(vin, dtype=float)
    periodic = is_cyclic(pre, post)
    slopes: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    if "catmull_rom" in present:
        m = cardinal_slopes(t, v, 0.0, vin=vin, periodic=periodic)
        slopes["catmull_rom"] = (m, m)
    if "cardinal" in present:
        tension = np.array([k.tension for k in keys], dtype=float)
        m = cardinal_slopes(t, v, tension, vin=vin, periodic=periodic)
        slopes["cardinal"] = (m, m)
    if "tcb" in present:
        slopes["tcb"] = tcb_slopes(
            t,
            v,
            np.array([k.tension for k in keys], dtype=float),
            np.array([k.continuity for k in keys], dtype=float),
            np.array([k.bias for k in keys], dtype=float),
            vin=vin,
            periodic=periodic,
        )
    if "monotone" in present:
        m = monotone_slopes(t, v, vin=vin, periodic=periodic)
        slopes["monotone"] = (m, m)
    if "plateau" in present:
        m = plateau_slopes(t, v, vin=vin)
        slopes["plateau"] = (m, m)
    if "natural" in present:
        slopes["natural"] = _natural_sides(keys, t, v, vin, periodic)
    h = np.diff(t)
    for i, key in enumerate(keys):
        mode_in, mode_out = key.tangent
        if mode_in in _CLASSIC:
            hh = h[i - 1] if i > 0 else h[0]
            s = float(slopes[mode_in][0][i])
            hin[i] = (-hh / 3.0, -s * hh / 3.0)
        if mode_out in _CLASSIC:
            hh = h[i] if i < n - 1 else h[-1]
            s = float(slopes[mode_out][1][i])
            hout[i] = (hh / 3.0, s * hh / 3.0)

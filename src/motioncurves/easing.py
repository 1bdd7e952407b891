"""Penner's easing functions as Blender defines them, vectorised, with analytic derivatives.

An easing segment runs from ``begin`` (at ``time = 0``) to ``begin + change`` (at
``time = duration``). :func:`evaluate` returns its value or its first, second or third derivative
with respect to ``time`` for arrays of samples (one element per sample, any mix of families and
directions; the work is one numpy pass per family and direction present, never a Python loop per
sample).

Formulas
--------
With ``u = time / duration``, every family but ``elastic`` is ``begin + change * g(u)`` and its
k-th time derivative is ``change * g^(k)(u) / duration^k``. Each family is defined by its *in*
curve ``g_in`` (``g_in(0) = 0``, ``g_in(1) = 1``); the other directions follow from it exactly as
Blender's separate formulas do:

* ``out``:    ``g(u) = 1 - g_in(1 - u)``
* ``in_out``: ``g(u) = g_in(2u) / 2`` for ``u < 1/2``, ``1 - g_in(2 - 2u) / 2`` otherwise.

=========  =====================================================================================
family     ``g_in(u)``
=========  =====================================================================================
sine       ``1 - cos(pi u / 2)``
quad..     ``u^2``, ``u^3``, ``u^4``, ``u^5`` (quad, cubic, quart, quint)
expo       ``(2^(10 (u - 1)) - 2^-10) / (1 - 2^-10)``: Blender's variant, rescaled so that it
           starts at exactly 0 and ends at exactly 1 (classic Penner jumps by 2^-10)
circ       ``1 - sqrt(1 - u^2)`` (its slope is infinite at the far end: derivatives are ``inf``)
back       ``u^2 ((s + 1) u - s)`` with overshoot ``s = back``; ``in_out`` uses ``s = 1.525 back``
           (Penner's constant); ``back = 0`` is the cubic
bounce     ``1 - b(1 - u)`` with Penner's bounce-out parabolas ``b`` (breaks at 1/2.75, 2/2.75,
           2.5/2.75; ``7.5625 (u - c)^2 + k``)
=========  =====================================================================================

``elastic`` (Blender's version, parameters ``amplitude`` and ``period``): with ``p = period``
(``0.3 duration`` when ``period == 0``; ``0.45 duration`` for ``in_out``) and ``omega = 2 pi / p``,

* when ``amplitude >= |change|`` (and non-zero) it is classic Penner: amplitude ``A = amplitude``,
  phase ``s = p / (2 pi) * asin(change / amplitude)``, blend factor ``f = 1``;
* otherwise (``amplitude == 0`` or ``amplitude < |change|``) Blender's *blended* variant:
  ``A = change``, ``s = p / 4`` and the oscillation is scaled by
  ``f = amplitude / |change|`` (0 for amplitude 0), blended linearly back to 1 within ``|s|`` of
  the segment end the oscillation decays towards, to avoid a sharp fall-off there:
  ``f = f0 l + (1 - l)`` with ``l = |x| / |s|`` for ``|x| < |s|``.

In terms of a local coordinate ``x`` (``x <= 0`` inside the segment) the oscillating term is
``T(x) = K A f(x) 2^(10 x / duration) sin(omega (x - s))``:

* ``out``: ``x = -time``, ``K = 1``, value ``begin + change + T``;
* ``in``: ``x = time - duration``, ``K = -1``, value ``begin + T``;
* ``in_out``: first half ``x = 2 time - duration``, ``K = -1/2``, value ``begin + T``; second half
  ``x = duration - 2 time``, ``K = 1/2``, value ``begin + change + T``.

Its derivatives use ``d^k/dx^k [e^(mu x) sin(omega (x - s))] = e^(mu x) Im((mu + i omega)^k
e^(i omega (x - s)))`` (``mu = 10 ln 2 / duration``) and Leibniz' rule with the piecewise-linear
``f``; ``d^k/dtime^k = (dx/dtime)^k d^k/dx^k``.

Exact values and continuity
---------------------------
At ``time == 0`` the value is ``begin`` and at ``time == duration`` it is ``begin + change``,
exactly (the engine relies on it; Blender special-cases both ends of ``elastic``, whose formula
misses them by a factor ``2^-10`` of its amplitude, so elastic ``in``/``out`` jump by that much at
one end, as in Blender). ``in_out`` is C1 at the midpoint (the second derivative flips sign there)
and its derivatives there are those of the second half (the engine's segments are
right-continuous); bounce is C0 at its bounces, where a derivative is that of one of the two
parabolas. Blender computes in float32, motioncurves in float64:
the values agree to float32 rounding (about 1e-7 relative).
"""

from __future__ import annotations

import math
from typing import cast

import numpy as np
import numpy.typing as npt

__all__ = ["FAMILIES", "DIRECTIONS", "direction_code", "evaluate"]

FAMILIES = ("sine", "quad", "cubic", "quart", "quint", "expo", "circ", "back", "bounce", "elastic")
DIRECTIONS = ("in", "out", "in_out")
#: Families whose ``auto`` easing is ``out`` (Blender); the others default to ``in``.
AUTO_OUT_FAMILIES = ("back", "bounce", "elastic")

_SINE, _QUAD, _CUBIC, _QUART, _QUINT, _EXPO, _CIRC, _BACK, _BOUNCE, _ELASTIC = range(10)
_IN, _OUT, _IN_OUT = 0, 1, 2
_POWERS = {_QUAD: 2, _CUBIC: 3, _QUART: 4, _QUINT: 5}
_POW_MIN = 2.0**-10
_POW_SCALE = 1.0 / (1.0 - _POW_MIN)
_LN2_10 = 10.0 * math.log(2.0)
_BACK_IN_OUT = 1.525
_BOUNCE_K = 7.5625


def direction_code(family: str, easing: str) -> int:
    """The engine's direction id of an easing for a family, ``auto`` resolved as Blender does.

    Parameters
    ----------
    family : str
        An easing family (:data:`FAMILIES`).
    easing : {"auto", "in", "out", "in_out"}
        The key's easing.

    Returns
    -------
    int
        0 (in), 1 (out) or 2 (in_out).

    Raises
    ------
    ValueError
        For an unknown family or easing.

    Notes
    -----
    ``auto`` is Blender's default direction per family (:data:`AUTO_OUT_FAMILIES`): ``out`` for
    ``back``, ``bounce`` and ``elastic`` (an overshoot settles, a ball lands, a spring comes to
    rest at the end of the segment), ``in`` for every other family.

    References
    ----------
    .. [1] Penner, R., *Robert Penner's Programming Macromedia Flash MX*, McGraw-Hill, 2002,
       chapter 7, "Motion, Tweening, and Easing".
    .. [2] Blender source, ``source/blender/blenlib/intern/easing.cc`` (the variants Blender
       evaluates: expo rescaled, elastic's blended amplitude), https://projects.blender.org/blender/blender

    Examples
    --------
    >>> from motioncurves.easing import direction_code
    >>> direction_code("bounce", "auto"), direction_code("quad", "auto"), direction_code("back", "in_out")
    (1, 0, 2)
    """
    if family not in FAMILIES:
        raise ValueError(f"unknown easing family {family!r}; expected one of {', '.join(FAMILIES)}")
    if easing == "auto":
        return _OUT if family in AUTO_OUT_FAMILIES else _IN
    try:
        return DIRECTIONS.index(easing)
    except ValueError:
        raise ValueError(f"unknown easing {easing!r}; expected auto, in, out or in_out") from None


def _bounce_out(u: np.ndarray, k: int) -> np.ndarray:
    """Penner's bounce-out b(u) and its derivatives: four parabolas 7.5625 (u - c)^2 + h."""
    c = np.where(u < 1 / 2.75, 0.0, np.where(u < 2 / 2.75, 1.5 / 2.75, np.where(u < 2.5 / 2.75, 2.25 / 2.75,
                                                                                 2.625 / 2.75)))
    h = np.where(u < 1 / 2.75, 0.0, np.where(u < 2 / 2.75, 0.75, np.where(u < 2.5 / 2.75, 0.9375, 0.984375)))
    w = u - c
    if k == 0:
        return cast(np.ndarray, _BOUNCE_K * w * w + h)
    if k == 1:
        return cast(np.ndarray, 2.0 * _BOUNCE_K * w)
    if k == 2:
        return np.full_like(u, 2.0 * _BOUNCE_K)
    return np.zeros_like(u)


def _g_in(fam: int, u: np.ndarray, k: int, s: np.ndarray) -> np.ndarray:
    """k-th derivative of the family's ``in`` curve at u (s: back overshoot)."""
    if fam == _SINE:
        a = 0.5 * math.pi
        if k == 0:
            return cast(np.ndarray, 1.0 - np.cos(a * u))
        return cast(np.ndarray, a**k * (np.sin, np.cos, lambda z: -np.sin(z))[k - 1](a * u))
    if fam in _POWERS:
        n = _POWERS[fam]
        if k > n:
            return np.zeros_like(u)
        return cast(np.ndarray, float(math.factorial(n) // math.factorial(n - k)) * u ** (n - k))
    if fam == _EXPO:
        e = np.exp2(10.0 * (u - 1.0))
        if k == 0:
            return cast(np.ndarray, (e - _POW_MIN) * _POW_SCALE)
        return cast(np.ndarray, _POW_SCALE * _LN2_10**k * e)
    if fam == _CIRC:
        q = 1.0 - u * u
        with np.errstate(divide="ignore", invalid="ignore"):
            if k == 0:
                return cast(np.ndarray, 1.0 - np.sqrt(q))
            if k == 1:
                return cast(np.ndarray, u / np.sqrt(q))
            if k == 2:
                return cast(np.ndarray, q**-1.5)
            return cast(np.ndarray, 3.0 * u * q**-2.5)
    if fam == _BACK:
        if k == 0:
            return cast(np.ndarray, u * u * ((s + 1.0) * u - s))
        if k == 1:
            return cast(np.ndarray, 3.0 * (s + 1.0) * u * u - 2.0 * s * u)
        if k == 2:
            return cast(np.ndarray, 6.0 * (s + 1.0) * u - 2.0 * s)
        return cast(np.ndarray, 6.0 * (s + 1.0) * np.ones_like(u))
    if fam == _BOUNCE:
        b = _bounce_out(1.0 - u, k)
        return cast(np.ndarray, 1.0 - b if k == 0 else -((-1.0) ** k) * b)
    raise ValueError(f"family id {fam} has no in-curve")  # pragma: no cover


def _g(fam: int, direction: int, u: np.ndarray, k: int, back: np.ndarray) -> np.ndarray:
    """k-th derivative of the normalised easing curve g(u) for one family and direction."""
    if direction == _IN:
        return _g_in(fam, u, k, back)
    if direction == _OUT:
        r = _g_in(fam, 1.0 - u, k, back)
        return cast(np.ndarray, 1.0 - r if k == 0 else -((-1.0) ** k) * r)
    if direction != _IN_OUT:
        raise ValueError(f"direction id {direction} is not 0 (in), 1 (out) or 2 (in_out)")
    s = back * _BACK_IN_OUT if fam == _BACK else back
    out = np.empty_like(u)
    first = u < 0.5
    if first.any():
        out[first] = 0.5 * 2.0**k * _g_in(fam, 2.0 * u[first], k, s[first])
    second = ~first
    if second.any():
        r = _g_in(fam, 2.0 - 2.0 * u[second], k, s[second])
        out[second] = 1.0 - 0.5 * r if k == 0 else -0.5 * (-2.0) ** k * r
    return out


def _elastic(direction: int, time: np.ndarray, duration: np.ndarray, begin: np.ndarray, change: np.ndarray,
             amplitude: np.ndarray, period: np.ndarray, k: int) -> np.ndarray:
    """Blender's elastic easing (classic Penner, or its blended variant) and its derivatives."""
    if direction not in (_IN, _OUT, _IN_OUT):
        raise ValueError(f"direction id {direction} is not 0 (in), 1 (out) or 2 (in_out)")
    default = 0.45 if direction == _IN_OUT else 0.3
    p = np.where(period == 0.0, duration * default, period)
    abs_change = np.abs(change)
    blended = (amplitude == 0.0) | (amplitude < abs_change)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(blended, 0.0, change / np.where(amplitude == 0.0, 1.0, amplitude))
        s = np.where(blended, p / 4.0, p / (2.0 * math.pi) * np.arcsin(np.clip(ratio, -1.0, 1.0)))
        amp = np.where(blended, change, amplitude)
        use_blend = blended & (change != 0.0)
        ratio_f = amplitude / np.where(use_blend, abs_change, 1.0)
        f0 = np.where(use_blend, np.where(amplitude != 0.0, ratio_f, 0.0), 1.0)
    # Local coordinate x (<= 0 inside the segment), dx/dtime, the sign K and the constant part.
    if direction == _OUT:
        x, alpha, kk, const = -time, -1.0 * np.ones_like(time), np.ones_like(time), change
    elif direction == _IN:
        x, alpha, kk, const = time - duration, np.ones_like(time), -np.ones_like(time), np.zeros_like(time)
    else:
        first = 2.0 * time < duration
        x = np.where(first, 2.0 * time - duration, duration - 2.0 * time)
        alpha = np.where(first, 2.0, -2.0)
        kk = np.where(first, -0.5, 0.5)
        const = np.where(first, 0.0, change)
    abs_s = np.abs(s)
    with np.errstate(divide="ignore", invalid="ignore"):
        near = use_blend & (np.abs(x) < abs_s)
        lam = np.where(near, np.abs(x) / np.where(near, abs_s, 1.0), 0.0)
        f = np.where(near, f0 * lam + (1.0 - lam), f0)
        # df/dx: l = |x| / |s|, f = 1 - (1 - f0) l.
        df = np.where(near, -(1.0 - f0) * np.sign(x) / np.where(near, abs_s, 1.0), 0.0)
        mu = _LN2_10 / duration
        omega = 2.0 * math.pi / p
    z = mu + 1j * omega
    base = np.exp2(10.0 * x / duration)
    phase = np.exp(1j * omega * (x - s))

    def e_deriv(j: int) -> np.ndarray:
        return np.asarray(base * np.imag(z**j * phase))

    term = f * e_deriv(k)
    if k >= 1:
        term = term + k * df * e_deriv(k - 1)
    term = kk * amp * term * alpha**k
    if k == 0:
        return np.asarray(begin + const + term)
    return np.asarray(term)


def evaluate(
    family: npt.ArrayLike,
    direction: npt.ArrayLike,
    time: npt.ArrayLike,
    duration: npt.ArrayLike,
    begin: npt.ArrayLike,
    change: npt.ArrayLike,
    back: npt.ArrayLike,
    amplitude: npt.ArrayLike,
    period: npt.ArrayLike,
    derivative: int = 0,
    *,
    exact_ends: bool = True,
) -> np.ndarray:
    r"""Easing values, or their time derivatives, for arrays of samples.

    Parameters
    ----------
    family : array_like of int
        Family ids in :data:`FAMILIES` order.
    direction : array_like of int
        Direction ids: 0 in, 1 out, 2 in_out (``auto`` resolved with :func:`direction_code`).
    time : array_like
        Time since the segment start.
    duration : array_like
        The segment's length, > 0.
    begin, change : array_like
        The start value and the value change over the segment.
    back : array_like
        The overshoot :math:`s` of ``back``.
    amplitude, period : array_like
        ``elastic``'s amplitude and period (``period`` in the unit of ``time``; 0 is Blender's
        default, 0.3 of the duration).
    derivative : int, default 0
        0 to 3: the value or its first, second or third derivative with respect to ``time``.
    exact_ends : bool, default True
        Give exactly ``begin`` at ``time == 0`` and ``begin + change`` at ``time == duration``;
        ``False`` gives the formula's one-sided limits there (``elastic`` misses both ends by
        :math:`2^{-10}` of its amplitude).

    Returns
    -------
    numpy.ndarray
        One value per sample, the broadcast shape of the arguments.

    Raises
    ------
    ValueError
        For a ``derivative`` outside 0..3.

    Notes
    -----
    With :math:`u = t / T`, every family but ``elastic`` is :math:`b + c\,g(u)` with :math:`k`-th
    derivative :math:`c\,g^{(k)}(u) / T^k`; ``out`` is :math:`1 - g_{in}(1-u)` and ``in_out`` is
    :math:`g_{in}(2u)/2` then :math:`1 - g_{in}(2 - 2u)/2`. The ``in`` curves: sine
    :math:`1 - \cos(\pi u / 2)`, quad to quint :math:`u^2 \dots u^5`, expo
    :math:`(2^{10(u-1)} - 2^{-10})/(1 - 2^{-10})` (Blender's variant, exact at both ends), circ
    :math:`1 - \sqrt{1 - u^2}`, back :math:`u^2((s+1)u - s)`, bounce Penner's parabolas. See the
    module docstring for ``elastic``. The work is one numpy pass per family and direction
    present, never a loop per sample. The result is :math:`C^\infty` inside a segment except at
    bounce's bounces (:math:`C^0`); circ's slope is infinite at one end.

    References
    ----------
    .. [1] Penner, R., *Robert Penner's Programming Macromedia Flash MX*, McGraw-Hill, 2002,
       chapter 7, "Motion, Tweening, and Easing".
    .. [2] Blender source, ``source/blender/blenlib/intern/easing.cc`` (the variants Blender
       evaluates: expo rescaled, elastic's blended amplitude), https://projects.blender.org/blender/blender

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves import easing
    >>> quad = easing.FAMILIES.index("quad")
    >>> easing.evaluate(quad, 0, np.array([0.0, 5.0, 10.0]), 10.0, 0.0, 1.0, 1.70158, 0.8, 0.0)
    array([0.  , 0.25, 1.  ])
    >>> easing.evaluate(quad, 0, 5.0, 10.0, 0.0, 1.0, 1.70158, 0.8, 0.0, derivative=1)
    array(0.1)
    """
    d = int(derivative)
    if d != derivative or not 0 <= d <= 3:
        raise ValueError(f"derivative must be 0, 1, 2 or 3, got {derivative!r}")
    arrays = np.broadcast_arrays(*(np.asarray(a) for a in (family, direction)),
                                 *(np.asarray(a, dtype=float) for a in
                                   (time, duration, begin, change, back, amplitude, period)))
    shape = arrays[0].shape
    fam, dirn = (np.asarray(a).astype(np.int64).ravel() for a in arrays[:2])
    tm, dur, b0, ch, bk, amp, per = (np.asarray(a, dtype=float).ravel() for a in arrays[2:])
    out = np.empty(tm.shape, dtype=float)
    bad = (fam < 0) | (fam >= len(FAMILIES))
    if bad.any():
        raise ValueError(f"family id {int(fam[bad][0])} is not in 0..{len(FAMILIES) - 1}")
    combos = np.unique(fam * 3 + dirn) if len(fam) else np.empty(0, np.int64)
    with np.errstate(divide="ignore", invalid="ignore"):
        for code in combos:
            f_id, d_id = divmod(int(code), 3)
            m = (fam == f_id) & (dirn == d_id)
            if f_id == _ELASTIC:
                out[m] = _elastic(d_id, tm[m], dur[m], b0[m], ch[m], amp[m], per[m], d)
                continue
            g = _g(f_id, d_id, tm[m] / dur[m], d, bk[m])
            out[m] = b0[m] + ch[m] * g if d == 0 else ch[m] * g / dur[m] ** d
    if d == 0 and exact_ends:
        out = np.where(tm == 0.0, b0, out)
        out = np.where(tm == dur, b0 + ch, out)
    return out.reshape(shape)

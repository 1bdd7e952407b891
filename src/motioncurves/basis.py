r"""Polynomial bases on a segment and exact change-of-basis matrices.

A polynomial of degree ``d`` is a vector in a ``(d+1)``-dimensional space; a *basis* turns it into
``d+1`` coefficients and a change of basis is a ``(d+1, d+1)`` matrix (notes, section 3.3).  This
module derives every such matrix exactly in rational arithmetic (:class:`fractions.Fraction`),
rounds it once to float64 and caches the result.  Nothing is typed in: binomials, Gram matrices,
inverses and the B-spline recursion are all computed.

Conventions
-----------
* **Coefficient order: lowest power first** (``numpy.polynomial`` order):
  ``coeffs = [a_0, a_1, ..., a_d]`` means ``a_0 + a_1 x + ... + a_d x^d``.  Note that
  :class:`scipy.interpolate.PPoly` (and ``numpy.polyval``) list the *highest* power first, so
  ``PPoly(c[::-1, None], [t0, t1])`` is the same segment.  :class:`scipy.interpolate.BPoly` lists
  Bernstein coefficients in the same order as here (``b_0`` first).
* Coefficient arrays have the coefficient index on **axis 0**: shape ``(d+1,)`` or ``(d+1, ...)``;
  the trailing axes are independent polynomials (channels, segments) and broadcast against the
  evaluation points.  A matrix ``M`` acts as ``new = M @ old`` (``np.tensordot(M, old, 1)`` for
  stacked coefficients; :func:`apply_matrix`).
* A segment is ``[t0, t0 + h]`` with local variables ``s = t - t0`` (time units) and
  ``u = s / h`` in ``[0, 1]``.  The three named bases of :func:`change_of_basis` are

  ``"power"``      ``p = sum_k a_k s^k`` -- powers of ``(t - t0)`` in time units
                   (with ``h = 1`` these are the powers of ``u``);
  ``"bernstein"``  ``p = sum_j b_j B_{j,d}(u)``, ``B_{j,d}(u) = C(d,j) u^j (1-u)^(d-j)``
                   (Bezier control ordinates; they do not depend on ``h``);
  ``"hermite"``    cubic only: ``[p0, p1, m0, m1]`` = values and slopes *in time units* at the
                   two ends of the segment.

Formulas (all derived in exact arithmetic)
------------------------------------------
* power (in u) -> Bernstein: ``b_j = sum_{i<=j} C(j,i)/C(d,i) a_i``
  (from ``u^i = sum_{j>=i} C(j,i)/C(d,i) B_{j,d}(u)``).
* Bernstein -> power (in u): ``a_i = sum_{j<=i} (-1)^(i-j) C(d,i) C(i,j) b_j``
  (binomial expansion of ``(1-u)^(d-j)``).  The two are derived independently and are inverse.
* shift by ``c`` (powers of ``x`` -> powers of ``x - c``): ``a'_j = sum_{k>=j} C(k,j) c^(k-j) a_k``.
* scale (powers of ``u`` -> powers of ``s = h u``): ``a'_k = h^(-k) a_k``.
* Hermite: the matrix ``power -> hermite`` *is* the four end functionals ``p(0), p(h), p'(0),
  p'(h)`` applied to the monomials ``s^k``: rows ``[1, 0, 0, 0]``, ``[1, h, h^2, h^3]``,
  ``[0, 1, 0, 0]``, ``[0, 1, 2h, 3h^2]``; ``hermite -> power`` is its exact (Gauss-Jordan) inverse.
  On the unit interval it yields the classical ``h00 = 2u^3 - 3u^2 + 1``, ``h10 = u^3 - 2u^2 + u``,
  ``h01 = -2u^3 + 3u^2``, ``h11 = u^3 - u^2``, and in Bernstein form
  ``[p0, p0 + h m0/3, p1 - h m1/3, p1]``.
* ``h``-dependence: with ``g_power = diag(h^k)``, ``g_bernstein = I``, ``g_hermite = diag(1,1,h,h)``
  (each maps time-unit coefficients to unit-interval coefficients),
  ``change_of_basis(src, dst, d, h) = g_dst^-1 . U(src -> dst) . g_src`` with ``U`` the
  unit-interval matrix.
* cardinal: geometry ``[p_{i-1}, p_i, p_{i+1}, p_{i+2}]`` -> Hermite data on the unit interval with
  ``m_i = (1 - tension)(p_{i+1} - p_{i-1})/2`` -> power in u (tension 0: Catmull-Rom).
* uniform B-spline of degree d: pieces of the cardinal B-spline ``N_d`` from the Cox-de Boor
  recursion ``N_d(x) = x/d N_{d-1}(x) + (d+1-x)/d N_{d-1}(x-1)``, ``N_0 = 1`` on ``[0, 1)``.
* degree elevation by ``r``: ``c'_j = sum_i C(d,i) C(r,j-i) / C(d+r,j) c_i``.
* least-squares reduction ``n -> m`` (L2 on ``[0, 1]``): ``R = G_mm^-1 G_mn`` with Gram entries
  ``int_0^1 B_{i,m} B_{j,n} du = C(m,i) C(n,j) / ((m+n+1) C(m+n, i+j))``.

Caching and exactness
---------------------
Matrices that depend only on integers (degree) or on a tension are cached (``functools.lru_cache``)
and returned as **read-only** float64 arrays, each entry the correctly rounded exact value.
Matrices that depend on a continuous parameter (``h``, ``origin``) are computed on every call as a
diagonal scaling of a cached unit matrix (each entry within a few ulps of the exact value), accept
array-valued ``h``/``origin`` (result shape ``h.shape + (n, n)``) and are returned as new arrays.
Every matrix has an ``..._exact`` twin returning a numpy object array of ``Fraction`` (floats are
converted to ``Fraction`` exactly), suitable for exact tests: ``M_exact @ coeffs_as_fractions``.

Conditioning
------------
The Bernstein <-> power matrices on ``[0, 1]`` are ill conditioned.  ``bernstein_to_power(d)`` has
integer entries up to the multinomial ``max d!/(j!(i-j)!(d-i)!)`` (210 at d = 7, 4200 at d = 10)
and infinity norm ``max_i C(d,i) 2^i`` (its last row alone sums to ``2^d``; the worst row grows
like ``3^d``), while ``power_to_bernstein(d)`` has entries in ``[0, 1]`` and infinity norm ``d+1``
(its last row is all ones: ``b_d = p(1)``).  The 2-norm condition number is, for d = 0..10,
1, 2.6, 7.7, 23, 70, 209, 630, 1.9e3, 5.7e3, 1.7e4, 5.2e4: growth by a factor ~3 per degree.

Measured round-trip error ``max |M_back @ M_fwd - I|`` (worst of both orders, float64 with the
correctly rounded cached matrices; reproduce with :func:`roundtrip_error`):

====== ======== ====== ======== ====== ======== ====== ========
degree error    degree error    degree error    degree error
====== ======== ====== ======== ====== ======== ====== ========
0      0        3      1.1e-16  6      2.9e-15  9      9.6e-14
1      0        4      1.1e-16  7      4.8e-15  10     1.9e-13
2      0        5      1.1e-15  8      9.3e-15  11     4.8e-13
====== ======== ====== ======== ====== ======== ====== ========

So round trips are the identity to 1e-12 through degree 11 (the requirement is degree 7, met
with a margin of ~200x).  Beyond that the error keeps growing by ~3x per degree: 2.1e-12 at
degree 12, 1.7e-11 at 14, 7e-9 at 20, 1e-6 at 25, 2e-4 at 30 and O(1) near degree 38, where the
power form no longer determines the Bernstein coefficients at all.  A coefficient vector pushed
through the power form loses about ``log10(cond)`` digits, so for high degrees keep the Bernstein
form and evaluate with de Casteljau (:func:`bernstein_eval`, backward stable on ``[0, 1]``).

Time units: power coefficients in ``(t - t0)`` on a segment of length ``h`` are the unit ones
scaled by ``h^-k``.  That scaling is exact in rational arithmetic and costs only a few ulps per
entry in float, but values recovered from such coefficients are accurate only relative to
``max(|p|, |h p'|, ..., |h^d p^(d)/d!|)`` (e.g. a Hermite segment with ``h = 1e6`` loses about
six digits in ``p1`` relative to ``|p1|`` when ``|h m| ~ 1e6 |p1|``), and ``h^d`` overflows float64
once ``d |log10 h| > 308``.  The unit Hermite matrices have entries at most 3 and round trip
to 5.6e-17.
"""

from __future__ import annotations

import math
import operator
from fractions import Fraction
from functools import lru_cache
from numbers import Rational
from typing import Any, Literal, cast

import numpy as np
import numpy.typing as npt

__all__ = [
    "BASES",
    "BasisName",
    "apply_matrix",
    "bernstein_basis",
    "bernstein_eval",
    "bernstein_to_hermite",
    "bernstein_to_hermite_exact",
    "bernstein_to_power",
    "bernstein_to_power_exact",
    "cardinal_matrix",
    "cardinal_matrix_exact",
    "catmull_rom_matrix",
    "catmull_rom_matrix_exact",
    "change_of_basis",
    "change_of_basis_exact",
    "convert",
    "elevate",
    "elevation_matrix",
    "elevation_matrix_exact",
    "hermite_to_bernstein",
    "hermite_to_bernstein_exact",
    "hermite_to_power",
    "hermite_to_power_exact",
    "horner",
    "power_to_bernstein",
    "power_to_bernstein_exact",
    "power_to_hermite",
    "power_to_hermite_exact",
    "reduce",
    "reduction_matrix",
    "reduction_matrix_exact",
    "roundtrip_error",
    "scale_matrix",
    "scale_matrix_exact",
    "shift_matrix",
    "shift_matrix_exact",
    "shift_power",
    "uniform_bspline_matrix",
    "uniform_bspline_matrix_exact",
]

BasisName = Literal["power", "bernstein", "hermite"]
#: Names accepted by :func:`change_of_basis` (``"hermite"`` is cubic only).
BASES: tuple[BasisName, ...] = ("power", "bernstein", "hermite")

FloatArray = npt.NDArray[np.float64]
ObjectArray = npt.NDArray[np.object_]
ExactMatrix = tuple[tuple[Fraction, ...], ...]
Scalar = int | float | Fraction
#: evaluation points: anything numpy accepts, or a bare ``Fraction`` (exact evaluation)
Points = npt.ArrayLike | Fraction

# --------------------------------------------------------------------------------------------
# small exact helpers
# --------------------------------------------------------------------------------------------


def _degree(degree: int, name: str = "degree") -> int:
    if isinstance(degree, bool):
        raise TypeError(f"{name} must be an integer, not bool")
    try:
        d = operator.index(degree)
    except TypeError:
        raise TypeError(f"{name} must be an integer, got {type(degree).__name__}") from None
    if d < 0:
        raise ValueError(f"{name} must be >= 0, got {d}")
    return d


def _fraction(x: Any, name: str) -> Fraction:
    """Exact rational value of a finite real scalar (floats convert exactly)."""
    if isinstance(x, Fraction):
        return x
    if isinstance(x, bool):
        raise TypeError(f"{name} must be a real number, not bool")
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, Rational):
        return Fraction(int(x.numerator), int(x.denominator))
    try:
        return Fraction(x)
    except (ValueError, OverflowError):
        raise ValueError(f"{name} must be finite, got {x!r}") from None
    except TypeError:
        raise TypeError(f"{name} must be a real number, got {type(x).__name__}") from None


def _nonzero_fraction(x: Any, name: str) -> Fraction:
    f = _fraction(x, name)
    if f == 0:
        raise ValueError(f"{name} must be nonzero")
    return f


def _float_param(x: Any, name: str, nonzero: bool) -> FloatArray:
    a = np.asarray(x, dtype=np.float64)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    if nonzero and np.any(a == 0):
        raise ValueError(f"{name} must be nonzero")
    return a


def _identity(n: int) -> ExactMatrix:
    return tuple(tuple(Fraction(int(i == j)) for j in range(n)) for i in range(n))


def _matmul(a: ExactMatrix, b: ExactMatrix) -> ExactMatrix:
    bt = tuple(zip(*b, strict=True))
    return tuple(
        tuple(sum((x * y for x, y in zip(row, col, strict=True)), Fraction(0)) for col in bt) for row in a
    )


def _inverse(a: ExactMatrix) -> ExactMatrix:
    """Exact Gauss-Jordan inverse (raises ZeroDivisionError if singular)."""
    n = len(a)
    aug = [list(row) + [Fraction(int(i == j)) for j in range(n)] for i, row in enumerate(a)]
    for col in range(n):
        pivot = next((r for r in range(col, n) if aug[r][col] != 0), None)
        if pivot is None:
            raise ZeroDivisionError("singular matrix")
        aug[col], aug[pivot] = aug[pivot], aug[col]
        inv_p = 1 / aug[col][col]
        aug[col] = [v * inv_p for v in aug[col]]
        for r in range(n):
            if r != col and aug[r][col] != 0:
                f = aug[r][col]
                aug[r] = [v - f * w for v, w in zip(aug[r], aug[col], strict=True)]
    return tuple(tuple(row[n:]) for row in aug)


def _scale_rows_cols(m: ExactMatrix, rows: tuple[Fraction, ...], cols: tuple[Fraction, ...]) -> ExactMatrix:
    return tuple(tuple(v * rows[i] * cols[j] for j, v in enumerate(row)) for i, row in enumerate(m))


def _to_object(m: ExactMatrix) -> ObjectArray:
    out = np.empty((len(m), len(m[0])), dtype=object)
    for i, row in enumerate(m):
        for j, v in enumerate(row):
            out[i, j] = v
    return out


def _to_float(m: ExactMatrix) -> FloatArray:
    out = np.array([[float(v) for v in row] for row in m], dtype=np.float64)
    out.setflags(write=False)
    return out


@lru_cache(maxsize=128)
def _binom(n: int, k: int) -> int:
    return math.comb(n, k) if 0 <= k <= n else 0


@lru_cache(maxsize=128)
def _binom_table(d: int) -> FloatArray:
    """``T[j, k] = C(k, j)`` for 0 <= j, k <= d (upper triangular Pascal matrix)."""
    t = np.array([[float(_binom(k, j)) for k in range(d + 1)] for j in range(d + 1)])
    t.setflags(write=False)
    return t


def _read_only(a: FloatArray) -> FloatArray:
    a.setflags(write=False)
    return a


# --------------------------------------------------------------------------------------------
# power <-> Bernstein on the unit interval
# --------------------------------------------------------------------------------------------


@lru_cache(maxsize=128)
def _p2b_exact(d: int) -> ExactMatrix:
    return tuple(tuple(Fraction(_binom(j, i), _binom(d, i)) for i in range(d + 1)) for j in range(d + 1))


@lru_cache(maxsize=128)
def _b2p_exact(d: int) -> ExactMatrix:
    return tuple(
        tuple(Fraction((-1) ** (i - j) * _binom(d, i) * _binom(i, j)) for j in range(d + 1))
        for i in range(d + 1)
    )


@lru_cache(maxsize=128)
def _p2b_float(d: int) -> FloatArray:
    return _to_float(_p2b_exact(d))


@lru_cache(maxsize=128)
def _b2p_float(d: int) -> FloatArray:
    return _to_float(_b2p_exact(d))


def power_to_bernstein(degree: int) -> FloatArray:
    r"""The matrix from power to Bernstein coefficients on the unit interval.

    Parameters
    ----------
    degree : int
        The degree :math:`d \ge 0`.

    Returns
    -------
    numpy.ndarray, shape (d+1, d+1)
        ``M`` with ``bern = M @ power`` (powers of :math:`u \in [0, 1]`); cached, read-only.

    Raises
    ------
    TypeError
        When ``degree`` is not an integer (``bool`` included).
    ValueError
        When ``degree`` is negative.

    Notes
    -----
    :math:`M_{ji} = \binom{j}{i} / \binom{d}{i}` for :math:`i \le j` (lower triangular), because
    :math:`u^i = \sum_{j=i}^{d} \frac{\binom{j}{i}}{\binom{d}{i}} B_{j,d}(u)`. Entries in
    :math:`[0, 1]` and infinity norm :math:`d+1` (the last row is all ones: :math:`b_d = p(1)`):
    this direction is benign; its inverse :func:`bernstein_to_power` is the ill-conditioned one.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.power_to_bernstein(3) @ [3, -1, 2, 1]    # notes eq. 5 -> eq. 8
    array([3.        , 2.66666667, 3.        , 5.        ])
    """
    return _p2b_float(_degree(degree))


def power_to_bernstein_exact(degree: int) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`power_to_bernstein`.

    Parameters
    ----------
    degree : int
        The degree, >= 0.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`power_to_bernstein` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.power_to_bernstein_exact(3)[1]]
    ['1', '1/3', '0', '0']
    """
    return _to_object(_p2b_exact(_degree(degree)))


def bernstein_to_power(degree: int) -> FloatArray:
    r"""The matrix from Bernstein to power coefficients on the unit interval.

    Parameters
    ----------
    degree : int
        The degree :math:`d \ge 0`.

    Returns
    -------
    numpy.ndarray, shape (d+1, d+1)
        ``M`` with ``power = M @ bern`` in powers of :math:`u \in [0, 1]`; cached and read-only.

    Raises
    ------
    TypeError
        When ``degree`` is not an integer (``bool`` included).
    ValueError
        When ``degree`` is negative.

    Notes
    -----
    :math:`M_{ij} = (-1)^{i-j} \binom{d}{i} \binom{i}{j}` for :math:`j \le i` (lower triangular),
    from :math:`B_{j,d}(u) = \binom{d}{j} u^j (1-u)^{d-j}` expanded binomially. Integer entries
    growing like :math:`3^d`: this direction is the ill-conditioned one (see the module docstring
    for the measured round-trip accuracy).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.bernstein_to_power(3)
    array([[ 1.,  0.,  0.,  0.],
           [-3.,  3.,  0.,  0.],
           [ 3., -6.,  3.,  0.],
           [-1.,  3., -3.,  1.]])
    >>> basis.bernstein_to_power(3) @ [3, 8 / 3, 3, 5]   # back to the notes' t^3 + 2t^2 - t + 3
    array([ 3., -1.,  2.,  1.])
    """
    return _b2p_float(_degree(degree))


def bernstein_to_power_exact(degree: int) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`bernstein_to_power`.

    Parameters
    ----------
    degree : int
        The degree, >= 0.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`bernstein_to_power` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.bernstein_to_power_exact(2)[2]]
    ['1', '-2', '1']
    """
    return _to_object(_b2p_exact(_degree(degree)))


# --------------------------------------------------------------------------------------------
# shifts and scales of the power form
# --------------------------------------------------------------------------------------------


def _as_coeffs(coeffs: npt.ArrayLike, name: str = "coeffs") -> npt.NDArray[Any]:
    c = np.asarray(coeffs)
    if c.ndim == 0 or c.shape[0] == 0:
        raise ValueError(f"{name} must have shape (d+1,) or (d+1, ...) with d >= 0, got {c.shape}")
    if c.dtype.kind in "biu":
        c = c.astype(np.float64)
    elif c.dtype.kind not in "fcO":
        raise TypeError(f"{name} must be numeric, got dtype {c.dtype}")
    return c


def shift_power(coeffs: npt.ArrayLike, origin: Points) -> npt.NDArray[Any]:
    r"""Re-express a power-form polynomial in powers of :math:`(x - c)` (a Taylor shift).

    Parameters
    ----------
    coeffs : array_like, shape (d+1, ...)
        Power coefficients, lowest first. Object arrays of ``Fraction`` (with a ``Fraction`` or
        int origin) shift exactly.
    origin : array_like or Fraction
        The new origin :math:`c`: a scalar, or an array broadcasting against ``coeffs.shape[1:]``
        (one origin per polynomial).

    Returns
    -------
    numpy.ndarray, shape ``(d+1,) + broadcast(coeffs.shape[1:], origin.shape)``
        :math:`a'` with :math:`p(x) = \sum_j a'_j (x - c)^j`.

    Raises
    ------
    TypeError
        When ``origin`` is not numeric.
    ValueError
        When ``origin`` is not finite.

    Notes
    -----
    :math:`a'_j = p^{(j)}(c)/j! = \sum_{k \ge j} \binom{k}{j} c^{k-j} a_k`, computed by repeated
    synthetic division (the Horner scheme applied :math:`d` times, :math:`d(d+1)/2` multiply-adds),
    not by forming :func:`shift_matrix`.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    The notes' eq. 5 and 7: :math:`t^3 + 2t^2 - t + 3 = (t-1)^3 + 5(t-1)^2 + 6(t-1) + 5`.

    >>> from motioncurves import basis
    >>> basis.shift_power([3.0, -1.0, 2.0, 1.0], 1.0)
    array([5., 6., 5., 1.])
    """
    c = _as_coeffs(coeffs)
    if c.dtype == object:
        o: Any = np.asarray(origin, dtype=object)
        if o.ndim == 0:
            o = o.item()
    else:
        o = np.asarray(origin)
        if o.dtype.kind not in "biufc":
            raise TypeError("origin must be numeric")
        if not np.all(np.isfinite(o)):
            raise ValueError("origin must be finite")
    d = c.shape[0] - 1
    out_shape = np.broadcast_shapes(c.shape[1:], np.shape(o))
    dtype = object if c.dtype == object else np.result_type(c.dtype, np.asarray(o).dtype, np.float64)
    a = np.empty((d + 1, *out_shape), dtype=dtype)
    a[...] = c.reshape((c.shape[0],) + (1,) * (len(out_shape) - (c.ndim - 1)) + c.shape[1:])
    for i in range(d):
        for k in range(d - 1, i - 1, -1):
            a[k] = a[k] + o * a[k + 1]
    return a


def shift_matrix_exact(degree: int, origin: Scalar) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`shift_matrix`.

    Parameters
    ----------
    degree : int
        The degree.
    origin : int, float or Fraction
        The new origin.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`shift_matrix` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.shift_matrix_exact(2, 0.5)[0]]
    ['1', '1/2', '1/4']
    """
    d = _degree(degree)
    c = _fraction(origin, "origin")
    return _to_object(
        tuple(
            tuple(_binom(k, j) * c ** (k - j) if k >= j else Fraction(0) for k in range(d + 1))
            for j in range(d + 1)
        )
    )


def shift_matrix(degree: int, origin: npt.ArrayLike) -> FloatArray:
    r"""The matrix from powers of :math:`x` to powers of :math:`(x - c)`.

    Parameters
    ----------
    degree : int
        The degree :math:`d`.
    origin : array_like
        The new origin :math:`c` (finite); an array gives one matrix per origin.

    Returns
    -------
    numpy.ndarray, shape ``origin.shape + (d+1, d+1)``
        ``S`` with ``shifted = S @ coeffs``, computed per call.

    Raises
    ------
    ValueError
        When ``origin`` is not finite.

    Notes
    -----
    :math:`S_{jk} = \binom{k}{j} c^{k-j}` for :math:`k \ge j` (upper triangular): the Taylor
    coefficients :math:`a'_j = p^{(j)}(c)/j!`. :func:`shift_power` applies it without forming it.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.shift_matrix(3, 1.0) @ [3, -1, 2, 1]     # notes eq. 5 -> eq. 7
    array([5., 6., 5., 1.])
    """
    d = _degree(degree)
    o = _float_param(origin, "origin", nonzero=False)
    k = np.arange(d + 1)
    expo = k[None, :] - k[:, None]
    upper = expo >= 0
    powers = np.where(upper, o[..., None, None] ** np.where(upper, expo, 0), 0.0)
    return _binom_table(d) * powers


def scale_matrix_exact(degree: int, h: Scalar) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`scale_matrix`.

    Parameters
    ----------
    degree : int
        The degree.
    h : int, float or Fraction
        Segment length, nonzero.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`scale_matrix` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> str(basis.scale_matrix_exact(2, 3)[2, 2])
    '1/9'
    """
    d = _degree(degree)
    hf = _nonzero_fraction(h, "h")
    return _to_object(
        tuple(tuple(hf ** (-k) if j == k else Fraction(0) for k in range(d + 1)) for j in range(d + 1))
    )


def scale_matrix(degree: int, h: npt.ArrayLike) -> FloatArray:
    r"""The matrix from coefficients in :math:`u = (t - t_0)/h` to coefficients in :math:`s = t - t_0`.

    Parameters
    ----------
    degree : int
        The degree :math:`d`.
    h : array_like
        Segment length (finite, nonzero); an array gives one matrix per length.

    Returns
    -------
    numpy.ndarray, shape ``h.shape + (d+1, d+1)``
        :math:`\mathrm{diag}(1, h^{-1}, \dots, h^{-d})`, computed per call.

    Raises
    ------
    ValueError
        When ``h`` is not finite or is zero.

    Notes
    -----
    :math:`\sum_k c_k u^k = \sum_k (c_k h^{-k}) s^k`; the inverse is ``scale_matrix(d, 1/h)``. Values
    recovered from time-unit coefficients are accurate relative to
    :math:`\max(|p|, |h p'|, \dots)`; :math:`h^d` overflows once :math:`d |\log_{10} h| > 308`.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.scale_matrix(2, 2.0)
    array([[1.  , 0.  , 0.  ],
           [0.  , 0.5 , 0.  ],
           [0.  , 0.  , 0.25]])
    """
    d = _degree(degree)
    hh = _float_param(h, "h", nonzero=True)
    diag = hh[..., None] ** -np.arange(d + 1, dtype=np.float64)
    return diag[..., :, None] * np.eye(d + 1)


# --------------------------------------------------------------------------------------------
# evaluation
# --------------------------------------------------------------------------------------------


def _falling(k: int, m: int) -> int:
    """``k (k-1) ... (k-m+1) = k!/(k-m)!``."""
    return math.perm(k, m)


def horner(coeffs: npt.ArrayLike, x: Points, derivative: int = 0) -> npt.NDArray[Any]:
    r"""Evaluate a power-form polynomial, or a derivative, by Horner's rule.

    Parameters
    ----------
    coeffs : array_like, shape (d+1,) or (d+1, ...)
        Coefficients, lowest power first; the trailing shape broadcasts against ``x``
        (``numpy.polynomial.polynomial.polyval(x, c, tensor=False)``). Object arrays
        (``Fraction``) evaluate exactly.
    x : array_like or Fraction
        Points.
    derivative : int, default 0
        The derivative order :math:`m \ge 0`.

    Returns
    -------
    numpy.ndarray
        Values, shape ``broadcast(x.shape, coeffs.shape[1:])``.

    Raises
    ------
    ValueError
        For a negative ``derivative``.

    Notes
    -----
    :math:`((a_d x + a_{d-1}) x + \dots) x + a_0` (the notes' eq. 6): :math:`d` multiplications.
    The :math:`m`-th derivative is :math:`\sum_{k \ge m} \frac{k!}{(k-m)!} a_k x^{k-m}` (zero when
    :math:`m > d`). ``coeffs`` of shape ``(d+1, S)`` with ``x`` of shape ``(S,)`` evaluates one
    point per polynomial; ``x[:, None]`` evaluates every point for every polynomial.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.horner([3, -1, 2, 1], [0.0, 1.0, 2.0])           # t^3 + 2t^2 - t + 3
    array([ 3.,  5., 17.])
    >>> basis.horner([3, -1, 2, 1], 1.0, derivative=1)
    array(6.)
    """
    c = _as_coeffs(coeffs)
    m = _degree(derivative, "derivative")
    xa = np.asarray(x)
    if c.dtype != object and xa.dtype.kind not in "biufc":
        raise TypeError("x must be numeric")
    shape = np.broadcast_shapes(xa.shape, c.shape[1:])
    d = c.shape[0] - 1
    exact = c.dtype == object or xa.dtype == object
    dtype: Any = object if exact else np.result_type(c, xa, np.float64)
    if m > d:
        return np.full(shape, Fraction(0), dtype=object) if exact else np.zeros(shape, dtype=dtype)
    if m:
        fact = np.array([_falling(k, m) for k in range(m, d + 1)], dtype=object if exact else float)
        c = c[m:] * fact.reshape((-1,) + (1,) * (c.ndim - 1))
    r: Any = c[-1]
    for k in range(c.shape[0] - 2, -1, -1):
        r = r * xa + c[k]
    out = np.empty(shape, dtype=dtype)
    out[...] = r
    return out


def bernstein_basis(degree: int, u: npt.ArrayLike) -> FloatArray:
    r"""The Bernstein basis polynomials of a degree at given points.

    Parameters
    ----------
    degree : int
        The degree :math:`d \ge 0`.
    u : array_like
        Points (the unit interval :math:`[0, 1]` is the segment; others are valid too).

    Returns
    -------
    numpy.ndarray, shape ``u.shape + (d+1,)``
        :math:`B_{j,d}(u) = \binom{d}{j} u^j (1-u)^{d-j}`, with :math:`0^0 = 1`.

    Raises
    ------
    TypeError
        When ``degree`` is not an integer (``bool`` included).
    ValueError
        When ``degree`` is negative.

    Notes
    -----
    For a 1-D ``u`` this is the collocation matrix, so ``bernstein_basis(d, u) @ ctrl`` evaluates a
    Bézier segment with control ordinates ``ctrl``. The functions are non-negative on
    :math:`[0, 1]` and sum to 1 (a partition of unity), which makes a Bézier curve lie in the convex
    hull of its control points.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.bernstein_basis(3, [0.0, 0.5, 1.0])
    array([[1.   , 0.   , 0.   , 0.   ],
           [0.125, 0.375, 0.375, 0.125],
           [0.   , 0.   , 0.   , 1.   ]])
    """
    d = _degree(degree)
    ua = _float_param(u, "u", nonzero=False)[..., None]
    j = np.arange(d + 1, dtype=np.float64)
    binom = np.array([float(_binom(d, i)) for i in range(d + 1)])
    return np.asarray(binom * ua**j * (1.0 - ua) ** (d - j), dtype=float)


def bernstein_eval(ctrl: npt.ArrayLike, u: Points, derivative: int = 0) -> npt.NDArray[Any]:
    r"""Evaluate a Bernstein (Bézier) polynomial by de Casteljau's algorithm, vectorised.

    Parameters
    ----------
    ctrl : array_like, shape (d+1, ...)
        Bernstein coefficients (control ordinates), lowest index first; the trailing shape
        broadcasts against ``u`` as in :func:`horner`. Object arrays (``Fraction``) evaluate
        exactly.
    u : array_like or Fraction
        Points of the unit parameter.
    derivative : int, default 0
        Differentiate this many times with respect to ``u`` (divide by :math:`h^m` for time units).

    Returns
    -------
    numpy.ndarray
        Values, shape ``broadcast(u.shape, ctrl.shape[1:])``.

    Raises
    ------
    ValueError
        For a negative ``derivative``.

    Notes
    -----
    Each step replaces :math:`b_j` by :math:`(1-u) b_j + u b_{j+1}`; for :math:`u \in [0, 1]`
    these are convex combinations, so the evaluation is backward stable (prefer it to the power
    form for high degrees, whose conversion is ill conditioned: see the module docstring). The
    :math:`m`-th derivative is :math:`d!/(d-m)!` times the degree :math:`d-m` Bézier polynomial of
    the :math:`m`-th forward differences of the coefficients.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    The notes' cubic (eq. 8) has Bernstein coefficients ``[3, 8/3, 3, 5]``:

    >>> from motioncurves import basis
    >>> basis.bernstein_eval([3, 8 / 3, 3, 5], [0.0, 0.5, 1.0])
    array([3.   , 3.125, 5.   ])
    >>> basis.bernstein_eval([3, 8 / 3, 3, 5], 0.5, derivative=1)
    array(1.75)
    """
    c = _as_coeffs(ctrl, "ctrl")
    m = _degree(derivative, "derivative")
    ua = np.asarray(u)
    shape = np.broadcast_shapes(ua.shape, c.shape[1:])
    d = c.shape[0] - 1
    exact = c.dtype == object or ua.dtype == object
    dtype: Any = object if exact else np.result_type(c, ua, np.float64)
    if m > d:
        return np.full(shape, Fraction(0), dtype=object) if exact else np.zeros(shape, dtype=dtype)
    if m:
        c = np.diff(c, n=m, axis=0) * _falling(d, m)
    b = np.empty((c.shape[0], *shape), dtype=dtype)
    b[...] = c.reshape((c.shape[0],) + (1,) * (len(shape) - (c.ndim - 1)) + c.shape[1:])
    one_minus = 1 - ua
    for n in range(b.shape[0] - 1, 0, -1):
        b = one_minus * b[:n] + ua * b[1 : n + 1]
    out = np.empty(shape, dtype=dtype)
    out[...] = b[0]
    return out


def apply_matrix(m: npt.ArrayLike, coeffs: npt.ArrayLike) -> npt.NDArray[Any]:
    """Apply a change-of-basis matrix along axis 0 of stacked coefficients.

    Parameters
    ----------
    m : array_like, shape (k, n)
        The matrix.
    coeffs : array_like, shape (n, ...)
        Coefficients, one polynomial per trailing index.

    Returns
    -------
    numpy.ndarray, shape (k, ...)
        ``m @ coeffs`` contracted over axis 0 (``np.tensordot(m, coeffs, 1)``).

    Raises
    ------
    ValueError
        When ``m`` is not 2-D or its columns do not match ``coeffs.shape[0]``.

    Notes
    -----
    Every basis change here acts as ``new = M @ old`` on the coefficient axis; the trailing axes
    (channels, segments) are independent polynomials.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves import basis
    >>> power = np.array([[3.0, 0.0], [-1.0, 1.0], [2.0, 0.0], [1.0, 0.0]])  # two cubics
    >>> basis.apply_matrix(basis.power_to_bernstein(3), power)
    array([[3.        , 0.        ],
           [2.66666667, 0.33333333],
           [3.        , 0.66666667],
           [5.        , 1.        ]])
    """
    ma = np.asarray(m)
    c = np.asarray(coeffs)
    if ma.ndim != 2 or c.ndim == 0 or c.shape[0] != ma.shape[1]:
        raise ValueError(f"cannot apply a {ma.shape} matrix to coefficients of shape {c.shape}")
    flat = c.reshape(c.shape[0], -1)
    return cast(npt.NDArray[Any], (ma @ flat).reshape((ma.shape[0], *c.shape[1:])))


# --------------------------------------------------------------------------------------------
# degree elevation and reduction
# --------------------------------------------------------------------------------------------


@lru_cache(maxsize=128)
def _elevation_exact(d: int, r: int) -> ExactMatrix:
    return tuple(
        tuple(Fraction(_binom(d, i) * _binom(r, j - i), _binom(d + r, j)) for i in range(d + 1))
        for j in range(d + r + 1)
    )


@lru_cache(maxsize=128)
def _elevation_float(d: int, r: int) -> FloatArray:
    return _to_float(_elevation_exact(d, r))


def elevation_matrix(degree: int, times: int = 1) -> FloatArray:
    r"""The matrix raising Bernstein coefficients from degree ``d`` to ``d + times``.

    Parameters
    ----------
    degree : int
        The degree :math:`d`.
    times : int, default 1
        The degrees :math:`r` to add.

    Returns
    -------
    numpy.ndarray, shape (d+r+1, d+1)
        ``E`` with ``elevated = E @ ctrl``; cached and read-only.

    Raises
    ------
    TypeError
        When ``degree`` or ``times`` is not an integer.
    ValueError
        When either is negative.

    Notes
    -----
    :math:`c'_j = \sum_i \binom{d}{i}\binom{r}{j-i} / \binom{d+r}{j} \, c_i`, from multiplying
    :math:`\sum_i c_i B_{i,d}` by :math:`1 = ((1-u) + u)^r`. Entries in :math:`[0, 1]`, rows sum
    to 1.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.elevation_matrix(1)
    array([[1. , 0. ],
           [0.5, 0.5],
           [0. , 1. ]])
    """
    return _elevation_float(_degree(degree), _degree(times, "times"))


def elevation_matrix_exact(degree: int, times: int = 1) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`elevation_matrix`.

    Parameters
    ----------
    degree : int
        The degree.
    times : int, default 1
        The degrees to add.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`elevation_matrix` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.elevation_matrix_exact(2)[1]]
    ['1/3', '2/3', '0']
    """
    return _to_object(_elevation_exact(_degree(degree), _degree(times, "times")))


def elevate(ctrl: npt.ArrayLike, times: int = 1) -> npt.NDArray[Any]:
    r"""Degree elevation of Bernstein coefficients: the same polynomial with more control points.

    Parameters
    ----------
    ctrl : array_like, shape (d+1, ...)
        Bernstein coefficients. Object arrays (``Fraction``) are elevated exactly.
    times : int, default 1
        How many degrees to add.

    Returns
    -------
    numpy.ndarray, shape (d+1+times, ...)
        The coefficients of degree ``d + times``.

    Raises
    ------
    ValueError
        For a negative ``times``.

    Notes
    -----
    Each step is :math:`c'_j = \frac{j}{d+1} c_{j-1} + \left(1 - \frac{j}{d+1}\right) c_j`,
    :math:`j = 0, \dots, d+1`, which leaves the polynomial unchanged (multiply by
    :math:`(1-u) + u = 1`).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.elevate([0.0, 1.0, 0.0])
    array([0.        , 0.66666667, 0.66666667, 0.        ])
    """
    c = _as_coeffs(ctrl, "ctrl")
    r = _degree(times, "times")
    for _ in range(r):
        n1 = c.shape[0]  # = d + 1
        if c.dtype == object:
            alpha: npt.NDArray[Any] = np.array([Fraction(j, n1) for j in range(1, n1)], dtype=object)
        else:
            alpha = np.arange(1, n1, dtype=np.float64) / n1
        alpha = alpha.reshape((-1,) + (1,) * (c.ndim - 1))
        new = np.empty((n1 + 1, *c.shape[1:]), dtype=c.dtype)
        new[0] = c[0]
        new[-1] = c[-1]
        new[1:-1] = alpha * c[:-1] + (1 - alpha) * c[1:]
        c = new
    return c


@lru_cache(maxsize=128)
def _reduction_exact(n: int, m: int) -> ExactMatrix:
    def gram(p: int, q: int) -> ExactMatrix:
        return tuple(
            tuple(
                Fraction(_binom(p, i) * _binom(q, j), (p + q + 1) * _binom(p + q, i + j))
                for j in range(q + 1)
            )
            for i in range(p + 1)
        )

    return _matmul(_inverse(gram(m, m)), gram(m, n))


@lru_cache(maxsize=128)
def _reduction_float(n: int, m: int) -> FloatArray:
    return _to_float(_reduction_exact(n, m))


def _reduction_args(degree_from: int, degree_to: int) -> tuple[int, int]:
    n = _degree(degree_from, "degree_from")
    m = _degree(degree_to, "degree_to")
    if m > n:
        raise ValueError(f"cannot reduce degree {n} to higher degree {m} (use elevate)")
    return n, m


def reduction_matrix(degree_from: int, degree_to: int) -> FloatArray:
    r"""The L2-best degree reduction matrix of Bernstein coefficients, degree ``n`` to ``m``.

    Parameters
    ----------
    degree_from : int
        The degree :math:`n`.
    degree_to : int
        The degree :math:`m \le n`.

    Returns
    -------
    numpy.ndarray, shape (m+1, n+1)
        ``R`` with ``reduced = R @ ctrl``; cached and read-only.

    Raises
    ------
    ValueError
        When ``degree_to > degree_from`` or a degree is negative.

    Notes
    -----
    The best :math:`q` of degree :math:`m` to :math:`p` of degree :math:`n` satisfies the normal
    equations :math:`G_{mm} q = G_{mn} p` with Gram entries

    .. math::

        (G_{pq})_{ij} = \int_0^1 B_{i,p} B_{j,q} \, du
        = \frac{\binom{p}{i}\binom{q}{j}}{(p+q+1)\binom{p+q}{i+j}},

    so :math:`R = G_{mm}^{-1} G_{mn}`, computed exactly and rounded once, and
    :math:`R \, E_{m \to n} = I` exactly. :math:`R` itself is benign (max :math:`|R|` is 0.96 for
    5 to 3, at most 2.1 for every :math:`n \le 12`).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.reduction_matrix(2, 1)
    array([[ 0.83333333,  0.33333333, -0.16666667],
           [-0.16666667,  0.33333333,  0.83333333]])
    """
    return _reduction_float(*_reduction_args(degree_from, degree_to))


def reduction_matrix_exact(degree_from: int, degree_to: int) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`reduction_matrix`.

    Parameters
    ----------
    degree_from : int
        The degree n.
    degree_to : int
        The degree m <= n.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`reduction_matrix` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.reduction_matrix_exact(2, 1)[0]]
    ['5/6', '1/3', '-1/6']
    """
    return _to_object(_reduction_exact(*_reduction_args(degree_from, degree_to)))


def reduce(ctrl: npt.ArrayLike, degree: int) -> npt.NDArray[Any]:
    r"""Least-squares degree reduction of Bernstein coefficients (L2 on :math:`[0, 1]`).

    Parameters
    ----------
    ctrl : array_like, shape (n+1, ...)
        Bernstein coefficients of degree :math:`n`.
    degree : int
        The target degree :math:`m \le n`.

    Returns
    -------
    numpy.ndarray, shape (m+1, ...)
        ``reduction_matrix(n, m) @ ctrl`` (the exact matrix for object arrays); a copy when
        ``m == n``.

    Raises
    ------
    ValueError
        When ``degree`` exceeds the degree of ``ctrl``.

    Notes
    -----
    The best approximation in :math:`\|p - q\|^2 = \int_0^1 (p - q)^2 \, du`; exact (up to
    rounding) when the polynomial has degree at most :math:`m`. See :func:`reduction_matrix`.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.reduce(basis.elevate([1.0, 2.0, 0.0], 2), 2)   # elevation undone
    array([1., 2., 0.])
    """
    c = _as_coeffs(ctrl, "ctrl")
    n, m = _reduction_args(c.shape[0] - 1, degree)
    if m == n:
        return c.copy()
    mat = _to_object(_reduction_exact(n, m)) if c.dtype == object else _reduction_float(n, m)
    return apply_matrix(mat, c)


# --------------------------------------------------------------------------------------------
# cubic Hermite
# --------------------------------------------------------------------------------------------


@lru_cache(maxsize=128)
def _p2h_unit_exact() -> ExactMatrix:
    # Rows are the Hermite data functionals applied to the monomials u^k: p(0), p(1), p'(0), p'(1).
    d = 3
    return (
        tuple(Fraction(int(k == 0)) for k in range(d + 1)),
        tuple(Fraction(1) for _ in range(d + 1)),
        tuple(Fraction(int(k == 1)) for k in range(d + 1)),
        tuple(Fraction(k) for k in range(d + 1)),
    )


@lru_cache(maxsize=128)
def _h2p_unit_exact() -> ExactMatrix:
    return _inverse(_p2h_unit_exact())


def _g_exact(basis: BasisName, d: int, h: Fraction) -> tuple[Fraction, ...]:
    """Diagonal mapping time-unit coefficients of ``basis`` to unit-interval coefficients."""
    if basis == "power":
        return tuple(h**k for k in range(d + 1))
    if basis == "bernstein":
        return tuple(Fraction(1) for _ in range(d + 1))
    return (Fraction(1), Fraction(1), h, h)


def _g_float(basis: BasisName, d: int, h: FloatArray) -> FloatArray:
    if basis == "power":
        return h[..., None] ** np.arange(d + 1, dtype=np.float64)
    if basis == "bernstein":
        return cast(FloatArray, np.ones(h.shape + (d + 1,)))
    one = np.ones_like(h)
    return cast(FloatArray, np.stack([one, one, h, h], axis=-1))


def _check_basis(name: str, degree: int) -> BasisName:
    if name not in BASES:
        raise ValueError(f"unknown basis {name!r}; expected one of {BASES}")
    if name == "hermite" and degree != 3:
        raise ValueError(f"the hermite basis is cubic only (degree 3), got degree {degree}")
    return name


def _to_power_unit(basis: BasisName, d: int) -> ExactMatrix:
    if basis == "power":
        return _identity(d + 1)
    if basis == "bernstein":
        return _b2p_exact(d)
    return _h2p_unit_exact()


def _from_power_unit(basis: BasisName, d: int) -> ExactMatrix:
    if basis == "power":
        return _identity(d + 1)
    if basis == "bernstein":
        return _p2b_exact(d)
    return _p2h_unit_exact()


@lru_cache(maxsize=128)
def _change_unit_exact(src: BasisName, dst: BasisName, d: int) -> ExactMatrix:
    if src == dst:
        return _identity(d + 1)
    return _matmul(_from_power_unit(dst, d), _to_power_unit(src, d))


@lru_cache(maxsize=128)
def _change_unit_float(src: BasisName, dst: BasisName, d: int) -> FloatArray:
    return _to_float(_change_unit_exact(src, dst, d))


def change_of_basis_exact(src: str, dst: str, degree: int, h: Scalar = 1) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`change_of_basis`.

    Parameters
    ----------
    src, dst : {"power", "bernstein", "hermite"}
        The bases.
    degree : int
        The degree.
    h : int, float or Fraction, default 1
        Segment length, nonzero.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`change_of_basis` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.change_of_basis_exact("power", "bernstein", 2)[1]]
    ['1', '1/2', '0']
    """
    d = _degree(degree)
    s, t = _check_basis(src, d), _check_basis(dst, d)
    hf = _nonzero_fraction(h, "h")
    unit = _change_unit_exact(s, t, d)
    rows = tuple(1 / g for g in _g_exact(t, d, hf))
    return _to_object(_scale_rows_cols(unit, rows, _g_exact(s, d, hf)))


def change_of_basis(src: str, dst: str, degree: int, h: npt.ArrayLike = 1.0) -> FloatArray:
    r"""The matrix from one basis to another on a segment :math:`[t_0, t_0 + h]`.

    Parameters
    ----------
    src, dst : {"power", "bernstein", "hermite"}
        The bases (:data:`BASES`): ``"power"`` = powers of :math:`(t - t_0)` in time units,
        ``"bernstein"`` = control ordinates on the segment, ``"hermite"`` = ``[p0, p1, m0, m1]``
        with slopes in time units (degree 3 only).
    degree : int
        The degree :math:`d`.
    h : array_like, default 1.0
        Segment length (finite, nonzero); an array gives one matrix per length.

    Returns
    -------
    numpy.ndarray, shape ``h.shape + (d+1, d+1)``
        ``M`` with ``dst_coeffs = M @ src_coeffs``. For scalar ``h == 1`` the cached read-only
        matrix itself; otherwise a new array.

    Raises
    ------
    ValueError
        For an unknown basis, ``"hermite"`` with a degree other than 3, or a bad ``h``.

    Notes
    -----
    :math:`M = g_{dst}^{-1} \, U_{src \to dst} \, g_{src}` with :math:`U` the unit-interval matrix
    (derived exactly and rounded once) and :math:`g` the scaling from time-unit to unit-interval
    coefficients: :math:`g_{power} = \mathrm{diag}(h^k)`, :math:`g_{bernstein} = I`,
    :math:`g_{hermite} = \mathrm{diag}(1, 1, h, h)`. On the unit interval the Hermite basis is the
    classical :math:`h_{00} = 2u^3 - 3u^2 + 1`, :math:`h_{10} = u^3 - 2u^2 + u`,
    :math:`h_{01} = -2u^3 + 3u^2`, :math:`h_{11} = u^3 - u^2`.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.change_of_basis("hermite", "bernstein", 3, 3.0) @ [0.0, 1.0, 1.0, 0.0]
    array([0., 1., 1., 1.])
    """
    d = _degree(degree)
    s, t = _check_basis(src, d), _check_basis(dst, d)
    unit = _change_unit_float(s, t, d)
    hh = _float_param(h, "h", nonzero=True)
    if hh.ndim == 0 and hh == 1.0:
        return unit
    rows = 1.0 / _g_float(t, d, hh)
    cols = _g_float(s, d, hh)
    return unit * rows[..., :, None] * cols[..., None, :]


def convert(coeffs: npt.ArrayLike, src: str, dst: str, h: Scalar = 1.0) -> npt.NDArray[Any]:
    """Convert coefficients from one basis to another on a segment of length ``h``.

    Parameters
    ----------
    coeffs : array_like, shape (d+1, ...)
        Coefficients in basis ``src``, one polynomial per trailing index. Object arrays
        (``Fraction``) convert exactly.
    src, dst : {"power", "bernstein", "hermite"}
        The bases (see :func:`change_of_basis`).
    h : float or Fraction, default 1.0
        Segment length shared by all polynomials (use :func:`change_of_basis` with an array ``h``
        for one length per segment).

    Returns
    -------
    numpy.ndarray, shape (d+1, ...)
        The coefficients in basis ``dst``.

    Raises
    ------
    ValueError
        For an unknown basis or a bad ``h`` (see :func:`change_of_basis`).

    Notes
    -----
    ``convert(c, src, dst, h) = change_of_basis(src, dst, d, h) @ c``, with the exact matrix for
    object arrays.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    The notes' cubic :math:`t^3 + 2t^2 - t + 3` (eq. 5) in the Bernstein basis (eq. 8) and as
    Hermite data on :math:`[0, 1]`:

    >>> from motioncurves import basis
    >>> basis.convert([3, -1, 2, 1], "power", "bernstein")
    array([3.        , 2.66666667, 3.        , 5.        ])
    >>> basis.convert([3, -1, 2, 1], "power", "hermite")
    array([ 3.,  5., -1.,  6.])
    """
    c = _as_coeffs(coeffs)
    d = c.shape[0] - 1
    if c.dtype == object:
        return apply_matrix(change_of_basis_exact(src, dst, d, h), c)
    return apply_matrix(change_of_basis(src, dst, d, float(h)), c)


def hermite_to_power(h: npt.ArrayLike = 1.0) -> FloatArray:
    r"""The matrix from Hermite data to power coefficients in :math:`(t - t_0)`.

    Parameters
    ----------
    h : array_like, default 1.0
        Segment length (finite, nonzero); an array gives one matrix per length.

    Returns
    -------
    numpy.ndarray, shape ``h.shape + (4, 4)``
        ``M`` with ``[a0, a1, a2, a3] = M @ [p0, p1, m0, m1]`` (slopes in time units).

    Raises
    ------
    ValueError
        When ``h`` is not finite or is zero.

    Notes
    -----
    The exact inverse of the end-point functionals :func:`power_to_hermite`:

    .. math::

        a_0 = p_0, \quad a_1 = m_0, \quad
        a_2 = \frac{3(p_1 - p_0)/h - 2m_0 - m_1}{h}, \quad
        a_3 = \frac{2(p_0 - p_1)/h + m_0 + m_1}{h^2}.

    Equal to ``change_of_basis("hermite", "power", 3, h)``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.hermite_to_power(1.0) @ [0.0, 1.0, 0.0, 0.0]   # smoothstep 3u^2 - 2u^3
    array([ 0.,  0.,  3., -2.])
    """
    return change_of_basis("hermite", "power", 3, h)


def hermite_to_power_exact(h: Scalar = 1) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`hermite_to_power`.

    Parameters
    ----------
    h : int, float or Fraction, default 1
        Segment length, nonzero.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`hermite_to_power` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.hermite_to_power_exact(2)[3]]
    ['1/4', '-1/4', '1/4', '1/4']
    """
    return change_of_basis_exact("hermite", "power", 3, h)


def power_to_hermite(h: npt.ArrayLike = 1.0) -> FloatArray:
    """The end-point functionals: power coefficients in :math:`(t - t_0)` to Hermite data.

    Parameters
    ----------
    h : array_like, default 1.0
        Segment length (finite, nonzero); an array gives one matrix per length.

    Returns
    -------
    numpy.ndarray, shape ``h.shape + (4, 4)``
        ``M`` with ``[p(t0), p(t0+h), p'(t0), p'(t0+h)] = M @ [a0, a1, a2, a3]``.

    Raises
    ------
    ValueError
        When ``h`` is not finite or is zero.

    Notes
    -----
    Rows :math:`[1, 0, 0, 0]`, :math:`[1, h, h^2, h^3]`, :math:`[0, 1, 0, 0]`,
    :math:`[0, 1, 2h, 3h^2]`: the four functionals applied to the monomials. Its exact inverse is
    :func:`hermite_to_power`.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.power_to_hermite(2.0)
    array([[ 1.,  0.,  0.,  0.],
           [ 1.,  2.,  4.,  8.],
           [ 0.,  1.,  0.,  0.],
           [ 0.,  1.,  4., 12.]])
    """
    return change_of_basis("power", "hermite", 3, h)


def power_to_hermite_exact(h: Scalar = 1) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`power_to_hermite`.

    Parameters
    ----------
    h : int, float or Fraction, default 1
        Segment length, nonzero.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`power_to_hermite` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.power_to_hermite_exact(3)[3]]
    ['0', '1', '6', '27']
    """
    return change_of_basis_exact("power", "hermite", 3, h)


def hermite_to_bernstein(h: npt.ArrayLike = 1.0) -> FloatArray:
    r"""The matrix from Hermite data to cubic Bézier ordinates on a segment of length ``h``.

    Parameters
    ----------
    h : array_like, default 1.0
        Segment length (finite, nonzero); an array gives one matrix per length.

    Returns
    -------
    numpy.ndarray, shape ``h.shape + (4, 4)``
        ``M`` with ``[b0, b1, b2, b3] = M @ [p0, p1, m0, m1]``.

    Raises
    ------
    ValueError
        When ``h`` is not finite or is zero.

    Notes
    -----
    :math:`[p_0,\ p_0 + h m_0/3,\ p_1 - h m_1/3,\ p_1]`: a Hermite segment is the Bézier segment
    whose inner control points sit a third of the way along the end tangents. This is why USD's
    and Maya's non-weighted tangents, and glTF's ``CUBICSPLINE``, are Bézier handles of a third of
    the interval.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.hermite_to_bernstein(3.0) @ [0.0, 1.0, 1.0, 0.0]
    array([0., 1., 1., 1.])
    """
    return change_of_basis("hermite", "bernstein", 3, h)


def hermite_to_bernstein_exact(h: Scalar = 1) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`hermite_to_bernstein`.

    Parameters
    ----------
    h : int, float or Fraction, default 1
        Segment length, nonzero.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`hermite_to_bernstein` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.hermite_to_bernstein_exact(3)[1]]
    ['1', '0', '1', '0']
    """
    return change_of_basis_exact("hermite", "bernstein", 3, h)


def bernstein_to_hermite(h: npt.ArrayLike = 1.0) -> FloatArray:
    """The matrix from cubic Bézier ordinates to Hermite data on a segment of length ``h``.

    Parameters
    ----------
    h : array_like, default 1.0
        Segment length (finite, nonzero); an array gives one matrix per length.

    Returns
    -------
    numpy.ndarray, shape ``h.shape + (4, 4)``
        ``M`` with ``[p0, p1, m0, m1] = M @ [b0, b1, b2, b3]``.

    Raises
    ------
    ValueError
        When ``h`` is not finite or is zero.

    Notes
    -----
    The end values are the end ordinates and the end slopes are three times the end legs of the
    control polygon over the length: :math:`m_0 = 3(b_1 - b_0)/h`, :math:`m_1 = 3(b_3 - b_2)/h`.
    This is what a graph editor's handle at a third of the interval means.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.bernstein_to_hermite(2.0) @ [0.0, 1.0, 1.0, 0.0]
    array([ 0. ,  0. ,  1.5, -1.5])
    """
    return change_of_basis("bernstein", "hermite", 3, h)


def bernstein_to_hermite_exact(h: Scalar = 1) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`bernstein_to_hermite`.

    Parameters
    ----------
    h : int, float or Fraction, default 1
        Segment length, nonzero.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`bernstein_to_hermite` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.bernstein_to_hermite_exact(3)[2]]
    ['-1', '1', '0', '0']
    """
    return change_of_basis_exact("bernstein", "hermite", 3, h)


# --------------------------------------------------------------------------------------------
# cardinal / Catmull-Rom and uniform B-splines
# --------------------------------------------------------------------------------------------


@lru_cache(maxsize=128)
def _cardinal_exact(tension: Fraction) -> ExactMatrix:
    s = (1 - tension) / 2
    z, one = Fraction(0), Fraction(1)
    # geometry [p_{i-1}, p_i, p_{i+1}, p_{i+2}] -> unit Hermite data [p_i, p_{i+1}, m_i, m_{i+1}]
    geometry_to_hermite = (
        (z, one, z, z),
        (z, z, one, z),
        (-s, z, s, z),
        (z, -s, z, s),
    )
    return _matmul(_h2p_unit_exact(), geometry_to_hermite)


@lru_cache(maxsize=128)
def _cardinal_float(tension: Fraction) -> FloatArray:
    return _to_float(_cardinal_exact(tension))


def cardinal_matrix(tension: float = 0.0) -> FloatArray:
    r"""The uniform cardinal-spline matrix: four points of geometry to power coefficients.

    Parameters
    ----------
    tension : float, default 0.0
        The tension :math:`\tau`; 0 is Catmull-Rom, 1 gives zero tangents.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ``M`` with ``power = M @ [p_{i-1}, p_i, p_{i+1}, p_{i+2}]`` in powers of :math:`u`;
        cached per tension and read-only.

    Raises
    ------
    ValueError
        When ``tension`` is not finite.

    Notes
    -----
    The segment from :math:`p_i` (:math:`u = 0`) to :math:`p_{i+1}` (:math:`u = 1`) is the cubic
    Hermite with tangents per unit :math:`u`

    .. math::

        m_i = (1 - \tau)\frac{p_{i+1} - p_{i-1}}{2}, \qquad
        m_{i+1} = (1 - \tau)\frac{p_{i+2} - p_i}{2},

    so :math:`M = H \, G(\tau)` with :math:`H` = ``hermite_to_power(1)``. The curve interpolates
    its points and is :math:`C^1` (not :math:`C^2`) at them. The keyed mode ``cardinal`` uses the
    same slopes with non-uniform keys (:mod:`motioncurves.tangents.classic`).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).
    .. [3] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974.

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.cardinal_matrix(0.5) @ [0.0, 0.0, 1.0, 1.0]   # power coefficients in u
    array([ 0.  ,  0.25,  2.25, -1.5 ])
    """
    return _cardinal_float(_fraction(tension, "tension"))


def cardinal_matrix_exact(tension: Scalar = 0) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`cardinal_matrix`.

    Parameters
    ----------
    tension : int, float or Fraction, default 0
        The tension.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`cardinal_matrix` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.cardinal_matrix_exact(0)[1]]
    ['-1/2', '0', '1/2', '0']
    """
    return _to_object(_cardinal_exact(_fraction(tension, "tension")))


def catmull_rom_matrix() -> FloatArray:
    r"""The uniform Catmull-Rom matrix, ``cardinal_matrix(0)``.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ``M`` with ``power = M @ [p_{i-1}, p_i, p_{i+1}, p_{i+2}]`` in powers of :math:`u`:
        :math:`\frac{1}{2}` ``[[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]]``.

    Notes
    -----
    Tangents :math:`m_i = (p_{i+1} - p_{i-1})/2`: each point's slope is the central difference of
    its neighbours, so the curve interpolates and is :math:`C^1`. See :func:`cardinal_matrix`.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).
    .. [3] Catmull, E. and R. Rom, "A class of local interpolating splines", in *Computer Aided
       Geometric Design*, Academic Press, 1974.

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.catmull_rom_matrix() * 2
    array([[ 0.,  2.,  0.,  0.],
           [-1.,  0.,  1.,  0.],
           [ 2., -5.,  4., -1.],
           [-1.,  3., -3.,  1.]])
    """
    return _cardinal_float(Fraction(0))


def catmull_rom_matrix_exact() -> ObjectArray:
    """Exact (``Fraction``) version of :func:`catmull_rom_matrix`.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`catmull_rom_matrix` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.catmull_rom_matrix_exact()[2]]
    ['1', '-5/2', '2', '-1/2']
    """
    return _to_object(_cardinal_exact(Fraction(0)))


@lru_cache(maxsize=128)
def _cardinal_bspline_pieces(d: int) -> tuple[tuple[Fraction, ...], ...]:
    """Power coefficients (in ``u``) of the pieces of the cardinal B-spline ``N_d`` on ``[k, k+1]``.

    ``N_d`` is supported on ``[0, d+1]``; piece ``k`` is ``N_d(k + u)`` for ``u in [0, 1)``.
    Cox-de Boor with integer knots: ``N_d(x) = x/d N_{d-1}(x) + (d+1-x)/d N_{d-1}(x-1)``.
    """
    if d == 0:
        return ((Fraction(1),),)
    prev = _cardinal_bspline_pieces(d - 1)
    zero = (Fraction(0),) * d

    def times_linear(p: tuple[Fraction, ...], c0: Fraction, c1: Fraction) -> list[Fraction]:
        # (c0 + c1 u) * p(u), p of degree d-1 -> degree d
        out = [Fraction(0)] * (d + 1)
        for i, v in enumerate(p):
            out[i] += c0 * v
            out[i + 1] += c1 * v
        return out

    pieces = []
    for k in range(d + 1):
        left = prev[k] if k <= d - 1 else zero  # N_{d-1}(k + u)
        right = prev[k - 1] if k >= 1 else zero  # N_{d-1}(k - 1 + u)
        a = times_linear(left, Fraction(k, d), Fraction(1, d))  # x/d, x = k + u
        b = times_linear(right, Fraction(d + 1 - k, d), Fraction(-1, d))  # (d+1-x)/d
        pieces.append(tuple(x + y for x, y in zip(a, b, strict=True)))
    return tuple(pieces)


@lru_cache(maxsize=128)
def _bspline_exact(d: int) -> ExactMatrix:
    pieces = _cardinal_bspline_pieces(d)
    # control point P_j (j = 0..d) contributes N_d(d - j + u): piece d - j, as column j
    return tuple(tuple(pieces[d - j][k] for j in range(d + 1)) for k in range(d + 1))


@lru_cache(maxsize=128)
def _bspline_float(d: int) -> FloatArray:
    return _to_float(_bspline_exact(d))


def uniform_bspline_matrix(degree: int) -> FloatArray:
    r"""The uniform B-spline matrix: :math:`d+1` consecutive control points to power coefficients.

    Parameters
    ----------
    degree : int
        The degree :math:`d \ge 0`.

    Returns
    -------
    numpy.ndarray, shape (d+1, d+1)
        ``M`` with ``power = M @ [P_0, ..., P_d]`` in powers of :math:`u \in [0, 1)`; cached and
        read-only.

    Raises
    ------
    TypeError
        When ``degree`` is not an integer (``bool`` included).
    ValueError
        When ``degree`` is negative.

    Notes
    -----
    With integer knots the segment influenced by :math:`P_0, \dots, P_d` is
    :math:`\sum_j P_j N_d(d - j + u)`, with :math:`N_d` the cardinal B-spline of the Cox-de Boor
    recursion :math:`N_d(x) = \frac{x}{d} N_{d-1}(x) + \frac{d+1-x}{d} N_{d-1}(x-1)`,
    :math:`N_0 = 1` on :math:`[0, 1)`. Column :math:`j` holds the power coefficients of piece
    :math:`d - j`. Consecutive segments join with :math:`C^{d-1}` continuity whatever the control
    points; the curve does not pass through them. Degree 3 gives
    :math:`\frac{1}{6}` ``[[1, 4, 1, 0], [-3, 0, 3, 0], [3, -6, 3, 0], [-1, 3, -3, 1]]``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).
    .. [3] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001.

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.uniform_bspline_matrix(3) * 6
    array([[ 1.,  4.,  1.,  0.],
           [-3.,  0.,  3.,  0.],
           [ 3., -6.,  3.,  0.],
           [-1.,  3., -3.,  1.]])
    """
    return _bspline_float(_degree(degree))


def uniform_bspline_matrix_exact(degree: int) -> ObjectArray:
    """Exact (``Fraction``) version of :func:`uniform_bspline_matrix`.

    Parameters
    ----------
    degree : int
        The degree, >= 0.

    Returns
    -------
    numpy.ndarray
        An object array of :class:`fractions.Fraction`, the exact matrix (floats given as
        parameters are converted to ``Fraction`` exactly).

    Notes
    -----
    Derived in rational arithmetic as :func:`uniform_bspline_matrix` is; that function returns this matrix rounded
    once to float64 (each entry the correctly rounded value). For exact tests:
    ``M_exact @ coeffs_as_fractions``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> [str(x) for x in basis.uniform_bspline_matrix_exact(3)[0]]
    ['1/6', '2/3', '1/6', '0']
    """
    return _to_object(_bspline_exact(_degree(degree)))


# --------------------------------------------------------------------------------------------
# diagnostics
# --------------------------------------------------------------------------------------------


def roundtrip_error(src: str, dst: str, degree: int) -> float:
    r"""The round-trip error of a pair of change-of-basis matrices, measured in float64.

    Parameters
    ----------
    src, dst : {"power", "bernstein", "hermite"}
        The bases.
    degree : int
        The degree.

    Returns
    -------
    float
        :math:`\max |M_{dst \to src} M_{src \to dst} - I|` over both orders, on the unit interval.

    Notes
    -----
    The measurement behind the conditioning table of the module docstring: the correctly rounded
    matrices multiply to the identity within 1e-12 through degree 11, the error growing about
    threefold per degree.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011,
       section 3.3 (representation and change of basis).
    .. [2] Farin, G., *Curves and Surfaces for CAGD: A Practical Guide*, 5th ed., Morgan Kaufmann,
       2002 (Bernstein polynomials, degree elevation and reduction).

    Examples
    --------
    >>> from motioncurves import basis
    >>> basis.roundtrip_error("power", "bernstein", 3) < 1e-15
    True
    """
    d = _degree(degree)
    fwd = change_of_basis(src, dst, d)
    back = change_of_basis(dst, src, d)
    eye = np.eye(d + 1)
    return float(max(np.max(np.abs(back @ fwd - eye)), np.max(np.abs(fwd @ back - eye))))

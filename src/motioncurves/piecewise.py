"""The evaluation engine: one packed table of segments, one place that evaluates.

A motion curve is a spline: a piecewise function over breakpoints t_0 < t_1 < ... < t_n, whose
segment s holds for t_s <= t < t_{s+1} (right-continuous). Segments come in three kinds:

``POLY``
    a polynomial in (t - t_s), coefficients lowest power first (numpy.polynomial's order; scipy's
    PPoly lists them highest first), any degree. Step, linear, Hermite, natural and B-spline
    pieces are all of this kind.
``BEZIER``
    a parametric cubic Bezier (x(u), y(u)), u in [0, 1], with x(0) = t_s and x(1) = t_{s+1};
    evaluated at t by solving x(u) = t (a safeguarded Newton iteration, accurate to about 1e-15
    in u) then y(u). x must be monotone in u (anti-regression is the caller's job). Derivatives
    follow from the chain rule, dy/dt = y'(u) / x'(u), up to the third.
``EASING``
    one of Penner's easing families between two values (:mod:`motioncurves.easing`).

Many channels live in one :class:`SegmentTable` of flat contiguous arrays (breakpoints, kinds,
coefficient rows, offsets per channel) with each channel's extrapolation rule (constant, linear,
cycle, cycle with offset, ping-pong, with repetition counts, or ``EXTEND``: the end segments
continued, as PPoly(extrapolate=True)), and :func:`evaluate` evaluates every channel at a set of
times without a Python loop per sample or per segment. A single channel is a :class:`Piecewise`,
which also offers the calculus: exact derivative, antiderivative and integrals, real roots,
extrema and value ranges for polynomial segments (numerical, documented, for the others),
continuity at every knot, splitting (Taylor shift / de Casteljau), joining, restriction, and
conversion to and from scipy's PPoly and BPoly.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from math import factorial
from typing import TYPE_CHECKING, Any, TypeAlias, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import basis
from .errors import shown
from .extrapolation import (
    CONSTANT,
    CYCLE,
    CYCLE_OFFSET,
    EXTEND,
    LINEAR,
    OSCILLATE,
    SEAM_NEAR,
    SEAM_START,
    repetition_index,
)

if TYPE_CHECKING:
    from scipy.interpolate import BPoly, PPoly

#: What an evaluation takes as one time and returns a float for (a Python or numpy scalar), and
#: what it takes as many times and returns an array of their shape for (an array, 0-d included,
#: or nested sequences): the ``@overload`` s of the ``__call__`` of curves.
ScalarTime: TypeAlias = float | np.integer[Any] | np.floating[Any]
ArrayTimes: TypeAlias = NDArray[Any] | Sequence[float] | Sequence[Sequence[float]]

POLY, BEZIER, EASING = 0, 1, 2
KIND_NAMES = ("poly", "bezier", "easing")
MIN_WIDTH = 8
#: samples evaluated per chunk: bounds the temporaries of the numpy path.
CHUNK = 1 << 16
#: the maximum derivative order for Bezier and easing segments.
MAX_NONPOLY_DERIVATIVE = 3

__all__ = [
    "POLY", "BEZIER", "EASING", "EndRule", "Piecewise", "SegmentTable", "evaluate", "solve_bezier_x",
]


@dataclass(frozen=True, slots=True)
class EndRule:
    r"""The engine's extrapolation of one side of one channel.

    Parameters
    ----------
    mode : int, default EXTEND
        An engine code of :mod:`motioncurves.extrapolation`: ``CONSTANT``, ``LINEAR``, ``CYCLE``,
        ``CYCLE_OFFSET``, ``OSCILLATE``, or ``EXTEND`` (the end segment continued, as scipy's
        ``PPoly(extrapolate=True)``).
    value : float, default 0.0
        The anchor value: the held value of ``CONSTANT``, the line's value at the end of the
        domain for ``LINEAR``.
    slope : float, default 0.0
        The line's slope, per time unit.
    count : int, default 0
        Repetitions of a cycling mode on this side (0: forever).
    beyond : int, default CONSTANT
        What follows the ``count`` repetitions: ``CONSTANT`` or ``LINEAR``, with ``value`` and
        ``slope``.
    seam : int, default SEAM_NEAR
        Which repetition owns an exact repetition boundary: ``SEAM_NEAR`` (Blender),
        ``SEAM_FAR`` (Maya), ``SEAM_START`` (USD Ts).

    Notes
    -----
    After the domain :math:`[t_0, t_n]`, with :math:`P = t_n - t_0`, ``LINEAR`` is
    :math:`v + m (t - t_n)`; a cycle maps :math:`t` to :math:`t - kP` in the domain (``CYCLE``),
    adds :math:`k\,\Delta` to the value (``CYCLE_OFFSET``, :math:`\Delta` the piecewise's
    ``cycle_delta``) or reflects every odd repetition, :math:`t \mapsto t_n - (t - t_0 - kP)`
    (``OSCILLATE``); the same before :math:`t_0`. The repetition index :math:`k` and the seams are
    defined in :mod:`motioncurves.extrapolation`.

    References
    ----------
    .. [1] Blender manual, "F-Curve Modifiers: Cycles",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/modifiers.html
    .. [2] OpenUSD, "Ts: Extrapolation", https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> from motioncurves.extrapolation import LINEAR
    >>> from motioncurves.piecewise import EndRule, Piecewise
    >>> p = Piecewise.from_poly([0, 1], [[0, 1]], post=EndRule(LINEAR, value=1.0, slope=2.0))
    >>> p(3.0)
    5.0
    """

    mode: int = EXTEND
    value: float = 0.0
    slope: float = 0.0
    count: int = 0
    beyond: int = CONSTANT
    seam: int = SEAM_NEAR


def _frozen(a: np.ndarray) -> np.ndarray:
    """``a`` as a read-only array: itself when it is read-only already, else a read-only copy (an
    immutable value never shares a writeable buffer with its caller)."""
    if a.flags.writeable:
        a = a.copy()
        a.flags.writeable = False
    return a


def derivative_order(derivative: object) -> int:
    """``derivative`` as a non-negative ``int``: an integer, or a float with an integral value
    (``1.0``); anything else is a ``ValueError`` (``TypeError`` for a non-number) naming it."""
    if isinstance(derivative, (bool, np.bool_)):
        raise TypeError(f"derivative must be an integer order, got {shown(derivative)}")
    if isinstance(derivative, (int, np.integer)):
        d = int(derivative)
    elif isinstance(derivative, (float, np.floating)):
        if not (np.isfinite(derivative) and float(derivative).is_integer()):
            raise ValueError(f"derivative must be a whole number (an order 0, 1, 2 ...), got {shown(derivative)}")
        d = int(derivative)
    else:
        raise TypeError(f"derivative must be an integer order, got {type(derivative).__name__} {shown(derivative)}")
    if d < 0:
        raise ValueError(f"derivative must be a non-negative integer, got {shown(derivative)}")
    return d


def check_out(out: object, shape: tuple[int, ...]) -> np.ndarray:
    """``out`` checked as numpy checks ``out=`` where no cast is allowed (``numpy.dot``,
    ``casting="no"``): a float64 array of ``shape`` (any strides).

    A ufunc's default ``same_kind`` casting would let a float32 ``out`` round every value to
    7 digits without a word; the result here is float64, so ``out`` must be too.

    Raises
    ------
    TypeError
        ``out`` is not a numpy array, or its dtype is not float64.
    ValueError
        ``out`` has another shape.
    """
    if not isinstance(out, np.ndarray):
        raise TypeError(f"out must be a numpy array, got {type(out).__name__}")
    if out.shape != shape:
        raise ValueError(f"out has shape {out.shape}; the result has shape {shape}")
    if out.dtype != np.float64:
        raise TypeError(f"out has dtype {out.dtype}; it must be float64, the result's dtype (no cast is made: "
                        f"np.empty({shape}) makes one)")
    return out


def as_times(times: object, name: str = "times") -> NDArray[np.float64]:
    """``times`` as a float64 array, refusing what is not real numbers (``None``, strings, complex,
    datetimes), as numpy's ufuncs do, where ``np.asarray(x, dtype=float)`` would turn ``None``
    into NaN and ``"3"`` into 3.0.

    Raises
    ------
    TypeError
        ``times`` (or an element of it) is not a real number.
    """
    t = np.asarray(times)
    kind = t.dtype.kind
    if kind in "fiub":
        return t.astype(np.float64, copy=False)
    if kind == "O" and not any(x is None or isinstance(x, (str, bytes, complex)) for x in t.flat):
        try:
            return t.astype(np.float64)
        except (TypeError, ValueError):
            pass
    what = "None" if times is None else (repr(times) if isinstance(times, (str, bytes)) else
                                         f"{type(times).__name__} of dtype {t.dtype}")
    raise TypeError(f"{name} must be real numbers, got {what}")


def as_bound(x: object, name: str) -> float:
    """One real number (an integration bound, a level): ``TypeError`` naming ``name`` otherwise
    (a string such as ``"0"`` too, as numpy refuses ``np.add("0", 1)``)."""
    if isinstance(x, (str, bytes, bool, np.bool_)) or x is None:
        raise TypeError(f"{name} must be a real number, got {x!r}")
    a = np.asarray(x)
    if a.ndim != 0 or a.dtype.kind not in "fiu":
        raise TypeError(f"{name} must be a real number, got {shown(x)}")
    return float(a)


def shaped_result(times: object, shape: tuple[int, ...], flat: np.ndarray,
                  out: np.ndarray | None) -> NDArray[np.float64] | float:
    """A flat result of an evaluation at ``times`` shaped as numpy returns it: a float for a
    Python or numpy scalar, an array of ``shape`` (0-d for a 0-d array) otherwise, or written
    into ``out`` (checked by :func:`check_out`) and ``out`` returned."""
    if out is not None:
        check_out(out, shape)
        out[...] = flat.reshape(shape)
        return out
    if not shape and not isinstance(times, np.ndarray):
        return float(flat[0])
    return flat.reshape(shape)


def _as_breaks(breaks: object, name: str = "breaks") -> np.ndarray:
    b = np.asarray(breaks, dtype=float)
    if b.ndim != 1 or len(b) < 2:
        raise ValueError(f"{name} must be a 1-D array of at least 2 breakpoints, got shape {b.shape}")
    bad = np.flatnonzero(~np.isfinite(b))
    if len(bad):
        raise ValueError(f"{name}[{bad[0]}] is {float(b[bad[0]])!r}: breakpoints must be finite")
    d = np.diff(b)
    bad = np.flatnonzero(d <= 0)
    if len(bad):
        i = bad[0]
        what = "duplicate" if d[i] == 0 else "unsorted"
        raise ValueError(
            f"{name}[{i + 1}] = {float(b[i + 1])!r} is {what}: breakpoints must be strictly increasing "
            f"(previous {float(b[i])!r})"
        )
    return b


@dataclass(frozen=True, eq=False)
class Piecewise:
    r"""One channel of the engine: breakpoints, a kind and a coefficient row per segment, end rules.

    Parameters
    ----------
    breaks : numpy.ndarray
        Breakpoints :math:`t_0 < t_1 < \dots < t_n`, finite, shape (n + 1,).
    kinds : numpy.ndarray
        Segment kinds, shape (n,): ``POLY`` (0), ``BEZIER`` (1) or ``EASING`` (2).
    coef : numpy.ndarray
        One row per segment, shape (n, W). ``POLY``: the coefficients :math:`c_j` of
        :math:`\sum_j c_j (t - t_s)^j`, lowest power first (numpy.polynomial's order; scipy's
        ``PPoly.c`` is the transpose, highest power first). ``BEZIER``: the control points'
        :math:`x_0..x_3` then :math:`y_0..y_3` (W >= 8). ``EASING``: family, direction, begin, end,
        back, amplitude, period (W >= 8).
    pre, post : EndRule, default EndRule()
        Extrapolation before :math:`t_0` and after :math:`t_n` (default: the end segments
        continued).
    cycle_delta : float, default 0.0
        The value offset per repetition of ``cycle_offset`` after the domain.
    knot_values : numpy.ndarray, optional
        The value a segment takes exactly at its left breakpoint where that differs from its
        formula (NaN: none); Maya's step-next segments hold the next key's value but pass
        through their own key.
    pre_cycle_delta : float, optional
        The offset per repetition before the domain (default ``cycle_delta``; they differ for
        dual-valued end keys, where each side's repetitions join the values the keyed range is
        approached with).
    bounded : bool, default False
        Defined on its domain only: NaN outside it, derivatives too (scipy's
        ``extrapolate=False``); the end rules are then not used.

    Raises
    ------
    ValueError
        For breakpoints that are not finite and strictly increasing, coefficients of the wrong
        shape or not finite, unknown kinds, rows too narrow for Bézier or easing segments, or a
        Bézier whose :math:`x_0, x_3` are not its breakpoints.

    Notes
    -----
    Segment :math:`s` holds for :math:`t_s \le t < t_{s+1}` (right-continuous). A ``BEZIER``
    segment is :math:`(x(u), y(u)) = \sum_i B_{i,3}(u) (x_i, y_i)` with Bernstein polynomials
    :math:`B_{i,3}(u) = \binom{3}{i} u^i (1-u)^{3-i}`, evaluated at :math:`t` by solving
    :math:`x(u) = t` (:func:`solve_bezier_x`); its derivatives follow by the chain rule,
    :math:`dy/dt = y'(u)/x'(u)`, :math:`d^2y/dt^2 = (y'' x' - y' x'') / x'^3`, up to the third.
    The calculus (:meth:`derivative`, :meth:`antiderivative`, :meth:`integrate`, :meth:`roots`,
    :meth:`extrema`) is exact for polynomial segments, as scipy's ``PPoly``; :meth:`continuity`
    gives, per interior knot, the highest order :math:`k` with the one-sided limits of
    :math:`f, f', \dots, f^{(k)}` equal (-1: the values jump). An immutable value: its arrays
    are read-only (copies of writeable inputs).

    References
    ----------
    .. [1] de Boor, C., *A Practical Guide to Splines*, revised ed., Springer, 2001 (the
       piecewise-polynomial representation).
    .. [2] SciPy, ``scipy.interpolate.PPoly``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.PPoly.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.piecewise import Piecewise
    >>> p = Piecewise.from_poly([0, 1, 2], [[0, 1], [1, -1]])  # a tent: t, then 1 - (t - 1)
    >>> p(np.array([0.5, 1.5]))
    array([0.5, 0.5])
    >>> p.integrate(0, 2), p.derivative()(0.5)
    (1.0, 1.0)
    >>> p.continuity()  # C0 at the knot t = 1: the slope jumps from 1 to -1
    array([0])
    """

    breaks: np.ndarray
    kinds: np.ndarray
    coef: np.ndarray
    pre: EndRule = EndRule()
    post: EndRule = EndRule()
    cycle_delta: float = 0.0
    knot_values: np.ndarray | None = None
    pre_cycle_delta: float | None = None
    bounded: bool = False

    def __post_init__(self) -> None:
        b = _as_breaks(self.breaks)
        n = len(b) - 1
        c = np.asarray(self.coef, dtype=float)
        if c.ndim == 1:
            c = c[:, None]
        if c.ndim != 2 or c.shape[0] != n:
            raise ValueError(f"coef must have shape (n_segments={n}, width), got {c.shape}")
        bad = np.argwhere(~np.isfinite(c))
        if len(bad):
            s, j = bad[0]
            raise ValueError(f"coef[{s}, {j}] is {float(c[s, j])!r}: coefficients must be finite")
        k = np.asarray(self.kinds, dtype=np.int8)
        if k.shape != (n,):
            raise ValueError(f"kinds must have shape ({n},), got {k.shape}")
        bad1 = np.flatnonzero((k < POLY) | (k > EASING))
        if len(bad1):
            raise ValueError(f"kinds[{bad1[0]}] is {k[bad1[0]]}: expected 0 (poly), 1 (bezier) or 2 (easing)")
        nonpoly = k != POLY
        if nonpoly.any() and c.shape[1] < MIN_WIDTH:
            raise ValueError(f"bezier and easing rows need width >= {MIN_WIDTH}, got {c.shape[1]}")
        for s in np.flatnonzero(k == BEZIER):
            x = c[s, :4]
            if not (np.isclose(x[0], b[s], rtol=1e-12, atol=0) and np.isclose(x[3], b[s + 1], rtol=1e-12, atol=0)):
                raise ValueError(
                    f"bezier segment {s}: x0, x3 = {float(x[0])!r}, {float(x[3])!r} must equal its breakpoints "
                    f"{float(b[s])!r}, {float(b[s + 1])!r}"
                )
        kv = None
        if self.knot_values is not None:
            kv = np.asarray(self.knot_values, dtype=float)
            if kv.shape != (n,):
                raise ValueError(f"knot_values must have shape ({n},), got {kv.shape}")
        object.__setattr__(self, "breaks", _frozen(b))
        object.__setattr__(self, "coef", _frozen(c))
        object.__setattr__(self, "kinds", _frozen(k))
        object.__setattr__(self, "knot_values", None if kv is None else _frozen(kv))
        object.__setattr__(self, "bounded", bool(self.bounded))

    # -- construction ------------------------------------------------------------------------
    @classmethod
    def from_poly(cls, breaks: Sequence[float] | np.ndarray, coef: Sequence[Sequence[float]] | np.ndarray,
                  **kw: object) -> Piecewise:
        """Polynomial segments; ``coef[s]`` lowest power first in (t - breaks[s])."""
        c = np.atleast_2d(np.asarray(coef, dtype=float))
        b = np.asarray(breaks, dtype=float)
        return cls(b, np.zeros(len(b) - 1, np.int8), c, **kw)  # type: ignore[arg-type]

    @classmethod
    def from_ppoly(cls, pp: PPoly) -> Piecewise:
        """From scipy.interpolate.PPoly (its ``c`` is highest power first, shape (k+1, n)).

        ``pp.extrapolate`` is kept: ``True`` continues the end polynomials (``EXTEND`` on both
        sides), ``False`` gives a ``bounded`` curve (NaN outside ``[x_0, x_n]``), ``'periodic'``
        repeats the domain on both sides with the seam rule ``start``: scipy maps ``x`` to
        ``x_0 + (x - x_0) mod (x_n - x_0)``, so every period owns its start (at ``x_n`` the value
        is the one at ``x_0``).

        Zero-length intervals (repeated breakpoints, as ``PPoly.from_spline`` makes at a
        B-spline's repeated end knots) hold no time of their own and are dropped, with one
        exception PPoly imposes: beyond each end, and at ``x_n`` itself, it evaluates the *end
        interval's* polynomial, even when that interval is empty. When that polynomial is not the
        neighbouring interval's continued (``from_spline``'s always are), the curve it describes
        has a value and an extrapolation motioncurves cannot hold, and the conversion is refused.

        Raises
        ------
        ValueError
            for vector-valued PPoly, no interval of non-zero length, or such an end interval.
        """
        c = np.asarray(pp.c, dtype=float)
        if c.ndim != 2:
            raise ValueError("only scalar-valued PPoly can be converted")
        return cls._from_scipy(np.asarray(pp.x, dtype=float), c[::-1].T, pp.extrapolate, "PPoly")

    @classmethod
    def from_bpoly(cls, bp: BPoly) -> Piecewise:
        """From scipy.interpolate.BPoly (Bernstein coefficients per interval); ``bp.extrapolate``
        is kept as for :meth:`from_ppoly`. Zero-length intervals are dropped (scipy itself
        evaluates an empty end interval of a BPoly to NaN)."""
        c = np.asarray(bp.c, dtype=float)
        if c.ndim != 2:
            raise ValueError("only scalar-valued BPoly can be converted")
        x = np.asarray(bp.x, dtype=float)
        k = c.shape[0] - 1
        h = np.diff(x)
        keep = h > 0
        power_u = basis.bernstein_to_power(k) @ c[:, keep]  # (k+1, n) coefficients in u
        scale = h[keep][None, :] ** -np.arange(k + 1)[:, None]
        coef = np.zeros((len(h), k + 1))
        coef[keep] = (power_u * scale).T
        return cls._from_scipy(x, coef, bp.extrapolate, "BPoly", check_ends=False)

    @classmethod
    def _from_scipy(cls, x: np.ndarray, coef: np.ndarray, extrapolate: Any, what: str, *,
                    check_ends: bool = True) -> Piecewise:
        """Intervals ``x`` (non-decreasing, scipy's) with power coefficients ``coef`` (n, k+1)
        lowest first, zero-length intervals dropped, and scipy's ``extrapolate``."""
        if x.ndim != 1 or len(x) < 2 or not np.all(np.isfinite(x)):
            raise ValueError(f"the {what} breakpoints must be a 1-D array of at least 2 finite numbers")
        h = np.diff(x)
        if np.any(h < 0):
            raise ValueError(f"the {what} breakpoints must not decrease")
        full = np.flatnonzero(h > 0)
        if not len(full):
            raise ValueError(f"the {what} has no interval of non-zero length")
        first, last = int(full[0]), int(full[-1])
        periodic = isinstance(extrapolate, str) and extrapolate == "periodic"
        if not periodic and extrapolate not in (True, False, None):
            raise ValueError(f"unknown {what} extrapolate {extrapolate!r}; expected True, False or 'periodic'")
        if check_ends and not periodic:
            ends = []
            if last < len(h) - 1:
                ends.append(("after", len(h) - 1, basis.shift_power(coef[last], h[last]), x[-1]))
            if first > 0 and extrapolate:
                ends.append(("before", 0, coef[first], x[0]))
            for where, i, cont, at in ends:
                own = coef[i]
                scale = max(1.0, float(np.max(np.abs(cont))), float(np.max(np.abs(own))))
                if not np.allclose(own, cont, rtol=0.0, atol=1e-9 * scale):
                    raise ValueError(
                        f"interval {i} of the {what} is empty (at x = {float(at)!r}) and holds a polynomial of its "
                        f"own, which {what} evaluates {where} the end"
                        + (" and at the last breakpoint" if where == "after" else "")
                        + ": it is not the neighbouring interval's continued, and a curve cannot hold that"
                    )
        breaks = np.concatenate([x[full], [x[last + 1]]])
        rows = np.ascontiguousarray(coef[full])
        if periodic:
            rule = EndRule(CYCLE, seam=SEAM_START)
            return cls.from_poly(breaks, rows, pre=rule, post=rule)
        return cls.from_poly(breaks, rows, pre=EndRule(EXTEND), post=EndRule(EXTEND),
                             bounded=extrapolate is False)

    # -- properties ----------------------------------------------------------------------------
    @property
    def n_segments(self) -> int:
        return len(self.breaks) - 1

    @property
    def domain(self) -> tuple[float, float]:
        return float(self.breaks[0]), float(self.breaks[-1])

    @property
    def is_polynomial(self) -> bool:
        return bool(np.all(self.kinds == POLY))

    @property
    def degree(self) -> int:
        """Highest non-zero power over the polynomial segments (3 for Bezier/easing ones)."""
        if not self.is_polynomial:
            return max(3, _poly_degree(self.coef[self.kinds == POLY]))
        return _poly_degree(self.coef)

    @cached_property
    def table(self) -> SegmentTable:
        """This channel packed alone (a bounded curve's table continues its end segments; calling
        the curve applies the NaN outside the domain)."""
        return SegmentTable._pack([self])

    # -- evaluation ----------------------------------------------------------------------------
    @overload
    def __call__(self, times: ScalarTime, derivative: int = 0, out: None = None, *,
                 fast: bool | None = None) -> float: ...
    @overload
    def __call__(self, times: ArrayTimes, derivative: int = 0,
                 out: NDArray[np.float64] | None = None, *,
                 fast: bool | None = None) -> NDArray[np.float64]: ...
    @overload
    def __call__(self, times: ArrayLike, derivative: int = 0,
                 out: NDArray[np.float64] | None = None, *,
                 fast: bool | None = None) -> NDArray[np.float64] | float: ...
    def __call__(self, times: ArrayLike, derivative: int = 0,
                 out: NDArray[np.float64] | None = None, *,
                 fast: bool | None = None) -> NDArray[np.float64] | float:
        """Value (or a derivative, per time unit) at ``times``, shaped as numpy does.

        Parameters
        ----------
        times : array_like
            Times in the curve's unit, of any shape.
        derivative : int, optional
            The derivative order (0: the value).
        out : numpy.ndarray, optional
            An array of ``times``' shape that receives the result (and is returned), as numpy's
            ``out=``; it must be float64 (no cast is made, as for ``numpy.dot``).
        fast : bool, optional
            The compiled kernels, as for :func:`evaluate`: ``None`` (default) uses them once they
            are loaded, ``True`` loads and uses them now, ``False`` is the numpy path (the
            reference; one number then also takes it, not the compiled scalar kernel).

        Returns
        -------
        float or numpy.ndarray
            A float for a Python or numpy scalar, else an array of ``times``' shape (a 0-d array
            for a 0-d array, as scipy's splines do); ``out`` when it is given.

        Raises
        ------
        ValueError
            ``out`` of another shape, or a derivative order that is not a non-negative integer.
        TypeError
            ``out`` that is not a float64 array, or ``times`` that are not real numbers (``None``,
            strings).
        """
        cls = times.__class__
        if derivative.__class__ is not int:
            derivative = derivative_order(derivative)
        if out is None and fast is not False and not self.bounded \
                and (cls is float or cls is int or isinstance(times, float)) and 0 <= derivative <= 3:
            # one number: the compiled scalar kernel, no arrays (kept in the instance dict, like
            # the cached table; None: the kernels are not loaded yet, False: none for this curve)
            sc = self.__dict__.get("_scalar")
            if sc is None:
                from . import _kernels

                sc = _kernels.scalar_evaluator(self.table)
                if sc is not None:
                    self.__dict__["_scalar"] = sc
            if sc:
                x = times if cls is float else float(times)  # type: ignore[arg-type]
                return sc(x, derivative)  # type: ignore[no-any-return]
        t = as_times(times)
        flat = t.ravel()
        res = evaluate(self.table, flat, derivative, fast=fast)[0]
        if self.bounded:  # NaN outside [t_0, t_n], the end segments' own values at t_0 and t_n
            lo, hi = self.domain
            with np.errstate(invalid="ignore"):
                res[~((flat >= lo) & (flat <= hi))] = np.nan
        return shaped_result(times, t.shape, res, out)

    # -- calculus (polynomial) -----------------------------------------------------------------
    def _require_poly(self, what: str) -> None:
        if not self.is_polynomial:
            s = int(np.flatnonzero(self.kinds != POLY)[0])
            raise ValueError(f"{what} is exact only for polynomial segments; segment {s} is "
                             f"{KIND_NAMES[self.kinds[s]]}")

    def derivative(self, n: int = 1) -> Piecewise:
        """The n-th derivative as polynomial segments (exact)."""
        self._require_poly("derivative()")
        c = self.coef
        for _ in range(n):
            k = c.shape[1]
            if k == 1:
                c = np.zeros_like(c)
                break
            c = c[:, 1:] * np.arange(1, k)[None, :]
        return Piecewise.from_poly(self.breaks, c)

    def antiderivative(self, n: int = 1) -> Piecewise:
        """An n-th antiderivative, continuous across knots, zero at the first breakpoint (exact)."""
        self._require_poly("antiderivative()")
        c = self.coef
        for _ in range(n):
            k = c.shape[1]
            new = np.zeros((c.shape[0], k + 1))
            new[:, 1:] = c / np.arange(1, k + 1)[None, :]
            h = np.diff(self.breaks)
            seg_int = basis.horner(new.T, h)  # integral over each full segment
            new[:, 0] = np.concatenate([[0.0], np.cumsum(seg_int)[:-1]])
            c = new
        return Piecewise.from_poly(self.breaks, c)

    def integrate(self, a: float, b: float) -> float:
        r"""The definite integral :math:`\int_a^b p(t)\,dt`, over the keys and over the extrapolation.

        Parameters
        ----------
        a, b : float
            Finite bounds, anywhere on the time line (``b < a`` gives the negated integral).

        Returns
        -------
        float
            The integral, exact up to rounding (see Notes).

        Raises
        ------
        ValueError
            a bound that is not finite; a ``bounded`` curve (NaN outside its domain) integrated
            beyond its domain; an ``EXTEND`` side whose end segment is not a polynomial.

        Notes
        -----
        With :math:`F(x) = \int_{t_0}^{x} p` the result is :math:`F(b) - F(a)`. Inside the domain
        :math:`[t_0, t_n]`, polynomial segments integrate exactly (the antiderivative), Bezier
        segments exactly too (:math:`y(u)\,x'(u)` is a quintic in :math:`u`: Gauss-Legendre of
        enough points), easing segments by 64-point Gauss-Legendre per segment (error below
        1e-10 of the value range for every family but elastic/bounce with many oscillations).

        Outside, each side's end rule is integrated in closed form, with :math:`P = t_n - t_0`,
        :math:`I = F(t_n)`, :math:`d` the distance past the end, :math:`d = kP + r` with
        :math:`0 \le r < P`:

        * constant :math:`v`: :math:`v d`; linear :math:`v + s (t - t_{end})`: :math:`v d \pm s d^2/2`;
        * ``cycle``: :math:`k I` plus the first (after the keys) or last (before them)
          :math:`r` of the keyed range;
        * ``cycle_offset`` with offset :math:`\Delta` per repetition: repetition :math:`j` adds
          :math:`\pm j \Delta` to the values, so :math:`k I \pm \Delta P k (k + 1)/2` plus the
          partial repetition with :math:`\pm (k + 1) \Delta r`;
        * ``oscillate``: :math:`k I` plus the partial repetition, mirrored in odd repetitions;
        * a repetition count :math:`c` stops the repetitions at :math:`d = cP`; beyond, the
          ``beyond`` rule's constant or line (anchored at the end key, as the evaluation is);
        * ``EXTEND`` (scipy's ``extrapolate=True``): the end polynomial's antiderivative.

        So a cycling curve over two periods integrates to twice its keyed integral, exactly; the
        seam rules change values at single times only and not the integral.

        References
        ----------
        .. [1] scipy.interpolate.PPoly.integrate (the polynomial part; ``extrapolate``).

        Examples
        --------
        >>> from motioncurves import Piecewise
        >>> from motioncurves.piecewise import CYCLE, EndRule
        >>> p = Piecewise.from_poly([0.0, 1.0], [[0.0, 1.0]], pre=EndRule(CYCLE), post=EndRule(CYCLE))
        >>> p.integrate(0.0, 2.0)        # two periods of the ramp t: 2 * 1/2
        1.0
        """
        a, b = as_bound(a, "a"), as_bound(b, "b")
        if not (np.isfinite(a) and np.isfinite(b)):
            raise ValueError(f"integration bounds must be finite numbers, got [{a!r}, {b!r}]")
        if b == a:
            return 0.0
        lo, hi = self.domain
        if self.bounded and (a < lo - 1e-12 * max(1.0, abs(lo)) or b < lo - 1e-12 * max(1.0, abs(lo))
                             or a > hi + 1e-12 * max(1.0, abs(hi)) or b > hi + 1e-12 * max(1.0, abs(hi))):
            raise ValueError(f"integration bounds [{a!r}, {b!r}] leave the domain [{lo!r}, {hi!r}] of a "
                             "bounded curve (NaN outside it)")
        return self._primitive(b) - self._primitive(a)

    def _primitive(self, x: float) -> float:
        """:math:`F(x) = \\int_{t_0}^{x} p`, over the extrapolation too (see :meth:`integrate`)."""
        lo, hi = self.domain
        if lo <= x <= hi or self.bounded:
            return self._inner(lo, min(max(x, lo), hi))
        if x > hi:
            return self._inner(lo, hi) + self._beyond("post", x - hi)
        return -self._beyond("pre", lo - x)

    def _inner(self, a: float, b: float) -> float:
        """:math:`\\int_a^b p` for ``t_0 <= a <= b <= t_n`` (the keyed range)."""
        if b <= a:
            return 0.0
        if self.is_polynomial:
            anti = self.__dict__.get("_anti")
            if anti is None:
                anti = self.__dict__["_anti"] = self.antiderivative()
            return float(np.asarray(anti(np.array([a, b]))) @ np.array([-1.0, 1.0]))
        cuts: list[np.ndarray] = [np.array([a, b]), self.breaks]
        for s in np.flatnonzero(self.kinds == EASING):
            t_s, h = self.breaks[s], self.breaks[s + 1] - self.breaks[s]
            if t_s < b and t_s + h > a:
                cuts.append(t_s + h * _easing_cuts(self.coef[s], h))
        edges = np.unique(np.clip(np.concatenate(cuts), a, b))
        lo_e, hi_e = edges[:-1], edges[1:]
        mid, half = (lo_e + hi_e) / 2, (hi_e - lo_e) / 2
        seg = np.clip(np.searchsorted(self.breaks, mid, side="right") - 1, 0, self.n_segments - 1)
        bez = self.kinds[seg] == BEZIER
        total = 0.0
        if (~bez).any():  # polynomial pieces (exact) and easing pieces between their cuts: 64-point Gauss-Legendre
            nodes, weights = np.polynomial.legendre.leggauss(64)
            m, hw = mid[~bez], half[~bez]
            ts = (m[:, None] + hw[:, None] * nodes[None, :]).ravel()
            vals = np.asarray(self(ts)).reshape(len(m), len(nodes))
            total += float(np.sum(hw * (vals @ weights)))
        if bez.any():  # Bezier pieces: y(u) x'(u) du is a quintic in u, 3-point Gauss-Legendre is exact
            rows = self.coef[seg[bez]]
            x = rows[:, 0:4]
            u0 = solve_bezier_x(x, lo_e[bez])
            u1 = solve_bezier_x(x, hi_e[bez])
            nodes, weights = np.polynomial.legendre.leggauss(3)
            um, uh = (u0 + u1) / 2, (u1 - u0) / 2
            u = um[:, None] + uh[:, None] * nodes[None, :]
            py = _bezier_power(rows[:, 4:8])
            dx = _poly_derivative_rows(_bezier_power(x), 1)
            y = _poly_rows_eval(py, u)
            xp = _poly_rows_eval(dx, u)
            total += float(np.sum(uh * ((y * xp) @ weights)))
        return total

    def _beyond(self, side: str, d: float) -> float:
        """The integral over the ``d`` (> 0) time units past one end, towards it: from the last key
        to ``t_n + d`` after the keys, from ``t_0 - d`` to the first key before them."""
        rule = self.post if side == "post" else self.pre
        lo, hi = self.domain
        period = hi - lo
        post = side == "post"
        sgn = 1.0 if post else -1.0
        mode = rule.mode
        if mode == EXTEND:
            s = self.n_segments - 1 if post else 0
            if self.kinds[s] != POLY:
                raise ValueError(f"cannot integrate past the {'end' if post else 'start'}: the end segment "
                                 f"continued there is {KIND_NAMES[self.kinds[s]]}, not a polynomial")
            row = self.coef[s]
            width = len(row)
            anti = np.zeros(width + 1)
            anti[1:] = row / np.arange(1, width + 1)
            u0 = self.breaks[s]
            ends = np.array([hi - u0, hi + d - u0]) if post else np.array([lo - d - u0, lo - u0])
            f = np.polynomial.polynomial.polyval(ends, anti)
            return float(f[1] - f[0])

        def line(dist0: float, dist1: float, linear: bool) -> float:
            # the end rule's constant or line, value + slope (t - end), from dist0 to dist1 past the end
            total = rule.value * (dist1 - dist0)
            if linear and rule.slope != 0:
                total += sgn * rule.slope * (dist1 ** 2 - dist0 ** 2) / 2
            return total

        if mode == CONSTANT or (mode in (CYCLE, CYCLE_OFFSET, OSCILLATE) and period <= 0):
            return line(0.0, d, False)
        if mode == LINEAR:
            return line(0.0, d, True)
        reach = d if rule.count <= 0 else min(d, float(rule.count) * period)
        k = float(np.floor(reach / period))
        r = reach - k * period
        if r >= period:  # rounding
            k, r = k + 1.0, 0.0
        whole = self._inner(lo, hi)
        head = self._inner(lo, lo + r)  # the first r of the keyed range
        tail = self._inner(hi - r, hi)  # the last r
        if mode == OSCILLATE:
            mirrored = (k + 1) % 2 == 1
            part = (tail if mirrored else head) if post else (head if mirrored else tail)
            total = k * whole + part
        else:
            total = k * whole + (head if post else tail)
            if mode == CYCLE_OFFSET:
                delta = self.cycle_delta if post or self.pre_cycle_delta is None else self.pre_cycle_delta
                total += sgn * delta * (period * k * (k + 1) / 2 + (k + 1) * r)
        if d > reach:
            total += line(reach, d, rule.beyond == LINEAR)
        return total

    def roots(self, y: float = 0.0, derivative: int = 0) -> np.ndarray:
        """Sorted real times in the domain where the curve (or a derivative) equals ``y``.

        Polynomial and Bezier segments: eigenvalues of batched companion matrices (exact up to
        rounding), Bezier roots mapped through x(u). Easing segments: sign changes on 512 samples
        per segment refined by bisection. Segments identically equal to ``y`` contribute their
        left breakpoint only.

        A ``derivative`` above the degree of every segment (all polynomial, the highest degree
        :math:`k`) is identically zero: every time would be a root, so it is refused with a
        ``ValueError``, as scipy's ``BSpline.derivative(nu)`` and ``splder`` refuse ``nu > k``.
        Bézier and easing segments have derivatives of every order.
        """
        derivative = derivative_order(derivative)
        y = as_bound(y, "y")
        if derivative and np.all(self.kinds == POLY):
            nz = self.coef[self.kinds == POLY] != 0
            degree = int(np.max(np.where(nz.any(axis=1), nz.shape[1] - 1 - np.argmax(nz[:, ::-1], axis=1), 0)))
            if derivative > degree:
                raise ValueError(f"derivative={derivative} is above the curve's degree {degree}: that derivative "
                                 "is zero everywhere, so every time would be a root")
        return self._roots(y, derivative)

    def _roots(self, y: float, derivative: int) -> np.ndarray:
        """:meth:`roots` without the checks (the extrema's slope roots of a held curve are its
        segments' starts)."""
        out: list[np.ndarray] = []
        kinds = self.kinds
        b = self.breaks
        poly = np.flatnonzero(kinds == POLY)
        if len(poly):
            c = _poly_derivative_rows(self.coef[poly], derivative)
            c[:, 0] -= y
            h = b[poly + 1] - b[poly]
            u = _real_roots_rows(c, 0.0, h)
            out.append((b[poly][:, None] + u).ravel())
        bez = np.flatnonzero(kinds == BEZIER)
        if len(bez):
            if derivative == 0:
                rows = self.coef[bez]
                py = _bezier_power(rows[:, 4:8])
                py[:, 0] -= y
                u = _real_roots_rows(py, 0.0, 1.0)
                px = _bezier_power(rows[:, 0:4])
                out.append(_poly_rows_eval(px, u).ravel())
            else:
                out.append(self._numeric_roots(bez, y, derivative))
        eas = np.flatnonzero(kinds == EASING)
        if len(eas):
            out.append(self._numeric_roots(eas, y, derivative))
        r = np.concatenate(out) if out else np.zeros(0)
        r = r[np.isfinite(r)]
        r = np.sort(r)
        if len(r) > 1:
            scale = max(1.0, float(np.max(np.abs(b))))
            keep = np.concatenate([[True], np.diff(r) > 1e-12 * scale])
            r = r[keep]
        return r

    def _numeric_roots(self, segs: np.ndarray, y: float, derivative: int) -> np.ndarray:
        m = 512
        b = self.breaks
        s = np.linspace(0.0, 1.0, m + 1)
        ts = b[segs][:, None] + (b[segs + 1] - b[segs])[:, None] * s[None, :]
        ts[:, -1] = np.nextafter(b[segs + 1], -np.inf)
        f = np.asarray(self(ts.ravel(), derivative)).reshape(ts.shape) - y
        lo_i, hi_i = np.nonzero((f[:, :-1] == 0) | (np.sign(f[:, :-1]) * np.sign(f[:, 1:]) < 0))
        lo = ts[lo_i, hi_i]
        hi = ts[lo_i, hi_i + 1]
        flo = f[lo_i, hi_i]
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            fm = np.asarray(self(mid, derivative)) - y
            left = np.sign(fm) == np.sign(flo)
            lo = np.where(left, mid, lo)
            flo = np.where(left, fm, flo)
            hi = np.where(left, hi, mid)
        return np.asarray(np.where(f[lo_i, hi_i] == 0, ts[lo_i, hi_i], 0.5 * (lo + hi)))

    def extrema(self) -> tuple[np.ndarray, np.ndarray]:
        """Times and values of the local extrema inside the domain, plus the domain's end points.

        An extremum is a zero of the first derivative where it changes sign, or an interior knot
        where the curve is continuous and lies strictly above (or below) the curve just before
        and just after it (a linear peak, a bounce, a broken tangent, a flat key between pieces).
        """
        r = self._roots(0.0, 1)
        lo, hi = self.domain
        eps = 1e-9 * max(1.0, hi - lo)
        if len(r):
            d_left = np.asarray(self(np.maximum(r - eps, lo), 1))
            d_right = np.asarray(self(np.minimum(r + eps, np.nextafter(hi, -np.inf)), 1))
            r = r[np.sign(d_left) * np.sign(d_right) < 0]
        knots = self.breaks[1:-1]
        if len(knots):
            # a knot is an extremum when the curve is continuous there and lies on the same side
            # of both its neighbourhoods (a corner, a bounce, a flat-tangent key between pieces)
            widths = np.diff(self.breaks)
            h = 1e-4
            with np.errstate(invalid="ignore"):
                at_left, at_right = self.knot_limits(0)
                before = np.asarray(self(knots - h * widths[:-1]), dtype=float)
                after = np.asarray(self(knots + h * widths[1:]), dtype=float)
                scale = np.maximum(np.abs(at_left), np.abs(at_right)) + 1.0
                continuous = np.abs(at_left - at_right) <= 1e-12 * scale
                peak = (at_left > before) & (at_right > after)
                trough = (at_left < before) & (at_right < after)
                corners = knots[continuous & (peak | trough)]
            if len(r) and len(corners):  # a knot the root finder found already (within eps)
                near = np.abs(corners[:, None] - r[None, :]).min(axis=1) <= eps
                r = r[np.abs(r[:, None] - corners[near][None, :]).min(axis=1, initial=np.inf) > eps]
            r = np.concatenate([r, corners])
        t = np.unique(np.concatenate([[lo], r, [np.nextafter(hi, -np.inf)]]))
        return t, np.asarray(self(t))

    def value_range(self) -> tuple[float, float]:
        """Minimum and maximum over the domain (end values, knot values and extrema)."""
        t, vals = self.extrema()
        allv = np.concatenate([vals, np.asarray(self(self.breaks))])
        if self.knot_values is not None:
            kv = self.knot_values[np.isfinite(self.knot_values)]
            allv = np.concatenate([allv, kv])
        return float(np.min(allv)), float(np.max(allv))

    # -- continuity ----------------------------------------------------------------------------
    def one_sided(self, times: np.ndarray, derivative: int, side: str) -> np.ndarray:
        """Left ("left") or right ("right") limits at the given interior times."""
        times = np.asarray(times, dtype=float)
        seg = np.searchsorted(self.breaks, times, side="right" if side == "right" else "left") - 1
        seg = np.clip(seg, 0, self.n_segments - 1)
        return _evaluate_segments(self, seg, times, derivative)

    def knot_limits(self, derivative: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Left and right limits of the curve (or a derivative) at every interior knot; the right
        value at a knot with a knot value (a step-next key) is that value."""
        knots = self.breaks[1:-1]
        left = self.one_sided(knots, derivative, "left")
        right = self.one_sided(knots, derivative, "right")
        if derivative == 0 and self.knot_values is not None:
            kv = self.knot_values[1:]
            right = np.where(np.isfinite(kv), kv, right)
        return left, right

    def continuity(self, tol: float = 1e-9, max_order: int | None = None) -> np.ndarray:
        """Continuity order at every interior knot: -1 (value jump), 0 (C0), 1 (C1), 2 (C2) ...

        The k-th derivative counts as continuous when its left and right limits differ by at
        most ``tol`` times its own scale (the larger of the two limits and the channel's value
        range over the mean segment length to the k-th power). The order reported is capped at
        ``max_order`` (default: the degree for polynomial curves, 3 otherwise).
        """
        knots = self.breaks[1:-1]
        if max_order is None:
            max_order = self.degree if self.is_polynomial else MAX_NONPOLY_DERIVATIVE
        order = np.full(len(knots), max_order, dtype=int)
        if not len(knots):
            return order
        vals = np.asarray(self(self.breaks))
        span = float(np.ptp(vals)) or 1.0
        hmean = float(np.mean(np.diff(self.breaks)))
        decided = np.zeros(len(knots), bool)
        for d in range(max_order + 1):
            left, right = self.knot_limits(d)
            scale = np.maximum(np.maximum(np.abs(left), np.abs(right)), span / hmean**d)
            jump = ~(np.abs(left - right) <= tol * scale)
            newly = jump & ~decided
            order[newly] = d - 1
            decided |= jump
        return order

    # -- restructuring -------------------------------------------------------------------------
    def split(self, t: float) -> Piecewise:
        """The same curve with a new breakpoint at ``t`` (Taylor shift for polynomial segments,
        de Casteljau for Bezier segments). Easing segments cannot be split exactly."""
        t = float(t)
        b = self.breaks
        if not (b[0] < t < b[-1]):
            raise ValueError(f"split time {t} must be inside the domain ({b[0]}, {b[-1]})")
        s = int(np.searchsorted(b, t, side="right") - 1)
        if t == b[s]:
            return self
        kind = self.kinds[s]
        row = self.coef[s]
        if kind == POLY:
            left = row.copy()
            right = basis.shift_power(row, t - b[s])
        elif kind == BEZIER:
            u = float(solve_bezier_x(row[None, :4], np.array([t]))[0])
            lx, rx = _de_casteljau(row[0:4], u)
            ly, ry = _de_casteljau(row[4:8], u)
            lx[3] = rx[0] = t
            left = row.copy()
            right = row.copy()
            left[0:4], left[4:8] = lx, ly
            right[0:4], right[4:8] = rx, ry
        else:
            raise ValueError(f"segment {s} is an easing segment, which cannot be split exactly")
        breaks = np.insert(b, s + 1, t)
        kinds = np.insert(self.kinds, s + 1, kind)
        coef = np.insert(self.coef, s + 1, right, axis=0)
        coef[s] = left
        kv = None if self.knot_values is None else np.insert(self.knot_values, s + 1, np.nan)
        return Piecewise(breaks, kinds, coef, self.pre, self.post, self.cycle_delta, kv, self.pre_cycle_delta,
                         self.bounded)

    def restrict(self, a: float, b: float) -> Piecewise:
        """The curve on [a, b] only (split at a and b, keep the inside).

        A side whose end moved keeps its extrapolation mode, anchored at the new end: ``constant``
        holds the curve's value there (its value at ``a``, its left limit at ``b``), ``linear``
        continues with the one-sided slope there, a cycle repeats [a, b] (``cycle_offset`` by the
        value change over [a, b]; past a count, ``beyond`` from the new end), ``EXTEND`` continues
        the new end segment. A side whose end did not move keeps its rule as it is.
        """
        a, b = float(a), float(b)
        lo, hi = self.domain
        if not (lo <= a < b <= hi):
            raise ValueError(f"window [{a}, {b}] must be increasing and inside the domain [{lo}, {hi}]")
        p = self
        if a > lo:
            p = p.split(a)
        if b < hi:
            p = p.split(b)
        i0 = int(np.searchsorted(p.breaks, a))
        i1 = int(np.searchsorted(p.breaks, b))
        kv = None if p.knot_values is None else p.knot_values[i0:i1]
        out = Piecewise(p.breaks[i0:i1 + 1], p.kinds[i0:i1], p.coef[i0:i1], p.pre, p.post, p.cycle_delta, kv,
                        p.pre_cycle_delta, p.bounded)
        if a == lo and b == hi:
            return out
        return out._reanchored(pre=a > lo, post=b < hi)

    def _end_values(self, side: str) -> tuple[float, float]:
        """The curve's own value and slope at one end: the right value at t_0 (its knot value if
        it has one), the left limits at t_n."""
        if side == "pre":
            t, seg = self.breaks[:1], np.array([0])
        else:
            t, seg = self.breaks[-1:], np.array([self.n_segments - 1])
        v = float(_evaluate_segments(self, seg, t, 0)[0])
        if side == "pre" and self.knot_values is not None and np.isfinite(self.knot_values[0]):
            v = float(self.knot_values[0])
        return v, float(_evaluate_segments(self, seg, t, 1)[0])

    def _reanchored(self, *, pre: bool, post: bool) -> Piecewise:
        """The end rules of the sides named, anchored at this curve's own ends (see :meth:`restrict`)."""
        ends = {side: self._end_values(side) for side in ("pre", "post")}

        def anchored(rule: EndRule, side: str) -> EndRule:
            v, slope = ends[side]
            if rule.mode == EXTEND:
                return rule
            if rule.mode == CONSTANT:
                return EndRule(CONSTANT, v, 0.0, rule.count, rule.beyond, rule.seam)
            if rule.mode == LINEAR:
                return EndRule(LINEAR, v, slope, rule.count, rule.beyond, rule.seam)
            return EndRule(rule.mode, v, slope if rule.beyond == LINEAR else 0.0, rule.count, rule.beyond, rule.seam)

        new_pre = anchored(self.pre, "pre") if pre else self.pre
        new_post = anchored(self.post, "post") if post else self.post
        cyclic = {CYCLE, CYCLE_OFFSET, OSCILLATE}
        delta, pre_delta = self.cycle_delta, self.pre_cycle_delta
        if self.pre.mode in cyclic or self.post.mode in cyclic:  # the period is [a, b] now
            delta, pre_delta = ends["post"][0] - ends["pre"][0], None
        return Piecewise(self.breaks, self.kinds, self.coef, new_pre, new_post, delta, self.knot_values, pre_delta,
                         self.bounded)

    def join(self, other: Piecewise) -> Piecewise:
        """This curve followed by ``other``, which must start where this one ends."""
        if other.breaks[0] != self.breaks[-1]:
            raise ValueError(f"cannot join: the second curve starts at {other.breaks[0]}, "
                             f"the first ends at {self.breaks[-1]}")
        w = max(self.coef.shape[1], other.coef.shape[1])
        c = np.zeros((self.n_segments + other.n_segments, w))
        c[:self.n_segments, :self.coef.shape[1]] = self.coef
        c[self.n_segments:, :other.coef.shape[1]] = other.coef
        kv = None
        if self.knot_values is not None or other.knot_values is not None:
            kv = np.concatenate([
                self.knot_values if self.knot_values is not None else np.full(self.n_segments, np.nan),
                other.knot_values if other.knot_values is not None else np.full(other.n_segments, np.nan),
            ])
        if self.bounded != other.bounded:
            raise ValueError("cannot join a bounded curve (NaN outside its domain) with an unbounded one")
        return Piecewise(np.concatenate([self.breaks, other.breaks[1:]]),
                         np.concatenate([self.kinds, other.kinds]), c, self.pre, other.post,
                         self.cycle_delta, kv, self.pre_cycle_delta, self.bounded)

    # -- scipy ---------------------------------------------------------------------------------
    def to_ppoly(self, extrapolate: bool | str | None = None) -> PPoly:
        """scipy.interpolate.PPoly with the same polynomial pieces (highest power first).

        PPoly holds polynomial pieces and one extrapolation for both sides: the end polynomials
        continued (``True``), NaN outside (``False``) or the domain repeated (``'periodic'``, each
        period owning its start). ``extrapolate=None`` (default) takes the one that is this
        curve: ``True`` when each end rule is the end polynomial continued (``EXTEND``, or a
        constant/linear rule the end segment already is), ``'periodic'`` when both sides cycle
        forever and agree with scipy's mapping at every repetition boundary, ``False`` for a
        ``bounded`` curve. Given explicitly, it must be what the curve does, except ``False``,
        which keeps the domain only (NaN outside), always possible.

        Raises
        ------
        ValueError
            with the reason, for what PPoly cannot hold: Bezier or easing segments, a knot value
            (a step-next key's value at one instant), an end value that is not the last
            segment's (a dual-valued last key), or end rules that are none of the above.
        """
        from .errors import require

        PPoly = require("scipy.interpolate", None, "conversion to scipy's PPoly").PPoly

        self._require_poly("to_ppoly()")
        ext = self._scipy_extrapolate(extrapolate, "PPoly")
        k = max(_poly_degree(self.coef), 0) + 1
        return PPoly(self.coef[:, :k][:, ::-1].T.copy(), self.breaks.copy(), extrapolate=ext)

    def to_bpoly(self, extrapolate: bool | str | None = None) -> BPoly:
        """scipy.interpolate.BPoly (Bernstein coefficients on each interval); ``extrapolate`` and
        the refusals as for :meth:`to_ppoly`."""
        from .errors import require

        BPoly = require("scipy.interpolate", None, "conversion to scipy's BPoly").BPoly

        self._require_poly("to_bpoly()")
        ext = self._scipy_extrapolate(extrapolate, "BPoly")
        k = max(_poly_degree(self.coef), 0)
        h = np.diff(self.breaks)
        cu = self.coef[:, :k + 1] * h[:, None] ** np.arange(k + 1)[None, :]  # coefficients in u
        bern = basis.power_to_bernstein(k) @ cu.T
        return BPoly(bern, self.breaks.copy(), extrapolate=ext)

    def _scipy_extrapolate(self, requested: bool | str | None, what: str) -> bool | str:
        """The ``extrapolate`` of a scipy piecewise polynomial that is this curve, or the reason
        (a ValueError) why none is."""
        if requested is not None and requested not in (True, False, "periodic"):
            raise ValueError(f"extrapolate must be True, False, 'periodic' or None, got {requested!r}")
        lo, hi = self.domain
        if self.knot_values is not None:
            kv = self.knot_values
            seg = np.flatnonzero(np.isfinite(kv))
            own = _evaluate_segments(self, seg, self.breaks[seg], 0)
            bad = seg[~_close(kv[seg], own)]
            if len(bad):
                s = int(bad[0])
                raise ValueError(
                    f"{what} cannot hold segment {s}'s value {float(kv[s])!r} at t={float(self.breaks[s])!r} "
                    f"alone (a step-next key; its polynomial gives {float(own[seg == s][0])!r} there)")
        if requested is False or (requested is None and self.bounded):
            self._check_end_value(what)
            return False
        if self.bounded:
            raise ValueError(f"the curve is bounded (NaN outside [{lo!r}, {hi!r}]): extrapolate={requested!r} "
                             "is not what it does")
        why_extend = [r for r in (self._extends("pre"), self._extends("post")) if r]
        if not why_extend and requested in (None, True):
            self._check_end_value(what)
            return True
        why_periodic = self._periodic_mismatch()
        if why_periodic is None and requested in (None, "periodic"):
            return "periodic"
        if requested == "periodic" or (requested is None and {self.pre.mode, self.post.mode} <= {CYCLE, CYCLE_OFFSET,
                                                                                                  OSCILLATE}):
            reason = why_periodic
        else:
            reason = why_extend[0]
        raise ValueError(f"{what} cannot hold this curve's extrapolation: {reason}; "
                         "to_ppoly(extrapolate=False) keeps the domain only (NaN outside)")

    def _extends(self, side: str) -> str | None:
        """None when the end rule of ``side`` is the end polynomial continued, else why not."""
        rule = self.pre if side == "pre" else self.post
        if rule.mode == EXTEND:
            return None
        name = {CONSTANT: "constant", LINEAR: "linear", CYCLE: "cycle", CYCLE_OFFSET: "cycle_offset",
                OSCILLATE: "oscillate"}.get(rule.mode, str(rule.mode))
        if rule.mode in (CONSTANT, LINEAR):
            if side == "pre":
                row = self.coef[0]
            else:
                row = basis.shift_power(self.coef[-1], self.breaks[-1] - self.breaks[-2])
            want = np.zeros(len(row))
            want[0] = rule.value
            if rule.mode == LINEAR and len(want) > 1:
                want[1] = rule.slope
            if np.all(_close(np.asarray(row, dtype=float), want)):
                return None
            t = self.breaks[0] if side == "pre" else self.breaks[-1]
            what = f"holds {rule.value:.6g}" if rule.mode == CONSTANT else \
                f"continues linearly from {rule.value:.6g} with slope {rule.slope:.6g}"
            return (f"the {side} rule {what} {'before' if side == 'pre' else 'after'} t={float(t)!r}, "
                    f"where the end polynomial (which PPoly continues) does not")
        return f"the {side} side is a {name} extrapolation, not the end polynomial continued"

    def _check_end_value(self, what: str) -> None:
        """PPoly takes the last segment's value at t_n; refuse a curve whose value there differs."""
        if self.post.mode == EXTEND or self.bounded:
            return
        t = np.array([self.breaks[-1]])
        mine = float(np.asarray(self(t))[0])
        seg = float(_evaluate_segments(self, np.array([self.n_segments - 1]), t, 0)[0])
        if not _close(np.array([mine]), np.array([seg]))[0]:
            raise ValueError(f"{what} takes the last segment's value {seg!r} at t={float(t[0])!r}, where this "
                             f"curve is {mine!r} (a dual-valued last key)")

    def _periodic_mismatch(self) -> str | None:
        """None when both sides cycle as scipy's ``'periodic'`` does, else why not: the values
        agree everywhere, every repetition boundary included (a derivative at the boundary
        instant itself is a one-sided limit, taken from the end segment after a seam ``near``
        or ``far`` and from the start segment by scipy)."""
        for side, rule in (("pre", self.pre), ("post", self.post)):
            if rule.mode not in (CYCLE, CYCLE_OFFSET, OSCILLATE):
                return f"the {side} side does not cycle"
            if rule.count:
                return f"the {side} side cycles {rule.count} times, then stops"
        lo, hi = self.domain
        period = hi - lo
        t = np.concatenate([lo + period * np.arange(-3, 4), lo + period * (np.arange(-3, 3) + 0.37)])
        mapped = lo + np.mod(t - lo, period)
        for d in (0,):
            mine = np.asarray(self(t, d))
            seg = np.clip(np.searchsorted(self.breaks, mapped, side="right") - 1, 0, self.n_segments - 1)
            theirs = _evaluate_segments(self, seg, mapped, d)
            bad = np.flatnonzero(~_close(mine, theirs))
            if len(bad):
                i = int(bad[0])
                what = "value" if d == 0 else f"derivative {d}"
                return (f"at t={float(t[i])!r} the curve's {what} is {float(mine[i])!r}, a periodic PPoly's "
                        f"{float(theirs[i])!r} (scipy repeats the domain, each period owning its start)")
        return None

    # -- pickling --------------------------------------------------------------------------------
    def __reduce__(self) -> tuple[Any, ...]:
        return (Piecewise, (self.breaks, self.kinds, self.coef, self.pre, self.post, self.cycle_delta,
                            self.knot_values, self.pre_cycle_delta, self.bounded))


def _close(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Elementwise equality up to rounding (relative 1e-12 of the larger magnitude, or of 1)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    scale = np.maximum(1.0, np.maximum(np.abs(a), np.abs(b)))
    return np.asarray((np.abs(a - b) <= 1e-12 * scale) | ((a == b) & np.isfinite(a)), dtype=bool)


def _poly_degree(coef: np.ndarray) -> int:
    if coef.size == 0:
        return 0
    nz = np.flatnonzero(np.any(coef != 0, axis=0))
    return int(nz[-1]) if len(nz) else 0


def _poly_derivative_rows(c: np.ndarray, d: int) -> np.ndarray:
    c = np.array(c, dtype=float)
    for _ in range(d):
        k = c.shape[1]
        if k == 1:
            return np.zeros_like(c)
        c = c[:, 1:] * np.arange(1, k)[None, :]
    return c


def _real_roots_rows(c: np.ndarray, lo: float | np.ndarray, hi: float | np.ndarray) -> np.ndarray:
    """Real roots in [lo, hi) of each row's polynomial (lowest power first), NaN padded.

    Batched companion-matrix eigenvalues; a row that is identically zero yields ``lo``.
    """
    n, w = c.shape
    lo = np.broadcast_to(np.asarray(lo, dtype=float), (n,))
    hi = np.broadcast_to(np.asarray(hi, dtype=float), (n,))
    out = np.full((n, max(w - 1, 1)), np.nan)
    scale = np.max(np.abs(c), axis=1)
    tiny = 1e-14 * np.where(scale > 0, scale, 1.0)
    deg = np.full(n, -1)
    for j in range(w):
        deg = np.where(np.abs(c[:, j]) > tiny, j, deg)
    zero_rows = deg < 0
    out[zero_rows, 0] = lo[zero_rows]
    for d in range(1, w):
        rows = np.flatnonzero(deg == d)
        if not len(rows):
            continue
        cc = c[rows, :d + 1]
        comp = np.zeros((len(rows), d, d))
        comp[:, 0, :] = -cc[:, d - 1::-1] / cc[:, d:d + 1]
        if d > 1:
            comp[:, np.arange(1, d), np.arange(d - 1)] = 1.0
        ev = np.linalg.eigvals(comp)
        mag = np.maximum(1.0, np.abs(ev))
        real = np.abs(ev.imag) <= 1e-8 * mag
        r = np.where(real, ev.real, np.nan)
        # one Newton polish step on the real roots
        f = np.zeros_like(r)
        fp = np.zeros_like(r)
        for j in range(d, -1, -1):
            fp = fp * r + f
            f = f * r + cc[:, j:j + 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(fp != 0, f / fp, 0.0)
        r = r - np.where(np.abs(step) < 1e-6 * mag.real, step, 0.0)
        span = hi[rows] - lo[rows]
        eps = 1e-12 * np.maximum(1.0, np.abs(span))
        inside = (r >= lo[rows, None] - eps[:, None]) & (r < hi[rows, None] - eps[:, None] * 0)
        r = np.where(inside, np.clip(r, lo[rows, None], hi[rows, None]), np.nan)
        out[rows, :d] = r
    return out


#: fractions of an easing segment graded towards its ends and its middle, where a family's
#: derivatives blow up (circ's infinite slope, a square-root singularity) or its pieces meet
_GRADED = np.concatenate([2.0 ** -np.arange(1, 41), 1 - 2.0 ** -np.arange(1, 41),
                          0.5 - 2.0 ** -np.arange(2, 42), 0.5 + 2.0 ** -np.arange(2, 42), np.linspace(0, 1, 33)])
_BOUNCE = np.array([1 / 2.75, 2 / 2.75, 2.5 / 2.75])


def _easing_cuts(row: np.ndarray, h: float) -> np.ndarray:
    """Fractions u of an easing segment (coefficient row, length ``h``) between which its value is
    smooth: the graded ends and middle, bounce's parabola joins and elastic's blend boundaries
    (every direction's, a superset), so that Gauss-Legendre on each piece converges to rounding."""
    c = _BOUNCE
    p = float(row[6]) if row[6] != 0 else 0.45 * h
    e = np.abs(np.array([p, 0.3 * h if row[6] == 0 else p]) / 4 / h)
    e = e[e < 1]
    return np.concatenate([_GRADED, c, 1 - c, (1 - c) / 2, (1 + c) / 2, e, 1 - e, 0.5 - e / 2, 0.5 + e / 2])


def _bezier_power(ctrl: np.ndarray) -> np.ndarray:
    """Rows of 4 Bernstein control values -> rows of power coefficients in u (lowest first).

    The products with :func:`basis.bernstein_to_power` written out element by element, in a
    fixed order: a matrix product would let BLAS round differently for different numbers of
    rows, and a row's digits would then depend on the rows evaluated beside it.
    """
    m = basis.bernstein_to_power(3)
    ctrl = np.asarray(ctrl, dtype=np.float64)
    out = np.zeros(ctrl.shape)
    for k in range(4):
        for j in range(k + 1):  # (lower triangular)
            out[..., k] += m[k, j] * ctrl[..., j]
    return out


def _poly_rows_eval(c: np.ndarray, u: np.ndarray) -> np.ndarray:
    acc = np.zeros_like(u)
    for j in range(c.shape[1] - 1, -1, -1):
        acc = acc * u + c[:, j:j + 1]
    return acc


def _de_casteljau(p: np.ndarray, u: float) -> tuple[np.ndarray, np.ndarray]:
    a = np.array(p, dtype=float)
    left = [a[0]]
    right = [a[-1]]
    while len(a) > 1:
        a = (1 - u) * a[:-1] + u * a[1:]
        left.append(a[0])
        right.append(a[-1])
    return np.array(left), np.array(right[::-1])


# ------------------------------------------------------------------------------------------------
# The packed table
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class SegmentTable:
    """Many channels' segments in flat contiguous arrays, the engine's one table.

    Built with :meth:`pack` from :class:`Piecewise` channels; C channels with S segments in all.

    Parameters
    ----------
    seg_offsets : numpy.ndarray
        (C + 1,) int64: channel c's segments are ``seg_offsets[c]:seg_offsets[c + 1]``.
    breaks : numpy.ndarray
        (S + C,) float64: every channel's breakpoints, one after the other.
    kinds : numpy.ndarray
        (S,) int8 segment kinds.
    coef : numpy.ndarray
        (S, W) float64 coefficient rows (:class:`Piecewise`).
    knot_values : numpy.ndarray
        (S,) float64 values at left breakpoints, NaN where none.
    pre_mode, post_mode : numpy.ndarray
        (C,) int8 extrapolation codes.
    pre_value, post_value, pre_slope, post_slope : numpy.ndarray
        (C,) float64 anchor values and slopes of the end rules.
    pre_count, post_count : numpy.ndarray
        (C,) int64 repetitions of cycling modes (0: forever).
    pre_beyond, post_beyond : numpy.ndarray
        (C,) int8 modes after the repetitions.
    cycle_delta : numpy.ndarray
        (C,) float64 offsets per ``cycle_offset`` repetition after the domain.
    extras : dict, optional
        Cached derived data (e.g. the compiled kernels' arrays).
    pre_cycle_delta : numpy.ndarray, optional
        (C,) float64 offsets before the domain (default ``cycle_delta``).
    pre_seam, post_seam : numpy.ndarray, optional
        (C,) int8 seam codes (default: all ``near``).

    Notes
    -----
    Structure of arrays, so that :func:`evaluate` finds the segment of every (channel, time)
    pair with one ``searchsorted`` over the flat breakpoints and evaluates each kind with numpy
    (or the compiled kernels) over all pairs at once, never a Python loop per sample or segment
    (``docs/architecture.md``). Every array is read-only.

    References
    ----------
    .. [1] NumPy, ``numpy.searchsorted``,
       https://numpy.org/doc/stable/reference/generated/numpy.searchsorted.html

    Examples
    --------
    >>> from motioncurves.piecewise import Piecewise, SegmentTable
    >>> a = Piecewise.from_poly([0, 1, 2], [[0, 1], [1, -1]])
    >>> b = Piecewise.from_poly([0, 4], [[2, 0]])
    >>> table = SegmentTable.pack([a, b])
    >>> table.n_channels, table.seg_offsets
    (2, array([0, 2, 3]))
    """

    seg_offsets: np.ndarray  # (C+1,) int64
    breaks: np.ndarray  # (S+C,) float64
    kinds: np.ndarray  # (S,) int8
    coef: np.ndarray  # (S, W) float64
    knot_values: np.ndarray  # (S,) float64, NaN where none
    pre_mode: np.ndarray  # (C,) int8
    post_mode: np.ndarray
    pre_value: np.ndarray  # (C,) float64
    post_value: np.ndarray
    pre_slope: np.ndarray
    post_slope: np.ndarray
    pre_count: np.ndarray  # (C,) int64, 0 = forever
    post_count: np.ndarray
    pre_beyond: np.ndarray  # (C,) int8
    post_beyond: np.ndarray
    cycle_delta: np.ndarray  # (C,) float64, per repetition after the domain
    extras: dict[str, object] = field(default_factory=dict)
    pre_cycle_delta: np.ndarray | None = None  # (C,) float64, before the domain (None: cycle_delta)
    pre_seam: np.ndarray | None = None  # (C,) int8 seam codes (None: all near)
    post_seam: np.ndarray | None = None

    def __post_init__(self) -> None:
        # an immutable value: every array read-only (copies of writeable inputs)
        for name in ("seg_offsets", "breaks", "kinds", "coef", "knot_values", "pre_mode", "post_mode",
                     "pre_value", "post_value", "pre_slope", "post_slope", "pre_count", "post_count",
                     "pre_beyond", "post_beyond", "cycle_delta", "pre_cycle_delta", "pre_seam", "post_seam"):
            a = getattr(self, name)
            if isinstance(a, np.ndarray):
                object.__setattr__(self, name, _frozen(a))

    @property
    def n_channels(self) -> int:
        return len(self.seg_offsets) - 1

    @cached_property
    def break_offsets(self) -> np.ndarray:
        return _frozen(self.seg_offsets + np.arange(self.n_channels + 1))

    @cached_property
    def t_first(self) -> np.ndarray:
        return _frozen(self.breaks[self.break_offsets[:-1]])

    @cached_property
    def t_last(self) -> np.ndarray:
        return _frozen(self.breaks[self.break_offsets[1:] - 1])

    @cached_property
    def break_channel(self) -> np.ndarray:
        return _frozen(np.repeat(np.arange(self.n_channels), np.diff(self.break_offsets)))

    @cached_property
    def all_poly(self) -> bool:
        return bool(np.all(self.kinds == POLY))

    @cached_property
    def break_ranks(self) -> tuple[np.ndarray, np.ndarray]:
        """``(values, keys)`` for the exact search of many channels at once (:func:`_locate`):
        the distinct breakpoint values of every channel sorted, and per breakpoint the integer
        key ``c * (len(values) + 1) + r``, c its channel and r the number of distinct values up
        to it (strictly increasing over the whole table)."""
        values = np.unique(self.breaks)
        rank = np.searchsorted(values, self.breaks, side="right")
        keys = self.break_channel.astype(np.int64) * np.int64(len(values) + 1) + rank
        return _frozen(values), _frozen(keys)

    @classmethod
    def pack(cls, channels: Sequence[Piecewise]) -> SegmentTable:
        """Pack single channels into one table (coefficient rows padded to a common width).

        A ``bounded`` channel (NaN outside its domain) is refused: the table's end rules cannot
        say "undefined", and would continue its end segments instead.
        """
        for i, p in enumerate(channels):
            if p.bounded:
                raise ValueError(f"channel {i} is bounded (NaN outside its domain, as PPoly(extrapolate=False)), "
                                 "which a segment table cannot hold: evaluate it on its own, or give it end rules")
        return cls._pack(channels)

    @classmethod
    def _pack(cls, channels: Sequence[Piecewise]) -> SegmentTable:
        if not channels:
            raise ValueError("a segment table needs at least one channel")
        counts = np.array([p.n_segments for p in channels], dtype=np.int64)
        seg_offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        width = max(p.coef.shape[1] for p in channels)
        if any(np.any(p.kinds != POLY) for p in channels):
            width = max(width, MIN_WIDTH)
        coef = np.zeros((int(seg_offsets[-1]), width))
        for p, s0 in zip(channels, seg_offsets[:-1], strict=False):
            coef[s0:s0 + p.n_segments, :p.coef.shape[1]] = p.coef
        kv = np.concatenate([
            p.knot_values if p.knot_values is not None else np.full(p.n_segments, np.nan) for p in channels
        ])

        def arr(attr: str, dtype: type) -> np.ndarray:
            side, name = attr.split("_", 1)
            return np.array([getattr(getattr(p, side), name) for p in channels], dtype=dtype)

        fields = dict(
            seg_offsets=seg_offsets,
            breaks=np.concatenate([p.breaks for p in channels]),
            kinds=np.concatenate([p.kinds for p in channels]).astype(np.int8),
            coef=coef,
            knot_values=kv,
            pre_mode=arr("pre_mode", np.int8), post_mode=arr("post_mode", np.int8),
            pre_value=arr("pre_value", np.float64), post_value=arr("post_value", np.float64),
            pre_slope=arr("pre_slope", np.float64), post_slope=arr("post_slope", np.float64),
            pre_count=arr("pre_count", np.int64), post_count=arr("post_count", np.int64),
            pre_beyond=arr("pre_beyond", np.int8), post_beyond=arr("post_beyond", np.int8),
            cycle_delta=np.array([p.cycle_delta for p in channels], dtype=np.float64),
            pre_cycle_delta=np.array([p.cycle_delta if p.pre_cycle_delta is None else p.pre_cycle_delta
                                      for p in channels], dtype=np.float64),
            pre_seam=arr("pre_seam", np.int8), post_seam=arr("post_seam", np.int8),
        )
        for a in fields.values():  # fresh arrays: read-only in place, no copies
            a.flags.writeable = False
        return cls(**fields)  # type: ignore[arg-type]

    def seams(self, side: str) -> np.ndarray:
        """Per-channel seam codes of one side (``pre`` or ``post``)."""
        s = getattr(self, f"{side}_seam")
        return np.zeros(self.n_channels, np.int8) if s is None else s

    def channel(self, c: int) -> Piecewise:
        s0, s1 = int(self.seg_offsets[c]), int(self.seg_offsets[c + 1])
        b0 = s0 + c
        kv = self.knot_values[s0:s1]
        return Piecewise(
            self.breaks[b0:b0 + s1 - s0 + 1], self.kinds[s0:s1], self.coef[s0:s1],
            EndRule(int(self.pre_mode[c]), float(self.pre_value[c]), float(self.pre_slope[c]),
                    int(self.pre_count[c]), int(self.pre_beyond[c]), int(self.seams("pre")[c])),
            EndRule(int(self.post_mode[c]), float(self.post_value[c]), float(self.post_slope[c]),
                    int(self.post_count[c]), int(self.post_beyond[c]), int(self.seams("post")[c])),
            float(self.cycle_delta[c]),
            kv if np.isfinite(kv).any() else None,
            None if self.pre_cycle_delta is None else float(self.pre_cycle_delta[c]),
        )


# ------------------------------------------------------------------------------------------------
# Evaluation: the one place
# ------------------------------------------------------------------------------------------------


def evaluate(table: SegmentTable, times: np.ndarray, derivative: int = 0,
             out: np.ndarray | None = None, *, fast: bool | None = None) -> np.ndarray:
    r"""Every channel of a table, or a derivative of it, at the same times.

    Parameters
    ----------
    table : SegmentTable
        The channels.
    times : numpy.ndarray
        Sample times (flattened); NaN gives NaN.
    derivative : int, default 0
        The derivative order; above 3 only for tables of polynomial segments.
    out : numpy.ndarray, optional
        A float64 array of shape (C, m) to write into (no allocation).
    fast : bool, optional
        The compiled kernels of ``motioncurves._kernels``: ``None`` (default) uses them once
        they are loaded, which happens when a call is large or the numpy path has cost about
        what loading them does (numba is imported only then); ``True`` loads and uses them now;
        ``False`` is the numpy path, the reference.

    Returns
    -------
    numpy.ndarray
        Shape (C, m): row c is channel c at the m times (``out`` when given).

    Raises
    ------
    ValueError
        For a derivative above 3 with Bézier or easing segments, or an ``out`` of the wrong
        shape or dtype.

    Notes
    -----
    Each time is first mapped into the channel's domain by its end rules (cycles, counts,
    seams), its segment found by ``searchsorted``, and the segment evaluated: a polynomial by
    Horner's rule with the falling factorials of the derivative,
    :math:`f^{(d)}(t) = \sum_{j \ge d} \frac{j!}{(j-d)!} c_j (t - t_s)^{j-d}`; a Bézier by
    solving :math:`x(u) = t`; an easing by its closed form. The kernels and the numpy path agree
    to 1e-12; channels with easing segments always take the numpy path.

    References
    ----------
    .. [1] SciPy, ``scipy.interpolate.PPoly.__call__``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.interpolate.PPoly.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.piecewise import Piecewise, SegmentTable, evaluate
    >>> table = SegmentTable.pack([Piecewise.from_poly([0, 1, 2], [[0, 1], [1, -1]]),
    ...                            Piecewise.from_poly([0, 4], [[2, 0]])])
    >>> evaluate(table, np.array([0.5, 1.5]))
    array([[0.5, 0.5],
           [2. , 2. ]])
    >>> evaluate(table, np.array([0.5, 1.5]), derivative=1)
    array([[ 1., -1.],
           [ 0.,  0.]])
    """
    t = np.ascontiguousarray(times, dtype=np.float64).ravel()
    derivative = derivative_order(derivative)
    if derivative > MAX_NONPOLY_DERIVATIVE and not table.all_poly:
        raise ValueError(f"derivatives above {MAX_NONPOLY_DERIVATIVE} are only available for "
                         "polynomial segments")
    C, m = table.n_channels, len(t)
    if out is None:
        out = np.empty((C, m))
    elif out.shape != (C, m) or out.dtype != np.float64:
        raise ValueError(f"out must be float64 of shape {(C, m)}, got {out.dtype} {out.shape}")
    if m == 0 or C == 0:
        return out
    start = None
    if fast is not False:
        from . import _kernels

        if _kernels.evaluate_into(table, t, derivative, out, required=bool(fast)):
            return out
        if fast is None:  # the kernels load once this path has cost about what loading them does
            from time import perf_counter

            start = perf_counter()
    if fast is False:
        _evaluate_reference(table, t, derivative, out)
    else:
        _evaluate_grid(table, t, derivative, out)
    if start is not None:
        _kernels.note_numpy_seconds(perf_counter() - start)
    return out


def _evaluate_reference(table: SegmentTable, t: np.ndarray, d: int, out: np.ndarray) -> None:
    """``out[c, i]`` = channel c at t[i] by :func:`_evaluate_pairs`, in chunks of pairs."""
    C, m = out.shape
    if C == 1 or m >= CHUNK // 8:
        for c in range(C):
            for i0 in range(0, m, CHUNK):
                tt = t[i0:i0 + CHUNK]
                out[c, i0:i0 + CHUNK] = _evaluate_pairs(table, np.full(len(tt), c, np.int64), tt, d)
    else:
        # many channels, few times: flatten the (channel, time) pairs in chunks
        per = max(1, CHUNK // m)
        for c0 in range(0, C, per):
            c1 = min(C, c0 + per)
            ch = np.repeat(np.arange(c0, c1, dtype=np.int64), m)
            tt = np.tile(t, c1 - c0)
            out[c0:c1] = _evaluate_pairs(table, ch, tt, d).reshape(c1 - c0, m)


def _evaluate_grid(table: SegmentTable, t: np.ndarray, d: int, out: np.ndarray) -> None:
    """The numpy path of ``evaluate(fast=None)`` while the kernels are not loaded: the values of
    :func:`_evaluate_reference`, bit for bit, with less work.

    Blocks of channels x times (about :data:`CHUNK` pairs). Every channel of a block shares the
    block's times, so for sorted times the segments come from counting instead of searching: with
    p_k the number of times below breakpoint k, channel c's segment at t_i is the number of its
    breakpoints with p_k <= i, less one (a histogram of the p_k and a cumulative sum per row).
    Channels without cycles have no time mapping: their constant and linear end rules are filled
    directly and every other pair evaluates its segment at t itself, by the reference's segment
    code (Horner, the Bezier solve, easing), knot values and all. Channels with cycles go through
    :func:`_evaluate_pairs`.
    """
    C, m = out.shape
    cyclic = np.zeros(C, bool)
    for side in ("pre", "post"):
        mode = getattr(table, f"{side}_mode")
        cyclic |= (mode != CONSTANT) & (mode != LINEAR) & (mode != EXTEND)
    tb = max(1, min(m, CHUNK))
    per = max(1, CHUNK // tb)
    for i0 in range(0, m, tb):
        tt = t[i0:i0 + tb]
        srt = len(tt) < 2 or bool(np.all(tt[1:] >= tt[:-1]))  # (False with NaN)
        for c0 in range(0, C, per):
            c1 = min(C, c0 + per)
            out[c0:c1, i0:i0 + len(tt)] = _grid_block(table, c0, c1, tt, srt, d, cyclic[c0:c1])


def _grid_block(table: SegmentTable, c0: int, c1: int, ts: np.ndarray, srt: bool, d: int,
                cyclic: np.ndarray) -> np.ndarray:
    """Channels c0..c1 at times ts (``srt``: sorted, no NaN): shape (c1 - c0, len(ts))."""
    B, mt = c1 - c0, len(ts)
    res = np.empty((B, mt))
    if cyclic.all():
        rows = np.arange(B)
    else:
        so = table.seg_offsets
        if srt:
            bo = table.break_offsets
            b0, b1 = int(bo[c0]), int(bo[c1])
            row = table.break_channel[b0:b1] - c0
            pos = np.searchsorted(ts, table.breaks[b0:b1], side="left")  # times below each breakpoint
            hist = np.bincount(row * (mt + 1) + pos, minlength=B * (mt + 1)).reshape(B, mt + 1)
            cnt = np.cumsum(hist[:, :mt], axis=1)  # breakpoints of the channel at or before each time
            nseg = np.diff(so[c0:c1 + 1])[:, None]
            seg = np.clip(cnt - 1, 0, nseg - 1) + so[c0:c1, None]
        else:
            chs = np.repeat(np.arange(c0, c1, dtype=np.int64), mt)
            seg = _locate(table, chs, np.where(np.isnan(ts), 0.0, ts)[None, :].repeat(B, 0).ravel()).reshape(B, mt)
        t0 = table.t_first[c0:c1, None]
        t1 = table.t_last[c0:c1, None]
        tg = np.broadcast_to(ts, (B, mt))
        direct = np.zeros((B, mt), bool)
        dval = np.zeros((B, mt))
        for side in ("pre", "post"):
            mode = getattr(table, f"{side}_mode")[c0:c1, None]
            if side == "pre":
                outside = tg < t0
                anchor = t0
            else:
                outside = (tg > t1) | ((tg == t1) & (d == 0))
                anchor = t1
            sel = outside & ((mode == CONSTANT) | (mode == LINEAR))
            if not sel.any():
                continue
            value = getattr(table, f"{side}_value")[c0:c1, None]
            slope = getattr(table, f"{side}_slope")[c0:c1, None]
            lin = sel & (mode == LINEAR)
            if d == 0:
                with np.errstate(invalid="ignore"):
                    v = np.where(lin & (slope != 0), value + slope * (tg - anchor), value)
            elif d == 1:
                v = np.where(lin, slope, 0.0)
            else:
                v = np.zeros((B, mt))
            direct |= sel
            dval = np.where(sel, v, dval)
        segmask = ~direct & ~np.isnan(tg)
        flat = np.flatnonzero(segmask)
        if len(flat):
            sg = seg.ravel()[flat]
            tf = tg.ravel()[flat]
            cc = flat // mt + c0
            with np.errstate(invalid="ignore", over="ignore"):
                val = _evaluate_table_segments(table, sg, tf, d, cc)
            if d == 0:
                kv = table.knot_values[sg]
                hit = (tf == table.breaks[sg + cc]) & np.isfinite(kv)
                val = np.where(hit, kv, val)
            res.ravel()[flat] = val * 1.0 + 0.0  # (as the reference: val * sign + offset)
        res[direct] = dval[direct]
        res[np.isnan(tg)] = np.nan
        rows = np.flatnonzero(cyclic)
    if len(rows):
        ch = np.repeat(rows + c0, mt)
        res[rows] = _evaluate_pairs(table, ch, np.tile(ts, len(rows)), d).reshape(len(rows), mt)
    return res


def _evaluate_pairs(table: SegmentTable, ch: np.ndarray, t: np.ndarray, d: int) -> np.ndarray:
    """Value (or derivative d) of channel ch[i] at time t[i], for every i (numpy reference).

    At t = +-inf a held side gives its value, a line its infinity (its value when flat) and a
    cycle, which has no limit, NaN; these arise without floating-point warnings.
    """
    if np.isinf(t).any():
        with np.errstate(invalid="ignore"):
            return _pairs(table, ch, t, d)
    return _pairs(table, ch, t, d)


def _pairs(table: SegmentTable, ch: np.ndarray, t: np.ndarray, d: int) -> np.ndarray:
    res = np.full(len(t), np.nan)
    t0 = table.t_first[ch]
    t1 = table.t_last[ch]
    period = t1 - t0
    finite = ~np.isnan(t)
    tm = t.copy()  # the mapped time inside [t0, t1]
    sign = np.ones(len(t))  # derivative sign (reflections)
    offset = np.zeros(len(t))  # value offset (cycle with offset)
    direct = np.zeros(len(t), bool)  # evaluated by the end rule, not by a segment
    # reflected into a repetition that owns its start (seam "start"): at t1 that start is the
    # keyed curve's left limit there, the segment's own end (not the last key's right value)
    left_end = np.zeros(len(t), bool)
    direct_val = np.zeros(len(t))

    for side in ("pre", "post"):
        mode = getattr(table, f"{side}_mode")[ch]
        value = getattr(table, f"{side}_value")[ch]
        slope = getattr(table, f"{side}_slope")[ch]
        count = getattr(table, f"{side}_count")[ch]
        beyond = getattr(table, f"{side}_beyond")[ch]
        seam = table.seams(side)[ch]
        if side == "pre":
            outside = finite & (t < t0)
            dist = t0 - t
            anchor = t0
        else:
            # the last key's value comes from the post rule (a dual-valued last key is right-
            # continuous), its derivatives from the last segment (the left limit), unless the
            # first repetition owns that time (seam "start")
            cyclic_start = (seam == SEAM_START) & (mode >= CYCLE) & (mode <= OSCILLATE)
            outside = finite & ((t > t1) | ((t == t1) & ((d == 0) | cyclic_start)))
            dist = t - t1
            anchor = t1
        if not outside.any():
            continue
        cyc = outside & ((mode == CYCLE) | (mode == CYCLE_OFFSET) | (mode == OSCILLATE)) & (period > 0)
        if cyc.any():
            k = repetition_index(dist, period, seam, side == "post")
            limit = (count > 0) & (k > count)
            cyc_in = cyc & ~limit
            r = dist - (k - 1) * period  # distance into repetition k, in [0, P]
            osc = mode == OSCILLATE
            odd = (k % 2) == 1
            if side == "post":
                straight = t - k * period
                reflected = t1 - r
            else:
                straight = t + k * period
                reflected = t0 + r
            refl = osc & odd
            mapped = np.where(refl, reflected, straight)
            mapped = np.clip(mapped, t0, t1)
            tm = np.where(cyc_in, mapped, tm)
            left_end |= cyc_in & refl & (seam == SEAM_START)
            sign = np.where(cyc_in & refl & (d % 2 == 1), -1.0, sign)
            if side == "pre" and table.pre_cycle_delta is not None:
                delta = table.pre_cycle_delta[ch]
            else:
                delta = table.cycle_delta[ch]
            off = np.where(mode == CYCLE_OFFSET, (k if side == "post" else -k) * delta, 0.0)
            offset = np.where(cyc_in, off, offset)
            # past the count: the beyond rule from the original end key
            held = cyc & limit
            line = held & (beyond == LINEAR)
            rule_mode = np.where(held, np.where(line, LINEAR, CONSTANT), mode)
        else:
            rule_mode = mode
        const = outside & ((rule_mode == CONSTANT) | ((rule_mode >= CYCLE) & (rule_mode <= OSCILLATE)
                                                      & (period <= 0)))
        lin = outside & (rule_mode == LINEAR)
        if const.any() or lin.any():
            if d == 0:
                v = np.where(lin & (slope != 0), value + slope * (t - anchor), value)
            elif d == 1:
                v = np.where(lin, slope, 0.0)
            else:
                v = np.zeros(len(t))
            sel = const | lin
            direct |= sel
            direct_val = np.where(sel, v, direct_val)
        # EXTEND: evaluate the end segment beyond its interval: tm stays t

    seg_mask = finite & ~direct & ~np.isnan(tm)  # (a cycle at +-inf maps to NaN: no limit)
    if seg_mask.any():
        idx = np.flatnonzero(seg_mask)
        cc = ch[idx]
        tt = tm[idx]
        seg = _locate(table, cc, tt)
        # reflected into a repetition that owns its start (seam "start", USD): time runs backwards
        # there, so the value just after t is the keyed curve's just BEFORE the mapped time: at
        # the image of a breakpoint, the left limit (the segment ending there)
        back = left_end[idx] & (tt == table.breaks[seg + cc]) & (seg > table.seg_offsets[cc])
        seg = np.where(back, seg - 1, seg)
        val = _evaluate_table_segments(table, seg, tt, d)
        # exact end of the keyed range (mapped there by a cycle, or an EXTEND channel): the last
        # key's value from the post rule when it has one
        at_end = (tt == table.t_last[cc]) & (table.post_mode[cc] != EXTEND) & ~left_end[idx]
        if d == 0 and at_end.any():
            val = np.where(at_end, table.post_value[cc], val)
        if d == 0:
            kv = table.knot_values[seg]
            left = table.breaks[seg + cc]
            hit = (tt == left) & np.isfinite(kv)
            val = np.where(hit, kv, val)
        res[idx] = val * sign[idx] + (offset[idx] if d == 0 else 0.0)
    res[direct] = direct_val[direct]
    return res


def _locate(table: SegmentTable, ch: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Global segment index holding t[i] in channel ch[i] (clipped to the channel's segments).

    Many channels: with r(x) the number of distinct breakpoint values (of all channels) <= x,
    b <= t exactly when r(b) <= r(t) for a breakpoint b, so the last breakpoint of channel c at
    or before t is found among the table's integer keys ``c * B + r(b)``
    (:attr:`SegmentTable.break_ranks`, computed once per table) by one search of ``c * B + r(t)``:
    two ``searchsorted`` per call, no sort of the breakpoints.
    """
    if table.n_channels == 1:
        b = table.breaks
        j = np.searchsorted(b, t, side="right") - 1
        return np.clip(j, 0, len(b) - 2)
    values, kb = table.break_ranks
    kt = ch * np.int64(len(values) + 1) + np.searchsorted(values, t, side="right")
    pos = np.searchsorted(kb, kt, side="right") - 1  # index into breaks
    lo = table.break_offsets[ch]
    hi = table.break_offsets[ch + 1] - 2
    pos = np.clip(pos, lo, hi)
    return np.asarray(pos - ch)


def _evaluate_segments(p: Piecewise, seg: np.ndarray, t: np.ndarray, d: int) -> np.ndarray:
    return _evaluate_table_segments(p.table, seg, t, d)


def _evaluate_table_segments(table: SegmentTable, seg: np.ndarray, t: np.ndarray, d: int,
                              ch: np.ndarray | None = None) -> np.ndarray:
    """Evaluate segment seg[i] (global index) at t[i] (any time: polynomials extend); ``ch``:
    the channels of the segments when the caller knows them."""
    kinds = table.kinds[seg]
    out = np.empty(len(t))
    left = table.breaks[seg + (_channel_of_segment(table, seg) if ch is None else ch)]
    poly = kinds == POLY
    if poly.all():
        return _horner_rows(table.coef, seg, t - left, d)
    if poly.any():
        out[poly] = _horner_rows(table.coef, seg[poly], (t - left)[poly], d)
    bez = kinds == BEZIER
    if bez.any():
        out[bez] = _bezier_eval(table.coef[seg[bez]], t[bez], d)
    eas = kinds == EASING
    if eas.any():
        from . import easing

        rows = table.coef[seg[eas]]
        right = table.breaks[seg[eas] + _channel_of_segment(table, seg[eas]) + 1]
        lt = left[eas]
        out[eas] = easing.evaluate(
            rows[:, 0].astype(np.int64), rows[:, 1].astype(np.int64), np.clip(t[eas], lt, right) - lt,
            right - lt, rows[:, 2], rows[:, 3] - rows[:, 2], rows[:, 4], rows[:, 5], rows[:, 6], d,
        )
    return out


def _channel_of_segment(table: SegmentTable, seg: np.ndarray) -> np.ndarray:
    if table.n_channels == 1:
        return np.zeros(len(seg), np.int64)
    return np.searchsorted(table.seg_offsets, seg, side="right") - 1


def _horner_rows(coef: np.ndarray, seg: np.ndarray, u: np.ndarray, d: int) -> np.ndarray:
    w = coef.shape[1]
    acc = np.zeros(len(u))
    for j in range(w - 1, d - 1, -1):
        fall = factorial(j) // factorial(j - d)
        acc = acc * u + coef[seg, j] * fall
    return acc


def solve_bezier_x(xctrl: np.ndarray, t: np.ndarray) -> np.ndarray:
    r"""The Bézier parameter at given times: :math:`u \in [0, 1]` with :math:`x(u) = t`, row by row.

    Parameters
    ----------
    xctrl : numpy.ndarray
        Shape (m, 4): the time coordinates :math:`x_0..x_3` of each row's control points,
        :math:`x(u)` monotone (the anti-regression rules guarantee it).
    t : numpy.ndarray
        Shape (m,): one time per row, in :math:`[x_0, x_3]` (clipped to it).

    Returns
    -------
    numpy.ndarray
        Shape (m,): the parameters :math:`u`.

    Notes
    -----
    With :math:`s = (t - x_0)/(x_3 - x_0)`, :math:`a = (x_1 - x_0)/(x_3 - x_0)`,
    :math:`b = (x_2 - x_0)/(x_3 - x_0)`, solves
    :math:`(1 + 3a - 3b) u^3 + (3b - 6a) u^2 + 3a u = s` by safeguarded Newton: Newton steps from
    :math:`u = s` within a bracket kept by the sign of the residual, bisection whenever a step
    leaves it, to :math:`|x(u) - t| \le 10^{-15} (x_3 - x_0)`, vectorised over all rows (at most
    100 iterations). Blender instead solves the cubic in closed form (``findzero`` in
    ``fcurve.cc``); both give the same :math:`u` to rounding.

    References
    ----------
    .. [1] Press, W. H. et al., *Numerical Recipes*, 3rd ed., Cambridge University Press, 2007,
       section 9.4 (Newton-Raphson with bracketing, ``rtsafe``).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.piecewise import solve_bezier_x
    >>> u = solve_bezier_x(np.array([[0.0, 1 / 3, 2 / 3, 1.0], [0.0, 0.2, 0.9, 1.0]]), np.array([0.5, 0.5]))
    >>> u.round(6)
    array([0.5     , 0.470668])
    """
    x0, x1, x2, x3 = (xctrl[:, i] for i in range(4))
    h = x3 - x0
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.clip((t - x0) / h, 0.0, 1.0)
        a = (x1 - x0) / h
        b = (x2 - x0) / h
    c1, c2, c3 = 3 * a, 3 * b - 6 * a, 1 + 3 * a - 3 * b
    u = s.copy()
    # the unsettled rows only, compacted as rows settle (their index into u is idx)
    idx = np.arange(len(u))
    ua, sa, lo, hi = s, s, np.zeros_like(u), np.ones_like(u)
    k1, k2, k3, k2x2, k3x3 = c1, c2, c3, 2 * c2, 3 * c3
    for _ in range(100):
        f = ((k3 * ua + k2) * ua + k1) * ua - sa
        fp = (k3x3 * ua + k2x2) * ua + k1
        pos = f > 0
        hi = np.where(pos, ua, hi)
        lo = np.where(pos, lo, ua)
        with np.errstate(divide="ignore", invalid="ignore"):
            un = ua - f / fp
        bad = ~((un > lo) & (un < hi))
        un = np.where(bad, 0.5 * (lo + hi), un)
        small = np.abs(f) <= 1e-15
        done = small | (np.abs(un - ua) <= 1e-16) | (hi - lo <= 1e-16)
        un = np.where(small, ua, un)
        if done.all():
            u[idx] = un
            break
        if done.any():
            u[idx[done]] = un[done]
            keep = ~done
            idx, un, sa, lo, hi = idx[keep], un[keep], sa[keep], lo[keep], hi[keep]
            k1, k2, k3, k2x2, k3x3 = k1[keep], k2[keep], k3[keep], k2x2[keep], k3x3[keep]
        ua = un
    else:
        u[idx] = ua
    return np.asarray(u)


def _bezier_eval(rows: np.ndarray, t: np.ndarray, d: int) -> np.ndarray:
    u = solve_bezier_x(rows[:, 0:4], t)
    px = _bezier_power(rows[:, 0:4])
    py = _bezier_power(rows[:, 4:8])

    def ev(c: np.ndarray, k: int) -> np.ndarray:
        acc = np.zeros(len(u))
        for j in range(3, k - 1, -1):
            acc = acc * u + c[:, j] * (factorial(j) // factorial(j - k))
        return acc

    if d == 0:
        return ev(py, 0)
    x1, y1 = ev(px, 1), ev(py, 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        if d == 1:
            return np.asarray(y1 / x1)
        x2, y2 = ev(px, 2), ev(py, 2)
        n = y2 * x1 - y1 * x2
        if d == 2:
            return np.asarray(n / x1**3)
        x3, y3 = ev(px, 3), ev(py, 3)
        n_u = y3 * x1 - y1 * x3
        return np.asarray((n_u * x1 - 3 * n * x2) / x1**5)

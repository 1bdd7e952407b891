"""Rotation channels: unit quaternions [x, y, z, w] keyed in time.

Interpolation per segment (set on the key that starts it), as glTF 2.0 defines it:

* ``constant``: hold the key's rotation;
* ``linear``: spherical linear interpolation along the shortest path (the second quaternion is
  negated when the dot product is negative): q(u) = sin((1-u)θ)/sin θ q0 + sin(uθ)/sin θ q1;
* ``cubic``: component-wise cubic Hermite with the keys' ``in``/``out`` tangents (4-vectors per
  time unit, scaled by the interval as glTF's CUBICSPLINE), then normalised.

A quaternion channel ``NAME`` is sampled as four scalar channels ``NAME.x``, ``NAME.y``,
``NAME.z``, ``NAME.w``. Outside the keys it holds the end rotations (``constant``), or repeats
(``cycle``) or ping-pongs (``oscillate``) the keyed range, without counts. Derivatives (per time
unit) are analytic up to the third.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import FormatError
from .extrapolation import SEAM_CODES, Extrapolation, repetition_index

if TYPE_CHECKING:
    from .piecewise import ArrayTimes, ScalarTime

__all__ = [
    "QuaternionKey", "QuaternionCurve", "QuaternionComponent", "slerp", "rotation_angle", "quaternion_keys",
    "euler_to_quaternion", "quaternion_multiply", "continuous_signs",
]

QUAT_INTERPS = ("constant", "linear", "cubic")
QUAT_EXTRAPOLATION = ("constant", "cycle", "oscillate")
COMPONENTS = ("x", "y", "z", "w")

Quat = tuple[float, float, float, float]


@dataclass(frozen=True, slots=True)
class QuaternionKey:
    """A rotation key: a time, a unit quaternion, and the interpolation of the segment it starts.

    Parameters
    ----------
    t : float
        The key's time.
    q : (float, float, float, float)
        The rotation, a unit quaternion ``(x, y, z, w)`` (glTF's and scipy's order).
    interp : {"linear", "constant", "cubic"}, default "linear"
        The segment's interpolation: slerp, hold, or glTF's CUBICSPLINE.
    in_tangent, out_tangent : (float, float, float, float), optional
        The 4-vector tangents of ``cubic`` segments, per time unit.
    meta : mapping, optional
        Free metadata.

    Notes
    -----
    Keys are checked by the :class:`QuaternionCurve` that holds them (unit length within
    :math:`10^{-3}`, increasing times, a known interpolation).

    References
    ----------
    .. [1] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, pp. 245-254,
       1985.
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> from motioncurves.quaternion import QuaternionKey
    >>> QuaternionKey(0, (0, 0, 0, 1)).q
    (0.0, 0.0, 0.0, 1.0)
    """

    t: float
    q: Quat
    interp: str = "linear"
    in_tangent: Quat | None = None
    out_tangent: Quat | None = None
    meta: Mapping[str, Any] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "t", float(self.t))
        object.__setattr__(self, "q", tuple(float(x) for x in self.q))
        for name in ("in_tangent", "out_tangent"):
            v = getattr(self, name)
            if v is not None:
                object.__setattr__(self, name, tuple(float(x) for x in v))


@dataclass(frozen=True, eq=False)
class QuaternionCurve:
    r"""A rotation channel: unit quaternions keyed in time, interpolated as glTF 2.0 defines.

    Parameters
    ----------
    keys : sequence of QuaternionKey
        At least one key, strictly increasing in time.
    pre, post : Extrapolation or str, default "constant"
        ``constant`` (hold the end rotation), ``cycle`` or ``oscillate``, without counts.
    meta : mapping, optional
        Free metadata.

    Raises
    ------
    FormatError
        For no keys, times not finite or not increasing, a quaternion that is not four finite
        numbers of unit length (within :math:`10^{-3}`), an unknown interpolation, tangents that
        are not four finite numbers, or an extrapolation other than those above.

    Notes
    -----
    ``linear`` is the shortest-path slerp (:func:`slerp`),

    .. math::
        q(u) = \frac{\sin((1-u)\theta)}{\sin\theta} q_0 + \frac{\sin(u\theta)}{\sin\theta} q_1,

        \cos\theta = |q_0 \cdot q_1|,

    with :math:`q_1` negated when :math:`q_0 \cdot q_1 < 0`; it has constant angular velocity
    inside a segment and is :math:`C^0` at keys. ``cubic`` is glTF's CUBICSPLINE: the
    component-wise cubic Hermite with tangents scaled by the interval,
    :math:`p(u) = h_{00} q_0 + h_{10} \Delta t\, b_0 + h_{01} q_1 + h_{11} \Delta t\, a_1`, then
    normalised, :math:`q = p / \lVert p \rVert`; its derivatives are analytic up to the third.
    The channel is sampled as four rows ``x, y, z, w`` (:meth:`evaluate`, and by a
    :class:`~motioncurves.clip.Clip`). Blender keys Euler angles or quaternion components as
    separate F-curves and interpolates them as scalars; USD has no quaternion splines:
    :mod:`motioncurves.io` converts.

    References
    ----------
    .. [1] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, pp. 245-254,
       1985.
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.quaternion import QuaternionCurve, quaternion_keys
    >>> q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0))]))
    >>> q.evaluate(np.array([0.0, 5.0])).round(6)  # rows x, y, z, w: 90 degrees about z at t = 5
    array([[0.      , 0.      ],
           [0.      , 0.      ],
           [0.      , 0.707107],
           [1.      , 0.707107]])
    """

    keys: tuple[QuaternionKey, ...]
    pre: Extrapolation = Extrapolation()
    post: Extrapolation = Extrapolation()
    meta: Mapping[str, Any] | None = field(default=None)

    def __post_init__(self) -> None:
        object.__setattr__(self, "keys", tuple(self.keys))
        object.__setattr__(self, "pre", Extrapolation.of(self.pre))
        object.__setattr__(self, "post", Extrapolation.of(self.post))
        if not self.keys:
            raise FormatError("a quaternion channel needs at least one key", field="keys")
        prev = -math.inf
        for i, k in enumerate(self.keys):
            if not math.isfinite(k.t):
                raise FormatError(f"{k.t!r} is not a finite number", key=i, field="t")
            if k.t <= prev:
                raise FormatError(f"key time {k.t!r} is not after the previous key's {prev!r}", key=i, field="t")
            prev = k.t
            if len(k.q) != 4 or not all(math.isfinite(x) for x in k.q):
                raise FormatError(f"expected 4 finite numbers [x, y, z, w], found {list(k.q)!r}", key=i, field="q")
            norm = math.sqrt(sum(x * x for x in k.q))
            if abs(norm - 1.0) > 1e-3:
                raise FormatError(f"quaternion {list(k.q)!r} is not unit length (|q| = {norm:.6g})",
                                  key=i, field="q")
            if k.interp not in QUAT_INTERPS:
                raise FormatError(f"unknown interp {k.interp!r}; expected one of {', '.join(QUAT_INTERPS)}",
                                  key=i, field="interp")
            for name, side in (("in_tangent", "in"), ("out_tangent", "out")):
                v = getattr(k, name)
                if v is not None and (len(v) != 4 or not all(math.isfinite(x) for x in v)):
                    raise FormatError(f"expected 4 finite numbers, found {list(v)!r}", key=i, field=side)
        for side in ("pre", "post"):
            e = getattr(self, side)
            if e.mode not in QUAT_EXTRAPOLATION or e.count is not None:
                raise FormatError(f"rotation channels extrapolate with {', '.join(QUAT_EXTRAPOLATION)} "
                                  f"(no count), found {e.mode!r}", field=side)

    @classmethod
    def of_arrays(cls, t: ArrayLike, q: ArrayLike, interp: str | Sequence[str] = "linear",
                  in_tangent: ArrayLike | None = None, out_tangent: ArrayLike | None = None,
                  pre: Extrapolation | str = "constant", post: Extrapolation | str = "constant",
                  meta: Mapping[str, Any] | None = None) -> QuaternionCurve:
        r"""A rotation channel from key columns, checked in array operations, without a
        :class:`QuaternionKey` per key (made on first use of ``keys``).

        Parameters
        ----------
        t : (n,) array_like
            Key times.
        q : (n, 4) array_like
            Unit quaternions ``(x, y, z, w)``.
        interp : str or sequence of str, default "linear"
            The interpolation of every key, or one per key.
        in_tangent, out_tangent : (n, 4) array_like, optional
            The tangents of ``cubic`` keys (None: no key has any).
        pre, post : Extrapolation or str, default "constant"
            As for the constructor.
        meta : mapping, optional
            Free metadata.

        Returns
        -------
        QuaternionCurve
            The curve the keys make, exactly as ``QuaternionCurve(keys)`` makes it.

        Raises
        ------
        FormatError
            As the constructor (the same message, naming the first bad key).

        Notes
        -----
        The checks are the constructor's: finite, strictly increasing times, four finite numbers
        per quaternion with :math:`|\,\lVert q \rVert - 1| \le 10^{-3}` (the norm summed in the same
        order), known interpolations, finite tangents. Where one fails, the curve is built key by
        key, so that the error is the constructor's.

        Examples
        --------
        >>> from motioncurves.quaternion import QuaternionCurve
        >>> q = QuaternionCurve.of_arrays([0.0, 10.0], [[0, 0, 0, 1], [0, 0, 1, 0]])
        >>> q.evaluate([5.0]).round(6).ravel().tolist()
        [0.0, 0.0, 0.707107, 0.707107]
        >>> q.keys[1].q
        (0.0, 0.0, 1.0, 0.0)
        """
        tt = np.array(t, dtype=float).reshape(-1)
        n = len(tt)
        qq = np.array(q, dtype=float)
        names = [interp] * n if isinstance(interp, str) else list(interp)
        tangents = [None if x is None else np.array(x, dtype=float) for x in (in_tangent, out_tangent)]
        ok = (n > 0 and qq.shape == (n, 4) and len(names) == n
              and all(x is None or x.shape == (n, 4) for x in tangents))
        if ok:
            norm = np.sqrt(((qq[:, 0] * qq[:, 0] + qq[:, 1] * qq[:, 1]) + qq[:, 2] * qq[:, 2]) + qq[:, 3] * qq[:, 3])
            ok = (bool(np.isfinite(tt).all()) and bool((tt[1:] > tt[:-1]).all()) and bool(np.isfinite(qq).all())
                  and bool((np.abs(norm - 1.0) <= 1e-3).all()) and set(names) <= set(QUAT_INTERPS)
                  and all(x is None or bool(np.isfinite(x).all()) for x in tangents))
        pre_e, post_e = Extrapolation.of(pre), Extrapolation.of(post)
        ok = ok and all(e.mode in QUAT_EXTRAPOLATION and e.count is None for e in (pre_e, post_e))
        if not ok:  # the constructor names the problem
            rows: list[Any] = [np.asarray(x).tolist() if x is not None else [None] * max(n, 0) for x in (q, *tangents)]
            keys = [QuaternionKey(a, b, c, d, e) for a, b, c, d, e in zip(tt.tolist(), rows[0], names, rows[1],
                                                                            rows[2], strict=False)]
            return cls(tuple(keys), pre=pre_e, post=post_e, meta=meta)
        self = cls.__new__(cls)
        object.__setattr__(self, "pre", pre_e)
        object.__setattr__(self, "post", post_e)
        object.__setattr__(self, "meta", meta)
        code = {name: i for i, name in enumerate(QUAT_INTERPS)}
        cols = (tt, qq, np.array([code[x] for x in names]),
                *(np.zeros((n, 4)) if x is None else x for x in tangents))
        for a in cols:
            a.setflags(write=False)
        self.__dict__["_columns"] = cols
        self.__dict__["_given"] = tuple(x is not None for x in tangents)
        return self

    @classmethod
    def all_of_arrays(cls, key_offsets: np.ndarray, t: np.ndarray, q: np.ndarray, interp: np.ndarray,
                      tangents: np.ndarray | None = None, given: np.ndarray | None = None) -> list[QuaternionCurve]:
        r"""Many rotation channels from one set of key columns, checked together: what
        :meth:`of_arrays` makes of each channel's rows, without a pass per channel.

        Parameters
        ----------
        key_offsets : (C+1,) int array
            Channel c owns the key rows ``key_offsets[c]:key_offsets[c+1]``.
        t : (K,) float array
            Key times.
        q : (K, 4) float array
            Unit quaternions ``(x, y, z, w)``.
        interp : (K,) int array
            Each key's index into ``QUAT_INTERPS``.
        tangents : (K, 2, 4) float array, optional
            The in and out tangents of every key (zero rows where its channel gives none).
        given : (C,) bool array, optional
            Whether channel c gives tangents (None: no channel does).

        Returns
        -------
        list of QuaternionCurve
            One curve per channel, each equal to ``of_arrays`` of its rows (constant
            extrapolation, no meta), its key columns read-only views of the arrays given (which
            are kept, not copied, and made read-only).

        Raises
        ------
        FormatError
            As :meth:`of_arrays` for the first channel that fails a check (its message, naming
            the key).

        Notes
        -----
        The checks of :meth:`of_arrays` over every key at once (finite, strictly increasing times
        within each channel, :math:`|\,\lVert q \rVert - 1| \le 10^{-3}` summed in the same order,
        known interpolation codes, finite tangents); a channel that fails one is made by
        :meth:`of_arrays`, which raises the constructor's error.

        Examples
        --------
        >>> import numpy as np
        >>> from motioncurves.quaternion import QuaternionCurve
        >>> q = np.array([[0, 0, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)
        >>> a, b = QuaternionCurve.all_of_arrays(np.array([0, 2, 3]), np.array([0.0, 10.0, 0.0]), q,
        ...                                      np.array([1, 1, 0]))
        >>> a.evaluate([5.0]).round(6).ravel().tolist(), b.keys[0].interp
        ([0.0, 0.0, 0.707107, 0.707107], 'constant')
        """
        ko = np.asarray(key_offsets, dtype=np.int64)
        C = len(ko) - 1
        tt = np.asarray(t, dtype=float).reshape(-1)
        K = len(tt)
        qq = np.asarray(q, dtype=float).reshape(K, 4)
        codes = np.asarray(interp, dtype=np.int64).reshape(K)
        has = np.zeros(C, bool) if given is None else np.asarray(given, dtype=bool)
        # |q| summed in the order of_arrays sums it, in blocks small enough for the heap (a
        # temporary the size of the column would be paged in afresh on every read)
        bad_key = np.empty(K, bool)
        block = 8192
        norm, term = np.empty(block), np.empty(block)
        for a in range(0, K, block):
            qb = qq[a:a + block]
            m = len(qb)
            nb, tb = norm[:m], term[:m]
            np.multiply(qb[:, 0], qb[:, 0], out=nb)
            for j in (1, 2, 3):
                nb += np.multiply(qb[:, j], qb[:, j], out=tb)
            np.sqrt(nb, out=nb)
            nb -= 1.0
            np.abs(nb, out=nb)
            np.greater(nb, 1e-3, out=bad_key[a:a + m])
            bad_key[a:a + m] |= np.isnan(nb)  # also every quaternion with a NaN or an infinity
        bad_key |= ~np.isfinite(tt)
        bad_key |= (codes < 0) | (codes >= len(QUAT_INTERPS))
        if tangents is None or not has.any():
            tin = tout = np.broadcast_to(np.zeros(4), (K, 4))  # read-only zeros in no memory
        else:
            tan = np.array(tangents, dtype=float).reshape(K, 2, 4)
            tan[np.repeat(~has, np.diff(ko))] = 0.0  # a channel without tangents has none
            bad_key |= ~np.isfinite(tan).reshape(K, 8).all(axis=1)
            tin, tout = tan[:, 0], tan[:, 1]
        if K > 1:
            dec = np.zeros(K, bool)
            dec[1:] = ~(tt[1:] > tt[:-1])
            dec[ko[:-1][ko[:-1] < K]] = False  # a channel's first key follows no key of its own
            bad_key |= dec
        bad = np.diff(ko) == 0
        hit = np.flatnonzero(bad_key)
        if len(hit):
            bad[np.searchsorted(ko, hit, side="right") - 1] = True
        for arr in (tt, qq, codes, tin, tout):
            arr.setflags(write=False)
        hold = Extrapolation()
        new = cls.__new__
        out = []
        # each curve keeps the shared columns and its rows (its views of them are made on first
        # use, by _arrays); the fields as object.__setattr__ sets them on this frozen dataclass,
        # in the instance's __dict__, written directly
        shared = (tt, qq, codes, tin, tout)
        given_of = {False: (False, False), True: (True, True)}
        for a, b, g, no in zip(ko[:-1].tolist(), ko[1:].tolist(), has.tolist(), bad.tolist(), strict=True):
            if no:  # the key-by-key check names the problem
                names = [QUAT_INTERPS[i] if 0 <= i < len(QUAT_INTERPS) else str(i) for i in codes[a:b].tolist()]
                out.append(cls.of_arrays(tt[a:b], qq[a:b], names, tin[a:b] if g else None, tout[a:b] if g else None))
                continue
            self = new(cls)
            d = self.__dict__
            d["pre"] = d["post"] = hold
            d["meta"] = None
            d["_rows"] = (shared, a, b)
            d["_given"] = given_of[g]
            out.append(self)
        return out

    def __getattr__(self, name: str) -> Any:
        # only reached for attributes not set: the keys of a curve made by of_arrays, on first use
        own = self.__dict__
        if name == "keys" and "_given" in own and ("_columns" in own or "_rows" in own):
            t, q, interp, tin, tout = self._arrays()
            gin, gout = self.__dict__["_given"]
            n = len(t)
            ins = tin.tolist() if gin else [None] * n
            outs = tout.tolist() if gout else [None] * n
            keys = tuple(QuaternionKey(a, b, QUAT_INTERPS[c], d, e)
                         for a, b, c, d, e in zip(t.tolist(), q.tolist(), interp.tolist(), ins, outs, strict=True))
            self.__dict__["keys"] = keys
            return keys
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    @property
    def times(self) -> np.ndarray:
        return self._arrays()[0].copy()

    def _arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The key columns (times, quaternions, interpolation codes, in and out tangents, zero
        where a key has none), made once (read-only)."""
        cols = self.__dict__.get("_columns")
        if cols is not None:
            return cols  # type: ignore[no-any-return]
        rows = self.__dict__.get("_rows")
        if rows is not None:  # rows a:b of columns shared with other curves (all_of_arrays)
            shared, a, b = rows
            cols = tuple(x[a:b] for x in shared)
            self.__dict__["_columns"] = cols
            return cols  # type: ignore[no-any-return]
        t = np.array([k.t for k in self.keys])
        q = np.array([k.q for k in self.keys])
        interp = np.array([QUAT_INTERPS.index(k.interp) for k in self.keys])
        tin = np.array([k.in_tangent or (0.0, 0.0, 0.0, 0.0) for k in self.keys])
        tout = np.array([k.out_tangent or (0.0, 0.0, 0.0, 0.0) for k in self.keys])
        cols = (t, q, interp, tin, tout)
        for a in cols:
            a.setflags(write=False)
        self.__dict__["_columns"] = cols
        return cols

    def _map(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Map times into the keyed range; returns (mapped times, derivative sign)."""
        kt = self._arrays()[0]
        t0, t1 = float(kt[0]), float(kt[-1])
        period = t1 - t0
        tm = t.copy()
        sign = np.ones_like(t)
        if period <= 0:
            return np.full_like(t, t0), sign
        post_owns_t1 = self.post.seam == "start" and self.post.cyclic
        for side, mask in (("pre", t < t0), ("post", (t > t1) | ((t == t1) & post_owns_t1))):
            mode = getattr(self, side).mode
            if mode == "constant" or not mask.any():
                continue
            dist = (t0 - t) if side == "pre" else (t - t1)
            k = repetition_index(dist, period, SEAM_CODES[getattr(self, side).seam], side == "post")
            r = dist - (k - 1) * period
            if side == "post":
                straight = t - k * period
                refl = t1 - r
            else:
                straight = t + k * period
                refl = t0 + r
            odd = (k % 2) == 1
            use_refl = (mode == "oscillate") & odd
            tm = np.where(mask, np.clip(np.where(use_refl, refl, straight), t0, t1), tm)
            sign = np.where(mask & use_refl, -1.0, sign)
        return tm, sign

    def __call__(self, times: ArrayLike, derivative: int = 0,
                 out: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
        """The rotation (or a derivative, per time unit) at ``times``: shape ``(*times.shape, 4)``.

        The last axis is x, y, z, w, the order of scipy's ``Rotation.as_quat`` (so
        ``Rotation.from_quat(q(times))`` works for any shape of ``times``); a scalar time gives
        shape ``(4,)``.

        Parameters
        ----------
        times : array_like
            Times in the channel's unit, of any shape.
        derivative : int, optional
            0 to 3.
        out : numpy.ndarray, optional
            An array of the result's shape that receives it and is returned (numpy's ``out=``).

        Returns
        -------
        numpy.ndarray
            Shape ``(*numpy.shape(times), 4)``.

        Raises
        ------
        ValueError
            a derivative above 3, or ``out`` of another shape.
        TypeError
            ``out`` that is not an array or cannot hold float64 values.

        Examples
        --------
        >>> from motioncurves import QuaternionCurve
        >>> from motioncurves.quaternion import quaternion_keys
        >>> q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0))]))
        >>> q([[0.0, 5.0], [10.0, 2.0]]).shape
        (2, 2, 4)
        >>> q(5.0).round(6).tolist()
        [0.0, 0.0, 0.707107, 0.707107]
        """
        from .piecewise import as_times, check_out

        t = as_times(times)
        shape = (*t.shape, 4)
        res = self.evaluate(t.ravel(), derivative).T.reshape(shape)
        if out is not None:
            check_out(out, shape)
            out[...] = res
            return out
        return np.ascontiguousarray(res)

    def evaluate(self, times: ArrayLike, derivative: int = 0) -> NDArray[np.float64]:
        """Shape (4, m): the x, y, z, w components (or their derivatives) at ``times``, flattened
        (the component-major layout :meth:`motioncurves.clip.Clip.sample` uses; calling the
        channel gives the ``(*times.shape, 4)`` layout of scipy's rotations)."""
        from .piecewise import derivative_order

        derivative = derivative_order(derivative)
        if derivative > 3:
            raise ValueError("rotation channels offer derivatives 0 to 3")
        t = np.asarray(times, dtype=float).ravel()
        if np.isinf(t).any():  # held sides give their end key there, a cycle (no limit) NaN
            with np.errstate(invalid="ignore", over="ignore"):
                return self._evaluate(t, derivative)
        return self._evaluate(t, derivative)

    def _evaluate(self, t: np.ndarray, derivative: int) -> np.ndarray:
        out = np.full((4, len(t)), np.nan)
        ok = ~np.isnan(t)
        tt = t[ok]
        kt, q, interp, tin, tout = self._arrays()
        n = len(kt)
        tm, sign = self._map(tt)
        t0, t1 = kt[0], kt[-1]
        held = ((tt < t0) & (self.pre.mode == "constant")) | ((tt > t1) & (self.post.mode == "constant"))
        if n == 1:
            res = np.repeat(q[:1].T, len(tt), axis=1) if derivative == 0 else np.zeros((4, len(tt)))
            out[:, ok] = res
            return out
        seg = np.clip(np.searchsorted(kt, tm, side="right") - 1, 0, n - 2)
        h = kt[seg + 1] - kt[seg]
        u = (tm - kt[seg]) / h
        q0 = q[seg]
        q1 = q[seg + 1]
        res = np.zeros((len(tt), 4))
        kind = interp[seg]
        at_end = tm >= t1
        # constant
        c = kind == 0
        if c.any():
            res[c] = q0[c] if derivative == 0 else 0.0
        lin = kind == 1
        if lin.any():
            res[lin] = _slerp(q0[lin], q1[lin], u[lin], derivative) / h[lin, None] ** derivative
        cub = kind == 2
        if cub.any():
            res[cub] = _hermite_normalised(q0[cub], q1[cub], tout[seg][cub] * h[cub, None],
                                           tin[seg + 1][cub] * h[cub, None], u[cub], derivative,
                                           h[cub])
        if derivative == 0:
            res[at_end] = q[-1]
        if derivative % 2:
            res *= sign[:, None]
        if held.any():
            if derivative:
                res[held] = 0.0
            else:
                res[held] = np.where((tt[held] < t0)[:, None], q[0], q[-1])
        out[:, ok] = res.T
        return out

    def component(self, i: int) -> QuaternionComponent:
        return QuaternionComponent(self, i)


@dataclass(frozen=True, eq=False)
class QuaternionComponent:
    """One component of a rotation channel, callable like a :class:`~motioncurves.curve.Curve`.

    Parameters
    ----------
    rotation : QuaternionCurve
        The rotation channel.
    index : int
        The component: 0 (x), 1 (y), 2 (z) or 3 (w).

    Notes
    -----
    What ``clip["NAME.w"]`` returns for a rotation channel ``NAME``: the component of the
    interpolated (slerped or normalised) quaternion, not a scalar curve interpolated on its own,
    so its values and derivatives are those of the rotation.

    References
    ----------
    .. [1] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, pp. 245-254,
       1985.
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> from motioncurves.quaternion import QuaternionComponent, QuaternionCurve, quaternion_keys
    >>> q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0))]))
    >>> round(QuaternionComponent(q, 3)(5.0), 6)
    0.707107
    """

    rotation: QuaternionCurve
    index: int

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
        """This component at ``times``, shaped as a :class:`~motioncurves.curve.Curve` call is
        (float for a scalar, ``times``' shape otherwise, ``out=`` as numpy's)."""
        from .piecewise import as_times, shaped_result

        t = as_times(times)
        r = self.rotation.evaluate(t.ravel(), derivative)[self.index]
        return shaped_result(times, t.shape, r, out)

    @property
    def keys(self) -> tuple[QuaternionKey, ...]:
        return self.rotation.keys


def slerp(q0: np.ndarray, q1: np.ndarray, u: np.ndarray) -> np.ndarray:
    r"""Shortest-path spherical linear interpolation of unit quaternions: a ``linear`` rotation segment.

    Parameters
    ----------
    q0, q1 : numpy.ndarray
        Unit quaternions ``(x, y, z, w)``, shape (4,) or (m, 4), broadcast against ``u``.
    u : numpy.ndarray
        Parameters in :math:`[0, 1]`, flattened to m values.

    Returns
    -------
    numpy.ndarray
        Shape (m, 4): the interpolated unit quaternions.

    Notes
    -----
    .. math::
        \mathrm{slerp}(q_0, q_1; u) = \frac{\sin((1-u)\theta)}{\sin\theta} q_0
        + \frac{\sin(u\theta)}{\sin\theta} q_1,

        \cos\theta = q_0 \cdot q_1,

    after negating :math:`q_1` where :math:`q_0 \cdot q_1 < 0` (the shorter of the two arcs; glTF
    requires it). Below :math:`\theta = 10^{-8}` the normalised lerp is used, which agrees to
    rounding. Equal to scipy's ``Slerp`` between the two rotations.

    References
    ----------
    .. [1] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, pp. 245-254,
       1985.
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.quaternion import slerp
    >>> slerp(np.array([0, 0, 0, 1.0]), np.array([0, 0, 1, 0.0]), np.array([0, 0.5, 1])).round(6)
    array([[0.      , 0.      , 0.      , 1.      ],
           [0.      , 0.      , 0.707107, 0.707107],
           [0.      , 0.      , 1.      , 0.      ]])
    """
    u = np.asarray(u, dtype=float).ravel()
    q0 = np.broadcast_to(np.asarray(q0, dtype=float), (len(u), 4))
    q1 = np.broadcast_to(np.asarray(q1, dtype=float), (len(u), 4))
    return _slerp(q0, q1, u, 0)


def rotation_angle(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    r"""The angle of the rotation between unit quaternions, in radians, the same for :math:`q` and :math:`-q`.

    Parameters
    ----------
    p, q : numpy.ndarray
        Unit quaternions ``(x, y, z, w)``, shape (..., 4), broadcast together.

    Returns
    -------
    numpy.ndarray
        Shape (...): the angle of :math:`p^{-1} q`, in :math:`[0, \pi]`.

    Notes
    -----
    With :math:`q` flipped into :math:`p`'s hemisphere, :math:`4 \arcsin(\lVert p - q \rVert / 2)`,
    which equals :math:`2 \arccos |p \cdot q|` but keeps full precision for small angles (the
    arccos form loses half the digits there). This is the error measure
    :func:`motioncurves.measure.angle_deviation` reports for rotation channels.

    References
    ----------
    .. [1] Huynh, D. Q., "Metrics for 3D rotations: comparison and analysis", *J. Math. Imaging
       Vis.* 35, pp. 155-164, 2009.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.quaternion import rotation_angle
    >>> s = np.sqrt(0.5)
    >>> round(float(np.degrees(rotation_angle(np.array([0, 0, 0, 1.0]), np.array([0, 0, -s, -s])))), 9)
    90.0
    """
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    q = np.where((np.sum(p * q, axis=-1) < 0)[..., None], -q, q)
    return np.asarray(4 * np.arcsin(np.minimum(np.linalg.norm(p - q, axis=-1) / 2, 1.0)))


def _slerp(q0: np.ndarray, q1: np.ndarray, u: np.ndarray, d: int) -> np.ndarray:
    dot = np.sum(q0 * q1, axis=1)
    q1 = np.where((dot < 0)[:, None], -q1, q1)
    dot = np.abs(dot)
    theta = np.arccos(np.clip(dot, -1.0, 1.0))
    small = theta < 1e-8
    st = np.sin(theta)
    res = np.empty_like(q0)
    if (~small).any():
        th = theta[~small, None]
        uu = u[~small, None]
        k = d
        a = (-th) ** k * np.sin((1 - uu) * th + k * np.pi / 2) / st[~small, None]
        b = th**k * np.sin(uu * th + k * np.pi / 2) / st[~small, None]
        res[~small] = a * q0[~small] + b * q1[~small]
    if small.any():
        uu = u[small, None]
        if d == 0:
            r = (1 - uu) * q0[small] + uu * q1[small]
            res[small] = r / np.linalg.norm(r, axis=1, keepdims=True)
        elif d == 1:
            res[small] = q1[small] - q0[small]
        else:
            res[small] = 0.0
    return res


def _hermite_normalised(p0: np.ndarray, p1: np.ndarray, m0: np.ndarray, m1: np.ndarray, u: np.ndarray,
                        d: int, h: np.ndarray) -> np.ndarray:
    """Normalised component-wise cubic Hermite (glTF CUBICSPLINE) and its t-derivatives."""
    uu = u[:, None]
    # power coefficients in u of p(u) = (2u^3-3u^2+1) p0 + (u^3-2u^2+u) m0 + (-2u^3+3u^2) p1 + (u^3-u^2) m1
    c0 = p0
    c1 = m0
    c2 = -3 * p0 - 2 * m0 + 3 * p1 - m1
    c3 = 2 * p0 + m0 - 2 * p1 + m1
    derivs = [((c3 * uu + c2) * uu + c1) * uu + c0, (3 * c3 * uu + 2 * c2) * uu + c1, 6 * c3 * uu + 2 * c2,
              6 * c3 + 0 * uu]
    p = derivs
    s = [np.sum(p[0] * p[0], axis=1, keepdims=True)]
    s.append(2 * np.sum(p[0] * p[1], axis=1, keepdims=True))
    s.append(2 * (np.sum(p[1] * p[1], axis=1, keepdims=True) + np.sum(p[0] * p[2], axis=1, keepdims=True)))
    s.append(2 * (3 * np.sum(p[1] * p[2], axis=1, keepdims=True) + np.sum(p[0] * p[3], axis=1, keepdims=True)))
    g = [s[0] ** -0.5]
    g.append(-0.5 * s[0] ** -1.5 * s[1])
    g.append(0.75 * s[0] ** -2.5 * s[1] ** 2 - 0.5 * s[0] ** -1.5 * s[2])
    g.append(-15 / 8 * s[0] ** -3.5 * s[1] ** 3 + 9 / 4 * s[0] ** -2.5 * s[1] * s[2] - 0.5 * s[0] ** -1.5 * s[3])
    res = sum(math.comb(d, j) * p[j] * g[d - j] for j in range(d + 1))
    return np.asarray(np.asarray(res) / h[:, None] ** d)


def quaternion_keys(data: Sequence[tuple[float, Quat]], interp: str = "linear") -> tuple[QuaternionKey, ...]:
    """Rotation keys from ``(t, q)`` pairs, all with one interpolation.

    Parameters
    ----------
    data : sequence of (float, (float, float, float, float))
        Times and unit quaternions ``(x, y, z, w)``.
    interp : {"linear", "constant", "cubic"}, default "linear"
        The interpolation of every key's segment.

    Returns
    -------
    tuple of QuaternionKey
        The keys, in the order given.

    Notes
    -----
    A shorthand for ``tuple(QuaternionKey(t, q, interp) for t, q in data)``; ``cubic`` keys made
    this way have no tangents (zero tangents, which glTF's CUBICSPLINE then eases in and out).

    References
    ----------
    .. [1] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, pp. 245-254,
       1985.
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> from motioncurves.quaternion import quaternion_keys
    >>> [k.t for k in quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0))])]
    [0.0, 10.0]
    """
    return tuple(QuaternionKey(t, q, interp) for t, q in data)


_AXES = {"X": 0, "Y": 1, "Z": 2}


def euler_to_quaternion(angles: ArrayLike, order: str, degrees: bool = True) -> np.ndarray:
    """Unit quaternions ``(x, y, z, w)`` of Euler rotations, one row per row of ``angles``.

    Parameters
    ----------
    angles : array_like
        Shape (m, k) (or (k,) for one rotation, (m,) for one axis): the angle about each axis of
        ``order``.
    order : str
        One to three axes, such as ``"ZXY"`` (repeats allowed), in the order they compose.
    degrees : bool, default True
        Angles in degrees (else radians).

    Returns
    -------
    numpy.ndarray
        Shape (m, 4), consecutive rows in one hemisphere.

    Raises
    ------
    ValueError
        When ``order`` does not name one axis X, Y or Z per angle column.

    Notes
    -----

    ``angles[:, k]`` is the rotation about axis ``order[k]`` (``order`` such as ``"ZXY"``; one to
    three axes, repeats allowed). The rotations compose in the listed order, as BVH channels and
    intrinsic Euler angles do: the matrix is ``R = R_order[0] @ R_order[1] @ R_order[2]`` (column
    vectors; the last axis acts first), the quaternion ``q = q_0 q_1 q_2`` (Hamilton product).
    Consecutive rows are kept in one hemisphere (``q`` and ``-q`` are the same rotation; glTF and
    slerp interpolate between the stored signs, so a flipped sign would turn the long way round).
    Equal to scipy's ``Rotation.from_euler`` with upper-case (intrinsic) axes. Blender's
    ``XYZ`` Euler order is extrinsic, the intrinsic ``ZYX`` here; Maya's ``xyz`` likewise.

    References
    ----------
    .. [1] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994,
       pp. 222-229.
    .. [2] SciPy, ``scipy.spatial.transform.Rotation.from_euler``,
       https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.from_euler.html

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.spatial.transform import Rotation
    >>> from motioncurves.quaternion import euler_to_quaternion
    >>> euler_to_quaternion([[90, 0, 0]], "XYZ").round(6)
    array([[0.707107, 0.      , 0.      , 0.707107]])
    >>> np.allclose(euler_to_quaternion([[30, 40, 50]], "ZXY"),
    ...             Rotation.from_euler("ZXY", [30, 40, 50], degrees=True).as_quat())
    True
    """
    a = np.asarray(angles, dtype=float)
    if a.ndim == 1:
        a = a[:, None] if len(order) == 1 else a[None, :]
    order = order.upper()
    if a.shape[-1] != len(order) or not order or any(c not in _AXES for c in order):
        raise ValueError(f"rotation order {order!r} does not name one axis (X, Y, Z) per angle column "
                         f"(angles of shape {a.shape})")
    half = (np.radians(a) if degrees else a) / 2.0
    q = np.zeros((a.shape[0], 4))
    q[:, 3] = 1.0
    for k, axis in enumerate(order):
        s, c = np.sin(half[:, k]), np.cos(half[:, k])
        r = np.zeros_like(q)
        r[:, _AXES[axis]] = s
        r[:, 3] = c
        q = quaternion_multiply(q, r)
    return continuous_signs(q)


def quaternion_multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    r"""Hamilton products :math:`p q` of quaternions ``(x, y, z, w)``.

    Parameters
    ----------
    p, q : numpy.ndarray
        Shape (..., 4), broadcast together.

    Returns
    -------
    numpy.ndarray
        Shape (..., 4): :math:`p q`, which rotates by :math:`q` first, then :math:`p`.

    Notes
    -----
    With :math:`p = (\mathbf{u}, a)` and :math:`q = (\mathbf{v}, b)` (vector part, scalar part),
    :math:`p q = (a\mathbf{v} + b\mathbf{u} + \mathbf{u} \times \mathbf{v},\ ab - \mathbf{u} \cdot \mathbf{v})`.

    References
    ----------
    .. [1] Hamilton, W. R., "On quaternions", *Proc. Royal Irish Academy* 3, pp. 1-16, 1847.
    .. [2] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, 1985.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.quaternion import quaternion_multiply
    >>> quaternion_multiply(np.array([0, 0, 1, 0.0]), np.array([1, 0, 0, 0.0]))  # k i = j
    array([0., 1., 0., 0.])
    """
    px, py, pz, pw = p[..., 0], p[..., 1], p[..., 2], p[..., 3]
    qx, qy, qz, qw = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([pw * qx + px * qw + py * qz - pz * qy,
                     pw * qy - px * qz + py * qw + pz * qx,
                     pw * qz + px * qy - py * qx + pz * qw,
                     pw * qw - px * qx - py * qy - pz * qz], axis=-1)


def continuous_signs(q: np.ndarray) -> np.ndarray:
    r"""Quaternions with rows negated where needed so that consecutive rows lie in one hemisphere.

    Parameters
    ----------
    q : numpy.ndarray
        Shape (m, 4).

    Returns
    -------
    numpy.ndarray
        A new (m, 4) array: the same rotations, with :math:`q_i \cdot q_{i-1} \ge 0` for every
        :math:`i \ge 1` (the first row is kept).

    Notes
    -----
    :math:`q` and :math:`-q` are the same rotation, but component-wise interpolation (glTF's
    LINEAR between stored values, cubic splines, fitting) between :math:`q_{i-1}` and
    :math:`-q_i` turns the long way round. Each row's sign is the parity of the number of flips
    before it, one vectorised pass.

    References
    ----------
    .. [1] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, pp. 245-254,
       1985.
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.quaternion import continuous_signs
    >>> continuous_signs(np.array([[0, 0, 0, 1.0], [0, 0, 0.1, -0.995]])).round(3)
    array([[ 0.   ,  0.   ,  0.   ,  1.   ],
           [-0.   , -0.   , -0.1  ,  0.995]])
    """
    q = np.array(q, dtype=float)
    if len(q) > 1:
        flip = np.einsum("ij,ij->i", q[1:], q[:-1]) < 0
        sign = np.concatenate(([1.0], np.where(np.cumsum(flip) % 2 == 1, -1.0, 1.0)))
        q *= sign[:, None]
    return q

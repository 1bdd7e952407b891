"""Keyed curves: keys and channel settings, compiled into the engine's segments.

A :class:`Curve` is an immutable value: keys (strictly increasing in time) plus the channel's
settings. It compiles itself once into a :class:`~motioncurves.piecewise.Piecewise`:

* handles are resolved from the tangent modes (:mod:`motioncurves.tangents`);
* each segment comes from the ``interp`` of the key that starts it: ``constant`` holds the key's
  value; ``step_next`` holds the next key's value (and passes through its own key); ``linear``
  lerps; ``bezier`` is a parametric cubic Bezier through the key points and handles in a weighted
  channel (compiled as a polynomial in t when both handles are a third of the interval, where the
  two agree exactly) and a cubic Hermite polynomial using only the handles' slopes in an
  unweighted one; the easing families are the engine's easing segments;
* where weighted handles would make time run backwards, the channel's ``anti_regression`` rule
  shortens them (``contain``, ``keep_ratio``, ``keep_start``; see :func:`anti_regression`);
* pre/post extrapolation become the engine's end rules (:mod:`motioncurves.extrapolation`).

Continuity: constant/step segments C^-1 at keys, linear C0; bezier segments are C-infinity inside,
and at a key C1 when its handles are collinear with equal slope (aligned/automatic modes).
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields, replace
from functools import cached_property
from typing import TYPE_CHECKING, Any, NamedTuple, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import tangents
from .errors import FormatError
from .extrapolation import MODE_CODES, SEAM_CODES, Extrapolation
from .keys import (
    BASIC_INTERPS,
    EASING_INTERPS,
    EASINGS,
    GIVEN_TANGENTS,
    INTERPS,
    TANGENTS,
    Key,
    KeyColumns,
    key_columns,
)
from .loops import InnerLoop, expand_inner_loop, hidden_end_keys
from .piecewise import BEZIER, EASING, MIN_WIDTH, POLY, EndRule, Piecewise, SegmentTable, derivative_order

if TYPE_CHECKING:
    from .piecewise import ArrayTimes, ScalarTime

if TYPE_CHECKING:
    from .columns import KeyTable



class Bulk(NamedTuple):
    """What a curve carries from a bulk compile (set as one value, so that threads compiling
    clips that share the curve never mix two compiles): every key's resolved handles and the
    packed engine table of the key table the curve is row ``row`` of."""

    hin: np.ndarray
    hout: np.ndarray
    segments: SegmentTable
    table: KeyTable
    row: int

ANTI_REGRESSION = ("contain", "keep_ratio", "keep_start")
_INTERP_SET = frozenset(INTERPS)
_EASING_SET = frozenset(EASINGS)
_TANGENT_SET = frozenset(TANGENTS)
AUTO_SMOOTHING = ("none", "continuous_acceleration")
#: The composition order of Euler rotation channels that give no ``rotation_order``:
#: :math:`R = R_X R_Y R_Z` (Z acts first; three.js's ``"XYZ"``), as the 3-D scene, the glTF writer,
#: the Maya writer (rotateOrder ``zyx``) and the Blender import (``rotation_mode`` ``ZYX``) compose them.
DEFAULT_ROTATION_ORDER = "XYZ"
_SMOOTHING_NAMES = AUTO_SMOOTHING

__all__ = ["Curve", "anti_regression", "anti_regression_arrays", "end_slopes", "rescale_handle", "ANTI_REGRESSION",
           "AUTO_SMOOTHING"]


#: Ts keeps repaired tangents this fraction of the segment inside the monotonicity limit, so that
#: x'(u) never reaches 0 inside the segment (an infinite slope); motioncurves does the same.
REGRESSION_PAD = 1e-5


def anti_regression(a: float, b: float, rule: str) -> tuple[float, float]:
    r"""Repaired time extents of the two handles of a weighted segment, so that time never runs back.

    Parameters
    ----------
    a : float
        The out handle's time extent (of the key starting the segment), as a fraction of the
        segment's length, >= 0.
    b : float
        The in handle's time extent (of the key ending the segment), as a fraction, >= 0.
    rule : {"contain", "keep_ratio", "keep_start"}
        The channel's ``anti_regression`` rule.

    Returns
    -------
    a, b : float
        The repaired extents (unchanged where the rule leaves the pair alone).

    Raises
    ------
    ValueError
        For an unknown rule.

    Notes
    -----
    On the segment normalised to :math:`[0, 1]` the time of the Bézier is
    :math:`x(u) = 3a\,u(1-u)^2 + 3(1-b)\,u^2(1-u) + u^3`, monotone iff :math:`a + b \le 1` or
    :math:`(1 - a - b)^2 \le a b` (the "ellipse" of USD's analysis; its widest point is
    :math:`a = 4/3` with :math:`b = 1/3`). A regressive pair would make the curve dual valued in
    time; each rule chooses a monotone pair:

    * ``contain`` (Blender, and Ts's Contain): each handle whose extent exceeds the segment is
      scaled back along its direction to the segment's length, on its own (then x is always
      monotone). Applied whether or not the pair is regressive.
    * ``keep_ratio`` (USD's default): only when the pair is regressive, both are scaled by the
      same lambda = 1 / (a + b - sqrt(a b)), which puts them on the limit, then each is pulled
      ``REGRESSION_PAD`` inside it, exactly as Ts does (Ts counts a pair within 1e-6 of the limit
      as regressive; with very unequal handles its padded pair can stay a hair outside, x(u)
      turning back by less than 1e-5 of the segment: kept, to evaluate as Ts does).
    * ``keep_start`` (Maya, per USD's analysis): only when regressive, the start handle is kept,
      capped at the ellipse's widest 4/3, and the end handle is moved to the nearest monotone
      extent for it, [b-, b+] with b± = ((2 - a) ± sqrt(a (4 - 3 a))) / 2, then pulled
      ``REGRESSION_PAD`` inside, as Ts does.

    References
    ----------
    .. [1] OpenUSD, "Ts: Regressive Splines" (the monotonicity ellipse and the ``Contain``,
       ``KeepRatio`` and ``KeepStart`` anti-regression modes),
       https://openusd.org/release/api/ts_page_front.html
    .. [2] Blender source, ``BKE_fcurve_correct_bezpart`` in
       ``source/blender/blenkernel/intern/fcurve.cc`` (handles contained in their segment),
       https://projects.blender.org/blender/blender

    Examples
    --------
    >>> from motioncurves.curve import anti_regression
    >>> anti_regression(1.2, 0.9, "contain")
    (1.0, 0.9)
    >>> a, b = anti_regression(1.2, 0.9, "keep_ratio")  # both scaled by one factor, then padded
    >>> round(a / b, 3) == round(1.2 / 0.9, 3), round(b, 4)
    (True, 0.8484)
    >>> anti_regression(0.3, 0.3, "keep_start")  # not regressive: left alone
    (0.3, 0.3)
    """
    a2, b2 = anti_regression_arrays(np.array([a], dtype=float), np.array([b], dtype=float), rule)
    return float(a2[0]), float(b2[0])


def anti_regression_arrays(a: np.ndarray, b: np.ndarray, rule: str) -> tuple[np.ndarray, np.ndarray]:
    """:func:`anti_regression` for arrays of segments at once, vectorised.

    Parameters
    ----------
    a, b : numpy.ndarray
        The out and in handles' time extents, as fractions of their segments, one per segment.
    rule : {"contain", "keep_ratio", "keep_start"}
        The anti-regression rule.

    Returns
    -------
    a, b : numpy.ndarray
        The repaired extents, new arrays of the same shape (the inputs are not modified).

    Raises
    ------
    ValueError
        For an unknown rule.

    Notes
    -----
    The same maths as :func:`anti_regression`, computed with numpy over every segment at once
    (the compiler calls it once per channel, never a Python loop per segment).

    References
    ----------
    .. [1] OpenUSD, "Ts: Regressive Splines" (the monotonicity ellipse and the ``Contain``,
       ``KeepRatio`` and ``KeepStart`` anti-regression modes),
       https://openusd.org/release/api/ts_page_front.html
    .. [2] Blender source, ``BKE_fcurve_correct_bezpart`` in
       ``source/blender/blenkernel/intern/fcurve.cc`` (handles contained in their segment),
       https://projects.blender.org/blender/blender

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.curve import anti_regression_arrays
    >>> anti_regression_arrays(np.array([0.3, 1.2]), np.array([0.3, 0.9]), "contain")
    (array([0.3, 1. ]), array([0.3, 0.9]))
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if rule == "contain":
        return np.minimum(a, 1.0), np.minimum(b, 1.0)
    if rule not in ("keep_ratio", "keep_start"):
        raise ValueError(f"unknown anti_regression rule {rule!r}")
    pad = REGRESSION_PAD
    if rule == "keep_ratio":
        # Ts's rule, exactly: a pair counts as regressive within 1e-6 of the limit; a vanishing
        # handle leaves the other just inside the segment; otherwise both are scaled onto the
        # limit, lambda = 1 / (a + b - sqrt(a b)) written as Ts writes it, and pulled in by the pad.
        # (With very unequal handles the pulled-in pair can stay a hair outside: Ts evaluates it so,
        # its x(u) turning back by less than 1e-5 of the segment.)
        r1, r2 = a + 1e-6, b + 1e-6
        bad = ~((a <= 1) & (b <= 1)) & ((1 - r1 - r2) ** 2 - r1 * r2 > 0)
        a2, b2 = a.copy(), b.copy()
        if not bad.any():
            return a2, b2
        A, B = a[bad], b[bad]
        with np.errstate(divide="ignore", invalid="ignore"):
            r = A / B
            ob = (np.sqrt(r) + r + 1) / (r * r + r + 1)
            na, nb = r * ob - pad, ob - pad
        na = np.where(A < 1e-6, A, np.where(B < 1e-6, 1 - pad, na))
        nb = np.where(A < 1e-6, 1 - pad, np.where(B < 1e-6, B, nb))
        a2[bad], b2[bad] = na, nb
        return a2, b2
    bad = ~((a + b <= 1) | ((1 - a - b) ** 2 <= a * b))
    a2, b2 = a.copy(), b.copy()
    if not bad.any():
        return a2, b2
    A, B = a[bad], b[bad]
    # keep_start
    a_lim = np.minimum(A, 4.0 / 3.0)
    root = np.sqrt(np.maximum(a_lim * (4 - 3 * a_lim), 0.0))
    lo = np.where(a_lim <= 1, 0.0, ((2 - a_lim) - root) / 2)
    hi = ((2 - a_lim) + root) / 2
    capped = a_lim < A
    na = np.where(capped, a_lim - pad, A)
    nb = np.where(B > hi, hi - pad, np.where(B < lo, np.where(capped, lo - pad, lo + pad),
                                              np.where(capped, B - pad, B)))
    nb = np.maximum(nb, 0.0)
    a2[bad], b2[bad] = na, nb
    return a2, b2


@dataclass(frozen=True, eq=False, init=False)
class Curve:
    r"""A scalar motion curve: keys plus channel settings, an immutable value.

    Parameters
    ----------
    keys : sequence of Key
        At least one key, strictly increasing in time.
    weighted : bool, default True
        Whether handles have free lengths (a parametric cubic Bézier per ``bezier`` segment) or
        only slopes (a cubic Hermite polynomial in time).
    auto_smoothing : {"continuous_acceleration", "none"}, default "continuous_acceleration"
        How ``auto``/``auto_clamped`` handles are solved (:mod:`motioncurves.tangents`): Blender's
        global solve for a continuous second derivative, or its local three-point rule.
    anti_regression : {"contain", "keep_ratio", "keep_start"}, default "contain"
        How weighted handles that would make time run backwards are shortened
        (:func:`anti_regression`).
    pre, post : Extrapolation or str, default "constant"
        Extrapolation before the first and after the last key
        (:class:`~motioncurves.extrapolation.Extrapolation` or a mode name: ``constant``,
        ``linear``, ``cycle``, ``cycle_offset``, ``oscillate``).
    unit : str, optional
        The value's unit (``"deg"``, ``"rad"``, ``"m"`` ...), kept and written, not interpreted.
    rotation_order : str, optional
        The Euler order of a rotation channel (``"XYZ"`` ...), the order the rotations compose in
        (:math:`R = R_{o_0} R_{o_1} R_{o_2}`, the last axis acting first, as BVH lists its channels);
        a rotation channel without one composes as :data:`DEFAULT_ROTATION_ORDER`.
    frames_per_unit : float, default 1.0
        Converts easing periods (given in frames, as Blender does) into the curve's time unit:
        1 for frame time, the fps for time in seconds.
    meta : mapping, optional
        Free metadata, carried through reading and writing.
    inner_loop : InnerLoop or mapping, optional
        A repeated prototype interval of keys (:class:`~motioncurves.loops.InnerLoop`).

    Raises
    ------
    FormatError
        For no keys, keys out of order or with non-finite numbers, unknown interpolations,
        easings or tangent modes, a ``free``/``aligned`` tangent without its handle, a handle
        pointing the wrong way, or an unknown ``auto_smoothing``/``anti_regression`` (the
        message names the key index and field).

    Notes
    -----
    The curve compiles itself once into :attr:`piecewise`, the engine's segments. Between keys
    :math:`(t_0, v_0)` and :math:`(t_1, v_1)` with out handle :math:`(\Delta t_0, \Delta v_0)`
    and in handle :math:`(\Delta t_1, \Delta v_1)`, a ``bezier`` segment is, when weighted, the
    parametric cubic Bézier with control points :math:`P_0 = (t_0, v_0)`,
    :math:`P_1 = P_0 + (\Delta t_0, \Delta v_0)`, :math:`P_2 = P_3 + (\Delta t_1, \Delta v_1)`,
    :math:`P_3 = (t_1, v_1)`,

    .. math:: P(u) = \sum_{i=0}^{3} \binom{3}{i} u^i (1-u)^{3-i} P_i, \quad u \in [0, 1],

    evaluated at time :math:`t` by solving :math:`x(u) = t` (x is kept monotone by the
    anti-regression rule); where both handles are a third of the segment, :math:`x(u)` is linear
    and the segment is compiled as the polynomial in :math:`t`, which agrees exactly. Unweighted,
    it is the cubic Hermite polynomial with end slopes :math:`m_i = \Delta v_i / \Delta t_i`,

    .. math::
        v(t) = h_{00}(s) v_0 + h_{10}(s) h m_0 + h_{01}(s) v_1 + h_{11}(s) h m_1,

        s = (t - t_0)/h, \quad h = t_1 - t_0,

    with :math:`h_{00} = 2s^3 - 3s^2 + 1`, :math:`h_{10} = s^3 - 2s^2 + s`,
    :math:`h_{01} = -2s^3 + 3s^2`, :math:`h_{11} = s^3 - s^2` (:mod:`motioncurves.basis`).
    ``constant`` holds :math:`v_0`, ``step_next`` holds :math:`v_1`, ``linear`` lerps, the easing
    families are Penner's (:mod:`motioncurves.easing`).

    Continuity: ``constant``/step segments are :math:`C^{-1}` at their keys, ``linear``
    :math:`C^0`; a ``bezier`` segment is :math:`C^\infty` inside and :math:`C^1` at a key whose
    handles are collinear with equal slopes (``aligned``, ``auto``, ``auto_clamped``); Blender's
    ``continuous_acceleration`` auto handles make the joins :math:`C^2` where no clamping acts.

    Weighted curves follow Blender's F-curves (always a parametric Bézier, ``contain``), Maya's
    weighted animCurves and USD's ``TsSpline`` Bézier knots (whose default anti-regression is
    ``keep_ratio``); unweighted curves are Maya's non-weighted tangents, which use only the
    slope (Maya fixes the tangent's length to a third of the interval, which is the same
    curve). Blender evaluates in float32, motioncurves in float64.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] Blender manual, "F-Curves" (interpolation, handle types, extrapolation),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/introduction.html
    .. [3] OpenUSD, "Ts: Splines", https://openusd.org/release/api/ts_page_front.html
    .. [4] Autodesk Maya help, "Tangent types" and "Weighted tangents" (animCurve).

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)], post="cycle")
    >>> c
    Curve(3 keys, t=[0, 20], pre=constant, post=cycle)
    >>> c(10.0), c(30.0)
    (1.0, 1.0)
    >>> c(np.array([0.0, 5.0, 25.0]))
    array([0. , 0.5, 0.5])
    >>> mc.Curve([])
    Traceback (most recent call last):
    ...
    motioncurves.errors.FormatError: field keys: a curve needs at least one key
    """

    keys: tuple[Key, ...]
    weighted: bool
    auto_smoothing: str
    anti_regression: str
    pre: Extrapolation
    post: Extrapolation
    unit: str | None
    rotation_order: str | None
    frames_per_unit: float
    meta: Mapping[str, Any] | None
    inner_loop: InnerLoop | None

    def __init__(
        self,
        keys: Sequence[Key],
        weighted: bool = True,
        auto_smoothing: str = "continuous_acceleration",
        anti_regression: str = "contain",
        pre: Extrapolation | str = "constant",
        post: Extrapolation | str = "constant",
        unit: str | None = None,
        rotation_order: str | None = None,
        frames_per_unit: float = 1.0,
        meta: Mapping[str, Any] | None = None,
        inner_loop: InnerLoop | Mapping[str, Any] | None = None,
    ) -> None:
        self._assign(keys, weighted, auto_smoothing, anti_regression, pre, post, unit, rotation_order,
                     frames_per_unit, meta, inner_loop)
        self._validate()

    def _assign(self, keys: Sequence[Key], weighted: bool, auto_smoothing: str, anti_regression: str,
                pre: Extrapolation | str, post: Extrapolation | str, unit: str | None, rotation_order: str | None,
                frames_per_unit: float, meta: Mapping[str, Any] | None,
                inner_loop: InnerLoop | Mapping[str, Any] | None) -> None:
        fields = {
            "keys": tuple(keys), "weighted": weighted, "auto_smoothing": auto_smoothing,
            "anti_regression": anti_regression, "pre": Extrapolation.of(pre), "post": Extrapolation.of(post),
            "unit": unit, "rotation_order": rotation_order, "frames_per_unit": float(frames_per_unit),
            "meta": meta, "inner_loop": None if inner_loop is None else InnerLoop.of(inner_loop),
        }
        for name, value in fields.items():
            object.__setattr__(self, name, value)

    # -- curves backed by a key table ---------------------------------------------------------
    @classmethod
    def of_table(cls, table: KeyTable, row: int, *, unit: str | None = None, rotation_order: str | None = None,
                 meta: Mapping[str, Any] | None = None,
                 bulk: tuple[np.ndarray, np.ndarray, SegmentTable] | None = None) -> Curve:
        """Channel ``row`` of a checked :class:`~motioncurves.columns.KeyTable` as a curve, its
        settings those of the table. No Key objects are made until ``keys`` is read; ``bulk``
        gives the handles and engine table already resolved and compiled for the whole table
        (``(hin, hout, segment_table)``, channel ``row`` of each), so that nothing is recomputed."""
        self = cls.__new__(cls)
        d = self.__dict__
        d["weighted"] = bool(table.weighted[row])
        d["auto_smoothing"] = _SMOOTHING_NAMES[int(table.smoothing[row])]
        d["anti_regression"] = ANTI_REGRESSION[int(table.anti_regression[row])]
        d["pre"] = table.pre[row]
        d["post"] = table.post[row]
        d["unit"] = unit
        d["rotation_order"] = rotation_order
        d["frames_per_unit"] = float(table.frames_per_unit[row])
        d["meta"] = meta
        d["inner_loop"] = None
        d["_src"] = (table, row)
        if bulk is not None:
            d["_bulk"] = Bulk(bulk[0], bulk[1], bulk[2], table, row)
        return self

    @classmethod
    def all_of_table(cls, table: KeyTable, extras: Sequence[Mapping[str, Any]] | None = None,
                     bulk: tuple[np.ndarray, np.ndarray, SegmentTable] | None = None) -> list[Curve]:
        """Every channel of a checked key table as a curve (:meth:`of_table` for each, in one pass;
        ``extras[c]`` gives channel c's ``unit``, ``rotation_order`` and ``meta``)."""
        new = cls.__new__
        out = []
        empty: Mapping[str, Any] = {}
        C = table.n_channels
        pre, post = table.pre, table.post
        if (C and bulk is None and len(set(map(id, pre))) == 1 and len(set(map(id, post))) == 1
                and all(bool((a == a[0]).all()) for a in (table.weighted, table.smoothing, table.anti_regression,
                                                         table.frames_per_unit))):
            # every channel has the same settings (a reader's table): each curve's fields are a
            # copy of one prepared dict per distinct ``extras`` mapping (the same fields, in the
            # same order, as below)
            base = {"weighted": bool(table.weighted[0]), "auto_smoothing": _SMOOTHING_NAMES[int(table.smoothing[0])],
                    "anti_regression": ANTI_REGRESSION[int(table.anti_regression[0])], "pre": pre[0],
                    "post": post[0]}
            fpu = float(table.frames_per_unit[0])
            made: dict[int, dict[str, Any]] = {}
            for row, ex in enumerate(extras or [empty] * C):
                fields = made.get(id(ex))
                if fields is None:
                    fields = made[id(ex)] = {**base, "unit": ex.get("unit"), "rotation_order": ex.get("rotation_order"),
                                             "frames_per_unit": fpu, "meta": ex.get("meta"), "inner_loop": None}
                self = new(cls)
                d = self.__dict__
                d.update(fields)
                d["_src"] = (table, row)
                out.append(self)
            if len(out) != C:
                raise ValueError(f"{len(out)} extras for {C} channels")
            return out
        cols = zip(table.weighted.tolist(), table.smoothing.tolist(), table.anti_regression.tolist(), table.pre,
                   table.post, table.frames_per_unit.tolist(), extras or [empty] * table.n_channels, strict=True)
        for row, (w, sm, ar, pre, post, fpu, ex) in enumerate(cols):
            self = new(cls)
            d = self.__dict__
            d["weighted"] = w
            d["auto_smoothing"] = _SMOOTHING_NAMES[sm]
            d["anti_regression"] = ANTI_REGRESSION[ar]
            d["pre"] = pre
            d["post"] = post
            d["unit"] = ex.get("unit")
            d["rotation_order"] = ex.get("rotation_order")
            d["frames_per_unit"] = fpu
            d["meta"] = ex.get("meta")
            d["inner_loop"] = None
            d["_src"] = (table, row)
            if bulk is not None:
                d["_bulk"] = Bulk(bulk[0], bulk[1], bulk[2], table, row)
            out.append(self)
        return out

    def __getattr__(self, name: str) -> Any:
        # only reached for attributes not set: the keys of a table-backed curve, made on first use
        if name == "keys":
            src = self.__dict__.get("_src")
            if src is not None:
                keys = src[0].keys(src[1])
                self.__dict__["keys"] = keys
                return keys
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    @property
    def n_keys(self) -> int:
        """The number of keys (without making Key objects)."""
        src = self.__dict__.get("_src")
        if src is not None:
            return int(src[0].key_offsets[src[1] + 1] - src[0].key_offsets[src[1]])
        return len(self.keys)

    @property
    def key_span(self) -> tuple[float, float]:
        """First and last key time (of the expanded keys with an inner loop), without compiling."""
        src = self.__dict__.get("_src")
        if src is not None:
            table, row = src
            return float(table.t[table.key_offsets[row]]), float(table.t[table.key_offsets[row + 1] - 1])
        keys = self.expanded.keys
        return keys[0].t, keys[-1].t

    def _table_row(self) -> tuple[KeyTable, int]:
        """This curve as a one-channel key table with its own settings (and the row in it)."""
        from . import columns

        return columns.table_of([self]), 0

    @classmethod
    def of_checked_keys(cls, keys: tuple[Key, ...], **fields: Any) -> Curve:
        """A curve of keys that already passed the checks ``Curve`` makes on keys (the loader
        checks a whole channel's keys column by column); the other fields are checked as usual.
        The fast way to build a curve of many keys."""
        bound = _INIT_SIGNATURE.bind(None, keys, **fields)  # __init__'s defaults for the rest
        bound.apply_defaults()
        self = cls.__new__(cls)
        self._assign(*bound.args[1:])
        self._validate(check_keys=False)
        return self

    # -- validation ----------------------------------------------------------------------------
    def _validate(self, check_keys: bool = True) -> None:
        if not self.n_keys:
            raise FormatError("a curve needs at least one key", field="keys")
        if not isinstance(self.weighted, bool):
            raise FormatError(f"expected true or false, found {self.weighted!r}", field="weighted")
        if self.auto_smoothing not in AUTO_SMOOTHING:
            raise FormatError(f"unknown auto_smoothing {self.auto_smoothing!r}; expected one of "
                              f"{', '.join(AUTO_SMOOTHING)}", field="auto_smoothing")
        if self.anti_regression not in ANTI_REGRESSION:
            raise FormatError(f"unknown anti_regression {self.anti_regression!r}; expected one of "
                              f"{', '.join(ANTI_REGRESSION)}", field="anti_regression")
        if check_keys and not self._keys_look_valid():
            self._validate_keys()

    def _keys_look_valid(self) -> bool:
        """A bulk check of every key (numbers finite, times increasing, names known, handles
        present and pointing the right way); False sends the keys to the exact per-key check,
        which names the first problem."""
        keys = self.keys
        if not all(type(k) is Key for k in keys):
            return False
        nums = np.array([(k.t, k.v, k.back, k.amplitude, k.period, k.tension, k.continuity, k.bias) for k in keys])
        if not np.isfinite(nums).all() or not np.all(np.diff(nums[:, 0]) > 0):
            return False
        if any(k.v_in is not None and not math.isfinite(k.v_in) for k in keys):
            return False
        if not ({k.interp for k in keys} <= _INTERP_SET and {k.easing for k in keys} <= _EASING_SET
                and {m for k in keys for m in k.tangent} <= _TANGENT_SET):
            return False
        for k in keys:
            hi, ho = k.in_handle, k.out_handle
            if hi is None and ho is None and k.tangent[0] not in GIVEN_TANGENTS and k.tangent[1] not in GIVEN_TANGENTS:
                continue
            for mode, h, sign in ((k.tangent[0], hi, -1.0), (k.tangent[1], ho, 1.0)):
                if h is None:
                    if mode in GIVEN_TANGENTS:
                        return False
                elif not (math.isfinite(h[0]) and math.isfinite(h[1])) or h[0] * sign < 0:
                    return False
        return True

    def _validate_keys(self) -> None:
        prev = -math.inf
        for i, k in enumerate(self.keys):
            if not isinstance(k, Key):
                raise FormatError(f"expected a Key, found {type(k).__name__}", key=i)
            for name in ("t", "v", "v_in", "back", "amplitude", "period", "tension", "continuity", "bias"):
                x = getattr(k, name)
                if x is not None and not math.isfinite(x):
                    raise FormatError(f"{x!r} is not a finite number", key=i, field=name)
            if k.t <= prev:
                what = "duplicate" if k.t == prev else "unsorted"
                raise FormatError(f"{what} key time {k.t!r} (previous key at {prev!r}); key times must "
                                  "be strictly increasing", key=i, field="t")
            prev = k.t
            if k.interp not in INTERPS:
                raise FormatError(f"unknown interp {k.interp!r}; expected one of {', '.join(INTERPS)}",
                                  key=i, field="interp")
            if k.easing not in EASINGS:
                raise FormatError(f"unknown easing {k.easing!r}; expected one of {', '.join(EASINGS)}",
                                  key=i, field="easing")
            for side, mode in zip(("in", "out"), k.tangent, strict=True):
                attr = f"{side}_handle"
                if mode not in TANGENTS:
                    raise FormatError(f"unknown tangent mode {mode!r}; expected one of {', '.join(TANGENTS)}",
                                      key=i, field="tangent")
                h = k.in_handle if side == "in" else k.out_handle
                outer = i == (0 if side == "in" else len(self.keys) - 1)
                if mode in GIVEN_TANGENTS and h is None and (not outer or self._outer_handle_used(side)):
                    why = (f" (the linear extrapolation {'before' if side == 'in' else 'after'} the keys takes "
                           "its slope)" if outer else "")
                    raise FormatError(f"a {mode} tangent needs its handle: give {attr}=(dt, dv){why}",
                                      key=i, field=attr)
                if h is not None:
                    if not (math.isfinite(h[0]) and math.isfinite(h[1])):
                        raise FormatError(f"handle {list(h)!r} is not finite", key=i, field=attr)
                    if (side == "in" and h[0] > 0) or (side == "out" and h[0] < 0):
                        need = "<= 0" if side == "in" else ">= 0"
                        raise FormatError(f"handle {list(h)!r} points the wrong way: its dt must be {need}",
                                          key=i, field=attr)

    def _outer_handle_used(self, side: str) -> bool:
        """Whether the first key's in handle (``side`` "in") or the last key's out handle ("out")
        shapes the curve: only as the slope of a linear extrapolation on that side (Blender's
        rule, :func:`end_slopes`), when no slope is given and the key's segment is not constant,
        step or linear. Elsewhere that handle lies outside every segment."""
        ext = self.pre if side == "in" else self.post
        key = self.keys[0] if side == "in" else self.keys[-1]
        single = len(self.keys) == 1
        linear = ext.mode == "linear" or (ext.cyclic and ext.beyond == "linear" and (ext.count is not None or single))
        return linear and ext.slope is None and key.interp not in ("constant", "step_next", "linear")

    # -- derived data --------------------------------------------------------------------------
    @cached_property
    def columns(self) -> KeyColumns:
        """The keys as read-only columns (times, values, arriving values, modes)."""
        src = self.__dict__.get("_src")
        if src is not None:
            cols: KeyColumns = src[0].key_columns(src[1])
            return cols
        return key_columns(self.keys)

    @property
    def times(self) -> np.ndarray:
        return self.columns.t.copy()

    @property
    def values(self) -> np.ndarray:
        return self.columns.v.copy()

    @cached_property
    def expanded(self) -> Curve:
        """The curve its segments come from: this one, or with the inner loop written out as keys."""
        if self.inner_loop is None:
            return self
        try:
            keys = expand_inner_loop(self.keys, self.inner_loop)
        except FormatError as e:
            raise FormatError(e.message, field=e.field) from None
        return self.replace(keys=keys, inner_loop=None)

    @cached_property
    def handles(self) -> tuple[np.ndarray, np.ndarray]:
        """Resolved (in, out) handle offsets, each (n, 2), whatever the tangent modes.

        With an inner loop, a key's handles are those of its place in the expanded curve; a key
        the loop hides keeps the handles it would have without the loop.
        """
        bulk = self.__dict__.get("_bulk")
        src = self.__dict__.get("_src")
        if bulk is not None or src is not None:
            if bulk is None:
                from . import columns

                table, row = self._table_row()
                hin_all, hout_all = columns.resolve_handles(table)
            else:
                table, row = bulk.table, bulk.row
                hin_all, hout_all = bulk.hin, bulk.hout
            a, b = int(table.key_offsets[row]), int(table.key_offsets[row + 1])
            hin, hout = hin_all[a:b], hout_all[a:b]
            hin.flags.writeable = hout.flags.writeable = False
            return hin, hout
        if self.inner_loop is not None:
            exp = self.expanded
            ehin, ehout = exp.handles
            plain_in, plain_out = self.replace(inner_loop=None).handles
            where = {k.t: i for i, k in enumerate(exp.keys)}
            hin, hout = plain_in.copy(), plain_out.copy()
            lo, hi = self.inner_loop.looped_interval
            for i, k in enumerate(self.keys):
                hidden = lo <= k.t <= hi and not (self.inner_loop.proto_start <= k.t < self.inner_loop.proto_end)
                if not hidden and k.t in where:
                    hin[i], hout[i] = ehin[where[k.t]], ehout[where[k.t]]
            return _read_only(hin), _read_only(hout)
        hin, hout = tangents.resolve(self.keys, pre=self.pre, post=self.post,
                                     auto_smoothing=self.auto_smoothing, columns=self.columns)
        # a free/aligned end key may leave out its outer handle (no segment uses it): it mirrors
        # the inner one, as Blender's end handles do (zero when the key has neither)
        if np.isnan(hin[0]).any():
            hin[0] = -hout[0] if np.isfinite(hout[0]).all() else 0.0
        if np.isnan(hout[-1]).any():
            hout[-1] = -hin[-1] if np.isfinite(hin[-1]).all() else 0.0
        return _read_only(hin), _read_only(hout)

    def resolved_keys(self) -> tuple[Key, ...]:
        """The keys with their resolved ``in``/``out`` handles filled in (tangent modes kept)."""
        hin, hout = self.handles
        return tuple(k.replace(in_handle=(float(hin[i, 0]), float(hin[i, 1])),
                               out_handle=(float(hout[i, 0]), float(hout[i, 1])))
                     for i, k in enumerate(self.keys))

    @cached_property
    def piecewise(self) -> Piecewise:
        """The compiled engine segments of this curve (one channel)."""
        bulk = self.__dict__.get("_bulk")
        if bulk is not None:
            segments: Piecewise = bulk.segments.channel(bulk.row)
            return segments
        if "_src" in self.__dict__:
            from . import columns

            table, row = self._table_row()
            hin, hout = self.handles
            return columns.compile_table(table, np.asarray(hin), np.asarray(hout)).channel(0)
        if self.inner_loop is not None:
            return _loop_ends(self, _compile(self.expanded))
        return _compile(self.expanded)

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
            An array of ``times``' shape that receives the result and is returned (numpy's
            ``out=``: its shape is checked, and it must be float64: no cast, as for ``numpy.dot``).
        fast : bool, optional
            The compiled kernels, as for :func:`motioncurves.piecewise.evaluate`: ``None``
            (default) uses them once they are loaded, ``True`` loads and uses them now, ``False``
            is the numpy path (the reference).

        Returns
        -------
        float or numpy.ndarray
            A float for a Python or numpy scalar; an array of ``times``' shape otherwise (0-d for
            a 0-d array, as scipy's splines return); ``out`` when given.

        Examples
        --------
        >>> from motioncurves import Curve, Key
        >>> import numpy as np
        >>> c = Curve([Key(0, 0.0, interp="linear"), Key(10, 5.0)])
        >>> c(4.0)
        2.0
        >>> c(np.array(4.0)).shape
        ()
        >>> c(np.zeros((2, 3))).shape
        (2, 3)
        """
        pw = self.piecewise
        if out is None and fast is not False and times.__class__ is float and derivative.__class__ is int \
                and 0 <= derivative <= 3:
            sc = pw.__dict__.get("_scalar")  # the compiled scalar path (see Piecewise.__call__)
            if sc:
                return sc(times, derivative)  # type: ignore[no-any-return]
        return pw(times, derivative, out, fast=fast)

    # -- calculus (the engine's, on the compiled segments) ------------------------------------
    def integrate(self, a: float, b: float) -> float:
        r"""The definite integral :math:`\int_a^b p(t)\,dt`, exact, over the keys and the extrapolation.

        Bounds may lie outside the keys wherever the extrapolation defines the curve (constant,
        linear, cycle, cycle_offset, oscillate, with counts): a cycling curve integrated over two
        periods gives twice its keyed integral. See :meth:`motioncurves.piecewise.Piecewise.integrate`
        for the closed forms.

        Parameters
        ----------
        a, b : float
            Finite bounds in the curve's time unit.

        Returns
        -------
        float
            The integral (value x time units).

        Raises
        ------
        ValueError
            a bound that is not finite.

        Examples
        --------
        >>> from motioncurves import Curve, Key
        >>> c = Curve([Key(0, 0.0, interp="linear"), Key(1, 1.0)], post="cycle")
        >>> c.integrate(0, 2)
        1.0
        """
        return self.piecewise.integrate(a, b)

    def roots(self, y: float = 0.0, derivative: int = 0) -> NDArray[np.float64]:
        """Sorted times between the first and last key where the curve (or a derivative) equals ``y``.

        Parameters
        ----------
        y : float, optional
            The level.
        derivative : int, optional
            0 for the curve, 1 for its velocity, ...

        Returns
        -------
        numpy.ndarray
            The times, sorted (see :meth:`motioncurves.piecewise.Piecewise.roots` for the methods
            per segment kind).

        Examples
        --------
        >>> from motioncurves import Curve, Key
        >>> c = Curve([Key(0, -1.0, interp="linear"), Key(4, 1.0)])
        >>> c.roots().tolist()
        [2.0]
        """
        return self.piecewise.roots(y, derivative)

    def derivative(self, n: int = 1) -> Piecewise:
        """The n-th derivative as engine segments (exact; polynomial segments only).

        Parameters
        ----------
        n : int, optional
            The order.

        Returns
        -------
        Piecewise
            Over the keys' breakpoints (extended past them, as scipy's ``PPoly.derivative``).

        Raises
        ------
        ValueError
            the curve has Bezier (weighted handles not a third of the interval) or easing
            segments, whose derivatives are not polynomials; evaluate ``curve(t, derivative=n)``
            instead.

        Examples
        --------
        >>> from motioncurves import Curve, Key
        >>> c = Curve([Key(0, 0.0, interp="linear"), Key(2, 4.0)])
        >>> c.derivative()(1.0)
        2.0
        """
        return self.piecewise.derivative(derivative_order(n))

    def antiderivative(self, n: int = 1) -> Piecewise:
        """An n-th antiderivative as engine segments, zero at the first key (exact; polynomial segments only).

        Parameters
        ----------
        n : int, optional
            The order.

        Returns
        -------
        Piecewise
            Continuous across the keys; its differences are the curve's integrals over the keys
            (:meth:`integrate` also covers the extrapolation).

        Raises
        ------
        ValueError
            the curve has Bezier or easing segments (use :meth:`integrate`).

        Examples
        --------
        >>> from motioncurves import Curve, Key
        >>> c = Curve([Key(0, 1.0, interp="linear"), Key(2, 1.0)])
        >>> c.antiderivative()(2.0)
        2.0
        """
        return self.piecewise.antiderivative(derivative_order(n))

    def extrema(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Times and values of the local extrema between the first and last key, with the end points.

        Returns
        -------
        times, values : numpy.ndarray
            Where the velocity changes sign, and the first and last key's times (the last just
            before it, the left limit).

        Examples
        --------
        >>> from motioncurves import Curve, Key
        >>> c = Curve([Key(0, 0.0), Key(5, 1.0), Key(10, 0.0)])
        >>> [round(float(t), 6) for t in c.extrema()[0]]
        [0.0, 5.0, 10.0]
        """
        return self.piecewise.extrema()

    def replace(self, **changes: Any) -> Curve:
        """A copy with some fields changed (curves are immutable values)."""
        src = self.__dict__.get("_src")
        if src is not None and "keys" not in changes and changes.get("inner_loop") is None:
            # the same key columns with other settings: still no Key objects
            new = Curve.__new__(Curve)
            d = new.__dict__
            own = self.__dict__
            for name in _SETTINGS:
                d[name] = own[name]
            d["_src"] = src
            if "keys" in own:
                d["keys"] = own["keys"]
            for name, value in changes.items():
                if name not in _SETTINGS:
                    raise TypeError(f"Curve has no field {name!r}")
                if name in ("pre", "post"):
                    value = Extrapolation.of(value)
                elif name == "frames_per_unit":
                    value = float(value)
                d[name] = value
            new._validate(check_keys=False)
            return new
        current = {f.name: getattr(self, f.name) for f in fields(self)}
        current.update(changes)
        return Curve(**current)

    def with_keys(self, keys: Sequence[Key]) -> Curve:
        return self.replace(keys=tuple(keys))

    def _repr_png_(self) -> bytes:
        """Jupyter shows a curve as its plot (keys, handles, derivative panels)."""
        from . import plot

        return plot.curve_png(self)

    def __repr__(self) -> str:
        t0, t1 = self.key_span
        return f"Curve({self.n_keys} keys, t=[{t0:g}, {t1:g}], pre={self.pre.mode}, post={self.post.mode})"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Curve):
            return NotImplemented
        return all(getattr(self, f) == getattr(other, f) for f in (
            "keys", "weighted", "auto_smoothing", "anti_regression", "pre", "post", "unit",
            "rotation_order", "frames_per_unit", "meta", "inner_loop"))

    __hash__ = None  # type: ignore[assignment]


def _slope(h: np.ndarray) -> float:
    return float(h[1] / h[0]) if h[0] != 0 else 0.0


_INIT_SIGNATURE = inspect.signature(Curve.__init__)
#: the fields of a curve other than its keys
_SETTINGS = tuple(f.name for f in fields(Curve) if f.name != "keys")


def end_slopes(c: Curve, hin: np.ndarray, hout: np.ndarray) -> tuple[float, float]:
    r"""Slopes of linear extrapolation at both ends, decided by the end keys (Blender's rule).

    Parameters
    ----------
    c : Curve
        The curve.
    hin, hout : numpy.ndarray
        Its resolved in and out handles, each of shape (n, 2) (:attr:`Curve.handles`).

    Returns
    -------
    pre, post : float
        The slope (value per time unit) of the line before the first and after the last key.

    Notes
    -----
    An extrapolation's own ``slope`` wins. Otherwise, as Blender's ``fcurve_eval_keyframes``
    extrapolates linearly: an end key that starts a ``constant`` or ``step_next`` segment gives
    slope 0; a ``linear`` one continues the line through the end key and its neighbour; any other
    (``bezier``, easings) the slope of its outward handle, :math:`\Delta v / \Delta t` (0 for a
    handle without time extent). One key alone extrapolates with slope 0 unless given one.

    References
    ----------
    .. [1] Blender manual, "F-Curves, Extrapolation",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/introduction.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.curve import end_slopes
    >>> c = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 5.0)], pre="linear", post="linear")
    >>> end_slopes(c, *c.handles)
    (0.5, 0.5)
    >>> c(20.0)
    10.0
    """
    keys = c.keys
    n = len(keys)

    def rule(i: int, outward: np.ndarray, neighbour: int | None) -> float:
        interp = keys[i].interp
        if interp in ("constant", "step_next"):
            return 0.0
        if interp == "linear":
            if neighbour is None:
                return 0.0
            j0, j1 = sorted((i, neighbour))
            return (keys[j1].value_in - keys[j0].v) / (keys[j1].t - keys[j0].t)
        return _slope(outward)

    pre = c.pre.slope if c.pre.slope is not None else rule(0, hin[0], 1 if n > 1 else None)
    post = c.post.slope if c.post.slope is not None else rule(n - 1, hout[-1], n - 2 if n > 1 else None)
    return pre, post


def _read_only(a: np.ndarray) -> np.ndarray:
    """A cached array of an immutable value, read-only (a copy when the array is shared)."""
    a = np.asarray(a)
    if a.flags.writeable:
        a = a.copy() if a.base is not None else a
        a.flags.writeable = False
    return a


def _end_rule(side: Extrapolation, value: float, slope: float, single: bool) -> EndRule:
    mode = side.mode
    if single and side.cyclic:
        mode = side.base
    code = MODE_CODES[mode]
    return EndRule(mode=code, value=value, slope=slope, count=int(side.count or 0),
                   beyond=MODE_CODES[side.beyond], seam=SEAM_CODES[side.seam])


def _loop_ends(c: Curve, pw: Piecewise) -> Piecewise:
    """An inner-loop curve's end rules from the authored end keys the loop hides, where there are
    (:func:`motioncurves.loops.hidden_end_keys`, Ts's rule): their values anchor a held or linear
    side (the written-out copy keeps the value at the end key's own time), their slopes (the
    curve's own end slopes without the loop, or the side's given slope) a linear one, and the
    repetitions' offset is taken between the two end keys' values."""
    assert c.inner_loop is not None
    first, last = hidden_end_keys(c.keys, c.inner_loop)
    if first is None and last is None:
        return pw
    plain = c.replace(inner_loop=None)
    pre_slope, post_slope = end_slopes(plain, *plain.handles)
    exp = c.expanded.keys
    pre, post = pw.pre, pw.post
    if first is not None:
        pre = replace(pre, value=first.value_in, slope=pre_slope)
    if last is not None:
        post = replace(post, value=last.v, slope=post_slope)
    f, l_ = first or exp[0], last or exp[-1]
    out = replace(pw, pre=pre, post=post, cycle_delta=float(l_.v - f.v),
                  pre_cycle_delta=float(l_.value_in - f.value_in))
    if last is not None and not c.post.cyclic and not c.pre.cyclic:
        # Ts gives the loop's closing copy its own time (the echo's value there) and the hidden key
        # the times after it; segments are right-continuous and a side's rule starts at the last
        # break, so the closing value holds on [hi, next float) and the side starts just after
        # (a cycling other side keeps the domain as it is: its period would change by an ulp)
        hi = float(out.breaks[-1])
        nxt = float(np.nextafter(hi, np.inf))
        row = np.zeros((1, out.coef.shape[1]))
        row[0, 0] = float(exp[-1].v)  # the closing copy's value
        kv = None if out.knot_values is None else np.append(out.knot_values, np.nan)
        line = c.post.base == "linear"
        out = replace(out, breaks=np.append(out.breaks, nxt), kinds=np.append(out.kinds, POLY).astype(out.kinds.dtype),
                      coef=np.vstack([out.coef, row]), knot_values=kv,
                      post=replace(post, value=post.value + post.slope * (nxt - hi) if line else post.value))
    return out


def _compile(c: Curve) -> Piecewise:
    keys = c.keys
    n = len(keys)
    hin, hout = c.handles
    pre_slope, post_slope = end_slopes(c, hin, hout)
    single = n == 1
    pre = _end_rule(c.pre, keys[0].value_in, pre_slope, single)
    post = _end_rule(c.post, keys[-1].v, post_slope, single)
    delta = keys[-1].v - keys[0].v
    if single:
        # One key: a unit segment carrying the post line; the end rules do the rest.
        k = keys[0]
        line = post_slope if c.post.base == "linear" else 0.0
        rows = np.zeros((1, 2))
        rows[0] = (k.v, line)
        post = replace(post, value=k.v + line)
        return Piecewise(np.array([k.t, k.t + 1.0]), np.zeros(1, np.int8), rows, pre, post, 0.0)

    t, v, vin = c.columns.t.copy(), c.columns.v, c.columns.vin  # (t: the breaks, a writable array)
    code = np.fromiter(map(INTERP_CODES.__getitem__, c.columns.interp[:-1]), np.int64, n - 1)
    m = n - 1
    h = np.diff(t)
    v0, v1 = v[:-1], vin[1:]
    kinds = np.zeros(m, np.int8)
    coef = np.zeros((m, MIN_WIDTH))
    knot_values = np.full(m, np.nan)
    is_const = code == INTERP_CODES["constant"]
    is_next = code == INTERP_CODES["step_next"]
    is_lin = code == INTERP_CODES["linear"]
    is_bez = code == INTERP_CODES["bezier"]
    is_ease = code >= len(BASIC_INTERPS)
    coef[is_const, 0] = v0[is_const]
    coef[is_next, 0] = v[1:][is_next]
    knot_values[is_next] = v0[is_next]
    coef[is_lin, 0] = v0[is_lin]
    coef[is_lin, 1] = ((v1 - v0) / h)[is_lin]
    if is_bez.any():
        idx = np.flatnonzero(is_bez)
        ho = hout[:-1][idx].copy()
        hi = hin[1:][idx].copy()
        hh = h[idx]
        if c.weighted:
            a, b = ho[:, 0] / hh, -hi[:, 0] / hh
            a2, b2 = anti_regression_arrays(a, b, c.anti_regression)
            ho = _rescale_rows(ho, a, a2, hh, 1.0)
            hi = _rescale_rows(hi, b, b2, hh, -1.0)
            third = 1.0 / 3.0
            poly = (np.abs(a2 - third) <= 1e-12) & (np.abs(b2 - third) <= 1e-12)
            with np.errstate(divide="ignore", invalid="ignore"):
                m0, m1 = ho[:, 1] / ho[:, 0], hi[:, 1] / hi[:, 0]
        else:
            poly = np.ones(len(idx), bool)
            m0 = _unweighted_slopes(ho, idx, "out")
            m1 = _unweighted_slopes(hi, idx + 1, "in")
        if poly.any():
            p = idx[poly]
            coef[p, :4] = hermite_power_rows(v0[p], v1[p], m0[poly], m1[poly], h[p])
        if (~poly).any():
            q = idx[~poly]
            kinds[q] = BEZIER
            hq, iq = ho[~poly], hi[~poly]
            coef[q, :8] = np.stack([t[q], t[q] + hq[:, 0], t[q + 1] + iq[:, 0], t[q + 1],
                                    v0[q], v0[q] + hq[:, 1], v1[q] + iq[:, 1], v1[q]], axis=1)
    if is_ease.any():
        from . import easing

        for i in np.flatnonzero(is_ease):
            k = keys[i]
            kinds[i] = EASING
            coef[i, :7] = (EASING_INTERPS.index(k.interp), easing.direction_code(k.interp, k.easing), v0[i], v1[i],
                           k.back, k.amplitude, k.period / c.frames_per_unit)
    kv = knot_values if np.isfinite(knot_values).any() else None
    if not (kinds != POLY).any() and not np.any(coef[:, 4:]):
        coef = coef[:, :4]
    # cycle_offset: each side's repetitions join the values the keyed range is approached with
    # (after: v_last - v_first; before: the arriving values, v_in, of the two end keys)
    pre_delta = keys[-1].value_in - keys[0].value_in
    return Piecewise(t, kinds, coef, pre, post, float(delta), kv, float(pre_delta))


INTERP_CODES = {name: i for i, name in enumerate(INTERPS)}


def hermite_power_rows(p0: np.ndarray, p1: np.ndarray, m0: np.ndarray, m1: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Power coefficients (lowest first, in t - t0) of cubic Hermite segments, (S, 4).

    With values p0, p1 and slopes m0, m1 at the ends of a segment of length h:
    ``a0 = p0``, ``a1 = m0``, ``a2 = (3 (p1 - p0) / h - 2 m0 - m1) / h``,
    ``a3 = (2 (p0 - p1) / h + m0 + m1) / h^2`` (:func:`motioncurves.basis.hermite_to_power`
    written out; the bulk compile uses the same expression, so the two agree bit for bit).
    """
    out = np.empty((len(h), 4))
    out[:, 0] = p0
    out[:, 1] = m0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        dp = (p1 - p0) / h
        out[:, 2] = (3.0 * dp - 2.0 * m0 - m1) / h
        out[:, 3] = (m0 + m1 - 2.0 * dp) / (h * h)
    return out


def rescale_handle(handle: np.ndarray, frac: float, new_frac: float, h: float, sign: float) -> np.ndarray:
    """One handle scaled along its direction to a new time extent.

    Parameters
    ----------
    handle : numpy.ndarray
        The handle offset ``(dt, dv)``.
    frac, new_frac : float
        Its time extent and the wanted one, as fractions of the segment.
    h : float
        The segment's length.
    sign : {-1.0, 1.0}
        -1 for an in handle, +1 for an out handle.

    Returns
    -------
    numpy.ndarray
        The new handle, ``handle * new_frac / frac`` (same direction); a handle without time
        extent grows horizontally to ``(sign new_frac h, 0)``.

    Notes
    -----
    Scaling along the handle keeps its slope, so the curve stays :math:`C^1` at a key whose
    handles were aligned; this is how the anti-regression rules shorten handles, as Blender's
    ``BKE_fcurve_correct_bezpart`` and Ts do.

    References
    ----------
    .. [1] OpenUSD, "Ts: Regressive Splines", https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.curve import rescale_handle
    >>> rescale_handle(np.array([6.0, 3.0]), 0.6, 0.3, 10.0, 1.0)
    array([3. , 1.5])
    """
    return np.asarray(_rescale_rows(np.asarray(handle, dtype=float)[None, :], np.array([frac]), np.array([new_frac]),
                                    np.array([h]), sign)[0])


def _rescale_rows(handles: np.ndarray, frac: np.ndarray, new_frac: np.ndarray, h: np.ndarray,
                  sign: float) -> np.ndarray:
    """Handles scaled along their direction from a time extent of ``frac`` to ``new_frac`` of the
    segment (a handle without extent grows horizontally)."""
    out = handles.copy()
    change = new_frac != frac
    grow = change & (frac <= 0)
    scale = change & (frac > 0)
    out[scale] *= (new_frac[scale] / frac[scale])[:, None]
    out[grow, 0] = sign * new_frac[grow] * h[grow]
    out[grow, 1] = 0.0
    return out


def _unweighted_slopes(handles: np.ndarray, key_index: np.ndarray, side: str) -> np.ndarray:
    vertical = (handles[:, 0] == 0) & (handles[:, 1] != 0)
    if vertical.any():
        j = int(np.flatnonzero(vertical)[0])
        raise FormatError(f"handle {list(map(float, handles[j]))!r} is vertical: an unweighted channel needs a "
                          "finite slope dv/dt", key=int(key_index[j]), field=f"{side}_handle")
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(handles[:, 0] != 0, handles[:, 1] / handles[:, 0], 0.0)

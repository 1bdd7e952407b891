"""Keys: the animator's control points.

A key is a control point (t, v) of a motion curve, the interpolation of the segment that starts
at it, and its tangents: a mode per side and, where the mode needs them, handles. Handles are
offsets from the key point: ``in_handle = (dt, dv)`` with ``dt <= 0`` (towards the previous key)
and ``out_handle = (dt, dv)`` with ``dt >= 0``.

A dual-valued key (``v_in``, USD's pre-value) is approached from the left at ``v_in`` and takes
the value ``v`` at ``t`` itself: the curve is right-continuous.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from operator import attrgetter
from typing import Any, NamedTuple

import numpy as np

from .errors import shown

__all__ = ["Key", "KeyColumns", "key_columns"]

#: Interpolations of the segment that starts at a key.
BASIC_INTERPS = ("constant", "step_next", "linear", "bezier")
EASING_INTERPS = ("sine", "quad", "cubic", "quart", "quint", "expo", "circ", "back", "bounce", "elastic")
INTERPS = BASIC_INTERPS + EASING_INTERPS

#: Tangent modes. Explicit modes keep or derive handles locally; the others are automatic and are
#: recomputed from the neighbouring keys whenever the curve changes.
EXPLICIT_TANGENTS = ("free", "aligned", "vector", "flat")
BLENDER_TANGENTS = ("auto", "auto_clamped")
CLASSIC_TANGENTS = ("catmull_rom", "cardinal", "tcb", "monotone", "natural", "plateau")
MAYA_TANGENTS = ("maya_spline", "maya_clamped", "maya_auto")
TANGENTS = EXPLICIT_TANGENTS + BLENDER_TANGENTS + CLASSIC_TANGENTS + MAYA_TANGENTS
#: Modes whose handles come from the file (they must be present there).
GIVEN_TANGENTS = ("free", "aligned")

EASINGS = ("auto", "in", "out", "in_out")

DEFAULT_BACK = 1.70158
DEFAULT_AMPLITUDE = 0.8
DEFAULT_PERIOD = 4.1

Handle = tuple[float, float]



#: number types taken as they are by :class:`Key` (anything else is checked by ``_real``)
_REAL = frozenset({float, int, np.float64, np.float32, np.int64, np.int32})

def _real(x: object, name: str, what: str) -> float:
    """``x`` as a float, or an error naming the field: a string (even ``"3"``) is a ``ValueError``,
    ``None`` or another non-number a ``TypeError``, as ``float()`` raises them."""
    if isinstance(x, (str, bytes)):
        raise ValueError(f"Key: {name} ({what}) must be a real number, got {x!r}")
    try:
        return float(x)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise TypeError(f"Key: {name} ({what}) must be a real number, got {shown(x)}") from None

@dataclass(frozen=True, init=False)
class Key:
    r"""One key of a scalar motion curve: a control point, its segment's interpolation, its tangents.

    Parameters
    ----------
    t : float
        The key's time, in the curve's time unit (frames or seconds).
    v : float
        The key's value (the value at ``t`` itself).
    interp : str, default "bezier"
        Interpolation of the segment that starts at this key: ``constant``, ``step_next``,
        ``linear``, ``bezier`` or an easing family (``sine``, ``quad``, ``cubic``, ``quart``,
        ``quint``, ``expo``, ``circ``, ``back``, ``bounce``, ``elastic``).
    tangent : str or (str, str), default ("auto_clamped", "auto_clamped")
        Tangent mode of the in and out side; a single string sets both. Explicit modes:
        ``free``, ``aligned``, ``vector``, ``flat``; automatic: Blender's ``auto``,
        ``auto_clamped``, the classic ``catmull_rom``, ``cardinal``, ``tcb``, ``monotone``,
        ``natural``, ``plateau``, Maya's ``maya_spline``, ``maya_clamped``, ``maya_auto``.
    in_handle, out_handle : (float, float), optional
        Handle offsets ``(dt, dv)`` from the key point, ``dt <= 0`` for the in handle and
        ``dt >= 0`` for the out handle. Required on a ``free``/``aligned`` side; recomputed (the
        given one ignored) on automatic sides.
    v_in : float, optional
        The value the curve approaches from the left (USD's pre-value): a dual-valued key
        jumps from ``v_in`` to ``v`` at ``t``.
    easing : {"auto", "in", "out", "in_out"}, default "auto"
        Direction of an easing segment (``auto`` as Blender:
        :func:`~motioncurves.easing.direction_code`).
    back : float, default 1.70158
        Overshoot of the ``back`` easing (Penner's and Blender's default).
    amplitude : float, default 0.8
        Amplitude of the ``elastic`` easing.
    period : float, default 4.1
        Period of the ``elastic`` easing, in frames (Blender's default).
    tension, continuity, bias : float, default 0.0
        Parameters of the ``cardinal`` (tension) and ``tcb`` (all three) tangent modes.
    meta : mapping, optional
        Free metadata, carried through reading and writing.

    Notes
    -----
    Keys are immutable values, not validated on their own: a :class:`~motioncurves.curve.Curve`
    checks its keys and names the first bad one by index and field. The curve is
    right-continuous: for :math:`t < t_k` near :math:`t_k` it tends to ``v_in`` (or ``v``), at
    :math:`t_k` it is ``v``. The handle convention is Blender's (handles as points relative to the
    key, the in handle pointing back in time); Maya stores tangents as angles and weights and USD
    as slope and width: :mod:`motioncurves.io` converts, exactly.

    References
    ----------
    .. [1] Blender manual, "F-Curves" (keyframe interpolation, handle types, easing),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/introduction.html
    .. [2] OpenUSD, "Ts: Splines" (knots, pre-values, tangent width and slope),
       https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> k = mc.Key(10, 2.0, tangent="free", in_handle=(-3, 0), out_handle=(3, 1))
    >>> k.tangent, k.out_handle
    (('free', 'free'), (3.0, 1.0))
    >>> mc.Key(5, 1.0, v_in=0.0).value_in
    0.0
    >>> k.replace(v=4.0).v
    4.0
    """

    t: float
    v: float
    interp: str
    tangent: tuple[str, str]
    in_handle: Handle | None
    out_handle: Handle | None
    # The defaults below are also class attributes: a key built by :meth:`plain` stores only
    # the six fields above and reads these from the class.
    v_in: float | None = None
    easing: str = "auto"
    back: float = DEFAULT_BACK
    amplitude: float = DEFAULT_AMPLITUDE
    period: float = DEFAULT_PERIOD
    tension: float = 0.0
    continuity: float = 0.0
    bias: float = 0.0
    meta: Mapping[str, Any] | None = None

    def __init__(
        self,
        t: float,
        v: float,
        interp: str = "bezier",
        tangent: str | tuple[str, str] | Sequence[str] = ("auto_clamped", "auto_clamped"),
        in_handle: Sequence[float] | None = None,
        out_handle: Sequence[float] | None = None,
        v_in: float | None = None,
        easing: str = "auto",
        back: float = DEFAULT_BACK,
        amplitude: float = DEFAULT_AMPLITUDE,
        period: float = DEFAULT_PERIOD,
        tension: float = 0.0,
        continuity: float = 0.0,
        bias: float = 0.0,
        meta: Mapping[str, Any] | None = None,
    ) -> None:
        pair = (tangent, tangent) if tangent.__class__ is str else (str(tangent[0]), str(tangent[1]))  # type: ignore[index]
        if t.__class__ in _REAL and v.__class__ in _REAL:  # the common case: one set lookup each
            t, v = float(t), float(v)
        else:
            t, v = _real(t, "t", "the key's time"), _real(v, "v", "the key's value")
        # frozen: fill the instance dict directly (one call, the fast way to build many keys)
        self.__dict__.update({
            "t": t, "v": v, "interp": interp, "tangent": pair,
            "in_handle": None if in_handle is None else (float(in_handle[0]), float(in_handle[1])),
            "out_handle": None if out_handle is None else (float(out_handle[0]), float(out_handle[1])),
            "v_in": None if v_in is None else float(v_in), "easing": easing, "back": float(back),
            "amplitude": float(amplitude), "period": float(period), "tension": float(tension),
            "continuity": float(continuity), "bias": float(bias), "meta": meta,
        })

    @classmethod
    def plain(cls, t: float, v: float, interp: str = "bezier",
              tangent: tuple[str, str] = ("auto_clamped", "auto_clamped"),
              in_handle: Handle | None = None, out_handle: Handle | None = None) -> Key:
        """A key from values already checked and converted (floats, a mode pair, float pairs):
        the loader's fast path for the common key; everything else at its default."""
        key = object.__new__(cls)
        d = key.__dict__
        d["t"] = t
        d["v"] = v
        d["interp"] = interp
        d["tangent"] = tangent
        d["in_handle"] = in_handle
        d["out_handle"] = out_handle
        return key

    @property
    def value_in(self) -> float:
        """The value the curve approaches from the left (``v_in`` if dual valued, else ``v``)."""
        return self.v if self.v_in is None else self.v_in

    @property
    def in_mode(self) -> str:
        return self.tangent[0]

    @property
    def out_mode(self) -> str:
        return self.tangent[1]

    def replace(self, **changes: Any) -> Key:
        """A copy with some fields changed (keys are immutable values)."""
        return replace(self, **changes)


class KeyColumns(NamedTuple):
    """The keys of a curve as columns, for vectorised work (read-only arrays of length n).

    Parameters
    ----------
    t : numpy.ndarray
        Key times, float64.
    v : numpy.ndarray
        Key values, float64.
    vin : numpy.ndarray
        The value each key is approached with (:attr:`Key.value_in`: ``v_in`` if dual valued,
        else ``v``).
    m_in, m_out : numpy.ndarray
        Tangent mode names of the in and out sides, object arrays.
    interp : numpy.ndarray
        Interpolation names of the segments the keys start, an object array.

    Notes
    -----
    The tangent solvers and the compiler read keys through these columns, so that their work
    is numpy over all keys at once rather than a Python loop per key.

    References
    ----------
    .. [1] NumPy, "Structured arrays and record arrays" (column-wise data),
       https://numpy.org/doc/stable/user/basics.rec.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.keys import key_columns
    >>> cols = key_columns([mc.Key(0, 1.0), mc.Key(4, 2.0, v_in=0.5)])
    >>> cols.t, cols.vin
    (array([0., 4.]), array([1. , 0.5]))
    """

    t: np.ndarray
    v: np.ndarray
    #: the value each key is approached with (``Key.value_in``: ``v_in`` if dual valued, else ``v``)
    vin: np.ndarray
    #: tangent modes per side and segment interpolations, as object arrays of names
    m_in: np.ndarray
    m_out: np.ndarray
    interp: np.ndarray


_T, _V, _V_IN, _TANGENT, _INTERP = (attrgetter(a) for a in ("t", "v", "v_in", "tangent", "interp"))


def key_columns(keys: Sequence[Key]) -> KeyColumns:
    """The columns of ``keys``, read-only arrays for vectorised work.

    Parameters
    ----------
    keys : sequence of Key
        The keys, in order.

    Returns
    -------
    KeyColumns
        Times, values, arriving values, tangent modes and interpolations, each an array of
        length ``len(keys)`` with its write flag off.

    Notes
    -----
    One pass per column (``numpy.fromiter`` over an attribute getter), no per-key Python work
    beyond reading the attributes; ``vin`` is ``v`` itself when no key is dual valued.

    References
    ----------
    .. [1] NumPy, ``numpy.fromiter``,
       https://numpy.org/doc/stable/reference/generated/numpy.fromiter.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.keys import key_columns
    >>> cols = key_columns([mc.Key(0, 1.0, interp="linear"), mc.Key(4, 2.0)])
    >>> cols.v, list(cols.interp), cols.v.flags.writeable
    (array([1., 2.]), ['linear', 'bezier'], False)
    """
    n = len(keys)
    t = np.fromiter(map(_T, keys), float, n)
    v = np.fromiter(map(_V, keys), float, n)
    dual = [x for x in map(_V_IN, keys) if x is not None]
    vin = np.array([k.value_in for k in keys], dtype=float) if dual else v
    tangents = list(map(_TANGENT, keys))
    m_in = np.empty(n, dtype=object)
    m_out = np.empty(n, dtype=object)
    m_in[:] = [a for a, _ in tangents]
    m_out[:] = [b for _, b in tangents]
    interp = np.empty(n, dtype=object)
    interp[:] = list(map(_INTERP, keys))
    cols = KeyColumns(t, v, vin, m_in, m_out, interp)
    for a in cols:
        a.setflags(write=False)
    return cols

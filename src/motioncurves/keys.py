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
from typing import Any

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


@dataclass(frozen=True, init=False)
class Key:
    """One key of a scalar motion curve.

    ``tangent`` is a pair ``(in_mode, out_mode)``; pass a single string for both sides.
    ``in_handle``/``out_handle`` are required for ``free``/``aligned`` sides and ignored (then
    recomputed) for automatic modes. Easing parameters (``easing``, ``back``, ``amplitude``,
    ``period``) apply to easing interpolations, ``tension``/``continuity``/``bias`` to the
    ``cardinal`` and ``tcb`` modes.
    """

    t: float
    v: float
    interp: str
    tangent: tuple[str, str]
    in_handle: Handle | None
    out_handle: Handle | None
    v_in: float | None
    easing: str
    back: float
    amplitude: float
    period: float
    tension: float
    continuity: float
    bias: float
    meta: Mapping[str, Any] | None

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
        # frozen: fill the instance dict directly (one call, the fast way to build many keys)
        self.__dict__.update({
            "t": float(t), "v": float(v), "interp": interp, "tangent": pair,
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
        key.__dict__.update({
            "t": t, "v": v, "interp": interp, "tangent": tangent, "in_handle": in_handle, "out_handle": out_handle,
            "v_in": None, "easing": "auto", "back": DEFAULT_BACK, "amplitude": DEFAULT_AMPLITUDE,
            "period": DEFAULT_PERIOD, "tension": 0.0, "continuity": 0.0, "bias": 0.0, "meta": None,
        })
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

"""Extrapolation: what a curve does before its first key and after its last.

Modes (per side, ``pre`` and ``post``):

* ``constant``: hold the end value (a dual-valued first key holds its ``v_in`` before it).
* ``linear``: continue with a slope. Without an explicit ``slope`` the end key's own ``interp``
  decides, as in Blender: after ``constant`` flat, after ``linear`` the chord to the neighbouring
  key (flat with one key), otherwise the slope of the outward handle (the first key's ``in``, the
  last key's ``out``). ``slope`` given: exactly that slope (USD's sloped extrapolation).
* ``cycle``: repeat the keyed range, period P = t_last - t_first.
* ``cycle_offset``: repeat, each repetition shifted by the value change over one cycle
  (v_last - v_first after the keys; v_in_last - v_in_first before them, which differ only for
  dual-valued end keys), so the motion accumulates.
* ``oscillate``: ping-pong: every other repetition runs backwards in time.

A cycling mode may carry ``count`` (>= 1, repetitions on that side; ``None`` is forever) and
``beyond`` (``constant`` or ``linear``): past ``count`` repetitions the curve extrapolates from the
original end key with that mode (so the value jumps back, as in Blender where the Cycles modifier
stops applying). At an exact repetition boundary the value is that of the repetition nearer the
keyed range, as in Blender. A curve with a single key that cycles is constant.

The evaluation itself (the time mapping) lives in :mod:`motioncurves.piecewise`, which applies it
to every channel of a packed table at once.
"""

from __future__ import annotations

from dataclasses import dataclass

MODES = ("constant", "linear", "cycle", "cycle_offset", "oscillate")
CYCLIC_MODES = ("cycle", "cycle_offset", "oscillate")
BEYOND_MODES = ("constant", "linear")

# Engine codes (per channel, per side).
CONSTANT, LINEAR, CYCLE, CYCLE_OFFSET, OSCILLATE, EXTEND = 0, 1, 2, 3, 4, 5
MODE_CODES = {"constant": CONSTANT, "linear": LINEAR, "cycle": CYCLE, "cycle_offset": CYCLE_OFFSET,
              "oscillate": OSCILLATE, "extend": EXTEND}


@dataclass(frozen=True, slots=True)
class Extrapolation:
    """One side's extrapolation: a mode and its parameters (see the module docstring)."""

    mode: str = "constant"
    slope: float | None = None
    count: int | None = None
    beyond: str = "constant"

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"unknown extrapolation mode {self.mode!r}; expected one of {', '.join(MODES)}")
        if self.beyond not in BEYOND_MODES:
            raise ValueError(f"unknown beyond mode {self.beyond!r}; expected constant or linear")
        if self.count is not None and (int(self.count) != self.count or self.count < 1):
            raise ValueError(f"count must be an integer >= 1, got {self.count!r}")
        if self.slope is not None and self.mode != "linear":
            raise ValueError("an explicit slope is only meaningful for linear extrapolation")

    @property
    def cyclic(self) -> bool:
        return self.mode in CYCLIC_MODES

    @property
    def base(self) -> str:
        """The non-cycling mode that holds where this side does not cycle (``beyond`` when cyclic)."""
        return self.beyond if self.cyclic else self.mode

    @property
    def forever_cyclic(self) -> bool:
        return self.cyclic and self.count is None

    @classmethod
    def of(cls, spec: str | Extrapolation) -> Extrapolation:
        return spec if isinstance(spec, Extrapolation) else cls(spec)

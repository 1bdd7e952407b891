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
stops applying). A curve with a single key that cycles is constant.

Seams. Where a cycle jumps (``cycle`` with unequal end values, a dual-valued end key), the value at
an exact repetition boundary depends on which repetition owns it, and the three big tools
disagree. ``seam`` (per side, cycling modes) says which:

* ``near`` (default, Blender): the repetition nearer the keyed range; the keys own both their ends.
* ``far`` (Maya, as AnimX evaluates infinity): the repetition farther from the keyed range; the
  keys still own both their ends.
* ``start`` (USD Ts): every repetition, the keyed range included, owns its start and not its end
  (half-open [start, end)). After the keys this gives the last key's own time to the first
  repetition (Ts's loopReset returns the first key's value there); before the keys it is ``near``.
  An ``oscillate`` repetition that runs backwards is right-continuous in time too: at the image
  of a jump inside it (a dual-valued key, a held segment's end) it takes the value just after
  that instant, which is the keyed curve's value just before the key (Ts's rule).

With ``k`` the repetition a time falls in (0 the keyed range, 1 the nearest repetition) and
``q = dist / P`` its distance past the keyed end in periods: ``near`` takes ``k = ceil(q)``,
``far`` ``k = floor(q) + 1`` (``k = 0`` at ``q = 0``; a ``q`` within ``FAR_SNAP`` of a whole
number counts as whole, since Maya and FBX count time in integer ticks and ufbx evaluates in them:
frame 47 of a 24 fps clip keyed on frames 1..24 is a boundary there, though 47/24 s is not one in
float64 seconds), and ``start`` ``far``'s rule after the keys (``k = 1`` at ``q = 0`` too, no
snapping: Ts hops in plain float64) and ``near``'s before them.

The evaluation itself (the time mapping) lives in :mod:`motioncurves.piecewise`, which applies it
to every channel of a packed table at once.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

__all__ = ["Extrapolation", "seams_agree", "seam_note", "repetition_index"]

MODES = ("constant", "linear", "cycle", "cycle_offset", "oscillate")
CYCLIC_MODES = ("cycle", "cycle_offset", "oscillate")
BEYOND_MODES = ("constant", "linear")
SEAMS = ("near", "far", "start")

# Engine codes (per channel, per side).
CONSTANT, LINEAR, CYCLE, CYCLE_OFFSET, OSCILLATE, EXTEND = 0, 1, 2, 3, 4, 5
MODE_CODES = {"constant": CONSTANT, "linear": LINEAR, "cycle": CYCLE, "cycle_offset": CYCLE_OFFSET,
              "oscillate": OSCILLATE, "extend": EXTEND}
SEAM_NEAR, SEAM_FAR, SEAM_START = 0, 1, 2
#: ``far`` takes a time within this fraction of a period (relative, for many periods) of a
#: repetition boundary as on it, as Maya's and FBX's integer time ticks do
FAR_SNAP = 1e-12
SEAM_CODES = {"near": SEAM_NEAR, "far": SEAM_FAR, "start": SEAM_START}


@dataclass(frozen=True, slots=True)
class Extrapolation:
    """One side's extrapolation: a mode and its parameters (see the module docstring)."""

    mode: str = "constant"
    slope: float | None = None
    count: int | None = None
    beyond: str = "constant"
    seam: str = "near"

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"unknown extrapolation mode {self.mode!r}; expected one of {', '.join(MODES)}")
        if self.beyond not in BEYOND_MODES:
            raise ValueError(f"unknown beyond mode {self.beyond!r}; expected constant or linear")
        if self.count is not None and (int(self.count) != self.count or self.count < 1):
            raise ValueError(f"count must be an integer >= 1, got {self.count!r}")
        if self.slope is not None and self.mode != "linear":
            raise ValueError("an explicit slope is only meaningful for linear extrapolation")
        if self.seam not in SEAMS:
            raise ValueError(f"unknown seam {self.seam!r}; expected one of {', '.join(SEAMS)}")
        if self.seam != "near" and not self.cyclic:
            raise ValueError(f"a seam only applies to cycling modes, not {self.mode!r}")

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


def seams_agree(side: str, a: str, b: str) -> bool:
    """Whether seam rules ``a`` and ``b`` give the same value at every boundary of one side
    (``pre`` or ``post``); before the keys ``near`` and ``start`` coincide."""
    return a == b or (side == "pre" and {a, b} == {"near", "start"})


def seam_note(channel: Any, seam: str, target: str) -> str | None:
    """A writer's note when ``target`` (whose repetitions follow ``seam``) would change the value at
    exact repetition boundaries of a cycling side of ``channel`` (a curve with ``pre``, ``post``,
    ``piecewise``, ``replace`` and ``__call__``); ``None`` when no value changes (the rules agree, or
    the cycle does not jump there)."""
    pre, post = channel.pre, channel.post
    sides = [side for side, e in (("pre", pre), ("post", post)) if e.cyclic and not seams_agree(side, e.seam, seam)]
    if not sides:
        return None
    t0, t1 = channel.piecewise.domain
    if not t1 > t0:
        return None
    j = np.arange(0, 4)
    times = np.concatenate([t0 - (j + 1) * (t1 - t0), t1 + j * (t1 - t0)])
    theirs = channel.replace(**{side: replace(getattr(channel, side), seam=seam) for side in sides})
    if np.array_equal(np.asarray(channel(times)), np.asarray(theirs(times)), equal_nan=True):
        return None
    have = ", ".join(f"{side} seam {(pre if side == 'pre' else post).seam!r}" for side in sides)
    return (f"{target} gives an exact repetition boundary to a different repetition (seam {seam!r}, not the "
            f"channel's {have}): where the cycle jumps, the value at those instants changes")


def repetition_index(dist: np.ndarray, period: np.ndarray | float, seam: np.ndarray | int,
                     post: bool) -> np.ndarray:
    """The repetition ``k`` (0: the keyed range, 1: the nearest repetition, ...) a time falls in.

    ``dist`` >= 0 is the distance past the keyed end (``t - t_last`` after the keys, ``t_first -
    t`` before them) and ``period`` > 0 the keyed range's length; ``seam`` is an engine seam code
    (see the module docstring for the rule each one follows at exact boundaries).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        q = dist / period
        # far (Maya, FBX) keeps time in integer ticks: a time a rounding error away from a boundary
        # is on it (47/24 s is a boundary of frames 1..24 at 24 fps, though not in float64)
        whole = np.round(q)
        q_far = np.where(np.abs(q - whole) <= FAR_SNAP * np.maximum(1.0, np.abs(q)), whole, q)
    near = np.ceil(q)
    far = np.where(seam == SEAM_FAR, np.floor(q_far), np.floor(q)) + 1.0
    use_far = (seam == SEAM_FAR) | ((seam == SEAM_START) & post)
    k = np.where(use_far, far, near)
    if post:  # the last key's own time: the keys' (near, far), repetition 1's (start)
        k = np.where((q == 0) & (seam != SEAM_START), 0.0, k)
    return np.maximum(k, 0.0)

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
from typing import Any, Protocol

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
    """One side's extrapolation: a mode and its parameters.

    Parameters
    ----------
    mode : {"constant", "linear", "cycle", "cycle_offset", "oscillate"}
        What the curve does beyond its end key on this side.
    slope : float, optional
        ``linear`` only: this slope (per time unit) instead of the end key's own (USD's sloped
        extrapolation).
    count : int, optional
        Cycling modes: repetitions on this side (``None``: forever).
    beyond : {"constant", "linear"}
        Cycling modes with a ``count``: the mode past the last repetition, from the original end
        key (the value jumps back, as where Blender's Cycles modifier stops applying).
    seam : {"near", "far", "start"}
        Cycling modes: which repetition owns an exact repetition boundary where the cycle jumps:
        ``near`` (Blender), ``far`` (Maya, FBX), ``start`` (USD Ts).

    Raises
    ------
    ValueError
        For an unknown mode, beyond or seam, a count that is not an integer >= 1, a slope on a
        mode other than ``linear``, or a seam other than ``near`` on a side that does not cycle.

    Notes
    -----
    With period :math:`P = t_n - t_0`, a time :math:`t > t_n` after the keys maps to
    :math:`t - kP` in repetition :math:`k`; ``cycle_offset`` adds :math:`k (v_n - v_0)`;
    ``oscillate`` maps odd repetitions backwards in time, :math:`t_0 + t_n - (t - kP)`. ``linear``
    without a slope follows Blender: flat after a ``constant`` key, the chord after a ``linear``
    one, the outward handle's slope otherwise. See the module docstring for the seam rules,
    which are where Blender, Maya and USD differ.

    References
    ----------
    .. [1] Blender manual, "F-Curve Modifiers: Cycles" and "Extrapolation",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/
    .. [2] OpenUSD, "Ts: Extrapolation and Looping",
       https://openusd.org/release/api/ts_page_front.html
    .. [3] Autodesk AnimX, ``animx.h`` (infinity types), https://github.com/Autodesk/animx

    Examples
    --------
    >>> import motioncurves as mc
    >>> e = mc.Extrapolation("cycle", count=2, beyond="linear")
    >>> e.cyclic, e.base, e.forever_cyclic
    (True, 'linear', False)
    >>> c = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle_offset")
    >>> float(c(25.0))
    2.5
    """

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
        """Whether this side repeats the keyed range (``cycle``, ``cycle_offset``, ``oscillate``)."""
        return self.mode in CYCLIC_MODES

    @property
    def base(self) -> str:
        """The non-cycling mode that holds where this side does not cycle (``beyond`` when cyclic)."""
        return self.beyond if self.cyclic else self.mode

    @property
    def forever_cyclic(self) -> bool:
        """Whether this side cycles without a count."""
        return self.cyclic and self.count is None

    @classmethod
    def of(cls, spec: str | Extrapolation) -> Extrapolation:
        """An extrapolation from a mode name, or the extrapolation itself."""
        return spec if isinstance(spec, Extrapolation) else cls(spec)


def seams_agree(side: str, a: str, b: str) -> bool:
    """Whether two seam rules give the same value at every repetition boundary of one side.

    Parameters
    ----------
    side : {"pre", "post"}
        The side of the keys.
    a, b : {"near", "far", "start"}
        The seam rules.

    Returns
    -------
    bool
        True when the rules are the same, or both ``near``/``start`` before the keys.

    Notes
    -----
    Before the keys USD's half-open repetitions ``[start, end)`` give a boundary to the
    repetition nearer the keys, which is Blender's ``near`` rule; after them they give it to the
    farther one, like ``far`` but without Maya's tick snapping.

    References
    ----------
    .. [1] Blender manual, "F-Curve Modifiers: Cycles" and "Extrapolation",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/
    .. [2] OpenUSD, "Ts: Extrapolation and Looping",
       https://openusd.org/release/api/ts_page_front.html
    .. [3] Autodesk AnimX, ``animx.h`` (infinity types), https://github.com/Autodesk/animx

    Examples
    --------
    >>> from motioncurves.extrapolation import seams_agree
    >>> seams_agree("pre", "near", "start"), seams_agree("post", "near", "start")
    (True, False)
    """
    return a == b or (side == "pre" and {a, b} == {"near", "start"})


class _Cycling(Protocol):
    """What :func:`seam_note` needs of a channel (a Curve or a BSplineCurve: this module sits under
    both and knows neither)."""

    @property
    def pre(self) -> Extrapolation: ...

    @property
    def post(self) -> Extrapolation: ...

    @property
    def piecewise(self) -> Any: ...

    def replace(self, **changes: Any) -> Any: ...

    def __call__(self, times: Any) -> Any: ...


def seam_note(channel: _Cycling, seam: str, target: str) -> str | None:
    """A writer's note when a target tool's seam rule changes a channel's value at its seams.

    Parameters
    ----------
    channel : Curve or BSplineCurve
        A channel with ``pre``, ``post``, ``piecewise``, ``replace`` and a call.
    seam : {"near", "far", "start"}
        The rule the target follows at exact repetition boundaries.
    target : str
        The target's name, for the note ("Maya", "USD").

    Returns
    -------
    str or None
        The note, or ``None`` when no value changes (the rules agree, or the cycle does not jump
        at its boundaries).

    Notes
    -----
    The values at the first four boundaries on each cycling side are compared under both rules
    (exactly, NaN equal to NaN); a jump-free cycle gives the same values under every rule.

    References
    ----------
    .. [1] Blender manual, "F-Curve Modifiers: Cycles" and "Extrapolation",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/
    .. [2] OpenUSD, "Ts: Extrapolation and Looping",
       https://openusd.org/release/api/ts_page_front.html
    .. [3] Autodesk AnimX, ``animx.h`` (infinity types), https://github.com/Autodesk/animx

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.extrapolation import seam_note
    >>> saw = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0)], post="cycle")
    >>> seam_note(saw, "far", "Maya") is not None
    True
    >>> smooth = mc.Curve([mc.Key(0, 0.0), mc.Key(5, 1.0), mc.Key(10, 0.0)], post="cycle")
    >>> seam_note(smooth, "far", "Maya") is None
    True
    """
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
    r"""The repetition ``k`` (0: the keyed range, 1: the nearest repetition, ...) a time falls in.

    Parameters
    ----------
    dist : numpy.ndarray
        The distance past the keyed end, >= 0 (``t - t_last`` after the keys, ``t_first - t``
        before them).
    period : numpy.ndarray or float
        The keyed range's length, > 0.
    seam : numpy.ndarray or int
        Engine seam codes (``SEAM_NEAR``, ``SEAM_FAR``, ``SEAM_START``).
    post : bool
        Whether the times are after the keys.

    Returns
    -------
    numpy.ndarray
        ``k`` as floats, the shape of ``dist`` broadcast with ``period`` and ``seam``.

    Notes
    -----
    With :math:`q = d / P`: ``near`` takes :math:`k = \lceil q \rceil`; ``far`` takes
    :math:`k = \lfloor q \rfloor + 1` (:math:`k = 0` at :math:`q = 0`), with :math:`q` within
    ``FAR_SNAP`` of a whole number counted as whole (Maya's and FBX's integer ticks); ``start``
    follows ``far`` after the keys (and gives the last key's own time to repetition 1) and
    ``near`` before them.

    References
    ----------
    .. [1] Blender manual, "F-Curve Modifiers: Cycles" and "Extrapolation",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/
    .. [2] OpenUSD, "Ts: Extrapolation and Looping",
       https://openusd.org/release/api/ts_page_front.html
    .. [3] Autodesk AnimX, ``animx.h`` (infinity types), https://github.com/Autodesk/animx

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.extrapolation import SEAM_FAR, SEAM_NEAR, repetition_index
    >>> d = np.array([0.0, 5.0, 10.0, 15.0])
    >>> repetition_index(d, 10.0, SEAM_NEAR, True), repetition_index(d, 10.0, SEAM_FAR, True)
    (array([0., 1., 1., 2.]), array([0., 1., 2., 2.]))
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
    return np.asarray(np.maximum(k, 0.0))

"""The museum: named canonical and pathological motion curves.

Tests, docs, plots and benchmarks draw their curves from here, so that every part of the project
is exercised on the same cusps, near-vertical handles, overshoots, tiny spacings and huge times.
Each exhibit is a function returning a fresh :class:`~motioncurves.curve.Curve` (or, for the
B-spline exhibit, a :class:`~motioncurves.bspline.BSplineCurve`); :func:`exhibits`
lists them and :func:`clip` gathers them into one clip.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .bspline import BSplineCurve
from .clip import Clip
from .curve import Curve
from .extrapolation import Extrapolation
from .keys import Key

__all__ = [
    "exhibit", "exhibits", "get", "clip", "ease_in_out", "bouncing_ball", "auto_clamped_wave", "steps",
    "walk_cycle", "natural_spline", "elastic_settle", "cusp", "near_vertical_handles", "overshoot",
    "overreaching_handles", "tiny_spacing", "huge_times", "dual_valued_jump", "sawtooth_cycle",
    "quintic_bspline",
]

Exhibit = Callable[[], "Curve | BSplineCurve"]
_EXHIBITS: dict[str, Exhibit] = {}


def exhibit(func: Exhibit) -> Exhibit:
    _EXHIBITS[func.__name__] = func
    return func


def exhibits() -> dict[str, Exhibit]:
    """Every exhibit by name."""
    return dict(_EXHIBITS)


def get(name: str) -> Curve | BSplineCurve:
    try:
        return _EXHIBITS[name]()
    except KeyError:
        raise KeyError(f"no exhibit {name!r}; the museum holds {', '.join(_EXHIBITS)}") from None


def clip(fps: float = 24.0) -> Clip:
    """All exhibits as the channels of one clip (``museum.NAME``)."""
    return Clip({f"museum.{name}": f() for name, f in _EXHIBITS.items()}, fps=fps)


def _free(t: float, v: float, hin: tuple[float, float], hout: tuple[float, float], interp: str = "bezier") -> Key:
    return Key(t, v, interp, ("free", "free"), hin, hout)


# -- canonical ------------------------------------------------------------------------------------


@exhibit
def ease_in_out() -> Curve:
    """Two keys with flat handles a third of the way: the classic slow-in/slow-out (smoothstep)."""
    return Curve([Key(0, 0.0, tangent="flat"), Key(24, 1.0, tangent="flat")])


@exhibit
def bouncing_ball() -> Curve:
    """Parabolic arcs with vector handles at the contacts: C0 collisions between smooth flights."""
    keys = []
    t, h = 0.0, 2.0
    for _ in range(4):
        keys.append(Key(t, 0.0, tangent="vector"))
        dur = 8.0 * np.sqrt(h)
        keys.append(Key(t + dur / 2, h, tangent="flat"))
        t, h = t + dur, h * 0.5
    keys.append(Key(t, 0.0, tangent="vector"))
    return Curve(keys)


@exhibit
def auto_clamped_wave() -> Curve:
    """Blender's default tangents through alternating keys."""
    vals = [0.0, 1.0, -0.5, 2.0, 1.8, 0.0, 0.5]
    return Curve([Key(6 * i, v) for i, v in enumerate(vals)])


@exhibit
def steps() -> Curve:
    """A stepped (constant) channel with a step_next key: C-1 jumps."""
    return Curve([Key(0, 0.0, "constant"), Key(6, 1.0, "constant"), Key(12, 0.25, "step_next"),
                  Key(18, 0.75, "constant"), Key(24, 0.0, "constant")])


@exhibit
def walk_cycle() -> Curve:
    """A periodic bob under cycle extrapolation with cycle-aware automatic handles."""
    return Curve([Key(0, 0.0), Key(8, 1.0), Key(16, 0.0), Key(24, 1.0), Key(32, 0.0)], pre="cycle", post="cycle")


@exhibit
def natural_spline() -> Curve:
    """A C2 natural cubic through uneven keys."""
    t = [0, 3, 4, 9, 15, 16]
    v = [0.0, 2.0, 1.5, -1.0, 0.5, 0.0]
    return Curve([Key(a, b, tangent="natural") for a, b in zip(t, v, strict=True)])


@exhibit
def elastic_settle() -> Curve:
    """An elastic ease-out from 0 to 1: overshooting wobble, the easing segment kind."""
    return Curve([Key(0, 0.0, "elastic", easing="out"), Key(30, 1.0)])


# -- pathological ---------------------------------------------------------------------------------


@exhibit
def cusp() -> Curve:
    """Broken handles meeting at a sharp point (a C0 cusp)."""
    return Curve([_free(0, 0.0, (-2, 0), (2, 3)), _free(6, 3.0, (-2, -0.5), (2, -0.5)),
                  _free(12, 0.0, (-2, 3), (2, 0))])


@exhibit
def near_vertical_handles() -> Curve:
    """Handles with almost no time extent: the x(u) = t solve is steepest here."""
    return Curve([_free(0, 0.0, (-1, 0), (1e-6, 2.0)), _free(4, 3.0, (-1e-6, 2.0), (1, 0))])


@exhibit
def overshoot() -> Curve:
    """Long free handles that leave the keys' value range (an overshoot the report flags)."""
    return Curve([_free(0, 0.0, (-3, 0), (3, 4.0)), _free(10, 1.0, (-3, 2.0), (3, -2.0)),
                  _free(20, 0.0, (-3, 0), (3, 0))])


@exhibit
def overreaching_handles() -> Curve:
    """Handles longer than their segment: anti-regression shortens them."""
    return Curve([_free(0, 0.0, (-1, 0), (15, 6.0)), _free(10, 1.0, (-12, 0.0), (1, 0))])


@exhibit
def tiny_spacing() -> Curve:
    """Keys 1e-4 frames apart in the middle of a slow move."""
    return Curve([Key(0, 0.0), Key(10, 1.0, "linear"), Key(10.0001, 1.5), Key(20, 0.0)])


@exhibit
def huge_times() -> Curve:
    """Keys near frame 1e7 with a linear ramp and cycling beyond."""
    return Curve([Key(1e7, 0.0, "linear"), Key(1e7 + 48, 2.0, "linear")], pre="cycle_offset",
                 post=Extrapolation("cycle", count=3, beyond="linear"))


@exhibit
def dual_valued_jump() -> Curve:
    """A dual-valued key (USD's pre-value): a value jump inside a smooth-looking curve."""
    return Curve([Key(0, 0.0, tangent="flat"), Key(10, 1.0, tangent="flat", v_in=2.0), Key(20, 0.0, tangent="flat")])


@exhibit
def sawtooth_cycle() -> Curve:
    """A ramp repeated by ``cycle``: it jumps at every repetition boundary, where Blender, Maya and
    USD disagree on the value (here Maya's rule, ``seam: "far"``: the later repetition after the
    keys, the earlier one before them; the keys keep their own ends)."""
    side = Extrapolation("cycle", seam="far")
    return Curve([Key(0, 0.0, "linear"), Key(24, 1.0, "linear")], pre=side, post=side)


@exhibit
def quintic_bspline() -> BSplineCurve:
    """A clamped quintic B-spline (C4 at its interior knots, uneven knot spacing): polynomial
    segments of degree 5, which formats with cubic segments only must fit."""
    knots = (0.0,) * 6 + (4.0, 7.0, 15.0) + (24.0,) * 6
    return BSplineCurve(5, knots, (0.0, 0.4, 2.0, -1.0, 1.5, 0.2, 1.0, 0.5, 0.0))

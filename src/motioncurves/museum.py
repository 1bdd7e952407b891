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
    r"""Register a function as a museum exhibit, under its name (a decorator).

    Parameters
    ----------
    func : callable
        A function of no arguments returning a fresh curve.

    Returns
    -------
    callable
        ``func`` itself.

    Notes
    -----
    Every registered exhibit feeds the tests (each is evaluated under every interpolation path), the
    plots, the docs' museum page and the benchmarks; add one for every pathology found.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import museum
    >>> "cusp" in museum.exhibits()
    True
    """
    _EXHIBITS[func.__name__] = func
    return func


def exhibits() -> dict[str, Exhibit]:
    r"""Every exhibit by name.

    Returns
    -------
    dict of str to callable
        Name to the function that builds the exhibit, in the order they were registered.

    Notes
    -----
    A new dict each call; the museum's own registry is not exposed.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import museum
    >>> list(museum.exhibits())[:3]
    ['ease_in_out', 'bouncing_ball', 'auto_clamped_wave']
    """
    return dict(_EXHIBITS)


def get(name: str) -> Curve | BSplineCurve:
    r"""One exhibit by name, freshly built.

    Parameters
    ----------
    name : str
        The exhibit's name (:func:`exhibits`).

    Returns
    -------
    Curve or BSplineCurve
        The exhibit.

    Raises
    ------
    KeyError
        For a name the museum does not hold (the message lists them).

    Notes
    -----
    The same as calling the exhibit's function.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import museum
    >>> museum.get("cusp")
    Curve(3 keys, t=[0, 12], pre=constant, post=constant)
    """
    try:
        return _EXHIBITS[name]()
    except KeyError:
        raise KeyError(f"no exhibit {name!r}; the museum holds {', '.join(_EXHIBITS)}") from None


def clip(fps: float = 24.0) -> Clip:
    r"""Every exhibit as a channel of one clip, ``museum.NAME``.

    Parameters
    ----------
    fps : float, default 24.0
        The clip's frame rate.

    Returns
    -------
    Clip
        One channel per exhibit.

    Notes
    -----
    What ``motioncurves demo`` and the gallery plot: every pathology in one file.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import museum
    >>> len(museum.clip().names)
    16
    """
    return Clip({f"museum.{name}": f() for name, f in _EXHIBITS.items()}, fps=fps)


def _free(t: float, v: float, hin: tuple[float, float], hout: tuple[float, float], interp: str = "bezier") -> Key:
    return Key(t, v, interp, ("free", "free"), hin, hout)


# -- canonical ------------------------------------------------------------------------------------


@exhibit
def ease_in_out() -> Curve:
    r"""Two keys with flat handles a third of the way: the classic slow-in/slow-out (smoothstep).

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    With flat handles of a third of the interval the segment is the Hermite cubic with zero end
    slopes, :math:`3s^2 - 2s^3` (smoothstep): :math:`C^1` with the holds before and after.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> c = museum.ease_in_out()
    >>> c(12.0), c(6.0)
    (0.5, 0.15625)
    """
    return Curve([Key(0, 0.0, tangent="flat"), Key(24, 1.0, tangent="flat")])


@exhibit
def bouncing_ball() -> Curve:
    r"""Parabolic arcs with vector handles at the contacts: :math:`C^0` collisions between smooth flights.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    Each flight is a pair of segments from a contact (``vector`` handles) to a flat apex; its
    duration :math:`8\sqrt{h}` frames for height :math:`h` follows free fall, and each bounce halves the
    height. The velocity reverses at every contact (a :math:`C^0` knot, as a real bounce).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> [k.name for k in analysis.continuity(museum.bouncing_ball())][:2]
    ['C2', 'C0']
    """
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
    r"""Blender's default tangents (``auto_clamped``) through alternating keys.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    Extrema are flattened, other keys smooth: :math:`C^1` at every key, no overshoot.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> {k.name for k in analysis.continuity(museum.auto_clamped_wave())}
    {'C1'}
    """
    vals = [0.0, 1.0, -0.5, 2.0, 1.8, 0.0, 0.5]
    return Curve([Key(6 * i, v) for i, v in enumerate(vals)])


@exhibit
def steps() -> Curve:
    r"""A stepped (``constant``) channel with a ``step_next`` key: :math:`C^{-1}` jumps.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    ``constant`` holds a key's value to the next key; ``step_next`` holds the next key's value but
    passes through its own key at its instant (Maya's step-next).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> [k.name for k in analysis.continuity(museum.steps())]
    ['C-1 (jump)', 'C-1 (jump)', 'C2']
    """
    return Curve([Key(0, 0.0, "constant"), Key(6, 1.0, "constant"), Key(12, 0.25, "step_next"),
                  Key(18, 0.75, "constant"), Key(24, 0.0, "constant")])


@exhibit
def walk_cycle() -> Curve:
    r"""A periodic bob under ``cycle`` extrapolation with cycle-aware automatic handles.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    Both sides cycle forever and the end keys are automatic, so their handles see the wrapped
    neighbours (:func:`motioncurves.tangents.blender.is_cycle_aware`): the seam is as smooth as any
    key.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves import analysis, museum
    >>> c = museum.walk_cycle()
    >>> c(np.array([8.0, 40.0]))  # one period later, the same
    array([1., 1.])
    """
    return Curve([Key(0, 0.0), Key(8, 1.0), Key(16, 0.0), Key(24, 1.0), Key(32, 0.0)], pre="cycle", post="cycle")


@exhibit
def natural_spline() -> Curve:
    r"""A :math:`C^2` natural cubic spline through unevenly spaced keys.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    ``natural`` tangents: the slopes of the interpolating cubic spline with zero second derivative
    at both ends (:func:`motioncurves.tangents.classic.natural_slopes`).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> {k.name for k in analysis.continuity(museum.natural_spline())}
    {'C2'}
    """
    t = [0, 3, 4, 9, 15, 16]
    v = [0.0, 2.0, 1.5, -1.0, 0.5, 0.0]
    return Curve([Key(a, b, tangent="natural") for a, b in zip(t, v, strict=True)])


@exhibit
def elastic_settle() -> Curve:
    r"""An elastic ease-out from 0 to 1: the overshooting wobble of the easing segment kind.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    Blender's elastic ``out`` with its default amplitude and period (:mod:`motioncurves.easing`); it
    leaves :math:`[0, 1]` and settles exactly on 1 at the end.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves import analysis, museum
    >>> museum.elastic_settle()(np.array([5.0, 30.0]))
    array([0.95202445, 1.        ])
    """
    return Curve([Key(0, 0.0, "elastic", easing="out"), Key(30, 1.0)])


# -- pathological ---------------------------------------------------------------------------------


@exhibit
def cusp() -> Curve:
    r"""Broken handles meeting at a sharp point (a :math:`C^0` cusp).

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    ``free`` handles of different slopes at the middle key: the velocity jumps there.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> [k.name for k in analysis.continuity(museum.cusp())]
    ['C0']
    """
    return Curve([_free(0, 0.0, (-2, 0), (2, 3)), _free(6, 3.0, (-2, -0.5), (2, -0.5)),
                  _free(12, 0.0, (-2, 3), (2, 0))])


@exhibit
def near_vertical_handles() -> Curve:
    r"""Handles with almost no time extent: the :math:`x(u) = t` solve is steepest here.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    Handles :math:`10^{-6}` frames wide make :math:`x'(u)` nearly 0 at the ends, where Newton's
    method alone would diverge; the safeguarded solve (:func:`motioncurves.piecewise.solve_bezier_x`)
    brackets it.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> analysis.extrema(museum.near_vertical_handles())[0].kind
    'max'
    """
    return Curve([_free(0, 0.0, (-1, 0), (1e-6, 2.0)), _free(4, 3.0, (-1e-6, 2.0), (1, 0))])


@exhibit
def overshoot() -> Curve:
    r"""Long free handles that leave the keys' value range (an overshoot the report flags).

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    The out handle rises 4 over 3 frames towards a key only 1 higher: the segment swings past it.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> analysis.overshoots(museum.overshoot().piecewise)[0].amount
    1.75
    """
    return Curve([_free(0, 0.0, (-3, 0), (3, 4.0)), _free(10, 1.0, (-3, 2.0), (3, -2.0)),
                  _free(20, 0.0, (-3, 0), (3, 0))])


@exhibit
def overreaching_handles() -> Curve:
    r"""Handles longer than their segment: anti-regression shortens them.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    An out handle 15 frames long and an in handle 12 long on a 10-frame segment would make time run
    backwards; the channel's ``contain`` rule (:func:`motioncurves.curve.anti_regression`) scales each
    back to the segment; the keys keep the handles as given.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> museum.overreaching_handles().keys[0].out_handle
    (15.0, 6.0)
    """
    return Curve([_free(0, 0.0, (-1, 0), (15, 6.0)), _free(10, 1.0, (-12, 0.0), (1, 0))])


@exhibit
def tiny_spacing() -> Curve:
    r"""Keys :math:`10^{-4}` frames apart in the middle of a slow move.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    A near-zero interval stresses the handle solvers and every :math:`1/h` in the maths.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> c = museum.tiny_spacing()
    >>> round(c.keys[2].t - c.keys[1].t, 9)
    0.0001
    """
    return Curve([Key(0, 0.0), Key(10, 1.0, "linear"), Key(10.0001, 1.5), Key(20, 0.0)])


@exhibit
def huge_times() -> Curve:
    r"""Keys near frame :math:`10^7` with a linear ramp and cycling beyond.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    At :math:`10^7` a float32 time step is a whole frame: what float32 formats (glTF, Blender) lose
    there shows in their reports; motioncurves evaluates in float64. The ``cycle`` side has a
    count, then continues linearly.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> museum.huge_times()(1e7 + 24)
    1.0
    """
    return Curve([Key(1e7, 0.0, "linear"), Key(1e7 + 48, 2.0, "linear")], pre="cycle_offset",
                 post=Extrapolation("cycle", count=3, beyond="linear"))


@exhibit
def dual_valued_jump() -> Curve:
    r"""A dual-valued key (USD's pre-value): a value jump inside a smooth-looking curve.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    The curve arrives at the middle key at ``v_in = 2`` and leaves from ``v = 1``: right-continuous,
    :math:`C^{-1}` there.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves import analysis, museum
    >>> museum.dual_valued_jump()(np.array([9.999999, 10.0]))
    array([2., 1.])
    """
    return Curve([Key(0, 0.0, tangent="flat"), Key(10, 1.0, tangent="flat", v_in=2.0), Key(20, 0.0, tangent="flat")])


@exhibit
def sawtooth_cycle() -> Curve:
    r"""A ramp repeated by ``cycle``: it jumps at every repetition boundary.

    Returns
    -------
    Curve
        A fresh curve (exhibits are functions, so no caller can change another's).

    Notes
    -----
    At a boundary Blender, Maya and USD disagree on the value; this exhibit uses Maya's rule
    (``seam: "far"``: the later repetition after the keys, the earlier one before them; the keys
    keep their own ends).

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves import analysis, museum
    >>> museum.sawtooth_cycle()(np.array([24.0, 48.0]))
    array([1., 0.])
    """
    side = Extrapolation("cycle", seam="far")
    return Curve([Key(0, 0.0, "linear"), Key(24, 1.0, "linear")], pre=side, post=side)


@exhibit
def quintic_bspline() -> BSplineCurve:
    r"""A clamped quintic B-spline with uneven knots, :math:`C^4` at its interior knots.

    Returns
    -------
    BSplineCurve
        A fresh B-spline.

    Notes
    -----
    Polynomial segments of degree 5, which formats with cubic segments only (glTF, USD, Maya,
    Blender) must fit; the writers' reports measure the fit.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] motioncurves documentation, "The museum" (``docs/museum.md``).

    Examples
    --------
    >>> from motioncurves import analysis, museum
    >>> b = museum.quintic_bspline()
    >>> b.degree, [k.name for k in analysis.continuity(b, max_order=5)]
    (5, ['C4', 'C4', 'C4'])
    """
    knots = (0.0,) * 6 + (4.0, 7.0, 15.0) + (24.0,) * 6
    return BSplineCurve(5, knots, (0.0, 0.4, 2.0, -1.0, 1.5, 0.2, 1.0, 0.5, 0.0))

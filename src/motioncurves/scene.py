"""What a clip's curves drive: objects, their transforms and properties, from channel names.

The seed's picture is I(t) = R(M(P(t))): the channels P(t) drive a scene M. This module is M's
description, shared by every front end that shows a clip moving (the editor's 3-D preview, the
notebook widget, the Blender add-on): :func:`describe` maps a clip's channel names onto objects
(pure: no file, screen or GUI), :func:`pose` evaluates every object's local transform and
properties with :meth:`Clip.sample <motioncurves.clip.Clip.sample>`, and :func:`world` composes
the hierarchy. The browser only draws what :func:`describe` says with the channel values it has.

Three sources, tried in order:

``gltf``
    A clip read by :func:`~motioncurves.io.gltf.read_gltf` (``meta["gltf"]``) or shown with a glTF
    scene (``motioncurves edit clip.json --scene model.glb``): channels ``NODE.translation.x|y|z``,
    ``NODE.rotation`` (a quaternion channel), ``NODE.scale.x|y|z`` and ``NODE.weights.K`` (morph
    target K) drive the scene's nodes; the node tree and rest transforms are the file's
    (``meta["gltf"]["skeleton"]``, or the scene file's own, :func:`gltf_nodes`). With the file,
    the scene itself is drawn (meshes, skins, morph targets); without it the nodes as joints.
``bvh``
    A clip read by :func:`~motioncurves.io.bvh.read_bvh` (``meta["bvh"]["joints"]``): each joint's
    local translation is its ``OFFSET`` plus its position channels, its rotation the product of
    its rotation channels in the order the file lists them (``Zrotation Xrotation Yrotation``:
    ``R = Rz Rx Ry``, :func:`~motioncurves.quaternion.euler_to_quaternion`), in the file's units.
``channels``
    Any other clip, by the naming convention below (``OBJECT.PROPERTY``; the object is the name
    before the last dot, or before ``.rotation``/``.translation``/... for dotted properties):

    ==================================================  ==============================================
    property                                            drives
    ==================================================  ==============================================
    ``tx ty tz``, ``translateX``..., ``location.x``...  translation (metres when the channel's
    ``translation.x``..., ``position.x``...             ``unit`` is a length, else as written)
    ``rx ry rz``, ``rotateX``..., ``rotation_euler.x``  Euler rotation; degrees unless the unit is
                                                        ``radian``; composed in the channel's
                                                        ``rotation_order`` (default ``XYZ``)
    ``rotation`` (a quaternion channel)                 rotation
    ``sx sy sz``, ``scaleX``..., ``scale.x``...         scale
    FBX's ``Lcl Translation.x``, ``Lcl Rotation.x``...  as ``translateX``, ``rotateX``...
    and ``Lcl Scaling.x``...
    ``intensity``, ``r g b`` (``color.r``...)           a light (colour and strength)
    ``focal_length`` (mm; ``sensor_width`` 36 mm)       a camera looking down -Z (Y up)
    anything else                                       a labelled gauge
    ==================================================  ==============================================

    An object's shape comes from its name and properties (``ball``/``sphere``: a sphere resting
    on its origin, ``prop``/``propeller``/``fan``/``rotor``: blades turning about Z, a light, a
    camera, else a box) and can be set, with a parent, a rest transform, the shape's size and
    offset from the origin, and static objects (names without channels), in ``meta["scene"]``::

        "scene": {"objects": {"hips": {"parent": "root", "shape": "box", "translation": [0, 0, 0],
                                        "rotation": [0, 0, 0, 1], "scale": [1, 1, 1],
                                        "size": [0.3, 0.15, 0.2], "shape_offset": [0, 0, 0],
                                        "color": "#8aa4c8"}}}

    Shapes: ``sphere``, ``box``, ``propeller``, ``camera``, ``light``, ``figure`` (a static
    stand-in person), ``empty`` (axes only), ``joint``/``node`` (skeletons).

Every driven property is ``offset + scale * channel(t)`` (:class:`Driver`); a property without a
driver keeps its rest value. Transforms compose as glTF and three.js do: local ``M = T R S``,
world ``W = W_parent M``. Nothing is dropped silently: channels no object uses become gauges and
:attr:`Scene.notes` says why.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.typing import ArrayLike

from .clip import Clip
from .curve import DEFAULT_ROTATION_ORDER, Curve
from .quaternion import COMPONENTS, QuaternionCurve, euler_to_quaternion

__all__ = ["Driver", "Rotation", "SceneObject", "Gauge", "Scene", "Pose", "SHAPES", "describe", "pose",
           "world", "local_matrices", "translation_targets", "gltf_nodes"]

#: Shapes the front ends know how to draw.
SHAPES = ("sphere", "box", "propeller", "camera", "light", "joint", "node", "figure", "empty")
#: Metres per length unit (the translation drivers of ``channels`` scenes convert to metres).
METRES = {"m": 1.0, "meter": 1.0, "metre": 1.0, "meters": 1.0, "metres": 1.0,
          "cm": 0.01, "centimeter": 0.01, "centimetre": 0.01, "centimeters": 0.01, "centimetres": 0.01,
          "mm": 0.001, "millimeter": 0.001, "millimetre": 0.001, "millimeters": 0.001, "millimetres": 0.001,
          "km": 1000.0, "in": 0.0254, "inch": 0.0254, "inches": 0.0254, "ft": 0.3048, "foot": 0.3048,
          "feet": 0.3048}
RADIANS = {"degree": math.pi / 180, "degrees": math.pi / 180, "deg": math.pi / 180,
           "radian": 1.0, "radians": 1.0, "rad": 1.0}
#: Millimetres of sensor width assumed for ``focal_length`` (Blender's default, a full-frame sensor).
SENSOR_WIDTH = 36.0
#: The colour of a sphere named as a ball (other shapes: the front end's neutral grey).
BALL_COLOR = "#f0a04b"
DEFAULT_FOCAL = 50.0
_AXES = "xyz"

# property spellings of the ``channels`` convention: suffix -> (what, axis)
_PROPS: dict[str, tuple[str, int]] = {}
for _k, _ax in enumerate(_AXES):
    _A = _ax.upper()
    for _p in (f"t{_ax}", f"translate{_A}", f"location.{_ax}", f"translation.{_ax}", f"position.{_ax}",
               f"{_A}position", f"Lcl Translation.{_ax}"):
        _PROPS[_p] = ("translate", _k)
    for _p in (f"r{_ax}", f"rotate{_A}", f"rotation_euler.{_ax}", f"{_A}rotation", f"Lcl Rotation.{_ax}"):
        _PROPS[_p] = ("rotate", _k)
    for _p in (f"s{_ax}", f"scale{_A}", f"scale.{_ax}", f"Lcl Scaling.{_ax}"):
        _PROPS[_p] = ("scale", _k)
for _k, _c in enumerate("rgb"):
    _PROPS[_c] = ("color", _k)
    _PROPS[f"color.{_c}"] = ("color", _k)
_PROPS["intensity"] = ("intensity", 0)
_PROPS["focal_length"] = ("focal_length", 0)

_GLTF = re.compile(r"^(?P<node>.+)\.(?:(?P<path>translation|scale)\.(?P<axis>[xyz])|weights\.(?P<k>\d+))$")
_SHAPE_HINTS = (("sphere", ("ball", "sphere")), ("propeller", ("propeller", "prop", "fan", "rotor", "blade")))


# -------------------------------------------------------------------------------------------------
# the description
# -------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Driver:
    r"""A property driven by one scalar channel: ``offset + scale * channel(t)``.

    Parameters
    ----------
    channel : str
        The sampled channel name.
    scale : float, default 1.0
        Multiplies the channel (a unit conversion: degrees to radians, centimetres to metres).
    offset : float, default 0.0
        Added after scaling.

    Notes
    -----
    Every driven property of the scene is affine in one channel, so the browser can apply it to
    the sampled values itself.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> s.objects[0].translate[1]
    Driver(channel='ball.ty', scale=1.0, offset=0.0)
    """

    channel: str
    scale: float = 1.0
    offset: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {"channel": self.channel, "scale": self.scale, "offset": self.offset}


@dataclass(frozen=True)
class Rotation:
    r"""A driven rotation: Euler angles (one driver per axis) or a quaternion channel.

    Parameters
    ----------
    kind : {"euler", "quaternion"}
        Which.
    axes : str, default ""
        The Euler axes in composition order, ``R = R_axes[0] R_axes[1] ...``.
    drivers : tuple of Driver or None, default ()
        One per letter of ``axes``, in radians; ``None`` is a zero angle.
    channels : tuple of str, default ()
        A quaternion's x, y, z, w component channels (normalised when posed).

    Notes
    -----
    Euler drivers compose with :func:`~motioncurves.quaternion.euler_to_quaternion`; a rotation
    channel in degrees gets the scale :math:`\pi/180`.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> s.objects[0].rotate.kind, s.objects[0].rotate.axes, round(s.objects[0].rotate.drivers[2].scale, 6)
    ('euler', 'XYZ', 0.017453)
    """

    kind: str
    axes: str = ""
    drivers: tuple[Driver | None, ...] = ()
    channels: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        if self.kind == "quaternion":
            return {"kind": "quaternion", "channels": list(self.channels)}
        return {"kind": "euler", "axes": self.axes, "drivers": [_dd(d) for d in self.drivers]}


@dataclass(frozen=True)
class SceneObject:
    r"""One object of the scene: its place in the hierarchy, rest transform, shape and drivers.

    Parameters
    ----------
    name : str
        The object's name.
    shape : str
        ``sphere``, ``box``, ``propeller``, ``camera``, ``light``, ``figure``, ``empty``, ``joint`` or
        ``node``.
    parent : str, optional
        The parent object's name.
    translation, rotation, scale : tuple of float
        The rest transform (rotation a quaternion x, y, z, w); a driven component replaces its rest
        value.
    matrix : tuple of float, optional
        A glTF rest matrix (column-major), for undriven nodes.
    translate, resize : tuple of Driver or None
        Drivers of the three translation and scale components.
    rotate : Rotation, optional
        The driven rotation (replaces the rest rotation).
    intensity : Driver, optional
        A light's intensity.
    color : tuple of Driver or None
        A light's colour components.
    rest_color : tuple of float, default (1.0, 1.0, 1.0)
        A light's colour where undriven.
    focal_length : Driver, optional
        A camera's focal length, mm.
    sensor_width : float
        A camera's sensor width, mm (36).
    weights : tuple of Driver or None, default ()
        Morph target weights.
    node : int, optional
        The glTF node index (``gltf`` scenes).
    size : tuple of float, optional
        The drawn shape's size.
    shape_offset : tuple of float, default (0.0, 0.0, 0.0)
        The shape's offset from the origin.
    display_color : str, optional
        The shape's colour (CSS).
    channels : tuple of str, default ()
        The clip's scalar channels this object uses (selecting the object selects them).

    Notes
    -----
    The local transform is :math:`M = T R S`, as glTF and three.js compose it.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> ball = s.objects[0]
    >>> ball.name, ball.shape, ball.channels
    ('ball', 'sphere', ('ball.ty', 'ball.rz'))
    """

    name: str
    shape: str
    parent: str | None = None
    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    matrix: tuple[float, ...] | None = None  # a glTF rest matrix (column-major), for undriven nodes
    translate: tuple[Driver | None, Driver | None, Driver | None] = (None, None, None)
    rotate: Rotation | None = None
    resize: tuple[Driver | None, Driver | None, Driver | None] = (None, None, None)
    intensity: Driver | None = None
    color: tuple[Driver | None, Driver | None, Driver | None] = (None, None, None)
    rest_color: tuple[float, float, float] = (1.0, 1.0, 1.0)
    focal_length: Driver | None = None
    sensor_width: float = SENSOR_WIDTH
    weights: tuple[Driver | None, ...] = ()
    node: int | None = None
    size: tuple[float, float, float] | None = None
    shape_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    display_color: str | None = None
    channels: tuple[str, ...] = ()

    @property
    def is_light(self) -> bool:
        return self.shape == "light"

    @property
    def is_camera(self) -> bool:
        return self.shape == "camera"

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "name": self.name, "shape": self.shape, "parent": self.parent, "node": self.node,
            "t": list(self.translation), "r": list(self.rotation), "s": list(self.scale),
            "matrix": None if self.matrix is None else list(self.matrix),
            "translate": [_dd(x) for x in self.translate],
            "rotate": None if self.rotate is None else self.rotate.to_dict(),
            "resize": [_dd(x) for x in self.resize], "channels": list(self.channels),
            "size": None if self.size is None else list(self.size), "shape_offset": list(self.shape_offset),
            "color": self.display_color,
        }
        if self.is_light:
            d["light"] = {"intensity": _dd(self.intensity), "color": [_dd(x) for x in self.color],
                          "rest_color": list(self.rest_color)}
        if self.is_camera:
            d["camera"] = {"focal_length": _dd(self.focal_length), "sensor_width": self.sensor_width,
                           "rest_focal_length": DEFAULT_FOCAL}
        if self.weights:
            d["weights"] = [_dd(x) for x in self.weights]
        return d


@dataclass(frozen=True)
class Gauge:
    r"""A channel no object uses, shown as a labelled value.

    Parameters
    ----------
    channel : str
        The sampled channel name.
    label : str
        The label shown.
    unit : str, optional
        The channel's unit.

    Notes
    -----
    Nothing is dropped silently: a channel that drives nothing in the scene is still shown.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> s.gauges
    (Gauge(channel='speed', label='speed', unit=None),)
    """

    channel: str
    label: str
    unit: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"channel": self.channel, "label": self.label, "unit": self.unit}


@dataclass(frozen=True)
class Scene:
    r"""What a clip drives: objects in parent-before-child order, gauges, and notes.

    Parameters
    ----------
    source : {"gltf", "bvh", "channels"}
        Where the description came from.
    objects : tuple of SceneObject
        Parents before children.
    gauges : tuple of Gauge, default ()
        Channels no object uses.
    file : str, optional
        The glTF scene file the front end draws, if any.
    unit : str, optional
        The length unit of positions (``"m"``, a BVH file's unit, ``None`` when unknown).
    size : float, default 1.0
        The extent of the motion: the diagonal of the box every object's origin stays in over the
        clip's frames (at least the longest rest offset; 1 when nothing moves).
    notes : tuple of str, default ()
        Why channels became gauges, what could not be read.
    by_name : mapping of str to int
        Object name to its index in ``objects``.

    Notes
    -----
    ``size`` sets the view's scale and the tolerances of the 3-D preview; see the module docstring
    for the rules that map channel names onto objects.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> s.source, [o.name for o in s.objects], s.size
    ('channels', ['ball'], 1.0)
    """

    source: str
    objects: tuple[SceneObject, ...]
    gauges: tuple[Gauge, ...] = ()
    file: str | None = None
    unit: str | None = "m"
    size: float = 1.0
    notes: tuple[str, ...] = ()
    by_name: Mapping[str, int] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "by_name", {o.name: i for i, o in enumerate(self.objects)})

    def object(self, name: str) -> SceneObject:
        try:
            return self.objects[self.by_name[name]]
        except KeyError:
            raise KeyError(f"the scene has no object {name!r}") from None

    @property
    def empty(self) -> bool:
        """Nothing to show: no object is driven or drawn, and no gauge."""
        return not self.objects and not self.gauges

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON (what the editor sends to the page)."""
        return {"source": self.source, "file": self.file, "unit": self.unit, "size": self.size,
                "objects": [o.to_dict() for o in self.objects], "gauges": [g.to_dict() for g in self.gauges],
                "notes": list(self.notes)}


def _dd(d: Driver | None) -> dict[str, Any] | None:
    return None if d is None else d.to_dict()


# -------------------------------------------------------------------------------------------------
# describe
# -------------------------------------------------------------------------------------------------


def describe(clip: Clip, *, nodes: Mapping[str, Any] | None = None, file: str | None = None,
             measure: bool = True) -> Scene:
    r"""The scene ``clip`` drives (see the module docstring for the rules).

    Parameters
    ----------
    clip
        The clip.
    nodes
        A glTF node tree (``{"nodes": [{"name", "translation", "rotation", "scale", "matrix",
        "children"}], "roots": [...]}``, as :func:`gltf_nodes` reads from a file and
        ``meta["gltf"]["skeleton"]`` holds) to use instead of the clip's own; given with a scene
        file, it is that file's.
    file
        The name of the glTF scene file the front end draws (``Scene.file``), or ``None``.
    measure
        Measure :attr:`Scene.size` (samples every frame; else 1).

    Returns
    -------
    Scene
        The objects, gauges and notes.

    Notes
    -----
    Three sources, tried in order: a glTF node tree (``meta["gltf"]``, or a scene file's), a BVH
    hierarchy (``meta["bvh"]``: joint offsets, rotation channels composed in the file's order), or
    the channel-name convention (``OBJECT.tx``, ``OBJECT.rotateX``, ``OBJECT.location.x`` ...;
    see the module docstring). Pure: no file, screen or GUI.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> from motioncurves.scene import describe
    >>> import motioncurves as mc
    >>> clip = mc.format.loads('{"motioncurves": 1, "channels": {"ball.ty": {"keys": [{"t": 0, "v": 1}]}}}')
    >>> s = describe(clip)
    >>> s.source, s.objects[0].name, s.objects[0].shape, s.objects[0].translate[1].channel
    ('channels', 'ball', 'sphere', 'ball.ty')
    """
    meta = clip.meta if isinstance(clip.meta, Mapping) else {}
    gmeta = meta.get("gltf") if isinstance(meta.get("gltf"), Mapping) else None
    bmeta = meta.get("bvh") if isinstance(meta.get("bvh"), Mapping) else None
    tree = nodes if nodes is not None else (gmeta.get("skeleton") if gmeta is not None else None)
    unit: str | None = "m"
    if isinstance(tree, Mapping) and isinstance(tree.get("nodes"), list):
        objects, used, notes = _gltf_objects(clip, tree, drawn=file is not None)
        source = "gltf"
    elif bmeta is not None and isinstance(bmeta.get("joints"), list):
        objects, used, notes = _bvh_objects(clip, bmeta)
        source, unit = "bvh", (str(bmeta["length_unit"]) if bmeta.get("length_unit") else None)
    else:
        objects, used, notes = _convention_objects(clip, meta.get("scene"))
        source = "channels"
    gauges = tuple(_gauge(clip, n) for n in clip.names if n not in used)
    scene = Scene(source, tuple(objects), gauges, file, unit, 1.0, tuple(notes))
    if not measure:
        return scene
    return Scene(source, scene.objects, gauges, file, unit, _size(scene, clip), tuple(notes))


def _gauge(clip: Clip, name: str) -> Gauge:
    ch = clip.channels.get(name)
    unit = getattr(ch, "unit", None) if ch is not None else None
    return Gauge(name, name, unit)


def _vec(x: Any, n: int, default: tuple[float, ...], where: str, notes: list[str]) -> Any:
    if x is None:
        return default
    if isinstance(x, (list, tuple)) and len(x) == n and all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in x):
        return tuple(float(v) for v in x)
    notes.append(f"{where}: expected {n} finite numbers, found {x!r}; the rest value is used")
    return default


def _order(names: Mapping[str, int], parent_of: Mapping[str, str | None]) -> list[str]:
    """Names with every parent before its children (a cycle or a missing parent makes a root)."""
    out: list[str] = []
    state: dict[str, int] = {}

    def visit(n: str, depth: int) -> None:
        if state.get(n) == 2 or depth > len(names):
            return
        state[n] = 1
        p = parent_of.get(n)
        if p is not None and p in names and state.get(p) != 1:
            visit(p, depth + 1)
        state[n] = 2
        out.append(n)

    for n in names:
        visit(n, 0)
    return out


# -- glTF --------------------------------------------------------------------------------------


def _gltf_objects(clip: Clip, tree: Mapping[str, Any], drawn: bool) -> tuple[list[SceneObject], set[str], list[str]]:
    notes: list[str] = []
    raw = [n for n in tree["nodes"] if isinstance(n, Mapping) and isinstance(n.get("name"), str)]
    index = {n["name"]: i for i, n in enumerate(raw)}
    parent_of: dict[str, str | None] = {n["name"]: None for n in raw}
    for n in raw:
        for c in n.get("children") or []:
            if c in parent_of and c != n["name"]:
                parent_of[c] = n["name"]
    drivers: dict[str, dict[str, Any]] = {}
    used: set[str] = set()
    names = set(clip.names)
    for cname, ch in clip.channels.items():
        if isinstance(ch, QuaternionCurve) and cname.endswith(".rotation") and cname[:-9] in index:
            comps = tuple(f"{cname}.{c}" for c in COMPONENTS)
            drivers.setdefault(cname[:-9], {})["rotate"] = Rotation("quaternion", channels=comps)
            used.update(comps)
            continue
        m = _GLTF.match(cname)
        if m is None or cname not in names:
            continue
        node = m.group("node")
        if node not in index:
            notes.append(f"{cname}: the scene has no node {node!r}")
            continue
        d = drivers.setdefault(node, {})
        if m.group("path"):
            d.setdefault(m.group("path"), [None, None, None])[_AXES.index(m.group("axis"))] = Driver(cname)
        else:
            k = int(m.group("k"))
            w = d.setdefault("weights", [])
            w.extend([None] * (k + 1 - len(w)))
            w[k] = Driver(cname)
        used.add(cname)
    objects = []
    for name in _order(index, parent_of):
        n = raw[index[name]]
        d = drivers.get(name, {})
        where = f"meta.gltf.skeleton node {name!r}"
        matrix = n.get("matrix")
        mat = tuple(float(v) for v in matrix) if isinstance(matrix, list) and len(matrix) == 16 else None
        t: Any = _vec(n.get("translation"), 3, (0.0, 0.0, 0.0), where, notes)
        r: Any = _vec(n.get("rotation"), 4, (0.0, 0.0, 0.0, 1.0), where, notes)
        s: Any = _vec(n.get("scale"), 3, (1.0, 1.0, 1.0), where, notes)
        if mat is not None:
            t, r, s = _decompose(np.array(mat).reshape(4, 4).T)
            if d:
                notes.append(f"node {name!r} has a rest matrix and is animated (glTF forbids it): "
                             "its matrix is decomposed into translation, rotation and scale")
        objects.append(SceneObject(
            name, "node", parent_of[name], t, r, s,
            matrix=mat if not d else None,
            translate=_three(d.get("translation")), rotate=d.get("rotate"), resize=_three(d.get("scale")),
            weights=tuple(d.get("weights", ())) if drawn else (), node=index[name]))
        objects[-1] = _replace(objects[-1], channels=_object_channels(objects[-1], clip))
        if not drawn and d.get("weights"):
            for w in d["weights"]:
                if w is not None:
                    used.discard(w.channel)
    return objects, used, notes


def _three(x: Any) -> tuple[Driver | None, Driver | None, Driver | None]:
    return (None, None, None) if x is None else (x[0], x[1], x[2])


def _object_channels(ob: SceneObject, clip: Clip) -> tuple[str, ...]:
    """The clip's scalar channels that drive ``ob``, in the clip's order."""
    mine: set[str] = set()
    for d in (*ob.translate, *ob.resize, ob.intensity, *ob.color, ob.focal_length, *ob.weights):
        if d is not None:
            mine.add(d.channel)
    if ob.rotate is not None:
        mine.update(ob.rotate.channels)
        mine.update(d.channel for d in ob.rotate.drivers if d is not None)
    return tuple(n for n in clip.names if n in mine)


def _decompose(m: np.ndarray) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]]:
    """T, R (quaternion), S of an affine matrix ``M = T R S`` (no shear)."""
    t = m[:3, 3]
    cols = m[:3, :3]
    s = np.linalg.norm(cols, axis=0)
    if np.linalg.det(cols) < 0:
        s[0] = -s[0]
    rot = cols / np.where(s == 0, 1.0, s)
    return tuple(t.tolist()), tuple(_matrix_to_quaternion(rot).tolist()), tuple(s.tolist())


def _matrix_to_quaternion(r: np.ndarray) -> np.ndarray:
    """The unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method)."""
    tr = r[0, 0] + r[1, 1] + r[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s]
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2]) * 2
        q = [0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s, (r[2, 1] - r[1, 2]) / s]
    elif r[1, 1] > r[2, 2]:
        s = math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2]) * 2
        q = [(r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s, (r[0, 2] - r[2, 0]) / s]
    else:
        s = math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1]) * 2
        q = [(r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s, (r[1, 0] - r[0, 1]) / s]
    v = np.array(q)
    return cast(np.ndarray, v / np.linalg.norm(v))


# -- BVH ---------------------------------------------------------------------------------------


def _bvh_objects(clip: Clip, bvh: Mapping[str, Any]) -> tuple[list[SceneObject], set[str], list[str]]:
    notes: list[str] = []
    used: set[str] = set()
    objects: list[SceneObject] = []
    names = set(clip.names)
    for j in bvh["joints"]:
        if not isinstance(j, Mapping) or not isinstance(j.get("name"), str):
            notes.append(f"meta.bvh.joints: {j!r} is not a joint")
            continue
        name = j["name"]
        offset = _vec(j.get("offset"), 3, (0.0, 0.0, 0.0), f"meta.bvh joint {name!r}", notes)
        chans = [c for c in j.get("channels") or [] if isinstance(c, str)]
        translate: list[Driver | None] = [None, None, None]
        axes, rot = "", []
        for c in chans:
            full = f"{name}.{c}"
            if full not in names:
                notes.append(f"joint {name!r}: the clip has no channel {full!r} (held at 0)")
            kind = c[1:].lower()
            axis = c[:1].upper()
            if axis not in "XYZ" or kind not in ("position", "rotation"):
                notes.append(f"joint {name!r}: unknown BVH channel {c!r}")
                continue
            if kind == "position":
                k = "XYZ".index(axis)
                translate[k] = Driver(full, 1.0, offset[k]) if full in names else None
            else:
                axes += axis
                ch = clip.channels.get(full)
                unit = getattr(ch, "unit", None) or "degree"
                rot.append(Driver(full, RADIANS.get(str(unit).lower(), math.pi / 180)) if full in names else None)
            if full in names:
                used.add(full)
        objects.append(SceneObject(
            name, "joint", j.get("parent") if isinstance(j.get("parent"), str) else None,
            translation=offset, translate=(translate[0], translate[1], translate[2]),
            rotate=Rotation("euler", axes, tuple(rot)) if axes else None))
        objects[-1] = _replace(objects[-1], channels=_object_channels(objects[-1], clip))
        for k, end in enumerate(j.get("end_sites") or []):
            objects.append(SceneObject(
                f"{name}_end" if k == 0 else f"{name}_end{k + 1}", "joint", name,
                translation=_vec(end, 3, (0.0, 0.0, 0.0), f"meta.bvh joint {name!r} End Site", notes)))
    present = {o.name for o in objects}
    parent_of = {o.name: o.parent for o in objects}
    for o in objects:
        if o.parent is not None and o.parent not in present:
            notes.append(f"joint {o.name!r}: its parent {o.parent!r} is not in the hierarchy (drawn as a root)")
            parent_of[o.name] = None
    by = {o.name: o for o in objects}
    ordered = []
    for n in _order({o.name: i for i, o in enumerate(objects)}, parent_of):
        o = by[n]
        ordered.append(o if parent_of[n] == o.parent else _replace(o, parent=None))
    return ordered, used, notes


def _replace(o: SceneObject, **kw: Any) -> SceneObject:
    from dataclasses import replace

    return replace(o, **kw)


# -- the naming convention ---------------------------------------------------------------------


def _split(name: str) -> tuple[str, str] | None:
    """(object, property) of a channel name by the convention, or None."""
    for suffix in sorted(_PROPS, key=len, reverse=True):
        if name.endswith("." + suffix) and len(name) > len(suffix) + 1:
            return name[: -len(suffix) - 1], suffix
    return None


def _convention_objects(clip: Clip, scene_meta: Any) -> tuple[list[SceneObject], set[str], list[str]]:
    notes: list[str] = []
    used: set[str] = set()
    found: dict[str, dict[str, Any]] = {}
    names = set(clip.names)
    for cname, ch in clip.channels.items():
        if isinstance(ch, QuaternionCurve):
            if cname.endswith(".rotation") and len(cname) > 9:
                obj = cname[:-9]
                d = found.setdefault(obj, {})
                if "rotate_q" in d or d.get("rotate"):
                    notes.append(f"{cname}: {obj!r} already has a rotation (shown as gauges)")
                    continue
                d["rotate_q"] = tuple(f"{cname}.{c}" for c in COMPONENTS)
                used.update(d["rotate_q"])
            continue
        if cname not in names:
            continue
        split = _split(cname)
        if split is None:
            continue
        obj, prop = split
        what, axis = _PROPS[prop]
        d = found.setdefault(obj, {})
        unit = getattr(ch, "unit", None)
        if what == "translate":
            slot = d.setdefault("translate", [None, None, None])
            scale = METRES.get(str(unit).lower(), 1.0) if unit else 1.0
        elif what == "rotate":
            if "rotate_q" in d:
                notes.append(f"{cname}: {obj!r} already has a quaternion rotation (shown as a gauge)")
                continue
            slot = d.setdefault("rotate", [None, None, None])
            scale = RADIANS.get(str(unit).lower(), math.pi / 180) if unit else math.pi / 180
            order = getattr(ch, "rotation_order", None)
            if order:
                if d.setdefault("order", order) != order:
                    notes.append(f"{cname}: rotation_order {order!r} differs from {d['order']!r} of the object's "
                                 f"other angles; {d['order']!r} is used")
        elif what == "scale":
            slot, scale = d.setdefault("scale", [None, None, None]), 1.0
        elif what == "color":
            slot, scale = d.setdefault("color", [None, None, None]), 1.0
        else:
            slot, scale = d.setdefault(what, [None]), 1.0
        if slot[axis] is not None:
            notes.append(f"{cname}: {obj!r} already has {prop} from {slot[axis].channel!r} (shown as a gauge)")
            continue
        slot[axis] = Driver(cname, scale)
        used.add(cname)
    smeta = scene_meta.get("objects") if isinstance(scene_meta, Mapping) else None
    smeta = smeta if isinstance(smeta, Mapping) else {}
    for extra in smeta:
        if isinstance(extra, str):
            found.setdefault(extra, {})
    objects: dict[str, SceneObject] = {}
    for obj, d in found.items():
        m: Mapping[str, Any] = smeta[obj] if isinstance(smeta.get(obj), Mapping) else {}
        where = f"meta.scene.objects[{obj!r}]"
        if d.get("focal_length"):
            shape = "camera"
        elif d.get("intensity") or d.get("color"):
            shape = "light"
        else:
            low = obj.lower().rsplit(".", 1)[-1]
            shape = next((s for s, hints in _SHAPE_HINTS if any(h in low for h in hints)), "box")
            if shape == "box" and ("camera" in low or low == "cam"):
                shape = "camera"
        hinted = shape == "sphere"
        want = m.get("shape")
        if isinstance(want, str):
            if want in SHAPES:
                shape = want
            else:
                notes.append(f"{where}: unknown shape {want!r} (one of {', '.join(SHAPES)})")
        color = m.get("color") if isinstance(m.get("color"), str) else None
        if color is None and hinted and shape == "sphere" and not isinstance(want, str):
            color = BALL_COLOR
        rot: Rotation | None = None
        if "rotate_q" in d:
            rot = Rotation("quaternion", channels=d["rotate_q"])
        elif d.get("rotate"):
            order = str(d.get("order") or DEFAULT_ROTATION_ORDER).upper()
            drv = d["rotate"]
            if sorted(order) != ["X", "Y", "Z"]:
                notes.append(f"{obj}: rotation_order {order!r} is not a permutation of XYZ; "
                             f"{DEFAULT_ROTATION_ORDER} is used")
                order = DEFAULT_ROTATION_ORDER
            rot = Rotation("euler", order, tuple(drv["XYZ".index(a)] for a in order))
        parent = m.get("parent")
        if parent is not None and not isinstance(parent, str):
            notes.append(f"{where}: parent must be an object's name")
            parent = None
        size = m.get("size")
        objects[obj] = SceneObject(
            obj, shape, parent,
            _vec(m.get("translation"), 3, (0.0, 0.0, 0.0), where, notes),
            _vec(m.get("rotation"), 4, (0.0, 0.0, 0.0, 1.0), where, notes),
            _vec(m.get("scale"), 3, (1.0, 1.0, 1.0), where, notes),
            translate=_three(d.get("translate")),
            rotate=rot, resize=_three(d.get("scale")),
            intensity=(d.get("intensity") or [None])[0],
            color=_three(d.get("color")),
            focal_length=(d.get("focal_length") or [None])[0],
            size=_vec(size, 3, (1.0, 1.0, 1.0), where, notes) if size is not None else None,
            shape_offset=_vec(m.get("shape_offset"), 3, (0.0, 0.0, 0.0), where, notes),
            display_color=color)
        objects[obj] = _replace(objects[obj], channels=_object_channels(objects[obj], clip))
    parent_of = {n: o.parent for n, o in objects.items()}
    for n, p in parent_of.items():
        if p is not None and p not in objects:
            notes.append(f"meta.scene.objects[{n!r}]: no object {p!r} to parent to (drawn as a root)")
            parent_of[n] = None
    order = _order({n: i for i, n in enumerate(objects)}, parent_of)
    place = {n: i for i, n in enumerate(order)}
    cyc = [n for n in order if (p := parent_of[n]) is not None and place[p] > place[n]]
    for n in cyc:
        notes.append(f"meta.scene.objects[{n!r}]: its parents form a cycle (drawn as a root)")
        parent_of[n] = None
    return [_replace(objects[n], parent=parent_of[n]) for n in order], used, notes


# -------------------------------------------------------------------------------------------------
# evaluation
# -------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Pose:
    r"""Every object's local transform and properties at a set of times (arrays over objects, times).

    Parameters
    ----------
    times : numpy.ndarray
        (T,) times, in the clip's unit.
    translation : numpy.ndarray
        (O, T, 3).
    rotation : numpy.ndarray
        (O, T, 4) unit quaternions x, y, z, w.
    scale : numpy.ndarray
        (O, T, 3).
    intensity : numpy.ndarray
        (O, T), NaN for objects that are not lights.
    color : numpy.ndarray
        (O, T, 3), NaN for objects that are not lights.
    focal_length : numpy.ndarray
        (O, T), NaN for objects that are not cameras.
    weights : dict of str to numpy.ndarray
        Object name to (K, T) morph weights (NaN where undriven).
    gauges : dict of str to numpy.ndarray
        A gauge's channel to its (T,) values.

    Notes
    -----
    Made by :func:`pose` from one :meth:`Clip.sample <motioncurves.clip.Clip.sample>` call for
    all channels; :func:`local_matrices` and :func:`world` turn it into matrices.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> p = scene.pose(s, clip, np.array([0.0, 24.0]))
    >>> p.translation.shape, p.translation[0, :, 1]
    ((1, 2, 3), array([1., 2.]))
    """

    times: np.ndarray
    translation: np.ndarray
    rotation: np.ndarray
    scale: np.ndarray
    intensity: np.ndarray
    color: np.ndarray
    focal_length: np.ndarray
    weights: dict[str, np.ndarray]
    gauges: dict[str, np.ndarray]


def _values(d: Driver | None, vals: Mapping[str, np.ndarray], rest: float, n: int) -> np.ndarray:
    if d is None or d.channel not in vals:
        return np.full(n, rest)
    return cast(np.ndarray, d.offset + d.scale * vals[d.channel])


def pose(scene: Scene, clip: Clip, times: ArrayLike) -> Pose:
    r"""Every object's local transform and properties at given times.

    Parameters
    ----------
    scene : Scene
        The description (:func:`describe`).
    clip : Clip
        The clip it describes.
    times : array_like
        Times in the clip's unit.

    Returns
    -------
    Pose
        Arrays over objects and times.

    Notes
    -----
    One :meth:`Clip.sample <motioncurves.clip.Clip.sample>` call for all channels; each driven property
    is ``offset + scale * channel(t)``. Euler drivers compose with
    :func:`~motioncurves.quaternion.euler_to_quaternion`; quaternion drivers are normalised. A property
    without a driver keeps its rest value (lights: colour ``rest_color`` and intensity 1; cameras:
    focal length 50 mm).

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> p = scene.pose(s, clip, np.array([0.0, 24.0]))
    >>> p.rotation[0].round(4)  # 90 degrees about z at t = 24
    array([[0.    , 0.    , 0.    , 1.    ],
           [0.    , 0.    , 0.7071, 0.7071]])
    """
    t = np.atleast_1d(np.asarray(times, dtype=float)).ravel()
    n, o = len(t), len(scene.objects)
    vals = clip.sample_dict(t) if clip.channels else {}
    tr, rot, sc = np.zeros((o, n, 3)), np.zeros((o, n, 4)), np.ones((o, n, 3))
    inten, col, focal = np.full((o, n), np.nan), np.full((o, n, 3), np.nan), np.full((o, n), np.nan)
    weights: dict[str, np.ndarray] = {}
    for i, ob in enumerate(scene.objects):
        for k in range(3):
            tr[i, :, k] = _values(ob.translate[k], vals, ob.translation[k], n)
            sc[i, :, k] = _values(ob.resize[k], vals, ob.scale[k], n)
        r = ob.rotate
        if r is None:
            rot[i] = ob.rotation
        elif r.kind == "quaternion":
            q = np.stack([vals[c] for c in r.channels], axis=1)
            rot[i] = q / np.linalg.norm(q, axis=1, keepdims=True)
        else:
            ang = np.stack([_values(d, vals, 0.0, n) for d in r.drivers], axis=1)
            rot[i] = euler_to_quaternion(ang, r.axes, degrees=False)
        if ob.is_light:
            inten[i] = _values(ob.intensity, vals, 1.0, n)
            for k in range(3):
                col[i, :, k] = _values(ob.color[k], vals, ob.rest_color[k], n)
        if ob.is_camera:
            focal[i] = _values(ob.focal_length, vals, DEFAULT_FOCAL, n)
        if ob.weights:
            weights[ob.name] = np.stack([_values(d, vals, np.nan, n) for d in ob.weights])
    gauges = {g.channel: vals[g.channel] for g in scene.gauges if g.channel in vals}
    return Pose(t, tr, rot, sc, inten, col, focal, weights, gauges)


def _rotation_matrices(q: np.ndarray) -> np.ndarray:
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    m = np.empty((*q.shape[:-1], 3, 3))
    m[..., 0, 0] = 1 - 2 * (y * y + z * z)
    m[..., 0, 1] = 2 * (x * y - z * w)
    m[..., 0, 2] = 2 * (x * z + y * w)
    m[..., 1, 0] = 2 * (x * y + z * w)
    m[..., 1, 1] = 1 - 2 * (x * x + z * z)
    m[..., 1, 2] = 2 * (y * z - x * w)
    m[..., 2, 0] = 2 * (x * z - y * w)
    m[..., 2, 1] = 2 * (y * z + x * w)
    m[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return m


def local_matrices(scene: Scene, p: Pose) -> np.ndarray:
    r"""Every object's local 4x4 matrix ``T R S`` at a pose's times.

    Parameters
    ----------
    scene : Scene
        The description.
    p : Pose
        The pose.

    Returns
    -------
    numpy.ndarray
        (O, T, 4, 4); an undriven glTF node with a rest ``matrix`` uses that matrix.

    Notes
    -----
    :math:`M = T R S` with :math:`R` the rotation matrix of the unit quaternion, as glTF and three.js
    compose a node's transform.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> p = scene.pose(s, clip, np.array([0.0]))
    >>> scene.local_matrices(s, p)[0, 0, :3, 3]  # the translation column
    array([0., 1., 0.])
    """
    o, n = p.translation.shape[:2]
    m = np.zeros((o, n, 4, 4))
    m[..., :3, :3] = _rotation_matrices(p.rotation) * p.scale[..., None, :]
    m[..., :3, 3] = p.translation
    m[..., 3, 3] = 1.0
    for i, ob in enumerate(scene.objects):
        if ob.matrix is not None:
            m[i] = np.array(ob.matrix).reshape(4, 4).T
    return m


def world(scene: Scene, p: Pose) -> np.ndarray:
    r"""Every object's world 4x4 matrix at a pose's times.

    Parameters
    ----------
    scene : Scene
        The description.
    p : Pose
        The pose.

    Returns
    -------
    numpy.ndarray
        (O, T, 4, 4): :math:`W = W_{parent} M` down the hierarchy.

    Notes
    -----
    Objects are in parent-before-child order, so one pass composes them; vectorised over the times.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> p = scene.pose(s, clip, np.array([24.0]))
    >>> scene.world(s, p)[0, 0].round(3)
    array([[ 0., -1.,  0.,  0.],
           [ 1.,  0.,  0.,  2.],
           [ 0.,  0.,  1.,  0.],
           [ 0.,  0.,  0.,  1.]])
    """
    local = local_matrices(scene, p)
    out = np.empty_like(local)
    for i, ob in enumerate(scene.objects):
        j = scene.by_name.get(ob.parent) if ob.parent is not None else None
        out[i] = local[i] if j is None else out[j] @ local[i]
    return out


def _frames(clip: Clip, limit: int = 4000) -> np.ndarray:
    lo, hi = clip.time_range if clip.channels else (0.0, 0.0)
    per = clip.fps if clip.time_unit == "second" else 1.0
    f0, f1 = math.floor(lo * per + 1e-9), math.ceil(hi * per - 1e-9)
    frames = np.arange(f0, f1 + 1, dtype=float) if f1 - f0 < limit else np.linspace(f0, f1, limit)
    return frames / per


def _size(scene: Scene, clip: Clip) -> float:
    if not scene.objects:
        return 1.0
    p = pose(scene, clip, _frames(clip))
    pos = world(scene, p)[..., :3, 3].reshape(-1, 3)
    pos = pos[np.isfinite(pos).all(axis=1)]
    diag = float(np.linalg.norm(pos.max(axis=0) - pos.min(axis=0))) if len(pos) else 0.0
    rest = max((float(np.linalg.norm(o.translation)) for o in scene.objects), default=0.0)
    size = max(diag, rest)
    return size if size > 0 and math.isfinite(size) else 1.0


# -------------------------------------------------------------------------------------------------
# motion paths
# -------------------------------------------------------------------------------------------------


def translation_targets(scene: Scene, clip: Clip, name: str, t: float, target: Sequence[float]) -> dict[str, float]:
    r"""The values the translation channels of object ``name`` must have at time ``t`` for its
    origin to be at the world position ``target`` (a motion-path point dragged there).

    Parameters
    ----------
    scene : Scene
        The description.
    clip : Clip
        The clip.
    name : str
        The object.
    t : float
        The time, in the clip's unit.
    target : sequence of float
        The world position (x, y, z) its origin should reach.

    Returns
    -------
    dict of str to float
        The translation channels' values at ``t`` that put the origin there (as near as the channels
        allow).

    Raises
    ------
    ValueError
        When the object has no translation channel.

    Notes
    -----
    The target is taken into the parent's space (``L = W_parent(t)^-1 target``) and each driven
    axis k gets ``(L_k - offset) / scale``; an axis without a channel keeps its value, so the
    object moves as near the target as its channels allow (the path's drag is constrained to
    them). This is the maths of the editor's
    editable motion paths (Maya-style): a dragged path point becomes key values.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> clip = mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)]),
    ...                 "ball.rz": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 90.0)]),
    ...                 "speed": mc.Curve([mc.Key(0, 3.0)])})
    >>> s = scene.describe(clip)
    >>> scene.translation_targets(s, clip, "ball", 12.0, [0, 5, 0])
    {'ball.ty': 5.0}
    """
    ob = scene.object(name)
    axes = [(k, d) for k, d in enumerate(ob.translate) if d is not None]
    if not axes:
        raise ValueError(f"{name} has no translation channel to move")
    tgt = np.asarray(target, dtype=float).reshape(3)
    if not np.isfinite(tgt).all():
        raise ValueError("the target position must be finite")
    local = np.append(tgt, 1.0)
    if ob.parent is not None:
        w = world(scene, pose(scene, clip, [t]))[scene.by_name[ob.parent], 0]
        local = np.linalg.solve(w, local)
    return {d.channel: float((local[k] - d.offset) / d.scale) for k, d in axes}


def gltf_nodes(path: str | os.PathLike[str]) -> dict[str, Any]:
    r"""The node tree of a glTF file, what :func:`describe` needs to drive that file's scene.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.gltf`` or ``.glb`` file.

    Returns
    -------
    dict
        ``{"nodes": [...], "roots": [...]}``, as ``meta["gltf"]["skeleton"]`` holds it.

    Notes
    -----
    :func:`motioncurves.io.gltf.gltf_skeleton`, imported on use (the glTF extra is optional).

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Transformations" (local ``T R S``, world
       as the product down the node hierarchy), https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
    .. [2] three.js, ``Object3D`` (``position``, ``quaternion``, ``scale``, ``matrixWorld``),
       https://threejs.org/docs/#api/en/core/Object3D

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import scene
    >>> from motioncurves.io.gltf import write_gltf
    >>> _ = write_gltf(mc.Clip({"Cube.translation.x": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])}), "cube.gltf")
    >>> scene.gltf_nodes("cube.gltf")["roots"]
    ['Cube']
    """
    from .io.gltf import gltf_skeleton

    return gltf_skeleton(path)


def is_keyed(clip: Clip, channel: str) -> bool:
    """Whether a scalar channel can be keyed (a :class:`~motioncurves.curve.Curve`)."""
    return isinstance(clip.channels.get(channel), Curve)


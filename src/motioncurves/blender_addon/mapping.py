"""Which Blender property each channel of a clip animates, and back (pure: no ``bpy``).

The add-on imports a clip as one action per object. A channel's object and property come from
its name by the convention of :mod:`motioncurves.scene` (``OBJECT.PROPERTY``):

* ``tx ty tz``, ``translateX``..., ``location.x``...: ``location[0..2]``, in metres when the
  channel's ``unit`` is a length, else as written;
* ``rx ry rz``, ``rotateX``..., ``rotation_euler.x``...: ``rotation_euler[0..2]``, in radians
  (the channel in degrees unless its ``unit`` is ``radian``);
* ``sx sy sz``, ``scaleX``..., ``scale.x``...: ``scale[0..2]``, as written;
* ``rotation`` (a quaternion channel): ``rotation_quaternion[0..3]`` (w, x, y, z);
* ``intensity``, ``r g b`` of a light: the light data's ``energy`` and ``color[0..2]``;
  ``focal_length`` of a camera: the camera data's ``lens`` (mm); objects with those channels are
  lights and cameras (:class:`Planned`'s ``object_types``) unless an object of another type exists;
* a skeleton clip's joints (:mod:`.rig`): ``pose.bones["J"].location``/``rotation_euler``/
  ``rotation_quaternion``/``scale`` of one armature;
* anything else: the custom property ``["NAME"]``, as written.

A channel whose name has no dot animates a custom property of the object named after the clip
(the file's stem). Axes are as the channels name them (no Y-up to Z-up change: a clip's ``ty`` is
Blender's ``location[1]``). An Euler channel's ``rotation_order`` is the composition order
(:math:`R = R_{o_0} R_{o_1} R_{o_2}`, as :mod:`motioncurves.scene` composes it) and sets the object's
``rotation_mode`` to that order reversed (Blender's mode names the axis acting first,
:func:`motioncurves.blender_addon.rig.blender_euler_mode`).

Every value is Blender's ``scale * channel`` (a constant per channel), which is exact on the keys
and handles. What :func:`motioncurves.blender.channel_to_fcurve` refuses is converted
(:func:`plan_import`: inner loops written out, ``step_next`` as constant keys, differing
extrapolation sides through the end keys; B-spline and quaternion channels and dual values baked
at every frame) and the error measured: each channel's entry in ``Planned.reports`` is
:func:`motioncurves.blender.fcurve_report` of the F-curve data against the channel (the dense
measure of what Blender evaluates).

So that an export gives the clip back, the action keeps the plan as a custom property
(``action["motioncurves"]``, JSON: for each F-curve its channel's name, scale and settings that
F-curves lack, and the clip's fps, time unit and meta); F-curves the user added are named by
:func:`default_name`.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from .. import blender as bridge
from ..clip import Clip
from ..curve import DEFAULT_ROTATION_ORDER, Curve
from ..errors import FormatError
from ..quaternion import QuaternionCurve, QuaternionKey
from .rig import Rig, blender_euler_mode, bone_of_path, bone_path, bone_property

__all__ = ["Target", "Planned", "target_of", "plan_import", "default_name", "clip_from_objects",
           "PLAN_PROPERTY", "MAX_NAME", "report_lines"]

#: The action's custom property holding the plan (JSON).
PLAN_PROPERTY = "motioncurves"
#: Blender's longest ID name in bytes (MAX_ID_NAME - 2).
MAX_NAME = 63
_AXES = "xyz"
#: Blender's quaternion index of our components x, y, z, w.
_QUAT_INDEX = {"w": 0, "x": 1, "y": 2, "z": 3}


@dataclass(frozen=True)
class Target:
    r"""One F-curve of the import: ``object``'s ``data_path[index]`` holds ``scale * channel``.

    Parameters
    ----------
    channel : str
        The clip's channel (for a quaternion channel ``NAME``: ``NAME.x`` ... ``NAME.w``).
    object : str
        The Blender object (its name cut to Blender's 63 bytes).
    data_path, index : str, int
        The F-curve's RNA path and array index (``location``, 1; ``["intensity"]``, 0).
    scale : float, default 1.0
        Blender's value per channel unit (pi/180 for an Euler angle in degrees, 0.01 for cm).
    component : str or None
        The quaternion component (``x``, ``y``, ``z``, ``w``), None for a scalar channel.
    id_type : str, default "OBJECT"
        The data block the F-curve animates: the object, or its ``LIGHT`` or ``CAMERA`` data
        (one action, a slot per data block on Blender 4.4+).

    Notes
    -----
    Blender's value is :math:`b(t) = s\,c(t)`, a constant factor: the keys' values and the
    handles' value offsets scale by ``s``, times are untouched, so the curve is exact.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.FCurve`` (``data_path``, ``array_index``),
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon.mapping import target_of
    >>> t = target_of("arm.rx", mc.Curve([mc.Key(0, 0)]), "clip")
    >>> (t.object, t.data_path, t.index, round(t.scale, 6))
    ('arm', 'rotation_euler', 0, 0.017453)
    """

    channel: str
    object: str
    data_path: str
    index: int
    scale: float = 1.0
    component: str | None = None
    id_type: str = "OBJECT"


@dataclass(frozen=True)
class Planned:
    """What an import writes (:func:`plan_import`).

    Parameters
    ----------
    fcurves : mapping of str to list of (Target, dict)
        Per object its F-curves: the target and the Blender F-curve data (scale applied).
    rotation_modes : mapping of str to str
        The ``rotation_mode`` of objects whose rotation channels set one.
    properties : mapping of str to dict
        Per object the custom properties to create, with their value at the first key.
    plans : mapping of str to dict
        Per object the plan stored on its action (``action["motioncurves"]``, JSON).
    reports : mapping of str to dict
        Per channel the measured report (``max_error``, ``at``, ``notes``).
    notes : tuple of str
        Notes on the mapping itself (a property driven twice, an order that differs).
    object_types : mapping of str to str
        Per object the type it is created as where none exists (``EMPTY``, ``LIGHT``,
        ``CAMERA``, ``ARMATURE``).
    rig : Rig or None
        The armature of a skeleton clip (its bones to create and their static pose).
    bone_modes : mapping of str to str
        Per bone of the rig the ``rotation_mode`` its channels need.

    Notes
    -----
    Custom properties are keyed by their data path (``["NAME"]`` of the object,
    ``pose.bones["B"]["NAME"]`` of a pose bone). Pure data:
    :mod:`motioncurves.blender_addon.operators` writes it into Blender.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.Action`` (slots, layers, channelbags),
       https://docs.blender.org/api/current/bpy.types.Action.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon.mapping import plan_import
    >>> p = plan_import(mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1), mc.Key(10, 0)])}), "clip")
    >>> [(t.data_path, t.index) for t, _ in p.fcurves["ball"]]
    [('location', 1)]
    """

    fcurves: Mapping[str, list[tuple[Target, dict[str, Any]]]]
    rotation_modes: Mapping[str, str]
    properties: Mapping[str, dict[str, float]]
    plans: Mapping[str, dict[str, Any]]
    reports: Mapping[str, dict[str, Any]]
    notes: tuple[str, ...] = field(default=())
    object_types: Mapping[str, str] = field(default_factory=dict)
    rig: Rig | None = None
    bone_modes: Mapping[str, str] = field(default_factory=dict)


def report_lines(reports: Mapping[str, Mapping[str, Any]], notes: Iterable[str] = ()) -> list[tuple[str, str]]:
    """The lines an import shows in Blender's info area.

    Parameters
    ----------
    reports : mapping of str to dict
        Per channel the report of :func:`plan_import` (``max_error``, ``at``, ``notes``).
    notes : iterable of str
        The plan's own notes.

    Returns
    -------
    list of (str, str)
        ``("WARNING", line)`` per channel whose F-curve is not exact (a note says it is over the
        tolerance: the measured error, where, and why), ``("INFO", line)`` per channel converted
        exactly and per plan note.

    Notes
    -----
    The operator passes each line to ``Operator.report`` with its level.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.Operator.report``,
       https://docs.blender.org/api/current/bpy.types.Operator.html

    Examples
    --------
    >>> from motioncurves.blender_addon.mapping import report_lines
    >>> over = "error 0.5 at t=3 is over the tolerance 1e-06"
    >>> [(level, line[:44]) for level, line in report_lines({"a.tx": {"max_error": 0.5, "at": 3.0,
    ...                                                                "notes": ["baked", over]}})]
    [('WARNING', 'a.tx: not exact in Blender, max error 0.5 at')]
    """
    out: list[tuple[str, str]] = [("INFO", n) for n in notes]
    rotations: set[str] = set()
    for name, r in reports.items():
        err = r.get("max_error")
        over = [n for n in r.get("notes", []) if "over the tolerance" in n]
        rest = [n for n in r.get("notes", []) if "over the tolerance" not in n]
        if r.get("rotation_error") is not None:  # a quaternion's component: one line per rotation, its angle
            qname = name.rpartition(".")[0]
            if qname in rotations:
                continue
            rotations.add(qname)
            level = "WARNING" if over else "INFO"
            what = "not exact in Blender, rotation" if over else "rotation"
            out.append((level, f"{qname}: {what} off by {r['rotation_error']:.3g} degrees at most, at frame "
                               f"{r['rotation_at']:g}: " + "; ".join(rest[:1])))
        elif over:
            at = r.get("at")
            where = f" at frame {at:g}" if isinstance(at, (int, float)) else ""
            out.append(("WARNING", f"{name}: not exact in Blender, max error {err:.3g}{where}: "
                                   + "; ".join(rest + over)))
        elif rest:
            out.append(("INFO", f"{name}: " + "; ".join(rest)))
    return out


def _escape_identifier(name: str) -> str:
    """A custom property's name inside a data path's quotes (as ``bpy.utils.escape_identifier``)."""
    return name.replace("\\", "\\\\").replace('"', '\\"')


def _unescape(name: str) -> str:
    return re.sub(r"\\(.)", r"\1", name)


def _prop_target(name: str, default_object: str) -> tuple[str, str]:
    obj, dot, prop = name.rpartition(".")
    if not dot or not obj or not prop:
        return default_object, name
    return obj, prop


def target_of(name: str, channel: Any, default_object: str, *, rig: Rig | None = None,
              kinds: Mapping[str, str] | None = None) -> Target:
    """The F-curve a scalar channel drives (see the module docstring's table).

    Parameters
    ----------
    name : str
        The channel's name, ``OBJECT.PROPERTY``.
    channel : Curve or None
        The channel (its ``unit`` sets the scale of translations and angles).
    default_object : str
        The object of a name without a dot.
    rig : Rig, optional
        The armature of a skeleton clip (:func:`motioncurves.blender_addon.rig.rig_of`): a joint's
        channels drive its pose bone (``pose.bones["JOINT"].location`` ...).
    kinds : mapping of str to str, optional
        Objects that are lights (``LIGHT``: ``intensity`` is the light's ``energy``, ``r g b``
        its ``color``) or cameras (``CAMERA``: ``focal_length`` is the camera's ``lens``).

    Returns
    -------
    Target
        The object, data path, index, scale and data block.

    Notes
    -----
    The property names are those of :mod:`motioncurves.scene`; translations in a length unit
    become metres, Euler angles radians (degrees unless the unit is ``radian``), anything else
    a custom property ``["PROPERTY"]`` (quotes and backslashes escaped).

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.Object`` (``location``, ``rotation_euler``, ``scale``)
       and ID properties, https://docs.blender.org/api/current/bpy.types.ID.html

    Examples
    --------
    >>> from motioncurves.blender_addon.mapping import target_of
    >>> target_of("light.intensity", None, "clip").data_path
    '["intensity"]'
    >>> target_of("CURVE1", None, "anim").object
    'anim'
    """
    from ..scene import _PROPS, METRES, RADIANS, _split

    unit = getattr(channel, "unit", None)
    if rig is not None:
        bp = bone_property(rig, name, channel)
        if bp is not None:
            bone, prop, axis = bp
            scale = 1.0
            if prop == "location" and unit:
                scale = METRES.get(str(unit).lower(), 1.0)
            elif prop == "rotation_euler":
                scale = RADIANS.get(str(unit).lower(), math.pi / 180) if unit else math.pi / 180
            return Target(name, rig.name, bone_path(bone, prop), axis, scale)
        split = _split(name)
        joint, prop = split if split is not None else _prop_target(name, "")
        if joint in rig.names:
            return Target(name, rig.name, bone_path(joint, "").rstrip(".") + f'["{_escape_identifier(prop)}"]', 0)
    split = _split(name)
    if split is not None:
        obj, prop = split
        what, axis = _PROPS[prop]
        kind = (kinds or {}).get(obj)
        if kind == "LIGHT" and what == "intensity":
            return Target(name, obj, "energy", 0, 1.0, id_type="LIGHT")
        if kind == "LIGHT" and what == "color":
            return Target(name, obj, "color", axis, 1.0, id_type="LIGHT")
        if kind == "CAMERA" and what == "focal_length":
            mm = 1000.0 * METRES[str(unit).lower()] if unit and str(unit).lower() in METRES else 1.0
            return Target(name, obj, "lens", 0, mm, id_type="CAMERA")
        if what == "translate":
            return Target(name, obj, "location", axis, METRES.get(str(unit).lower(), 1.0) if unit else 1.0)
        if what == "rotate":
            scale = RADIANS.get(str(unit).lower(), math.pi / 180) if unit else math.pi / 180
            return Target(name, obj, "rotation_euler", axis, scale)
        if what == "scale":
            return Target(name, obj, "scale", axis)
    obj, prop = _prop_target(name, default_object)
    return Target(name, obj, f'["{_escape_identifier(prop)}"]', 0)


def default_name(object_name: str, data_path: str, index: int, id_type: str = "OBJECT") -> tuple[str, dict[str, Any]]:
    """The channel name (and settings) of an F-curve that no import planned.

    Parameters
    ----------
    object_name : str
        The object the action animates.
    data_path, index : str, int
        The F-curve's RNA path and array index.
    id_type : str, default "OBJECT"
        The data block it animates (``LIGHT``: ``energy`` is ``OBJ.intensity``, ``color`` is
        ``OBJ.color.r``...; ``CAMERA``: ``lens`` is ``OBJ.focal_length`` in millimetres; other
        data paths ``OBJ.data.PATH.INDEX``).

    Returns
    -------
    (str, dict)
        A pose bone's ``pose.bones["B"].PROP`` is named as the object ``B`` (``B.location.x``);
        ``OBJ.location.x``, ``OBJ.rotation_euler.x`` (with ``{"unit": "radian"}``),
        ``OBJ.scale.x``, ``OBJ.rotation_quaternion.w``, ``OBJ.NAME`` for a custom property
        ``["NAME"]``, else ``OBJ.DATA_PATH.INDEX``; and the channel settings.

    Notes
    -----
    :func:`target_of` maps these names back to the same F-curves with scale 1.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.FCurve``,
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> from motioncurves.blender_addon.mapping import default_name
    >>> default_name("Cube", "rotation_euler", 2)
    ('Cube.rotation_euler.z', {'unit': 'radian'})
    """
    if id_type == "LIGHT" and data_path == "energy":
        return f"{object_name}.intensity", {}
    if id_type == "LIGHT" and data_path == "color" and 0 <= index < 3:
        return f"{object_name}.color.{'rgb'[index]}", {}
    if id_type == "CAMERA" and data_path == "lens":
        return f"{object_name}.focal_length", {"unit": "millimeter"}
    if id_type != "OBJECT":
        return f"{object_name}.data.{data_path}.{index}", {}
    bone = bone_of_path(data_path)
    if bone is not None:
        return default_name(bone[0], bone[1], index)
    if data_path in ("location", "rotation_euler", "scale") and 0 <= index < 3:
        settings = {"unit": "radian"} if data_path == "rotation_euler" else {}
        return f"{object_name}.{data_path}.{_AXES[index]}", settings
    if data_path == "rotation_quaternion" and 0 <= index < 4:
        return f"{object_name}.rotation_quaternion.{'wxyz'[index]}", {}
    m = re.fullmatch(r'\["((?:[^"\\]|\\.)*)"\]', data_path)
    if m and index == 0:
        return f"{object_name}.{_unescape(m.group(1))}", {}
    return f"{object_name}.{data_path}.{index}", {}


def _scaled(data: dict[str, Any], s: float) -> dict[str, Any]:
    if s == 1.0:
        return data
    out = dict(data)
    out["keyframes"] = [{**k, "co": [k["co"][0], k["co"][1] * s],
                         "handle_left": [k["handle_left"][0], k["handle_left"][1] * s],
                         "handle_right": [k["handle_right"][0], k["handle_right"][1] * s]} for k in data["keyframes"]]
    return out


def _bake_times(ch: Any) -> np.ndarray:
    """Every frame of the keyed range and every key time."""
    keys = [k.t for k in getattr(ch, "keys", ())]
    lo, hi = (keys[0], keys[-1]) if keys else (float(x) for x in ch.piecewise.domain)
    frames = np.arange(math.floor(lo), math.ceil(hi) + 1, dtype=float)
    t = np.unique(np.concatenate([frames[(frames >= lo) & (frames <= hi)], [lo, hi], np.asarray(keys, float)]))
    # Blender merges keys closer than MERGE_DISTANCE: keep the key times, drop frames too near them
    if len(t) > 1:
        keep = np.ones(len(t), bool)
        kt = np.asarray([lo, hi, *keys], float)
        near = np.min(np.abs(t[:, None] - kt[None, :]), axis=1)
        keep &= (near == 0) | (near >= bridge.MERGE_DISTANCE)
        t = t[keep]
    return t


def _baked(ch: Any, values: np.ndarray, times: np.ndarray) -> Curve:
    """Linear keys at ``times`` with the channel's extrapolation (the keyed range is the same, so
    cycles repeat the same span); one Blender flag for both sides (:func:`_one_extrapolation`)."""
    from ..keys import Key

    pre, post = getattr(ch, "pre", "constant"), getattr(ch, "post", "constant")
    keys = [Key(float(t), float(v), interp="linear", tangent="vector") for t, v in zip(times, values, strict=True)]
    try:
        out = Curve(keys, pre=pre, post=post)
    except (FormatError, ValueError):
        out = Curve(keys)
    return _one_extrapolation(out)[0]


def _frame_channels(clip: Clip) -> Clip:
    if clip.time_unit == "frame":
        return clip
    from ..edit import to_frames

    return to_frames(clip)


def written_channels(clip: Clip, rig: Rig | None = None) -> tuple[Clip, dict[str, dict[str, Any]], float]:
    """The channels :func:`plan_import` writes as F-curves: the clip in frames, and a skeleton's
    joints' channels in the frames of the rig's bones
    (:func:`motioncurves.blender_addon.bonespace.to_bone_frames`: the clip, the turned bones, the
    Euler conversions' largest rotation error in radians)."""
    frames = _frame_channels(clip)
    if rig is None:
        return frames, {}, 0.0
    from .bonespace import to_bone_frames

    return to_bone_frames(frames, rig)


def _kinds(clip: Clip, existing: Mapping[str, str], rig: Rig | None) -> tuple[dict[str, str], list[str]]:
    """Which objects are lights (``intensity``/``r g b`` channels) or cameras (``focal_length``);
    an existing object of another type keeps those channels as custom properties (noted)."""
    from ..scene import _PROPS, _split

    wants: dict[str, set[str]] = {}
    for name in clip.names:
        split = _split(name)
        if split is None or (rig is not None and split[0] in rig.names):
            continue
        what = _PROPS[split[1]][0]
        if what in ("intensity", "color"):
            wants.setdefault(split[0], set()).add("LIGHT")
        elif what == "focal_length":
            wants.setdefault(split[0], set()).add("CAMERA")
    kinds: dict[str, str] = {}
    notes: list[str] = []
    for obj, w in wants.items():
        kind = "CAMERA" if "CAMERA" in w else "LIGHT"
        if len(w) > 1:
            notes.append(f"{obj}: has a camera's focal_length and a light's intensity/colour; made a camera, the "
                         "light's channels kept as custom properties")
        have = existing.get(place_object(obj, {}))
        if have is not None and have != kind:
            notes.append(f"{obj}: the {have.lower()} {obj!r} is not a {kind.lower()}: its "
                         f"{'focal_length' if kind == 'CAMERA' else 'intensity and colour'} kept as custom properties")
            continue
        kinds[obj] = kind
    return kinds, notes


def plan_import(clip: Clip, default_object: str, *, measure: bool = True, rig: Rig | None = None,
                existing: Mapping[str, str] | None = None) -> Planned:
    """The F-curves an import of ``clip`` writes (see the module docstring).

    Parameters
    ----------
    clip : Clip
        The clip (converted to frames first if it is in seconds).
    default_object : str
        The object of channels whose name has no dot (the add-on passes the file's stem).
    measure : bool, default True
        Measure what Blender evaluates of each F-curve against its channel.
    rig : Rig, optional
        The armature of a skeleton clip (:func:`motioncurves.blender_addon.rig.rig_of`): its
        joints' channels drive pose bones of the armature ``rig.name``.
    existing : mapping of str to str, optional
        The type (``EMPTY``, ``MESH``, ``LIGHT``...) of objects already in the scene: a light's
        or camera's channels drive its data only where the object is one (or is created).

    Returns
    -------
    Planned
        The F-curves per object, rotation modes, custom properties, the plans to store on the
        actions and the reports.

    Raises
    ------
    FormatError
        Where two objects' names are the same once cut to Blender's 63 bytes, or two channels
        drive one property.

    Notes
    -----
    Each channel goes through :func:`motioncurves.blender.channel_to_fcurve`; what it cannot
    hold is converted first (inner loops written out, ``step_next`` as constant keys 0.01
    frames later, Blender's one extrapolation flag through the end keys, quaternions and what
    else is left baked at every frame), and the report is the dense measure
    (:mod:`motioncurves.measure`) of the F-curve data as Blender evaluates it against the
    original channel: a conversion is never a prediction.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.FCurve.evaluate`` and ``FCurve.extrapolation``,
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon.mapping import plan_import
    >>> c = mc.Curve([mc.Key(0, 0), mc.Key(10, 1)], pre="constant", post="linear")
    >>> p = plan_import(mc.Clip({"ob.tx": c}), "clip")
    >>> p.reports["ob.tx"]["max_error"] < 1e-12
    True
    """
    frames, turned, rest_error = written_channels(clip, rig)
    fcurves: dict[str, list[tuple[Target, dict[str, Any]]]] = {}
    modes: dict[str, str] = {}
    bone_modes: dict[str, str] = {}
    props: dict[str, dict[str, float]] = {}
    reports: dict[str, dict[str, Any]] = {}
    plan_channels: dict[str, list[dict[str, Any]]] = {}
    kinds, notes = _kinds(clip, existing or {}, rig)
    if rig is not None:
        notes = list(rig.notes) + notes
        if turned:
            notes.append(f"{rig.name}: {sum(1 for b in turned.values() if any(abs(x) > 0 for x in b['rest'][1:]))} "
                         "bones point at their children: their channels are re-expressed in the bones' frames "
                         f"(Euler angles within {math.degrees(rest_error):.2g}°, the rest exactly)")
    taken: dict[tuple[str, str, str, int], str] = {}
    short: dict[str, str] = {}

    def place(t: Target) -> Target:
        obj = t.object
        if len(obj.encode()) > MAX_NAME:
            cut = obj.encode()[:MAX_NAME].decode("utf-8", "ignore")
            other = short.setdefault(cut, obj)
            if other != obj:
                raise FormatError(f"objects {other!r} and {obj!r} have the same name in Blender ({cut!r}: Blender "
                                  f"keeps {MAX_NAME} bytes of a name)", channel=t.channel)
            obj = cut
        key = (t.id_type, obj, t.data_path, t.index)
        if key in taken:
            prop = t.channel.rpartition(".")[2] or t.channel
            notes.append(f"{t.channel}: {obj}.{t.data_path}[{t.index}] is already driven by {taken[key]!r}; "
                         f"imported as the custom property {prop!r}")
            t = Target(t.channel, obj, f'["{_escape_identifier(prop)}"]', 0)
            key = ("OBJECT", obj, t.data_path, 0)
            if key in taken:
                raise FormatError(f"{obj}.{t.data_path} is driven by {taken[key]!r} and {t.channel!r}",
                                  channel=t.channel)
        taken[key] = t.channel
        return Target(t.channel, obj, t.data_path, t.index, t.scale, t.component, t.id_type)

    def add(t: Target, curve: Any, reference: Any, extra_notes: list[str], settings: dict[str, Any]) -> None:
        data, cnotes = bridge.channel_to_fcurve(curve, t.channel)
        cnotes = extra_notes + cnotes
        if measure and t.component is not None:
            reports[t.channel] = _component_report(reference, data, cnotes, t.channel)
        elif measure:
            reports[t.channel] = bridge.fcurve_report(reference, data, cnotes, t.channel)
        else:
            reports[t.channel] = {"notes": cnotes}
        fcurves.setdefault(t.object, []).append((t, _scaled(data, t.scale)))
        if t.data_path.endswith('"]') and t.component is None:
            props.setdefault(t.object, {})[t.data_path] = float(t.scale * np.asarray(
                reference(np.array([_first_time(reference)])), float).reshape(-1)[0])
        entry = {"channel": t.channel, "data_path": t.data_path, "index": t.index, "scale": t.scale,
                 "component": t.component, "settings": settings}
        if t.id_type != "OBJECT":
            entry["id_type"] = t.id_type
        plan_channels.setdefault(t.object, []).append(entry)

    for name, ch in frames.channels.items():
        if isinstance(ch, QuaternionCurve):
            obj = name[:-len(".rotation")] if name.endswith(".rotation") and len(name) > 9 else name
            times = _bake_times(ch)
            comps = _quaternion_components(frames, name, times)
            bp = bone_property(rig, name, ch) if rig is not None else None
            if bp is not None:
                obj, qpath = rig.name, bone_path(bp[0], "rotation_quaternion")  # type: ignore[union-attr]
                bone_modes[bp[0]] = "QUATERNION"
            else:
                qpath = "rotation_quaternion"
                modes[place_object(obj, short)] = "QUATERNION"
            written_q: dict[str, dict[str, Any]] = {}
            for c in "wxyz":
                t = place(Target(f"{name}.{c}", obj, qpath, _QUAT_INDEX[c], 1.0, c))
                baked = _baked(ch, comps[c], times)
                ref = (ch, "xyzw".index(c))
                add(t, baked, ref, [f"quaternion channel {name}: Blender interpolates each component (then "
                                    "normalises); baked at every frame as linear keys"],
                    {"quaternion": name, "settings": _quat_settings(ch)})
                written_q[c] = bridge.channel_to_fcurve(baked, t.channel)[0]
            if measure:
                _rotation_report(ch, written_q, {c: reports[f"{name}.{c}"] for c in "wxyz"})
            continue
        t = place(target_of(name, ch, default_object, rig=rig, kinds=kinds))
        settings = _settings(ch)
        written, wnotes = ch, []
        if isinstance(ch, Curve) and ch.inner_loop is not None:
            from ..loops import expand_inner_loop

            written = ch.replace(keys=tuple(expand_inner_loop(ch.keys, ch.inner_loop)), inner_loop=None)
            wnotes.append("inner loop written out as keys")
            settings["inner_loop"] = _loop_doc(ch)
        if isinstance(written, Curve) and any(k.interp == "step_next" for k in written.keys):
            held = _step_next_as_constant(written)
            if held is not None:
                settings["step_next"] = _step_next_record(written)
                written = held
                wnotes.append(f"step_next interpolation: written as constant keys with the next value "
                              f"{bridge.MERGE_DISTANCE} frames after their key (Blender has no step_next), so "
                              f"for those {bridge.MERGE_DISTANCE} frames Blender holds the key's own value; "
                              "the export gives back the step_next keys")
        if isinstance(written, Curve):
            written, hold = _one_extrapolation(written)
            if hold:
                settings["hold"] = hold
                wnotes.append(hold["note"])
        try:
            add(t, written, ch, wnotes, settings)
        except FormatError as e:
            if not _bakeable(ch):
                raise
            times = _bake_times(ch)
            baked = _baked(ch, np.asarray(ch(times), float), times)
            add(t, baked, ch, [f"{e.message if hasattr(e, 'message') else e}; baked at every frame as linear keys"],
                settings)
        bone = bone_of_path(t.data_path)
        if bone is not None and bone[1] == "rotation_euler" and rig is not None:
            bone_modes[bone[0]] = rig.bone(bone[0]).rotation_mode  # (a BVH joint: no quaternion)
        if t.data_path == "rotation_euler":
            # without a rotation_order the channels compose as the 3-D preview and the writers
            # compose them (XYZ: R = Rx Ry Rz, Z acting first), which is Blender's mode ZYX, not
            # the default XYZ of a new object
            order = str(getattr(ch, "rotation_order", None) or DEFAULT_ROTATION_ORDER).upper()
            euler = blender_euler_mode(order) if sorted(order) == ["X", "Y", "Z"] else None
            if euler is not None:
                if modes.setdefault(t.object, euler) != euler:
                    notes.append(f"{name}: rotation_order {order} differs from that of {t.object}'s other angles "
                                 f"(Blender mode {modes[t.object]}; Blender has one rotation_mode per object)")
    plans = {obj: {"version": 1, "object": obj, "fps": clip.fps, "time_unit": clip.time_unit,
                   "clip_meta": clip.meta or None, "channels": chans}
             for obj, chans in plan_channels.items()}
    if rig is not None and turned and rig.name in plans:
        plans[rig.name]["bones"] = turned  # (the export turns the channels back: bonespace.from_bone_frames)
    types = {obj: kinds.get(obj, "EMPTY") for obj in fcurves}
    if rig is not None:
        types[rig.name] = "ARMATURE"
    return Planned(fcurves, modes, props, plans, reports, tuple(notes), types, rig, bone_modes)


def place_object(obj: str, short: dict[str, str]) -> str:
    """``obj`` cut to Blender's name length (as :func:`plan_import` places it)."""
    if len(obj.encode()) > MAX_NAME:
        return obj.encode()[:MAX_NAME].decode("utf-8", "ignore")
    return obj


def _loop_doc(ch: Curve) -> dict[str, Any]:
    return ch.inner_loop.to_dict() if ch.inner_loop is not None else {}


def _one_extrapolation(c: Curve) -> tuple[Curve, dict[str, Any] | None]:
    """A curve Blender's one extrapolation flag holds exactly where ``c``'s two sides differ
    (``constant`` and ``linear``, or a linear slope that is not Blender's own).

    Blender's linear extrapolation follows the end key: flat after a ``constant`` key, along the
    line to the neighbour after a ``linear`` one, along the outer handle otherwise (that handle
    shapes no segment). So with the flag linear, a side of slope s (0 for ``constant``) is

    * post: the last key ``constant`` (s = 0), else ``bezier`` with the outer handle of slope s
      (the last key starts no segment: nothing else changes);
    * pre: a first key that is not ``constant``/``linear`` gets an outer handle of slope s
      (``free``); else (and where the post side cycles) a ``linear`` key one frame before the
      first, at ``v0 - s``, the first key's handles kept as they were resolved (``free``).

    The pre key is not added where the post side cycles (it would change the cycled range).
    Returns the curve and what an export undoes (None when nothing was changed)."""
    from ..curve import end_slopes
    from ..extrapolation import Extrapolation
    from ..format import _key_to_json, extrapolation_to_json
    from ..keys import Key

    pre, post = c.pre, c.post
    if not c.keys:
        return c, None

    def need(e: Extrapolation) -> tuple[str, float | None] | None:
        """The base mode (and explicit slope) a side needs of Blender's flag; None: none."""
        if e.cyclic:
            return None if not e.count else (e.beyond, None)
        return e.mode, e.slope

    needs = [need(pre), need(post)]
    target = "linear" if any(n is not None and n[0] == "linear" for n in needs) else "constant"
    hin, hout = c.handles
    # Blender's automatic handles of the end keys follow the flag (flat under constant): the end
    # keys keep the handles they had, as free handles
    frozen = list(c.keys)
    for i in {0, len(frozen) - 1}:
        frozen[i] = frozen[i].replace(tangent=("free", "free"), in_handle=(float(hin[i, 0]), float(hin[i, 1])),
                                      out_handle=(float(hout[i, 0]), float(hout[i, 1])))

    def rebased(e: Extrapolation) -> Extrapolation:
        if e.cyclic:
            return e if e.beyond == target else replace(e, beyond=target)
        return Extrapolation(target)

    natural = end_slopes(c.replace(keys=tuple(frozen), pre=rebased(pre), post=rebased(post)), hin, hout)
    wants: list[float | None] = []
    for nd, nat in zip(needs, natural, strict=True):
        if nd is None:
            wants.append(None)
        elif nd[0] == "constant":
            wants.append(0.0 if target == "linear" else None)
        else:
            wants.append(nat if nd[1] is None else float(nd[1]))
    s_pre, s_post = wants
    as_is = all(nd is None or (nd[0] == target and (nd[1] is None or nd[1] == nat))
                for nd, nat in zip(needs, natural, strict=True))
    if as_is and all(not e.cyclic or e.beyond == target for e in (pre, post)):
        return c, None  # Blender's flag holds it as it is
    keys = frozen
    n = len(keys)
    undo: dict[str, Any] = {"pre": extrapolation_to_json(pre), "post": extrapolation_to_json(post),
                            "first": _key_to_json(keys[0], hin[0], hout[0]),
                            "last": _key_to_json(keys[-1], hin[-1], hout[-1]), "prepended": None}
    did: list[str] = []
    h_end = (keys[-1].t - keys[-2].t) / 3.0 if n > 1 else 1.0
    if s_post is not None and s_post != natural[1]:
        last = keys[-1]
        if s_post == 0.0:
            keys[-1] = last.replace(interp="constant")
            did.append("the last key constant")
        else:
            keys[-1] = last.replace(interp="bezier", out_handle=(h_end, h_end * s_post))
            did.append("the last key's outer handle along the post slope")
    first = keys[0]
    if s_pre is not None and s_pre != natural[0] and pre.cyclic:
        return c, None
    if s_pre is not None and s_pre != natural[0]:
        h0 = (keys[1].t - keys[0].t) / 3.0 if n > 1 else 1.0
        fixed = first
        if first.interp not in ("constant", "linear", "step_next"):
            keys[0] = fixed.replace(in_handle=(-h0, -h0 * s_pre))
            did.append("the first key's outer handle along the pre slope")
        elif post.cyclic:
            return c, None  # (a key before the first would change the cycled range)
        else:
            t_new = first.t - 1.0
            keys = [Key(t_new, first.v - s_pre, interp="linear", tangent="vector"), fixed, *keys[1:]]
            undo["prepended"] = t_new
            did.append(f"a linear key at frame {t_new:g} before the first")
    out = c.replace(keys=tuple(keys), pre=rebased(pre), post=rebased(post))
    sides = f"{undo['pre'] if isinstance(undo['pre'], str) else pre.mode} pre and " \
            f"{undo['post'] if isinstance(undo['post'], str) else post.mode} post extrapolation"
    how = f" with {' and '.join(did)}" if did else ""
    how += " (the end keys' handles kept, free)"
    undo["note"] = f"{sides}: written as Blender's linear extrapolation{how}"
    return out, undo


def _step_next_as_constant(ch: Any) -> Curve | None:
    """A curve whose ``step_next`` segments (the next key's value from just after the key) are
    constant segments with a key :data:`~motioncurves.blender.MERGE_DISTANCE` frames after the
    key holding the next value; None where a segment is too short for that."""
    if not isinstance(ch, Curve):
        return None
    d = bridge.MERGE_DISTANCE
    keys = list(ch.keys)
    out = []
    for i, k in enumerate(keys):
        if k.interp != "step_next":
            out.append(k)
            continue
        if i + 1 >= len(keys):
            out.append(k.replace(interp="constant"))
            continue
        nxt = keys[i + 1]
        if nxt.t - k.t < 2 * d + d:
            return None
        out.append(k.replace(interp="constant"))
        out.append(k.replace(t=k.t + d, v=nxt.v if nxt.v_in is None else nxt.v_in, v_in=None, interp="constant",
                             in_handle=None, out_handle=None))
    return ch.replace(keys=tuple(out))


def _step_next_record(ch: Curve) -> list[dict[str, float]]:
    """Where :func:`_step_next_as_constant` put its keys: per ``step_next`` key with a next key, its
    time and value and the inserted key's time and value (what the export undoes)."""
    d = bridge.MERGE_DISTANCE
    keys = ch.keys
    out = []
    for k, nxt in zip(keys[:-1], keys[1:], strict=True):
        if k.interp == "step_next":
            v_in = nxt.v_in
            out.append({"t": float(k.t), "v": float(k.v), "next_t": float(k.t + d),
                        "next_v": float(nxt.v if v_in is None else v_in)})
    return out


def _undo_step_next(doc: dict[str, Any], record: list[Mapping[str, float]]) -> None:
    """Undo :func:`_step_next_as_constant` on an exported channel document: a constant key at a
    recorded time followed by the inserted key (the next value, :data:`~motioncurves.blender.MERGE_DISTANCE`
    frames later) becomes the ``step_next`` key again, where both are still as the import put them
    (a key the user moved or changed keeps what Blender has)."""
    keys = doc["keys"]
    for rec in record:
        for i in range(len(keys) - 1):
            k, n = keys[i], keys[i + 1]
            if (k.get("interp") == "constant" and _same_key(k, {"t": rec["t"], "v": rec["v"]})
                    and _same_key(n, {"t": rec["next_t"], "v": rec["next_v"]})):
                k["interp"] = "step_next"
                del keys[i + 1]
                break


def _rotation_report(q: QuaternionCurve, data: Mapping[str, Mapping[str, Any]],
                     reports: Mapping[str, dict[str, Any]], tolerance: float = 1e-6) -> None:
    r"""Measure the rotation Blender evaluates from a quaternion's four component F-curves and put it
    in the components' reports.

    Blender evaluates each component's F-curve and normalises the quaternion before rotating, so the
    error that matters is the angle between the channel's rotation and the normalised components,
    :math:`\max_t 2 \arccos |\langle q(t), \hat b(t) \rangle|` on the dense grid
    (:func:`motioncurves.measure.angle_deviation`), not a component's raw difference. Each component's
    report gains ``rotation_error`` (degrees) and ``rotation_at``; its "over the tolerance" note (of
    the raw component) is replaced by the rotation's, over or within ``tolerance`` radians.
    """
    from ..measure import angle_deviation, dense_times

    comps = {c: bridge.clip_from_fcurves({c: data[c]})[c] for c in "wxyz"}

    def rotation(t: np.ndarray) -> np.ndarray:
        b = np.stack([np.asarray(comps[c](t), float).reshape(-1) for c in "xyzw"], axis=-1)
        return np.asarray(b / np.linalg.norm(b, axis=-1, keepdims=True))

    grid = dense_times(q, *comps.values())
    d = angle_deviation(q, rotation, grid)
    deg = float(np.degrees(d.value))
    for r in reports.values():
        raw = r.get("max_error")
        notes = [n for n in r.get("notes", []) if "over the tolerance" not in n]
        said = (f"the rotation Blender evaluates (the components normalised) differs by {deg:.3g} degrees at "
                f"most, at t={d.at:g}" + (f" (this component alone, before normalising: {raw:.3g})"
                                          if isinstance(raw, float) and raw > 0 else ""))
        if d.value > tolerance:
            notes.append(f"{said}; over the tolerance {np.degrees(tolerance):.3g} degrees")
        else:
            notes.append(said)
        r["notes"] = notes
        r["rotation_error"], r["rotation_at"] = deg, float(d.at)
        if d.value > tolerance:
            r["max_error"], r["at"] = raw, float(d.at)


def _component_report(ref: tuple[QuaternionCurve, int], data: Mapping[str, Any], notes: list[str],
                      name: str, relative: float = 1e-6) -> dict[str, Any]:
    """:func:`~motioncurves.blender.fcurve_report` for one component of a quaternion channel: the
    dense measure (on the rotation's and the F-curve's breakpoints) of what Blender evaluates."""
    from ..io.readback import report_entry
    from ..measure import dense_times, deviation

    q, i = ref
    comp = q.component(i)
    back = bridge.clip_from_fcurves({name: data})[name]
    grid = dense_times(q, back)
    m = deviation(comp, back, grid)
    values = np.asarray(comp(grid), float)
    tol = max(relative * float(np.ptp(values)) if len(values) else 0.0, 1e-12)
    out = list(notes)
    if m.value > tol:
        out.append(f"error {m.value:.3g} at t={m.at:g} is over the tolerance {tol:.3g}")
    return report_entry(m, {"blender": m.value}, keys=len(data["keyframes"]), fitted=False, notes=out)


def _first_time(ch: Any) -> float:
    keys = getattr(ch, "keys", None)
    return float(keys[0].t) if keys else float(ch.piecewise.domain[0])


def _bakeable(ch: Any) -> bool:
    return hasattr(ch, "piecewise")


def _quaternion_components(clip: Clip, name: str, times: np.ndarray) -> dict[str, np.ndarray]:
    s = clip.sample_dict(times)
    return {c: np.asarray(s[f"{name}.{c}"], float) for c in "xyzw"}


def _settings(ch: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k in ("unit", "rotation_order"):
        v = getattr(ch, k, None)
        if v is not None:
            out[k] = v
    meta = getattr(ch, "meta", None)
    if meta:
        out["meta"] = json.loads(json.dumps(meta))
    return out


def _quat_settings(ch: QuaternionCurve) -> dict[str, Any]:
    meta = getattr(ch, "meta", None)
    return {"meta": json.loads(json.dumps(meta))} if meta else {}


# -------------------------------------------------------------------------------------------------
# export: F-curves of objects -> a clip
# -------------------------------------------------------------------------------------------------


def _same_key(a: Mapping[str, Any], b: Mapping[str, Any]) -> bool:
    return abs(float(a["t"]) - float(b["t"])) <= 1e-4 and abs(float(a["v"]) - float(b["v"])) <= 1e-5 * max(
        1.0, abs(float(b["v"])))


def _undo_hold(doc: dict[str, Any], hold: Mapping[str, Any]) -> None:
    """Undo :func:`_one_extrapolation` on an exported channel document, where its end keys are
    still where the import put them (else the F-curve's own extrapolation is kept)."""
    keys = doc["keys"]
    if hold.get("prepended") is not None and len(keys) > 1 and abs(keys[0]["t"] - hold["prepended"]) <= 1e-4:
        keys.pop(0)
    if not keys or not _same_key(keys[0], hold["first"]) or not _same_key(keys[-1], hold["last"]):
        return
    # the outer handles and the last key's interpolation shape no segment: with the original
    # extrapolation (explicit slopes or constant) they change no value
    keys[0]["in"] = list(hold["first"]["in"])
    keys[-1]["interp"] = hold["last"]["interp"]
    keys[-1]["out"] = list(hold["last"]["out"])
    doc["pre"], doc["post"] = hold["pre"], hold["post"]


def clip_from_objects(objects: Mapping[str, tuple[Mapping[str, Any] | None, list[tuple[Any, ...]]]],
                      fps: float) -> tuple[Clip, dict[str, list[str]]]:
    """The clip of objects' F-curves (what the export writes).

    Parameters
    ----------
    objects : mapping
        ``objects[name] = (plan or None, [(data_path, index, F-curve data[, id_type[, mode]]), ...])``:
        the plan stored on the object's action by the import, and what the bridge reads of each
        F-curve (``id_type`` ``LIGHT`` or ``CAMERA`` for the F-curves of the object's data;
        ``mode`` the ``rotation_mode`` of the object or pose bone the F-curve animates).
    fps : float
        The scene's frame rate.

    Returns
    -------
    (Clip, dict)
        The clip, and notes per channel.

    Raises
    ------
    FormatError
        Where two F-curves export to one channel, or a quaternion's components are keyed at
        different frames.

    Notes
    -----
    Channels are named and scaled back by the plan (the baked quaternion components of one
    channel become that quaternion channel again: slerp keys at the baked frames; what the
    import changed for Blender's one extrapolation flag is undone where the end keys are still
    where it put them); other F-curves are named by :func:`default_name`, an Euler angle's with
    the ``rotation_order`` of its object's or bone's ``rotation_mode`` (reversed: the composition
    order, :func:`motioncurves.blender_addon.rig.blender_euler_mode`). Frame time, unless
    every plan says the clip was in seconds (then converted back).

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.FCurve``,
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon.mapping import clip_from_objects, plan_import
    >>> clip = mc.Clip({"ob.tx": mc.Curve([mc.Key(0, 0), mc.Key(10, 1)])})
    >>> p = plan_import(clip, "clip")
    >>> rows = [(t.data_path, t.index, d) for t, d in p.fcurves["ob"]]
    >>> back, _ = clip_from_objects({"ob": (p.plans["ob"], rows)}, 24.0)
    >>> back.names, back["ob.tx"](5.0) == clip["ob.tx"](5.0)
    (('ob.tx',), True)
    """
    channels: dict[str, Any] = {}
    notes: dict[str, list[str]] = {}
    units = set()
    metas: list[Any] = []
    quats: dict[str, dict[str, Any]] = {}
    turned: dict[str, Any] = {}
    for obj, (plan, fcs) in objects.items():
        if plan and isinstance(plan.get("bones"), Mapping):
            turned.update(plan["bones"])
        known = {(c.get("id_type", "OBJECT"), c["data_path"], int(c["index"])): c
                 for c in (plan or {}).get("channels", [])}
        if plan:
            units.add(plan.get("time_unit", "frame"))
            if plan.get("clip_meta"):
                metas.append(plan["clip_meta"])
        else:
            units.add("frame")
        for row in fcs:
            path, index, data = row[0], row[1], row[2]
            id_type = str(row[3]) if len(row) > 3 else "OBJECT"
            entry = known.get((id_type, path, index))
            if entry is None:
                name, settings = default_name(obj, path, index, id_type)
                mode = str(row[4]) if len(row) > 4 and row[4] else ""
                if path.endswith("rotation_euler") and sorted(mode) == ["X", "Y", "Z"]:
                    settings["rotation_order"] = mode[::-1]  # Blender's mode names the axis acting first
                scale = 1.0
            else:
                name, settings, scale = entry["channel"], dict(entry.get("settings") or {}), float(entry["scale"])
            doc = bridge.fcurve_to_channel(_scaled(data, 1.0 / scale) if scale != 1.0 else data)
            if entry is not None and entry.get("component"):
                qname = settings.get("quaternion", name.rpartition(".")[0])
                quats.setdefault(qname, {"settings": settings.get("settings", {})})[entry["component"]] = doc
                continue
            if settings.get("hold"):
                _undo_hold(doc, settings["hold"])
            if settings.get("step_next"):
                _undo_step_next(doc, settings["step_next"])
            for k in ("unit", "rotation_order"):
                if k in settings:
                    doc[k] = settings[k]
            if settings.get("meta"):
                doc["meta"] = {**settings["meta"], **(doc.get("meta") or {})}
            if name in channels:
                raise FormatError(f"two F-curves export to the channel {name!r}", channel=name)
            channels[name] = doc
            notes[name] = []
    doc_clip: dict[str, Any] = {"motioncurves": 1, "fps": fps, "time_unit": "frame", "channels": channels}
    if len(metas) == 1 or (metas and all(m == metas[0] for m in metas)):
        doc_clip["meta"] = metas[0]
    from ..format import clip_from_dict

    clip = clip_from_dict(doc_clip)
    for qname, parts in quats.items():
        if not all(c in parts for c in "xyzw"):
            for c in "xyzw":
                if c in parts:
                    clip = clip.with_channel(f"{qname}.{c}", clip_from_dict(
                        {"motioncurves": 1, "channels": {"c": parts[c]}}).channels["c"])
                    notes[f"{qname}.{c}"] = [f"quaternion channel {qname}: not every component has an F-curve; "
                                             "exported as scalar channels"]
            continue
        comp = {c: clip_from_dict({"motioncurves": 1, "channels": {"c": parts[c]}}).channels["c"] for c in "xyzw"}
        times = np.asarray([k.t for k in comp["w"].keys], float)
        if any(len(comp[c].keys) != len(times) or not np.array_equal([k.t for k in comp[c].keys], times)
               for c in "xyz"):
            raise FormatError(f"quaternion channel {qname}: its components are keyed at different frames",
                              channel=qname)
        q = np.stack([np.asarray(comp[c](times), float) for c in "xyzw"], axis=1)
        q /= np.linalg.norm(q, axis=1, keepdims=True)
        meta = parts["settings"].get("meta")
        clip = clip.with_channel(qname, QuaternionCurve(tuple([QuaternionKey(float(t), tuple(r), "linear")
                                                               for t, r in zip(times, q, strict=True)]), meta=meta))
        notes[qname] = ["rotation_quaternion F-curves: exported as slerp keys at their keys"]
    if turned:  # the bones' frames back to the joints' (the import's bonespace.to_bone_frames)
        from .bonespace import from_bone_frames

        clip, _err = from_bone_frames(clip, turned)
    if units == {"second"}:
        from ..edit import to_seconds

        clip = to_seconds(clip)
    return clip, notes

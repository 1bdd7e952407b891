r"""The armature a skeleton clip poses (pure: no ``bpy``).

A BVH clip (``meta["bvh"]``: joints, parents, offsets, channel lists) or a glTF clip of a skin
(``meta["gltf"]["skeleton"]``, with the skin's joints) imports onto one armature whose pose bones
the channels drive; every other clip imports onto objects (:mod:`.mapping`).

Every bone's rest matrix is a pure translation (head at :math:`H`, tail at :math:`H + (0, L, 0)`,
roll 0: Blender's bone matrix is then the identity rotation), so a pose bone's channels are the
joint's own local transform, channel by channel, and nothing is re-expressed in another frame:

* Blender poses a child as :math:`P_c = P_p \, (R_p^{-1} R_c) \, B_c` with the rest matrices
  :math:`R` and the basis :math:`B = T(\mathrm{location})\, R(\mathrm{rotation})\, S(\mathrm{scale})`;
  with rest translations only, :math:`R_p^{-1} R_c = T(H_c - H_p)`.
* BVH: a joint's local transform is :math:`T(o + p)\,R` (offset :math:`o`, position channels
  :math:`p`): :math:`H_c = H_p + o` and ``location`` is :math:`p` itself.
* glTF: :math:`T(t)\,R(q)\,S(s)`, an animated path replacing the node's rest value: the head
  carries the rest translation where translation is not animated (else :math:`H_c = H_p` and
  ``location`` is the channel); a rest rotation or scale that is not animated is the pose bone's
  static value.

So the F-curves hold ``scale * channel`` exactly (what :func:`motioncurves.blender_addon.mapping.plan_import`
measures), and the posed armature is the clip's skeleton (:func:`motioncurves.scene.world`), its
rest pose the joints at their offsets with every bone pointing +Y. A BVH rotation is composed in
the file's channel order (``rotation_order``, :math:`R = R_{o_0} R_{o_1} R_{o_2}`, the last axis acting
first) and Blender's Euler modes name the axis acting first: the bone's ``rotation_mode`` is the
order reversed (``ZXY`` in the file is Blender's ``YXZ``).
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..clip import Clip
from ..quaternion import QuaternionCurve

__all__ = ["Bone", "Rig", "rig_of", "skin_joints", "blender_euler_mode", "bone_path", "bone_of_path",
           "rest_orientation"]


@dataclass(frozen=True)
class Bone:
    r"""One bone of a :class:`Rig`.

    Parameters
    ----------
    name : str
        The joint's (and bone's) name.
    parent : str or None
        The parent bone.
    head, tail : tuple of float
        Rest head and tail in armature space (the tail is the head plus ``(0, length, 0)``).
    rotation_mode : str
        The pose bone's ``rotation_mode`` (``QUATERNION`` or an Euler order such as ``XYZ``; empty
        where the file's order has no Blender mode, its angles then custom properties).
    location, rotation, scale : tuple of float
        The pose bone's static values where no channel drives them (``rotation`` as ``w, x, y, z``),
        in the bone's rest frame.
    rest : tuple of float
        The bone's rest orientation in armature space (a unit quaternion ``w, x, y, z``, :math:`A`):
        the rotation taking +Y to the direction from head to tail (:func:`rest_orientation`).
    offset : tuple of float
        glTF: the node's rest translation where its translation is animated (the head carries
        it, so :math:`\Delta` of :mod:`motioncurves.blender_addon.bonespace`).

    Notes
    -----
    Blender's rest matrix of the bone is :math:`T(H)\,A`; the pose bone's basis is the joint's
    local transform re-expressed in that frame (:mod:`motioncurves.blender_addon.bonespace`).

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.PoseBone``,
       https://docs.blender.org/api/current/bpy.types.PoseBone.html

    Examples
    --------
    >>> from motioncurves.blender_addon.rig import Bone
    >>> Bone("Hips", None, (0, 0, 0), (0, 1, 0), "XYZ").rotation
    (1.0, 0.0, 0.0, 0.0)
    """

    name: str
    parent: str | None
    head: tuple[float, float, float]
    tail: tuple[float, float, float]
    rotation_mode: str = "QUATERNION"
    location: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    rest: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Rig:
    """The armature of a skeleton clip (:func:`rig_of`).

    Parameters
    ----------
    name : str
        The armature object's name (the file's stem).
    source : {"bvh", "gltf"}
        What the skeleton came from.
    bones : tuple of Bone
        Parents before children.
    notes : tuple of str
        What the rig could not keep (a rotation order that is not one of Blender's, a joint
        without a parent in the tree).

    Notes
    -----
    See the module docstring: the posed armature equals :func:`motioncurves.scene.world` of the
    clip, channel for F-curve.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.Armature`` and ``bpy.types.EditBone``,
       https://docs.blender.org/api/current/bpy.types.Armature.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon.rig import rig_of
    >>> bvh = {"joints": [{"name": "Hips", "parent": None, "offset": [0, 0, 0],
    ...                    "channels": ["Zrotation", "Xrotation", "Yrotation"]}]}
    >>> clip = mc.Clip({f"Hips.{a}rotation": mc.Curve([mc.Key(0, 0)], unit="degree", rotation_order="ZXY")
    ...                 for a in "ZXY"}, meta={"bvh": bvh})
    >>> rig_of(clip, "walk").bones[0].rotation_mode
    'YXZ'
    """

    name: str
    source: str
    bones: tuple[Bone, ...]
    notes: tuple[str, ...] = field(default=())

    @property
    def names(self) -> frozenset[str]:
        return frozenset(b.name for b in self.bones)

    def bone(self, name: str) -> Bone:
        return next(b for b in self.bones if b.name == name)


def bone_path(bone: str, prop: str) -> str:
    """The F-curve data path of a pose bone's property.

    Parameters
    ----------
    bone : str
        The bone's name.
    prop : str
        The property (``location``, ``rotation_euler``, ...).

    Returns
    -------
    str
        ``pose.bones["NAME"].PROP``.

    Notes
    -----
    Backslashes and double quotes of the name are escaped, as ``bpy.utils.escape_identifier``
    does; :func:`bone_of_path` reads the path back.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.FCurve`` (``data_path``),
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> from motioncurves.blender_addon.rig import bone_path
    >>> bone_path("Hips", "location")
    'pose.bones["Hips"].location'
    """
    escaped = bone.replace("\\", "\\\\").replace('"', '\\"')
    return f'pose.bones["{escaped}"].{prop}'


def bone_of_path(data_path: str) -> tuple[str, str] | None:
    """The bone and property of a pose bone's F-curve data path.

    Parameters
    ----------
    data_path : str
        An F-curve's data path.

    Returns
    -------
    (str, str) or None
        ``(NAME, PROP)`` of ``pose.bones["NAME"].PROP``, else None.

    Notes
    -----
    The inverse of :func:`bone_path` (escapes undone).

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.FCurve`` (``data_path``),
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> from motioncurves.blender_addon.rig import bone_of_path
    >>> bone_of_path('pose.bones["Hips"].rotation_euler'), bone_of_path("location")
    (('Hips', 'rotation_euler'), None)
    """
    import re

    m = re.fullmatch(r'pose\.bones\["((?:[^"\\]|\\.)*)"\]\.(\w+)', data_path)
    if m is None:
        return None
    return re.sub(r"\\(.)", r"\1", m.group(1)), m.group(2)


def blender_euler_mode(order: str) -> str | None:
    """Blender's Euler ``rotation_mode`` of a composition order (the axis acting first first).

    Parameters
    ----------
    order : str
        One to three distinct axes in composition order, :math:`R = R_{o_0} R_{o_1} R_{o_2}`
        (BVH's channel order, :func:`motioncurves.quaternion.euler_to_quaternion`).

    Returns
    -------
    str or None
        The mode (the order reversed; a missing axis, held at 0, placed where it changes nothing),
        None where ``order`` repeats an axis (Blender has no such mode).

    Notes
    -----
    Blender's ``XYZ`` rotates about X first, then Y, then Z: :math:`R = R_Z R_Y R_X`, which is the
    composition order ``ZYX``.

    References
    ----------
    .. [1] Blender manual, "Rotation Modes" (Euler orders),
       https://docs.blender.org/manual/en/latest/advanced/appendices/rotations.html

    Examples
    --------
    >>> from motioncurves.blender_addon.rig import blender_euler_mode
    >>> blender_euler_mode("ZXY"), blender_euler_mode("ZX"), blender_euler_mode("ZXZ")
    ('YXZ', 'XYZ', None)
    """
    order = order.upper()
    if len(set(order)) != len(order) or not set(order) <= set("XYZ"):
        return None
    acting = order[::-1]
    for mode in ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"):
        if [a for a in mode if a in acting] == list(acting):
            return mode
    return None  # pragma: no cover - every subsequence of XYZ fits some permutation


def skin_joints(path: str | os.PathLike[str]) -> list[str]:
    """The joints of a glTF file's skins.

    Parameters
    ----------
    path : str or os.PathLike
        A file (anything but ``.gltf``/``.glb`` has none).

    Returns
    -------
    list of str
        The joints' labels as the glTF reader names nodes (``nodeN`` for an unnamed one), every
        skin's in order; empty when the file has no skin.

    Notes
    -----
    Reads the document with :mod:`motioncurves.io.gltf` (pygltflib).

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Skins",
       https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> from motioncurves.blender_addon.rig import skin_joints
    >>> skin_joints("walk.bvh")
    []
    """
    from pathlib import Path

    if Path(path).suffix.lower() not in (".gltf", ".glb"):
        return []
    from ..io.gltf import _load

    doc = _load(path)
    labels = doc.node_labels()
    out: list[str] = []
    for skin in doc.gltf.skins or []:
        for j in skin.joints or []:
            if isinstance(j, int) and 0 <= j < len(labels) and labels[j] not in out:
                out.append(labels[j])
    return out


def _vec(v: Any, n: int, default: Sequence[float]) -> tuple[float, ...]:
    if isinstance(v, (list, tuple)) and len(v) == n and all(isinstance(x, (int, float)) for x in v):
        return tuple(float(x) for x in v)
    return tuple(float(x) for x in default)


def rest_orientation(direction: Sequence[float] | np.ndarray) -> tuple[float, float, float, float]:
    r"""The rest orientation of a bone pointing along ``direction``: the shortest rotation taking
    +Y (a Blender bone's axis) to it.

    Parameters
    ----------
    direction : sequence of three float
        From the bone's head towards its tail (any length > 0).

    Returns
    -------
    (float, float, float, float)
        The unit quaternion ``w, x, y, z``.

    Notes
    -----
    With :math:`y = (0, 1, 0)` and :math:`d` the unit direction, the rotation is about
    :math:`y \times d` by the angle between them: :math:`q \propto (1 + y \cdot d,\; y \times d)`.
    Opposite to +Y (:math:`1 + y \cdot d < 10^{-9}`) the half turn about Z. Blender's rest matrix
    of the bone (``Bone.matrix_local``) is then :math:`T(H)` times this rotation: the add-on sets
    the edit bone's ``matrix`` to it, so the bone's roll is whatever that rotation implies.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.EditBone`` (``matrix``, ``roll``),
       https://docs.blender.org/api/current/bpy.types.EditBone.html

    Examples
    --------
    >>> from motioncurves.blender_addon.rig import rest_orientation
    >>> [round(x, 6) for x in rest_orientation((0, 0, 2))]  # +Y to +Z: a quarter turn about X
    [0.707107, 0.707107, 0.0, 0.0]
    """
    d = np.asarray(direction, float)
    d = d / np.linalg.norm(d)
    w = 1.0 + d[1]
    if w < 1e-9:
        return (0.0, 0.0, 0.0, 1.0)
    q = np.array([w, d[2], 0.0, -d[0]])  # (1 + y.d, y x d) with y x d = (d_z, 0, -d_x)
    q /= np.linalg.norm(q)
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]) + 0.0)  # (+ 0.0: no -0.0)


def _rest_frames(heads: Mapping[str, np.ndarray], children: Mapping[str, list[str]],
                 parents: Mapping[str, str | None],
                 ends: Mapping[str, list[np.ndarray]] | None = None) -> dict[str, tuple[np.ndarray, float]]:
    """Each bone's direction (unit) and length: towards its one child's head; with several, towards
    the mean of their heads; with none away from its head, towards its BVH end site(s) likewise;
    else its parent's direction (+Y for a root), half its parent's length. Children nearer than 2%
    of the skeleton's extent do not count."""
    pts = np.array(list(heads.values())) if heads else np.zeros((1, 3))
    extent = float(np.max(np.ptp(pts, axis=0))) if len(pts) > 1 else 1.0
    least = max(0.02 * extent, 1e-3)
    out: dict[str, tuple[np.ndarray, float]] = {}
    for name, h in heads.items():  # (parents first)
        kids = [v for v in (heads[c] - h for c in children.get(name, []) if c in heads) if np.linalg.norm(v) > least]
        if not kids:  # (a BVH end site where no child joint is away from the head)
            kids = [v for v in (ends or {}).get(name, []) if np.linalg.norm(v) > least]
        target = np.mean(kids, axis=0) if kids else None
        if target is not None and np.linalg.norm(target) > least:
            out[name] = (target / np.linalg.norm(target), float(np.linalg.norm(target)))
            continue
        up = parents.get(name)
        if up is not None and up in out:
            out[name] = (out[up][0], max(least, 0.5 * out[up][1]))
        else:
            out[name] = (np.array([0.0, 1.0, 0.0]), max(least, 0.1 * extent))
    return out


def _bvh_rig(clip: Clip, name: str, bvh: Mapping[str, Any]) -> Rig:
    from ..scene import METRES

    joints = [j for j in bvh.get("joints") or [] if isinstance(j, Mapping) and isinstance(j.get("name"), str)]
    unit = bvh.get("length_unit")
    s = METRES.get(str(unit).lower(), 1.0) if unit else 1.0
    notes: list[str] = []
    heads: dict[str, np.ndarray] = {}
    parents: dict[str, str | None] = {}
    children: dict[str, list[str]] = {}
    modes: dict[str, str] = {}
    for j in joints:
        jn = j["name"]
        parent = j.get("parent") if isinstance(j.get("parent"), str) else None
        if parent is not None and parent not in heads:
            notes.append(f"joint {jn!r}: its parent {parent!r} is not in the hierarchy (a root bone)")
            parent = None
        off = np.array(_vec(j.get("offset"), 3, (0, 0, 0))) * s
        heads[jn] = (heads[parent] if parent else np.zeros(3)) + off
        parents[jn] = parent
        if parent:
            children.setdefault(parent, []).append(jn)
        order = "".join(c[0].upper() for c in j.get("channels") or [] if isinstance(c, str)
                        and c[1:].lower() == "rotation")
        mode = blender_euler_mode(order) if order else "XYZ"
        if mode is None:
            notes.append(f"joint {jn!r}: the rotation order {order!r} repeats an axis, which no Blender Euler mode "
                         "holds; its rotation channels are kept as custom properties of the pose bone")
            mode = ""
        modes[jn] = mode
    from .bonespace import can_turn

    ends = {j["name"]: [np.array(_vec(e, 3, (0, 0, 0))) * s for e in j.get("end_sites") or []] for j in joints}
    frames = _rest_frames(heads, children, parents, ends)
    bones = []
    for jn in heads:
        direction, length = frames[jn]
        why = can_turn(clip, "bvh", jn, modes[jn])
        if why is not None and not np.allclose(direction, (0.0, 1.0, 0.0)):
            notes.append(f"joint {jn!r}: {why}, so its bone points +Y (its channels as they are)")
            direction = np.array([0.0, 1.0, 0.0])
        bones.append(Bone(jn, parents[jn], tuple(heads[jn].tolist()),  # type: ignore[arg-type]
                          tuple((heads[jn] + direction * length).tolist()), modes[jn],  # type: ignore[arg-type]
                          rest=rest_orientation(direction)))
    return Rig(name, "bvh", tuple(bones), tuple(notes))


#: a scale is uniform when its axes differ by at most this share of it (glTF files store 1 as
#: 0.99999988 and 1.00000012)
UNIFORM = 1e-5


def _uniform_scale(clip: Clip, node: str, static: Sequence[float]) -> bool:
    """Whether a joint's scale (its channels' keys, else the static rest scale) is uniform."""
    curves = [clip.channels.get(f"{node}.scale.{a}") for a in "xyz"]
    if all(c is None for c in curves):
        v = np.asarray(static, float)[None, :]
    else:
        times = np.unique(np.concatenate([[k.t for k in c.keys] for c in curves if c is not None]))
        v = np.stack([np.asarray(c(times), float) if c is not None else np.full(len(times), static[i])
                      for i, c in enumerate(curves)], axis=1)
    return bool(np.all(np.ptp(v, axis=1) <= UNIFORM * np.maximum(np.max(np.abs(v), axis=1), 1e-12)))


def _gltf_rig(clip: Clip, name: str, tree: Mapping[str, Any], joints: Sequence[str]) -> Rig | None:
    from ..scene import _decompose

    raw = [n for n in tree.get("nodes") or [] if isinstance(n, Mapping) and isinstance(n.get("name"), str)]
    by = {n["name"]: n for n in raw}
    parent_of: dict[str, str | None] = {n["name"]: None for n in raw}
    for node in raw:
        for c in node.get("children") or []:
            if c in parent_of and c != node["name"]:
                parent_of[c] = node["name"]
    wanted = [j for j in joints if j in by]
    if not wanted:
        return None
    keep: set[str] = set()
    for j in wanted:  # the joints and their ancestors (their transforms pose the joints)
        up: str | None = j
        while up is not None and up not in keep:
            keep.add(up)
            up = parent_of[up]
    order: list[str] = []

    def visit(n: str) -> None:
        order.append(n)
        for c in by[n].get("children") or []:
            if c in keep and c in by and parent_of.get(c) == n:
                visit(c)

    for top in [x["name"] for x in raw]:
        if top in keep and parent_of[top] is None:
            visit(top)
    animated: dict[str, set[str]] = {}
    for cname, ch in clip.channels.items():
        owner, _, path = cname.rpartition(".")
        if isinstance(ch, QuaternionCurve) and path == "rotation":
            animated.setdefault(owner, set()).add("rotation")
        else:
            node3, _, path3 = owner.rpartition(".")
            if path3 in ("translation", "scale") and path in ("x", "y", "z"):
                animated.setdefault(node3, set()).add(path3)
    heads: dict[str, np.ndarray] = {}
    statics: dict[str, tuple[Any, Any]] = {}
    offsets: dict[str, tuple[float, float, float]] = {}
    children: dict[str, list[str]] = {}
    notes: list[str] = []
    for n in order:
        rest = by[n]
        mat = rest.get("matrix")
        if isinstance(mat, list) and len(mat) == 16:
            t, r, s = _decompose(np.array(mat, float).reshape(4, 4).T)
        else:
            t = _vec(rest.get("translation"), 3, (0, 0, 0))
            r = _vec(rest.get("rotation"), 4, (0, 0, 0, 1))
            s = _vec(rest.get("scale"), 3, (1, 1, 1))
        moves = animated.get(n, set())
        p = parent_of[n]
        base = heads[p] if p else np.zeros(3)
        heads[n] = base + np.array(t)  # (an animated translation's rest value too: the location is the rest)
        offsets[n] = (float(t[0]), float(t[1]), float(t[2])) if "translation" in moves else (0.0, 0.0, 0.0)
        statics[n] = ((1.0, 0.0, 0.0, 0.0) if "rotation" in moves else (r[3], r[0], r[1], r[2]),
                      (1.0, 1.0, 1.0) if "scale" in moves else tuple(s))
        if p:
            children.setdefault(p, []).append(n)
    from .bonespace import _conjugator, can_turn

    frames = _rest_frames(heads, children, parent_of)
    bones = []
    for n in order:
        direction, length = frames[n]
        why = can_turn(clip, "gltf", n)
        if why is None and not _uniform_scale(clip, n, statics[n][1]):  # (a bone frame turns a scale's axes)
            why = "its scale is not uniform"
        if why is not None and not np.allclose(direction, (0.0, 1.0, 0.0)):
            notes.append(f"joint {n!r}: {why}, so its bone points +Y (its channels as they are)")
            direction = np.array([0.0, 1.0, 0.0])
        turn = rest_orientation(direction)
        w, x, y, z = statics[n][0]  # a static rotation in the bone's frame: a^-1 r a
        rx, ry, rz, rw = _conjugator(turn) @ np.array([x, y, z, w], float)
        bones.append(Bone(n, parent_of[n], tuple(heads[n].tolist()),  # type: ignore[arg-type]
                          tuple((heads[n] + direction * length).tolist()), "QUATERNION",  # type: ignore[arg-type]
                          rotation=(float(rw), float(rx), float(ry), float(rz)),
                          scale=tuple(float(x) for x in statics[n][1]), rest=turn,  # type: ignore[arg-type]
                          offset=offsets[n]))
    others = sorted({c.rpartition(".")[0].rpartition(".")[0] if not isinstance(ch, QuaternionCurve)
                     else c.rpartition(".")[0] for c, ch in clip.channels.items()} - set(order) - {""})
    if others:
        notes.append(f"nodes {', '.join(others[:5])}{'...' if len(others) > 5 else ''} are not joints of the skin: "
                     "imported as objects")
    return Rig(name, "gltf", tuple(bones), tuple(notes))


def rig_of(clip: Clip, name: str, joints: Sequence[str] = ()) -> Rig | None:
    """The armature a clip poses, or None for a clip of objects.

    Parameters
    ----------
    clip : Clip
        The clip: a BVH one (``meta["bvh"]["joints"]``), or a glTF one (``meta["gltf"]["skeleton"]``).
    name : str
        The armature's name.
    joints : sequence of str
        The glTF skin's joints (:func:`skin_joints`); a glTF clip without any is a clip of objects.

    Returns
    -------
    Rig or None
        The bones, parents first (for glTF the joints and their ancestors).

    Notes
    -----
    See the module docstring for the rest pose that keeps each channel as it is.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.PoseBone`` (``matrix_basis``, ``rotation_mode``),
       https://docs.blender.org/api/current/bpy.types.PoseBone.html
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Skins" and "Transformations",
       https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon.rig import rig_of
    >>> rig_of(mc.Clip({"ball.ty": mc.Curve([mc.Key(0, 1.0)])}), "clip") is None
    True
    """
    meta = clip.meta or {}
    bvh = meta.get("bvh")
    if isinstance(bvh, Mapping) and bvh.get("joints"):
        return _bvh_rig(clip, name, bvh)
    gl = meta.get("gltf")
    tree = gl.get("skeleton") if isinstance(gl, Mapping) else None
    if isinstance(tree, Mapping) and joints:
        return _gltf_rig(clip, name, tree, joints)
    return None


def bone_property(rig: Rig, channel: str, ch: Any) -> tuple[str, str, int] | None:
    """(bone, property, index) a channel of the rig drives: ``location``, ``rotation_euler`` (BVH
    ``Xrotation``...), ``rotation_quaternion`` (a glTF ``NODE.rotation``: index -1, the four
    components), ``scale``; None for a channel of no bone."""
    from ..scene import _PROPS, _split

    if isinstance(ch, QuaternionCurve):
        node, _, path = channel.rpartition(".")
        return (node, "rotation_quaternion", -1) if path == "rotation" and node in rig.names else None
    split = _split(channel)
    if split is None or split[0] not in rig.names:
        return None
    what, axis = _PROPS[split[1]]
    prop = {"translate": "location", "rotate": "rotation_euler", "scale": "scale"}.get(what)
    if prop is None:
        return None
    if prop == "rotation_euler" and (rig.source == "gltf" or not rig.bone(split[0]).rotation_mode):
        return None
    if not math.isfinite(axis):  # pragma: no cover
        return None
    return split[0], prop, axis

r"""A skeleton clip's channels re-expressed in the frames of bones that point at their children
(pure: no ``bpy``).

A bone of :func:`motioncurves.blender_addon.rig.rig_of` has the rest orientation :math:`A` (its
+Y towards its child, :func:`~motioncurves.blender_addon.rig.rest_orientation`) and Blender's rest
matrix :math:`T(H)\,A`. Blender poses a child as :math:`P_c = P_p\,R_p^{-1} R_c\,B_c` (rest
matrices :math:`R`, the pose bone's basis :math:`B`). The posed bone should be the joint's world
transform :math:`W_c = W_p L_c` turned by its rest orientation, :math:`P_c = W_c A_c`; with
:math:`R = T(H)\,A` that gives

.. math::

    B_c = A_c^{-1}\, T(H_p - H_c)\, L_c\, A_c .

* BVH, :math:`L = T(o + p)\,R` and :math:`H_c - H_p = o`: ``location`` is :math:`A^{-1} p` and the
  rotation :math:`A^{-1} R A`;
* glTF, :math:`L = T(t)\,R\,S` with a uniform :math:`S`: the head carries the node's rest
  translation :math:`\Delta` (animated or not, so that the rest pose is the skeleton's), so
  ``location`` is :math:`A^{-1}(t - \Delta)`, the rotation :math:`A^{-1} R A`, the scale as it is.

The position channels of a joint are keyed together (BVH, glTF samplers), linear or held, so their
combination is exact key by key. A glTF rotation (slerp or CUBICSPLINE) is conjugated key by key and
tangent by tangent, which is exact (conjugation is a linear isometry of quaternions, and commutes with
slerp and normalisation). BVH's Euler angles are not Euler angles about the same axes once
conjugated: they go through a rotation channel (:func:`motioncurves.euler.euler_to_rotation`,
within 1e-3°), are conjugated, and come back as the bone's Euler angles
(:func:`motioncurves.euler.quaternion_to_euler`, within 1e-4°), both measured on the dense grid.
:func:`from_bone_frames` is the way back (the export).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ..clip import Clip
from ..curve import Curve
from ..keys import Key
from ..quaternion import QuaternionCurve, QuaternionKey, quaternion_multiply

if TYPE_CHECKING:
    from .rig import Rig

__all__ = ["can_turn", "to_bone_frames", "from_bone_frames"]

_AXES = "XYZ"


def _position_names(source: str, joint: str) -> tuple[str, str, str]:
    """The names of a joint's three position channels (BVH ``J.Xposition``, glTF ``J.translation.x``)."""
    if source == "bvh":
        return tuple(f"{joint}.{a}position" for a in _AXES)  # type: ignore[return-value]
    return tuple(f"{joint}.translation.{a}" for a in "xyz")  # type: ignore[return-value]


def _rotation_names(joint: str) -> tuple[str, str, str]:
    """The names of a BVH joint's three rotation channels, about X, Y and Z."""
    return tuple(f"{joint}.{a}rotation" for a in _AXES)  # type: ignore[return-value]


def _xyzw(wxyz: Any) -> np.ndarray:
    w, x, y, z = (float(c) for c in wxyz)
    return np.array([x, y, z, w])


def _conjugator(rest: Any, inverse: bool = False) -> np.ndarray:
    r"""The 4 × 4 matrix :math:`M` with :math:`M q = a^{-1} q\, a` (``inverse``: :math:`a\, q\, a^{-1}`)
    on ``x, y, z, w`` components, :math:`a` the rest orientation ``w, x, y, z``."""
    a = _xyzw(rest)
    ai = a * [-1, -1, -1, 1]
    if inverse:
        a, ai = ai, a
    return np.stack([quaternion_multiply(quaternion_multiply(ai, e), a) for e in np.eye(4)], axis=1)


def _rotation_matrix(rest: Any) -> np.ndarray:
    x, y, z, w = _xyzw(rest)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _together(curves: list[Any]) -> str | None:
    """Why three position curves cannot be combined key by key (None: they can)."""
    if any(not isinstance(c, Curve) for c in curves):
        return "not all three of its position channels are there"
    first = curves[0]
    times = [k.t for k in first.keys]
    for c in curves:
        if [k.t for k in c.keys] != times:
            return "its position channels are keyed at different times"
        if any(k.interp not in ("linear", "constant") or k.v_in is not None for k in c.keys):
            return "its position channels are not linear or held"
        if c.pre != first.pre or c.post != first.post or c.inner_loop is not None:
            return "its position channels extrapolate differently"
    return None


def can_turn(clip: Clip, source: str, joint: str, rotation_mode: str = "XYZ") -> str | None:
    """Why a joint's bone cannot point at its child (its channels would not be re-expressed
    exactly or at all in the bone's frame), or None when it can.

    Parameters
    ----------
    clip : Clip
        The skeleton clip.
    source : {"bvh", "gltf"}
        Where the skeleton came from.
    joint : str
        The joint.
    rotation_mode : str, default "XYZ"
        The bone's Euler mode (BVH; empty where the file's order has none).

    Returns
    -------
    str or None
        The reason, or None.

    Notes
    -----
    Position channels combine key by key only when all three are there, keyed at the same times,
    linear or held, and extrapolate alike; BVH Euler angles need all three axes and a Blender
    Euler mode. A bone that cannot turn points +Y and keeps its channels as they are.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.PoseBone`` (``matrix_basis``) and ``bpy.types.Bone``
       (``matrix_local``), https://docs.blender.org/api/current/bpy.types.PoseBone.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon.bonespace import can_turn
    >>> clip = mc.Clip({"J.Xposition": mc.Curve([mc.Key(0, 1.0, "linear")])})
    >>> can_turn(clip, "bvh", "J")
    'not all three of its position channels are there'
    """
    pos = [clip.channels.get(n) for n in _position_names(source, joint)]
    if any(c is not None for c in pos):
        why = _together(pos)
        if why is not None:
            return why
    if source == "bvh":
        rot = [clip.channels.get(n) for n in _rotation_names(joint)]
        if any(c is not None for c in rot):
            if any(c is None for c in rot):
                return "it has fewer than three rotation channels"
            if not rotation_mode:
                return "its rotation order has no Blender Euler mode"
    return None


def _combined(curves: list[Curve], m: np.ndarray, before: np.ndarray, after: np.ndarray) -> list[Curve]:
    """The three curves as ``m (v - before) + after``, key by key."""
    values = np.stack([c.values for c in curves])  # (3, keys)
    out = m @ (values - before[:, None]) + after[:, None]
    return [c.with_keys([Key(k.t, float(v), k.interp) for k, v in zip(c.keys, row, strict=True)])
            for c, row in zip(curves, out, strict=True)]


def _conjugated(q: QuaternionCurve, m: np.ndarray) -> QuaternionCurve:
    def turn(v: Any) -> Any:
        return None if v is None else tuple(float(x) for x in m @ np.asarray(v, float))

    keys = tuple(QuaternionKey(k.t, turn(k.q), k.interp, turn(k.in_tangent), turn(k.out_tangent), k.meta)
                 for k in q.keys)
    return QuaternionCurve(keys, q.pre, q.post, q.meta)


def _euler_turned(curves: list[Curve], order: str, m: np.ndarray) -> tuple[list[Curve], float]:
    """Three Euler-angle curves (about X, Y, Z; degrees; composition ``order``) conjugated by
    ``m``: the curves and the rotation error (radians, both conversions measured)."""
    from ..euler import euler_to_rotation, quaternion_to_euler

    by_axis = dict(zip(_AXES, curves, strict=True))
    rotation, err, _at = euler_to_rotation([by_axis[a] for a in order], order, degrees=True)
    turned = _conjugated(rotation, m)
    # quaternion_to_euler names its orders by the axis acting first: the composition order reversed
    e = quaternion_to_euler(turned, order[::-1].lower())
    out = []
    for a, new in zip(_AXES, (e.x, e.y, e.z), strict=True):
        old = by_axis[a]
        out.append(new.replace(unit=old.unit or "degree", rotation_order=old.rotation_order, meta=old.meta))
    return out, float(err) + float(e.max_error)


def _turn(clip: Clip, bones: Mapping[str, Mapping[str, Any]], inverse: bool) -> tuple[Clip, float]:
    channels = dict(clip.channels)
    worst = 0.0
    for joint, b in bones.items():
        rest, source = b["rest"], b["source"]
        m3 = _rotation_matrix(rest)
        m3 = m3 if inverse else m3.T
        pos = [channels.get(n) for n in _position_names(source, joint)]
        if all(isinstance(c, Curve) for c in pos):
            names = _position_names(source, joint)
            delta, zero = np.asarray(b.get("offset") or (0.0, 0.0, 0.0), float), np.zeros(3)
            parts = (m3, zero, delta) if inverse else (m3, delta, zero)  # (A p' + delta; A^T (p - delta))
            for n, c in zip(names, _combined(pos, *parts), strict=True):  # type: ignore[arg-type]
                channels[n] = c
        if source == "bvh":
            rot = [channels.get(n) for n in _rotation_names(joint)]
            if all(isinstance(c, Curve) for c in rot):
                turned, err = _euler_turned(rot, b["order"], _conjugator(rest, inverse))  # type: ignore[arg-type]
                worst = max(worst, err)
                for n, c in zip(_rotation_names(joint), turned, strict=True):
                    channels[n] = c
        else:
            q = channels.get(f"{joint}.rotation")
            if isinstance(q, QuaternionCurve):
                channels[f"{joint}.rotation"] = _conjugated(q, _conjugator(rest, inverse))
    return Clip(channels, fps=clip.fps, time_unit=clip.time_unit, meta=clip.meta), worst


def to_bone_frames(clip: Clip, rig: Rig) -> tuple[Clip, dict[str, dict[str, Any]], float]:
    r"""The clip's channels of the rig's turned bones in those bones' frames (the module docstring).

    Parameters
    ----------
    clip : Clip
        The skeleton clip (:func:`motioncurves.blender_addon.rig.rig_of` made ``rig`` of it).
    rig : Rig
        The armature.

    Returns
    -------
    (Clip, dict, float)
        The clip to write as F-curves; per turned bone what :func:`from_bone_frames` needs
        (``rest`` ``w, x, y, z``, ``source``, ``order``: BVH's composition order, ``offset``: the
        glTF rest translation :math:`\Delta` the head carries); the largest
        rotation error of the BVH Euler conversions (radians, measured; 0 for glTF).

    Notes
    -----
    A bone is turned when its rest orientation is not the identity, or (glTF) its head carries an
    animated translation's rest value; see the module docstring for the maths.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.PoseBone`` (``matrix_basis``) and ``bpy.types.Bone``
       (``matrix_local``), https://docs.blender.org/api/current/bpy.types.PoseBone.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon import bonespace, rig
    >>> bvh = {"joints": [{"name": "A", "parent": None, "offset": [0, 0, 0], "channels": []},
    ...                   {"name": "B", "parent": "A", "offset": [0, 0, 5], "channels": []}]}
    >>> clip = mc.Clip({"x.tx": mc.Curve([mc.Key(0, 0.0)])}, meta={"bvh": bvh})
    >>> r = rig.rig_of(clip, "s")  # A points +Z at B, and B (no child) along its parent
    >>> sorted(bonespace.to_bone_frames(clip, r)[1]), [round(x, 6) for x in r.bone("B").rest]
    (['A', 'B'], [0.707107, 0.707107, 0.0, 0.0])
    """
    bones: dict[str, dict[str, Any]] = {}
    for b in rig.bones:
        if tuple(b.rest) == (1.0, 0.0, 0.0, 0.0) and not any(b.offset):
            continue
        order = b.rotation_mode[::-1] if rig.source == "bvh" and b.rotation_mode else ""
        bones[b.name] = {"rest": list(b.rest), "source": rig.source, "order": order, "offset": list(b.offset)}
    turned, worst = _turn(clip, bones, inverse=False)
    return turned, bones, worst


def from_bone_frames(clip: Clip, bones: Mapping[str, Mapping[str, Any]]) -> tuple[Clip, float]:
    r"""The way back of :func:`to_bone_frames` (the export of an armature it imported).

    Parameters
    ----------
    clip : Clip
        The clip read from the F-curves (channels named as the file's).
    bones : mapping
        What :func:`to_bone_frames` returned per bone (stored in the import's plan).

    Returns
    -------
    (Clip, float)
        The channels in the joints' own frames, and the largest rotation error of the Euler
        conversions (radians, measured).

    Notes
    -----
    The inverse maps: ``location`` :math:`A p' + \Delta`, rotation :math:`A R' A^{-1}`.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.PoseBone`` (``matrix_basis``) and ``bpy.types.Bone``
       (``matrix_local``), https://docs.blender.org/api/current/bpy.types.PoseBone.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.blender_addon import bonespace
    >>> bones = {"J": {"rest": [0.5 ** 0.5, 0.5 ** 0.5, 0, 0], "source": "bvh", "order": "ZYX", "offset": [0, 0, 0]}}
    >>> clip = mc.Clip({f"J.{a}position": mc.Curve([mc.Key(0, float(v), "linear")]) for a, v in zip("XYZ", (1, 2, 3))})
    >>> back, _ = bonespace.from_bone_frames(clip, bones)  # a quarter turn about X: (1, 2, 3) to (1, -3, 2)
    >>> [round(back[f"J.{a}position"](0.0), 9) for a in "XYZ"]
    [1.0, -3.0, 2.0]
    """
    return _turn(clip, bones, inverse=True)

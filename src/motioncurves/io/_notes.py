"""What each reader noticed and did not keep, as notes: :func:`motioncurves.io.read_clips` gathers
them here from what the readers record (a clip's ``meta``, a channel's ``meta``) into one list of
:class:`~motioncurves.errors.FormatError` values (not raised: each one line naming the file and,
where there is one, the channel, key and field), the list ``strict`` refuses.

By format: Maya (``.ma``, ``.anim``) the attributes not read and a Maya file cut short
(``meta["maya"]["notes"]``); glTF the animation channels not read (``KHR_animation_pointer``
targets, channels with no node: ``meta["gltf"]["skipped"]``); FBX the layers of a stack holding
curves that were not read (``meta["fbx"]["layers"]``: those holding curves) and the channels
whose counted repetitions read differently past the last one (a channel's
``meta["fbx"]["note"]``); USD the time-sampled attributes not read (of a type other than
``double``, ``float``, ``half``: ``xformOp:translate``, ``orient`` ...); Lottie what its reader
baked or did not read (``meta["lottie"]["notes"]``). BVH, CSV and motioncurves documents refuse
what they cannot read (an error), so they have no notes.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from typing import Any

from ..errors import FormatError

__all__ = ["notes_of"]

#: a Maya note's place: ``line L: node 'NODE': message`` (the file already stripped)
_MAYA_NODE = re.compile(r"line (\d+): node (['\"])(.*?)\2: (.*)", re.S)
#: a glTF reader's skipped entry: ``channel I (why)``
_GLTF_SKIPPED = re.compile(r"channel (\d+) \((.*)\)", re.S)
_GLTF_WHY = {
    "no node": "it targets no node (an extension's target, KHR_animation_pointer's: a material, camera or light "
               "property), which motioncurves does not read",
    "KHR_animation_pointer": "a KHR_animation_pointer target (a material, camera or light property), which "
                             "motioncurves does not read",
}


def notes_of(fmt: str, path: str | os.PathLike[str], clips: Mapping[str, Any],
             options: Mapping[str, Any]) -> list[FormatError]:
    """The notes of the clips ``fmt``'s reader made of ``path`` (with the reader's ``options``)."""
    file = os.fspath(path)
    get = _COLLECTORS.get(fmt)
    return [] if get is None else get(file, clips, options)


def _meta(obj: Any, *keys: str) -> Any:
    """``obj.meta[keys[0]][keys[1]]...``, or None where any is missing."""
    node: Any = getattr(obj, "meta", None)
    for k in keys:
        if not isinstance(node, Mapping):
            return None
        node = node.get(k)
    return node


def _maya(file: str, clips: Mapping[str, Any], options: Mapping[str, Any]) -> list[FormatError]:
    out: list[FormatError] = []
    for clip in clips.values():
        for note in _meta(clip, "maya", "notes") or []:
            text = str(note)
            text = text[len(file) + 2:] if text.startswith(f"{file}: ") else text
            m = _MAYA_NODE.fullmatch(text)
            if m:  # the animCurve node, as the strict error names it
                out.append(FormatError(f"line {m.group(1)}: {m.group(4)}", file=file, channel=m.group(3)))
            else:
                out.append(FormatError(text, file=file))
    return out


def _lottie(file: str, clips: Mapping[str, Any], options: Mapping[str, Any]) -> list[FormatError]:
    return [FormatError(str(n), file=file) for clip in clips.values() for n in _meta(clip, "lottie", "notes") or []]


def _gltf(file: str, clips: Mapping[str, Any], options: Mapping[str, Any]) -> list[FormatError]:
    out: list[FormatError] = []
    for name, clip in clips.items():
        ai = _meta(clip, "gltf", "animation")
        for s in _meta(clip, "gltf", "skipped") or []:
            m = _GLTF_SKIPPED.fullmatch(str(s))
            if m is None:
                out.append(FormatError(f"animation {name!r}: {s} not read", file=file))
                continue
            ci, why = m.group(1), m.group(2)
            out.append(FormatError(f"animation {name!r} channel {ci} not read: {_GLTF_WHY.get(why, why)}", file=file,
                                   field=f"animations[{ai}].channels[{ci}].target" if ai is not None else None))
    return out


def _fbx(file: str, clips: Mapping[str, Any], options: Mapping[str, Any]) -> list[FormatError]:
    out: list[FormatError] = []
    for clip in clips.values():
        read = _meta(clip, "fbx", "layer")
        rest = [str(n) for n in _meta(clip, "fbx", "layers") or [] if n != read]  # (the layers holding curves)
        if rest:
            out.append(FormatError(
                f"stack {_meta(clip, 'fbx', 'stack')!r}: only the animation layer {read!r} is read, not "
                f"{', '.join(repr(n) for n in rest)}, which hold{'s' if len(rest) == 1 else ''} curves too "
                "(read_fbx(path, layer=NAME) reads another)", file=file))
        for cname, ch in clip.channels.items():
            note = _meta(ch, "fbx", "note")
            if note:
                out.append(FormatError(str(note), file=file, channel=cname))
    return out


def _usd(file: str, clips: Mapping[str, Any], options: Mapping[str, Any]) -> list[FormatError]:
    """The attributes with time samples :func:`~motioncurves.io.usd.read_usd` did not make a
    channel of (their type is not a scalar it reads), under the prims it read."""
    from .usd import _SCALAR_TYPES, _pxr, _under

    clip = next(iter(clips.values()), None)
    if clip is None:
        return []
    Usd, _, _ = _pxr(file)
    prims = options.get("prims")
    prim_list = None if prims is None else [str(x) for x in ([prims] if isinstance(prims, str) else prims)]
    stage = Usd.Stage.Open(file, Usd.Stage.LoadNone)
    if stage is None:  # (read_usd opened it a moment ago)
        return []
    out: list[FormatError] = []
    have = clip.channels
    for prim in stage.TraverseAll():
        ppath = str(prim.GetPath())
        if not _under(ppath, prim_list):
            continue
        for attr in prim.GetAttributes():
            name = f"{ppath}.{attr.GetName()}"
            if name in have or attr.GetNumTimeSamples() == 0:
                continue
            ty = str(attr.GetTypeName())
            why = "" if ty in _SCALAR_TYPES else ": motioncurves reads spline-valued attributes and time-sampled " \
                f"{', '.join(_SCALAR_TYPES)} ones"
            out.append(FormatError(f"time samples of type {ty} not read{why}", file=file,
                                   channel=name))
    return out


_COLLECTORS = {"maya": _maya, "lottie": _lottie, "gltf": _gltf, "fbx": _fbx, "usd": _usd}

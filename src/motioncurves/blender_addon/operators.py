"""The add-on's operators (run inside Blender; imported by the extension's ``register()``).

* ``bpy.ops.import_anim.motioncurves(filepath=...)`` (File > Import > motioncurves): any file
  motioncurves reads (its own .json, USD .usda/.usdc/.usd with ``pxr``, Maya .anim/.ma, Lottie
  .json, glTF, BVH, CSV, FBX), the format told by the extension (and a .json file's content). One
  action per object of the clip, named after it (a slot of it on Blender 4.4+; a light's or
  camera's data in a second slot), assigned to the object of that name, created where none exists
  (a light, a camera, an armature for a skeleton clip: BVH or a glTF skin, else an empty); no
  active object or selection is needed (background mode works). The scene's fps follows the clip's unless
  ``use_clip_fps=False``. What an F-curve cannot hold exactly is reported (WARNING, with the
  measured error) in Blender's info area.
* ``bpy.ops.export_anim.motioncurves(filepath=...)`` (File > Export > motioncurves): the actions
  of the animated objects (or of the selected ones) as one clip, written in the format of the
  extension; channels named and scaled back by the plan the import stored on each action.
* ``bpy.ops.anim.motioncurves_edit()``: the motioncurves editor (a server on 127.0.0.1 with a
  secret token, as ``motioncurves edit``) on the active object's action, in a thread of Blender;
  what the editor saves is applied to the action live (a ``bpy.app.timers`` poll of the file,
  :func:`editor_poll`), or by ``bpy.ops.anim.motioncurves_reload(object=NAME)``.

The functions :func:`import_file`, :func:`export_file`, :func:`open_editor` and
:func:`reload_from_editor` do the work and return what they did (scripts and tests call them).
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import bpy  # type: ignore[import-not-found]
from bpy.props import BoolProperty, StringProperty  # type: ignore[import-not-found]
from bpy_extras.io_utils import ExportHelper, ImportHelper  # type: ignore[import-not-found]

from .. import blender as bridge
from ..errors import FormatError, MissingExtra
from . import mapping
from .mapping import report_lines

__all__ = ["Imported", "import_file", "export_file", "open_editor", "reload_from_editor", "register", "unregister",
           "report_lines", "ensure_pxr", "EDITOR_SESSIONS", "NotInBlender"]

class NotInBlender(ImportError):
    """A feature that needs what this Blender's Python lacks (one line, shown in the info area)."""


#: Relative tolerance (of a channel's range) above which an import says an F-curve is not exact.
REPORT_RELATIVE = 1e-6


def ensure_pxr() -> bool:
    """Make Blender's own USD Python bindings (``pxr``, shipped in Blender's Python) importable;
    whether ``pxr`` imports. The ``bpy`` module from PyPI ships them without putting them on
    ``sys.path``."""
    try:
        import pxr  # type: ignore[import-not-found]  # noqa: F401

        return True
    except ImportError:
        pass
    v = f"python{sys.version_info.major}.{sys.version_info.minor}"
    for base in (bpy.utils.resource_path("LOCAL"), bpy.utils.resource_path("SYSTEM")):
        if not base:
            continue
        for sub in (("python", "lib", v, "site-packages"), ("python", "lib", "site-packages")):
            p = os.path.join(base, *sub)
            if os.path.isdir(os.path.join(p, "pxr")) and p not in sys.path:
                sys.path.append(p)
    try:
        import pxr  # noqa: F401

        return True
    except ImportError:
        return False


@dataclass
class Imported:
    """What :func:`import_file` did: actions by object name, objects created, the plan's reports."""

    actions: dict[str, Any] = field(default_factory=dict)
    created: list[str] = field(default_factory=list)
    reports: dict[str, dict[str, Any]] = field(default_factory=dict)
    lines: list[tuple[str, str]] = field(default_factory=list)
    clip: Any = None


def _set_fps(scene: Any, fps: float) -> None:
    n = max(1, int(round(fps)))
    scene.render.fps = n
    scene.render.fps_base = n / fps


_DATA = {"LIGHT": lambda name: bpy.data.lights.new(name, "POINT"),
         "CAMERA": lambda name: bpy.data.cameras.new(name),
         "ARMATURE": lambda name: bpy.data.armatures.new(name)}


def _object(name: str, scene: Any, created: list[str], kind: str = "EMPTY") -> Any:
    ob = bpy.data.objects.get(name)
    if ob is None or (kind == "ARMATURE" and ob.type != "ARMATURE"):
        data = _DATA[kind](name) if kind in _DATA else None
        ob = bpy.data.objects.new(name, data)
        scene.collection.objects.link(ob)
        created.append(ob.name)
    return ob


def _build_rig(ob: Any, rig: Any, lines: list[tuple[str, str]]) -> None:
    """Give the armature ``ob`` the rig's bones that it lacks (edit mode: head, the rest orientation
    :math:`A` of :mod:`.bonespace`, which points the bone at its child, and the length), and say
    where an existing bone's rest orientation is not the rig's (the channels then act in another
    frame)."""
    from mathutils import Matrix, Quaternion, Vector  # type: ignore[import-not-found]

    have = {b.name for b in ob.data.bones}
    for b in ob.data.bones:
        if b.name in rig.names:
            want = Quaternion(rig.bone(b.name).rest)
            if b.matrix_local.to_quaternion().rotation_difference(want).angle > 1e-4:
                lines.append(("WARNING", f"bone {b.name!r} of {ob.name!r} has a rest orientation other than the "
                                         "clip's skeleton's: the channels act in that bone's frame, so the pose is "
                                         "not the file's skeleton"))
    missing = [b for b in rig.bones if b.name not in have]
    if not missing:
        return
    view_layer = bpy.context.view_layer
    if ob.name not in bpy.context.scene.collection.all_objects:
        bpy.context.scene.collection.objects.link(ob)
    view_layer.update()
    previous = view_layer.objects.active
    view_layer.objects.active = ob
    bpy.ops.object.mode_set(mode="EDIT")
    try:
        edit = ob.data.edit_bones
        for b in missing:
            eb = edit.new(b.name)
            eb.head, eb.tail = Vector(b.head), Vector(b.tail)
            length = eb.length
            eb.matrix = Matrix.Translation(Vector(b.head)) @ Quaternion(b.rest).to_matrix().to_4x4()
            eb.length = length
            eb.use_connect = False
        for b in missing:
            if b.parent is not None and b.parent in edit:
                edit[b.name].parent = edit[b.parent]
    finally:
        bpy.ops.object.mode_set(mode="OBJECT")
        view_layer.objects.active = previous
    for b in missing:
        pb = ob.pose.bones[b.name]
        pb.rotation_mode = b.rotation_mode or "XYZ"
        pb.location, pb.rotation_quaternion, pb.scale = b.location, b.rotation, b.scale


def _set_property(ob: Any, path: str, value: float) -> None:
    """Create the custom property of a data path (``["NAME"]`` or ``pose.bones["B"]["NAME"]``)."""
    from .rig import bone_of_path

    owner = ob
    if path.startswith("pose.bones["):
        head, _, rest = path.partition("][")
        found = bone_of_path(head + "].x")
        if found is None or found[0] not in ob.pose.bones:
            return
        owner, path = ob.pose.bones[found[0]], "[" + rest
    name = mapping._unescape(path[2:-2])
    if name not in owner.keys():
        owner[name] = value


def _write_planned(ob: Any, obj_name: str, planned: Any, action: Any, lines: list[tuple[str, str]]) -> None:
    """Write the plan's F-curves of one object into ``action``: the object's in its slot, its light's
    or camera's in a slot of that data block (Blender 4.4+; a second action before), and the
    rotation modes of the object and its bones."""
    if obj_name in planned.rotation_modes:
        ob.rotation_mode = planned.rotation_modes[obj_name]
    for prop, value in planned.properties.get(obj_name, {}).items():
        _set_property(ob, prop, value)
    if ob.type == "ARMATURE":
        for bone, mode in planned.bone_modes.items():
            pb = ob.pose.bones.get(bone)
            if pb is None:
                continue
            if mode and pb.rotation_mode != mode:
                was = pb.rotation_mode
                pb.rotation_mode = mode
                lines.append(("INFO", f"bone {bone!r}: rotation_mode {was} set to {mode} (the clip's "
                                          f"{'quaternion' if mode == 'QUATERNION' else 'Euler order'})"))
    by_id: dict[str, list[Any]] = {}
    for target, data in planned.fcurves[obj_name]:
        by_id.setdefault(target.id_type, []).append((target, data))
    for id_type, rows in by_id.items():
        owner = ob if id_type == "OBJECT" else ob.data
        if id_type != "OBJECT" and (owner is None or owner.id_type != id_type):
            lines.append(("WARNING", f"{obj_name}: is not a {id_type.lower()}: {len(rows)} F-curve(s) not written"))
            continue
        oad = owner.animation_data or owner.animation_data_create()
        act = action
        if id_type != "OBJECT" and not hasattr(action, "slots"):  # Blender before 4.4: an action per data block
            act = bpy.data.actions.new(f"{action.name}.data")
            act[mapping.PLAN_PROPERTY] = action[mapping.PLAN_PROPERTY]
        if oad.action is not act:
            oad.action = act
        fcurves, slot = bridge._fcurve_collection(act, id_type=id_type, slot_name=owner.name)
        if slot is not None and oad.action_slot != slot:
            oad.action_slot = slot
        for target, data in rows:
            bridge._write_fcurve(fcurves, target.data_path, target.index, data)


def import_clip(clip: Any, name: str, *, scene: Any = None, use_clip_fps: bool = True,
                measure: bool = True, joints: Iterable[str] = ()) -> Imported:
    """Import a clip into the scene (see the module docstring); ``name``: the object of channels
    named without an object, and the armature of a skeleton clip (BVH, or glTF with the skin's
    ``joints``)."""
    from .rig import rig_of

    scene = scene or bpy.context.scene
    rig = rig_of(clip, name, list(joints))
    lines: list[tuple[str, str]] = []
    existing = {o.name: o.type for o in bpy.data.objects}
    if rig is not None:
        arm = _object(name, scene, [], "ARMATURE")
        if arm.name != name:
            rig = type(rig)(arm.name, rig.source, rig.bones, rig.notes)
        existing[arm.name] = "ARMATURE"
    planned = mapping.plan_import(clip, name, measure=measure, rig=rig, existing=existing)
    result = Imported(reports=dict(planned.reports), clip=clip)
    for obj_name in planned.fcurves:
        kind = planned.object_types.get(obj_name, "EMPTY")
        ob = _object(obj_name, scene, result.created, kind)
        if kind == "ARMATURE" and rig is not None:
            if obj_name not in result.created and not ob.data.bones:
                result.created.append(ob.name)
            if ob.name in result.created:
                ob.rotation_euler = (1.5707963267948966, 0.0, 0.0)  # the file's Y up as Blender's Z up
            _build_rig(ob, rig, lines)
            planned.plans[obj_name]["rig"] = {"source": rig.source,  # type: ignore[index]
                                              "modes": {b.name: b.rotation_mode for b in rig.bones}}
        action = bpy.data.actions.new(obj_name)
        action[mapping.PLAN_PROPERTY] = json.dumps(planned.plans[obj_name])
        _write_planned(ob, obj_name, planned, action, lines)
        result.actions[obj_name] = action
    if use_clip_fps:
        _set_fps(scene, clip.fps)
    lo, hi = _frame_range(clip)
    if lo is not None and hi is not None:
        scene.frame_start, scene.frame_end = int(lo), max(int(hi), int(lo) + 1)
    result.lines = lines + report_lines(planned.reports, planned.notes)
    return result


def _frame_range(clip: Any) -> tuple[float | None, float | None]:
    import math

    try:
        from ..analysis import key_range

        lo, hi = key_range(clip)
    except Exception:
        return None, None
    per = clip.fps if clip.time_unit == "second" else 1.0
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return None, None
    return math.floor(lo * per), math.ceil(hi * per)


def read_clip(filepath: str, clip_name: str = "") -> tuple[Any, list[tuple[str, str]]]:
    """The clip of a file (the first of several, with an INFO line naming the others), and a
    WARNING line per note of the reader (what it did not keep: the lines ``motioncurves convert``
    prints, :func:`motioncurves.io.note_lines`)."""
    from .. import io as mcio

    suffix = Path(filepath).suffix.lower()
    if suffix in (".usd", ".usda", ".usdc") and not ensure_pxr():
        raise NotInBlender("reading USD in Blender needs pxr (Blender's own USD Python bindings), which cannot "
                           "be imported in this Blender")
    clips = mcio.read_clips(filepath)
    name, clip = mcio.pick_clip(clips, clip_name or None, filepath)
    lines: list[tuple[str, str]] = [("WARNING", line) for line in mcio.note_lines(clips.notes)]
    if not clip_name and len(clips) > 1:
        lines.append(("INFO", f"{filepath} holds {len(clips)} clips ({', '.join(clips)}); imported {name!r}"))
    return clip, lines


def import_file(filepath: str, *, use_clip_fps: bool = True, clip_name: str = "", scene: Any = None) -> Imported:
    """Read ``filepath`` and import its clip (:func:`import_clip`)."""
    from .rig import skin_joints

    clip, lines = read_clip(filepath, clip_name)
    result = import_clip(clip, Path(filepath).stem, scene=scene, use_clip_fps=use_clip_fps,
                         joints=skin_joints(filepath))
    result.lines = lines + result.lines
    return result


FcurveRows = list[tuple[str, int, dict[str, Any], str, str]]


def _rotation_mode(owner: Any, data_path: str) -> str:
    """The ``rotation_mode`` of the object or pose bone an F-curve animates ("" for other data)."""
    from .rig import bone_of_path

    bone = bone_of_path(data_path)
    if bone is not None:
        pose = getattr(owner, "pose", None)
        pb = pose.bones.get(bone[0]) if pose is not None else None
        return str(pb.rotation_mode) if pb is not None else ""
    return str(getattr(owner, "rotation_mode", "") or "")


def _objects_data(objects: Iterable[Any], bake: bool = True) -> dict[str, tuple[Any, FcurveRows]]:
    out: dict[str, tuple[Any, FcurveRows]] = {}
    for ob in objects:
        owners = [(ob, "OBJECT")]
        data = getattr(ob, "data", None)
        if data is not None and getattr(data, "id_type", None) in ("LIGHT", "CAMERA"):
            owners.append((data, data.id_type))
        actions = [o.animation_data.action for o, _ in owners if o.animation_data and o.animation_data.action]
        if not actions:
            continue
        plan_text = actions[0].get(mapping.PLAN_PROPERTY)
        plan = json.loads(plan_text) if isinstance(plan_text, str) else None
        fcs: FcurveRows = []
        for owner, id_type in owners:
            oad = owner.animation_data
            act = oad.action if oad else None
            if act is None:
                continue
            slot = getattr(oad, "action_slot", None)
            if slot is None and len(getattr(act, "slots", ())):
                continue  # the action animates other data blocks, none of this one's
            fr = getattr(act, "frame_range", None)
            rng = (float(fr[0]), float(fr[1])) if (bake and fr is not None) else None
            for _ident, fcurves in bridge._channelbags(act, slot):
                for fc in fcurves:
                    fcs.append((fc.data_path, int(fc.array_index), bridge._fcurve_data(fc, rng), id_type,
                                _rotation_mode(owner, fc.data_path)))
        out[ob.name] = (plan, fcs)
    return out


def clip_of_objects(objects: Iterable[Any], scene: Any = None) -> tuple[Any, dict[str, list[str]]]:
    """The clip of the objects' actions (:func:`motioncurves.blender_addon.mapping.clip_from_objects`)."""
    scene = scene or bpy.context.scene
    fps = scene.render.fps / scene.render.fps_base
    data = _objects_data(objects)
    if not data:
        raise FormatError("no animated object to export (no object has an action)")
    return mapping.clip_from_objects(data, fps)


def export_file(filepath: str, *, selected_only: bool = False, scene: Any = None) -> tuple[Any, Any]:
    """Write the animated objects' actions (or the selected objects') to ``filepath`` in the format
    of its extension; returns the clip and the writer's report (None for our JSON)."""
    from .. import io as mcio

    scene = scene or bpy.context.scene
    objects = [o for o in (bpy.context.selected_objects if selected_only else scene.objects)]
    clip, _notes = clip_of_objects(objects, scene)
    if Path(filepath).suffix.lower() in (".usd", ".usda", ".usdc") and not ensure_pxr():
        raise NotInBlender("writing USD in Blender needs pxr (Blender's own USD Python bindings), which cannot "
                           "be imported in this Blender")
    report = mcio.write_any(clip, filepath)
    return clip, report


# -------------------------------------------------------------------------------------------------
# the editor
# -------------------------------------------------------------------------------------------------


@dataclass
class EditorSession:
    """A running editor on one object's action: the file it edits, its URL, the server thread."""

    object_name: str
    path: Path
    url: str
    server: Any
    token: str
    #: the file's modification time (ns) when last saved or applied
    mtime: int = 0
    #: the live-reload timer function (None: Reload from editor only)
    poll: Any = None
    #: how many times the saved file was applied to the action
    reloads: int = 0

    def stop(self) -> None:
        if self.poll is not None and bpy.app.timers.is_registered(self.poll):
            bpy.app.timers.unregister(self.poll)
        self.poll = None
        self.server.stop()


#: The running editors, by object name.
EDITOR_SESSIONS: dict[str, EditorSession] = {}


def open_editor(ob: Any, *, open_browser: bool = True, folder: str | None = None, live: bool = True) -> EditorSession:
    """Start the editor on ``ob``'s action (written to a motioncurves file first) in a thread;
    with ``live``, what the editor saves is applied to the action as it is saved
    (:func:`editor_poll`, a ``bpy.app.timers`` function), else by Reload from editor.

    Raises
    ------
    NotInBlender
        When the editor's dependencies (starlette, uvicorn, websockets) cannot be imported.
    """
    from ..editor import require_extra

    try:
        require_extra()
    except MissingExtra as e:
        raise NotInBlender(f"the motioncurves editor needs {e.name} in Blender's Python: build the extension "
                           "where motioncurves[editor] is installed, or export the action and run `motioncurves "
                           "edit FILE` outside Blender") from e
    import secrets

    from ..editor.server import ServerThread, bind, create_app, url_for
    from ..editor.session import EditorSession as Session
    from ..format import save

    old = EDITOR_SESSIONS.pop(ob.name, None)
    if old is not None:
        old.stop()
    clip, _ = clip_of_objects([ob])
    where = Path(folder or tempfile.mkdtemp(prefix="motioncurves-blender-"))
    path = where / f"{bpy.path.clean_name(ob.name)}.json"
    save(clip, path)
    session = Session(path)
    sock = bind(0)
    token = secrets.token_urlsafe(32)
    port = sock.getsockname()[1]
    app = create_app(session, token, port=port)
    server = ServerThread(app, sock).start()
    url = url_for(port, token)
    running = EditorSession(ob.name, path, url, server, token, mtime=path.stat().st_mtime_ns)
    EDITOR_SESSIONS[ob.name] = running
    if live:
        running.poll = editor_poll(ob.name)
        bpy.app.timers.register(running.poll, first_interval=POLL_SECONDS, persistent=True)
    if open_browser and not bpy.app.background:
        import webbrowser

        from ..editor.server import redirect_file

        webbrowser.open(redirect_file(url).as_uri())
    return running


def _rig_of_plan(ob: Any, plan: Any) -> Any:
    """The rig an armature's action was imported with (its plan's ``rig``: source and bone modes)."""
    from .rig import Bone, Rig

    rec = plan.get("rig") if isinstance(plan, dict) else None
    if ob.type != "ARMATURE" or not isinstance(rec, dict):
        return None
    modes = rec.get("modes") or {}
    return Rig(ob.name, str(rec.get("source", "bvh")),
               tuple(Bone(n, None, (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), str(m)) for n, m in modes.items()))


def reload_from_editor(ob: Any) -> Imported:
    """Apply what the editor saved (its file) back to ``ob``'s action: the F-curves are rewritten
    from the saved clip through the same plan as an import (the object's, its light's or camera's,
    its pose bones'); F-curves the saved clip no longer has are removed."""
    from ..format import load

    running = EDITOR_SESSIONS.get(ob.name)
    if running is None:
        raise FormatError(f"no motioncurves editor is running on {ob.name!r} (Open in motioncurves editor first)")
    try:
        running.mtime = running.path.stat().st_mtime_ns
    except OSError:
        pass
    clip = load(running.path)
    actions = [o.animation_data.action for o in (ob, ob.data) if o is not None
               and getattr(o, "animation_data", None) is not None and o.animation_data.action is not None]
    if not actions:
        raise FormatError(f"{ob.name!r} has no action any more")
    action = actions[0]
    old = action.get(mapping.PLAN_PROPERTY)
    old_plan = json.loads(old) if isinstance(old, str) else {}
    rig = _rig_of_plan(ob, old_plan)
    existing = {o.name: o.type for o in bpy.data.objects}
    planned = mapping.plan_import(clip, ob.name, rig=rig, existing=existing)
    result = Imported(reports=dict(planned.reports), clip=clip)
    wanted = {(t.id_type, t.data_path, t.index) for fcs in planned.fcurves.values() for t, _ in fcs}
    owners = [(ob, "OBJECT")]
    if getattr(ob, "data", None) is not None and getattr(ob.data, "id_type", None) in ("LIGHT", "CAMERA"):
        owners.append((ob.data, ob.data.id_type))
    for owner, id_type in owners:
        oad = owner.animation_data
        if oad is None or oad.action is None:
            continue
        for _ident, fcurves in bridge._channelbags(oad.action, getattr(oad, "action_slot", None)):
            for fc in list(fcurves):
                if (id_type, fc.data_path, fc.array_index) not in wanted:
                    fcurves.remove(fc)
    for obj_name in planned.fcurves:
        if obj_name != ob.name:
            result.lines.append(("WARNING", f"channels of {obj_name!r} in the editor's file are not applied to "
                                            f"{ob.name!r}"))
            continue
        plan = dict(planned.plans[obj_name])
        if "rig" in old_plan:
            plan["rig"] = old_plan["rig"]
        action[mapping.PLAN_PROPERTY] = json.dumps(plan)
        _write_planned(ob, obj_name, planned, action, result.lines)
    result.actions[ob.name] = action
    result.lines += report_lines(planned.reports, planned.notes)
    running.reloads += 1
    return result


#: Seconds between two looks at an editor's file (live reload).
POLL_SECONDS = 0.5


def editor_poll(object_name: str) -> Callable[[], float | None]:
    """The ``bpy.app.timers`` function of an editor's live reload: it looks at the editor's file
    every :data:`POLL_SECONDS` and, when its modification time changed (the editor saved), runs
    ``bpy.ops.anim.motioncurves_reload(object=NAME)`` (its lines in the info area). It stops
    (returns None) once the editor is closed or the object is gone."""

    def poll() -> float | None:
        running = EDITOR_SESSIONS.get(object_name)
        if running is None or running.poll is not poll or bpy.data.objects.get(object_name) is None:
            return None
        try:
            mtime = running.path.stat().st_mtime_ns
        except OSError:
            return POLL_SECONDS
        if mtime != running.mtime:
            running.mtime = mtime
            try:
                bpy.ops.anim.motioncurves_reload(object=object_name)
            except RuntimeError as e:  # the operator reported an error (in the info area)
                print(f"motioncurves: reload of {object_name!r} failed: {str(e).splitlines()[0]}")
        return POLL_SECONDS

    return poll


# -------------------------------------------------------------------------------------------------
# operators
# -------------------------------------------------------------------------------------------------

_FILTER = "*.json;*.mc;*.usda;*.usdc;*.usd;*.anim;*.ma;*.gltf;*.glb;*.bvh;*.csv;*.fbx"


def _run(op: Any, work: Callable[[], Any]) -> Any:
    """Run ``work``; a user error is reported in one line (no traceback) and cancels."""
    try:
        return work()
    except (FormatError, ImportError, OSError, ValueError) as e:
        op.report({"ERROR"}, str(e).splitlines()[0] if str(e) else type(e).__name__)
        return None
    except Exception as e:  # a bug of ours: one line here, the traceback on the console
        import traceback

        traceback.print_exc()
        op.report({"ERROR"}, f"motioncurves: internal error ({type(e).__name__}: {e}); the traceback is on the "
                             "console")
        return None


class IMPORT_ANIM_OT_motioncurves(bpy.types.Operator, ImportHelper):  # type: ignore[misc]
    """Import animation curves with motioncurves (its .json, USD, Maya .anim/.ma, Lottie, glTF, BVH, CSV, FBX)"""

    bl_idname = "import_anim.motioncurves"
    bl_label = "Import motioncurves"
    bl_options = {"REGISTER", "UNDO", "PRESET"}

    filter_glob: StringProperty(default=_FILTER, options={"HIDDEN"})  # type: ignore[valid-type]
    use_clip_fps: BoolProperty(name="Scene fps from the clip", default=True,  # type: ignore[valid-type]
                               description="Set the scene's frame rate to the clip's")
    clip_name: StringProperty(name="Clip", default="",  # type: ignore[valid-type]
                              description="The clip to import from a file holding several (default: the first)")

    def execute(self, context: Any) -> set[str]:
        result = _run(self, lambda: import_file(self.filepath, use_clip_fps=self.use_clip_fps,
                                                clip_name=self.clip_name, scene=context.scene))
        if result is None:
            return {"CANCELLED"}
        for level, line in result.lines:
            self.report({level}, line)
        self.report({"INFO"}, f"motioncurves: imported {len(result.actions)} action(s) from {Path(self.filepath).name}")
        return {"FINISHED"}


class EXPORT_ANIM_OT_motioncurves(bpy.types.Operator, ExportHelper):  # type: ignore[misc]
    """Export the animated objects' actions with motioncurves (format from the extension)"""

    bl_idname = "export_anim.motioncurves"
    bl_label = "Export motioncurves"
    filename_ext = ".json"
    check_extension = False
    filter_glob: StringProperty(default=_FILTER, options={"HIDDEN"})  # type: ignore[valid-type]
    selected_only: BoolProperty(name="Selected objects only", default=False)  # type: ignore[valid-type]

    def execute(self, context: Any) -> set[str]:
        out = _run(self, lambda: export_file(self.filepath, selected_only=self.selected_only, scene=context.scene))
        if out is None:
            return {"CANCELLED"}
        clip, report = out
        if isinstance(report, dict):
            for name, r in report.items():
                if isinstance(r, dict) and r.get("notes"):
                    self.report({"WARNING" if any("over" in n for n in r["notes"]) else "INFO"},
                                f"{name}: " + "; ".join(r["notes"]))
        self.report({"INFO"}, f"motioncurves: wrote {len(clip.names)} channel(s) to {Path(self.filepath).name}")
        return {"FINISHED"}


class ANIM_OT_motioncurves_edit(bpy.types.Operator):  # type: ignore[misc]
    """Open the active object's action in the motioncurves editor (a local server on 127.0.0.1)"""

    bl_idname = "anim.motioncurves_edit"
    bl_label = "Open in motioncurves editor"

    @classmethod
    def poll(cls, context: Any) -> bool:
        ob = context.active_object
        return ob is not None and any(o is not None and getattr(o, "animation_data", None) is not None
                                      and o.animation_data.action is not None for o in (ob, ob.data))

    def execute(self, context: Any) -> set[str]:
        running = _run(self, lambda: open_editor(context.active_object))
        if running is None:
            return {"CANCELLED"}
        self.report({"INFO"}, f"motioncurves editor on {running.object_name}: {running.url.split('#')[0]} "
                              f"(editing {running.path}; what you save there is applied here as you save)")
        return {"FINISHED"}


class ANIM_OT_motioncurves_reload(bpy.types.Operator):  # type: ignore[misc]
    """Apply the edits saved in the motioncurves editor to the active object's action"""

    bl_idname = "anim.motioncurves_reload"
    bl_label = "Reload from motioncurves editor"
    bl_options = {"REGISTER", "UNDO"}

    object: StringProperty(name="Object", default="",  # type: ignore[valid-type]
                           description="The object whose editor to apply (default: the active object)")

    @classmethod
    def poll(cls, context: Any) -> bool:
        ob = context.active_object
        return bool(EDITOR_SESSIONS) if ob is None else (ob.name in EDITOR_SESSIONS or bool(EDITOR_SESSIONS))

    def execute(self, context: Any) -> set[str]:
        ob = bpy.data.objects.get(self.object) if self.object else context.active_object
        if ob is None:
            self.report({"ERROR"}, f"no object {self.object!r}" if self.object else "no active object")
            return {"CANCELLED"}
        result = _run(self, lambda: reload_from_editor(ob))
        if result is None:
            return {"CANCELLED"}
        for level, line in result.lines:
            self.report({level}, line)
        self.report({"INFO"}, f"motioncurves: applied the editor's save to {ob.name}")
        return {"FINISHED"}


def _menu_import(self: Any, context: Any) -> None:
    self.layout.operator(IMPORT_ANIM_OT_motioncurves.bl_idname, text="motioncurves")


def _menu_export(self: Any, context: Any) -> None:
    self.layout.operator(EXPORT_ANIM_OT_motioncurves.bl_idname, text="motioncurves")


def _menu_edit(self: Any, context: Any) -> None:
    self.layout.separator()
    self.layout.operator(ANIM_OT_motioncurves_edit.bl_idname)
    self.layout.operator(ANIM_OT_motioncurves_reload.bl_idname)


CLASSES = (IMPORT_ANIM_OT_motioncurves, EXPORT_ANIM_OT_motioncurves, ANIM_OT_motioncurves_edit,
           ANIM_OT_motioncurves_reload)
_MENUS = (("TOPBAR_MT_file_import", _menu_import), ("TOPBAR_MT_file_export", _menu_export),
          ("GRAPH_MT_channel", _menu_edit), ("DOPESHEET_MT_channel", _menu_edit))


def register() -> None:
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    for menu, fn in _MENUS:
        m = getattr(bpy.types, menu, None)
        if m is not None:
            m.append(fn)


def unregister() -> None:
    for running in list(EDITOR_SESSIONS.values()):
        running.stop()
    EDITOR_SESSIONS.clear()
    for menu, fn in _MENUS:
        m = getattr(bpy.types, menu, None)
        if m is not None:
            m.remove(fn)
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)

"""Run the motioncurves extension in real Blender on armatures, lights, cameras, a Maya .anim and the
editor's live reload, and record what Blender evaluates.

Run as tests/reference/blender_addon_in_bpy.py is run (a venv holding ``bpy==4.5.15`` and nothing
else, WITHOUT motioncurves on its path: the extension brings its own)::

    motioncurves blender-addon -o /tmp/mcb.zip
    BLENDER_USER_RESOURCES=$(mktemp -d) /tmp/bpy/bin/python tests/reference/blender_rig_in_bpy.py \\
        /tmp/mcb.zip tests/data/blender/rig_in_bpy.json.gz tests/data/bvh/npybvh_example_cmu.bvh \
        tests/data/gltf/CesiumMan/glTF-Embedded/CesiumMan.gltf src/motioncurves/examples/blinking_light.json \
        src/motioncurves/examples/camera_move.json tests/data/blender/studiolibrary_anim.anim

For each FILE (in an empty scene) ``bpy.ops.import_anim.motioncurves``; for every F-curve of every
imported data block (object, light, camera; an armature's pose bones) ``fcurve.evaluate`` on the
channel's whole dense grid (``motioncurves.measure.dense_times``: every key, >= 8 points per
interval, two periods into each extrapolation; the channel as the F-curve holds it,
``mapping.written_channels``: a skeleton's in its bones' frames), stored as float32 (Blender's own precision); for an
armature (F-curves of its first :data:`RIG_BONES` animated bones) the evaluated pose of every bone
(``pose_bone.matrix``, armature space, after ``scene.frame_set``) at key frames and fractional
frames; then the export (``bpy.ops.export_anim.motioncurves``: every channel name, and the
document, for an armature its recorded bones' channels). The record is gzipped JSON. For the
glTF skin a second import onto the armature whose bone ``node2`` has been set to an Euler rotation
mode (what the import says of it). Last the editor's live reload on the
light of blinking_light.json: a key moved and saved over the WebSocket, and the reload timer's
function run as ``bpy.app.timers`` would run it. tests/test_blender_rig.py checks the record
against ``motioncurves sample`` and :func:`motioncurves.scene.world`.
"""

from __future__ import annotations

import base64
import gzip
import importlib.util
import json
import os
import sys
import tempfile
from pathlib import Path

import bpy

sys.path.insert(0, str(Path(__file__).parent))
from blender_addon_in_bpy import Reports, _install  # noqa: E402

#: Bones of an armature whose F-curves are recorded one by one (the evaluated pose has every bone).
RIG_BONES = 4


def fresh() -> None:
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob)
    for coll in (bpy.data.actions, bpy.data.armatures, bpy.data.lights, bpy.data.cameras):
        for x in list(coll):
            coll.remove(x)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = 24, 1.0


def f32(values) -> str:
    import numpy as np

    return base64.b64encode(np.asarray(values, np.float32).tobytes()).decode()


def _owners(ob):
    out = [(ob, "OBJECT")]
    if ob.data is not None and getattr(ob.data, "id_type", None) in ("LIGHT", "CAMERA"):
        out.append((ob.data, ob.data.id_type))
    return out


def _fcurves(owner):
    from motioncurves import blender as bridge

    ad = owner.animation_data
    if ad is None or ad.action is None:
        return []
    return [fc for _i, fcs in bridge._channelbags(ad.action, getattr(ad, "action_slot", None)) for fc in fcs]


def pose_times(clip, per: float):
    """Every key frame of the clip's first channel and two fractional frames per interval."""
    import numpy as np

    ch = next(iter(clip.channels.values()))
    keys = np.asarray([k.t for k in ch.keys], float) * per
    keys = keys[:: max(1, len(keys) // 20)]
    mids = (keys[:-1, None] + np.diff(keys)[:, None] * np.array([0.25, 0.5])).reshape(-1)
    return sorted(set(np.round(np.concatenate([keys, mids]), 6).tolist()))


def record_file(path: str, out_dir: Path) -> dict:
    import numpy as np

    from motioncurves import io as mcio
    from motioncurves.blender_addon import mapping, rig
    from motioncurves.measure import dense_times

    fresh()
    r, printed = Reports.lines(lambda: bpy.ops.import_anim.motioncurves(filepath=path))
    clip = mcio.read_any(path)
    per = clip.fps if clip.time_unit == "second" else 1.0
    # what the F-curves hold: the clip in frames, a skeleton's channels in its bones' frames
    written = mapping.written_channels(clip, rig.rig_of(clip, Path(path).stem, rig.skin_joints(path)))[0]
    scene = bpy.context.scene
    rec = {"result": sorted(r), "report": printed.splitlines(), "fps": scene.render.fps / scene.render.fps_base,
           "objects": {}}
    for ob in scene.objects:
        entry = {"type": ob.type, "rotation_mode": ob.rotation_mode, "fcurves": []}
        if ob.type == "ARMATURE":
            entry["bones"] = {b.name: {"parent": b.parent.name if b.parent else None,
                                       "rest": [list(row) for row in b.matrix_local],
                                       "rotation_mode": ob.pose.bones[b.name].rotation_mode}
                              for b in ob.data.bones}
        for owner, id_type in _owners(ob):
            ad = owner.animation_data
            if ad is None or ad.action is None:
                continue
            plan = json.loads(ad.action[mapping.PLAN_PROPERTY])
            known = {(c.get("id_type", "OBJECT"), c["data_path"], c["index"]): c for c in plan["channels"]}
            slot = getattr(ad, "action_slot", None)
            entry.setdefault("slots", {})[id_type] = None if slot is None else slot.identifier
            entry.setdefault("actions", {})[id_type] = ad.action.name
            fcs = _fcurves(owner)
            if ob.type == "ARMATURE":  # the F-curves of the first RIG_BONES animated bones (the pose has all)
                first = list(dict.fromkeys(fc.data_path.partition("]")[0] for fc in fcs))[:RIG_BONES]
                fcs = [fc for fc in fcs if fc.data_path.partition("]")[0] in first]
            for fc in fcs:
                c = known[(id_type, fc.data_path, fc.array_index)]
                ch = written.channels.get(c["channel"])
                if ch is None and c.get("component"):
                    ch = written.channels[c["channel"].rpartition(".")[0]]
                times = dense_times(ch)  # (frames)
                entry["fcurves"].append({"id_type": id_type, "data_path": fc.data_path, "index": fc.array_index,
                                         "channel": c["channel"], "scale": c["scale"],
                                         "keys": len(fc.keyframe_points), "times": f32(times),
                                         "values": f32([fc.evaluate(float(f)) for f in times])})
        if ob.type == "ARMATURE":
            frames = pose_times(clip, per)
            mats = []
            for f in frames:
                scene.frame_set(int(np.floor(f)), subframe=float(f - np.floor(f)))
                mats.append([[list(row) for row in ob.pose.bones[b].matrix][:3] for b in entry["bones"]])
            entry["pose"] = {"frames": frames, "bones": list(entry["bones"]), "matrices": f32(mats)}
        rec["objects"][ob.name] = entry
    exported = out_dir / (Path(path).stem + ".exported.json")
    r, printed = Reports.lines(lambda: bpy.ops.export_anim.motioncurves(filepath=str(exported)))
    doc = json.loads(exported.read_text()) if exported.exists() else {"channels": {}}
    names = sorted(doc["channels"])
    if any(e["type"] == "ARMATURE" for e in rec["objects"].values()):  # the channels of the recorded bones
        kept = {fc["channel"].rpartition(".")[0] if fc["channel"].endswith((".w", ".x", ".y", ".z"))
                and fc["channel"].rpartition(".")[0] in doc["channels"] else fc["channel"]
                for e in rec["objects"].values() for fc in e["fcurves"]}
        doc["channels"] = {n: c for n, c in doc["channels"].items() if n in kept}
    rec["export"] = {"result": sorted(r), "report": printed.splitlines(), "names": names, "document": doc}
    return rec


def euler_bone(path: str) -> dict:
    """The glTF skin imported again onto its armature after bone node2 was set to Euler XYZ."""
    arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
    arm.pose.bones["node2"].rotation_mode = "XYZ"
    r, printed = Reports.lines(lambda: bpy.ops.import_anim.motioncurves(filepath=path))
    return {"result": sorted(r), "report": printed.splitlines(),
            "rotation_mode": arm.pose.bones["node2"].rotation_mode,
            "armatures": sorted(o.name for o in bpy.context.scene.objects if o.type == "ARMATURE")}


def live_reload(path: str) -> dict:
    """Open the editor (live) on the light of blinking_light.json, move key 1 of light.intensity by
    (+2 frames, +0.25) and save over the WebSocket, then run the reload timer's function."""
    from websockets.sync.client import connect

    from motioncurves.blender_addon import operators

    fresh()
    bpy.ops.import_anim.motioncurves(filepath=path)
    ob = bpy.data.objects["light"]
    bpy.context.view_layer.objects.active = ob
    r = bpy.ops.anim.motioncurves_edit()
    running = operators.EDITOR_SESSIONS[ob.name]
    port = int(running.url.split(":")[2].split("/")[0])
    energy = next(fc for fc in _fcurves(ob.data) if fc.data_path == "energy")
    before = [list(p.co) for p in energy.keyframe_points]
    registered = bpy.app.timers.is_registered(running.poll)
    idle = running.poll()  # nothing saved yet: nothing applied
    reloads_idle = running.reloads
    with connect(f"ws://127.0.0.1:{port}/ws?token={running.token}",
                 additional_headers={"Origin": f"http://127.0.0.1:{port}"}) as ws:
        ws.recv()

        def request(rid, op, **payload):
            ws.send(json.dumps({"id": rid, "op": op, **payload}))
            while True:
                raw = ws.recv()
                n = int.from_bytes(raw[:4], "little")
                head = json.loads(raw[4:4 + n])
                if head.get("id") == rid:
                    return {k: head.get(k) for k in ("ok", "error")}

        replies = [request(1, "commit", edit={"type": "move", "channels": {"light.intensity": {
            "idx": [1], "dt": 2.0, "dv": 0.25}}}), request(2, "save")]
    _, printed = Reports.lines(running.poll)  # what bpy.app.timers runs every POLL_SECONDS
    energy = next(fc for fc in _fcurves(ob.data) if fc.data_path == "energy")
    after = [list(p.co) for p in energy.keyframe_points]
    again = running.poll()
    out = {"edit": sorted(r), "registered": registered, "idle": idle, "reloads_idle": reloads_idle,
           "replies": replies, "before": before, "after": after, "reloads": running.reloads,
           "report": printed.splitlines(), "again": again, "reloads_again": running.reloads,
           "saved": json.loads(running.path.read_text())["channels"]["light.intensity"]["keys"][1]}
    fn = running.poll
    running.stop()
    out["unregistered"] = not bpy.app.timers.is_registered(fn)
    return out


def main(argv: list[str]) -> int:
    zip_path, out_path, *files = argv
    rec = {"blender": bpy.app.version_string, "scipy": importlib.util.find_spec("scipy") is not None,
           "numba": importlib.util.find_spec("numba") is not None}
    bpy.ops.wm.read_factory_settings(use_empty=True)
    rec["install"] = _install(zip_path)
    out_dir = Path(tempfile.mkdtemp(prefix="mc-bpy-rig-"))
    rec["files"] = {}
    for f in files:
        rec["files"][os.path.basename(f)] = record_file(f, out_dir)
        if f.endswith(".gltf"):
            rec["euler_bone"] = euler_bone(f)
    rec["scipy_imported"] = "scipy" in sys.modules
    light = next(f for f in files if f.endswith("blinking_light.json"))
    rec["live"] = live_reload(light)
    Path(out_path).write_bytes(gzip.compress(json.dumps(rec, separators=(",", ":")).encode(), mtime=0))
    return 0


if __name__ == "__main__":
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    raise SystemExit(main(argv))

"""Run the motioncurves Blender extension in real Blender (the ``bpy`` module) and record what it does.

Run with the Python of a venv holding ``bpy==4.5.15`` (and nothing else: Blender's numpy, no
scipy, no numba) and WITHOUT motioncurves on its path; the extension brings its own::

    python3.11 -m venv /tmp/bpy && /tmp/bpy/bin/pip install bpy==4.5.15
    motioncurves blender-addon -o /tmp/motioncurves_blender.zip
    BLENDER_USER_RESOURCES=$(mktemp -d) /tmp/bpy/bin/python tests/reference/blender_addon_in_bpy.py \\
        /tmp/motioncurves_blender.zip OUT.json FILE...

For each FILE (in a fresh empty scene) it runs ``bpy.ops.import_anim.motioncurves``, records for
every F-curve the plan's channel, the times (frames: the dense grid of the channel,
``motioncurves.measure.dense_times``) and ``fcurve.evaluate`` there, the objects, actions and
slots, the scene fps and the operator's report; then ``bpy.ops.export_anim.motioncurves`` to a
.json and records that document. Then animation made in Blender (``keyframe_insert``): exported,
and imported back into an empty scene (:func:`native_round_trip`). Last, the editor round trip on
bouncing_ball.json (else the first FILE), its first object:
``bpy.ops.anim.motioncurves_edit``, a key moved and saved over the editor's WebSocket, and
``bpy.ops.anim.motioncurves_reload``, recording the F-curve after it. tests/test_blender_addon.py
compares the record with ``motioncurves sample`` (live where bpy installs, else on the committed
record tests/data/blender/addon_in_bpy.json made by this script).
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import bpy

MAX_TIMES = 300


def _install(zip_path: str) -> dict:
    t0 = time.perf_counter()
    r = bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default", enable_on_install=True)
    import motioncurves

    return {"result": sorted(r), "seconds": time.perf_counter() - t0, "motioncurves": motioncurves.__file__,
            "operators": [hasattr(bpy.ops.import_anim, "motioncurves"), hasattr(bpy.ops.export_anim, "motioncurves"),
                          hasattr(bpy.ops.anim, "motioncurves_edit"), hasattr(bpy.ops.anim, "motioncurves_reload")]}


class Reports:
    """What operators report (the lines of Blender's info area): in background mode Blender
    prints them on the process's standard output, which is captured at the descriptor."""

    @staticmethod
    def lines(run):
        sys.stdout.flush()
        saved = os.dup(1)
        with tempfile.TemporaryFile(mode="w+b") as f:
            os.dup2(f.fileno(), 1)
            try:
                result = run()
            finally:
                sys.stdout.flush()
                os.dup2(saved, 1)
                os.close(saved)
            f.seek(0)
            text = f.read().decode("utf-8", "replace")
        sys.stdout.write(text)
        return result, text


def fresh() -> None:
    """An empty scene at 24 fps (read_factory_settings would also disable the extension)."""
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob)
    for a in list(bpy.data.actions):
        bpy.data.actions.remove(a)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = 24, 1.0


def _times(channel, fps_scale: float, worst=None):
    """The channel's dense grid in frames (at most MAX_TIMES of it), and where the import's
    report says the F-curve is not exact, points around that frame."""
    import numpy as np

    from motioncurves.measure import dense_times

    t = dense_times(channel) * fps_scale
    if len(t) > MAX_TIMES:
        t = t[np.linspace(0, len(t) - 1, MAX_TIMES).round().astype(int)]
    if worst is not None and np.isfinite(worst):
        near = np.array([1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3])
        t = np.unique(np.concatenate([t, [worst], worst + near, worst - near]))
    return [float(x) for x in t]


def _fcurves(ob):
    from motioncurves import blender as bridge

    ad = ob.animation_data
    return [fc for _ident, fcs in bridge._channelbags(ad.action, getattr(ad, "action_slot", None)) for fc in fcs]


def record_file(path: str, out_dir: Path) -> dict:
    import numpy as np

    from motioncurves import io as mcio
    from motioncurves.blender_addon import mapping, operators

    fresh()
    operators.ensure_pxr()
    r, printed = Reports.lines(lambda: bpy.ops.import_anim.motioncurves(filepath=path))
    clip = mcio.read_any(path)
    per = clip.fps if clip.time_unit == "second" else 1.0
    scene = bpy.context.scene
    rec = {"result": sorted(r), "report": printed.splitlines(), "fps": scene.render.fps / scene.render.fps_base,
           "clip_fps": clip.fps, "time_unit": clip.time_unit, "frame_range": [scene.frame_start, scene.frame_end],
           "objects": {}, "pxr": importlib.util.find_spec("pxr") is not None}
    reports = mapping.plan_import(clip, Path(path).stem).reports
    for ob in scene.objects:
        entry = {"type": ob.type, "rotation_mode": ob.rotation_mode, "fcurves": [], "slots": {}}
        owners = [(ob, "OBJECT")]
        if ob.data is not None and getattr(ob.data, "id_type", None) in ("LIGHT", "CAMERA"):
            owners.append((ob.data, ob.data.id_type))  # a light's or camera's data: a slot of the same action
        for owner, id_type in owners:
            ad = owner.animation_data
            if ad is None or ad.action is None:
                continue
            slot = getattr(ad, "action_slot", None)
            entry["slots"][id_type] = None if slot is None else slot.identifier
            entry.update(action=ad.action.name, layered=bool(getattr(ad.action, "is_action_layered", False)))
            plan = json.loads(ad.action[mapping.PLAN_PROPERTY])
            known = {(c.get("id_type", "OBJECT"), c["data_path"], c["index"]): c for c in plan["channels"]}
            for fc in _fcurves(owner):
                c = known[(id_type, fc.data_path, fc.array_index)]
                ch = clip.channels.get(c["channel"])
                if ch is None and c.get("component"):
                    ch = clip.channels[c["channel"].rpartition(".")[0]]
                rep = reports[c["channel"]]
                over = any("over the tolerance" in n for n in rep["notes"])
                times = _times(ch, per, rep["at"] if over else None)
                entry["fcurves"].append({"data_path": fc.data_path, "index": fc.array_index, "channel": c["channel"],
                                         "id_type": id_type, "scale": c["scale"], "keys": len(fc.keyframe_points),
                                         "times": times, "values": [float(fc.evaluate(f)) for f in times]})
        rec["objects"][ob.name] = entry
    exported = out_dir / (Path(path).stem + ".exported.json")
    r, printed = Reports.lines(lambda: bpy.ops.export_anim.motioncurves(filepath=str(exported)))
    rec["export"] = {"result": sorted(r), "report": printed.splitlines(),
                     "document": json.loads(exported.read_text()) if exported.exists() else None}
    rec["reports"] = reports
    del np
    return rec


def editor_round_trip(path: str) -> dict:
    """Open the editor on the first animated object, move key 1 of its first channel by (+2
    frames, +0.25) over the WebSocket, save, Reload from editor; the F-curve's keys after it."""
    from websockets.sync.client import connect

    from motioncurves.blender_addon import operators

    fresh()
    bpy.ops.import_anim.motioncurves(filepath=path)
    ob = next(o for o in bpy.context.scene.objects if o.animation_data and o.animation_data.action)
    bpy.context.view_layer.objects.active = ob
    r = bpy.ops.anim.motioncurves_edit()
    running = operators.EDITOR_SESSIONS[ob.name]
    port = int(running.url.split(":")[2].split("/")[0])
    doc = json.loads(running.path.read_text())
    channel = next(iter(doc["channels"]))
    before = [[list(p.co) for p in fc.keyframe_points] for fc in _fcurves(ob)]
    replies = []
    with connect(f"ws://127.0.0.1:{port}/ws?token={running.token}",
                 additional_headers={"Origin": f"http://127.0.0.1:{port}"}) as ws:
        ws.recv()  # the document

        def request(rid, op, **payload):
            ws.send(json.dumps({"id": rid, "op": op, **payload}))
            while True:
                raw = ws.recv()
                n = int.from_bytes(raw[:4], "little")
                head = json.loads(raw[4:4 + n])
                if head.get("id") == rid:
                    return {k: head.get(k) for k in ("ok", "error")}

        replies.append(request(1, "commit", edit={"type": "move", "channels": {channel: {"idx": [1], "dt": 2.0,
                                                                                          "dv": 0.25}}}))
        replies.append(request(2, "save"))
    wrong = {}
    try:
        import urllib.request

        with urllib.request.urlopen(f"http://127.0.0.1:{port}/document") as resp:
            wrong["status"] = resp.status
    except Exception as e:  # the token is required
        wrong["status"] = getattr(e, "code", str(e))
    r2 = bpy.ops.anim.motioncurves_reload()
    after = [[list(p.co) for p in fc.keyframe_points] for fc in _fcurves(ob)]
    saved = json.loads(running.path.read_text())
    running.stop()
    return {"edit": sorted(r), "reload": sorted(r2), "object": ob.name, "channel": channel, "replies": replies,
            "document_without_token": wrong, "host": running.url.split("/")[2].split(":")[0],
            "before": before, "after": after, "saved": saved}


NATIVE_FRAMES = [f / 4 for f in range(-40, 200)]


def _evaluate_all(ob):
    return {f"{fc.data_path}[{fc.array_index}]": [float(fc.evaluate(f)) for f in NATIVE_FRAMES] for fc in _fcurves(ob)}


def native_round_trip(out_dir: Path) -> dict:
    """Animation made in Blender itself (keyframe_insert, no motioncurves plan): handle types,
    interpolations, an easing, linear extrapolation, a Cycles modifier, a custom property, at 30
    fps. Export it, record what Blender evaluates and the document; then import the export into
    an empty scene and record what Blender evaluates again."""
    fresh()
    scene = bpy.context.scene
    scene.render.fps = 30
    ob = bpy.data.objects.new("Crate", None)
    scene.collection.objects.link(ob)
    ob["glow"] = 0.0
    for f, (x, z, rz, glow) in {1: (0, 0, 0, 0), 9: (2, 1.5, 0.5, 1), 17: (3, 0.2, 1.5, 0.25),
                                30: (6, 0.0, 3.0, 0.8)}.items():
        ob.location = (x, 0.0, z)
        ob.rotation_euler = (0.0, 0.0, rz)
        ob["glow"] = glow
        ob.keyframe_insert("location", frame=f)
        ob.keyframe_insert("rotation_euler", index=2, frame=f)
        ob.keyframe_insert('["glow"]', frame=f)
    fcs = {(fc.data_path, fc.array_index): fc for fc in _fcurves(ob)}
    lx = fcs[("location", 0)]
    lx.extrapolation = "LINEAR"
    lx.keyframe_points[1].handle_left_type = lx.keyframe_points[1].handle_right_type = "VECTOR"
    lx.keyframe_points[2].interpolation = "LINEAR"
    lz = fcs[("location", 2)]
    lz.keyframe_points[0].interpolation = "BOUNCE"
    lz.keyframe_points[0].easing = "EASE_OUT"
    lz.keyframe_points[2].handle_left_type = lz.keyframe_points[2].handle_right_type = "FREE"
    lz.keyframe_points[2].handle_right = (20.0, 1.0)
    rz = fcs[("rotation_euler", 2)]
    rz.auto_smoothing = "CONT_ACCEL"
    m = rz.modifiers.new("CYCLES")
    m.mode_before, m.mode_after = "NONE", "REPEAT_OFFSET"
    fcs[('["glow"]', 0)].keyframe_points[1].interpolation = "CONSTANT"
    for fc in fcs.values():
        fc.update()
    before = _evaluate_all(ob)
    exported = out_dir / "native.json"
    r = bpy.ops.export_anim.motioncurves(filepath=str(exported))
    doc = json.loads(exported.read_text())
    fresh()
    r2 = bpy.ops.import_anim.motioncurves(filepath=str(exported))
    again = bpy.data.objects.get("Crate")
    after = _evaluate_all(again) if again is not None else {}
    return {"export": sorted(r), "import": sorted(r2), "frames": NATIVE_FRAMES, "before": before, "document": doc,
            "after": after, "fps": scene.render.fps / scene.render.fps_base}


def main(argv: list[str]) -> int:
    zip_path, out_path, *files = argv
    rec = {"blender": bpy.app.version_string, "python": sys.version.split()[0],
           "numpy": __import__("numpy").__version__,
           "scipy": importlib.util.find_spec("scipy") is not None,
           "numba": importlib.util.find_spec("numba") is not None}
    bpy.ops.wm.read_factory_settings(use_empty=True)
    rec["install"] = _install(zip_path)
    out_dir = Path(tempfile.mkdtemp(prefix="mc-bpy-"))
    rec["files"] = {}
    for f in files:
        rec["files"][os.path.basename(f)] = record_file(f, out_dir)
    rec["scipy_imported"] = "scipy" in sys.modules
    rec["numba_imported"] = "numba" in sys.modules
    rec["native"] = native_round_trip(out_dir)
    if files:
        rec["editor"] = editor_round_trip(next((f for f in files if f.endswith("bouncing_ball.json")), files[0]))
    Path(out_path).write_text(json.dumps(rec, separators=(",", ":")))
    return 0


if __name__ == "__main__":
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    raise SystemExit(main(argv))

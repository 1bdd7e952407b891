"""Blender-bridge fixtures: raw F-curve data of real Blender actions and fcurve.evaluate() samples.

Run with bpy (CI does not need it; it reads the JSON):

    /tmp/refenv/bin/python tests/reference/make_blender_bridge_fixtures.py

Writes ``tests/data/blender/bridge_actions.json``: for each case the F-curve data exactly in the
layout ``motioncurves.blender`` reads from bpy (keyframes with co/handles/types/interpolation/easing
/back/amplitude/period, extrapolation, auto_smoothing, the first Cycles modifier, other modifier
types), the action kind (legacy or layered/slotted), the channel name ``action_to_clip`` gives,
and ``fcurve.evaluate(t)`` at sample times (times keep > 1e-3 frame off keys and cycle images,
where Blender snaps). Deterministic.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import bpy

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "src"))
from motioncurves.blender import _fcurve_data as fdata  # noqa: E402  (what the bridge reads is recorded)

OUT = Path(__file__).resolve().parents[1] / "data" / "blender" / "bridge_actions.json"


def fill(fc, keys, extrap="CONSTANT", smoothing="CONT_ACCEL", cycles=None):
    fc.auto_smoothing = smoothing
    fc.extrapolation = extrap
    kp = fc.keyframe_points
    kp.add(len(keys))
    for p, k in zip(kp, keys, strict=True):
        p.co = (k[0], k[1])
        p.interpolation = k[2] if len(k) > 2 else "BEZIER"
        ht = k[3] if len(k) > 3 else "AUTO_CLAMPED"
        p.handle_left_type, p.handle_right_type = (ht, ht) if isinstance(ht, str) else ht
        p.easing = k[4] if len(k) > 4 else "AUTO"
        p.back, p.amplitude, p.period = 1.70158, 0.8, 4.1
        if len(k) > 5:
            p.handle_left = (k[0] + k[5][0], k[1] + k[5][1])
            p.handle_right = (k[0] + k[6][0], k[1] + k[6][1])
    if cycles:
        m = fc.modifiers.new("CYCLES")
        m.mode_before, m.mode_after, m.cycles_before, m.cycles_after = cycles
    fc.update()


def times_for(fc):
    ks = [p.co[0] for p in fc.keyframe_points]
    t0, t1 = ks[0], ks[-1]
    span = max(t1 - t0, 1.0)
    out = []
    n = 241
    for i in range(n):
        t = t0 - 2.2 * span + (4.4 * span + (t1 - t0)) * i / (n - 1) + 0.0137
        off_cycle = abs((t - t0) - round((t - t0) / span) * span) > 2e-3
        if off_cycle and all(abs(t - k) > 2e-3 for k in ks):
            out.append(t)
    return out


CASES = [
    ("auto_clamped_cont_accel", [(1, 0), (10, 5), (20, -2), (30, 3)], {}),
    ("auto_none_linear_extrap", [(1, 0, "BEZIER", "AUTO"), (8, 4, "BEZIER", "AUTO"), (20, 1, "BEZIER", "AUTO")],
     {"extrap": "LINEAR", "smoothing": "NONE"}),
    ("free_aligned_vector", [(0, 0, "BEZIER", "FREE", "AUTO", (-2, 0), (3, 4)),
                             (10, 6, "BEZIER", "ALIGNED", "AUTO", (-3, -1), (2, 1)),
                             (16, 2, "BEZIER", "VECTOR"), (24, 5, "BEZIER", ("VECTOR", "AUTO"))], {}),
    ("easing_mix", [(0, 0, "SINE", "AUTO_CLAMPED", "EASE_IN_OUT"), (10, 5, "BOUNCE", "AUTO_CLAMPED", "EASE_OUT"),
                    (20, 1, "ELASTIC", "AUTO_CLAMPED", "AUTO"), (30, 4, "CONSTANT"), (35, 2, "LINEAR"), (40, 3)], {}),
    ("cycles_repeat_offset", [(1, 0), (6, 3), (13, 1)], {"cycles": ("REPEAT_OFFSET", "REPEAT_OFFSET", 0, 0)}),
    ("cycles_mirror_counts_linear", [(1, 0), (6, 3), (13, 1)],
     {"extrap": "LINEAR", "cycles": ("MIRROR", "REPEAT", 1, 2)}),
    ("cycles_after_only", [(0, 1, "LINEAR"), (5, 2, "LINEAR"), (9, 0, "LINEAR")], {"cycles": ("NONE", "REPEAT", 0, 0)}),
]


def main():
    cases = []
    # legacy action
    act = bpy.data.actions.new("legacy")
    for i, (name, keys, kw) in enumerate(CASES):
        fc = act.fcurves.new("location", index=i) if i < 3 else act.fcurves.new("scale", index=i - 3) \
            if i < 6 else act.fcurves.new('pose.bones["Hips"].rotation_euler', index=i - 6)
        fill(fc, keys, **kw)
        ts = times_for(fc)
        cases.append({"name": name, "action": "legacy", "channel_name": f"{fc.data_path}.{fc.array_index}",
                      "fcurve": fdata(fc), "times": ts, "values": [fc.evaluate(t) for t in ts]})
    # modifiers the channel format cannot hold: baked at every frame by the bridge
    mod = bpy.data.actions.new("modifiers")
    mod_cases = [("noise", ["NOISE"]), ("stepped", ["STEPPED"]), ("generator", ["GENERATOR"]),
                 ("cycles_then_noise", ["CYCLES", "NOISE"])]
    for j, (name, types) in enumerate(mod_cases):
        fc = mod.fcurves.new("location", index=j)
        fill(fc, [(1, 0), (9, 4), (20, -1)])
        for ty in types:
            m = fc.modifiers.new(ty)
            if ty == "NOISE":
                m.scale, m.strength, m.phase = 3.0, 2.0, 1.0
            elif ty == "STEPPED":
                m.frame_step, m.frame_offset = 3.0, 1.0
            elif ty == "GENERATOR":
                m.mode = "POLYNOMIAL"
                m.use_additive = True
                m.coefficients = (0.5, 0.1)
        ts = [f + fr for f in range(-2, 26) for fr in (0.0, 0.25, 0.5)]
        cases.append({"name": f"modifier_{name}", "action": "legacy", "channel_name": f"location.{j}",
                      "fcurve": fdata(fc, (0.0, 24.0)), "times": ts, "values": [fc.evaluate(t) for t in ts],
                      "baked": True})
    # layered/slotted action (Blender 4.4+): two slots, one layer, one keyframe strip
    lay = bpy.data.actions.new("layered")
    slots = [lay.slots.new("OBJECT", "Cube"), lay.slots.new("OBJECT", "Lamp")]
    layer = lay.layers.new("Layer")
    strip = layer.strips.new(type="KEYFRAME")
    for j, slot in enumerate(slots):
        bag = strip.channelbag(slot, ensure=True)
        fc = bag.fcurves.new("location", index=j)
        fill(fc, [(1, j), (12, 4 + j), (24, -1)], cycles=("REPEAT", "REPEAT", 0, 0) if j else None)
        ts = times_for(fc)
        cases.append({"name": f"layered_slot_{slot.identifier}", "action": "layered", "slot": slot.identifier,
                      "channel_name": f"{slot.identifier}/{fc.data_path}.{fc.array_index}", "fcurve": fdata(fc),
                      "times": ts, "values": [fc.evaluate(t) for t in ts]})
    doc = {"generator": "tests/reference/make_blender_bridge_fixtures.py", "blender_version": bpy.app.version_string,
           "fps": 24, "cases": cases}
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {OUT} ({len(cases)} cases)")


if __name__ == "__main__":
    main()

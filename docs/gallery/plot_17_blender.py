"""
Blender: F-curves to clips and back
===================================

The Blender bridge (:mod:`motioncurves.blender`) maps an Action's F-curves to channels: handle
types, interpolation and easing, auto-smoothing, extrapolation and the Cycles modifier. Inside
Blender, :func:`~motioncurves.blender.action_to_clip` and :func:`~motioncurves.blender.clip_to_action`
move the data; the mapping itself (:func:`~motioncurves.blender.fcurve_to_channel`,
:func:`~motioncurves.blender.channel_to_fcurve`) is plain data and runs anywhere.

Here F-curves exported from Blender 4.5 (``tests/data/blender``, made with ``bpy``) are mapped
and evaluated by motioncurves, beside the values Blender evaluated for them.
"""

import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from motioncurves import blender

data = json.loads(Path("..", "..", "tests", "data", "blender", "bridge_actions.json").read_text())
print("made with", data["generator"], "Blender", data["blender_version"])
cases = {c["name"]: c for c in data["cases"]}
fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
for ax, name in zip(axes, ("auto_clamped_cont_accel", "easing_mix", "cycles_mirror_counts_linear"), strict=True):
    case = cases[name]
    clip = blender.clip_from_fcurves({case["channel_name"]: case["fcurve"]}, fps=data["fps"])
    times = np.asarray(case["times"])
    ours = clip[case["channel_name"]](times)
    ax.plot(times, case["values"], lw=4, alpha=0.35, label="Blender")
    ax.plot(times, ours, "--", color="k", lw=1, label="motioncurves")
    ax.set_title(name, fontsize="medium")
    print(f"{name:30s} largest difference from Blender: {np.max(np.abs(ours - case['values'])):.2g}"
          " (Blender evaluates in float32)")
axes[0].legend(fontsize="small")
fig.tight_layout()

# %%
# And back: a channel as F-curve data, with what Blender cannot hold reported.
fcurve, notes = blender.channel_to_fcurve(clip[case["channel_name"]], case["channel_name"])
print(json.dumps(fcurve["keyframes"][0])[:300])
print("notes:", notes)

"""
FBX: reading animation curves
=============================

FBX files (Autodesk's interchange format) hold animation curves with MotionBuilder's and Maya's
tangent modes, weights, velocities and pre/post extrapolation. :func:`motioncurves.io.fbx.read_fbx`
reads them through ufbx (the ``[fbx]`` extra), one clip per animation stack, and unrolls counted
extrapolation exactly; writing FBX is not supported.

The file is a MotionBuilder export with TCB tangents (``tests/data/fbx``).
"""

import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from motioncurves.io.fbx import read_fbx

data = Path("..", "..", "tests", "data", "fbx")
stacks = read_fbx(data / "motionbuilder_tangent_tcb_7700_ascii.fbx")
for stack, clip in stacks.items():
    print(stack, clip.names, clip.time_unit, clip.fps)

# %%
# The curve as read, against the values MotionBuilder evaluated for it (asserted by ufbx's own
# tests and committed with the fixture).
expected = json.loads((data / "ufbx_expected_curve_samples.json").read_text())
case = next(c for c in expected["cases"] if c["file"] == "motionbuilder_tangent_tcb_7700_ascii.fbx")
clip = next(iter(stacks.values()))
channel = clip["pCube1.Lcl Translation.x"]
ref = np.asarray(case["expected_values"])
t_ref = np.arange(len(ref)) / 24
print(f"largest difference from MotionBuilder's values: {np.max(np.abs(channel(t_ref) - ref)):.2g}")

t = np.linspace(*clip.time_range, 500)
fig, ax = plt.subplots(figsize=(8, 3.4))
ax.plot(t, channel(t), label="read by motioncurves")
ax.plot(t_ref, ref, "k.", ms=3, label="MotionBuilder, every frame")
ax.plot(channel.times, channel.values, "o", color="C3", label="keys")
ax.set_xlabel("seconds")
ax.legend(fontsize="small")
ax.set_title("MotionBuilder TCB tangents")
fig.tight_layout()

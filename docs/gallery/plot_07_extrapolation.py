"""
Extrapolation and cycles
========================

Outside its keys a curve extrapolates: ``constant`` holds the end value, ``linear`` continues
the end slope, ``cycle`` repeats the keyed range, ``cycle_offset`` repeats it shifted by the
value change of one period (a walk that moves forward), and ``oscillate`` repeats it mirrored
in time (ping-pong). A ``count`` limits the repetitions, after which ``beyond`` extrapolates.

Where the repeated curve jumps at a repetition boundary the tools disagree on the value
*at* the boundary: Blender takes the repetition nearer the keys (``seam="near"``), Maya and
FBX the one farther out (``"far"``), USD the one starting there (``"start"``).
"""

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc

keys = [mc.Key(0, 0.0), mc.Key(6, 1.0), mc.Key(12, 0.4)]
t = np.linspace(-24, 48, 1441)
modes = ["constant", "linear", "cycle", "cycle_offset", "oscillate"]
fig, axes = plt.subplots(len(modes) + 1, 1, figsize=(8, 9), sharex=True)
for ax, mode in zip(axes, modes, strict=False):
    curve = mc.Curve(keys, pre=mode, post=mode)
    ax.plot(t, curve(t))
    ax.axvspan(0, 12, color="0.92", zorder=0)
    ax.set_ylabel(mode, rotation=0, ha="right")
counted = mc.Curve(keys, pre="constant", post=mc.Extrapolation("cycle", count=2, beyond="linear"))
axes[-1].plot(t, counted(t), color="C3")
axes[-1].axvspan(0, 12, color="0.92", zorder=0)
axes[-1].set_ylabel("cycle x2,\nthen linear", rotation=0, ha="right")
axes[-1].set_xlabel("frame (keys shaded)")
fig.tight_layout()

# %%
# The seam rules at a boundary where a cycle jumps (last value 0.4, first 0.0): the value at
# frame 12, 24 and 36 under each rule.
for seam in ("near", "far", "start"):
    curve = mc.Curve(keys, post=mc.Extrapolation("cycle", seam=seam))
    print(f"seam {seam:5s}:", curve(np.array([12.0, 24.0, 36.0])))

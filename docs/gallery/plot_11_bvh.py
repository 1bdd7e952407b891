"""
BVH: a motion-capture take, written and read back
=================================================

BVH holds a skeleton and one sample per frame for every joint channel. :func:`motioncurves.io.bvh.read_bvh`
reads the samples as ``linear`` keys (straight between frames, the continuous curve the file
describes) in frames, with the joints' Euler orders in ``rotation_order``;
:func:`motioncurves.io.bvh.write_bvh` samples every channel at the frames of the clip. A take
read and written back is the same on the dense grid of :mod:`motioncurves.measure`, to the
precision written.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from motioncurves import measure
from motioncurves.io.bvh import read_bvh, write_bvh

take = read_bvh(Path("..", "..", "tests", "data", "bvh", "npybvh_example_cmu.bvh"))
print(f"{len(take.names)} channels, frames {take.time_range}, {take.fps} fps")
print("first joint:", take.names[:6], "order", take["Hips.Zrotation"].rotation_order)

with tempfile.TemporaryDirectory() as tmp:
    write_bvh(take, Path(tmp) / "again.bvh")
    again = read_bvh(Path(tmp) / "again.bvh")
worst = max((measure.deviation(take[n], again[n]).value, n) for n in take.names)
print(f"largest difference after the round trip: {worst[0]:.3g} ({worst[1]})")

t = np.linspace(*take.time_range, 600)
fig, ax = plt.subplots(figsize=(8, 3.4))
for name in ("LeftUpLeg.Xrotation", "LeftLeg.Xrotation", "LeftFoot.Xrotation"):
    ax.plot(t, take[name](t), label=name)
ax.set_xlabel("frame")
ax.set_ylabel("degrees")
ax.legend(fontsize="small")
ax.set_title("A CMU walk: the left leg")
fig.tight_layout()

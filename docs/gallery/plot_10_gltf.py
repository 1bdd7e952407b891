"""
glTF 2.0: samplers in, samplers out
===================================

glTF animations are samplers of three interpolations: ``STEP``, ``LINEAR`` (slerp for
rotations) and ``CUBICSPLINE`` (cubic Hermite with in and out tangents per second).
:func:`motioncurves.io.gltf.read_gltf` gives one clip per animation, in seconds;
:func:`motioncurves.io.gltf.write_gltf` writes keys exactly where glTF can hold them and
resamples the rest (weighted Bézier, easing), and its report gives each channel's error measured
by reading the written file back (float32 rounding included).

The file is Khronos' *InterpolationTest* sample model (``tests/data/gltf``).
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc
from motioncurves.io import gltf

animations = gltf.read_gltf(Path("..", "..", "tests", "data", "gltf", "InterpolationTest", "glTF-Binary",
                                 "InterpolationTest.glb"))
print(list(animations))
fig, ax = plt.subplots(figsize=(8, 3.5))
for name, channel in (("Step Translation", "Cube.006.translation.y"),
                      ("Linear Translation", "Cube.009.translation.y"),
                      ("CubicSpline Translation", "Cube.008.translation.y")):
    clip = animations[name]
    t = np.linspace(*clip.time_range, 400)
    ax.plot(t, clip[channel](t), label=f"{name} ({channel})")
    ax.plot(clip[channel].times, clip[channel].values, "k.", ms=4)
ax.set_xlabel("seconds")
ax.legend(fontsize="small")
ax.set_title("InterpolationTest.glb: three samplers")
fig.tight_layout()

# %%
# Writing: the bouncing ball's keys map to ``CUBICSPLINE`` samplers (its Bézier handles are a
# third of the interval, so each segment is a Hermite cubic); the report gives the error measured
# after reading the file back (float32 rounding), and what glTF made of the missing component.
ball = mc.load(Path(mc.__file__).parent / "examples" / "bouncing_ball.json")
ball = ball.replace(channels={"ball.translation.x": ball["ball.tx"], "ball.translation.y": ball["ball.ty"]})
with tempfile.TemporaryDirectory() as tmp:
    report = gltf.write_gltf(ball, Path(tmp) / "ball.glb", tolerance=1e-4)
for animation in report["animations"].values():
    for name, entry in animation["channels"].items():
        print(f"{name}: {entry['interpolation']} ({entry['method']}), {entry['keys']} keys,"
              f" measured error {entry['max_error']:.3g}; {'; '.join(entry['notes'])}")

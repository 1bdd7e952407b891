"""
Maya: animCurves in .ma and .anim
=================================

Maya's animation curves hold keys with tangent types (``spline``, ``clamped``, ``plateau``,
``auto``, ``fixed``, ``linear``, ``flat``, ``step``...), weighted or not, and pre/post
infinity. :func:`motioncurves.io.maya.read_maya` reads ``.ma`` and ``.anim`` files and keeps
Maya's own modes (``maya_spline``, ``maya_clamped``, ``maya_auto``, evaluated as AnimX does);
:func:`motioncurves.io.maya.write_maya` writes them and reports the error measured after
reading the file back.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from motioncurves import museum
from motioncurves.errors import FormatError
from motioncurves.io.maya import read_maya, write_maya

scene = read_maya(Path("..", "..", "tests", "data", "maya", "studiolibrary_anim.ma"))
print(f"{len(scene.names)} channels; first: {scene.names[:4]}")
first = scene[scene.names[0]]
print("tangent modes:", sorted({k.tangent for k in first.keys}))

# %%
# Writing the museum's pathological curves one by one: each channel's error is measured by
# reading the written file back and evaluating it as Maya does; what Maya cannot hold is refused
# with the reason, never written wrong.
clip = museum.clip()
written = {}
with tempfile.TemporaryDirectory() as tmp:
    for name in clip.names:
        one = clip.replace(channels={name: clip[name]})
        try:
            report = write_maya(one, Path(tmp) / "one.ma")
        except FormatError as error:
            print(f"{name:32s} refused: {str(error).split(': ', 2)[-1][:110]}")
            continue
        entry = report[name]
        written[name] = read_maya(Path(tmp) / "one.ma")[name]
        print(f"{name:32s} {entry['keys']:3d} keys, measured error {entry['max_error']:.2g} "
              f"{'; '.join(entry['notes'])[:70]}")

t = np.linspace(-12, 48, 600)
fig, ax = plt.subplots(figsize=(8, 3.4))
for name in ("museum.overreaching_handles", "museum.sawtooth_cycle"):
    ax.plot(t, clip[name](t), lw=4, alpha=0.35, label=name)
    ax.plot(t, written[name](t), "--", color="k", lw=1)
ax.set_xlabel("frame")
ax.legend(fontsize="small")
ax.set_title("museum curves (thick) and their Maya read-back (dashed)")
fig.tight_layout()

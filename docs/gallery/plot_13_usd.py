"""
OpenUSD: splines for Ts
=======================

USD 24.08+ stores animation as ``TsSpline`` knots: Bézier or Hermite segments, dual-valued
knots (pre-values), extrapolation with loops, and inner loops.
:func:`motioncurves.io.usd.write_usd` writes each channel as a spline attribute and reports the
error *measured* after reading the file back with two readers: ours and OpenUSD's own ``pxr.Ts``
(``usd-core``). What Ts cannot hold exactly (easing segments, Blender's seam at a cycle
boundary) is fitted with extra knots within the tolerance, and said so in the notes.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc
from motioncurves.io.usd import read_usd, write_usd

clip = mc.load(Path(mc.__file__).parent / "examples" / "camera_move.json")
with tempfile.TemporaryDirectory() as tmp:
    report = write_usd(clip, Path(tmp) / "camera.usda")
    text = (Path(tmp) / "camera.usda").read_text()
    back = read_usd(Path(tmp) / "camera.usda")
for name, entry in report.items():
    print(f"{name:20s} {entry['keys']:3d} knots; measured error {entry['readers']}; {'; '.join(entry['notes'])}")
print(text[text.find("spline"):][:400])

t = np.linspace(-10, 110, 800)
fig, ax = plt.subplots(figsize=(8, 3.4))
ax.plot(t, clip["camera.tx"](t), lw=4, alpha=0.35, label="camera.tx (easing keys)")
ax.plot(t, back[back.names[[n.endswith("tx") for n in back.names].index(True)]](t), "--",
        label="read back from USD (fitted Bezier knots)")
ax.legend(fontsize="small")
ax.set_xlabel("frame")
fig.tight_layout()

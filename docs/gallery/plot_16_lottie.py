"""
Lottie: web animation keyframes
===============================

Lottie (Bodymovin) animations key each property with cubic-Bézier easing between keyframes
(``o``/``i`` handles in the unit square, as CSS ``cubic-bezier``), holds, and per-dimension
keyframes. :func:`motioncurves.io.lottie.read_lottie` reads them as weighted Bézier channels in
frames; :func:`motioncurves.io.lottie.write_lottie` writes edited keys back into the document
they came from.

The file is the bouncing ball of the lottie-docs project (``tests/data/lottie``).
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from motioncurves import measure
from motioncurves.io.lottie import read_lottie, write_lottie

source = Path("..", "..", "tests", "data", "lottie", "lottie-docs_bouncy_ball.json")
ball = read_lottie(source)
print(ball.names, ball.time_range, ball.fps)

with tempfile.TemporaryDirectory() as tmp:
    notes = write_lottie(ball, Path(tmp) / "ball.json", base=source)
    again = read_lottie(Path(tmp) / "ball.json")
print("notes:", notes)
print("largest difference after the round trip:",
      max(measure.deviation(ball[n], again[n]).value for n in ball.names))

t = np.linspace(*ball.time_range, 500)
fig, ax = plt.subplots(figsize=(8, 3.4))
for name in ball.names:
    ax.plot(t, ball[name](t), label=name)
ax.set_xlabel("frame")
ax.legend(fontsize="small")
ax.set_title("lottie-docs bouncy ball")
fig.tight_layout()

"""
Easing families
===============

Between two keys a segment can follow one of Robert Penner's easing functions instead of a
polynomial, as Blender's interpolation menu offers: ``sine``, ``quad``, ``cubic``, ``quart``,
``quint``, ``expo``, ``circ``, ``back``, ``bounce`` and ``elastic``, each easing ``in``, ``out``
or ``in_out``. ``auto`` picks Blender's default direction for the family (``in`` for ``back``,
``bounce`` and ``elastic``'s opposite: see :func:`motioncurves.easing.direction_code`). The
engine evaluates them with exact derivatives (segment kind ``EASING``).
"""

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc
from motioncurves import easing

families = [f for f in easing.FAMILIES if f != "linear"]
t = np.linspace(0, 24, 241)
fig, axes = plt.subplots(2, 5, figsize=(12, 4.8), sharex=True, sharey=True)
for ax, family in zip(axes.flat, families, strict=True):
    for direction, style in (("in", "-"), ("out", "--"), ("in_out", ":")):
        curve = mc.Curve([mc.Key(0, 0.0, interp=family, easing=direction), mc.Key(24, 1.0)])
        ax.plot(t, curve(t), style, label=direction)
    ax.set_title(family)
axes[0, 0].legend(fontsize="small")
fig.suptitle("Easing from 0 to 1 over 24 frames")
fig.tight_layout()

# %%
# The velocity of the ``out`` easings: each starts fast and settles; ``back`` overshoots,
# ``bounce`` has velocity jumps (its bounces are :math:`C^0` joins), ``elastic`` oscillates.
for family in ("quad", "back", "bounce", "elastic"):
    curve = mc.Curve([mc.Key(0, 0.0, interp=family, easing="out"), mc.Key(24, 1.0)])
    v = curve(t, derivative=1)
    print(f"{family:8s} start velocity {v[0]:+.3f}/frame, peak value {curve(t).max():.3f}")

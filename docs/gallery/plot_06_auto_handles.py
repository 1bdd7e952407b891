"""
Automatic handles: auto vs auto-clamped
=======================================

Blender computes *automatic* handles from the neighbouring keys: ``auto`` makes the curve
smooth (:math:`C^1`) through every key, but overshoots where the keys turn, so a hold between
two equal keys bulges. ``auto_clamped`` flattens the handles of every key that is a local
extremum of its neighbours, so the curve never overshoots a key there. Blender 4.5's default
smoothing for new curves, ``continuous_acceleration``, solves the handles of a run of automatic
keys together so that the second derivative is continuous too (a natural spline through the
keys, clamped where the keys turn); ``none`` is the classic local rule.
"""

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc
from motioncurves import analysis

times = [0, 6, 12, 18, 24, 30, 36]
values = [0.0, 1.0, 1.0, 0.2, 0.45, 0.9, 0.5]
t = np.linspace(0, 36, 721)
fig, ax = plt.subplots(figsize=(8, 3.8))
for mode, smoothing in (("auto", "none"), ("auto_clamped", "none"), ("auto_clamped", "continuous_acceleration")):
    curve = mc.Curve([mc.Key(k, v, tangent=mode) for k, v in zip(times, values, strict=True)],
                     auto_smoothing=smoothing)
    ax.plot(t, curve(t), label=f"{mode}, smoothing {smoothing}")
    over = analysis.overshoots(curve.piecewise, tol=1e-3)
    order = curve.piecewise.continuity(max_order=2)
    print(f"{mode:13s} {smoothing:24s} continuity at the keys {order.tolist()}; overshoots: {len(over)}")
ax.plot(times, values, "ko")
ax.legend(fontsize="small")
ax.set_xlabel("frame")
ax.set_title("The hold between frames 6 and 12")
fig.tight_layout()

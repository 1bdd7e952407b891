"""
C0, C1 and C2 at a knot
=======================

A function is :math:`C^k` when its first :math:`k` derivatives are continuous. Polynomials are
:math:`C^\\infty` between knots, so the smoothness of a spline is decided at the knots: the
left and right limits of the value (:math:`C^0`), of the slope (:math:`C^1`) and of the
second derivative (:math:`C^2`) must agree there.

Three curves through the same keys show three orders of continuity at the middle knot:
linear keys (:math:`C^0`), Blender's ``auto_clamped`` Bézier handles (:math:`C^1`: the
handles are aligned, the curvature jumps), and the ``natural`` cubic spline
(:math:`C^2`: slopes solved so that the second derivative matches too).
"""

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc

times, values = [0, 10, 24], [0.0, 1.0, 0.2]
curves = {
    "linear (C0)": mc.Curve([mc.Key(t, v, interp="linear") for t, v in zip(times, values, strict=True)]),
    "auto_clamped (C1)": mc.Curve([mc.Key(t, v, tangent="auto_clamped") for t, v in zip(times, values, strict=True)],
                                  auto_smoothing="none"),
    "natural (C2)": mc.Curve([mc.Key(t, v, tangent="natural") for t, v in zip(times, values, strict=True)]),
}

# %%
# The one-sided limits at the knot ``t = 10`` measure the continuity; ``Piecewise.continuity``
# reports the highest order whose limits agree.
for name, curve in curves.items():
    jumps = []
    for k in range(3):
        left, right = curve.piecewise.knot_limits(derivative=k)
        jumps.append(float(abs(right[0] - left[0])))
    print(f"{name:18s} jumps of f, f', f'' at t=10: {jumps[0]:.3g} {jumps[1]:.3g} {jumps[2]:.3g};"
          f" continuity {curve.piecewise.continuity(max_order=2)[0]}")

t = np.linspace(0, 24, 481)
fig, axes = plt.subplots(3, 1, figsize=(7, 6.5), sharex=True)
for name, curve in curves.items():
    for k, ax in enumerate(axes):
        ax.plot(t, curve(t, derivative=k), label=name)
for k, ax in enumerate(axes):
    ax.axvline(10, color="0.8", zorder=0)
    ax.set_ylabel(["f", "f'", "f''"][k])
axes[0].plot(times, values, "ko")
axes[0].legend(loc="lower center", fontsize="small")
axes[-1].set_xlabel("frame")
fig.suptitle("Value, slope and curvature at a knot")
fig.tight_layout()

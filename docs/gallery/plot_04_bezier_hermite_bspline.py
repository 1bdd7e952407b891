"""
Bézier, Hermite and B-spline controls
=====================================

The same cubic segments can be controlled three ways.

* **Hermite**: values and slopes at both ends, :math:`[p_0, p_1, m_0, m_1]`, the form of USD's
  and Maya's non-weighted tangents and glTF's ``CUBICSPLINE``. The segment is
  :math:`p(u) = h_{00} p_0 + h_{10} h m_0 + h_{01} p_1 + h_{11} h m_1` with
  :math:`h_{00} = 2u^3 - 3u^2 + 1`, :math:`h_{10} = u^3 - 2u^2 + u`,
  :math:`h_{01} = -2u^3 + 3u^2`, :math:`h_{11} = u^3 - u^2`.
* **Bézier**: four control ordinates per segment, the handles of a graph editor. A Hermite
  segment is the Bézier one with inner control points a third of the way along the tangents:
  :math:`[p_0,\\ p_0 + h m_0/3,\\ p_1 - h m_1/3,\\ p_1]`.
* **B-spline**: control points that the curve does not pass through; every piece of a cubic
  B-spline with simple knots is :math:`C^2` with its neighbours, whatever the control points.

Below, a keyed curve with Hermite slopes, its Bézier handles drawn from
:func:`motioncurves.basis.change_of_basis`, and a cubic B-spline with the keys as control points.
"""

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc
from motioncurves import basis
from motioncurves.bspline import BSplineCurve

times = np.array([0.0, 8.0, 16.0, 24.0])
values = np.array([0.0, 1.0, 0.3, 0.8])
hermite = mc.Curve([mc.Key(t, v, tangent="catmull_rom") for t, v in zip(times, values, strict=True)],
                   weighted=False)

# %%
# Each segment's Hermite data, converted to Bézier ordinates by the exact change-of-basis matrix
# (for a segment of length ``h`` the slopes are per frame).
slopes_left, slopes_right = [], []
for i in range(3):
    h = times[i + 1] - times[i]
    p0, p1 = values[i], values[i + 1]
    m0 = hermite(times[i], derivative=1)
    m1 = hermite(times[i + 1] - 1e-9, derivative=1)
    bez = basis.change_of_basis("hermite", "bernstein", 3, h) @ np.array([p0, p1, m0, m1])
    print(f"segment {i}: Hermite [p0 p1 m0 m1] = {np.round([p0, p1, m0, m1], 4)} -> Bezier {np.round(bez, 4)}")
    slopes_left.append((times[i] + h / 3, bez[1]))
    slopes_right.append((times[i + 1] - h / 3, bez[2]))

# %%
# A cubic B-spline with the same four numbers as control points, clamped at the ends so that it
# starts and ends at them; its one interior knot is :math:`C^2`.
knots = (0.0, 0.0, 0.0, 0.0, 12.0, 24.0, 24.0, 24.0, 24.0)
bspline = BSplineCurve(3, knots, (0.0, 1.4, -0.2, 1.2, 0.8))
print("B-spline continuity at its interior knot:", bspline.piecewise.continuity())

t = np.linspace(0, 24, 481)
fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
ax0.plot(t, hermite(t), label="Hermite (Catmull-Rom slopes)")
for (tl, vl), (tr, vr), i in zip(slopes_left, slopes_right, range(3), strict=True):
    ax0.plot([times[i], tl], [values[i], vl], "o-", color="C1", ms=4, lw=1)
    ax0.plot([times[i + 1], tr], [values[i + 1], vr], "o-", color="C1", ms=4, lw=1)
ax0.plot(times, values, "ks", label="keys")
ax0.set_title("Hermite keys and their Bézier handles")
ax0.legend(fontsize="small")
ax1.plot(t, bspline(t), color="C2", label="cubic B-spline")
grev = [np.mean(knots[j + 1:j + 4]) for j in range(5)]  # Greville abscissae: where each control point acts
ax1.plot(grev, bspline.control, "o--", color="0.5", label="control polygon")
ax1.set_title("B-spline: control points off the curve")
ax1.legend(fontsize="small")
for ax in (ax0, ax1):
    ax.set_xlabel("frame")
fig.tight_layout()

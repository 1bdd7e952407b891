"""
Lerping: the piecewise-linear spline
====================================

A motion curve is one animated parameter as a function of time. The simplest spline that can
show continuous motion is piecewise linear: the animator gives *knots* :math:`t_i` and values
:math:`f_i` (control points), and on :math:`[t_i, t_{i+1}]`

.. math::

    f(t) = f_i \\frac{t_{i+1} - t}{t_{i+1} - t_i} + f_{i+1} \\frac{t - t_i}{t_{i+1} - t_i}.

That is the ``linear`` interpolation of a :class:`~motioncurves.keys.Key`. It interpolates its
control points and is continuous (:math:`C^0`), but its velocity, the first derivative, is
piecewise constant and jumps at every knot.
"""

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc

times = [0, 8, 14, 24]
values = [0.0, 2.0, 1.2, 2.6]
curve = mc.Curve([mc.Key(t, v, interp="linear") for t, v in zip(times, values, strict=True)])

# %%
# The lerp formula by hand agrees with the library on every sample:
t = np.linspace(0, 24, 241)
i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
t0, t1 = np.take(times, i), np.take(times, i + 1)
f0, f1 = np.take(values, i), np.take(values, i + 1)
by_hand = f0 * (t1 - t) / (t1 - t0) + f1 * (t - t0) / (t1 - t0)
print("largest difference from the formula:", float(np.max(np.abs(by_hand - curve(t)))))

# %%
# The value is continuous at every knot; the velocity jumps there. ``Piecewise.knot_limits``
# gives both one-sided limits of a derivative at each interior knot.
left, right = curve.piecewise.knot_limits(derivative=1)
print("velocity arriving at the knots:", left)
print("velocity leaving the knots:   ", right)
print("continuity order at the knots:", curve.piecewise.continuity())

fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(7, 4.5), sharex=True)
ax0.plot(t, curve(t), color="C0")
ax0.plot(times, values, "o", color="k", label="control points $(t_i, f_i)$")
ax0.set_ylabel("f(t)")
ax0.legend(loc="upper left")
ax1.plot(t, curve(t, derivative=1), color="C1")
ax1.set_ylabel("f'(t), per frame")
ax1.set_xlabel("frame")
for ax in (ax0, ax1):
    for k in times[1:-1]:
        ax.axvline(k, color="0.85", zorder=0)
fig.suptitle("A piecewise-linear motion curve and its velocity")
fig.tight_layout()

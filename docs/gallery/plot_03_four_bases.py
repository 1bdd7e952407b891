"""
One cubic in four bases, and the change of basis
================================================

A polynomial of degree :math:`d` is a vector in a :math:`(d+1)`-dimensional space; a basis turns
it into :math:`d+1` coefficients. The notes' cubic is written four ways:

.. math::

    t^3 + 2t^2 - t + 3
    = ((t+2)t-1)t+3
    = (t-1)^3 + 5(t-1)^2 + 6(t-1) + 5
    = 3(1-t)^3 + \\tfrac{8}{3}\\,3(1-t)^2 t + 3\\cdot 3(1-t)t^2 + 5t^3.

The first is the power basis (Horner's rule evaluates the second form with the same
coefficients), the third the power basis shifted to :math:`t_0 = 1`, the last the Bernstein
(Bézier) basis on :math:`[0, 1]`. On a segment :math:`[t_0, t_0 + h]` the cubic Hermite basis
holds the end values and slopes :math:`[p_0, p_1, m_0, m_1]`. A change of basis is a matrix
:math:`M` with ``new = M @ old``; :mod:`motioncurves.basis` derives every such matrix exactly in
rational arithmetic.
"""

from fractions import Fraction

import matplotlib.pyplot as plt
import numpy as np

from motioncurves import basis

power = np.array([3.0, -1.0, 2.0, 1.0])  # lowest power first: 3 - t + 2t^2 + t^3

print("shifted to t0 = 1:", basis.shift_power(power, 1.0))        # eq. 7: [5, 6, 5, 1]
print("Bernstein on [0, 1]:", basis.convert(power, "power", "bernstein"))  # eq. 8: [3, 8/3, 3, 5]
print("Hermite on [0, 1]:", basis.convert(power, "power", "hermite"))      # p(0), p(1), p'(0), p'(1)

# %%
# The matrices themselves, exactly. ``power -> bernstein`` is lower triangular with entries
# :math:`C(j, i) / C(d, i)`; its inverse has integer entries.
print(np.vectorize(str)(basis.power_to_bernstein_exact(3)))
print(np.vectorize(str)(basis.bernstein_to_power_exact(3)))
exact = basis.power_to_bernstein_exact(3) @ np.array([Fraction(3), Fraction(-1), Fraction(2), Fraction(1)],
                                                     dtype=object)
print("exact Bernstein coefficients:", [str(c) for c in exact])

# %%
# The same curve drawn from each representation, with the Bernstein basis functions scaled by
# their coefficients (the Bézier control polygon is the dashed line).
u = np.linspace(0, 1, 201)
bern = basis.convert(power, "power", "bernstein")
fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(9, 3.6))
ax0.plot(u, basis.horner(power, u), lw=4, alpha=0.35, label="power (Horner)")
ax0.plot(u, basis.horner(basis.shift_power(power, 1.0), u - 1.0), "--", label="shifted power")
ax0.plot(u, basis.bernstein_eval(bern, u), ":", lw=2, label="Bernstein (de Casteljau)")
ax0.plot(np.linspace(0, 1, 4), bern, "o--", color="0.4", label="control polygon")
ax0.legend(fontsize="small")
ax0.set_title("one cubic, three evaluations")
for j, b in enumerate(basis.bernstein_basis(3, u).T):
    ax1.plot(u, bern[j] * b, label=f"$b_{j} B_{{{j},3}}(u)$")
ax1.set_title("Bernstein terms")
ax1.legend(fontsize="small")
fig.tight_layout()

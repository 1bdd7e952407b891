"""Tests for motioncurves.basis: exact change-of-basis matrices, evaluation, elevation/reduction.

Independent references used: the notes' worked example (section 3.3), numpy.polynomial
(polyval/polyder/Legendre), scipy.interpolate (PPoly, BPoly, BSpline), the classical Hermite basis
functions and Bezier handle formula, and Gauss-Legendre quadrature for the L2 projections.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction
from typing import Any

import numpy as np
import numpy.polynomial.legendre as npleg
import numpy.polynomial.polynomial as npp
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BPoly, BSpline, PPoly

from motioncurves import basis as mb

EPS = np.finfo(np.float64).eps
SEED_POWER = [3, -1, 2, 1]  # t^3 + 2t^2 - t + 3, lowest power first
SEED_SHIFTED = [5, 6, 5, 1]  # (t-1)^3 + 5(t-1)^2 + 6(t-1) + 5
SEED_BERNSTEIN = [Fraction(3), Fraction(8, 3), Fraction(3), Fraction(5)]

coef_floats = st.floats(-100.0, 100.0, allow_nan=False, allow_infinity=False)
unit_floats = st.floats(0.0, 1.0, allow_nan=False)
# per-test settings (no global profile: other test modules keep their own hypothesis settings)
HYPO = settings(deadline=None, max_examples=80)


def frac_array(values: Any) -> np.ndarray:
    out = np.empty(len(values), dtype=object)
    for i, v in enumerate(values):
        out[i] = Fraction(v)
    return out


def assert_within(actual: Any, desired: Any, tol: Any) -> None:
    """|actual - desired| <= tol elementwise (tol may be an array, unlike assert_allclose's atol)."""
    actual, desired = np.asarray(actual, dtype=float), np.asarray(desired, dtype=float)
    err = np.abs(actual - desired)
    bad = ~(err <= tol)
    assert not np.any(bad), f"max error {np.max(err):.3e} exceeds tolerance; worst at {np.argmax(err - tol)}"


def seed_poly(t: np.ndarray) -> np.ndarray:
    return t**3 + 2 * t**2 - t + 3


@st.composite
def polys(draw: st.DrawFn, min_degree: int = 0, max_degree: int = 7) -> np.ndarray:
    d = draw(st.integers(min_degree, max_degree))
    return np.array(draw(st.lists(coef_floats, min_size=d + 1, max_size=d + 1)))


@st.composite
def points(draw: st.DrawFn, lo: float = 0.0, hi: float = 1.0) -> np.ndarray:
    return np.array(draw(st.lists(st.floats(lo, hi, allow_nan=False), min_size=1, max_size=12)))


def basis_pairs(max_degree: int = 7) -> list[tuple[str, str, int]]:
    out: list[tuple[str, str, int]] = []
    for d in range(max_degree + 1):
        names = [b for b in mb.BASES if b != "hermite" or d == 3]
        out += [(s, t, d) for s, t in itertools.product(names, names)]
    return out


def hermite_reference(data: np.ndarray, u: np.ndarray, h: float) -> np.ndarray:
    """Classical cubic Hermite basis functions (typed in here as an independent reference)."""
    p0, p1, m0, m1 = data
    h00 = 2 * u**3 - 3 * u**2 + 1
    h10 = u**3 - 2 * u**2 + u
    h01 = -2 * u**3 + 3 * u**2
    h11 = u**3 - u**2
    return h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1


def g_scale(name: str, d: int, h: float) -> np.ndarray:
    """Time-unit -> unit-interval scaling of each basis' coefficients (from the definitions)."""
    if name == "power":
        return h ** np.arange(d + 1, dtype=float)
    if name == "bernstein":
        return np.ones(d + 1)
    return np.array([1.0, 1.0, h, h])


# ---------------------------------------------------------------------------------------------
# the notes' worked example (section 3.3, equations 5-8)
# ---------------------------------------------------------------------------------------------


class TestSeedExample:
    def test_shift_exact(self) -> None:
        a = frac_array(SEED_POWER)
        assert list(mb.shift_power(a, Fraction(1))) == SEED_SHIFTED
        assert list(mb.shift_power(a, 1)) == SEED_SHIFTED
        assert list(mb.shift_matrix_exact(3, 1) @ a) == SEED_SHIFTED
        # and back again
        assert list(mb.shift_power(frac_array(SEED_SHIFTED), -1)) == SEED_POWER

    def test_shift_float(self) -> None:
        np.testing.assert_array_equal(mb.shift_power(np.array(SEED_POWER, float), 1.0), SEED_SHIFTED)
        np.testing.assert_array_equal(mb.shift_matrix(3, 1.0) @ np.array(SEED_POWER, float), SEED_SHIFTED)

    def test_bernstein_exact(self) -> None:
        b = mb.power_to_bernstein_exact(3) @ frac_array(SEED_POWER)
        assert list(b) == SEED_BERNSTEIN
        assert all(isinstance(v, Fraction) for v in b)
        assert list(mb.bernstein_to_power_exact(3) @ frac_array(SEED_BERNSTEIN)) == SEED_POWER
        assert list(mb.convert(frac_array(SEED_POWER), "power", "bernstein")) == SEED_BERNSTEIN

    def test_bernstein_float(self) -> None:
        b = mb.power_to_bernstein(3) @ np.array(SEED_POWER, float)
        np.testing.assert_allclose(b, [3.0, 8.0 / 3.0, 3.0, 5.0], rtol=2 * EPS, atol=0)
        np.testing.assert_allclose(mb.bernstein_to_power(3) @ b, SEED_POWER, rtol=0, atol=8 * EPS)

    def test_all_forms_evaluate_equal(self) -> None:
        t = np.linspace(-1.0, 2.0, 31)
        ref = seed_poly(t)
        np.testing.assert_allclose(mb.horner(SEED_POWER, t), ref, rtol=1e-14)
        # eq. (6), the nested Horner form
        np.testing.assert_allclose(((t + 2) * t - 1) * t + 3, ref, rtol=1e-14)
        # eq. (7), powers of (t - 1)
        np.testing.assert_allclose(mb.horner(SEED_SHIFTED, t - 1.0), ref, rtol=1e-14)
        # eq. (8), the Bezier form written out as in the notes
        bern = 3 * (1 - t) ** 3 + (8 / 3) * 3 * (1 - t) ** 2 * t + 3 * 3 * (1 - t) * t**2 + 5 * t**3
        np.testing.assert_allclose(bern, ref, rtol=1e-13)
        np.testing.assert_allclose(mb.bernstein_eval([3, 8 / 3, 3, 5], t), ref, rtol=1e-13)

    def test_exact_evaluation(self) -> None:
        for x in [Fraction(0), Fraction(1, 3), Fraction(-7, 5), Fraction(11, 4)]:
            want = x**3 + 2 * x**2 - x + 3
            assert mb.horner(frac_array(SEED_POWER), x)[()] == want
            assert mb.horner(frac_array(SEED_SHIFTED), x - 1)[()] == want
            assert mb.bernstein_eval(frac_array(SEED_BERNSTEIN), x)[()] == want

    def test_coefficient_order_versus_highest_first_tools(self) -> None:
        # the notes (and numpy.polyval / scipy PPoly) list [1, 2, -1, 3], highest first
        t = np.linspace(0.0, 1.0, 7)
        np.testing.assert_allclose(np.polyval([1, 2, -1, 3], t), mb.horner(SEED_POWER, t), rtol=1e-15)
        pp = PPoly(np.array(SEED_POWER, float)[::-1, None], [0.0, 1.0])
        np.testing.assert_allclose(pp(t), mb.horner(SEED_POWER, t), rtol=1e-15)
        bp = BPoly(np.array([3, 8 / 3, 3, 5])[:, None], [0.0, 1.0])
        np.testing.assert_allclose(bp(t), mb.horner(SEED_POWER, t), rtol=1e-14)

    def test_notes_degree_one_example(self) -> None:
        # eq. (16): [a0, a0 + a1] = [[1, 0], [1, 1]] [a0, a1]
        assert mb.power_to_bernstein_exact(1).tolist() == [[1, 0], [1, 1]]


# ---------------------------------------------------------------------------------------------
# exactness of the derived matrices
# ---------------------------------------------------------------------------------------------


class TestExactMatrices:
    @pytest.mark.parametrize("d", range(13))
    def test_power_bernstein_exact_inverse(self, d: int) -> None:
        # derived from two independent formulas, so this is a genuine check
        p2b = mb.power_to_bernstein_exact(d)
        b2p = mb.bernstein_to_power_exact(d)
        eye = np.eye(d + 1, dtype=int).tolist()
        assert (p2b @ b2p).tolist() == eye
        assert (b2p @ p2b).tolist() == eye
        assert all(isinstance(v, Fraction) for v in p2b.ravel())

    @pytest.mark.parametrize("d", range(9))
    def test_bernstein_to_power_columns_are_basis_polynomials(self, d: int) -> None:
        # column j of B->P must be the power expansion of B_{j,d}(u) = C(d,j) u^j (1-u)^(d-j)
        b2p = mb.bernstein_to_power_exact(d)
        for j in range(d + 1):
            poly = npp.polymul(npp.polypow([0, 1], j), npp.polypow([1, -1], d - j)) * math.comb(d, j)
            poly = np.pad(poly, (0, d + 1 - len(poly)))
            assert [float(v) for v in b2p[:, j]] == list(poly)

    def test_cached_floats_are_correctly_rounded(self) -> None:
        pairs: list[tuple[np.ndarray, np.ndarray]] = []
        for d in range(11):
            pairs.append((mb.power_to_bernstein(d), mb.power_to_bernstein_exact(d)))
            pairs.append((mb.bernstein_to_power(d), mb.bernstein_to_power_exact(d)))
            pairs.append((mb.uniform_bspline_matrix(d), mb.uniform_bspline_matrix_exact(d)))
            pairs.append((mb.elevation_matrix(d, 2), mb.elevation_matrix_exact(d, 2)))
            pairs.append((mb.reduction_matrix(d + 2, d), mb.reduction_matrix_exact(d + 2, d)))
        for tension in [0.0, 0.5, -0.25, 0.1]:
            pairs.append((mb.cardinal_matrix(tension), mb.cardinal_matrix_exact(tension)))
        pairs.append((mb.hermite_to_power(), mb.hermite_to_power_exact()))
        for fl, ex in pairs:
            assert fl.dtype == np.float64 and ex.dtype == object
            assert fl.tolist() == [[float(v) for v in row] for row in ex]

    @pytest.mark.parametrize("h", [1e-6, 1e-3, 0.3, 1.0, 7.0, 1e3, 1e6])
    def test_h_dependent_floats_close_to_exact(self, h: float) -> None:
        for s, t, d in basis_pairs(5):
            fl = mb.change_of_basis(s, t, d, h)
            ex = np.array(mb.change_of_basis_exact(s, t, d, h).astype(float), dtype=float)
            np.testing.assert_allclose(fl, ex, rtol=8 * EPS, atol=0, err_msg=f"{s}->{t} d={d}")

    def test_cached_arrays_are_read_only(self) -> None:
        m = mb.power_to_bernstein(4)
        with pytest.raises(ValueError):
            m[0, 0] = 5.0
        assert mb.power_to_bernstein(4)[0, 0] == 1.0
        assert not mb.catmull_rom_matrix().flags.writeable
        assert not mb.change_of_basis("power", "bernstein", 3).flags.writeable

    def test_exact_arrays_are_fresh(self) -> None:
        m = mb.power_to_bernstein_exact(2)
        m[0, 0] = Fraction(99)
        assert mb.power_to_bernstein_exact(2)[0, 0] == 1

    def test_exact_h_conversion_uses_the_float_value(self) -> None:
        # 0.1 as a float is not 1/10; the exact matrix must use the float's exact value
        m = mb.scale_matrix_exact(1, 0.1)
        assert m[1, 1] == 1 / Fraction(0.1)
        assert m[1, 1] != 10


# ---------------------------------------------------------------------------------------------
# round trips and conditioning
# ---------------------------------------------------------------------------------------------


class TestRoundTrips:
    @pytest.mark.parametrize(("src", "dst", "d"), basis_pairs(7))
    def test_round_trip_identity_unit(self, src: str, dst: str, d: int) -> None:
        fwd = mb.change_of_basis(src, dst, d)
        back = mb.change_of_basis(dst, src, d)
        eye = np.eye(d + 1)
        assert np.max(np.abs(back @ fwd - eye)) <= 1e-12
        assert np.max(np.abs(fwd @ back - eye)) <= 1e-12
        assert mb.roundtrip_error(src, dst, d) <= 1e-12

    @pytest.mark.parametrize("h", [1e-6, 1e-3, 0.25, 4.0, 1e3, 1e6])
    @pytest.mark.parametrize(("src", "dst", "d"), basis_pairs(7))
    def test_round_trip_identity_scaled(self, src: str, dst: str, d: int, h: float) -> None:
        # in time units entries scale like h^k; in unit-interval units the round trip is I
        fwd = mb.change_of_basis(src, dst, d, h)
        back = mb.change_of_basis(dst, src, d, h)
        g = g_scale(src, d, h)
        unit_rt = g[:, None] * (back @ fwd) / g[None, :]
        assert np.max(np.abs(unit_rt - np.eye(d + 1))) <= 1e-12

    @pytest.mark.parametrize("d", range(8))
    def test_conditioning_growth_documented(self, d: int) -> None:
        # ||B->P||_inf = max_i C(d,i) 2^i and ||P->B||_inf = d+1, as stated in the docstring
        b2p = mb.bernstein_to_power(d)
        p2b = mb.power_to_bernstein(d)
        assert np.abs(b2p).sum(axis=1).max() == max(math.comb(d, i) * 2**i for i in range(d + 1))
        assert np.abs(p2b).sum(axis=1).max() == pytest.approx(d + 1, rel=1e-15)

    def test_composition_consistency(self) -> None:
        for h in [1.0, 0.01, 50.0]:
            for a, b, c in itertools.product(mb.BASES, repeat=3):
                direct = mb.change_of_basis(a, c, 3, h)
                via = mb.change_of_basis(b, c, 3, h) @ mb.change_of_basis(a, b, 3, h)
                g = g_scale(a, 3, h)
                gc = g_scale(c, 3, h)
                np.testing.assert_allclose(
                    gc[:, None] * via / g[None, :], gc[:, None] * direct / g[None, :], atol=1e-13
                )

    @HYPO
    @given(polys())
    def test_power_round_trip_vectors(self, a: np.ndarray) -> None:
        d = len(a) - 1
        scale = max(1.0, float(np.max(np.abs(a))))
        for name in mb.BASES:
            if name == "hermite" and d != 3:
                continue
            back = mb.convert(mb.convert(a, "power", name), name, "power")
            np.testing.assert_allclose(back, a, rtol=0, atol=1e-11 * scale)

    @HYPO
    @given(polys(), points(), st.sampled_from([1.0, 1e-3, 0.5, 3.0, 1e3]))
    def test_every_basis_evaluates_the_same(self, b: np.ndarray, u: np.ndarray, h: float) -> None:
        # start from Bernstein ordinates (natural scale of values on the segment)
        d = len(b) - 1
        scale = max(1.0, float(np.max(np.abs(b))))
        tol = 1e-11 * scale
        ref = BPoly(b[:, None], [0.0, 1.0])(u)
        np.testing.assert_allclose(mb.bernstein_eval(b, u), ref, atol=tol, rtol=0)
        np.testing.assert_allclose(mb.bernstein_basis(d, u) @ b, ref, atol=tol, rtol=0)
        power_s = mb.convert(b, "bernstein", "power", h)  # powers of s = t - t0 on [0, h]
        np.testing.assert_allclose(mb.horner(power_s, u * h), ref, atol=tol, rtol=0)
        power_u = mb.bernstein_to_power(d) @ b
        np.testing.assert_allclose(mb.horner(power_u, u), ref, atol=tol, rtol=0)
        if d == 3:
            herm = mb.convert(b, "bernstein", "hermite", h)
            np.testing.assert_allclose(hermite_reference(herm, u, h), ref, atol=tol, rtol=0)
            herm2 = mb.convert(power_s, "power", "hermite", h)
            np.testing.assert_allclose(herm2[:2], herm[:2], atol=tol, rtol=0)
            np.testing.assert_allclose(h * herm2[2:], h * herm[2:], atol=tol, rtol=0)


# ---------------------------------------------------------------------------------------------
# Horner, shifts and scales
# ---------------------------------------------------------------------------------------------


class TestHorner:
    @HYPO
    @given(polys(max_degree=9), points(-3.0, 3.0), st.integers(0, 11))
    def test_derivatives_match_numpy(self, a: np.ndarray, x: np.ndarray, m: int) -> None:
        der = npp.polyder(a, m) if m <= len(a) - 1 else np.zeros(1)
        want = npp.polyval(x, der)
        scale = npp.polyval(np.abs(x), np.abs(der)) + 1.0
        assert_within(mb.horner(a, x, derivative=m), want, 1e-13 * scale)

    def test_exact_derivatives(self) -> None:
        a = frac_array([Fraction(1, 3), -2, Fraction(5, 7), 4, Fraction(-1, 9)])
        x = Fraction(3, 5)
        for m in range(7):
            coeffs = [Fraction(v) for v in a]
            for _ in range(m):
                coeffs = [k * coeffs[k] for k in range(1, len(coeffs))] or [Fraction(0)]
            want = sum((c * x**k for k, c in enumerate(coeffs)), Fraction(0))
            got = mb.horner(a, x, derivative=m)[()]
            assert got == want, m

    def test_broadcasting(self) -> None:
        rng = np.random.default_rng(1)
        c = rng.normal(size=(5, 4))  # four quartics
        x = rng.uniform(-1, 1, size=4)
        got = mb.horner(c, x)
        assert got.shape == (4,)
        np.testing.assert_allclose(got, [npp.polyval(x[s], c[:, s]) for s in range(4)], rtol=1e-13)
        xs = rng.uniform(-1, 1, size=6)
        grid = mb.horner(c, xs[:, None], derivative=2)
        assert grid.shape == (6, 4)
        want = np.array([[npp.polyval(xi, npp.polyder(c[:, s], 2)) for s in range(4)] for xi in xs])
        np.testing.assert_allclose(grid, want, rtol=1e-12)
        assert mb.horner([2.0], xs).shape == (6,)
        np.testing.assert_array_equal(mb.horner([2.0], xs), 2.0)
        np.testing.assert_array_equal(mb.horner(c, x, derivative=5), np.zeros(4))
        assert mb.horner([1, 2, 3], 2.0).shape == ()

    def test_rejects_bad_input(self) -> None:
        with pytest.raises(ValueError):
            mb.horner([1.0], 0.0, derivative=-1)
        with pytest.raises(ValueError):
            mb.horner([], 0.0)
        with pytest.raises(TypeError):
            mb.horner([1.0], 0.0, derivative=1.5)  # type: ignore[arg-type]


class TestShiftScale:
    @HYPO
    @given(polys(), st.floats(-5.0, 5.0), points(-2.0, 2.0))
    def test_shift_preserves_values(self, a: np.ndarray, c: float, x: np.ndarray) -> None:
        shifted = mb.shift_power(a, c)
        scale = npp.polyval(np.abs(x), np.abs(a)) + npp.polyval(np.abs(x - c), np.abs(shifted)) + 1.0
        assert_within(mb.horner(shifted, x - c), mb.horner(a, x), 1e-12 * scale)
        mat = mb.shift_matrix(len(a) - 1, c) @ a
        np.testing.assert_allclose(mat, shifted, rtol=1e-12, atol=1e-12 * float(np.abs(shifted).max() + 1))

    @HYPO
    @given(
        st.lists(st.fractions(max_denominator=50), min_size=1, max_size=8), st.fractions(max_denominator=20)
    )
    def test_shift_taylor_coefficients_exact(self, coeffs: list[Fraction], c: Fraction) -> None:
        a = frac_array(coeffs)
        shifted = mb.shift_power(a, c)
        # a'_j = p^(j)(c) / j!
        for j in range(len(a)):
            assert shifted[j] == mb.horner(a, c, derivative=j)[()] / math.factorial(j)
        assert list(mb.shift_matrix_exact(len(a) - 1, c) @ a) == list(shifted)

    def test_shift_composition_exact(self) -> None:
        a = frac_array([1, -2, Fraction(1, 3), 5, -1, 2])
        c1, c2 = Fraction(2, 3), Fraction(-5, 4)
        assert list(mb.shift_power(mb.shift_power(a, c1), c2)) == list(mb.shift_power(a, c1 + c2))

    def test_shift_array_origin(self) -> None:
        rng = np.random.default_rng(2)
        c = rng.normal(size=(4, 3))
        origins = np.array([0.5, -1.0, 2.0])
        got = mb.shift_power(c, origins)
        for s in range(3):
            np.testing.assert_allclose(got[:, s], mb.shift_power(c[:, s], origins[s]), rtol=1e-14)
        grid = mb.shift_power(c, np.array([[0.5], [-2.0]]))  # (2, 1) origins x 3 polynomials
        assert grid.shape == (4, 2, 3)
        np.testing.assert_allclose(grid[:, 1, 2], mb.shift_power(c[:, 2], -2.0), rtol=1e-14)
        np.testing.assert_allclose(grid[:, 0, 1], mb.shift_power(c[:, 1], 0.5), rtol=1e-14)
        mats = mb.shift_matrix(3, origins)
        assert mats.shape == (3, 4, 4)
        for s in range(3):
            np.testing.assert_allclose(mats[s] @ c[:, s], got[:, s], rtol=1e-13, atol=1e-14)

    @HYPO
    @given(polys(), st.floats(1e-4, 1e4), points())
    def test_scale_matrix(self, cu: np.ndarray, h: float, u: np.ndarray) -> None:
        d = len(cu) - 1
        cs = mb.scale_matrix(d, h) @ cu
        scale = npp.polyval(np.abs(u), np.abs(cu)) + 1.0
        assert_within(mb.horner(cs, u * h), mb.horner(cu, u), 1e-12 * scale)

    def test_scale_exact_inverse(self) -> None:
        for d in range(6):
            hs: list[Fraction | float] = [Fraction(3, 7), 1e-6, 2.5]
            for h in hs:
                m = mb.scale_matrix_exact(d, h) @ mb.scale_matrix_exact(d, 1 / Fraction(h))
                assert m.tolist() == np.eye(d + 1, dtype=int).tolist()

    def test_rejects_bad_h(self) -> None:
        for bad in [0.0, float("nan"), float("inf")]:
            with pytest.raises(ValueError):
                mb.scale_matrix(3, bad)
            with pytest.raises(ValueError):
                mb.hermite_to_power(bad)
            with pytest.raises(ValueError):
                mb.change_of_basis_exact("power", "bernstein", 2, bad)


# ---------------------------------------------------------------------------------------------
# Bernstein: basis, de Casteljau, elevation, reduction
# ---------------------------------------------------------------------------------------------


class TestBernstein:
    @pytest.mark.parametrize("d", range(9))
    def test_basis_partition_of_unity_and_bpoly(self, d: int) -> None:
        u = np.linspace(0.0, 1.0, 17)
        bb = mb.bernstein_basis(d, u)
        assert bb.shape == (17, d + 1)
        np.testing.assert_allclose(bb.sum(axis=1), 1.0, rtol=1e-14)
        assert np.all(bb >= 0)
        for j in range(d + 1):
            e = np.zeros(d + 1)
            e[j] = 1.0
            np.testing.assert_allclose(bb[:, j], BPoly(e[:, None], [0.0, 1.0])(u), rtol=1e-13, atol=1e-16)

    @HYPO
    @given(polys(max_degree=9), points(-0.5, 1.5), st.integers(0, 10))
    def test_de_casteljau_and_derivatives_vs_bpoly(self, b: np.ndarray, u: np.ndarray, m: int) -> None:
        bp = BPoly(b[:, None], [0.0, 1.0])
        want = bp.derivative(m)(u) if m > 0 else bp(u)
        want = np.zeros_like(u) if m > len(b) - 1 else want
        d = len(b) - 1
        # |m-th differences| <= 2^m max|b|; off [0, 1] de Casteljau amplifies by up to (|u|+|1-u|)^d = 2^d
        scale = math.perm(d, min(m, d)) * 2.0 ** (m + d) * float(np.abs(b).max()) + 1.0
        np.testing.assert_allclose(mb.bernstein_eval(b, u, derivative=m), want, rtol=0, atol=1e-13 * scale)

    def test_eval_broadcasting(self) -> None:
        rng = np.random.default_rng(3)
        ctrl = rng.normal(size=(4, 5))
        u = rng.uniform(size=5)
        got = mb.bernstein_eval(ctrl, u)
        assert got.shape == (5,)
        np.testing.assert_allclose(
            got, [float(BPoly(ctrl[:, [s]], [0, 1])(u[s])) for s in range(5)], rtol=1e-13
        )
        uu = np.linspace(0, 1, 7)
        grid = mb.bernstein_eval(ctrl, uu[:, None])
        assert grid.shape == (7, 5)
        np.testing.assert_allclose(grid, BPoly(ctrl[:, None, :], [0, 1])(uu), rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(grid, mb.bernstein_basis(3, uu) @ ctrl, rtol=1e-13, atol=1e-15)

    @HYPO
    @given(polys(max_degree=8), st.integers(0, 4), points())
    def test_elevation_preserves_values(self, b: np.ndarray, r: int, u: np.ndarray) -> None:
        e = mb.elevate(b, r)
        assert e.shape == (len(b) + r,)
        scale = float(np.abs(b).max()) + 1.0
        np.testing.assert_allclose(mb.bernstein_eval(e, u), mb.bernstein_eval(b, u), atol=1e-13 * scale)
        np.testing.assert_allclose(mb.elevation_matrix(len(b) - 1, r) @ b, e, rtol=0, atol=1e-13 * scale)

    def test_elevation_exact(self) -> None:
        b = frac_array([1, Fraction(-2, 3), 4, Fraction(5, 2)])
        for r in range(5):
            e = mb.elevate(b, r)
            assert list(e) == list(mb.elevation_matrix_exact(3, r) @ b)
            for x in [Fraction(0), Fraction(1, 7), Fraction(1, 2), Fraction(1)]:
                assert mb.bernstein_eval(e, x)[()] == mb.bernstein_eval(b, x)[()]
        assert list(mb.elevate(b, 0)) == list(b)

    def test_elevation_stacked(self) -> None:
        rng = np.random.default_rng(4)
        ctrl = rng.normal(size=(3, 2, 4))
        e = mb.elevate(ctrl, 2)
        assert e.shape == (5, 2, 4)
        np.testing.assert_allclose(e[:, 1, 2], mb.elevate(ctrl[:, 1, 2], 2), rtol=1e-15)

    @pytest.mark.parametrize("m", range(6))
    @pytest.mark.parametrize("r", range(1, 4))
    def test_reduction_exact_for_lower_degree(self, m: int, r: int) -> None:
        rng = np.random.default_rng(10 * m + r)
        q = rng.normal(size=m + 1)
        np.testing.assert_allclose(mb.reduce(mb.elevate(q, r), m), q, rtol=0, atol=1e-12)
        qf = frac_array([Fraction(int(v * 1000), 997) for v in q])
        assert list(mb.reduce(mb.elevate(qf, r), m)) == list(qf)
        prod = mb.reduction_matrix_exact(m + r, m) @ mb.elevation_matrix_exact(m, r)
        assert prod.tolist() == np.eye(m + 1, dtype=int).tolist()

    @HYPO
    @given(polys(min_degree=1, max_degree=8), st.data())
    def test_reduction_is_least_squares(self, b: np.ndarray, data: st.DataObject) -> None:
        n = len(b) - 1
        m = data.draw(st.integers(0, n - 1))
        q = mb.reduce(b, m)
        assert q.shape == (m + 1,)
        # (1) weighted least squares on Gauss-Legendre nodes = the exact L2 normal equations
        x, w = npleg.leggauss(n + 1)
        uq, wq = (x + 1) / 2, w / 2
        sw = np.sqrt(wq)[:, None]
        ref, *_ = np.linalg.lstsq(sw * mb.bernstein_basis(m, uq), sw[:, 0] * mb.bernstein_eval(b, uq), None)
        scale = float(np.abs(b).max()) + 1.0
        np.testing.assert_allclose(q, ref, rtol=0, atol=1e-12 * scale)
        # (2) the L2 projection is the truncated Legendre series on [0, 1]
        power = mb.bernstein_to_power(n) @ b
        leg = np.polynomial.Polynomial(power, domain=[0, 1], window=[0, 1]).convert(
            kind=np.polynomial.Legendre, domain=[0, 1]
        )
        trunc = leg.truncate(m + 1)
        uu = np.linspace(0, 1, 23)
        np.testing.assert_allclose(mb.bernstein_eval(q, uu), trunc(uu), rtol=0, atol=1e-11 * scale)
        # (3) the residual is orthogonal to every degree-m Bernstein polynomial
        resid = mb.bernstein_eval(b, uq) - mb.bernstein_eval(q, uq)
        np.testing.assert_allclose(mb.bernstein_basis(m, uq).T @ (wq * resid), 0.0, atol=1e-13 * scale)

    def test_reduction_beats_perturbations(self) -> None:
        rng = np.random.default_rng(5)
        b = rng.normal(size=7)
        q = mb.reduce(b, 3)
        x, w = npleg.leggauss(8)
        uq, wq = (x + 1) / 2, w / 2

        def err(c: np.ndarray) -> float:
            return float(np.sum(wq * (mb.bernstein_eval(b, uq) - mb.bernstein_eval(c, uq)) ** 2))

        best = err(q)
        for _ in range(50):
            assert err(q + 1e-3 * rng.normal(size=4)) > best

    def test_reduction_stacked_and_errors(self) -> None:
        rng = np.random.default_rng(6)
        ctrl = rng.normal(size=(6, 3))
        q = mb.reduce(ctrl, 2)
        assert q.shape == (3, 3)
        np.testing.assert_allclose(q[:, 1], mb.reduce(ctrl[:, 1], 2), rtol=1e-14)
        np.testing.assert_array_equal(mb.reduce(ctrl, 5), ctrl)
        with pytest.raises(ValueError):
            mb.reduce(ctrl, 6)
        with pytest.raises(ValueError):
            mb.reduce(ctrl, -1)


# ---------------------------------------------------------------------------------------------
# Hermite
# ---------------------------------------------------------------------------------------------


H_VALUES = [1e-6, 1e-3, 0.1, 0.5, 1.0, 3.0, 24.0, 1e3, 1e6]


class TestHermite:
    @pytest.mark.parametrize("h", H_VALUES)
    def test_reproduces_end_data(self, h: float) -> None:
        rng = np.random.default_rng(int(abs(np.log10(h)) * 10) + 1)
        for _ in range(20):
            data = rng.normal(size=4) * rng.choice([1e-3, 1.0, 1e3])
            a = mb.hermite_to_power(h) @ data
            p0, p1, m0, m1 = data
            # accuracy is relative to the natural scale of the segment, max(|p|, h |m|)
            scale = max(abs(p0), abs(p1), h * abs(m0), h * abs(m1))
            assert abs(mb.horner(a, 0.0) - p0) <= 64 * EPS * scale
            assert abs(mb.horner(a, h) - p1) <= 64 * EPS * scale
            assert abs(mb.horner(a, 0.0, derivative=1) - m0) <= 64 * EPS * scale / h
            assert abs(mb.horner(a, h, derivative=1) - m1) <= 64 * EPS * scale / h
            back = mb.power_to_hermite(h) @ a
            np.testing.assert_allclose(back[:2], data[:2], rtol=0, atol=64 * EPS * scale)
            np.testing.assert_allclose(back[2:], data[2:], rtol=0, atol=64 * EPS * scale / h)

    @pytest.mark.parametrize("h", [*H_VALUES, Fraction(2, 3)])
    def test_reproduces_end_data_exactly(self, h: float | Fraction) -> None:
        data = frac_array([Fraction(3, 2), -7, Fraction(1, 3), Fraction(-5, 11)])
        a = mb.hermite_to_power_exact(h) @ data
        hf = Fraction(h)
        assert mb.horner(a, Fraction(0))[()] == data[0]
        assert mb.horner(a, hf)[()] == data[1]
        assert mb.horner(a, Fraction(0), derivative=1)[()] == data[2]
        assert mb.horner(a, hf, derivative=1)[()] == data[3]
        # explicit textbook coefficients
        p0, p1, m0, m1 = data
        assert list(a) == [
            p0,
            m0,
            (3 * (p1 - p0) / hf - 2 * m0 - m1) / hf,
            (2 * (p0 - p1) / hf + m0 + m1) / hf**2,
        ]

    @pytest.mark.parametrize("h", H_VALUES)
    def test_bernstein_handles(self, h: float) -> None:
        data = np.array([0.7, -1.3, 2.5, -0.4])
        p0, p1, m0, m1 = data
        want = np.array([p0, p0 + h * m0 / 3, p1 - h * m1 / 3, p1])
        scale = max(1.0, h)
        np.testing.assert_allclose(mb.hermite_to_bernstein(h) @ data, want, rtol=0, atol=8 * EPS * scale)
        back = mb.bernstein_to_hermite(h) @ want
        np.testing.assert_allclose(back[:2], data[:2], atol=64 * EPS * scale)
        np.testing.assert_allclose(back[2:], data[2:], atol=64 * EPS * scale / h)
        ex = mb.hermite_to_bernstein_exact(h) @ frac_array(data)
        hf = Fraction(h)
        fd = [Fraction(v) for v in data]
        assert list(ex) == [fd[0], fd[0] + hf * fd[2] / 3, fd[1] - hf * fd[3] / 3, fd[1]]

    def test_unit_matrix_is_classical_basis(self) -> None:
        u = np.linspace(0, 1, 11)
        rng = np.random.default_rng(7)
        for _ in range(5):
            data = rng.normal(size=4)
            np.testing.assert_allclose(
                mb.horner(mb.hermite_to_power() @ data, u), hermite_reference(data, u, 1.0), atol=1e-14
            )

    def test_array_h(self) -> None:
        hs = np.array([1e-3, 0.5, 2.0, 1e4])
        stacked = mb.hermite_to_power(hs)
        assert stacked.shape == (4, 4, 4)
        for k, h in enumerate(hs):
            np.testing.assert_array_equal(stacked[k], mb.hermite_to_power(float(h)))
        assert mb.change_of_basis("power", "bernstein", 5, hs).shape == (4, 6, 6)

    def test_hermite_requires_cubic(self) -> None:
        with pytest.raises(ValueError):
            mb.change_of_basis("hermite", "power", 2)
        with pytest.raises(ValueError):
            mb.change_of_basis("bernstein", "hermite", 4)
        with pytest.raises(ValueError):
            mb.change_of_basis("power", "chebyshev", 3)
        with pytest.raises(ValueError):
            mb.change_of_basis("power", "bernstein", -1)
        assert mb.BASES == ("power", "bernstein", "hermite")


# ---------------------------------------------------------------------------------------------
# cardinal / Catmull-Rom and uniform B-splines
# ---------------------------------------------------------------------------------------------


class TestCardinal:
    @pytest.mark.parametrize("tension", [0.0, 0.5, 1.0, -0.5, 0.25])
    def test_interpolates_with_documented_tangents(self, tension: float) -> None:
        rng = np.random.default_rng(8)
        g = rng.normal(size=(4, 6))  # six independent geometries
        a = mb.cardinal_matrix(tension) @ g
        s = (1 - tension) / 2
        np.testing.assert_allclose(mb.horner(a, 0.0), g[1], atol=1e-14)
        np.testing.assert_allclose(mb.horner(a, 1.0), g[2], atol=1e-14)
        np.testing.assert_allclose(mb.horner(a, 0.0, derivative=1), s * (g[2] - g[0]), atol=1e-14)
        np.testing.assert_allclose(mb.horner(a, 1.0, derivative=1), s * (g[3] - g[1]), atol=1e-14)

    @pytest.mark.parametrize("tension", [Fraction(0), Fraction(1, 3), Fraction(-2, 5), 0.1])
    def test_exact(self, tension: Fraction | float) -> None:
        g = frac_array([Fraction(1, 2), 3, Fraction(-4, 3), 7])
        a = mb.cardinal_matrix_exact(tension) @ g
        s = (1 - Fraction(tension)) / 2
        assert mb.horner(a, Fraction(0))[()] == g[1]
        assert mb.horner(a, Fraction(1))[()] == g[2]
        assert mb.horner(a, Fraction(0), derivative=1)[()] == s * (g[2] - g[0])
        assert mb.horner(a, Fraction(1), derivative=1)[()] == s * (g[3] - g[1])

    def test_catmull_rom_literature_matrix(self) -> None:
        # the standard matrix (rows = powers of u, lowest first), used here only as a reference
        lit = [[0, 2, 0, 0], [-1, 0, 1, 0], [2, -5, 4, -1], [-1, 3, -3, 1]]
        assert (2 * mb.catmull_rom_matrix_exact()).tolist() == lit
        np.testing.assert_array_equal(mb.catmull_rom_matrix(), mb.cardinal_matrix(0.0))
        np.testing.assert_array_equal(2 * mb.catmull_rom_matrix(), lit)

    def test_c1_across_segments(self) -> None:
        rng = np.random.default_rng(9)
        pts = rng.normal(size=9)
        for tension in [0.0, 0.4]:
            m = mb.cardinal_matrix(tension)
            segs = [m @ pts[i - 1 : i + 3] for i in range(1, 6)]
            for left, right in itertools.pairwise(segs):
                assert mb.horner(left, 1.0) == pytest.approx(mb.horner(right, 0.0), abs=1e-14)
                assert mb.horner(left, 1.0, 1) == pytest.approx(mb.horner(right, 0.0, 1), abs=1e-14)
        # Catmull-Rom reproduces straight lines: geometry [0, 1, 2, 3] gives 1 + u
        np.testing.assert_allclose(mb.catmull_rom_matrix() @ np.arange(4.0), [1.0, 1.0, 0.0, 0.0], atol=1e-15)


class TestUniformBSpline:
    @pytest.mark.parametrize("d", range(6))
    def test_agrees_with_scipy(self, d: int) -> None:
        rng = np.random.default_rng(20 + d)
        n = d + 6
        ctrl = rng.normal(size=n)
        knots = np.arange(n + d + 1, dtype=float)  # uniform knots 0, 1, ..., n+d
        spline = BSpline(knots, ctrl, d, extrapolate=False)
        m = mb.uniform_bspline_matrix(d)
        u = np.linspace(0.0, 1.0, 9, endpoint=False)
        for i in range(n - d):  # segment [d+i, d+i+1] uses ctrl[i : i+d+1]
            coeffs = m @ ctrl[i : i + d + 1]
            np.testing.assert_allclose(mb.horner(coeffs, u), spline(d + i + u), rtol=0, atol=1e-13)

    @pytest.mark.parametrize("d", range(9))
    def test_partition_of_unity_and_smoothness_exact(self, d: int) -> None:
        m = mb.uniform_bspline_matrix_exact(d)
        # sum of all basis pieces is the constant 1
        assert [sum(row) for row in m.tolist()] == [1] + [0] * d
        # C^{d-1}: derivatives 0..d-1 of consecutive segments match exactly at the joint
        ctrl = frac_array([Fraction(k * k - 3 * k, 7) for k in range(d + 3)])
        left = m @ ctrl[: d + 1]
        right = m @ ctrl[1 : d + 2]
        for k in range(d):
            assert mb.horner(left, Fraction(1), k)[()] == mb.horner(right, Fraction(0), k)[()]
        # nonnegative basis on the segment
        u = np.linspace(0, 1, 11)
        assert np.all(mb.horner(mb.uniform_bspline_matrix(d), u[:, None]) >= -1e-15)

    def test_cubic_literature_matrix(self) -> None:
        lit = [[1, 4, 1, 0], [-3, 0, 3, 0], [3, -6, 3, 0], [-1, 3, -3, 1]]
        assert (6 * mb.uniform_bspline_matrix_exact(3)).tolist() == lit
        assert mb.uniform_bspline_matrix_exact(0).tolist() == [[1]]
        assert mb.uniform_bspline_matrix_exact(1).tolist() == [[1, 0], [-1, 1]]

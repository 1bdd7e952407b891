"""Lenient inputs are refused with one clear error naming the parameter (issue 18 §2).

Each case was accepted before (``c(None)`` gave NaN, ``c("3")`` the value at 3, a string bound
integrated, a float32 ``out=`` rounded every value to 7 digits, ``"150%"`` fitted a flat line,
``roots(derivative=7)`` returned the key times) or named the wrong thing (``Key("a", 1)`` said
"could not convert string to float", ``BSplineCurve(k=1.5)`` said "degree"). The conventions
followed are numpy's: a ufunc refuses ``None`` and strings (``np.sin(None)`` is a ``TypeError``),
``numpy.dot`` refuses an ``out`` of another dtype, and scipy's ``BSpline.derivative(nu)`` refuses
an order above the degree.
"""

from __future__ import annotations

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import fit
from motioncurves.bspline import BSplineCurve
from motioncurves.piecewise import Piecewise
from motioncurves.quaternion import quaternion_keys


def _curve() -> mc.Curve:
    return mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.0)])


@pytest.mark.parametrize("times", [None, "3", [1.0, None], ["1", "2"], np.array([1 + 2j]),
                                   np.array(["2026-01-01"], dtype="datetime64[D]")])
def test_times_that_are_not_real_numbers_are_refused(times: object) -> None:
    c = _curve()
    rot = mc.QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0))]))
    calls = [c, c.piecewise, BSplineCurve(t=[0, 0, 0, 1, 2, 2, 2], c=[0, 1, 0, 1], k=2)]
    for f in calls:
        with pytest.raises(TypeError, match=r"^times must be real numbers, got "):
            f(times)  # type: ignore[operator]
    with pytest.raises(TypeError, match=r"^times must be real numbers"):
        mc.Clip({"a": c}).sample(times)  # type: ignore[arg-type]
    for f in (rot, rot.component(2)):
        with pytest.raises(TypeError, match=r"^times must be real numbers"):
            f(times)  # type: ignore[operator]


def test_real_numbers_of_every_kind_still_evaluate(numpy_path: None) -> None:
    # (numpy_path: every call below on one evaluation path, compared bit for bit)
    c = _curve()
    want = c(np.array([0.0, 5.0, 10.0]))
    for t in ([0, 5, 10], np.array([0, 5, 10], np.int32), np.array([0, 5, 10], dtype=object),
              [np.float32(0), np.int64(5), 10.0]):
        np.testing.assert_array_equal(c(t), want)
    assert c(True) == c(1.0)  # bool is an integer to numpy, as np.sin(True) is


def test_integration_bounds_must_be_numbers() -> None:
    c = _curve()
    with pytest.raises(TypeError, match=r"^a must be a real number, got '0'"):
        c.integrate("0", 10)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"^b must be a real number, got None"):
        c.integrate(0, None)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"^b must be a real number"):
        c.integrate(0, [1, 2])  # type: ignore[arg-type]
    assert c.integrate(np.float32(0), np.int64(10)) == c.integrate(0.0, 10.0)


@pytest.mark.parametrize("dtype", [np.float32, np.float16, np.int64, np.complex128])
def test_out_must_be_float64(dtype: type) -> None:
    c = _curve()
    t = np.linspace(0, 20, 7)
    out = np.empty(7, dtype)
    with pytest.raises(TypeError, match=rf"^out has dtype {np.dtype(dtype)}; it must be float64"):
        c(t, out=out)
    with pytest.raises(TypeError, match=rf"^out has dtype {np.dtype(dtype)}; it must be float64"):
        mc.Clip({"a": c}).sample(t, out=np.empty((1, 7), dtype))
    good = np.empty(7)
    assert c(t, out=good) is good


def test_a_percentage_above_100_is_refused() -> None:
    c = _curve()
    with pytest.raises(ValueError, match=r"at most 100%, got '150%' \(did you mean 1.5%\?"):
        fit.simplify(c, "150%")
    with pytest.raises(ValueError, match=r"at most 100%"):
        fit.fit(np.sin(np.arange(50.0) / 5), "150%")
    assert fit.parse_tolerance("100%") == (1.0, True)
    assert fit.parse_tolerance(150) == (150.0, False)  # absolute: any size


def test_key_errors_name_the_field() -> None:
    with pytest.raises(ValueError, match=r"^Key: t \(the key's time\) must be a real number, got 'a'$"):
        mc.Key("a", 1)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"^Key: t \(the key's time\) must be a real number, got '3'$"):
        mc.Key("3", 1)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"^Key: v \(the key's value\) must be a real number, got None$"):
        mc.Key(0, None)  # type: ignore[arg-type]
    k = mc.Key(np.int64(2), np.float32(0.5))
    assert (k.t, k.v) == (2.0, 0.5) and type(k.t) is float and type(k.v) is float


def test_bspline_errors_use_the_names_given() -> None:
    with pytest.raises(ValueError, match=r"^k must be an integer >= 0, got 1.5$"):
        BSplineCurve(t=[0, 0, 0, 1, 1, 1], c=[0, 1, 0], k=1.5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"^degree must be an integer >= 0, got 1.5$"):
        BSplineCurve(1.5, [0, 0, 0, 1, 1, 1], [0, 1, 0])  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"^t\[3\] = 0.0 is unsorted"):
        BSplineCurve(t=[0, 0, 1, 0, 1, 1], c=[0, 1, 0], k=2)
    with pytest.raises(ValueError, match=r"^c\[1\] is nan"):
        BSplineCurve(t=[0, 0, 0, 1, 1, 1], c=[0, np.nan, 0], k=2)
    with pytest.raises(ValueError, match=r"^knots\[3\] = 0.0 is unsorted"):
        BSplineCurve(2, [0, 0, 1, 0, 1, 1], [0, 1, 0])


def test_bspline_curve_is_exported() -> None:
    assert mc.BSplineCurve is BSplineCurve and "BSplineCurve" in mc.__all__


def test_roots_of_a_derivative_above_the_degree_are_refused() -> None:
    c = _curve()  # cubic (Hermite) segments
    assert c.roots(derivative=3).size == 0  # the third derivative is a nonzero constant
    for d in (4, 7):
        with pytest.raises(ValueError, match=rf"^derivative={d} is above the curve's degree 3"):
            c.roots(derivative=d)
    lin = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(1, 2.0, interp="linear"), mc.Key(2, 0.0)])
    with pytest.raises(ValueError, match=r"above the curve's degree 1"):
        lin.roots(derivative=2)
    spline = BSplineCurve(t=[0, 0, 0, 1, 2, 2, 2], c=[0, 1, 0, 1], k=2)
    with pytest.raises(ValueError, match=r"above the curve's degree 2"):
        spline.piecewise.roots(derivative=3)
    pw = Piecewise.from_poly([0.0, 1.0], [[0.0, 1.0, -1.0]])
    np.testing.assert_allclose(pw.roots(derivative=1), [0.5])
    # a weighted Bezier segment is not a polynomial in t: its third derivative is not refused
    bez = mc.Curve([mc.Key(0, 0.0, tangent="free", out_handle=(1.0, 1.0)),
                    mc.Key(10, 1.0, tangent="free", in_handle=(-6.0, 0.0))], weighted=True)
    assert (bez.piecewise.kinds == 1).all()
    r = bez.roots(derivative=3)
    np.testing.assert_allclose(bez(r, derivative=3), 0.0, atol=1e-9)

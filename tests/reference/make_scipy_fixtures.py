"""Generate the scipy reference fixtures for the classic tangent modes and B-spline channels.

Run from the repository root (any scipy >= 1.11; the committed JSON records which one made it):

    PYTHONPATH=src python tests/reference/make_scipy_fixtures.py

Writes ``tests/data/reference/scipy_*.json``; the tests only read them, so conformance does not
depend on the scipy installed where the tests run. Every file is::

    {"generator": ..., "scipy": "<version>", "numpy": "<version>", "cases": [ {...}, ... ]}

and every case has a ``name``, its inputs, sample times ``x`` (inside the interval where the
reference is defined, keys and knots included) and scipy's values ``y`` (and first derivatives
``dy`` where given):

* ``scipy_natural.json``: keys ``t``, ``v``; ``y`` from ``CubicSpline(bc_type='natural')``, ``y_bspl``
  from ``make_interp_spline(k=3, bc_type='natural')``, ``dy`` the CubicSpline slopes at ``x``.
* ``scipy_periodic.json``: keys (first and last value equal); ``CubicSpline(bc_type='periodic')``.
* ``scipy_pchip.json``: keys; ``PchipInterpolator``.
* ``scipy_hermite.json``: keys and slopes ``m``; ``CubicHermiteSpline``.
* ``scipy_bspline.json``: ``degree``, ``knots``, ``control``, ``clamped``; ``BSpline`` values and
  first derivative on its base interval (``dy`` only for degree >= 1), plus for the knot
  insertion cases ``insert`` (x, times) and scipy's ``scipy.interpolate.insert`` result
  (``ins_knots``, ``ins_control``) where scipy supports the case.

Deterministic (fixed seeds); rerun at will, it overwrites the JSON.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import scipy
from scipy.interpolate import (
    BSpline,
    CubicHermiteSpline,
    CubicSpline,
    PchipInterpolator,
    insert,
    make_interp_spline,
)

OUT = Path(__file__).resolve().parents[1] / "data" / "reference"
GENERATOR = "tests/reference/make_scipy_fixtures.py"


def _samples(t: np.ndarray, per: int = 5) -> np.ndarray:
    """The keys/knots themselves plus ``per`` interior points per interval (uneven, fixed)."""
    u = (np.arange(1, per + 1) / (per + 1)) ** 1.3
    inner = (t[:-1, None] + np.diff(t)[:, None] * u[None, :]).ravel()
    return np.unique(np.concatenate([t, inner]))


def _times(rng: np.random.Generator, n: int, kind: str) -> np.ndarray:
    if kind == "uniform":
        return np.arange(n, dtype=float) * 0.5 + 1.0
    if kind == "uneven":
        return np.concatenate([[0.0], np.cumsum(rng.uniform(0.2, 3.0, n - 1))])
    if kind == "very_uneven":
        # spacing over six orders of magnitude
        h = 10.0 ** rng.uniform(-3, 3, n - 1)
        return np.concatenate([[-2.0], -2.0 + np.cumsum(h)])
    raise ValueError(kind)


def _values(rng: np.random.Generator, n: int, kind: str) -> np.ndarray:
    if kind == "random":
        return rng.normal(0.0, 5.0, n)
    if kind == "steps":  # flat parts and sign changes: PCHIP's zero-slope rules
        return np.round(rng.normal(0.0, 2.0, n))
    if kind == "monotone":
        return np.cumsum(rng.exponential(1.0, n))
    raise ValueError(kind)


def _case_list(key_counts: list[int], seed: int) -> list[tuple[str, np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    cases = []
    for n in key_counts:
        for tk in ("uniform", "uneven", "very_uneven"):
            for vk in ("random", "steps", "monotone"):
                if n > 3 and tk == "uniform" and vk != "random":
                    continue
                cases.append((f"n{n}_{tk}_{vk}", _times(rng, n, tk), _values(rng, n, vk)))
    return cases


def _lst(a: np.ndarray) -> list[float]:
    return [float(x) for x in np.asarray(a, dtype=float).ravel()]


def natural() -> list[dict[str, Any]]:
    out = []
    for name, t, v in _case_list([2, 3, 4, 7, 25, 80], seed=11):
        x = _samples(t)
        cs = CubicSpline(t, v, bc_type="natural")
        bs = make_interp_spline(t, v, k=3, bc_type="natural")
        out.append({"name": name, "t": _lst(t), "v": _lst(v), "x": _lst(x), "y": _lst(cs(x)),
                    "y_bspl": _lst(bs(x)), "dy": _lst(cs(x, 1))})
    return out


def periodic() -> list[dict[str, Any]]:
    out = []
    for name, t, v in _case_list([2, 3, 4, 7, 25, 80], seed=12):
        v = v.copy()
        v[-1] = v[0]
        x = _samples(t)
        cs = CubicSpline(t, v, bc_type="periodic")
        out.append({"name": name, "t": _lst(t), "v": _lst(v), "x": _lst(x), "y": _lst(cs(x)),
                    "dy": _lst(cs(x, 1))})
    return out


def pchip() -> list[dict[str, Any]]:
    out = []
    for name, t, v in _case_list([2, 3, 4, 8, 30, 80], seed=13):
        x = _samples(t)
        p = PchipInterpolator(t, v)
        out.append({"name": name, "t": _lst(t), "v": _lst(v), "x": _lst(x), "y": _lst(p(x)),
                    "dy": _lst(p(x, 1))})
    return out


def hermite() -> list[dict[str, Any]]:
    out = []
    rng = np.random.default_rng(14)
    for name, t, v in _case_list([2, 3, 6, 40], seed=15):
        m = rng.normal(0.0, 3.0, len(t))
        x = _samples(t)
        hs = CubicHermiteSpline(t, v, m)
        out.append({"name": name, "t": _lst(t), "v": _lst(v), "m": _lst(m), "x": _lst(x), "y": _lst(hs(x)),
                    "dy": _lst(hs(x, 1))})
    return out


def _knot_vector(rng: np.random.Generator, k: int, clamped: bool, repeated: bool,
                 uniform: bool) -> np.ndarray:
    n_inner = 7
    if uniform:
        inner = np.arange(1, n_inner + 1, dtype=float)
        lo, hi = 0.0, float(n_inner + 1)
    else:
        inner = np.sort(rng.uniform(0.0, 10.0, n_inner))
        lo, hi = 0.0, 10.0
    if repeated and k >= 1:
        # one knot of multiplicity 2 and one of multiplicity k (C0), and one of k + 1 (a jump)
        inner = np.sort(np.concatenate([inner, [inner[1]], [inner[3]] * (k - 1), [inner[5]] * k]))
    if clamped:
        left = np.full(k + 1, lo)
        right = np.full(k + 1, hi)
    else:
        step = 1.0 if uniform else 0.7
        left = lo - step * np.arange(k, -1, -1)
        right = hi + step * np.arange(0, k + 1)
    return np.concatenate([left, inner, right])


def bspline() -> list[dict[str, Any]]:
    out = []
    rng = np.random.default_rng(16)
    for k in range(6):
        for clamped in (True, False):
            for repeated in (False, True):
                for uniform in (True, False):
                    if repeated and k == 0:
                        continue
                    t = _knot_vector(rng, k, clamped, repeated, uniform)
                    n = len(t) - k - 1
                    c = rng.normal(0.0, 4.0, n)
                    spl = BSpline(t, c, k)
                    lo, hi = t[k], t[n]
                    inside = np.unique(t[(t >= lo) & (t <= hi)])
                    x = _samples(inside, per=9)
                    name = "_".join([f"k{k}", "clamped" if clamped else "unclamped",
                                     "repeated" if repeated else "simple",
                                     "uniform" if uniform else "nonuniform"])
                    case: dict[str, Any] = {
                        "name": name,
                        "degree": k, "knots": _lst(t), "control": _lst(c), "clamped": clamped,
                        "x": _lst(x), "y": _lst(spl(x)),
                    }
                    if k >= 1:
                        case["dy"] = _lst(spl(x, 1))
                    # knot insertion: an interior point that is not a knot, twice (once for k = 0)
                    xi = float(0.5 * (inside[2] + inside[3]))
                    times = 1 if k == 0 else 2
                    case["insert"] = [xi, times]
                    if k >= 1:
                        tt, cc, kk = insert(xi, (t, c, k), m=times)
                        case["ins_knots"] = _lst(tt)
                        case["ins_control"] = _lst(np.asarray(cc)[: len(tt) - kk - 1])
                    out.append(case)
    return out


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, make in (("natural", natural), ("periodic", periodic), ("pchip", pchip), ("hermite", hermite),
                       ("bspline", bspline)):
        doc = {"generator": GENERATOR, "scipy": scipy.__version__, "numpy": np.__version__, "cases": make()}
        path = OUT / f"scipy_{name}.json"
        path.write_text(json.dumps(doc, indent=None, separators=(",", ":")) + "\n")
        print(f"{path}: {len(doc['cases'])} cases")


if __name__ == "__main__":
    main()

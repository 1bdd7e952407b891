"""USD I/O fixtures: a small .usda authored with pxr.Ts (inner loop, autoEase, time samples, the
conformance knots), for tests/test_io_usd.py to read when usd-core is not installed.

    python tests/reference/make_usd_io_fixtures.py     # needs usd-core

Writes tests/data/usd/io_cases.usda and tests/data/usd/io_cases_expected.json (Ts Eval samples).
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
from pxr import Sdf, Ts, Usd

OUT = Path(__file__).resolve().parents[1] / "data" / "usd"


def knot(t, v, interp=Ts.InterpCurve, pre=(0.0, 0.0), post=(0.0, 0.0), pre_value=None, algo=None, type_name="double"):
    k = Ts.Knot(type_name)
    k.SetTime(t)
    k.SetValue(float(v))
    k.SetNextInterpolation(interp)
    k.SetPreTanSlope(pre[0])
    k.SetPreTanWidth(pre[1])
    k.SetPostTanSlope(post[0])
    k.SetPostTanWidth(post[1])
    if pre_value is not None:
        k.SetPreValue(pre_value)
    if algo is not None:
        k.SetPreTanAlgorithm(algo)
        k.SetPostTanAlgorithm(algo)
    return k


def splines():
    out = {}
    s = Ts.Spline()
    for t, v in [(0, 0), (10, 5), (15, 2), (20, 1), (30, 4), (50, 3)]:
        s.SetKnot(knot(t, v, pre=(-0.2, 1.5), post=(0.3, 2.0)))
    lp = Ts.LoopParams()
    lp.protoStart, lp.protoEnd, lp.numPreLoops, lp.numPostLoops, lp.valueOffset = 10, 20, 1, 2, 1.5
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s.SetInnerLoopParams(lp)
    out["inner_loop"] = s
    e = Ts.Spline("float")
    for t, v in [(0, 0), (10, 5), (20, 1), (30, 4), (35, 4.5)]:
        e.SetKnot(knot(t, v, algo=Ts.TangentAlgorithmAutoEase, type_name="float"))
    out["auto_ease"] = e
    m = Ts.Spline()
    m.SetKnot(knot(1, 1, post=(1, 0.5)))
    m.SetKnot(knot(5, 2, interp=Ts.InterpLinear, pre=(0, 0.5), pre_value=3))
    m.SetKnot(knot(8, 0, interp=Ts.InterpHeld))
    m.SetKnot(knot(12, 4, pre=(2, 1)))
    m.SetPreExtrapolation(Ts.Extrapolation(Ts.ExtrapLoopRepeat))
    m.SetPostExtrapolation(Ts.Extrapolation(Ts.ExtrapLinear))
    out["mixed_dual_loops"] = m
    h = Ts.Spline()
    h.SetCurveType(Ts.CurveTypeHermite)
    for t, v, sl in [(0, 0, 1), (4, 3, 0), (9, -1, 0.5)]:
        h.SetKnot(knot(t, v, pre=(sl, 0), post=(sl, 0)))
    sl_ex = Ts.Extrapolation(Ts.ExtrapSloped)
    sl_ex.slope = -0.25
    h.SetPreExtrapolation(sl_ex)
    h.SetPostExtrapolation(Ts.Extrapolation(Ts.ExtrapLoopOscillate))
    out["hermite_sloped_oscillate"] = h
    return out


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    stage = Usd.Stage.CreateInMemory()
    stage.SetTimeCodesPerSecond(24)
    prim = stage.DefinePrim("/World/Thing")
    expected = {}
    for name, s in splines().items():
        tname = Sdf.ValueTypeNames.Float if name == "auto_ease" else Sdf.ValueTypeNames.Double
        prim.CreateAttribute(name, tname).SetSpline(s)
        knots = list(s.GetKnots().values())
        t0, t1 = knots[0].GetTime(), knots[-1].GetTime()
        span = t1 - t0
        times = [float(t) for t in np.linspace(t0 - 2.5 * span, t1 + 2.5 * span, 401) + 0.0123]
        expected[f"/World/Thing.{name}"] = {"times": times, "values": [float(s.Eval(t)) for t in times]}
    a = prim.CreateAttribute("sampled", Sdf.ValueTypeNames.Double)
    for t, v in [(0, 1.0), (10, 3.0), (20, 2.0)]:
        a.Set(v, t)
    (OUT / "io_cases.usda").write_text(stage.GetRootLayer().ExportToString())
    doc = {"generator": "tests/reference/make_usd_io_fixtures.py", "usd_version": list(Usd.GetVersion()),
           "channels": expected}
    (OUT / "io_cases_expected.json").write_text(json.dumps(doc, indent=1) + "\n")
    print("wrote", OUT)


if __name__ == "__main__":
    main()

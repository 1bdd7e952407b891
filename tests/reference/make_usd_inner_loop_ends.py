"""Reference data: Ts's evaluation of inner-loop splines whose authored end knots sit on the looped
interval's ends (hidden by the loop), for every pair of extrapolations.

Run (needs usd-core; writes the fixture the test reads, so CI needs no pxr):

    PYTHONPATH=src python tests/reference/make_usd_inner_loop_ends.py

Writes tests/data/usd/inner_loop_ends.usda (one spline attribute per case, /Cases.c<i>) and
tests/data/usd/inner_loop_ends.json (per case: the loop and the extrapolations) with
tests/data/usd/inner_loop_ends.npz (``times``, ``ts`` and each case's ``offsets`` into them):
``Ts.Spline.Eval`` of the spline read back from the file on a dense grid (every baked knot, 8 points per interval
of the baked knots, every knot one and two periods before and after, and 801 points over two
periods each side, 161 points). Ts raises at some exact repetition boundaries: those times are left out.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "data" / "usd"

#: (knots (t, v, curve?), (proto start, proto end, pre loops, post loops, value offset))
CONFIGS = [
    ([(0, 0, 0), (2, 5, 1), (3, 2, 0), (4, 1, 1), (8, 9, 0)], (2, 4, 1, 2, 0.0)),
    ([(0, 0, 1), (2, 5, 0), (3, 2, 1), (4, 1, 0), (8, 9, 1)], (2, 4, 1, 2, 1.5)),
    ([(0.5, 0, 0), (2, 5, 0), (3, 2, 1), (4, 1, 0), (6.5, 9, 0), (8, 3, 1)], (2, 4, 1, 2, 0.0)),
    ([(10, 1, 1), (20, 4, 0), (25, -2, 1), (30, 3, 0)], (20, 30, 1, 0, 0.5)),
    ([(0, 1, 0), (10, 4, 1), (15, -2, 0), (20, 3, 0), (30, 7, 1)], (10, 20, 1, 1, -0.5)),
    ([(0, 1, 1), (10, 4, 0), (15, -2, 1), (20, 3, 0), (30, 7, 0), (40, 2, 1)], (10, 20, 1, 1, -0.5)),
    ([(12, 2, 0), (24, 6, 1), (36, -1, 0), (48, 2, 1), (72, 5, 0)], (24, 48, 2, 1, 0.25)),
]
EXTRAPS = ["held", "linear", "sloped", "loopRepeat", "loopReset", "loopOscillate"]


def _extrap(Ts: object, name: str) -> object:
    modes = {"held": Ts.ExtrapHeld, "linear": Ts.ExtrapLinear, "sloped": Ts.ExtrapSloped,  # type: ignore[attr-defined]
             "loopRepeat": Ts.ExtrapLoopRepeat, "loopReset": Ts.ExtrapLoopReset,  # type: ignore[attr-defined]
             "loopOscillate": Ts.ExtrapLoopOscillate}  # type: ignore[attr-defined]
    e = Ts.Extrapolation(modes[name])  # type: ignore[attr-defined]
    if name == "sloped":
        e.slope = 0.7
    return e


def main() -> None:
    warnings.simplefilter("ignore")
    from pxr import Sdf, Tf, Ts, Usd

    cases = []
    for ci, (knots, loop) in enumerate(CONFIGS):
        for pre in EXTRAPS:
            for post in EXTRAPS:
                s = Ts.Spline()
                for t, v, curve in knots:
                    k = Ts.Knot()
                    k.SetTime(float(t))
                    k.SetValue(float(v))
                    k.SetNextInterpolation(Ts.InterpCurve if curve else Ts.InterpLinear)
                    if curve:
                        k.SetPreTanWidth(0.4)
                        k.SetPreTanSlope(0.3 * (ci + 1) - 0.1 * t)
                        k.SetPostTanWidth(0.4)
                        k.SetPostTanSlope(-0.2 * t + 0.5)
                    s.SetKnot(k)
                lp = Ts.LoopParams()
                lp.protoStart, lp.protoEnd, lp.numPreLoops, lp.numPostLoops, lp.valueOffset = loop
                s.SetInnerLoopParams(lp)
                s.SetPreExtrapolation(_extrap(Ts, pre))
                s.SetPostExtrapolation(_extrap(Ts, post))
                cases.append({"name": f"c{len(cases)}", "config": ci, "pre": pre, "post": post, "spline": s})
    usda = OUT / "inner_loop_ends.usda"
    stage = Usd.Stage.CreateNew(str(usda))
    prim = stage.DefinePrim("/Cases")
    for c in cases:
        prim.CreateAttribute(c["name"], Sdf.ValueTypeNames.Double).SetSpline(c.pop("spline"))
    stage.GetRootLayer().Save()
    del stage
    stage = Usd.Stage.Open(str(usda))  # the file read back, as a user's tool reads it
    prim = stage.GetPrimAtPath("/Cases")
    for c in cases:
        s = prim.GetAttribute(c["name"]).GetSpline()
        kt = np.array(sorted(k.GetTime() for k in s.GetKnotsWithInnerLoopsBaked().values()))
        period = float(kt[-1] - kt[0])
        inner = np.concatenate([a + (b - a) * np.arange(8) / 8 for a, b in zip(kt[:-1], kt[1:], strict=True)])
        grid = np.unique(np.concatenate([kt, inner] + [kt + m * period for m in (-2, -1, 1, 2)]
                                        + [np.linspace(kt[0] - 2 * period, kt[-1] + 2 * period, 161)]))
        times, values = [], []
        for t in grid.tolist():
            try:
                values.append(float(s.Eval(t)))
            except Tf.ErrorException:
                continue
            times.append(t)
        lp = s.GetInnerLoopParams()
        c.update(loop=[lp.protoStart, lp.protoEnd, lp.numPreLoops, lp.numPostLoops, lp.valueOffset],
                 times=times, ts=values)

    offsets = np.cumsum([0] + [len(c["times"]) for c in cases])
    np.savez_compressed(OUT / "inner_loop_ends.npz", times=np.concatenate([c.pop("times") for c in cases]),
                        ts=np.concatenate([c.pop("ts") for c in cases]), offsets=offsets)
    from importlib.metadata import version

    doc = {"made_by": "tests/reference/make_usd_inner_loop_ends.py", "usd_core": version("usd-core"),
           "cases": cases}
    (OUT / "inner_loop_ends.json").write_text(json.dumps(doc, indent=0) + "\n")
    print(f"{len(cases)} cases, {offsets[-1]} Ts evaluations")


if __name__ == "__main__":
    main()

"""Probe: seeded random Ts splines written to .usda, read by ``read_usd``, against ``pxr.Ts``.

Run (needs usd-core; a diagnostic, it writes no fixture):

    PYTHONPATH=src python tests/reference/probe_usd_ts_edges.py [--cases 80] [--seed 5] [--anti none]
        [--inner-loops] [--width-max 2.0]

Each case is a random spline built through ``pxr.Ts`` (2-6 knots, held/linear/curve, Bezier or
Hermite, dual values, random pre/post extrapolation among held, linear, sloped and the three
loop modes, optionally an inner loop), saved to a .usda and opened again from a copy of the file
(a stage still holding the layer in memory would hand Ts the authored spline, not the file's:
.usda drops the pre tangent of a knot after a held segment). Ts's ``Eval`` (and where it raises,
``Tf.ErrorException``) is compared with ``read_usd``'s curve on the dense grid: every knot, 10
points per interval, every repetition boundary and two periods into each extrapolation. The
report sorts each case's largest difference and names the category:

* ``hop``: an exact repetition boundary (whole periods), where Ts's float64 hop lands an ulp
  outside the knots and Ts evaluates the other side (see ``hop_rounds_outside`` in
  tests/test_conformance_usd.py);
* ``raises``: times where Ts raised (a failed verification in its extrapolation-slope code);
* ``hidden-knot``: beyond the baked knots of an inner loop (an authored end knot the loop hides
  on the interval's end is extrapolated from by both, ``loops.hidden_end_keys``: what is left
  here are float-step hops at copies of jump knots, see docs/interchange.md);
* ``interior``: anything else.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import make_usd_fixtures as muf  # noqa: E402  (builds splines; imports pxr)
from make_usd_random_fixtures import EXTRAPS  # noqa: E402

import motioncurves as mc  # noqa: E402


def random_spec(rng: np.random.Generator, i: int, anti: str, wmax: float) -> dict:
    n = int(rng.integers(2, 7))
    gaps = rng.choice([0.5, 1, 2, 4, 7]) * rng.uniform(0.7, 1.3, n - 1)
    times = np.round(rng.uniform(-5, 5) + np.concatenate(([0.0], np.cumsum(gaps))), 3)
    knots = []
    for j, t in enumerate(times.tolist()):
        before = times[j] - times[j - 1] if j > 0 else gaps[0]
        after = times[j + 1] - times[j] if j < n - 1 else gaps[-1]
        interp = str(rng.choice(["held", "linear", "curve", "curve", "curve"]))
        pre = (float(rng.normal(0, 2)), float(before * rng.uniform(0.05, wmax)))
        post = (float(rng.normal(0, 2)), float(after * rng.uniform(0.05, wmax)))
        dual = float(rng.normal(0, 3)) if rng.random() < 0.25 else None
        knots.append(muf.N(t, float(np.round(rng.normal(0, 3), 3)), interp, pre=pre, post=post, pre_value=dual))

    def extrap() -> object:
        m = str(rng.choice(EXTRAPS))
        return ("sloped", float(rng.normal(0, 1))) if m == "sloped" else m

    return dict(name=f"probe_{i}", knots=knots, curve=str(rng.choice(["bezier", "hermite"])),
                pre=extrap(), post=extrap(), anti=anti, span_factor=1.5)


def add_inner_loop(rng: np.random.Generator, s: object) -> None:
    from pxr import Ts

    ks = list(s.GetKnots().values())  # type: ignore[attr-defined]
    if len(ks) < 3:
        return
    a = int(rng.integers(0, len(ks) - 1))
    b = int(rng.integers(a + 1, len(ks)))
    lp = Ts.LoopParams()
    lp.protoStart, lp.protoEnd = ks[a].GetTime(), ks[b].GetTime()
    lp.numPreLoops, lp.numPostLoops = int(rng.integers(0, 3)), int(rng.integers(0, 3))
    lp.valueOffset = float(rng.normal(0, 1))
    s.SetInnerLoopParams(lp)  # type: ignore[attr-defined]


def dense_grid(s: object) -> tuple[np.ndarray, float, float]:
    knots = s.GetKnotsWithInnerLoopsBaked() if s.HasInnerLoops() else s.GetKnots()  # type: ignore[attr-defined]
    kt = np.array(sorted(k.GetTime() for k in knots.values()))
    t0, t1 = float(kt[0]), float(kt[-1])
    period = t1 - t0
    inner = np.concatenate([np.linspace(a, b, 10) for a, b in zip(kt[:-1], kt[1:], strict=True)])
    parts = [kt, inner] + [kt + m * period for m in (-2, -1, 1, 2)] + [inner + m * period for m in (-2, -1, 1, 2)]
    return np.unique(np.concatenate(parts)), t0, t1


def probe(spec: dict, inner: bool, rng: np.random.Generator, folder: Path) -> dict:
    from pxr import Sdf, Tf, Usd

    s = muf.build(spec)
    if inner:
        add_inner_loop(rng, s)
    written = folder / f"{spec['name']}.usda"
    stage = Usd.Stage.CreateNew(str(written))
    stage.DefinePrim("/A").CreateAttribute("x", Sdf.ValueTypeNames.Double).SetSpline(s)
    stage.GetRootLayer().Save()
    del stage
    path = folder / f"{spec['name']}_read.usda"
    shutil.copy(written, path)
    layer = Sdf.Layer.FindOrOpen(str(path))
    layer.Reload(force=True)
    st = Usd.Stage.Open(layer)
    ts = st.GetPrimAtPath("/A").GetAttribute("x").GetSpline()
    times, t0, t1 = dense_grid(ts)
    period = t1 - t0
    ref = np.full(len(times), np.nan)
    for i, t in enumerate(times.tolist()):
        try:
            ref[i] = ts.Eval(t)
        except Tf.ErrorException:
            pass
    ours = np.asarray(mc.io.read_usd(str(path))["/A.x"](times))
    diff = np.where(np.isnan(ref), 0.0, np.abs(ref - ours))
    j = int(np.argmax(diff))
    t = float(times[j])
    q = (t0 - t) / period if t < t0 else (t - t1) / period if t > t1 else 0.0
    if (t < t0 or t >= t1) and abs(q - round(q)) < 1e-9:
        kind = "hop"
    elif ts.HasInnerLoops() and (t < t0 or t > t1):
        kind = "hidden-knot"
    else:
        kind = "interior"
    return dict(name=spec["name"], diff=float(diff[j]), at=t, kind=kind, raises=int(np.isnan(ref).sum()),
                pre=spec["pre"], post=spec["post"], regressive=bool(s.HasRegressiveTangents()))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=80)
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--anti", default="none", choices=sorted(muf.ANTI))
    ap.add_argument("--inner-loops", action="store_true")
    ap.add_argument("--width-max", type=float, default=2.0)
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    with tempfile.TemporaryDirectory() as tmp:
        rows = [probe(random_spec(rng, i, a.anti, a.width_max), a.inner_loops, rng, Path(tmp))
                for i in range(a.cases)]
    rows.sort(key=lambda r: -r["diff"])
    print(f"{sum(r['diff'] > 1e-12 for r in rows)} of {len(rows)} differ by > 1e-12; "
          f"Ts raised at {sum(r['raises'] for r in rows)} times in {sum(bool(r['raises']) for r in rows)} splines")
    for kind in ("hop", "hidden-knot", "interior"):
        sel = [r for r in rows if r["kind"] == kind and r["diff"] > 1e-12]
        print(f"{kind}: {len(sel)} splines, largest {max((r['diff'] for r in sel), default=0.0):.3g}")
    for r in rows[:12]:
        print(r)


if __name__ == "__main__":
    main()

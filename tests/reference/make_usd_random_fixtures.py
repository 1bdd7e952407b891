"""Random OpenUSD Ts splines: a seeded differential test against the real Ts (usd-core).

Run (needs the real OpenUSD Python module; CI only reads the JSON):

    /tmp/refenv/bin/python tests/reference/make_usd_random_fixtures.py [--cases 200] [--seed 2026]

Produces ``tests/data/reference/usd_random.json`` in the format of ``usd_ts.json`` (see
README.md): each case is a random spline authored with ``pxr.Ts`` (2-8 knots at random spacing;
per knot a random next interpolation among held, linear and curve, random tangent slopes and
widths from a twentieth of the interval to twice it, so that anti-regression has work to do;
sometimes a dual value; Bézier or Hermite curves; a random anti-regression authoring mode; random
pre/post extrapolation among held, linear, sloped and the three loop modes), its knots as Ts stored
them, its channel in motioncurves' format and ``spline.Eval`` at a few hundred times. Where the
hand-made cases (``make_usd_fixtures.py``) pin one behaviour each, these mix them.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import make_usd_fixtures as muf  # noqa: E402  (builds, converts and samples splines; imports pxr)

OUT = Path(__file__).resolve().parents[1] / "data" / "reference" / "usd_random.json"
EXTRAPS = ["held", "linear", "sloped", "loopRepeat", "loopReset", "loopOscillate"]


def random_case(rng: np.random.Generator, i: int) -> dict:
    n = int(rng.integers(2, 9))
    gaps = rng.choice([0.5, 1, 2, 4, 7, 12], size=n - 1) * rng.uniform(0.7, 1.3, n - 1)
    times = np.round(rng.uniform(-20, 20) + np.concatenate(([0.0], np.cumsum(gaps))), 4)
    level = float(rng.choice([1, 5, 50]))
    knots = []
    for j, t in enumerate(times.tolist()):
        before = times[j] - times[j - 1] if j > 0 else gaps[0]
        after = times[j + 1] - times[j] if j < n - 1 else gaps[-1]
        interp = str(rng.choice(["held", "linear"] + ["curve"] * 4))
        pre = (float(rng.normal(0, level / 4)), float(before * rng.uniform(0.05, 2.0)))
        post = (float(rng.normal(0, level / 4)), float(after * rng.uniform(0.05, 2.0)))
        if rng.random() < 0.3:
            post = (pre[0], post[1])  # a smooth knot: the same slope on both sides
        dual = float(rng.normal(0, level)) if rng.random() < 0.15 else None
        knots.append(muf.N(t, float(np.round(rng.normal(0, level), 4)), interp, pre=pre, post=post, pre_value=dual))

    def extrap() -> object:
        m = str(rng.choice(EXTRAPS))
        return ("sloped", float(rng.normal(0, level / 5))) if m == "sloped" else m

    return dict(name=f"random_{i:03d}", description="random Ts spline (see the script's docstring)", knots=knots,
                curve=str(rng.choice(["bezier", "bezier", "hermite"])),
                pre=extrap(), post=extrap(), anti=str(rng.choice(["none", "contain", "keepRatio", "keepStart"])),
                span_factor=1.5)


def pre_value(s: object, t: float) -> float | None:
    try:
        return s.EvalPreValue(t)  # type: ignore[attr-defined]
    except Exception:  # noqa: BLE001 - the same Ts verification failure as in main()
        return None


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--seed", type=int, default=2026)
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    out = []
    skipped: list[tuple] = []
    for i in range(a.cases):
        spec = random_case(rng, i)
        s = muf.build(spec)
        knots = muf.stored_knots(s)
        notes: list[str] = []
        channel = muf.our_channel(spec, s, knots, notes)
        times = muf.sample_times(spec, knots, n_grid=120, n_random=60)
        values, kept, failed = [], [], []
        for t in times:
            try:
                values.append(s.Eval(t))
                kept.append(t)
            except Exception:  # noqa: BLE001 - pxr.Tf.ErrorException
                # Ts 26.11 fails its own verification (_GetExtrapolationSlope: extrap.mode ==
                # TsExtrapLinear) at a few times on some looping splines: those times are left out
                failed.append(t)
        times = kept
        if failed:
            skipped.append((spec["name"], spec["pre"], spec["post"], len(failed)))
        desc = spec["description"] + (" NOTE: " + "; ".join(notes) + "." if notes else "")
        case = {"name": spec["name"], "description": desc, "usd": muf.describe(spec), "resolved": knots,
                "has_regressive_tangents": bool(s.HasRegressiveTangents()), "channel": channel,
                "times": times, "values": values,
                "pre_values_at_knots": [[k["time"], pre_value(s, k["time"])] for k in knots],
                "value_range": max(values) - min(values), "ts_failed_at": failed}
        case["rtol"] = muf.suggested_rtol(case)
        out.append(case)
    doc = {"generator": "tests/reference/make_usd_random_fixtures.py", "seed": a.seed,
           "usd_version": ".".join(str(x) for x in muf.Usd.GetVersion()),
           "precision": "Ts evaluates in double precision; all numbers are full-precision doubles.",
           "time_unit": "frame", "fps": 24, "cases": out}
    OUT.write_text(json.dumps(doc, separators=(",", ":")) + "\n")
    print(f"wrote {OUT} with {len(out)} cases, {OUT.stat().st_size / 1e6:.2f} MB")
    print(f"Ts failed its own verification at a few times of {len(skipped)} looping cases "
          f"({sum(sk[3] for sk in skipped)} times, left out)")


if __name__ == "__main__":
    main()

"""read_usd's bulk read (every knot field of every spline in one pass, every spline and time-sampled
attribute one row of one key table) against the bulk read it replaced (tests/usd_read_reference.py,
commit 5f66d13) and the per-knot reference (``per_key=True``), on seeded random USD files of every
knot kind; and against pxr.Ts's own evaluation on the dense grid (skipped without usd-core)."""

from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from test_readers_bulk import assert_same_clip

import motioncurves as mc
from motioncurves.curve import Curve
from motioncurves.measure import dense_times

pxr = pytest.importorskip("pxr", reason="usd-core is not installed (pip install usd-core)")
from pxr import Sdf, Ts, Usd  # noqa: E402
from usd_read_reference import read_usd_before  # noqa: E402

from motioncurves.io.usd import read_usd  # noqa: E402

INTERPS = [Ts.InterpCurve, Ts.InterpCurve, Ts.InterpLinear, Ts.InterpHeld]
EXTRAPS = ["held", "linear", "sloped", "repeat", "reset", "oscillate"]


@pytest.fixture(autouse=True, scope="module")
def _kernels_loaded() -> None:
    """Both clips sampled by the same evaluation path: the compiled kernels, loaded before (were
    they to finish loading between the two samples, the values could differ by an ulp)."""
    from motioncurves import _kernels

    _kernels.load()


TYPES = {"double": Sdf.ValueTypeNames.Double, "float": Sdf.ValueTypeNames.Float, "half": Sdf.ValueTypeNames.Half}


def _extrapolation(kind: str, rng: np.random.Generator) -> Any:
    if kind == "sloped":
        e = Ts.Extrapolation(Ts.ExtrapSloped)
        e.slope = float(rng.normal())
        return e
    return Ts.Extrapolation({"held": Ts.ExtrapHeld, "linear": Ts.ExtrapLinear, "repeat": Ts.ExtrapLoopRepeat,
                             "reset": Ts.ExtrapLoopReset, "oscillate": Ts.ExtrapLoopOscillate}[kind])


def _random_spline(rng: np.random.Generator, type_name: str, loop: bool, regressive: bool) -> Any:
    """A spline of 1-7 knots (6 with an inner loop), Bezier or Hermite, of every next
    interpolation, tangent widths and slopes (a zero-width side with a slope; with ``regressive``,
    some stored widths longer than their interval, as Ts keeps them when knots are set one by
    one), dual values, tangent algorithms and extrapolations; non-integer times."""
    spline = Ts.Spline(type_name)
    spline.SetCurveType(Ts.CurveTypeHermite if rng.random() < 0.3 else Ts.CurveTypeBezier)
    n = 6 if loop else int(rng.integers(1, 8))
    times = np.cumsum(rng.uniform(0.25, 4.0, n)).round(3) - 2.0
    if loop:
        times = np.array([0.0, 10.0, 15.0, 20.0, 30.0, 50.0])
    for i, t in enumerate(times):
        kn = Ts.Knot(type_name)
        kn.SetTime(float(t))
        kn.SetValue(float(rng.normal()))
        kn.SetNextInterpolation(INTERPS[int(rng.integers(len(INTERPS)))])
        kn.SetPreTanSlope(float(rng.normal()))
        kn.SetPostTanSlope(float(rng.normal()))
        for side, gap in ((kn.SetPreTanWidth, times[i] - times[i - 1] if i else 1.0),
                          (kn.SetPostTanWidth, times[i + 1] - times[i] if i + 1 < n else 1.0)):
            gap = 5.0 if loop else gap  # (a loop's echoes pair a knot's tangent with another segment)
            longest = 1.2 if regressive and rng.random() < 0.2 else 0.45
            side(0.0 if rng.random() < 0.1 else float(rng.uniform(0.05, longest) * gap))
        if i and rng.random() < 0.2:
            kn.SetPreValue(float(rng.normal()))
        if rng.random() < 0.15:
            kn.SetPreTanAlgorithm(Ts.TangentAlgorithmAutoEase if rng.random() < 0.5 else Ts.TangentAlgorithmCustom)
        if rng.random() < 0.15:
            kn.SetPostTanAlgorithm(Ts.TangentAlgorithmAutoEase if rng.random() < 0.5 else Ts.TangentAlgorithmCustom)
        spline.SetKnot(kn)
    spline.SetPreExtrapolation(_extrapolation(EXTRAPS[int(rng.integers(len(EXTRAPS)))], rng))
    spline.SetPostExtrapolation(_extrapolation(EXTRAPS[int(rng.integers(len(EXTRAPS)))], rng))
    if loop:
        lp = Ts.LoopParams()
        lp.protoStart, lp.protoEnd = 10.0, 20.0
        lp.numPreLoops, lp.numPostLoops = int(rng.integers(0, 2)), int(rng.integers(1, 3))
        lp.valueOffset = float(rng.normal())
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            spline.SetInnerLoopParams(lp)
    return spline


def random_stage(path: Path, seed: int, bad: str | None = None, regressive: bool = True) -> dict[str, Any]:
    """A USD file of 40 random splines (double, float and half; every tenth with an inner loop)
    between time-sampled scalar attributes (and a time-sampled float3 the reader skips); with
    ``bad``, one refusal at a random spline or attribute: a value-block segment (``"interp"``),
    a value-block extrapolation (``"extrap"``), a blocked time sample (``"sample"``), a spline
    without knots (``"empty"``) or a time sample that is not finite (``"nan"``). Returns the
    splines by channel name and what was broken where."""
    rng = np.random.default_rng(seed)
    stage = Usd.Stage.CreateInMemory()
    stage.SetTimeCodesPerSecond(float(rng.choice([24.0, 30.0, 25.0])))
    splines: dict[str, Any] = {}
    n = 40
    target = int(rng.integers(n))
    broken: dict[str, Any] = {}
    for s in range(n):
        prim = stage.DefinePrim(f"/World/P{s}")
        type_name = str(rng.choice(["double"] * 4 + ["float", "half"]))
        spline = _random_spline(rng, type_name, s % 10 == 7, regressive)
        if s == target and bad == "interp":
            knots = list(spline.GetKnots().values())
            k = int(rng.integers(max(len(knots) - 1, 1)))
            if len(knots) < 2:  # (a value block needs a segment)
                kn = Ts.Knot(type_name)
                kn.SetTime(float(knots[0].GetTime()) + 1.0)
                kn.SetValue(0.0)
                spline.SetKnot(kn)
                knots = list(spline.GetKnots().values())
            kn = knots[k]
            kn.SetNextInterpolation(Ts.InterpValueBlock)
            spline.SetKnot(kn)
            broken = {"channel": f"/World/P{s}.x", "key": k}
        if s == target and bad == "extrap":
            spline.SetPostExtrapolation(Ts.Extrapolation(Ts.ExtrapValueBlock))
            broken = {"channel": f"/World/P{s}.x", "field": "post"}
        if s == target and bad == "empty":
            spline = Ts.Spline(type_name)
            broken = {"channel": f"/World/P{s}.x"}
        prim.CreateAttribute("x", TYPES[type_name]).SetSpline(spline)
        splines[f"/World/P{s}.x"] = spline
        if s % 4 == 1:
            attr = prim.CreateAttribute("sampled", TYPES[str(rng.choice(list(TYPES)))])
            m = int(rng.integers(1, 9))
            for i, t in enumerate(np.cumsum(rng.uniform(0.5, 3.0, m)).round(2)):
                v: Any = float(rng.normal())
                if s == 4 * (target // 4) + 1 and i == m // 2 and bad in ("sample", "nan"):
                    v = Sdf.ValueBlock() if bad == "sample" else float("nan")
                    broken = {"channel": f"/World/P{s}.sampled", "key": i}
                attr.Set(v, float(t))
            prim.CreateAttribute("colour", Sdf.ValueTypeNames.Float3).Set((1.0, 2.0, 3.0), 1.0)
    text = stage.GetRootLayer().ExportToString()
    if path.suffix == ".usda":
        path.write_text(text)
    else:
        layer = Sdf.Layer.CreateAnonymous(".usda")
        layer.ImportFromString(text)
        layer.Export(str(path))
    return {"splines": splines, "broken": broken}


def _three(path: Path) -> tuple[mc.Clip, mc.Clip, mc.Clip]:
    return read_usd(path), read_usd_before(path), read_usd(path, per_key=True)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("ext", [".usda", ".usdc"])
def test_bulk_read_is_the_old_read_and_the_per_knot_read(seed: int, ext: str, tmp_path: Path) -> None:
    path = tmp_path / f"random{ext}"
    random_stage(path, seed)
    new, old, ref = _three(path)
    assert_same_clip(new, ref)  # keys, handles, settings, meta; engine tables bit for bit; sampled exactly
    assert_same_clip(old, ref)
    assert list(new.channels) == list(old.channels)
    for name, ch in new.channels.items():
        assert ch == old.channels[name], name
    # one key table holds every spline without an inner loop and every time-sampled attribute
    tables = {id(c.__dict__["_src"][0]) for c in new.channels.values() if "_src" in c.__dict__}
    plain = [n for n, c in new.channels.items() if c.inner_loop is None]
    assert len(tables) == 1 and all("_src" in new.channels[n].__dict__ for n in plain)
    assert any(n.endswith(".sampled") for n in plain) and any(c.inner_loop is not None for c in new.channels.values())
    kinds = {k.interp for c in new.channels.values() for k in c.keys}
    assert kinds == {"bezier", "linear", "constant"}
    assert any(k.v_in is not None for c in new.channels.values() for k in c.keys)
    assert any(k.meta for c in new.channels.values() for k in c.keys)
    assert {c.weighted for c in new.channels.values()} == {True, False}


def _ts_eval(spline: Any, t: float, keys: np.ndarray) -> float:
    """``spline.Eval(t)``; NaN where Ts fails its own check at an exact repetition boundary
    (its float64 hop by whole periods lands one step outside the knots: the writer's report says
    so too), an error anywhere else."""
    try:
        return float(spline.Eval(t))
    except pxr.Tf.ErrorException:
        span = keys[-1] - keys[0]
        q = (t - keys[0]) / span
        assert abs(q - round(q)) <= 1e-12 * max(1.0, abs(q)), t
        return math.nan


def _key_images(t: np.ndarray, keys: np.ndarray) -> np.ndarray:
    """Where ``t`` beyond the keys is the image of a key's time in a repetition (shifted by whole
    periods, or reflected): the repetition boundaries, where Ts's float64 hop by periods lands on
    either side, and the key instants of a reflected (oscillating) repetition, where Ts and
    motioncurves take the two sides of a jump (a held segment's end, a dual value). Both one-sided
    approaches, 1e-9 of the interval away, are still compared."""
    t0, tn = keys[0], keys[-1]
    span = tn - t0
    images = np.concatenate([t0 + k * span + np.concatenate([keys - t0, tn - keys]) for k in range(-4, 5)])
    near = np.min(np.abs(t[:, None] - images[None, :]), axis=1) <= 1e-12 * max(1.0, float(np.max(np.abs(keys))))
    return near & ((t < t0) | (t > tn))


@pytest.mark.parametrize("seed", range(3))
def test_bulk_read_evaluates_as_ts_on_the_dense_grid(seed: int, tmp_path: Path) -> None:
    """Every channel without an inner loop on the dense grid (8 points an interval, every key,
    both one-sided approaches, two periods into each extrapolation) against the spline's own
    ``Eval``, but for the key instants of repetitions (:func:`_key_images`). Inner loops are
    compared with Ts's bake and Eval in tests/test_io_usd.py: with random knots Ts's Eval of a
    loop differs from its own bake (at a last knot under an oscillating extrapolation it gives a
    knot the loop's echo hides; an echoed tangent longer than the segment that reuses it)."""
    path = tmp_path / "random.usda"
    made = random_stage(path, seed, regressive=False)  # (Ts's Eval of regressive stored widths is not exact)
    clip = read_usd(path)
    checked = 0
    for name, spline in made["splines"].items():
        ch = clip[name]
        if ch.inner_loop is not None:  # (against Ts's bake: tests/test_io_usd.py; see the docstring)
            continue
        t = dense_times(ch)
        keys = np.array([k.t for k in ch.expanded.keys])
        span = keys[-1] - keys[0]
        if span > 0:  # the instants where a repetition holds a key's time are not compared
            t = t[~_key_images(t, keys)]
        want = np.array([_ts_eval(spline, float(x), keys) for x in t], float)
        t, want = t[~np.isnan(want)], want[~np.isnan(want)]
        got = np.asarray(ch(t), float)
        scale = max(float(np.ptp(want)), 1.0)
        tol = 2e-3 if spline.GetValueTypeName() == "half" else 1e-6 if spline.GetValueTypeName() == "float" else 1e-9
        assert np.max(np.abs(got - want)) <= tol * scale, name
        checked += 1
    assert checked == 36


@pytest.mark.parametrize("bad", ["interp", "extrap", "sample", "empty", "nan"])
@pytest.mark.parametrize("seed", range(3))
def test_bulk_read_refuses_what_the_old_reads_refuse(bad: str, seed: int, tmp_path: Path) -> None:
    """The first refusal in file order, with the same one-line message naming the file, the
    channel (prim/attribute), the knot index and the field."""
    path = tmp_path / f"bad_{bad}.usda"
    broken = random_stage(path, seed, bad)["broken"]
    assert broken
    errors = []
    for read in (read_usd, read_usd_before, lambda p: read_usd(p, per_key=True)):
        with pytest.raises(mc.FormatError) as e:
            read(path)
        errors.append(e.value)
    for e in errors:
        assert str(e) == str(errors[-1]) and "\n" not in str(e)
        assert (e.file, e.channel, e.key, e.field) == (errors[-1].file, errors[-1].channel, errors[-1].key,
                                                        errors[-1].field)
        assert e.file == str(path) and e.channel == broken["channel"]
        if "key" in broken:
            assert e.key == broken["key"]
        if "field" in broken:
            assert e.field == broken["field"]
    if bad in ("interp", "nan"):
        assert errors[0].field == {"interp": "interp", "nan": "v"}[bad]


def test_bulk_read_of_a_spline_file_makes_no_key_objects(tmp_path: Path) -> None:
    path = tmp_path / "plain.usdc"
    random_stage(path, 4)
    clip = read_usd(path)
    for c in clip.channels.values():
        if isinstance(c, Curve) and c.inner_loop is None:
            assert "keys" not in c.__dict__

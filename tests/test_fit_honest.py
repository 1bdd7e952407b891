"""Fitting and simplifying keep their tolerance on the whole curve (issue 15, section 1).

The reported error of ``fit`` and ``simplify`` (library and command line) is the largest difference
measured between the input curve and the result on the honest grid of
:func:`motioncurves.measure.dense_times`, and ``--max-error`` holds on it: BVH samples are the curve
straight between frames, as they are read, not points."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import Clip, Curve, Extrapolation, Key, museum
from motioncurves import fit as F
from motioncurves.cli import main
from motioncurves.measure import angle_deviation, dense_times, deviation
from motioncurves.quaternion import QuaternionCurve, QuaternionKey

BVH = Path(__file__).parent / "data" / "bvh"
#: take -> largest share of its samples kept as keys at 0.5% of each channel's range
TAKES = {
    "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh": 0.10,
    # this take's samples turn by 8-60 tolerances a frame (capture noise far above 0.5% of the
    # range): the least-squares fit keeps 28.6%, with the segmentation of its noisy channels 24.8%
    # (see fit's module docstring)
    "npybvh_example_cmu.bvh": 0.25,
    "bvh-python_test_mocapbank.bvh": 0.25,
    "bvh-python_test_freebvh.bvh": 0.25,
}


def run(capsys: pytest.CaptureFixture[str], *argv: object) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def eighth_frame_errors(a: Clip, b: Clip) -> np.ndarray:
    """Per channel, the largest |a - b| on the 1/8-frame grid over the take's frames."""
    t = a.channels[a.names[0]].times
    g = np.concatenate([(t[:-1, None] + np.diff(t)[:, None] * (np.arange(8) / 8.0)[None, :]).ravel(), t[-1:]])
    return np.max(np.abs(a.sample(g) - b.sample(g)), axis=1)


# -------------------------------------------------------------------------------------------------
# fit: the four BVH takes
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("take", list(TAKES))
def test_bvh_takes_within_tolerance_between_the_frames(take: str) -> None:
    clip = mc.io.read_any(BVH / take)
    out, stats = F.fit_clip(clip, "0.5%")
    by = {s.name: s for s in stats}
    eighth = dict(zip(clip.names, eighth_frame_errors(clip, out), strict=True))
    for n in clip.names:
        a, b = clip.channels[n], out.channels[n]
        tol = 0.005 * float(np.ptp(a.values))
        s = by[n]
        assert s.tolerance == pytest.approx(tol, rel=1e-12, abs=1e-15)
        d = deviation(a, b)  # the measure's own grid
        assert s.max_error == pytest.approx(d.value, rel=1e-9, abs=1e-12), n
        assert d.value <= tol * (1 + 1e-9) + 1e-12, f"{n}: {d.value / max(tol, 1e-300):.3f} of the tolerance at {d.at}"
        assert eighth[n] <= tol * (1 + 1e-9) + 1e-12, n
    samples = sum(s.samples for s in stats)
    keys = sum(s.keys for s in stats)
    assert samples == sum(len(clip.channels[n].keys) for n in clip.names)
    assert keys <= TAKES[take] * samples, f"{keys} keys of {samples} samples ({keys / samples:.1%})"


def test_the_cli_reports_the_dense_measure(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    take = BVH / "npybvh_example_cmu.bvh"
    out = tmp_path / "fit.json"
    code, stdout, err = run(capsys, "fit", take, out, "--max-error", "0.5%", "--format", "json")
    assert code == 0, err
    doc = json.loads(stdout)["channels"]
    src, fitted = mc.io.read_any(take), mc.load(out)
    worst = 0.0
    for c in doc:
        d = deviation(src.channels[c["name"]], fitted.channels[c["name"]])  # read back as a user would
        assert c["max_error"] == pytest.approx(d.value, rel=1e-9, abs=1e-12), c["name"]
        assert c["max_error"] <= c["tolerance"] * (1 + 1e-9) + 1e-12
        if c["tolerance"] > 0:
            worst = max(worst, c["max_error"] / c["tolerance"])
    code, _, err = run(capsys, "fit", take, out, "--max-error", "0.5%")
    assert code == 0
    assert f"largest error {worst:.3f} of the tolerance" in err and "measured on the continuous curve" in err


def jump_clip() -> Clip:
    """A smooth channel with a one-frame jump between frames 40 and 41 (an Euler wrap), as raw
    samples (linear keys at every frame)."""
    t = np.arange(0, 90.0)
    y = 20 * np.sin(t / 15) + np.where(t > 40, 90.0, 0.0)
    return Clip({"a.rx": Curve([Key(float(a), float(b), interp="linear", tangent="vector")
                                for a, b in zip(t, y, strict=True)])}, fps=30)


def test_a_one_frame_jump_stays_a_ramp_unless_steps_are_asked_for(tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    src = tmp_path / "jump.json"
    mc.save(jump_clip(), src)
    out = tmp_path / "out.json"
    code, stdout, err = run(capsys, "fit", src, out, "--max-error", "0.5%", "--format", "json")
    assert code == 0, err
    cv = mc.load(out)["a.rx"]
    by_t = {k.t: k for k in cv.keys}
    assert by_t[40.0].interp == "linear" and 41.0 in by_t  # the ramp, as in the input
    assert not any(k.interp == "constant" for k in cv.keys)
    (ch,) = json.loads(stdout)["channels"]
    assert ch["max_error"] <= ch["tolerance"] * (1 + 1e-9) and ch["ramps"] >= 1 and ch["steps"] == 0
    # asked for steps: a held key and the error says what the step costs (the whole jump, at the
    # frame's end, against the input's one-frame ramp)
    code, stdout, err = run(capsys, "fit", src, out, "--max-error", "0.5%", "--steps", "--format", "json")
    assert code == 0, err
    (ch,) = json.loads(stdout)["channels"]
    cv = mc.load(out)["a.rx"]
    assert {k.t: k for k in cv.keys}[40.0].interp == "constant"
    y = jump_clip()["a.rx"].values
    jump = abs(y[41] - y[40])
    assert ch["steps"] == 1 and ch["max_error"] == pytest.approx(ch["step_cost"])
    assert jump - 2 * ch["tolerance"] <= ch["max_error"] <= jump + 2 * ch["tolerance"]
    assert ch["at"] == pytest.approx(41.0)
    code, _, err = run(capsys, "fit", src, out, "--max-error", "0.5%", "--steps")
    assert code == 0 and "1 step (--steps)" in err and "costing up to" in err


def test_bulges_between_samples_are_refined() -> None:
    """Noisy samples at 120 fps: a fit that only meets the samples bulges between them; the fit's
    own check is exact on every sample interval, and agrees with the measure."""
    rng = np.random.default_rng(11)
    t = np.arange(0, 400.0)
    y = np.cumsum(rng.normal(0, 1, len(t))) + 5 * np.sin(t / 9)
    tol = 0.005 * float(np.ptp(y))
    (cv,), (s,) = F.fit_arrays(t, y[None], [tol])
    lin = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, y, strict=True)])
    g = dense_times(lin, cv, per=64)
    assert float(np.max(np.abs(np.asarray(cv(g)) - np.asarray(lin(g))))) <= tol * (1 + 1e-9)
    assert s.max_error == pytest.approx(deviation(lin, cv).value, rel=1e-12)


@pytest.mark.parametrize("side", ["linear", "cycle_offset", "cycle", "oscillate"])
def test_extrapolation_is_kept_within_the_tolerance(side: str) -> None:
    """Two periods of each extrapolation are measured: a linear side continues with the input's
    slope, an offset cycle with its end-to-end change."""
    t = np.arange(0, 120.0)
    y = 10 * np.sin(t / 11) + t / 7
    c = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, y, strict=True)],
              pre=Extrapolation(side), post=Extrapolation(side))
    cv, s = F.fit(c, "0.5%", full_output=True)
    assert s.max_error <= s.tolerance * (1 + 1e-9)
    assert s.max_error == pytest.approx(deviation(c, cv).value, rel=1e-12)
    far = np.linspace(-240, 360, 2401)
    assert float(np.max(np.abs(np.asarray(c(far)) - np.asarray(cv(far))))) <= s.tolerance * (1 + 1e-9)


# -------------------------------------------------------------------------------------------------
# fit: curves that are not samples (curved between keys, jumps, holds), museum and seeded random
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_fit_every_exhibit_within_its_tolerance(name: str) -> None:
    c = museum.get(name)
    cv, s = F.fit(c, "0.5%", full_output=True)
    assert s.max_error == pytest.approx(deviation(c, cv).value, rel=1e-9, abs=1e-12)
    assert s.max_error <= s.tolerance * (1 + 1e-9) + 1e-12, f"{s.max_error / max(s.tolerance, 1e-300):.3g} at {s.at}"


INTERPS = ["bezier", "bezier", "linear", "constant", "step_next", "sine", "quad", "back", "elastic", "bounce"]
MODES = ["auto_clamped", "auto", "vector", "flat", "free", "aligned", "catmull_rom", "natural"]
SIDES = ["constant", "linear", "cycle", "cycle_offset", "oscillate"]


def random_curve(rng: np.random.Generator) -> Curve:
    n = int(rng.integers(2, 9))
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.5, 15, n - 1))])
    keys = []
    for i in range(n):
        mode = MODES[int(rng.integers(len(MODES)))]
        kw: dict[str, Any] = {}
        if mode in ("free", "aligned"):
            left = t[i] - t[i - 1] if i else 1.0
            right = t[i + 1] - t[i] if i + 1 < n else 1.0
            kw = {"in_handle": (-left * rng.uniform(0.05, 0.6), rng.uniform(-20, 20)),
                  "out_handle": (right * rng.uniform(0.05, 0.6), rng.uniform(-20, 20))}
        v_in = float(rng.uniform(-50, 50)) if i and rng.random() < 0.1 else None
        keys.append(Key(float(t[i]), float(rng.uniform(-50, 50)), interp=INTERPS[int(rng.integers(len(INTERPS)))],
                        tangent=mode, v_in=v_in, **kw))
    return Curve(keys, weighted=bool(rng.random() < 0.3), pre=Extrapolation(SIDES[int(rng.integers(5))]),
                 post=Extrapolation(SIDES[int(rng.integers(5))]))


@pytest.mark.parametrize("seed", range(4))
def test_fit_seeded_random_curves_within_their_tolerance(seed: int) -> None:
    """Every interpolation, tangent mode and extrapolation, dual values, holds and step-nexts."""
    rng = np.random.default_rng(100 + seed)
    for _ in range(6):
        c = random_curve(rng)
        cv, s = F.fit(c, "1%", full_output=True)
        assert s.max_error == pytest.approx(deviation(c, cv).value, rel=1e-9, abs=1e-12)
        assert s.max_error <= s.tolerance * (1 + 1e-9) + 1e-9, (c, s)


# -------------------------------------------------------------------------------------------------
# simplify
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(4))
def test_simplify_reports_the_dense_error(seed: int) -> None:
    rng = np.random.default_rng(seed)
    for _ in range(6):
        c = random_curve(rng)
        s, st = F.simplify(c, "1%", full_output=True)
        lo, hi = c.piecewise.value_range()
        assert st.tolerance == pytest.approx(0.01 * (hi - lo))
        d = deviation(c, s)
        assert st.max_error == pytest.approx(d.value, rel=1e-9, abs=1e-12)
        assert d.value <= st.tolerance * (1 + 1e-9) + 1e-9 * max(1.0, float(np.max(np.abs(c.values))))
        assert set(s.times.tolist()) <= set(c.times.tolist())


def test_simplify_to_a_key_count_reports_the_error_it_reached(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    t = np.arange(0, 200.0)
    c = Curve([Key(float(a), float(np.sin(a / 13) * 5 + a / 20), interp="linear") for a in t])
    s, st = F.simplify(c, n_keys=12, full_output=True)
    assert len(s.keys) <= 12
    assert st.max_error == pytest.approx(deviation(c, s).value, rel=1e-12) and st.max_error > 0
    src, out = tmp_path / "c.json", tmp_path / "s.json"
    mc.save(Clip({"c": c}), src)
    code, stdout, err = run(capsys, "simplify", src, out, "--keys", "12", "--format", "json")
    assert code == 0, err
    (row,) = json.loads(stdout)["channels"]
    assert row["max_error"] == pytest.approx(deviation(c, mc.load(out)["c"]).value, rel=1e-9)
    code, _, err = run(capsys, "simplify", src, out, "--keys", "12")
    share = 100.0 * row["max_error"] / float(np.ptp(c.values))
    assert f"largest deviation {row['max_error']:.4g} (c at t=" in err and f"{share:.3g}% of its range" in err
    # with a tolerance, the headline is relative to it, as fit's
    code, _, err = run(capsys, "simplify", src, out, "--max-error", "1%")
    s1 = mc.load(out)["c"]
    ratio = deviation(c, s1).value / (0.01 * float(np.ptp(c.values)))
    assert code == 0 and f"largest error {ratio:.3f} of the tolerance (c at t=" in err


def test_simplify_keeps_a_held_run_exactly_constant() -> None:
    """A channel that holds one value (raw samples of a still joint) stays exactly that value:
    its kept keys are flat, not least-squares slopes of 1e-14 (which the command line showed as
    "inf of its tolerance", the tolerance of a constant channel being 0)."""
    held = Curve([Key(float(t), 2.5, interp="linear") for t in range(20)])
    moving = Curve([Key(float(t), float(np.sin(t)), interp="bezier") for t in range(20)])
    out, stats = F.simplify_clip(Clip({"held": held, "moving": moving}), "1%")
    by = {s.name: s for s in stats}
    assert by["held"].tolerance == 0.0 and by["held"].max_error == 0.0
    assert deviation(held, out["held"]).value == 0.0
    assert by["moving"].max_error <= by["moving"].tolerance


def tilted(angle: float, tilt: float) -> tuple[float, float, float, float]:
    """A rotation by ``angle`` degrees about z, its quaternion lifted towards x by ``tilt``."""
    a = np.radians(angle) / 2
    v = np.array([0, 0, np.sin(a), np.cos(a)]) * np.cos(tilt) + np.array([1.0, 0, 0, 0]) * np.sin(tilt)
    v /= np.linalg.norm(v)
    return (float(v[0]), float(v[1]), float(v[2]), float(v[3]))


def test_quaternion_simplify_measures_the_angle_between_keys() -> None:
    """Two keys tilted off the slerp from the first to the last one by 1 degree, far apart: at the
    keys the slerp without them is 1 degree off, between them (a great circle bulges away from
    the slerp's) 1.31 degrees. Within 1.2 degrees, the keys must stay; what is reported is the
    angle measured on the dense grid."""
    e = np.radians(0.5)
    c = QuaternionCurve((QuaternionKey(0, tilted(0, 0)), QuaternionKey(10, tilted(10, e)),
                         QuaternionKey(170, tilted(170, e)), QuaternionKey(180, tilted(180, 0))))
    s, st = F.simplify(c, max_angle=1.2, full_output=True)
    measured = np.degrees(angle_deviation(c, s).value)
    assert measured <= 1.2 and st.max_error == pytest.approx(measured, rel=1e-9)
    assert len(s.keys) == 3
    clip = Clip({"r": c}, fps=30)
    _, stats = F.simplify_clip(clip, "1%", max_angle=1.2)
    assert stats[0].max_error == pytest.approx(measured, rel=1e-9)
    _, stats = F.fit_clip(clip, "1%", max_angle=1.2)
    assert stats[0].max_error == pytest.approx(measured, rel=1e-9)


# -------------------------------------------------------------------------------------------------
# one function per verb
# -------------------------------------------------------------------------------------------------


def test_fit_and_simplify_take_curves_clips_and_arrays() -> None:
    t = np.arange(0, 240.0)
    y = np.stack([np.sin(t / 20), np.cos(t / 31) * 3])
    curve = F.fit(y[0], "0.5%", times=t)
    assert isinstance(curve, Curve) and len(curve.keys) < 30
    curves, stats = F.fit(y, "0.5%", times=t, full_output=True)
    assert len(curves) == 2 and [s.name for s in stats] == ["channel 0", "channel 1"]
    lin = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, y[1], strict=True)])
    assert stats[1].max_error == pytest.approx(deviation(lin, curves[1]).value, rel=1e-12)
    again, st = F.fit(lin, "0.5%", full_output=True)
    assert isinstance(again, Curve) and st.max_error <= st.tolerance * (1 + 1e-9)
    clip = Clip({"a": lin}, fps=30)
    out = F.fit(clip, "0.5%")
    assert isinstance(out, Clip) and len(out["a"].keys) == len(again.keys)
    # simplify: a percentage of the curve's value range, as fit_samples takes it
    s1, r1 = F.simplify(lin, "1%", full_output=True)
    s2 = F.simplify(lin, 0.01 * float(np.ptp(y[1])))
    assert r1.tolerance == pytest.approx(0.01 * float(np.ptp(y[1]))) and s1 == s2
    thin = F.simplify(y[1], "1%", times=t)
    assert isinstance(thin, Curve) and set(thin.times.tolist()) <= set(t.tolist())
    assert isinstance(F.simplify(clip, "1%"), Clip)
    # the old names keep working
    assert isinstance(F.fit_samples(t, y[0], "0.5%"), Curve)
    assert len(F.fit_arrays(t, y, [0.01, 0.01])[0]) == 2
    assert isinstance(F.fit_clip(clip, "0.5%")[0], Clip) and isinstance(F.simplify_clip(clip, "1%")[0], Clip)
    with pytest.raises(ValueError, match="exactly one"):
        F.simplify(lin)
    with pytest.raises(ValueError, match="percentage"):
        F.simplify(lin, "lots")


def test_the_fit_of_noisy_capture_adds_little_jerk() -> None:
    """Smooth motion with capture noise at the tolerance's scale (120 fps): the raw take has two
    flags in the motion report; a fit that follows the samples with short bulging segments (the
    fit of 86602f0: 473 acceleration, jerk and speed flags on 1219 keys) adds jerk the motion
    never had. This one stays below one such flag per 20 keys (33 on 1046)."""
    from motioncurves.report import motion_report

    rng = np.random.default_rng(4)
    t = np.arange(0, 600.0)
    chans = {}
    for i in range(6):
        y = 20 * np.sin(t / (30 + 7 * i) + i) + 6 * np.sin(t / (11 + 3 * i)) + rng.normal(0, 0.3, len(t))
        chans[f"j{i}.rx"] = Curve([Key(float(a), float(b), interp="linear", tangent="vector")
                                   for a, b in zip(t, y, strict=True)])
    clip = Clip(chans, fps=120)
    out, stats = F.fit_clip(clip, "0.5%")
    assert all(s.max_error <= s.tolerance * (1 + 1e-9) for s in stats)
    raw = motion_report(clip)
    fitted = motion_report(out)
    motion = ("speed", "acceleration", "jerk")
    assert sum(f.kind in motion for f in raw.flags) <= 2
    keys = sum(s.keys for s in stats)
    assert sum(f.kind in motion for f in fitted.flags) <= keys / 20


def test_noisy_capture_is_segmented_into_fewer_keys_within_the_tolerance() -> None:
    """Capture noise far above the tolerance (a sample's noise ~10 tolerances, 120 fps): the
    least-squares fit keeps 51.5% of the samples; the segmentation of such channels (the fewest
    cubic segments through sample values, a shortest path, fit's module docstring) 41.4%, within
    the tolerance on the continuous curve, with the one-frame jump still a one-frame ramp (a step
    with ``steps``, whose cost is reported)."""
    rng = np.random.default_rng(7)
    t = np.arange(0, 300.0)
    chans = {}
    for i in range(8):
        y = 20 * np.sin(t / (25 + 5 * i) + i) + rng.normal(0, 1.0, len(t))
        if i == 3:
            y[150:] += 30.0  # a one-frame jump between frames 149 and 150
        chans[f"j{i}.rx"] = Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, y, strict=True)])
    clip = Clip(chans, fps=120)
    out, stats = F.fit_clip(clip, "0.5%")
    for s in stats:
        d = deviation(clip.channels[s.name], out.channels[s.name])
        assert s.max_error == pytest.approx(d.value, rel=1e-9, abs=1e-12)
        assert d.value <= s.tolerance * (1 + 1e-9), s.name
    eighth = eighth_frame_errors(clip, out)
    assert all(e <= s.tolerance * (1 + 1e-9) for e, s in zip(eighth, stats, strict=True))
    keys = sum(s.keys for s in stats)
    assert keys <= 0.45 * sum(s.samples for s in stats)
    jump = {k.t: k.interp for k in out.channels["j3.rx"].keys}
    assert jump[149.0] == "linear" and 150.0 in jump and not any(149 < k < 150 for k in jump)
    # with steps: a constant key over the jump, and what it costs is reported
    out_s, stats_s = F.fit_clip(clip, "0.5%", steps=True)
    steps = {k.t: k.interp for k in out_s.channels["j3.rx"].keys}
    assert steps[149.0] == "constant" and 150.0 in steps
    s3 = {s.name: s for s in stats_s}["j3.rx"]
    assert s3.steps == 1 and s3.step_cost > 10.0

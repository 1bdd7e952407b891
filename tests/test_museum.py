"""Every museum exhibit builds, passes through its keys, and shows its advertised pathology."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import _kernels, museum
from motioncurves.analysis import overshoots


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_exhibit_passes_through_keys_and_samples_finitely(name: str) -> None:
    c = museum.get(name)
    if isinstance(c, mc.Curve):  # (a B-spline's control values are not on the curve)
        np.testing.assert_allclose(c(c.times), c.values, atol=1e-9 * max(1.0, float(np.max(np.abs(c.values)))))
    lo, hi = knots(c)[0], knots(c)[-1]
    t = np.linspace(lo - (hi - lo), hi + (hi - lo), 999)
    assert np.all(np.isfinite(np.asarray(c(t))))


def test_pathologies_show() -> None:
    assert overshoots(museum.get("overshoot").piecewise)
    assert not overshoots(museum.get("auto_clamped_wave").piecewise)
    assert -1 in museum.get("steps").piecewise.continuity().tolist()
    assert museum.get("cusp").piecewise.continuity().tolist() == [0]
    assert np.all(museum.get("natural_spline").piecewise.continuity() >= 2)
    assert museum.get("dual_valued_jump").piecewise.continuity().tolist() == [-1]
    saw = museum.get("sawtooth_cycle")
    boundaries = np.array([-48.0, -24.0, 48.0, 72.0])
    assert np.asarray(saw(boundaries)).tolist() == [1.0, 1.0, 0.0, 0.0]  # far: the repetition away from the keys
    near = saw.replace(pre=replace(saw.pre, seam="near"), post=replace(saw.post, seam="near"))
    assert np.asarray(near(boundaries)).tolist() == [0.0, 0.0, 1.0, 1.0]
    with pytest.raises(KeyError, match="museum holds"):
        museum.get("nope")


def test_museum_clip() -> None:
    clip = museum.clip()
    assert len(clip.names) == len(museum.exhibits())
    assert clip.sample(np.arange(0, 48.0)).shape == (len(clip.names), 48)


def knots(c: Any) -> np.ndarray:
    """An exhibit's key times (a B-spline's breakpoints)."""
    return np.asarray(c.piecewise.breaks, dtype=float)


def _times(c: Any, n: int = 1500, seed: int = 0) -> np.ndarray:
    """Keys, repetition boundaries, and random times over the keys and two spans either side."""
    lo, hi = float(knots(c)[0]), float(knots(c)[-1])
    span = hi - lo if hi > lo else 1.0
    rng = np.random.default_rng(seed)
    bounds = lo + span * np.arange(-3, 4)
    return np.sort(np.concatenate([knots(c), bounds, rng.uniform(lo - 2 * span, hi + 2 * span, n)]))


@pytest.mark.skipif(not _kernels.enabled(), reason="the compiled kernels are disabled (MOTIONCURVES_KERNELS=0)")
@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_kernels_match_the_reference_on_every_exhibit(name: str) -> None:
    from motioncurves.piecewise import evaluate

    c = museum.get(name)
    table = c.piecewise.table
    t = _times(c)
    # derivatives at a near-vertical handle's key (x'(u) ~ 1e-6) carry the conditioning of the
    # y(x) solve: the two paths' u differ there by ~1e-15, which x'' / x' amplifies (see
    # tests/test_kernels.py); values agree to rounding everywhere
    for d, rtol in ((0, 1e-12), (1, 1e-8), (2, 1e-8)):
        ref = evaluate(table, t, d, fast=False)
        got = evaluate(table, t, d, fast=True)
        scale = max(1.0, float(np.max(np.abs(ref))))
        np.testing.assert_allclose(got, ref, rtol=rtol, atol=rtol * scale)


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_insert_then_simplify_keeps_every_exhibit(name: str) -> None:
    """Keys inserted without changing the shape (7 per segment), then simplified within 1e-4 of the
    range: the exhibit within the tolerance, no more keys than inserted; a stepped exhibit comes
    back to its own keys exactly. Exhibits whose shape no key can be inserted into refuse."""
    from motioncurves import edit, fit

    c = museum.get(name)
    extra = np.concatenate([np.linspace(a, b, 9)[1:-1] for a, b in zip(knots(c)[:-1], knots(c)[1:], strict=True)])
    try:
        dense = edit.insert_keys(c, extra)
    except ValueError as e:
        assert name in ("elastic_settle", "overreaching_handles"), e  # easing; contain-repaired handles
        return
    t = _times(c, seed=3)
    span = max(float(np.ptp(np.asarray(c(t)))), 1e-12)
    np.testing.assert_allclose(dense(t), c(t), rtol=0, atol=1e-12 * span)
    if not isinstance(c, mc.Curve):  # a B-spline takes knots (Boehm); simplify works on keys
        assert len(dense.control) == len(c.control) + len(extra)
        return
    tol = 1e-4 * span
    slim = fit.simplify(dense, tol)
    inside = t[(t >= knots(c)[0]) & (t <= knots(c)[-1])]
    assert float(np.max(np.abs(np.asarray(slim(inside)) - np.asarray(c(inside))))) <= tol
    assert len(slim.keys) <= len(dense.keys)
    if name == "steps":
        assert [(k.t, k.v, k.interp) for k in slim.keys] == [(k.t, k.v, k.interp) for k in c.keys]


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_retiming_every_exhibit(name: str, settled_kernels: None) -> None:
    """Scaled about a pivot, and run backwards (twice: the exhibit again), the exhibit is the same
    curve in the new time; backwards, a jump's own instant takes the other side's value (every
    curve is right-continuous)."""
    from motioncurves import edit

    c = museum.get(name)
    t = _times(c, seed=4)
    span = max(float(np.ptp(np.asarray(c(t)))), 1e-12)
    scaled = edit.retime(c, scale=2.0, pivot=3.0)
    np.testing.assert_allclose(scaled(3.0 + 2.0 * (t - 3.0)), c(t), rtol=0, atol=1e-12 * span)
    back = edit.retime(c, reverse=True, pivot=0.0)
    instants = np.isin(t, knots(c))
    np.testing.assert_allclose(np.asarray(back(-t))[~instants], np.asarray(c(t))[~instants], rtol=0,
                               atol=1e-12 * span)
    # run backwards twice: the exhibit again, bit for bit (settled_kernels: both on one evaluation path)
    np.testing.assert_array_equal(edit.retime(back, reverse=True, pivot=0.0)(t), c(t))


def test_the_museum_survives_the_file_format(tmp_path: Path, settled_kernels: None) -> None:
    clip = museum.clip()
    mc.save(clip, tmp_path / "museum.json")
    again = mc.load(tmp_path / "museum.json")
    assert again.names == clip.names
    for name in clip.names:
        t = _times(clip[name])
        np.testing.assert_array_equal(again[name](t), clip[name](t))  # (settled_kernels: bit for bit, one path)


#: exhibits a format cannot hold, and why (the writer refuses them with a FormatError)
UNWRITABLE = {
    ("usd", "huge_times"): "cycle counts on one side, forever on the other",
    ("maya", "huge_times"): "cycle counts on one side, forever on the other",
}


@pytest.mark.parametrize("target", ["usd", "maya"])
@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_exports_evaluate_as_the_exhibit_or_say_why_not(tmp_path: Path, target: str, name: str) -> None:
    """Written to USD or Maya and read back, each exhibit evaluates as before within the error the
    writer reports (0 when nothing was fitted), or the writer refuses it; only the instants where a
    noted seam rule differs may differ more."""
    if target == "usd":
        pytest.importorskip("pxr")
        from motioncurves.io.usd import read_usd as read
        from motioncurves.io.usd import write_usd as write
        path, channel = tmp_path / "m.usda", f"/museum.{name}"
    else:
        from motioncurves.io.maya import read_maya as read
        from motioncurves.io.maya import write_maya as write
        path, channel = tmp_path / "m.ma", f"museum.{name}"
    c = museum.get(name)
    clip = mc.Clip({channel: c}, fps=24)
    if (target, name) in UNWRITABLE:
        with pytest.raises(mc.FormatError):
            write(clip, path)
        assert not path.exists()
        return
    report = write(clip, path)[channel]
    back = read(path)
    got_curve = back[back.names[0]]
    t = _times(c, seed=1)
    seam_noted = any("repetition boundary" in n for n in report["notes"])
    if seam_noted:  # the boundaries themselves follow the target's rule
        lo, hi = float(knots(c)[0]), float(knots(c)[-1])
        q = (t - lo) / (hi - lo)
        t = t[~np.isclose(q, np.round(q), rtol=0, atol=1e-9)]
    if any("key instant" in n for n in report["notes"]):  # step_next as USD holds it: all but the instant
        t = t[~np.isin(t, knots(c))]
    ref = np.asarray(c(t))
    err = float(np.max(np.abs(np.asarray(got_curve(t)) - ref))) / max(float(np.ptp(ref)), 1e-12)
    assert err <= 1.5 * report["max_error"] + 1e-12, (err, report)


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_gltf_export_evaluates_as_the_exhibit_within_its_reported_error(tmp_path: Path, name: str) -> None:
    """Each exhibit as a node's translation.x, written to glTF (float32 seconds, no extrapolation)
    and read back: over its keys it is the exhibit within the error the report states (exact
    samplers, resampling, merged float32 collisions, ramps at jumps excluded as stated)."""
    from motioncurves.io.gltf import read_gltf, write_gltf

    c = museum.get(name)
    channel = f"{name}.translation.x"
    report = write_gltf(mc.Clip({channel: c}, fps=24), tmp_path / "m.gltf")
    info = report["animations"]["animation"]["channels"][channel]
    back = next(iter(read_gltf(tmp_path / "m.gltf").values()))[channel]
    lo, hi = float(knots(c)[0]), float(knots(c)[-1])
    t = np.linspace(lo, hi, 2001)
    ramps = [n for n in info["notes"] if "ramps" in n]
    if ramps:  # a jump is a ramp one float32 step of the time wide before its key (reported there)
        near = np.min(np.abs(t[:, None] - knots(c)[None, :]), axis=1) <= 4 * np.spacing(np.float32(hi / 24)) * 24
        t = t[~near]
    ref = np.asarray(c(t))
    err = float(np.max(np.abs(np.asarray(back(t / 24)) - ref)))
    # (values are float32 too: between the report's check points the rounding may reach a little further)
    f32 = 2 * float(np.finfo(np.float32).eps) * float(np.max(np.abs(ref)))
    assert err <= 1.5 * info["max_error"] + f32, (err, info)
    if info["max_error"] > report["tolerance"]:  # over the tolerance: the report says why
        assert any(w in n for n in info["notes"]
                   for w in ("stopped", "merged", "float32", "beyond the keys", "only inside")), info


def test_csv_holds_every_exhibit_exactly_at_its_sample_times(tmp_path: Path, settled_kernels: None) -> None:
    """The museum as a CSV table at every exhibit's keys and a frame grid (huge_times' keys near
    10^7 frames included): read back, each column is the exhibit at those times, bit for bit."""
    from motioncurves.io.csv import read_csv, write_csv

    clip = museum.clip()
    times = np.unique(np.concatenate([np.arange(-24.0, 72.0, 0.5)] + [knots(clip[n]) for n in clip.names]))
    write_csv(clip, tmp_path / "m.csv", times=times)
    back = read_csv(tmp_path / "m.csv")
    assert list(back.names) == list(clip.names)
    # the values the writer evaluated, bit for bit (settled_kernels: the writer and this on one evaluation path)
    np.testing.assert_array_equal(back.sample(times), clip.sample(times))


BLENDER_UNWRITABLE = {
    "quintic_bspline": "Blender cannot hold a BSplineCurve",
    "steps": "Blender cannot hold step_next interpolation",
    "tiny_spacing": "Blender cannot hold keys .* merges keys closer than",
    "huge_times": "Blender cannot hold .*one extrapolation for both sides",
    "dual_valued_jump": "Blender cannot hold a dual-valued key",
}


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_blender_fcurve_data_evaluates_as_the_exhibit_or_says_why_not(name: str) -> None:
    """The F-curve data the Blender bridge writes, read back with Blender's rules (contain, its
    handle types, one extrapolation), is the exhibit; or the bridge refuses it, naming why."""
    from motioncurves.blender import channel_to_fcurve, fcurve_to_channel

    c = museum.get(name)
    if name in BLENDER_UNWRITABLE:
        with pytest.raises(mc.FormatError, match=BLENDER_UNWRITABLE[name]):
            channel_to_fcurve(c, name)
        return
    data, notes = channel_to_fcurve(c, name)
    back = mc.Clip.from_dict({"motioncurves": 1, "channels": {"c": fcurve_to_channel(data)}})["c"]
    t = _times(c, seed=2)
    if any("repetition boundary" in n for n in notes):
        lo, hi = float(knots(c)[0]), float(knots(c)[-1])
        q = (t - lo) / (hi - lo)
        t = t[~np.isclose(q, np.round(q), rtol=0, atol=1e-9)]
    ref = np.asarray(c(t))
    assert float(np.max(np.abs(np.asarray(back(t)) - ref))) <= 1e-12 * max(1.0, float(np.ptp(ref)))


def test_the_museum_plots_and_reports(tmp_path: Path) -> None:
    from motioncurves.plot import plot_clip
    from motioncurves.report import motion_report

    clip = museum.clip()
    fig = plot_clip(clip, tmp_path / "museum.png", derivatives=(1,), max_channels=len(clip.names))
    assert (tmp_path / "museum.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(fig.axes) >= 2
    # (the whole clip spans 10^7 frames: huge_times); the overshoot exhibit's handles are given,
    # not automatic, so only overshoot="all" reports them
    report = motion_report(clip, frames=(-48, 96), overshoot="all")
    flagged = {(f.kind, f.channel) for f in report.flags}
    assert ("overshoot", "museum.overshoot") in flagged
    assert ("discontinuity", "museum.steps") in flagged and ("discontinuity", "museum.cusp") in flagged
    assert ("hold", "museum.steps") in flagged  # its held values, inside its keys
    # before a channel's first key and after its last one, holding still is not a finding
    assert not [f for f in report.flags if f.kind == "hold" and f.channel != "museum.steps"]


def test_the_report_samples_long_clips_a_block_of_channels_at_a_time(monkeypatch: pytest.MonkeyPatch) -> None:
    """Values and three derivatives at every frame are held for a block of channels at a time (a
    channel keyed near frame 10^7 would otherwise need 32 bytes per frame per channel); the report
    is the same either way."""
    from motioncurves import report as rp

    clip = mc.Clip({n: c for n, c in museum.clip().channels.items() if not n.endswith("huge_times")}, fps=24)
    whole = rp.motion_report(clip)
    calls: list[int] = []
    original = rp._derivative_rows

    def counted(clip: Any, names: Any, *a: Any) -> Any:
        calls.append(len(names))
        return original(clip, names, *a)

    monkeypatch.setattr(rp, "_derivative_rows", counted)
    monkeypatch.setattr(rp, "BLOCK_SAMPLES", 3 * whole.n_frames)
    blocked = rp.motion_report(clip)
    assert calls and max(calls) == 3 and sum(calls) == len(clip.names)
    # the same flags; a peak at a near-vertical handle's key agrees to its conditioning (the
    # kernels and the numpy path, which a smaller call may take, solve y(x) there to ~1e-15 in u)
    def where(r: Any) -> list[tuple[str, str, tuple[int, int]]]:
        return [(f.kind, f.channel, f.frames) for f in r.flags]

    assert where(blocked) == where(whole)
    np.testing.assert_allclose([f.peak for f in blocked.flags], [f.peak for f in whole.flags], rtol=1e-8)
    assert [c.name for c in blocked.channels] == [c.name for c in whole.channels]


def test_the_museum_command_lists_saves_and_plots(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from motioncurves.cli import main

    assert main(["museum"]) == 0
    listing = capsys.readouterr().out
    assert all(listing.count(f"{name} ") >= 1 for name in museum.exhibits())
    assert main(["museum", "--save", str(tmp_path / "m.json"), "--plot", str(tmp_path / "m.png")]) == 0
    assert list(mc.load(tmp_path / "m.json").names) == [f"museum.{n}" for n in museum.exhibits()]
    assert (tmp_path / "m.png").read_bytes()[:4] == b"\x89PNG"


def test_the_docs_describe_every_exhibit() -> None:
    text = (Path(__file__).parents[1] / "docs" / "museum.md").read_text()
    for name in museum.exhibits():
        assert f"| `{name}` |" in text, f"docs/museum.md does not describe {name} (regenerate its table)"


@pytest.mark.parametrize("argv, message", [
    (["museum", "--fps", "-1", "--save", "OUT/m.json"], "--fps must be a positive number"),
    (["museum", "--save", "OUT/missing/m.json"], "cannot write"),
    (["museum", "--plot", "OUT/m.txt"], ".png, .svg or .pdf"),
])
def test_museum_command_mistakes_are_one_line_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                    argv: list[str], message: str) -> None:
    from motioncurves.cli import main

    usage = message.startswith("--")  # an option's value: a usage error, exit 2 with the usage line
    if usage:
        with pytest.raises(SystemExit) as stop:
            main([a.replace("OUT", str(tmp_path)) for a in argv])
        code = stop.value.code
    else:
        code = main([a.replace("OUT", str(tmp_path)) for a in argv])
    err = capsys.readouterr().err
    assert code == (2 if usage else 1) and message in err and "Traceback" not in err
    assert err.count("\n") == (2 if usage else 1)  # the usage line, then the one-line error
    assert not list(tmp_path.iterdir())  # nothing written

"""FBX import through the ufbx binding: ufbx's own expected samples (tests/data/fbx, from ufbx's test
suite) at ufbx's tolerances, ufbx's evaluation itself, layers, and errors."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc

ufbx = pytest.importorskip("ufbx")
if not hasattr(ufbx, "ExtrapolationMode"):  # pragma: no cover
    pytest.skip("the installed 'ufbx' is not the ufbx binding (pip install ufbx==0.0.5)", allow_module_level=True)

from motioncurves.io.fbx import read_fbx  # noqa: E402

DATA = Path(__file__).parent / "data" / "fbx"
EXPECTED = json.loads((DATA / "ufbx_expected_curve_samples.json").read_text())["cases"]
CHANNEL = "pCube1.Lcl Translation.x"


def _tolerances(case: dict, n: int) -> np.ndarray:
    tol = np.full(n, 1e-3)
    text = case["ufbx_tolerance"]
    if "for all samples" in text:
        tol[:] = 1e-2
    elif "index 37 only" in text:
        tol[37] = 1e-2
    return tol


@pytest.mark.parametrize("case", [c for c in EXPECTED if c.get("expected_values")], ids=lambda c: c["test"])
def test_curve_samples_match_ufbx_expected(case: dict) -> None:
    clips = read_fbx(DATA / case["file"])
    clip = next(iter(clips.values()))
    assert clip.time_unit == "second"
    ref = np.asarray(case["expected_values"])
    t = np.arange(len(ref)) / 24 + (1e-6 if "+ 1e-6" in case["sample_times_seconds"] else 0.0)
    err = np.abs(np.asarray(clip[CHANNEL](t)) - ref)
    tol = _tolerances(case, len(ref))
    assert np.all(err <= tol), f"worst {err.max():.2e} at sample {int(err.argmax())}"


@pytest.mark.parametrize("case", [c for c in EXPECTED if c.get("expected_frame_value")], ids=lambda c: c["test"])
def test_extrapolation_matches_ufbx_expected(case: dict) -> None:
    clip = next(iter(read_fbx(DATA / case["file"]).values()))
    fv = np.asarray(case["expected_frame_value"], float)
    got = np.asarray(clip[CHANNEL](fv[:, 0] / 24))
    tol = np.minimum(1e-3, np.maximum(np.abs(fv[:, 1]), 1) * 1e-4)
    assert np.all(np.abs(got - fv[:, 1]) <= tol)


def test_exact_loop_boundaries_follow_ufbx() -> None:
    """ufbx (as Maya) gives an exact repetition boundary to the repetition farther from the keys:
    the channels are read with ``seam: "far"``, so the three samples ufbx asserts only in exact
    double evaluation, which sit on such boundaries, match too (the nearer repetition would not)."""
    case = next(c for c in EXPECTED if c["test"] == "maya_anim_extrapolation")
    clip = next(iter(read_fbx(DATA / case["file"]).values()))
    ch = clip[CHANNEL]
    assert ch.pre.seam == ch.post.seam == "far"
    near = ch.replace(pre=replace(ch.pre, seam="near"), post=replace(ch.post, seam="near"))
    for frame, value in case["expected_frame_value_only_with_exact_double_eval"]:
        t = frame / 24
        assert abs(float(ch(t)) - value) < 1e-6
        assert abs(float(near(t)) - value) > 1e-3


@pytest.mark.parametrize("path", sorted(DATA.glob("*.fbx")), ids=lambda p: p.stem)
def test_matches_ufbx_own_evaluation(path: Path) -> None:
    scene = ufbx.load_file(str(path))
    clip = next(iter(read_fbx(path).values()))
    curve = scene.anim_curves[0]
    name = next(n for n in clip.names if "Lcl Translation.x" in n)
    kf = curve.keyframes
    t0, t1 = kf[0].time, kf[len(kf) - 1].time
    span = max(t1 - t0, 1e-3)
    times = np.linspace(t0 - 2.3 * span, t1 + 2.3 * span, 400) + 1e-7
    ref = np.array([curve.evaluate(float(t), 0.0) for t in times])
    err = np.abs(np.asarray(clip[name](times)) - ref)
    assert err.max() <= 1e-4 * max(1.0, float(np.ptp(ref)))


def test_layers_stacks_and_names() -> None:
    path = DATA / "motionbuilder_tangent_tcb_7700_ascii.fbx"
    clips = read_fbx(path)
    assert list(clips) == ["Take 001"]
    clip = clips["Take 001"]
    assert CHANNEL in clip.names and clip.meta["fbx"]["layer"] == "Take 001:BaseAnimation"
    other = read_fbx(path, layer="AnimLayer1")["Take 001"]
    assert other.meta["fbx"]["layer"] == "Take 001:AnimLayer1"
    assert read_fbx(path, layer=1)["Take 001"].meta["fbx"]["layer"] == "Take 001:AnimLayer1"
    with pytest.raises(mc.FormatError, match="no layer"):
        read_fbx(path, layer="nope")


def test_read_any_picks_fbx() -> None:
    clip = mc.io.read_any(DATA / "maya_tangent_spline_7700_ascii.fbx")
    assert CHANNEL in clip.names


def test_malformed_files_name_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.fbx"
    bad.write_text("; FBX 7.7.0 project file\nObjects: {\n  AnimationCurve: 1, \"x\" {\n")
    with pytest.raises(mc.FormatError) as e:
        read_fbx(bad)
    assert str(bad) in str(e.value)
    with pytest.raises(mc.FormatError, match="no such file"):
        read_fbx(tmp_path / "missing.fbx")


def test_the_ufbx_child_runs_without_site_and_falls_back_with_it(monkeypatch: pytest.MonkeyPatch) -> None:
    """read_fbx's child imports ufbx from the folder this process found it in, without the site
    module (no .pth files at its start-up); where it cannot import it from there, it runs again with
    site, and the clips are the same."""
    import subprocess

    from motioncurves.io import _ufbx_extract, fbx

    pytest.importorskip("ufbx")
    path = max(DATA.glob("*.fbx"), key=lambda p: p.stat().st_size)
    runs: list[list[str]] = []
    real = subprocess.run

    def spy(cmd: list[str], **kw: object) -> subprocess.CompletedProcess[str]:
        runs.append(list(cmd))
        return real(cmd, **kw)  # type: ignore[call-overload,no-any-return]

    monkeypatch.setattr(fbx.subprocess, "run", spy)
    want = fbx.read_fbx(path)
    assert len(runs) == 1 and runs[0][1] == "-S"
    monkeypatch.setattr(fbx, "_ufbx_folder", lambda ufbx: "/nonexistent")
    runs.clear()
    got = fbx.read_fbx(path)
    assert [r[1] for r in runs] == ["-S", "-P"]
    assert real([runs[0][0], *runs[0][1:]], capture_output=True).returncode == _ufbx_extract.NO_UFBX
    assert list(got) == list(want)
    for name in want:
        assert got[name].channels == want[name].channels

"""USD naming: any channel name is written to a valid prim path and attribute, each renaming is
reported, and the reported error compares the source channel with the one written for it."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import EXTERNAL

import motioncurves as mc
from motioncurves.io import read_any
from motioncurves.io.readback import in_frames
from motioncurves.io.usd import read_usd, usd_name, write_usd
from motioncurves.measure import deviation

pytest.importorskip("pxr")

EXT = EXTERNAL if EXTERNAL.exists() else Path(os.environ.get("MOTIONCURVES_EXTERNAL", str(EXTERNAL)))
# glTF's rotation channels are quaternions, which the USD writer does not take yet: their scalar
# channels are written through the library (GLTF_SOURCES), the others through the CLI
GLTF_SOURCES = ["gltf/CesiumMan/glTF-Embedded/CesiumMan.gltf",
                "gltf/InterpolationTest/glTF-Binary/InterpolationTest.glb"]
SOURCES = ["lottie/lottie-docs_bouncy_ball.json", "fbx_ascii_ufbx/maya_interpolation_modes_7500_ascii.fbx",
           "maya_ma/studiolibrary_anim.ma"]


@pytest.mark.parametrize(("name", "expected"), [
    ("/World/Cube.xformOp:translateX", ("/World/Cube", "xformOp:translateX")),
    ("node2.translation.x", ("/node2", "translation:x")),
    ("pCube1.Lcl Translation.x", ("/pCube1", "Lcl_Translation:x")),
    ("CURVE1", ("/CURVE1", "value")),
    ("a b/2c.d.0", ("/a_b/_2c", "d:_0")),
])
def test_usd_name(name: str, expected: tuple[str, str]) -> None:
    assert usd_name(name) == expected


def test_collisions_are_suffixed_and_reported(tmp_path: Path) -> None:
    rng = np.random.default_rng(15)
    names = ["p.a b", "p.a_b", "p.a.b", "/World/Cube.tx"]
    clip = mc.Clip({n: mc.Curve([mc.Key(0, float(rng.normal())), mc.Key(10, float(rng.normal()), interp="linear")])
                    for n in names})
    out = tmp_path / "c.usda"
    report = write_usd(clip, out)
    back = read_usd(out)
    written = {"p.a b": "/p.a_b", "p.a_b": "/p.a_b_2", "p.a.b": "/p.a:b", "/World/Cube.tx": "/World/Cube.tx"}
    assert sorted(back.channels) == sorted(written.values())
    for src, dst in written.items():
        assert report[src].get("name_in_file", src) == dst
        assert deviation(clip[src], back[dst]).value <= report[src]["max_error"] + 1e-15


@pytest.mark.parametrize("rel", SOURCES)
def test_external_converts_to_usd(rel: str, tmp_path: Path) -> None:
    src = EXT / rel
    if not src.exists():
        pytest.skip(f"external file {src} is missing")
    out = tmp_path / "out.usda"
    r = subprocess.run([sys.executable, "-m", "motioncurves", "convert", str(src), str(out), "--report"],
                       capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(Path(mc.__file__).parents[1])})
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    channels = report.get("channels", report)
    clip = read_any(src)
    back = read_usd(out)
    scale = 1.0 if clip.time_unit == "frame" else clip.fps
    for name, ch in clip.channels.items():
        entry = channels[name]
        prim, attr = usd_name(name)
        dst = f"{prim}.{attr}"
        if dst != name:
            assert entry["name_in_file"] == dst
            assert any(n.startswith(f"read back as {dst!r}") for n in entry["notes"]), entry["notes"]
        own = deviation(in_frames(ch, scale), back[dst]).value
        assert own <= entry["max_error"] * (1 + 1e-9) + 1e-15, (name, own, entry["max_error"])


@pytest.mark.parametrize("rel", GLTF_SOURCES)
def test_gltf_scalar_channels_to_usd(rel: str, tmp_path: Path) -> None:
    src = EXT / rel
    if not src.exists():
        pytest.skip(f"external file {src} is missing")
    clip = read_any(src)
    scalar = mc.Clip({n: c for n, c in clip.channels.items() if isinstance(c, mc.Curve)}, fps=clip.fps,
                     time_unit=clip.time_unit)
    assert scalar.channels
    out = tmp_path / "out.usda"
    report = write_usd(scalar, out)
    back = read_usd(out)
    scale = 1.0 if clip.time_unit == "frame" else clip.fps
    for name, ch in scalar.channels.items():
        prim, attr = usd_name(name)
        assert report[name].get("name_in_file", name) == f"{prim}.{attr}"
        own = deviation(in_frames(ch, scale), back[f"{prim}.{attr}"]).value
        assert own <= report[name]["max_error"] * (1 + 1e-9) + 1e-15, (name, own)

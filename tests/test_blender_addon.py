"""The Blender extension: the zip, the core on numpy alone, the mapping, and what real Blender does.

What Blender does is recorded by tests/reference/blender_addon_in_bpy.py running the built
extension inside ``bpy==4.5.15`` (installed and enabled from the zip, in a Python with Blender's
numpy and neither scipy nor numba). The record is checked here against ``motioncurves sample``:
the committed one (tests/data/blender/addon_in_bpy.json, made by that script) always, and a live
one where ``MOTIONCURVES_BPY_PYTHON`` names a Python with bpy (``.ci/run`` sets it up).
"""

from __future__ import annotations

import base64
import hashlib
import io
import json
import os
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import blender as bridge
from motioncurves import io as mcio
from motioncurves.blender_addon import mapping
from motioncurves.measure import angle_deviation, dense_times, deviation
from motioncurves.quaternion import rotation_angle

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = Path(mc.__file__).parent / "examples"
DATA = Path(__file__).parent / "data"
RECORD = DATA / "blender" / "addon_in_bpy.json"
SCRIPT = Path(__file__).parent / "reference" / "blender_addon_in_bpy.py"
#: the files the record imports: every bundled example, a USD file of Ts splines, a Maya file, Lottie
FILES = [*(EXAMPLES / n for n in sorted(os.listdir(EXAMPLES)) if n.endswith(".json")),
         DATA / "blender" / "usd_splines.usda", DATA / "maya" / "studiolibrary_anim.ma",
         DATA / "lottie" / "lottie-docs_bouncy_ball.json"]
BY_NAME = {p.name: p for p in FILES}
#: Blender evaluates in float32: agreement within this fraction of the channel's range
FLOAT32 = 1e-4


def _numpy_only_core() -> None:
    """Skip until the core's numpy-only banded solves (``motioncurves.tridiagonal``, another
    engineer's work) are on this branch: without them Blender's automatic handles need scipy."""
    import importlib.util

    if importlib.util.find_spec("motioncurves.tridiagonal") is None:
        pytest.skip("motioncurves.tridiagonal (the numpy-only banded solves) is not on this branch yet: "
                    "inside Blender the core would need scipy")


def _cli(*argv: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    return subprocess.run([sys.executable, "-m", "motioncurves", *argv], capture_output=True, text=True, env=env,
                          timeout=300)


# -------------------------------------------------------------------------------------------------
# the zip
# -------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("addon") / "motioncurves_blender.zip"
    p = _cli("blender-addon", "-o", str(out))
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith(str(out))
    return out


def test_the_extension_zip_holds_a_valid_manifest_and_its_wheels(built: Path) -> None:
    with zipfile.ZipFile(built) as z:
        names = set(z.namelist())
        manifest = tomllib.loads(z.read("blender_manifest.toml").decode())
        assert manifest["id"] == "motioncurves" and manifest["type"] == "add-on"
        assert manifest["schema_version"] == "1.0.0" and manifest["blender_version_min"] == "4.2.0"
        assert manifest["version"] == "0.2.0" and manifest["license"] == ["SPDX:MIT"]
        assert {"files", "network"} <= set(manifest["permissions"])
        wheels = [w.removeprefix("./") for w in manifest["wheels"]]
        assert names == {"blender_manifest.toml", "__init__.py", *wheels}
        assert any(w.startswith("wheels/motioncurves-0.2.0-py3-none-any") for w in wheels)
        for dep in ("starlette", "uvicorn", "websockets", "h11", "anyio"):
            assert any(w.startswith(f"wheels/{dep}-") for w in wheels), dep
        shim = z.read("__init__.py").decode()
        assert "from motioncurves.blender_addon import operators" in shim and "def unregister" in shim
        for w in wheels:
            with zipfile.ZipFile(io.BytesIO(z.read(w))) as wz:
                files = wz.namelist()
                record = next(n for n in files if n.endswith(".dist-info/RECORD"))
                assert not [n for n in files if n.endswith((".so", ".pyc"))], w
                for line in wz.read(record).decode().splitlines():
                    name, digest, size = line.rsplit(",", 2)
                    if name == record:
                        continue
                    data = wz.read(name)
                    want = "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
                    assert digest == want and int(size) == len(data), (w, name)
    with zipfile.ZipFile(built) as z:
        core = next(w for w in z.namelist() if w.startswith("wheels/motioncurves-"))
        with zipfile.ZipFile(io.BytesIO(z.read(core))) as wz:
            inside = set(wz.namelist())
    for needed in ("motioncurves/__init__.py", "motioncurves/blender_addon/operators.py",
                   "motioncurves/schema/motioncurves-1.schema.json", "motioncurves/editor/static/index.html",
                   "motioncurves/examples/bouncing_ball.json"):
        assert needed in inside, needed


def test_the_build_is_reproducible(built: Path, tmp_path: Path) -> None:
    again = tmp_path / "again.zip"
    assert _cli("blender-addon", "-o", str(again)).returncode == 0
    assert again.read_bytes() == built.read_bytes()


def test_the_verb_refuses_what_is_not_a_zip(tmp_path: Path) -> None:
    p = _cli("blender-addon", "-o", str(tmp_path / "addon.tar"))
    assert p.returncode == 1 and p.stderr.count("\n") == 1 and ".zip" in p.stderr
    p = _cli("blender-addon", "-o", str(tmp_path / "no" / "such" / "dir.zip"))
    assert p.returncode == 1 and p.stderr.count("\n") == 1 and "Traceback" not in p.stderr


# -------------------------------------------------------------------------------------------------
# the core on numpy alone (Blender's Python has neither scipy nor numba)
# -------------------------------------------------------------------------------------------------

_NUMPY_ONLY = r"""
import importlib.abc, json, sys
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name.split(".")[0] in ("scipy", "numba"):
            raise ImportError(f"No module named {name!r} (blocked: Blender's Python has no scipy or numba)")
sys.meta_path.insert(0, Block())
import numpy as np
from motioncurves import io
from motioncurves.blender_addon import mapping
out = {}
for path in sys.argv[1:]:
    clip = io.read_any(path)
    t = np.linspace(-30, 150, 2001)
    planned = mapping.plan_import(clip, "clip")
    out[path] = {"values": clip.sample(t).tolist(), "fcurves": sum(len(v) for v in planned.fcurves.values())}
print(json.dumps({"out": out, "loaded": sorted(m for m in sys.modules if m.split(".")[0] in ("scipy", "numba"))}))
"""


def test_load_sample_and_plan_run_without_scipy_or_numba() -> None:
    _numpy_only_core()
    files = [str(p) for p in FILES if p.suffix != ".usda"]
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "MOTIONCURVES_KERNELS": "1"}
    p = subprocess.run([sys.executable, "-c", _NUMPY_ONLY, *files], capture_output=True, text=True, env=env,
                       timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    res = json.loads(p.stdout)
    assert res["loaded"] == []
    t = np.linspace(-30, 150, 2001)
    for f in files:
        ref = mcio.read_any(f).sample(t)
        got = np.asarray(res["out"][f]["values"])
        assert np.allclose(got, ref, rtol=0, atol=1e-12 * max(1.0, float(np.nanmax(np.abs(ref))))), f
        assert res["out"][f]["fcurves"] == len(mcio.read_any(f).sample(t))


# -------------------------------------------------------------------------------------------------
# the mapping (pure)
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("name", "unit", "want"), [
    ("ball.tx", None, ("ball", "location", 0, 1.0)),
    ("ball.ty", "cm", ("ball", "location", 1, 0.01)),
    ("arm_l.rx", None, ("arm_l", "rotation_euler", 0, np.pi / 180)),
    ("arm_l.rotateZ", "radian", ("arm_l", "rotation_euler", 2, 1.0)),
    ("a.b.scale.y", None, ("a.b", "scale", 1, 1.0)),
    ("light.intensity", None, ("light", '["intensity"]', 0, 1.0)),
    ('cam."focus"', None, ("cam", '["\\"focus\\""]', 0, 1.0)),
    ("CURVE1", None, ("file", '["CURVE1"]', 0, 1.0)),
])
def test_channel_targets(name: str, unit: str | None, want: tuple[Any, ...]) -> None:
    ch = mc.Curve([mc.Key(0, 0), mc.Key(1, 1)], unit=unit)
    t = mapping.target_of(name, ch, "file")
    assert (t.object, t.data_path, t.index) == want[:3] and t.scale == pytest.approx(want[3], rel=1e-15)


def test_default_names_invert_the_plain_targets() -> None:
    assert mapping.default_name("ob", "location", 2) == ("ob.location.z", {})
    assert mapping.default_name("ob", "rotation_euler", 0) == ("ob.rotation_euler.x", {"unit": "radian"})
    assert mapping.default_name("ob", '["a \\"b\\""]', 0) == ('ob.a "b"', {})
    assert mapping.default_name("ob", "rotation_quaternion", 0) == ("ob.rotation_quaternion.w", {})
    assert mapping.default_name("ob", "data.lens", 3) == ("ob.data.lens.3", {})
    # the convention reads them back as the same property
    for path, index in (("location", 2), ("rotation_euler", 0), ("scale", 1)):
        name, settings = mapping.default_name("ob", path, index)
        t = mapping.target_of(name, mc.Curve([mc.Key(0, 0)], unit=settings.get("unit")), "x")
        assert (t.object, t.data_path, t.index, t.scale) == ("ob", path, index, 1.0)


def test_a_clash_of_cut_names_is_refused() -> None:
    long_a, long_b = "x" * 63 + "a", "x" * 63 + "b"
    clip = mc.Clip({f"{long_a}.tx": mc.Curve([mc.Key(0, 0)]), f"{long_b}.tx": mc.Curve([mc.Key(0, 1)])})
    with pytest.raises(mc.FormatError, match="same name in Blender"):
        mapping.plan_import(clip, "f")


def _mixed(pre: Any, post: Any, interp: str = "bezier") -> mc.Curve:
    return mc.Curve([mc.Key(0, 0, interp=interp, tangent="auto_clamped"), mc.Key(10, 4, tangent="auto_clamped"),
                     mc.Key(20, 1, interp=interp)], pre=pre, post=post)


@pytest.mark.parametrize("case", [
    ("constant", "linear", "bezier"), ("linear", "constant", "bezier"), ("constant", "linear", "linear"),
    (mc.Extrapolation("linear", slope=-0.5), "constant", "bezier"),
    (mc.Extrapolation("linear", slope=-0.5), mc.Extrapolation("linear", slope=2.0), "linear"),
    ("linear", "cycle", "bezier"), ("cycle_offset", mc.Extrapolation("linear", slope=0.25), "bezier"),
], ids=str)
def test_blender_one_extrapolation_flag_holds_mixed_sides_exactly(case: tuple[Any, Any, str]) -> None:
    """Blender has one extrapolation flag; the add-on writes differing sides exactly (measured)."""
    pre, post, interp = case
    c = _mixed(pre, post, interp)
    planned = mapping.plan_import(mc.Clip({"ob.tx": c}), "f")
    r = planned.reports["ob.tx"]
    assert not any("over the tolerance" in n for n in r["notes"]), r
    (target, data), = planned.fcurves["ob"]
    back = bridge.clip_from_fcurves({"c": data})["c"]
    t = dense_times(c, back)
    assert deviation(c, back, t).value <= 1e-9 * 4
    # and an export gives the original extrapolation back
    clip, _ = mapping.clip_from_objects({"ob": (planned.plans["ob"], [(target.data_path, target.index, data)])}, 24)
    got = clip["ob.tx"]
    assert (got.pre, got.post) == (c.pre, c.post)
    assert [(k.t, k.v) for k in got.keys] == [(k.t, k.v) for k in c.keys]
    assert deviation(c, got, dense_times(c, got)).value <= 1e-9 * 4


def test_what_the_import_cannot_hold_is_measured_and_reported() -> None:
    clip = mc.load(EXAMPLES / "blinking_light.json")
    planned = mapping.plan_import(clip, "f")
    r = planned.reports["light.intensity"]  # step_next keys
    assert any("step_next" in n for n in r["notes"]) and r["max_error"] > 0
    lines = [line for level, line in mapping.report_lines(planned.reports, planned.notes) if level == "WARNING"]
    assert lines and lines[0].startswith("light.intensity: not exact in Blender, max error 2.5")


# -------------------------------------------------------------------------------------------------
# what real Blender does (the committed record, and a live one where bpy installs)
# -------------------------------------------------------------------------------------------------


def _live_record(tmp: Path) -> dict[str, Any]:
    py = os.environ.get("MOTIONCURVES_BPY_PYTHON")
    _numpy_only_core()
    if not py or not Path(py).exists():
        pytest.skip("no Blender to run (set MOTIONCURVES_BPY_PYTHON to a Python with bpy==4.5.15; .ci/run does): "
                    "the committed record is checked instead")
    out = tmp / "motioncurves_blender.zip"
    assert _cli("blender-addon", "-o", str(out)).returncode == 0
    rec = tmp / "record.json"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["BLENDER_USER_RESOURCES"] = str(tmp / "blender-user")
    p = subprocess.run([py, str(SCRIPT), str(out), str(rec), *map(str, FILES)], capture_output=True, text=True,
                       env=env, timeout=600, cwd=tmp)
    assert p.returncode == 0, (p.stdout[-2000:], p.stderr[-4000:])
    return json.loads(rec.read_text())


@pytest.fixture(scope="module", params=["committed", "live"])
def record(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    if request.param == "committed":
        return json.loads(RECORD.read_text())
    return _live_record(tmp_path_factory.mktemp("bpy"))


def test_blender_installed_the_extension_on_numpy_alone(record: dict[str, Any]) -> None:
    assert record["blender"].startswith("4.5")
    assert not record["scipy"] and not record["numba"], "the Python Blender ran in has neither scipy nor numba"
    assert not record["scipy_imported"] and not record["numba_imported"]
    assert record["install"]["result"] == ["FINISHED"] and all(record["install"]["operators"])
    assert "/extensions/" in record["install"]["motioncurves"], "motioncurves came from the extension's wheel"
    assert set(record["files"]) == set(BY_NAME)


def _sampled(path: Path, frames: np.ndarray, clip: Any) -> dict[str, np.ndarray]:
    per = clip.fps if clip.time_unit == "second" else 1.0
    times = frames.astype(np.float32).astype(float) / per  # Blender evaluates at float32 frames
    p = _cli("sample", str(path), "--times=" + ",".join(repr(float(x)) for x in times))
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    return {n: np.asarray([np.nan if v is None else v for v in vals], float) for n, vals in doc["channels"].items()}


@pytest.mark.parametrize("name", sorted(BY_NAME))
def test_blender_evaluates_the_imported_fcurves_as_motioncurves_samples(record: dict[str, Any], name: str) -> None:
    rec = record["files"][name]
    path = BY_NAME[name]
    clip = mcio.read_any(path)
    assert rec["result"] == ["FINISHED"]
    assert rec["fps"] == pytest.approx(clip.fps, rel=1e-6), "the scene's fps follows the clip"
    objects = {o: e for o, e in rec["objects"].items() if e["fcurves"]}
    planned = mapping.plan_import(clip, path.stem)
    assert set(objects) == set(planned.fcurves), "one action per object of the clip"
    prefix = {"OBJECT": "OB", "LIGHT": "LA", "CAMERA": "CA"}
    for ob, e in objects.items():
        # one action per object (a light's or camera's data in a slot of it), created as what it animates
        assert e["action"] == ob and e["type"] == planned.object_types[ob]
        assert e["slots"] == {k: prefix[k] + ob for k in {t.id_type for t, _ in planned.fcurves[ob]}}
    fcs = [fc for e in objects.values() for fc in e["fcurves"]]
    assert sorted(fc["channel"] for fc in fcs) == sorted(t.channel for v in planned.fcurves.values() for t, _ in v)
    frames = np.unique(np.concatenate([fc["times"] for fc in fcs]))
    sampled = _sampled(path, frames, clip)
    for fc in fcs:
        t = np.asarray(fc["times"])
        ref = sampled[fc["channel"]][np.searchsorted(frames, t)]
        got = np.asarray(fc["values"]) / fc["scale"]
        span = max(float(np.ptp(ref)), 1e-3)
        report = rec["reports"][fc["channel"]]
        exact = not any("over the tolerance" in n for n in report["notes"])
        allowed = FLOAT32 * span + (0.0 if exact else report["max_error"])
        err = np.abs(got - ref)
        assert np.max(err) <= allowed, (fc["channel"], float(np.max(err)), float(t[np.argmax(err)]), report["notes"])
        if not exact:
            # the report is a measurement: Blender shows an error that large
            assert np.max(err) >= 0.5 * report["max_error"] - FLOAT32 * span, (fc["channel"], report)
            said = fc["channel"].rpartition(".")[0] if report.get("rotation_error") is not None else fc["channel"]
            assert any(f"{said}: not exact in Blender" in line for line in rec["report"]), \
                "the loss is reported in Blender's info area"
    # a quaternion: the rotation Blender applies is its four F-curves normalised; the report gives
    # that rotation's angle (not a component's raw difference), and Blender's own values bear it out
    for qname, q in clip.channels.items():
        if not isinstance(q, mc.QuaternionCurve):
            continue
        comp = {fc["channel"].rpartition(".")[2]: fc for fc in fcs if fc["channel"].rpartition(".")[0] == qname}
        t = np.asarray(comp["w"]["times"])
        assert all(np.array_equal(np.asarray(comp[c]["times"]), t) for c in "xyz"), qname
        b = np.stack([np.asarray(comp[c]["values"], float) for c in "xyzw"], axis=1)
        b /= np.linalg.norm(b, axis=1, keepdims=True)
        per = clip.fps if clip.time_unit == "second" else 1.0
        ang = np.degrees(rotation_angle(np.asarray(q.evaluate(t.astype(np.float32).astype(float) / per)).T, b))
        rep = rec["reports"][f"{qname}.w"]
        assert all(rec["reports"][f"{qname}.{c}"]["rotation_error"] == rep["rotation_error"] for c in "xyz")
        assert float(np.max(ang)) <= rep["rotation_error"] + 1e-3, (qname, float(np.max(ang)), rep)
        assert float(np.max(ang)) >= 0.5 * rep["rotation_error"], (qname, float(np.max(ang)), rep)


@pytest.mark.parametrize("name", sorted(BY_NAME))
def test_the_export_gives_the_clip_back(record: dict[str, Any], name: str) -> None:
    rec = record["files"][name]
    assert rec["export"]["result"] == ["FINISHED"]
    original = mcio.read_any(BY_NAME[name])
    back = mc.format.clip_from_dict(rec["export"]["document"])
    assert set(back.names) == set(original.names)
    assert back.time_unit == original.time_unit and back.fps == pytest.approx(original.fps, rel=1e-6)
    for ch in original.channels:
        a, b = original.channels[ch], back.channels[ch]
        assert type(a) is type(b), ch
        report = rec["reports"].get(ch) or rec["reports"].get(f"{ch}.w")
        components = [rec["reports"][f"{ch}.{c}"]["max_error"] for c in "xyzw"] if isinstance(a, mc.QuaternionCurve) \
            else [report["max_error"] if any("over the tolerance" in n for n in report["notes"]) else 0.0]
        if isinstance(a, mc.Curve) and any(k.interp == "step_next" for k in a.keys):
            # Blender holds step_next as two constant keys; the export gives the step_next keys back
            assert [k.interp for k in b.keys] == [k.interp for k in a.keys], ch
            components = [0.0]
        if isinstance(a, mc.QuaternionCurve):
            # baked at the frames (and keys): slerp keys there, as the import wrote them
            frames = [k.t for k in b.keys]
            q = np.asarray(a.evaluate(np.asarray(frames))).T
            expected = mc.QuaternionCurve([mc.QuaternionKey(t, tuple(r / np.linalg.norm(r)), "linear")
                                           for t, r in zip(frames, q, strict=True)])
            assert angle_deviation(expected, b, dense_times(expected, b)).value <= 1e-4, ch
            assert [k.t for k in b.keys] == [k.t for k in expected.keys]
            continue
        t = dense_times(a, b)
        va = np.asarray(a(t))
        span = max(float(np.ptp(va)), 1e-3)
        assert deviation(a, b, t).value <= FLOAT32 * span + components[0], ch
        if components[0] == 0.0 and not getattr(a, "inner_loop", None):
            assert [round(k.t, 4) for k in b.keys] == [round(k.t, 4) for k in a.keys], ch
            assert (b.pre.mode, b.post.mode) == (a.pre.mode, a.post.mode), ch


def test_the_editor_round_trip_in_blender(record: dict[str, Any]) -> None:
    e = record["editor"]
    assert e["edit"] == ["FINISHED"] and e["reload"] == ["FINISHED"]
    assert e["host"] == "127.0.0.1" and e["document_without_token"]["status"] == 403
    assert all(r["ok"] for r in e["replies"]), e["replies"]
    # the moved key: +2 frames, +0.25 in the saved file and in the F-curve after Reload
    saved_key = e["saved"]["channels"][e["channel"]]["keys"][1]
    (before, after) = (e["before"][0], e["after"][0])
    assert after[1][0] == pytest.approx(before[1][0] + 2.0, abs=1e-5)
    assert after[1][1] == pytest.approx(before[1][1] + 0.25, abs=1e-5)
    assert (saved_key["t"], saved_key["v"]) == pytest.approx((after[1][0], after[1][1]), abs=1e-5)
    assert [k for i, k in enumerate(after) if i != 1] == [k for i, k in enumerate(before) if i != 1]


def test_what_needs_scipy_says_so_in_one_line_without_it() -> None:
    _numpy_only_core()
    code = _NUMPY_ONLY.split("import numpy as np")[0] + r"""
import motioncurves as mc
from motioncurves import fit
from motioncurves.errors import MissingExtra
clip = mc.load(sys.argv[1])
for name, call in (("fit", lambda: fit.fit(clip, 0.01)),
                   ("to_ppoly", lambda: clip["ball.tx"].piecewise.to_ppoly())):
    try:
        call()
        print(name, "ran")
    except MissingExtra as e:
        print(name, str(e))
"""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    p = subprocess.run([sys.executable, "-c", code, str(EXAMPLES / "bouncing_ball.json")], capture_output=True,
                       text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    lines = p.stdout.splitlines()
    assert lines == ["fit fitting needs scipy, which is not installed: pip install scipy (Blender's Python has no "
                     "scipy: run it outside Blender)",
                     "to_ppoly conversion to scipy's PPoly needs scipy, which is not installed: pip install scipy "
                     "(Blender's Python has no scipy: run it outside Blender)"]


def test_animation_made_in_blender_exports_as_blender_evaluates_it(record: dict[str, Any], tmp_path: Path) -> None:
    """keyframe_insert'ed F-curves (vector and free handles, a linear key, a bounce easing,
    linear extrapolation, a Cycles modifier, continuous acceleration, a constant custom
    property) at 30 fps: the exported file sampled by ``motioncurves sample`` is what Blender
    evaluated, and importing that file gives the same F-curves."""
    n = record["native"]
    assert n["export"] == ["FINISHED"] and n["import"] == ["FINISHED"] and n["fps"] == 30.0
    doc = n["document"]
    assert doc["fps"] == 30 and doc["time_unit"] == "frame"
    names = {'location[0]': "Crate.location.x", 'location[1]': "Crate.location.y", 'location[2]': "Crate.location.z",
             'rotation_euler[2]': "Crate.rotation_euler.z", '["glow"][0]': "Crate.glow"}
    assert sorted(doc["channels"]) == sorted(names.values())
    assert doc["channels"]["Crate.rotation_euler.z"]["unit"] == "radian"
    # Blender's XYZ mode (X acts first) is the composition order ZYX
    assert doc["channels"]["Crate.rotation_euler.z"]["rotation_order"] == "ZYX"
    assert doc["channels"]["Crate.rotation_euler.z"]["post"] == "cycle_offset"
    assert doc["channels"]["Crate.location.x"]["pre"] == doc["channels"]["Crate.location.x"]["post"] == "linear"
    path = tmp_path / "native.json"
    path.write_text(json.dumps(doc))
    frames = np.asarray(n["frames"])
    sampled = _sampled(path, frames, mc.load(path))
    for key, name in names.items():
        blender_values = np.asarray(n["before"][key])
        span = max(float(np.ptp(blender_values)), 1e-3)
        assert np.max(np.abs(sampled[name] - blender_values)) <= FLOAT32 * span, name
        assert np.max(np.abs(np.asarray(n["after"][key]) - blender_values)) <= 1e-6 * span, name

"""glTF 2.0 import and export against the Khronos sample models and the specification's formulas.

The reference in this file is independent of motioncurves and of pygltflib: it reads the JSON,
the buffers (external .bin, data URI, GLB chunk) and the accessors itself with struct, and
evaluates STEP / LINEAR (slerp for rotations) / CUBICSPLINE exactly as the glTF 2.0 specification
writes them, one sample at a time.
"""

from __future__ import annotations

import base64
import json
import math
import os
import shutil
import struct
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.curve import Curve
from motioncurves.errors import FormatError
from motioncurves.io.gltf import read_gltf, write_gltf
from motioncurves.keys import Key
from motioncurves.quaternion import QuaternionCurve, QuaternionKey

DATA = Path(__file__).parent / "data" / "gltf"
MODELS = {
    "InterpolationTest.gltf": DATA / "InterpolationTest" / "glTF" / "InterpolationTest.gltf",
    "InterpolationTest.glb": DATA / "InterpolationTest" / "glTF-Binary" / "InterpolationTest.glb",
    "AnimatedCube": DATA / "AnimatedCube" / "glTF" / "AnimatedCube.gltf",
    "AnimatedTriangle": DATA / "AnimatedTriangle" / "glTF-Embedded" / "AnimatedTriangle.gltf",
    "BoxAnimated": DATA / "BoxAnimated" / "glTF-Embedded" / "BoxAnimated.gltf",
    "SimpleMorph": DATA / "SimpleMorph" / "glTF-Embedded" / "SimpleMorph.gltf",
    "CesiumMan": DATA / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf",
}
#: models the Khronos validator passes with no error (CesiumMan's old mesh has 210 of its own)
CLEAN_MODELS = (
    "InterpolationTest.gltf",
    "InterpolationTest.glb",
    "AnimatedTriangle",
    "BoxAnimated",
    "SimpleMorph",
)

# =================================================================================================
# the independent reference: raw JSON, buffers, accessors, the specification's interpolation
# =================================================================================================

_FMT = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
_NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def raw_load(path: Path) -> tuple[dict[str, Any], list[bytes]]:
    data = path.read_bytes()
    glb_bin = None
    if data[:4] == b"glTF":
        length = struct.unpack_from("<I", data, 8)[0]
        pos, doc = 12, None
        while pos < length:
            clen, ctype = struct.unpack_from("<II", data, pos)
            chunk = data[pos + 8 : pos + 8 + clen]
            if ctype == 0x4E4F534A:
                doc = json.loads(chunk.decode("utf-8"))
            elif ctype == 0x004E4942:
                glb_bin = chunk
            pos += 8 + clen
    else:
        doc = json.loads(data.decode("utf-8"))
    assert doc is not None
    bufs = []
    for b in doc.get("buffers", []):
        uri = b.get("uri")
        if uri is None:
            assert glb_bin is not None
            bufs.append(glb_bin)
        elif uri.startswith("data:"):
            bufs.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            bufs.append((path.parent / uri).read_bytes())
    return doc, bufs


def raw_accessor(doc: dict[str, Any], bufs: list[bytes], i: int) -> np.ndarray:
    a = doc["accessors"][i]
    n = _NCOMP[a["type"]]
    fmt = "<" + _FMT[a["componentType"]] * n
    size = struct.calcsize(fmt)
    rows: list[tuple[float, ...]] = []
    if "bufferView" in a:
        v = doc["bufferViews"][a["bufferView"]]
        buf = bufs[v["buffer"]]
        stride = v.get("byteStride", size)
        base = v.get("byteOffset", 0) + a.get("byteOffset", 0)
        rows = [struct.unpack_from(fmt, buf, base + k * stride) for k in range(a["count"])]
    else:
        rows = [(0.0,) * n] * a["count"]
    out = np.array(rows, dtype=float)
    if a.get("normalized"):
        ct = a["componentType"]
        out = {
            5120: lambda c: np.maximum(c / 127.0, -1.0),
            5121: lambda c: c / 255.0,
            5122: lambda c: np.maximum(c / 32767.0, -1.0),
            5123: lambda c: c / 65535.0,
        }[ct](out)
    return out


def spec_slerp(a: np.ndarray, b: np.ndarray, s: float) -> np.ndarray:
    d = float(np.dot(a, b))
    if d < 0:  # shortest path
        b, d = -b, -d
    if d > 0.9995:
        r = (1 - s) * a + s * b
        return r / np.linalg.norm(r)
    th = math.acos(d)
    return (math.sin((1 - s) * th) * a + math.sin(s * th) * b) / math.sin(th)


def spec_sample(times: np.ndarray, out: np.ndarray, interp: str, path: str, t: float) -> np.ndarray:
    """The value of a sampler at time t, as the glTF 2.0 specification defines it."""
    n = len(times)
    if interp == "CUBICSPLINE":
        trip = out.reshape(n, 3, -1)
        a, v, b = trip[:, 0], trip[:, 1], trip[:, 2]
    else:
        v = out.reshape(n, -1)
    if t <= times[0]:
        return v[0]
    if t >= times[-1]:
        return v[-1]
    k = int(np.searchsorted(times, t, side="right")) - 1
    if interp == "STEP":
        return v[k]
    h = times[k + 1] - times[k]
    s = (t - times[k]) / h
    if interp == "LINEAR":
        if path == "rotation":
            return spec_slerp(v[k], v[k + 1], s)
        return (1 - s) * v[k] + s * v[k + 1]
    s2, s3 = s * s, s * s * s
    p = (
        (2 * s3 - 3 * s2 + 1) * v[k]
        + (s3 - 2 * s2 + s) * h * b[k]
        + (-2 * s3 + 3 * s2) * v[k + 1]
        + (s3 - s2) * h * a[k + 1]
    )
    return p / np.linalg.norm(p) if path == "rotation" else p


def spec_channels(path: Path) -> list[dict[str, Any]]:
    """Every channel of every animation with its raw sampler data, straight from the file."""
    doc, bufs = raw_load(path)
    out = []
    for ai, anim in enumerate(doc.get("animations", [])):
        for ch in anim["channels"]:
            s = anim["samplers"][ch["sampler"]]
            node = ch["target"]["node"]
            out.append(
                {
                    "animation": anim.get("name") or f"animation{ai}",
                    "node": node,
                    "label": doc["nodes"][node].get("name") or f"node{node}",
                    "path": ch["target"]["path"],
                    "interp": s.get("interpolation", "LINEAR"),
                    "times": raw_accessor(doc, bufs, s["input"])[:, 0],
                    "out": raw_accessor(doc, bufs, s["output"]),
                }
            )
    return out


def clip_names_for(c: dict[str, Any]) -> list[str]:
    width = c["out"].size // len(c["times"]) // (3 if c["interp"] == "CUBICSPLINE" else 1)
    if c["path"] == "rotation":
        return [f"{c['label']}.rotation.{x}" for x in "xyzw"]
    comps = "xyz" if c["path"] != "weights" else [str(j) for j in range(width)]
    return [f"{c['label']}.{c['path']}.{x}" for x in comps]


# =================================================================================================
# import: counts and structure from the README tables
# =================================================================================================

INTERPOLATION_TEST = [
    ("Step Scale", "STEP", "Cube", "scale"),
    ("Linear Scale", "LINEAR", "Cube.001", "scale"),
    ("CubicSpline Scale", "CUBICSPLINE", "Cube.002", "scale"),
    ("Step Rotation", "STEP", "Cube.003", "rotation"),
    ("CubicSpline Rotation", "CUBICSPLINE", "Cube.004", "rotation"),
    ("Linear Rotation", "LINEAR", "Cube.005", "rotation"),
    ("Step Translation", "STEP", "Cube.006", "translation"),
    ("CubicSpline Translation", "CUBICSPLINE", "Cube.008", "translation"),
    ("Linear Translation", "LINEAR", "Cube.009", "translation"),
]
KEY_INTERP = {"STEP": "constant", "LINEAR": "linear", "CUBICSPLINE": "bezier"}
QUAT_INTERP = {"STEP": "constant", "LINEAR": "linear", "CUBICSPLINE": "cubic"}


@pytest.mark.parametrize("model", ["InterpolationTest.gltf", "InterpolationTest.glb"])
def test_interpolation_test_structure(model: str) -> None:
    clips = read_gltf(MODELS[model])
    assert list(clips) == [a for a, *_ in INTERPOLATION_TEST]
    for name, interp, node, path in INTERPOLATION_TEST:
        clip = clips[name]
        assert clip.time_unit == "second"
        if path == "rotation":
            assert list(clip.channels) == [f"{node}.rotation"]
            ch = clip.channels[f"{node}.rotation"]
            assert isinstance(ch, QuaternionCurve)
            assert [k.interp for k in ch.keys] == [QUAT_INTERP[interp]] * 5
            assert list(clip.names) == [f"{node}.rotation.{c}" for c in "xyzw"]
        else:
            assert list(clip.channels) == [f"{node}.{path}.{c}" for c in "xyz"]
            for ch in clip.channels.values():
                assert isinstance(ch, Curve) and len(ch.keys) == 5
                assert {k.interp for k in ch.keys} == {KEY_INTERP[interp]}
                assert ch.pre.mode == ch.post.mode == "constant"
                assert ch.weighted is (interp != "CUBICSPLINE")
    # scale samplers start at 1/24 s: the times are the float32 sampler times, unchanged
    t0 = clips["Step Scale"].channels["Cube.scale.x"].keys[0].t
    assert t0 == float(np.float32(1 / 24)) and clips["Step Scale"].time_range[1] == float(np.float32(5 / 3))


def test_other_models_structure() -> None:
    cube = read_gltf(MODELS["AnimatedCube"])
    assert len(cube) == 1
    (clip,) = cube.values()
    (rot,) = clip.channels.values()
    assert isinstance(rot, QuaternionCurve) and len(rot.keys) == 3 and rot.keys[-1].t == 2.0

    tri = read_gltf(MODELS["AnimatedTriangle"])
    assert list(tri) == ["animation0"]  # unnamed animation
    assert list(tri["animation0"].channels) == ["node0.rotation"]  # unnamed node
    assert len(tri["animation0"].channels["node0.rotation"].keys) == 5

    morph = read_gltf(MODELS["SimpleMorph"])["animation0"]
    assert list(morph.channels) == ["node0.weights.0", "node0.weights.1"]
    assert all(len(c.keys) == 5 for c in morph.channels.values())
    assert morph.time_range == (0.0, 4.0)

    box = read_gltf(MODELS["BoxAnimated"])["animation0"]
    assert list(box.channels) == [
        "node2.rotation",
        "node0.translation.x",
        "node0.translation.y",
        "node0.translation.z",
    ]
    assert [k.t for k in box.channels["node2.rotation"].keys] == [1.25, 2.5]
    assert len(box.channels["node0.translation.y"].keys) == 4
    assert box.channels["node0.translation.y"].keys[-1].t == pytest.approx(3.708333, abs=1e-5)

    man = read_gltf(MODELS["CesiumMan"])
    (clip,) = man.values()
    rots = [n for n, c in clip.channels.items() if isinstance(c, QuaternionCurve)]
    assert len(rots) == 19 and len(clip.channels) == 19 * 7  # 19 joints x (T xyz, R, S xyz)
    assert {len(c.keys) for c in clip.channels.values()} == {49}
    assert clip.time_range == (0.0, 2.0)
    assert len(spec_channels(MODELS["CesiumMan"])) == 57


# =================================================================================================
# import: every channel against the specification's formulas
# =================================================================================================

MAX_SPEC_ERROR: dict[str, float] = {}


@pytest.mark.parametrize("model", list(MODELS))
def test_every_channel_matches_the_specification(model: str) -> None:
    path = MODELS[model]
    clips = read_gltf(path)
    worst = 0.0
    for c in spec_channels(path):
        clip = clips[c["animation"]]
        t = c["times"]
        probe = np.concatenate(
            [
                np.linspace(t[0] - 0.2, t[-1] + 0.2, 61),
                t,
                0.5 * (t[1:] + t[:-1]) if len(t) > 1 else t,
                t[:-1] + 0.25 * np.diff(t),
            ]
        )
        names = clip_names_for(c)
        got = np.array([np.asarray(clip[n](probe)) for n in names]).T
        want = np.array([spec_sample(t, c["out"], c["interp"], c["path"], float(x)) for x in probe])
        assert got.shape == want.shape
        err = float(np.max(np.abs(got - want)))
        worst = max(worst, err)
        assert err <= 1e-6, f"{model} {c['animation']} {c['label']}.{c['path']}: {err:.3g}"
        if c["path"] == "rotation":  # unit length, as far as the file's own keys are
            key_norms = np.linalg.norm(
                c["out"].reshape(len(t), -1, 4)[:, -2 if c["interp"] == "CUBICSPLINE" else 0], axis=1
            )
            slack = float(np.max(np.abs(key_norms - 1)))
            np.testing.assert_allclose(np.linalg.norm(got, axis=1), 1.0, rtol=0, atol=slack + 1e-6)
    MAX_SPEC_ERROR[model] = worst
    print(f"{model}: max |motioncurves - spec| = {worst:.3g}")


def test_spec_reference_catches_wrong_interpolation() -> None:
    """The comparison can fail: the cubic channels read as linear differ from the formulas."""
    for c in spec_channels(MODELS["InterpolationTest.gltf"]):
        if c["interp"] != "CUBICSPLINE":
            continue
        t = c["times"]
        probe = t[:-1] + 0.3 * np.diff(t)
        values = c["out"].reshape(len(t), 3, -1)[:, 1]
        cubic = np.array([spec_sample(t, c["out"], "CUBICSPLINE", c["path"], x) for x in probe])
        linear = np.array([spec_sample(t, values, "LINEAR", c["path"], x) for x in probe])
        assert np.max(np.abs(cubic - linear)) > 1e-2, c["animation"]


def test_animated_cube_slerp_quarter_turns() -> None:
    (clip,) = read_gltf(MODELS["AnimatedCube"]).values()
    (name,) = clip.channels
    rot = clip.channels[name]
    assert [k.t for k in rot.keys] == [0.0, 1.0, 2.0]
    q = rot.evaluate([0.5, 1.5]).T
    s = math.sqrt(0.5)
    # adjacent keys are 180 degrees apart (dot product 0 up to float32 noise, here -4.4e-8, so the
    # shortest-path rule flips the second key): halfway is a quarter turn about Y
    np.testing.assert_allclose(np.abs(q), [[0, s, 0, s], [0, s, 0, s]], atol=1e-7)


def test_animated_triangle_shortest_path() -> None:
    rot = read_gltf(MODELS["AnimatedTriangle"])["animation0"].channels["node0.rotation"]
    q = np.array([k.q for k in rot.keys])
    assert np.dot(q[-2], q[-1]) < 0  # the last pair is on opposite hemispheres
    mid = rot.evaluate([0.5 * (rot.keys[-2].t + rot.keys[-1].t)])[:, 0]
    # the shortest arc: halfway is equally near both ends, about 22.5 degrees (quaternion angle)
    # from each; the long way round would be 67.5 degrees (|dot| 0.38)
    d1, d2 = abs(np.dot(mid, q[-2])), abs(np.dot(mid, q[-1]))
    assert d1 == pytest.approx(d2, abs=1e-3) and d1 > 0.92


def test_gltf_and_glb_give_identical_curves() -> None:
    a = read_gltf(MODELS["InterpolationTest.gltf"])
    b = read_gltf(MODELS["InterpolationTest.glb"])
    assert list(a) == list(b)
    for name in a:
        assert list(a[name].channels) == list(b[name].channels)
        for ch in a[name].channels:
            assert a[name].channels[ch].keys == b[name].channels[ch].keys
        t = np.linspace(-1, 3, 101)
        # .gltf and .glb hold the same curves: bit for bit on one evaluation path (not fast=None twice:
        # the kernels may load between the calls, ~1e-15 from numpy)
        np.testing.assert_array_equal(a[name].sample(t, fast=False), b[name].sample(t, fast=False))


def test_public_api_names() -> None:
    """``mc.io.read_gltf`` etc. (needs the lazy names in motioncurves/io/__init__.py)."""
    if not hasattr(mc.io, "read_gltf"):
        pytest.xfail("motioncurves.io does not re-export the readers yet (lead: add __getattr__)")
    assert mc.io.read_gltf is read_gltf and mc.io.write_gltf is write_gltf


def test_read_any_picks_clips_by_name() -> None:
    clip = mc.io.read_any(MODELS["InterpolationTest.gltf"], clip="Linear Rotation")
    assert list(clip.channels) == ["Cube.005.rotation"]
    first = mc.io.read_any(MODELS["InterpolationTest.glb"])
    assert list(first.channels) == ["Cube.scale.x", "Cube.scale.y", "Cube.scale.z"]
    with pytest.raises(FormatError, match="no clip named 'Nope'"):
        mc.io.read_any(MODELS["InterpolationTest.gltf"], clip="Nope")


# =================================================================================================
# import: accessor features on synthetic files (byteStride, normalized, sparse, no bufferView)
# =================================================================================================


def synthetic(
    tmp_path: Path,
    views: list[bytes],
    accessors: list[dict[str, Any]],
    channels: list[tuple[int, str, int, int, str]],
    nodes: list[dict[str, Any]] | None = None,
    name: str = "syn.gltf",
    extra: dict[str, Any] | None = None,
) -> Path:
    """A glTF with one data-URI buffer holding ``views`` (4-aligned), and one animation."""
    blob = bytearray()
    bviews = []
    for v in views:
        blob.extend(b"\0" * (-len(blob) % 4))
        bviews.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(v)})
        blob.extend(v)
    doc: dict[str, Any] = {
        "asset": {"version": "2.0"},
        "nodes": nodes or [{"name": "N"}],
        "buffers": [
            {
                "byteLength": len(blob),
                "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode(),
            }
        ],
        "bufferViews": bviews,
        "accessors": accessors,
        "animations": [
            {
                "channels": [
                    {"sampler": i, "target": {"node": n, "path": p}}
                    for i, (n, p, _, _, _) in enumerate(channels)
                ],
                "samplers": [{"input": a, "output": o, "interpolation": ip} for _, _, a, o, ip in channels],
            }
        ],
    }
    for k, v in (extra or {}).items():
        doc[k] = v
    path = tmp_path / name
    path.write_text(json.dumps(doc))
    return path


def f32(*x: float) -> bytes:
    return np.array(x, "<f4").tobytes()


def test_byte_stride_and_normalized_rotation(tmp_path: Path) -> None:
    times = f32(0, 1, 2)
    # translation VEC3 float interleaved with 4 bytes of padding: stride 16
    tr = b"".join(f32(i, 10 * i, 100 * i) + b"\xff\xff\xff\xff" for i in range(3))
    qi = np.array([[0, 0, 0, 32767], [0, 23170, 0, 23170], [0, 32767, 0, 0]], "<i2")
    views = [times, tr, qi.tobytes()]
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [2]},
        {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5122, "normalized": True, "count": 3, "type": "VEC4"},
    ]
    path = synthetic(
        tmp_path, views, accessors, [(0, "translation", 0, 1, "LINEAR"), (0, "rotation", 0, 2, "STEP")]
    )
    path_stride = json.loads(path.read_text())
    path_stride["bufferViews"][1]["byteStride"] = 16
    path.write_text(json.dumps(path_stride))
    clip = read_gltf(path)["animation0"]
    np.testing.assert_array_equal(clip.channels["N.translation.y"].values, [0, 10, 20])
    np.testing.assert_array_equal(clip.channels["N.translation.z"].values, [0, 100, 200])
    q = np.array([k.q for k in clip.channels["N.rotation"].keys])
    np.testing.assert_array_equal(q, qi / 32767.0)
    assert [k.interp for k in clip.channels["N.rotation"].keys] == ["constant"] * 3


def test_normalized_weights_and_sparse(tmp_path: Path) -> None:
    times = f32(0, 1, 2)
    w = np.array([0, 255, 51, 102, 255, 0], "<u1").tobytes()  # 3 keys x 2 targets
    sp_idx = np.array([1], "<u2").tobytes()
    sp_val = f32(7, 8, 9)
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [2]},
        {"bufferView": 1, "componentType": 5121, "normalized": True, "count": 6, "type": "SCALAR"},
        # no bufferView: zeros, then the sparse substitution of element 1
        {
            "componentType": 5126,
            "count": 3,
            "type": "VEC3",
            "sparse": {
                "count": 1,
                "indices": {"bufferView": 2, "componentType": 5123},
                "values": {"bufferView": 3},
            },
        },
    ]
    mesh: dict[str, Any] = {"primitives": [{"attributes": {}, "targets": [{}, {}]}]}
    path = synthetic(
        tmp_path,
        [times, w, sp_idx, sp_val],
        accessors,
        [(0, "weights", 0, 1, "LINEAR"), (0, "translation", 0, 2, "LINEAR")],
        nodes=[{"name": "Face", "mesh": 0}],
        extra={"meshes": [mesh]},
    )
    clip = read_gltf(path)["animation0"]
    np.testing.assert_allclose(clip.channels["Face.weights.0"].values, [0, 0.2, 1], rtol=0, atol=1e-15)
    np.testing.assert_allclose(clip.channels["Face.weights.1"].values, [1, 0.4, 0], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(clip.channels["Face.translation.x"].values, [0, 7, 0])
    np.testing.assert_array_equal(clip.channels["Face.translation.z"].values, [0, 9, 0])


def test_cubic_spline_with_uneven_intervals(tmp_path: Path) -> None:
    """Tangents scale by each interval: uneven key spacing, scalar and rotation, against the spec."""
    times = [0.0, 0.25, 1.0, 1.125]
    rng = np.random.default_rng(7)
    tr = rng.normal(size=(4, 3, 3)).astype("<f4")  # (keys, in/value/out, xyz)
    q = rng.normal(size=(4, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    rot = np.stack([rng.normal(size=(4, 4)), q, rng.normal(size=(4, 4))], axis=1).astype("<f4")
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "SCALAR", "min": [0], "max": [1.125]},
        {"bufferView": 1, "componentType": 5126, "count": 12, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 12, "type": "VEC4"},
    ]
    path = synthetic(
        tmp_path,
        [f32(*times), tr.tobytes(), rot.tobytes()],
        accessors,
        [(0, "translation", 0, 1, "CUBICSPLINE"), (0, "rotation", 0, 2, "CUBICSPLINE")],
    )
    clip = read_gltf(path)["animation0"]
    probe = np.linspace(-0.1, 1.2, 157)
    t = np.array(times, dtype=np.float32).astype(float)
    for p, out in (("translation", tr.reshape(-1, 3)), ("rotation", rot.reshape(-1, 4))):
        names = [f"N.{p}.{c}" for c in ("xyzw" if p == "rotation" else "xyz")]
        got = np.array([np.asarray(clip[n](probe)) for n in names]).T
        want = np.array([spec_sample(t, out.astype(float), "CUBICSPLINE", p, float(x)) for x in probe])
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-6, err_msg=p)
    # and it survives the round trip exactly
    report = write_gltf(clip, tmp_path / "back.glb")
    assert report["max_error"] == 0.0
    assert keys_of(read_gltf(tmp_path / "back.glb")) == keys_of({"animation0": clip})


def test_duplicate_and_missing_node_names(tmp_path: Path) -> None:
    times = f32(0, 1)
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
        {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"},
    ]
    path = synthetic(
        tmp_path,
        [times, f32(0, 0, 0, 1, 1, 1)],
        accessors,
        [(0, "scale", 0, 1, "LINEAR"), (1, "translation", 0, 1, "LINEAR"), (2, "scale", 0, 1, "STEP")],
        nodes=[{"name": "A"}, {"name": "A"}, {}],
    )
    clip = read_gltf(path)["animation0"]
    assert [n for n in clip.channels if n.endswith(".x")] == [
        "A[0].scale.x",
        "A[1].translation.x",
        "node2.scale.x",
    ]


# =================================================================================================
# import: malformed files name the file and the place
# =================================================================================================


def _copy_interpolation(tmp_path: Path) -> tuple[Path, dict[str, Any]]:
    src = MODELS["InterpolationTest.gltf"]
    shutil.copy(src.parent / "interpolation.bin", tmp_path / "interpolation.bin")
    doc = json.loads(src.read_text())
    return tmp_path / "InterpolationTest.gltf", doc


def _mutations() -> list[tuple[str, Any, str]]:
    def acc(i: int, key: str, val: Any) -> Any:
        def f(d: dict[str, Any]) -> None:
            d["accessors"][i][key] = val

        return f

    def sampler(key: str, val: Any) -> Any:
        def f(d: dict[str, Any]) -> None:
            d["animations"][0]["samplers"][0][key] = val

        return f

    def channel_target(key: str, val: Any) -> Any:
        def f(d: dict[str, Any]) -> None:
            d["animations"][0]["channels"][0]["target"][key] = val

        return f

    def channel_sampler(d: dict[str, Any]) -> None:
        d["animations"][0]["channels"][0]["sampler"] = 7

    def no_asset(d: dict[str, Any]) -> None:
        del d["asset"]

    def view_past_buffer(d: dict[str, Any]) -> None:
        d["bufferViews"][41]["byteOffset"] = 8650

    return [
        (
            "output count",
            acc(41, "count", 4),
            "accessor 41 (output of animation 'Step Scale' sampler 0): count 4, expected 5",
        ),
        ("input count past view", acc(40, "count", 500), "accessor 40: 500 elements"),
        (
            "output type",
            acc(41, "type", "VEC4"),
            "accessor 41 (output of animation 'Step Scale' sampler 0, scale) must be VEC3",
        ),
        ("component type", acc(41, "componentType", 5127), "accessor 41: unknown componentType 5127"),
        ("interpolation", sampler("interpolation", "BOUNCY"), "sampler 0: unknown interpolation 'BOUNCY'"),
        ("sampler index", channel_sampler, "channel 0: sampler 7 does not exist"),
        ("node index", channel_target("node", 99), "targets node 99, which does not exist"),
        ("path", channel_target("path", "colour"), "unknown target path 'colour'"),
        ("input accessor", sampler("input", 999), "accessor 999 does not exist"),
        ("asset", no_asset, "asset.version is missing"),
        (
            "bufferView past buffer",
            view_past_buffer,
            "bufferView 41 (bytes 8650..8710) reaches past the end of buffer 0",
        ),
    ]


@pytest.mark.parametrize("case", _mutations(), ids=lambda c: c[0])
def test_malformed_documents(tmp_path: Path, case: tuple[str, Any, str]) -> None:
    _, mutate, message = case
    path, doc = _copy_interpolation(tmp_path)
    mutate(doc)
    path.write_text(json.dumps(doc))
    with pytest.raises(FormatError) as e:
        read_gltf(path)
    assert str(path) in str(e.value) and message in str(e.value)


def test_truncated_files(tmp_path: Path) -> None:
    src = MODELS["InterpolationTest.gltf"]
    text = src.read_bytes()
    p = tmp_path / "cut.gltf"
    p.write_bytes(text[: len(text) // 2])
    with pytest.raises(FormatError, match=r"cut\.gltf: .*not valid JSON.*line \d+"):
        read_gltf(p)
    # a truncated .bin
    path, doc = _copy_interpolation(tmp_path)
    path.write_text(json.dumps(doc))
    binp = tmp_path / "interpolation.bin"
    binp.write_bytes(binp.read_bytes()[:4000])
    with pytest.raises(
        FormatError,
        match=r"buffer 0 \('interpolation.bin'\) holds 4000 bytes but its byteLength is "
        "8672",
    ):
        read_gltf(path)
    binp.unlink()
    with pytest.raises(FormatError, match=r"buffer 0: cannot read 'interpolation.bin'"):
        read_gltf(path)
    # a truncated GLB, cut in the header, in the JSON chunk and in the binary chunk
    glb = MODELS["InterpolationTest.glb"].read_bytes()
    for cut, what in (
        (10, "not even a header"),
        (400, "its header declares"),
        (len(glb) - 100, "its header declares"),
    ):
        g = tmp_path / f"cut{cut}.glb"
        g.write_bytes(glb[:cut])
        with pytest.raises(FormatError, match=f"cut{cut}.glb: .*truncated GLB: .*{what}"):
            read_gltf(g)
    # a GLB whose header length was patched to match, but whose BIN chunk is cut: the buffer is short
    g = tmp_path / "short_bin.glb"
    short = glb[: len(glb) - 100]
    clen_pos = 12 + 8 + struct.unpack_from("<I", glb, 12)[0]
    patched = bytearray(short)
    struct.pack_into("<I", patched, 8, len(short))
    struct.pack_into("<I", patched, clen_pos, len(short) - clen_pos - 8)
    g.write_bytes(bytes(patched))
    with pytest.raises(FormatError, match="buffer 0 .GLB binary chunk. holds .* but its byteLength is"):
        read_gltf(g)
    empty = tmp_path / "empty.glb"
    empty.write_bytes(b"")
    with pytest.raises(FormatError, match="empty"):
        read_gltf(empty)


def test_bad_times_and_base64(tmp_path: Path) -> None:
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [1]},
        {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
    ]
    path = synthetic(
        tmp_path, [f32(0, 1, 1), f32(*range(9))], accessors, [(0, "translation", 0, 1, "LINEAR")]
    )
    with pytest.raises(
        FormatError,
        match=r"syn.gltf: .*accessor 0 \(input of animation 'animation0' sampler 0\): "
        r"times must strictly increase; element 2",
    ):
        read_gltf(path)
    doc = json.loads(path.read_text())
    doc["buffers"][0]["uri"] = doc["buffers"][0]["uri"][:-7] + "!!"
    path.write_text(json.dumps(doc))
    with pytest.raises(FormatError, match="buffer 0: the base64 data URI is corrupt"):
        read_gltf(path)


def test_non_unit_rotation_is_refused(tmp_path: Path) -> None:
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
        {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC4"},
    ]
    path = synthetic(
        tmp_path, [f32(0, 1), f32(0, 0, 0, 1, 0, 0, 0, 2)], accessors, [(0, "rotation", 0, 1, "LINEAR")]
    )
    with pytest.raises(
        FormatError,
        match=r"syn.gltf: key 1, .*accessor 1 \(output of animation 'animation0' "
        r"sampler 0\): quaternion .* is not unit length",
    ):
        read_gltf(path)


# =================================================================================================
# export
# =================================================================================================


def keys_of(clips: dict[str, mc.Clip]) -> dict[str, dict[str, Any]]:
    return {a: {n: c.keys for n, c in clip.channels.items()} for a, clip in clips.items()}


@pytest.mark.parametrize("ext", [".gltf", ".glb"])
@pytest.mark.parametrize("model", list(MODELS))
def test_round_trip_keeps_keys(tmp_path: Path, model: str, ext: str) -> None:
    clips = read_gltf(MODELS[model])
    out = tmp_path / f"out{ext}"
    report = write_gltf(clips, out)
    assert report["max_error"] == 0.0
    for anim in report["animations"].values():
        assert {c["method"] for c in anim["channels"].values()} == {"exact"}
    again = read_gltf(out)
    assert keys_of(again) == keys_of(clips)
    assert out.read_bytes()[:4] == (b"glTF" if ext == ".glb" else b'{\n "')
    # and once more: glTF -> clip -> glTF -> clip -> glTF is byte-stable
    out2 = tmp_path / f"out2{ext}"
    write_gltf(again, out2)
    assert out2.read_bytes() == out.read_bytes()


@pytest.mark.parametrize("model", ["InterpolationTest.gltf", "BoxAnimated", "SimpleMorph", "CesiumMan"])
def test_write_into_a_copy_of_the_base(tmp_path: Path, model: str) -> None:
    src = MODELS[model]
    clips = read_gltf(src)
    sub = tmp_path / "elsewhere"
    sub.mkdir()
    out = sub / "with_base.glb"
    write_gltf(clips, out, base=src)
    base_doc, _ = raw_load(src)
    doc, bufs = raw_load(out)
    assert [n.get("name") for n in doc["nodes"]] == [n.get("name") for n in base_doc["nodes"]]
    assert len(doc.get("meshes", [])) == len(base_doc.get("meshes", []))
    assert len(doc["buffers"]) == 1 and "uri" not in doc["buffers"][0]
    # the mesh data came along: the first mesh's POSITION accessor reads the same
    pos = base_doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]
    b_doc, b_bufs = raw_load(src)
    np.testing.assert_array_equal(raw_accessor(doc, bufs, pos), raw_accessor(b_doc, b_bufs, pos))
    assert keys_of(read_gltf(out)) == keys_of(clips)


def test_keep_animations_and_names(tmp_path: Path) -> None:
    src = MODELS["InterpolationTest.gltf"]
    clips = read_gltf(src)
    one = {"Linear Rotation": clips["Linear Rotation"]}
    out = tmp_path / "o.gltf"
    write_gltf(one, out, base=src)
    assert list(read_gltf(out)) == ["Linear Rotation"]
    write_gltf(one, out, base=src, keep_animations=True)
    names = list(read_gltf(out))
    assert len(names) == 9 and names[-1] == "Linear Rotation" and names.count("Linear Rotation") == 1
    # a single clip is named after the animation it came from
    write_gltf(clips["Step Scale"], out)
    assert list(read_gltf(out)) == ["Step Scale"]


def _mixed_clip() -> mc.Clip:
    s = math.sqrt(0.5)
    return mc.Clip(
        {
            "Ball.translation.x": Curve(
                [
                    Key(0, 0, "bezier", "auto_clamped"),
                    Key(12, 5, "bezier", "auto_clamped"),
                    Key(24, 0, "bezier", "auto_clamped"),
                ]
            ),
            "Ball.translation.y": Curve(
                [
                    Key(0, 0, "linear", "vector"),
                    Key(6, 2, "constant", "vector"),
                    Key(18, 1, "linear", "vector"),
                    Key(24, 3, "linear", "vector"),
                ]
            ),
            "Ball.scale.x": Curve(
                [
                    Key(0, 1, "quad", "vector", easing="in_out"),
                    Key(10, 2, "bounce", "vector"),
                    Key(24, 1, "linear", "vector"),
                ]
            ),
            "Ball.scale.y": Curve(
                [
                    Key(0, 1, "bezier", ("free", "free"), (-3, 0), (8, 3)),
                    Key(24, 2, "bezier", ("free", "free"), (-2, 1), (3, 0)),
                ]
            ),
            "Ball.rotation": QuaternionCurve(
                [
                    QuaternionKey(0, (0, 0, 0, 1), "linear"),
                    QuaternionKey(10, (0, s, 0, s), "constant"),
                    QuaternionKey(20, (0, 1, 0, 0), "linear"),
                    QuaternionKey(24, (0, 0, 1, 0)),
                ]
            ),
        },
        fps=24,
        time_unit="frame",
    )


def test_resampled_channels_within_tolerance(tmp_path: Path) -> None:
    clip = _mixed_clip()
    out = tmp_path / "mixed.glb"
    tol = 1e-5
    report = write_gltf(clip, out, tolerance=tol)
    chans = report["animations"]["animation"]["channels"]
    for name in ("Ball.translation.y", "Ball.scale.x", "Ball.scale.y", "Ball.rotation"):
        assert chans[name]["method"] == "resampled", name
    for name in ("Ball.scale.x", "Ball.scale.y"):
        assert chans[name]["max_error"] <= 2 * tol, (name, chans[name]["max_error"])
    # a jump inside a resampled sampler is a ramp one float32 step wide: the report gives the jump
    # (the error there: the supremum inside the ramp is the jump's height, 1 at t=18; the grid's
    # points alone saw 0.875 of it) and says that it is only there
    assert chans["Ball.translation.y"]["max_error"] == pytest.approx(1.0, rel=1e-6)
    assert chans["Ball.rotation"]["max_error"] == pytest.approx(np.pi / 2, rel=1e-6)
    for name in ("Ball.translation.y", "Ball.rotation"):
        note = next(n for n in chans[name]["notes"] if "only inside the one-float32-step jump ramps" in n)
        assert float(note.rsplit("elsewhere ", 1)[1].rstrip(")")) <= 2 * tol, note
    assert any("mixed interpolations" in n for n in chans["Ball.rotation"]["notes"])
    assert any("jump" in n for n in chans["Ball.translation.y"]["notes"])
    assert any(
        "mixed interpolations (bezier, constant, linear)" in n for n in chans["Ball.translation.y"]["notes"]
    )
    assert any("bounce, quad segments" in n for n in chans["Ball.scale.x"]["notes"])
    assert any("component(s) z not in the clip" in n for n in chans["Ball.scale.x"]["notes"])
    back = read_gltf(out)["animation"]
    # independent check at many times (seconds), away from the one-float32-step ramps at the jumps
    t = np.linspace(-0.5, 1.5, 4001)
    t = t[np.min(np.abs(t[:, None] - np.array([18 / 24, 10 / 24, 20 / 24])[None, :]), axis=1) > 2e-7]
    for name in ("Ball.translation.x", "Ball.translation.y", "Ball.scale.x", "Ball.scale.y"):
        err = np.max(np.abs(np.asarray(back[name](t)) - np.asarray(clip[name](t * 24))))
        assert err <= 2 * tol, (name, err)
    qa = back.channels["Ball.rotation"].evaluate(t).T
    qb = clip.channels["Ball.rotation"].evaluate(t * 24).T
    dist = np.minimum(np.abs(qa - qb).max(axis=1), np.abs(qa + qb).max(axis=1))
    assert dist.max() <= 2 * tol
    np.testing.assert_array_equal(back["Ball.translation.z"](t), 0.0)  # held at the default
    # a coarser tolerance gives fewer keys
    coarse = write_gltf(clip, tmp_path / "coarse.glb", tolerance=1e-2)
    assert (
        coarse["animations"]["animation"]["channels"]["Ball.scale.x"]["keys"] < chans["Ball.scale.x"]["keys"]
    )


def test_exact_cases_need_no_resampling(tmp_path: Path) -> None:
    lin = [Key(0, 0, "linear", "vector"), Key(10, 4, "linear", "vector")]
    clip = mc.Clip(
        {
            # linear mixed with unweighted Hermite segments: CUBICSPLINE, exactly
            "A.translation.x": Curve(
                [
                    Key(0, 0, "linear", ("free", "free"), (-1, 5), (1, 5)),  # handles off the chord
                    Key(5, 1, "bezier", ("free", "free"), (-1, -2), (2, 1)),
                    Key(9, 3, "bezier", ("free", "free"), (-1, 0.5), (1, 0)),
                ],
                weighted=False,
            ),
            # different key times per component, all linear: merged, LINEAR, exactly
            "B.scale.x": Curve(lin),
            "B.scale.y": Curve([*lin[:1], Key(3, 9, "linear", "vector"), *lin[1:]]),
            "B.scale.z": Curve([Key(2, 1, "constant", "vector")]),  # one key: a constant
            # cubic rotation keys: CUBICSPLINE with the tangents
            "C.rotation": QuaternionCurve(
                [
                    QuaternionKey(0, (0, 0, 0, 1), "cubic", (0, 0, 0, 0), (0, 0.1, 0, 0)),
                    QuaternionKey(24, (0, 1, 0, 0), "cubic", (0, 0, 0, -0.1), (0, 0, 0, 0)),
                ]
            ),
        },
        fps=24,
    )
    out = tmp_path / "exact.gltf"
    report = write_gltf(clip, out)
    chans = report["animations"]["animation"]["channels"]
    assert (
        chans["A.translation.x"]["interpolation"] == "CUBICSPLINE"
        and chans["A.translation.x"]["method"] == "exact"
    )
    assert chans["B.scale.y"]["interpolation"] == "LINEAR" and chans["B.scale.y"]["keys"] == 3
    assert chans["C.rotation"]["interpolation"] == "CUBICSPLINE"
    assert report["max_error"] <= 1e-6
    back = read_gltf(out)["animation"]
    t = np.linspace(-2, 30, 801)
    for name in ("A.translation.x", "B.scale.x", "B.scale.y", "B.scale.z", "C.rotation.y"):
        np.testing.assert_allclose(back[name](t / 24), clip[name](t), rtol=0, atol=2e-6, err_msg=name)


def test_export_errors(tmp_path: Path) -> None:
    out = tmp_path / "o.glb"
    out.write_bytes(b"keep me")
    bad = mc.Clip({"Hips.custom": Curve([Key(0, 0, "linear", "vector")])})  # no glTF meaning, nothing else
    with pytest.raises(FormatError, match=r"o.glb: animation 'animation' has no channel that targets a glTF node"):
        write_gltf(bad, out)
    neg = mc.Clip({"A.translation.x": Curve([Key(-3, 0, "linear", "vector"), Key(3, 1, "linear", "vector")])})
    with pytest.raises(FormatError, match="glTF cannot hold key times before 0 s"):
        write_gltf(neg, out)
    scalar_rot = mc.Clip({"A.rotation.x": Curve([Key(0, 0, "linear", "vector")])})
    with pytest.raises(FormatError, match="quaternion channels named NODE.rotation"):
        write_gltf(scalar_rot, out)
    missing = mc.Clip({"Nobody.translation.x": Curve([Key(0, 0, "linear", "vector")])})
    with pytest.raises(FormatError, match="the base model has no node 'Nobody'"):
        write_gltf(missing, out, base=MODELS["BoxAnimated"])
    too_many = mc.Clip({"node0.weights.5": Curve([Key(0, 0, "linear", "vector")])})
    with pytest.raises(FormatError, match="node 'node0' has 2 morph targets; there is no weights.5"):
        write_gltf(too_many, out, base=MODELS["SimpleMorph"])
    assert out.read_bytes() == b"keep me"  # nothing was written
    assert [p.name for p in tmp_path.iterdir()] == ["o.glb"]  # and no temporary file left behind
    skipped = write_gltf(
        mc.Clip({**bad.channels, "A.scale.x": Curve([Key(0, 2, "linear", "vector")])}), out, skip_unknown=True
    )
    assert any("Hips.custom" in n and "not written" in n for n in skipped["notes"])
    assert skipped["animations"]["animation"]["channels"]["Hips.custom"]["method"] == "not written"


def test_extrapolation_note(tmp_path: Path) -> None:
    keys = [Key(0, 0, "linear", "vector"), Key(10, 1, "linear", "vector")]
    report = write_gltf(mc.Clip({"A.translation.x": Curve(keys, post="cycle")}), tmp_path / "o.gltf")
    (ch,) = [c for n, c in report["animations"]["animation"]["channels"].items()]
    assert any("post extrapolation 'cycle' cannot be written" in n for n in ch["notes"])


# =================================================================================================
# the Khronos validator (skipped without node and the gltf-validator package)
# =================================================================================================

_VALIDATE_JS = r"""
const v = require(process.argv[2]); const fs = require('fs'); const path = require('path');
const f = process.argv[3];
v.validateBytes(new Uint8Array(fs.readFileSync(f)), {uri: f, maxIssues: 0,
  externalResourceFunction: (u) => new Promise((res, rej) => {
    try { res(new Uint8Array(fs.readFileSync(path.join(path.dirname(f), decodeURIComponent(u))))); }
    catch (e) { rej(e.toString()); } })})
 .then(r => { console.log(JSON.stringify(r.issues)); })
 .catch(e => { console.error(String(e)); process.exit(2); });
"""


def _validator() -> tuple[str, Path] | None:
    node = shutil.which("node")
    if node is None:
        return None
    candidates = []
    if os.environ.get("MOTIONCURVES_GLTF_VALIDATOR"):
        candidates.append(Path(os.environ["MOTIONCURVES_GLTF_VALIDATOR"]))
    root = Path(__file__).resolve().parents[1]
    candidates.append(root / "node_modules" / "gltf-validator")
    npm = shutil.which("npm")
    if npm is not None:
        try:
            g = subprocess.run([npm, "root", "-g"], capture_output=True, text=True, timeout=30).stdout.strip()
            if g:
                candidates.append(Path(g) / "gltf-validator")
        except (OSError, subprocess.SubprocessError):
            pass
    for c in candidates:
        if (c / "package.json").exists():
            return node, c
    return None


VALIDATOR = _validator()
needs_validator = pytest.mark.skipif(
    VALIDATOR is None,
    reason="node or the gltf-validator npm package is missing "
    "(set MOTIONCURVES_GLTF_VALIDATOR to its folder)",
)


def validate(path: Path, tmp_path: Path) -> dict[str, Any]:
    assert VALIDATOR is not None
    node, pkg = VALIDATOR
    js = tmp_path / "validate.js"
    js.write_text(_VALIDATE_JS)
    r = subprocess.run([node, str(js), str(pkg), str(path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    issues: dict[str, Any] = json.loads(r.stdout)
    return issues


def _errors(issues: dict[str, Any]) -> set[str]:
    return {m["code"] for m in issues["messages"] if m["severity"] <= 1}  # errors and warnings


@needs_validator
def test_the_museum_exported_passes_the_khronos_validator(tmp_path: Path) -> None:
    """Every exhibit as one node's translation.x: near-vertical handles, float32 collisions,
    step_next instants, keys near 10^7 frames (times as float32 seconds)."""
    from motioncurves import museum

    clip = mc.Clip({f"{n}.translation.x": f() for n, f in museum.exhibits().items()}, fps=24)
    out = tmp_path / "museum.glb"
    write_gltf(clip, out)
    issues = validate(out, tmp_path)
    assert not _errors(issues), issues["messages"][:5]


@needs_validator
@pytest.mark.parametrize("ext", [".gltf", ".glb"])
@pytest.mark.parametrize("model", list(MODELS))
def test_exports_pass_the_khronos_validator(tmp_path: Path, model: str, ext: str) -> None:
    clips = read_gltf(MODELS[model])
    out = tmp_path / f"new{ext}"
    write_gltf(clips, out)
    issues = validate(out, tmp_path)
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]
    if model == "AnimatedCube":
        return  # its textures are not copied into tests/data
    based = tmp_path / f"based{ext}"
    write_gltf(clips, based, base=MODELS[model])
    issues = validate(based, tmp_path)
    if model in CLEAN_MODELS:
        assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]
    else:  # no issue the base model does not have itself
        assert _errors(issues) <= _errors(validate(MODELS[model], tmp_path))


@needs_validator
@pytest.mark.parametrize("ext", [".gltf", ".glb"])
def test_resampled_and_morph_exports_validate(tmp_path: Path, ext: str) -> None:
    clip = _mixed_clip().with_channel(
        "Face.weights.2", Curve([Key(0, 0, "linear", "vector"), Key(12, 1, "linear", "vector")])
    )
    out = tmp_path / f"mixed{ext}"
    write_gltf(clip, out)
    issues = validate(out, tmp_path)
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]


@needs_validator
def test_the_validator_catches_errors(tmp_path: Path) -> None:
    """The validation step can fail: a broken export is reported."""
    out = tmp_path / "o.gltf"
    write_gltf(read_gltf(MODELS["BoxAnimated"]), out)
    doc = json.loads(out.read_text())
    doc["accessors"][doc["animations"][0]["samplers"][0]["input"]]["max"] = [99.0]
    out.write_text(json.dumps(doc))
    assert validate(out, tmp_path)["numErrors"] > 0

"""The glTF reader's fast path (gltf._read_fast: every accessor, key table and rotation channel of a
document in array operations) against its per-key reference (gltf._read_doc(per_key=True): a Key or
QuaternionKey object per key, each curve checked alone), on seeded random documents of every
interpolation (STEP, LINEAR, CUBICSPLINE) and target path, with float, normalized integer, strided
and sparse accessors, shared inputs, several buffers and animations; and on broken documents,
which the fast path leaves to the reference (the same error)."""

from __future__ import annotations

import base64
import json
import struct
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from test_readers_bulk import assert_same_clip

import motioncurves as mc
from motioncurves.io import gltf
from motioncurves.quaternion import QuaternionCurve

pytest.importorskip("pygltflib")

F32, I8, U8, I16, U16 = 5126, 5120, 5121, 5122, 5123
DTYPES = {F32: "<f4", I8: "<i1", U8: "<u1", I16: "<i2", U16: "<u2"}
SCALE = {I8: 127.0, U8: 255.0, I16: 32767.0, U16: 65535.0}


class _Builder:
    """A glTF document's accessors, bufferViews and buffers, written as a script would."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.blobs: list[bytearray] = [bytearray(), bytearray()]
        self.accessors: list[dict[str, Any]] = []
        self.views: list[dict[str, Any]] = []

    def _view(self, raw: bytes, stride: int | None = None) -> int:
        b = int(self.rng.integers(0, 2))
        blob = self.blobs[b]
        blob.extend(b"\0" * (-len(blob) % 4 + 4 * int(self.rng.integers(0, 2))))
        view: dict[str, Any] = {"buffer": b, "byteLength": len(raw)}
        if len(blob) or self.rng.random() < 0.5:
            view["byteOffset"] = len(blob)
        if stride is not None:
            view["byteStride"] = stride
        blob.extend(raw)
        self.views.append(view)
        return len(self.views) - 1

    def add(self, data: np.ndarray, ct: int, typ: str, normalized: bool = False) -> int:
        """An accessor holding ``data`` (count, components) as component type ``ct``: tightly packed,
        interleaved with padding (byteStride), or sparse over zeros or over other values."""
        rng = self.rng
        count, nc = data.shape
        dt = np.dtype(DTYPES[ct])
        if normalized:
            stored = np.round(data * SCALE[ct]).astype(dt)
            if ct in (I8, I16) and rng.random() < 0.5:  # -1 also as the type's minimum (clamped to -1)
                stored[stored == -SCALE[ct]] = np.iinfo(dt).min
        else:
            stored = data.astype(dt)
        acc: dict[str, Any] = {"componentType": ct, "count": count, "type": typ}
        if normalized:
            acc["normalized"] = True
        how = rng.choice(["packed", "packed", "offset", "strided", "sparse", "sparse_zeros"])
        elem = dt.itemsize * nc
        if how == "strided":
            stride = elem + (-elem % 4) + 4 * int(rng.integers(1, 3))
            rows = np.zeros((count, stride), np.uint8)
            rows[:, :elem] = np.frombuffer(stored.tobytes(), np.uint8).reshape(count, elem)
            acc["bufferView"] = self._view(rows.tobytes()[: stride * (count - 1) + elem], stride)
        elif how in ("sparse", "sparse_zeros"):
            idx = np.flatnonzero(rng.random(count) < 0.5)
            if not len(idx):
                idx = np.array([count - 1])
            base = stored.copy()
            base[idx] = 0
            if how == "sparse" or not np.all(stored[np.setdiff1d(np.arange(count), idx)] == 0):
                acc["bufferView"] = self._view(base.tobytes())
            ict = int(rng.choice([U8, U16, 5125])) if idx.max() < 256 else int(rng.choice([U16, 5125]))
            idt = {U8: "<u1", U16: "<u2", 5125: "<u4"}[ict]
            acc["sparse"] = {"count": len(idx),
                             "indices": {"bufferView": self._view(idx.astype(idt).tobytes()), "componentType": ict},
                             "values": {"bufferView": self._view(stored[idx].tobytes())}}
        else:
            pad = 4 * int(rng.integers(1, 3)) if how == "offset" else 0
            if pad:
                acc["byteOffset"] = pad
            acc["bufferView"] = self._view(b"\0" * pad + stored.tobytes())
        self.accessors.append(acc)
        return len(self.accessors) - 1


def _unit(rng: np.random.Generator, n: int, ct: int) -> np.ndarray:
    if ct == I8:  # exactly unit when stored in 8 bits: one component +-1
        q = np.zeros((n, 4))
        q[np.arange(n), rng.integers(0, 4, n)] = rng.choice([-1.0, 1.0], n)
        return q
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def random_document(seed: int, binary: bool) -> tuple[dict[str, Any], bytes]:
    """A glTF document (JSON and GLB binary chunk) of random animations: every path and
    interpolation, float and normalized integer outputs, shared inputs, skipped channels."""
    rng = np.random.default_rng(seed)
    b = _Builder(rng)
    n_nodes = int(rng.integers(2, 9))
    names = [None if rng.random() < 0.2 else f"n{int(rng.integers(0, 4))}" for _ in range(n_nodes)]
    nodes: list[dict[str, Any]] = [{} if nm is None else {"name": nm} for nm in names]
    meshes: list[dict[str, Any]] = []
    for i, node in enumerate(nodes):
        if rng.random() < 0.5:
            k = int(rng.integers(1, 4))
            mesh: dict[str, Any] = {"primitives": [{"attributes": {}}]}
            if rng.random() < 0.5:
                mesh["primitives"][0]["targets"] = [{} for _ in range(k)]
            else:
                mesh["weights"] = [0.0] * k
            meshes.append(mesh)
            node["mesh"] = len(meshes) - 1
        if i + 1 < n_nodes and rng.random() < 0.5:
            node["children"] = [i + 1]
        if rng.random() < 0.3:
            node["translation"] = rng.normal(size=3).round(3).tolist()
    animations = []
    for ai in range(int(rng.integers(1, 3))):
        samplers: list[dict[str, Any]] = []
        channels: list[dict[str, Any]] = []
        inputs: list[tuple[int, int]] = []
        targets = [(nd, p) for nd in range(n_nodes) for p in gltf.GLTF_PATHS if rng.random() < 0.4]
        rng.shuffle(targets)  # type: ignore[arg-type]
        for node, path in targets:
            interp = str(rng.choice(gltf.INTERPOLATIONS))
            if inputs and rng.random() < 0.4:  # another sampler's input
                inp, n = inputs[int(rng.integers(0, len(inputs)))]
            else:
                n = int(rng.integers(1, 7))
                t = (float(rng.integers(0, 30)) + np.cumsum(rng.integers(1, 5, n))) / 24.0
                inp = b.add(t.reshape(-1, 1), F32, "SCALAR")
                inputs.append((inp, n))
            mult = 3 if interp == "CUBICSPLINE" else 1
            if path == "rotation":
                ct = int(rng.choice([F32, F32, I16, I8]))
                q = _unit(rng, n, ct)
                if mult == 3:
                    tan = rng.normal(size=(n, 4)) * (1.0 if ct == F32 else 0.0)
                    vals = np.stack([tan, q, -tan], axis=1).reshape(-1, 4)
                else:
                    vals = q
                out = b.add(vals, ct, "VEC4", normalized=ct != F32)
            elif path == "weights":
                mesh_i = nodes[node].get("mesh")
                m = mesh_i is not None and meshes[mesh_i]
                k = (len(m["primitives"][0]["targets"]) if "targets" in m["primitives"][0] else len(m["weights"])) \
                    if m else int(rng.integers(1, 4))
                ct = int(rng.choice([F32, U8, U16]))
                w = rng.random((n * mult * k, 1))
                out = b.add(w, ct, "SCALAR", normalized=ct != F32)
            else:
                out = b.add(rng.normal(size=(n * mult, 3)).astype(np.float32).astype(float), F32, "VEC3")
            sampler: dict[str, Any] = {"input": inp, "output": out}
            if interp != "LINEAR" or rng.random() < 0.5:
                sampler["interpolation"] = interp
            samplers.append(sampler)
            channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})
        if samplers and rng.random() < 0.3:
            channels.insert(int(rng.integers(0, len(channels) + 1)), {"sampler": 0, "target": {"path": "translation"}})
        anim: dict[str, Any] = {"samplers": samplers, "channels": channels}
        if rng.random() < 0.7:
            anim["name"] = "take" if rng.random() < 0.5 else f"a{ai}"
        if rng.random() < 0.3:
            anim["extras"] = {"fps": 30}
        animations.append(anim)
    bin0, bin1 = bytes(b.blobs[0]), bytes(b.blobs[1])
    buffers: list[dict[str, Any]] = []
    for i, blob in enumerate((bin0, bin1)):
        buf: dict[str, Any] = {"byteLength": max(len(blob), 1)}
        if not (binary and i == 0):
            buf["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob or b"\0").decode()
        buffers.append(buf)
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": nodes,
           "meshes": meshes, "accessors": b.accessors, "bufferViews": b.views, "buffers": buffers,
           "animations": animations}
    return doc, (bin0 or b"\0")


def write(doc: dict[str, Any], blob: bytes, path: Path) -> Path:
    text = json.dumps(doc).encode()
    if path.suffix == ".glb":
        text += b" " * (-len(text) % 4)
        blob = blob + b"\0" * (-len(blob) % 4)
        body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
        path.write_bytes(b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)
    else:
        path.write_bytes(text)
    return path


def assert_same_clips(got: dict[str, mc.Clip], want: dict[str, mc.Clip]) -> None:
    assert list(got) == list(want)
    for name, clip in want.items():
        assert_same_clip(got[name], clip)
        for ch, w in clip.channels.items():
            g = got[name].channels[ch]
            if isinstance(w, QuaternionCurve):
                assert isinstance(g, QuaternionCurve) and "keys" not in g.__dict__
                for x, y in zip(g._arrays(), w._arrays(), strict=True):
                    np.testing.assert_array_equal(x, y, err_msg=ch)
                assert (g.pre, g.post, g.meta) == (w.pre, w.post, w.meta)
                t = w.times
                times = np.concatenate([np.linspace(t[0] - 2, t[-1] + 2, 401), t, np.nextafter(t, -np.inf)])
                for d in range(3):
                    np.testing.assert_array_equal(g.evaluate(times, d), w.evaluate(times, d), err_msg=ch)
                assert g.keys == w.keys


@pytest.mark.parametrize("seed", range(40))
def test_fast_path_equals_per_key_on_random_documents(seed: int, tmp_path: Path) -> None:
    doc, blob = random_document(seed, binary=seed % 2 == 0)
    path = write(doc, blob, tmp_path / ("a.glb" if seed % 2 == 0 else "a.gltf"))
    fast = gltf._read_fast(gltf._load(path))
    assert fast is not None  # the fast path reads every such document
    assert_same_clips(fast, gltf._read_doc(gltf._load(path), per_key=True))
    assert_same_clips(gltf.read_gltf(path), gltf._read_doc(gltf._load(path), fast=False))


def test_random_documents_cover_every_kind(tmp_path: Path) -> None:
    """The seeds above hold every interpolation of every path and every accessor form."""
    seen: set[tuple[str, str]] = set()
    forms: set[str] = set()
    for seed in range(40):
        doc, _ = random_document(seed, binary=True)
        for anim in doc["animations"]:
            for ch in anim["channels"]:
                if "node" in ch["target"]:
                    s = anim["samplers"][ch["sampler"]]
                    seen.add((ch["target"]["path"], s.get("interpolation", "LINEAR")))
        for a in doc["accessors"]:
            forms.add("sparse" if "sparse" in a else "strided" if "byteStride" in doc["bufferViews"][a["bufferView"]]
                      else "packed")
            forms.add(f"normalized {a['componentType']}" if a.get("normalized") else "float")
    assert seen == {(p, i) for p in gltf.GLTF_PATHS for i in gltf.INTERPOLATIONS}
    assert {"sparse", "strided", "packed", "float"} | {f"normalized {c}" for c in (I8, U8, I16, U16)} <= forms


def _broken(doc: dict[str, Any], how: str) -> None:
    anim = doc["animations"][0]
    s = anim["samplers"][anim["channels"][-1]["sampler"]]
    acc_in, acc_out = doc["accessors"][s["input"]], doc["accessors"][s["output"]]
    if how == "count":
        acc_out["count"] += 1
    elif how == "type":
        acc_out["type"] = "VEC2"
    elif how == "input type":
        acc_in["componentType"] = U16
    elif how == "view":
        doc["bufferViews"][acc_out.get("bufferView", 0)]["byteLength"] = 10 ** 7
    elif how == "sampler":
        anim["channels"][-1]["sampler"] = 99
    elif how == "node":
        anim["channels"][-1]["target"]["node"] = 99
    elif how == "path":
        anim["channels"][-1]["target"]["path"] = "skew"
    elif how == "interpolation":
        s["interpolation"] = "SMOOTH"
    elif how == "duplicate":
        anim["channels"].append(dict(anim["channels"][-1]))
    elif how == "nodes":
        doc["nodes"] = {"0": {}}
    elif how == "children":
        doc["nodes"][0]["children"] = 3
    elif how == "bool index":
        anim["channels"][-1]["target"]["node"] = True


BROKEN = ["count", "type", "input type", "view", "sampler", "node", "path", "interpolation", "duplicate", "nodes",
          "children", "bool index"]


@pytest.mark.parametrize("how", BROKEN)
def test_fast_path_leaves_broken_documents_to_the_reference(how: str, tmp_path: Path) -> None:
    """A document the reference refuses is refused with the reference's own error, naming the
    file and the place; the fast path returns None for it."""
    doc, blob = random_document(3, binary=True)
    _broken(doc, how)
    path = write(doc, blob, tmp_path / "a.glb")
    assert gltf._read_fast(gltf._load(path)) is None
    with pytest.raises(mc.FormatError) as ref:
        gltf._read_doc(gltf._load(path), fast=False)
    with pytest.raises(mc.FormatError) as got:
        gltf.read_gltf(path)
    assert str(got.value) == str(ref.value) and str(path) in str(got.value)


@pytest.mark.parametrize("what", ["time order", "time order, translation only", "nan value", "nan time",
                                  "quaternion norm", "infinite tangent"])
def test_fast_path_leaves_bad_keys_to_the_reference(what: str, tmp_path: Path) -> None:
    """Bad key data (times not increasing, NaN, a rotation that is not unit length, an infinite
    CUBICSPLINE tangent) gives the reference's error, naming the accessor and key."""
    b = _Builder(np.random.default_rng(0))
    t = np.array([[0.0], [1.0], [2.0]])
    q = _unit(np.random.default_rng(1), 3, F32)
    v = np.zeros((9, 3))
    if what.startswith("time order"):
        t[2, 0] = 0.5
    elif what == "nan time":
        t[1, 0] = np.nan
    elif what == "nan value":
        v[4, 1] = np.nan
    elif what == "quaternion norm":
        q[1] *= 1.01
    else:
        v[0, 0] = np.inf
    b.rng = np.random.default_rng(99)
    b.add = _packed.__get__(b)  # type: ignore[method-assign]
    inp = b.add(t, F32, "SCALAR")
    out_t = b.add(v, F32, "VEC3")
    out_q = b.add(q, F32, "VEC4")
    doc = {"asset": {"version": "2.0"}, "nodes": [{"name": "a"}, {"name": "b"}], "accessors": b.accessors,
           "bufferViews": b.views, "buffers": [{"byteLength": len(b.blobs[0])},
                                               {"byteLength": max(len(b.blobs[1]), 1), "uri": "data:;base64,"
                                                + base64.b64encode(bytes(b.blobs[1]) or b"\0").decode()}],
           "animations": [{"samplers": [{"input": inp, "output": out_t, "interpolation": "CUBICSPLINE"},
                                        {"input": inp, "output": out_q}],
                           "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                                        {"sampler": 1, "target": {"node": 1, "path": "rotation"}}]}]}
    if what.endswith("translation only"):
        for key in ("samplers", "channels"):
            del doc["animations"][0][key][1]  # type: ignore[index]
    path = write(doc, bytes(b.blobs[0]), tmp_path / "a.glb")
    assert gltf._read_fast(gltf._load(path)) is None
    with pytest.raises(mc.FormatError) as ref:
        gltf._read_doc(gltf._load(path), fast=False)
    with pytest.raises(mc.FormatError) as got:
        gltf.read_gltf(path)
    assert str(got.value) == str(ref.value)
    assert "accessor" in str(got.value) and ("element" in str(got.value) or got.value.key is not None)


def _packed(self: _Builder, data: np.ndarray, ct: int, typ: str, normalized: bool = False) -> int:
    """A tightly packed float accessor in buffer 0."""
    blob = self.blobs[0]
    blob.extend(b"\0" * (-len(blob) % 4))
    raw = data.astype("<f4").tobytes()
    self.views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(raw)})
    blob.extend(raw)
    self.accessors.append({"componentType": ct, "count": len(data), "type": typ, "bufferView": len(self.views) - 1})
    return len(self.accessors) - 1


def test_fast_path_reads_the_bundled_and_written_files(tmp_path: Path) -> None:
    """Files our writer makes (every interpolation it writes) and the test data take the fast path."""
    from conftest import DATA

    files = sorted(DATA.rglob("*.gl*"))
    t = np.arange(6) / 24.0
    clip = mc.Clip({"a.translation.x": mc.Curve([mc.Key(float(x), float(x) ** 2) for x in t]),
                    "a.scale.y": mc.Curve([mc.Key(float(x), 1.0, "constant") for x in t]),
                    "b.rotation": QuaternionCurve.of_arrays(t, _unit(np.random.default_rng(2), 6, F32))},
                   fps=24.0, time_unit="second")
    for ext in (".glb", ".gltf"):
        mc.io.write_any(clip, tmp_path / f"w{ext}")
        files.append(tmp_path / f"w{ext}")
    assert files
    for path in files:
        fast = gltf._read_fast(gltf._load(path))
        assert fast is not None, path
        assert_same_clips(fast, gltf._read_doc(gltf._load(path), per_key=True))


def test_all_of_arrays_equals_of_arrays_and_names_bad_keys_as_it() -> None:
    """QuaternionCurve.all_of_arrays (many channels checked at once) makes what of_arrays makes of
    each channel, and for a bad key raises of_arrays' (the constructor's) error."""
    rng = np.random.default_rng(7)
    n = rng.integers(1, 6, 12)
    ko = np.concatenate([[0], np.cumsum(n)])
    t = np.concatenate([np.cumsum(rng.integers(1, 4, k)) / 24.0 for k in n])
    q = _unit(rng, len(t), F32)
    kinds = rng.integers(0, 3, len(n))
    codes = np.repeat(kinds, n)
    tan = rng.normal(size=(len(t), 2, 4))
    given = kinds == 2
    got = QuaternionCurve.all_of_arrays(ko, t.copy(), q.copy(), codes, tan.copy(), given)
    for c, curve in enumerate(got):
        a, b = ko[c], ko[c + 1]
        name = ("constant", "linear", "cubic")[kinds[c]]
        want = QuaternionCurve.of_arrays(t[a:b], q[a:b], name, *((tan[a:b, 0], tan[a:b, 1]) if given[c] else ()))
        for x, y in zip(curve._arrays(), want._arrays(), strict=True):
            np.testing.assert_array_equal(x, y)
        assert curve.keys == want.keys and (curve.pre, curve.post, curve.meta) == (want.pre, want.post, want.meta)
    for what in ("order", "nan time", "norm", "nan q", "code", "tangent"):
        tt, qq, cc, tn = t.copy(), q.copy(), codes.copy(), tan.copy()
        c = int(np.flatnonzero((n > 1) & given)[0])
        k = int(ko[c]) + 1
        if what == "order":
            tt[k] = tt[k - 1]
        elif what == "nan time":
            tt[k] = np.nan
        elif what == "norm":
            qq[k] *= 1.01
        elif what == "nan q":
            qq[k, 2] = np.nan
        elif what == "code":
            cc[k] = 3
        else:
            tn[k, 1, 0] = np.inf
        names = [("constant", "linear", "cubic", "spline")[i] for i in cc[ko[c]:ko[c + 1]]]
        with pytest.raises(mc.FormatError) as ref:
            QuaternionCurve.of_arrays(tt[ko[c]:ko[c + 1]], qq[ko[c]:ko[c + 1]], names, tn[ko[c]:ko[c + 1], 0],
                                      tn[ko[c]:ko[c + 1], 1])
        with pytest.raises(mc.FormatError) as err:
            QuaternionCurve.all_of_arrays(ko, tt, qq, cc, tn, given)
        assert err.value.key == ref.value.key == 1 and err.value.field == ref.value.field, what
        assert err.value.message.split(",")[0].split(" ")[:2] == ref.value.message.split(",")[0].split(" ")[:2]


def test_all_of_arrays_makes_each_curves_columns_on_first_use() -> None:
    """A curve of all_of_arrays keeps the shared columns and its rows: its keys, columns and values
    are of_arrays' whether keys or columns are asked for first; tangents no channel gives are
    read-only zeros in no memory (no array the size of the keys is made, and paged in, on
    every read)."""
    rng = np.random.default_rng(11)
    n = np.array([3, 1, 4])
    ko = np.concatenate([[0], np.cumsum(n)])
    t = np.concatenate([np.cumsum(rng.integers(1, 4, k)) / 24.0 for k in n])
    q = _unit(rng, len(t), F32)
    codes = np.repeat([1, 0, 1], n)
    for first in ("keys", "columns", "values"):
        got = QuaternionCurve.all_of_arrays(ko, t, q, codes)
        for c, curve in enumerate(got):
            a, b = ko[c], ko[c + 1]
            want = QuaternionCurve.of_arrays(t[a:b], q[a:b], ("linear", "constant", "linear")[c])
            assert "_columns" not in curve.__dict__ and "keys" not in curve.__dict__
            if first == "keys":
                assert curve.keys == want.keys
            elif first == "values":
                times = np.linspace(t[a] - 1, t[b - 1] + 1, 41)
                np.testing.assert_array_equal(curve.evaluate(times), want.evaluate(times))
            cols = curve._arrays()
            for x, y in zip(cols, want._arrays(), strict=True):
                np.testing.assert_array_equal(x, y)
                assert not x.flags.writeable
            assert curve.keys == want.keys
            assert cols[3].strides[0] == cols[4].strides[0] == 0  # the zero tangents: one row, broadcast
            np.testing.assert_array_equal(curve.times, t[a:b])


def test_glb_binary_chunk_is_read_in_place(tmp_path: Path) -> None:
    """The GLB binary chunk is a view of the file's bytes (not a copy of them), and the clips read
    from it equal the reference's."""
    doc, blob = random_document(4, binary=True)
    path = write(doc, blob, tmp_path / "a.glb")
    loaded = gltf._load(path)
    assert isinstance(loaded.glb_bin, memoryview) and bytes(loaded.glb_bin[:len(blob)]) == blob
    assert isinstance(loaded.buffer(0, "buffers[0]"), memoryview)
    fast = gltf._read_fast(loaded)
    assert fast is not None
    assert_same_clips(fast, gltf._read_doc(gltf._load(path), per_key=True))


def one_input_document(seed: int, binary: bool) -> tuple[dict[str, Any], bytes]:
    """A document whose channels all share one input accessor, their outputs back to back in one
    buffer as our writer lays them (the layout of a baked skeleton): every path, each
    interpolation, float outputs, a few normalized rotations and weights."""
    rng = np.random.default_rng(seed)
    b = _Builder(rng)
    b.add = _packed.__get__(b)  # type: ignore[method-assign]
    n_nodes = int(rng.integers(3, 12))
    n = int(rng.integers(1, 9))
    t = (float(rng.integers(0, 30)) + np.cumsum(rng.integers(1, 5, n))) / 24.0
    inp = b.add(t.reshape(-1, 1), F32, "SCALAR")
    nodes: list[dict[str, Any]] = [{"name": f"j{i}"} if rng.random() < 0.8 else {} for i in range(n_nodes)]
    meshes: list[dict[str, Any]] = []
    samplers: list[dict[str, Any]] = []
    channels: list[dict[str, Any]] = []
    for node in range(n_nodes):
        for path in gltf.GLTF_PATHS:
            if rng.random() < 0.35:
                continue
            interp = str(rng.choice(["LINEAR", "LINEAR", "STEP", "CUBICSPLINE"]))
            mult = 3 if interp == "CUBICSPLINE" else 1
            if path == "rotation":
                q = _unit(rng, n, F32)
                vals = np.stack([rng.normal(size=(n, 4)), q, rng.normal(size=(n, 4))], axis=1).reshape(-1, 4) \
                    if mult == 3 else q
                out = b.add(vals, F32, "VEC4")
            elif path == "weights":
                k = int(rng.integers(1, 4))
                meshes.append({"primitives": [{"attributes": {}}], "weights": [0.0] * k})
                nodes[node]["mesh"] = len(meshes) - 1
                out = b.add(rng.random((n * mult * k, 1)), F32, "SCALAR")
            else:
                out = b.add(rng.normal(size=(n * mult, 3)), F32, "VEC3")
            samplers.append({"input": inp, "output": out, "interpolation": interp})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": list(range(n_nodes))}], "nodes": nodes,
           "meshes": meshes, "accessors": b.accessors, "bufferViews": b.views,
           "buffers": [{"byteLength": max(len(b.blobs[0]), 1)}],
           "animations": [{"name": "take", "samplers": samplers, "channels": channels}]}
    blob = bytes(b.blobs[0]) or b"\0"
    if not binary:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    return doc, blob


@pytest.mark.parametrize("seed", range(24))
def test_fast_path_equals_per_key_with_one_input_for_every_channel(seed: int, tmp_path: Path) -> None:
    """The bulk columns (times of one input repeated for every component, values and CUBICSPLINE
    tangents read component by component from each output's transposed view) equal the per-key
    reference's, in the file's channel order, for documents whose channels share one input."""
    doc, blob = one_input_document(seed, binary=seed % 2 == 1)
    path = write(doc, blob, tmp_path / ("a.glb" if seed % 2 else "a.gltf"))
    fast = gltf._read_fast(gltf._load(path))
    assert fast is not None
    want = gltf._read_doc(gltf._load(path), per_key=True)
    assert_same_clips(fast, want)
    clip = fast["take"]
    assert clip.channels and len(clip.channels) == len(want["take"].channels)
    curves = [c for c in clip.channels.values() if isinstance(c, mc.Curve)]
    if curves:
        table = curves[0].__dict__["_src"][0]
        assert all(c.__dict__["_src"] == (table, row) for row, c in enumerate(curves))  # one table, file order


def test_all_of_table_equals_of_table_for_every_row() -> None:
    """Curve.all_of_table (one prepared set of fields per distinct extras where every channel has
    the same settings, else per row) makes what of_table makes of each row."""
    from motioncurves.columns import KeyTable
    from motioncurves.extrapolation import Extrapolation

    rng = np.random.default_rng(5)
    n = rng.integers(1, 5, 9)
    arrays = [{"t": np.cumsum(rng.integers(1, 4, k)).astype(float), "v": rng.normal(size=k)} for k in n]
    meter, plain, deg = {"unit": "meter"}, {}, {"unit": "degree", "rotation_order": "XYZ", "meta": {"a": 1}}
    extras = [[meter, plain, deg][i % 3] for i in range(len(n))]
    for uniform in (True, False):
        chans = [dict(a, frames_per_unit=30.0) for a in arrays]
        if not uniform:
            chans[3]["weighted"] = False
            chans[5]["post"] = Extrapolation("cycle")
        table = KeyTable.of_arrays(chans)
        got = mc.Curve.all_of_table(table, extras)
        for row, (curve, ex) in enumerate(zip(got, extras, strict=True)):
            want = mc.Curve.of_table(table, row, unit=ex.get("unit"), rotation_order=ex.get("rotation_order"),
                                     meta=ex.get("meta"))
            assert curve.__dict__ == want.__dict__ and list(curve.__dict__) == list(want.__dict__)
            assert curve == want and curve.keys == want.keys
        assert [c.weighted for c in got].count(False) == (0 if uniform else 1)
    with pytest.raises(ValueError):
        mc.Curve.all_of_table(table, extras[:-1])

"""glTF 2.0 animations: import (``.gltf``, ``.glb``, embedded ``data:`` buffers) and export.

Import (:func:`read_gltf`) gives one :class:`~motioncurves.clip.Clip` per animation, keyed by the
animation's name (``animation<i>`` when it has none), in seconds with the sampler times unchanged.
Channels are named ``NODE.PATH.COMPONENT`` after the node's name (``node<i>`` when it has none,
``NAME[i]`` when several nodes share the name): ``Cube.translation.x``, ``Cube.scale.z``,
``Face.weights.3``; rotations are quaternion channels ``NODE.rotation`` (sampled as
``NODE.rotation.x`` ... ``.w``). Interpolation is the specification's:

* ``STEP`` -> keys ``constant`` (the previous key holds);
* ``LINEAR`` -> ``linear``; rotations slerp along the shortest path;
* ``CUBICSPLINE`` -> a cubic Hermite in t with the sampler's in/out tangents (per second) scaled
  by the interval: scalar components become an unweighted channel of ``bezier`` keys with
  ``free`` handles (-h_prev/3, -a h_prev/3) and (h_next/3, b h_next/3) (the end keys use their one
  adjacent interval); rotations become ``cubic`` quaternion keys (normalised after the Hermite);
* before the first key and after the last the values hold (``constant`` extrapolation).

Accessors are decoded per the specification: byteOffset and byteStride, normalized integers
(for rotations and weights), sparse substitution, accessors without a bufferView (zeros). Every
inconsistency (truncated files or buffers, accessors reaching past their bufferView, wrong counts or
types, times that do not increase, bad indices) raises :class:`~motioncurves.errors.FormatError`
naming the file and the place (animation, sampler, accessor, bufferView).

Export (:func:`write_gltf`) writes clips as animations into a new file, or into a copy of a
``base`` model whose nodes the channels name. Each target (node and path) becomes one sampler:

* the components' keys map exactly where they can: all ``constant`` -> ``STEP``, all ``linear``
  -> ``LINEAR``, ``linear`` mixed with Hermite ``bezier`` segments (unweighted, or weighted with
  handles a third of the interval) -> ``CUBICSPLINE`` with the handles' slopes as tangents; keys
  at different times per component are merged (exact for polynomial segments up to cubic);
* anything else (weighted Bezier, easing, step-next, dual values, constant mixed with other
  interpolations, B-splines above cubic) is resampled: Hermite nodes with the curve's own
  derivatives at the key times and every frame, refined until the error at check points is within
  ``tolerance``; value jumps become ramps one float32 step of the time wide (the narrowest a
  sampler holds; inside them the error is the jump); mixed rotations are resampled as slerp.

A clip read from BVH is written as its skeleton (:func:`motioncurves.io.bvh.skeleton_clip`):
nodes per joint and End Site with their offsets and children, joint rotations as quaternions
(slerp keys at the frames, more where slerp strays over the tolerance from the Euler angles as
read, which also measure the report's rotation error: :func:`_euler_sampler`). Any
clip may carry a node hierarchy in ``meta["gltf"]["skeleton"]`` (``nodes``: ``name``,
``translation``, ``children``; ``roots``); without a ``base`` model it becomes the new document's
nodes, with the channels' other nodes added at the root.

The returned report gives, per channel, the interpolation written, whether it is exact or
resampled, the key count and ``max_error``: the dense measure (:mod:`motioncurves.measure`) of the
written file read back with :func:`read_gltf` against the channel (float32 times and values
included, jump ramps and two periods of every extrapolation too; rotations as the angle in
radians) and ``at``, where it is largest; plus notes (what glTF cannot hold and how much it
costs: extrapolation, jumps, float32; components filled in from the base node). Files are
written atomically and pass the Khronos glTF validator.
"""

from __future__ import annotations

import base64
import binascii
import functools
import json
import math
import os
import re
import struct
import urllib.parse
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

import numpy as np

from ..clip import Clip
from ..curve import DEFAULT_ROTATION_ORDER, Curve
from ..errors import FormatError
from ..piecewise import POLY
from ..quaternion import QuaternionCurve, QuaternionKey, rotation_angle, slerp
from ._notes import Note, collecting, record
from .csv import read_bytes

__all__ = ["read_gltf", "write_gltf", "gltf_skeleton", "GLTF_PATHS"]

GLTF_PATHS = ("translation", "rotation", "scale", "weights")
INTERPOLATIONS = ("LINEAR", "STEP", "CUBICSPLINE")
COMPONENT_TYPES: dict[int, np.dtype[Any]] = {
    5120: np.dtype("<i1"),
    5121: np.dtype("<u1"),
    5122: np.dtype("<i2"),
    5123: np.dtype("<u2"),
    5125: np.dtype("<u4"),
    5126: np.dtype("<f4"),
}
TYPE_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
_NORM_DIV = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
_XYZ = ("x", "y", "z")
_PATH_TYPE = {"translation": "VEC3", "rotation": "VEC4", "scale": "VEC3", "weights": "SCALAR"}
_DEFAULTS = {"translation": (0.0, 0.0, 0.0), "scale": (1.0, 1.0, 1.0), "rotation": (0.0, 0.0, 0.0, 1.0)}
GLB_MAGIC = b"glTF"
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
FPS_CANDIDATES = (24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 120.0, 24000 / 1001, 30000 / 1001, 60000 / 1001)


# =================================================================================================
# the document: JSON, buffers, accessors
# =================================================================================================


def _int(x: Any, where: str, file: str, lo: int = 0) -> int:
    if isinstance(x, bool) or not isinstance(x, int) or x < lo:
        raise FormatError(f"{where} must be an integer >= {lo}, found {x!r}", file=file, field=where)
    return x


class _Json:
    """A glTF JSON object read as pygltflib's dataclass ``kind`` reads it (``GLTF2.from_json`` with
    ``infer_missing``): its fields as attributes, a missing one at pygltflib's default, nested
    objects and lists of objects read alike, on first use. (pygltflib's own decoder costs about
    a millisecond per accessor or sampler: most of the time of reading an animation.)"""

    __slots__ = ("_data", "_kind", "_where", "_file", "_cache")

    def __init__(self, data: Any, kind: type, where: str, file: str) -> None:
        if not isinstance(data, dict):
            raise FormatError(f"not a valid glTF document: {where or 'the document'} must be an object, "
                              f"found {type(data).__name__}", file=file, field=where or None)
        self._data, self._kind, self._where, self._file = data, kind, where, file
        self._cache: dict[str, Any] = {}

    def __getattr__(self, name: str) -> Any:
        cache = self._cache
        if name in cache:
            return cache[name]
        fields = _schema(self._kind)
        if name not in fields:
            raise AttributeError(name)
        default, nested, many = fields[name]
        if name not in self._data:
            value = default()
        else:
            value = self._data[name]
            where = f"{self._where}.{name}" if self._where else name
            if nested is not None and value is not None:
                if many:
                    if not isinstance(value, list):
                        raise FormatError(f"not a valid glTF document: {where} must be a list", file=self._file,
                                          field=where)
                    value = [_Json(x, nested, f"{where}[{i}]", self._file) for i, x in enumerate(value)]
                else:
                    value = _Json(value, nested, where, self._file)
        cache[name] = value
        return value


_SCHEMAS: dict[type, dict[str, tuple[Any, type | None, bool]]] = {}


def _same(x: Any) -> Any:
    return x


def _schema(kind: type) -> dict[str, tuple[Any, type | None, bool]]:
    """pygltflib's fields of a dataclass: name -> (default factory, nested dataclass, list of it)."""
    if kind not in _SCHEMAS:
        import dataclasses
        import typing

        hints = typing.get_type_hints(kind)
        out: dict[str, tuple[Any, type | None, bool]] = {}
        for f in dataclasses.fields(kind):
            if f.default is not dataclasses.MISSING:
                default: Any = functools.partial(_same, f.default)
            elif f.default_factory is not dataclasses.MISSING:
                default = f.default_factory
            else:
                default = functools.partial(_same, None)
            hint = hints.get(f.name)
            many = typing.get_origin(hint) in (list, typing.List)  # noqa: UP006
            args = [a for a in typing.get_args(hint) if a is not type(None)] if hint is not None else []
            inner = args[0] if args else hint
            if many and args:
                inner = args[0]
            nested = inner if dataclasses.is_dataclass(inner) and isinstance(inner, type) else None
            out[f.name] = (default, nested, many)
        _SCHEMAS[kind] = out
    return _SCHEMAS[kind]


class _Doc:
    """A loaded glTF: the document (read as pygltflib's dataclasses), the raw JSON and the buffers' bytes."""

    def __init__(self, raw: bytes, file: str, base_dir: Path) -> None:
        from ..errors import require

        GLTF2 = require("pygltflib", "gltf", "reading glTF").GLTF2

        self.file = file
        self.base_dir = base_dir
        self.glb_bin: bytes | memoryview | None = None
        self.binary = raw[:4] == GLB_MAGIC
        text = self._split_glb(raw) if self.binary else raw
        if text.startswith(b"\xef\xbb\xbf"):
            text = text[3:]
        try:
            decoded = text.decode("utf-8")
        except UnicodeDecodeError as e:
            raise FormatError(
                f"the JSON is not UTF-8 (byte {e.start}); not a glTF file?", file=file
            ) from None
        if not decoded.strip():
            raise FormatError("the file is empty", file=file)
        try:
            self.json = json.loads(decoded)
        except json.JSONDecodeError as e:
            raise FormatError(
                f"not valid JSON: {e.msg.removesuffix(' at')} at line {e.lineno}, column {e.colno} (truncated?)",
                file=file,
            ) from None
        except RecursionError:
            raise FormatError("not valid JSON: nested too deeply", file=file) from None
        if not isinstance(self.json, dict):
            raise FormatError("not a glTF document: the JSON is not an object", file=file)
        asset = self.json.get("asset")
        version = asset.get("version") if isinstance(asset, dict) else None
        if not isinstance(version, str):
            raise FormatError(
                "not a glTF 2.0 document: asset.version is missing", file=file, field="asset.version"
            )
        if not version.startswith("2."):
            raise FormatError(
                f"glTF version {version!r} is not supported (2.x is)", file=file, field="asset.version"
            )
        self.gltf: Any = _Json(self.json, GLTF2, "", file)
        self._buffers: dict[int, bytes | memoryview] = {}
        self._accessors: dict[int, np.ndarray] = {}

    # -- container ------------------------------------------------------------------------------
    def _split_glb(self, raw: bytes) -> bytes:
        f = self.file
        if len(raw) < 20:
            raise FormatError(f"truncated GLB: {len(raw)} bytes, not even a header and a chunk", file=f)
        _, version, length = struct.unpack_from("<4sII", raw, 0)
        if version != 2:
            raise FormatError(
                f"GLB header: container version {version} is not supported (2 is)", file=f)
        if length > len(raw):
            raise FormatError(
                f"truncated GLB: its header declares {length} bytes, the file has {len(raw)}", file=f)
        pos = 12
        json_chunk: bytes | None = None
        view = memoryview(raw)  # the binary chunk is read in place (no copy of its bytes)
        index = 0
        while pos < length:
            if pos + 8 > length:
                raise FormatError(
                    f"truncated GLB: chunk {index} header at byte {pos} is cut off",
                    file=f,
                    field=f"chunk {index}",
                )
            clen, ctype = struct.unpack_from("<II", raw, pos)
            start, end = pos + 8, pos + 8 + clen
            if end > length:
                raise FormatError(
                    f"truncated GLB: chunk {index} declares {clen} bytes, only {length - start} remain",
                    file=f,
                    field=f"chunk {index}",
                )
            if index == 0 and ctype != CHUNK_JSON:
                raise FormatError("GLB: the first chunk is not JSON", file=f, field="chunk 0")
            if ctype == CHUNK_JSON and index == 0:
                json_chunk = raw[start:end]
            elif ctype == CHUNK_BIN and index == 1:
                self.glb_bin = view[start:end]
            pos = end + (-clen % 4 if ctype not in (CHUNK_JSON, CHUNK_BIN) else 0)
            index += 1
        if json_chunk is None:
            raise FormatError("GLB holds no JSON chunk", file=f, field="chunk 0")
        return json_chunk.rstrip(b" \x00")

    # -- buffers --------------------------------------------------------------------------------
    def buffer(self, i: int, where: str) -> bytes | memoryview:
        if i in self._buffers:
            return self._buffers[i]
        bufs = self.gltf.buffers or []
        if not 0 <= i < len(bufs):
            raise FormatError(
                f"{where}: buffer {i} does not exist ({len(bufs)} buffers)", file=self.file, field=where
            )
        b = bufs[i]
        declared = _int(b.byteLength, f"buffers[{i}].byteLength", self.file, 1)
        uri = b.uri
        label = f"buffer {i}"
        if uri is None:
            if i != 0 or self.glb_bin is None:
                raise FormatError(
                    f"buffer {i} has no uri and the file has no GLB binary chunk",
                    file=self.file,
                    field=f"buffers[{i}]",
                )
            data = self.glb_bin
            label += " (GLB binary chunk)"
        elif uri.startswith("data:"):
            head, comma, payload = uri.partition(",")
            if not comma or ";base64" not in head:
                raise FormatError(
                    f"buffer {i}: a data URI must be base64 encoded",
                    file=self.file,
                    field=f"buffers[{i}].uri",
                )
            try:
                data = base64.b64decode(payload, validate=True)
            except (binascii.Error, ValueError):
                raise FormatError(
                    f"buffer {i}: the base64 data URI is corrupt (truncated?)",
                    file=self.file,
                    field=f"buffers[{i}].uri",
                ) from None
            label += " (data URI)"
        else:
            if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", uri):
                raise FormatError(
                    f"buffer {i}: external URI {uri!r} is not a relative file path",
                    file=self.file,
                    field=f"buffers[{i}].uri",
                )
            p = self.base_dir / urllib.parse.unquote(uri)
            try:
                data = p.read_bytes()
            except OSError as e:
                raise FormatError(
                    f"buffer {i}: cannot read {uri!r}: {e.strerror or e}",
                    file=self.file,
                    field=f"buffers[{i}].uri",
                ) from None
            label += f" ({uri!r})"
        if len(data) < declared:
            raise FormatError(
                f"{label} holds {len(data)} bytes but its byteLength is {declared} (truncated?)",
                file=self.file,
                field=f"buffers[{i}]",
            )
        data = data[:declared]
        self._buffers[i] = data
        return data

    def view(self, i: int, where: str) -> tuple[bytes | memoryview, int, int, int | None]:
        """(buffer bytes, byteOffset, byteLength, byteStride) of bufferView ``i``."""
        views = self.gltf.bufferViews or []
        if not 0 <= i < len(views):
            raise FormatError(
                f"{where}: bufferView {i} does not exist ({len(views)} bufferViews)",
                file=self.file,
                field=where,
            )
        v = views[i]
        w = f"bufferViews[{i}]"
        buf = self.buffer(_int(v.buffer, f"{w}.buffer", self.file), w)
        off = _int(v.byteOffset or 0, f"{w}.byteOffset", self.file)
        length = _int(v.byteLength, f"{w}.byteLength", self.file, 1)
        stride = v.byteStride
        if stride is not None:
            stride = _int(stride, f"{w}.byteStride", self.file, 4)
        if off + length > len(buf):
            raise FormatError(
                f"bufferView {i} (bytes {off}..{off + length}) reaches past the end of buffer "
                f"{v.buffer} ({len(buf)} bytes)",
                file=self.file,
                field=w,
            )
        return buf, off, length, stride

    # -- accessors ------------------------------------------------------------------------------
    def accessor(self, i: int, where: str) -> np.ndarray:
        """Accessor ``i`` as float64 of shape (count, components), normalized and sparse applied."""
        if i in self._accessors:
            return self._accessors[i]
        accs = self.gltf.accessors or []
        f = self.file
        if not isinstance(i, int) or not 0 <= i < len(accs):
            raise FormatError(
                f"{where}: accessor {i!r} does not exist ({len(accs)} accessors)", file=f, field=where
            )
        a = accs[i]
        w = f"accessors[{i}]"
        ct = a.componentType
        if ct not in COMPONENT_TYPES:
            raise FormatError(
                f"accessor {i}: unknown componentType {ct!r}", file=f, field=f"{w}.componentType"
            )
        if a.type not in TYPE_SIZES:
            raise FormatError(f"accessor {i}: unknown type {a.type!r}", file=f, field=f"{w}.type")
        count = _int(a.count, f"{w}.count", f, 1)
        nc = TYPE_SIZES[a.type]
        dt = COMPONENT_TYPES[ct]
        if a.type.startswith("MAT"):
            raise FormatError(
                f"accessor {i}: matrix accessors are not animation data", file=f, field=f"{w}.type"
            )
        if a.bufferView is None:
            data = np.zeros((count, nc), dt)
        else:
            buf, voff, vlen, stride = self.view(_int(a.bufferView, f"{w}.bufferView", f), f"{w}.bufferView")
            aoff = _int(a.byteOffset or 0, f"{w}.byteOffset", f)
            elem = dt.itemsize * nc
            step = stride or elem
            need = aoff + step * (count - 1) + elem
            if need > vlen:
                raise FormatError(
                    f"accessor {i}: {count} elements of {elem} bytes (stride {step}) from offset "
                    f"{aoff} need {need} bytes, bufferView {a.bufferView} holds {vlen} "
                    "(wrong count or truncated buffer)",
                    file=f,
                    field=w,
                )
            if aoff % dt.itemsize or (voff + aoff) % dt.itemsize:
                raise FormatError(
                    f"accessor {i}: byteOffset {aoff} is not a multiple of the component size {dt.itemsize}",
                    file=f,
                    field=f"{w}.byteOffset",
                )
            data = np.ndarray(
                (count, nc), dt, buffer=buf, offset=voff + aoff, strides=(step, dt.itemsize)
            ).copy()
        if a.sparse is not None and a.sparse.count:
            data = self._sparse(i, a, data, nc, dt)
        out = data.astype(np.float64)
        if a.normalized:
            if ct not in _NORM_DIV:
                raise FormatError(
                    f"accessor {i}: normalized is only valid for byte and short components",
                    file=f,
                    field=f"{w}.normalized",
                )
            out = out / _NORM_DIV[ct]
            if ct in (5120, 5122):
                out = np.maximum(out, -1.0)
        bad = np.argwhere(~np.isfinite(out))
        if len(bad):
            raise FormatError(f"accessor {i}: element {bad[0][0]} is not a finite number", file=f, field=w)
        self._accessors[i] = out
        return out

    def _sparse(self, i: int, a: Any, data: np.ndarray, nc: int, dt: np.dtype[Any]) -> np.ndarray:
        f = self.file
        w = f"accessors[{i}].sparse"
        sp = a.sparse
        n = _int(sp.count, f"{w}.count", f, 1)
        if n > len(data):
            raise FormatError(
                f"accessor {i}: sparse count {n} exceeds the accessor count {len(data)}",
                file=f,
                field=f"{w}.count",
            )
        ict = sp.indices.componentType
        if ict not in (5121, 5123, 5125):
            raise FormatError(
                f"accessor {i}: sparse indices componentType {ict!r} must be an unsigned int type",
                file=f,
                field=f"{w}.indices.componentType",
            )
        idt = COMPONENT_TYPES[ict]
        parts = []
        for what, dtype, width in (("indices", idt, 1), ("values", dt, nc)):
            obj = getattr(sp, what)
            buf, voff, vlen, _ = self.view(_int(obj.bufferView, f"{w}.{what}.bufferView", f), f"{w}.{what}")
            off = _int(obj.byteOffset or 0, f"{w}.{what}.byteOffset", f)
            need = off + n * width * dtype.itemsize
            if need > vlen:
                raise FormatError(
                    f"accessor {i}: sparse {what} need {need} bytes, bufferView {obj.bufferView} "
                    f"holds {vlen}",
                    file=f,
                    field=f"{w}.{what}",
                )
            parts.append(np.frombuffer(buf, dtype, n * width, voff + off).reshape(n, width))
        idx = parts[0][:, 0].astype(np.int64)
        if np.any(idx >= len(data)) or np.any(np.diff(idx) <= 0):
            raise FormatError(
                f"accessor {i}: sparse indices must strictly increase and stay below {len(data)}",
                file=f,
                field=f"{w}.indices",
            )
        data = data.copy()
        data[idx] = parts[1]
        return data

    # -- names ----------------------------------------------------------------------------------
    def node_labels(self) -> list[str]:
        return _labels([n.name for n in self.gltf.nodes or []])

    def morph_targets(self, node: int) -> int | None:
        nodes = self.gltf.nodes or []
        mesh_i = nodes[node].mesh
        meshes = self.gltf.meshes or []
        if mesh_i is None or not isinstance(mesh_i, int) or not 0 <= mesh_i < len(meshes):
            return None
        prims = meshes[mesh_i].primitives or []
        if prims and prims[0].targets:
            return len(prims[0].targets)
        weights = meshes[mesh_i].weights
        return len(weights) if weights else None


def _labels(names: list[Any]) -> list[str]:
    """Node labels as channels name them: the name, ``node<i>`` without one, ``NAME[i]`` where names repeat."""
    named = [n if isinstance(n, str) and n else None for n in names]
    counts: dict[str, int] = {}
    for n in named:
        if n is not None:
            counts[n] = counts.get(n, 0) + 1
    return [
        f"node{i}" if n is None else (f"{n}[{i}]" if counts[n] > 1 else n) for i, n in enumerate(named)
    ]


def _load(path: str | os.PathLike[str]) -> _Doc:
    raw = read_bytes(path)
    if not raw:
        raise FormatError("the file is empty", file=str(path))
    return _Doc(raw, str(path), Path(path).parent)


# =================================================================================================
# reading
# =================================================================================================


def _guess_fps(times: list[np.ndarray]) -> float | None:
    if not times:
        return None
    t = np.concatenate(times)
    for fps in FPS_CANDIDATES:
        x = t * fps
        if np.all(np.abs(x - np.round(x)) < 2e-3):
            return fps
    return None


def _scalar_specs(t: np.ndarray, vals: np.ndarray, interp: str, unit: str | None) -> list[dict[str, Any]]:
    """The key columns of one curve per column of ``vals`` (n keys, W columns; for CUBICSPLINE
    (n, 3, W)), for :func:`motioncurves.columns.curves`."""
    if interp in ("STEP", "LINEAR"):
        kind = "constant" if interp == "STEP" else "linear"
        return [{"t": t, "v": vals[:, c], "interp": kind, "tangent": "vector", "unit": unit}
                for c in range(vals.shape[1])]
    n = len(t)
    h = np.diff(t)
    h_prev = np.concatenate([h[:1], h]) if n > 1 else np.ones(1)
    h_next = np.concatenate([h, h[-1:]]) if n > 1 else np.ones(1)
    din, dout = -h_prev / 3.0, h_next / 3.0
    return [{"t": t, "v": vals[:, 1, c], "interp": "bezier", "tangent": "free",
             "in": np.stack([din, vals[:, 0, c] * din], axis=1),
             "out": np.stack([dout, vals[:, 2, c] * dout], axis=1), "weighted": False, "unit": unit}
            for c in range(vals.shape[2])]


def _curve_per_key(spec: Mapping[str, Any]) -> Curve:
    """The curve of one :func:`_scalar_specs` channel made key by key (the reference path)."""
    from ..keys import Key

    t, v = spec["t"].tolist(), spec["v"].tolist()
    if spec["interp"] == "bezier":
        ins, outs = spec["in"].tolist(), spec["out"].tolist()
        keys = [Key(a, b, "bezier", "free", tuple(c), tuple(d)) for a, b, c, d in zip(t, v, ins, outs, strict=True)]
    else:
        keys = [Key(a, b, spec["interp"], "vector") for a, b in zip(t, v, strict=True)]
    return Curve(keys, weighted=spec.get("weighted", True), unit=spec["unit"],
                 frames_per_unit=spec["frames_per_unit"])


def _rotation_curve(t: np.ndarray, vals: np.ndarray, interp: str, per_key: bool = False) -> QuaternionCurve:
    """One rotation channel: its key columns (:meth:`QuaternionCurve.of_arrays`, no key
    objects), or (``per_key``, the reference) a :class:`QuaternionKey` per key."""
    if not per_key:
        if interp == "CUBICSPLINE":
            return QuaternionCurve.of_arrays(t, vals[:, 1], "cubic", in_tangent=vals[:, 0], out_tangent=vals[:, 2])
        return QuaternionCurve.of_arrays(t, vals, "constant" if interp == "STEP" else "linear")
    tl = t.tolist()
    if interp == "CUBICSPLINE":
        rows = zip(tl, vals[:, 1].tolist(), vals[:, 0].tolist(), vals[:, 2].tolist(), strict=True)
        keys = tuple(QuaternionKey(tk, q, "cubic", a, b) for tk, q, a, b in rows)
    else:
        kind = "constant" if interp == "STEP" else "linear"
        keys = tuple(QuaternionKey(tk, q, kind) for tk, q in zip(tl, vals.tolist(), strict=True))
    return QuaternionCurve(keys)


def _read_animation(doc: _Doc, ai: int, labels: list[str], name: str, per_key: bool = False) -> Clip:
    f = doc.file
    anim = doc.gltf.animations[ai]
    samplers = anim.samplers or []
    channels: dict[str, Any] = {}
    seen: dict[tuple[int, str], int] = {}
    all_times: list[np.ndarray] = []
    skipped: list[tuple[int, bool]] = []  # (channel index, whether it targets no node)
    nodes_meta: dict[str, int] = {}
    specs: list[dict[str, Any]] = []  # the scalar channels, built together after the loop
    spec_names: list[str] = []
    spec_where: list[tuple[Any, int, str]] = []
    for ci, ch in enumerate(anim.channels or []):
        where = f"animations[{ai}].channels[{ci}]"
        tgt = ch.target
        if tgt is None:
            raise FormatError(f"animation {name!r} channel {ci} has no target", file=f, field=where)
        path = tgt.path
        if tgt.node is None or path == "pointer":
            skipped.append((ci, tgt.node is None))
            continue
        node = _int(tgt.node, f"{where}.target.node", f)
        if node >= len(doc.gltf.nodes or []):
            raise FormatError(
                f"animation {name!r} channel {ci} targets node {node}, which does not exist",
                file=f,
                field=f"{where}.target.node",
            )
        if path not in GLTF_PATHS:
            raise FormatError(
                f"animation {name!r} channel {ci}: unknown target path {path!r}; expected one of "
                f"{', '.join(GLTF_PATHS)}",
                file=f,
                field=f"{where}.target.path",
            )
        if (node, path) in seen:
            raise FormatError(
                f"animation {name!r} channels {seen[(node, path)]} and {ci} both target node {node} {path}",
                file=f,
                field=where,
            )
        seen[(node, path)] = ci
        si = ch.sampler
        if not isinstance(si, int) or not 0 <= si < len(samplers):
            raise FormatError(
                f"animation {name!r} channel {ci}: sampler {si!r} does not exist",
                file=f,
                field=f"{where}.sampler",
            )
        s = samplers[si]
        sw = f"animations[{ai}].samplers[{si}]"
        interp = s.interpolation or "LINEAR"
        if interp not in INTERPOLATIONS:
            raise FormatError(
                f"animation {name!r} sampler {si}: unknown interpolation {interp!r}",
                file=f,
                field=f"{sw}.interpolation",
            )
        acc_in = (
            doc.gltf.accessors[s.input]
            if isinstance(s.input, int) and 0 <= s.input < len(doc.gltf.accessors or [])
            else None
        )
        t2 = doc.accessor(s.input, f"{sw}.input")
        if acc_in is None or acc_in.type != "SCALAR" or acc_in.componentType != 5126:
            raise FormatError(
                f"accessor {s.input} (input of animation {name!r} sampler {si}) must be SCALAR float times",
                file=f,
                field=f"{sw}.input",
            )
        t = t2[:, 0]
        d = np.diff(t)
        bad = np.flatnonzero(d <= 0)
        if len(bad):
            k = int(bad[0]) + 1
            raise FormatError(
                f"accessor {s.input} (input of animation {name!r} sampler {si}): times must strictly "
                f"increase; element {k} ({float(t[k])!r}) follows {float(t[k - 1])!r}",
                file=f,
                field=f"{sw}.input",
            )
        if not isinstance(s.output, int) or not 0 <= s.output < len(doc.gltf.accessors or []):
            doc.accessor(s.output, f"{sw}.output")  # raises: no such accessor
        acc_out = doc.gltf.accessors[s.output]
        need_type = _PATH_TYPE[path]
        if acc_out.type != need_type:
            raise FormatError(
                f"accessor {s.output} (output of animation {name!r} sampler {si}, {path}) must be "
                f"{need_type}, found {acc_out.type}",
                file=f,
                field=f"{sw}.output",
            )
        if path in ("rotation", "weights") and acc_out.componentType != 5126 and not acc_out.normalized:
            raise FormatError(
                f"accessor {s.output} ({path} output of animation {name!r} sampler {si}) must be float "
                "or normalized integers",
                file=f,
                field=f"{sw}.output",
            )
        out = doc.accessor(s.output, f"{sw}.output")
        mult = 3 if interp == "CUBICSPLINE" else 1
        n = len(t)
        if path == "weights":
            targets = doc.morph_targets(node)
            if targets is None:
                if len(out) % (n * mult):
                    raise FormatError(
                        f"accessor {s.output} (weights output of animation {name!r} sampler {si}): "
                        f"count {len(out)} is not a multiple of {n * mult} keys",
                        file=f,
                        field=f"{sw}.output",
                    )
                targets = len(out) // (n * mult)
            width = targets
            expected = n * mult * targets
            detail = f"{n} keys{' x 3 (CUBICSPLINE)' if mult == 3 else ''} x {targets} morph targets"
        else:
            width = TYPE_SIZES[need_type]
            expected = n * mult
            detail = f"{n} keys{' x 3 (CUBICSPLINE)' if mult == 3 else ''}"
        if len(out) != expected:
            raise FormatError(
                f"accessor {s.output} (output of animation {name!r} sampler {si}): count {len(out)}, "
                f"expected {expected} = {detail} from input accessor {s.input}",
                file=f,
                field=f"{sw}.output",
            )
        vals = out.reshape(n, mult, width) if mult == 3 else out.reshape(n, width)
        label = labels[node]
        nodes_meta[label] = node
        all_times.append(t)
        try:
            if path == "rotation":
                channels[f"{label}.rotation"] = _rotation_curve(t, vals, interp, per_key)
            else:
                comps = _XYZ if path != "weights" else tuple(str(j) for j in range(width))
                unit = "meter" if path == "translation" else None
                for comp, spec in zip(comps, _scalar_specs(t, vals, interp, unit), strict=True):
                    key = f"{label}.{path}.{comp}"
                    channels[key] = None  # (its place in the clip)
                    specs.append(spec)
                    spec_names.append(key)
                    spec_where.append((s.output, si, sw))
        except FormatError as e:
            raise FormatError(
                f"accessor {s.output} (output of animation {name!r} sampler {si}): {e.message}",
                file=f,
                key=e.key,
                field=f"{sw}.output",
            ) from None
    extras = getattr(anim, "extras", None)
    given = extras.get("fps") if isinstance(extras, dict) else None  # written where keys fall between frames
    ok = isinstance(given, (int, float)) and not isinstance(given, bool) and math.isfinite(given) and given > 0
    fps = float(cast(float, given)) if ok else _guess_fps(all_times)
    for spec in specs:
        spec["frames_per_unit"] = fps or 24.0  # a second-time clip's easing periods are in frames
    try:
        from .. import columns

        if per_key:  # the reference: a Key object per key, each curve checked alone
            for key, spec in zip(spec_names, specs, strict=True):
                try:
                    channels[key] = _curve_per_key(spec)
                except FormatError as e:
                    raise e.within(channel=key) from None
        else:
            channels.update(zip(spec_names, columns.curves(specs, spec_names), strict=True))
    except FormatError as e:
        out_acc, si, sw = spec_where[spec_names.index(e.channel)] if e.channel in spec_names else (None, -1, "")
        raise FormatError(
            f"accessor {out_acc} (output of animation {name!r} sampler {si}): {e.message}",
            file=f,
            key=e.key,
            field=f"{sw}.output",
        ) from None
    meta: dict[str, Any] = {
        "source": {"format": "gltf", "file": Path(f).name},
        "gltf": {"animation": ai, "name": name, "nodes": nodes_meta, "skeleton": _skeleton_meta(doc, labels)},
    }
    parts = _scene_parts({k: getattr(doc.gltf, k, None) for k in SCENE_PARTS})
    if parts:
        meta["gltf"]["scene_parts"] = parts
    if skipped:
        meta["gltf"]["skipped"] = [f"channel {ci} ({'no node' if no_node else 'KHR_animation_pointer'})"
                                   for ci, no_node in skipped]  # (the notes' short form)
    clip = Clip(channels, fps=fps or 24.0, time_unit="second", meta=meta)
    record(_skip(f, name, ai, ci, no_node) for ci, no_node in skipped)
    return clip


#: what a glTF document holds besides nodes and animations, counted in ``meta["gltf"]["scene_parts"]``
#: (a write without ``base`` does not carry them, and says so)
SCENE_PARTS = ("meshes", "skins", "materials", "textures", "images", "cameras")


def _scene_parts(js: Mapping[str, Any]) -> dict[str, int]:
    """How many of each :data:`SCENE_PARTS` a document holds (the non-zero counts)."""
    out = {}
    for k in SCENE_PARTS:
        v = js.get(k)
        if isinstance(v, list) and v:
            out[k] = len(v)
    return out


def _scene_parts_note(clips: Mapping[str, Clip]) -> str | None:
    """The note of a write without ``base`` whose source document held meshes, skins, materials ...:
    what is not carried, and how to keep it."""
    for c in clips.values():
        meta = c.meta if isinstance(c.meta, Mapping) else {}
        g = meta.get("gltf")
        parts = g.get("scene_parts") if isinstance(g, Mapping) else None
        if not isinstance(parts, Mapping) or not parts:
            continue
        said = ", ".join(f"{n} {k if n != 1 else k[:-2] if k.endswith('hes') else k[:-1]}"
                         for k, n in parts.items() if isinstance(n, int))
        src = meta.get("source")
        name = src.get("file") if isinstance(src, Mapping) and isinstance(src.get("file"), str) else None
        return (f"not carried from {name or 'the source'}: {said} (written without a base model, the file holds "
                f"the node tree and the animation only; --base {name or 'SOURCE'}, base= in Python, writes into "
                "the source model and keeps them)")
    return None


def _skeleton_meta(doc: _Doc, labels: list[str]) -> dict[str, Any]:
    """The document's node tree as ``meta["gltf"]["skeleton"]``: every node's label, rest transform
    (``translation``/``rotation``/``scale``, or ``matrix``) and children, and the scene's roots, so
    that writing the clip without a ``base`` keeps the hierarchy the animation moves."""
    nodes = []
    for i, n in enumerate(doc.gltf.nodes or []):
        node: dict[str, Any] = {"name": labels[i], "children": [labels[c] for c in (n.children or [])
                                                                 if isinstance(c, int) and 0 <= c < len(labels)]}
        for attr in ("translation", "rotation", "scale", "matrix"):
            v = getattr(n, attr, None)
            if isinstance(v, list) and all(isinstance(x, (int, float)) and math.isfinite(x) for x in v):
                node[attr] = [float(x) for x in v]
        if isinstance(n.extras, dict) and n.extras:
            node["extras"] = n.extras
        nodes.append(node)
    scenes = doc.gltf.scenes or []
    si = doc.gltf.scene if isinstance(doc.gltf.scene, int) and 0 <= doc.gltf.scene < len(scenes) else 0
    top = (scenes[si].nodes or []) if scenes else []
    roots = [labels[r] for r in top if isinstance(r, int) and 0 <= r < len(labels)]
    return {"nodes": nodes, "roots": roots}


def gltf_skeleton(path: str | os.PathLike[str]) -> dict[str, Any]:
    r"""The node tree of a glTF file, as a clip's ``meta["gltf"]["skeleton"]`` holds it.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.gltf`` or ``.glb`` file.

    Returns
    -------
    dict
        ``nodes`` (each with its label as :func:`read_gltf` names channels, its rest transform where
        given and its ``children``) and ``roots`` (the scene's root nodes).

    Raises
    ------
    FormatError
        For a file that cannot be read or is not valid; the one-line message names the file and
        the place.

    Notes
    -----
    Node labels are the node's name, ``node<i>`` without one, ``NAME[i]`` where names repeat, so
    that they match the channel names; :func:`write_gltf` writes such a tree as the document's nodes
    and the 3-D preview draws it.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.gltf import read_gltf, write_gltf
    >>> clip = mc.Clip({"Cube.translation.x": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])})
    >>> report = write_gltf(clip, "cube.gltf")
    >>> from motioncurves.io.gltf import gltf_skeleton
    >>> gltf_skeleton("cube.gltf")
    {'nodes': [{'name': 'Cube', 'children': []}], 'roots': ['Cube']}
    """
    doc = _load(path)
    return _skeleton_meta(doc, doc.node_labels())


def read_gltf(path: str | os.PathLike[str]) -> dict[str, Clip]:
    r"""Every animation of a glTF 2.0 file (``.gltf`` or ``.glb``) as a clip, keyed by name.

    Parameters
    ----------
    path : str or os.PathLike
        The file (embedded ``data:`` buffers, external ``.bin`` files and GLB chunks are read).

    Returns
    -------
    dict of str to Clip
        One clip per animation (``animation<i>`` for an unnamed one), in seconds, with channels
        ``NODE.translation.x``, ``NODE.scale.z``, ``NODE.weights.K`` and quaternion channels
        ``NODE.rotation``.

    Raises
    ------
    FormatError
        For a file that cannot be read or is not valid; the one-line message names the file and
        the place.

    Notes
    -----
    ``STEP`` becomes ``constant`` keys, ``LINEAR`` ``linear`` (rotations slerp along the shortest
    path) and ``CUBICSPLINE`` the cubic Hermite in :math:`t` with the sampler's tangents scaled by
    the interval: ``free`` handles :math:`(-h_{i-1}/3, -a_i h_{i-1}/3)` and :math:`(h_i/3, b_i h_i/3)`
    of an unweighted channel (rotations: ``cubic`` quaternion keys, normalised). Values hold outside
    the keys, as the specification says. Accessors are decoded per the specification (strides,
    normalized integers, sparse substitution).

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.gltf import read_gltf, write_gltf
    >>> clip = mc.Clip({"Cube.translation.x": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])})
    >>> report = write_gltf(clip, "cube.gltf")
    >>> read_gltf("cube.gltf")
    {'animation': Clip(3 channels, fps=24, time_unit='second')}
    """
    doc = _load(path)
    return _read_doc(doc)


#: why a channel is not read (``gltf.channel-not-read``): it targets no node, or a KHR_animation_pointer
_SKIP_WHY = {True: "it targets no node (an extension's target, KHR_animation_pointer's: a material, camera or light "
                   "property), which motioncurves does not read",
             False: "a KHR_animation_pointer target (a material, camera or light property), which motioncurves "
                    "does not read"}


def _skip(file: str, name: str, ai: int, ci: int, no_node: bool) -> Note:
    """The note of animation ``ai``'s channel ``ci``, not read."""
    return Note("gltf.channel-not-read", f"animation {name!r} channel {ci} not read: {_SKIP_WHY[no_node]}",
                file=file, field=f"animations[{ai}].channels[{ci}].target")


def _read_doc(doc: _Doc, per_key: bool = False, fast: bool = True) -> dict[str, Clip]:
    """Every animation of a loaded document: by :func:`_read_fast` where it reads the document
    (``fast``), else channel by channel (the scalar channels of an animation checked together in
    one key table; ``per_key``, the reference: a Key or QuaternionKey object per key)."""
    if fast and not per_key:
        with collecting() as notes:  # (kept only where the fast path reads the document)
            got = _read_fast(doc)
        if got is not None:
            record(notes)
            return got
    labels = doc.node_labels()
    clips: dict[str, Clip] = {}
    try:
        for ai, anim in enumerate(doc.gltf.animations or []):
            name = anim.name if isinstance(anim.name, str) and anim.name else f"animation{ai}"
            if name in clips:
                name = f"{name}[{ai}]"
            clips[name] = _read_animation(doc, ai, labels, name, per_key)
    except FormatError:
        raise
    except (ValueError, TypeError, KeyError, IndexError, AttributeError) as e:
        raise FormatError(f"malformed glTF: {type(e).__name__}: {e}", file=doc.file) from None
    return clips


# -- the fast path: every channel of a document read in array operations --------------------------

_TYPE_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
_PATH_WIDTH = (3, 4, 3, 1)  # GLTF_PATHS order; weights: the morph targets
_CUBIC = INTERPOLATIONS.index("CUBICSPLINE")
_PATH_INDEX = {p: i for i, p in enumerate(GLTF_PATHS)}
_INTERP_INDEX = {p: i for i, p in enumerate(INTERPOLATIONS)}


_DICT_ONLY = {dict}


class _NotFast(Exception):
    """Part of the document is outside what :func:`_read_fast` reads: the reference path reads it."""


def _objects(x: Mapping[str, Any], name: str) -> list[dict[str, Any]]:
    """``x[name]`` read as a list of glTF objects as :class:`_Json` reads it (missing or null:
    empty); anything else is left to the reference path."""
    v = x.get(name)
    if v is None:
        return []
    if type(v) is not list or (v and set(map(type, v)) != _DICT_ONLY):
        raise _NotFast
    return v


def _uint(x: Any, lo: int = 0) -> int:
    """``x`` where :func:`_int` accepts it, else left to the reference path."""
    if type(x) is not int or x < lo:
        raise _NotFast
    return x


def _read_fast(doc: _Doc) -> dict[str, Clip] | None:
    """:func:`_read_doc` in array operations: every sampler accessor of the document decoded by
    one gather per buffer and component type, every scalar channel of an animation in one key
    table (checked by :func:`motioncurves.columns.check`, no Key objects), every rotation channel
    from the same columns (:meth:`QuaternionCurve.all_of_arrays`). The result equals the
    reference's bit for bit. None where the document holds anything the reference would refuse
    or that this path does not read (then the reference reads it and names the problem)."""
    try:
        return _fast_doc(doc)
    except (_NotFast, FormatError, ValueError, TypeError, KeyError, IndexError, AttributeError, OverflowError):
        return None


def _accessors_bulk(doc: _Doc, idx: list[int], accs: list[dict[str, Any]]) -> list[np.ndarray]:
    """Accessors ``idx`` as (count, components) arrays whose float64 values are those
    :meth:`_Doc.accessor` decodes: views of the buffer's bytes in their component type (no copy;
    the key columns are made from them by one concatenation to float64 each, and checked finite
    there), normalized integers scaled as the reference scales them, sparse accessors and ones
    without a bufferView decoded by :meth:`_Doc.accessor`. (One pass, a few dictionary look-ups
    and one array view per accessor: it runs once per accessor of a document; ``accs``: the
    document's accessors, as :func:`_objects` reads them.)"""
    views = _objects(doc.json, "bufferViews")
    n_views = len(views)
    placed: dict[int, tuple[bytes | memoryview, int, int, Any]] = {}  # bufferView: buffer, offset, length, stride
    buffers: dict[Any, bytes | memoryview] = {}
    out: list[np.ndarray] = []
    append = out.append
    for i in idx:
        a = accs[i]
        get = a.get
        ct, bv, typ, count = get("componentType"), get("bufferView"), get("type"), get("count")
        nc = _TYPE_WIDTH.get(typ, 0) if type(typ) is str else 0
        dt = COMPONENT_TYPES.get(ct) if type(ct) is int else None
        norm = bool(get("normalized", False))
        if type(count) is not int or count < 1:
            raise _NotFast
        if (not nc or dt is None or get("sparse") is not None or type(bv) is not int or not 0 <= bv < n_views
                or (norm and ct not in _NORM_DIV)):
            got = doc.accessor(i, f"accessors[{i}]")  # the reference decode, or its error
            if got.shape != (count, nc):
                raise _NotFast
            append(got)
            continue
        where = placed.get(bv)
        if where is None:
            v = views[bv]
            b = v.get("buffer")
            buf = buffers.get(b) if type(b) is int else None
            if buf is None:
                buf = buffers[b] = doc.buffer(_uint(b), f"bufferViews[{bv}]")
            voff, vlen = v.get("byteOffset") or 0, v.get("byteLength")
            if type(voff) is not int or type(vlen) is not int or voff < 0 or vlen < 1 or voff + vlen > len(buf):
                raise _NotFast
            where = placed[bv] = (buf, voff, vlen, v.get("byteStride"))
        buf, voff, vlen, stride = where
        isz = dt.itemsize
        elem = isz * nc
        step = elem if stride is None else _uint(stride, 4)
        aoff = get("byteOffset") or 0
        if (type(aoff) is not int or aoff < 0 or aoff + step * (count - 1) + elem > vlen or (voff + aoff) % isz
                or aoff % isz):
            raise _NotFast
        if step == elem:
            arr = np.ndarray((count, nc), dt, buf, voff + aoff)
        else:
            arr = np.ndarray((count, nc), dt, buffer=buf, offset=voff + aoff, strides=(step, isz))
        if norm:  # normalized integers, as the reference scales them
            arr = arr.astype(np.float64) / _NORM_DIV[cast(int, ct)]
            if ct in (5120, 5122):
                arr = np.maximum(arr, -1.0)
        append(arr)
    return out


def _skeleton_fast(js: Mapping[str, Any], nodes: list[dict[str, Any]], labels: list[str]) -> dict[str, Any]:
    """:func:`_skeleton_meta` read from the JSON itself."""
    out = []
    n_labels = len(labels)
    for i, n in enumerate(nodes):
        if not n or (len(n) == 1 and "name" in n):  # a node of a name alone (as most of a skeleton's)
            out.append({"name": labels[i], "children": []})
            continue
        node: dict[str, Any] = {"name": labels[i], "children": [labels[c] for c in (n.get("children") or [])
                                                                 if isinstance(c, int) and 0 <= c < n_labels]}
        for attr in ("translation", "rotation", "scale", "matrix"):
            v = n.get(attr)
            if isinstance(v, list) and all(isinstance(x, (int, float)) and math.isfinite(x) for x in v):
                node[attr] = [float(x) for x in v]
        extras = n.get("extras")
        if isinstance(extras, dict) and extras:
            node["extras"] = extras
        out.append(node)
    scenes = _objects(js, "scenes")
    scene = js.get("scene")
    si = scene if isinstance(scene, int) and 0 <= scene < len(scenes) else 0
    top = (scenes[si].get("nodes") or []) if scenes else []
    return {"nodes": out, "roots": [labels[r] for r in top if isinstance(r, int) and 0 <= r < n_labels]}


def _fast_doc(doc: _Doc) -> dict[str, Clip]:
    js = doc.json
    nodes = _objects(js, "nodes")
    labels = _labels([n.get("name") for n in nodes])
    n_acc = None
    accs: list[dict[str, Any]] = []
    plan = []  # per animation: (name, ai, anim, skipped, channel records)
    used: dict[int, None] = {}
    names_seen: set[str] = set()
    for ai, anim in enumerate(_objects(js, "animations")):
        name = anim.get("name")
        name = name if isinstance(name, str) and name else f"animation{ai}"
        if name in names_seen:
            name = f"{name}[{ai}]"
        names_seen.add(name)
        samplers = _objects(anim, "samplers")
        skipped: list[tuple[int, bool]] = []  # (channel index, whether it targets no node)
        recs: list[tuple[int, int, int, int, int]] = []  # node, path, interpolation, input, output
        seen: set[tuple[int, int]] = set()
        n_nodes, n_samplers = len(nodes), len(samplers)
        for ci, ch in enumerate(_objects(anim, "channels")):
            tgt = ch.get("target")
            if type(tgt) is not dict:
                raise _NotFast
            node, path = tgt.get("node"), tgt.get("path")
            if node is None or path == "pointer":
                skipped.append((ci, node is None))
                continue
            p = _PATH_INDEX.get(path) if type(path) is str else None
            if type(node) is not int or not 0 <= node < n_nodes or p is None:
                raise _NotFast
            si = ch.get("sampler")
            if (node, p) in seen or type(si) is not int or not 0 <= si < n_samplers:
                raise _NotFast
            seen.add((node, p))
            s = samplers[si]
            interp = s.get("interpolation") or "LINEAR"
            ii = _INTERP_INDEX.get(interp) if type(interp) is str else None
            if ii is None:
                raise _NotFast
            if n_acc is None:
                accs = _objects(js, "accessors")
                n_acc = len(accs)
            inp, outp = s.get("input"), s.get("output")
            if type(inp) is not int or type(outp) is not int or not (0 <= inp < n_acc and 0 <= outp < n_acc):
                raise _NotFast
            used[inp] = used[outp] = None
            recs.append((node, p, ii, inp, outp))
        plan.append((name, ai, anim, skipped, recs))
    idx = list(used)
    acc: dict[int, np.ndarray] = {}
    is_time: dict[int, bool] = {}
    float_or_norm: dict[int, bool] = {}
    if idx:
        acc = dict(zip(idx, _accessors_bulk(doc, idx, accs), strict=True))
        is_time = {i: accs[i].get("type") == "SCALAR" and accs[i].get("componentType") == 5126 for i in idx}
        float_or_norm = {i: accs[i].get("componentType") == 5126 or bool(accs[i].get("normalized")) for i in idx}
    return {name: _fast_animation(doc, ai, name, anim, skipped, recs, labels, nodes, acc, is_time, float_or_norm)
            for name, ai, anim, skipped, recs in plan}


def _fast_animation(doc: _Doc, ai: int, name: str, anim: Mapping[str, Any], skipped: list[tuple[int, bool]],
                    recs: list[tuple[int, int, int, int, int]], labels: list[str], nodes: list[dict[str, Any]],
                    acc: Mapping[int, np.ndarray], is_time: Mapping[int, bool],
                    float_or_norm: Mapping[int, bool]) -> Clip:
    """One animation's clip from its channel records and the decoded accessors."""
    from .. import columns
    from ..columns import INTERP_CODE, TANGENT_CODE, KeyTable

    channels: dict[str, Any] = {}
    nodes_meta: dict[str, int] = {}
    fps = _fps_of(anim.get("extras"), None) if not recs else None
    if recs:
        rot_p, w_p = GLTF_PATHS.index("rotation"), GLTF_PATHS.index("weights")
        # each channel's values (keys, components), a view of its output accessor (the middle of
        # the 3 slots of a CUBICSPLINE key); the 3 slots (keys, 3, components) of a CUBICSPLINE one
        vals: list[np.ndarray] = []
        slots: dict[int, np.ndarray] = {}
        widths: list[int] = []
        for j, (node, path, interp, inp, outp) in enumerate(recs):
            o_acc = acc[outp]
            n = len(acc[inp])
            mult = 3 if interp == _CUBIC else 1
            if path == w_p:
                targets = doc.morph_targets(node)
                if targets is None:
                    if len(o_acc) % (n * mult):
                        raise _NotFast
                    targets = len(o_acc) // (n * mult)
                width, expected, nc = targets, n * mult * targets, 1
            else:
                width = nc = _PATH_WIDTH[path]
                expected = n * mult
            if (not is_time[inp] or o_acc.shape != (expected, nc)
                    or (path in (rot_p, w_p) and not float_or_norm[outp])):
                raise _NotFast
            if mult == 3:
                slots[j] = o_acc.reshape(n, 3, width)
                vals.append(slots[j][:, 1])
            else:
                vals.append(o_acc if nc == width else o_acc.reshape(n, width))
            widths.append(width)
            nodes_meta[labels[node]] = node
        # times strictly increasing within every input accessor used
        in_order = list(dict.fromkeys(r[3] for r in recs))
        distinct = [acc[i][:, 0] for i in in_order]
        tv = _f64(distinct)
        if not np.isfinite(tv).all():
            raise _NotFast
        if len(tv) > 1:
            ok = tv[1:] > tv[:-1]
            if len(distinct) > 1:
                ok[np.cumsum([len(t) for t in distinct[:-1]], dtype=np.int64) - 1] = True  # an accessor's first time
            if not ok.all():
                raise _NotFast
        fps = _fps_of(anim.get("extras"), tv)
        # each channel's times as float64, slices of the one conversion above
        if len(distinct) == 1:
            inputs = [tv] * len(recs)
        else:
            bounds = np.cumsum([0] + [len(t) for t in distinct]).tolist()
            t64 = {i: tv[bounds[k]:bounds[k + 1]] for k, i in enumerate(in_order)}
            inputs = [t64[r[3]] for r in recs]
        path_a = np.array([r[1] for r in recs], np.int64)
        interp_a = np.array([r[2] for r in recs], np.int64)
        rot = path_a == rot_p
        rot_curves: list[Any] = []
        if rot.any():
            rc = np.flatnonzero(rot).tolist()
            cub = interp_a[rc] == _CUBIC
            rn = np.array([len(inputs[j]) for j in rc], np.int64)
            rko = np.zeros(len(rc) + 1, np.int64)
            np.cumsum(rn, out=rko[1:])
            rt = _f64([inputs[j] for j in rc])
            q = _f64([vals[j] for j in rc])
            tangents = None
            if cub.any():
                tangents = np.zeros((len(rt), 2, 4))
                for j, a, b in zip(rc, rko[:-1].tolist(), rko[1:].tolist(), strict=True):
                    if interp_a[j] == _CUBIC:
                        tangents[a:b] = slots[j][:, ::2]
                if not np.isfinite(tangents).all():
                    raise _NotFast
            if not np.isfinite(q).all():
                raise _NotFast
            codes = np.repeat(np.array([1, 0, 2])[interp_a[rc]], rn)  # LINEAR, STEP, CUBICSPLINE: QUAT_INTERPS
            rot_curves = QuaternionCurve.all_of_arrays(rko, rt, q, codes, tangents, cub)
        # scalar channels: one per component of every other channel, in (channel, component) order;
        # each column made by one concatenation of whole channels ((components, keys) views: a
        # transpose, no per-component slice; the times: the input's array once per component)
        nr = np.flatnonzero(~rot).tolist()
        scalar_curves: list[Any] = []
        scalar_names: list[str] = []
        if nr:
            w_nr = [widths[j] for j in nr]
            n_nr = [len(inputs[j]) for j in nr]
            C = sum(w_nr)
            cn = np.repeat(np.array(n_nr, np.int64), w_nr)
            ko = np.zeros(C + 1, np.int64)
            np.cumsum(cn, out=ko[1:])
            K = int(ko[-1])
            kj = [w * n for w, n in zip(w_nr, n_nr, strict=True)]  # each channel's keys, all components
            cubic_ch = interp_a[nr] == _CUBIC
            cubic_c = np.repeat(cubic_ch, w_nr)
            t_pieces: list[np.ndarray] = []
            for j, w in zip(nr, w_nr, strict=True):
                t_pieces += [inputs[j]] * w
            t = _f64(t_pieces)
            v = _f64_flat([vals[j].T for j in nr])
            if not np.isfinite(v).all():
                raise _NotFast
            # no key gives handles: one read-only row of NaN for every key, in no memory
            hin = hout = columns._no_handles(K)
            if cubic_ch.any():
                hin, hout = np.full((K, 2), np.nan), np.full((K, 2), np.nan)
                ck = np.repeat(cubic_ch, kj)
                cub_j = [j for j, cc in zip(nr, cubic_ch.tolist(), strict=True) if cc]
                a = _f64_flat([slots[j][:, 0].T for j in cub_j])
                b = _f64_flat([slots[j][:, 2].T for j in cub_j])
                if not (np.isfinite(a).all() and np.isfinite(b).all()):
                    raise _NotFast
                d = t[1:] - t[:-1]
                h_prev = np.concatenate([[np.nan], d])
                h_next = np.concatenate([d, [np.nan]])
                first_k = np.zeros(K, bool)
                first_k[ko[:-1]] = True
                last_k = np.zeros(K, bool)
                last_k[ko[1:] - 1] = True
                h_prev, h_next = np.where(first_k, h_next, h_prev), np.where(last_k, h_prev, h_next)
                single = first_k & last_k
                h_prev[single] = h_next[single] = 1.0
                din, dout = -h_prev[ck] / 3.0, h_next[ck] / 3.0
                hin[ck, 0], hin[ck, 1] = din, a * din
                hout[ck, 0], hout[ck, 1] = dout, b * dout
            icode = np.array([INTERP_CODE["linear"], INTERP_CODE["constant"], INTERP_CODE["bezier"]], np.int8)
            tcode = np.where(cubic_ch, TANGENT_CODE["free"], TANGENT_CODE["vector"]).astype(np.int8)
            tk = np.repeat(tcode, kj)
            table = KeyTable(
                key_offsets=ko, t=t, v=v, vin=v, interp=np.repeat(icode[interp_a[nr]], kj), m_in=tk, m_out=tk,
                hin=hin, hout=hout, weighted=~cubic_c, smoothing=np.ones(C, np.int8),
                anti_regression=np.zeros(C, np.int8), pre=(columns._HOLD,) * C, post=(columns._HOLD,) * C,
                frames_per_unit=np.full(C, fps or 24.0))
            meter: dict[str, Any] = {"unit": "meter"}
            plain: dict[str, Any] = {}
            extras_c: list[dict[str, Any]] = []
            for j, w in zip(nr, w_nr, strict=True):
                node, path = recs[j][0], recs[j][1]
                prefix = f"{labels[node]}.{GLTF_PATHS[path]}."
                scalar_names += [prefix + x for x in (_XYZ if path != w_p else map(str, range(w)))]
                extras_c += [meter if path == 0 else plain] * w
            # (no columns.check: every rule it tests holds already, checked above: times finite and
            # strictly increasing per input, values and tangents finite, at least one key; handles
            # only on CUBICSPLINE keys, in (-h/3, ...) and out (h/3, ...) with h > 0, finite)
            scalar_curves = Curve.all_of_table(table, extras_c)
        # the clip's channels in the file's order
        if not rot_curves:
            channels = dict(zip(scalar_names, scalar_curves, strict=True))
        else:
            it_s = iter(zip(scalar_names, scalar_curves, strict=True))
            it_r = iter(rot_curves)
            for (node, path, *_), w in zip(recs, widths, strict=True):
                if path == rot_p:
                    channels[f"{labels[node]}.rotation"] = next(it_r)
                else:
                    for _ in range(w):
                        key, curve = next(it_s)
                        channels[key] = curve
    meta: dict[str, Any] = {
        "source": {"format": "gltf", "file": os.path.basename(doc.file)},
        "gltf": {"animation": ai, "name": name, "nodes": nodes_meta,
                 "skeleton": _skeleton_fast(doc.json, nodes, labels)},
    }
    parts = _scene_parts(doc.json)
    if parts:
        meta["gltf"]["scene_parts"] = parts
    if skipped:
        meta["gltf"]["skipped"] = [f"channel {ci} ({'no node' if no_node else 'KHR_animation_pointer'})"
                                   for ci, no_node in skipped]  # (the notes' short form)
    # (names: node labels, never empty; every curve's frames_per_unit is the table's fps or 24.0)
    clip = Clip._of_checked(channels, fps=fps or 24.0, time_unit="second", meta=meta)
    record(_skip(doc.file, name, ai, ci, no_node) for ci, no_node in skipped)
    return clip


def _f64(parts: list[np.ndarray]) -> np.ndarray:
    """The arrays' values as float64, one after the other (one pass)."""
    return np.concatenate(parts, dtype=np.float64)


def _f64_flat(parts: list[np.ndarray]) -> np.ndarray:
    """The arrays' values as float64, each read in C order (a (components, keys) transposed view:
    component by component), one after the other (one pass)."""
    return np.concatenate(parts, axis=None, dtype=np.float64)


def _fps_of(extras: Any, times: np.ndarray | None) -> float | None:
    """The animation's ``extras.fps`` where valid, else the rate its key times fall on."""
    given = extras.get("fps") if isinstance(extras, dict) else None
    ok = isinstance(given, (int, float)) and not isinstance(given, bool) and math.isfinite(given) and given > 0
    return float(cast(float, given)) if ok else _guess_fps([] if times is None else [times])


# =================================================================================================
# writing
# =================================================================================================


@dataclass
class _Sampler:
    """One output sampler: times in seconds, values (n, W) or (n, 3, W) for CUBICSPLINE."""

    interpolation: str
    times: np.ndarray
    values: np.ndarray
    method: str  # "exact" or "resampled"
    notes: list[str] = field(default_factory=list)
    ramps: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))


def _f32(x: np.ndarray) -> np.ndarray:
    return np.asarray(x, dtype=np.float64).astype(np.float32).astype(np.float64)


def _slope(h: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore", invalid="ignore"):
        s = h[:, 1] / h[:, 0]
    return np.where(h[:, 0] != 0, s, 0.0)


def _exact_from_keys(curves: list[Curve | None], defaults: list[float], scale: float) -> _Sampler | None:
    """STEP / LINEAR / CUBICSPLINE straight from the keys, when all components share key times."""
    present = [c for c in curves if c is not None]
    if not present or not all(isinstance(c, Curve) for c in present):
        return None
    t = present[0].times
    if any(len(c.keys) != len(t) or not np.array_equal(c.times, t) for c in present):
        return None
    for c in present:
        if any(k.v_in is not None and k.v_in != k.v for k in c.keys):
            return None
    n = len(t)
    interps = {k.interp for c in present for k in c.keys[:-1]} if n > 1 else {"linear"}
    w = len(curves)
    if interps <= {"constant"} or interps <= {"linear"}:
        vals = np.empty((n, w))
        for j, cj in enumerate(curves):
            vals[:, j] = cj.values if cj is not None else defaults[j]
        return _Sampler("STEP" if "constant" in interps else "LINEAR", t / scale, vals, "exact")
    if not interps <= {"linear", "bezier"}:
        return None
    vals3 = np.zeros((n, 3, w))
    for j, cj in enumerate(curves):
        if cj is None:
            vals3[:, 1, j] = defaults[j]
            continue
        c = cj
        hin, hout = c.handles
        h = np.diff(t)
        lin = np.array([k.interp == "linear" for k in c.keys[:-1]])
        if c.weighted:
            # a weighted bezier segment is a Hermite in t only with both handles a third of the interval
            third = np.abs(hout[:-1, 0] / h - 1 / 3) <= 1e-12
            third &= np.abs(-hin[1:, 0] / h - 1 / 3) <= 1e-12
            if not np.all(third | lin):
                return None
        elif np.any(
            ((hout[:-1, 0] == 0) & (hout[:-1, 1] != 0) | (hin[1:, 0] == 0) & (hin[1:, 1] != 0)) & ~lin
        ):
            return None
        a = _slope(hin)
        b = _slope(hout)
        chord = np.diff(c.values) / h
        b[:-1] = np.where(lin, chord, b[:-1])
        a[1:] = np.where(lin, chord, a[1:])
        vals3[:, 0, j] = a
        vals3[:, 1, j] = c.values
        vals3[:, 2, j] = b
    vals3[:, [0, 2], :] *= scale  # per time unit -> per second
    return _Sampler("CUBICSPLINE", t / scale, vals3, "exact")


def _limits(
    curves: list[Any], defaults: list[float], tt: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Left and right limits of the values and first derivatives of every component at ``tt``."""
    w = len(curves)
    vr = np.empty((len(tt), w))
    dr = np.zeros((len(tt), w))
    for j, c in enumerate(curves):
        if c is None:
            vr[:, j] = defaults[j]
            continue
        p = c.piecewise
        vr[:, j] = np.asarray(p(tt), dtype=float)
        dr[:, j] = np.asarray(p(tt, 1), dtype=float)
    vl, dl = vr.copy(), dr.copy()
    for j, c in enumerate(curves):
        if c is None:
            continue
        p = c.piecewise
        t0, t1 = p.domain
        inside = (tt > t0) & (tt <= t1)
        if inside.any():
            vl[inside, j] = p.one_sided(tt[inside], 0, "left")
            dl[inside, j] = p.one_sided(tt[inside], 1, "left")
        start = tt == t0
        if start.any():
            before = np.array([t0 - max(1.0, abs(t0))])
            vl[start, j] = float(np.asarray(p(before), dtype=float)[0]) if p.pre.mode != 0 else p.pre.value
            dl[start, j] = float(np.asarray(p(before, 1), dtype=float)[0])
    return vl, vr, dl, dr


def _merged_poly(curves: list[Any], defaults: list[float], scale: float) -> _Sampler | None:
    """Exact sampler on the union of the components' breakpoints (polynomial segments up to cubic)."""
    present = [c for c in curves if c is not None]
    pws = [c.piecewise for c in present]
    if any(
        p.knot_values is not None
        or np.any(p.kinds != POLY)
        or p.degree > 3
        or p.pre.mode != 0
        or p.post.mode != 0
        for p in pws
    ):
        return None
    tt = np.unique(np.concatenate([p.breaks for p in pws]))
    deg = max(p.degree for p in pws)
    vl, vr, dl, dr = _limits(curves, defaults, tt)
    scale_v = max(1.0, float(np.max(np.abs(vr))))
    jumps = np.max(np.abs(vl - vr)) > 1e-12 * scale_v
    if jumps and (deg > 0 or abs(vl[0] - vr[0]).max() > 1e-12 * scale_v):
        return None
    if deg == 0:
        return _Sampler("STEP", tt / scale, vr, "exact")
    if deg == 1:
        return _Sampler("LINEAR", tt / scale, vr, "exact")
    vals3 = np.stack([dl * scale, vr, dr * scale], axis=1)
    vals3[0, 0] = vals3[0, 2]
    vals3[-1, 2] = vals3[-1, 0]
    return _Sampler("CUBICSPLINE", tt / scale, vals3, "exact")


def _eval_components(curves: list[Any], defaults: list[float], t: np.ndarray, d: int) -> np.ndarray:
    out = np.empty((len(t), len(curves)))
    for j, c in enumerate(curves):
        if c is None:
            out[:, j] = defaults[j] if d == 0 else 0.0
        else:
            out[:, j] = np.asarray(c.piecewise(t, d), dtype=float).reshape(-1)
    return out


def _hermite(
    t0: np.ndarray,
    t1: np.ndarray,
    v0: np.ndarray,
    v1: np.ndarray,
    m0: np.ndarray,
    m1: np.ndarray,
    t: np.ndarray,
) -> np.ndarray:
    h = (t1 - t0)[:, None]
    u = ((t - t0) / (t1 - t0))[:, None]
    u2, u3 = u * u, u * u * u
    return cast(np.ndarray, (
        (2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * h * m0 + (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * h * m1
    ))


def _grid(lo: float, hi: float, per: float) -> np.ndarray:
    """Whole frames within [lo, hi] in the clip's time unit (``per`` frames per time unit)."""
    f0, f1 = math.ceil(lo * per), math.floor(hi * per)
    if f1 - f0 > 2_000_000:
        return np.zeros(0)
    return np.arange(f0, f1 + 1, dtype=float) / per


def _ramp_starts(t: np.ndarray, scale: float) -> np.ndarray:
    """Where the ramp that stands for a jump at ``t`` (clip time units) starts: one float32 step of
    the time in seconds (glTF's time type) before the jump's own float32 time, the narrowest ramp
    a glTF sampler can hold."""
    t32 = (np.asarray(t, dtype=float) / scale).astype(np.float32)
    return cast(np.ndarray, np.nextafter(t32, np.float32(-np.inf)).astype(np.float64) * scale)


def _breaks_of(c: Any) -> np.ndarray:
    if isinstance(c, (QuaternionCurve, Curve)):
        return c.times
    return np.asarray(c.piecewise.breaks, dtype=float)


def _in_ramps(t: np.ndarray, ramps: np.ndarray) -> np.ndarray:
    if not len(ramps):
        return np.zeros(len(t), bool)
    order = np.argsort(ramps[:, 0])
    r = ramps[order]
    i = np.searchsorted(r[:, 0], t, side="right") - 1
    ok = i >= 0
    ic = np.clip(i, 0, None)
    return cast(np.ndarray, ok & (t > r[ic, 0]) & (t < r[ic, 1]))


def _refine(nodes: np.ndarray, ramps: np.ndarray, tol: float, err_of: Any, notes: list[str],
            scale: float) -> np.ndarray:
    """Split the intervals whose error at 7 check points exceeds ``tol`` until none does (or until
    an interval is one float32 step of the time in seconds, glTF's time type, wide)."""
    us = np.linspace(0, 1, 9)[1:-1]
    for _ in range(48):
        t0, t1 = nodes[:-1], nodes[1:]
        err = err_of(nodes, us)
        err[_in_ramps(0.5 * (t0 + t1), ramps)] = 0.0
        bad = err > tol
        if not bad.any():
            return nodes
        a, b = t0[bad], t1[bad]
        split = 0.5 * (a + b)
        s32, a32, b32 = _f32(split / scale), _f32(a / scale), _f32(b / scale)
        split = split[(s32 > a32) & (s32 < b32)]
        if len(nodes) + len(split) > 200_000 or not len(split):
            break
        nodes = np.unique(np.concatenate([nodes, split]))
    notes.append(f"resampling stopped at {len(nodes)} keys before reaching the tolerance {tol:g}")
    return nodes


def _fit_scalar(curves: list[Any], defaults: list[float], scale: float, per: float, tol: float) -> _Sampler:
    """Hermite resampling: nodes at breaks and frames, refined where the error exceeds ``tol``."""
    present = [c for c in curves if c is not None]
    br = np.unique(np.concatenate([_breaks_of(c) for c in present]))
    vl, vr, _, _ = _limits(curves, defaults, br)
    jump = np.max(np.abs(vl - vr), axis=1) > tol
    jump[0] = False  # before the first key glTF holds the first value
    ramps = np.stack([_ramp_starts(br[jump], scale), br[jump]], axis=1)
    nodes = np.unique(np.concatenate([br, _grid(float(br[0]), float(br[-1]), per), ramps[:, 0]]))

    def tangents(nodes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        v = _eval_components(curves, defaults, nodes, 0)
        m = _eval_components(curves, defaults, nodes, 1)
        bad = ~np.isfinite(m)
        if bad.any():  # a vertical tangent (x'(u) = 0 inside a segment): the chord through the neighbours
            i, j = np.nonzero(bad)
            lo, hi = np.maximum(i - 1, 0), np.minimum(i + 1, len(nodes) - 1)
            m[i, j] = (v[hi, j] - v[lo, j]) / (nodes[hi] - nodes[lo])
        a, b = m.copy(), m.copy()
        idx = np.flatnonzero(np.isin(nodes[:-1], ramps[:, 0]))
        chord = (v[idx + 1] - v[idx]) / (nodes[idx + 1] - nodes[idx])[:, None]
        b[idx] = chord
        a[idx + 1] = chord
        return v, a, b

    def err_of(nodes: np.ndarray, us: np.ndarray) -> np.ndarray:
        v, a, b = tangents(nodes)
        t0, t1 = nodes[:-1], nodes[1:]
        rep = np.repeat(np.arange(len(t0)), len(us))
        tc = (t0[:, None] + (t1 - t0)[:, None] * us[None, :]).ravel()
        approx = _hermite(t0[rep], t1[rep], v[:-1][rep], v[1:][rep], b[:-1][rep], a[1:][rep], tc)
        true = _eval_components(curves, defaults, tc, 0)
        return cast(np.ndarray, np.max(np.abs(approx - true), axis=1).reshape(len(t0), len(us)).max(axis=1))

    notes: list[str] = []
    nodes = _refine(nodes, ramps, tol, err_of, notes, scale)
    v, a, b = tangents(nodes)
    if len(ramps):
        notes.append(_ramp_note(len(ramps), "value", ramps, scale))
    vals3 = np.stack([a * scale, v, b * scale], axis=1)
    return _Sampler("CUBICSPLINE", nodes / scale, vals3, "resampled", notes, ramps / scale)


def _ramp_note(n: int, what: str, ramps: np.ndarray, scale: float) -> str:
    widest = float(np.max(ramps[:, 1] - ramps[:, 0])) / scale if len(ramps) else 0.0
    return (f"{n} {what} jump(s) written as ramps one float32 step of the time wide (up to {widest:.3g} s): a "
            "glTF sampler that is not STEP holds no jump, and its times are float32 seconds")


def _quat_dist(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Component distance between rotations, sign invariant (q and -q are the same rotation)."""
    return cast(np.ndarray, np.minimum(np.max(np.abs(p - q), axis=-1), np.max(np.abs(p + q), axis=-1)))


def _rotation_sampler(c: QuaternionCurve, scale: float, per: float, tol: float) -> _Sampler:
    t = c.times
    n = len(t)
    q = np.array([k.q for k in c.keys])
    interps = {k.interp for k in c.keys[:-1]} if n > 1 else {"linear"}
    if interps == {"constant"}:
        return _Sampler("STEP", t / scale, q, "exact")
    if interps == {"linear"}:
        return _Sampler("LINEAR", t / scale, q, "exact")
    if interps == {"cubic"}:
        vals = np.zeros((n, 3, 4))
        vals[:, 1] = q
        vals[:, 0] = [k.in_tangent or (0.0, 0.0, 0.0, 0.0) for k in c.keys]
        vals[:, 2] = [k.out_tangent or (0.0, 0.0, 0.0, 0.0) for k in c.keys]
        vals[:, [0, 2]] *= scale
        return _Sampler("CUBICSPLINE", t / scale, vals, "exact")
    # mixed interpolations: resample as slerp; constant segments jump at their end key
    held = np.array([k.interp == "constant" for k in c.keys[:-1]])
    jumps = t[1:][held & (_quat_dist(q[:-1], q[1:]) > tol)]
    ramps = np.stack([_ramp_starts(jumps, scale), jumps], axis=1)
    nodes = np.unique(np.concatenate([t, _grid(float(t[0]), float(t[-1]), per), ramps[:, 0]]))

    def err_of(nodes: np.ndarray, us: np.ndarray) -> np.ndarray:
        v = c.evaluate(nodes).T
        t0, t1 = nodes[:-1], nodes[1:]
        rep = np.repeat(np.arange(len(t0)), len(us))
        tc = (t0[:, None] + (t1 - t0)[:, None] * us[None, :]).ravel()
        approx = slerp(v[:-1][rep], v[1:][rep], np.tile(us, len(t0)))
        return cast(np.ndarray, rotation_angle(approx, c.evaluate(tc).T).reshape(len(t0), len(us)).max(axis=1))

    notes = [f"mixed interpolations ({', '.join(sorted(interps))}) resampled as LINEAR"]
    nodes = _refine(nodes, ramps, tol, err_of, notes, scale)
    if len(ramps):
        notes.append(_ramp_note(len(ramps), "rotation", ramps, scale))
    return _Sampler("LINEAR", nodes / scale, c.evaluate(nodes).T, "resampled", notes, ramps / scale)


def _euler_reference(curves: list[Any], order: str, degrees: bool = True) -> Any:
    """The rotation of three Euler channels as read (each evaluated as it is, then composed in
    ``order``: :func:`motioncurves.quaternion.euler_to_quaternion`), a callable ``t -> (n, 4)``."""
    from ..quaternion import euler_to_quaternion

    def ref(t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, float).ravel()
        a = np.stack([np.zeros_like(t) if c is None else np.asarray(c(t), float).ravel() for c in curves], 1)
        return euler_to_quaternion(a, order, degrees=degrees)

    return ref


def _bvh_euler(clip: Clip) -> dict[str, tuple[list[Any], str]]:
    """Per glTF rotation channel (``JOINT.rotation``) of a clip read from BVH: the joint's rotation
    channels as read, in the order the file lists them, and that order (``R = R_0 R_1 R_2``)."""
    meta = clip.meta if isinstance(clip.meta, Mapping) else {}
    joints = meta["bvh"]["joints"]
    out: dict[str, tuple[list[Any], str]] = {}
    for j in joints:
        rot = [c for c in j["channels"] if str(c).endswith("rotation")]
        names = [f"{j['name']}.{c}" for c in rot]
        if rot and all(n in clip.channels for n in names):
            out[f"{j['name']}.rotation"] = ([clip.channels[n] for n in names], "".join(c[0] for c in rot))
    return out


def _euler_sampler(curves: list[Any], order: str, scale: float, per: float, tol: float) -> _Sampler:
    r"""A LINEAR (slerp) rotation sampler that follows Euler channels *as read* within ``tol``.

    Each channel is evaluated as it is (BVH's: linear in the angle between frames), the three
    composed into the rotation :math:`R(t) = R_{o_0}(a_0(t))\,R_{o_1}(a_1(t))\,R_{o_2}(a_2(t))`.
    Keys at the channels' breaks and frames, placed at their float32 times in seconds (glTF's time
    type: the key's rotation is that of the instant the reader puts it at), signs made continuous;
    an interval whose slerp is more than half ``tol`` (radians) from :math:`R` at 7 check points is split
    (:func:`_refine`). Where an angle wraps between two frames (179 to -179 degrees read as a
    sweep of 358 degrees) this adds the keys that sweep needs instead of taking the short way.
    """
    from ..quaternion import continuous_signs

    ref = _euler_reference(curves, order)
    br = np.unique(np.concatenate([_breaks_of(c) for c in curves if c is not None]))
    nodes = np.unique(np.concatenate([br, _grid(float(br[0]), float(br[-1]), per)]))

    def placed(nodes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        tn = _f32(nodes / scale).astype(np.float64) * scale
        return tn, continuous_signs(ref(tn))

    def err_of(nodes: np.ndarray, us: np.ndarray) -> np.ndarray:
        tn, v = placed(nodes)
        t0, t1 = tn[:-1], tn[1:]
        rep = np.repeat(np.arange(len(t0)), len(us))
        tc = (t0[:, None] + (t1 - t0)[:, None] * us[None, :]).ravel()
        approx = slerp(v[:-1][rep], v[1:][rep], np.tile(us, len(t0)))
        return cast(np.ndarray, rotation_angle(approx, ref(tc)).reshape(len(t0), len(us)).max(axis=1))

    notes: list[str] = []
    first = len(nodes)
    # half the tolerance at the check points, so that the dense measure between them stays within it
    nodes = _refine(nodes, np.zeros((0, 2)), 0.5 * tol, err_of, notes, scale)
    tn, v = placed(nodes)
    keep = np.concatenate([[True], np.diff(tn) > 0])  # nodes one float32 step apart: one key
    notes.insert(0, f"Euler rotation channels ({order}) as read composed into the rotation, written as slerp keys "
                    f"at the frames and breaks, {len(nodes) - first} key(s) added where slerp strays more than the "
                    "tolerance from the angles' rotation (e.g. an angle that wraps between two frames, which the "
                    "angles as read sweep the long way round)")
    return _Sampler("LINEAR", tn[keep] / scale, v[keep], "resampled", notes)


def _euler_measured(items: Mapping[str, tuple[list[Any], str, Any]], scale: float,
                    per: float) -> dict[str, dict[str, Any]]:
    """Per rotation channel ``name -> (curves, order, back)``: the rotation angle (radians) between
    the Euler channels as read, composed, and what our reader of the file evaluates (``back``, in
    seconds), on :func:`motioncurves.measure.dense_times` of the channels, the written keys and 16
    points per frame (``per`` frames per time unit): ``value``/``at`` over the whole grid,
    ``inside`` the keys' range, ``between`` inside it away from the keys' instants (4 float32 steps
    of the time), ``shift`` the largest distance (s) a key's own time moves to in float32. Every
    channel's three grids are measured together (:func:`motioncurves.measure.angle_deviations`:
    one search refines the peaks of them all)."""
    from ..measure import angle_deviations, dense_times

    pairs: list[tuple[Any, Any, np.ndarray]] = []
    slots: dict[str, tuple[int, int, int, float]] = {}
    for name, (curves, order, back) in items.items():
        ref = _euler_reference(curves, order)

        def reader(t: np.ndarray, back: Any = back) -> np.ndarray:
            return np.asarray(back(np.asarray(t, float).ravel() / scale), float).reshape(-1, 4)

        given = [c for c in curves if c is not None]
        kt = np.asarray(back.times, float) * scale
        br = np.unique(np.concatenate([_breaks_of(c) for c in given]))
        lo, hi = float(br[0]), float(br[-1])
        frames = (hi - lo) * per
        fine = np.linspace(lo, hi, 16 * int(round(frames)) + 1) if 0 < frames < 1e6 else np.zeros(0)
        grid = dense_times(*given, times=np.concatenate([kt, fine]))  # and 16 points per frame
        inner = grid[(grid >= lo) & (grid <= hi)]
        dt = 0.5 * float(np.spacing(np.float32(max(abs(lo), abs(hi)) / scale)))  # seconds
        at_keys = np.unique(np.concatenate([br, kt]))
        j = (np.clip(np.searchsorted(at_keys, inner), 1, len(at_keys) - 1) if len(at_keys) > 1
             else np.zeros(len(inner), int))
        gap = (np.minimum(np.abs(inner - at_keys[j - 1]), np.abs(inner - at_keys[j])) if len(at_keys) > 1
               else np.abs(inner - at_keys[0]))
        away = inner[gap > 4 * dt * scale]
        w = len(pairs)
        pairs.append((ref, reader, grid))
        w_in = w
        if len(inner):
            w_in = len(pairs)
            pairs.append((ref, reader, inner))
        w_away = w_in
        if len(away):
            w_away = len(pairs)
            pairs.append((ref, reader, away))
        moved = _f32(br / scale) * scale
        slots[name] = (w, w_in, w_away, float(np.max(np.abs(moved - br))) / scale if len(br) else 0.0)
    devs = angle_deviations(pairs)
    out: dict[str, dict[str, Any]] = {}
    for name, (w, w_in, w_away, shift) in slots.items():
        dw, di, da = devs[w], devs[w_in], devs[w_away]
        out[name] = {"value": float(dw.value), "at": None if math.isnan(dw.at) else float(dw.at),
                     "inside": float(di.value), "between": float(min(da.value, di.value)), "shift": shift}
    return out


def _parse_target(name: str, ch: Any) -> tuple[str, str, int | None] | str:
    """(node label, path, component index) for a channel name, or the reason it is not a target."""
    if isinstance(ch, QuaternionCurve):
        if name.endswith(".rotation") and len(name) > len(".rotation"):
            return name[: -len(".rotation")], "rotation", None
        return "a rotation channel must be named NODE.rotation"
    rest, _, comp = name.rpartition(".")
    node, _, path = rest.rpartition(".")
    if node and path in ("translation", "scale") and comp in _XYZ:
        return node, path, _XYZ.index(comp)
    if node and path == "weights" and comp.isdigit():
        return node, path, int(comp)
    if node and path == "rotation":
        return "rotations are written from quaternion channels named NODE.rotation, not scalar components"
    return (
        "not a glTF target: expected NODE.translation.x|y|z, NODE.scale.x|y|z, NODE.weights.N or a "
        "quaternion channel NODE.rotation"
    )


#: the rotation error allowed where Euler angles become a glTF rotation, in degrees
EULER_MAX_ANGLE = 1e-4


@dataclass
class _Mapped:
    """A clip's channels in other conventions mapped to glTF targets (see :func:`_map_conventions`)."""

    clip: Clip
    renamed: dict[str, str]  # channel -> the glTF channel it is written as
    rotations: dict[str, tuple[list[str | None], str, bool, QuaternionCurve]]  # node -> (names, order, deg, q)
    dropped: dict[str, str]  # channel -> why it has no glTF meaning


def _map_conventions(clip: Clip, max_angle: float) -> _Mapped | None:
    """Channels named by the 3-D scene's convention (``OBJ.tx``, ``translateX``, ``location.x``,
    ``Xposition``; ``OBJ.rx``, ``rotateX``, ``rotation_euler.x``, ``Xrotation`` in degrees unless
    their unit is radians, composed in their ``rotation_order``; ``OBJ.sx``, ``scaleX``) as the
    node's translation, rotation (a quaternion channel following the Euler angles within
    ``max_angle`` degrees: :func:`motioncurves.euler.euler_to_rotation`) and scale; a channel with no
    glTF meaning is listed in ``dropped`` with the reason. None when every channel is a glTF target."""
    from ..euler import euler_to_rotation
    from ..scene import _PROPS, RADIANS, _split

    todo = [n for n, ch in clip.channels.items() if isinstance(_parse_target(n, ch), str)]
    if not todo:
        return None
    channels: dict[str, Any] = {n: ch for n, ch in clip.channels.items() if n not in todo}
    renamed: dict[str, str] = {}
    dropped: dict[str, str] = {}
    euler: dict[str, dict[str, Any]] = {}
    for n in todo:
        ch = clip.channels[n]
        why = _parse_target(n, ch)
        if isinstance(why, str) and why.startswith(("rotations are written", "a rotation channel must")):
            raise FormatError(why, channel=n)  # a glTF rotation named wrongly: the user's to fix
        split = _split(n) if isinstance(ch, Curve) else None
        what = _PROPS[split[1]] if split else None
        if split is None or what is None or what[0] not in ("translate", "rotate", "scale"):
            dropped[n] = ("it has no glTF meaning (glTF animates a node's translation, rotation, scale and morph "
                          "weights; the names this writer maps are those of the 3-D scene: docs/editor.md)")
            continue
        obj, (kind, axis) = split[0], what
        if kind == "rotate":
            d = euler.setdefault(obj, {"names": [None, None, None], "order": None, "deg": True})
            order = str(getattr(ch, "rotation_order", None) or DEFAULT_ROTATION_ORDER).upper()
            if d["order"] is not None and d["order"] != order:
                dropped[n] = f"its rotation_order {order!r} differs from {d['order']!r} of {obj!r}'s other angles"
                continue
            d["order"] = order
            unit = getattr(ch, "unit", None)
            d["deg"] = d["deg"] and not (unit and RADIANS.get(str(unit).lower()) == 1.0)
            d["names"]["xyz".index("xyz"[axis])] = n
            continue
        target = f"{obj}.{'translation' if kind == 'translate' else 'scale'}.{'xyz'[axis]}"
        if target in clip.channels or target in channels:
            dropped[n] = f"{obj!r} already has the glTF channel {target!r}"
            continue
        channels[target] = ch
        renamed[n] = target
    rotations: dict[str, tuple[list[str | None], str, bool, QuaternionCurve]] = {}
    for obj, d in euler.items():
        target = f"{obj}.rotation"
        names_xyz = d["names"]
        if target in clip.channels:
            for n in names_xyz:
                if n is not None:
                    dropped[n] = f"{obj!r} already has the glTF rotation {target!r}"
            continue
        order = d["order"] if len(d["order"]) == 3 and set(d["order"]) == set("XYZ") else "XYZ"
        names = [names_xyz["XYZ".index(a)] for a in order]  # in the order's listing
        rot, _, _ = euler_to_rotation([clip.channels[n] if n else None for n in names], order, degrees=d["deg"],
                                      max_angle=max_angle)
        channels[target] = rot
        rotations[obj] = (names, order, d["deg"], rot)
    return _Mapped(clip.replace(channels=channels), renamed, rotations, dropped)


def _mapped_report(m: _Mapped, chans: dict[str, Any], bclip: Clip, src: Clip, notes: list[str]) -> dict[str, Any]:
    """The report per channel of the clip as given: renamed channels under their own names, Euler
    angles with the rotation angle (radians) between the file read back and their rotation, measured
    on the dense grid, and what was not written."""
    from ..measure import angle_deviation, dense_times
    from ..quaternion import euler_to_quaternion

    scale = src.fps if src.time_unit == "frame" else 1.0  # time units per second
    out: dict[str, Any] = {}
    back_of = {v: k for k, v in m.renamed.items()}
    rot_of = {f"{obj}.rotation": obj for obj in m.rotations}
    for name, entry in chans.items():
        if name in back_of:
            e = dict(entry)
            node = name.rpartition(".")[0].rpartition(".")[0]
            e["notes"] = [*e["notes"], f"written as the glTF channel {name!r} (node {node!r})"]
            out[back_of[name]] = e
        elif name in rot_of:
            obj = rot_of[name]
            names, order, deg, rot = m.rotations[obj]
            curves = [src.channels[n] if n else None for n in names]
            back = bclip.channels[name]

            def ref(t: np.ndarray, curves: list[Any] = curves, order: str = order, deg: bool = deg) -> np.ndarray:
                t = np.asarray(t, float).ravel()
                a = np.stack([np.zeros_like(t) if c is None else np.asarray(c(t), float).ravel() for c in curves], 1)
                return euler_to_quaternion(a, order, degrees=deg)

            def reader(t: np.ndarray, back: Any = back) -> np.ndarray:
                return np.asarray(back(np.asarray(t, float).ravel() / scale), float).reshape(-1, 4)

            grid = dense_times(rot, *[c for c in curves if c is not None], times=np.asarray(back.times) * scale)
            w = angle_deviation(ref, reader, times=grid)
            lo = min(float(c.piecewise.breaks[0]) for c in curves if c is not None)
            hi = max(float(c.piecewise.breaks[-1]) for c in curves if c is not None)
            inner = grid[(grid >= lo) & (grid <= hi)]
            w_in = angle_deviation(ref, reader, times=inner) if len(inner) else w
            beyond = ([f"beyond the keys glTF holds the end rotation (its samplers have no extrapolation); over the "
                       f"keys' range {math.degrees(w_in.value):.3g} degrees"] if w_in.value < w.value else [])
            tol = math.radians(EULER_MAX_ANGLE)
            if w_in.value > tol:  # float32 times: a time is read up to half a float32 step from its own
                dt = 0.5 * float(np.spacing(np.float32(max(abs(lo), abs(hi)) / scale)))  # seconds
                kt = np.unique(np.concatenate([np.asarray(c.piecewise.breaks, float) for c in curves if c is not None]))
                j = np.clip(np.searchsorted(kt, inner), 1, len(kt) - 1)
                gap = np.minimum(np.abs(inner - kt[j - 1]), np.abs(inner - kt[j]))
                away = inner[gap > 4 * dt * scale]
                w_away = angle_deviation(ref, reader, times=away) if len(away) else w_in
                q_in = ref(away)
                speed = float(np.max(rotation_angle(q_in[1:], q_in[:-1]) / np.maximum(np.diff(away) / scale, 1e-300),
                                     initial=0.0))  # radians per second
                beyond.append(f"over the keys' range {math.degrees(w_in.value):.3g} degrees, over the tolerance "
                              f"{EULER_MAX_ANGLE:g}: glTF stores times and values as float32 (a time is read up to "
                              f"{dt:.3g} s from its own): at the keys' instants, which move, and within 4 such steps "
                              f"of them; elsewhere {math.degrees(w_away.value):.3g} degrees, where the rotation turns "
                              f"at up to {speed:.3g} rad/s ({math.degrees(speed * dt):.3g} degrees per half step)")
            given = [n for n in names if n]
            for n in given:
                out[n] = {**entry, "max_error": float(w.value), "at": None if math.isnan(w.at) else float(w.at),
                          "notes": [*entry["notes"],
                                    f"Euler angles {', '.join(given)} ({'degrees' if deg else 'radians'}, order "
                                    f"{order}) "
                                    f"written as the node's rotation quaternion {name!r}; max_error is the rotation "
                                    f"angle (radians) between the file read back and the angles' rotation, measured "
                                    f"on the dense grid: {math.degrees(w.value):.3g} degrees", *beyond]}
        else:
            out[name] = entry
    for n, why in m.dropped.items():
        out[n] = {"target": None, "interpolation": None, "method": "not written", "keys": 0, "max_error": None,
                  "at": None, "notes": [f"not written: {why}"]}
        notes.append(f"channel {n!r} not written: {why}")
    return out


def _channel_meta_error(e: FormatError, file: str, channel: str) -> FormatError:
    return FormatError(e.message, file=file, channel=e.channel or channel, key=e.key, field=e.field)


def _build_samplers(
    clip: Clip,
    file: str,
    base: _Doc | None,
    labels: dict[str, int] | None,
    tol: float,
    skip_unknown: bool,
    notes: list[str],
    euler: Mapping[str, tuple[list[Any], str]] | None = None,
) -> list[tuple[str, str, _Sampler, list[str]]]:
    """(node label, path, sampler, source channel names) per target of ``clip``; a rotation named in
    ``euler`` follows those Euler channels as read (:func:`_euler_sampler`)."""
    scale = clip.fps if clip.time_unit == "frame" else 1.0  # time units per second
    per = 1.0 if clip.time_unit == "frame" else clip.fps  # frames per time unit
    targets: dict[tuple[str, str], dict[int | None, tuple[str, Any]]] = {}
    for name, ch in clip.channels.items():
        parsed = _parse_target(name, ch)
        if isinstance(parsed, str):
            if skip_unknown:
                notes.append(f"channel {name!r} skipped: {parsed}")
                continue
            raise FormatError(parsed, file=file, channel=name)
        node, path, comp = parsed
        if labels is not None and node not in labels:
            near = ", ".join(list(labels)[:12])
            raise FormatError(
                f"the base model has no node {node!r} (nodes: {near}{', ...' if len(labels) > 12 else ''})",
                file=file,
                channel=name,
            )
        targets.setdefault((node, path), {})[comp] = (name, ch)
    out = []
    for (node, path), comps in targets.items():  # one loop per target
        tnotes: list[str] = []
        names = [nm for nm, _ in comps.values()]
        if path == "rotation":
            name, ch = comps[None]
            for side in ("pre", "post"):
                if getattr(ch, side).mode != "constant":
                    tnotes.append(
                        f"{side} extrapolation {getattr(ch, side).mode!r} cannot be written (glTF holds)"
                    )
            if euler and name in euler:
                s = _euler_sampler(*euler[name], scale, per, tol)
            else:
                s = _rotation_sampler(ch, scale, per, tol)
            out.append((node, path, s, names))
            s.notes[:0] = tnotes
            continue
        base_node: dict[str, Any] = {}
        if base is not None and labels is not None:
            raw_nodes = base.json.get("nodes")
            base_node = raw_nodes[labels[node]] if isinstance(raw_nodes, list) else {}
        if base_node.get("matrix") is not None:
            raise FormatError(
                f"node {node!r} of the base model has a matrix: glTF allows animating only nodes "
                "with translation/rotation/scale",
                file=file,
                channel=names[0],
            )
        if path == "weights":
            width = max(c for c in comps if c is not None) + 1
            if base is not None and labels is not None:
                known = base.morph_targets(labels[node])
                if known is None:
                    raise FormatError(
                        f"node {node!r} of the base model has no mesh with morph targets to weight",
                        file=file,
                        channel=names[0],
                    )
                if width > known:
                    raise FormatError(
                        f"node {node!r} has {known} morph targets; there is no weights.{width - 1}",
                        file=file,
                        channel=names[0],
                    )
                width = known
                meshes = base.json.get("meshes") or []
                mesh = meshes[base_node["mesh"]] if isinstance(base_node.get("mesh"), int) else {}
                static = base_node.get("weights") or mesh.get("weights")
            else:
                static = None
            defaults = [float(x) for x in static] if static and len(static) == width else [0.0] * width
        else:
            width = 3
            static = base_node.get(path)
            defaults = [float(x) for x in static] if static else list(_DEFAULTS[path])
        curves: list[Any] = [comps[j][1] if j in comps else None for j in range(width)]
        single_t = []
        for j, c in enumerate(curves):
            if isinstance(c, Curve) and len(c.keys) == 1:
                defaults[j] = c.keys[0].v  # one key: a constant
                single_t.append(c.keys[0].t)
                curves[j] = None
        missing = [j for j in range(width) if j not in comps]
        if missing:
            tnotes.append(
                f"{node}.{path}: component(s) {', '.join(_comp_name(path, j) for j in missing)} not in the "
                f"clip, held at {', '.join(repr(defaults[j]) for j in missing)}"
            )
        for nm, c in comps.values():
            for side in ("pre", "post"):
                e = getattr(c, side)
                if e.mode != "constant":
                    tnotes.append(
                        f"{nm}: {side} extrapolation {e.mode!r} cannot be written (glTF holds the end value)"
                    )
        if all(c is None for c in curves):
            out.append(
                (
                    node,
                    path,
                    _Sampler(
                        "STEP",
                        np.array([min(single_t)]) / scale,
                        np.array([defaults], float),
                        "exact",
                        tnotes,
                    ),
                    names,
                )
            )
            continue
        try:
            found = _exact_from_keys(curves, defaults, scale) or _merged_poly(curves, defaults, scale)
            if found is None:
                s = _fit_scalar(curves, defaults, scale, per, tol)
                s.notes.insert(0, f"resampled: {_why_resampled(curves)}")
            else:
                s = found
        except FormatError as e:
            raise _channel_meta_error(e, file, names[0]) from None
        s.notes[:0] = tnotes
        out.append((node, path, _merge_float32(s), names))
    return out


def _merge_float32(s: _Sampler) -> _Sampler:
    """Keys whose times are equal once rounded to float32 seconds (glTF's time type), merged.

    glTF times must increase strictly. Keys that close are a value held for a single instant (a
    step_next key's own value) or a jump ramp, or resampling nodes, narrower than one float32
    step: the last key of each group is kept (the value after the instant), with the first one's
    incoming tangent; the written file's error is measured as usual.
    """
    t32 = _f32(s.times)
    if not len(t32) or np.all(np.diff(t32) > 0):
        return s
    last = np.flatnonzero(np.append(np.diff(t32) > 0, True))  # last of each group of equal times
    first = np.concatenate([[0], last[:-1] + 1])
    values = s.values[last].copy()
    if s.interpolation == "CUBICSPLINE":
        values[:, 0] = s.values[first, 0]
    n = len(t32) - len(last)
    note = (f"{n} key(s) closer than float32 seconds can tell apart merged (a value held for a single "
            "instant, or a ramp narrower than one float32 step, is not kept)")
    return _Sampler(s.interpolation, t32[last], values, s.method, [*s.notes, note], s.ramps)


def _why_resampled(curves: list[Any]) -> str:
    """Why a target's components cannot be written exactly (for the report)."""
    reasons: list[str] = []
    interps: set[str] = set()
    for c in curves:
        if c is None:
            continue
        if not isinstance(c, Curve):
            reasons.append(f"{type(c).__name__} segments above cubic or not polynomial")
            continue
        own = [k.interp for k in c.keys[:-1]]
        interps |= set(own)
        if any(k.v_in is not None and k.v_in != k.v for k in c.keys):
            reasons.append("dual-valued keys")
        if c.weighted and "bezier" in own:
            hin, hout = c.handles
            h = np.diff(c.times)
            third = (np.abs(hout[:-1, 0] / h - 1 / 3) <= 1e-12) & (np.abs(-hin[1:, 0] / h - 1 / 3) <= 1e-12)
            if not np.all(third[np.array(own) == "bezier"]):
                reasons.append("weighted Bezier handles (not a cubic in t)")
        for side in ("pre", "post"):
            if getattr(c, side).mode != "constant":
                reasons.append(f"{side} extrapolation inside the merged key range")
    easing = sorted(i for i in interps if i not in ("constant", "linear", "bezier"))
    if easing:
        reasons.append(f"{', '.join(easing)} segments")
    if "constant" in interps and len(interps) > 1:
        reasons.append(f"mixed interpolations ({', '.join(sorted(interps))}) in one sampler")
    return "; ".join(dict.fromkeys(reasons)) or "the segments are not cubic polynomials in t"


def _comp_name(path: str, j: int) -> str:
    return _XYZ[j] if path != "weights" else str(j)


class _Blob:
    """The binary buffer being written: aligned appends, deduplicated accessors."""

    def __init__(self, start: bytes = b"") -> None:
        self.data = bytearray(start)
        self.views: list[dict[str, Any]] = []
        self.accessors: list[dict[str, Any]] = []
        self._dedupe: dict[tuple[str, bytes], int] = {}
        self.view_base = 0
        self.accessor_base = 0

    def add(self, arr: np.ndarray, typ: str, minmax: bool = False) -> int:
        a = np.ascontiguousarray(arr, dtype="<f4")
        raw = a.tobytes()
        key = (typ, raw)
        if key in self._dedupe:
            return self._dedupe[key]
        self.data.extend(b"\x00" * (-len(self.data) % 4))
        off = len(self.data)
        self.data.extend(raw)
        self.views.append({"buffer": 0, "byteOffset": off, "byteLength": len(raw)})
        n = TYPE_SIZES[typ]
        acc: dict[str, Any] = {
            "bufferView": self.view_base + len(self.views) - 1,
            "componentType": 5126,
            "count": len(a) // n if a.ndim == 1 else len(a),
            "type": typ,
        }
        if minmax:
            flat = a.reshape(-1, n).astype(np.float64)
            acc["min"] = [float(x) for x in flat.min(axis=0)]
            acc["max"] = [float(x) for x in flat.max(axis=0)]
        self.accessors.append(acc)
        index = self.accessor_base + len(self.accessors) - 1
        self._dedupe[key] = index
        return index


def _relocate_uri(uri: str, src_dir: Path, out_dir: Path) -> str:
    if uri.startswith("data:") or re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", uri) or uri.startswith("/"):
        return uri
    target = (src_dir / urllib.parse.unquote(uri)).resolve()
    try:
        rel = os.path.relpath(target, out_dir.resolve())
    except ValueError:
        return uri
    return urllib.parse.quote(Path(rel).as_posix())


def _base_document(
    base: _Doc, out_path: Path, blob: _Blob, keep: set[str] | None, binary: bool
) -> dict[str, Any]:
    """A copy of the base JSON with all its buffers merged into buffer 0 of ``blob``.

    Relative image URIs are rewritten for the output's folder; in a GLB, data-URI images move into
    the binary chunk (data URIs in a GLB draw a validator warning).
    """
    doc = json.loads(json.dumps(base.json))
    for i in range(len(base.gltf.bufferViews or [])):
        base.view(i, f"bufferViews[{i}]")  # every view must fit its buffer
    offsets = []
    for i in range(len(base.gltf.buffers or [])):
        blob.data.extend(b"\x00" * (-len(blob.data) % 16))
        offsets.append(len(blob.data))
        blob.data.extend(base.buffer(i, f"buffers[{i}]"))
    for v in doc.get("bufferViews", []):
        v["byteOffset"] = offsets[v["buffer"]] + v.get("byteOffset", 0)
        v["buffer"] = 0
    views = doc.setdefault("bufferViews", [])
    for i, img in enumerate(doc.get("images", [])):
        uri = img.get("uri")
        if not isinstance(uri, str):
            continue
        if binary and uri.startswith("data:") and ";base64," in uri:
            head, _, payload = uri.partition(",")
            try:
                raw = base64.b64decode(payload, validate=True)
            except (binascii.Error, ValueError):
                raise FormatError(
                    f"image {i}: the base64 data URI is corrupt", file=base.file, field=f"images[{i}].uri"
                ) from None
            blob.data.extend(b"\x00" * (-len(blob.data) % 4))
            views.append({"buffer": 0, "byteOffset": len(blob.data), "byteLength": len(raw)})
            blob.data.extend(raw)
            del img["uri"]
            img["bufferView"] = len(views) - 1
            img.setdefault("mimeType", head[5:].split(";")[0] or "image/png")
        else:
            img["uri"] = _relocate_uri(uri, base.base_dir, out_path.parent)
    if not views:
        del doc["bufferViews"]
    anims = doc.get("animations", [])
    doc["animations"] = [a for a in anims if keep is not None and a.get("name") not in keep]
    blob.view_base = len(doc.get("bufferViews", []))
    blob.accessor_base = len(doc.get("accessors", []))
    return cast("dict[str, Any]", doc)


def _new_document(labels: list[str], weights: dict[str, int], blob: _Blob,
                  skeleton: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """A new document with a node per label; with a ``skeleton`` (``meta["gltf"]["skeleton"]``:
    ``nodes`` with ``name``, ``translation``, ``children`` and the ``roots``), its hierarchy first."""
    nodes: list[dict[str, Any]] = []
    roots: list[int] = []
    if skeleton:
        index = {n["name"]: i for i, n in enumerate(skeleton["nodes"])}
        for n in skeleton["nodes"]:
            node: dict[str, Any] = {"name": n["name"]}
            if n.get("matrix") is not None:
                node["matrix"] = [float(x) for x in n["matrix"]]
            rest = {"translation": (0.0, 0.0, 0.0), "rotation": (0.0, 0.0, 0.0, 1.0), "scale": (1.0, 1.0, 1.0)}
            for attr, identity in rest.items():
                v = [float(x) for x in n.get(attr) or identity]
                if v != list(identity):
                    node[attr] = v
            kids = [index[c] for c in n.get("children", [])]
            if kids:
                node["children"] = kids
            if isinstance(n.get("extras"), Mapping) and n["extras"]:
                node["extras"] = dict(n["extras"])
            nodes.append(node)
        roots = [index[r] for r in skeleton["roots"]]
    known = {n["name"] for n in nodes}
    for n in labels:
        if n not in known:
            roots.append(len(nodes))
            nodes.append({"name": n})
    doc: dict[str, Any] = {
        "asset": {"version": "2.0", "generator": "motioncurves"},
        "scene": 0,
        "scenes": [{"nodes": roots}],
        "nodes": nodes,
    }
    if weights:
        # a single triangle with zero morph targets, so that weights have something to drive
        pos = blob.add(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float), "VEC3", minmax=True)
        zero = blob.add(np.zeros((3, 3)), "VEC3", minmax=True)
        doc["meshes"] = []
        at = {n["name"]: i for i, n in enumerate(nodes)}
        for name, count in weights.items():
            nodes[at[name]]["mesh"] = len(doc["meshes"])
            doc["meshes"].append(
                {
                    "name": name,
                    "weights": [0.0] * count,
                    "primitives": [
                        {
                            "attributes": {"POSITION": pos},
                            "targets": [{"POSITION": zero} for _ in range(count)],
                        }
                    ],
                }
            )
    return doc


def _is_bvh(clip: Clip) -> bool:
    """A clip read from BVH (Euler channels and the hierarchy in ``meta["bvh"]``), to be written as
    its skeleton's node transforms."""
    meta = clip.meta if isinstance(clip.meta, Mapping) else {}
    bvh = meta.get("bvh")
    return isinstance(bvh, Mapping) and "joints" in bvh and not isinstance(meta.get("gltf"), Mapping)


def _skeleton_notes(clips: Mapping[str, Clip]) -> list[str]:
    out: list[str] = []
    for c in clips.values():
        g = c.meta.get("gltf") if isinstance(c.meta, Mapping) else None
        if isinstance(g, Mapping) and isinstance(g.get("notes"), list):
            out.extend(str(n) for n in g["notes"])
    return out


def _skeleton_of(clips: Mapping[str, Clip], file: str) -> Mapping[str, Any] | None:
    """The node hierarchy a clip carries (``meta["gltf"]["skeleton"]``), checked; the first found."""
    for c in clips.values():
        g = c.meta.get("gltf") if isinstance(c.meta, Mapping) else None
        sk = g.get("skeleton") if isinstance(g, Mapping) else None
        if sk is None:
            continue
        where = "meta.gltf.skeleton"
        nodes = sk.get("nodes") if isinstance(sk, Mapping) else None
        if not isinstance(nodes, list) or not all(isinstance(n, Mapping) and isinstance(n.get("name"), str)
                                                  for n in nodes):
            raise FormatError("the skeleton's nodes must be a list of {name, translation, children}",
                              file=file, field=where)
        names = [n["name"] for n in nodes]
        if len(set(names)) != len(names):
            raise FormatError("the skeleton names a node twice", file=file, field=where)
        known = set(names)
        parents: dict[str, str] = {}
        for n in nodes:
            for attr, size in (("translation", 3), ("rotation", 4), ("scale", 3), ("matrix", 16)):
                v = n.get(attr)
                if v is not None and not (isinstance(v, (list, tuple)) and len(v) == size
                                          and all(isinstance(x, (int, float)) and math.isfinite(x) for x in v)):
                    raise FormatError(f"node {n['name']!r}: {attr} must be {size} finite numbers", file=file,
                                      field=where)
            for ch in n.get("children", []):
                if ch not in known or ch in parents:
                    raise FormatError(f"node {n['name']!r}: child {ch!r} is unknown or has two parents",
                                      file=file, field=where)
                parents[ch] = n["name"]
        roots = sk.get("roots")
        tops = [n for n in names if n not in parents]
        if not isinstance(roots, list) or not set(roots) <= set(tops):
            raise FormatError("the skeleton's roots must be nodes without a parent", file=file, field=where)
        kids = {n["name"]: list(n.get("children", [])) for n in nodes}
        seen, todo = set(tops), list(tops)
        while todo:
            for ch in kids[todo.pop()]:
                if ch not in seen:
                    seen.add(ch)
                    todo.append(ch)
        if len(seen) != len(names):
            raise FormatError("the skeleton's children form a cycle", file=file, field=where)
        return cast("Mapping[str, Any] | None", sk)
    return None


def _write_container(doc: dict[str, Any], blob: bytes, binary: bool) -> bytes:
    if blob:
        doc["buffers"] = [{"byteLength": len(blob)}]
    else:
        doc.pop("buffers", None)
    if not binary:
        if blob:
            doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(
                blob
            ).decode("ascii")
        return (json.dumps(doc, indent=1, allow_nan=False) + "\n").encode("utf-8")
    js = json.dumps(doc, separators=(",", ":"), allow_nan=False).encode("utf-8")
    js += b" " * (-len(js) % 4)
    body = struct.pack("<II", len(js), CHUNK_JSON) + js
    if blob:
        b = bytes(blob) + b"\x00" * (-len(blob) % 4)
        body += struct.pack("<II", len(b), CHUNK_BIN) + b
    return struct.pack("<4sII", GLB_MAGIC, 2, 12 + len(body)) + body


def _measured(
    clip: Clip,
    back: Clip,
    names_by_target: list[tuple[list[str], np.ndarray]],
) -> dict[str, dict[str, Any]]:
    """What our reader of the written file evaluates, per channel: the dense measure
    (:func:`motioncurves.io.readback.read_back`) against the source channel, with the largest
    error (``value``, ``at``), the largest away from the jump ramps and the keys' instants
    (``between``) and the largest inside the keys' range (``inside``); rotations as angles
    (radians)."""
    from .readback import Scaled, in_windows, read_back

    scale = clip.fps if clip.time_unit == "frame" else 1.0
    out: dict[str, dict[str, Any]] = {}
    for names, ramps in names_by_target:
        for name in names:
            src = clip.channels[name]
            dst = back.channels.get(name)
            if dst is None:
                out[name] = {"value": math.inf, "at": None, "between": math.inf, "inside": math.inf}
                continue
            rot = isinstance(src, QuaternionCurve)
            m = read_back(src, {"ours": Scaled(dst, scale)}, rotation=rot)
            # a ramp (seconds) ends at the jump's float32 time, the source's jump is at its own
            windows = [(float(a) * scale, max(float(b), float(np.float32(b))) * scale) for a, b in ramps]
            # each key is read at its float32 time: between it and the key's own time the file
            # is on the other side of whatever happens at the key (a step, a jump)
            br = _breaks_of(src)
            moved = _f32(br / scale) * scale
            shifts = [(float(min(a, b)), float(max(a, b))) for a, b in zip(br, moved, strict=True) if a != b]
            shifted = in_windows(src, m.grid, shifts)
            excluded = m.excluded | in_windows(src, m.grid, windows) | shifted
            lo, hi = float(br[0]), float(br[-1])
            inside = ((m.grid >= lo) & (m.grid <= hi)) | shifted
            w = m.worst
            out[name] = {"value": w.value, "at": None if math.isnan(w.at) else w.at,
                         "between": m.where(~excluded & inside).value, "inside": m.where(inside).value,
                         "shift": float(np.max(np.abs(moved - br))) / scale if len(br) else 0.0}
    return out


def _why_over(e: Mapping[str, Any], tol: float, s: _Sampler, ch: Any) -> list[str]:
    """Notes on a channel measured over the tolerance: where, and what glTF cannot hold there."""
    out = []
    at = "" if e["at"] is None else f" at t={e['at']:g}"
    if e["inside"] < e["value"]:
        out.append(f"error {e['value']:.3g}{at}, beyond the keys: glTF holds the end values (its samplers have no "
                   f"extrapolation); over the keys' range {e['inside']:.3g}")
    if e["between"] < e["inside"]:
        where = "inside the one-float32-step jump ramps, " if len(s.ramps) else ""
        out.append(f"over the keys' range {e['inside']:.3g}, only {where}at the keys' instants and within one "
                   f"float32 step of them (glTF stores times as float32 seconds: each key is read up to "
                   f"{e.get('shift', 0.0):.3g} s from its own time) (elsewhere {e['between']:.3g})")
    if e["between"] > tol:
        late = float(np.max(np.abs(s.times))) if len(s.times) else 0.0
        step = float(np.spacing(np.float32(late)))
        out.append(f"error {e['between']:.3g} over the tolerance: glTF stores times and values as float32 (one "
                   f"step of the time is {step:.3g} s at {late:.6g} s, which moves the keys)")
    return out


def write_gltf(
    clips: Clip | Mapping[str, Clip],
    path: str | os.PathLike[str],
    base: str | os.PathLike[str] | None = None,
    *,
    tolerance: float = 1e-5,
    keep_animations: bool = False,
    binary: bool | None = None,
    skip_unknown: bool = False,
) -> dict[str, Any]:
    r"""Write clips as glTF 2.0 animations, atomically, and report what the file's reader sees.

    Parameters
    ----------
    clips : Clip or mapping of str to Clip
        One clip, or one per animation by name (a single clip is named after its
        ``meta["gltf"]["name"]``, else ``animation``).
    path : str or os.PathLike
        The ``.gltf`` or ``.glb`` file to write.
    base : str or os.PathLike, optional
        A model whose nodes the channels name; its buffers are merged into the output and relative
        image URIs rewritten for the new location.
    tolerance : float, default 1e-05
        The error allowed where a channel must be resampled, in the channel's units.
    keep_animations : bool, default False
        Keep the base's animations (only those named like a written clip are replaced).
    binary : bool, optional
        Write GLB (default from the extension, ``.glb``).
    skip_unknown : bool, default False
        Kept for compatibility: a channel with no glTF meaning is never a failure now; it is not
        written, and the report says so (its entry's ``method`` is ``"not written"``, with a note,
        and a line in ``notes``).

    Returns
    -------
    dict
        ``file``, ``tolerance``, ``animations`` (per animation and channel: the ``interpolation``
        written, ``method`` exact or resampled, ``keys``, ``max_error`` measured on the file read back
        with :func:`read_gltf`, ``at``, ``notes``), ``notes`` and the overall ``max_error``.

    Raises
    ------
    FormatError
        For a clip none of whose channels has a glTF meaning, a base that cannot be read, or a file that cannot be
        written (an existing file is then left as it was).

    Notes
    -----
    Channels named by the 3-D scene's convention (``OBJ.tx/ty/tz``, ``translateX``, ``location.x``,
    ``Xposition``; Euler angles ``OBJ.rx/ry/rz``, ``rotateX``, ``Xrotation`` in degrees unless their
    unit is radians, composed in their ``rotation_order``; ``OBJ.sx/sy/sz``, ``scaleX``) are
    written as the node's translation, rotation and scale: the Euler angles become a CUBICSPLINE
    quaternion within ``EULER_MAX_ANGLE`` degrees (:func:`motioncurves.euler.euler_to_rotation`),
    and each angle's ``max_error`` is the rotation angle (radians) between the file read back and
    the angles' rotation on the dense grid. Keys map exactly where they can (``constant`` to
    ``STEP``, ``linear`` to ``LINEAR``, Hermite
    ``bezier`` to ``CUBICSPLINE`` with the handles' slopes as tangents); anything else (weighted
    Bézier, easing, dual values) is resampled as Hermite nodes with the curve's own derivatives,
    refined until within ``tolerance``. glTF has no extrapolation and stores float32: the report
    says what holding and rounding cost. The files pass the Khronos glTF validator.

    References
    ----------
    .. [1] The Khronos Group, *glTF 2.0 Specification*, "Animations" and "Appendix C:
       Interpolation", https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.gltf import read_gltf, write_gltf
    >>> clip = mc.Clip({"Cube.translation.x": mc.Curve([mc.Key(0, 0.0), mc.Key(24, 2.0)])})
    >>> report = write_gltf(clip, "cube.gltf")
    >>> ch = report["animations"]["animation"]["channels"]["Cube.translation.x"]
    >>> ch["interpolation"], ch["method"], ch["max_error"] < 1e-6
    ('CUBICSPLINE', 'exact', True)
    """
    from ..errors import require

    # before any work: the report reads the written file back with read_gltf, which needs it
    require("pygltflib", "gltf", "writing glTF (its report reads the written file back)")
    from ..format import write_atomic

    file = str(path)
    out_path = Path(path)
    bvh_euler: dict[str, tuple[list[Any], str]] = {}
    if isinstance(clips, Clip) and _is_bvh(clips):
        from .bvh import skeleton_clip

        bvh_euler = _bvh_euler(clips)  # the reference: the angles as read, not the skeleton's slerp
        clips = skeleton_clip(clips, file=file)
    if isinstance(clips, Clip):
        meta: Mapping[str, Any] = clips.meta if isinstance(clips.meta, Mapping) else {}
        g = meta.get("gltf")
        gname = g.get("name") if isinstance(g, Mapping) else None
        clip_map: dict[str, Clip] = {gname if isinstance(gname, str) and gname else "animation": clips}
    else:
        clip_map = dict(clips)
    if not clip_map:
        raise FormatError("no clip to write", file=file)
    if not (isinstance(tolerance, (int, float)) and math.isfinite(tolerance) and tolerance > 0):
        raise FormatError(f"tolerance must be a positive number, got {tolerance!r}", file=file)
    if binary is None:
        binary = out_path.suffix.lower() == ".glb"
    base_doc = _load(base) if base is not None else None
    labels = {lab: i for i, lab in enumerate(base_doc.node_labels())} if base_doc is not None else None
    notes: list[str] = []
    built: dict[str, list[tuple[str, str, _Sampler, list[str]]]] = {}
    mapped: dict[str, _Mapped] = {}
    given = dict(clip_map)
    for aname, clip in list(clip_map.items()):
        if not isinstance(clip, Clip):
            raise FormatError(f"animation {aname!r}: expected a Clip, got {type(clip).__name__}", file=file)
        try:
            mp = _map_conventions(clip, EULER_MAX_ANGLE)
        except ValueError as bad:
            raise FormatError(str(bad), file=file) from None
        except FormatError as bad:
            raise bad.within(file=file) from None
        if mp is not None:
            mapped[aname] = mp
            clip_map[aname] = clip = mp.clip
        built[aname] = _build_samplers(clip, file, base_doc, labels, float(tolerance), skip_unknown, notes,
                                       bvh_euler)
        if not built[aname]:
            gone = list(mapped[aname].dropped) if aname in mapped else []
            why = (f" ({', '.join(gone[:4])}{', ...' if len(gone) > 4 else ''}: no glTF meaning; glTF animates a "
                   "node's translation, rotation, scale and morph weights)") if gone else ""
            raise FormatError(f"animation {aname!r} has no channel that targets a glTF node{why}", file=file)
    skeleton = None
    notes.extend(_skeleton_notes(clip_map))
    if base_doc is None:
        skeleton = _skeleton_of(clip_map, file)
        dropped = _scene_parts_note(given)
        if dropped:
            notes.append(dropped)
    blob = _Blob()
    if base_doc is not None:
        doc = _base_document(base_doc, out_path, blob, set(clip_map) if keep_animations else None, binary)
        node_index = dict(labels or {})
    else:
        order: list[str] = []
        weights: dict[str, int] = {}
        for samplers in built.values():
            for node, p, s, _ in samplers:
                if node not in order:
                    order.append(node)
                if p == "weights":
                    weights[node] = max(weights.get(node, 0), s.values.shape[-1])
        doc = _new_document(order, weights, blob, skeleton)
        node_index = {n["name"]: i for i, n in enumerate(doc["nodes"])}
    for aname, samplers in built.items():
        anim: dict[str, Any] = {"name": aname, "channels": [], "samplers": []}
        for node, p, s, _ in samplers:
            times = _f32(s.times)
            if np.any(np.diff(times) < 0):
                raise FormatError(
                    f"node {node!r} {p}: key times run backwards once rounded to float32 seconds", file=file
                )
            if times[0] < 0:
                raise FormatError(
                    f"glTF cannot hold key times before 0 s: node {node!r} {p} starts at "
                    f"{float(s.times[0])!r} s",
                    file=file,
                )
            if not np.all(np.isfinite(s.values)):
                raise FormatError(f"node {node!r} {p}: a value or tangent is not finite", file=file)
            inp = blob.add(s.times, "SCALAR", minmax=True)
            typ = _PATH_TYPE[p]
            vals = s.values.reshape(-1) if p == "weights" else s.values.reshape(-1, TYPE_SIZES[typ])
            outp = blob.add(vals, typ)
            anim["samplers"].append({"input": inp, "interpolation": s.interpolation, "output": outp})
            anim["channels"].append(
                {"sampler": len(anim["samplers"]) - 1, "target": {"node": node_index[node], "path": p}}
            )
        rate = clip_map[aname].fps
        if _guess_fps([_f32(s.times) for _, _, s, _ in samplers]) != rate:  # keys between the frames
            anim["extras"] = {"fps": float(rate)}
        doc.setdefault("animations", []).append(anim)
    doc.setdefault("bufferViews", []).extend(blob.views)
    doc.setdefault("accessors", []).extend(blob.accessors)
    data = _write_container(doc, bytes(blob.data), binary)
    # measure: read what we wrote back, compare with the sources
    back_doc = _Doc(data, file, out_path.parent)
    back = _read_doc(back_doc)
    report: dict[str, Any] = {"file": file, "tolerance": float(tolerance), "animations": {}, "notes": notes}
    worst = 0.0
    back_by_index = list(back.values())[len(back) - len(built) :]
    for (aname, samplers), bclip in zip(built.items(), back_by_index, strict=True):
        src = clip_map[aname]
        scale = src.fps if src.time_unit == "frame" else 1.0
        per = 1.0 if src.time_unit == "frame" else src.fps
        # rotations from BVH Euler channels are measured against the angles as read (all of them at
        # once), not against the quaternion channel made of them
        euler = {nm: (curves, axes, bclip.channels[nm]) for nm, (curves, axes) in bvh_euler.items()
                 if nm in bclip.channels and any(nm in names for _, _, _, names in samplers)}
        errs = _measured(src, bclip, [([n for n in names if n not in euler], s.ramps) for _, _, s, names in samplers])
        errs.update(_euler_measured(euler, scale, per))
        chans: dict[str, Any] = {}
        for node, p, s, names in samplers:
            for nm in names:
                cnotes = list(s.notes)
                e = errs[nm]
                if e["value"] > tolerance:
                    cnotes.extend(_why_over(e, float(tolerance), s, src.channels[nm]))
                chans[nm] = {
                    "target": f"{node}/{p}",
                    "interpolation": s.interpolation,
                    "method": s.method,
                    "keys": len(s.times),
                    "max_error": e["value"],
                    "at": e["at"],
                    "notes": cnotes,
                }
                worst = max(worst, e["value"])
        if aname in mapped:
            chans = _mapped_report(mapped[aname], chans, bclip, given[aname], notes)
            worst = max([worst, *(c["max_error"] for c in chans.values() if c["max_error"] is not None)])
        report["animations"][aname] = {"channels": chans}
    report["max_error"] = worst
    try:
        write_atomic(path, data)
    except OSError as e:
        raise FormatError(f"cannot write: {e.strerror or e}", file=file) from None
    return report

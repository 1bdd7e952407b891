"""Loading and compiling whole clips (issue 17 section 1), side by side with the parse of the same bytes.

    python -m benchmarks.bench_load [--quick] [--readers] [--repeat N] [--json FILE]

Every figure is a ratio to its peer measured in the same process on the same bytes, by the median
of interleaved repeats, in wall-clock time and in this process's CPU time (the machine is shared:
CPU time is what a load costs this process, wall time what it waited):

* ``mc.loads`` of a 10,000 channels x 20 keys document, per key kind (auto_clamped keys given as
  ``{"t", "v"}``, linear keys, free keys with both handles), against ``json.loads`` of the text
  (target: at most 3x);
* the first 240-frame ``clip.sample`` after it, in a fresh process (target: at most 0.5 s), with
  the kernels' compile cache warm as after a first run (``MOTIONCURVES_KERNELS`` as set);
* reading a glTF (``.glb``, ``.gltf``) and a BVH of about 100,000 keys against ``json.loads`` of
  its JSON with ``np.frombuffer`` of every sampler accessor (as float64), and a numpy parse of its
  numbers (``np.array(text.split(), float)`` of the motion block): the least a reader must do with
  the bytes (target: at most 2x; pygltflib reading the same accessors is printed beside, as
  context); ``--readers`` runs these rows (and the other readers') alone;
* ``analysis.describe_clip`` (the facts ``motioncurves info`` prints), every channel at once, against
  the per-channel function it replaced (tests/describe_reference.py), on the PyMO walk (BVH, 72
  channels x 1,064 frames) and on a 10,000 channels x 20 keys clip, each on a clip read afresh
  (its compile included), the peer once only on the big clip (``--describe`` runs only these);
* a 100,000 channels x 20 keys file (``--quick`` skips it) loaded in a fresh process: its peak
  resident memory (target under 2 GB, beside ``json.load`` alone), and ``format.dumps`` and
  ``mc.save`` of it against ``json.dumps`` of the same document (target: at least half its speed).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
if str(SRC) not in sys.path:
    sys.path.insert(0, str(SRC))

import motioncurves as mc  # noqa: E402
from motioncurves import format as fmt  # noqa: E402

KINDS = ("auto_clamped", "linear", "free")


def document(kind: str, n_channels: int, n_keys: int = 20, seed: int = 0) -> str:
    """A document of ``n_channels`` channels of ``n_keys`` keys of one kind, as a user writes it."""
    rng = np.random.default_rng(seed)
    chans = {}
    for c in range(n_channels):
        t = np.cumsum(rng.uniform(1, 5, n_keys)).round(3).tolist()
        v = rng.normal(size=n_keys).round(4).tolist()
        if kind == "free":
            keys = [{"t": a, "v": b, "tangent": "free", "in": [-0.5, 0.1], "out": [0.5, -0.1]}
                    for a, b in zip(t, v, strict=True)]
        elif kind == "linear":
            keys = [{"t": a, "v": b, "interp": "linear"} for a, b in zip(t, v, strict=True)]
        else:
            keys = [{"t": a, "v": b} for a, b in zip(t, v, strict=True)]
        chans[f"node{c // 10}.ch{c % 10}"] = {"keys": keys}
    return json.dumps({"motioncurves": 1, "fps": 24, "channels": chans})


def side_by_side(fns: list[Callable[[], object]], repeat: int) -> list[tuple[float, float]]:
    """(median wall seconds, median CPU seconds) of each function, timed in turn."""
    for f in fns:
        f()
    walls: list[list[float]] = [[] for _ in fns]
    cpus: list[list[float]] = [[] for _ in fns]
    for _ in range(repeat):
        for i, f in enumerate(fns):
            w0, c0 = time.perf_counter(), time.process_time()
            f()
            cpus[i].append(time.process_time() - c0)
            walls[i].append(time.perf_counter() - w0)
    return [(statistics.median(w), statistics.median(c)) for w, c in zip(walls, cpus, strict=True)]


def _row(name: str, ours: tuple[float, float], peer: tuple[float, float], peer_name: str, target: str,
         invert: bool = False) -> dict[str, Any]:
    rw, rc = ours[0] / peer[0], ours[1] / peer[1]
    if invert:  # a speed ratio: the peer's time over ours
        rw, rc = 1 / rw, 1 / rc
    print(f"  {name:<48} {ours[0] * 1e3:9.1f} ms  {peer_name:<26} {peer[0] * 1e3:9.1f} ms  "
          f"ratio {rw:5.2f} wall, {rc:5.2f} CPU   (target {target})", flush=True)
    return {"case": name, "ms": ours[0] * 1e3, "cpu_ms": ours[1] * 1e3, "peer": peer_name, "peer_ms": peer[0] * 1e3,
            "peer_cpu_ms": peer[1] * 1e3, "ratio_wall": rw, "ratio_cpu": rc, "target": target}


def _py(code: str, env: dict[str, str] | None = None, timeout: float = 1800) -> str:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(SRC) + os.pathsep + e.get("PYTHONPATH", "")
    e.update(env or {})
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=e, timeout=timeout)
    if res.returncode != 0:
        raise RuntimeError(res.stderr[-4000:])
    return res.stdout.strip().splitlines()[-1]


def loads_cases(repeat: int, rows: list[dict[str, Any]], tmp: Path) -> None:
    for kind in KINDS:
        text = document(kind, 10_000)
        (ours, peer) = side_by_side([lambda t=text: mc.loads(t), lambda t=text: json.loads(t)], repeat)
        rows.append(_row(f"mc.loads 10,000 x 20 {kind} ({len(text) / 1e6:.1f} MB)", ours, peer, "json.loads",
                         "<= 3x"))
        path = tmp / f"{kind}.json"
        path.write_text(text)
        code = ("import time, numpy as np, motioncurves as mc\n"
                f"text = open({str(path)!r}).read()\n"
                "w0 = time.perf_counter(); clip = mc.loads(text); w1 = time.perf_counter()\n"
                "clip.sample(np.arange(240.0)); w2 = time.perf_counter()\n"
                "print(w1 - w0, w2 - w1)")
        first = [float(x) for x in _py(code).split()]
        print(f"  {'  first clip.sample(240 frames) after it, fresh process':<48} {first[1] * 1e3:9.1f} ms  "
              f"(loads there {first[0] * 1e3:.0f} ms; target <= 500 ms)", flush=True)
        rows.append({"case": f"first clip.sample 10,000 x 240 after loads ({kind})", "ms": first[1] * 1e3,
                     "loads_ms": first[0] * 1e3, "target": "<= 500 ms"})
        clip = mc.loads(text)
        data = json.loads(fmt.dumps(clip))
        (ours, peer) = side_by_side([lambda c=clip: fmt.dumps(c), lambda d=data: json.dumps(d)], max(3, repeat // 2))
        rows.append(_row(f"format.dumps of it ({kind})", ours, peer, "json.dumps", ">= 0.5x its speed", invert=True))


def _bvh_text(n_joints: int, frames: int, seed: int = 0) -> str:
    rng = np.random.default_rng(seed)
    lines = ["HIERARCHY", "ROOT j0", "{", "\tOFFSET 0 0 0",
             "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"]
    for j in range(1, n_joints):
        lines += [f"\tJOINT j{j}", "\t{", "\t\tOFFSET 0 1 0", "\t\tCHANNELS 3 Zrotation Xrotation Yrotation",
                  "\t\tEnd Site", "\t\t{", "\t\t\tOFFSET 0 1 0", "\t\t}", "\t}"]
    lines += ["}", "MOTION", f"Frames: {frames}", "Frame Time: 0.0333333"]
    cols = 6 + 3 * (n_joints - 1)
    motion = np.cumsum(rng.normal(0, 1, (frames, cols)), axis=0).round(4)
    lines += [" ".join(f"{x:.4f}" for x in row) for row in motion]
    return "\n".join(lines) + "\n"


def reader_cases(repeat: int, rows: list[dict[str, Any]], tmp: Path) -> None:
    from motioncurves.io import read_any, write_any

    # BVH: 33 joints (102 channels) x 1,000 frames = 102,000 keys
    bvh = tmp / "big.bvh"
    text = _bvh_text(33, 1000)
    bvh.write_text(text)
    raw = bvh.read_bytes()
    body = raw[raw.index(b"Frame Time"):].split(b"\n", 1)[1]
    n_keys = sum(len(c.columns.t) for c in read_any(bvh).channels.values())
    (ours, peer) = side_by_side([lambda: read_any(bvh), lambda: np.array(body.split(), dtype=float)], repeat)
    rows.append(_row(f"read BVH, {n_keys:,} keys ({len(raw) / 1e6:.1f} MB)", ours, peer, "numpy parse of its numbers",
                     "<= 2x"))
    # glTF: 100 nodes x translation xyz x 334 keys
    rng = np.random.default_rng(1)
    t = np.arange(334) / 24.0
    chans = {f"node{i}.translation.{ax}": mc.Curve([mc.Key(float(a), float(b), "linear", "vector")
                                                    for a, b in zip(t, rng.normal(size=334), strict=True)])
             for i in range(100) for ax in "xyz"}
    clip = mc.Clip(chans, fps=24.0, time_unit="second")
    for ext in (".glb", ".gltf"):
        path = tmp / f"big{ext}"
        write_any(clip, path)
        raw = path.read_bytes()
        got = [c.columns.v for c in read_any(path).channels.values()]
        arrays = gltf_arrays_pygltflib(path)
        assert sum(a.size for a in arrays[1::2]) == sum(len(v) for v in got), "the peer reads other accessors"
        (ours, peer, least) = side_by_side([lambda p=path: read_any(p), lambda p=path: gltf_arrays_pygltflib(p),
                                            lambda b=raw: gltf_arrays_json(b)], repeat)
        rows.append(_row(f"read glTF ({ext}), 100,200 keys ({len(raw) / 1e6:.1f} MB)", ours, least,
                         "json.loads + np.frombuffer", "<= 2x"))
        rows.append(_row(f"  the same against pygltflib ({ext}; context)", ours, peer,
                         "pygltflib.load + np.frombuffer", "(no target)"))
    gltf_rotation_case(repeat, rows, tmp)
    fbx_case(repeat, rows)
    maya_cases(repeat, rows, tmp)
    usd_case(repeat, rows, tmp)
    usd_notes_case(repeat, rows, tmp)


def gltf_rotation_case(repeat: int, rows: list[dict[str, Any]], tmp: Path) -> None:
    """``read_any`` of a ``.glb`` of 300 rotation channels x 334 slerp keys (100,200 keys)
    against pygltflib reading its accessors, beside the per-key path (a QuaternionKey per key)."""
    from motioncurves.io import gltf, read_any, write_any
    from motioncurves.quaternion import QuaternionCurve

    rng = np.random.default_rng(6)
    t = np.arange(334) / 24.0
    chans = {}
    for i in range(300):
        q = rng.normal(size=(334, 4))
        q /= np.linalg.norm(q, axis=1, keepdims=True)
        chans[f"node{i}.rotation"] = QuaternionCurve.of_arrays(t, q)
    path = tmp / "rotations.glb"
    write_any(mc.Clip(chans, fps=24.0, time_unit="second"), path)
    raw = path.read_bytes()
    n_keys = sum(len(c.times) for c in read_any(path).channels.values())
    (ours, per_key, peer, least) = side_by_side([lambda: read_any(path),
                                                 lambda: gltf._read_doc(gltf._load(path), per_key=True),
                                                 lambda: gltf_arrays_pygltflib(path),
                                                 lambda: gltf_arrays_json(raw)], repeat)
    rows.append(_row(f"read glTF rotations (.glb), {n_keys:,} keys ({len(raw) / 1e6:.1f} MB)", ours, least,
                     "json.loads + np.frombuffer", "<= 2x"))
    rows.append(_row("  the same against pygltflib (rotations; context)", ours, peer,
                     "pygltflib.load + np.frombuffer", "(no target)"))
    rows.append(_row("  the same against its per-key path (rotations)", ours, per_key, "QuaternionKey per key",
                     "(no target)"))


def maya_numbers(text: str, anim: bool) -> list[np.ndarray]:
    """The peer of reading a Maya file: the numbers of every curve's keys found by a regular
    expression and parsed by numpy, the least a reader does with the text. In a ``.ma``, every
    key array statement (``setAttr -s N ".ktv[a:b]" ...;`` and ``.kit``, ``.kot``, ``.kix``,
    ``.kiy``, ``.kox``, ``.koy``, ``.kl``: times, values, tangent types and tangents, the lock
    flags' yes/no as booleans) is one array; in an ``.anim``, every number of every key line of a
    ``keys { ... }`` block (time, value, the lock and breakdown flags, the fixed tangents' angles
    and weights) is one array per block. Not included: the curve names, connections and
    settings, the tangent type words of an ``.anim``."""
    import re

    if anim:
        number = re.compile(r"(?<![A-Za-z])-?[0-9][0-9.e+-]*")
        return [np.array(number.findall(b), dtype=float) for b in re.findall(r"keys \{\n(.*?)\}", text, re.S)]
    out = []
    for attr, body in re.findall(r'"\.(k[a-z]+)\[[^\]]*\]"\s+([^;]*);', text):
        toks = body.split()
        out.append(np.array(toks) == "yes" if attr == "kl" else np.array(toks, dtype=float))
    return out


def maya_cases(repeat: int, rows: list[dict[str, Any]], tmp: Path) -> None:
    """``read_maya`` of a 1,000-channel ``.ma`` and ``.anim`` (about 15 keys each, Maya spline
    tangents) against :func:`maya_numbers`, beside the per-key path (a Key object per key)."""
    from motioncurves.io import maya, write_any

    rng = np.random.default_rng(2)
    chans = {}
    for c in range(1000):
        t = np.unique(np.cumsum(rng.uniform(1, 5, 20)).round(0))
        chans[f"n{c}.translateX"] = mc.Curve([mc.Key(float(a), float(b), tangent="maya_spline")
                                              for a, b in zip(t, rng.normal(size=len(t)).round(4), strict=True)])
    clip = mc.Clip(chans, fps=24.0)
    for ext in (".ma", ".anim"):
        path = tmp / f"big{ext}"
        write_any(clip, path)
        text = path.read_text()
        anim = ext == ".anim"
        read = maya._read_anim if anim else maya._read_ma
        got = read(text, str(path))
        numbers_per_key = 5 if anim else 9  # (.anim: t, v, three flags; .ma: ktv pair, two types, four tangents, lock)
        n_numbers = sum(len(a) for a in maya_numbers(text, anim))
        assert n_numbers == numbers_per_key * sum(c.n_keys for c in got.channels.values())
        (ours, per_key, peer) = side_by_side([lambda p=path: maya.read_maya(p),
                                              lambda t=text, r=read, p=path: r(t, str(p), per_key=True),
                                              lambda t=text, a=anim: maya_numbers(t, a)], repeat)
        n_keys = sum(c.n_keys for c in got.channels.values())
        rows.append(_row(f"read Maya {ext}, 1,000 channels, {n_keys:,} keys", ours, peer, "regex + numpy of its keys",
                         "<= 2x"))
        rows.append(_row(f"  the same against its per-key path ({ext})", ours, per_key, "Key objects per key",
                         "(no target)"))


def usd_knots(path: Path) -> list[np.ndarray]:
    """The peer of reading a USD file: ``pxr.Usd`` opens the stage and every spline's knots are
    read through ``pxr.Ts`` into numpy, as a script reads the same attributes: what the reader needs
    of a knot (time, value, both tangent slopes and widths, the next interpolation, whether it is
    dual valued, both tangent algorithms where Ts has them)."""
    from pxr import Sdf, Usd

    layer = Sdf.Layer.Find(str(path))
    if layer is not None:
        layer.Reload(force=True)
    stage = Usd.Stage.Open(str(path), Usd.Stage.LoadNone)
    out = []
    for prim in stage.TraverseAll():
        for attr in prim.GetAttributes():
            if attr.HasSpline():
                knots = list(attr.GetSpline().GetKnots().values())
                rows = [(k.GetTime(), k.GetValue(), k.GetPreTanSlope(), k.GetPostTanSlope(), k.GetPreTanWidth(),
                         k.GetPostTanWidth(), k.IsDualValued()) for k in knots]
                modes = [k.GetNextInterpolation() for k in knots]  # enums, kept as objects
                if knots and hasattr(knots[0], "GetPreTanAlgorithm"):
                    modes += [(k.GetPreTanAlgorithm(), k.GetPostTanAlgorithm()) for k in knots]
                out.append(np.array(rows, dtype=float))
    return out


def usd_case(repeat: int, rows: list[dict[str, Any]], tmp: Path) -> None:
    """``read_usd`` of 1,000 spline attributes of 20 free Bezier knots against :func:`usd_knots`,
    beside the per-key path (a Key object per knot)."""
    try:
        from pxr import Ts  # noqa: F401
    except ImportError:
        print("  read USD: usd-core is not installed (skipped)", flush=True)
        return
    from motioncurves.io import write_any
    from motioncurves.io.usd import read_usd

    rng = np.random.default_rng(4)
    chans = {}
    for c in range(1000):
        t = np.cumsum(rng.integers(1, 5, 20)).astype(float)
        chans[f"/N{c}.tx"] = mc.Curve([mc.Key(float(a), float(b), tangent="free", in_handle=(-0.5, 0.1),
                                              out_handle=(0.5, -0.1))
                                       for a, b in zip(t, rng.normal(size=20).round(4), strict=True)])
    path = tmp / "big.usda"
    write_any(mc.Clip(chans, fps=24.0), path)
    n_keys = sum(c.n_keys for c in read_usd(path).channels.values())
    assert sum(len(a) for a in usd_knots(path)) == n_keys
    (ours, per_key, peer) = side_by_side([lambda: read_usd(path), lambda: read_usd(path, per_key=True),
                                          lambda: usd_knots(path)], repeat)
    rows.append(_row(f"read USD, 1,000 splines, {n_keys:,} knots", ours, peer, "pxr.Usd + Ts knots to numpy",
                     "<= 2x"))
    rows.append(_row("  the same against its per-key path (USD)", ours, per_key, "Key objects per knot",
                     "(no target)"))


def _usd_notes_by_reopening(file: str, clip: Any) -> list[Any]:
    """The USD notes as ``motioncurves.io._notes`` gathered them before they were recorded during the
    read (kept here, verbatim in what it does, as the old side of :func:`usd_notes_case`): the stage
    opened again and every attribute of every prim asked for its time samples."""
    from pxr import Usd

    from motioncurves.errors import FormatError
    from motioncurves.io.usd import _SCALAR_TYPES, _under

    stage = Usd.Stage.Open(file, Usd.Stage.LoadNone)
    out: list[Any] = []
    have = clip.channels
    for prim in stage.TraverseAll():
        ppath = str(prim.GetPath())
        if not _under(ppath, None):
            continue
        for attr in prim.GetAttributes():
            name = f"{ppath}.{attr.GetName()}"
            if name in have or attr.GetNumTimeSamples() == 0:
                continue
            ty = str(attr.GetTypeName())
            why = "" if ty in _SCALAR_TYPES else ": motioncurves reads spline-valued attributes and time-sampled " \
                f"{', '.join(_SCALAR_TYPES)} ones"
            out.append(FormatError(f"time samples of type {ty} not read{why}", file=file, channel=name))
    return out


def usd_notes_case(repeat: int, rows: list[dict[str, Any]], tmp: Path) -> None:
    """``read_clips`` of a USD shot (200 spline attributes, 100 prims with time-sampled ``double3``
    translations it notes, each a transform op order too) against the same read with its notes
    gathered as before, by opening the stage again (:func:`_usd_notes_by_reopening`)."""
    try:
        from pxr import Ts  # noqa: F401
    except ImportError:
        print("  read USD notes: usd-core is not installed (skipped)", flush=True)
        return
    from motioncurves.io import read_clips, write_any
    from motioncurves.io.usd import read_usd

    rng = np.random.default_rng(5)
    chans = {f"/S{c}.tx": mc.Curve([mc.Key(float(a), float(b)) for a, b in
                                    zip(np.cumsum(rng.integers(1, 5, 10)), rng.normal(size=10), strict=True)])
             for c in range(200)}
    splines = tmp / "splines.usda"
    write_any(mc.Clip(chans, fps=24.0), splines)
    text = splines.read_text() + "".join(
        f'\ndef Xform "T{i}"\n{{\n    double3 xformOp:translate.timeSamples = {{ 0: (0, 0, 0), 10: ({i}, 2, 3) }}\n'
        f'    uniform token[] xformOpOrder = ["xformOp:translate"]\n}}\n' for i in range(100))
    path = tmp / "shot.usda"
    path.write_text(text)
    got = read_clips(path)
    assert len(got.notes) == 100 and [str(n) for n in got.notes] == \
        [str(n) for n in _usd_notes_by_reopening(str(path), read_usd(path))]

    def before() -> object:
        clip = read_usd(path)
        return _usd_notes_by_reopening(str(path), clip)

    (ours, old, read) = side_by_side([lambda: read_clips(path), before, lambda: read_usd(path)], repeat)
    rows.append(_row("read_clips USD, 200 splines + 100 noted (notes in the read)", ours, old,
                     "the stage opened again for them", "< 1x"))
    rows.append(_row("  the same against read_usd alone (the notes' cost)", ours, read, "read_usd", "(no target)"))


def fbx_case(repeat: int, rows: list[dict[str, Any]]) -> None:
    """``read_fbx`` of the largest FBX test file against ufbx reading the same curves in this
    process (``ufbx.load_file`` and every key's time, value, interpolation and handles: what
    ``read_fbx``'s child process does before the curves are built)."""
    try:
        import ufbx  # noqa: F401
    except ImportError:
        print("  read FBX: ufbx is not installed (skipped)", flush=True)
        return
    from motioncurves.io._ufbx_extract import extract
    from motioncurves.io.fbx import read_fbx

    path = max((ROOT / "tests" / "data" / "fbx").glob("*.fbx"), key=lambda p: p.stat().st_size)
    n_keys = sum(c.n_keys for clip in read_fbx(path).values() for c in clip.channels.values())
    (ours, peer) = side_by_side([lambda: read_fbx(path), lambda: extract(str(path))], repeat)
    rows.append(_row(f"read FBX {path.name[:24]}, {n_keys} keys", ours, peer, "ufbx.load_file + its keys",
                     "<= 2x"))


_GLTF_DTYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_GLTF_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def _accessor_arrays(doc: Any, buffer_of: Callable[[int], bytes]) -> list[np.ndarray]:
    """The input and output accessors of every animation sampler of a glTF document (pygltflib's
    dataclasses or the plain JSON, read alike) as float64 arrays, as a script reads them with
    ``np.frombuffer`` (tightly packed accessors, no sparse or normalized data: what the writer makes)."""
    def get(x: Any, name: str) -> Any:
        return x.get(name) if isinstance(x, dict) else getattr(x, name)

    out = []
    accessors, views = get(doc, "accessors"), get(doc, "bufferViews")
    for anim in get(doc, "animations") or []:
        for s in get(anim, "samplers"):
            for ai in (get(s, "input"), get(s, "output")):
                acc = accessors[ai]
                view = views[get(acc, "bufferView")]
                offset = (get(view, "byteOffset") or 0) + (get(acc, "byteOffset") or 0)
                width = _GLTF_WIDTH[get(acc, "type")]
                a = np.frombuffer(buffer_of(get(view, "buffer")), _GLTF_DTYPES[get(acc, "componentType")],
                                  get(acc, "count") * width, offset)
                out.append(a.reshape(-1, width).astype(np.float64))
    return out


def _data_uri(uri: str) -> bytes:
    import base64

    return base64.b64decode(uri.split(",", 1)[1])


def gltf_arrays_pygltflib(path: Path) -> list[np.ndarray]:
    """The peer of reading a glTF: ``pygltflib.GLTF2.load`` and ``np.frombuffer`` of the sampler
    accessors (the GLB binary chunk, or the buffer's data URI decoded)."""
    import pygltflib

    g = pygltflib.GLTF2.load(str(path))
    blob = g.binary_blob()
    buffers = [blob if b.uri is None else _data_uri(b.uri) for b in g.buffers]
    return _accessor_arrays(g, buffers.__getitem__)


def gltf_arrays_json(raw: bytes) -> list[np.ndarray]:
    """The least a glTF reader does: ``json.loads`` of the JSON and ``np.frombuffer`` of the
    sampler accessors."""
    if raw[:4] == b"glTF":
        length = int.from_bytes(raw[12:16], "little")
        doc = json.loads(raw[20:20 + length])
        blob = raw[28 + length:28 + length + int.from_bytes(raw[20 + length:24 + length], "little")]
    else:
        doc = json.loads(raw)
        blob = b""
    buffers = [blob if "uri" not in b else _data_uri(b["uri"]) for b in doc["buffers"]]
    return _accessor_arrays(doc, buffers.__getitem__)


_BIG = """
import json, resource, sys, time
import numpy as np
which = sys.argv[1]
path = sys.argv[2]
t0 = time.perf_counter(); c0 = time.process_time()
if which == "json":
    data = json.load(open(path))
else:
    import motioncurves as mc
    clip = mc.load(path)
wall, cpu = time.perf_counter() - t0, time.process_time() - c0
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
out = {"load_s": wall, "load_cpu_s": cpu, "peak_bytes": peak}
if which != "json":
    from motioncurves import format as fmt
    t0 = time.perf_counter(); c0 = time.process_time(); text = fmt.dumps(clip)
    out["dumps_s"], out["dumps_cpu_s"] = time.perf_counter() - t0, time.process_time() - c0
    del text
    t0 = time.perf_counter(); c0 = time.process_time(); clip.save(path + ".saved.json")
    out["save_s"], out["save_cpu_s"] = time.perf_counter() - t0, time.process_time() - c0
    data = json.load(open(path + ".saved.json"))
    t0 = time.perf_counter(); c0 = time.process_time(); json.dumps(data)
    out["json_dumps_s"], out["json_dumps_cpu_s"] = time.perf_counter() - t0, time.process_time() - c0
    out["peak_after_bytes"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps(out))
"""


def built_save_case(repeat: int, rows: list[dict[str, Any]], tmp: Path, n_channels: int = 10_000) -> None:
    """Writing a clip built from Curve objects (not loaded): ``format.dumps`` and ``mc.save`` of a
    fresh 10,000 x 20 clip (its keys resolved and written in bulk on the way) against
    ``json.dumps`` of its document, beside ``format.dumps`` of the same clip loaded. Every repeat
    builds new Curve objects (a curve keeps its bulk results once written), outside the timing."""
    text = document("auto_clamped", n_channels, seed=3)
    data = json.loads(text)
    keys = {name: [mc.Key(k["t"], k["v"]) for k in ch["keys"]] for name, ch in data["channels"].items()}

    def fresh() -> mc.Clip:
        return mc.Clip({name: mc.Curve(ks) for name, ks in keys.items()}, fps=24.0)

    loaded = mc.loads(fmt.dumps(fresh()))
    doc = json.loads(fmt.dumps(loaded))
    out = tmp / "built.json"
    times: dict[str, list[tuple[float, float]]] = {"dumps": [], "save": [], "loaded": [], "json": []}
    for _ in range(repeat):
        for name in times:
            clip = fresh() if name in ("dumps", "save") else None
            w0, c0 = time.perf_counter(), time.process_time()
            if name == "dumps":
                fmt.dumps(clip)  # type: ignore[arg-type]
            elif name == "save":
                clip.save(out)  # type: ignore[union-attr]
            elif name == "loaded":
                fmt.dumps(loaded)
            else:
                json.dumps(doc)
            times[name].append((time.perf_counter() - w0, time.process_time() - c0))
    best = {k: (min(w for w, _ in v), min(c for _, c in v)) for k, v in times.items()}
    label = f"{n_channels:,} x 20 clip built from Curve objects"
    rows.append(_row(f"format.dumps of a {label}", best["dumps"], best["json"], "json.dumps", ">= 0.5x its speed",
                     invert=True))
    rows.append(_row(f"mc.save of a {label}", best["save"], best["json"], "json.dumps", ">= 0.5x its speed",
                     invert=True))
    rows.append(_row("  format.dumps of it built vs loaded", best["dumps"], best["loaded"], "format.dumps (loaded)",
                     "comparable"))


def big_case(rows: list[dict[str, Any]], tmp: Path) -> None:
    path = tmp / "big100k.json"
    with open(path, "w") as f:
        f.write(document("auto_clamped", 100_000))
    size = path.stat().st_size
    e = dict(os.environ)
    e["PYTHONPATH"] = str(SRC) + os.pathsep + e.get("PYTHONPATH", "")
    res = {}
    for which in ("json", "mc"):
        r = subprocess.run([sys.executable, "-c", _BIG, which, str(path)], capture_output=True, text=True, env=e,
                           timeout=3600)
        if r.returncode != 0:
            raise RuntimeError(r.stderr[-4000:])
        res[which] = json.loads(r.stdout.strip().splitlines()[-1])
    m, j = res["mc"], res["json"]
    print(f"  mc.load 100,000 x 20 ({size / 1e6:.0f} MB): {m['load_s']:.1f} s, peak memory "
          f"{m['peak_bytes'] / 1e9:.2f} GB (json.load alone {j['load_s']:.1f} s, "
          f"{j['peak_bytes'] / 1e9:.2f} GB; target < 2 GB)", flush=True)
    print(f"  peak memory after format.dumps and mc.save of it: {m['peak_after_bytes'] / 1e9:.2f} GB "
          "(target < 2 GB)", flush=True)
    rows.append({"case": "mc.load 100,000 x 20 peak memory", "peak_gb": m["peak_bytes"] / 1e9,
                 "peak_after_save_gb": m["peak_after_bytes"] / 1e9,
                 "json_peak_gb": j["peak_bytes"] / 1e9, "load_s": m["load_s"], "json_load_s": j["load_s"],
                 "target": "< 2 GB"})
    for name, key in (("format.dumps", "dumps"), ("mc.save", "save")):
        ours = (m[f"{key}_s"], m[f"{key}_cpu_s"])
        peer = (m["json_dumps_s"], m["json_dumps_cpu_s"])
        rows.append(_row(f"{name} of the 100,000-channel clip", ours, peer, "json.dumps", ">= 0.5x its speed",
                         invert=True))


def fresh_side_by_side(make: Callable[[], Any], fns: list[Callable[[Any], object]],
                       repeats: list[int]) -> list[tuple[float, float]]:
    """(median wall, median CPU seconds) of each ``fn(make())``, ``make()`` untimed, in turn;
    ``repeats[i]`` times for fn i."""
    walls: list[list[float]] = [[] for _ in fns]
    cpus: list[list[float]] = [[] for _ in fns]
    for r in range(max(repeats)):
        for i, f in enumerate(fns):
            if r >= repeats[i]:
                continue
            arg = make()
            w0, c0 = time.perf_counter(), time.process_time()
            f(arg)
            cpus[i].append(time.process_time() - c0)
            walls[i].append(time.perf_counter() - w0)
    return [(statistics.median(w), statistics.median(c)) for w, c in zip(walls, cpus, strict=True)]


def describe_cases(repeat: int, rows: list[dict[str, Any]]) -> None:
    from motioncurves.analysis import describe_clip
    from motioncurves.io import read_any

    sys.path.insert(0, str(ROOT / "tests"))
    from describe_reference import describe_clip as per_channel

    walk = ROOT / "tests" / "data" / "bvh" / "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh"
    ours, peer = fresh_side_by_side(lambda: read_any(walk), [describe_clip, per_channel], [repeat, repeat])
    rows.append(_row("describe_clip, PyMO walk (72 x 1,064 keys)", ours, peer, "per-channel (before)",
                     "faster", invert=True))
    text = document("auto_clamped", 10_000)
    ours, peer = fresh_side_by_side(lambda: mc.loads(text), [describe_clip, per_channel], [max(3, repeat // 2), 1])
    rows.append(_row("describe_clip, 10,000 channels x 20 keys", ours, peer, "per-channel (before), once",
                     "faster", invert=True))


def run(quick: bool = False, repeat: int | None = None, readers_only: bool = False,
        only_describe: bool = False) -> list[dict[str, Any]]:
    """Every case (``readers_only``: the readers' rows alone, ``only_describe``: the describe_clip
    rows alone); returns the rows (also printed)."""
    repeat = repeat or (3 if quick else 7)
    rows: list[dict[str, Any]] = []
    print(f"load and compile (benchmarks/bench_load.py); load average {os.getloadavg()[0]:.2f}", flush=True)
    if only_describe:
        describe_cases(repeat, rows)
        print(f"  load average at the end {os.getloadavg()[0]:.2f}", flush=True)
        return rows
    with tempfile.TemporaryDirectory() as tmp:
        if readers_only:
            reader_cases(repeat, rows, Path(tmp))
            print(f"  load average at the end {os.getloadavg()[0]:.2f}", flush=True)
            return rows
        describe_cases(repeat, rows)
        loads_cases(repeat, rows, Path(tmp))
        reader_cases(repeat, rows, Path(tmp))
        built_save_case(max(2, repeat // 2), rows, Path(tmp), 2_000 if quick else 10_000)
        if not quick:
            big_case(rows, Path(tmp))
    print(f"  load average at the end {os.getloadavg()[0]:.2f}", flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_load", description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats, no 100,000-channel file")
    ap.add_argument("--readers", action="store_true", help="only the file readers' rows (glTF, BVH, FBX, Maya, USD)")
    ap.add_argument("--repeat", type=int, default=None)
    ap.add_argument("--describe", action="store_true", help="only the describe_clip cases")
    ap.add_argument("--json", metavar="FILE", help="write the rows as JSON")
    args = ap.parse_args(argv)
    load0 = os.getloadavg()
    rows = run(args.quick, args.repeat, args.readers, args.describe)
    if args.json:
        Path(args.json).write_text(json.dumps({"rows": rows, "loadavg_start": load0, "loadavg_end": os.getloadavg()},
                                              indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())

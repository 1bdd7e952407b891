"""Opening a file in the editor: the document the page loads is built from the loaded clip's key
table as it is (no Key objects made), and is the same, column for column, as the document built
from the curves' Key objects."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_columns import PHASES, _examples, compilable, curves

import motioncurves as mc
from motioncurves import format as fmt
from motioncurves import museum
from motioncurves.curve import Curve
from motioncurves.editor import geometry
from motioncurves.editor.service import EditorService
from motioncurves.editor.session import EditorSession
from motioncurves.quaternion import QuaternionCurve, QuaternionKey


def _same_models(a: list[geometry.ChannelModel], b: list[geometry.ChannelModel]) -> None:
    assert [m.name for m in a] == [m.name for m in b]
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x.keys, y.keys)  # (NaN where no dual value, on both sides)
        np.testing.assert_array_equal(x.segs, y.segs)
        assert x.info == y.info and x.ends == y.ends and x.value_range == y.value_range


@settings(max_examples=_examples(25), deadline=None, phases=PHASES, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(curves(), min_size=1, max_size=6))
def test_the_document_of_a_loaded_clip_is_that_of_its_keys(chans: list[Curve]) -> None:
    """Every interpolation, tangent mode, dual value, easing direction and TCB parameter: the
    table's columns give the key block and parameters the Key objects give."""
    chans = [c.replace(frames_per_unit=1.0) for c in chans if compilable(c)]
    if not chans:
        return
    back = mc.loads(fmt.dumps(mc.Clip({f"c{i}": c for i, c in enumerate(chans)})))
    for name, c in back.channels.items():
        backed = "keys" not in c.__dict__  # (a few channels, such as a lone cycling key, load key by key)
        from_table = geometry.channel_models(name, c)
        assert backed == ("keys" not in c.__dict__)
        from_keys = geometry.channel_models(name, Curve(c.keys, weighted=c.weighted, auto_smoothing=c.auto_smoothing,
                                                        anti_regression=c.anti_regression, pre=c.pre, post=c.post,
                                                        frames_per_unit=c.frames_per_unit))
        _same_models(from_table, from_keys)


def test_opening_a_big_file_makes_no_key_objects(tmp_path: Path) -> None:
    """The editor's open path (the session, the ``/document`` frame) leaves the loaded curves
    backed by their table: 100,000 Key objects cost seconds on a loaded machine."""
    rng = np.random.default_rng(3)
    doc: dict[str, Any] = {"motioncurves": 1, "fps": 24, "channels": {}}
    for c in range(20):
        t = np.arange(300) * 2.0
        v = np.round(np.sin(t * rng.uniform(0.01, 0.05)) * rng.uniform(1, 9), 5)
        doc["channels"][f"obj{c // 5}.ch{c % 5}"] = {"keys": [{"t": a, "v": b} for a, b in zip(t.tolist(), v.tolist(),
                                                                                             strict=True)]}
    path = tmp_path / "big.json"
    path.write_text(json.dumps(doc))
    session = EditorSession(path)
    frame = EditorService(session).document()
    assert len(frame) > 20 * 300 * 6 * 8  # (the compact layout's six float64 key columns at least)
    assert all("keys" not in c.__dict__ for c in session.clip.channels.values())
    ids = session.key_ids(session.clip.channels["obj1.ch2"])
    assert ids is not None and len(ids) == 300


def _compact_round_trip(models: list[geometry.ChannelModel]) -> None:
    """The compact document (geometry.pack(compact=True), what /document sends) read back as the
    page reads it (geometry.unpack, model.js unpackModel) is every model's rows bit for bit."""
    descs, data = geometry.pack(models, compact=True)
    whole = len(geometry.pack(models)[1])
    assert len(data) <= whole
    rows = geometry.unpack(descs, np.frombuffer(data, "<f8"))
    assert list(rows) == [m.name for m in models]
    for m in models:
        keys, segs = rows[m.name]
        assert keys.shape == m.keys.shape and segs.shape == m.segs.shape
        assert keys.tobytes() == np.ascontiguousarray(m.keys, "<f8").tobytes()  # (NaN bits and -0.0 included)
        assert segs.tobytes() == np.ascontiguousarray(m.segs, "<f8").tobytes()


@settings(max_examples=_examples(25), deadline=None, phases=PHASES, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(curves(), min_size=1, max_size=6))
def test_the_compact_document_rebuilds_every_model_bit_for_bit(chans: list[Curve]) -> None:
    """Every interpolation, tangent mode, dual value, easing and extrapolation, loaded (table
    backed) and with stable ids or none: the compact layout loses no bit."""
    chans = [c.replace(frames_per_unit=1.0) for c in chans if compilable(c)]
    if not chans:
        return
    back = mc.loads(fmt.dumps(mc.Clip({f"c{i}": c for i, c in enumerate(chans)})))
    models = [m for i, (name, c) in enumerate(back.channels.items())
              for m in geometry.channel_models(name, c, None if i % 2 else np.arange(100, 100 + len(c.keys)))]
    _compact_round_trip(models)


def test_the_compact_document_of_the_museum_and_of_rotations() -> None:
    """The museum's curves (B-splines, eased and approximated segments, dual values, huge
    times) and a rotation channel's four components, in one block."""
    clip = museum.clip()
    models = [m for name, c in clip.channels.items() for m in geometry.channel_models(name, c)]
    s = np.sqrt(0.5)
    q = QuaternionCurve([QuaternionKey(0.0, (0, 0, 0, 1)), QuaternionKey(10.0, (s, 0, 0, s), interp="constant"),
                         QuaternionKey(25.0, (0, s, 0, s))], post="cycle")
    models += geometry.channel_models("rig.rot", q, np.arange(3))
    assert {m.kind for m in models} == {"keys", "bspline", "quaternion"}
    _compact_round_trip(models)
    # a clip of automatic tangents goes in about half the bytes (thirds, ids and codes derived)
    t = np.arange(200.0)
    auto = mc.Curve([mc.Key(float(a), float(np.sin(a / 7))) for a in t])
    ms = geometry.channel_models("a.tx", auto, np.arange(200))
    assert len(geometry.pack(ms, compact=True)[1]) < 0.6 * len(geometry.pack(ms)[1])

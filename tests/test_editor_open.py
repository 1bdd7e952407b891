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
from motioncurves.curve import Curve
from motioncurves.editor import geometry
from motioncurves.editor.service import EditorService
from motioncurves.editor.session import EditorSession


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
    assert len(frame) > 20 * 300 * len(geometry.KEY_COLUMNS) * 8
    assert all("keys" not in c.__dict__ for c in session.clip.channels.values())
    ids = session.key_ids(session.clip.channels["obj1.ch2"])
    assert ids is not None and len(ids) == 300

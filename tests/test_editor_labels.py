"""What the editor shows as text, in real Chromium: values read from float32 files (glTF) with
the precision they hold, not their float64 noise; marker labels that never overlap."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from editor_support import Editor

F32 = [float(np.float32(x)) for x in (0.3, 1.2345679, -2.1)]  # 0.30000001192092896, ...


def test_values_and_marker_labels(browser: Any, tmp_path: Path) -> None:
    keys = [{"t": 0, "v": F32[0]}, {"t": 10, "v": F32[1]}, {"t": 20, "v": F32[2]}, {"t": 30, "v": 0.1234567891234},
            {"t": 40, "v": 0.1 + 0.2}]
    markers = [{"frame": 10, "name": "contact left foot down"}, {"frame": 12, "name": "passing position"},
               {"frame": 13, "name": "x"}, {"frame": 30, "name": "apex"}]
    path = tmp_path / "labels.json"
    path.write_text(json.dumps({"motioncurves": 1, "fps": 24, "meta": {"markers": markers},
                                "channels": {"node.translation.x": {"keys": keys}}}))
    ed = Editor(browser, path)
    try:
        shown = []
        for i in range(len(keys)):
            ed.js("(i) => window.mcEditor.app.selectKey('node.translation.x', i, 'set')", i)
            ed.idle()
            shown.append(ed.js("() => document.getElementById('key-value').value"))
        # float32 values as their shortest text; float64 ones to 9 significant digits, as before
        assert shown == ["0.3", "1.2345679", "-2.1", "0.123456789", "0.3"], shown
        # a field left as shown keeps the exact value
        assert ed.js("() => window.mcEditor.keys('node.translation.x')[0].v") == F32[0]

        ed.set_view(4.0, 25.0, 3.0, 100.0)  # markers 25 px a frame apart: the labels must share the band
        ed.idle()
        labels = ed.js("() => window.mcEditor.app.renderer.markerLabels")
        for a, b in zip(labels, labels[1:], strict=False):
            assert a["x1"] <= b["x0"] - 4, (a, b)  # no two labels overlap (nor touch the next flag)
        for lab in labels:
            short = lab["text"].endswith("…") and lab["name"].startswith(lab["text"][:-1])
            assert lab["text"] == lab["name"] or short, lab
        # the first shortened, the second left out (no room for two letters), the others whole
        assert [(lab["name"], lab["text"] == lab["name"]) for lab in labels] == [
            ("contact left foot down", False), ("x", True), ("apex", True)], labels
        ed.set_view(8.0, 150.0, 3.0, 100.0)  # far apart: every name whole
        ed.idle()
        labels = ed.js("() => window.mcEditor.app.renderer.markerLabels")
        assert [lab["text"] for lab in labels] == ["contact left foot down", "passing position", "x"], labels
        assert not ed.errors, ed.errors
    finally:
        ed.close()


def test_playhead_value_labels_of_channels_with_close_values_do_not_overlap(browser: Any, tmp_path: Path) -> None:
    """Where the playhead crosses several curves at nearly the same height, their value labels are
    pushed apart (none overlaps another: "1.287359" was drawn over "1.221848"), each stays inside
    the graph, reads its channel's value at the playhead, and they keep the curves' order."""
    values = [1.0, 1.004, 1.011, 1.02, 1.3]
    channels = {f"obj{i}.translation.y": {"keys": [{"t": 0, "v": 0.0}, {"t": 10, "v": v}, {"t": 20, "v": 2.0}]}
                for i, v in enumerate(values)}
    path = tmp_path / "close.json"
    path.write_text(json.dumps({"motioncurves": 1, "fps": 24, "channels": channels}))
    ed = Editor(browser, path)
    try:
        ed.js("() => window.mcEditor.timeline.setFrame(10)")
        ed.set_view(0.0, 20.0, 1.6, 100.0)  # 0.01 a pixel: the first four labels' points lie within 16 px
        ed.idle()
        ed.wait("() => (window.mcEditor.app.renderer.playheadLabels || []).length === 5")
        labels = ed.js("() => window.mcEditor.app.renderer.playheadLabels")
        h = ed.js("() => window.mcEditor.app.view.h")
        dots = sorted(lab["dot"] for lab in labels)
        assert dots[-1] - dots[1] < 16, dots  # they would collide where they were drawn before
        by_name = {lab["name"]: lab for lab in labels}
        for i, v in enumerate(values):
            lab = by_name[f"obj{i}.translation.y"]
            assert abs(float(lab["text"]) - v) <= 1e-9, lab
            assert 0 <= lab["y0"] and lab["y1"] <= h, (lab, h)
        ordered = sorted(labels, key=lambda lab: lab["dot"])
        for a, b in zip(ordered, ordered[1:], strict=False):
            assert a["y1"] <= b["y0"], (a, b)  # no two overlap, in the curves' order
        assert not ed.errors, ed.errors
    finally:
        ed.close()

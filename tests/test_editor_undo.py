"""Undo and redo cover every edit of every view, one step per gesture, in real Chromium, in each
layout (the graph alone, the dope sheet alone, both split): a key dragged in the graph, G and R
with typed amounts, a value typed for the selected keys, a marker added on the timeline, keys
dragged in time and retimed (S about the playhead) in the dope sheet, and a point of the 3-D
view's motion path dragged. After every gesture, undo and redo the server's document (the clip
as the file would hold it, read in Python) is checked: undoing walks back through exactly the
documents before each gesture, redoing forward through those after them, and the page shows the
same keys; the file saved at the end holds the last one."""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path
from typing import Any

import pytest
from editor_support import EXAMPLES, Editor

from motioncurves import format as fmt
from motioncurves.editor.session import EditorSession

CHANNELS = ("ball.tx", "ball.ty", "ball.sy")


def _document(session: EditorSession) -> str:
    """The session's document as its file would hold it."""
    with session.lock:
        return json.dumps(fmt.clip_to_dict(session.clip), sort_keys=True)


def _page_keys(ed: Editor) -> dict[str, list[tuple[float, float]]]:
    return {n: [(k["t"], k["v"]) for k in ed.js("(n) => window.mcEditor.keys(n)", n)] for n in CHANNELS}


def _file_keys(doc: str) -> dict[str, list[tuple[float, float]]]:
    chans = json.loads(doc)["channels"]
    return {n: [(float(k["t"]), float(k["v"])) for k in chans[n]["keys"]] for n in CHANNELS}


class Steps:
    """The gestures of one page, each checked to be one undo step that changed the document."""

    def __init__(self, ed: Editor, session: EditorSession) -> None:
        self.ed, self.session, self.page = ed, session, ed.page
        self.docs = [_document(session)]
        self.labels: list[str] = []

    def done(self, what: str) -> None:
        ed = self.ed
        ed.idle()
        label = ed.js("() => window.mcEditor.state().undo_label")
        assert label, f"{what}: no undo step"
        doc = _document(self.session)
        assert doc != self.docs[-1], f"{what} did not change the document"
        assert _page_keys(ed) == _file_keys(doc), f"{what}: the page shows other keys than the server's"
        assert len(ed.js("() => window.mcEditor.log()")) == len(self.labels) + 1, f"{what}: one commit per gesture"
        self.labels.append(label)
        self.docs.append(doc)

    def select(self, picks: list[tuple[str, int]]) -> None:
        self.ed.js("(p) => { const a = window.mcEditor.app; "
                   "p.forEach(([n, i], k) => a.selectKey(n, i, k ? 'add' : 'set')); }", picks)
        self.ed.idle()

    def over(self, canvas: str) -> None:
        """The pointer over a view (its hotkeys apply), on no key."""
        box = self.page.locator(canvas).bounding_box()
        assert box is not None
        self.page.mouse.move(box["x"] + box["width"] - 30, box["y"] + box["height"] - 8)

    def typed(self, keys: str, canvas: str) -> None:
        self.over(canvas)
        for k in keys:
            self.page.keyboard.press(k)
        self.page.keyboard.press("Enter")

    # -- the gestures --------------------------------------------------------------------------
    def graph_drag(self) -> None:
        x, y = self.ed.pos("keyPos", "ball.ty", 2)
        self.page.mouse.move(x, y)
        self.page.mouse.down()
        for k in range(1, 9):
            self.page.mouse.move(x + 2 * k, y - 3 * k)
        self.page.mouse.up()
        self.done("a key dragged in the graph")

    def graph_modal(self) -> None:
        self.select([("ball.ty", 4)])
        self.typed("g5", "#canvas")  # G 5 Enter: five frames later
        self.done("G 5")
        assert _file_keys(self.docs[-1])["ball.ty"][4][0] == 44.0
        self.select([("ball.ty", 3)])
        self.typed("r30", "#canvas")  # R 30 Enter: the handles turned
        self.done("R 30")

    def typed_value(self) -> None:
        self.select([("ball.sy", 1), ("ball.sy", 2)])
        self.page.fill("#sel-value", "0.5*2.4")
        self.page.press("#sel-value", "Enter")
        self.done("a typed value")
        assert [v for _, v in _file_keys(self.docs[-1])["ball.sy"][1:3]] == [1.2, 1.2]

    def marker(self) -> None:
        self.ed.js("() => window.mcEditor.app.setPlayhead(20)")
        self.over("#canvas" if self.ed.js("() => window.mcEditor.app.layout") != "dope" else "#dope-canvas")
        self.page.keyboard.press("m")
        self.done("a marker added")
        assert [m["frame"] for m in json.loads(self.docs[-1])["meta"]["markers"]] == [20]

    def dope_drag(self) -> None:
        f = self.ed.js("() => window.mcEditor.app.view.sx")
        x, y = self.ed.pos("dopeKeyPos", "ball.sy", 0)
        self.page.mouse.click(x, y)
        self.page.mouse.move(x, y)
        self.page.mouse.down()
        self.page.mouse.move(x - 1.2 * f, y, steps=3)
        self.page.mouse.move(x - 2.2 * f, y, steps=3)
        self.page.mouse.up()
        self.done("keys dragged in the dope sheet")
        assert _file_keys(self.docs[-1])["ball.sy"][0] == (8.0, 1.1)

    def dope_retime(self) -> None:
        self.select([("ball.tx", 0), ("ball.tx", 1)])
        self.ed.js("() => window.mcEditor.app.setPlayhead(0)")
        self.typed("s0.5", "#dope-canvas")  # S 0.5 Enter: times halved about the playhead
        self.done("S 0.5 in the dope sheet")
        assert [t for t, _ in _file_keys(self.docs[-1])["ball.tx"]] == [0.0, 30.0]

    def motion_path(self) -> None:
        ed = self.ed
        ed.js("() => window.__mcPreview.select('ball')")
        ed.wait("() => window.__mcPreview.selected() === 'ball'")
        ed.js("() => window.mcEditor.app.setPlayhead(0)")
        ed.wait("() => window.__mcPreview.path().frames.length > 0")
        x, y = (round(v) for v in ed.js("() => { const q = window.__mcPreview.pathPoint(5); return [q.x, q.y]; }"))
        self.page.mouse.move(x, y)
        self.page.mouse.down()
        for k in range(1, 7):
            self.page.mouse.move(x + 4 * k, y - 5 * k)
            time.sleep(0.02)
        self.page.mouse.up()
        self.done("a motion-path point dragged")

    # -- undo all, redo all ----------------------------------------------------------------------
    def undo_and_redo_all(self) -> None:
        ed, n = self.ed, len(self.labels)
        for k in range(n, 0, -1):
            assert ed.js("() => window.mcEditor.state().undo_label") == self.labels[k - 1]
            ed.js("() => window.mcEditor.app.undo()")
            ed.idle()
            doc = _document(self.session)
            assert doc == self.docs[k - 1], f"undo of {self.labels[k - 1]} (step {k})"
            assert _page_keys(ed) == _file_keys(doc), f"undo of {self.labels[k - 1]}: the page"
        assert not ed.js("() => window.mcEditor.state().can_undo")
        for k in range(1, n + 1):
            assert ed.js("() => window.mcEditor.state().redo_label") == self.labels[k - 1]
            ed.js("() => window.mcEditor.app.redo()")
            ed.idle()
            doc = _document(self.session)
            assert doc == self.docs[k], f"redo of {self.labels[k - 1]} (step {k})"
            assert _page_keys(ed) == _file_keys(doc), f"redo of {self.labels[k - 1]}: the page"
        assert not ed.js("() => window.mcEditor.state().can_redo")


@pytest.mark.parametrize("layout", ["graph", "dope", "split"])
def test_undo_and_redo_step_through_every_view_s_gestures(browser: Any, tmp_path: Path, layout: str) -> None:
    path = tmp_path / "bouncing_ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", path)
    session = EditorSession(path)
    preview = layout != "dope"
    ed = Editor(browser, session, preview=preview)  # (create_app takes the session itself)
    try:
        if preview:
            ed.wait("() => window.__mcPreview && window.__mcPreview.ready")
        if layout != "graph":
            ed.page.click(f"#lay-{layout}")
            ed.wait("() => document.getElementById('dope-canvas').clientHeight > 150")
        ed.js("() => window.mcEditor.app.frameAll()")  # (the view as wide as the graph is now)
        ed.idle()
        steps = Steps(ed, session)
        if layout != "dope":
            steps.graph_drag()
            steps.graph_modal()
        steps.typed_value()
        steps.marker()
        if layout != "graph":
            steps.dope_drag()
            steps.dope_retime()
        if preview:
            steps.motion_path()
        steps.undo_and_redo_all()
        ed.js("() => window.mcEditor.app.save()")
        ed.wait("() => !window.mcEditor.state().dirty")
        assert json.dumps(fmt.clip_to_dict(fmt.load(path)), sort_keys=True) == steps.docs[-1]
        assert not ed.errors, ed.errors
    finally:
        ed.close()

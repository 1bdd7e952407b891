"""The help panel (? or F1) and docs/editor.md list the same keymap: every row of the panel, read
from the page in Chromium, is a row of the documentation's tables, and every key of the
documentation's "Mouse and keyboard" tables is in the panel."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

DOC = Path(__file__).resolve().parents[1] / "docs" / "editor.md"


def _doc_rows() -> set[tuple[str, str]]:
    text = DOC.read_text()
    part = text[text.index("## Mouse and keyboard"):]
    part = part[:part.index("\n## ", 4)]
    rows = set()
    for line in part.splitlines():
        cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if len(cells) == 2 and cells[0] and not set(cells[0]) <= {"-"}:
            rows.add((cells[0], cells[1]))
    return rows


def test_the_help_panel_and_the_docs_list_the_same_keys(open_editor: Any) -> None:
    ed = open_editor("camera_move.json")
    page = ed.page
    page.keyboard.press("?")
    assert page.is_visible("#help")
    panel = {tuple(r) for r in ed.js("() => [...document.querySelectorAll('#help-body .help-row')].map((r) => "
                                      "[r.querySelector('.what').textContent, r.querySelector('.keys').textContent])")}
    assert len(panel) > 60, "the whole keymap: view, views, selection, transforms, edits, time, 3-D view"
    docs = _doc_rows()
    assert panel - docs == set(), "rows of the help panel missing from docs/editor.md"
    assert docs - panel == set(), "rows of docs/editor.md's keymap missing from the help panel"
    # the keys of every part of the loop are there
    keys = " ".join(k for _, k in panel)
    for k in ("Space", "J / K / L", "Ctrl+Tab", "G", "Shift+D", "Numpad .", "M / Alt+M", "Ctrl+X / Ctrl+Delete",
              "Drag a path point"):
        assert k in keys, k

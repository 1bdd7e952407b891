"""The Python examples of the hand-written docs run and show what their comments say."""

from __future__ import annotations

import ast
import re
from pathlib import Path
from typing import Any

import pytest

DOCS = Path(__file__).resolve().parents[1] / "docs"


def _section_block(page: str, heading: str) -> str:
    text = (DOCS / page).read_text(encoding="utf-8")
    start = text.index(heading)
    block = re.search(r"```python\n(.*?)\n```", text[start:], flags=re.S)
    assert block is not None, (page, heading)
    return block.group(1)


def test_the_format_pages_big_clip_from_arrays_example(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """docs/format.md "A big clip from numpy arrays": the statements run (in a scratch folder);
    each expression line's value is what its comment says; the file it saves loads back whole."""
    code = _section_block("format.md", "## A big clip from numpy arrays")
    monkeypatch.chdir(tmp_path)
    lines = code.splitlines()
    scope: dict[str, Any] = {}
    shown = 0
    for node in ast.parse(code).body:
        claim = lines[node.end_lineno - 1].partition("  #")[2].strip() if node.end_lineno else ""
        if isinstance(node, ast.Expr) and claim:  # an expression: its value is what its comment says
            value = eval(compile(ast.Expression(node.value), "<docs>", "eval"), scope)
            assert str(value) == claim, (ast.unparse(node), value, claim)
            shown += 1
        else:
            exec(compile(ast.Module([node], []), "<docs>", "exec"), scope)
    assert shown == 2
    import motioncurves as mc
    back = mc.load(tmp_path / "big.json")
    assert len(back.channels) == 300

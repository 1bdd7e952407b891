"""Maya files cut short and attributes the reader does not read.

A ``.anim`` or ``.ma`` cut at seeded offsets either reads as the curves complete before the cut (a
clean boundary: after a whole animData block, or between statements of a ``.ma``, then with a note
that the file lacks Maya's ``// End of`` line) or is refused in one line naming the file, and,
where the cut is inside a keys block or a key array, the channel, the key index and the field.
Attributes set on an animCurve node that the reader does not apply are reported (``strict``: an
error), never dropped silently."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.io.maya import read_maya, write_maya
from motioncurves.measure import dense_times, deviation

DATA = Path(__file__).parent / "data"
ANIMS = [DATA / "blender" / "studiolibrary_anim.anim"]
MAS = [DATA / "maya" / "studiolibrary_anim.ma", DATA / "maya" / "studiolibrary_test_bake_connected_animation.ma"]


def _written(tmp_path: Path, suffix: str) -> Path:
    """The camera example written by us (fixed tangents, weighted keys, several key arrays)."""
    out = tmp_path / f"camera{suffix}"
    write_maya(mc.load(mc.examples.path("camera_move.json")), out)
    return out


def _same(a: mc.Curve, b: mc.Curve) -> None:
    assert [(k.t, k.v, k.interp, k.tangent) for k in a.keys] == [(k.t, k.v, k.interp, k.tangent) for k in b.keys]
    assert deviation(a, b, dense_times(a, b)).value == 0.0


def _spans(text: str, start: str, end: str) -> list[tuple[int, int]]:
    return [(m.start(), m.end()) for m in re.finditer(start + r".*?" + end, text, re.S)]


def _offsets(text: str, seed: int, n: int = 70) -> list[int]:
    rng = np.random.default_rng(seed)
    return sorted({int(x) for x in rng.integers(1, len(text), n)})


@pytest.mark.parametrize("which", [0, 1])
def test_anim_cut_at_any_offset_reads_whole_blocks_or_names_the_key(which: int, tmp_path: Path) -> None:
    src = ANIMS[0] if which == 0 else _written(tmp_path, ".anim")
    text = src.read_text()
    full = read_maya(src)
    keys_blocks = [(a + len("keys {\n"), b) for a, b in _spans(text, r"keys \{\n", r"\n[ \t]*\}")]
    data_ends = [m.end() for m in re.finditer(r"^\}[ \t]*$", text, re.M)]
    checked_keys = reads = 0
    for off in _offsets(text, 7 + which):
        cut = tmp_path / "cut.anim"
        cut.write_text(text[:off])
        inside = any(a < off <= b for a, b in keys_blocks)
        try:
            clip = read_maya(cut)
        except mc.FormatError as e:
            msg = str(e)
            assert "\n" not in msg and msg.startswith(str(cut)), msg
            if inside:
                assert e.channel is not None and e.key is not None and e.field is not None, msg
                assert e.channel in full.channels and 0 <= e.key <= len(full[e.channel].keys)
                checked_keys += 1
            continue
        # a clean boundary: the whole animData blocks before the cut, and nothing cut in the middle
        assert not inside, (off, text[off - 40:off])
        whole = sum(1 for end in data_ends if end <= off)
        assert whole > 0 and len(clip.channels) == whole
        assert re.sub(r"(\n//[^\n]*)+$", "", text[:off].rstrip()).endswith((";", "}")), text[off - 40:off]
        for name in clip.names:
            _same(full[name], clip[name])
        reads += 1
    assert reads + checked_keys > 0
    assert checked_keys >= 10


@pytest.mark.parametrize("which", [0, 1, 2])
def test_ma_cut_at_any_offset_reads_whole_statements_or_names_the_key(which: int, tmp_path: Path) -> None:
    src = MAS[which] if which < 2 else _written(tmp_path, ".ma")
    text = src.read_text()
    full = read_maya(src)
    by_node = {full[n].meta["maya"]["node"]: full[n] for n in full.names}
    lists = [(m.end(), text.index(";", m.end())) for m in re.finditer(r'"\.ktv\[[0-9:]+\]"', text)]
    nodes = [(m.start(), m.group(1)) for m in re.finditer(r'^createNode animCurveT[LAUT] -n "([^"]+)"', text, re.M)]
    checked_keys = 0
    for off in _offsets(text, 11 + which, 90 if which == 1 else 70):
        cut = tmp_path / "cut.ma"
        cut.write_text(text[:off])
        inside = any(a < off <= b for a, b in lists)
        try:
            clip = read_maya(cut)
        except mc.FormatError as e:
            msg = str(e)
            assert "\n" not in msg and msg.startswith(str(cut)), msg
            if inside:
                assert e.channel in by_node and e.key is not None and e.field in ("time", "value"), msg
                assert 0 <= e.key < len(by_node[e.channel].keys)
                checked_keys += 1
            continue
        assert not inside, (off, text[off - 40:off])
        # statements whole up to the cut; the file says it lacks Maya's end line
        notes = clip.meta["maya"].get("notes", [])
        if not text[off:].strip() == "":
            assert any("cut short" in n and str(cut) in n for n in notes), notes
        started = [name for at, name in nodes if at < off]
        read_nodes = [clip[n].meta["maya"]["node"] for n in clip.names]
        assert read_nodes == started
        for n, node in zip(clip.names, read_nodes[:-1], strict=False):  # every curve before the last is whole
            _same(by_node[node], clip[n])
    if which != 1:
        assert checked_keys >= 5


def test_a_curve_with_fewer_keys_than_declared_is_refused(tmp_path: Path) -> None:
    f = tmp_path / "short.ma"
    f.write_text('//Maya ASCII 2020 scene\ncreateNode animCurveTL -n "a_translateX";\n'
                 '\tsetAttr -s 4 ".ktv[0:1]"  1 0 10 5;\n// End of short.ma\n')
    with pytest.raises(mc.FormatError, match=r"channel a_translateX, key 2, field time: .*declares 4 keys") as e:
        read_maya(f)
    assert str(f) in str(e.value)


def test_cut_files_exit_1_in_one_line(tmp_path: Path) -> None:
    text = ANIMS[0].read_text()
    cut = tmp_path / "cut.anim"
    cut.write_text(text[:text.index("10 30.81018202226841") + 6])
    r = subprocess.run([sys.executable, "-m", "motioncurves", "convert", str(cut), str(tmp_path / "o.json")],
                       capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(Path(mc.__file__).parents[1])})
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert r.stderr.strip().count("\n") == 0
    assert "channel CURVE1, key 1, field value" in r.stderr and str(cut) in r.stderr


MISSPELT = '''//Maya ASCII 2020 scene
createNode animCurveTL -n "ball_translateY";
\tsetAttr ".tan" 18;
\tsetAttr ".tnn" 2;
\tsetAttr ".ri" 1;
\taddAttr -ci true -sn "note" -ln "artistNote" -dt "string";
\tsetAttr ".note" -type "string" "keep";
\tsetAttr -s 2 ".ktv[0:1]"  1 0 10 5;
\tsetAttr -s 2 ".kwl[0:1]"  no no;
// End of misspelt.ma
'''


def test_unknown_and_unsupported_attributes_are_reported(tmp_path: Path) -> None:
    f = tmp_path / "misspelt.ma"
    f.write_text(MISSPELT)
    clip = read_maya(f)
    notes = clip.meta["maya"]["notes"]
    assert len(notes) == 2, notes
    assert notes[0].startswith(f"{f}: line 4: node 'ball_translateY': unknown attribute '.tnn'")
    assert notes[1].startswith(f"{f}: line 5: node 'ball_translateY': attribute '.ri' (rotationInterpolation")
    assert [k.v for k in clip["ball.translateY"].keys] == [0.0, 5.0]
    with pytest.raises(mc.FormatError, match=r"channel ball_translateY, field \.tnn: line 4: unknown attribute"):
        read_maya(f, strict=True)
    env = {**os.environ, "PYTHONPATH": str(Path(mc.__file__).parents[1])}
    cmd = [sys.executable, "-m", "motioncurves", "convert", str(f), str(tmp_path / "o.json")]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert r.returncode == 0 and r.stderr.count("warning:") == 2 and "'.tnn'" in r.stderr
    r = subprocess.run([*cmd, "--strict"], capture_output=True, text=True, env=env)
    assert r.returncode == 1 and "Traceback" not in r.stderr and "'.tnn'" in r.stderr
    assert r.stderr.strip().count("\n") == 0


def test_a_file_maya_wrote_without_its_end_line_is_noted(tmp_path: Path) -> None:
    text = (DATA / "maya" / "studiolibrary_anim.ma").read_text()
    f = tmp_path / "cut.ma"
    f.write_text(text[:text.index('createNode animCurveTU -n "CURVE2"')])
    clip = read_maya(f)
    assert clip.names == ("CURVE1",)
    assert any("does not end with Maya's '// End of' line" in n for n in clip.meta["maya"]["notes"])
    with pytest.raises(mc.FormatError, match="End of"):
        read_maya(f, strict=True)
    assert "notes" not in read_maya(DATA / "maya" / "studiolibrary_anim.ma").meta["maya"]

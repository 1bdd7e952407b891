"""Edits can never land on the wrong key: stable key ids, revisions, rebasing and per-tab undo in
the editor's session (the browser's two-tab test is in test_editor_collab.py).

The issue's scenario: with one file open in two tabs, tab 1 drags ball.ty's key at frame 50 while
tab 2 deletes the key at frame 46. Named by index, the drag moved the key at frame 54; named by
id on its revision, it moves the key at frame 50, or is refused."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import edit as mc_edit
from motioncurves.editor import ops
from motioncurves.editor.ops import EditError
from motioncurves.editor.session import EditorSession

EXAMPLES = Path(mc.__file__).parent / "examples"


@pytest.fixture
def session(tmp_path: Path) -> EditorSession:
    path = tmp_path / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", path)
    return EditorSession(path)


def ids(s: EditorSession, name: str) -> list[int]:
    got = s.key_ids(s.clip.channels[name])
    assert got is not None
    return [int(i) for i in got]


def id_at(s: EditorSession, name: str, t: float) -> int:
    ch = s.clip.channels[name]
    (i,) = [j for j, k in enumerate(ch.keys) if k.t == t]
    return ids(s, name)[i]


def test_key_ids_follow_the_keys_through_every_edit(session: EditorSession) -> None:
    s = session
    before = ids(s, "ball.ty")
    assert len(set(before)) == len(before)
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 1.0, "dv": 0.1}}})
    assert ids(s, "ball.ty") == before, "a move keeps every id"
    s.commit({"type": "insert", "channels": ["ball.ty"], "t": 17.0})
    after = ids(s, "ball.ty")
    new = [i for i in after if i not in before]
    assert len(new) == 1 and after.index(new[0]) == 2 and [i for i in after if i in before] == before
    s.commit({"type": "delete", "channels": {"ball.ty": [4]}})  # the key at frame 32
    assert ids(s, "ball.ty") == [i for j, i in enumerate(after) if j != 4]
    kept = ids(s, "ball.ty")
    replaced = id_at(s, "ball.ty", 39.0)
    s.commit({"type": "paste", "at": 39.0, "channels": {"ball.ty": [{"t": 0.0, "v": 0.3}, {"t": 1.0, "v": 0.4}]}})
    pasted = ids(s, "ball.ty")
    times = [k.t for k in s.clip.channels["ball.ty"].keys]
    assert pasted[times.index(40.0)] not in kept, "a pasted key is a new key"
    assert pasted[times.index(39.0)] not in kept, "a key replaced by a pasted one is a new key"
    assert [i for i in pasted if i in kept] == [i for i in kept if i != replaced]
    s.commit({"type": "rename_channel", "name": "ball.ty", "to": "ball.height"})
    assert ids(s, "ball.height") == pasted
    s.commit({"type": "bake", "channels": ["ball.tx"]})
    assert not set(ids(s, "ball.tx")) & set(before + pasted)
    # undo gives every key its old id back
    for _ in range(6):
        s.undo()
    assert ids(s, "ball.ty") == before
    # the draw models carry the ids (the page names keys by them)
    (m,) = s.models(["ball.ty"])
    assert m.keys[:, -1].tolist() == before


def test_the_issues_scenario_moves_the_key_it_named(session: EditorSession) -> None:
    s = session
    base = s.revision
    k50 = id_at(s, "ball.ty", 50.0)
    k46 = id_at(s, "ball.ty", 46.0)
    # tab 2 deletes the key at frame 46 (plain delete: neighbours keep their modes)
    s.commit({"type": "delete", "by": "id", "channels": {"ball.ty": [k46]}}, base=base, client="tab-2")
    # tab 1's drag, made on the older revision, names the key at frame 50 by id
    out = s.commit({"type": "move", "by": "id", "channels": {"ball.ty": {"ids": [k50], "dt": 2.0, "dv": 0.25}}},
                   base=base, client="tab-1")
    assert out.info["rebased"] == {"from": base, "to": base + 1}
    expected, _ = mc_edit.delete_keys(mc.load(EXAMPLES / "bouncing_ball.json")["ball.ty"], [5])
    expected = mc_edit.move_keys(expected, [5], 2.0, 0.25)
    got = s.clip.channels["ball.ty"]
    assert [(k.t, k.v) for k in got.keys] == [(k.t, k.v) for k in expected.keys]
    assert (got.keys[5].t, got.keys[5].v) == (52.0, 0.18 + 0.25), "the key from frame 50 moved"
    assert got.keys[6].t == 54.0 and got.keys[6].v == 0.0, "the key at frame 54 stayed"


def test_edits_that_no_longer_mean_the_same_keys_are_refused(session: EditorSession) -> None:
    s = session
    base = s.revision
    k46 = id_at(s, "ball.ty", 46.0)
    s.commit({"type": "delete", "by": "id", "channels": {"ball.ty": [k46]}}, base=base, client="tab-2")
    doc = mc.format.clip_to_dict(s.clip)
    # a drag of the deleted key
    with pytest.raises(EditError, match="gone"):
        s.commit({"type": "move", "by": "id", "channels": {"ball.ty": {"ids": [k46], "dt": 1.0, "dv": 0}}},
                 base=base, client="tab-1")
    # an edit naming keys by position, made on the older revision
    with pytest.raises(EditError, match="revision"):
        s.commit({"type": "move", "channels": {"ball.ty": {"idx": [5], "dt": 1.0, "dv": 0}}}, base=base)
    # a move that the other tab's edit made impossible (it would pass a neighbour)
    k50 = id_at(s, "ball.ty", 50.0)
    s.commit({"type": "move", "by": "id", "channels": {"ball.ty": {"ids": [id_at(s, "ball.ty", 54.0)],
                                                                    "dt": -3.0, "dv": 0}}}, client="tab-2")
    doc = mc.format.clip_to_dict(s.clip)
    with pytest.raises(EditError, match="another tab changed the document"):
        s.commit({"type": "move", "by": "id", "channels": {"ball.ty": {"ids": [k50], "dt": 2.0, "dv": 0}}},
                 base=base, client="tab-1")
    # a channel renamed meanwhile
    s.commit({"type": "rename_channel", "name": "ball.sy", "to": "ball.squash"}, client="tab-2")
    doc = mc.format.clip_to_dict(s.clip)
    with pytest.raises(EditError, match="no channel 'ball.sy' any more"):
        s.commit({"type": "interp", "by": "id", "channels": {"ball.sy": [1]}, "interp": "linear"},
                 base=base, client="tab-1")
    assert mc.format.clip_to_dict(s.clip) == doc, "a refused edit changes nothing"
    with pytest.raises(EditError, match="revision"):
        s.commit({"type": "insert", "channels": ["ball.tx"], "t": 3.0}, base=s.revision + 1)


def test_undo_is_per_tab_and_never_overwrites_another_tabs_edit(session: EditorSession) -> None:
    s = session
    original = mc.format.clip_to_dict(s.clip)
    s.commit({"type": "move", "channels": {"ball.tx": {"idx": [1], "dt": 0, "dv": 1.0}}}, client="A")
    s.commit({"type": "move", "channels": {"ball.sy": {"idx": [2], "dt": 0, "dv": 0.5}}}, client="B")
    st = s.state()["history"]
    assert st["A"]["undo_label"] == "Move keys" and st["B"]["can_undo"] and not s.state()["can_undo"]
    # A's undo undoes A's edit, not B's (the later one)
    s.undo("A")
    assert s.clip.channels["ball.tx"].keys[1].v == 6.0
    assert s.clip.channels["ball.sy"].keys[2].v == 1.5
    assert s.state()["history"]["A"]["can_redo"] and not s.state()["history"]["B"]["can_redo"]
    s.redo("A")
    assert s.clip.channels["ball.tx"].keys[1].v == 7.0
    # B edits the channel A edited: A can no longer undo its edit there (it would lose B's)
    s.commit({"type": "move", "channels": {"ball.tx": {"idx": [0], "dt": 0, "dv": 2.0}}}, client="B")
    doc = mc.format.clip_to_dict(s.clip)
    with pytest.raises(EditError, match="ball.tx changed since, in another tab"):
        s.undo("A")
    assert mc.format.clip_to_dict(s.clip) == doc
    s.undo("B")
    s.undo("A")
    s.undo("B")
    assert mc.format.clip_to_dict(s.clip) == original and not s.dirty
    with pytest.raises(EditError, match="nothing to undo"):
        s.undo("A")
    # markers (meta) follow the same rule
    s.commit({"type": "marker", "action": "add", "frame": 10, "name": "a"}, client="A")
    s.commit({"type": "marker", "action": "add", "frame": 20, "name": "b"}, client="B")
    with pytest.raises(EditError, match="markers changed since"):
        s.undo("A")
    s.undo("B")
    s.undo("A")
    assert ops.markers_of(s.clip) == [] and not s.dirty


def test_saved_state_is_clean_after_undo_and_redo_across_a_save(session: EditorSession) -> None:
    s = session
    s.commit({"type": "move", "channels": {"ball.tx": {"idx": [1], "dt": 0, "dv": 1.0}}}, client="A")
    s.save()
    assert not s.dirty
    s.undo("A")
    assert s.dirty
    s.redo("A")
    assert not s.dirty
    assert np.isclose(mc.load(s.path)["ball.tx"].keys[1].v, 7.0)

"""The notebook widget's comm protocol, without a browser: the page's messages handed to the
widget as the kernel hands them over (``on_msg``), its answers caught where it sends them.

The edits are the editor server's (:mod:`motioncurves.editor.service` on a session without a
file); expected clips are computed with :mod:`motioncurves.edit` from the same parameters.
"""

from __future__ import annotations

import json
import os
import struct
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import edit
from motioncurves.editor import geometry

pytest.importorskip("anywidget", reason="anywidget is not installed (pip install 'motioncurves[widget]')")

from motioncurves.editor.notebook import BUNDLE, TAB, CurveEditorWidget  # noqa: E402

EXAMPLES = Path(mc.__file__).parent / "examples"


def decode(payload: bytes) -> tuple[dict[str, Any], np.ndarray]:
    n = struct.unpack("<I", payload[:4])[0]
    header = json.loads(payload[4:4 + n])
    off = 4 + n + (-(4 + n)) % 8
    return header, np.frombuffer(payload[off:], dtype="<f8")


class Page:
    """One page of the widget (a view): sends as js/widget.js does, keeps what reaches it."""

    def __init__(self, w: CurveEditorWidget, view: str) -> None:
        self.w, self.view, self.next_id = w, view, 1

    def send(self, op: str, **payload: Any) -> int:
        msg_id = self.next_id
        self.next_id += 1
        self.w._handle_custom_msg({"view": self.view, "id": msg_id, "op": op, **payload}, [])
        return msg_id


class Wire:
    """Everything the widget sends, with the pages it is for."""

    def __init__(self, w: CurveEditorWidget) -> None:
        self.sent: list[tuple[dict[str, Any], bytes]] = []
        w.send = lambda content, buffers=None: self.sent.append((content, bytes(buffers[0])))  # type: ignore

    def to(self, view: str) -> list[tuple[dict[str, Any], dict[str, Any], bytes]]:
        """The messages page ``view`` takes (addressed to it, or not skipping it)."""
        out = []
        for content, payload in self.sent:
            if content.get("view") not in (None, view) or content.get("skip") == view:
                continue
            out.append((content, decode(payload)[0] if "status" not in content else {}, payload))
        return out

    def reply(self, view: str, msg_id: int) -> dict[str, Any]:
        hits = [h for c, h, _ in self.to(view) if h.get("id") == msg_id or c.get("id") == msg_id]
        assert len(hits) == 1, hits
        return hits[0]


def opened(clip: Any) -> tuple[CurveEditorWidget, Wire, Page]:
    w = CurveEditorWidget(clip)
    wire = Wire(w)
    page = Page(w, "a")
    page.send("connect")
    page.send("get", path="/document")
    return w, wire, page


def ids_of(w: CurveEditorWidget, name: str) -> list[int]:
    return [int(i) for i in w.session.key_ids(w.clip[name])]


def test_a_page_connects_and_gets_the_document() -> None:
    clip = mc.load(EXAMPLES / "walk_cycle.json")
    w, wire, page = opened(clip)
    assert w.clip is clip
    greeting = wire.to("a")[0][1]
    assert greeting["type"] == "hello" and greeting["document"] == "/document"
    assert greeting["state"]["file"] == "notebook clip" and greeting["state"]["path"] is None
    content, _, payload = wire.to("a")[1]
    assert content["status"] == 200 and content["view"] == "a"
    doc, data = decode(payload)
    assert doc["type"] == "document" and doc["order"] == list(clip.names)
    assert [c["channel"] for c in doc["channels"]] == list(clip.names)
    assert data.size > 0
    assert wire.to("b") == []  # another page hears none of it
    content = page.send("get", path="/scene.json")
    scene = json.loads(wire.sent[-1][1])
    assert wire.sent[-1][0]["status"] == 200 and "objects" in scene
    page.send("get", path="/etc/passwd")
    assert wire.sent[-1][0]["status"] == 404
    assert Path(BUNDLE).is_file() and w._esm  # the page's module ships with the package


def test_an_edit_in_the_page_replaces_w_clip_and_tells_the_observers() -> None:
    clip = mc.load(EXAMPLES / "bouncing_ball.json")
    w, wire, page = opened(clip)
    heard: list[Any] = []
    w.observe(lambda change: heard.append((change["old"], change["new"])), "clip")
    other = Page(w, "b")
    kid = ids_of(w, "ball.ty")[3]
    move = {"type": "move", "by": "id", "channels": {"ball.ty": {"ids": [kid], "dt": 0.0, "dv": 0.75}}}
    # a drag: previews change nothing, and each answers with the dragged channel only
    for dv in (0.25, 0.5, 0.75):
        rid = page.send("preview", edit={**move, "channels": {"ball.ty": {"ids": [kid], "dt": 0.0, "dv": dv}}})
        h = wire.reply("a", rid)
        assert h["ok"] and h["preview"] and [c["channel"] for c in h["channels"]] == ["ball.ty"]
    assert w.clip is clip and heard == []
    rid = page.send("commit", edit=move)
    h = wire.reply("a", rid)
    assert h["ok"] and [c["channel"] for c in h["channels"]] == ["ball.ty"]
    expected = edit.move_keys(clip["ball.ty"], [3], 0.0, 0.75)
    assert w.clip is not clip and w.clip["ball.ty"].keys == expected.keys
    assert all(w.clip[n] is clip[n] for n in clip.names if n != "ball.ty")  # nothing else copied
    assert heard == [(clip, w.clip)] and heard[0][1] is w.clip
    # the other page gets the update; the editing page does not get it twice
    updates = [hh for _, hh, _ in wire.to("b") if hh.get("type") == "update"]
    assert len(updates) == 1 and [c["channel"] for c in updates[0]["channels"]] == ["ball.ty"]
    assert not [hh for _, hh, _ in wire.to("a") if hh.get("type") == "update"]
    assert other.view == "b"
    # undo in the page gives back the very clip given
    edited = w.clip
    rid = page.send("undo", client="some tab")  # every page of a widget shares its history
    assert wire.reply("a", rid)["ok"] and w.clip is clip and heard[-1] == (edited, clip)
    rid = page.send("redo")
    assert wire.reply("a", rid)["ok"] and w.clip is edited


def test_a_refused_edit_changes_nothing() -> None:
    clip = mc.load(EXAMPLES / "bouncing_ball.json")
    w, wire, page = opened(clip)
    heard: list[Any] = []
    w.observe(heard.append, "clip")
    rid = page.send("commit", edit={"type": "move", "channels": {"ball.ty": {"idx": [99], "dv": 1.0}}})
    h = wire.reply("a", rid)
    assert h["ok"] is False and "ball.ty" in h["error"] and "key index" in h["error"]
    rid = page.send("commit", edit={"type": "no such edit"})
    assert wire.reply("a", rid)["ok"] is False
    page.send("nonsense")
    assert w.clip is clip and heard == []


def test_assigning_w_clip_redraws_every_page_and_is_one_undo_step() -> None:
    clip = mc.load(EXAMPLES / "bouncing_ball.json")
    w, wire, page = opened(clip)
    other = clip.with_channel("ball.ty", edit.move_keys(clip["ball.ty"], [1], 0.0, -0.5))
    before = len(wire.sent)
    w.clip = other
    assert w.clip is other
    content, payload = wire.sent[before]
    h, _ = decode(payload)
    assert content == {} and h["type"] == "update" and [c["channel"] for c in h["channels"]] == ["ball.ty"]
    assert h["state"]["history"][TAB]["can_undo"]
    w.clip = other  # the same object again: nothing to do
    assert len(wire.sent) == before + 1
    w.undo()
    assert w.clip is clip
    w.redo()
    assert w.clip is other
    with pytest.raises(TypeError):
        w.clip = "not a clip"  # type: ignore[assignment]
    assert w.clip is other


def test_save_writes_atomically_and_the_page_saves_there_after(tmp_path: Path) -> None:
    clip = mc.load(EXAMPLES / "camera_move.json")
    w, wire, page = opened(clip)
    rid = page.send("save")
    h = wire.reply("a", rid)
    assert h["ok"] is False and "w.save(path)" in h["error"]
    out = w.save(tmp_path / "camera.json")
    assert out == tmp_path / "camera.json"
    assert mc.load(out).to_dict() == clip.to_dict()
    assert [p.name for p in tmp_path.iterdir()] == ["camera.json"]  # no temporary left, no recovery copy
    name = clip.names[0]
    kid = ids_of(w, name)[1]
    page.send("commit", edit={"type": "move", "by": "id", "channels": {name: {"ids": [kid], "dv": 1.0}}})
    assert (tmp_path / ".camera.json.recovery.json").exists()  # unsaved edits kept, as the editor does
    rid = page.send("save")
    assert wire.reply("a", rid)["ok"]
    assert mc.load(out).to_dict() == w.clip.to_dict()
    assert not (tmp_path / ".camera.json.recovery.json").exists()
    with pytest.raises(OSError, match="folder does not exist"):
        w.save(tmp_path / "missing" / "x.json")
    assert w.session.path == out


def test_selection_and_time_from_the_page() -> None:
    clip = mc.load(EXAMPLES / "bouncing_ball.json")
    w = CurveEditorWidget(clip)
    assert w.selection == {}
    w._selection = [["ball.ty", [1, 3]], ["ball.tx", [0]]]  # as js/widget.js syncs it
    assert w.selection == {"ball.ty": (1, 3), "ball.tx": (0,)}
    assert w._fpu == 1.0
    secs = clip.replace(time_unit="second")
    w.clip = secs
    assert w._fpu == secs.fps  # the page's playhead is in frames: time * fps


def test_mc_widget_and_clip_edit_open_the_same_editor(tmp_path: Path) -> None:
    clip = mc.load(EXAMPLES / "bouncing_ball.json")
    for w in (mc.widget(clip), clip.edit(height=400)):
        assert isinstance(w, CurveEditorWidget) and w.clip is clip
    w = mc.widget(EXAMPLES / "bouncing_ball.json")  # a file: edited as motioncurves edit does
    assert w.session.path == EXAMPLES / "bouncing_ball.json"
    with pytest.raises(TypeError):
        mc.widget(42)  # type: ignore[arg-type]


def test_big_clip_drag_traffic_is_one_channel_per_frame() -> None:
    """100 channels x 1,000 keys: a drag frame's answer holds the dragged channel, not the
    document (the figures are measured in benchmarks/bench_widget.py)."""
    rng = np.random.default_rng(7)
    chans = {}
    for c in range(100):
        t = np.cumsum(rng.uniform(0.5, 2.0, 1000))
        v = rng.normal(size=1000)
        keys = [mc.Key(float(a), float(b), interp="bezier", tangent="auto_clamped") for a, b in zip(t, v, strict=True)]
        chans[f"obj{c // 10}.ch{c % 10}"] = mc.Curve(keys)
    clip = mc.Clip(chans)
    w, wire, page = opened(clip)
    doc_bytes = len(wire.sent[-1][1])
    name = clip.names[42]
    kid = ids_of(w, name)[500]
    rev = decode(wire.sent[-1][1])[0]["version"]
    sizes = []
    for k in range(5):
        before = len(wire.sent)
        page.send("preview", edit={"type": "move", "by": "id", "channels": {name: {"ids": [kid], "dv": 0.1 * k}}})
        assert len(wire.sent) == before + 1
        sizes.append(len(wire.sent[-1][1]))
    assert max(sizes) * 50 < doc_bytes, (sizes, doc_bytes)
    # as the page asks during a drag (delta): the rows of the moved key and its neighbours only
    # (automatic clamped tangents: the key's and its two neighbours' handles, four segments)
    deltas = []
    for k in range(3):
        page.send("preview", edit={"type": "move", "by": "id", "channels": {name: {"ids": [kid], "dv": 0.1 * k}}},
                  base=rev, delta=True)
        h, _ = decode(wire.sent[-1][1])
        (d,) = h["channels"]
        if k:
            assert d["patch"]["k1"] - d["patch"]["k0"] <= 3 and d["patch"]["s1"] - d["patch"]["s0"] <= 4, d["patch"]
        deltas.append(len(wire.sent[-1][1]))
    assert max(deltas) < 4096 and max(deltas) * 30 < min(sizes), (deltas, sizes)


def test_a_widget_on_a_file_holds_its_editing_lock_as_the_server_editor_does(tmp_path: Path) -> None:
    from motioncurves.editor import sessionlock

    path = tmp_path / "ball.json"
    path.write_bytes((EXAMPLES / "bouncing_ball.json").read_bytes())
    lock = sessionlock.lock_path(path)
    first = CurveEditorWidget(path)
    assert lock.is_file() and json.loads(lock.read_text())["pid"] == os.getpid()
    assert first.session.recovery_file == tmp_path / ".ball.json.recovery.json"
    # a second editor of the file (here another widget; `motioncurves edit` alike) is told, and
    # keeps its unsaved changes apart
    with pytest.warns(UserWarning, match=r"ball\.json: another editor session \(a widget of this kernel"):
        second = CurveEditorWidget(path)
    assert second.session.recovery_file == sessionlock.session_recovery_path(path, os.getpid())
    second.close()
    assert lock.is_file()  # the second never held it
    first.close()
    assert not lock.exists()
    # once released, the next widget holds it again (no warning)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        third = CurveEditorWidget(path)
    assert lock.is_file()
    third.close()
    assert not lock.exists()


def test_a_clip_read_from_gltf_shows_its_scene_file_and_its_files_travel_over_the_comm(tmp_path: Path) -> None:
    from motioncurves.cli import main

    src = Path(__file__).parent / "data" / "gltf" / "InterpolationTest" / "glTF"
    for f in src.iterdir():
        (tmp_path / f.name).write_bytes(f.read_bytes())
    (tmp_path / "secret.txt").write_text("not the scene's")
    clip_path = tmp_path / "interp.json"
    assert main(["convert", str(tmp_path / "InterpolationTest.gltf"), str(clip_path)]) == 0
    w = CurveEditorWidget(clip_path)
    try:
        wire, page = Wire(w), Page(w, "a")
        page.send("get", path="/scene.json")
        d = json.loads(wire.sent[-1][1])
        assert d["source"] == "gltf" and d["file"] == "/scene/InterpolationTest.gltf"
        assert "/scene/InterpolationTest.gltf" in d["files"] and "/scene/interpolation.bin" in d["files"]
        assert w.session.scene_nodes is not None  # path edits use the scene's node tree, as the server's
        for url in d["files"]:
            msg_id = page.send("get", path=url)
            w._aside.submit(lambda: None).result()  # the files are read aside
            content, payload = wire.sent[-1]
            assert content["id"] == msg_id and content["status"] == 200 and content["view"] == "a"
            name = url.rsplit("/", 1)[1]
            assert payload == (tmp_path / name).read_bytes()
        assert wire.sent[-len(d["files"])][0]["type"] in ("model/gltf+json", "application/octet-stream", "image/png")
        for url in ("/scene/secret.txt", "/scene/../interp.json", "/scene/"):
            page.send("get", path=url)
            w._aside.submit(lambda: None).result()
            assert wire.sent[-1][0]["status"] == 404, url
    finally:
        w.close()
    # a clip without its glTF file beside it: said, and drawn as nodes
    (tmp_path / "InterpolationTest.gltf").unlink()
    w = CurveEditorWidget(clip_path)
    try:
        wire, page = Wire(w), Page(w, "a")
        page.send("get", path="/scene.json")
        d = json.loads(wire.sent[-1][1])
        assert d["file"] is None and "files" not in d and "not beside it" in d["notes"][0]
    finally:
        w.close()


def test_the_layout_option_reaches_the_page_and_is_checked() -> None:
    clip = mc.load(EXAMPLES / "bouncing_ball.json")
    w = CurveEditorWidget(clip, layout="split", height=700)
    state = w.get_state()
    assert state["_layout"] == "split" and state["height"] == 700
    assert CurveEditorWidget(clip).get_state()["_layout"] is None
    with pytest.raises(ValueError, match="layout must be 'graph', 'dope' or 'split', not 'wide'"):
        CurveEditorWidget(clip, layout="wide")


def _patched(base: dict[str, Any], desc: dict[str, Any], data: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """What model.js patchedChannel makes of a delta: the base's first k0 rows, the patch's, the
    base's rows from k1 on (and alike the segments)."""
    p = desc["patch"]
    nk = p["nkeys"] - p["k0"] - (len(base["keys"]) - p["k1"])
    ns = p["nseg"] - p["s0"] - (len(base["segs"]) - p["s1"])
    mid_k = data[desc["keyOff"]:desc["keyOff"] + nk * 12].reshape(-1, 12)
    mid_s = data[desc["segOff"]:desc["segOff"] + ns * 8].reshape(-1, 8)
    return (np.concatenate([base["keys"][:p["k0"]], mid_k, base["keys"][p["k1"]:]]),
            np.concatenate([base["segs"][:p["s0"]], mid_s, base["segs"][p["s1"]:]]))


def _models(header: dict[str, Any], data: np.ndarray) -> dict[str, dict[str, Any]]:
    return {name: {"keys": k, "segs": s} for name, (k, s) in geometry.unpack(header["channels"], data).items()}


@pytest.mark.parametrize("seed", [3, 29])
def test_a_drag_preview_sends_only_the_changed_rows_and_they_rebuild_the_model_bit_for_bit(seed: int) -> None:
    rng = np.random.default_rng(seed)
    interps = ["bezier", "bezier", "linear", "constant", "sine", "back"]  # (eased: drawn approximated)
    tangents = ["auto", "auto_clamped", "flat", "vector", "catmull_rom", "natural", "monotone", "plateau"]
    chans = {}
    for c in range(3):
        t = np.cumsum(rng.uniform(0.5, 2.0, 80))
        v = rng.normal(size=80)
        keys = [mc.Key(float(a), float(b), interp=str(rng.choice(interps)), tangent=str(rng.choice(tangents)))
                for a, b in zip(t, v, strict=True)]
        chans[f"obj.ch{c}"] = mc.Curve(keys, post=mc.Extrapolation(str(rng.choice(["constant", "linear", "cycle"]))))
    clip = mc.Clip(chans)
    w, wire, page = opened(clip)
    doc, doc_data = decode(wire.to("a")[1][2])
    base = _models(doc, doc_data)
    rev = doc["version"]
    name = str(rng.choice(clip.names))
    ids = ids_of(w, name)
    picks = sorted(int(i) for i in rng.choice(np.arange(1, 79), 2, replace=False))
    key = int(rng.integers(1, 79))
    edits = [{"type": "move", "by": "id", "channels": {name: {"ids": [ids[i] for i in picks], "dt": 0.0,
                                                              "dv": float(rng.normal())}}},
             {"type": "handle", "by": "id", "channel": name, "key": key, "key_id": ids[key], "side": "out",
              "dt": 0.2, "dv": float(rng.normal())}]
    for change in edits:
        full_id = page.send("preview", edit=change, base=rev)
        full_h = wire.reply("a", full_id)
        full = _models(full_h, decode(wire.sent[-1][1])[1])
        delta_id = page.send("preview", edit=change, base=rev, delta=True)
        h, data = decode(wire.sent[-1][1])
        assert h["id"] == delta_id and h["ok"] and h["preview"]
        assert {d["name"] for d in h["channels"]} == set(full)
        for d in h["channels"]:
            keys, segs = _patched(base[d["name"]], d, data)
            assert keys.tobytes() == full[d["name"]]["keys"].tobytes()  # bit for bit, NaNs included
            assert segs.tobytes() == full[d["name"]]["segs"].tobytes()
        assert len(wire.sent[-1][1]) < len(wire.sent[-2][1])  # (the full reply is the one before)
    # a page on an older revision (another page committed meanwhile) gets whole models
    page.send("commit", edit=edits[0], base=rev)
    page.send("preview", edit=edits[1], base=rev, delta=True)
    h, _ = decode(wire.sent[-1][1])
    assert h["ok"] and all("patch" not in d for d in h["channels"])
    assert w.clip is not clip

"""The file format: validation with named places, atomic saves, lossless round trips, fuzzing."""

from __future__ import annotations

import copy
import json
import os
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import motioncurves as mc
from motioncurves import format as fmt

EXAMPLES = Path(mc.__file__).parent / "examples"
SCHEMA = json.loads((Path(mc.__file__).parent / "schema" / "motioncurves-1.schema.json").read_text())


def doc(**channel: Any) -> dict[str, Any]:
    ch = {"keys": [{"t": 0, "v": 0, "tangent": "flat"}, {"t": 10, "v": 1, "tangent": "flat"}]}
    ch.update(channel)
    return {"motioncurves": 1, "channels": {"cam.tx": ch}}


def with_key(i: int, **fields: Any) -> dict[str, Any]:
    d = doc()
    d["channels"]["cam.tx"]["keys"][i].update(fields)
    return d


BAD: list[tuple[str, Any, str]] = [
    ("no version", {"channels": {}}, "field motioncurves"),
    ("version 2", {"motioncurves": 2, "channels": {}}, "version 2 is not supported"),
    ("version text", {"motioncurves": "1", "channels": {}}, "must be an integer"),
    ("not an object", [1, 2], "must be an object"),
    ("channel not object", {"motioncurves": 1, "channels": {"a": 3}}, "channel a: a channel must be an object"),
    ("channel empty", {"motioncurves": 1, "channels": {"a": {}}}, "needs \"keys\", \"bspline\" or \"quaternion\""),
    ("keys not list", doc(keys={"t": 0}), "keys must be a list"),
    ("missing t", with_key(1, t=None), "key 1, field t: expected a number, found null"),
    ("text v", with_key(0, v="1"), "key 0, field v: expected a number"),
    ("bool v", with_key(0, v=True), "key 0, field v: expected a number, found true"),
    ("unsorted", with_key(1, t=-1), "key 1, field t: unsorted"),
    ("duplicate", with_key(1, t=0), "key 1, field t: duplicate"),
    ("unknown interp", with_key(0, interp="bezeir"), "did you mean 'bezier'"),
    ("unknown tangent", with_key(0, tangent="smooth"), "key 0, field tangent: unknown tangent"),
    ("tangent triple", with_key(0, tangent=["free", "free", "free"]), "pair"),
    ("free without handles", with_key(0, tangent="free"),
     'key 0, field out: a free tangent needs its handle: give "out": [dt, dv]'),
    ("free end, linear", doc(post="linear", keys=[{"t": 0, "v": 0}, {"t": 10, "v": 1, "tangent": "free",
                                                                  "in": [-1, 0]}]),
     'key 1, field out: a free tangent needs its handle: give "out": [dt, dv] (the linear extrapolation after'),
    ("handle not pair", with_key(0, out=[1, 2, 3]), "key 0, field out: expected a list of 2 numbers"),
    ("handle wrong way", with_key(0, out=[-1, 0]), "key 0, field out: handle [-1.0, 0.0] points the wrong way"),
    ("in wrong way", with_key(1, **{"in": [1, 0]}), "key 1, field in: handle"),
    ("weighted text", doc(weighted="yes"), "field weighted: weighted must be true or false"),
    ("time unit", {"motioncurves": 1, "time_unit": "minute", "channels": {}}, "field time_unit: unknown"),
    ("fps zero", {"motioncurves": 1, "fps": 0, "channels": {}}, "field fps: fps must be > 0"),
    ("fps text", {"motioncurves": 1, "fps": "24", "channels": {}}, "field fps: expected a number"),
    ("extrap unknown", doc(post="loop"), "field post: unknown post 'loop'"),
    ("count negative", doc(post={"mode": "cycle", "count": -1}), "field post.count: count must be an integer >= 1"),
    ("count fraction", doc(post={"mode": "cycle", "count": 1.5}), "field post.count"),
    ("count on linear", doc(post={"mode": "linear", "count": 2}), "only applies to cycling modes"),
    ("slope text", doc(pre={"mode": "linear", "slope": "steep"}), "field pre.slope: expected a number"),
    ("beyond unknown", doc(post={"mode": "cycle", "beyond": "cycle"}), "field post.beyond"),
    ("extrap field", doc(post={"mode": "cycle", "cont": 2}), "did you mean 'count'"),
    ("mode param text", with_key(0, back="big"), "key 0, field back: expected a number"),
    ("unknown key field", with_key(0, velocity=1), "key 0, field velocity: unknown field 'velocity'"),
    # the hint comes from the key's own fields: "time" spells out "t" (difflib alone finds "meta")
    ("key time", {"motioncurves": 1, "channels": {"a": {"keys": [{"time": 0, "v": 0}]}}},
     "key 0, field time: unknown field 'time' in a key; did you mean 't'?"),
    ("key value", {"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0, "value": 0}]}}},
     "key 0, field value: unknown field 'value' in a key; did you mean 'v'?"),
    ("unknown channel field", doc(extrapolation="cycle"), "field extrapolation: unknown field"),
    ("unknown top field", {"motioncurves": 1, "channels": {}, "frames": 3}, "field frames: unknown field"),
    ("bspline knots", {"motioncurves": 1, "channels": {"b": {"bspline": {"degree": 3, "knots": [0, 1, 2],
                                                                       "control": [0, 1]}}}},
     "channel b, field bspline.knots: a degree-3 B-spline with 2 control values needs 6 knots, found 3"),
    ("bspline unsorted", {"motioncurves": 1, "channels": {"b": {"bspline": {"degree": 1, "knots": [0, 2, 1, 3],
                                                                          "control": [0, 1]}}}},
     "non-decreasing"),
    ("quaternion not unit", {"motioncurves": 1, "channels": {"r": {"quaternion": {"keys": [
        {"t": 0, "q": [0, 0, 0, 2]}]}}}}, "channel r, key 0, field q: quaternion"),
    ("meta not object", doc(meta=[1]), "field meta: meta must be an object"),
]


@pytest.mark.parametrize("name, data, message", BAD, ids=[b[0] for b in BAD])
def test_loader_refuses_with_place(name: str, data: Any, message: str) -> None:
    with pytest.raises(mc.FormatError) as info:
        mc.loads(json.dumps(data), file="shot.json")
    text = str(info.value)
    assert text.startswith("shot.json: "), text
    assert message in text, text


def test_nan_and_infinity_refused() -> None:
    text = json.dumps(doc()).replace('"v": 1', '"v": NaN')
    with pytest.raises(mc.FormatError, match="key 1, field v: expected a finite number"):
        mc.loads(text)
    text = json.dumps(doc()).replace('"t": 10', '"t": Infinity')
    with pytest.raises(mc.FormatError, match="finite"):
        mc.loads(text)


@pytest.mark.parametrize("raw, message", [
    (b"", "empty"), (b"   \n", "empty"), (b'{"motioncurves": 1, "chan', "not valid JSON"),
    (b"\xff\xfe{}", "not UTF-8"), (b"[", "not valid JSON"), (b"42", "must be an object"),
])
def test_bad_files(tmp_path: Path, raw: bytes, message: str) -> None:
    p = tmp_path / "bad.json"
    p.write_bytes(raw)
    with pytest.raises(mc.FormatError, match=message) as info:
        mc.load(p)
    assert str(p) in str(info.value)


def test_missing_file_and_directory(tmp_path: Path) -> None:
    with pytest.raises(mc.FormatError, match="no such file"):
        mc.load(tmp_path / "nope.json")
    with pytest.raises(mc.FormatError, match="directory"):
        mc.load(tmp_path)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.json")), ids=lambda p: p.name)
def test_examples_load_save_load_lossless(path: Path, tmp_path: Path) -> None:
    raw = json.loads(path.read_text())
    jsonschema.validate(raw, SCHEMA)
    clip = mc.load(path)
    out = tmp_path / path.name
    clip.save(out)
    saved = json.loads(out.read_text())
    jsonschema.validate(saved, SCHEMA)
    again = mc.load(out)
    assert again.to_dict() == clip.to_dict()
    assert again.names == clip.names
    lo, hi = clip.time_range
    t = np.linspace(lo - 30, hi + 30, 701)
    # the file's curves are the clip's: bit for bit on one evaluation path (the kernels may load between
    # two calls, and agree with numpy to ~1e-15, not bit for bit)
    np.testing.assert_array_equal(again.sample(t, fast=False), clip.sample(t, fast=False))
    # saving writes resolved handles for every key of keyed channels
    for ch in saved["channels"].values():
        for k in ch.get("keys", []):
            assert "in" in k and "out" in k


def test_schema_fields_match_loader() -> None:
    defs = SCHEMA["$defs"]
    assert set(defs["key"]["properties"]) == set(fmt.KEY_FIELDS)
    assert set(defs["keyed_channel"]["properties"]) == set(fmt.KEYED_FIELDS)
    assert set(defs["bspline_channel"]["properties"]) == set(fmt.BSPLINE_FIELDS)
    assert set(defs["quaternion_channel"]["properties"]) == set(fmt.QUAT_FIELDS)
    assert set(defs["quaternion_key"]["properties"]) == set(fmt.QKEY_FIELDS)
    assert set(SCHEMA["properties"]) == set(fmt.TOP_FIELDS)
    assert set(defs["extrapolation"]["oneOf"][1]["properties"]) == set(fmt.EXTRAP_FIELDS)


def test_meta_preserved_everywhere(tmp_path: Path) -> None:
    d = doc(meta={"owner": "layout", "n": [1, 2]})
    d["meta"] = {"shot": 12}
    d["channels"]["cam.tx"]["keys"][0]["meta"] = {"note": "contact"}
    clip = mc.loads(json.dumps(d))
    clip.save(tmp_path / "m.json")
    back = json.loads((tmp_path / "m.json").read_text())
    assert back["meta"] == {"shot": 12}
    assert back["channels"]["cam.tx"]["meta"] == {"owner": "layout", "n": [1, 2]}
    assert back["channels"]["cam.tx"]["keys"][0]["meta"] == {"note": "contact"}


def test_save_is_atomic_and_failure_keeps_the_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "clip.json"
    target.write_text("precious")
    clip = mc.loads(json.dumps(doc()))

    def broken_replace(src: str, dst: str) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(mc.FormatError, match="cannot write"):
        clip.save(target)
    assert target.read_text() == "precious"
    assert [p.name for p in tmp_path.iterdir()] == ["clip.json"]  # no temporary left behind
    monkeypatch.undo()
    clip.save(target)
    assert mc.load(target).to_dict() == clip.to_dict()


def _another_group() -> int:
    """A group the file can be given other than the user's own: any for root (daemon, 1),
    otherwise a supplementary group of the user; skip when there is none."""
    if not hasattr(os, "chown"):
        pytest.skip("no owners and groups on this system")
    if os.geteuid() == 0:
        return 1
    others = [g for g in os.getgroups() if g != os.getegid()]
    if not others:
        pytest.skip("the user belongs to no second group")
    return others[0]


def test_write_atomic_keeps_owner_group_and_mode(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    gid = _another_group()
    uid = 1 if os.geteuid() == 0 else os.geteuid()  # root can keep another owner too
    target = tmp_path / "clip.json"
    target.write_text("old")
    os.chown(target, uid, gid)
    os.chmod(target, 0o640)
    fmt.write_atomic(target, "new")
    st = target.stat()
    assert (target.read_text(), st.st_uid, st.st_gid, oct(st.st_mode & 0o7777)) == ("new", uid, gid, "0o640")
    # a user who may not give the file away still keeps its group (and the mode)
    real_chown = os.chown

    def chown(path: Any, u: int, g: int) -> None:
        if u != -1:
            raise PermissionError(1, "Operation not permitted")
        real_chown(path, u, g)

    os.chown(target, os.geteuid(), gid)
    monkeypatch.setattr(os, "chown", chown)
    fmt.write_atomic(target, "newer")
    st = target.stat()
    assert (target.read_text(), st.st_gid, oct(st.st_mode & 0o7777)) == ("newer", gid, "0o640")
    assert [p.name for p in tmp_path.iterdir()] == ["clip.json"]


def test_save_into_missing_folder_is_a_clear_error(tmp_path: Path) -> None:
    clip = mc.loads(json.dumps(doc()))
    with pytest.raises(mc.FormatError, match="cannot write"):
        clip.save(tmp_path / "missing" / "x.json")


# -- fuzzing: random JSON and random bytes never raise anything but FormatError -------------------

json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-10**30, 10**30) | st.floats(allow_nan=False) | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4),
    max_leaves=20,
)
FIELD_NAMES = list(fmt.KEY_FIELDS + fmt.KEYED_FIELDS + fmt.EXTRAP_FIELDS + fmt.TOP_FIELDS)


@st.composite
def mutated_documents(draw: st.DrawFn) -> Any:
    d = copy.deepcopy(json.loads((EXAMPLES / "bouncing_ball.json").read_text()))
    for _ in range(draw(st.integers(1, 4))):
        # walk to a random container and replace or add a random field with a random value
        node: Any = d
        for _ in range(draw(st.integers(0, 5))):
            if isinstance(node, dict) and node:
                node = node[draw(st.sampled_from(sorted(node)))]
            elif isinstance(node, list) and node:
                node = node[draw(st.integers(0, len(node) - 1))]
        if isinstance(node, dict):
            key = draw(st.sampled_from(FIELD_NAMES + sorted(node) + ["zzz"]))
            node[key] = draw(json_values)
        elif isinstance(node, list) and node:
            node[draw(st.integers(0, len(node) - 1))] = draw(json_values)
    return d


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated_documents())
def test_fuzz_mutated_documents(data: Any) -> None:
    try:
        clip = mc.Clip.from_dict(data)
    except mc.FormatError:
        return
    clip.sample(np.linspace(-10, 70, 17))


@settings(max_examples=200, deadline=None)
@given(json_values)
def test_fuzz_random_json(data: Any) -> None:
    try:
        mc.Clip.from_dict(data)
    except mc.FormatError:
        pass


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=200))
def test_fuzz_random_bytes(raw: bytes) -> None:
    try:
        mc.loads(raw)
    except mc.FormatError:
        pass


def test_new_files_get_ordinary_permissions(tmp_path: Path) -> None:
    clip = mc.loads(json.dumps(doc()))
    old = os.umask(0o022)
    try:
        clip.save(tmp_path / "new.json")
    finally:
        os.umask(old)
    assert (tmp_path / "new.json").stat().st_mode & 0o777 == 0o644
    (tmp_path / "kept.json").write_text("x")
    os.chmod(tmp_path / "kept.json", 0o600)
    clip.save(tmp_path / "kept.json")
    assert (tmp_path / "kept.json").stat().st_mode & 0o777 == 0o600

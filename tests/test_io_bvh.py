"""BVH import and export against real motion-capture takes (Mixamo, CMU, MocapBank, a 120 fps walk).

The expectations come from tests/data/bvh/bvh-python_expected.json (transcribed from the
bvh-python project's tests) and from a deliberately naive reference parser in this file (line by
line, token by token), which the library's vectorised reader must agree with exactly.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.curve import Curve
from motioncurves.errors import FormatError
from motioncurves.io.bvh import read_bvh, snap_fps, write_bvh
from motioncurves.io.csv import read_csv, write_csv

DATA = Path(__file__).parent / "data" / "bvh"
FILES = {
    "freebvh": DATA / "bvh-python_test_freebvh.bvh",
    "mocapbank": DATA / "bvh-python_test_mocapbank.bvh",
    "walk": DATA / "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh",
    "cmu": DATA / "npybvh_example_cmu.bvh",
}
# joints, channels, rotation order (of the root), frames, fps, duration (s), from tests/data/bvh/README
TABLE = {
    "freebvh": (55, 168, "ZYX", 69, 30.0, 2.3),
    "mocapbank": (19, 60, "ZXY", 455, 30.0, 15.2),
    "walk": (23, 72, "XYZ", 1064, 120.0, 8.9),
    "cmu": (31, 96, "ZYX", 75, 120.0, 0.63),
}
EXPECTED = json.loads((DATA / "bvh-python_expected.json").read_text())["files"]


def naive_parse(path: Path) -> tuple[list[tuple[str, list[str]]], list[list[float]], str]:
    """Joints with their channels in file order, the frame rows, and the frame time text."""
    joints: list[tuple[str, list[str]]] = []
    lines = path.read_text().splitlines()
    i = 0
    while lines[i].strip() != "MOTION":
        words = lines[i].split()
        if words and words[0] in ("ROOT", "JOINT"):
            joints.append((lines[i].strip().split(None, 1)[1], []))
        if words and words[0] == "CHANNELS":
            joints[-1][1].extend(words[2:])
        i += 1
    frame_time = lines[i + 2].split(":", 1)[1].strip()
    rows = [[float(x) for x in line.split()] for line in lines[i + 3 :] if line.strip()]
    return joints, rows, frame_time


@pytest.mark.parametrize("name", list(FILES))
def test_counts_fps_and_orders(name: str) -> None:
    clip = read_bvh(FILES[name])
    joints_n, channels_n, order, frames, fps, duration = TABLE[name]
    meta = clip.meta["bvh"]
    assert len(meta["joints"]) == joints_n
    assert len(clip.channels) == len(clip.names) == channels_n
    assert meta["frames"] == frames
    assert clip.fps == fps and clip.time_unit == "frame"
    assert frames / clip.fps == pytest.approx(duration, abs=0.05)
    assert clip.time_range == (0.0, frames - 1.0)
    root = meta["joints"][0]
    assert root["parent"] is None and root["rotation_order"] == order
    for j in meta["joints"]:
        for ch in j["channels"]:
            curve = clip.channels[f"{j['name']}.{ch}"]
            assert isinstance(curve, Curve) and len(curve.keys) == frames
            assert {k.interp for k in curve.keys} == {"linear"}
            if ch.endswith("rotation"):
                assert curve.unit == "degree" and curve.rotation_order == j["rotation_order"]
                assert curve.rotation_order == "".join(c[0] for c in j["channels"] if c.endswith("rotation"))
            else:
                assert curve.unit is None and curve.rotation_order is None
    json.dumps(clip.meta)  # the hierarchy is plain JSON


@pytest.mark.parametrize("name", list(FILES))
def test_every_frame_reproduced_exactly(name: str) -> None:
    path = FILES[name]
    clip = read_bvh(path)
    joints, rows, _ = naive_parse(path)
    table = np.array(rows)
    names = [f"{j}.{c}" for j, chans in joints for c in chans]
    assert list(clip.channels) == names
    frames = np.arange(len(rows), dtype=float)
    sampled = clip.sample(frames)
    np.testing.assert_array_equal(sampled, table.T)  # bitwise
    for j, n in enumerate(names):
        np.testing.assert_array_equal(clip.channels[n].values, table[:, j])
    # linear in between frames
    mid = clip.sample(frames[:-1] + 0.5)
    np.testing.assert_allclose(mid, 0.5 * (table[:-1] + table[1:]).T, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("name", ["freebvh", "mocapbank"])
def test_bvh_python_expectations(name: str) -> None:
    exp = EXPECTED[FILES[name].name]
    clip = read_bvh(FILES[name])
    meta = clip.meta["bvh"]
    joints = meta["joints"]
    by_name = {j["name"]: j for j in joints}
    order = [j["name"] for j in joints]
    assert order[0] == exp["root"]
    assert meta["frames"] == exp["frames"]
    assert meta["frame_time"] == exp["frame_time"]
    if "joint_count_incl_root" in exp:
        assert len(joints) == exp["joint_count_incl_root"]
    if "joint_count_excl_root" in exp:
        assert len(joints) - 1 == exp["joint_count_excl_root"]
    for idx, jn in exp.get("joint_order_index", {}).items():
        assert order[int(idx)] == jn
    for idx, jn in exp.get("joint_names_index", {}).items():
        assert order[int(idx)] == jn
    for jn, off in exp.get("joint_offset", {}).items():
        assert by_name[jn]["offset"] == off
    if "root_offset" in exp:
        assert joints[0]["offset"] == exp["root_offset"]
    for jn, chans in exp.get("joint_channels", {}).items():
        assert by_name[jn]["channels"] == chans
    for frame, jn, ch, value in exp["frame_channel"]:
        assert clip.channels[f"{jn}.{ch}"](float(frame)) == value
        assert clip.channels[f"{jn}.{ch}"].keys[frame].v == value
    if "sum_over_frames_Hips_Xposition" in exp:
        total = float(np.sum(clip.channels["Hips.Xposition"].values))
        assert total == pytest.approx(exp["sum_over_frames_Hips_Xposition"], abs=exp["sum_tolerance"])
    for jn, parent in exp.get("joint_parent", {}).items():
        assert by_name[jn]["parent"] == parent
    for jn, pidx in exp.get("joint_parent_index", {}).items():
        p = by_name[jn]["parent"]
        assert (order.index(p) if p is not None else -1) == pidx
    for jn, kids in exp.get("joint_direct_children", {}).items():
        assert by_name[jn]["children"] == kids


def test_edge_cases_of_real_files() -> None:
    cmu = read_bvh(FILES["cmu"])
    assert cmu.meta["bvh"]["frame_time_text"] == ".0083333"  # no leading zero
    assert cmu.fps == 120.0
    ends = [j for j in cmu.meta["bvh"]["joints"] if j["end_sites"]]
    assert ends and all(len(j["end_sites"][0]) == 3 for j in ends)
    assert ends[0]["end_sites"][0] == [0.0, -0.0, 0.85167]
    mb = read_bvh(FILES["mocapbank"])  # tab-separated "Frames:" / "Frame Time:" lines
    assert mb.meta["bvh"]["frame_time_text"] == "0.033333" and mb.fps == 30.0
    assert mb.meta["bvh"]["decimals"][:6] == [4, 4, 4, 2, 2, 2]


@pytest.mark.parametrize("name", list(FILES))
def test_forward_kinematics_from_the_meta(name: str) -> None:
    """The hierarchy in meta drives a skeleton: joint positions are finite and move continuously."""
    from scipy.spatial.transform import Rotation

    clip = read_bvh(FILES[name])
    meta = clip.meta["bvh"]
    n = meta["frames"]
    rot: dict[str, Rotation] = {}
    pos: dict[str, np.ndarray] = {}
    for j in meta["joints"]:  # parents come before their children
        local = np.tile(np.array(j["offset"], float), (n, 1))
        for axis, c in enumerate("XYZ"):
            if f"{c}position" in j["channels"]:
                local[:, axis] += clip.channels[f"{j['name']}.{c}position"].values
        order = j["rotation_order"] or ""
        if order:
            angles = np.stack([clip.channels[f"{j['name']}.{c}rotation"].values for c in order], axis=1)
            r = Rotation.from_euler(order, angles, degrees=True)  # intrinsic, in the channels' order
        else:
            r = Rotation.identity(n)
        if j["parent"] is None:
            pos[j["name"]], rot[j["name"]] = local, r
        else:
            p = j["parent"]
            pos[j["name"]] = pos[p] + rot[p].apply(local)
            rot[j["name"]] = rot[p] * r
    allp = np.stack(list(pos.values()))  # (joints, frames, 3)
    assert np.all(np.isfinite(allp))
    size = np.max(np.linalg.norm(allp - allp[:1], axis=2))  # the skeleton's extent from the root
    first = 1 if name == "cmu" else 0  # the CMU take starts with a T-pose frame
    step = np.max(np.linalg.norm(np.diff(allp[:, first:], axis=1), axis=2))
    assert size > 0 and step < 0.25 * size, (step, size)


def test_snap_fps() -> None:
    assert snap_fps(0.0333333, "0.0333333") == 30.0
    assert snap_fps(0.008333, "0.008333") == 120.0
    assert snap_fps(0.0083333, ".0083333") == 120.0
    assert snap_fps(1 / 29.97, "0.0333667") == pytest.approx(30000 / 1001)
    assert snap_fps(0.04, "0.04") == 25.0
    assert snap_fps(0.0123, "0.0123") == pytest.approx(1 / 0.0123)  # no nice rate: kept as is


def test_crlf_and_any_channel_order(tmp_path: Path) -> None:
    text = FILES["cmu"].read_text().replace("\n", "\r\n")
    p = tmp_path / "crlf.bvh"
    p.write_bytes(text.encode())
    a, b = read_bvh(FILES["cmu"]), read_bvh(p)
    assert a.meta["bvh"]["joints"] == b.meta["bvh"]["joints"]
    for n in a.channels:
        assert a.channels[n].keys == b.channels[n].keys
    odd = tmp_path / "odd.bvh"
    odd.write_text(
        "HIERARCHY\nROOT Pelvis {\n OFFSET 1 2 3\n CHANNELS 6 Yrotation Zposition Xrotation Xposition "
        "Zrotation Yposition\n JOINT Spine\n {\n  OFFSET 0 5 0\n  CHANNELS 1 xrotation\n  End Site\n  {\n"
        "   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n1 2 3 4 5 6 7\n8 9 10 11 12 13 14\n"
    )
    c = read_bvh(odd, length_unit="cm")
    assert list(c.channels) == [
        "Pelvis.Yrotation",
        "Pelvis.Zposition",
        "Pelvis.Xrotation",
        "Pelvis.Xposition",
        "Pelvis.Zrotation",
        "Pelvis.Yposition",
        "Spine.Xrotation",
    ]
    assert c.channels["Pelvis.Xposition"].values.tolist() == [4, 11]
    assert c.channels["Pelvis.Xposition"].unit == "cm"
    assert c.channels["Pelvis.Zrotation"].rotation_order == "YXZ"
    assert c.fps == 2.0
    j = c.meta["bvh"]["joints"]
    assert j[1] == {
        "name": "Spine",
        "parent": "Pelvis",
        "offset": [0.0, 5.0, 0.0],
        "channels": ["Xrotation"],
        "children": [],
        "end_sites": [[0.0, 1.0, 0.0]],
        "rotation_order": "X",
    }


def test_resample_120_to_30_fps(tmp_path: Path) -> None:
    for name in ("walk", "cmu"):
        clip = read_bvh(FILES[name])
        _, rows, _ = naive_parse(FILES[name])
        table = np.array(rows)
        # 30 fps frame k is 120 fps frame 4k
        n30 = (len(rows) - 1) // 4 + 1
        frames120 = 4.0 * np.arange(n30)
        np.testing.assert_array_equal(clip.sample(frames120), table[::4].T)
        # at 30 fps in seconds (k / 30 s) the values agree to rounding of the time conversion
        np.testing.assert_allclose(
            clip.sample(np.arange(n30) / 30.0 * clip.fps), table[::4].T, rtol=0, atol=1e-9
        )
        # exported at those times and read back: the 30 fps samples, then re-timed as a 30 fps clip
        out = tmp_path / f"{name}30.csv"
        write_csv(clip, out, frames=frames120)
        back = read_csv(out, fps=120)
        np.testing.assert_array_equal(back.channels["Hips.Xposition"].times, frames120)
        np.testing.assert_array_equal(back.sample(frames120), table[::4].T)
        c30 = mc.Clip(
            {n: Curve([k.replace(t=k.t / 4) for k in ch.keys]) for n, ch in back.channels.items()}, fps=30
        )
        np.testing.assert_array_equal(c30.sample(np.arange(n30, dtype=float)), table[::4].T)


def test_round_trip_bitwise(tmp_path: Path) -> None:
    for name, path in FILES.items():
        clip = read_bvh(path)
        out = tmp_path / f"{name}.bvh"
        write_bvh(clip, out)
        again = read_bvh(out)
        assert again.meta["bvh"]["joints"] == clip.meta["bvh"]["joints"]
        assert again.meta["bvh"]["frame_time_text"] == clip.meta["bvh"]["frame_time_text"]
        assert again.meta["bvh"]["decimals"] == clip.meta["bvh"]["decimals"]
        assert again.fps == clip.fps
        for n, ch in clip.channels.items():
            assert again.channels[n].keys == ch.keys, (name, n)
        out2 = tmp_path / f"{name}2.bvh"
        write_bvh(again, out2)
        assert out2.read_bytes() == out.read_bytes()  # stable
        # the motion block prints each number with the file's own digits
        _, rows_a, _ = naive_parse(path)
        _, rows_b, _ = naive_parse(out)
        assert rows_a == rows_b
        if name == "walk":  # every column printed with 4 decimals: the text itself is reproduced
            motion = path.read_text().split("Frame Time:")[1].split()
            assert out.read_text().split("Frame Time:")[1].split() == motion


def test_write_options_and_errors(tmp_path: Path) -> None:
    clip = read_bvh(FILES["cmu"])
    p = tmp_path / "r.bvh"
    write_bvh(clip, p, precision="repr")
    assert read_bvh(p).channels["Hips.Xposition"].keys == clip.channels["Hips.Xposition"].keys
    write_bvh(clip, p, precision=2)
    assert read_bvh(p).channels["Hips.Xposition"].values[0] == round(34.0924, 2)
    # an edited clip (values no longer on the file's grid) is written with repr when asked
    edited = clip.with_channel(
        "Hips.Xposition", Curve([k.replace(v=k.v / 3) for k in clip.channels["Hips.Xposition"].keys])
    )
    write_bvh(edited, p, precision="repr")
    assert read_bvh(p).channels["Hips.Xposition"].keys == edited.channels["Hips.Xposition"].keys
    p.write_text("keep me")
    with pytest.raises(FormatError, match="no channel 'Hips.Yposition'"):
        write_bvh(clip.without_channel("Hips.Yposition"), p)
    with pytest.raises(FormatError, match="no BVH hierarchy"):
        write_bvh(mc.Clip(dict(clip.channels), fps=120), p)
    with pytest.raises(FormatError, match="precision"):
        write_bvh(clip, p, precision=99)
    assert p.read_text() == "keep me"
    assert sorted(x.name for x in tmp_path.iterdir()) == ["r.bvh"]


GOOD = (
    "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Xposition Yposition Zposition\n\tJOINT Leg\n\t{\n"
    "\t\tOFFSET 0 -1 0\n\t\tCHANNELS 2 Zrotation Xrotation\n\t\tEnd Site\n\t\t{\n"
    "\t\t\tOFFSET 0 -1 0\n\t\t}\n\t}\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.04\n1 2 3 4 5\n6 7 8 9 10\n11 12 13 14 15\n"
)


@pytest.mark.parametrize(
    "case",
    [
        (
            "missing brace",
            lambda s: s.replace("\t}\n}\nMOTION", "\t}\nMOTION"),
            "line 15: the hierarchy ends early",
        ),
        (
            "extra brace",
            lambda s: s.replace("}\nMOTION", "}\n}\nMOTION"),
            "line 16: unexpected '}' after the hierarchy",
        ),
        (
            "channel count",
            lambda s: s.replace("CHANNELS 2 Zrotation", "CHANNELS 3 Zrotation"),
            "line 10: joint 'Leg': 'End' is not a channel",
        ),
        (
            "channel count low",
            lambda s: s.replace("CHANNELS 2 Zrotation Xrotation", "CHANNELS 1 Zrotation Xrotation"),
            "line 9: joint 'Leg': CHANNELS 1 is followed by more channel names",
        ),
        (
            "unknown channel",
            lambda s: s.replace("Zrotation Xrotation", "Zrotation Wrotation"),
            "line 9: joint 'Leg': 'Wrotation' is not a channel",
        ),
        (
            "missing offset",
            lambda s: s.replace("\t\tOFFSET 0 -1 0\n\t\tCHANNELS", "\t\tCHANNELS"),
            "line 6: joint 'Leg' has no OFFSET",
        ),
        (
            "bad offset",
            lambda s: s.replace("OFFSET 0 -1 0\n\t\tCHANNELS", "OFFSET 0 x 0\n\t\tCHANNELS"),
            "line 8: expected an OFFSET value (a number), found 'x'",
        ),
        ("no root", lambda s: s.replace("ROOT Hips", "JOINT Hips"), "line 2: expected ROOT after HIERARCHY"),
        (
            "duplicate joint",
            lambda s: s.replace("JOINT Leg", "JOINT Hips"),
            "line 6: duplicate joint name 'Hips'",
        ),
        ("no motion", lambda s: s.split("MOTION")[0], "no MOTION section"),
        ("frames", lambda s: s.replace("Frames: 3", "Frames: three"), 'line 17: expected "Frames: N"'),
        (
            "frame time",
            lambda s: s.replace("Frame Time: 0.04", "Frame Time: -1"),
            'line 18: expected "Frame Time',
        ),
        (
            "truncated",
            lambda s: s[: s.index("11 12")],
            'line 21: the file ends after 2 frame rows; "Frames: 3" (line 17) declares 3 (truncated?)',
        ),
        ("cut row", lambda s: s[:-4] + "\n", "line 21: frame has 4 values, expected 5"),
        ("ragged", lambda s: s.replace("6 7 8 9 10", "6 7 8 9"), "line 20: frame has 4 values, expected 5"),
        (
            "extra rows",
            lambda s: s + "1 1 1 1 1\n",
            "line 22: more frame rows than the 3 declared on line 17",
        ),
        (
            "not a number",
            lambda s: s.replace("6 7 8 9 10", "6 7 eight 9 10"),
            "line 20, column 3: 'eight' is not a number",
        ),
        (
            "nan",
            lambda s: s.replace("6 7 8 9 10", "6 7 nan 9 10"),
            "line 20, column 3: nan is not a finite number",
        ),
        ("zero frames", lambda s: s.replace("Frames: 3", "Frames: 0"), "the file holds no frames"),
        ("not bvh", lambda s: "hello\n", "not a BVH file"),
    ],
    ids=lambda c: c[0],
)
def test_malformed_files(tmp_path: Path, case: tuple[str, Any, str]) -> None:
    good = tmp_path / "good.bvh"
    good.write_text(GOOD)
    assert len(read_bvh(good).channels) == 5
    _, mutate, message = case
    p = tmp_path / "bad.bvh"
    p.write_text(mutate(GOOD))
    with pytest.raises(FormatError) as e:
        read_bvh(p)
    assert str(e.value).startswith(str(p) + ": ") and message in str(e.value), str(e.value)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(FormatError, match="no such file"):
        read_bvh(tmp_path / "nope.bvh")


def test_read_speed_of_the_big_take() -> None:
    """Thousands of frames: the motion block is parsed with numpy; the figure is printed."""
    path = FILES["walk"]
    best = min(_timed(lambda: read_bvh(path)) for _ in range(3))
    from motioncurves.io.csv import numeric_table

    raw = path.read_bytes()
    body = raw[raw.index(b"Frame Time") :].split(b"\n", 1)[1]
    parse = min(
        _timed(lambda: numeric_table(body, sep=None, first_line=1, file=None, columns=72)) for _ in range(3)
    )
    print(f"read_bvh(walk, 72 x 1064): {best:.3f} s, of which parsing the motion block {parse:.4f} s")
    assert parse < 0.5
    assert best < 10.0  # generous: the Key/Curve construction dominates (see the report)


def _timed(f: Any) -> float:
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


# -------------------------------------------------------------------------------------------------
# BVH -> glTF: the skeleton as nodes, rotations as quaternions
# -------------------------------------------------------------------------------------------------


def _axis_matrix(axis: str, deg: np.ndarray) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    m = np.zeros((len(deg), 3, 3))
    i = "XYZ".index(axis)
    j, k = (i + 1) % 3, (i + 2) % 3
    m[:, i, i] = 1.0
    m[:, j, j] = c
    m[:, k, k] = c
    m[:, j, k] = -s
    m[:, k, j] = s
    return m


def _bvh_world_positions(path: Path, scale: float) -> dict[str, np.ndarray]:
    """Forward kinematics straight from the BVH text's numbers with rotation matrices:
    world = parent_world * T(OFFSET + position channels) * R(channel 1) R(channel 2) R(channel 3)."""
    clip = read_bvh(path)
    joints = clip.meta["bvh"]["joints"]
    n = len(clip.channels[next(iter(clip.channels))].keys)
    out: dict[str, np.ndarray] = {}
    frames: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for j in joints:
        r = np.tile(np.eye(3), (n, 1, 1))
        t = np.tile(np.array(j["offset"], float), (n, 1))
        for ch in j["channels"]:
            vals = clip.channels[f"{j['name']}.{ch}"].values
            if ch.endswith("rotation"):
                r = r @ _axis_matrix(ch[0], vals)
            else:
                t[:, "XYZ".index(ch[0])] += vals
        t = t * scale
        if j["parent"] is None:
            wr, wt = r, t
        else:
            pr, pt = frames[j["parent"]]
            wr, wt = pr @ r, pt + np.einsum("nij,nj->ni", pr, t)
        frames[j["name"]] = (wr, wt)
        out[j["name"]] = wt
        for k, end in enumerate(j["end_sites"]):
            out[f"{j['name']}_end" if k == 0 else f"{j['name']}_end{k + 1}"] = wt + np.einsum(
                "nij,j->ni", wr, np.array(end) * scale)
    return out


def _gltf_world_positions(path: Path, times: np.ndarray) -> dict[str, np.ndarray]:
    """Forward kinematics of the written file's nodes: the JSON hierarchy (pygltflib) and each
    node's TRS, animated where a channel targets it, sampled with the library's glTF reader."""
    import pygltflib
    from scipy.spatial.transform import Rotation

    from motioncurves.io.gltf import read_gltf

    g = pygltflib.GLTF2().load(str(path))
    clip = next(iter(read_gltf(path).values()))
    n = len(times)
    out: dict[str, np.ndarray] = {}

    def walk(i: int, pr: np.ndarray, pt: np.ndarray) -> None:
        node = g.nodes[i]
        t = np.tile(np.array(node.translation or [0.0, 0.0, 0.0]), (n, 1))
        if f"{node.name}.translation.x" in clip.channels:
            t = np.stack([clip.channels[f"{node.name}.translation.{a}"](times) for a in "xyz"], axis=1)
        r = np.tile(np.eye(3), (n, 1, 1))
        if f"{node.name}.rotation" in clip.channels:
            q = np.asarray(clip.channels[f"{node.name}.rotation"].evaluate(times)).T
            r = Rotation.from_quat(q).as_matrix()
        wr, wt = pr @ r, pt + np.einsum("nij,nj->ni", pr, t)
        out[node.name] = wt
        for c in node.children or []:
            walk(c, wr, wt)

    for root in g.scenes[g.scene].nodes:
        walk(root, np.tile(np.eye(3), (n, 1, 1)), np.zeros((n, 3)))
    return out


@pytest.mark.parametrize("name", list(FILES))
def test_bvh_to_gltf_keeps_every_joint_where_the_take_puts_it(tmp_path: Path, name: str) -> None:
    out = tmp_path / f"{name}.glb"
    take = read_bvh(FILES[name], length_unit="cm")
    report = mc.io.write_gltf(take, out)
    chans = next(iter(report["animations"].values()))["channels"]
    # measured against the angles as read: over 1e-5 only where glTF's float32 times move the keys
    # off the frames, where the angles' rate changes (an angle wrapping between frames turns fast)
    over = {k: c["notes"] for k, c in chans.items() if not c["max_error"] < 1e-5}
    assert all(any("float32" in n for n in notes) for notes in over.values()), over
    assert report["max_error"] < 1e-3
    want = _bvh_world_positions(FILES[name], 0.01)
    fps = TABLE[name][4]
    frames = np.arange(TABLE[name][3])
    got = _gltf_world_positions(out, frames / fps)
    assert set(got) == set(want), "one node per joint and End Site"
    extent = max(float(np.ptp(np.concatenate(list(want.values())), axis=0).max()), 1e-3)
    worst = max(float(np.abs(got[k] - want[k]).max()) for k in want)
    # a joint moves by at most the reach times the rotation errors of the joints above it (each
    # measured against the angles as read, which at a wrap between frames turn fast, where glTF's
    # float32 times move the keys); else float32 in the file
    parents = {j["name"]: j["parent"] for j in take.meta["bvh"]["joints"]}
    rot_err = {k.rpartition(".")[0]: c["max_error"] for k, c in chans.items() if k.endswith(".rotation")}

    def above(n: str | None) -> float:
        return 0.0 if n is None else rot_err.get(n, 0.0) + above(parents.get(n))

    bound = extent * max(above(n) for n in parents)
    assert worst < 2e-6 * max(extent, 1.0) + bound, f"joint positions off by {worst} m (extent {extent} m)"


def test_bvh_to_gltf_through_the_cli_validates(tmp_path: Path) -> None:
    from test_io_gltf import VALIDATOR, validate

    out = tmp_path / "walk.gltf"
    from motioncurves.cli import main

    assert main(["convert", str(FILES["walk"]), str(out), "--length-unit", "cm"]) == 0
    doc = json.loads(out.read_text())
    hips = next(n for n in doc["nodes"] if n["name"] == "Hips")
    assert doc["scenes"][0]["nodes"] == [doc["nodes"].index(hips)] and hips["children"]
    paths = {(c["target"]["node"], c["target"]["path"]) for c in doc["animations"][0]["channels"]}
    assert (doc["nodes"].index(hips), "translation") in paths and (doc["nodes"].index(hips), "rotation") in paths
    assert all(s["interpolation"] == "LINEAR" for s in doc["animations"][0]["samplers"])
    if VALIDATOR is not None:
        issues = validate(out, tmp_path)
        assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]
    # without a length unit the lengths stay as in the file, with a note
    report = mc.io.write_gltf(read_bvh(FILES["walk"]), tmp_path / "raw.glb")
    assert any("no length unit" in n for n in report["notes"])


def test_gltf_round_trip_keeps_the_skeleton_and_simplify_keeps_the_pose(tmp_path: Path) -> None:
    from motioncurves import fit
    from motioncurves.io.gltf import read_gltf

    first = tmp_path / "walk.glb"
    mc.io.write_gltf(read_bvh(FILES["walk"], length_unit="cm"), first)
    clip = next(iter(read_gltf(first).values()))
    again = tmp_path / "again.glb"
    mc.io.write_gltf(clip, again)  # no base: the hierarchy travels in the clip's meta
    times = np.arange(TABLE["walk"][3]) / TABLE["walk"][4]
    a, b = _gltf_world_positions(first, times), _gltf_world_positions(again, times)
    assert set(a) == set(b) and max(float(np.abs(a[k] - b[k]).max()) for k in a) < 1e-6
    # rotation keys simplified within 0.1 degree: every joint stays within a few millimetres
    small, stats = fit.simplify_clip(clip, "0.1%", max_angle=0.1)
    assert sum(s.keys for s in stats) < 0.7 * sum(s.samples for s in stats)
    simple = tmp_path / "simple.glb"
    mc.io.write_gltf(small, simple)
    c = _gltf_world_positions(simple, times)
    assert max(float(np.abs(a[k] - c[k]).max()) for k in a) < 0.01


# -- BVH -> glTF -> BVH: the hierarchy from the glTF node tree ------------------------------------------

@pytest.mark.parametrize("name", sorted(p.name for p in (Path(__file__).parent / "data" / "bvh").glob("*.bvh")))
def test_bvh_gltf_bvh_round_trip_keeps_hierarchy_offsets_and_motion(name: str, tmp_path: Path) -> None:
    """take.bvh -> take.glb -> back.bvh: the same joints, parents, channels (in order), end sites
    and offsets (to glTF's float32), and the same motion on the dense grid within the two reported
    errors (glTF's and the BVH writer's, which measures the BVH read back against the glTF clip)."""
    from motioncurves.io import read_any, write_any
    from motioncurves.measure import angle_deviation
    from motioncurves.quaternion import euler_to_quaternion

    src = Path(__file__).parent / "data" / "bvh" / name
    orig = read_any(src)
    glb_report = write_any(orig, tmp_path / "take.glb")
    gltf_err = next(iter(glb_report["animations"].values()))["channels"]
    mid = read_any(tmp_path / "take.glb")
    assert "bvh" not in (mid.meta or {})
    report = write_any(mid, tmp_path / "back.bvh")
    back = read_any(tmp_path / "back.bvh")
    j0, j1 = orig.meta["bvh"]["joints"], back.meta["bvh"]["joints"]
    assert [(j["name"], j["parent"], j["channels"], len(j.get("end_sites", []))) for j in j0] == \
        [(j["name"], j["parent"], j["channels"], len(j.get("end_sites", []))) for j in j1]
    for a, b in zip(j0, j1, strict=True):
        np.testing.assert_allclose(b["offset"], a["offset"], rtol=1e-6, atol=1e-6)
        for ea, eb in zip(a.get("end_sites", []), b.get("end_sites", []), strict=True):
            np.testing.assert_allclose(eb, ea, rtol=1e-6, atol=1e-6)
    assert set(back.channels) == set(orig.channels)
    frames = orig.channels[next(iter(orig.channels))].times  # (BVH: a key per frame, in frames)
    # the frame grid does not grow (glTF's float32 last key time, a hair past the last frame, is that frame)
    assert back.meta["bvh"]["frames"] == orig.meta["bvh"]["frames"] == len(frames)
    for ch in back.channels.values():
        np.testing.assert_array_equal(ch.times, frames)
    fine = np.linspace(frames[0], frames[-1], 16 * (len(frames) - 1) + 1) + 1e-3 * (frames[1] - frames[0])
    sec = 1.0 / orig.fps
    for j in j0:
        n = j["name"]
        for c in "XYZ":
            ch = f"{n}.{c}position"
            if ch in orig.channels:
                key = f"{n}.translation.{c.lower()}"
                at_frames = np.abs(back.channels[ch](frames) - orig.channels[ch](frames)).max()
                assert at_frames <= gltf_err[key]["max_error"] + report[key]["max_error"] + 1e-12, (ch, at_frames)
                between = np.abs(back.channels[ch](fine) + j["offset"]["XYZ".index(c)]
                                 - mid.channels[key](fine * sec)).max()  # a finer grid than the report's
                assert between <= report[key]["max_error"] * (1 + 1e-6) + 1e-12, (ch, between, report[key])
        rot = [c for c in j["channels"] if c.endswith("rotation")]
        if rot:
            order = "".join(c[0] for c in rot)

            def quats(clip: mc.Clip, t: np.ndarray, n: str = n, rot: list[str] = rot, order: str = order) -> np.ndarray:
                return euler_to_quaternion(np.stack([clip.channels[f"{n}.{c}"](t) for c in rot], axis=1), order)

            key = f"{n}.rotation"
            dots = np.abs(np.sum(quats(orig, frames) * quats(back, frames), axis=1))
            at_frames = 2 * np.arccos(np.minimum(dots, 1.0)).max()  # (the frames themselves)
            assert at_frames <= gltf_err[key]["max_error"] + report[key]["max_error"] + 1e-6, (n, at_frames)
            # and between them: glTF's error is measured against the angles as read (linear between frames)
            whole = angle_deviation(lambda x: quats(orig, x), lambda x: quats(back, x), fine)
            assert whole.value <= gltf_err[key]["max_error"] + report[key]["max_error"] + 1e-6, (n, whole)
            d = angle_deviation(lambda x, m=mid, k=key: m.channels[k](x * sec), lambda x, b=back: quats(b, x), fine)
            # (a grid other than the report's: between its points the measure may rise a little)
            assert d.value <= report[key]["max_error"] * (1 + 1e-5) + 1e-12, (n, d, report[key])


# -- BVH -> glTF: the rotation error measured against the Euler angles as read -----------------------

def _euler_bvh(path: Path, seed: int) -> None:
    """A BVH with a joint per rotation order, seeded random angles, and one angle that wraps from
    179 to -179 degrees between two frames (read as a 358 degree sweep, the long way round)."""
    from itertools import permutations

    rng = np.random.default_rng(seed)
    orders = ["".join(p) for p in permutations("XYZ")]
    lines = ["HIERARCHY", "ROOT Hips", "{", "  OFFSET 0 0 0",
             "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"]
    for k, order in enumerate(orders):
        lines += [f"  JOINT J{order}", "  {", f"    OFFSET {k + 1} 2 0",
                  "    CHANNELS 3 " + " ".join(f"{a}rotation" for a in order),
                  "    End Site", "    {", "      OFFSET 0 3 0", "    }", "  }"]
    lines += ["}"]
    n = 24
    cols = rng.uniform(-170, 170, size=(n, 6 + 3 * len(orders)))
    cols[:, :3] = rng.normal(0, 5, size=(n, 3))
    cols[:, 3] = np.linspace(150, 179, n)  # Hips Zrotation: ..., 179, then -179
    cols[n // 2:, 3] = np.linspace(-179, -150, n - n // 2)
    cols[:n // 2, 3] = np.linspace(150, 179, n // 2)
    lines += ["MOTION", f"Frames: {n}", "Frame Time: 0.0333333"]
    lines += [" ".join(f"{v:.4f}" for v in row) for row in cols]
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("source", ["synthetic", "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh"])
def test_bvh_to_gltf_rotation_error_is_measured_against_the_angles_as_read(source: str, tmp_path: Path) -> None:
    """take.bvh -> take.glb read back with our glTF reader, against the BVH as read (its Euler
    channels, linear in the angle between frames, composed in each joint's order) on a grid of 16
    points per frame: never more than the reported error, and within the tolerance where the report
    says so. An angle that wraps between frames (179 -> -179 degrees) is swept the long way round,
    as read; the walk has such wraps (e.g. near frame 1043)."""
    from motioncurves.io.gltf import read_gltf, write_gltf
    from motioncurves.quaternion import euler_to_quaternion, rotation_angle

    if source == "synthetic":
        src = tmp_path / "take.bvh"
        _euler_bvh(src, seed=18)
    else:
        src = Path(__file__).parent / "data" / "bvh" / source
    orig = read_bvh(src)
    tol = 1e-5
    report = write_gltf(orig, tmp_path / "take.glb", tolerance=tol)
    chans = next(iter(report["animations"].values()))["channels"]
    back = next(iter(read_gltf(tmp_path / "take.glb").values()))
    lo, hi = orig.time_range
    t = np.linspace(lo, hi, 16 * int(round(hi - lo)) + 1)  # (BVH clips are in frames)
    sec = 1.0 / orig.fps
    worst = 0.0
    for j in orig.meta["bvh"]["joints"]:
        rot = [c for c in j["channels"] if c.endswith("rotation")]
        if not rot:
            continue
        key = f"{j['name']}.rotation"
        angles = np.stack([orig.channels[f"{j['name']}.{c}"](t) for c in rot], axis=1)
        ref = euler_to_quaternion(angles, "".join(c[0] for c in rot))
        got = np.asarray(back.channels[key](t * sec), float).reshape(-1, 4)
        measured = float(rotation_angle(ref, got).max())
        worst = max(worst, measured)
        e = chans[key]
        assert measured <= e["max_error"] + 1e-12, (key, measured, e["max_error"], e["notes"])
        if e["max_error"] <= tol:
            assert measured <= tol, (key, measured)
        else:  # over the tolerance: the report says why
            assert any("float32" in n for n in e["notes"]), (key, e)
    assert worst <= report["max_error"] + 1e-12
    if source == "synthetic":  # the wrap: the file follows the 358 degree sweep within the tolerance
        assert chans["Hips.rotation"]["max_error"] <= tol, chans["Hips.rotation"]


# -- glTF -> BVH: the frame grid, the length unit and the printed error --------------------------------

def _node_tree_clip(tmp_path: Path, length_unit: str | None = None) -> tuple[mc.Clip, mc.Clip]:
    """The 75-frame CMU take and the clip read from the glTF it makes."""
    from motioncurves.io import read_any, write_any

    orig = read_bvh(FILES["cmu"], length_unit=length_unit)
    write_any(orig, tmp_path / "cmu.glb")
    return orig, read_any(tmp_path / "cmu.glb")


def test_gltf_to_bvh_last_time_between_frames_gets_its_frame(tmp_path: Path) -> None:
    """A last key time within float32 rounding of frame 74 is frame 74 (75 frames); one truly
    between frames 74 and 75 takes frame 75 (76 frames, the channel held there)."""
    from motioncurves.io import read_any, write_any
    from motioncurves.io.bvh import _frame_span
    from motioncurves.io.csv import keyed_curve

    assert _frame_span(0.0, float(np.float32(74 / 120)), 120.0) == (0, 74)
    assert float(np.float32(74 / 120)) * 120.0 > 74  # (the case: float32 rounds up past the frame)
    assert _frame_span(0.0, float(np.float32(74.001 / 120)), 120.0) == (0, 75)
    assert _frame_span(float(np.float32(3 / 120)), float(np.float32(10 / 120)), 120.0) == (3, 10)
    _, mid = _node_tree_clip(tmp_path)
    t = mid.channels["Hips.translation.x"]
    write_any(mid, tmp_path / "same.bvh")
    assert read_bvh(tmp_path / "same.bvh").meta["bvh"]["frames"] == 75
    times = [*t.times.tolist(), 74.5 / 120]
    values = [*t.values.tolist(), float(t.values[-1]) + 1.0]
    longer = mid.replace(channels={**mid.channels, "Hips.translation.x": keyed_curve(times, values, "linear")})
    write_any(longer, tmp_path / "longer.glb")
    write_any(read_any(tmp_path / "longer.glb"), tmp_path / "longer.bvh")
    back = read_bvh(tmp_path / "longer.bvh")
    assert back.meta["bvh"]["frames"] == 76
    x = back.channels["Hips.Xposition"].values
    np.testing.assert_allclose(x[-1] - x[-2], 1.0, rtol=1e-5)  # frame 75 is past the last key: held there


@pytest.mark.parametrize("unit", ["cm", "in", None])
def test_gltf_to_bvh_restores_the_source_length_unit(tmp_path: Path, unit: str | None) -> None:
    """BVH in centimetres (or inches) -> glTF (metres) -> BVH: offsets and positions in the
    source unit again, at every frame (to float32), with no note about metres."""
    from motioncurves.io import write_any

    orig, mid = _node_tree_clip(tmp_path, unit)
    report = write_any(mid, tmp_path / "back.bvh")
    back = read_bvh(tmp_path / "back.bvh")
    for a, b in zip(orig.meta["bvh"]["joints"], back.meta["bvh"]["joints"], strict=True):
        np.testing.assert_allclose(b["offset"], a["offset"], rtol=1e-6, atol=1e-5)
    frames = orig.channels["Hips.Xposition"].times
    for c in "XYZ":
        got, want = back.channels[f"Hips.{c}position"](frames), orig.channels[f"Hips.{c}position"](frames)
        np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-4)
    notes = [n for e in report.values() for n in e["notes"]]
    assert not any("written in metres" in n for n in notes)


def test_gltf_without_source_unit_to_bvh_says_metres(tmp_path: Path) -> None:
    from motioncurves.io import read_any, write_any

    src = Path(__file__).parent / "data" / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
    report = write_any(read_any(src), tmp_path / "cm.bvh")
    notes = [n for e in report.values() for n in e["notes"]]
    assert sum("BVH offsets and positions are written in metres" in n for n in notes) == 1


def test_gltf_to_bvh_cli_prints_the_largest_error_and_counts_repeated_notes(tmp_path: Path,
                                                                            capsys: pytest.CaptureFixture[str]) -> None:
    """CesiumMan -> BVH: one line with the largest error measured (value, channel, time) as the
    report has it, and the notes every channel shares said once with a count."""
    from motioncurves.cli import main

    src = Path(__file__).parent / "data" / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
    assert main(["convert", str(src), str(tmp_path / "cm.bvh"), "--report"]) == 0
    out, err = capsys.readouterr()
    report = json.loads(out)
    errs = {n: e for n, e in report.items() if e["keys"] and e["max_error"] is not None}
    worst = max(errs, key=lambda n: errs[n]["max_error"])
    assert errs[worst]["max_error"] > 0.05  # (CesiumMan: about 0.089 rad between frames)
    lines = err.splitlines()
    top = [ln for ln in lines if "largest error read back" in ln]
    assert len(top) == 1
    assert f"{errs[worst]['max_error']:.3g} rad ({worst}, t={errs[worst]['at']:g}" in top[0]
    assert "tolerance" in top[0]
    assert len(lines) < 15, lines  # (was 136)
    assert any(ln.startswith("motioncurves convert: note: 19 channels (") and "as Euler angles" in ln for ln in lines)
    assert all(len(e["notes"]) >= 1 for e in report.values())  # the report keeps each channel's notes

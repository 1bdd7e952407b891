"""CSV import and export: one column per channel, one row per time."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.curve import Curve
from motioncurves.errors import FormatError
from motioncurves.io.csv import read_csv, write_csv
from motioncurves.keys import Key
from motioncurves.quaternion import QuaternionCurve, QuaternionKey

BALL = Path(mc.__file__).parent / "examples" / "bouncing_ball.json"


def write(tmp_path: Path, text: str, name: str = "t.csv") -> Path:
    p = tmp_path / name
    p.write_bytes(text.encode())
    return p


def test_read_linear_and_constant(tmp_path: Path) -> None:
    p = write(tmp_path, "time,a,b.x\n0,0,10\n2,4,20\n4,0,10\n")
    lin = read_csv(p)
    assert lin.names == ("a", "b.x") and lin.fps == 24 and lin.time_unit == "frame"
    assert [k.interp for k in lin.channels["a"].keys] == ["linear"] * 3
    np.testing.assert_array_equal(
        lin.sample([0, 1, 2, 3, 4, 5, -1]), [[0, 2, 4, 2, 0, 0, 0], [10, 15, 20, 15, 10, 10, 10]]
    )
    const = read_csv(p, interp="constant", time_unit="second", fps=30)
    assert const.fps == 30 and const.time_unit == "second"
    np.testing.assert_array_equal(const.sample([0, 1, 2, 3.99, 4]), [[0, 0, 4, 4, 0], [10, 10, 20, 20, 10]])


def test_crlf_blank_lines_bom_quotes_in_header(tmp_path: Path) -> None:
    p = write(tmp_path, '\ufeff\r\n"time","a, b"\r\n0,1\r\n\r\n1, 2 \r\n')
    clip = read_csv(p)
    assert clip.names == ("a, b",)
    assert clip.channels["a, b"].values.tolist() == [1.0, 2.0]


def test_round_trip_exact(tmp_path: Path, numpy_path: None) -> None:
    # (numpy_path: write_csv evaluates the rows and the check below evaluates again; bit for bit on one path)
    clip = mc.load(BALL)
    out = tmp_path / "ball.csv"
    write_csv(clip, out)
    lo, hi = clip.time_range
    frames = np.arange(math.floor(lo), math.ceil(hi) + 1, dtype=float)
    back = read_csv(out, fps=clip.fps)
    assert back.names == clip.names
    np.testing.assert_array_equal(back.channels[back.names[0]].times, frames)  # every frame of the keys
    np.testing.assert_array_equal(back.sample(frames), clip.sample(frames))  # repr: exact
    text = out.read_text().splitlines()
    assert text[0] == "time," + ",".join(clip.names)
    assert len(text) == len(frames) + 1


def test_write_times_frames_and_rotations(tmp_path: Path) -> None:
    s = math.sqrt(0.5)
    clip = mc.Clip(
        {
            "r": QuaternionCurve([QuaternionKey(0, (0, 0, 0, 1)), QuaternionKey(1, (0, s, 0, s))]),
            "v": Curve([Key(0, 1, "linear", "vector"), Key(1, 3, "linear", "vector")]),
        },
        fps=10,
        time_unit="second",
    )
    out = tmp_path / "r.csv"
    write_csv(clip, out, times=[0, 0.5, 1])
    rows = out.read_text().splitlines()
    assert rows[0] == "time (seconds @ 10 fps),r.x,r.y,r.z,r.w,v"
    assert rows[2].split(",")[0] == "0.5" and float(rows[2].split(",")[-1]) == 2.0
    write_csv(clip, out, frames=[0, 5, 10])
    np.testing.assert_array_equal(read_csv(out, time_unit="second").channels["v"].times, [0, 0.5, 1])
    write_csv(clip, out)  # every frame of the keyed range: 0..10 at 10 fps
    assert len(out.read_text().splitlines()) == 12
    with pytest.raises(FormatError, match="strictly increase"):
        write_csv(clip, out, times=[1, 0])
    with pytest.raises(FormatError, match="times or frames, not both"):
        write_csv(clip, out, times=[0], frames=[0])


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "the file is empty"),
        ("\n\n", "the file is empty"),
        ("t,a\n0,1\n", 'line 1: the header must start with "time"'),
        ("time\n0\n", "line 1: the header names no channel"),
        ("time,a,a\n0,1,2\n", "line 1, column 3: duplicate channel name 'a'"),
        ("time,a,\n0,1,2\n", "line 1, column 3: empty channel name"),
        ("time,a\n", "no data rows after the header"),
        ("time,a,b\n0,1,2\n1,2\n", "line 3: row has 2 values, expected 3"),
        ("time,a,b\n0,1,2\n1,2,3,4\n", "line 3: row has 4 values, expected 3"),
        ("time,a\n0,1\n\n1,x\n", "line 4, column 2: 'x' is not a number"),
        ("time,a\n0,1\n1,\n", "line 3, column 2: an empty cell"),
        ("time,a\n0,1\n1,1_000\n", "line 3, column 2: '1_000' is not a number"),
        ("time,a\n0,nan\n", "line 2, column 2: nan is not a finite number"),
        ("time,a\n0,1\n1,-inf\n", "line 3, column 2: -inf is not a finite number"),
        ("time,a\n0,1\n2,1\n1,1\n", "line 4: unsorted time 1.0 (previous row, line 3, has 2.0)"),
        ("time,a\n0,1\n\n0,1\n", "line 4: duplicate time 0.0 (previous row, line 2, has 0.0)"),
        ('time,a\n0,"1"\n', "line 2, column 2: '\"1\"' is not a number"),
    ],
)
def test_refused_with_line_numbers(tmp_path: Path, text: str, message: str) -> None:
    p = write(tmp_path, text)
    with pytest.raises(FormatError) as e:
        read_csv(p)
    assert str(e.value).startswith(f"{p}: ") and message in str(e.value), str(e.value)


def test_bad_arguments_and_files(tmp_path: Path) -> None:
    p = write(tmp_path, "time,a\n0,1\n")
    with pytest.raises(FormatError, match="interp must be one of linear, constant"):
        read_csv(p, interp="bezier")
    with pytest.raises(FormatError, match="time_unit"):
        read_csv(p, time_unit="minute")
    with pytest.raises(FormatError, match="fps must be a positive number"):
        read_csv(p, fps=0)
    with pytest.raises(FormatError, match="no such file"):
        read_csv(tmp_path / "missing.csv")
    (tmp_path / "bin.csv").write_bytes(b"time,a\n\xff\xfe\n")
    with pytest.raises(FormatError, match="not UTF-8"):
        read_csv(tmp_path / "bin.csv")


def test_failed_write_leaves_the_file(tmp_path: Path) -> None:
    out = write(tmp_path, "precious\n", "out.csv")
    bad = mc.Clip({"a,b": Curve([Key(0, 1, "linear", "vector")])})
    with pytest.raises(FormatError, match="cannot be a CSV column"):
        write_csv(bad, out)
    assert out.read_text() == "precious\n"
    assert [x.name for x in tmp_path.iterdir()] == ["out.csv"]


def test_many_rows_fast(tmp_path: Path) -> None:
    n = 20000
    t = np.arange(n, dtype=float)
    vals = np.sin(t / 100.0)
    p = tmp_path / "big.csv"
    p.write_text(
        "time,s\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(t.tolist(), vals.tolist(), strict=True))
    )
    clip = read_csv(p)
    np.testing.assert_array_equal(clip.channels["s"].values, vals)


@pytest.mark.parametrize(("unit", "fps", "head"), [("frame", 24.0, "time"), ("second", 30.0, "time (seconds @ 30 fps)"),
                                                   ("frame", 29.97, "time (frames @ 29.97 fps)")])
def test_time_unit_and_fps_come_back(tmp_path, unit, fps, head):
    """A CSV written from a clip in seconds or at another rate reads back as that clip, with no option."""
    ch = mc.Curve([mc.Key(0, 0.0), mc.Key(1.0 if unit == "second" else 24.0, 2.0)])
    clip = mc.Clip({"a": ch}, fps=fps, time_unit=unit)
    p = tmp_path / "u.csv"
    report = write_csv(clip, p)
    assert p.read_text().splitlines()[0] == f"{head},a"
    back = read_csv(p)
    assert (back.time_unit, back.fps) == (unit, fps)
    t = np.linspace(-1, 2 if unit == "second" else 30, 97)
    assert np.max(np.abs(back.sample(t)[0] - clip.sample(t)[0])) <= report["a"]["max_error"] + 1e-12
    assert read_csv(p, fps=12).fps == 12  # an option still wins over the header


def test_time_header_refused_when_malformed(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text("time (minutes @ 3 fps),a\n0,1\n")
    with pytest.raises(mc.FormatError, match='header must start with "time"'):
        read_csv(p)


def test_rotation_columns_are_measured_as_a_rotation(tmp_path):
    """A quaternion channel written as NAME.x..w is reported as the angle a reader of the columns sees."""
    from motioncurves.quaternion import QuaternionCurve, quaternion_keys, rotation_angle

    q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (4, (0, 0, 1, 0)), (8, (1, 0, 0, 0))]))
    clip = mc.Clip({"r": q})
    p = tmp_path / "r.csv"
    rep = write_csv(clip, p)["r"]
    assert np.isfinite(rep["max_error"]) and rep["max_error"] > 1e-4  # 45 degrees a frame: the blend is off
    back = read_csv(p)
    t = np.linspace(-2, 10, 12 * 64 + 1)
    comp = np.stack([back.channels[f"r.{a}"](t) for a in "xyzw"])
    comp /= np.linalg.norm(comp, axis=0)
    seen = np.max(rotation_angle(np.asarray(q.evaluate(t)).T, comp.T))
    assert seen <= rep["max_error"] * (1 + 1e-6) and seen >= rep["max_error"] * 0.99


@pytest.mark.parametrize("seed", [0, 1])
def test_rotation_columns_are_hemisphere_continuous(tmp_path, seed):
    """Keys stored with w >= 0 (as exporters canonicalise them) while the rotation turns on through
    180 degrees: the samples of q(t) change sign between rows. The columns are written with each
    sample's sign chosen so its dot product with the previous row is >= 0 (q and -q are one
    rotation), so a reader blending the columns gets the rotation: the report measures the small
    error of the blend, not the pi of a blend through the opposite hemisphere."""
    from motioncurves.quaternion import QuaternionCurve, quaternion_keys, rotation_angle

    rng = np.random.default_rng(seed)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    angles = np.cumsum(np.r_[0.0, rng.uniform(0.4, 1.6, 7)])  # radians, turning past pi (and 2 pi)
    keys = []
    for i, a in enumerate(angles):
        q = np.r_[axis * math.sin(a / 2), math.cos(a / 2)]
        keys.append((4.0 * i, tuple(q if q[3] >= 0 else -q)))
    rot = QuaternionCurve(quaternion_keys(keys))
    clip = mc.Clip({"r": rot})
    raw = np.asarray(clip.sample(np.arange(0.0, 29.0)))
    assert np.any(np.einsum("ij,ij->j", raw[:, 1:], raw[:, :-1]) < 0)  # the samples do flip
    p = tmp_path / "r.csv"
    rep = write_csv(clip, p)["r"]
    back = read_csv(p)
    t = np.asarray([k.t for k in back.channels["r.x"].keys])
    cols = np.stack([np.asarray([k.v for k in back.channels[f"r.{a}"].keys]) for a in "xyzw"])
    assert np.all(np.einsum("ij,ij->j", cols[:, 1:], cols[:, :-1]) >= 0)
    assert np.all(rotation_angle(np.asarray(rot.evaluate(t)).T, cols.T) < 1e-7)  # each row is the rotation
    assert rep["max_error"] < 0.01  # about 0.4 rad a row at most: the blend (nlerp) is off by little

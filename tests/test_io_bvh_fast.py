"""The BVH reader's motion-block parse (bvh._motion_numbers: the numbers straight to float64, rows
and decimals from the token positions) against the reference parse (csv.numeric_table and
bvh._column_decimals), on seeded random motion blocks of every number form and whitespace, and on
broken blocks, which it leaves to the reference (the same error, naming the line)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from test_readers_bulk import assert_same_clip

import motioncurves as mc
from motioncurves.io import bvh

HEAD = ("HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
        "Yrotation\n\tJOINT Leg\n\t{\n\t\tOFFSET 0 -1 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tEnd Site\n"
        "\t\t{\n\t\t\tOFFSET 0 -1 0\n\t\t}\n\t}\n}\nMOTION\nFrames: {frames}\nFrame Time: 0.0333333\n")
WIDTH = 9


def _number(rng: np.random.Generator, x: float, form: str) -> str:
    if form == "fixed":
        return f"{x:.{int(rng.integers(0, 7))}f}"
    if form == "int":
        return str(int(round(x)))
    if form == "exp":
        return f"{x:.{int(rng.integers(1, 6))}e}" if rng.random() < 0.5 else f"{x:.3E}"
    if form == "repr":
        return repr(x)
    if form == "plus":
        s = f"{abs(x):.3f}"
        return ("+" if x >= 0 else "-") + (s[1:] if s.startswith("0.") and rng.random() < 0.5 else s)
    return f"{x:g}"  # "short": 1e-05, 12.5, 3


def random_block(seed: int) -> tuple[str, int]:
    """A motion block of random numbers in one or several forms, with random whitespace."""
    rng = np.random.default_rng(seed)
    frames = int(rng.integers(1, 40))
    forms = list(rng.choice(["fixed", "int", "exp", "repr", "plus", "short"], int(rng.integers(1, 3))))
    values = np.cumsum(rng.normal(0, 10, (frames, WIDTH)), axis=0)
    if rng.random() < 0.3:
        values[rng.random(values.shape) < 0.2] = 0.0
        values[rng.random(values.shape) < 0.1] = -0.0
    sep = [" ", "\t", "  ", " \t "]
    end = "\r\n" if rng.random() < 0.3 else "\n"
    lines = []
    for row in values:
        cells = [_number(rng, float(x), str(rng.choice(forms))) for x in row]
        line = str(rng.choice(sep)).join(cells)
        if rng.random() < 0.2:
            line = " " * int(rng.integers(1, 3)) + line + " " * int(rng.integers(0, 3))
        lines.append(line)
        if rng.random() < 0.1:
            lines.append(" " * int(rng.integers(0, 3)))  # a blank line
    text = end.join(lines) + (end if rng.random() < 0.8 else "")
    return text, frames


def _reference(path: Path, monkeypatch: pytest.MonkeyPatch) -> mc.Clip:
    with monkeypatch.context() as m:
        m.setattr(bvh, "_motion_numbers", lambda *a: None)
        return bvh.read_bvh(path)


@pytest.mark.parametrize("seed", range(40))
def test_motion_parse_equals_the_reference_on_random_blocks(seed: int, tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    block, frames = random_block(seed)
    assert bvh._motion_numbers(block.encode(), WIDTH, frames) is not None  # the fast parse reads it
    path = tmp_path / "a.bvh"
    path.write_text(HEAD.replace("{frames}", str(frames)) + block, newline="")
    got = bvh.read_bvh(path)
    ref = _reference(path, monkeypatch)
    assert_same_clip(got, ref)  # the keys bit for bit, and meta (the decimals per column)
    assert got.meta["bvh"]["decimals"] == ref.meta["bvh"]["decimals"]


def test_random_blocks_hold_every_form() -> None:
    text = "".join(random_block(s)[0] for s in range(40))
    for piece in ("e-0", "E+0", "+", "\r\n", "\t", "-0.0", ".5", "\n \n"):
        assert piece in text, piece


BROKEN = {
    "short row": lambda rows: rows[:3] + [" ".join(rows[3].split()[:-1])] + rows[4:],
    "long row": lambda rows: rows[:3] + [rows[3] + " 1.0"] + rows[4:],
    # (the same count of numbers as 8 rows: only the lines tell)
    "row split in two": lambda rows: rows[:3] + [" ".join(rows[3].split()[:4]), " ".join(rows[3].split()[4:])]
    + rows[4:],
    "two rows on a line": lambda rows: rows[:3] + [rows[3] + " " + rows[4]] + rows[5:],
    "rows shifted": lambda rows: [" ".join(" ".join(rows).split()[i:i + 7]) for i in range(0, 72, 7)],
    "missing row": lambda rows: rows[:-1],
    "extra row": lambda rows: rows + [rows[0]],
    "word": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "abc", 1)] + rows[3:],
    "nan": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "nan", 1)] + rows[3:],
    "inf": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "-inf", 1)] + rows[3:],
    "underscore": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "1_000", 1)] + rows[3:],
    "two points": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "1.2.3", 1)] + rows[3:],
    "sign only": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "-", 1)] + rows[3:],
    "exponent only": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "e5", 1)] + rows[3:],
    "overflow": lambda rows: rows[:2] + [rows[2].replace(rows[2].split()[1], "1e999", 1)] + rows[3:],
    "comma": lambda rows: rows[:2] + [rows[2].replace(" ", ",", 1)] + rows[3:],
}


@pytest.mark.parametrize("how", sorted(BROKEN))
def test_motion_parse_leaves_broken_blocks_to_the_reference(how: str, tmp_path: Path,
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(3)
    rows = [" ".join(f"{x:.4f}" for x in rng.normal(0, 5, WIDTH)) for _ in range(8)]
    block = "\n".join(BROKEN[how](rows)) + "\n"
    assert bvh._motion_numbers(block.encode(), WIDTH, 8) is None
    path = tmp_path / "a.bvh"
    path.write_text(HEAD.replace("{frames}", "8") + block)
    with pytest.raises(mc.FormatError) as ref:
        _reference(path, monkeypatch)
    with pytest.raises(mc.FormatError) as got:
        bvh.read_bvh(path)
    assert str(got.value) == str(ref.value) and "line" in str(got.value)

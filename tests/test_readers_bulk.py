"""The readers' bulk path (one key table per file, motioncurves.columns.curves) against their
per-key path (a Key object per key, a Curve compiled alone), which stays the reference: the same
keys, handles, interpolation and extrapolation, and engine tables equal bit for bit, on the test
data and the shared external files."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import DATA, EXTERNAL
from test_columns import assert_same_tables

import motioncurves as mc
from motioncurves.curve import Curve

SRC = Path(__file__).resolve().parents[1] / "src"


def _files(*patterns: str) -> list[Path]:
    """The test data and external files matching the patterns, each content once."""
    seen: set[str] = set()
    out = []
    for root in (DATA, EXTERNAL):
        if not root.exists():
            continue
        for pattern in patterns:
            for p in sorted(root.rglob(pattern)):
                digest = hashlib.sha256(p.read_bytes()).hexdigest()
                if digest not in seen:
                    seen.add(digest)
                    out.append(p)
    return out


def assert_same_clip(bulk: mc.Clip, ref: mc.Clip) -> None:
    """The clips agree exactly; the bulk clip's keyed curves come from one key table."""
    assert list(bulk.channels) == list(ref.channels)
    assert (bulk.fps, bulk.time_unit, bulk.meta) == (ref.fps, ref.time_unit, ref.meta)
    tables = set()
    for name, got in bulk.channels.items():
        want = ref.channels[name]
        assert type(got) is type(want), name
        if not isinstance(want, Curve):
            continue
        if "_src" in got.__dict__:
            tables.add(id(got.__dict__["_src"][0]))
            assert "keys" not in got.__dict__  # no Key objects were made
        assert got == want, name  # keys (values, handles as given, modes), settings, extrapolation, meta
        for a, b in zip(got.handles, want.handles, strict=True):
            np.testing.assert_array_equal(a, b, err_msg=name)
    assert len(tables) <= 1
    if bulk.table is not None:
        assert ref.table is not None
        assert_same_tables(ref.table, bulk.table)
        lo, hi = float(ref.table.t_first.min()), float(ref.table.t_last.max())
        span = max(hi - lo, 1.0)
        times = np.concatenate([np.linspace(lo - 2 * span, hi + 2 * span, 1601), ref.table.breaks])
        np.testing.assert_array_equal(bulk.sample(times), ref.sample(times))


# -- FBX ------------------------------------------------------------------------------------------

FBX_FILES = _files("*.fbx")


@pytest.fixture(scope="module")
def fbx_data() -> dict[str, object]:
    """ufbx's data of every FBX file, extracted once (in one child process, as read_fbx does)."""
    pytest.importorskip("ufbx")
    code = ("import json, sys\nfrom motioncurves.io._ufbx_extract import extract\n"
            "print(json.dumps({f: extract(f) for f in sys.argv[1:]}))")
    proc = subprocess.run([sys.executable, "-c", code, *map(str, FBX_FILES)], capture_output=True, text=True,
                          env={"PYTHONPATH": str(SRC), "PATH": "/usr/bin:/bin"}, timeout=600, check=True)
    data: dict[str, object] = json.loads(proc.stdout)
    return data


@pytest.mark.parametrize("path", FBX_FILES, ids=lambda p: p.name)
def test_fbx_bulk_agrees_with_per_key(path: Path, fbx_data: dict[str, object]) -> None:
    from motioncurves.io import fbx

    data = fbx_data[str(path)]
    bulk = fbx._clips(data, str(path), None, per_key=False)  # type: ignore[arg-type]
    ref = fbx._clips(data, str(path), None, per_key=True)  # type: ignore[arg-type]
    assert list(bulk) == list(ref)
    for name in ref:
        assert_same_clip(bulk[name], ref[name])


def test_fbx_bulk_reads_a_curve_as_columns_and_names_bad_keys() -> None:
    from motioncurves.io import fbx

    keys = [[0.0, 1.0, 3, 0.0, 0.0, 0.5, 0.2], [1.0, 2.0, 2, 0.4, 0.1, 0.3, 0.0], [2.0, 0.5, 3, 0.2, -0.1, 0.0, 0.0]]
    c = {"keys": keys, "pre": [3, -1], "post": [1, -1]}
    spec = fbx._columns(c, "a.fbx", "n.p.x", {"fbx": {}})
    assert isinstance(spec, dict)  # columns, no Key objects
    np.testing.assert_array_equal(spec["in"][1], [-0.4, -0.1])
    for i, field, value in ((1, 2, 9), (2, 0, 0.5), (0, 4, float("nan"))):
        bad = {**c, "keys": [list(k) for k in keys]}
        bad["keys"][i][field] = value  # type: ignore[index]
        with pytest.raises(mc.FormatError) as bulk_error:
            fbx._columns(bad, "a.fbx", "n.p.x", {"fbx": {}})
        with pytest.raises(mc.FormatError) as ref_error:
            fbx._curve(bad, "a.fbx", "n.p.x", {"fbx": {}})
        assert str(bulk_error.value) == str(ref_error.value) and bulk_error.value.key == i

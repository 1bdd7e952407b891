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
        # one evaluation path for both (the kernels may finish loading between two calls, and
        # they agree with the numpy path to ~1e-15, not bit for bit)
        np.testing.assert_array_equal(bulk.sample(times, fast=False), ref.sample(times, fast=False))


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


# -- Maya (.ma, .anim) --------------------------------------------------------------------------------


def _maya_files() -> list[Path]:
    return _files("*.ma", "*.anim")


def _maya_written(tmp: Path) -> list[Path]:
    """Files our writer makes of the museum's curves and of random curves of every Maya mode,
    weighted and not, with every infinity (the modes the test data lack)."""
    from motioncurves import museum

    rng = np.random.default_rng(7)
    chans: dict[str, Curve] = {}
    for i, name in enumerate(museum.exhibits()):
        c = museum.get(name)
        if isinstance(c, Curve) and c.inner_loop is None and c.pre.count is None and c.post.count is None:
            chans[f"m{i}.translateX"] = c  # (Maya has no counted repetitions)
    modes = ["maya_spline", "maya_clamped", "maya_auto", "flat", "vector", "free", "plateau"]
    sides = ["constant", "linear", "cycle", "cycle_offset", "oscillate"]
    for i in range(24):
        n = int(rng.integers(1, 9))
        t = np.cumsum(rng.integers(1, 6, n)).astype(float)
        keys = [mc.Key(float(a), float(b), interp=str(rng.choice(["bezier"] * 4 + ["linear", "constant", "step_next"])),
                       tangent=str(rng.choice(modes)), in_handle=(-1.0, float(rng.normal())),
                       out_handle=(1.0, float(rng.normal()))) for a, b in zip(t, rng.normal(size=n), strict=True)]
        chans[f"r{i}.rotateY"] = Curve(keys, weighted=bool(i % 2), pre=str(rng.choice(sides)),
                                       post=str(rng.choice(sides)))
    out = []
    for ext in (".ma", ".anim"):
        path = tmp / f"written{ext}"
        mc.io.write_any(mc.Clip(chans, fps=24.0), path)
        out.append(path)
    return out


def _check_maya(path: Path) -> None:
    """The bulk parse (io._maya_bulk) covers the file and gives the reference's clip."""
    from motioncurves.io import _maya_bulk, maya

    text = path.read_text(errors="replace")
    anim = path.suffix == ".anim" or text.lstrip().startswith("animVersion")
    read = maya._read_anim if anim else maya._read_ma
    bulk = (_maya_bulk.read_anim if anim else _maya_bulk.read_ma)(text, str(path))
    assert bulk is not None, "the bulk parse left the file to the per-curve path"
    ref = read(text, str(path), per_key=True)
    assert_same_clip(bulk, ref)
    assert_same_clip(read(text, str(path)), ref)
    if not anim:  # the per-curve path (what a file the patterns do not cover gets) agrees too
        assert_same_clip(maya._read_ma_statements(text, str(path)), ref)
    else:
        assert_same_clip(maya._read_anim_lines(text, str(path)), ref)


@pytest.mark.parametrize("path", _maya_files(), ids=lambda p: p.name)
def test_maya_bulk_agrees_with_per_key(path: Path) -> None:
    _check_maya(path)


def test_maya_bulk_agrees_with_per_key_on_every_mode(tmp_path: Path) -> None:
    for path in _maya_written(tmp_path):
        _check_maya(path)


def test_maya_bulk_names_bad_keys_as_per_key() -> None:
    from motioncurves.io import maya

    good = ("animVersion 1.1;\ntimeUnit film;\nanim translate.translateX translateX ball 0 1 0;\n"
            "animData {\n  input time;\n  output linear;\n  weighted 0;\n  preInfinity constant;\n"
            "  postInfinity linear;\n  keys {\n    0 0 spline spline 1 1 0;\n    10 2 fixed fixed 1 1 0 30 1 45 1;\n"
            "    20 1 linear linear 1 1 0;\n  }\n}\n")
    clip = maya._read_anim(good, "a.anim")
    assert "_src" in clip.channels["ball.translateX"].__dict__
    assert_same_clip(clip, maya._read_anim(good, "a.anim", per_key=True))
    vertical = good.replace("10 2 fixed fixed 1 1 0 30 1 45 1", "10 2 fixed fixed 1 1 0 90 1 45 1")
    for bad in (good.replace("    20 1", "    5 1"), vertical):
        for weighted in ("0", "1"):
            text = bad.replace("weighted 0", f"weighted {weighted}")
            try:
                ref = maya._read_anim(text, "a.anim", per_key=True)
            except mc.FormatError as e:
                with pytest.raises(mc.FormatError) as got:
                    maya._read_anim(text, "a.anim")
                assert str(got.value) == str(e)
            else:
                assert_same_clip(maya._read_anim(text, "a.anim"), ref)


_MA = ('//Maya ASCII 2020 scene\nrequires maya "2020";\ncurrentUnit -l centimeter -a degree -t ntsc;\n'
       'createNode transform -n "ball";\n\tsetAttr ".t" -type "double3" 0 1 0 ;\n'
       'createNode animCurveTL -n "ball_translateY";\n\tsetAttr ".tan" 18;\n\tsetAttr ".wgt" no;\n'
       '\tsetAttr -s 4 ".ktv[0:3]"  1 0 10 2.5\n\t\t 20 -1 30 0.25;\n\tsetAttr -s 4 ".kit[0:3]" 1 2 9 18;\n'
       '\tsetAttr -s 4 ".kot[0:3]" 1 5 17 10;\n\tsetAttr -s 4 ".kl[0:3]" yes no yes no;\n'
       '\tsetAttr -s 4 ".kix[0:3]" 0.1 0.2 0.3 0.4;\n\tsetAttr -s 4 ".kiy[0:3]" 0.5 -0.25 1e-3 0;\n'
       '\tsetAttr -s 4 ".kox[0:3]" 0.1 0.2 0.3 0.4;\n\tsetAttr -s 4 ".koy[0:3]" -0.5 0.25 0 2;\n'
       '\tsetAttr ".pre" 1;\n\tsetAttr ".pst" 4;\n'
       'createNode animCurveTA -n "ball_rotateZ";\n\tsetAttr ".wgt" yes;\n\tsetAttr -s 3 ".ktv[0:2]" 0 0 5 90 9 45;\n'
       '\tsetAttr ".kit[1]" 1;\n\tsetAttr ".kix[1]" 0.2;\n\tsetAttr ".kiy[1]" 3;\n\tsetAttr ".pst" 5;\n'
       'connectAttr "ball_translateY.o" "|grp|ball.ty";\nconnectAttr "ball_rotateZ.o" "ball.rz";\n'
       '// End of file\n')

#: forms of the .ma above: those the bulk parse covers, and those it leaves to the per-curve path
_MA_FORMS = {
    "plain": (lambda t: t, True),
    "crlf": (lambda t: t.replace("\n", "\r\n"), True),
    "comments between statements": (
        lambda t: t.replace("\tsetAttr \".wgt\" no;", "// a note; \"q\n\n\tsetAttr \".wgt\" no;"), True),
    "two statements on a line": (lambda t: t.replace(";\n\tsetAttr \".pre\"", "; setAttr \".pre\""), True),
    "ktv in two statements, the later winning": (
        lambda t: t.replace('\tsetAttr ".tan" 18;', '\tsetAttr ".tan" 18;\n\tsetAttr ".ktv[2:3]" 20 7 30 8;\n'
                            '\tsetAttr ".ktv[1]" 10 9;'), True),
    "flags the patterns do not take": (
        lambda t: t.replace('\tsetAttr -s 4 ".kl[0:3]"', '\tsetAttr -k on -s 4 ".kl[0:3]"'), True),
    "createNode with a parent": (lambda t: t.replace('-n "ball_rotateZ";', '-n "ball_rotateZ" -p "ball";'), True),
    "a tab in a string": (lambda t: t.replace('"2020";', '"20\t20";'), True),
    "a form feed": (lambda t: t.replace("\n// End", "\n\x0c// End"), False),
    "a comment after a statement": (lambda t: t.replace('"2020";', '"2020"; // x'), False),
    "a flag among the numbers": (lambda t: t.replace(" 0.1 0.2 0.3 0.4;", " 0.1 -k 0.2 0.3 0.4;", 1), False),
}


@pytest.mark.parametrize("form", list(_MA_FORMS))
def test_maya_ma_bulk_forms_agree_with_per_key(form: str) -> None:
    """Every form of a .ma gives the reference's clip or error; the bulk parse covers the common
    ones (multi-line key arrays, CRLF, comments, later statements for an index winning, yes/no
    locks, the default tangent type, unconnected and DAG-path connections)."""
    from motioncurves.io import _maya_bulk, maya

    change, covered = _MA_FORMS[form]
    text = change(_MA)
    try:
        ref = maya._read_ma(text, "a.ma", per_key=True)
    except mc.FormatError as e:
        assert not covered
        assert _maya_bulk.read_ma(text, "a.ma") is None
        with pytest.raises(mc.FormatError) as got:
            maya._read_ma(text, "a.ma")
        assert str(got.value) == str(e)
        return
    bulk = _maya_bulk.read_ma(text, "a.ma")
    assert (bulk is not None) == covered
    assert_same_clip(maya._read_ma(text, "a.ma"), ref)
    if bulk is not None:
        assert_same_clip(bulk, ref)
        assert list(bulk.channels) == ["ball.translateY", "ball.rotateZ"]


_ANIM = ("animVersion 1.1;\nmayaVersion 2020;\ntimeUnit ntsc;\nlinearUnit cm;\nangularUnit deg;\n"
         "anim translate.translateX translateX ball 0 1 0;\nanimData {\n  input time;\n  output linear;\n"
         "  weighted 0;\n  preInfinity cycle;\n  postInfinity linear;\n  keys {\n    0 0 spline spline 1 1 0;\n"
         "    10 2 fixed fixed 1 1 0 30 1 45 1;\n    15 2 linear linear 1 1 0;\n    20 1 linear step 1 1 0;\n"
         "    25 3 clamped stepnext 0 0 0;\n  }\n}\nangularUnit rad;\n"
         "anim rotate.rotateZ rotateZ ball 0 1 2;\nanimData {\n  input time;\n  output angular;\n  weighted 1;\n"
         "  preInfinity oscillate;\n  postInfinity cycleRelative;\n  keys {\n    0 0 auto fixed 1 1 0 0.5 2;\n"
         "    12 90 fixed plateau 0 0 0 -0.25 0.75;\n    30 45 flat fixed 1 1 0 1.5 0.125;\n  }\n}\n")

_ANIM_FORMS = {
    "plain": (lambda t: t, True),
    "crlf": (lambda t: t.replace("\n", "\r\n"), True),
    "blank lines among the keys": (lambda t: t.replace("    10 2", "\n    10 2"), True),
    "semicolons apart": (lambda t: t.replace("1 1 0;\n    15", "1 1 0 ;\n    15").replace("45 1;", "45 1;;"), True),
    "no semicolons": (lambda t: t.replace("1 1 0;\n", "1 1 0\n"), True),
    "comment lines": (lambda t: t.replace("animVersion 1.1;", "// exported\nanimVersion 1.1;"), True),
    "keys{": (lambda t: t.replace("  keys {\n    0 0 spline", "  keys{\n    0 0 spline"), False),
    "a form feed": (lambda t: t.replace("  input time;", "  input\x0ctime;", 1), False),
}


@pytest.mark.parametrize("form", list(_ANIM_FORMS))
def test_maya_anim_bulk_forms_agree_with_per_key(form: str) -> None:
    from motioncurves.io import _maya_bulk, maya

    change, covered = _ANIM_FORMS[form]
    text = change(_ANIM)
    try:
        ref = maya._read_anim(text, "a.anim", per_key=True)
    except mc.FormatError as e:
        assert not covered
        assert _maya_bulk.read_anim(text, "a.anim") is None
        with pytest.raises(mc.FormatError) as got:
            maya._read_anim(text, "a.anim")
        assert str(got.value) == str(e)
        return
    bulk = _maya_bulk.read_anim(text, "a.anim")
    assert (bulk is not None) == covered
    assert_same_clip(maya._read_anim(text, "a.anim"), ref)
    if bulk is not None:
        assert_same_clip(bulk, ref)


#: malformed key blocks: (format, change, what the error names)
_BAD_MAYA = [
    (".ma", lambda t: t.replace("10 2.5", "10 2.x5"), "number"),
    (".ma", lambda t: t.replace("10 2.5", "0 2.5"), "t"),
    (".ma", lambda t: t.replace('".kix[0:3]" 0.1 0.2', '".kix[0:3]" 0.1 nan'), "number"),
    (".ma", lambda t: t.replace('".kit[0:3]" 1 2 9 18', '".kit[0:3]" 1 2 9 4'), "kit"),
    (".ma", lambda t: t.replace('".kot[0:3]" 1 5 17 10', '".kot[0:3]" 1 5 17'), "count"),
    (".ma", lambda t: t.replace('"ball_rotateZ";\n\tsetAttr ".wgt" yes;', '"ball_rotateZ";\n\tsetAttr ".wgt" no;')
     .replace('".kix[1]" 0.2', '".kix[1]" 0'), "in"),
    (".ma", lambda t: t.replace('setAttr ".pst" 5', 'setAttr ".pst" 2'), "pst"),
    (".ma", lambda t: t.replace(" 30 0.25;", " 30 0.25"), "cut"),
    (".anim", lambda t: t.replace("10 2 fixed", "10 2..0 fixed"), "number"),
    (".anim", lambda t: t.replace("15 2 linear", "5 2 linear"), "t"),
    (".anim", lambda t: t.replace("15 2 linear linear", "15 2 linear bent"), "type"),
    (".anim", lambda t: t.replace("30 1 45 1;", "30 1 45;"), "fixed"),
    (".anim", lambda t: t.replace("    25 3 clamped stepnext 0 0 0;", "    25 3 clamped;"), "short"),
    (".anim", lambda t: t.replace("preInfinity oscillate", "preInfinity bounce"), "infinity"),
    (".anim", lambda t: t[:t.rindex("  }")], "cut"),
]


@pytest.mark.parametrize("case", range(len(_BAD_MAYA)), ids=lambda i: f"{_BAD_MAYA[i][0]}-{_BAD_MAYA[i][2]}")
def test_maya_bulk_malformed_keys_give_the_reference_error(case: int) -> None:
    """A malformed keys block is refused with the reference's one-line error, naming the file,
    the channel and (for a bad key) the key index and field."""
    from motioncurves.io import _maya_bulk, maya

    ext, change, what = _BAD_MAYA[case]
    text = change(_MA if ext == ".ma" else _ANIM)
    read = maya._read_ma if ext == ".ma" else maya._read_anim
    with pytest.raises(mc.FormatError) as ref:
        read(text, "a" + ext, per_key=True)
    assert (_maya_bulk.read_ma if ext == ".ma" else _maya_bulk.read_anim)(text, "a" + ext) is None
    with pytest.raises(mc.FormatError) as got:
        read(text, "a" + ext)
    msg = str(got.value)
    assert msg == str(ref.value) and "\n" not in msg and msg.startswith("a" + ext)
    assert (got.value.channel, got.value.key, got.value.field) == (ref.value.channel, ref.value.key, ref.value.field)
    assert got.value.channel
    if what in ("number", "t", "type", "fixed", "short", "kit", "in"):  # a bad key: its index and field
        assert got.value.key is not None and got.value.field


# -- USD ------------------------------------------------------------------------------------------------


def _usd_written(tmp: Path) -> Path:
    """A USD file our writer makes of the museum's curves (loops, dual values, every
    extrapolation it has) and of random curves, weighted and not."""
    from motioncurves import museum

    rng = np.random.default_rng(11)
    chans: dict[str, object] = {}
    for i, name in enumerate(museum.exhibits()):
        c = museum.get(name)
        if isinstance(c, Curve) and (c.pre.count is None) == (c.post.count is None):
            chans[f"/M{i}.tz"] = c  # (USD cannot hold a count on one side only)
    sides = ["constant", "linear", "cycle", "cycle_offset", "oscillate"]
    for i in range(16):
        n = int(rng.integers(1, 9))
        t = np.cumsum(rng.integers(1, 6, n)).astype(float)
        keys = [mc.Key(float(a), float(b), interp=str(rng.choice(["bezier"] * 4 + ["linear", "constant"])),
                       tangent="free", in_handle=(-float(rng.uniform(0, 1)), float(rng.normal())),
                       out_handle=(float(rng.uniform(0, 1)), float(rng.normal())),
                       v_in=float(rng.normal()) if i % 5 == 0 and a > t[0] else None)
                for a, b in zip(t, rng.normal(size=n), strict=True)]
        chans[f"/R{i}.ty"] = Curve(keys, weighted=bool(i % 2), pre=str(rng.choice(sides)),
                                   post=str(rng.choice(sides)))
    path = tmp / "written.usda"
    mc.io.write_any(mc.Clip(chans, fps=24.0), path)  # type: ignore[arg-type]
    return path


@pytest.mark.parametrize("which", ["data", "written"])
def test_usd_bulk_agrees_with_per_key(which: str, tmp_path: Path) -> None:
    pytest.importorskip("pxr")
    from motioncurves.io.usd import read_usd

    paths = _files("*.usda", "*.usdc", "*.usd") if which == "data" else [_usd_written(tmp_path)]
    assert paths
    for path in paths:
        bulk = read_usd(path)
        if any(getattr(c, "inner_loop", None) is None for c in bulk.channels.values()):
            # (a channel with an inner loop is built one at a time: inner_loop_ends.usda has only those)
            assert any("_src" in c.__dict__ for c in bulk.channels.values()), path
        assert_same_clip(bulk, read_usd(path, per_key=True))


def _usd_stage(tmp: Path, bad: str | None) -> Path:
    """Splines of every kind the bulk read takes apart (weighted and Hermite, held/linear/curve
    segments, dual values, tangent algorithms, a sloped zero-width end), time samples between
    them, and, with ``bad``, one refusal: a value-block segment at knot 2 of the third spline
    (``"interp"``), a value-block extrapolation on the second (``"extrap"``), or a blocked time
    sample after the first spline (``"sample"``)."""
    from pxr import Sdf, Ts, Usd

    rng = np.random.default_rng(3)
    stage = Usd.Stage.CreateInMemory()
    modes = [Ts.InterpCurve, Ts.InterpLinear, Ts.InterpHeld]
    for s in range(6):
        spline = Ts.Spline()
        spline.SetCurveType(Ts.CurveTypeHermite if s % 2 else Ts.CurveTypeBezier)
        t = 0.0
        for k in range(5):
            kn = Ts.Knot()
            kn.SetTime(t)
            kn.SetValue(float(rng.normal()))
            kn.SetNextInterpolation(modes[(s + k) % 3])
            if s != 1 or k:  # spline 1's first knot: a slope on a zero-width side
                kn.SetPreTanSlope(float(rng.normal()))
            kn.SetPostTanSlope(float(rng.normal()))
            if s % 2 == 0:
                kn.SetPreTanWidth(float(rng.uniform(0.1, 1)))
                kn.SetPostTanWidth(float(rng.uniform(0.1, 1)))
            if k == 3 and s % 3 == 0:
                kn.SetPreValue(float(rng.normal()))
            if k in (2, 3) and s == 4:  # (the knot around spline 4's curve segment)
                kn.SetPreTanAlgorithm(Ts.TangentAlgorithmAutoEase)
                kn.SetPostTanAlgorithm(Ts.TangentAlgorithmCustom)
            if bad == "interp" and s == 2 and k == 2:
                kn.SetNextInterpolation(Ts.InterpValueBlock)
            spline.SetKnot(kn)
            t += float(rng.integers(1, 5))
        if bad == "extrap" and s == 1:
            spline.SetPostExtrapolation(Ts.Extrapolation(Ts.ExtrapValueBlock))
        prim = stage.DefinePrim(f"/P{s}")
        prim.CreateAttribute("x", Sdf.ValueTypeNames.Double).SetSpline(spline)
        if s == 0:
            attr = stage.DefinePrim("/P0b").CreateAttribute("y", Sdf.ValueTypeNames.Double)
            attr.Set(1.0, 0.0)
            attr.Set(Sdf.ValueBlock() if bad == "sample" else 2.0, 5.0)
    path = tmp / f"stage_{bad}.usda"
    path.write_text(stage.GetRootLayer().ExportToString())
    return path


@pytest.mark.parametrize("bad", [None, "interp", "extrap", "sample"])
def test_usd_bulk_agrees_with_per_key_on_every_knot_field_and_refusal(bad: str | None, tmp_path: Path) -> None:
    """The bulk read (every field of every knot in one pass) gives the per-knot reference's
    clip, and refuses what it refuses with its message, for the first bad spline in file order."""
    pytest.importorskip("pxr")
    from motioncurves.io.usd import read_usd

    path = _usd_stage(tmp_path, bad)
    if bad is None:
        clip = read_usd(path)
        assert len(clip.channels) == 7
        assert_same_clip(clip, read_usd(path, per_key=True))
        metas = [k.meta for c in clip.channels.values() for k in c.keys if k.meta]
        assert {m["usd"].get("pre_algorithm") for m in metas} >= {"autoEase"}
        assert {m["usd"].get("post_algorithm") for m in metas} >= {"custom"}
        assert any("pre_slope" in m["usd"] for m in metas)
        assert any(k.v_in is not None for c in clip.channels.values() for k in c.keys)
        return
    with pytest.raises(mc.FormatError) as ref:
        read_usd(path, per_key=True)
    with pytest.raises(mc.FormatError) as got:
        read_usd(path)
    assert str(got.value) == str(ref.value)
    assert got.value.channel == {"interp": "/P2.x", "extrap": "/P1.x", "sample": "/P0b.y"}[bad]


# -- glTF rotations --------------------------------------------------------------------------------


def _gltf_written(tmp: Path) -> Path:
    """A .glb our writer makes of random rotation channels of every interpolation (slerp, step,
    CUBICSPLINE with tangents), beside translations."""
    from motioncurves.quaternion import QuaternionCurve, QuaternionKey

    rng = np.random.default_rng(5)
    chans: dict[str, object] = {}
    for i, kind in enumerate(["linear", "constant", "cubic"] * 3):
        n = int(rng.integers(1, 9))
        t = np.cumsum(rng.integers(1, 6, n)) / 24.0
        q = rng.normal(size=(n, 4))
        q /= np.linalg.norm(q, axis=1, keepdims=True)
        keys = [QuaternionKey(float(a), tuple(b), kind, *((tuple(rng.normal(size=4)), tuple(rng.normal(size=4)))
                                                            if kind == "cubic" else ()))
                for a, b in zip(t, q, strict=True)]
        chans[f"n{i}.rotation"] = QuaternionCurve(tuple(keys))
        chans[f"n{i}.translation.x"] = mc.Curve([mc.Key(float(a), float(b), "linear", "vector")
                                                 for a, b in zip(t, rng.normal(size=n), strict=True)])
    path = tmp / "rotations.glb"
    mc.io.write_any(mc.Clip(chans, fps=24.0, time_unit="second"), path)  # type: ignore[arg-type]
    return path


def _check_gltf(path: Path) -> int:
    """The bulk reader's rotation channels are column-backed and equal the per-key reference's;
    returns how many rotation channels the file has."""
    from motioncurves.io import gltf
    from motioncurves.quaternion import QuaternionCurve

    bulk = gltf._read_doc(gltf._load(path))
    ref = gltf._read_doc(gltf._load(path), per_key=True)
    assert list(bulk) == list(ref)
    n_rot = 0
    for name in ref:
        b, r = bulk[name], ref[name]
        assert list(b.channels) == list(r.channels)
        for ch, got in b.channels.items():
            want = r.channels[ch]
            if not isinstance(want, QuaternionCurve):
                continue
            n_rot += 1
            assert isinstance(got, QuaternionCurve) and "keys" not in got.__dict__  # no key objects made
            for x, y in zip(got._arrays(), want._arrays(), strict=True):
                np.testing.assert_array_equal(x, y, err_msg=ch)
            assert (got.pre, got.post, got.meta) == (want.pre, want.post, want.meta)
            t = want.times
            span = max(float(t[-1] - t[0]), 1.0)
            times = np.concatenate([np.linspace(t[0] - 2 * span, t[-1] + 2 * span, 801), t,
                                    np.nextafter(t, -np.inf), np.nextafter(t, np.inf)])
            for d in range(3):
                np.testing.assert_array_equal(got.evaluate(times, d), want.evaluate(times, d), err_msg=ch)
            assert got.keys == want.keys  # made on first use, the reference's
        lo, hi = r.time_range
        times = np.linspace(lo - 1.0, hi + 1.0, 1201)
        np.testing.assert_array_equal(b.sample(times, fast=False), r.sample(times, fast=False))
    return n_rot


@pytest.mark.parametrize("path", _files("*.gltf", "*.glb"), ids=lambda p: p.name)
def test_gltf_rotations_bulk_agree_with_per_key(path: Path) -> None:
    _check_gltf(path)


def test_gltf_rotations_bulk_agree_with_per_key_on_every_interpolation(tmp_path: Path) -> None:
    assert _check_gltf(_gltf_written(tmp_path)) == 9


def test_quaternion_columns_refuse_bad_keys_as_the_constructor() -> None:
    """QuaternionCurve.of_arrays gives the constructor's error, naming the key and field."""
    from motioncurves.quaternion import QuaternionCurve, QuaternionKey

    t = np.array([0.0, 1.0, 2.0])
    q = np.array([[0, 0, 0, 1], [0, 1, 0, 0], [1, 0, 0, 0]], dtype=float)
    tan = np.zeros((3, 4))
    cases = [(t[[0, 2, 1]], q, tan, "cubic"), (t, q * 1.01, tan, "cubic"), (t, q, tan, "spline"),
             (np.array([0.0, np.nan, 2.0]), q, tan, "linear"), (t, q, np.full((3, 4), np.inf), "cubic")]
    for tt, qq, tn, kind in cases:
        with pytest.raises(mc.FormatError) as ref:
            QuaternionCurve(tuple(QuaternionKey(float(a), tuple(b), kind, tuple(c), tuple(c))
                                  for a, b, c in zip(tt, qq, tn, strict=True)))
        with pytest.raises(mc.FormatError) as got:
            QuaternionCurve.of_arrays(tt, qq, kind, in_tangent=tn, out_tangent=tn)
        assert str(got.value) == str(ref.value) and got.value.key == ref.value.key is not None
    with pytest.raises(mc.FormatError, match="cycle_offset"):
        QuaternionCurve.of_arrays(t, q, post="cycle_offset")


# -- Lottie ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("path", _files("lottie*/*.json", "lottie-*.json"), ids=lambda p: p.name)
def test_lottie_bulk_agrees_with_per_key(path: Path) -> None:
    from motioncurves.io import lottie

    doc = json.loads(path.read_text())
    bulk = lottie._read_doc(doc, str(path))
    assert any("_src" in c.__dict__ for c in bulk.channels.values())
    assert_same_clip(bulk, lottie._read_doc(json.loads(path.read_text()), str(path), per_key=True))

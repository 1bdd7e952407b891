"""Maya ASCII (.ma animCurve nodes, .anim): maya-usd's expected knots, real scenes, Maya tangent
types, round trips, and errors."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.io.maya import read_maya, write_maya
from motioncurves.tangents.maya import maya_slopes

DATA = Path(__file__).parent / "data" / "maya"
SCENE = DATA / "maya-usd_UsdExportCameraAttrSplineTest.ma"
EXPECTED = json.loads((DATA / "maya-usd_UsdExportCameraAttrSplineTest_expected_usd_knots.json").read_text())
#: maya-usd's USD attribute -> the Maya channel it comes from and the unit factor applied
SOURCE = {"focalLength": ("orthoCamera.focalLength", 1.0), "focusDistance": ("orthoCamera.focusDistance", 1.0),
          "fStop": ("orthoCamera.fStop", 1.0), "horizontalAperture": ("orthoCamera.orthographicWidth", 10.0),
          "verticalAperture": ("orthoCamera.orthographicWidth", 10.0)}


def _knots(curve: mc.Curve) -> dict[float, dict[str, float]]:
    hin, hout = curve.handles
    out = {}
    for k, hi, ho in zip(curve.keys, hin, hout, strict=True):
        out[k.t] = {"Value": k.v, "PreTanWidth": -hi[0], "PostTanWidth": ho[0],
                    "PreTanSlope": hi[1] / hi[0] if hi[0] else 0.0, "PostTanSlope": ho[1] / ho[0] if ho[0] else 0.0}
    return out


def test_maya_usd_expected_knots() -> None:
    clip = read_maya(SCENE)
    assert clip.fps == 24 and clip.time_unit == "frame"
    checked = 0
    for attr in EXPECTED["attributes"]:
        if attr["camera"] == "perspCamera":
            # aperture offsets: (film offset + shake) * 25.4; both curves share key times
            base = "horizontal" if attr["usd_attribute"].startswith("horizontal") else "vertical"
            a, b = clip[f"perspCamera.{base}FilmOffset"], clip[f"perspCamera.{base}Shake"]
            got = {k.t: {"Value": (k.v + kb.v) * 25.4} for k, kb in zip(a.keys, b.keys, strict=True)}
            widths = _knots(a)
            for t in got:
                got[t].update({f: widths[t][f] for f in ("PreTanWidth", "PostTanWidth", "PreTanSlope", "PostTanSlope")})
            if attr["extrapolation"]:
                assert a.pre.mode == "cycle_offset" and a.post.mode == "oscillate"
        else:
            name, factor = SOURCE[attr["usd_attribute"]]
            got = _knots(clip[name])
            for t in got:
                got[t]["Value"] *= factor
        assert len(got) == attr["knot_count"]
        for knot in attr["knots"].values():
            mine = got[knot["Time"]]
            for field, want in knot.items():
                if field == "Time":
                    continue
                if field in ("PreTanWidth", "PostTanWidth") and want == 8.0:
                    continue  # maya-usd's outer (unused) end widths, exporter specific
                assert mine[field] == pytest.approx(want, abs=1e-3), (attr["usd_attribute"], knot["Time"], field)
                checked += 1
    assert checked > 40


def test_real_scenes_import() -> None:
    big = read_maya(DATA / "studiolibrary_test_older_version_animation.ma")
    assert len(big.names) == 881
    kinds = [big[n].meta["maya"]["type"] for n in big.names]
    assert (kinds.count("animCurveTA"), kinds.count("animCurveTL"), kinds.count("animCurveTU")) == (276, 276, 329)
    assert all(big[n].pre.mode == big[n].post.mode == "cycle_offset" for n in big.names)  # .pre 4 / .pst 4
    assert all(2 <= len(big[n].keys) <= 3 for n in big.names)
    assert big.sample(np.linspace(-10, 30, 41)).shape == (881, 41)
    anim = read_maya(DATA / "studiolibrary_anim.ma")
    assert len(anim.names) == 17
    steps = [n for n in anim.names if anim[n].keys[0].interp == "constant"]
    assert steps  # .kot 5 on bool/enum channels
    bake = read_maya(DATA / "studiolibrary_test_bake_connected_animation.ma")
    c2 = bake["CURVE2"]
    assert len(c2.keys) == 10 and c2.keys[0].tangent[1] == "free" and c2.keys[1].tangent[1] == "maya_auto"


@pytest.mark.parametrize("path", sorted(DATA.glob("*.ma")), ids=lambda p: p.stem)
@pytest.mark.parametrize("ext", [".ma", ".anim"])
def test_round_trip_is_lossless(path: Path, ext: str, tmp_path: Path) -> None:
    clip = read_maya(path)
    out = tmp_path / f"rt{ext}"
    write_maya(clip, out)
    again = read_maya(out)
    assert again.names == clip.names
    lo, hi = clip.time_range
    t = np.linspace(lo - 25, hi + 25, 257)
    for n in clip.names:
        a, b = clip[n], again[n]
        assert [(k.t, k.v, k.interp, k.tangent) for k in a.keys] == [(k.t, k.v, k.interp, k.tangent) for k in b.keys]
        assert np.max(np.abs(a(t) - b(t))) <= 1e-9 * max(1.0, float(np.ptp(a(t))))


def test_auto_tangent_rule() -> None:
    t = np.array([0.0, 10, 20, 30, 40])
    v = np.array([0.0, 5, 6, 2, 2])
    m = maya_slopes("maya_auto", t, v)
    assert m[0] == 0 and m[-1] == 0          # ends flat
    assert m[3] == 0                          # a minimum
    assert m[2] == 0                          # an extremum (5 -> 6 -> 2)
    assert m[1] == pytest.approx(min(6 / 20, 3 * 1 / 10, 3 * 5 / 10))
    s = maya_slopes("maya_spline", t, v)
    assert s[1] == pytest.approx(0.3) and s[0] == pytest.approx(0.5)
    c = maya_slopes("maya_clamped", t, np.array([0.0, 5, 5.02, 2, 0]))
    assert c[1] == 0 and c[2] == 0


def test_export_converts_and_reports(tmp_path: Path) -> None:
    clip = mc.load(Path(mc.__file__).parent / "examples" / "camera_move.json")
    report = write_maya(clip, tmp_path / "cam.ma")
    again = read_maya(tmp_path / "cam.ma")
    t = np.linspace(-10, 120, 521)
    for (n, ch), m in zip(clip.channels.items(), again.names, strict=True):
        err = float(np.max(np.abs(ch(t) - again[m](t))))
        assert err <= max(report[n]["max_error"] * 1.5, 1e-9)


@pytest.mark.parametrize("suffix", [".ma", ".anim"])
def test_a_jump_is_a_stepped_key_one_tick_before(tmp_path: Path, suffix: str) -> None:
    """Maya keys hold one value: a dual-valued key is written as a stepped key 1/6000 s before it
    holding the arriving value; read back, the curve is the clip but in that tick, and the report
    says what that tick costs (the slope there times a tick), measured."""
    from motioncurves.measure import deviation

    clip = mc.Clip({"a.tx": mc.Curve([mc.Key(0, 0, interp="linear"), mc.Key(10, 1, v_in=2)])}, fps=24)
    rep = write_maya(clip, tmp_path / f"x{suffix}")["a.tx"]
    back = next(iter(read_maya(tmp_path / f"x{suffix}").channels.values()))
    assert [k.t for k in back.keys] == [0, 10 - 24 / 6000, 10]
    assert any("one tick" in n for n in rep["notes"])
    measured = deviation(clip["a.tx"], back).value
    assert measured <= rep["max_error"] <= 1.0001 * measured
    assert 0.2 * 24 / 6000 * 0.99 <= measured <= 0.2 * 24 / 6000 * 1.01  # the slope (0.2 / frame) x a tick


def test_malformed_files_name_the_place(tmp_path: Path) -> None:
    bad = tmp_path / "bad.ma"
    bad.write_text('//Maya ASCII 2020 scene\ncreateNode animCurveTL -n "a_translateX";\n'
                   '\tsetAttr -s 2 ".ktv[0:1]"  1 0 10;\n')
    with pytest.raises(mc.FormatError) as e:
        read_maya(bad)
    assert str(bad) in str(e.value) and "line 3" in str(e.value) and "ktv" in str(e.value)
    with pytest.raises(mc.FormatError, match="no such file"):
        read_maya(tmp_path / "none.ma")
    anim = tmp_path / "bad.anim"
    anim.write_text("animVersion 1.1;\ntimeUnit film;\nanim translate.translateX translateX a 0 0 0;\n"
                    "animData {\n  keys {\n    1 0 bogus auto 1 1 0;\n  }\n}\n")
    with pytest.raises(mc.FormatError, match="bogus"):
        read_maya(anim)


def test_time_units(tmp_path: Path) -> None:
    f = tmp_path / "u.ma"
    f.write_text('//Maya ASCII\ncurrentUnit -t ntsc;\ncreateNode animCurveTU -n "n_v";\n'
                 '\tsetAttr -s 2 ".ktv[0:1]"  0 0 30 1;\n')
    assert read_maya(f).fps == 30


def fixed_tangent_anim(path: Path, keys: list[tuple[float, ...]], time_unit: str, weighted: bool) -> Path:
    """An .anim file of one curve (cube.translateX) with fixed tangents: per key (frame, value, in
    angle, in weight, out angle, out weight), angles in degrees."""
    lines = ["animVersion 1.1;", "mayaVersion 2024;", f"timeUnit {time_unit};", "linearUnit cm;",
             "angularUnit deg;", f"startTime {keys[0][0]};", f"endTime {keys[-1][0]};",
             "anim translate.translateX translateX cube 0 0 0;", "animData {", "  input time;", "  output linear;",
             f"  weighted {int(weighted)};", "  preInfinity constant;", "  postInfinity constant;", "  keys {"]
    lines += [f"    {f} {v} fixed fixed 0 0 0 {ia} {iw} {oa} {ow};" for f, v, ia, iw, oa, ow in keys]
    lines += ["  }", "}"]
    path.write_text("\n".join(lines) + "\n")
    return path


def animx_weighted_segment(t: float, p0: tuple[float, float], p1: tuple[float, float], p2: tuple[float, float],
                           p3: tuple[float, float]) -> float:
    """An independent re-statement of AnimX's weighted (Bezier) segment: the inner control times are
    normalised to the interval, a handle reaching past the interval is repaired keeping the first
    (the monotonicity ellipse x1^2 + x2^2 + x1 x2 - 2 (x1 + x2) + 1 <= 0 in the symmetric control
    vector [0, x1, 1 - x2, 1]), its value scaled along, then x(u) = t is solved on [0, 1]."""
    eps = 2.220446049250313e-16
    h = p3[0] - p0[0]
    n1, n2 = (p1[0] - p0[0]) / h, (p2[0] - p0[0]) / h
    o1, o2 = n1, n2
    n1, n2 = max(n1, 0.0), min(n2, 1.0)
    if n1 > 1.0 or n2 < 0.0:
        a, b = max(n1, 0.0), max(1.0 - n2, 0.0)
        if (a > 1.0 or b > 1.0) and a * (a - 2.0 + b) + b * (b - 2.0) + 1.0 + eps > 0.0:
            if a + eps < 4.0 / 3.0:
                disc = math.sqrt((a - 2.0) ** 2 - 4.0 * (a - 1.0) ** 2)
                hi, lo = (2.0 - a + disc) / 2.0, (2.0 - a - disc) / 2.0
                if b + eps > hi:
                    b = hi - eps
                elif b < lo + eps:
                    b = lo + eps
            else:
                a, b = 4.0 / 3.0 - eps, 1.0 / 3.0 - eps
        n1, n2 = a, 1.0 - b
    y1 = p1[1] if n1 == o1 or o1 == 0 else p0[1] + (p1[1] - p0[1]) * n1 / o1
    y2 = p2[1] if n2 == o2 or o2 == 1 else p3[1] - (p3[1] - p2[1]) * (1.0 - n2) / (1.0 - o2)
    s = (t - p0[0]) / h
    lo_u, hi_u = 0.0, 1.0
    for _ in range(200):  # x(u) is monotone after the repair: bisection
        u = 0.5 * (lo_u + hi_u)
        x = 3 * (1 - u) ** 2 * u * n1 + 3 * (1 - u) * u * u * n2 + u ** 3
        lo_u, hi_u = (u, hi_u) if x < s else (lo_u, u)
    u = 0.5 * (lo_u + hi_u)
    return float((1 - u) ** 3 * p0[1] + 3 * (1 - u) ** 2 * u * y1 + 3 * (1 - u) * u * u * y2 + u ** 3 * p3[1])


def test_weighted_fixed_tangents_evaluate_as_animx(tmp_path: Path) -> None:
    """A weighted .anim curve with fixed tangents (angles and weights in seconds-by-value space),
    short, long and interval-overshooting ones, against a re-statement of AnimX's evaluation."""
    fps = 24.0
    keys = [  # frame, value, in angle, in weight, out angle, out weight
        (0, 0.0, 0.0, 1.0, 30.0, 0.4),
        (12, 5.0, 60.0, 0.2, -10.0, 0.9),
        (20, 1.0, -45.0, 0.05, 80.0, 2.5),  # the out tangent reaches past the next key: repaired
        (30, 4.0, 15.0, 3.0, 0.0, 0.3),  # the in tangent reaches past the previous key too
    ]
    ch = read_maya(fixed_tangent_anim(tmp_path / "w.anim", keys, "film", weighted=True))["cube.translateX"]
    assert ch.weighted

    def tan(angle: float, weight: float) -> tuple[float, float]:
        a = math.radians(angle)
        return weight * math.cos(a), weight * math.sin(a)

    ref, times = [], []
    for (f0, v0, _, _, oa, ow), (f1, v1, ia, iw, _, _) in zip(keys[:-1], keys[1:], strict=True):
        t0, t1 = f0 / fps, f1 / fps
        ox, oy = tan(oa, ow)
        ix, iy = tan(ia, iw)
        for f in np.linspace(f0, f1, 97)[1:-1]:
            times.append(f)
            ref.append(animx_weighted_segment(f / fps, (t0, v0), (t0 + ox / 3, v0 + oy / 3),
                                              (t1 - ix / 3, v1 - iy / 3), (t1, v1)))
    got = np.asarray(ch(np.array(times)))
    span = float(np.ptp(ref))
    # AnimX repairs onto the monotonicity limit (less an epsilon), motioncurves' keep_start as Ts
    # does, 1e-5 inside it: the repaired segment differs by that much of a handle
    err = np.abs(got - np.array(ref)) / span
    plain = np.array([f < 20 for f in times])
    assert err[plain].max() <= 1e-12
    assert err.max() <= 1e-4


def test_non_weighted_fixed_tangents_evaluate_as_animx(tmp_path: Path) -> None:
    """Non-weighted: AnimX uses only each tangent's slope y / x (per second) in a cubic Hermite over
    the interval, whatever the tangent's length."""
    fps = 30.0
    keys = [(0, 0.0, 0.0, 1.0, 30.0, 0.4), (9, 5.0, 60.0, 0.2, -10.0, 9.0), (21, 1.0, -45.0, 0.05, 80.0, 2.5)]
    ch = read_maya(fixed_tangent_anim(tmp_path / "h.anim", keys, "ntsc", weighted=False))["cube.translateX"]
    assert not ch.weighted
    times, ref = [], []
    for (f0, v0, _, _, oa, _), (f1, v1, ia, _, _, _) in zip(keys[:-1], keys[1:], strict=True):
        t0, t1 = f0 / fps, f1 / fps
        h = t1 - t0
        m0, m1 = math.tan(math.radians(oa)), math.tan(math.radians(ia))  # per second
        for f in np.linspace(f0, f1, 61):
            s = (f / fps - t0) / h
            h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
            times.append(f)
            ref.append(h00 * v0 + h10 * h * m0 + h01 * v1 + h11 * h * m1)
    got = np.asarray(ch(np.array(times)))
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 * float(np.ptp(ref)))


def test_anim_names_with_whitespace_and_zero_handles_read_back(tmp_path: Path) -> None:
    """A Lottie layer's channels (``Layer.Ellipse Group.transform.scale.x``, Bézier keys with
    zero-length handles): the .anim ``anim`` line is split at whitespace, so such names are
    written with ``_`` (noted), every channel reads back as itself and measures 0 on the grid."""
    def bounce(v0: float, v1: float) -> mc.Curve:
        return mc.Curve([mc.Key(55, v0, "bezier", in_handle=(-1.0, 0.0), out_handle=(0.0, 0.0)),
                         mc.Key(60, v1, "bezier", in_handle=(0.0, 0.0), out_handle=(0.0, -0.0)),
                         mc.Key(65, v0, "bezier", in_handle=(0.0, -0.0), out_handle=(1.0, 0.0))])
    names = ["Layer.Ellipse Group.transform.position.x", "Layer.Ellipse Group.transform.scale.x",
             "Layer.Ellipse_Group.transform.scale.x", "Layer.Ellipse Group.transform.scale.y"]
    clip = mc.Clip({n: bounce(100.0 + i, 136.0 - 3 * i) for i, n in enumerate(names)}, fps=60)
    report = write_maya(clip, tmp_path / "ball.anim")
    back = read_maya(tmp_path / "ball.anim")
    assert list(back.channels) == names  # the file records each name Maya's naming changes
    assert [report[n]["maya_name"] for n in names] == ["Layer_Ellipse_Group_transform.translateX",
                                                       "Layer_Ellipse_Group_transform.scaleX",
                                                       "Layer_Ellipse_Group_transform_2.scaleX",
                                                       "Layer_Ellipse_Group_transform.scaleY"]
    for i, (name, got) in enumerate(zip(names, back.channels.values(), strict=True)):
        grid = mc.measure.dense_times(clip[name], got)
        assert mc.measure.deviation(clip[name], got, grid).value == 0.0
        assert report[name]["max_error"] == 0.0 and report[name]["keys"] == 3
        assert got.keys[1].v == 136.0 - 3 * i
        assert any(n.startswith("written as Maya's") for n in report[name]["notes"])


def test_anim_read_back_mismatch_names_key_and_field() -> None:
    from motioncurves.errors import FormatError
    from motioncurves.io.maya import _same_keys

    back = mc.Curve([mc.Key(0, 1.0), mc.Key(5, 2.0), mc.Key(9, 3.0)])
    _same_keys(([0, 5, 9], [1.0, 2.0, 3.0]), back, "a.anim", "n.x")
    with pytest.raises(FormatError, match=r"channel n\.x, key 1, field value: .*value 2\.5 written, 2\.0 read"):
        _same_keys(([0, 5, 9], [1.0, 2.5, 3.0]), back, "a.anim", "n.x")
    with pytest.raises(FormatError, match=r"key 3, field time: .*4 keys written, 3 read"):
        _same_keys(([0, 5, 9, 12], [1.0, 2.0, 3.0, 4.0]), back, "a.anim", "n.x")


def test_report_at_is_null_where_the_error_is_zero(tmp_path) -> None:
    """A writer's report names no time for an error of 0 (every time attains it): ``at`` is None,
    as the fit report's is, not the first time of the grid (two periods out in the extrapolation);
    a channel with an error names a time inside the data."""
    from motioncurves.io.maya import write_maya

    clip = mc.Clip({"a.tx": mc.Curve([mc.Key(0, 0.0, "linear"), mc.Key(24, 2.0, "linear")]),
                    "a.ty": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0), mc.Key(24, 0.0)])})
    for suffix in (".ma", ".anim"):
        rep = write_maya(clip, tmp_path / f"a{suffix}")
        assert rep["a.tx"]["max_error"] == 0.0 and rep["a.tx"]["at"] is None

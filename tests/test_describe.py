"""``analysis.describe_clip`` (the facts ``motioncurves info`` prints), computed for every channel at
once, against the per-channel function it replaced (tests/describe_reference.py, kept verbatim):
the same facts, number for number, on every bundled example, the museum, the real files the
readers' tests use and seeded random clips of every interpolation, tangent mode, extrapolation
(counts, beyond rules, seams), dual-valued key, easing direction, B-spline degree, rotation
channel and inner loop.

Both run on the engine's numpy path (``MOTIONCURVES_KERNELS=0``): the compiled kernels agree with
it to 1e-12, not bit for bit, and would make the reference's own digits depend on when they load.
The JSON text is compared, so that -0.0 and 0.0, 1 and 1.0, NaN and the order of the keys count.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from describe_reference import describe_clip as reference

import motioncurves as mc
from motioncurves import io as mcio
from motioncurves import museum
from motioncurves.analysis import describe_clip
from motioncurves.bspline import BSplineCurve
from motioncurves.columns import curves as table_curves
from motioncurves.curve import ANTI_REGRESSION, AUTO_SMOOTHING
from motioncurves.extrapolation import Extrapolation
from motioncurves.keys import EASINGS, INTERPS, TANGENTS
from motioncurves.loops import InnerLoop
from motioncurves.quaternion import QuaternionCurve, QuaternionKey

DATA = Path(__file__).parent / "data"
EXAMPLES = sorted((Path(mc.__file__).parent / "examples").glob("*.json"))
#: real files of every reader (the slowest of the reference's, the 4 s Maya scene, left out)
FILES = sorted([*DATA.glob("bvh/*.bvh"), *DATA.glob("fbx/*.fbx"), *DATA.glob("lottie/*.json"),
                *DATA.glob("gltf/**/*.gltf"), *DATA.glob("gltf/**/*.glb"), DATA / "maya" / "studiolibrary_anim.ma",
                DATA / "blender" / "studiolibrary_anim.anim"])


@pytest.fixture(autouse=True)
def _numpy_path(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MOTIONCURVES_KERNELS", "0")


def same_facts(clip: mc.Clip, again: mc.Clip | None = None) -> None:
    """The new facts of ``clip`` (and of ``again``, the same clip built afresh) are the reference's."""
    want = json.dumps(reference(clip))
    assert json.dumps(describe_clip(clip)) == want
    if again is not None:
        assert json.dumps(describe_clip(again)) == want


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_bundled_examples(path: Path) -> None:
    same_facts(mc.load(path), mc.load(path))


def test_museum() -> None:
    same_facts(museum.clip(), museum.clip())


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(DATA)))
def test_real_files(path: Path) -> None:
    clips = mcio.read_clips(path)
    assert clips
    for name, clip in clips.items():
        same_facts(clip, mcio.read_clips(path)[name])


# -- seeded random clips ---------------------------------------------------------------------------


def extrapolation(rng: np.random.Generator) -> Extrapolation:
    mode = str(rng.choice(["constant", "linear", "cycle", "cycle_offset", "oscillate"]))
    if mode == "linear":
        return Extrapolation("linear", slope=float(rng.normal()) if rng.random() < 0.4 else None)
    if mode == "constant":
        return Extrapolation("constant")
    count = int(rng.integers(1, 4)) if rng.random() < 0.5 else None
    return Extrapolation(mode, count=count, beyond=str(rng.choice(["constant", "linear"])) if count else "constant",
                         seam=str(rng.choice(["near", "far", "start"])))


def random_curve(rng: np.random.Generator, n: int, *, loop: bool = False) -> mc.Curve:
    t = np.round(np.cumsum(rng.uniform(0.25, 6.0, n)) + rng.uniform(-30, 30), int(rng.integers(0, 4)))
    t = np.unique(t)
    scale = float(rng.choice([1e-3, 1.0, 90.0]))
    v = rng.normal(size=len(t)) * scale
    if len(t) > 2:  # held values: flat segments, corners, bounces
        v[rng.random(len(t)) < 0.2] = v[0]
    keys = []
    for i in range(len(t)):
        interp = str(rng.choice(INTERPS)) if rng.random() < 0.6 else str(rng.choice(["bezier", "linear"]))
        tangent = (str(rng.choice(TANGENTS)), str(rng.choice(TANGENTS)))
        if rng.random() < 0.3:
            tangent = (tangent[0], tangent[0])
        third = rng.random() < 0.3  # a third of the neighbouring interval: a polynomial segment
        dt_in = (t[i] - t[i - 1]) / 3 if third and i else float(rng.uniform(0, 4))
        dt_out = (t[i + 1] - t[i]) / 3 if third and i + 1 < len(t) else float(rng.uniform(0, 4))
        kw: dict[str, object] = {}
        if rng.random() < 0.12:
            kw["v_in"] = float(v[i] + rng.normal() * scale)
        if rng.random() < 0.4:
            kw["easing"] = str(rng.choice(EASINGS))
        if rng.random() < 0.3:
            kw.update(back=float(rng.uniform(0, 3)), amplitude=float(rng.uniform(0, 2)),
                      period=float(rng.uniform(0.5, 6)), tension=float(rng.uniform(-1, 1)),
                      continuity=float(rng.uniform(-1, 1)), bias=float(rng.uniform(-1, 1)))
        keys.append(mc.Key(float(t[i]), float(v[i]), interp, tangent, (-dt_in, float(rng.normal() * scale)),
                           (dt_out, float(rng.normal() * scale)), **kw))  # type: ignore[arg-type]
    fields: dict[str, object] = dict(
        weighted=bool(rng.random() < 0.5), auto_smoothing=str(rng.choice(AUTO_SMOOTHING)),
        anti_regression=str(rng.choice(ANTI_REGRESSION)), pre=extrapolation(rng), post=extrapolation(rng),
        unit=rng.choice([None, "m", "degree"]))
    if loop and len(t) >= 4:
        fields["inner_loop"] = InnerLoop(float(t[1]), float(t[3]), int(rng.integers(0, 3)), int(rng.integers(0, 3)),
                                         float(rng.normal()))
    try:
        return mc.Curve(keys, **fields)  # type: ignore[arg-type]
    except (ValueError, mc.FormatError):  # (an inner loop these keys cannot hold: none)
        fields.pop("inner_loop", None)
        return mc.Curve(keys, **fields)  # type: ignore[arg-type]


def random_bspline(rng: np.random.Generator) -> BSplineCurve:
    k = int(rng.integers(1, 6))
    n = int(rng.integers(k + 1, k + 12))
    inner = np.sort(rng.uniform(0, 20, n - k - 1))
    if len(inner) > 2 and rng.random() < 0.5:
        inner[1] = inner[2]  # a double knot: lower continuity there
    knots = np.concatenate([[0.0] * (k + 1), inner, [20.0] * (k + 1)])
    return BSplineCurve(k, knots, rng.normal(size=n) * 5, pre=extrapolation(rng), post=extrapolation(rng))


def random_rotation(rng: np.random.Generator) -> QuaternionCurve:
    q = rng.normal(size=(int(rng.integers(1, 6)), 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    times = np.cumsum(rng.uniform(1, 5, len(q)))
    return QuaternionCurve(tuple(QuaternionKey(float(a), tuple(b)) for a, b in zip(times, q, strict=True)))


def random_clip(seed: int) -> mc.Clip:
    rng = np.random.default_rng(seed)
    chans: dict[str, object] = {}
    for c in range(int(rng.integers(4, 14))):
        r = rng.random()
        if r < 0.1:
            chans[f"node{c}.spline"] = random_bspline(rng)
        elif r < 0.16:
            chans[f"node{c}.rotation"] = random_rotation(rng)
        else:
            n = int(rng.choice([1, 2, 3, int(rng.integers(4, 40))]))
            chans[f"node{c}.tx"] = random_curve(rng, n, loop=rng.random() < 0.15)
    return mc.Clip(chans, fps=float(rng.choice([24.0, 30.0])), time_unit=str(rng.choice(["frame", "second"])))


@pytest.mark.parametrize("seed", range(40))
def test_random_clips(seed: int) -> None:
    clip = random_clip(seed)
    loaded = mc.loads(json.dumps(clip.to_dict()))  # the loader's table-backed curves: the bulk path
    same_facts(clip, random_clip(seed))
    same_facts(loaded)


def test_every_mode_is_drawn() -> None:
    """The random clips above hold every interpolation, tangent mode and extrapolation mode."""
    interps, tangents, modes, seams = set(), set(), set(), set()
    for seed in range(40):
        for ch in random_clip(seed).channels.values():
            if isinstance(ch, mc.Curve):
                interps |= {k.interp for k in ch.keys}
                tangents |= {m for k in ch.keys for m in k.tangent}
            if not isinstance(ch, QuaternionCurve):
                modes |= {ch.pre.mode, ch.post.mode}
                seams |= {ch.pre.seam, ch.post.seam}
    assert interps == set(INTERPS) and tangents == set(TANGENTS)
    assert modes == {"constant", "linear", "cycle", "cycle_offset", "oscillate"} and seams == {"near", "far", "start"}


def test_many_channels_one_table() -> None:
    """A clip of many channels sharing one bulk-compiled table, some of them with overshoots,
    jumps (dual-valued keys) and corners: the per-channel facts do not depend on their neighbours."""
    rng = np.random.default_rng(7)
    arrays = []
    for _ in range(300):
        n = int(rng.integers(2, 30))
        t = np.cumsum(rng.uniform(0.5, 4, n))
        arrays.append({"t": t, "v": rng.normal(size=n) * 10,
                       "interp": rng.choice(["bezier", "linear", "constant", "step_next"], n),
                       "tangent": rng.choice(["auto", "auto_clamped", "vector", "catmull_rom", "natural"], n)})
    curves = table_curves(arrays)
    clip = mc.Clip({f"c{i}": c for i, c in enumerate(curves)})
    same_facts(clip)
    facts = describe_clip(clip)["channels"]
    assert any(d["overshoot"] for d in facts.values())  # (the comparison covers them)
    assert {c["class"] for d in facts.values() for c in d["continuity"]} >= {"C-1 (jump)", "C0", "C1", "C2"}

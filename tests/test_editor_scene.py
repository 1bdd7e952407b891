"""The editor's 3-D preview on the server side: the scene description route, the scene file (and
nothing else) served under /scene/ with the token, `edit --scene`, and the motion-path edit
(ops "path"). The browser side is tests/test_editor_preview.py."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("starlette")
try:
    from starlette.testclient import TestClient
except (ImportError, RuntimeError) as e:  # it needs httpx2 (or httpx)
    pytest.skip(f"starlette's TestClient is not available: {e}", allow_module_level=True)

import motioncurves as mc  # noqa: E402
from motioncurves import format as fmt  # noqa: E402
from motioncurves import measure, scene  # noqa: E402
from motioncurves.cli import main  # noqa: E402
from motioncurves.editor import ops, scenefile  # noqa: E402
from motioncurves.editor.server import create_app  # noqa: E402
from motioncurves.io.gltf import read_gltf  # noqa: E402

EXAMPLES = Path(mc.__file__).parent / "examples"
DATA = Path(__file__).parent / "data"
TOKEN = "scene-test-token"
BASE = "http://127.0.0.1:8766"


def client(path: Path, **kw) -> TestClient:
    return TestClient(create_app(path, TOKEN, port=8766, **kw), base_url=BASE)


def get(c: TestClient, url: str, token: bool = True):
    return c.get(url + (f"?token={TOKEN}" if token else ""))


@pytest.fixture
def gltf_pair(tmp_path: Path) -> tuple[Path, Path]:
    """A clip converted from a .gltf with an external buffer, beside the model (and a stranger)."""
    src = DATA / "gltf" / "InterpolationTest" / "glTF"
    for f in src.iterdir():
        shutil.copy(f, tmp_path / f.name)
    (tmp_path / "secret.txt").write_text("not for the browser")
    clip_path = tmp_path / "clip.json"
    assert main(["convert", str(tmp_path / "InterpolationTest.gltf"), str(clip_path)]) == 0
    return tmp_path / "InterpolationTest.gltf", clip_path


def test_the_description_route_is_motioncurves_scene(tmp_path: Path) -> None:
    p = tmp_path / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", p)
    with client(p) as c:
        assert get(c, "/scene.json", token=False).status_code == 403
        r = get(c, "/scene.json")
        assert r.status_code == 200 and r.headers["content-type"].startswith("application/json")
        assert r.json() == scene.describe(fmt.load(p)).to_dict()
        assert get(c, "/scene/bouncing_ball.json").status_code == 404  # no scene file: nothing served there


def test_only_the_scene_and_its_resources_are_served(gltf_pair: tuple[Path, Path]) -> None:
    model, clip_path = gltf_pair
    with client(clip_path) as c:
        d = get(c, "/scene.json").json()
        assert d["source"] == "gltf" and d["file"] == "/scene/InterpolationTest.gltf"
        r = get(c, d["file"])
        assert r.status_code == 200 and r.content == model.read_bytes()
        assert r.headers["content-type"] == "model/gltf+json"
        assert get(c, "/scene/interpolation.bin").content == (model.parent / "interpolation.bin").read_bytes()
        assert get(c, d["file"], token=False).status_code == 403
        for bad in ("/scene/secret.txt", "/scene/clip.json", "/scene/../clip.json", "/scene/%2e%2e/clip.json",
                    "/scene//etc/passwd", "/scene/"):
            assert get(c, bad).status_code == 404, bad
    # the description's nodes are the file's: its node indices drive the loaded scene
    clip = next(iter(read_gltf(model).values()))  # the first animation, as convert takes
    assert {o["name"]: o["node"] for o in d["objects"] if o["channels"]} == \
        {n: i for n, i in clip.meta["gltf"]["nodes"].items()}


def test_a_missing_scene_file_is_said_and_the_nodes_are_drawn(gltf_pair: tuple[Path, Path]) -> None:
    model, clip_path = gltf_pair
    model.unlink()
    with client(clip_path) as c:
        d = get(c, "/scene.json").json()
    assert d["source"] == "gltf" and d["file"] is None
    assert "InterpolationTest.gltf, which is not beside it" in d["notes"][0] and "--scene" in d["notes"][0]


def test_scene_option(tmp_path: Path, gltf_pair: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    model, _ = gltf_pair
    p = tmp_path / "x.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", p)
    assert main(["edit", str(p), "--no-browser", "--scene", str(tmp_path / "nope.glb")]) == 1
    err = capsys.readouterr().err
    assert "--scene" in err and "no such file" in err
    assert main(["edit", str(p), "--no-browser", "--scene", str(p)]) == 1
    assert "must be a glTF file" in capsys.readouterr().err
    bad = tmp_path / "bad.glb"
    bad.write_bytes(b"glTF\x02\x00\x00\x00")
    with pytest.raises(mc.errors.FormatError):
        scenefile.load(bad)
    # a clip given a scene explicitly drives that file's nodes by name
    clip = next(iter(read_gltf(model).values()))  # the first animation, as convert takes
    fresh = mc.Clip(dict(clip.channels), fps=clip.fps, time_unit=clip.time_unit)  # no meta: nothing names the file
    q = tmp_path / "plain.json"
    fmt.save(fresh, q)
    with client(q, scene=model) as c:
        d = get(c, "/scene.json").json()
        assert d["source"] == "gltf" and d["file"] == "/scene/InterpolationTest.gltf"
        assert get(c, d["file"]).status_code == 200
    with client(q) as c:
        assert get(c, "/scene.json").json()["source"] == "channels"


# -------------------------------------------------------------------------------------------------
# the motion-path edit
# -------------------------------------------------------------------------------------------------


def _ball() -> mc.Clip:
    return fmt.load(EXAMPLES / "bouncing_ball.json")


def test_path_edit_keys_the_translation_at_that_frame_and_keeps_the_rest() -> None:
    clip = _ball()
    t = 5.0
    res = ops.apply(clip, {"type": "path", "object": "ball", "t": t, "to": [1.2, 1.7, 9.0]})
    new = res.clip
    assert res.label == "Move motion path" and set(res.select) == {"ball.tx", "ball.ty"}
    for name in ("ball.tx", "ball.ty"):
        old, got = clip.channels[name], new.channels[name]
        assert len(got.keys) == len(old.keys) + 1
        i = res.select[name][0]
        assert got.keys[i].t == t
        others = [k for j, k in enumerate(got.keys) if j != i]
        assert [(k.t, k.v, k.interp) for k in others] == [(k.t, k.v, k.interp) for k in old.keys]
        # outside the new key's neighbours the curve has not moved
        lo, hi = got.keys[i - 1].t if i else -np.inf, got.keys[i + 1].t if i + 1 < len(got.keys) else np.inf
        tt = measure.dense_times(old)
        out = (tt <= lo) | (tt >= hi)
        np.testing.assert_allclose(got(tt[out]), old(tt[out]), atol=1e-12, rtol=0)
    assert float(new.channels["ball.tx"](t)) == 1.2 and float(new.channels["ball.ty"](t)) == 1.7
    assert new.channels["ball.sy"] is clip.channels["ball.sy"]  # the ball has no tz: z is not keyed


def test_path_edit_on_an_existing_key_moves_it_and_skips_still_axes() -> None:
    clip = _ball()
    tx = float(clip.channels["ball.tx"](12.0))
    res = ops.apply(clip, {"type": "path", "object": "ball", "t": 12.0, "to": [tx, 0.5, 0.0]})
    assert list(res.select) == ["ball.ty"]  # tx already there: no key on it
    ty = res.clip.channels["ball.ty"]
    assert len(ty.keys) == len(clip.channels["ball.ty"].keys)  # the contact key at 12 moved
    (i,) = res.select["ball.ty"]
    assert ty.keys[i].t == 12.0 and ty.keys[i].v == 0.5


def test_path_edit_through_a_moving_parent_and_its_errors() -> None:
    walk = fmt.load(EXAMPLES / "walk_cycle.json")
    res = ops.apply(walk, {"type": "path", "object": "hips", "t": 8.0, "to": [0.0, 1.2, 5.0]})
    s = scene.describe(res.clip)
    w = scene.world(s, scene.pose(s, res.clip, [8.0]))[s.by_name["hips"], 0, :3, 3]
    assert w[1] == pytest.approx(1.2, abs=1e-14)  # hips move in Y only; the root decides z
    for req, msg in [({"object": "arm_l", "t": 1.0, "to": [0, 0, 0]}, "no translation channel"),
                     ({"object": "nobody", "t": 1.0, "to": [0, 0, 0]}, "no object 'nobody'"),
                     ({"object": "hips", "t": 1.0, "to": [0, 0]}, "world position"),
                     ({"object": "hips", "t": 1.0, "to": [0, float("nan"), 0]}, "finite"),
                     ({"object": "hips", "t": 4.0, "to": [0, float(walk.channels["hips.ty"](4.0)), 0]},
                      "already there")]:
        with pytest.raises(ops.EditError, match=msg):
            ops.apply(walk, {"type": "path", **req})
    # the rotating prop's rotation channel cannot be keyed from a path; a quaternion-only object has no translation
    prop = fmt.load(EXAMPLES / "rotating_prop.json")
    with pytest.raises(ops.EditError, match="no translation channel"):
        ops.apply(prop, {"type": "path", "object": "prop", "t": 0.2, "to": [0, 0, 0]})


def test_path_edit_of_a_gltf_node_uses_the_sessions_scene() -> None:
    model = DATA / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
    (clip,) = read_gltf(model).values()
    clip = clip.replace(meta=None)  # nothing but the session's scene file knows the node tree
    nodes = scenefile.load(model).nodes
    s = scene.describe(clip, nodes=nodes)
    moving = next(o for o in s.objects if any(o.translate))
    t = float(np.mean(clip.time_range))
    target = [0.25, 0.5, -0.75]
    res = ops.apply(clip, {"type": "path", "object": moving.name, "t": t, "to": target}, nodes=nodes)
    s2 = scene.describe(res.clip, nodes=nodes)
    w = scene.world(s2, scene.pose(s2, res.clip, [t]))[s2.by_name[moving.name], 0, :3, 3]
    for k, d in enumerate(moving.translate):
        if d is not None:
            assert w[k] == pytest.approx(target[k], abs=1e-12)
    assert json.dumps(s2.to_dict())  # plain JSON

"""Clips: names, sampling all channels together, rotation channels."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_same_values
from scipy.spatial.transform import Rotation, Slerp

import motioncurves as mc
from motioncurves import _kernels
from motioncurves.quaternion import QuaternionCurve, QuaternionKey


def rotation_channel(interp: str = "linear") -> QuaternionCurve:
    rng = np.random.default_rng(3)
    q = Rotation.random(6, random_state=5).as_quat()
    q[3] *= -1  # a sign flip: slerp must take the shortest path anyway
    t = np.cumsum(rng.uniform(0.5, 2.0, 6))
    keys = []
    for i in range(6):
        tin = tuple(rng.normal(size=4) * 0.1) if interp == "cubic" else None
        tout = tuple(rng.normal(size=4) * 0.1) if interp == "cubic" else None
        keys.append(QuaternionKey(t[i], tuple(q[i]), interp, tin, tout))
    return QuaternionCurve(tuple(keys))


def test_names_split_at_the_last_dot_and_getitem() -> None:
    rot = rotation_channel()
    clip = mc.Clip({"Cube.001.rotation": rot, "Cube.001.translation.x": mc.Curve([mc.Key(0, 1.0)])})
    assert clip.names == ("Cube.001.rotation.x", "Cube.001.rotation.y", "Cube.001.rotation.z",
                          "Cube.001.rotation.w", "Cube.001.translation.x")
    t = np.linspace(0, 12, 50)
    all_ = clip.sample(t, fast=False)  # (the channel below on the same path: bit for bit)
    np.testing.assert_array_equal(all_[2], clip["Cube.001.rotation.z"](t))
    np.testing.assert_array_equal(all_[4], clip["Cube.001.translation.x"](t, fast=False))
    assert "Cube.001.rotation.w" in clip and "Cube.001.rotation.q" not in clip
    with pytest.raises(KeyError, match="no channel"):
        clip["nope"]


def test_slerp_matches_scipy_shortest_path() -> None:
    rot = rotation_channel()
    t = np.array([k.t for k in rot.keys])
    q = np.array([k.q for k in rot.keys])
    ref = Slerp(t, Rotation.from_quat(q))
    ts = np.linspace(t[0], t[-1], 400)
    got = rot.evaluate(ts).T
    exp = ref(ts).as_quat()
    # same rotation (q and -q are the same rotation)
    dots = np.abs(np.sum(got * exp, axis=1))
    assert np.max(np.abs(dots - 1)) < 1e-12
    np.testing.assert_allclose(np.linalg.norm(got, axis=1), 1.0, atol=1e-12)
    # values hold outside the keys
    np.testing.assert_allclose(rot.evaluate([t[0] - 5, t[-1] + 5]).T, [q[0], q[-1]])


@pytest.mark.parametrize("interp", ["linear", "cubic"])
def test_rotation_derivatives_against_finite_differences(interp: str) -> None:
    rot = rotation_channel(interp)
    t = np.array([k.t for k in rot.keys])
    ts = (t[:-1] + t[1:]) / 2 + 0.013
    h = 1e-5
    for d in (1, 2, 3):
        fd = (rot.evaluate(ts + h, d - 1) - rot.evaluate(ts - h, d - 1)) / (2 * h)
        got = rot.evaluate(ts, d)
        assert np.max(np.abs(got - fd)) < 1e-4 * max(1.0, float(np.max(np.abs(fd))))


def test_cubic_rotation_is_normalised_hermite() -> None:
    rot = rotation_channel("cubic")
    k0, k1 = rot.keys[1], rot.keys[2]
    h = k1.t - k0.t
    u = 0.3
    p0, p1 = np.array(k0.q), np.array(k1.q)
    m0, m1 = np.array(k0.out_tangent) * h, np.array(k1.in_tangent) * h
    p = (2 * u**3 - 3 * u**2 + 1) * p0 + (u**3 - 2 * u**2 + u) * m0 + (-2 * u**3 + 3 * u**2) * p1 + (u**3 - u**2) * m1
    np.testing.assert_allclose(rot.evaluate([k0.t + u * h])[:, 0], p / np.linalg.norm(p), atol=1e-14)


def test_sample_out_buffer_and_shapes() -> None:
    clip = mc.load(str(__import__("pathlib").Path(mc.__file__).parent / "examples" / "walk_cycle.json"))
    t = np.arange(-40.0, 80.0)
    out = np.empty((len(clip.names), len(t)))
    res = clip.sample(t, out=out)
    assert res is out
    assert_same_values(out, clip.sample(t))  # another call: either path (see assert_same_values)
    with pytest.raises(ValueError, match="shape"):
        clip.sample(t, out=np.empty((1, 1)))
    d = clip.sample_dict([0.0, 16.0])
    assert set(d) == set(clip.names)


def test_clip_validation() -> None:
    with pytest.raises(mc.FormatError, match="fps"):
        mc.Clip({}, fps=0)
    with pytest.raises(mc.FormatError, match="time_unit"):
        mc.Clip({}, time_unit="tick")


def test_notebook_display_is_a_png() -> None:
    clip = mc.load(str(__import__("pathlib").Path(mc.__file__).parent / "examples" / "bouncing_ball.json"))
    for obj in (clip, clip["ball.ty"]):
        png = obj._repr_png_()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000


@pytest.mark.skipif(not _kernels.enabled(), reason="the compiled kernels are disabled (MOTIONCURVES_KERNELS=0)")
def test_sample_fast_parameter_is_the_engines() -> None:
    # every museum exhibit (all interpolations, tangent modes and extrapolations) plus a rotation
    # channel: fast=False (the numpy reference), fast=True (the kernels) and the default agree, and
    # Curve.__call__ and Piecewise.__call__ take the same keyword
    from motioncurves import museum

    clip = museum.clip()
    clip = mc.Clip({**{n: clip.channels[n] for n in clip.channels}, "bone.rotation": rotation_channel("cubic")})
    t = np.random.default_rng(7).uniform(-60.0, 160.0, 500)
    ref = clip.sample(t, fast=False)
    np.testing.assert_allclose(clip.sample(t, fast=True), ref, rtol=0, atol=1e-9)
    np.testing.assert_allclose(clip.sample(t), ref, rtol=0, atol=1e-9)
    np.testing.assert_allclose(clip.sample(t, 1, fast=False), clip.sample(t, 1, fast=True), rtol=1e-9, atol=1e-9)
    curve = museum.get("bouncing_ball")
    assert isinstance(curve, mc.Curve)
    np.testing.assert_allclose(curve(t, fast=False), curve(t, fast=True), rtol=0, atol=1e-9)
    assert curve(3.25, fast=False) == pytest.approx(curve(3.25))
    assert curve.piecewise(3.25, fast=False) == pytest.approx(curve.piecewise(3.25, fast=True))

"""Quaternion helpers against scipy's Rotation (an independent implementation)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from motioncurves.quaternion import continuous_signs, euler_to_quaternion, quaternion_multiply


@pytest.mark.parametrize("order", ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "ZXZ", "XY", "Y"])
def test_euler_angles_compose_in_the_listed_order(order: str) -> None:
    rng = np.random.default_rng(len(order) * 31 + ord(order[0]))
    a = rng.uniform(-200, 200, (200, len(order)))
    q = euler_to_quaternion(a, order)
    ref = Rotation.from_euler(order, a, degrees=True)  # upper case: intrinsic, R = R0 R1 R2
    np.testing.assert_allclose(Rotation.from_quat(q).as_matrix(), ref.as_matrix(), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-15)
    assert np.all(np.einsum("ij,ij->i", q[1:], q[:-1]) >= 0), "consecutive rotations in one hemisphere"
    np.testing.assert_allclose(euler_to_quaternion(np.radians(a), order, degrees=False), q, atol=1e-15)


def test_hamilton_product_and_signs() -> None:
    rng = np.random.default_rng(3)
    p, q = Rotation.random(50, random_state=rng), Rotation.random(50, random_state=rng)
    pq = quaternion_multiply(p.as_quat(), q.as_quat())
    np.testing.assert_allclose(Rotation.from_quat(pq).as_matrix(), (p * q).as_matrix(), atol=1e-12)
    flips = np.array([1, -1, -1, 1, -1])[:, None] * np.tile([0.0, 0.0, 0.0, 1.0], (5, 1))
    assert continuous_signs(flips)[:, 3].tolist() == [1, 1, 1, 1, 1]


def test_bad_orders_are_refused() -> None:
    with pytest.raises(ValueError, match="rotation order"):
        euler_to_quaternion(np.zeros((3, 3)), "XW")
    with pytest.raises(ValueError, match="rotation order"):
        euler_to_quaternion(np.zeros((3, 2)), "XYZ")


def test_slerp_and_rotation_angle_against_scipy() -> None:
    from scipy.spatial.transform import Slerp

    from motioncurves.quaternion import rotation_angle, slerp

    rng = np.random.default_rng(9)
    r = Rotation.random(2, random_state=rng)
    u = np.linspace(0, 1, 33)
    got = slerp(r[0].as_quat(), r[1].as_quat(), u)
    want = Slerp([0, 1], r)(u)
    assert np.all(rotation_angle(got, want.as_quat()) < 1e-12)
    ang = rotation_angle(r[0].as_quat()[None], r[1].as_quat()[None])[0]
    assert ang == pytest.approx((r[0].inv() * r[1]).magnitude(), rel=1e-12)
    tiny = Rotation.from_rotvec([1e-9, 0, 0]).as_quat()
    assert rotation_angle(np.array([[0, 0, 0, 1.0]]), -tiny[None])[0] == pytest.approx(1e-9, rel=1e-6)

r"""Rotation (quaternion) channels as Euler-angle channels: what USD and Maya animate.

A :class:`~motioncurves.quaternion.QuaternionCurve` becomes three scalar channels of angles in
degrees about X, Y and Z, composed in a rotation order as Maya's ``rotateOrder`` and USD's
``xformOp:rotateXYZ`` family name it (``"xyz"``: X acts first, then Y, then Z). The angles are one
continuous (unwrapped) sequence, without whole-turn jumps or gimbal flips between neighbouring
keys; the channels are cubic Hermite segments keyed at the rotation's keys plus, where the
angular error needs them, extra keys; the error is measured on the continuous curves.

* :func:`quaternion_to_euler`: the three channels and the measured error;
* :func:`euler_quaternions`: the rotations (quaternions) of Euler angles, the inverse map;
* :func:`euler_branch`: the continuous Euler angles of a rotation channel at given times;
* :func:`split_rotations`: a clip's rotation channels as ``NODE.rx/ry/rz`` (the ``to-euler`` verb).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .quaternion import QuaternionCurve, QuaternionKey, rotation_angle

if TYPE_CHECKING:
    from collections.abc import Mapping, Sequence  # noqa: F401 (Mapping: UnitRotation's inherited fields)

    from .clip import Clip
    from .curve import Curve
    from .extrapolation import Extrapolation  # noqa: F401 (as Mapping)

__all__ = ["ORDERS", "DEFAULT_MAX_ANGLE", "EulerChannels", "quaternion_to_euler", "euler_quaternions",
           "euler_branch", "split_rotations", "euler_channel_names", "UnitRotation", "unit_rotation",
           "euler_to_rotation"]

#: rotation orders, named as Maya's ``rotateOrder`` (the first axis acts first)
ORDERS = ("xyz", "yzx", "zxy", "xzy", "yxz", "zyx")

#: default largest rotation error of the conversion, in degrees
DEFAULT_MAX_ANGLE = 1e-4

#: rounds of splitting intervals whose error is over the tolerance
MAX_ROUNDS = 48

#: at most this many keys per key of the rotation (near gimbal lock the angles need many)
MAX_KEYS_PER_KEY = 256

#: pieces narrower than this share of the keyed span are not split further
MIN_WIDTH = 1e-10

MAX_STEP = 5.0  # degrees: the branch's samples are refined until neighbours differ by at most this

_FD = 1e-4  # one-sided finite-difference step, as a share of the shorter neighbouring interval


def _check_order(order: str) -> str:
    o = str(order).lower()
    if o not in ORDERS:
        raise ValueError(f"unknown rotation order {order!r}; expected one of {', '.join(ORDERS)}")
    return o


def euler_quaternions(angles: ArrayLike, order: str = "xyz") -> NDArray[np.float64]:
    r"""Unit quaternions ``(x, y, z, w)`` of Euler angles about X, Y and Z, in degrees.

    Parameters
    ----------
    angles : array_like
        Shape (m, 3): the angles about the X, Y and Z axes (columns in that order whatever the
        rotation order), in degrees.
    order : str, default "xyz"
        The rotation order, Maya's ``rotateOrder`` names (:data:`ORDERS`): the first axis acts
        first.

    Returns
    -------
    numpy.ndarray
        Shape (m, 4).

    Raises
    ------
    ValueError
        For an unknown order or angles not of shape (m, 3).

    Notes
    -----
    For ``order = "xyz"`` the rotation matrix (column vectors) is
    :math:`R = R_z(\gamma) R_y(\beta) R_x(\alpha)`: X acts first. These are extrinsic rotations,
    scipy's lower-case ``Rotation.from_euler("xyz", ...)``; Maya's ``rotateOrder`` and USD's
    ``xformOp:rotateXYZ`` compose the same way.

    References
    ----------
    .. [1] Autodesk Maya help, "transform node": ``rotateOrder`` (xyz, yzx, zxy, xzy, yxz, zyx).
    .. [2] OpenUSD, ``UsdGeomXformOp`` (``rotateXYZ``: rotate about X, then Y, then Z),
       https://openusd.org/release/api/class_usd_geom_xform_op.html

    Examples
    --------
    >>> from motioncurves.euler import euler_quaternions
    >>> euler_quaternions([[0, 0, 90]]).round(6)
    array([[0.      , 0.      , 0.707107, 0.707107]])
    """
    o = _check_order(order)
    a = np.asarray(angles, dtype=float)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"Euler angles have shape (m, 3) (about X, Y, Z), got {a.shape}")
    cols = ["xyz".index(c) for c in o]
    if not len(a):
        return np.zeros((0, 4))
    try:
        from scipy.spatial.transform import Rotation
    except ImportError:  # (Blender's Python: numpy only) R = R_o2 R_o1 R_o0, the composition order reversed
        from .quaternion import euler_to_quaternion

        return euler_to_quaternion(a[:, cols][:, ::-1], o[::-1].upper())
    return np.asarray(Rotation.from_euler(o, a[:, cols], degrees=True).as_quat(), float)


def _primary(q: np.ndarray, order: str) -> np.ndarray:
    """scipy's Euler angles (listed in ``order``), degrees; the middle one in [-90, 90]."""
    try:
        from scipy.spatial.transform import Rotation
    except ImportError:  # (Blender's Python: numpy only)
        return _primary_numpy(np.asarray(q, float), order)
    with warnings.catch_warnings():  # gimbal lock: scipy picks one solution and says so
        warnings.simplefilter("ignore", UserWarning)
        return np.asarray(Rotation.from_quat(q).as_euler(order, degrees=True), float)


def _primary_numpy(q: np.ndarray, order: str) -> np.ndarray:
    r""":func:`_primary` in numpy: the angles :math:`(\alpha, \beta, \gamma)` about the axes
    :math:`i, j, k` of ``order`` with :math:`M = R_k(\gamma) R_j(\beta) R_i(\alpha)` (the first axis
    acts first). With the sign :math:`s` of the permutation :math:`(i, j, k)`:
    :math:`\beta = \arcsin(-s M_{ki})`, :math:`\alpha = \operatorname{atan2}(s M_{kj}, M_{kk})`,
    :math:`\gamma = \operatorname{atan2}(s M_{ji}, M_{ii})`; at gimbal lock (:math:`\cos\beta < 10^{-7}`)
    :math:`\gamma = 0` and :math:`\alpha = \operatorname{atan2}(-s M_{jk}, M_{jj})`. Agrees with scipy's
    ``as_euler`` to 1e-12 degrees (checked in tests/test_convert_euler.py)."""
    x, y, z, w = q.T
    m = np.empty((len(q), 3, 3))
    m[:, 0, 0], m[:, 0, 1], m[:, 0, 2] = 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)
    m[:, 1, 0], m[:, 1, 1], m[:, 1, 2] = 2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)
    m[:, 2, 0], m[:, 2, 1], m[:, 2, 2] = 2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)
    m /= np.sum(q * q, axis=1)[:, None, None]  # (a quaternion a little off unit length: its rotation)
    i, j, k = ("xyz".index(c) for c in order)
    s = 1.0 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1.0
    beta = np.arcsin(np.clip(-s * m[:, k, i], -1.0, 1.0))
    lock = np.abs(np.cos(beta)) < 1e-7
    alpha = np.where(lock, np.arctan2(-s * m[:, j, k], m[:, j, j]), np.arctan2(s * m[:, k, j], m[:, k, k]))
    gamma = np.where(lock, 0.0, np.arctan2(s * m[:, j, i], m[:, i, i]))
    return np.degrees(np.stack([alpha, beta, gamma], axis=1))


def _other(e: np.ndarray) -> np.ndarray:
    """The other Euler solution of rows listed in a three-distinct-axes order."""
    alt = e.copy()
    alt[:, 0] += 180.0
    alt[:, 1] = 180.0 - e[:, 1]
    alt[:, 2] += 180.0
    return alt


def _nearest(e: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Of each row's two solutions and their whole-turn shifts, the one nearest ``ref``."""
    best = np.empty_like(e)
    cost = np.full(len(e), np.inf)
    for cand in (e, _other(e)):
        shifted = cand + 360.0 * np.round((ref - cand) / 360.0)
        c = np.abs(shifted - ref).sum(axis=1)
        better = c < cost
        best[better] = shifted[better]
        cost = np.minimum(cost, c)
    return best


def _continuous(e: np.ndarray, order: str) -> np.ndarray:
    """Rows of Euler angles made one continuous sequence: gimbal flips undone, then unwrapped."""
    from .fit import euler_flip_states

    if len(e) > 1:
        flip = euler_flip_states(e, order)
        e = np.where(flip[:, None], _other(e), e)
        e = np.unwrap(e, period=360.0, axis=0)
    return e


@dataclass(frozen=True, eq=False)
class _Branch:
    """The continuous Euler angles of a rotation channel: a dense grid over its keys, and the
    solution nearest that grid at any other time."""

    rotation: QuaternionCurve
    order: str
    grid: np.ndarray
    angles: np.ndarray  # (m, 3), listed in ``order``

    def at(self, t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        e = _primary(self.rotation(t).reshape(-1, 4), self.order)
        ref = np.stack([np.interp(t, self.grid, self.angles[:, k]) for k in range(3)], axis=1)
        return _nearest(e, ref)


def _branch(rotation: QuaternionCurve, order: str, per: int = 64) -> _Branch:
    kt = rotation.times
    if len(kt) > 1:
        u = np.linspace(0.0, 1.0, per + 1)[:-1]
        g = np.concatenate([(kt[:-1, None] + u[None, :] * np.diff(kt)[:, None]).ravel(), kt[-1:]])
    else:
        g = kt.copy()
    e = _primary(rotation(g).reshape(-1, 4), order)
    for _ in range(40):  # resolve fast swings (near gimbal lock) so that no neighbours are a flip apart
        if len(g) < 2:
            break
        d = _continuous(e, order)
        jump = np.abs(np.diff(d, axis=0)).max(axis=1)
        fast = np.flatnonzero((jump > MAX_STEP) & (np.diff(g) > 1e-12 * max(1.0, float(np.abs(g).max()))))
        if not len(fast):
            break
        u = np.linspace(0.0, 1.0, 9)[1:-1]
        new = (g[fast, None] + u[None, :] * (g[fast + 1] - g[fast])[:, None]).ravel()
        g = np.concatenate([g, new])
        e = np.concatenate([e, _primary(rotation(new).reshape(-1, 4), order)])
        o = np.argsort(g, kind="stable")
        g, e = g[o], e[o]
    return _Branch(rotation, order, g, _continuous(e, order))


def euler_branch(rotation: QuaternionCurve, times: ArrayLike, order: str = "xyz") -> NDArray[np.float64]:
    r"""The continuous Euler angles (degrees, about X, Y, Z) of a rotation channel at ``times``.

    Parameters
    ----------
    rotation : QuaternionCurve
        The rotation channel.
    times : array_like
        Times within (or beyond) its keys, shape (m,).
    order : str, default "xyz"
        The rotation order (:data:`ORDERS`).

    Returns
    -------
    numpy.ndarray
        Shape (m, 3): angles about X, Y and Z whose rotation (:func:`euler_quaternions`) is the
        channel's at each time.

    Notes
    -----
    A rotation has two Euler solutions for three distinct axes, :math:`(a, b, c)` and
    :math:`(a + 180°, 180° - b, c + 180°)`, each up to whole turns. The channel is sampled 64
    times per key interval; each sample takes the solution nearer its predecessor (an Euler
    filter: :func:`motioncurves.fit.euler_flip_states`), then whole turns are unwrapped
    (``numpy.unwrap``); where neighbouring samples still differ by more than 5 degrees (the fast
    swing of two angles near gimbal lock) 7 more are put between them, so that a swing is
    followed rather than taken for a flip; a time between samples takes the solution nearest the sequence there.

    References
    ----------
    .. [1] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.

    Examples
    --------
    >>> from motioncurves.euler import euler_branch
    >>> from motioncurves.quaternion import QuaternionCurve, euler_to_quaternion, quaternion_keys
    >>> q = euler_to_quaternion([[0.0], [170.0], [340.0]], "Z")  # a turn past 180 degrees about Z
    >>> r = QuaternionCurve(quaternion_keys(zip([0, 10, 20], map(tuple, q))))
    >>> euler_branch(r, [0, 10, 20])[:, 2].round(6).tolist()
    [0.0, 170.0, 340.0]
    """
    o = _check_order(order)
    b = _branch(rotation, o)
    e = b.at(np.asarray(times, dtype=float).ravel())
    return np.asarray(e[:, np.argsort(["xyz".index(c) for c in o])], float)


@dataclass(frozen=True, eq=False)
class EulerChannels:
    """A rotation channel as three Euler-angle channels, with the error measured on them.

    Parameters
    ----------
    x, y, z : Curve
        The angles about X, Y and Z in degrees (``unit="deg"``; ``rotation_order`` in the
        convention of :func:`motioncurves.quaternion.euler_to_quaternion` and the 3-D scene,
        where the last axis acts first: ``"ZYX"`` for ``order="xyz"``).
    order : str
        The rotation order (:data:`ORDERS`).
    max_error : float
        The largest rotation angle (radians) between the channel and the three curves' rotation,
        on the dense grid (:func:`motioncurves.measure.angle_deviation`).
    at : float
        Where.
    source_keys, extra_keys : int
        Keys at the rotation's keys, and keys added for the tolerance.
    tolerance : float
        The tolerance asked, in radians.
    notes : tuple of str
        Where the tolerance was not reached, and why.

    Notes
    -----
    Made by :func:`quaternion_to_euler`; :meth:`quaternions` gives the rotation of the three
    curves (:func:`euler_quaternions`), the one ``max_error`` is measured on.

    References
    ----------
    .. [1] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.
    .. [2] Autodesk Maya help, "transform node": ``rotateOrder``.

    Examples
    --------
    >>> from motioncurves.euler import quaternion_to_euler
    >>> from motioncurves.quaternion import QuaternionCurve, euler_to_quaternion, quaternion_keys
    >>> q = euler_to_quaternion([[0.0], [90.0]], "X")
    >>> e = quaternion_to_euler(QuaternionCurve(quaternion_keys(zip([0, 10], map(tuple, q)))))
    >>> [round(float(c(10.0)), 9) for c in e.curves]
    [90.0, 0.0, 0.0]
    """

    x: Curve
    y: Curve
    z: Curve
    order: str
    max_error: float
    at: float
    source_keys: int
    extra_keys: int
    tolerance: float
    notes: tuple[str, ...] = field(default=())

    @property
    def curves(self) -> tuple[Any, Any, Any]:
        return (self.x, self.y, self.z)

    def quaternions(self, times: ArrayLike) -> NDArray[np.float64]:
        """The rotation of the three curves at ``times``, shape ``(m, 4)``."""
        t = np.asarray(times, dtype=float).ravel()
        return euler_quaternions(np.stack([c(t) for c in self.curves], axis=1), self.order)


@dataclass(frozen=True, eq=False)
class UnitRotation(QuaternionCurve):
    r"""A rotation channel evaluated as the rotations its quaternions stand for (each normalised).

    Parameters
    ----------
    keys : sequence of QuaternionKey
        The keys.
    pre, post : Extrapolation or str, default "constant"
        As :class:`~motioncurves.quaternion.QuaternionCurve`'s.
    meta : mapping, optional
        Free metadata.

    Notes
    -----
    A file's quaternions are unit only to its float precision (glTF's float32: :math:`|q|` within
    about :math:`10^{-7}` of 1); :func:`~motioncurves.quaternion.rotation_angle` between such a
    quaternion and the unit one of the same rotation is that norm error, not an angle. Measured
    through this view (values :math:`q(t) / \lVert q(t) \rVert`; derivatives as the channel's),
    an error is the angle between rotations.

    References
    ----------
    .. [1] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.
    .. [2] Autodesk Maya help, "transform node": ``rotateOrder``.

    Examples
    --------
    >>> from motioncurves.euler import UnitRotation
    >>> from motioncurves.quaternion import quaternion_keys
    >>> r = UnitRotation(quaternion_keys([(0, (0, 0, 0, 1.0004))]))
    >>> float(abs(r(0.0)).sum())
    1.0
    """

    def _evaluate(self, t: np.ndarray, derivative: int) -> np.ndarray:
        out = super()._evaluate(t, derivative)
        if derivative == 0:
            with np.errstate(invalid="ignore"):
                out = out / np.linalg.norm(out, axis=0, keepdims=True)
        return out


def unit_rotation(rotation: QuaternionCurve) -> UnitRotation:
    """``rotation`` as :class:`UnitRotation` (the same keys and extrapolation).

    Parameters
    ----------
    rotation : QuaternionCurve
        The channel.

    Returns
    -------
    UnitRotation
        The channel, evaluated as normalised quaternions.

    Notes
    -----
    The reference every measurement of :mod:`motioncurves.euler` and
    :mod:`motioncurves.io.rotations` compares against.

    References
    ----------
    .. [1] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.
    .. [2] Autodesk Maya help, "transform node": ``rotateOrder``.

    Examples
    --------
    >>> from motioncurves.euler import unit_rotation
    >>> from motioncurves.quaternion import QuaternionCurve, quaternion_keys
    >>> type(unit_rotation(QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1))])))).__name__
    'UnitRotation'
    """
    if isinstance(rotation, UnitRotation):
        return rotation
    return UnitRotation(rotation.keys, rotation.pre, rotation.post, rotation.meta)


def _hermite(a: np.ndarray, b: np.ndarray, va: np.ndarray, vb: np.ndarray, sa: np.ndarray, sb: np.ndarray,
             t: np.ndarray) -> np.ndarray:
    """Cubic Hermite values; interval arrays (n,) or (n, 3), times (n, k)."""
    h = (b - a)[:, None]
    u = (t - a[:, None]) / h
    h00 = (1 + 2 * u) * (1 - u) ** 2
    h10 = u * (1 - u) ** 2
    h01 = u * u * (3 - 2 * u)
    h11 = u * u * (u - 1)
    return np.asarray(h00[..., None] * va[:, None] + (h10 * h)[..., None] * sa[:, None]
                      + h01[..., None] * vb[:, None] + (h11 * h)[..., None] * sb[:, None])


def _slopes(br: _Branch, t: np.ndarray, step: np.ndarray, side: float, value: np.ndarray) -> np.ndarray:
    """One-sided second-order finite differences of the branch at ``t`` (side +1 right, -1 left)."""
    d = side * step
    e1 = br.at(t + d)
    e2 = br.at(t + 2 * d)
    e1 = _nearest(e1, value)
    e2 = _nearest(e2, e1)
    return np.asarray(side * (-3 * value + 4 * e1 - e2) / (2 * step[:, None]))


def quaternion_to_euler(rotation: QuaternionCurve, order: str = "xyz", *,
                        max_angle: float = DEFAULT_MAX_ANGLE) -> EulerChannels:
    r"""A rotation channel as three Euler-angle channels (degrees) within an angular tolerance.

    Parameters
    ----------
    rotation : QuaternionCurve
        The rotation (``constant``, ``linear`` slerp or glTF ``cubic`` segments).
    order : str, default "xyz"
        The rotation order (:data:`ORDERS`; Maya's default ``xyz``, USD's ``rotateXYZ``).
    max_angle : float, default 1e-4
        The largest rotation error allowed, in degrees.

    Returns
    -------
    EulerChannels
        The three curves and the error measured on them.

    Raises
    ------
    ValueError
        For an unknown order or a tolerance that is not a positive number.

    Notes
    -----
    The angles are the continuous sequence of :func:`euler_branch`. Each key of the rotation is a
    key of each angle curve; a ``constant`` segment stays a held segment; a smooth segment (slerp
    or normalised cubic) becomes cubic Hermite pieces whose end values are the exact angles and
    whose slopes are the angles' one-sided derivatives (second-order differences, step
    :math:`10^{-4}` of the shorter neighbouring piece). Every piece is checked at 15 inner
    points: where the rotation of the three curves (:func:`euler_quaternions`) is more than half
    the tolerance from the channel's, the piece is split at its middle, until all are within or
    48 rounds have passed (near gimbal lock the angles turn fast, and need many keys there).
    ``max_error`` is then measured on the dense grid of the rotation and the curves
    (:func:`motioncurves.measure.angle_deviation`: every break, 8 points per interval, two periods
    of each extrapolation), against the rotations the quaternions stand for
    (:class:`UnitRotation`: a quaternion stored with :math:`|q| \ne 1` by rounding is that
    rotation). Extrapolation: ``constant`` holds, ``cycle`` and ``oscillate``
    repeat the angle curves as they repeat the rotation.

    References
    ----------
    .. [1] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.
    .. [2] Autodesk Maya help, "transform node": ``rotateOrder``.

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.euler import quaternion_to_euler
    >>> from motioncurves.quaternion import QuaternionCurve, euler_to_quaternion, quaternion_keys
    >>> q = euler_to_quaternion([[0, 0, 0], [40, 10, 200]], "ZYX")  # about Z 0 -> 40, X 0 -> 200
    >>> e = quaternion_to_euler(QuaternionCurve(quaternion_keys(zip([0, 24], map(tuple, q)))))
    >>> bool(np.degrees(e.max_error) <= 1e-4), e.source_keys
    (True, 2)
    """
    from .columns import INTERP_CODE, curves
    from .measure import angle_deviation, dense_times

    o = _check_order(order)
    if not (isinstance(max_angle, (int, float)) and math.isfinite(max_angle) and max_angle > 0):
        raise ValueError(f"max_angle must be a positive number of degrees, got {max_angle!r}")
    tol = math.radians(float(max_angle))
    unit = unit_rotation(rotation)
    br = _branch(rotation, o)
    kt = rotation.times
    kinds = np.array([k.interp for k in rotation.keys])
    n0 = len(kt)
    to_xyz = np.argsort(["xyz".index(c) for c in o])  # listed-in-order -> X, Y, Z columns
    t = kt.copy()
    held = kinds == "constant"  # per key: the segment it starts is held
    span = float(kt[-1] - kt[0]) if n0 > 1 else 1.0
    notes: list[str] = []
    if n0 > 1:
        for _ in range(MAX_ROUNDS):
            v = br.at(t)
            h = np.diff(t)
            step = _FD * np.minimum(np.concatenate([h[:1], h]), np.concatenate([h, h[-1:]]))
            s_out = _slopes(br, t, step, 1.0, v)
            s_in = _slopes(br, t, step, -1.0, v)
            smooth = ~held[:-1]
            if not smooth.any():
                break
            a, b = t[:-1][smooth], t[1:][smooth]
            u = np.linspace(0.0, 1.0, 17)[1:-1]
            tt = a[:, None] + u[None, :] * (b - a)[:, None]
            idx = np.flatnonzero(smooth)
            e = _hermite(a, b, v[idx], v[idx + 1], s_out[idx], s_in[idx + 1], tt)
            qe = euler_quaternions(e.reshape(-1, 3)[:, to_xyz], o)
            err = rotation_angle(unit(tt.ravel()).reshape(-1, 4), qe).reshape(tt.shape).max(axis=1)
            split = (err > 0.5 * tol) & ((b - a) > MIN_WIDTH * span)
            if not split.any():
                break
            if len(t) + int(split.sum()) > MAX_KEYS_PER_KEY * n0:
                notes.append(f"the tolerance was not reached everywhere within {MAX_KEYS_PER_KEY} keys per key of "
                             "the rotation (gimbal lock: the angles turn without bound there)")
                break
            mids = 0.5 * (a[split] + b[split])
            pos = np.searchsorted(t, mids)
            t = np.insert(t, pos, mids)
            held = np.insert(held, pos, False)
        else:
            notes.append(f"the tolerance was not reached everywhere after {MAX_ROUNDS} rounds of added keys "
                         "(gimbal lock: the angles turn without bound there)")
    v = br.at(t)
    h = np.diff(t)
    if len(t) > 1:
        step = _FD * np.minimum(np.concatenate([h[:1], h]), np.concatenate([h, h[-1:]]))
        s_out = _slopes(br, t, step, 1.0, v)
        s_in = _slopes(br, t, step, -1.0, v)
        s_in[0] = s_out[0]
        s_out[-1] = s_in[-1]
        s_out[held] = 0.0
        s_in[1:][held[:-1]] = 0.0
        h_in = np.concatenate([h[:1], h])[:, None] / 3.0
        h_out = np.concatenate([h, h[-1:]])[:, None] / 3.0
    else:
        s_in = s_out = np.zeros_like(v)
        h_in = h_out = np.ones((1, 1)) / 3.0
    interp = np.where(held, INTERP_CODE["constant"], INTERP_CODE["bezier"]).astype(np.int8)
    pre = "constant" if rotation.pre.mode == "constant" else rotation.pre.mode
    post = "constant" if rotation.post.mode == "constant" else rotation.post.mode
    chans = []
    for axis in range(3):
        k = int(to_xyz[axis])
        chans.append({"t": t, "v": v[:, k], "interp": interp, "tangent": "free",
                      "in": np.concatenate([-h_in, -h_in * s_in[:, k:k + 1]], axis=1),
                      "out": np.concatenate([h_out, h_out * s_out[:, k:k + 1]], axis=1),
                      "weighted": False, "pre": pre, "post": post, "unit": "deg", "rotation_order": o[::-1].upper()})
    xc, yc, zc = curves(chans, names=[f"rotate{c}" for c in "XYZ"])

    def composed(tt: np.ndarray) -> np.ndarray:
        tt = np.asarray(tt, dtype=float).ravel()
        return euler_quaternions(np.stack([xc(tt), yc(tt), zc(tt)], axis=1), o)

    grid = dense_times(rotation, xc, yc, zc)
    worst = angle_deviation(unit, composed, times=grid)
    if worst.value > tol and not notes:
        middle = float(br.at(np.array([worst.at]))[0, 1])
        off = abs(middle % 180.0 - 90.0)  # from gimbal lock (the middle angle at +-90 degrees)
        notes.append(f"the rotation error {math.degrees(worst.value):.3g} degrees at t={worst.at:g} is over the "
                     f"tolerance {max_angle:g}: the rotation passes {off:.3g} degrees from gimbal lock there, where "
                     "the other two angles swing by half a turn faster than keys can follow")
    return EulerChannels(xc, yc, zc, o, float(worst.value), float(worst.at), n0, len(t) - n0, tol, tuple(notes))


def euler_channel_names(name: str) -> tuple[str, str, str]:
    """The Euler channels of a rotation channel in a clip: ``NODE.rx``, ``NODE.ry``, ``NODE.rz``.

    Parameters
    ----------
    name : str
        The rotation channel's name.

    Returns
    -------
    (str, str, str)
        The names of its angles about X, Y and Z.

    Notes
    -----
    ``NODE`` is the name before its last ``.`` (``node2.rotation`` -> ``node2``), the convention the
    3-D scene and the editor read (:mod:`motioncurves.scene`).

    References
    ----------
    .. [1] motioncurves documentation, "Editor" (``docs/editor.md``): channel names the 3-D view reads.

    Examples
    --------
    >>> from motioncurves.euler import euler_channel_names
    >>> euler_channel_names("node2.rotation")
    ('node2.rx', 'node2.ry', 'node2.rz')
    """
    node = name.rpartition(".")[0] if "." in name else name
    return (f"{node}.rx", f"{node}.ry", f"{node}.rz")


def split_rotations(clip: Clip, names: Sequence[str] | None = None, *, order: str = "xyz",
                    max_angle: float = DEFAULT_MAX_ANGLE) -> tuple[Clip, dict[str, EulerChannels]]:
    r"""A clip whose rotation (quaternion) channels are replaced by Euler-angle channels.

    Parameters
    ----------
    clip : Clip
        The clip.
    names : sequence of str, optional
        The rotation channels to split (default every one).
    order : str, default "xyz"
        The rotation order (:data:`ORDERS`).
    max_angle : float, default 1e-4
        The largest rotation error, in degrees.

    Returns
    -------
    (Clip, dict of str to EulerChannels)
        The clip, each rotation channel ``N`` in its place replaced by
        :func:`euler_channel_names` ``(N)``, and each split with its measured error.

    Raises
    ------
    ValueError
        For a name that is not a rotation channel, or an Euler channel name the clip already has.

    Notes
    -----
    :func:`quaternion_to_euler` per channel; ``EulerChannels.max_error`` is measured on the curves
    in the clip returned.

    References
    ----------
    .. [1] Shoemake, K., "Euler angle conversion", in *Graphics Gems IV*, Academic Press, 1994.
    .. [2] Autodesk Maya help, "transform node": ``rotateOrder``.

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.euler import split_rotations
    >>> from motioncurves.quaternion import QuaternionCurve, euler_to_quaternion, quaternion_keys
    >>> q = euler_to_quaternion([[0.0], [90.0]], "Z")
    >>> clip = mc.Clip({"box.rotation": QuaternionCurve(quaternion_keys(zip([0, 24], map(tuple, q))))})
    >>> out, splits = split_rotations(clip)
    >>> out.names, round(float(out["box.rz"](24.0)), 9)
    (('box.rx', 'box.ry', 'box.rz'), 90.0)
    """
    chosen = [n for n, ch in clip.channels.items() if isinstance(ch, QuaternionCurve)] if names is None \
        else list(names)
    for n in chosen:
        if not isinstance(clip.channels.get(n), QuaternionCurve):
            raise ValueError(f"{n!r} is not a rotation (quaternion) channel")
    channels: dict[str, Any] = {}
    splits: dict[str, EulerChannels] = {}
    for n, ch in clip.channels.items():
        if n not in chosen:
            channels[n] = ch
            continue
        e = quaternion_to_euler(ch, order, max_angle=max_angle)
        for en, c in zip(euler_channel_names(n), e.curves, strict=True):
            if en in clip.channels or en in channels:
                raise ValueError(f"cannot split {n!r}: the clip already has a channel {en!r}")
            channels[en] = c
        splits[n] = e
    return clip.replace(channels=channels), splits


def euler_to_rotation(curves: Sequence[Curve | None], order: str = "XYZ", *, degrees: bool = True,
                      max_angle: float = 1e-3) -> tuple[QuaternionCurve, float, float]:
    r"""A rotation channel (glTF's CUBICSPLINE) that follows three Euler-angle curves within an angle.

    Parameters
    ----------
    curves : sequence of three Curve or None
        The angles about ``order[0]``, ``order[1]``, ``order[2]`` (None: 0 there).
    order : str, default "XYZ"
        The order in :func:`motioncurves.quaternion.euler_to_quaternion`'s convention (the 3-D
        scene's and BVH's: ``R = R_order[0] R_order[1] R_order[2]``, the last axis acts first).
    degrees : bool, default True
        The angles are in degrees (else radians).
    max_angle : float, default 1e-3
        The largest rotation error allowed, in degrees.

    Returns
    -------
    (QuaternionCurve, float, float)
        The rotation (``cubic`` keys: glTF's CUBICSPLINE, or ``linear`` with held pieces), the largest
        rotation angle (radians) between
        it and the Euler curves' rotation measured on the dense grid of the curves and its keys,
        and where.

    Raises
    ------
    ValueError
        For no curve, or an order that is not three axes.

    Notes
    -----
    Keys at every key of the three curves, their tangents the rotation's one-sided derivatives
    (second-order differences); a piece whose normalised cubic is more than half the tolerance from
    the curves' rotation at 15 inner points is split at its middle (up to 48 rounds). Held
    (``constant``) segments of all three curves stay held. The measure is
    :func:`motioncurves.measure.angle_deviation` on :func:`motioncurves.measure.dense_times` of
    the three curves and the keys.

    References
    ----------
    .. [1] Shoemake, K., "Animating rotation with quaternion curves", *SIGGRAPH '85*, 1985.
    .. [2] The Khronos Group, *glTF 2.0 Specification*, "Animations",
       https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.euler import euler_to_rotation
    >>> z = mc.Curve([mc.Key(0, 0.0), mc.Key(24, 270.0)])
    >>> rot, err, at = euler_to_rotation([None, None, z], "XYZ")
    >>> bool(err <= 1e-3 * 3.141592653589793 / 180), len(rot.keys) > 2
    (True, True)
    """
    from .measure import angle_deviation, dense_times
    from .quaternion import _hermite_normalised, continuous_signs, euler_to_quaternion

    order = str(order).upper()
    given = [c for c in curves if c is not None]
    if not given:
        raise ValueError("no Euler angle curve")
    if len(order) != 3 or set(order) - set("XYZ"):
        raise ValueError(f"rotation order {order!r} is not three axes X, Y, Z")
    tol = math.radians(float(max_angle))

    def quat(t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float).ravel()
        a = np.stack([np.zeros_like(t) if c is None else np.asarray(c(t), float).ravel() for c in curves], axis=1)
        return euler_to_quaternion(a, order, degrees=degrees)

    t = np.unique(np.concatenate([np.asarray(c.piecewise.breaks, float) for c in given]))
    held_at = list(given)

    def held(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Pieces on which every curve holds (its value at the start throughout)."""
        mid = 0.5 * (a + b)
        ok = np.ones(len(a), bool)
        for c in held_at:
            ok &= np.asarray(c(a), float) == np.asarray(c(np.nextafter(b, a)), float)
            ok &= np.asarray(c(a), float) == np.asarray(c(mid), float)
        return ok

    def tangents(t: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """One-sided second-order differences of the (sign-continuous) rotation, per time unit."""
        h = np.diff(t)
        step = _FD * np.minimum(np.concatenate([h[:1], h]), np.concatenate([h, h[-1:]]))[:, None]
        out = []
        for side in (1.0, -1.0):
            q1, q2 = quat(t + side * step[:, 0]), quat(t + 2 * side * step[:, 0])
            q1 = np.where((np.sum(q1 * q, axis=1) < 0)[:, None], -q1, q1)
            q2 = np.where((np.sum(q2 * q, axis=1) < 0)[:, None], -q2, q2)
            out.append(side * (-3 * q + 4 * q1 - q2) / (2 * step))
        return out[1], out[0]  # in (left), out (right)

    u = np.linspace(0.0, 1.0, 17)[1:-1]
    span = float(t[-1] - t[0]) if len(t) > 1 else 1.0
    for _ in range(MAX_ROUNDS if len(t) > 1 else 0):
        a, b = t[:-1], t[1:]
        q = continuous_signs(quat(t))
        m_in, m_out = tangents(t, q)
        h = b - a
        rep = np.repeat(np.arange(len(a)), len(u))
        tt = a[:, None] + u[None, :] * h[:, None]
        approx = _hermite_normalised(q[:-1][rep], q[1:][rep], m_out[:-1][rep] * h[rep, None],
                                     m_in[1:][rep] * h[rep, None], np.tile(u, len(a)), 0, h[rep])
        err = rotation_angle(approx, quat(tt.ravel())).reshape(tt.shape).max(axis=1)
        err = np.where(held(a, b), 0.0, err)
        split = (err > 0.5 * tol) & ((b - a) > MIN_WIDTH * span)
        if not split.any():
            break
        t = np.sort(np.concatenate([t, 0.5 * (a[split] + b[split])]))
    q = continuous_signs(quat(t))
    m_in, m_out = tangents(t, q) if len(t) > 1 else (np.zeros_like(q), np.zeros_like(q))
    hold = held(t[:-1], t[1:]) if len(t) > 1 else np.zeros(0, bool)
    kind = "cubic" if not hold.any() else "linear"  # glTF: one interpolation per sampler
    def four(v: np.ndarray) -> tuple[float, float, float, float]:
        return (float(v[0]), float(v[1]), float(v[2]), float(v[3]))

    keys = tuple(QuaternionKey(float(x), four(q[i]), "constant" if i < len(hold) and hold[i] else kind,
                               four(m_in[i]) if kind == "cubic" else None,
                               four(m_out[i]) if kind == "cubic" else None) for i, x in enumerate(t))
    rot = QuaternionCurve(keys)
    grid = dense_times(rot, *given)  # every key of the rotation and of the curves, 8 points between
    worst = angle_deviation(rot, quat, times=grid)
    return rot, float(worst.value), float(worst.at)

"""Description of the dual-UR5 robot of [1] (Sec. III-A, Fig. 1): ``config/robot/dual_ur5.yaml``.

The robot is described once, in ``config/robot/dual_ur5.yaml`` (UR5 numbers,
limits, mounts and the simplified collision model); ``urdf/dual_ur5.urdf`` is
generated from it (:mod:`hdrrt_ros.robot.urdf`) and :class:`~hdrrt_ros.robot.model.DualArmRobot`
loads both. This module holds the file's parser, its shapes and the rotation
helpers they use (coal shapes, no pinocchio).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from pathlib import Path
from typing import Any, Sequence

import coal
import numpy as np

from ..core.errors import HdrrtError
from ..core.space import SIDES
from ..io.files import load_yaml_mapping
from ..io.resources import find_share_file

__all__ = [
    'ARM_JOINTS', 'ARM_LINKS', 'SIDES', 'NAMED_FRAMES', 'SHAPES', 'MAX_URDF_BYTES',
    'RobotDescriptionError', 'ShapeSpec', 'RobotDescription', 'parse_shape',
    'mount_rotation', 'rpy_to_matrix', 'matrix_to_rpy', 'rotation_z_to',
]

#: UR5 joints of one arm, base to tool; prefixed ``left_``/``right_`` in the URDF.
ARM_JOINTS = ('shoulder_pan_joint', 'shoulder_lift_joint', 'elbow_joint',
              'wrist_1_joint', 'wrist_2_joint', 'wrist_3_joint')
#: UR5 links of one arm, base to tool flange (link frames of ur_description).
ARM_LINKS = ('base_link', 'shoulder_link', 'upper_arm_link', 'forearm_link',
             'wrist_1_link', 'wrist_2_link', 'wrist_3_link', 'tool0')
#: Anthropomorphic names of arm frames → URDF link (without the side prefix).
#: ``shoulder`` is where the shoulder-pan and shoulder-lift axes meet,
#: ``elbow`` is on the elbow axis (forearm link origin), ``wrist`` on the
#: wrist_1 axis, ``tool0`` the tool flange.
NAMED_FRAMES = {'base': 'base_link', 'shoulder': 'shoulder_link', 'elbow': 'forearm_link',
                'wrist': 'wrist_1_link', 'tool0': 'tool0'}
SHAPES = ('sphere', 'capsule', 'box', 'cylinder', 'halfspace')
MAX_URDF_BYTES = 16 * 1024 * 1024
"""Largest URDF accepted by :class:`DualArmRobot` (16 MiB; ours has 30 kB)."""


class RobotDescriptionError(HdrrtError, ValueError):
    """A robot or scene description file is unreadable, malformed or inconsistent."""


# -- small rotation helpers ---------------------------------------------------
def rpy_to_matrix(rpy: Sequence[float]) -> np.ndarray:
    """Return the rotation R = Rz(yaw) Ry(pitch) Rx(roll) of URDF's ``rpy`` attribute."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), \
        math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def matrix_to_rpy(rot: np.ndarray) -> np.ndarray:
    """Return URDF ``rpy`` angles of a rotation matrix (inverse of :func:`rpy_to_matrix`)."""
    rot = np.asarray(rot, dtype=float)
    pitch = math.atan2(-rot[2, 0], math.hypot(rot[0, 0], rot[1, 0]))
    if math.cos(pitch) > 1e-9:
        roll = math.atan2(rot[2, 1], rot[2, 2])
        yaw = math.atan2(rot[1, 0], rot[0, 0])
    else:   # gimbal lock: put everything into yaw
        roll = 0.0
        yaw = math.atan2(-rot[0, 1], rot[1, 1])
    return np.array([roll, pitch, yaw])


def _rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_z_to(u: np.ndarray) -> np.ndarray:
    """Return a rotation whose z axis is the unit vector u (capsule and cylinder axes)."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(z @ u)
    if c > 1.0 - 1e-12:
        return np.eye(3)
    if c < -1.0 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    axis = np.cross(z, u)
    s = float(np.linalg.norm(axis))
    k = axis / s
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    # Rodrigues: R = I + sin θ K + (1 − cos θ) K²
    return np.eye(3) + s * kx + (1.0 - c) * (kx @ kx)


def mount_rotation(pan_axis: Sequence[float], pan_roll: float, side: str) -> np.ndarray:
    """Return the orientation of a UR5 base in the torso frame (x forward, y left, z up).

    The base z axis (the shoulder-pan axis) is ``pan_axis`` normalised for
    the left arm and its mirror image (y → −y) for the right one. With
    ``pan_roll`` = 0 the base y axis (the shoulder-lift axis at
    shoulder_pan = 0) is horizontal and points outward (and forward for the
    axes): y = ±unit(z × z_torso), + for the left arm. ``pan_roll``
    then rotates the base about its z axis (mirrored for the right arm). The
    right base is therefore the mirror image of the left one composed with a
    half turn about its pan axis: a UR5 cannot be mirrored, and the half turn
    keeps the shoulder offset pointing outward on both sides.
    """
    if side not in SIDES:
        raise RobotDescriptionError(f'side {side!r}: expected one of {SIDES}')
    axis = np.asarray(pan_axis, dtype=float).reshape(3)
    norm = float(np.linalg.norm(axis))
    up = np.array([0.0, 0.0, 1.0])
    if not np.isfinite(norm) or norm == 0.0 or np.linalg.norm(np.cross(axis / norm, up)) < 1e-6:
        raise RobotDescriptionError(
            f'pan_axis {axis.tolist()}: expected a finite vector not parallel to z_torso')
    sign = 1.0 if side == 'left' else -1.0
    mirror = np.diag([1.0, sign, 1.0])
    z = mirror @ (axis / norm)
    y = np.cross(z, up) * sign
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return np.column_stack([x, y, z]) @ _rot_z(sign * float(pan_roll))


# -- shapes ----------------------------------------------------------------------
@dataclass(frozen=True)
class ShapeSpec:
    """One primitive of a collision model, placed in a frame.

    Attributes
    ----------
    name : str
        Unique name (geometry object name in pinocchio).
    kind : str
        ``sphere`` (size = (radius,)), ``capsule`` (radius, segment length),
        ``box`` (lx, ly, lz), ``cylinder`` (radius, length) or ``halfspace``
        (nx, ny, nz, d: the solid side n·x ≤ d, in the frame).
    frame : str
        URDF link/frame the shape is attached to.
    placement : ndarray of shape (4, 4)
        Shape frame in ``frame`` (capsule/cylinder axis = its z axis).
    size : tuple of float
    """

    name: str
    kind: str
    frame: str
    placement: np.ndarray
    size: tuple

    def geometry(self) -> coal.CollisionGeometry:
        """Build the coal shape."""
        s = self.size
        if self.kind == 'sphere':
            return coal.Sphere(s[0])
        if self.kind == 'capsule':
            return coal.Capsule(s[0], s[1])
        if self.kind == 'box':
            return coal.Box(s[0], s[1], s[2])
        if self.kind == 'cylinder':
            return coal.Cylinder(s[0], s[1])
        return coal.Halfspace(np.array(s[:3]), s[3])

    def segment(self) -> tuple[np.ndarray, np.ndarray, float]:
        """Return the shape as a swept sphere (a, b, r) in its frame, for capsules and spheres.

        Other shapes are bounded by their circumscribed sphere (a = b = centre).
        """
        t = self.placement[:3, 3]
        if self.kind == 'capsule':
            half = 0.5 * self.size[1] * self.placement[:3, 2]
            return t - half, t + half, self.size[0]
        if self.kind == 'sphere':
            return t, t, self.size[0]
        return t, t, self.bounding_radius()

    def bounding_radius(self) -> float:
        """Radius of a sphere about the shape's origin that contains it (inf: halfspace)."""
        s = self.size
        if self.kind == 'sphere':
            return s[0]
        if self.kind == 'capsule':
            return s[0] + 0.5 * s[1]
        if self.kind == 'box':
            return 0.5 * math.sqrt(s[0] ** 2 + s[1] ** 2 + s[2] ** 2)
        if self.kind == 'cylinder':
            return math.hypot(s[0], 0.5 * s[1])
        return math.inf

    def with_frame(self, name: str, frame: str) -> 'ShapeSpec':
        """Return a copy attached to another frame under another name."""
        return ShapeSpec(name, self.kind, frame, self.placement, self.size)


def _error(where: str, key: str, msg: str) -> RobotDescriptionError:
    return RobotDescriptionError(f'{where}: {key}: {msg}')


def _vector(where: str, key: str, raw: Any, size: int) -> np.ndarray:
    try:
        v = np.asarray(raw, dtype=float)
    except (TypeError, ValueError) as err:
        raise _error(where, key, f'expected a list of {size} numbers, got {raw!r}') from err
    if v.shape != (size,):
        raise _error(where, key, f'expected a list of {size} numbers, got {raw!r}')
    if not np.all(np.isfinite(v)):
        raise _error(where, key, f'non-finite value in {raw!r}')
    return v


def _number(where: str, key: str, raw: Any, positive: bool = False) -> float:
    if isinstance(raw, bool) or not isinstance(raw, (int, float)) or not math.isfinite(raw):
        raise _error(where, key, f'expected a finite number, got {raw!r}')
    if positive and raw <= 0:
        raise _error(where, key, f'expected a positive number, got {raw!r}')
    return float(raw)


def _homogeneous(rot: np.ndarray, xyz: np.ndarray) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = rot
    t[:3, 3] = xyz
    return t


_SHAPE_KEYS = {
    'sphere': {'radius', 'xyz'},
    'capsule': {'radius', 'a', 'b'},
    'box': {'size', 'xyz', 'rpy'},
    'cylinder': {'radius', 'length', 'xyz', 'rpy'},
    'halfspace': {'normal', 'offset'},
}


def parse_shape(where: str, key: str, node: Any, frame: str | None = None,
                allowed: Sequence[str] = SHAPES, extra_keys: Sequence[str] = ()) -> ShapeSpec:
    """Parse one shape mapping of a robot or scene YAML file.

    Forms (lengths in m, angles in rad, all in the shape's frame):
    ``{name, shape: sphere, radius, xyz}``, ``{name, shape: capsule, radius,
    a, b}`` (segment end points), ``{name, shape: box, size: [lx, ly, lz],
    xyz, rpy}``, ``{name, shape: cylinder, radius, length, xyz, rpy}`` (axis
    along its z) and ``{name, shape: halfspace, normal, offset}`` (the solid
    side n·x ≤ offset). ``xyz``/``rpy`` default to zero.

    Parameters
    ----------
    where : str
        File name quoted in errors.
    key : str
        Key path of ``node`` in the file (e.g. ``obstacles[0]``), quoted in errors.
    node : dict
        The shape mapping.
    frame : str, optional
        Frame of the shape; read from ``node['frame']`` when not given.
    allowed : sequence of str
        Shape kinds accepted here.
    extra_keys : sequence of str
        Further keys the caller reads from ``node`` (not rejected as unknown).

    Raises
    ------
    RobotDescriptionError
        Naming ``where`` and the key for a missing, unknown or wrong field.
    """
    if not isinstance(node, dict):
        raise _error(where, key, f'expected a mapping with name and shape, got {node!r}')
    name = node.get('name')
    if not isinstance(name, str) or not name:
        raise _error(where, f'{key}.name', f'expected a non-empty string, got {name!r}')
    kind = node.get('shape')
    if kind not in allowed:
        raise _error(where, f'{key}.shape', f'expected one of {list(allowed)}, got {kind!r}')
    base = {'name', 'shape'} | set(extra_keys) | ({'frame'} if frame is None else set())
    unknown = sorted(set(node) - base - _SHAPE_KEYS[kind])
    if unknown:
        raise _error(where, key, f'unknown key(s) {unknown} for a {kind}; expected '
                                 f'{sorted(_SHAPE_KEYS[kind])}')
    if frame is None:
        frame = node.get('frame')
        if not isinstance(frame, str) or not frame:
            raise _error(where, f'{key}.frame', f'expected a frame name, got {frame!r}')

    def need(k: str) -> Any:
        if k not in node:
            raise _error(where, f'{key}.{k}', f'missing (required for a {kind})')
        return node[k]

    xyz = _vector(where, f'{key}.xyz', node.get('xyz', [0.0, 0.0, 0.0]), 3)
    rpy = _vector(where, f'{key}.rpy', node.get('rpy', [0.0, 0.0, 0.0]), 3)
    if kind == 'sphere':
        size: tuple = (_number(where, f'{key}.radius', need('radius'), positive=True),)
        placement = _homogeneous(np.eye(3), xyz)
    elif kind == 'capsule':
        r = _number(where, f'{key}.radius', need('radius'), positive=True)
        a = _vector(where, f'{key}.a', need('a'), 3)
        b = _vector(where, f'{key}.b', need('b'), 3)
        length = float(np.linalg.norm(b - a))
        rot = rotation_z_to((b - a) / length) if length > 0 else np.eye(3)
        size = (r, length)
        placement = _homogeneous(rot, 0.5 * (a + b))
    elif kind == 'box':
        dims = _vector(where, f'{key}.size', need('size'), 3)
        if np.any(dims <= 0):
            raise _error(where, f'{key}.size', f'expected three positive lengths, got {dims}')
        size = tuple(float(d) for d in dims)
        placement = _homogeneous(rpy_to_matrix(rpy), xyz)
    elif kind == 'cylinder':
        size = (_number(where, f'{key}.radius', need('radius'), positive=True),
                _number(where, f'{key}.length', need('length'), positive=True))
        placement = _homogeneous(rpy_to_matrix(rpy), xyz)
    else:
        n = _vector(where, f'{key}.normal', need('normal'), 3)
        norm = float(np.linalg.norm(n))
        if norm == 0.0:
            raise _error(where, f'{key}.normal', 'expected a non-zero vector')
        d = _number(where, f'{key}.offset', need('offset'))
        size = tuple(float(v) for v in n / norm) + (d / norm,)
        placement = np.eye(4)
    return ShapeSpec(name, kind, frame, placement, size)


# -- the description file -----------------------------------------------------
@dataclass(frozen=True)
class RobotDescription:
    """Contents of ``config/robot/dual_ur5.yaml``, validated.

    Attributes
    ----------
    name : str
    path : Path
        Source file; ``sha256`` is its hash.
    ur5 : dict of str to float
        UR5 lengths [m] (shoulder_height, shoulder_offset, upper_arm_length,
        elbow_offset, forearm_length, wrist_1_length, wrist_2_length,
        wrist_3_length).
    position_limit : float
        |q_j| ≤ position_limit [rad] for every joint.
    velocity_limit, acceleration_limit, effort_limit : ndarray of shape (6,)
        Per UR5 joint [rad/s], [rad/s²], [N m].
    inertial : dict
        Per link: mass [kg], com (3,) [m], principal inertia (3,) [kg m²].
    mount : dict
        lateral, height, forward [m], pan_axis (3,), pan_roll [rad].
    arm_shapes : tuple of ShapeSpec
        Collision shapes of one arm, frames without the side prefix.
    torso_shapes : tuple of ShapeSpec
        Collision shapes in the ``torso`` frame.
    exclude : tuple of (str, str)
        Pairs never checked: two arm shapes of one arm, or an arm shape and a
        torso shape (names without the side prefix), applied to both arms.
    """

    name: str
    path: Path
    sha256: str
    ur5: dict
    position_limit: float
    velocity_limit: np.ndarray
    acceleration_limit: np.ndarray
    effort_limit: np.ndarray
    inertial: dict
    mount: dict
    arm_shapes: tuple
    torso_shapes: tuple
    exclude: tuple

    UR5_KEYS = ('shoulder_height', 'shoulder_offset', 'upper_arm_length', 'elbow_offset',
                'forearm_length', 'wrist_1_length', 'wrist_2_length', 'wrist_3_length')

    @classmethod
    def from_yaml(cls, path: str | Path | None = None) -> 'RobotDescription':
        """Load and validate a robot description (the shipped one by default).

        Raises
        ------
        RobotDescriptionError
            Naming the file and key of a missing or wrong field.
        """
        path = Path(path) if path is not None else find_share_file(
            'config/robot/dual_ur5.yaml', RobotDescriptionError)
        data, digest = load_yaml_mapping(path, error=RobotDescriptionError)
        w = str(path)

        def section(key: str) -> dict:
            node = data.get(key)
            if not isinstance(node, dict):
                raise _error(w, key, f'expected a mapping, got {node!r}')
            return node

        if data.get('format_version') != 1:
            raise _error(w, 'format_version', f'expected 1, got {data.get("format_version")!r}')
        ur5_node = section('ur5')
        ur5 = {k: _number(w, f'ur5.{k}', ur5_node.get(k), positive=True) for k in cls.UR5_KEYS}
        limits = {}
        for k in ('velocity_limit', 'acceleration_limit', 'effort_limit'):
            v = _vector(w, f'ur5.{k}', ur5_node.get(k), 6)
            if np.any(v <= 0):
                raise _error(w, f'ur5.{k}', f'expected six positive values, got {v.tolist()}')
            limits[k] = v
        inertial = {}
        for link, node in (ur5_node.get('inertial') or {}).items():
            key = f'ur5.inertial.{link}'
            if link not in ARM_LINKS or not isinstance(node, dict):
                raise _error(w, key, f'expected a mapping for one of {list(ARM_LINKS)}')
            inertial[link] = {
                'mass': _number(w, f'{key}.mass', node.get('mass'), positive=True),
                'com': _vector(w, f'{key}.com', node.get('com'), 3),
                'inertia': _vector(w, f'{key}.inertia', node.get('inertia'), 3)}
        m = section('mount')
        mount = {k: _number(w, f'mount.{k}', m.get(k))
                 for k in ('lateral', 'height', 'forward', 'pan_roll')}
        mount['pan_axis'] = _vector(w, 'mount.pan_axis', m.get('pan_axis'), 3)
        try:
            mount_rotation(mount['pan_axis'], mount['pan_roll'], 'left')
        except RobotDescriptionError as err:
            raise _error(w, 'mount.pan_axis', str(err)) from err
        col = section('collision')
        arm_nodes = col.get('arm')
        if not isinstance(arm_nodes, list) or not arm_nodes:
            raise _error(w, 'collision.arm', 'expected a non-empty list of shapes')
        arm_shapes = tuple(parse_shape(w, f'collision.arm[{i}]', n,
                                       allowed=('sphere', 'capsule', 'box', 'cylinder'))
                           for i, n in enumerate(arm_nodes))
        for i, s in enumerate(arm_shapes):
            if s.frame not in ARM_LINKS:
                raise _error(w, f'collision.arm[{i}].frame',
                             f'{s.frame!r} is not a UR5 link; expected one of {list(ARM_LINKS)}')
        torso_nodes = col.get('torso') or []
        if not isinstance(torso_nodes, list):
            raise _error(w, 'collision.torso', 'expected a list of shapes')
        torso_shapes = tuple(parse_shape(w, f'collision.torso[{i}]', n, frame='torso',
                                         allowed=('sphere', 'capsule', 'box', 'cylinder'))
                             for i, n in enumerate(torso_nodes))
        names = [s.name for s in arm_shapes + torso_shapes]
        if len(set(names)) != len(names):
            raise _error(w, 'collision', f'shape names are not unique: {names}')
        exclude = []
        arm_names = {s.name for s in arm_shapes}
        known = arm_names | {s.name for s in torso_shapes}
        for i, pair in enumerate(col.get('exclude') or []):
            if not (isinstance(pair, list) and len(pair) == 2 and set(pair) <= known
                    and set(pair) & arm_names):
                raise _error(w, f'collision.exclude[{i}]',
                             f'expected [arm shape, arm or torso shape] of {sorted(known)}, '
                             f'got {pair!r}')
            exclude.append(tuple(pair))
        return cls(name=str(data.get('name', 'dual_ur5')), path=path, sha256=digest, ur5=ur5,
                   position_limit=_number(w, 'ur5.position_limit', ur5_node.get('position_limit'),
                                          positive=True),
                   velocity_limit=limits['velocity_limit'],
                   acceleration_limit=limits['acceleration_limit'],
                   effort_limit=limits['effort_limit'], inertial=inertial, mount=mount,
                   arm_shapes=arm_shapes, torso_shapes=torso_shapes, exclude=tuple(exclude))

    def mount_placement(self, side: str) -> np.ndarray:
        """Return the pose (4, 4) of ``{side}_base_link`` in the torso frame."""
        sign = 1.0 if side == 'left' else -1.0
        m = self.mount
        return _homogeneous(mount_rotation(m['pan_axis'], m['pan_roll'], side),
                            np.array([m['forward'], sign * m['lateral'], m['height']]))

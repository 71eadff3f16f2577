"""The dual-UR5 anthropomorphic robot of [1] (Sec. III-A, Fig. 1) in pinocchio.

Two UR5 arms on a torso, mounted like human shoulders. The robot is described
once, in ``config/robot/dual_ur5.yaml`` (UR5 numbers, limits, mounts and the
simplified collision model); ``urdf/dual_ur5.urdf`` is generated from it by
:mod:`hdrrt_ros.robot.urdf`. :class:`DualArmRobot` loads both: the URDF
into a pinocchio ``Model`` (kinematics), the YAML's capsules, boxes and
spheres into a pinocchio ``GeometryModel`` of coal shapes (collisions and
distances). Model and data are kept apart, as in pinocchio: the robot holds
the fixed descriptions, :meth:`DualArmRobot.create_data` makes work buffers.

Joint vectors of this module have 12 entries in a fixed order: the left arm's
six joints (shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3),
then the right arm's.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence
from xml.etree import ElementTree

import numpy as np
import pinocchio as pin

from ..core.errors import InvalidProblemError
from ..core.space import ConfigurationSpace
from ..io.files import read_bounded
from ..io.resources import find_share_file
from .description import (ARM_JOINTS, ARM_LINKS, MAX_URDF_BYTES, NAMED_FRAMES, RobotDescription,
                          RobotDescriptionError, ShapeSpec, SIDES)

__all__ = ['DualArmRobot']


# -- the robot ------------------------------------------------------------------------
def _check_urdf_xml(path: Path) -> None:
    """Refuse a URDF that is too large, not well-formed XML or not a ``<robot>``.

    Checked before pinocchio (urdfdom) sees it, so the error names the line
    and column and urdfdom prints nothing.
    """
    raw = read_bounded(path, max_bytes=MAX_URDF_BYTES, error=RobotDescriptionError,
                       what='URDF file')
    try:
        root = ElementTree.fromstring(raw)
    except ElementTree.ParseError as err:
        line, column = err.position
        raise RobotDescriptionError(f'{path}: not well-formed XML at line {line}, column '
                                    f'{column + 1}; expected a URDF') from err
    if root.tag != 'robot':
        raise RobotDescriptionError(f'{path}: root element <{root.tag}>; expected a URDF '
                                    f'<robot>')


class DualArmRobot:
    """Kinematic and collision model of the dual-UR5 robot (pinocchio + coal).

    Parameters
    ----------
    urdf_path : str or Path, optional
        URDF file; the shipped ``urdf/dual_ur5.urdf`` by default.
    description_path : str or Path, optional
        Robot description YAML; the shipped ``config/robot/dual_ur5.yaml`` by
        default. The URDF must have been generated from it: the mounts are
        compared and a mismatch raises.

    Attributes
    ----------
    model : pinocchio.Model
        Kinematic tree rooted at ``torso`` (12 revolute joints).
    geometry_model : pinocchio.GeometryModel
        Collision shapes of the robot (arms, hands, torso, head), without
        collision pairs (see :meth:`self_collision_pairs`).
    joint_names : tuple of str
        The 12 joints in the order of every joint vector of this module.
    lower, upper, velocity_limit, acceleration_limit, effort_limit : ndarray (12,)
        Limits [rad], [rad/s], [rad/s²], [N m] in that order.
    arm_geometries : dict of str to tuple of str
        Geometry names of each arm (``left``/``right``), base to hand.
    torso_geometries : tuple of str
        Geometry names of the torso and head.
    """

    n_joints = 12

    def __init__(self, urdf_path: str | Path | None = None,
                 description_path: str | Path | None = None) -> None:
        self.description = RobotDescription.from_yaml(description_path)
        self.urdf_path = Path(urdf_path) if urdf_path is not None else find_share_file(
            'urdf/dual_ur5.urdf', RobotDescriptionError)
        _check_urdf_xml(self.urdf_path)
        try:
            self.model = pin.buildModelFromUrdf(str(self.urdf_path))
        except (RuntimeError, ValueError) as err:
            raise RobotDescriptionError(f'{self.urdf_path}: pinocchio cannot parse it '
                                        f'({err})') from err
        self.joint_names = tuple(f'{side}_{j}' for side in SIDES for j in ARM_JOINTS)
        idx = []
        for name in self.joint_names:
            if not self.model.existJointName(name):
                raise RobotDescriptionError(f'{self.urdf_path}: joint {name!r} missing')
            joint = self.model.joints[self.model.getJointId(name)]
            if joint.nq != 1:
                raise RobotDescriptionError(
                    f'{self.urdf_path}: joint {name!r} has nq={joint.nq}; expected revolute')
            idx.append(joint.idx_q)
        if self.model.nq != 12:
            raise RobotDescriptionError(
                f'{self.urdf_path}: model has nq={self.model.nq}; expected 12 UR5 joints')
        #: q_pin[_to_pin] = q (index of each of our joints in pinocchio's vector)
        self._to_pin = np.asarray(idx, dtype=np.intp)
        self._frame_ids: dict[str, int] = {}
        self.shapes: dict[str, ShapeSpec] = {}
        self._from_pin = np.argsort(self._to_pin)
        d = self.description
        self.lower = self.model.lowerPositionLimit[self._to_pin].copy()
        self.upper = self.model.upperPositionLimit[self._to_pin].copy()
        self.velocity_limit = np.tile(d.velocity_limit, 2)
        self.acceleration_limit = np.tile(d.acceleration_limit, 2)
        self.effort_limit = np.tile(d.effort_limit, 2)
        for arr in (self.lower, self.upper, self.velocity_limit, self.acceleration_limit,
                    self.effort_limit):
            arr.setflags(write=False)
        self._check_against_description()
        self.geometry_model = pin.GeometryModel()
        self.arm_geometries: dict[str, tuple[str, ...]] = {}
        for side in SIDES:
            names = []
            for s in d.arm_shapes:
                spec = s.with_frame(f'{side}_{s.name}', f'{side}_{s.frame}')
                self.add_shape(self.geometry_model, spec)
                self.shapes[spec.name] = spec
                names.append(spec.name)
            self.arm_geometries[side] = tuple(names)
        for s in d.torso_shapes:
            self.add_shape(self.geometry_model, s)
            self.shapes[s.name] = s
        self.torso_geometries = tuple(s.name for s in d.torso_shapes)

    def _check_against_description(self) -> None:
        """Compare the URDF's mounts and limits with the YAML (stale URDF guard)."""
        data = self.model.createData()
        pin.framesForwardKinematics(self.model, data, pin.neutral(self.model))
        for side in SIDES:
            fid = self.frame_id(f'{side}_base_link')
            got = data.oMf[fid].homogeneous
            want = self.description.mount_placement(side)
            if not np.allclose(got, want, atol=1e-9):
                raise RobotDescriptionError(
                    f'{self.urdf_path}: {side}_base_link placement differs from the mount of '
                    f'{self.description.path}; regenerate the URDF with '
                    '`python -m hdrrt_ros.tools.urdf_gen`')
        lim = self.description.position_limit
        if not (np.allclose(self.upper, lim) and np.allclose(self.lower, -lim)):
            raise RobotDescriptionError(
                f'{self.urdf_path}: joint limits differ from ±{lim} rad of '
                f'{self.description.path}; regenerate the URDF')

    # -- pinocchio plumbing ----------------------------------------------------
    def create_data(self) -> pin.Data:
        """Return fresh pinocchio work buffers for :attr:`model`."""
        return self.model.createData()

    def frame_id(self, name: str) -> int:
        """Return pinocchio's index of a frame (link) of the URDF.

        Raises
        ------
        RobotDescriptionError
            If the URDF has no frame of that name.
        """
        fid = self._frame_ids.get(name)
        if fid is None:
            if not self.model.existFrame(name):
                raise RobotDescriptionError(f'{self.urdf_path}: no frame named {name!r}')
            fid = self._frame_ids[name] = self.model.getFrameId(name)
        return fid

    def add_shape(self, geometry_model: pin.GeometryModel, spec: ShapeSpec) -> int:
        """Add a shape attached to a frame of this robot to a geometry model; return its index."""
        fid = self.frame_id(spec.frame)
        frame = self.model.frames[fid]
        placement = frame.placement * pin.SE3(spec.placement)
        obj = pin.GeometryObject(spec.name, frame.parentJoint, fid, placement, spec.geometry())
        return geometry_model.addGeometryObject(obj)

    def arm_frame(self, side: str, which: str) -> str:
        """Return the URDF link of a named arm frame, e.g. ``('left', 'elbow')``.

        ``which`` is one of :data:`NAMED_FRAMES` (base, shoulder, elbow, wrist,
        tool0) or a UR5 link name.
        """
        if side not in SIDES:
            raise InvalidProblemError(f'side {side!r}: expected one of {SIDES}')
        link = NAMED_FRAMES.get(which, which)
        if link not in ARM_LINKS:
            raise InvalidProblemError(
                f'arm frame {which!r}: expected one of {sorted(NAMED_FRAMES)} or {ARM_LINKS}')
        return f'{side}_{link}'

    def check_q(self, q: Any, what: str = 'q') -> np.ndarray:
        """Validate joint vectors of shape (12,) or (m, 12); return them as float arrays.

        Raises
        ------
        InvalidProblemError
            Naming ``what``, the shape expected or the rows with NaN/inf.
        """
        try:
            arr = np.asarray(q, dtype=float)
        except (TypeError, ValueError) as err:
            raise InvalidProblemError(f'{what}: not numeric ({err})') from err
        if arr.ndim not in (1, 2) or arr.shape[-1] != 12:
            raise InvalidProblemError(
                f'{what} has shape {arr.shape}; expected (12,) or (m, 12) joint values '
                f'in the order {self.joint_names[0]} … {self.joint_names[-1]}')
        if not np.all(np.isfinite(arr)):
            rows = np.flatnonzero(~np.all(np.isfinite(np.atleast_2d(arr)), axis=1))
            raise InvalidProblemError(f'{what}: non-finite values in rows {rows[:5].tolist()}')
        return arr

    def to_pinocchio(self, q: np.ndarray) -> np.ndarray:
        """Convert joint vectors (…, 12) in our order to pinocchio's q (…, nq)."""
        q = np.asarray(q, dtype=float)
        out = np.empty(q.shape[:-1] + (self.model.nq,))
        out[..., self._to_pin] = q
        return out

    def from_pinocchio(self, q_pin: np.ndarray) -> np.ndarray:
        """Convert pinocchio configurations (…, nq) to our joint order (…, 12)."""
        return np.asarray(q_pin, dtype=float)[..., self._to_pin]

    def configuration_space(self) -> ConfigurationSpace:
        """Return the joint-limit box C with the joint names."""
        return ConfigurationSpace(self.lower, self.upper, self.joint_names)

    # -- kinematics -------------------------------------------------------------
    def frame_placements(self, q: np.ndarray, frames: Sequence[str],
                         data: pin.Data | None = None) -> np.ndarray:
        """Forward kinematics of named frames: their poses in the torso frame.

        Parameters
        ----------
        q : ndarray of shape (12,) or (m, 12)
            Joint values [rad].
        frames : sequence of str
            URDF frame names (see :meth:`arm_frame` for the anthropomorphic ones).
        data : pinocchio.Data, optional
            Work buffers to reuse.

        Returns
        -------
        ndarray of shape (k, 4, 4) or (m, k, 4, 4)
            Homogeneous transforms torso ← frame.
        """
        q = self.check_q(q)
        ids = [self.frame_id(f) for f in frames]
        data = data or self.model.createData()
        qs = self.to_pinocchio(np.atleast_2d(q))
        out = np.empty((qs.shape[0], len(ids), 4, 4))
        for i, qp in enumerate(qs):
            pin.forwardKinematics(self.model, data, qp)
            for k, fid in enumerate(ids):
                out[i, k] = pin.updateFramePlacement(self.model, data, fid).homogeneous
        return out[0] if q.ndim == 1 else out

    def frame_positions(self, q: np.ndarray, frames: Sequence[str],
                        data: pin.Data | None = None) -> np.ndarray:
        """Return the positions (…, k, 3) [m] of frames in the torso frame (see above)."""
        return self.frame_placements(q, frames, data)[..., :3, 3]

    def self_collision_pairs(self) -> list[tuple[str, str]]:
        """Robot collision pairs by rule (geometry names).

        * every left-arm body × every right-arm body, except the two bases
          (both fixed to the torso);
        * every moving arm body × each torso shape (the base is mounted on
          the torso and is skipped);
        * within an arm, bodies on joints that are neither the same nor
          adjacent, minus the YAML's ``collision.exclude``.
        """
        gm = self.geometry_model
        joint = {o.name: o.parentJoint for o in gm.geometryObjects}
        parent = self.model.parents
        excluded = {frozenset(p) for p in self.description.exclude}
        pairs = []
        left, right = self.arm_geometries['left'], self.arm_geometries['right']
        pairs += [(a, b) for a in left for b in right if joint[a] or joint[b]]
        for side in SIDES:
            arm = self.arm_geometries[side]
            short = {a: a[len(side) + 1:] for a in arm}
            pairs += [(a, t) for a in arm if joint[a] for t in self.torso_geometries
                      if frozenset((short[a], t)) not in excluded]
            for i, a in enumerate(arm):
                for b in arm[i + 1:]:
                    ja, jb = joint[a], joint[b]
                    if ja == jb or parent[jb] == ja or parent[ja] == jb:
                        continue
                    if frozenset((short[a], short[b])) not in excluded:
                        pairs.append((a, b))
        return pairs

    def arm_of_joint(self) -> dict[int, str]:
        """Map each pinocchio joint index to the arm it belongs to."""
        out = {}
        for name in self.joint_names:
            out[self.model.getJointId(name)] = name.split('_', 1)[0]
        return out

r"""Human → robot mapping: wrist poses of a person onto the dual-UR5 robot (Sec. III-A of [1]).

The paper maps the operator's wrist poses, measured in the thorax frame, onto
the two arms of the robot by inverse kinematics, choosing among the IK
solutions by an anthropomorphism criterion. This module does that for an
:class:`~hdrrt_ros.capture.bvh.ArmMotion` (or sample by sample, for a live
recorder):

1. **Scaling.** The tool target of arm s at time t is

   .. math::

       p_s(t) = S^{robot}_s + σ\,(w_s(t) − S^{human}_s), \qquad
       R_s(t) = R^{hand}_s(t)\, R^{off}_s,

   with w_s the human wrist and R^hand_s the hand orientation (thorax
   frame, REP-103), S^human_s the human shoulder centre of the
   :class:`Calibration`, S^robot_s the robot *shoulder point* and σ the
   scale. The thorax frame and the robot's ``torso`` frame have the same axes
   (x forward, y left, z up), so only the origin changes. The default scale
   rule is σ = ``reach_fraction`` × ``robot_reach_m`` / L_human, with L_human
   the mean over both arms of upper arm + forearm (one σ for both arms, so the
   bimanual geometry, e.g. the distance between the hands, scales uniformly):
   0.85 × 0.85 m / 0.4985 m = 1.449 for CMU subject 62.
2. **Robot shoulder point.** The origin of ``{side}_shoulder_link``: the
   point where the shoulder-pan and shoulder-lift axes meet (the UR5's
   shoulder offset runs along the lift axis). No joint moves it, so it is the
   centre about which the arm's reach is measured, like the human shoulder
   centre; it is also the DH origin o_1 of :mod:`hdrrt_ros.robot.ur_kinematics`.
3. **Hand-to-tool offset.** R^off_s is a constant rotation (URDF ``rpy``
   per side, :class:`MappingParams`). Its choice decides where the wrist
   singularity of the UR5 lies: sin θ_5 = 0 when the tool z axis lines up
   with the shoulder-lift axis. The shipped offsets keep the tool axis away
   from the lift axis over the shipped data (``docs/mapping/design.md``).
4. **IK.** :meth:`hdrrt_ros.robot.ur_arm.UrKinematics.solve_trajectory`: the
   closed-form UR5 solutions of ONE branch per arm for every trial
   (demonstrations and free movements alike), each sample taking the
   2π-equivalent nearest the previous one (joint range ±2π). A joint never
   jumps by 2π: a motion that would run past a limit starts from the other
   equivalent of its first sample, and one that cannot fit the range is
   refused (:class:`~hdrrt_ros.robot.ur_arm.JointLimitError`, naming the
   sample and the joint). Samples without
   an exact solution are flagged and counted (``reachable``), never silently
   replaced: they hold the previous q (or its damped-least-squares refinement
   with ``unreachable = 'refine'``) and keep their residuals.
5. **Report** (:class:`MappingReport`): per trial and arm, the samples within
   ``position_tolerance_m`` / ``rotation_tolerance_rad`` of the scaled wrist
   pose (residuals from pinocchio's forward kinematics of the mapped joints),
   unreachable samples, IK branch switches, the continuity bar

   .. math::

       \max_j |Δθ_{k,j}| ≤ c \max(Δφ_k,\; ‖Δw_k‖ / L_{human}) + ε,
       \quad c = 2,\; ε = 0.001\ \text{rad},

   with Δφ_k the rotation angle of the human hand between samples k−1 and k
   and ‖Δw_k‖ / L_human the wrist displacement over the arm length (human
   quantities: the same as the robot's tool displacement over the scaled
   reach σ L_human), the angle between the robot's and the human's
   shoulder → elbow directions (anthropomorphism), and the largest joint
   speed with the slow-down factor max(1, max_j |q̇_j| / q̇_max,j) that brings
   it within the joint speed limits.

The branch choice, the results on the shipped data and the per-subject hand
alignment are measured in ``docs/mapping/design.md``.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
import logging
import math
from pathlib import Path
import time
from types import MappingProxyType
from typing import Any, Mapping, NamedTuple, Sequence

import numpy as np

from ..core.errors import InvalidParameterError
from ..core.params import param, ParamsBase
from ..io.files import load_yaml_file
from ..io.resources import find_share_file
from ..robot.description import ARM_JOINTS, RobotDescriptionError, rpy_to_matrix
from ..robot.model import DualArmRobot
from ..robot.ur_arm import BranchIk, IkTrajectory, UrKinematics
from ..robot.ur_kinematics import Branch, BRANCHES, pose_error, ur_jacobian
from .bvh import SIDES
from .calibration import (_frozen, _MAX_YAML_BYTES, BRANCH_NAMES, Calibration, CalibrationError,
                          load_operator_calibration, MappingError, UR5_REACH_M)
from .mapping_report import _log3, _unit, continuity_bar, MappingReport, SideReport
from .motion import ArmMotion

_LOG = logging.getLogger(__name__)

__all__ = ['default_calibration', 'load_mapping_params', 'map_motion', 'MappedMotion', 'Mapper',
           'MappingParams', 'SampleMapping', 'survey_branches']


# --------------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------------

def _rpy_field(default: tuple[float, float, float], side: str) -> Any:
    return param(default, None, None,
                 f'rotation of the {side} tool (tool0) frame in the anatomical hand frame, URDF '
                 'roll, pitch, yaw: R_tool = R_hand R_alignᵀ Rz(yaw) Ry(pitch) Rx(roll) [rad]')


@dataclass(frozen=True)
class MappingParams(ParamsBase):
    """Parameters of the human → robot mapping (Sec. III-A of [1]).

    The hand-to-tool offsets R^off are rotations of the tool in the
    *anatomical* hand frame (the operator's capture hand frame turned by the
    calibration's hand alignment, :mod:`hdrrt_ros.capture.calibration`), the
    same for every operator. The defaults are the offsets chosen in the CMU
    hand frame of subject 62 (tool z axis along (0.297, 0.095, 0.950) left
    and (0.440, 0.006, 0.898) right: the fewest continuity-bar violations
    with |sin θ_5| ≥ 0.25, i.e. the tool axis at least 14° from the
    shoulder-lift axis, ``docs/mapping/design.md``) expressed in the
    anatomical frame with subject 62's alignment from 62_22,
    R^off = R^align_62 R^off_CMU62, so that subject 62 maps as before (to the
    6-decimal rounding of the angles). Tool z axis in the anatomical frame:
    (0.9626, 0.2126, 0.1681) left, (0.6933, −0.1807, 0.6977) right.
    """

    scale_rule: str = param('arm_length', None, None,
                            "'arm_length': σ = reach_fraction · robot_reach_m / L_human (mean "
                            "arm length of the calibration); 'fixed': σ = scale",
                            choices=('arm_length', 'fixed'))
    reach_fraction: float = param(0.85, 0.05, 1.0, 'fraction of the robot reach that the '
                                                   'stretched human arm maps to')
    robot_reach_m: float = param(UR5_REACH_M, 0.1, 5.0, 'reach of one robot arm (UR5 data '
                                                        'sheet) [m]')
    scale: float = param(1.45, 1e-3, 100.0, "scale σ when scale_rule is 'fixed'")
    left_hand_to_tool_rpy: tuple = _rpy_field((0.306787, 1.39349, 0.528746), 'left')
    right_hand_to_tool_rpy: tuple = _rpy_field((-0.085989, 0.795055, -0.375144), 'right')
    left_branch: str = param('shoulder+ elbow- wrist+', None, None,
                             'IK branch of the left arm for every trial', choices=BRANCH_NAMES)
    right_branch: str = param('shoulder+ elbow- wrist+', None, None,
                              'IK branch of the right arm for every trial', choices=BRANCH_NAMES)
    unreachable: str = param('hold', None, None,
                             "q reported for a sample without exact solution (it is flagged "
                             "either way): 'hold' the previous q or 'refine' it by damped "
                             "least squares", choices=('hold', 'refine'))
    position_tolerance_m: float = param(1e-3, 0.0, 1.0, 'a sample is mapped when FK of its '
                                                        'joints is this close to the target [m]')
    rotation_tolerance_rad: float = param(math.radians(0.5), 0.0, math.pi,
                                          '... and its orientation this close [rad]')
    continuity_factor: float = param(2.0, 0.0, 1000.0, 'c of the continuity bar max_j |Δθ_j| ≤ '
                                                       'c · max(Δφ_hand, ‖Δw‖ / L) + ε')
    continuity_slack_rad: float = param(1e-3, 0.0, 10.0, 'ε of the continuity bar [rad]')
    kinematic_step_tolerance: float = param(
        0.05, 0.0, 1.0, 'a step is a continuous motion of the arm when it differs from the '
                        'first-order prediction J(q_mid)⁻¹ Δx by at most this fraction of '
                        'its largest joint step')
    max_joint_step_rad: float = param(1.0, 1e-6, 2.0 * math.pi,
                                      'largest joint step between two samples of a right '
                                      'mapping [rad]')

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ('left_hand_to_tool_rpy', 'right_hand_to_tool_rpy'):
            value = getattr(self, name)
            try:
                rpy = tuple(float(v) for v in value)
            except (TypeError, ValueError):
                rpy = ()
            if len(rpy) != 3 or not all(math.isfinite(v) for v in rpy) \
                    or isinstance(value, (str, bytes)):
                raise InvalidParameterError(
                    f'MappingParams.{name}={value!r}: expected three finite angles '
                    '[roll, pitch, yaw] in rad')
            object.__setattr__(self, name, rpy)

    def hand_to_tool(self, side: str) -> np.ndarray:
        """Return R^off of one side (3, 3): the tool axes in the hand frame."""
        return rpy_to_matrix(getattr(self, f'{_side(side)}_hand_to_tool_rpy'))

    def branch(self, side: str) -> Branch:
        """Return the IK branch of one side."""
        return BRANCHES[BRANCH_NAMES.index(getattr(self, f'{_side(side)}_branch'))]

    def scale_for(self, calibration: Calibration) -> float:
        """Return σ for a subject: the scale rule applied to its calibration."""
        if self.scale_rule == 'fixed':
            return float(self.scale)
        return self.reach_fraction * self.robot_reach_m / calibration.mean_arm_length_m


def _side(side: str) -> str:
    if side not in SIDES:
        raise MappingError(f'side {side!r}: expected one of {SIDES}')
    return side


def load_mapping_params(path: str | Path | None = None) -> MappingParams:
    """Load :class:`MappingParams` from the ``mapping`` section of a YAML file.

    Parameters
    ----------
    path : str or Path, optional
        YAML file; the shipped ``config/mapping.yaml`` by default.

    Raises
    ------
    InvalidParameterError
        Naming the file and key of an unknown or invalid parameter.
    """
    if path is None:
        path = find_share_file('config/mapping.yaml', RobotDescriptionError)
    path = Path(path)
    data, _ = load_yaml_file(path, error=InvalidParameterError, max_bytes=_MAX_YAML_BYTES,
                             what='mapping parameter file')
    if not isinstance(data, dict) or not isinstance(data.get('mapping'), dict):
        raise InvalidParameterError(f'{path}: expected a top-level mapping with a "mapping" '
                                    'section of MappingParams fields')
    values = dict(data['mapping'])
    for key in ('left_hand_to_tool_rpy', 'right_hand_to_tool_rpy'):
        if isinstance(values.get(key), list):
            values[key] = tuple(values[key])
    return MappingParams.from_mapping(values, where=f'{path}: mapping')


@dataclass(frozen=True, eq=False)
class MappedMotion:
    """A trial mapped onto the dual-UR5 robot.

    Attributes
    ----------
    trial, source : str
        From the :class:`~hdrrt_ros.capture.bvh.ArmMotion`.
    times : ndarray of shape (F,)
        Sample times of the mapped samples (those of the motion) [s].
    first_sample : int
        Index of sample 0 in the motion (the segment start, else 0).
    joint_names : tuple of str
        The 12 joints, in the order of :attr:`q` (the robot's: left 6, right 6).
    q : ndarray of shape (F, 12)
        Joint values [rad].
    targets : mapping 'left'/'right' → ndarray of shape (F, 4, 4)
        Tool (``{side}_tool0``) targets in the ``torso`` frame [m].
    residual_pos_m, residual_rot_rad : mapping 'left'/'right' → ndarray of shape (F,)
        Pose errors of pinocchio's FK of :attr:`q` against the targets [m], [rad].
    reachable : mapping 'left'/'right' → ndarray of bool, shape (F,)
        An exact IK solution of the branch exists.
    trajectories : mapping 'left'/'right' → IkTrajectory
        The IK output (labels, refinement, wrist-singular flags).
    robot_tool, robot_elbow, robot_shoulder : mapping 'left'/'right' → ndarray of shape (F, 3)
        FK positions of the tool (``tool0``), elbow (``forearm_link``) and
        shoulder point (``shoulder_link``) frames in the torso frame [m].
    scale : float
    calibration : Calibration
    params : MappingParams
    report : MappingReport
    """

    trial: str
    source: str
    times: np.ndarray = field(repr=False)
    first_sample: int
    joint_names: tuple
    q: np.ndarray = field(repr=False)
    targets: Mapping[str, np.ndarray] = field(repr=False)
    residual_pos_m: Mapping[str, np.ndarray] = field(repr=False)
    residual_rot_rad: Mapping[str, np.ndarray] = field(repr=False)
    reachable: Mapping[str, np.ndarray] = field(repr=False)
    trajectories: Mapping[str, IkTrajectory] = field(repr=False)
    robot_tool: Mapping[str, np.ndarray] = field(repr=False)
    robot_elbow: Mapping[str, np.ndarray] = field(repr=False)
    robot_shoulder: Mapping[str, np.ndarray] = field(repr=False)
    scale: float
    calibration: Calibration = field(repr=False)
    params: MappingParams = field(repr=False)
    report: MappingReport = field(repr=False)

    @property
    def n_samples(self) -> int:
        """Return the number of mapped samples F."""
        return int(self.q.shape[0])

    def scaled_back(self, side: str) -> np.ndarray:
        """Return the FK tool positions mapped back to the human thorax frame (F, 3) [m].

        w' = S^human + (p_tool − S^robot) / σ: equal to the human wrist where
        the sample is mapped exactly.
        """
        side = _side(side)
        origin = self.robot_shoulder[side][0]
        return self.calibration.shoulder[side] + (self.robot_tool[side] - origin) / self.scale


class SampleMapping(NamedTuple):
    """One live sample mapped by :meth:`Mapper.map_sample`."""

    q: np.ndarray
    reachable: Mapping[str, bool]
    residual_pos_m: Mapping[str, float]
    residual_rot_rad: Mapping[str, float]


# --------------------------------------------------------------------------------------------
# The mapper
# --------------------------------------------------------------------------------------------

class Mapper:
    """Map human wrist poses onto the dual-UR5 robot (module docstring).

    Parameters
    ----------
    robot : DualArmRobot
        The robot (its pinocchio model gives the IK chains and the FK).
    calibration : Calibration
        The subject's shoulders and arm lengths.
    params : MappingParams, optional
        Scale rule, offsets, branches, tolerances.

    Attributes
    ----------
    kinematics : mapping 'left'/'right' → UrKinematics
        Analytic IK of each arm, ``torso`` → ``{side}_tool0``.
    robot_shoulder : mapping 'left'/'right' → ndarray of shape (3,)
        The robot shoulder points S^robot in the torso frame [m].
    scale : float
        σ.
    """

    def __init__(self, robot: DualArmRobot, calibration: Calibration,
                 params: MappingParams | None = None) -> None:
        if not isinstance(calibration, Calibration):
            raise MappingError(f'calibration: expected a Calibration, got '
                               f'{type(calibration).__name__}')
        self.robot = robot
        self.calibration = calibration
        self.params = params or MappingParams()
        self.joint_names = tuple(robot.joint_names)
        expected = tuple(f'{s}_{j}' for s in SIDES for j in ARM_JOINTS)
        if self.joint_names != expected:
            raise MappingError(f'robot joint order {self.joint_names} differs from {expected}')
        self.kinematics = MappingProxyType({
            s: UrKinematics.from_pinocchio(robot.model, 'torso', f'{s}_tool0',
                                           [f'{s}_{j}' for j in ARM_JOINTS]) for s in SIDES})
        self._frames = [robot.arm_frame(s, w) for s in SIDES for w in ('shoulder', 'elbow',
                                                                       'tool0')]
        at_zero = robot.frame_positions(np.zeros(12), self._frames)
        self.robot_shoulder = MappingProxyType({s: _frozen(at_zero[3 * i])
                                                for i, s in enumerate(SIDES)})
        self.scale = self.params.scale_for(calibration)
        # aligned hand R^hand R^alignᵀ, then the offset: R = R^hand (R^alignᵀ R^off)
        self._hand_to_tool = {s: calibration.hand_alignment[s].T @ self.params.hand_to_tool(s)
                              for s in SIDES}
        self._branch = {s: self.params.branch(s) for s in SIDES}
        self._data = robot.create_data()

    # -- targets -------------------------------------------------------------------------------
    def targets(self, side: str, wrist: np.ndarray, hand_rotation: np.ndarray) -> np.ndarray:
        """Return the tool target poses of one arm in the torso frame, shape (F, 4, 4).

        p = S^robot + σ (w − S^human), R = R^hand R^alignᵀ R^off (module
        docstring; R^align is the calibration's :attr:`Calibration.hand_alignment`,
        the identity unless a per-subject alignment is given).

        Parameters
        ----------
        side : {'left', 'right'}
            The arm.
        wrist : array-like of shape (F, 3)
            Human wrist positions in the thorax frame [m].
        hand_rotation : array-like of shape (F, 3, 3)
            Human hand orientations in the thorax frame.
        """
        side = _side(side)
        wrist = np.asarray(wrist, dtype=float)
        hand = np.asarray(hand_rotation, dtype=float)
        if wrist.ndim != 2 or wrist.shape[1] != 3 or hand.shape != (len(wrist), 3, 3):
            raise MappingError(f'{side} arm: wrist {wrist.shape} and hand_rotation {hand.shape}: '
                               'expected (F, 3) and (F, 3, 3)')
        bad = ~(np.all(np.isfinite(wrist), axis=1) & np.all(np.isfinite(hand), axis=(1, 2)))
        if np.any(bad):
            raise MappingError(f'{side} arm: NaN or inf in sample(s) '
                               f'{np.flatnonzero(bad)[:10].tolist()}')
        T = np.zeros((len(wrist), 4, 4))
        T[:, :3, :3] = hand @ self._hand_to_tool[side]
        T[:, :3, 3] = self.robot_shoulder[side] + self.scale * (
            wrist - self.calibration.shoulder[side])
        T[:, 3, 3] = 1.0
        return T

    # -- whole motions ---------------------------------------------------------------------------
    def map_motion(self, motion: ArmMotion, segment: Sequence[int] | None = None, *,
                   q_seed: Any = None) -> MappedMotion:
        """Map the filtered arm poses of a trial (or of a segment of it) onto the robot.

        Parameters
        ----------
        motion : ArmMotion
            The trial (thorax frame, filtered poses are used).
        segment : (int, int), optional
            First and last sample (inclusive), e.g. the
            :class:`~hdrrt_ros.capture.bvh.ApproachSegment` of a demonstration.
        q_seed : array-like of shape (12,), optional
            Joints the first mapped sample's 2π-equivalents are chosen nearest
            to (both arms' ``q_seed`` of
            :meth:`~hdrrt_ros.robot.ur_arm.UrKinematics.solve_trajectory`):
            pass ``q[first]`` of the whole trial's mapping to get exactly its
            values on the segment.

        Returns
        -------
        MappedMotion
        """
        start_time = time.perf_counter()
        seed = None
        if q_seed is not None:
            seed = np.asarray(q_seed, dtype=float).reshape(-1)
            if seed.shape != (12,) or not np.all(np.isfinite(seed)):
                raise MappingError(f'{motion.trial}: q_seed: expected 12 finite joint values, '
                                   f'got shape {seed.shape}')
        n = motion.n_samples
        if segment is None:
            first, last = 0, n - 1
        else:
            try:
                first, last = (int(v) for v in segment)
            except (TypeError, ValueError) as err:
                raise MappingError(f'{motion.trial}: segment {segment!r}: expected (first, last) '
                                   'sample indices') from err
            if not 0 <= first <= last < n:
                raise MappingError(f'{motion.trial}: segment {segment!r}: expected '
                                   f'0 <= first <= last < {n}')
        window = slice(first, last + 1)
        targets, trajectories = {}, {}
        for i, side in enumerate(SIDES):
            arm = motion.arms[side]
            targets[side] = self.targets(side, arm.wrist[window], arm.hand_rotation[window])
            trajectories[side] = self.kinematics[side].solve_trajectory(
                targets[side], branch=self._branch[side], unreachable=self.params.unreachable,
                q_seed=None if seed is None else seed[6 * i:6 * i + 6])
        q = np.hstack([trajectories[s].q for s in SIDES])
        frames = self.robot.frame_placements(q, self._frames, self._data)     # (F, 6, 4, 4)
        residual_pos, residual_rot, elbow, shoulder, tool, reachable = {}, {}, {}, {}, {}, {}
        reports = {}
        for i, side in enumerate(SIDES):
            pos, rot = pose_error(frames[:, 3 * i + 2], targets[side])
            residual_pos[side], residual_rot[side] = _frozen(pos), _frozen(rot)
            shoulder[side] = _frozen(frames[:, 3 * i, :3, 3])
            elbow[side] = _frozen(frames[:, 3 * i + 1, :3, 3])
            tool[side] = _frozen(frames[:, 3 * i + 2, :3, 3])
            reachable[side] = trajectories[side].reachable
            step_error = self.kinematic_step_errors(side, q, targets[side])
            reports[side] = self._side_report(side, motion, window, q[:, 6 * i:6 * i + 6],
                                              trajectories[side], pos, rot, shoulder[side],
                                              elbow[side], step_error)
        times = motion.times[window]
        elapsed = time.perf_counter() - start_time
        report = MappingReport(trial=motion.trial,
                               segment=None if segment is None else (first, last),
                               n_samples=len(times), duration_s=len(times) * motion.frame_time,
                               scale=self.scale, sides=MappingProxyType(reports),
                               elapsed_s=elapsed)
        _LOG.debug('map_motion: %s %d samples in %.1f ms', motion.trial, len(times),
                   1e3 * elapsed)
        return MappedMotion(
            trial=motion.trial, source=str(motion.source), times=_frozen(times),
            first_sample=first, joint_names=self.joint_names, q=_frozen(q),
            targets=MappingProxyType({s: _frozen(t) for s, t in targets.items()}),
            residual_pos_m=MappingProxyType(residual_pos),
            residual_rot_rad=MappingProxyType(residual_rot),
            reachable=MappingProxyType(reachable), trajectories=MappingProxyType(trajectories),
            robot_tool=MappingProxyType(tool), robot_elbow=MappingProxyType(elbow),
            robot_shoulder=MappingProxyType(shoulder),
            scale=self.scale, calibration=self.calibration, params=self.params, report=report)

    def _side_report(self, side: str, motion: ArmMotion, window: slice, q: np.ndarray,
                     trajectory: IkTrajectory, pos: np.ndarray, rot: np.ndarray,
                     shoulder: np.ndarray, elbow: np.ndarray,
                     step_error: np.ndarray) -> SideReport:
        p = self.params
        arm = motion.arms[side]
        n = len(q)
        ok = trajectory.reachable & (pos <= p.position_tolerance_m) \
            & (rot <= p.rotation_tolerance_rad)
        kin = self.kinematics[side]
        labels = kin.branch_of(q)
        switches = int(np.count_nonzero(np.any(labels[1:] != labels[:-1], axis=1)))
        # continuity: max_j |Δθ_j| against c · max(Δφ_hand, ‖Δw‖ / L) + ε
        if n > 1:
            steps = np.abs(np.diff(q, axis=0))
            bar = continuity_bar(arm.hand_rotation[window], arm.wrist[window],
                                 self.calibration.mean_arm_length_m,
                                 factor=p.continuity_factor, slack_rad=p.continuity_slack_rad)
            ratio = steps.max(axis=1) / bar
            worst = int(np.argmax(ratio))
            violations, worst_ratio, worst_step = int(np.count_nonzero(ratio > 1.0)), \
                float(ratio[worst]), worst + 1
            speed = steps / motion.frame_time
            k, j = np.unravel_index(int(np.argmax(speed)), speed.shape)
            max_speed = float(speed[k, j])
            limits = self.robot.velocity_limit[6 * SIDES.index(side):6 * SIDES.index(side) + 6]
            slowdown = max(1.0, float(np.max(speed.max(axis=0) / limits)))
            speed_joint = self.joint_names[6 * SIDES.index(side) + int(j)]
            largest = steps.max(axis=1)
            max_step, max_step_index = float(largest.max()), int(np.argmax(largest)) + 1
            jumps = int(np.count_nonzero(largest > p.max_joint_step_rad))
        else:
            violations, worst_ratio, worst_step = 0, 0.0, 0
            max_speed, slowdown, speed_joint = 0.0, 1.0, ''
            max_step, max_step_index, jumps = 0.0, 0, 0
        # anthropomorphism: robot vs human shoulder → elbow directions
        human = _unit(arm.elbow[window] - arm.shoulder[window])
        robot = _unit(elbow - shoulder)
        angle = np.degrees(np.arccos(np.clip(np.einsum('ij,ij->i', human, robot), -1.0, 1.0)))
        theta = kin.to_dh(q)
        return SideReport(
            side=side, branch=str(self._branch[side]), n_samples=n,
            within_tolerance=int(np.count_nonzero(ok)),
            misses=tuple(int(i) for i in np.flatnonzero(~ok)),
            unreachable=trajectory.n_unreachable,
            max_position_residual_m=float(pos.max()) if n else 0.0,
            max_rotation_residual_rad=float(rot.max()) if n else 0.0,
            branch_switches=switches, continuity_violations=violations,
            continuity_worst_ratio=worst_ratio, continuity_worst_step=worst_step,
            kinematic_step_error=float(step_error.max()) if len(step_error) else 0.0,
            discontinuous_steps=int(np.count_nonzero(
                step_error > p.kinematic_step_tolerance)),
            max_joint_step_rad=max_step, max_step_index=max_step_index, joint_jumps=jumps,
            elbow_angle_mean_deg=float(angle.mean()) if n else 0.0,
            elbow_angle_max_deg=float(angle.max()) if n else 0.0,
            max_joint_speed_rad_s=max_speed, max_speed_joint=speed_joint,
            slowdown_factor=slowdown,
            min_abs_sin_wrist=float(np.min(np.abs(np.sin(theta[:, 4])))) if n else 1.0,
            min_abs_sin_elbow=float(np.min(np.abs(np.sin(theta[:, 2])))) if n else 1.0)

    def kinematic_step_errors(self, side: str, q: np.ndarray, targets: np.ndarray
                              ) -> np.ndarray:
        """Return how far each joint step of one arm is from its first-order prediction.

        For step k (samples k − 1 → k), Δx_k = (p_k − p_{k−1}, R_{k−1} log(R_{k−1}ᵀ R_k))
        is the twist between the tool targets (torso frame) and J(q̄_k) the 6 × 6
        tool Jacobian of the arm (torso frame, origin at the tool) at the midpoint
        q̄_k = (q_{k−1} + q_k) / 2. A step of a continuous IK solution equals
        J⁻¹ Δx up to second-order terms; a branch flip or a singularity
        crossing does not.

        Parameters
        ----------
        side : {'left', 'right'}
            The arm.
        q : ndarray of shape (F, 12)
            Mapped joints of both arms [rad].
        targets : ndarray of shape (F, 4, 4)
            Tool targets of this arm.

        Returns
        -------
        ndarray of shape (F − 1,)
            ‖Δθ_k − J(q̄_k)⁻¹ Δx_k‖_∞ / max(‖Δθ_k‖_∞, 10⁻⁶); 1 where J is singular.
        """
        side = _side(side)
        n = len(q)
        if n < 2:
            return np.zeros(0)
        arm = slice(6 * SIDES.index(side), 6 * SIDES.index(side) + 6)
        jacobians = self._tool_jacobians(side, 0.5 * (q[1:, arm] + q[:-1, arm]))
        rot = targets[:, :3, :3]
        relative = np.einsum('kji,kjl->kil', rot[:-1], rot[1:])
        twist = np.empty((n - 1, 6))
        twist[:, :3] = np.diff(targets[:, :3, 3], axis=0)
        twist[:, 3:] = np.einsum('kij,kj->ki', rot[:-1], _log3(relative))
        steps = np.diff(q[:, arm], axis=0)
        scale = np.maximum(np.abs(steps).max(axis=1), 1e-6)
        error = np.ones(n - 1)
        regular = np.abs(np.linalg.det(jacobians)) > 1e-9
        if np.any(regular):
            predicted = np.linalg.solve(jacobians[regular], twist[regular][..., None])[..., 0]
            error[regular] = np.abs(steps[regular] - predicted).max(axis=1) / scale[regular]
        return error

    def _tool_jacobians(self, side: str, q_arm: np.ndarray) -> np.ndarray:
        """Return the tool0 Jacobians (m, 6, 6) of one arm in the torso frame (vectorised).

        From the DH model of :class:`~hdrrt_ros.robot.ur_kinematics.UrKinematics`
        (T = A · T_06(s ⊙ q + o) · B): the flange Jacobian of :func:`ur_jacobian`,
        moved to the tool origin (v + ω × r) and rotated by A, columns times s.
        Equal to pinocchio's LOCAL_WORLD_ALIGNED frame Jacobian (test_mapping).
        """
        kin = self.kinematics[side]
        theta = kin.to_dh(q_arm)
        jac = ur_jacobian(theta, kin.dh)
        rot = kin.base_from_dh[:3, :3]
        angular = rot @ jac[:, 3:]
        # r: flange origin → tool origin in the torso frame, R_tool R_Bᵀ t_B
        tool = kin.fk(q_arm)
        r = tool[:, :3, :3] @ (kin.flange_to_tool[:3, :3].T @ kin.flange_to_tool[:3, 3])
        linear = rot @ jac[:, :3] - np.cross(r[:, None, :],
                                             np.swapaxes(angular, 1, 2)).swapaxes(1, 2)
        out = np.concatenate([linear, angular], axis=1)
        return out * kin.joint_sign

    # -- live samples ----------------------------------------------------------------------------
    def map_sample(self, wrist: Mapping[str, Any], hand_rotation: Mapping[str, Any],
                   q_previous: Any = None) -> SampleMapping:
        """Map one pair of wrist poses, continuing from the previous joint values.

        The IK of each arm keeps the branch of :class:`MappingParams` and
        takes the 2π-equivalent nearest ``q_previous`` (or raises
        :class:`~hdrrt_ros.robot.ur_arm.JointLimitError` when that one is
        beyond a joint limit: never a 2π jump); an unreachable
        sample is flagged and gets the previous q (``'hold'``) or its
        refinement (``'refine'``), exactly as in :meth:`map_motion`.

        With ``q_previous`` the common case (reachable, wrist not singular)
        goes through :class:`~hdrrt_ros.robot.ur_kinematics.BranchIk`: the followed
        branch's closed form in plain floats, ~0.1 ms per pair instead of
        ~2 ms for the batch IK of :meth:`UrKinematics.solve_trajectory` on one
        sample; every other case (first sample, unreachable, singular wrist,
        non-finite input) takes the batch path, so q, flags and error
        messages are those of :meth:`map_motion`.

        Parameters
        ----------
        wrist : mapping 'left'/'right' → array-like of shape (3,)
            Wrist positions in the thorax frame [m].
        hand_rotation : mapping 'left'/'right' → array-like of shape (3, 3)
            Hand orientations in the thorax frame.
        q_previous : array-like of shape (12,), optional
            The previous mapped configuration; None for the first sample.

        Returns
        -------
        SampleMapping
        """
        previous = None
        if q_previous is not None:
            previous = np.asarray(q_previous, dtype=float)
            if previous.shape != (12,) or not np.all(np.isfinite(previous)):
                raise MappingError(f'q_previous: expected 12 finite joint values, got shape '
                                   f'{previous.shape}')
        lean = self._lean_sides()
        q = np.empty(12)
        reachable, res_pos, res_rot = {}, {}, {}
        q_prev = None if previous is None else previous.tolist()
        for i, side in enumerate(SIDES):
            try:
                w = np.asarray(wrist[side], dtype=float).reshape(1, 3)
                R = np.asarray(hand_rotation[side], dtype=float).reshape(1, 3, 3)
            except (KeyError, TypeError, ValueError) as err:
                raise MappingError(f'{side} arm: expected a wrist (3,) and a hand rotation '
                                   f'(3, 3) ({err})') from err
            solved = None
            if q_prev is not None:
                solved = _lean_map_side(lean[side], w[0].tolist(), R[0].tolist(),
                                        q_prev[6 * i:6 * i + 6])
            if solved is not None:
                q[6 * i:6 * i + 6], res_pos[side], res_rot[side] = solved
                reachable[side] = True
                continue
            T = self.targets(side, w, R)
            seed = None if previous is None else previous[6 * i:6 * i + 6]
            traj = self.kinematics[side].solve_trajectory(
                T, branch=self._branch[side], q_seed=seed, unreachable=self.params.unreachable)
            q[6 * i:6 * i + 6] = traj.q[0]
            reachable[side] = bool(traj.reachable[0])
            res_pos[side] = float(traj.residual_pos_m[0])
            res_rot[side] = float(traj.residual_rot_rad[0])
        return SampleMapping(q=q, reachable=MappingProxyType(reachable),
                             residual_pos_m=MappingProxyType(res_pos),
                             residual_rot_rad=MappingProxyType(res_rot))

    def _lean_sides(self) -> dict[str, _LeanSide]:
        """Return (building once) the plain-float constants of :meth:`map_sample`'s fast path."""
        lean = self.__dict__.get('_lean')
        if lean is None:
            lean = {s: _LeanSide(BranchIk(self.kinematics[s], self._branch[s]),
                                 self._hand_to_tool[s].tolist(),
                                 [float(v) for v in self.robot_shoulder[s]],
                                 [float(v) for v in self.calibration.shoulder[s]],
                                 float(self.scale)) for s in SIDES}
            self._lean = lean
        return lean


class _LeanSide(NamedTuple):
    """Constants of one arm for :func:`_lean_map_side` (plain floats)."""

    ik: BranchIk
    hand_to_tool: list
    robot_shoulder: list
    human_shoulder: list
    scale: float


def _lean_map_side(lean: _LeanSide, wrist: list, hand: list, q_previous: list
                   ) -> tuple[list, float, float] | None:
    """Map one arm's sample on the fast path; None when the batch path must decide.

    Tool target as in :meth:`Mapper.targets`: p = S^robot + σ (w − S^human),
    R = R^hand R^alignᵀ R^off (``hand_to_tool`` holds R^alignᵀ R^off); then
    :meth:`BranchIk.solve` nearest ``q_previous``.
    """
    off = lean.hand_to_tool
    R = [[h[0] * off[0][j] + h[1] * off[1][j] + h[2] * off[2][j] for j in range(3)]
         for h in hand]
    s = lean.scale
    p = [o + s * (w - c) for o, w, c in zip(lean.robot_shoulder, wrist, lean.human_shoulder)]
    return lean.ik.solve(R, p, q_previous)


def map_motion(motion: ArmMotion, robot: DualArmRobot, calibration: Calibration | None = None,
               params: MappingParams | None = None, *,
               segment: Sequence[int] | None = None) -> MappedMotion:
    """Map a trial onto the robot: :meth:`Mapper.map_motion`.

    Parameters
    ----------
    motion : ArmMotion
        The trial.
    robot : DualArmRobot
        The robot.
    calibration : Calibration, optional
        The operator's calibration; by default the shipped calibration of the
        trial's subject (:func:`default_calibration`).
    params : MappingParams, optional
        Mapping parameters (defaults as in ``config/mapping.yaml``).
    segment : (int, int), optional
        First and last sample to map (inclusive).

    Raises
    ------
    CalibrationError
        Without ``calibration``, when the trial's subject has no shipped calibration.
    """
    calibration = calibration if calibration is not None else default_calibration(motion)
    return Mapper(robot, calibration, params).map_motion(motion, segment)


def default_calibration(motion: ArmMotion) -> Calibration:
    """Return the shipped calibration of the trial's operator (hand alignment included).

    :func:`~hdrrt_ros.capture.calibration.load_operator_calibration` of
    ``motion.subject``. The shipped hand-to-tool offsets are given in the
    anatomical hand frame, so a calibration without the operator's hand
    alignment would place the tool elsewhere: there is no silent fallback to
    one measured on the trial (pass ``Calibration.from_motion(motion)``
    explicitly for that).

    Raises
    ------
    CalibrationError
        When the trial has no subject id or its subject has no calibration file.
    """
    if motion.subject is None:
        raise CalibrationError(f'{motion.source}: the trial has no <subject>_<take> id; pass '
                               'the operator calibration')
    return load_operator_calibration(motion.subject)


def survey_branches(motion: ArmMotion, robot: DualArmRobot,
                    calibration: Calibration | None = None,
                    params: MappingParams | None = None, *,
                    segment: Sequence[int] | None = None) -> dict[str, dict[str, SideReport]]:
    """Map a trial on each of the eight IK branches (both arms at once) and report each.

    The basis of the branch choice: the anthropomorphism criterion (elbow
    angle) and the bars of every branch, with the same offsets and scale.

    Parameters
    ----------
    motion, robot, calibration, params, segment
        As for :func:`map_motion`.

    Returns
    -------
    dict
        ``result[side][branch name]`` is the :class:`SideReport` of that arm
        on that branch.
    """
    params = params or MappingParams()
    calibration = calibration if calibration is not None else default_calibration(motion)
    out: dict[str, dict[str, SideReport]] = {s: {} for s in SIDES}
    for name in BRANCH_NAMES:
        mapper = Mapper(robot, calibration, replace(params, left_branch=name, right_branch=name))
        mapped = mapper.map_motion(motion, segment)
        for side in SIDES:
            out[side][name] = mapped.report.sides[side]
    return out

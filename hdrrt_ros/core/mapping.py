r"""Human → robot mapping: wrist poses of a person onto the dual-UR5 robot (Sec. III-A of [1]).

The paper maps the operator's wrist poses, measured in the thorax frame, onto
the two arms of the robot by inverse kinematics, choosing among the IK
solutions by an anthropomorphism criterion. This module does that for an
:class:`~hdrrt_ros.core.mocap.ArmMotion` (or sample by sample, for a live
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
   centre; it is also the DH origin o_1 of :mod:`hdrrt_ros.core.ik`.
3. **Hand-to-tool offset.** R^off_s is a constant rotation (URDF ``rpy``
   per side, :class:`MappingParams`). Its choice decides where the wrist
   singularity of the UR5 lies: sin θ_5 = 0 when the tool z axis lines up
   with the shoulder-lift axis. The shipped offsets keep |sin θ_5| ≥ 0.25
   (the tool axis at least 14° from the lift axis) on both arms over all the
   shipped CMU data (issue 3, fact (c)).
4. **IK.** :meth:`hdrrt_ros.core.ik.UrKinematics.solve_trajectory`: the
   closed-form UR5 solutions of ONE branch per arm for every trial
   (demonstrations and free movements alike), each sample taking the
   2π-equivalent nearest the previous one (joint range ±2π). Samples without
   an exact solution are flagged and counted (``reachable``), never silently
   replaced: they hold the previous q (or its damped-least-squares refinement
   with ``unreachable = 'refine'``) and keep their residuals.
5. **Report** (:class:`MappingReport`): per trial and arm, the samples within
   ``position_tolerance_m`` / ``rotation_tolerance_rad`` of the scaled wrist
   pose (residuals from pinocchio's forward kinematics of the mapped joints),
   unreachable samples, IK branch switches, the continuity bar of issue 3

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

Branch choice
-------------
The branch is chosen once, by the anthropomorphism criterion: the robot
elbow where the human elbow is. Over the 18 shipped trials
(``mapping_report --branches``, same offsets for every branch), the
*elbow-down* branches (``shoulder+ elbow-`` and ``shoulder- elbow+``) keep the
robot's upper arm 12–29° (mean) from the human's, the elbow hanging down and
out like the person's, the *elbow-up* ones (``shoulder+ elbow+``,
``shoulder- elbow-``) 49–65°. Among the four elbow-down branches,
``shoulder+ elbow- wrist+`` (the default for both arms) is the only one with
an exact solution for every sample and it has the fewest continuity-bar
violations (51 left, 79 right, worst ratio 2.05; ``shoulder- elbow+ wrist-``:
116 and 136, worst 5.6); the two with the smallest elbow angles
(``shoulder+ elbow- wrist-``, 22° and 16°; ``shoulder- elbow+ wrist+``, 22° and
12°) leave 54–653 samples unreachable and jump (worst ratios 10–19). The
ranking holds with offsets re-optimised for the other branches (violations
``shoulder- elbow+ wrist-``: 95 left, 86 right; ``shoulder+ elbow- wrist-``: 96
left; ``shoulder- elbow+ wrist+``: 214 right; against 46 and 69 for the
default without the wrist-margin constraint of item 3).

Results on the shipped data
---------------------------
Every sample of the 18 trials is mapped within 1 mm / 0.5° (residuals below
1e-12 m and rad), with no unreachable sample and no branch switch. The
continuity bar holds on all but 2 of the 1 840 steps of the five approach
phases (both arms), 7 of the 11 166 steps of the whole demonstrations and 88
of the 12 486 of the free movements: smooth kinematic gains above c = 2, not
jumps (worst step 2.05 times its bar, against more than 50 for a singular
crossing). Every step of every trial, those above the bar included, equals the
arm's first-order response J(q̄)⁻¹ Δx to the target motion within 0.6 %
(``kinematic_step_error``; a singular crossing deviates by 40 %): the mapping
causes no discontinuity, the misses are the arm's own Jacobian gains. They
come from the geometry of any arm with an elbow: a radial hand motion at
extension x = ρ/L turns the elbow by L ρ / (l_1 l_2 sin θ_elbow) times ‖Δw‖ /
L, 4.7 for the human arm itself at x = 0.9, and a hand moving close to the
shoulder-pan axis turns the pan joint faster than 2 ‖Δw‖ / L. The mount of
``config/robot/dual_ur5.yaml`` is kept: only the pan-axis direction changes
the mapping (the mount position does not, targets are relative to the shoulder
point; ``pan_roll`` only offsets θ_1), and none of 58 directions over the
sphere nor 16 within 24° of the shipped one (offsets re-optimised for each)
had fewer violations.

Per-subject hand alignment (prototype, off by default)
------------------------------------------------------
The CMU hand frames sit differently on the hands of subjects 62 and 79: the
mean forearm direction in the hand frame is 86° (left) and 53° (right) apart,
5–13° (median) spread within a subject, and nearly all of it is a turn about
the elbow flexion axis (after the minimal forearm rotation the flexion axes
agree within 7.6° and 0.8°). :attr:`Calibration.hand_alignment` (identity by
default) maps a subject's hand frame onto a reference one,
R = R^hand R^alignᵀ R^off; :func:`hand_alignment` computes it. With subject
79 aligned onto 62 (``'forearm'``) and offsets re-chosen by the rule of item 3
(tool axis (−0.940, 0.186, −0.286) left, (0.013, −0.113, 0.993) right in the
reference hand frame), every bar still holds on the 18 trials (all samples
within tolerance, no unreachable sample, branch switch or discontinuous step;
26 and 93 continuity-bar violations, worst 1.79 times the bar,
|sin θ_5| ≥ 0.51 and 0.25) and 36–100 % of each task trial lies inside the
free-movement box (22–70 % without). The shipped offsets, bags and cells do
not use it.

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
import yaml

from .errors import HdrrtError, InvalidParameterError
from .ik import (Branch, BranchIk, BRANCHES, IkTrajectory, pose_error, ur_jacobian,
                 UrKinematics)
from .mocap import ArmMotion, SIDES
from .params import param, ParamsBase
from .robot import (ARM_JOINTS, DualArmRobot, find_share_file, load_yaml_file, matrix_to_rpy,
                    rpy_to_matrix)

__all__ = [
    'BRANCH_NAMES',
    'Calibration',
    'CalibrationError',
    'MappedMotion',
    'Mapper',
    'MappingError',
    'MappingParams',
    'MappingReport',
    'SampleMapping',
    'SideReport',
    'UR5_REACH_M',
    'continuity_bar',
    'hand_alignment',
    'hand_frame_directions',
    'HandDirections',
    'load_mapping_params',
    'map_motion',
    'rotation_steps',
    'survey_branches',
]

_LOG = logging.getLogger(__name__)

#: Reach of the UR5 from the data sheet [m].
UR5_REACH_M = 0.85
#: The eight IK branches by name, in the row order of :data:`hdrrt_ros.core.ik.BRANCHES`.
BRANCH_NAMES: tuple[str, ...] = tuple(str(b) for b in BRANCHES)
CALIBRATION_FORMAT = 1
_MAX_YAML_BYTES = 1024 * 1024
#: Plausible human segment lengths [m] (adults and children).
_LENGTH_RANGE_M = (0.05, 1.0)


class MappingError(HdrrtError, ValueError):
    """The input of the human → robot mapping is malformed or inconsistent."""


class CalibrationError(MappingError):
    """A subject calibration (YAML file or measured motion) is missing or has a bad field."""


# --------------------------------------------------------------------------------------------
# Calibration
# --------------------------------------------------------------------------------------------

def _frozen(a: Any) -> np.ndarray:
    out = np.array(a, dtype=float)
    out.setflags(write=False)
    return out


@dataclass(frozen=True, eq=False)
class Calibration:
    """Per-subject human measurements that the mapping needs.

    Attributes
    ----------
    shoulder : mapping 'left'/'right' → ndarray of shape (3,)
        Shoulder centres in the thorax frame (REP-103: x forward, y left,
        z up; origin midway between the shoulders) [m].
    upper_arm_m, forearm_m : mapping 'left'/'right' → float
        Shoulder → elbow and elbow → wrist lengths [m].
    subject : str or None
        Subject id (e.g. ``'62'``).
    source : str
        Where the numbers come from (a BVH file, a measurement session).
    hand_alignment : mapping 'left'/'right' → ndarray of shape (3, 3), optional
        Per-subject hand-frame alignment R^align_s (identity when omitted):
        the coordinates, in the *reference* hand frame, of a vector given in
        this subject's hand frame. The mapping uses the aligned hand
        orientation R^hand R^alignᵀ (:meth:`Mapper.targets`), so that subjects
        whose motion-capture hand frames sit differently on the hand (the CMU
        subjects 62 and 79, issue 3) share one hand-to-tool offset;
        :func:`hand_alignment` computes it. YAML: ``hand_alignment_rpy``
        (URDF roll, pitch, yaw, R = Rz Ry Rx) per side, optional.
    """

    shoulder: Mapping[str, np.ndarray]
    upper_arm_m: Mapping[str, float]
    forearm_m: Mapping[str, float]
    subject: str | None = None
    source: str = ''
    hand_alignment: Mapping[str, np.ndarray] | None = None

    def __post_init__(self) -> None:
        where = f'calibration{" of subject " + self.subject if self.subject else ""}'
        shoulder, upper, fore = {}, {}, {}
        for side in SIDES:
            for name, table in (('shoulder', self.shoulder), ('upper_arm_m', self.upper_arm_m),
                                ('forearm_m', self.forearm_m)):
                if not isinstance(table, Mapping) or side not in table:
                    raise CalibrationError(f'{where}: {side}.{name} is missing')
            shoulder[side] = _vector3(self.shoulder[side], f'{where}: {side}.shoulder')
            upper[side] = _length(self.upper_arm_m[side], f'{where}: {side}.upper_arm_m')
            fore[side] = _length(self.forearm_m[side], f'{where}: {side}.forearm_m')
        if not shoulder['left'][1] > shoulder['right'][1]:
            raise CalibrationError(
                f'{where}: left.shoulder y = {shoulder["left"][1]:.4f} m is not left of '
                f'right.shoulder y = {shoulder["right"][1]:.4f} m; the thorax frame has y to '
                'the subject\'s left (REP-103): are the sides swapped?')
        align = {}
        for side in SIDES:
            value = None if self.hand_alignment is None else self.hand_alignment.get(side)
            align[side] = _frozen(np.eye(3)) if value is None else _rotation(
                value, f'{where}: {side}.hand_alignment')
        object.__setattr__(self, 'shoulder', MappingProxyType(shoulder))
        object.__setattr__(self, 'upper_arm_m', MappingProxyType(upper))
        object.__setattr__(self, 'forearm_m', MappingProxyType(fore))
        object.__setattr__(self, 'hand_alignment', MappingProxyType(align))

    @property
    def has_hand_alignment(self) -> bool:
        """Tell whether any side has a hand alignment other than the identity."""
        return any(not np.allclose(self.hand_alignment[s], np.eye(3), rtol=0.0, atol=1e-12)
                   for s in SIDES)

    def with_hand_alignment(self, hand_alignment: Mapping[str, Any] | None) -> 'Calibration':
        """Return a copy with another hand alignment (None: identity on both sides)."""
        return replace(self, hand_alignment=hand_alignment)

    @property
    def arm_length_m(self) -> Mapping[str, float]:
        """Return upper arm + forearm of each side [m]."""
        return MappingProxyType({s: self.upper_arm_m[s] + self.forearm_m[s] for s in SIDES})

    @property
    def mean_arm_length_m(self) -> float:
        """Return the mean arm length of both sides, L_human of the scale rule [m]."""
        return 0.5 * (self.arm_length_m['left'] + self.arm_length_m['right'])

    @classmethod
    def from_motion(cls, motion: ArmMotion) -> 'Calibration':
        """Measure a calibration on a trial: mean shoulder positions and segment lengths.

        The shoulders are averaged over the unfiltered samples (they are
        fixed in the thorax frame of the CMU data: the clavicle joints carry
        no channels) and the lengths are :attr:`ArmMotion.lengths`.
        """
        try:
            shoulder = {s: np.mean(motion.raw[s].shoulder, axis=0) for s in SIDES}
            upper = {s: motion.lengths[s].upper_arm_m for s in SIDES}
            fore = {s: motion.lengths[s].forearm_m for s in SIDES}
        except (AttributeError, KeyError, TypeError) as err:
            raise CalibrationError(f'{getattr(motion, "source", motion)!r}: not an ArmMotion '
                                   f'with both arms ({err})') from err
        return cls(shoulder=shoulder, upper_arm_m=upper, forearm_m=fore,
                   subject=motion.subject, source=str(motion.source))

    # The YAML layout (format_version 1): hand_alignment_rpy is optional per side and is
    # written only when the alignment is not the identity, so calibrations without one are
    # byte-identical to those written before it existed.

    def to_mapping(self) -> dict:
        """Return the calibration as plain YAML-ready data (format of :meth:`from_yaml`)."""
        out: dict[str, Any] = {'format_version': CALIBRATION_FORMAT,
                               'subject': self.subject, 'source': self.source,
                               'frame': 'thorax (REP-103: x forward, y left, z up; origin midway '
                                        'between the shoulder centres) [m]'}
        for side in SIDES:
            out[side] = {'shoulder': [float(v) for v in self.shoulder[side]],
                         'upper_arm_m': float(self.upper_arm_m[side]),
                         'forearm_m': float(self.forearm_m[side])}
            if self.has_hand_alignment:
                out[side]['hand_alignment_rpy'] = [
                    float(v) for v in matrix_to_rpy(self.hand_alignment[side])]
        return out

    def to_yaml(self, path: str | Path | None = None) -> str:
        """Return the calibration as YAML text, also written to ``path`` if given."""
        text = ('# hdrrt_ros subject calibration (human -> robot mapping, Sec. III-A of [1])\n'
                + yaml.safe_dump(self.to_mapping(), sort_keys=False, default_flow_style=None))
        if path is not None:
            try:
                Path(path).write_text(text, encoding='utf-8')
            except OSError as err:
                raise CalibrationError(f'{path}: cannot write ({err.strerror})') from err
        return text

    @classmethod
    def from_mapping(cls, data: Any, where: str = 'calibration') -> 'Calibration':
        """Build a calibration from YAML data; errors name ``where`` and the field.

        Expected keys: ``format_version: 1``, ``left`` and ``right`` each with
        ``shoulder: [x, y, z]`` [m] (thorax frame), ``upper_arm_m`` and
        ``forearm_m`` [m] and optionally ``hand_alignment_rpy: [roll, pitch,
        yaw]`` [rad] (:attr:`hand_alignment`, identity when absent); optional
        ``subject``, ``source`` and ``frame`` (text, ignored).
        """
        if not isinstance(data, Mapping):
            raise CalibrationError(f'{where}: expected a mapping with left and right, got '
                                   f'{type(data).__name__}')
        version = data.get('format_version')
        if version != CALIBRATION_FORMAT:
            raise CalibrationError(f'{where}: format_version: expected {CALIBRATION_FORMAT}, '
                                   f'got {version!r}')
        unknown = sorted(set(data) - {'format_version', 'subject', 'source', 'frame', *SIDES})
        if unknown:
            raise CalibrationError(f'{where}: unknown key(s) {unknown}; expected format_version, '
                                   'subject, source, frame, left, right')
        shoulder, upper, fore, align = {}, {}, {}, {}
        for side in SIDES:
            node = data.get(side)
            if not isinstance(node, Mapping):
                raise CalibrationError(f'{where}: {side}: expected a mapping with shoulder, '
                                       f'upper_arm_m and forearm_m, got {node!r}')
            extra = sorted(set(node) - {'shoulder', 'upper_arm_m', 'forearm_m',
                                        'hand_alignment_rpy'})
            if extra:
                raise CalibrationError(f'{where}: {side}: unknown key(s) {extra}; expected '
                                       'shoulder, upper_arm_m, forearm_m and optionally '
                                       'hand_alignment_rpy')
            if 'hand_alignment_rpy' in node:
                align[side] = rpy_to_matrix(_angles3(node['hand_alignment_rpy'],
                                                     f'{where}: {side}.hand_alignment_rpy'))
            for key in ('shoulder', 'upper_arm_m', 'forearm_m'):
                if key not in node:
                    raise CalibrationError(f'{where}: {side}.{key} is missing')
            shoulder[side] = _vector3(node['shoulder'], f'{where}: {side}.shoulder')
            upper[side] = _length(node['upper_arm_m'], f'{where}: {side}.upper_arm_m')
            fore[side] = _length(node['forearm_m'], f'{where}: {side}.forearm_m')
        subject = data.get('subject')
        if subject is not None and not isinstance(subject, (str, int)):
            raise CalibrationError(f'{where}: subject: expected a string, got {subject!r}')
        source = data.get('source') or ''
        try:
            return cls(shoulder=shoulder, upper_arm_m=upper, forearm_m=fore,
                       subject=None if subject is None else str(subject), source=str(source),
                       hand_alignment=align or None)
        except CalibrationError as err:
            raise CalibrationError(f'{where}: {err}') from err

    @classmethod
    def from_yaml(cls, path: str | Path) -> 'Calibration':
        """Load a calibration YAML file (the recorder node's ``calibration`` parameter)."""
        data, _ = load_yaml_file(path, error=CalibrationError, max_bytes=_MAX_YAML_BYTES,
                                 what='calibration')
        return cls.from_mapping(data, where=str(path))


def _vector3(value: Any, where: str) -> np.ndarray:
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        v = None
    if v is None or v.shape != (3,) or not np.all(np.isfinite(v)):
        raise CalibrationError(f'{where}: expected three finite numbers [m], got {value!r}')
    return _frozen(v)


def _angles3(value: Any, where: str) -> tuple[float, float, float]:
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        v = None
    if isinstance(value, (str, bytes)) or v is None or v.shape != (3,) \
            or not np.all(np.isfinite(v)):
        raise CalibrationError(f'{where}: expected three finite angles [roll, pitch, yaw] in '
                               f'rad, got {value!r}')
    return float(v[0]), float(v[1]), float(v[2])


def _rotation(value: Any, where: str) -> np.ndarray:
    try:
        R = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        R = None
    if R is None or R.shape != (3, 3) or not np.all(np.isfinite(R)) \
            or not np.allclose(R.T @ R, np.eye(3), rtol=0.0, atol=1e-6) \
            or np.linalg.det(R) <= 0.0:
        raise CalibrationError(f'{where}: expected a 3 x 3 rotation matrix (orthonormal, '
                               f'det +1), got {value!r}')
    return _frozen(R)


def _length(value: Any, where: str) -> float:
    low, high = _LENGTH_RANGE_M
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) \
            or not math.isfinite(value) or not low <= value <= high:
        raise CalibrationError(f'{where}: expected a length in [{low}, {high}] m, got {value!r}')
    return float(value)


# --------------------------------------------------------------------------------------------
# Hand-frame alignment (per subject)
# --------------------------------------------------------------------------------------------

class HandDirections(NamedTuple):
    """Anatomical directions of one arm seen from its hand frame (unit vectors, hand coords).

    Attributes
    ----------
    forearm : ndarray of shape (3,)
        Mean elbow → wrist direction.
    flexion : ndarray of shape (3,)
        Mean elbow flexion axis (upper arm × forearm, normalised) over the
        samples with a bent elbow.
    forearm_spread_deg, flexion_spread_deg : float
        Median angle of the per-sample directions from the mean [deg].
    n_samples, n_bent : int
        Samples used for the forearm and for the flexion axis.
    """

    forearm: np.ndarray
    flexion: np.ndarray
    forearm_spread_deg: float
    flexion_spread_deg: float
    n_samples: int
    n_bent: int


def hand_frame_directions(motions: Sequence[ArmMotion], *, min_elbow_bend_deg: float = 30.0
                          ) -> dict[str, HandDirections]:
    """Measure where the forearm and the elbow flexion axis point in the hand frame.

    Averaged over every (filtered) sample of ``motions``, all of one subject;
    the flexion axis only over samples whose elbow is bent by at least
    ``min_elbow_bend_deg`` (upper arm and forearm that far from aligned).
    For a rigid hand-frame convention the forearm direction is fixed up to
    the person's wrist flexion and deviation, the flexion axis up to the
    forearm's pronation: both means also hold the *mean* wrist posture and
    pronation of the trials.

    Parameters
    ----------
    motions : sequence of ArmMotion
        Trials of one subject.
    min_elbow_bend_deg : float
        Elbow bend [deg] below which a sample's flexion axis is too ill-defined to use.

    Returns
    -------
    dict
        ``'left'``/``'right'`` → :class:`HandDirections`.

    Raises
    ------
    CalibrationError
        No motion, motions of different subjects, or no sample with a bent elbow.
    """
    motions = list(motions)
    if not motions:
        raise CalibrationError('hand_frame_directions: expected at least one ArmMotion')
    subjects = sorted({str(getattr(m, 'subject', None)) for m in motions})
    if len(subjects) != 1:
        raise CalibrationError(f'hand_frame_directions: motions of subjects {subjects}; a hand '
                               'alignment is per subject, pass the trials of one subject')
    if not 0.0 <= min_elbow_bend_deg < 180.0:
        raise CalibrationError(f'hand_frame_directions: min_elbow_bend_deg='
                               f'{min_elbow_bend_deg!r}: expected a value in [0, 180) deg')
    out = {}
    for side in SIDES:
        fore, flex = [], []
        for m in motions:
            try:
                arm = m.arms[side]
                hand = np.asarray(arm.hand_rotation, dtype=float)
                upper = np.asarray(arm.elbow, dtype=float) - np.asarray(arm.shoulder, dtype=float)
                lower = np.asarray(arm.wrist, dtype=float) - np.asarray(arm.elbow, dtype=float)
            except (AttributeError, KeyError, TypeError) as err:
                raise CalibrationError(f'{getattr(m, "trial", m)!r}: not an ArmMotion with both '
                                       f'arms ({err})') from err
            good = np.all(np.isfinite(upper), axis=1) & np.all(np.isfinite(lower), axis=1) \
                & np.all(np.isfinite(hand), axis=(1, 2)) \
                & (np.linalg.norm(upper, axis=1) > 0.0) & (np.linalg.norm(lower, axis=1) > 0.0)
            u, f, hand = _unit(upper[good]), _unit(lower[good]), hand[good]
            # thorax-frame directions in hand coordinates: R^handᵀ v
            fore.append(np.einsum('fji,fj->fi', hand, f))
            bend = np.degrees(np.arccos(np.clip(np.einsum('ij,ij->i', u, f), -1.0, 1.0)))
            bent = bend >= max(min_elbow_bend_deg, 1e-3)
            flex.append(np.einsum('fji,fj->fi', hand[bent], _unit(np.cross(u[bent], f[bent]))))
        fore_all, flex_all = np.vstack(fore), np.vstack(flex)
        if len(flex_all) == 0:
            raise CalibrationError(f'subject {subjects[0]}, {side} arm: no sample with the elbow '
                                   f'bent by >= {min_elbow_bend_deg} deg; the flexion axis is '
                                   'undefined')
        mean_fore, mean_flex = _unit(fore_all.mean(axis=0)), _unit(flex_all.mean(axis=0))
        out[side] = HandDirections(
            forearm=_frozen(mean_fore), flexion=_frozen(mean_flex),
            forearm_spread_deg=float(np.median(np.degrees(np.arccos(np.clip(
                fore_all @ mean_fore, -1.0, 1.0))))),
            flexion_spread_deg=float(np.median(np.degrees(np.arccos(np.clip(
                flex_all @ mean_flex, -1.0, 1.0))))),
            n_samples=len(fore_all), n_bent=len(flex_all))
    return out


def _minimal_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Return the smallest rotation taking unit vector a onto unit vector b (Rodrigues)."""
    axis = np.cross(a, b)
    sin, cos = float(np.linalg.norm(axis)), float(np.dot(a, b))
    if sin < 1e-12:
        if cos > 0.0:
            return np.eye(3)
        # half-turn about any axis orthogonal to a
        k = _unit(np.cross(a, np.eye(3)[int(np.argmin(np.abs(a)))]))
        return 2.0 * np.outer(k, k) - np.eye(3)
    k = axis / sin
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    angle = math.atan2(sin, cos)
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * K @ K


def _anatomical_frame(d: HandDirections) -> np.ndarray:
    """Return the frame (columns x = forearm, y = z × x, z = flexion ⟂ forearm) in hand coords."""
    x = d.forearm
    z = _unit(d.flexion - np.dot(d.flexion, x) * x)
    return np.column_stack([x, np.cross(z, x), z])


def hand_alignment(motions: Sequence[ArmMotion], reference: Mapping[str, HandDirections], *,
                   method: str = 'forearm', min_elbow_bend_deg: float = 30.0
                   ) -> dict[str, np.ndarray]:
    r"""Compute a subject's hand alignment R^align onto a reference hand frame.

    With d_s the subject's and d_ref the reference's directions
    (:func:`hand_frame_directions`):

    * ``'forearm'``: the smallest rotation with R^align f_s = f_ref (f the
      mean forearm direction). Two degrees of freedom: it absorbs the
      difference of the hand frames' tilt to the forearm (for the CMU
      subjects 75–86° left, 53° right) and of the trials' mean wrist
      flexion/deviation, and leaves the twist about the forearm as the frames
      have it.
    * ``'anatomical'``: the rotation taking the subject's anatomical frame
      A_s = (f, n⟂ × f, n⟂) (n⟂ the mean flexion axis made orthogonal to f)
      onto the reference's, R^align = A_ref A_sᵀ. Three degrees of freedom:
      it also absorbs the difference of the trials' *mean pronation*, which is
      a property of the tasks, not of the frames.

    Parameters
    ----------
    motions : sequence of ArmMotion
        Trials of the subject to align.
    reference : mapping 'left'/'right' → HandDirections
        The reference hand frame's directions: another subject's
        :func:`hand_frame_directions`, or a canonical frame.
    method : {'forearm', 'anatomical'}
        Which directions are aligned (above).
    min_elbow_bend_deg : float
        As for :func:`hand_frame_directions`.

    Returns
    -------
    dict
        ``'left'``/``'right'`` → R^align_s, shape (3, 3): pass it as
        :attr:`Calibration.hand_alignment`.
    """
    if method not in ('forearm', 'anatomical'):
        raise CalibrationError(f'hand_alignment: method={method!r}: expected \'forearm\' or '
                               '\'anatomical\'')
    for side in SIDES:
        if not isinstance(reference, Mapping) or not isinstance(reference.get(side),
                                                                HandDirections):
            raise CalibrationError(f'hand_alignment: reference.{side}: expected HandDirections '
                                   '(from hand_frame_directions)')
    own = hand_frame_directions(motions, min_elbow_bend_deg=min_elbow_bend_deg)
    out = {}
    for side in SIDES:
        ref = reference[side]
        if method == 'forearm':
            out[side] = _minimal_rotation(own[side].forearm, ref.forearm)
        else:
            out[side] = _anatomical_frame(ref) @ _anatomical_frame(own[side]).T
    return out


# --------------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------------

def _rpy_field(default: tuple[float, float, float], side: str) -> Any:
    return param(default, None, None,
                 f'rotation of the {side} tool (tool0) frame in the hand frame, URDF roll, pitch, '
                 'yaw: R_tool = R_hand Rz(yaw) Ry(pitch) Rx(roll) [rad]')


@dataclass(frozen=True)
class MappingParams(ParamsBase):
    """Parameters of the human → robot mapping (Sec. III-A of [1]; defaults: issue 3).

    The hand-to-tool offsets put the tool z axis, in the CMU hand
    (``FingerBase``) frame, along (0.297, 0.095, 0.950) on the left and
    (0.440, 0.006, 0.898) on the right: on the shipped data and branch,
    the directions with the fewest continuity-bar violations among those that
    keep |sin θ_5| ≥ 0.25, i.e. the tool axis at least 14° from the
    shoulder-lift axis (wrist singularity). The margin costs 5 (left) and 10
    (right) violations over the 18 trials; without it the best offsets reach
    |sin θ_5| = 0.18 and 0.07.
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
    left_hand_to_tool_rpy: tuple = _rpy_field((-0.0996, 0.3016, -0.0151), 'left')
    right_hand_to_tool_rpy: tuple = _rpy_field((-0.0066, 0.4555, -0.0015), 'right')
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
    path = Path(path) if path is not None else find_share_file('config/mapping.yaml')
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


# --------------------------------------------------------------------------------------------
# Continuity bar and small helpers
# --------------------------------------------------------------------------------------------

def rotation_steps(rotations: np.ndarray) -> np.ndarray:
    """Return the angle [rad] of each step R_{k−1}ᵀ R_k of a rotation sequence (F − 1,)."""
    relative = np.einsum('fji,fjk->fik', rotations[:-1], rotations[1:])
    cos = 0.5 * (np.trace(relative, axis1=1, axis2=2) - 1.0)
    sin = 0.5 * np.linalg.norm(np.stack([relative[:, 2, 1] - relative[:, 1, 2],
                                         relative[:, 0, 2] - relative[:, 2, 0],
                                         relative[:, 1, 0] - relative[:, 0, 1]], axis=1), axis=1)
    return np.arctan2(sin, cos)


def continuity_bar(hand_rotation: np.ndarray, wrist: np.ndarray, arm_length_m: float, *,
                   factor: float = 2.0, slack_rad: float = 1e-3) -> np.ndarray:
    r"""Return the largest joint step allowed at each step by the continuity bar of issue 3.

    .. math::

        b_k = c \max(Δφ_k,\; ‖w_k − w_{k−1}‖ / L) + ε,

    with Δφ_k the rotation angle between the hand orientations k−1 and k.
    The mapping is continuous at step k when max_j |θ_{k,j} − θ_{k−1,j}| ≤ b_k.

    Parameters
    ----------
    hand_rotation : ndarray of shape (F, 3, 3)
        Human hand orientations.
    wrist : ndarray of shape (F, 3)
        Human wrist positions [m].
    arm_length_m : float
        L, the human arm length (upper arm + forearm) [m].
    factor, slack_rad : float
        c and ε [rad].

    Returns
    -------
    ndarray of shape (F − 1,)
        b_k for k = 1 … F − 1 [rad].
    """
    displacement = np.linalg.norm(np.diff(wrist, axis=0), axis=1) / arm_length_m
    return factor * np.maximum(rotation_steps(hand_rotation), displacement) + slack_rad


def _log3(rotations: np.ndarray) -> np.ndarray:
    """Return the rotation vectors of rotation matrices (…, 3, 3) → (…, 3), angles < π."""
    axis = np.stack([rotations[..., 2, 1] - rotations[..., 1, 2],
                     rotations[..., 0, 2] - rotations[..., 2, 0],
                     rotations[..., 1, 0] - rotations[..., 0, 1]], axis=-1)
    sin = 0.5 * np.linalg.norm(axis, axis=-1)
    cos = 0.5 * (np.trace(rotations, axis1=-2, axis2=-1) - 1.0)
    angle = np.arctan2(sin, cos)
    factor = np.where(sin > 1e-12, 0.5 * angle / np.where(sin > 1e-12, sin, 1.0), 0.5)
    return factor[..., None] * axis


def _unit(v: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(norm > 0.0, norm, 1.0)


# --------------------------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SideReport:
    """Bars of one arm over one mapped trial (module docstring, item 5).

    Attributes
    ----------
    side : str
    branch : str
        The IK branch followed.
    n_samples : int
    within_tolerance : int
        Samples whose FK is within the position and rotation tolerances of the
        target (reachable ones only).
    misses : tuple of int
        The other samples (indices into the mapped samples): every miss.
    unreachable : int
        Samples without an exact IK solution on the branch.
    max_position_residual_m, max_rotation_residual_rad : float
        Largest residuals over the trial.
    branch_switches : int
        Consecutive samples whose branch labels (of the mapped q) differ.
    continuity_violations : int
        Steps with max_j |Δθ_j| above the continuity bar.
    continuity_worst_ratio : float
        max_k of max_j |Δθ_{k,j}| / b_k (≤ 1 when the bar is met).
    continuity_worst_step : int
        k of that ratio (the step from sample k − 1 to k).
    kinematic_step_error : float
        max_k ‖Δθ_k − J(q̄_k)⁻¹ Δx_k‖_∞ / max(‖Δθ_k‖_∞, 10⁻⁶): how far the worst
        step is from the arm's first-order response to the target motion Δx_k
        (translation and rotation vector between targets k − 1 and k; J the
        tool Jacobian at the midpoint q̄_k). Small (≈ 10⁻³ on the shipped
        data) when every step is a continuous motion of the IK solution; near
        1 for a jump (a branch flip or a singularity crossing).
    discontinuous_steps : int
        Steps whose deviation exceeds ``kinematic_step_tolerance``: jumps of
        the mapping, whatever the bar says.
    elbow_angle_mean_deg, elbow_angle_max_deg : float
        Angle between the robot's shoulder → elbow direction (frames
        ``shoulder_link`` → ``forearm_link``) and the human's [deg].
    max_joint_speed_rad_s : float
        Largest |Δθ_j| / Δt over the trial [rad/s].
    max_speed_joint : str
        The joint where it occurs.
    slowdown_factor : float
        max(1, max_j max_k |θ̇_{k,j}| / θ̇_max,j): the time scaling that brings
        every joint within its speed limit.
    min_abs_sin_wrist, min_abs_sin_elbow : float
        Smallest |sin θ_5| (wrist singularity at 0) and |sin θ_3| (stretched
        or folded elbow at 0) over the trial: the singularity margins.
    """

    side: str
    branch: str
    n_samples: int
    within_tolerance: int
    misses: tuple
    unreachable: int
    max_position_residual_m: float
    max_rotation_residual_rad: float
    branch_switches: int
    continuity_violations: int
    continuity_worst_ratio: float
    continuity_worst_step: int
    kinematic_step_error: float
    discontinuous_steps: int
    elbow_angle_mean_deg: float
    elbow_angle_max_deg: float
    max_joint_speed_rad_s: float
    max_speed_joint: str
    slowdown_factor: float
    min_abs_sin_wrist: float
    min_abs_sin_elbow: float

    @property
    def within_fraction(self) -> float:
        """Return the fraction of samples within tolerance."""
        return self.within_tolerance / self.n_samples if self.n_samples else 1.0

    def meets(self, min_fraction: float = 1.0) -> bool:
        """Tell whether this arm meets the bars: accuracy, no branch switch, continuity."""
        return (self.within_fraction >= min_fraction and self.branch_switches == 0
                and self.continuity_violations == 0)

    @property
    def continuous(self) -> bool:
        """Tell whether the mapped motion has no jump: no branch switch, no discontinuous step."""
        return self.branch_switches == 0 and self.discontinuous_steps == 0


@dataclass(frozen=True)
class MappingReport:
    """Bars of one mapped trial, per arm, and the time the mapping took.

    Attributes
    ----------
    trial : str
    segment : (int, int) or None
        First and last sample of ``motion`` mapped (inclusive), None for the
        whole trial.
    n_samples : int
    duration_s : float
        n_samples × frame time [s].
    scale : float
        σ used.
    sides : mapping 'left'/'right' → SideReport
    elapsed_s : float
        Wall-clock time of the mapping (targets, IK, FK, report) [s].
    """

    trial: str
    segment: tuple | None
    n_samples: int
    duration_s: float
    scale: float
    sides: Mapping[str, SideReport]
    elapsed_s: float

    @property
    def realtime_factor(self) -> float:
        """Return duration / elapsed: how many times faster than real time the mapping ran."""
        return self.duration_s / self.elapsed_s if self.elapsed_s > 0 else math.inf

    @property
    def slowdown_factor(self) -> float:
        """Return the slow-down factor of the dual-arm motion (the larger of the two arms)."""
        return max(r.slowdown_factor for r in self.sides.values())

    def meets(self, min_fraction: float = 1.0) -> bool:
        """Tell whether both arms meet the bars (:meth:`SideReport.meets`)."""
        return all(r.meets(min_fraction) for r in self.sides.values())

    def rows(self) -> list[dict]:
        """Return one flat dict per arm (for CSV and markdown tables)."""
        out = []
        for side, r in self.sides.items():
            row = {'trial': self.trial,
                   'segment': '' if self.segment is None else f'{self.segment[0]}-'
                                                              f'{self.segment[1]}',
                   'side': side, 'samples': r.n_samples, 'duration_s': self.duration_s,
                   'scale': self.scale, 'within_pct': 100.0 * r.within_fraction,
                   'misses': len(r.misses), 'unreachable': r.unreachable,
                   'max_pos_residual_mm': 1e3 * r.max_position_residual_m,
                   'max_rot_residual_deg': math.degrees(r.max_rotation_residual_rad),
                   'branch': r.branch, 'branch_switches': r.branch_switches,
                   'continuity_violations': r.continuity_violations,
                   'continuity_worst_ratio': r.continuity_worst_ratio,
                   'kinematic_step_error': r.kinematic_step_error,
                   'discontinuous_steps': r.discontinuous_steps,
                   'elbow_mean_deg': r.elbow_angle_mean_deg,
                   'elbow_max_deg': r.elbow_angle_max_deg,
                   'max_joint_speed_rad_s': r.max_joint_speed_rad_s,
                   'max_speed_joint': r.max_speed_joint, 'slowdown': r.slowdown_factor,
                   'min_abs_sin_wrist': r.min_abs_sin_wrist,
                   'min_abs_sin_elbow': r.min_abs_sin_elbow,
                   'elapsed_ms': 1e3 * self.elapsed_s, 'realtime_x': self.realtime_factor}
            out.append(row)
        return out


@dataclass(frozen=True, eq=False)
class MappedMotion:
    """A trial mapped onto the dual-UR5 robot.

    Attributes
    ----------
    trial, source : str
        From the :class:`~hdrrt_ros.core.mocap.ArmMotion`.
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
        Scale rule, offsets, branches, tolerances (defaults: issue 3).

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
    def map_motion(self, motion: ArmMotion, segment: Sequence[int] | None = None
                   ) -> MappedMotion:
        """Map the filtered arm poses of a trial (or of a segment of it) onto the robot.

        Parameters
        ----------
        motion : ArmMotion
            The trial (thorax frame, filtered poses are used).
        segment : (int, int), optional
            First and last sample (inclusive), e.g. the
            :class:`~hdrrt_ros.core.mocap.ApproachSegment` of a demonstration.

        Returns
        -------
        MappedMotion
        """
        start_time = time.perf_counter()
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
        for side in SIDES:
            arm = motion.arms[side]
            targets[side] = self.targets(side, arm.wrist[window], arm.hand_rotation[window])
            trajectories[side] = self.kinematics[side].solve_trajectory(
                targets[side], branch=self._branch[side], unreachable=self.params.unreachable)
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
        else:
            violations, worst_ratio, worst_step = 0, 0.0, 0
            max_speed, slowdown, speed_joint = 0.0, 1.0, ''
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

        From the DH model of :class:`~hdrrt_ros.core.ik.UrKinematics`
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
        takes the 2π-equivalent nearest ``q_previous``; an unreachable
        sample is flagged and gets the previous q (``'hold'``) or its
        refinement (``'refine'``), exactly as in :meth:`map_motion`.

        With ``q_previous`` the common case (reachable, wrist not singular)
        goes through :class:`~hdrrt_ros.core.ik.BranchIk`: the followed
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
        The subject's calibration; measured on ``motion`` when omitted
        (:meth:`Calibration.from_motion`).
    params : MappingParams, optional
        Mapping parameters (defaults: issue 3, as in ``config/mapping.yaml``).
    segment : (int, int), optional
        First and last sample to map (inclusive).
    """
    calibration = calibration if calibration is not None else Calibration.from_motion(motion)
    return Mapper(robot, calibration, params).map_motion(motion, segment)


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
    calibration = calibration if calibration is not None else Calibration.from_motion(motion)
    out: dict[str, dict[str, SideReport]] = {s: {} for s in SIDES}
    for name in BRANCH_NAMES:
        mapper = Mapper(robot, calibration, replace(params, left_branch=name, right_branch=name))
        mapped = mapper.map_motion(motion, segment)
        for side in SIDES:
            out[side][name] = mapped.report.sides[side]
    return out

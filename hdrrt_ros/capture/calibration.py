r"""Subject calibration of the human → robot mapping (Sec. III-A of [1]).

A :class:`Calibration` holds what the mapping needs of one operator: the
shoulder centres in the thorax frame, the upper-arm and forearm lengths and
the hand-frame alignment R^align that maps this operator's motion-capture
hand frame onto the anatomical hand frame (R = R^hand R^alignᵀ R^off in
:mod:`hdrrt_ros.capture.mapping`). It is stored as YAML (``format_version``
1) in calibration files and in every bag's metadata, and read back with the
same parser.

Per-operator calibration
------------------------
:func:`operator_calibration` computes an operator's calibration from that
operator's own calibration data, never per trial: the mean shoulder centres
and segment lengths, and the hand alignment of :func:`hand_alignment` onto
the *anatomical hand frame*: the frame in which the forearm (elbow → wrist,
the wrist in its mean posture) points along the hand frame's finger axis
(the direction of the finger offset, ±x in the CMU conversion, where the
converter's T-pose puts the forearm). R^align is the smallest rotation taking
the mean forearm direction measured in the hand frame onto the finger axis.
The shipped operators (``config/calibration/subject<id>.yaml``,
:func:`operator_calibration_file`): subject 62 calibrated on 62_22 ("dynamic
calibration"), subject 79 on 79_69 (the shipped data hold no calibration
trial of subject 79). The T-pose frame 0 of the CMU files cannot serve: the
converter writes the same pose and the same hand frames for every subject.
Measured values in ``docs/data.md``.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import logging
import math
from pathlib import Path
from types import MappingProxyType
from typing import Any, Mapping, NamedTuple, Sequence

import numpy as np
import yaml

from ..core.errors import HdrrtError
from ..io.files import load_yaml_file
from ..io.resources import find_share_file
from ..robot.description import matrix_to_rpy, rpy_to_matrix
from ..robot.ur_kinematics import BRANCHES
from .bvh import SIDES
from .mapping_report import _unit
from .motion import ArmMotion

__all__ = ['BRANCH_NAMES', 'Calibration', 'CALIBRATION_FORMAT', 'CalibrationError',
           'hand_alignment', 'hand_frame_directions', 'HandDirections',
           'load_operator_calibration', 'MappingError', 'operator_calibration',
           'operator_calibration_file', 'OPERATOR_CALIBRATION_PATTERN', 'OPERATOR_CALIBRATIONS',
           'UR5_REACH_M']


_LOG = logging.getLogger(__name__)

#: Reach of the UR5 from the data sheet [m].
UR5_REACH_M = 0.85
#: The eight IK branches by name, in the row order of
#: :data:`hdrrt_ros.robot.ur_kinematics.BRANCHES`.
BRANCH_NAMES: tuple[str, ...] = tuple(str(b) for b in BRANCHES)
CALIBRATION_FORMAT = 1
#: The shipped operator calibrations (package share): subject id → file.
OPERATOR_CALIBRATION_PATTERN = 'config/calibration/subject{subject}.yaml'
#: The operators' calibration motions in data/mocap: subject id → trial.
OPERATOR_CALIBRATIONS = MappingProxyType({'62': '62_22', '79': '79_69'})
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
        Per-operator hand-frame alignment R^align_s (identity when omitted):
        the coordinates, in the anatomical hand frame, of a vector given in
        this operator's motion-capture hand frame. The mapping uses the
        aligned hand orientation R^hand R^alignᵀ (:meth:`Mapper.targets`), so
        that operators whose capture hand frames sit differently on the hand
        (the CMU subjects 62 and 79) share one hand-to-tool offset;
        :func:`operator_calibration` computes it. YAML: ``hand_alignment_rpy``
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
                out[side]['hand_alignment_rpy'] = [float(v) for v in self._rpy(side)]
        return out

    def _rpy(self, side: str) -> tuple[float, float, float]:
        """Return the alignment's roll, pitch, yaw: as read from YAML when it gave this matrix.

        rpy → matrix → rpy changes the last bit of the angles; keeping the read
        values makes file → bag → file copies identical.
        """
        read = getattr(self, '_read_rpy', {}).get(side)
        if read is not None and np.array_equal(rpy_to_matrix(read), self.hand_alignment[side]):
            return read
        return tuple(float(v) for v in matrix_to_rpy(self.hand_alignment[side]))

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
            out = cls(shoulder=shoulder, upper_arm_m=upper, forearm_m=fore,
                      subject=None if subject is None else str(subject), source=str(source),
                      hand_alignment=align or None)
        except CalibrationError as err:
            raise CalibrationError(f'{where}: {err}') from err
        object.__setattr__(out, '_read_rpy', MappingProxyType(
            {side: _angles3(data[side]['hand_alignment_rpy'], side) for side in align}))
        return out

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


def hand_alignment(motions: Sequence[ArmMotion],
                   reference: Mapping[str, HandDirections] | None = None, *,
                   method: str = 'forearm', min_elbow_bend_deg: float = 30.0
                   ) -> dict[str, np.ndarray]:
    r"""Compute an operator's hand alignment R^align from the operator's own motions.

    With f_s the operator's mean forearm direction in its hand frame
    (:func:`hand_frame_directions` of ``motions``):

    * ``reference=None`` (the calibration rule, :func:`operator_calibration`):
      the smallest rotation with R^align f_s = a_s, a_s the finger axis of
      the hand frame (:attr:`~hdrrt_ros.capture.motion.ArmPoses.finger_axis`).
      The aligned hand frame is the anatomical one: forearm along the finger
      axis, the twist about the forearm as the capture frame has it. The same
      rule for every operator makes the hand-to-tool offset mean the same
      anatomical placement of the tool for all of them.
    * ``reference`` given (another operator's directions):
      ``'forearm'``: the smallest rotation with R^align f_s = f_ref;
      ``'anatomical'``: R^align = A_ref A_sᵀ with A = (f, n⟂ × f, n⟂), n⟂ the
      mean flexion axis made orthogonal to f (it also absorbs the difference
      of the trials' mean pronation, a property of the tasks, not of the frames).

    Parameters
    ----------
    motions : sequence of ArmMotion
        Calibration motions of one operator.
    reference : mapping 'left'/'right' → HandDirections, optional
        Another operator's directions; None for the anatomical hand frame.
    method : {'forearm', 'anatomical'}
        Which directions are aligned onto a given ``reference``.
    min_elbow_bend_deg : float
        As for :func:`hand_frame_directions`.

    Returns
    -------
    dict
        ``'left'``/``'right'`` → R^align_s, shape (3, 3): pass it as
        :attr:`Calibration.hand_alignment`.

    Raises
    ------
    CalibrationError
        A bad method or reference, motions of several subjects, no bent elbow,
        or motions whose finger axes differ.
    """
    if method not in ('forearm', 'anatomical'):
        raise CalibrationError(f'hand_alignment: method={method!r}: expected \'forearm\' or '
                               '\'anatomical\'')
    if reference is not None:
        for side in SIDES:
            if not isinstance(reference, Mapping) or not isinstance(reference.get(side),
                                                                    HandDirections):
                raise CalibrationError(f'hand_alignment: reference.{side}: expected '
                                       'HandDirections (from hand_frame_directions)')
    elif method != 'forearm':
        raise CalibrationError('hand_alignment: method=\'anatomical\' needs a reference (the '
                               'anatomical hand frame fixes the forearm only)')
    motions = list(motions)
    own = hand_frame_directions(motions, min_elbow_bend_deg=min_elbow_bend_deg)
    out = {}
    for side in SIDES:
        if reference is None:
            axes = {tuple(np.round(np.asarray(m.arms[side].finger_axis, dtype=float), 12))
                    for m in motions}
            if len(axes) != 1:
                raise CalibrationError(f'hand_alignment: the {side} finger axes of the motions '
                                       f'differ ({sorted(axes)})')
            out[side] = _minimal_rotation(own[side].forearm, _unit(np.array(axes.pop())))
        elif method == 'forearm':
            out[side] = _minimal_rotation(own[side].forearm, reference[side].forearm)
        else:
            out[side] = _anatomical_frame(reference[side]) @ _anatomical_frame(own[side]).T
    return out


def operator_calibration(motions: Sequence[ArmMotion], *, min_elbow_bend_deg: float = 30.0,
                         source: str | None = None) -> Calibration:
    """Calibrate an operator on the operator's own calibration motions (module docstring).

    Shoulder centres and segment lengths are the sample-weighted means of
    :meth:`Calibration.from_motion` over ``motions``; the hand alignment is
    :func:`hand_alignment` onto the anatomical hand frame. The result is the
    one calibration of this operator for every trial (bags, mapping, live
    recording).

    Parameters
    ----------
    motions : sequence of ArmMotion
        The operator's calibration data (e.g. CMU 62_22, "dynamic calibration").
    min_elbow_bend_deg : float
        As for :func:`hand_frame_directions`.
    source : str, optional
        Text for :attr:`Calibration.source`; by default the motions' file names.

    Returns
    -------
    Calibration

    Raises
    ------
    CalibrationError
        No motion, motions of several subjects, or a motion without both arms.
    """
    motions = list(motions)
    if not motions:
        raise CalibrationError('operator_calibration: expected at least one calibration motion')
    alignment = hand_alignment(motions, min_elbow_bend_deg=min_elbow_bend_deg)
    each = [Calibration.from_motion(m) for m in motions]
    weights = np.array([m.n_samples for m in motions], dtype=float)
    weights /= weights.sum()

    def mean(values: Sequence[float]) -> float:
        return float(np.dot(weights, values))

    if source is None:
        names = ', '.join(Path(str(m.source)).name for m in motions)
        source = (f'{names} (operator_calibration: mean shoulders and segment lengths; hand '
                  'alignment onto the anatomical hand frame)')
    return Calibration(
        shoulder={s: np.einsum('k,ki->i', weights, np.array([c.shoulder[s] for c in each]))
                  for s in SIDES},
        upper_arm_m={s: mean([c.upper_arm_m[s] for c in each]) for s in SIDES},
        forearm_m={s: mean([c.forearm_m[s] for c in each]) for s in SIDES},
        subject=motions[0].subject, source=source, hand_alignment=alignment)


def operator_calibration_file(subject: str) -> Path:
    """Return the shipped calibration file of an operator (:data:`OPERATOR_CALIBRATION_PATTERN`).

    Raises
    ------
    CalibrationError
        If the operator has none; the message says how to make one.
    """
    relative = OPERATOR_CALIBRATION_PATTERN.format(subject=subject)
    try:
        return find_share_file(relative, CalibrationError)
    except CalibrationError as err:
        raise CalibrationError(
            f'no calibration of operator {subject!r} ({relative}): make one from the '
            f'operator\'s calibration motion with `hdrrt_calibrate <bvh> -o {relative}` '
            f'({err})') from err


def load_operator_calibration(subject: str) -> Calibration:
    """Load the shipped calibration of an operator (:func:`operator_calibration_file`)."""
    return Calibration.from_yaml(operator_calibration_file(subject))

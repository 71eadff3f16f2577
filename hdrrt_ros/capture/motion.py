r"""Human arm motions in the thorax frame, from BVH poses (Sec. III-A of [1]).

:func:`arm_motion` expresses shoulders, elbows, wrists and hand orientations
of a :class:`~hdrrt_ros.capture.bvh.BvhPoses` in the thorax frame (REP-103:
x forward, y left, z up), removes the converter's 180° flips of the hand
orientation by continuity (:func:`remove_hand_flips`) and low-passes
everything with a zero-phase Butterworth filter (:func:`lowpass`,
:func:`lowpass_rotations`).

Thorax frame
------------
Origin at the midpoint of the two shoulder centres (``LeftArm`` and
``RightArm`` joints); axes from the world rotation of the ``Spine1`` joint,
whose +X points to the subject's left, +Y up and +Z forward, so that
x_thorax = +Z_spine1, y_thorax = +X_spine1 and z_thorax = +Y_spine1. The
clavicle joints (``LeftShoulder``, ``RightShoulder``) carry no data in these
files, so the shoulders are fixed in this frame.

Hand orientation
----------------
The world rotation of ``LeftFingerBase``/``RightFingerBase``; its columns are
the hand axes in the thorax frame. The fingers point along the direction of
the child offset (``finger_axis``: +X on the left, −X on the right). The
conversion sometimes flips this frame by a half-turn for a few frames: the
flipped frame is the original one turned by 180° about the projection of the
finger axis on the x-y plane of the wrist (``Hand`` joint) frame, i.e. the
finger direction mirrored through that plane. Each frame has exactly one such
partner orientation, so :func:`remove_hand_flips` keeps, frame by frame,
whichever of the two is closer to the previous choice. What the shipped
trials show (tilts, glitches, flip counts) is in ``docs/data.md``.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping, Sequence

import numpy as np
from scipy import signal
from scipy.spatial.transform import Rotation

from ..core.errors import InvalidParameterError, InvalidProblemError
from ..core.params import param, ParamsBase
from .bvh import (_TRIAL_RE, BVH_ARM_JOINTS, BVH_UNIT_M, bvh_name, BvhMotion,
                  forward_kinematics, load_bvh, MocapError, SIDES, THORAX_FROM_SPINE1,
                  THORAX_JOINT)

__all__ = ['arm_motion', 'ArmLengths', 'ArmMotion', 'ArmPoses', 'hand_flip_partner',
           'load_arm_motion', 'lowpass', 'lowpass_rotations', 'MocapParams', 'remove_hand_flips']


# --------------------------------------------------------------------------------------------
# Hand-frame flips and zero-phase filtering
# --------------------------------------------------------------------------------------------

def _check_rotations(rotations: np.ndarray, what: str) -> np.ndarray:
    rotations = np.asarray(rotations, dtype=float)
    if rotations.ndim != 3 or rotations.shape[1:] != (3, 3) or rotations.shape[0] < 1:
        raise InvalidProblemError(f'{what} has shape {rotations.shape}; expected (F, 3, 3)')
    if not np.all(np.isfinite(rotations)):
        raise InvalidProblemError(f'{what} contains NaN or inf')
    return rotations


def hand_flip_partner(hand_rotation: np.ndarray, wrist_rotation: np.ndarray,
                      finger_axis: np.ndarray | Sequence[float] = (1.0, 0.0, 0.0)
                      ) -> np.ndarray:
    r"""Return the half-turned partner of each hand orientation (the converter's flip).

    With L = R_wristᵀ R_hand the hand frame relative to the wrist (``Hand``
    joint) frame, f = L a the finger axis a seen from the wrist and u the unit
    projection of f on the wrist's x-y plane, the partner is

    .. math::

        R_{hand}' = R_{wrist} (2 u u^T − I) L,

    the hand frame turned by 180° about u: the finger direction mirrored
    through the wrist's x-y plane. Its partner is the original (an
    involution). On the CMU ``FingerBase`` channels (Z, Y, X) this is exactly
    (z, y, x) → (z, −y, x + 180°), the pattern of the conversion's flips.

    Parameters
    ----------
    hand_rotation : ndarray of shape (F, 3, 3)
        Hand (``FingerBase``) orientations, in any fixed frame.
    wrist_rotation : ndarray of shape (F, 3, 3)
        Wrist (``Hand`` joint, the parent) orientations, in the same frame.
    finger_axis : array-like of shape (3,)
        Finger direction in the hand frame (its sign does not matter).

    Returns
    -------
    ndarray of shape (F, 3, 3)
    """
    hand = _check_rotations(hand_rotation, 'hand_rotation')
    wrist = _check_rotations(wrist_rotation, 'wrist_rotation')
    if hand.shape != wrist.shape:
        raise InvalidProblemError(f'hand_rotation {hand.shape} and wrist_rotation '
                                  f'{wrist.shape} must have the same shape')
    local = np.einsum('fji,fjk->fik', wrist, hand)                     # L = R_wristᵀ R_hand
    u = local @ np.asarray(finger_axis, dtype=float)                   # f = L a
    u[:, 2] = 0.0                                                      # projection on x-y
    norm = np.linalg.norm(u, axis=1, keepdims=True)
    # A finger axis along the wrist's z has no projection: any in-plane axis will do.
    u = np.where(norm > 1e-9, u / np.maximum(norm, 1e-300), [1.0, 0.0, 0.0])
    half_turn = 2.0 * u[:, :, None] * u[:, None, :] - np.eye(3)       # 2uuᵀ − I
    return wrist @ half_turn @ local


def remove_hand_flips(hand_rotation: np.ndarray, wrist_rotation: np.ndarray,
                      finger_axis: np.ndarray | Sequence[float] = (1.0, 0.0, 0.0)
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Undo the 180° flips of the hand orientation by continuity.

    Each frame has two candidate orientations, the data and its
    :func:`hand_flip_partner`, which are a half-turn apart. Going forward in
    time, the candidate nearer (smaller rotation angle) to the previous choice
    is kept; this needs no threshold, and is right as long as the true hand
    turns by less than 90° between frames (the largest step measured on the
    shipped files is 1.04 rad, 62_05 right; at 120 Hz a real 90° step would be
    a 10 800°/s rotation). Finally the whole sequence is expressed in the
    branch that changes the fewest frames.

    Parameters
    ----------
    hand_rotation, wrist_rotation : ndarray of shape (F, 3, 3)
        As for :func:`hand_flip_partner`.
    finger_axis : array-like of shape (3,)
        Finger direction in the hand frame.

    Returns
    -------
    rotations : ndarray of shape (F, 3, 3)
        Continuous hand orientations.
    flipped : ndarray of shape (F,), bool
        Frames whose orientation was replaced by its partner; the number of
        flips is the number of changes of this mask.
    """
    hand = _check_rotations(hand_rotation, 'hand_rotation')
    partner = hand_flip_partner(hand, wrist_rotation, finger_axis)
    flipped = np.zeros(len(hand), dtype=bool)
    previous = hand[0]
    for k in range(1, len(hand)):
        # tr(AᵀB) = 1 + 2 cos θ: the larger trace is the smaller rotation angle
        flipped[k] = np.vdot(previous, partner[k]) > np.vdot(previous, hand[k])
        previous = partner[k] if flipped[k] else hand[k]
    if 2 * int(flipped.sum()) > len(flipped):
        flipped = ~flipped
    rotations = np.where(flipped[:, None, None], partner, hand)
    return rotations, flipped


def _sos(cutoff_hz: float, order: int, frame_time: float, where: str) -> np.ndarray:
    fs = 1.0 / frame_time
    if not 0.0 < cutoff_hz < 0.5 * fs:
        raise InvalidParameterError(f'{where}: cutoff_hz={cutoff_hz} must lie below the '
                                    f'Nyquist frequency {0.5 * fs:.3f} Hz')
    return signal.butter(order, cutoff_hz, btype='low', fs=fs, output='sos')


def _filtfilt(sos: np.ndarray, x: np.ndarray, where: str) -> np.ndarray:
    padlen = 3 * (2 * len(sos) + 1)
    if x.shape[0] <= padlen:
        raise InvalidProblemError(f'{where}: {x.shape[0]} samples are too few for the '
                                  f'zero-phase filter; expected more than {padlen}')
    return signal.sosfiltfilt(sos, x, axis=0, padlen=padlen)


def lowpass(x: np.ndarray, frame_time: float, *, cutoff_hz: float = 6.0,
            order: int = 2) -> np.ndarray:
    """Zero-phase Butterworth low-pass along axis 0 (forward and backward pass).

    The filter is applied forward and backward (``scipy.signal.sosfiltfilt``),
    so it has no phase lag and its gain is the square of the Butterworth
    gain: −6 dB at ``cutoff_hz`` and an effective order of ``2 * order``.

    Parameters
    ----------
    x : ndarray of shape (F, ...)
        Samples at a constant rate.
    frame_time : float
        Sample period [s].
    cutoff_hz : float
        Cut-off of the Butterworth design [Hz].
    order : int
        Order of the Butterworth design.

    Returns
    -------
    ndarray of shape (F, ...)
    """
    x = np.asarray(x, dtype=float)
    return _filtfilt(_sos(cutoff_hz, order, frame_time, 'lowpass'), x, 'lowpass')


def lowpass_rotations(rotations: np.ndarray, frame_time: float, *, cutoff_hz: float = 6.0,
                      order: int = 2) -> np.ndarray:
    """Zero-phase low-pass of a rotation sequence through sign-continuous unit quaternions.

    The quaternions are made sign-continuous (q_k · q_{k−1} ≥ 0), each
    component is filtered by :func:`lowpass` and the result renormalised.
    With the steps of the data (well under 90° per frame) the quaternions of
    a filter window lie close together on the sphere, where this linear
    average is a faithful approximation of an average of rotations.

    Parameters
    ----------
    rotations : ndarray of shape (F, 3, 3)
        Continuous orientations (flips removed).
    frame_time, cutoff_hz, order
        As for :func:`lowpass`.

    Returns
    -------
    ndarray of shape (F, 3, 3)
    """
    rotations = _check_rotations(rotations, 'rotations')
    q = Rotation.from_matrix(rotations).as_quat()
    # q and −q are the same rotation: keep the one nearer the previous sample
    signs = np.where(np.einsum('ij,ij->i', q[1:], q[:-1]) < 0.0, -1.0, 1.0)
    q[1:] *= np.cumprod(signs)[:, None]
    q = lowpass(q, frame_time, cutoff_hz=cutoff_hz, order=order)
    return Rotation.from_quat(q).as_matrix()


# --------------------------------------------------------------------------------------------
# Arm motion in the thorax frame
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class MocapParams(ParamsBase):
    """Conversion and filtering of motion capture into arm poses (Sec. III-A of [1])."""

    cutoff_hz: float = param(6.0, 0.1, 60.0,
                             'cut-off of the zero-phase Butterworth low-pass [Hz]; below the '
                             'Nyquist frequency of the file')
    filter_order: int = param(2, 1, 8, 'order of the Butterworth design, applied forward and '
                                       'backward (effective order twice this)')
    filter: bool = param(True, None, None, 'low-pass positions and orientations')
    remove_flips: bool = param(True, None, None, 'undo the 180° hand-frame flips')
    skip_frames: int = param(1, 0, 1000, 'frames dropped at the start (1: the T-pose frame 0 '
                                         'of the CMU conversion)')
    unit_m: float = param(BVH_UNIT_M, 1e-6, 1e3, 'length of one BVH unit [m]')


@dataclass(frozen=True, eq=False)
class ArmPoses:
    """Poses of one human arm over time, in the thorax frame.

    Attributes
    ----------
    shoulder, elbow, wrist : ndarray of shape (F, 3)
        Shoulder centre, elbow and wrist positions [m].
    hand_rotation : ndarray of shape (F, 3, 3)
        Hand orientation: columns are the hand axes in the thorax frame.
    finger_axis : ndarray of shape (3,)
        Unit finger direction in the hand frame (+X left, −X right here).
    """

    shoulder: np.ndarray = field(repr=False)
    elbow: np.ndarray = field(repr=False)
    wrist: np.ndarray = field(repr=False)
    hand_rotation: np.ndarray = field(repr=False)
    finger_axis: np.ndarray = field(repr=False)

    @property
    def finger_direction(self) -> np.ndarray:
        """Return the unit finger direction (F, 3) in the thorax frame."""
        return self.hand_rotation @ self.finger_axis


@dataclass(frozen=True)
class ArmLengths:
    """Measured segment lengths of one arm [m] (mean over frames)."""

    upper_arm_m: float
    forearm_m: float


@dataclass(frozen=True, eq=False)
class ArmMotion:
    """Both arms of one trial in the thorax frame, filtered and raw.

    Attributes
    ----------
    source : str
        The BVH file.
    trial : str
        Trial id from the file name (``'62_01'``), else the file stem.
    subject : str or None
        Subject id from the file name (``'62'``), None if the name has no ``<subject>_<take>``.
    times : ndarray of shape (F,)
        Time from the first kept frame [s].
    frame_time : float
        Sample period [s].
    first_frame : int
        File frame of sample 0 (frames before it, the T-pose, are skipped).
    arms : mapping 'left'/'right' → ArmPoses
        Filtered poses (flips removed, zero-phase low-pass).
    raw : mapping 'left'/'right' → ArmPoses
        Unfiltered poses: forward kinematics in the thorax frame, flips
        removed (``flipped`` marks where; :func:`forward_kinematics` gives
        the untouched data).
    flipped : mapping 'left'/'right' → ndarray of shape (F,), bool
        Frames whose hand orientation was replaced by its flip partner.
    hand_flips : mapping 'left'/'right' → int
        Number of flips found (changes of ``flipped``).
    lengths : mapping 'left'/'right' → ArmLengths
        Upper arm and forearm lengths measured on the raw poses.
    shoulder_width_m : float
        Distance between the shoulder centres.
    thorax_position : ndarray of shape (F, 3)
        Thorax origin in the BVH world frame (Y up) [m].
    thorax_rotation : ndarray of shape (F, 3, 3)
        Thorax axes (columns x forward, y left, z up) in the BVH world frame.
    params : MocapParams
    """

    source: str
    trial: str
    subject: str | None
    times: np.ndarray = field(repr=False)
    frame_time: float
    first_frame: int
    arms: Mapping[str, ArmPoses] = field(repr=False)
    raw: Mapping[str, ArmPoses] = field(repr=False)
    flipped: Mapping[str, np.ndarray] = field(repr=False)
    hand_flips: Mapping[str, int]
    lengths: Mapping[str, ArmLengths]
    shoulder_width_m: float
    thorax_position: np.ndarray = field(repr=False)
    thorax_rotation: np.ndarray = field(repr=False)
    params: MocapParams = field(repr=False)

    @property
    def n_samples(self) -> int:
        """Return the number of samples F."""
        return int(self.times.shape[0])

    @property
    def duration_s(self) -> float:
        """Return the recorded duration, n_samples × frame_time [s] (as in manifest.csv)."""
        return float(self.n_samples * self.frame_time)


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a, dtype=float)
    a.setflags(write=False)
    return a


def _trial_id(path: str) -> tuple[str, str | None]:
    stem = Path(bvh_name(path)).stem
    match = _TRIAL_RE.match(stem)
    if match is None:
        return stem, None
    return f'{match["subject"]}_{match["take"]}', match['subject']


def arm_motion(bvh: BvhMotion, params: MocapParams | None = None) -> ArmMotion:
    """Express both arms of a BVH trial in the thorax frame, flips removed, low-passed.

    The thorax frame is the world pose of ``Spine1`` with its axes renamed to
    REP-103 (x forward = +Z, y left = +X, z up = +Y of ``Spine1``), moved to
    the midpoint of the shoulder centres:
    p_thorax = R_thoraxᵀ (p_world − o), o = ½ (p_LeftArm + p_RightArm).
    Positions and hand orientations are then low-passed with a zero-phase
    Butterworth filter (:func:`lowpass`, :func:`lowpass_rotations`), after the
    hand-frame flips are removed (:func:`remove_hand_flips`).

    Parameters
    ----------
    bvh : BvhMotion
        Must contain ``Spine1`` and the joints of
        :data:`~hdrrt_ros.capture.bvh.BVH_ARM_JOINTS` with their wrist-to-finger child.
    params : MocapParams, optional
        Filter and conversion settings (defaults: 6 Hz, order 2, T-pose skipped).

    Returns
    -------
    ArmMotion
    """
    params = params or MocapParams()
    needed = [THORAX_JOINT] + [name for side in SIDES for name in BVH_ARM_JOINTS[side].values()]
    bvh.require(needed)
    poses = forward_kinematics(bvh, unit_m=params.unit_m, skip_frames=params.skip_frames)
    if params.filter:
        sos = _sos(params.cutoff_hz, params.filter_order, bvh.frame_time, bvh.path)
    origin = 0.5 * (poses.position(BVH_ARM_JOINTS['left']['shoulder'])
                    + poses.position(BVH_ARM_JOINTS['right']['shoulder']))
    thorax = poses.rotation(THORAX_JOINT) @ THORAX_FROM_SPINE1

    def to_thorax(p: np.ndarray) -> np.ndarray:
        # p_thorax = R_thoraxᵀ (p_world − o)
        return np.einsum('fji,fj->fi', thorax, p - origin)

    arms: dict[str, ArmPoses] = {}
    raw: dict[str, ArmPoses] = {}
    flipped: dict[str, np.ndarray] = {}
    lengths: dict[str, ArmLengths] = {}
    for side in SIDES:
        names = BVH_ARM_JOINTS[side]
        hand_index = bvh.index(names['hand'])
        # the finger direction: the first non-zero child offset (HandIndex1, not the thumb)
        tips = [np.asarray(j.offset, dtype=float) for j in bvh.joints if j.parent == hand_index]
        tips += [np.asarray(o, dtype=float) for o in bvh.joints[hand_index].end_sites]
        tips = [o for o in tips if np.linalg.norm(o) > 0.0]
        if not tips:
            raise MocapError(bvh.path, f'joint {names["hand"]!r} has no child with a non-zero '
                                       'offset giving the finger direction',
                             bvh.joints[hand_index].line)
        finger_axis = _frozen(tips[0] / np.linalg.norm(tips[0]))
        shoulder, elbow, wrist = (to_thorax(poses.position(names[k]))
                                  for k in ('shoulder', 'elbow', 'wrist'))
        # R_thorax,hand = R_thoraxᵀ R_world,hand
        hand = np.einsum('fji,fjk->fik', thorax, poses.rotation(names['hand']))
        if params.remove_flips:
            wrist_rotation = np.einsum('fji,fjk->fik', thorax, poses.rotation(names['wrist']))
            hand, mask = remove_hand_flips(hand, wrist_rotation, finger_axis)
        else:
            mask = np.zeros(poses.times.shape, dtype=bool)
        mask = np.array(mask, dtype=bool)
        mask.setflags(write=False)
        flipped[side] = mask
        raw[side] = ArmPoses(*(_frozen(a) for a in (shoulder, elbow, wrist, hand)),
                             finger_axis=finger_axis)
        if params.filter:
            where = f'{bvh.path} ({side} arm)'
            filtered = [_filtfilt(sos, a, where) for a in (shoulder, elbow, wrist)]
            hand_f = lowpass_rotations(hand, bvh.frame_time, cutoff_hz=params.cutoff_hz,
                                       order=params.filter_order)
            arms[side] = ArmPoses(*(_frozen(a) for a in (*filtered, hand_f)),
                                  finger_axis=finger_axis)
        else:
            arms[side] = raw[side]
        lengths[side] = ArmLengths(
            upper_arm_m=float(np.linalg.norm(elbow - shoulder, axis=1).mean()),
            forearm_m=float(np.linalg.norm(wrist - elbow, axis=1).mean()))
    width = np.linalg.norm(raw['left'].shoulder - raw['right'].shoulder, axis=1).mean()
    trial, subject = _trial_id(bvh.path)
    return ArmMotion(
        source=bvh.path, trial=trial, subject=subject, times=poses.times,
        frame_time=bvh.frame_time, first_frame=poses.first_frame,
        arms=MappingProxyType(arms), raw=MappingProxyType(raw),
        flipped=MappingProxyType(flipped),
        hand_flips=MappingProxyType({s: int(np.count_nonzero(np.diff(flipped[s].astype(int))))
                                     for s in SIDES}),
        lengths=MappingProxyType(lengths), shoulder_width_m=float(width),
        thorax_position=_frozen(origin), thorax_rotation=_frozen(thorax), params=params)


def load_arm_motion(path: str | Path, params: MocapParams | None = None) -> ArmMotion:
    """Load a BVH file and return :func:`arm_motion` of it."""
    needed = [THORAX_JOINT] + [name for side in SIDES for name in BVH_ARM_JOINTS[side].values()]
    return arm_motion(load_bvh(path, required_joints=needed), params)

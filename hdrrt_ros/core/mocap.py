r"""BVH motion capture → human arm poses in the thorax frame (Sec. III-A of [1]).

The paper maps a person's wrist poses, measured in the thorax frame, onto a
dual-arm robot. Our human data are the CMU motion capture files of
``../shared/data/mocap`` (BVH, MotionBuilder-friendly conversion, 120 Hz);
this module turns one file into the arm poses the mapping needs:

1. :func:`load_bvh` parses a BVH file (hierarchy, channels, motion) with
   bounded sizes and errors that name the file and line.
2. :func:`forward_kinematics` computes the world pose of every joint for all
   frames at once: a joint's rotation channels compose in the order written
   (``Zrotation Yrotation Xrotation`` gives R = R_z R_y R_x, degrees), lengths
   in metres (1 BVH unit = 0.0254/0.45 m).
   Frame 0 of the CMU conversion is a T-pose inserted by the converter, not
   data: it is skipped (``skip_frames=1``).
3. :func:`arm_motion` expresses shoulders, elbows, wrists and hand
   orientations in the thorax frame (REP-103: x forward, y left, z up), removes
   the converter's 180° flips of the hand orientation by continuity
   (:func:`remove_hand_flips`) and low-passes everything with a zero-phase
   Butterworth filter (:func:`lowpass`, :func:`lowpass_rotations`).
4. :func:`segment_approach` finds the approach phase of a bimanual task
   demonstration: from the rest pose (hands down) to the two-handed working
   pose in front of the chest.

Thorax frame
------------
Origin at the midpoint of the two shoulder centres (``LeftArm`` and
``RightArm`` joints); axes from the world rotation of the ``Spine1`` joint,
whose +X points to the subject's left, +Y up and +Z forward (checked on the
data: the left shoulder has y > 0 and the wrists x > 0 when the hands reach
forward), so that x_thorax = +Z_spine1, y_thorax = +X_spine1 and
z_thorax = +Y_spine1. The clavicle joints (``LeftShoulder``,
``RightShoulder``) carry no data in these files, so the shoulders are fixed in
this frame.

Hand orientation
----------------
The world rotation of ``LeftFingerBase``/``RightFingerBase``; its columns are
the hand axes in the thorax frame. The fingers point along the direction of
the child offset (``finger_axis``: +X on the left, −X on the right). The
conversion sometimes flips this frame by a half-turn for a few frames (12
flips in 62_01 right): the flipped frame is the original one turned by 180°
about the projection of the finger axis on the x-y plane of the wrist
(``Hand`` joint) frame, i.e. the finger direction mirrored through that plane.
Each frame has exactly one such partner orientation, so
:func:`remove_hand_flips` keeps, frame by frame, whichever of the two is
closer to the previous choice.

Data notes
----------
Measured on the 18 shipped files: the subject leans over the task (thorax
tilt from the vertical: median 26–42° in the bolt and screwing trials, up to
84° in 62_23 at 2 s), so thorax-frame heights are relative to the trunk; two
short glitches are not flips and are only smoothed by the filter: the
``Spine1`` orientation jumps by 6° for two frames in 62_23 at 5.45 s (both
wrists move 40 mm in the thorax frame; 20 mm are left after filtering) and
the right hand of 62_05 jumps at 4.2 s (37 mm and 1.04 rad in one frame).
``manifest.csv`` lists the left arm's lengths; the right arm differs
(subject 62: 0.2964 and 0.2026 m, subject 79: 0.2534 and 0.2091 m).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
[2] CMU Graphics Lab Motion Capture Database, http://mocap.cs.cmu.edu (the
    database was created with funding from NSF EIA-0196217); BVH conversion
    by B. Hahne (2010).
"""

from __future__ import annotations

from dataclasses import dataclass, field
import math
from pathlib import Path
import re
from types import MappingProxyType
from typing import Iterable, Mapping, NamedTuple, Sequence

import numpy as np
from scipy import signal
from scipy.spatial.transform import Rotation

from .errors import InvalidParameterError, InvalidProblemError
from .params import ParamsBase, param

__all__ = [
    'ARM_JOINTS',
    'ApproachParams',
    'ApproachSegment',
    'ArmLengths',
    'ArmMotion',
    'ArmPoses',
    'BVH_UNIT_M',
    'BvhJoint',
    'BvhMotion',
    'BvhPoses',
    'MAX_BVH_BYTES',
    'MAX_BVH_FRAMES',
    'MocapError',
    'MocapParams',
    'SIDES',
    'THORAX_FROM_SPINE1',
    'arm_motion',
    'forward_kinematics',
    'hand_flip_partner',
    'load_arm_motion',
    'load_bvh',
    'lowpass',
    'lowpass_rotations',
    'remove_hand_flips',
    'segment_approach',
]

#: Length of one BVH unit of the CMU conversion [m] (SOURCES.md).
BVH_UNIT_M = 0.0254 / 0.45
#: Largest BVH file accepted [bytes].
MAX_BVH_BYTES = 64 * 1024 * 1024
#: Largest number of motion frames accepted.
MAX_BVH_FRAMES = 1_000_000
#: Deepest joint nesting and largest joint count accepted.
MAX_BVH_DEPTH = 256
MAX_BVH_JOINTS = 10_000

SIDES = ('left', 'right')
#: BVH joints of each arm: shoulder centre, elbow, wrist, hand frame.
ARM_JOINTS: Mapping[str, Mapping[str, str]] = MappingProxyType({
    side: MappingProxyType({
        'shoulder': f'{side.capitalize()}Arm',
        'elbow': f'{side.capitalize()}ForeArm',
        'wrist': f'{side.capitalize()}Hand',
        'hand': f'{side.capitalize()}FingerBase',
    }) for side in SIDES})
THORAX_JOINT = 'Spine1'
#: Columns: the thorax axes x (forward), y (left), z (up) in ``Spine1`` coordinates.
THORAX_FROM_SPINE1 = np.array([[0.0, 1.0, 0.0],
                               [0.0, 0.0, 1.0],
                               [1.0, 0.0, 0.0]])
THORAX_FROM_SPINE1.setflags(write=False)

_CHANNELS = ('Xposition', 'Yposition', 'Zposition', 'Xrotation', 'Yrotation', 'Zrotation')
_TRIAL_RE = re.compile(r'^(?P<subject>\d+)_(?P<take>\d+)')


class MocapError(InvalidProblemError):
    """A motion capture file is malformed, truncated or lacks what is needed.

    Attributes
    ----------
    path : str
        The offending file.
    line : int or None
        1-based line number in that file, when one is to blame.
    """

    def __init__(self, path: str | Path, message: str, line: int | None = None) -> None:
        self.path = str(path)
        self.line = line
        where = f'{self.path}:{line}' if line is not None else self.path
        super().__init__(f'{where}: {message}')


# --------------------------------------------------------------------------------------------
# Parsing
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class BvhJoint:
    """One joint of a BVH hierarchy.

    Attributes
    ----------
    name : str
    parent : int
        Index of the parent joint in :attr:`BvhMotion.joints`, -1 for the root.
    offset : tuple of 3 float
        OFFSET from the parent joint [BVH units].
    channels : tuple of str
        CHANNELS in the order written, e.g. ``('Zrotation', 'Yrotation', 'Xrotation')``.
    first_channel : int
        Column of the first channel in :attr:`BvhMotion.motion`.
    end_sites : tuple of tuple of 3 float
        OFFSETs of the joint's End Sites [BVH units].
    line : int
        Line of the ROOT/JOINT keyword.
    """

    name: str
    parent: int
    offset: tuple[float, float, float]
    channels: tuple[str, ...]
    first_channel: int
    end_sites: tuple[tuple[float, float, float], ...] = ()
    line: int = 0


@dataclass(frozen=True, eq=False)
class BvhMotion:
    """A parsed BVH file: hierarchy and motion, every frame as written.

    Attributes
    ----------
    path : str
    joints : tuple of BvhJoint
        In file order; parents come before their children.
    frame_time : float
        Seconds per frame.
    motion : ndarray of shape (n_frames, n_channels)
        Channel values as written (degrees, BVH units), frame 0 included.
    """

    path: str
    joints: tuple[BvhJoint, ...]
    frame_time: float
    motion: np.ndarray = field(repr=False)

    @property
    def n_frames(self) -> int:
        """Return the number of motion frames in the file (the T-pose frame included)."""
        return int(self.motion.shape[0])

    @property
    def n_channels(self) -> int:
        """Return the number of channels of all joints together."""
        return int(self.motion.shape[1])

    @property
    def names(self) -> tuple[str, ...]:
        """Return the joint names in file order."""
        return tuple(j.name for j in self.joints)

    @property
    def channel_names(self) -> tuple[str, ...]:
        """Return ``'Joint.Channel'`` for every column of :attr:`motion`."""
        return tuple(f'{j.name}.{c}' for j in self.joints for c in j.channels)

    def index(self, name: str) -> int:
        """Return the index of joint ``name``, raising :class:`MocapError` if absent."""
        for i, joint in enumerate(self.joints):
            if joint.name == name:
                return i
        raise MocapError(self.path, f'no joint {name!r} in the hierarchy; joints are '
                                    f'{list(self.names)}')

    def require(self, names: Iterable[str]) -> None:
        """Raise :class:`MocapError` naming every joint of ``names`` missing from the file."""
        missing = [n for n in names if n not in self.names]
        if missing:
            raise MocapError(self.path, f'missing required joint(s) {missing}; the hierarchy '
                                        f'has {list(self.names)}')


class _Lines:
    """Cursor over the non-blank lines of a file, with 1-based line numbers."""

    def __init__(self, path: str, text: str) -> None:
        self.path = path
        self.lines = text.split('\n')
        self.pos = 0

    def next_tokens(self) -> tuple[list[str], int]:
        while self.pos < len(self.lines):
            self.pos += 1
            tokens = self.lines[self.pos - 1].replace('{', ' { ').replace('}', ' } ').split()
            if tokens:
                return tokens, self.pos
        raise MocapError(self.path, 'unexpected end of file in the HIERARCHY section',
                         len(self.lines))

    def error(self, line: int, message: str) -> MocapError:
        return MocapError(self.path, message, line)


def _floats(lines: _Lines, tokens: list[str], line: int, what: str) -> tuple[float, ...]:
    try:
        values = tuple(float(t) for t in tokens)
    except ValueError:
        raise lines.error(line, f'{what}: expected numbers, found {tokens}') from None
    if not all(math.isfinite(v) for v in values):
        raise lines.error(line, f'{what}: expected finite numbers, found {tokens}')
    return values


def _offset(lines: _Lines, what: str) -> tuple[float, float, float]:
    tokens, line = lines.next_tokens()
    if tokens[0] != 'OFFSET' or len(tokens) != 4:
        raise lines.error(line, f'{what}: expected "OFFSET x y z", found {" ".join(tokens)!r}')
    x, y, z = _floats(lines, tokens[1:], line, f'{what} OFFSET')
    return (x, y, z)


def _expect(lines: _Lines, keyword: str, what: str) -> None:
    tokens, line = lines.next_tokens()
    if tokens != [keyword]:
        raise lines.error(line, f'{what}: expected {keyword!r}, found {" ".join(tokens)!r}')


def _parse_hierarchy(lines: _Lines) -> list[BvhJoint]:
    tokens, line = lines.next_tokens()
    if tokens != ['HIERARCHY']:
        raise lines.error(line, f'expected "HIERARCHY", found {" ".join(tokens)!r}')
    tokens, line = lines.next_tokens()
    if len(tokens) != 2 or tokens[0] != 'ROOT':
        raise lines.error(line, f'expected "ROOT <name>", found {" ".join(tokens)!r}')
    joints: list[dict] = []
    n_channels = 0
    stack: list[int] = []           # open joint blocks; End Sites are read whole

    def open_joint(name: str, parent: int, line: int) -> None:
        nonlocal n_channels
        if any(j['name'] == name for j in joints):
            raise lines.error(line, f'duplicate joint name {name!r}')
        if len(joints) >= MAX_BVH_JOINTS or len(stack) >= MAX_BVH_DEPTH:
            raise lines.error(line, f'more than {MAX_BVH_JOINTS} joints or deeper than '
                                    f'{MAX_BVH_DEPTH} levels')
        _expect(lines, '{', f'joint {name!r}')
        offset = _offset(lines, f'joint {name!r}')
        tokens, cline = lines.next_tokens()
        if tokens[0] != 'CHANNELS' or len(tokens) < 2 or not tokens[1].isdigit():
            raise lines.error(cline, f'joint {name!r}: expected "CHANNELS n <names>", found '
                                     f'{" ".join(tokens)!r}')
        count = int(tokens[1])
        channels = tuple(tokens[2:])
        if not 1 <= count <= 6 or len(channels) != count:
            raise lines.error(cline, f'joint {name!r}: CHANNELS announces {count} channel(s) '
                                     f'and lists {len(channels)}; expected 1 to 6 of {_CHANNELS}')
        bad = [c for c in channels if c not in _CHANNELS]
        if bad or len(set(channels)) != count:
            raise lines.error(cline, f'joint {name!r}: invalid or repeated channel(s) '
                                     f'{bad or list(channels)}; expected names from {_CHANNELS}')
        joints.append(dict(name=name, parent=parent, offset=offset, channels=channels,
                           first_channel=n_channels, end_sites=[], line=line))
        n_channels += count
        stack.append(len(joints) - 1)

    open_joint(tokens[1], -1, line)
    while stack:
        tokens, line = lines.next_tokens()
        if tokens == ['}']:
            stack.pop()
        elif len(tokens) == 2 and tokens[0] == 'JOINT':
            open_joint(tokens[1], stack[-1], line)
        elif tokens == ['End', 'Site']:
            _expect(lines, '{', 'End Site')
            joints[stack[-1]]['end_sites'].append(_offset(lines, 'End Site'))
            _expect(lines, '}', 'End Site')
        else:
            raise lines.error(line, f'expected "JOINT <name>", "End Site" or "}}", found '
                                    f'{" ".join(tokens)!r}')
    return [BvhJoint(name=j['name'], parent=j['parent'], offset=j['offset'],
                     channels=j['channels'], first_channel=j['first_channel'],
                     end_sites=tuple(j['end_sites']), line=j['line']) for j in joints]


def _header_value(lines: _Lines, label: str) -> tuple[str, int]:
    tokens, line = lines.next_tokens()
    words = label.split()
    if tokens[:len(words)] != words or len(tokens) != len(words) + 1:
        raise lines.error(line, f'expected "{label} <value>", found {" ".join(tokens)!r}')
    return tokens[-1], line


def load_bvh(path: str | Path, *, required_joints: Iterable[str] = ()) -> BvhMotion:
    """Parse a BVH file: hierarchy, frame time and the motion of every channel.

    Parameters
    ----------
    path : str or Path
        BVH file, at most :data:`MAX_BVH_BYTES` bytes and :data:`MAX_BVH_FRAMES` frames.
    required_joints : iterable of str
        Joints that must be in the hierarchy (e.g. ``ARM_JOINTS``).

    Returns
    -------
    BvhMotion
        All frames as written (the T-pose frame 0 of the CMU files included).

    Raises
    ------
    MocapError
        Naming the file and line: a missing or oversized file, a malformed
        hierarchy, a bad ``Frames:``/``Frame Time:`` header, a motion row with
        the wrong number of values, a truncated motion section, a non-finite
        (NaN, inf) value, or a missing required joint.
    """
    path = Path(path)
    try:
        size = path.stat().st_size
    except OSError as err:
        raise MocapError(path, f'cannot read the file ({err.strerror})') from err
    if size > MAX_BVH_BYTES:
        raise MocapError(path, f'file has {size} bytes; at most {MAX_BVH_BYTES} are accepted')
    try:
        text = path.read_bytes().decode('utf-8')
    except UnicodeDecodeError as err:
        raise MocapError(path, f'not a text file (byte {err.start} is not UTF-8)') from err
    except OSError as err:
        raise MocapError(path, f'cannot read the file ({err.strerror})') from err
    lines = _Lines(str(path), text.replace('\r', ''))
    joints = _parse_hierarchy(lines)
    n_channels = sum(len(j.channels) for j in joints)

    tokens, line = lines.next_tokens()
    if tokens != ['MOTION']:
        raise lines.error(line, f'expected "MOTION" after the hierarchy, found '
                                f'{" ".join(tokens)!r}')
    value, frames_line = _header_value(lines, 'Frames:')
    if not value.isdigit() or not 0 < int(value) <= MAX_BVH_FRAMES:
        raise lines.error(frames_line, f'Frames: {value!r}; expected an integer in '
                                       f'[1, {MAX_BVH_FRAMES}]')
    n_frames = int(value)
    value, line = _header_value(lines, 'Frame Time:')
    try:
        frame_time = float(value)
    except ValueError:
        frame_time = math.nan
    if not (math.isfinite(frame_time) and 0.0 < frame_time <= 10.0):
        raise lines.error(line, f'Frame Time: {value!r}; expected seconds in (0, 10]')

    rows: list[list[str]] = []
    row_lines: list[int] = []
    for number in range(lines.pos + 1, len(lines.lines) + 1):
        row = lines.lines[number - 1].split()
        if not row:
            continue
        if len(rows) == n_frames:
            raise lines.error(number, f'more motion rows than the {n_frames} announced by '
                                      f'"Frames:" (line {frames_line})')
        if len(row) != n_channels:
            raise lines.error(number, f'motion row {len(rows)} has {len(row)} values; the '
                                      f'hierarchy declares {n_channels} channels')
        rows.append(row)
        row_lines.append(number)
    if len(rows) < n_frames:
        raise MocapError(path, f'truncated motion section: "Frames: {n_frames}" (line '
                               f'{frames_line}) but the file ends after {len(rows)} rows',
                         len(lines.lines))
    try:
        motion = np.array(rows, dtype=float)
    except ValueError:
        for row, number in zip(rows, row_lines):
            for column, token in enumerate(row):
                try:
                    float(token)
                except ValueError:
                    channel = _channel_name(joints, column)
                    raise lines.error(number, f'value {token!r} of channel {channel} is not a '
                                              'number') from None
        raise  # pragma: no cover - np.array and float() disagree
    bad = ~np.isfinite(motion)
    if bad.any():
        row, column = np.argwhere(bad)[0]
        raise lines.error(row_lines[row], f'motion row {row}: channel '
                                          f'{_channel_name(joints, column)} is '
                                          f'{float(motion[row, column])}; expected a finite '
                                          'number')
    motion.setflags(write=False)
    bvh = BvhMotion(path=str(path), joints=tuple(joints), frame_time=frame_time, motion=motion)
    bvh.require(required_joints)
    return bvh


def _channel_name(joints: Iterable[BvhJoint], column: int) -> str:
    for joint in joints:
        if joint.first_channel <= column < joint.first_channel + len(joint.channels):
            return f'{joint.name}.{joint.channels[column - joint.first_channel]}'
    return f'#{column}'  # pragma: no cover


# --------------------------------------------------------------------------------------------
# Forward kinematics
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class BvhPoses:
    """World pose of every joint for every frame (forward kinematics of a BVH file).

    Attributes
    ----------
    names : tuple of str
        Joint names, in the order of the joint axis.
    positions : ndarray of shape (n_frames, n_joints, 3)
        Joint origins in the BVH world frame (Y up) [m].
    rotations : ndarray of shape (n_frames, n_joints, 3, 3)
        Joint orientations in the BVH world frame: columns are the joint axes.
    times : ndarray of shape (n_frames,)
        Time of each frame from the first kept frame [s].
    first_frame : int
        File frame of row 0 (the number of skipped frames).
    """

    names: tuple[str, ...]
    positions: np.ndarray = field(repr=False)
    rotations: np.ndarray = field(repr=False)
    times: np.ndarray = field(repr=False)
    first_frame: int = 0

    def position(self, name: str) -> np.ndarray:
        """Return the world positions (n_frames, 3) [m] of joint ``name``."""
        return self.positions[:, self.names.index(name)]

    def rotation(self, name: str) -> np.ndarray:
        """Return the world rotations (n_frames, 3, 3) of joint ``name``."""
        return self.rotations[:, self.names.index(name)]


def _axis_rotations(axis: int, degrees: np.ndarray) -> np.ndarray:
    """Rotation matrices (F, 3, 3) about the unit axis ``axis`` (0, 1, 2 = X, Y, Z)."""
    theta = np.radians(degrees)
    c, s = np.cos(theta), np.sin(theta)
    out = np.zeros(theta.shape + (3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    out[:, axis, axis] = 1.0
    out[:, i, i] = c
    out[:, j, j] = c
    out[:, i, j] = -s
    out[:, j, i] = s
    return out


def forward_kinematics(bvh: BvhMotion, *, unit_m: float = BVH_UNIT_M,
                       skip_frames: int = 1) -> BvhPoses:
    """Compute the world pose of every joint, vectorised over frames.

    A joint's local rotation is the product of its rotation channels in the
    order written: ``Zrotation Yrotation Xrotation`` gives R = R_z·R_y·R_x
    (angles in degrees). Its local translation t is the OFFSET plus its
    position channels (as common BVH readers do, wherever they stand in the
    list; in the CMU files only the root has them). World poses chain from
    the root: p_j = p_parent + R_parent t_j, R_j = R_parent R_local,j.

    Parameters
    ----------
    bvh : BvhMotion
        The parsed file.
    unit_m : float
        Length of one BVH unit [m] (0.0254/0.45 for the CMU conversion).
    skip_frames : int
        Frames dropped at the start: 1 skips the T-pose frame 0 that the CMU
        conversion inserts.

    Returns
    -------
    BvhPoses
        ``n_frames = bvh.n_frames - skip_frames`` poses.
    """
    if not (math.isfinite(unit_m) and unit_m > 0.0):
        raise InvalidParameterError(f'unit_m={unit_m!r}: expected a positive length [m]')
    if not 0 <= skip_frames < bvh.n_frames:
        raise MocapError(bvh.path, f'skip_frames={skip_frames} leaves no frame of '
                                   f'{bvh.n_frames}')
    motion = bvh.motion[skip_frames:]
    n = motion.shape[0]
    positions = np.empty((n, len(bvh.joints), 3))
    rotations = np.empty((n, len(bvh.joints), 3, 3))
    for k, joint in enumerate(bvh.joints):
        local_r = None
        local_t = np.broadcast_to(np.asarray(joint.offset, dtype=float), (n, 3)).copy()
        for c, name in enumerate(joint.channels):
            values = motion[:, joint.first_channel + c]
            axis = 'XYZ'.index(name[0])
            if name.endswith('position'):
                local_t[:, axis] += values                       # t = OFFSET + (x, y, z)
            else:
                step = _axis_rotations(axis, values)             # R_local = R_c1 R_c2 R_c3
                local_r = step if local_r is None else local_r @ step
        if local_r is None:
            local_r = np.broadcast_to(np.eye(3), (n, 3, 3))
        if joint.parent < 0:
            positions[:, k] = local_t
            rotations[:, k] = local_r
        else:
            parent_r = rotations[:, joint.parent]
            positions[:, k] = positions[:, joint.parent] + np.einsum('fij,fj->fi', parent_r,
                                                                     local_t)
            rotations[:, k] = parent_r @ local_r
    positions *= unit_m
    times = np.arange(n) * bvh.frame_time
    for a in (positions, rotations, times):
        a.setflags(write=False)
    return BvhPoses(names=bvh.names, positions=positions, rotations=rotations, times=times,
                    first_frame=skip_frames)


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
    stem = Path(path).stem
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
        Must contain ``Spine1`` and the joints of :data:`ARM_JOINTS` with
        their wrist-to-finger child.
    params : MocapParams, optional
        Filter and conversion settings (defaults: 6 Hz, order 2, T-pose skipped).

    Returns
    -------
    ArmMotion
    """
    params = params or MocapParams()
    needed = [THORAX_JOINT] + [name for side in SIDES for name in ARM_JOINTS[side].values()]
    bvh.require(needed)
    poses = forward_kinematics(bvh, unit_m=params.unit_m, skip_frames=params.skip_frames)
    if params.filter:
        sos = _sos(params.cutoff_hz, params.filter_order, bvh.frame_time, bvh.path)
    origin = 0.5 * (poses.position(ARM_JOINTS['left']['shoulder'])
                    + poses.position(ARM_JOINTS['right']['shoulder']))
    thorax = poses.rotation(THORAX_JOINT) @ THORAX_FROM_SPINE1

    def to_thorax(p: np.ndarray) -> np.ndarray:
        # p_thorax = R_thoraxᵀ (p_world − o)
        return np.einsum('fji,fj->fi', thorax, p - origin)

    arms: dict[str, ArmPoses] = {}
    raw: dict[str, ArmPoses] = {}
    flipped: dict[str, np.ndarray] = {}
    lengths: dict[str, ArmLengths] = {}
    for side in SIDES:
        names = ARM_JOINTS[side]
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
    needed = [THORAX_JOINT] + [name for side in SIDES for name in ARM_JOINTS[side].values()]
    return arm_motion(load_bvh(path, required_joints=needed), params)


# --------------------------------------------------------------------------------------------
# Task phases
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ApproachParams(ParamsBase):
    """Thresholds of :func:`segment_approach` (rest → working pose of a bimanual task)."""

    rest_window_s: float = param(0.25, 0.0, 10.0, 'initial window whose median wrist '
                                                  'position is the rest position [s]')
    start_fraction: float = param(0.25, 0.0, 1.0, 'both wrists nearer the rest position than '
                                                  'this fraction of their working distance: '
                                                  'still at rest')
    arrive_fraction: float = param(0.75, 0.0, 2.0, 'both wrists farther than this fraction of '
                                                   'their working distance: arrived')
    hold_s: float = param(0.25, 0.0, 10.0, 'time both wrists must stay arrived, which rejects '
                                           'the turning points of arm swings [s]')
    slow_speed_m_s: float = param(0.2, 0.0, 10.0, 'both wrists slower than this: slowed '
                                                  'down [m/s]')
    min_forward_m: float = param(0.1, -1.0, 1.0, 'both wrists at least this far in front of '
                                                 'the shoulders at the end [m]')

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.start_fraction < self.arrive_fraction:
            raise InvalidParameterError(
                f'ApproachParams: start_fraction={self.start_fraction} must be below '
                f'arrive_fraction={self.arrive_fraction}')


class ApproachSegment(NamedTuple):
    """Sample indices of an approach phase: ``motion.times[start]`` to ``motion.times[end]``."""

    start: int
    end: int


def segment_approach(motion: ArmMotion, params: ApproachParams | None = None
                     ) -> ApproachSegment:
    r"""Find the approach from the rest pose to the two-handed working pose.

    The bolt and screwing demonstrations (62_01, 62_02, 62_23, 62_04, 62_05)
    go rest → approach → manipulate → retreat. With w_s(t) the filtered wrist
    position of side s, w̄_s its median over the first ``rest_window_s`` (the
    rest position) and

    .. math::

        ρ_s(t) = \frac{‖w_s(t) − \bar w_s‖}{\operatorname{median}_t ‖w_s(t) − \bar w_s‖}

    the distance from rest relative to the working distance (the
    manipulation phase fills most of a trial, so the median over the trial
    is the distance of the working pose), the rule is:

    1. *arrived*: both ρ_s ≥ ``arrive_fraction`` for at least ``hold_s``
       (this rejects the turning points of the arm swings before 62_04 and
       62_05);
    2. *end*: the first sample from the arrival on with both wrists arrived
       and slower than ``slow_speed_m_s`` (central differences of the
       filtered positions): both hands have arrived and slowed down;
    3. *start*: the last sample before the arrival with both ρ_s below
       ``start_fraction`` (both hands still near rest), moved back to the
       preceding local minimum of max_s ρ_s: the moment the leading hand
       leaves the rest pose.

    The working pose must lie in front of the body: both wrists at x ≥
    ``min_forward_m`` at the end.

    Parameters
    ----------
    motion : ArmMotion
        A task demonstration (filtered, see :func:`arm_motion`).
    params : ApproachParams, optional
        Thresholds of the rule (defaults as measured on the 5 demonstrations).

    Returns
    -------
    ApproachSegment
        ``(start, end)`` sample indices into ``motion.times`` and the pose
        arrays (file frame = index + ``motion.first_frame``).

    Raises
    ------
    MocapError
        When the trial has no such phase (no arrival, no rest before it, or
        a working pose that is not in front).
    """
    params = params or ApproachParams()
    t = motion.times
    n_rest = max(1, int(np.count_nonzero(t < t[0] + params.rest_window_s)))
    rho, speed = [], []
    for side in SIDES:
        wrist = motion.arms[side].wrist
        # distance from the rest position, relative to the working distance
        distance = np.linalg.norm(wrist - np.median(wrist[:n_rest], axis=0), axis=1)
        working = float(np.median(distance))
        if working < 1e-3:
            raise MocapError(motion.source, f'the {side} wrist hardly leaves its rest position '
                                            f'(median distance {working * 1e3:.2f} mm): no '
                                            'approach to segment')
        rho.append(distance / working)
        speed.append(np.linalg.norm(np.gradient(wrist, t, axis=0), axis=1))
    lower, upper = np.minimum(*rho), np.maximum(*rho)
    arrived = lower >= params.arrive_fraction
    n_hold = max(1, int(round(params.hold_s / motion.frame_time)))
    held = (np.lib.stride_tricks.sliding_window_view(arrived, n_hold).all(axis=1)
            if n_hold <= arrived.size else np.zeros(0, dtype=bool))
    if not held.any():
        raise MocapError(motion.source, f'no working pose: the wrists are never both beyond '
                                        f'{params.arrive_fraction:.0%} of their working '
                                        f'distance for {params.hold_s} s')
    arrival = int(np.argmax(held))
    slow = arrived & (np.maximum(*speed) < params.slow_speed_m_s)
    slow[:arrival] = False
    if not slow.any():
        raise MocapError(motion.source, f'the hands never slow down below '
                                        f'{params.slow_speed_m_s} m/s after arriving at '
                                        f't = {t[arrival]:.3f} s')
    end = int(np.argmax(slow))
    at_rest = np.flatnonzero(upper[:arrival] < params.start_fraction)
    if at_rest.size == 0:
        raise MocapError(motion.source, f'the trial does not start at rest: the wrists are '
                                        f'never both within {params.start_fraction:.0%} of '
                                        f'their working distance before t = {t[arrival]:.3f} s')
    start = int(at_rest[-1])
    while start > 0 and upper[start - 1] < upper[start]:
        start -= 1
    forward = [float(motion.arms[side].wrist[end, 0]) for side in SIDES]
    if min(forward) < params.min_forward_m:
        raise MocapError(motion.source, f'the pose at t = {t[end]:.3f} s is not in front of '
                                        f'the body: wrist x = {forward[0]:.3f} m (left), '
                                        f'{forward[1]:.3f} m (right), expected '
                                        f'>= {params.min_forward_m} m')
    return ApproachSegment(start, end)

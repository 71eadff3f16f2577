r"""BVH motion capture files: parsing and forward kinematics.

The human demonstrations of [1] (Sec. III-A) are the CMU motion capture files
shipped in ``data/mocap`` (BVH, MotionBuilder-friendly conversion, 120 Hz).

1. :func:`load_bvh` parses a BVH file (hierarchy, channels, motion) with
   bounded sizes and errors that name the file and line; a gzip-compressed
   file (``.bvh.gz``, as shipped in ``data/mocap``) reads as its content.
   :func:`bvh_files` lists the trials of a folder, :func:`bvh_name` gives the
   name of the uncompressed file (``62_01.bvh``), the one that manifests and
   checksums refer to.
2. :func:`forward_kinematics` computes the world pose of every joint for all
   frames at once: a joint's rotation channels compose in the order written
   (``Zrotation Yrotation Xrotation`` gives R = R_z R_y R_x, degrees), lengths
   in metres (1 BVH unit = 0.0254/0.45 m).
   Frame 0 of the CMU conversion is a T-pose inserted by the converter, not
   data: it is skipped (``skip_frames=1``).

:mod:`hdrrt_ros.capture.motion` turns the poses into the arm motions the
mapping needs; :mod:`hdrrt_ros.capture.approach` cuts their approach phases.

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
import gzip
import math
from pathlib import Path
import re
from types import MappingProxyType
from typing import Iterable, Mapping, Sequence

import numpy as np

from ..core.errors import HdrrtError, InvalidParameterError, InvalidProblemError
from ..core.space import SIDES
from ..io.resources import find_share_dir

__all__ = ['BVH_ARM_JOINTS', 'BVH_SUFFIXES', 'BVH_UNIT_M', 'bvh_files', 'bvh_name', 'BvhJoint',
           'BvhMotion', 'BvhPoses', 'default_mocap_dir', 'forward_kinematics', 'load_bvh',
           'MAX_BVH_BYTES', 'MAX_BVH_DEPTH', 'MAX_BVH_FRAMES', 'MAX_BVH_JOINTS',
           'MocapError', 'SIDES', 'THORAX_FROM_SPINE1', 'THORAX_JOINT']


#: Length of one BVH unit of the CMU conversion [m] (SOURCES.md).
BVH_UNIT_M = 0.0254 / 0.45
#: Largest BVH file accepted [bytes] (of the uncompressed content for ``.bvh.gz``).
MAX_BVH_BYTES = 64 * 1024 * 1024
#: File names read as BVH: plain and gzip-compressed.
BVH_SUFFIXES = ('.bvh', '.bvh.gz')
#: Largest number of motion frames accepted.
MAX_BVH_FRAMES = 1_000_000
#: Deepest joint nesting and largest joint count accepted.
MAX_BVH_DEPTH = 256
MAX_BVH_JOINTS = 10_000

#: BVH joints of each arm: shoulder centre, elbow, wrist, hand frame (the robot's joints
#: are :data:`hdrrt_ros.robot.description.ARM_JOINTS`).
BVH_ARM_JOINTS: Mapping[str, Mapping[str, str]] = MappingProxyType({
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


def default_mocap_dir() -> Path:
    """Return the shipped motion capture folder ``data/mocap`` (install space, else source tree).

    Raises
    ------
    MocapError
        If neither has it (the message lists the places searched).
    """
    try:
        return find_share_dir('data/mocap')
    except HdrrtError as err:
        raise MocapError('data/mocap', f'the shipped motion capture is missing: {err}') from err


def bvh_name(path: str | Path) -> str:
    """Return the name of the uncompressed BVH file: ``62_01.bvh`` for ``…/62_01.bvh.gz``.

    Manifests (``manifest.csv``) and checksums (``SHA256SUMS``) name the
    uncompressed files; so do the bags made from them.
    """
    name = Path(path).name
    return name[:-3] if name.lower().endswith('.bvh.gz') else name


def bvh_files(paths: str | Path | Sequence[str | Path]) -> list[Path]:
    """Return the BVH files given: files as they are, folders expanded to their trials.

    A folder yields its ``*.bvh`` and ``*.bvh.gz`` files, sorted by
    :func:`bvh_name`.

    Raises
    ------
    MocapError
        A folder holding both ``X.bvh`` and ``X.bvh.gz`` (which one is the
        trial is ambiguous), or a path that is neither a folder nor a file.
    """
    if isinstance(paths, (str, Path)):
        paths = [paths]
    out: list[Path] = []
    for p in (Path(x) for x in paths):
        if p.is_dir():
            found: dict[str, Path] = {}
            for f in sorted(p.iterdir()):
                if not (f.is_file() and f.name.lower().endswith(BVH_SUFFIXES)):
                    continue
                name = bvh_name(f)
                if name in found:
                    raise MocapError(f, f'the folder also holds {found[name].name}: keep one '
                                        f'of {found[name].name} and {f.name}')
                found[name] = f
            out.extend(found[n] for n in sorted(found))
        elif p.is_file():
            out.append(p)
        else:
            raise MocapError(p, 'no such file or folder')
    return out


def read_bvh_bytes(path: str | Path) -> bytes:
    """Return the BVH text of a file as bytes, decompressing a ``.bvh.gz`` file.

    Raises
    ------
    MocapError
        A missing or unreadable file, a corrupt gzip stream, or more than
        :data:`MAX_BVH_BYTES` bytes (of the uncompressed content).
    """
    path = Path(path)
    compressed = path.name.lower().endswith('.gz')
    try:
        if compressed:
            with gzip.open(path, 'rb') as fh:
                data = fh.read(MAX_BVH_BYTES + 1)
        else:
            size = path.stat().st_size
            if size > MAX_BVH_BYTES:
                raise MocapError(path, f'file has {size} bytes; at most {MAX_BVH_BYTES} are '
                                       'accepted')
            data = path.read_bytes()
    except (gzip.BadGzipFile, EOFError) as err:
        raise MocapError(path, f'not a valid gzip file ({err}); expected a gzip-compressed '
                               'BVH file (.bvh.gz)') from err
    except OSError as err:
        raise MocapError(path, f'cannot read the file ({err.strerror or err})') from err
    if len(data) > MAX_BVH_BYTES:
        raise MocapError(path, f'the uncompressed content has more than {MAX_BVH_BYTES} '
                               'bytes; at most that many are accepted')
    return data


def load_bvh(path: str | Path, *, required_joints: Iterable[str] = ()) -> BvhMotion:
    """Parse a BVH file: hierarchy, frame time and the motion of every channel.

    Parameters
    ----------
    path : str or Path
        BVH file (``.bvh``, or gzip-compressed ``.bvh.gz``), at most
        :data:`MAX_BVH_BYTES` bytes of BVH text and :data:`MAX_BVH_FRAMES` frames.
    required_joints : iterable of str
        Joints that must be in the hierarchy (e.g. ``BVH_ARM_JOINTS``).

    Returns
    -------
    BvhMotion
        All frames as written (the T-pose frame 0 of the CMU files included).

    Raises
    ------
    MocapError
        Naming the file and line: a missing, oversized or corrupt
        (not gzip) file, a malformed
        hierarchy, a bad ``Frames:``/``Frame Time:`` header, a motion row with
        the wrong number of values, a truncated motion section, a non-finite
        (NaN, inf) value, or a missing required joint.
    """
    path = Path(path)
    try:
        text = read_bvh_bytes(path).decode('utf-8')
    except UnicodeDecodeError as err:
        raise MocapError(path, f'not a text file (byte {err.start} is not UTF-8)') from err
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

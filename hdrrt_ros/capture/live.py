"""Live human → robot mapping: what the recorder node runs on every tracker sample.

Sec. III-A of [1]: the person's wrist poses (magnetic trackers, thorax frame)
are mapped by inverse kinematics onto the two UR5 arms while they are
captured. This module holds every step that does not need ROS:

* :class:`RecorderParams`: the recorder's parameters (ROS namespace
  ``recording``);
* :class:`StampSynchronizer`: pairs the left and right samples (and the
  optional elbow samples) by header stamp;
* :func:`check_pose`, :func:`pose_from_cdr`, :func:`joint_state_from_cdr`:
  the input checks, each failure one of :data:`REJECTION_REASONS`;
* :class:`LiveMapper`: maps one synchronised pair from the previous one, as
  :meth:`~hdrrt_ros.capture.mapping.Mapper.map_motion` maps a whole trial;
* :class:`RecorderCounts`, :class:`AngleStats`: the counters stored in each bag.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import bisect
from collections import Counter
from dataclasses import dataclass, field, fields
import math
import os
from pathlib import Path
from typing import Any, Mapping, NamedTuple, Sequence

import numpy as np
import yaml

from ..core.errors import HdrrtError, InvalidParameterError
from ..core.params import param, ParamsBase
from ..io.cdr import CdrError, read_joint_state, read_pose_stamped
from ..io.files import parse_yaml, read_bounded
from ..io.resources import share_file_candidates
from ..robot.description import SIDES

__all__ = [
    'AngleStats',
    'DEMONSTRATION_TOPIC',
    'LiveMapper',
    'MappedSample',
    'QUATERNION_TOLERANCE',
    'REJECTION_REASONS',
    'RUNTIME_PARAMETERS',
    'RecorderCounts',
    'RecorderError',
    'RecorderParams',
    'StampSynchronizer',
    'SyncedSample',
    'TrackerSample',
    'build_mapper',
    'check_pose',
    'check_pose_values',
    'joint_state_from_cdr',
    'pose_from_cdr',
    'quaternion_to_matrix',
    'read_calibration_text',
    'resolve_calibration_file',
]

DEMONSTRATION_TOPIC = '/demonstration/joint_states'
"""Topic of the mapped joint states in a recorded bag (the demonstration bags' layout)."""
REJECTION_REASONS = ('non_finite', 'frame_id', 'quaternion', 'stamp', 'unmatched',
                     'unreachable', 'mapping_error', 'malformed')
"""Reasons of a rejected message or sample pair (keys of the rejection counts)."""
QUATERNION_TOLERANCE = 1e-3
"""Largest accepted deviation of a tracker quaternion's norm from 1 (as the bag readers)."""
CALIBRATION_MAX_BYTES = 1024 * 1024
"""Largest calibration file accepted (1 MiB; a calibration has ~300 B)."""
_NS = 1_000_000_000


class RecorderError(HdrrtError):
    """The recorder cannot start or record: bad configuration, output path or calibration."""


# --------------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------------

RUNTIME_PARAMETERS = frozenset({'sync_tolerance_s', 'max_wait_s', 'elbow_timeout_s',
                                'continuity_reset_s', 'log_throttle_s'})
"""Parameters that may change while the node runs (all others are read-only)."""


@dataclass(frozen=True)
class RecorderParams(ParamsBase):
    """Parameters of the recorder node: ROS parameters ``recording.<field>``."""

    calibration_file: str = param('', None, None,
                                  'subject calibration YAML (capture.mapping.Calibration: '
                                  'shoulder, upper_arm_m, forearm_m per side); required; its '
                                  'text is stored in every bag')
    mapping_file: str = param('', None, None,
                              "mapping parameters YAML (its 'mapping' section); '' for the "
                              "shipped config/mapping.yaml")
    record_at_start: bool = param(False, None, None,
                                  'start recording when the node is up, as a '
                                  '~/start_recording call would (stop with '
                                  '~/stop_recording, SIGINT or SIGTERM)')
    output_dir: str = param('~/hdrrt_ros/demonstrations', None, None,
                            'directory of the recorded bags (created if missing; must be '
                            'writable: checked at start)')
    bag_prefix: str = param('demonstration', None, None,
                            'bag directory name prefix: <prefix>_<UTC date>_<time>')
    role: str = param('demonstration', None, None,
                      'role of the recordings, stored as hdrrt_ros/source in each bag '
                      '(demonstration, free, task_<name>; read by io.demonstrations)')
    frame_id: str = param('thorax', None, None,
                          'frame every tracker pose must be expressed in (human thorax)')
    sync_tolerance_s: float = param(0.004, 0.0, 1.0,
                                    'largest stamp difference of samples paired as one [s] '
                                    '(below half the tracker period)')
    max_wait_s: float = param(1.0, 0.001, 10.0,
                              'longest a sample waits for its partner before it is dropped '
                              'as unmatched [s, wall time at processing: keep it above the '
                              'longest time the process may be descheduled]')
    elbow_timeout_s: float = param(0.5, 0.0, 60.0,
                                   'an elbow tracker counts as present (its sample is awaited) '
                                   'while it delivered within this time [s, wall time]; 0: '
                                   'elbows never awaited')
    continuity_reset_s: float = param(0.5, 0.0, 3600.0,
                                      'a stamp gap longer than this restarts the mapping '
                                      '(a new trial: no continuity with the old sample) [s]')
    use_elbows: bool = param(True, None, None,
                             'subscribe to the elbow trackers (elbow criterion, recorded)')
    use_gloves: bool = param(True, None, None, 'subscribe to the gloves (recorded raw)')
    left_wrist_topic: str = param('/tracker/left_wrist', None, None,
                                  'left wrist tracker (geometry_msgs/PoseStamped)')
    right_wrist_topic: str = param('/tracker/right_wrist', None, None,
                                   'right wrist tracker (geometry_msgs/PoseStamped)')
    left_elbow_topic: str = param('/tracker/left_elbow', None, None,
                                  'left elbow tracker (geometry_msgs/PoseStamped, optional)')
    right_elbow_topic: str = param('/tracker/right_elbow', None, None,
                                   'right elbow tracker (geometry_msgs/PoseStamped, optional)')
    left_glove_topic: str = param('/glove/left', None, None,
                                  'left data glove (sensor_msgs/JointState)')
    right_glove_topic: str = param('/glove/right', None, None,
                                   'right data glove (sensor_msgs/JointState)')
    publish_topic: str = param(DEMONSTRATION_TOPIC, None, None,
                               'mapped robot joint states (sensor_msgs/JointState, 12 joints)')
    tracker_queue_depth: int = param(1000, 1, 100_000,
                                     'subscription queue depth of trackers and gloves (1000: '
                                     'about 8 s of a 120 Hz tracker, so a recorder delayed by '
                                     'a busy machine catches up instead of dropping)')
    publish_queue_depth: int = param(1000, 1, 100_000,
                                     'queue depth of the mapped joint states')
    tracker_reliability: str = param('reliable', None, None,
                                     'QoS reliability of the tracker/glove subscriptions '
                                     '(best_effort also accepts best-effort publishers)',
                                     choices=('reliable', 'best_effort'))
    flush_period_s: float = param(1.0, 0.01, 60.0,
                                  'period of the bag flush timer [s]: a killed recorder loses '
                                  'at most about this much data')
    fsync: bool = param(False, None, None, 'fsync the bag on every flush (survives power loss)')
    executor: str = param('events', None, None,
                          "rclpy executor: 'events' (EventsExecutor, less CPU per message) "
                          "or 'single_threaded'", choices=('events', 'single_threaded'))
    log_throttle_s: float = param(1.0, 0.0, 3600.0,
                                  'at most one rejection log line per reason in this time [s]')

    def __post_init__(self) -> None:
        super().__post_init__()
        for f in fields(self):
            if f.name.endswith('_topic'):
                name = getattr(self, f.name)
                if not isinstance(name, str) or not name or name.endswith('/') \
                        or any(c.isspace() for c in name):
                    raise InvalidParameterError(
                        f'RecorderParams.{f.name}={name!r}: expected a ROS topic name, e.g. '
                        f'{f.default!r}')
        for name in ('frame_id', 'bag_prefix', 'output_dir', 'role'):
            value = getattr(self, name)
            if not isinstance(value, str) or not value.strip():
                raise InvalidParameterError(f'RecorderParams.{name}={value!r}: expected a '
                                            f'non-empty string')
        if '/' in self.bag_prefix or self.bag_prefix in ('.', '..'):
            raise InvalidParameterError(f'RecorderParams.bag_prefix={self.bag_prefix!r}: '
                                        f'expected a file name without "/"')


# --------------------------------------------------------------------------------------------
# Stamp synchroniser
# --------------------------------------------------------------------------------------------

class SyncedSample(NamedTuple):
    """Messages of several sources with one header stamp (within the tolerance).

    Attributes
    ----------
    stamp_ns : int
        Stamp of the first required source's item [ns].
    items : dict of str to object
        Item of each source present (all required sources, the optional ones
        that arrived in time).
    """

    stamp_ns: int
    items: dict[str, Any]


@dataclass
class _Group:
    stamp_ns: int
    created_ns: int
    items: dict[str, Any] = field(default_factory=dict)
    stamps: dict[str, int] = field(default_factory=dict)
    waived: set[str] = field(default_factory=set)
    dead: bool = False


class StampSynchronizer:
    """Group messages of several sources whose header stamps agree within a tolerance.

    A message joins the oldest open group whose stamp is within
    ``tolerance_ns`` of its own and that lacks its source, else it opens a
    group. A group is emitted when it holds every required source and every
    *present* optional source (one that delivered within
    ``optional_timeout_ns`` of wall time and has not passed the group's stamp
    yet). Emission is in stamp order: completing a group first emits or drops
    every older one. A group that cannot complete (a required source already
    delivered a later stamp, or it waited ``max_wait_ns`` of wall time) is
    dropped if it lacks a required source, else emitted without the missing
    optional ones. Every source is assumed to deliver in stamp order (one
    publisher per topic, reliable or best-effort QoS).

    Parameters
    ----------
    required : sequence of str
        Sources every sample needs (the two wrist trackers).
    optional : sequence of str
        Sources awaited only while present (the elbow trackers).
    tolerance_ns : int
        Largest stamp difference inside a group [ns].
    max_wait_ns : int
        Longest wall time a group stays open [ns].
    optional_timeout_ns : int
        An optional source is present while it delivered within this wall
        time [ns]; 0 never waits for optional sources.
    max_groups : int
        Bound of open groups (the oldest are dropped beyond it).

    Attributes
    ----------
    unmatched : collections.Counter
        Items of required sources dropped because their group was incomplete,
        per source.
    late : collections.Counter
        Items older than the last emitted sample, dropped, per source.
    """

    def __init__(self, required: Sequence[str], optional: Sequence[str] = (), *,
                 tolerance_ns: int, max_wait_ns: int, optional_timeout_ns: int = 0,
                 max_groups: int = 1024) -> None:
        self.required = tuple(required)
        self.optional = tuple(optional)
        if not self.required or set(self.required) & set(self.optional):
            raise InvalidParameterError(
                f'StampSynchronizer: required={self.required}, optional={self.optional}: '
                f'expected at least one required source and disjoint sets')
        self.tolerance_ns = int(tolerance_ns)
        self.max_wait_ns = int(max_wait_ns)
        self.optional_timeout_ns = int(optional_timeout_ns)
        self.max_groups = int(max_groups)
        self._groups: list[_Group] = []
        self._last_seen: dict[str, int] = {}
        self._emitted_ns: int | None = None
        self.unmatched: Counter[str] = Counter()
        self.late: Counter[str] = Counter()

    @property
    def n_open(self) -> int:
        """Return the number of open (incomplete) groups."""
        return len(self._groups)

    def clear(self) -> None:
        """Drop every open group without counting it (e.g. on a restart)."""
        self._groups.clear()

    def add(self, source: str, stamp_ns: int, item: Any, now_ns: int) -> list[SyncedSample]:
        """Add one item; return the samples completed by it, in stamp order.

        Parameters
        ----------
        source : str
            One of the required or optional sources.
        stamp_ns : int
            Header stamp of the item [ns].
        item : object
            Payload returned in :attr:`SyncedSample.items`.
        now_ns : int
            Wall time of arrival [ns] (for the waiting times).
        """
        if source not in self.required and source not in self.optional:
            raise InvalidParameterError(f'StampSynchronizer: unknown source {source!r}; '
                                        f'expected one of {self.required + self.optional}')
        self._last_seen[source] = now_ns
        tol = self.tolerance_ns
        if self._emitted_ns is not None and stamp_ns < self._emitted_ns - tol:
            self.late[source] += 1
            return self._collect(now_ns)
        target = None
        for g in self._groups:
            if source in g.items:
                continue
            if g.stamp_ns < stamp_ns - tol:
                # this source has passed the group: it will never deliver its item
                if source in self.required:
                    g.dead = True
                else:
                    g.waived.add(source)
            elif target is None and not g.dead and abs(g.stamp_ns - stamp_ns) <= tol:
                target = g
        if target is None:
            target = _Group(stamp_ns, now_ns)
            keys = [g.stamp_ns for g in self._groups]
            self._groups.insert(bisect.bisect_right(keys, stamp_ns), target)
        target.items[source] = item
        target.stamps[source] = stamp_ns
        if source == self.required[0]:
            target.stamp_ns = stamp_ns
        return self._collect(now_ns)

    def expire(self, now_ns: int) -> list[SyncedSample]:
        """Close the groups that waited too long; return the samples emitted."""
        return self._collect(now_ns)

    def _present(self, source: str, now_ns: int) -> bool:
        seen = self._last_seen.get(source)
        return seen is not None and now_ns - seen <= self.optional_timeout_ns

    def _complete(self, g: _Group, now_ns: int) -> bool:
        if any(s not in g.items for s in self.required):
            return False
        return all(s in g.items or s in g.waived or not self._present(s, now_ns)
                   for s in self.optional)

    def _collect(self, now_ns: int) -> list[SyncedSample]:
        groups = self._groups
        last = -1
        for i, g in enumerate(groups):
            if (self._complete(g, now_ns) or g.dead or now_ns - g.created_ns > self.max_wait_ns
                    or len(groups) - i > self.max_groups):
                last = i
        if last < 0:
            return []
        out = []
        for g in groups[:last + 1]:
            if not g.dead and all(s in g.items for s in self.required):
                out.append(SyncedSample(g.stamp_ns, g.items))
                self._emitted_ns = g.stamp_ns
            else:
                for s in self.required:
                    if s in g.items:
                        self.unmatched[s] += 1
        del groups[:last + 1]
        return out


# --------------------------------------------------------------------------------------------
# Message checks and counters
# --------------------------------------------------------------------------------------------

class TrackerSample(NamedTuple):
    """A validated tracker pose.

    Attributes
    ----------
    position : ndarray of shape (3,)
        Position in the thorax frame [m].
    quaternion_xyzw : ndarray of shape (4,)
        Unit orientation quaternion, scalar last.
    """

    position: np.ndarray
    quaternion_xyzw: np.ndarray


def check_pose(msg: Any, frame_id: str) -> tuple[TrackerSample | None, str, str]:
    """Validate a ``geometry_msgs/PoseStamped``; return (sample or None, reason, detail).

    The reason is one of :data:`REJECTION_REASONS` (``''`` when accepted).
    """
    p, o = msg.pose.position, msg.pose.orientation
    return check_pose_values(msg.header.frame_id, (p.x, p.y, p.z, o.x, o.y, o.z, o.w),
                             frame_id)


def check_pose_values(frame: str, values: tuple[float, ...], frame_id: str
                      ) -> tuple[TrackerSample | None, str, str]:
    """Check frame, finiteness and quaternion norm of (x, y, z, qx, qy, qz, qw).

    Returns (sample or None, reason, detail) as :func:`check_pose`; the
    sample's quaternion is normalised.
    """
    if frame != frame_id:
        return None, 'frame_id', f'frame_id {frame!r}, expected {frame_id!r}'
    if not all(math.isfinite(v) for v in values):   # math on 7 floats: 10x numpy's speed
        return None, 'non_finite', (f'position {list(values[:3])}, orientation '
                                    f'{list(values[3:])}; expected finite values')
    x, y, z, w = values[3:]
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    if abs(norm - 1.0) > QUATERNION_TOLERANCE:
        return None, 'quaternion', (f'orientation norm {norm:.6g}; expected a unit quaternion '
                                    f'within {QUATERNION_TOLERANCE}')
    return TrackerSample(np.array(values[:3]), np.array(values[3:]) / norm), '', ''


def pose_from_cdr(data: bytes, frame_id: str) -> tuple[int, TrackerSample | None, str, str]:
    """Validate CDR bytes of a ``geometry_msgs/PoseStamped`` as :func:`check_pose` does.

    Returns
    -------
    stamp_ns : int
        Header stamp [ns] (0 for unreadable bytes).
    sample : TrackerSample or None
        The accepted sample, None when rejected.
    reason, detail : str
        One of :data:`REJECTION_REASONS` and why (``''`` when accepted);
        unreadable bytes are ``malformed``.
    """
    try:
        fields_ = read_pose_stamped(data)
    except CdrError as err:
        return 0, None, 'malformed', f'cannot read PoseStamped bytes ({err})'
    return (fields_.stamp_ns, *check_pose_values(fields_.frame_id, fields_.values, frame_id))


def joint_state_from_cdr(data: bytes) -> tuple[int, str]:
    """Check the values of CDR bytes of a ``sensor_msgs/JointState``; return (stamp_ns, reason).

    The reason is ``''`` when every position, velocity and effort is finite,
    ``'non_finite'`` otherwise, ``'malformed'`` for unreadable bytes (stamp 0).
    """
    try:
        fields_ = read_joint_state(data)
    except CdrError:
        return 0, 'malformed'
    return fields_.stamp_ns, '' if all(math.isfinite(v) for v in fields_.values) \
        else 'non_finite'


@dataclass
class RecorderCounts:
    """Counters of the recorder, cumulative over the node's life.

    Attributes
    ----------
    received : Counter
        Messages received per topic.
    rejected : Counter
        Rejected messages or sample pairs per reason (:data:`REJECTION_REASONS`).
    pairs, mapped, published : int
        Synchronised wrist pairs, pairs mapped (reachable), mapped joint
        states published.
    elbows_used : int
        Pairs mapped with both elbow samples.
    continuity_resets : int
        Restarts of the mapping after a stamp gap.
    recorded : Counter
        Messages written to bags per topic.
    """

    received: Counter = field(default_factory=Counter)
    rejected: Counter = field(default_factory=Counter)
    pairs: int = 0
    mapped: int = 0
    published: int = 0
    elbows_used: int = 0
    continuity_resets: int = 0
    recorded: Counter = field(default_factory=Counter)

    def snapshot(self) -> RecorderCounts:
        """Return a copy."""
        return RecorderCounts(Counter(self.received), Counter(self.rejected), self.pairs,
                              self.mapped, self.published, self.elbows_used,
                              self.continuity_resets, Counter(self.recorded))

    def since(self, start: RecorderCounts) -> RecorderCounts:
        """Return the counts accumulated after the snapshot ``start``."""
        return RecorderCounts(self.received - start.received, self.rejected - start.rejected,
                              self.pairs - start.pairs, self.mapped - start.mapped,
                              self.published - start.published,
                              self.elbows_used - start.elbows_used,
                              self.continuity_resets - start.continuity_resets,
                              self.recorded - start.recorded)

    def as_dict(self) -> dict[str, Any]:
        """Return plain types (for YAML): every rejection reason listed, 0 if none."""
        return {
            'received': dict(sorted(self.received.items())),
            'pairs': self.pairs, 'mapped': self.mapped, 'published': self.published,
            'elbows_used': self.elbows_used, 'continuity_resets': self.continuity_resets,
            'rejected': {r: int(self.rejected.get(r, 0)) for r in REJECTION_REASONS},
            'recorded': dict(sorted(self.recorded.items())),
        }

    def summary(self) -> str:
        """Return the diagnostic line: every count on one line."""
        rejected = ', '.join(f'{r}={self.rejected.get(r, 0)}' for r in REJECTION_REASONS)
        return (f'{sum(self.received.values())} messages received, {self.pairs} pairs, '
                f'{self.mapped} mapped, {self.published} published, {self.elbows_used} with '
                f'elbows, {self.continuity_resets} continuity resets; rejected: {rejected}')


class AngleStats:
    """Count, mean and max of the elbow angle per side [deg] (the elbow criterion)."""

    def __init__(self) -> None:
        self._n = Counter()
        self._sum: dict[str, float] = {}
        self._max: dict[str, float] = {}

    def add(self, side: str, angle_deg: float) -> None:
        """Count one angle of ``side`` [deg]; NaN (no elbow sample) is skipped."""
        if not math.isfinite(angle_deg):
            return
        self._n[side] += 1
        self._sum[side] = self._sum.get(side, 0.0) + angle_deg
        self._max[side] = max(self._max.get(side, 0.0), angle_deg)

    def as_dict(self) -> dict[str, dict[str, float]]:
        """Return ``{side: {samples, mean, max}}`` (for YAML), sides with samples only."""
        return {s: {'samples': int(self._n[s]),
                    'mean': round(self._sum[s] / self._n[s], 3),
                    'max': round(self._max[s], 3)} for s in sorted(self._n)}

    def summary(self) -> str:
        """Return one line: mean and max per side, or 'no elbow samples'."""
        stats = self.as_dict()
        if not stats:
            return 'no elbow samples'
        return ', '.join(f'{s} mean {v["mean"]:.1f} max {v["max"]:.1f} ({v["samples"]} samples)'
                         for s, v in stats.items())


# --------------------------------------------------------------------------------------------
# Calibration file
# --------------------------------------------------------------------------------------------

def resolve_calibration_file(path: str) -> Path:
    """Return the calibration file ``path`` names: as given, else in the package share.

    ``~`` is expanded. A relative path that does not exist from the working
    directory is looked up in the package share (``config/calibration/
    subject62.yaml`` works from any directory once installed).
    """
    file = Path(os.path.expanduser(path))
    if file.is_absolute() or file.exists():
        return file
    for candidate in share_file_candidates(path):
        if candidate.is_file():
            return candidate
    return file


def read_calibration_text(path: str, parameter: str = 'calibration_file') -> str:
    """Return the text of the calibration file, checked to be a YAML mapping.

    Parameters
    ----------
    path : str
        The file (see :func:`resolve_calibration_file`).
    parameter : str
        Name of the parameter that gave it, for the messages.

    Raises
    ------
    RecorderError
        The path is empty, the file is missing, unreadable, too large or not
        a YAML mapping.
    """
    if not path:
        raise RecorderError(f'{parameter} is empty; set it to the subject calibration YAML '
                            f'(format_version 1; left/right: shoulder, upper_arm_m, '
                            f'forearm_m), e.g. -p {parameter}:=config/calibration/'
                            f'subject62.yaml, or write one with hdrrt_calibrate BAG -o FILE')
    file = resolve_calibration_file(path)
    where = f'{parameter} {str(file)!r}'
    raw = read_bounded(file, max_bytes=CALIBRATION_MAX_BYTES, error=RecorderError,
                       what=f'calibration YAML (parameter {parameter})')
    try:
        text = raw.decode('utf-8')
    except UnicodeDecodeError as err:
        raise RecorderError(f'{where}: not UTF-8 text ({err}); expected the subject '
                            f'calibration YAML') from err
    doc = parse_yaml(text, where, RecorderError)
    if not isinstance(doc, dict):
        raise RecorderError(f'{where}: expected a YAML mapping, got {type(doc).__name__}')
    return text


# --------------------------------------------------------------------------------------------
# Live mapping (streaming adapter over the core mapping)
# --------------------------------------------------------------------------------------------

class MappedSample(NamedTuple):
    """The mapping of one synchronised pair.

    Attributes
    ----------
    q : ndarray of shape (12,)
        Robot joint values, left arm then right arm [rad].
    reachable : bool
        Both wrist poses were reached exactly (else the sample is rejected).
    detail : str
        Why a sample is unreachable (arm and residuals), ``''`` otherwise.
    """

    q: np.ndarray
    reachable: bool
    detail: str


def quaternion_to_matrix(q_xyzw: np.ndarray) -> np.ndarray:
    """Return the rotation matrix (3, 3) of a unit quaternion (x, y, z, w)."""
    x, y, z, w = q_xyzw
    return np.array([
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
        [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
        [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)]])


class LiveMapper:
    """Streaming adapter over :class:`~hdrrt_ros.capture.mapping.Mapper`: one pair at a time.

    Each pair is mapped by :meth:`Mapper.map_sample` from the previous
    mapped configuration (continuity: same IK branch, nearest
    2π-equivalents), exactly as :meth:`Mapper.map_motion` maps a whole trial.
    A pair is accepted when both arms have an exact solution within the
    mapping's tolerances (``position_tolerance_m``, ``rotation_tolerance_rad``);
    a rejected pair does not move the reference. With the elbow trackers, the
    elbow criterion of the mapping is measured per pair: the angle between
    the robot's and the human's shoulder → elbow directions.

    Parameters
    ----------
    calibration_file : str
        Subject calibration YAML (:meth:`Calibration.from_yaml`).
    mapping_file : str
        Mapping parameters YAML (``mapping`` section); ``''`` for the shipped
        ``config/mapping.yaml`` (or the defaults of :class:`MappingParams`
        when the package ships none).
    """

    def __init__(self, calibration_file: str, mapping_file: str = '') -> None:
        from ..robot.model import DualArmRobot
        from .calibration import Calibration
        from .mapping import load_mapping_params, Mapper, MappingParams
        self.calibration = Calibration.from_yaml(resolve_calibration_file(calibration_file))
        self.fallback = ''
        if mapping_file:
            params = load_mapping_params(os.path.expanduser(mapping_file))
        else:
            try:
                params = load_mapping_params()
            except HdrrtError as err:
                params = MappingParams()
                self.fallback = f'no shipped mapping parameters ({err}); using the defaults'
        self.robot = DualArmRobot()
        self.mapper = Mapper(self.robot, self.calibration, params)
        self.params = params
        self.joint_names = tuple(self.mapper.joint_names)
        self._elbow_frames = [self.robot.arm_frame(s, w) for s in SIDES
                              for w in ('shoulder', 'elbow')]
        self._data = self.robot.create_data()
        self._q_prev: np.ndarray | None = None
        #: the last pair's elbow angle per side [deg] (NaN without an elbow sample)
        self.elbow_angle_deg = {s: math.nan for s in SIDES}

    def reset(self) -> None:
        """Forget the previous configuration (the next pair starts a new trial)."""
        self._q_prev = None

    def describe(self) -> str:
        """Return the mapping set-up as YAML text (stored in the bags)."""
        p = self.params
        return yaml.safe_dump({
            'scale': float(self.mapper.scale),
            'calibration': self.calibration.to_mapping(),
            'params': {f.name: (list(v) if isinstance(v := getattr(p, f.name), tuple) else v)
                       for f in fields(p)},
        }, sort_keys=False)

    def raw_bag_calibration(self) -> str:
        """Return the calibration as the raw tracker bags store it (``bvh2bag``), as YAML."""
        return yaml.safe_dump(self.calibration.to_mapping(), sort_keys=False)

    def map(self, wrists: Mapping[str, TrackerSample],
            elbows: Mapping[str, TrackerSample]) -> MappedSample:
        """Map one synchronised pair; see the class notes.

        Parameters
        ----------
        wrists : mapping 'left'/'right' → TrackerSample
            Wrist positions and hand orientations in the thorax frame.
        elbows : mapping 'left'/'right' → TrackerSample
            Elbow positions (orientation unused); sides may be missing.
        """
        result = self.mapper.map_sample({s: wrists[s].position for s in SIDES},
                                        {s: quaternion_to_matrix(wrists[s].quaternion_xyzw)
                                         for s in SIDES}, self._q_prev)
        p = self.params
        problems = [f'{s} wrist {"unreachable" if not result.reachable[s] else "off"} '
                    f'(residual {result.residual_pos_m[s] * 1e3:.2f} mm, '
                    f'{math.degrees(result.residual_rot_rad[s]):.2f} deg; tolerance '
                    f'{p.position_tolerance_m * 1e3:g} mm, '
                    f'{math.degrees(p.rotation_tolerance_rad):g} deg)'
                    for s in SIDES
                    if not (result.reachable[s]
                            and result.residual_pos_m[s] <= p.position_tolerance_m
                            and result.residual_rot_rad[s] <= p.rotation_tolerance_rad)]
        if problems:
            return MappedSample(result.q, False, '; '.join(problems))
        self._q_prev = result.q
        self.elbow_angle_deg = {s: math.nan for s in SIDES}
        if elbows:
            points = self.robot.frame_positions(result.q, self._elbow_frames, self._data)
            for i, side in enumerate(SIDES):
                if side in elbows:
                    robot = points[2 * i + 1] - points[2 * i]
                    human = elbows[side].position - self.calibration.shoulder[side]
                    cos = float(robot @ human) / max(
                        float(np.linalg.norm(robot) * np.linalg.norm(human)), 1e-12)
                    self.elbow_angle_deg[side] = math.degrees(math.acos(max(-1.0,
                                                                            min(1.0, cos))))
        return MappedSample(result.q, True, '')


def build_mapper(calibration_file: str, mapping_file: str = '') -> LiveMapper:
    """Build the live mapper; every failure is a :class:`RecorderError` naming the file."""
    try:
        return LiveMapper(calibration_file, mapping_file)
    except HdrrtError as err:
        raise RecorderError(f'cannot build the mapping: {err}') from err

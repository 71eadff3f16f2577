r"""Demonstration recorder: live human → robot mapping and MCAP recording (Sec. III-A of [1]).

The person's wrist poses (magnetic trackers) and hand joints (data gloves) are
mapped by inverse kinematics onto the two UR5 arms while they are captured;
the mapped task executions are the demonstrations of [1]. The node

* subscribes to the wrist trackers (``geometry_msgs/PoseStamped`` in the
  thorax frame), the gloves (``sensor_msgs/JointState``) and, optionally, the
  elbow trackers (used for the elbow criterion of the mapping when present);
* synchronises the left and right samples by header stamp
  (:class:`StampSynchronizer`: samples whose stamps agree within
  ``sync_tolerance_s``; an elbow sample joins its wrist sample when its
  tracker is alive);
* maps every synchronised pair onto the 12 joints of the robot, keeping
  continuity with the previous sample, and publishes the result as
  ``sensor_msgs/JointState`` on ``publish_topic`` (header stamp = the left
  wrist sample's stamp);
* while recording (``~/start_recording``, ``~/stop_recording``, both
  ``std_srvs/srv/Trigger``) writes the mapped joint states on
  ``/demonstration/joint_states`` and every accepted raw tracker and glove
  message into a rosbag2 bag (MCAP, :class:`~hdrrt_ros.io.bags.BagWriter`),
  with the subject calibration and the recorder's counts in the bag's custom
  data (the raw topics and ``hdrrt_ros/calibration`` make it a raw tracker
  bag as well: ``map_bag`` maps it offline to the same joint values). A 1 s
  timer flushes the bag; SIGINT and SIGTERM finalise it.

Bad input (NaN, a wrong ``frame_id``, a non-unit quaternion, a stamp that
goes backwards, a sample without partner, an unreachable pose) is a counted
rejection, logged at most once per ``log_throttle_s`` and reason, never a
crash. The counts are logged at shutdown and stored in each bag.

Recovery: a recorder killed with SIGKILL loses at most the last
``flush_period_s`` of data; ``python -m hdrrt_ros.io.bags reindex BAG``
rebuilds the bag's ``metadata.yaml`` (and custom data) from the MCAP file.
File paths come only from parameters (the services take no arguments).

Usage::

    ros2 run hdrrt_ros recorder --ros-args --params-file config/recorder.yaml \
        -p calibration_file:=subject62.yaml -p output_dir:=/data/demos
    ros2 service call /recorder/start_recording std_srvs/srv/Trigger
    ros2 service call /recorder/stop_recording std_srvs/srv/Trigger

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import bisect
from collections import Counter
from dataclasses import dataclass, field, fields, replace
import datetime
import math
import os
from pathlib import Path
import signal
import struct
import sys
import tempfile
import threading
import time
from typing import Any, Callable, Mapping, NamedTuple, Sequence

from geometry_msgs.msg import PoseStamped
import numpy as np
from rcl_interfaces.msg import SetParametersResult
import rclpy
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message, serialize_message
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
import yaml

from ..core.errors import HdrrtError, InvalidParameterError
from ..core.params import param, ParamsBase
from ..core.space import SIDES
from ..io.files import parse_yaml, read_bounded
from ..io.bags import BagWriter, JOINT_STATE, POSE_STAMPED
from .parameters import descriptor_for

__all__ = [
    'DEMONSTRATION_TOPIC',
    'REJECTION_REASONS',
    'RecorderError',
    'RecorderNode',
    'RecorderParams',
    'StampSynchronizer',
    'SyncedSample',
    'main',
]

DEMONSTRATION_TOPIC = '/demonstration/joint_states'
"""Topic of the mapped joint states in a recorded bag (the demonstration bags' layout)."""
CALIBRATION_KEY = 'hdrrt_ros/calibration'
"""Custom-data key of the subject calibration (the calibration file format,
:meth:`~hdrrt_ros.capture.mapping.Calibration.to_mapping`, as in the raw tracker bags of
``bvh2bag``), so a recorded bag is a raw tracker bag too (``map_bag``,
:func:`hdrrt_ros.capture.trackers.arm_motion_from_bag`)."""
CALIBRATION_FILE_KEY = 'hdrrt_ros/calibration_file'
"""Custom-data key of the text of the ``calibration_file`` parameter's file, verbatim."""
CALIBRATION_MAX_BYTES = 1024 * 1024
"""Largest calibration file accepted (1 MiB; a calibration has ~300 B)."""
SOURCE_KEY = 'hdrrt_ros/source'
"""Custom-data key of the recording's role and origin (as in ``bvh2bag``'s bags)."""
MAPPING_KEY = 'hdrrt_ros/mapping'
"""Custom-data key of the mapping set-up (scale, calibration, MappingParams)."""
RECORDING_KEY = 'hdrrt_ros/recording'
"""Custom-data key of the recorder's parameters and counts of one recording."""
REJECTION_REASONS = ('non_finite', 'frame_id', 'quaternion', 'stamp', 'unmatched',
                     'unreachable', 'mapping_error', 'malformed')
"""Reasons of a rejected message or sample pair (keys of the rejection counts)."""
QUATERNION_TOLERANCE = 1e-3
"""Largest accepted deviation of a tracker quaternion's norm from 1 (as the bag readers)."""
_NS = 1_000_000_000


class RecorderError(HdrrtError):
    """The recorder cannot start or record: bad configuration, output path or calibration."""


# --------------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------------

_RUNTIME = frozenset({'sync_tolerance_s', 'max_wait_s', 'elbow_timeout_s', 'continuity_reset_s',
                      'log_throttle_s'})
"""Parameters that may change while the node runs (all others are read-only)."""


@dataclass(frozen=True)
class RecorderParams(ParamsBase):
    """Parameters of the recorder node (ROS parameters of the same names)."""

    calibration_file: str = param('', None, None,
                                  'subject calibration YAML (capture.mapping.Calibration: '
                                  'shoulder, upper_arm_m, forearm_m per side); required; its '
                                  'text is stored in every bag')
    mapping_file: str = param('', None, None,
                              "mapping parameters YAML (its 'mapping' section); '' for the "
                              "shipped config/mapping.yaml")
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
    max_wait_s: float = param(0.1, 0.001, 10.0,
                              'longest a sample waits for its partner before it is dropped '
                              'as unmatched [s, wall time]')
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
    tracker_queue_depth: int = param(100, 1, 100_000,
                                     'subscription queue depth of trackers and gloves')
    publish_queue_depth: int = param(100, 1, 100_000, 'queue depth of the mapped joint states')
    tracker_reliability: str = param('reliable', None, None,
                                     'QoS reliability of the tracker/glove subscriptions '
                                     '(best_effort also accepts best-effort publishers)',
                                     choices=('reliable', 'best_effort'))
    flush_period_s: float = param(1.0, 0.01, 60.0,
                                  'period of the bag flush timer [s]: a killed recorder loses '
                                  'at most about this much data')
    fsync: bool = param(False, None, None, 'fsync the bag on every flush (survives power loss)')
    executor: str = param('events', None, None,
                          "rclpy executor: 'events' (EventsExecutor, ~20 % less CPU per "
                          "message) or 'single_threaded'", choices=('events', 'single_threaded'))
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
# Stamp synchroniser (ROS-free)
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
# Message checks and counters (ROS-free)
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


def stamp_to_ns(stamp: Any) -> int:
    """Return a ``builtin_interfaces/Time`` as integer nanoseconds."""
    return int(stamp.sec) * _NS + int(stamp.nanosec)


def check_pose(msg: Any, frame_id: str) -> tuple[TrackerSample | None, str, str]:
    """Validate a ``geometry_msgs/PoseStamped``; return (sample or None, reason, detail).

    The reason is one of :data:`REJECTION_REASONS` (``''`` when accepted).
    """
    p, o = msg.pose.position, msg.pose.orientation
    return _check_pose_values(msg.header.frame_id, (p.x, p.y, p.z, o.x, o.y, o.z, o.w),
                              frame_id)


def _check_pose_values(frame: str, values: tuple[float, ...], frame_id: str
                       ) -> tuple[TrackerSample | None, str, str]:
    """Check frame, finiteness and quaternion norm of (x, y, z, qx, qy, qz, qw)."""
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


# The tracker and glove subscriptions take the CDR bytes (raw=True): the bag gets them as
# they came (no re-serialisation) and the few fields needed are read with struct instead of
# building rclpy message objects (measured: ~0.1 ms per message).
_CDR_LE = b'\x00\x01'
_STAMP = struct.Struct('<iII')        # sec, nanosec, frame_id length (with the NUL)
_POSE = struct.Struct('<7d')
_U32 = struct.Struct('<I')


class _CdrError(ValueError):
    """CDR bytes that this reader does not parse (it then uses rclpy's deserialiser)."""


def _cdr_header(data: bytes) -> tuple[int, str, int]:
    """Read a std_msgs/Header at the start of little-endian CDR bytes.

    Returns (stamp_ns, frame_id, offset after the header). Offsets count from
    the start of ``data``; CDR alignment counts from the end of the 4-byte
    encapsulation header.
    """
    if len(data) < 16 or data[:2] != _CDR_LE:
        raise _CdrError('not little-endian CDR')
    sec, nanosec, n = _STAMP.unpack_from(data, 4)
    end = 16 + n
    if n == 0 or end > len(data):
        raise _CdrError('frame_id out of bounds')
    return sec * _NS + nanosec, data[16:end - 1].decode('utf-8', 'replace'), end


def _align(offset: int, size: int) -> int:
    body = offset - 4
    return 4 + (body + size - 1) // size * size


def parse_pose_cdr(data: bytes, frame_id: str
                   ) -> tuple[int, TrackerSample | None, str, str]:
    """Validate a CDR-serialised ``geometry_msgs/PoseStamped`` as :func:`check_pose` does.

    Returns (stamp_ns, sample or None, reason, detail). Bytes this reader does
    not handle (big-endian CDR) go through rclpy's deserialiser; bytes that
    cannot be read at all are rejected as ``malformed``.
    """
    try:
        stamp, frame, offset = _cdr_header(data)
        offset = _align(offset, 8)
        if offset + _POSE.size > len(data):
            raise _CdrError('pose out of bounds')
        values = _POSE.unpack_from(data, offset)
    except _CdrError:
        try:
            msg = deserialize_message(data, PoseStamped)
        except Exception as err:  # noqa: BLE001 - rclpy's deserialiser errors vary
            return 0, None, 'malformed', f'cannot read PoseStamped bytes ({err})'
        return (stamp_to_ns(msg.header.stamp), *check_pose(msg, frame_id))
    return (stamp, *_check_pose_values(frame, values, frame_id))


def parse_joint_state_cdr(data: bytes) -> tuple[int, str]:
    """Read stamp and check the values of a CDR-serialised ``sensor_msgs/JointState``.

    Returns (stamp_ns, reason): reason ``''`` when every position, velocity
    and effort is finite, ``'non_finite'`` otherwise, ``'malformed'`` for
    unreadable bytes (big-endian CDR goes through rclpy's deserialiser).
    """
    try:
        stamp, _, offset = _cdr_header(data)
        size = len(data)
        offset = _align(offset, 4)
        if offset + 4 > size:
            raise _CdrError('name out of bounds')
        (count,), offset = _U32.unpack_from(data, offset), offset + 4
        for _ in range(count):                   # names: length-prefixed strings
            offset = _align(offset, 4)
            if offset + 4 > size:
                raise _CdrError('name out of bounds')
            offset += 4 + _U32.unpack_from(data, offset)[0]
        values: list[float] = []
        for _ in range(3):                       # position, velocity, effort
            offset = _align(offset, 4)
            if offset + 4 > size:
                raise _CdrError('values out of bounds')
            (count,), offset = _U32.unpack_from(data, offset), offset + 4
            if count:
                offset = _align(offset, 8)
                if offset + 8 * count > size:
                    raise _CdrError('values out of bounds')
                values += struct.unpack_from(f'<{count}d', data, offset)
                offset += 8 * count
    except _CdrError:
        try:
            msg = deserialize_message(data, JointState)
        except Exception:  # noqa: BLE001 - rclpy's deserialiser errors vary
            return 0, 'malformed'
        stamp = stamp_to_ns(msg.header.stamp)
        values = [*msg.position, *msg.velocity, *msg.effort]
    return stamp, '' if all(math.isfinite(v) for v in values) else 'non_finite'


class _Throttle:
    """One log line per key and period; counts the lines it suppressed."""

    def __init__(self, period_s: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.period_s = period_s
        self._clock = clock
        self._last: dict[str, float] = {}
        self._suppressed: Counter[str] = Counter()

    def __call__(self, key: str) -> int | None:
        """Return None to suppress, else the number of lines suppressed since the last one."""
        now = self._clock()
        last = self._last.get(key)
        if last is not None and now - last < self.period_s:
            self._suppressed[key] += 1
            return None
        self._last[key] = now
        return self._suppressed.pop(key, 0)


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


class _AngleStats:
    """Count, mean and max of the elbow angle per side [deg] (the elbow criterion)."""

    def __init__(self) -> None:
        self._n = Counter()
        self._sum: dict[str, float] = {}
        self._max: dict[str, float] = {}

    def add(self, side: str, angle_deg: float) -> None:
        if not math.isfinite(angle_deg):
            return
        self._n[side] += 1
        self._sum[side] = self._sum.get(side, 0.0) + angle_deg
        self._max[side] = max(self._max.get(side, 0.0), angle_deg)

    def as_dict(self) -> dict[str, dict[str, float]]:
        return {s: {'samples': int(self._n[s]),
                    'mean': round(self._sum[s] / self._n[s], 3),
                    'max': round(self._max[s], 3)} for s in sorted(self._n)}

    def summary(self) -> str:
        stats = self.as_dict()
        if not stats:
            return 'no elbow samples'
        return ', '.join(f'{s} mean {v["mean"]:.1f} max {v["max"]:.1f} ({v["samples"]} samples)'
                         for s, v in stats.items())


# --------------------------------------------------------------------------------------------
# Configuration checks
# --------------------------------------------------------------------------------------------

def check_output_dir(path: str) -> Path:
    """Create ``path`` if needed and check that a file can be written in it.

    Raises
    ------
    RecorderError
        Naming the path and the OS error.
    """
    out = Path(os.path.expanduser(path)).absolute()
    try:
        out.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix='.recorder-probe-', dir=out)
        os.close(fd)
        os.unlink(probe)
    except OSError as err:
        raise RecorderError(f'output_dir {str(out)!r} is not a writable directory '
                            f'({err.strerror or err}); set the parameter output_dir to a '
                            f'directory the recorder may write to') from err
    return out


def read_calibration_text(path: str) -> str:
    """Return the text of the calibration file, checked to be a YAML mapping.

    Raises
    ------
    RecorderError
        The parameter is empty, the file is missing, unreadable, too large or
        not a YAML mapping.
    """
    if not path:
        raise RecorderError('calibration_file is empty; set it to the subject calibration '
                            'YAML (format_version 1; left/right: shoulder, upper_arm_m, '
                            'forearm_m), e.g. '
                            '-p calibration_file:=subject62.yaml')
    file = Path(os.path.expanduser(path))
    where = f'calibration_file {str(file)!r}'
    raw = read_bounded(file, max_bytes=CALIBRATION_MAX_BYTES, error=RecorderError,
                       what='calibration YAML (parameter calibration_file)')
    try:
        text = raw.decode('utf-8')
    except UnicodeDecodeError as err:
        raise RecorderError(f'{where}: not UTF-8 text ({err}); expected the subject '
                            f'calibration YAML') from err
    doc = parse_yaml(text, where, RecorderError)
    if not isinstance(doc, dict):
        raise RecorderError(f'calibration_file {str(file)!r}: expected a YAML mapping, got '
                            f'{type(doc).__name__}')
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
        from ..capture.calibration import Calibration
        from ..capture.mapping import load_mapping_params, Mapper, MappingParams
        from ..robot.model import DualArmRobot
        self.calibration = Calibration.from_yaml(os.path.expanduser(calibration_file))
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


# --------------------------------------------------------------------------------------------
# The node
# --------------------------------------------------------------------------------------------

def _utc_now() -> datetime.datetime:
    return datetime.datetime.now(datetime.timezone.utc)


class RecorderNode(Node):
    """Demonstration recorder node: sync, live IK mapping, publication and bag recording.

    Parameters
    ----------
    node_name : str
        Name of the node (``recorder``).
    **kwargs
        Passed to :class:`rclpy.node.Node` (``context``, ``parameter_overrides``, …).

    Raises
    ------
    RecorderError
        At construction, before any data arrives: invalid parameters, an
        unwritable ``output_dir``, a missing or malformed calibration.
    """

    def __init__(self, node_name: str = 'recorder', **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        self.params = self._declare_parameters()
        p = self.params
        self.output_dir = check_output_dir(p.output_dir)
        self._calibration_text = read_calibration_text(p.calibration_file)
        self._mapper = build_mapper(p.calibration_file, p.mapping_file)
        if self._mapper.fallback:
            self.get_logger().warning(self._mapper.fallback)
        self._mapping_text = self._mapper.describe()
        self._raw_bag_calibration = self._mapper.raw_bag_calibration()
        self._elbow_stats = _AngleStats()
        self._bag_elbow_stats = _AngleStats()
        self.joint_names: tuple[str, ...] = tuple(self._mapper.joint_names)
        self.counts = RecorderCounts()
        self._throttle = _Throttle(p.log_throttle_s)
        self._lock = threading.RLock()
        self._bag: BagWriter | None = None
        self._bag_counts: RecorderCounts | None = None
        self._bag_started = ''
        self._closed = False
        self._last_stamp: dict[str, int] = {}
        self._last_mapped_ns: int | None = None
        #: unmatched counts of the synchroniser already reported (see _count_unmatched)
        self._unmatched_seen: Counter[str] = Counter()
        self._unmatched_total = 0
        #: the published joint state, reused (names set once; publish copies it out)
        self._joint_msg = JointState()
        self._joint_msg.name = list(self.joint_names)

        optional = tuple(f'{s}_elbow' for s in SIDES) if p.use_elbows else ()
        self._sync = StampSynchronizer(
            [f'{s}_wrist' for s in SIDES], optional,
            tolerance_ns=round(p.sync_tolerance_s * _NS), max_wait_ns=round(p.max_wait_s * _NS),
            optional_timeout_ns=round(p.elbow_timeout_s * _NS))
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=p.tracker_queue_depth,
                         reliability=(ReliabilityPolicy.RELIABLE
                                      if p.tracker_reliability == 'reliable'
                                      else ReliabilityPolicy.BEST_EFFORT))
        self._publisher = self.create_publisher(JointState, p.publish_topic,
                                                p.publish_queue_depth)
        #: source name -> (resolved topic, message type) of every raw topic recorded
        self._raw_topics: dict[str, tuple[str, str]] = {}
        self._subscriptions_by_source: dict[str, Any] = {}
        for side in SIDES:
            sources = [('wrist', PoseStamped)]
            if p.use_elbows:
                sources.append(('elbow', PoseStamped))
            for part, msg_type in sources:
                source = f'{side}_{part}'
                topic = getattr(p, f'{source}_topic')
                sub = self.create_subscription(
                    msg_type, topic, self._make_tracker_callback(source), qos, raw=True)
                self._add_raw(source, sub.topic_name, POSE_STAMPED, sub)
            if p.use_gloves:
                source = f'{side}_glove'
                sub = self.create_subscription(JointState, getattr(p, f'{source}_topic'),
                                               self._make_glove_callback(source), qos,
                                               raw=True)
                self._add_raw(source, sub.topic_name, JOINT_STATE, sub)
        self._start_service = self.create_service(Trigger, '~/start_recording',
                                                  self._start_recording_callback)
        self._stop_service = self.create_service(Trigger, '~/stop_recording',
                                                 self._stop_recording_callback)
        self._flush_timer = self.create_timer(p.flush_period_s, self._flush_callback)
        self.add_on_set_parameters_callback(self._validate_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)
        self._warm_up()
        self.get_logger().info(
            f'mapping {p.left_wrist_topic} + {p.right_wrist_topic}'
            f'{" (+ elbows)" if p.use_elbows else ""} in frame {p.frame_id!r} onto '
            f'{len(self.joint_names)} joints, publishing on {self._publisher.topic_name}; '
            f'bags go to {self.output_dir} (services ~/start_recording, ~/stop_recording; '
            f'executor {p.executor})')

    # -- parameters --------------------------------------------------------------------------

    def _declare_parameters(self) -> RecorderParams:
        defaults = RecorderParams()
        declared = []
        for f in fields(RecorderParams):
            descriptor = descriptor_for(f)
            descriptor.read_only = f.name not in _RUNTIME
            declared.append((f.name, getattr(defaults, f.name), descriptor))
        try:
            self.declare_parameters('', declared)
        except ParameterException as err:
            raise RecorderError(f'{self.get_name()}: invalid parameter override: {err}') \
                from err
        values = {f.name: self.get_parameter(f.name).value for f in fields(RecorderParams)}
        try:
            return RecorderParams(**values)
        except InvalidParameterError as err:
            raise RecorderError(f'{self.get_name()}: invalid parameter: {err}') from err

    def _validate_parameters(self, parameters: list[Parameter]) -> SetParametersResult:
        changes = {q.name: q.value for q in parameters if q.name in _RUNTIME}
        if not changes:
            return SetParametersResult(successful=True)
        try:
            replace(self.params, **changes)
        except (HdrrtError, TypeError) as err:
            return SetParametersResult(successful=False, reason=str(err))
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters: list[Parameter]) -> None:
        changes = {q.name: q.value for q in parameters if q.name in _RUNTIME}
        if not changes:
            return
        with self._lock:
            self.params = p = replace(self.params, **changes)
            self._sync.tolerance_ns = round(p.sync_tolerance_s * _NS)
            self._sync.max_wait_ns = round(p.max_wait_s * _NS)
            self._sync.optional_timeout_ns = round(p.elbow_timeout_s * _NS)
            self._throttle.period_s = p.log_throttle_s

    # -- helpers -----------------------------------------------------------------------------

    def _warm_up(self) -> None:
        """Run the per-sample code once so the first real sample pays no set-up cost.

        Measured here: the first ``serialize_message`` takes ~80 ms (type
        support loading); a first sample that paid 0.3 s of such costs left a
        backlog that delayed the next ~70 pairs of a 120 Hz stream.
        """
        sample = TrackerSample(np.array([0.25, 0.0, -0.25]), np.array([0.0, 0.0, 0.0, 1.0]))
        try:
            self._mapper.map({s: sample for s in SIDES}, {})
        except HdrrtError:
            pass
        self._mapper.reset()
        msg = JointState()
        msg.name = list(self.joint_names)
        msg.position = [0.0] * len(self.joint_names)
        parse_joint_state_cdr(serialize_message(msg))
        pose = PoseStamped()
        pose.header.frame_id = self.params.frame_id
        pose.pose.orientation.w = 1.0
        parse_pose_cdr(serialize_message(pose), self.params.frame_id)

    def _add_raw(self, source: str, topic: str, msgtype: str, sub: Any) -> None:
        self._raw_topics[source] = (topic, msgtype)
        self._subscriptions_by_source[source] = sub

    def _log(self) -> Any:
        """Return the node's logger, or a console-only one once the context is shut down.

        After SIGINT/SIGTERM the node's logger fails to publish to /rosout
        (an rcl error line per message); the shutdown lines go to the console only.
        """
        if self.context.ok():
            return self.get_logger()
        return rclpy.logging.get_logger(f'{self.get_name()}.shutdown')

    def _now_ns(self) -> int:
        """Return the node clock's time [ns]; the system clock's unless sim time is active.

        Without a ROS time override the node clock reads the system clock:
        ``time.time_ns()`` gives the same time without building Time objects.
        """
        clock = self.get_clock()
        if clock.ros_time_is_active:
            return clock.now().nanoseconds
        return time.time_ns()

    def _reject(self, reason: str, where: str, detail: str) -> None:
        self.counts.rejected[reason] += 1
        suppressed = self._throttle(reason)
        if suppressed is not None:
            more = f' ({suppressed} more {reason} rejections since the last report)' \
                if suppressed else ''
            self.get_logger().warning(f'rejected {where}: {detail}{more}')

    def _check_stamp(self, source: str, stamp_ns: int) -> str:
        last = self._last_stamp.get(source)
        if stamp_ns <= 0:
            return f'stamp {stamp_ns} ns; expected a positive time'
        if last is not None and stamp_ns <= last:
            return (f'stamp {stamp_ns} ns not after the previous one ({last} ns); expected '
                    f'increasing stamps')
        self._last_stamp[source] = stamp_ns
        return ''

    def _record_raw(self, source: str, data: bytes, now_ns: int) -> None:
        bag = self._bag
        if bag is None:
            return
        topic = self._raw_topics[source][0]
        try:
            bag.write_serialized(topic, now_ns, data)      # the CDR bytes as received
        except HdrrtError as err:
            self._bag_failed(err)
            return
        self.counts.recorded[topic] += 1

    def _bag_failed(self, err: Exception) -> None:
        """Stop recording after a write error (disk full, …), keeping what was written."""
        self.get_logger().error(f'recording failed: {err}; stopping the recording')
        try:
            self._finish_recording()
        except HdrrtError as err2:
            self.get_logger().error(str(err2))

    # -- subscriptions -----------------------------------------------------------------------

    def _make_tracker_callback(self, source: str) -> Callable[[bytes], None]:
        def tracker_callback(data: bytes) -> None:
            self._tracker_callback(source, data)
        return tracker_callback

    def _make_glove_callback(self, source: str) -> Callable[[bytes], None]:
        def glove_callback(data: bytes) -> None:
            self._glove_callback(source, data)
        return glove_callback

    def _tracker_callback(self, source: str, data: bytes) -> None:
        now = self._now_ns()
        with self._lock:
            topic = self._raw_topics[source][0]
            self.counts.received[topic] += 1
            stamp, sample, reason, detail = parse_pose_cdr(data, self.params.frame_id)
            if sample is None:
                self._reject(reason, f'{topic} at stamp {stamp} ns', detail)
                return
            problem = self._check_stamp(source, stamp)
            if problem:
                self._reject('stamp', topic, problem)
                return
            self._record_raw(source, data, now)
            done = self._sync.add(source, stamp, sample, time.monotonic_ns())
            self._count_unmatched()
            for synced in done:
                self._map_and_publish(synced)

    def _glove_callback(self, source: str, data: bytes) -> None:
        now = self._now_ns()
        with self._lock:
            topic = self._raw_topics[source][0]
            self.counts.received[topic] += 1
            stamp, reason = parse_joint_state_cdr(data)
            if reason:
                self._reject(reason, f'{topic} at stamp {stamp} ns',
                             'joint values contain NaN or inf; expected finite values'
                             if reason == 'non_finite' else 'cannot read JointState bytes')
                return
            problem = self._check_stamp(source, stamp)
            if problem:
                self._reject('stamp', topic, problem)
                return
            self._record_raw(source, data, now)

    def _count_unmatched(self) -> None:
        """Count and report the samples the synchroniser dropped since the last call."""
        unmatched = self._sync.unmatched
        total = sum(unmatched.values())
        if total == self._unmatched_total:
            return
        dropped = unmatched - self._unmatched_seen
        self._unmatched_seen, self._unmatched_total = Counter(unmatched), total
        n = sum(dropped.values())
        if n > 0:
            self.counts.rejected['unmatched'] += n - 1
            self._reject('unmatched', ' and '.join(sorted(dropped)) + ' sample',
                         f'{n} sample(s) without a partner within '
                         f'{self.params.sync_tolerance_s * 1e3:g} ms of stamp (waited at most '
                         f'{self.params.max_wait_s:g} s)')

    def _map_and_publish(self, synced: SyncedSample) -> None:
        self.counts.pairs += 1
        stamp = synced.stamp_ns
        p = self.params
        if (self._last_mapped_ns is not None
                and stamp - self._last_mapped_ns > p.continuity_reset_s * _NS):
            self._mapper.reset()
            self.counts.continuity_resets += 1
        wrists = {s: synced.items[f'{s}_wrist'] for s in SIDES}
        elbows = {s: synced.items[f'{s}_elbow'] for s in SIDES if f'{s}_elbow' in synced.items}
        try:
            result = self._mapper.map(wrists, elbows)
        except HdrrtError as err:
            self._reject('mapping_error', f'pair at stamp {stamp} ns', str(err))
            return
        if not result.reachable:
            self._reject('unreachable', f'pair at stamp {stamp} ns', result.detail)
            return
        self.counts.mapped += 1
        self.counts.elbows_used += len(elbows) == len(SIDES)
        if elbows:
            for side, angle in self._mapper.elbow_angle_deg.items():
                self._elbow_stats.add(side, angle)
                if self._bag is not None:
                    self._bag_elbow_stats.add(side, angle)
        self._last_mapped_ns = stamp
        msg = self._joint_msg
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp, _NS)
        msg.position = result.q.tolist()
        out: JointState | bytes = msg
        if self._bag is not None:             # recorded first: what subscribers get is in the bag
            out = serialize_message(msg)      # serialised once, for the bag and the publisher
            try:
                self._bag.write_serialized(DEMONSTRATION_TOPIC, self._now_ns(), out)
                self.counts.recorded[DEMONSTRATION_TOPIC] += 1
            except HdrrtError as err:
                self._bag_failed(err)
        self._publisher.publish(out)
        self.counts.published += 1

    # -- recording ---------------------------------------------------------------------------

    @property
    def bag_path(self) -> Path | None:
        """Return the directory of the bag being recorded, None when idle."""
        bag = self._bag
        return None if bag is None else bag.path

    def _new_bag_path(self) -> Path:
        base = f'{self.params.bag_prefix}_{_utc_now():%Y%m%d_%H%M%S}'
        path, k = self.output_dir / base, 1
        while path.exists():
            k += 1
            path = self.output_dir / f'{base}_{k}'
        return path

    def _recording_metadata(self, counts: RecorderCounts | None, stopped: str = '') -> str:
        doc: dict[str, Any] = {
            'node': self.get_fully_qualified_name(),
            'started_utc': self._bag_started,
            'stopped_utc': stopped,
            'calibration_file': str(Path(os.path.expanduser(self.params.calibration_file))
                                    .absolute()),
            'joint_names': list(self.joint_names),
            'topics': {DEMONSTRATION_TOPIC: 'mapped joint states (header stamp = tracker stamp)',
                       **{t: f'raw {s.replace("_", " ")}'
                          for s, (t, _) in self._raw_topics.items()}},
            'parameters': {f.name: getattr(self.params, f.name)
                           for f in fields(RecorderParams)},
        }
        if counts is not None:
            doc['counts'] = counts.as_dict()
            doc['elbow_angle_deg'] = self._bag_elbow_stats.as_dict()
        return yaml.safe_dump(doc, sort_keys=False)

    def start_recording(self) -> Path:
        """Open a new bag and record into it; return its directory.

        Raises
        ------
        RecorderError
            Already recording, or the bag cannot be created.
        """
        with self._lock:
            if self._bag is not None:
                raise RecorderError(f'already recording to {self._bag.path}; call '
                                    f'~/stop_recording first')
            if self._closed:
                raise RecorderError('the recorder is shutting down')
            self._bag_started = _utc_now().isoformat(timespec='milliseconds')
            bag = BagWriter(self._new_bag_path(), metadata={
                CALIBRATION_KEY: self._raw_bag_calibration,
                CALIBRATION_FILE_KEY: self._calibration_text,
                MAPPING_KEY: self._mapping_text,
                SOURCE_KEY: yaml.safe_dump({
                    'role': self.params.role, 'recorder': self.get_fully_qualified_name(),
                    'started_utc': self._bag_started,
                    'description': 'live recording, mapped by the recorder node'},
                    sort_keys=False),
                RECORDING_KEY: self._recording_metadata(None)},
                flush_period_s=self.params.flush_period_s, fsync=self.params.fsync)
            try:
                bag.open()
                bag.add_topic(DEMONSTRATION_TOPIC, JOINT_STATE)
                for topic, msgtype in self._raw_topics.values():
                    bag.add_topic(topic, msgtype)
            except HdrrtError as err:
                if bag.is_open:
                    bag.close()
                raise RecorderError(f'cannot start recording: {err}') from err
            self._bag = bag
            self._bag_counts = self.counts.snapshot()
            self._bag_elbow_stats = _AngleStats()
            self.get_logger().info(f'recording to {bag.path}')
            return bag.path

    def stop_recording(self) -> str:
        """Finalise the bag being recorded; return a summary (path and counts).

        Raises
        ------
        RecorderError
            Not recording, or the bag cannot be finalised (its data is kept:
            the message says how to recover it).
        """
        with self._lock:
            if self._bag is None:
                raise RecorderError('not recording; call ~/start_recording first')
            return self._finish_recording()

    def _finish_recording(self) -> str:
        bag, self._bag = self._bag, None
        if bag is None:
            return ''
        counts = self.counts.since(self._bag_counts or RecorderCounts())
        stopped = _utc_now().isoformat(timespec='milliseconds')
        try:
            bag.set_custom_data(RECORDING_KEY, self._recording_metadata(counts, stopped))
        except HdrrtError as err:
            self._log().error(f'{bag.path}: counts not stored: {err}')
        bag.close()
        written = bag.message_counts
        raw = {t: n for t, n in written.items() if t != DEMONSTRATION_TOPIC}
        rejected = {r: n for r, n in counts.rejected.items() if n}
        summary = (f'{bag.path}: {written.get(DEMONSTRATION_TOPIC, 0)} mapped joint states on '
                   f'{DEMONSTRATION_TOPIC}, {sum(raw.values())} raw messages '
                   f'({", ".join(f"{t} {n}" for t, n in sorted(raw.items()))}); '
                   f'{counts.pairs} pairs, rejected {rejected or "none"}')
        self._log().info(f'recorded {summary}')
        return summary

    # -- services and timer ------------------------------------------------------------------

    def _trigger(self, what: str, action: Callable[[], Any],
                 response: Trigger.Response) -> Trigger.Response:
        """Answer a Trigger service: success with the action's text, or the refusal."""
        try:
            text = action()
        except HdrrtError as err:
            self.get_logger().warning(f'{what} refused: {err}')
            response.success, response.message = False, str(err)
            return response
        response.success, response.message = True, text
        return response

    def _start_recording_callback(self, request: Trigger.Request,
                                  response: Trigger.Response) -> Trigger.Response:
        return self._trigger('start_recording',
                             lambda: f'recording to {self.start_recording()}', response)

    def _stop_recording_callback(self, request: Trigger.Request,
                                 response: Trigger.Response) -> Trigger.Response:
        return self._trigger('stop_recording', self.stop_recording, response)

    def _flush_callback(self) -> None:
        with self._lock:
            for synced in self._sync.expire(time.monotonic_ns()):
                self._map_and_publish(synced)
            self._count_unmatched()
            bag = self._bag
            if bag is None:
                return
            try:
                # only the flush: rewriting the custom data (~5 ms of YAML) each second
                # delayed the samples queued behind it; the counts are stored at stop
                bag.flush()
            except HdrrtError as err:
                self._bag_failed(err)

    # -- shutdown ----------------------------------------------------------------------------

    def shutdown(self) -> None:
        """Finalise an open bag and log the diagnostic line (idempotent)."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            if self._bag is not None:
                try:
                    self._finish_recording()
                except HdrrtError as err:
                    self._log().error(str(err))
            self._log().info(f'shutdown: {self.counts.summary()}; elbow angle robot vs '
                             f'human [deg]: {self._elbow_stats.summary()}')

    def destroy_node(self) -> None:
        """Finalise an open bag, then destroy the node."""
        self.shutdown()
        super().destroy_node()


def make_executor(node: RecorderNode) -> Any:
    """Return the executor chosen by the node's ``executor`` parameter.

    ``events``: rclpy's (experimental, C++) ``EventsExecutor``. Measured here
    with the recorder at 120 Hz (6 messages and one mapping per pair): about
    20-25 % less CPU than the ``SingleThreadedExecutor`` (0.19 vs 0.41 ms per
    message in a bare subscriber), which is what keeps p99 latency under 20 ms
    when another process takes one of the two cores. Its ``spin()`` busy-waits
    (100 % CPU, timers starved) in this rclpy; ``spin_once(timeout)`` is fine,
    and that is all :func:`main` uses. Falls back to the single-threaded
    executor (with a warning) where rclpy has no ``EventsExecutor``.
    """
    if node.params.executor == 'events':
        try:
            from rclpy.experimental import EventsExecutor
        except ImportError as err:
            node.get_logger().warning(f'executor=events unavailable ({err}); using the '
                                      f'single-threaded executor')
        else:
            return EventsExecutor(context=node.context)
    return SingleThreadedExecutor(context=node.context)


def main(args: Sequence[str] | None = None) -> int:
    """Run the recorder node until SIGINT/SIGTERM; return the exit code.

    The ROS 2 demos' pattern (init, spin, ``KeyboardInterrupt`` /
    ``ExternalShutdownException``), with one change: SIGINT and SIGTERM only
    set a flag that ends the spin loop between two callbacks (rclpy's own
    SIGINT handler raises ``KeyboardInterrupt`` wherever the main thread is,
    e.g. between publishing a mapped state and writing it to the bag:
    measured, 1 of 30 samples lost). The open bag is then finalised with
    further signals ignored, so nothing recorded is lost. A configuration
    error (parameters, ``output_dir``, calibration) ends the process with exit
    code 1 and a message naming the file or field.
    """
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except RuntimeError as err:  # rclpy's RCLError, e.g. a --params-file that is not YAML
        rclpy.logging.get_logger('recorder').fatal(' '.join(str(err).split()))
        return 1
    stop = threading.Event()

    def request_stop(signum: int, frame: Any) -> None:
        stop.set()

    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, request_stop)
    node = None
    code = 0
    try:
        node = RecorderNode()
        executor = make_executor(node)
        executor.add_node(node)
        while not stop.is_set() and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)   # a signal ends the loop within 0.1 s
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except HdrrtError as err:
        rclpy.logging.get_logger('recorder').fatal(str(err))
        code = 1
    finally:
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)   # finalising the bag must not be interrupted
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == '__main__':
    sys.exit(main())

r"""Demonstration recorder node: live human → robot mapping and MCAP recording (Sec. III-A, [1]).

The ROS side of :mod:`hdrrt_ros.capture.live`. The node

* subscribes to the wrist trackers (``geometry_msgs/PoseStamped`` in the
  thorax frame), the gloves (``sensor_msgs/JointState``) and, optionally, the
  elbow trackers, as CDR bytes (checked by
  :func:`~hdrrt_ros.capture.live.pose_from_cdr`; the bag gets them unchanged);
* pairs the left and right samples by header stamp
  (:class:`~hdrrt_ros.capture.live.StampSynchronizer`), maps every pair onto
  the 12 joints of the robot (:class:`~hdrrt_ros.capture.live.LiveMapper`)
  and publishes it as ``sensor_msgs/JointState`` on
  ``recording.publish_topic`` (header stamp = the left wrist sample's stamp);
* while recording (``~/start_recording``, ``~/stop_recording``, both
  ``std_srvs/srv/Trigger``, or from the start with
  ``recording.record_at_start``) writes the mapped joint states on
  ``/demonstration/joint_states`` and every accepted raw tracker and glove
  message into a rosbag2 bag (MCAP, :class:`~hdrrt_ros.io.bags.BagWriter`),
  with the subject calibration and the recorder's counts in the bag's custom
  data (the raw topics and ``hdrrt_ros/calibration`` make it a raw tracker
  bag as well: ``map_bag`` maps it offline to the same joint values). A timer
  flushes the bag every ``recording.flush_period_s``; SIGINT and SIGTERM
  finalise it.

Bad input (NaN, a wrong ``frame_id``, a non-unit quaternion, a stamp that
goes backwards, a sample without partner, an unreachable pose) is a counted
rejection, logged at most once per ``recording.log_throttle_s`` and reason,
never a crash. The counts are logged at shutdown and stored in each bag.

Recovery: a recorder killed with SIGKILL loses at most the data of the last
flush period; ``python -m hdrrt_ros.io.bags reindex BAG`` rebuilds the bag's
``metadata.yaml`` (and custom data) from the MCAP file. File paths come only
from parameters (the services take no arguments). A configuration error
(parameters, ``recording.output_dir``, calibration) ends the process with
:data:`~hdrrt_ros.nodes.runtime.EXIT_CONFIGURATION_ERROR` and a message naming
the file or parameter (:func:`~hdrrt_ros.nodes.runtime.run_node`).

Usage::

    recorder --ros-args --params-file config/recorder.yaml \
        -p recording.calibration_file:=config/calibration/subject62.yaml \
        -p recording.output_dir:=/data/demos
    ros2 service call /recorder/start_recording std_srvs/srv/Trigger
    ros2 service call /recorder/stop_recording std_srvs/srv/Trigger

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import fields
import datetime
from pathlib import Path
import sys
import threading
import time
from typing import Any, Callable, Sequence

from geometry_msgs.msg import PoseStamped
import numpy as np
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
import yaml

from ..capture.live import (AngleStats, build_mapper, DEMONSTRATION_TOPIC,
                            joint_state_from_cdr, pose_from_cdr, read_calibration_text,
                            RecorderCounts, RecorderError, RecorderParams,
                            resolve_calibration_file, RUNTIME_PARAMETERS, StampSynchronizer,
                            SyncedSample, TrackerSample)
from ..core.errors import HdrrtError
from ..io.bags import BagWriter, JOINT_STATE, POSE_STAMPED
from ..io.files import check_writable_dir
from ..robot.description import SIDES
from .parameters import ParamsBinding, refuse_renamed
from .runtime import run_node, Throttle

__all__ = [
    'DEMONSTRATION_TOPIC',
    'NAMESPACE',
    'RENAMED_PARAMETERS',
    'RecorderNode',
    'drain',
    'main',
    'make_executor',
]

NAMESPACE = 'recording'
"""Namespace of the recorder's ROS parameters (``recording.output_dir``, …)."""
RENAMED_PARAMETERS = {f.name: f'{NAMESPACE}.{f.name}' for f in fields(RecorderParams)}
"""Old (flat) parameter name → new name; an old name given at start is refused."""
CALIBRATION_KEY = 'hdrrt_ros/calibration'
"""Custom-data key of the subject calibration (the calibration file format,
:meth:`~hdrrt_ros.capture.mapping.Calibration.to_mapping`, as in the raw tracker bags of
``bvh2bag``), so a recorded bag is a raw tracker bag too (``map_bag``,
:func:`hdrrt_ros.capture.trackers.arm_motion_from_bag`)."""
CALIBRATION_FILE_KEY = 'hdrrt_ros/calibration_file'
"""Custom-data key of the text of the ``recording.calibration_file`` parameter's file, verbatim."""
SOURCE_KEY = 'hdrrt_ros/source'
"""Custom-data key of the recording's role and origin (as in ``bvh2bag``'s bags)."""
MAPPING_KEY = 'hdrrt_ros/mapping'
"""Custom-data key of the mapping set-up (scale, calibration, MappingParams)."""
RECORDING_KEY = 'hdrrt_ros/recording'
"""Custom-data key of the recorder's parameters and counts of one recording."""

_NS = 1_000_000_000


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
        unwritable ``recording.output_dir``, a missing or malformed calibration,
        a parameter given by its old name.
    """

    def __init__(self, node_name: str = 'recorder', **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        refuse_renamed(self, RENAMED_PARAMETERS)
        self._params = ParamsBinding(
            self, NAMESPACE, RecorderParams(), on_change=self._params_changed,
            read_only=[f.name for f in fields(RecorderParams)
                       if f.name not in RUNTIME_PARAMETERS])
        self.params: RecorderParams = self._params.value
        p = self.params
        self.output_dir = check_writable_dir(p.output_dir, what=f'{NAMESPACE}.output_dir',
                                             error=RecorderError)
        self._calibration_text = read_calibration_text(p.calibration_file,
                                                       f'{NAMESPACE}.calibration_file')
        self._mapper = build_mapper(p.calibration_file, p.mapping_file)
        if self._mapper.fallback:
            self.get_logger().warning(self._mapper.fallback)
        self._mapping_text = self._mapper.describe()
        self._raw_bag_calibration = self._mapper.raw_bag_calibration()
        self._elbow_stats = AngleStats()
        self._bag_elbow_stats = AngleStats()
        self.joint_names: tuple[str, ...] = tuple(self._mapper.joint_names)
        self.counts = RecorderCounts()
        self._throttle = Throttle(p.log_throttle_s)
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
        self._warm_up()
        self.get_logger().info(
            f'mapping {p.left_wrist_topic} + {p.right_wrist_topic}'
            f'{" (+ elbows)" if p.use_elbows else ""} in frame {p.frame_id!r} onto '
            f'{len(self.joint_names)} joints, publishing on {self._publisher.topic_name}; '
            f'bags go to {self.output_dir} (services ~/start_recording, ~/stop_recording; '
            f'executor {p.executor})')
        if p.record_at_start:
            self.start_recording()

    # -- parameters --------------------------------------------------------------------------

    def _params_changed(self, params: RecorderParams) -> None:
        """Apply accepted run-time changes (the others are read-only)."""
        with self._lock:
            self.params = p = params
            self._sync.tolerance_ns = round(p.sync_tolerance_s * _NS)
            self._sync.max_wait_ns = round(p.max_wait_s * _NS)
            self._sync.optional_timeout_ns = round(p.elbow_timeout_s * _NS)
            self._throttle.period_s = p.log_throttle_s

    # -- helpers -----------------------------------------------------------------------------

    def _warm_up(self) -> None:
        """Run the per-sample code once so the first real sample pays no set-up cost.

        The first ``serialize_message`` loads the type support, and the first
        mapping builds its work buffers: paid by a real sample, these costs
        leave a backlog behind it (figures in ``docs/nodes.md``).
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
        joint_state_from_cdr(serialize_message(msg))
        pose = PoseStamped()
        pose.header.frame_id = self.params.frame_id
        pose.pose.orientation.w = 1.0
        pose_from_cdr(serialize_message(pose), self.params.frame_id)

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
            stamp, sample, reason, detail = pose_from_cdr(data, self.params.frame_id)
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
            stamp, reason = joint_state_from_cdr(data)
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
            'calibration_file': str(resolve_calibration_file(self.params.calibration_file)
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
            self._bag_elbow_stats = AngleStats()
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
                # only the flush: rewriting the custom data (YAML) each period delays the
                # samples queued behind it; the counts are stored at stop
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

    ``events``: rclpy's (experimental, C++) ``EventsExecutor``, which spends
    less CPU per message than the ``SingleThreadedExecutor`` (figures in
    ``docs/nodes.md``). Its ``spin()`` busy-waits (timers starved) in this
    rclpy; ``spin_once(timeout)`` is fine, and that is all
    :func:`~.runtime.run_node` uses. Falls back to the single-threaded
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


DRAIN_TIMEOUT_S = 5.0
"""Longest time the recorder spends at shutdown on messages already delivered to it [s]."""
DRAIN_IDLE_S = 0.5
"""The drain ends when no message arrived for this long [s]."""


def drain(node: RecorderNode, executor: Any, timeout_s: float = DRAIN_TIMEOUT_S) -> None:
    """Process the messages already delivered to the node (at most ``timeout_s``).

    Called at shutdown, before the bag is finalised: a Ctrl-C right after the
    last tracker message (e.g. when a replay ends) still records it. Ends when
    no message arrived for :data:`DRAIN_IDLE_S` (a loaded machine delivers the
    last queued messages tens of milliseconds apart).
    """
    if executor is None:
        return
    deadline = time.monotonic() + timeout_s
    last, idle_since = -1, time.monotonic()
    while time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.02)
        received = sum(node.counts.received.values())
        if received != last:
            last, idle_since = received, time.monotonic()
        elif time.monotonic() - idle_since > DRAIN_IDLE_S:
            return


def main(args: Sequence[str] | None = None) -> int:
    """Run the recorder node until SIGINT/SIGTERM; return the exit code.

    :func:`~.runtime.run_node`: SIGINT/SIGTERM end the spin loop between two
    callbacks; the messages already delivered are then processed
    (:func:`drain`) and the open bag is finalised, with further signals
    ignored, so nothing received is lost (rclpy's own SIGINT handler lost 1
    sample of 30 between publishing and writing to the bag). A configuration
    error ends the process with :data:`~.runtime.EXIT_CONFIGURATION_ERROR`
    and a message naming the file or parameter.
    """
    return run_node('recorder', RecorderNode, make_executor, args=args,
                    before_shutdown=drain)


if __name__ == '__main__':
    sys.exit(main())

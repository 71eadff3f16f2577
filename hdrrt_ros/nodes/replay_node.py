"""Replay a rosbag2 bag (MCAP) onto ROS 2 topics with its recorded timing.

``ros2 bag play`` is not available as a wheel here, so this console script
(``hdrrt_replay``) plays our bags (``bags/raw``, ``bags/mapped``,
``bags/demonstrations``, recorder bags) e.g. raw tracker bags into the
recorder node. Like ``ros2 bag play`` it

* publishes each message's stored CDR bytes unchanged (header stamps are the
  recorded ones) at its recorded log time offset divided by ``--rate``;
* offers, per topic, the QoS profile the bag's metadata stores
  (``offered_qos_profiles``; rosbag2's rule: one profile, or several equal
  ones, is used as is, otherwise reliable, volatile, keep last 10);
* optionally publishes ``/clock`` (rosgraph_msgs/Clock, bag time) at
  ``--clock HZ``.

Timing: the schedule is absolute, ``t_wall = t0 + (t_log - t_first) / rate``
on the monotonic clock, and the player sleeps until each message's time
(``threading.Event.wait``, so SIGINT/SIGTERM end the wait at once): a late
message never delays the next ones (no drift). The lateness of every
published message (wall time at ``publish`` minus its scheduled time) is
reported as p50/p99/max. Measured here (2 cores shared with other jobs, load
average ~4; ``bags/raw/62_01``, the 4 tracker topics at 120 Hz = 480
messages/s for 9 s, rate 1): lateness p50 0.33-0.50 ms, p99 4.6-6.5 ms, max
6-10 ms in 4 of 5 runs and 70 ms in one (a preempted process); a subscriber
process saw its reception times follow the schedule within p50 0.15-0.19 ms,
p99 5-15 ms. The first message is scheduled after the bag is open and its
first chunk read (opening took ~130 ms of lateness otherwise).

Types are resolved from the bag's metadata (``pkg/msg/Type`` imported as the
Python module ``pkg.msg``); a type whose Python package is not installed is
an error naming the topic and type, before anything is published.

Usage::

    hdrrt_replay bags/raw/62_01 --rate 2 --topics /tracker/left_wrist /tracker/right_wrist
    hdrrt_replay bags/mapped/62_01 --loop --clock 40
    hdrrt_replay bags/raw/62_01 --start-offset 2 --duration 1.5 --wait-for-subscribers 10

Exit codes: 0 when the bag (or the selected window) was played or the player
was stopped by SIGINT/SIGTERM; 2 on bad input (missing bag or
``metadata.yaml``, unknown topic or type, bad option); 1 on a ROS error.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
import importlib
import itertools
import math
import os
import signal
import sys
import threading
import time
from typing import Any, NamedTuple

import numpy as np
import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile,
                       ReliabilityPolicy)
from rclpy.signals import SignalHandlerOptions
from rclpy.utilities import remove_ros_args
from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability

from ..core.errors import HdrrtError
from ..io.bags import corrupted_bag_error, open_bag
from ..io.errors import BagError, BagTopicError

__all__ = [
    'BagPlan',
    'ReplayError',
    'ReplayOptions',
    'ReplayReport',
    'Replayer',
    'ReplayTopic',
    'main',
    'message_class',
    'plan_replay',
    'qos_profile',
]

_NS = 1_000_000_000
_INFINITE_NS = 9223372036 * _NS + 854775807
"""rosbag2's "infinite" QoS duration (``sec: 9223372036, nsec: 854775807``)."""
_DEFAULT_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                          reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)
"""QoS offered when the bag stores no (or conflicting) profiles: rosbag2's default."""
EXIT_OK, EXIT_ERROR, EXIT_BAD_INPUT = 0, 1, 2
_FLAGS = {'start_offset_s': 'start-offset', 'duration_s': 'duration', 'clock_hz': 'clock',
          'wait_for_subscribers_s': 'wait-for-subscribers', 'delay_s': 'delay',
          'progress_period_s': 'progress'}


class ReplayError(HdrrtError):
    """The bag cannot be replayed: bad option, unknown topic, unknown message type."""


# --------------------------------------------------------------------------------------------
# Options and the replay plan (no ROS entities)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ReplayOptions:
    """Options of a replay (the command line flags of the same names).

    Attributes
    ----------
    rate : float
        Playback speed factor (> 0): 2 plays twice as fast.
    loop : bool
        Start again from the window's start after its last message.
    topics : tuple of str
        Topics to play; empty: every topic of the bag.
    start_offset_s : float
        Skip the first ``start_offset_s`` [s] of the bag (log time).
    duration_s : float or None
        Play at most this much bag time [s] from the start offset; None: to the end.
    clock_hz : float
        Publish ``/clock`` (bag time) at this rate [Hz]; 0: no ``/clock``.
    wait_for_subscribers_s : float
        Before playing, wait up to this long [s] until every publisher has a
        subscriber (and then ``delay_s``); 0: do not wait.
    delay_s : float
        Sleep this long [s] before the first message.
    progress_period_s : float
        Print a progress line every this many seconds of wall time; 0: never.
    """

    rate: float = 1.0
    loop: bool = False
    topics: tuple[str, ...] = ()
    start_offset_s: float = 0.0
    duration_s: float | None = None
    clock_hz: float = 0.0
    wait_for_subscribers_s: float = 0.0
    delay_s: float = 0.0
    progress_period_s: float = 5.0

    def __post_init__(self) -> None:
        def check(name: str, value: Any, ok: bool, expected: str) -> None:
            if not ok:
                flag = _FLAGS.get(name, name.replace('_', '-'))
                raise ReplayError(f'--{flag}: {value!r}; expected {expected}')
        finite = (lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)
                  and math.isfinite(v))
        check('rate', self.rate, finite(self.rate) and self.rate > 0, 'a number > 0')
        for name in ('start_offset_s', 'clock_hz', 'wait_for_subscribers_s', 'delay_s',
                     'progress_period_s'):
            value = getattr(self, name)
            check(name, value, finite(value) and value >= 0, 'a number >= 0')
        check('duration_s', self.duration_s, self.duration_s is None
              or (finite(self.duration_s) and self.duration_s > 0), 'a number > 0 [s]')
        object.__setattr__(self, 'topics', tuple(self.topics))


class ReplayTopic(NamedTuple):
    """One topic to replay: name, type, Python message class, offered QoS, count in the bag."""

    name: str
    msgtype: str
    msg_class: type
    qos: QoSProfile
    count: int


class BagPlan(NamedTuple):
    """What a replay plays: the bag, its topics and the log-time window [ns]."""

    bag: str
    topics: tuple[ReplayTopic, ...]
    start_ns: int
    stop_ns: int
    """Exclusive end of the window (log time)."""
    bag_start_ns: int


def message_class(msgtype: str, topic: str = '') -> type:
    """Return the Python class of a ROS 2 message type ``pkg/msg/Type``.

    Raises
    ------
    ReplayError
        The type name is malformed or its Python package is not installed;
        the message names the topic and the type.
    """
    on = f'topic {topic!r}: ' if topic else ''
    parts = msgtype.split('/')
    if len(parts) != 3 or not all(parts) or parts[1] != 'msg':
        raise ReplayError(f'{on}message type {msgtype!r}; expected "pkg/msg/Type"')
    pkg, kind, name = parts
    try:
        module = importlib.import_module(f'{pkg}.{kind}')
        cls = getattr(module, name)
    except (ImportError, AttributeError) as err:
        raise ReplayError(
            f'{on}message type {msgtype} is not available in this Python environment '
            f'({type(err).__name__}: {err}); install or source the package {pkg!r} '
            f'(or leave the topic out with --topics)') from err
    if not hasattr(cls, '_TYPE_SUPPORT') and not hasattr(cls, '__import_type_support__'):
        raise ReplayError(f'{on}{pkg}.{kind}.{name} is not a ROS 2 message class')
    return cls


def _duration(t: Any) -> Duration:
    ns = int(t.sec) * _NS + int(t.nsec)
    return Duration() if ns >= _INFINITE_NS or ns <= 0 else Duration(nanoseconds=ns)


def qos_profile(offered: Sequence[Qos]) -> QoSProfile:
    """Return the QoS profile to publish a recorded topic with (rosbag2's rule).

    One offered profile, or several equal ones, is used as is (rosbag2's
    "infinite" durations become rclpy's defaults); none, or conflicting ones:
    reliable, volatile, keep last 10.
    """
    profiles = list(offered)
    if not profiles or any(p != profiles[0] for p in profiles[1:]):
        return _DEFAULT_QOS
    p = profiles[0]
    history = {QosHistory.KEEP_ALL: HistoryPolicy.KEEP_ALL}.get(p.history,
                                                                HistoryPolicy.KEEP_LAST)
    reliability = {QosReliability.BEST_EFFORT: ReliabilityPolicy.BEST_EFFORT}.get(
        p.reliability, ReliabilityPolicy.RELIABLE)
    durability = {QosDurability.TRANSIENT_LOCAL: DurabilityPolicy.TRANSIENT_LOCAL}.get(
        p.durability, DurabilityPolicy.VOLATILE)
    liveliness = {QosLiveliness.MANUAL_BY_TOPIC: LivelinessPolicy.MANUAL_BY_TOPIC}.get(
        p.liveliness, LivelinessPolicy.AUTOMATIC)
    return QoSProfile(history=history, depth=max(1, int(p.depth or 10)),
                      reliability=reliability, durability=durability,
                      liveliness=liveliness, deadline=_duration(p.deadline),
                      lifespan=_duration(p.lifespan),
                      liveliness_lease_duration=_duration(p.liveliness_lease_duration))


def plan_replay(bag: str | os.PathLike[str], options: ReplayOptions) -> BagPlan:
    """Check a bag and the options, and resolve topics, types and QoS, before any ROS entity.

    Raises
    ------
    BagError
        Missing bag or ``metadata.yaml`` (the message says how ``python -m
        hdrrt_ros.io.bags reindex`` rebuilds it), unreadable MCAP.
    ReplayError
        A ``--topics`` entry that the bag does not hold, a message type that
        is not installed, a window that holds no message.
    """
    with open_bag(bag) as (path, _, reader):
        conns = {c.topic: [] for c in reader.connections}
        for c in reader.connections:
            conns[c.topic].append(c)
        unknown = [t for t in options.topics if t not in conns]
        if unknown:
            present = ', '.join(f'{t} ({cs[0].msgtype})' for t, cs in sorted(conns.items()))
            raise ReplayError(f'{path}: --topics {", ".join(unknown)} not in the bag; topics '
                              f'present: {present}')
        names = list(dict.fromkeys(options.topics)) or sorted(conns)
        topics = []
        for name in names:
            types = sorted({c.msgtype for c in conns[name]})
            if len(types) != 1:
                raise BagTopicError(f'{path}: topic {name!r} is recorded with several types '
                                    f'{types}; expected one')
            offered = [q for c in conns[name]
                       for q in (getattr(c.ext, 'offered_qos_profiles', None) or [])]
            topics.append(ReplayTopic(name, types[0], message_class(types[0], name),
                                      qos_profile(offered),
                                      sum(int(c.msgcount) for c in conns[name])))
        bag_start = int(reader.start_time)
        bag_end = int(reader.end_time)
    start = bag_start + int(round(options.start_offset_s * _NS))
    stop = bag_end + 1
    if options.duration_s is not None:
        stop = min(stop, start + int(round(options.duration_s * _NS)))
    if start >= stop or not any(t.count for t in topics):
        raise ReplayError(f'{path}: no message to play: the bag spans '
                          f'{(bag_end - bag_start) / _NS:.3f} s, --start-offset is '
                          f'{options.start_offset_s:g} s')
    return BagPlan(str(path), tuple(topics), start, stop, bag_start)


def _iter_serialized(plan: BagPlan) -> Iterator[tuple[str, int, bytes]]:
    """Yield (topic, log_time_ns, CDR bytes) of the plan's window in log-time order."""
    wanted = {t.name for t in plan.topics}
    with open_bag(plan.bag) as (path, info, reader):
        conns = [c for c in reader.connections if c.topic in wanted]
        it = reader.messages(connections=conns, start=plan.start_ns, stop=plan.stop_ns)
        while True:
            try:
                item = next(it, None)
            except Exception as err:  # noqa: BLE001 - rosbags/mcap errors are wrapped
                raise corrupted_bag_error(path, info, err) from err
            if item is None:
                return
            conn, t_ns, raw = item
            yield conn.topic, int(t_ns), bytes(raw)


# --------------------------------------------------------------------------------------------
# The player
# --------------------------------------------------------------------------------------------

@dataclass
class ReplayReport:
    """Outcome of a replay: counts, durations and the lateness of the published messages.

    Attributes
    ----------
    counts : dict of str to int
        Messages published per topic.
    passes : int
        Passes started through the window (> 1 with ``--loop``).
    wall_s : float
        Wall time from the first scheduled message to the end [s].
    lateness_ns : ndarray of shape (n_published,)
        Wall time at ``publish`` minus the scheduled time, per message [ns].
    interrupted : bool
        Stopped by a signal (or :meth:`Replayer.stop`) before the end.
    clock_messages : int
        ``/clock`` messages published.
    """

    counts: dict[str, int]
    passes: int = 0
    wall_s: float = 0.0
    lateness_ns: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    interrupted: bool = False
    clock_messages: int = 0

    @property
    def total(self) -> int:
        """Return the number of messages published (all topics)."""
        return sum(self.counts.values())

    def lateness_ms(self) -> tuple[float, float, float]:
        """Return the p50, p99 and maximum lateness [ms] (NaN when nothing was published)."""
        if self.lateness_ns.size == 0:
            return (math.nan,) * 3
        p50, p99 = np.percentile(self.lateness_ns, [50, 99]) * 1e-6
        return float(p50), float(p99), float(self.lateness_ns.max() * 1e-6)

    def summary(self) -> str:
        """Return the text printed at the end: one line per topic, then the totals."""
        lines = [f'  {topic}: {n} messages' for topic, n in self.counts.items()]
        p50, p99, worst = self.lateness_ms()
        how = 'interrupted' if self.interrupted else 'done'
        lines.append(f'{how}: {self.total} messages in {self.wall_s:.3f} s ({self.passes} '
                     f'pass{"es" if self.passes != 1 else ""}); lateness p50 {p50:.3f} ms, '
                     f'p99 {p99:.3f} ms, max {worst:.3f} ms')
        if self.clock_messages:
            lines.append(f'  /clock: {self.clock_messages} messages')
        return '\n'.join(lines)


class Replayer:
    """Publishers of a bag's topics and the scheduling loop that plays them.

    Parameters
    ----------
    plan : BagPlan
        From :func:`plan_replay`.
    options : ReplayOptions
        Rate, loop, clock, waiting.
    context : rclpy.context.Context, optional
        An initialised context (default: the global one).
    out : file-like, optional
        Where progress lines go (default ``sys.stdout``).
    stop_event : threading.Event, optional
        Setting it ends :meth:`run` (e.g. from a signal handler installed
        before the node exists); default: a new event, set by :meth:`stop`.
    """

    def __init__(self, plan: BagPlan, options: ReplayOptions, *, context: Any = None,
                 out: Any = None, stop_event: threading.Event | None = None) -> None:
        self.plan = plan
        self.options = options
        self._out = out if out is not None else sys.stdout
        self._stop = stop_event if stop_event is not None else threading.Event()
        self.node: Node = rclpy.create_node('hdrrt_replay', context=context,
                                            start_parameter_services=False)
        self._pubs = {t.name: self.node.create_publisher(t.msg_class, t.name, t.qos)
                      for t in plan.topics}
        self._clock_pub = None
        if options.clock_hz > 0:
            from rosgraph_msgs.msg import Clock
            self._clock_msg = Clock()
            self._clock_pub = self.node.create_publisher(Clock, '/clock', _DEFAULT_QOS)

    def stop(self) -> None:
        """Ask the scheduling loop to end (thread- and signal-safe); ``run`` returns promptly."""
        self._stop.set()

    def close(self) -> None:
        """Destroy the node and its publishers."""
        self.node.destroy_node()

    def _print(self, text: str) -> None:
        print(text, file=self._out, flush=True)

    def _sleep_until(self, t_ns: int) -> bool:
        """Sleep until monotonic time ``t_ns``; return False when asked to stop."""
        delay = t_ns - time.monotonic_ns()
        if delay > 0:
            self._stop.wait(delay / _NS)
        return not self._stop.is_set()

    def wait_for_subscribers(self, timeout_s: float) -> bool:
        """Wait until every topic's publisher has a subscriber; return whether all have."""
        deadline = time.monotonic() + timeout_s
        while not self._stop.is_set():
            missing = [n for n, p in self._pubs.items() if p.get_subscription_count() == 0]
            if not missing:
                return True
            if time.monotonic() >= deadline:
                self._print(f'hdrrt_replay: no subscriber after {timeout_s:g} s on '
                            f'{", ".join(missing)}; playing anyway')
                return False
            self._stop.wait(0.02)
        return False

    def _publish_clock(self, bag_ns: int) -> None:
        self._clock_msg.clock.sec, self._clock_msg.clock.nanosec = divmod(bag_ns, _NS)
        self._clock_pub.publish(self._clock_msg)

    def run(self) -> ReplayReport:
        """Play the window (repeatedly with ``loop``) until its end or :meth:`stop`.

        Message ``k`` of a pass is published at ``t0 + (t_k - t_start) /
        rate`` on the monotonic clock, ``t0`` being the pass's start; the next
        pass starts right after the last message of the previous one (as
        ``ros2 bag play --loop``).
        """
        opts, plan = self.options, self.plan
        report = ReplayReport(counts={t.name: 0 for t in plan.topics})
        late: list[int] = []
        if opts.wait_for_subscribers_s > 0:
            self.wait_for_subscribers(opts.wait_for_subscribers_s)
        if opts.delay_s > 0:
            self._stop.wait(opts.delay_s)
        clock_period_ns = int(round(_NS / opts.clock_hz)) if self._clock_pub else 0
        span_ns = plan.stop_ns - plan.start_ns
        t_begin = time.monotonic_ns()
        next_progress = t_begin + int(opts.progress_period_s * _NS)
        try:
            while not self._stop.is_set():
                report.passes += 1
                published_in_pass = 0
                messages = _iter_serialized(plan)
                first = next(messages, None)     # the bag is open and its first chunk read
                t0 = next_clock = time.monotonic_ns()
                if first is None:
                    break
                for topic, t_log, raw in itertools.chain([first], messages):
                    target = t0 + int((t_log - plan.start_ns) / opts.rate)
                    while clock_period_ns and next_clock < target:
                        if not self._sleep_until(next_clock):
                            break
                        bag_ns = plan.start_ns + int((next_clock - t0) * opts.rate)
                        self._publish_clock(min(bag_ns, plan.start_ns + span_ns))
                        report.clock_messages += 1
                        next_clock += clock_period_ns
                    if not self._sleep_until(target):
                        break
                    now = time.monotonic_ns()
                    late.append(now - target)
                    self._pubs[topic].publish(raw)
                    report.counts[topic] += 1
                    published_in_pass += 1
                    if opts.progress_period_s and now >= next_progress:
                        next_progress = now + int(opts.progress_period_s * _NS)
                        self._print(f'hdrrt_replay: pass {report.passes}, '
                                    f'{(t_log - plan.bag_start_ns) / _NS:.2f} s of bag time, '
                                    f'{sum(report.counts.values())} messages')
                if self._stop.is_set() or not opts.loop or published_in_pass == 0:
                    break
        finally:
            report.interrupted = self._stop.is_set()
            report.wall_s = (time.monotonic_ns() - t_begin) / _NS
            report.lateness_ns = np.asarray(late, dtype=np.int64)
        return report


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------

def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog='hdrrt_replay',
        description='Replay a rosbag2 bag (MCAP) onto ROS 2 topics with its recorded timing '
                    '(a minimal `ros2 bag play`). ROS arguments (--ros-args ...) are passed '
                    'to rclpy.')
    p.add_argument('bag', help='bag directory (metadata.yaml + .mcap)')
    p.add_argument('-r', '--rate', type=float, default=1.0, help='speed factor (default 1)')
    p.add_argument('-l', '--loop', action='store_true', help='play the bag repeatedly')
    p.add_argument('--topics', nargs='+', default=[], metavar='TOPIC',
                   help='topics to play (default: all)')
    p.add_argument('--start-offset', type=float, default=0.0, metavar='S',
                   help='skip the first S seconds of the bag')
    p.add_argument('--duration', type=float, default=None, metavar='S',
                   help='play at most S seconds of bag time')
    p.add_argument('--clock', type=float, nargs='?', const=40.0, default=0.0, metavar='HZ',
                   help='publish /clock (bag time) at HZ (default 40 when given)')
    p.add_argument('--wait-for-subscribers', type=float, default=0.0, metavar='S',
                   help='wait up to S seconds until every topic has a subscriber')
    p.add_argument('-d', '--delay', type=float, default=0.0, metavar='S',
                   help='sleep S seconds before playing')
    p.add_argument('--progress', type=float, default=5.0, metavar='S',
                   help='progress line every S seconds (0: none; default 5)')
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Replay the bag given on the command line; return the exit code (0, 1 or 2).

    Bad input (missing bag or ``metadata.yaml``, unknown topic or type, bad
    option) is reported on stderr with exit code 2, before any ROS entity is
    created. SIGINT and SIGTERM stop the replay between two messages; the
    summary is printed and the exit code is 0.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = _parser()
    args = parser.parse_args(remove_ros_args(['hdrrt_replay', *argv])[1:])
    try:
        options = ReplayOptions(
            rate=args.rate, loop=args.loop, topics=tuple(args.topics),
            start_offset_s=args.start_offset, duration_s=args.duration, clock_hz=args.clock,
            wait_for_subscribers_s=args.wait_for_subscribers, delay_s=args.delay,
            progress_period_s=args.progress)
        plan = plan_replay(args.bag, options)
    except (BagError, ReplayError) as err:
        print(f'hdrrt_replay: error: {err}', file=sys.stderr)
        return EXIT_BAD_INPUT
    stop = threading.Event()
    previous = {sig: signal.signal(sig, lambda signum, frame: stop.set())
                for sig in (signal.SIGINT, signal.SIGTERM)}
    replayer = None
    try:
        rclpy.init(args=['hdrrt_replay', *argv], signal_handler_options=SignalHandlerOptions.NO)
        replayer = Replayer(plan, options, stop_event=stop)
        print(f'hdrrt_replay: playing {plan.bag} ({len(plan.topics)} topics, '
              f'{(plan.stop_ns - plan.start_ns) / _NS:.3f} s window, rate {options.rate:g}'
              f'{", loop" if options.loop else ""})', flush=True)
        report = replayer.run()
        print(report.summary(), flush=True)
    except BagError as err:                 # e.g. a damaged chunk in the middle of the bag
        print(f'hdrrt_replay: error: {err}', file=sys.stderr)
        return EXIT_BAD_INPUT
    except (HdrrtError, RuntimeError) as err:   # rclpy's RCLError is a RuntimeError
        print(f'hdrrt_replay: error: {type(err).__name__}: {err}', file=sys.stderr)
        return EXIT_ERROR
    finally:
        if replayer is not None:
            replayer.close()
        rclpy.try_shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return EXIT_OK


if __name__ == '__main__':
    sys.exit(main())

"""``hdrrt_replay``: replay a rosbag2 bag (MCAP) onto ROS 2 topics with its recorded timing.

The ROS side of :mod:`hdrrt_ros.io.playback` (what to play is decided there,
from the bag alone). ``ros2 bag play`` is not available as a wheel here, so
this console script plays our bags (``bags/raw``, ``bags/mapped``,
``bags/demonstrations``, recorder bags), e.g. raw tracker bags into the
recorder node. Like ``ros2 bag play`` it

* publishes each message's stored CDR bytes unchanged (header stamps are the
  recorded ones) at its recorded log time offset divided by ``--rate``;
* offers, per topic, the QoS profile the bag's metadata stores
  (``offered_qos_profiles``; rosbag2's rule: one profile, or several equal
  ones, is used as is, otherwise reliable, volatile, keep last 10);
* optionally publishes ``/clock`` (rosgraph_msgs/Clock, bag time) at
  ``--clock HZ``.

Subscribers: before playing it waits up to ``--wait-for-subscribers`` (30 s
by default) until every topic has at least one matched subscriber, so the
first seconds of a bag are not published to nobody. Topics still without one
are named; if no topic has one, nothing is played and the exit code is
:data:`EXIT_NO_SUBSCRIBER`. ``--wait-for-subscribers 0`` plays at once. At the
end it prints per topic the messages published and how many of them were
published while a subscriber was matched.

Timing: the schedule is absolute, ``t_wall = t0 + (t_log - t_first) / rate``
on the monotonic clock, and the player sleeps until each message's time
(``threading.Event.wait``, so SIGINT/SIGTERM end the wait at once): a late
message never delays the next ones (no drift). The lateness of every
published message (wall time at ``publish`` minus its scheduled time) is
reported as p50/p99/max (measured figures: ``docs/recording.md``). The first
message is scheduled after the bag is open and its first chunk read.

Types are resolved from the bag's metadata (``pkg/msg/Type`` imported as the
Python module ``pkg.msg``); a type whose Python package is not installed is
an error naming the topic and type, before anything is published.

Usage::

    hdrrt_replay bags/raw/62_01 --rate 2 --topics /tracker/left_wrist /tracker/right_wrist
    hdrrt_replay bags/mapped/62_01 --loop --clock 40 --wait-for-subscribers 0
    hdrrt_replay bags/raw/62_01 --start-offset 2 --duration 1.5 --wait-for-subscribers 10

Exit codes: :data:`EXIT_OK` (0) when the bag (or the selected window) was
played or the player was stopped by SIGINT/SIGTERM; :data:`EXIT_BAD_INPUT`
(2) on bad input (missing bag or ``metadata.yaml``, unknown topic or type,
bad option); :data:`EXIT_NO_SUBSCRIBER` (3) when nobody subscribed in time;
:data:`EXIT_ERROR` (1) on a ROS error.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
import importlib
import itertools
import signal
import sys
import threading
import time
from typing import Any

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
from ..io.errors import BagError
from ..io.playback import (BagPlan, DEFAULT_WAIT_FOR_SUBSCRIBERS_S, iter_serialized,
                           plan_replay, ReplayError, ReplayOptions, ReplayReport)

__all__ = [
    'DEFAULT_WAIT_FOR_SUBSCRIBERS_S',
    'EXIT_BAD_INPUT',
    'EXIT_ERROR',
    'EXIT_NO_SUBSCRIBER',
    'EXIT_OK',
    'Replayer',
    'main',
    'message_class',
    'qos_profile',
    'resolve_topics',
]

_NS = 1_000_000_000
_INFINITE_NS = 9223372036 * _NS + 854775807
"""rosbag2's "infinite" QoS duration (``sec: 9223372036, nsec: 854775807``)."""
_DEFAULT_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                          reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)
"""QoS offered when the bag stores no (or conflicting) profiles: rosbag2's default."""
EXIT_OK, EXIT_ERROR, EXIT_BAD_INPUT, EXIT_NO_SUBSCRIBER = 0, 1, 2, 3
"""Exit codes: played (or stopped by a signal), ROS error, bad input, nobody subscribed."""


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


def resolve_topics(plan: BagPlan) -> dict[str, tuple[type, QoSProfile]]:
    """Return, per topic of the plan, its Python message class and the QoS to publish with.

    Raises
    ------
    ReplayError
        A message type that is not installed (:func:`message_class`).
    """
    return {t.name: (message_class(t.msgtype, t.name), qos_profile(t.offered))
            for t in plan.topics}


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
        topics = resolve_topics(plan)
        self.node: Node = rclpy.create_node('hdrrt_replay', context=context,
                                            start_parameter_services=False)
        self._pubs = {name: self.node.create_publisher(cls, name, qos)
                      for name, (cls, qos) in topics.items()}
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

    def unsubscribed(self) -> list[str]:
        """Return the topics whose publisher has no matched subscriber now."""
        return [n for n, p in self._pubs.items() if p.get_subscription_count() == 0]

    def wait_for_subscribers(self, timeout_s: float) -> list[str]:
        """Wait until every topic has a subscriber, at most ``timeout_s``; return those without.

        Returns at once (with the topics still without) when asked to stop.
        """
        deadline = time.monotonic() + timeout_s
        missing = self.unsubscribed()
        while missing and not self._stop.is_set() and time.monotonic() < deadline:
            self._stop.wait(0.02)
            missing = self.unsubscribed()
        return missing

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
        report = ReplayReport(counts={t.name: 0 for t in plan.topics},
                              matched={t.name: 0 for t in plan.topics})
        late: list[int] = []
        if opts.wait_for_subscribers_s > 0:
            missing = self.wait_for_subscribers(opts.wait_for_subscribers_s)
            report.unsubscribed = tuple(missing)
            if missing and len(missing) == len(self._pubs):
                self._print(f'hdrrt_replay: no subscriber on any topic after '
                            f'{opts.wait_for_subscribers_s:g} s ({", ".join(missing)}); '
                            f'nothing played. Start the subscribers (e.g. the recorder) '
                            f'first, wait longer with --wait-for-subscribers S, or play to '
                            f'nobody with --wait-for-subscribers 0')
                report.interrupted = self._stop.is_set()
                return report
            if missing:
                self._print(f'hdrrt_replay: no subscriber after '
                            f'{opts.wait_for_subscribers_s:g} s on {", ".join(missing)}; '
                            f'playing anyway')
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
                messages = iter_serialized(plan)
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
                    pub = self._pubs[topic]
                    pub.publish(raw)
                    report.counts[topic] += 1
                    if pub.get_subscription_count() > 0:
                        report.matched[topic] += 1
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
    p.add_argument('--wait-for-subscribers', type=float,
                   default=DEFAULT_WAIT_FOR_SUBSCRIBERS_S, metavar='S',
                   help='wait up to S seconds until every topic has a subscriber (default '
                        f'{DEFAULT_WAIT_FOR_SUBSCRIBERS_S:g}); nobody after S: exit code '
                        f'{EXIT_NO_SUBSCRIBER}, nothing played; 0: play at once')
    p.add_argument('-d', '--delay', type=float, default=0.0, metavar='S',
                   help='sleep S seconds before playing')
    p.add_argument('--progress', type=float, default=5.0, metavar='S',
                   help='progress line every S seconds (0: none; default 5)')
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Replay the bag given on the command line; return the exit code.

    Bad input (missing bag or ``metadata.yaml``, unknown topic or type, bad
    option) is reported on stderr with :data:`EXIT_BAD_INPUT`, before any ROS
    entity is created. Nobody subscribed to any topic within
    ``--wait-for-subscribers``: nothing is played, the topics are named and
    the exit code is :data:`EXIT_NO_SUBSCRIBER`. SIGINT and SIGTERM stop the
    replay between two messages; the summary is printed and the exit code is
    :data:`EXIT_OK`.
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
        plan = plan_replay(args.bag, options,
                           check_topic=lambda t: message_class(t.msgtype, t.name))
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
        wait = options.wait_for_subscribers_s
        print(f'hdrrt_replay: playing {plan.bag} ({len(plan.topics)} topics, '
              f'{(plan.stop_ns - plan.start_ns) / _NS:.3f} s window, rate {options.rate:g}'
              f'{", loop" if options.loop else ""}'
              f'{f"; waiting up to {wait:g} s for subscribers" if wait > 0 else ""})',
              flush=True)
        report = replayer.run()
        if report.unsubscribed and len(report.unsubscribed) == len(plan.topics):
            return EXIT_NO_SUBSCRIBER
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

"""Bag playback without ROS: options, the replay plan of a bag and the report of a replay.

``hdrrt_replay`` (:mod:`hdrrt_ros.nodes.replay_node`) plays our rosbag2 bags
onto ROS 2 topics; what it plays and how is decided here, from the bag alone
(rosbags), before any ROS entity exists: the topics and their types, the QoS
profiles the bag's metadata offers, the log-time window, and the stream of
``(topic, log time, CDR bytes)`` in log-time order.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
import math
import os
from typing import Any, Callable, NamedTuple

import numpy as np
from rosbags.interfaces import Qos

from ..core.errors import HdrrtError
from .bags import corrupted_bag_error, open_bag
from .errors import BagTopicError

__all__ = ['BagPlan', 'DEFAULT_WAIT_FOR_SUBSCRIBERS_S', 'ReplayError', 'ReplayOptions',
           'ReplayReport', 'TopicPlan', 'iter_serialized', 'plan_replay']

_NS = 1_000_000_000
DEFAULT_WAIT_FOR_SUBSCRIBERS_S = 30.0
"""Default of ``--wait-for-subscribers`` [s]: how long a replay waits for its subscribers."""
_FLAGS = {'start_offset_s': 'start-offset', 'duration_s': 'duration', 'clock_hz': 'clock',
          'wait_for_subscribers_s': 'wait-for-subscribers', 'delay_s': 'delay',
          'progress_period_s': 'progress'}


class ReplayError(HdrrtError):
    """The bag cannot be replayed: bad option, unknown topic, unknown message type."""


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
        Before playing, wait up to this long [s] until every topic has at
        least one subscriber (then ``delay_s``); topics still without one are
        reported, and a replay nobody subscribed to is not played. 0: play at
        once, subscribed or not.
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
    wait_for_subscribers_s: float = DEFAULT_WAIT_FOR_SUBSCRIBERS_S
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


class TopicPlan(NamedTuple):
    """One topic to replay: name, type, the QoS profiles the bag offers, its count in the bag."""

    name: str
    msgtype: str
    offered: tuple[Qos, ...]
    count: int


class BagPlan(NamedTuple):
    """What a replay plays: the bag, its topics and the log-time window [ns]."""

    bag: str
    topics: tuple[TopicPlan, ...]
    start_ns: int
    stop_ns: int
    """Exclusive end of the window (log time)."""
    bag_start_ns: int


def plan_replay(bag: str | os.PathLike[str], options: ReplayOptions,
                check_topic: Callable[[TopicPlan], Any] | None = None) -> BagPlan:
    """Check a bag and the options; return the topics, types, offered QoS and the window.

    Raises
    ------
    BagError
        Missing bag or ``metadata.yaml`` (the message says how ``python -m
        hdrrt_ros.io.bags reindex`` rebuilds it), unreadable MCAP, a topic
        recorded with several types.
    ReplayError
        A ``--topics`` entry that the bag does not hold, a window that holds
        no message.
    HdrrtError
        Whatever ``check_topic`` (called on every topic before the window is
        checked, e.g. to resolve its message type) raises.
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
            topics.append(TopicPlan(name, types[0], tuple(offered),
                                    sum(int(c.msgcount) for c in conns[name])))
        if check_topic is not None:
            for topic in topics:
                check_topic(topic)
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


def iter_serialized(plan: BagPlan) -> Iterator[tuple[str, int, bytes]]:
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


@dataclass
class ReplayReport:
    """Outcome of a replay: counts, durations and the lateness of the published messages.

    Attributes
    ----------
    counts : dict of str to int
        Messages published per topic.
    matched : dict of str to int
        Messages published per topic while at least one subscriber was
        matched (the others reached nobody).
    unsubscribed : tuple of str
        Topics that had no subscriber when the replay started.
    passes : int
        Passes started through the window (> 1 with ``--loop``).
    wall_s : float
        Wall time from the first scheduled message to the end [s].
    lateness_ns : ndarray of shape (n_published,)
        Wall time at ``publish`` minus the scheduled time, per message [ns].
    interrupted : bool
        Stopped by a signal (or the player's ``stop``) before the end.
    clock_messages : int
        ``/clock`` messages published.
    """

    counts: dict[str, int]
    matched: dict[str, int] = field(default_factory=dict)
    unsubscribed: tuple[str, ...] = ()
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
        lines = [f'  {topic}: {n} messages, {self.matched.get(topic, 0)} while a subscriber '
                 f'was matched' for topic, n in self.counts.items()]
        p50, p99, worst = self.lateness_ms()
        how = 'interrupted' if self.interrupted else 'done'
        lines.append(f'{how}: {self.total} messages in {self.wall_s:.3f} s ({self.passes} '
                     f'pass{"es" if self.passes != 1 else ""}); lateness p50 {p50:.3f} ms, '
                     f'p99 {p99:.3f} ms, max {worst:.3f} ms')
        if self.clock_messages:
            lines.append(f'  /clock: {self.clock_messages} messages')
        return '\n'.join(lines)

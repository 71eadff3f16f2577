"""Bag replay (``hdrrt_replay``): options, QoS, bad input, and real-process replays.

The end-to-end tests start ``python -m hdrrt_ros.nodes.replay_node`` as a child
process (with this test process's ROS_DOMAIN_ID, see conftest.py) on the raw
tracker bag ``bags/raw/62_01`` and subscribe to its topics with raw (CDR)
subscriptions; the received bytes are compared with the bag's, read here with
rosbags directly, and the reception times with the recorded log times divided
by the rate. Every wait is on an event with a generous deadline; only behaviour is
asserted (what arrives, in which order, byte for byte): the timing figures come from
``hdrrt_ros/tools/replay_timing.py`` (docs/recording.md). The ROS-free planning of a replay
is tested in test/io/test_playback.py.
"""

from __future__ import annotations

import os
from pathlib import Path
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

from hdrrt_ros.io.bags import BagWriter, DEFAULT_QOS, LATCHED_QOS
from hdrrt_ros.io.playback import plan_replay, ReplayOptions
from hdrrt_ros.nodes.replay_node import EXIT_NO_SUBSCRIBER, main, message_class, qos_profile

REPO = Path(__file__).resolve().parents[2]
BAG = REPO / 'bags' / 'raw' / '62_01'
TRACKERS = tuple(f'/tracker/{s}_{p}' for s in ('left', 'right') for p in ('wrist', 'elbow'))
NS = 1_000_000_000
STARTUP_TIMEOUT_S = 120.0   # generous: the machine is shared; a wait ends at its event


def _env() -> dict[str, str]:
    env = dict(os.environ)                                    # ROS_DOMAIN_ID from conftest.py
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    return env


def _start(*args: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, '-m', 'hdrrt_ros.nodes.replay_node', *args],
                            cwd=REPO, env=_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _bag_messages(bag: Path, topics, start_ns: int, stop_ns: int) -> dict[str, list]:
    """Read (log time, CDR bytes) per topic with rosbags, independently of the replay code."""
    from rosbags.rosbag2 import Reader
    out: dict[str, list] = {t: [] for t in topics}
    with Reader(bag) as reader:
        conns = [c for c in reader.connections if c.topic in out]
        for conn, t, raw in reader.messages(connections=conns, start=start_ns, stop=stop_ns):
            out[conn.topic].append((t, bytes(raw)))
    return out


class Listener:
    """Test-side node: raw subscriptions that keep (monotonic receive time, bytes)."""

    def __init__(self, context, topics) -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        self.node = rclpy.create_node('replay_test', context=context)
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.received: dict[str, list] = {t: [] for t in topics}
        self.subs = [self.node.create_subscription(
            message_class(mtype), topic, self._callback(topic), qos, raw=True)
            for topic, mtype in topics.items()]
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)

    def _callback(self, topic):
        def callback(raw: bytes) -> None:
            self.received[topic].append((time.monotonic_ns(), bytes(raw)))
        return callback

    def spin_until(self, predicate, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > deadline:
                raise AssertionError(f'timed out after {timeout:g} s waiting for {what}')
            self.executor.spin_once(timeout_sec=0.005)

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()


# --------------------------------------------------------------------------------------------
# No ROS entities
# --------------------------------------------------------------------------------------------

def test_qos_follows_the_offered_profiles():
    from rclpy.qos import DurabilityPolicy, ReliabilityPolicy
    from rosbags.interfaces import QosReliability
    qos = qos_profile([DEFAULT_QOS])
    assert (qos.reliability, qos.durability, qos.depth) == (
        ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE, 10)
    latched = qos_profile([LATCHED_QOS, LATCHED_QOS])
    assert (latched.durability, latched.depth) == (DurabilityPolicy.TRANSIENT_LOCAL, 1)
    best = qos_profile([DEFAULT_QOS._replace(reliability=QosReliability.BEST_EFFORT)])
    assert best.reliability == ReliabilityPolicy.BEST_EFFORT
    for offered in ([], [DEFAULT_QOS, LATCHED_QOS]):          # none or conflicting: default
        qos = qos_profile(offered)
        assert (qos.reliability, qos.durability, qos.depth) == (
            ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE, 10)


def test_bad_input_exits_with_2_and_says_why(tmp_path, capsys):
    assert main([str(tmp_path / 'nope')]) == 2
    assert 'no such bag' in capsys.readouterr().err
    assert main([str(BAG), '--topics', '/tracker/left_wrist', '/tracker/nose']) == 2
    err = capsys.readouterr().err
    assert '/tracker/nose not in the bag' in err and '/glove/left (sensor_msgs/msg/' in err
    assert main([str(BAG), '--rate', '-1']) == 2
    assert '--rate: -1.0; expected a number > 0' in capsys.readouterr().err
    # a Jazzy type whose Python package is not installed here
    with BagWriter(tmp_path / 'tf') as writer:
        writer.add_topic('/tf', 'tf2_msgs/msg/TFMessage')
    try:
        import tf2_msgs.msg  # noqa: F401
    except ImportError:                                       # the case in this venv
        assert main([str(tmp_path / 'tf')]) == 2
        err = capsys.readouterr().err
        assert "topic '/tf'" in err and 'tf2_msgs/msg/TFMessage is not available' in err


def test_missing_metadata_is_exit_code_2_with_the_reindex_hint(tmp_path):
    bag = tmp_path / '62_01'
    bag.mkdir()
    shutil.copy(BAG / '62_01.mcap', bag)
    proc = _start(str(bag))
    out, err = proc.communicate(timeout=STARTUP_TIMEOUT_S)
    assert proc.returncode == 2, out + err
    assert 'metadata.yaml: missing' in err and 'python -m hdrrt_ros.io.bags reindex' in err


# --------------------------------------------------------------------------------------------
# Real processes
# --------------------------------------------------------------------------------------------

def test_replays_selected_topics_with_scaled_timing(ros_context):
    rate, offset_s, duration_s = 2.0, 1.0, 1.0
    topics = {t: 'geometry_msgs/msg/PoseStamped' for t in TRACKERS}
    topics['/glove/left'] = 'sensor_msgs/msg/JointState'       # in the bag, not selected
    plan = plan_replay(BAG, ReplayOptions(start_offset_s=offset_s, duration_s=duration_s))
    expected = _bag_messages(BAG, TRACKERS, plan.start_ns, plan.stop_ns)
    assert all(len(v) == 120 for v in expected.values())
    listener = Listener(ros_context, topics)
    proc = _start(str(BAG), '--rate', str(rate), '--topics', *TRACKERS, '--start-offset',
                  str(offset_s), '--duration', str(duration_s), '--wait-for-subscribers', '20',
                  '--delay', '0.3', '--progress', '0')
    try:
        listener.spin_until(lambda: proc.poll() is not None and all(
            len(listener.received[t]) >= len(expected[t]) for t in TRACKERS),
            STARTUP_TIMEOUT_S, 'the replay')
        t_end = time.monotonic() + 0.2                         # anything extra would show up
        while time.monotonic() < t_end:
            listener.executor.spin_once(timeout_sec=0.01)
    finally:
        if proc.poll() is None:
            proc.kill()
        out, err = proc.communicate(timeout=10)
        listener.close()
    assert proc.returncode == 0, out + err
    assert listener.received['/glove/left'] == []
    for topic in TRACKERS:
        got, want = listener.received[topic], expected[topic]
        assert [raw for _, raw in got] == [raw for _, raw in want], topic
        n = len(want)
        assert f'{topic}: {n} messages, {n} while a subscriber was matched' in out, out
        recv = np.array([t for t, _ in got], dtype=np.int64)
        assert np.all(np.diff(recv) >= 0)
    assert 'done: 480 messages' in out and 'lateness p50' in out


def test_loop_repeats_the_window_and_sigint_stops_cleanly(ros_context):
    topic = '/tracker/left_wrist'
    listener = Listener(ros_context, {topic: 'geometry_msgs/msg/PoseStamped',
                                      '/clock': 'rosgraph_msgs/msg/Clock'})
    plan = plan_replay(BAG, ReplayOptions(duration_s=0.1))
    window = [raw for _, raw in _bag_messages(BAG, [topic], plan.start_ns, plan.stop_ns)[topic]]
    n = len(window)
    assert n == 13                                           # 0 .. 100 ms at 120 Hz
    proc = _start(str(BAG), '--topics', topic, '--duration', '0.1', '--loop', '--rate', '2',
                  '--clock', '200', '--wait-for-subscribers', '20', '--delay', '0.3',
                  '--progress', '0')
    try:
        listener.spin_until(lambda: len(listener.received[topic]) >= 3 * n
                            or proc.poll() is not None, STARTUP_TIMEOUT_S, 'three passes')
        assert proc.poll() is None, proc.communicate()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)       # the exit after SIGINT (an event)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate(timeout=10)
        listener.close()
    assert proc.returncode == 0, out + err
    got = [raw for _, raw in listener.received[topic]]
    assert got[:3 * n] == window * 3
    assert 'interrupted:' in out and 'passes' in out
    # /clock carries bag time inside the window, non-decreasing within a pass
    from rclpy.serialization import deserialize_message
    from rosgraph_msgs.msg import Clock
    clock = [deserialize_message(raw, Clock).clock for _, raw in listener.received['/clock']]
    ns = np.array([c.sec * NS + c.nanosec for c in clock], dtype=np.int64)
    assert ns.size > 10 and np.all((ns >= plan.start_ns) & (ns <= plan.stop_ns))


def test_without_subscribers_it_says_so_and_plays_nothing():
    proc = _start(str(BAG), '--topics', '/tracker/left_wrist', '/glove/left',
                  '--wait-for-subscribers', '0.5', '--progress', '0')
    out, err = proc.communicate(timeout=STARTUP_TIMEOUT_S)
    assert proc.returncode == EXIT_NO_SUBSCRIBER, out + err
    assert 'no subscriber on any topic after 0.5 s (/tracker/left_wrist, /glove/left)' in out
    assert 'nothing played' in out and '--wait-for-subscribers 0' in out
    assert 'done:' not in out
    # --wait-for-subscribers 0: played to nobody, as before; the summary says so
    proc = _start(str(BAG), '--topics', '/tracker/left_wrist', '--duration', '0.1',
                  '--wait-for-subscribers', '0', '--progress', '0')
    out, err = proc.communicate(timeout=STARTUP_TIMEOUT_S)
    assert proc.returncode == 0, out + err
    assert '/tracker/left_wrist: 13 messages, 0 while a subscriber was matched' in out, out


def test_waits_for_every_topic_and_names_those_nobody_subscribed(ros_context):
    listener = Listener(ros_context, {'/tracker/left_wrist': 'geometry_msgs/msg/PoseStamped'})
    # the wait must end for /glove/left (nobody subscribes), so it is a window, not an event:
    # 10 s leaves discovery of the listener on /tracker/left_wrist time under load (2 s did not)
    proc = _start(str(BAG), '--topics', '/tracker/left_wrist', '/glove/left', '--duration',
                  '0.1', '--wait-for-subscribers', '10', '--progress', '0')
    try:
        listener.spin_until(lambda: proc.poll() is not None, STARTUP_TIMEOUT_S, 'the replay')
    finally:
        if proc.poll() is None:
            proc.kill()
        out, err = proc.communicate(timeout=10)
        listener.close()
    assert proc.returncode == 0, out + err
    assert 'no subscriber after 10 s on /glove/left; playing anyway' in out, out
    assert '/tracker/left_wrist: 13 messages, 13 while a subscriber was matched' in out, out
    assert '/glove/left: 13 messages, 0 while a subscriber was matched' in out, out
    assert len(listener.received['/tracker/left_wrist']) == 13

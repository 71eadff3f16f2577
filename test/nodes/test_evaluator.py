"""Evaluator node: refusals, bursts and end-to-end runs with a real evaluator process.

The end-to-end test publishes a real demonstration (``bags/demonstrations``) as
a ``JointTrajectory`` with its joints in shuffled order *before* the evaluator
starts (transient local: a late evaluator still gets the last plan), starts
``python -m hdrrt_ros.nodes.evaluator_node`` as a child process (with this test
process's ROS_DOMAIN_ID, see conftest.py) and checks the published
HumanLikeness and the ``~/evaluate`` answers against
:func:`hdrrt_ros.core.likeness.evaluate_likeness` of the same path computed
here. Every wait is on an event with a generous deadline; no timing is asserted. The
ROS-free parts (parameters, the scorer and its bounds) are in test/pipeline/test_evaluation.py.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from hdrrt_interfaces.msg import HumanLikeness, MoveItErrorCodes
from hdrrt_interfaces.srv import EvaluatePath

from builtin_interfaces.msg import Time
from trajectory_msgs.msg import JointTrajectory

from hdrrt_ros.core.human_timing import timing_metrics
from hdrrt_ros.core.likeness import evaluate_likeness
from hdrrt_ros.core.synergies import SynergyCells
from hdrrt_ros.nodes.messages import trajectory_to_msg
from hdrrt_ros.nodes.runtime import EXIT_CONFIGURATION_ERROR
from hdrrt_ros.pipeline.error_codes import ErrorCode
from hdrrt_ros.pipeline.evaluation import (DEFAULT_JOINT_NAMES, load_cells,
                                           load_timing_model_file)

REPO = Path(__file__).resolve().parents[2]
DEMONSTRATION = REPO / 'bags' / 'demonstrations' / '62_04_approach'
TOPIC = '/planner/planned_trajectory'
STARTUP_TIMEOUT_S = 60.0
EXIT_TIMEOUT_S = 20.0
EVENT_TIMEOUT_S = 60.0     # generous: the machine is shared; a wait ends at its event


@pytest.fixture(scope='module')
def cells() -> SynergyCells:
    return load_cells('', len(DEFAULT_JOINT_NAMES))[0]


@pytest.fixture(scope='module')
def demonstration():
    from hdrrt_ros.io.demonstrations import load_trial
    trial = load_trial(DEMONSTRATION, joint_names=DEFAULT_JOINT_NAMES)
    return trial.times, trial.q


def _shuffled_msg(rng, times, q, stamp_sec: int) -> JointTrajectory:
    """Return the path as a JointTrajectory whose columns are in a random joint order."""
    perm = rng.permutation(len(DEFAULT_JOINT_NAMES))
    names = [DEFAULT_JOINT_NAMES[i] for i in perm]
    assert names != list(DEFAULT_JOINT_NAMES)
    return trajectory_to_msg(names, times, q[:, perm], stamp=Time(sec=stamp_sec, nanosec=7),
                             frame_id='world')


# --------------------------------------------------------------------------------------------
# Real processes
# --------------------------------------------------------------------------------------------

def _env() -> dict[str, str]:
    env = dict(os.environ)                                    # ROS_DOMAIN_ID from conftest.py
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    return env


def _start(log: Path, *params: str) -> subprocess.Popen:
    args = [sys.executable, '-m', 'hdrrt_ros.nodes.evaluator_node', '--ros-args',
            '--params-file', str(REPO / 'config' / 'evaluator.yaml')]
    for p in params:
        args += ['-p', f'evaluation.{p}']
    with log.open('w') as out:
        return subprocess.Popen(args, cwd=REPO, env=_env(), stdout=out,
                                stderr=subprocess.STDOUT)


def test_unusable_cells_files_stop_the_node_at_start(tmp_path):
    corrupt = tmp_path / 'corrupt.npz'
    corrupt.write_bytes(b'PK\x03\x04 not a zip file')
    truncated = tmp_path / 'truncated.npz'
    data = (REPO / 'config' / 'cells' / 'free_movements.npz').read_bytes()
    truncated.write_bytes(data[:len(data) // 2])
    cases = {'truncated': (f'cells_file:={truncated}', 'truncated.npz', 'not a readable'),
             'missing': (f'cells_file:={tmp_path / "none.npz"}', 'none.npz', 'no such file'),
             'corrupt': (f'cells_file:={corrupt}', 'corrupt.npz', 'not a readable cells file'),
             'joints': ("joint_names:=['a','b']", 'free_movements.npz', 'cells of 12 joints')}
    procs = {k: _start(tmp_path / f'{k}.log', p) for k, (p, _, _) in cases.items()}
    for key, proc in procs.items():
        assert proc.wait(timeout=STARTUP_TIMEOUT_S) == EXIT_CONFIGURATION_ERROR, key
        text = (tmp_path / f'{key}.log').read_text()
        _, name, reason = cases[key]
        assert 'FATAL' in text and name in text and reason in text, text
        assert 'Traceback' not in text, text


class Client:
    """Test-side node: a transient-local trajectory publisher, the result topic, the service."""

    def __init__(self, context, response_depth: int = 10) -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        self.node = rclpy.create_node('evaluator_test', context=context)
        latched = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.pub = self.node.create_publisher(JointTrajectory, TOPIC, latched)
        self.received: list = []
        self.sub = self.node.create_subscription(HumanLikeness, '/evaluator/human_likeness',
                                                 self.received.append, latched)
        # a client sending a burst keeps every response (rclpy's default depth is 10)
        self.evaluate = self.node.create_client(
            EvaluatePath, '/evaluator/evaluate',
            qos_profile=QoSProfile(depth=response_depth, reliability=ReliabilityPolicy.RELIABLE))
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)

    def spin_until(self, predicate, timeout: float, what: str, proc=None, log=None) -> None:
        deadline = time.monotonic() + timeout
        while not predicate():
            if proc is not None and proc.poll() is not None:
                raise AssertionError(f'evaluator exited with {proc.returncode}:\n'
                                     f'{log.read_text()}')
            if time.monotonic() > deadline:
                raise AssertionError(f'timed out after {timeout:g} s waiting for {what}')
            self.executor.spin_once(timeout_sec=0.02)

    def call(self, msg: JointTrajectory) -> EvaluatePath.Response:
        future = self.evaluate.call_async(EvaluatePath.Request(trajectory=msg))
        self.spin_until(future.done, EVENT_TIMEOUT_S, '~/evaluate')
        return future.result()

    def set_parameters(self, **values):
        from rcl_interfaces.srv import SetParameters
        from rclpy.parameter import Parameter
        client = self.node.create_client(SetParameters, '/evaluator/set_parameters')
        self.spin_until(client.service_is_ready, EVENT_TIMEOUT_S, 'set_parameters')
        request = SetParameters.Request(parameters=[
            Parameter(f'evaluation.{k}', value=v).to_parameter_msg()
            for k, v in values.items()])
        future = client.call_async(request)
        self.spin_until(future.done, EVENT_TIMEOUT_S, 'set_parameters')
        return future.result().results

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()


def _assert_same(got_q_p, got_eta, got_length, got_outside, expected) -> None:
    assert 0.0 <= got_q_p <= 1.0
    assert abs(got_q_p - expected.q_p) <= 1e-9
    assert abs(got_length - expected.length) <= 1e-9
    assert abs(got_outside - expected.outside_fraction) <= 1e-9
    np.testing.assert_allclose(np.asarray(got_eta), expected.segment_misalignment,
                               atol=1e-9, rtol=0)


def test_scores_topics_and_requests_and_survives_bad_trajectories(
        ros_context, tmp_path, cells, demonstration):
    rng = np.random.default_rng(11)
    times, q = demonstration
    expected = evaluate_likeness(q, cells)             # the library's Q_P of the same path
    good = _shuffled_msg(rng, times, q, 100)
    client = Client(ros_context)
    client.pub.publish(good)                           # before the evaluator exists
    log = tmp_path / 'evaluator.log'
    proc = _start(log, 'log_throttle_s:=60.0')           # one rejection line in the test
    try:
        client.spin_until(lambda: client.received and client.evaluate.service_is_ready(),
                          STARTUP_TIMEOUT_S, 'the HumanLikeness of the latched trajectory',
                          proc, log)
        msg = client.received[0]
        assert msg.source_topic == TOPIC and msg.header.frame_id == 'world'
        assert (msg.trajectory_stamp.sec, msg.trajectory_stamp.nanosec) == (100, 7)
        assert abs(msg.header.stamp.sec - time.time()) < 60
        _assert_same(msg.human_likeness, msg.misalignment, msg.path_length,
                     msg.outside_fraction, expected)

        res = client.call(good)
        assert res.error_code.val == MoveItErrorCodes.SUCCESS, res.message
        _assert_same(res.human_likeness, res.misalignment, res.path_length,
                     res.outside_fraction, expected)
        assert 'Q_P = ' in res.message
        # Q_L beside Q_P: the shipped model sits beside the shipped cells
        assert 0.0 <= res.local_likeness <= 1.0 and 0.0 <= msg.local_likeness <= 1.0
        assert len(res.local_likeness_segments) == len(res.misalignment)
        # the timing metrics beside them, equal to the library's on the same points
        timing = timing_metrics(times, q, None, load_timing_model_file(''))
        for out in (res, msg):
            assert out.duration == pytest.approx(times[-1] - times[0])
            assert out.speed_profile_correlation == pytest.approx(timing.profile_correlation)
            assert out.peak_to_mean_speed == pytest.approx(timing.peak_to_mean_speed)
            assert out.dimensionless_jerk == pytest.approx(timing.dimensionless_jerk, rel=1e-3)
            assert out.duration_per_length == pytest.approx(timing.duration_per_length)
            assert list(out.demonstrated_duration_per_length) == pytest.approx(
                list(timing.demonstrated_duration_per_length))

        # bad trajectories: the code and a message saying what was wrong
        unknown = _shuffled_msg(rng, times, q, 101)
        unknown.joint_names[3] = 'left_gripper_joint'
        nan = _shuffled_msg(rng, times, q, 102)
        nan.points[5].positions[2] = math.nan
        backwards = _shuffled_msg(rng, times, q, 103)
        backwards.points[4].time_from_start = backwards.points[3].time_from_start
        empty = JointTrajectory(joint_names=list(DEFAULT_JOINT_NAMES))
        single = _shuffled_msg(rng, times[:1], q[:1], 104)
        names = JointTrajectory(joint_names=[f'j{i}' for i in range(80_000)])
        far = trajectory_to_msg(DEFAULT_JOINT_NAMES, [0.0, 1.0],
                                np.vstack([np.zeros(12), np.r_[1e6, np.zeros(11)]]),
                                stamp=Time(sec=106))
        cases = [(names, ErrorCode.INVALID_ROBOT_STATE, 'at most max_joint_names=64'),
                 (far, ErrorCode.INVALID_MOTION_PLAN, 'at most max_samples=100000'),
                 (unknown, ErrorCode.INVALID_ROBOT_STATE, "unknown joint name(s) "
                  "['left_gripper_joint']"),
                 (nan, ErrorCode.INVALID_ROBOT_STATE, 'trajectory point 5: non-finite'),
                 (backwards, ErrorCode.INVALID_MOTION_PLAN, 'point 4'),
                 (empty, ErrorCode.INVALID_MOTION_PLAN, 'no points'),
                 (single, ErrorCode.INVALID_MOTION_PLAN, 'path length 0')]
        for bad, code, text in cases:
            res = client.call(bad)
            assert res.error_code.val == code, res.message
            assert text in res.message and 'expected' in res.message, res.message
            assert math.isnan(res.human_likeness) and len(res.misalignment) == 0

        # on the topic: rejected (nothing published), then a good one is still scored
        for bad, _, _ in cases:
            client.pub.publish(bad)
        again = _shuffled_msg(rng, times, q, 105)
        client.pub.publish(again)
        client.spin_until(lambda: len(client.received) >= 2, EVENT_TIMEOUT_S,
                          'the next HumanLikeness', proc, log)
        assert [m.trajectory_stamp.sec for m in client.received] == [100, 105]
        _assert_same(client.received[1].human_likeness, client.received[1].misalignment,
                     client.received[1].path_length, client.received[1].outside_fraction,
                     expected)
        assert client.call(good).error_code.val == MoveItErrorCodes.SUCCESS

        # run-time parameters: raw Eq. (13) on the vertices; an invalid step is refused
        raw = evaluate_likeness(q, cells, step=None)
        assert raw.q_p != expected.q_p
        assert client.set_parameters(raw_vertices=True)[0].successful
        res = client.call(good)
        _assert_same(res.human_likeness, res.misalignment, res.path_length,
                     res.outside_fraction, raw)
        refused = client.set_parameters(resample_step=0.0)[0]
        assert not refused.successful and 'resample_step' in refused.reason
        # a volatile publisher cannot reach the transient-local subscription: a warning says so
        from rclpy.qos import QoSProfile
        client.node.create_publisher(JointTrajectory, TOPIC, QoSProfile(depth=1))
        client.spin_until(lambda: 'durability:=volatile' in log.read_text(), EVENT_TIMEOUT_S,
                          'the incompatible-QoS warning', proc, log)
    finally:
        client.close()
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=EXIT_TIMEOUT_S)
    text = log.read_text()
    assert code == 0, text
    assert f'rejected trajectory on {TOPIC}' in text, text     # throttled: one line in 1 s
    assert text.count('rejected trajectory on') == 1, text
    assert "rejected {'INVALID_ROBOT_STATE': 6, 'INVALID_MOTION_PLAN': 8}" in text, text
    # every trajectory of this test is stamped in 1970, before the evaluator started
    assert f"from history {{'{TOPIC}': 9}}" in text, text
    assert 'Traceback' not in text, text


def test_every_request_of_a_burst_is_answered(ros_context, tmp_path, demonstration):
    """Bursts of 1 x 40 and 4 x 20 ~/evaluate requests, sent at once: all answered."""
    import threading
    times, q = demonstration
    rng = np.random.default_rng(13)
    good = _shuffled_msg(rng, times, q, 1)
    bad = JointTrajectory(joint_names=[f'j{i}' for i in range(1000)])
    log = tmp_path / 'evaluator.log'
    proc = _start(log)
    clients = [Client(ros_context, response_depth=1000) for _ in range(4)]
    try:
        for c in clients:
            c.spin_until(c.evaluate.service_is_ready, STARTUP_TIMEOUT_S, 'the evaluator',
                         proc, log)
        answers: list[list] = [[] for _ in clients]

        def burst(k: int, n: int) -> None:
            c = clients[k]
            futures = [c.evaluate.call_async(EvaluatePath.Request(
                trajectory=good if i % 2 else bad)) for i in range(n)]
            c.spin_until(lambda: all(f.done() for f in futures), EVENT_TIMEOUT_S,
                         f'{n} answers', proc, log)
            answers[k] = [f.result().error_code.val for f in futures]

        burst(0, 40)
        assert answers[0] == [ErrorCode.INVALID_ROBOT_STATE, ErrorCode.SUCCESS] * 20
        threads = [threading.Thread(target=burst, args=(k, 20)) for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert answers == [[ErrorCode.INVALID_ROBOT_STATE, ErrorCode.SUCCESS] * 10] * 4
    finally:
        for c in clients:
            c.close()
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=EXIT_TIMEOUT_S)
    assert code == 0, log.read_text()

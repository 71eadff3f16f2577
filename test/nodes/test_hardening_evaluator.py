"""The evaluator under bad trajectories, internal errors and a flood.

Bad trajectories of every kind are answered with their code by ``~/evaluate``
and counted; an unexpected error inside the scorer is answered FAILURE and
the node keeps serving; a real evaluator process takes a 2 s flood of 100
trajectories/s of 200 points on its topic while ``~/evaluate`` keeps
answering. Only behaviour is asserted (every call answered, nothing scored
twice, the node alive and clean at exit); throughput, latency and memory are
printed (the figures of record come from ``hdrrt_ros/tools/soak.py``).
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

from hdrrt_interfaces.msg import HumanLikeness, MoveItErrorCodes
from hdrrt_interfaces.srv import EvaluatePath

from trajectory_msgs.msg import JointTrajectory

from hdrrt_ros.pipeline.error_codes import ErrorCode
from hdrrt_ros.pipeline.evaluation import TrajectoryScorer
from hdrrt_ros.nodes.evaluator_node import EvaluatorNode
from hdrrt_ros.nodes.messages import trajectory_to_msg
from hdrrt_ros.pipeline.evaluation import DEFAULT_JOINT_NAMES

REPO = Path(__file__).resolve().parents[2]
TOPIC = '/planner/planned_trajectory'


def _trajectory(rng, n_points: int = 200, stamp: int = 1) -> JointTrajectory:
    """Return a smooth random 200-point path (cumulated small steps) in the joint order."""
    from builtin_interfaces.msg import Time
    q = np.cumsum(rng.normal(0.0, 0.01, (n_points, len(DEFAULT_JOINT_NAMES))), axis=0)
    return trajectory_to_msg(DEFAULT_JOINT_NAMES, 0.01 * np.arange(n_points), q,
                             stamp=Time(sec=stamp))


def _bad_cases(rng):
    good = _trajectory(rng)
    empty = JointTrajectory(joint_names=list(DEFAULT_JOINT_NAMES))
    one = _trajectory(rng, 1)
    wrong = _trajectory(rng)
    wrong.joint_names = wrong.joint_names[:-1] + ['right_gripper_joint']
    duplicate = _trajectory(rng)
    duplicate.joint_names = duplicate.joint_names[:-1] + [duplicate.joint_names[0]]
    nan = _trajectory(rng)
    nan.points[17].positions[3] = math.nan
    backwards = _trajectory(rng)
    backwards.points[9].time_from_start = backwards.points[8].time_from_start
    return good, [('no points', empty, ErrorCode.INVALID_MOTION_PLAN),
                  ('one point', one, ErrorCode.INVALID_MOTION_PLAN),
                  ('unknown joint', wrong, ErrorCode.INVALID_ROBOT_STATE),
                  ('duplicate joint', duplicate, ErrorCode.INVALID_ROBOT_STATE),
                  ('NaN', nan, ErrorCode.INVALID_ROBOT_STATE),
                  ('non-increasing times', backwards, ErrorCode.INVALID_MOTION_PLAN)]


def test_bad_trajectories_and_internal_errors_are_answered_and_counted(ros_context):
    rng = np.random.default_rng(3)
    good, cases = _bad_cases(rng)
    node = EvaluatorNode(context=ros_context)
    try:
        for what, msg, code in cases:
            res = node._evaluate_callback(EvaluatePath.Request(trajectory=msg),
                                          EvaluatePath.Response())
            assert res.error_code.val == code, f'{what}: {res.message}'
            assert 'expected' in res.message and math.isnan(res.human_likeness), what
            node._trajectory_callback(TOPIC, msg)          # logged (throttled), counted
        # a bug inside the scorer (in the scoring process: a scorer without cells): answered
        # FAILURE with its name, counted, still serving
        node.scoring_process.set_scorer(TrajectoryScorer(None, model=node.scorer.model))
        res = node._evaluate_callback(EvaluatePath.Request(trajectory=good),
                                      EvaluatePath.Response())
        node._trajectory_callback(TOPIC, good)
        assert res.error_code.val == MoveItErrorCodes.FAILURE
        assert 'AttributeError' in res.message, res.message
        # the scoring process killed (say by the OOM killer): FAILURE saying so, and the next
        # trajectory is scored by a new one
        node.scoring_process.set_scorer(node.scorer)
        worker = node.scoring_process.worker_pid()
        os.kill(worker, signal.SIGKILL)
        deadline = time.monotonic() + 60.0
        while Path(f'/proc/{worker}').exists() and _state(worker) != 'Z' \
                and time.monotonic() < deadline:
            time.sleep(0.05)
        res = node._evaluate_callback(EvaluatePath.Request(trajectory=good),
                                      EvaluatePath.Response())
        assert res.error_code.val == MoveItErrorCodes.FAILURE
        assert 'scoring process died' in res.message, res.message
        res = node._evaluate_callback(EvaluatePath.Request(trajectory=good),
                                      EvaluatePath.Response())
        assert res.error_code.val == MoveItErrorCodes.SUCCESS, res.message
        assert node.scoring_process.worker_pid() != worker
        rejected = node.counts['rejected']
        assert rejected == {'INVALID_MOTION_PLAN': 6, 'INVALID_ROBOT_STATE': 6, 'FAILURE': 3}
        assert node.counts['received'][TOPIC] == 7 and node.counts['scored']['~/evaluate'] == 1
    finally:
        node.destroy_node()


def _state(pid: int) -> str:
    """Return the state letter of process ``pid`` (``Z``: exited, not yet reaped)."""
    try:
        return Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0]
    except (OSError, IndexError):
        return 'gone'


def _rss_mb(pid: int) -> float:
    for line in Path(f'/proc/{pid}/status').read_text().splitlines():
        if line.startswith('VmRSS:'):
            return int(line.split()[1]) / 1024
    return math.nan


def test_a_flood_of_100_trajectories_per_second_is_handled(ros_context, tmp_path):
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    rng = np.random.default_rng(5)
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    log = tmp_path / 'evaluator.log'
    with log.open('w') as out:
        proc = subprocess.Popen([sys.executable, '-m', 'hdrrt_ros.nodes.evaluator_node',
                                 '--ros-args', '--params-file',
                                 str(REPO / 'config' / 'evaluator.yaml')],
                                cwd=REPO, env=env, stdout=out, stderr=subprocess.STDOUT)
    node = rclpy.create_node('flood_test', context=ros_context)
    executor = SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    pub = node.create_publisher(JointTrajectory, TOPIC, qos)
    scores: list = []
    node.create_subscription(HumanLikeness, '/evaluator/human_likeness', scores.append, qos)
    evaluate = node.create_client(EvaluatePath, '/evaluator/evaluate')
    try:
        deadline = time.monotonic() + 60.0
        while not (evaluate.service_is_ready() and pub.get_subscription_count()):
            assert proc.poll() is None, log.read_text()
            assert time.monotonic() < deadline, 'evaluator did not start'
            executor.spin_once(timeout_sec=0.05)
        messages = [_trajectory(rng, stamp=i) for i in range(10)]
        _, bad = _bad_cases(rng)
        rss0 = _rss_mb(proc.pid)
        sent, latencies = 0, []
        t0 = time.monotonic()
        pending = None
        while time.monotonic() - t0 < 2.0:
            due = t0 + sent / 100.0
            while time.monotonic() < due:
                executor.spin_once(timeout_sec=max(0.0, due - time.monotonic()))
            msg = bad[sent % len(bad)][1] if sent % 10 == 9 else messages[sent % 10]
            pub.publish(msg)
            sent += 1
            if pending is None and sent % 25 == 0:
                pending = (time.monotonic(), evaluate.call_async(
                    EvaluatePath.Request(trajectory=messages[0])))
            if pending is not None and pending[1].done():
                latencies.append(time.monotonic() - pending[0])
                assert pending[1].result().error_code.val == MoveItErrorCodes.SUCCESS
                pending = None
        rate = sent / (time.monotonic() - t0)
        # 5 s for the scores to come in, and up to 60 s for the first (a loaded machine)
        settle, hard = time.monotonic() + 5.0, time.monotonic() + 60.0
        good_sent = sent - sent // 10
        while (len(scores) < good_sent and (time.monotonic() < settle or not scores)
               and time.monotonic() < hard):
            executor.spin_once(timeout_sec=0.05)
        rss1 = _rss_mb(proc.pid)
        print(f'flood: {sent} trajectories at {rate:.0f}/s ({good_sent} valid), '
              f'{len(scores)} scores received, ~/evaluate during the flood: '
              f'{len(latencies)} calls, max {1000 * max(latencies, default=math.nan):.0f} ms; '
              f'evaluator RSS {rss0:.1f} -> {rss1:.1f} MB')
        assert proc.poll() is None
        if pending is not None:                  # the last call is answered too
            deadline = time.monotonic() + 60.0
            while not pending[1].done() and time.monotonic() < deadline:
                executor.spin_once(timeout_sec=0.05)
            assert pending[1].done(), 'a ~/evaluate call during the flood was not answered'
            latencies.append(time.monotonic() - pending[0])
        assert latencies
        assert 0 < len(scores) <= good_sent       # KEEP_LAST may drop under load, never more
    finally:
        node.destroy_node()
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=20)
    text = log.read_text()
    assert code == 0 and 'Traceback' not in text, text
    assert 'shutdown: received' in text, text
    # KEEP_LAST drops messages under load, the bad ones too: the rejections the node counted
    # are the ones it logged
    if 'rejected 0,' not in text:
        assert 'rejected trajectory on' in text and 'INVALID_' in text, text

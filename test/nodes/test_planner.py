"""Planner node end to end: the node in a child process, a client node in this process.

The node is started as ``python -m hdrrt_ros.nodes.planner_node`` with
``config/planner.yaml`` and this test process's ROS_DOMAIN_ID (conftest.py).
Trajectories are checked independently of the planner's code: start, goal,
joint limits, a dense collision check with the scene, increasing times. Every
wait has a deadline.
"""

from __future__ import annotations

import math
from pathlib import Path
import signal
import time

import numpy as np
import pytest
import yaml

from hdrrt_interfaces.action import PlanPath as PlanPathAction
from hdrrt_interfaces.msg import MoveItErrorCodes
from hdrrt_interfaces.srv import PlanPath

from hdrrt_ros.robot.scene import load_assembly_task
from hdrrt_ros.pipeline.planning import PlanningConfig
from hdrrt_ros.nodes.messages import duration_to_seconds

PARAMS = Path(__file__).resolve().parents[2] / 'config' / 'planner.yaml'


@pytest.fixture(scope='module')
def task():
    return load_assembly_task()


@pytest.fixture(scope='module')
def node_process(planner_process):
    """Return the planner node of this module (conftest.py)."""
    return planner_process


@pytest.fixture(scope='module')
def client(planner_client):
    """Return the client node of this module (conftest.py)."""
    return planner_client


def joint_state(names, q):
    from sensor_msgs.msg import JointState
    return JointState(name=list(names), position=[float(x) for x in q])


def plan_request(task, *, start=None, goal=None, planner_id='RRTConnect', budget=5.0,
                 seed=3, names=None):
    names = list(names or task.scene.robot.joint_names)
    request = PlanPath.Request()
    if start is not False:
        q = task.q_start if start is None else start
        request.start = joint_state(names[::-1], np.asarray(q)[::-1])   # order must not matter
    q = task.q_goal if goal is None else goal
    request.goal = joint_state(names, q)
    request.planner_id = planner_id
    request.allowed_planning_time = budget
    request.seed = seed
    return request


def check_trajectory(msg, task, q_start, q_goal):
    """Check a JointTrajectory independently: by name, ends, limits, dense collisions."""
    robot = task.scene.robot
    order = [list(msg.joint_names).index(n) for n in robot.joint_names]
    times = np.array([duration_to_seconds(p.time_from_start) for p in msg.points])
    q = np.array([p.positions for p in msg.points])[:, order]
    v = np.array([p.velocities for p in msg.points])[:, order]
    assert times[0] == 0.0 and np.all(np.diff(times) > 0)
    np.testing.assert_allclose(q[0], q_start, atol=1e-9)
    np.testing.assert_allclose(q[-1], q_goal, atol=1e-9)
    np.testing.assert_allclose(v[[0, -1]], 0.0, atol=1e-9)
    cs = robot.configuration_space()
    assert np.all(q >= cs.lower) and np.all(q <= cs.upper)
    steps = np.maximum(1, np.ceil(np.abs(np.diff(q, axis=0)).max(axis=1) / 0.01)).astype(int)
    dense = np.vstack([q[i] + np.linspace(0, 1, s, endpoint=False)[:, None] * (q[i + 1] - q[i])
                       for i, s in enumerate(steps)] + [q[-1:]])
    valid = task.scene.query(dense).valid
    assert valid.all(), f'{(~valid).sum()} of {len(dense)} dense samples collide'


def test_yaml_defaults_equal_the_dataclasses():
    from dataclasses import fields

    from hdrrt_ros.nodes.memory import MemoryParams
    from hdrrt_ros.pipeline.planning import TASK_FIELD, TASK_HDRRT_STAR
    values = yaml.safe_load(PARAMS.read_text())['planner']['ros__parameters']
    assert set(values) == {'planning', 'hdrrt_star', 'potential_field', 'memory'}
    for namespace, defaults in (('planning', PlanningConfig()), ('hdrrt_star', TASK_HDRRT_STAR),
                                ('potential_field', TASK_FIELD), ('memory', MemoryParams())):
        cls = type(defaults)
        assert set(values[namespace]) == {f.name for f in fields(cls)}
        for f in fields(cls):
            expected = getattr(defaults, f.name)
            got = values[namespace][f.name]
            assert (tuple(got) if isinstance(got, list) else got) == expected, f.name


def test_bad_requests_get_their_code_and_the_node_keeps_serving(client, task, colliding):
    codes = MoveItErrorCodes
    names = list(task.scene.robot.joint_names)
    # no start and no /joint_states yet
    res = client.call(plan_request(task, start=False))
    assert res.error_code.val == codes.START_STATE_INVALID, res.message
    assert '/joint_states' in res.message
    wrong = names.copy()
    wrong[4] = 'left_wrist_9_joint'
    res = client.call(plan_request(task, names=wrong))
    assert res.error_code.val == codes.INVALID_ROBOT_STATE and 'left_wrist_9_joint' in \
        res.message
    res = client.call(plan_request(task, goal=colliding))
    assert res.error_code.val == codes.GOAL_IN_COLLISION, res.message
    res = client.call(plan_request(task, budget=0.0))
    assert res.error_code.val == codes.INVALID_MOTION_PLAN and 'planning time' in res.message
    res = client.call(plan_request(task, planner_id='PRM'))
    assert res.error_code.val == codes.INVALID_GROUP_NAME, res.message
    assert not res.trajectory.points
    # still serving: the start now defaults to the last /joint_states
    client.joint_states.publish(joint_state(names, task.q_start))
    deadline = time.monotonic() + 5.0
    while time.monotonic() < deadline:
        client.executor.spin_once(timeout_sec=0.1)
        res = client.call(plan_request(task, start=False, budget=-1.0))
        if res.error_code.val != codes.START_STATE_INVALID:
            break
    assert res.error_code.val == codes.INVALID_MOTION_PLAN   # the start was taken
    res = client.call(plan_request(task, start=False))
    assert res.error_code.val == codes.SUCCESS, res.message
    check_trajectory(res.trajectory, task, task.q_start, task.q_goal)


@pytest.fixture(scope='module')
def colliding(task):
    rng = np.random.default_rng(7)
    cs = task.scene.robot.configuration_space()
    q = rng.uniform(cs.lower, cs.upper, (50, cs.dim))
    return q[np.flatnonzero(~task.scene.query(q).valid)[0]]


def test_plan_service_returns_a_checked_trajectory(client, task):
    res = client.call(plan_request(task, seed=5))
    assert res.error_code.val == MoveItErrorCodes.SUCCESS, res.message
    assert res.seed == 5
    check_trajectory(res.trajectory, task, task.q_start, task.q_goal)
    m = res.metrics
    assert m.iterations > 0 and m.path_length > 0 and m.path_cost > 0
    assert m.unit_cost == pytest.approx(m.path_cost / m.path_length)
    assert 0.0 <= m.human_likeness <= 1.0 and math.isnan(m.tree_growing_success)
    assert 0.0 <= m.local_likeness <= 1.0
    # the same trajectory on ~/planned_trajectory (transient local)
    deadline = time.monotonic() + 5.0
    while time.monotonic() < deadline and not client.trajectories:
        client.executor.spin_once(timeout_sec=0.1)
    assert client.trajectories
    published = client.trajectories[-1]
    assert len(published.points) == len(res.trajectory.points)


def test_action_feedback_and_cancel_within_a_second(client, task):
    from action_msgs.msg import GoalStatus
    from std_srvs.srv import Trigger
    feedback = []
    goal = PlanPathAction.Goal()
    request = plan_request(task, planner_id='', budget=60.0, seed=4)
    for name in ('start', 'goal', 'planner_id', 'allowed_planning_time', 'seed'):
        setattr(goal, name, getattr(request, name))
    handle = client.wait(client.action.send_goal_async(
        goal, feedback_callback=lambda f: feedback.append(f.feedback)), 10.0)
    assert handle.accepted
    result_future = handle.get_result_async()
    deadline = time.monotonic() + 5.0
    while len(feedback) < 2 and time.monotonic() < deadline:
        client.executor.spin_once(timeout_sec=0.05)
    assert len(feedback) >= 2, 'fewer than 2 feedback messages in 5 s'
    assert feedback[-1].elapsed_time > feedback[0].elapsed_time
    assert feedback[-1].iterations >= feedback[0].iterations > 0
    # best_cost: NaN before the first solution, then the best path's cost (anytime)
    assert all(math.isnan(f.best_cost) or f.best_cost > 0.0 for f in feedback)
    # another service stays responsive during the plan
    t0 = time.monotonic()
    reload = client.wait(client.reload.call_async(Trigger.Request()), 10.0)
    assert reload.success and time.monotonic() - t0 < 3.0, reload.message
    from rcl_interfaces.srv import GetParameters
    params = client.node.create_client(GetParameters, '/planner/get_parameters')
    assert params.wait_for_service(timeout_sec=5.0)
    t0 = time.monotonic()
    got = client.wait(params.call_async(GetParameters.Request(
        names=['hdrrt_star.step_size'])), 5.0)
    assert got.values[0].double_value == 1.0 and time.monotonic() - t0 < 2.0
    t_cancel = time.monotonic()
    client.wait(handle.cancel_goal_async(), 5.0)
    wrapped = client.wait(result_future, 5.0)
    stopped = time.monotonic() - t_cancel
    print(f'cancel -> result: {stopped:.3f} s')
    assert stopped < 1.0, f'the planner stopped {stopped:.2f} s after the cancel'
    assert wrapped.status == GoalStatus.STATUS_CANCELED
    assert wrapped.result.error_code.val == MoveItErrorCodes.PREEMPTED
    assert not wrapped.result.trajectory.points


def test_sigint_shuts_down_cleanly(client, node_process):
    proc, log_path = node_process
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=15) == 0, log_path.read_text()

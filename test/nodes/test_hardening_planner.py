"""The planner node under bad input, parallel clients and clients that go away.

One planner process (``config/planner.yaml``: ``max_queued_requests`` 2) for
the module, with this test process's ROS_DOMAIN_ID (conftest.py). Timing
figures (budget overrun, latencies) are printed, and asserted only loosely:
the bars live in the soak script (``hdrrt_ros/tools/soak.py``).
"""

from __future__ import annotations

import time

from hypothesis import given, HealthCheck, settings, strategies as st
import numpy as np
import pytest

from hdrrt_interfaces.msg import MoveItErrorCodes
from hdrrt_interfaces.srv import PlanPath

from sensor_msgs.msg import JointState
from test_hardening_table import expected_code, pools, random_request  # noqa: F401

from hdrrt_ros.pipeline.error_codes import ErrorCode
from hdrrt_ros.pipeline.planning import PlanningPipeline

#: Answers of valid requests (the planner ran): the outcome rows of docs/error_codes.md.
PLANNED = {ErrorCode.SUCCESS, ErrorCode.TIMED_OUT, ErrorCode.PLANNING_FAILED,
           ErrorCode.INVALID_MOTION_PLAN}


@pytest.fixture(scope='module')
def pipeline() -> PlanningPipeline:
    return PlanningPipeline()


@pytest.fixture(scope='module')
def node_process(planner_process):
    """Return the planner node of this module (conftest.py)."""
    return planner_process


@pytest.fixture(scope='module')
def client(planner_client):
    """Return the client node of this module (conftest.py)."""
    return planner_client


def request(pipeline, *, planner_id='RRTConnect', budget=5.0, seed=3, goal=None):
    q_start, q_goal = pipeline.default_query()
    names = list(pipeline.joint_names)
    msg = PlanPath.Request()
    msg.start = JointState(name=names, position=[float(x) for x in q_start])
    q = q_goal if goal is None else goal
    msg.goal = JointState(name=names, position=[float(x) for x in q])
    msg.planner_id = planner_id
    msg.allowed_planning_time = budget
    msg.seed = seed
    return msg


@settings(derandomize=True, max_examples=30, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(data=st.data())
def test_random_requests_through_the_service(client, pools, data):  # noqa: F811
    """Random requests through the real service: the table's code, or a planning outcome."""
    msg, cases = data.draw(random_request(pools, planners=('RRTConnect',), max_budget=0.5))
    expected = expected_code(cases)
    res = client.wait(client.plan.call_async(msg), 30.0)
    code = ErrorCode(res.error_code.val)
    if expected is None:
        assert code in PLANNED, f'valid request answered {code!r}: {res.message}'
    else:
        assert code is expected, f'{cases}: {code!r}: {res.message}'
        assert res.message and not res.trajectory.points


def test_parallel_clients_are_served_in_order_or_refused_busy(client, pipeline):
    """A long plan, two waiting, one refused "busy"; other services answer meanwhile."""
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import GetParameters, SetParameters
    from std_srvs.srv import Trigger
    t0 = time.monotonic()
    budget = 3.0
    long = client.plan.call_async(request(pipeline, planner_id='HDRRTstar', budget=budget,
                                          seed=4))
    time.sleep(0.3)     # arrival order: long, first, second, refused
    futures = []
    for _ in range(3):
        futures.append(client.plan.call_async(request(pipeline)))
        client.executor.spin_once(timeout_sec=0.1)
    t_busy, busy = client.timed(futures[2], 5.0, t0)
    # bad requests, parameters and reload are answered while the long plan runs
    t1 = time.monotonic()
    t_bad, bad = client.timed(client.plan.call_async(request(pipeline, budget=-1.0)), 5.0, t1)
    t1 = time.monotonic()
    t_get, got = client.timed(client.get_params.call_async(
        GetParameters.Request(names=['planning.max_queued_requests'])), 5.0, t1)
    t1 = time.monotonic()
    t_set, sets = client.timed(client.set_params.call_async(SetParameters.Request(parameters=[
        Parameter(name='hdrrt_star.goal_bias', value=ParameterValue(
            type=ParameterType.PARAMETER_DOUBLE, double_value=0.05))])), 5.0, t1)
    t1 = time.monotonic()
    answered_before_long = not long.done()
    t_reload, reloaded = client.timed(client.reload.call_async(Trigger.Request()), 60.0, t1)
    t_long, long_res = client.timed(long, budget + 60.0, t0)
    t_first, first = client.timed(futures[0], 30.0, t0)
    t_second, second = client.timed(futures[1], 30.0, t0)
    overrun = long_res.metrics.planning_time - budget
    print(f'busy after {t_busy:.3f} s, bad {t_bad:.3f} s, get {t_get:.3f} s, set '
          f'{t_set:.3f} s, reload {t_reload:.3f} s; long answered at {t_long:.2f} s '
          f'(planning overrun {overrun * 1000:.0f} ms), then {t_first:.2f} s, {t_second:.2f} s')
    assert busy.error_code.val == MoveItErrorCodes.FAILURE
    assert busy.message.startswith('busy:') and 'max_queued_requests=2' in busy.message
    # answered while the long plan ran (before its answer): events, not times (the times
    # are hdrrt_probe's and hdrrt_soak's figures)
    assert t_busy < t_long, 'the busy refusal waited for the running plan'
    assert bad.error_code.val == MoveItErrorCodes.INVALID_MOTION_PLAN
    assert got.values[0].integer_value == 2 and sets.results[0].successful
    assert reloaded.success, reloaded.message
    assert answered_before_long, 'a service waited for the running plan'
    # the long plan ran its whole budget (anytime HD-RRT*: solved or timed out, both fine)
    assert long_res.error_code.val in (MoveItErrorCodes.SUCCESS, MoveItErrorCodes.TIMED_OUT), \
        long_res.message
    assert long_res.metrics.planning_time >= budget - 0.05
    assert 0.0 <= overrun < 1.0
    assert first.error_code.val == second.error_code.val == MoveItErrorCodes.SUCCESS
    assert t_long <= t_first <= t_second                     # arrival order
    assert t_long >= budget


def test_a_client_that_went_away_holds_the_queue_for_its_budget_only(client, pipeline,
                                                                     node_process):
    """Run the plan of a gone client for its budget (no way to tell), then the next one."""
    gone = type(client)('hardening_gone')
    assert gone.plan.wait_for_service(timeout_sec=10.0)
    budget = 2.0
    t0 = time.monotonic()
    gone.plan.call_async(request(pipeline, planner_id='HDRRTstar', budget=budget, seed=4))
    deadline = time.monotonic() + 0.5
    while time.monotonic() < deadline:          # let the request go out, then leave
        gone.executor.spin_once(timeout_sec=0.05)
    gone.close()
    t_next, res = client.timed(client.plan.call_async(request(pipeline, seed=5)), 30.0, t0)
    print(f'next client answered {t_next:.2f} s after the gone client\'s request '
          f'(budget {budget} s)')
    assert res.error_code.val == MoveItErrorCodes.SUCCESS, res.message
    assert budget - 0.2 <= t_next <= budget + 5.0
    proc, log_path = node_process
    assert proc.poll() is None
    assert 'Traceback' not in log_path.read_text()
    # still serving normally afterwards
    res = client.wait(client.plan.call_async(request(pipeline, seed=6)), 30.0)
    assert res.error_code.val == MoveItErrorCodes.SUCCESS, res.message
    assert np.isfinite(res.metrics.path_cost)

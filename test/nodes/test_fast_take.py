"""hdrrt_ros.nodes.fast_take: requests counted before conversion, answered through rcl.

One node in this process serves a service that a client of the same node
calls; the test takes each request itself with ``take_request`` (no
executor), so it sees exactly what the node's executor would get.
"""

from __future__ import annotations

import random
import time

import pytest

from hdrrt_interfaces.srv import PlanPath  # noqa: F401 - skip rule of test/conftest.py

from hdrrt_ros.nodes import fast_take
from hdrrt_ros.pipeline.config import PlanningConfig
from hdrrt_ros.pipeline.error_codes import CodedError
from hdrrt_ros.pipeline.requests import check_request_size

ARRAYS = ('name', 'position', 'velocity', 'effort')


@pytest.fixture()
def served(ros_context):
    """Yield (node, service, client, take) where take() waits for one request and takes it."""
    import rclpy
    from hdrrt_interfaces.srv import EvaluatePath
    assert fast_take.available(), fast_take.IMPORT_ERROR
    node = rclpy.create_node('fast_take_test', context=ros_context)
    services = {t: node.create_service(t, f'/fast_take_test/{t.__name__}', lambda q, a: a)
                for t in (PlanPath, EvaluatePath)}
    clients = {t: node.create_client(t, f'/fast_take_test/{t.__name__}') for t in services}
    for client in clients.values():
        assert client.wait_for_service(timeout_sec=20.0)

    def take(srv_type, limit, timeout=20.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            taken = fast_take.take_request(services[srv_type], srv_type.Request, limit)
            if taken is not None:
                return taken
            time.sleep(0.01)
        raise AssertionError(f'no {srv_type.__name__} request within {timeout} s')

    yield node, services, clients, take
    node.destroy_node()


def _plan_request(sizes: dict[str, int], seed: int):
    from sensor_msgs.msg import JointState
    rng = random.Random(seed)
    request = PlanPath.Request(planner_id='RRTConnect', planning_space='full', timing='human')
    for what in ('start', 'goal'):
        state = JointState()
        state.header.frame_id = 'world' * rng.randint(0, 3)
        state.name = [f'joint_{rng.randint(0, 10 ** rng.randint(1, 6))}'
                      for _ in range(sizes.get(f'{what}.name', 0))]
        for array in ARRAYS[1:]:
            n = sizes.get(f'{what}.{array}', 0)
            setattr(state, array, [rng.uniform(-3, 3) for _ in range(n)])
        setattr(request, what, state)
    return request


def test_a_request_within_the_limit_is_converted_and_answered(served, ros_context):
    import rclpy.executors
    node, services, clients, take = served
    sent = _plan_request({'start.name': 12, 'start.position': 12, 'goal.name': 12,
                          'goal.position': 12}, seed=1)
    future = clients[PlanPath].call_async(sent)
    taken = take(PlanPath, 64)
    assert taken.converted
    assert taken.request == sent
    assert taken.sizes['goal.name'][:3] == ('sequence', 12, 12)
    assert taken.sizes['goal.name'][3] == max(len(n) for n in sent.goal.name)
    assert taken.sizes['planner_id'] == ('string', 10, 10, 10)
    assert taken.sent_ns is not None and abs(taken.sent_ns - time.time_ns()) < 60e9
    fast_take.send_response(services[PlanPath], PlanPath.Response(message='answered', seed=7),
                            taken.request_id)
    executor = rclpy.executors.SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    deadline = time.monotonic() + 20.0
    while not future.done() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    executor.remove_node(node)
    assert future.done() and future.result().message == 'answered'
    assert future.result().seed == 7


@pytest.mark.parametrize('seed', range(6))
def test_an_oversize_request_is_refused_from_its_counts_as_if_converted(served, seed):
    """The stand-in gets check_request_size's code and message for the converted request."""
    node, services, clients, take = served
    rng = random.Random(seed)
    config = PlanningConfig()
    limit = config.max_request_joints
    sizes = {f'{w}.{a}': rng.choice((0, 3, 12, limit)) for w in ('start', 'goal') for a in ARRAYS}
    big = rng.sample(sorted(sizes), rng.randint(1, 3))
    for key in big:
        sizes[key] = rng.choice((limit + 1, 1000, 80_000))
    sent = _plan_request(sizes, seed)
    clients[PlanPath].call_async(sent)
    taken = take(PlanPath, limit)
    assert not taken.converted
    assert isinstance(taken.request, fast_take.SizedMessage)
    for key, n in sizes.items():
        assert taken.sizes[key][:3] == ('sequence', n, n)
        assert len(getattr(getattr(taken.request, key.split('.')[0]), key.split('.')[1])) == n
    strings = {'planner_id': sent.planner_id, 'planning_space': sent.planning_space,
               'timing': sent.timing}
    with pytest.raises(CodedError) as converted:
        check_request_size({'start': sent.start, 'goal': sent.goal}, strings, config)
    with pytest.raises(CodedError) as counted:
        r = taken.request
        check_request_size({'start': r.start, 'goal': r.goal},
                           {k: getattr(r, k) for k in strings}, config)
    assert counted.value.code == converted.value.code
    assert str(counted.value) == str(converted.value)
    with pytest.raises(TypeError, match='not converted'):
        taken.request.goal.name[0]
    fast_take.send_response(services[PlanPath], PlanPath.Response(message='refused'),
                            taken.request_id)


def test_sequences_of_messages_are_counted_per_field(served):
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
    from hdrrt_interfaces.srv import EvaluatePath
    node, services, clients, take = served
    lengths = [3, 7, 5, 7, 1]
    request = EvaluatePath.Request()
    request.trajectory = JointTrajectory(
        joint_names=['a', 'bb', 'ccc'],
        points=[JointTrajectoryPoint(positions=[0.1] * n) for n in lengths])
    clients[EvaluatePath].call_async(request)
    taken = take(EvaluatePath, 6)   # 7 positions in a point: beyond the limit
    assert not taken.converted
    assert taken.sizes['trajectory.points'][:3] == ('sequence', 5, 5)
    assert taken.sizes['trajectory.points[].positions'][:3] == ('sequence', 7, sum(lengths))
    assert taken.sizes['trajectory.joint_names'] == ('sequence', 3, 3, 3)
    assert len(taken.request.trajectory.points) == 5
    fast_take.send_response(services[EvaluatePath], EvaluatePath.Response(), taken.request_id)
    clients[EvaluatePath].call_async(request)
    assert take(EvaluatePath, 7).converted


def test_nothing_waiting_gives_none_and_a_wrong_response_type_is_refused(served):
    node, services, clients, take = served
    assert fast_take.take_request(services[PlanPath], PlanPath.Request, 64) is None
    with pytest.raises(TypeError, match='PlanPath_Response'):
        fast_take.send_response(services[PlanPath], PlanPath.Request(), b'\0' * 24)
    with pytest.raises(ValueError, match='request_id has 3 bytes'):
        fast_take.send_response(services[PlanPath], PlanPath.Response(), b'abc')

"""Fixtures for tests that use ROS 2: one ROS_DOMAIN_ID per test process, the planner node.

Localhost-only discovery does not isolate processes on one machine, so every
test process (and the nodes it starts) gets its own domain id in 0–101,
derived from the process id; parallel test runs do not talk to each other.

``planner_process`` starts the planner node as ``python -m
hdrrt_ros.nodes.planner_node`` with ``config/planner.yaml`` (one per test
module); ``planner_client`` is a client node in this process with the plan
service and action, the reload and parameter services, ``/joint_states`` and
the planned-trajectory topic. Every wait has a deadline.
"""

from __future__ import annotations

import os
from pathlib import Path
import signal
import subprocess
import sys
import time

import pytest

REPO = Path(__file__).resolve().parents[2]
PLANNER_PARAMS = REPO / 'config' / 'planner.yaml'
STARTUP_TIMEOUT_S = 40.0


def _domain_id() -> int:
    return 1 + os.getpid() % 100


os.environ['ROS_DOMAIN_ID'] = str(_domain_id())


@pytest.fixture()
def ros_context():
    """Provide an initialised rclpy context, shut down after the test."""
    import rclpy
    context = rclpy.Context()
    rclpy.init(context=context)
    yield context
    rclpy.shutdown(context=context)


@pytest.fixture(scope='module')
def planner_process(tmp_path_factory):
    """Run the planner node in a child process; yield (process, log path); SIGINT at the end."""
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    log_path = tmp_path_factory.mktemp('planner') / 'planner.log'
    log = log_path.open('w')
    proc = subprocess.Popen([sys.executable, '-m', 'hdrrt_ros.nodes.planner_node',
                             '--ros-args', '--params-file', str(PLANNER_PARAMS)],
                            env=env, stdout=log, stderr=subprocess.STDOUT, cwd=str(REPO))
    yield proc, log_path
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=5)
    log.close()


class PlannerClient:
    """Test-side node in its own context: every interface of the planner node."""

    def __init__(self, name: str = 'planner_test') -> None:
        import rclpy
        from rcl_interfaces.srv import GetParameters, SetParameters
        from rclpy.action import ActionClient
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState
        from std_srvs.srv import Trigger
        from trajectory_msgs.msg import JointTrajectory

        from hdrrt_interfaces.action import PlanPath as PlanPathAction
        from hdrrt_interfaces.srv import PlanPath
        self.rclpy = rclpy
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.plan = self.node.create_client(PlanPath, '/planner/plan')
        self.reload = self.node.create_client(Trigger, '/planner/reload_demonstrations')
        self.get_params = self.node.create_client(GetParameters, '/planner/get_parameters')
        self.set_params = self.node.create_client(SetParameters, '/planner/set_parameters')
        self.action = ActionClient(self.node, PlanPathAction, '/planner/plan_path')
        self.joint_states = self.node.create_publisher(JointState, '/joint_states', 10)
        self.trajectories = []
        qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.node.create_subscription(JointTrajectory, '/planner/planned_trajectory',
                                      self.trajectories.append, qos)

    def wait(self, future, timeout: float):
        """Spin until ``future`` is done; fail the test after ``timeout`` seconds."""
        deadline = time.monotonic() + timeout
        while not future.done() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.02)
        assert future.done(), f'no answer within {timeout} s'
        return future.result()

    def timed(self, future, timeout: float, t0: float) -> tuple[float, object]:
        """Wait for ``future``; return (seconds since ``t0``, result)."""
        result = self.wait(future, timeout)
        return time.monotonic() - t0, result

    def call(self, request, timeout: float = 30.0):
        """Call ~/plan and wait for its answer."""
        return self.wait(self.plan.call_async(request), timeout)

    def close(self) -> None:
        """Destroy the node and shut its context down."""
        self.action.destroy()
        self.node.destroy_node()
        self.rclpy.shutdown(context=self.context)


@pytest.fixture(scope='module')
def planner_client(planner_process):
    """Yield a :class:`PlannerClient` once the node serves ~/plan and ~/plan_path."""
    proc, log_path = planner_process
    c = PlannerClient()
    deadline = time.monotonic() + STARTUP_TIMEOUT_S
    while not c.plan.wait_for_service(timeout_sec=0.5):
        assert proc.poll() is None, f'planner exited: {log_path.read_text()}'
        assert time.monotonic() < deadline, f'no ~/plan service: {log_path.read_text()}'
    assert c.action.wait_for_server(timeout_sec=10.0), 'no ~/plan_path action server'
    yield c
    c.close()

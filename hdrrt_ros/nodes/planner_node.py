r"""The planner node: HD-RRT* and the OMPL baselines as a ROS 2 service and action.

Usage::

    ros2 run hdrrt_ros planner --ros-args --params-file config/planner.yaml
    ros2 service call /planner/plan hdrrt_interfaces/srv/PlanPath "{goal: {name: [...], \
        position: [...]}, planner_id: RRTConnect, allowed_planning_time: 5.0}"

On start the node builds a :class:`~hdrrt_ros.pipeline.planning.PlanningPipeline`
from its parameters (robot, scene, demonstration bags, B_k; a configuration
error ends the process with exit code 2, the file or field named) and
offers:

* ``~/plan`` (hdrrt_interfaces/srv/PlanPath) and ``~/plan_path``
  (hdrrt_interfaces/action/PlanPath, feedback about every 0.5 s: iterations,
  best cost, elapsed time, time to first solution, tree size — 0 while the
  planner does not expose it — and cancel, answered PREEMPTED);
* ``~/reload_demonstrations`` (std_srvs/Trigger): read the bags again;
* a subscription to ``/joint_states``: the start of requests whose start is
  empty (none received → START_STATE_INVALID, saying so);
* ``~/planned_trajectory`` (trajectory_msgs/JointTrajectory, reliable,
  transient local, the last ``planning.trajectory_history`` kept for late
  subscribers such as a restarted evaluator): every successful plan.

Bad requests are answered with the codes of the table in
:mod:`hdrrt_ros.pipeline.requests`; malformed joint states (unknown, missing or
duplicate names, NaN, sizes) are refused first, with INVALID_ROBOT_STATE, by
:mod:`hdrrt_ros.nodes.messages`. ``allowed_planning_time`` is used as given:
0 is refused like any budget ≤ 0.

Every request gets an answer: planned, queued, or refused at once. The plan
service and the action's goal, cancel and result services keep up to
``planning.request_queue_depth`` requests in the middleware
(:func:`request_qos`; the default service QoS keeps the last 10 and drops
the oldest of a larger burst silently), and the executor takes them as fast
as its spare threads answer them. Requests beyond the size bounds
(``planning.max_request_joints``, ``planning.max_string_length``) are
refused before their states are read. The plan service's requests are
counted before rclpy converts them (:mod:`~hdrrt_ros.nodes.fast_take`): one
with more than ``planning.max_request_joints`` entries in a start or goal
array is refused from its counts, never converted into Python objects, so
that the requests behind it do not wait for that conversion.

Concurrency: a MultiThreadedExecutor
(:class:`~hdrrt_ros.nodes.runtime.ArrivalTimedExecutor`: the log line of a
``~/plan`` answer also gives the time since the request reached the node) of
``planning.max_queued_requests + 1 + 4`` threads (:func:`executor_threads`);
the plan service, the action, reload and joint states sit in a reentrant
callback group, parameters in the node's default group. Service and action
plans share the pipeline's queue: one runs, at most ``max_queued_requests``
(default 2, read-only at run time) wait and are served in arrival order, and
a further valid request is answered at once with FAILURE and a message
starting with ``busy:`` (an action goal is accepted and aborted with that
result). So at most ``max_queued_requests + 1`` threads ever block on plans
and four stay free for parameters, reload, cancels, joint states and
refusals: none of them waits for a long plan. A cancelled action goal stops
its planner within one iteration, or leaves the queue within 0.05 s if it
was waiting (PREEMPTED).

A service client that goes away cannot be detected (rclpy tells a service
server nothing about its clients): its plan runs until its budget
(``allowed_planning_time``, plus the time parameterisation of a found path),
the answer is then dropped by the middleware, and the next request in the
queue starts right after. The queue therefore stays bounded by the budgets
of the requests in it; clients that may give up should send short budgets or
use the action, whose cancel stops the planner.

Memory: the process limits glibc's malloc arenas and trims the heap after
each plan (``memory.*``), and loads a Fast DDS profile that allocates
sample buffers per sample, so that bursts, 80 000-name requests and the
trajectory history do not ratchet its resident memory up
(:mod:`hdrrt_ros.nodes.memory`).

The full table of codes is ``docs/error_codes.md``. SIGINT/SIGTERM cancel
running and waiting plans and shut the node down.
"""

from __future__ import annotations

from dataclasses import fields
import sys
import threading
import time
from typing import Any, Sequence

from hdrrt_interfaces.action import PlanPath as PlanPathAction
from hdrrt_interfaces.srv import PlanPath
from rcl_interfaces.msg import SetParametersResult
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory

from ..pipeline.error_codes import CodedError, ErrorCode
from ..core.errors import HdrrtError
from ..core.field import PotentialFieldParams
from ..core.planners.hdrrt_star import HdrrtStarParams
from ..pipeline.config import PlanningConfig, TASK_FIELD, TASK_HDRRT_STAR
from ..pipeline.outcome import PlanOutcome, PlanProgress
from ..pipeline.planning import PlanningPipeline
from ..pipeline.requests import check_request_size, PlanRequest
from .memory import (apply_malloc_params, dds_memory_env, memory_report_from_env, MemoryParams,
                     trim_malloc)
from .messages import positions_from_joint_state, trajectory_to_msg
from .parameters import ParamsBinding
from . import fast_take
from .runtime import ArrivalTimedExecutor, request_arrival_ns, request_sent_ns, run_node

__all__ = ['PlannerNode', 'SPARE_THREADS', 'executor_threads', 'request_from_msg',
           'request_qos', 'fill_response', 'main']

#: Parameters read once at start (files): changing them needs a restart.
_READ_ONLY = ('scene_file', 'urdf_file', 'robot_description_file', 'scene_backend',
              'joint_limits_file', 'cells_file', 'likeness_cost_file', 'timing_model_file',
              'max_queued_requests', 'trajectory_history',
              'request_queue_depth', 'action_result_timeout_s')
#: Executor threads beyond those a full plan queue blocks (parameters, reload, refusals).
SPARE_THREADS = 4
_NO_JOINT_STATES = ('the request\'s start is empty and no /joint_states message has been '
                    'received yet; give a start state or publish /joint_states')


def executor_threads(config: PlanningConfig) -> int:
    """Return the executor's thread count: the plans a full queue blocks, plus spares."""
    return config.max_queued_requests + 1 + SPARE_THREADS


def request_qos(config: PlanningConfig) -> QoSProfile:
    """Return the QoS of the plan service and the action's services.

    Reliable, volatile, with a history of ``request_queue_depth``: requests
    wait in the middleware until an executor thread takes them, and the
    default service QoS (keep last 10) drops the oldest of a burst of more
    than 10 without a trace. The same depth bounds the responses a writer
    keeps for a client that has not read them yet.
    """
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=config.request_queue_depth,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


_DEFAULT_CONFIG = PlanningConfig()


def _ms_since(t0: float) -> str:
    """``<t> ms`` since ``t0`` (perf_counter), and since the request's arrival and sending."""
    text = f'{1000 * (time.perf_counter() - t0):.1f} ms'
    arrival, sent, now = request_arrival_ns(), request_sent_ns(), time.time_ns()
    if arrival is not None:
        text += f' ({(now - arrival) / 1e6:.1f} ms since arrival'
        if sent is not None:
            text += f', {(now - sent) / 1e6:.1f} ms since sent'
        text += ')'
    return text


def _is_empty(msg: JointState) -> bool:
    return not msg.name and not msg.position


def request_from_msg(request: Any, joint_names: Sequence[str],
                     last_joint_state: JointState | None,
                     config: PlanningConfig | None = None) -> PlanRequest:
    """Build a core :class:`PlanRequest` from a PlanPath request (service or action goal).

    The sizes are checked first (:func:`~hdrrt_ros.pipeline.requests.check_request_size`
    with the bounds of ``config``, the defaults when None), then the states.

    Raises
    ------
    CodedError
        For a request beyond the size bounds.
    MessageError
        For a malformed start or goal JointState (INVALID_ROBOT_STATE).
    """
    check_request_size({'start': request.start, 'goal': request.goal},
                       {'planner_id': request.planner_id,
                        'planning_space': request.planning_space,
                        'timing': request.timing},
                       config if config is not None else _DEFAULT_CONFIG)
    q_start = None
    reason = 'the request has no start state'
    if not _is_empty(request.start):
        q_start = positions_from_joint_state(request.start, joint_names, what='start')
    elif last_joint_state is not None:
        q_start = positions_from_joint_state(last_joint_state, joint_names,
                                             what='start (the last /joint_states)')
    else:
        reason = _NO_JOINT_STATES
    q_goal = None
    if not _is_empty(request.goal):
        q_goal = positions_from_joint_state(request.goal, joint_names, what='goal')
    return PlanRequest(
        q_goal=q_goal, q_start=q_start, planner_id=request.planner_id,
        planning_space=request.planning_space, time_limit_s=float(request.allowed_planning_time),
        stop_at_first_solution=bool(request.stop_at_first_solution),
        velocity_scaling=float(request.max_velocity_scaling_factor),
        acceleration_scaling=float(request.max_acceleration_scaling_factor),
        seed=None if request.seed < 0 else int(request.seed), timing=str(request.timing),
        start_missing_reason=reason)


def fill_response(response: Any, outcome: PlanOutcome, joint_names: Sequence[str],
                  trajectory: JointTrajectory | None = None) -> Any:
    """Copy a :class:`PlanOutcome` into a PlanPath response (service or action result).

    ``trajectory`` is the message published on ``~/planned_trajectory`` for this
    outcome: the response carries the same message (same header stamp), so a
    client can match the evaluator's HumanLikeness (``trajectory_stamp``) to it.
    """
    response.error_code.val = int(outcome.code)
    response.message = outcome.message
    response.seed = -1 if outcome.seed is None else int(outcome.seed)
    traj = outcome.trajectory
    if outcome.success and traj is not None:
        response.trajectory = trajectory if trajectory is not None else trajectory_to_msg(
            joint_names, traj.times, traj.positions, traj.velocities, traj.accelerations)
    m, out = outcome.metrics, response.metrics
    out.planning_time = float(m.planning_time_s)
    out.time_to_first_solution = float(m.time_to_first_solution_s)
    out.iterations = max(0, int(m.iterations))
    out.tree_size = max(0, int(m.tree_size))
    out.tree_growing_success = float(m.tree_growing_success)
    out.path_length = float(m.path_length)
    out.joint_movement = float(m.joint_movement)
    out.path_cost = float(m.path_cost)
    out.unit_cost = float(m.unit_cost)
    out.human_likeness = float(m.human_likeness)
    out.local_likeness = float(m.local_likeness)
    out.timing = m.timing
    out.time_stretch = float(m.time_stretch)
    out.trajectory_duration = float(m.trajectory_duration)
    return response


class PlannerNode(Node):
    """ROS 2 front end of :class:`PlanningPipeline` (see the module docstring).

    Raises
    ------
    HdrrtError
        At construction: an invalid parameter or a file that cannot be loaded.
    """

    def __init__(self, node_name: str = 'planner', **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        self._config = ParamsBinding(self, 'planning', PlanningConfig(),
                                     on_change=self._config_changed)
        self._planner_params = ParamsBinding(self, 'hdrrt_star', TASK_HDRRT_STAR,
                                             on_change=self._planner_params_changed)
        self._field_params = ParamsBinding(self, 'potential_field', TASK_FIELD,
                                           on_change=self._field_params_changed)
        self._memory = ParamsBinding(self, 'memory', MemoryParams(),
                                     read_only=[f.name for f in fields(MemoryParams)])
        memory = apply_malloc_params(self._memory.value)
        self._memory_report = memory_report_from_env(self.get_logger().info)
        self.add_on_set_parameters_callback(self._refuse_read_only)
        self.pipeline = PlanningPipeline(self._config.value,
                                         hdrrt_star=self._planner_params.value,
                                         field_params=self._field_params.value)
        self.joint_names = self.pipeline.joint_names
        self._lock = threading.Lock()
        self._last_joint_state: JointState | None = None
        self._cancels: dict[bytes, threading.Event] = {}
        self._running: set[threading.Event] = set()
        # plans wait in the pipeline's bounded queue, not in the middleware's: a
        # reentrant group lets every request reach it (answered or refused "busy")
        self._reentrant = ReentrantCallbackGroup()
        qos = QoSProfile(depth=self._config.value.trajectory_history,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self._trajectory_pub = self.create_publisher(JointTrajectory, '~/planned_trajectory',
                                                     qos)
        self._joint_state_sub = self.create_subscription(
            JointState, '/joint_states', self._joint_state_callback, 10,
            callback_group=self._reentrant)
        requests = request_qos(self.pipeline.config)
        self._plan_service = self.create_service(PlanPath, '~/plan', self._plan_callback,
                                                 qos_profile=requests,
                                                 callback_group=self._reentrant)
        self._reload_service = self.create_service(Trigger, '~/reload_demonstrations',
                                                   self._reload_callback,
                                                   callback_group=self._reentrant)
        self._action = ActionServer(self, PlanPathAction, '~/plan_path',
                                    execute_callback=self._execute_callback,
                                    goal_callback=self._goal_callback,
                                    cancel_callback=self._cancel_callback,
                                    goal_service_qos_profile=requests,
                                    result_service_qos_profile=requests,
                                    cancel_service_qos_profile=requests,
                                    result_timeout=self.pipeline.config.action_result_timeout_s,
                                    callback_group=self._reentrant)
        p = self.pipeline
        self.get_logger().info(
            f'scene {p.task.name!r} ({p.task.path}), {len(p.trials)} demonstrations, '
            f'B_{p.subspace.dim}; Q_P {"on" if p.cells is not None else "off"}; services '
            f'{self._plan_service.srv_name}, action ~/plan_path, ~/reload_demonstrations; '
            f'queue: 1 running + {p.config.max_queued_requests} waiting; {memory}')

    # -- parameters --------------------------------------------------------------------
    def _refuse_read_only(self, parameters: list[Parameter]) -> SetParametersResult:
        fixed = [q.name for q in parameters if q.name.startswith('planning.')
                 and q.name[len('planning.'):] in _READ_ONLY]
        if fixed:
            return SetParametersResult(
                successful=False,
                reason=f'{fixed} are read when the node starts: restart it to change them')
        return SetParametersResult(successful=True)

    def _config_changed(self, config: PlanningConfig) -> None:
        self.pipeline.config = config
        self.get_logger().info('planning parameters changed (demonstrations, roles and '
                               'synergies apply at the next ~/reload_demonstrations)')

    def _planner_params_changed(self, params: HdrrtStarParams) -> None:
        self.pipeline.set_planner_params(params)

    def _field_params_changed(self, params: PotentialFieldParams) -> None:
        self.pipeline.set_field_params(params)

    # -- callbacks ---------------------------------------------------------------------
    def _joint_state_callback(self, msg: JointState) -> None:
        with self._lock:
            self._last_joint_state = msg

    @property
    def plan_service(self) -> Any:
        """Return the ``~/plan`` service (its executor counts its requests: :func:`main`)."""
        return self._plan_service

    def _core_request(self, request: Any) -> PlanRequest:
        with self._lock:
            last = self._last_joint_state
        return request_from_msg(request, self.joint_names, last, self.pipeline.config)

    def _run(self, plan_request: PlanRequest,
             t0: float) -> tuple[PlanOutcome, JointTrajectory | None]:
        """Plan with a cancel event that shutdown can set; return the published trajectory.

        ``t0`` is the ``perf_counter`` time the callback started: the log line gives the
        time from there to the answer.
        """
        if plan_request.cancel is None:
            plan_request.cancel = threading.Event()
        with self._lock:
            self._running.add(plan_request.cancel)
        try:
            outcome = self.pipeline.plan(plan_request)
        finally:
            with self._lock:
                self._running.discard(plan_request.cancel)
            if self._memory.value.trim_after_request:
                trim_malloc()    # the plan's freed numpy buffers go back to the system
        message = None
        if outcome.success and outcome.trajectory is not None:
            traj = outcome.trajectory
            message = trajectory_to_msg(
                self.joint_names, traj.times, traj.positions, traj.velocities,
                traj.accelerations, stamp=self.get_clock().now().to_msg())
            self._trajectory_pub.publish(message)
        elapsed = _ms_since(t0)
        if outcome.success:
            self.get_logger().info(f'SUCCESS in {elapsed}: {outcome.message}')
        else:
            self.get_logger().warning(f'{outcome.code.name} in {elapsed}: {outcome.message}')
        return outcome, message

    def _plan_safely(self, request: Any, cancel: threading.Event | None = None,
                     feedback: Any = None) -> tuple[PlanOutcome, JointTrajectory | None]:
        """Convert and plan; refused messages and unexpected errors become coded answers."""
        t0 = time.perf_counter()
        try:
            plan_request = self._core_request(request)
            plan_request.cancel = cancel
            plan_request.progress_callback = feedback
            return self._run(plan_request, t0)
        except CodedError as err:    # refused by the size bounds or the message checks
            self.get_logger().warning(f'{err.code.name} in {_ms_since(t0)}: {err}')
            return PlanOutcome(err.code, str(err)), None
        except Exception as err:   # noqa: BLE001 - the node keeps serving
            self.get_logger().error(f'FAILURE: unexpected {type(err).__name__}: {err}')
            return PlanOutcome(ErrorCode.FAILURE,
                               f'internal error {type(err).__name__}: {err}'), None

    def _plan_callback(self, request: PlanPath.Request,
                       response: PlanPath.Response) -> PlanPath.Response:
        outcome, message = self._plan_safely(request)
        return fill_response(response, outcome, self.joint_names, message)

    def _goal_callback(self, goal_request: Any) -> GoalResponse:
        return GoalResponse.ACCEPT

    def _cancel_callback(self, goal_handle: Any) -> CancelResponse:
        with self._lock:
            event = self._cancels.get(bytes(goal_handle.goal_id.uuid))
        if event is not None:
            event.set()
        return CancelResponse.ACCEPT

    def _execute_callback(self, goal_handle: Any) -> PlanPathAction.Result:
        key = bytes(goal_handle.goal_id.uuid)
        cancel = threading.Event()
        with self._lock:
            self._cancels[key] = cancel
        result = PlanPathAction.Result()

        def feedback(progress: PlanProgress) -> None:
            msg = PlanPathAction.Feedback()
            msg.iterations = max(0, int(progress.iterations))
            msg.best_cost = float(progress.best_cost)
            msg.elapsed_time = float(progress.elapsed_s)
            msg.time_to_first_solution = float(progress.time_to_first_solution_s)
            msg.tree_size = max(0, int(progress.tree_size or 0))
            goal_handle.publish_feedback(msg)

        try:
            if goal_handle.is_cancel_requested:
                cancel.set()
            outcome, message = self._plan_safely(goal_handle.request, cancel, feedback)
        finally:
            with self._lock:
                self._cancels.pop(key, None)
        fill_response(result, outcome, self.joint_names, message)
        if outcome.code is ErrorCode.PREEMPTED and goal_handle.is_cancel_requested:
            goal_handle.canceled()
        elif outcome.success:
            goal_handle.succeed()
        else:
            goal_handle.abort()
        return result

    def _reload_callback(self, request: Trigger.Request,
                         response: Trigger.Response) -> Trigger.Response:
        try:
            s = self.pipeline.reload_demonstrations()
        except HdrrtError as err:
            response.success, response.message = False, f'{err} (kept the previous ones)'
            self.get_logger().error(response.message)
            return response
        response.success = True
        response.message = (f'{len(s.trials)} demonstrations ({s.samples} samples: '
                            f'{", ".join(s.trials)}), B_{s.synergy_dimension} '
                            f'({100 * s.explained_variance:.1f} % of the variance)')
        self.get_logger().info(f'reloaded {response.message}')
        return response

    def cancel_all(self) -> None:
        """Cancel every running or waiting plan (at shutdown)."""
        with self._lock:
            events = list(self._running) + list(self._cancels.values())
        for event in events:
            event.set()


def main(args: Sequence[str] | None = None) -> int:
    """Run the planner node until SIGINT/SIGTERM; return the exit code.

    As every node: SIGINT/SIGTERM set a flag that ends the spin loop (and
    cancel running plans); a configuration error ends the process with
    :data:`~.runtime.EXIT_CONFIGURATION_ERROR` and a message naming the file
    or field (:func:`~.runtime.run_node`).
    """
    def cancel(node: PlannerNode, executor: Any) -> None:
        node.cancel_all()

    dds_memory = dds_memory_env()     # before rclpy creates the participant

    def make_node() -> PlannerNode:
        node = PlannerNode()
        node.get_logger().info(dds_memory)
        return node

    def make_executor(node: PlannerNode) -> ArrivalTimedExecutor:
        executor = ArrivalTimedExecutor(num_threads=executor_threads(node.pipeline.config))
        if executor.bound_requests(node.plan_service,
                                   lambda: node.pipeline.config.max_request_joints):
            node.get_logger().info('~/plan: requests counted before conversion; beyond '
                                   'planning.max_request_joints they are refused unconverted')
        else:
            node.get_logger().warning(
                '~/plan: requests are converted before their sizes are checked (rclpy\'s '
                f'take): {fast_take.IMPORT_ERROR}; rebuild hdrrt_ros with a ROS 2 prefix')
        return executor

    return run_node('planner', make_node, make_executor, args=args, before_shutdown=cancel)


if __name__ == '__main__':
    sys.exit(main())

r"""Human-likeness evaluator node: Q_P of joint trajectories (Eqs. 7–13 of [1]) over ROS 2.

The ROS side of :mod:`hdrrt_ros.pipeline.evaluation`. The node loads the
first-order synergy cells fitted on the human free movements
(``config/cells/free_movements.npz`` by default) and scores the **geometric
path** of every ``trajectory_msgs/JointTrajectory`` it gets: the points'
positions, matched to the cells' joints **by name**
(:func:`~hdrrt_ros.nodes.messages.path_from_trajectory`), resampled at δ_Q
(``evaluation.resample_step``). Velocities, accelerations and times are never
scored (times are only checked to be strictly increasing).

* Subscribes to every topic of ``evaluation.trajectory_topics`` (default the
  planner's ``/planner/planned_trajectory``), reliable and transient-local by
  default: an evaluator (re)started after the planner gets the trajectories
  the planner's topic still holds (``planning.trajectory_history``, at most
  ``evaluation.queue_depth``), so plans made while it was down are scored
  late rather than lost. It publishes one ``hdrrt_interfaces/HumanLikeness``
  per scored trajectory on ``~/human_likeness``.
* Serves ``~/evaluate`` (``hdrrt_interfaces/EvaluatePath``): the same
  numbers, or an error code and a message. The service queue holds
  ``evaluation.service_queue_depth`` requests, so a burst up to that size is
  answered in full.
* Beside Q_P, both carry the local index Q_L
  (:mod:`hdrrt_ros.core.likeness_model`) when its model file sits beside the
  cells file (``<cells stem>_likeness.npz``); NaN and no segments otherwise.
* Both also carry the timing metrics of the trajectory
  (:func:`hdrrt_ros.core.human_timing.timing_metrics`, from its times and
  positions): the correlation of its normalised speed profile with the
  demonstrations' mean (``evaluation.timing_model_file``), peak/mean speed,
  dimensionless jerk, duration and T/L with the demonstrations' range; NaN
  for a trajectory of fewer than 3 points.

Concurrency: a MultiThreadedExecutor of ``evaluation.service_queue_depth +
2`` threads (:func:`executor_threads`; Python starts them only as requests
arrive). ``~/evaluate`` sits in a reentrant callback group, so every request
the middleware holds can get a thread at once: its size checks and its
conversion run and a refusal is answered without waiting for other requests'
scoring. The topics share one mutually exclusive group (scored in arrival
order, one at a time), parameters the node's default group. Scoring itself
(topics and service) runs one trajectory at a time in a worker process
(:class:`~hdrrt_ros.pipeline.scoring.ScoringProcess`): the requests waiting
for it sleep without the GIL, so Q_L's Python (about 0.1 s for a 200-point
path) does not delay the refusals, and at most one resampled path is in
memory. The worker ends within a second of the node, and a new one is
started when it dies (the path it was scoring is answered FAILURE).

Every input is bounded before it is converted (names, points, resampled
points: :class:`~hdrrt_ros.pipeline.evaluation.TrajectoryScorer`); a refused
trajectory is a counted rejection with its code, logged at most once per
``evaluation.log_throttle_s`` and topic, or an error code and message in the
service answer; the node keeps running. Counts are logged at shutdown. A
missing or corrupt cells file, a bad parameter or a parameter of its old flat
name ends the process at start with
:data:`~hdrrt_ros.nodes.runtime.EXIT_CONFIGURATION_ERROR` and a message naming
the file or parameter.

Usage::

    evaluator --ros-args --params-file config/evaluator.yaml
    ros2 topic echo /evaluator/human_likeness

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import fields
import math
import sys
import threading
from typing import Any, Callable, Sequence

from hdrrt_interfaces.msg import HumanLikeness, MoveItErrorCodes
from hdrrt_interfaces.srv import EvaluatePath
import rclpy
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from trajectory_msgs.msg import JointTrajectory

from ..core.human_timing import TimingMetrics
from ..core.likeness import LikenessReport
from ..core.likeness_model import LocalLikenessReport
from ..pipeline.error_codes import CodedError, ErrorCode
from ..pipeline.evaluation import (EvaluatorParams, load_cells, load_local_model,
                                   load_timing_model_file, RUNTIME_PARAMETERS, score_timing,
                                   TrajectoryScorer)
from ..pipeline.scoring import ScoringProcess
from .messages import path_from_trajectory
from .parameters import ParamsBinding, refuse_renamed
from .runtime import run_node, Throttle

__all__ = ['EvaluatorNode', 'NAMESPACE', 'RENAMED_PARAMETERS', 'executor_threads', 'main']

NAMESPACE = 'evaluation'
"""Namespace of the evaluator's ROS parameters (``evaluation.resample_step``, …)."""
RENAMED_PARAMETERS = {f.name: f'{NAMESPACE}.{f.name}' for f in fields(EvaluatorParams)}
"""Old (flat) parameter name → new name; an old name given at start is refused."""


def executor_threads(params: EvaluatorParams) -> int:
    """Return the executor's thread count: one per request the service queue holds, plus 2.

    The two spare threads serve the topics and the parameters while every
    queued request holds a thread (waiting for the scoring process).
    """
    return params.service_queue_depth + 2


def _local_fields(local: LocalLikenessReport | None) -> dict[str, Any]:
    """Q_L fields of HumanLikeness / EvaluatePath: NaN and no segments without a model."""
    if local is None:
        return {'local_likeness': math.nan, 'local_likeness_segments': []}
    return {'local_likeness': local.q_l,
            'local_likeness_segments': local.segment_score.tolist()}


def _timing_fields(timing: TimingMetrics | None) -> dict[str, Any]:
    """Return the timing fields of HumanLikeness / EvaluatePath (NaN: no timing)."""
    if timing is None:
        return {'speed_profile_correlation': math.nan, 'peak_to_mean_speed': math.nan,
                'dimensionless_jerk': math.nan, 'duration': math.nan,
                'duration_per_length': math.nan, 'demonstrated_duration_per_length': []}
    rng = [float(v) for v in timing.demonstrated_duration_per_length]
    return {'speed_profile_correlation': float(timing.profile_correlation),
            'peak_to_mean_speed': float(timing.peak_to_mean_speed),
            'dimensionless_jerk': float(timing.dimensionless_jerk),
            'duration': float(timing.duration),
            'duration_per_length': float(timing.duration_per_length),
            'demonstrated_duration_per_length': [] if any(map(math.isnan, rng)) else rng}


class EvaluatorNode(Node):
    """Score JointTrajectory topics and ``~/evaluate`` requests with Q_P (Eq. 13 of [1]).

    Parameters
    ----------
    node_name : str
        Name of the node (``evaluator``).
    **kwargs
        Passed to :class:`rclpy.node.Node` (``context``, ``parameter_overrides``, …).

    Attributes
    ----------
    counts : dict of str to Counter
        ``received`` and ``scored`` per source (topic or ``~/evaluate``),
        ``rejected`` per error code name, ``from_history`` per topic: the
        trajectories stamped before the node started (a publisher's
        transient-local history: plans made while the evaluator was down).

    Raises
    ------
    HdrrtError
        At construction: invalid parameters (or of their old names) or an
        unusable cells file.
    """

    def __init__(self, node_name: str = 'evaluator', **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        refuse_renamed(self, RENAMED_PARAMETERS)
        self._params = ParamsBinding(
            self, NAMESPACE, EvaluatorParams(), on_change=self._params_changed,
            read_only=[f.name for f in fields(EvaluatorParams)
                       if f.name not in RUNTIME_PARAMETERS])
        self.params: EvaluatorParams = self._params.value
        p = self.params
        cells, self.cells_path = load_cells(p.cells_file, len(p.joint_names))
        self.joint_names = p.joint_names
        self.scorer = TrajectoryScorer.from_params(
            cells, p, load_local_model(self.cells_path, len(p.joint_names)))
        self.timing_model = load_timing_model_file(p.timing_model_file)
        self.counts: dict[str, Counter[str]] = {
            'received': Counter(), 'scored': Counter(), 'rejected': Counter(),
            'from_history': Counter()}
        self._started_ns = self.get_clock().now().nanoseconds
        self._throttle = Throttle(p.log_throttle_s)
        # _lock guards the counts, the scorer and the throttle (held for microseconds);
        # the worker process scores one path at a time
        self._lock = threading.Lock()
        self.scoring_process = ScoringProcess(self.scorer)
        self._services_group = ReentrantCallbackGroup()
        self._topics_group = MutuallyExclusiveCallbackGroup()
        reliable = ReliabilityPolicy.RELIABLE
        out_qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=p.queue_depth,
                             reliability=reliable, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self._publisher = self.create_publisher(HumanLikeness, '~/human_likeness', out_qos)
        in_qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=p.queue_depth,
                            reliability=reliable,
                            durability=(DurabilityPolicy.TRANSIENT_LOCAL
                                        if p.durability == 'transient_local'
                                        else DurabilityPolicy.VOLATILE))
        self._trajectory_subscriptions = []
        for topic in p.trajectory_topics:
            sub = self.create_subscription(
                JointTrajectory, topic, self._make_trajectory_callback(topic), in_qos,
                callback_group=self._topics_group,
                event_callbacks=SubscriptionEventCallbacks(
                    incompatible_qos=self._make_incompatible_qos_callback(topic)))
            self._trajectory_subscriptions.append(sub)
        # requests wait in the middleware's queue while one is scored (no request is dropped
        # below service_queue_depth): reliable, keep last service_queue_depth
        service_qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=p.service_queue_depth,
                                 reliability=reliable, durability=DurabilityPolicy.VOLATILE)
        self._service = self.create_service(EvaluatePath, '~/evaluate', self._evaluate_callback,
                                            qos_profile=service_qos,
                                            callback_group=self._services_group)
        self.get_logger().info(
            f'scoring {list(p.trajectory_topics)} ({p.durability}) with the '
            f'{cells.n_cells_} cells of {self.cells_path} over {len(p.joint_names)} joints, '
            f'δ_Q = {"raw vertices" if p.raw_vertices else f"{p.resample_step:g} rad"}; '
            f'publishing on {self._publisher.topic_name}, service '
            f'{self.resolve_service_name("~/evaluate")}')

    # -- parameters --------------------------------------------------------------------------

    def _params_changed(self, params: EvaluatorParams) -> None:
        """Apply accepted run-time changes (the others are read-only)."""
        with self._lock:
            self.params = params
            self.scorer = TrajectoryScorer.from_params(self.scorer.cells, params,
                                                       self.scorer.model)
            self._throttle.period_s = params.log_throttle_s
            scorer = self.scorer
        self.scoring_process.set_scorer(scorer)      # outside _lock: it never waits

    # -- scoring -----------------------------------------------------------------------------

    def _score(self, msg: JointTrajectory, source: str
               ) -> tuple[LikenessReport, LocalLikenessReport | None, TimingMetrics | None]:
        """Score ``msg`` (Q_P, Q_L, timing) and count it; raise the CodedError of a refusal.

        The size checks (O(1)) and the conversion (O(p n), bounded by them)
        run at once, so a malformed message is refused without waiting;
        scoring (resampling, Eq. 13, Q_L) waits for the worker process; the
        timing metrics (numpy on the trajectory's points) run in this thread.
        Safe to call from several threads.
        """
        with self._lock:
            self.counts['received'][source] += 1
            scorer = self.scorer
        try:
            scorer.check_size(len(msg.joint_names), len(msg.points))
            times, path = path_from_trajectory(msg, self.joint_names)
            report, local = self.scoring_process.score(path)
            timing = score_timing(times, path, self.timing_model)
        except CodedError as err:
            self._count('rejected', err.code.name)
            raise
        except Exception as err:   # noqa: BLE001 - a bug must not stop the node
            self._count('rejected', ErrorCode.FAILURE.name)
            raise CodedError(ErrorCode.FAILURE, f'internal error scoring the trajectory: '
                             f'{type(err).__name__}: {err}') from err
        self._count('scored', source)
        return report, local, timing

    def _count(self, what: str, key: str) -> int:
        """Add one to ``counts[what][key]`` and return the new count (thread-safe)."""
        with self._lock:
            self.counts[what][key] += 1
            return self.counts[what][key]

    def _make_trajectory_callback(self, topic: str) -> Callable[[JointTrajectory], None]:
        def trajectory_callback(msg: JointTrajectory) -> None:
            self._trajectory_callback(topic, msg)
        return trajectory_callback

    def _trajectory_callback(self, topic: str, msg: JointTrajectory) -> None:
        stamp = msg.header.stamp
        if stamp.sec * 1_000_000_000 + stamp.nanosec < self._started_ns:
            if self._count('from_history', topic) == 1:
                self.get_logger().info(f'{topic}: scoring trajectories planned before this '
                                       f'evaluator started (the publisher\'s history)')
        try:
            report, local, timing = self._score(msg, topic)
        except CodedError as err:
            with self._lock:
                suppressed = self._throttle(topic)
            if suppressed is not None:
                more = f' ({suppressed} more rejections since the last report)' \
                    if suppressed else ''
                self.get_logger().warning(
                    f'rejected trajectory on {topic} (stamp {msg.header.stamp.sec}.'
                    f'{msg.header.stamp.nanosec:09d}): {err.code.name}: {err}{more}')
            return
        out = HumanLikeness(source_topic=topic, trajectory_stamp=msg.header.stamp,
                            human_likeness=report.q_p,
                            misalignment=report.segment_misalignment.tolist(),
                            path_length=report.length, outside_fraction=report.outside_fraction,
                            **_local_fields(local), **_timing_fields(timing))
        out.header.stamp = self.get_clock().now().to_msg()
        out.header.frame_id = msg.header.frame_id
        self._publisher.publish(out)
        self.get_logger().debug(f'{topic}: Q_P = {report.q_p:.4f}, L = {report.length:.4f} rad')

    def _make_incompatible_qos_callback(self, topic: str) -> Callable[[Any], None]:
        def incompatible_qos_callback(event: Any) -> None:
            self.get_logger().warning(
                f'a publisher on {topic} has QoS incompatible with this subscription '
                f'(reliable, {self.params.durability}; policy {event.last_policy_kind}): its '
                f'trajectories are not received; for a volatile publisher set '
                f'{NAMESPACE}.durability:=volatile')
        return incompatible_qos_callback

    def _evaluate_callback(self, request: EvaluatePath.Request,
                           response: EvaluatePath.Response) -> EvaluatePath.Response:
        try:
            report, local, timing = self._score(request.trajectory, '~/evaluate')
        except CodedError as err:
            self.get_logger().info(f'~/evaluate refused: {err.code.name}: {err}')
            response.human_likeness = math.nan
            response.local_likeness = math.nan
            response.outside_fraction = math.nan
            response.path_length = math.nan
            for name, value in _timing_fields(None).items():
                setattr(response, name, value)
            response.error_code = MoveItErrorCodes(val=int(err.code))
            response.message = str(err)
            return response
        response.human_likeness = report.q_p
        response.misalignment = report.segment_misalignment.tolist()
        response.outside_fraction = report.outside_fraction
        response.path_length = report.length
        for name, value in {**_local_fields(local), **_timing_fields(timing)}.items():
            setattr(response, name, value)
        response.error_code = MoveItErrorCodes(val=MoveItErrorCodes.SUCCESS)
        step = 'raw vertices' if report.step is None else f'δ_Q = {report.step:g} rad'
        response.message = (f'Q_P = {report.q_p:.6f} over L = {report.length:.6f} rad '
                            f'({len(request.trajectory.points)} points, {step}, '
                            f'{report.outside_fraction:.1%} outside the synergy box)')
        return response

    def destroy_node(self) -> None:
        """Stop the scoring process, then destroy the node."""
        self.scoring_process.close()
        super().destroy_node()

    def summary(self) -> str:
        """Return the counts as one line (logged at shutdown)."""
        with self._lock:
            c = {k: Counter(v) for k, v in self.counts.items()}
        return (f'received {dict(c["received"]) or 0}, scored {dict(c["scored"]) or 0}, '
                f'rejected {dict(c["rejected"]) or 0}, from history '
                f'{dict(c["from_history"]) or 0}')


def main(args: Sequence[str] | None = None) -> int:
    """Run the evaluator node until SIGINT/SIGTERM; return the exit code.

    SIGINT and SIGTERM end the spin loop between two callbacks; the counts are
    then logged. A configuration error (parameters, cells file) is one FATAL
    line naming the file or parameter and
    :data:`~.runtime.EXIT_CONFIGURATION_ERROR` (:func:`~.runtime.run_node`).
    """
    def log_counts(node: EvaluatorNode, executor: Any) -> None:
        rclpy.logging.get_logger('evaluator').info(f'shutdown: {node.summary()}')

    return run_node('evaluator', EvaluatorNode,
                    lambda node: MultiThreadedExecutor(num_threads=executor_threads(node.params),
                                                       context=node.context),
                    args=args, before_shutdown=log_counts)


if __name__ == '__main__':
    sys.exit(main())

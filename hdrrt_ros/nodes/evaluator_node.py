r"""Human-likeness evaluator: Q_P of joint trajectories (Eqs. 7–13 of [1]) over ROS 2.

The node loads the first-order synergy cells fitted on the human free
movements (``config/cells/free_movements.npz`` by default) and scores the
**geometric path** of every ``trajectory_msgs/JointTrajectory`` it gets: the
points' positions, matched to the cells' joints **by name**, resampled at
δ_Q (``resample_step``, 0.01 rad: the metric definition of
:func:`hdrrt_ros.core.likeness.evaluate_likeness`; ``raw_vertices`` scores
Eq. (13) on the points themselves). Velocities, accelerations and times are
never scored (times are only checked to be strictly increasing).

* Subscribes to every topic of ``trajectory_topics`` (default the planner's
  ``/planner/planned_trajectory``), reliable and transient-local by default,
  so an evaluator started after the planner still gets the last plan, and
  publishes one ``hdrrt_interfaces/HumanLikeness`` per scored trajectory on
  ``~/human_likeness``.
* Serves ``~/evaluate`` (``hdrrt_interfaces/EvaluatePath``): the same
  numbers, or an error code and a message.

Bad trajectories (no points, a single point, unknown/missing/duplicate joint
names, NaN/inf, non-increasing ``time_from_start``, more than ``max_points``)
are refused with a MoveIt error code (:mod:`hdrrt_ros.nodes.messages`): a
counted rejection logged at most once per ``log_throttle_s`` and topic on
topics, an error code and message in the service answer. An unexpected
error while scoring (a bug) is answered and counted the same way, with
FAILURE and its name. The node keeps running. Counts are logged at shutdown.

Load: every queue is bounded. Trajectory subscriptions keep the
last ``queue_depth`` messages (KEEP_LAST), so under a flood the oldest
unscored ones are dropped by the middleware rather than piling up; the
service has rclpy's default depth; the counters are keyed by topic and error
code only. Scoring a 200-point trajectory takes about 3 ms, so a flood of
100 trajectories/s is scored in full on an idle core (figures:
``hdrrt_ros/tools/soak.py``). A missing or corrupt cells file ends
the console script at start with exit code 2 and a message naming the file.

Usage::

    ros2 run hdrrt_ros evaluator --ros-args --params-file config/evaluator.yaml
    ros2 topic echo /evaluator/human_likeness

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, fields, replace
import math
import os
from pathlib import Path
import sys
import threading
import time
from typing import Any, Callable, Sequence
import zipfile

from hdrrt_interfaces.msg import HumanLikeness, MoveItErrorCodes
from hdrrt_interfaces.srv import EvaluatePath
import numpy as np
from rcl_interfaces.msg import SetParametersResult
import rclpy
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.exceptions import ParameterException
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from trajectory_msgs.msg import JointTrajectory

from ..pipeline.error_codes import CodedError, ErrorCode
from ..core.errors import HdrrtError, InvalidParameterError
from ..core.likeness import DEFAULT_STEP, evaluate_likeness, LikenessReport
from ..core.params import param, ParamsBase
from ..io.resources import find_share_file
from ..core.synergies import SynergyCells
from .messages import MessageError, path_from_trajectory
from .parameters import descriptor_for
from .runtime import run_node

__all__ = [
    'DEFAULT_CELLS_FILE',
    'DEFAULT_JOINT_NAMES',
    'EvaluatorError',
    'EvaluatorNode',
    'EvaluatorParams',
    'TrajectoryScorer',
    'load_cells',
    'main',
]

DEFAULT_CELLS_FILE = 'config/cells/free_movements.npz'
"""Cells shipped with the package (31 cells of the 8 mapped free movements), share-relative."""
DEFAULT_JOINT_NAMES = tuple(f'{side}_{joint}_joint' for side in ('left', 'right') for joint in (
    'shoulder_pan', 'shoulder_lift', 'elbow', 'wrist_1', 'wrist_2', 'wrist_3'))
"""The 12 joints of :class:`~hdrrt_ros.robot.model.DualArmRobot`, in its order (a test checks)."""
EXIT_CONFIGURATION_ERROR = 2
"""Exit code of :func:`main` when the node cannot start (parameters, cells file)."""

_RUNTIME = frozenset({'resample_step', 'raw_vertices', 'max_points', 'log_throttle_s'})
"""Parameters that may change while the node runs (all others are read-only)."""


class EvaluatorError(HdrrtError):
    """The evaluator cannot start: invalid parameters or an unusable cells file."""


# --------------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class EvaluatorParams(ParamsBase):
    """Parameters of the evaluator node (ROS parameters of the same names)."""

    cells_file: str = param('', None, None,
                            'first-order synergy cells (.npz of SynergyCells.save, format '
                            "version 1); '' for the shipped " + DEFAULT_CELLS_FILE)
    joint_names: tuple[str, ...] = param(DEFAULT_JOINT_NAMES, None, None,
                                         'joints of the cells, in their column order; '
                                         'incoming joints are matched by name')
    trajectory_topics: tuple[str, ...] = param(('/planner/planned_trajectory',), None, None,
                                               'trajectory_msgs/JointTrajectory topics to '
                                               'score')
    durability: str = param('transient_local', None, None,
                            'durability of the trajectory subscriptions: transient_local '
                            'gets the last plan of a transient-local publisher started '
                            'earlier (volatile publishers need volatile)',
                            choices=('transient_local', 'volatile'))
    resample_step: float = param(DEFAULT_STEP, 1e-6, 10.0,
                                 'δ_Q: step at which the geometric path is resampled before '
                                 'Eq. (13) [rad]')
    raw_vertices: bool = param(False, None, None,
                               'score Eq. (13) on the trajectory points as they are (no '
                               'resampling; resample_step ignored)')
    queue_depth: int = param(10, 1, 10_000,
                             'depth of the trajectory subscriptions and of ~/human_likeness')
    max_points: int = param(100_000, 1, 10_000_000,
                            'trajectories with more points are refused (bounds the work per '
                            'message)')
    log_throttle_s: float = param(1.0, 0.0, 3600.0,
                                  'at most one rejection log line per topic in this time [s]')

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ('joint_names', 'trajectory_topics'):
            value = getattr(self, name)
            if isinstance(value, str) or not all(isinstance(v, str) for v in value):
                raise InvalidParameterError(f'EvaluatorParams.{name}={value!r}: expected a '
                                            f'list of strings')
            object.__setattr__(self, name, tuple(value))
        names = self.joint_names
        if not names or len(set(names)) != len(names) or not all(names):
            raise InvalidParameterError(f'EvaluatorParams.joint_names={list(names)}: expected '
                                        f'distinct non-empty joint names')
        for topic in self.trajectory_topics:
            if not topic or topic.endswith('/') or any(c.isspace() for c in topic):
                raise InvalidParameterError(
                    f'EvaluatorParams.trajectory_topics: {topic!r} is not a ROS topic name; '
                    f"expected e.g. '/planner/planned_trajectory'")
        if len(set(self.trajectory_topics)) != len(self.trajectory_topics):
            raise InvalidParameterError(f'EvaluatorParams.trajectory_topics='
                                        f'{list(self.trajectory_topics)}: duplicate topics')

    @property
    def step(self) -> float | None:
        """Return δ_Q for :func:`~hdrrt_ros.core.likeness.evaluate_likeness` (None: raw)."""
        return None if self.raw_vertices else self.resample_step


# --------------------------------------------------------------------------------------------
# Scoring (no ROS entities: testable and reusable)
# --------------------------------------------------------------------------------------------

def load_cells(cells_file: str, n_joints: int) -> tuple[SynergyCells, Path]:
    """Load the synergy cells of ``cells_file`` ('' = the shipped ones); return (cells, path).

    Raises
    ------
    EvaluatorError
        The file does not exist, is not a cells file, or describes another
        number of joints than ``n_joints``; the message names the file.
    """
    if cells_file:
        path = Path(os.path.expanduser(cells_file))
        if not path.is_file():
            raise EvaluatorError(f'cells_file {str(path)!r}: no such file; expected a .npz '
                                 f'written by SynergyCells.save (synergy_report --cells)')
    else:
        path = find_share_file(DEFAULT_CELLS_FILE, EvaluatorError)
    try:
        cells = SynergyCells.load(path)
    except HdrrtError as err:
        raise EvaluatorError(f'cells_file {str(path)!r}: {err}') from err
    except (zipfile.BadZipFile, EOFError, KeyError, OSError, ValueError) as err:
        # SynergyCells.load lets zipfile's errors of a corrupt/truncated .npz through
        raise EvaluatorError(f'cells_file {str(path)!r}: not a readable cells file '
                             f'({type(err).__name__}: {err}); expected a .npz written by '
                             f'SynergyCells.save (synergy_report --cells)') from err
    if cells.n_joints != n_joints:
        raise EvaluatorError(f'cells_file {str(path)!r}: cells of {cells.n_joints} joints; '
                             f'expected {n_joints} (one per joint_names entry)')
    return cells, path


class TrajectoryScorer:
    """Q_P of the geometric path of a ``JointTrajectory``, or a coded refusal.

    Parameters
    ----------
    cells : SynergyCells
        First-order synergy cells (FOSBASIS of Alg. 2 of [1]).
    joint_names : sequence of str
        Joints of the cells' columns; trajectories are matched by name.
    step : float or None
        δ_Q [rad]; None scores Eq. (13) on the raw points.
    max_points : int
        Trajectories with more points are refused.
    """

    def __init__(self, cells: SynergyCells, joint_names: Sequence[str], *,
                 step: float | None = DEFAULT_STEP, max_points: int = 100_000) -> None:
        self.cells = cells
        self.joint_names = tuple(joint_names)
        self.step = step
        self.max_points = max_points

    def score(self, msg: JointTrajectory) -> tuple[LikenessReport, np.ndarray]:
        """Score one trajectory; return the report and the path (p, n) that was scored.

        Raises
        ------
        MessageError
            Malformed trajectory (see :func:`~hdrrt_ros.nodes.messages.path_from_trajectory`);
            more than ``max_points`` points or a path of length 0 (a single
            point, or all points equal: Q_P of Eq. (13) divides by L) with
            ``INVALID_MOTION_PLAN``.
        """
        if len(msg.points) > self.max_points:
            raise MessageError(f'trajectory has {len(msg.points)} points; expected at most '
                               f'max_points={self.max_points}', ErrorCode.INVALID_MOTION_PLAN)
        _, path = path_from_trajectory(msg, self.joint_names)
        if path.shape[0] < 2 or not np.any(path[1:] != path[:-1]):
            raise MessageError(f'trajectory has {path.shape[0]} point(s) and path length 0: '
                               f'Q_P is undefined (Eq. (13) of [1] divides by the length); '
                               f'expected a path through at least two distinct configurations',
                               ErrorCode.INVALID_MOTION_PLAN)
        try:
            return evaluate_likeness(path, self.cells, step=self.step), path
        except HdrrtError as err:
            raise MessageError(f'trajectory cannot be scored: {err}',
                               ErrorCode.FAILURE) from err


# --------------------------------------------------------------------------------------------
# Node
# --------------------------------------------------------------------------------------------

class _Throttle:
    """One log line per key and period; counts the lines it suppressed."""

    def __init__(self, period_s: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.period_s = period_s
        self._clock = clock
        self._last: dict[str, float] = {}
        self._suppressed: Counter[str] = Counter()

    def __call__(self, key: str) -> int | None:
        """Return None to suppress, else the number of lines suppressed since the last one."""
        now = self._clock()
        last = self._last.get(key)
        if last is not None and now - last < self.period_s:
            self._suppressed[key] += 1
            return None
        self._last[key] = now
        return self._suppressed.pop(key, 0)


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
        ``rejected`` per error code name.

    Raises
    ------
    EvaluatorError
        At construction: invalid parameters or an unusable cells file.
    """

    def __init__(self, node_name: str = 'evaluator', **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        self.params = p = self._declare_parameters()
        cells, self.cells_path = load_cells(p.cells_file, len(p.joint_names))
        self.scorer = TrajectoryScorer(cells, p.joint_names, step=p.step,
                                       max_points=p.max_points)
        self.counts: dict[str, Counter[str]] = {
            'received': Counter(), 'scored': Counter(), 'rejected': Counter()}
        self._throttle = _Throttle(p.log_throttle_s)
        self._lock = threading.Lock()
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
                event_callbacks=SubscriptionEventCallbacks(
                    incompatible_qos=self._make_incompatible_qos_callback(topic)))
            self._trajectory_subscriptions.append(sub)
        self._service = self.create_service(EvaluatePath, '~/evaluate', self._evaluate_callback)
        self.add_on_set_parameters_callback(self._validate_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)
        self.get_logger().info(
            f'scoring {list(p.trajectory_topics)} ({p.durability}) with the '
            f'{cells.n_cells_} cells of {self.cells_path} over {len(p.joint_names)} joints, '
            f'δ_Q = {"raw vertices" if p.raw_vertices else f"{p.resample_step:g} rad"}; '
            f'publishing on {self._publisher.topic_name}, service '
            f'{self.resolve_service_name("~/evaluate")}')

    # -- parameters --------------------------------------------------------------------------

    def _declare_parameters(self) -> EvaluatorParams:
        defaults = EvaluatorParams()
        declared = []
        for f in fields(EvaluatorParams):
            descriptor = descriptor_for(f)
            descriptor.read_only = f.name not in _RUNTIME
            value = getattr(defaults, f.name)
            declared.append((f.name, list(value) if isinstance(value, tuple) else value,
                             descriptor))
        try:
            self.declare_parameters('', declared)
        except ParameterException as err:
            raise EvaluatorError(f'{self.get_name()}: invalid parameter override: {err}') \
                from err
        values = {f.name: self.get_parameter(f.name).value for f in fields(EvaluatorParams)}
        try:
            return EvaluatorParams(**values)
        except (InvalidParameterError, TypeError) as err:
            raise EvaluatorError(f'{self.get_name()}: invalid parameter: {err}') from err

    def _validate_parameters(self, parameters: list[Parameter]) -> SetParametersResult:
        changes = {q.name: q.value for q in parameters if q.name in _RUNTIME}
        if not changes:
            return SetParametersResult(successful=True)
        try:
            replace(self.params, **changes)
        except (HdrrtError, TypeError) as err:
            return SetParametersResult(successful=False, reason=str(err))
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters: list[Parameter]) -> None:
        changes = {q.name: q.value for q in parameters if q.name in _RUNTIME}
        if not changes:
            return
        with self._lock:
            self.params = p = replace(self.params, **changes)
            self.scorer.step, self.scorer.max_points = p.step, p.max_points
            self._throttle.period_s = p.log_throttle_s

    # -- scoring -----------------------------------------------------------------------------

    def _score(self, msg: JointTrajectory, source: str) -> LikenessReport:
        """Score ``msg`` and count it; raise the MessageError of a refusal (counted)."""
        with self._lock:
            self.counts['received'][source] += 1
            try:
                report, _ = self.scorer.score(msg)
            except CodedError as err:
                self.counts['rejected'][err.code.name] += 1
                raise
            except Exception as err:   # noqa: BLE001 - a bug must not stop the node
                self.counts['rejected'][ErrorCode.FAILURE.name] += 1
                raise CodedError(ErrorCode.FAILURE, f'internal error scoring the trajectory: '
                                 f'{type(err).__name__}: {err}') from err
            self.counts['scored'][source] += 1
            return report

    def _make_trajectory_callback(self, topic: str) -> Callable[[JointTrajectory], None]:
        def trajectory_callback(msg: JointTrajectory) -> None:
            self._trajectory_callback(topic, msg)
        return trajectory_callback

    def _trajectory_callback(self, topic: str, msg: JointTrajectory) -> None:
        try:
            report = self._score(msg, topic)
        except CodedError as err:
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
                            path_length=report.length, outside_fraction=report.outside_fraction)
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
                f'durability:=volatile')
        return incompatible_qos_callback

    def _evaluate_callback(self, request: EvaluatePath.Request,
                           response: EvaluatePath.Response) -> EvaluatePath.Response:
        try:
            report = self._score(request.trajectory, '~/evaluate')
        except CodedError as err:
            self.get_logger().info(f'~/evaluate refused: {err.code.name}: {err}')
            response.human_likeness = math.nan
            response.outside_fraction = math.nan
            response.path_length = math.nan
            response.error_code = MoveItErrorCodes(val=int(err.code))
            response.message = str(err)
            return response
        response.human_likeness = report.q_p
        response.misalignment = report.segment_misalignment.tolist()
        response.outside_fraction = report.outside_fraction
        response.path_length = report.length
        response.error_code = MoveItErrorCodes(val=MoveItErrorCodes.SUCCESS)
        step = 'raw vertices' if report.step is None else f'δ_Q = {report.step:g} rad'
        response.message = (f'Q_P = {report.q_p:.6f} over L = {report.length:.6f} rad '
                            f'({len(request.trajectory.points)} points, {step}, '
                            f'{report.outside_fraction:.1%} outside the synergy box)')
        return response

    def summary(self) -> str:
        """Return the counts as one line (logged at shutdown)."""
        c = self.counts
        return (f'received {dict(c["received"]) or 0}, scored {dict(c["scored"]) or 0}, '
                f'rejected {dict(c["rejected"]) or 0}')


def main(args: Sequence[str] | None = None) -> int:
    """Run the evaluator node until SIGINT/SIGTERM; return the exit code.

    SIGINT and SIGTERM set a flag that ends the spin loop between two
    callbacks (within 0.1 s); the counts are then logged. A configuration
    error (parameters, cells file) is logged as one FATAL line naming the file
    or field, and the exit code is 2 (no traceback; :func:`~.runtime.run_node`).
    """
    def log_counts(node: EvaluatorNode, executor: Any) -> None:
        rclpy.logging.get_logger('evaluator').info(f'shutdown: {node.summary()}')

    return run_node('evaluator', EvaluatorNode,
                    lambda node: SingleThreadedExecutor(context=node.context),
                    args=args, configuration_exit_code=EXIT_CONFIGURATION_ERROR,
                    before_shutdown=log_counts)


if __name__ == '__main__':
    sys.exit(main())

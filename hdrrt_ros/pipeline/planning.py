"""The planning pipeline of the planner node: validated request → plan → timed trajectory.

It sits above the ROS-free core (:mod:`hdrrt_ros.core`) and the bag I/O
(:mod:`hdrrt_ros.io`): it composes both and imports neither ROS nor a node.
:class:`PlanningPipeline` loads the robot, the task scene and the
demonstrations once, builds the synergy subspace B_k (zero-order synergies of
the demonstration samples, k at 95 % of the variance, Sec. III of [1]) and,
per request, the potential field V of Eq. (2) of [1] toward the *requested*
goal (V_goal of Eq. (3) depends on q_goal: fields are cached per goal), the
motion cost of Eq. (1) with the paper's weights ω_Γ = 1 / c_Γ(q_start, q_goal)
(Sec. IV-B), runs HD-RRT* or an OMPL baseline, time-parameterises the path
with TOPP-RA (:mod:`hdrrt_ros.core.timing`, densely re-checked for
collisions) and scores it (the metrics of :mod:`hdrrt_ros.core.metrics`,
Q_P of Eq. (13) when synergy cells are loaded). It never imports ROS: the
planner node converts messages to a :class:`PlanRequest` and a
:class:`PlanOutcome` back to a response.

Every answer carries one of MoveIt's error codes
(:class:`~hdrrt_ros.pipeline.error_codes.ErrorCode`). Requests are validated in
the order of the table below, so a request with several defects gets the
code of the first row it violates:

==========================================================  ============================
Input or outcome                                            Code
==========================================================  ============================
unknown planner id                                          INVALID_GROUP_NAME (-15)
unknown planning space                                      INVALID_GROUP_NAME (-15)
budget ≤ 0, NaN/inf, above ``max_time_limit_s``;            INVALID_MOTION_PLAN (-2)
iteration budget < 1; scaling factor outside [0, 1] or
NaN; seed outside the planner's range
no start (empty request start and no ``/joint_states``)     START_STATE_INVALID (-26)
start of the wrong size, or with NaN/inf                    INVALID_ROBOT_STATE (-17)
start outside the joint limits                              START_STATE_INVALID (-26)
start in collision                                          START_STATE_IN_COLLISION (-10)
no goal (empty request goal)                                INVALID_GOAL_CONSTRAINTS (-16)
goal of the wrong size, or with NaN/inf                     INVALID_ROBOT_STATE (-17)
goal outside the joint limits                               GOAL_STATE_INVALID (-27)
goal in collision                                           GOAL_IN_COLLISION (-12)
queue full: one plan running and ``max_queued_requests``    FAILURE (99999), message
waiting (valid requests only)                               ``"busy: …"``
cancel event set (while queued, before or during planning)  PREEMPTED (-7)
no solution when the time budget ran out                    TIMED_OUT (-6)
no solution within the iteration budget; in B_k, the        PLANNING_FAILED (-1)
straight connection of start/goal to its projection
collides
path found but the timed trajectory cannot be repaired      INVALID_MOTION_PLAN (-2)
(dense re-check still collides)
path found and timed                                        SUCCESS (1)
==========================================================  ============================

Why these codes (MoveIt has no code for several of these cases):

* *Limits vs. malformed states.* MoveIt's planning request adapters answer a
  start outside the joint bounds with START_STATE_INVALID and a goal that
  cannot be reached with GOAL_STATE_INVALID; INVALID_ROBOT_STATE is for a
  malformed robot state (wrong joints or sizes, non-finite values), which is
  also what the node answers for unknown, missing or duplicate joint names
  (:mod:`hdrrt_ros.nodes.messages`). An empty goal is MoveIt's empty
  ``goal_constraints``: INVALID_GOAL_CONSTRAINTS.
* *Planner id and space.* MoveIt selects planners through the planning
  group's configuration; an unknown one is an unknown configuration, the
  closest being INVALID_GROUP_NAME (the interface documents this use).
* *Budget, scaling, seed.* MoveIt silently replaces a non-positive planning
  time (and clamps scaling factors); we raise an error instead, so
  that a client's mistake is visible. There is no request-error code, and
  INVALID_MOTION_PLAN ("the motion plan asked for is not valid") is the
  closest; the message names the field and the range expected.
* *No solution.* As MoveIt's OMPL interface: TIMED_OUT when the planner's
  time ran out, PLANNING_FAILED otherwise.
* *Busy.* MoveIt has no busy code (move_group queues without bound). Plans
  are served one at a time, first come first served, and at most
  ``max_queued_requests`` valid requests wait behind the running one; a
  further one is refused at once with FAILURE and a message starting with
  ``busy:`` (not PLANNING_FAILED, which says the planner ran and found
  nothing: a busy refusal means "try again later"). Bad requests are
  answered at once even while the queue is full. The time budget counts
  from the start of planning, not from the arrival of the request: a
  request waits at most the budgets of the plans ahead of it.

The same table, with the node's message checks and one example per row,
is ``docs/error_codes.md`` (a test checks every row against this module).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections import deque, OrderedDict
from dataclasses import dataclass, field
import logging
import math
from pathlib import Path
import threading
import time
from typing import Callable

import numpy as np

from ..core import metrics
from ..core.cost import MotionCost
from ..core.errors import HdrrtError, InvalidParameterError
from ..core.field import PotentialField, PotentialFieldParams
from ..core.likeness import evaluate_likeness
from ..core.params import param, ParamsBase
from ..core.planners.base import (PlannerStatus, PlanningProblem, PlanResult, ProblemDefect,
                                  ProblemError, ProgressSample, Termination)
from ..core.planners.hdrrt_star import HdrrtStar, HdrrtStarParams
from ..core.space import ConfigurationSpace, PlanningSpace
from ..core.synergies import SynergyCells, ZeroOrderSynergies
from ..core.timing import JointLimits, scaling_factor, time_parameterize_checked, TimedTrajectory
from ..io.demonstrations import load_trials
from ..io.resources import find_share_file, share_file_candidates
from ..robot.limits import load_joint_limits, load_robot_joint_limits
from ..robot.model import DualArmRobot
from ..robot.primitives import PrimitiveScene
from ..robot.scene import AssemblyTask, load_assembly_task
from .error_codes import CodedError, ErrorCode

__all__ = ['PLANNER_HDRRT_STAR', 'PLANNER_IDS', 'SPACE_FULL', 'SPACE_SYNERGY', 'SPACES',
           'SCENE_EXACT', 'SCENE_PRIMITIVES', 'SCENE_BACKENDS',
           'PlanningConfig', 'PlanningSetupError', 'PlanRequest', 'PlanProgress',
           'PlanMetrics', 'PlanOutcome', 'ValidatedRequest', 'PlanningPipeline',
           'DemonstrationSummary']

_LOG = logging.getLogger(__name__)

#: Planner id of HD-RRT* (srv/PlanPath ``PLANNER_HDRRT_STAR``).
PLANNER_HDRRT_STAR = 'HDRRTstar'
#: Accepted planner ids: HD-RRT* and the OMPL baselines by class name.
PLANNER_IDS = (PLANNER_HDRRT_STAR, 'RRT', 'RRTConnect', 'RRTstar', 'InformedRRTstar',
               'BITstar')
#: Planning spaces (srv/PlanPath ``SPACE_FULL``, ``SPACE_SYNERGY``).
SPACE_FULL = 'full'
SPACE_SYNERGY = 'synergy'
SPACES = (SPACE_FULL, SPACE_SYNERGY)
#: Scene backends of the planners: pinocchio + coal, or the primitive kernel
#: (:mod:`hdrrt_ros.robot.primitives`, same model and verdicts, distances within 1e-7 m).
SCENE_EXACT = 'exact'
SCENE_PRIMITIVES = 'primitives'
SCENE_BACKENDS = (SCENE_PRIMITIVES, SCENE_EXACT)

#: HD-RRT* parameters for the dual-arm assembly task: the paper's α, β, γ, with the
#: task-dependent ε (Sec. IV-B of [1]) chosen by measurement: in C, seeds 0–29, ε = 1.0 rad
#: found a first path in 30/30 runs (median 0.57 s, 252 iterations), ε = 0.6 in 27/30
#: (1.61 s, 749 iterations), at a lower first-solution cost (5.91 against 6.06); in B_k
#: 1.0 and 0.6 were alike (9–10/10, medians 1.59 and 1.54 s).
TASK_HDRRT_STAR = HdrrtStarParams(step_size=1.0)
#: Field parameters for the task: the paper's λ/σ; the demonstration polylines simplified
#: within 5 mrad (920 → 298 segments; V changes by at most 2.3·λ·tolerance ≈ 1e-3, measured
#: 2.2e-4, against a median V of 0.1).
TASK_FIELD = PotentialFieldParams(path_tolerance=0.005)
# Seeds drawn for requests without one: valid for HD-RRT* and OMPL alike.
_SEED_RANGE = (1, 2 ** 31 - 1)
_OMPL_SEED_RANGE = (1, 2 ** 32 - 1)
_HDRRT_SEED_RANGE = (0, 2 ** 63 - 1)


class PlanningSetupError(HdrrtError):
    """The pipeline cannot be built: a file or parameter of the configuration is wrong."""


@dataclass(frozen=True)
class PlanningConfig(ParamsBase):
    """What the planning pipeline loads and its request defaults (ROS namespace ``planning``).

    File paths are absolute or relative to the package share (install space
    first, then the source tree, :mod:`hdrrt_ros.io.resources`). The
    HD-RRT* parameters (α, β, γ, ε) and the field's λ/σ are the separate
    :class:`HdrrtStarParams` and :class:`PotentialFieldParams`.
    """

    scene_file: str = param('config/assembly_task.yaml', None, None,
                            'task scene YAML (obstacles, held objects, start/goal)')
    urdf_file: str = param('', None, None,
                           'robot URDF; "" = the one named by the scene file')
    robot_description_file: str = param(
        '', None, None, 'robot description YAML (collision shapes); "" = the scene\'s')
    scene_backend: str = param(
        SCENE_PRIMITIVES, None, None,
        'scene queries of the planners (HD-RRT* and OMPL alike): "primitives" = the '
        'compiled kernel of the collision model, "exact" = pinocchio + coal; returned paths '
        'are re-checked with pinocchio + coal either way', choices=SCENE_BACKENDS)
    joint_limits_file: str = param('', None, None,
                                   'MoveIt joint_limits.yaml; "" = config/joint_limits.yaml')
    demonstrations: tuple = param(('bags/demonstrations',), None, None,
                                  'demonstration bags, or folders of bags')
    demonstration_roles: tuple = param(('demonstration', 'task_*'), None, None,
                                       'keep trials with these roles ("x*": prefix)')
    cells_file: str = param('config/cells/free_movements.npz', None, None,
                            'first-order synergy cells for Q_P; "" = no Q_P')
    synergy_variance: float = param(0.95, 0.01, 1.0,
                                    'explained variance that fixes k of B_k (0.95 in [1])')
    synergy_dimension: int = param(0, 0, 12, 'k of B_k; 0 = from synergy_variance')
    cost_resolution: float = param(0.1, 1e-4, 1.0,
                                   'δ: integration step of Eq. (1) [rad] (motions are '
                                   'certified collision-free whatever δ)')
    sampling_margin: float = param(
        0.5, -1.0, 100.0, 'C is sampled in the box of the demonstrations, start and goal '
                          'widened by this margin and clipped to the joint limits [rad] (the '
                          'task region of [1]); < 0: the whole joint-limit box')
    default_planner: str = param(PLANNER_HDRRT_STAR, None, None,
                                 'planner of requests with an empty planner id',
                                 choices=PLANNER_IDS)
    default_space: str = param(SPACE_FULL, None, None,
                               'space of requests with an empty planning space',
                               choices=SPACES)
    default_time_limit_s: float = param(10.0, 1e-3, 3600.0,
                                        'budget of requests that give none [s]')
    max_time_limit_s: float = param(300.0, 1e-3, 86400.0, 'largest budget accepted [s]')
    ompl_range: float = param(1.0, 0.0, 100.0,
                              'OMPL range (max extension) [rad]; 0 = OMPL\'s default')
    ompl_simplify: bool = param(False, None, None,
                                'shorten OMPL paths (simplifyMax); off: raw paths as in [1]')
    timing_resolution: float = param(0.01, 1e-4, 1.0,
                                     'joint step of the dense re-check of the timed path [rad]')
    trajectory_sample_period: float = param(0.02, 1e-3, 1.0,
                                            'time step of the trajectory samples [s]')
    timing_repair_rounds: int = param(8, 0, 100,
                                      'waypoint-insertion rounds where the spline collides')
    field_cache_size: int = param(8, 1, 1000, 'potential fields kept (one per goal)')
    progress_period_s: float = param(0.5, 0.01, 60.0, 'period of progress reports [s]')
    max_queued_requests: int = param(2, 0, 64,
                                     'valid plan requests waiting behind the running one; '
                                     'more are refused with FAILURE "busy: ..."')

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ('demonstrations', 'demonstration_roles'):
            value = getattr(self, name)
            if isinstance(value, str):
                value = (value,)
            if not isinstance(value, (list, tuple)) or \
                    not all(isinstance(v, str) and v for v in value):
                raise InvalidParameterError(
                    f'PlanningConfig.{name}={value!r}: expected a list of non-empty strings')
            object.__setattr__(self, name, tuple(value))
        if not self.demonstrations:
            raise InvalidParameterError('PlanningConfig.demonstrations is empty: give at '
                                        'least one bag or folder of bags')
        if self.default_time_limit_s > self.max_time_limit_s:
            raise InvalidParameterError(
                f'PlanningConfig.default_time_limit_s={self.default_time_limit_s} exceeds '
                f'max_time_limit_s={self.max_time_limit_s}')


@dataclass(frozen=True)
class PlanProgress:
    """A progress report of a running plan (the action's feedback).

    Attributes
    ----------
    elapsed_s : float
        Time since planning started [s].
    iterations : int
    best_cost : float
        c_P of the best path so far (Eq. 1 of [1] for HD-RRT*, OMPL's path
        length for the baselines); NaN before the first solution.
    time_to_first_solution_s : float
        NaN before the first solution.
    tree_size : int or None
        None while the planner does not expose it (only known at the end).
    """

    elapsed_s: float
    iterations: int
    best_cost: float
    time_to_first_solution_s: float
    tree_size: int | None = None


@dataclass
class PlanRequest:
    """A planning request in joint-vector form (the node builds it from srv/PlanPath).

    Parameters
    ----------
    q_goal : ndarray of shape (12,) or None
        Goal [rad] in the robot's joint order; None = no goal given.
    q_start : ndarray of shape (12,) or None
        Start [rad]; None = none available (the node passes the last
        ``/joint_states``).
    planner_id : str
        One of :data:`PLANNER_IDS`; '' = ``PlanningConfig.default_planner``.
    planning_space : str
        ``'full'`` (C) or ``'synergy'`` (B_k); '' = the default space.
    time_limit_s : float or None
        Budget [s]; None = ``default_time_limit_s``.
    max_iterations : int or None
        Optional iteration budget as well (reproducible runs).
    stop_at_first_solution : bool
    velocity_scaling, acceleration_scaling : float
        MoveIt scaling factors in (0, 1]; 0 = 1.0.
    seed : int or None
        None = draw one (reported in the outcome).
    cancel : threading.Event, optional
        Set from another thread to stop planning (answer PREEMPTED).
    progress_callback : callable, optional
        Called in the planning thread with a :class:`PlanProgress` about
        every ``progress_period_s``.
    start_missing_reason : str
        What to say when ``q_start`` is None (e.g. that no
        ``/joint_states`` was received).
    """

    q_goal: np.ndarray | None
    q_start: np.ndarray | None = None
    planner_id: str = ''
    planning_space: str = ''
    time_limit_s: float | None = None
    max_iterations: int | None = None
    stop_at_first_solution: bool = False
    velocity_scaling: float = 0.0
    acceleration_scaling: float = 0.0
    seed: int | None = None
    cancel: threading.Event | None = None
    progress_callback: Callable[[PlanProgress], None] | None = None
    start_missing_reason: str = 'the request has no start state'


def _nan() -> float:
    return float('nan')


@dataclass
class PlanMetrics:
    """Metrics of one request (msg/PlanningMetrics), of the geometric path.

    Definitions are those of :mod:`hdrrt_ros.core.metrics`; NaN marks a value
    that does not exist (no path, no cells, no extend step).
    """

    planning_time_s: float = 0.0
    time_to_first_solution_s: float = field(default_factory=_nan)
    iterations: int = 0
    tree_size: int = 0
    tree_growing_success: float = field(default_factory=_nan)
    path_length: float = field(default_factory=_nan)
    joint_movement: float = field(default_factory=_nan)
    path_cost: float = field(default_factory=_nan)
    unit_cost: float = field(default_factory=_nan)
    human_likeness: float = field(default_factory=_nan)


@dataclass
class PlanOutcome:
    """The answer to a :class:`PlanRequest`.

    Attributes
    ----------
    code : ErrorCode
    message : str
        What happened; on failure what was wrong and what was expected.
    path : ndarray of shape (p, 12) or None
        Geometric path in C from start to goal (raw planner path).
    trajectory : TimedTrajectory or None
        Set on SUCCESS only.
    metrics : PlanMetrics
    seed : int or None
        Seed the planner used.
    planner_id, planning_space : str
        What was actually used (defaults resolved).
    result : PlanResult or None
        The planner's raw result.
    """

    code: ErrorCode
    message: str
    path: np.ndarray | None = None
    trajectory: TimedTrajectory | None = None
    metrics: PlanMetrics = field(default_factory=PlanMetrics)
    seed: int | None = None
    planner_id: str = ''
    planning_space: str = ''
    result: PlanResult | None = None

    @property
    def success(self) -> bool:
        """Tell whether the code is SUCCESS."""
        return self.code is ErrorCode.SUCCESS


@dataclass(frozen=True)
class ValidatedRequest:
    """A :class:`PlanRequest` that passed validation, with its defaults resolved."""

    planner_id: str
    planning_space: str
    time_limit_s: float
    max_iterations: int | None
    velocity_scaling: float
    acceleration_scaling: float
    seed: int | None
    q_start: np.ndarray
    q_goal: np.ndarray


@dataclass(frozen=True)
class DemonstrationSummary:
    """What :meth:`PlanningPipeline.reload_demonstrations` loaded."""

    trials: tuple[str, ...]
    samples: int
    synergy_dimension: int
    explained_variance: float


class _ObservedTermination(Termination):
    """A :class:`Termination` that also reports progress every ``period`` seconds.

    Planners call :meth:`should_stop` once per iteration (HD-RRT* and the
    OMPL termination probe alike), so this sees the live iteration count of
    every planner without touching them.
    """

    def __init__(self, *, period: float, report: Callable[[int, bool], None] | None,
                 **kwargs) -> None:
        super().__init__(**kwargs)
        self.iterations = 0
        self.solved = False
        self._period = period
        self._report = report
        self._next = period

    def should_stop(self, iterations: int, solved: bool) -> bool:
        """Record the iteration, report progress when due, then decide."""
        self.iterations = iterations
        self.solved = self.solved or solved
        if self._report is not None and self.elapsed() >= self._next:
            self._next = self.elapsed() + self._period
            self._report(iterations, solved)
        return super().should_stop(iterations, solved)


class _PlanQueue:
    """First-come first-served admission of plans: one runs, at most ``capacity()`` wait.

    ``enter`` returns a ticket once it is the ticket's turn (or raises a
    :class:`CodedError`: FAILURE "busy" when the queue is full, PREEMPTED
    when the cancel event is set while waiting); ``leave`` hands the turn to
    the next ticket. Waiting threads poll their cancel event every
    ``poll_s``, so a cancelled or shut-down request leaves the queue at once.
    """

    def __init__(self, capacity: Callable[[], int], poll_s: float = 0.05) -> None:
        self._capacity = capacity
        self._poll_s = poll_s
        self._cond = threading.Condition()
        self._tickets: deque[object] = deque()
        self.refused = 0

    def __len__(self) -> int:
        with self._cond:
            return len(self._tickets)

    def enter(self, cancel: threading.Event | None) -> object:
        """Queue a request and wait for its turn; return its ticket."""
        ticket = object()
        with self._cond:
            capacity = self._capacity()
            if len(self._tickets) > capacity:
                self.refused += 1
                raise CodedError(
                    ErrorCode.FAILURE,
                    f'busy: one plan is running and {len(self._tickets) - 1} are waiting '
                    f'(max_queued_requests={capacity}); expected at most {capacity + 1} '
                    'requests at a time: try again when an answer has arrived')
            self._tickets.append(ticket)
            t0 = time.perf_counter()
            while self._tickets[0] is not ticket:
                if cancel is not None and cancel.is_set():
                    self._tickets.remove(ticket)
                    self._cond.notify_all()
                    raise CodedError(ErrorCode.PREEMPTED,
                                     f'cancelled while waiting for its turn '
                                     f'({time.perf_counter() - t0:.3f} s in the queue)')
                self._cond.wait(self._poll_s)
        return ticket

    def leave(self, ticket: object) -> None:
        """End the turn of ``ticket`` (the running request)."""
        with self._cond:
            if self._tickets and self._tickets[0] is ticket:
                self._tickets.popleft()
            else:   # pragma: no cover - a ticket leaves once, after its turn
                self._tickets.remove(ticket)
            self._cond.notify_all()


def _resolve(path: str, what: str, *, directory: bool = False) -> Path:
    """Return an existing file (or folder) given absolutely or relative to the package share."""
    p = Path(path).expanduser()
    if p.is_absolute():
        candidates = [p]
    else:
        candidates = share_file_candidates(path)
        if not directory:
            try:
                return find_share_file(path, PlanningSetupError)
            except PlanningSetupError as err:
                raise PlanningSetupError(f'{what}: {err}') from err
    for c in candidates:
        if (c.is_dir() if directory else c.is_file()):
            return c
    kind = 'folder or bag' if directory else 'file'
    raise PlanningSetupError(f'{what}={path!r}: no such {kind} (searched '
                             f'{[str(c) for c in candidates]})')


class PlanningPipeline:
    """Robot, scene, demonstrations, B_k and planners behind one ``plan`` call.

    Parameters
    ----------
    config : PlanningConfig, optional
    hdrrt_star : HdrrtStarParams, optional
        α, β, γ, ε … of HD-RRT* (Sec. IV-B of [1]).
    field_params : PotentialFieldParams, optional
        λ/σ of the field terms of Eqs. (3)–(6).

    Attributes
    ----------
    task : AssemblyTask
        The scene with its start/goal (the default query of the assembly task).
    robot : DualArmRobot
    joint_names : tuple of str
    limits : JointLimits
    cells : SynergyCells or None
    synergies : ZeroOrderSynergies
        Fitted on the demonstration samples.

    Raises
    ------
    PlanningSetupError
        Naming the file or parameter that cannot be used.

    Notes
    -----
    ``plan`` calls are served one at a time, in arrival order (OMPL's seed
    and log state are process-wide); at most ``max_queued_requests`` valid
    requests wait, further ones are refused "busy" (module docstring).
    Validation runs in the caller's thread, on a second copy of the scene
    (the scene's pinocchio/coal buffers are not thread-safe), so bad
    requests are answered at once while a plan runs. Parameter updates and
    reloads may come from other threads: each request works on a snapshot of
    them.
    """

    def __init__(self, config: PlanningConfig | None = None, *,
                 hdrrt_star: HdrrtStarParams | None = None,
                 field_params: PotentialFieldParams | None = None) -> None:
        self.config = config or PlanningConfig()
        self.hdrrt_star = hdrrt_star or TASK_HDRRT_STAR
        self.field_params = field_params or TASK_FIELD
        self._queue = _PlanQueue(lambda: self.config.max_queued_requests)
        self._check_lock = threading.Lock()
        self._state_lock = threading.RLock()
        self._fields: OrderedDict[bytes, PotentialField] = OrderedDict()
        cfg = self.config
        try:
            robot = None
            if cfg.urdf_file or cfg.robot_description_file:
                robot = DualArmRobot(
                    _resolve(cfg.urdf_file or 'urdf/dual_ur5.urdf', 'urdf_file'),
                    _resolve(cfg.robot_description_file or 'config/robot/dual_ur5.yaml',
                             'robot_description_file'))
            self.task: AssemblyTask = load_assembly_task(
                _resolve(cfg.scene_file, 'scene_file'), robot=robot)
            self.robot = self.task.scene.robot
            # what the planners query; the dense re-check of paths stays on self.scene
            self.planning_scene = (PrimitiveScene(self.task.scene)
                                   if cfg.scene_backend == SCENE_PRIMITIVES else self.task.scene)
            # validation's own scene: requests are checked while a plan uses self.scene
            self._check_scene = load_assembly_task(self.task.path, robot=self.robot).scene
            self.joint_names = tuple(self.robot.joint_names)
            self.configuration_space = self.robot.configuration_space()
            if cfg.joint_limits_file:
                self.limits: JointLimits = load_joint_limits(
                    _resolve(cfg.joint_limits_file, 'joint_limits_file'), self.joint_names,
                    self.robot.velocity_limit)
            else:
                self.limits = load_robot_joint_limits(self.robot)
            self.cells = (SynergyCells.load(_resolve(cfg.cells_file, 'cells_file'))
                          if cfg.cells_file else None)
        except PlanningSetupError:
            raise
        except HdrrtError as err:
            raise PlanningSetupError(f'planning pipeline: {err}') from err
        if self.cells is not None and self.cells.n_joints != len(self.joint_names):
            raise PlanningSetupError(
                f'cells_file={cfg.cells_file!r}: cells of {self.cells.n_joints} joints; '
                f'expected {len(self.joint_names)}')
        self.reload_demonstrations()

    # -- state ------------------------------------------------------------------------
    @property
    def scene(self):
        """Return the task's :class:`DualArmScene` (exact: start/goal checks, path re-check)."""
        return self.task.scene

    def reload_demonstrations(self) -> DemonstrationSummary:
        """Read the demonstration bags again, refit B_k and drop the cached fields.

        The new state replaces the old one only when everything loaded: on an
        error the pipeline keeps planning with the previous demonstrations.

        Raises
        ------
        PlanningSetupError
            Naming the bag or folder that could not be read.
        """
        cfg = self.config
        trials = []
        for entry in cfg.demonstrations:
            where = _resolve(entry, 'demonstrations', directory=True)
            try:
                trials.extend(load_trials(str(where), roles=cfg.demonstration_roles,
                                          joint_names=self.joint_names))
            except HdrrtError as err:
                raise PlanningSetupError(f'demonstrations: {err}') from err
        if not trials:
            raise PlanningSetupError(
                f'demonstrations {list(cfg.demonstrations)}: no trial with a role in '
                f'{list(cfg.demonstration_roles)}')
        demos = [t.q for t in trials]
        samples = np.vstack(demos)
        try:
            synergies = ZeroOrderSynergies(
                variance_threshold=cfg.synergy_variance).fit(samples)
            subspace = synergies.subspace(self.configuration_space,
                                          cfg.synergy_dimension or None)
        except HdrrtError as err:
            raise PlanningSetupError(f'synergies of the demonstrations: {err}') from err
        k = subspace.dim
        summary = DemonstrationSummary(
            tuple(t.name for t in trials), int(samples.shape[0]), k,
            float(synergies.explained_variance_ratio_[:k].sum()))
        with self._state_lock:
            self.trials = tuple(trials)
            self.demonstrations = tuple(demos)
            self.synergies = synergies
            self.subspace: PlanningSpace = subspace
            self._fields.clear()
        _LOG.debug('planning: %d demonstrations (%d samples), B_%d (%.1f %% variance)',
                   len(trials), summary.samples, k, 100 * summary.explained_variance)
        return summary

    def task_region(self, q_start: np.ndarray, q_goal: np.ndarray) -> ConfigurationSpace:
        """Return the part of C that plans in C sample: the task region.

        The axis-aligned box of the demonstration samples, q_start and q_goal,
        widened by ``sampling_margin`` on every joint and clipped to the joint
        limits. The paper bounds the relevant region of C by the captured
        motions (the box B(⁰S_G), Sec. III-B of [1]); sampling the whole
        ±2π box of the UR5 instead (12.6 rad per joint) leaves a
        single-tree planner exploring mostly irrelevant space: on the
        assembly task neither HD-RRT* nor OMPL's RRT found a path in 30–90 s
        there, while in this region HD-RRT* does within seconds.
        """
        with self._state_lock:
            samples = np.vstack([*self.demonstrations, q_start[None], q_goal[None]])
        cs = self.configuration_space
        m = self.config.sampling_margin
        return ConfigurationSpace(np.maximum(cs.lower, samples.min(axis=0) - m),
                                  np.minimum(cs.upper, samples.max(axis=0) + m),
                                  joint_names=cs.joint_names)

    def problem(self, planning_space: str, q_start: np.ndarray,
                q_goal: np.ndarray) -> PlanningProblem:
        """Return the problem a request plans: space, Eq. (1) objective, start and goal.

        In ``SPACE_FULL`` the space is the :meth:`task_region` (the whole C
        when ``sampling_margin`` < 0); in ``SPACE_SYNERGY`` it is B_k with its
        box widened to hold the projections of q_start and q_goal (every
        planner then samples the same box). The cost is Eq. (1) of [1] on the
        field toward ``q_goal``, ω_Γ from the straight start→goal motion and
        the resolution ``cost_resolution``.

        Raises
        ------
        PlanningSetupError
            If ``planning_space`` is not one of :data:`SPACES`.
        ProblemError
            If q_start or q_goal is invalid or in collision.
        """
        if planning_space not in SPACES:
            raise PlanningSetupError(f'planning_space={planning_space!r}: expected one of '
                                     f'{list(SPACES)}')
        with self._state_lock:
            subspace = self.subspace
            pf = self.potential_field(q_goal)
        cs = self.configuration_space
        if planning_space == SPACE_FULL and self.config.sampling_margin >= 0.0:
            cs = self.task_region(q_start, q_goal)
        cost = MotionCost.with_straight_motion_weights(
            pf, cs, q_start, q_goal, resolution=self.config.cost_resolution)
        if planning_space == SPACE_SYNERGY:
            space = subspace.including(np.stack([subspace.project(q_start),
                                                 subspace.project(q_goal)]))
        else:
            space = cs.full_space()
        return PlanningProblem(space, cost, q_start, q_goal)

    def set_planner_params(self, params: HdrrtStarParams) -> None:
        """Use new HD-RRT* parameters from the next request on."""
        with self._state_lock:
            self.hdrrt_star = params

    def set_field_params(self, params: PotentialFieldParams) -> None:
        """Use new field parameters from the next request on (drops the cached fields)."""
        with self._state_lock:
            self.field_params = params
            self._fields.clear()

    def potential_field(self, q_goal: np.ndarray) -> PotentialField:
        """Return V of Eq. (2) of [1] toward ``q_goal``, cached per goal."""
        key = np.ascontiguousarray(q_goal, dtype=float).tobytes()
        with self._state_lock:
            cached = self._fields.get(key)
            if cached is not None:
                self._fields.move_to_end(key)
                return cached
            pf = PotentialField(self.demonstrations, q_goal, self.planning_scene,
                                self.field_params)
            self._fields[key] = pf
            while len(self._fields) > self.config.field_cache_size:
                self._fields.popitem(last=False)
            return pf

    # -- validation -------------------------------------------------------------------
    def _check_options(self, request: PlanRequest) -> dict:
        cfg = self.config
        planner_id = request.planner_id or cfg.default_planner
        if planner_id not in PLANNER_IDS:
            raise CodedError(ErrorCode.INVALID_GROUP_NAME,
                             f'planner_id={request.planner_id!r} is unknown; expected one of '
                             f'{list(PLANNER_IDS)} or "" (= {cfg.default_planner})')
        space = request.planning_space or cfg.default_space
        if space not in SPACES:
            raise CodedError(ErrorCode.INVALID_GROUP_NAME,
                             f'planning_space={request.planning_space!r} is unknown; expected '
                             f'one of {list(SPACES)} or "" (= {cfg.default_space})')
        budget = request.time_limit_s
        if budget is None:
            budget = cfg.default_time_limit_s
        if isinstance(budget, bool) or not isinstance(budget, (int, float, np.floating)) \
                or not math.isfinite(budget) or not 0 < budget <= cfg.max_time_limit_s:
            raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                             f'allowed planning time {budget!r} s: expected a number in '
                             f'(0, {cfg.max_time_limit_s:g}] s (max_time_limit_s)')
        iterations = request.max_iterations
        if iterations is not None and (isinstance(iterations, bool)
                                       or not isinstance(iterations, (int, np.integer))
                                       or iterations < 1):
            raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                             f'max_iterations={iterations!r}: expected an integer >= 1 or None')
        try:
            v_scale = scaling_factor(request.velocity_scaling, 'max_velocity_scaling_factor')
            a_scale = scaling_factor(request.acceleration_scaling,
                                     'max_acceleration_scaling_factor')
        except InvalidParameterError as err:
            raise CodedError(ErrorCode.INVALID_MOTION_PLAN, str(err)) from err
        seed = request.seed
        if seed is not None:
            low, high = _HDRRT_SEED_RANGE if planner_id == PLANNER_HDRRT_STAR \
                else _OMPL_SEED_RANGE
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) \
                    or not low <= seed <= high:
                raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                                 f'seed={seed!r}: {planner_id} takes integer seeds; '
                                 f'expected one in [{low}, {high}] (or none: drawn at '
                                 'random)')
            seed = int(seed)
        return dict(planner_id=planner_id, planning_space=space, time_limit_s=float(budget),
                    max_iterations=None if iterations is None else int(iterations),
                    velocity_scaling=v_scale, acceleration_scaling=a_scale, seed=seed)

    def _check_state(self, q: np.ndarray | None, what: str, missing: str) -> np.ndarray:
        start = what == 'start'
        if q is None:
            raise CodedError(ErrorCode.START_STATE_INVALID if start
                             else ErrorCode.INVALID_GOAL_CONSTRAINTS, missing)
        n = len(self.joint_names)
        try:
            arr = np.asarray(q, dtype=float).reshape(-1)
        except (TypeError, ValueError) as err:
            raise CodedError(ErrorCode.INVALID_ROBOT_STATE,
                             f'{what} state is not numeric ({err})') from err
        if arr.size != n:
            raise CodedError(ErrorCode.INVALID_ROBOT_STATE,
                             f'{what} state has {arr.size} values; expected {n} (joints '
                             f'{list(self.joint_names)})')
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            raise CodedError(ErrorCode.INVALID_ROBOT_STATE,
                             f'{what} state has NaN/inf at joints '
                             f'{[self.joint_names[i] for i in bad]}; expected finite radians')
        cs = self.configuration_space
        outside = np.flatnonzero((arr < cs.lower) | (arr > cs.upper))
        if outside.size:
            i = int(outside[0])
            raise CodedError(
                ErrorCode.START_STATE_INVALID if start else ErrorCode.GOAL_STATE_INVALID,
                f'{what} state: joint {self.joint_names[i]}={arr[i]:.6g} rad is outside its '
                f'limits [{cs.lower[i]:.6g}, {cs.upper[i]:.6g}]'
                + (f' ({outside.size} joints outside)' if outside.size > 1 else ''))
        with self._check_lock:
            collides = not self._check_scene.query(arr[None]).valid[0]
            pairs = self._check_scene.colliding_pairs(arr) if collides else []
        if collides:
            shown = ', '.join(f'{a}–{b} ({d * 1000:.0f} mm)' for a, b, d in pairs[:4])
            raise CodedError(
                ErrorCode.START_STATE_IN_COLLISION if start else ErrorCode.GOAL_IN_COLLISION,
                f'{what} state is in collision: {shown or "scene reports a collision"}')
        return arr

    def validate(self, request: PlanRequest) -> ValidatedRequest:
        """Check a request against the table of the module docstring.

        Returns
        -------
        ValidatedRequest
            The request with defaults resolved and states checked.

        Raises
        ------
        CodedError
            With the code of the first table row the request violates.
        """
        options = self._check_options(request)
        q_start = self._check_state(request.q_start, 'start',
                                    f'no start state: {request.start_missing_reason}')
        q_goal = self._check_state(request.q_goal, 'goal',
                                   'no goal state: the request\'s goal is empty; give every '
                                   f'joint of {list(self.joint_names)}')
        return ValidatedRequest(q_start=q_start, q_goal=q_goal, **options)

    # -- planning ---------------------------------------------------------------------
    def _planner(self, planner_id: str, params: HdrrtStarParams):
        if planner_id == PLANNER_HDRRT_STAR:
            return HdrrtStar(params)
        from ..core.planners.ompl_baselines import OmplPlanner
        cfg = self.config
        range_ = cfg.ompl_range if cfg.ompl_range > 0 and planner_id != 'BITstar' else None
        return OmplPlanner(planner_id, simplify=cfg.ompl_simplify, range_=range_)

    def plan(self, request: PlanRequest) -> PlanOutcome:
        """Validate, plan, time-parameterise and score one request.

        Never raises for bad input or planning failures: the outcome's code
        says what happened (module docstring). Valid requests are served one
        at a time in arrival order; with ``max_queued_requests`` already
        waiting the answer is FAILURE "busy: …", and a request cancelled
        while it waits is answered PREEMPTED.
        """
        try:
            checked = self.validate(request)
            ticket = self._queue.enter(request.cancel)
        except CodedError as err:
            return PlanOutcome(err.code, str(err), planner_id=request.planner_id,
                               planning_space=request.planning_space)
        try:
            return self._plan(request, checked)
        finally:
            self._queue.leave(ticket)

    @property
    def queue_length(self) -> int:
        """Return the number of valid requests running or waiting (0 when idle)."""
        return len(self._queue)

    @property
    def busy_refusals(self) -> int:
        """Return how many requests were refused "busy" since the start."""
        return self._queue.refused

    def _plan(self, request: PlanRequest, checked: ValidatedRequest) -> PlanOutcome:
        planner_id, space_name = checked.planner_id, checked.planning_space
        q_start, q_goal, seed = checked.q_start, checked.q_goal, checked.seed
        iterations = checked.max_iterations
        outcome = PlanOutcome(ErrorCode.FAILURE, '', planner_id=planner_id,
                              planning_space=space_name)
        if request.cancel is not None and request.cancel.is_set():
            outcome.code, outcome.message = ErrorCode.PREEMPTED, 'cancelled before planning'
            return outcome
        if seed is None:
            seed = int(np.random.default_rng().integers(*_SEED_RANGE, endpoint=True))
        outcome.seed = seed
        with self._state_lock:
            params = self.hdrrt_star
        try:
            problem = self.problem(space_name, q_start, q_goal)
        except ProblemError as err:   # validated above: only reached on a changed scene
            code = {ProblemDefect.START_INVALID: ErrorCode.START_STATE_INVALID,
                    ProblemDefect.START_IN_COLLISION: ErrorCode.START_STATE_IN_COLLISION,
                    ProblemDefect.GOAL_INVALID: ErrorCode.GOAL_STATE_INVALID,
                    ProblemDefect.GOAL_IN_COLLISION: ErrorCode.GOAL_IN_COLLISION}[err.defect]
            outcome.code, outcome.message = code, str(err)
            return outcome
        space = problem.space
        planner = self._planner(planner_id, params)
        best = {'cost': math.nan, 'first': math.nan}
        callback = request.progress_callback

        def on_sample(sample: ProgressSample) -> None:
            if math.isfinite(sample.best_cost):
                if math.isnan(best['first']):
                    best['first'] = sample.time_s
                best['cost'] = sample.best_cost

        term: _ObservedTermination

        def report(n_iterations: int, solved: bool) -> None:
            if callback is not None:
                callback(PlanProgress(term.elapsed(), n_iterations, best['cost'],
                                      best['first'], None))

        term = _ObservedTermination(
            period=self.config.progress_period_s, report=report,
            time_limit_s=checked.time_limit_s,
            max_iterations=iterations, stop_at_first_solution=request.stop_at_first_solution,
            cancel=request.cancel)
        result = planner.solve(problem, term, seed=seed, progress_callback=on_sample)
        outcome.result = result
        outcome.seed = result.seed
        m = outcome.metrics
        m.planning_time_s = result.planning_time_s
        m.time_to_first_solution_s = result.time_to_first_solution_s
        m.iterations = result.iterations
        m.tree_size = result.tree_size
        tgs = result.tree_growing_success
        m.tree_growing_success = math.nan if tgs is None else float(tgs)
        if callback is not None:
            callback(PlanProgress(result.planning_time_s, result.iterations,
                                  result.cost if result.solved else math.nan,
                                  result.time_to_first_solution_s, result.tree_size))
        cancelled = request.cancel is not None and request.cancel.is_set()
        if not result.solved:
            outcome.code = self._failure_code(result, cancelled, iterations)
            outcome.message = (f'{planner.name} in {space.name}: {result.status.value}'
                               f' after {result.planning_time_s:.3f} s'
                               + (f': {result.message}' if result.message else ''))
            return outcome
        path = result.path
        outcome.path = path
        m.path_length = metrics.path_length(path)
        m.joint_movement = metrics.joint_movement(path)
        m.path_cost = float(result.cost)
        m.unit_cost = metrics.unit_cost(m.path_cost, m.path_length)
        if self.cells is not None and m.path_length > 0:
            m.human_likeness = evaluate_likeness(path, self.cells).q_p
        if cancelled:
            outcome.code = ErrorCode.PREEMPTED
            outcome.message = (f'{planner.name} in {space.name}: cancelled after '
                               f'{result.planning_time_s:.3f} s (a path had been found, cost '
                               f'{m.path_cost:.4g}; not time-parameterised)')
            return outcome
        cfg = self.config
        t0 = time.perf_counter()
        try:
            outcome.trajectory = time_parameterize_checked(
                path, self.limits, self.scene, velocity_scaling=checked.velocity_scaling,
                acceleration_scaling=checked.acceleration_scaling,
                sample_period=cfg.trajectory_sample_period,
                resolution=cfg.timing_resolution, max_rounds=cfg.timing_repair_rounds,
                space=self.configuration_space)     # the joint limits, not the task region
        except HdrrtError as err:   # TimingError, or a waypoint the check refuses
            outcome.code = ErrorCode.INVALID_MOTION_PLAN
            outcome.message = (f'{planner.name} in {space.name} found a path (cost '
                               f'{m.path_cost:.4g}) but its time parameterisation failed: {err}')
            return outcome
        traj = outcome.trajectory
        outcome.code = ErrorCode.SUCCESS
        notes = [f'{planner.name} in {space.name}: solved in {result.planning_time_s:.3f} s '
                 f'({result.iterations} iterations, first solution after '
                 f'{result.time_to_first_solution_s:.3f} s), cost {m.path_cost:.4g}, '
                 f'length {m.path_length:.3f} rad; trajectory {traj.duration:.2f} s, '
                 f'{len(traj.times)} points, timed in {time.perf_counter() - t0:.2f} s']
        if traj.repair_rounds:
            notes.append(f'{traj.added_waypoints} waypoints added in {traj.repair_rounds} '
                         'repair rounds where the spline collided')
        if result.message and not result.message.startswith('solved'):
            notes.append(result.message)
        outcome.message = '; '.join(notes)
        return outcome

    @staticmethod
    def _failure_code(result: PlanResult, cancelled: bool, iterations: int | None
                      ) -> ErrorCode:
        if cancelled or result.status is PlannerStatus.CANCELLED:
            return ErrorCode.PREEMPTED
        if result.status is PlannerStatus.TIMEOUT:
            if iterations is not None and result.iterations >= iterations:
                return ErrorCode.PLANNING_FAILED
            return ErrorCode.TIMED_OUT
        return ErrorCode.PLANNING_FAILED

    def default_query(self) -> tuple[np.ndarray, np.ndarray]:
        """Return the task's (q_start, q_goal), e.g. the assembly task of [1].

        Raises
        ------
        PlanningSetupError
            If the scene file gives no start or goal.
        """
        if self.task.q_start is None or self.task.q_goal is None:
            raise PlanningSetupError(f'{self.task.path}: q_start/q_goal are not given')
        return self.task.q_start.copy(), self.task.q_goal.copy()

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
Q_P of Eq. (13) when synergy cells are loaded, and the local index Q_L of
:mod:`hdrrt_ros.core.likeness_model` when its model file sits beside the
cells). It never imports ROS: the
planner node converts messages to a :class:`PlanRequest` and a
:class:`PlanOutcome` back to a response.

Every answer carries one of MoveIt's error codes; requests are checked in
the order of the table of :mod:`hdrrt_ros.pipeline.requests` (and of
``docs/error_codes.md``) before they enter the queue of
:mod:`hdrrt_ros.pipeline.queue`.

The configuration, request and outcome types live in
:mod:`~hdrrt_ros.pipeline.config`, :mod:`~hdrrt_ros.pipeline.requests` and
:mod:`~hdrrt_ros.pipeline.outcome`; this module re-exports the main names so
that ``from hdrrt_ros.pipeline.planning import PlanningConfig`` keeps working.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections import OrderedDict
import dataclasses
from dataclasses import dataclass
import logging
import math
from pathlib import Path
import threading
import time
from typing import Callable

import numpy as np

from ..core import metrics
from ..core.cost import MotionCost
from ..core.errors import HdrrtError
from ..core.field import PotentialField, PotentialFieldParams
from ..core.likeness import evaluate_likeness
from ..core.likeness_cost import SmoothLikeness
from ..core.likeness_model import load_beside_cells, local_likeness, LocalLikenessModel
from ..core.planners.base import (PlannerStatus, PlanningProblem, PlanResult, ProblemDefect,
                                  ProblemError, ProgressSample, Termination)
from ..core.planners.hdrrt_star import HdrrtStar, HdrrtStarParams
from ..core.space import ConfigurationSpace, PlanningSpace
from ..core.synergies import SynergyCells, ZeroOrderSynergies
from ..core.human_timing import (HumanTimingModel, load_timing_model, TIMING_HUMAN,
                                 time_parameterize_human)
from ..core.timing import JointLimits, time_parameterize_checked, TimedTrajectory, TimingError
from ..io.demonstrations import load_trials
from ..io.resources import find_share_file, share_file_candidates
from ..robot.limits import load_joint_limits, load_robot_joint_limits
from ..robot.model import DualArmRobot
from ..robot.primitives import PrimitiveScene
from ..robot.scene import AssemblyTask, load_assembly_task
from .config import (MAX_TRAJECTORY_DURATION_S, PLANNER_HDRRT_STAR, PLANNER_IDS,
                     PlanningConfig, PlanningSetupError, SCENE_PRIMITIVES,
                     SEED_RANGE, SPACE_FULL, SPACE_SYNERGY, SPACES, TASK_FIELD,
                     TASK_HDRRT_STAR)
from .error_codes import CodedError, ErrorCode
from .outcome import PlanMetrics, PlanOutcome, PlanProgress
from .queue import PlanQueue
from .requests import PlanRequest, RequestValidator, ValidatedRequest

# the main names of the pipeline, re-exported from their modules
__all__ = ['PLANNER_HDRRT_STAR', 'PLANNER_IDS', 'SPACE_FULL', 'SPACE_SYNERGY', 'SPACES',
           'TASK_FIELD', 'TASK_HDRRT_STAR', 'PlanningConfig', 'PlanningSetupError',
           'PlanRequest', 'PlanProgress', 'PlanMetrics', 'PlanOutcome', 'ValidatedRequest',
           'PlanningPipeline', 'DemonstrationSummary']

_LOG = logging.getLogger(__name__)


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


#: Neighbour query of the likeness term in HD-RRT*'s tree (cKDTree eps, K): measured
#: 1.8× the plain planner's time per iteration against 2.3× exact with K = 32 (docs/
#: likeness_planning.md).
LIKENESS_TREE_EPS = 1.0
LIKENESS_TREE_NEIGHBOURS = 8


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
    likeness_model : LocalLikenessModel or None
        The Q_L model beside ``cells_file`` (``<stem>_likeness.npz``), if any.
    timing_model : HumanTimingModel or None
        The human timing model of ``timing_model_file`` (None: "human" requests
        are answered INVALID_MOTION_PLAN).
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
        self._queue = PlanQueue(lambda: self.config.max_queued_requests)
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
            self.joint_names = tuple(self.robot.joint_names)
            self.configuration_space = self.robot.configuration_space()
            # validation's own scene: requests are checked while a plan uses self.scene
            self._validator = RequestValidator(
                self.joint_names, self.configuration_space,
                load_assembly_task(self.task.path, robot=self.robot).scene,
                lambda: self.config)
            if cfg.joint_limits_file:
                self.limits: JointLimits = load_joint_limits(
                    _resolve(cfg.joint_limits_file, 'joint_limits_file'), self.joint_names,
                    self.robot.velocity_limit)
            else:
                self.limits = load_robot_joint_limits(self.robot)
            self.cells = (SynergyCells.load(_resolve(cfg.cells_file, 'cells_file'))
                          if cfg.cells_file else None)
            self.likeness_model = (load_beside_cells(_resolve(cfg.cells_file, 'cells_file'))
                                   if cfg.cells_file else None)
            # the likeness term's model: another split of the free movements than the
            # model that scores (likeness_model), so the cost does not grade its own exam
            self.likeness_cost_model: LocalLikenessModel | None = (
                LocalLikenessModel.load(_resolve(cfg.likeness_cost_file, 'likeness_cost_file'))
                if cfg.likeness_cost_file else None)
            self._likeness_smooth: SmoothLikeness | None = None
            self.timing_model: HumanTimingModel | None = (
                load_timing_model(_resolve(cfg.timing_model_file, 'timing_model_file'))
                if cfg.timing_model_file else None)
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
        motions (the box B(⁰S_G), Sec. III-B of [1]); the whole ±2π box of
        the UR5 leaves a single-tree planner exploring mostly irrelevant space
        (docs/design.md, "Planning in C samples the task region").
        """
        with self._state_lock:
            samples = np.vstack([*self.demonstrations, q_start[None], q_goal[None]])
        cs = self.configuration_space
        m = self.config.sampling_margin
        return ConfigurationSpace(np.maximum(cs.lower, samples.min(axis=0) - m),
                                  np.minimum(cs.upper, samples.max(axis=0) + m),
                                  joint_names=cs.joint_names)

    def problem(self, planning_space: str, q_start: np.ndarray,
                q_goal: np.ndarray, *, likeness_weight: float = 0.0) -> PlanningProblem:
        """Return the problem a request plans: space, Eq. (1) objective, start and goal.

        In ``SPACE_FULL`` the space is the :meth:`task_region` (the whole C
        when ``sampling_margin`` < 0); in ``SPACE_SYNERGY`` it is B_k with its
        box scaled by ``synergy_box_scale`` (1 in [1]) and widened to hold the
        projections of q_start and q_goal (every planner then samples the same
        box). The cost is Eq. (1) of [1] on the
        field toward ``q_goal``, ω_Γ from the straight start→goal motion and
        the resolution ``cost_resolution``; with ``likeness_weight`` λ_L > 0
        plus the likeness term of :mod:`hdrrt_ros.core.likeness_cost` on the
        model of ``likeness_cost_file`` (ω_L = λ_L / c_L(q_start, q_goal)).

        Raises
        ------
        PlanningSetupError
            If ``planning_space`` is not one of :data:`SPACES`, or λ_L > 0
            without a ``likeness_cost_file`` model.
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
        smooth = None
        if likeness_weight > 0:
            if self.likeness_cost_model is None:
                raise PlanningSetupError(
                    f'likeness_weight={likeness_weight:g} needs the planner\'s Q_L model: set '
                    'planning.likeness_cost_file (hdrrt_regenerate --steps likeness writes '
                    'config/cells/free_movements_likeness_plan.npz)')
            with self._state_lock:
                if self._likeness_smooth is None:
                    # the tree's term: approximate neighbours, K = 8 (a search bias;
                    # the smoothing stage and every score use the exact model)
                    self._likeness_smooth = SmoothLikeness(
                        self.likeness_cost_model, neighbour_eps=LIKENESS_TREE_EPS,
                        neighbours=LIKENESS_TREE_NEIGHBOURS)
                smooth = self._likeness_smooth
        cost = MotionCost.with_straight_motion_weights(
            pf, cs, q_start, q_goal, resolution=self.config.cost_resolution,
            likeness=smooth, likeness_weight=likeness_weight)
        if planning_space == SPACE_SYNERGY:
            if self.config.synergy_box_scale != 1.0:
                subspace = subspace.scaled(self.config.synergy_box_scale)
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
    def validate(self, request: PlanRequest) -> ValidatedRequest:
        """Check a request: :meth:`RequestValidator.validate` on this pipeline's state."""
        return self._validator.validate(request)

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
            seed = int(np.random.default_rng().integers(*SEED_RANGE, endpoint=True))
        outcome.seed = seed
        with self._state_lock:
            params = self.hdrrt_star
        try:
            problem = self.problem(
                space_name, q_start, q_goal,
                likeness_weight=params.likeness_weight if planner_id == PLANNER_HDRRT_STAR
                else 0.0)
        except ProblemError as err:   # validated above: only reached on a changed scene
            code = {ProblemDefect.START_INVALID: ErrorCode.START_STATE_INVALID,
                    ProblemDefect.START_IN_COLLISION: ErrorCode.START_STATE_IN_COLLISION,
                    ProblemDefect.GOAL_INVALID: ErrorCode.GOAL_STATE_INVALID,
                    ProblemDefect.GOAL_IN_COLLISION: ErrorCode.GOAL_IN_COLLISION}[err.defect]
            outcome.code, outcome.message = code, str(err)
            return outcome
        except PlanningSetupError as err:     # likeness_weight > 0 without its model
            outcome.message = str(err)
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
        if self.likeness_model is not None and m.path_length > 0:
            m.local_likeness = local_likeness(path, self.likeness_model)
        if cancelled:
            outcome.code = ErrorCode.PREEMPTED
            outcome.message = (f'{planner.name} in {space.name}: cancelled after '
                               f'{result.planning_time_s:.3f} s (a path had been found, cost '
                               f'{m.path_cost:.4g}; not time-parameterised)')
            return outcome
        t0 = time.perf_counter()
        try:
            outcome.trajectory = self.time_path(path, checked)
        except HdrrtError as err:   # TimingError, or a waypoint the check refuses
            outcome.code = ErrorCode.INVALID_MOTION_PLAN
            outcome.message = (f'{planner.name} in {space.name} found a path (cost '
                               f'{m.path_cost:.4g}) but its time parameterisation failed: {err}')
            return outcome
        traj = outcome.trajectory
        m.timing, m.time_stretch, m.trajectory_duration = (traj.timing, traj.time_stretch,
                                                           traj.duration)
        if not traj.duration <= MAX_TRAJECTORY_DURATION_S:
            outcome.trajectory = None
            outcome.code = ErrorCode.INVALID_MOTION_PLAN
            outcome.message = (
                f'{planner.name} in {space.name} found a path (cost {m.path_cost:.4g}) but its '
                f'trajectory lasts {traj.duration:.4g} s, more than a trajectory message holds '
                f'({MAX_TRAJECTORY_DURATION_S} s, int32 seconds); expected a larger '
                f'max_velocity_scaling_factor (got {checked.velocity_scaling:g}) or '
                f'max_acceleration_scaling_factor (got {checked.acceleration_scaling:g})')
            return outcome
        outcome.code = ErrorCode.SUCCESS
        notes = [f'{planner.name} in {space.name}: solved in {result.planning_time_s:.3f} s '
                 f'({result.iterations} iterations, first solution after '
                 f'{result.time_to_first_solution_s:.3f} s), cost {m.path_cost:.4g}, '
                 f'length {m.path_length:.3f} rad; trajectory {traj.duration:.2f} s, '
                 f'{len(traj.times)} points, timed ({traj.timing}) in '
                 f'{time.perf_counter() - t0:.2f} s']
        smoothing = result.message.find('smoothed for Q_L')
        if smoothing >= 0:          # HD-RRT* with the likeness term: what the stage did
            notes.append(result.message[smoothing:])
        notes.extend(traj.notes)
        if traj.repair_rounds and traj.timing != TIMING_HUMAN:
            notes.append(f'{traj.added_waypoints} waypoints added in {traj.repair_rounds} '
                         'repair rounds where the spline collided')
        if result.message and not result.message.startswith('solved'):
            notes.append(result.message)
        outcome.message = '; '.join(notes)
        return outcome

    def time_path(self, path: np.ndarray, checked: ValidatedRequest) -> TimedTrajectory:
        """Time a planned path as the request asks, densely re-checked against the scene.

        ``time_optimal``: TOPP-RA with its repair
        (:func:`~hdrrt_ros.core.timing.time_parameterize_checked`), exactly as
        before the human timing existed. ``human``: the path smoothed (or its
        corners blended) and the learned profile
        (:func:`~hdrrt_ros.core.human_timing.time_parameterize_human`);
        where the blended path still collides after the repair rounds, or cannot
        be timed, the time-optimal timing is used instead and its ``notes``
        say so.

        Raises
        ------
        HdrrtError
            TimingError / TrajectoryRepairError of the time-optimal timing, an
            invalid waypoint, or a "human" request without a timing model.
        """
        cfg = self.config
        common = dict(velocity_scaling=checked.velocity_scaling,
                      acceleration_scaling=checked.acceleration_scaling,
                      sample_period=cfg.trajectory_sample_period,
                      resolution=cfg.timing_resolution, max_rounds=cfg.timing_repair_rounds,
                      space=self.configuration_space,   # the joint limits, not the task region
                      max_points=cfg.max_trajectory_points)
        fallback = ''
        if checked.timing == TIMING_HUMAN:
            if self.timing_model is None:
                raise PlanningSetupError('timing "human" needs a timing model: '
                                         'planning.timing_model_file is ""')
            try:
                return time_parameterize_human(path, self.limits, self.scene,
                                               self.timing_model, **common)
            except TimingError as err:    # still colliding, or no smooth timing
                fallback = f'human timing failed ({err}): fell back to time_optimal'
                _LOG.debug('planning: %s', fallback)
        traj = time_parameterize_checked(path, self.limits, self.scene, **common)
        if fallback:
            traj = dataclasses.replace(traj, notes=traj.notes + (fallback,))
        return traj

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

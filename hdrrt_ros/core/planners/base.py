"""The planner contract: problem, termination, status and result.

Modelled on OMPL's seams (``ompl::base::Planner``): a planner receives a
:class:`PlanningProblem` (planning space, scene validity, start, goal and the
cost objective) and a :class:`Termination` condition, and returns a
:class:`PlanResult` whose :class:`PlannerStatus` says how it ended. Failing to
find a path is a status, not an exception.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import enum
import threading
import time
from typing import Callable, Protocol

import numpy as np

from ..cost import MotionCost
from ..errors import InvalidProblemError
from ..space import PlanningSpace

__all__ = ['PlannerStatus', 'ProblemDefect', 'ProblemError', 'PlanningProblem', 'Termination',
           'ProgressSample', 'PlanResult', 'Planner']


class PlannerStatus(enum.Enum):
    """How a planning run ended (cf. ``ompl::base::PlannerStatus``)."""

    EXACT_SOLUTION = 'exact solution'
    TIMEOUT = 'timeout'              # budget exhausted without a solution
    CANCELLED = 'cancelled'          # stopped from outside before a solution
    INVALID_START = 'invalid start'
    INVALID_GOAL = 'invalid goal'

    @property
    def solved(self) -> bool:
        """Tell whether this status is an exact solution."""
        return self is PlannerStatus.EXACT_SOLUTION


class ProblemDefect(enum.Enum):
    """Why a :class:`PlanningProblem` was rejected (maps to MoveIt error codes)."""

    START_INVALID = 'start state invalid'
    START_IN_COLLISION = 'start state in collision'
    GOAL_INVALID = 'goal state invalid'
    GOAL_IN_COLLISION = 'goal state in collision'


class ProblemError(InvalidProblemError):
    """A planning problem was rejected; ``defect`` says which check failed."""

    def __init__(self, message: str, defect: ProblemDefect) -> None:
        super().__init__(message)
        self.defect = defect


@dataclass
class PlanningProblem:
    """A single-query planning problem in a planning space.

    Parameters
    ----------
    space : PlanningSpace
        Coordinates the planner samples and steers in (C or B_k).
    cost : MotionCost
        Objective of Eq. (1) with its field, scene and validity checker.
    q_start, q_goal : ndarray of shape (n,)
        Start and goal configurations in C [rad]. They may lie off a
        subspace: planners then connect them to their projections.

    Raises
    ------
    ProblemError
        If start or goal has the wrong size, is not finite, violates a joint
        limit or is in collision. ``defect`` tells which.
    """

    space: PlanningSpace
    cost: MotionCost
    q_start: np.ndarray
    q_goal: np.ndarray

    def __post_init__(self) -> None:
        cs = self.space.configuration_space
        for what in ('q_start', 'q_goal'):
            bad = ProblemDefect.START_INVALID if what == 'q_start' else ProblemDefect.GOAL_INVALID
            coll = (ProblemDefect.START_IN_COLLISION if what == 'q_start'
                    else ProblemDefect.GOAL_IN_COLLISION)
            try:
                q = cs.check_configuration(getattr(self, what), what)
            except InvalidProblemError as err:
                raise ProblemError(str(err), bad) from err
            if not self.cost.field.scene.query(q[None]).valid[0]:
                raise ProblemError(f'{what} {np.round(q, 4).tolist()} is in collision', coll)
            setattr(self, what, q)

    @property
    def configuration_space(self):
        """Return the joint space C."""
        return self.space.configuration_space

    def endpoints(self) -> tuple[np.ndarray, np.ndarray]:
        """Start and goal in planning coordinates (their projections onto the space).

        In C these are q_start and q_goal themselves. In a subspace B_k the
        planner plans between the orthogonal projections; :meth:`to_path`
        joins q_start and q_goal to them with straight motions.
        """
        return self.space.project(self.q_start), self.space.project(self.q_goal)

    def connector_motions(self):
        """Return the :class:`MotionBatch` of q_start→P(q_start) and P(q_goal)→q_goal.

        Certified validity and cost of Eq. (1) of [1] of the two straight
        motions every path in the space starts and ends with (both of length
        0 and cost 0 in C).
        """
        x_s, x_g = self.endpoints()
        q_from = np.stack([self.q_start, self.space.lift(x_g)])
        q_to = np.stack([self.space.lift(x_s), self.q_goal])
        return self.cost.motions(q_from, q_to)

    def connectors_valid(self) -> tuple[bool, bool]:
        """Whether the straight motions q_start→P(q_start), P(q_goal)→q_goal are valid."""
        valid = self.connector_motions().valid
        return bool(valid[0]), bool(valid[1])

    def to_path(self, x_path: np.ndarray) -> np.ndarray:
        """Lift a path in planning coordinates to C, from q_start to q_goal.

        Waypoints equal to their neighbour (the connectors in C, where the
        projection is the point itself) are dropped.
        """
        q = self.space.lift(np.atleast_2d(x_path))
        q = np.vstack([self.q_start, q, self.q_goal])
        keep = np.r_[True, np.linalg.norm(np.diff(q, axis=0), axis=1) > 1e-12]
        return q[keep]


@dataclass
class Termination:
    """When to stop: time budget, iteration budget, first solution, or cancel.

    Parameters
    ----------
    time_limit_s : float or None
        Wall-clock budget [s].
    max_iterations : int or None
        Iteration budget; runs bounded only by iterations are reproducible.
    stop_at_first_solution : bool
        Stop as soon as a solution exists.
    cancel : threading.Event, optional
        Set from another thread to stop the run (e.g. a cancelled action).
    """

    time_limit_s: float | None = None
    max_iterations: int | None = None
    stop_at_first_solution: bool = False
    cancel: threading.Event | None = None
    started: float = field(default_factory=time.perf_counter)

    def __post_init__(self) -> None:
        if self.time_limit_s is None and self.max_iterations is None \
                and not self.stop_at_first_solution and self.cancel is None:
            raise InvalidProblemError(
                'Termination: give a time limit, an iteration budget, '
                'stop_at_first_solution or a cancel event; otherwise the run never ends')
        if self.time_limit_s is not None and not self.time_limit_s > 0:
            raise InvalidProblemError(f'time_limit_s={self.time_limit_s!r}: expected > 0 s')
        if self.max_iterations is not None and self.max_iterations < 1:
            raise InvalidProblemError(f'max_iterations={self.max_iterations!r}: expected >= 1')

    def elapsed(self) -> float:
        """Seconds since the termination condition was created."""
        return time.perf_counter() - self.started

    def should_stop(self, iterations: int, solved: bool) -> bool:
        """Whether the run has to end now."""
        if solved and self.stop_at_first_solution:
            return True
        if self.max_iterations is not None and iterations >= self.max_iterations:
            return True
        if self.cancel is not None and self.cancel.is_set():
            return True
        return self.time_limit_s is not None and self.elapsed() >= self.time_limit_s


@dataclass(frozen=True)
class ProgressSample:
    """One point of the anytime profile: best cost after some iterations.

    ``best_cost`` is the cost of Eq. (1) of [1] of the whole path from
    q_start to q_goal (in B_k with both connectors), as ``PlanResult.cost``.
    """

    time_s: float
    iterations: int
    best_cost: float


@dataclass
class PlanResult:
    """Outcome of a planning run with the metrics of Tables I–III of [1].

    Attributes
    ----------
    status : PlannerStatus
    planner : str
        Planner name, e.g. ``'HD-RRT*'`` or ``'RRTstar (OMPL)'``.
    space : str
        ``'C'`` or ``'B_k'``.
    path : ndarray of shape (p, n) or None
        Waypoints in C from q_start to q_goal (raw tree path).
    cost : float
        c_P of Eq. (1) summed over the path (NaN without a path).
    cost_components : ndarray of shape (3,)
        Σ c_P, Σ c_I, Σ c_D.
    planning_time_s, time_to_first_solution_s : float
        Wall-clock times; the latter is NaN without a solution.
    iterations, tree_size : int
    extensions_attempted, extensions_valid : int or None
        ``None`` for planners without an extend step.
    progress : list of ProgressSample
        Best cost over time (anytime planners).
    seed : int or None
    message : str
    tree_nodes : ndarray of shape (t, n) or None
        Tree vertices lifted to C (for plots), when the planner exposes them.
    tree_parents : ndarray of shape (t,) or None
        Parent index of each vertex (−1 for the root).
    unsimplified_path : ndarray of shape (p', n) or None
        The planner's own path before a shortening post-processing (OMPL
        path simplification), when one ran; ``path`` is then the shortened
        one. None otherwise.
    simplify_time_s : float
        Time of that post-processing, included in ``planning_time_s``.
    """

    status: PlannerStatus
    planner: str
    space: str
    path: np.ndarray | None = None
    cost: float = float('nan')
    cost_components: np.ndarray = field(default_factory=lambda: np.full(3, np.nan))
    planning_time_s: float = 0.0
    time_to_first_solution_s: float = float('nan')
    iterations: int = 0
    tree_size: int = 0
    extensions_attempted: int | None = None
    extensions_valid: int | None = None
    progress: list[ProgressSample] = field(default_factory=list)
    seed: int | None = None
    message: str = ''
    tree_nodes: np.ndarray | None = None
    tree_parents: np.ndarray | None = None
    unsimplified_path: np.ndarray | None = None
    simplify_time_s: float = 0.0

    @property
    def solved(self) -> bool:
        """Tell whether the run returned a collision-free path to the goal."""
        return self.status.solved and self.path is not None

    @property
    def tree_growing_success(self) -> float | None:
        """Return valid / attempted extensions (Table II of [1]); None if n/a."""
        if self.extensions_attempted is None or self.extensions_valid is None:
            return None
        if self.extensions_attempted == 0:
            return float('nan')
        return self.extensions_valid / self.extensions_attempted


ProgressCallback = Callable[[ProgressSample], None]


class Planner(Protocol):
    """What every planner (ours and the OMPL baselines) offers."""

    name: str

    def solve(self, problem: PlanningProblem, termination: Termination, *,
              seed: int | None = None,
              progress_callback: ProgressCallback | None = None) -> PlanResult:
        """Plan from ``problem.q_start`` to ``problem.q_goal`` until ``termination``."""

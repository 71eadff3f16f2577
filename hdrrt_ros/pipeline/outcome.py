"""What a plan request gets back: progress reports, metrics and the outcome.

:class:`PlanProgress` is the action's feedback, :class:`PlanMetrics` the
metrics of msg/PlanningMetrics (definitions of :mod:`hdrrt_ros.core.metrics`)
and :class:`PlanOutcome` the answer, with its MoveIt error code.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core.planners.base import PlanResult
from ..core.timing import TimedTrajectory
from .error_codes import ErrorCode

__all__ = ['PlanMetrics', 'PlanOutcome', 'PlanProgress']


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
    local_likeness: float = field(default_factory=_nan)
    #: Timing used: 'human' or 'time_optimal' ('' before timing).
    timing: str = ''
    #: Uniform slow-down k ≥ 1 applied because a limit bound (1.0: none).
    time_stretch: float = field(default_factory=_nan)
    #: Duration of the trajectory [s].
    trajectory_duration: float = field(default_factory=_nan)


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

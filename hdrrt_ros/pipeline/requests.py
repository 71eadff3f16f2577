"""Plan requests and their validation, in the order of the error-code table.

Every answer carries one of MoveIt's error codes
(:class:`~hdrrt_ros.pipeline.error_codes.ErrorCode`). Requests are validated in
the order of the table below, so a request with several defects gets the
code of the first row it violates. The size bounds come first
(:func:`check_request_size`, before the message is converted): an oversize
request costs the node no more than counting its fields.

==========================================================  ============================
Input or outcome                                            Code
==========================================================  ============================
start or goal with more than ``max_request_joints``         INVALID_ROBOT_STATE (-17)
names, positions, velocities or efforts
a joint name longer than ``max_string_length``              INVALID_ROBOT_STATE (-17)
planner id, planning space or frame id longer than          INVALID_GROUP_NAME (-15)
``max_string_length``
unknown planner id                                          INVALID_GROUP_NAME (-15)
unknown planning space                                      INVALID_GROUP_NAME (-15)
budget ≤ 0, NaN/inf, above ``max_time_limit_s``;            INVALID_MOTION_PLAN (-2)
iteration budget < 1; scaling factor outside [0, 1] or
NaN; seed outside the planner's range; unknown timing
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

* *Sizes.* MoveIt bounds nothing; a request of 80 000 joint names is still
  a malformed robot state (INVALID_ROBOT_STATE), and an oversize planner id
  or space cannot name a configuration (INVALID_GROUP_NAME). The message
  gives the size found and the parameter that bounds it.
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
A trajectory longer than ``max_trajectory_points`` samples at the period
is sampled more coarsely instead (the period grows with the duration), so a
tiny velocity scaling factor gets a bounded trajectory.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
import threading
from typing import Any, Callable, Mapping, Sequence, TYPE_CHECKING

import numpy as np

from ..core.errors import InvalidParameterError
from ..core.human_timing import TIMING_MODES
from ..core.space import ConfigurationSpace
from ..core.timing import scaling_factor
from .config import (HDRRT_SEED_RANGE, OMPL_SEED_RANGE, PLANNER_HDRRT_STAR, PLANNER_IDS,
                     PlanningConfig, SPACES)
from .error_codes import CodedError, ErrorCode

if TYPE_CHECKING:   # pragma: no cover - annotations only
    from .outcome import PlanProgress

__all__ = ['PlanRequest', 'RequestValidator', 'ValidatedRequest', 'check_request_size']

#: Fields of a joint state whose length is bounded by ``max_request_joints``.
_STATE_ARRAYS = ('name', 'position', 'velocity', 'effort')


def check_request_size(states: Mapping[str, Any], strings: Mapping[str, str],
                       config: PlanningConfig) -> None:
    """Refuse a request whose fields exceed the size bounds (the table's first rows).

    Runs before anything else looks at the request: it only takes lengths,
    then reads the names of states within the bound, so an oversize request
    is refused in time independent of its size.

    Parameters
    ----------
    states : mapping of str to joint state
        ``{'start': msg.start, 'goal': msg.goal}``: objects with ``name``,
        ``position``, ``velocity`` and ``effort`` sequences and, optionally,
        ``header.frame_id`` (``sensor_msgs/JointState``, duck-typed).
    strings : mapping of str to str
        Named strings of the request (``{'planner_id': …}``).
    config : PlanningConfig
        ``max_request_joints`` and ``max_string_length``.

    Raises
    ------
    CodedError
        INVALID_ROBOT_STATE for too many joint entries or a too long joint
        name, INVALID_GROUP_NAME for a too long string; the message names the
        field, its size and the parameter that bounds it.
    """
    max_joints, max_chars = config.max_request_joints, config.max_string_length
    for what, state in states.items():
        for array in _STATE_ARRAYS:
            n = len(getattr(state, array, ()))
            if n > max_joints:
                raise CodedError(ErrorCode.INVALID_ROBOT_STATE,
                                 f'{what}: {n} joint {array}s; expected at most {max_joints} '
                                 '(planning.max_request_joints; the robot has 12 joints)')
    for what, state in states.items():
        for i, name in enumerate(getattr(state, 'name', ())):
            if len(name) > max_chars:
                raise CodedError(ErrorCode.INVALID_ROBOT_STATE,
                                 f'{what}: joint name {i} has {len(name)} characters; expected '
                                 f'at most {max_chars} (planning.max_string_length)')
    named = dict(strings)
    for what, state in states.items():
        header = getattr(state, 'header', None)
        if header is not None:
            named[f'{what}.header.frame_id'] = header.frame_id
    for what, text in named.items():
        if len(text) > max_chars:
            raise CodedError(ErrorCode.INVALID_GROUP_NAME,
                             f'{what} has {len(text)} characters; expected at most '
                             f'{max_chars} (planning.max_string_length)')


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
    timing : str
        ``'human'`` or ``'time_optimal'``; '' = ``PlanningConfig.default_timing``.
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
    timing: str = ''
    cancel: threading.Event | None = None
    progress_callback: Callable[['PlanProgress'], None] | None = None
    start_missing_reason: str = 'the request has no start state'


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
    timing: str = 'human'


class RequestValidator:
    """Check :class:`PlanRequest` objects against the table of the module docstring.

    Parameters
    ----------
    joint_names : sequence of str
        The robot's joints, in the order of the request's vectors.
    space : ConfigurationSpace
        The joint limits.
    scene : Scene
        A scene of its own for the collision checks (a scene's buffers are
        not thread-safe: validation must not share the planner's).
    config : callable
        Returns the current :class:`PlanningConfig` (it may change at run
        time).

    Notes
    -----
    Thread-safe: calls from several threads share the scene under a lock.
    """

    def __init__(self, joint_names: Sequence[str], space: ConfigurationSpace, scene: Any,
                 config: Callable[[], PlanningConfig]) -> None:
        self.joint_names = tuple(joint_names)
        self._space = space
        self._scene = scene
        self._config = config
        self._lock = threading.Lock()

    def _check_options(self, request: PlanRequest) -> dict:
        cfg = self._config()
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
            low, high = HDRRT_SEED_RANGE if planner_id == PLANNER_HDRRT_STAR \
                else OMPL_SEED_RANGE
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) \
                    or not low <= seed <= high:
                raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                                 f'seed={seed!r}: {planner_id} takes integer seeds; '
                                 f'expected one in [{low}, {high}] (or none: drawn at '
                                 'random)')
            seed = int(seed)
        timing = request.timing or cfg.default_timing
        if timing not in TIMING_MODES:
            raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                             f'timing={request.timing!r} is unknown; expected one of '
                             f'{list(TIMING_MODES)} or "" (= {cfg.default_timing})')
        return dict(planner_id=planner_id, planning_space=space, time_limit_s=float(budget),
                    max_iterations=None if iterations is None else int(iterations),
                    velocity_scaling=v_scale, acceleration_scaling=a_scale, seed=seed,
                    timing=timing)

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
        cs = self._space
        outside = np.flatnonzero((arr < cs.lower) | (arr > cs.upper))
        if outside.size:
            i = int(outside[0])
            raise CodedError(
                ErrorCode.START_STATE_INVALID if start else ErrorCode.GOAL_STATE_INVALID,
                f'{what} state: joint {self.joint_names[i]}={arr[i]:.6g} rad is outside its '
                f'limits [{cs.lower[i]:.6g}, {cs.upper[i]:.6g}]'
                + (f' ({outside.size} joints outside)' if outside.size > 1 else ''))
        with self._lock:
            collides = not self._scene.query(arr[None]).valid[0]
            pairs = self._scene.colliding_pairs(arr) if collides else []
        if collides:
            shown = ', '.join(f'{a}–{b} ({d * 1000:.0f} mm)' for a, b, d in pairs[:4])
            raise CodedError(
                ErrorCode.START_STATE_IN_COLLISION if start else ErrorCode.GOAL_IN_COLLISION,
                f'{what} state is in collision: {shown or "scene reports a collision"}')
        return arr

    def validate(self, request: PlanRequest) -> ValidatedRequest:
        """Check a request against the table of the module docstring (after the sizes).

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

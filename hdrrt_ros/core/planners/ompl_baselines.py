"""OMPL planners behind the :class:`~hdrrt_ros.core.planners.base.Planner` interface.

These are the baselines a MoveIt user would pick (RRT, RRTConnect, RRT*,
Informed RRT*, BIT*), run on the same :class:`PlanningProblem` as HD-RRT*:
the same planning coordinates x (a ``RealVectorStateSpace`` over the box of
the :class:`PlanningSpace`), the same state validity checker
(:meth:`MotionCost.states_valid`: joint limits and scene collision, on the
lifted configuration q = origin + basis @ x) and the same motion-check
resolution δ. The OMPL objective is path length for every planner; the
returned path is then scored with the motion cost of Eq. (1) of [1]
(:meth:`MotionCost.path`), so all planners are compared on the same cost.

Facts about the OMPL 2.0.1 nanobind bindings this module relies on (found by
experiment, they are not documented):

* ``ob.PlannerTerminationCondition(fn)`` wraps a Python callable; the
  planners' ``solve`` accepts it (or a float). It is evaluated in the
  planning thread once per planner iteration, so it doubles as a progress
  probe. ``Planner.getPlannerProgressProperties()`` and
  ``ProblemDefinition.setIntermediateSolutionCallback`` cannot be used from
  Python (their C++ types have no converter).
* ``ou.RNG.setSeed`` after OMPL drew random numbers logs an error and leaves
  ``ou.RNG.getSeed()`` unchanged, but still re-seeds OMPL's seed generator.
* ``BITstar.getPlannerData`` leaks the planner's whole graph (and keeps the
  ``SpaceInformation`` alive, reported by nanobind as leaked at exit); its
  tree size is read from its final log line instead.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import logging
import math
import os
import re
import tempfile
import time
import traceback
from types import ModuleType, TracebackType
from typing import Any

import numpy as np

from ..errors import InvalidParameterError
from .base import (PlannerStatus, PlanningProblem, PlanResult, ProgressCallback, ProgressSample,
                   Termination)

__all__ = ['OmplPlanner', 'PLANNER_IDS']

_LOG = logging.getLogger(__name__)

#: Planner ids accepted by :class:`OmplPlanner` (class names in ``ompl.geometric``).
PLANNER_IDS = ('RRT', 'RRTConnect', 'RRTstar', 'InformedRRTstar', 'BITstar')
# Asymptotically optimal planners: they keep improving after the first solution.
_OPTIMIZING = frozenset({'RRTstar', 'InformedRRTstar', 'BITstar'})
# Planners with a ``range`` (maximum extension length) parameter.
_WITH_RANGE = frozenset({'RRT', 'RRTConnect', 'RRTstar', 'InformedRRTstar'})
_SEED_RANGE = (1, 2**32 - 1)
_LATE_SEED = 'Random number generation already started'
_BITSTAR_GRAPH = re.compile(r'graph has (\d+) vertices')
_LOG_LINE = re.compile(r'^(Debug|Info|Warning|Error|DEV1|DEV2):\s*(.*)$')


def _import_ompl() -> tuple[ModuleType, ModuleType, ModuleType]:
    """Import ``ompl.base``, ``ompl.geometric`` and ``ompl.util`` on first use."""
    try:
        from ompl import base as ob, geometric as og, util as ou
    except ImportError as err:  # pragma: no cover - ompl is a declared dependency
        raise ImportError(
            'OmplPlanner needs the OMPL Python bindings (pip install ompl)') from err
    return ob, og, ou


class _OmplLog:
    """Context manager that routes OMPL's log into a temporary file.

    OMPL prints to stdout/stderr through a process-wide output handler at a
    process-wide level (``LOG_DEBUG`` by default in the 2.0.1 wheels). Inside
    the context, messages down to ``LOG_INFO`` go to a file instead (so that
    BIT*'s final graph size and OMPL's seed error can be read back), and the
    previous handler and level are restored on exit. :attr:`messages` then
    holds ``(level, text)`` pairs, continuation lines joined.
    """

    def __init__(self, ou: ModuleType) -> None:
        self._ou = ou
        self._handler: Any = None
        self._path = ''
        self._level: Any = None
        self.messages: list[tuple[str, str]] = []

    def __enter__(self) -> '_OmplLog':
        fd, self._path = tempfile.mkstemp(prefix='hdrrt_ompl_', suffix='.log')
        os.close(fd)
        self._level = self._ou.getLogLevel()
        self._handler = self._ou.OutputHandlerFile(self._path)
        self._ou.useOutputHandler(self._handler)
        self._ou.setLogLevel(self._ou.LOG_INFO)
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self._ou.restorePreviousOutputHandler()
        self._ou.setLogLevel(self._level)
        self._handler = None     # closes the file
        try:
            with open(self._path, encoding='utf-8', errors='replace') as log_file:
                lines = log_file.read().splitlines()
        finally:
            os.unlink(self._path)
        for line in lines:
            match = _LOG_LINE.match(line)
            if match:
                self.messages.append((match.group(1), match.group(2).strip()))
            elif self.messages and line.strip():
                level, text = self.messages[-1]
                self.messages[-1] = (level, f'{text} ({line.strip()})')

    def contains(self, text: str) -> bool:
        """Whether any captured message contains ``text``."""
        return any(text in message for _, message in self.messages)

    def problems(self) -> list[str]:
        """Return the captured warnings and errors, without their source locations."""
        return [re.sub(r' \(at line .*\)$', '', text) for level, text in self.messages
                if level in ('Warning', 'Error')]


@dataclass
class _Run:
    """Plain-Python outcome of one OMPL solve (no OMPL object survives it)."""

    ompl_status: str = ''
    exact: bool = False
    approximate: bool = False
    approximate_gap: float = float('nan')
    x_path: np.ndarray | None = None
    x_path_unsimplified: np.ndarray | None = None
    path_length: float = float('nan')
    simplified_length: float = float('nan')
    simplify_time_s: float = 0.0
    iterations: int = 0
    tree_size: int | None = None
    time_to_first_solution_s: float = float('nan')
    progress: list[ProgressSample] = field(default_factory=list)
    error: BaseException | None = None


def _states(path: Any, k: int) -> np.ndarray:
    """Copy the states of an OMPL geometric path into a (p, k) array."""
    return np.array([[s[i] for i in range(k)] for s in path.getStates()],
                    dtype=float).reshape(-1, k)


def _batched_motion_validator(ob: ModuleType, si: Any, problem: PlanningProblem,
                              errors: list[BaseException]) -> Any:
    """Build an ``ob.MotionValidator`` that checks a motion in one ``MotionCost.motions`` call.

    The validator keeps no Python reference to ``si`` (OMPL holds a raw
    pointer), so ``si`` → validator → Python makes no reference cycle.
    """
    k = problem.space.dim
    lift = problem.space.lift
    motions = problem.cost.motions

    class _MotionValidator(ob.MotionValidator):
        """Straight motion x_a → x_b valid at every point of the cost's resolution."""

        def checkMotion(self, state_a: Any, state_b: Any) -> bool:  # noqa: N802 (OMPL API)
            """Whether the straight motion between the two states is valid."""
            if errors:
                return False
            try:
                q = lift(np.array([[state_a[i] for i in range(k)],
                                   [state_b[i] for i in range(k)]], dtype=float))
                return bool(motions(q[:1], q[1:]).valid[0])
            except BaseException as err:  # re-raised after solve
                errors.append(err)
                return False

    return _MotionValidator(si)


class OmplPlanner:
    """An OMPL geometric planner run on a :class:`PlanningProblem`.

    Parameters
    ----------
    planner_id : str
        One of :data:`PLANNER_IDS`: ``'RRT'``, ``'RRTConnect'``, ``'RRTstar'``,
        ``'InformedRRTstar'``, ``'BITstar'``.
    simplify : bool
        Shorten the solution with ``og.PathSimplifier.simplifyMax`` (what a
        MoveIt user gets by default). Off to compare raw tree paths, as in
        the tables of [1].
    range_ : float, optional
        Maximum extension length [rad] (OMPL's ``range``; HD-RRT*'s ε). By
        default OMPL picks 20 % of the space's maximum extent. BIT* has no
        range parameter.
    batch_motion_checks : bool
        Check each motion with one batched :meth:`MotionCost.motions` call
        (a Python ``ob.MotionValidator``), the validity check HD-RRT* uses,
        certified by clearances where the scene offers them. On by default,
        so that every planner is judged by the same validity checker; with
        ``False`` OMPL's discrete motion validator calls the state validity
        checker once per interpolated state at the same resolution (slower,
        docs/design.md, and it can step over C-obstacle corners thinner than
        the resolution).

    Attributes
    ----------
    name : str
        ``'<planner_id> (OMPL)'``, plus ``' + simplify'`` when simplifying.

    Raises
    ------
    InvalidParameterError
        For an unknown ``planner_id``, a non-positive ``range_`` or a range
        given to BIT*.

    Notes
    -----
    *Termination.* A Python ``PlannerTerminationCondition`` evaluates
    :meth:`Termination.should_stop` once per OMPL iteration: time limit,
    iteration budget, cancel event and, for the optimizing planners, the
    first exact solution (their objective's cost threshold is also set to
    infinity, so they stop by themselves). RRT and RRTConnect always stop at
    their first solution.

    *Metrics.* ``iterations`` is OMPL's ``numIterations()`` for RRT*,
    Informed RRT* and BIT* (BIT* counts one iteration per queue pop), and
    the number of planner loop iterations (termination-condition checks)
    for RRT and RRTConnect. ``tree_size`` is the vertex count of the planner
    data (both trees of RRTConnect; BIT*: its final graph, from its log).
    ``time_to_first_solution_s`` is when the termination probe first saw a
    finite best cost (at most one iteration late); for RRT, RRTConnect and
    runs that stop at the first solution it is the solve time.
    ``progress`` holds one :class:`ProgressSample` per improvement of the
    best cost *in OMPL's path-length objective* (length in planning
    coordinates, without the connectors of a subspace), not the cost of
    Eq. (1), which is only computed for the returned path (``cost``).
    ``extensions_attempted`` / ``extensions_valid`` are None: OMPL planners
    have no HD-RRT* extend step. Times are read from the termination clock
    (:meth:`Termination.elapsed`, as HD-RRT* does): ``planning_time_s`` ends
    after the OMPL solve and simplification, before the Eq. (1) evaluation.

    *Status.* EXACT_SOLUTION only for an exact OMPL solution. An approximate
    solution (closest approach to the goal) yields TIMEOUT with the message
    'approximate solution only' and no path; a set cancel event without a
    solution yields CANCELLED.

    *Seeds and processes.* OMPL has one process-wide seed generator from
    which every OMPL random number generator draws its seed when it is
    created. ``solve`` calls ``ou.RNG.setSeed(seed)`` before it creates any
    OMPL object of the run (with ``seed=None`` it draws a fresh seed, so
    ``PlanResult.seed`` always says which seed was used). OMPL only
    guarantees determinism when this happens before the process first drew
    random numbers; later it logs an error, keeps its reported first seed
    and re-seeds the generator anyway. Runs after the first one in a
    process were reproducible in our tests, but not guaranteed: the message
    then says so (and a warning is logged when a seed was given). Give every
    benchmark OMPL run a fresh process; bound it by ``max_iterations`` to
    make it reproducible (wall-clock limits never are).

    *Process-wide state.* The seed generator, log level and output handler
    of OMPL are global: do not run two ``solve`` calls concurrently in one
    process. During ``solve`` OMPL's log goes to a temporary file; it is
    forwarded to this module's logger at DEBUG, and the previous handler
    and level are restored. No OMPL object outlives ``solve`` (nanobind
    reports objects still alive at interpreter exit as leaks).
    """

    def __init__(self, planner_id: str, *, simplify: bool = False,
                 range_: float | None = None, batch_motion_checks: bool = True) -> None:
        if planner_id not in PLANNER_IDS:
            raise InvalidParameterError(
                f'planner_id={planner_id!r}: unknown OMPL planner; expected one of '
                f'{list(PLANNER_IDS)}')
        if range_ is not None:
            if not (isinstance(range_, (int, float)) and math.isfinite(range_)
                    and range_ > 0):
                raise InvalidParameterError(f'range_={range_!r}: expected > 0 rad')
            if planner_id not in _WITH_RANGE:
                raise InvalidParameterError(
                    f'range_: {planner_id} has no range parameter (planners with one: '
                    f'{sorted(_WITH_RANGE)})')
        _import_ompl()
        self.planner_id = planner_id
        self.simplify = bool(simplify)
        self.range_ = None if range_ is None else float(range_)
        self.batch_motion_checks = bool(batch_motion_checks)
        self.name = f'{planner_id} (OMPL)' + (' + simplify' if self.simplify else '')

    @property
    def optimizing(self) -> bool:
        """Whether the planner keeps improving its solution (RRT*, Informed RRT*, BIT*)."""
        return self.planner_id in _OPTIMIZING

    def __repr__(self) -> str:
        """Constructor-style representation."""
        return (f'OmplPlanner({self.planner_id!r}, simplify={self.simplify}, '
                f'range_={self.range_}, batch_motion_checks={self.batch_motion_checks})')

    def solve(self, problem: PlanningProblem, termination: Termination, *,
              seed: int | None = None,
              progress_callback: ProgressCallback | None = None) -> PlanResult:
        """Plan from ``problem.q_start`` to ``problem.q_goal`` with OMPL until ``termination``.

        Parameters
        ----------
        problem : PlanningProblem
            Planning space, cost (validity checker and resolution), start, goal.
        termination : Termination
            Time limit, iteration budget, first solution and/or cancel event.
        seed : int, optional
            OMPL seed in [1, 2³²−1]; drawn at random when None. See the class
            notes on seeds and processes.
        progress_callback : callable, optional
            Called in the planning thread with each new :class:`ProgressSample`.

        Returns
        -------
        PlanResult
            With the path in C (q_start … q_goal) and its cost of Eq. (1).

        Raises
        ------
        InvalidParameterError
            For a seed outside [1, 2³²−1].
        Exception
            Whatever the validity checker or ``progress_callback`` raised.
        """
        seed_used = self._check_seed(seed)
        space = problem.space
        result = PlanResult(PlannerStatus.TIMEOUT, planner=self.name, space=space.name,
                            seed=seed_used)

        start_ok, goal_ok = problem.connectors_valid()
        x_start, x_goal = problem.endpoints()
        for ok, x, status, what in ((start_ok, x_start, PlannerStatus.INVALID_START, 'q_start'),
                                    (goal_ok, x_goal, PlannerStatus.INVALID_GOAL, 'q_goal')):
            if not ok:
                result.status = status
                result.message = (f'the straight motion between {what} and its projection '
                                  f'onto {space.name} is in collision or leaves the joint '
                                  'limits')
            elif np.any(x < space.lower - 1e-9) or np.any(x > space.upper + 1e-9):
                result.status = status
                result.message = (f'the projection of {what} onto {space.name} lies outside '
                                  'the planning-space bounds (enlarge them with '
                                  'PlanningSpace.including)')
            else:
                continue
            result.planning_time_s = termination.elapsed()
            _LOG.debug('%s: %s', self.name, result.message)
            return result
        x_start = np.clip(x_start, space.lower, space.upper)
        x_goal = np.clip(x_goal, space.lower, space.upper)

        _, _, ou = _import_ompl()
        with _OmplLog(ou) as log:
            ou.RNG.setSeed(seed_used)
            run = self._run(problem, termination, x_start, x_goal, progress_callback)
        result.planning_time_s = termination.elapsed()
        for level, text in log.messages:
            _LOG.debug('%s: OMPL %s: %s', self.name, level, text)
        if run.error is not None:
            raise run.error

        notes = []
        if log.contains(_LATE_SEED):
            notes.append(f'OMPL had already drawn random numbers in this process: seed '
                         f'{seed_used} re-seeded its generator but reproducibility is not '
                         'guaranteed (use a fresh process per run)')
            if seed is not None:
                _LOG.warning('%s: %s', self.name, notes[-1])
        if self.planner_id == 'BITstar':
            sizes = [int(m.group(1)) for _, text in log.messages
                     for m in [_BITSTAR_GRAPH.search(text)] if m]
            run.tree_size = sizes[-1] if sizes else None
            if run.tree_size is None:
                notes.append('tree size unknown (BIT* did not log its graph size)')

        result.iterations = run.iterations
        result.tree_size = run.tree_size or 0
        result.progress = run.progress
        cancelled = termination.cancel is not None and termination.cancel.is_set()
        if run.exact and run.x_path is not None:
            result.status = PlannerStatus.EXACT_SOLUTION
            result.time_to_first_solution_s = run.time_to_first_solution_s
            result.path = problem.to_path(run.x_path)
            path_cost = problem.cost.path(result.path)
            result.cost = path_cost.cost
            result.cost_components = path_cost.components
            if self.simplify:
                result.unsimplified_path = problem.to_path(run.x_path_unsimplified)
                result.simplify_time_s = run.simplify_time_s
                notes.append(f'simplified: length {run.path_length:.4g} -> '
                             f'{run.simplified_length:.4g} rad in '
                             f'{run.simplify_time_s:.3g} s')
            if not path_cost.valid:
                notes.append('warning: the path fails the MotionCost validity check')
                _LOG.warning('%s: returned path fails the MotionCost validity check',
                             self.name)
            if cancelled:
                notes.append('cancelled after a solution was found')
        else:
            if run.ompl_status == 'Invalid start':
                result.status = PlannerStatus.INVALID_START
            elif run.ompl_status == 'Invalid goal':
                result.status = PlannerStatus.INVALID_GOAL
            elif cancelled:
                result.status = PlannerStatus.CANCELLED
            else:
                result.status = PlannerStatus.TIMEOUT
            if run.approximate:
                notes.insert(0, f'approximate solution only (distance to goal '
                                f'{run.approximate_gap:.4g})')
            else:
                notes.insert(0, f'no solution (OMPL status: {run.ompl_status})')
            notes.extend(f'OMPL: {text}' for text in dict.fromkeys(log.problems())
                         if _LATE_SEED not in text)
        result.message = '; '.join(notes)
        _LOG.debug('%s: %s in %.3f s, %d iterations, cost %.4g', self.name,
                   result.status.name, result.planning_time_s, result.iterations, result.cost)
        return result

    @staticmethod
    def _check_seed(seed: int | None) -> int:
        """Return the OMPL seed to use: ``seed`` checked, or a fresh random one."""
        low, high = _SEED_RANGE
        if seed is None:
            return int(np.random.default_rng().integers(low, high, endpoint=True))
        if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) \
                or not low <= seed <= high:
            raise InvalidParameterError(
                f'seed={seed!r}: OMPL seeds are integers in [{low}, {high}]')
        return int(seed)

    def _run(self, problem: PlanningProblem, termination: Termination,
             x_start: np.ndarray, x_goal: np.ndarray,
             progress_callback: ProgressCallback | None) -> _Run:
        """Build the OMPL problem, solve it and copy the outcome into plain Python.

        Every OMPL object is local to this call and released before it
        returns. The callables handed to OMPL capture no OMPL object that
        holds them: such a cycle runs through C++, the garbage collector
        cannot break it, and nanobind reports its objects as leaked at exit.
        A Python error raised inside a callback is kept, OMPL is stopped, and
        the error is returned in ``_Run.error``; its traceback reaches this
        frame (the callbacks' caller), hence the explicit release.
        """
        ob, og, _ = _import_ompl()
        out = _Run()
        errors: list[BaseException] = []
        space = problem.space
        k = space.dim
        lift = space.lift
        states_valid = problem.cost.states_valid
        optimizing = self.optimizing
        counters = {'checks': 0, 'best': math.inf}

        def is_valid(state: Any) -> bool:
            if errors:
                return False
            try:
                x = np.fromiter((state[i] for i in range(k)), dtype=float, count=k)
                return bool(states_valid(lift(x)[None])[0])
            except BaseException as err:  # re-raised after solve
                errors.append(err)
                return False

        def record(iterations: int, cost: float) -> None:
            now = termination.elapsed()
            if math.isnan(out.time_to_first_solution_s):
                out.time_to_first_solution_s = now
            counters['best'] = cost
            sample = ProgressSample(now, iterations, cost)
            out.progress.append(sample)
            if progress_callback is not None:
                progress_callback(sample)

        def stop() -> bool:
            if errors:
                return True
            try:
                iterations = planner.numIterations() if optimizing else counters['checks']
                solved = False
                if optimizing:
                    cost = planner.bestCost().value()
                    solved = math.isfinite(cost)
                    if solved and cost < counters['best']:
                        record(iterations, cost)
                done = termination.should_stop(iterations, solved)
                if not done:
                    counters['checks'] += 1
                return done
            except BaseException as err:  # re-raised after solve
                errors.append(err)
                return True

        state_space = bounds = si = start = goal = pdef = objective = None
        planner = status = path = data = None
        try:
            state_space = ob.RealVectorStateSpace(k)
            bounds = ob.RealVectorBounds(k)
            for i in range(k):
                bounds.setLow(i, float(space.lower[i]))
                bounds.setHigh(i, float(space.upper[i]))
            state_space.setBounds(bounds)
            si = ob.SpaceInformation(state_space)
            si.setStateValidityChecker(is_valid)
            # OMPL checks a motion at ceil(d / (fraction · maximum extent))
            # points; the maximum extent of a box is its diagonal ‖upper − lower‖.
            extent = float(np.linalg.norm(space.upper - space.lower))
            fraction = min(problem.cost.resolution / extent, 1.0 - 1e-9)
            si.setStateValidityCheckingResolution(fraction)
            if self.batch_motion_checks:
                si.setMotionValidator(_batched_motion_validator(ob, si, problem, errors))
            si.setup()

            start = state_space.allocState()
            goal = state_space.allocState()
            for i in range(k):
                start[i] = float(x_start[i])
                goal[i] = float(x_goal[i])
            pdef = ob.ProblemDefinition(si)
            pdef.setStartAndGoalStates(start, goal)
            objective = ob.PathLengthOptimizationObjective(si)
            if termination.stop_at_first_solution:
                # isSatisfied(c) is c < threshold: any finite cost ends the run.
                objective.setCostThreshold(objective.infiniteCost())
            pdef.setOptimizationObjective(objective)

            if self.planner_id == 'BITstar':
                planner = og.BITstar(si, 'BITstar')
            else:
                planner = getattr(og, self.planner_id)(si)
            if self.range_ is not None:
                planner.setRange(self.range_)
            planner.setProblemDefinition(pdef)
            planner.setup()

            status = planner.solve(ob.PlannerTerminationCondition(stop))
            solve_end = termination.elapsed()
            if errors:
                out.error = errors[0]
                errors.clear()
                traceback.clear_frames(out.error.__traceback__)
                return out
            out.ompl_status = status.asString()
            out.exact = bool(pdef.hasExactSolution())
            out.approximate = bool(pdef.hasApproximateSolution())
            out.iterations = int(planner.numIterations()) if optimizing else counters['checks']
            if out.approximate:
                out.approximate_gap = float(pdef.getSolutionDifference())
            if out.exact:
                path = pdef.getSolutionPath()
                out.path_length = float(path.length())
                if optimizing:
                    final = planner.bestCost().value()
                    if math.isfinite(final) and final < counters['best']:
                        record(out.iterations, final)
                if not out.progress:
                    record(out.iterations, out.path_length)
                out.time_to_first_solution_s = min(out.time_to_first_solution_s, solve_end)
                if self.simplify:
                    out.x_path_unsimplified = _states(path, k)
                    t_simplify = time.perf_counter()
                    og.PathSimplifier(si, None, objective).simplifyMax(path)
                    out.simplify_time_s = time.perf_counter() - t_simplify
                    out.simplified_length = float(path.length())
                out.x_path = _states(path, k)
            if self.planner_id != 'BITstar':
                data = ob.PlannerData(si)
                planner.getPlannerData(data)
                out.tree_size = int(data.numVertices())
            return out
        finally:
            state_space = bounds = si = start = goal = pdef = objective = None
            planner = status = path = data = None

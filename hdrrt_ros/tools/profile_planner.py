"""Profile HD-RRT* on the dual-arm assembly task.

Usage (candidate console script ``hdrrt_profile``)::

    python -m hdrrt_ros.tools.profile_planner                 # C and B_k, 10 seeds
    python -m hdrrt_ros.tools.profile_planner --space B_k --seeds 5 --time-limit 3

It prints, per planning space:

* iterations/s of an iteration-budgeted run (``--profile-iterations``) and
  where its time goes, as exclusive shares and µs per iteration: scene
  queries (pinocchio/coal distance calls), potential field (V_goal, V_paths
  and the repulsive terms, Eqs. (2)–(6) of [1]), motion-cost bookkeeping
  (interpolation, Eq. (1) integration, certification) and the planner's own
  logic per step (sampling, nearest neighbours, CSTEER, choose-parent,
  rewiring, the rest), with the planner logic against the scene-query time;
* scene configurations per iteration and µs per configuration;
* optionally the iterations/s of OMPL RRT* with the same validity checker
  (``--ompl-seconds``), and the ratio;
* optionally (``--batch-ab-iterations``) the field and motion-cost work of
  that many recorded iterations, replayed batched (one ``motions`` call and
  one ∇V call per iteration), as the planner calls it and one motion or
  configuration at a time: CPU µs per iteration and the ratios, in this
  process (:func:`record_iteration_work`, :func:`iteration_work_ab`);
* optionally (``--polyline-ab-iterations``) the field's point–polyline
  distances (V_paths of Eq. 4) of that many recorded iterations with the
  compiled kernel and with numpy, at the planner's batch sizes: CPU µs per
  call, the ratio and the agreement (:func:`polyline_ab`);
* the time to first solution over ``--seeds`` seeded runs (budget
  ``--time-limit``, stop at the first solution): success rate, median,
  quartiles, iterations and tree-growing success (Table II of [1]).

The problem is the one the planner node and ``hdrrt_bench`` plan
(:meth:`PlanningPipeline.problem`): the scene ``config/assembly_task.yaml``,
the bags of ``bags/demonstrations``, the field of Eq. (2) with
``--path-tolerance``, ω_Γ from the straight start→goal motion, C sampled in
the task region and B_k from the zero-order synergies (95 % variance); the
HD-RRT* parameters of the task (``TASK_HDRRT_STAR``) with ``--step-size``.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
import copy
from dataclasses import dataclass, field, fields, replace
import json
import math
import sys
import time
from typing import Any, Callable, Sequence

import numpy as np

from ..core.cost import MotionCost
from ..core.errors import HdrrtError
from ..core.field import PotentialField
from ..core.planners.base import PlanningProblem, Termination
from ..core.planners.hdrrt_star import HdrrtStar, HdrrtStarParams
from ..core.polyline import piece_counts, subdivide
from ..pipeline.config import (PlanningConfig, PlanningSetupError, SCENE_BACKENDS,
                               SCENE_PRIMITIVES, SPACE_FULL, SPACE_SYNERGY, TASK_FIELD,
                               TASK_HDRRT_STAR)
from ..pipeline.planning import PlanningPipeline
from .bench.cases import DENSE_STEP
from .runs import dense_path_valid

__all__ = ['ProfileError', 'TaskSetup', 'PartTimes', 'IterationWork', 'load_setup',
           'profile_run', 'record_iteration_work', 'iteration_work_ab', 'first_solutions',
           'main']


class ProfileError(HdrrtError):
    """The assembly task or its demonstrations cannot be loaded for profiling."""


class _Timers:
    """Exclusive wall time per part, for nested timed calls."""

    def __init__(self) -> None:
        self.total: dict[str, float] = {}
        self.calls: dict[str, int] = {}
        self._stack: list[list[float]] = []     # per open call: [child time]

    def wrap(self, part: str, fn: Callable) -> Callable:
        total, calls, stack = self.total, self.calls, self._stack
        total.setdefault(part, 0.0)
        calls.setdefault(part, 0)
        clock = time.perf_counter

        def timed(*args, **kwargs):
            stack.append([0.0])
            t0 = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                dt = clock() - t0
                child = stack.pop()[0]
                total[part] += dt - child
                calls[part] += 1
                if stack:
                    stack[-1][0] += dt
        return timed


class _TimedScene:
    """A scene whose ``query``/``gradient`` are timed; everything else is forwarded."""

    def __init__(self, scene: Any, timers: _Timers) -> None:
        self._scene = scene
        self.query = timers.wrap('scene', scene.query)
        self.gradient = timers.wrap('scene', scene.gradient)
        if callable(getattr(scene, 'gradients', None)):
            self.gradients = timers.wrap('scene', scene.gradients)
        self.points = 0
        query = self.query

        def counted(q):
            self.points += len(q)
            return query(q)
        self.query = counted

    def __getattr__(self, name: str) -> Any:
        return getattr(self._scene, name)


@dataclass
class TaskSetup:
    """Everything a profiled run needs: the pipeline and the problem it plans."""

    pipeline: PlanningPipeline
    problem: PlanningProblem
    field: PotentialField
    cost: MotionCost
    n_segments: int


_SPACES = {'C': SPACE_FULL, 'B_k': SPACE_SYNERGY}


def task_params(step_size: float, overrides: dict | None = None) -> HdrrtStarParams:
    """Return the task's HD-RRT* parameters with ε = ``step_size`` and ``overrides``."""
    task = {f.name: getattr(TASK_HDRRT_STAR, f.name) for f in fields(TASK_HDRRT_STAR)}
    return HdrrtStarParams.from_mapping({**task, 'step_size': step_size, **(overrides or {})},
                                        where='hdrrt_profile --param')


def load_setup(space_name: str, *, resolution: float = 0.1, path_tolerance: float = 0.005,
               scene_wrapper: Callable | None = None,
               scene_backend: str = SCENE_PRIMITIVES,
               synergy_box_scale: float = 1.0) -> TaskSetup:
    """Build the problem the planner node plans for the assembly task in ``space_name``.

    The problem comes from :meth:`PlanningPipeline.problem` (the node's, the
    benchmark's): in C the task region (``planning.sampling_margin``), in
    B_k the synergy box holding start and goal; the field of Eq. (2) of [1]
    on the demonstration bags, ω_Γ from the straight start→goal motion.

    Parameters
    ----------
    space_name : {'C', 'B_k'}
        The planning space: the task region of C or B_k.
    resolution : float
        δ of the motion cost [rad] (``planning.cost_resolution``).
    path_tolerance : float
        Demonstration simplification tolerance of the field [rad].
    scene_wrapper : callable, optional
        Applied to the field's scene (timing proxy); queries go through it.
    scene_backend : {'primitives', 'exact'}
        ``planning.scene_backend``: the planners' scene queries.
    synergy_box_scale : float
        ``planning.synergy_box_scale``: B_k's box half-widths times this.

    Raises
    ------
    ProfileError
        If ``space_name`` is unknown or the task cannot be loaded.
    """
    if space_name not in _SPACES:
        raise ProfileError(f'space {space_name!r}: expected one of {list(_SPACES)}')
    try:
        pipeline = PlanningPipeline(PlanningConfig(cost_resolution=resolution,
                                                   scene_backend=scene_backend,
                                                   synergy_box_scale=synergy_box_scale),
                                    field_params=replace(TASK_FIELD,
                                                         path_tolerance=path_tolerance))
    except PlanningSetupError as err:
        raise ProfileError(f'the assembly task cannot be loaded: {err}') from err
    q_start, q_goal = pipeline.default_query()
    pf = pipeline.potential_field(q_goal)
    if scene_wrapper is not None:
        pf.scene = scene_wrapper(pf.scene)
    problem = pipeline.problem(_SPACES[space_name], q_start, q_goal)
    return TaskSetup(pipeline, problem, pf, problem.cost, pf.n_segments)


@dataclass
class PartTimes:
    """Where an iteration-budgeted run spent its time."""

    space: str
    iterations: int
    wall_s: float
    seconds: dict = field(default_factory=dict)      # exclusive time per part
    scene_points: int = 0
    tree_size: int = 0
    growing_success: float = math.nan

    @property
    def iterations_per_s(self) -> float:
        """Return the iterations per second of wall time."""
        return self.iterations / self.wall_s if self.wall_s > 0 else math.nan

    def share(self, part: str) -> float:
        """Fraction of the wall time spent in ``part``."""
        return self.seconds.get(part, 0.0) / self.wall_s if self.wall_s > 0 else math.nan

    def us_per_iteration(self, part: str) -> float:
        """µs per iteration spent in ``part``."""
        return 1e6 * self.seconds.get(part, 0.0) / max(1, self.iterations)


#: Exclusive parts of an iteration: the scene (pinocchio/coal), the field (numpy), the motion
#: cost's bookkeeping, and the planner's own logic split by step.
PARTS = ('scene', 'field', 'cost', 'sampling', 'nearest', 'steering', 'choose_parent',
         'rewire', 'other')
#: The planner's own logic (everything but scene queries, field and cost bookkeeping).
PLANNER_PARTS = PARTS[3:]
# the HD-RRT* steps that are timed, as (class, method, part)
_PLANNER_STEPS = (('_Run', '_sample', 'sampling'), ('_Run', '_nearest', 'nearest'),
                  ('_Run', '_neighbours', 'nearest'), ('_Tree', 'sq_distances', 'nearest'),
                  ('_Run', '_csteer', 'steering'), ('_Run', '_choose_parent', 'choose_parent'),
                  ('_Run', '_rewire', 'rewire'))


def profile_run(space_name: str, *, iterations: int, step_size: float, resolution: float,
                path_tolerance: float, seed: int = 0,
                scene_backend: str = SCENE_PRIMITIVES,
                synergy_box_scale: float = 1.0,
                planner_params: dict | None = None,
                compiled_motions: bool = True) -> PartTimes:
    """Run HD-RRT* for a fixed number of iterations with every part timed.

    Exclusive times: ``scene`` = the scene's query/gradient (pinocchio/coal),
    ``field`` = V and ∇V without their scene calls, ``cost`` = the motion
    cost's interpolation, integration and certification without field and
    scene; the planner's logic: ``sampling`` (uniform, goal- and
    solution-biased samples, node rejection), ``nearest`` (nearest node and
    the k-nearest neighbourhood, also inside node rejection), ``steering``
    (CSTEER, Alg. 1 of [1]), ``choose_parent`` and ``rewire`` (RRT*
    bookkeeping without their motion costs) and ``other`` (the loop, tree
    insertion, the first motion's handling, best-path updates). The new
    node's evaluation (``MotionCost.evaluate_states``) counts as cost, its
    V as field. ``compiled_motions`` False makes the motion cost take its
    Python path (``MotionCost.compiled``); with the compiled path, the time
    its call spends in the scene kernel is counted as scene and the time in
    the polyline distances and V as field (``_motion.timers``).
    """
    from ..core.planners import hdrrt_star

    timers = _Timers()
    proxy: list[_TimedScene] = []

    def wrap(scene):
        proxy.append(_TimedScene(scene, timers))
        return proxy[0]

    setup = load_setup(space_name, resolution=resolution, path_tolerance=path_tolerance,
                       scene_wrapper=wrap, scene_backend=scene_backend,
                       synergy_box_scale=synergy_box_scale)
    pf, cost, problem = setup.field, setup.cost, setup.problem
    pf.evaluate = timers.wrap('field', pf.evaluate)
    pf.evaluate_query = timers.wrap('field', pf.evaluate_query)
    pf.gradient = timers.wrap('field', pf.gradient)
    pf.gradients = timers.wrap('field', pf.gradients)
    cost.compiled = compiled_motions
    from ..core import cost as cost_module
    motion = cost_module._motion

    def compiled_parts(fn):
        """Move the compiled path's kernel time out of the cost part (see above)."""
        if motion is None:
            return fn

        def timed(*args, **kwargs):
            scene0, field0 = motion.timers()
            try:
                return fn(*args, **kwargs)
            finally:
                scene1, field1 = motion.timers()
                timers.total['scene'] += scene1 - scene0
                timers.total['field'] += field1 - field0
                timers.total['cost'] -= (scene1 - scene0) + (field1 - field0)
        return timed

    for name in ('motions', 'certify', 'states_valid', 'evaluate_states'):
        setattr(cost, name, timers.wrap('cost', compiled_parts(getattr(cost, name))))
    originals = [(getattr(hdrrt_star, c), m, getattr(getattr(hdrrt_star, c), m))
                 for c, m, _ in _PLANNER_STEPS]
    for (cls, method, fn), (_, _, part) in zip(originals, _PLANNER_STEPS):
        setattr(cls, method, timers.wrap(part, fn))
    try:
        proxy[0].points = 0
        cost.compiled_points = 0
        for part in timers.total:
            timers.total[part] = 0.0
        planner = HdrrtStar(task_params(step_size, planner_params))
        t0 = time.perf_counter()
        result = planner.solve(problem, Termination(max_iterations=iterations), seed=seed)
        wall = time.perf_counter() - t0
    finally:
        for cls, method, fn in originals:
            setattr(cls, method, fn)
    seconds = {p: timers.total.get(p, 0.0) for p in PARTS[:-1]}
    seconds['other'] = max(0.0, wall - sum(seconds.values()))
    attempted = result.extensions_attempted
    return PartTimes(space_name, result.iterations, wall, seconds,
                     proxy[0].points + cost.compiled_points,
                     result.tree_size,
                     result.extensions_valid / attempted if attempted else math.nan)


@dataclass
class IterationWork:
    """The field and motion-cost work of the iterations of one HD-RRT* run.

    ``calls[i]`` lists iteration i's ``MotionCost.motions`` calls as
    (q_from, q_to) pairs of arrays (m, n), in the order the planner made
    them; ``gradient_points[i]`` its ∇V configurations (m, n) (CSTEER).
    """

    space: str
    calls: list
    gradient_points: list
    tree_size: int
    growing_success: float


class _CountingTermination(Termination):
    """An iteration budget that records the iteration about to run."""

    def __init__(self, max_iterations: int) -> None:
        super().__init__(max_iterations=max_iterations)
        self.iteration = 0

    def should_stop(self, iterations: int, solved: bool) -> bool:
        self.iteration = iterations + 1
        return super().should_stop(iterations, solved)


def record_iteration_work(space_name: str, *, iterations: int, step_size: float,
                          resolution: float, path_tolerance: float, seed: int = 0,
                          scene_backend: str = SCENE_PRIMITIVES,
                          synergy_box_scale: float = 1.0,
                          planner_params: dict | None = None
                          ) -> tuple[IterationWork, TaskSetup]:
    """Run HD-RRT* for ``iterations`` and record each iteration's field and cost calls."""
    setup = load_setup(space_name, resolution=resolution, path_tolerance=path_tolerance,
                       scene_backend=scene_backend, synergy_box_scale=synergy_box_scale)
    pf, cost = setup.field, setup.cost
    term = _CountingTermination(iterations)
    # index 0: before the first iteration (weights, connectors), iterations + 1: after
    # the last (the returned path's cost)
    calls: list[list] = [[] for _ in range(iterations + 2)]
    grads: list[list] = [[] for _ in range(iterations + 2)]
    motions, gradient = cost.motions, pf.gradient

    def recorded_motions(q_from, q_to, **kwargs):
        calls[term.iteration].append((np.atleast_2d(np.array(q_from, dtype=float)),
                                      np.atleast_2d(np.array(q_to, dtype=float))))
        return motions(q_from, q_to, **kwargs)

    def recorded_gradient(q):
        grads[term.iteration].append(np.array(q, dtype=float).reshape(-1))
        return gradient(q)

    cost.motions, pf.gradient = recorded_motions, recorded_gradient
    try:
        planner = HdrrtStar(task_params(step_size, planner_params))
        result = planner.solve(setup.problem, term, seed=seed)
    finally:
        del cost.motions, pf.gradient
    n = pf.scene.n_joints
    points = [np.array(g).reshape(-1, n) for g in grads[1:result.iterations + 1]]
    attempted = result.extensions_attempted
    work = IterationWork(space_name, calls[1:result.iterations + 1], points, result.tree_size,
                         result.extensions_valid / attempted if attempted else math.nan)
    return work, setup


def iteration_work_ab(work: IterationWork, setup: TaskSetup, repeats: int = 5) -> dict:
    """CPU time of each iteration's field and cost work in three ways, in this process.

    * ``batched``: every motion of the iteration in one ``MotionCost.motions``
      call (one field evaluation, one scene query of all their points) and
      its ∇V configurations in one ``PotentialField.gradients`` call;
    * ``planner``: the ``motions`` calls as HD-RRT* made them (the extension
      motion, then its neighbours' motions in one call) and ∇V per point;
    * ``one_at_a_time``: one ``motions`` call per motion, ``gradient`` per
      configuration.

    Every call is made with ``certify=False`` (the certification of the
    motions that win is the same work either way). ``batched_scene_query``
    (the scene query of the iteration's motion points) and ``batched_v`` (V
    at them: scene and field) are the parts of ``batched``. Returns µs per iteration
    (medians of ``repeats`` alternating rounds, CPU time of the process: BLAS threads
    included),
    the ratios to ``batched`` and the largest relative difference of the
    costs and gradients of ``batched`` against ``one_at_a_time``.
    """
    cost, pf = setup.cost, setup.field
    n = pf.scene.n_joints
    merged = []
    for calls, g in zip(work.calls, work.gradient_points):
        q_from = np.vstack([a for a, _ in calls]) if calls else np.zeros((0, n))
        q_to = np.vstack([b for _, b in calls]) if calls else np.zeros((0, n))
        merged.append((q_from, q_to, g))

    def batched():
        out = []
        for q_from, q_to, g in merged:
            c = cost.motions(q_from, q_to, certify=False).cost if len(q_from) else None
            out.append((c, pf.gradients(g) if len(g) else None))
        return out

    # the batched mode's parts: the points' scene query alone, and V of the points
    # (scene + field); the rest of ``batched`` is the cost's interpolation and sums
    points = []
    for q_from, q_to, _ in merged:
        if len(q_from):
            length = np.linalg.norm(q_to - q_from, axis=1)
            points.append(subdivide(q_from, q_to, piece_counts(length, cost.resolution))[0])

    def scene_only():
        for x in points:
            pf.scene.query(x)

    def field_only():
        for x in points:
            pf.evaluate(x)

    def planner():
        for calls, g in zip(work.calls, work.gradient_points):
            for q_from, q_to in calls:
                cost.motions(q_from, q_to, certify=False)
            for q in g:
                pf.gradient(q)

    def one_at_a_time():
        out = []
        for q_from, q_to, g in merged:
            c = np.array([cost.motions(q_from[i:i + 1], q_to[i:i + 1], certify=False).cost[0]
                          for i in range(len(q_from))]) if len(q_from) else None
            out.append((c, np.array([pf.gradient(q) for q in g]) if len(g) else None))
        return out

    rel_cost = rel_grad = 0.0
    for (cb, gb), (co, go) in zip(batched(), one_at_a_time()):
        if cb is not None:
            rel_cost = max(rel_cost, float(np.max(np.abs(cb - co) / np.abs(co))))
        if gb is not None:
            rel_grad = max(rel_grad, float(np.max(
                np.linalg.norm(gb - go, axis=1) / np.maximum(np.linalg.norm(go, axis=1),
                                                             1e-300))))
    modes = {'batched': batched, 'planner': planner, 'one_at_a_time': one_at_a_time,
             'batched_scene_query': scene_only, 'batched_v': field_only}
    times: dict[str, list[float]] = {k: [] for k in modes}
    for _ in range(repeats):
        for name, fn in modes.items():
            t0 = time.process_time()
            fn()
            times[name].append(time.process_time() - t0)
    iters = max(1, len(merged))
    us = {k: 1e6 * float(np.median(v)) / iters for k, v in times.items()}
    motions = sum(len(q) for q, _, _ in merged)
    return {'iterations': len(merged), 'tree_size': work.tree_size,
            'points_per_iteration': sum(len(x) for x in points) / iters,
            'growing_success': work.growing_success, 'motions_per_iteration': motions / iters,
            'gradient_points_per_iteration': sum(len(g) for *_, g in merged) / iters,
            'motions_calls_per_iteration': sum(len(c) for c in work.calls) / iters,
            'us_per_iteration': us,
            'ratio_one_at_a_time': us['one_at_a_time'] / us['batched'],
            'ratio_planner': us['planner'] / us['batched'],
            'max_rel_cost_difference': rel_cost, 'max_rel_gradient_difference': rel_grad}


def polyline_ab(work: IterationWork, setup: TaskSetup, repeats: int = 5) -> dict:
    """CPU time of the field's polyline distances, compiled kernel against numpy, in this process.

    The field of ``setup`` (its :class:`~hdrrt_ros.core.field.Polylines`
    with the kernel) and a copy of it with numpy answer the recorded
    iterations' calls as the planner made them:

    * ``v_paths``: d(q, P_i) of every ``motions`` call's interpolated points
      (``Polylines.distances_by_path``, the distances of V_paths, Eq. 4);
    * ``closest``: d and the closest points of each ∇V configuration, one at
      a time (CSTEER's ``gradient``);
    * ``v``: V of Eq. (2) at every call's points (``evaluate``: scene query,
      goal, path and repulsive terms);
    * ``iteration``: each iteration's ``motions`` calls (``certify=False``)
      and ∇V configurations, the field and cost work of the planner.

    Returns µs per call (``iteration``: per iteration; medians of ``repeats``
    alternating rounds, CPU time of the process), the ratios numpy/kernel, the
    batch sizes, and the
    agreement: the largest relative difference of d, V, ∇V and the costs
    and the share of d equal bit for bit.
    """
    pf, cost = setup.field, setup.cost
    if pf.polyline_backend != 'kernel':
        raise ProfileError('the field has no compiled polyline kernel (make build)')
    pf_np = PotentialField(pf.demonstrations, pf.q_goal, pf.scene, pf.params,
                           polyline_kernel=False)
    cost_np = copy.copy(cost)
    cost_np.field = pf_np
    backends = {'kernel': (pf, cost), 'numpy': (pf_np, cost_np)}
    batches = []
    for calls in work.calls:
        for q_from, q_to in calls:
            length = np.linalg.norm(q_to - q_from, axis=1)
            batches.append(subdivide(q_from, q_to, piece_counts(length, cost.resolution))[0])
    singles = [q for g in work.gradient_points for q in g]

    def v_paths(f, _):
        return [f.polylines.distances_by_path(x) for x in batches]

    def closest(f, _):
        return [f.polylines.distances(q[None], return_closest=True) for q in singles]

    def v(f, _):
        return [f.evaluate(x).value for x in batches]

    def iteration(f, c):
        out = []
        for calls, g in zip(work.calls, work.gradient_points):
            out.extend(c.motions(q_from, q_to, certify=False).cost for q_from, q_to in calls)
            out.extend(f.gradient(q) for q in g)
        return out

    modes = {'v_paths': (v_paths, len(batches)), 'closest': (closest, len(singles)),
             'v': (v, len(batches)), 'iteration': (iteration, len(work.calls))}
    times = {(mode, b): [] for mode in modes for b in backends}
    for _ in range(repeats):
        for mode, (fn, _) in modes.items():
            for b, (f, c) in backends.items():
                t0 = time.process_time()
                fn(f, c)
                times[mode, b].append(time.process_time() - t0)
    us = {mode: {b: 1e6 * float(np.median(times[mode, b])) / max(1, count)
                 for b in backends} for mode, (_, count) in modes.items()}

    def rel(a, b):
        return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300), initial=0.0))

    agreement = {}
    for mode, (fn, _) in modes.items():
        got = [fn(*backends[b]) for b in backends]
        pairs = list(zip(*got))
        if mode == 'closest':
            agreement['closest'] = max((float(np.max(np.abs(a[1] - b[1]), initial=0.0))
                                        for a, b in pairs), default=0.0)
            continue
        agreement[mode] = max((rel(np.asarray(a), np.asarray(b)) for a, b in pairs),
                              default=0.0)
        if mode == 'v_paths':
            equal = sum(int(np.sum(a == b)) for a, b in pairs)
            agreement['v_paths_bit_equal'] = equal / max(1, sum(a.size for a, _ in pairs))
    sizes = [len(x) for x in batches]
    return {'iterations': len(work.calls), 'calls': len(batches),
            'gradient_points': len(singles), 'segments': setup.n_segments,
            'points_per_call_mean': float(np.mean(sizes)) if sizes else 0.0,
            'points_per_call_median': float(np.median(sizes)) if sizes else 0.0,
            'us_per_call': us,
            'ratio': {mode: us[mode]['numpy'] / us[mode]['kernel'] for mode in us},
            'agreement': agreement}


def ompl_iterations_per_s(space_name: str, *, seconds: float, step_size: float,
                          resolution: float, path_tolerance: float,
                          scene_backend: str = SCENE_PRIMITIVES,
                          synergy_box_scale: float = 1.0) -> float:
    """Iterations/s of OMPL RRT* (same validity checker, range ε) over a timed run."""
    from ..core.planners.ompl_baselines import OmplPlanner

    problem = load_setup(space_name, resolution=resolution, path_tolerance=path_tolerance,
                         scene_backend=scene_backend,
                         synergy_box_scale=synergy_box_scale).problem
    result = OmplPlanner('RRTstar', range_=step_size).solve(
        problem, Termination(time_limit_s=seconds), seed=1)
    return result.iterations / result.planning_time_s if result.planning_time_s else math.nan


def first_solutions(space_name: str, *, seeds: Sequence[int], time_limit_s: float,
                    step_size: float, resolution: float, path_tolerance: float,
                    progress: Callable[[str], None] | None = None,
                    scene_backend: str = SCENE_PRIMITIVES,
                    synergy_box_scale: float = 1.0,
                    planner_params: dict | None = None,
                    planner_id: str = 'HDRRTstar') -> list[dict]:
    """Seeded first-solution runs; one record per seed (status, times, iterations).

    ``planner_id`` is HD-RRT* (``HDRRTstar``) or an OMPL baseline
    (``RRTConnect``, …, range ε; seed + 1, as OMPL's seeds start at 1), on the
    same problem and scene backend. Every path is re-checked densely
    (``DENSE_STEP``) in the exact scene (pinocchio + coal): ``dense_valid``.
    """
    setup = load_setup(space_name, resolution=resolution, path_tolerance=path_tolerance,
                       scene_backend=scene_backend, synergy_box_scale=synergy_box_scale)
    problem, exact = setup.problem, setup.pipeline.scene
    if planner_id == 'HDRRTstar':
        planner = HdrrtStar(task_params(step_size, planner_params))
    else:
        from ..core.planners.ompl_baselines import OmplPlanner
        planner = OmplPlanner(planner_id, range_=step_size)
    out = []
    for seed in seeds:
        # OMPL seeds start at 1
        seed = int(seed) + (planner_id != 'HDRRTstar')
        r = planner.solve(problem, Termination(time_limit_s=time_limit_s,
                                               stop_at_first_solution=True), seed=seed)
        rec = {'space': space_name, 'seed': int(seed), 'solved': r.status.solved,
               'time_to_first_solution_s': (float(r.time_to_first_solution_s)
                                            if r.status.solved else math.nan),
               'iterations': int(r.iterations), 'tree_size': int(r.tree_size),
               'growing_success': (r.extensions_valid / r.extensions_attempted
                                   if r.extensions_attempted else math.nan),
               'cost': float(r.cost) if r.status.solved else math.nan,
               'dense_valid': bool(r.status.solved and dense_path_valid(
                   r.path, lambda q: exact.query(q).valid, DENSE_STEP))}
        out.append(rec)
        if progress is not None:
            progress(f'  {space_name} seed {seed}: {r.status.name}, '
                     f'first {rec["time_to_first_solution_s"]:.2f} s, {r.iterations} it')
    return out


def _summary(records: list[dict]) -> dict:
    every = np.array([r['time_to_first_solution_s'] if r['solved'] else math.inf
                      for r in records])
    t = np.array([r['time_to_first_solution_s'] for r in records if r['solved']])
    it = np.array([r['iterations'] for r in records if r['solved']])
    grow = np.array([r['growing_success'] for r in records])
    return {'runs': len(records), 'success': float(len(t) / max(1, len(records))),
            'median_s': float(np.median(t)) if t.size else math.nan,
            'q25_s': float(np.percentile(t, 25)) if t.size else math.nan,
            'q75_s': float(np.percentile(t, 75)) if t.size else math.nan,
            'max_s': float(t.max()) if t.size else math.nan,
            'median_iterations': float(np.median(it)) if it.size else math.nan,
            'growing_success': (float(np.nanmean(grow)) if np.isfinite(grow).any()
                                else math.nan),
            # over every run (unsolved ones as ∞): the bars' figures
            'median_all_s': float(np.median(every)) if every.size else math.nan,
            'within_1s': float(np.mean(every <= 1.0)) if every.size else math.nan,
            'dense_valid': int(sum(r.get('dense_valid', False) for r in records if r['solved']))}


_LABELS = (('scene', 'scene queries (pinocchio/coal)'),
           ('field', 'potential field V, ∇V'),
           ('cost', 'motion cost & certification bookkeeping'),
           ('sampling', 'planner: sampling, node rejection'),
           ('nearest', 'planner: nearest node, k-nearest neighbours'),
           ('steering', 'planner: steering (CSTEER)'),
           ('choose_parent', 'planner: choose parent'),
           ('rewire', 'planner: rewiring'),
           ('other', 'planner: loop, tree insertion, best path'))


def format_parts(p: PartTimes) -> str:
    """Return a text block with iterations/s and the per-part shares of one run."""
    lines = [f'{p.space}: {p.iterations} iterations in {p.wall_s:.2f} s = '
             f'{p.iterations_per_s:.0f} it/s; tree {p.tree_size} nodes, tree-growing success '
             f'{100 * p.growing_success:.0f} %',
             f'  scene configurations/iteration {p.scene_points / max(1, p.iterations):.0f}, '
             f'{1e6 * p.seconds["scene"] / max(1, p.scene_points):.1f} µs each']
    for part, label in _LABELS:
        lines.append(f'  {label:52s} {100 * p.share(part):5.1f} %  '
                     f'{p.us_per_iteration(part):9.0f} µs/it')
    logic = sum(p.us_per_iteration(part) for part in PLANNER_PARTS)
    lines.append(f'  planner logic {logic:.0f} µs/it against scene queries '
                 f'{p.us_per_iteration("scene"):.0f} µs/it (ratio '
                 f'{logic / max(1e-12, p.us_per_iteration("scene")):.2f})')
    return '\n'.join(lines)


#: Mean first-solution times of HD-RRT* that [1] reports (Table II) [s].
PAPER_FIRST_SOLUTION_S = {'C': 1.35, 'B_k': 0.33}


def _parse_params(items: Sequence[str]) -> dict[str, Any]:
    """Return ``--param KEY=VALUE`` items as a mapping (YAML-like scalars)."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition('=')
        if not sep or not key:
            raise ValueError(f'--param {item!r}: expected KEY=VALUE')
        low = text.strip().lower()
        if low in ('true', 'false'):
            value: Any = low == 'true'
        else:
            try:
                value = int(text)
            except ValueError:
                try:
                    value = float(text)
                except ValueError:
                    value = text
        out[key.strip()] = value
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Command-line entry point; returns the exit status."""
    ap = argparse.ArgumentParser(prog='hdrrt_profile', description=__doc__.split('\n')[0])
    ap.add_argument('--space', choices=('C', 'B_k', 'both'), default='both')
    ap.add_argument('--step-size', type=float, default=None,
                    help='ε [rad]; default: the task\'s (TASK_HDRRT_STAR)')
    ap.add_argument('--resolution', type=float, default=0.1, help='δ of the cost [rad]')
    ap.add_argument('--path-tolerance', type=float, default=0.005,
                    help='demonstration simplification tolerance [rad]')
    ap.add_argument('--profile-iterations', type=int, default=300)
    ap.add_argument('--seeds', type=int, default=10, help='first-solution runs per space')
    ap.add_argument('--time-limit', type=float, default=None,
                    help='budget of each first-solution run [s]; default 10 (C), 3 (B_k)')
    ap.add_argument('--ompl-seconds', type=float, default=0.0,
                    help='also time OMPL RRT* for this long (same validity checker)')
    ap.add_argument('--scene-backend', choices=SCENE_BACKENDS, default=SCENE_PRIMITIVES,
                    help='planning.scene_backend of every run (default primitives)')
    ap.add_argument('--first-planner', default='HDRRTstar',
                    help='planner of the first-solution runs: HDRRTstar or an OMPL id '
                         '(RRTConnect, ...), same problem and backend')
    ap.add_argument('--batch-ab-iterations', type=int, default=0,
                    help='record this many iterations and time their field and cost work '
                         'batched, as the planner calls it and one at a time (0: no)')
    ap.add_argument('--polyline-ab-iterations', type=int, default=0,
                    help='record this many iterations and time the field\'s polyline '
                         'distances with the compiled kernel and with numpy (0: no)')
    ap.add_argument('--compare-planner', default='',
                    help='also run this OMPL planner (e.g. RRTConnect) on the same seeds, '
                         'problem and backend, and print the ratio of the medians')
    ap.add_argument('--param', action='append', default=[], metavar='KEY=VALUE',
                    help='an HD-RRT* parameter for every run (hdrrt_star.* of '
                         'config/planner.yaml, e.g. bidirectional=true); repeatable')
    ap.add_argument('--synergy-box-scale', type=float, default=1.0,
                    help='planning.synergy_box_scale: B_k\'s box half-widths times this')
    ap.add_argument('--python-motions', action='store_true',
                    help='the motion cost\'s Python path instead of the compiled one (for '
                    'A/B runs; MotionCost.compiled)')
    ap.add_argument('--json', default=None, help='write every figure to this JSON file')
    args = ap.parse_args(argv)
    try:
        overrides = _parse_params(args.param)
        task_params(TASK_HDRRT_STAR.step_size, overrides)
    except (HdrrtError, ValueError) as err:
        print(f'hdrrt_profile: {err}', file=sys.stderr)
        return 2
    spaces = ('C', 'B_k') if args.space == 'both' else (args.space,)
    report: dict[str, Any] = {'resolution': args.resolution,
                              'path_tolerance': args.path_tolerance,
                              'scene_backend': args.scene_backend,
                              'first_planner': args.first_planner,
                              'planner_params': overrides,
                              'synergy_box_scale': args.synergy_box_scale, 'spaces': {}}
    try:
        for space in spaces:
            eps = (args.step_size if args.step_size is not None
                   else TASK_HDRRT_STAR.step_size)
            if space == 'B_k' and float(overrides.get('synergy_step_size', 0.0)) > 0.0:
                eps = float(overrides['synergy_step_size'])   # also the OMPL range
            budget = args.time_limit if args.time_limit is not None else (
                10.0 if space == 'C' else 3.0)
            common = dict(step_size=eps, resolution=args.resolution,
                          path_tolerance=args.path_tolerance,
                          scene_backend=args.scene_backend,
                          synergy_box_scale=args.synergy_box_scale)
            entry: dict[str, Any] = {'step_size': eps, 'time_limit_s': budget}
            if args.profile_iterations > 0:
                parts = profile_run(space, iterations=args.profile_iterations,
                                    planner_params=overrides,
                                    compiled_motions=not args.python_motions, **common)
                print(format_parts(parts), flush=True)
                entry['profile'] = {'iterations': parts.iterations, 'wall_s': parts.wall_s,
                                    'us_per_iteration': {k: parts.us_per_iteration(k)
                                                         for k in PARTS},
                                    'iterations_per_s': parts.iterations_per_s,
                                    'seconds': parts.seconds,
                                    'scene_points': parts.scene_points,
                                    'growing_success': parts.growing_success}
                if args.ompl_seconds > 0:
                    ompl = ompl_iterations_per_s(space, seconds=args.ompl_seconds, **common)
                    entry['ompl_rrtstar_iterations_per_s'] = ompl
                    print(f'  OMPL RRT* (same validity checker): {ompl:.0f} it/s; '
                          f'HD-RRT*/OMPL = {parts.iterations_per_s / ompl:.2f}', flush=True)
            if args.batch_ab_iterations > 0:
                work, setup = record_iteration_work(space, iterations=args.batch_ab_iterations,
                                                    planner_params=overrides, **common)
                ab = iteration_work_ab(work, setup)
                entry['batch_ab'] = ab
                us = ab['us_per_iteration']
                print(f'{space}: field and cost work of {ab["iterations"]} iterations (tree '
                      f'{ab["tree_size"]} nodes, tree-growing success '
                      f'{100 * ab["growing_success"]:.0f} %; '
                      f'{ab["motions_per_iteration"]:.1f} motions in '
                      f'{ab["motions_calls_per_iteration"]:.2f} calls and '
                      f'{ab["gradient_points_per_iteration"]:.2f} ∇V points per iteration, '
                      f'{ab["points_per_iteration"]:.0f} motion points), of which the scene '
                      f'query {us["batched_scene_query"]:.0f} and V (scene and numpy) '
                      f'{us["batched_v"]:.0f}; '
                      f'CPU µs/iteration: batched {us["batched"]:.0f}, as the planner calls '
                      f'{us["planner"]:.0f} ({ab["ratio_planner"]:.2f}×), one at a time '
                      f'{us["one_at_a_time"]:.0f} ({ab["ratio_one_at_a_time"]:.2f}×); '
                      f'batched against one at a time: cost {ab["max_rel_cost_difference"]:.1e}, '
                      f'∇V {ab["max_rel_gradient_difference"]:.1e} (max relative)', flush=True)
            if args.polyline_ab_iterations > 0:
                work, setup = record_iteration_work(
                    space, iterations=args.polyline_ab_iterations, planner_params=overrides,
                    **common)
                ab = polyline_ab(work, setup)
                entry['polyline_ab'] = ab
                us, agree = ab['us_per_call'], ab['agreement']
                print(f'{space}: polyline distances of {ab["iterations"]} iterations '
                      f'({ab["calls"]} motions calls of {ab["points_per_call_mean"]:.1f} '
                      f'points on average, median {ab["points_per_call_median"]:.0f}; '
                      f'{ab["gradient_points"]} ∇V points; {ab["segments"]} segments), '
                      'CPU µs per call (iteration: per iteration), kernel / numpy (ratio):',
                      flush=True)
                for mode in us:
                    what = ('max absolute difference of the closest points' if mode == 'closest'
                            else 'max relative difference')
                    print(f'  {mode}: {us[mode]["kernel"]:.1f} / {us[mode]["numpy"]:.1f} '
                          f'({ab["ratio"][mode]:.2f}×), {what} {agree[mode]:.1e}', flush=True)
                print(f'  d bit for bit: {100 * agree["v_paths_bit_equal"]:.2f} %', flush=True)
            if args.seeds > 0:
                print(f'{space}: first solutions of {args.first_planner}, {args.seeds} seeds, '
                      f'ε = {eps}, budget {budget} s, scene {args.scene_backend}', flush=True)
                planners = [args.first_planner] + ([args.compare_planner]
                                                   if args.compare_planner else [])
                medians = []
                for pid in planners:
                    if pid != planners[0]:
                        print(f'{space}: first solutions of {pid}, same seeds', flush=True)
                    recs = first_solutions(space, seeds=range(args.seeds),
                                           time_limit_s=budget, progress=print,
                                           planner_id=pid, planner_params=overrides,
                                           **common)
                    s = _summary(recs)
                    medians.append(s['median_all_s'])
                    key = '' if pid == planners[0] else f'_{pid}'
                    entry['runs' + key], entry['summary' + key] = recs, s
                    print(f'  {pid}: success {100 * s["success"]:.0f} %, median '
                          f'{s["median_all_s"]:.3f} s over all runs (solved: quartiles '
                          f'{s["q25_s"]:.3f}–{s["q75_s"]:.3f}, max {s["max_s"]:.2f}), '
                          f'{100 * s["within_1s"]:.0f} % within 1 s, median '
                          f'{s["median_iterations"]:.0f} iterations, tree-growing success '
                          f'{100 * s["growing_success"]:.0f} %, dense re-check (exact scene, '
                          f'{DENSE_STEP} rad) {s["dense_valid"]}/{round(s["success"] * s["runs"])}'
                          + (f'; HD-RRT* in [1]: {PAPER_FIRST_SOLUTION_S[space]} s'
                             if pid == 'HDRRTstar' else ''), flush=True)
                if len(medians) == 2:
                    entry['median_ratio'] = medians[0] / medians[1]
                    print(f'  median {planners[0]} / {planners[1]} = '
                          f'{medians[0] / medians[1]:.2f}', flush=True)
            report['spaces'][space] = entry
    except HdrrtError as err:
        print(f'hdrrt_profile: {err}', file=sys.stderr)
        return 2
    if args.json:
        with open(args.json, 'w', encoding='utf-8') as fh:
            json.dump(report, fh, indent=1, default=float)
    return 0


if __name__ == '__main__':
    sys.exit(main())

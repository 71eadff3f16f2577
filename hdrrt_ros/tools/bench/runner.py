"""One benchmark run: plan a case through the planning pipeline and score its path.

Every path is scored with one objective (:func:`scoring_cost`), Q_P and an
independent dense re-check; :func:`run_case` runs in a fresh process (the
pool or Ray worker).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import replace
import math
import platform
from typing import Any

import numpy as np

from ...core.cost import MotionCost
from ...core.likeness import DEFAULT_STEP, evaluate_likeness
from ...core.human_timing import timing_metrics
from ...core.likeness_model import LocalLikenessModel, local_likeness
from ...core.metrics import joint_movement, path_length, unit_cost
from ...pipeline.artificial import artificial_path
from ...pipeline.config import PlanningConfig, SPACE_FULL, SPACE_SYNERGY
from ...pipeline.planning import PlanningPipeline
from ...pipeline.requests import PlanRequest
from ..runs import dense_path_valid, record_from_result, RunRecord
from .cases import BenchError, CASES, DENSE_STEP, pooled_config, resolve_file, sha256

__all__ = ['run_artificial', 'run_case', 'scoring_cost']


def scoring_cost(pipeline: PlanningPipeline, q_start: np.ndarray,
                 q_goal: np.ndarray) -> MotionCost:
    """Return the one objective every path is scored with: Eq. (1) of [1], task weights.

    The same objective the pipeline plans HD-RRT* with (field of the task
    demonstrations toward ``q_goal``, ω_Γ = 1 / c_Γ(q_start, q_goal),
    resolution ``cost_resolution``).
    """
    return MotionCost.with_straight_motion_weights(
        pipeline.potential_field(q_goal), pipeline.configuration_space, q_start, q_goal,
        resolution=pipeline.config.cost_resolution)


# -- one run (the pool / Ray worker) ------------------------------------------------------
def _base_config(job: dict[str, Any], simplify: bool) -> PlanningConfig:
    return PlanningConfig(scene_file=job['scene_file'], cells_file=job['cells_file'],
                          ompl_simplify=simplify,
                          max_time_limit_s=max(300.0, float(job['time_limit_s'])))


def _likeness(path: np.ndarray, cells) -> tuple[float, float]:
    if cells is None or path_length(path) <= 0:
        return math.nan, math.nan
    report = evaluate_likeness(path, cells, step=DEFAULT_STEP)
    return float(report.q_p), float(report.outside_fraction)


def _score(record: RunRecord, path: np.ndarray | None, cost: MotionCost, cells,
           model=None) -> RunRecord:
    """Re-evaluate c_P with the common objective and add Q_P, Q_L and the dense re-check."""
    if path is None:
        return record
    scored = cost.path(path)
    q_p, outside = _likeness(path, cells)
    q_l = (local_likeness(path, model, step=DEFAULT_STEP)
           if model is not None and path_length(path) > 0 else math.nan)
    dense = bool(scored.valid) and dense_path_valid(path, cost.states_valid, DENSE_STEP)
    length = path_length(path)
    return replace(record, planner_cost=record.cost, cost=float(scored.cost),
                   unit_cost=unit_cost(float(scored.cost), length),
                   c_p=float(scored.components[0]), c_i=float(scored.components[1]),
                   c_d=float(scored.components[2]), human_likeness=q_p, outside_box=outside,
                   local_likeness=q_l, dense_valid=dense)


def _timing(record: RunRecord, traj, model) -> RunRecord:
    """Add the trajectory's timing metrics (NaN without a trajectory of ≥ 3 points)."""
    if traj is None or len(traj.times) < 3:
        return record
    m = timing_metrics(traj.times, traj.positions, traj.velocities, model)
    return replace(record, timing=traj.timing, trajectory_duration=float(traj.duration),
                   time_stretch=float(traj.time_stretch),
                   speed_profile_correlation=float(m.profile_correlation),
                   peak_to_mean_speed=float(m.peak_to_mean_speed),
                   dimensionless_jerk=float(m.dimensionless_jerk),
                   duration_per_length=float(m.duration_per_length))


def run_artificial(job: dict[str, Any], pipeline: PlanningPipeline,
                   scoring=None) -> RunRecord:
    """Run case f): search the artificial path and score it like a planned one.

    ``scoring`` is the Q_L model (default: the pipeline's).
    """
    q_start, q_goal = pipeline.default_query()
    cost = scoring_cost(pipeline, q_start, q_goal)
    found = artificial_path(pipeline, cost, q_start, q_goal)
    base = dict(case=job['case'], run=job['run'], seed=None, time_to_first_solution_s=math.nan,
                planning_time_s=math.nan, iterations=found.candidates, tree_size=0,
                tree_growing_success=math.nan, space='C', dimension=len(q_start))
    if found.path is None:
        return RunRecord(status='NOT_FOUND', solved=False, path_length=math.nan,
                         joint_movement=math.nan, cost=math.nan, unit_cost=math.nan,
                         c_p=math.nan, c_i=math.nan, c_d=math.nan, waypoints=0,
                         dense_valid=False, message=f'no q_m among {found.candidates} '
                         f'candidates ({found.seconds:.1f} s)', error_code='PLANNING_FAILED',
                         **base)
    path = found.path
    record = RunRecord(
        status='CONSTRUCTED', solved=True, path_length=path_length(path),
        joint_movement=joint_movement(path), cost=math.nan, unit_cost=math.nan, c_p=math.nan,
        c_i=math.nan, c_d=math.nan, waypoints=3, dense_valid=False,
        message=(f'q_m = {np.round(found.q_m, 4).tolist()} (candidate {found.candidates}, '
                 f'radius {found.scale:g} rad, outside B(0S_G), both motions certified '
                 f'collision-free; search {found.seconds:.1f} s)'),
        error_code='SUCCESS', **base)
    return _score(record, path, cost, pipeline.cells,
                  pipeline.likeness_model if scoring is None else scoring)


def _check_files(job: dict[str, Any]) -> None:
    """Refuse a worker whose scene or cells file differs from the driver's (a cluster node)."""
    for key in ('scene', 'cells', 'likeness_model'):
        expected = job.get(f'{key}_sha256')
        if expected is None:
            continue
        path = resolve_file(job[f'{key}_file'], f'{key}_file')
        found = sha256(path)
        if found != expected:
            raise BenchError(f'{platform.node()}: {path} has sha256 {found[:16]}…, the '
                             f'benchmark was started with {expected[:16]}…: install the '
                             'same hdrrt_ros on every node')


def run_case(job: dict[str, Any]) -> RunRecord | tuple[RunRecord, RunRecord]:
    """Run one benchmark job (a fresh process: the pool or Ray worker).

    Parameters
    ----------
    job : dict
        ``case`` (a :data:`CASES` key), ``run``, ``seed``, ``time_limit_s``,
        ``max_iterations`` (or None), ``scene_file``, ``cells_file`` (absolute or
        relative to the package share, resolved where the job runs) and
        optionally their ``scene_sha256``/``cells_sha256``, checked there.

    Returns
    -------
    RunRecord, or a pair of them
        The metrics of the module docstring; ``cost`` is the common c_P,
        ``planner_cost`` what the planner reported. A job with ``also``
        (:func:`~.cases.make_jobs`) returns the ``+simplify`` record and the
        record of the same run's path before simplification.
    """
    spec = CASES[job['case']]
    _check_files(job)
    pipeline = PlanningPipeline(_base_config(job, spec.simplify))
    scoring = _scoring_model(job, pipeline)
    if spec.likeness_weight > 0:
        pipeline.set_planner_params(replace(pipeline.hdrrt_star,
                                            likeness_weight=spec.likeness_weight))
    if spec.key == 'f':
        return run_artificial(job, pipeline, scoring)
    q_start, q_goal = pipeline.default_query()
    cost = scoring_cost(pipeline, q_start, q_goal)
    planner_pipeline = pipeline
    space = spec.space
    if space == 'pooled':
        planner_pipeline = PlanningPipeline(pooled_config(pipeline.config))
        space = SPACE_SYNERGY
    dim = (len(q_start) if space == SPACE_FULL else planner_pipeline.subspace.dim)
    # the clock starts inside plan(): loading the pipeline is not planning
    outcome = planner_pipeline.plan(PlanRequest(
        q_goal=q_goal, q_start=q_start, planner_id=spec.planner_id, planning_space=space,
        time_limit_s=float(job['time_limit_s']), max_iterations=job['max_iterations'],
        stop_at_first_solution=spec.first_solution, seed=int(job['seed']),
        timing=spec.timing))
    result = outcome.result
    if result is None:
        raise BenchError(f'case {spec.key} run {job["run"]}: the pipeline refused the request: '
                         f'{outcome.code.name}: {outcome.message}')
    record = record_from_result(spec.key, int(job['run']), result)
    record = replace(
        record, space='C' if space == SPACE_FULL else f'B_{dim}', dimension=int(dim),
        error_code=outcome.code.name, message=outcome.message,
        progress=tuple((float(p.time_s), int(p.iterations), float(p.best_cost))
                       for p in result.progress))
    timed = _timing(record, outcome.trajectory, pipeline.timing_model)
    scored = _score(timed, result.path if result.solved else None, cost, pipeline.cells,
                    scoring)
    if not job.get('also'):
        return scored
    return scored, _unsimplified(job, record, result, cost, pipeline, scoring)


def _unsimplified(job: dict[str, Any], record: RunRecord, result, cost: MotionCost,
                  pipeline: PlanningPipeline, scoring) -> RunRecord:
    """Return the record of a paired run's raw row: the planner's path before simplifying.

    Same seed, tree, iterations and first solution as the ``+simplify``
    record; its planning time ends before the simplification. It has no
    trajectory (the run timed the simplified path only), so its timing
    metrics are NaN.
    """
    raw = result.unsimplified_path if result.solved else None
    base = replace(record, case=job['also'],
                   planning_time_s=float(result.planning_time_s - result.simplify_time_s),
                   message=(f'{record.message}; this row: the path before the '
                            f'simplification ({job["case"]}, same run)'))
    if raw is None:
        return base
    c = cost.path(raw)
    base = replace(base, path_length=path_length(raw), joint_movement=joint_movement(raw),
                   waypoints=int(raw.shape[0]), cost=float(c.cost),
                   unit_cost=unit_cost(float(c.cost), path_length(raw)))
    return _score(base, raw, cost, pipeline.cells, scoring)


def _scoring_model(job: dict[str, Any], pipeline: PlanningPipeline):
    """Return the Q_L model the job is scored with: ``likeness_model_file``, or the pipeline's."""
    name = job.get('likeness_model_file')
    if not name:
        return pipeline.likeness_model
    return LocalLikenessModel.load(resolve_file(name, 'likeness_model_file'))

"""Tables II and III of [1] on the assembly task: HD-RRT* against OMPL, with Q_P.

Usage (also ``ros2 run hdrrt_ros hdrrt-bench …``)::

    hdrrt-bench                                  # every case, 100 runs, 100 s / 10 s
    hdrrt-bench --cases a,b,f --runs 10          # a subset
    hdrrt-bench --runs 2 --iterations 200        # iteration budgets: reproducible
    hdrrt-bench --resume                         # continue an interrupted run
    hdrrt-bench --ray local                      # the same runs as Ray tasks
    hdrrt-bench --merge out/a out/rest --out out/all   # one table of separate runs

Cases (Sec. V of [1], Tables II and III; ``--cases`` takes the keys):

=====================  =====================================================
``a``                  HD-RRT* in C (12-D), budget ``--budget-c``
``b``                  HD-RRT* in B_k (k at 95 % of the demonstrations'
                       variance), budget ``--budget-bk``
``c``                  ref. [34] of [1]: OMPL RRTConnect, first solution, no
                       cost, in the 4-D zero-order subspace of the shipped
                       task trials of *all* tasks pooled (``bags/mapped``,
                       roles ``task_*`` and ``extra_*``), budget
                       ``--budget-bk``
``d``, ``e``           OMPL RRT in C / in B_k (it stops at its first solution)
``f``                  the artificial path: two straight segments q_start →
                       q_m → q_goal through a q_m outside B(⁰S_G) of the free
                       movements (:func:`artificial_path`); deterministic, so
                       one run
``RRTConnect`` …       what a MoveIt user would pick: OMPL RRTConnect,
                       RRTstar, InformedRRTstar, BITstar in C (path-length
                       objective), budget ``--budget-c``; ``<id>+simplify``
                       with OMPL's path simplification (``simplifyMax``)
=====================  =====================================================

Every run plans through :class:`~hdrrt_ros.pipeline.planning.PlanningPipeline`
(the planner node's pipeline) in a fresh process (OMPL seeds only before its
first random number), two at a time by default, or as Ray tasks
(``--ray``). Run ``i`` of a case uses the seed ``--seed0 + i``. Each finished
run is appended to ``runs.jsonl`` at once; ``--resume`` skips the runs
already there.

Metrics per run (:mod:`hdrrt_ros.core.metrics`): used time, time to first
solution, L = Σ‖Δq‖₂ and Σ|Δq|, c_P of Eq. (1) of [1] with the task's
weights ω_Γ = 1 / c_Γ(q_start, q_goal) *re-evaluated for every path with one
objective* (the field of the five task demonstrations, resolution δ), unit
cost, tree-growing success (n/a for OMPL: no extend step), Q_P of Eq. (13)
(``config/cells/free_movements.npz``, δ_Q = 0.01 rad), success, and an
independent dense re-check of the path (0.01 rad).

Outputs in ``--out`` (default ``results/bench``): ``runs.jsonl`` (every
field, with the anytime profile), ``runs.csv``, ``summary.csv`` (mean, std,
median per case and metric), ``tables.md`` (Tables II/III style, header with
the scene and cells files' SHA-256), ``box_qp.png``,
``box_time_first_solution.png`` and ``cost_over_time.png`` (HD-RRT* in C
and B_k, from the PlanResult progress samples). ``tables.md`` also has the
anytime summary (:func:`anytime_summary`): best cost at the first solution,
at 10 s and at the end of the budget.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
from dataclasses import dataclass, replace
import fcntl
import hashlib
import json
import math
import os
from pathlib import Path
import platform
import sys
import time
from typing import Any, Iterator, Sequence

import numpy as np

from ..core.cost import MotionCost
from ..core.errors import HdrrtError
from ..core.likeness import evaluate_likeness
from ..core.metrics import joint_movement, path_length, unit_cost
from ..pipeline.planning import (PLANNER_HDRRT_STAR, SPACE_FULL, SPACE_SYNERGY, PlanningConfig,
                                 PlanningPipeline, PlanRequest)
from ..io.resources import find_share_file
from .runs import (RunRecord, append_jsonl, dense_path_valid, markdown_table, read_jsonl,
                   record_from_result, run_jobs, summarise, write_csv, write_jsonl)

__all__ = ['CaseSpec', 'CASES', 'BenchError', 'ArtificialPath', 'artificial_path',
           'pooled_config', 'scoring_cost', 'make_jobs', 'run_case', 'write_outputs',
           'AnytimeSummary', 'anytime_summary', 'merge_runs', 'main']

#: δ_Q of Eq. (13) [rad] and the step of the dense collision re-check [rad].
LIKENESS_STEP = 0.01
DENSE_STEP = 0.01
#: Dimension of the subspace of case c) (the paper's c) plans in 4-D).
POOLED_DIMENSION = 4
POOLED_DEMONSTRATIONS = ('bags/mapped',)
POOLED_ROLES = ('task_*', 'extra_*')
#: Time cap of iteration-budgeted runs [s] (they must end by iterations).
ITERATION_TIME_CAP_S = 3600.0


class BenchError(HdrrtError):
    """The benchmark cannot run as asked (cases, files, a run folder to resume)."""


@dataclass(frozen=True)
class CaseSpec:
    """One row of the benchmark: planner, planning space and budget.

    Attributes
    ----------
    key : str
        Name on the command line and in the outputs.
    label : str
        Description in the tables.
    planner_id : str
        A :data:`~hdrrt_ros.pipeline.planning.PLANNER_IDS` entry; '' for case f).
    space : str
        ``'full'`` (C), ``'synergy'`` (B_k), ``'pooled'`` (the 4-D subspace
        of all tasks, case c) or ``''`` (case f).
    budget : str
        ``'c'`` or ``'bk'``: which budget option applies.
    simplify : bool
        OMPL path simplification.
    first_solution : bool
        Stop at the first solution.
    """

    key: str
    label: str
    planner_id: str
    space: str
    budget: str
    simplify: bool = False
    first_solution: bool = False


def _cases() -> dict[str, CaseSpec]:
    cases = [
        CaseSpec('a', 'a) HD-RRT* in C', PLANNER_HDRRT_STAR, SPACE_FULL, 'c'),
        CaseSpec('b', 'b) HD-RRT* in B_k', PLANNER_HDRRT_STAR, SPACE_SYNERGY, 'bk'),
        CaseSpec('c', 'c) [34]: RRTConnect in ⁰S of all tasks (4-D)', 'RRTConnect', 'pooled',
                 'bk', first_solution=True),
        CaseSpec('d', 'd) RRT (OMPL) in C', 'RRT', SPACE_FULL, 'c'),
        CaseSpec('e', 'e) RRT (OMPL) in B_k', 'RRT', SPACE_SYNERGY, 'bk'),
        CaseSpec('f', 'f) artificial path via q_m ∉ B(⁰S_G)', '', '', 'c'),
    ]
    for pid in ('RRTConnect', 'RRTstar', 'InformedRRTstar', 'BITstar'):
        cases.append(CaseSpec(pid, f'{pid} (OMPL) in C', pid, SPACE_FULL, 'c'))
        cases.append(CaseSpec(f'{pid}+simplify', f'{pid} (OMPL) + simplify in C', pid,
                              SPACE_FULL, 'c', simplify=True))
    return {c.key: c for c in cases}


#: Every case, in table order.
CASES = _cases()


# -- the pieces a run is made of ---------------------------------------------------------
def pooled_config(config: PlanningConfig) -> PlanningConfig:
    """Return the pipeline configuration of case c): ⁰S of every task's trials, k = 4.

    The trials of every task (``bags/mapped``, roles ``task_*`` and
    ``extra_*``: bolt-wrench, umbrella, screwing, box) are pooled as ref.
    [34] of [1] computes synergies over several tasks; the pipeline fits ⁰S
    to them and plans in its first :data:`POOLED_DIMENSION` axes.
    """
    return replace(config, demonstrations=POOLED_DEMONSTRATIONS,
                   demonstration_roles=POOLED_ROLES, synergy_dimension=POOLED_DIMENSION,
                   cells_file='')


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


@dataclass(frozen=True)
class ArtificialPath:
    """The path of case f) and how it was found.

    Attributes
    ----------
    q_m : ndarray of shape (n,) or None
        The via configuration [rad]; None when the search found none.
    path : ndarray of shape (3, n) or None
        q_start, q_m, q_goal.
    candidates : int
        Candidates examined (in search order) up to the one chosen.
    scale : float
        ‖q_m − (q_start + q_goal)/2‖ [rad].
    seconds : float
        Search time [s].
    """

    q_m: np.ndarray | None
    path: np.ndarray | None
    candidates: int
    scale: float
    seconds: float


def artificial_path(pipeline: PlanningPipeline, cost: MotionCost, q_start: np.ndarray,
                    q_goal: np.ndarray, *, seed: int = 0,
                    scales: Sequence[float] = (1.0, 2.0, 3.0, 4.0),
                    directions: int = 256) -> ArtificialPath:
    """Find q_m ∉ B(⁰S_G) with collision-free segments q_start → q_m → q_goal (case f).

    The paper selected q_m "empirically" (Sec. V-B of [1]). Here the search
    is deterministic: for each radius s of ``scales`` in turn, ``directions``
    unit vectors d are drawn from ``np.random.default_rng(seed)`` (one batch
    per radius, in order) and the candidates q_m = (q_start + q_goal)/2 + s d
    are examined in that order. The first one that is within the joint
    limits, outside the box B(⁰S_G) of the cells' zero-order synergies of
    the free movements, collision-free, and whose two straight motions pass
    ``cost.motions`` (every point at the resolution δ checked and every piece
    between them certified by clearances) is chosen.

    Parameters
    ----------
    pipeline : PlanningPipeline
        With cells loaded (``cells_file``).
    cost : MotionCost
        Validity check of the motions (:func:`scoring_cost`).
    q_start, q_goal : ndarray of shape (n,)
        The task's start and goal [rad].
    seed, scales, directions
        The search order (defaults: seed 0; 1, 2, 3, 4 rad; 256 each).

    Raises
    ------
    BenchError
        If the pipeline has no cells (no box to leave).
    """
    if pipeline.cells is None:
        raise BenchError('case f needs the free-movement cells (cells_file) for B(⁰S_G)')
    t0 = time.perf_counter()
    box = pipeline.cells.zero_order_
    cs = pipeline.configuration_space
    rng = np.random.default_rng(seed)
    mid = 0.5 * (q_start + q_goal)
    examined = 0
    for s in scales:
        d = rng.normal(size=(directions, mid.size))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        q_m = mid + s * d
        # cheap tests first, the motion checks only for what is left (order is kept)
        ok = cs.contains(q_m) & ~box.in_box(q_m)
        idx = np.flatnonzero(ok)
        idx = idx[pipeline.scene.query(q_m[idx]).valid]
        if idx.size:
            n = idx.size
            first = cost.motions(np.repeat(q_start[None], n, axis=0), q_m[idx]).valid
            idx = idx[first]
        if idx.size:
            second = cost.motions(q_m[idx], np.repeat(q_goal[None], idx.size, axis=0)).valid
            idx = idx[second]
        if idx.size:
            i = int(idx[0])
            chosen = q_m[i]
            return ArtificialPath(chosen, np.stack([q_start, chosen, q_goal]),
                                  examined + i + 1, float(s), time.perf_counter() - t0)
        examined += directions
    return ArtificialPath(None, None, examined, math.nan, time.perf_counter() - t0)


# -- one run (the pool / Ray worker) ------------------------------------------------------
def _base_config(job: dict[str, Any], simplify: bool) -> PlanningConfig:
    return PlanningConfig(scene_file=job['scene_file'], cells_file=job['cells_file'],
                          ompl_simplify=simplify,
                          max_time_limit_s=max(300.0, float(job['time_limit_s'])))


def _likeness(path: np.ndarray, cells) -> tuple[float, float]:
    if cells is None or path_length(path) <= 0:
        return math.nan, math.nan
    report = evaluate_likeness(path, cells, step=LIKENESS_STEP)
    return float(report.q_p), float(report.outside_fraction)


def _score(record: RunRecord, path: np.ndarray | None, cost: MotionCost, cells) -> RunRecord:
    """Re-evaluate c_P with the common objective and add Q_P and the dense re-check."""
    if path is None:
        return record
    scored = cost.path(path)
    q_p, outside = _likeness(path, cells)
    dense = bool(scored.valid) and dense_path_valid(path, cost.states_valid, DENSE_STEP)
    length = path_length(path)
    return replace(record, planner_cost=record.cost, cost=float(scored.cost),
                   unit_cost=unit_cost(float(scored.cost), length),
                   c_p=float(scored.components[0]), c_i=float(scored.components[1]),
                   c_d=float(scored.components[2]), human_likeness=q_p, outside_box=outside,
                   dense_valid=dense)


def _run_artificial(job: dict[str, Any], pipeline: PlanningPipeline) -> RunRecord:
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
    return _score(record, path, cost, pipeline.cells)


def _check_files(job: dict[str, Any]) -> None:
    """Refuse a worker whose scene or cells file differs from the driver's (a cluster node)."""
    for key in ('scene', 'cells'):
        expected = job.get(f'{key}_sha256')
        if expected is None:
            continue
        path = _resolve(job[f'{key}_file'], f'{key}_file')
        found = _sha256(path)
        if found != expected:
            raise BenchError(f'{platform.node()}: {path} has sha256 {found[:16]}…, the '
                             f'benchmark was started with {expected[:16]}…: install the '
                             'same hdrrt_ros on every node')


def run_case(job: dict[str, Any]) -> RunRecord:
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
    RunRecord
        The metrics of the module docstring; ``cost`` is the common c_P,
        ``planner_cost`` what the planner reported.
    """
    spec = CASES[job['case']]
    _check_files(job)
    pipeline = PlanningPipeline(_base_config(job, spec.simplify))
    if spec.key == 'f':
        return _run_artificial(job, pipeline)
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
        stop_at_first_solution=spec.first_solution, seed=int(job['seed'])))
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
    return _score(record, result.path if result.solved else None, cost, pipeline.cells)


# -- jobs, resume -------------------------------------------------------------------------
def _resolve(path: str, what: str) -> Path:
    p = Path(path).expanduser()
    if p.is_absolute():
        if not p.is_file():
            raise BenchError(f'{what}={path!r}: no such file')
        return p
    return find_share_file(path, BenchError)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def make_jobs(cases: Sequence[str], runs: int, *, seed0: int = 1, budget_c: float = 100.0,
              budget_bk: float = 10.0, iterations: int | None = None,
              scene_file: str = 'config/assembly_task.yaml',
              cells_file: str = 'config/cells/free_movements.npz',
              scene_sha256: str | None = None,
              cells_sha256: str | None = None) -> list[dict[str, Any]]:
    """Build the job list: ``runs`` runs of each case (one of case f), seed ``seed0 + i``.

    With ``iterations`` every run is bounded by that many iterations (and a
    time cap of :data:`ITERATION_TIME_CAP_S`): reproducible per seed.
    """
    unknown = [c for c in cases if c not in CASES]
    if unknown:
        raise BenchError(f'unknown cases {unknown}; expected some of {list(CASES)}')
    if runs < 1:
        raise BenchError(f'--runs {runs}: expected >= 1')
    if seed0 < 1:
        raise BenchError(f'--seed0 {seed0}: OMPL seeds start at 1')
    for name, value in (('--budget-c', budget_c), ('--budget-bk', budget_bk)):
        if not (math.isfinite(value) and 0 < value <= 86400):
            raise BenchError(f'{name} {value}: expected a budget in (0, 86400] s')
    if iterations is not None and iterations < 1:
        raise BenchError(f'--iterations {iterations}: expected >= 1')
    jobs = []
    for key in cases:
        spec = CASES[key]
        budget = budget_c if spec.budget == 'c' else budget_bk
        for i in range(1 if key == 'f' else runs):
            jobs.append(dict(case=key, run=i, seed=seed0 + i,
                             time_limit_s=ITERATION_TIME_CAP_S if iterations else budget,
                             max_iterations=iterations, scene_file=scene_file,
                             cells_file=cells_file, scene_sha256=scene_sha256,
                             cells_sha256=cells_sha256))
    return jobs


def _settings(args: argparse.Namespace, scene_sha: str, cells_sha: str) -> dict[str, Any]:
    """Return what a resumed run must share with the interrupted one."""
    return dict(seed0=args.seed0, budget_c=args.budget_c, budget_bk=args.budget_bk,
                iterations=args.iterations, scene_sha256=scene_sha, cells_sha256=cells_sha)


# -- outputs ------------------------------------------------------------------------------
_TABLE_COLUMNS = [
    ('planning_time_s', 'Used time [s]', 2),
    ('time_to_first_solution_s', 'Time first solution [s]', 3),
    ('path_length', 'L [rad]', 3),
    ('joint_movement', 'Σ|Δq| [rad]', 3),
    ('cost', 'Total cost c_P', 3),
    ('unit_cost', 'Unit cost ĉ_P', 3),
    ('tree_growing_success', 'Tree growing success', 3),
    ('human_likeness', 'Q_P', 3),
    ('iterations', 'Iterations', 0),
]

#: The paper's numbers (Tables II and III of [1], 100 runs each).
PAPER = {
    'a': 'paper: 12-D, 100 s, first 1.35 s, L 5.513, c_P 1.095, ĉ_P 0.199, TGS 73.49 %, '
         'Q_P 0.594',
    'b': 'paper: 2-D, 10 s, first 0.33 s, L 5.141, c_P 1.186, ĉ_P 0.231, TGS 94.56 %, '
         'Q_P 0.573',
    'c': 'paper: 4-D, 0.35 s, L 4.990, Q_P 0.465',
    'd': 'paper: 12-D, 32.39 s, L 6.647, Q_P 0.433',
    'e': 'paper: 2-D, 18.38 s, L 5.965, Q_P 0.428',
    'f': 'paper: L 17.452, Q_P 0.045',
}


def _header(settings: dict[str, Any], scene: Path, cells: Path, jobs: int) -> str:
    it = settings['iterations']
    budget = (f'{it} iterations per run' if it else
              f'budgets {settings["budget_c"]:g} s in C, {settings["budget_bk"]:g} s in B_k')
    return (f'# Tables II/III of [1]: assembly task\n\n'
            f'Scene `{scene}` sha256 `{settings["scene_sha256"]}`; cells `{cells}` sha256 '
            f'`{settings["cells_sha256"]}`; {budget}; seeds {settings["seed0"]}, '
            f'{settings["seed0"] + 1}, …; {jobs} runs; machine '
            f'{platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python '
            f'{platform.python_version()}; {time.strftime("%Y-%m-%d %H:%M:%S")}\n')


def merge_runs(folders: Sequence[Path], scene: Path, cells: Path, *,
               names: tuple[str, str] | None = None) -> tuple[list[RunRecord], str]:
    """Read the runs of several output folders into one table (``--merge``).

    Rows measured separately (another N or budget, another day) end up in
    one set of outputs; the header names each folder's cases, runs and
    budgets.

    ``names`` are how the header names the scene and cells files (default:
    their paths).

    Raises
    ------
    BenchError
        If a folder has no ``runs.jsonl``/``settings.json``, if the folders
        were run with another scene or cells file than ``scene``/``cells``,
        or if two folders hold the same case.
    """
    want = {'scene_sha256': _sha256(scene), 'cells_sha256': _sha256(cells)}
    records: list[RunRecord] = []
    owner: dict[str, Path] = {}
    lines = []
    for folder in folders:
        folder = Path(folder)
        jsonl, meta = folder / 'runs.jsonl', folder / 'settings.json'
        if not jsonl.is_file() or not meta.is_file():
            raise BenchError(f'{folder}: expected runs.jsonl and settings.json of an '
                             'hdrrt-bench --out folder')
        settings = json.loads(meta.read_text())
        for key, sha in want.items():
            if settings.get(key) != sha:
                raise BenchError(f'{meta}: {key} {str(settings.get(key))[:16]}…, but the '
                                 f'current file has {sha[:16]}…: merge runs of one scene '
                                 'and one cells file')
        rows = read_jsonl(jsonl)
        cases = list(dict.fromkeys(r.case for r in rows))
        for case in cases:
            if case in owner:
                raise BenchError(f'case {case!r} is in both {owner[case]} and {folder}')
            owner[case] = folder
        records.extend(rows)
        it = settings.get('iterations')
        budget = (f'{it} iterations per run' if it else
                  f'{settings["budget_c"]:g} s in C, {settings["budget_bk"]:g} s in B_k')
        runs = {c: sum(r.case == c for r in rows) for c in cases}
        lines.append(f'- `{folder}`: ' + ', '.join(f'{c} ×{n}' for c, n in runs.items())
                     + f'; {budget}; seeds from {settings["seed0"]}')
    scene_name, cells_name = names or (str(scene), str(cells))
    header = (f'# Tables II/III of [1]: assembly task\n\n'
              f'Scene `{scene_name}` sha256 `{want["scene_sha256"]}`; cells `{cells_name}` sha256 '
              f'`{want["cells_sha256"]}`; {len(records)} runs merged from:\n\n'
              + '\n'.join(lines) + '\n')
    return records, header


def _write_summary_csv(records: Sequence[RunRecord], path: Path) -> None:
    summary = summarise(records, _TABLE_COLUMNS)
    with path.open('w', newline='') as fh:
        writer = csv.writer(fh)
        writer.writerow(['case', 'runs', 'success', 'metric', 'mean', 'std', 'median', 'n'])
        for case, entry in summary.items():
            for key, _, _ in _TABLE_COLUMNS:
                s = entry[key]
                writer.writerow([case, entry['runs'], entry['success'], key, s['mean'],
                                 s['std'], s['median'], int(s['values'].size)])


def _box_plot(records: Sequence[RunRecord], key: str, ylabel: str, path: Path) -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    cases = list(dict.fromkeys(r.case for r in records))
    data = []
    for c in cases:
        v = np.asarray([getattr(r, key) for r in records if r.case == c and r.solved], float)
        data.append(v[np.isfinite(v)])
    fig, ax = plt.subplots(figsize=(max(5.0, 0.8 * len(cases) + 2), 4.0))
    positions = [i + 1 for i, d in enumerate(data) if d.size]
    if positions:
        ax.boxplot([d for d in data if d.size], positions=positions)
    ax.set_xticks(range(1, len(cases) + 1))
    ax.set_xticklabels(cases, rotation=45, ha='right')
    ax.set_xlim(0.5, len(cases) + 0.5)
    ax.set_ylabel(ylabel)
    ax.grid(axis='y', alpha=0.3)
    for i, d in enumerate(data):
        if not d.size:
            ax.annotate('n/a', (i + 1, 0.5), xycoords=('data', 'axes fraction'), ha='center')
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _cost_plot(records: Sequence[RunRecord], path: Path) -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    for case, colour in (('a', 'tab:blue'), ('b', 'tab:orange')):
        label = CASES[case].label
        for r in records:
            if r.case != case or not r.progress:
                continue
            t = [p[0] for p in r.progress] + [r.planning_time_s]
            c = [p[2] for p in r.progress] + [r.progress[-1][2]]
            ax.step(t, c, where='post', color=colour, alpha=0.5, label=label)
            label = None
    ax.set_xlabel('planning time [s]')
    ax.set_ylabel('best cost c_P (Eq. 1)')
    ax.set_title('HD-RRT*: cost over time')
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    else:
        ax.text(0.5, 0.5, 'no HD-RRT* solution', transform=ax.transAxes, ha='center')
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


@dataclass(frozen=True)
class AnytimeSummary:
    """How the best cost of one anytime case evolves (10 s against 100 s).

    Attributes
    ----------
    case : str
    runs : int
        Successful runs with an anytime profile.
    checkpoint_s : float
        The intermediate time [s].
    first, at_checkpoint, final : ndarray of shape (runs,)
        Best cost c_P at the first solution, at ``checkpoint_s`` (NaN if the
        first solution came later) and at the end of the budget.
    """

    case: str
    runs: int
    checkpoint_s: float
    first: np.ndarray
    at_checkpoint: np.ndarray
    final: np.ndarray

    @property
    def checkpoint_excess(self) -> np.ndarray:
        """Return c(checkpoint)/c(end) − 1 per run (NaN without a checkpoint cost)."""
        return self.at_checkpoint / self.final - 1.0

    @property
    def improvement(self) -> np.ndarray:
        """Return 1 − c(end)/c(first) per run: how much the budget lowered the cost."""
        return 1.0 - self.final / self.first


def anytime_summary(records: Sequence[RunRecord], checkpoint_s: float = 10.0
                    ) -> list[AnytimeSummary]:
    """Summarise the anytime profiles (``progress``) of the HD-RRT* cases.

    The best cost at time t is that of the last progress sample at or before
    t (the planner's objective, Eq. (1) of [1]); runs whose first solution
    came after ``checkpoint_s`` have no checkpoint cost. OMPL's anytime
    planners are left out: their progress is in their own objective (path
    length), not Eq. (1).
    """
    out = []
    for case in dict.fromkeys(r.case for r in records):
        if case not in CASES or CASES[case].planner_id != PLANNER_HDRRT_STAR:
            continue
        rows = [r for r in records if r.case == case and r.solved and r.progress]
        if not rows:
            continue
        first = np.array([r.progress[0][2] for r in rows])
        final = np.array([r.progress[-1][2] for r in rows])
        at = np.array([min((p[2] for p in r.progress if p[0] <= checkpoint_s),
                           default=math.nan) for r in rows])
        out.append(AnytimeSummary(case, len(rows), checkpoint_s, first, at, final))
    return out


def _anytime_markdown(summaries: Sequence[AnytimeSummary]) -> str:
    if not summaries:
        return ''
    t = summaries[0].checkpoint_s
    lines = [f'\nAnytime, HD-RRT* (best c_P of Eq. (1) found by then; at {t:g} s against '
             'the end of the budget, per run):\n',
             f'| Planner | Runs | c_P first | c_P at {t:g} s | c_P at the end | '
             f'c({t:g} s)/c(end) − 1 (median, max) | runs within 5 % at {t:g} s | '
             '1 − c(end)/c(first) (median, min) |',
             '|---|---|---|---|---|---|---|---|']
    for s in summaries:
        ex, imp = s.checkpoint_excess, s.improvement
        known = ex[np.isfinite(ex)]
        within = f'{int((known <= 0.05).sum())}/{s.runs}'
        lines.append(
            f'| {CASES[s.case].label if s.case in CASES else s.case} | {s.runs} | '
            f'{np.median(s.first):.3f} | '
            f'{np.nanmedian(s.at_checkpoint) if known.size else math.nan:.3f} | '
            f'{np.median(s.final):.3f} | '
            + (f'{100 * np.median(known):.1f} %, {100 * known.max():.1f} %' if known.size
               else 'n/a') + f' | {within} | '
            f'{100 * np.median(imp):.1f} %, {100 * imp.min():.1f} % |')
    return '\n'.join(lines) + '\n'


def write_outputs(records: Sequence[RunRecord], out: Path, header: str) -> dict[str, Path]:
    """Write CSVs, the markdown tables and the PNGs; return them by name."""
    out.mkdir(parents=True, exist_ok=True)
    order = {k: i for i, k in enumerate(CASES)}
    records = sorted(records, key=lambda r: (order.get(r.case, len(order)), r.run))
    files = {'runs_csv': out / 'runs.csv', 'summary_csv': out / 'summary.csv',
             'markdown': out / 'tables.md', 'box_qp': out / 'box_qp.png',
             'box_first': out / 'box_time_first_solution.png',
             'cost_over_time': out / 'cost_over_time.png'}
    write_csv(records, files['runs_csv'])
    _write_summary_csv(records, files['summary_csv'])
    labels = {k: c.label for k, c in CASES.items()}
    table = markdown_table(records, columns=_TABLE_COLUMNS, labels=labels)
    present = list(dict.fromkeys(r.case for r in records))
    paper = '\n'.join(f'- {CASES[c].label}: {PAPER[c]}' for c in present if c in PAPER)
    dense = [r for r in records if r.solved]
    md = (header + '\n' + table + '\n\n'
          'Cells: mean ± std (median) over the successful runs; n/a = no value (OMPL has no '
          'extend step; f) is not planned). c_P is Eq. (1) of [1] with the task weights, '
          'evaluated with one objective for every path; Q_P is Eq. (13) with the '
          f'free-movement cells, δ_Q = {LIKENESS_STEP} rad. Paths are raw planner paths '
          'unless "+ simplify". Dense re-check at '
          f'{DENSE_STEP} rad: {sum(r.dense_valid for r in dense)}/{len(dense)} paths passed. '
          'For f), Iterations = candidates q_m examined (:func:`artificial_path`).\n'
          + _anytime_markdown(anytime_summary(records))
          + (f'\nThe paper (Tables II and III, 2.13 GHz PC):\n\n{paper}\n' if paper else ''))
    files['markdown'].write_text(md)
    _box_plot(records, 'human_likeness', 'Q_P (Eq. 13)', files['box_qp'])
    _box_plot(records, 'time_to_first_solution_s', 'time to first solution [s]',
              files['box_first'])
    _cost_plot(records, files['cost_over_time'])
    return files


# -- command line -------------------------------------------------------------------------
def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog='hdrrt-bench', description=__doc__.split('\n\n')[0])
    ap.add_argument('--cases', default=','.join(CASES),
                    help=f'comma-separated case keys (default: all: {",".join(CASES)})')
    ap.add_argument('--runs', type=int, default=100, help='runs per case (f: always one)')
    ap.add_argument('--budget-c', type=float, default=100.0, help='budget in C [s]')
    ap.add_argument('--budget-bk', type=float, default=10.0,
                    help='budget in B_k and in the 4-D subspace of c) [s]')
    ap.add_argument('--iterations', type=int, default=None,
                    help='iteration budget instead of time (reproducible per seed)')
    ap.add_argument('--seed0', type=int, default=1, help='seed of run 0 (run i: seed0 + i)')
    ap.add_argument('--jobs', type=int, default=None,
                    help='parallel processes (default: all cores)')
    ap.add_argument('--scene', default='config/assembly_task.yaml', help='task scene YAML')
    ap.add_argument('--cells', default='config/cells/free_movements.npz',
                    help='first-order synergy cells of the free movements (Q_P, case f)')
    ap.add_argument('--out', default='results/bench', help='output folder')
    ap.add_argument('--resume', action='store_true',
                    help='keep the runs in OUT/runs.jsonl and run only the missing ones')
    ap.add_argument('--force', action='store_true',
                    help='discard an existing OUT/runs.jsonl instead of refusing')
    ap.add_argument('--ray', metavar='ADDRESS', default=None,
                    help='run as Ray tasks (ray.init(address=ADDRESS); "local" starts one)')
    ap.add_argument('--quiet', action='store_true', help='no per-run progress lines')
    ap.add_argument('--merge', nargs='+', metavar='DIR', default=None,
                    help='run nothing: write the outputs of the runs in these --out '
                    'folders (same scene and cells, distinct cases) to --out')
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt-bench`` console script."""
    args = _parser().parse_args(argv)
    try:
        return _main(args)
    except HdrrtError as err:
        print(f'hdrrt-bench: {err}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print('hdrrt-bench: interrupted; finished runs are in runs.jsonl, continue with '
              '--resume', file=sys.stderr)
        return 130


def _main(args: argparse.Namespace) -> int:
    cases = [c.strip() for c in args.cases.split(',') if c.strip()]
    scene, cells = _resolve(args.scene, '--scene'), _resolve(args.cells, '--cells')
    if args.merge:
        records, header = merge_runs([Path(m) for m in args.merge], scene, cells,
                                     names=(args.scene, args.cells))
        order = {k: i for i, k in enumerate(CASES)}
        records.sort(key=lambda r: (order.get(r.case, len(order)), r.run))
        files = write_outputs(records, Path(args.out), header)
        print(files['markdown'].read_text())
        print('written: ' + ', '.join(str(p) for p in files.values()))
        return 0
    settings = _settings(args, _sha256(scene), _sha256(cells))
    # paths as given: a Ray node resolves them in its own install and checks the hashes
    jobs = make_jobs(cases, args.runs, seed0=args.seed0, budget_c=args.budget_c,
                     budget_bk=args.budget_bk, iterations=args.iterations,
                     scene_file=args.scene, cells_file=args.cells,
                     scene_sha256=settings['scene_sha256'],
                     cells_sha256=settings['cells_sha256'])
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with _locked(out / '.lock'):
        return _run(args, cases, scene, cells, settings, jobs, out)


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``path``: one benchmark per output folder at a time."""
    with path.open('w') as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as err:
            raise BenchError(f'{path.parent}: another hdrrt-bench is writing there; wait for '
                             'it or use another --out') from err
        yield


def _run(args: argparse.Namespace, cases: list[str], scene: Path, cells: Path,
         settings: dict[str, Any], jobs: list[dict[str, Any]], out: Path) -> int:
    jsonl, meta = out / 'runs.jsonl', out / 'settings.json'
    done: list[RunRecord] = []
    if args.resume and jsonl.is_file():
        old = json.loads(meta.read_text()) if meta.is_file() else None
        if old != settings:
            raise BenchError(f'{meta}: the runs in {jsonl} were made with {old}; this run '
                             f'asks for {settings}: resume with the same settings or use '
                             'another --out')
        done = read_jsonl(jsonl)
        write_jsonl(done, jsonl)       # drops a torn last line before appending
    elif jsonl.exists() and not args.force:
        raise BenchError(f'{jsonl} exists: continue it with --resume, or discard it with '
                         '--force')
    else:
        jsonl.unlink(missing_ok=True)
        meta.write_text(json.dumps(settings, indent=1))
    finished = {r.key for r in done}
    todo = [j for j in jobs if (j['case'], j['run']) not in finished]
    backend = f'Ray ({args.ray})' if args.ray else f'{args.jobs or os.cpu_count()} processes'
    print(f'hdrrt-bench: {len(todo)} runs to do ({len(jobs) - len(todo)} already in '
          f'{jsonl}) on {backend}; scene sha256 {settings["scene_sha256"][:16]}…, cells '
          f'sha256 {settings["cells_sha256"][:16]}…', file=sys.stderr, flush=True)
    new = run_jobs(run_case, todo, processes=args.jobs, progress=not args.quiet,
                   on_record=lambda r: append_jsonl(r, jsonl), ray_address=args.ray)
    wanted = {(j['case'], j['run']) for j in jobs}
    records = [r for r in done if r.key in wanted] + new
    files = write_outputs(records, out, _header(settings, scene, cells, len(records)))
    print(files['markdown'].read_text())
    print('written: ' + ', '.join(str(p) for p in files.values()))
    bad = [r for r in records if r.solved and not r.dense_valid]
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())

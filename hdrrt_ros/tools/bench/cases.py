"""The benchmark's cases (Tables II and III of [1]) and its job list.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import hashlib
import math
from pathlib import Path
from typing import Any, Sequence

from ...core.errors import HdrrtError
from ...core.human_timing import TIMING_HUMAN, TIMING_TIME_OPTIMAL
from ...io.resources import find_share_file
from ...pipeline.config import PLANNER_HDRRT_STAR, PlanningConfig, SPACE_FULL, SPACE_SYNERGY

__all__ = ['BenchError', 'CASES', 'CaseSpec', 'DENSE_STEP', 'ITERATION_TIME_CAP_S',
           'LIKENESS_SCORING_MODEL', 'LIKENESS_WEIGHT', 'POOLED_DIMENSION', 'job_keys',
           'make_jobs', 'pooled_config', 'resolve_file', 'sha256']

#: Step of the dense collision re-check [rad] (δ_Q of Eq. (13) is likeness.DEFAULT_STEP).
DENSE_STEP = 0.01
#: Dimension of the subspace of case c) (the paper's c) plans in 4-D).
POOLED_DIMENSION = 4
POOLED_DEMONSTRATIONS = ('bags/mapped',)
POOLED_ROLES = ('task_*', 'extra_*')
#: Time cap of iteration-budgeted runs [s] (they must end by iterations).
ITERATION_TIME_CAP_S = 3600.0
#: λ_L of the "+ likeness" rows (hdrrt_star.likeness_weight; docs/likeness_planning.md).
LIKENESS_WEIGHT = 1.0
#: The Q_L model every row is scored with: the held-out split of the free movements (the
#: likeness term of HD-RRT* is fitted on the other split, planning.likeness_cost_file).
LIKENESS_SCORING_MODEL = 'config/cells/free_movements_likeness_score.npz'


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
    timing : str
        Timing of the trajectory: ``'time_optimal'`` (TOPP-RA, the rows of
        [1]) or ``'human'`` (:mod:`hdrrt_ros.core.human_timing`).
    unsimplified : str
        For a ``+simplify`` row: the key of the row of the same planner
        without simplification. When both rows are asked for, one run
        measures both (:func:`make_jobs`).
    likeness_weight : float
        λ_L of HD-RRT* (``hdrrt_star.likeness_weight``; 0: the paper's planner).
    """

    key: str
    label: str
    planner_id: str
    space: str
    budget: str
    simplify: bool = False
    first_solution: bool = False
    timing: str = TIMING_TIME_OPTIMAL
    unsimplified: str = ''
    likeness_weight: float = 0.0


def _cases() -> dict[str, CaseSpec]:
    cases = [
        CaseSpec('a', 'a) HD-RRT* in C', PLANNER_HDRRT_STAR, SPACE_FULL, 'c'),
        CaseSpec('a+human', 'HD-RRT* + human timing', PLANNER_HDRRT_STAR, SPACE_FULL, 'c',
                 timing=TIMING_HUMAN),
        CaseSpec('a+likeness', 'HD-RRT* + likeness in C', PLANNER_HDRRT_STAR, SPACE_FULL, 'c',
                 likeness_weight=LIKENESS_WEIGHT),
        CaseSpec('b', 'b) HD-RRT* in B_k', PLANNER_HDRRT_STAR, SPACE_SYNERGY, 'bk'),
        CaseSpec('b+likeness', 'HD-RRT* + likeness in B_k', PLANNER_HDRRT_STAR, SPACE_SYNERGY,
                 'bk', likeness_weight=LIKENESS_WEIGHT),
        CaseSpec('c', 'c) [34]: RRTConnect in ⁰S of all tasks (4-D)', 'RRTConnect', 'pooled',
                 'bk', first_solution=True),
        CaseSpec('d', 'd) RRT (OMPL) in C', 'RRT', SPACE_FULL, 'c'),
        CaseSpec('e', 'e) RRT (OMPL) in B_k', 'RRT', SPACE_SYNERGY, 'bk'),
        CaseSpec('f', 'f) artificial path via q_m ∉ B(⁰S_G)', '', '', 'c'),
    ]
    for pid in ('RRTConnect', 'RRTstar', 'InformedRRTstar', 'BITstar'):
        cases.append(CaseSpec(pid, f'{pid} (OMPL) in C', pid, SPACE_FULL, 'c'))
        cases.append(CaseSpec(f'{pid}+simplify', f'{pid} (OMPL) + simplify in C', pid,
                              SPACE_FULL, 'c', simplify=True, unsimplified=pid))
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


# -- jobs ---------------------------------------------------------------------------------
def resolve_file(path: str, what: str) -> Path:
    """Return an existing file, absolute or relative to the package share."""
    p = Path(path).expanduser()
    if p.is_absolute():
        if not p.is_file():
            raise BenchError(f'{what}={path!r}: no such file')
        return p
    return find_share_file(path, BenchError)


def sha256(path: Path) -> str:
    """Return the SHA-256 of a file, in hex."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def make_jobs(cases: Sequence[str], runs: int, *, seed0: int = 1, budget_c: float = 100.0,
              budget_bk: float = 10.0, iterations: int | None = None,
              scene_file: str = 'config/assembly_task.yaml',
              cells_file: str = 'config/cells/free_movements.npz',
              scene_sha256: str | None = None,
              cells_sha256: str | None = None,
              paired: bool = True,
              likeness_model_file: str = LIKENESS_SCORING_MODEL,
              likeness_model_sha256: str | None = None) -> list[dict[str, Any]]:
    """Build the job list: ``runs`` runs of each case (one of case f), seed ``seed0 + i``.

    With ``iterations`` every run is bounded by that many iterations (and a
    time cap of :data:`ITERATION_TIME_CAP_S`): reproducible per seed.

    With ``paired`` (the default), an OMPL planner asked for with and without
    simplification runs once per seed: the job of the ``+simplify`` row
    carries ``also`` (the raw row's key), and its run reports both the
    planner's path (raw row) and that path simplified (``+simplify`` row).
    The two rows then differ by the simplification alone, and the anytime
    planners' 100 s budgets are spent once instead of twice.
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
    pairs = {CASES[k].unsimplified: k for k in cases
             if paired and CASES[k].unsimplified in cases}
    jobs = []
    for key in cases:
        if key in pairs:
            continue                      # measured by the job of pairs[key]
        spec = CASES[key]
        budget = budget_c if spec.budget == 'c' else budget_bk
        also = spec.unsimplified if spec.unsimplified in pairs else None
        for i in range(1 if key == 'f' else runs):
            jobs.append(dict(case=key, run=i, seed=seed0 + i,
                             time_limit_s=ITERATION_TIME_CAP_S if iterations else budget,
                             max_iterations=iterations, scene_file=scene_file,
                             cells_file=cells_file, scene_sha256=scene_sha256,
                             cells_sha256=cells_sha256, also=also,
                             likeness_model_file=likeness_model_file,
                             likeness_model_sha256=likeness_model_sha256))
    return jobs


def job_keys(job: dict[str, Any]) -> tuple[tuple[str, int], ...]:
    """Return the (case, run) keys of the records a job produces."""
    keys = ((job['case'], job['run']),)
    if job.get('also'):
        keys += ((job['also'], job['run']),)
    return keys

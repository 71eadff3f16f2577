"""Run many planning jobs in fresh processes and summarise them.

Every job runs in a fresh process (``spawn``, one task per child): OMPL
accepts a seed only before a process first draws random numbers, and fresh
processes keep runs independent. Jobs are spread over the available cores.
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
from dataclasses import dataclass
import math
import multiprocessing as mp
import os
from pathlib import Path
import sys
from typing import Any, Callable, Iterable, Sequence

import numpy as np

from ..core.metrics import joint_movement, path_length, unit_cost
from ..core.planners.base import PlanResult
from ..scenarios.loader import resample_polyline

__all__ = ['RunRecord', 'record_from_result', 'dense_path_valid', 'run_jobs', 'summarise',
           'write_csv', 'markdown_table', 'fmt_stat']


@dataclass(frozen=True)
class RunRecord:
    """Metrics of one planning run (one CSV row)."""

    case: str
    run: int
    seed: int | None
    status: str
    solved: bool
    time_to_first_solution_s: float
    planning_time_s: float
    iterations: int
    tree_size: int
    path_length: float
    joint_movement: float
    cost: float
    unit_cost: float
    c_p: float
    c_i: float
    c_d: float
    tree_growing_success: float
    waypoints: int
    dense_valid: bool
    message: str


def record_from_result(case: str, run: int, result: PlanResult,
                       dense_valid: bool = False) -> RunRecord:
    """Metrics of a :class:`PlanResult` with the definitions of :mod:`metrics`.

    ``dense_valid`` is the outcome of an independent dense collision re-check
    of the path (see :func:`dense_path_valid`).
    """
    solved = result.solved
    length = path_length(result.path) if solved else math.nan
    tgs = result.tree_growing_success
    comp = result.cost_components if solved else np.full(3, math.nan)
    return RunRecord(
        case=case, run=run, seed=result.seed, status=result.status.name, solved=solved,
        time_to_first_solution_s=result.time_to_first_solution_s,
        planning_time_s=result.planning_time_s, iterations=result.iterations,
        tree_size=result.tree_size, path_length=length,
        joint_movement=joint_movement(result.path) if solved else math.nan,
        cost=result.cost if solved else math.nan,
        unit_cost=unit_cost(result.cost, length) if solved else math.nan,
        c_p=float(comp[0]), c_i=float(comp[1]), c_d=float(comp[2]),
        tree_growing_success=math.nan if tgs is None else tgs,
        waypoints=0 if result.path is None else int(result.path.shape[0]),
        dense_valid=dense_valid, message=result.message)


def dense_path_valid(path: np.ndarray, states_valid: Callable[[np.ndarray], np.ndarray],
                     step: float = 0.01) -> bool:
    """Re-check a path for collisions at ``step`` [rad], trusting no planner flag."""
    return bool(np.all(states_valid(resample_polyline(np.asarray(path, dtype=float), step))))


def run_jobs(worker: Callable[[Any], RunRecord], jobs: Sequence[Any], *,
             processes: int | None = None, progress: bool = True) -> list[RunRecord]:
    """Run ``worker(job)`` for every job, each in a fresh process.

    Parameters
    ----------
    worker : callable
        A module-level function (it is pickled by reference).
    jobs : sequence
        Picklable job descriptions.
    processes : int, optional
        Parallel processes; all cores by default.
    progress : bool
        Print ``[done/total]`` lines on stderr.
    """
    processes = processes or os.cpu_count() or 1
    ctx = mp.get_context('spawn')
    records: list[RunRecord | None] = [None] * len(jobs)
    with cf.ProcessPoolExecutor(max_workers=processes, mp_context=ctx,
                                max_tasks_per_child=1) as pool:
        futures = {pool.submit(worker, job): i for i, job in enumerate(jobs)}
        for done, fut in enumerate(cf.as_completed(futures), start=1):
            i = futures[fut]
            records[i] = fut.result()
            if progress:
                r = records[i]
                print(f'[{done}/{len(jobs)}] {r.case} run {r.run}: {r.status} '
                      f'{r.planning_time_s:.2f} s', file=sys.stderr, flush=True)
    return [r for r in records if r is not None]


def fmt_stat(values: Iterable[float], digits: int = 3) -> str:
    """``mean ± std (median)`` of the finite values, or ``n/a``."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if v.size == 0:
        return 'n/a'
    std = v.std(ddof=1) if v.size > 1 else 0.0
    return f'{v.mean():.{digits}f} ± {std:.{digits}f} ({np.median(v):.{digits}f})'


_COLUMNS = [
    ('time_to_first_solution_s', 'Time first solution [s]', 3),
    ('planning_time_s', 'Used time [s]', 2),
    ('path_length', 'Path length L [rad]', 3),
    ('joint_movement', 'Σ joint movement [rad]', 3),
    ('cost', 'Total cost c_P', 3),
    ('unit_cost', 'Unit cost ĉ_P', 3),
    ('iterations', 'Iterations', 0),
    ('tree_growing_success', 'Tree growing success', 3),
]


def summarise(records: Sequence[RunRecord]) -> dict[str, dict[str, Any]]:
    """Summarise per case: runs, success rate and the statistics of each metric."""
    out: dict[str, dict[str, Any]] = {}
    for case in dict.fromkeys(r.case for r in records):
        rows = [r for r in records if r.case == case]
        ok = [r for r in rows if r.solved]
        entry: dict[str, Any] = {'runs': len(rows), 'success': len(ok) / len(rows)}
        for key, _, _ in _COLUMNS:
            vals = np.asarray([getattr(r, key) for r in ok], dtype=float)
            vals = vals[np.isfinite(vals)]
            entry[key] = {
                'mean': float(vals.mean()) if vals.size else math.nan,
                'std': float(vals.std(ddof=1)) if vals.size > 1 else math.nan,
                'median': float(np.median(vals)) if vals.size else math.nan,
                'values': vals,
            }
        out[case] = entry
    return out


def markdown_table(records: Sequence[RunRecord],
                   extra_rows: Sequence[Sequence[str]] = ()) -> str:
    """Format a markdown table, one row per case: success and mean ± std (median)."""
    header = ['Planner', 'Runs', 'Success'] + [title for _, title, _ in _COLUMNS]
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    for case in dict.fromkeys(r.case for r in records):
        rows = [r for r in records if r.case == case]
        ok = [r for r in rows if r.solved]
        cells = [case, str(len(rows)), f'{100.0 * len(ok) / len(rows):.0f} %']
        for key, _, digits in _COLUMNS:
            cells.append(fmt_stat([getattr(r, key) for r in ok], digits))
        lines.append('| ' + ' | '.join(cells) + ' |')
    for row in extra_rows:
        lines.append('| ' + ' | '.join(row) + ' |')
    return '\n'.join(lines)


def write_csv(records: Sequence[RunRecord], path: Path) -> None:
    """Write one CSV row per run with every field of :class:`RunRecord`."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fields = list(RunRecord.__dataclass_fields__)
    with path.open('w', newline='') as fh:
        writer = csv.writer(fh)
        writer.writerow(fields)
        for r in records:
            writer.writerow([getattr(r, f) for f in fields])

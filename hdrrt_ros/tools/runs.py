"""Run many planning jobs in fresh processes and summarise them.

Every job runs in a fresh process (``spawn``, one task per child): OMPL
accepts a seed only before a process first draws random numbers, and fresh
processes keep runs independent. Jobs are spread over the available cores,
or over a Ray cluster (``ray_address``; each task in a fresh Ray worker,
``max_calls=1``). Finished records can be appended to a JSON-lines file as
they arrive (:func:`append_jsonl`), so an interrupted benchmark resumes from
it (:func:`read_jsonl`).
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
from dataclasses import asdict, dataclass, field, fields
import json
import math
import multiprocessing as mp
import os
from pathlib import Path
import shutil
import sys
import tempfile
import threading
from typing import Any, Callable, Iterable, Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..core.metrics import joint_movement, path_length, unit_cost
from ..core.planners.base import PlanResult
from ..core.polyline import resample_polyline

__all__ = ['RunRecord', 'RunsError', 'record_from_result', 'dense_path_valid', 'run_jobs',
           'summarise', 'write_csv', 'append_jsonl', 'write_jsonl', 'read_jsonl', 'markdown_table',
           'fmt_stat', 'COLUMNS', 'RAY_START_TIMEOUT_S', 'start_ray']


RAY_START_TIMEOUT_S = 120.0
"""Default bound of :func:`start_ray` [s] (a local start takes 5-20 s on a loaded machine)."""


class RunsError(HdrrtError):
    """A run file cannot be read, or the Ray backend cannot be used."""


@dataclass(frozen=True)
class RunRecord:
    """Metrics of one planning run (one CSV row).

    The fields after ``message`` have defaults (the Table I tool leaves
    them): ``space``/``dimension`` of the planning space, ``human_likeness``
    Q_P of Eq. (13) of [1] and ``outside_box`` the share of the path length
    outside B(⁰S_G), ``planner_cost`` the c_P the planner reported (``cost``
    may be a re-evaluation with a common objective), ``error_code`` the
    pipeline's answer, ``timing`` … ``duration_per_length`` the timing of
    the trajectory (:func:`hdrrt_ros.core.human_timing.timing_metrics`),
    ``progress`` the (time [s], iterations, best cost)
    samples of the anytime profile (JSON only, not a CSV column).
    """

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
    space: str = ''
    dimension: int = 0
    human_likeness: float = math.nan
    outside_box: float = math.nan
    local_likeness: float = math.nan
    planner_cost: float = math.nan
    error_code: str = ''
    timing: str = ''
    trajectory_duration: float = math.nan
    time_stretch: float = math.nan
    speed_profile_correlation: float = math.nan
    peak_to_mean_speed: float = math.nan
    dimensionless_jerk: float = math.nan
    duration_per_length: float = math.nan
    progress: tuple = field(default=(), compare=True)

    @property
    def key(self) -> tuple[str, int]:
        """Return ``(case, run)``, the identity of a run in a resumable benchmark."""
        return self.case, self.run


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


def _describe(record: Any, done: int, total: int) -> str:
    return ', '.join(f'[{done}/{total}] {r.case} run {r.run}: {r.status} '
                     f'{r.planning_time_s:.2f} s' for r in _as_tuple(record))


def _as_tuple(result: RunRecord | tuple[RunRecord, ...]) -> tuple[RunRecord, ...]:
    """Return the records of one job (a worker returns one record or a tuple of them)."""
    return result if isinstance(result, tuple) else (result,)


def _deliver(result: RunRecord | tuple[RunRecord, ...],
             on_record: Callable[[RunRecord], None] | None) -> None:
    if on_record is not None:
        for record in _as_tuple(result):
            on_record(record)


def _flatten(results: Sequence[Any]) -> list[RunRecord]:
    return [r for result in results if result is not None for r in _as_tuple(result)]


def run_jobs(worker: Callable[[Any], RunRecord], jobs: Sequence[Any], *,
             processes: int | None = None, progress: bool = True,
             on_record: Callable[[RunRecord], None] | None = None,
             ray_address: str | None = None,
             timeout_s: float | None = None,
             ray_start_timeout_s: float = RAY_START_TIMEOUT_S) -> list[RunRecord]:
    """Run ``worker(job)`` for every job, each in a fresh process.

    Parameters
    ----------
    worker : callable
        A module-level function (it is pickled by reference) returning a
        RunRecord, or a tuple of them (one job measuring several cases).
    jobs : sequence
        Picklable job descriptions.
    processes : int, optional
        Parallel processes; all cores by default. With Ray: the CPUs of the
        local instance started for ``ray_address='local'``.
    progress : bool
        Print ``[done/total]`` lines on stderr.
    on_record : callable, optional
        Called in this process with each record as soon as it arrives (e.g.
        :func:`append_jsonl`, so that an interrupted run can resume).
    ray_address : str, optional
        Run the jobs as Ray tasks instead (``ray.init(address=...)``;
        ``'local'`` starts a local instance of its own, :func:`start_ray`):
        the same ``worker``, one task per job, each in a fresh worker process
        (``max_calls=1``).
    timeout_s : float, optional
        Give up (:class:`RunsError`) when no job finished for this long [s].
    ray_start_timeout_s : float
        Give up (:class:`RunsError`) when Ray has not started or connected
        within this time [s].

    Returns
    -------
    list of RunRecord
        In the order of ``jobs`` (a job's tuple in its order).

    Notes
    -----
    On Ctrl-C (or a worker exception) the jobs not started are cancelled;
    the records already passed to ``on_record`` are kept.
    """
    if ray_address is not None:
        return _run_jobs_ray(worker, jobs, ray_address, processes=processes,
                             progress=progress, on_record=on_record, timeout_s=timeout_s,
                             start_timeout_s=ray_start_timeout_s)
    processes = processes or os.cpu_count() or 1
    ctx = mp.get_context('spawn')
    records: list[Any] = [None] * len(jobs)
    pool = cf.ProcessPoolExecutor(max_workers=processes, mp_context=ctx,
                                  max_tasks_per_child=1)
    try:
        futures = {pool.submit(worker, job): i for i, job in enumerate(jobs)}
        try:
            finished = enumerate(cf.as_completed(futures, timeout=timeout_s), start=1)
            for done, fut in finished:
                i = futures[fut]
                records[i] = fut.result()
                _deliver(records[i], on_record)
                if progress:
                    print(_describe(records[i], done, len(jobs)), file=sys.stderr,
                          flush=True)
        except cf.TimeoutError as err:
            raise RunsError(f'run_jobs: no job finished within {timeout_s} s') from err
    except BaseException:
        # Ctrl-C or a failed job: drop the queue and stop the running jobs now (their
        # records are lost; finished ones went to on_record already)
        processes_alive = list(getattr(pool, '_processes', {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for proc in processes_alive:
            if proc.is_alive():
                proc.terminate()
        raise
    pool.shutdown(wait=True)
    return _flatten(records)


def start_ray(address: str, *, processes: int | None = None,
              timeout_s: float = RAY_START_TIMEOUT_S) -> Callable[[], None]:
    """Start or connect to Ray within ``timeout_s``; return the function that stops it.

    ``'local'`` starts an instance of this process's own (``ray.init(address=
    'local')``: never one found through ``RAY_ADDRESS`` or
    ``/tmp/ray/ray_current_cluster``), with its own temporary directory and
    namespace, so other Ray instances on the machine neither receive its tasks
    nor share its sockets; the returned function shuts it down and removes the
    directory. Another address connects to that cluster (the returned
    function disconnects).

    Raises
    ------
    RunsError
        Ray is not installed, refuses the address, or has not started or
        connected within ``timeout_s`` (the message says which).
    """
    try:
        import ray
    except ImportError as err:
        raise RunsError(f'--ray {address}: Ray is not installed; install the optional extra '
                        '(pip install "hdrrt_ros[ray]", i.e. ray==2.60.0)') from err
    temp_dir = None
    if address == 'local':
        temp_dir = tempfile.mkdtemp(prefix='hdrrt_ray_', dir='/tmp')   # short: socket paths
        kwargs = dict(address='local', num_cpus=processes or os.cpu_count() or 1,
                      include_dashboard=False, log_to_driver=False, _temp_dir=temp_dir,
                      namespace=f'hdrrt_ros_{os.getpid()}')
    else:
        kwargs = dict(address=address, log_to_driver=False)
    outcome: dict[str, BaseException | None] = {}
    started, release = threading.Event(), threading.Event()

    def init() -> None:
        try:
            ray.init(**kwargs)
            outcome['error'] = None
        except BaseException as err:   # noqa: BLE001 - reported by the caller's thread
            outcome['error'] = err
        started.set()
        # Ray ties its GCS and raylet to the thread that started them (PR_SET_PDEATHSIG):
        # this thread lives until Ray is stopped
        release.wait()

    # ray.init has no timeout of its own: a raylet that never comes up blocks it
    starter = threading.Thread(target=init, name='ray-init', daemon=True)
    starter.start()
    started.wait(timeout_s)

    def stop() -> None:
        ray.shutdown()
        release.set()
        if temp_dir is not None:
            shutil.rmtree(temp_dir, ignore_errors=True)

    if not started.is_set():
        where = temp_dir or "Ray's default /tmp/ray"
        raise RunsError(f'--ray {address}: Ray did not start within {timeout_s:g} s '
                        f'(temporary directory {where}); see its '
                        'logs under session_latest/logs there, and check that the machine has '
                        'free memory and /dev/shm space')
    err = outcome.get('error')
    if err is not None:
        stop()
        raise RunsError(f'--ray {address}: cannot start or connect to Ray ({err}); give a '
                        'running cluster\'s address (ray start --head prints it) or '
                        '"local"') from err
    return stop


def _run_jobs_ray(worker: Callable[[Any], RunRecord], jobs: Sequence[Any], address: str, *,
                  processes: int | None, progress: bool,
                  on_record: Callable[[RunRecord], None] | None,
                  timeout_s: float | None, start_timeout_s: float) -> list[RunRecord]:
    """:func:`run_jobs` on Ray: one task per job, results gathered as they finish.

    Ray is started (or connected) here unless it already is, and stopped at
    the end if it was started here.
    """
    stop = None
    if not _ray_initialized():
        stop = start_ray(address, processes=processes, timeout_s=start_timeout_s)
    try:
        return _gather_ray(worker, jobs, progress=progress, on_record=on_record,
                           timeout_s=timeout_s)
    finally:
        if stop is not None:
            stop()


def _ray_initialized() -> bool:
    try:
        import ray
    except ImportError:
        return False
    return ray.is_initialized()


def _gather_ray(worker: Callable[[Any], RunRecord], jobs: Sequence[Any], *, progress: bool,
                on_record: Callable[[RunRecord], None] | None,
                timeout_s: float | None) -> list[RunRecord]:
    import ray
    # max_calls=1: a fresh worker process per task (OMPL seeds only before first use)
    task = ray.remote(num_cpus=1, max_calls=1)(worker)
    refs = {task.remote(job): i for i, job in enumerate(jobs)}
    records: list[Any] = [None] * len(jobs)
    pending = list(refs)
    try:
        done = 0
        while pending:
            ready, pending = ray.wait(pending, num_returns=1, timeout=timeout_s)
            if not ready:
                raise RunsError(f'Ray: no task finished within {timeout_s} s')
            for ref in ready:
                i = refs[ref]
                records[i] = ray.get(ref)
                done += 1
                _deliver(records[i], on_record)
                if progress:
                    print(_describe(records[i], done, len(jobs)), file=sys.stderr, flush=True)
    except BaseException:
        for ref in pending:
            ray.cancel(ref, force=True)
        raise
    return _flatten(records)


def fmt_stat(values: Iterable[float], digits: int = 3) -> str:
    """``mean ± std (median)`` of the finite values, or ``n/a``."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if v.size == 0:
        return 'n/a'
    std = v.std(ddof=1) if v.size > 1 else 0.0
    return f'{v.mean():.{digits}f} ± {std:.{digits}f} ({np.median(v):.{digits}f})'


COLUMNS = [
    ('time_to_first_solution_s', 'Time first solution [s]', 3),
    ('planning_time_s', 'Used time [s]', 2),
    ('path_length', 'Path length L [rad]', 3),
    ('joint_movement', 'Σ joint movement [rad]', 3),
    ('cost', 'Total cost c_P', 3),
    ('unit_cost', 'Unit cost ĉ_P', 3),
    ('iterations', 'Iterations', 0),
    ('tree_growing_success', 'Tree growing success', 3),
]
_COLUMNS = COLUMNS


def summarise(records: Sequence[RunRecord],
              columns: Sequence[tuple[str, str, int]] = COLUMNS) -> dict[str, dict[str, Any]]:
    """Summarise per case: runs, success rate and the statistics of each metric."""
    out: dict[str, dict[str, Any]] = {}
    for case in dict.fromkeys(r.case for r in records):
        rows = [r for r in records if r.case == case]
        ok = [r for r in rows if r.solved]
        entry: dict[str, Any] = {'runs': len(rows), 'success': len(ok) / len(rows)}
        for key, _, _ in columns:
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
                   extra_rows: Sequence[Sequence[str]] = (),
                   columns: Sequence[tuple[str, str, int]] = COLUMNS,
                   labels: dict[str, str] | None = None) -> str:
    """Format a markdown table, one row per case: success and mean ± std (median).

    ``labels`` maps a case to the text of its first cell (default: the case).
    """
    header = ['Planner', 'Runs', 'Success'] + [title for _, title, _ in columns]
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    for case in dict.fromkeys(r.case for r in records):
        rows = [r for r in records if r.case == case]
        ok = [r for r in rows if r.solved]
        cells = [(labels or {}).get(case, case), str(len(rows)),
                 f'{100.0 * len(ok) / len(rows):.0f} %']
        for key, _, digits in columns:
            cells.append(fmt_stat([getattr(r, key) for r in ok], digits))
        lines.append('| ' + ' | '.join(cells) + ' |')
    for row in extra_rows:
        lines.append('| ' + ' | '.join(row) + ' |')
    return '\n'.join(lines)


#: RunRecord fields that are not CSV columns (kept in the JSON-lines file).
_NOT_IN_CSV = ('progress',)


def write_csv(records: Sequence[RunRecord], path: Path) -> None:
    """Write one CSV row per run with every scalar field of :class:`RunRecord`."""
    path.parent.mkdir(parents=True, exist_ok=True)
    names = [f for f in RunRecord.__dataclass_fields__ if f not in _NOT_IN_CSV]
    with path.open('w', newline='') as fh:
        writer = csv.writer(fh)
        writer.writerow(names)
        for r in records:
            writer.writerow([getattr(r, f) for f in names])


def _plain(value: Any) -> Any:
    """Convert numpy scalars for JSON."""
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f'{type(value).__name__} is not JSON serialisable')


def append_jsonl(record: RunRecord, path: Path) -> None:
    """Append one record as a JSON line (flushed and synced: it survives a crash)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    line = json.dumps(asdict(record), allow_nan=True, default=_plain)
    with path.open('a', encoding='utf-8') as fh:
        fh.write(line + '\n')
        fh.flush()
        os.fsync(fh.fileno())


def write_jsonl(records: Sequence[RunRecord], path: Path) -> None:
    """Replace ``path`` with these records, one JSON line each (atomically)."""
    tmp = path.with_name(path.name + '.tmp')
    with tmp.open('w', encoding='utf-8') as fh:
        for r in records:
            fh.write(json.dumps(asdict(r), allow_nan=True, default=_plain) + '\n')
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def read_jsonl(path: Path) -> list[RunRecord]:
    """Read the records of :func:`append_jsonl`; a torn last line (a crash) is dropped.

    A ``(case, run)`` that appears twice is kept once (its first record).

    Raises
    ------
    RunsError
        If a line other than the last is not a record, naming the file and line.
    """
    if not path.is_file():
        return []
    names = {f.name for f in fields(RunRecord)}
    lines = path.read_text(encoding='utf-8').splitlines()
    records: list[RunRecord] = []
    seen: set[tuple[str, int]] = set()
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
            if not isinstance(data, dict) or not {'case', 'run'} <= data.keys():
                raise ValueError('not a run record (no case/run)')
            unknown = set(data) - names
            if unknown:
                raise ValueError(f'unknown fields {sorted(unknown)}')
            data['progress'] = tuple(tuple(p) for p in data.get('progress', ()))
            record = RunRecord(**data)
            if record.key not in seen:       # a run recorded twice counts once (the first)
                seen.add(record.key)
                records.append(record)
        except (ValueError, TypeError) as err:
            if number == len(lines):      # interrupted while writing: rerun that job
                break
            raise RunsError(f'{path}: line {number} is not a run record ({err}); remove '
                            'it or start without --resume') from err
    return records

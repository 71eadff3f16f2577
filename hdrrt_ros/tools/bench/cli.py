"""The ``hdrrt_bench`` command line: run, resume or merge benchmark runs."""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import json
import os
from pathlib import Path
import sys
from typing import Any, Iterator, Sequence

from ...core.errors import HdrrtError
from ..runs import append_jsonl, read_jsonl, run_jobs, RunRecord, write_jsonl
from .cases import (BenchError, CASES, job_keys, LIKENESS_SCORING_MODEL, make_jobs,
                    resolve_file, sha256)
from .report import header, merge_runs, write_outputs
from .runner import run_case

__all__ = ['main']

_DESCRIPTION = 'Tables II and III of [1] on the assembly task: HD-RRT* against OMPL, with Q_P.'


def _settings(args: argparse.Namespace, scene_sha: str, cells_sha: str,
              likeness_sha: str) -> dict[str, Any]:
    """Return what a resumed run must share with the interrupted one."""
    return dict(seed0=args.seed0, budget_c=args.budget_c, budget_bk=args.budget_bk,
                iterations=args.iterations, scene_sha256=scene_sha, cells_sha256=cells_sha,
                likeness_model=args.likeness_model, likeness_model_sha256=likeness_sha)


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog='hdrrt_bench', description=_DESCRIPTION)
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
    ap.add_argument('--likeness-model', default=LIKENESS_SCORING_MODEL,
                    help='Q_L model every path is scored with (default: the held-out split '
                    'of the free movements; the likeness term of HD-RRT* uses the other)')
    ap.add_argument('--unpaired', action='store_true',
                    help='run an OMPL planner\'s raw and "+simplify" rows as separate '
                    'runs (default: one run per seed measures both)')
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
    """Entry point of the ``hdrrt_bench`` console script (alias ``hdrrt-bench``)."""
    args = _parser().parse_args(argv)
    try:
        return _main(args)
    except HdrrtError as err:
        print(f'hdrrt_bench: {err}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print('hdrrt_bench: interrupted; finished runs are in runs.jsonl, continue with '
              '--resume', file=sys.stderr)
        return 130


def _main(args: argparse.Namespace) -> int:
    cases = [c.strip() for c in args.cases.split(',') if c.strip()]
    scene, cells = resolve_file(args.scene, '--scene'), resolve_file(args.cells, '--cells')
    if args.merge:
        records, merged = merge_runs([Path(m) for m in args.merge], scene, cells,
                                     names=(args.scene, args.cells))
        order = {k: i for i, k in enumerate(CASES)}
        records.sort(key=lambda r: (order.get(r.case, len(order)), r.run))
        files = write_outputs(records, Path(args.out), merged)
        print(files['markdown'].read_text())
        print('written: ' + ', '.join(str(p) for p in files.values()))
        return 0
    likeness = resolve_file(args.likeness_model, '--likeness-model')
    settings = _settings(args, sha256(scene), sha256(cells), sha256(likeness))
    # paths as given: a Ray node resolves them in its own install and checks the hashes
    jobs = make_jobs(cases, args.runs, seed0=args.seed0, budget_c=args.budget_c,
                     budget_bk=args.budget_bk, iterations=args.iterations,
                     scene_file=args.scene, cells_file=args.cells,
                     scene_sha256=settings['scene_sha256'],
                     cells_sha256=settings['cells_sha256'], paired=not args.unpaired,
                     likeness_model_file=args.likeness_model,
                     likeness_model_sha256=settings['likeness_model_sha256'])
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
            raise BenchError(f'{path.parent}: another hdrrt_bench is writing there; wait for '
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
    todo = [j for j in jobs if not all(k in finished for k in job_keys(j))]
    redone = {k for j in todo for k in job_keys(j)}
    if any(r.key in redone for r in done):
        # half of a pair (say, from an --unpaired run): its job measures both again
        done = [r for r in done if r.key not in redone]
        write_jsonl(done, jsonl)
    backend = f'Ray ({args.ray})' if args.ray else f'{args.jobs or os.cpu_count()} processes'
    print(f'hdrrt_bench: {len(todo)} runs to do ({len(jobs) - len(todo)} already in '
          f'{jsonl}) on {backend}; scene sha256 {settings["scene_sha256"][:16]}…, cells '
          f'sha256 {settings["cells_sha256"][:16]}…', file=sys.stderr, flush=True)
    new = run_jobs(run_case, todo, processes=args.jobs, progress=not args.quiet,
                   on_record=lambda r: append_jsonl(r, jsonl), ray_address=args.ray)
    wanted = {k for j in jobs for k in job_keys(j)}
    records = [r for r in done if r.key in wanted] + new
    files = write_outputs(records, out, header(settings, scene, cells, len(records)))
    print(files['markdown'].read_text())
    print('written: ' + ', '.join(str(p) for p in files.values()))
    bad = [r for r in records if r.solved and not r.dense_valid]
    return 1 if bad else 0

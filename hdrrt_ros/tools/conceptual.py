"""The conceptual example of [1] (Sec. IV-C): Table I, Fig. 5 and a benchmark.

Usage (also as ``ros2 run hdrrt_ros hdrrt_conceptual …``)::

    hdrrt_conceptual demo                 # a few short runs, the figure, ~30 s
    hdrrt_conceptual table --runs 100     # Table I: 100 runs × 10 s, HD-RRT* and OMPL RRT*
    hdrrt_conceptual figure               # Fig. 5: V(q), demonstrations, tree, solution
    hdrrt_conceptual bench                # time to first solution and iterations/s vs OMPL RRT*

Every planning run happens in a fresh process (both cores used). Outputs go
to ``--out`` (default ``results/conceptual``): CSV, markdown and PNG files.
"""

from __future__ import annotations

import argparse
import math
import os
from pathlib import Path
import platform
import sys
import time
from typing import Any, Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..core.planners.base import PlanResult, Termination
from ..core.planners.hdrrt_star import HdrrtStar
from ..scenarios.loader import ConceptualScenario, find_config, load_conceptual
from .runs import (RunRecord, dense_path_valid, markdown_table, record_from_result, run_jobs,
                   summarise, write_csv)

__all__ = ['main']

HDRRT = 'HD-RRT*'
OMPL_RRTSTAR = 'RRTstar (OMPL)'

#: Table I of [1] (average of 100 runs, 10 s budget, 2.13 GHz PC).
PAPER_TABLE_I = {'time_to_first_solution_s': 0.26, 'joint_movement': 10.825,
                 'cost': 1.195, 'unit_cost': 0.111}


def _planner(case: str, scenario: ConceptualScenario):
    if case == HDRRT:
        return HdrrtStar(scenario.planner_params)
    if case == OMPL_RRTSTAR:
        from ..core.planners.ompl_baselines import OmplPlanner
        return OmplPlanner('RRTstar')
    raise ValueError(f'unknown case {case!r}; expected {HDRRT!r} or {OMPL_RRTSTAR!r}')


def solve_once(case: str, scenario: ConceptualScenario, seed: int,
               termination: Termination) -> PlanResult:
    """Plan once with ``case`` on the scenario."""
    problem = scenario.problem()
    return _planner(case, scenario).solve(problem, termination, seed=seed)


def _warm_up(scenario: ConceptualScenario) -> None:
    """Exercise the cost, field and scene code once before timing (no planner, no OMPL).

    A planner node is a long-lived process: timings should not include the
    first-call costs of a fresh interpreter. Nothing here touches a planner's
    random generator, so OMPL can still be seeded afterwards. No planner
    iterations are run to warm up (docs/design.md: they slow the runs after).
    """
    problem = scenario.problem()
    rng = np.random.default_rng(0)
    for _ in range(20):
        a = rng.uniform(problem.space.lower, problem.space.upper, (8, problem.space.dim))
        problem.cost.motions(a, a + rng.normal(scale=0.2, size=a.shape))
        problem.cost.motions(a[:1], a[1:2])
        problem.cost.field.gradient(a[0])


def run_job(job: dict[str, Any]) -> RunRecord:
    """Run one job in a fresh process and return its metrics (the pool worker)."""
    scenario = load_conceptual(job['scenario'])
    _warm_up(scenario)
    problem = scenario.problem()
    planner = _planner(job['case'], scenario)
    # the clock starts here: loading, warm-up and building the field are not planning
    term = Termination(time_limit_s=job['time_limit_s'],
                       max_iterations=job.get('max_iterations'),
                       stop_at_first_solution=job.get('stop_at_first_solution', False))
    result = planner.solve(problem, term, seed=job['seed'])
    dense = False
    if result.solved:
        dense = dense_path_valid(result.path, scenario.problem().cost.states_valid)
    return record_from_result(job['case'], job['run'], result, dense)


def _header(scenario: ConceptualScenario, what: str) -> str:
    return (f'# {what}\n\nScene `{scenario.path.name}` sha256 `{scenario.sha256}`; '
            f'machine: {platform.processor() or platform.machine()}, '
            f'{os.cpu_count()} cores, Python {platform.python_version()}; '
            f'{time.strftime("%Y-%m-%d %H:%M:%S")}\n')


def _jobs(scenario_path: Path, cases: Sequence[str], runs: int, time_limit_s: float,
          seed0: int, **extra: Any) -> list[dict[str, Any]]:
    return [dict(case=c, run=i, seed=seed0 + i, scenario=str(scenario_path),
                 time_limit_s=time_limit_s, **extra)
            for c in cases for i in range(runs)]


def _paper_row() -> list[str]:
    p = PAPER_TABLE_I
    return [f'{HDRRT} (paper, Table I)', '100', '100 %', f'{p["time_to_first_solution_s"]}',
            '10', 'n/a', f'{p["joint_movement"]} (Σ joint movement)', f'{p["cost"]}',
            f'{p["unit_cost"]}', 'n/a', 'n/a']


def cmd_table(args: argparse.Namespace) -> int:
    """Reproduce Table I: N runs per planner with a time budget each."""
    scenario = load_conceptual(args.scenario)
    cases = [HDRRT] + ([] if args.no_ompl else [OMPL_RRTSTAR])
    jobs = _jobs(scenario.path, cases, args.runs, args.time_limit, args.seed0)
    print(f'Table I: {len(jobs)} runs of {args.time_limit:g} s on {args.jobs or os.cpu_count()} '
          f'processes (scene sha256 {scenario.sha256[:16]}…)', flush=True)
    records = run_jobs(run_job, jobs, processes=args.jobs, progress=not args.quiet)
    out = Path(args.out)
    write_csv(records, out / 'table1.csv')
    table = markdown_table(records, [_paper_row()])
    md = (_header(scenario, 'Table I: conceptual example') + '\n' + table + '\n\n'
          'Cells: mean ± std (median) over the successful runs. L = Σ‖Δq‖₂, '
          'Σ joint movement = Σ‖Δq‖₁ (the paper\'s length). Paths are raw tree paths '
          '(no smoothing). Every path was re-checked for collisions at 0.01 rad: '
          f'{sum(r.dense_valid for r in records if r.solved)}/'
          f'{sum(r.solved for r in records)} passed.\n')
    (out / 'table1.md').write_text(md)
    print(md)
    print(f'written: {out / "table1.md"}, {out / "table1.csv"}')
    return 0 if all(r.dense_valid for r in records if r.solved) else 1


def cmd_bench(args: argparse.Namespace) -> int:
    """Measure median time to first solution and iterations/s, HD-RRT* vs OMPL RRT*."""
    scenario = load_conceptual(args.scenario)
    cases = [HDRRT, OMPL_RRTSTAR]
    first = run_jobs(run_job, _jobs(scenario.path, cases, args.runs, args.time_limit,
                                    args.seed0, stop_at_first_solution=True),
                     processes=args.jobs, progress=not args.quiet)
    rate = run_jobs(run_job, _jobs(scenario.path, cases, args.rate_runs, args.rate_time,
                                   args.seed0 + 10_000),
                    processes=args.jobs, progress=not args.quiet)
    s_first = summarise(first)
    rows = {}
    for c in cases:
        tfs = s_first[c]['time_to_first_solution_s']['median']
        its = [r.iterations / r.planning_time_s for r in rate if r.case == c
               and r.planning_time_s > 0 and r.iterations > 0]
        rows[c] = (tfs, float(np.median(its)) if its else math.nan,
                   s_first[c]['success'])
    lines = [_header(scenario, 'Benchmark: conceptual example'),
             f'{args.runs} first-solution runs (budget {args.time_limit:g} s) and '
             f'{args.rate_runs} runs of {args.rate_time:g} s per planner, each in a fresh '
             'process, same validity checker (joint limits + analytic scene) for both.\n',
             '| Planner | Median time to first solution [s] | Iterations/s (median) | '
             'Success |', '|---|---|---|---|']
    for c, (tfs, its, succ) in rows.items():
        lines.append(f'| {c} | {tfs:.3f} | {its:.0f} | {100 * succ:.0f} % |')
    h, o = rows[HDRRT], rows[OMPL_RRTSTAR]
    lines.append('')
    lines.append(f'Ratios (HD-RRT* / OMPL RRT*, same run): time to first solution '
                 f'{h[0] / o[0]:.2f}, iterations/s {h[1] / o[1]:.3f}.')
    lines.append(f'Bar (the paper, Table I): median time to first solution ≤ 0.26 s: '
                 f'{"met" if h[0] <= 0.26 else "NOT met"} ({h[0]:.3f} s).')
    md = '\n'.join(lines) + '\n'
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(first + rate, out / 'bench.csv')
    (out / 'bench.md').write_text(md)
    print(md)
    return 0


def cmd_figure(args: argparse.Namespace) -> int:
    """Draw Fig. 5 of [1]: V(q) over C, the demonstrations, the tree and the solution."""
    from .figures import conceptual_figure
    scenario = load_conceptual(args.scenario)
    result = solve_once(HDRRT, scenario, args.seed, Termination(time_limit_s=args.time_limit))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    png = conceptual_figure(scenario, result, out / 'fig5_conceptual.png')
    print(f'{result.status.name}: cost {result.cost:.4f}, {result.iterations} iterations; '
          f'figure written to {png}')
    return 0 if result.solved else 1


def cmd_demo(args: argparse.Namespace) -> int:
    """Run a short version of Table I and draw the figure."""
    table_args = argparse.Namespace(scenario=args.scenario, runs=args.runs,
                                    time_limit=args.time_limit, jobs=args.jobs,
                                    seed0=args.seed0, out=args.out, no_ompl=False,
                                    quiet=True)
    rc = cmd_table(table_args)
    fig_args = argparse.Namespace(scenario=args.scenario, seed=args.seed0,
                                  time_limit=args.time_limit, out=args.out)
    rc = max(rc, cmd_figure(fig_args))
    print('\nThis was a short run. The full Table I (100 runs × 10 s per planner, '
          '~20 min on 2 cores):\n  conceptual table --runs 100 --time-limit 10\n'
          'Benchmark against OMPL RRT*:  conceptual bench')
    return rc


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog='hdrrt_conceptual', description=__doc__.split('\n\n')[0])
    sub = ap.add_subparsers(dest='command', required=True)

    def common(p: argparse.ArgumentParser, runs: int, time_limit: float) -> None:
        p.add_argument('--scenario', default=None,
                       help='scenario YAML (default: the shipped conceptual_example.yaml)')
        p.add_argument('--runs', type=int, default=runs, help='runs per planner')
        p.add_argument('--time-limit', type=float, default=time_limit,
                       help='budget per run [s]')
        p.add_argument('--jobs', type=int, default=None,
                       help='parallel processes (default: all cores; bench: 1)')
        p.add_argument('--seed0', type=int, default=1,
                       help='seed of run 0 (run i: seed0 + i; OMPL needs seeds >= 1)')
        p.add_argument('--out', default='results/conceptual', help='output folder')

    p = sub.add_parser('table', help='reproduce Table I')
    common(p, 100, 10.0)
    p.add_argument('--no-ompl', action='store_true', help='skip the OMPL RRT* rows')
    p.add_argument('--quiet', action='store_true', help='no per-run progress lines')
    p.set_defaults(func=cmd_table)
    p = sub.add_parser('bench', help='time to first solution and iterations/s vs OMPL')
    common(p, 30, 10.0)
    p.set_defaults(jobs=1)   # timings: no neighbour process competing for the caches
    p.add_argument('--rate-runs', type=int, default=4, help='fixed-time runs for iterations/s')
    p.add_argument('--rate-time', type=float, default=3.0, help='length of those runs [s]')
    p.add_argument('--quiet', action='store_true', help='no per-run progress lines')
    p.set_defaults(func=cmd_bench)
    p = sub.add_parser('figure', help='Fig. 5: field, demonstrations, tree, solution')
    p.add_argument('--scenario', default=None)
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--time-limit', type=float, default=10.0)
    p.add_argument('--out', default='results/conceptual')
    p.set_defaults(func=cmd_figure)
    p = sub.add_parser('demo', help='a short Table I and the figure')
    common(p, 4, 3.0)
    p.set_defaults(func=cmd_demo)
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_conceptual`` console script."""
    args = _parser().parse_args(argv)
    if getattr(args, 'scenario', None) is None:
        args.scenario = str(find_config('conceptual_example.yaml'))
    try:
        return args.func(args)
    except HdrrtError as err:
        print(f'conceptual: {err}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == '__main__':
    sys.exit(main())

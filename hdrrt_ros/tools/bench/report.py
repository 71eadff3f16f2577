"""The benchmark's outputs: CSVs, the Tables II/III markdown, the anytime summary and plots.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
import json
import math
import os
from pathlib import Path
import platform
import time
from typing import Any, Sequence

import numpy as np

from ...core.likeness import DEFAULT_STEP
from ...pipeline.config import PLANNER_HDRRT_STAR
from ..runs import markdown_table, read_jsonl, RunRecord, summarise, write_csv
from .cases import BenchError, CASES, DENSE_STEP, sha256

__all__ = ['AnytimeSummary', 'PAPER', 'anytime_summary', 'header', 'merge_runs',
           'write_outputs']

_TABLE_COLUMNS = [
    ('planning_time_s', 'Used time [s]', 2),
    ('time_to_first_solution_s', 'Time first solution [s]', 3),
    ('path_length', 'L [rad]', 3),
    ('joint_movement', 'Σ|Δq| [rad]', 3),
    ('cost', 'Total cost c_P', 3),
    ('unit_cost', 'Unit cost ĉ_P', 3),
    ('tree_growing_success', 'Tree growing success', 3),
    ('human_likeness', 'Q_P', 3),
    ('local_likeness', 'Q_L', 3),
    ('trajectory_duration', 'T [s]', 2),
    ('time_stretch', 'Slow-down k', 2),
    ('speed_profile_correlation', 'ρ(σ, demos)', 3),
    ('peak_to_mean_speed', 'Peak/mean ‖q̇‖', 2),
    ('dimensionless_jerk', 'Dimensionless jerk', 0),
    ('duration_per_length', 'T/L [s/rad]', 3),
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


def header(settings: dict[str, Any], scene: Path, cells: Path, jobs: int) -> str:
    """Return the header of ``tables.md``: files, budgets, seeds and the machine."""
    it = settings['iterations']
    budget = (f'{it} iterations per run' if it else
              f'budgets {settings["budget_c"]:g} s in C, {settings["budget_bk"]:g} s in B_k')
    likeness = (f'; Q_L model `{settings["likeness_model"]}` sha256 '
                f'`{settings["likeness_model_sha256"]}`' if settings.get('likeness_model')
                else '')
    return (f'# Tables II/III of [1]: assembly task\n\n'
            f'Scene `{scene}` sha256 `{settings["scene_sha256"]}`; cells `{cells}` sha256 '
            f'`{settings["cells_sha256"]}`{likeness}; {budget}; seeds {settings["seed0"]}, '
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
    want = {'scene_sha256': sha256(scene), 'cells_sha256': sha256(cells)}
    records: list[RunRecord] = []
    owner: dict[str, Path] = {}
    lines = []
    likeness: dict[str, Path] = {}
    for folder in folders:
        folder = Path(folder)
        jsonl, meta = folder / 'runs.jsonl', folder / 'settings.json'
        if not jsonl.is_file() or not meta.is_file():
            raise BenchError(f'{folder}: expected runs.jsonl and settings.json of an '
                             'hdrrt_bench --out folder')
        settings = json.loads(meta.read_text())
        for key, sha in want.items():
            if settings.get(key) != sha:
                raise BenchError(f'{meta}: {key} {str(settings.get(key))[:16]}…, but the '
                                 f'current file has {sha[:16]}…: merge runs of one scene '
                                 'and one cells file')
        if settings.get('likeness_model_sha256'):
            likeness[settings['likeness_model_sha256']] = folder
            if len(likeness) > 1:
                raise BenchError(f'{meta}: Q_L scored with another model '
                                 f'({settings.get("likeness_model")}) than '
                                 f'{next(iter(likeness.values()))}: merge runs scored with one '
                                 'Q_L model')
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
        model = (f'; Q_L model `{settings["likeness_model"]}` sha256 '
                 f'`{settings["likeness_model_sha256"][:16]}…`'
                 if settings.get('likeness_model') else '')
        lines.append(f'- `{folder}`: ' + ', '.join(f'{c} ×{n}' for c, n in runs.items())
                     + f'; {budget}; seeds from {settings["seed0"]}{model}')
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
    length), not Eq. (1); so are the "+ likeness" rows (their progress is the
    tree's cost with the likeness term; the path they return is the smoothed one).
    """
    out = []
    for case in dict.fromkeys(r.case for r in records):
        if case not in CASES or CASES[case].planner_id != PLANNER_HDRRT_STAR \
                or CASES[case].likeness_weight > 0:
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
          f'free-movement cells, δ_Q = {DEFAULT_STEP} rad. Paths are raw planner paths '
          'unless "+ simplify". Dense re-check at '
          f'{DENSE_STEP} rad: {sum(r.dense_valid for r in dense)}/{len(dense)} paths passed. '
          'For f), Iterations = candidates q_m examined (:func:`artificial_path`). '
          'Trajectories: TOPP-RA (time_optimal) except "+ human timing" '
          '(hdrrt_ros.core.human_timing); ρ(σ, demos) correlates the normalised joint-speed '
          'profile with the demonstrations\' mean, T/L is to be compared with the '
          'demonstrations\' range (config/timing/human_timing.yaml), k > 1 is the uniform '
          'slow-down where a limit bound.\n'
          + _anytime_markdown(anytime_summary(records))
          + (f'\nThe paper (Tables II and III, 2.13 GHz PC):\n\n{paper}\n' if paper else ''))
    files['markdown'].write_text(md)
    _box_plot(records, 'human_likeness', 'Q_P (Eq. 13)', files['box_qp'])
    _box_plot(records, 'time_to_first_solution_s', 'time to first solution [s]',
              files['box_first'])
    _cost_plot(records, files['cost_over_time'])
    return files

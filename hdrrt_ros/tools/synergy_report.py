r"""Synergies of the real data: B_k of the demonstrations and the free-movement cells.

* Zero-order synergies of the task demonstrations: k for 95 % of the variance
  and the accumulated-variance curve (Fig. 1, bottom right, of [1]).
* First-order cells from the mapped free movements (Sec. V-A): the number the
  data supports at ≥ 10·m samples per cell, how Q_P of the task trials changes
  with the cell count, and the fraction of each task trial inside the
  free-movement box B(⁰S_G). The cells are saved for the evaluator.

Usage::

    hdrrt_synergy_report --demonstrations bags/demonstrations --free bags/mapped \
        --tasks bags/mapped --out results/synergies --cells config/cells/free_movements.npz
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path
import sys
from typing import Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..core.likeness import human_likeness
from ..core.synergies import (CellParams, SynergyCells, ZeroOrderSynergies,
                              finite_difference_velocities)
from ..io.demonstrations import Trial, load_trials

__all__ = ['CELL_COUNT_ROWS', 'main', 'fit_free_movement_cells']

#: Rows of the cell-count table: (max depth or None for the default, min samples per
#: dim, split angle [deg]). The first row is one cell: the tree is not split.
CELL_COUNT_ROWS = ((0, 10, 40.0), (None, 80, 40.0), (None, 40, 40.0), (None, 20, 40.0),
                   (None, 10, 40.0), (None, 10, 20.0), (None, 5, 20.0))


def fit_free_movement_cells(trials: Sequence[Trial],
                            params: CellParams | None = None) -> SynergyCells:
    """Fit first-order cells to free-movement trials (velocities per trial, then pooled)."""
    q = np.vstack([t.q for t in trials])
    v = np.vstack([finite_difference_velocities(t.q, t.times) for t in trials])
    return SynergyCells(params).fit(q, v)


def _variance_plot(zo: ZeroOrderSynergies, path: Path) -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    cum = np.cumsum(zo.explained_variance_ratio_)
    fig, ax = plt.subplots(figsize=(5, 3.4))
    ax.bar(np.arange(1, cum.size + 1), 100 * zo.explained_variance_ratio_, color='0.7',
           label='per synergy')
    ax.plot(np.arange(1, cum.size + 1), 100 * cum, 'o-', color='tab:blue', label='accumulated')
    ax.axhline(95, color='tab:red', ls='--', lw=1, label='95 %')
    ax.set_xlabel('zero-order synergies')
    ax.set_ylabel('variance [%]')
    ax.set_title(f'Task demonstrations: k = {zo.n_components_} for 95 %')
    ax.set_xticks(np.arange(1, cum.size + 1))
    ax.legend(loc='center right')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_synergy_report`` console script."""
    ap = argparse.ArgumentParser(prog='hdrrt_synergy_report', description=__doc__.split('\n\n')[0])
    ap.add_argument('--demonstrations', type=Path, default=Path('bags/demonstrations'),
                    help='folder of the task demonstration bags')
    ap.add_argument('--free', type=Path, default=Path('bags/mapped'),
                    help='folder of mapped bags; those with role "free" are used')
    ap.add_argument('--tasks', type=Path, default=Path('bags/mapped'),
                    help='folder of mapped bags; those with a task_* or extra_* role are scored')
    ap.add_argument('--out', type=Path, default=Path('results/synergies'))
    ap.add_argument('--cells', type=Path, default=None,
                    help='also save the default cells to this .npz file')
    args = ap.parse_args(argv)
    try:
        demos = load_trials(args.demonstrations)
        free = load_trials(args.free, roles=['free'])
        tasks = load_trials(args.tasks, roles=['task_*', 'extra_*'])
        if not demos or not free:
            raise HdrrtError(f'need demonstrations ({len(demos)} in {args.demonstrations}) '
                             f'and free movements ({len(free)} in {args.free})')
        args.out.mkdir(parents=True, exist_ok=True)
        lines = ['# Synergies of the real data', '']
        zo = ZeroOrderSynergies().fit(np.vstack([d.q for d in demos]))
        cum = np.cumsum(zo.explained_variance_ratio_)
        _variance_plot(zo, args.out / 'accumulated_variance.png')
        lines += [f'Task demonstrations: {len(demos)} trials, '
                  f'{sum(len(d.q) for d in demos)} samples. k = {zo.n_components_} '
                  'zero-order synergies hold 95 % of the variance.', '',
                  '| synergies | ' + ' | '.join(str(i + 1) for i in range(cum.size)) + ' |',
                  '|---|' + '---|' * cum.size,
                  '| accumulated variance [%] | '
                  + ' | '.join(f'{100 * c:.1f}' for c in cum) + ' |', '']
        cells = fit_free_movement_cells(free)
        n_free = sum(len(t.q) for t in free)
        lines += [f'Free movements: {len(free)} trials, {n_free} samples; default cells '
                  f'({dataclasses.asdict(cells.params)}): **{cells.n_cells_} cells** '
                  f'(the paper: 64).', '']
        if args.cells is not None:
            args.cells.parent.mkdir(parents=True, exist_ok=True)
            cells.save(args.cells)
            lines += [f'Saved to `{args.cells}`.', '']
        lines += ['Fraction of each task trial inside the free-movement box B(⁰S_G), and its '
                  'Q_P against the default cells:', '',
                  '| trial | role | samples | inside box | Q_P |', '|---|---|---|---|---|']
        for t in tasks:
            inside = float(np.mean(cells.zero_order_.in_box(t.q)))
            lines.append(f'| {t.name} | {t.role} | {len(t.q)} | {100 * inside:.1f} % | '
                         f'{human_likeness(t.q, cells):.3f} |')
        lines += ['', 'Q_P of the task trials against the cell count (tree depth, min '
                  'samples per cell and split angle varied; everything else default; depth 0 '
                  'is the single cell B(⁰S_G)):', '',
                  '| max depth | min samples per dim | split angle [deg] | cells | mean Q_P of '
                  'the task trials |', '|---|---|---|---|---|']
        for depth, per_dim, angle in CELL_COUNT_ROWS:
            p = dataclasses.replace(cells.params, min_samples_per_dim=per_dim,
                                    split_angle_deg=angle,
                                    max_depth=cells.params.max_depth if depth is None else depth)
            try:
                c = fit_free_movement_cells(free, p)
            except HdrrtError as err:
                lines.append(f'| {p.max_depth} | {per_dim} | {angle:g} | – | {err} |')
                continue
            qp = np.mean([human_likeness(t.q, c) for t in tasks]) if tasks else float('nan')
            lines.append(f'| {p.max_depth} | {per_dim} | {angle:g} | {c.n_cells_} | {qp:.3f} |')
        md = '\n'.join(lines) + '\n'
        (args.out / 'synergies.md').write_text(md)
        print(md)
    except (HdrrtError, OSError) as err:
        print(f'synergy_report: {err}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())

r"""Synergies of the real data: B_k of the demonstrations and the operator's cells.

* Zero-order synergies of the task demonstrations: k for 95 % of the variance
  and the accumulated-variance curve (Fig. 1, bottom right, of [1]).
* First-order cells from the mapped free movements of ONE operator (Sec. V-A:
  the paper takes them from the operator who demonstrates the task): by
  default subject 62, the task operator (62_22 and the ``free_same_subject``
  trials); ``--operator 79`` for the second operator. The report gives the
  cell count the data supports at ≥ 10·m samples per cell and the one the
  decomposition finds, and saves the cells for the evaluator.
* The demonstrations against the cells: the approach phases' durations,
  start/end speed ratios (rest to rest) and the agreement of their speed
  profiles, the share of their samples inside B(⁰S_G) (the box exactly as in
  [1]) and their Q_P; the whole task trials; uniform-random paths in the joint
  limits (the floor of Q_P); Q_P against the cell count.

Usage::

    hdrrt_synergy_report --demonstrations bags/demonstrations --free bags/mapped \
        --tasks bags/mapped --out docs/synergies --cells config/cells/free_movements.npz
    hdrrt_synergy_report --operator 79 --out docs/synergies/operator_79 \
        --cells config/cells/free_movements_79.npz
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path
import sys
from typing import Sequence

import numpy as np
import yaml

from ..capture.approach import edge_speed_ratios, joint_speed
from ..core.errors import HdrrtError
from ..core.likeness import evaluate_likeness, human_likeness
from ..core.synergies import (CellParams, SynergyCells, ZeroOrderSynergies,
                              finite_difference_velocities)
from ..io.demonstrations import Trial, load_trials
from ..robot.model import DualArmRobot

__all__ = ['CELL_COUNT_ROWS', 'main', 'fit_free_movement_cells', 'FREE_ROLES', 'operator_of',
           'operator_free_movements', 'profile_agreement', 'random_path_scores',
           'widest_rest_cuts']

#: Roles of the free movements in the mapped bags (data/mocap/manifest.csv).
FREE_ROLES = ('free', 'free_same_subject')
#: δ_Q of Eq. (13) [rad].
LIKENESS_STEP = 0.01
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


def operator_of(trial: Trial) -> str | None:
    """Return the operator (subject) of a mapped trial, from the calibration it carries."""
    text = trial.custom.get('hdrrt_ros/calibration')
    try:
        data = yaml.safe_load(text) if text else None
    except yaml.YAMLError:
        return None
    subject = data.get('subject') if isinstance(data, dict) else None
    return None if subject is None else str(subject)


def operator_free_movements(folder: Path, operator: str) -> list[Trial]:
    """Return the free movements (:data:`FREE_ROLES`) of one operator among the bags of ``folder``.

    The operator is the subject of the calibration each mapped bag carries
    (:func:`operator_of`).
    """
    return [t for t in load_trials(folder, roles=list(FREE_ROLES)) if operator_of(t) == operator]


def profile_agreement(trials: Sequence[Trial], n_points: int = 101) -> list[float]:
    """Return, per trial, the correlation of its speed profile with the others' mean.

    The profile is the joint speed (:func:`~hdrrt_ros.capture.approach.joint_speed`)
    over its peak against normalised time, resampled at ``n_points``; the
    correlation is Pearson's, leave one out.
    """
    x = np.linspace(0.0, 1.0, n_points)
    profiles = []
    for t in trials:
        s = joint_speed(t.q, t.times)
        profiles.append(np.interp(x, np.linspace(0.0, 1.0, len(s)), s / s.max()))
    p = np.array(profiles)
    return [float(np.corrcoef(p[i], np.delete(p, i, axis=0).mean(axis=0))[0, 1])
            for i in range(len(p))]


def random_path_scores(cells: SynergyCells, lower: np.ndarray, upper: np.ndarray, *,
                       n_paths: int = 200, n_waypoints: int = 5, seed: int = 0) -> np.ndarray:
    """Return Q_P of uniform-random paths in the joint limits (``n_paths``,).

    Each path joins ``n_waypoints`` configurations drawn uniformly within
    [lower, upper] by straight segments (``np.random.default_rng(seed)``).
    """
    rng = np.random.default_rng(seed)
    return np.array([evaluate_likeness(rng.uniform(lower, upper, size=(n_waypoints, len(lower))),
                                       cells, step=LIKENESS_STEP).q_p for _ in range(n_paths)])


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


def widest_rest_cuts(q: np.ndarray, times: np.ndarray, reach: Sequence[int], *,
                     edge_fraction: float = 0.05, step: int = 2) -> dict[str, tuple]:
    """Search every cut [a, b] of a whole trial for the phase closest to rest at both ends.

    With s the trial's :func:`~hdrrt_ros.capture.approach.joint_speed`, k its
    peak within the reach [a₀, b₀] and, for a phase [a, b] with a ≤ k < b,
    b ≥ b₀ (every ``step``-th sample), w = round(``edge_fraction`` (b − a + 1)):
    r_start = mean s[a, a + w) / max s[a..b], r_end = mean s(b − w, b] / max s[a..b]
    (the trial's s, so near the phase's ends this is the measure of
    :func:`~hdrrt_ros.capture.approach.edge_speed_ratios` up to its edge
    effects). How far the cut can move before a phase reaches rest.

    Returns
    -------
    dict
        ``'start'``: (best r_start, a, b); ``'end'``: (best r_end, a, b);
        ``'both'``: (best max(r_start, r_end), a, b).
    """
    s = joint_speed(q, times)
    a0, b0 = (int(v) for v in reach)
    k = a0 + int(np.argmax(s[a0:b0 + 1]))
    c = np.concatenate([[0.0], np.cumsum(s)])
    best = {'start': (np.inf, 0, 0), 'end': (np.inf, 0, 0), 'both': (np.inf, 0, 0)}
    ends = np.arange(max(b0, k + 1), len(s), step)
    for a in range(0, k + 1, step):
        peak = np.maximum.accumulate(s[a:])[ends - a]
        w = np.maximum(1, np.round(edge_fraction * (ends - a + 1)).astype(int))
        ok = a + w <= k
        if not np.any(ok):
            continue
        e, w, peak = ends[ok], w[ok], peak[ok]
        r_start = (c[a + w] - c[a]) / w / peak
        r_end = (c[e + 1] - c[e + 1 - w]) / w / peak
        for key, r in (('start', r_start), ('end', r_end), ('both', np.maximum(r_start, r_end))):
            i = int(np.argmin(r))
            if r[i] < best[key][0]:
                best[key] = (float(r[i]), a, int(e[i]))
    return best


def _widest_cut_section(demos: Sequence[Trial], whole: dict[str, Trial],
                        cells: SynergyCells) -> list[str]:
    lines = ['## How far the cut can move', '',
             'Every cut [a, b] of the whole trial with the onset before the reach\'s speed peak '
             'and the offset after the wrists arrive (`widest_rest_cuts`, every 2nd sample; '
             'edge windows of 5 % of the cut phase, ratios to its peak): the lowest start ratio, '
             'the lowest end ratio and the cut with the lowest larger ratio, with how far its '
             'offset lies after the wrists arrive and its share inside B(⁰S_G).', '',
             '| demonstration | trial [s] | lowest start | lowest end | best cut: start / end | '
             'its duration [s] | offset after the wrists arrive [s] | inside B(⁰S_G) |',
             '|---' * 8 + '|']
    for t in demos:
        try:
            source = yaml.safe_load(t.custom.get('hdrrt_ros/source', '')) or {}
            trial = whole[str(t.custom.get('hdrrt_ros/raw_bag'))]
            reach = [int(v) for v in source['reach_samples']]
        except (KeyError, TypeError, ValueError, yaml.YAMLError):
            lines.append(f'| {t.name} | – | – | – | no whole-trial bag or reach in its metadata '
                         '| – | – | – |')
            continue
        best = widest_rest_cuts(trial.q, trial.times, reach)
        _, a, b = best['both']
        start, end = edge_speed_ratios(trial.q[a:b + 1], trial.times[a:b + 1])
        dt = float(np.median(np.diff(trial.times)))
        inside = cells.zero_order_.in_box(trial.q[a:b + 1]).mean()
        lines.append(f'| {t.name} | {trial.times[-1] - trial.times[0]:.1f} | '
                     f'{100 * best["start"][0]:.1f} % | {100 * best["end"][0]:.1f} % | '
                     f'{100 * start:.1f} % / {100 * end:.1f} % | {(b - a + 1) * dt:.2f} | '
                     f'{(b - reach[1]) * dt:+.1f} | {100 * inside:.0f} % |')
    return lines + ['']


def _approach_section(demos: Sequence[Trial], cells: SynergyCells, floor: float) -> list[str]:
    lines = ['## The approach phases (the demonstrations)', '',
             'Cut rest to rest (`map_bag --approach`, `capture.approach.segment_rest_to_rest`). '
             'Start/end: mean joint speed ‖q̇‖ of the 12 joints (9-sample moving mean) over '
             'the first/last 5 % of the phase over its peak; the bar is 10 %. Inside: share '
             'of the samples in B(⁰S_G) of the cells, the box exactly as in [1]. Q_P: Eq. (13) '
             f'of [1], δ_Q = {LIKENESS_STEP} rad; the floor is the 90th percentile of '
             f'uniform-random paths in the joint limits ({floor:.3f}).', '',
             '| demonstration | samples | duration [s] | start | end | rest at start/end '
             '| profile agreement | inside B(⁰S_G) | Q_P |', '|---' * 9 + '|']
    agreement = profile_agreement(demos) if len(demos) > 2 else [float('nan')] * len(demos)
    inside_all = []
    for t, r in zip(demos, agreement):
        start, end = edge_speed_ratios(t.q, t.times)
        inside = cells.zero_order_.in_box(t.q)
        inside_all.append(inside)
        try:
            rest = yaml.safe_load(t.custom.get('hdrrt_ros/source', '')).get('rest_to_rest', {})
        except (AttributeError, yaml.YAMLError):
            rest = {}
        flags = '/'.join('yes' if rest.get(k) else 'no'
                         for k in ('rest_at_start', 'rest_at_end'))
        q_p = evaluate_likeness(t.q, cells, step=LIKENESS_STEP).q_p
        lines.append(f'| {t.name} | {len(t.q)} | {t.times[-1] - t.times[0]:.2f} | '
                     f'{100 * start:.1f} % | {100 * end:.1f} % | {flags} | {r:.2f} | '
                     f'{100 * inside.mean():.1f} % | {q_p:.3f} |')
    pooled = np.concatenate(inside_all)
    lines += ['', f'All {len(demos)} phases: **{100 * pooled.mean():.1f} %** of their '
              f'{pooled.size} samples inside B(⁰S_G). Profile agreement: leave-one-out '
              'correlation of each normalised speed profile with the mean of the others.', '']
    return lines


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_synergy_report`` console script."""
    ap = argparse.ArgumentParser(prog='hdrrt_synergy_report', description=__doc__.split('\n\n')[0])
    ap.add_argument('--demonstrations', type=Path, default=Path('bags/demonstrations'),
                    help='folder of the task demonstration bags')
    ap.add_argument('--free', type=Path, default=Path('bags/mapped'),
                    help='folder of mapped bags; the operator\'s free movements are used '
                         f'(roles {", ".join(FREE_ROLES)})')
    ap.add_argument('--operator', default='62',
                    help='operator whose free movements give the cells (default: 62, the '
                         'task operator)')
    ap.add_argument('--tasks', type=Path, default=Path('bags/mapped'),
                    help='folder of mapped bags; those with a task_* or extra_* role are scored')
    ap.add_argument('--out', type=Path, default=Path('results/synergies'))
    ap.add_argument('--cells', type=Path, default=None,
                    help='also save the cells to this .npz file')
    args = ap.parse_args(argv)
    try:
        demos = load_trials(args.demonstrations)
        free = operator_free_movements(args.free, args.operator)
        tasks = load_trials(args.tasks, roles=['task_*', 'extra_*'])
        if not demos or not free:
            raise HdrrtError(f'need demonstrations ({len(demos)} in {args.demonstrations}) '
                             f'and free movements of operator {args.operator} ({len(free)} in '
                             f'{args.free})')
        args.out.mkdir(parents=True, exist_ok=True)
        lines = [f'# Synergies of the real data: operator {args.operator}', '']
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
        m = cells.n_joints
        q_all = np.vstack([t.q for t in free])
        v_all = np.vstack([finite_difference_velocities(t.q, t.times) for t in free])
        usable = int(np.count_nonzero(cells.zero_order_.in_box(q_all)
                                      & (np.linalg.norm(v_all, axis=1) > cells.params.min_speed)))
        supported = usable // (10 * m)
        lines += [f'Free movements of operator {args.operator}: {len(free)} trials '
                  f'({", ".join(t.name for t in free)}), {n_free} samples, {usable} of them '
                  f'moving inside B(⁰S_G). At ≥ 10·m = {10 * m} samples per cell the data '
                  f'supports at most **{supported} cells**; the decomposition with the default '
                  f'cell parameters ({dataclasses.asdict(cells.params)}) finds '
                  f'**{cells.n_cells_} cells** (the paper: 64).', '']
        if args.cells is not None:
            args.cells.parent.mkdir(parents=True, exist_ok=True)
            cells.save(args.cells)
            lines += [f'Saved to `{args.cells}`.', '']
        robot = DualArmRobot()
        random_qp = random_path_scores(cells, robot.lower, robot.upper)
        floor = float(np.percentile(random_qp, 90))
        lines += _approach_section(demos, cells, floor)
        lines += _widest_cut_section(demos, {t.name: t for t in tasks}, cells)
        lines += [f'Uniform-random paths in the joint limits ({len(random_qp)} paths of 4 '
                  'straight segments through uniform configurations, seed 0): Q_P median '
                  f'{np.median(random_qp):.3f}, 90th percentile {floor:.3f}, max '
                  f'{random_qp.max():.3f} ({np.count_nonzero(random_qp > 0)} of '
                  f'{len(random_qp)} above 0).', '']
        lines += ['Fraction of each task trial inside the free-movement box B(⁰S_G), and its '
                  'Q_P against the cells:', '',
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

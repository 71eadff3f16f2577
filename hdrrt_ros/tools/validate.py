r"""Validate the human-likeness indices on held-out human motion (``hdrrt_validate``).

Both indices are scored: the paper's Q_P (Eq. 13 of [1], :mod:`hdrrt_ros.core.likeness`)
and the local index Q_L (:mod:`hdrrt_ros.core.likeness_model`). Protocol:

1. **Free movements, leave one trial out.** For every free-movement trial of
   the operator, the cells (:class:`~hdrrt_ros.core.synergies.SynergyCells`,
   default :class:`~hdrrt_ros.core.synergies.CellParams`) and the Q_L model
   are fitted on the other trials; windows of ``--window`` seconds (1 s and
   2 s) of the held-out trial are scored, at a stride that gives at least
   ``--min-windows`` windows per length over all folds. Against every window,
   length-matched random paths of the same fold: (a) ``uniform_box``, a
   polyline through points drawn uniformly in B(⁰S_G) (⁰S coordinates),
   starting at one; (b) ``random_walk``, isotropic steps of ``--walk-step``
   rad from the window's first sample (its projection into the box), steps
   that would leave B(⁰S_G) redrawn. Scores of all folds are pooled.
2. **Approach phases, leave one demonstration out.** Cells and model are
   fitted on all free movements (the demonstrations are never in them). For
   every demonstration, the planners get the other demonstrations (the field
   of HD-RRT* and the task region) and plan from its first to its last
   sample in C: (c) OMPL ``RRT`` and ``RRTConnect`` (raw paths), (d) HD-RRT*
   at the task's parameters with an iteration budget (``--iterations``).
3. **ROC AUC** of human against each family, for both indices (ties count
   ½: the Mann–Whitney statistic), and the distribution of the approach
   phases' scores.

Writes ``<out>/likeness_validation.md`` and ``<out>/likeness_validation.csv``
(one row per scored path). ``--save-model`` also stores the Q_L model fitted
on all free movements (next to the cells by convention:
``config/cells/<cells stem>_likeness.npz``).

Usage::

    hdrrt_validate --free bags/mapped --demonstrations bags/demonstrations --out docs
    hdrrt_validate --free bags/mapped --free-roles free free_same_subject --operator 62 \
        --fit-only --save-model config/cells/free_movements_likeness.npz

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
import csv
from dataclasses import dataclass, replace
import math
from pathlib import Path
import sys
import time
from typing import Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..core.likeness import human_likeness
from ..core.likeness_model import (evaluate_local_likeness, LocalLikenessModel,
                                   LocalLikenessParams)
from ..core.synergies import SynergyCells, ZeroOrderSynergies
from ..io.demonstrations import load_trials, Trial
from .synergy_report import fit_free_movement_cells, operator_of

__all__ = ['main', 'roc_auc', 'uniform_box_path', 'random_walk_path', 'windows']

HUMAN = 'human'
FAMILIES_FREE = ('uniform_box', 'random_walk')
FAMILIES_TASK = {'ompl': ('RRT', 'RRTConnect'), 'hdrrt_star': ('HDRRTstar',)}


def roc_auc(positive: np.ndarray, negative: np.ndarray) -> float:
    """ROC AUC = P(score of a positive > a negative) + ½ P(tie) (Mann–Whitney U / n₊n₋)."""
    pos = np.asarray(positive, dtype=float)
    neg = np.asarray(negative, dtype=float)
    if pos.size == 0 or neg.size == 0:
        return math.nan
    both = np.concatenate([pos, neg])
    order = np.argsort(both, kind='mergesort')
    ranks = np.empty(both.size)
    sorted_ = both[order]
    # average ranks of ties (1-based)
    _, first, counts = np.unique(sorted_, return_index=True, return_counts=True)
    avg = first + (counts + 1) / 2.0
    ranks[order] = np.repeat(avg, counts)
    u = ranks[:pos.size].sum() - pos.size * (pos.size + 1) / 2.0
    return float(u / (pos.size * neg.size))


def windows(trial: Trial, duration_s: float, stride_s: float) -> list[np.ndarray]:
    """Windows of ``duration_s`` of a trial, starting every ``stride_s`` (positions only)."""
    out = []
    t = trial.times
    start = 0.0
    while start + duration_s <= t[-1] + 1e-9:
        sel = (t >= start - 1e-9) & (t <= start + duration_s + 1e-9)
        if sel.sum() >= 2:
            out.append(trial.q[sel])
        start += stride_s
    return out


def _length(path: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def _truncate(points: np.ndarray, length: float) -> np.ndarray:
    """Cut a polyline at arc length ``length`` (the last segment shortened)."""
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    cum = np.r_[0.0, np.cumsum(seg)]
    k = int(np.searchsorted(cum, length))
    if k >= len(points):
        return points
    f = (length - cum[k - 1]) / seg[k - 1]
    return np.vstack([points[:k], points[k - 1] + f * (points[k] - points[k - 1])])


def uniform_box_path(zo: ZeroOrderSynergies, length: float,
                     rng: np.random.Generator) -> np.ndarray:
    """Polyline of ``length`` rad through points uniform in B(⁰S_G), starting at one."""
    hw = zo.box_half_widths_
    pts = [zo.inverse_transform(rng.uniform(-hw, hw))]
    total = 0.0
    while total < length:
        nxt = zo.inverse_transform(rng.uniform(-hw, hw))
        total += float(np.linalg.norm(nxt - pts[-1]))
        pts.append(nxt)
    return _truncate(np.asarray(pts), length)


def random_walk_path(zo: ZeroOrderSynergies, start: np.ndarray, length: float, step: float,
                     rng: np.random.Generator, max_redraws: int = 50) -> np.ndarray:
    """Isotropic random walk of ``length`` rad in B(⁰S_G) from ``start`` (projected into it)."""
    hw = zo.box_half_widths_
    q = zo.inverse_transform(np.clip(zo.transform(start), -hw, hw))
    pts = [q]
    n_steps = int(math.ceil(length / step))
    for i in range(n_steps):
        h = min(step, length - i * step)
        for _ in range(max_redraws):
            d = rng.normal(size=q.size)
            nxt = q + h * d / np.linalg.norm(d)
            if zo.in_box(nxt):
                break
        else:
            nxt = q - (nxt - q)     # reflected back: stays within the box's neighbourhood
        pts.append(nxt)
        q = nxt
    return np.asarray(pts)


@dataclass
class Row:
    """One scored path of the report's CSV."""

    case: str
    family: str
    trial: str
    seed: int
    length: float
    inside: float
    q_p: float
    q_l: float
    where: float = math.nan
    direction: float = math.nan
    turning: float = math.nan


#: Q_L's terms alone (length-weighted mean p-values), reported as an ablation.
TERMS = (('where', 'p^x (where)'), ('direction', 'p^d (which way)'),
         ('turning', 'p^θ (how it bends)'))


def _score(case: str, family: str, trial: str, seed: int, path: np.ndarray,
           cells: SynergyCells, model: LocalLikenessModel) -> Row:
    inside = float(np.mean(cells.zero_order_.in_box(path)))
    local = evaluate_local_likeness(path, model)
    m = local.term_means
    return Row(case, family, trial, seed, _length(path), inside,
               human_likeness(path, cells), local.q_l, m['proximity'], m['direction'],
               m['turning'])


#: Parameters of every Q_L model the tool fits (set from the command line by :func:`main`).
MODEL_PARAMS = LocalLikenessParams()


def _fit(trials: Sequence[Trial]) -> tuple[SynergyCells, LocalLikenessModel]:
    cells = fit_free_movement_cells(trials)
    model = LocalLikenessModel(MODEL_PARAMS).fit([(t.times, t.q) for t in trials])
    return cells, model


def _stride(free: Sequence[Trial], duration_s: float, minimum: int) -> float:
    for stride in (0.5, 0.25, 0.2, 0.15, 0.1, 0.05, 0.025):
        n = sum(max(0, int((t.times[-1] - duration_s) / stride + 1e-9) + 1) for t in free)
        if n >= minimum:
            return stride
    return 0.025


def free_movement_rows(free: Sequence[Trial], durations: Sequence[float], min_windows: int,
                       walk_step: float, seed: int, log) -> tuple[list[Row], list[str]]:
    """Leave-one-trial-out rows of the human windows and of families (a), (b)."""
    rows: list[Row] = []
    notes: list[str] = []
    strides = {d: _stride(free, d, min_windows) for d in durations}
    for g, held in enumerate(free):
        rest = [t for t in free if t is not held]
        cells, model = _fit(rest)
        notes.append(f'{held.name}: {cells.n_cells_} cells, Q_L h = {model.bandwidth_:.3f} '
                     f'rad, κ = {model.kappa_:.3g} ({model.points_.shape[0]} references, '
                     f'median θ {math.degrees(float(np.median(model.turning_))):.0f}° at ℓ = '
                     f'{model.params.turning_scale:g} rad)')
        zo = cells.zero_order_
        rng = np.random.default_rng([seed, g])
        for d in durations:
            case = f'free_{d:g}s'
            for i, w in enumerate(windows(held, d, strides[d])):
                if _length(w) <= 0:
                    continue
                rows.append(_score(case, HUMAN, held.name, i, w, cells, model))
                rows.append(_score(case, 'uniform_box', held.name, i,
                                   uniform_box_path(zo, _length(w), rng), cells, model))
                rows.append(_score(case, 'random_walk', held.name, i,
                                   random_walk_path(zo, w[0], _length(w), walk_step, rng),
                                   cells, model))
        log(f'fold {held.name}: {len(rows)} rows so far')
    shown = ', '.join(f'{d:g} s every {s:g} s' for d, s in strides.items())
    notes.append(f'window strides: {shown}')
    return rows, notes


def approach_rows(free: Sequence[Trial], demos: Sequence[Trial], seeds: int, iterations: int,
                  time_limit_s: float, scene_file: str | None, log
                  ) -> tuple[list[Row], list[str]]:
    """Rows of the held-out approach phases and of the planner families (c), (d)."""
    from ..pipeline.planning import PlanningConfig, PlanningPipeline, PlanRequest
    cells, model = _fit(free)
    rows = [_score('approach', HUMAN, d.name, 0, d.q, cells, model) for d in demos]
    notes = []
    cfg = PlanningConfig(cells_file='', demonstrations=tuple(str(d.path) for d in demos[1:]))
    if scene_file:
        cfg = replace(cfg, scene_file=scene_file)
    pipeline = PlanningPipeline(cfg)
    for i, held in enumerate(demos):
        others = tuple(str(d.path) for j, d in enumerate(demos) if j != i)
        pipeline.config = replace(cfg, demonstrations=others)
        pipeline.reload_demonstrations()
        for family, planners in FAMILIES_TASK.items():
            for planner in planners:
                for s in range(seeds):
                    request = PlanRequest(
                        q_goal=held.q[-1], q_start=held.q[0], planner_id=planner,
                        planning_space='full', time_limit_s=time_limit_s,
                        max_iterations=iterations if planner == 'HDRRTstar' else None,
                        seed=1000 * (i + 1) + s + 1)
                    t0 = time.perf_counter()
                    outcome = pipeline.plan(request)
                    if outcome.path is None or _length(outcome.path) == 0:
                        notes.append(f'{held.name} {planner} seed {request.seed}: no path '
                                     f'({outcome.code.name}: {outcome.message[:120]})')
                        continue
                    rows.append(_score('approach', f'{family}:{planner}', held.name,
                                       int(request.seed), outcome.path, cells, model))
                    log(f'{held.name} {planner} seed {request.seed}: '
                        f'{time.perf_counter() - t0:.1f} s, Q_P {rows[-1].q_p:.3f} '
                        f'Q_L {rows[-1].q_l:.3f}')
    return rows, notes


def _values(rows: Sequence[Row], case: str, family: str, index: str) -> np.ndarray:
    return np.array([getattr(r, index) for r in rows
                     if r.case == case and (r.family == family
                                            or r.family.startswith(family + ':'))])


def _q(x: np.ndarray) -> str:
    if x.size == 0:
        return '–'
    a, b, c = np.quantile(x, [0.25, 0.5, 0.75])
    return f'{b:.3f} ({a:.3f}–{c:.3f})'


def report(rows: Sequence[Row], notes: Sequence[str], title: str) -> tuple[str, dict]:
    """Markdown report and the bar values: AUC per (case, family, index)."""
    cases = sorted({r.case for r in rows if r.case != 'approach'}) + ['approach']
    lines = [f'# {title}', '',
             'Generated by `hdrrt_validate` (hdrrt_ros.tools.validate: the protocol is its '
             'module docstring). Q_P is the paper\'s index, unchanged and the default '
             'everywhere. Q_L (hdrrt_ros.core.likeness_model: the math is its module '
             'docstring) scores each resampled piece of a path by three conformal p-values '
             'against the operator\'s held-out motion: p^x, where (distance to the operator\'s '
             'motion), p^d, which way (a von Mises–Fisher kernel of the operator\'s directions '
             'there) and p^θ, how the path bends (its turning angle over chords of ℓ rad, '
             'two-sided); Fisher\'s combination of the three is ranked once more against '
             'held-out operator motion, so a piece scores the share of unseen operator motion '
             'that is at most as typical (≈ ½ for human motion).', '',
             'ROC AUC of held-out human motion against each family (1 = every human path '
             'scores above every path of the family, 0.5 = no separation); Q_P is the '
             "paper's index (Eq. 13 of [1]), Q_L the local index (hdrrt_ros.core."
             'likeness_model). Scores: median (IQR).', '',
             '| case | family | n human | n family | AUC Q_P | AUC Q_L | Q_P human | '
             'Q_P family | Q_L human | Q_L family |', '|---|---|---|---|---|---|---|---|---|---|']
    auc = {}
    for case in cases:
        fams = sorted({r.family.split(':')[0] for r in rows if r.case == case} - {HUMAN})
        for fam in fams:
            vals = {}
            for idx in ('q_p', 'q_l'):
                hum, oth = _values(rows, case, HUMAN, idx), _values(rows, case, fam, idx)
                vals[idx] = (hum, oth, roc_auc(hum, oth))
                auc[(case, fam, idx)] = vals[idx][2]
            hum, oth, _ = vals['q_p']
            lines.append(f'| {case} | {fam} | {hum.size} | {oth.size} | '
                         f'{vals["q_p"][2]:.3f} | {vals["q_l"][2]:.3f} | {_q(vals["q_p"][0])} | '
                         f'{_q(vals["q_p"][1])} | {_q(vals["q_l"][0])} | {_q(vals["q_l"][1])} |')
    lines += ['', 'Each term of Q_L alone (the length-weighted mean of its p-value; Q_L '
              'combines the three per sample): AUC of held-out human motion against each '
              'family.', '',
              '| case | family | ' + ' | '.join(f'AUC {name}' for _, name in TERMS) + ' |',
              '|---|---|' + '---|' * len(TERMS)]
    for case in cases:
        fams = sorted({r.family.split(':')[0] for r in rows if r.case == case} - {HUMAN})
        for fam in fams:
            cells_ = []
            for key, _ in TERMS:
                v = roc_auc(_values(rows, case, HUMAN, key), _values(rows, case, fam, key))
                auc[(case, fam, key)] = v
                cells_.append(f'{v:.3f}')
            lines.append(f'| {case} | {fam} | ' + ' | '.join(cells_) + ' |')
    lines += ['', '## Bars of the local index', '']
    bars = {}
    for case in cases:
        if case == 'approach':
            continue
        for fam in FAMILIES_FREE:
            v = auc.get((case, fam, 'q_l'), math.nan)
            bars[f'AUC Q_L {case} vs {fam} ≥ 0.9'] = (v, v >= 0.9)
        hum = _values(rows, case, HUMAN, 'q_l')
        uni = _values(rows, case, 'uniform_box', 'q_l')
        if hum.size and uni.size:
            med, p90 = float(np.median(hum)), float(np.quantile(uni, 0.9))
            bars[f'median human Q_L {case} > 90th percentile of uniform_box'] = (
                f'{med:.3f} vs {p90:.3f}', med > p90)
    v = auc.get(('approach', 'ompl', 'q_l'), math.nan)
    bars['AUC Q_L approach vs ompl (c) ≥ 0.9'] = (v, v >= 0.9)
    lines += ['| bar | value | met |', '|---|---|---|']
    for name, (value, met) in bars.items():
        shown = f'{value:.3f}' if isinstance(value, float) else value
        lines.append(f'| {name} | {shown} | {"yes" if met else "**no**"} |')
    demo = [r for r in rows if r.case == 'approach' and r.family == HUMAN]
    lines += ['', '## Approach phases (held out)', '',
              '| demonstration | length [rad] | inside B(⁰S_G) | Q_P | Q_L |',
              '|---|---|---|---|---|']
    lines += [f'| {r.trial} | {r.length:.2f} | {100 * r.inside:.0f} % | {r.q_p:.3f} | '
              f'{r.q_l:.3f} |' for r in demo]
    if demo:
        for idx, name in (('q_p', 'Q_P'), ('q_l', 'Q_L')):
            x = np.array([getattr(r, idx) for r in demo])
            lines.append(f'\n{name} of the approach phases: min {x.min():.3f}, 25th '
                         f'percentile {np.quantile(x, 0.25):.3f}, median {np.median(x):.3f}, '
                         f'max {x.max():.3f}.')
    lines += ['', '## Notes', ''] + [f'- {n}' for n in notes]
    return '\n'.join(lines) + '\n', auc


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_validate`` console script."""
    ap = argparse.ArgumentParser(prog='hdrrt_validate', description=__doc__.split('\n\n')[0])
    ap.add_argument('--free', type=Path, nargs='+', default=[Path('bags/mapped')],
                    help='folders of mapped bags (or bag directories); role "free" is used')
    ap.add_argument('--free-roles', nargs='+', default=['free'])
    ap.add_argument('--operator', default=None,
                    help='only the free movements of this operator (the subject of the '
                         'calibration each bag carries, e.g. 62); default: every operator')
    ap.add_argument('--demonstrations', type=Path, default=Path('bags/demonstrations'))
    ap.add_argument('--scene', default=None, help='scene file (default: the pipeline\'s)')
    ap.add_argument('--out', type=Path, default=Path('docs'))
    ap.add_argument('--name', default='likeness_validation', help='report file stem')
    ap.add_argument('--title', default='Validation of the human-likeness indices')
    ap.add_argument('--window', type=float, nargs='+', default=[1.0, 2.0], help='[s]')
    ap.add_argument('--min-windows', type=int, default=200)
    ap.add_argument('--walk-step', type=float, default=0.05, help='[rad]')
    ap.add_argument('--seeds', type=int, default=2, help='planner runs per demonstration')
    ap.add_argument('--iterations', type=int, default=1500, help='HD-RRT* iteration budget')
    ap.add_argument('--time-limit', type=float, default=20.0, help='planner budget [s]')
    ap.add_argument('--no-planners', action='store_true', help='skip families (c), (d)')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--save-model', type=Path, default=None,
                    help='store the Q_L model of all free movements here (.npz)')
    ap.add_argument('--fit-only', action='store_true',
                    help='only fit and store the model (--save-model), no validation')
    ap.add_argument('--trials', nargs='+', default=None,
                    help='only these free-movement trials (names, e.g. 62_03 62_08): a split '
                    'of the free movements (e.g. the likeness cost\'s and the scoring one)')
    ap.add_argument('--turning-scale', type=float, default=None,
                    help='ℓ of the Q_L model [rad] (default: LocalLikenessParams)')
    ap.add_argument('--turning-octaves', type=int, default=None,
                    help='L_θ of the Q_L model (default: LocalLikenessParams)')
    args = ap.parse_args(argv)

    def log(msg: str) -> None:
        print(f'hdrrt_validate: {msg}', file=sys.stderr, flush=True)

    global MODEL_PARAMS
    try:
        changes = {k: v for k, v in (('turning_scale', args.turning_scale),
                                     ('turning_octaves', args.turning_octaves)) if v is not None}
        MODEL_PARAMS = replace(LocalLikenessParams(), **changes)
        free: list[Trial] = []
        for entry in args.free:
            free.extend(load_trials(entry if entry.is_dir() and not
                                    (entry / 'metadata.yaml').exists() else [entry],
                                    roles=args.free_roles))
        if args.operator is not None:
            free = [t for t in free if operator_of(t) == args.operator]
        if args.trials is not None:
            missing = sorted(set(args.trials) - {t.name for t in free})
            if missing:
                raise HdrrtError(f'--trials: {missing} are not among the free movements '
                                 f'({", ".join(t.name for t in free)})')
            free = [t for t in free if t.name in set(args.trials)]
        if len(free) < 2:
            raise HdrrtError(f'{len(free)} free-movement trials in {args.free}; leaving one '
                             'out needs at least 2')
        if args.fit_only:
            if args.save_model is None:
                raise HdrrtError('--fit-only needs --save-model FILE')
            model = LocalLikenessModel(MODEL_PARAMS).fit([(t.times, t.q) for t in free])
            args.save_model.parent.mkdir(parents=True, exist_ok=True)
            model.save(args.save_model)
            print(f'{args.save_model}: {len(free)} trials, {model.points_.shape[0]} references, '
                  f'h = {model.bandwidth_:.3f} rad, κ = {model.kappa_:.3g}')
            return 0
        demos = load_trials(args.demonstrations, roles=['demonstration'])
        t0 = time.perf_counter()
        rows, notes = free_movement_rows(free, args.window, args.min_windows, args.walk_step,
                                         args.seed, log)
        steps = np.concatenate([np.linalg.norm(np.diff(t.q, axis=0), axis=1) for t in free])
        ell = MODEL_PARAMS.turning_scale
        coarse = 100 * steps[steps > ell].sum() / steps.sum()
        notes.insert(0, f'capture resolution: {coarse:.0f} % of the free movements\' length '
                     f'is in capture steps longer than ℓ = {ell:g} rad (there the capture '
                     'polyline is straight between samples and θ measures the sampling, not '
                     'the motion)')
        notes.insert(0, f'free movements: {len(free)} trials '
                     f'({", ".join(t.name for t in free)}); demonstrations: '
                     f'{", ".join(d.name for d in demos)}')
        if args.save_model is not None:
            model = LocalLikenessModel(MODEL_PARAMS).fit([(t.times, t.q) for t in free])
            args.save_model.parent.mkdir(parents=True, exist_ok=True)
            model.save(args.save_model)
            notes.append(f'Q_L model of all free movements: h = {model.bandwidth_:.3f} rad, '
                         f'κ = {model.kappa_:.3g}; {model.fit_notes_}')
        if demos and not args.no_planners:
            r, n = approach_rows(free, demos, args.seeds, args.iterations, args.time_limit,
                                 args.scene, log)
            rows += r
            notes += n
            notes.append(f'planners: {args.seeds} seeds per demonstration and planner, in C; '
                         f'HD-RRT* {args.iterations} iterations (task parameters), OMPL RRT '
                         f'and RRTConnect raw paths; budget {args.time_limit:g} s')
        elif demos:
            cells, model = _fit(free)
            rows += [_score('approach', HUMAN, d.name, 0, d.q, cells, model) for d in demos]
        notes.append(f'random families: one length-matched path of each per human window; '
                     f'random-walk step {args.walk_step:g} rad; seed {args.seed}; '
                     f'{time.perf_counter() - t0:.0f} s in all')
        md, _ = report(rows, notes, args.title)
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / f'{args.name}.md').write_text(md)
        with open(args.out / f'{args.name}.csv', 'w', newline='') as fh:
            w = csv.writer(fh)
            w.writerow(['case', 'family', 'trial', 'seed', 'length_rad', 'inside_box',
                        'q_p', 'q_l', 'p_where', 'p_direction', 'p_turning'])
            for r in rows:
                w.writerow([r.case, r.family, r.trial, r.seed, f'{r.length:.6g}',
                            f'{r.inside:.4f}', f'{r.q_p:.6f}', f'{r.q_l:.6f}',
                            f'{r.where:.6f}', f'{r.direction:.6f}', f'{r.turning:.6f}'])
        print(md)
    except (HdrrtError, OSError) as err:
        print(f'hdrrt_validate: {err}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())

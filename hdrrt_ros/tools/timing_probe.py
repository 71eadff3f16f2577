"""Measure the human timing on the assembly task against its bars; draw the speed profiles.

For each seed the pipeline plans the assembly task once (HD-RRT* in C, budget
``--budget``) and times the same geometric path both ways:

* ``human``: the timing metrics of :func:`hdrrt_ros.core.human_timing.timing_metrics`
  (correlation of the normalised speed profile with the demonstrations' mean,
  peak/mean speed, dimensionless jerk, T/L against the demonstrations'),
  the uniform slow-down, and two checks made independently of the timing
  code, from the trajectory points only: every |q̇_j| and |q̈_j| of the
  points, and every finite difference of positions (velocities) and of
  velocities (accelerations), within the scaled limits; and the dense
  re-check of the points joined by straight lines at ``--resolution`` rad
  with the exact scene (pinocchio + coal);
* ``time_optimal``: compared sample by sample with a direct call of
  :func:`hdrrt_ros.core.timing.time_parameterize_checked` (today's TOPP-RA) on
  the same path and limits: identical (bit for bit) or not;
* what is feasible: T/L of ``time_optimal`` on the planner's path (no
  timing within the limits is faster along that geometry);
* the geometry the human timing kept (its first note) and Q_P of the
  planner's path and of the human trajectory's positions (a shortcut
  changes the path the synergies scored);
* the baseline of the geometry stage, in the same process: the same path
  timed ``human`` with the corners blended only (``geometry='blend'``, the
  stage before the smoothing splines), its duration and slow-down.

Prints one line per seed and the medians; ``--figure`` draws the speed
profiles of a demonstration, ``human`` and ``time_optimal`` of the first
seed (the README's picture). Figures are measured, on a loaded machine
they take longer but do not change.

Usage::

    hdrrt_timing_probe --seeds 20 --budget 2 --figure docs/timing/speed_profiles.png
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
import sys
from typing import Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..core.human_timing import (demonstration_timing, timing_metrics, TIMING_HUMAN,
                                 time_parameterize_human)
from ..core.likeness import evaluate_likeness
from ..core.polyline import resample_polyline
from ..core.timing import LIMIT_TOLERANCE, TimedTrajectory, time_parameterize_checked
from ..io.demonstrations import load_trials
from ..pipeline.config import PlanningConfig
from ..pipeline.planning import PlanningPipeline
from ..pipeline.requests import PlanRequest, ValidatedRequest

__all__ = ['check_limits', 'dense_recheck', 'main']


def check_limits(traj: TimedTrajectory) -> float:
    """Return the largest ratio to its scaled limit of any velocity or acceleration of the points.

    The points' own q̇ and q̈, and the finite differences Δq/Δt and Δq̇/Δt
    (a mean over each interval: below the largest value within it).
    """
    t, q, v, a = traj.times, traj.positions, traj.velocities, traj.accelerations
    dt = np.diff(t)[:, None]
    vmax, amax = traj.limits.velocity, traj.limits.acceleration
    return float(max(np.max(np.abs(v) / vmax), np.max(np.abs(a) / amax),
                     np.max(np.abs(np.diff(q, axis=0) / dt) / vmax),
                     np.max(np.abs(np.diff(v, axis=0) / dt) / amax)))


def dense_recheck(pipeline: PlanningPipeline, positions: np.ndarray, resolution: float) -> int:
    """Return how many configurations of the points, joined at ``resolution``, collide."""
    q = resample_polyline(positions, resolution)
    return int(np.count_nonzero(~np.asarray(pipeline.scene.query(q).valid, dtype=bool)))


def _figure(path: Path, demo, human: TimedTrajectory, optimal: TimedTrajectory,
            mean_profile: np.ndarray) -> None:
    import matplotlib   # noqa: PLC0415 - figures only
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt   # noqa: PLC0415

    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    ax = axes[0]
    ax.plot(demo.times, np.linalg.norm(np.gradient(demo.q, demo.times, axis=0), axis=1),
            color='0.4', label=f'demonstration {demo.name} (L = {demo.length:.1f} rad)')
    for traj, label, color in ((human, 'human', 'C0'), (optimal, 'time_optimal', 'C3')):
        ax.plot(traj.times, np.linalg.norm(traj.velocities, axis=1), color=color,
                label=f'{label} ({traj.duration:.2f} s)')
    ax.set_xlabel('t [s]')
    ax.set_ylabel('‖q̇‖ [rad/s]')
    ax.legend(fontsize=8)
    ax = axes[1]
    tau = np.linspace(0, 1, 101)
    ax.plot(tau, demo.profile, color='0.4', label=demo.name)
    ax.plot(np.linspace(0, 1, len(mean_profile)), mean_profile, color='k', ls='--',
            label='mean of the demonstrations')
    for traj, label, color in ((human, 'human', 'C0'), (optimal, 'time_optimal', 'C3')):
        m = timing_metrics(traj.times, traj.positions, traj.velocities)
        ax.plot(tau, m.profile, color=color, label=label)
    ax.set_xlabel('τ = t / T')
    ax.set_ylabel('σ = ‖q̇‖ T / L')
    ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``hdrrt_timing_probe``: 0 when it ran, 2 on a setup error."""
    ap = argparse.ArgumentParser(prog='hdrrt_timing_probe', description=__doc__.split('\n\n')[0])
    ap.add_argument('--seeds', type=int, default=20)
    ap.add_argument('--first-seed', type=int, default=1)
    ap.add_argument('--budget', type=float, default=2.0, help='planning budget per seed [s]')
    ap.add_argument('--resolution', type=float, default=0.01)
    ap.add_argument('--timing-model', default='', help='model file (default: the config\'s)')
    ap.add_argument('--figure', type=Path, default=None)
    ap.add_argument('--figure-demonstrations', default='',
                    help='bags of the figure\'s demonstration (default: the pipeline\'s)')
    args = ap.parse_args(argv)
    try:
        cfg = PlanningConfig(**({'timing_model_file': args.timing_model}
                                if args.timing_model else {}))
        pipeline = PlanningPipeline(cfg)
    except HdrrtError as err:
        print(f'hdrrt_timing_probe: {err}', file=sys.stderr)
        return 2
    model = pipeline.timing_model
    q_start, q_goal = pipeline.default_query()
    rows, drawn = [], False
    print('seed  T_h[s] L[rad] T/L   in_range corr  peak/mean DLJ      stretch limits recheck '
          'T_opt[s] corr_opt identical T/L_opt T_blend[s] k_blend '
          'Q_P path->traj geometry')
    for seed in range(args.first_seed, args.first_seed + args.seeds):
        outcome = pipeline.plan(PlanRequest(q_goal=q_goal, q_start=q_start,
                                            time_limit_s=args.budget, seed=seed,
                                            timing=TIMING_HUMAN))
        if outcome.trajectory is None:
            print(f'{seed:4d}  no trajectory: {outcome.code.name} {outcome.message[:80]}')
            continue
        human = outcome.trajectory
        checked = ValidatedRequest('HDRRTstar', 'full', args.budget, None, 1.0, 1.0, seed,
                                   q_start, q_goal, timing='time_optimal')
        optimal = pipeline.time_path(outcome.path, checked)
        direct = time_parameterize_checked(
            outcome.path, pipeline.limits, pipeline.scene,
            sample_period=cfg.trajectory_sample_period, resolution=cfg.timing_resolution,
            max_rounds=cfg.timing_repair_rounds, space=pipeline.configuration_space,
            max_points=cfg.max_trajectory_points)
        identical = all(np.array_equal(getattr(optimal, k), getattr(direct, k))
                        for k in ('times', 'positions', 'velocities', 'accelerations'))
        mh = timing_metrics(human.times, human.positions, human.velocities, model)
        mo = timing_metrics(optimal.times, optimal.positions, optimal.velocities, model)
        ratio = check_limits(human)
        collisions = dense_recheck(pipeline, human.positions, args.resolution)
        fell_back = human.timing != TIMING_HUMAN
        opt_per_length = mo.duration_per_length
        blend = time_parameterize_human(
            outcome.path, pipeline.limits, pipeline.scene, model,
            sample_period=cfg.trajectory_sample_period, resolution=cfg.timing_resolution,
            max_rounds=cfg.timing_repair_rounds, space=pipeline.configuration_space,
            max_points=cfg.max_trajectory_points, geometry='blend')
        qp_path = qp_traj = float('nan')
        if pipeline.cells is not None:
            qp_path = evaluate_likeness(outcome.path, pipeline.cells).q_p
            qp_traj = evaluate_likeness(human.positions, pipeline.cells).q_p
        geometry = human.notes[0].split(' (')[0] if human.notes and \
            human.notes[0].startswith('path ') else 'corners blended'
        rows.append((mh.profile_correlation, mh.duration_per_length, mh.within_demonstrated,
                     ratio <= 1 + 1e-6, collisions == 0, identical, human.time_stretch,
                     mh.peak_to_mean_speed, mh.dimensionless_jerk, mo.profile_correlation,
                     fell_back, check_limits(optimal), opt_per_length, math.nan,
                     qp_path, qp_traj, human.duration / optimal.duration, blend.duration,
                     blend.time_stretch, human.duration))
        print(f'{seed:4d}  {human.duration:6.2f} {mh.path_length:6.2f} '
              f'{mh.duration_per_length:.3f} '
              f'{"yes" if mh.within_demonstrated else "no ":3s}      {mh.profile_correlation:.3f} '
              f'{mh.peak_to_mean_speed:5.2f}     {mh.dimensionless_jerk:8.3g} '
              f'{human.time_stretch:6.3f}  {ratio:.4f}  {collisions:5d}   '
              f'{optimal.duration:6.2f}   {mo.profile_correlation:.3f}    '
              f'{"yes" if identical else "NO "}       {opt_per_length:.3f}   '
              f'{blend.duration:6.2f}     '
              f'{blend.time_stretch:.3f}  {qp_path:.3f}->{qp_traj:.3f} {geometry}'
              f'{"  (fell back)" if fell_back else ""}')
        if args.figure is not None and not drawn:
            demo_trial = (load_trials(args.figure_demonstrations,
                                      joint_names=pipeline.joint_names)[0]
                          if args.figure_demonstrations else pipeline.trials[0])
            demo = demonstration_timing(demo_trial.name, demo_trial.times, demo_trial.q)
            _figure(args.figure, demo, human, optimal, model.mean_profile)
            drawn = True
    if not rows:
        print('no seed gave a trajectory')
        return 0
    r = np.array(rows, dtype=float)
    lo, hi = model.duration_per_length_range
    print(f'\n{len(rows)} of {args.seeds} seeds timed; demonstrations T/L in [{lo:.4f}, '
          f'{hi:.4f}] s/rad')
    print(f'median correlation with the demonstrations\' mean: human {np.median(r[:, 0]):.3f} '
          f'(min {r[:, 0].min():.3f}), time_optimal {np.median(r[:, 9]):.3f}')
    print(f'T/L: median {np.median(r[:, 1]):.3f}, range [{r[:, 1].min():.3f}, '
          f'{r[:, 1].max():.3f}]; within the demonstrations\' range in '
          f'{int(r[:, 2].sum())} of {len(rows)}')
    print(f'uniform slow-down: median {np.median(r[:, 6]):.3f}, max {r[:, 6].max():.3f}; '
          f'peak/mean speed median {np.median(r[:, 7]):.2f}; dimensionless jerk median '
          f'{np.median(r[:, 8]):.3g}')
    print(f'limits hold (from the points): {int(r[:, 3].sum())} of {len(rows)} '
          f'(largest ratio {max(row[11] for row in rows):.6f} time_optimal); dense re-check '
          f'passes: {int(r[:, 4].sum())} of {len(rows)}; fell back to time_optimal: '
          f'{int(r[:, 10].sum())}; time_optimal identical to TOPP-RA: '
          f'{int(r[:, 5].sum())} of {len(rows)} (limit tolerance {LIMIT_TOLERANCE:g})')
    print(f'what is feasible: time_optimal T/L on the planner\'s path median '
          f'{np.median(r[:, 12]):.3f} [{r[:, 12].min():.3f}, {r[:, 12].max():.3f}], within '
          f'the demonstrations\' range in {int(np.sum(r[:, 12] <= hi))} of {len(rows)}')
    print(f'geometry stage against corners blended only (same paths): duration median '
          f'{np.median(r[:, 19]):.2f} s [{r[:, 19].min():.2f}, {r[:, 19].max():.2f}] against '
          f'{np.median(r[:, 17]):.2f} s [{r[:, 17].min():.2f}, {r[:, 17].max():.2f}], ratio '
          f'median {np.median(r[:, 19] / r[:, 17]):.3f}; slow-down median '
          f'{np.median(r[:, 6]):.3f} against {np.median(r[:, 18]):.3f}')
    print(f'human duration / time_optimal duration: median {np.median(r[:, 16]):.2f} '
          f'[{r[:, 16].min():.2f}, {r[:, 16].max():.2f}]; Q_P planner path median '
          f'{np.nanmedian(r[:, 14]):.3f}, human trajectory {np.nanmedian(r[:, 15]):.3f}')
    if args.figure is not None and drawn:
        print(f'figure: {args.figure}')
    return 0


if __name__ == '__main__':
    sys.exit(main())

"""Report on the shipped motion capture: durations, flips, speeds, the 5 approach phases.

Usage::

    hdrrt_mocap_report [--data DIR] [--out DIR] [--no-plot]

For every BVH file of ``--data`` (default: the shipped ``data/mocap``;
``.bvh`` and ``.bvh.gz``) it prints the duration, the hand-frame flips found per side,
the largest frame-to-frame hand rotation after unflipping, the maximum wrist
speed (filtered and raw), the measured segment lengths and the time taken by
parsing, forward kinematics and filtering. It then segments the approach
phase of the five bolt and screwing demonstrations (62_01, 62_02, 62_23,
62_04, 62_05) and, unless ``--no-plot``, saves the wrist heights with the
segments marked to ``--out``/approach_segments.png.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys
import time
from typing import Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..capture.approach import segment_approach
from ..capture.bvh import (bvh_files, bvh_name, default_mocap_dir, forward_kinematics,
                           load_bvh, SIDES)
from ..capture.motion import arm_motion, ArmMotion, MocapParams

#: The bolt and screwing trials whose approach phases are our 5 demonstrations.
DEMONSTRATIONS = ('62_01', '62_02', '62_23', '62_04', '62_05')


def _rotation_steps(rotations: np.ndarray) -> np.ndarray:
    """Return the angle [rad] of each frame-to-frame rotation R_kᵀ R_{k+1}."""
    relative = np.einsum('fji,fjk->fik', rotations[:-1], rotations[1:])
    cos = (np.trace(relative, axis1=1, axis2=2) - 1.0) / 2.0
    return np.arccos(np.clip(cos, -1.0, 1.0))


def _speed(motion: ArmMotion, side: str, raw: bool = False) -> np.ndarray:
    poses = (motion.raw if raw else motion.arms)[side]
    return np.linalg.norm(np.gradient(poses.wrist, motion.times, axis=0), axis=1)


def file_rows(paths: Sequence[Path], params: MocapParams) -> list[dict]:
    """Measure every file: duration, flips, steps, speeds, lengths, timing."""
    rows = []
    for path in paths:
        start = time.perf_counter()
        bvh = load_bvh(path)
        parsed = time.perf_counter()
        motion = arm_motion(bvh, params)
        done = time.perf_counter()
        poses = forward_kinematics(bvh)
        row = dict(trial=motion.trial, subject=motion.subject, duration_s=motion.duration_s,
                   samples=motion.n_samples, parse_s=parsed - start, convert_s=done - parsed,
                   shoulder_width_m=motion.shoulder_width_m)
        for side in SIDES:
            hand_name = f'{side.capitalize()}FingerBase'
            row[f'{side}_flips'] = motion.hand_flips[side]
            row[f'{side}_flipped_frames'] = int(motion.flipped[side].sum())
            # the untouched hand orientation, in the thorax frame: R_thoraxᵀ R_world
            untouched = np.einsum('fji,fjk->fik', motion.thorax_rotation,
                                  poses.rotation(hand_name))
            row[f'{side}_step_raw'] = float(_rotation_steps(untouched).max())
            row[f'{side}_step'] = float(_rotation_steps(motion.raw[side].hand_rotation).max())
            row[f'{side}_speed'] = float(_speed(motion, side).max())
            row[f'{side}_speed_raw'] = float(_speed(motion, side, raw=True).max())
            row[f'{side}_upper_arm_m'] = motion.lengths[side].upper_arm_m
            row[f'{side}_forearm_m'] = motion.lengths[side].forearm_m
            fingers = motion.raw[side].finger_direction
            forearm = motion.raw[side].wrist - motion.raw[side].elbow
            forearm /= np.linalg.norm(forearm, axis=1, keepdims=True)
            row[f'{side}_finger_forearm_deg'] = float(np.degrees(np.median(
                np.arccos(np.clip(np.einsum('ij,ij->i', fingers, forearm), -1, 1)))))
            filtered = motion.arms[side].wrist - motion.raw[side].wrist
            row[f'{side}_filter_mm'] = float(np.linalg.norm(filtered, axis=1).max() * 1e3)
        rows.append(row)
    return rows


def approach_rows(motions: dict[str, ArmMotion]) -> list[dict]:
    """Segment the approach of each demonstration and measure its end poses."""
    rows = []
    for trial, motion in motions.items():
        start, end = segment_approach(motion)
        left, right = motion.arms['left'].wrist, motion.arms['right'].wrist
        rows.append(dict(
            trial=trial, start=start, end=end, t_start=motion.times[start],
            t_end=motion.times[end], duration=motion.times[end] - motion.times[start],
            z_start=(left[start, 2], right[start, 2]), z_end=(left[end, 2], right[end, 2]),
            x_end=(left[end, 0], right[end, 0]),
            hands_end=float(np.linalg.norm(left[end] - right[end]))))
    return rows


def plot_segments(motions: dict[str, ArmMotion], rows: list[dict], out: Path) -> Path:
    """Save the wrist heights and forward positions of each demonstration, approach shaded."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(rows), 1, figsize=(9, 2.2 * len(rows)), sharex=True)
    for ax, row in zip(np.atleast_1d(axes), rows):
        motion = motions[row['trial']]
        for side, colour in zip(SIDES, ('tab:blue', 'tab:red')):
            wrist = motion.arms[side].wrist
            ax.plot(motion.times, wrist[:, 2], color=colour, label=f'{side} z')
            ax.plot(motion.times, wrist[:, 0], color=colour, ls='--', label=f'{side} x')
        ax.axvspan(row['t_start'], row['t_end'], color='0.85')
        ax.set_ylabel(f'{row["trial"]}\n[m]')
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].legend(ncol=4, fontsize=7, loc='upper right')
    np.atleast_1d(axes)[-1].set_xlabel('time [s] (thorax frame: x forward, z up)')
    fig.tight_layout()
    out.mkdir(parents=True, exist_ok=True)
    path = out / 'approach_segments.png'
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    """Print the motion capture report; return the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--data', type=Path, default=None,
                        help='BVH directory (default: the shipped data/mocap)')
    parser.add_argument('--out', type=Path, default=Path('results/mocap'),
                        help='directory of the PNG')
    parser.add_argument('--no-plot', action='store_true', help='skip the figure')
    args = parser.parse_args(argv)
    try:
        args.data = args.data if args.data is not None else default_mocap_dir()
        paths = bvh_files(args.data)
    except HdrrtError as err:
        print(f'mocap_report: {err}', file=sys.stderr)
        return 2
    if not paths:
        print(f'mocap_report: no .bvh or .bvh.gz file in {args.data}', file=sys.stderr)
        return 2
    params = MocapParams()
    try:
        rows = file_rows(paths, params)
        by_trial = {Path(bvh_name(p)).stem: p for p in paths}
        motions = {trial: arm_motion(load_bvh(by_trial[trial]), params)
                   for trial in DEMONSTRATIONS if trial in by_trial}
        segments = approach_rows(motions)
    except HdrrtError as err:
        print(f'mocap_report: {err}', file=sys.stderr)
        return 1
    print(f'filter: zero-phase Butterworth, order {params.filter_order} forward + backward, '
          f'{params.cutoff_hz} Hz')
    print('| trial | s | duration [s] | flips L/R (frames) | max hand step L/R raw → unflipped '
          '[rad] | max wrist speed L/R [m/s] (raw) | upper arm L/R [m] | forearm L/R [m] | '
          'shoulders [m] | fingers–forearm L/R [°] | filter shift L/R [mm] | parse + convert '
          '[ms] |')
    print('|' + '---|' * 12)
    for r in rows:
        print(f'| {r["trial"]} | {r["subject"]} | {r["duration_s"]:.2f} | '
              f'{r["left_flips"]}/{r["right_flips"]} ({r["left_flipped_frames"]}/'
              f'{r["right_flipped_frames"]}) | {r["left_step_raw"]:.2f}/{r["right_step_raw"]:.2f}'
              f' → {r["left_step"]:.2f}/{r["right_step"]:.2f} | {r["left_speed"]:.2f}/'
              f'{r["right_speed"]:.2f} ({r["left_speed_raw"]:.2f}/{r["right_speed_raw"]:.2f}) | '
              f'{r["left_upper_arm_m"]:.4f}/{r["right_upper_arm_m"]:.4f} | '
              f'{r["left_forearm_m"]:.4f}/{r["right_forearm_m"]:.4f} | '
              f'{r["shoulder_width_m"]:.4f} | {r["left_finger_forearm_deg"]:.0f}/'
              f'{r["right_finger_forearm_deg"]:.0f} | {r["left_filter_mm"]:.1f}/'
              f'{r["right_filter_mm"]:.1f} | {1e3 * r["parse_s"]:.0f} + '
              f'{1e3 * r["convert_s"]:.0f} |')
    print()
    print('| demonstration | samples | t [s] | duration [s] | wrist z L/R start → end [m] | '
          'wrist x L/R end [m] | hands apart end [m] |')
    print('|' + '---|' * 7)
    for r in segments:
        print(f'| {r["trial"]} | {r["start"]}–{r["end"]} | {r["t_start"]:.3f}–{r["t_end"]:.3f}'
              f' | {r["duration"]:.3f} | {r["z_start"][0]:.3f}/{r["z_start"][1]:.3f} → '
              f'{r["z_end"][0]:.3f}/{r["z_end"][1]:.3f} | {r["x_end"][0]:.3f}/'
              f'{r["x_end"][1]:.3f} | {r["hands_end"]:.3f} |')
    if not args.no_plot and segments:
        print(f'\nfigure: {plot_segments(motions, segments, args.out)}')
    return 0


if __name__ == '__main__':
    sys.exit(main())

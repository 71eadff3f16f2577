"""Report the human → robot mapping of the shipped CMU data against its bars.

Usage::

    hdrrt_mapping_report [--data DIR] [--out DIR] [--config YAML] [--demo TRIAL]
                   [--calibrations DIR] [--branches] [--no-plot]

Every BVH file of ``--data`` (default: the shipped ``data/mocap``;
``.bvh`` and ``.bvh.gz``) is mapped onto the dual-UR5 robot with the parameters of
``--config`` (default: the shipped ``config/mapping.yaml``) and the calibration
of its operator (``subject<id>.yaml`` of ``--calibrations``, default the
shipped ``config/calibration``: one per subject, from the operator's
calibration motion, hand alignment included). The five bolt and screwing
demonstrations are also mapped on their approach phase, cut rest to rest as
``map_bag --approach`` cuts it (:func:`~hdrrt_ros.capture.approach.segment_rest_to_rest`).
A trial the mapping refuses (a joint that would have to jump by 2π) is
listed with the reason and the others go on. For every trial and arm the
tool prints the bars: samples within 1 mm / 0.5°, unreachable samples, IK
branch switches, continuity-bar violations and worst ratio, elbow angle
(mean/max), max joint speed and slow-down factor, singularity margins and
the time taken; then one line per role and the verdicts. ``--out`` receives
``mapping_bars.md``, ``mapping_bars.csv`` and, unless ``--no-plot``, the
figure ``mapping_<demo>.png``: the human wrist paths next to the robot's tool
paths (forward kinematics of the mapped joints, in the robot's torso frame,
NOT scaled back) with stick-figure snapshots of both along the approach phase
(like Fig. 6 of [1]). ``--branches`` adds the survey of the eight IK branches
(elbow angle and bars of each, same offsets) that justifies the branch.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path
import sys
import time
from typing import Callable, Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..capture.calibration import (BRANCH_NAMES, Calibration, load_operator_calibration,
                                   OPERATOR_CALIBRATION_PATTERN)
from ..capture.mapping import (load_mapping_params, MappedMotion, Mapper, MappingParams,
                               survey_branches)
from ..capture.calibration import MappingError
from ..capture.mapping_report import MappingReport
from ..capture.approach import segment_approach, segment_rest_to_rest
from ..capture.bvh import bvh_files, default_mocap_dir, SIDES
from ..capture.motion import ArmMotion, load_arm_motion
from ..robot.model import DualArmRobot
from ..robot.ur_arm import JointLimitError
from .dual_arm_figures import robot_sticks

__all__ = ['DEMONSTRATIONS', 'main', 'map_all', 'plot_demonstration', 'survey_table']

#: The bolt and screwing trials whose approach phases are our 5 demonstrations.
DEMONSTRATIONS = ('62_01', '62_02', '62_23', '62_04', '62_05')
_COLUMNS = [
    ('trial', '{}'), ('role', '{}'), ('side', '{}'), ('samples', '{}'), ('within_pct', '{:.2f}'),
    ('misses', '{}'), ('unreachable', '{}'), ('branch_switches', '{}'),
    ('continuity_violations', '{}'), ('continuity_worst_ratio', '{:.2f}'),
    ('kinematic_step_error', '{:.1e}'), ('discontinuous_steps', '{}'),
    ('max_joint_step_rad', '{:.3f}'),
    ('elbow_mean_deg', '{:.1f}'), ('elbow_max_deg', '{:.1f}'),
    ('max_joint_speed_rad_s', '{:.2f}'), ('slowdown', '{:.2f}'),
    ('min_abs_sin_wrist', '{:.2f}'), ('min_abs_sin_elbow', '{:.2f}'),
    ('max_pos_residual_mm', '{:.1e}'), ('realtime_x', '{:.0f}')]
_HEADERS = ['trial', 'role', 'arm', 'samples', 'within 1 mm/0.5° [%]', 'misses', 'unreachable',
            'branch switches', 'continuity violations', 'worst ratio',
            'step vs J⁻¹Δx', 'jumps', 'max step [rad]', 'elbow mean [°]',
            'elbow max [°]', 'max speed [rad/s]', 'slow-down', 'min |sin θ5|', 'min |sin θ3|',
            'max residual [mm]', '× real time']


def _roles(data: Path) -> dict[str, str]:
    """Read the role of each trial from manifest.csv (empty if there is none)."""
    manifest = data / 'manifest.csv'
    if not manifest.is_file():
        return {}
    with manifest.open(newline='') as f:
        return {row['trial']: row['role'] for row in csv.DictReader(f)}


def _role(trial: str, roles: dict[str, str], approach: bool) -> str:
    if approach:
        return 'demonstration (approach)'
    if trial in DEMONSTRATIONS:
        return 'demonstration (whole trial)'
    role = roles.get(trial, '')
    return {'free': 'free movement', 'free_same_subject': 'free movement (task operator)'}.get(
        role, role or 'other')


def operator_calibrations(folder: Path | None) -> Callable[[str], Calibration]:
    """Return subject → calibration: ``folder/subject<id>.yaml``, or the shipped files (None)."""
    def load(subject: str) -> Calibration:
        if folder is None:
            return load_operator_calibration(subject)
        name = Path(OPERATOR_CALIBRATION_PATTERN.format(subject=subject)).name
        return Calibration.from_yaml(folder / name)
    return load


def map_all(paths: Sequence[Path], robot: DualArmRobot, params: MappingParams,
            roles: dict[str, str],
            calibration_of: Callable[[str], Calibration] = load_operator_calibration
            ) -> tuple[list[dict], dict, dict, dict]:
    """Map every file (and the approach phases of the demonstrations, cut rest to rest).

    Returns
    -------
    rows : list of dict
        One per trial (or approach) and arm, the fields of :meth:`MappingReport.rows`
        plus ``role``.
    mapped : dict
        Trial → (ArmMotion, MappedMotion of the whole trial, MappedMotion of the
        approach or None).
    calibrations : dict
        Subject → Calibration.
    refused : dict
        Trial → the reason the mapping refused it (the other trials go on).

    Raises
    ------
    HdrrtError
        A file that cannot be read, or a subject without calibration.
    """
    rows, mapped, calibrations, refused = [], {}, {}, {}
    for path in paths:
        motion = load_arm_motion(path)
        if motion.subject not in calibrations:
            calibrations[motion.subject] = calibration_of(motion.subject)
        mapper = Mapper(robot, calibrations[motion.subject], params)
        try:
            whole = mapper.map_motion(motion)
        except (MappingError, JointLimitError) as err:
            refused[motion.trial] = str(err)
            continue
        approach = None
        reports: list[tuple[MappingReport, bool]] = [(whole.report, False)]
        if motion.trial in DEMONSTRATIONS:
            cut = segment_rest_to_rest(whole.q, whole.times, segment_approach(motion))
            approach = mapper.map_motion(motion, (cut.start, cut.end), q_seed=whole.q[cut.start])
            reports.append((approach.report, True))
        for report, is_approach in reports:
            for row in report.rows():
                row['role'] = _role(motion.trial, roles, is_approach)
                if is_approach:
                    row['trial'] = f'{motion.trial} approach {row["segment"]}'
                rows.append(row)
        mapped[motion.trial] = (motion, whole, approach)
    return rows, mapped, calibrations, refused


def _table(rows: list[dict]) -> list[str]:
    lines = ['| ' + ' | '.join(_HEADERS) + ' |', '|' + '---|' * len(_HEADERS)]
    for row in rows:
        lines.append('| ' + ' | '.join(fmt.format(row[key]) for key, fmt in _COLUMNS) + ' |')
    return lines


def _summary(rows: list[dict]) -> list[str]:
    """Return one line per role: totals and whether the mapping's bars are met."""
    lines = []
    for role, need in (('demonstration (approach)', 100.0), ('demonstration (whole trial)', 100.0),
                       ('free movement', 99.0), ('free movement (task operator)', 99.0)):
        group = [r for r in rows if r['role'] == role]
        if not group:
            continue
        samples = sum(r['samples'] for r in group)
        within = sum(r['samples'] * r['within_pct'] / 100.0 for r in group)
        misses = sum(r['misses'] for r in group)
        switches = sum(r['branch_switches'] for r in group)
        violations = sum(r['continuity_violations'] for r in group)
        steps = sum(r['samples'] - 1 for r in group)
        worst = max(r['continuity_worst_ratio'] for r in group)
        jumps = sum(r['discontinuous_steps'] for r in group)
        deviation = max(r['kinematic_step_error'] for r in group)
        largest = max(r['max_joint_step_rad'] for r in group)
        accuracy = all(r['within_pct'] >= need for r in group)
        lines.append(
            f'{role}: {len(group) // 2} trials, {samples} arm-samples, '
            f'{100.0 * within / samples:.3f} % within 1 mm / 0.5° (bar {need:g} % per trial: '
            f'{"met" if accuracy else "NOT met"}; {misses} misses), {switches} branch switches '
            f'({"met" if switches == 0 else "NOT met"}), {jumps} discontinuous steps (worst '
            f'{100.0 * deviation:.2f} % off the arm\'s first-order response J⁻¹Δx: '
            f'{"met" if jumps == 0 else "NOT met"}), largest joint step {largest:.3f} rad; '
            f'continuity bar c·max(Δφ, ‖Δw‖/L) + ε (reported, no bar) above on {violations} of '
            f'{steps} steps ({100.0 * violations / max(steps, 1):.2f} %, worst ratio {worst:.2f})')
    others = [r for r in rows if r['role'] not in ('demonstration (approach)',
                                                   'demonstration (whole trial)',
                                                   'free movement',
                                                   'free movement (task operator)')]
    if others:
        violations = sum(r['continuity_violations'] for r in others)
        lines.append(f'other task trials: {len(others) // 2} trials, '
                     f'{min(r["within_pct"] for r in others):.2f} % min within tolerance, '
                     f'{sum(r["branch_switches"] for r in others)} branch switches, '
                     f'{violations} continuity violations')
    return lines


def survey_table(mapped: dict, robot: DualArmRobot, params: MappingParams) -> list[str]:
    """Map every trial on each of the eight branches; return a markdown table per arm.

    Columns: the mean (over trials) of the mean elbow angle, the largest
    elbow angle, the unreachable samples, branch switches, continuity
    violations and worst ratio, and the smallest wrist margin |sin θ5|.
    """
    totals = {s: {b: [] for b in BRANCH_NAMES} for s in SIDES}
    for motion, whole, _ in mapped.values():
        survey = survey_branches(motion, robot, whole.calibration, params)
        for side in SIDES:
            for name, report in survey[side].items():
                totals[side][name].append(report)
    lines = ['| arm | branch | elbow mean [°] | elbow max [°] | unreachable | branch switches | '
             'continuity violations | worst ratio | min abs(sin θ5) |', '|' + '---|' * 9]
    for side in SIDES:
        for name in BRANCH_NAMES:
            reports = totals[side][name]
            lines.append(
                f'| {side} | {name} | {np.mean([r.elbow_angle_mean_deg for r in reports]):.1f} | '
                f'{max(r.elbow_angle_max_deg for r in reports):.1f} | '
                f'{sum(r.unreachable for r in reports)} | '
                f'{sum(r.branch_switches for r in reports)} | '
                f'{sum(r.continuity_violations for r in reports)} | '
                f'{max(r.continuity_worst_ratio for r in reports):.2f} | '
                f'{min(r.min_abs_sin_wrist for r in reports):.2f} |')
    return lines


def plot_demonstration(motion: ArmMotion, whole: MappedMotion, approach: MappedMotion | None,
                       robot: DualArmRobot, out: Path, snapshots: int = 4) -> Path:
    """Save the human wrist paths next to the robot's tool paths with stick-figure snapshots.

    Top row: side view (x forward, z up); bottom row: front view (y left,
    z up). Left column: the human (thorax frame); right column: the robot
    (torso frame, forward kinematics of the mapped joints, not scaled back).
    The snapshots are equally spaced over the approach phase (the whole trial
    if ``approach`` is None), coloured by time.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    seg = approach if approach is not None else whole
    first = seg.first_sample
    picks = np.linspace(0, seg.n_samples - 1, snapshots).round().astype(int)
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, snapshots))
    fig, axes = plt.subplots(2, 2, figsize=(11, 9.5))
    views = (('side view', 0, 'x forward [m]'), ('front view', 1, 'y left [m]'))
    side_colour = {'left': 'tab:blue', 'right': 'tab:red'}
    for row, (title, axis, label) in enumerate(views):
        human_ax, robot_ax = axes[row]
        for side in SIDES:
            arm = motion.arms[side]
            human_ax.plot(arm.wrist[:, axis], arm.wrist[:, 2], color=side_colour[side],
                          alpha=0.25, lw=0.8)
            w = arm.wrist[first:first + seg.n_samples]
            human_ax.plot(w[:, axis], w[:, 2], color=side_colour[side], lw=1.8,
                          label=f'{side} wrist')
            tool = whole.robot_tool[side]
            robot_ax.plot(tool[:, axis], tool[:, 2], color=side_colour[side], alpha=0.25, lw=0.8)
            robot_ax.plot(seg.robot_tool[side][:, axis], seg.robot_tool[side][:, 2],
                          color=side_colour[side], lw=1.8, label=f'{side} tool0')
        for k, colour in zip(picks, colours):
            i = first + k
            for side in SIDES:
                arm = motion.arms[side]
                chain = np.array([arm.shoulder[i], arm.elbow[i], arm.wrist[i]])
                human_ax.plot(chain[:, axis], chain[:, 2], '-o', color=colour, ms=3, lw=2)
            girdle = np.array([motion.arms['left'].shoulder[i], motion.arms['right'].shoulder[i]])
            human_ax.plot(girdle[:, axis], girdle[:, 2], '-', color=colour, lw=2)
            human_ax.plot([0.0, 0.0], [0.0, -0.45], '-', color='0.6', lw=3)
            sticks = robot_sticks(robot, seg.q[k])
            for side in SIDES:
                robot_ax.plot(sticks[side][:, axis], sticks[side][:, 2], '-o', color=colour,
                              ms=3, lw=2)
            bases = np.array([sticks['left'][0], sticks['right'][0]])
            robot_ax.plot(bases[:, axis], bases[:, 2], '-', color='0.6', lw=3)
            robot_ax.plot([0.0, 0.0], [0.0, bases[:, 2].mean()], '-', color='0.6', lw=3)
        human_ax.set_title(f'human {motion.trial} ({title}, thorax frame)')
        robot_ax.set_title(f'robot, FK of the mapped joints ({title}, torso frame)')
        for ax in (human_ax, robot_ax):
            ax.set_xlabel(label)
            ax.set_ylabel('z up [m]')
            ax.set_aspect('equal', adjustable='datalim')
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc='lower right')
    t0, t1 = seg.times[picks[0]], seg.times[picks[-1]]
    error = max(float(np.max(np.linalg.norm(whole.scaled_back(s) - motion.arms[s].wrist,
                                            axis=1))) for s in SIDES)
    fig.suptitle(f'{motion.trial}: approach phase t = {t0:.2f}–{t1:.2f} s (bold; whole trial '
                 f'faint), {snapshots} snapshots from dark to light.\nRobot paths are not '
                 f'scaled back (σ = {whole.scale:.3f}); scaled back they match the human '
                 f'wrists within {error * 1e3:.1e} mm.', fontsize=10)
    fig.tight_layout()
    out.mkdir(parents=True, exist_ok=True)
    path = out / f'mapping_{motion.trial}.png'
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    """Print the mapping report; return the exit status (0 also when a bar is not met)."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--data', type=Path, default=None,
                        help='BVH directory (default: the shipped data/mocap)')
    parser.add_argument('--out', type=Path, default=Path('results/mapping'),
                        help='directory of the markdown, CSV and PNG outputs')
    parser.add_argument('--config', type=Path, default=None,
                        help='mapping YAML (default: the shipped config/mapping.yaml)')
    parser.add_argument('--demo', default='62_01', help='demonstration drawn in the figure')
    parser.add_argument('--calibrations', type=Path, default=None,
                        help='folder of the operator calibrations subject<id>.yaml (default: '
                             'the shipped config/calibration)')
    parser.add_argument('--branches', action='store_true',
                        help='also survey the eight IK branches (about 8x the mapping time)')
    parser.add_argument('--no-plot', action='store_true', help='skip the figure')
    args = parser.parse_args(argv)
    try:
        args.data = args.data if args.data is not None else default_mocap_dir()
        paths = bvh_files(args.data)
    except HdrrtError as err:
        print(f'mapping_report: {err}', file=sys.stderr)
        return 2
    if not paths:
        print(f'mapping_report: no .bvh or .bvh.gz file in {args.data}', file=sys.stderr)
        return 2
    try:
        params = load_mapping_params(args.config)
        robot = DualArmRobot()
        start = time.perf_counter()
        rows, mapped, calibrations, refused = map_all(
            paths, robot, params, _roles(args.data), operator_calibrations(args.calibrations))
        wall = time.perf_counter() - start
    except HdrrtError as err:
        print(f'mapping_report: {err}', file=sys.stderr)
        return 1
    for subject, cal in calibrations.items():
        print(f'subject {subject}: arm length L = {cal.mean_arm_length_m:.4f} m (left '
              f'{cal.arm_length_m["left"]:.4f}, right {cal.arm_length_m["right"]:.4f}), scale '
              f'σ = {params.scale_for(cal):.4f}')
    print(f'branches: left {params.left_branch}, right {params.right_branch}; offsets (rpy) '
          f'left {list(params.left_hand_to_tool_rpy)}, right '
          f'{list(params.right_hand_to_tool_rpy)}')
    table = _table(rows)
    print('\n'.join(table))
    print()
    summary = _summary(rows) + [f'{trial}: REFUSED by the mapping, no bag: {why}'
                                for trial, why in sorted(refused.items())]
    print('\n'.join(summary))
    duration = sum(m[1].report.duration_s for m in mapped.values())
    mapping_s = sum(m[1].report.elapsed_s for m in mapped.values())
    slowest = min(m[1].report.realtime_factor for m in mapped.values())
    timing = (f'timing: {duration:.1f} s of 120 Hz motion mapped in {mapping_s:.2f} s '
              f'({duration / mapping_s:.0f}x real time; slowest trial {slowest:.0f}x; bar 10x: '
              f'{"met" if slowest >= 10 else "NOT met"}); with BVH parsing and filtering '
              f'{wall:.1f} s')
    print(timing)
    args.out.mkdir(parents=True, exist_ok=True)
    lines = ['# Human → robot mapping of the CMU data', '',
             *table, '', *[f'- {line}' for line in summary + [timing]]]
    if args.branches:
        survey = survey_table(mapped, robot, params)
        print('\n'.join(survey))
        lines += ['', '## The eight IK branches (same offsets and scale, all trials)', '',
                  *survey]
    (args.out / 'mapping_bars.md').write_text('\n'.join(lines) + '\n', encoding='utf-8')
    with (args.out / 'mapping_bars.csv').open('w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f'tables: {args.out / "mapping_bars.md"}, {args.out / "mapping_bars.csv"}')
    if not args.no_plot and args.demo in mapped:
        motion, whole, approach = mapped[args.demo]
        print(f'figure: {plot_demonstration(motion, whole, approach, robot, args.out)}')
    return 0


if __name__ == '__main__':
    sys.exit(main())

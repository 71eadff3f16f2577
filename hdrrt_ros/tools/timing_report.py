r"""Fit the human timing model to the demonstrations and write it with its leave-one-out report.

Reads the approach phases in ``--demonstrations`` (``bags/demonstrations``:
whatever they hold, so a re-cut of the phases is refitted by the next
``hdrrt_regenerate``), fits :func:`hdrrt_ros.core.human_timing.fit_human_timing`
against TOPP-RA under the robot's joint limits and writes

* ``--model`` (``config/timing/human_timing.yaml``): the model the planner
  and the evaluator load, with the leave-one-out errors;
* ``--out``/``timing_loo.md`` (``docs/timing/timing_loo.md``): the
  leave-one-out tables.

Usage::

    hdrrt_timing_report --demonstrations bags/demonstrations \
        --model config/timing/human_timing.yaml --out docs/timing
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
import math
from pathlib import Path
import sys
from typing import Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..core.human_timing import (demonstration_peaks, demonstration_timing, DURATION_RULES,
                                 fit_human_timing, HumanTimingModel, LeaveOneOutReport,
                                 MEAN_SMOOTHINGS, model_yaml, PROFILE_FAMILIES)
from ..core.timing import JointLimits
from ..io.demonstrations import load_trials
from ..io.resources import find_share_file
from ..robot.limits import load_joint_limits
from ..robot.model import DualArmRobot

__all__ = ['DemonstrationLimits', 'fit_timing_model', 'limits_markdown', 'loo_markdown', 'main']

_HEADER = ('# Human timing model of hdrrt_ros.core.human_timing, fitted to the approach phases\n'
           '# of bags/demonstrations by hdrrt_timing_report (hdrrt_regenerate, step "timing").\n'
           '# Do not edit: regenerate. Leave-one-out tables: docs/timing/timing_loo.md.\n')

_PROFILE_LABELS = {'mean': 'mean of the others', 'minimum_jerk': 'minimum-jerk bell',
                   'fitted': 'beta bell fitted to the others', 'toppra': 'TOPP-RA (time-optimal)',
                   'constant_speed': 'constant speed'}
_DURATION_LABELS = {'linear': 'T = a + bL', 'power': 'T = cL^p', 'constant': 'T = mean T',
                    'toppra': 'TOPP-RA (time-optimal)',
                    'constant_speed': 'constant speed (L / mean speed)'}


#: Savitzky-Golay windows [s] of the demonstrations' peak velocities and accelerations.
PEAK_SMOOTHINGS = (0.1, 0.25)


@dataclass(frozen=True)
class DemonstrationLimits:
    """How far a demonstration's joint motion lies beyond the robot's limits.

    Attributes
    ----------
    name : str
    duration, length : float
        T [s] and L [rad] of :func:`~hdrrt_ros.core.human_timing.demonstration_timing`.
    velocity, acceleration : dict of float to ndarray of shape (n,)
        Largest |q̇_j| [rad/s] and |q̈_j| [rad/s²] per smoothing window [s]
        (:data:`PEAK_SMOOTHINGS`).
    """

    name: str
    duration: float
    length: float
    velocity: dict
    acceleration: dict

    def stretch(self, limits: JointLimits, smoothing_s: float) -> float:
        """Return the uniform slow-down k that brings the motion within ``limits``."""
        return max(1.0, float(np.max(self.velocity[smoothing_s] / limits.velocity)),
                   math.sqrt(float(np.max(self.acceleration[smoothing_s]
                                          / limits.acceleration))))


def fit_timing_model(demonstrations: Path, joint_limits: Path | None = None
                     ) -> tuple[HumanTimingModel, LeaveOneOutReport | None]:
    """Fit the model to the demonstration bags under ``demonstrations``.

    Raises
    ------
    HdrrtError
        An unreadable bag, no demonstration, or unusable limits.
    """
    model, report, _, _ = _fit(demonstrations, joint_limits)
    return model, report


def _fit(demonstrations: Path, joint_limits: Path | None
         ) -> tuple[HumanTimingModel, LeaveOneOutReport | None, list[DemonstrationLimits],
                    JointLimits]:
    robot = DualArmRobot()
    names = tuple(robot.joint_names)
    limits_file = joint_limits if joint_limits is not None and joint_limits.is_file() \
        else find_share_file('config/joint_limits.yaml')
    limits = load_joint_limits(limits_file, names, robot.velocity_limit)
    trials = load_trials(str(demonstrations), roles=('demonstration', 'task_*'),
                         joint_names=names)
    demos = [demonstration_timing(t.name, t.times, t.q) for t in trials]
    peaks = []
    for t, d in zip(trials, demos):
        both = {w: demonstration_peaks(t.times, t.q, w) for w in PEAK_SMOOTHINGS}
        peaks.append(DemonstrationLimits(d.name, d.duration, d.length,
                                         {w: v for w, (v, _) in both.items()},
                                         {w: a for w, (_, a) in both.items()}))
    model, report = fit_human_timing(demos, limits)
    return model, report, peaks, limits


def limits_markdown(peaks: Sequence[DemonstrationLimits], limits: JointLimits,
                    report: LeaveOneOutReport | None) -> str:
    """Return the table of the demonstrations' peak joint velocities and accelerations."""
    head = '| | ' + ' | '.join(p.name for p in peaks) + ' |'
    sep = '|' + '---|' * (len(peaks) + 1)
    v_lim, a_lim = float(np.max(limits.velocity)), float(np.max(limits.acceleration))
    lines = ['## The demonstrations against the robot\'s limits', '',
             f'Largest joint velocity and acceleration of each phase (Savitzky-Golay '
             f'derivatives, cubic, over a window of the stated width), against the '
             f'robot\'s limits |q̇_j| ≤ '
             f'{v_lim:g} rad/s, |q̈_j| ≤ {a_lim:g} rad/s² (`config/joint_limits.yaml`, '
             f'scaling 1); k = the uniform slow-down that would bring the phase within '
             f'them, and its T/L then.', '', head, sep,
             '| T [s] / L [rad] | '
             + ' | '.join(f'{p.duration:.3f} / {p.length:.2f}' for p in peaks) + ' |']
    for w in PEAK_SMOOTHINGS:
        lines.append(f'| max \\|q̇_j\\| [rad/s], window {w:g} s | '
                     + ' | '.join(f'{float(np.max(p.velocity[w])):.2f} '
                                  f'({float(np.max(p.velocity[w] / limits.velocity)):.1f}×)'
                                  for p in peaks) + ' |')
        a_ratio = [float(np.max(p.acceleration[w] / limits.acceleration)) for p in peaks]
        lines.append(f'| max \\|q̈_j\\| [rad/s²], window {w:g} s | '
                     + ' | '.join(f'{float(np.max(p.acceleration[w])):.1f} ({r:.1f}×)'
                                  for p, r in zip(peaks, a_ratio)) + ' |')
        lines.append(f'| k, window {w:g} s (T/L then [s/rad]) | '
                     + ' | '.join(f'{p.stretch(limits, w):.2f} '
                                  f'({p.stretch(limits, w) * p.duration / p.length:.3f})'
                                  for p in peaks) + ' |')
    if report is not None and report.names == tuple(p.name for p in peaks):
        lines.append('| TOPP-RA on the phase\'s path: T [s] (T/L [s/rad]) | '
                     + ' | '.join(f'{t:.2f} ({t / p.length:.3f})' for t, p in
                                  zip(report.predicted_durations['toppra'], peaks)) + ' |')
    return '\n'.join(lines + [''])


def _row(label: str, values: np.ndarray, fmt: str = '{:.3f}') -> str:
    cells = ' | '.join(fmt.format(v) for v in values)
    mean = np.nanmean(values) if np.any(np.isfinite(values)) else math.nan
    return f'| {label} | {cells} | {fmt.format(mean)} |'


def _family_text(model: HumanTimingModel, report: LeaveOneOutReport | None) -> str:
    if model.profile_family == 'mean' and report is not None:
        d, w = report.mean_smoothing
        return f'the mean of the phases, Legendre degree {d}, at rest within w = {w:g}'
    return f'beta bell α = {model.alpha:.3f}, β = {model.beta:.3f}'


def loo_markdown(model: HumanTimingModel, report: LeaveOneOutReport | None) -> str:
    """Return the leave-one-out tables as markdown."""
    lines = ['# Human timing: leave-one-out test', '',
             'Written by `hdrrt_timing_report` (`hdrrt_regenerate`, step `timing`) from '
             '`bags/demonstrations`; the model is `config/timing/human_timing.yaml` '
             '(method: `hdrrt_ros.core.human_timing`, discussion: `docs/timing.md`).', '',
             f'Model kept: profile **{model.profile_family}** ({_family_text(model, report)}), '
             f'duration rule **{model.duration_rule}** '
             f'(coefficients {", ".join(f"{c:.4g}" for c in model.duration_coefficients)}); '
             f'demonstrated L ∈ [{model.length_range[0]:.3f}, {model.length_range[1]:.3f}] '
             f'rad, T/L ∈ [{model.duration_per_length_range[0]:.4f}, '
             f'{model.duration_per_length_range[1]:.4f}] s/rad.', '']
    if report is None:
        return '\n'.join(lines + ['A single demonstration: no leave-one-out test.', ''])
    head = '| candidate | ' + ' | '.join(report.names) + ' | mean |'
    sep = '|' + '---|' * (len(report.names) + 2)
    lines += ['Held-out demonstrations: '
              + ', '.join(f'{n} (T = {t:.3f} s, L = {ell:.3f} rad)'
                          for n, t, ell in zip(report.names, report.durations, report.lengths))
              + '.', '',
              '## Profile: RMS error of the normalised speed profile σ(τ)', '', head, sep]
    for key in (*PROFILE_FAMILIES, 'toppra', 'constant_speed'):
        lines.append(_row(_PROFILE_LABELS[key], report.profile_rms[key]))
    deg, taper = report.mean_smoothing
    lines += ['', f'The mean of the others is smoothed (Legendre degree d) and brought to rest '
              f'within w of both ends (`rest_profile`); the leave-one-out kept d = {deg}, '
              f'w = {taper:g} (the largest mean correlation, next section):', '', head, sep]
    for d, w in MEAN_SMOOTHINGS:
        lines.append(_row(f'mean, d = {d}, w = {w:g}', report.profile_rms[f'mean_d{d}_w{w:g}']))
    lines += ['', '## Profile: correlation with the held-out σ(τ) (NaN: a constant)', '',
              f'The score that chooses the profile (family, smoothing): kept '
              f'**{report.profile_choice}**.', '', head, sep]
    for key in (*PROFILE_FAMILIES, 'toppra', 'constant_speed'):
        lines.append(_row(_PROFILE_LABELS[key], report.profile_correlation[key]))
    for d, w in MEAN_SMOOTHINGS:
        lines.append(_row(f'mean, d = {d}, w = {w:g}',
                          report.profile_correlation[f'mean_d{d}_w{w:g}']))
    if report.mean_correlation is not None:
        lines.append(_row('the held-out phase against the mean of all (itself included)',
                          report.mean_correlation))
    lines += ['', '## Duration: |T_pred − T| [s]', '', head, sep]
    for key in (*DURATION_RULES, 'toppra', 'constant_speed'):
        lines.append(_row(_DURATION_LABELS[key], report.duration_error[key]))
    kept_p, kept_d = report.profile_choice, report.duration_choice
    p_wins = [bool(report.profile_rms[kept_p][i] < min(
        report.profile_rms['toppra'][i], report.profile_rms['constant_speed'][i]))
        for i in range(len(report.names))]
    c_wins = [bool(report.profile_correlation[kept_p][i] > report.profile_correlation['toppra'][i])
              for i in range(len(report.names))]
    d_wins = [bool(report.duration_error[kept_d][i] < min(
        report.duration_error['toppra'][i], report.duration_error['constant_speed'][i]))
        for i in range(len(report.names))]
    lines += ['', '## Does the kept model beat both baselines on each held-out demonstration?',
              '', head.replace(' mean |', ' all |'), sep,
              '| profile (RMS) | ' + ' | '.join('yes' if w else 'no' for w in p_wins)
              + f' | {"yes" if all(p_wins) else "no"} |',
              '| profile (correlation; TOPP-RA only: constant speed has none) | '
              + ' | '.join('yes' if w else 'no' for w in c_wins)
              + f' | {"yes" if all(c_wins) else "no"} |',
              '| duration | ' + ' | '.join('yes' if w else 'no' for w in d_wins)
              + f' | {"yes" if all(d_wins) else "no"} |', '']
    return '\n'.join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``hdrrt_timing_report``: 0 on success, 1 on an error."""
    ap = argparse.ArgumentParser(prog='hdrrt_timing_report',
                                 description=__doc__.split('\n\n')[0])
    ap.add_argument('--demonstrations', type=Path, default=Path('bags/demonstrations'))
    ap.add_argument('--joint-limits', type=Path, default=Path('config/joint_limits.yaml'))
    ap.add_argument('--model', type=Path, default=Path('config/timing/human_timing.yaml'))
    ap.add_argument('--out', type=Path, default=Path('docs/timing'))
    args = ap.parse_args(argv)
    try:
        model, report, peaks, limits = _fit(args.demonstrations, args.joint_limits)
    except HdrrtError as err:
        print(f'hdrrt_timing_report: {err}', file=sys.stderr)
        return 1
    args.model.parent.mkdir(parents=True, exist_ok=True)
    args.model.write_text(model_yaml(model, report, _HEADER), encoding='utf-8')
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / 'timing_loo.md').write_text(
        loo_markdown(model, report) + '\n' + limits_markdown(peaks, limits, report),
        encoding='utf-8')
    print(f'Saved to `{args.model}` and `{args.out / "timing_loo.md"}`')
    return 0


if __name__ == '__main__':
    sys.exit(main())

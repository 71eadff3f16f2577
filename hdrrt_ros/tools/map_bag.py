"""Map raw tracker bags onto the dual-UR5 robot: demonstration bags (Sec. III-A of [1]).

Reads a raw tracker bag (``hdrrt_bvh2bag``), maps the wrist poses by IK
(:mod:`hdrrt_ros.capture.mapping`) and writes a demonstration bag with
sensor_msgs/JointState on ``/demonstration/joint_states`` (the robot's 12
joints, positions and finite-difference velocities). The custom data keeps
the calibration and source of the raw bag and adds the mapping report (the
mapping bars per arm). Each bag is mapped with the operator calibration it
carries (hand alignment included). ``--approach`` keeps only the approach
phase of a task trial, rest → two-handed working pose, cut rest to rest in
the joint motion (:func:`hdrrt_ros.capture.approach.segment_rest_to_rest` on
the whole trial's mapping, from the reach of
:func:`~hdrrt_ros.capture.approach.segment_approach`; the cut and its
start/end speed ratios go into the source metadata): the demonstrations of
the assembly task.

The bars of a right mapping (:meth:`~hdrrt_ros.capture.mapping_report.MappingReport.failed_bars`):
every sample within 1 mm / 0.5° of its target (99 % for a whole trial, all
for an approach phase), no IK branch switch, no step off the arm's
first-order response J⁻¹Δx, no joint step above ``max_joint_step_rad``.
A trial that misses a bar, cannot be mapped (a joint that would jump by 2π)
or, with ``--approach``, is no task trial or has no rest → two-handed
approach, is reported with the reason and gets no bag (``--keep-failed``
writes the bag of a trial that misses a bar anyway). Every trial is tried:
one line per trial, on stdout when it is mapped right, on stderr (with each
failed bar or the error) when not, then a summary line on stderr. The exit
status is 0 when all trials are mapped right, 1 otherwise, 2 on a usage
error.

Usage::

    hdrrt_map_bag bags/raw/*/ --out bags/mapped
    hdrrt_map_bag bags/raw/62_01 bags/raw/62_02 --approach --out bags/demonstrations
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path
import sys
from typing import Sequence

import numpy as np
import yaml

from ..core.errors import HdrrtError
from ..capture.calibrate import calibration_from_bag
from ..capture.calibration import MappingError
from ..capture.mapping import load_mapping_params, MappedMotion, Mapper
from ..capture.approach import RestParams, segment_approach, segment_rest_to_rest
from ..robot.model import DualArmRobot
from ..core.synergies import finite_difference_velocities
from ..io.bags import BagWriter, custom_yaml_mapping, read_custom_metadata
from ..io.demonstrations import DEMONSTRATION_TOPIC
from ..capture.trackers import arm_motion_from_bag
from .bvh2bag import TIME_BASE_NS

__all__ = ['APPROACH_ROLES', 'main', 'map_tracker_bag', 'min_within_fraction',
           'write_demonstration_bag']

#: Roles (``hdrrt_ros/source`` of the raw bag, from manifest.csv) of the task trials
#: whose approach phase ``--approach`` cuts; a prefix ending in ``*`` matches any suffix.
APPROACH_ROLES = ('task_*', 'extra_*')


def min_within_fraction(approach: bool) -> float:
    """Return the fraction of samples that must be within tolerance: 1 (approach) or 0.99."""
    return 1.0 if approach else 0.99


def _report_yaml(mapped: MappedMotion, approach: bool) -> str:
    """Return the mapping report as YAML at full float precision (every row of the report)."""
    report = mapped.report
    fraction = min_within_fraction(approach)
    return yaml.safe_dump({
        'trial': report.trial, 'segment': None if report.segment is None
        else [int(x) for x in report.segment],
        'samples': report.n_samples, 'duration_s': float(report.duration_s),
        'scale': float(report.scale), 'meets_bars': bool(report.meets(fraction)),
        'min_within_fraction': fraction,
        'failed_bars': list(report.failed_bars(fraction)),
        'slowdown_factor': float(report.slowdown_factor),
        'arms': [{k: v for k, v in row.items() if k not in ('elapsed_ms', 'realtime_x')}
                 for row in report.rows()],
    }, sort_keys=False)


def _role_matches(role: str, patterns: Sequence[str]) -> bool:
    return any(role.startswith(p[:-1]) if p.endswith('*') else role == p for p in patterns)


def map_tracker_bag(raw: Path, out: Path | None = None, *, approach: bool = False,
                    mapper: Mapper | None = None, robot: DualArmRobot | None = None,
                    rest: RestParams | None = None) -> tuple[Path, MappedMotion, dict]:
    """Map one raw tracker bag; write ``out/<name>`` unless ``out`` is None.

    The bag is mapped with the operator calibration it carries
    (:func:`~hdrrt_ros.capture.calibrate.calibration_from_bag`, hand alignment
    included). With ``approach`` the whole trial is mapped, its reach found
    (:func:`~hdrrt_ros.capture.approach.segment_approach`) and cut rest to
    rest in the joint motion
    (:func:`~hdrrt_ros.capture.approach.segment_rest_to_rest`); the bag holds
    that phase, with the joint values of the whole trial's mapping.

    Parameters
    ----------
    raw : Path
        Raw tracker bag directory.
    out : Path, optional
        Folder of the demonstration bag (``<raw name>`` or
        ``<raw name>_approach``); nothing is written when None.
    approach : bool
        Keep only the approach phase of a task trial, cut rest to rest.
    mapper : Mapper, optional
        The mapping; by default the shipped parameters and the calibration
        of the raw bag.
    robot : DualArmRobot, optional
        The robot of the default mapper.
    rest : RestParams, optional
        Thresholds of the rest-to-rest cut (defaults: θ = 8 %, 5 % edge window).

    Returns
    -------
    path : Path
        The demonstration bag (written only with ``out``).
    mapped : MappedMotion
    custom : dict of str to str
        The bag's custom data (source, calibration, mapping report).

    Raises
    ------
    MappingError
        With ``approach``, a trial whose role is not a task role
        (:data:`APPROACH_ROLES`).
    HdrrtError
        An unreadable raw bag, a trial without an approach phase
        (:class:`~hdrrt_ros.capture.bvh.MocapError`) or a joint that would
        jump by 2π (:class:`~hdrrt_ros.robot.ur_arm.JointLimitError`).
    """
    raw = Path(raw)
    custom = dict(read_custom_metadata(raw))
    source = custom_yaml_mapping(raw, custom, 'hdrrt_ros/source')
    role = str(source.get('role', 'unknown'))
    if approach and not _role_matches(role, APPROACH_ROLES):
        raise MappingError(
            f'{raw}: role {role!r} is no task trial: --approach cuts the rest → two-handed '
            f'working pose approach of task trials (roles {", ".join(APPROACH_ROLES)}, from '
            'the manifest.csv beside the BVH file, which bvh2bag copies into the bag)')
    motion = arm_motion_from_bag(raw)
    if mapper is None:
        robot = robot or DualArmRobot()
        mapper = Mapper(robot, calibration_from_bag(raw), load_mapping_params())
    if approach:
        whole = mapper.map_motion(motion)
        cut = segment_rest_to_rest(whole.q, whole.times, segment_approach(motion), rest)
        mapped = mapper.map_motion(motion, (cut.start, cut.end), q_seed=whole.q[cut.start])
        source = dict(source, role='demonstration', task='assembly (approach phase of a '
                      'bimanual bolt/screwing trial, rest to rest)',
                      segment_samples=[cut.start, cut.end],
                      reach_samples=[int(cut.reach.start), int(cut.reach.end)],
                      rest_to_rest={'rest_at_start': cut.rest_at_start,
                                    'rest_at_end': cut.rest_at_end,
                                    'start_speed_ratio': round(cut.start_ratio, 6),
                                    'end_speed_ratio': round(cut.end_ratio, 6),
                                    'peak_joint_speed_rad_s': round(cut.peak_speed, 6),
                                    'params': dataclasses.asdict(rest or RestParams())})
    else:
        mapped = mapper.map_motion(motion)
    custom['hdrrt_ros/source'] = yaml.safe_dump(source, sort_keys=False)
    custom['hdrrt_ros/mapping_report'] = _report_yaml(mapped, approach)
    custom['hdrrt_ros/raw_bag'] = raw.name
    name = f'{raw.name}_approach' if approach else raw.name
    path = (out if out is not None else raw.parent) / name
    if out is not None:
        write_demonstration_bag(path, mapped, custom)
    return path, mapped, custom


def write_demonstration_bag(path: Path, mapped: MappedMotion, custom: dict) -> Path:
    """Write a mapped motion as a demonstration bag (``path`` must not exist); return it.

    ``/demonstration/joint_states``: one sensor_msgs/JointState per sample,
    positions and finite-difference velocities, stamped from
    :data:`~hdrrt_ros.tools.bvh2bag.TIME_BASE_NS` at the sample times.
    """
    times = mapped.times - mapped.times[0]
    velocities = finite_difference_velocities(mapped.q, times) if len(times) > 1 else \
        np.zeros_like(mapped.q)
    t_ns = TIME_BASE_NS + np.round(times * 1e9).astype(np.int64)
    with BagWriter(path, metadata=custom) as bag:
        bag.add_topic(DEMONSTRATION_TOPIC, 'sensor_msgs/msg/JointState')
        for k in range(len(times)):
            bag.write_joint_state(DEMONSTRATION_TOPIC, int(t_ns[k]), mapped.joint_names,
                                  mapped.q[k], velocities[k])
    return path


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_map_bag`` console script (exit status: module docstring)."""
    ap = argparse.ArgumentParser(prog='map_bag', description=__doc__.split('\n\n')[0])
    ap.add_argument('raw', nargs='+', type=Path, help='raw tracker bag directories')
    ap.add_argument('--out', type=Path, default=Path('bags/mapped'))
    ap.add_argument('--approach', action='store_true',
                    help='keep only the approach phase of task trials (assembly-task '
                         'demonstrations)')
    ap.add_argument('--keep-failed', action='store_true',
                    help='also write the bag of a trial that misses a bar (for inspection)')
    args = ap.parse_args(argv)
    try:
        robot = DualArmRobot()
        args.out.mkdir(parents=True, exist_ok=True)
    except (HdrrtError, OSError) as err:
        print(f'map_bag: {err}', file=sys.stderr)
        return 2
    fraction = min_within_fraction(args.approach)
    failed: list[str] = []
    total = len(args.raw)
    for n, raw in enumerate(args.raw, start=1):
        head = f'[{n}/{total}] {raw}'
        try:
            path, mapped, custom = map_tracker_bag(raw, None, approach=args.approach,
                                                   robot=robot)
            r = mapped.report
            misses = r.failed_bars(fraction)
            if not misses or args.keep_failed:
                write_demonstration_bag(args.out / path.name, mapped, custom)
        except (HdrrtError, OSError) as err:
            failed.append(Path(raw).name)
            print(f'{head}: FAILED, no bag written: {err}', file=sys.stderr, flush=True)
            continue
        within = ', '.join(f'{s} {100 * x.within_fraction:.2f} %' for s, x in r.sides.items())
        step = max(x.max_joint_step_rad for x in r.sides.values())
        summary = (f'{r.n_samples} samples, within 1 mm/0.5°: {within}; largest joint step '
                   f'{step:.3f} rad; {r.realtime_factor:.0f}x real time')
        if misses:
            failed.append(Path(raw).name)
            written = f'written to {args.out / path.name}' if args.keep_failed else \
                'no bag written'
            print(f'{head}: bars NOT met ({written}): {summary}', file=sys.stderr, flush=True)
            for line in misses:
                print(f'    failed bar: {line}', file=sys.stderr, flush=True)
        else:
            print(f'{head} -> {args.out / path.name}: bars met: {summary}', flush=True)
    if failed:
        print(f'map_bag: {len(failed)} of {total} trial(s) failed: {", ".join(failed)}',
              file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())

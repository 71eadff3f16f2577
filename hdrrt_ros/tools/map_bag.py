"""Map raw tracker bags onto the dual-UR5 robot: demonstration bags (Sec. III-A of [1]).

Reads a raw tracker bag (``bvh2bag``), maps the wrist poses by IK
(:mod:`hdrrt_ros.capture.mapping`) and writes a demonstration bag with
sensor_msgs/JointState on ``/demonstration/joint_states`` (the robot's 12
joints, positions and finite-difference velocities). The custom data keeps
the calibration and source of the raw bag and adds the mapping report (the
mapping bars per arm). ``--approach`` keeps only the approach phase
(rest → two-handed working pose, :func:`hdrrt_ros.capture.bvh.segment_approach`):
the demonstrations of the assembly task.

Usage::

    map_bag bags/raw/*/ --out bags/mapped
    map_bag bags/raw/62_01 bags/raw/62_02 --approach --out bags/demonstrations
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys
from typing import Sequence

import numpy as np
import yaml

from ..core.errors import HdrrtError
from ..capture.calibration import Calibration
from ..capture.mapping import load_mapping_params, MappedMotion, Mapper
from ..capture.approach import segment_approach
from ..robot.model import DualArmRobot
from ..core.synergies import finite_difference_velocities
from ..io.bags import BagWriter, custom_yaml_mapping, read_custom_metadata
from ..io.demonstrations import DEMONSTRATION_TOPIC
from ..capture.trackers import arm_motion_from_bag
from .bvh2bag import TIME_BASE_NS

__all__ = ['main', 'map_tracker_bag']


def _report_yaml(mapped: MappedMotion) -> str:
    report = mapped.report
    return yaml.safe_dump({
        'trial': report.trial, 'segment': None if report.segment is None
        else [int(x) for x in report.segment],
        'samples': report.n_samples, 'duration_s': round(report.duration_s, 4),
        'scale': round(report.scale, 6), 'meets_bars': bool(report.meets()),
        'slowdown_factor': round(float(report.slowdown_factor), 4),
        'arms': [{k: (round(v, 6) if isinstance(v, float) else v) for k, v in row.items()}
                 for row in report.rows()],
    }, sort_keys=False)


def map_tracker_bag(raw: Path, out: Path, *, approach: bool = False, mapper: Mapper | None = None,
                    robot: DualArmRobot | None = None) -> tuple[Path, MappedMotion]:
    """Map one raw tracker bag and write ``out/<name>``; return the bag and the mapping."""
    motion = arm_motion_from_bag(raw)
    if mapper is None:
        robot = robot or DualArmRobot()
        mapper = Mapper(robot, Calibration.from_motion(motion), load_mapping_params())
    segment = tuple(segment_approach(motion)) if approach else None
    mapped = mapper.map_motion(motion, segment)
    custom = dict(read_custom_metadata(raw))
    source = custom_yaml_mapping(raw, custom, 'hdrrt_ros/source')
    if approach:
        source = dict(source, role='demonstration', task='assembly (approach phase of a '
                      'bimanual bolt/screwing trial)', segment_samples=list(segment))
    custom['hdrrt_ros/source'] = yaml.safe_dump(source, sort_keys=False)
    custom['hdrrt_ros/mapping_report'] = _report_yaml(mapped)
    custom['hdrrt_ros/raw_bag'] = raw.name
    name = f'{raw.name}_approach' if approach else raw.name
    path = out / name
    times = mapped.times - mapped.times[0]
    velocities = finite_difference_velocities(mapped.q, times) if len(times) > 1 else \
        np.zeros_like(mapped.q)
    t_ns = TIME_BASE_NS + np.round(times * 1e9).astype(np.int64)
    with BagWriter(path, metadata=custom) as bag:
        bag.add_topic(DEMONSTRATION_TOPIC, 'sensor_msgs/msg/JointState')
        for k in range(len(times)):
            bag.write_joint_state(DEMONSTRATION_TOPIC, int(t_ns[k]), mapped.joint_names,
                                  mapped.q[k], velocities[k])
    return path, mapped


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``map_bag`` console script."""
    ap = argparse.ArgumentParser(prog='map_bag', description=__doc__.split('\n\n')[0])
    ap.add_argument('raw', nargs='+', type=Path, help='raw tracker bag directories')
    ap.add_argument('--out', type=Path, default=Path('bags/mapped'))
    ap.add_argument('--approach', action='store_true',
                    help='keep only the approach phase (assembly-task demonstrations)')
    args = ap.parse_args(argv)
    try:
        robot = DualArmRobot()
        args.out.mkdir(parents=True, exist_ok=True)
        failed = 0
        for n, raw in enumerate(args.raw, start=1):
            path, mapped = map_tracker_bag(raw, args.out, approach=args.approach, robot=robot)
            r = mapped.report
            ok = r.meets(1.0 if args.approach else 0.99)
            failed += not ok
            within = ', '.join(f'{s} {100 * x.within_fraction:.2f} %' for s, x in
                               r.sides.items())
            print(f'[{n}/{len(args.raw)}] {raw} -> {path}: {r.n_samples} samples, within '
                  f'1 mm/0.5°: {within}; bars {"met" if ok else "NOT met"}; '
                  f'{r.realtime_factor:.0f}x real time', flush=True)
    except (HdrrtError, OSError) as err:
        print(f'map_bag: {err}', file=sys.stderr)
        return 2
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())

"""Convert CMU BVH trials into raw tracker bags (Sec. III-A of [1]).

Each trial becomes a rosbag2 directory (metadata.yaml + MCAP) holding what
the paper's magnetic trackers and data gloves would give, in the human thorax
frame ``thorax`` (REP-103: x forward, y left, z up, origin between the
shoulders):

* ``/tracker/{left,right}_wrist``: geometry_msgs/PoseStamped, the wrist
  position and the hand orientation;
* ``/tracker/{left,right}_elbow``: geometry_msgs/PoseStamped, the elbow
  position (orientation: identity, not measured);
* ``/glove/{left,right}``: sensor_msgs/JointState. The CMU data has no finger
  data, so these messages carry time stamps and no joints (said in the bag's
  custom data too).

The subject calibration (shoulder positions, arm lengths) and the source
(file, SHA-256, role, mocap parameters) go into the bag's ``custom_data``.
Positions are low-passed (zero phase, 6 Hz) before an optional decimation to
``--rate`` (default: the native 120 Hz).

BVH files may be gzip-compressed (``.bvh.gz``, as shipped in ``data/mocap``);
the bag names the uncompressed file and the SHA-256 of its content, as
``SHA256SUMS`` and ``manifest.csv`` do.

Usage::

    hdrrt_bvh2bag [BVH or folder ...] --out bags/raw      # default input: the shipped data/mocap
"""

from __future__ import annotations

import argparse
import csv
import hashlib
from pathlib import Path
import sys
from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation
import yaml

from ..core.errors import HdrrtError
from ..capture.calibration import Calibration
from ..capture.bvh import bvh_files, bvh_name, default_mocap_dir, read_bvh_bytes, SIDES
from ..capture.motion import ArmMotion, load_arm_motion, MocapParams
from ..io.bags import BagWriter

__all__ = ['main', 'write_tracker_bag', 'calibration_of', 'TIME_BASE_NS']

#: Bag time of the first sample of every trial (2023-11-14T22:13:20Z): ros2
#: bag tools show dates, so trials do not start at the 1970 epoch.
TIME_BASE_NS = 1_700_000_000 * 10 ** 9
FRAME = 'thorax'
POSE = 'geometry_msgs/msg/PoseStamped'
JOINT_STATE = 'sensor_msgs/msg/JointState'


def calibration_of(motion: ArmMotion) -> dict:
    """Return the subject calibration measured on a trial, in the calibration file format.

    :meth:`Calibration.from_motion` (mean shoulder positions, segment lengths)
    as :meth:`Calibration.to_mapping` writes it, the one layout of calibration
    files, raw tracker bags and recorded bags; full float precision, so the
    mapping of a bag equals that of its BVH file.
    """
    data = Calibration.from_motion(motion).to_mapping()
    data['source'] = f'{bvh_name(str(motion.source))} (bvh2bag: mean shoulders, lengths)'
    return data


def _manifest(folder: Path) -> dict[str, dict[str, str]]:
    path = folder / 'manifest.csv'
    if not path.is_file():
        return {}
    with path.open(newline='') as fh:
        return {row['file']: row for row in csv.DictReader(fh)}


def _empty_joint_state(bag: BagWriter, t_ns: int):
    """Return a JointState without joints: a glove sample of data that has no fingers."""
    types = bag.typestore.types
    stamp = types['builtin_interfaces/msg/Time'](sec=t_ns // 10**9, nanosec=t_ns % 10**9)
    empty = np.zeros(0, dtype=np.float64)
    return types[JOINT_STATE](header=types['std_msgs/msg/Header'](stamp=stamp, frame_id=''),
                              name=[], position=empty, velocity=empty, effort=empty)


def write_tracker_bag(bvh: Path, out: Path, rate_hz: float,
                      params: MocapParams | None = None) -> tuple[Path, int]:
    """Write one raw tracker bag ``out/<trial>`` for a BVH file; return it and its samples.

    ``bvh`` may be gzip-compressed (``.bvh.gz``); its role and description
    come from the ``manifest.csv`` beside it, if any.
    """
    motion = load_arm_motion(bvh, params)
    name = bvh_name(bvh)
    step = max(1, int(round(1.0 / (rate_hz * motion.frame_time))))
    idx = np.arange(0, motion.n_samples, step)
    t_ns = TIME_BASE_NS + np.round(motion.times[idx] * 1e9).astype(np.int64)
    row = _manifest(bvh.parent).get(name, {})
    custom = {
        'hdrrt_ros/calibration': yaml.safe_dump(calibration_of(motion), sort_keys=False),
        'hdrrt_ros/source': yaml.safe_dump({
            'file': name, 'sha256': hashlib.sha256(read_bvh_bytes(bvh)).hexdigest(),
            'trial': motion.trial, 'role': row.get('role', 'unknown'),
            'description': row.get('cmu_description', ''),
            'database': 'CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)',
            'rate_hz': 1.0 / (step * motion.frame_time), 'source_rate_hz': 1.0 / motion.frame_time,
            'mocap_params': {k: getattr(motion.params, k) for k in
                             ('cutoff_hz', 'filter_order', 'filter', 'remove_flips',
                              'skip_frames', 'unit_m')},
            'hand_flips_removed': dict(motion.hand_flips),
        }, sort_keys=False),
        'hdrrt_ros/gloves': 'the CMU database has no finger data: /glove/* messages carry '
                            'time stamps and no joints',
    }
    path = out / motion.trial
    with BagWriter(path, metadata=custom) as bag:
        for side in SIDES:
            bag.add_topic(f'/tracker/{side}_wrist', POSE)
            bag.add_topic(f'/tracker/{side}_elbow', POSE)
            bag.add_topic(f'/glove/{side}', JOINT_STATE)
        quats = {s: Rotation.from_matrix(motion.arms[s].hand_rotation[idx]).as_quat()
                 for s in SIDES}
        identity = np.array([0.0, 0.0, 0.0, 1.0])
        for k, i in enumerate(idx):
            t = int(t_ns[k])
            for side in SIDES:
                arm = motion.arms[side]
                bag.write_pose_stamped(f'/tracker/{side}_wrist', t, FRAME, arm.wrist[i],
                                       quats[side][k])
                bag.write_pose_stamped(f'/tracker/{side}_elbow', t, FRAME, arm.elbow[i],
                                       identity)
                bag.write(f'/glove/{side}', t, _empty_joint_state(bag, t))
    return path, int(idx.size)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_bvh2bag`` console script."""
    ap = argparse.ArgumentParser(prog='hdrrt_bvh2bag', description=__doc__.split('\n\n')[0])
    ap.add_argument('bvh', nargs='*', type=Path,
                    help='BVH files (.bvh, .bvh.gz) or folders of them (default: the shipped '
                         'data/mocap)')
    ap.add_argument('--out', type=Path, default=Path('bags/raw'), help='output folder')
    ap.add_argument('--rate', type=float, default=120.0,
                    help='sample rate of the bags [Hz] (the CMU data is 120 Hz; at 60 Hz the '
                         'mapping meets the continuity bar on all but one step)')
    ap.add_argument('--cutoff', type=float, default=6.0, help='low-pass cut-off [Hz]')
    args = ap.parse_args(argv)
    try:
        files = bvh_files(args.bvh or [default_mocap_dir()])
    except HdrrtError as err:
        print(f'bvh2bag: {err}', file=sys.stderr)
        return 2
    if not files:
        print(f'bvh2bag: no .bvh or .bvh.gz file in {[str(p) for p in args.bvh]}',
              file=sys.stderr)
        return 2
    try:
        params = MocapParams(cutoff_hz=args.cutoff)
        args.out.mkdir(parents=True, exist_ok=True)
        for n, f in enumerate(files, start=1):
            path, samples = write_tracker_bag(f, args.out, args.rate, params)
            print(f'[{n}/{len(files)}] {f.name} -> {path} ({samples} samples)', flush=True)
    except (HdrrtError, OSError) as err:
        print(f'bvh2bag: {err}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())

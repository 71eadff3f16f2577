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

The operator calibration (shoulder positions, arm lengths, hand alignment:
``config/calibration/subject<id>.yaml``, made from the operator's calibration
motion by ``hdrrt_calibrate``; never measured per trial) and the source
(file, SHA-256, role, mocap parameters) go into the bag's ``custom_data``.
Positions are low-passed (zero phase, 6 Hz) before an optional decimation to
``--rate`` (default: the native 120 Hz).

BVH files may be gzip-compressed (``.bvh.gz``, as shipped in ``data/mocap``);
the bag names the uncompressed file and the SHA-256 of its content, as
``SHA256SUMS`` and ``manifest.csv`` do.

Usage::

    hdrrt_bvh2bag [BVH or folder ...] --out bags/raw      # default input: the shipped data/mocap
    hdrrt_bvh2bag my_subject.bvh --calibration my_subject.yaml --out bags/raw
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
from ..capture.calibration import Calibration, CalibrationError, load_operator_calibration
from ..capture.bvh import bvh_files, bvh_name, default_mocap_dir, read_bvh_bytes, SIDES
from ..capture.motion import ArmMotion, load_arm_motion, MocapParams
from ..io.bags import BagWriter

__all__ = ['main', 'write_tracker_bag', 'calibration_of', 'trial_calibration_of', 'TIME_BASE_NS']

#: Bag time of the first sample of every trial (2023-11-14T22:13:20Z): ros2
#: bag tools show dates, so trials do not start at the 1970 epoch.
TIME_BASE_NS = 1_700_000_000 * 10 ** 9
FRAME = 'thorax'
POSE = 'geometry_msgs/msg/PoseStamped'
JOINT_STATE = 'sensor_msgs/msg/JointState'


def calibration_of(motion: ArmMotion, calibration: Calibration | None = None) -> dict:
    """Return the operator calibration of a trial, in the calibration file format.

    The operator's own calibration (``config/calibration/subject<id>.yaml``,
    :func:`~hdrrt_ros.capture.calibration.load_operator_calibration`: shoulders,
    lengths and hand alignment from the operator's calibration motion) unless
    ``calibration`` is given; as :meth:`Calibration.to_mapping` writes it, the
    one layout of calibration files, raw tracker bags and recorded bags, at
    full float precision, so the mapping of a bag equals that of its BVH file.

    Raises
    ------
    CalibrationError
        If the trial's subject has no calibration file and none is given.
    """
    if calibration is None:
        if motion.subject is None:
            raise CalibrationError(f'{motion.source}: the file name has no <subject>_<take> '
                                   'id; give the operator calibration (--calibration)')
        calibration = load_operator_calibration(motion.subject)
    return calibration.to_mapping()


def trial_calibration_of(motion: ArmMotion) -> dict:
    """Return a calibration measured on the trial itself, without hand alignment.

    :meth:`Calibration.from_motion` (mean shoulders, segment lengths): for a
    subject without calibration data only (``--trial-calibration``); its hand
    frame is then used as it is, which the shipped hand-to-tool offsets (given
    in the anatomical hand frame) do not expect.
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
                      params: MocapParams | None = None, *,
                      calibration: Calibration | str | None = None) -> tuple[Path, int]:
    """Write one raw tracker bag ``out/<trial>`` for a BVH file; return it and its samples.

    ``bvh`` may be gzip-compressed (``.bvh.gz``); its role and description
    come from the ``manifest.csv`` beside it, if any. ``calibration``: the
    operator calibration to store (:func:`calibration_of`: the subject's
    shipped file by default), or ``'trial'`` for one measured on the trial
    (:func:`trial_calibration_of`).

    Raises
    ------
    CalibrationError
        No calibration of the trial's subject, or a bad ``calibration``.
    """
    motion = load_arm_motion(bvh, params)
    if isinstance(calibration, str):
        if calibration != 'trial':
            raise CalibrationError(f"calibration={calibration!r}: expected a Calibration, "
                                   "None or 'trial'")
        calibration_data = trial_calibration_of(motion)
    else:
        calibration_data = calibration_of(motion, calibration)
    name = bvh_name(bvh)
    step = max(1, int(round(1.0 / (rate_hz * motion.frame_time))))
    idx = np.arange(0, motion.n_samples, step)
    t_ns = TIME_BASE_NS + np.round(motion.times[idx] * 1e9).astype(np.int64)
    row = _manifest(bvh.parent).get(name, {})
    custom = {
        'hdrrt_ros/calibration': yaml.safe_dump(calibration_data, sort_keys=False),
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
    which = ap.add_mutually_exclusive_group()
    which.add_argument('--calibration', type=Path, default=None,
                       help='operator calibration YAML for every input (default: '
                            'config/calibration/subject<id>.yaml of each trial\'s subject)')
    which.add_argument('--trial-calibration', action='store_true',
                       help='measure shoulders and lengths on each trial, no hand alignment '
                            '(only for a subject without calibration data)')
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
        calibration = ('trial' if args.trial_calibration else
                       Calibration.from_yaml(args.calibration) if args.calibration else None)
        args.out.mkdir(parents=True, exist_ok=True)
        for n, f in enumerate(files, start=1):
            path, samples = write_tracker_bag(f, args.out, args.rate, params,
                                              calibration=calibration)
            print(f'[{n}/{len(files)}] {f.name} -> {path} ({samples} samples)', flush=True)
    except (HdrrtError, OSError) as err:
        print(f'bvh2bag: {err}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())

"""Raw tracker bags (wrist/elbow poses in the thorax frame) as core arm motions.

The inverse of :mod:`hdrrt_ros.tools.bvh2bag`: a raw tracker bag holds
``/tracker/{left,right}_wrist`` and ``/tracker/{left,right}_elbow``
(geometry_msgs/PoseStamped, frame ``thorax``) and the subject calibration in
its custom data. :func:`arm_motion_from_bag` rebuilds the
:class:`~hdrrt_ros.capture.bvh.ArmMotion` the mapping takes, so bags and BVH
files are mapped by the same code.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation
import yaml

from ..io.bags import custom_yaml_mapping, read_custom_metadata, read_poses
from ..io.errors import BagDataError
from .bvh import SIDES
from .calibration import Calibration, CalibrationError
from .motion import ArmLengths, ArmMotion, ArmPoses, MocapParams

__all__ = ['arm_motion_from_bag', 'FINGER_AXIS', 'TRACKER_FRAME']

TRACKER_FRAME = 'thorax'
#: Finger direction in the hand frame of the CMU data (see capture.bvh).
FINGER_AXIS = {'left': np.array([1.0, 0.0, 0.0]), 'right': np.array([-1.0, 0.0, 0.0])}


def arm_motion_from_bag(path: str | os.PathLike[str]) -> ArmMotion:
    """Read a raw tracker bag into an :class:`ArmMotion` (already filtered poses).

    Raises
    ------
    BagError
        Missing topics, wrong frames, samples of the two arms that are not
        paired (different stamps), or a missing calibration.
    """
    path = Path(path)
    custom = read_custom_metadata(path)
    source = custom_yaml_mapping(path, custom, 'hdrrt_ros/source')
    try:
        cal = Calibration.from_mapping(
            custom_yaml_mapping(path, custom, 'hdrrt_ros/calibration', required=True),
            where=f'{path}: custom data "hdrrt_ros/calibration"')
        shoulders = {s: np.asarray(cal.shoulder[s], dtype=float) for s in SIDES}
        lengths = {s: ArmLengths(cal.upper_arm_m[s], cal.forearm_m[s]) for s in SIDES}
    except CalibrationError as err:
        raise BagDataError(str(err)) from err
    except (KeyError, TypeError, ValueError, yaml.YAMLError) as err:
        raise BagDataError(f'{path}: custom data "hdrrt_ros/calibration" missing or malformed '
                           f'({err}); expected a calibration (Calibration.to_mapping, as '
                           'bvh2bag and the recorder write it)') from err
    arms, times = {}, None
    for side in SIDES:
        wrist = read_poses(path, f'/tracker/{side}_wrist', expected_frame_id=TRACKER_FRAME)
        elbow = read_poses(path, f'/tracker/{side}_elbow', expected_frame_id=TRACKER_FRAME)
        if times is None:
            times = wrist.times_s
        for what, series in (('wrist', wrist), ('elbow', elbow)):
            if series.times_s.shape != times.shape or np.any(
                    np.abs(series.times_s - times) > 1e-6):
                raise BagDataError(f'{path}: /tracker/{side}_{what} samples are not paired '
                                   f'with /tracker/left_wrist (stamps differ)')
        n = times.size
        arms[side] = ArmPoses(
            shoulder=np.broadcast_to(shoulders[side], (n, 3)).copy(), elbow=elbow.positions,
            wrist=wrist.positions,
            hand_rotation=Rotation.from_quat(wrist.quaternions_xyzw).as_matrix(),
            finger_axis=FINGER_AXIS[side])
    n = times.size
    frame_time = float(np.median(np.diff(times))) if n > 1 else 0.0
    rel = times - times[0]
    return ArmMotion(
        source=str(path), trial=str(source.get('trial', path.name)),
        subject=cal.subject,
        times=rel, frame_time=frame_time, first_frame=0, arms=arms, raw=arms,
        flipped={s: np.zeros(n, dtype=bool) for s in SIDES},
        hand_flips={s: 0 for s in SIDES}, lengths=lengths,
        shoulder_width_m=float(np.linalg.norm(shoulders['left'] - shoulders['right'])),
        thorax_position=np.zeros((n, 3)), thorax_rotation=np.broadcast_to(np.eye(3), (n, 3, 3)),
        params=MocapParams())

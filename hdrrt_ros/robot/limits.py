"""Joint limits of the robot from a MoveIt ``joint_limits.yaml`` and the URDF.

:func:`load_joint_limits` reads the file the way MoveIt does (the file
augments the URDF); :func:`load_robot_joint_limits` reads the package's file
for a :class:`~hdrrt_ros.robot.model.DualArmRobot`. The result is the
:class:`~hdrrt_ros.core.timing.JointLimits` that time parameterisation uses.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from ..core.timing import JointLimits, JointLimitsError
from ..io.files import load_yaml_file
from ..io.resources import find_share_file

__all__ = ['MAX_JOINT_LIMITS_BYTES', 'load_joint_limits', 'load_robot_joint_limits']

#: Largest joint_limits.yaml accepted [bytes] (ours has 2 kB).
MAX_JOINT_LIMITS_BYTES = 1024 * 1024


def _limit_number(where: str, key: str, raw: Any) -> float:
    if isinstance(raw, bool) or not isinstance(raw, (int, float)) or not math.isfinite(raw) \
            or raw <= 0:
        raise JointLimitsError(f'{where}: {key}: expected a positive finite number, got {raw!r}')
    return float(raw)


def load_joint_limits(path: str | Path, joint_names: Sequence[str],
                      urdf_velocity: Sequence[float] | None = None) -> JointLimits:
    """Read velocity and acceleration limits from a MoveIt ``joint_limits.yaml`` file.

    The file holds ``joint_limits: {<joint>: {has_velocity_limits,
    max_velocity, has_acceleration_limits, max_acceleration, ...}}``. As in
    MoveIt, the file augments the URDF: a joint without a velocity limit in
    the file (``has_velocity_limits`` false or absent) keeps the URDF's, and
    a ``max_velocity`` above the URDF's is rejected. Acceleration limits are
    required (URDF has none and TOPP-RA needs them). Joints not in
    ``joint_names`` are ignored (such files often list gripper joints).

    Parameters
    ----------
    path : str or Path
        The YAML file.
    joint_names : sequence of str
        Joints to read, in the order of the returned arrays.
    urdf_velocity : sequence of float, optional
        The URDF's ``<limit velocity>`` of each joint [rad/s] (e.g.
        :attr:`DualArmRobot.velocity_limit`); without it no URDF check is made
        and every joint needs a velocity limit in the file.

    Raises
    ------
    JointLimitsError
        Naming the file and the joint for an unreadable file, a missing
        joint or key, a non-positive or non-finite number, or a velocity above
        the URDF's.
    """
    path = Path(path)
    names = tuple(joint_names)
    data, _ = load_yaml_file(path, error=JointLimitsError, max_bytes=MAX_JOINT_LIMITS_BYTES,
                             what='joint_limits.yaml')
    table = data.get('joint_limits') if isinstance(data, dict) else None
    if not isinstance(table, dict):
        raise JointLimitsError(f'{path}: expected a mapping "joint_limits: {{<joint>: ...}}" '
                               'at the top level (MoveIt joint_limits.yaml)')
    if urdf_velocity is not None:
        urdf_velocity = np.asarray(urdf_velocity, dtype=float)
        if urdf_velocity.shape != (len(names),):
            raise JointLimitsError(f'{path}: urdf_velocity has shape {urdf_velocity.shape}; '
                                   f'expected ({len(names)},), one per joint')
    velocity, acceleration = [], []
    for j, name in enumerate(names):
        entry = table.get(name)
        if not isinstance(entry, dict):
            missing = [n for n in names if not isinstance(table.get(n), dict)]
            raise JointLimitsError(f'{path}: joint_limits.{name}: missing (no mapping for '
                                   f'joint(s) {missing}); every joint of {list(names)} needs '
                                   'an entry')
        where = f'joint_limits.{name}'
        if entry.get('has_velocity_limits', False) is True:
            v = _limit_number(str(path), f'{where}.max_velocity', entry.get('max_velocity'))
            if urdf_velocity is not None and v > urdf_velocity[j] * (1 + 1e-12):
                raise JointLimitsError(
                    f'{path}: {where}.max_velocity = {v} rad/s exceeds the URDF velocity '
                    f'limit {urdf_velocity[j]} rad/s; use a value ≤ the URDF\'s')
        elif urdf_velocity is not None:
            v = float(urdf_velocity[j])
        else:
            raise JointLimitsError(f'{path}: {where}: has_velocity_limits is not true and no '
                                   'URDF velocity limit was given')
        if entry.get('has_acceleration_limits', False) is not True:
            raise JointLimitsError(f'{path}: {where}: has_acceleration_limits must be true with '
                                   'a max_acceleration [rad/s^2]; time parameterisation needs '
                                   'acceleration limits')
        a = _limit_number(str(path), f'{where}.max_acceleration', entry.get('max_acceleration'))
        velocity.append(v)
        acceleration.append(a)
    return JointLimits(names, np.array(velocity), np.array(acceleration), str(path))


def load_robot_joint_limits(robot: Any, path: str | Path | None = None) -> JointLimits:
    """Load the limits of a robot's joints (``config/joint_limits.yaml`` by default).

    Parameters
    ----------
    robot : DualArmRobot
        Gives ``joint_names`` and the URDF ``velocity_limit`` checked against.
    path : str or Path, optional
        A MoveIt joint_limits.yaml file; the package's one by default.
    """
    if path is None:
        path = find_share_file('config/joint_limits.yaml', JointLimitsError)
    return load_joint_limits(path, robot.joint_names, robot.velocity_limit)

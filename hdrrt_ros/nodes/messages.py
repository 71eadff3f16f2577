"""Conversions between ROS messages and the core's arrays, with input checks.

Joint vectors are matched **by name** to a node's joint order (the 12 joints
of :class:`~hdrrt_ros.robot.model.DualArmRobot`); the order in the message does
not matter. Every malformed input raises :class:`MessageError`, a
:class:`~hdrrt_ros.pipeline.error_codes.CodedError` that carries the MoveIt error
code of the answer and a message saying what was wrong and what was expected:

* ``INVALID_ROBOT_STATE`` (or the caller's code, e.g. ``GOAL_STATE_INVALID``):
  unknown, missing or duplicate joint names; names and positions of different
  lengths; a trajectory point with the wrong number of positions; NaN or inf
  positions.
* ``INVALID_MOTION_PLAN``: a trajectory without points; ``time_from_start``
  negative or not strictly increasing; arrays of inconsistent shapes given to
  :func:`trajectory_to_msg`.

A trajectory with a single point is valid: a geometric path of length 0
(the evaluator answers that Q_P is undefined for it, since Eq. (13) of [1]
divides by the path length L).

Durations are converted through integer nanoseconds, so that
:func:`seconds_to_duration` and :func:`duration_to_seconds` round-trip every
``builtin_interfaces/Duration`` to the nanosecond and times are compared
exactly.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import math
from typing import Any, Sequence

from builtin_interfaces.msg import Duration, Time
import numpy as np
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from ..pipeline.error_codes import CodedError, ErrorCode

__all__ = [
    'MessageError',
    'duration_to_ns',
    'duration_to_seconds',
    'ns_to_duration',
    'path_from_trajectory',
    'positions_by_name',
    'positions_from_joint_state',
    'seconds_to_duration',
    'trajectory_to_msg',
]

_NS = 1_000_000_000
_INT32 = (-2 ** 31, 2 ** 31 - 1)
_MAX_LISTED = 6


class MessageError(CodedError):
    """A message the node refuses: what was wrong and what was expected, with its code.

    Parameters
    ----------
    message : str
        What was wrong and what was expected.
    code : ErrorCode
        Code of the answer; ``INVALID_ROBOT_STATE`` by default
        (``GOAL_STATE_INVALID``, ``START_STATE_INVALID``, ``INVALID_MOTION_PLAN``
        where the caller says so).
    """

    def __init__(self, message: str, code: ErrorCode = ErrorCode.INVALID_ROBOT_STATE) -> None:
        super().__init__(code, message)


def _listed(items: Sequence[Any]) -> str:
    """Format a list for a message, shortened beyond a few items."""
    items = list(items)
    if len(items) <= _MAX_LISTED:
        return repr(items)
    return f'{items[:_MAX_LISTED]!r} ... ({len(items)} in all)'


def _expected(joint_names: Sequence[str]) -> str:
    return f'expected the {len(joint_names)} joints {list(joint_names)}'


def _index(names: Sequence[str], joint_names: Sequence[str], *, what: str,
           code: ErrorCode) -> np.ndarray:
    """Return, for each of ``joint_names``, its index in ``names``; check the names.

    O(len(names) + len(joint_names)): one pass with dictionaries and sets.
    """
    names = [str(n) for n in names]
    seen: dict[str, int] = {}
    duplicates: dict[str, None] = {}    # insertion-ordered set: O(1) membership
    for i, name in enumerate(names):
        if name in seen:
            duplicates[name] = None
        else:
            seen[name] = i
    if duplicates:
        raise MessageError(f'{what}: duplicate joint name(s) {_listed(duplicates)}; each joint '
                           f'must be named once ({_expected(joint_names)})', code)
    wanted = set(joint_names)
    unknown = [n for n in names if n not in wanted]
    if unknown:
        raise MessageError(f'{what}: unknown joint name(s) {_listed(unknown)}; '
                           f'{_expected(joint_names)}', code)
    missing = [n for n in joint_names if n not in seen]
    if missing:
        raise MessageError(f'{what}: missing joint(s) {_listed(missing)}; every one of the '
                           f'{len(joint_names)} joints must be named (got {len(names)}: '
                           f'{_listed(names)})', code)
    return np.fromiter((seen[n] for n in joint_names), dtype=np.intp, count=len(joint_names))


def _as_floats(values: Any) -> np.ndarray:
    """Return a message's float sequence (``array.array('d')`` or list) as a float array."""
    try:
        return np.frombuffer(values, dtype=np.float64)
    except (TypeError, ValueError):
        return np.asarray(list(values), dtype=np.float64)


def positions_by_name(names: Sequence[str], positions: Sequence[float],
                      joint_names: Sequence[str], *, what: str,
                      code: ErrorCode = ErrorCode.INVALID_ROBOT_STATE) -> np.ndarray:
    """Reorder named joint positions to ``joint_names``.

    Parameters
    ----------
    names : sequence of str
        Joint names in the message's order.
    positions : sequence of float
        Positions, one per name [rad].
    joint_names : sequence of str
        The node's joints, in the order of the returned vector.
    what : str
        What the values are (``'goal'``, ``'trajectory point 3'``), quoted in
        error messages.
    code : ErrorCode
        Code of the :class:`MessageError` raised for bad input.

    Returns
    -------
    ndarray of shape (len(joint_names),)
        The positions in ``joint_names`` order.

    Raises
    ------
    MessageError
        Names and positions of different lengths; duplicate, unknown or
        missing names; NaN or inf positions (the message names the joints).
    """
    values = _as_floats(positions)
    if len(names) != values.size:
        raise MessageError(f'{what}: {len(names)} joint names but {values.size} positions; '
                           f'expected one position per name', code)
    order = _index(names, joint_names, what=what, code=code)
    q = values[order]
    bad = ~np.isfinite(q)
    if np.any(bad):
        joints = [f'{joint_names[i]}={q[i]}' for i in np.flatnonzero(bad)]
        raise MessageError(f'{what}: non-finite position(s) {_listed(joints)}; expected finite '
                           f'joint values [rad]', code)
    return q.copy()


def positions_from_joint_state(msg: JointState, joint_names: Sequence[str], *, what: str,
                               code: ErrorCode = ErrorCode.INVALID_ROBOT_STATE) -> np.ndarray:
    """Return the positions of a ``sensor_msgs/JointState`` in ``joint_names`` order.

    Velocities and efforts are ignored. See :func:`positions_by_name` for the
    checks and the error raised.
    """
    return positions_by_name(list(msg.name), msg.position, joint_names, what=what, code=code)


def duration_to_ns(duration: Duration) -> int:
    """Return a ``builtin_interfaces/Duration`` as integer nanoseconds (exact)."""
    return int(duration.sec) * _NS + int(duration.nanosec)


def ns_to_duration(ns: int) -> Duration:
    """Return integer nanoseconds as a normalised ``builtin_interfaces/Duration``.

    Raises
    ------
    MessageError
        The value does not fit the message's int32 seconds
        (``INVALID_MOTION_PLAN``).
    """
    sec, nanosec = divmod(int(ns), _NS)
    if not _INT32[0] <= sec <= _INT32[1]:
        raise MessageError(f'duration of {ns} ns does not fit builtin_interfaces/Duration '
                           f'(int32 seconds); expected |t| < 2^31 s',
                           ErrorCode.INVALID_MOTION_PLAN)
    return Duration(sec=sec, nanosec=nanosec)


def duration_to_seconds(duration: Duration) -> float:
    """Return a ``builtin_interfaces/Duration`` in seconds.

    The float is the nearest to ``sec + nanosec·1e-9``;
    :func:`seconds_to_duration` gives the same Duration back (to the
    nanosecond) for every duration below about 10⁶ s.
    """
    return duration.sec + duration.nanosec / _NS


def seconds_to_duration(seconds: float) -> Duration:
    """Return seconds as a ``builtin_interfaces/Duration``, rounded to the nanosecond.

    Raises
    ------
    MessageError
        ``seconds`` is NaN, inf or outside the int32 range of the message
        (``INVALID_MOTION_PLAN``).
    """
    seconds = float(seconds)
    if not math.isfinite(seconds):
        raise MessageError(f'duration {seconds} s: expected a finite number of seconds',
                           ErrorCode.INVALID_MOTION_PLAN)
    sec = math.floor(seconds)
    # seconds − floor(seconds) is exact in binary floating point; only ×1e9 rounds
    return ns_to_duration(sec * _NS + round((seconds - sec) * _NS))


def path_from_trajectory(msg: JointTrajectory, joint_names: Sequence[str]
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Return (times, positions) of a ``trajectory_msgs/JointTrajectory``, by joint name.

    Only ``positions`` and ``time_from_start`` are read (velocities and
    accelerations are ignored): the geometric path and its timing.

    Parameters
    ----------
    msg : trajectory_msgs.msg.JointTrajectory
        The trajectory; its ``joint_names`` may be in any order.
    joint_names : sequence of str
        The node's joints, the column order of ``positions``.

    Returns
    -------
    times : ndarray of shape (p,)
        ``time_from_start`` of each point [s], strictly increasing.
    positions : ndarray of shape (p, n)
        Joint positions [rad], columns in ``joint_names`` order. A single
        point (p = 1) is a valid path of length 0.

    Raises
    ------
    MessageError
        Bad joint names, a point with the wrong number of positions or
        non-finite ones (``INVALID_ROBOT_STATE``); no points, a negative or not
        strictly increasing ``time_from_start`` (``INVALID_MOTION_PLAN``).
    """
    names = list(msg.joint_names)
    points: Sequence[JointTrajectoryPoint] = msg.points
    if len(points) == 0:
        raise MessageError('trajectory has no points; expected at least one point with '
                           f'{len(joint_names)} positions', ErrorCode.INVALID_MOTION_PLAN)
    order = _index(names, joint_names, what='trajectory joint_names',
                   code=ErrorCode.INVALID_ROBOT_STATE)
    n_names = len(names)
    rows = []
    for i, point in enumerate(points):
        values = _as_floats(point.positions)
        if values.size != n_names:
            raise MessageError(f'trajectory point {i}: {values.size} positions; expected '
                               f'{n_names}, one per joint name')
        rows.append(values)
    raw = np.vstack(rows)
    positions = raw[:, order]
    bad = ~np.isfinite(positions)
    if np.any(bad):
        i = int(np.flatnonzero(bad.any(axis=1))[0])
        joints = [f'{joint_names[j]}={positions[i, j]}' for j in np.flatnonzero(bad[i])]
        raise MessageError(f'trajectory point {i}: non-finite position(s) {_listed(joints)} '
                           f'({int(bad.any(axis=1).sum())} point(s) affected); expected finite '
                           f'joint values [rad]')
    ns = np.array([duration_to_ns(p.time_from_start) for p in points], dtype=np.int64)
    if ns[0] < 0:
        raise MessageError(f'trajectory point 0: time_from_start {ns[0] / _NS:.9f} s; '
                           f'expected >= 0', ErrorCode.INVALID_MOTION_PLAN)
    steps = np.diff(ns)
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise MessageError(f'trajectory point {i}: time_from_start {ns[i] / _NS:.9f} s after '
                           f'{ns[i - 1] / _NS:.9f} s at point {i - 1}; expected strictly '
                           f'increasing times', ErrorCode.INVALID_MOTION_PLAN)
    return ns / _NS, positions


def _matrix(name: str, values: Any, shape: tuple[int, int]) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.shape != shape:
        raise MessageError(f'trajectory_to_msg: {name} has shape {array.shape}; expected '
                           f'{shape} (points, joints)', ErrorCode.INVALID_MOTION_PLAN)
    return array


def trajectory_to_msg(joint_names: Sequence[str], times: Sequence[float], positions: Any,
                      velocities: Any = None, accelerations: Any = None, *,
                      stamp: Time | None = None, frame_id: str = '') -> JointTrajectory:
    """Build a ``trajectory_msgs/JointTrajectory`` from arrays.

    Parameters
    ----------
    joint_names : sequence of str
        Names of the n columns.
    times : array-like of shape (p,)
        ``time_from_start`` of each point [s] (rounded to the nanosecond).
    positions : array-like of shape (p, n)
        Joint positions [rad].
    velocities, accelerations : array-like of shape (p, n), optional
        [rad/s], [rad/s²]; left empty in the message when None.
    stamp : builtin_interfaces.msg.Time, optional
        ``header.stamp`` (zero when None: "start now", as MoveIt does).
    frame_id : str
        ``header.frame_id``.

    Raises
    ------
    MessageError
        Inconsistent shapes or times that do not fit a Duration
        (``INVALID_MOTION_PLAN``).
    """
    names = [str(n) for n in joint_names]
    t = np.asarray(times, dtype=float).reshape(-1)
    shape = (t.size, len(names))
    q = _matrix('positions', positions, shape)
    v = None if velocities is None else _matrix('velocities', velocities, shape)
    a = None if accelerations is None else _matrix('accelerations', accelerations, shape)
    msg = JointTrajectory(joint_names=names)
    if stamp is not None:
        msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    points = []
    for i in range(t.size):
        point = JointTrajectoryPoint(positions=q[i].tolist(),
                                     time_from_start=seconds_to_duration(t[i]))
        if v is not None:
            point.velocities = v[i].tolist()
        if a is not None:
            point.accelerations = a[i].tolist()
        points.append(point)
    msg.points = points
    return msg

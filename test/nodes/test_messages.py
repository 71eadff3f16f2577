"""Message conversions: joints by name, trajectories, durations, and every refusal."""

from __future__ import annotations

import math

from builtin_interfaces.msg import Duration, Time
import numpy as np
import pytest
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from hdrrt_ros.pipeline.error_codes import CodedError, ErrorCode
from hdrrt_ros.robot.description import ARM_JOINTS
from hdrrt_ros.nodes.messages import (duration_to_ns, duration_to_seconds, MessageError,
                                      ns_to_duration, path_from_trajectory, positions_by_name,
                                      positions_from_joint_state, seconds_to_duration,
                                      trajectory_to_msg)

JOINTS = [f'{s}_{j}' for s in ('left', 'right') for j in ARM_JOINTS]


def _shuffled(rng, q):
    perm = rng.permutation(len(JOINTS))
    return [JOINTS[i] for i in perm], q[perm]


def _trajectory(names, rows, times_ns):
    msg = JointTrajectory(joint_names=list(names))
    for row, t in zip(rows, times_ns):
        msg.points.append(JointTrajectoryPoint(positions=list(map(float, row)),
                                               time_from_start=ns_to_duration(t)))
    return msg


def test_positions_are_matched_by_name():
    rng = np.random.default_rng(1)
    q = rng.uniform(-3, 3, 12)
    names, values = _shuffled(rng, q)
    np.testing.assert_array_equal(
        positions_by_name(names, values, JOINTS, what='goal'), q)
    msg = JointState(name=names, position=values.tolist(), velocity=[1.0] * 12)
    np.testing.assert_array_equal(positions_from_joint_state(msg, JOINTS, what='start'), q)


@pytest.mark.parametrize('names, positions, match', [
    (JOINTS[:11] + ['gripper_joint'], [0.0] * 12, r"unknown joint name\(s\) \['gripper_joint'\]"),
    (JOINTS[:11], [0.0] * 11, r"missing joint\(s\) \['right_wrist_3_joint'\]"),
    (JOINTS + [JOINTS[3]], [0.0] * 13, r"duplicate joint name\(s\) \['left_wrist_1_joint'\]"),
    (JOINTS, [0.0] * 11, '12 joint names but 11 positions'),
    (JOINTS, [0.0] * 4 + [math.nan] + [0.0] * 6 + [math.inf],
     r"non-finite.*'left_wrist_2_joint=nan', 'right_wrist_3_joint=inf'"),
])
def test_bad_joint_vectors_are_refused_with_the_callers_code(names, positions, match):
    with pytest.raises(MessageError, match=match) as info:
        positions_by_name(names, positions, JOINTS, what='goal',
                          code=ErrorCode.GOAL_STATE_INVALID)
    assert info.value.code is ErrorCode.GOAL_STATE_INVALID
    assert str(info.value).startswith('goal: ')
    assert isinstance(info.value, CodedError)
    with pytest.raises(MessageError) as info:
        positions_by_name(names, positions, JOINTS, what='start')
    assert info.value.code is ErrorCode.INVALID_ROBOT_STATE


def test_trajectory_round_trip_by_name():
    rng = np.random.default_rng(2)
    p = 7
    q = rng.uniform(-3, 3, (p, 12))
    times = np.cumsum(rng.uniform(0.01, 0.5, p)) - 0.01
    msg = trajectory_to_msg(JOINTS, times, q, velocities=q * 0.5, stamp=Time(sec=3, nanosec=4),
                            frame_id='world')
    assert msg.header.frame_id == 'world' and msg.header.stamp.nanosec == 4
    assert list(msg.points[2].velocities) == (q[2] * 0.5).tolist()
    assert len(msg.points[0].accelerations) == 0
    # shuffle the columns in the message: the path comes back in JOINTS order
    perm = rng.permutation(12)
    msg.joint_names = [JOINTS[i] for i in perm]
    for point, row in zip(msg.points, q):
        point.positions = row[perm].tolist()
    t, path = path_from_trajectory(msg, JOINTS)
    np.testing.assert_array_equal(path, q)
    np.testing.assert_allclose(t, times, atol=1e-9, rtol=0)
    # one point is a valid path of length 0
    t, path = path_from_trajectory(_trajectory(JOINTS, q[:1], [0]), JOINTS)
    assert t.shape == (1,) and path.shape == (1, 12)


def _bad(msg, code, match):
    with pytest.raises(MessageError, match=match) as info:
        path_from_trajectory(msg, JOINTS)
    assert info.value.code is code, str(info.value)


def test_bad_trajectories_are_refused():
    rng = np.random.default_rng(3)
    q = rng.uniform(-1, 1, (4, 12))
    t = [0, 10, 20, 30]
    bad = ErrorCode.INVALID_ROBOT_STATE
    plan = ErrorCode.INVALID_MOTION_PLAN
    _bad(JointTrajectory(joint_names=JOINTS), plan, 'no points')
    _bad(_trajectory(['x'] + JOINTS[1:], q, t), bad,
         r"trajectory joint_names: unknown joint name\(s\) \['x'\]")
    _bad(_trajectory(JOINTS[:11] + [JOINTS[0]], q, t), bad, 'duplicate')
    _bad(_trajectory(JOINTS[:11], q[:, :11], t), bad, 'missing')
    short = _trajectory(JOINTS, q, t)
    short.points[2].positions = q[2, :11].tolist()
    _bad(short, bad, 'point 2: 11 positions; expected 12')
    nan = q.copy()
    nan[1, 5] = math.nan
    _bad(_trajectory(JOINTS, nan, t), bad, r"point 1: non-finite.*left_wrist_3_joint=nan")
    _bad(_trajectory(JOINTS, q, [0, 10, 10, 30]), plan, 'point 2.*strictly increasing')
    _bad(_trajectory(JOINTS, q, [0, 10, 5, 30]), plan, 'point 2.*strictly increasing')
    _bad(_trajectory(JOINTS, q, [-1, 10, 20, 30]), plan, 'point 0.*expected >= 0')
    with pytest.raises(MessageError, match=r'velocities has shape \(4, 11\)'):
        trajectory_to_msg(JOINTS, t, q, velocities=q[:, :11])


def test_durations_are_exact_to_the_nanosecond():
    rng = np.random.default_rng(4)
    ns = np.r_[rng.integers(-10**15, 10**15, 2000), 0, 1, -1, 10**9 - 1, 999_999_999_999]
    for value in ns.tolist():
        d = ns_to_duration(value)
        assert 0 <= d.nanosec < 10**9 and duration_to_ns(d) == value
        assert seconds_to_duration(duration_to_seconds(d)) == d, d
    assert seconds_to_duration(1.5) == Duration(sec=1, nanosec=500_000_000)
    assert seconds_to_duration(-0.25) == Duration(sec=-1, nanosec=750_000_000)
    assert seconds_to_duration(0.9999999999) == Duration(sec=1, nanosec=0)
    assert duration_to_seconds(Duration(sec=2, nanosec=1)) == 2.000000001
    for bad in (math.nan, math.inf, 2.0 ** 31):
        with pytest.raises(MessageError, match='expected'):
            seconds_to_duration(bad)

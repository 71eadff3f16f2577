"""CDR field readers: the struct fast path agrees with rosbags' deserialiser, both endians."""

from __future__ import annotations

import math

import numpy as np
import pytest
from rosbags.typesys import get_typestore, Stores

from hdrrt_ros.io.cdr import CdrError, read_header, read_joint_state, read_pose_stamped
from hdrrt_ros.io.errors import ConversionError

STORE = get_typestore(Stores.ROS2_JAZZY)
T = STORE.types


def _header(frame: str, sec: int = 12, nanosec: int = 345):
    return T['std_msgs/msg/Header'](stamp=T['builtin_interfaces/msg/Time'](sec=sec,
                                                                           nanosec=nanosec),
                                    frame_id=frame)


def _pose(frame: str, p, q):
    return T['geometry_msgs/msg/PoseStamped'](
        header=_header(frame),
        pose=T['geometry_msgs/msg/Pose'](
            position=T['geometry_msgs/msg/Point'](x=p[0], y=p[1], z=p[2]),
            orientation=T['geometry_msgs/msg/Quaternion'](x=q[0], y=q[1], z=q[2], w=q[3])))


@pytest.mark.parametrize('little_endian', [True, False])
@pytest.mark.parametrize('frame', ['thorax', 'th', 'a_longer_frame_name', ''])
def test_pose_stamped_fields(frame, little_endian):
    values = (0.1, -0.2, math.nan, 0.0, 0.6, 0.0, 0.8)
    data = bytes(STORE.serialize_cdr(_pose(frame, values[:3], values[3:]),
                                     'geometry_msgs/msg/PoseStamped',
                                     little_endian=little_endian))
    got = read_pose_stamped(data)
    assert got.stamp_ns == 12 * 10**9 + 345 and got.frame_id == frame
    np.testing.assert_array_equal(got.values, values)


@pytest.mark.parametrize('little_endian', [True, False])
def test_joint_state_values_in_order(little_endian):
    msg = T['sensor_msgs/msg/JointState'](
        header=_header('', sec=3, nanosec=0), name=['a', 'bcd', 'efghi'],
        position=np.array([1.0, 2.0, 3.0]), velocity=np.array([0.5]),
        effort=np.array([math.inf, -1.0]))
    data = bytes(STORE.serialize_cdr(msg, 'sensor_msgs/msg/JointState',
                                     little_endian=little_endian))
    got = read_joint_state(data)
    assert got.stamp_ns == 3 * 10**9
    np.testing.assert_array_equal(got.values, [1.0, 2.0, 3.0, 0.5, math.inf, -1.0])


def test_unreadable_bytes_are_conversion_errors():
    for data in (b'', b'\x00\x01\x00\x00xyz', b'\x00\x01\x00\x00' + b'\xff' * 20):
        with pytest.raises(CdrError):
            read_pose_stamped(data)
        with pytest.raises(ConversionError):
            read_joint_state(data)
    with pytest.raises(CdrError, match='little-endian'):
        read_header(b'\x00\x00\x00\x00' + bytes(16))

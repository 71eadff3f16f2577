"""Live mapping without ROS: synchroniser, input checks, counters and the recorder's parameters."""

from __future__ import annotations

from dataclasses import fields
import math
from pathlib import Path

import numpy as np
import pytest
from rosbags.typesys import get_typestore, Stores
import yaml

from hdrrt_ros.capture.live import (check_pose, joint_state_from_cdr, pose_from_cdr,
                                    read_calibration_text, RecorderError, RecorderParams,
                                    REJECTION_REASONS, StampSynchronizer)
from hdrrt_ros.core.errors import InvalidParameterError
from hdrrt_ros.io.files import check_writable_dir

REPO = Path(__file__).resolve().parents[2]
MS = 1_000_000
STORE = get_typestore(Stores.ROS2_JAZZY)


# --------------------------------------------------------------------------------------------
# Synchroniser and checks
# --------------------------------------------------------------------------------------------

def _sync(optional=(), **kw):
    kw = {'tolerance_ns': 2 * MS, 'max_wait_ns': 100 * MS, 'optional_timeout_ns': 500 * MS,
          **kw}
    return StampSynchronizer(['l', 'r'], optional, **kw)


def test_pairs_by_stamp_within_the_tolerance():
    sync = _sync()
    assert sync.add('l', 100 * MS, 'l0', 0) == []
    out = sync.add('r', 101 * MS, 'r0', 1)
    assert [(s.stamp_ns, s.items) for s in out] == [(100 * MS, {'l': 'l0', 'r': 'r0'})]
    # 3 ms apart: no pair; when the right passes the left's stamp, the left is unmatched
    assert sync.add('l', 200 * MS, 'l1', 2) == []
    assert sync.add('r', 203 * MS, 'r1', 3) == []
    assert sync.unmatched == {'l': 1}
    out = sync.add('l', 204 * MS, 'l2', 4)
    assert [s.items for s in out] == [{'l': 'l2', 'r': 'r1'}] and sync.n_open == 0


def test_emits_in_stamp_order_and_drops_late_items():
    sync = _sync()
    sync.add('l', 10 * MS, 'a', 0)
    sync.add('l', 20 * MS, 'b', 0)          # left runs ahead of right
    out = sync.add('r', 10 * MS, 'c', 0)
    assert [s.stamp_ns for s in out] == [10 * MS]
    out = sync.add('r', 20 * MS, 'd', 0)
    assert [s.stamp_ns for s in out] == [20 * MS]
    assert sync.add('r', 5 * MS, 'old', 0) == [] and sync.late == {'r': 1}


def test_optional_sources_are_awaited_while_present():
    sync = _sync(optional=('e',))
    # never seen: not awaited
    assert len(sync.add('l', 10 * MS, 1, 0)) == 0
    assert [s.items for s in sync.add('r', 10 * MS, 2, 0)] == [{'l': 1, 'r': 2}]
    # seen: the wrist pair waits for its elbow ...
    sync.add('e', 20 * MS, 'e1', 1 * MS)
    sync.add('l', 20 * MS, 3, 2 * MS)
    sync.add('r', 30 * MS, 5, 3 * MS)
    assert sync.add('r', 20 * MS, 4, 3 * MS) == []  # r is not in order: late for nothing yet
    # ... a pair whose elbow was skipped is emitted once the elbow passes its stamp
    sync = _sync(optional=('e',))
    sync.add('e', 10 * MS, 'e0', 0)
    sync.add('l', 10 * MS, 1, 0)
    assert sync.add('r', 10 * MS, 2, 0)[0].items == {'l': 1, 'r': 2, 'e': 'e0'}
    sync.add('l', 20 * MS, 3, 1 * MS)
    assert sync.add('r', 20 * MS, 4, 1 * MS) == []        # waits for e at 20 ms
    out = sync.add('e', 30 * MS, 'e2', 2 * MS)
    assert [s.items for s in out] == [{'l': 3, 'r': 4}]
    # ... and after max_wait (wall time) without it
    sync.add('l', 40 * MS, 5, 3 * MS)
    sync.add('r', 40 * MS, 6, 3 * MS)
    assert sync.expire(50 * MS) == []
    assert [s.items for s in sync.expire(104 * MS)] == [{'l': 5, 'r': 6}]
    # an optional source silent for longer than its timeout is no longer awaited
    sync.add('l', 50 * MS, 7, 700 * MS)
    assert [s.items for s in sync.add('r', 50 * MS, 8, 700 * MS)] == [{'l': 7, 'r': 8}]


def test_incomplete_groups_expire_as_unmatched():
    sync = _sync()
    sync.add('l', 10 * MS, 1, 0)
    assert sync.expire(50 * MS) == [] and sync.n_open == 1
    assert sync.expire(101 * MS) == [] and sync.n_open == 0 and sync.unmatched == {'l': 1}
    with pytest.raises(InvalidParameterError, match="unknown source 'x'"):
        sync.add('x', 0, 0, 0)


class _Pose:
    """Minimal stand-in of a geometry_msgs/PoseStamped (attribute access only)."""

    def __init__(self, frame='thorax', p=(0.1, 0.2, 0.3), q=(0.0, 0.0, 0.0, 1.0)):
        ns = type('NS', (), {})
        self.header = ns()
        self.header.frame_id = frame
        self.pose = ns()
        self.pose.position = ns()
        self.pose.orientation = ns()
        self.pose.position.x, self.pose.position.y, self.pose.position.z = p
        o = self.pose.orientation
        o.x, o.y, o.z, o.w = q


def test_check_pose_reasons():
    sample, reason, _ = check_pose(_Pose(), 'thorax')
    assert reason == '' and np.allclose(sample.position, [0.1, 0.2, 0.3])
    assert check_pose(_Pose(frame='world'), 'thorax')[1:] == (
        'frame_id', "frame_id 'world', expected 'thorax'")
    assert check_pose(_Pose(p=(math.nan, 0, 0)), 'thorax')[1] == 'non_finite'
    assert check_pose(_Pose(q=(0, 0, 0, math.inf)), 'thorax')[1] == 'non_finite'
    assert check_pose(_Pose(q=(0, 0, 0, 0.5)), 'thorax')[1] == 'quaternion'
    assert set(REJECTION_REASONS) >= {'non_finite', 'frame_id', 'quaternion', 'unmatched'}


def _pose_msg(frame, p, q, sec=12, nanosec=345):
    m = STORE.types
    return m['geometry_msgs/msg/PoseStamped'](
        header=m['std_msgs/msg/Header'](stamp=m['builtin_interfaces/msg/Time'](sec=sec,
                                                                               nanosec=nanosec),
                                        frame_id=frame),
        pose=m['geometry_msgs/msg/Pose'](position=m['geometry_msgs/msg/Point'](x=p[0], y=p[1],
                                                                               z=p[2]),
                                         orientation=m['geometry_msgs/msg/Quaternion'](
                                             x=q[0], y=q[1], z=q[2], w=q[3])))


@pytest.mark.parametrize('frame', ['thorax', 'th', 'a_longer_frame_name', ''])
def test_cdr_pose_check_agrees_with_check_pose(frame):
    for p, q in (((0.1, -0.2, 0.3), (0.0, 0.6, 0.0, 0.8)),
                 ((0.1, math.nan, 0.3), (0.0, 0.6, 0.0, 0.8)),
                 ((0.1, -0.2, 0.3), (0.0, 0.6, 0.0, 0.5))):
        msg = _pose_msg(frame, p, q)
        stamp, sample, reason, detail = pose_from_cdr(
            bytes(STORE.serialize_cdr(msg, 'geometry_msgs/msg/PoseStamped')), 'thorax')
        expected = check_pose(msg, 'thorax')
        assert stamp == 12 * 10**9 + 345
        assert (reason, detail) == expected[1:]
        if expected[0] is not None:
            np.testing.assert_array_equal(sample.position, expected[0].position)
            np.testing.assert_array_equal(sample.quaternion_xyzw, expected[0].quaternion_xyzw)
    assert pose_from_cdr(b'\x00\x01\x00\x00xyz', 'thorax')[2] == 'malformed'


def test_cdr_joint_state_check_covers_every_value():
    m = STORE.types
    cases = [([], [], [], ''), (['a', 'bcd', 'efghi'], [1.0, 2.0, 3.0], [0.5], ''),
             (['a'], [math.nan], [], 'non_finite'), (['x' * 7], [], [math.inf], 'non_finite')]
    for names, position, velocity, reason in cases:
        msg = m['sensor_msgs/msg/JointState'](
            header=m['std_msgs/msg/Header'](stamp=m['builtin_interfaces/msg/Time'](sec=3,
                                                                                   nanosec=0),
                                            frame_id=''),
            name=names, position=np.array(position, dtype=np.float64),
            velocity=np.array(velocity, dtype=np.float64), effort=np.zeros(0))
        data = bytes(STORE.serialize_cdr(msg, 'sensor_msgs/msg/JointState'))
        assert joint_state_from_cdr(data) == (3 * 10**9, reason), names
    assert joint_state_from_cdr(b'\x00\x01\x00\x00')[1] == 'malformed'


def test_parameter_file_holds_the_defaults():
    doc = yaml.safe_load((REPO / 'config' / 'recorder.yaml').read_text())
    values = doc['recorder']['ros__parameters']['recording']
    defaults = RecorderParams()
    assert set(values) == {f.name for f in fields(RecorderParams)}
    assert {k: getattr(defaults, k) for k in values} == values


def test_parameters_and_output_dir_are_checked(tmp_path):
    with pytest.raises(InvalidParameterError, match='left_wrist_topic'):
        RecorderParams(left_wrist_topic='bad topic')
    with pytest.raises(InvalidParameterError, match='bag_prefix'):
        RecorderParams(bag_prefix='a/b')
    with pytest.raises(InvalidParameterError, match='tracker_reliability'):
        RecorderParams(tracker_reliability='sometimes')
    assert check_writable_dir(str(tmp_path / 'new' / 'dir'), what='recording.output_dir',
                              error=RecorderError).is_dir()
    blocker = tmp_path / 'file'
    blocker.write_text('x')
    with pytest.raises(RecorderError, match=str(blocker / 'sub')):
        check_writable_dir(str(blocker / 'sub'), error=RecorderError)


def test_calibration_text_is_checked(tmp_path):
    with pytest.raises(RecorderError,
                       match='recording.calibration_file is empty.*hdrrt_calibrate'):
        read_calibration_text('', 'recording.calibration_file')
    (tmp_path / 'list.yaml').write_text('[1, 2]\n')
    with pytest.raises(RecorderError, match='expected a YAML mapping'):
        read_calibration_text(str(tmp_path / 'list.yaml'))
    # a relative path that does not exist here is found in the package share
    text = read_calibration_text('config/calibration/subject62.yaml')
    assert yaml.safe_load(text)['format_version'] == 1

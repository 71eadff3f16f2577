"""Fixtures of the bag tests."""

from __future__ import annotations

import pytest

from hdrrt_ros.io import BagWriter, write_joint_states, write_poses

from bagdata import CALIBRATION, JS_TOPIC, NAMES, POSE_TOPIC, REPORT, trajectory, unit_quaternions


@pytest.fixture()
def demo_bag(tmp_path, rng):
    """Return a finalised bag with joint states, poses and custom metadata."""
    t, q, dq = trajectory(rng)
    p = rng.uniform(-0.5, 0.5, (t.size, 3))
    quat = unit_quaternions(rng, t.size)
    path = tmp_path / 'demo'
    with BagWriter(path, metadata={'calibration': CALIBRATION}) as bag:
        write_joint_states(bag, JS_TOPIC, t, NAMES, q, dq)
        write_poses(bag, POSE_TOPIC, t, 'thorax', p, quat)
        bag.set_custom_data('mapping_report', REPORT)
    return path, dict(t=t, q=q, dq=dq, p=p, quat=quat)

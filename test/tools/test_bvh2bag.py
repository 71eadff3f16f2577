"""BVH → raw tracker bag: topics, frames, calibration, round trip."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
import yaml

from hdrrt_ros.capture.calibration import Calibration
from hdrrt_ros.capture.motion import load_arm_motion
from hdrrt_ros.io.bags import bag_topics, read_custom_metadata, read_poses
from hdrrt_ros.tools.bvh2bag import TIME_BASE_NS, main

#: The CMU motion capture shipped with the package (gzip-compressed BVH files).
DATA = Path(__file__).resolve().parents[2] / 'data' / 'mocap'


def test_raw_tracker_bag_round_trip(tmp_path):
    assert main([str(DATA / '79_08.bvh.gz'), '--out', str(tmp_path), '--rate', '60']) == 0
    bag = tmp_path / '79_08'
    topics = bag_topics(bag)
    assert set(topics) == {f'/tracker/{s}_{j}' for s in ('left', 'right')
                           for j in ('wrist', 'elbow')} | {'/glove/left', '/glove/right'}
    motion = load_arm_motion(DATA / '79_08.bvh.gz')
    wrist = read_poses(bag, '/tracker/left_wrist', expected_frame_id='thorax')
    n = (motion.n_samples + 1) // 2                      # 120 Hz → 60 Hz
    assert wrist.positions.shape == (n, 3) and topics['/glove/left'][1] == n
    np.testing.assert_allclose(wrist.positions, motion.arms['left'].wrist[::2], atol=1e-12)
    rot = Rotation.from_quat(wrist.quaternions_xyzw).as_matrix()
    np.testing.assert_allclose(rot, motion.arms['left'].hand_rotation[::2], atol=1e-9)
    # float64 seconds since the epoch resolve ~0.24 µs
    np.testing.assert_allclose(wrist.times_s - wrist.times_s[0], motion.times[::2],
                               atol=1e-6)
    assert round(wrist.times_s[0] * 1e9) == TIME_BASE_NS
    custom = read_custom_metadata(bag)
    cal = yaml.safe_load(custom['hdrrt_ros/calibration'])
    assert cal['format_version'] == 1
    assert cal['subject'] == '79' and cal['left']['shoulder'][1] > 0.15
    assert cal['left']['upper_arm_m'] == pytest.approx(0.270, abs=1e-3)
    assert Calibration.from_mapping(cal).subject == '79'      # the calibration file format
    assert 'no finger data' in custom['hdrrt_ros/gloves']
    assert yaml.safe_load(custom['hdrrt_ros/source'])['role'] == 'free'


def test_errors_are_reported(tmp_path, capsys):
    bad = tmp_path / 'bad.bvh'
    bad.write_text('HIERARCHY\nROOT Hips\n{\n')
    assert main([str(bad), '--out', str(tmp_path / 'out')]) == 2
    assert 'bad.bvh' in capsys.readouterr().err

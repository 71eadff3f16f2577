"""Raw tracker bag → demonstration bag: the same mapping as from the BVH file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from hdrrt_ros.capture.calibration import Calibration
from hdrrt_ros.capture.mapping import load_mapping_params, Mapper
from hdrrt_ros.capture.motion import load_arm_motion
from hdrrt_ros.robot.model import DualArmRobot
from hdrrt_ros.io.bags import read_custom_metadata
from hdrrt_ros.io.demonstrations import load_trial
from hdrrt_ros.capture.trackers import arm_motion_from_bag
from hdrrt_ros.tools import bvh2bag, map_bag

#: The CMU motion capture shipped with the package (gzip-compressed BVH files).
DATA = Path(__file__).resolve().parents[2] / 'data' / 'mocap'


def test_bag_mapping_equals_bvh_mapping(tmp_path):
    assert bvh2bag.main([str(DATA / '62_04.bvh.gz'), '--out', str(tmp_path / 'raw')]) == 0
    raw = tmp_path / 'raw' / '62_04'
    from_bag = arm_motion_from_bag(raw)
    from_bvh = load_arm_motion(DATA / '62_04.bvh.gz')
    np.testing.assert_allclose(from_bag.arms['right'].wrist, from_bvh.arms['right'].wrist,
                               atol=1e-12)
    robot = DualArmRobot()
    params = load_mapping_params()
    expected = Mapper(robot, Calibration.from_motion(from_bvh), params).map_motion(from_bvh)
    rc = map_bag.main([str(raw), '--out', str(tmp_path / 'mapped')])
    trial = load_trial(tmp_path / 'mapped' / '62_04', joint_names=robot.joint_names)
    np.testing.assert_allclose(trial.q, expected.q, atol=1e-7)
    assert trial.role == 'extra_screwing'          # manifest.csv: 62_04 is an extra trial
    report = yaml.safe_load(read_custom_metadata(tmp_path / 'mapped' / '62_04')
                            ['hdrrt_ros/mapping_report'])
    assert report['samples'] == len(trial.q)
    assert all(a['within_pct'] == 100.0 for a in report['arms'])
    assert rc == (0 if report['meets_bars'] else 1)
    # the approach phase alone: the assembly demonstrations
    map_bag.main([str(raw), '--approach', '--out', str(tmp_path / 'demos')])
    demo = load_trial(tmp_path / 'demos' / '62_04_approach')
    assert demo.role == 'demonstration' and 50 < len(demo.q) < len(trial.q)

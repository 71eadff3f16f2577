"""Raw tracker bag → demonstration bag: the same mapping as from the BVH file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from hdrrt_ros.capture.calibration import Calibration, load_operator_calibration
from hdrrt_ros.capture.mapping import load_mapping_params, Mapper, MappingParams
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
    # the bag carries the operator's calibration (62_22, hand alignment included)
    expected = Mapper(robot, load_operator_calibration('62'), params).map_motion(from_bvh)
    rc = map_bag.main([str(raw), '--out', str(tmp_path / 'mapped')])
    trial = load_trial(tmp_path / 'mapped' / '62_04', joint_names=robot.joint_names)
    np.testing.assert_allclose(trial.q, expected.q, atol=1e-7)
    # subject 62 maps as before the alignment: the offsets in the anatomical frame are the
    # CMU-frame offsets times subject 62's alignment (to their 6-decimal rounding)
    cmu_frame = MappingParams(left_hand_to_tool_rpy=(-0.0996, 0.3016, -0.0151),
                              right_hand_to_tool_rpy=(-0.0066, 0.4555, -0.0015))
    before = Mapper(robot, Calibration.from_motion(from_bvh), cmu_frame).map_motion(from_bvh)
    np.testing.assert_allclose(trial.q, before.q, atol=1e-4)
    assert trial.role == 'extra_screwing'          # manifest.csv: 62_04 is an extra trial
    report = yaml.safe_load(read_custom_metadata(tmp_path / 'mapped' / '62_04')
                            ['hdrrt_ros/mapping_report'])
    assert report['samples'] == len(trial.q)
    assert all(a['within_pct'] == 100.0 for a in report['arms'])
    assert all('kinematic_step_error' in a and 'max_joint_step_rad' in a
               for a in report['arms'])
    # a shipped trial is mapped right: exit 0, no failed bar
    assert rc == 0 and report['meets_bars'] and report['failed_bars'] == []
    # the approach phase alone: the assembly demonstrations
    assert map_bag.main([str(raw), '--approach', '--out', str(tmp_path / 'demos')]) == 0
    demo = load_trial(tmp_path / 'demos' / '62_04_approach')
    assert demo.role == 'demonstration' and 50 < len(demo.q) < len(trial.q)
    # cut rest to rest: the joint values are the whole trial's, the cut is in the metadata
    source = yaml.safe_load(demo.custom['hdrrt_ros/source'])
    first, last = source['segment_samples']
    np.testing.assert_allclose(demo.q, trial.q[first:last + 1], atol=1e-12)
    cut = source['rest_to_rest']
    assert cut['rest_at_end'] and cut['end_speed_ratio'] <= 0.08
    assert source['reach_samples'][0] >= first


def test_a_batch_reports_every_trial_and_fails_at_the_end(tmp_path, capsys):
    # 79_91 (football, a free movement) has a rest → hands-forward phase, but is no task
    assert bvh2bag.main([str(DATA / '79_91.bvh.gz'), str(DATA / '62_18.bvh.gz'),
                         '--out', str(tmp_path / 'raw')]) == 0
    capsys.readouterr()
    batch = [str(tmp_path / 'raw' / '79_91'), str(tmp_path / 'missing'),
             str(tmp_path / 'raw' / '62_18')]
    rc = map_bag.main(batch + ['--approach', '--out', str(tmp_path / 'demos')])
    out, err = capsys.readouterr()
    assert rc == 1
    lines = err.splitlines()
    assert lines[0].startswith('[1/3]') and "role 'free' is no task trial" in lines[0]
    assert 'no bag written' in lines[0]
    assert lines[1].startswith('[2/3]') and 'FAILED' in lines[1]
    assert lines[2] == 'map_bag: 2 of 3 trial(s) failed: 79_91, missing'
    assert out.startswith('[3/3]') and 'bars met' in out
    assert sorted(p.name for p in (tmp_path / 'demos').iterdir()) == ['62_18_approach']

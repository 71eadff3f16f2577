"""Raw tracker bag → demonstration bag: the same mapping as from the BVH file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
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
    assert all('kinematic_step_error' in a and 'max_joint_step_rad' in a
               for a in report['arms'])
    # a shipped trial is mapped right: exit 0, no failed bar
    assert rc == 0 and report['meets_bars'] and report['failed_bars'] == []
    # the approach phase alone: the assembly demonstrations
    assert map_bag.main([str(raw), '--approach', '--out', str(tmp_path / 'demos')]) == 0
    demo = load_trial(tmp_path / 'demos' / '62_04_approach')
    assert demo.role == 'demonstration' and 50 < len(demo.q) < len(trial.q)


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

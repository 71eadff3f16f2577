"""Calibration files from a raw tracker bag or a BVH file (``hdrrt_calibrate``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hdrrt_ros.capture.calibrate import calibrate, write_calibration
from hdrrt_ros.capture.calibration import Calibration
from hdrrt_ros.core.errors import HdrrtError
from hdrrt_ros.tools.calibrate import main

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / 'data' / 'mocap'


@pytest.mark.parametrize('subject, trial', [('62', '62_01'), ('79', '79_02')])
def test_shipped_files_are_what_the_raw_bags_hold(tmp_path, subject, trial):
    shipped = REPO / 'config' / 'calibration' / f'subject{subject}.yaml'
    out = tmp_path / 'c.yaml'
    assert main([str(REPO / 'bags' / 'raw' / trial), '-o', str(out)]) == 0
    assert out.read_text() == shipped.read_text()
    assert Calibration.from_yaml(shipped).subject == subject


def test_the_calibration_motion_gives_the_raw_bags_calibration_unrounded():
    # every raw bag of subject 62 carries the calibration made from 62_22
    from_bvh = calibrate(DATA / '62_22.bvh.gz')
    from_bag = calibrate(REPO / 'bags' / 'raw' / '62_01')
    assert from_bag.has_hand_alignment
    for side in ('left', 'right'):
        np.testing.assert_allclose(from_bvh.shoulder[side], from_bag.shoulder[side], atol=1e-12)
        assert abs(from_bvh.upper_arm_m[side] - from_bag.upper_arm_m[side]) <= 1e-12
        np.testing.assert_allclose(from_bvh.hand_alignment[side], from_bag.hand_alignment[side],
                                   atol=1e-12)


def test_bad_sources_and_existing_outputs_are_refused(tmp_path, capsys):
    (tmp_path / 'x.txt').write_text('x')
    with pytest.raises(HdrrtError, match='expected a raw tracker bag directory'):
        calibrate(tmp_path / 'x.txt')
    assert main([str(tmp_path), '-o', str(tmp_path / 'c.yaml')]) == 2
    assert 'metadata.yaml' in capsys.readouterr().err
    out = tmp_path / 'c.yaml'
    write_calibration(REPO / 'bags' / 'raw' / '62_01', out)
    with pytest.raises(HdrrtError, match='exists; give --force'):
        write_calibration(REPO / 'bags' / 'raw' / '62_01', out)
    write_calibration(REPO / 'bags' / 'raw' / '79_02', out, overwrite=True)
    assert Calibration.from_yaml(out).subject == '79'

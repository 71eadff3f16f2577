"""Per-operator calibration: the rule, the shipped calibration files, the bags that carry them."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest
import yaml

from hdrrt_ros.capture.bvh import SIDES
from hdrrt_ros.capture.calibrate import calibration_from_bag
from hdrrt_ros.capture.calibration import (Calibration, CalibrationError, hand_alignment,
                                           hand_frame_directions, load_operator_calibration,
                                           OPERATOR_CALIBRATIONS, operator_calibration,
                                           operator_calibration_file)
from hdrrt_ros.capture.motion import ArmLengths, ArmMotion, ArmPoses, load_arm_motion, MocapParams
from hdrrt_ros.io.bags import read_custom_metadata
from hdrrt_ros.robot.description import rpy_to_matrix
from hdrrt_ros.tools import bvh2bag
from hdrrt_ros.tools.calibrate import main as calibrate_tool

DATA = Path(__file__).resolve().parents[2] / 'data' / 'mocap'
#: The calibration motion of each shipped operator.
CALIBRATION_TRIALS = {'62': '62_22', '79': '79_69'}
FINGER_AXIS = {'left': np.array([1.0, 0.0, 0.0]), 'right': np.array([-1.0, 0.0, 0.0])}


def trial_file(trial: str) -> Path:
    return DATA / f'{trial}.bvh.gz'


def manifest() -> dict[str, dict[str, str]]:
    with (DATA / 'manifest.csv').open(newline='') as fh:
        return {row['trial']: row for row in csv.DictReader(fh)}


def _motion_with_forearm_in_hand(forearm_in_hand: dict, n: int = 60, seed: int = 0
                                 ) -> ArmMotion:
    """Return a motion whose forearm, seen from the hand frame, is a fixed vector per side."""
    rng = np.random.default_rng(seed)
    arms = {}
    for side, y in (('left', 0.18), ('right', -0.18)):
        shoulder = np.tile([0.0, y, 0.0], (n, 1))
        # a bent elbow moving about: upper arm down and out, forearm forward and up
        angle = np.linspace(0.3, 1.2, n)
        upper = np.column_stack([0.1 * np.sin(angle), np.zeros(n), -np.cos(0.3 * angle)])
        upper = 0.3 * upper / np.linalg.norm(upper, axis=1, keepdims=True)
        fore = np.column_stack([np.cos(angle), 0.2 * np.ones(n), np.sin(angle)])
        fore = 0.25 * fore / np.linalg.norm(fore, axis=1, keepdims=True)
        elbow, wrist = shoulder + upper, shoulder + upper + fore
        f = np.asarray(forearm_in_hand[side], dtype=float)
        f = f / np.linalg.norm(f)
        hand = np.empty((n, 3, 3))
        for k in range(n):
            # any hand rotation R with R f = the thorax forearm direction, random twist
            d = fore[k] / np.linalg.norm(fore[k])
            twist = rpy_to_matrix([rng.uniform(-math.pi, math.pi), 0.0, 0.0])
            hand[k] = _rotation_onto(np.array([1.0, 0, 0]), d) @ twist \
                @ _rotation_onto(f, np.array([1.0, 0, 0]))
        arms[side] = ArmPoses(shoulder, elbow, wrist, hand, FINGER_AXIS[side])
    times = np.arange(n) / 120.0
    return ArmMotion(
        source='99_01.bvh', trial='99_01', subject='99', times=times, frame_time=1.0 / 120.0,
        first_frame=1, arms=MappingProxyType(arms), raw=MappingProxyType(arms),
        flipped=MappingProxyType({s: np.zeros(n, dtype=bool) for s in SIDES}),
        hand_flips=MappingProxyType({s: 0 for s in SIDES}),
        lengths=MappingProxyType({s: ArmLengths(0.3, 0.25) for s in SIDES}),
        shoulder_width_m=0.36, thorax_position=np.zeros((n, 3)),
        thorax_rotation=np.broadcast_to(np.eye(3), (n, 3, 3)), params=MocapParams())


def _rotation_onto(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    from hdrrt_ros.capture.calibration import _minimal_rotation
    return _minimal_rotation(a / np.linalg.norm(a), b / np.linalg.norm(b))


def test_alignment_turns_the_mean_forearm_onto_the_finger_axis():
    forearm = {'left': [0.4, -0.1, 0.9], 'right': [-0.9, -0.3, -0.3]}
    motion = _motion_with_forearm_in_hand(forearm)
    directions = hand_frame_directions([motion])
    for side in SIDES:
        assert np.allclose(directions[side].forearm, np.array(forearm[side])
                           / np.linalg.norm(forearm[side]), atol=1e-9)
    align = hand_alignment([motion])
    for side in SIDES:
        R = align[side]
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-12) and np.linalg.det(R) > 0
        assert np.allclose(R @ directions[side].forearm, FINGER_AXIS[side], atol=1e-9)
        # the smallest such rotation: its axis is orthogonal to both directions
        axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
        assert abs(axis @ FINGER_AXIS[side]) < 1e-9
    with pytest.raises(CalibrationError, match='needs a reference'):
        hand_alignment([motion], method='anatomical')


def test_operator_calibration_holds_lengths_shoulders_and_alignment():
    motion = _motion_with_forearm_in_hand({'left': [0.3, 0.2, 0.9], 'right': [-1.0, 0.1, 0.2]})
    cal = operator_calibration([motion, motion])
    assert cal.subject == '99' and cal.has_hand_alignment
    assert cal.upper_arm_m['left'] == pytest.approx(0.3) and cal.forearm_m['right'] == 0.25
    assert np.allclose(cal.shoulder['left'], [0.0, 0.18, 0.0])
    back = Calibration.from_mapping(yaml.safe_load(cal.to_yaml()))
    for side in SIDES:
        assert np.allclose(back.hand_alignment[side], cal.hand_alignment[side], atol=1e-12)
    with pytest.raises(CalibrationError, match='at least one'):
        operator_calibration([])


def test_the_tpose_frame_carries_no_calibration():
    # frame 0 of the CMU conversion: the same pose and hand frames for both subjects, so a
    # per-operator alignment cannot come from it (62_22 "dynamic calibration" does)
    raw = MocapParams(skip_frames=0, filter=False, remove_flips=False)
    tpose = {t: load_arm_motion(trial_file(t), raw) for t in ('62_22', '79_69')}
    for side in SIDES:
        a, b = (tpose[t].arms[side].hand_rotation[0] for t in tpose)
        assert np.allclose(a, b, atol=1e-9)
        fore = tpose['62_22'].arms[side].wrist[0] - tpose['62_22'].arms[side].elbow[0]
        assert np.allclose(a.T @ fore / np.linalg.norm(fore), FINGER_AXIS[side], atol=1e-9)


def test_the_calibration_motions_are_the_shipped_ones():
    assert dict(OPERATOR_CALIBRATIONS) == CALIBRATION_TRIALS


@pytest.mark.parametrize('subject', sorted(CALIBRATION_TRIALS))
def test_shipped_operator_files_are_their_calibration_motions(subject):
    shipped = load_operator_calibration(subject)
    assert operator_calibration_file(subject).name == f'subject{subject}.yaml'
    fresh = operator_calibration([load_arm_motion(trial_file(CALIBRATION_TRIALS[subject]))])
    assert shipped.subject == subject and shipped.has_hand_alignment
    for side in SIDES:
        assert np.allclose(shipped.shoulder[side], fresh.shoulder[side], atol=1e-9)
        assert shipped.upper_arm_m[side] == pytest.approx(fresh.upper_arm_m[side], abs=1e-9)
        assert shipped.forearm_m[side] == pytest.approx(fresh.forearm_m[side], abs=1e-9)
        assert np.allclose(shipped.hand_alignment[side], fresh.hand_alignment[side],
                           atol=1e-9)
    # the manifest's segment lengths (left arm) within 1 mm
    row = manifest()[CALIBRATION_TRIALS[subject]]
    assert shipped.upper_arm_m['left'] == pytest.approx(float(row['upper_arm_m']), abs=1e-3)


def test_the_two_operators_hand_frames_differ_and_are_aligned():
    # measured on the calibration motions: the forearm sits 64° (left) and 27° (right) from
    # the finger axis in subject 62's hand frame, 31° and 28° in subject 79's, in other
    # directions (93° and 45° apart); the alignment turns both onto the finger axis
    directions = {s: hand_frame_directions([load_arm_motion(trial_file(t))])
                  for s, t in CALIBRATION_TRIALS.items()}
    for side, (lo, hi) in (('left', (85.0, 100.0)), ('right', (40.0, 50.0))):
        apart = math.degrees(math.acos(np.clip(
            directions['62'][side].forearm @ directions['79'][side].forearm, -1.0, 1.0)))
        assert lo < apart < hi, (side, apart)
        for subject in CALIBRATION_TRIALS:
            R = load_operator_calibration(subject).hand_alignment[side]
            assert np.allclose(R @ directions[subject][side].forearm, FINGER_AXIS[side],
                               atol=1e-6)


def test_missing_operator_says_how_to_make_one():
    with pytest.raises(CalibrationError, match='hdrrt_calibrate'):
        load_operator_calibration('12345')


def test_bvh2bag_stores_the_operator_calibration(tmp_path):
    assert bvh2bag.main([str(DATA / '79_08.bvh.gz'), '--out', str(tmp_path / 'raw'),
                         '--rate', '30']) == 0
    in_bag = calibration_from_bag(tmp_path / 'raw' / '79_08')
    shipped = load_operator_calibration('79')
    assert in_bag.has_hand_alignment and in_bag.source == shipped.source
    for side in SIDES:
        assert np.allclose(in_bag.hand_alignment[side], shipped.hand_alignment[side], atol=1e-12)
    # a subject without calibration data: measured on the trial, no alignment
    assert bvh2bag.main([str(DATA / '79_08.bvh.gz'), '--out', str(tmp_path / 'trial'),
                         '--rate', '30', '--trial-calibration']) == 0
    measured = yaml.safe_load(read_custom_metadata(tmp_path / 'trial' / '79_08')
                              ['hdrrt_ros/calibration'])
    assert 'hand_alignment_rpy' not in measured['left']


def test_calibrate_tool_writes_the_shared_file(tmp_path, capsys):
    out = tmp_path / 'op.yaml'
    assert calibrate_tool([str(DATA / '62_22.bvh.gz'), '-o', str(out)]) == 0
    assert "subject '62'" in capsys.readouterr().out
    written, shipped = Calibration.from_yaml(out), load_operator_calibration('62')
    assert out.read_text() == operator_calibration_file('62').read_text()
    for side in SIDES:
        assert np.allclose(written.hand_alignment[side], shipped.hand_alignment[side],
                           atol=1e-12)
    assert calibrate_tool([str(tmp_path / 'absent.bvh'), '-o', str(tmp_path / 'x.yaml')]) == 2

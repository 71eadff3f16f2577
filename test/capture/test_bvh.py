"""BVH parsing, forward kinematics and arm poses of the CMU motion capture (Sec. III-A of [1])."""

from __future__ import annotations

import csv
from functools import lru_cache
import gzip
import hashlib
import re
from pathlib import Path
import time

import numpy as np
import pytest
from scipy import signal
from scipy.spatial.transform import Rotation

from hdrrt_ros.capture import bvh as mocap
from hdrrt_ros.core.errors import HdrrtError, InvalidParameterError
from hdrrt_ros.capture.approach import ApproachParams, segment_approach
from hdrrt_ros.capture.bvh import (bvh_files, bvh_name, forward_kinematics, load_bvh,
                                   MocapError, read_bvh_bytes, SIDES)
from hdrrt_ros.capture.motion import (arm_motion, hand_flip_partner, load_arm_motion, lowpass,
                                      lowpass_rotations, MocapParams, remove_hand_flips)

#: The CMU motion capture shipped with the package (gzip-compressed BVH files).
DATA = Path(__file__).resolve().parents[2] / 'data' / 'mocap'

DEMONSTRATIONS = ('62_01', '62_02', '62_23', '62_04', '62_05')
#: (start, end) samples of the approach, as reported by tools/mocap_report.py.
APPROACH = {'62_01': (34, 285), '62_02': (84, 315), '62_23': (36, 242),
            '62_04': (166, 279), '62_05': (85, 204)}
#: Hand-frame flips found per (trial, side); every other series has none.
FLIPS = {('62_01', 'right'): 12, ('62_14', 'left'): 2}
#: Right-arm lengths (upper arm, forearm) [m]: manifest.csv lists the left arm only.
RIGHT_ARM = {'62': (0.29635, 0.20257), '79': (0.25339, 0.20913)}


def _manifest() -> list[dict]:
    with open(DATA / 'manifest.csv', newline='') as f:
        return list(csv.DictReader(f))


@lru_cache(maxsize=None)
def _bvh(trial: str) -> mocap.BvhMotion:
    return load_bvh(DATA / f'{trial}.bvh.gz')


@lru_cache(maxsize=None)
def _motion(trial: str, filtered: bool = True) -> mocap.ArmMotion:
    return arm_motion(_bvh(trial), MocapParams(filter=filtered))


def _steps(rotations: np.ndarray) -> np.ndarray:
    """Angles [rad] of the frame-to-frame rotations."""
    relative = np.einsum('fji,fjk->fik', rotations[:-1], rotations[1:])
    return np.linalg.norm(Rotation.from_matrix(relative).as_rotvec(), axis=1)


# --------------------------------------------------------------------------------------------
# Synthetic files
# --------------------------------------------------------------------------------------------

ARM_HIERARCHY = """HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT Spine1
  {
    OFFSET 0 2 0
    CHANNELS 3 Zrotation Yrotation Xrotation
%s  }
}
"""
ARM = """    JOINT {S}Arm
    {{
      OFFSET {x} 1 0
      CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT {S}ForeArm
      {{
        OFFSET {x} 0 0
        CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT {S}Hand
        {{
          OFFSET {x} 0 0
          CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT {S}FingerBase
          {{
            OFFSET 0 0 0
            CHANNELS 3 Zrotation Yrotation Xrotation
            End Site
            {{
              OFFSET {x} 0 0
            }}
          }}
        }}
      }}
    }}
"""


def _write_bvh(path: Path, hierarchy: str, motion: np.ndarray, frame_time: float = 1 / 120
               ) -> Path:
    rows = '\n'.join(' '.join(f'{v:.6f}' for v in row) for row in motion)
    path.write_text(f'{hierarchy}MOTION\nFrames: {len(motion)}\nFrame Time: {frame_time}\n'
                    f'{rows}\n')
    return path


def _arm_file(tmp_path: Path, rng: np.random.Generator, n: int = 60) -> Path:
    arms = ARM.format(S='Left', x=3) + ARM.format(S='Right', x=-3)
    motion = rng.uniform(-40.0, 40.0, (n, 6 + 3 + 8 * 3))
    return _write_bvh(tmp_path / 'synthetic.bvh', ARM_HIERARCHY % arms, motion)


# --------------------------------------------------------------------------------------------
# Parsing and forward kinematics
# --------------------------------------------------------------------------------------------

def test_parse_62_01_hierarchy_and_motion():
    bvh = _bvh('62_01')
    assert len(bvh.joints) == 31 and bvh.n_channels == 96
    assert bvh.n_frames == 1083 and bvh.frame_time == pytest.approx(1 / 120, rel=1e-4)
    root = bvh.joints[0]
    assert root.name == 'Hips' and root.parent == -1
    assert root.channels == ('Xposition', 'Yposition', 'Zposition',
                             'Zrotation', 'Yrotation', 'Xrotation')
    fore = bvh.joints[bvh.index('LeftForeArm')]
    assert bvh.joints[fore.parent].name == 'LeftArm'
    assert fore.offset == (5.27950, 0.0, 0.0)
    assert fore.channels == ('Zrotation', 'Yrotation', 'Xrotation')
    assert bvh.joints[bvh.index('LeftHandIndex1')].end_sites == ((0.53852, 0.0, 0.0),)
    assert bvh.channel_names[6] == 'LHipJoint.Zrotation'
    # first values of the T-pose frame 0 and of frame 1 as written in the file
    assert bvh.motion[0, :3].tolist() == [5.1638, 17.4712, -14.0208]
    assert bvh.motion[1, 3:6].tolist() == [-4.2192, 9.6753, 3.8859]


def test_forward_kinematics_euler_order_and_units(tmp_path, rng):
    path = _arm_file(tmp_path, rng)
    bvh = load_bvh(path)
    poses = forward_kinematics(bvh, unit_m=0.5, skip_frames=0)
    motion = bvh.motion
    # R = Rz·Ry·Rx for "Zrotation Yrotation Xrotation": scipy's intrinsic 'ZYX'
    hips = Rotation.from_euler('ZYX', motion[:, 3:6], degrees=True).as_matrix()
    spine = hips @ Rotation.from_euler('ZYX', motion[:, 6:9], degrees=True).as_matrix()
    arm = spine @ Rotation.from_euler('ZYX', motion[:, 9:12], degrees=True).as_matrix()
    np.testing.assert_allclose(poses.rotation('Hips'), hips, atol=1e-12)
    np.testing.assert_allclose(poses.rotation('Spine1'), spine, atol=1e-12)
    np.testing.assert_allclose(poses.rotation('LeftArm'), arm, atol=1e-12)
    # p_child = p_parent + R_parent offset, in metres
    np.testing.assert_allclose(poses.position('Hips'), 0.5 * motion[:, :3], atol=1e-12)
    expected = poses.position('Spine1') + 0.5 * spine @ np.array([3.0, 1.0, 0.0])
    np.testing.assert_allclose(poses.position('LeftArm'), expected, atol=1e-12)
    expected = poses.position('LeftArm') + 0.5 * arm @ np.array([3.0, 0.0, 0.0])
    np.testing.assert_allclose(poses.position('LeftForeArm'), expected, atol=1e-12)


def test_position_channels_translate_whatever_their_place(tmp_path, rng):
    hierarchy = ('HIERARCHY\nROOT Hips\n{\n  OFFSET 1 2 3\n  CHANNELS 6 Zrotation Xrotation '
                 'Yrotation Xposition Yposition Zposition\n  End Site\n  {\n    OFFSET 0 1 0\n'
                 '  }\n}\n')
    bvh = load_bvh(_write_bvh(tmp_path / 'root.bvh', hierarchy,
                              rng.uniform(-50.0, 50.0, (5, 6))))
    motion = bvh.motion
    poses = forward_kinematics(bvh, unit_m=1.0, skip_frames=0)
    np.testing.assert_allclose(poses.position('Hips'), [1.0, 2.0, 3.0] + motion[:, 3:],
                               atol=1e-12)
    np.testing.assert_allclose(poses.rotation('Hips'), Rotation.from_euler(
        'ZXY', motion[:, :3], degrees=True).as_matrix(), atol=1e-12)


def test_segment_lengths_match_the_manifest_over_all_frames():
    rows = _manifest()
    assert len(rows) >= 18  # every file of the manifest is checked
    for row in rows:
        trial = row['trial']
        bvh = _bvh(trial)
        assert bvh.n_frames == int(row['frames_incl_tpose']), trial
        poses = forward_kinematics(bvh)
        assert poses.positions.shape[0] == bvh.n_frames - 1, trial

        def length(a: str, b: str) -> np.ndarray:
            return np.linalg.norm(poses.position(a) - poses.position(b), axis=1)

        # manifest.csv gives the left arm; within 1 mm in every frame
        for value, (a, b) in ((row['upper_arm_m'], ('LeftForeArm', 'LeftArm')),
                              (row['forearm_m'], ('LeftHand', 'LeftForeArm')),
                              (row['shoulder_width_m'], ('LeftArm', 'RightArm'))):
            assert np.abs(length(a, b) - float(value)).max() < 1e-3, (trial, a, b)
        # the right arm of each subject is constant too, with its own lengths
        upper, fore = RIGHT_ARM[row['subject']]
        assert np.abs(length('RightForeArm', 'RightArm') - upper).max() < 1e-5, trial
        assert np.abs(length('RightHand', 'RightForeArm') - fore).max() < 1e-5, trial


def test_arm_motion_identifies_the_trial_and_skips_the_t_pose():
    bvh = _bvh('62_01')
    motion = _motion('62_01')
    assert (motion.trial, motion.subject) == ('62_01', '62')
    assert motion.first_frame == 1 and motion.n_samples == bvh.n_frames - 1
    assert motion.duration_s == pytest.approx(9.02, abs=0.01)
    np.testing.assert_allclose(np.diff(motion.times), bvh.frame_time)
    assert motion.lengths['left'].upper_arm_m == pytest.approx(0.298, abs=1e-3)
    assert motion.lengths['left'].forearm_m == pytest.approx(0.200, abs=1e-3)
    assert motion.shoulder_width_m == pytest.approx(0.368, abs=1e-3)
    # frame 0 is the converter's T-pose: arms straight out sideways at shoulder height
    t_pose = arm_motion(bvh, MocapParams(skip_frames=0, filter=False))
    for side, sign in (('left', 1.0), ('right', -1.0)):
        reach = t_pose.raw[side].wrist[0] - t_pose.raw[side].shoulder[0]
        assert sign * reach[1] > 0.49 and abs(reach[2]) < 0.08
        # the first sample kept is file frame 1: the hands hang down at rest
        np.testing.assert_allclose(motion.raw[side].wrist[0], t_pose.raw[side].wrist[1])
        assert motion.raw[side].wrist[0, 2] < -0.3


def test_thorax_frame_is_x_forward_y_left_z_up():
    for row in _manifest():
        motion = _motion(row['trial'], filtered=False)
        left, right = motion.raw['left'], motion.raw['right']
        half = motion.shoulder_width_m / 2
        # shoulders on the y axis, symmetric about the origin (the frame's definition)
        assert np.all(left.shoulder[:, 1] > 0.9 * half) and np.all(right.shoulder[:, 1] < 0)
        np.testing.assert_allclose(left.shoulder + right.shoulder, 0.0, atol=1e-12)
        assert np.abs(left.shoulder[:, 2]).max() < 0.01
        # at the start the subject stands upright, hands down at the sides
        world_up = motion.thorax_rotation[0].T @ np.array([0.0, 1.0, 0.0])
        assert world_up[2] > np.cos(np.radians(10.0)), row['trial']
        assert left.wrist[0, 1] > 0 > right.wrist[0, 1]
        assert left.wrist[0, 2] < -0.4, row['trial']
        # right-handed: x = y × z
        axes = motion.thorax_rotation
        np.testing.assert_allclose(np.cross(axes[:, :, 1], axes[:, :, 2]), axes[:, :, 0],
                                   atol=1e-12)
    # in the working pose of the demonstrations both wrists are in front of the chest
    for trial in DEMONSTRATIONS:
        motion = _motion(trial)
        end = APPROACH[trial][1]
        for side in SIDES:
            assert motion.arms[side].wrist[end, 0] > 0.1, (trial, side)


# --------------------------------------------------------------------------------------------
# Flips and filtering
# --------------------------------------------------------------------------------------------

def test_hand_flip_partner_is_the_channel_flip_of_the_conversion():
    bvh = _bvh('62_01')
    hand = bvh.joints[bvh.index('RightFingerBase')]
    altered = bvh.motion.copy()
    # (z, y, x) → (z, −y, x + 180°) on the FingerBase channels
    altered[:, hand.first_channel + 1] *= -1.0
    altered[:, hand.first_channel + 2] += 180.0
    flipped = forward_kinematics(mocap.BvhMotion(bvh.path, bvh.joints, bvh.frame_time, altered))
    poses = forward_kinematics(bvh)
    partner = hand_flip_partner(poses.rotation('RightFingerBase'), poses.rotation('RightHand'))
    np.testing.assert_allclose(partner, flipped.rotation('RightFingerBase'), atol=1e-12)
    # an involution, half a turn away from the original
    again = hand_flip_partner(partner, poses.rotation('RightHand'))
    np.testing.assert_allclose(again, poses.rotation('RightFingerBase'), atol=1e-12)
    turn = np.einsum('fji,fjk->fik', poses.rotation('RightFingerBase'), partner)
    np.testing.assert_allclose(np.linalg.norm(Rotation.from_matrix(turn).as_rotvec(), axis=1),
                               np.pi, atol=1e-6)


def test_flips_are_found_and_removed_in_every_file():
    worst = {}
    for row in _manifest():
        trial = row['trial']
        motion = _motion(trial, filtered=False)
        poses = forward_kinematics(_bvh(trial))
        for side in SIDES:
            assert motion.hand_flips[side] == FLIPS.get((trial, side), 0), (trial, side)
            untouched = np.einsum('fji,fjk->fik', motion.thorax_rotation,
                                  poses.rotation(mocap.BVH_ARM_JOINTS[side]['hand']))
            before, after = _steps(untouched), _steps(motion.raw[side].hand_rotation)
            if motion.hand_flips[side]:
                assert np.count_nonzero(before > 3.0) == motion.hand_flips[side]
            worst[trial, side] = after.max()
    # after unflipping: at most 0.62 rad per frame (1/120 s); 62_05 right has a one-frame
    # glitch of 1.04 rad (also 37 mm in the wrist position) that is not a flip
    assert worst.pop(('62_05', 'right')) == pytest.approx(1.04, abs=0.01)
    assert max(worst.values()) < 0.62
    mask = _motion('62_01', filtered=False).flipped['right']
    assert mask.sum() == 47 and not mask[0]


def test_remove_hand_flips_restores_a_continuous_sequence(rng):
    n = 200
    t = np.linspace(0.0, 1.0, n)
    wrist = Rotation.from_rotvec(np.outer(np.sin(2 * t), [0.2, 0.5, 0.1])).as_matrix()
    hand = wrist @ Rotation.from_euler('ZYX', np.column_stack(
        [-90 + 5 * t, 40 * np.cos(3 * t), -90 + 30 * t]), degrees=True).as_matrix()
    partner = hand_flip_partner(hand, wrist)
    # a few flipped stretches
    truth = np.zeros(n, dtype=bool)
    for start in rng.choice(np.arange(10, n - 20), size=4, replace=False):
        truth[start:start + int(rng.integers(1, 15))] ^= True
    data = np.where(truth[:, None, None], partner, hand)
    fixed, flipped = remove_hand_flips(data, wrist)
    np.testing.assert_array_equal(flipped, truth)
    np.testing.assert_allclose(fixed, hand, atol=1e-12)


def test_lowpass_is_zero_phase_and_attenuates_noise(rng):
    dt = 1 / 120
    t = np.arange(600) * dt
    clean = np.sin(2 * np.pi * 0.8 * t)
    noisy = clean + 0.2 * np.sin(2 * np.pi * 25 * t) + 0.01 * rng.normal(size=t.size)
    out = lowpass(noisy, dt, cutoff_hz=6.0, order=2)
    inner = slice(60, -60)
    assert np.abs(out - clean)[inner].max() < 0.01
    with pytest.raises(InvalidParameterError, match='Nyquist'):
        lowpass(noisy, dt, cutoff_hz=60.0)


def test_lowpass_rotations_crosses_the_quaternion_sign_change(rng):
    dt = 1 / 120
    angle = np.linspace(0.0, 2 * np.pi, 500)     # a full turn: the quaternion sign flips at π
    clean = Rotation.from_rotvec(np.outer(angle, [0.0, 0.6, 0.8])).as_matrix()
    noise = Rotation.from_rotvec(0.01 * rng.normal(size=(500, 3))).as_matrix()
    out = lowpass_rotations(clean @ noise, dt)
    error = np.linalg.norm(Rotation.from_matrix(
        np.einsum('fji,fjk->fik', clean, out)).as_rotvec(), axis=1)
    assert error[20:-20].max() < 0.01
    np.testing.assert_allclose(np.einsum('fij,fik->fjk', out, out),
                               np.broadcast_to(np.eye(3), out.shape), atol=1e-12)


def test_filtering_does_not_shift_the_motion():
    motion = _motion('62_04')
    for side in SIDES:
        raw, filtered = motion.raw[side].wrist, motion.arms[side].wrist
        # cross-correlation of the wrist velocities peaks at lag 0
        lags = np.arange(-20, 21)

        def best_lag(x: np.ndarray) -> int:
            a = np.diff(raw, axis=0)
            b = np.diff(x, axis=0)
            score = [np.sum(a[max(0, -k):len(a) - max(0, k)] * b[max(0, k):len(b) - max(0, -k)])
                     for k in lags]
            return int(lags[int(np.argmax(score))])

        assert best_lag(filtered) == 0
        # a causal filter of the same design lags: the test can tell
        sos = signal.butter(2, 6.0, fs=1 / motion.frame_time, output='sos')
        assert best_lag(signal.sosfilt(sos, raw, axis=0)) >= 3
        # and it stays close: at most 8 mm from the raw wrist path, 2 mm RMS
        shift = np.linalg.norm(filtered - raw, axis=1)
        assert shift.max() < 0.008 and np.sqrt(np.mean(shift ** 2)) < 0.002
        turn = np.einsum('fji,fjk->fik', motion.raw[side].hand_rotation,
                         motion.arms[side].hand_rotation)
        # the hand orientation: 1° typical, a few degrees at the fast turns (up to 19° where
        # the raw hand turns by 50° in 4 frames, 62_04 right at 4.3 s)
        angle = np.degrees(np.linalg.norm(Rotation.from_matrix(turn).as_rotvec(), axis=1))
        assert np.median(angle) < 1.5 and np.percentile(angle, 99) < 8.0


# --------------------------------------------------------------------------------------------
# Approach phase
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize('trial', DEMONSTRATIONS)
def test_segment_approach_of_the_demonstrations(trial):
    motion = _motion(trial)
    start, end = segment_approach(motion)
    assert abs(start - APPROACH[trial][0]) <= 3 and abs(end - APPROACH[trial][1]) <= 3
    duration = motion.times[end] - motion.times[start]
    assert 0.8 < duration < 2.5
    left, right = motion.arms['left'].wrist, motion.arms['right'].wrist
    for wrist in (left, right):
        # from near the rest position (first 0.25 s) to at least 15 cm away, higher and forward
        rest = np.median(wrist[:30], axis=0)
        assert np.linalg.norm(wrist[start] - rest) < 0.07
        assert np.linalg.norm(wrist[end] - wrist[start]) > 0.15
        assert wrist[end, 2] > wrist[start, 2] and wrist[end, 0] > 0.1
        speed = np.linalg.norm(np.gradient(wrist, motion.times, axis=0), axis=1)
        assert speed[end] < 0.2
    assert 0.25 < np.linalg.norm(left[end] - right[end]) < 0.4


def test_segment_approach_rejects_a_trial_without_working_pose():
    with pytest.raises(MocapError, match='not in front'):
        segment_approach(_motion('62_22'))          # dynamic calibration
    with pytest.raises(InvalidParameterError, match='start_fraction'):
        ApproachParams(start_fraction=0.8, arrive_fraction=0.75)


# --------------------------------------------------------------------------------------------
# Bad input
# --------------------------------------------------------------------------------------------

def test_bvh_without_arm_joints_is_rejected(tmp_path, rng):
    path = _write_bvh(tmp_path / 'no_arms.bvh', ARM_HIERARCHY % '', rng.normal(size=(20, 9)))
    bvh = load_bvh(path)
    assert bvh.names == ('Hips', 'Spine1')
    with pytest.raises(MocapError, match=r"no_arms\.bvh: missing required joint\(s\) "
                                         r"\['LeftArm'"):
        arm_motion(bvh)
    with pytest.raises(MocapError, match='LeftHand'):
        load_arm_motion(path)
    with pytest.raises(MocapError, match=r"\['RightArm'\]"):
        load_bvh(path, required_joints=['Spine1', 'RightArm'])


def test_synthetic_arms_load(tmp_path, rng):
    motion = load_arm_motion(_arm_file(tmp_path, rng))
    assert motion.subject is None and motion.trial == 'synthetic'
    assert motion.n_samples == 59
    np.testing.assert_allclose(motion.arms['left'].finger_axis, [1.0, 0.0, 0.0])
    np.testing.assert_allclose(motion.arms['right'].finger_axis, [-1.0, 0.0, 0.0])


@pytest.fixture()
def real_text() -> str:
    return read_bvh_bytes(DATA / '62_01.bvh.gz').decode()


def _lines(text: str) -> list[str]:
    return text.replace('\r', '').split('\n')


def test_truncated_motion_is_rejected_with_file_and_line(tmp_path, real_text):
    lines = _lines(real_text)
    motion_at = lines.index('MOTION')
    # cut in the middle of a row: that row has too few values
    cut = lines[:motion_at + 503] + [' '.join(lines[motion_at + 503].split()[:40])]
    path = tmp_path / 'cut.bvh'
    path.write_text('\n'.join(cut))
    with pytest.raises(MocapError, match=rf'cut\.bvh:{motion_at + 504}: motion row 500 has 40 '
                                         'values; the hierarchy declares 96') as err:
        load_bvh(path)
    assert err.value.line == motion_at + 504 and err.value.path == str(path)
    # cut at a row boundary: the section ends early
    path.write_text('\n'.join(lines[:motion_at + 503]) + '\n')
    with pytest.raises(MocapError, match=rf'cut\.bvh:\d+: truncated motion section: "Frames: '
                                         rf'1083" \(line {motion_at + 2}\) but the file ends '
                                         'after 500 rows'):
        load_bvh(path)
    # or in the hierarchy
    path.write_text('\n'.join(lines[:100]))
    with pytest.raises(MocapError, match='unexpected end of file in the HIERARCHY'):
        load_bvh(path)


def test_nan_and_garbage_in_the_motion_are_rejected(tmp_path, real_text):
    lines = _lines(real_text)
    motion_at = lines.index('MOTION')
    row = motion_at + 3 + 10                   # 0-based index of motion row 10
    values = lines[row].split()
    values[57] = 'nan'                         # column 57: LeftArm.Zrotation
    bad = lines.copy()
    bad[row] = ' '.join(values)
    path = tmp_path / 'nan.bvh'
    path.write_text('\n'.join(bad))
    with pytest.raises(MocapError, match=rf'nan\.bvh:{row + 1}: motion row 10: channel '
                                         r'LeftArm\.Zrotation is nan'):
        load_bvh(path)
    values[57] = '1.2.3'
    bad[row] = ' '.join(values)
    path.write_text('\n'.join(bad))
    with pytest.raises(MocapError, match=rf':{row + 1}: value \'1\.2\.3\' of channel '
                                         r'LeftArm\.Zrotation is not a number'):
        load_bvh(path)


@pytest.mark.parametrize('edit, message', [
    (lambda s: s.replace('Frames: 1083', 'Frames: 2000000'), r'Frames: .2000000.; expected'),
    (lambda s: s.replace('Frame Time: .0083333', 'Frame Time: 0'), r'Frame Time: .0.'),
    (lambda s: s.replace('CHANNELS 3 Zrotation Yrotation Xrotation', 'CHANNELS 3 Zrotation',
                         1), r'announces 3 channel\(s\) and lists 1'),
    (lambda s: s.replace('Xrotation', 'Wrotation', 2), r'invalid or repeated channel'),
    (lambda s: s.replace('JOINT LeftForeArm', 'JOINT LeftArm'),
     r"duplicate joint name 'LeftArm'"),
    (lambda s: s.replace('OFFSET 5.27950', 'OFFSET five', 1), r'OFFSET: expected numbers'),
    (lambda s: s.replace('MOTION', 'MOTON'), r'expected "MOTION"'),
])
def test_malformed_files_are_rejected_with_their_line(tmp_path, real_text, edit, message):
    path = tmp_path / 'bad.bvh'
    path.write_text(edit(real_text.replace('\r', '')))
    with pytest.raises(MocapError, match=rf'bad\.bvh:\d+: .*{message}') as err:
        load_bvh(path)
    assert isinstance(err.value, HdrrtError) and err.value.line is not None


def test_size_bound_and_missing_file(tmp_path, rng, monkeypatch):
    path = _arm_file(tmp_path, rng)
    monkeypatch.setattr(mocap, 'MAX_BVH_BYTES', 1000)
    with pytest.raises(MocapError, match=r'synthetic\.bvh: file has \d+ bytes; at most 1000'):
        load_bvh(path)
    with pytest.raises(MocapError, match='cannot read'):
        load_bvh(tmp_path / 'absent.bvh')
    (tmp_path / 'binary.bvh').write_bytes(b'\xff\xfe\x00')
    with pytest.raises(MocapError, match='not a text file'):
        load_bvh(tmp_path / 'binary.bvh')


def test_params_are_validated():
    with pytest.raises(InvalidParameterError, match='cutoff_hz'):
        MocapParams(cutoff_hz=0.0)
    with pytest.raises(InvalidParameterError, match='filter_order'):
        MocapParams(filter_order=2.5)


# --------------------------------------------------------------------------------------------
# Performance
# --------------------------------------------------------------------------------------------

def test_one_trial_converts():
    # the conversion time is reported by mocap_report / mapping_report, not asserted here
    start = time.perf_counter()
    motion = load_arm_motion(DATA / '62_04.bvh.gz')          # 1354 frames
    elapsed = time.perf_counter() - start
    assert motion.n_samples == 1353
    print(f'\n62_04.bvh (1354 frames) parsed, filtered and segmented in {elapsed:.3f} s')


# ------------------------------------------------------------------------------------------
# The shipped data: data/mocap
# ------------------------------------------------------------------------------------------

def test_shipped_files_are_the_checksummed_originals():
    sums = dict(reversed(line.split()) for line in
                (DATA / 'SHA256SUMS').read_text().splitlines() if line.strip())
    files = bvh_files(DATA)
    assert sorted(bvh_name(f) for f in files) == sorted(sums) and len(files) == 27
    assert {row['file'] for row in _manifest()} == set(sums)
    for f in files:
        digest = hashlib.sha256(read_bvh_bytes(f)).hexdigest()
        assert digest == sums[bvh_name(f)], f'{f.name} differs from its SHA256SUMS entry'
    for name in ('SOURCES.md', 'CMU-trial-index.md'):
        assert (DATA / name).is_file(), name
    assert 'mocap.cs.cmu.edu' in (DATA / 'SOURCES.md').read_text()


def test_gzip_files_read_as_their_content(tmp_path):
    plain = tmp_path / '62_01.bvh'
    plain.write_bytes(read_bvh_bytes(DATA / '62_01.bvh.gz'))
    a, b = load_bvh(plain), _bvh('62_01')
    np.testing.assert_array_equal(a.motion, b.motion)
    assert a.channel_names == b.channel_names
    assert bvh_name(DATA / '62_01.bvh.gz') == '62_01.bvh'
    assert load_arm_motion(DATA / '62_01.bvh.gz').trial == '62_01'
    # X.bvh beside X.bvh.gz is ambiguous
    with gzip.open(tmp_path / '62_01.bvh.gz', 'wb') as fh:
        fh.write(plain.read_bytes())
    with pytest.raises(MocapError, match='keep one of 62_01.bvh and 62_01.bvh.gz'):
        bvh_files(tmp_path)
    # a corrupt .gz is named as such
    bad = tmp_path / 'bad.bvh.gz'
    bad.write_bytes(b'BVH? not gzip')
    with pytest.raises(MocapError, match='bad.bvh.gz: not a valid gzip file'):
        load_bvh(bad)


def test_no_product_or_test_file_refers_to_data_outside_the_repository():
    # the data used to live in a folder beside the clone (named "shared")
    root = Path(__file__).resolve().parents[2]
    outside = re.compile('shared' + r"""['"]?\s*/\s*['"]?data""")   # not matching this file
    where = [root / d for d in ('hdrrt_ros', 'test', 'config', 'bags', 'launch', 'data')]
    files = [f for d in where for f in sorted(d.rglob('*'))
             if f.is_file() and f.suffix in ('.py', '.yaml', '.md', '.csv', '.xml', '.txt')]
    files += [root / n for n in ('setup.py', 'Makefile', 'package.xml')]
    offenders = [str(f.relative_to(root)) for f in files
                 if outside.search(f.read_text(errors='replace'))]
    assert not offenders, offenders

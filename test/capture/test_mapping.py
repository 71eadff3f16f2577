"""Human → robot mapping: calibration, scale, offsets, exact round trips, bars on CMU data."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest
import yaml

from hdrrt_ros.core.errors import HdrrtError, InvalidParameterError
from hdrrt_ros.robot.ur_kinematics import pose_error
from hdrrt_ros.capture.calibration import BRANCH_NAMES, Calibration, CalibrationError, MappingError
from hdrrt_ros.capture.mapping import (load_mapping_params, map_motion, Mapper, MappingParams,
                                       survey_branches)
from hdrrt_ros.capture.mapping_report import continuity_bar, rotation_steps
from hdrrt_ros.capture.approach import segment_approach
from hdrrt_ros.capture.bvh import SIDES
from hdrrt_ros.capture.motion import ArmLengths, ArmMotion, ArmPoses, load_arm_motion, MocapParams
from hdrrt_ros.robot.description import rpy_to_matrix
from hdrrt_ros.robot.model import DualArmRobot

#: The CMU motion capture shipped with the package (gzip-compressed BVH files).
DATA = Path(__file__).resolve().parents[2] / 'data' / 'mocap'
DEMONSTRATIONS = ('62_01', '62_02', '62_23', '62_04', '62_05')
#: The free movements the mapping takes (79_02, 79_91 and 79_92 it refuses: below).
FREE = ('62_22', '79_69', '79_08', '79_95', '79_71')
TWO_PI = 2.0 * math.pi


@pytest.fixture(scope='module')
def robot():
    """Load the shipped dual-UR5 robot."""
    return DualArmRobot()


def subject62() -> Calibration:
    """Return the calibration of CMU subject 62, with the lengths of the mocap module notes."""
    return Calibration(shoulder={'left': [0.012, 0.1835, -0.0038],
                                 'right': [-0.012, -0.1835, 0.0038]},
                       upper_arm_m={'left': 0.298, 'right': 0.2964},
                       forearm_m={'left': 0.200, 'right': 0.2026}, subject='62')


def _poses(shoulder, elbow, wrist, hand, finger_axis=(1.0, 0.0, 0.0)) -> ArmPoses:
    def frozen(a):
        a = np.array(a, dtype=float)
        a.setflags(write=False)
        return a
    return ArmPoses(frozen(shoulder), frozen(elbow), frozen(wrist), frozen(hand),
                    frozen(finger_axis))


def synthetic_motion(arms: dict, frame_time: float = 1.0 / 120.0, trial: str = '99_01'
                     ) -> ArmMotion:
    """Build an ArmMotion (filtered = raw) from per-side ArmPoses."""
    n = len(arms['left'].wrist)
    times = np.arange(n) * frame_time
    lengths = {s: ArmLengths(float(np.mean(np.linalg.norm(arms[s].elbow - arms[s].shoulder,
                                                          axis=1))),
                             float(np.mean(np.linalg.norm(arms[s].wrist - arms[s].elbow,
                                                          axis=1)))) for s in SIDES}
    width = float(np.linalg.norm(arms['left'].shoulder[0] - arms['right'].shoulder[0]))
    return ArmMotion(
        source=f'{trial}.bvh', trial=trial, subject=trial.split('_')[0], times=times,
        frame_time=frame_time, first_frame=1, arms=MappingProxyType(arms),
        raw=MappingProxyType(arms),
        flipped=MappingProxyType({s: np.zeros(n, dtype=bool) for s in SIDES}),
        hand_flips=MappingProxyType({s: 0 for s in SIDES}), lengths=MappingProxyType(lengths),
        shoulder_width_m=width, thorax_position=np.zeros((n, 3)),
        thorax_rotation=np.broadcast_to(np.eye(3), (n, 3, 3)), params=MocapParams())


def robot_made_motion(robot, calibration, params, q):
    """Return the human motion whose mapping is exactly the joint path q (F, 12).

    The wrist and elbow are the robot's tool and elbow positions scaled back
    into the thorax frame; the hand orientation is the tool orientation with
    the hand-to-tool offset removed.
    """
    mapper = Mapper(robot, calibration, params)
    frames = robot.frame_placements(q, [robot.arm_frame(s, w) for s in SIDES
                                        for w in ('elbow', 'tool0')])
    arms = {}
    for i, side in enumerate(SIDES):
        origin, s = mapper.robot_shoulder[side], mapper.scale
        shoulder = np.broadcast_to(calibration.shoulder[side], (len(q), 3))
        elbow = calibration.shoulder[side] + (frames[:, 2 * i, :3, 3] - origin) / s
        tool = frames[:, 2 * i + 1]
        wrist = calibration.shoulder[side] + (tool[:, :3, 3] - origin) / s
        hand = tool[:, :3, :3] @ params.hand_to_tool(side).T
        arms[side] = _poses(shoulder, elbow, wrist, hand)
    return synthetic_motion(arms)


def branch_path(robot, params, n=240, seed=0):
    """Return a smooth joint path (n, 12) that stays on the parameters' branches."""
    rng = np.random.default_rng(seed)
    mapper = Mapper(robot, subject62(), params)
    q0 = np.empty(12)
    for i, side in enumerate(SIDES):
        sign = 1.0 if side == 'left' else -1.0
        T = np.eye(4)
        T[:3, :3] = rpy_to_matrix([sign * 0.3, -1.2, 0.2])
        T[:3, 3] = mapper.robot_shoulder[side] + [0.30, sign * 0.15, -0.30]
        solutions = mapper.kinematics[side].ik(T)
        row = params.branch(side).index
        assert solutions.valid[row]
        q0[6 * i:6 * i + 6] = solutions.q[row]
    t = np.arange(n) / 120.0
    phase = rng.uniform(0, TWO_PI, 12)
    q = q0 + 0.2 * np.sin(TWO_PI * 0.5 * t[:, None] + phase)
    for i, side in enumerate(SIDES):
        labels = mapper.kinematics[side].branch_of(q[:, 6 * i:6 * i + 6])
        assert np.all(labels == np.array(params.branch(side))), side
    return q


def wrapped(a):
    """Return angles wrapped to [−π, π)."""
    return (np.asarray(a) + math.pi) % TWO_PI - math.pi


# --------------------------------------------------------------------------------------------
# Calibration
# --------------------------------------------------------------------------------------------

def test_calibration_yaml_round_trip(tmp_path):
    cal = subject62()
    path = tmp_path / 'subject62.yaml'
    text = cal.to_yaml(path)
    assert path.read_text() == text
    back = Calibration.from_yaml(path)
    assert back.subject == '62'
    for side in SIDES:
        assert np.array_equal(back.shoulder[side], cal.shoulder[side])
        assert back.upper_arm_m[side] == cal.upper_arm_m[side]
        assert back.forearm_m[side] == cal.forearm_m[side]
    assert back.mean_arm_length_m == pytest.approx(0.4985)
    assert Calibration.from_mapping(yaml.safe_load(text)).arm_length_m['right'] == \
        pytest.approx(0.499)


def test_calibration_from_motion_measures_shoulders_and_lengths():
    n = 50
    arms = {}
    for side, y in (('left', 0.2), ('right', -0.2)):
        shoulder = np.tile([0.0, y, 0.0], (n, 1))
        elbow = shoulder + [0.0, 0.0, -0.3]
        wrist = elbow + [0.25, 0.0, 0.0]
        arms[side] = _poses(shoulder, elbow, wrist, np.tile(np.eye(3), (n, 1, 1)))
    cal = Calibration.from_motion(synthetic_motion(arms))
    assert cal.subject == '99'
    assert np.allclose(cal.shoulder['left'], [0.0, 0.2, 0.0])
    assert cal.upper_arm_m['right'] == pytest.approx(0.3)
    assert cal.forearm_m['left'] == pytest.approx(0.25)


def _calibration_data():
    return subject62().to_mapping()


@pytest.mark.parametrize('edit, match', [
    (lambda d: d['left'].pop('shoulder'), r'left\.shoulder is missing'),
    (lambda d: d['right'].update(shoulder=[0.0, 1.0]), r'right\.shoulder: expected three'),
    (lambda d: d['left'].update(upper_arm_m=-0.3), r'left\.upper_arm_m: expected a length'),
    (lambda d: d['right'].update(forearm_m='long'), r'right\.forearm_m: expected a length'),
    (lambda d: d['left'].update(shoulder=[0.0, float('nan'), 0.0]), r'left\.shoulder'),
    (lambda d: d.update(format_version=2), r'format_version: expected 1'),
    (lambda d: d.update(elbows=1), r"unknown key\(s\) \['elbows'\]"),
    (lambda d: d['left'].update(hand=1), r"left: unknown key\(s\) \['hand'\]"),
    (lambda d: d.pop('right'), r'right: expected a mapping'),
    (lambda d: d.update(left=d['right'], right=d['left']), r'are the sides swapped'),
])
def test_calibration_errors_name_the_file_and_field(tmp_path, edit, match):
    data = _calibration_data()
    edit(data)
    path = tmp_path / 'bad.yaml'
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(CalibrationError, match=match) as info:
        Calibration.from_yaml(path)
    assert str(path) in str(info.value)
    assert isinstance(info.value, HdrrtError)


def test_calibration_file_errors(tmp_path):
    with pytest.raises(CalibrationError, match='cannot read'):
        Calibration.from_yaml(tmp_path / 'missing.yaml')
    bad = tmp_path / 'bad.yaml'
    bad.write_text('left: [1, 2\n')
    with pytest.raises(CalibrationError, match='invalid YAML'):
        Calibration.from_yaml(bad)
    bad.write_text('- 1\n- 2\n')
    with pytest.raises(CalibrationError, match='expected a mapping'):
        Calibration.from_yaml(bad)


# --------------------------------------------------------------------------------------------
# Parameters, scale and offsets
# --------------------------------------------------------------------------------------------

def test_default_scale_is_085_ur5_reach_over_arm_length():
    params = MappingParams()
    assert params.scale_for(subject62()) == pytest.approx(0.85 * 0.85 / 0.4985)
    assert params.scale_for(subject62()) == pytest.approx(1.449, abs=1e-3)
    fixed = MappingParams(scale_rule='fixed', scale=2.0)
    assert fixed.scale_for(subject62()) == 2.0


def test_shipped_config_equals_the_defaults():
    assert load_mapping_params() == MappingParams()


def test_params_validation(tmp_path):
    with pytest.raises(InvalidParameterError, match='left_hand_to_tool_rpy'):
        MappingParams(left_hand_to_tool_rpy=(0.0, 1.0))
    with pytest.raises(InvalidParameterError, match='right_hand_to_tool_rpy'):
        MappingParams(right_hand_to_tool_rpy=(0.0, float('inf'), 0.0))
    with pytest.raises(InvalidParameterError, match='left_branch'):
        MappingParams(left_branch='elbow up')
    with pytest.raises(InvalidParameterError, match='reach_fraction'):
        MappingParams(reach_fraction=1.5)
    assert MappingParams(right_hand_to_tool_rpy=[0, 0, 1]).right_hand_to_tool_rpy == \
        (0.0, 0.0, 1.0)
    assert len(BRANCH_NAMES) == 8
    path = tmp_path / 'mapping.yaml'
    path.write_text('mapping: {scale_rule: fixed, scale: 1.2, typo: 3}\n')
    with pytest.raises(InvalidParameterError, match=r'mapping\.yaml: mapping: unknown.*typo'):
        load_mapping_params(path)
    path.write_text('mapping: {left_hand_to_tool_rpy: [0.1, 0.2, 0.3]}\n')
    assert load_mapping_params(path).left_hand_to_tool_rpy == (0.1, 0.2, 0.3)


def test_scale_and_offset_do_what_they_say(robot):
    cal = subject62()
    rng = np.random.default_rng(3)
    wrist = cal.shoulder['left'] + rng.uniform(-0.3, 0.3, (5, 3))
    hand = np.array([rpy_to_matrix(v) for v in rng.uniform(-3, 3, (5, 3))])
    params = MappingParams(scale_rule='fixed', scale=1.7,
                           left_hand_to_tool_rpy=(0.4, -0.2, 1.1))
    mapper = Mapper(robot, cal, params)
    T = mapper.targets('left', wrist, hand)
    # position: S_robot + σ (w − S_human)
    assert np.allclose(T[:, :3, 3] - mapper.robot_shoulder['left'],
                       1.7 * (wrist - cal.shoulder['left']))
    # orientation: R_hand · Rz(yaw) Ry(pitch) Rx(roll)
    assert np.allclose(T[:, :3, :3], hand @ rpy_to_matrix([0.4, -0.2, 1.1]))
    assert np.allclose(T[:, 3], [0, 0, 0, 1])
    # the robot shoulder point is fixed by every joint: the shoulder_link origin
    q = rng.uniform(-3, 3, (4, 12))
    moved = robot.frame_positions(q, [robot.arm_frame('left', 'shoulder')])[:, 0]
    assert np.allclose(moved, mapper.robot_shoulder['left'], atol=1e-12)


# --------------------------------------------------------------------------------------------
# Exact round trips, unreachable samples, continuity
# --------------------------------------------------------------------------------------------

def test_motion_made_by_the_robot_maps_back_exactly(robot):
    params = MappingParams()
    cal = subject62()
    q = branch_path(robot, params)
    motion = robot_made_motion(robot, cal, params, q)
    mapped = map_motion(motion, robot, cal, params)
    assert np.max(np.abs(wrapped(mapped.q - q))) < 1e-9
    report = mapped.report
    for side in SIDES:
        r = report.sides[side]
        assert r.within_tolerance == r.n_samples == len(q) and r.misses == ()
        assert r.unreachable == 0 and r.branch_switches == 0
        assert r.max_position_residual_m < 1e-9 and r.max_rotation_residual_rad < 1e-9
        # the human elbow was placed where the robot's is
        assert r.elbow_angle_max_deg < 1e-5
        assert r.branch == params.left_branch
        # 0.2 rad at 0.5 Hz: |q̇| ≤ 0.2 · π rad/s
        assert r.max_joint_speed_rad_s <= 0.2 * math.pi + 1e-6
        assert r.slowdown_factor == 1.0
    assert np.allclose(mapped.scaled_back('right'), motion.arms['right'].wrist, atol=1e-12)
    assert mapped.q.shape == (len(q), 12) and mapped.joint_names == robot.joint_names


def test_live_samples_equal_the_batch_mapping(robot):
    params = MappingParams()
    cal = subject62()
    q = branch_path(robot, params, n=40, seed=1)
    motion = robot_made_motion(robot, cal, params, q)
    mapper = Mapper(robot, cal, params)
    batch = mapper.map_motion(motion)
    previous = None
    for k in range(len(q)):
        sample = mapper.map_sample({s: motion.arms[s].wrist[k] for s in SIDES},
                                   {s: motion.arms[s].hand_rotation[k] for s in SIDES},
                                   previous)
        assert all(sample.reachable.values())
        assert max(sample.residual_pos_m.values()) < 1e-9
        assert np.allclose(sample.q, batch.q[k], atol=1e-9)
        previous = sample.q
    with pytest.raises(MappingError, match='q_previous'):
        mapper.map_sample({s: motion.arms[s].wrist[0] for s in SIDES},
                          {s: motion.arms[s].hand_rotation[0] for s in SIDES}, np.zeros(6))


@pytest.mark.parametrize('policy', ['hold', 'refine'])
def test_unreachable_samples_are_flagged_counted_and_kept(robot, policy):
    params = MappingParams(unreachable=policy)
    cal = subject62()
    q = branch_path(robot, params, n=60, seed=2)
    motion = robot_made_motion(robot, cal, params, q)
    far = np.array(motion.arms['left'].wrist)
    bad = [20, 21, 22, 40]
    # 1.5 m from the shoulder: 2.2 m for the robot, far beyond its 0.85 m reach
    far[bad] = cal.shoulder['left'] + [1.5, 0.0, 0.0]
    arms = dict(motion.arms)
    left = motion.arms['left']
    arms['left'] = _poses(left.shoulder, left.elbow, far, left.hand_rotation)
    mapped = map_motion(synthetic_motion(arms), robot, cal, params)
    reachable = mapped.reachable['left']
    assert np.flatnonzero(~reachable).tolist() == bad
    assert mapped.reachable['right'].all()
    r = mapped.report.sides['left']
    assert r.unreachable == 4 and r.misses == tuple(bad)
    assert r.within_tolerance == 56 and r.within_fraction == pytest.approx(56 / 60)
    assert not r.meets(1.0)
    # the residuals of unreachable samples are reported, not hidden
    assert np.all(mapped.residual_pos_m['left'][bad] > 1.0)
    assert np.all(mapped.residual_pos_m['left'][reachable] < 1e-9)
    if policy == 'hold':
        assert np.array_equal(mapped.q[20, :6], mapped.q[19, :6])
        assert np.array_equal(mapped.q[22, :6], mapped.q[19, :6])
    else:
        assert mapped.trajectories['left'].refined[bad].all()
        assert not np.array_equal(mapped.q[20, :6], mapped.q[19, :6])
        # the refinement reaches toward the far target
        before = pose_error(robot.frame_placements(mapped.q[19], ['left_tool0'])[0],
                            mapped.targets['left'][20])[0]
        assert mapped.residual_pos_m['left'][20] < before


def test_continuity_bar_and_rotation_steps():
    angles = np.array([0.0, 0.1, 0.1, 0.4])
    R = np.array([rpy_to_matrix([0.0, 0.0, a]) for a in angles])
    assert np.allclose(rotation_steps(R), [0.1, 0.0, 0.3])
    wrist = np.array([[0, 0, 0], [0.0, 0.0, 0.0], [0.05, 0, 0], [0.05, 0.0, 0.01]])
    bar = continuity_bar(R, wrist, 0.5)
    # 2 · max(Δφ, ‖Δw‖ / L) + 0.001
    assert np.allclose(bar, [0.201, 0.201, 0.601])
    assert np.allclose(continuity_bar(R, wrist, 0.5, factor=1.0, slack_rad=0.0),
                       [0.1, 0.1, 0.3])


def test_a_wrist_singularity_crossing_shows_as_a_continuity_violation(robot):
    params = MappingParams()
    cal = subject62()
    q = branch_path(robot, params, n=120, seed=4)
    # the left wrist_2 angle crosses 0: the tool axis lines up with the shoulder-lift
    # axis between samples 59 and 60 and the human path is smooth, but the wrist+ branch can only
    # follow with a half-turn of wrist_1 and wrist_3
    q[:, 4] = np.linspace(0.3, -0.3, len(q))
    mapped = map_motion(robot_made_motion(robot, cal, params, q), robot, cal, params)
    r = mapped.report.sides['left']
    assert r.within_fraction == 1.0 and r.branch_switches == 0
    assert r.continuity_violations == 1 and r.continuity_worst_ratio > 50
    assert r.continuity_worst_step == 60
    # the half-turn is no motion of the arm's kinematics: a discontinuous step
    assert r.discontinuous_steps == 1 and r.kinematic_step_error > 0.3
    assert not r.continuous
    # the failed bars are named: continuity and the half-turn's joint step
    failed = mapped.report.failed_bars()
    assert len(failed) == 2 and failed[0].startswith('left continuity: 1 step(s) deviate')
    assert failed[1].startswith('left joint steps: 1 step(s) above') and 'sample 60' in failed[1]
    assert r.joint_jumps == 1 and r.max_step_index == 60
    assert abs(abs(mapped.q[60, 5] - mapped.q[59, 5]) - math.pi) < 0.05
    assert r.min_abs_sin_wrist < 0.01
    assert mapped.report.sides['right'].continuity_violations == 0


def test_segment_maps_the_same_samples(robot):
    params = MappingParams()
    cal = subject62()
    q = branch_path(robot, params, n=80, seed=5)
    motion = robot_made_motion(robot, cal, params, q)
    whole = map_motion(motion, robot, cal, params)
    part = map_motion(motion, robot, cal, params, segment=(10, 49))
    assert part.n_samples == 40 and part.first_sample == 10
    assert part.report.segment == (10, 49)
    assert np.max(np.abs(wrapped(part.q - whole.q[10:50]))) < 1e-9
    assert np.allclose(part.times, motion.times[10:50])
    with pytest.raises(MappingError, match='segment'):
        map_motion(motion, robot, cal, params, segment=(50, 10))
    with pytest.raises(MappingError, match='segment'):
        map_motion(motion, robot, cal, params, segment=(0, 80))


def test_bad_input_raises_specific_errors(robot):
    cal = subject62()
    mapper = Mapper(robot, cal)
    wrist = np.zeros((3, 3))
    wrist[1, 2] = np.nan
    with pytest.raises(MappingError, match=r'left arm: NaN or inf in sample\(s\) \[1\]'):
        mapper.targets('left', wrist, np.tile(np.eye(3), (3, 1, 1)))
    with pytest.raises(MappingError, match=r'expected \(F, 3\) and \(F, 3, 3\)'):
        mapper.targets('right', np.zeros((3, 3)), np.eye(3))
    with pytest.raises(MappingError, match='side'):
        mapper.targets('middle', np.zeros((1, 3)), np.eye(3)[None])
    with pytest.raises(MappingError, match='Calibration'):
        Mapper(robot, {'left': 1})


# --------------------------------------------------------------------------------------------
# Bars on the shipped CMU data
# --------------------------------------------------------------------------------------------

@pytest.fixture(scope='module')
def cmu(robot):
    """Map the 5 demonstrations (whole and approach phase) and the 8 free movements."""
    out = {}
    for trial in DEMONSTRATIONS + FREE:
        motion = load_arm_motion(DATA / f'{trial}.bvh.gz')
        out[trial] = map_motion(motion, robot).report
        if trial in DEMONSTRATIONS:
            out[f'{trial} approach'] = map_motion(motion, robot,
                                                  segment=segment_approach(motion)).report
    return out


def test_demonstrations_are_mapped_exactly(cmu):
    for trial in DEMONSTRATIONS:
        for key in (trial, f'{trial} approach'):
            for side, r in cmu[key].sides.items():
                where = f'{key} {side}'
                assert r.within_fraction == 1.0 and r.unreachable == 0, where
                assert r.max_position_residual_m < 1e-9, where
                assert r.max_rotation_residual_rad < 1e-9, where
                assert r.branch_switches == 0, where


def test_free_movements_are_mapped_with_every_miss_counted(cmu):
    for trial in FREE:
        for side, r in cmu[trial].sides.items():
            assert r.within_fraction >= 0.99, f'{trial} {side}'
            assert r.n_samples - r.within_tolerance == len(r.misses)
            assert r.branch_switches == 0, f'{trial} {side}'


def test_one_branch_for_every_trial(cmu):
    params = MappingParams()
    for report in cmu.values():
        for side, r in report.sides.items():
            assert r.branch == getattr(params, f'{side}_branch')


def test_continuity_on_the_cmu_data(cmu):
    # The continuity bar (c = 2, ε = 1 mrad) holds on all but 2 of the 1 840 steps of
    # the approach phases, 7 of the 11 166 of the whole demonstrations and 158 of the
    # 8 668 of the free movements the mapping takes (both arms; 91 of them in 79_95's
    # left arm, subject 79 mapped with its own hand alignment and the shared offsets).
    # The misses are smooth kinematic gains above 2 (an arm near extension, or the hand
    # moving near the shoulder-pan axis), not jumps: no step exceeds 1.7 times its bar,
    # while a singularity crossing or a branch flip gives a ratio above 50 (test above).
    def total(keys):
        reports = [r for key in keys for r in cmu[key].sides.values()]
        return (sum(r.continuity_violations for r in reports),
                sum(r.n_samples - 1 for r in reports),
                max(r.continuity_worst_ratio for r in reports))

    violations, steps, worst = total([f'{t} approach' for t in DEMONSTRATIONS])
    assert violations <= 2 and steps == 1840 and worst < 1.15
    violations, steps, worst = total(DEMONSTRATIONS)
    assert violations <= 7 and worst < 1.2
    violations, steps, worst = total(FREE)
    assert violations / steps < 0.02 and worst < 2.1
    # every step of every trial, those above the bar included, is the arm's first-order
    # response J(q_mid)⁻¹ Δx to the hand motion within 1 % (0.6 % worst): no jump anywhere
    for key, report in cmu.items():
        for side, r in report.sides.items():
            assert r.continuous and r.kinematic_step_error < 0.01, f'{key} {side}'


def test_anthropomorphism_and_speed_are_reported(cmu):
    for key, report in cmu.items():
        for side, r in report.sides.items():
            # the robot upper arm stays near the human's (elbow down and out)
            assert r.elbow_angle_mean_deg < 40.0, f'{key} {side}'
            assert r.slowdown_factor == pytest.approx(max(1.0, r.max_joint_speed_rad_s / 3.15))
    # the time is reported (the 10x real-time bar is measured by mapping_report, not here:
    # no timing assertions in unit tests)
    assert all(report.elapsed_s > 0.0 and report.realtime_factor > 0.0
               for report in cmu.values())


def test_branch_survey_puts_the_chosen_branch_among_the_elbow_down_ones(robot):
    motion = load_arm_motion(DATA / '62_01.bvh.gz')
    survey = survey_branches(motion, robot, segment=segment_approach(motion))
    for side in SIDES:
        angles = {name: r.elbow_angle_mean_deg for name, r in survey[side].items()}
        chosen = MappingParams().branch(side)
        ranked = sorted(angles, key=angles.get)
        assert str(chosen) in ranked[:4], angles
        up = [name for name in BRANCH_NAMES if ('shoulder+ elbow+' in name
                                                or 'shoulder- elbow-' in name)]
        assert min(angles[name] for name in up) > max(angles[name] for name in ranked[:4])


def test_rows_are_flat_and_csv_ready(robot, tmp_path):
    cal = subject62()
    params = MappingParams()
    q = branch_path(robot, params, n=30, seed=6)
    report = map_motion(robot_made_motion(robot, cal, params, q), robot, cal, params).report
    rows = report.rows()
    assert [r['side'] for r in rows] == list(SIDES)
    path = tmp_path / 'bars.csv'
    with path.open('w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    back = list(csv.DictReader(path.open()))
    assert back[1]['within_pct'] == '100.0' and back[0]['trial'] == '99_01'


def _map_live(mapper, motion):
    """Map a motion sample by sample with :meth:`Mapper.map_sample`, as the recorder does."""
    q, reachable, previous = [], [], None
    for k in range(motion.n_samples):
        sample = mapper.map_sample({s: motion.arms[s].wrist[k] for s in SIDES},
                                   {s: motion.arms[s].hand_rotation[k] for s in SIDES},
                                   previous)
        q.append(sample.q)
        reachable.append([sample.reachable[s] for s in SIDES])
        previous = sample.q
    return np.array(q), np.array(reachable)


def test_live_mapping_of_a_whole_trial_equals_map_motion(robot):
    motion = load_arm_motion(DATA / '62_01.bvh.gz')
    mapper = Mapper(robot, Calibration.from_motion(motion))
    batch = mapper.map_motion(motion)
    q, reachable = _map_live(mapper, motion)
    np.testing.assert_allclose(q, batch.q, rtol=0.0, atol=1e-9)
    assert reachable.all()


@pytest.mark.parametrize('policy', ['hold', 'refine'])
def test_live_mapping_keeps_the_unreachable_semantics(robot, policy):
    params = MappingParams(unreachable=policy)
    cal = subject62()
    q = branch_path(robot, params, n=40, seed=3)
    motion = robot_made_motion(robot, cal, params, q)
    far = np.array(motion.arms['right'].wrist)
    bad = [10, 11, 25]
    far[bad] = cal.shoulder['right'] + [1.5, 0.0, 0.0]
    arms = dict(motion.arms)
    right = motion.arms['right']
    arms['right'] = _poses(right.shoulder, right.elbow, far, right.hand_rotation)
    motion = synthetic_motion(arms)
    mapper = Mapper(robot, cal, params)
    batch = mapper.map_motion(motion)
    live, reachable = _map_live(mapper, motion)
    np.testing.assert_allclose(live, batch.q, rtol=0.0, atol=1e-9)
    assert np.flatnonzero(~reachable[:, 1]).tolist() == bad and reachable[:, 0].all()
    if policy == 'hold':
        assert np.array_equal(live[11, 6:], live[9, 6:])


def test_tool_jacobians_equal_pinocchio(robot):
    import pinocchio as pin
    mapper = Mapper(robot, subject62())
    rng = np.random.default_rng(5)
    q = rng.uniform(-np.pi, np.pi, (5, 12))
    data = robot.create_data()
    for side, arm in (('left', slice(0, 6)), ('right', slice(6, 12))):
        ours = mapper._tool_jacobians(side, q[:, arm])
        frame = robot.model.getFrameId(robot.arm_frame(side, 'tool0'))
        cols = [robot.model.joints[robot.model.getJointId(n)].idx_v
                for n in robot.joint_names[arm]]
        for k in range(len(q)):
            ref = pin.computeFrameJacobian(robot.model, data, robot.to_pinocchio(q[k]), frame,
                                           pin.LOCAL_WORLD_ALIGNED)[:, cols]
            assert np.allclose(ours[k], ref, atol=1e-9), (side, k)


# --------------------------------------------------------------------------------------------
# Per-subject hand-frame alignment (prototype; default off)
# --------------------------------------------------------------------------------------------

def _rotated_hands(motion, C, subject='79'):
    """Return the motion with every hand frame turned by C (H' = H C) and another subject id."""
    arms = {s: _poses(motion.arms[s].shoulder, motion.arms[s].elbow, motion.arms[s].wrist,
                      motion.arms[s].hand_rotation @ C[s]) for s in SIDES}
    return synthetic_motion(arms, trial=f'{subject}_01')


def test_hand_alignment_is_identity_by_default_and_round_trips(tmp_path):
    from hdrrt_ros.capture.calibration import hand_alignment  # noqa: F401 (public API)
    cal = subject62()
    assert not cal.has_hand_alignment
    assert all(np.array_equal(cal.hand_alignment[s], np.eye(3)) for s in SIDES)
    assert 'hand_alignment_rpy' not in cal.to_mapping()['left']   # old files unchanged
    rpy = {'left': (0.3, -0.2, 1.1), 'right': (-0.4, 0.5, -2.0)}
    aligned = cal.with_hand_alignment({s: rpy_to_matrix(rpy[s]) for s in SIDES})
    data = aligned.to_mapping()
    assert data['format_version'] == 1
    assert np.allclose(data['left']['hand_alignment_rpy'], rpy['left'])
    path = tmp_path / 'aligned.yaml'
    aligned.to_yaml(path)
    back = Calibration.from_yaml(path)
    for s in SIDES:
        assert np.allclose(back.hand_alignment[s], rpy_to_matrix(rpy[s]), atol=1e-12)
    # one side only: the other is the identity
    one = dict(cal.to_mapping())
    one['right'] = dict(one['right'], hand_alignment_rpy=[0.0, 0.0, 0.5])
    partial = Calibration.from_mapping(one)
    assert np.array_equal(partial.hand_alignment['left'], np.eye(3))
    assert np.allclose(partial.hand_alignment['right'], rpy_to_matrix((0.0, 0.0, 0.5)))
    bad = dict(cal.to_mapping())
    bad['left'] = dict(bad['left'], hand_alignment_rpy=[0.0, 'x', 0.0])
    with pytest.raises(CalibrationError, match=r'left\.hand_alignment_rpy'):
        Calibration.from_mapping(bad, where='subject.yaml')
    with pytest.raises(CalibrationError, match=r'right\.hand_alignment.*rotation'):
        cal.with_hand_alignment({'right': np.diag([1.0, 1.0, -1.0])})


def test_aligned_hand_frames_map_like_the_reference(robot):
    from hdrrt_ros.capture.calibration import hand_alignment, hand_frame_directions
    rng = np.random.default_rng(7)
    params = MappingParams()
    cal = subject62()
    q = branch_path(robot, params, n=60, seed=2)
    reference = robot_made_motion(robot, cal, params, q)
    # subject "79": the same motion seen through hand frames turned by C (H' = H C)
    C = {s: rpy_to_matrix(rng.uniform(-1.5, 1.5, 3)) for s in SIDES}
    other = _rotated_hands(reference, C)
    ref_dirs = hand_frame_directions([reference], min_elbow_bend_deg=5.0)
    full = hand_alignment([other], ref_dirs, method='anatomical', min_elbow_bend_deg=5.0)
    minimal = hand_alignment([other], ref_dirs, method='forearm', min_elbow_bend_deg=5.0)
    own = hand_frame_directions([other], min_elbow_bend_deg=5.0)
    for s in SIDES:
        # R^align takes the subject's hand coordinates to the reference's: here C
        assert np.allclose(full[s], C[s], atol=1e-9)
        assert np.allclose(minimal[s] @ own[s].forearm, ref_dirs[s].forearm, atol=1e-12)
        assert np.allclose(minimal[s].T @ minimal[s], np.eye(3), atol=1e-12)
    expected = Mapper(robot, cal, params).map_motion(reference)
    mapper = Mapper(robot, cal.with_hand_alignment(full), params)
    mapped = mapper.map_motion(other)
    assert np.max(np.abs(mapped.q - expected.q)) < 1e-9
    for s in SIDES:
        # R = R^hand R^alignᵀ R^off
        assert np.allclose(mapped.targets[s][:, :3, :3],
                           other.arms[s].hand_rotation @ full[s].T @ params.hand_to_tool(s))
        assert mapped.report.sides[s].within_tolerance == len(q)
    # the live path applies the same alignment
    previous = None
    for k in range(0, len(q), 10):
        sample = mapper.map_sample({s: other.arms[s].wrist[k] for s in SIDES},
                                   {s: other.arms[s].hand_rotation[k] for s in SIDES},
                                   previous)
        previous = sample.q
    assert np.allclose(previous, mapped.q[50], atol=1e-9)
    # without the alignment the turned frames map elsewhere
    unaligned = Mapper(robot, cal, params).map_motion(other)
    assert np.max(np.abs(wrapped(unaligned.q - expected.q))) > 0.1


def test_hand_alignment_bad_input():
    from hdrrt_ros.capture.calibration import hand_alignment, hand_frame_directions
    with pytest.raises(CalibrationError, match='at least one'):
        hand_frame_directions([])
    arms = {s: _poses(np.zeros((3, 3)), [[0.0, 0.0, -0.3]] * 3, [[0.0, 0.0, -0.55]] * 3,
                      np.broadcast_to(np.eye(3), (3, 3, 3))) for s in SIDES}
    straight = synthetic_motion(arms, trial='62_01')
    with pytest.raises(CalibrationError, match='bent'):
        hand_frame_directions([straight])
    with pytest.raises(CalibrationError, match='subjects'):
        hand_frame_directions([straight, synthetic_motion(arms, trial='79_01')])
    with pytest.raises(CalibrationError, match='method'):
        hand_alignment([straight], {}, method='kabsch')
    with pytest.raises(CalibrationError, match='reference.left'):
        hand_alignment([straight], {'left': None}, min_elbow_bend_deg=0.0)


def test_subject_79_trials_the_shared_offsets_cannot_map_are_refused(robot):
    # subject 79 mapped with its own hand alignment and the offsets chosen for subject 62:
    # 79_02's left wrist_3 turns across both ends of its range (refused, never a 2π jump);
    # 79_91 and 79_92 cross the wrist singularity (joint steps near 2 rad): bars missed
    from hdrrt_ros.robot.ur_arm import JointLimitError
    with pytest.raises(JointLimitError, match='left_wrist_3_joint'):
        map_motion(load_arm_motion(DATA / '79_02.bvh.gz'), robot)
    for trial in ('79_91', '79_92'):
        report = map_motion(load_arm_motion(DATA / f'{trial}.bvh.gz'), robot).report
        assert any('joint steps' in line for line in report.failed_bars(0.99)), trial


def test_the_default_calibration_is_the_operators(robot):
    from hdrrt_ros.capture.calibration import load_operator_calibration
    from hdrrt_ros.capture.mapping import default_calibration
    motion = load_arm_motion(DATA / '62_04.bvh.gz')
    cal = default_calibration(motion)
    assert cal.has_hand_alignment and cal.source == load_operator_calibration('62').source
    orphan = synthetic_motion({s: _poses(np.zeros((2, 3)), np.zeros((2, 3)), np.zeros((2, 3)),
                                         np.broadcast_to(np.eye(3), (2, 3, 3))) for s in SIDES},
                              trial='12345_01')
    with pytest.raises(CalibrationError, match='hdrrt_calibrate'):
        default_calibration(orphan)

"""Tests of the dual-UR5 robot model: URDF, generator, kinematics, limits, collision pairs."""

from __future__ import annotations

from pathlib import Path
import shutil
import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest

from hdrrt_ros.robot.description import (ARM_JOINTS, matrix_to_rpy, mount_rotation,
                                         RobotDescription, RobotDescriptionError, rpy_to_matrix)
from hdrrt_ros.robot.model import DualArmRobot
from hdrrt_ros.robot.urdf import generate_urdf
from hdrrt_ros.tools.urdf_gen import main as urdf_gen_main

ROOT = Path(__file__).resolve().parents[2]
URDF = ROOT / 'urdf' / 'dual_ur5.urdf'
YAML = ROOT / 'config' / 'robot' / 'dual_ur5.yaml'


@pytest.fixture(scope='module')
def robot():
    return DualArmRobot(URDF, YAML)


def ur5_dh(q):
    """Standard-DH forward kinematics of a UR5 (Universal Robots' published parameters)."""
    d = [0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823]
    a = [0.0, -0.425, -0.39225, 0.0, 0.0, 0.0]
    alpha = [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]
    t = np.eye(4)
    for i in range(6):
        ct, st = np.cos(q[i]), np.sin(q[i])
        ca, sa = np.cos(alpha[i]), np.sin(alpha[i])
        t = t @ np.array([[ct, -st * ca, st * sa, a[i] * ct],
                          [st, ct * ca, -ct * sa, a[i] * st],
                          [0.0, sa, ca, d[i]],
                          [0.0, 0.0, 0.0, 1.0]])
    return t


def test_urdf_parses_with_pinocchio(robot):
    assert robot.model.nq == 12 and robot.model.nv == 12
    assert robot.joint_names == tuple(f'{s}_{j}' for s in ('left', 'right') for j in ARM_JOINTS)
    for side in ('left', 'right'):
        for link in ('base_link', 'shoulder_link', 'forearm_link', 'tool0', 'base'):
            assert robot.model.existFrame(f'{side}_{link}')
    q = np.arange(12) * 0.1
    assert np.array_equal(robot.from_pinocchio(robot.to_pinocchio(q)), q)


def test_check_urdf_accepts_the_urdf():
    exe = shutil.which('check_urdf') or str(Path(sys.executable).parent / 'check_urdf')
    if not Path(exe).exists():
        pytest.skip('check_urdf not installed')
    out = subprocess.run([exe, str(URDF)], capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    assert 'Successfully Parsed XML' in out.stdout


def test_committed_urdf_equals_generator_output(tmp_path):
    assert URDF.read_text() == generate_urdf(RobotDescription.from_yaml(YAML))
    assert urdf_gen_main(['--check', '--description', str(YAML), '-o', str(URDF)]) == 0
    stale = tmp_path / 'stale.urdf'
    stale.write_text(URDF.read_text().replace('0.425', '0.42'))
    assert urdf_gen_main(['--check', '--description', str(YAML), '-o', str(stale)]) == 1


def test_forward_kinematics_equals_dh_with_mount(robot):
    rng = np.random.default_rng(3)
    rz_pi = np.diag([-1.0, -1.0, 1.0, 1.0])      # base_link → UR 'base' (DH frame 0)
    for q in rng.uniform(-2 * np.pi, 2 * np.pi, (20, 12)):
        poses = robot.frame_placements(q, ['left_tool0', 'right_tool0'])
        for k, side in enumerate(('left', 'right')):
            mount = robot.description.mount_placement(side)
            # DH frame 6 is the tool flange tool0 of ur_description
            want = mount @ rz_pi @ ur5_dh(q[6 * k:6 * k + 6])
            assert np.abs(poses[k] - want).max() < 1e-9


def test_mount_matches_issue_3(robot):
    for side, sign in (('left', 1.0), ('right', -1.0)):
        t = robot.frame_placements(np.zeros(12), [f'{side}_base_link'])[0]
        assert np.allclose(t[:3, 3], [0.0, sign * 0.27, 0.55])
        axis = np.array([-0.68, sign * 0.52, -0.52])
        assert np.allclose(t[:3, 2], axis / np.linalg.norm(axis))
        # pan_roll = 0: the shoulder-lift axis at shoulder_pan = 0 is horizontal, outward
        assert abs(t[2, 1]) < 1e-12 and sign * t[1, 1] > 0.0
        # shoulder = meeting point of the pan and lift axes, on the pan axis
        s = robot.frame_positions(np.zeros(12), [robot.arm_frame(side, 'shoulder')])[0]
        assert np.allclose(s, t[:3, 3] + 0.089159 * t[:3, 2])
    rot = mount_rotation([-0.68, 0.52, -0.52], 0.3, 'right')
    assert np.allclose(rpy_to_matrix(matrix_to_rpy(rot)), rot)


def test_limits(robot):
    assert np.allclose(robot.upper, 2 * np.pi) and np.allclose(robot.lower, -2 * np.pi)
    assert np.allclose(robot.velocity_limit, 3.15)
    assert np.allclose(robot.acceleration_limit, 5.0)
    assert np.allclose(robot.effort_limit, [150, 150, 150, 28, 28, 28] * 2)
    assert robot.configuration_space().dim == 12


def test_self_collision_pairs(robot):
    pairs = {frozenset(p) for p in robot.self_collision_pairs()}
    assert frozenset(('left_base', 'right_base')) not in pairs          # both fixed
    assert frozenset(('left_base', 'torso')) not in pairs               # mounted on it
    assert frozenset(('left_upper_arm', 'left_forearm')) not in pairs   # adjacent
    assert frozenset(('left_wrist_3', 'left_hand')) not in pairs        # same joint
    assert frozenset(('left_hand', 'right_hand')) in pairs
    assert frozenset(('left_base', 'right_hand')) in pairs
    assert frozenset(('right_forearm', 'head')) in pairs
    assert frozenset(('left_shoulder', 'left_hand')) in pairs
    assert len(pairs) == len(robot.self_collision_pairs())


# (pair, index of the one joint that moves one body relative to the other)
EXCLUDED_SWEEPS = [(('forearm', 'wrist_2'), 3), (('wrist_1', 'wrist_3'), 4),
                   (('wrist_1', 'hand'), 4), (('base', 'upper_arm'), 1),
                   (('shoulder', 'head'), 0)]


def test_excluded_pairs_cannot_touch(robot):
    """Sweep the joint between each excluded pair (0.25° steps): never in contact.

    The relative pose of each pair depends on that one joint only. Every
    point of these shapes is within 0.6 m of the swept axis, so between two
    samples Δθ = 0.25° apart a distance changes by at most 0.6 · Δθ / 2 ≈ 1.3 mm
    from the nearer sample: a sampled minimum above 1.5 mm proves no contact.
    """
    assert {frozenset(p) for p, _ in EXCLUDED_SWEEPS} == \
        {frozenset(p) for p in robot.description.exclude}
    gm = robot.geometry_model.copy()
    for (a, b), _ in EXCLUDED_SWEEPS:
        gm.addCollisionPair(pin.CollisionPair(gm.getGeometryId(f'left_{a}'),
                                              gm.getGeometryId(b if b == 'head'
                                                               else f'left_{b}')))
    gd = pin.GeometryData(gm)
    data = robot.create_data()
    rng = np.random.default_rng(5)
    angles = np.linspace(-np.pi, np.pi, 1441)
    low = np.full(len(EXCLUDED_SWEEPS), np.inf)
    for base_q in rng.uniform(-np.pi, np.pi, (2, 12)):
        for k, (_, joint) in enumerate(EXCLUDED_SWEEPS):
            for angle in angles:
                q = base_q.copy()
                q[joint] = angle
                pin.computeDistances(robot.model, data, gm, gd, robot.to_pinocchio(q))
                low[k] = min(low[k], gd.distanceResults[k].min_distance)
    assert np.all(low > 1.5e-3), low


def test_named_frames(robot):
    assert robot.arm_frame('left', 'elbow') == 'left_forearm_link'
    assert robot.arm_frame('right', 'tool0') == 'right_tool0'
    with pytest.raises(Exception, match='arm frame'):
        robot.arm_frame('left', 'knee')
    with pytest.raises(Exception, match='shape'):
        robot.frame_placements(np.zeros(6), ['left_tool0'])
    p = robot.frame_positions(np.zeros((3, 12)), ['left_tool0', 'right_forearm_link'])
    assert p.shape == (3, 2, 3)


def _write_yaml(tmp_path, old, new):
    text = YAML.read_text()
    assert old in text
    path = tmp_path / 'robot.yaml'
    path.write_text(text.replace(old, new))
    return path


@pytest.mark.parametrize('old, new, match', [
    ('lateral: 0.27', 'lateral: wide', r'mount\.lateral: expected a finite number'),
    ('velocity_limit: [3.15, 3.15, 3.15, 3.15, 3.15, 3.15]', 'velocity_limit: [3.15]',
     r'ur5\.velocity_limit: expected a list of 6'),
    ('shape: capsule, a: [0.0, 0.0, 0.0], b: [0.0, 0.0, 0.04], radius: 0.075',
     'shape: cone, a: [0.0, 0.0, 0.0], b: [0.0, 0.0, 0.04], radius: 0.075',
     r"collision\.arm\[0\]\.shape: expected one of"),
    ('b: [0.0, 0.0, 0.04], radius: 0.075', 'b: [0.0, 0.0, 0.04], radius: -1',
     r'collision\.arm\[0\]\.radius: expected a positive number'),
    ('frame: base_link', 'frame: pelvis', r"collision\.arm\[0\]\.frame: 'pelvis'"),
    ('[shoulder, head]]', '[shoulder, knee]]', r'collision\.exclude\[4\]'),
    ('pan_axis: [-0.68, 0.52, -0.52]', 'pan_axis: [0, 0, 1]', r'mount\.pan_axis'),
])
def test_description_errors_name_file_and_field(tmp_path, old, new, match):
    path = _write_yaml(tmp_path, old, new)
    with pytest.raises(RobotDescriptionError, match=match) as info:
        RobotDescription.from_yaml(path)
    assert str(path) in str(info.value)


def test_stale_urdf_is_detected(tmp_path):
    path = _write_yaml(tmp_path, 'lateral: 0.27', 'lateral: 0.30')
    with pytest.raises(RobotDescriptionError, match='regenerate'):
        DualArmRobot(URDF, path)
    fresh = tmp_path / 'fresh.urdf'
    assert urdf_gen_main(['--description', str(path), '-o', str(fresh)]) == 0
    moved = DualArmRobot(fresh, path)
    assert np.isclose(moved.frame_positions(np.zeros(12), ['left_base_link'])[0][1], 0.30)

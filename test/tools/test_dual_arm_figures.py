"""Stick figures and trajectory plots of dual-arm paths."""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.robot.model import DualArmRobot
from hdrrt_ros.tools.dual_arm_figures import (demonstration_snapshots, dual_arm_snapshots,
                                              joint_trajectory_figure, robot_sticks, STICK_LINKS)


def test_sticks_run_from_the_mount_to_the_tool_flange():
    robot = DualArmRobot()
    q = np.random.default_rng(3).uniform(-2.0, 2.0, 12)
    sticks = robot_sticks(robot, q)
    for side in ('left', 'right'):
        assert sticks[side].shape == (len(STICK_LINKS), 3)
        ends = robot.frame_positions(q, [f'{side}_base_link', f'{side}_tool0'])
        np.testing.assert_allclose(sticks[side][[0, -1]], ends, atol=1e-12)


def test_figures_are_written(tmp_path):
    robot = DualArmRobot()
    path = np.linspace(np.zeros(12), np.full(12, 0.5), 7)
    out = dual_arm_snapshots(robot, {'a': path}, tmp_path / 'snap.png', snapshots=3,
                             boxes=[(np.array([0.7, 0.0, -0.12]), np.array([0.8, 1.4, 0.04]))])
    assert out.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    t = np.linspace(0.0, 1.0, 7)
    out = joint_trajectory_figure({'a': (t, path, np.gradient(path, t, axis=0))},
                                  robot.joint_names, tmp_path / 'traj.png',
                                  velocity_limit=robot.velocity_limit)
    assert out.stat().st_size > 10_000


def test_demonstration_key_frames_are_written(tmp_path):
    robot = DualArmRobot()
    path = np.linspace(np.zeros(12), np.full(12, 0.5), 9)
    human = np.tile([[0.0, 0.18, 0.0], [0.0, 0.2, -0.3], [0.1, 0.2, -0.5],
                     [0.0, -0.18, 0.0], [0.0, -0.2, -0.3], [0.1, -0.2, -0.5]], (9, 1, 1))
    table = (np.array([0.7, 0.0, -0.12]), np.array([0.8, 1.4, 0.04]))
    out = demonstration_snapshots(robot, path, human, tmp_path / 'demo.png', scale=1.45,
                                  key_frames=3, boxes=[table])
    assert out.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    with pytest.raises(ValueError, match='must be'):
        demonstration_snapshots(robot, path, human[:5], tmp_path / 'bad.png')

"""The viewer's robot geometry: URDF visuals, the collision switch, and kinematics."""

from __future__ import annotations

import re

import numpy as np

from hdrrt_ros.viewer.geometry import RobotGeometry


def test_visual_primitives_are_the_urdf_visuals(assets):
    robot = assets.robot
    text = assets.urdf_path.read_text(encoding='utf-8')
    assert len(robot.visual) == len(re.findall(r'<visual[\s>]', text))
    assert {p.kind for p in robot.visual} <= {'box', 'sphere', 'cylinder'}
    assert set(p.link for p in robot.visual) <= set(robot.links)
    assert 'torso' in {p.link for p in robot.visual}


def test_collision_geometry_follows_the_urdf_or_else_the_description(assets):
    robot = assets.robot
    n_urdf = len(re.findall(r'<collision[\s>]', assets.urdf_path.read_text(encoding='utf-8')))
    if n_urdf:
        assert robot.collision_source == 'urdf'
        assert len(robot.collision) == n_urdf
        assert {p.kind for p in robot.collision} <= {'box', 'sphere', 'capsule', 'cylinder'}
    else:
        assert robot.collision_source == 'description'
        # 8 capsules per arm + torso, neck and head of config/robot/dual_ur5.yaml
        assert len(robot.collision) == 19
        assert sum(p.kind == 'capsule' for p in robot.collision) == 17
    bare = RobotGeometry(assets.urdf_path)
    assert bare.collision_source == ('urdf' if n_urdf else 'none')


def test_link_poses_match_the_planner_model(assets):
    from hdrrt_ros.robot.scene import load_assembly_task
    task = load_assembly_task()
    robot = task.scene.robot
    q = np.vstack([task.q_start, task.q_goal])
    tools = assets.robot.points(q, robot.joint_names, ['left_tool0', 'right_tool0'])
    import pinocchio as pin
    data = robot.create_data()
    for i, qi in enumerate(q):
        pin.framesForwardKinematics(robot.model, data, robot.to_pinocchio(qi))
        for k, frame in enumerate(('left_tool0', 'right_tool0')):
            np.testing.assert_allclose(tools[i, k], data.oMf[robot.frame_id(frame)].translation,
                                       atol=1e-12)

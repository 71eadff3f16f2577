"""Analytic UR inverse kinematics: round trips, branches, continuity, URDF matching."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from scipy.optimize import brentq

from hdrrt_ros.robot.ur_arm import BranchIk, JointLimitError, solve_trajectory, UrKinematics
from hdrrt_ros.robot.ur_kinematics import (Branch, branch_of, BRANCHES, IkError,
                                           nearest_equivalent, NotUrLikeError, pose_error, UR10,
                                           UR3, UR5, ur5_fk, ur5_ik, ur_fk, ur_ik, ur_jacobian)

TWO_PI = 2.0 * math.pi
UR5_JOINTS = ['shoulder_pan_joint', 'shoulder_lift_joint', 'elbow_joint', 'wrist_1_joint',
              'wrist_2_joint', 'wrist_3_joint']

# The UR5 chain of example-robot-data 6.0.0, robots/ur_description/urdf/ur5_robot.urdf
# (joint origins, axes, limits and the tool0 frame; numbers taken once, no dependency).
_UR5_ROWS = [
    ('shoulder_pan_joint', 'base_link', 'shoulder_link', '0 0 0', '0 0 0.089159', '0 0 1',
     6.28318530718),
    ('shoulder_lift_joint', 'shoulder_link', 'upper_arm_link', '0 1.57079632679 0',
     '0 0.13585 0', '0 1 0', 6.28318530718),
    ('elbow_joint', 'upper_arm_link', 'forearm_link', '0 0 0', '0 -0.1197 0.425', '0 1 0',
     3.14159265359),
    ('wrist_1_joint', 'forearm_link', 'wrist_1_link', '0 1.57079632679 0', '0 0 0.39225',
     '0 1 0', 6.28318530718),
    ('wrist_2_joint', 'wrist_1_link', 'wrist_2_link', '0 0 0', '0 0.093 0', '0 0 1',
     6.28318530718),
    ('wrist_3_joint', 'wrist_2_link', 'wrist_3_link', '0 0 0', '0 0 0.09465', '0 1 0',
     6.28318530718),
]


def ur5_urdf(mount_rpy: str = '0 0 0', mount_xyz: str = '0 0 0', hand_rpy: str = '0 0 0',
             hand_xyz: str = '0 0 0', rows: list | None = None, joint_type: str = 'revolute'
             ) -> str:
    """Return a single-UR5 URDF on a ``torso`` link, with a ``hand`` frame after tool0."""
    links = ['torso', 'base_link', 'shoulder_link', 'upper_arm_link', 'forearm_link',
             'wrist_1_link', 'wrist_2_link', 'wrist_3_link', 'tool0', 'hand']
    parts = ['<robot name="ur5">'] + [f'<link name="{name}"/>' for name in links]

    def fixed(name, parent, child, rpy, xyz):
        return (f'<joint name="{name}" type="fixed"><parent link="{parent}"/>'
                f'<child link="{child}"/><origin rpy="{rpy}" xyz="{xyz}"/></joint>')

    parts.append(fixed('mount', 'torso', 'base_link', mount_rpy, mount_xyz))
    for name, parent, child, rpy, xyz, axis, limit in rows or _UR5_ROWS:
        parts.append(
            f'<joint name="{name}" type="{joint_type}"><parent link="{parent}"/>'
            f'<child link="{child}"/><origin rpy="{rpy}" xyz="{xyz}"/><axis xyz="{axis}"/>'
            f'<limit effort="150" lower="{-limit}" upper="{limit}" velocity="3.15"/></joint>')
    parts.append(fixed('tool0_fixed', 'wrist_3_link', 'tool0', '-1.57079632679 0 0',
                       '0 0.0823 0'))
    parts.append(fixed('hand_fixed', 'tool0', 'hand', hand_rpy, hand_xyz))
    return ''.join(parts) + '</robot>'


def pin_pose(model, data, q, base='torso', tool='hand'):
    """Return base⁻¹ · tool of a pinocchio model at the arm joints q."""
    pin.framesForwardKinematics(model, data, np.asarray(q, dtype=float))
    oMb = data.oMf[model.getFrameId(base)]
    oMt = data.oMf[model.getFrameId(tool)]
    return (oMb.inverse() * oMt).homogeneous


def away_from_singularities(q, dh=UR5, margin=0.05):
    """Return the mask of configurations whose three Jacobian factors exceed margin."""
    t2, t3, t4 = q[:, 1], q[:, 2], q[:, 3]
    shoulder = dh.a2 * np.cos(t2) + dh.a3 * np.cos(t2 + t3) + dh.d5 * np.sin(t2 + t3 + t4)
    return (np.abs(shoulder) > margin) & (np.abs(np.sin(t3)) > margin) \
        & (np.abs(np.sin(q[:, 4])) > margin)


def wrapped_gap(a, b):
    """Return max |a − b| modulo 2π."""
    return float(np.max(np.abs((a - b + math.pi) % TWO_PI - math.pi)))


def smooth_path(rng, q0, n=400, amplitude=0.4):
    """Return a smooth joint path around q0 (sum of sines), shape (n, 6)."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    amp = rng.uniform(-amplitude, amplitude, 6)
    freq = rng.uniform(0.3, 1.5, 6)
    phase = rng.uniform(0, TWO_PI, 6)
    return q0 + amp * (np.sin(TWO_PI * freq * t + phase) - np.sin(phase))


# ------------------------------------------------------------------------------------------
# FK and closed-form IK
# ------------------------------------------------------------------------------------------

def test_fk_zero_pose_is_the_data_sheet_pose():
    T = ur5_fk(np.zeros(6))
    # stretched along −x_0: (a2 + a3, −(d4 + d6), d1 − d5), flange z along −y_0
    np.testing.assert_allclose(T[:3, 3], [-0.81725, -0.19145, 0.089159 - 0.09465], atol=1e-12)
    np.testing.assert_allclose(T[:3, 2], [0.0, -1.0, 0.0], atol=1e-12)


def test_jacobian_matches_finite_differences(rng):
    q = rng.uniform(-math.pi, math.pi, 6)
    J = ur_jacobian(q)
    h = 1e-6
    for i in range(6):
        dq = np.zeros(6)
        dq[i] = h
        Tp, Tm = ur_fk(q + dq), ur_fk(q - dq)
        np.testing.assert_allclose(J[:3, i], (Tp[:3, 3] - Tm[:3, 3]) / (2 * h), atol=1e-8)
        dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ ur_fk(q)[:3, :3].T
        np.testing.assert_allclose(J[3:, i], [dR[2, 1], dR[0, 2], dR[1, 0]], atol=1e-8)


@pytest.mark.parametrize('dh', [UR5, UR3, UR10], ids=lambda d: d.name)
def test_every_solution_reproduces_the_pose(dh, rng):
    q = rng.uniform(-math.pi, math.pi, (400, 6))
    T = ur_fk(q, dh)
    sol = ur_ik(T, dh)
    assert sol.q.shape == (400, 8, 6) and sol.valid.shape == (400, 8)
    assert np.all(np.isnan(sol.q) == ~sol.valid[..., None])
    assert sol.valid.sum() > 0.8 * sol.valid.size      # most branches reach most poses
    q_ok = sol.q[sol.valid]
    T_ok = np.broadcast_to(T[:, None], (400, 8, 4, 4))[sol.valid]
    pos, rot = pose_error(ur_fk(q_ok, dh), T_ok)
    assert pos.max() < 1e-9 and rot.max() < 1e-9
    # each row carries the label of its branch
    np.testing.assert_array_equal(branch_of(q_ok, dh),
                                  np.broadcast_to(sol.branches, (400, 8, 3))[sol.valid])
    # the original configuration is the solution in its own branch
    keep = away_from_singularities(q, dh)
    rows = np.array([Branch(*b).index for b in branch_of(q, dh)])
    found = sol.q[np.arange(400), rows]
    assert wrapped_gap(found[keep], q[keep]) < 1e-8


def test_vectorised_and_scalar_paths_agree(rng):
    q = rng.uniform(-math.pi, math.pi, (20, 6))
    T = ur5_fk(q)
    batch = ur5_ik(T)
    for k in range(20):
        np.testing.assert_array_equal(ur5_fk(q[k]), T[k])
        single = ur5_ik(T[k])
        np.testing.assert_array_equal(single.valid, batch.valid[k])
        np.testing.assert_allclose(single.q, batch.q[k], atol=1e-14, equal_nan=True)


def test_branch_labels_are_stable_along_smooth_paths(rng):
    checked = 0
    while checked < 10:
        q0 = rng.uniform(-math.pi, math.pi, 6)
        path = smooth_path(rng, q0, n=300, amplitude=0.3)
        if not np.all(away_from_singularities(path)):
            continue
        labels = branch_of(path)
        assert np.all(labels == labels[0])
        sol = ur5_ik(ur5_fk(path))
        row = Branch(*labels[0]).index
        assert np.all(sol.valid[:, row])
        assert wrapped_gap(sol.q[:, row], path) < 1e-8
        checked += 1


def test_elbow_label_geometry():
    # upright base, θ1 = 0 (x_1 = x_0, y_1 = z_0), forearm reaching toward −x_1:
    # elbow +1 is above the shoulder→wrist line
    for theta3, above in ((1.0, True), (-1.0, False)):
        theta2 = -0.3 - theta3 / 2
        q = np.array([0.0, theta2, theta3, -1.0, 1.0, 0.0])
        o1 = np.array([0.0, 0.0, UR5.d1])
        o2 = o1 + UR5.a2 * np.array([math.cos(theta2), 0.0, math.sin(theta2)])
        o3 = o2 + UR5.a3 * np.array([math.cos(theta2 + theta3), 0.0,
                                     math.sin(theta2 + theta3)])
        assert o3[0] - o1[0] < 0
        t = np.dot(o2 - o1, o3 - o1) / np.dot(o3 - o1, o3 - o1)
        assert ((o2 - o1 - t * (o3 - o1))[2] > 0) == above
        assert branch_of(q)[1] == (1 if above else -1)


def test_nearest_equivalent_respects_limits():
    lower, upper = np.full(6, -TWO_PI), np.full(6, TWO_PI)
    upper[2], lower[2] = math.pi, -math.pi
    q = np.array([3.0, -3.0, 3.0, -0.5, 0.2, 0.3])
    ref = np.array([-3.2, 8.0, -3.0, 5.0, -6.0, 6.5])
    out, ok = nearest_equivalent(q, ref, lower, upper)
    assert ok
    # nearest to ref, but 0.3 + 2π (nearest to 6.5) is beyond the limit 2π
    np.testing.assert_allclose(out, [3.0 - TWO_PI, -3.0 + TWO_PI, 3.0, -0.5 + TWO_PI,
                                     0.2 - TWO_PI, 0.3])
    # no equivalent of 1.0 in [0.2, 0.5]
    _, ok = nearest_equivalent(np.array([0, 0, 0, 0, 0, 1.0]), ref, np.r_[lower[:5], 0.2],
                               np.r_[upper[:5], 0.5])
    assert not ok


def test_ik_with_limits_returns_equivalents_near_the_reference(rng):
    q = rng.uniform(-5.0, 5.0, (50, 6))
    q[:, 2] = rng.uniform(-3.0, 3.0, 50)
    lower = np.array([-TWO_PI, -TWO_PI, -math.pi, -TWO_PI, -TWO_PI, -TWO_PI])
    sol = ur_ik(ur_fk(q), q_ref=q, limits=(lower, -lower))
    rows = np.array([Branch(*b).index for b in branch_of(q)])
    keep = away_from_singularities(q)
    np.testing.assert_allclose(sol.q[np.arange(50), rows][keep], q[keep], atol=1e-8)


# ------------------------------------------------------------------------------------------
# Singularities and unreachable poses
# ------------------------------------------------------------------------------------------

def test_wrist_singular_pose_keeps_the_reference_theta6():
    q = np.array([0.4, -1.1, 1.3, -0.7, 0.0, 0.0])
    T = ur5_fk(q)
    # θ5 = 0 on the shoulder branch of q; the other shoulder solution has θ5 ≠ 0
    singular_rows = [b.index for b in BRANCHES if b.shoulder == branch_of(q)[0]]
    for theta6_ref in (0.0, 1.0, -2.5):
        sol = ur5_ik(T, q_ref=[0, 0, 0, 0, 0, theta6_ref])
        assert np.all(sol.valid)
        np.testing.assert_array_equal(np.flatnonzero(sol.wrist_singular), singular_rows)
        np.testing.assert_allclose(sol.q[singular_rows, 5], theta6_ref)
        pos, rot = pose_error(ur5_fk(sol.q), np.broadcast_to(T, (8, 4, 4)))
        assert pos.max() < 1e-9 and rot.max() < 1e-9


def test_shoulder_singular_pose_merges_the_shoulder_branches():
    # a2 cos θ2 + a3 cos(θ2 + θ3) + d5 sin(θ2 + θ3 + θ4) = 0: o_5 in the plane of axes 1, 2
    t3, t234 = 1.2, -0.5

    def factor(t2):
        return UR5.a2 * math.cos(t2) + UR5.a3 * math.cos(t2 + t3) + UR5.d5 * math.sin(t234)

    t2 = brentq(factor, -2.5, -1.0)
    q = np.array([0.3, t2, t3, t234 - t2 - t3, 0.8, -0.4])
    T = ur5_fk(q)
    sol = ur5_ik(T)
    assert np.all(sol.valid)
    np.testing.assert_allclose(sol.q[:4, 0], sol.q[4:, 0], atol=1e-6)   # one θ1 left
    pos, rot = pose_error(ur5_fk(sol.q), np.broadcast_to(T, (8, 4, 4)))
    assert pos.max() < 1e-9 and rot.max() < 1e-9


def test_unreachable_poses_are_flagged_not_raised():
    T = np.tile(np.eye(4), (3, 1, 1))
    T[0, :3, 3] = [2.0, 0.0, 0.3]                  # beyond reach
    T[1, :3, 3] = [0.0, 0.0, 0.3 + UR5.d6]         # o_5 on the base axis (r < d4)
    T[1, :3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
    T[2, :3, 3] = [0.4, 0.3, 0.2]
    sol = ur5_ik(T)
    assert not sol.valid[0].any() and not sol.valid[1].any() and sol.valid[2].all()
    assert np.all(np.isnan(sol.q[:2]))


# ------------------------------------------------------------------------------------------
# Trajectories
# ------------------------------------------------------------------------------------------

def test_smooth_target_path_gives_back_the_joint_path(rng):
    q0 = np.array([2.9, -1.2, 1.5, -1.0, 1.2, 3.0])
    path = smooth_path(rng, q0, n=600)
    path[:, 0] = np.linspace(2.6, 3.9, 600)         # θ1 crosses π: must not wrap
    path[:, 5] = np.linspace(-4.0, 5.5, 600)        # θ6 crosses ±π twice
    assert np.all(away_from_singularities(path))
    branch = Branch(*branch_of(path[0]))
    traj = solve_trajectory(ur5_fk(path), branch=branch,
                            q_seed=path[0] + rng.normal(0, 0.05, 6))
    np.testing.assert_allclose(traj.q, path, atol=1e-9)
    assert traj.branch_switches == 0 and traj.n_unreachable == 0
    assert np.all(traj.branch == branch)
    assert traj.residual_pos_m.max() < 1e-9 and traj.residual_rot_rad.max() < 1e-9
    assert traj.step_rad[1:].max() <= np.abs(np.diff(path, axis=0)).max() + 1e-12


def test_first_sample_without_seed_and_seed_without_branch(rng):
    path = smooth_path(rng, np.array([-0.5, -2.0, -1.6, 0.8, -1.0, 0.5]), n=200)
    branch = Branch(*branch_of(path[0]))
    traj = solve_trajectory(ur5_fk(path), branch=branch)
    np.testing.assert_allclose(traj.q, path, atol=1e-9)
    # a seed 2π away in joints 1 and 4 selects those equivalents and the seed's branch
    shift = np.array([TWO_PI, 0, 0, -TWO_PI, 0, 0])
    traj = solve_trajectory(ur5_fk(path), q_seed=path[0] + shift)
    np.testing.assert_allclose(traj.q, path + shift, atol=1e-9)
    assert traj.initial_branch == branch
    with pytest.raises(IkError, match='branch'):
        solve_trajectory(ur5_fk(path), branch=None)


def test_wrist_turning_past_two_pi_starts_from_the_other_equivalent(rng):
    # θ6 turns from 3 rad to 7 rad: from the principal start (3 rad) it would pass +2π;
    # the trajectory starts from 3 − 2π instead and stays continuous, no 2π jump
    path = smooth_path(rng, np.array([0.4, -1.1, 1.3, -0.7, 1.2, 0.0]), n=300, amplitude=0.1)
    path[:, 5] = np.linspace(3.0, 7.0, 300)
    traj = solve_trajectory(ur5_fk(path), branch=Branch(*branch_of(path[0])))
    np.testing.assert_allclose(traj.q, path - np.array([0, 0, 0, 0, 0, TWO_PI]), atol=1e-9)
    assert traj.max_step_rad < 0.1 and traj.n_unreachable == 0


def test_a_turn_wider_than_the_joint_range_is_refused_naming_sample_and_joint(rng):
    path = smooth_path(rng, np.array([0.4, -1.1, 1.3, -0.7, 1.2, 0.0]), n=400, amplitude=0.1)
    path[:, 5] = np.linspace(-6.0, 7.0, 400)           # 13 rad > the 4π range
    T = ur5_fk(path)
    with pytest.raises(JointLimitError, match=r'sample \d+: joint joint_6 would leave') as err:
        solve_trajectory(T, branch=Branch(*branch_of(path[0])))
    assert err.value.joint == 'joint_6' and 0 < err.value.sample < 400
    # continuing from a seed cannot move the start: refused where the limit is crossed
    path[:, 5] = np.linspace(6.0, 6.6, 400)
    with pytest.raises(JointLimitError, match='q_seed') as err:
        solve_trajectory(ur5_fk(path), branch=Branch(*branch_of(path[0])), q_seed=path[0])
    assert err.value.sample == int(np.argmax(path[:, 5] > TWO_PI))


def test_path_touching_the_wrist_singularity_has_no_jump(rng):
    n = 401
    path = smooth_path(rng, np.array([0.4, -1.1, 1.3, -0.7, 0.5, 0.3]), n=n, amplitude=0.2)
    path[:, 4] = 0.3 * np.abs(np.linspace(-1.0, 1.0, n))      # θ5 = 0 exactly at k = 200
    path[:, 5] = np.linspace(-1.0, 1.0, n)
    traj = solve_trajectory(ur5_fk(path), branch=Branch(*branch_of(path[0])))
    assert not np.isnan(traj.q).any()
    assert traj.wrist_singular[200] and traj.branch_switches == 0
    assert traj.residual_pos_m.max() < 1e-9 and traj.residual_rot_rad.max() < 1e-9
    # θ6 is kept from the previous sample; θ4 + θ6 follows the path
    assert traj.q[200, 5] == pytest.approx(traj.q[199, 5])
    assert traj.max_step_rad <= 2.0 * np.abs(np.diff(path, axis=0)).max()
    np.testing.assert_allclose(np.delete(traj.q, 200, axis=0), np.delete(path, 200, axis=0),
                               atol=1e-6)


def test_crossing_the_wrist_singularity(rng):
    n = 201
    path = smooth_path(rng, np.array([0.4, -1.1, 1.3, -0.7, 0.5, 0.3]), n=n, amplitude=0.2)
    path[:, 4] = np.linspace(0.4, -0.4, n)
    T = ur5_fk(path)
    branch = Branch(*branch_of(path[0]))
    fixed = solve_trajectory(T, branch=branch)
    # the same branch beyond the singularity is (θ4 ± π, −θ5, θ6 ± π): reported as a jump
    assert fixed.branch_switches == 0 and fixed.max_step_rad > 3.0
    assert fixed.residual_pos_m.max() < 1e-9
    free = solve_trajectory(T, branch=branch, switch_branches=True)
    assert free.branch_switches == 1
    assert free.max_step_rad <= 2.0 * np.abs(np.diff(path, axis=0)).max()
    assert free.residual_pos_m.max() < 1e-9


def test_unreachable_samples_are_held_flagged_and_counted(rng):
    path = smooth_path(rng, np.array([0.3, -1.2, 1.5, -1.0, 1.2, 0.4]), n=100)
    T = ur5_fk(path)
    T[[0, 40, 41, 42], :3, 3] *= 3.0
    traj = solve_trajectory(T, branch=Branch(*branch_of(path[1])))
    assert traj.n_unreachable == 4
    np.testing.assert_array_equal(np.flatnonzero(~traj.reachable), [0, 40, 41, 42])
    assert not np.isnan(traj.q).any()
    np.testing.assert_array_equal(traj.q[0], traj.q[1])          # leading: first reachable
    np.testing.assert_array_equal(traj.q[40:43], np.tile(traj.q[39], (3, 1)))
    assert np.all(traj.residual_pos_m[[0, 40, 41, 42]] > 0.5)
    np.testing.assert_allclose(traj.q[43:], path[43:], atol=1e-9)
    assert traj.branch_switches == 0


def test_refinement_of_a_pose_slightly_out_of_reach():
    q = np.array([0.2, -0.5, 0.05, 0.3, 1.0, 0.2])    # nearly stretched
    T = ur5_fk(np.array([q, q]))
    shoulder = ur5_fk(np.r_[q[0], np.zeros(5)])[:3, 3]
    T[1, :3, 3] = shoulder + 1.003 * (T[1, :3, 3] - shoulder)
    beyond = 0.003 * np.linalg.norm(T[0, :3, 3] - shoulder)
    branch = Branch(*branch_of(q))
    held = solve_trajectory(T, branch=branch)
    refined = solve_trajectory(T, branch=branch, unreachable='refine')
    assert not held.reachable[1] and not refined.reachable[1] and refined.refined[1]
    assert np.all(refined.branch == branch)
    w = UrKinematics().params.rotation_weight_m
    error = np.hypot(refined.residual_pos_m[1], w * refined.residual_rot_rad[1])
    assert error < np.hypot(held.residual_pos_m[1], w * held.residual_rot_rad[1])
    assert refined.residual_pos_m[1] < beyond


# ------------------------------------------------------------------------------------------
# URDF chains
# ------------------------------------------------------------------------------------------

def rpy_with_z_along(direction):
    """Return a URDF rpy string of a rotation whose z axis is along direction."""
    z = np.asarray(direction, dtype=float)
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 0.0, 1.0], z)
    x /= np.linalg.norm(x)
    R = np.column_stack([x, np.cross(z, x), z])
    return ' '.join(repr(float(v)) for v in pin.rpy.matrixToRpy(R))


def check_chain(kin, model, rng, base='torso', tool='hand', n=20):
    data = model.createData()
    q = rng.uniform(kin.lower, kin.upper, (n, 6))
    T_pin = np.array([pin_pose(model, data, qk, base, tool) for qk in q])
    pos, rot = pose_error(kin.fk(q), T_pin)
    assert pos.max() < 1e-9 and rot.max() < 1e-9
    sol = kin.ik(T_pin, q_ref=q)
    assert np.all(np.isfinite(sol.q[sol.valid]))
    T_sol = np.array([pin_pose(model, data, qk, base, tool) for qk in sol.q[sol.valid]])
    pos, rot = pose_error(T_sol, np.broadcast_to(T_pin[:, None], (n, 8, 4, 4))[sol.valid])
    assert pos.max() < 1e-9 and rot.max() < 1e-9
    rows = np.array([Branch(*b).index for b in kin.branch_of(q)])
    keep = away_from_singularities(kin.to_dh(q))
    np.testing.assert_allclose(sol.q[np.arange(n), rows][keep], q[keep], atol=1e-8)


def test_from_pinocchio_on_the_ur_description_chain(rng):
    model = pin.buildModelFromXML(ur5_urdf())
    kin = UrKinematics.from_pinocchio(model, 'base_link', 'tool0', UR5_JOINTS)
    # ur_description's base_link is the DH base turned by π about z; tool0 is the DH flange
    np.testing.assert_allclose(kin.base_from_dh, np.diag([-1.0, -1.0, 1.0, 1.0]), atol=1e-10)
    np.testing.assert_allclose(kin.flange_to_tool, np.eye(4), atol=1e-10)
    np.testing.assert_array_equal(kin.joint_sign, np.ones(6))
    np.testing.assert_allclose(kin.joint_offset, np.zeros(6), atol=1e-10)
    np.testing.assert_allclose(kin.upper, [TWO_PI, TWO_PI, math.pi, TWO_PI, TWO_PI, TWO_PI],
                               atol=1e-10)
    assert kin.verified_error < 1e-12
    check_chain(kin, model, rng, base='base_link', tool='tool0')


def test_from_pinocchio_with_a_tilted_mount_and_a_hand_offset(rng):
    # left arm of the issue: shoulder-pan axis back, out and down
    mount = rpy_with_z_along([-0.68, 0.52, -0.52])
    model = pin.buildModelFromXML(ur5_urdf(mount_rpy=mount, mount_xyz='0.02 0.19 1.35',
                                           hand_rpy='0.3 -0.2 1.1', hand_xyz='0.01 -0.02 0.12'))
    kin = UrKinematics.from_pinocchio(model, 'torso', 'hand', UR5_JOINTS)
    z_dh_base = kin.base_from_dh[:3, 2]
    np.testing.assert_allclose(z_dh_base, np.array([-0.68, 0.52, -0.52]) / math.sqrt(
        0.68 ** 2 + 2 * 0.52 ** 2), atol=1e-10)
    check_chain(kin, model, rng)
    # a continuous trajectory in URDF coordinates
    path = smooth_path(rng, np.array([0.5, -1.4, 1.7, -0.9, 1.1, -0.6]), n=150)
    data = model.createData()
    T = np.array([pin_pose(model, data, qk) for qk in path])
    traj = kin.solve_trajectory(T, branch=Branch(*kin.branch_of(path[0])))
    np.testing.assert_allclose(traj.q, path, atol=1e-9)
    assert traj.residual_pos_m.max() < 1e-9


def test_from_pinocchio_finds_joint_signs_and_offsets(rng):
    rows = [list(r) for r in _UR5_ROWS]
    rows[2][3], rows[2][5] = '0 0.3 0', '0 -1 0'    # elbow: axis flipped, zero turned 0.3 rad
    rows[4][5] = '0 0 -1'                            # wrist 2 axis flipped
    model = pin.buildModelFromXML(ur5_urdf(rows=rows))
    kin = UrKinematics.from_pinocchio(model, 'torso', 'hand', UR5_JOINTS)
    np.testing.assert_array_equal(kin.joint_sign, [1, 1, -1, 1, -1, 1])
    np.testing.assert_allclose(kin.joint_offset, [0, 0, 0.3, 0, 0, 0], atol=1e-10)
    check_chain(kin, model, rng)


def test_from_pinocchio_rejects_chains_that_are_not_this_ur():
    model = pin.buildModelFromXML(ur5_urdf())
    with pytest.raises(NotUrLikeError, match=r'parallel axes 2 and 3 are 0\.425000 m apart'):
        UrKinematics.from_pinocchio(model, 'base_link', 'tool0', UR5_JOINTS, UR10)
    with pytest.raises(NotUrLikeError, match='in this order'):
        UrKinematics.from_pinocchio(model, 'base_link', 'tool0', UR5_JOINTS[::-1])
    with pytest.raises(NotUrLikeError, match="no frame 'flange'"):
        UrKinematics.from_pinocchio(model, 'base_link', 'flange', UR5_JOINTS)
    continuous = pin.buildModelFromXML(ur5_urdf(joint_type='continuous'))
    with pytest.raises(NotUrLikeError, match='continuous'):
        UrKinematics.from_pinocchio(continuous, 'base_link', 'tool0', UR5_JOINTS)


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------

def test_bad_input_raises_specific_errors():
    T = np.tile(np.eye(4), (3, 1, 1))
    T[1, :3, :3] *= 2.0
    with pytest.raises(IkError, match=r'T\[1\] is not a rigid transform'):
        ur5_ik(T)
    T[1] = np.eye(4)
    T[2, 0, 3] = np.nan
    with pytest.raises(IkError, match=r'NaN or inf in pose\(s\) \[2\]'):
        ur5_ik(T)
    with pytest.raises(IkError, match=r'shape \(3, 3\)'):
        ur5_ik(np.eye(3))
    with pytest.raises(IkError, match=r'shape \(5,\)'):
        ur5_fk(np.zeros(5))
    with pytest.raises(IkError, match='expected three signs'):
        Branch.coerce((1, 0, 1))
    with pytest.raises(IkError, match="'hold' or 'refine'"):
        solve_trajectory(ur5_fk(np.zeros((2, 6))), branch=0, unreachable='skip')
    assert [Branch.coerce(b.index) for b in BRANCHES] == list(BRANCHES)


# ------------------------------------------------------------------------------------------
# One pose, one branch, plain floats (BranchIk)
# ------------------------------------------------------------------------------------------

def test_branch_ik_gives_the_trajectory_solution_of_every_branch(rng):
    # signs, offsets, a tilted mount and a hand offset: every term of T = A T_06(s q + o) B
    rows = [list(r) for r in _UR5_ROWS]
    rows[2][3], rows[2][5] = '0 0.3 0', '0 -1 0'
    mount = rpy_with_z_along([-0.68, 0.52, -0.52])
    model = pin.buildModelFromXML(ur5_urdf(mount_rpy=mount, mount_xyz='0.02 0.19 1.35',
                                           hand_rpy='0.3 -0.2 1.1', hand_xyz='0.01 -0.02 0.12',
                                           rows=rows))
    kin = UrKinematics.from_pinocchio(model, 'torso', 'hand', UR5_JOINTS)
    data = model.createData()
    for branch in BRANCHES:
        q0 = kin.ik(pin_pose(model, data, np.array([0.5, -1.4, 1.7, -0.9, 1.1, -0.6]))).q[
            branch.index]
        path = smooth_path(rng, q0, n=60, amplitude=0.3)
        # θ6 winds past ±π (equivalents matter) and stays within ±2π (|q0| ≤ π)
        path[:, 5] += np.linspace(-2.5, 2.5, 60)
        T = np.array([pin_pose(model, data, qk) for qk in path])
        traj = kin.solve_trajectory(T, branch=branch, q_seed=path[0])
        fast = BranchIk(kin, branch)
        q_prev = path[0]
        for k in range(len(path)):
            solved = fast.solve(T[k, :3, :3].tolist(), T[k, :3, 3].tolist(), q_prev.tolist())
            if not traj.reachable[k] or traj.wrist_singular[k]:
                assert solved is None, (branch, k)
                q_prev = traj.q[k]
                continue
            q, pos, rot = solved
            np.testing.assert_allclose(q, traj.q[k], rtol=0, atol=1e-9, err_msg=str(branch))
            assert pos == pytest.approx(traj.residual_pos_m[k], abs=1e-12)
            assert rot == pytest.approx(traj.residual_rot_rad[k], abs=1e-9)
            q_prev = np.array(q)


def test_branch_ik_leaves_every_special_case_to_the_batch_path():
    q = [0.3, -1.2, 1.5, -1.0, 1.2, 0.4]
    branch = Branch(*branch_of(q))
    fast = BranchIk(UrKinematics(), branch)
    T = ur5_fk(q)
    solved = fast.solve(T[:3, :3].tolist(), T[:3, 3].tolist(), q)
    assert solved is not None and max(abs(a - b) for a, b in zip(solved[0], q)) < 1e-12
    assert solved[1] < 1e-12 and solved[2] < 1e-9
    # out of reach, singular wrist, non-finite: None (solve_trajectory decides: hold, θ6, error)
    assert fast.solve(T[:3, :3].tolist(), (3.0 * T[:3, 3]).tolist(), q) is None
    T_sing = ur5_fk([0.3, -1.2, 1.5, -1.0, 0.0, 0.4])
    assert fast.solve(T_sing[:3, :3].tolist(), T_sing[:3, 3].tolist(), q) is None
    assert fast.solve(T[:3, :3].tolist(), [math.nan, 0.0, 0.0], q) is None
    # no 2π-equivalent within narrow limits
    narrow = BranchIk(UrKinematics(lower=np.full(6, -0.5), upper=np.full(6, 0.5)), branch)
    assert narrow.solve(T[:3, :3].tolist(), T[:3, 3].tolist(), q) is None
    # the equivalent nearest q_previous is beyond +2π: None, never the 2π-lower one
    q_wound = [0.3, -1.2, 1.5, -1.0, 1.2, 0.4 + TWO_PI]
    assert fast.solve(T[:3, :3].tolist(), T[:3, 3].tolist(), q_wound) is None
    with pytest.raises(JointLimitError, match='sample 0: joint joint_6'):
        solve_trajectory(T[None], branch=branch, q_seed=q_wound)

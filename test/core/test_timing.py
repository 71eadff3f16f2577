"""Tests of hdrrt_ros.core.timing: joint limits file, TOPP-RA timing, dense re-check and repair."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hdrrt_ros.core.errors import InvalidParameterError, InvalidProblemError
from hdrrt_ros.robot.model import DualArmRobot
from hdrrt_ros.core.timing import (JointLimits, JointLimitsError, sample_path_densely,
                                   time_parameterize, time_parameterize_checked,
                                   TrajectoryRepairError)
from hdrrt_ros.robot.limits import load_joint_limits, load_robot_joint_limits

TOL = 1e-6


@pytest.fixture(scope='module')
def robot() -> DualArmRobot:
    return DualArmRobot()


@pytest.fixture(scope='module')
def limits(robot: DualArmRobot) -> JointLimits:
    return load_robot_joint_limits(robot)


def random_path(rng: np.random.Generator, n_points: int, step: float = 0.3) -> np.ndarray:
    return np.cumsum(rng.uniform(-step, step, (n_points, 12)), axis=0)


def check_trajectory(traj, path: np.ndarray, limits: JointLimits, dense: bool = True) -> None:
    t = traj.times
    assert t[0] == 0.0
    assert np.all(np.diff(t) > 0.0)
    np.testing.assert_allclose(traj.positions[0], path[0], atol=1e-9, rtol=0)
    np.testing.assert_allclose(traj.positions[-1], path[-1], atol=1e-9, rtol=0)
    assert np.all(traj.velocities[0] == 0.0) and np.all(traj.velocities[-1] == 0.0)
    assert np.all(np.abs(traj.velocities) <= limits.velocity * (1 + TOL))
    assert np.all(np.abs(traj.accelerations) <= limits.acceleration * (1 + TOL))
    if not dense:
        return
    # the samples are consistent: positions change as the velocities say
    dq = np.diff(traj.positions, axis=0)
    mean_v = 0.5 * (traj.velocities[1:] + traj.velocities[:-1]) * np.diff(t)[:, None]
    assert np.abs(dq - mean_v).max() < 1e-3


# -- joint limits file -----------------------------------------------------------------
def test_shipped_limits_match_urdf_and_cited_acceleration(robot, limits):
    assert limits.joint_names == robot.joint_names
    np.testing.assert_array_equal(limits.velocity, robot.velocity_limit)
    np.testing.assert_array_equal(limits.acceleration, np.full(12, 5.0))


def write_limits(tmp_path: Path, names, velocity=3.0, acceleration=5.0, skip=None,
                 extra: str = '') -> Path:
    lines = ['joint_limits:']
    for name in names:
        if name == skip:
            continue
        lines += [f'  {name}:', '    has_velocity_limits: true', f'    max_velocity: {velocity}',
                  '    has_acceleration_limits: true', f'    max_acceleration: {acceleration}']
    path = tmp_path / 'joint_limits.yaml'
    path.write_text('\n'.join(lines) + '\n' + extra)
    return path


def test_load_limits_errors_name_file_and_joint(tmp_path, robot):
    names = robot.joint_names
    urdf = robot.velocity_limit
    ok = load_joint_limits(write_limits(tmp_path, names), names, urdf)
    np.testing.assert_array_equal(ok.velocity, np.full(12, 3.0))
    with pytest.raises(JointLimitsError, match=r'joint_limits\.yaml.*right_elbow_joint.*missing'):
        load_joint_limits(write_limits(tmp_path, names, skip='right_elbow_joint'), names, urdf)
    with pytest.raises(JointLimitsError, match=r'left_shoulder_pan_joint\.max_velocity.*URDF'):
        load_joint_limits(write_limits(tmp_path, names, velocity=4.0), names, urdf)
    with pytest.raises(JointLimitsError, match=r'max_acceleration: expected a positive'):
        load_joint_limits(write_limits(tmp_path, names, acceleration=-1.0), names, urdf)
    with pytest.raises(JointLimitsError, match=r'max_acceleration: expected a positive'):
        load_joint_limits(write_limits(tmp_path, names, acceleration='.nan'), names, urdf)
    with pytest.raises(JointLimitsError, match=r'cannot read'):
        load_joint_limits(tmp_path / 'nope.yaml', names, urdf)
    bad = tmp_path / 'bad.yaml'
    bad.write_text('limits: {}\n')
    with pytest.raises(JointLimitsError, match=r'bad\.yaml.*joint_limits'):
        load_joint_limits(bad, names, urdf)


def test_missing_velocity_limit_falls_back_to_urdf(tmp_path, robot):
    names = robot.joint_names
    text = 'joint_limits:\n' + ''.join(
        f'  {n}:\n    has_acceleration_limits: true\n    max_acceleration: 2\n' for n in names)
    path = tmp_path / 'limits.yaml'
    path.write_text(text)
    lim = load_joint_limits(path, names, robot.velocity_limit)
    np.testing.assert_array_equal(lim.velocity, robot.velocity_limit)
    with pytest.raises(JointLimitsError, match='no URDF velocity'):
        load_joint_limits(path, names)


# -- time parameterisation ---------------------------------------------------------------
def test_random_paths_respect_limits_and_rest_at_ends(limits):
    rng = np.random.default_rng(4)
    for n_points in (2, 5, 12):
        path = random_path(rng, n_points)
        traj = time_parameterize(path, limits, sample_period=0.01)
        check_trajectory(traj, path, limits)
        assert np.diff(traj.times).max() <= 0.01 + 1e-12
        assert 1.0 <= traj.time_stretch < 1.2


def test_profile_equals_toppra_evaluation(limits):
    from hdrrt_ros.core.timing import _geometric_path, _toppra_trajectory
    geo = _geometric_path(random_path(np.random.default_rng(12), 7))
    profile = _toppra_trajectory(geo, limits)
    ref = profile.reference
    assert profile.duration == pytest.approx(ref.duration, rel=1e-12)
    t = np.linspace(0.0, profile.duration, 333)
    q, qd, qdd = profile(t)
    np.testing.assert_allclose(q, ref(t), atol=1e-9)
    np.testing.assert_allclose(qd, ref(t, 1), atol=1e-9)
    np.testing.assert_allclose(qdd, ref(t, 2), atol=1e-7)


def test_sampling_at_waypoints(limits):
    path = random_path(np.random.default_rng(5), 6)
    traj = time_parameterize(path, limits, sample_period=None)
    check_trajectory(traj, path, limits, dense=False)
    np.testing.assert_allclose(traj.positions, path, atol=1e-9)
    np.testing.assert_allclose(traj.times, traj.waypoint_times)


def test_scaling_slows_down(limits):
    rng = np.random.default_rng(6)
    # long, nearly straight path (12 rad on the fastest joint): velocity-bound
    direction = rng.uniform(-1, 1, 12)
    direction /= np.abs(direction).max()
    path = np.linspace(0, 1, 4)[:, None] * 12.0 * direction + rng.normal(0, 0.01, (4, 12))
    full = time_parameterize(path, limits)
    half_v = time_parameterize(path, limits, velocity_scaling=0.5)
    check_trajectory(half_v, path, limits.scaled(0.5, 1.0))
    # bang-coast-bang on the fastest joint: T = d / v + v / a
    d, v, a = 12.0, 3.15, 5.0
    expected = (d / (0.5 * v) + 0.5 * v / a) / (d / v + v / a)
    assert half_v.duration / full.duration == pytest.approx(expected, rel=0.03)
    assert 1.7 < half_v.duration / full.duration < 2.0
    # scaling v by c and a by c² scales time by exactly 1/c (up to discretisation)
    both = time_parameterize(path, limits, velocity_scaling=0.5, acceleration_scaling=0.25)
    check_trajectory(both, path, limits.scaled(0.5, 0.25))
    assert both.duration / full.duration == pytest.approx(2.0, rel=0.01)
    # MoveIt semantics: 0 means 1.0
    zero = time_parameterize(path, limits, velocity_scaling=0.0, acceleration_scaling=0)
    assert zero.duration == pytest.approx(full.duration, rel=1e-12)


def test_max_points_bounds_a_long_trajectory(limits):
    rng = np.random.default_rng(8)
    path = random_path(rng, 5)
    nominal = time_parameterize(path, limits, sample_period=0.02)
    slow = time_parameterize(path, limits, 1e-6, 1e-6, sample_period=0.02, max_points=2000)
    assert len(slow.times) == 2000 and slow.times[-1] == slow.duration
    assert slow.duration > 1e5 * nominal.duration
    assert np.allclose(np.diff(slow.times), slow.duration / 1999)
    assert np.allclose(slow.positions[[0, -1]], nominal.positions[[0, -1]])
    # a short one keeps its period
    bounded = time_parameterize(path, limits, sample_period=0.02, max_points=2000)
    assert np.array_equal(bounded.times, nominal.times)
    for bad in (1, 0, 2.5, True):
        with pytest.raises(InvalidParameterError, match='max_points'):
            time_parameterize(path, limits, max_points=bad)


@pytest.mark.parametrize('factor', [-0.1, 1.5, float('nan'), '0.5', True])
def test_bad_scaling_factor(limits, factor):
    path = random_path(np.random.default_rng(7), 3)
    with pytest.raises(InvalidParameterError, match='velocity_scaling'):
        time_parameterize(path, limits, velocity_scaling=factor)
    with pytest.raises(InvalidParameterError, match='acceleration_scaling'):
        time_parameterize(path, limits, acceleration_scaling=factor)


def test_single_point_and_duplicates(limits):
    q = np.random.default_rng(8).uniform(-1, 1, 12)
    for path in (q[None], np.stack([q, q, q])):
        traj = time_parameterize(path, limits)
        assert traj.times.tolist() == [0.0]
        np.testing.assert_array_equal(traj.positions[0], q)
        assert not traj.velocities.any() and not traj.accelerations.any()
    path = random_path(np.random.default_rng(9), 4)
    doubled = np.repeat(path, 2, axis=0)
    traj = time_parameterize(doubled, limits)
    assert traj.waypoints.shape == (4, 12)
    check_trajectory(traj, path, limits)


def test_bad_path(limits):
    with pytest.raises(InvalidProblemError, match=r'shape \(3, 5\)'):
        time_parameterize(np.zeros((3, 5)), limits)
    path = np.zeros((3, 12))
    path[1, 2] = np.nan
    with pytest.raises(InvalidProblemError, match=r'waypoints \[1\]'):
        time_parameterize(path, limits)
    with pytest.raises(InvalidParameterError, match='sample_period'):
        time_parameterize(np.ones((2, 12)), limits, sample_period=0.0)


# -- dense re-check and repair ---------------------------------------------------------
def segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Return the distance of points p (m, 2) to the segment a–b."""
    u = np.clip((p - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
    return np.linalg.norm(p - (a + u[:, None] * (b - a)), axis=1)


def corner_case():
    """Return an L-shaped path and a ball obstacle the spline of the path cuts into."""
    path = np.zeros((5, 12))
    path[:, 0] = [0.0, 0.5, 1.0, 1.0, 1.0]
    path[:, 1] = [0.0, 0.0, 0.0, 0.5, 1.0]
    limits = JointLimits(tuple(f'j{i}' for i in range(12)), np.full(12, 3.0), np.full(12, 5.0))
    # the unrepaired spline's sample farthest from the L (it rounds/overshoots the corner)
    traj = time_parameterize(path, limits, sample_period=0.002)
    xy = traj.positions[:, :2]
    dist = np.minimum(segment_distance(xy, path[0, :2], path[2, :2]),
                      segment_distance(xy, path[2, :2], path[4, :2]))
    k = int(np.argmax(dist))
    centre, radius = xy[k], 0.6 * dist[k]

    def free(q: np.ndarray) -> np.ndarray:
        return np.hypot(q[:, 0] - centre[0], q[:, 1] - centre[1]) > radius

    return path, limits, free, traj, float(dist[k])


def test_repair_pulls_the_spline_out_of_an_obstacle():
    path, limits, free, unrepaired, deviation = corner_case()
    assert deviation > 0.01
    assert not free(unrepaired.positions).all()       # the plain spline collides
    s_line = np.linspace(0, 1, 201)[:, None]
    for a, b in zip(path[:-1], path[1:]):               # the straight segments are free
        assert free(a + s_line * (b - a)).all()
    traj = time_parameterize_checked(path, limits, free, resolution=0.01, sample_period=0.002)
    assert traj.repair_rounds >= 1 and traj.added_waypoints >= 1
    assert len(traj.waypoints) == len(path) + traj.added_waypoints
    check_trajectory(traj, path, limits)
    assert free(traj.positions).all()
    # with no round allowed the same path is an error naming the rounds and the place
    with pytest.raises(TrajectoryRepairError, match=r'after 0 repair rounds.*segments \['):
        time_parameterize_checked(path, limits, free, max_rounds=0)


def test_invalid_waypoint_is_rejected():
    path, limits, free, _, _ = corner_case()
    with pytest.raises(InvalidProblemError, match=r'waypoint\(s\) \[1\]'):
        time_parameterize_checked(path, limits, lambda q: np.abs(q[:, 0] - 0.5) > 1e-3)


def test_dense_samples_respect_resolution(limits):
    path = random_path(np.random.default_rng(10), 8)
    traj = time_parameterize(path, limits)
    from hdrrt_ros.core.timing import _geometric_path
    geo = _geometric_path(traj.waypoints)
    s, q = sample_path_densely(geo.spline, geo.s, 0.01)
    assert np.abs(np.diff(q, axis=0)).max() <= 0.01
    assert np.isin(geo.s, s).all()


def test_checked_on_the_dual_arm_scene(robot, limits):
    from hdrrt_ros.robot.scene import load_assembly_task
    scene = load_assembly_task(robot=robot).scene
    rng = np.random.default_rng(11)
    # a short free path: random steps from a free configuration, kept while free
    q = np.zeros(12)
    while not scene.query(q[None]).valid[0]:
        q = rng.uniform(-1.5, 1.5, 12)
    path = [q]
    while len(path) < 4:
        candidate = path[-1] + rng.uniform(-0.2, 0.2, 12)
        segment = path[-1] + np.linspace(0, 1, 30)[:, None] * (candidate - path[-1])
        if scene.query(segment).valid.all():
            path.append(candidate)
    path = np.array(path)
    traj = time_parameterize_checked(path, limits, scene, space=robot.configuration_space())
    check_trajectory(traj, path, limits)
    assert scene.query(traj.positions).valid.all()

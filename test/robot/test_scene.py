"""Tests of the dual-arm scene provider (Eqs. 5–6 of [1]) and the assembly-task scene file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from scipy.optimize import least_squares

from hdrrt_ros.robot.scene import DualArmScene, SceneFileError, load_assembly_task, load_scene
from hdrrt_ros.core.errors import InvalidProblemError
from hdrrt_ros.core.field import PotentialField
from hdrrt_ros.core.scene import Scene

ROOT = Path(__file__).resolve().parents[2]
TASK = ROOT / 'config' / 'assembly_task.yaml'
# Arms hanging straight down, shoulder offsets outward (the mount's pan_roll = 0
# puts this at shoulder_pan = 0; the two lift angles differ because a UR5 cannot
# be mirrored, see mount_rotation).
HANGING = np.array([0.0, -2.6, 0.0, 0.0, 0.0, 0.0, 0.0, -0.55, 0.0, 0.0, 0.0, 0.0])
# The start and goal lines of the shipped task file (mutation tests edit them).
Q_START_TEXT = ('q_start: [0.149570, -1.968062, -1.602146, 0.381219, 0.926482, -1.616162,\n'
                '          -2.827108, -1.919987, -0.888106, -2.483249, 1.439739, 1.457196]')
Q_GOAL_TEXT = ('q_goal: [0.039353, -2.952664, -2.108695, 0.238682, 1.743971, -1.110427,\n'
               '         -2.392607, -2.094652, -1.590174, -3.014652, 1.229936, 0.471623]')
DEMONSTRATION = ROOT / 'bags' / 'demonstrations' / '62_23_approach'


@pytest.fixture(scope='module')
def task():
    return load_assembly_task(TASK)


@pytest.fixture(scope='module')
def scene(task):
    return task.scene


@pytest.fixture(scope='module')
def free_q(scene):
    rng = np.random.default_rng(11)
    q = rng.uniform(-np.pi, np.pi, (600, 12))
    return q[scene.query(q).valid]


def test_implements_the_scene_protocol(scene):
    assert isinstance(scene, Scene)
    assert (scene.n_joints, scene.n_arms, scene.has_arm_pair, scene.n_obstacles) == \
        (12, 2, True, 1)
    sq = scene.query(np.zeros((3, 12)))
    assert sq.valid.shape == (3,) and sq.arms.shape == (3,) and sq.clearance.shape == (3,)
    assert sq.obstacles.shape == (3, 2, 1)
    g = scene.gradient(HANGING)
    assert g.arms.shape == (12,) and g.obstacles.shape == (2, 1, 12)


def test_task_file(task, scene):
    assert task.q_start.shape == task.q_goal.shape == (12,)
    assert len(task.sha256) == 64
    assert scene.obstacle_names == ('table',)
    assert scene.held_side == {'cylindrical_box': 'left', 'soda_can': 'right'}
    can = next(h for h in scene.held_objects if h.name == 'soda_can')
    assert can.kind == 'cylinder' and np.allclose(can.size, (0.033, 0.122))
    names = {frozenset(p) for p in scene.pairs}
    for pair in (('cylindrical_box', 'soda_can'), ('soda_can', 'left_forearm'),
                 ('soda_can', 'table'), ('cylindrical_box', 'torso'),
                 ('cylindrical_box', 'left_upper_arm'), ('left_hand', 'table')):
        assert frozenset(pair) in names, pair
    assert frozenset(('soda_can', 'right_hand')) not in names      # grasped


@pytest.mark.skipif(not DEMONSTRATION.is_dir(), reason=f'{DEMONSTRATION} is missing')
def test_start_and_goal_are_the_demonstrations_rest_and_working_poses(task, scene):
    from hdrrt_ros.io.demonstrations import load_trial
    trial = load_trial(DEMONSTRATION)
    assert trial.name == '62_23_approach'
    assert np.allclose(task.q_start, trial.q[0], atol=1e-6)
    assert np.allclose(task.q_goal, trial.q[-1], atol=1e-6)
    ends = scene.query(np.stack([task.q_start, task.q_goal]))
    assert np.all(ends.valid) and np.all(ends.clearance > 0.02)     # 32 and 22 mm
    # the demonstration is cut rest to rest and at rest at both ends (7.7 % and 7.9 % of
    # its peak joint speed)
    import yaml
    from hdrrt_ros.capture.approach import edge_speed_ratios
    cut = yaml.safe_load(trial.custom['hdrrt_ros/source'])['rest_to_rest']
    assert cut['rest_at_start'] and cut['rest_at_end']
    assert max(edge_speed_ratios(trial.q, trial.times)) <= 0.1
    # the straight motion between them is in collision on about half of it: the held box and
    # the left hand through the table, the left forearm through the torso
    s = np.linspace(0.0, 1.0, 201)[:, None]
    line = scene.query(task.q_start + s * (task.q_goal - task.q_start))
    assert 0.3 < np.mean(~line.valid) < 0.7
    pairs = {p for x in (0.3, 0.5) for a, b, _ in scene.colliding_pairs(
        task.q_start + x * (task.q_goal - task.q_start)) for p in (a, b)}
    assert {'table', 'torso', 'cylindrical_box'} <= pairs


def test_query_equals_brute_force_minimum(scene):
    rng = np.random.default_rng(2)
    q = rng.uniform(-np.pi, np.pi, (60, 12))
    sq = scene.query(q)
    d = scene.pair_distances(q)
    side = {n: s for s in ('left', 'right') for n in scene.arm_bodies[s]}
    arms = [k for k, (a, b) in enumerate(scene.pairs)
            if a in side and b in side and side[a] != side[b]]
    assert np.allclose(sq.arms, np.maximum(d[:, arms].min(axis=1), 0.0), atol=1e-12)
    for s_idx, s in enumerate(('left', 'right')):
        cols = [k for k, (a, b) in enumerate(scene.pairs) if b == 'table' and side.get(a) == s]
        assert len(cols) == len(scene.arm_bodies[s])
        assert np.allclose(sq.obstacles[:, s_idx, 0], np.maximum(d[:, cols].min(axis=1), 0))
    assert np.allclose(sq.clearance, np.maximum(d.min(axis=1), 0.0), atol=1e-12)
    assert np.array_equal(sq.valid, d.min(axis=1) > 0.0)
    assert 0 < sq.valid.sum() < len(q)


def test_known_free_and_colliding_configurations(scene):
    sq = scene.query(HANGING[None])
    assert sq.valid[0] and sq.clearance[0] > 0.02
    assert scene.check_collision_free(HANGING, 'q_rest').shape == (12,)
    # the left flange moved (by IK) to the middle of the torso box
    q = _reach(scene, {'left_tool0': [0.0, 0.0, 0.3]})
    sq = scene.query(q[None])
    assert not sq.valid[0] and sq.clearance[0] == 0.0 and sq.arms[0] > 0.0
    assert ('left_hand', 'torso') in {p[:2] for p in scene.colliding_pairs(q)}
    # elbows bent backwards swing the wrists down into the table
    q = HANGING.copy()
    q[2], q[8] = -1.0, 1.0
    sq = scene.query(q[None])
    assert not sq.valid[0] and sq.obstacles[0, 1, 0] == 0.0
    with pytest.raises(InvalidProblemError, match=r'q_bad is in collision.*table'):
        scene.check_collision_free(q, 'q_bad')
    with pytest.raises(InvalidProblemError, match='q_far'):
        scene.check_collision_free(np.full(12, 7.0), 'q_far')


def test_hands_together_collide(scene):
    """Bring the right flange onto the left one by IK: the arms (and held objects) collide."""
    target = scene.robot.frame_positions(HANGING, ['left_tool0'])[0] + [0.35, -0.2, 0.35]
    q = _reach(scene, {'left_tool0': target, 'right_tool0': target})
    sq = scene.query(q[None])
    assert not sq.valid[0] and sq.arms[0] == 0.0
    hit = {frozenset(p[:2]) for p in scene.colliding_pairs(q)}
    assert frozenset(('left_hand', 'right_hand')) in hit


def _reach(scene, targets):
    """Return q near HANGING putting the given frames at the target positions (IK)."""
    frames = list(targets)
    want = np.asarray([targets[f] for f in frames], dtype=float)

    def residual(q):
        return (scene.robot.frame_positions(q, frames) - want).ravel()

    sol = least_squares(residual, HANGING + 0.3, xtol=1e-12, ftol=1e-12)
    assert np.abs(residual(sol.x)).max() < 1e-4
    return sol.x


def _numeric_gradient(scene, q, h):
    e = np.eye(12) * h
    sq = scene.query(np.vstack([q + e, q - e]))
    arms = (sq.arms[:12] - sq.arms[12:]) / (2 * h)
    obs = np.moveaxis((sq.obstacles[:12] - sq.obstacles[12:]) / (2 * h), 0, -1)
    return arms, obs


def test_gradients_match_central_differences(scene, free_q):
    """∂d/∂q = nᵀ(J_2 − J_1) against central differences, h = 1e-4 rad.

    Tolerance: the distances are piecewise smooth; we test only where the
    closest pair of each distance leads the next one by more than 2 mm, which
    no pair can close within ±h (|Δd| ≤ K h < 0.4 mm), so no switch happens.
    Within a piece the central-difference error is h² |d'''| / 6 < 1e-7 for
    curvatures of order 1/(10 cm), plus GJK noise 2·1e-9 m / 2h = 1e-5 for the
    box and cylinder pairs (tolerance 1e-9 m): 1e-4 leaves margin.
    """
    h = 1e-4
    groups = [scene._groups['arms']] + [scene._groups[f'{s}:table'] for s in ('left', 'right')]
    tested = 0
    for q in free_q[:40]:
        d = scene.pair_distances(q[None])[0]
        gaps = [np.diff(np.sort(d[g.pairs])[:2])[0] for g in groups]
        if min(gaps) < 2e-3:
            continue
        g = scene.gradient(q)
        arms, obs = _numeric_gradient(scene, q, h)
        assert np.abs(g.arms - arms).max() < 1e-4
        assert np.abs(g.obstacles - obs).max() < 1e-4
        tested += 1
        if tested == 12:
            break
    assert tested >= 8


def test_field_gradient_on_the_robot(scene, free_q):
    """∇V of Eqs. (2)–(6) with this scene against central differences of V."""
    rng = np.random.default_rng(4)
    demo = HANGING + np.linspace(0, 1, 20)[:, None] * rng.normal(0, 0.3, 12)
    field = PotentialField([demo], HANGING + 0.5, scene)
    for q in free_q[:3]:
        e = np.eye(12) * 1e-4
        v = field.value(np.vstack([q + e, q - e]))
        numeric = (v[:12] - v[12:]) / 2e-4
        assert np.allclose(field.gradient(q), numeric, atol=2e-5)


def test_displacement_bound_holds_on_random_motions(scene, free_q):
    """‖Δp‖ ≤ K_p ‖Δq‖ for points of every shape, |Δd| ≤ K ‖Δq‖ for every pair."""
    rng = np.random.default_rng(8)
    robot = scene.robot
    gm = scene.geometry_model
    data = robot.create_data()
    moving = [o for o in gm.geometryObjects if o.parentJoint != 0]
    worst_point, worst_pair = 0.0, 0.0
    for q in rng.uniform(-np.pi, np.pi, (40, 12)):
        dq = rng.normal(size=12)
        dq *= rng.uniform(1e-3, 0.2) / np.linalg.norm(dq)
        # points on each shape: its swept-sphere segment ends and random surface offsets
        pts = []
        for obj in moving:
            a, b, r = scene._shapes[obj.name].segment()
            u = rng.normal(size=(4, 3))
            u = r * u / np.linalg.norm(u, axis=1, keepdims=True) if np.isfinite(r) else 0 * u
            base = np.vstack([a, b, a + u[:2], b + u[2:]])
            pts.append((obj, base))
        moved = []
        for qq in (q, q + dq):
            pin.forwardKinematics(robot.model, data, robot.to_pinocchio(qq))
            moved.append(np.vstack([[_world(data, obj, scene, x) for x in base]
                                    for obj, base in pts]))
        step = np.linalg.norm(moved[1] - moved[0], axis=1).max() / np.linalg.norm(dq)
        worst_point = max(worst_point, step)
        # clearances as the certification uses them: distances clamped at contact (in deep
        # penetration coal's EPA may even return -DBL_MAX, e.g. for cylinder vs box)
        d0, d1 = np.maximum(scene.pair_distances(np.vstack([q, q + dq])), 0.0)
        worst_pair = max(worst_pair, np.abs(d1 - d0).max() / np.linalg.norm(dq))
    assert worst_point <= scene.point_displacement_bound
    assert worst_pair <= scene.displacement_bound
    assert scene.point_displacement_bound <= scene.displacement_bound
    # the bound should not be absurdly loose either (within a factor 4 of what is seen)
    assert scene.point_displacement_bound < 4 * worst_point


def _world(data, obj, scene, x):
    spec = scene._shapes[obj.name]
    return data.oMi[obj.parentJoint].act(obj.placement.act(
        pin.SE3(spec.placement).inverse().act(x)))


def test_query_rejects_bad_input(scene):
    with pytest.raises(InvalidProblemError, match=r'expected \(m, 12\)'):
        scene.query(np.zeros((2, 6)))
    q = np.zeros((3, 12))
    q[1, 4] = np.nan
    with pytest.raises(InvalidProblemError, match=r'rows \[1\]'):
        scene.query(q)


# -- scene file errors ---------------------------------------------------------------
def _scene_file(tmp_path, old, new):
    text = TASK.read_text()
    assert old in text, old
    path = tmp_path / 'scene.yaml'
    path.write_text(text.replace(old, new))
    return path


@pytest.mark.parametrize('old, new, match', [
    ('shape: box, size: [0.80, 1.40, 0.04]', 'shape: cone, size: [0.80, 1.40, 0.04]',
     r"obstacles\[0\]\.shape: expected one of"),
    ('size: [0.80, 1.40, 0.04]', 'size: [0.80, 1.40]',
     r'obstacles\[0\]\.size: expected a list of 3'),
    ('attached_to: left_tool0', 'attached_to: left_knee', r'held_objects\[0\]\.attached_to'),
    ('shape: cylinder, radius: 0.05,', 'shape: cylinder, radius: 0.0,',
     r'held_objects\[0\]\.radius: expected a positive'),
    ('length: 0.12, xyz', 'lenght: 0.12, xyz',
     r"held_objects\[0\]: unknown key\(s\) \['lenght'\]"),
    ('format_version: 1', 'format_version: 2', 'format_version: expected 1'),
    (Q_START_TEXT, 'q_start: [0, 0, 0]', r'q_start.*shape \(3,\)'),
    (Q_START_TEXT, 'q_start: [0, -2.6, -1, 0, 0, 0, 0, -0.55, 1, 0, 0, 0]',
     r'q_start: q_start is in collision'),
    (Q_GOAL_TEXT, 'q_goal: [0, -2.6, 0, 0, 0, 0, 0, -0.55, 0, 0, 0, 9]',
     r'q_goal.*limit'),
    ('xyz: [0.70, 0.0, -0.12]', 'xyz: [0.0, 0.0, 0.3]',
     r"obstacle 'table' intersects the robot's 'torso'"),
    ('name: table', 'name: torso', "shape name 'torso' is used twice"),
    ('start_goal_source:', 'extra: 1\nstart_goal_source:', r"unknown key\(s\) \['extra'\]"),
])
def test_scene_file_errors_name_file_and_field(tmp_path, old, new, match):
    path = _scene_file(tmp_path, old, new)
    with pytest.raises(SceneFileError, match=match) as info:
        load_assembly_task(path)
    assert str(path) in str(info.value)


def test_scene_file_start_goal_and_other_shapes(tmp_path, scene):
    hanging = ', '.join(str(v) for v in HANGING)
    path = _scene_file(tmp_path, Q_START_TEXT, f'q_start: [{hanging}]')
    text = path.read_text().replace(
        'obstacles:\n',
        'obstacles:\n'
        '  - {name: floor, shape: halfspace, normal: [0, 0, 1], offset: -0.9}\n'
        '  - {name: lamp, shape: sphere, radius: 0.05, xyz: [0.4, 0.0, 0.9]}\n'
        '  - {name: rail, shape: capsule, radius: 0.02, a: [0.5, -0.5, 0.6], '
        'b: [0.5, 0.5, 0.6]}\n')
    path.write_text(text)
    task = load_assembly_task(path, robot=scene.robot)
    assert np.allclose(task.q_start, HANGING)
    assert task.scene.n_obstacles == 4
    sq = task.scene.query(HANGING[None])
    assert sq.obstacles.shape == (1, 2, 4) and sq.valid[0]
    # the floor plane 0.9 m below the waist: the hanging hands are above it
    assert 0.0 < sq.obstacles[0, 0, 1] < 0.6
    assert isinstance(load_scene(path, scene.robot)[0], DualArmScene)


def test_motion_bounds_hold_per_group_and_are_tighter(scene):
    """|d_g(q + sΔq) − d_g(q)| ≤ s L_g(Δq) for every group, and L_g ≤ K ‖Δq‖."""
    rng = np.random.default_rng(21)
    q = rng.uniform(-np.pi, np.pi, (30, 12))
    dq = rng.normal(size=(30, 12))
    dq *= rng.uniform(1e-3, 0.3, (30, 1)) / np.linalg.norm(dq, axis=1, keepdims=True)
    bounds = scene.motion_bounds(dq)
    assert bounds.shape == (30, len(scene.group_names)) and np.all(bounds >= 0.0)
    norm = np.linalg.norm(dq, axis=1)
    assert np.all(bounds <= scene.displacement_bound * norm[:, None] + 1e-12)
    assert np.median(bounds.max(axis=1) / (scene.displacement_bound * norm)) < 0.8
    s = np.linspace(0.0, 1.0, 6)[1:]
    d0 = np.maximum(scene.group_distances(q), 0.0)
    for k in s:
        dk = np.maximum(scene.group_distances(q + k * dq), 0.0)
        assert np.all(np.abs(dk - d0) <= k * bounds + 1e-9)
    # a motion of the right arm only cannot move the left arm's obstacle distances
    right = np.zeros((1, 12))
    right[0, 6:] = 0.1
    b = scene.motion_bounds(right)[0]
    names = scene.group_names
    assert b[names.index('left:table')] == 0.0 and b[names.index('right:table')] > 0.0


def test_certified_motions_are_free_when_checked_densely(task):
    """Certification with the per-group bounds stays sound (dense re-check at δ/100)."""
    from hdrrt_ros.core.cost import MotionCost

    scene = task.scene
    cs = scene.robot.configuration_space()
    field = PotentialField([np.vstack([task.q_start, task.q_goal])], task.q_goal, scene)
    cost = MotionCost(field, cs, resolution=0.1)
    assert cost._motion_bounds is not None
    rng = np.random.default_rng(5)
    a = task.q_start + rng.normal(0.0, 0.3, (40, 12))
    b = a + rng.normal(0.0, 0.15, (40, 12))
    valid = cost.motions(a, b).valid
    lazy = cost.motions(a, b, certify=False)
    assert np.array_equal(cost.certify(lazy, np.arange(40)), valid)
    assert 3 <= valid.sum() < 40
    s = np.linspace(0.0, 1.0, 101)
    for i in np.flatnonzero(valid):
        assert scene.query(a[i] + s[:, None] * (b[i] - a[i])).valid.all()


def test_self_subgroups_bound_only_the_joints_between_their_bodies(scene):
    """The shoulder sub-group moves with the shoulder joints only; wrist pairs with wrists."""
    names = scene.group_names
    assert {'self:left:shoulder', 'self:right:wrist', 'arms', 'left:table'} <= set(names)
    dq = np.zeros((1, 12))
    dq[0, 9:12] = 0.2                                  # right wrist joints only
    b = dict(zip(names, scene.motion_bounds(dq)[0]))
    assert b['self:right:shoulder'] == 0.0 and b['self:left:wrist'] == 0.0
    assert 0.0 < b['self:right:wrist'] <= b['self:right:torso'] <= b['arms']
    dq[:] = 0.0
    dq[0, 7] = 0.2                                     # right shoulder lift only
    b = dict(zip(names, scene.motion_bounds(dq)[0]))
    assert b['self:right:wrist'] == 0.0 < b['self:right:shoulder'] < b['self:right:torso']

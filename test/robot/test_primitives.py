"""Tests of the primitive scene backend against the exact pinocchio + coal scene."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from hdrrt_ros.core.cost import MotionCost
from hdrrt_ros.core.errors import InvalidProblemError
from hdrrt_ros.core.field import PotentialField
from hdrrt_ros.core.scene import Scene
from hdrrt_ros.robot import primitives
from hdrrt_ros.robot.primitives import PrimitiveScene, primitive_model
from hdrrt_ros.robot.scene import load_assembly_task
from hdrrt_ros.tools.primitives_gen import default_output, main as primitives_gen_main
from hdrrt_ros.tools.primitives_gen import render, same_model

ROOT = Path(__file__).resolve().parents[2]
TASK = ROOT / 'config' / 'assembly_task.yaml'
#: coal's GJK tolerance in DualArmScene [m]: the exact distances' own error.
EXACT_TOLERANCE = 1e-9
#: Gradient norm [m/rad] below which gradient errors count absolutely: a group whose
#: distance hardly changes with q (bodies moved by the same joints only).
GRADIENT_FLOOR = 1e-3


@pytest.fixture(scope='module')
def task():
    return load_assembly_task(TASK)


@pytest.fixture(scope='module')
def prim(task):
    return PrimitiveScene(task.scene)


@pytest.fixture(scope='module')
def free_q(task):
    """1000 configurations free in the exact scene."""
    q = _samples(task, 3600, 13)
    q = q[task.scene.query(q).valid]
    assert len(q) >= 1000
    return q[:1000]


def _relative(a, b):
    """Return ‖a − b‖ / max(‖b‖, GRADIENT_FLOOR) over the last axis."""
    return np.linalg.norm(a - b, axis=-1) / np.maximum(np.linalg.norm(b, axis=-1),
                                                       GRADIENT_FLOOR)


def _samples(task, n, seed):
    """Draw configurations around the start→goal segment (half free) and in the ±π box."""
    rng = np.random.default_rng(seed)
    near = task.q_start + rng.uniform(0, 1, (n // 2, 1)) * (task.q_goal - task.q_start) \
        + rng.normal(0.0, 0.5, (n // 2, 12))
    return np.vstack([near, rng.uniform(-np.pi, np.pi, (n - n // 2, 12))])


def test_kernel_is_built():
    # make build compiles hdrrt_ros/robot/_primitives.c (setup.py ext_modules)
    assert primitives.kernel_available()


def test_implements_the_scene_protocol(prim, task):
    assert isinstance(prim, Scene)
    assert prim.group_names == task.scene.group_names
    assert len(prim.model.pairs) == len(task.scene.pairs)


def test_lower_bounds_and_estimates_against_the_exact_scene(prim, task):
    # the full 1e5-configuration check is hdrrt_scene_bench's
    q = _samples(task, 3000, 7)
    exact = task.scene.group_distances(q)
    est, low = prim.group_bounds(q)
    free = exact > 0.0
    assert 0.2 < free.all(axis=1).mean() < 0.8
    assert (low[free] <= exact[free] + EXACT_TOLERANCE).all()
    assert (low[~free] == 0.0).all() and (est[~free] == 0.0).all()
    assert np.abs(est - exact)[free].max() < 1e-6
    assert (low <= est).all()
    assert np.abs(low - exact)[free].max() < 1e-6


def test_query_agrees_with_the_exact_scene(prim, task):
    q = _samples(task, 1000, 8)
    a, b = task.scene.query(q), prim.query(q)
    assert (a.valid == b.valid).all()
    np.testing.assert_allclose(b.arms, a.arms, atol=1e-6)
    np.testing.assert_allclose(b.obstacles, a.obstacles, atol=1e-6)
    assert (b.group_clearance <= a.group_clearance + EXACT_TOLERANCE).all()
    assert (b.clearance <= a.clearance + EXACT_TOLERANCE).all()
    np.testing.assert_allclose(b.clearance, b.group_clearance.min(axis=1))
    one = prim.query(q[3])
    assert one.valid.shape == (1,) and one.obstacles.shape == (1, 2, 1)


def test_batches_equal_one_configuration_at_a_time(prim, task):
    # blocks of four configurations (vectors; AVX2 or portable) compute the numbers of
    # one configuration at a time, to the bit
    from hdrrt_ros.robot import _primitives
    q = _samples(task, 1003, 12)
    _, qk = prim._kernel_input(q)
    ng = prim.model.n_groups

    def run(rows):
        m = len(rows)
        out = (np.empty((m, ng)), np.empty((m, ng)), np.empty(m), np.empty(m, dtype=bool))
        _primitives.distances(prim._mi, prim._md, prim._table, rows, *out)
        return out

    one = [np.concatenate(x) for x in zip(*(run(qk[i:i + 1]) for i in range(len(qk))))]
    simd = _primitives.use_simd(True)
    assert simd == (_primitives.SIMD != 'none')
    try:
        for flag in (True, False):
            _primitives.use_simd(flag)
            for a, b in zip(run(qk), one):
                assert a.tobytes() == b.tobytes()
    finally:
        _primitives.use_simd(True)


def test_undecided_configurations_go_to_the_exact_scene(prim, task, monkeypatch):
    q = _samples(task, 40, 9)
    expected = task.scene.query(q)
    kernel = prim._kernel

    def unsure_kernel(x):
        # a lower bound that says contact where the estimate says free
        x, est, low, low_min, valid, _ = kernel(x)
        rows = np.flatnonzero(valid)[:3]
        low[rows] = 0.0
        low_min[rows] = 0.0
        valid[rows] = False
        return x, est, low, low_min, valid, rows.size

    monkeypatch.setattr(prim, '_kernel', unsure_kernel)
    before = prim.fallbacks
    got = prim.query(q)
    assert prim.fallbacks == before + 3
    assert (got.valid == expected.valid).all()
    rows = np.flatnonzero(expected.valid)[:3]
    np.testing.assert_allclose(got.group_clearance[rows], expected.group_clearance[rows],
                               atol=1e-12)


def test_certified_motions_are_free_in_the_exact_scene(prim, task):
    rng = np.random.default_rng(10)
    pf_exact = PotentialField([], task.q_goal, task.scene)
    pf_prim = PotentialField([], task.q_goal, prim)
    space = task.scene.robot.configuration_space()
    q_a = _samples(task, 60, 11)
    q_a = q_a[task.scene.query(q_a).valid][:20]
    u = rng.normal(size=q_a.shape)
    q_b = np.clip(q_a + 0.6 * u / np.linalg.norm(u, axis=1, keepdims=True),
                  space.lower, space.upper)
    exact = MotionCost(pf_exact, space).motions(q_a, q_b)
    fast = MotionCost(pf_prim, space).motions(q_a, q_b)
    assert (exact.valid == fast.valid).all() and fast.valid.any() and not fast.valid.all()
    np.testing.assert_allclose(fast.cost, exact.cost, rtol=1e-6)
    for a, b in zip(q_a[fast.valid], q_b[fast.valid]):
        pts = a + np.linspace(0.0, 1.0, 121)[:, None] * (b - a)
        assert task.scene.query(pts).valid.all()


def test_group_gradients_are_the_derivatives_of_the_estimates(prim, free_q):
    # central differences of the kernel's own estimates, where the minimising pair of
    # the group is the same at q ± h e_k for every k
    q, h = free_q, 1e-6
    m, n = q.shape
    gg = prim.group_gradients(q)
    ng = gg.distance.shape[1]
    np.testing.assert_array_equal(gg.distance, prim.group_bounds(q)[0])
    eye = h * np.eye(n)
    plus = prim.group_gradients((q[:, None] + eye).reshape(-1, n))
    minus = prim.group_gradients((q[:, None] - eye).reshape(-1, n))
    fd = (plus.distance - minus.distance).reshape(m, n, ng).transpose(0, 2, 1) / (2 * h)
    same = ((plus.pair.reshape(m, n, ng) == gg.pair[:, None])
            & (minus.pair.reshape(m, n, ng) == gg.pair[:, None])).all(axis=1)
    # free: every group resolved, by closed-form witness points (0) or GJK's (1)
    assert np.isin(gg.status, (0, 1)).all() and gg.n_unresolved == 0
    closed = (gg.status == 0) & same
    assert closed.mean() > 0.7
    assert _relative(gg.gradient, fd)[closed].max() < 1e-5
    # GJK's estimates carry its 1e-7 m tolerance: differences at a larger step
    h = 1e-3
    gjk = np.flatnonzero(((gg.status == 1) & same).any(axis=1))[:100]
    assert gjk.size == 100
    eye = h * np.eye(n)
    qg = q[gjk]
    plus = prim.group_bounds((qg[:, None] + eye).reshape(-1, n))[0]
    minus = prim.group_bounds((qg[:, None] - eye).reshape(-1, n))[0]
    fd = (plus - minus).reshape(len(gjk), n, ng).transpose(0, 2, 1) / (2 * h)
    sel = (gg.status[gjk] == 1) & same[gjk]
    assert np.median(_relative(gg.gradient[gjk], fd)[sel]) < 1e-3


def test_group_gradients_agree_with_the_exact_scene(prim, task, free_q):
    gg = prim.group_gradients(free_q)
    coal = np.array([task.scene.group_gradients(x) for x in free_q])
    err = _relative(gg.gradient, coal)
    assert (gg.status == 1).sum() > 500            # GJK witness points are exercised
    assert np.median(err, axis=0).max() < 1e-4
    assert err.max() < 2e-3                        # coal's own witness points: GJK to 1e-9 m


def test_field_gradient_agrees_with_the_exact_backend(prim, task, free_q):
    before = prim.gradient_fallbacks
    fields = [PotentialField([], task.q_goal, scene) for scene in (task.scene, prim)]
    exact, fast = (np.array([f.gradient(x) for x in free_q]) for f in fields)
    err = _relative(fast, exact)
    assert np.median(err) < 1e-5 and err.max() < 1e-3
    assert prim.gradient_fallbacks == before       # no configuration went to coal


def test_gradients_of_a_batch_and_in_contact(prim, task):
    q = _samples(task, 60, 14)
    batch = prim.gradients(q)
    assert batch.arms.shape == (60, 12) and batch.obstacles.shape == (60, 2, 1, 12)
    for i in range(len(q)):
        one = prim.gradient(q[i])
        np.testing.assert_array_equal(one.arms, batch.arms[i])
        np.testing.assert_array_equal(one.obstacles, batch.obstacles[i])
    gg = prim.group_gradients(q)
    contact = gg.distance == 0.0
    assert contact.any()
    assert (gg.status[contact] == 2).all() and (gg.gradient[contact] == 0.0).all()
    # the field takes d = 0 there, so ∇V agrees with the exact backend's
    fields = [PotentialField([], task.q_goal, scene) for scene in (task.scene, prim)]
    rows = np.flatnonzero(contact.any(axis=1))
    exact, fast = (np.array([f.gradient(q[i]) for i in rows]) for f in fields)
    assert _relative(fast, exact).max() < 1e-3
    only = np.zeros(len(prim.group_names), dtype=bool)
    only[0] = True
    part = prim.group_gradients(q, only)
    np.testing.assert_array_equal(part.gradient[:, 0], gg.gradient[:, 0])
    assert np.isnan(part.distance[:, 1:]).all() and (part.status[:, 1:] == 4).all()


class _OneAtATime:
    """The Scene protocol of a scene without its optional batched ``gradients``."""

    def __init__(self, scene):
        self._scene = scene
        self.n_joints, self.n_arms = scene.n_joints, scene.n_arms
        self.n_obstacles, self.has_arm_pair = scene.n_obstacles, scene.has_arm_pair
        self.displacement_bound = scene.displacement_bound
        self.queries = self.gradient_calls = 0

    def query(self, q):
        self.queries += 1
        return self._scene.query(q)

    def gradient(self, q):
        self.gradient_calls += 1
        return self._scene.gradient(q)


def _demonstrations(task):
    """Two demonstrations near the start→goal segment (a field with every term)."""
    line = np.linspace(task.q_start, task.q_goal, 20)
    return [line + 0.2 * np.sin(np.linspace(0, np.pi, 20))[:, None], line]


def test_batched_field_gradients_equal_one_at_a_time(prim, task, free_q, monkeypatch):
    """∇V(Q): one scene query and one batched kernel call for the whole batch.

    Against ∇V one configuration at a time and against a field whose scene
    has no batched ``gradients`` (asked once per configuration): ≤ 1e-12.
    """
    q = free_q[:300]
    demos = _demonstrations(task)
    field = PotentialField(demos, task.q_goal, prim)
    calls = {'query': 0, 'gradients': 0}
    for name in calls:
        fn = getattr(prim, name)

        def counted(x, fn=fn, name=name):
            calls[name] += 1
            return fn(x)
        monkeypatch.setattr(prim, name, counted)
    grads = field.gradients(q)
    assert calls == {'query': 1, 'gradients': 1}
    monkeypatch.undo()
    one = np.array([field.gradient(x) for x in q])
    assert _relative(grads, one).max() <= 1e-12
    view = _OneAtATime(prim)
    looped = PotentialField(demos, task.q_goal, view).gradients(q)
    assert view.queries == 1 and view.gradient_calls == len(q)
    assert _relative(looped, one).max() <= 1e-12
    assert np.abs(one).max() > 0.0
    evaluation, with_v = field.evaluate_with_gradients(q)
    np.testing.assert_array_equal(with_v, grads)
    np.testing.assert_allclose(evaluation.value, np.array([field.value(x) for x in q]),
                               rtol=1e-12, atol=0)


def test_motion_costs_agree_with_the_exact_backend(prim, task):
    """The cost of Eq. (1) of 1000 random motions of 1 rad from both backends' distances.

    Each backend has its own field and ω_Γ (as a planner builds them); over the
    motions valid in both: relative difference ≤ 1 % (median) and ≤ 5 % (max).
    """
    rng = np.random.default_rng(21)
    space = task.scene.robot.configuration_space()
    n = 1000
    q_a = np.clip(task.q_start + rng.uniform(0, 1, (n, 1)) * (task.q_goal - task.q_start)
                  + rng.normal(0.0, 0.3, (n, 12)), space.lower, space.upper)
    u = rng.normal(size=(n, 12))
    q_b = np.clip(q_a + u / np.linalg.norm(u, axis=1, keepdims=True), space.lower, space.upper)
    demos = _demonstrations(task)
    costs = [MotionCost.with_straight_motion_weights(
        PotentialField(demos, task.q_goal, scene), space, task.q_start, task.q_goal,
        resolution=0.1) for scene in (task.scene, prim)]
    exact, fast = (c.motions(q_a, q_b) for c in costs)
    np.testing.assert_array_equal(fast.valid, exact.valid)
    both = exact.valid
    assert 200 < both.sum() < n
    rel = np.abs(fast.cost - exact.cost)[both] / exact.cost[both]
    assert np.median(rel) <= 0.01 and rel.max() <= 0.05


def test_unresolved_gradients_go_to_the_exact_scene(prim, task, free_q, monkeypatch):
    q = free_q[:10]
    kernel = prim.group_gradients
    col = prim.group_names.index('arms')

    def unresolved(x, groups=None):
        # the kernel leaves the arms group of two configurations unresolved
        gg = kernel(x, groups)
        gg.status[[2, 5], col] = 3
        gg.gradient[[2, 5], col] = 0.0
        return gg._replace(n_unresolved=2)

    monkeypatch.setattr(prim, 'group_gradients', unresolved)
    before = prim.gradient_fallbacks
    got = prim.gradients(q)
    assert prim.gradient_fallbacks == before + 2
    for i in (2, 5):
        # coal's GJK results depend on its previous queries by ~1e-5: not bit for bit
        exact = task.scene.gradient(q[i])
        assert np.abs(got.arms[i]).max() > 0.0
        np.testing.assert_allclose(got.arms[i], exact.arms, atol=1e-4)
        np.testing.assert_allclose(got.obstacles[i], exact.obstacles, atol=1e-4)


def test_bad_input_is_refused(prim):
    with pytest.raises(InvalidProblemError, match=r'shape \(2, 5\); expected \(m, 12\)'):
        prim.query(np.zeros((2, 5)))
    q = np.zeros((3, 12))
    q[2, 4] = np.nan
    with pytest.raises(InvalidProblemError, match=r'non-finite q in rows \[2\]'):
        prim.query(q)
    with pytest.raises(InvalidProblemError, match=r'non-finite q in rows \[2\]'):
        prim.gradients(q)
    with pytest.raises(InvalidProblemError, match=r'shape \(2, 5\); expected \(m, 12\)'):
        prim.group_gradients(np.zeros((2, 5)))
    with pytest.raises(InvalidProblemError, match=r'groups has shape \(3,\)'):
        prim.group_gradients(np.zeros(12), np.ones(3, dtype=bool))


def test_kernel_refuses_a_pair_table_of_another_model(prim, task):
    # the table is made once per scene; distances checks it fits the model it is given
    kernel = primitives._primitives
    q = _samples(task, 4, 12)
    ng = prim.model.n_groups
    out = (np.empty((4, ng)), np.empty((4, ng)), np.empty(4), np.empty(4, dtype=bool))
    assert kernel.distances(prim._mi, prim._md, prim._table, q, *out) >= 0
    with pytest.raises(ValueError, match='not the pair_table of this model'):
        kernel.distances(prim._mi, prim._md, prim._table[:-4], q, *out)
    bad = bytearray(prim._table)
    bad[:4] = (10 ** 6).to_bytes(4, 'little')      # the first pair's body offset
    with pytest.raises(ValueError, match='not the pair_table of this model'):
        kernel.distances(prim._mi, prim._md, bytes(bad), q, *out)


def test_model_follows_the_scene(task):
    model = primitive_model(task.scene)
    assert model.body_kinds.count('cylinder') == 2       # the held box and can
    assert {g for _, _, g in model.pairs} == set(task.scene.group_names)
    nj, nb, n_pairs, ng, nq = model.mi[:5]
    assert (nj, nq, ng, n_pairs) == (12, 12, len(task.scene.group_names), len(model.pairs))


def test_generated_model_file_is_current():
    # regenerate with: python -m hdrrt_ros.tools.primitives_gen
    path = default_output()
    assert path == ROOT / 'config' / 'robot' / 'assembly_task_primitives.yaml'
    committed = yaml.safe_load(path.read_text(encoding='utf-8'))
    fresh = yaml.safe_load(render(TASK))
    committed.pop('sha256')
    fresh.pop('sha256')
    assert same_model(committed, fresh)
    assert primitives_gen_main(['--check', '-o', str(path)]) == 0


def test_generated_model_file_goes_stale_with_the_scene(tmp_path):
    scene = tmp_path / 'task.yaml'
    scene.write_text(TASK.read_text().replace('radius: 0.033', 'radius: 0.034'))
    out = tmp_path / 'model.yaml'
    assert primitives_gen_main(['--scene', str(TASK), '-o', str(out)]) == 0
    assert primitives_gen_main(['--check', '--scene', str(TASK), '-o', str(out)]) == 0
    assert primitives_gen_main(['--check', '--scene', str(scene), '-o', str(out)]) == 1


def test_other_obstacle_shapes(tmp_path, task):
    # a floor half-space, a sphere and a capsule besides the table
    text = TASK.read_text().replace(
        'obstacles:\n',
        'obstacles:\n'
        '  - {name: floor, shape: halfspace, normal: [0, 0.3, 1], offset: -0.75}\n'
        '  - {name: lamp, shape: sphere, radius: 0.05, xyz: [0.4, 0.0, 0.6]}\n'
        '  - {name: rail, shape: capsule, radius: 0.02, a: [0.5, -0.5, 0.7], '
        'b: [0.5, 0.5, 0.7]}\n')
    path = tmp_path / 'scene.yaml'
    path.write_text(text)
    other = load_assembly_task(path, robot=task.scene.robot)
    prim = PrimitiveScene(other.scene)
    assert prim.model.body_kinds.count('halfspace') == 1
    q = _samples(other, 2000, 12)
    exact = other.scene.group_distances(q)
    est, low = prim.group_bounds(q)
    free = exact > 0.0
    assert free.all(axis=1).any() and not free.all()
    assert (low[free] <= exact[free] + EXACT_TOLERANCE).all()
    assert np.abs(est - exact)[free].max() < 1e-6
    assert (prim.query(q).valid == other.scene.query(q).valid).all()
    # gradients: the half-space, sphere and capsule obstacles' witness points
    q = q[other.scene.query(q).valid][:300]
    gg = prim.group_gradients(q)
    assert np.isin(gg.status, (0, 1)).all()
    coal = np.array([other.scene.group_gradients(x) for x in q])
    assert _relative(gg.gradient, coal).max() < 2e-3

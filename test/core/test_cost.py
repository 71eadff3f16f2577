"""Motion cost of Eq. (1) of [1]: numerical integration, weights and laws."""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.core.cost import CostWeights, MotionCost
from hdrrt_ros.core.errors import InvalidParameterError
from hdrrt_ros.core.field import PotentialField
from hdrrt_ros.robot.planar import PlanarArmScene
from hdrrt_ros.core.space import ConfigurationSpace


@pytest.fixture()
def open_cost():
    """Build a field with no obstacles: V = V_goal + V_paths only."""
    scene = PlanarArmScene([1.0, 0.8], [])
    cs = ConfigurationSpace([-np.pi] * 2, [np.pi] * 2)
    field = PotentialField([np.array([[-2.0, 0.0], [2.0, 0.0]])], np.array([2.0, 0.0]), scene)
    return MotionCost(field, cs, resolution=0.01), field


def test_straight_motion_weights_normalise_each_component(conceptual):
    cost = conceptual.cost()
    batch = cost.motions(conceptual.q_start[None], conceptual.q_goal[None])
    np.testing.assert_allclose(batch.components[0] * cost.weights.as_array(), 1.0)
    assert batch.cost[0] == pytest.approx(3.0)
    assert not batch.valid[0]            # the straight motion collides


def test_components_against_closed_forms(open_cost):
    cost, field = open_cost
    a, b = np.array([-1.0, 0.0]), np.array([1.0, 0.0])
    comp = cost.motions(a[None], b[None]).components[0]
    assert comp[0] == pytest.approx(2.0)
    # along the demonstration V = V_goal, monotone decreasing toward the goal
    s = np.linspace(0, 1, 20001)
    v = field.value(a + s[:, None] * (b - a))
    assert comp[1] == pytest.approx(np.trapezoid(v, dx=2.0 / 20000), rel=1e-5)
    assert comp[2] == pytest.approx(abs(v[-1] - v[0]), rel=1e-9)


def test_symmetry_additivity_and_identity(open_cost, rng):
    cost, _ = open_cost
    for _ in range(10):
        a, b = rng.uniform(-2, 2, (2, 2))
        fwd = cost.motions(a[None], b[None]).components[0]
        back = cost.motions(b[None], a[None]).components[0]
        np.testing.assert_allclose(fwd, back, rtol=1e-9, atol=1e-12)
        mid = 0.5 * (a + b)
        split = cost.motions(np.stack([a, mid]), np.stack([mid, b])).components.sum(axis=0)
        np.testing.assert_allclose(split[0], fwd[0], rtol=1e-12)
        np.testing.assert_allclose(split[1], fwd[1], rtol=1e-3)
        assert split[2] >= fwd[2] - 1e-3 * max(fwd[2], 1e-9)   # total variation
    assert cost.motions(a[None], a[None]).cost[0] == pytest.approx(0.0)


def test_batch_equals_single_motions(conceptual, rng):
    cost = conceptual.cost()
    a = rng.uniform(-3, 3, (7, 2))
    b = a + rng.normal(size=(7, 2)) * 0.3
    batch = cost.motions(a, b)
    for i in range(7):
        one = cost.motions(a[i:i + 1], b[i:i + 1])
        np.testing.assert_allclose(batch.components[i], one.components[0], rtol=1e-12)
        assert batch.valid[i] == one.valid[0]


def test_path_cost_and_lower_bound(conceptual, rng):
    cost = conceptual.cost()
    path = np.array([conceptual.q_start, [-1.0, 2.2], [1.0, 2.2], conceptual.q_goal])
    pc = cost.path(path)
    assert pc.length == pytest.approx(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
    assert pc.cost >= cost.lower_bound(conceptual.q_start, conceptual.q_goal)
    assert pc.unit_cost == pytest.approx(pc.cost / pc.length)


def test_invalid_resolution():
    with pytest.raises(InvalidParameterError, match='resolution'):
        MotionCost(None, None, resolution=0.0)
    assert CostWeights(1, 2, 3).as_array().tolist() == [1, 2, 3]


def test_certified_motions_are_sound_and_tight(conceptual, rng):
    """Certified valid ⇒ free at every point; free with margin ⇒ certified."""
    cost = conceptual.cost()
    plain = MotionCost(cost.field, conceptual.configuration_space, resolution=0.05,
                       certify=False)
    a = rng.uniform(-3, 3, (1500, 2))
    b = np.clip(a + rng.normal(size=(1500, 2)) * 0.3, -3.14, 3.14)
    cert = cost.motions(a, b).valid
    s = np.linspace(0, 1, 1000)
    dense, margin = [], []
    for qa, qb in zip(a, b):
        sq = conceptual.scene.query(qa + s[:, None] * (qb - qa))
        dense.append(bool(sq.valid.all()))
        margin.append(float(sq.clearance.min()))
    dense, margin = np.array(dense), np.array(margin)
    assert not np.any(cert & ~dense)
    # tight: anything with a clearance margin above K·δ/64 (the finest piece) passes
    assert np.all(cert[dense & (margin > cost._bound * cost.resolution / 64)])
    # the plain discrete check skips thin C-obstacle corners that the dense one finds
    assert np.sum(plain.motions(a, b).valid & ~dense) >= np.sum(cert & ~dense)


def test_motion_lower_bound_is_admissible(conceptual, rng):
    """ω_P‖Δq‖ + ω_D|V_b − V_a| ≤ c(q_a, q_b) (the bound HD-RRT* ranks neighbours by)."""
    cost = conceptual.cost()
    a = rng.uniform(-3, 3, (200, 2))
    b = a + rng.normal(size=(200, 2)) * rng.uniform(0.01, 2.0, (200, 1))
    batch = cost.motions(a, b, certify=False)
    ends = batch.end_values
    np.testing.assert_allclose(ends, cost.field.value(np.vstack([a, b])).reshape(2, -1).T)
    lb = cost.motion_lower_bound(np.linalg.norm(b - a, axis=1), ends[:, 0], ends[:, 1])
    assert np.all(lb <= batch.cost + 1e-12)
    assert np.median(lb / batch.cost) > 0.3          # and not trivially loose


def test_known_motion_ends_are_not_queried_again(rng):
    """Evaluations handed in for the ends give the costs and validity of evaluating them.

    On the dual-arm scene (certified with per-group clearances): one known
    start per motion and one end shared by all, as a planner's tree nodes and
    x_new; the scene sees two configurations fewer per motion.
    """
    from hdrrt_ros.robot.scene import load_assembly_task

    task = load_assembly_task()
    cs = task.scene.robot.configuration_space()
    demo = np.linspace(task.q_start, task.q_goal, 10)
    cost = MotionCost(PotentialField([demo], task.q_goal, task.scene), cs, resolution=0.1)
    q_to = task.q_goal.copy()               # next to the table: with 0.5 rad spread some collide
    q_from = q_to + rng.normal(scale=0.5, size=(48, 12))
    start_states, ok = cost.evaluate_states(q_from)
    q_from, start_states = q_from[ok], cost.field.evaluate(q_from[ok])
    end_state, end_ok = cost.evaluate_states(q_to[None])
    assert end_ok[0] and q_from.shape[0] >= 8
    m = q_from.shape[0]
    fresh = cost.motions(q_from, q_to[None].repeat(m, axis=0))
    before = cost.scene_points
    known = cost.motions(q_from, q_to[None].repeat(m, axis=0), known_from=start_states,
                         known_to=end_state)
    np.testing.assert_allclose(known.cost, fresh.cost, rtol=1e-9)
    np.testing.assert_array_equal(known.valid, fresh.valid)
    assert not known.valid.all() and known.valid.any()     # both kinds are compared
    pieces = np.ceil(np.linalg.norm(q_to - q_from, axis=1) / 0.1)
    assert cost.scene_points - before <= (pieces - 1).sum() + 64 * pieces.sum()
    # the single-motion path and the lazy (uncertified) batch agree too
    one = cost.motions(q_from[:1], q_to[None], known_from=cost.field.evaluate(q_from[:1]),
                       known_to=end_state)
    assert one.cost[0] == pytest.approx(fresh.cost[0], rel=1e-9)
    assert one.valid[0] == fresh.valid[0]
    lazy = cost.motions(q_from, q_to[None].repeat(m, axis=0), certify=False,
                        known_from=start_states, known_to=end_state)
    np.testing.assert_array_equal(cost.certify(lazy, np.arange(m)), fresh.valid)
    # nothing valid: no V computed, validity only
    none, bad = cost.evaluate_states(np.full((1, 12), 10.0))
    assert none is None and not bad[0]

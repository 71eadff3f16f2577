"""Potential field V(q) and ∇V (Eqs. 2–6 of [1])."""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.core.errors import InvalidProblemError
from hdrrt_ros.core.field import Polylines, PotentialField, PotentialFieldParams, simplify_polyline
from hdrrt_ros.robot.planar import PlanarArmScene

from conftest import free_samples


def brute_distance(q, path):
    """Compute d(q, P) by an explicit loop over segments."""
    best = np.inf
    for a, b in zip(path[:-1], path[1:]):
        d = b - a
        t = np.clip((q - a) @ d / (d @ d), 0, 1)
        best = min(best, np.linalg.norm(q - a - t * d))
    return best


def central_gradient(f, q, h=1e-6):
    return np.array([(f(q + h * e) - f(q - h * e)) / (2 * h) for e in np.eye(q.size)])


def test_gradient_matches_central_differences(conceptual, rng):
    field = conceptual.field()
    for q in free_samples(conceptual.scene, rng, 40):
        g = field.gradient(q)
        fd = central_gradient(field.value, q)
        np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-8)


def test_gradient_of_each_term_in_higher_dimension(rng):
    """Goal and path terms in 5-D, with strong parameters so every term matters."""

    class NoScene:
        n_joints, n_arms, n_obstacles, has_arm_pair = 5, 1, 0, False

        def query(self, q):
            from hdrrt_ros.core.scene import SceneQuery
            return SceneQuery(np.ones(len(q), bool), None, np.zeros((len(q), 1, 0)))

        def gradient(self, q):
            from hdrrt_ros.core.scene import SceneGradient
            return SceneGradient(None, np.zeros((1, 0, 5)))

    demos = [np.cumsum(rng.normal(size=(30, 5)) * 0.2, axis=0) for _ in range(3)]
    field = PotentialField(demos, np.zeros(5), NoScene(),
                           PotentialFieldParams(goal_strength=1.0, path_strength=1.0))
    for q in rng.normal(size=(30, 5)):
        np.testing.assert_allclose(field.gradient(q), central_gradient(field.value, q),
                                   rtol=1e-5, atol=1e-8)


def test_polyline_distance_matches_brute_force(rng):
    paths = [np.cumsum(rng.normal(size=(20, 3)), axis=0) for _ in range(3)]
    poly = Polylines(paths)
    q = rng.normal(size=(50, 3)) * 3
    d = poly.distances(q)
    expected = np.array([[brute_distance(x, p) for p in paths] for x in q])
    np.testing.assert_allclose(d, expected, atol=1e-9)


def test_simplify_keeps_distances_and_drops_collinear_samples(rng):
    line = np.linspace([0.0, 0.0], [2.0, 1.0], 50)
    assert simplify_polyline(line, 1e-9).shape[0] == 2
    wiggly = np.cumsum(rng.normal(size=(200, 2)) * 0.05, axis=0)
    simple = simplify_polyline(wiggly, 1e-3)
    q = rng.normal(size=(100, 2))
    d0 = Polylines([wiggly]).distances(q)
    d1 = Polylines([simple]).distances(q)
    assert np.all(np.abs(d0 - d1) <= 1e-3 + 1e-12)


def test_terms_vanish_where_expected(conceptual):
    field = conceptual.field()
    p = field.params
    # at the goal V_goal = 0; on a demonstration V_paths ≤ (λ/|P|)·(|P| − 1)
    q = conceptual.q_goal
    v_goal_paths = field._goal_and_paths(q[None])[0]
    assert v_goal_paths <= p.path_strength + 1e-12
    far = PlanarArmScene([1.0, 0.8], [])
    lone = PotentialField([np.array([[0.0, 0.0], [1.0, 0.0]])], np.array([0.5, 0.0]), far)
    assert lone.value(np.array([0.5, 0.0])) == pytest.approx(0.0, abs=1e-15)
    assert lone.value(np.array([0.5, 3.0])) > 0.09


def test_bad_demonstrations_are_rejected(conceptual):
    scene = conceptual.scene
    with pytest.raises(InvalidProblemError, match='demonstration 0 has shape'):
        PotentialField([np.zeros((5, 3))], np.zeros(2), scene)
    bad = np.zeros((5, 2))
    bad[2, 1] = np.nan
    with pytest.raises(InvalidProblemError, match='non-finite values in samples \\[2\\]'):
        PotentialField([bad], np.zeros(2), scene)
    with pytest.raises(InvalidProblemError, match='q_goal'):
        PotentialField([np.zeros((5, 2))], np.zeros(3), scene)


def test_blocked_distances_equal_one_block(rng):
    """distances_by_path in blocks (the BLAS-threading guard) equals the one-shot result."""
    paths = [np.cumsum(rng.normal(size=(300, 12)) * 0.05, axis=0) for _ in range(4)]
    poly = Polylines(paths)
    assert poly.block < 100
    q = rng.normal(size=(5 * poly.block + 3, 12)) * 0.5
    np.testing.assert_allclose(poly.distances_by_path(q), poly.distances(q).T, atol=1e-12)


def _relative_rows(a, b):
    """Return ‖a_i − b_i‖ / ‖b_i‖ per row (absolute where b_i = 0)."""
    norm = np.linalg.norm(b, axis=-1)
    return np.linalg.norm(a - b, axis=-1) / np.where(norm > 0, norm, 1.0)


def test_batched_values_and_gradients_equal_one_at_a_time(conceptual, rng):
    """V(Q) and ∇V(Q) of a batch (m, n) against one configuration at a time.

    The planar scene has no batched ``gradients``: ∇V(Q) asks it one
    configuration at a time and still makes one scene query for the batch.
    """
    field = conceptual.field()
    q = free_samples(conceptual.scene, rng, 200)
    one_v = np.array([field.value(x) for x in q])
    one_g = np.array([field.gradient(x) for x in q])
    np.testing.assert_allclose(field.value(q), one_v, rtol=1e-12, atol=0)
    grads = field.gradients(q)
    assert grads.shape == q.shape
    assert _relative_rows(grads, one_g).max() <= 1e-12
    evaluation, with_v = field.evaluate_with_gradients(q)
    np.testing.assert_array_equal(with_v, grads)
    np.testing.assert_array_equal(evaluation.value, field.evaluate(q).value)
    assert field.gradients(np.zeros((0, 2))).shape == (0, 2)

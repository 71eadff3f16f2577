"""The likeness term of the cost and the smoothing stage (hdrrt_ros.core.likeness_cost)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from hdrrt_ros.core.cost import MotionCost
from hdrrt_ros.core.errors import InvalidProblemError
from hdrrt_ros.core.likeness_cost import (LikenessSmoothingParams, LikenessTerm, SmoothLikeness,
                                          smooth_for_likeness, vertex_samples)
from hdrrt_ros.core.likeness_model import LocalLikenessModel, local_likeness
from hdrrt_ros.core.planners.base import PlanningProblem, Termination
from hdrrt_ros.core.planners.hdrrt_star import HdrrtStar, HdrrtStarParams

from conftest import densely_valid


def _operator(rng: np.random.Generator, n_traj: int = 6, n: int = 3):
    """Smooth, curved synthetic 'operator' trajectories (times, q) that go one way."""
    out = []
    for g in range(n_traj):
        t = np.linspace(0.0, 4.0, 400)
        phase = rng.uniform(0, 2 * np.pi, n)
        q = np.column_stack([0.5 * t + 0.3 * np.sin(1.5 * t + phase[0])]
                            + [0.4 * np.sin((1.0 + 0.2 * j) * t + phase[j]) + 0.1 * g
                               for j in range(1, n)])
        out.append((t, q))
    return out


@pytest.fixture(scope='module')
def model():
    return LocalLikenessModel().fit(_operator(np.random.default_rng(7)))


@pytest.fixture(scope='module')
def smooth(model):
    return SmoothLikeness(model)


def test_smooth_score_follows_the_exact_score(model, smooth, rng):
    """s̃ interpolates the ranks of s: close to the model's score everywhere."""
    pts = model.points_[rng.integers(0, model.points_.shape[0], 300)]
    pts = pts + 0.05 * rng.standard_normal(pts.shape)
    dirs = rng.standard_normal(pts.shape)
    theta = rng.uniform(0.0, 0.3, pts.shape[0])
    exact = model.score_samples(pts, dirs, theta[:, None])[0]
    approx = smooth.score(pts, dirs, theta)
    assert np.all((approx > 0) & (approx <= 1))
    assert np.median(np.abs(approx - exact)) < 0.03
    # no angle: p^θ = ½ in both
    exact_nan = model.score_samples(pts, dirs)[0]
    assert np.median(np.abs(smooth.score(pts, dirs) - exact_nan)) < 0.03


def test_score_pair_is_the_score_both_ways(model, smooth, rng):
    pts = model.points_[rng.integers(0, model.points_.shape[0], 100)] + 0.05
    dirs = rng.standard_normal(pts.shape)
    dirs[0] = 0.0
    fwd, rev = smooth.score_pair(pts, dirs)
    np.testing.assert_allclose(fwd, smooth.score(pts, dirs), rtol=1e-12)
    np.testing.assert_allclose(rev, smooth.score(pts, -dirs), rtol=1e-12)


def test_gradient_matches_finite_differences(model, smooth, rng):
    """∂s̃/∂x, ∂s̃/∂d, ∂s̃/∂θ against central differences (away from kinks)."""
    pts = model.points_[rng.integers(0, model.points_.shape[0], 40)]
    pts = pts + 0.1 * rng.standard_normal(pts.shape)
    dirs = model.tangents_[rng.integers(0, model.tangents_.shape[0], 40)] \
        + 0.3 * rng.standard_normal(pts.shape)
    theta = rng.uniform(0.02, 0.2, 40)
    _, (gx, gd, gt) = smooth.score(pts, dirs, theta, gradient=True)
    h = 1e-6
    checked = checked_theta = 0
    for i in range(pts.shape[0]):
        for j in range(pts.shape[1]):
            for arr, grad in ((pts, gx), (dirs, gd)):
                a, b = arr.copy(), arr.copy()
                a[i, j] += h
                b[i, j] -= h
                args_a = (a, dirs) if arr is pts else (pts, a)
                args_b = (b, dirs) if arr is pts else (pts, b)
                fa = smooth.score(*args_a, theta)[i]
                fb = smooth.score(*args_b, theta)[i]
                fd = (fa - fb) / (2 * h)
                # skip the measure-zero kinks (a knot or a neighbour set changes in between)
                mid = smooth.score(pts, dirs, theta)[i]
                if abs((fa - mid) - (mid - fb)) > 1e-9:
                    continue
                assert grad[i, j] == pytest.approx(fd, rel=1e-4, abs=1e-6)
                checked += 1
        ta, tb = theta.copy(), theta.copy()
        ta[i] += h
        tb[i] -= h
        fa, fb = smooth.score(pts, dirs, ta)[i], smooth.score(pts, dirs, tb)[i]
        mid = smooth.score(pts, dirs, theta)[i]
        if abs((fa - mid) - (mid - fb)) > 1e-9:
            continue
        assert gt[i] == pytest.approx((fa - fb) / (2 * h), rel=1e-4, abs=1e-6)
        checked_theta += 1
    assert checked > 0.8 * 2 * pts.size
    assert checked_theta > 0.6 * pts.shape[0]


def test_reversing_the_operator_direction_costs_more(model, smooth):
    """c_L: a motion along the operator's way is cheaper than its reverse, 0 ≤ c_L ≤ L."""
    _, q = _operator(np.random.default_rng(7))[0]
    a, b = q[100][None], q[140][None]
    fwd, rev = LikenessTerm(smooth, 1.0).motions(a, b)
    length = float(np.linalg.norm(b - a))
    assert 0.0 <= fwd[0] < rev[0] <= length
    back, _ = LikenessTerm(smooth, 1.0).motions(b, a)
    assert back[0] == pytest.approx(rev[0])


def _conceptual_likeness(conceptual):
    """Fit a Q_L model to the conceptual example's demonstrations (as operator motion)."""
    trajs = [(np.linspace(0.0, 0.05 * len(d), len(d)), d) for d in conceptual.demonstrations]
    return LocalLikenessModel().fit(trajs)


def test_motion_cost_with_the_term(conceptual, rng):
    field = conceptual.field()
    sm = SmoothLikeness(_conceptual_likeness(conceptual))
    plain = conceptual.cost(field)
    zero = MotionCost.with_straight_motion_weights(
        field, conceptual.configuration_space, conceptual.q_start, conceptual.q_goal,
        resolution=plain.resolution, likeness=sm, likeness_weight=0.0)
    assert zero.likeness is None
    with_l = MotionCost.with_straight_motion_weights(
        field, conceptual.configuration_space, conceptual.q_start, conceptual.q_goal,
        resolution=plain.resolution, likeness=sm, likeness_weight=2.0)
    c_l = LikenessTerm(sm, 1.0).motions(conceptual.q_start[None], conceptual.q_goal[None])[0]
    assert with_l.likeness.weight == pytest.approx(2.0 / c_l[0])
    a = rng.uniform(-3, 3, (40, 2))
    b = a + rng.uniform(-0.5, 0.5, (40, 2))
    base, z, lk = plain.motions(a, b), zero.motions(a, b), with_l.motions(a, b)
    # λ_L = 0: exactly the cost of Eq. (1), and no reversed cost (c is symmetric)
    np.testing.assert_array_equal(base.cost, z.cost)
    assert z.cost_reverse is None and z.likeness is None
    np.testing.assert_array_equal(base.valid, lk.valid)
    v = lk.valid
    fwd, rev = LikenessTerm(sm, with_l.likeness.weight).motions(a[v], b[v])
    np.testing.assert_allclose(lk.cost[v], base.cost[v] + with_l.likeness.weight * fwd)
    np.testing.assert_allclose(lk.cost_reverse[v], base.cost[v] + with_l.likeness.weight * rev)
    assert np.all(np.isnan(lk.likeness[~v]))
    # one motion (the planner's hot path) agrees with the batch
    i = int(np.flatnonzero(v)[0])
    one = with_l.motions(a[i:i + 1], b[i:i + 1])
    assert one.cost[0] == pytest.approx(lk.cost[i])
    assert one.cost_reverse[0] == pytest.approx(lk.cost_reverse[i])
    # validity without costs: the same verdicts
    np.testing.assert_array_equal(plain.motions_valid(a, b), base.valid)


def test_weight_zero_is_the_papers_planner(conceptual):
    """likeness_weight = 0 (with any smoothing settings): the same path, bit for bit."""
    problem = conceptual.problem()
    params = conceptual.planner_params
    other = dataclasses.replace(params, likeness_weight=0.0, likeness_smoothing_s=5.0,
                                likeness_smoothing_iterations=7)
    a = HdrrtStar(params).solve(problem, Termination(max_iterations=600), seed=5)
    b = HdrrtStar(other).solve(problem, Termination(max_iterations=600), seed=5)
    np.testing.assert_array_equal(a.path, b.path)
    assert a.cost == b.cost and a.iterations == b.iterations
    assert HdrrtStarParams().likeness_weight == 0.0


def test_weight_needs_the_term(conceptual):
    params = dataclasses.replace(conceptual.planner_params, likeness_weight=1.0)
    with pytest.raises(InvalidProblemError, match='likeness term'):
        HdrrtStar(params).solve(conceptual.problem(), Termination(max_iterations=10), seed=1)


def test_planner_with_the_term_smooths_a_valid_path(conceptual):
    sm = SmoothLikeness(_conceptual_likeness(conceptual))
    cost = MotionCost.with_straight_motion_weights(
        conceptual.field(), conceptual.configuration_space, conceptual.q_start,
        conceptual.q_goal, resolution=conceptual.cost().resolution, likeness=sm,
        likeness_weight=1.0)
    problem = PlanningProblem(conceptual.problem().space, cost, conceptual.q_start,
                              conceptual.q_goal)
    params = dataclasses.replace(conceptual.planner_params, likeness_weight=1.0,
                                 likeness_smoothing_iterations=60)
    a = HdrrtStar(params).solve(problem, Termination(max_iterations=1500), seed=3)
    b = HdrrtStar(params).solve(problem, Termination(max_iterations=1500), seed=3)
    assert a.solved
    np.testing.assert_array_equal(a.path, b.path)             # reproducible per seed
    np.testing.assert_array_equal(a.path[0], conceptual.q_start)
    np.testing.assert_array_equal(a.path[-1], conceptual.q_goal)
    assert densely_valid(a.path, cost, step=0.005)
    assert np.all(cost.motions_valid(a.path[:-1], a.path[1:]))
    assert 'smoothed for Q_L' in a.message
    assert a.cost == pytest.approx(cost.path(a.path).cost)


def test_lazy_likeness_gives_the_eager_tree(conceptual, monkeypatch):
    """c_L added only where a motion could be used: the same tree as adding it everywhere."""
    sm = SmoothLikeness(_conceptual_likeness(conceptual), neighbour_eps=1.0, neighbours=8)
    cost = MotionCost.with_straight_motion_weights(
        conceptual.field(), conceptual.configuration_space, conceptual.q_start,
        conceptual.q_goal, resolution=conceptual.cost().resolution, likeness=sm,
        likeness_weight=2.0)
    problem = PlanningProblem(conceptual.problem().space, cost, conceptual.q_start,
                              conceptual.q_goal)
    params = dataclasses.replace(conceptual.planner_params, likeness_weight=2.0,
                                 likeness_smoothing_iterations=0)
    lazy = HdrrtStar(params).solve(problem, Termination(max_iterations=1200), seed=11)
    eager_motions = MotionCost.motions

    def eager(self, *args, **kwargs):
        kwargs['lazy_likeness'] = False
        return eager_motions(self, *args, **kwargs)

    monkeypatch.setattr(MotionCost, 'motions', eager)
    full = HdrrtStar(params).solve(problem, Termination(max_iterations=1200), seed=11)
    assert lazy.solved
    np.testing.assert_array_equal(lazy.tree_nodes, full.tree_nodes)
    np.testing.assert_array_equal(lazy.tree_parents, full.tree_parents)
    np.testing.assert_array_equal(lazy.path, full.path)
    assert lazy.cost == full.cost


def test_smoothing_keeps_the_path_valid_and_never_lowers_q_l(rng):
    """A disc obstacle next to a corner path, joint limits: the smoothed path keeps both."""
    trajs = _operator(np.random.default_rng(3), n=2)
    model = LocalLikenessModel().fit(trajs)
    sm = SmoothLikeness(model)
    centre, radius = np.array([1.0, 0.25]), 0.2
    lower, upper = np.array([-0.5, -0.6]), np.array([2.5, 0.62])

    def free(q):
        return (np.linalg.norm(q - centre, axis=1) > radius) & \
            np.all((q >= lower) & (q <= upper), axis=1)

    def motions_valid(a, b):
        t = np.linspace(0.0, 1.0, 41)
        return np.array([free(p + t[:, None] * (r - p)).all() for p, r in zip(a, b)])

    path = np.array([[0.0, 0.0], [1.0, 0.6], [2.0, 0.0]])
    assert motions_valid(path[:-1], path[1:]).all()
    out = smooth_for_likeness(path, sm, motions_valid, lower, upper,
                              params=LikenessSmoothingParams(iterations=80), rng=rng)
    p = out.path
    np.testing.assert_array_equal(p[0], path[0])
    np.testing.assert_array_equal(p[-1], path[-1])
    assert motions_valid(p[:-1], p[1:]).all()
    assert np.all((p >= lower) & (p <= upper))
    assert out.q_l_after >= out.q_l_before
    assert out.q_l_after == pytest.approx(local_likeness(p, model))
    assert out.accepted > 0 and out.q_l_after > out.q_l_before
    # the samples the stage optimises: interior vertices
    pts, dirs, theta, w = vertex_samples(p)
    assert pts.shape == (p.shape[0] - 2, 2) and np.all(w > 0)


def test_neighbour_cache_equals_the_kd_tree_query(model, smooth, rng):
    """The smoothing's cached neighbours are the exact K nearest along small moves."""
    from hdrrt_ros.core.likeness_cost import _NeighbourCache
    cache = _NeighbourCache(smooth, spare=8)
    x = model.points_[rng.integers(0, model.points_.shape[0], 50)] + 0.02
    for _ in range(6):
        dist, idx = cache.query(x)
        want_d, want_i = model._tree.query(x, k=smooth._k)
        np.testing.assert_allclose(dist, want_d, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(np.sort(idx, axis=1), np.sort(want_i, axis=1))
        x = x + 0.03 * rng.standard_normal(x.shape)


def test_smooth_likeness_refuses_several_turning_scales():
    trajs = _operator(np.random.default_rng(1), n=2)
    from hdrrt_ros.core.likeness_model import LocalLikenessParams
    model = LocalLikenessModel(LocalLikenessParams(turning_octaves=2)).fit(trajs)
    with pytest.raises(InvalidProblemError, match='turning scales'):
        SmoothLikeness(model)

"""HD-RRT* (Sec. IV-B of [1]) and CSTEER (Alg. 1) on the conceptual example."""

from __future__ import annotations

import dataclasses
import threading

import numpy as np
import pytest

from hdrrt_ros.core.errors import InvalidParameterError, InvalidProblemError
from hdrrt_ros.core.planners.base import PlannerStatus, PlanningProblem, ProblemDefect, Termination
from hdrrt_ros.core.planners.hdrrt_star import HdrrtStar, HdrrtStarParams, csteer
from hdrrt_ros.core.space import PlanningSpace
from hdrrt_ros.core.synergies import ZeroOrderSynergies

from conftest import densely_valid


def test_csteer_step_lengths_and_orthogonality(rng):
    x_near = np.array([0.0, 0.0, 0.0])
    x_goal = np.array([1.0, 0.0, 0.0])
    grad = np.array([0.3, -0.4, 1.2])
    eps = 0.2
    counts = {'rand': 0, 'goal': 0, 'descent': 0, 'orth': 0}
    for _ in range(4000):
        x_rand = rng.normal(size=3) * 2
        x = csteer(x_near, x_rand, x_goal, lambda _: grad, (1.0, 2.0, 3.0), eps, 0.5, rng)
        step = x - x_near
        assert np.linalg.norm(step) == pytest.approx(min(eps, np.linalg.norm(x_rand)))
        if np.allclose(step / np.linalg.norm(step), x_rand / np.linalg.norm(x_rand)):
            counts['rand'] += 1
        elif np.allclose(step, eps * x_goal):
            counts['goal'] += 1
        elif np.allclose(step, -eps * grad / np.linalg.norm(grad)):
            counts['descent'] += 1
        else:
            assert step @ grad == pytest.approx(0.0, abs=1e-12)       # RANDORTHNORM
            counts['orth'] += 1
    # probabilities 1 − γ and γ·ω_Γ/Σω: 0.5, 0.5/6, 1/6, 1/4
    assert counts['rand'] / 4000 == pytest.approx(0.5, abs=0.03)
    assert counts['goal'] / 4000 == pytest.approx(0.5 / 6, abs=0.02)
    assert counts['descent'] / 4000 == pytest.approx(1 / 6, abs=0.025)
    assert counts['orth'] / 4000 == pytest.approx(0.25, abs=0.03)
    # a short way to the goal is not overshot; UNIT(0) = 0 leaves x_near unchanged
    near_goal = x_goal - [0.05, 0, 0]
    hits = [csteer(near_goal, near_goal, x_goal, lambda _: grad, (1.0, 0, 0), eps, 1.0, rng)
            for _ in range(5)]
    np.testing.assert_allclose(hits, [x_goal] * 5)
    same = csteer(x_near, x_near, x_goal, lambda _: np.zeros(3), (0, 1.0, 0), eps, 1.0, rng)
    np.testing.assert_array_equal(same, x_near)


@pytest.mark.parametrize('seed', [0, 1, 2, 3])
def test_paths_are_collision_free_and_reach_the_goal(conceptual, seed):
    problem = conceptual.problem()
    result = HdrrtStar(conceptual.planner_params).solve(
        problem, Termination(time_limit_s=10.0, max_iterations=2500), seed=seed)
    assert result.status is PlannerStatus.EXACT_SOLUTION
    np.testing.assert_array_equal(result.path[0], conceptual.q_start)
    np.testing.assert_array_equal(result.path[-1], conceptual.q_goal)
    assert densely_valid(result.path, problem.cost)
    assert result.cost == pytest.approx(problem.cost.path(result.path).cost)
    assert 0.0 < result.tree_growing_success <= 1.0
    assert result.iterations == 2500 or result.planning_time_s >= 10.0
    costs = [p.best_cost for p in result.progress]
    assert costs == sorted(costs, reverse=True)      # anytime: best cost only improves
    assert result.time_to_first_solution_s == pytest.approx(result.progress[0].time_s)


def test_cost_not_worse_than_rrt(conceptual):
    from hdrrt_ros.core.planners.ompl_baselines import OmplPlanner
    problem = conceptual.problem()
    ours = [HdrrtStar(conceptual.planner_params).solve(
        problem, Termination(max_iterations=2500), seed=s).cost for s in range(3)]
    rrt = [OmplPlanner('RRT').solve(problem, Termination(time_limit_s=2.0)) for _ in range(3)]
    assert all(r.solved for r in rrt)
    assert np.median(ours) <= min(r.cost for r in rrt)


def test_same_seed_same_path(conceptual):
    problem = conceptual.problem()
    planner = HdrrtStar(conceptual.planner_params)
    a = planner.solve(problem, Termination(max_iterations=800), seed=42)
    b = planner.solve(problem, Termination(max_iterations=800), seed=42)
    c = planner.solve(problem, Termination(stop_at_first_solution=True, time_limit_s=30),
                      seed=42)
    d = planner.solve(problem, Termination(stop_at_first_solution=True, time_limit_s=30),
                      seed=42)
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(c.path, d.path)
    assert a.seed == 42 and c.iterations == d.iterations
    other = planner.solve(problem, Termination(max_iterations=800), seed=43)
    assert other.path is None or not np.array_equal(other.path, a.path)


def test_planning_in_a_synergy_subspace(conceptual):
    """B_k of demonstrations lying along a line: k = 1 plus the two connectors."""
    q_s, q_g = np.array([-2.0, 2.4]), np.array([0.6, 2.6])
    demo = np.linspace(q_s + [0.0, -0.2], q_g + [0.0, -0.2], 60)
    demo += np.random.default_rng(0).normal(scale=0.01, size=demo.shape)
    zo = ZeroOrderSynergies().fit(demo)
    assert zo.n_components_ == 1
    space = zo.subspace(conceptual.configuration_space)
    field = type(conceptual.field())([demo], q_g, conceptual.scene)
    cost = type(conceptual.cost())(field, conceptual.configuration_space, resolution=0.05)
    problem = PlanningProblem(space, cost, q_s, q_g)
    result = HdrrtStar(HdrrtStarParams(step_size=0.2)).solve(
        problem, Termination(max_iterations=400), seed=0)
    assert result.solved and result.space == 'B_1'
    assert densely_valid(result.path, cost)
    inner = result.path[1:-1]
    # every inner waypoint lies on the affine line b + c u₁
    np.testing.assert_allclose(space.lift(space.project(inner)), inner, atol=1e-9)
    # the anytime profile reports whole-path costs, connectors included
    connectors = problem.connector_motions()
    assert connectors.cost.sum() > 0.0
    assert result.progress[-1].best_cost == pytest.approx(result.cost, rel=1e-9)


def test_cancel_and_budgets(conceptual):
    problem = conceptual.problem()
    cancel = threading.Event()
    cancel.set()
    r = HdrrtStar().solve(problem, Termination(cancel=cancel), seed=0)
    assert r.status is PlannerStatus.CANCELLED and r.iterations == 0
    r = HdrrtStar().solve(problem, Termination(time_limit_s=0.05), seed=0)
    assert r.status in (PlannerStatus.TIMEOUT, PlannerStatus.EXACT_SOLUTION)
    assert r.planning_time_s >= 0.05 or r.status is PlannerStatus.EXACT_SOLUTION
    with pytest.raises(InvalidProblemError, match='never ends'):
        Termination()
    with pytest.raises(InvalidProblemError, match='time_limit_s'):
        Termination(time_limit_s=-1)


def test_invalid_problems_name_the_defect(conceptual):
    cost = conceptual.cost()
    space = conceptual.configuration_space.full_space()
    line = np.linspace(conceptual.q_start, conceptual.q_goal, 200)
    in_collision = line[np.flatnonzero(~conceptual.scene.query(line).valid)[0]]
    cases = [([9.0, 0.0], conceptual.q_goal, ProblemDefect.START_INVALID, 'outside its limits'),
             ([np.nan, 0.0], conceptual.q_goal, ProblemDefect.START_INVALID, 'non-finite'),
             ([0.0], conceptual.q_goal, ProblemDefect.START_INVALID, 'expected 2'),
             (in_collision, conceptual.q_goal, ProblemDefect.START_IN_COLLISION, 'collision'),
             (conceptual.q_start, in_collision, ProblemDefect.GOAL_IN_COLLISION, 'collision')]
    for q_s, q_g, defect, text in cases:
        with pytest.raises(InvalidProblemError, match=text) as info:
            PlanningProblem(space, cost, q_s, q_g)
        assert info.value.defect is defect


@pytest.mark.parametrize('seed', [0, 1])
def test_goal_options_reach_the_goal_reproducibly(conceptual, seed):
    problem = conceptual.problem()
    params = dataclasses.replace(conceptual.planner_params, goal_neighbours=8,
                                 goal_sample_radius=1.0)
    runs = [HdrrtStar(params).solve(problem, Termination(stop_at_first_solution=True,
                                                         max_iterations=2500), seed=seed)
            for _ in range(2)]
    assert all(r.status is PlannerStatus.EXACT_SOLUTION for r in runs)
    np.testing.assert_array_equal(runs[0].path, runs[1].path)
    np.testing.assert_array_equal(runs[0].path[-1], conceptual.q_goal)
    assert densely_valid(runs[0].path, problem.cost)


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_bidirectional_joins_the_trees_into_one_consistent_tree(conceptual, seed):
    problem = conceptual.problem()
    params = dataclasses.replace(conceptual.planner_params, bidirectional=True)
    first = [HdrrtStar(params).solve(problem, Termination(stop_at_first_solution=True,
                                                          max_iterations=2500), seed=seed)
             for _ in range(2)]
    assert all(r.status is PlannerStatus.EXACT_SOLUTION for r in first)
    np.testing.assert_array_equal(first[0].path, first[1].path)
    np.testing.assert_array_equal(first[0].path[0], conceptual.q_start)
    np.testing.assert_array_equal(first[0].path[-1], conceptual.q_goal)
    assert densely_valid(first[0].path, problem.cost)
    # the run goes on as one RRT* tree: every edge of the grafted tree is a valid
    # motion, and the best cost the tree keeps is the returned path's cost
    run = HdrrtStar(params).solve(problem, Termination(max_iterations=400), seed=seed)
    assert run.status is PlannerStatus.EXACT_SOLUTION
    child = np.flatnonzero(run.tree_parents >= 0)
    edges = problem.cost.motions(run.tree_nodes[run.tree_parents[child]],
                                 run.tree_nodes[child])
    assert edges.valid.all()
    assert run.tree_size == len(run.tree_nodes) and child.size == run.tree_size - 1
    assert run.progress[-1].best_cost == pytest.approx(run.cost, rel=1e-9)
    assert densely_valid(run.path, problem.cost)
    # every node's cost-to-come is the sum of its branch's motion costs
    cost = dict.fromkeys(range(run.tree_size), None)
    cost[0] = 0.0
    by_child = dict(zip(child.tolist(), edges.cost.tolist()))

    def come(i):
        if cost[i] is None:
            cost[i] = come(int(run.tree_parents[i])) + by_child[i]
        return cost[i]
    goal = int(np.flatnonzero(np.all(run.tree_nodes == conceptual.q_goal, axis=1))[0])
    assert come(goal) == pytest.approx(run.cost, rel=1e-9)


def test_bidirectional_on_the_dual_arm_keeps_states_and_free_edges(assembly):
    """The expensive-scene path: nodes keep their clearances, grafted ones too."""
    task, cost, _ = assembly
    problem = PlanningProblem(cost.space.full_space(), cost, task.q_start, task.q_goal)
    params = HdrrtStarParams(step_size=0.6, bidirectional=True)
    result = HdrrtStar(params).solve(problem, Termination(max_iterations=80), seed=2)
    assert result.status is PlannerStatus.EXACT_SOLUTION
    x, parents = result.tree_nodes, result.tree_parents
    for child in range(1, x.shape[0]):
        a, b = x[parents[child]], x[child]
        s = np.linspace(0.0, 1.0, int(np.ceil(np.linalg.norm(b - a) / 0.01)) + 1)[:, None]
        assert task.scene.query(a + s * (b - a)).valid.all()
    assert result.progress[-1].best_cost == pytest.approx(result.cost, rel=1e-9)


def test_synergy_step_size_applies_in_a_subspace_only(conceptual):
    q_s, q_g = np.array([-2.0, 2.4]), np.array([0.6, 2.6])
    demo = np.linspace(q_s + [0.0, -0.2], q_g + [0.0, -0.2], 60)
    demo += np.random.default_rng(0).normal(scale=0.01, size=demo.shape)
    space = ZeroOrderSynergies().fit(demo).subspace(conceptual.configuration_space)
    field = type(conceptual.field())([demo], q_g, conceptual.scene)
    cost = type(conceptual.cost())(field, conceptual.configuration_space, resolution=0.05)
    problem = PlanningProblem(space, cost, q_s, q_g)
    term = Termination(max_iterations=300)
    short = HdrrtStar(HdrrtStarParams(step_size=0.4, synergy_step_size=0.1)).solve(
        problem, term, seed=0)
    # each node was added within ε of the nodes before it (its x_near)
    x = space.project(short.tree_nodes)
    reach = [np.linalg.norm(x[:i] - x[i], axis=1).min() for i in range(1, len(x))]
    assert len(reach) > 20 and max(reach) <= 0.1 + 1e-9
    assert max(reach) > 0.1 - 1e-9
    # in C the subspace's ε changes nothing
    full = conceptual.problem()
    runs = [HdrrtStar(dataclasses.replace(conceptual.planner_params, synergy_step_size=s))
            .solve(full, Termination(max_iterations=200), seed=1) for s in (0.0, 0.05)]
    np.testing.assert_array_equal(runs[0].tree_nodes, runs[1].tree_nodes)


@pytest.mark.parametrize('bidirectional', [False, True])
def test_no_wiring_before_the_solution_finds_it_at_the_same_iteration(conceptual, bidirectional):
    """Node positions never depend on the wiring: the same nodes, the same first solution."""
    problem = conceptual.problem()
    for seed in (0, 1, 2):
        runs = [HdrrtStar(dataclasses.replace(conceptual.planner_params,
                                              bidirectional=bidirectional,
                                              rewire_before_solution=wire))
                .solve(problem, Termination(stop_at_first_solution=True, max_iterations=2500),
                       seed=seed) for wire in (True, False)]
        assert all(r.status is PlannerStatus.EXACT_SOLUTION for r in runs)
        assert runs[0].iterations == runs[1].iterations
        nodes = [np.unique(r.tree_nodes, axis=0) for r in runs]
        np.testing.assert_array_equal(nodes[0], nodes[1])
        plain = runs[1]
        # without wiring every node hangs from the node it was grown from: the path is
        # a branch of nearest-node edges, valid and reaching the goal
        assert densely_valid(plain.path, problem.cost)
        np.testing.assert_array_equal(plain.path[-1], conceptual.q_goal)
    # after the first solution the wiring runs: the anytime cost goes down
    run = HdrrtStar(dataclasses.replace(conceptual.planner_params,
                                        rewire_before_solution=False)).solve(
        problem, Termination(max_iterations=1500), seed=0)
    assert run.progress[-1].best_cost < run.progress[0].best_cost
    assert run.progress[-1].best_cost == pytest.approx(run.cost, rel=1e-9)


def test_bidirectional_is_refused_with_a_likeness_term(conceptual):
    params = dataclasses.replace(conceptual.planner_params, bidirectional=True,
                                 likeness_weight=1.0)
    with pytest.raises(InvalidProblemError, match='bidirectional needs likeness_weight 0'):
        HdrrtStar(params).solve(conceptual.problem(), Termination(max_iterations=10), seed=0)


def test_parameters_are_validated():
    with pytest.raises(InvalidParameterError, match='goal_bias'):
        HdrrtStarParams(goal_bias=1.5)
    with pytest.raises(InvalidParameterError, match='max_rejections'):
        HdrrtStarParams(max_rejections=2.5)
    with pytest.raises(InvalidParameterError, match='goal_neighbours'):
        HdrrtStarParams(goal_neighbours=0)
    with pytest.raises(InvalidParameterError, match='goal_sample_radius'):
        HdrrtStarParams(goal_sample_radius=-1.0)
    with pytest.raises(InvalidParameterError, match='unknown parameter'):
        HdrrtStarParams.from_mapping({'gamma': 0.1})
    p = dataclasses.replace(HdrrtStarParams(), step_size=0.3)
    assert p.step_size == 0.3 and p.goal_bias == 0.05 and p.csteer_probability == 0.1


def test_start_equals_goal_projection_in_a_subspace(conceptual):
    space = PlanningSpace(conceptual.configuration_space, origin=conceptual.q_start,
                          basis=np.array([[1.0], [0.0]]), lower=[-1.0], upper=[1.0],
                          name='B_1')
    q_g = conceptual.q_start + np.array([0.0, 0.1])       # same projection as the start
    problem = PlanningProblem(space, conceptual.cost(), conceptual.q_start, q_g)
    r = HdrrtStar().solve(problem, Termination(max_iterations=10), seed=0)
    assert r.solved and r.path.shape[0] == 2


@pytest.fixture(scope='module')
def assembly():
    """Build the dual-arm assembly task with a two-path field (small: fast to build)."""
    from hdrrt_ros.core.cost import MotionCost
    from hdrrt_ros.robot.scene import load_assembly_task
    from hdrrt_ros.core.field import PotentialField

    task = load_assembly_task()
    cs = task.scene.robot.configuration_space()
    line = np.linspace(task.q_start, task.q_goal, 20)
    demos = [line + 0.2 * np.sin(np.linspace(0, np.pi, 20))[:, None], line]
    field = PotentialField(demos, task.q_goal, task.scene)
    cost = MotionCost.with_straight_motion_weights(field, cs, task.q_start, task.q_goal,
                                                   resolution=0.1)
    space = ZeroOrderSynergies().fit(np.vstack(demos + [line[::-1] * 0.9])).subspace(cs, 4)
    return task, cost, space


def test_dual_arm_tree_edges_are_free_and_lazy_modes_agree(assembly, monkeypatch):
    """Sequential (expensive-scene) and one-batch neighbour evaluation build the same tree.

    Every edge is re-checked densely (δ/10) with the collision model: the
    per-group certification and the endpoint-first check stay sound.
    """
    import hdrrt_ros.core.planners.hdrrt_star as module

    task, cost, space = assembly
    problem = PlanningProblem(space, cost, task.q_start, task.q_goal)
    params = HdrrtStarParams(step_size=0.6)
    sequential = HdrrtStar(params).solve(problem, Termination(max_iterations=120), seed=4)
    monkeypatch.setattr(module, '_SEQUENTIAL_QUERY_COST_S', np.inf)
    batched = HdrrtStar(params).solve(problem, Termination(max_iterations=120), seed=4)
    assert sequential.tree_size == batched.tree_size > 20
    np.testing.assert_array_equal(sequential.tree_parents, batched.tree_parents)
    x, parents = sequential.tree_nodes, sequential.tree_parents
    for child in range(1, x.shape[0]):
        a, b = x[parents[child]], x[child]
        s = np.linspace(0.0, 1.0, int(np.ceil(np.linalg.norm(b - a) / 0.01)) + 1)[:, None]
        assert task.scene.query(a + s * (b - a)).valid.all()


def _one_configuration_gradient(field, q):
    """∇V of Eqs. (2)–(6) of [1] at one configuration, written out term by term.

    The reference the batched ``PotentialField.gradients`` replaced: one scene
    query and one ``scene.gradient`` for the configuration.
    """
    from hdrrt_ros.core.field import Polylines, simplify_polyline

    p = field.params
    diff = q - field.q_goal
    g = 2.0 * p.goal_strength * p.goal_diffusion * np.exp(-p.goal_diffusion * diff @ diff) * diff
    if field.n_paths:
        poly = Polylines([simplify_polyline(x, p.path_tolerance) for x in field.demonstrations])
        d, closest = poly.distances(q[None], return_closest=True)
        w = np.exp(-p.path_diffusion * d[0] ** 2)
        g += (2.0 * p.path_strength * p.path_diffusion / field.n_paths) * (
            w[:, None] * (q - closest[0])).sum(axis=0)
    sq, sg = field.scene.query(q[None]), field.scene.gradient(q)
    if sq.arms is not None and sg.arms is not None:
        d = sq.arms[0]
        g += -2.0 * p.arms_strength * p.arms_diffusion * d * np.exp(
            -p.arms_diffusion * d * d) * sg.arms
    n_obs = sq.obstacles.shape[2]
    if n_obs:
        d = sq.obstacles[0]
        coef = -2.0 * (p.obstacle_strength / n_obs) * p.obstacle_diffusion * d * np.exp(
            -p.obstacle_diffusion * d * d)
        g += np.einsum('ao,aon->n', coef, sg.obstacles)
    return g


def _same_run(a, b):
    assert a.tree_size == b.tree_size and a.iterations == b.iterations
    np.testing.assert_array_equal(a.tree_parents, b.tree_parents)
    np.testing.assert_allclose(a.tree_nodes, b.tree_nodes, rtol=0, atol=1e-12)
    assert (a.path is None) == (b.path is None)
    if a.path is not None:
        np.testing.assert_allclose(a.path, b.path, rtol=0, atol=1e-12)
        assert abs(a.cost - b.cost) <= 1e-9 * abs(b.cost)


def test_batched_field_plans_as_one_configuration_at_a_time(conceptual, assembly):
    """The planner over the batched ∇V grows the tree of the one-configuration ∇V.

    Same seed and iteration budget: the same tree, path and cost (≤ 1e-9
    relative), on the planar example and on the dual-arm task with the
    primitive scene (deterministic, batched kernel gradients).
    """
    from hdrrt_ros.core.cost import MotionCost
    from hdrrt_ros.core.field import PotentialField
    from hdrrt_ros.robot.primitives import PrimitiveScene

    class OneAtATime(PotentialField):
        def gradient(self, q):
            return _one_configuration_gradient(self, np.asarray(q, dtype=float))

    task, exact_cost, _ = assembly
    prim = PrimitiveScene(task.scene)
    dual = exact_cost.field
    cases = [(conceptual.field(), conceptual.problem().space, conceptual.configuration_space,
              conceptual.cost_resolution, conceptual.q_start, conceptual.q_goal,
              conceptual.planner_params, 300, (0, 1, 2)),
             (PotentialField(dual.demonstrations, dual.q_goal, prim), task.scene.robot
              .configuration_space().full_space(), task.scene.robot.configuration_space(),
              0.1, task.q_start, task.q_goal, HdrrtStarParams(step_size=1.0), 120, (0, 1))]
    n_gradient_steps = 0
    for field, space, cs, resolution, q_start, q_goal, params, iterations, seeds in cases:
        ref = OneAtATime(field.demonstrations, field.q_goal, field.scene, field.params)
        batched = MotionCost.with_straight_motion_weights(field, cs, q_start, q_goal,
                                                          resolution=resolution)
        one = MotionCost(ref, cs, resolution=resolution, weights=batched.weights)
        calls = []
        gradient = ref.gradient
        ref.gradient = lambda q: calls.append(1) or gradient(q)
        for seed in seeds:
            runs = [HdrrtStar(params).solve(PlanningProblem(space, c, q_start, q_goal),
                                            Termination(max_iterations=iterations), seed=seed)
                    for c in (batched, one)]
            _same_run(*runs)
        n_gradient_steps += len(calls)
    assert n_gradient_steps > 20            # CSTEER's gradient steps were taken


def test_polyline_kernel_plans_as_numpy(conceptual, assembly):
    """HD-RRT* over the field with the compiled point–polyline kernel and with numpy.

    Same seed and iteration budget: the same tree, path and cost, on the
    planar example and on the dual-arm task (primitive scene). The distances
    differ only in the summation order of two dot products per segment: bit
    for bit for batches where numpy's BLAS (gemm) sums as the kernel does;
    at one configuration (CSTEER's ∇V) numpy's gemv rounds otherwise, by
    ~1e-13, which no decision of these runs depends on (on the pipeline's
    B_k problem it can flip a rewiring: docs/bench/scene_backend.md, 8).
    """
    from hdrrt_ros.core.cost import MotionCost
    from hdrrt_ros.core.field import PotentialField
    from hdrrt_ros.robot.primitives import PrimitiveScene

    task, exact_cost, _ = assembly
    dual = exact_cost.field
    cases = [(conceptual.demonstrations, conceptual.q_goal, conceptual.scene,
              conceptual.field_params, conceptual.problem().space,
              conceptual.configuration_space, conceptual.cost_resolution, conceptual.q_start,
              conceptual.planner_params, 300, (0, 1, 2)),
             (dual.demonstrations, dual.q_goal, PrimitiveScene(task.scene), dual.params,
              task.scene.robot.configuration_space().full_space(),
              task.scene.robot.configuration_space(), 0.1, task.q_start,
              HdrrtStarParams(step_size=1.0), 120, (0, 1))]
    for demos, q_goal, scene, fp, space, cs, resolution, q_start, params, iterations, seeds \
            in cases:
        costs = []
        for kernel in (True, False):
            pf = PotentialField(demos, q_goal, scene, fp, polyline_kernel=kernel)
            assert pf.polyline_backend == ('kernel' if kernel else 'numpy')
            costs.append(MotionCost.with_straight_motion_weights(pf, cs, q_start, q_goal,
                                                                 resolution=resolution))
        np.testing.assert_allclose(costs[0].weights.as_array(), costs[1].weights.as_array(),
                                   rtol=1e-12)
        for seed in seeds:
            runs = [HdrrtStar(params).solve(PlanningProblem(space, c, q_start, q_goal),
                                            Termination(max_iterations=iterations), seed=seed)
                    for c in costs]
            _same_run(*runs)

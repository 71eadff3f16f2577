# Copyright 2025 hdrrt_ros maintainers
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

"""OMPL baseline planners on a two-link planar arm among two circles."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import threading

from conftest import densely_valid
import numpy as np
import pytest

from hdrrt_ros.core.cost import MotionCost
from hdrrt_ros.core.errors import InvalidParameterError
from hdrrt_ros.core.field import PotentialField
from hdrrt_ros.robot.planar import PlanarArmScene
from hdrrt_ros.core.planners.base import PlannerStatus, PlanningProblem, Termination
from hdrrt_ros.core.planners.ompl_baselines import OmplPlanner, PLANNER_IDS
from hdrrt_ros.core.space import ConfigurationSpace, PlanningSpace

OBSTACLES = [(1.2, 0.8, 0.3), (-0.5, 1.2, 0.25)]
Q_START = np.array([0.0, 0.0])
Q_GOAL = np.array([2.5, 0.0])         # the straight motion hits the first circle
Q_GOAL_FREE = np.array([-1.5, -0.5])  # the straight motion is collision-free
DENSE_STEP = 0.01                     # [rad] re-check step, finer than δ = 0.05


def make_problem(q_start: np.ndarray, q_goal: np.ndarray,
                 subspace: bool = False, margin: float = 0.1) -> PlanningProblem:
    """Planar problem in C, or in the 1-D subspace through start and goal."""
    scene = PlanarArmScene((1.0, 1.0), OBSTACLES)
    cs = ConfigurationSpace([-np.pi, -np.pi], [np.pi, np.pi])
    field = PotentialField([np.linspace(q_start, q_goal, 20)], q_goal, scene)
    cost = MotionCost.with_straight_motion_weights(field, cs, q_start, q_goal,
                                                   resolution=0.05)
    space = cs.full_space()
    if subspace:
        d = q_goal - q_start
        length = float(np.linalg.norm(d))
        space = PlanningSpace(cs, origin=q_start, basis=(d / length)[:, None],
                              lower=np.array([-margin]), upper=np.array([length + margin]),
                              name='B_1')
    return PlanningProblem(space, cost, q_start, q_goal)


@pytest.fixture(scope='module')
def problem() -> PlanningProblem:
    """Start and goal free, the straight motion between them blocked."""
    return make_problem(Q_START, Q_GOAL)


def assert_valid_solution(result, problem: PlanningProblem) -> None:
    """Exact solution from q_start to q_goal, collision-free, scored with Eq. (1)."""
    assert result.status is PlannerStatus.EXACT_SOLUTION, result.message
    assert result.solved
    np.testing.assert_allclose(result.path[0], problem.q_start)
    np.testing.assert_allclose(result.path[-1], problem.q_goal)
    assert densely_valid(result.path, problem.cost, step=DENSE_STEP)
    assert np.isfinite(result.cost) and result.cost > 0
    assert result.cost == pytest.approx(problem.cost.path(result.path).cost)
    assert np.all(np.isfinite(result.cost_components))
    assert result.tree_growing_success is None
    assert result.extensions_attempted is None and result.extensions_valid is None
    assert 0 < result.time_to_first_solution_s <= result.planning_time_s
    assert result.iterations > 0 and result.tree_size > 0


def test_problem_is_not_trivial(problem):
    cost = problem.cost
    assert np.all(cost.states_valid(np.stack([Q_START, Q_GOAL])))
    assert not cost.motions(Q_START[None], Q_GOAL[None]).valid[0]
    assert cost.motions(Q_START[None], Q_GOAL_FREE[None]).valid[0]


@pytest.mark.parametrize('planner_id', ['RRTConnect', 'RRTstar'])
def test_solves_planar_problem(problem, planner_id):
    planner = OmplPlanner(planner_id)
    result = planner.solve(problem, Termination(time_limit_s=1.5), seed=11)
    assert_valid_solution(result, problem)
    assert result.planner == f'{planner_id} (OMPL)' == planner.name
    assert result.space == 'C'
    assert result.seed == 11
    assert result.progress
    costs = [sample.best_cost for sample in result.progress]
    assert costs == sorted(costs, reverse=True)
    if planner_id == 'RRTstar':
        assert result.planning_time_s == pytest.approx(1.5, abs=0.3)


@pytest.mark.parametrize('planner_id', ['InformedRRTstar', 'BITstar'])
def test_optimizing_planners_stop_at_first_solution(problem, planner_id):
    samples = []
    result = OmplPlanner(planner_id).solve(
        problem, Termination(time_limit_s=5.0, stop_at_first_solution=True), seed=3,
        progress_callback=samples.append)
    assert_valid_solution(result, problem)
    assert result.time_to_first_solution_s == pytest.approx(result.planning_time_s, abs=0.05)
    assert samples == result.progress and len(samples) == 1


def test_iteration_budget_and_in_process_reseeding(problem):
    planner = OmplPlanner('RRTstar', range_=0.5)
    runs = [planner.solve(problem, Termination(max_iterations=80), seed=5) for _ in range(2)]
    assert [run.iterations for run in runs] == [80, 80]
    # OMPL does not promise this after its first random numbers, but
    # re-seeding its seed generator made repeated runs identical so far.
    assert runs[0].status is runs[1].status
    if runs[0].solved:
        np.testing.assert_array_equal(runs[0].path, runs[1].path)
    assert runs[1].seed == 5
    assert 'fresh process' in runs[1].message


def test_simplify_shortens_the_raw_path(problem):
    raw = OmplPlanner('RRTConnect').solve(problem, Termination(time_limit_s=1.0), seed=2)
    simplified = OmplPlanner('RRTConnect', simplify=True).solve(
        problem, Termination(time_limit_s=1.0), seed=2)
    assert simplified.planner == 'RRTConnect (OMPL) + simplify'
    assert_valid_solution(simplified, problem)
    assert 'simplified' in simplified.message
    assert simplified.cost_components[0] <= raw.cost_components[0] + 1e-9


def test_batched_motion_checks(problem):
    result = OmplPlanner('RRTConnect', batch_motion_checks=True).solve(
        problem, Termination(time_limit_s=1.0), seed=4)
    assert_valid_solution(result, problem)


def test_cancel_before_a_solution(problem):
    cancel = threading.Event()
    cancel.set()
    result = OmplPlanner('RRTstar').solve(problem, Termination(time_limit_s=5.0, cancel=cancel))
    assert result.status is PlannerStatus.CANCELLED
    assert result.path is None and np.isnan(result.cost)
    assert result.planning_time_s < 5.0           # stopped by the cancel, not the time limit


def test_blocked_subspace_reports_timeout():
    problem = make_problem(Q_START, Q_GOAL, subspace=True)
    result = OmplPlanner('RRTConnect').solve(problem, Termination(time_limit_s=0.3), seed=1)
    assert result.space == 'B_1'
    assert result.status is PlannerStatus.TIMEOUT
    assert result.path is None and not result.solved
    assert result.message


def test_free_subspace_is_solved():
    problem = make_problem(Q_START, Q_GOAL_FREE, subspace=True)
    result = OmplPlanner('RRTConnect').solve(problem, Termination(time_limit_s=1.0), seed=1)
    assert_valid_solution(result, problem)
    direction = (Q_GOAL_FREE - Q_START) / np.linalg.norm(Q_GOAL_FREE - Q_START)
    offsets = result.path - Q_START
    np.testing.assert_allclose(offsets - np.outer(offsets @ direction, direction), 0,
                               atol=1e-9)


def test_endpoint_outside_subspace_bounds():
    problem = make_problem(Q_START, Q_GOAL_FREE, subspace=True, margin=-0.2)
    result = OmplPlanner('RRT').solve(problem, Termination(time_limit_s=1.0))
    assert result.status is PlannerStatus.INVALID_START
    assert 'bounds' in result.message


def test_checker_errors_propagate(problem, monkeypatch):
    def broken(q):
        raise RuntimeError('scene went away')

    monkeypatch.setattr(problem.cost, 'states_valid', broken)
    with pytest.raises(RuntimeError, match='scene went away'):
        OmplPlanner('RRT').solve(problem, Termination(time_limit_s=1.0))


def test_ompl_prints_nothing(problem, capfd):
    OmplPlanner('RRTstar').solve(problem, Termination(max_iterations=20), seed=1)
    captured = capfd.readouterr()
    assert 'Info:' not in captured.out + captured.err
    assert 'Debug:' not in captured.out + captured.err


def test_unknown_planner_id():
    with pytest.raises(InvalidParameterError, match='RRTConnect'):
        OmplPlanner('PRMstar')
    assert PLANNER_IDS == ('RRT', 'RRTConnect', 'RRTstar', 'InformedRRTstar', 'BITstar')


@pytest.mark.parametrize('kwargs', [{'planner_id': 'RRT', 'range_': 0.0},
                                    {'planner_id': 'BITstar', 'range_': 0.3}])
def test_invalid_range(kwargs):
    with pytest.raises(InvalidParameterError, match='range'):
        OmplPlanner(**kwargs)


@pytest.mark.parametrize('seed', [0, -1, 2**32, 1.5])
def test_invalid_seed(problem, seed):
    with pytest.raises(InvalidParameterError, match='seed'):
        OmplPlanner('RRT').solve(problem, Termination(time_limit_s=0.1), seed=seed)


def test_fresh_process_seed_and_no_leaks_at_exit():
    """First seeded run in a process is clean; nanobind reports no leaked objects."""
    code = textwrap.dedent(f"""
        import numpy as np
        from hdrrt_ros.core.cost import MotionCost
        from hdrrt_ros.core.field import PotentialField
        from hdrrt_ros.robot.planar import PlanarArmScene
        from hdrrt_ros.core.planners.base import PlanningProblem, Termination
        from hdrrt_ros.core.planners.ompl_baselines import OmplPlanner
        from hdrrt_ros.core.space import ConfigurationSpace
        q_start, q_goal = np.array({Q_START.tolist()}), np.array({Q_GOAL.tolist()})
        scene = PlanarArmScene((1.0, 1.0), {OBSTACLES})
        cs = ConfigurationSpace([-np.pi, -np.pi], [np.pi, np.pi])
        field = PotentialField([np.linspace(q_start, q_goal, 20)], q_goal, scene)
        cost = MotionCost.with_straight_motion_weights(field, cs, q_start, q_goal)
        problem = PlanningProblem(cs.full_space(), cost, q_start, q_goal)
        planners = [OmplPlanner(name) for name in ('RRTConnect', 'BITstar')]
        results = [p.solve(problem, Termination(max_iterations=300), seed=7)
                   for p in planners]
        print('first:', results[0].message)
        print('second:', results[1].message)
    """)
    done = subprocess.run(
        [sys.executable, '-c', code], capture_output=True, text=True, timeout=120,
        check=False, env={**os.environ, 'PYTHONPATH': os.pathsep.join(sys.path)})
    assert done.returncode == 0, done.stderr
    first, second = done.stdout.splitlines()[-2:]
    assert 'already drawn' not in first
    assert 'already drawn' in second
    assert 'leaked' not in done.stdout + done.stderr

"""Tests of the planning pipeline: the validation table, plans on the assembly task, cancel."""

from __future__ import annotations

import dataclasses
import math
import threading
import time

import numpy as np
import pytest

from hdrrt_ros.core.human_timing import timing_metrics
from hdrrt_ros.core.timing import time_parameterize_checked
from hdrrt_ros.pipeline.error_codes import ErrorCode
from hdrrt_ros.core.errors import InvalidParameterError
from hdrrt_ros.pipeline.planning import (PLANNER_HDRRT_STAR, PlanningConfig, PlanningPipeline,
                                         PlanningSetupError, PlanRequest)


@pytest.fixture(scope='module')
def pipeline() -> PlanningPipeline:
    return PlanningPipeline()


@pytest.fixture(scope='module')
def colliding(pipeline) -> np.ndarray:
    """Return a configuration within the limits that collides (most random ones do)."""
    rng = np.random.default_rng(7)
    cs = pipeline.configuration_space
    q = rng.uniform(cs.lower, cs.upper, (50, cs.dim))
    return q[np.flatnonzero(~pipeline.scene.query(q).valid)[0]]


@pytest.fixture(scope='module')
def easy_goal(pipeline) -> np.ndarray:
    """Return sample 17 of the 62_23 approach (the task's demonstration), 0.28 rad on."""
    demo = next(t for t in pipeline.trials if t.name == '62_23_approach')
    return demo.q[17].copy()


def check_trajectory(times, positions, q_start, q_goal, pipeline, velocities=None):
    """Check a timed path independently of the code that made it."""
    times = np.asarray(times)
    positions = np.asarray(positions)
    assert times[0] == 0.0
    assert np.all(np.diff(times) > 0), 'times must increase strictly'
    np.testing.assert_allclose(positions[0], q_start, atol=1e-9)
    np.testing.assert_allclose(positions[-1], q_goal, atol=1e-9)
    cs = pipeline.configuration_space
    assert np.all(positions >= cs.lower) and np.all(positions <= cs.upper)
    # dense collision check: consecutive samples joined with joint steps <= 0.01 rad
    steps = np.ceil(np.abs(np.diff(positions, axis=0)).max(axis=1) / 0.01).astype(int)
    steps = np.maximum(steps, 1)
    dense = np.vstack([positions[i] + np.linspace(0, 1, s, endpoint=False)[:, None]
                       * (positions[i + 1] - positions[i]) for i, s in enumerate(steps)]
                      + [positions[-1:]])
    valid = pipeline.scene.query(dense).valid
    assert valid.all(), f'{(~valid).sum()} of {len(dense)} dense samples collide'
    if velocities is not None:
        velocities = np.asarray(velocities)
        np.testing.assert_allclose(velocities[[0, -1]], 0.0, atol=1e-9)
        assert np.all(np.abs(velocities) <= pipeline.limits.velocity * (1 + 1e-6))


def _request(pipeline, **overrides) -> PlanRequest:
    q_start, q_goal = pipeline.default_query()
    values = dict(q_start=q_start, q_goal=q_goal, planner_id='RRTConnect', time_limit_s=5.0)
    values.update(overrides)
    return PlanRequest(**values)


def _bad(q: np.ndarray, joint: int, value: float) -> np.ndarray:
    q = q.copy()
    q[joint] = value
    return q


# the table of the module docstring, row by row (input → code)
TABLE = [
    ('unknown planner', dict(planner_id='PRM'), ErrorCode.INVALID_GROUP_NAME),
    ('unknown space', dict(planning_space='B_3'), ErrorCode.INVALID_GROUP_NAME),
    ('zero budget', dict(time_limit_s=0.0), ErrorCode.INVALID_MOTION_PLAN),
    ('negative budget', dict(time_limit_s=-1.0), ErrorCode.INVALID_MOTION_PLAN),
    ('NaN budget', dict(time_limit_s=math.nan), ErrorCode.INVALID_MOTION_PLAN),
    ('huge budget', dict(time_limit_s=1e9), ErrorCode.INVALID_MOTION_PLAN),
    ('zero iterations', dict(max_iterations=0), ErrorCode.INVALID_MOTION_PLAN),
    ('velocity scaling > 1', dict(velocity_scaling=1.5), ErrorCode.INVALID_MOTION_PLAN),
    ('NaN acceleration scaling', dict(acceleration_scaling=math.nan),
     ErrorCode.INVALID_MOTION_PLAN),
    ('OMPL seed 0', dict(seed=0), ErrorCode.INVALID_MOTION_PLAN),
    ('negative seed', dict(seed=-5, planner_id=''), ErrorCode.INVALID_MOTION_PLAN),
    ('unknown timing', dict(timing='fast'), ErrorCode.INVALID_MOTION_PLAN),
    ('no start', dict(q_start=None), ErrorCode.START_STATE_INVALID),
    ('start of 11 joints', dict(q_start=np.zeros(11)), ErrorCode.INVALID_ROBOT_STATE),
    ('start with NaN', 'start_nan', ErrorCode.INVALID_ROBOT_STATE),
    ('start outside limits', 'start_outside', ErrorCode.START_STATE_INVALID),
    ('start in collision', 'start_collision', ErrorCode.START_STATE_IN_COLLISION),
    ('no goal', dict(q_goal=None), ErrorCode.INVALID_GOAL_CONSTRAINTS),
    ('goal with inf', 'goal_inf', ErrorCode.INVALID_ROBOT_STATE),
    ('goal outside limits', 'goal_outside', ErrorCode.GOAL_STATE_INVALID),
    ('goal in collision', 'goal_collision', ErrorCode.GOAL_IN_COLLISION),
    ('cancelled before', 'cancelled', ErrorCode.PREEMPTED),
]


@pytest.mark.parametrize('what, change, code', TABLE, ids=[row[0] for row in TABLE])
def test_validation_table(pipeline, colliding, what, change, code):
    q_start, q_goal = pipeline.default_query()
    if isinstance(change, dict):
        overrides = change
    else:
        cancel = threading.Event()
        cancel.set()
        overrides = {'start_nan': dict(q_start=_bad(q_start, 3, math.nan)),
                     'start_outside': dict(q_start=_bad(q_start, 0, 7.0)),
                     'start_collision': dict(q_start=colliding),
                     'goal_inf': dict(q_goal=_bad(q_goal, 11, math.inf)),
                     'goal_outside': dict(q_goal=_bad(q_goal, 5, -6.5)),
                     'goal_collision': dict(q_goal=colliding),
                     'cancelled': dict(cancel=cancel)}[change]
    outcome = pipeline.plan(_request(pipeline, **overrides))
    assert outcome.code is code, outcome.message
    assert outcome.trajectory is None and outcome.path is None
    assert outcome.message
    assert outcome.result is None or outcome.result.iterations == 0   # refused unplanned


def test_messages_name_what_was_wrong(pipeline, colliding):
    q_start, q_goal = pipeline.default_query()
    out = pipeline.plan(_request(pipeline, q_goal=_bad(q_goal, 5, -6.5)))
    assert 'left_wrist_3_joint' in out.message and 'limits' in out.message
    out = pipeline.plan(_request(pipeline, q_start=colliding))
    assert 'start state is in collision' in out.message
    out = pipeline.plan(_request(pipeline, time_limit_s=0.0))
    assert 'allowed planning time' in out.message and '300' in out.message
    out = pipeline.plan(_request(pipeline, q_start=None,
                                 start_missing_reason='no /joint_states received yet'))
    assert 'no /joint_states received yet' in out.message


def test_first_violated_row_wins(pipeline, colliding):
    out = pipeline.plan(_request(pipeline, planner_id='nope', q_goal=colliding,
                                 time_limit_s=-1.0))
    assert out.code is ErrorCode.INVALID_GROUP_NAME
    out = pipeline.plan(_request(pipeline, q_start=colliding, q_goal=colliding))
    assert out.code is ErrorCode.START_STATE_IN_COLLISION


def test_rrtconnect_plans_the_assembly_task(pipeline):
    q_start, q_goal = pipeline.default_query()
    out = pipeline.plan(_request(pipeline, seed=3, velocity_scaling=0.5))
    assert out.code is ErrorCode.SUCCESS, out.message
    assert out.seed == 3 and out.planner_id == 'RRTConnect' and out.planning_space == 'full'
    traj = out.trajectory
    check_trajectory(traj.times, traj.positions, q_start, q_goal, pipeline,
                     velocities=traj.velocities)
    assert np.all(np.abs(traj.velocities) <= 0.5 * pipeline.limits.velocity * (1 + 1e-6))
    m = out.metrics
    assert m.path_length == pytest.approx(np.linalg.norm(np.diff(out.path, axis=0),
                                                         axis=1).sum())
    assert m.path_length >= np.linalg.norm(q_goal - q_start) - 1e-9
    assert m.unit_cost == pytest.approx(m.path_cost / m.path_length)
    assert 0.0 <= m.human_likeness <= 1.0
    assert 0.0 <= m.local_likeness <= 1.0     # the Q_L model sits beside the cells
    assert m.iterations > 0 and m.tree_size > 0 and m.planning_time_s > 0
    assert math.isnan(m.tree_growing_success)          # OMPL: no extend step


def test_rrtconnect_in_the_synergy_subspace(pipeline):
    q_start, q_goal = pipeline.default_query()
    out = pipeline.plan(_request(pipeline, seed=5, planning_space='synergy'))
    assert out.planning_space == 'synergy'
    assert out.result.space == f'B_{pipeline.subspace.dim}'
    if out.code is ErrorCode.SUCCESS:
        check_trajectory(out.trajectory.times, out.trajectory.positions, q_start, q_goal,
                         pipeline)
    else:       # a valid answer too: documented codes only
        assert out.code in (ErrorCode.TIMED_OUT, ErrorCode.PLANNING_FAILED), out.message


def test_synergy_box_scale_widens_the_planned_box_only(pipeline, monkeypatch):
    q_start, q_goal = pipeline.default_query()
    base = pipeline.problem('synergy', q_start, q_goal).space
    sub = pipeline.subspace
    monkeypatch.setattr(pipeline, 'config',
                        dataclasses.replace(pipeline.config, synergy_box_scale=1.5))
    wide = pipeline.problem('synergy', q_start, q_goal).space
    centre, half = (sub.lower + sub.upper) / 2, (sub.upper - sub.lower) / 2
    ends = np.stack([sub.project(q_start), sub.project(q_goal)])
    np.testing.assert_allclose(wide.lower, np.minimum(centre - 1.5 * half, ends.min(axis=0)))
    np.testing.assert_allclose(wide.upper, np.maximum(centre + 1.5 * half, ends.max(axis=0)))
    assert np.all(wide.lower <= base.lower) and np.all(wide.upper >= base.upper)
    np.testing.assert_array_equal(wide.basis, base.basis)
    # C is not scaled; the subspace object of the pipeline (the cells' box) is unchanged
    np.testing.assert_array_equal(pipeline.problem('full', q_start, q_goal).space.lower,
                                  pipeline.task_region(q_start, q_goal).lower)
    np.testing.assert_array_equal(pipeline.subspace.lower, sub.lower)
    with pytest.raises(InvalidParameterError, match='synergy_box_scale'):
        PlanningConfig(synergy_box_scale=0.0)


def test_hdrrt_star_easy_query(pipeline, easy_goal):
    q_start, _ = pipeline.default_query()
    progress = []
    out = pipeline.plan(PlanRequest(q_goal=easy_goal, q_start=q_start, time_limit_s=20.0,
                                    stop_at_first_solution=True, seed=1,
                                    progress_callback=progress.append))
    assert out.code is ErrorCode.SUCCESS, out.message
    assert out.planner_id == PLANNER_HDRRT_STAR and out.seed == 1
    traj = out.trajectory
    check_trajectory(traj.times, traj.positions, q_start, easy_goal, pipeline,
                     velocities=traj.velocities)
    assert 0.0 < out.metrics.tree_growing_success <= 1.0
    assert out.metrics.time_to_first_solution_s <= out.metrics.planning_time_s
    assert progress and progress[-1].tree_size == out.metrics.tree_size
    assert progress[-1].best_cost == pytest.approx(out.metrics.path_cost)


def test_field_is_built_toward_the_requested_goal(pipeline, easy_goal):
    _, q_goal = pipeline.default_query()
    a = pipeline.potential_field(q_goal)
    assert pipeline.potential_field(q_goal.copy()) is a
    b = pipeline.potential_field(easy_goal)
    assert b is not a
    np.testing.assert_array_equal(b.q_goal, easy_goal)
    assert b.value(easy_goal) < b.value(q_goal)       # V_goal of Eq. (3) is 0 at q_goal


def test_budgets_map_to_timed_out_and_planning_failed(pipeline):
    out = pipeline.plan(_request(pipeline, planner_id='', max_iterations=2, seed=2))
    assert out.code is ErrorCode.PLANNING_FAILED, out.message
    assert out.metrics.iterations == 2
    out = pipeline.plan(_request(pipeline, planner_id='', time_limit_s=0.2, seed=2))
    assert out.code is ErrorCode.TIMED_OUT, out.message
    assert out.metrics.planning_time_s >= 0.2        # ran its budget (overrun: hdrrt_soak)


def test_cancel_stops_hdrrt_star_within_a_second(pipeline):
    cancel = threading.Event()
    progress = []
    timer = threading.Timer(0.8, cancel.set)
    timer.start()
    t0 = time.perf_counter()
    out = pipeline.plan(_request(pipeline, planner_id='', time_limit_s=60.0, seed=4,
                                 cancel=cancel, progress_callback=progress.append))
    stopped = time.perf_counter() - t0
    timer.cancel()
    assert out.code is ErrorCode.PREEMPTED, out.message
    assert stopped < 0.8 + 1.0
    assert progress[0].elapsed_s == pytest.approx(0.5, abs=0.3)   # the periodic report
    assert all(b.iterations >= a.iterations for a, b in zip(progress, progress[1:]))


def test_parameter_changes_and_reload(pipeline, easy_goal):
    a = pipeline.potential_field(easy_goal)
    params = dataclasses.replace(pipeline.field_params, goal_strength=0.2)
    old = pipeline.field_params
    try:
        pipeline.set_field_params(params)
        b = pipeline.potential_field(easy_goal)
        assert b is not a and b.params.goal_strength == 0.2
    finally:
        pipeline.set_field_params(old)
    summary = pipeline.reload_demonstrations()
    assert len(summary.trials) == 5 and summary.synergy_dimension == pipeline.subspace.dim
    assert summary.explained_variance >= 0.95
    assert pipeline.potential_field(easy_goal) is not a


def test_config_errors_name_the_field(tmp_path):
    with pytest.raises(InvalidParameterError, match='max_time_limit_s'):
        PlanningConfig(default_time_limit_s=100.0, max_time_limit_s=10.0)
    with pytest.raises(InvalidParameterError, match='default_space'):
        PlanningConfig(default_space='B_k')
    with pytest.raises(PlanningSetupError, match='scene_file'):
        PlanningPipeline(PlanningConfig(scene_file=str(tmp_path / 'missing.yaml')))
    with pytest.raises(PlanningSetupError, match='demonstrations'):
        PlanningPipeline(PlanningConfig(demonstrations=(str(tmp_path),)))


def test_queue_serves_in_order_refuses_busy_and_answers_bad_requests_at_once(pipeline):
    """One plan runs, max_queued_requests wait (FIFO), more are refused "busy"."""
    old = pipeline.config
    pipeline.config = dataclasses.replace(old, max_queued_requests=2)
    done: dict[str, tuple[float, object]] = {}
    t0 = time.perf_counter()
    cancel_waiting = threading.Event()

    def run(name: str, request: PlanRequest) -> None:
        out = pipeline.plan(request)
        done[name] = (time.perf_counter() - t0, out)

    requests = [('long', _request(pipeline, planner_id='', time_limit_s=1.0, seed=4)),
                ('second', _request(pipeline, seed=3)),
                ('cancelled', _request(pipeline, seed=3, cancel=cancel_waiting))]
    threads = []
    try:
        for name, request in requests:
            threads.append(threading.Thread(target=run, args=(name, request)))
            threads[-1].start()
            time.sleep(0.1)
        assert pipeline.queue_length == 3
        busy = pipeline.plan(_request(pipeline, seed=3))          # queue full
        bad = pipeline.plan(_request(pipeline, time_limit_s=-1.0))  # bad: answered at once
        # at once: before the running plan's end (an event; the times are hdrrt_probe's)
        answered_while_running = 'long' not in done
        cancel_waiting.set()
        for t in threads:
            t.join(timeout=30.0)
    finally:
        pipeline.config = old
    assert busy.code is ErrorCode.FAILURE and busy.message.startswith('busy:'), busy.message
    assert 'max_queued_requests=2' in busy.message
    assert bad.code is ErrorCode.INVALID_MOTION_PLAN and answered_while_running
    t_cancel, cancelled = done['cancelled']
    t_long, long_out = done['long']
    assert cancelled.code is ErrorCode.PREEMPTED and 'waiting' in cancelled.message
    assert t_cancel < t_long                                  # left the queue, long still ran
    t_second, second = done['second']
    # it ran its whole budget (anytime: SUCCESS if it found a path, else TIMED_OUT)
    assert long_out.code in (ErrorCode.SUCCESS, ErrorCode.TIMED_OUT), long_out.message
    assert second.code is ErrorCode.SUCCESS, second.message
    assert t_long < t_second                                  # served in arrival order
    assert long_out.metrics.planning_time_s >= 1.0
    assert pipeline.queue_length == 0 and pipeline.busy_refusals >= 1


@pytest.mark.parametrize('scaling, code', [(1e-6, ErrorCode.SUCCESS),
                                           (1e-12, ErrorCode.INVALID_MOTION_PLAN)])
def test_tiny_scaling_gets_a_bounded_trajectory_or_a_clear_refusal(pipeline, scaling, code):
    q_start, q_goal = pipeline.default_query()
    out = pipeline.plan(PlanRequest(q_goal=q_goal, q_start=q_start, planner_id='RRTConnect',
                                    time_limit_s=10.0, seed=3, velocity_scaling=scaling,
                                    acceleration_scaling=scaling))
    assert out.code is code, out.message
    if code is ErrorCode.SUCCESS:
        assert len(out.trajectory.times) == pipeline.config.max_trajectory_points
    else:
        assert out.trajectory is None
        assert 'max_velocity_scaling_factor' in out.message and 'int32' in out.message


def test_time_optimal_is_todays_toppra_bit_for_bit(pipeline):
    """timing='time_optimal' gives exactly what time_parameterize_checked gives the path."""
    out = pipeline.plan(_request(pipeline, seed=3, timing='time_optimal',
                                 velocity_scaling=0.8, acceleration_scaling=0.6))
    assert out.code is ErrorCode.SUCCESS, out.message
    cfg = pipeline.config
    direct = time_parameterize_checked(
        out.path, pipeline.limits, pipeline.scene, velocity_scaling=0.8,
        acceleration_scaling=0.6, sample_period=cfg.trajectory_sample_period,
        resolution=cfg.timing_resolution, max_rounds=cfg.timing_repair_rounds,
        space=pipeline.configuration_space, max_points=cfg.max_trajectory_points)
    traj = out.trajectory
    assert traj.timing == 'time_optimal' and out.metrics.timing == 'time_optimal'
    for key in ('times', 'positions', 'velocities', 'accelerations', 'waypoints'):
        np.testing.assert_array_equal(getattr(traj, key), getattr(direct, key), err_msg=key)
    assert traj.time_stretch == direct.time_stretch


def test_human_timing_is_the_default_and_holds_the_scaled_limits(pipeline):
    q_start, q_goal = pipeline.default_query()
    out = pipeline.plan(_request(pipeline, seed=3, velocity_scaling=0.7,
                                 acceleration_scaling=0.5))
    assert out.code is ErrorCode.SUCCESS, out.message
    traj = out.trajectory
    assert traj.timing == 'human' and out.metrics.timing == 'human', out.message
    check_trajectory(traj.times, traj.positions, q_start, q_goal, pipeline,
                     velocities=traj.velocities)
    v_max, a_max = 0.7 * pipeline.limits.velocity, 0.5 * pipeline.limits.acceleration
    dt = np.diff(traj.times)[:, None]
    assert np.all(np.abs(traj.velocities) <= v_max * (1 + 1e-9))
    assert np.all(np.abs(traj.accelerations) <= a_max * (1 + 1e-9))
    assert np.all(np.abs(np.diff(traj.positions, axis=0)) / dt <= v_max * (1 + 1e-9))
    assert np.all(np.abs(np.diff(traj.velocities, axis=0)) / dt <= a_max * (1 + 1e-9))
    assert out.metrics.trajectory_duration == traj.duration
    if traj.time_stretch > 1.0:     # a limit bound: the answer says so
        assert 'slowed down uniformly' in out.message
    m = timing_metrics(traj.times, traj.positions, traj.velocities, pipeline.timing_model)
    expected = pipeline.timing_model.profile(np.linspace(0.0, 1.0, 101))
    assert np.corrcoef(m.profile, expected)[0, 1] > 0.98     # the model's profile


def test_human_timing_needs_a_model(tmp_path):
    pipeline = PlanningPipeline(PlanningConfig(timing_model_file=''))
    out = pipeline.plan(_request(pipeline, seed=3))
    assert out.code is ErrorCode.INVALID_MOTION_PLAN
    assert 'timing_model_file' in out.message
    out = pipeline.plan(_request(pipeline, seed=3, timing='time_optimal'))
    assert out.code is ErrorCode.SUCCESS, out.message

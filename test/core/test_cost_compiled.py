"""The motion cost's compiled path against its Python path, on the assembly task.

The same MotionCost answers both ways (``compiled`` on and off): the same
validity, certification and costs (to 1e-12 relative; exp is numpy's own
loop, so they agree to the bit in practice), for random motions that are valid
and invalid, with and without known end points, in C and in B_k.
"""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.core import cost as cost_module
from hdrrt_ros.core.cost import MotionCost
from hdrrt_ros.core.field import PotentialField
from hdrrt_ros.core.space import ConfigurationSpace
from hdrrt_ros.robot.planar import PlanarArmScene
from hdrrt_ros.robot.primitives import kernel_available

pytestmark = pytest.mark.skipif(
    cost_module._motion is None or not kernel_available(),
    reason='the compiled motion path or the primitive kernel is not built')


@pytest.fixture(scope='module', params=['C', 'B_k'])
def task(request):
    """Return the planner's problem of the assembly task in C or B_k (primitive scene)."""
    from hdrrt_ros.tools.profile_planner import load_setup
    setup = load_setup(request.param)
    return request.param, setup.problem


def _random_motions(problem, rng, m: int) -> tuple[np.ndarray, np.ndarray]:
    """Motions of 0.02–1.5 rad in the planning space, lifted to C."""
    space = problem.space
    x0 = space.sample_uniform(rng, m)
    direction = rng.normal(size=x0.shape)
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    x1 = np.clip(x0 + rng.uniform(0.02, 1.5, size=(m, 1)) * direction, space.lower,
                 space.upper)
    return (np.ascontiguousarray(space.lift(x0)), np.ascontiguousarray(space.lift(x1)))


def _both(cost: MotionCost, fn):
    """Run fn() on the compiled and on the Python path; return both results."""
    cost.compiled = True
    try:
        compiled = fn()
        cost.compiled = False
        python = fn()
    finally:
        cost.compiled = True
    return compiled, python


def _assert_same_batch(a, b):
    np.testing.assert_array_equal(a.valid, b.valid)
    np.testing.assert_allclose(a.components, b.components, rtol=1e-12, atol=0.0)
    np.testing.assert_allclose(a.cost, b.cost, rtol=1e-12, atol=0.0)
    np.testing.assert_allclose(a.end_values, b.end_values, rtol=1e-12, atol=0.0)
    assert a.certified == b.certified
    if not a.certified:
        np.testing.assert_array_equal(a.points, b.points)
        np.testing.assert_array_equal(a.clearance, b.clearance)
        np.testing.assert_array_equal(a.offsets, b.offsets)
        np.testing.assert_array_equal(a.pieces, b.pieces)
        np.testing.assert_array_equal(a.step, b.step)
        np.testing.assert_array_equal(a.piece_bound, b.piece_bound)


def test_the_task_takes_the_compiled_path(task):
    _, problem = task
    assert problem.cost.backend == 'compiled'


@pytest.mark.parametrize('m', [1, 2, 5, 24])
@pytest.mark.parametrize('certify', [True, False])
def test_batches_agree(task, m, certify):
    name, problem = task
    cost = problem.cost
    rng = np.random.default_rng(7 + m + 100 * certify + (1000 if name == 'B_k' else 0))
    n_valid = n_invalid = 0
    for _ in range(12):
        q_from, q_to = _random_motions(problem, rng, m)
        a, b = _both(cost, lambda: cost.motions(q_from, q_to, certify=certify))
        _assert_same_batch(a, b)
        if not certify:
            # the deferred certification decides the same
            which = np.arange(m)
            ok_a = cost.certify(a, which)
            ok_b = cost.certify(b, which)
            np.testing.assert_array_equal(ok_a, ok_b)
            np.testing.assert_array_equal(a.valid, b.valid)
        n_valid += int(a.valid.sum())
        n_invalid += int((~a.valid).sum())
    # both kinds of motions were exercised
    assert n_valid > 0 and n_invalid > 0


def _valid_motions(problem, rng, m: int, shared_end: bool):
    """Return m motions whose ends are valid (one end shared by all with ``shared_end``)."""
    cost = problem.cost
    q_from, q_to = _random_motions(problem, rng, 40 * m)
    ok = cost.states_valid(q_from) & cost.states_valid(q_to)
    q_from, q_to = q_from[ok][:m], q_to[ok][:m]
    if shared_end:
        q_to = np.repeat(q_to[:1], len(q_to), axis=0)
    return np.ascontiguousarray(q_from), np.ascontiguousarray(q_to)


@pytest.mark.parametrize('m', [1, 6])
@pytest.mark.parametrize('shared_end', [True, False])
def test_known_ends_agree(task, m, shared_end):
    name, problem = task
    cost = problem.cost
    rng = np.random.default_rng(31 + m + 7 * shared_end + (1000 if name == 'B_k' else 0))
    for _ in range(6):
        q_from, q_to = _valid_motions(problem, rng, m, shared_end)
        assert len(q_from) == m
        known_from, _ = cost.evaluate_states(q_from)
        known_to, _ = cost.evaluate_states(q_to[:1] if shared_end else q_to)
        for certify in (True, False):
            a, b = _both(cost, lambda: cost.motions(q_from, q_to, certify=certify,
                                                    known_from=known_from,
                                                    known_to=known_to))
            _assert_same_batch(a, b)
        # known ends give what evaluating them here gives (the scene kernel's numbers
        # for a configuration may differ in the last bit with its place in a batch)
        c = cost.motions(q_from, q_to, certify=False)
        np.testing.assert_array_equal(a.valid, c.valid)
        np.testing.assert_allclose(a.components, c.components, rtol=1e-12, atol=0.0)
        np.testing.assert_allclose(a.clearance, c.clearance, rtol=1e-12, atol=1e-15)


def test_states_agree(task):
    name, problem = task
    cost = problem.cost
    rng = np.random.default_rng(5 if name == 'C' else 6)
    for m in (1, 3, 40):
        q, _ = _random_motions(problem, rng, m)
        (ea, va), (eb, vb) = _both(cost, lambda: cost.evaluate_states(q))
        np.testing.assert_array_equal(va, vb)
        assert (ea is None) == (eb is None)
        if ea is not None:
            np.testing.assert_allclose(ea.value, eb.value, rtol=1e-12, atol=0.0)
            np.testing.assert_array_equal(ea.valid, eb.valid)
            np.testing.assert_array_equal(ea.clearance, eb.clearance)
            np.testing.assert_array_equal(ea.group_clearance, eb.group_clearance)


def test_scene_points_are_counted(task):
    _, problem = task
    cost = problem.cost
    rng = np.random.default_rng(11)
    q_from, q_to = _random_motions(problem, rng, 4)
    before = cost.scene_points, cost.compiled_points
    cost.motions(q_from, q_to, certify=False)
    sent = cost.scene_points - before[0]
    assert sent == cost.compiled_points - before[1] > 0


def test_scenes_without_a_kernel_take_the_python_path():
    scene = PlanarArmScene([1.0, 0.8], [])
    space = ConfigurationSpace([-np.pi] * 2, [np.pi] * 2)
    field = PotentialField([np.array([[-2.0, 0.0], [2.0, 0.0]])], np.array([2.0, 0.0]), scene)
    cost = MotionCost(field, space, resolution=0.05)
    assert cost.backend == 'python'
    batch = cost.motions(np.zeros((2, 2)), np.ones((2, 2)))
    assert batch.valid.all()


def test_switching_off_gives_the_python_path(task):
    _, problem = task
    cost = problem.cost
    cost.compiled = False
    try:
        assert cost.backend == 'python'
    finally:
        cost.compiled = True
    assert cost.backend == 'compiled'


def test_uncertain_pieces_agree(task):
    """The subdivision of pieces their ends do not certify: same verdicts, same scene work."""
    name, problem = task
    cost = problem.cost
    rng = np.random.default_rng(17 if name == 'C' else 18)
    failed_total = certified_total = 0
    for _ in range(40):
        if failed_total and certified_total:
            break
        q_from, q_to = _random_motions(problem, rng, 30)
        batch = cost.motions(q_from, q_to, certify=False)
        which = np.flatnonzero(batch.valid & ~batch.easy)
        if not which.size:
            continue
        n_pieces = batch.pieces[which]
        first = n_pieces.cumsum() - n_pieces
        motion = np.arange(which.size).repeat(n_pieces)
        a = batch.offsets[which][motion] + (np.arange(motion.size) - first[motion])
        h = batch.step[which][motion]
        bound = batch.piece_bound[which][motion]
        points_before = cost.scene_points
        (fa, sa), (fb, sb) = _both(cost, lambda: (
            cost._uncertified(batch.points, batch.clearance, a, h, bound),
            cost.scene_points))
        np.testing.assert_array_equal(fa, fb)
        assert sa - points_before == sb - sa     # the same points sent to the scene
        failed_total += int(fa.sum())
        certified_total += int((~fa).sum())
    # pieces that the subdivision certified were checked (in B_k, failed ones too)
    assert certified_total > 0 and (failed_total > 0 or name == 'C')


def test_the_exact_backend_takes_the_python_path():
    from hdrrt_ros.tools.profile_planner import load_setup
    problem = load_setup('C', scene_backend='exact').problem
    assert problem.cost.backend == 'python'
    q = problem.q_start[None]
    evaluation, valid = problem.cost.evaluate_states(q)
    assert valid.all() and evaluation is not None

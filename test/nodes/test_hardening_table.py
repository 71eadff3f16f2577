"""The error-code table of docs/error_codes.md, row by row and as a property.

The table is parsed from the document; every row is reproduced through the
node's message conversion (:func:`request_from_msg`) and the planning
pipeline, the order of the rows is checked on every pair of defects, and a
hypothesis test (derandomised, bounded) sends hundreds of random valid and
invalid PlanPath requests and checks each answer against the table: the
expected code is that of the lowest-numbered row among the request's
defects. In process, no node: ``test_hardening_planner.py`` sends a smaller
random set through the real service.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
import re
import threading
import time
from types import SimpleNamespace

from hypothesis import given, HealthCheck, settings, strategies as st
import numpy as np
import pytest

from hdrrt_interfaces.srv import PlanPath

from sensor_msgs.msg import JointState

from hdrrt_ros.pipeline.error_codes import CodedError, ErrorCode
from hdrrt_ros.pipeline.planning import PlanningPipeline, PlanRequest
from hdrrt_ros.nodes.messages import MessageError
from hdrrt_ros.nodes.planner_node import PlannerNode, request_from_msg

REPO = Path(__file__).resolve().parents[2]
DOC = REPO / 'docs' / 'error_codes.md'
_ROW = re.compile(r'^\|\s*(\d+)\s*\|\s*`([a-z0-9-]+)`\s*\|(.*)\|\s*([A-Z_]+)\s*\|\s*(-?\d+)\s*\|$')


def parse_table(text: str) -> list[tuple[int, str, str, str, int]]:
    """Return the rows (number, case, description, code name, value) of the table."""
    rows = []
    for line in text.splitlines():
        m = _ROW.match(line.strip())
        if m:
            rows.append((int(m[1]), m[2], m[3].strip(), m[4], int(m[5])))
    return rows


ROWS = parse_table(DOC.read_text())
CODE = {case: ErrorCode[name] for _, case, _, name, _ in ROWS}
ORDER = {case: number for number, case, _, _, _ in ROWS}
#: The outcome rows: checked by planning, not by validation.
OUTCOMES = ('busy', 'cancelled', 'timed-out', 'planning-failed', 'timing-failed', 'success',
            'internal-error')


@pytest.fixture(scope='module')
def pipeline() -> PlanningPipeline:
    return PlanningPipeline()


@dataclasses.dataclass
class Pools:
    """Configurations of known status for building requests."""

    names: list
    q_start: np.ndarray
    q_goal: np.ndarray
    free: np.ndarray
    colliding: np.ndarray
    lower: np.ndarray
    upper: np.ndarray


@pytest.fixture(scope='module')
def pools(pipeline) -> Pools:
    rng = np.random.default_rng(6)
    cs = pipeline.configuration_space
    q_start, q_goal = pipeline.default_query()
    demos = np.vstack([t.q for t in pipeline.trials])
    free = np.vstack([q_start, q_goal, demos[rng.choice(len(demos), 40, replace=False)]])
    free = free[pipeline.scene.query(free).valid]
    samples = rng.uniform(cs.lower, cs.upper, (200, cs.dim))
    colliding = samples[~pipeline.scene.query(samples).valid][:40]
    assert len(free) >= 20 and len(colliding) >= 20
    return Pools(list(pipeline.joint_names), q_start, q_goal, free, colliding, cs.lower,
                 cs.upper)


def joint_state(names, q) -> JointState:
    return JointState(name=list(names), position=[float(x) for x in q])


def base_msg(p: Pools) -> PlanPath.Request:
    """Return a valid request: the task's start (joints reversed) and goal, RRTConnect."""
    request = PlanPath.Request()
    request.start = joint_state(p.names[::-1], p.q_start[::-1])
    request.goal = joint_state(p.names, p.q_goal)
    request.planner_id = 'RRTConnect'
    request.allowed_planning_time = 5.0
    request.seed = 3
    return request


def _state_defect(kind: str, p: Pools, q: np.ndarray, which: str) -> JointState:
    names = list(p.names)
    q = np.array(q, dtype=float)
    if kind == 'length-mismatch':
        return JointState(name=names, position=[float(x) for x in q[:-1]])
    if kind == 'duplicate-joint':
        return joint_state(names + [names[2]], np.append(q, q[2]))
    if kind == 'unknown-joint':
        names[4] = f'{which}_gripper_joint'
        return joint_state(names, q)
    if kind == 'missing-joint':
        return joint_state(names[:-1], q[:-1])
    if kind == 'not-finite':
        q[7] = math.nan if which == 'start' else -math.inf
        return joint_state(names, q)
    if kind == 'outside-limits':
        q[5] = p.upper[5] + 0.5
        return joint_state(names, q)
    if kind == 'in-collision':
        return joint_state(names, p.colliding[0])
    raise AssertionError(kind)


def _set(field: str, value):
    def change(msg, p):
        setattr(msg, field, value)
    return change


def _state(which: str, kind: str):
    def change(msg, p):
        q = p.q_start if which == 'start' else p.q_goal
        setattr(msg, which, JointState() if kind == 'empty'
                else _state_defect(kind, p, q, which))
    return change


def _oversize(kind: str):
    def change(msg, p):
        if kind == 'too-many-joints':       # the goal's names repeated past the bound
            n = 80_000
            msg.goal = JointState(name=(list(p.names) * (n // len(p.names) + 1))[:n],
                                  position=[0.0] * n)
        elif kind == 'name-too-long':       # on the start: checked after every count
            names = list(p.names)
            names[3] = 'x' * 1000
            msg.start = joint_state(names, p.q_start)
        else:
            msg.planner_id = 'RRT' * 1000
    return change


#: case -> (field the defect touches, how to make it from a valid request)
DEFECTS = {
    'request-too-many-joints': ('goal', _oversize('too-many-joints')),
    'request-name-too-long': ('start', _oversize('name-too-long')),
    'request-string-too-long': ('planner_id', _oversize('string-too-long')),
    **{f'{w}-{k}': (w, _state(w, k)) for w in ('start', 'goal')
       for k in ('length-mismatch', 'duplicate-joint', 'unknown-joint', 'missing-joint',
                 'not-finite', 'outside-limits', 'in-collision')},
    'no-start': ('start', _state('start', 'empty')),
    'no-goal': ('goal', _state('goal', 'empty')),
    'unknown-planner': ('planner_id', _set('planner_id', 'PRM')),
    'unknown-space': ('planning_space', _set('planning_space', 'B_3')),
    'budget-zero': ('budget', _set('allowed_planning_time', 0.0)),
    'budget-negative': ('budget', _set('allowed_planning_time', -2.0)),
    'budget-not-finite': ('budget', _set('allowed_planning_time', math.inf)),
    'budget-too-large': ('budget', _set('allowed_planning_time', 1e6)),
    'velocity-scaling': ('vs', _set('max_velocity_scaling_factor', 1.5)),
    'acceleration-scaling': ('as', _set('max_acceleration_scaling_factor', math.nan)),
    'seed-out-of-range': ('seed', _set('seed', 2 ** 32)),
}


def answer(pipeline: PlanningPipeline, msg) -> tuple[ErrorCode | None, str]:
    """Return (code, message) of conversion + validation; (None, '') for a valid request."""
    try:
        pipeline.validate(request_from_msg(msg, pipeline.joint_names, None))
    except (MessageError, CodedError) as err:
        return err.code, str(err)
    return None, ''


def test_the_document_lists_every_case_once_with_moveit_values():
    assert [r[0] for r in ROWS] == list(range(1, len(ROWS) + 1))
    cases = [r[1] for r in ROWS]
    assert len(set(cases)) == len(cases)
    assert set(cases) == set(DEFECTS) | {'iterations-zero'} | set(OUTCOMES)
    for _, case, _, name, value in ROWS:
        assert int(ErrorCode[name]) == value, case
    # the request module's docstring table has the same codes
    from hdrrt_ros.pipeline import requests
    for name in {r[3] for r in ROWS} - {'FAILURE'}:
        assert name in requests.__doc__, name


@pytest.mark.parametrize('case', sorted(DEFECTS, key=ORDER.get))
def test_each_row_gets_its_code_and_says_what_was_expected(pipeline, pools, case):
    msg = base_msg(pools)
    DEFECTS[case][1](msg, pools)
    code, text = answer(pipeline, msg)
    assert code is CODE[case], text
    try:
        request = request_from_msg(msg, pipeline.joint_names, None)
    except CodedError:
        request = None                      # rows 1-13: refused before the pipeline
    if request is not None:                 # plan() answers the same, without planning
        outcome = pipeline.plan(request)
        assert outcome.code is CODE[case] and outcome.path is None
    assert text
    # messages name the offending field or joint and what was expected (or the pairs)
    assert any(w in text for w in ('expected', 'must', 'give', 'collision', 'limits')), text


def test_iterations_row_of_the_core_api(pipeline, pools):
    out = pipeline.plan(PlanRequest(q_goal=pools.q_goal, q_start=pools.q_start,
                                    max_iterations=0, planner_id='RRTConnect'))
    assert out.code is CODE['iterations-zero'] and 'max_iterations' in out.message


def test_rows_are_checked_in_the_order_of_the_table(pipeline, pools):
    cases = sorted(DEFECTS, key=ORDER.get)
    checked = 0
    for i, first in enumerate(cases):
        for second in cases[i + 1:]:
            if DEFECTS[first][0] == DEFECTS[second][0]:
                continue             # the same field cannot hold both defects
            msg = base_msg(pools)
            DEFECTS[second][1](msg, pools)
            DEFECTS[first][1](msg, pools)
            code, text = answer(pipeline, msg)
            assert code is CODE[first], f'{first} + {second}: {code!r} {text}'
            checked += 1
    assert checked > 150


def test_outcome_rows(pipeline, pools):
    base = dict(q_start=pools.q_start, q_goal=pools.q_goal)
    # success, timed out, planning failed, cancelled
    out = pipeline.plan(PlanRequest(planner_id='RRTConnect', time_limit_s=5.0, seed=3, **base))
    assert out.code is CODE['success'], out.message
    out = pipeline.plan(PlanRequest(time_limit_s=0.2, seed=2, **base))
    assert out.code is CODE['timed-out'], out.message
    out = pipeline.plan(PlanRequest(time_limit_s=5.0, max_iterations=2, seed=2, **base))
    assert out.code is CODE['planning-failed'], out.message
    cancel = threading.Event()
    cancel.set()
    out = pipeline.plan(PlanRequest(cancel=cancel, **base))
    assert out.code is CODE['cancelled'], out.message
    # busy: one plan running, no room to wait
    old = pipeline.config
    stop = threading.Event()
    runner = threading.Thread(target=pipeline.plan, args=(PlanRequest(
        time_limit_s=30.0, seed=2, cancel=stop, **base),))
    try:
        pipeline.config = dataclasses.replace(old, max_queued_requests=0)
        runner.start()
        deadline = time.monotonic() + 10.0
        while pipeline.queue_length == 0 and time.monotonic() < deadline:
            time.sleep(0.01)
        out = pipeline.plan(PlanRequest(planner_id='RRTConnect', **base))
        assert out.code is CODE['busy'] and out.message.startswith('busy:'), out.message
    finally:
        stop.set()
        runner.join(timeout=10.0)
        pipeline.config = old
    # timing failed: without repair rounds about one RRTConnect path in six collides once
    # time-parameterised by TOPP-RA (raw OMPL paths, seeds are not reproducible within a
    # process); human timing re-checks its blended curve and falls back to fewer blends
    pipeline.config = dataclasses.replace(old, timing_repair_rounds=0)
    try:
        codes = []
        for seed in range(1, 41):
            out = pipeline.plan(PlanRequest(planner_id='RRTConnect', seed=seed,
                                            time_limit_s=5.0, timing='time_optimal', **base))
            codes.append(out.code)
            if out.code is not ErrorCode.SUCCESS:
                break
    finally:
        pipeline.config = old
    assert codes[-1] is CODE['timing-failed'], out.message
    assert 'time parameterisation failed' in out.message
    assert set(codes[:-1]) <= {ErrorCode.SUCCESS}


def test_internal_error_row():
    """A bug inside the node is answered FAILURE naming it (the node keeps serving)."""
    warnings = []
    logger = SimpleNamespace(warning=warnings.append, error=warnings.append)

    def broken(request):
        raise ZeroDivisionError('division by zero')

    stand_in = SimpleNamespace(_core_request=broken, get_logger=lambda: logger)
    outcome, message = PlannerNode._plan_safely(stand_in, PlanPath.Request())
    assert outcome.code is CODE['internal-error'] and message is None
    assert 'ZeroDivisionError' in outcome.message and warnings


# -- property-based: random requests against the table --------------------------------------

_STATE_KINDS = ('valid', 'empty', 'length-mismatch', 'duplicate-joint', 'unknown-joint',
                'missing-joint', 'not-finite', 'outside-limits', 'in-collision')
_PRINTABLE = st.characters(min_codepoint=32, max_codepoint=126)
_VALID_PLANNERS = ('', 'HDRRTstar', 'RRT', 'RRTConnect', 'RRTstar', 'InformedRRTstar',
                   'BITstar')


_FIELDS = ('start', 'goal', 'planner', 'space', 'budget', 'vs', 'as', 'seed')


@st.composite
def random_state(draw, p: Pools, which: str, bad: bool):
    """Draw (JointState, defect case or None) with random joints, values and order."""
    kind = draw(st.sampled_from(_STATE_KINDS[1:])) if bad else 'valid'
    if kind == 'empty':
        return JointState(), f'no-{which}'
    n = len(p.names)
    if kind == 'in-collision':
        q = p.colliding[draw(st.integers(0, len(p.colliding) - 1))].copy()
    else:
        q = p.free[draw(st.integers(0, len(p.free) - 1))].copy()
    names = list(p.names)
    j = draw(st.integers(0, n - 1))
    if kind == 'outside-limits':
        excess = draw(st.floats(1e-6, 100.0))
        q[j] = p.upper[j] + excess if draw(st.booleans()) else p.lower[j] - excess
    elif kind == 'not-finite':
        q[j] = draw(st.sampled_from([math.nan, math.inf, -math.inf]))
    order = draw(st.permutations(range(n)))
    names = [names[i] for i in order]
    values = [float(q[i]) for i in order]
    if kind == 'duplicate-joint':
        k = draw(st.integers(0, n - 1))
        names.append(names[k])
        values.append(values[k])
    elif kind == 'unknown-joint':
        names[j] = draw(st.sampled_from(['', 'left_gripper_joint', 'LEFT_ELBOW_JOINT',
                                         f'{names[j]} ', 'torso_joint']))
    elif kind == 'missing-joint':
        del names[j], values[j]
    elif kind == 'length-mismatch':
        if draw(st.booleans()):
            values.append(0.0)
        else:
            del values[j]
    case = None if kind == 'valid' else f'{which}-{kind}'
    return JointState(name=names, position=values), case


@st.composite
def random_request(draw, p: Pools, *, planners=_VALID_PLANNERS, max_budget: float = 300.0):
    """Draw a PlanPath request with 0-3 defective fields and the table cases it violates.

    Valid fields get valid random values (``planners``, budgets up to
    ``max_budget``), defective ones a random defect of their rows.
    """
    bad = draw(st.sets(st.sampled_from(_FIELDS), max_size=3))
    cases = []
    msg = PlanPath.Request()
    msg.start, case = draw(random_state(p, 'start', 'start' in bad))
    cases.append(case)
    msg.goal, case = draw(random_state(p, 'goal', 'goal' in bad))
    cases.append(case)
    if 'planner' in bad:
        planner = draw(st.one_of(st.sampled_from(['PRM', 'rrtconnect', 'RRT*', ' RRT']),
                                 st.text(_PRINTABLE, max_size=8)))
    else:
        planner = draw(st.sampled_from(planners))
    msg.planner_id = planner
    if planner not in _VALID_PLANNERS:
        cases.append('unknown-planner')
    space = draw(st.text(_PRINTABLE, max_size=6) if 'space' in bad
                 else st.sampled_from(['', 'full', 'synergy']))
    msg.planning_space = space
    if space not in ('', 'full', 'synergy'):
        cases.append('unknown-space')
    budget = draw(st.one_of(st.just(0.0), st.floats(-1e9, -1e-9),
                            st.sampled_from([math.nan, math.inf, -math.inf]),
                            st.floats(300.0, 1e12, exclude_min=True))
                  if 'budget' in bad else st.floats(0.01, max_budget))
    msg.allowed_planning_time = budget
    if budget == 0.0:
        cases.append('budget-zero')
    elif budget < 0 and math.isfinite(budget):
        cases.append('budget-negative')
    elif not math.isfinite(budget):
        cases.append('budget-not-finite')
    elif budget > 300.0:
        cases.append('budget-too-large')
    for key, field, case in (('vs', 'max_velocity_scaling_factor', 'velocity-scaling'),
                             ('as', 'max_acceleration_scaling_factor',
                              'acceleration-scaling')):
        value = draw(st.one_of(st.floats(1.0, 1e6, exclude_min=True),
                               st.floats(-1e6, 0.0, exclude_max=True), st.just(math.nan))
                     if key in bad else st.floats(0.0, 1.0))
        setattr(msg, field, value)
        if not 0.0 <= value <= 1.0:
            cases.append(case)
    seed = draw(st.sampled_from([0, 2 ** 32, 2 ** 63 - 1]) if 'seed' in bad
                else st.one_of(st.integers(-2 ** 63, -1), st.integers(1, 2 ** 32 - 1)))
    msg.seed = seed
    ompl = planner in _VALID_PLANNERS and planner not in ('', 'HDRRTstar')
    if ompl and (seed == 0 or seed > 2 ** 32 - 1):
        cases.append('seed-out-of-range')
    return msg, [c for c in cases if c is not None]


def expected_code(cases: list[str]) -> ErrorCode | None:
    """Return the code of the first table row among ``cases`` (None: a valid request)."""
    return CODE[min(cases, key=ORDER.get)] if cases else None


@pytest.fixture(scope='module')
def tally():
    counts: dict[str, int] = {}
    yield counts
    print(f'random requests by defect: {dict(sorted(counts.items()))}')


@settings(derandomize=True, max_examples=400, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(data=st.data())
def test_random_requests_get_the_code_of_the_table(pipeline, pools, tally, data):
    msg, cases = data.draw(random_request(pools))
    expected = expected_code(cases)
    code, text = answer(pipeline, msg)
    for key in cases or ['valid']:
        tally[key] = tally.get(key, 0) + 1
    assert code is expected, f'{cases}: got {code!r}: {text}'
    if code is not None:
        assert text, cases

"""Size bounds of plan requests: the first rows of docs/error_codes.md, before any parsing."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from hdrrt_ros.pipeline.config import PlanningConfig
from hdrrt_ros.pipeline.error_codes import CodedError, ErrorCode
from hdrrt_ros.pipeline.requests import check_request_size

NAMES = [f'left_joint_{i}' for i in range(6)] + [f'right_joint_{i}' for i in range(6)]


def state(names=NAMES, position=None, velocity=(), effort=(), frame_id=''):
    return SimpleNamespace(name=list(names),
                           position=[0.0] * len(names) if position is None else position,
                           velocity=list(velocity), effort=list(effort),
                           header=SimpleNamespace(frame_id=frame_id))


def check(start=None, goal=None, planner_id='RRTConnect', planning_space='',
          config=PlanningConfig()):
    check_request_size({'start': start or state(), 'goal': goal or state()},
                       {'planner_id': planner_id, 'planning_space': planning_space}, config)


def test_a_request_within_the_bounds_passes():
    check()
    check(goal=state(names=[], position=[]))


@pytest.mark.parametrize('field', ['name', 'position', 'velocity', 'effort'])
def test_too_many_joint_entries_are_refused_naming_the_parameter(field):
    n = PlanningConfig().max_request_joints + 1
    kwargs = {'name': dict(names=['x'] * n), 'position': dict(position=[0.0] * n),
              'velocity': dict(velocity=[0.0] * n), 'effort': dict(effort=[0.0] * n)}[field]
    with pytest.raises(CodedError) as err:
        check(goal=state(**kwargs))
    assert err.value.code is ErrorCode.INVALID_ROBOT_STATE
    assert f'{n} joint {field}s' in str(err.value) and 'max_request_joints' in str(err.value)


def test_counts_come_before_name_lengths_and_strings():
    long_name = 'x' * 1000
    with pytest.raises(CodedError) as err:
        check(start=state(names=[long_name] + NAMES[1:]), goal=state(names=['x'] * 100),
              planner_id='y' * 1000)
    assert 'joint names' in str(err.value) and 'goal' in str(err.value)
    with pytest.raises(CodedError) as err:
        check(start=state(names=[long_name] + NAMES[1:]), planner_id='y' * 1000)
    assert err.value.code is ErrorCode.INVALID_ROBOT_STATE and 'joint name 0' in str(err.value)


@pytest.mark.parametrize('where', ['planner_id', 'planning_space', 'frame_id'])
def test_long_strings_are_refused_with_invalid_group_name(where):
    config = PlanningConfig(max_string_length=16)
    text = 'z' * 17
    if where == 'frame_id':
        with pytest.raises(CodedError) as err:
            check(start=state(frame_id=text), config=config)
        assert 'start.header.frame_id' in str(err.value)
    else:
        with pytest.raises(CodedError) as err:
            check(config=config, **{where: text})
        assert where in str(err.value)
    assert err.value.code is ErrorCode.INVALID_GROUP_NAME
    assert 'max_string_length' in str(err.value)

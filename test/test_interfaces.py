"""Tests of the hdrrt_interfaces package: constants, field layout, serialisation.

The generated Python modules exist only in the colcon install space, so these
tests need the environment of ``colcon test`` (``make test``). Run outside colcon
without the install space on the path (plain pytest from the source tree), they
are skipped with that reason; under colcon a failing import is a failure.
"""

from __future__ import annotations

import math

import numpy as np

from hdrrt_interfaces.action import PlanPath as PlanPathAction
from hdrrt_interfaces.msg import HumanLikeness, MoveItErrorCodes, PlanningMetrics
from hdrrt_interfaces.srv import EvaluatePath, PlanPath

from builtin_interfaces.msg import Duration, Time
from rclpy.serialization import deserialize_message, serialize_message
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

#: moveit_msgs/msg/MoveItErrorCodes.msg as in moveit/moveit_msgs (ROS 2 branch): name -> value.
MOVEIT_ERROR_CODES = {
    'SUCCESS': 1, 'UNDEFINED': 0, 'FAILURE': 99999,
    'PLANNING_FAILED': -1, 'INVALID_MOTION_PLAN': -2,
    'MOTION_PLAN_INVALIDATED_BY_ENVIRONMENT_CHANGE': -3, 'CONTROL_FAILED': -4,
    'UNABLE_TO_AQUIRE_SENSOR_DATA': -5, 'TIMED_OUT': -6, 'PREEMPTED': -7,
    'START_STATE_IN_COLLISION': -10, 'START_STATE_VIOLATES_PATH_CONSTRAINTS': -11,
    'START_STATE_INVALID': -26,
    'GOAL_IN_COLLISION': -12, 'GOAL_VIOLATES_PATH_CONSTRAINTS': -13,
    'GOAL_CONSTRAINTS_VIOLATED': -14, 'GOAL_STATE_INVALID': -27, 'UNRECOGNIZED_GOAL_TYPE': -28,
    'INVALID_GROUP_NAME': -15, 'INVALID_GOAL_CONSTRAINTS': -16, 'INVALID_ROBOT_STATE': -17,
    'INVALID_LINK_NAME': -18, 'INVALID_OBJECT_NAME': -19,
    'FRAME_TRANSFORM_FAILURE': -21, 'COLLISION_CHECKING_UNAVAILABLE': -22,
    'ROBOT_STATE_STALE': -23, 'SENSOR_INFO_STALE': -24, 'COMMUNICATION_FAILURE': -25,
    'CRASH': -29, 'ABORT': -30,
    'NO_IK_SOLUTION': -31,
}

JOINTS = [f'{side}_{j}_joint' for side in ('left', 'right') for j in (
    'shoulder_pan', 'shoulder_lift', 'elbow', 'wrist_1', 'wrist_2', 'wrist_3')]


def constants(cls) -> dict:
    """Return the integer/string constants a generated message class defines."""
    return {k: v for k, v in vars(cls).items()
            if k.isupper() and not k.startswith('_') and isinstance(v, (int, str))}


def round_trip(msg):
    """Serialise a message to CDR and back."""
    data = serialize_message(msg)
    assert isinstance(data, bytes) and len(data) > 0
    return deserialize_message(data, type(msg))


def joint_state(rng, names=JOINTS) -> JointState:
    """Return a JointState with random positions."""
    return JointState(name=list(names), position=rng.uniform(-3.0, 3.0, len(names)).tolist())


def trajectory(rng, n_points=5) -> JointTrajectory:
    """Return a small JointTrajectory with positions, velocities and times."""
    traj = JointTrajectory(joint_names=list(JOINTS))
    traj.header.stamp = Time(sec=12, nanosec=345)
    traj.header.frame_id = 'world'
    for i in range(n_points):
        traj.points.append(JointTrajectoryPoint(
            positions=rng.uniform(-3.0, 3.0, len(JOINTS)).tolist(),
            velocities=rng.uniform(-1.0, 1.0, len(JOINTS)).tolist(),
            time_from_start=Duration(sec=i, nanosec=250_000_000)))
    return traj


def test_error_codes_are_moveits():
    """Every MoveIt error code has MoveIt's name and value, and there is no other."""
    assert constants(MoveItErrorCodes) == MOVEIT_ERROR_CODES
    assert MoveItErrorCodes().val == 0
    assert list(MoveItErrorCodes.get_fields_and_field_types()) == ['val']


def test_core_error_codes_equal_the_message():
    """The ROS-free core answers with the same names and values as the message."""
    from hdrrt_ros.pipeline.error_codes import ErrorCode
    assert {c.name: int(c) for c in ErrorCode} == MOVEIT_ERROR_CODES


def test_plan_path_constants():
    """Planner ids match the OMPL baselines' names; the spaces have distinct names."""
    from hdrrt_ros.core.planners.ompl_baselines import PLANNER_IDS
    req = constants(PlanPath.Request)
    planners = {v for k, v in req.items() if k.startswith('PLANNER_')}
    assert planners == set(PLANNER_IDS) | {'HDRRTstar'}
    assert (req['SPACE_FULL'], req['SPACE_SYNERGY']) == ('full', 'synergy')
    assert constants(PlanPathAction.Goal) == req


def test_action_mirrors_service():
    """The action's goal is the service request and its result the service response."""
    assert (PlanPathAction.Goal.get_fields_and_field_types()
            == PlanPath.Request.get_fields_and_field_types())
    assert (PlanPathAction.Result.get_fields_and_field_types()
            == PlanPath.Response.get_fields_and_field_types())
    assert PlanPathAction.Feedback.get_fields_and_field_types() == {
        'iterations': 'uint64', 'best_cost': 'double', 'elapsed_time': 'double',
        'time_to_first_solution': 'double', 'tree_size': 'uint64'}


def test_plan_path_round_trip():
    """A full request and response survive CDR serialisation unchanged (NaNs included)."""
    rng = np.random.default_rng(4)
    req = PlanPath.Request(
        start=JointState(), goal=joint_state(rng), planner_id='RRTConnect',
        planning_space=PlanPath.Request.SPACE_SYNERGY, allowed_planning_time=2.5,
        stop_at_first_solution=True, max_velocity_scaling_factor=0.5,
        max_acceleration_scaling_factor=0.25, seed=-1)
    back = round_trip(req)
    assert back == req
    assert back.start.name == [] and back.goal.name == JOINTS

    metrics = PlanningMetrics(
        planning_time=2.5, time_to_first_solution=float('nan'), iterations=2**40,
        tree_size=1234, tree_growing_success=float('nan'), path_length=3.25,
        joint_movement=7.5, path_cost=1.75, unit_cost=0.5, human_likeness=float('nan'),
        local_likeness=0.25)
    res = PlanPath.Response(
        error_code=MoveItErrorCodes(val=MoveItErrorCodes.TIMED_OUT), message='no path in 2.5 s',
        trajectory=trajectory(rng), metrics=metrics, seed=987654321)
    back = round_trip(res)
    assert back.error_code.val == -6 and back.message == res.message and back.seed == 987654321
    assert back.trajectory == res.trajectory
    for name in ('time_to_first_solution', 'tree_growing_success', 'human_likeness'):
        assert math.isnan(getattr(back.metrics, name)), name
    for name in ('planning_time', 'iterations', 'tree_size', 'path_length', 'joint_movement',
                 'path_cost', 'unit_cost', 'local_likeness'):
        assert getattr(back.metrics, name) == getattr(metrics, name), name

    goal = PlanPathAction.Goal(**{k: getattr(req, k) for k in req.get_fields_and_field_types()})
    assert round_trip(goal) == goal
    feedback = PlanPathAction.Feedback(iterations=10, best_cost=float('nan'), elapsed_time=0.5,
                                       time_to_first_solution=float('nan'), tree_size=11)
    back = round_trip(feedback)
    assert (back.iterations, back.tree_size, back.elapsed_time) == (10, 11, 0.5)
    assert math.isnan(back.best_cost) and math.isnan(back.time_to_first_solution)


def test_evaluate_path_and_human_likeness_round_trip():
    """Round-trip EvaluatePath and HumanLikeness with the per-segment misalignment intact."""
    rng = np.random.default_rng(5)
    eta = rng.uniform(0.0, 1.0, 17)
    req = EvaluatePath.Request(trajectory=trajectory(rng, 8))
    assert round_trip(req) == req
    res = EvaluatePath.Response(
        human_likeness=0.75, misalignment=eta.tolist(), outside_fraction=0.125, path_length=4.5,
        local_likeness=0.5, local_likeness_segments=eta[::-1].tolist(),
        error_code=MoveItErrorCodes(val=MoveItErrorCodes.SUCCESS), message='ok')
    back = round_trip(res)
    assert back == res
    assert np.array_equal(np.asarray(back.misalignment), eta)

    msg = HumanLikeness(source_topic='/planner/planned_trajectory',
                        trajectory_stamp=Time(sec=12, nanosec=345), human_likeness=0.75,
                        misalignment=eta.tolist(), path_length=4.5, outside_fraction=0.0,
                        local_likeness=float('nan'), local_likeness_segments=[])
    msg.header.stamp = Time(sec=13)
    msg.header.frame_id = 'world'
    back = round_trip(msg)
    assert back.misalignment == msg.misalignment and math.isnan(back.local_likeness)
    assert len(back.local_likeness_segments) == 0

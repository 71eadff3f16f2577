"""MoveIt's error codes (moveit_msgs/MoveItErrorCodes) for answers of the ROS-free core.

The planner and evaluator services answer with these values, as MoveIt's
move_group does, so that ROS users and tools read them the way they already
know. The numbers equal those of ``hdrrt_interfaces/msg/MoveItErrorCodes``
(a copy of moveit_msgs' message, which has no wheel here); a test checks both
agree.
"""

from __future__ import annotations

import enum

from ..core.errors import HdrrtError

__all__ = ['ErrorCode', 'CodedError']


class ErrorCode(enum.IntEnum):
    """moveit_msgs/MoveItErrorCodes values and names (MoveIt's spelling kept)."""

    SUCCESS = 1
    UNDEFINED = 0
    FAILURE = 99999
    PLANNING_FAILED = -1
    INVALID_MOTION_PLAN = -2
    MOTION_PLAN_INVALIDATED_BY_ENVIRONMENT_CHANGE = -3
    CONTROL_FAILED = -4
    UNABLE_TO_AQUIRE_SENSOR_DATA = -5
    TIMED_OUT = -6
    PREEMPTED = -7
    START_STATE_IN_COLLISION = -10
    START_STATE_VIOLATES_PATH_CONSTRAINTS = -11
    START_STATE_INVALID = -26
    GOAL_IN_COLLISION = -12
    GOAL_VIOLATES_PATH_CONSTRAINTS = -13
    GOAL_CONSTRAINTS_VIOLATED = -14
    GOAL_STATE_INVALID = -27
    UNRECOGNIZED_GOAL_TYPE = -28
    INVALID_GROUP_NAME = -15
    INVALID_GOAL_CONSTRAINTS = -16
    INVALID_ROBOT_STATE = -17
    INVALID_LINK_NAME = -18
    INVALID_OBJECT_NAME = -19
    FRAME_TRANSFORM_FAILURE = -21
    COLLISION_CHECKING_UNAVAILABLE = -22
    ROBOT_STATE_STALE = -23
    SENSOR_INFO_STALE = -24
    COMMUNICATION_FAILURE = -25
    CRASH = -29
    ABORT = -30
    NO_IK_SOLUTION = -31


class CodedError(HdrrtError, ValueError):
    """A request the core refuses, with the error code its answer carries.

    Parameters
    ----------
    code : ErrorCode
        The code of the answer (e.g. ``INVALID_ROBOT_STATE`` for unknown joint
        names, ``GOAL_IN_COLLISION``).
    message : str
        What was wrong and what was expected.
    """

    def __init__(self, code: ErrorCode, message: str) -> None:
        super().__init__(message)
        self.code = ErrorCode(code)

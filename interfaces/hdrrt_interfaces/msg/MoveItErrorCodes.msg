# Result code of a planning or evaluation request, with the names and values of
# moveit_msgs/msg/MoveItErrorCodes (moveit/moveit_msgs, msg/MoveItErrorCodes.msg).
# moveit_msgs has no PyPI wheel, so hdrrt_interfaces carries this copy: a client
# that knows MoveIt's codes reads ours unchanged. Only `val` is copied; the
# human-readable text travels in the `message` field of each response.

# The code: one of the constants below.
int32 val

# overall behavior
# The request was served as asked.
int32 SUCCESS=1
# No code was set.
int32 UNDEFINED=0
# Failure without a more specific code.
int32 FAILURE=99999

# The planner found no path within the allowed time.
int32 PLANNING_FAILED=-1
# A path was found but failed a check after planning (e.g. time parameterisation).
int32 INVALID_MOTION_PLAN=-2
# The scene changed so that the plan is no longer valid.
int32 MOTION_PLAN_INVALIDATED_BY_ENVIRONMENT_CHANGE=-3
# Execution by a controller failed.
int32 CONTROL_FAILED=-4
# Sensor data needed by the request could not be had. (MoveIt's spelling.)
int32 UNABLE_TO_AQUIRE_SENSOR_DATA=-5
# The time budget ran out.
int32 TIMED_OUT=-6
# The request was cancelled or preempted.
int32 PREEMPTED=-7

# planning & kinematics request errors
# The start state is in collision.
int32 START_STATE_IN_COLLISION=-10
# The start state violates the path constraints.
int32 START_STATE_VIOLATES_PATH_CONSTRAINTS=-11
# The start state is invalid (e.g. missing, or outside the joint limits).
int32 START_STATE_INVALID=-26

# The goal state is in collision.
int32 GOAL_IN_COLLISION=-12
# The goal violates the path constraints.
int32 GOAL_VIOLATES_PATH_CONSTRAINTS=-13
# The goal constraints were violated.
int32 GOAL_CONSTRAINTS_VIOLATED=-14
# The goal state is invalid (e.g. outside the joint limits).
int32 GOAL_STATE_INVALID=-27
# The kind of goal is not recognised.
int32 UNRECOGNIZED_GOAL_TYPE=-28

# The planning group (here: the planning space or planner id) is unknown.
int32 INVALID_GROUP_NAME=-15
# The goal constraints are malformed.
int32 INVALID_GOAL_CONSTRAINTS=-16
# A robot state is malformed (e.g. unknown joint names, wrong sizes).
int32 INVALID_ROBOT_STATE=-17
# A link name is unknown.
int32 INVALID_LINK_NAME=-18
# An object name is unknown.
int32 INVALID_OBJECT_NAME=-19

# system errors
# A frame transform failed.
int32 FRAME_TRANSFORM_FAILURE=-21
# Collision checking is not available.
int32 COLLISION_CHECKING_UNAVAILABLE=-22
# The robot state is too old.
int32 ROBOT_STATE_STALE=-23
# Sensor information is too old.
int32 SENSOR_INFO_STALE=-24
# Communication with another component failed.
int32 COMMUNICATION_FAILURE=-25
# A component crashed.
int32 CRASH=-29
# The request was aborted.
int32 ABORT=-30

# kinematics errors
# No inverse kinematics solution was found.
int32 NO_IK_SOLUTION=-31

# Joint velocity and acceleration limits of the dual-UR5 robot, in MoveIt's
# joint_limits.yaml convention (joint_limits: <joint>: has_velocity_limits,
# max_velocity [rad/s], has_acceleration_limits, max_acceleration [rad/s^2]).
# Read by hdrrt_ros.core.timing.load_joint_limits for the time
# parameterisation of planned paths (TOPP-RA, toppra); the planner's velocity
# and acceleration scaling factors multiply these numbers.
#
# Velocity: 3.15 rad/s for every joint, equal to the <limit velocity> of
#   urdf/dual_ur5.urdf (config/robot/dual_ur5.yaml; the loader rejects a value
#   above the URDF's). The UR5 data sheet / user manual give 180 deg/s
#   (3.14159 rad/s, the max_velocity of UniversalRobots/
#   Universal_Robots_ROS2_Description config/ur5/joint_limits.yaml).
# Acceleration: Universal Robots publish none. Universal_Robots_ROS2_Description
#   config/ur5/joint_limits.yaml says "acceleration limits are not publicly
#   available" (has_acceleration_limits: false, max_acceleration: 5.0), and
#   UniversalRobots/Universal_Robots_ROS2_Driver ur_moveit_config/config/
#   joint_limits.yaml sets has_acceleration_limits: true, max_acceleration: 5.0
#   for all six joints ("MoveIt needs them for time parametrization. They were
#   chosen conservatively to work in most use cases"). We use that 5.0 rad/s^2
#   for every joint, as config/robot/dual_ur5.yaml does.
joint_limits:
  left_shoulder_pan_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  left_shoulder_lift_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  left_elbow_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  left_wrist_1_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  left_wrist_2_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  left_wrist_3_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  right_shoulder_pan_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  right_shoulder_lift_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  right_elbow_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  right_wrist_1_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  right_wrist_2_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0
  right_wrist_3_joint:
    has_velocity_limits: true
    max_velocity: 3.15
    has_acceleration_limits: true
    max_acceleration: 5.0

# Parameters of the human-likeness evaluator (hdrrt_ros.nodes.evaluator_node.EvaluatorNode), a
# ROS 2 parameter file:
#
#   ros2 run hdrrt_ros evaluator --ros-args --params-file config/evaluator.yaml
#   ros2 launch hdrrt_ros evaluator.launch.py
#
# These are the defaults of EvaluatorParams (a test checks that they agree); ranges and
# descriptions: `ros2 param describe /evaluator <name>`. Read-only at run time except
# resample_step, raw_vertices, max_points and log_throttle_s.
evaluator:
  ros__parameters:
    # First-order synergy cells (.npz of SynergyCells.save, format version 1; made by
    # synergy_report --cells); "" = the shipped config/cells/free_movements.npz. A missing or
    # corrupt file stops the node at start (exit code 2, the file named).
    cells_file: ""
    # Joints of the cells' columns (the 12 joints of the dual-UR5 robot, DualArmRobot order);
    # incoming trajectories are matched by name, in any order, and must name all of them.
    joint_names:
      - left_shoulder_pan_joint
      - left_shoulder_lift_joint
      - left_elbow_joint
      - left_wrist_1_joint
      - left_wrist_2_joint
      - left_wrist_3_joint
      - right_shoulder_pan_joint
      - right_shoulder_lift_joint
      - right_elbow_joint
      - right_wrist_1_joint
      - right_wrist_2_joint
      - right_wrist_3_joint
    # trajectory_msgs/JointTrajectory topics to score; each score is published on
    # ~/human_likeness (hdrrt_interfaces/HumanLikeness) with source_topic set.
    trajectory_topics:
      - /planner/planned_trajectory
    # Subscriptions are reliable; transient_local also gets the last trajectory of a
    # transient-local publisher (the planner) started before the evaluator. A volatile
    # publisher is incompatible with it (a warning is logged): use volatile for those.
    durability: transient_local
    # delta_Q: the geometric path (positions only, never the timing) is resampled at this
    # step before Eq. (13) [rad]; raw_vertices: true scores the points as they are.
    resample_step: 0.01
    raw_vertices: false
    # Depth of the trajectory subscriptions and of the ~/human_likeness publisher.
    queue_depth: 10
    # Trajectories with more points are refused (INVALID_MOTION_PLAN).
    max_points: 100000
    # At most one rejection log line per topic in this time [s].
    log_throttle_s: 1.0

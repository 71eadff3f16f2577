# Parameters of the human-likeness evaluator (hdrrt_ros.nodes.evaluator_node.EvaluatorNode), a
# ROS 2 parameter file:
#
#   ros2 run hdrrt_ros evaluator --ros-args --params-file config/evaluator.yaml
#   ros2 launch hdrrt_ros evaluator.launch.py
#
# These are the defaults of hdrrt_ros.pipeline.evaluation.EvaluatorParams (a test checks that
# they agree); ranges and descriptions: `ros2 param describe /evaluator evaluation.<name>`.
# Read-only at run time except resample_step, raw_vertices, max_joint_names, max_points,
# max_samples and log_throttle_s. Parameters without the evaluation. prefix (the old names)
# stop the node at start: docs/migration.md lists the new names.
evaluator:
  ros__parameters:
    evaluation:
      # First-order synergy cells (.npz of SynergyCells.save, format version 1; made by
      # synergy_report --cells); "" = the shipped config/cells/free_movements.npz. A missing or
      # corrupt file stops the node at start (configuration exit code 2, the file named).
      cells_file: ""
      # Human timing model: the demonstrations' mean speed profile and T/L range that the
      # timing metrics compare with; "" = the shipped config/timing/human_timing.yaml, "none" =
      # no model (NaN correlation and range). Read at start.
      timing_model_file: ""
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
      # Subscriptions are reliable; transient_local also gets the trajectories a
      # transient-local publisher (the planner: planning.trajectory_history) still holds, so
      # an evaluator (re)started later scores what was planned while it was down. A volatile
      # publisher is incompatible with it (a warning is logged): use volatile for those.
      durability: transient_local
      # delta_Q: the geometric path (positions only, never the timing) is resampled at this
      # step before Eq. (13) [rad]; raw_vertices: true scores the points as they are.
      resample_step: 0.01
      raw_vertices: false
      # Depth of the trajectory subscriptions (also the most trajectories a restarted
      # evaluator gets from the planner's history) and of the ~/human_likeness publisher.
      queue_depth: 100
      # ~/evaluate requests held while one is scored: a burst up to this size is answered.
      service_queue_depth: 100
      # Size bounds, checked before any conversion: more joint names (INVALID_ROBOT_STATE),
      # more points, or a path resampling into more than max_samples points at delta_Q
      # (about max_samples x delta_Q rad; INVALID_MOTION_PLAN) are refused at once.
      max_joint_names: 64
      max_points: 100000
      max_samples: 100000
      # At most one rejection log line per topic in this time [s].
      log_throttle_s: 1.0

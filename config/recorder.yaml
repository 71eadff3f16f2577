# Parameters of the demonstration recorder (hdrrt_ros.nodes.recorder_node.RecorderNode), a
# ROS 2 parameter file:
#
#   ros2 run hdrrt_ros recorder --ros-args --params-file config/recorder.yaml \
#       -p recording.calibration_file:=config/calibration/subject62.yaml
#   ros2 launch hdrrt_ros recorder.launch.py calibration_file:=config/calibration/subject62.yaml
#
# These are the defaults of hdrrt_ros.capture.live.RecorderParams (a test checks that they
# agree); ranges and descriptions: `ros2 param describe /recorder recording.<name>`. Read-only
# at run time except sync_tolerance_s, max_wait_s, elbow_timeout_s, continuity_reset_s and
# log_throttle_s. Parameters without the recording. prefix (the old names) stop the node at
# start: docs/migration.md lists the new names.
recorder:
  ros__parameters:
    recording:
      # Operator calibration YAML (hdrrt_ros.capture.calibration.Calibration: format_version 1,
      # left/right with shoulder [m, thorax frame], upper_arm_m, forearm_m, hand_alignment_rpy).
      # Required; stored in every bag. Shipped: config/calibration/subject62.yaml, subject79.yaml
      # (a relative path is looked up in the package share when it does not exist from the
      # working directory); hdrrt_calibrate CALIBRATION_BVH_OR_BAG -o FILE writes one.
      calibration_file: ""
      # Mapping parameters YAML ('mapping' section); "" = the shipped config/mapping.yaml.
      mapping_file: ""
      # Bags go to <output_dir>/<bag_prefix>_<UTC yyyymmdd_HHMMSS>; output_dir is created if
      # missing and must be writable (checked at start: the node exits with an error otherwise).
      output_dir: "~/hdrrt_ros/demonstrations"
      # Start recording as soon as the node is up (as a ~/start_recording call); SIGINT,
      # SIGTERM or ~/stop_recording finalise the bag.
      record_at_start: false
      bag_prefix: "demonstration"
      # Role stored in each bag's hdrrt_ros/source (demonstration, free, task_<name>).
      role: "demonstration"
      # Frame of every tracker pose (the human thorax: x forward, y left, z up).
      frame_id: "thorax"
      # Left/right samples whose header stamps differ by at most this are one pair [s]
      # (below half the 120 Hz tracker period).
      sync_tolerance_s: 0.004
      # A sample waits at most this for its partner, then it is an 'unmatched' rejection [s,
      # wall time at processing: a pair whose second sample waits in the queue while the
      # process is descheduled must not expire; complete pairs never wait for it].
      max_wait_s: 1.0
      # An elbow tracker is awaited while it delivered within this time [s]; 0: never awaited.
      elbow_timeout_s: 0.5
      # A stamp gap longer than this restarts the mapping (no continuity across trials) [s].
      continuity_reset_s: 0.5
      use_elbows: true
      use_gloves: true
      left_wrist_topic: "/tracker/left_wrist"
      right_wrist_topic: "/tracker/right_wrist"
      left_elbow_topic: "/tracker/left_elbow"
      right_elbow_topic: "/tracker/right_elbow"
      left_glove_topic: "/glove/left"
      right_glove_topic: "/glove/right"
      # Mapped sensor_msgs/JointState (12 joints, header stamp = the trackers' stamp); the
      # bags always hold them on /demonstration/joint_states.
      publish_topic: "/demonstration/joint_states"
      # Queue depths (1000: about 8 s of a 120 Hz stream, so a recorder delayed by a busy
      # machine catches up instead of dropping samples).
      tracker_queue_depth: 1000
      publish_queue_depth: 1000
      # reliable | best_effort (best_effort also accepts best-effort tracker drivers).
      tracker_reliability: "reliable"
      # Bag flush timer [s]: a recorder killed with SIGKILL loses at most about this much.
      flush_period_s: 1.0
      fsync: false
      # events (rclpy's EventsExecutor: less CPU per message, docs/nodes.md) or single_threaded.
      executor: "events"
      # At most one log line per rejection reason in this time [s].
      log_throttle_s: 1.0

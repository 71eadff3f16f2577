rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_02.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      -0.0058321222222222765\n  - 0.19158401555555174\n  - -0.002777066666666665\n\
      \  upper_arm_m: 0.2698580666666666\n  forearm_m: 0.20241824444444445\nright:\n\
      \  shoulder:\n  - 0.0058321222222222704\n  - -0.1915840155555518\n  - 0.0027770666666666697\n\
      \  upper_arm_m: 0.2533864488888889\n  forearm_m: 0.20913231111111108\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_02'\nsegment: null\nsamples: 776\nduration_s:
      6.4665679931640625\nscale: 1.5457933451472436\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 15.29946813710552\narms:\n- trial: '79_02'\n\
      \  segment: ''\n  side: left\n  samples: 776\n  duration_s: 6.4665679931640625\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.850462293418876e-13\n  max_rot_residual_deg: 1.199164285226417e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      4\n  continuity_worst_ratio: 1.0766846823563732\n  kinematic_step_error: 0.003525768703114999\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.300727750010247\n  max_step_index:
      198\n  joint_jumps: 0\n  elbow_mean_deg: 32.432900212019646\n  elbow_max_deg:
      44.96671245602162\n  max_joint_speed_rad_s: 36.08788065858832\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 11.456470050345498\n  min_abs_sin_wrist: 0.2508851015112244\n\
      \  min_abs_sin_elbow: 0.6870830373969695\n- trial: '79_02'\n  segment: ''\n\
      \  side: right\n  samples: 776\n  duration_s: 6.4665679931640625\n  scale: 1.5457933451472436\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.452772611325793e-13\n  max_rot_residual_deg: 1.2410916245551055e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 20\n\
      \  continuity_worst_ratio: 1.9090861320233903\n  kinematic_step_error: 0.0058500277459797335\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.40160491050089675\n  max_step_index:
      416\n  joint_jumps: 0\n  elbow_mean_deg: 37.4083767044909\n  elbow_max_deg:
      50.582302640742064\n  max_joint_speed_rad_s: 48.19332463188239\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 15.29946813710552\n  min_abs_sin_wrist: 0.2500033518421363\n\
      \  min_abs_sin_elbow: 0.7459442554968289\n"
    hdrrt_ros/raw_bag: '79_02'
    hdrrt_ros/source: "file: 79_02.bvh\nsha256: a370fa6f97be1e719651f83e95d97fb4c99a58db82f2563d12a5ad120b853b9e\n\
      trial: '79_02'\nrole: free\ndescription: swimming\ndatabase: CMU Graphics Lab
      Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\nsource_rate_hz:
      120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order: 2\n  filter:
      true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 6458307743
  files:
  - duration:
      nanoseconds: 6458307743
    message_count: 776
    path: 79_02.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 776
  relative_file_paths:
  - 79_02.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 776
    topic_metadata:
      name: /demonstration/joint_states
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 854775807
          sec: 9223372036
        depth: 10
        durability: volatile
        history: keep_last
        lifespan:
          nsec: 854775807
          sec: 9223372036
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 854775807
          sec: 9223372036
        reliability: reliable
      serialization_format: cdr
      type: sensor_msgs/msg/JointState
      type_description_hash: 
        RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
  version: 9

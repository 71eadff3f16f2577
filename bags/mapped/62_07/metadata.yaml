rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_07.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666436\n  - 0.1835426577777728\n  - -0.0037634333333333506\n \
      \ upper_arm_m: 0.2979984444444444\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.012035366666666436\n  - -0.1835426577777728\n  - 0.0037634333333333553\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999999\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_07'\nsegment: null\nsamples: 1114\nduration_s:
      9.283191680908203\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.474643515103286\narms:\n- trial: '62_07'\n\
      \  segment: ''\n  side: left\n  samples: 1114\n  duration_s: 9.283191680908203\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.262821341922353e-13\n  max_rot_residual_deg: 1.5001289911710992e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.7595348312812396\n  kinematic_step_error: 0.00017512872904249457\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.054074709592770276\n  max_step_index:
      204\n  joint_jumps: 0\n  elbow_mean_deg: 30.06961325822878\n  elbow_max_deg:
      32.1570718831946\n  max_joint_speed_rad_s: 6.489064166393761\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.0600203702837336\n  min_abs_sin_wrist: 0.6924695401210621\n\
      \  min_abs_sin_elbow: 0.9498423799386757\n- trial: '62_07'\n  segment: ''\n\
      \  side: right\n  samples: 1114\n  duration_s: 9.283191680908203\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      9.441996458677855e-13\n  max_rot_residual_deg: 1.1139038575122925e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.2635546792008814\n  kinematic_step_error: 0.00019547998850009976\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.09120800052658407\n  max_step_index:
      988\n  joint_jumps: 0\n  elbow_mean_deg: 17.64820217428118\n  elbow_max_deg:
      30.895399184670637\n  max_joint_speed_rad_s: 10.945127072575351\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 3.474643515103286\n  min_abs_sin_wrist: 0.8489080212704901\n\
      \  min_abs_sin_elbow: 0.776406525975835\n"
    hdrrt_ros/raw_bag: '62_07'
    hdrrt_ros/source: "file: 62_07.bvh\nsha256: 92ede457be02699056e08e3d169e16e5cb10df273ed9c32d2de37e4588a358ab\n\
      trial: '62_07'\nrole: free_same_subject\ndescription: hammering a nail\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 9274963140
  files:
  - duration:
      nanoseconds: 9274963140
    message_count: 1114
    path: 62_07.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1114
  relative_file_paths:
  - 62_07.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1114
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

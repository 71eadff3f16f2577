rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_22.bvh (hdrrt_calibrate:
      mean shoulders and segment lengths; hand alignment\n  onto the anatomical hand
      frame)'\nframe: 'thorax (REP-103: x forward, y left, z up; origin midway between
      the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  - 0.012035366666666466\n\
      \  - 0.18354265777777326\n  - -0.003763433333333356\n  upper_arm_m: 0.2979984444444445\n\
      \  forearm_m: 0.19953336888888887\n  hand_alignment_rpy:\n  - 0.1839404745166375\n\
      \  - 1.0986896845521603\n  - 0.2990571538574354\nright:\n  shoulder:\n  - -0.012035366666666466\n\
      \  - -0.18354265777777326\n  - 0.003763433333333355\n  upper_arm_m: 0.2963530888888889\n\
      \  forearm_m: 0.20257008\n  hand_alignment_rpy:\n  - -0.05842069367664364\n\
      \  - 0.3406725841939135\n  - -0.3365332686484571\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_07'\nsegment: null\nsamples: 1114\nduration_s:
      9.283191680908203\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.474644228116631\narms:\n- trial: '62_07'\n\
      \  segment: ''\n  side: left\n  samples: 1114\n  duration_s: 9.283191680908203\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.91033905045424e-13\n  max_rot_residual_deg: 1.4631415790368966e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.7595348047086737\n  kinematic_step_error: 0.00017512867985663538\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.05407469860628078\n  max_step_index:
      204\n  joint_jumps: 0\n  elbow_mean_deg: 30.06961422977899\n  elbow_max_deg:
      32.157071596978724\n  max_joint_speed_rad_s: 6.489062847994904\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.060019951744414\n  min_abs_sin_wrist: 0.6924696259582324\n\
      \  min_abs_sin_elbow: 0.9498423812077507\n- trial: '62_07'\n  segment: ''\n\
      \  side: right\n  samples: 1114\n  duration_s: 9.283191680908203\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.036620209468728e-13\n  max_rot_residual_deg: 1.0829368344602555e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.263554649123626\n  kinematic_step_error: 0.00019547996919525173\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.09120801924289879\n  max_step_index:
      988\n  joint_jumps: 0\n  elbow_mean_deg: 17.648204570488023\n  elbow_max_deg:
      30.895404492154928\n  max_joint_speed_rad_s: 10.945129318567387\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 3.474644228116631\n  min_abs_sin_wrist: 0.8489081268316482\n\
      \  min_abs_sin_elbow: 0.7764066204933273\n"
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

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_10.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666223\n  - 0.1835426577777688\n  - -0.0037634333333332326\n \
      \ upper_arm_m: 0.29799844444444445\n  forearm_m: 0.19953336888888887\nright:\n\
      \  shoulder:\n  - -0.012035366666666224\n  - -0.1835426577777688\n  - 0.0037634333333332317\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_10'\nsegment: null\nsamples: 2021\nduration_s:
      16.84140968322754\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.8479526835360507\narms:\n- trial:
      '62_10'\n  segment: ''\n  side: left\n  samples: 2021\n  duration_s: 16.84140968322754\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.438105832708909e-13\n  max_rot_residual_deg: 1.4157990519640259e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9924000895035023\n  kinematic_step_error: 0.00028428323064516364\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07475761721470331\n  max_step_index:
      1952\n  joint_jumps: 0\n  elbow_mean_deg: 27.69022629960373\n  elbow_max_deg:
      31.792081689276426\n  max_joint_speed_rad_s: 8.97105095313856\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.8479526835360507\n  min_abs_sin_wrist: 0.6822383641299768\n\
      \  min_abs_sin_elbow: 0.8253558644167648\n- trial: '62_10'\n  segment: ''\n\
      \  side: right\n  samples: 2021\n  duration_s: 16.84140968322754\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.447230578097598e-13\n  max_rot_residual_deg: 1.137242896331082e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 11\n\
      \  continuity_worst_ratio: 1.21288567411064\n  kinematic_step_error: 0.0003350450629592136\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07389959725511552\n  max_step_index:
      1919\n  joint_jumps: 0\n  elbow_mean_deg: 22.33484774245458\n  elbow_max_deg:
      40.98343697660562\n  max_joint_speed_rad_s: 8.868086986882583\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.815265710121455\n  min_abs_sin_wrist: 0.8269485101572701\n\
      \  min_abs_sin_elbow: 0.7434232122491744\n"
    hdrrt_ros/raw_bag: '62_10'
    hdrrt_ros/source: "file: 62_10.bvh\nsha256: 2cdd4da130e60bee55521616688c5b614e60e4c4adcb92ffb3b2321f6faeb49a\n\
      trial: '62_10'\nrole: free_same_subject\ndescription: hammering sequence\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 16833266020
  files:
  - duration:
      nanoseconds: 16833266020
    message_count: 2021
    path: 62_10.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 2021
  relative_file_paths:
  - 62_10.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 2021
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

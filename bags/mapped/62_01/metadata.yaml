rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_01.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666452\n  - 0.18354265777777304\n  - -0.0037634333333333614\n\
      \  upper_arm_m: 0.2979984444444444\n  forearm_m: 0.19953336888888887\nright:\n\
      \  shoulder:\n  - -0.012035366666666452\n  - -0.18354265777777304\n  - 0.003763433333333355\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_01'\nsegment: null\nsamples: 1082\nduration_s:
      9.016529083251953\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.5972436435553865\narms:\n- trial:
      '62_01'\n  segment: ''\n  side: left\n  samples: 1082\n  duration_s: 9.016529083251953\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.158840396331262e-13\n  max_rot_residual_deg: 1.361784608488965e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8318430376460518\n  kinematic_step_error: 0.00010377122945561177\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.04946421062883144\n  max_step_index:
      986\n  joint_jumps: 0\n  elbow_mean_deg: 31.6816277651886\n  elbow_max_deg:
      37.00128574506807\n  max_joint_speed_rad_s: 5.935795848516543\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 1.8843796344496961\n  min_abs_sin_wrist: 0.7095255660256865\n\
      \  min_abs_sin_elbow: 0.8779036284303444\n- trial: '62_01'\n  segment: ''\n\
      \  side: right\n  samples: 1082\n  duration_s: 9.016529083251953\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      6.644330602116094e-13\n  max_rot_residual_deg: 1.1485802348028877e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.0960071144346446\n  kinematic_step_error: 0.00031003382668542105\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06817660533501524\n  max_step_index:
      605\n  joint_jumps: 0\n  elbow_mean_deg: 14.543272257234747\n  elbow_max_deg:
      31.052105153934857\n  max_joint_speed_rad_s: 8.181317477199467\n  max_speed_joint:
      right_wrist_2_joint\n  slowdown: 2.5972436435553865\n  min_abs_sin_wrist: 0.6773456224879484\n\
      \  min_abs_sin_elbow: 0.7922982702670005\n"
    hdrrt_ros/raw_bag: '62_01'
    hdrrt_ros/source: "file: 62_01.bvh\nsha256: 63f9aad21ac5ba6ff387b071d5388f8e9bf6695a04810d8c49247c0702d063eb\n\
      trial: '62_01'\nrole: task_bolt_wrench\ndescription: bolt loosening, wrench\n\
      database: CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz:
      120.00048000192001\nsource_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz:
      6.0\n  filter_order: 2\n  filter: true\n  remove_flips: true\n  skip_frames:
      1\n  unit_m: 0.05644444444444444\nhand_flips_removed:\n  left: 0\n  right: 12\n"
  duration:
    nanoseconds: 9008297205
  files:
  - duration:
      nanoseconds: 9008297205
    message_count: 1082
    path: 62_01.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1082
  relative_file_paths:
  - 62_01.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1082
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

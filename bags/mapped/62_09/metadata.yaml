rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_09.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666427\n  - 0.1835426577777726\n  - -0.0037634333333333467\n \
      \ upper_arm_m: 0.29799844444444445\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.012035366666666427\n  - -0.1835426577777726\n  - 0.0037634333333333462\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999999\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_09'\nsegment: null\nsamples: 1138\nduration_s:
      9.48318862915039\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.596860247818029\narms:\n- trial: '62_09'\n\
      \  segment: ''\n  side: left\n  samples: 1138\n  duration_s: 9.48318862915039\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.688869536365456e-13\n  max_rot_residual_deg: 1.4730306022377186e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8829278202308177\n  kinematic_step_error: 0.00026741102170810786\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.060709804645370014\n  max_step_index:
      885\n  joint_jumps: 0\n  elbow_mean_deg: 29.560858650678085\n  elbow_max_deg:
      34.25102348304551\n  max_joint_speed_rad_s: 7.285287722113013\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.3127897530517503\n  min_abs_sin_wrist: 0.5995500793604815\n\
      \  min_abs_sin_elbow: 0.9068238815554243\n- trial: '62_09'\n  segment: ''\n\
      \  side: right\n  samples: 1138\n  duration_s: 9.48318862915039\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.056590715104672e-13\n  max_rot_residual_deg: 1.1687186099494934e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.0252231038976307\n  kinematic_step_error: 0.0002121208131384887\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06816654135047617\n  max_step_index:
      852\n  joint_jumps: 0\n  elbow_mean_deg: 18.573649187035745\n  elbow_max_deg:
      31.50633342902895\n  max_joint_speed_rad_s: 8.180109780626792\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.596860247818029\n  min_abs_sin_wrist: 0.8842543659016652\n\
      \  min_abs_sin_elbow: 0.6208888446688441\n"
    hdrrt_ros/raw_bag: '62_09'
    hdrrt_ros/source: "file: 62_09.bvh\nsha256: c50ded8208ea977ef42bd6f6ac6ed9889395bdc0b29634b8a10ccb280294f776\n\
      trial: '62_09'\nrole: free_same_subject\ndescription: pulling a nail\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 9474962234
  files:
  - duration:
      nanoseconds: 9474962234
    message_count: 1138
    path: 62_09.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1138
  relative_file_paths:
  - 62_09.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1138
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

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_01.bvh (bvh2bag:\
      \ mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;\
      \ origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n\
      \  - 0.012035\n  - 0.183543\n  - -0.003763\n  upper_arm_m: 0.297998\n  forearm_m:\
      \ 0.199533\nright:\n  shoulder:\n  - -0.012035\n  - -0.183543\n  - 0.003763\n\
      \  upper_arm_m: 0.296353\n  forearm_m: 0.20257\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_01'\nsegment:\n- 34\n- 285\nsamples: 252\n\
      duration_s: 2.1\nscale: 1.450142\nmeets_bars: false\nslowdown_factor: 1.3195\n\
      arms:\n- trial: '62_01'\n  segment: 34-285\n  side: left\n  samples: 252\n \
      \ duration_s: 2.099968\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n\
      \  unreachable: 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:\
      \ 0\n  continuity_worst_ratio: 0.674374\n  elbow_mean_deg: 27.813694\n  elbow_max_deg:\
      \ 30.260327\n  max_joint_speed_rad_s: 3.318016\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 1.053338\n  min_abs_sin_wrist: 0.7312\n  min_abs_sin_elbow: 0.896328\n\
      \  elapsed_ms: 26.169349\n  realtime_x: 80.245327\n- trial: '62_01'\n  segment:\
      \ 34-285\n  side: right\n  samples: 252\n  duration_s: 2.099968\n  scale: 1.450142\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:\
      \ 0.0\n  max_rot_residual_deg: 0.0\n  branch: shoulder+ elbow- wrist+\n  branch_switches:\
      \ 0\n  continuity_violations: 2\n  continuity_worst_ratio: 1.096008\n  elbow_mean_deg:\
      \ 23.872501\n  elbow_max_deg: 31.052108\n  max_joint_speed_rad_s: 4.156365\n\
      \  max_speed_joint: right_wrist_1_joint\n  slowdown: 1.319481\n  min_abs_sin_wrist:\
      \ 0.809654\n  min_abs_sin_elbow: 0.941731\n  elapsed_ms: 26.169349\n  realtime_x:\
      \ 80.245327\n"
    hdrrt_ros/raw_bag: '62_01'
    hdrrt_ros/source: "file: 62_01.bvh\nsha256: 63f9aad21ac5ba6ff387b071d5388f8e9bf6695a04810d8c49247c0702d063eb\n\
      trial: '62_01'\nrole: demonstration\ndescription: bolt loosening, wrench\ndatabase:\
      \ CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:\
      \ 2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 12\ntask: assembly (approach phase\
      \ of a bimanual bolt/screwing trial)\nsegment_samples:\n- 34\n- 285\n"
  duration:
    nanoseconds: 2091658592
  files:
  - duration:
      nanoseconds: 2091658592
    message_count: 252
    path: 62_01_approach.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 252
  relative_file_paths:
  - 62_01_approach.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 252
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
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
  version: 9

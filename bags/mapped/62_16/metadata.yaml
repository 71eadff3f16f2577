rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_16.bvh (bvh2bag:\
      \ mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;\
      \ origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n\
      \  - 0.012035\n  - 0.183543\n  - -0.003763\n  upper_arm_m: 0.297998\n  forearm_m:\
      \ 0.199533\nright:\n  shoulder:\n  - -0.012035\n  - -0.183543\n  - 0.003763\n\
      \  upper_arm_m: 0.296353\n  forearm_m: 0.20257\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_16'\nsegment: null\nsamples: 628\nduration_s:\
      \ 5.2333\nscale: 1.450142\nmeets_bars: true\nslowdown_factor: 3.3269\narms:\n\
      - trial: '62_16'\n  segment: ''\n  side: left\n  samples: 628\n  duration_s:\
      \ 5.233253\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n  unreachable:\
      \ 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n  branch: shoulder+\
      \ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:\
      \ 0.835632\n  elbow_mean_deg: 26.195567\n  elbow_max_deg: 31.449303\n  max_joint_speed_rad_s:\
      \ 8.841393\n  max_speed_joint: left_wrist_3_joint\n  slowdown: 2.806791\n  min_abs_sin_wrist:\
      \ 0.699746\n  min_abs_sin_elbow: 0.901033\n  elapsed_ms: 59.811647\n  realtime_x:\
      \ 87.495559\n- trial: '62_16'\n  segment: ''\n  side: right\n  samples: 628\n\
      \  duration_s: 5.233253\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n\
      \  unreachable: 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:\
      \ 0\n  continuity_worst_ratio: 0.910083\n  elbow_mean_deg: 28.415009\n  elbow_max_deg:\
      \ 43.583827\n  max_joint_speed_rad_s: 10.479755\n  max_speed_joint: right_wrist_3_joint\n\
      \  slowdown: 3.326906\n  min_abs_sin_wrist: 0.942219\n  min_abs_sin_elbow: 0.797852\n\
      \  elapsed_ms: 59.811647\n  realtime_x: 87.495559\n"
    hdrrt_ros/raw_bag: '62_16'
    hdrrt_ros/source: "file: 62_16.bvh\nsha256: 75c97918e7db01ad04d6e3e03ef45e85e82187013ea894e656198140c617f4a9\n\
      trial: '62_16'\nrole: task_umbrella\ndescription: closing umbrella\ndatabase:\
      \ CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:\
      \ 2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 5224979401
  files:
  - duration:
      nanoseconds: 5224979401
    message_count: 628
    path: 62_16.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 628
  relative_file_paths:
  - 62_16.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 628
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

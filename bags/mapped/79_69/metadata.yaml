rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_69.bvh (bvh2bag:\
      \ mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;\
      \ origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n\
      \  - -0.005832\n  - 0.191584\n  - -0.002777\n  upper_arm_m: 0.269858\n  forearm_m:\
      \ 0.202418\nright:\n  shoulder:\n  - 0.005832\n  - -0.191584\n  - 0.002777\n\
      \  upper_arm_m: 0.253386\n  forearm_m: 0.209132\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_69'\nsegment: null\nsamples: 817\nduration_s:\
      \ 6.8082\nscale: 1.545795\nmeets_bars: false\nslowdown_factor: 10.3001\narms:\n\
      - trial: '79_69'\n  segment: ''\n  side: left\n  samples: 817\n  duration_s:\
      \ 6.808229\n  scale: 1.545795\n  within_pct: 100.0\n  misses: 0\n  unreachable:\
      \ 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n  branch: shoulder+\
      \ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 5\n  continuity_worst_ratio:\
      \ 1.211063\n  elbow_mean_deg: 26.495888\n  elbow_max_deg: 43.806325\n  max_joint_speed_rad_s:\
      \ 17.107421\n  max_speed_joint: left_wrist_3_joint\n  slowdown: 5.430927\n \
      \ min_abs_sin_wrist: 0.616842\n  min_abs_sin_elbow: 0.790387\n  elapsed_ms:\
      \ 76.661292\n  realtime_x: 88.809219\n- trial: '79_69'\n  segment: ''\n  side:\
      \ right\n  samples: 817\n  duration_s: 6.808229\n  scale: 1.545795\n  within_pct:\
      \ 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg:\
      \ 0.0\n  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:\
      \ 8\n  continuity_worst_ratio: 1.536324\n  elbow_mean_deg: 31.71585\n  elbow_max_deg:\
      \ 49.173228\n  max_joint_speed_rad_s: 32.445411\n  max_speed_joint: right_shoulder_pan_joint\n\
      \  slowdown: 10.300131\n  min_abs_sin_wrist: 0.324135\n  min_abs_sin_elbow:\
      \ 0.970643\n  elapsed_ms: 76.661292\n  realtime_x: 88.809219\n"
    hdrrt_ros/raw_bag: '79_69'
    hdrrt_ros/source: "file: 79_69.bvh\nsha256: 35c5a46c0d1042b4eb4c0c0d5e71319abb39b50b4587b10202127ee1cb1ef579\n\
      trial: '79_69'\nrole: free\ndescription: very happy\ndatabase: CMU Graphics\
      \ Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:\
      \ 2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 6799973011
  files:
  - duration:
      nanoseconds: 6799973011
    message_count: 817
    path: 79_69.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 817
  relative_file_paths:
  - 79_69.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 817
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

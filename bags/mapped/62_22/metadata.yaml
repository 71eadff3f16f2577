rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_22.bvh (bvh2bag:\
      \ mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;\
      \ origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n\
      \  - 0.012035\n  - 0.183543\n  - -0.003763\n  upper_arm_m: 0.297998\n  forearm_m:\
      \ 0.199533\nright:\n  shoulder:\n  - -0.012035\n  - -0.183543\n  - 0.003763\n\
      \  upper_arm_m: 0.296353\n  forearm_m: 0.20257\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_22'\nsegment: null\nsamples: 1056\nduration_s:\
      \ 8.7999\nscale: 1.450142\nmeets_bars: false\nslowdown_factor: 12.0847\narms:\n\
      - trial: '62_22'\n  segment: ''\n  side: left\n  samples: 1056\n  duration_s:\
      \ 8.799866\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n  unreachable:\
      \ 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n  branch: shoulder+\
      \ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 11\n  continuity_worst_ratio:\
      \ 1.667418\n  elbow_mean_deg: 26.630081\n  elbow_max_deg: 51.085071\n  max_joint_speed_rad_s:\
      \ 38.066846\n  max_speed_joint: left_wrist_1_joint\n  slowdown: 12.084713\n\
      \  min_abs_sin_wrist: 0.250537\n  min_abs_sin_elbow: 0.561836\n  elapsed_ms:\
      \ 102.499393\n  realtime_x: 85.852857\n- trial: '62_22'\n  segment: ''\n  side:\
      \ right\n  samples: 1056\n  duration_s: 8.799866\n  scale: 1.450142\n  within_pct:\
      \ 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg:\
      \ 0.0\n  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:\
      \ 4\n  continuity_worst_ratio: 1.218807\n  elbow_mean_deg: 23.710332\n  elbow_max_deg:\
      \ 33.667776\n  max_joint_speed_rad_s: 23.229884\n  max_speed_joint: right_wrist_3_joint\n\
      \  slowdown: 7.374566\n  min_abs_sin_wrist: 0.659058\n  min_abs_sin_elbow: 0.606041\n\
      \  elapsed_ms: 102.499393\n  realtime_x: 85.852857\n"
    hdrrt_ros/raw_bag: '62_22'
    hdrrt_ros/source: "file: 62_22.bvh\nsha256: 642c6edd9bf120f83e24c022a3548beb40836481c2ade892454d96999680c9ab\n\
      trial: '62_22'\nrole: free\ndescription: dynamic calibration\ndatabase: CMU\
      \ Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:\
      \ 2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 8791631699
  files:
  - duration:
      nanoseconds: 8791631699
    message_count: 1056
    path: 62_22.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1056
  relative_file_paths:
  - 62_22.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1056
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

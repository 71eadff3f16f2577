rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_18.bvh (bvh2bag:\
      \ mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;\
      \ origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n\
      \  - 0.012035\n  - 0.183543\n  - -0.003763\n  upper_arm_m: 0.297998\n  forearm_m:\
      \ 0.199533\nright:\n  shoulder:\n  - -0.012035\n  - -0.183543\n  - 0.003763\n\
      \  upper_arm_m: 0.296353\n  forearm_m: 0.20257\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_18'\nsegment: null\nsamples: 565\nduration_s:\
      \ 4.7083\nscale: 1.450142\nmeets_bars: true\nslowdown_factor: 3.2656\narms:\n\
      - trial: '62_18'\n  segment: ''\n  side: left\n  samples: 565\n  duration_s:\
      \ 4.708261\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n  unreachable:\
      \ 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n  branch: shoulder+\
      \ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:\
      \ 0.867662\n  elbow_mean_deg: 26.262828\n  elbow_max_deg: 34.458956\n  max_joint_speed_rad_s:\
      \ 10.286692\n  max_speed_joint: left_wrist_3_joint\n  slowdown: 3.265616\n \
      \ min_abs_sin_wrist: 0.699736\n  min_abs_sin_elbow: 0.68387\n  elapsed_ms: 60.554732\n\
      \  realtime_x: 77.752165\n- trial: '62_18'\n  segment: ''\n  side: right\n \
      \ samples: 565\n  duration_s: 4.708261\n  scale: 1.450142\n  within_pct: 100.0\n\
      \  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg:\
      \ 0.0\n  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:\
      \ 0\n  continuity_worst_ratio: 0.986233\n  elbow_mean_deg: 26.327491\n  elbow_max_deg:\
      \ 37.489376\n  max_joint_speed_rad_s: 8.400229\n  max_speed_joint: right_wrist_1_joint\n\
      \  slowdown: 2.666739\n  min_abs_sin_wrist: 0.866749\n  min_abs_sin_elbow: 0.704553\n\
      \  elapsed_ms: 60.554732\n  realtime_x: 77.752165\n"
    hdrrt_ros/raw_bag: '62_18'
    hdrrt_ros/source: "file: 62_18.bvh\nsha256: e6493879dd2d1e7821ea14e96dd62fd08f8d2438bdcd3079e9b9bd0172f91f24\n\
      trial: '62_18'\nrole: extra_box\ndescription: closing a box\ndatabase: CMU Graphics\
      \ Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:\
      \ 2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 4699981451
  files:
  - duration:
      nanoseconds: 4699981451
    message_count: 565
    path: 62_18.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 565
  relative_file_paths:
  - 62_18.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 565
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

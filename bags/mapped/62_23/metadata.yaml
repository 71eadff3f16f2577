rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_23.bvh (bvh2bag:\
      \ mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;\
      \ origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n\
      \  - 0.012035\n  - 0.183543\n  - -0.003763\n  upper_arm_m: 0.297998\n  forearm_m:\
      \ 0.199533\nright:\n  shoulder:\n  - -0.012035\n  - -0.183543\n  - 0.003763\n\
      \  upper_arm_m: 0.296353\n  forearm_m: 0.20257\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_23'\nsegment: null\nsamples: 955\nduration_s:\
      \ 7.9582\nscale: 1.450142\nmeets_bars: true\nslowdown_factor: 4.08\narms:\n\
      - trial: '62_23'\n  segment: ''\n  side: left\n  samples: 955\n  duration_s:\
      \ 7.958212\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n  unreachable:\
      \ 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n  branch: shoulder+\
      \ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:\
      \ 0.924183\n  elbow_mean_deg: 30.007966\n  elbow_max_deg: 36.597398\n  max_joint_speed_rad_s:\
      \ 12.852\n  max_speed_joint: left_wrist_3_joint\n  slowdown: 4.08\n  min_abs_sin_wrist:\
      \ 0.707885\n  min_abs_sin_elbow: 0.835753\n  elapsed_ms: 94.345972\n  realtime_x:\
      \ 84.351369\n- trial: '62_23'\n  segment: ''\n  side: right\n  samples: 955\n\
      \  duration_s: 7.958212\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n\
      \  unreachable: 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:\
      \ 0\n  continuity_worst_ratio: 0.964\n  elbow_mean_deg: 21.881054\n  elbow_max_deg:\
      \ 38.849066\n  max_joint_speed_rad_s: 7.828717\n  max_speed_joint: right_wrist_3_joint\n\
      \  slowdown: 2.485307\n  min_abs_sin_wrist: 0.736259\n  min_abs_sin_elbow: 0.762125\n\
      \  elapsed_ms: 94.345972\n  realtime_x: 84.351369\n"
    hdrrt_ros/raw_bag: '62_23'
    hdrrt_ros/source: "file: 62_23.bvh\nsha256: 48a6ce8a4c12792c415d4ce182694d8f6a792e85eec79c42e69a64ae24bc549a\n\
      trial: '62_23'\nrole: task_bolt_wrench\ndescription: bolt tightening\ndatabase:\
      \ CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:\
      \ 2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 7949968338
  files:
  - duration:
      nanoseconds: 7949968338
    message_count: 955
    path: 62_23.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 955
  relative_file_paths:
  - 62_23.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 955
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

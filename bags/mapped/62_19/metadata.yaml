rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_19.bvh (bvh2bag:\
      \ mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;\
      \ origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n\
      \  - 0.012035\n  - 0.183543\n  - -0.003763\n  upper_arm_m: 0.297998\n  forearm_m:\
      \ 0.199533\nright:\n  shoulder:\n  - -0.012035\n  - -0.183543\n  - 0.003763\n\
      \  upper_arm_m: 0.296353\n  forearm_m: 0.20257\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_19'\nsegment: null\nsamples: 659\nduration_s:\
      \ 5.4916\nscale: 1.450142\nmeets_bars: false\nslowdown_factor: 2.3734\narms:\n\
      - trial: '62_19'\n  segment: ''\n  side: left\n  samples: 659\n  duration_s:\
      \ 5.491583\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n  unreachable:\
      \ 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n  branch: shoulder+\
      \ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 7\n  continuity_worst_ratio:\
      \ 1.201602\n  elbow_mean_deg: 27.941978\n  elbow_max_deg: 38.223339\n  max_joint_speed_rad_s:\
      \ 5.919152\n  max_speed_joint: left_wrist_1_joint\n  slowdown: 1.879096\n  min_abs_sin_wrist:\
      \ 0.645187\n  min_abs_sin_elbow: 0.752961\n  elapsed_ms: 61.911757\n  realtime_x:\
      \ 88.700162\n- trial: '62_19'\n  segment: ''\n  side: right\n  samples: 659\n\
      \  duration_s: 5.491583\n  scale: 1.450142\n  within_pct: 100.0\n  misses: 0\n\
      \  unreachable: 0\n  max_pos_residual_mm: 0.0\n  max_rot_residual_deg: 0.0\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:\
      \ 0\n  continuity_worst_ratio: 0.974471\n  elbow_mean_deg: 24.751258\n  elbow_max_deg:\
      \ 35.776105\n  max_joint_speed_rad_s: 7.476292\n  max_speed_joint: right_elbow_joint\n\
      \  slowdown: 2.373426\n  min_abs_sin_wrist: 0.878615\n  min_abs_sin_elbow: 0.578338\n\
      \  elapsed_ms: 61.911757\n  realtime_x: 88.700162\n"
    hdrrt_ros/raw_bag: '62_19'
    hdrrt_ros/source: "file: 62_19.bvh\nsha256: 1b83bba9ece96de4f23885249c100fd8066613578db5650d7f0b90cb0453e568\n\
      trial: '62_19'\nrole: extra_box\ndescription: opening a box\ndatabase: CMU Graphics\
      \ Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:\
      \ 2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 5483311415
  files:
  - duration:
      nanoseconds: 5483311415
    message_count: 659
    path: 62_19.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 659
  relative_file_paths:
  - 62_19.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 659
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

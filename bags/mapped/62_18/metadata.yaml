rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_18.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666776\n  - 0.1835426577777781\n  - -0.003763433333333341\n  upper_arm_m:
      0.29799844444444445\n  forearm_m: 0.19953336888888887\nright:\n  shoulder:\n\
      \  - -0.012035366666666774\n  - -0.1835426577777781\n  - 0.0037634333333333323\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_18'\nsegment: null\nsamples: 565\nduration_s:
      4.708261489868164\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.2656163628991832\narms:\n- trial:
      '62_18'\n  segment: ''\n  side: left\n  samples: 565\n  duration_s: 4.708261489868164\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.45923026145106e-13\n  max_rot_residual_deg: 1.3045838257961746e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8676637360916838\n  kinematic_step_error: 0.00016705801679026255\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.08572112150563349\n  max_step_index:
      241\n  joint_jumps: 0\n  elbow_mean_deg: 26.262886805788902\n  elbow_max_deg:
      34.458997419882465\n  max_joint_speed_rad_s: 10.286691543132427\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.2656163628991832\n  min_abs_sin_wrist: 0.6997353528733714\n\
      \  min_abs_sin_elbow: 0.6838673943992628\n- trial: '62_18'\n  segment: ''\n\
      \  side: right\n  samples: 565\n  duration_s: 4.708261489868164\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      6.90585550441717e-13\n  max_rot_residual_deg: 1.0523803738683656e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.9862339815011111\n  kinematic_step_error: 0.0003763428673801538\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07000082649180595\n  max_step_index:
      201\n  joint_jumps: 0\n  elbow_mean_deg: 26.327485219344073\n  elbow_max_deg:
      37.48939526078958\n  max_joint_speed_rad_s: 8.400227356314021\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.6667388432742927\n  min_abs_sin_wrist: 0.8667490619312777\n\
      \  min_abs_sin_elbow: 0.704552333574808\n"
    hdrrt_ros/raw_bag: '62_18'
    hdrrt_ros/source: "file: 62_18.bvh\nsha256: e6493879dd2d1e7821ea14e96dd62fd08f8d2438bdcd3079e9b9bd0172f91f24\n\
      trial: '62_18'\nrole: extra_box\ndescription: closing a box\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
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
      type_description_hash: 
        RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
  version: 9

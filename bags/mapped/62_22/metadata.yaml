rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_22.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666466\n  - 0.18354265777777326\n  - -0.003763433333333356\n \
      \ upper_arm_m: 0.2979984444444445\n  forearm_m: 0.19953336888888887\nright:\n\
      \  shoulder:\n  - -0.012035366666666466\n  - -0.18354265777777326\n  - 0.003763433333333355\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_22'\nsegment: null\nsamples: 1056\nduration_s:
      8.79986572265625\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 12.084614977538873\narms:\n- trial:
      '62_22'\n  segment: ''\n  side: left\n  samples: 1056\n  duration_s: 8.79986572265625\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.23776861244768e-13\n  max_rot_residual_deg: 1.398658866022108e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      11\n  continuity_worst_ratio: 1.6674162616692645\n  kinematic_step_error: 0.0038864781051159906\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.31721630274988577\n  max_step_index:
      505\n  joint_jumps: 0\n  elbow_mean_deg: 26.630139301815284\n  elbow_max_deg:
      51.08505714962748\n  max_joint_speed_rad_s: 38.06653717924745\n  max_speed_joint:
      left_wrist_1_joint\n  slowdown: 12.084614977538873\n  min_abs_sin_wrist: 0.2505390728066473\n\
      \  min_abs_sin_elbow: 0.5618350091451041\n- trial: '62_22'\n  segment: ''\n\
      \  side: right\n  samples: 1056\n  duration_s: 8.79986572265625\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.450511111467529e-13\n  max_rot_residual_deg: 1.151085098966006e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 4\n\
      \  continuity_worst_ratio: 1.2188025627546968\n  kinematic_step_error: 0.001349622850077275\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.1935793355894342\n  max_step_index:
      519\n  joint_jumps: 0\n  elbow_mean_deg: 23.710346752073935\n  elbow_max_deg:
      33.6677915296301\n  max_joint_speed_rad_s: 23.229874730490565\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 7.374563406504941\n  min_abs_sin_wrist: 0.659058467400994\n\
      \  min_abs_sin_elbow: 0.6060401813167732\n"
    hdrrt_ros/raw_bag: '62_22'
    hdrrt_ros/source: "file: 62_22.bvh\nsha256: 642c6edd9bf120f83e24c022a3548beb40836481c2ade892454d96999680c9ab\n\
      trial: '62_22'\nrole: free\ndescription: dynamic calibration\ndatabase: CMU
      Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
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
      type_description_hash: 
        RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
  version: 9

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_22.bvh (hdrrt_calibrate:
      mean shoulders and segment lengths; hand alignment\n  onto the anatomical hand
      frame)'\nframe: 'thorax (REP-103: x forward, y left, z up; origin midway between
      the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  - 0.012035366666666466\n\
      \  - 0.18354265777777326\n  - -0.003763433333333356\n  upper_arm_m: 0.2979984444444445\n\
      \  forearm_m: 0.19953336888888887\n  hand_alignment_rpy:\n  - 0.1839404745166375\n\
      \  - 1.0986896845521603\n  - 0.2990571538574354\nright:\n  shoulder:\n  - -0.012035366666666466\n\
      \  - -0.18354265777777326\n  - 0.003763433333333355\n  upper_arm_m: 0.2963530888888889\n\
      \  forearm_m: 0.20257008\n  hand_alignment_rpy:\n  - -0.05842069367664364\n\
      \  - 0.3406725841939135\n  - -0.3365332686484571\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_02'\nsegment:\n- 75\n- 323\nsamples: 249\n\
      duration_s: 2.0749683380126953\nscale: 1.450140774827042\nmeets_bars: true\n\
      min_within_fraction: 1.0\nfailed_bars: []\nslowdown_factor: 2.0413006339652013\n\
      arms:\n- trial: '62_02'\n  segment: 75-323\n  side: left\n  samples: 249\n \
      \ duration_s: 2.0749683380126953\n  scale: 1.450140774827042\n  within_pct:
      100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 6.826968921430001e-13\n\
      \  max_rot_residual_deg: 1.317652982232392e-13\n  branch: shoulder+ elbow- wrist+\n\
      \  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:
      0.6503069196437468\n  kinematic_step_error: 0.0002577662473464972\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.05358332401247212\n  max_step_index: 167\n  joint_jumps:
      0\n  elbow_mean_deg: 28.534318751526232\n  elbow_max_deg: 32.60058702608769\n\
      \  max_joint_speed_rad_s: 6.430096996990383\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 2.0413006339652013\n  min_abs_sin_wrist: 0.7128111386448526\n \
      \ min_abs_sin_elbow: 0.8831185866149619\n- trial: '62_02'\n  segment: 75-323\n\
      \  side: right\n  samples: 249\n  duration_s: 2.0749683380126953\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      6.56560179878793e-13\n  max_rot_residual_deg: 1.0455535264098503e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.7991776292633873\n  kinematic_step_error: 0.00013881169280224455\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.0363378174113933\n  max_step_index:
      225\n  joint_jumps: 0\n  elbow_mean_deg: 17.35982128088622\n  elbow_max_deg:
      29.816110116686545\n  max_joint_speed_rad_s: 4.360604626913384\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 1.384318929178852\n  min_abs_sin_wrist: 0.8610880484787706\n\
      \  min_abs_sin_elbow: 0.7985450645823853\n"
    hdrrt_ros/raw_bag: '62_02'
    hdrrt_ros/source: "file: 62_02.bvh\nsha256: d45a6b0891a93bba7c45cb357fb8789bf65f7572b545b356f36484ef299c34dc\n\
      trial: '62_02'\nrole: demonstration\ndescription: bolt tightening, wrench\n\
      database: CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz:
      120.00048000192001\nsource_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz:
      6.0\n  filter_order: 2\n  filter: true\n  remove_flips: true\n  skip_frames:
      1\n  unit_m: 0.05644444444444444\nhand_flips_removed:\n  left: 0\n  right: 0\n\
      task: assembly (approach phase of a bimanual bolt/screwing trial, rest to rest)\n\
      segment_samples:\n- 75\n- 323\nreach_samples:\n- 84\n- 315\nrest_to_rest:\n\
      \  rest_at_start: true\n  rest_at_end: false\n  start_speed_ratio: 0.079072\n\
      \  end_speed_ratio: 0.239666\n  peak_joint_speed_rad_s: 8.125876\n  params:\n\
      \    rest_fraction: 0.08\n    edge_fraction: 0.05\n    smoothing_samples: 9\n\
      \    max_settle_s: 0.5\n"
  duration:
    nanoseconds: 2066658735
  files:
  - duration:
      nanoseconds: 2066658735
    message_count: 249
    path: 62_02_approach.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 249
  relative_file_paths:
  - 62_02_approach.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 249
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

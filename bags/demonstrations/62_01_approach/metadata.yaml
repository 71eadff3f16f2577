rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_01.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666452\n  - 0.18354265777777304\n  - -0.0037634333333333614\n\
      \  upper_arm_m: 0.2979984444444444\n  forearm_m: 0.19953336888888887\nright:\n\
      \  shoulder:\n  - -0.012035366666666452\n  - -0.18354265777777304\n  - 0.003763433333333355\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_01'\nsegment:\n- 34\n- 285\nsamples: 252\n\
      duration_s: 2.0999679565429688\nscale: 1.4501407748270423\nmeets_bars: true\n\
      min_within_fraction: 1.0\nfailed_bars: []\nslowdown_factor: 1.319481400272219\n\
      arms:\n- trial: '62_01'\n  segment: 34-285\n  side: left\n  samples: 252\n \
      \ duration_s: 2.0999679565429688\n  scale: 1.4501407748270423\n  within_pct:
      100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 7.032629733738597e-13\n\
      \  max_rot_residual_deg: 1.2521808967048651e-13\n  branch: shoulder+ elbow-
      wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:
      0.6743745660183857\n  kinematic_step_error: 4.5681282068992877e-05\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.027649725864449692\n  max_step_index: 131\n  joint_jumps:
      0\n  elbow_mean_deg: 27.813771914069587\n  elbow_max_deg: 30.260390254286175\n\
      \  max_joint_speed_rad_s: 3.3180177326666516\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 1.0533389627513179\n  min_abs_sin_wrist: 0.7312000617294347\n \
      \ min_abs_sin_elbow: 0.8963256186300608\n- trial: '62_01'\n  segment: 34-285\n\
      \  side: right\n  samples: 252\n  duration_s: 2.0999679565429688\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      6.632726042485506e-13\n  max_rot_residual_deg: 9.883097089709892e-14\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.0960071144346446\n  kinematic_step_error: 9.479720493817576e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.034635858247826334\n  max_step_index:
      92\n  joint_jumps: 0\n  elbow_mean_deg: 23.87249235874079\n  elbow_max_deg:
      31.052105153934857\n  max_joint_speed_rad_s: 4.15636641085749\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 1.319481400272219\n  min_abs_sin_wrist: 0.8096539373170983\n\
      \  min_abs_sin_elbow: 0.9417306465341606\n"
    hdrrt_ros/raw_bag: '62_01'
    hdrrt_ros/source: "file: 62_01.bvh\nsha256: 63f9aad21ac5ba6ff387b071d5388f8e9bf6695a04810d8c49247c0702d063eb\n\
      trial: '62_01'\nrole: demonstration\ndescription: bolt loosening, wrench\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 12\ntask: assembly (approach phase
      of a bimanual bolt/screwing trial)\nsegment_samples:\n- 34\n- 285\n"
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
      type_description_hash: 
        RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
  version: 9

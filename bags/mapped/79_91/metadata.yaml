rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_91.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      -0.0058321222222222505\n  - 0.1915840155555534\n  - -0.0027770666666666723\n\
      \  upper_arm_m: 0.2698580666666667\n  forearm_m: 0.20241824444444445\nright:\n\
      \  shoulder:\n  - 0.005832122222222252\n  - -0.19158401555555343\n  - 0.002777066666666668\n\
      \  upper_arm_m: 0.25338644888888895\n  forearm_m: 0.20913231111111108\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_91'\nsegment: null\nsamples: 498\nduration_s:
      4.149936676025391\nscale: 1.5457933451472434\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 11.638692795167044\narms:\n- trial:
      '79_91'\n  segment: ''\n  side: left\n  samples: 498\n  duration_s: 4.149936676025391\n\
      \  scale: 1.5457933451472434\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.447602459741819e-13\n  max_rot_residual_deg: 9.869333438355113e-14\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      5\n  continuity_worst_ratio: 2.049686376730051\n  kinematic_step_error: 0.0028869681409362884\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.24192747317550856\n  max_step_index:
      232\n  joint_jumps: 0\n  elbow_mean_deg: 30.58983057150112\n  elbow_max_deg:
      39.85117599709146\n  max_joint_speed_rad_s: 29.031739770254298\n  max_speed_joint:
      left_shoulder_pan_joint\n  slowdown: 9.216425323890254\n  min_abs_sin_wrist:
      0.7187831727076314\n  min_abs_sin_elbow: 0.926462696635422\n- trial: '79_91'\n\
      \  segment: ''\n  side: right\n  samples: 498\n  duration_s: 4.149936676025391\n\
      \  scale: 1.5457933451472434\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.835728851042836e-13\n  max_rot_residual_deg: 1.4289022988304503e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      5\n  continuity_worst_ratio: 1.1774114276522372\n  kinematic_step_error: 0.0040967588669361165\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.3055110240737289\n  max_step_index:
      250\n  joint_jumps: 0\n  elbow_mean_deg: 35.75495069096364\n  elbow_max_deg:
      56.907776032667606\n  max_joint_speed_rad_s: 36.661882304776185\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 11.638692795167044\n  min_abs_sin_wrist: 0.38379128711222893\n\
      \  min_abs_sin_elbow: 0.7585135009239079\n"
    hdrrt_ros/raw_bag: '79_91'
    hdrrt_ros/source: "file: 79_91.bvh\nsha256: 4f4cf048cf9ebed3079484b6278d1e658e94894052ea848a8d938b826e4f52b6\n\
      trial: '79_91'\nrole: free\ndescription: football\ndatabase: CMU Graphics Lab
      Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\nsource_rate_hz:
      120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order: 2\n  filter:
      true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 4141650200
  files:
  - duration:
      nanoseconds: 4141650200
    message_count: 498
    path: 79_91.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 498
  relative_file_paths:
  - 79_91.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 498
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

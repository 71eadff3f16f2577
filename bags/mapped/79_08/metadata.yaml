rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_08.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      -0.0058321222222222375\n  - 0.19158401555555396\n  - -0.0027770666666666714\n\
      \  upper_arm_m: 0.2698580666666667\n  forearm_m: 0.20241824444444445\nright:\n\
      \  shoulder:\n  - 0.005832122222222239\n  - -0.19158401555555396\n  - 0.0027770666666666645\n\
      \  upper_arm_m: 0.25338644888888895\n  forearm_m: 0.2091323111111111\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_08'\nsegment: null\nsamples: 442\nduration_s:
      3.683277130126953\nscale: 1.5457933451472434\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 9.367081447344662\narms:\n- trial: '79_08'\n\
      \  segment: ''\n  side: left\n  samples: 442\n  duration_s: 3.683277130126953\n\
      \  scale: 1.5457933451472434\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.304854800243424e-13\n  max_rot_residual_deg: 9.251328230416734e-14\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9996140062543795\n  kinematic_step_error: 0.0015661693995703725\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.14730976772842475\n  max_step_index:
      239\n  joint_jumps: 0\n  elbow_mean_deg: 27.916910753247944\n  elbow_max_deg:
      42.85390475251138\n  max_joint_speed_rad_s: 17.677441863767534\n  max_speed_joint:
      left_shoulder_pan_joint\n  slowdown: 5.611886305957947\n  min_abs_sin_wrist:
      0.9605893885512261\n  min_abs_sin_elbow: 0.8272283844447316\n- trial: '79_08'\n\
      \  segment: ''\n  side: right\n  samples: 442\n  duration_s: 3.683277130126953\n\
      \  scale: 1.5457933451472434\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.93368778045034e-13\n  max_rot_residual_deg: 1.269834216043831e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      9\n  continuity_worst_ratio: 1.1115794041040425\n  kinematic_step_error: 0.00406819008128145\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.24588213607189902\n  max_step_index:
      321\n  joint_jumps: 0\n  elbow_mean_deg: 32.484727284702885\n  elbow_max_deg:
      41.5920663641869\n  max_joint_speed_rad_s: 29.50630655913568\n  max_speed_joint:
      right_shoulder_pan_joint\n  slowdown: 9.367081447344662\n  min_abs_sin_wrist:
      0.835674985737473\n  min_abs_sin_elbow: 0.718067788090899\n"
    hdrrt_ros/raw_bag: '79_08'
    hdrrt_ros/source: "file: 79_08.bvh\nsha256: b0ffb20f6029b7ef99b36a01fa3377ed11fea18cb02faf32491b4ad521c41c33\n\
      trial: '79_08'\nrole: free\ndescription: boxing\ndatabase: CMU Graphics Lab
      Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\nsource_rate_hz:
      120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order: 2\n  filter:
      true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 3674985409
  files:
  - duration:
      nanoseconds: 3674985409
    message_count: 442
    path: 79_08.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 442
  relative_file_paths:
  - 79_08.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 442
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

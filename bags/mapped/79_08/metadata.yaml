rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_69.bvh (hdrrt_calibrate:
      mean shoulders and segment lengths; hand alignment\n  onto the anatomical hand
      frame)'\nframe: 'thorax (REP-103: x forward, y left, z up; origin midway between
      the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  - -0.005832122222222295\n\
      \  - 0.19158401555555152\n  - -0.0027770666666666727\n  upper_arm_m: 0.2698580666666666\n\
      \  forearm_m: 0.20241824444444442\n  hand_alignment_rpy:\n  - -0.036158494026398154\n\
      \  - -0.5231059888153572\n  - 0.1348882814725204\nright:\n  shoulder:\n  - 0.0058321222222222895\n\
      \  - -0.19158401555555152\n  - 0.002777066666666666\n  upper_arm_m: 0.25338644888888895\n\
      \  forearm_m: 0.20913231111111108\n  hand_alignment_rpy:\n  - 0.048535196572951925\n\
      \  - -0.4374294169043202\n  - -0.21754206857807404\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_08'\nsegment: null\nsamples: 442\nduration_s:
      3.683277130126953\nscale: 1.5457933451472436\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 10.598327261734957\narms:\n- trial:
      '79_08'\n  segment: ''\n  side: left\n  samples: 442\n  duration_s: 3.683277130126953\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.961062950497062e-13\n  max_rot_residual_deg: 1.3013337717282205e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      6\n  continuity_worst_ratio: 1.4438275824798321\n  kinematic_step_error: 0.002909553842310532\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.1390266067541699\n  max_step_index:
      240\n  joint_jumps: 0\n  elbow_mean_deg: 30.17877390365975\n  elbow_max_deg:
      43.01533698479603\n  max_joint_speed_rad_s: 16.683447379704788\n  max_speed_joint:
      left_shoulder_pan_joint\n  slowdown: 5.296332501493583\n  min_abs_sin_wrist:
      0.6231193814274317\n  min_abs_sin_elbow: 0.4831710138255894\n- trial: '79_08'\n\
      \  segment: ''\n  side: right\n  samples: 442\n  duration_s: 3.683277130126953\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.787713834171536e-13\n  max_rot_residual_deg: 1.0135523187494241e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      3\n  continuity_worst_ratio: 1.0769598801462517\n  kinematic_step_error: 0.003107770674090513\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.27820184553248994\n  max_step_index:
      321\n  joint_jumps: 0\n  elbow_mean_deg: 26.92929044548973\n  elbow_max_deg:
      41.47998585270609\n  max_joint_speed_rad_s: 33.38473087446511\n  max_speed_joint:
      right_shoulder_pan_joint\n  slowdown: 10.598327261734957\n  min_abs_sin_wrist:
      0.8738501035385883\n  min_abs_sin_elbow: 0.7444158982443926\n"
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

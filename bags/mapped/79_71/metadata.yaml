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
    hdrrt_ros/mapping_report: "trial: '79_71'\nsegment: null\nsamples: 1079\nduration_s:
      8.99152946472168\nscale: 1.5457933451472436\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 1.681470928758566\narms:\n- trial: '79_71'\n\
      \  segment: ''\n  side: left\n  samples: 1079\n  duration_s: 8.99152946472168\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 5.782226546457897e-13\n  max_rot_residual_deg: 1.2920697567260725e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      13\n  continuity_worst_ratio: 1.0579896910296571\n  kinematic_step_error: 5.827071222518605e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.04413793837814417\n  max_step_index:
      937\n  joint_jumps: 0\n  elbow_mean_deg: 26.93822081076813\n  elbow_max_deg:
      34.68104647129482\n  max_joint_speed_rad_s: 5.296633425589483\n  max_speed_joint:
      left_wrist_2_joint\n  slowdown: 1.681470928758566\n  min_abs_sin_wrist: 0.6670047699406284\n\
      \  min_abs_sin_elbow: 0.7193612630849111\n- trial: '79_71'\n  segment: ''\n\
      \  side: right\n  samples: 1079\n  duration_s: 8.99152946472168\n  scale: 1.5457933451472436\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.68566686114951e-13\n  max_rot_residual_deg: 1.0396875204063238e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 1\n\
      \  continuity_worst_ratio: 1.0215603198644572\n  kinematic_step_error: 0.0003253222456128555\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.03678307503035594\n  max_step_index:
      713\n  joint_jumps: 0\n  elbow_mean_deg: 27.561731371834004\n  elbow_max_deg:
      39.38483667694859\n  max_joint_speed_rad_s: 4.414036356492391\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 1.4012813830134574\n  min_abs_sin_wrist: 0.6681901659840591\n\
      \  min_abs_sin_elbow: 0.6847385782071245\n"
    hdrrt_ros/raw_bag: '79_71'
    hdrrt_ros/source: "file: 79_71.bvh\nsha256: a74d9effc9cfc947225b2274a0641b681b4a3b63de0132256d15115d5fce8c04\n\
      trial: '79_71'\nrole: free\ndescription: sad\ndatabase: CMU Graphics Lab Motion
      Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\nsource_rate_hz:
      120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order: 2\n  filter:
      true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 8983297348
  files:
  - duration:
      nanoseconds: 8983297348
    message_count: 1079
    path: 79_71.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1079
  relative_file_paths:
  - 79_71.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1079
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

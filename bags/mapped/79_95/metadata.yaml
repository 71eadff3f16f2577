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
    hdrrt_ros/mapping_report: "trial: '79_95'\nsegment: null\nsamples: 945\nduration_s:
      7.874879837036133\nscale: 1.5457933451472436\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.439447016246293\narms:\n- trial: '79_95'\n\
      \  segment: ''\n  side: left\n  samples: 945\n  duration_s: 7.874879837036133\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 1.0007415106216803e-12\n  max_rot_residual_deg: 1.53346363085668e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      91\n  continuity_worst_ratio: 1.5361546753816622\n  kinematic_step_error: 0.0007828502260479243\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.09028410652930674\n  max_step_index:
      876\n  joint_jumps: 0\n  elbow_mean_deg: 28.20352758644984\n  elbow_max_deg:
      41.32175001561322\n  max_joint_speed_rad_s: 10.834258101175823\n  max_speed_joint:
      left_wrist_1_joint\n  slowdown: 3.439447016246293\n  min_abs_sin_wrist: 0.4509115563712614\n\
      \  min_abs_sin_elbow: 0.46051905406390664\n- trial: '79_95'\n  segment: ''\n\
      \  side: right\n  samples: 945\n  duration_s: 7.874879837036133\n  scale: 1.5457933451472436\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      9.43689570931383e-13\n  max_rot_residual_deg: 1.133358540118354e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 7\n\
      \  continuity_worst_ratio: 1.1846068424700174\n  kinematic_step_error: 0.0004125218185014076\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.0749057776013089\n  max_step_index:
      101\n  joint_jumps: 0\n  elbow_mean_deg: 21.884863001807016\n  elbow_max_deg:
      32.80165925293256\n  max_joint_speed_rad_s: 8.98883047082514\n  max_speed_joint:
      right_shoulder_lift_joint\n  slowdown: 2.853596974865124\n  min_abs_sin_wrist:
      0.7968786968385921\n  min_abs_sin_elbow: 0.823155617689398\n"
    hdrrt_ros/raw_bag: '79_95'
    hdrrt_ros/source: "file: 79_95.bvh\nsha256: a1b1a7b90bdaab7ab948da12a10a2c84562f8c6af94c1f501431d5687bb55e7d\n\
      trial: '79_95'\nrole: free\ndescription: rowing\ndatabase: CMU Graphics Lab
      Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\nsource_rate_hz:
      120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order: 2\n  filter:
      true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 7866635323
  files:
  - duration:
      nanoseconds: 7866635323
    message_count: 945
    path: 79_95.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 945
  relative_file_paths:
  - 79_95.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 945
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

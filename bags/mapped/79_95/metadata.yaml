rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_95.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      -0.0058321222222223095\n  - 0.19158401555555113\n  - -0.0027770666666666706\n\
      \  upper_arm_m: 0.2698580666666666\n  forearm_m: 0.20241824444444442\nright:\n\
      \  shoulder:\n  - 0.0058321222222223095\n  - -0.19158401555555113\n  - 0.00277706666666667\n\
      \  upper_arm_m: 0.2533864488888889\n  forearm_m: 0.20913231111111108\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_95'\nsegment: null\nsamples: 945\nduration_s:
      7.874879837036133\nscale: 1.5457933451472436\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.300838987903454\narms:\n- trial: '79_95'\n\
      \  segment: ''\n  side: left\n  samples: 945\n  duration_s: 7.874879837036133\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.270975252328749e-13\n  max_rot_residual_deg: 1.1438740660428026e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      17\n  continuity_worst_ratio: 1.092164243262844\n  kinematic_step_error: 0.0004874293168652765\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.08664570130381222\n  max_step_index:
      357\n  joint_jumps: 0\n  elbow_mean_deg: 32.755884172999735\n  elbow_max_deg:
      48.17307508733661\n  max_joint_speed_rad_s: 10.39764281189588\n  max_speed_joint:
      left_shoulder_lift_joint\n  slowdown: 3.300838987903454\n  min_abs_sin_wrist:
      0.8966440855229502\n  min_abs_sin_elbow: 0.7095631880726511\n- trial: '79_95'\n\
      \  segment: ''\n  side: right\n  samples: 945\n  duration_s: 7.874879837036133\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.382000022145453e-13\n  max_rot_residual_deg: 1.304124383925543e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.999976512259146\n  kinematic_step_error: 0.0004301004603901867\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07848413806503096\n  max_step_index:
      597\n  joint_jumps: 0\n  elbow_mean_deg: 32.13964016467351\n  elbow_max_deg:
      40.06134046700317\n  max_joint_speed_rad_s: 9.418240278745468\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.9899175488080854\n  min_abs_sin_wrist: 0.7993318011048018\n\
      \  min_abs_sin_elbow: 0.7930270099332467\n"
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

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_12.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666502\n  - 0.18354265777777395\n  - -0.0037634333333333566\n\
      \  upper_arm_m: 0.29799844444444445\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.012035366666666502\n  - -0.18354265777777395\n  - 0.00376343333333335\n\
      \  upper_arm_m: 0.29635308888888895\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_12'\nsegment: null\nsamples: 985\nduration_s:
      8.208208084106445\nscale: 1.4501407748270418\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.496293739817814\narms:\n- trial: '62_12'\n\
      \  segment: ''\n  side: left\n  samples: 985\n  duration_s: 8.208208084106445\n\
      \  scale: 1.4501407748270418\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.713178136967715e-13\n  max_rot_residual_deg: 1.3422779205199787e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9833167208282472\n  kinematic_step_error: 0.00029905163855870905\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.09177631025348987\n  max_step_index:
      281\n  joint_jumps: 0\n  elbow_mean_deg: 33.74550224859991\n  elbow_max_deg:
      45.252364264119\n  max_joint_speed_rad_s: 11.013325280426114\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.496293739817814\n  min_abs_sin_wrist: 0.6062969386250152\n\
      \  min_abs_sin_elbow: 0.6111211378860169\n- trial: '62_12'\n  segment: ''\n\
      \  side: right\n  samples: 985\n  duration_s: 8.208208084106445\n  scale: 1.4501407748270418\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.669175350334708e-13\n  max_rot_residual_deg: 1.1205197427966842e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 3\n\
      \  continuity_worst_ratio: 1.0135184927294631\n  kinematic_step_error: 0.00020944647105512274\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.04943600304285933\n  max_step_index:
      853\n  joint_jumps: 0\n  elbow_mean_deg: 25.137083536887083\n  elbow_max_deg:
      78.01019671468704\n  max_joint_speed_rad_s: 5.93241088654947\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 1.8833050433490381\n  min_abs_sin_wrist: 0.7362421317487461\n\
      \  min_abs_sin_elbow: 0.7772895683889486\n"
    hdrrt_ros/raw_bag: '62_12'
    hdrrt_ros/source: "file: 62_12.bvh\nsha256: 2e487b45c94ea6ec0d6f7b41af06f2ab671fce7a98bdd5e28a3d36d3fb641e90\n\
      trial: '62_12'\nrole: free_same_subject\ndescription: hard days drink\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 8199967384
  files:
  - duration:
      nanoseconds: 8199967384
    message_count: 985
    path: 62_12.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 985
  relative_file_paths:
  - 62_12.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 985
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

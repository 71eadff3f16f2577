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
    hdrrt_ros/mapping_report: "trial: '62_12'\nsegment: null\nsamples: 985\nduration_s:
      8.208208084106445\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.4962940923017047\narms:\n- trial:
      '62_12'\n  segment: ''\n  side: left\n  samples: 985\n  duration_s: 8.208208084106445\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.042234910606899e-13\n  max_rot_residual_deg: 1.301528094911703e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9833166665960248\n  kinematic_step_error: 0.00029905160398786135\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.09177631950605081\n  max_step_index:
      281\n  joint_jumps: 0\n  elbow_mean_deg: 33.74550370008309\n  elbow_max_deg:
      45.252363270582684\n  max_joint_speed_rad_s: 11.01332639075037\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.4962940923017047\n  min_abs_sin_wrist: 0.6062968035910195\n\
      \  min_abs_sin_elbow: 0.6111211674212191\n- trial: '62_12'\n  segment: ''\n\
      \  side: right\n  samples: 985\n  duration_s: 8.208208084106445\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.97218214573518e-13\n  max_rot_residual_deg: 1.0244683702064385e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 3\n\
      \  continuity_worst_ratio: 1.0135181973065963\n  kinematic_step_error: 0.00020944645791045585\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.04943601150590471\n  max_step_index:
      853\n  joint_jumps: 0\n  elbow_mean_deg: 25.137083023047925\n  elbow_max_deg:
      78.0101866650805\n  max_joint_speed_rad_s: 5.932411902130411\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 1.8833053657556862\n  min_abs_sin_wrist: 0.7362423755211781\n\
      \  min_abs_sin_elbow: 0.7772895159802211\n"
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

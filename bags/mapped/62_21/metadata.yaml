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
    hdrrt_ros/mapping_report: "trial: '62_21'\nsegment: null\nsamples: 3449\nduration_s:
      28.741228103637695\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 5.992060173599309\narms:\n- trial: '62_21'\n\
      \  segment: ''\n  side: left\n  samples: 3449\n  duration_s: 28.741228103637695\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.108895957933346e-13\n  max_rot_residual_deg: 1.3863944460681498e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      256\n  continuity_worst_ratio: 1.7916609402799464\n  kinematic_step_error: 0.001312526660612956\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.15728917947794807\n  max_step_index:
      264\n  joint_jumps: 0\n  elbow_mean_deg: 39.15865292556297\n  elbow_max_deg:
      54.34950092906801\n  max_joint_speed_rad_s: 18.87498954683782\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 5.992060173599309\n  min_abs_sin_wrist: 0.40729000325666864\n\
      \  min_abs_sin_elbow: 0.47639775931759437\n- trial: '62_21'\n  segment: ''\n\
      \  side: right\n  samples: 3449\n  duration_s: 28.741228103637695\n  scale:
      1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.368202481890594e-13\n  max_rot_residual_deg: 1.215294740413795e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 18\n\
      \  continuity_worst_ratio: 1.7061729922994013\n  kinematic_step_error: 0.0005939232786731007\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.12849331116090035\n  max_step_index:
      3141\n  joint_jumps: 0\n  elbow_mean_deg: 15.290243185414845\n  elbow_max_deg:
      41.18327020701503\n  max_joint_speed_rad_s: 15.419432621177872\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 4.895057974977102\n  min_abs_sin_wrist: 0.7692268863425387\n\
      \  min_abs_sin_elbow: 0.4490419537176292\n"
    hdrrt_ros/raw_bag: '62_21'
    hdrrt_ros/source: "file: 62_21.bvh\nsha256: d3f4cc9780557a73003d5eb3defd6feecbc05bd87bd995532c4171b931464b2d\n\
      trial: '62_21'\nrole: free_same_subject\ndescription: coiling a rope\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 28733218431
  files:
  - duration:
      nanoseconds: 28733218431
    message_count: 3449
    path: 62_21.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 3449
  relative_file_paths:
  - 62_21.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 3449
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

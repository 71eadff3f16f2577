rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_21.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.0120353666666661\n  - 0.18354265777777765\n  - -0.003763433333333147\n  upper_arm_m:
      0.2979984444444444\n  forearm_m: 0.1995333688888889\nright:\n  shoulder:\n \
      \ - -0.0120353666666661\n  - -0.18354265777777765\n  - 0.0037634333333331476\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999999\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_21'\nsegment: null\nsamples: 3449\nduration_s:
      28.741228103637695\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 5.992060791794388\narms:\n- trial: '62_21'\n\
      \  segment: ''\n  side: left\n  samples: 3449\n  duration_s: 28.741228103637695\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.216449660063518e-13\n  max_rot_residual_deg: 1.3945789322489492e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      256\n  continuity_worst_ratio: 1.7916611559283029\n  kinematic_step_error: 0.0013125268115795484\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.1572891957053213\n  max_step_index:
      264\n  joint_jumps: 0\n  elbow_mean_deg: 39.15865246474507\n  elbow_max_deg:
      54.349501177332186\n  max_joint_speed_rad_s: 18.874991494152322\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 5.992060791794388\n  min_abs_sin_wrist: 0.4072901058587175\n\
      \  min_abs_sin_elbow: 0.4763977007744623\n- trial: '62_21'\n  segment: ''\n\
      \  side: right\n  samples: 3449\n  duration_s: 28.741228103637695\n  scale:
      1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.675560052622147e-13\n  max_rot_residual_deg: 1.2380391445499233e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 18\n\
      \  continuity_worst_ratio: 1.706173337275578\n  kinematic_step_error: 0.0005939232970741899\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.1284933199771654\n  max_step_index:
      3141\n  joint_jumps: 0\n  elbow_mean_deg: 15.290237955728516\n  elbow_max_deg:
      41.183273942007865\n  max_joint_speed_rad_s: 15.419433679145822\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 4.895058310839944\n  min_abs_sin_wrist: 0.7692271072360942\n\
      \  min_abs_sin_elbow: 0.44904159567446333\n"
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

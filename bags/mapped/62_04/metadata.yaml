rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_04.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666351\n  - 0.1835426577777712\n  - -0.0037634333333333284\n \
      \ upper_arm_m: 0.29799844444444445\n  forearm_m: 0.19953336888888887\nright:\n\
      \  shoulder:\n  - -0.012035366666666355\n  - -0.1835426577777712\n  - 0.0037634333333333284\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999996\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_04'\nsegment: null\nsamples: 1353\nduration_s:
      11.27482795715332\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 5.798866996770817\narms:\n- trial: '62_04'\n\
      \  segment: ''\n  side: left\n  samples: 1353\n  duration_s: 11.27482795715332\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.088500492108189e-13\n  max_rot_residual_deg: 1.4572583877628516e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8000910402720484\n  kinematic_step_error: 0.00029912068774411925\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07402275777198186\n  max_step_index:
      169\n  joint_jumps: 0\n  elbow_mean_deg: 30.25833251946974\n  elbow_max_deg:
      31.69001289402375\n  max_joint_speed_rad_s: 8.882866474423627\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.8199576109281357\n  min_abs_sin_wrist: 0.6391539316997258\n\
      \  min_abs_sin_elbow: 0.9355856791327026\n- trial: '62_04'\n  segment: ''\n\
      \  side: right\n  samples: 1353\n  duration_s: 11.27482795715332\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.689977739869275e-13\n  max_rot_residual_deg: 1.1159453263567917e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.8667940943368069\n  kinematic_step_error: 0.0007616603987407073\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.15221793596841593\n  max_step_index:
      514\n  joint_jumps: 0\n  elbow_mean_deg: 24.17764518597346\n  elbow_max_deg:
      39.72266340928323\n  max_joint_speed_rad_s: 18.266431039828074\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 5.798866996770817\n  min_abs_sin_wrist: 0.86845990110275\n\
      \  min_abs_sin_elbow: 0.7477756232497146\n"
    hdrrt_ros/raw_bag: '62_04'
    hdrrt_ros/source: "file: 62_04.bvh\nsha256: f4d67354ee362d5b6dacfe4a79ae955aaee492bacd061aa1def435837ead5d96\n\
      trial: '62_04'\nrole: extra_screwing\ndescription: screwing\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 11266621828
  files:
  - duration:
      nanoseconds: 11266621828
    message_count: 1353
    path: 62_04.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1353
  relative_file_paths:
  - 62_04.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1353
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

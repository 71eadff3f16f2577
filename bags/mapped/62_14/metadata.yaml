rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_14.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666767\n  - 0.1835426577777781\n  - -0.003763433333333347\n  upper_arm_m:
      0.29799844444444445\n  forearm_m: 0.19953336888888892\nright:\n  shoulder:\n\
      \  - -0.012035366666666767\n  - -0.1835426577777781\n  - 0.003763433333333345\n\
      \  upper_arm_m: 0.29635308888888895\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_14'\nsegment: null\nsamples: 674\nduration_s:
      5.616580963134766\nscale: 1.4501407748270418\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.1540592128016565\narms:\n- trial:
      '62_14'\n  segment: ''\n  side: left\n  samples: 674\n  duration_s: 5.616580963134766\n\
      \  scale: 1.4501407748270418\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.577068802788021e-13\n  max_rot_residual_deg: 1.3850256629600572e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9418623830092221\n  kinematic_step_error: 7.124600579714002e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.04748839436947794\n  max_step_index:
      440\n  joint_jumps: 0\n  elbow_mean_deg: 27.705828953131455\n  elbow_max_deg:
      34.812832061282045\n  max_joint_speed_rad_s: 5.698694279511296\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 1.809109295082951\n  min_abs_sin_wrist: 0.6578400765317455\n\
      \  min_abs_sin_elbow: 0.6898455254845469\n- trial: '62_14'\n  segment: ''\n\
      \  side: right\n  samples: 674\n  duration_s: 5.616580963134766\n  scale: 1.4501407748270418\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.114312260401321e-13\n  max_rot_residual_deg: 1.0358264470032444e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.8817568869709155\n  kinematic_step_error: 0.00027588405152388656\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.05654319154224563\n  max_step_index:
      150\n  joint_jumps: 0\n  elbow_mean_deg: 21.52783543470307\n  elbow_max_deg:
      31.613139060498845\n  max_joint_speed_rad_s: 6.785286520325218\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.1540592128016565\n  min_abs_sin_wrist: 0.8245383564860223\n\
      \  min_abs_sin_elbow: 0.808965461834029\n"
    hdrrt_ros/raw_bag: '62_14'
    hdrrt_ros/source: "file: 62_14.bvh\nsha256: 7b66c4d547f58a6211032db59e0564e23d77be6206511f65943502106e591b97\n\
      trial: '62_14'\nrole: task_umbrella\ndescription: opening umbrella\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 2\n  right: 0\n"
  duration:
    nanoseconds: 5608310938
  files:
  - duration:
      nanoseconds: 5608310938
    message_count: 674
    path: 62_14.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 674
  relative_file_paths:
  - 62_14.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 674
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

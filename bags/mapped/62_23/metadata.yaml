rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_23.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666507\n  - 0.18354265777777426\n  - -0.003763433333333361\n \
      \ upper_arm_m: 0.29799844444444445\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.01203536666666651\n  - -0.18354265777777426\n  - 0.00376343333333335\n\
      \  upper_arm_m: 0.29635308888888884\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_23'\nsegment: null\nsamples: 955\nduration_s:
      7.958211898803711\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 4.079998921726049\narms:\n- trial: '62_23'\n\
      \  segment: ''\n  side: left\n  samples: 955\n  duration_s: 7.958211898803711\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.29219596002683e-13\n  max_rot_residual_deg: 1.3350414385771653e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.924184026476447\n  kinematic_step_error: 0.0004308526538415987\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.10709833747943209\n  max_step_index:
      171\n  joint_jumps: 0\n  elbow_mean_deg: 30.00804744464904\n  elbow_max_deg:
      36.59745937656699\n  max_joint_speed_rad_s: 12.851996603437055\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 4.079998921726049\n  min_abs_sin_wrist: 0.7078851090613056\n\
      \  min_abs_sin_elbow: 0.8357509996431595\n- trial: '62_23'\n  segment: ''\n\
      \  side: right\n  samples: 955\n  duration_s: 7.958211898803711\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.337074528450333e-13\n  max_rot_residual_deg: 1.0154453182155526e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.9639996621006728\n  kinematic_step_error: 0.0002432453651429228\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06523834548992191\n  max_step_index:
      63\n  joint_jumps: 0\n  elbow_mean_deg: 21.88105496272664\n  elbow_max_deg:
      38.84907364926743\n  max_joint_speed_rad_s: 7.82872091559171\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.4853082271719713\n  min_abs_sin_wrist: 0.7362594659435834\n\
      \  min_abs_sin_elbow: 0.7621251251309675\n"
    hdrrt_ros/raw_bag: '62_23'
    hdrrt_ros/source: "file: 62_23.bvh\nsha256: 48a6ce8a4c12792c415d4ce182694d8f6a792e85eec79c42e69a64ae24bc549a\n\
      trial: '62_23'\nrole: task_bolt_wrench\ndescription: bolt tightening\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 7949968338
  files:
  - duration:
      nanoseconds: 7949968338
    message_count: 955
    path: 62_23.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 955
  relative_file_paths:
  - 62_23.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 955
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

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_13.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666401\n  - 0.18354265777777173\n  - -0.0037634333333333345\n\
      \  upper_arm_m: 0.2979984444444444\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.012035366666666398\n  - -0.18354265777777173\n  - 0.0037634333333333315\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999999\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_13'\nsegment: null\nsamples: 1264\nduration_s:
      10.533172607421875\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.248213830123396\narms:\n- trial: '62_13'\n\
      \  segment: ''\n  side: left\n  samples: 1264\n  duration_s: 10.533172607421875\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 9.040822243568019e-13\n  max_rot_residual_deg: 1.438124297938053e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      10\n  continuity_worst_ratio: 1.1230998977480326\n  kinematic_step_error: 0.0004615820654033276\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.08526431199073548\n  max_step_index:
      614\n  joint_jumps: 0\n  elbow_mean_deg: 30.301472690644395\n  elbow_max_deg:
      40.95452288898602\n  max_joint_speed_rad_s: 10.231873564888698\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.248213830123396\n  min_abs_sin_wrist: 0.5709295971030628\n\
      \  min_abs_sin_elbow: 0.6367429652773836\n- trial: '62_13'\n  segment: ''\n\
      \  side: right\n  samples: 1264\n  duration_s: 10.533172607421875\n  scale:
      1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.1773032027145e-13\n  max_rot_residual_deg: 1.1867827567572174e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 16\n\
      \  continuity_worst_ratio: 1.3585873369787398\n  kinematic_step_error: 0.000182079488084719\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.0497434397185188\n  max_step_index:
      425\n  joint_jumps: 0\n  elbow_mean_deg: 20.197849445990393\n  elbow_max_deg:
      36.1099934254105\n  max_joint_speed_rad_s: 5.969303850570562\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 1.895017095419226\n  min_abs_sin_wrist: 0.7941049330045451\n\
      \  min_abs_sin_elbow: 0.5760134837030516\n"
    hdrrt_ros/raw_bag: '62_13'
    hdrrt_ros/source: "file: 62_13.bvh\nsha256: 17c667c96592dc21358613291bdc700a2bca9d66508d8338f224c2e1acdec090\n\
      trial: '62_13'\nrole: free_same_subject\ndescription: moving a stool\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 10524958134
  files:
  - duration:
      nanoseconds: 10524958134
    message_count: 1264
    path: 62_13.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1264
  relative_file_paths:
  - 62_13.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1264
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

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_02.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666472\n  - 0.18354265777777343\n  - -0.003763433333333358\n \
      \ upper_arm_m: 0.29799844444444445\n  forearm_m: 0.19953336888888892\nright:\n\
      \  shoulder:\n  - -0.012035366666666472\n  - -0.18354265777777343\n  - 0.0037634333333333575\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_02'\nsegment:\n- 84\n- 315\nsamples: 232\n\
      duration_s: 1.9333038330078125\nscale: 1.450140774827042\nmeets_bars: true\n\
      min_within_fraction: 1.0\nfailed_bars: []\nslowdown_factor: 2.0413008919842417\n\
      arms:\n- trial: '62_02'\n  segment: 84-315\n  side: left\n  samples: 232\n \
      \ duration_s: 1.9333038330078125\n  scale: 1.450140774827042\n  within_pct:
      100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 7.473417450352271e-13\n\
      \  max_rot_residual_deg: 1.129992487639903e-13\n  branch: shoulder+ elbow- wrist+\n\
      \  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:
      0.6503070122409258\n  kinematic_step_error: 0.0002577662945340872\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.05358333078536859\n  max_step_index: 158\n  joint_jumps:
      0\n  elbow_mean_deg: 28.494013238210666\n  elbow_max_deg: 32.60058843476482\n\
      \  max_joint_speed_rad_s: 6.430097809750361\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 2.0413008919842417\n  min_abs_sin_wrist: 0.7128110944849169\n \
      \ min_abs_sin_elbow: 0.8831185810714514\n- trial: '62_02'\n  segment: 84-315\n\
      \  side: right\n  samples: 232\n  duration_s: 1.9333038330078125\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.256992190338329e-13\n  max_rot_residual_deg: 1.0840860860608698e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.7991776491039355\n  kinematic_step_error: 0.00013881170449899058\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.03633781285057225\n  max_step_index:
      216\n  joint_jumps: 0\n  elbow_mean_deg: 16.831954521080064\n  elbow_max_deg:
      29.457880369625983\n  max_joint_speed_rad_s: 4.360604079606506\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 1.3843187554306369\n  min_abs_sin_wrist: 0.861087955795653\n\
      \  min_abs_sin_elbow: 0.7985450058439699\n"
    hdrrt_ros/raw_bag: '62_02'
    hdrrt_ros/source: "file: 62_02.bvh\nsha256: d45a6b0891a93bba7c45cb357fb8789bf65f7572b545b356f36484ef299c34dc\n\
      trial: '62_02'\nrole: demonstration\ndescription: bolt tightening, wrench\n\
      database: CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz:
      120.00048000192001\nsource_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz:
      6.0\n  filter_order: 2\n  filter: true\n  remove_flips: true\n  skip_frames:
      1\n  unit_m: 0.05644444444444444\nhand_flips_removed:\n  left: 0\n  right: 0\n\
      task: assembly (approach phase of a bimanual bolt/screwing trial)\nsegment_samples:\n\
      - 84\n- 315\n"
  duration:
    nanoseconds: 1924992323
  files:
  - duration:
      nanoseconds: 1924992323
    message_count: 232
    path: 62_02_approach.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 232
  relative_file_paths:
  - 62_02_approach.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 232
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

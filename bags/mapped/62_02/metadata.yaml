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
    hdrrt_ros/mapping_report: "trial: '62_02'\nsegment: null\nsamples: 1040\nduration_s:
      8.666534423828125\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.093237545037272\narms:\n- trial: '62_02'\n\
      \  segment: ''\n  side: left\n  samples: 1040\n  duration_s: 8.666534423828125\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.044942488541625e-13\n  max_rot_residual_deg: 1.3900152026578283e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      2\n  continuity_worst_ratio: 1.173336717420385\n  kinematic_step_error: 0.0002577662473464972\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.05358332401247212\n  max_step_index:
      242\n  joint_jumps: 0\n  elbow_mean_deg: 32.56660334140081\n  elbow_max_deg:
      38.044264651057986\n  max_joint_speed_rad_s: 6.430096996990383\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.0413006339652013\n  min_abs_sin_wrist: 0.5196488186982107\n\
      \  min_abs_sin_elbow: 0.8831185866149619\n- trial: '62_02'\n  segment: ''\n\
      \  side: right\n  samples: 1040\n  duration_s: 8.666534423828125\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.796998294266733e-13\n  max_rot_residual_deg: 1.0455535264098503e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 1\n\
      \  continuity_worst_ratio: 1.031338071401693\n  kinematic_step_error: 0.00013881169280224455\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.05494664712513675\n  max_step_index:
      457\n  joint_jumps: 0\n  elbow_mean_deg: 17.75242641947348\n  elbow_max_deg:
      34.93576729467004\n  max_joint_speed_rad_s: 6.593698266867406\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.093237545037272\n  min_abs_sin_wrist: 0.8610880484787706\n\
      \  min_abs_sin_elbow: 0.7985450645823853\n"
    hdrrt_ros/raw_bag: '62_02'
    hdrrt_ros/source: "file: 62_02.bvh\nsha256: d45a6b0891a93bba7c45cb357fb8789bf65f7572b545b356f36484ef299c34dc\n\
      trial: '62_02'\nrole: task_bolt_wrench\ndescription: bolt tightening, wrench\n\
      database: CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz:
      120.00048000192001\nsource_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz:
      6.0\n  filter_order: 2\n  filter: true\n  remove_flips: true\n  skip_frames:
      1\n  unit_m: 0.05644444444444444\nhand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 8658298731
  files:
  - duration:
      nanoseconds: 8658298731
    message_count: 1040
    path: 62_02.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1040
  relative_file_paths:
  - 62_02.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1040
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

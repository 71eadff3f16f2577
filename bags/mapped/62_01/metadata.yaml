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
    hdrrt_ros/mapping_report: "trial: '62_01'\nsegment: null\nsamples: 1082\nduration_s:
      9.016529083251953\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.5972433469133094\narms:\n- trial:
      '62_01'\n  segment: ''\n  side: left\n  samples: 1082\n  duration_s: 9.016529083251953\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.9118605913809e-13\n  max_rot_residual_deg: 1.3982479111129144e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8318430783842926\n  kinematic_step_error: 0.00010377122022380566\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.049464205393979555\n  max_step_index:
      986\n  joint_jumps: 0\n  elbow_mean_deg: 31.68162962188587\n  elbow_max_deg:
      37.00128640625215\n  max_joint_speed_rad_s: 5.9357952203247315\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 1.8843794350237244\n  min_abs_sin_wrist: 0.7095256127010634\n\
      \  min_abs_sin_elbow: 0.87790363332323\n- trial: '62_01'\n  segment: ''\n  side:
      right\n  samples: 1082\n  duration_s: 9.016529083251953\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.15749512893306e-13\n  max_rot_residual_deg: 1.1684768375205745e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.0960071587270908\n  kinematic_step_error: 0.0003100338696476001\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06817659754827954\n  max_step_index:
      605\n  joint_jumps: 0\n  elbow_mean_deg: 14.543274938491034\n  elbow_max_deg:
      31.052106032796623\n  max_joint_speed_rad_s: 8.181316542776925\n  max_speed_joint:
      right_wrist_2_joint\n  slowdown: 2.5972433469133094\n  min_abs_sin_wrist: 0.6773456175511318\n\
      \  min_abs_sin_elbow: 0.7922982448901363\n"
    hdrrt_ros/raw_bag: '62_01'
    hdrrt_ros/source: "file: 62_01.bvh\nsha256: 63f9aad21ac5ba6ff387b071d5388f8e9bf6695a04810d8c49247c0702d063eb\n\
      trial: '62_01'\nrole: task_bolt_wrench\ndescription: bolt loosening, wrench\n\
      database: CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz:
      120.00048000192001\nsource_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz:
      6.0\n  filter_order: 2\n  filter: true\n  remove_flips: true\n  skip_frames:
      1\n  unit_m: 0.05644444444444444\nhand_flips_removed:\n  left: 0\n  right: 12\n"
  duration:
    nanoseconds: 9008297205
  files:
  - duration:
      nanoseconds: 9008297205
    message_count: 1082
    path: 62_01.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1082
  relative_file_paths:
  - 62_01.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1082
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

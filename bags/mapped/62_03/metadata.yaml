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
    hdrrt_ros/mapping_report: "trial: '62_03'\nsegment: null\nsamples: 1377\nduration_s:
      11.474824905395508\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 15.842717158018903\narms:\n- trial:
      '62_03'\n  segment: ''\n  side: left\n  samples: 1377\n  duration_s: 11.474824905395508\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.899114524108742e-13\n  max_rot_residual_deg: 1.48326921146006e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      6\n  continuity_worst_ratio: 2.7093430515114147\n  kinematic_step_error: 0.007266444246532232\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.4158649797051648\n  max_step_index:
      147\n  joint_jumps: 0\n  elbow_mean_deg: 28.721796172819953\n  elbow_max_deg:
      43.21910878381787\n  max_joint_speed_rad_s: 49.90455904775954\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 15.842717158018903\n  min_abs_sin_wrist: 0.16075124038042338\n\
      \  min_abs_sin_elbow: 0.8538862694500767\n- trial: '62_03'\n  segment: ''\n\
      \  side: right\n  samples: 1377\n  duration_s: 11.474824905395508\n  scale:
      1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.459761032879693e-13\n  max_rot_residual_deg: 1.1911432063442604e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 29\n\
      \  continuity_worst_ratio: 1.690379561479778\n  kinematic_step_error: 0.0004355443643175497\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06226429913155762\n  max_step_index:
      368\n  joint_jumps: 0\n  elbow_mean_deg: 22.623612348891097\n  elbow_max_deg:
      40.25275298475212\n  max_joint_speed_rad_s: 7.471829906863374\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.372009494242341\n  min_abs_sin_wrist: 0.8561658118358934\n\
      \  min_abs_sin_elbow: 0.29219551501568514\n"
    hdrrt_ros/raw_bag: '62_03'
    hdrrt_ros/source: "file: 62_03.bvh\nsha256: b6716408b39646d2367fc827babf055b132a433674027153d7a34761d36d5988\n\
      trial: '62_03'\nrole: free_same_subject\ndescription: sawing, hand saw\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 11466620922
  files:
  - duration:
      nanoseconds: 11466620922
    message_count: 1377
    path: 62_03.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1377
  relative_file_paths:
  - 62_03.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1377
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

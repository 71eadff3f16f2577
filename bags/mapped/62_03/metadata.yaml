rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_03.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666346\n  - 0.1835426577777711\n  - -0.003763433333333315\n  upper_arm_m:
      0.2979984444444444\n  forearm_m: 0.19953336888888884\nright:\n  shoulder:\n\
      \  - -0.012035366666666346\n  - -0.1835426577777711\n  - 0.003763433333333314\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999999\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_03'\nsegment: null\nsamples: 1377\nduration_s:
      11.474824905395508\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 15.842713945153479\narms:\n- trial:
      '62_03'\n  segment: ''\n  side: left\n  samples: 1377\n  duration_s: 11.474824905395508\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.78147111669024e-13\n  max_rot_residual_deg: 1.4680726318048734e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      6\n  continuity_worst_ratio: 2.7093425020630764\n  kinematic_step_error: 0.007266441376481751\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.4158648953687343\n  max_step_index:
      147\n  joint_jumps: 0\n  elbow_mean_deg: 28.721796181028495\n  elbow_max_deg:
      43.219105456331995\n  max_joint_speed_rad_s: 49.904548927233456\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 15.842713945153479\n  min_abs_sin_wrist: 0.16075121379705723\n\
      \  min_abs_sin_elbow: 0.8538862478628937\n- trial: '62_03'\n  segment: ''\n\
      \  side: right\n  samples: 1377\n  duration_s: 11.474824905395508\n  scale:
      1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.270975252328749e-13\n  max_rot_residual_deg: 1.1115174049639667e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 29\n\
      \  continuity_worst_ratio: 1.6903801348934744\n  kinematic_step_error: 0.0004355443633448605\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06226430177159337\n  max_step_index:
      368\n  joint_jumps: 0\n  elbow_mean_deg: 22.623612299241394\n  elbow_max_deg:
      40.25275119055118\n  max_joint_speed_rad_s: 7.471830223672498\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.372009594816666\n  min_abs_sin_wrist: 0.8561657522894535\n\
      \  min_abs_sin_elbow: 0.29219528282930174\n"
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

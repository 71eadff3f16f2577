rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_69.bvh (hdrrt_calibrate:
      mean shoulders and segment lengths; hand alignment\n  onto the anatomical hand
      frame)'\nframe: 'thorax (REP-103: x forward, y left, z up; origin midway between
      the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  - -0.005832122222222295\n\
      \  - 0.19158401555555152\n  - -0.0027770666666666727\n  upper_arm_m: 0.2698580666666666\n\
      \  forearm_m: 0.20241824444444442\n  hand_alignment_rpy:\n  - -0.036158494026398154\n\
      \  - -0.5231059888153572\n  - 0.1348882814725204\nright:\n  shoulder:\n  - 0.0058321222222222895\n\
      \  - -0.19158401555555152\n  - 0.002777066666666666\n  upper_arm_m: 0.25338644888888895\n\
      \  forearm_m: 0.20913231111111108\n  hand_alignment_rpy:\n  - 0.048535196572951925\n\
      \  - -0.4374294169043202\n  - -0.21754206857807404\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_69'\nsegment: null\nsamples: 817\nduration_s:
      6.808229446411133\nscale: 1.5457933451472436\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 11.660763924343907\narms:\n- trial:
      '79_69'\n  segment: ''\n  side: left\n  samples: 817\n  duration_s: 6.808229446411133\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.890150443143123e-13\n  max_rot_residual_deg: 1.2479371491345028e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      14\n  continuity_worst_ratio: 1.3162623015522499\n  kinematic_step_error: 0.004177257905667648\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.3060903823741805\n  max_step_index:
      657\n  joint_jumps: 0\n  elbow_mean_deg: 25.19335522398017\n  elbow_max_deg:
      41.75568536585121\n  max_joint_speed_rad_s: 36.731406361683305\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 11.660763924343907\n  min_abs_sin_wrist: 0.4099914632481433\n\
      \  min_abs_sin_elbow: 0.7830268893335662\n- trial: '79_69'\n  segment: ''\n\
      \  side: right\n  samples: 817\n  duration_s: 6.808229446411133\n  scale: 1.5457933451472436\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.273126855870158e-13\n  max_rot_residual_deg: 9.998611897756039e-14\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 8\n\
      \  continuity_worst_ratio: 1.5548806750428457\n  kinematic_step_error: 0.002836319344782604\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.2682759012329812\n  max_step_index:
      511\n  joint_jumps: 0\n  elbow_mean_deg: 23.595853933403866\n  elbow_max_deg:
      46.86441589031467\n  max_joint_speed_rad_s: 32.19359938329989\n  max_speed_joint:
      right_shoulder_pan_joint\n  slowdown: 10.220190280412664\n  min_abs_sin_wrist:
      0.8200272011211571\n  min_abs_sin_elbow: 0.8302225889487566\n"
    hdrrt_ros/raw_bag: '79_69'
    hdrrt_ros/source: "file: 79_69.bvh\nsha256: 35c5a46c0d1042b4eb4c0c0d5e71319abb39b50b4587b10202127ee1cb1ef579\n\
      trial: '79_69'\nrole: free\ndescription: very happy\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 6799973011
  files:
  - duration:
      nanoseconds: 6799973011
    message_count: 817
    path: 79_69.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 817
  relative_file_paths:
  - 79_69.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 817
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

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_19.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666776\n  - 0.1835426577777781\n  - -0.0037634333333333514\n \
      \ upper_arm_m: 0.29799844444444445\n  forearm_m: 0.19953336888888887\nright:\n\
      \  shoulder:\n  - -0.01203536666666678\n  - -0.1835426577777781\n  - 0.003763433333333346\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999996\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_19'\nsegment: null\nsamples: 659\nduration_s:
      5.491582870483398\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.3734267578181836\narms:\n- trial:
      '62_19'\n  segment: ''\n  side: left\n  samples: 659\n  duration_s: 5.491582870483398\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.488863730937846e-13\n  max_rot_residual_deg: 1.3047196487257735e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      7\n  continuity_worst_ratio: 1.2016042092058619\n  kinematic_step_error: 0.0001327936489586458\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.04932555555856766\n  max_step_index:
      397\n  joint_jumps: 0\n  elbow_mean_deg: 27.942045633588496\n  elbow_max_deg:
      38.223402439282395\n  max_joint_speed_rad_s: 5.919156986195999\n  max_speed_joint:
      left_wrist_1_joint\n  slowdown: 1.8790974559352378\n  min_abs_sin_wrist: 0.6451868765729769\n\
      \  min_abs_sin_elbow: 0.7529590431669382\n- trial: '62_19'\n  segment: ''\n\
      \  side: right\n  samples: 659\n  duration_s: 5.491582870483398\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.506373593773301e-13\n  max_rot_residual_deg: 1.1045274675908278e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.9744698617178351\n  kinematic_step_error: 0.0003217492705208479\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06230150173274818\n  max_step_index:
      378\n  joint_jumps: 0\n  elbow_mean_deg: 24.751253092767268\n  elbow_max_deg:
      35.77612063082034\n  max_joint_speed_rad_s: 7.476294287127278\n  max_speed_joint:
      right_elbow_joint\n  slowdown: 2.3734267578181836\n  min_abs_sin_wrist: 0.878614684293872\n\
      \  min_abs_sin_elbow: 0.5783360769088876\n"
    hdrrt_ros/raw_bag: '62_19'
    hdrrt_ros/source: "file: 62_19.bvh\nsha256: 1b83bba9ece96de4f23885249c100fd8066613578db5650d7f0b90cb0453e568\n\
      trial: '62_19'\nrole: extra_box\ndescription: opening a box\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 5483311415
  files:
  - duration:
      nanoseconds: 5483311415
    message_count: 659
    path: 62_19.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 659
  relative_file_paths:
  - 62_19.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 659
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

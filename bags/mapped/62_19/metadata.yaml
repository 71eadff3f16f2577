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
    hdrrt_ros/mapping_report: "trial: '62_19'\nsegment: null\nsamples: 659\nduration_s:
      5.491582870483398\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.3734266638058292\narms:\n- trial:
      '62_19'\n  segment: ''\n  side: left\n  samples: 659\n  duration_s: 5.491582870483398\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.770668172438905e-13\n  max_rot_residual_deg: 1.426143881776977e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      7\n  continuity_worst_ratio: 1.2016041609948596\n  kinematic_step_error: 0.00013279365317512258\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.0493255584097998\n  max_step_index:
      397\n  joint_jumps: 0\n  elbow_mean_deg: 27.94204835605946\n  elbow_max_deg:
      38.22340267764652\n  max_joint_speed_rad_s: 5.919157328349077\n  max_speed_joint:
      left_wrist_1_joint\n  slowdown: 1.8790975645552626\n  min_abs_sin_wrist: 0.6451867988925416\n\
      \  min_abs_sin_elbow: 0.7529590780581957\n- trial: '62_19'\n  segment: ''\n\
      \  side: right\n  samples: 659\n  duration_s: 5.491582870483398\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.855367300016406e-13\n  max_rot_residual_deg: 1.1094677885819982e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.9744698538095665\n  kinematic_step_error: 0.00032174925017468774\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.062301499264961535\n  max_step_index:
      378\n  joint_jumps: 0\n  elbow_mean_deg: 24.75125587519228\n  elbow_max_deg:
      35.776123819843455\n  max_joint_speed_rad_s: 7.476293990988362\n  max_speed_joint:
      right_elbow_joint\n  slowdown: 2.3734266638058292\n  min_abs_sin_wrist: 0.878614851678284\n\
      \  min_abs_sin_elbow: 0.5783360780366362\n"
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

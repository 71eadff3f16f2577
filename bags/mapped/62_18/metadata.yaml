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
    hdrrt_ros/mapping_report: "trial: '62_18'\nsegment: null\nsamples: 565\nduration_s:
      4.708261489868164\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.2656161982352008\narms:\n- trial:
      '62_18'\n  segment: ''\n  side: left\n  samples: 565\n  duration_s: 4.708261489868164\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.108895957933346e-13\n  max_rot_residual_deg: 1.4457591244862725e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8676637195065429\n  kinematic_step_error: 0.00016705796488164488\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.08572111718326991\n  max_step_index:
      241\n  joint_jumps: 0\n  elbow_mean_deg: 26.262890177809137\n  elbow_max_deg:
      34.45900026554032\n  max_joint_speed_rad_s: 10.286691024440882\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.2656161982352008\n  min_abs_sin_wrist: 0.699735380765508\n\
      \  min_abs_sin_elbow: 0.683867423241508\n- trial: '62_18'\n  segment: ''\n \
      \ side: right\n  samples: 565\n  duration_s: 4.708261489868164\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.259024953699689e-13\n  max_rot_residual_deg: 1.0566383299000676e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.9862339616145124\n  kinematic_step_error: 0.00037634280073076923\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07000081185655826\n  max_step_index:
      201\n  joint_jumps: 0\n  elbow_mean_deg: 26.32748773804645\n  elbow_max_deg:
      37.48939938355417\n  max_joint_speed_rad_s: 8.400225600057501\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.6667382857325403\n  min_abs_sin_wrist: 0.8667488535306435\n\
      \  min_abs_sin_elbow: 0.7045523546075166\n"
    hdrrt_ros/raw_bag: '62_18'
    hdrrt_ros/source: "file: 62_18.bvh\nsha256: e6493879dd2d1e7821ea14e96dd62fd08f8d2438bdcd3079e9b9bd0172f91f24\n\
      trial: '62_18'\nrole: extra_box\ndescription: closing a box\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 4699981451
  files:
  - duration:
      nanoseconds: 4699981451
    message_count: 565
    path: 62_18.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 565
  relative_file_paths:
  - 62_18.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 565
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

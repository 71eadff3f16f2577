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
    hdrrt_ros/mapping_report: "trial: '62_22'\nsegment: null\nsamples: 1056\nduration_s:
      8.79986572265625\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 12.08462089428326\narms:\n- trial: '62_22'\n\
      \  segment: ''\n  side: left\n  samples: 1056\n  duration_s: 8.79986572265625\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.794141727658946e-13\n  max_rot_residual_deg: 1.3792390205394534e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      11\n  continuity_worst_ratio: 1.6674159920212321\n  kinematic_step_error: 0.0038864789305830885\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.317216458062056\n  max_step_index:
      505\n  joint_jumps: 0\n  elbow_mean_deg: 26.63014248676615\n  elbow_max_deg:
      51.08505780416707\n  max_joint_speed_rad_s: 38.06655581699227\n  max_speed_joint:
      left_wrist_1_joint\n  slowdown: 12.08462089428326\n  min_abs_sin_wrist: 0.2505388996178851\n\
      \  min_abs_sin_elbow: 0.561835063958107\n- trial: '62_22'\n  segment: ''\n \
      \ side: right\n  samples: 1056\n  duration_s: 8.79986572265625\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.897241697207936e-13\n  max_rot_residual_deg: 1.0676635947782745e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 4\n\
      \  continuity_worst_ratio: 1.218802658085871\n  kinematic_step_error: 0.0013496230329678794\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.19357939438819294\n  max_step_index:
      519\n  joint_jumps: 0\n  elbow_mean_deg: 23.710350931369348\n  elbow_max_deg:
      33.667795347512296\n  max_joint_speed_rad_s: 23.22988178644928\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 7.374565646491835\n  min_abs_sin_wrist: 0.6590585529881682\n\
      \  min_abs_sin_elbow: 0.6060403938214445\n"
    hdrrt_ros/raw_bag: '62_22'
    hdrrt_ros/source: "file: 62_22.bvh\nsha256: 642c6edd9bf120f83e24c022a3548beb40836481c2ade892454d96999680c9ab\n\
      trial: '62_22'\nrole: free\ndescription: dynamic calibration\ndatabase: CMU
      Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 8791631699
  files:
  - duration:
      nanoseconds: 8791631699
    message_count: 1056
    path: 62_22.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1056
  relative_file_paths:
  - 62_22.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1056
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

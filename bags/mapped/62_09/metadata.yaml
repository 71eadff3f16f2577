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
    hdrrt_ros/mapping_report: "trial: '62_09'\nsegment: null\nsamples: 1138\nduration_s:
      9.48318862915039\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.596860292690807\narms:\n- trial: '62_09'\n\
      \  segment: ''\n  side: left\n  samples: 1138\n  duration_s: 9.48318862915039\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.928578270080922e-13\n  max_rot_residual_deg: 1.5250502664181688e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8829277113409247\n  kinematic_step_error: 0.0002674109755935693\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06070979437440327\n  max_step_index:
      885\n  joint_jumps: 0\n  elbow_mean_deg: 29.560860455829843\n  elbow_max_deg:
      34.25102384380704\n  max_joint_speed_rad_s: 7.285286489578197\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.3127893617708564\n  min_abs_sin_wrist: 0.599550175220785\n\
      \  min_abs_sin_elbow: 0.9068238888003038\n- trial: '62_09'\n  segment: ''\n\
      \  side: right\n  samples: 1138\n  duration_s: 9.48318862915039\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.595550447269525e-13\n  max_rot_residual_deg: 1.0195541383815676e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.025223172938394\n  kinematic_step_error: 0.0002121208734784244\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06816654252836862\n  max_step_index:
      852\n  joint_jumps: 0\n  elbow_mean_deg: 18.573651351595103\n  elbow_max_deg:
      31.506336701189387\n  max_joint_speed_rad_s: 8.180109921976042\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.596860292690807\n  min_abs_sin_wrist: 0.8842544302051233\n\
      \  min_abs_sin_elbow: 0.6208888906664741\n"
    hdrrt_ros/raw_bag: '62_09'
    hdrrt_ros/source: "file: 62_09.bvh\nsha256: c50ded8208ea977ef42bd6f6ac6ed9889395bdc0b29634b8a10ccb280294f776\n\
      trial: '62_09'\nrole: free_same_subject\ndescription: pulling a nail\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 9474962234
  files:
  - duration:
      nanoseconds: 9474962234
    message_count: 1138
    path: 62_09.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1138
  relative_file_paths:
  - 62_09.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1138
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

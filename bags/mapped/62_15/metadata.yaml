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
    hdrrt_ros/mapping_report: "trial: '62_15'\nsegment: null\nsamples: 680\nduration_s:
      5.6665802001953125\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.4342776200765908\narms:\n- trial:
      '62_15'\n  segment: ''\n  side: left\n  samples: 680\n  duration_s: 5.6665802001953125\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.128172750277328e-13\n  max_rot_residual_deg: 1.4221664186673772e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.7004747618994875\n  kinematic_step_error: 4.574087158877865e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.029084827807235092\n  max_step_index:
      39\n  joint_jumps: 0\n  elbow_mean_deg: 27.878844770815448\n  elbow_max_deg:
      30.29777128169244\n  max_joint_speed_rad_s: 3.4902325935911356\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 1.108010347171789\n  min_abs_sin_wrist: 0.6290292989921593\n\
      \  min_abs_sin_elbow: 0.9052979158236998\n- trial: '62_15'\n  segment: ''\n\
      \  side: right\n  samples: 680\n  duration_s: 5.6665802001953125\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      9.281532546537833e-13\n  max_rot_residual_deg: 1.1015469002314198e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 28\n\
      \  continuity_worst_ratio: 1.3347610798983753\n  kinematic_step_error: 0.0011998007421585898\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.0638988124936315\n  max_step_index:
      32\n  joint_jumps: 0\n  elbow_mean_deg: 29.61700122996065\n  elbow_max_deg:
      52.02494629879802\n  max_joint_speed_rad_s: 7.667974503241261\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.4342776200765908\n  min_abs_sin_wrist: 0.7420918842958291\n\
      \  min_abs_sin_elbow: 0.7707816996036488\n"
    hdrrt_ros/raw_bag: '62_15'
    hdrrt_ros/source: "file: 62_15.bvh\nsha256: 338a751295b15239337f6e2525c764d6c3074bfb05129a6ab02e891f98ce8088\n\
      trial: '62_15'\nrole: task_umbrella\ndescription: opening umbrella\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 5658310652
  files:
  - duration:
      nanoseconds: 5658310652
    message_count: 680
    path: 62_15.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 680
  relative_file_paths:
  - 62_15.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 680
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

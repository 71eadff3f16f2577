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
    hdrrt_ros/mapping_report: "trial: '62_14'\nsegment: null\nsamples: 674\nduration_s:
      5.616580963134766\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.1540583918871636\narms:\n- trial:
      '62_14'\n  segment: ''\n  side: left\n  samples: 674\n  duration_s: 5.616580963134766\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.758924343478423e-13\n  max_rot_residual_deg: 1.3872834308671564e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9418624013958802\n  kinematic_step_error: 7.124599755988688e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.04748839105724345\n  max_step_index:
      440\n  joint_jumps: 0\n  elbow_mean_deg: 27.70583236961539\n  elbow_max_deg:
      34.812833577619294\n  max_joint_speed_rad_s: 5.698693882037092\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 1.8091091689006642\n  min_abs_sin_wrist: 0.6578401111034792\n\
      \  min_abs_sin_elbow: 0.6898455508064689\n- trial: '62_14'\n  segment: ''\n\
      \  side: right\n  samples: 674\n  duration_s: 5.616580963134766\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.227116997239067e-13\n  max_rot_residual_deg: 1.0926721428919216e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.8817568492946339\n  kinematic_step_error: 0.00027588400966295935\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.05654316999356901\n  max_step_index:
      150\n  joint_jumps: 0\n  elbow_mean_deg: 21.52783507304702\n  elbow_max_deg:
      31.613144205095832\n  max_joint_speed_rad_s: 6.785283934444566\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.1540583918871636\n  min_abs_sin_wrist: 0.8245384188071146\n\
      \  min_abs_sin_elbow: 0.8089655727478247\n"
    hdrrt_ros/raw_bag: '62_14'
    hdrrt_ros/source: "file: 62_14.bvh\nsha256: 7b66c4d547f58a6211032db59e0564e23d77be6206511f65943502106e591b97\n\
      trial: '62_14'\nrole: task_umbrella\ndescription: opening umbrella\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 2\n  right: 0\n"
  duration:
    nanoseconds: 5608310938
  files:
  - duration:
      nanoseconds: 5608310938
    message_count: 674
    path: 62_14.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 674
  relative_file_paths:
  - 62_14.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 674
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

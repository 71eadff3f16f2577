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
    hdrrt_ros/mapping_report: "trial: '62_11'\nsegment: null\nsamples: 3707\nduration_s:
      30.89119529724121\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 4.089148756654389\narms:\n- trial: '62_11'\n\
      \  segment: ''\n  side: left\n  samples: 3707\n  duration_s: 30.89119529724121\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.617648093045563e-13\n  max_rot_residual_deg: 1.4859536175752007e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      27\n  continuity_worst_ratio: 1.4543389354108096\n  kinematic_step_error: 0.0005364717519102224\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.10372803524988683\n  max_step_index:
      2934\n  joint_jumps: 0\n  elbow_mean_deg: 29.30160861933167\n  elbow_max_deg:
      49.247062807704445\n  max_joint_speed_rad_s: 12.44755416458976\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.9516044966951624\n  min_abs_sin_wrist: 0.3637244937338974\n\
      \  min_abs_sin_elbow: 0.6231103960984644\n- trial: '62_11'\n  segment: ''\n\
      \  side: right\n  samples: 3707\n  duration_s: 30.89119529724121\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.862518714054851e-13\n  max_rot_residual_deg: 1.194594967227033e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 8\n\
      \  continuity_worst_ratio: 1.6635362426089542\n  kinematic_step_error: 0.0006629763994893494\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.10733851698139674\n  max_step_index:
      3241\n  joint_jumps: 0\n  elbow_mean_deg: 19.966113809814516\n  elbow_max_deg:
      36.839114329024426\n  max_joint_speed_rad_s: 12.880818583461325\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 4.089148756654389\n  min_abs_sin_wrist: 0.6068476768118117\n\
      \  min_abs_sin_elbow: 0.5316854551986295\n"
    hdrrt_ros/raw_bag: '62_11'
    hdrrt_ros/source: "file: 62_11.bvh\nsha256: a75f632ffbd4d1390354859058c21c66303dbfbef97fb83c136162a41043abae\n\
      trial: '62_11'\nrole: free_same_subject\ndescription: cleaning up\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 30883209944
  files:
  - duration:
      nanoseconds: 30883209944
    message_count: 3707
    path: 62_11.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 3707
  relative_file_paths:
  - 62_11.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 3707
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

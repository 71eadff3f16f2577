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
    hdrrt_ros/mapping_report: "trial: '62_10'\nsegment: null\nsamples: 2021\nduration_s:
      16.84140968322754\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.8479522195835263\narms:\n- trial:
      '62_10'\n  segment: ''\n  side: left\n  samples: 2021\n  duration_s: 16.84140968322754\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.847021698848561e-13\n  max_rot_residual_deg: 1.4010952714830763e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9924000530512481\n  kinematic_step_error: 0.0002842831473756968\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07475760503613538\n  max_step_index:
      1952\n  joint_jumps: 0\n  elbow_mean_deg: 27.690226391924725\n  elbow_max_deg:
      31.792082946325927\n  max_joint_speed_rad_s: 8.971049491688108\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.8479522195835263\n  min_abs_sin_wrist: 0.682238385947024\n\
      \  min_abs_sin_elbow: 0.8253558638804102\n- trial: '62_10'\n  segment: ''\n\
      \  side: right\n  samples: 2021\n  duration_s: 16.84140968322754\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.521289440469662e-13\n  max_rot_residual_deg: 1.1115174049639671e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 11\n\
      \  continuity_worst_ratio: 1.212885617732742\n  kinematic_step_error: 0.00033504528317968745\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07389958979839228\n  max_step_index:
      1919\n  joint_jumps: 0\n  elbow_mean_deg: 22.334846943098693\n  elbow_max_deg:
      40.983439197661625\n  max_joint_speed_rad_s: 8.868086092062141\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.8152654260514733\n  min_abs_sin_wrist: 0.8269487245494892\n\
      \  min_abs_sin_elbow: 0.7434232634931632\n"
    hdrrt_ros/raw_bag: '62_10'
    hdrrt_ros/source: "file: 62_10.bvh\nsha256: 2cdd4da130e60bee55521616688c5b614e60e4c4adcb92ffb3b2321f6faeb49a\n\
      trial: '62_10'\nrole: free_same_subject\ndescription: hammering sequence\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 16833266020
  files:
  - duration:
      nanoseconds: 16833266020
    message_count: 2021
    path: 62_10.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 2021
  relative_file_paths:
  - 62_10.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 2021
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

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
    hdrrt_ros/mapping_report: "trial: '62_23'\nsegment: null\nsamples: 955\nduration_s:
      7.958211898803711\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 4.079998539992407\narms:\n- trial: '62_23'\n\
      \  segment: ''\n  side: left\n  samples: 955\n  duration_s: 7.958211898803711\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.733087987518192e-13\n  max_rot_residual_deg: 1.4144824702330125e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9241840948412163\n  kinematic_step_error: 0.000430852599985996\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.10709832745907688\n  max_step_index:
      171\n  joint_jumps: 0\n  elbow_mean_deg: 30.008048887011824\n  elbow_max_deg:
      36.59745965433296\n  max_joint_speed_rad_s: 12.851995400976081\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 4.079998539992407\n  min_abs_sin_wrist: 0.7078852445249217\n\
      \  min_abs_sin_elbow: 0.8357510144437641\n- trial: '62_23'\n  segment: ''\n\
      \  side: right\n  samples: 955\n  duration_s: 7.958211898803711\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      6.884557787641112e-13\n  max_rot_residual_deg: 1.1097028324928916e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.9639997621191657\n  kinematic_step_error: 0.00024324528525872257\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.06523835343806894\n  max_step_index:
      63\n  joint_jumps: 0\n  elbow_mean_deg: 21.881058494494926\n  elbow_max_deg:
      38.849076474712376\n  max_joint_speed_rad_s: 7.828721869383907\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.485308529963145\n  min_abs_sin_wrist: 0.7362596781370184\n\
      \  min_abs_sin_elbow: 0.7621252645452404\n"
    hdrrt_ros/raw_bag: '62_23'
    hdrrt_ros/source: "file: 62_23.bvh\nsha256: 48a6ce8a4c12792c415d4ce182694d8f6a792e85eec79c42e69a64ae24bc549a\n\
      trial: '62_23'\nrole: task_bolt_wrench\ndescription: bolt tightening\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 7949968338
  files:
  - duration:
      nanoseconds: 7949968338
    message_count: 955
    path: 62_23.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 955
  relative_file_paths:
  - 62_23.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 955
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

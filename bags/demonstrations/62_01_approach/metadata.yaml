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
    hdrrt_ros/mapping_report: "trial: '62_01'\nsegment:\n- 41\n- 291\nsamples: 251\n\
      duration_s: 2.091634750366211\nscale: 1.450140774827042\nmeets_bars: true\n\
      min_within_fraction: 1.0\nfailed_bars: []\nslowdown_factor: 1.319481128287231\n\
      arms:\n- trial: '62_01'\n  segment: 41-291\n  side: left\n  samples: 251\n \
      \ duration_s: 2.091634750366211\n  scale: 1.450140774827042\n  within_pct: 100.0\n\
      \  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 6.707437923744492e-13\n\
      \  max_rot_residual_deg: 1.3223230198917295e-13\n  branch: shoulder+ elbow-
      wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:
      0.6743745543518317\n  kinematic_step_error: 4.568127562913759e-05\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.02764972265798704\n  max_step_index: 124\n  joint_jumps:
      0\n  elbow_mean_deg: 27.862356205980106\n  elbow_max_deg: 30.260391009846984\n\
      \  max_joint_speed_rad_s: 3.318017347885262\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 1.053338840598496\n  min_abs_sin_wrist: 0.7312001169042847\n  min_abs_sin_elbow:
      0.8963256251319714\n- trial: '62_01'\n  segment: 41-291\n  side: right\n  samples:
      251\n  duration_s: 2.091634750366211\n  scale: 1.450140774827042\n  within_pct:
      100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 6.440848624374048e-13\n\
      \  max_rot_residual_deg: 9.790866329644324e-14\n  branch: shoulder+ elbow- wrist+\n\
      \  branch_switches: 0\n  continuity_violations: 2\n  continuity_worst_ratio:
      1.0960071587270908\n  kinematic_step_error: 9.479713553827846e-05\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.03463585110832934\n  max_step_index: 85\n  joint_jumps:
      0\n  elbow_mean_deg: 23.385581304150858\n  elbow_max_deg: 31.052106032796623\n\
      \  max_joint_speed_rad_s: 4.156365554104777\n  max_speed_joint: right_wrist_1_joint\n\
      \  slowdown: 1.319481128287231\n  min_abs_sin_wrist: 0.8096541073756136\n  min_abs_sin_elbow:
      0.9417306634505475\n"
    hdrrt_ros/raw_bag: '62_01'
    hdrrt_ros/source: "file: 62_01.bvh\nsha256: 63f9aad21ac5ba6ff387b071d5388f8e9bf6695a04810d8c49247c0702d063eb\n\
      trial: '62_01'\nrole: demonstration\ndescription: bolt loosening, wrench\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 12\ntask: assembly (approach phase
      of a bimanual bolt/screwing trial, rest to rest)\nsegment_samples:\n- 41\n-
      291\nreach_samples:\n- 34\n- 285\nrest_to_rest:\n  rest_at_start: false\n  rest_at_end:
      false\n  start_speed_ratio: 0.124441\n  end_speed_ratio: 0.298781\n  peak_joint_speed_rad_s:
      4.698581\n  params:\n    rest_fraction: 0.08\n    edge_fraction: 0.05\n    smoothing_samples:
      9\n    max_settle_s: 0.5\n"
  duration:
    nanoseconds: 2083325148
  files:
  - duration:
      nanoseconds: 2083325148
    message_count: 251
    path: 62_01_approach.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 251
  relative_file_paths:
  - 62_01_approach.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 251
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

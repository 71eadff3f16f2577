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
    hdrrt_ros/mapping_report: "trial: '62_04'\nsegment:\n- 0\n- 306\nsamples: 307\n\
      duration_s: 2.5582942962646484\nscale: 1.450140774827042\nmeets_bars: true\n\
      min_within_fraction: 1.0\nfailed_bars: []\nslowdown_factor: 2.8199571929248863\n\
      arms:\n- trial: '62_04'\n  segment: 0-306\n  side: left\n  samples: 307\n  duration_s:
      2.5582942962646484\n  scale: 1.450140774827042\n  within_pct: 100.0\n  misses:
      0\n  unreachable: 0\n  max_pos_residual_mm: 7.14976019042154e-13\n  max_rot_residual_deg:
      1.4464436265451871e-13\n  branch: shoulder+ elbow- wrist+\n  branch_switches:
      0\n  continuity_violations: 0\n  continuity_worst_ratio: 0.8000910546779307\n\
      \  kinematic_step_error: 0.00029912063685071056\n  discontinuous_steps: 0\n\
      \  max_joint_step_rad: 0.074022746799564\n  max_step_index: 169\n  joint_jumps:
      0\n  elbow_mean_deg: 28.882696811383287\n  elbow_max_deg: 31.690013932731667\n\
      \  max_joint_speed_rad_s: 8.882865157713391\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 2.8199571929248863\n  min_abs_sin_wrist: 0.6391539435191251\n \
      \ min_abs_sin_elbow: 0.935585686306234\n- trial: '62_04'\n  segment: 0-306\n\
      \  side: right\n  samples: 307\n  duration_s: 2.5582942962646484\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.144559049424185e-13\n  max_rot_residual_deg: 1.0292977183083952e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.8667942683656257\n  kinematic_step_error: 0.0002447540571755848\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.053112985877842966\n  max_step_index:
      128\n  joint_jumps: 0\n  elbow_mean_deg: 22.468755182197707\n  elbow_max_deg:
      39.72266730147337\n  max_joint_speed_rad_s: 6.373655559606897\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 2.0233827173355228\n  min_abs_sin_wrist: 0.8684600136162614\n\
      \  min_abs_sin_elbow: 0.7477757384357466\n"
    hdrrt_ros/raw_bag: '62_04'
    hdrrt_ros/source: "file: 62_04.bvh\nsha256: f4d67354ee362d5b6dacfe4a79ae955aaee492bacd061aa1def435837ead5d96\n\
      trial: '62_04'\nrole: demonstration\ndescription: screwing\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\ntask: assembly (approach phase of
      a bimanual bolt/screwing trial, rest to rest)\nsegment_samples:\n- 0\n- 306\n\
      reach_samples:\n- 166\n- 279\nrest_to_rest:\n  rest_at_start: false\n  rest_at_end:
      true\n  start_speed_ratio: 0.12868\n  end_speed_ratio: 0.074792\n  peak_joint_speed_rad_s:
      12.620836\n  params:\n    rest_fraction: 0.08\n    edge_fraction: 0.05\n   \
      \ smoothing_samples: 9\n    max_settle_s: 0.5\n"
  duration:
    nanoseconds: 2549989939
  files:
  - duration:
      nanoseconds: 2549989939
    message_count: 307
    path: 62_04_approach.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 307
  relative_file_paths:
  - 62_04_approach.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 307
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

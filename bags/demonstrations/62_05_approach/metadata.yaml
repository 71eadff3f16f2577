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
    hdrrt_ros/mapping_report: "trial: '62_05'\nsegment:\n- 39\n- 219\nsamples: 181\n\
      duration_s: 1.508310317993164\nscale: 1.450140774827042\nmeets_bars: true\n\
      min_within_fraction: 1.0\nfailed_bars: []\nslowdown_factor: 1.8916689121487322\n\
      arms:\n- trial: '62_05'\n  segment: 39-219\n  side: left\n  samples: 181\n \
      \ duration_s: 1.508310317993164\n  scale: 1.450140774827042\n  within_pct: 100.0\n\
      \  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 8.703649828007344e-13\n\
      \  max_rot_residual_deg: 1.3440214180106164e-13\n  branch: shoulder+ elbow-
      wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:
      0.800985204838567\n  kinematic_step_error: 0.00015013217000625853\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.04965555124876042\n  max_step_index: 42\n  joint_jumps:
      0\n  elbow_mean_deg: 28.952463668064155\n  elbow_max_deg: 30.430321058068277\n\
      \  max_joint_speed_rad_s: 5.958757073268506\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 1.8916689121487322\n  min_abs_sin_wrist: 0.62136672903113\n  min_abs_sin_elbow:
      0.9401763004358001\n- trial: '62_05'\n  segment: 39-219\n  side: right\n  samples:
      181\n  duration_s: 1.508310317993164\n  scale: 1.450140774827042\n  within_pct:
      100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 6.849500233248633e-13\n\
      \  max_rot_residual_deg: 1.0459625337670806e-13\n  branch: shoulder+ elbow-
      wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:
      0.6885078605435663\n  kinematic_step_error: 0.00017024481918899366\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.034136508787126374\n  max_step_index: 131\n  joint_jumps:
      0\n  elbow_mean_deg: 21.28213914078699\n  elbow_max_deg: 29.98438726177671\n\
      \  max_joint_speed_rad_s: 4.096443561223372\n  max_speed_joint: right_wrist_3_joint\n\
      \  slowdown: 1.300458273404245\n  min_abs_sin_wrist: 0.8944443370688465\n  min_abs_sin_elbow:
      0.8369761239966852\n"
    hdrrt_ros/raw_bag: '62_05'
    hdrrt_ros/source: "file: 62_05.bvh\nsha256: 4589aa09549e1908c090e643bd115e9ad2e58794353a039c07f726faae331500\n\
      trial: '62_05'\nrole: demonstration\ndescription: screwing\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\ntask: assembly (approach phase of
      a bimanual bolt/screwing trial, rest to rest)\nsegment_samples:\n- 39\n- 219\n\
      reach_samples:\n- 85\n- 204\nrest_to_rest:\n  rest_at_start: false\n  rest_at_end:
      false\n  start_speed_ratio: 0.247853\n  end_speed_ratio: 0.136993\n  peak_joint_speed_rad_s:
      7.064831\n  params:\n    rest_fraction: 0.08\n    edge_fraction: 0.05\n    smoothing_samples:
      9\n    max_settle_s: 0.5\n"
  duration:
    nanoseconds: 1499994040
  files:
  - duration:
      nanoseconds: 1499994040
    message_count: 181
    path: 62_05_approach.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 181
  relative_file_paths:
  - 62_05_approach.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 181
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

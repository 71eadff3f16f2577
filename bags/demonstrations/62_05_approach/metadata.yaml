rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_05.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666427\n  - 0.18354265777777246\n  - -0.003763433333333343\n \
      \ upper_arm_m: 0.2979984444444445\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.012035366666666429\n  - -0.18354265777777246\n  - 0.003763433333333348\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257007999999999\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_05'\nsegment:\n- 85\n- 204\nsamples: 120\n\
      duration_s: 0.9999847412109375\nscale: 1.450140774827042\nmeets_bars: true\n\
      min_within_fraction: 1.0\nfailed_bars: []\nslowdown_factor: 1.3518778689111037\n\
      arms:\n- trial: '62_05'\n  segment: 85-204\n  side: left\n  samples: 120\n \
      \ duration_s: 0.9999847412109375\n  scale: 1.450140774827042\n  within_pct:
      100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm: 7.262009136746076e-13\n\
      \  max_rot_residual_deg: 1.3931680227855884e-13\n  branch: shoulder+ elbow-
      wrist+\n  branch_switches: 0\n  continuity_violations: 0\n  continuity_worst_ratio:
      0.8009851986893162\n  kinematic_step_error: 8.388292401996477e-05\n  discontinuous_steps:
      0\n  max_joint_step_rad: 0.035486252573411425\n  max_step_index: 1\n  joint_jumps:
      0\n  elbow_mean_deg: 29.380668952887127\n  elbow_max_deg: 30.03362057493736\n\
      \  max_joint_speed_rad_s: 4.258415287069977\n  max_speed_joint: left_wrist_3_joint\n\
      \  slowdown: 1.3518778689111037\n  min_abs_sin_wrist: 0.7480579537017388\n \
      \ min_abs_sin_elbow: 0.9401762945623477\n- trial: '62_05'\n  segment: 85-204\n\
      \  side: right\n  samples: 120\n  duration_s: 0.9999847412109375\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      6.344536196122492e-13\n  max_rot_residual_deg: 1.0569721934938822e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.6885078265037513\n  kinematic_step_error: 8.189406464971707e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.03413651189720035\n  max_step_index:
      85\n  joint_jumps: 0\n  elbow_mean_deg: 21.56830748122385\n  elbow_max_deg:
      29.291559067304192\n  max_joint_speed_rad_s: 4.096443934437944\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 1.3004583918850616\n  min_abs_sin_wrist: 0.8944441702716528\n\
      \  min_abs_sin_elbow: 0.8419255719785088\n"
    hdrrt_ros/raw_bag: '62_05'
    hdrrt_ros/source: "file: 62_05.bvh\nsha256: 4589aa09549e1908c090e643bd115e9ad2e58794353a039c07f726faae331500\n\
      trial: '62_05'\nrole: demonstration\ndescription: screwing\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\ntask: assembly (approach phase of
      a bimanual bolt/screwing trial)\nsegment_samples:\n- 85\n- 204\n"
  duration:
    nanoseconds: 991662502
  files:
  - duration:
      nanoseconds: 991662502
    message_count: 120
    path: 62_05_approach.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 120
  relative_file_paths:
  - 62_05_approach.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 120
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

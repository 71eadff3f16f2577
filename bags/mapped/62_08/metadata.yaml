rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_08.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666561\n  - 0.18354265777777495\n  - -0.003763433333333355\n \
      \ upper_arm_m: 0.29799844444444445\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.012035366666666564\n  - -0.18354265777777495\n  - 0.0037634333333333445\n\
      \  upper_arm_m: 0.2963530888888889\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_08'\nsegment: null\nsamples: 896\nduration_s:
      7.466552734375\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 2.033781799165574\narms:\n- trial: '62_08'\n\
      \  segment: ''\n  side: left\n  samples: 896\n  duration_s: 7.466552734375\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.541479626967795e-13\n  max_rot_residual_deg: 1.5249508012002314e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8460229949848208\n  kinematic_step_error: 7.142507154595696e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.045413372730057855\n  max_step_index:
      191\n  joint_jumps: 0\n  elbow_mean_deg: 29.66388311518156\n  elbow_max_deg:
      32.13333943070528\n  max_joint_speed_rad_s: 5.44968788324481\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 1.7300596454745427\n  min_abs_sin_wrist: 0.7225429739536763\n\
      \  min_abs_sin_elbow: 0.9669286081952827\n- trial: '62_08'\n  segment: ''\n\
      \  side: right\n  samples: 896\n  duration_s: 7.466552734375\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.50064065311604e-13\n  max_rot_residual_deg: 1.0999386340068373e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 2\n\
      \  continuity_worst_ratio: 1.0541034012520605\n  kinematic_step_error: 8.95177060706353e-05\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.053385957610600165\n  max_step_index:
      116\n  joint_jumps: 0\n  elbow_mean_deg: 19.210791158225383\n  elbow_max_deg:
      33.06669002645385\n  max_joint_speed_rad_s: 6.4064126673715585\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 2.033781799165574\n  min_abs_sin_wrist: 0.8804141682275526\n\
      \  min_abs_sin_elbow: 0.7557981165146582\n"
    hdrrt_ros/raw_bag: '62_08'
    hdrrt_ros/source: "file: 62_08.bvh\nsha256: 0185a3daa7ec60a5eccd76ee0225fe71b0193e66040174f4d9085ca3c4091142\n\
      trial: '62_08'\nrole: free_same_subject\ndescription: hammering a nail\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 7458303690
  files:
  - duration:
      nanoseconds: 7458303690
    message_count: 896
    path: 62_08.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 896
  relative_file_paths:
  - 62_08.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 896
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

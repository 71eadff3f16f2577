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
    hdrrt_ros/mapping_report: "trial: '62_04'\nsegment: null\nsamples: 1353\nduration_s:
      11.27482795715332\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 5.798867686485381\narms:\n- trial: '62_04'\n\
      \  segment: ''\n  side: left\n  samples: 1353\n  duration_s: 11.27482795715332\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.165002677965232e-13\n  max_rot_residual_deg: 1.4464436265451871e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8000910546779307\n  kinematic_step_error: 0.00029912063685071056\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.074022746799564\n  max_step_index:
      169\n  joint_jumps: 0\n  elbow_mean_deg: 30.25833197000081\n  elbow_max_deg:
      31.690013932731667\n  max_joint_speed_rad_s: 8.882865157713391\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.8199571929248863\n  min_abs_sin_wrist: 0.6391539435191251\n\
      \  min_abs_sin_elbow: 0.935585686306234\n- trial: '62_04'\n  segment: ''\n \
      \ side: right\n  samples: 1353\n  duration_s: 11.27482795715332\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.618765454229259e-13\n  max_rot_residual_deg: 1.1324939767067032e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.8667942683656257\n  kinematic_step_error: 0.0007616603064900609\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.15221795407314698\n  max_step_index:
      514\n  joint_jumps: 0\n  elbow_mean_deg: 24.177649985767722\n  elbow_max_deg:
      39.72266730147337\n  max_joint_speed_rad_s: 18.26643321242895\n  max_speed_joint:
      right_wrist_1_joint\n  slowdown: 5.798867686485381\n  min_abs_sin_wrist: 0.8684600136162614\n\
      \  min_abs_sin_elbow: 0.7477757384357466\n"
    hdrrt_ros/raw_bag: '62_04'
    hdrrt_ros/source: "file: 62_04.bvh\nsha256: f4d67354ee362d5b6dacfe4a79ae955aaee492bacd061aa1def435837ead5d96\n\
      trial: '62_04'\nrole: extra_screwing\ndescription: screwing\ndatabase: CMU Graphics
      Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 11266621828
  files:
  - duration:
      nanoseconds: 11266621828
    message_count: 1353
    path: 62_04.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1353
  relative_file_paths:
  - 62_04.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1353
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

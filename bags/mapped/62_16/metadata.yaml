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
    hdrrt_ros/mapping_report: "trial: '62_16'\nsegment: null\nsamples: 628\nduration_s:
      5.233253479003906\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.3269064576362832\narms:\n- trial:
      '62_16'\n  segment: ''\n  side: left\n  samples: 628\n  duration_s: 5.233253479003906\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.030233082753192e-13\n  max_rot_residual_deg: 1.340203811168458e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8356356607258947\n  kinematic_step_error: 0.0004648652607821748\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07367717556570641\n  max_step_index:
      461\n  joint_jumps: 0\n  elbow_mean_deg: 26.19565170223244\n  elbow_max_deg:
      31.449364116331104\n  max_joint_speed_rad_s: 8.841395976880998\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.8067923736130154\n  min_abs_sin_wrist: 0.6997456349528375\n\
      \  min_abs_sin_elbow: 0.901030739439022\n- trial: '62_16'\n  segment: ''\n \
      \ side: right\n  samples: 628\n  duration_s: 5.233253479003906\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.110250420355456e-13\n  max_rot_residual_deg: 1.0319662440260997e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.910081202243356\n  kinematic_step_error: 0.00038223777646189766\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.0873299619431509\n  max_step_index:
      562\n  joint_jumps: 0\n  elbow_mean_deg: 28.41498995550067\n  elbow_max_deg:
      43.58375476062611\n  max_joint_speed_rad_s: 10.479755341554291\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 3.3269064576362832\n  min_abs_sin_wrist: 0.942219308805733\n\
      \  min_abs_sin_elbow: 0.7978517263483096\n"
    hdrrt_ros/raw_bag: '62_16'
    hdrrt_ros/source: "file: 62_16.bvh\nsha256: 75c97918e7db01ad04d6e3e03ef45e85e82187013ea894e656198140c617f4a9\n\
      trial: '62_16'\nrole: task_umbrella\ndescription: closing umbrella\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 5224979401
  files:
  - duration:
      nanoseconds: 5224979401
    message_count: 628
    path: 62_16.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 628
  relative_file_paths:
  - 62_16.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 628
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

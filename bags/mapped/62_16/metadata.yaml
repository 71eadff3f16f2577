rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_16.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666774\n  - 0.1835426577777781\n  - -0.00376343333333335\n  upper_arm_m:
      0.2979984444444444\n  forearm_m: 0.19953336888888887\nright:\n  shoulder:\n\
      \  - -0.012035366666666774\n  - -0.1835426577777781\n  - 0.0037634333333333445\n\
      \  upper_arm_m: 0.29635308888888895\n  forearm_m: 0.20257007999999999\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_16'\nsegment: null\nsamples: 628\nduration_s:
      5.233253479003906\nscale: 1.4501407748270423\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.326906942169603\narms:\n- trial: '62_16'\n\
      \  segment: ''\n  side: left\n  samples: 628\n  duration_s: 5.233253479003906\n\
      \  scale: 1.4501407748270423\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 7.345258396144532e-13\n  max_rot_residual_deg: 1.3206245590058112e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.8356355537180521\n  kinematic_step_error: 0.00046486525379603336\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.07367718859118377\n  max_step_index:
      461\n  joint_jumps: 0\n  elbow_mean_deg: 26.19564776483863\n  elbow_max_deg:
      31.44936321825079\n  max_joint_speed_rad_s: 8.841397539962133\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 2.8067928698292484\n  min_abs_sin_wrist: 0.6997455994091805\n\
      \  min_abs_sin_elbow: 0.9010307357225275\n- trial: '62_16'\n  segment: ''\n\
      \  side: right\n  samples: 628\n  duration_s: 5.233253479003906\n  scale: 1.4501407748270423\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      7.311895462613622e-13\n  max_rot_residual_deg: 1.0769653565117723e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 0\n\
      \  continuity_worst_ratio: 0.9100811848495032\n  kinematic_step_error: 0.000382237765973973\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.08732997466195647\n  max_step_index:
      562\n  joint_jumps: 0\n  elbow_mean_deg: 28.41499097675682\n  elbow_max_deg:
      43.58376229116404\n  max_joint_speed_rad_s: 10.479756867834249\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 3.326906942169603\n  min_abs_sin_wrist: 0.942219197147448\n\
      \  min_abs_sin_elbow: 0.7978515864579706\n"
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

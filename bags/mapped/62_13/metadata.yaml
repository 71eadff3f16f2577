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
    hdrrt_ros/mapping_report: "trial: '62_13'\nsegment: null\nsamples: 1264\nduration_s:
      10.533172607421875\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 3.2482128766586187\narms:\n- trial:
      '62_13'\n  segment: ''\n  side: left\n  samples: 1264\n  duration_s: 10.533172607421875\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 8.025154038416283e-13\n  max_rot_residual_deg: 1.4915580724146653e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      10\n  continuity_worst_ratio: 1.123099649826419\n  kinematic_step_error: 0.00046158176807156276\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.08526428696266697\n  max_step_index:
      614\n  joint_jumps: 0\n  elbow_mean_deg: 30.30147430471875\n  elbow_max_deg:
      40.954523289740024\n  max_joint_speed_rad_s: 10.231870561474649\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.2482128766586187\n  min_abs_sin_wrist: 0.5709297398422889\n\
      \  min_abs_sin_elbow: 0.6367429888745737\n- trial: '62_13'\n  segment: ''\n\
      \  side: right\n  samples: 1264\n  duration_s: 10.533172607421875\n  scale:
      1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      9.023764073195417e-13\n  max_rot_residual_deg: 1.1059563452090946e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 16\n\
      \  continuity_worst_ratio: 1.3585869738169822\n  kinematic_step_error: 0.0001820794456288213\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.0497434385037403\n  max_step_index:
      425\n  joint_jumps: 0\n  elbow_mean_deg: 20.197852411945323\n  elbow_max_deg:
      36.10999879421875\n  max_joint_speed_rad_s: 5.969303704794918\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 1.8950170491412437\n  min_abs_sin_wrist: 0.7941050102374737\n\
      \  min_abs_sin_elbow: 0.5760137115639141\n"
    hdrrt_ros/raw_bag: '62_13'
    hdrrt_ros/source: "file: 62_13.bvh\nsha256: 17c667c96592dc21358613291bdc700a2bca9d66508d8338f224c2e1acdec090\n\
      trial: '62_13'\nrole: free_same_subject\ndescription: moving a stool\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 10524958134
  files:
  - duration:
      nanoseconds: 10524958134
    message_count: 1264
    path: 62_13.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 1264
  relative_file_paths:
  - 62_13.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1264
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

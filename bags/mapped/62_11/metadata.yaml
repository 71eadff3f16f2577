rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '62'\nsource: '62_11.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      0.012035366666666094\n  - 0.18354265777778064\n  - -0.003763433333333132\n \
      \ upper_arm_m: 0.2979984444444445\n  forearm_m: 0.1995333688888889\nright:\n\
      \  shoulder:\n  - -0.01203536666666609\n  - -0.18354265777778064\n  - 0.00376343333333313\n\
      \  upper_arm_m: 0.29635308888888884\n  forearm_m: 0.20257008\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '62_11'\nsegment: null\nsamples: 3707\nduration_s:
      30.89119529724121\nscale: 1.450140774827042\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 4.089149134042659\narms:\n- trial: '62_11'\n\
      \  segment: ''\n  side: left\n  samples: 3707\n  duration_s: 30.89119529724121\n\
      \  scale: 1.450140774827042\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 1.012983452169639e-12\n  max_rot_residual_deg: 1.38097984837487e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      27\n  continuity_worst_ratio: 1.4543389886441727\n  kinematic_step_error: 0.0005364719398932363\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.10372802167537687\n  max_step_index:
      2934\n  joint_jumps: 0\n  elbow_mean_deg: 29.30160632960646\n  elbow_max_deg:
      49.247061150967475\n  max_joint_speed_rad_s: 12.447552535623709\n  max_speed_joint:
      left_wrist_3_joint\n  slowdown: 3.951603979563082\n  min_abs_sin_wrist: 0.36372450152579167\n\
      \  min_abs_sin_elbow: 0.6231103554716468\n- trial: '62_11'\n  segment: ''\n\
      \  side: right\n  samples: 3707\n  duration_s: 30.89119529724121\n  scale: 1.450140774827042\n\
      \  within_pct: 100.0\n  misses: 0\n  unreachable: 0\n  max_pos_residual_mm:
      8.903441835098304e-13\n  max_rot_residual_deg: 1.2763895242325463e-13\n  branch:
      shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations: 8\n\
      \  continuity_worst_ratio: 1.6635361502241215\n  kinematic_step_error: 0.000662976484500034\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.10733852688768764\n  max_step_index:
      3241\n  joint_jumps: 0\n  elbow_mean_deg: 19.966109539713415\n  elbow_max_deg:
      36.83911530125964\n  max_joint_speed_rad_s: 12.880819772234373\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 4.089149134042659\n  min_abs_sin_wrist: 0.6068479851125866\n\
      \  min_abs_sin_elbow: 0.5316851710501094\n"
    hdrrt_ros/raw_bag: '62_11'
    hdrrt_ros/source: "file: 62_11.bvh\nsha256: a75f632ffbd4d1390354859058c21c66303dbfbef97fb83c136162a41043abae\n\
      trial: '62_11'\nrole: free_same_subject\ndescription: cleaning up\ndatabase:
      CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\n\
      source_rate_hz: 120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order:
      2\n  filter: true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 30883209944
  files:
  - duration:
      nanoseconds: 30883209944
    message_count: 3707
    path: 62_11.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 3707
  relative_file_paths:
  - 62_11.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 3707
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

rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    hdrrt_ros/calibration: "format_version: 1\nsubject: '79'\nsource: '79_92.bvh (bvh2bag:
      mean shoulders, lengths)'\nframe: 'thorax (REP-103: x forward, y left, z up;
      origin midway between the shoulder\n  centres) [m]'\nleft:\n  shoulder:\n  -
      -0.005832122222222274\n  - 0.19158401555555235\n  - -0.002777066666666664\n\
      \  upper_arm_m: 0.2698580666666666\n  forearm_m: 0.20241824444444445\nright:\n\
      \  shoulder:\n  - 0.005832122222222279\n  - -0.19158401555555235\n  - 0.002777066666666669\n\
      \  upper_arm_m: 0.25338644888888895\n  forearm_m: 0.2091323111111111\n"
    hdrrt_ros/gloves: 'the CMU database has no finger data: /glove/* messages carry
      time stamps and no joints'
    hdrrt_ros/mapping_report: "trial: '79_92'\nsegment: null\nsamples: 638\nduration_s:
      5.316585540771484\nscale: 1.5457933451472436\nmeets_bars: true\nmin_within_fraction:
      0.99\nfailed_bars: []\nslowdown_factor: 9.039384122917914\narms:\n- trial: '79_92'\n\
      \  segment: ''\n  side: left\n  samples: 638\n  duration_s: 5.316585540771484\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.10780345318845e-13\n  max_rot_residual_deg: 7.994604312390517e-14\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9510418309162052\n  kinematic_step_error: 0.0001084630986185391\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.047144287265884266\n  max_step_index:
      285\n  joint_jumps: 0\n  elbow_mean_deg: 29.222965623698432\n  elbow_max_deg:
      36.80452346963134\n  max_joint_speed_rad_s: 5.657400796991515\n  max_speed_joint:
      left_shoulder_pan_joint\n  slowdown: 1.7960002530131796\n  min_abs_sin_wrist:
      0.8265025856414244\n  min_abs_sin_elbow: 0.9421022557445289\n- trial: '79_92'\n\
      \  segment: ''\n  side: right\n  samples: 638\n  duration_s: 5.316585540771484\n\
      \  scale: 1.5457933451472436\n  within_pct: 100.0\n  misses: 0\n  unreachable:
      0\n  max_pos_residual_mm: 6.800116025829084e-13\n  max_rot_residual_deg: 1.33526488923121e-13\n\
      \  branch: shoulder+ elbow- wrist+\n  branch_switches: 0\n  continuity_violations:
      0\n  continuity_worst_ratio: 0.9707058479634418\n  kinematic_step_error: 0.0016283413572364936\n\
      \  discontinuous_steps: 0\n  max_joint_step_rad: 0.2372802125626361\n  max_step_index:
      191\n  joint_jumps: 0\n  elbow_mean_deg: 33.65615895860666\n  elbow_max_deg:
      42.969209533639074\n  max_joint_speed_rad_s: 28.474059987191428\n  max_speed_joint:
      right_wrist_3_joint\n  slowdown: 9.039384122917914\n  min_abs_sin_wrist: 0.42506552736716896\n\
      \  min_abs_sin_elbow: 0.6540402568742014\n"
    hdrrt_ros/raw_bag: '79_92'
    hdrrt_ros/source: "file: 79_92.bvh\nsha256: a822f9a6cb7bc78b5c2295ee96a10081190db18c64202edee0ae5df87f023e29\n\
      trial: '79_92'\nrole: free\ndescription: frisbee\ndatabase: CMU Graphics Lab
      Motion Capture Database (mocap.cs.cmu.edu)\nrate_hz: 120.00048000192001\nsource_rate_hz:
      120.00048000192001\nmocap_params:\n  cutoff_hz: 6.0\n  filter_order: 2\n  filter:
      true\n  remove_flips: true\n  skip_frames: 1\n  unit_m: 0.05644444444444444\n\
      hand_flips_removed:\n  left: 0\n  right: 0\n"
  duration:
    nanoseconds: 5308312178
  files:
  - duration:
      nanoseconds: 5308312178
    message_count: 638
    path: 79_92.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 638
  relative_file_paths:
  - 79_92.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 638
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

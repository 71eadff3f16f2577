# Human -> robot mapping of [1] (Sec. III-A) on the dual-UR5 robot: the
# MappingParams of hdrrt_ros/capture/mapping.py (same names; load with
# hdrrt_ros.capture.mapping.load_mapping_params). Units: m, rad.
#
# Tool target of arm s:  p = S_robot + scale * (w_human - S_human),
#                        R = R_hand * R_align^T * Rz(yaw) Ry(pitch) Rx(roll)
# S_robot = origin of {side}_shoulder_link (shoulder-pan and shoulder-lift axes
# meet there), S_human = shoulder centre and R_align = hand alignment of the
# operator calibration (config/calibration/subject<id>.yaml).
mapping:
  # scale = reach_fraction * robot_reach_m / mean human arm length
  # (upper arm + forearm, both sides): 0.85 * 0.85 / 0.4985 = 1.449 for CMU
  # subject 62, 0.85 * 0.85 / 0.4675 = 1.545 for subject 79.
  scale_rule: arm_length      # or 'fixed' (then `scale` is used)
  reach_fraction: 0.85
  robot_reach_m: 0.85         # UR5 data sheet
  scale: 1.45
  # Hand -> tool0 rotations, in the ANATOMICAL hand frame: the operator's
  # capture hand frame turned by the hand alignment of its calibration
  # (hdrrt_calibrate on the operator's calibration motion), the same offsets
  # for every operator. These are the offsets chosen in the CMU hand frame of
  # subject 62 (tool z axis (0.297, 0.095, 0.950) left and (0.440, 0.006,
  # 0.898) right: the fewest continuity-bar violations with |sin(wrist_2)| >=
  # 0.25, i.e. the tool axis >= 14 deg from the shoulder-lift axis, the wrist
  # singularity; docs/mapping/design.md) times subject 62's alignment from
  # 62_22, R_off = R_align_62 R_off_CMU62, so that subject 62 maps as before.
  # Tool z axis in the anatomical frame: (0.9626, 0.2126, 0.1681) left,
  # (0.6933, -0.1807, 0.6977) right.
  left_hand_to_tool_rpy: [0.306787, 1.39349, 0.528746]
  right_hand_to_tool_rpy: [-0.085989, 0.795055, -0.375144]
  # One IK branch per arm for every trial (demonstrations and free movements):
  # elbow down and out like the human's (see mapping_report --branches).
  left_branch: shoulder+ elbow- wrist+
  right_branch: shoulder+ elbow- wrist+
  unreachable: hold           # or 'refine'; unreachable samples are flagged either way
  # Bars of the mapping report.
  position_tolerance_m: 0.001
  rotation_tolerance_rad: 0.008726646259971648   # 0.5 deg
  continuity_factor: 2.0
  continuity_slack_rad: 0.001
  # A step is a continuous motion of the arm (no jump caused by the mapping)
  # when it equals the first-order response J(q_mid)^-1 dx to the target motion
  # within this fraction of its largest joint step (report: discontinuous_steps).
  kinematic_step_tolerance: 0.05
  # A right mapping has no joint step above this between two samples (a 2π
  # wrap or a branch flip is far above it; 120 Hz human motion stays below
  # 0.5 rad).
  max_joint_step_rad: 1.0

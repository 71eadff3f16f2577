# Human -> robot mapping of [1] (Sec. III-A) on the dual-UR5 robot: the
# MappingParams of hdrrt_ros/capture/mapping.py (same names; load with
# hdrrt_ros.capture.mapping.load_mapping_params). Units: m, rad.
#
# Tool target of arm s:  p = S_robot + scale * (w_human - S_human),
#                        R = R_hand * Rz(yaw) Ry(pitch) Rx(roll)   (rpy below)
# S_robot = origin of {side}_shoulder_link (shoulder-pan and shoulder-lift axes
# meet there), S_human = shoulder centre of the subject calibration.
mapping:
  # scale = reach_fraction * robot_reach_m / mean human arm length
  # (upper arm + forearm, both sides): 0.85 * 0.85 / 0.4985 = 1.449 for CMU
  # subject 62, 0.85 * 0.85 / 0.4675 = 1.545 for subject 79.
  scale_rule: arm_length      # or 'fixed' (then `scale` is used)
  reach_fraction: 0.85
  robot_reach_m: 0.85         # UR5 data sheet
  scale: 1.45
  # Hand (CMU FingerBase frame) -> tool0 rotations. They put the tool z axis
  # along (0.297, 0.095, 0.950) (left) and (0.440, 0.006, 0.898) (right) of the
  # hand frame: the directions with the fewest continuity-bar violations over
  # all 18 shipped trials on the branch below (Nelder-Mead from the best of a
  # grid of directions) subject to |sin(wrist_2)| >= 0.25 on every sample, i.e.
  # the tool axis stays >= 14 deg away from the shoulder-lift axis (wrist
  # singularity,). The rotation about the tool z axis is the
  # smallest one from the hand z axis (it only offsets wrist_3).
  left_hand_to_tool_rpy: [-0.0996, 0.3016, -0.0151]
  right_hand_to_tool_rpy: [-0.0066, 0.4555, -0.0015]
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

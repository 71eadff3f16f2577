# Human-likeness of one scored trajectory, published by the evaluator node.
# [1] N. Garcia, R. Suarez, J. Rosell, "Motion planning by demonstration with human-likeness
#     evaluation for dual-arm robots", IEEE Trans. Syst., Man, Cybern.: Systems, 2019.

# Time of the evaluation; frame_id is that of the scored trajectory.
std_msgs/Header header
# Topic the scored trajectory arrived on ("" when it came through a service).
string source_topic
# header.stamp of the scored trajectory_msgs/JointTrajectory (identifies it).
builtin_interfaces/Time trajectory_stamp
# Human-likeness Q_P of the geometric path, Eq. (13) of [1], in [0, 1]; NaN when not computable.
float64 human_likeness
# Misalignment eta of each trajectory segment (p-1 values: length-weighted mean over its
# resampled pieces), Eqs. (8)-(12) of [1], in [0, 1]; NaN for zero-length segments.
float64[] misalignment
# Path length L = sum of ||dq||_2 over the geometric path [rad].
float64 path_length
# Fraction of the path outside the synergy box B(0S_G), in [0, 1].
float64 outside_fraction
# Local likeness index Q_L of the geometric path (hdrrt_ros.core.likeness_model: where in C
# and which way the operator moves), in [0, 1]; NaN when the evaluator has no Q_L model.
float64 local_likeness
# Q_L of each trajectory segment (p-1 values: length-weighted mean over its resampled
# pieces), in [0, 1]; NaN for zero-length segments; empty without a Q_L model.
float64[] local_likeness_segments

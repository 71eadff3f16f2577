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
# Timing metrics of the trajectory (hdrrt_ros.core.human_timing.timing_metrics), from its
# points (velocities when every point has them, else differences of the positions); NaN when
# the trajectory has fewer than 3 points or the evaluator has no timing model (correlation,
# range).
# Pearson correlation of the normalised joint-speed profile ||qdot|| (T/L) against
# normalised time with the demonstrations' mean profile, in [-1, 1].
float64 speed_profile_correlation
# Peak / mean joint speed, max ||qdot|| / (L/T) (a minimum-jerk reach: 1.875).
float64 peak_to_mean_speed
# Dimensionless jerk (T^5 / L^2) * integral of ||qdddot||^2 dt (minimum jerk: 720).
float64 dimensionless_jerk
# Duration T [s] and T / L [s/rad] of the trajectory.
float64 duration
float64 duration_per_length
# The demonstrations' [min, max] of T / L [s/rad] (empty without a timing model).
float64[] demonstrated_duration_per_length

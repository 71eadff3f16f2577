# Metrics of one planning request, with the definitions of hdrrt_ros.core.metrics
# (README, "Choices the paper leaves open"). NaN marks a value that does not exist.
# [1] N. Garcia, R. Suarez, J. Rosell, "Motion planning by demonstration with human-likeness
#     evaluation for dual-arm robots", IEEE Trans. Syst., Man, Cybern.: Systems, 2019.

# Wall-clock time the planner ran [s].
float64 planning_time
# Time from the start of planning to the first solution [s]; NaN when none was found.
float64 time_to_first_solution
# Planner iterations (samples drawn) [count].
uint64 iterations
# Number of nodes in the tree(s) when planning stopped [count].
uint64 tree_size
# Valid / attempted tree extensions, in [0, 1]; NaN for planners without an extend step.
float64 tree_growing_success
# Path length L = sum of ||dq||_2 over the geometric path [rad]; NaN without a path.
float64 path_length
# Joint movement = sum of ||dq||_1 over the geometric path [rad]; NaN without a path.
float64 joint_movement
# Motion cost c_P of the geometric path, Eq. (1) of [1] [dimensionless]; NaN without a path.
float64 path_cost
# Unit cost c_P / L [1/rad]; NaN without a path.
float64 unit_cost
# Human-likeness Q_P of the geometric path, Eq. (13) of [1], in [0, 1];
# NaN when no first-order synergy cells are loaded (or without a path).
float64 human_likeness
# Local likeness index Q_L of the geometric path (hdrrt_ros.core.likeness_model: where in C
# and which way the operator moves), in [0, 1]; NaN when no Q_L model sits beside the cells
# (or without a path).
float64 local_likeness
# Timing of the trajectory: "human" or "time_optimal" ("" without a trajectory).
string timing
# Uniform slow-down k >= 1 applied because a velocity or acceleration limit bound (1.0: none);
# NaN without a trajectory.
float64 time_stretch
# Duration of the trajectory [s]; NaN without a trajectory.
float64 trajectory_duration

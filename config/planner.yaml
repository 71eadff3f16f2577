# Parameters of the planner node (hdrrt_ros.nodes.planner_node.PlannerNode), a ROS 2
# parameter file:
#
#   ros2 run hdrrt_ros planner --ros-args --params-file config/planner.yaml
#   ros2 launch hdrrt_ros planner.launch.py
#
# These are the defaults of PlanningConfig, HdrrtStarParams and PotentialFieldParams (a test
# checks that they agree); ranges and descriptions: `ros2 param describe /planner <name>`.
# File paths are absolute or relative to the package share (install space, then the source
# tree). The planning.*_file parameters are read at start (read-only afterwards); the
# demonstration list, roles and synergy settings apply at the next ~/reload_demonstrations;
# everything else applies to the next request.
planner:
  ros__parameters:
    planning:
      # Task scene (obstacles, held objects, q_start/q_goal of the assembly task of [1]).
      scene_file: "config/assembly_task.yaml"
      # Robot URDF and description YAML; "" = the ones the scene file names.
      urdf_file: ""
      robot_description_file: ""
      # Scene queries of the planners, HD-RRT* and the OMPL baselines alike: "primitives" =
      # the compiled kernel of the same collision model (same verdicts, distances within
      # 1e-7 m, pinocchio + coal where its bounds cannot decide), "exact" = pinocchio + coal.
      # Returned paths are densely re-checked with pinocchio + coal either way.
      scene_backend: "primitives"
      # MoveIt joint_limits.yaml (acceleration limits); "" = config/joint_limits.yaml.
      joint_limits_file: ""
      # Demonstration bags (or folders of bags) feeding the potential field of Eq. (2) and
      # B_k, and the roles of the trials kept ("task_*" = any role starting with "task_").
      demonstrations: ["bags/demonstrations"]
      demonstration_roles: ["demonstration", "task_*"]
      # First-order synergy cells for Q_P in the metrics; "" = no Q_P (NaN).
      cells_file: "config/cells/free_movements.npz"
      # Q_L model of HD-RRT*'s likeness term (hdrrt_star.likeness_weight > 0), fitted on the
      # planning split of the free movements (hdrrt_bench scores with the other split,
      # docs/likeness_planning.md); "" = none. Read at start.
      likeness_cost_file: "config/cells/free_movements_likeness_plan.npz"
      # B_k: k from the explained variance (0.95 in [1]) unless synergy_dimension > 0.
      synergy_variance: 0.95
      synergy_dimension: 0
      # delta of Eq. (1): integration step [rad]; motions are certified collision-free
      # whatever delta (0.1: median cost error 6e-5, max 4 % against delta = 0.005).
      cost_resolution: 0.1
      # Plans in C sample the box of the demonstrations, start and goal widened by this
      # margin and clipped to the joint limits [rad] (the task region); < 0: the whole
      # +-2 pi joint-limit box (a single-tree planner rarely finds the goal there).
      sampling_margin: 0.5
      # Plans in B_k sample the synergy box with its half-widths times this factor (1: the
      # box of [1]; 1.5 opens the passage the assembly task's first solutions need, see
      # docs/bench/scene_backend.md, first-solution tail). Q_P and Q_L keep the cells' box.
      synergy_box_scale: 1.0
      # Request defaults: planner id (HDRRTstar, RRT, RRTConnect, RRTstar, InformedRRTstar,
      # BITstar) and space (full, synergy) of requests that leave them empty; the budget of
      # requests without one (core API only: the service takes allowed_planning_time as
      # given) and the largest budget accepted [s].
      default_planner: "HDRRTstar"
      default_space: "full"
      default_time_limit_s: 10.0
      max_time_limit_s: 300.0
      # OMPL baselines: range (max extension) [rad] (0 = OMPL's default, 20 % of the space's
      # extent: RRTConnect then needs seconds instead of ~0.1 s on the assembly task) and
      # path simplification (off: raw tree paths, as the tables of [1] compare).
      ompl_range: 1.0
      ompl_simplify: false
      # Timing of requests with an empty timing: "human" = the duration rule and speed
      # profile learned from the demonstrations, along the path smoothed or its corners
      # blended (docs/timing.md), "time_optimal" = TOPP-RA; and the model file
      # (hdrrt_regenerate rewrites it; "" = none: "human" requests are refused; read at
      # start).
      default_timing: "human"
      timing_model_file: "config/timing/human_timing.yaml"
      # Time parameterisation: dense re-check step [rad] (pinocchio + coal), sample period [s]
      # and the repair rounds allowed where the curve collides (TOPP-RA: waypoint insertion
      # into its spline; human: halving the corner blends).
      timing_resolution: 0.01
      trajectory_sample_period: 0.02
      timing_repair_rounds: 8
      # Potential fields kept in memory (one per requested goal).
      field_cache_size: 8
      # Period of the action's feedback [s].
      progress_period_s: 0.5
      # Valid plan requests (service and action) waiting behind the running one, served in
      # arrival order; a further one is refused at once with FAILURE and "busy: ..." (MoveIt
      # has no busy code, docs/error_codes.md). Read at start: the node sizes its executor
      # threads from it.
      max_queued_requests: 2
      # Size bounds of a request, checked before anything else reads it: names, positions,
      # velocities or efforts of a start or goal, and the length of every string. Beyond
      # them a request is refused at once (INVALID_ROBOT_STATE / INVALID_GROUP_NAME).
      max_request_joints: 64
      max_string_length: 256
      # Most points of a planned trajectory: a long one (small scaling factors) is sampled
      # with a period above trajectory_sample_period.
      max_trajectory_points: 2000
      # Requests the middleware keeps for ~/plan and ~/plan_path until the node takes them
      # (QoS history depth; the default service QoS keeps 10). Read at start.
      request_queue_depth: 1000
      # Planned trajectories ~/planned_trajectory keeps (transient local) for subscribers that
      # join later: a restarted evaluator scores up to this many plans made while it was down
      # (evaluation.queue_depth bounds what it takes). Read at start.
      trajectory_history: 100
      # How long ~/plan_path keeps a finished goal's result for get_result [s] (rclpy keeps it
      # 900 s by default: with trajectories in them, that memory grows with the request rate).
      # Read at start.
      action_result_timeout_s: 60
    # HD-RRT* (Sec. IV-B of [1]): epsilon (task dependent: 1.0 rad measured best on the
    # assembly task), alpha, beta, gamma (the paper's), ...
    hdrrt_star:
      step_size: 1.0
      # epsilon of plans in B_k; 0: step_size in both spaces, as in [1]
      synergy_step_size: 0.0
      goal_bias: 0.05
      # Before the first solution (additions to [1], off at these values): a q_goal sample
      # whose step from the nearest node fails is tried from the next nearest nodes, this many
      # in all; half the goal-biased samples drawn in a ball of this radius (units of epsilon)
      # around q_goal. See docs/bench/scene_backend.md (first-solution tail).
      goal_neighbours: 1
      goal_sample_radius: 0.0
      # Also grow a tree from q_goal until the first solution and join the two (RRT*-Connect;
      # off: one tree and goal bias, as in [1]). Needs likeness_weight 0.
      bidirectional: false
      # Parent choice and rewiring before the first solution (true, as in [1]); false: nodes
      # join their nearest node until then (same nodes, same iteration of the first solution,
      # less work per iteration; its path is an RRT path that the wiring then improves).
      rewire_before_solution: true
      solution_bias: 0.1
      csteer_probability: 0.1
      solution_sample_radius: 2.0
      node_rejection: true
      max_rejections: 100
      rewire_factor: 1.1
      progress_period_s: 0.5
      # Planning for human-likeness (off at 0: the paper's HD-RRT*, bit for bit): lambda_L of
      # the likeness term of the cost (omega_L = lambda_L / c_L(q_start, q_goal)), then the
      # best path (and up to likeness_candidates - 1 earlier best paths) smoothed for Q_L in
      # the last likeness_smoothing_s of the budget (at most likeness_smoothing_iterations
      # steps each), the smoothed path of highest Q_L kept. docs/likeness_planning.md.
      likeness_weight: 0.0
      likeness_smoothing_s: 3.0
      likeness_smoothing_iterations: 300
      likeness_candidates: 3
    # lambda / sigma of the field terms, Eqs. (3)-(6) of [1].
    potential_field:
      goal_strength: 0.1
      goal_diffusion: 0.1
      path_strength: 0.1
      path_diffusion: 7.0
      arms_strength: 0.3
      arms_diffusion: 10.0
      obstacle_strength: 0.3
      obstacle_diffusion: 10.0
      # demonstration polylines simplified within 5 mrad (920 -> 298 segments, V changes
      # by at most ~1e-3)
      path_tolerance: 0.005
    # The process's heap (nodes/memory.py, read at start): glibc malloc arenas (0 = glibc's
    # default, 8 per core) and malloc_trim after each plan. Beside these, the planner loads
    # the Fast DDS profile config/middleware/fastdds_dynamic_memory.xml (sample buffers
    # allocated per sample) unless the environment names its own profile or sets
    # HDRRT_DDS_DYNAMIC_MEMORY=0 (docs/hardening.md, soak: what each one does to the RSS).
    memory:
      malloc_arena_max: 2
      trim_after_request: true

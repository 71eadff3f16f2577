# Conceptual example of [1], Sec. IV-C (Figs. 4-5, Table I): a two-link planar
# manipulator among circular obstacles, three demonstration paths that are not
# collision-free, and a start/goal pair whose straight motion is in collision.
# Frozen: Table I results are tied to this file's SHA-256 (printed by the
# benchmark). Units: m for the workspace, rad for joints.
name: conceptual_two_link
robot:
  type: planar_two_link
  link_lengths: [1.0, 0.8]
  link_radius: 0.05
  base: [0.0, 0.0]
  joint_names: [shoulder, elbow]
  joint_limits:
    lower: [-3.14159265, -3.14159265]
    upper: [3.14159265, 3.14159265]
# Only the second link reaches the obstacles: link 1 (1.05 m with its radius)
# clears each by >= 4 cm, so no contact set spans a whole joint range.
obstacles:
  - {name: upper, center: [0.0, 1.4], radius: 0.25}
  - {name: right, center: [1.2, -0.6], radius: 0.25}
  - {name: lower_left, center: [-1.1, -0.9], radius: 0.3}
demonstrations:
  # Hand-drawn demonstrations in C (waypoints joined by straight segments and
  # resampled every `sample_step` rad). Two of them cut through C-obstacles.
  sample_step: 0.05
  paths:
    - name: demo_a
      waypoints: [[-1.9, 0.1], [-1.6, 1.2], [-1.0, 2.0], [0.5, 2.1], [1.3, 1.7],
                  [2.2, 0.8], [2.7, 0.3]]
    - name: demo_b
      waypoints: [[-1.8, -0.2], [-1.5, 1.0], [-1.1, 1.8], [0.3, 1.9], [1.5, 1.4],
                  [2.4, 0.5], [2.7, 0.2]]
    - name: demo_c
      waypoints: [[-2.0, 0.2], [-1.7, 1.4], [-0.9, 2.3], [0.6, 2.3], [1.6, 1.9],
                  [2.5, 0.9], [2.8, 0.4]]
q_start: [-1.9, 0.0]
q_goal: [2.7, 0.3]
# Planner parameters (HdrrtStarParams); epsilon is the only task-dependent one
# ([1], Sec. IV-B): 0.3 rad, about 1/30 of the C-space diagonal (8.9 rad) and
# 1/23 of the shortest collision-free path (about 6.9 rad).
planner:
  step_size: 0.3
# Potential field (PotentialFieldParams): the paper's defaults.
field: {}
# Motion cost: integration resolution delta [rad] (3 pieces per epsilon step;
# the path cost differs by < 0.1 % from delta = 0.001). Validity does not
# depend on it: motions are certified with the clearances.
cost:
  resolution: 0.1

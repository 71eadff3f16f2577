# Assembly task of [1] (Sec. IV-D, Figs. 1 and 6): the dual-UR5 robot holds a
# cylindrical box in one hand and a soda can in the other and moves both to a
# pre-assembly pose that allows inserting the can into the box. Loaded by
# hdrrt_ros.robot.scene.load_assembly_task. Frozen once the
# benchmarks use it (they print its SHA-256).
#
# Frame: the robot's `torso` frame (x forward, y left, z up, origin on the
# torso centre line at waist height; the shoulder mounts are 0.55 m above it,
# see config/robot/dual_ur5.yaml). Units: m, rad.
format_version: 1
name: assembly_task
description: >-
  Table in front of the robot; a cylindrical box (outer diameter 100 mm,
  height 120 mm) in the left hand and a soda can (diameter 66 mm, height
  122 mm, a 355 ml can) in the right hand. Hand roles follow the screwing
  demonstrations (62_04/05: left holds, right works).
robot:
  description: config/robot/dual_ur5.yaml
  urdf: urdf/dual_ur5.urdf
# Obstacles O_j of Eq. (6). The table top is 0.10 m below waist height
# (z = -0.10), its front edge 0.30 m ahead of the torso centre: the hands hang
# beside the body below the table top at rest (about 0.72 m below the
# shoulders with the mapping's scale) and work above it, in front of the
# chest. (With the top at z = 0 the box held in the left hand would touch the
# table in the rest pose: it hangs 91 mm above the top at z = -0.10.)
obstacles:
  - {name: table, shape: box, size: [0.80, 1.40, 0.04], xyz: [0.70, 0.0, -0.12]}
# Objects held in the hands, placed in the tool flange frame (tool0: z out of
# the flange). Each is grasped in the palm just beyond the hand capsule of the
# robot description (which ends at z = 0.17 m with its radius), its axis
# along tool0 x. Both are solid cylinders: the box's cavity is not modelled,
# so the pre-assembly pose keeps the can outside the box's opening.
held_objects:
  - {name: cylindrical_box, attached_to: left_tool0, shape: cylinder, radius: 0.05,
     length: 0.12, xyz: [0.0, 0.0, 0.16], rpy: [0.0, 1.5707963267948966, 0.0]}
  - {name: soda_can, attached_to: right_tool0, shape: cylinder, radius: 0.033,
     length: 0.122, xyz: [0.0, 0.0, 0.145], rpy: [0.0, 1.5707963267948966, 0.0]}
# Start (rest pose) and goal (working pose): the first and the last sample of
# the approach phase of demonstration 62_23 (bags/demonstrations/
# 62_23_approach, a bolt-tightening trial cut rest to rest), 12 joint values
# [rad] in the order left shoulder_pan ... wrist_3, then right; written by
# `hdrrt_regenerate --steps task` from start_goal_source. 62_23 is the one
# demonstration at rest at both ends (mean joint speed 7.7 % and 7.9 % of its
# peak over its first and last 5 %; docs/synergies/approach_cut.md). Verified
# on loading: within the limits and collision-free with the held objects
# (clearance 32 mm at the start, 22 mm at the goal). The straight start ->
# goal motion is in collision (46 % of it).
start_goal_source: 62_23_approach
q_start: [0.149570, -1.968062, -1.602146, 0.381219, 0.926482, -1.616162,
          -2.827108, -1.919987, -0.888106, -2.483249, 1.439739, 1.457196]
q_goal: [0.039353, -2.952664, -2.108695, 0.238682, 1.743971, -1.110427,
         -2.392607, -2.094652, -1.590174, -3.014652, 1.229936, 0.471623]

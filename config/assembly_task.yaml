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
# the approach phase of demonstration 62_04 (bags/demonstrations/
# 62_04_approach: the screwing trial whose hand roles the held objects
# follow), 12 joint values [rad] in the order left shoulder_pan ... wrist_3,
# then right. Verified on loading: within the limits and collision-free with
# the held objects (clearance 31 mm at the start, 36 mm at the goal: the right
# shoulder housing to the torso). The straight start -> goal motion is in
# collision (48 % of it: held box, hands and right wrist through the table).
start_goal_source: 62_04_approach
q_start: [0.019964, -2.009478, -1.573670, 0.409560, 0.787010, -1.548914,
          -2.676905, -1.838631, -0.987003, -2.201993, 1.422789, 1.390319]
q_goal: [-0.185032, -2.436412, -1.807458, -0.176061, 1.478351, -0.879797,
         -2.463188, -2.748819, -1.177974, -3.131443, 1.266183, 2.189418]

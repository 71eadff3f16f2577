# hdrrt_ros subject calibration (human -> robot mapping, Sec. III-A of [1])
format_version: 1
subject: '62'
source: '62_01.bvh (bvh2bag: mean shoulders, lengths)'
frame: 'thorax (REP-103: x forward, y left, z up; origin midway between the shoulder
  centres) [m]'
left:
  shoulder: [0.012035, 0.183543, -0.003763]
  upper_arm_m: 0.297998
  forearm_m: 0.199533
right:
  shoulder: [-0.012035, -0.183543, 0.003763]
  upper_arm_m: 0.296353
  forearm_m: 0.20257

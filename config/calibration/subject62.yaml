# hdrrt_ros subject calibration (human -> robot mapping, Sec. III-A of [1])
format_version: 1
subject: '62'
source: '62_01.bvh (bvh2bag: mean shoulders, lengths)'
frame: 'thorax (REP-103: x forward, y left, z up; origin midway between the shoulder
  centres) [m]'
left:
  shoulder: [0.012035366666666452, 0.18354265777777304, -0.0037634333333333614]
  upper_arm_m: 0.2979984444444444
  forearm_m: 0.19953336888888887
right:
  shoulder: [-0.012035366666666452, -0.18354265777777304, 0.003763433333333355]
  upper_arm_m: 0.2963530888888889
  forearm_m: 0.20257008

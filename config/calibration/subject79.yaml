# hdrrt_ros subject calibration (human -> robot mapping, Sec. III-A of [1])
format_version: 1
subject: '79'
source: '79_02.bvh (bvh2bag: mean shoulders, lengths)'
frame: 'thorax (REP-103: x forward, y left, z up; origin midway between the shoulder
  centres) [m]'
left:
  shoulder: [-0.005832, 0.191584, -0.002777]
  upper_arm_m: 0.269858
  forearm_m: 0.202418
right:
  shoulder: [0.005832, -0.191584, 0.002777]
  upper_arm_m: 0.253386
  forearm_m: 0.209132

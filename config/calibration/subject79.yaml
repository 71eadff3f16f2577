# hdrrt_ros subject calibration (human -> robot mapping, Sec. III-A of [1])
format_version: 1
subject: '79'
source: '79_02.bvh (bvh2bag: mean shoulders, lengths)'
frame: 'thorax (REP-103: x forward, y left, z up; origin midway between the shoulder
  centres) [m]'
left:
  shoulder: [-0.0058321222222222765, 0.19158401555555174, -0.002777066666666665]
  upper_arm_m: 0.2698580666666666
  forearm_m: 0.20241824444444445
right:
  shoulder: [0.0058321222222222704, -0.1915840155555518, 0.0027770666666666697]
  upper_arm_m: 0.2533864488888889
  forearm_m: 0.20913231111111108

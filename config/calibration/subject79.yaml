# hdrrt_ros subject calibration (human -> robot mapping, Sec. III-A of [1])
format_version: 1
subject: '79'
source: '79_69.bvh (hdrrt_calibrate: mean shoulders and segment lengths; hand alignment
  onto the anatomical hand frame)'
frame: 'thorax (REP-103: x forward, y left, z up; origin midway between the shoulder
  centres) [m]'
left:
  shoulder: [-0.005832122222222295, 0.19158401555555152, -0.0027770666666666727]
  upper_arm_m: 0.2698580666666666
  forearm_m: 0.20241824444444442
  hand_alignment_rpy: [-0.036158494026398154, -0.5231059888153572, 0.1348882814725204]
right:
  shoulder: [0.0058321222222222895, -0.19158401555555152, 0.002777066666666666]
  upper_arm_m: 0.25338644888888895
  forearm_m: 0.20913231111111108
  hand_alignment_rpy: [0.048535196572951925, -0.4374294169043202, -0.21754206857807404]

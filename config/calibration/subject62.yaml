# hdrrt_ros subject calibration (human -> robot mapping, Sec. III-A of [1])
format_version: 1
subject: '62'
source: '62_22.bvh (hdrrt_calibrate: mean shoulders and segment lengths; hand alignment
  onto the anatomical hand frame)'
frame: 'thorax (REP-103: x forward, y left, z up; origin midway between the shoulder
  centres) [m]'
left:
  shoulder: [0.012035366666666466, 0.18354265777777326, -0.003763433333333356]
  upper_arm_m: 0.2979984444444445
  forearm_m: 0.19953336888888887
  hand_alignment_rpy: [0.1839404745166375, 1.0986896845521603, 0.2990571538574354]
right:
  shoulder: [-0.012035366666666466, -0.18354265777777326, 0.003763433333333355]
  upper_arm_m: 0.2963530888888889
  forearm_m: 0.20257008
  hand_alignment_rpy: [-0.05842069367664364, 0.3406725841939135, -0.3365332686484571]

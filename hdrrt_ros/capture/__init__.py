"""Human motion capture → robot joint space (Sec. III-A of [1]).

Rooms of this layer (it imports :mod:`hdrrt_ros.core`, :mod:`hdrrt_ros.io` and
:mod:`hdrrt_ros.robot`, never ROS):

- :mod:`~hdrrt_ros.capture.bvh`: BVH reading, forward kinematics, arm motions,
  approach-phase segmentation;
- :mod:`~hdrrt_ros.capture.mapping`: subject calibration and the human → robot mapping;
- :mod:`~hdrrt_ros.capture.trackers`: tracker bags ↔ arm motions;
- :mod:`~hdrrt_ros.capture.calibrate`: calibration files from a raw bag or a BVH
  motion (``hdrrt_calibrate``);
- :mod:`~hdrrt_ros.capture.live`: the live mapping the recorder node runs
  (parameters, stamp synchroniser, input checks, one pair at a time).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

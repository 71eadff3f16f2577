"""The dual-UR5 robot: description, pinocchio model, collision scene, UR kinematics.

Rooms of this layer (it imports :mod:`hdrrt_ros.core` and :mod:`hdrrt_ros.io`,
never ROS):

- :mod:`~hdrrt_ros.robot.description`: ``config/robot/dual_ur5.yaml``, shapes, rotations;
- :mod:`~hdrrt_ros.robot.urdf`: the URDF generated from the description;
- :mod:`~hdrrt_ros.robot.model`: :class:`~hdrrt_ros.robot.model.DualArmRobot` (pinocchio + coal);
- :mod:`~hdrrt_ros.robot.scene`: the collision scene that feeds the field of [1]
  (:class:`~hdrrt_ros.robot.scene.DualArmScene`, the assembly task);
- :mod:`~hdrrt_ros.robot.ur_kinematics`: closed-form UR forward/inverse kinematics;
- :mod:`~hdrrt_ros.robot.limits`: MoveIt ``joint_limits.yaml``;
- :mod:`~hdrrt_ros.robot.planar`: the planar arm of the paper's conceptual example.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

"""What the nodes call: the planning pipeline and the plan service's error codes.

This layer composes the core, the robot, the capture chain and the bags into
the jobs a node does (validate a request, plan it, time it, measure it); it
never imports rclpy, so every behaviour of the nodes is testable without ROS.
"""

"""ROS 2 nodes: thin shells that convert messages and call :mod:`hdrrt_ros.core`.

Importing this package imports rclpy; the rest of hdrrt_ros never does.
"""

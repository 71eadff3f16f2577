"""hdrrt_ros: human-like motion planning by demonstration for dual-arm robots.

The package top level is ROS-free: importing it never loads rclpy. The ROS 2
nodes live in :mod:`hdrrt_ros.nodes` and are imported only by their entry
points.
"""

__all__ = []

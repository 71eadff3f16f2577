"""The 3D browser viewer of demonstrations and planned paths (``hdrrt_view``).

- :mod:`~hdrrt_ros.viewer.geometry`: the dual-UR5's primitives and kinematics
  (pinocchio), visual and collision;
- :mod:`~hdrrt_ros.viewer.motions`: what is played (bags, planned
  trajectories), per-segment η and its colours;
- :mod:`~hdrrt_ros.viewer.app`: the viser scene, timeline and HTML export;
- :mod:`~hdrrt_ros.viewer.session`: :func:`view` and :func:`write_viewer_html`;
- :mod:`~hdrrt_ros.viewer.foxglove`: MCAP files for Foxglove/Lichtblick;
- :mod:`~hdrrt_ros.viewer.live`: live topics (the only module that loads rclpy);
- :mod:`~hdrrt_ros.viewer.headless`: headless Chromium for checks and screenshots.

Importing this package loads neither rclpy nor viser.
"""

from .session import load_assets, view, write_viewer_html

__all__ = ['load_assets', 'view', 'write_viewer_html']

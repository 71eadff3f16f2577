"""ROS 2 nodes: thin shells that convert messages and call the layers below.

The planner calls :mod:`hdrrt_ros.pipeline.planning`, the evaluator
:mod:`hdrrt_ros.pipeline.evaluation`, the recorder :mod:`hdrrt_ros.capture.live`
and ``hdrrt_replay`` :mod:`hdrrt_ros.io.playback`; every node declares its
parameters with :class:`~hdrrt_ros.nodes.parameters.ParamsBinding` and runs with
:func:`~hdrrt_ros.nodes.runtime.run_node` (exit codes there).

Importing this package imports rclpy; the rest of hdrrt_ros never does.
"""

"""What the nodes call: the planning pipeline and the plan service's error codes.

This layer composes the core, the robot, the capture chain and the bags into
the jobs a node does (validate a request, plan it, time it, measure it); it
never imports rclpy, so every behaviour of the nodes is testable without ROS.

- :mod:`~hdrrt_ros.pipeline.config`: :class:`PlanningConfig` (ROS namespace
  ``planning``), the planner ids and spaces, the task's parameters;
- :mod:`~hdrrt_ros.pipeline.requests`: :class:`PlanRequest`, the size bounds
  and the validation, in the order of the error-code table;
- :mod:`~hdrrt_ros.pipeline.queue`: one plan at a time, a bounded queue, "busy";
- :mod:`~hdrrt_ros.pipeline.planning`: :class:`PlanningPipeline` (set-up,
  demonstrations, fields, execution, timing, metrics);
- :mod:`~hdrrt_ros.pipeline.outcome`: progress, metrics and the outcome;
- :mod:`~hdrrt_ros.pipeline.artificial`: the artificial path of Table III, case f;
- :mod:`~hdrrt_ros.pipeline.error_codes`: MoveIt's error codes.
"""

r"""Live mode: show every ``trajectory_msgs/JointTrajectory`` received on a topic.

This is the only module of :mod:`hdrrt_ros.viewer` that imports rclpy, and
only when a :class:`LiveTrajectories` is started. It subscribes to the topic
(``/planner/planned_trajectory`` by default) with the planner's QoS
(reliable, transient local, so the last plan published before the viewer
started arrives too), turns each message into a
:class:`~hdrrt_ros.viewer.motions.Motion` (joints matched by name), scores it
when a scorer is given, and shows it in the topic's slot of the viewer,
replacing the previous one.
"""

from __future__ import annotations

import threading
from typing import Callable, Sequence

import numpy as np

from .app import MotionViewer
from .motions import Motion

__all__ = ['LiveTrajectories', 'DEFAULT_TOPIC', 'motion_from_trajectory']

DEFAULT_TOPIC = '/planner/planned_trajectory'


def motion_from_trajectory(msg, label: str, source: str = '') -> Motion:
    """Convert a ``trajectory_msgs/msg/JointTrajectory`` to a :class:`Motion`.

    Raises
    ------
    ValueError
        No points, or a point whose positions do not match ``joint_names``.
    """
    names = tuple(msg.joint_names)
    if not msg.points:
        raise ValueError(f'{source or label}: trajectory has no points')
    positions = []
    times = []
    for k, p in enumerate(msg.points):
        if len(p.positions) != len(names):
            raise ValueError(f'{source or label}: point {k} has {len(p.positions)} positions '
                             f'for {len(names)} joints')
        positions.append(np.asarray(p.positions, dtype=float))
        times.append(p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec)
    times_s = np.maximum.accumulate(np.asarray(times) - times[0])
    return Motion(label, times_s, np.array(positions), names, source=source)


class LiveTrajectories:
    """Subscribe to JointTrajectory topics and show each new message in a viewer.

    Parameters
    ----------
    viewer : MotionViewer
    topics : sequence of str
        One slot in the viewer per topic.
    scorer : callable, optional
        ``Motion -> Motion`` that adds η and Q_P (e.g. ``score_motion`` with
        the cells bound).
    on_motion : callable, optional
        Called with (topic, motion) after each one is shown.

    Attributes
    ----------
    received : dict of str to int
        Messages shown per topic.
    errors : list of str
        Messages that could not be shown, with the reason.
    """

    def __init__(self, viewer: MotionViewer, topics: Sequence[str] = (DEFAULT_TOPIC,), *,
                 scorer: Callable[[Motion], Motion] | None = None,
                 on_motion: Callable[[str, Motion], None] | None = None) -> None:
        self.viewer = viewer
        self.topics = tuple(topics)
        self.scorer = scorer
        self.on_motion = on_motion
        self.received = {t: 0 for t in self.topics}
        self.errors: list[str] = []
        self._slots: dict[str, int] = {}
        self._context = None
        self._node = None
        self._executor = None
        self._thread: threading.Thread | None = None

    def start(self) -> LiveTrajectories:
        """Create the ROS node (own context) and spin it in a background thread."""
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from trajectory_msgs.msg import JointTrajectory
        self._context = rclpy.Context()
        rclpy.init(context=self._context, args=[])
        self._node = rclpy.create_node('hdrrt_view', context=self._context)
        qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
        for topic in self.topics:
            self._node.create_subscription(
                JointTrajectory, topic,
                lambda msg, topic=topic: self.trajectory_callback(topic, msg), qos)
        self._executor = SingleThreadedExecutor(context=self._context)
        self._executor.add_node(self._node)
        self._thread = threading.Thread(target=self._spin, name='hdrrt_view live', daemon=True)
        self._thread.start()
        return self

    def _spin(self) -> None:
        while self._context is not None and self._context.ok():
            self._executor.spin_once(timeout_sec=0.1)

    def trajectory_callback(self, topic: str, msg) -> None:
        """Show one received trajectory in the topic's slot."""
        n = self.received[topic] + 1
        try:
            motion = motion_from_trajectory(msg, f'{topic} #{n}', source=topic)
            if self.scorer is not None:
                motion = self.scorer(motion)
        except (ValueError, KeyError) as err:
            self.errors.append(f'{topic}: {err}')
            if self._node is not None:
                self._node.get_logger().warn(f'cannot show a trajectory of {topic}: {err}')
            return
        if topic in self._slots:
            self.viewer.replace_motion(self._slots[topic], motion)
        else:
            self._slots[topic] = self.viewer.add_motion(motion)
        self.received[topic] = n
        if self._node is not None:
            self._node.get_logger().info(
                f'showing {motion.label}: {len(motion.times_s)} points, '
                f'{motion.duration_s:.2f} s')
        if self.on_motion is not None:
            self.on_motion(topic, motion)

    def close(self) -> None:
        """Stop spinning and shut the node's context down."""
        import rclpy
        context, self._context = self._context, None
        if self._thread is not None:
            self._thread.join(5.0)
        if self._node is not None:
            self._node.destroy_node()
        if context is not None:
            rclpy.shutdown(context=context)

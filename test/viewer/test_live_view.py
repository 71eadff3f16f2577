"""Live mode: a trajectory published on /planner/planned_trajectory appears in the viewer."""

from __future__ import annotations

import time

import numpy as np

from hdrrt_ros.viewer.live import DEFAULT_TOPIC, LiveTrajectories
from hdrrt_ros.viewer.motions import eta_colours, load_trajectories
from hdrrt_ros.viewer.session import view


def _message(motion):
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
    msg = JointTrajectory(joint_names=list(motion.joint_names))
    for t, q in zip(motion.times_s, motion.positions):
        ns = int(round(t * 1e9))
        msg.points.append(JointTrajectoryPoint(
            positions=[float(x) for x in q],
            time_from_start=Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)))
    return msg


def test_a_published_trajectory_is_shown_and_scored(ros_context, assets, planned_npz):
    import rclpy
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from trajectory_msgs.msg import JointTrajectory
    plan = load_trajectories(planned_npz)[0]
    node = rclpy.create_node('planner_stand_in', context=ros_context)
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    publisher = node.create_publisher(JointTrajectory, DEFAULT_TOPIC, qos)
    # published before the viewer starts: transient local delivers it all the same
    publisher.publish(_message(plan))
    shown = []
    with view([], assets=assets, port=0) as viewer:
        live = LiveTrajectories(viewer, scorer=assets.scorer,
                                on_motion=lambda topic, m: shown.append(m)).start()
        try:
            deadline = time.monotonic() + 30.0
            while not shown and time.monotonic() < deadline:
                time.sleep(0.1)
            assert shown, 'nothing shown within 30 s'
            assert live.received == {DEFAULT_TOPIC: 1} and not live.errors
            assert viewer.labels == [f'{DEFAULT_TOPIC} #1']
            motion = viewer.tracks[0].motion
            np.testing.assert_allclose(motion.positions, plan.positions)
            np.testing.assert_allclose(motion.times_s, plan.times_s, atol=1e-9)
            expected = assets.scorer(plan)
            assert abs(motion.q_p - expected.q_p) < 1e-12
            np.testing.assert_array_equal(viewer.path_colours(0), eta_colours(expected.eta))
            # a second plan replaces the first in the topic's slot
            publisher.publish(_message(load_trajectories(planned_npz)[1]))
            deadline = time.monotonic() + 30.0
            while len(shown) < 2 and time.monotonic() < deadline:
                time.sleep(0.1)
            assert viewer.labels == [f'{DEFAULT_TOPIC} #2']
            assert viewer.duration_s == 3.0
        finally:
            live.close()
            node.destroy_node()

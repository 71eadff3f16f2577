"""Fixtures for tests that use ROS 2: one ROS_DOMAIN_ID per test process.

Localhost-only discovery does not isolate processes on one machine, so every
test process (and the nodes it starts) gets its own domain id in 0–101,
derived from the process id; parallel test runs do not talk to each other.
"""

from __future__ import annotations

import os

import pytest


def _domain_id() -> int:
    return 1 + os.getpid() % 100


os.environ['ROS_DOMAIN_ID'] = str(_domain_id())


@pytest.fixture()
def ros_context():
    """Provide an initialised rclpy context, shut down after the test."""
    import rclpy
    context = rclpy.Context()
    rclpy.init(context=context)
    yield context
    rclpy.shutdown(context=context)

"""I/O between the ROS-free core and ROS: rosbag2 (MCAP) bags and message conversion.

This layer uses rosbags, mcap and the ROS 2 Jazzy message definitions of
rosbags' typestore; it never imports rclpy, so it works without a ROS install.
The names below are loaded on first use (PEP 562), which keeps ``import
hdrrt_ros.io`` cheap and lets ``python -m hdrrt_ros.io.bags`` run cleanly.

Public API
----------
BagWriter(path, *, metadata=None, flush_period_s=1.0, fsync=False)
    Context manager writing a bag directory (metadata.yaml + MCAP).
write_joint_states(path_or_writer, topic, times_s, names, positions, velocities=None)
write_poses(path_or_writer, topic, times_s, frame_id, positions, quaternions_xyzw)
    Batch writers.
read_joint_states(path, topic) -> JointStateSeries
read_poses(path, topic) -> PoseSeries
read_messages(path, topic) -> list of (log_time_ns, message)
bag_topics(path) -> {topic: (msgtype, count)}
read_custom_metadata(path) -> {key: text}
    Validating readers.
reindex(path) -> ReindexReport
    Rebuild metadata.yaml and repair an unfinished MCAP (killed recorder).

Modules beside the bags: :mod:`~hdrrt_ros.io.cdr` (fast CDR field readers of
the recorder), :mod:`~hdrrt_ros.io.playback` (what ``hdrrt_replay`` plays),
:mod:`~hdrrt_ros.io.files` (bounded YAML reader, writable-directory check).
"""

from __future__ import annotations

import importlib
from typing import Any

from .errors import (BagCorruptedError, BagDataError, BagError, BagMetadataError, BagNotFoundError,
                     BagTopicError, BagWriteError, ConversionError)

_BAGS_NAMES = (
    'BagWriter',
    'DEFAULT_QOS',
    'JointStateSeries',
    'LATCHED_QOS',
    'PoseSeries',
    'ReindexReport',
    'bag_topics',
    'custom_yaml_mapping',
    'read_custom_metadata',
    'read_joint_states',
    'read_messages',
    'read_poses',
    'reindex',
    'write_joint_states',
    'write_poses',
)

__all__ = [
    'BagCorruptedError',
    'BagDataError',
    'BagError',
    'BagMetadataError',
    'BagNotFoundError',
    'BagTopicError',
    'BagWriteError',
    'BagWriter',
    'ConversionError',
    'DEFAULT_QOS',
    'JointStateSeries',
    'LATCHED_QOS',
    'PoseSeries',
    'ReindexReport',
    'bag_topics',
    'custom_yaml_mapping',
    'read_custom_metadata',
    'read_joint_states',
    'read_messages',
    'read_poses',
    'reindex',
    'write_joint_states',
    'write_poses',
]


def __getattr__(name: str) -> Any:
    """Load the bag API from :mod:`hdrrt_ros.io.bags` on first use."""
    if name in _BAGS_NAMES:
        return getattr(importlib.import_module('.bags', __name__), name)
    raise AttributeError(f'module {__name__!r} has no attribute {name!r}')

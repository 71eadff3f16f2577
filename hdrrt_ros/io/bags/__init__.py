"""rosbag2 bags (metadata.yaml + MCAP) without ROS: write, read, validate, recover.

The demonstrations of [1] (Sec. III-A) are ROS 2 Jazzy bags. The package has
one module per job; every public name is also importable from here:

* :mod:`.writer`: :class:`BagWriter`, :func:`write_joint_states`,
  :func:`write_poses`; QoS profiles :data:`DEFAULT_QOS`, :data:`LATCHED_QOS`;
* :mod:`.reader`: :func:`read_joint_states`, :func:`read_poses`,
  :func:`read_messages`, :func:`bag_topics`, :func:`read_custom_metadata`,
  :func:`custom_yaml_mapping`, :func:`open_bag`, :func:`corrupted_bag_error`;
* :mod:`.recovery`: :func:`reindex` (scan with mcap's reader, rewrite,
  rebuild ``metadata.yaml``);
* :mod:`.cli`: the ``hdrrt_bag`` command (also ``python -m hdrrt_ros.io.bags``);
* :mod:`.common`: format constants shared by the others and :func:`typestore`.

Every failure is a :class:`~hdrrt_ros.io.errors.BagError` naming the file,
the topic and what was expected.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from .cli import main
from .common import (BAG_VERSION, CUSTOM_DATA_FILE, DAMAGED_SUFFIX, JOINT_STATE,
                     METADATA_FILE, POSE_STAMPED, QUATERNION_TOLERANCE, STORE, typestore)
from .reader import (bag_topics, corrupted_bag_error, custom_yaml_mapping, JointStateSeries,
                     open_bag, PoseSeries, read_custom_metadata, read_joint_states,
                     read_messages, read_poses)
from .recovery import reindex, ReindexReport
from .writer import BagWriter, DEFAULT_QOS, LATCHED_QOS, write_joint_states, write_poses

__all__ = [
    'BAG_VERSION',
    'CUSTOM_DATA_FILE',
    'DAMAGED_SUFFIX',
    'DEFAULT_QOS',
    'JOINT_STATE',
    'LATCHED_QOS',
    'METADATA_FILE',
    'POSE_STAMPED',
    'QUATERNION_TOLERANCE',
    'STORE',
    'BagWriter',
    'JointStateSeries',
    'PoseSeries',
    'ReindexReport',
    'bag_topics',
    'corrupted_bag_error',
    'custom_yaml_mapping',
    'main',
    'open_bag',
    'read_custom_metadata',
    'read_joint_states',
    'read_messages',
    'read_poses',
    'reindex',
    'typestore',
    'write_joint_states',
    'write_poses',
]

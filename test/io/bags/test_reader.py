"""io/bags/reader.py: validating readers and the errors that name file, topic and fix."""

from __future__ import annotations

import io

from mcap.reader import make_reader
import numpy as np
import pytest

from hdrrt_ros.core.errors import HdrrtError
from hdrrt_ros.io import (bag_topics, BagCorruptedError, BagDataError, BagMetadataError,
                          BagNotFoundError, BagTopicError, BagWriter, read_custom_metadata,
                          read_joint_states, read_messages, read_poses, reindex)
from hdrrt_ros.io import bags

from bagdata import JS_TOPIC, POSE_TOPIC


def test_read_messages_of_a_type_outside_the_jazzy_typestore(tmp_path):
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import get_types_from_msg, get_typestore, Stores
    store = get_typestore(Stores.ROS2_JAZZY)
    store.register(get_types_from_msg('float64 x\nstring label', 'hdrrt_test_msgs/msg/Sample'))
    sample = store.types['hdrrt_test_msgs/msg/Sample']
    path = tmp_path / 'custom_type'
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection('/sample', 'hdrrt_test_msgs/msg/Sample', typestore=store)
        for k in range(3):
            writer.write(conn, k, store.serialize_cdr(sample(x=k / 2, label=f's{k}'),
                                                      'hdrrt_test_msgs/msg/Sample'))
    got = read_messages(path, '/sample')
    assert [(t, m.x, m.label) for t, m in got] == [(0, 0.0, 's0'), (1, 0.5, 's1'),
                                                   (2, 1.0, 's2')]


def test_missing_path_and_file_instead_of_directory(tmp_path):
    with pytest.raises(BagNotFoundError, match='no such bag') as err:
        read_joint_states(tmp_path / 'nope', JS_TOPIC)
    assert str(tmp_path / 'nope') in str(err.value)
    assert isinstance(err.value, HdrrtError)
    (tmp_path / 'x.mcap').write_bytes(b'')
    with pytest.raises(BagNotFoundError, match='expected a rosbag2 directory'):
        bag_topics(tmp_path / 'x.mcap')
    with pytest.raises(BagNotFoundError):
        reindex(tmp_path / 'nope')


def test_missing_or_invalid_metadata_says_how_to_recover(demo_bag):
    path, _ = demo_bag
    meta = path / 'metadata.yaml'
    text = meta.read_text()
    meta.unlink()
    for reader in (bag_topics, read_custom_metadata,
                   lambda p: read_joint_states(p, JS_TOPIC)):
        with pytest.raises(BagMetadataError, match='reindex') as err:
            reader(path)
        assert 'metadata.yaml: missing' in str(err.value) and 'demo.mcap' in str(err.value)
    meta.write_text('rosbag2_bagfile_information: [unclosed\n')
    with pytest.raises(BagMetadataError, match='unreadable.*reindex'):
        bag_topics(path)
    meta.write_text(text.replace('storage_identifier: mcap', 'storage_identifier: sqlite3'))
    with pytest.raises(BagMetadataError, match='expected "mcap"'):
        bag_topics(path)
    meta.write_text(text.replace('- demo.mcap', '- other.mcap'))
    with pytest.raises(BagNotFoundError, match='other.mcap'):
        bag_topics(path)


def test_truncated_or_corrupted_mcap_is_a_clear_error(demo_bag):
    path, _ = demo_bag
    mcap = path / 'demo.mcap'
    data = mcap.read_bytes()
    mcap.write_bytes(data[:len(data) // 2])
    with pytest.raises(BagCorruptedError) as err:
        read_joint_states(path, JS_TOPIC)
    msg = str(err.value)
    assert str(mcap) in msg and 'truncated or corrupted' in msg and 'reindex' in msg
    assert err.value.__cause__ is not None  # the rosbags error is chained, not lost

    corrupted = bytearray(data)
    chunk = make_reader(io.BytesIO(data)).get_summary().chunk_indexes[0]
    mid = chunk.chunk_start_offset + chunk.chunk_length // 2
    corrupted[mid:mid + 1024] = b'\xff' * 1024
    mcap.write_bytes(bytes(corrupted))
    with pytest.raises(BagCorruptedError, match='demo.mcap') as err:
        read_joint_states(path, JS_TOPIC)
    assert JS_TOPIC in str(err.value) or 'reindex' in str(err.value)


def test_absent_topic_and_wrong_type(demo_bag):
    path, _ = demo_bag
    with pytest.raises(BagTopicError) as err:
        read_joint_states(path, '/demonstration/joint_state')
    msg = str(err.value)
    assert "'/demonstration/joint_state' not found" in msg and bags.JOINT_STATE in msg
    assert JS_TOPIC in msg and str(path) in msg  # lists what is there
    with pytest.raises(BagTopicError, match=r'has type geometry_msgs/msg/PoseStamped; '
                                            r'expected sensor_msgs/msg/JointState'):
        read_joint_states(path, POSE_TOPIC)
    with pytest.raises(BagTopicError, match='expected geometry_msgs/msg/PoseStamped'):
        read_poses(path, JS_TOPIC)


def _raw_joint_state(bag, t_ns, names, position):
    """Build a message bypassing the writer's validation (to test the readers')."""
    return bag._joint_state_msg(t_ns, '', list(names), np.asarray(position, float), None,
                                None)


def test_reader_rejects_inconsistent_names_nan_and_empty_topics(tmp_path):
    names_bag = tmp_path / 'names'
    with BagWriter(names_bag) as bag:
        bag.write(JS_TOPIC, 0, _raw_joint_state(bag, 0, ['a', 'b'], [0.0, 1.0]))
        bag.write(JS_TOPIC, 10, _raw_joint_state(bag, 10, ['a', 'c'], [0.0, 1.0]))
        bag.add_topic('/empty', bags.JOINT_STATE)
    with pytest.raises(BagDataError, match=r"message 1 .* has joint names \['a', 'c'\], "
                                           r"expected \['a', 'b'\]"):
        read_joint_states(names_bag, JS_TOPIC)
    with pytest.raises(BagDataError, match="'/empty' holds no messages"):
        read_joint_states(names_bag, '/empty')

    nan_bag = tmp_path / 'nan'
    with BagWriter(nan_bag) as bag:
        for k in range(3):
            bag.write(JS_TOPIC, k, _raw_joint_state(bag, k, ['a', 'b'],
                                                    [0.0, np.nan if k == 2 else 1.0]))
    with pytest.raises(BagDataError, match=r"message 2 .*position of joint 'b' is nan"):
        read_joint_states(nan_bag, JS_TOPIC)

    short_bag = tmp_path / 'short'
    with BagWriter(short_bag) as bag:
        bag.write(JS_TOPIC, 0, _raw_joint_state(bag, 0, ['a', 'b'], [0.0]))
    with pytest.raises(BagDataError, match='has 1 position values, expected 2'):
        read_joint_states(short_bag, JS_TOPIC)


def test_reader_rejects_mixed_frames_and_bad_quaternions(tmp_path):
    path = tmp_path / 'frames'
    with BagWriter(path) as bag:
        bag.write_pose_stamped(POSE_TOPIC, 0, 'thorax', [0, 0, 0], [0, 0, 0, 1])
        bag.write_pose_stamped(POSE_TOPIC, 1, 'world', [0, 0, 0], [0, 0, 0, 1])
        bag.write(POSE_TOPIC + '_zero', 0, bag._pose_msg(0, 'thorax', np.zeros(3), np.zeros(4)))
    with pytest.raises(BagDataError, match="message 1 .* in frame 'world'; expected 'thorax'"):
        read_poses(path, POSE_TOPIC)
    with pytest.raises(BagDataError, match=r"message 0 .* in frame 'thorax'; expected 'world' "
                                           r"\(expected_frame_id\)"):
        read_poses(path, POSE_TOPIC, expected_frame_id='world')
    with pytest.raises(BagDataError, match='norm 0; expected a unit quaternion'):
        read_poses(path, POSE_TOPIC + '_zero')

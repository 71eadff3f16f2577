"""io/bags/writer.py: round trips through rosbags and mcap, metadata, flush policy, checks."""

from __future__ import annotations

import json
import time

from mcap.reader import make_reader
import numpy as np
import pytest
from rosbags.rosbag2 import Reader
import yaml

from hdrrt_ros.core.errors import HdrrtError
from hdrrt_ros.io import (bag_topics, BagDataError, BagTopicError, BagWriteError, BagWriter,
                          read_custom_metadata, read_joint_states, read_messages, read_poses,
                          write_joint_states, write_poses)
from hdrrt_ros.io import bags

from bagdata import (bag_metadata, CALIBRATION, JS_TOPIC, mcap_decoded, NAMES, POSE_TOPIC, REPORT,
                     ROOT)


def test_round_trip_with_rosbags_and_mcap_readers(demo_bag):
    path, d = demo_bag
    js = read_joint_states(path, JS_TOPIC)
    assert js.names == tuple(NAMES)
    np.testing.assert_allclose(js.times_s, d['t'], rtol=0, atol=1e-9)
    np.testing.assert_array_equal(js.positions, d['q'])
    np.testing.assert_array_equal(js.velocities, d['dq'])
    assert js.efforts is None
    poses = read_poses(path, POSE_TOPIC, expected_frame_id='thorax')
    assert poses.frame_id == 'thorax'
    np.testing.assert_allclose(poses.times_s, d['t'], rtol=0, atol=1e-9)
    np.testing.assert_array_equal(poses.positions, d['p'])
    np.testing.assert_array_equal(poses.quaternions_xyzw, d['quat'])

    # the same messages through the independent mcap reader
    decoded = mcap_decoded(path)
    assert set(decoded) == {JS_TOPIC, POSE_TOPIC}
    t_ns = np.round(d['t'] * 1e9).astype(np.int64)
    js_msgs = decoded[JS_TOPIC]
    assert [m[0] for m in js_msgs] == t_ns.tolist()
    assert {m[1] for m in js_msgs} == {bags.JOINT_STATE}
    for i, (log_ns, _, msg) in enumerate(js_msgs):
        assert msg.name == NAMES
        assert msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec == log_ns
        np.testing.assert_array_equal(msg.position, d['q'][i])
        np.testing.assert_array_equal(msg.velocity, d['dq'][i])
        assert msg.effort.size == 0
    pose_msgs = decoded[POSE_TOPIC]
    assert [m[0] for m in pose_msgs] == t_ns.tolist()
    for i, (_, _, msg) in enumerate(pose_msgs):
        assert msg.header.frame_id == 'thorax'
        o = msg.pose.orientation
        np.testing.assert_array_equal(
            [msg.pose.position.x, msg.pose.position.y, msg.pose.position.z], d['p'][i])
        np.testing.assert_array_equal([o.x, o.y, o.z, o.w], d['quat'][i])

    # and the generic reader returns the same log times
    generic = read_messages(path, JS_TOPIC, msgtype=bags.JOINT_STATE)
    assert [t for t, _ in generic] == t_ns.tolist()


def test_single_message_writers_and_log_time_source(tmp_path):
    path = tmp_path / 'single'
    with BagWriter(path) as bag:
        for k in range(5):
            # header stamp = log time = t_ns
            bag.write_joint_state('/glove/left', 10**9 + k * 10**7, ['a', 'b'], [k, -k],
                                  efforts=[0.5, 0.25], frame_id='left_hand')
            bag.write_pose_stamped('/tracker/right_wrist', 10**9 + k * 10**7, 'thorax',
                                   [k, 0.0, 1.0], [0.0, 0.0, np.sin(0.1), np.cos(0.1)])
        assert bag.message_counts == {'/glove/left': 5, '/tracker/right_wrist': 5}
    js = read_joint_states(path, '/glove/left', time_source='log')
    np.testing.assert_allclose(js.times_s, 1.0 + 0.01 * np.arange(5), atol=1e-9)
    np.testing.assert_array_equal(js.efforts, np.tile([0.5, 0.25], (5, 1)))
    assert js.velocities is None
    assert read_messages(path, '/glove/left')[0][1].header.frame_id == 'left_hand'
    assert read_poses(path, '/tracker/right_wrist').positions[-1].tolist() == [4.0, 0.0, 1.0]


def test_metadata_yaml_has_the_fields_ros2_bag_expects(demo_bag):
    path, d = demo_bag
    info = bag_metadata(path)
    t_ns = np.round(d['t'] * 1e9).astype(np.int64)
    assert info['version'] == bags.BAG_VERSION == 9
    assert info['storage_identifier'] == 'mcap'
    assert info['relative_file_paths'] == ['demo.mcap']
    assert info['message_count'] == 2 * t_ns.size
    assert info['starting_time']['nanoseconds_since_epoch'] == t_ns[0]
    assert info['duration']['nanoseconds'] == t_ns[-1] - t_ns[0]
    assert info['files'][0]['path'] == 'demo.mcap'
    assert info['files'][0]['message_count'] == 2 * t_ns.size
    assert info['compression_format'] == '' and info['compression_mode'] == ''
    topics = {x['topic_metadata']['name']: x for x in info['topics_with_message_count']}
    assert set(topics) == {JS_TOPIC, POSE_TOPIC}
    for name, msgtype in ((JS_TOPIC, bags.JOINT_STATE), (POSE_TOPIC, bags.POSE_STAMPED)):
        meta = topics[name]['topic_metadata']
        assert topics[name]['message_count'] == t_ns.size
        assert meta['type'] == msgtype
        assert meta['serialization_format'] == 'cdr'
        assert meta['type_description_hash'] == bags.typestore().hash_rihs01(msgtype)
        [qos] = meta['offered_qos_profiles']  # Jazzy (v9): a list of profiles, names in text
        assert (qos['reliability'], qos['durability'], qos['history'], qos['depth']) == \
            ('reliable', 'volatile', 'keep_last', 10)
        assert qos['deadline'] == {'sec': 9223372036, 'nsec': 854775807}
    assert bag_topics(path) == {JS_TOPIC: (bags.JOINT_STATE, t_ns.size),
                                POSE_TOPIC: (bags.POSE_STAMPED, t_ns.size)}
    # the side file is gone once metadata.yaml holds the custom data
    assert not (path / bags.CUSTOM_DATA_FILE).exists()


def test_type_hashes_match_the_installed_jazzy_interfaces():
    share = ROOT / '.venv' / 'share'
    checked = 0
    for msgtype in (bags.JOINT_STATE, bags.POSE_STAMPED):
        pkg, _, name = msgtype.split('/')
        desc = share / pkg / 'msg' / f'{name}.json'
        if not desc.is_file():
            continue
        hashes = json.loads(desc.read_text())['type_hashes']
        expected = next(h['hash_string'] for h in hashes if h['type_name'] == msgtype)
        assert bags.typestore().hash_rihs01(msgtype) == expected
        checked += 1
    if not checked:
        pytest.skip('no Jazzy interface descriptions (share/*/msg/*.json) installed')


def test_custom_metadata_round_trip(demo_bag):
    path, _ = demo_bag
    custom = read_custom_metadata(path)
    assert custom == {'calibration': CALIBRATION, 'mapping_report': REPORT}
    assert yaml.safe_load(custom['calibration'])['arm_length_m'] == 0.62
    # rosbags' own reader sees it too, and so does the MCAP 'rosbag2' metadata record
    with Reader(path) as reader:
        assert reader.storage.metadata.custom == custom
    with open(path / 'demo.mcap', 'rb') as fh:
        records = {m.name: m.metadata for m in make_reader(fh).iter_metadata()}
    assert yaml.safe_load(records['rosbag2']['serialized_metadata'])['custom_data'] == custom


def test_rclpy_decodes_our_bytes_and_we_decode_rclpy_bytes(demo_bag, tmp_path):
    serialization = pytest.importorskip('rclpy.serialization')
    sensor_msgs = pytest.importorskip('sensor_msgs.msg')
    path, d = demo_bag
    raw = []
    with Reader(path) as reader:
        conns = [c for c in reader.connections if c.topic == JS_TOPIC]
        raw = [data for _, _, data in reader.messages(connections=conns)]
    msg = serialization.deserialize_message(raw[3], sensor_msgs.JointState)
    assert list(msg.name) == NAMES
    np.testing.assert_array_equal(msg.position, d['q'][3])

    # rmw_fastrtps pads JointState: our reader must accept what a live recorder gets
    out = tmp_path / 'from_rclpy'
    with BagWriter(out) as bag:
        bag.add_topic('/joint_states', bags.JOINT_STATE)
        for k in range(3):
            m = sensor_msgs.JointState(name=['a', 'b'], position=[float(k), 2.0])
            m.header.stamp.sec = k
            bag.write_serialized('/joint_states', k * 10**9, serialization.serialize_message(m))
    js = read_joint_states(out, '/joint_states')
    np.testing.assert_array_equal(js.positions, [[0.0, 2.0], [1.0, 2.0], [2.0, 2.0]])
    np.testing.assert_array_equal(js.times_s, [0.0, 1.0, 2.0])


def test_flush_policy_closes_one_chunk_per_second_of_data(tmp_path):
    t = np.arange(1200) / 120.0  # 10 s at 120 Hz
    q = np.zeros((t.size, 12))
    write_joint_states(tmp_path / 'flushed', JS_TOPIC, t, NAMES, q)
    with BagWriter(tmp_path / 'plain', flush_period_s=None) as bag:
        write_joint_states(bag, JS_TOPIC, t, NAMES, q)
    with BagWriter(tmp_path / 'synced', fsync=True) as bag:
        write_joint_states(bag, JS_TOPIC, t[:240], NAMES, q[:240])
    assert bag_topics(tmp_path / 'synced') == {JS_TOPIC: (bags.JOINT_STATE, 240)}
    with pytest.raises(HdrrtError, match='flush_period_s'):
        BagWriter(tmp_path / 'bad', flush_period_s=0.0)
    for name, n_chunks in (('flushed', 10), ('plain', 1)):
        with open(tmp_path / name / f'{name}.mcap', 'rb') as fh:
            chunks = make_reader(fh).get_summary().chunk_indexes
        assert len(chunks) == n_chunks
        if name == 'flushed':
            spans = [c.message_end_time - c.message_start_time for c in chunks]
            assert max(spans) < 10**9


def test_large_bag_rates(tmp_path, rng):
    n = 10_000
    t = np.arange(n) / 120.0
    q = rng.normal(size=(n, 12))
    t0 = time.perf_counter()
    write_joint_states(tmp_path / 'large', JS_TOPIC, t, NAMES, q, q)
    t1 = time.perf_counter()
    js = read_joint_states(tmp_path / 'large', JS_TOPIC)
    t2 = time.perf_counter()
    assert js.positions.shape == (n, 12)
    np.testing.assert_array_equal(js.velocities, q)
    size = (tmp_path / 'large' / 'large.mcap').stat().st_size
    print(f'\n10 000 JointState (12 joints, pos+vel): write {n / (t1 - t0):.0f} msg/s, '
          f'read {n / (t2 - t1):.0f} msg/s, {size / n:.0f} B/msg')


def test_writer_rejects_bad_input_before_creating_the_bag(tmp_path):
    path = tmp_path / 'bad'
    t = np.arange(4) / 30.0
    q = np.zeros((4, 12))
    cases = [
        (dict(positions=q[:, :11]), r'positions has shape \(4, 11\), expected \(4, 12\)'),
        (dict(positions=np.where(np.eye(4, 12) > 0, np.nan, 0.0)),
         r'positions\[0, 0\] = nan; expected finite'),
        (dict(times_s=t[::-1]), 'expected non-decreasing times'),
        (dict(names=NAMES[:-1] + [NAMES[0]]), 'duplicate joint names'),
        (dict(metadata={'calibration': {'subject': 62}}), 'expected str'),
    ]
    for change, pattern in cases:
        kwargs = dict(times_s=t, names=NAMES, positions=q) | change
        metadata = kwargs.pop('metadata', None)
        with pytest.raises(HdrrtError, match=pattern):
            write_joint_states(path, JS_TOPIC, metadata=metadata, **kwargs)
        assert not path.exists()
    with pytest.raises(BagDataError, match='norm'):
        write_poses(path, POSE_TOPIC, t, 'thorax', np.zeros((4, 3)), np.ones((4, 4)))
    assert not path.exists()


def test_writer_fails_fast_on_existing_or_unwritable_paths_and_misuse(tmp_path, demo_bag):
    existing, _ = demo_bag
    with pytest.raises(BagWriteError, match='exists already'):
        BagWriter(existing).open()
    (tmp_path / 'a_file').write_text('')
    with pytest.raises(BagWriteError, match='cannot create the bag') as err:
        BagWriter(tmp_path / 'a_file' / 'bag').open()
    assert isinstance(err.value.__cause__, OSError)
    bag = BagWriter(tmp_path / 'misuse')
    with pytest.raises(BagWriteError, match='not open'):
        bag.write_joint_state(JS_TOPIC, 0, ['a'], [0.0])
    with bag:
        bag.write_joint_state(JS_TOPIC, 0, ['a'], [0.0])
        with pytest.raises(BagTopicError, match='holds sensor_msgs/msg/JointState, got a '
                                                'geometry_msgs/msg/PoseStamped'):
            bag.write_pose_stamped(JS_TOPIC, 1, 'thorax', [0, 0, 0], [0, 0, 0, 1])
        with pytest.raises(BagTopicError, match='was added as sensor_msgs/msg/JointState'):
            bag.add_topic(JS_TOPIC, bags.POSE_STAMPED)
        with pytest.raises(BagTopicError, match='not an absolute ROS topic name'):
            bag.add_topic('joint states', bags.JOINT_STATE)
        with pytest.raises(BagTopicError, match='unknown message type'):
            bag.add_topic('/x', 'my_msgs/msg/Nothing')
        with pytest.raises(BagDataError, match='t_ns=-1'):
            bag.write_joint_state(JS_TOPIC, -1, ['a'], [0.0])
        with pytest.raises(BagTopicError, match='not registered'):
            bag.write_serialized('/unknown', 0, b'\x00\x01\x00\x00')
    with pytest.raises(BagWriteError, match='was closed'):
        bag.write_joint_state(JS_TOPIC, 2, ['a'], [0.0])
    assert read_joint_states(tmp_path / 'misuse', JS_TOPIC).positions.shape == (1, 1)


def test_exception_inside_the_block_still_finalises_the_bag(tmp_path):
    path = tmp_path / 'interrupted'
    with pytest.raises(KeyboardInterrupt):
        with BagWriter(path) as bag:
            bag.write_joint_state(JS_TOPIC, 0, ['a'], [1.0])
            raise KeyboardInterrupt  # what SIGINT raises in the recorder
    assert read_joint_states(path, JS_TOPIC).positions.tolist() == [[1.0]]

"""rosbag2 (MCAP) bags without ROS: round trips, metadata, errors, recovery after a kill."""

from __future__ import annotations

import io
import json
from pathlib import Path
import shutil
import signal
import subprocess
import sys
import textwrap
import time

from mcap.reader import make_reader
import numpy as np
import pytest
from rosbags.rosbag2 import Reader
import yaml

from hdrrt_ros.core.errors import HdrrtError
from hdrrt_ros.io import (bag_topics, BagCorruptedError, BagDataError, BagMetadataError,
                          BagNotFoundError, BagTopicError, BagWriteError, BagWriter,
                          read_custom_metadata, read_joint_states, read_messages, read_poses,
                          reindex, write_joint_states, write_poses)
from hdrrt_ros.io import bags

ROOT = Path(__file__).resolve().parents[2]
JS_TOPIC = '/demonstration/joint_states'
POSE_TOPIC = '/tracker/left_wrist'
NAMES = [f'{side}_joint_{i}' for side in ('left', 'right') for i in range(1, 7)]
CALIBRATION = 'subject: 62\nshoulder_left: [0.0, 0.18, 0.0]\narm_length_m: 0.62\n'
REPORT = 'samples: 300\nunreachable: 0\nmax_residual_mm: 0.3\n'


def _trajectory(rng, n=300, rate_hz=30.0):
    t = 1.5 + np.arange(n) / rate_hz
    q = np.cumsum(rng.normal(scale=0.01, size=(n, 12)), axis=0)
    dq = np.gradient(q, t, axis=0)
    return t, q, dq


def _unit_quaternions(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


@pytest.fixture()
def demo_bag(tmp_path, rng):
    """Return a finalised bag with joint states, poses and custom metadata."""
    t, q, dq = _trajectory(rng)
    p = rng.uniform(-0.5, 0.5, (t.size, 3))
    quat = _unit_quaternions(rng, t.size)
    path = tmp_path / 'demo'
    with BagWriter(path, metadata={'calibration': CALIBRATION}) as bag:
        write_joint_states(bag, JS_TOPIC, t, NAMES, q, dq)
        write_poses(bag, POSE_TOPIC, t, 'thorax', p, quat)
        bag.set_custom_data('mapping_report', REPORT)
    return path, dict(t=t, q=q, dq=dq, p=p, quat=quat)


def _metadata(path):
    return yaml.safe_load((Path(path) / 'metadata.yaml').read_text())[
        'rosbag2_bagfile_information']


def _mcap_decoded(path):
    """Decode every message with the mcap package's reader and the Jazzy typestore."""
    store = bags.typestore()
    out = {}
    with open(Path(path) / f'{Path(path).name}.mcap', 'rb') as fh:
        reader = make_reader(fh)
        assert reader.get_header().profile == 'ros2'
        for schema, channel, message in reader.iter_messages(log_time_order=True):
            assert channel.message_encoding == 'cdr'
            msg = store.deserialize_cdr(message.data, schema.name)
            out.setdefault(channel.topic, []).append((message.log_time, schema.name, msg))
    return out


# -- round trips ----------------------------------------------------------------------------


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
    decoded = _mcap_decoded(path)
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
    info = _metadata(path)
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


# -- errors ---------------------------------------------------------------------------------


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


# -- recovery -------------------------------------------------------------------------------

_KILLED_WRITER = textwrap.dedent('''
    import sys, time
    from hdrrt_ros.io import BagWriter
    names = ['j%d' % i for i in range(12)]
    with BagWriter(sys.argv[1], metadata={'calibration': sys.argv[3]}) as bag:
        for i in range(int(sys.argv[2])):
            bag.write_joint_state('/js', i * 10**9 // 120, names, [float(i)] * 12)
        print('written', flush=True)
        time.sleep(60)
''')


def test_sigkill_loses_at_most_the_last_second_and_reindex_recovers_the_rest(tmp_path):
    path = tmp_path / 'killed'
    n = 500  # 4.17 s at 120 Hz
    proc = subprocess.Popen(
        [sys.executable, '-c', _KILLED_WRITER, str(path), str(n), CALIBRATION],
        stdout=subprocess.PIPE, text=True, cwd=ROOT, env={'PYTHONPATH': str(ROOT)})
    try:
        assert proc.stdout.readline().strip() == 'written'
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    # what a killed writer leaves: an MCAP without summary/footer, no metadata.yaml
    assert sorted(p.name for p in path.iterdir()) == [bags.CUSTOM_DATA_FILE, 'killed.mcap']
    assert (path / 'killed.mcap').read_bytes()[-8:] != b'\x89MCAP0\r\n'
    with pytest.raises(BagMetadataError, match='reindex'):
        read_joint_states(path, '/js')

    report = reindex(path)
    assert report.repaired == ('killed.mcap',)
    assert 'no summary or footer' in report.problems[0]
    js = read_joint_states(path, '/js')
    # four complete one-second chunks survive; the open chunk (< 1 s) is lost
    assert js.positions.shape == (480, 12)
    np.testing.assert_array_equal(js.positions[:, 0], np.arange(480))
    assert (n - 480) / 120.0 < 1.0
    assert read_custom_metadata(path) == {'calibration': CALIBRATION}
    assert (path / 'killed.mcap.damaged').is_file()
    assert not (path / bags.CUSTOM_DATA_FILE).exists()
    assert _metadata(path)['topics_with_message_count'][0]['message_count'] == 480


def _chunk_ends(mcap_path):
    """Return (end byte, messages so far) after each chunk of a finalised MCAP."""
    with open(mcap_path, 'rb') as fh:
        summary = make_reader(fh).get_summary()
    out, total = [], 0
    for c in sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset):
        total += (c.message_end_time - c.message_start_time) // (10**9 // 120) + 1
        out.append((c.chunk_start_offset + c.chunk_length, total))
    return out


def test_truncation_at_any_offset_keeps_every_complete_chunk(tmp_path, rng):
    src = tmp_path / 'src'
    n = 720  # 6 s at 120 Hz: six chunks
    t = np.arange(n) * (10**9 // 120) * 1e-9
    q = np.tile(np.arange(n, dtype=float)[:, None], (1, 12))
    write_joint_states(src, '/js', t, NAMES, q, metadata={'calibration': CALIBRATION})
    data = (src / 'src.mcap').read_bytes()
    ends = _chunk_ends(src / 'src.mcap')
    assert len(ends) == 6 and ends[-1][1] == n
    offsets = {0, 8, 40, ends[0][0] - 1, ends[0][0], ends[2][0] + 1, len(data) - 1, len(data)}
    offsets |= set(rng.integers(0, len(data), 6).tolist())
    for k, offset in enumerate(sorted(offsets)):
        bag = tmp_path / f'cut{k}'
        bag.mkdir()
        (bag / 'cut.mcap').write_bytes(data[:offset])
        report = reindex(bag)
        # every chunk that ends before the cut survives, nothing else
        last_end, expected = max([(e, m) for e, m in ends if e <= offset], default=(0, 0))
        if offset == len(data):
            assert report.repaired == () and report.dropped_bytes == 0
            # custom data comes back from the MCAP's rosbag2 record (at the file's end)
            assert read_custom_metadata(bag) == {'calibration': CALIBRATION}
        else:
            assert report.repaired == ('cut.mcap',)
            assert 0 <= report.dropped_bytes <= offset - last_end
        if expected:
            js = read_joint_states(bag, '/js')
            np.testing.assert_array_equal(js.positions[:, 0], np.arange(expected))
            assert bag_topics(bag) == {'/js': (bags.JOINT_STATE, expected)}
        else:
            assert bag_topics(bag) == {}


def test_damaged_chunk_is_skipped_and_later_chunks_recovered(tmp_path):
    path = tmp_path / 'damaged'
    n = 600
    t = np.arange(n) / 120.0
    write_joint_states(path, '/js', t, NAMES, np.tile(np.arange(n, dtype=float)[:, None],
                                                      (1, 12)))
    mcap = path / 'damaged.mcap'
    with open(mcap, 'rb') as fh:
        chunk = sorted(make_reader(fh).get_summary().chunk_indexes,
                       key=lambda c: c.chunk_start_offset)[2]
    data = bytearray(mcap.read_bytes())
    mid = chunk.chunk_start_offset + chunk.chunk_length // 2
    data[mid:mid + 1024] = b'\xff' * 1024
    mcap.write_bytes(bytes(data))
    report = reindex(path)
    assert report.dropped_bytes == chunk.chunk_length
    assert f'chunk record at byte {chunk.chunk_start_offset}' in report.problems[0]
    js = read_joint_states(path, '/js')
    kept = np.r_[0:240, 360:600]
    np.testing.assert_array_equal(js.positions[:, 0], kept)


def test_reindex_recovers_zstd_compressed_chunks(tmp_path):
    from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer
    store = bags.typestore()
    path = tmp_path / 'zstd'
    writer = Writer(path, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
    with writer:
        conn = writer.add_connection('/s', 'std_msgs/msg/String', typestore=store)
        for k in range(50):
            msg = store.types['std_msgs/msg/String'](data=f'sample {k}')
            writer.write(conn, k, store.serialize_cdr(msg, 'std_msgs/msg/String'))
    mcap = path / 'zstd.mcap'
    mcap.write_bytes(mcap.read_bytes()[:-100])  # summary and footer damaged
    (path / 'metadata.yaml').unlink()
    report = reindex(path)
    assert report.repaired == ('zstd.mcap',)
    assert [m.data for _, m in read_messages(path, '/s')] == [f'sample {k}' for k in range(50)]


def test_reindex_of_a_healthy_bag_reproduces_its_metadata(demo_bag):
    path, _ = demo_bag
    before = _metadata(path)
    (path / 'metadata.yaml').unlink()  # custom data comes back from the MCAP record
    report = reindex(path)
    assert report.repaired == () and report.dropped_bytes == 0
    after = _metadata(path)
    for key in ('version', 'storage_identifier', 'relative_file_paths', 'duration',
                'starting_time', 'message_count', 'custom_data', 'files'):
        assert after[key] == before[key], key

    def topics(info):
        return sorted(info['topics_with_message_count'], key=lambda x: x['topic_metadata']['name'])
    assert topics(after) == topics(before)
    assert not list(path.glob('*.damaged'))


def test_command_line(demo_bag, tmp_path, capsys):
    path, _ = demo_bag
    assert bags.main(['info', str(path)]) == 0
    out = capsys.readouterr().out
    assert f'{JS_TOPIC}  {bags.JOINT_STATE}  300 messages' in out
    assert 'calibration, mapping_report' in out
    assert bags.main(['reindex', str(path)]) == 0
    assert 'metadata.yaml written' in capsys.readouterr().out
    assert bags.main(['info', str(tmp_path / 'nope')]) == 1
    assert 'error: ' in capsys.readouterr().err


def test_help_names_the_command(capsys):
    with pytest.raises(SystemExit):
        bags.main(['--help'])
    assert capsys.readouterr().out.startswith('usage: hdrrt_bag ')


def test_io_layer_imports_without_rclpy():
    code = ("import sys, hdrrt_ros.io, hdrrt_ros.io.bags; "
            "assert 'rclpy' not in sys.modules, 'rclpy loaded'")
    done = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=120, check=False, cwd=ROOT)
    assert done.returncode == 0, done.stderr


def test_reindex_needs_an_mcap(tmp_path):
    (tmp_path / 'empty').mkdir()
    with pytest.raises(BagNotFoundError, match='no .mcap file'):
        reindex(tmp_path / 'empty')
    shutil.rmtree(tmp_path / 'empty')

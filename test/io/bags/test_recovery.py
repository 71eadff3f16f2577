"""io/bags/recovery.py: reindex after a kill, a truncation or a damaged chunk."""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import textwrap

from mcap.reader import make_reader
import numpy as np
import pytest

from hdrrt_ros.io import (bag_topics, BagMetadataError, BagNotFoundError, read_custom_metadata,
                          read_joint_states, read_messages, reindex, write_joint_states)
from hdrrt_ros.io import bags

from bagdata import bag_metadata, CALIBRATION, NAMES, ROOT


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
    assert bag_metadata(path)['topics_with_message_count'][0]['message_count'] == 480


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
    before = bag_metadata(path)
    (path / 'metadata.yaml').unlink()  # custom data comes back from the MCAP record
    report = reindex(path)
    assert report.repaired == () and report.dropped_bytes == 0
    after = bag_metadata(path)
    for key in ('version', 'storage_identifier', 'relative_file_paths', 'duration',
                'starting_time', 'message_count', 'custom_data', 'files'):
        assert after[key] == before[key], key

    def topics(info):
        return sorted(info['topics_with_message_count'], key=lambda x: x['topic_metadata']['name'])
    assert topics(after) == topics(before)
    assert not list(path.glob('*.damaged'))


def test_reindex_needs_an_mcap(tmp_path):
    (tmp_path / 'empty').mkdir()
    with pytest.raises(BagNotFoundError, match='no .mcap file'):
        reindex(tmp_path / 'empty')
    shutil.rmtree(tmp_path / 'empty')

"""Recover a bag: scan its MCAP record by record with mcap's reader, rebuild metadata.yaml.

:func:`reindex` (``hdrrt_bag reindex BAG``) reads every MCAP of a bag
directory with :class:`mcap.stream_reader.StreamReader`, record by record, and
keeps every complete, consistent record:

* a chunk is kept whole or not at all: its decompressed data must hold whole
  records up to its last byte, each schema, channel and message must refer to
  known ones (rosbags writes no chunk CRC; a CRC, when present, is checked);
* a record that the reader cannot read but whose frame (opcode, length) lies
  within the file is skipped, and the scan goes on after it;
* the scan ends at the first record that the file ends inside (a killed
  writer, a copy cut short).

An unfinished or damaged MCAP is rewritten as a finalised one (the original is
kept as ``*.mcap.damaged``) and ``metadata.yaml`` is rebuilt, including the
custom data (from the MCAP's ``rosbag2`` record, the writer's side file
``custom_data.yaml`` or the old ``metadata.yaml``).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
import io
import logging
import os
from pathlib import Path
import re
import shutil
import struct
from typing import Any, NamedTuple

from mcap.data_stream import ReadDataStream
from mcap.exceptions import EndOfFile, McapError
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, Footer, McapRecord, Message, Metadata, Schema
from mcap.stream_reader import get_chunk_data_stream, MAGIC_SIZE, read_magic, StreamReader
from rosbags.interfaces import Connection, Qos
from rosbags.rosbag2 import StoragePlugin, Writer, WriterError
from rosbags.rosbag2.metadata import dump_qos_v9, parse_qos
from rosbags.typesys import get_types_from_msg, get_typestore, Stores
import yaml

from ..errors import BagCorruptedError, BagNotFoundError
from .common import (_MAX_METADATA_BYTES, _bag_dir, _suppress, typestore, _write_text_atomic,
                     BAG_VERSION, CUSTOM_DATA_FILE, DAMAGED_SUFFIX, METADATA_FILE)

__all__ = ['ReindexReport', 'reindex']

_LOG = logging.getLogger(__name__)


class ReindexReport(NamedTuple):
    """Outcome of :func:`reindex`.

    Attributes
    ----------
    path : Path
        The bag directory.
    files : tuple of str
        MCAP files listed in the rebuilt ``metadata.yaml``.
    repaired : tuple of str
        Files that were unfinished or damaged and were rewritten (each original
        is kept next to it with the suffix ``.damaged``).
    problems : tuple of str
        What was wrong with each repaired file.
    message_counts : dict of str to int
        Messages per topic in the bag after reindexing.
    dropped_bytes : int
        Bytes after the last complete record, summed over the repaired files.
    """

    path: Path
    files: tuple[str, ...]
    repaired: tuple[str, ...]
    problems: tuple[str, ...]
    message_counts: dict[str, int]
    dropped_bytes: int


class _Damaged(Exception):
    """A record is internally inconsistent (raised and caught inside the scanner)."""


@dataclass
class _McapScan:
    """What a record-by-record scan of one MCAP file found."""

    path: Path
    size: int = 0
    good_bytes: int = 0
    complete: bool = False
    problems: list[str] = field(default_factory=list)
    dropped_bytes: int = 0
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    counts: dict[int, int] = field(default_factory=dict)
    start_ns: int | None = None
    end_ns: int | None = None
    serialized_metadata: str = ''

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())


MessageSink = Callable[[int, int, bytes], None]
# What mcap's StreamReader raises on a record it cannot read: EndOfFile, InvalidMagic,
# RecordLengthLimitExceeded (McapError); struct.error (a cut field); UnicodeDecodeError.
_UNREADABLE = (McapError, struct.error, ValueError)


def _chunk_records(chunk: Chunk) -> list[McapRecord]:
    """Return the records of a chunk, all of them or none (``_Damaged``).

    The chunk's data is read with the same sequential reader as the file; it
    must hold whole records up to its last byte (rosbags writes no CRC, so
    this is what detects a damaged chunk).
    """
    stream, size = get_chunk_data_stream(chunk, validate_crc=True)
    if size != chunk.uncompressed_size:
        raise _Damaged(f'chunk holds {size} bytes, its header says {chunk.uncompressed_size}')
    data = io.BytesIO(stream.read(size))
    records, end = [], 0
    try:
        for record in StreamReader(data, skip_magic=True, record_size_limit=size).records:
            records.append(record)
            end = data.tell()
    except EndOfFile:
        if end == size:
            return records
    except _UNREADABLE as err:
        raise _Damaged(f'{_what(err)} at byte {end} of the chunk data') from err
    raise _Damaged(f'incomplete record at byte {end} of the chunk data')


def _record_events(record: McapRecord) -> list[tuple[str, Any]]:
    if isinstance(record, Schema):
        record.data.decode('utf-8')
        return [('schema', record)]
    if isinstance(record, Channel):
        return [('channel', record)]
    if isinstance(record, Message):
        return [('message', (record.channel_id, record.log_time, record.data))]
    if isinstance(record, Metadata):
        if record.name == 'rosbag2' and 'serialized_metadata' in record.metadata:
            return [('metadata', record.metadata['serialized_metadata'])]
        return []
    if isinstance(record, Chunk):
        return [event for inner in _chunk_records(record) for event in _record_events(inner)]
    return []  # index, statistics, summary records: rebuilt, not needed


def _check_events(scan: _McapScan, events: list[tuple[str, Any]]) -> None:
    schemas, channels = set(scan.schemas), set(scan.channels)
    for kind, value in events:
        if kind == 'schema':
            schemas.add(value.id)
        elif kind == 'channel':
            if value.schema_id and value.schema_id not in schemas:
                raise _Damaged(f'channel {value.id} refers to unknown schema {value.schema_id}')
            channels.add(value.id)
        elif kind == 'message' and value[0] not in channels:
            raise _Damaged(f'message on unknown channel {value[0]}')


def _commit(scan: _McapScan, events: list[tuple[str, Any]],
            on_message: MessageSink | None) -> None:
    for kind, value in events:
        if kind == 'schema':
            scan.schemas[value.id] = value
        elif kind == 'channel':
            scan.channels[value.id] = value
        elif kind == 'message':
            cid, t, data = value
            scan.counts[cid] = scan.counts.get(cid, 0) + 1
            scan.start_ns = t if scan.start_ns is None else min(scan.start_ns, t)
            scan.end_ns = t if scan.end_ns is None else max(scan.end_ns, t)
            if on_message is not None:
                on_message(cid, t, data)
        elif kind == 'metadata':
            scan.serialized_metadata = value


def _what(err: BaseException) -> str:
    return str(err) if isinstance(err, _Damaged) else f'{type(err).__name__}: {err}'


def _scan_mcap(path: Path, on_message: MessageSink | None = None) -> _McapScan:
    """Scan an MCAP file with mcap's sequential reader, keeping every complete record.

    Never raises on bad content. A chunk is kept only when it is complete and
    consistent (all-or-nothing); a record that the reader delimits but whose
    content is inconsistent is skipped and the scan goes on; the first record
    the reader cannot read (cut, or a damaged length) ends the scan.
    ``on_message(channel_id, log_time_ns, data)`` receives the kept messages
    in file order.
    """
    scan = _McapScan(path)
    try:
        with path.open('rb') as fh:
            scan.size = os.fstat(fh.fileno()).st_size
            _scan_file(fh, scan, on_message)
    except OSError as err:
        scan.problems.append(f'unreadable: {err}')
    return scan


def _frame_end(fh: Any, start: int, size: int) -> tuple[str, int | None]:
    """Return the kind of the record framed at ``start`` and its end (None: past the file)."""
    fh.seek(start)
    frame = ReadDataStream(fh)
    try:
        opcode = frame.read1()
        end = start + 9 + frame.read8()
    except _UNREADABLE:
        return 'record', None
    try:
        kind = f'{Opcode(opcode).name.lower().replace("_", " ")} record'
    except ValueError:
        kind = f'record of opcode {opcode:#x}'
    return kind, (end if end <= size else None)


def _scan_file(fh: Any, scan: _McapScan, on_message: MessageSink | None) -> None:
    try:
        read_magic(ReadDataStream(fh))
    except _UNREADABLE:
        scan.problems.append(f'{scan.size} bytes and no MCAP magic at the start: not an MCAP '
                             f'file (or killed before any flush)')
        scan.dropped_bytes = scan.size
        return
    scan.good_bytes = start = MAGIC_SIZE
    record = None
    while True:  # one reader per stretch of readable records
        reader = StreamReader(fh, skip_magic=True, emit_chunks=True,
                              record_size_limit=scan.size)
        try:
            for record in reader.records:  # up to the footer and the end magic after it
                end = fh.tell()
                _keep(scan, record, start, end, on_message)
                scan.good_bytes = start = end
            break
        except _UNREADABLE as err:
            kind, end = ('footer', None) if isinstance(record, Footer) else \
                _frame_end(fh, start, scan.size)
            if end is None:
                scan.dropped_bytes += scan.size - start
                scan.problems.append(_end_problem(start, scan.size, kind))
                return
            scan.problems.append(f'{kind} at byte {start} ({end - start} bytes) skipped: '
                                 f'{_what(err)}')
            scan.dropped_bytes += end - start
            fh.seek(end)
            scan.good_bytes = start = end
    if fh.tell() != scan.size:
        scan.problems.append(f'{scan.size - fh.tell()} bytes after the end magic')
        scan.dropped_bytes += scan.size - fh.tell()
    scan.complete = not scan.problems
    scan.good_bytes = scan.size if scan.complete else scan.good_bytes


def _end_problem(start: int, size: int, kind: str) -> str:
    if kind == 'footer':
        return f'footer not followed by the end magic at byte {start}'
    if start == size:
        return 'no summary or footer: the writer did not finish the file (killed?)'
    return f'incomplete {kind} at byte {start}: the file ends {size - start} bytes into it'


def _keep(scan: _McapScan, record: McapRecord, start: int, end: int,
          on_message: MessageSink | None) -> None:
    """Commit the content of one read record, or skip it (noted) if it is inconsistent."""
    try:
        events = _record_events(record)
        _check_events(scan, events)
    except Exception as err:  # noqa: BLE001 - any inconsistency drops the record
        name = re.sub(r'(?<!^)(?=[A-Z])', ' ', type(record).__name__).lower()
        scan.problems.append(f'{name} record at byte {start} ({end - start} bytes) skipped: '
                             f'{_what(err)}')
        scan.dropped_bytes += end - start
        return
    _commit(scan, events, on_message)


def _type_hash(msgtype: str, msgdef: str) -> str:
    store = typestore()
    try:
        if msgtype in store.fielddefs and \
                store.generate_msgdef(msgtype, ros_version=2)[0] == msgdef:
            return store.hash_rihs01(msgtype)
        local = get_typestore(Stores.EMPTY)
        local.register(get_types_from_msg(msgdef, msgtype))
        return local.hash_rihs01(msgtype)
    except Exception:  # noqa: BLE001 - an unparsable definition only loses the hash
        _LOG.debug('no RIHS01 hash for %s', msgtype, exc_info=True)
        return ''


def _channel_qos(channel: Channel) -> list[Qos]:
    try:
        return parse_qos(channel.metadata.get('offered_qos_profiles', '') or [])
    except Exception:  # noqa: BLE001 - unreadable QoS: play falls back to defaults
        return []


class _Topic(NamedTuple):
    topic: str
    msgtype: str
    encoding: str
    qos: tuple[Qos, ...]
    msgdef: str
    digest: str


def _scan_topics(scan: _McapScan) -> dict[int, _Topic]:
    out = {}
    for cid, ch in scan.channels.items():
        schema = scan.schemas.get(ch.schema_id)
        if schema is None:
            continue  # schemaless channel: cannot be described in rosbag2 metadata
        msgdef = schema.data.decode('utf-8')
        out[cid] = _Topic(ch.topic, schema.name, ch.message_encoding, tuple(_channel_qos(ch)),
                          msgdef, _type_hash(schema.name, msgdef))
    return out


def _rewrite(path: Path, scan: _McapScan) -> Path:
    """Rewrite the readable part of a damaged MCAP as a finalised file; keep the original."""
    tmp = path.parent / f'.reindex-{path.stem}'
    if tmp.exists():
        shutil.rmtree(tmp)  # left over by an interrupted reindex of this file
    topics = _scan_topics(scan)
    writer = Writer(tmp, version=BAG_VERSION, storage_plugin=StoragePlugin.MCAP)
    writer.open()
    try:
        conns: dict[int, Connection] = {}
        by_key: dict[tuple[Any, ...], Connection] = {}
        for cid, tp in topics.items():
            key = (tp.topic, tp.msgtype, tp.encoding, tp.qos)
            if key not in by_key:
                by_key[key] = writer.add_connection(
                    tp.topic, tp.msgtype, msgdef=tp.msgdef, rihs01=tp.digest or 'RIHS01_',
                    serialization_format=tp.encoding, offered_qos_profiles=list(tp.qos))
            conns[cid] = by_key[key]

        def sink(cid: int, t: int, data: bytes) -> None:
            if cid in conns:
                writer.write(conns[cid], t, data)

        again = _scan_mcap(path, sink)
        if (again.good_bytes, again.message_count) != (scan.good_bytes, scan.message_count):
            raise BagCorruptedError(f'{path}: changed while being reindexed')
        writer.close()
    except BaseException:
        with _suppress():
            writer.abort()
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    damaged = path.with_name(path.name + DAMAGED_SUFFIX)
    k = 1
    while damaged.exists():
        damaged = path.with_name(f'{path.name}{DAMAGED_SUFFIX}.{k}')
        k += 1
    path.replace(damaged)
    (tmp / f'{tmp.name}.mcap').replace(path)
    shutil.rmtree(tmp, ignore_errors=True)
    return damaged


def _yaml_map(text: str) -> dict[str, Any]:
    try:
        doc = yaml.safe_load(text)
    except (yaml.YAMLError, RecursionError):
        return {}
    return doc if isinstance(doc, dict) else {}


def _recovered_custom_data(bag: Path, scans: list[_McapScan]) -> tuple[dict[str, str], str]:
    custom: dict[str, str] = {}
    distro = ''
    meta = bag / METADATA_FILE
    if meta.is_file() and meta.stat().st_size <= _MAX_METADATA_BYTES:
        with _suppress():
            info = _yaml_map(meta.read_text(encoding='utf-8')).get(
                'rosbag2_bagfile_information') or {}
            custom.update(info.get('custom_data') or {})
            distro = info.get('ros_distro') or ''
    side = bag / CUSTOM_DATA_FILE
    if side.is_file() and side.stat().st_size <= _MAX_METADATA_BYTES:
        custom.update(_yaml_map(side.read_text(encoding='utf-8')))
    for scan in scans:
        info = _yaml_map(scan.serialized_metadata)
        custom.update(info.get('custom_data') or {})
        distro = info.get('ros_distro') or distro
    return {str(k): v for k, v in custom.items() if isinstance(v, str)}, distro or 'rosbags'


def reindex(path: str | os.PathLike[str]) -> ReindexReport:
    """Rebuild ``metadata.yaml`` of a bag directory from its MCAP file(s), repairing them.

    For each ``*.mcap`` in the directory: a finalised file is kept as is; an
    unfinished one (writer killed: no summary/footer) or a damaged one is
    rewritten with every complete record up to the first incomplete or
    inconsistent one (a chunk is kept whole or not at all), the original being
    renamed ``*.mcap.damaged``. Then ``metadata.yaml`` is written (atomically)
    with the topics, counts, times, QoS, type hashes and the custom data (from
    the MCAP, the side file ``custom_data.yaml`` or the old
    ``metadata.yaml``). Also the command ``hdrrt_bag reindex BAG``
    (``python -m hdrrt_ros.io.bags reindex BAG``).

    Parameters
    ----------
    path : str or Path
        Bag directory.

    Returns
    -------
    ReindexReport
        Files, repaired files and their problems, messages per topic, dropped
        bytes.
    """
    bag = _bag_dir(path)
    mcaps = sorted(p for p in bag.glob('*.mcap') if p.is_file())
    if not mcaps:
        raise BagNotFoundError(f'{bag}: no .mcap file to reindex; expected the MCAP file(s) '
                               f'written by the recorder')
    scans, repaired, problems, dropped = [], [], [], 0
    for f in mcaps:
        scan = _scan_mcap(f)
        if not scan.complete:
            _LOG.warning('%s: %s; rewriting its %d complete messages', f,
                         '; '.join(scan.problems),
                         scan.message_count)
            try:
                _rewrite(f, scan)
            except (WriterError, OSError) as err:
                raise BagCorruptedError(f'{f}: cannot rewrite the recovered messages '
                                        f'({err})') from err
            repaired.append(f.name)
            problems.append(f'{f.name}: {"; ".join(scan.problems)}')
            dropped += scan.dropped_bytes
        scans.append(scan)
    custom, distro = _recovered_custom_data(bag, scans)
    info = _compose_metadata(scans, custom, distro)
    _write_text_atomic(bag / METADATA_FILE,
                       yaml.safe_dump({'rosbag2_bagfile_information': info},
                                      default_flow_style=False, sort_keys=False))
    (bag / CUSTOM_DATA_FILE).unlink(missing_ok=True)
    counts = {t['topic_metadata']['name']: t['message_count']
              for t in info['topics_with_message_count']}
    return ReindexReport(bag, tuple(f.name for f in mcaps), tuple(repaired), tuple(problems),
                         counts, dropped)


def _compose_metadata(scans: list[_McapScan], custom: dict[str, str],
                      distro: str) -> dict[str, Any]:
    topics: dict[tuple[Any, ...], dict[str, Any]] = {}
    files = []
    for scan in scans:
        for cid, tp in _scan_topics(scan).items():
            key = (tp.topic, tp.msgtype, tp.encoding, tp.qos)
            entry = topics.setdefault(key, {
                'topic_metadata': {
                    'name': tp.topic, 'type': tp.msgtype, 'serialization_format': tp.encoding,
                    'offered_qos_profiles': dump_qos_v9(list(tp.qos)),
                    'type_description_hash': tp.digest},
                'message_count': 0})
            entry['message_count'] += scan.counts.get(cid, 0)
        start = scan.start_ns or 0
        files.append({'path': scan.path.name,
                      'starting_time': {'nanoseconds_since_epoch': start},
                      'duration': {'nanoseconds': (scan.end_ns or 0) - start},
                      'message_count': scan.message_count})
    starts = [s.start_ns for s in scans if s.start_ns is not None]
    ends = [s.end_ns for s in scans if s.end_ns is not None]
    start = min(starts) if starts else 0
    return {
        'version': BAG_VERSION,
        'storage_identifier': 'mcap',
        'relative_file_paths': [s.path.name for s in scans],
        'duration': {'nanoseconds': (max(ends) - start) if ends else 0},
        'starting_time': {'nanoseconds_since_epoch': start},
        'message_count': sum(s.message_count for s in scans),
        'topics_with_message_count': list(topics.values()),
        'compression_format': '',
        'compression_mode': '',
        'files': files,
        'custom_data': custom or None,
        'ros_distro': distro,
    }

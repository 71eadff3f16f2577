"""Write, read, validate and recover rosbag2 bags (metadata.yaml + MCAP) without ROS.

The demonstrations of [1] (human wrist motions mapped onto the dual-arm robot,
Sec. III-A) are stored as ROS 2 Jazzy bags: a directory holding
``metadata.yaml`` and one MCAP file, written with :mod:`rosbags` (no rclpy) and
readable by ``ros2 bag info``/``ros2 bag play``. Readers return numpy arrays
and validate what they return; every failure is a
:class:`~hdrrt_ros.io.errors.BagError` naming the file, the topic and what
was expected.

Format facts (rosbags 0.11.9, measured here)
--------------------------------------------
* Typestore :attr:`rosbags.typesys.Stores.ROS2_JAZZY`; its RIHS01 type hashes
  equal the ``type_hashes`` of Jazzy's installed ``share/*/msg/*.json``.
* ``metadata.yaml`` version 9 (Jazzy's: QoS profiles as a YAML list),
  ``storage_identifier: mcap``, ``serialization_format: cdr``, a
  ``type_description_hash`` per topic and ``custom_data`` (a str -> str map,
  :meth:`rosbags.rosbag2.Writer.set_custom_data`). rosbags also copies the
  metadata into the MCAP (a ``rosbag2`` metadata record) when it closes.
* rosbags' MCAP writer has no chunk-size or flush option: it keeps the open
  chunk in memory until it exceeds 1 MiB (uncompressed) and never flushes the
  file, and ``metadata.yaml`` is written only by ``close()``. A plain rosbags
  writer killed with SIGKILL therefore leaves no ``metadata.yaml`` and an MCAP
  without summary or footer that holds only the chunks closed so far. With
  12-joint JointState messages (positions and velocities, ~500 B) at 120 Hz:
  an empty file after 500 messages (4 s), 2084 of 3000 messages (17 s of
  25 s) kept.
* rclpy's ``serialize_message`` (rmw_fastrtps) pads a JointState whose
  velocity/effort are empty (8 trailing bytes with both empty, 4 with one);
  rosbags rejects that as a size mismatch, so the readers here decode such
  messages and ignore up to 16 trailing bytes.

Flush policy
------------
:class:`BagWriter` closes the open chunk whenever the next message is
``flush_period_s`` (default 1 s) of message time after the chunk's first one,
and flushes the file to the OS after every closed chunk (``fsync=True`` also
survives power loss). A killed writer thus loses at most the messages of the
last ``flush_period_s`` (plus what was never written). A live recorder should
also call :meth:`BagWriter.flush` from a 1 s wall-clock timer so a pause in
the data does not hold samples in memory. Overhead: one ~80-byte chunk index
entry per chunk.

Recovery
--------
:func:`reindex` (``python -m hdrrt_ros.io.bags reindex BAG``) scans every MCAP
of a bag directory record by record and keeps every complete, consistent
record: a chunk is kept whole or not at all, a damaged chunk whose frame is
intact is skipped, and the scan ends at the first incomplete frame (e.g.
where a killed writer stopped). It rewrites an unfinished or damaged MCAP as
a finalised one (the original is kept as ``*.mcap.damaged``) and rebuilds
``metadata.yaml``, including the custom data, which :class:`BagWriter` also
keeps in a side file ``custom_data.yaml`` while the bag is open.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
import functools
import logging
import math
import operator
import os
from pathlib import Path
import re
import shutil
import struct
import sys
import threading
from typing import Any, Callable, NamedTuple
import zlib

import numpy as np
from rosbags.interfaces import (Connection, Qos, QosDurability, QosHistory, QosLiveliness,
                                QosReliability, QosTime)
from rosbags.rosbag2 import Reader, StoragePlugin, Writer, WriterError
from rosbags.rosbag2.metadata import dump_qos_v9, parse_qos
from rosbags.serde import SerdeError
from rosbags.typesys import get_types_from_msg, get_typestore, Stores
import yaml

from ..core.errors import InvalidParameterError
from .errors import (BagCorruptedError, BagDataError, BagError, BagMetadataError, BagNotFoundError,
                     BagTopicError, BagWriteError)

__all__ = [
    'BAG_VERSION',
    'CUSTOM_DATA_FILE',
    'DEFAULT_QOS',
    'JOINT_STATE',
    'LATCHED_QOS',
    'POSE_STAMPED',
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
    'write_joint_states',
    'write_poses',
]

_LOG = logging.getLogger(__name__)

STORE = Stores.ROS2_JAZZY
"""The rosbags typestore of the message definitions (ROS 2 Jazzy)."""
BAG_VERSION = 9
"""rosbag2 metadata version written (the one ROS 2 Jazzy writes)."""
METADATA_FILE = 'metadata.yaml'
CUSTOM_DATA_FILE = 'custom_data.yaml'
"""Side file holding the custom data while a :class:`BagWriter` is open."""
DAMAGED_SUFFIX = '.damaged'
JOINT_STATE = 'sensor_msgs/msg/JointState'
POSE_STAMPED = 'geometry_msgs/msg/PoseStamped'
QUATERNION_TOLERANCE = 1e-3
"""Largest accepted deviation of a quaternion's norm from 1."""

_MCAP_MAGIC = b'\x89MCAP0\r\n'
_MAX_METADATA_BYTES = 16 * 1024 * 1024
_MAX_STAMP_NS = 2**31 * 10**9  # builtin_interfaces/Time.sec is an int32
_MAX_LOG_TIME_NS = 2**63 - 1
# rmw_fastrtps' serialize_message (rclpy) appends up to 8 bytes after some
# messages (measured: 4 bytes per empty float64[] at the end of a JointState);
# rosbags itself accepts only the 3 bytes of final alignment.
_MAX_TRAILING_BYTES = 16
_TOPIC_RE = re.compile(r'^/[A-Za-z0-9_~{}/]*[A-Za-z0-9_}]$|^/$')

_INFINITE = QosTime(9223372036, 854775807)
DEFAULT_QOS = Qos(
    history=QosHistory.KEEP_LAST, depth=10, reliability=QosReliability.RELIABLE,
    durability=QosDurability.VOLATILE, deadline=_INFINITE, lifespan=_INFINITE,
    liveliness=QosLiveliness.AUTOMATIC, liveliness_lease_duration=_INFINITE,
    avoid_ros_namespace_conventions=False)
"""QoS offered by a default ROS 2 publisher: reliable, volatile, keep last 10."""
LATCHED_QOS = DEFAULT_QOS._replace(depth=1, durability=QosDurability.TRANSIENT_LOCAL)
"""QoS of a latched topic (transient local, depth 1), e.g. a robot description."""


@functools.lru_cache(maxsize=1)
def _typestore() -> Any:
    return get_typestore(STORE)


# --------------------------------------------------------------------------------------------
# Records returned by the readers
# --------------------------------------------------------------------------------------------


class JointStateSeries(NamedTuple):
    """Samples of a ``sensor_msgs/msg/JointState`` topic as arrays.

    Attributes
    ----------
    times_s : ndarray of shape (n_samples,)
        Header stamps (or log times, see :func:`read_joint_states`) [s].
    names : tuple of str
        Joint names, identical in every message.
    positions : ndarray of shape (n_samples, n_joints)
        Joint positions [rad or m].
    velocities : ndarray of shape (n_samples, n_joints) or None
        Joint velocities, None when the messages carry none.
    efforts : ndarray of shape (n_samples, n_joints) or None
        Joint efforts, None when the messages carry none.
    """

    times_s: np.ndarray
    names: tuple[str, ...]
    positions: np.ndarray
    velocities: np.ndarray | None
    efforts: np.ndarray | None = None


class PoseSeries(NamedTuple):
    """Samples of a ``geometry_msgs/msg/PoseStamped`` topic as arrays.

    Attributes
    ----------
    times_s : ndarray of shape (n_samples,)
        Header stamps (or log times) [s].
    frame_id : str
        Frame of every pose (identical in every message).
    positions : ndarray of shape (n_samples, 3)
        Positions [m].
    quaternions_xyzw : ndarray of shape (n_samples, 4)
        Unit quaternions, scalar last.
    """

    times_s: np.ndarray
    frame_id: str
    positions: np.ndarray
    quaternions_xyzw: np.ndarray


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


# --------------------------------------------------------------------------------------------
# Validation helpers
# --------------------------------------------------------------------------------------------


def _check_custom_data(data: Mapping[str, str] | None, where: str) -> dict[str, str]:
    if data is None:
        return {}
    if not isinstance(data, Mapping):
        raise BagWriteError(f'{where}: custom metadata must be a mapping of str to str, '
                            f'got {type(data).__name__}')
    out = {}
    for key, value in data.items():
        if not isinstance(key, str) or not key:
            raise BagWriteError(f'{where}: custom metadata key {key!r} must be a non-empty str')
        if not isinstance(value, str):
            raise BagWriteError(
                f'{where}: custom metadata {key!r} is a {type(value).__name__}; expected str '
                f'(rosbag2 custom_data holds text: store a YAML document, e.g. '
                f'yaml.safe_dump(value))')
        out[key] = value
    return out


def _check_t_ns(t_ns: Any, where: str, limit: int = _MAX_STAMP_NS) -> int:
    if isinstance(t_ns, (bool, np.bool_)):
        raise BagDataError(f'{where}: t_ns={t_ns!r} must be an integer number of nanoseconds')
    try:
        value = operator.index(t_ns)
    except TypeError:
        raise BagDataError(f'{where}: t_ns={t_ns!r} must be an integer number of nanoseconds '
                           f'(got {type(t_ns).__name__})') from None
    if not 0 <= value < limit:
        raise BagDataError(f'{where}: t_ns={value} outside [0, {limit}) ns')
    return value


def _check_names(names: Any, where: str) -> tuple[str, ...]:
    if isinstance(names, str) or not isinstance(names, Sequence):
        raise BagDataError(f'{where}: joint names must be a sequence of str, got {names!r}')
    out = tuple(names)
    if not out:
        raise BagDataError(f'{where}: no joint names; expected at least one')
    bad = [n for n in out if not isinstance(n, str) or not n]
    if bad:
        raise BagDataError(f'{where}: joint names must be non-empty str, got {bad!r}')
    if len(set(out)) != len(out):
        dup = sorted({n for n in out if out.count(n) > 1})
        raise BagDataError(f'{where}: duplicate joint names {dup}')
    return out


def _check_array(values: Any, shape: tuple[int, ...], what: str, where: str) -> np.ndarray:
    try:
        arr = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise BagDataError(f'{where}: {what} is not numeric ({err})') from err
    if arr.shape != shape:
        raise BagDataError(f'{where}: {what} has shape {arr.shape}, expected {shape}')
    finite = np.isfinite(arr)
    if not finite.all():
        idx = tuple(int(i) for i in np.argwhere(~finite)[0])
        raise BagDataError(f'{where}: {what}[{", ".join(map(str, idx))}] = {arr[idx]}; '
                           f'expected finite values')
    return np.ascontiguousarray(arr)


def _check_quaternions(q: np.ndarray, what: str, where: str) -> None:
    norms = np.linalg.norm(q.reshape(-1, 4), axis=1)
    bad = np.flatnonzero(np.abs(norms - 1.0) > QUATERNION_TOLERANCE)
    if bad.size:
        i = int(bad[0])
        at = f'[{i}]' if q.ndim == 2 else ''
        raise BagDataError(f'{where}: {what}{at} has norm {norms[i]:.6g}; expected a unit '
                           f'quaternion (x, y, z, w) within {QUATERNION_TOLERANCE}')


def _check_frame_id(frame_id: Any, where: str) -> str:
    if not isinstance(frame_id, str):
        raise BagDataError(f'{where}: frame_id must be a str, got {frame_id!r}')
    return frame_id


def _times_to_ns(times_s: Any, where: str) -> np.ndarray:
    try:
        t = np.asarray(times_s, dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise BagDataError(f'{where}: times_s is not numeric ({err})') from err
    if t.ndim != 1 or t.size == 0:
        raise BagDataError(f'{where}: times_s has shape {t.shape}, expected (n_samples,) '
                           f'with n_samples >= 1')
    if not np.isfinite(t).all():
        i = int(np.flatnonzero(~np.isfinite(t))[0])
        raise BagDataError(f'{where}: times_s[{i}] = {t[i]}; expected finite times')
    if t.min() < 0.0 or t.max() * 1e9 >= _MAX_STAMP_NS:
        raise BagDataError(f'{where}: times_s must lie in [0, {_MAX_STAMP_NS / 1e9:.0f}) s, '
                           f'got [{t.min()}, {t.max()}]')
    dec = np.flatnonzero(np.diff(t) < 0.0)
    if dec.size:
        i = int(dec[0]) + 1
        raise BagDataError(f'{where}: times_s[{i}] = {t[i]} < times_s[{i - 1}] = {t[i - 1]}; '
                           f'expected non-decreasing times')
    return np.round(t * 1e9).astype(np.int64)


# --------------------------------------------------------------------------------------------
# Writer
# --------------------------------------------------------------------------------------------


def _write_text_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + '.tmp')
    tmp.write_text(text, encoding='utf-8')
    tmp.replace(path)


class BagWriter:
    """Writer of a rosbag2 bag directory (``metadata.yaml`` + one MCAP file).

    A context manager: ``with BagWriter(path, metadata=...) as bag: ...``.
    Leaving the block finalises the bag (index, footer, ``metadata.yaml``) even
    when the block raised, e.g. ``KeyboardInterrupt`` on SIGINT: everything
    written so far is kept. Thread-safe (one lock per writer).

    Parameters
    ----------
    path : str or Path
        Bag directory to create; it must not exist (bags are never
        overwritten). The MCAP file is ``<path>/<path.name>.mcap``.
    metadata : mapping of str to str, optional
        Custom metadata (e.g. the subject calibration and the mapping report as
        YAML text), stored in ``custom_data`` of ``metadata.yaml`` and, while
        the bag is open, in the side file ``custom_data.yaml``.
    flush_period_s : float or None
        Close the open MCAP chunk and flush the file once the next message is
        this much message time after the chunk's first message (see the module
        notes); None keeps rosbags' behaviour (1 MiB chunks, no flush).
    fsync : bool
        Also ``os.fsync`` after each flush (survives power loss, not only
        SIGKILL).

    Raises
    ------
    BagWriteError
        On :meth:`open`: the path exists or cannot be created (before any data
        arrives); later: misuse (writing before opening, unknown topic).
    """

    def __init__(self, path: str | os.PathLike[str], *,
                 metadata: Mapping[str, str] | None = None,
                 flush_period_s: float | None = 1.0, fsync: bool = False) -> None:
        self.path = Path(path)
        self._custom = _check_custom_data(metadata, str(self.path))
        if flush_period_s is not None and not (
                isinstance(flush_period_s, (int, float)) and math.isfinite(flush_period_s)
                and flush_period_s > 0.0):
            raise InvalidParameterError(
                f'BagWriter: flush_period_s={flush_period_s!r}; expected a finite number > 0 '
                f'[s] or None')
        self.flush_period_s = flush_period_s
        self._period_ns = None if flush_period_s is None else int(round(flush_period_s * 1e9))
        self._fsync = bool(fsync)
        self._writer: Writer | None = None
        self._connections: dict[str, Connection] = {}
        self._counts: dict[str, int] = {}
        self._chunk_t0_ns: int | None = None
        self._can_flush = False
        self._closed = False
        self._lock = threading.RLock()
        self.typestore = _typestore()

    # -- state -------------------------------------------------------------------------------

    @property
    def mcap_path(self) -> Path:
        """Return the path of the MCAP storage file inside the bag directory."""
        return self.path / f'{self.path.name}.mcap'

    @property
    def is_open(self) -> bool:
        """Return whether the bag is open for writing."""
        return self._writer is not None

    @property
    def message_counts(self) -> dict[str, int]:
        """Return the messages written so far, per topic."""
        return dict(self._counts)

    @property
    def topics(self) -> dict[str, str]:
        """Return the registered topics and their message types."""
        return {name: conn.msgtype for name, conn in self._connections.items()}

    def _require_open(self) -> Writer:
        if self._writer is None:
            state = 'was closed' if self._closed else 'is not open (use `with BagWriter(...)`)'
            raise BagWriteError(f'{self.path}: bag {state}')
        return self._writer

    # -- life cycle --------------------------------------------------------------------------

    def open(self) -> BagWriter:
        """Create the bag directory and the MCAP file; fail fast if impossible.

        Returns
        -------
        BagWriter
            ``self``.
        """
        with self._lock:
            if self._writer is not None or self._closed:
                raise BagWriteError(f'{self.path}: a BagWriter opens its bag once')
            if self.path.exists() or self.path.is_symlink():
                raise BagWriteError(f'{self.path}: exists already; rosbag2 bags are never '
                                    f'overwritten: choose a new directory or remove this one')
            try:
                writer = Writer(self.path, version=BAG_VERSION,
                                storage_plugin=StoragePlugin.MCAP)
                writer.open()
            except (WriterError, OSError) as err:
                raise BagWriteError(f'{self.path}: cannot create the bag ({err}); expected a '
                                    f'new path inside a writable directory') from err
            self._writer = writer
            storage = writer.storage
            self._can_flush = all(hasattr(storage, a)
                                  for a in ('close_chunk', 'chunk', 'chunks', 'bio'))
            if not self._can_flush and self._period_ns is not None:
                _LOG.warning('%s: this rosbags version does not expose its MCAP chunks; '
                             'flush_period_s is ignored (a killed writer loses up to 1 MiB)',
                             self.path)
            try:
                for key, value in self._custom.items():
                    writer.set_custom_data(key, value)
                self._write_side_file()
                if self._can_flush:
                    storage.bio.flush()  # the MCAP header is on disk from the start
            except (WriterError, OSError) as err:
                self._abort()
                raise BagWriteError(f'{self.path}: cannot write the bag ({err})') from err
            return self

    def close(self) -> None:
        """Finalise the bag: last chunk, MCAP summary and footer, ``metadata.yaml``.

        Idempotent. The side file ``custom_data.yaml`` is removed once
        ``metadata.yaml`` holds the custom data.
        """
        with self._lock:
            writer, self._writer = self._writer, None
            if writer is None:
                return
            self._closed = True
            try:
                writer.close()
            except Exception as err:  # noqa: BLE001 - foreign storage error, wrapped
                with _suppress():
                    writer.abort()
                raise BagWriteError(f'{self.path}: cannot finalise the bag ({err}); recover '
                                    f'it with `python -m hdrrt_ros.io.bags reindex '
                                    f'{self.path}`') from err
            (self.path / CUSTOM_DATA_FILE).unlink(missing_ok=True)

    def _abort(self) -> None:
        writer, self._writer = self._writer, None
        self._closed = True
        if writer is not None:
            with _suppress():
                writer.abort()

    def __enter__(self) -> BagWriter:
        """Open the bag (see :meth:`open`)."""
        return self.open()

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        """Finalise the bag, also when the block raised."""
        try:
            self.close()
        except BagError:
            if exc_type is None:
                raise
            _LOG.exception('%s: bag not finalised while handling %s', self.path,
                           exc_type.__name__)

    # -- topics and metadata -----------------------------------------------------------------

    def add_topic(self, name: str, msgtype: str, *,
                  qos: Qos | Sequence[Qos] = DEFAULT_QOS) -> None:
        """Register a topic (idempotent for the same message type).

        Parameters
        ----------
        name : str
            Absolute topic name, e.g. ``'/demonstration/joint_states'``.
        msgtype : str
            Message type known to the Jazzy typestore, e.g.
            ``'sensor_msgs/msg/JointState'``.
        qos : Qos or sequence of Qos
            Offered QoS profile(s) stored with the topic (``ros2 bag play``
            offers them again); :data:`DEFAULT_QOS` or :data:`LATCHED_QOS`.
        """
        with self._lock:
            writer = self._require_open()
            if not isinstance(name, str) or not _TOPIC_RE.match(name):
                raise BagTopicError(f'{self.path}: topic name {name!r} is not an absolute ROS '
                                    f'topic name (expected e.g. "/tracker/left_wrist")')
            if name in self._connections:
                have = self._connections[name].msgtype
                if have != msgtype:
                    raise BagTopicError(f'{self.path}: topic {name!r} was added as {have}, '
                                        f'cannot write {msgtype} to it')
                return
            if msgtype not in self.typestore.fielddefs:
                raise BagTopicError(f'{self.path}: topic {name!r}: unknown message type '
                                    f'{msgtype!r}; expected a "pkg/msg/Type" of ROS 2 Jazzy')
            profiles = [qos] if isinstance(qos, Qos) else list(qos)
            if not all(isinstance(p, Qos) for p in profiles):
                raise BagTopicError(f'{self.path}: topic {name!r}: qos must be '
                                    f'rosbags.interfaces.Qos profile(s)')
            try:
                conn = writer.add_connection(name, msgtype, typestore=self.typestore,
                                             offered_qos_profiles=profiles)
            except WriterError as err:
                raise BagWriteError(f'{self.path}: cannot add topic {name!r} ({err})') from err
            self._connections[name] = conn
            self._counts[name] = 0

    def set_custom_data(self, key: str, value: str) -> None:
        """Store one custom metadata entry (text, e.g. YAML) in the bag."""
        with self._lock:
            writer = self._require_open()
            entry = _check_custom_data({key: value}, str(self.path))
            self._custom.update(entry)
            writer.set_custom_data(key, value)
            try:
                self._write_side_file()
            except OSError as err:
                raise BagWriteError(f'{self.path}: cannot write {CUSTOM_DATA_FILE} '
                                    f'({err})') from err

    def _write_side_file(self) -> None:
        if self._custom:
            _write_text_atomic(self.path / CUSTOM_DATA_FILE,
                               yaml.safe_dump(self._custom, sort_keys=True))

    # -- writing -----------------------------------------------------------------------------

    def write(self, topic: str, t_ns: int, msg: Any) -> None:
        """Serialise a rosbags message (CDR) and write it with log time ``t_ns``.

        Parameters
        ----------
        topic : str
            Topic; registered on first use with the message's type.
        t_ns : int
            Log (receive) time [ns since the epoch].
        msg : object
            Message instance of ``bag.typestore.types[msgtype]``.
        """
        msgtype = getattr(msg, '__msgtype__', None)
        if not isinstance(msgtype, str):
            raise BagDataError(f'{self.path}: topic {topic!r}: {type(msg).__name__} is not a '
                               f'rosbags message (build it from BagWriter.typestore.types)')
        with self._lock:
            self._require_open()
            if topic not in self._connections:
                self.add_topic(topic, msgtype)
            conn = self._connections[topic]
            if conn.msgtype != msgtype:
                raise BagTopicError(f'{self.path}: topic {topic!r} holds {conn.msgtype}, got a '
                                    f'{msgtype} message')
            try:
                data = self.typestore.serialize_cdr(msg, msgtype)
            except Exception as err:  # noqa: BLE001 - rosbags' serialiser errors vary
                raise BagDataError(f'{self.path}: topic {topic!r}: cannot serialise the '
                                   f'{msgtype} message ({type(err).__name__}: {err})') from err
            self._write_raw(topic, conn, t_ns, data)

    def write_serialized(self, topic: str, t_ns: int, data: bytes | memoryview) -> None:
        """Write an already CDR-serialised message to a registered topic.

        E.g. the bytes of ``rclpy.serialization.serialize_message``.
        """
        with self._lock:
            self._require_open()
            if topic not in self._connections:
                raise BagTopicError(f'{self.path}: topic {topic!r} not registered; call '
                                    f'add_topic(topic, msgtype) before write_serialized')
            raw = bytes(data)
            if len(raw) < 4 or raw[:2] not in (b'\x00\x00', b'\x00\x01'):
                raise BagDataError(f'{self.path}: topic {topic!r}: data does not start with a '
                                   f'CDR encapsulation header (00 00 or 00 01)')
            self._write_raw(topic, self._connections[topic], t_ns, raw)

    def _write_raw(self, topic: str, conn: Connection, t_ns: Any, data: Any) -> None:
        writer = self._require_open()
        t = _check_t_ns(t_ns, f'{self.path}: topic {topic!r}', _MAX_LOG_TIME_NS)
        storage = writer.storage
        if self._can_flush:
            if (self._period_ns is not None and self._chunk_t0_ns is not None
                    and abs(t - self._chunk_t0_ns) >= self._period_ns):
                self._flush_locked()
            n_chunks = len(storage.chunks)
        try:
            writer.write(conn, t, data)
        except (WriterError, OSError) as err:
            raise BagWriteError(f'{self.path}: cannot write to topic {topic!r} ({err})') from err
        self._counts[topic] += 1
        if self._can_flush:
            if len(storage.chunks) != n_chunks:  # rosbags closed a full (1 MiB) chunk
                self._flush_file(storage)
                self._chunk_t0_ns = None
            elif self._chunk_t0_ns is None:
                self._chunk_t0_ns = t

    def flush(self) -> None:
        """Close the open chunk (if it holds messages) and flush the file to the OS."""
        with self._lock:
            self._require_open()
            if self._can_flush:
                self._flush_locked()

    def _flush_locked(self) -> None:
        storage = self._require_open().storage
        try:
            if any(storage.chunk.msgs.values()):
                storage.close_chunk()
            self._flush_file(storage)
        except OSError as err:
            raise BagWriteError(f'{self.path}: cannot flush the MCAP file ({err})') from err
        self._chunk_t0_ns = None

    def _flush_file(self, storage: Any) -> None:
        storage.bio.flush()
        if self._fsync:
            os.fsync(storage.bio.fileno())

    def _header(self, t_ns: int, frame_id: str) -> Any:
        types = self.typestore.types
        stamp = types['builtin_interfaces/msg/Time'](sec=t_ns // 10**9, nanosec=t_ns % 10**9)
        return types['std_msgs/msg/Header'](stamp=stamp, frame_id=frame_id)

    def write_pose_stamped(self, topic: str, t_ns: int, frame_id: str, position: Any,
                           quaternion_xyzw: Any) -> None:
        """Write a ``geometry_msgs/msg/PoseStamped`` (header stamp = log time = ``t_ns``).

        Parameters
        ----------
        topic : str
            Topic, e.g. ``'/tracker/left_wrist'``.
        t_ns : int
            Time [ns], used as header stamp and log time.
        frame_id : str
            Frame of the pose, e.g. ``'thorax'``.
        position : array-like of shape (3,)
            Position [m], finite.
        quaternion_xyzw : array-like of shape (4,)
            Orientation, a unit quaternion (x, y, z, w).
        """
        where = f'{self.path}: topic {topic!r} at t_ns={t_ns}'
        t = _check_t_ns(t_ns, where)
        frame = _check_frame_id(frame_id, where)
        p = _check_array(position, (3,), 'position', where)
        q = _check_array(quaternion_xyzw, (4,), 'quaternion_xyzw', where)
        _check_quaternions(q, 'quaternion_xyzw', where)
        self.write(topic, t, self._pose_msg(t, frame, p, q))

    def _pose_msg(self, t: int, frame: str, p: np.ndarray, q: np.ndarray) -> Any:
        types = self.typestore.types
        return types[POSE_STAMPED](
            header=self._header(t, frame),
            pose=types['geometry_msgs/msg/Pose'](
                position=types['geometry_msgs/msg/Point'](x=float(p[0]), y=float(p[1]),
                                                          z=float(p[2])),
                orientation=types['geometry_msgs/msg/Quaternion'](
                    x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3]))))

    def write_joint_state(self, topic: str, t_ns: int, names: Sequence[str], positions: Any,
                          velocities: Any = None, efforts: Any = None,
                          frame_id: str = '') -> None:
        """Write a ``sensor_msgs/msg/JointState`` (header stamp = log time = ``t_ns``).

        Parameters
        ----------
        topic : str
            Topic, e.g. ``'/demonstration/joint_states'``.
        t_ns : int
            Time [ns], used as header stamp and log time.
        names : sequence of str
            Joint names (n_joints, unique).
        positions : array-like of shape (n_joints,)
            Joint positions [rad], finite.
        velocities, efforts : array-like of shape (n_joints,), optional
            Joint velocities [rad/s] and efforts [N m]; empty in the message
            when None.
        frame_id : str
            Header frame (usually empty for joint states).
        """
        where = f'{self.path}: topic {topic!r} at t_ns={t_ns}'
        t = _check_t_ns(t_ns, where)
        frame = _check_frame_id(frame_id, where)
        nm = _check_names(names, where)
        n = len(nm)
        pos = _check_array(positions, (n,), 'positions', where)
        vel = None if velocities is None else _check_array(velocities, (n,), 'velocities',
                                                           where)
        eff = None if efforts is None else _check_array(efforts, (n,), 'efforts', where)
        self.write(topic, t, self._joint_state_msg(t, frame, list(nm), pos, vel, eff))

    def _joint_state_msg(self, t: int, frame: str, names: list[str], pos: np.ndarray,
                         vel: np.ndarray | None, eff: np.ndarray | None) -> Any:
        empty = np.zeros(0, dtype=np.float64)
        return self.typestore.types[JOINT_STATE](
            header=self._header(t, frame), name=names, position=pos,
            velocity=empty if vel is None else vel, effort=empty if eff is None else eff)


@contextmanager
def _suppress() -> Iterator[None]:
    try:
        yield
    except Exception:  # noqa: BLE001 - best-effort clean-up after an earlier error
        _LOG.debug('ignored error during clean-up', exc_info=True)


def _target(path_or_writer: str | os.PathLike[str] | BagWriter) -> str:
    return str(path_or_writer.path if isinstance(path_or_writer, BagWriter) else path_or_writer)


@contextmanager
def _writer_for(path_or_writer: str | os.PathLike[str] | BagWriter,
                metadata: Mapping[str, str] | None) -> Iterator[BagWriter]:
    if isinstance(path_or_writer, BagWriter):
        for key, value in (metadata or {}).items():
            path_or_writer.set_custom_data(key, value)
        yield path_or_writer
        return
    with BagWriter(path_or_writer, metadata=metadata) as writer:
        yield writer


def write_joint_states(path_or_writer: str | os.PathLike[str] | BagWriter, topic: str,
                       times_s: Any, names: Sequence[str], positions: Any,
                       velocities: Any = None, *, efforts: Any = None, frame_id: str = '',
                       metadata: Mapping[str, str] | None = None) -> int:
    """Write a joint trajectory as ``sensor_msgs/msg/JointState`` messages.

    Everything is validated before the bag is created, so bad input never
    leaves a partial bag behind.

    Parameters
    ----------
    path_or_writer : str, Path or BagWriter
        A new bag directory (created and finalised here) or an open writer.
    topic : str
        Topic, e.g. ``'/demonstration/joint_states'``.
    times_s : array-like of shape (n_samples,)
        Non-decreasing sample times [s] (header stamps and log times).
    names : sequence of str
        Joint names (n_joints).
    positions : array-like of shape (n_samples, n_joints)
        Joint positions [rad].
    velocities, efforts : array-like of shape (n_samples, n_joints), optional
        Joint velocities [rad/s] and efforts [N m].
    frame_id : str
        Header frame.
    metadata : mapping of str to str, optional
        Custom metadata stored in the bag.

    Returns
    -------
    int
        Number of messages written.
    """
    where = f'{_target(path_or_writer)}: topic {topic!r}'
    t_ns = _times_to_ns(times_s, where)
    nm = _check_names(names, where)
    shape = (t_ns.size, len(nm))
    pos = _check_array(positions, shape, 'positions', where)
    vel = None if velocities is None else _check_array(velocities, shape, 'velocities', where)
    eff = None if efforts is None else _check_array(efforts, shape, 'efforts', where)
    frame = _check_frame_id(frame_id, where)
    names_list = list(nm)
    with _writer_for(path_or_writer, metadata) as bag:
        bag.add_topic(topic, JOINT_STATE)
        for i, t in enumerate(t_ns.tolist()):
            msg = bag._joint_state_msg(t, frame, names_list, pos[i],
                                       None if vel is None else vel[i],
                                       None if eff is None else eff[i])
            bag.write(topic, t, msg)
    return int(t_ns.size)


def write_poses(path_or_writer: str | os.PathLike[str] | BagWriter, topic: str, times_s: Any,
                frame_id: str, positions: Any, quaternions_xyzw: Any, *,
                metadata: Mapping[str, str] | None = None) -> int:
    """Write a pose trajectory as ``geometry_msgs/msg/PoseStamped`` messages.

    Parameters
    ----------
    path_or_writer : str, Path or BagWriter
        A new bag directory (created and finalised here) or an open writer.
    topic : str
        Topic, e.g. ``'/tracker/left_wrist'``.
    times_s : array-like of shape (n_samples,)
        Non-decreasing sample times [s].
    frame_id : str
        Frame of the poses, e.g. ``'thorax'``.
    positions : array-like of shape (n_samples, 3)
        Positions [m].
    quaternions_xyzw : array-like of shape (n_samples, 4)
        Unit quaternions (x, y, z, w).
    metadata : mapping of str to str, optional
        Custom metadata stored in the bag.

    Returns
    -------
    int
        Number of messages written.
    """
    where = f'{_target(path_or_writer)}: topic {topic!r}'
    t_ns = _times_to_ns(times_s, where)
    p = _check_array(positions, (t_ns.size, 3), 'positions', where)
    q = _check_array(quaternions_xyzw, (t_ns.size, 4), 'quaternions_xyzw', where)
    _check_quaternions(q, 'quaternions_xyzw', where)
    frame = _check_frame_id(frame_id, where)
    with _writer_for(path_or_writer, metadata) as bag:
        bag.add_topic(topic, POSE_STAMPED)
        for i, t in enumerate(t_ns.tolist()):
            bag.write(topic, t, bag._pose_msg(t, frame, p[i], q[i]))
    return int(t_ns.size)


# --------------------------------------------------------------------------------------------
# Reading
# --------------------------------------------------------------------------------------------


def _reindex_hint(bag: Path) -> str:
    return (f'rebuild it (and repair an unfinished MCAP) with `python -m hdrrt_ros.io.bags '
            f'reindex {bag}` or hdrrt_ros.io.bags.reindex({str(bag)!r})')


def _bag_dir(path: str | os.PathLike[str]) -> Path:
    bag = Path(path)
    if not bag.exists():
        raise BagNotFoundError(f'{bag}: no such bag; expected a rosbag2 directory holding '
                               f'{METADATA_FILE} and .mcap file(s)')
    if not bag.is_dir():
        raise BagNotFoundError(f'{bag}: is a file; expected a rosbag2 directory holding '
                               f'{METADATA_FILE} and .mcap file(s) (for a lone .mcap file, '
                               f'move it into a new directory and run reindex on it)')
    return bag


def _load_metadata(path: str | os.PathLike[str]) -> tuple[Path, dict[str, Any]]:
    """Return the bag directory and its validated ``rosbag2_bagfile_information``."""
    bag = _bag_dir(path)
    meta = bag / METADATA_FILE
    if not meta.is_file():
        mcaps = sorted(p.name for p in bag.glob('*.mcap'))
        if mcaps:
            raise BagMetadataError(
                f'{meta}: missing, but the directory holds {mcaps}: a recorder killed before '
                f'it finalised the bag leaves no {METADATA_FILE}; {_reindex_hint(bag)}')
        raise BagMetadataError(f'{meta}: missing and no .mcap file in {bag}; expected a '
                               f'rosbag2 bag directory')
    try:
        size = meta.stat().st_size
        if size > _MAX_METADATA_BYTES:
            raise BagMetadataError(f'{meta}: {size} bytes, more than the '
                                   f'{_MAX_METADATA_BYTES} accepted')
        doc = yaml.safe_load(meta.read_text(encoding='utf-8'))
    except (OSError, UnicodeDecodeError, yaml.YAMLError, RecursionError) as err:
        detail = ' '.join(str(err).split()) or type(err).__name__  # YAML errors span lines
        raise BagMetadataError(f'{meta}: unreadable ({detail}); delete it and '
                               f'{_reindex_hint(bag)}') from err
    info = doc.get('rosbag2_bagfile_information') if isinstance(doc, dict) else None
    if not isinstance(info, dict):
        raise BagMetadataError(f'{meta}: expected a mapping with key '
                               f'"rosbag2_bagfile_information"; {_reindex_hint(bag)}')
    version = info.get('version')
    if not isinstance(version, int) or not 1 <= version <= BAG_VERSION:
        raise BagMetadataError(f'{meta}: version {version!r}; expected 1..{BAG_VERSION}')
    if info.get('storage_identifier') != 'mcap':
        raise BagMetadataError(f'{meta}: storage_identifier {info.get("storage_identifier")!r}'
                               f'; expected "mcap"')
    files = info.get('relative_file_paths')
    if not isinstance(files, list) or not files or not all(isinstance(f, str) for f in files):
        raise BagMetadataError(f'{meta}: relative_file_paths {files!r}; expected a list of '
                               f'file names')
    missing = [f for f in files if not (bag / Path(f).name).is_file()]
    if missing:
        raise BagNotFoundError(f'{meta}: lists storage file(s) {missing} that are not in '
                               f'{bag}; restore them, or delete {METADATA_FILE} and '
                               f'{_reindex_hint(bag)}')
    custom = info.get('custom_data')
    if custom is not None and not (isinstance(custom, dict) and all(
            isinstance(k, str) and isinstance(v, str) for k, v in custom.items())):
        raise BagMetadataError(f'{meta}: custom_data must be a mapping of str to str')
    return bag, info


def _damaged_files(bag: Path, info: dict[str, Any]) -> list[str]:
    out = []
    for name in info['relative_file_paths']:
        f = bag / Path(name).name
        try:
            with f.open('rb') as fh:
                size = fh.seek(0, os.SEEK_END)
                fh.seek(max(0, size - 8))
                if size < 16 or fh.read(8) != _MCAP_MAGIC:
                    out.append(str(f))
        except OSError:
            out.append(str(f))
    return out or [str(bag / Path(n).name) for n in info['relative_file_paths']]


def corrupted_bag_error(bag: Path, info: dict[str, Any], err: BaseException,
                        topic: str = '') -> BagError:
    """Return the error for a bag whose MCAP file(s) cannot be read: files, topic, recovery."""
    files = ', '.join(_damaged_files(bag, info))
    on = f' while reading topic {topic!r}' if topic else ''
    return BagCorruptedError(
        f'{files}: truncated or corrupted MCAP{on} ({type(err).__name__}: {err}); expected a '
        f'finalised MCAP with summary and footer. Recover its complete chunks with '
        f'`python -m hdrrt_ros.io.bags reindex {bag}` (the damaged file is kept as '
        f'*.mcap{DAMAGED_SUFFIX})')


@contextmanager
def open_bag(path: str | os.PathLike[str]) -> Iterator[tuple[Path, dict[str, Any], Reader]]:
    """Open a bag for reading: yield (bag folder, metadata, an open rosbags Reader).

    Errors name the file: a missing bag or metadata.yaml (with the reindex
    command), an unreadable MCAP (:func:`corrupted_bag_error`).
    """
    bag, info = _load_metadata(path)
    try:
        reader = Reader(bag)
        reader.open()
    except Exception as err:  # noqa: BLE001 - rosbags/mcap/OS errors are wrapped
        raise corrupted_bag_error(bag, info, err) from err
    try:
        yield bag, info, reader
    finally:
        with _suppress():
            reader.close()


def _select(bag: Path, reader: Reader, topic: str, msgtype: str | None) -> list[Connection]:
    conns = [c for c in reader.connections if c.topic == topic]
    expected = f'a {msgtype} topic' if msgtype else 'the topic'
    if not conns:
        present = {c.topic: c.msgtype for c in reader.connections}
        raise BagTopicError(f'{bag}: topic {topic!r} not found; expected {expected}. Topics '
                            f'present: {present}')
    types = sorted({c.msgtype for c in conns})
    if msgtype is not None and types != [msgtype]:
        raise BagTopicError(f'{bag}: topic {topic!r} has type {", ".join(types)}; expected '
                            f'{msgtype}')
    return conns


def _deserialize(typestore: Any, raw: bytes | memoryview, msgtype: str) -> Any:
    try:
        return typestore.deserialize_cdr(raw, msgtype)
    except SerdeError as err:
        if 'size mismatch' not in str(err):
            raise
    # Trailing bytes after a complete message (rmw_fastrtps pads empty sequences).
    msgdef = typestore.get_msgdef(msgtype)
    func = msgdef.deserialize_cdr_le if raw[1] else msgdef.deserialize_cdr_be
    msg, pos = func(memoryview(raw)[4:], 0, msgdef.cls, typestore)
    if len(raw) - 4 - pos > _MAX_TRAILING_BYTES:
        raise SerdeError(f'{len(raw) - 4 - pos} bytes after the {msgtype} message; expected at '
                         f'most {_MAX_TRAILING_BYTES}')
    return msg


def _typestore_for(bag: Path, conns: Sequence[Connection]) -> Any:
    store = _typestore()
    msgtype = conns[0].msgtype
    if msgtype in store.fielddefs:
        return store
    definition = next((c.msgdef.data for c in conns if c.msgdef.data), '')
    if not definition:
        raise BagTopicError(f'{bag}: topic {conns[0].topic!r}: type {msgtype} is not a ROS 2 '
                            f'Jazzy type and the bag holds no definition of it')
    local = get_typestore(STORE)
    try:
        local.register(get_types_from_msg(definition, msgtype))
    except Exception as err:  # noqa: BLE001 - rosbags' parser errors vary
        raise BagTopicError(f'{bag}: topic {conns[0].topic!r}: the stored definition of '
                            f'{msgtype} cannot be parsed ({err})') from err
    return local


def _iter_messages(bag: Path, info: dict[str, Any], reader: Reader, conns: list[Connection],
                   topic: str) -> Iterator[tuple[int, int, Any]]:
    """Yield (index, log_time_ns, message) of a topic, wrapping every storage error."""
    typestore = _typestore_for(bag, conns)
    msgtype = conns[0].msgtype
    it = reader.messages(connections=conns)
    i = 0
    while True:
        try:
            item = next(it, None)
        except Exception as err:  # noqa: BLE001 - rosbags/mcap errors are wrapped
            raise corrupted_bag_error(bag, info, err, topic) from err
        if item is None:
            return
        _, t_ns, raw = item
        try:
            msg = _deserialize(typestore, raw, msgtype)
        except Exception as err:  # noqa: BLE001 - rosbags' deserialiser errors vary
            raise BagCorruptedError(
                f'{bag}: topic {topic!r}: message {i} (log time {t_ns} ns) cannot be decoded '
                f'as {msgtype} ({type(err).__name__}: {err}); expected CDR data') from err
        yield i, t_ns, msg
        i += 1


def _stamp_ns(msg: Any) -> int:
    return int(msg.header.stamp.sec) * 10**9 + int(msg.header.stamp.nanosec)


def _check_time_source(time_source: str) -> None:
    if time_source not in ('header', 'log'):
        raise InvalidParameterError(f'time_source={time_source!r}; expected "header" or "log"')


def read_messages(path: str | os.PathLike[str], topic: str, *,
                  msgtype: str | None = None) -> list[tuple[int, Any]]:
    """Read and decode every message of a topic.

    Parameters
    ----------
    path : str or Path
        Bag directory.
    topic : str
        Topic name.
    msgtype : str, optional
        Expected message type; a topic of another type is a
        :class:`~hdrrt_ros.io.errors.BagTopicError`.

    Returns
    -------
    list of (int, object)
        Log time [ns] and rosbags message, in log-time order.
    """
    with open_bag(path) as (bag, info, reader):
        conns = _select(bag, reader, topic, msgtype)
        return [(t, msg) for _, t, msg in _iter_messages(bag, info, reader, conns, topic)]


def read_joint_states(path: str | os.PathLike[str], topic: str, *,
                      time_source: str = 'header') -> JointStateSeries:
    """Read a ``sensor_msgs/msg/JointState`` topic into arrays, validating it.

    Parameters
    ----------
    path : str or Path
        Bag directory.
    topic : str
        Topic, e.g. ``'/demonstration/joint_states'``.
    time_source : {'header', 'log'}
        ``times_s`` from the header stamps (sample times) or the log times.

    Returns
    -------
    JointStateSeries
        Times (n_samples,), names, positions (n_samples, n_joints), velocities
        and efforts (n_samples, n_joints) or None.

    Raises
    ------
    BagDataError
        No messages; joint names differing from the first message's; a
        position/velocity/effort count differing from the number of names, or
        velocities present in some messages only; NaN or inf.
    """
    _check_time_source(time_source)
    times: list[int] = []
    rows: dict[str, list[Any]] = {'position': [], 'velocity': [], 'effort': []}
    names: tuple[str, ...] | None = None
    has = {'velocity': False, 'effort': False}
    with open_bag(path) as (bag, info, reader):
        conns = _select(bag, reader, topic, JOINT_STATE)
        for i, t_log, msg in _iter_messages(bag, info, reader, conns, topic):
            t = _stamp_ns(msg) if time_source == 'header' else t_log
            where = f'{bag}: topic {topic!r}: message {i} (t = {t * 1e-9:.9f} s)'
            nm = tuple(msg.name)
            if names is None:
                names = _check_names(list(nm), where)
                has = {k: len(getattr(msg, k)) > 0 for k in has}
            elif nm != names:
                raise BagDataError(f'{where} has joint names {list(nm)}, expected {list(names)}'
                                   f' as in message 0')
            for key in rows:
                values = getattr(msg, key)
                want = len(names) if key == 'position' or has[key] else 0
                if len(values) != want:
                    raise BagDataError(f'{where} has {len(values)} {key} values, expected '
                                       f'{want} (as in message 0, for {len(names)} joints)')
                if want:
                    rows[key].append(values)
            times.append(t)
    if names is None:
        raise BagDataError(f'{bag}: topic {topic!r} holds no messages; expected at least one '
                           f'{JOINT_STATE}')
    arrays = {}
    for key, values in rows.items():
        if not values:
            arrays[key] = None
            continue
        arr = np.array(values, dtype=np.float64)
        bad = ~np.isfinite(arr)
        if bad.any():
            i, j = (int(v) for v in np.argwhere(bad)[0])
            raise BagDataError(f'{bag}: topic {topic!r}: message {i} (t = {times[i] * 1e-9:.9f}'
                               f' s): {key} of joint {names[j]!r} is {arr[i, j]}; expected '
                               f'finite values')
        arrays[key] = arr
    return JointStateSeries(np.array(times, dtype=np.float64) * 1e-9, names,
                            arrays['position'], arrays['velocity'], arrays['effort'])


def read_poses(path: str | os.PathLike[str], topic: str, *, expected_frame_id: str | None = None,
               time_source: str = 'header') -> PoseSeries:
    """Read a ``geometry_msgs/msg/PoseStamped`` topic into arrays, validating it.

    Parameters
    ----------
    path : str or Path
        Bag directory.
    topic : str
        Topic, e.g. ``'/tracker/left_wrist'``.
    expected_frame_id : str, optional
        Frame every pose must be expressed in (e.g. ``'thorax'``).
    time_source : {'header', 'log'}
        ``times_s`` from the header stamps or the log times.

    Returns
    -------
    PoseSeries
        Times (n_samples,), frame id, positions (n_samples, 3) and unit
        quaternions (n_samples, 4), scalar last.

    Raises
    ------
    BagDataError
        No messages; frames differing between messages or from
        ``expected_frame_id``; NaN/inf; a quaternion whose norm is off 1 by
        more than :data:`QUATERNION_TOLERANCE`.
    """
    _check_time_source(time_source)
    times: list[int] = []
    values: list[tuple[float, ...]] = []
    frame: str | None = expected_frame_id
    first = True
    with open_bag(path) as (bag, info, reader):
        conns = _select(bag, reader, topic, POSE_STAMPED)
        for i, t_log, msg in _iter_messages(bag, info, reader, conns, topic):
            t = _stamp_ns(msg) if time_source == 'header' else t_log
            if frame is None:
                frame = msg.header.frame_id
            elif msg.header.frame_id != frame:
                origin = 'expected_frame_id' if expected_frame_id is not None else 'message 0'
                raise BagDataError(f'{bag}: topic {topic!r}: message {i} (t = {t * 1e-9:.9f} s)'
                                   f' is in frame {msg.header.frame_id!r}; expected {frame!r}'
                                   f' ({origin})')
            first = False
            pose = msg.pose
            values.append((pose.position.x, pose.position.y, pose.position.z,
                           pose.orientation.x, pose.orientation.y, pose.orientation.z,
                           pose.orientation.w))
            times.append(t)
    if first:
        raise BagDataError(f'{bag}: topic {topic!r} holds no messages; expected at least one '
                           f'{POSE_STAMPED}')
    arr = np.array(values, dtype=np.float64)
    bad = ~np.isfinite(arr)
    if bad.any():
        i, j = (int(v) for v in np.argwhere(bad)[0])
        field_name = ('position.x', 'position.y', 'position.z', 'orientation.x',
                      'orientation.y', 'orientation.z', 'orientation.w')[j]
        raise BagDataError(f'{bag}: topic {topic!r}: message {i} (t = {times[i] * 1e-9:.9f} s)'
                           f': {field_name} is {arr[i, j]}; expected finite values')
    _check_quaternions(arr[:, 3:], 'quaternion of message', f'{bag}: topic {topic!r}')
    assert frame is not None
    return PoseSeries(np.array(times, dtype=np.float64) * 1e-9, frame,
                      np.ascontiguousarray(arr[:, :3]), np.ascontiguousarray(arr[:, 3:]))


def bag_topics(path: str | os.PathLike[str]) -> dict[str, tuple[str, int]]:
    """Return the topics of a bag: ``{topic: (msgtype, message_count)}``."""
    with open_bag(path) as (_, _, reader):
        return {name: (info.msgtype or '', int(info.msgcount))
                for name, info in sorted(reader.topics.items())}


def read_custom_metadata(path: str | os.PathLike[str]) -> dict[str, str]:
    """Return the custom metadata of a bag (``custom_data`` of ``metadata.yaml``).

    Values are text (YAML documents for structured data); ``{}`` when none.
    """
    _, info = _load_metadata(path)
    return dict(info.get('custom_data') or {})


def custom_yaml_mapping(path: str | os.PathLike[str], custom: Mapping[str, str], key: str, *,
                        required: bool = False) -> dict[str, Any]:
    """Parse one custom-data entry of a bag as a YAML mapping (e.g. ``hdrrt_ros/source``).

    Parameters
    ----------
    path : str or Path
        The bag directory (for the message).
    custom : mapping of str to str
        Its custom data (:func:`read_custom_metadata`).
    key : str
        The entry.
    required : bool
        Whether an absent or empty entry is an error; else it reads as ``{}``.

    Raises
    ------
    BagMetadataError
        Naming the bag's ``metadata.yaml`` and the key: absent (if required),
        not YAML (syntax, nested too deeply) or not a mapping.
    """
    where = f'{Path(path) / METADATA_FILE}: custom_data {key!r}'
    text = custom.get(key) or ''
    if not text.strip():
        if required:
            raise BagMetadataError(f'{where}: missing; expected a YAML mapping')
        return {}
    try:
        doc = yaml.safe_load(text)
    except (yaml.YAMLError, RecursionError) as err:
        detail = ' '.join(str(err).split()) or type(err).__name__
        raise BagMetadataError(f'{where}: not valid YAML ({detail}); expected a YAML '
                               f'mapping') from err
    if doc is None and not required:
        return {}
    if not isinstance(doc, dict):
        raise BagMetadataError(f'{where}: a YAML {type(doc).__name__}; expected a mapping')
    return doc


# --------------------------------------------------------------------------------------------
# Recovery: scan an MCAP record by record, rewrite it, rebuild metadata.yaml
# --------------------------------------------------------------------------------------------

_OP_NAMES = {0x01: 'header', 0x02: 'footer', 0x03: 'schema', 0x04: 'channel', 0x05: 'message',
             0x06: 'chunk', 0x07: 'message index', 0x08: 'chunk index', 0x09: 'attachment',
             0x0A: 'attachment index', 0x0B: 'statistics', 0x0C: 'metadata',
             0x0D: 'metadata index', 0x0E: 'summary offset', 0x0F: 'data end'}


class _Damaged(Exception):
    """A record is internally inconsistent (raised and caught inside the scanner)."""


class _Cursor:
    """Bounds-checked little-endian reader of one record body."""

    def __init__(self, data: bytes | memoryview) -> None:
        self.data = data
        self.pos = 0

    def take(self, n: int) -> bytes | memoryview:
        if n < 0 or self.pos + n > len(self.data):
            raise _Damaged(f'field of {n} bytes runs past the record end')
        out = self.data[self.pos:self.pos + n]
        self.pos += n
        return out

    def u16(self) -> int:
        return struct.unpack('<H', self.take(2))[0]

    def u32(self) -> int:
        return struct.unpack('<I', self.take(4))[0]

    def u64(self) -> int:
        return struct.unpack('<Q', self.take(8))[0]

    def string(self) -> str:
        return bytes(self.take(self.u32())).decode('utf-8')

    def string_map(self) -> dict[str, str]:
        end = self.u32() + self.pos
        out = {}
        while self.pos < end:
            key = self.string()
            out[key] = self.string()
        if self.pos != end:
            raise _Damaged('string map runs past its length')
        return out


class _Schema(NamedTuple):
    name: str
    encoding: str
    data: str


class _Channel(NamedTuple):
    schema_id: int
    topic: str
    encoding: str
    metadata: dict[str, str]


@dataclass
class _McapScan:
    """What a record-by-record scan of one MCAP file found."""

    path: Path
    size: int = 0
    good_bytes: int = 0
    complete: bool = False
    problems: list[str] = field(default_factory=list)
    dropped_bytes: int = 0
    schemas: dict[int, _Schema] = field(default_factory=dict)
    channels: dict[int, _Channel] = field(default_factory=dict)
    counts: dict[int, int] = field(default_factory=dict)
    start_ns: int | None = None
    end_ns: int | None = None
    serialized_metadata: str = ''

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())


def _decompress(compression: str, data: bytes | memoryview) -> bytes:
    # The codecs are rosbags' own dependencies, imported only for compressed chunks.
    if compression == '':
        return bytes(data)
    if compression == 'zstd':
        if sys.version_info >= (3, 14):  # pragma: no cover
            from compression import zstd
        else:
            from backports import zstd
        return zstd.decompress(bytes(data))
    if compression == 'lz4':
        import lz4.frame
        return lz4.frame.decompress(bytes(data))
    raise _Damaged(f'unknown chunk compression {compression!r}')


def _iter_records(buf: bytes | memoryview, start: int,
                  within: str = '') -> Iterator[tuple[int, int, int, Any]]:
    """Yield (offset, opcode, end, body); stop with _Damaged at an incomplete record."""
    pos, size = start, len(buf)
    while pos < size:
        if size - pos < 9:
            raise _Damaged(f'incomplete record header at byte {pos}{within}')
        op = buf[pos]
        length = struct.unpack_from('<Q', buf, pos + 1)[0]
        end = pos + 9 + length
        if end > size:
            raise _Damaged(f'incomplete {_OP_NAMES.get(op, f"opcode {op:#x}")} record at byte '
                           f'{pos}{within}: {length} bytes announced, {size - pos - 9} '
                           f'present')
        yield pos, op, end, buf[pos + 9:end]
        pos = end


def _parse_schema(body: Any) -> tuple[int, _Schema]:
    c = _Cursor(body)
    sid = c.u16()
    return sid, _Schema(c.string(), c.string(), bytes(c.take(c.u32())).decode('utf-8'))


def _parse_channel(body: Any) -> tuple[int, _Channel]:
    c = _Cursor(body)
    cid = c.u16()
    return cid, _Channel(c.u16(), c.string(), c.string(), c.string_map())


def _parse_message(body: Any) -> tuple[int, int, bytes]:
    c = _Cursor(body)
    cid = c.u16()
    c.u32()  # sequence
    log_time = c.u64()
    c.u64()  # publish time
    return cid, log_time, bytes(body[c.pos:])


MessageSink = Callable[[int, int, bytes], None]


def _scan_mcap(path: Path, on_message: MessageSink | None = None) -> _McapScan:
    """Scan an MCAP file, keeping every complete record; never raises on bad content.

    A chunk is kept only when it is complete and consistent (all-or-nothing).
    ``on_message(channel_id, log_time_ns, data)`` receives the kept messages in
    file order. The file is read into memory once (bags here are megabytes).
    """
    scan = _McapScan(path)
    try:
        buf = path.read_bytes()
    except OSError as err:
        scan.problems.append(f'unreadable: {err}')
        return scan
    scan.size = len(buf)
    if scan.size < len(_MCAP_MAGIC):
        scan.problems.append(f'{scan.size} bytes: no MCAP header (killed before any flush?)')
        scan.dropped_bytes = scan.size
        return scan
    _scan_buffer(memoryview(buf), scan, on_message)
    return scan


def _commit(scan: _McapScan, events: list[tuple[str, Any]],
            on_message: MessageSink | None) -> None:
    for kind, value in events:
        if kind == 'schema':
            scan.schemas[value[0]] = value[1]
        elif kind == 'channel':
            scan.channels[value[0]] = value[1]
        elif kind == 'message':
            cid, t, data = value
            scan.counts[cid] = scan.counts.get(cid, 0) + 1
            scan.start_ns = t if scan.start_ns is None else min(scan.start_ns, t)
            scan.end_ns = t if scan.end_ns is None else max(scan.end_ns, t)
            if on_message is not None:
                on_message(cid, t, data)
        elif kind == 'metadata':
            scan.serialized_metadata = value


def _record_events(op: int, body: Any, scan: _McapScan) -> list[tuple[str, Any]]:
    if op == 0x03:
        return [('schema', _parse_schema(body))]
    if op == 0x04:
        cid, channel = _parse_channel(body)
        return [('channel', (cid, channel))]
    if op == 0x05:
        cid, t, data = _parse_message(body)
        return [('message', (cid, t, data))]
    if op == 0x0C:
        c = _Cursor(body)
        name = c.string()
        meta = c.string_map()
        if name == 'rosbag2' and 'serialized_metadata' in meta:
            return [('metadata', meta['serialized_metadata'])]
        return []
    if op == 0x06:
        c = _Cursor(body)
        c.u64()  # message start time
        c.u64()  # message end time
        usize = c.u64()
        crc = c.u32()
        compression = c.string()
        raw = _decompress(compression, c.take(c.u64()))
        if len(raw) != usize:
            raise _Damaged(f'chunk holds {len(raw)} bytes, its header says {usize}')
        if crc and zlib.crc32(raw) != crc:
            raise _Damaged('chunk CRC mismatch')
        events: list[tuple[str, Any]] = []
        for _, inner_op, _, inner in _iter_records(raw, 0, ' of the chunk data'):
            if inner_op == 0x06:
                raise _Damaged('nested chunk')
            events.extend(_record_events(inner_op, inner, scan))
        return events
    return []  # index, statistics, summary records: rebuilt, not needed


def _check_events(scan: _McapScan, events: list[tuple[str, Any]]) -> None:
    schemas, channels = set(scan.schemas), set(scan.channels)
    for kind, value in events:
        if kind == 'schema':
            schemas.add(value[0])
        elif kind == 'channel':
            if value[1].schema_id and value[1].schema_id not in schemas:
                raise _Damaged(f'channel {value[0]} refers to unknown schema '
                               f'{value[1].schema_id}')
            channels.add(value[0])
        elif kind == 'message' and value[0] not in channels:
            raise _Damaged(f'message on unknown channel {value[0]}')


def _scan_buffer(buf: memoryview, scan: _McapScan, on_message: MessageSink | None) -> None:
    """Keep every complete, consistent record of ``buf``.

    A record whose frame (opcode, length) is intact but whose content is
    inconsistent (e.g. a damaged chunk) is skipped and the scan goes on; an
    incomplete frame ends the scan (nothing after it can be delimited).
    """
    if bytes(buf[:8]) != _MCAP_MAGIC:
        scan.problems.append('no MCAP magic at the start: not an MCAP file')
        scan.dropped_bytes = len(buf)
        return
    scan.good_bytes = 8
    records = _iter_records(buf, 8)
    while True:
        try:
            item = next(records, None)
        except _Damaged as err:
            scan.problems.append(str(err))
            scan.dropped_bytes += len(buf) - scan.good_bytes
            return
        if item is None:
            break
        pos, op, end, body = item
        try:
            events = _record_events(op, body, scan)
            _check_events(scan, events)
        except Exception as err:  # noqa: BLE001 - any inconsistency drops the record
            what = str(err) if isinstance(err, _Damaged) else f'{type(err).__name__}: {err}'
            name = _OP_NAMES.get(op, f'opcode {op:#x}')
            scan.problems.append(f'{name} record at byte {pos} ({end - pos} bytes) skipped: '
                                 f'{what}')
            scan.dropped_bytes += end - pos
            scan.good_bytes = end
            continue
        _commit(scan, events, on_message)
        scan.good_bytes = end
        if op == 0x02:  # footer: the magic must follow and end the file
            if bytes(buf[end:end + 8]) == _MCAP_MAGIC and end + 8 == len(buf):
                scan.complete = not scan.problems
                scan.good_bytes = len(buf)
            else:
                scan.problems.append(f'footer at byte {pos} not followed by the end magic')
                scan.dropped_bytes += len(buf) - end
            return
    scan.problems.append('no summary or footer: the writer did not finish the file (killed?)')


def _type_hash(msgtype: str, msgdef: str) -> str:
    store = _typestore()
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


def _channel_qos(channel: _Channel) -> list[Qos]:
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
        out[cid] = _Topic(ch.topic, schema.name, ch.encoding, tuple(_channel_qos(ch)),
                          schema.data, _type_hash(schema.name, schema.data))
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
    ``metadata.yaml``). Also the command ``python -m hdrrt_ros.io.bags
    reindex BAG``.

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


# --------------------------------------------------------------------------------------------
# Command line: python -m hdrrt_ros.io.bags {info,reindex} BAG
# --------------------------------------------------------------------------------------------


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``info`` or ``reindex`` command on a bag directory; return the exit code."""
    parser = argparse.ArgumentParser(
        prog='hdrrt_bag',
        description='Inspect or recover rosbag2 (MCAP) bags without ROS.')
    sub = parser.add_subparsers(dest='command', required=True)
    sub.add_parser('info', help='topics, message counts and custom metadata keys').add_argument(
        'bag', help='bag directory')
    sub.add_parser('reindex', help='rebuild metadata.yaml (and repair an unfinished MCAP), '
                   'e.g. after the recorder was killed').add_argument('bag',
                                                                      help='bag directory')
    args = parser.parse_args(argv)
    try:
        if args.command == 'info':
            for topic, (msgtype, count) in bag_topics(args.bag).items():
                print(f'{topic}  {msgtype}  {count} messages')
            keys = sorted(read_custom_metadata(args.bag))
            print(f'custom metadata: {", ".join(keys) if keys else "(none)"}')
        else:
            report = reindex(args.bag)
            for problem in report.problems:
                print(f'repaired {problem}')
            for topic, count in report.message_counts.items():
                print(f'{topic}  {count} messages')
            print(f'{report.path / METADATA_FILE} written; {report.dropped_bytes} bytes of '
                  f'incomplete records dropped')
    except BagError as err:
        print(f'error: {err}', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())

"""Write rosbag2 bags (metadata.yaml + MCAP) without ROS, flushed so a kill loses little.

The demonstrations of [1] (human wrist motions mapped onto the dual-arm robot,
Sec. III-A) are stored as ROS 2 Jazzy bags written with :mod:`rosbags` (no
rclpy), readable by ``ros2 bag info``/``ros2 bag play``. ``metadata.yaml`` has a
``type_description_hash`` per topic and ``custom_data`` (a str -> str map);
rosbags also copies the metadata into the MCAP (a ``rosbag2`` metadata record)
when it closes.

Flush policy
------------
rosbags' own MCAP writer keeps the open chunk in memory until it exceeds
1 MiB and writes ``metadata.yaml`` only in ``close()``, so a killed plain
rosbags writer leaves an MCAP without summary or footer holding only the
chunks closed so far. :class:`BagWriter` closes the open chunk whenever the
next message is ``flush_period_s`` (default 1 s) of message time after the
chunk's first one, and flushes the file to the OS after every closed chunk
(``fsync=True`` also survives power loss). A killed writer thus loses at most
the messages of the last ``flush_period_s`` (plus what was never written). A
live recorder should also call :meth:`BagWriter.flush` from a 1 s wall-clock
timer so a pause in the data does not hold samples in memory. The custom data
is kept in a side file ``custom_data.yaml`` while the bag is open, for
:func:`~hdrrt_ros.io.bags.recovery.reindex`.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
import logging
import math
import operator
import os
from pathlib import Path
import re
import threading
from typing import Any

import numpy as np
from rosbags.interfaces import (Connection, Qos, QosDurability, QosHistory, QosLiveliness,
                                QosReliability, QosTime)
from rosbags.rosbag2 import StoragePlugin, Writer, WriterError
import yaml

from ...core.errors import InvalidParameterError
from ..errors import BagDataError, BagError, BagTopicError, BagWriteError
from .common import (_MAX_STAMP_NS, _check_names, _check_quaternions, _suppress, typestore,
                     _write_text_atomic, BAG_VERSION, CUSTOM_DATA_FILE, JOINT_STATE,
                     POSE_STAMPED)

__all__ = ['BagWriter', 'DEFAULT_QOS', 'LATCHED_QOS', 'write_joint_states', 'write_poses']

_LOG = logging.getLogger(__name__)


_MAX_LOG_TIME_NS = 2**63 - 1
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
        self.typestore = typestore()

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

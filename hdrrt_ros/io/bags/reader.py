"""Read rosbag2 bags (metadata.yaml + MCAP) into validated numpy arrays, without ROS.

Readers return numpy arrays and validate what they return; every failure is a
:class:`~hdrrt_ros.io.errors.BagError` naming the file, the topic and what was
expected, and a damaged or unfinished bag names the recovery command
(``hdrrt_bag reindex BAG``).

rclpy's ``serialize_message`` (rmw_fastrtps) pads a JointState whose
velocity/effort are empty with trailing bytes, which rosbags rejects as a size
mismatch; the readers decode such messages and ignore up to 16 trailing bytes.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
import os
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from rosbags.interfaces import Connection
from rosbags.rosbag2 import Reader
from rosbags.serde import SerdeError
from rosbags.typesys import get_types_from_msg, get_typestore
import yaml

from ...core.errors import InvalidParameterError
from ..errors import (BagCorruptedError, BagDataError, BagError, BagMetadataError,
                      BagNotFoundError, BagTopicError)
from .common import (_MAX_METADATA_BYTES, _bag_dir, _check_names, _check_quaternions,
                     _reindex_hint, _suppress, typestore, BAG_VERSION, DAMAGED_SUFFIX,
                     JOINT_STATE, METADATA_FILE, POSE_STAMPED, STORE)

__all__ = ['JointStateSeries', 'PoseSeries', 'bag_topics', 'corrupted_bag_error',
           'custom_yaml_mapping', 'open_bag', 'read_custom_metadata', 'read_joint_states',
           'read_messages', 'read_poses']


_MCAP_MAGIC = b'\x89MCAP0\r\n'
# rmw_fastrtps' serialize_message (rclpy) appends up to 8 bytes after some
# messages (measured: 4 bytes per empty float64[] at the end of a JointState);
# rosbags itself accepts only the 3 bytes of final alignment.
_MAX_TRAILING_BYTES = 16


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
    store = typestore()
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

"""Fast readers of the few fields the recorder needs from CDR-serialised messages.

The recorder takes its tracker and glove messages as CDR bytes: the bag gets
them as they came (no re-serialisation), and the stamp, frame and values are
read here with :mod:`struct` instead of building message objects. Little-endian
CDR (what every ROS 2 middleware on x86/ARM writes) is read directly; anything
else goes through rosbags' deserialiser (ROS 2 Jazzy definitions), so this
module never imports rclpy.

Layout (XCDR1, OMG DDS-XTypes 7.4.3): a 4-byte encapsulation header
(``00 01`` = little-endian plain CDR), then the fields, each aligned to its
size counted from the end of the encapsulation header. A ``std_msgs/Header``
is ``int32 sec, uint32 nanosec, string frame_id`` (uint32 length including
the NUL, then the bytes).
"""

from __future__ import annotations

import functools
import struct
from typing import Any, NamedTuple

from .errors import ConversionError

__all__ = ['CdrError', 'JointStateFields', 'PoseFields', 'read_header', 'read_joint_state',
           'read_pose_stamped', 'stamp_to_ns']

_NS = 1_000_000_000
_CDR_LE = b'\x00\x01'
_STAMP = struct.Struct('<iII')        # sec, nanosec, frame_id length (with the NUL)
_POSE = struct.Struct('<7d')
_U32 = struct.Struct('<I')
_POSE_STAMPED = 'geometry_msgs/msg/PoseStamped'
_JOINT_STATE = 'sensor_msgs/msg/JointState'


class CdrError(ConversionError):
    """Bytes that are not a readable CDR message of the expected type."""


class _FastPathError(ValueError):
    """Bytes the struct reader does not handle (they go through rosbags' deserialiser)."""


class PoseFields(NamedTuple):
    """The fields of a ``geometry_msgs/PoseStamped`` the recorder checks.

    Attributes
    ----------
    stamp_ns : int
        Header stamp [ns].
    frame_id : str
        Header frame.
    values : tuple of 7 float
        Position then orientation: (x, y, z, qx, qy, qz, qw), as stored.
    """

    stamp_ns: int
    frame_id: str
    values: tuple[float, ...]


class JointStateFields(NamedTuple):
    """The fields of a ``sensor_msgs/JointState`` the recorder checks.

    Attributes
    ----------
    stamp_ns : int
        Header stamp [ns].
    values : tuple of float
        Every position, velocity and effort, in this order.
    """

    stamp_ns: int
    values: tuple[float, ...]


def stamp_to_ns(stamp: Any) -> int:
    """Return a ``builtin_interfaces/Time`` (any object with ``sec``, ``nanosec``) in ns."""
    return int(stamp.sec) * _NS + int(stamp.nanosec)


@functools.lru_cache(maxsize=1)
def _typestore() -> Any:
    from rosbags.typesys import get_typestore, Stores
    return get_typestore(Stores.ROS2_JAZZY)


def _deserialize(data: bytes, msgtype: str) -> Any:
    try:
        return _typestore().deserialize_cdr(bytes(data), msgtype)
    except Exception as err:  # noqa: BLE001 - rosbags' errors vary with the damage
        raise CdrError(f'cannot read {msgtype} bytes ({type(err).__name__}: {err})') from err


def read_header(data: bytes) -> tuple[int, str, int]:
    """Read the ``std_msgs/Header`` at the start of little-endian CDR bytes.

    Returns
    -------
    stamp_ns : int
        Header stamp [ns].
    frame_id : str
        Header frame (undecodable bytes replaced).
    offset : int
        Offset of the first byte after the header, from the start of ``data``.

    Raises
    ------
    CdrError
        Not little-endian CDR, or a frame_id that runs past the end.
    """
    if len(data) < 16 or data[:2] != _CDR_LE:
        raise CdrError('not little-endian CDR')
    sec, nanosec, n = _STAMP.unpack_from(data, 4)
    end = 16 + n
    if n == 0 or end > len(data):
        raise CdrError('frame_id out of bounds')
    return sec * _NS + nanosec, data[16:end - 1].decode('utf-8', 'replace'), end


def _align(offset: int, size: int) -> int:
    """Return ``offset`` rounded up to a multiple of ``size`` after the encapsulation header."""
    body = offset - 4
    return 4 + (body + size - 1) // size * size


def read_pose_stamped(data: bytes) -> PoseFields:
    """Read stamp, frame and pose of a CDR-serialised ``geometry_msgs/PoseStamped``.

    Raises
    ------
    CdrError
        The bytes are not a PoseStamped.
    """
    try:
        try:
            stamp, frame, offset = read_header(data)
        except CdrError as err:
            raise _FastPathError(str(err)) from err
        offset = _align(offset, 8)
        if offset + _POSE.size > len(data):
            raise _FastPathError('pose out of bounds')
        return PoseFields(stamp, frame, _POSE.unpack_from(data, offset))
    except _FastPathError:
        msg = _deserialize(data, _POSE_STAMPED)
        p, o = msg.pose.position, msg.pose.orientation
        return PoseFields(stamp_to_ns(msg.header.stamp), str(msg.header.frame_id),
                          (p.x, p.y, p.z, o.x, o.y, o.z, o.w))


def read_joint_state(data: bytes) -> JointStateFields:
    """Read stamp and values of a CDR-serialised ``sensor_msgs/JointState``.

    Raises
    ------
    CdrError
        The bytes are not a JointState.
    """
    try:
        try:
            stamp, _, offset = read_header(data)
        except CdrError as err:
            raise _FastPathError(str(err)) from err
        size = len(data)
        offset = _align(offset, 4)
        if offset + 4 > size:
            raise _FastPathError('name out of bounds')
        (count,), offset = _U32.unpack_from(data, offset), offset + 4
        for _ in range(count):                   # names: length-prefixed strings
            offset = _align(offset, 4)
            if offset + 4 > size:
                raise _FastPathError('name out of bounds')
            offset += 4 + _U32.unpack_from(data, offset)[0]
        values: list[float] = []
        for _ in range(3):                       # position, velocity, effort
            offset = _align(offset, 4)
            if offset + 4 > size:
                raise _FastPathError('values out of bounds')
            (count,), offset = _U32.unpack_from(data, offset), offset + 4
            if count:
                offset = _align(offset, 8)
                if offset + 8 * count > size:
                    raise _FastPathError('values out of bounds')
                values += struct.unpack_from(f'<{count}d', data, offset)
                offset += 8 * count
        return JointStateFields(stamp, tuple(values))
    except _FastPathError:
        msg = _deserialize(data, _JOINT_STATE)
        return JointStateFields(stamp_to_ns(msg.header.stamp),
                                (*msg.position, *msg.velocity, *msg.effort))

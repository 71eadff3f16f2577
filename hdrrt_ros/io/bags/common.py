"""Format constants and checks shared by the bag writer, readers and recovery.

Bags are ROS 2 Jazzy rosbag2 directories: ``metadata.yaml`` (version
:data:`BAG_VERSION`) and MCAP file(s) of CDR messages of the rosbags typestore
:data:`STORE`, whose RIHS01 type hashes equal those of Jazzy's installed
message definitions.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
import functools
import logging
import os
from pathlib import Path
from typing import Any

import numpy as np
from rosbags.typesys import get_typestore, Stores

from ..errors import BagDataError, BagNotFoundError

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
_MAX_METADATA_BYTES = 16 * 1024 * 1024
_MAX_STAMP_NS = 2**31 * 10**9  # builtin_interfaces/Time.sec is an int32


@functools.lru_cache(maxsize=1)
def typestore() -> Any:
    """Return the rosbags typestore of :data:`STORE` (built once), to (de)serialize CDR."""
    return get_typestore(STORE)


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


def _check_quaternions(q: np.ndarray, what: str, where: str) -> None:
    norms = np.linalg.norm(q.reshape(-1, 4), axis=1)
    bad = np.flatnonzero(np.abs(norms - 1.0) > QUATERNION_TOLERANCE)
    if bad.size:
        i = int(bad[0])
        at = f'[{i}]' if q.ndim == 2 else ''
        raise BagDataError(f'{where}: {what}{at} has norm {norms[i]:.6g}; expected a unit '
                           f'quaternion (x, y, z, w) within {QUATERNION_TOLERANCE}')


def _write_text_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + '.tmp')
    tmp.write_text(text, encoding='utf-8')
    tmp.replace(path)


@contextmanager
def _suppress() -> Iterator[None]:
    try:
        yield
    except Exception:  # noqa: BLE001 - best-effort clean-up after an earlier error
        _LOG.debug('ignored error during clean-up', exc_info=True)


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

"""Exceptions raised by the I/O layer (bags, message conversion).

Every class derives from :class:`~hdrrt_ros.core.errors.HdrrtError`, so nodes
catch one base class at their boundary. Errors of rosbags, mcap or the
filesystem are re-raised as one of these with ``raise ... from err``; the
message names the file (and topic, message index) and says what was expected
and, where there is one, how to recover.
"""

from __future__ import annotations

from ..core.errors import HdrrtError

__all__ = [
    'BagCorruptedError',
    'BagDataError',
    'BagError',
    'BagMetadataError',
    'BagNotFoundError',
    'BagTopicError',
    'BagWriteError',
    'ConversionError',
]


class ConversionError(HdrrtError, ValueError):
    """A message or array cannot be converted (wrong shape, NaN, missing field)."""


class BagError(HdrrtError):
    """Base class of every rosbag2 read, write or recovery error."""


class BagNotFoundError(BagError, FileNotFoundError):
    """The bag directory (or the storage file it lists) does not exist."""


class BagMetadataError(BagError):
    """``metadata.yaml`` is missing, unreadable or inconsistent with the bag.

    The message says how to rebuild it (:func:`hdrrt_ros.io.bags.reindex`).
    """


class BagCorruptedError(BagError):
    """An MCAP storage file is truncated (e.g. the recorder was killed) or corrupted."""


class BagTopicError(BagError, LookupError):
    """A topic is absent from the bag or has another message type than expected."""


class BagDataError(BagError, ConversionError):
    """Message contents are invalid: NaN/inf, inconsistent joint names or frames, bad shapes."""


class BagWriteError(BagError):
    """A bag cannot be created or written (path exists, unwritable, writer misuse)."""

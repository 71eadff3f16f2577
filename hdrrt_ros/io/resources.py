"""Files shipped in the package share (config/, urdf/, bags/, data/): one lookup for all.

The install space comes first (``<prefix>/share/hdrrt_ros/…`` for every
prefix of ``AMENT_PREFIX_PATH``, as ``ros2 run`` sees it), then the source
tree, so the tools work from a clone and from a colcon install alike.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..core.errors import HdrrtError

__all__ = ['find_share_dir', 'find_share_file', 'share_file_candidates']


def share_file_candidates(relative: str) -> list[Path]:
    """Return the places searched for ``relative``, in order."""
    candidates = [Path(prefix) / 'share' / 'hdrrt_ros' / relative
                  for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep)
                  if prefix]
    candidates.append(Path(__file__).resolve().parents[2] / relative)
    return candidates


def find_share_file(relative: str, error: type[HdrrtError] = HdrrtError) -> Path:
    """Locate ``relative`` (e.g. ``'urdf/dual_ur5.urdf'``) in the package share.

    Raises
    ------
    HdrrtError
        (or the given subclass) if no candidate exists; the message lists the
        places searched.
    """
    candidates = share_file_candidates(relative)
    for c in candidates:
        if c.is_file():
            return c
    raise error(f'{relative!r} not found in {[str(c) for c in candidates]}')


def find_share_dir(relative: str, error: type[HdrrtError] = HdrrtError) -> Path:
    """Locate the folder ``relative`` (e.g. ``'data/mocap'``) in the package share.

    Searched like :func:`find_share_file`: the install space of every prefix,
    then the source tree.

    Raises
    ------
    HdrrtError
        (or the given subclass) if no candidate is a folder; the message
        lists the places searched.
    """
    candidates = share_file_candidates(relative)
    for c in candidates:
        if c.is_dir():
            return c
    raise error(f'folder {relative!r} not found in {[str(c) for c in candidates]}')

"""Mapped demonstrations and free movements from bags, as joint-space trials.

A *trial* is one recording mapped onto the robot: time-stamped 12-joint
configurations on ``/demonstration/joint_states`` (sensor_msgs/JointState),
with the recording's role (``free``, ``task_*``, ``demonstration``) and source
in the bag's custom data. Task demonstrations feed the potential field and
B_k; free movements feed the first-order synergy cells (Sec. V of [1]).
"""

from __future__ import annotations

from dataclasses import dataclass, field
import os
from pathlib import Path
from typing import Sequence

import numpy as np

from .bags import custom_yaml_mapping, read_custom_metadata, read_joint_states
from .errors import BagDataError, BagMetadataError, BagNotFoundError

__all__ = ['Trial', 'load_trial', 'load_trials', 'DEMONSTRATION_TOPIC']

#: Topic of the mapped joint states in demonstration bags.
DEMONSTRATION_TOPIC = '/demonstration/joint_states'


@dataclass(frozen=True, eq=False)
class Trial:
    """One mapped recording.

    Attributes
    ----------
    name : str
        Bag directory name (e.g. ``'62_01'``).
    role : str
        ``'free'`` (free movements), ``'task_…'`` or ``'demonstration'``.
    times : ndarray of shape (N,)
        Sample times from the first sample [s].
    q : ndarray of shape (N, n)
        Configurations [rad] in the order of ``joint_names``.
    joint_names : tuple of str
    path : Path
    custom : dict of str to str
        The bag's custom metadata (calibration, source, mapping report).
    """

    name: str
    role: str
    times: np.ndarray = field(repr=False)
    q: np.ndarray = field(repr=False)
    joint_names: tuple[str, ...]
    path: Path
    custom: dict = field(repr=False, default_factory=dict)


def load_trial(path: str | os.PathLike[str], *, topic: str = DEMONSTRATION_TOPIC,
               joint_names: Sequence[str] | None = None) -> Trial:
    """Read one mapped trial; reorder its joints to ``joint_names`` if given.

    Raises
    ------
    BagError
        Unreadable bag, missing topic, inconsistent or non-finite data, or a
        joint of ``joint_names`` that the bag does not have (named).
    """
    path = Path(path)
    series = read_joint_states(path, topic)
    names = series.names
    q = series.positions
    if joint_names is not None:
        missing = [n for n in joint_names if n not in names]
        if missing:
            raise BagDataError(f'{path}: topic {topic!r} lacks joints {missing}; it has '
                               f'{list(names)}')
        order = [names.index(n) for n in joint_names]
        q, names = q[:, order], tuple(joint_names)
    custom = read_custom_metadata(path)
    source = custom_yaml_mapping(path, custom, 'hdrrt_ros/source')
    role = str(source.get('role', 'unknown'))
    times = series.times_s - series.times_s[0]
    return Trial(path.name, role, times, q, names, path, custom)


def _bags_in(root: Path) -> list[Path]:
    """Return the bag directories of a folder of bags (or ``[root]`` for a bag).

    A sub-folder holding ``.mcap`` files but no ``metadata.yaml`` (a recording
    whose recorder was killed) is an error, not skipped: it would silently
    drop a demonstration.
    """
    if not root.is_dir():
        raise BagNotFoundError(f'{root}: no such folder of bags')
    if (root / 'metadata.yaml').is_file() or any(root.glob('*.mcap')):
        return [root]       # a bag; a missing metadata.yaml is reported by load_trial
    subdirs = sorted(p for p in root.iterdir() if p.is_dir())
    unfinished = [p for p in subdirs
                  if not (p / 'metadata.yaml').is_file() and any(p.glob('*.mcap'))]
    if unfinished:
        raise BagMetadataError(
            f'{unfinished[0]}/metadata.yaml: missing, but the folder holds .mcap file(s): a '
            f'recorder killed before it finalised the bag leaves no metadata.yaml; rebuild it '
            f'with `python -m hdrrt_ros.io.bags reindex {unfinished[0]}` (or move the folder '
            f'out of {root})')
    bags = [p for p in subdirs if (p / 'metadata.yaml').is_file()]
    if not bags:
        raise BagNotFoundError(f'{root}: no bag in this folder; expected rosbag2 bag '
                               f'directories (metadata.yaml + .mcap) or one bag directory')
    return bags


def load_trials(paths: str | os.PathLike[str] | Sequence[str | os.PathLike[str]], *,
                roles: Sequence[str] | None = None, topic: str = DEMONSTRATION_TOPIC,
                joint_names: Sequence[str] | None = None) -> list[Trial]:
    """Read every trial of a folder of bags (or a list of bag directories).

    Parameters
    ----------
    paths : path or sequence of paths
        A folder whose sub-folders are bags, or bag directories.
    roles : sequence of str, optional
        Keep trials whose role is one of these, or starts with one ending in
        ``'*'`` (``'task_*'``).
    topic : str
        Topic of the mapped joint states.
    joint_names : sequence of str, optional
        Reorder every trial's joints to these (see :func:`load_trial`).
    """
    if isinstance(paths, (str, os.PathLike)):
        bags = _bags_in(Path(paths))
    else:
        bags = [Path(p) for p in paths]
    trials = [load_trial(b, topic=topic, joint_names=joint_names) for b in bags]
    if roles is None:
        return trials

    def keep(role: str) -> bool:
        return any(role.startswith(r[:-1]) if r.endswith('*') else role == r for r in roles)

    return [t for t in trials if keep(t.role)]

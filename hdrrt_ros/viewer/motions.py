r"""What the viewer plays: timed joint motions, the human's arms, and their per-sample η.

A :class:`Motion` is a timed joint trajectory of the dual-UR5 (a mapped
demonstration or a planned trajectory), optionally with the human's arms
(:class:`HumanFigure`, from the raw tracker poses the demonstration was mapped
from) and with the misalignment η of Eq. (8) of [1] along it
(:func:`score_motion`). Loaders:

- :func:`load_bag_motion`: a mapped or demonstration bag
  (``/demonstration/joint_states``); the raw tracker bag it names
  (custom data ``hdrrt_ros/raw_bag``) is found beside it (``../../raw/<trial>``)
  or given, and gives the stick figure;
- :func:`load_trajectories`: the planned trajectories that ``dual_arm_demo``
  saves (``trajectories.npz``);
- :func:`load_motions`: either, by what the path is.

η colours: :func:`eta_colours` maps η ∈ [0, 1] to green (0, along the human
synergies) → yellow (0.5) → red (1, against them or outside B(⁰S_G)).

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import math
from pathlib import Path
from typing import Sequence

import numpy as np

__all__ = ['Motion', 'HumanFigure', 'load_bag_motion', 'load_trajectories', 'load_motions',
           'score_motion', 'eta_colours', 'sample_at', 'ETA_ANCHORS', 'NAN_RGB']

DEMONSTRATION_TOPIC = '/demonstration/joint_states'
TRACKER_TOPICS = {f'{side}_{part}': f'/tracker/{side}_{part}'
                  for side in ('left', 'right') for part in ('elbow', 'wrist')}

#: η → colour anchors: (η, (r, g, b)) with channels 0–255, interpolated linearly.
ETA_ANCHORS = ((0.0, (26, 152, 80)), (0.5, (254, 224, 80)), (1.0, (215, 48, 39)))
#: Colour of a segment without η (zero length or unscored).
NAN_RGB = (150, 150, 150)


def eta_colours(eta: np.ndarray) -> np.ndarray:
    """Colours of misalignments η: green (0) → yellow (0.5) → red (1).

    Parameters
    ----------
    eta : array-like of shape (n,)
        η ∈ [0, 1] (clipped); NaN gets :data:`NAN_RGB`.

    Returns
    -------
    ndarray of shape (n, 3), dtype uint8
    """
    eta = np.asarray(eta, dtype=float).reshape(-1)
    x = np.array([a for a, _ in ETA_ANCHORS])
    rgb = np.array([c for _, c in ETA_ANCHORS], dtype=float)
    e = np.clip(np.nan_to_num(eta, nan=0.0), 0.0, 1.0)
    out = np.stack([np.interp(e, x, rgb[:, k]) for k in range(3)], axis=1)
    out[np.isnan(eta)] = NAN_RGB
    return np.rint(out).astype(np.uint8)


@dataclass(frozen=True)
class HumanFigure:
    """The human's arms as a stick figure (thorax frame, x forward, y left, z up).

    Attributes
    ----------
    points : ndarray of shape (p, 6, 3)
        Per sample: left shoulder, left elbow, left wrist, right shoulder,
        right elbow, right wrist [m].
    scale : float
        σ of the mapping (robot size over human size); the viewer draws the
        figure at this scale so that it compares with the robot.
    """

    points: np.ndarray
    scale: float = 1.0

    #: Index pairs of :attr:`points` drawn as bones.
    BONES = ((0, 3), (0, 1), (1, 2), (3, 4), (4, 5))


@dataclass(frozen=True)
class Motion:
    """A timed joint motion of the dual-UR5, optionally with the human's arms and η.

    Attributes
    ----------
    label : str
        Name shown in the viewer.
    times_s : ndarray of shape (p,)
        Sample times from the start [s], non-decreasing, times_s[0] = 0.
    positions : ndarray of shape (p, m)
        Joint positions [rad], columns named by ``joint_names``.
    joint_names : tuple of str
    human : HumanFigure or None
        The demonstrator's arms at the same times.
    eta : ndarray of shape (p − 1,) or None
        η of Eq. (8) of [1] of each segment (length-weighted over its δ_Q
        pieces; NaN for a zero-length segment), None when unscored.
    q_p : float
        Q_P of the whole path (NaN when unscored).
    source : str
        Where it came from (file and topic or case).
    """

    label: str
    times_s: np.ndarray
    positions: np.ndarray
    joint_names: tuple
    human: HumanFigure | None = None
    eta: np.ndarray | None = None
    q_p: float = math.nan
    source: str = ''

    @property
    def duration_s(self) -> float:
        """Time of the last sample [s]."""
        return float(self.times_s[-1])


def sample_at(times_s: np.ndarray, t: float) -> tuple[int, int, float]:
    """Return (i, j, w): time ``t`` lies between samples i and j at weight w ∈ [0, 1].

    Times before the first or after the last sample clamp to it.
    """
    n = len(times_s)
    if t <= times_s[0] or n == 1:
        return 0, 0, 0.0
    if t >= times_s[-1]:
        return n - 1, n - 1, 0.0
    j = int(np.searchsorted(times_s, t, side='right'))
    i = j - 1
    span = times_s[j] - times_s[i]
    return i, j, 0.0 if span <= 0 else float((t - times_s[i]) / span)


def _read_yaml(text: str) -> dict:
    import yaml
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError:
        return {}
    return data if isinstance(data, dict) else {}


def _raw_bag_for(bag: Path, custom: dict) -> Path | None:
    trial = custom.get('hdrrt_ros/raw_bag', '').strip()
    if not trial:
        return None
    candidate = bag.resolve().parent.parent / 'raw' / trial
    return candidate if (candidate / 'metadata.yaml').is_file() else None


def _human_from_raw(raw: Path, times_s: np.ndarray, scale: float,
                    segment: Sequence[int] | None) -> HumanFigure:
    """Tracker poses of ``raw`` at the motion's samples.

    A segment (first, last raw sample index, as ``segment_approach`` cut
    it) with as many samples as the motion is taken sample by sample (the
    cut bag's stamps start anew); otherwise the poses are interpolated at
    the (absolute) ``times_s``.
    """
    from ..io import bags
    custom = bags.read_custom_metadata(raw)
    calibration = _read_yaml(custom.get('hdrrt_ros/calibration', ''))
    points = np.zeros((len(times_s), 6, 3))
    for k, side in enumerate(('left', 'right')):
        shoulder = calibration.get(side, {}).get('shoulder', [0.0, 0.18 * (1 - 2 * k), 0.0])
        points[:, 3 * k] = np.asarray(shoulder, dtype=float)
        for m, part in enumerate(('elbow', 'wrist')):
            series = bags.read_poses(raw, TRACKER_TOPICS[f'{side}_{part}'])
            if segment is not None and segment[1] - segment[0] + 1 == len(times_s) \
                    and segment[1] < len(series.times_s):
                points[:, 3 * k + 1 + m] = series.positions[segment[0]:segment[1] + 1]
                continue
            for c in range(3):
                points[:, 3 * k + 1 + m, c] = np.interp(times_s, series.times_s,
                                                        series.positions[:, c])
    return HumanFigure(points, scale)


def load_bag_motion(path: str | Path, *, raw_bag: str | Path | None = None,
                    label: str | None = None) -> Motion:
    """Load a mapped or demonstration bag (``/demonstration/joint_states``) as a motion.

    Parameters
    ----------
    path : str or Path
        Bag directory.
    raw_bag : str or Path, optional
        Raw tracker bag of the same trial; by default the one the bag names
        (custom data ``hdrrt_ros/raw_bag``) in ``../../raw/``. Without one
        the motion has no human figure. A demonstration cut from its trial
        names its raw samples (``segment_samples`` of ``hdrrt_ros/source``);
        a whole mapped trial shares the raw bag's stamps.
    label : str, optional
        Name shown; the bag's directory name by default.
    """
    from ..io import bags
    path = Path(path)
    series = bags.read_joint_states(path, DEMONSTRATION_TOPIC)
    custom = bags.read_custom_metadata(path)
    report = _read_yaml(custom.get('hdrrt_ros/mapping_report', ''))
    scale = float(report.get('scale') or 1.0)
    raw = Path(raw_bag) if raw_bag is not None else _raw_bag_for(path, custom)
    segment = _read_yaml(custom.get('hdrrt_ros/source', '')).get('segment_samples')
    if not (isinstance(segment, list) and len(segment) == 2
            and all(isinstance(i, int) for i in segment)):
        segment = None
    human = _human_from_raw(raw, series.times_s, scale, segment) if raw is not None else None
    return Motion(label or path.name, series.times_s - series.times_s[0],
                  np.asarray(series.positions, dtype=float), tuple(series.names), human,
                  source=f'{path} {DEMONSTRATION_TOPIC}' + (f' + {raw}' if raw else ''))


def load_trajectories(path: str | Path) -> list[Motion]:
    """Load the planned trajectories ``dual_arm_demo`` saves (``trajectories.npz``).

    The file holds ``joint_names``, ``labels`` and per case i
    ``case{i}_times`` (p,) [s], ``case{i}_positions`` (p, 12) [rad] and
    ``case{i}_q_p`` (Q_P from the evaluator's service and topic); cases that
    failed have no arrays and are skipped.
    """
    path = Path(path)
    with np.load(path, allow_pickle=False) as data:
        names = tuple(str(n) for n in data['joint_names'])
        labels = [str(s) for s in data['labels']]
        out = []
        for i, label in enumerate(labels):
            if f'case{i}_positions' not in data:
                continue
            q_p = data[f'case{i}_q_p'] if f'case{i}_q_p' in data else np.array([math.nan])
            times = np.asarray(data[f'case{i}_times'], dtype=float)
            out.append(Motion(label, times - times[0],
                              np.asarray(data[f'case{i}_positions'], dtype=float), names,
                              q_p=float(q_p[0]), source=f'{path} case {i}'))
    return out


def load_motions(path: str | Path) -> list[Motion]:
    """Load a bag directory (:func:`load_bag_motion`) or a ``.npz`` (:func:`load_trajectories`)."""
    path = Path(path)
    if path.is_dir() or path.name == 'metadata.yaml':
        return [load_bag_motion(path if path.is_dir() else path.parent)]
    if path.suffix == '.npz':
        return load_trajectories(path)
    raise ValueError(f'{path}: expected a bag directory (with metadata.yaml) or a .npz of '
                     'planned trajectories (dual_arm_demo writes trajectories.npz)')


def score_motion(motion: Motion, cells, cell_joint_names: Sequence[str]) -> Motion:
    """Return ``motion`` with η of Eq. (8) of [1] per segment and Q_P (Eq. 13).

    Parameters
    ----------
    motion : Motion
        The motion to score (its joint path, not its timing).
    cells : SynergyCells
        First-order synergy cells (FOSBASIS of Alg. 2 of [1]).
    cell_joint_names : sequence of str
        The cells' joints in their column order; the motion's columns are
        matched by name.

    Returns
    -------
    Motion
        With ``eta`` (p − 1,) and ``q_p`` (Eq. 13, the evaluator's δ_Q); a
        motion of zero length keeps NaN.
    """
    from ..core.likeness import evaluate_likeness
    index = [list(motion.joint_names).index(n) for n in cell_joint_names]
    path = motion.positions[:, index]
    if len(path) < 2 or not np.any(np.diff(path, axis=0)):
        return replace(motion, eta=np.full(max(len(path) - 1, 0), np.nan))
    report = evaluate_likeness(path, cells)
    return replace(motion, eta=report.segment_misalignment, q_p=report.q_p)

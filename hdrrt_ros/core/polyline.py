"""Subdivision of straight segments: the one way every module resamples a path.

A straight segment a → b of length ℓ is cut into p = max(1, ⌈ℓ/δ⌉) pieces
of equal length ≤ δ, with the points a + (j/p)(b − a). The cost integral of
Eq. (1) of [1] and the validity checks (:mod:`hdrrt_ros.core.cost`), the
likeness integral of Eq. (13) (:mod:`hdrrt_ros.core.likeness`), the dense
re-check of timed paths (:mod:`hdrrt_ros.core.timing`) and the resampled
demonstrations (:mod:`hdrrt_ros.scenarios.loader`) all use these two
functions, so that they cut a path at the same points.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .errors import InvalidProblemError

__all__ = ['PathPieces', 'path_pieces', 'piece_counts', 'resample_polyline', 'subdivide']

#: Lengths within this relative margin of a multiple of δ get that many pieces, not one more.
_ROUNDING = 1e-9


def piece_counts(lengths: np.ndarray, step: float) -> np.ndarray:
    """Return p = max(1, ⌈ℓ/δ − 10⁻⁹⌉) for every segment length ℓ.

    Parameters
    ----------
    lengths : ndarray of shape (m,)
        Segment lengths ℓ [rad], ≥ 0.
    step : float
        Largest piece length δ [rad], > 0.

    Returns
    -------
    ndarray of shape (m,), intp
        Pieces per segment, ≥ 1 (a segment of length 0 is one piece).
    """
    return np.maximum(1, np.ceil(np.asarray(lengths) / step - _ROUNDING)).astype(np.intp)


def subdivide(q_from: np.ndarray, q_to: np.ndarray, pieces: np.ndarray, *,
              first: bool = True, last: bool = True
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the points q_from[i] + (j/p_i)(q_to[i] − q_from[i]) of every segment i.

    Parameters
    ----------
    q_from, q_to : ndarray of shape (m, n) or (m,)
        Segment ends (a 1-D array: m scalar segments, e.g. path coordinates).
    pieces : ndarray of shape (m,), int
        p_i ≥ 1 (:func:`piece_counts`).
    first, last : bool
        Whether j starts at 0 (the start point) and ends at p_i (the end
        point); both False gives the interior points only.

    Returns
    -------
    points : ndarray of shape (k, n) or (k,)
        Segment by segment, j increasing.
    owner : ndarray of shape (k,), intp
        The segment i of each point.
    fraction : ndarray of shape (k,)
        j / p_i of each point.
    """
    pieces = np.asarray(pieces, dtype=np.intp)
    j0 = 0 if first else 1
    counts = pieces + 1 - j0 - (0 if last else 1)
    ends = counts.cumsum()
    offsets = ends - counts
    owner = np.arange(pieces.size).repeat(counts)
    fraction = (np.arange(ends[-1] if ends.size else 0) - offsets[owner] + j0) / pieces[owner]
    q_from = np.asarray(q_from, dtype=float)
    delta = np.asarray(q_to, dtype=float) - q_from
    if q_from.ndim == 1:
        return q_from[owner] + fraction * delta[owner], owner, fraction
    return q_from[owner] + fraction[:, None] * delta[owner], owner, fraction


def resample_polyline(waypoints: np.ndarray, step: float) -> np.ndarray:
    """Resample a polyline so that consecutive samples are at most ``step`` apart.

    Every waypoint is kept (a segment's end is computed as a + 1·(b − a): b up
    to rounding); segment i gets :func:`piece_counts` pieces.

    Parameters
    ----------
    waypoints : ndarray of shape (p, n)
        The polyline's vertices [rad].
    step : float
        Largest distance between consecutive samples [rad], > 0.

    Returns
    -------
    ndarray of shape (k, n)
        The first waypoint, then the points j = 1 … p_i of every segment.
    """
    waypoints = np.asarray(waypoints, dtype=float)
    if len(waypoints) < 2:
        return waypoints.copy()
    a, b = waypoints[:-1], waypoints[1:]
    points, _, _ = subdivide(a, b, piece_counts(np.linalg.norm(b - a, axis=1), step),
                             first=False)
    return np.vstack([waypoints[:1], points])


class PathPieces(NamedTuple):
    """A checked joint path and the pieces of its moving segments (:func:`path_pieces`)."""

    delta: np.ndarray       #: (p − 1, n) segment vectors Δq_i [rad]
    seg_len: np.ndarray     #: (p − 1,) ‖Δq_i‖ [rad]
    length: float           #: L = Σ‖Δq_i‖ [rad], > 0
    moving: np.ndarray      #: indices of the segments with ‖Δq_i‖ > 0
    pieces: np.ndarray      #: pieces of each moving segment (1 each when step is None)


def path_pieces(path: np.ndarray, n_joints: int, step: float | None,
                index: str) -> PathPieces:
    """Check a path scored by a line integral along it and cut its segments at ``step``.

    The common start of Eq. (13) of [1] (Q_P) and of Q_L: a path of at least
    two finite waypoints of ``n_joints`` joints and non-zero length, its
    zero-length segments skipped, each moving segment cut into
    :func:`piece_counts` pieces (one piece each when ``step`` is None).

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints [rad].
    n_joints : int
        n, the joints the index was fitted on.
    step : float or None
        Largest piece δ_Q [rad], > 0, or None for the segments as they are.
    index : str
        Name of the index, for the zero-length message (``'Q_P'``).

    Raises
    ------
    InvalidProblemError
        Wrong shape, NaN/inf, a step that is not > 0, or zero length.
    """
    path = np.asarray(path, dtype=float)
    if path.ndim != 2 or path.shape[1] != n_joints or path.shape[0] < 2:
        raise InvalidProblemError(
            f'path has shape {path.shape}; expected (n_waypoints >= 2, {n_joints})')
    if not np.all(np.isfinite(path)):
        raise InvalidProblemError('path contains NaN or inf')
    if step is not None and not step > 0:
        raise InvalidProblemError(f'step={step!r}: expected > 0 rad or None')
    delta = np.diff(path, axis=0)
    seg_len = np.linalg.norm(delta, axis=1)
    length = float(seg_len.sum())
    if length == 0.0:
        raise InvalidProblemError(f'path has zero length: {index} is undefined')
    moving = np.flatnonzero(seg_len > 0.0)
    if step is None:
        pieces = np.ones(moving.size, dtype=np.intp)
    else:
        pieces = piece_counts(seg_len[moving], step)
    return PathPieces(delta, seg_len, length, moving, pieces)

"""The artificial path of case f) of Table III of [1]: q_start → q_m → q_goal, q_m ∉ B(⁰S_G).

A reference path that is valid but not human-like: two straight motions
through a via configuration q_m outside the box B(⁰S_G) of the zero-order
synergies of the free movements. The paper chose q_m "empirically"
(Sec. V-B of [1]); :func:`artificial_path` searches for one
deterministically.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
import time
from typing import Sequence, TYPE_CHECKING

import numpy as np

from ..core.cost import MotionCost
from ..core.errors import InvalidProblemError

if TYPE_CHECKING:   # pragma: no cover - annotations only
    from .planning import PlanningPipeline

__all__ = ['ArtificialPath', 'artificial_path']


@dataclass(frozen=True)
class ArtificialPath:
    """The path of case f) and how it was found.

    Attributes
    ----------
    q_m : ndarray of shape (n,) or None
        The via configuration [rad]; None when the search found none.
    path : ndarray of shape (3, n) or None
        q_start, q_m, q_goal.
    candidates : int
        Candidates examined (in search order) up to the one chosen.
    scale : float
        ‖q_m − (q_start + q_goal)/2‖ [rad].
    seconds : float
        Search time [s].
    """

    q_m: np.ndarray | None
    path: np.ndarray | None
    candidates: int
    scale: float
    seconds: float


def artificial_path(pipeline: 'PlanningPipeline', cost: MotionCost, q_start: np.ndarray,
                    q_goal: np.ndarray, *, seed: int = 0,
                    scales: Sequence[float] = (4.0, 3.0, 2.0, 1.0),
                    directions: int = 256) -> ArtificialPath:
    """Find q_m ∉ B(⁰S_G) with collision-free segments q_start → q_m → q_goal (case f).

    The paper selected q_m "empirically" (Sec. V-B of [1]), as a path away
    from where the free movements are. Here the search is deterministic and
    goes from far to near: for each radius s of ``scales`` in turn (largest
    first, so that q_m is as far from the box as the search allows and most
    of f lies outside B(⁰S_G)), ``directions``
    unit vectors d are drawn from ``np.random.default_rng(seed)`` (one batch
    per radius, in order) and the candidates q_m = (q_start + q_goal)/2 + s d
    are examined in that order. The first one that is within the joint
    limits, outside the box B(⁰S_G) of the cells' zero-order synergies of
    the free movements, collision-free, and whose two straight motions pass
    ``cost.motions`` (every point at the resolution δ checked and every piece
    between them certified by clearances) is chosen.

    Parameters
    ----------
    pipeline : PlanningPipeline
        With cells loaded (``cells_file``).
    cost : MotionCost
        Validity check of the motions (e.g. the benchmark's scoring cost).
    q_start, q_goal : ndarray of shape (n,)
        The task's start and goal [rad].
    seed, scales, directions
        The search order (defaults: seed 0; 4, 3, 2, 1 rad; 256 each).

    Raises
    ------
    InvalidProblemError
        If the pipeline has no cells (no box to leave).
    """
    if pipeline.cells is None:
        raise InvalidProblemError('the artificial path needs the free-movement cells '
                                  '(PlanningConfig.cells_file) for the box B(⁰S_G)')
    t0 = time.perf_counter()
    box = pipeline.cells.zero_order_
    cs = pipeline.configuration_space
    rng = np.random.default_rng(seed)
    mid = 0.5 * (q_start + q_goal)
    examined = 0
    for s in scales:
        d = rng.normal(size=(directions, mid.size))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        q_m = mid + s * d
        # cheap tests first, the motion checks only for what is left (order is kept)
        ok = cs.contains(q_m) & ~box.in_box(q_m)
        idx = np.flatnonzero(ok)
        idx = idx[pipeline.scene.query(q_m[idx]).valid]
        if idx.size:
            n = idx.size
            first = cost.motions(np.repeat(q_start[None], n, axis=0), q_m[idx]).valid
            idx = idx[first]
        if idx.size:
            second = cost.motions(q_m[idx], np.repeat(q_goal[None], idx.size, axis=0)).valid
            idx = idx[second]
        if idx.size:
            i = int(idx[0])
            chosen = q_m[i]
            return ArtificialPath(chosen, np.stack([q_start, chosen, q_goal]),
                                  examined + i + 1, float(s), time.perf_counter() - t0)
        examined += directions
    return ArtificialPath(None, None, examined, math.nan, time.perf_counter() - t0)

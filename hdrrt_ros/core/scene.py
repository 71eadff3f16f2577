"""Scene interface: validity and the workspace distances of Eqs. (5)–(6) of [1].

A scene answers, for a batch of configurations, whether each one is free of
collisions and the workspace distances the potential field needs:

* ``arms``: d(L_q, R_q), the minimum distance between the two arms (Eq. 5),
  or no column for a single-arm robot;
* ``obstacles``: d(A_q, O_j) for each arm A and obstacle O_j (Eq. 6).

Colliding pairs report distance 0 and the configuration is flagged invalid:
the field is only defined at free configurations. Batching is the point of the
interface: one call per batch keeps the per-configuration cost in C/C++ code
(analytic numpy here, pinocchio + coal for the dual-arm robot).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

__all__ = ['SceneQuery', 'SceneGradient', 'Scene']


@dataclass(frozen=True)
class SceneQuery:
    """Result of one batched scene query.

    Attributes
    ----------
    valid : ndarray of shape (m,), bool
        Collision-free (the scene's own notion, excluding joint limits).
    arms : ndarray of shape (m,) or None
        d(L_q, R_q) [m]; ``None`` when the robot has a single arm.
    obstacles : ndarray of shape (m, n_arms, n_obstacles)
        d(A_q, O_j) [m], 0 when in contact.
    clearance : ndarray of shape (m,) or None
        Minimum distance over every collision pair checked [m] (0 in
        contact); with the scene's ``displacement_bound`` it certifies whole
        motions (see :class:`~hdrrt_ros.core.cost.MotionCost`).
    group_clearance : ndarray of shape (m, n_groups) or None
        Minimum distance of each group of collision pairs [m] (0 in contact),
        for scenes that also offer ``motion_bounds`` (per-group bounds that
        certify motions more tightly than one ``displacement_bound``).
    """

    valid: np.ndarray
    arms: np.ndarray | None
    obstacles: np.ndarray
    clearance: np.ndarray | None = None
    group_clearance: np.ndarray | None = None


@dataclass(frozen=True)
class SceneGradient:
    """Gradients of the distances of a :class:`SceneQuery` at one configuration.

    A scene's optional batched ``gradients(q)`` returns the same arrays for a
    batch (m, n) with a leading batch axis; ``PotentialField.gradients`` uses
    it when the scene has it and stacks ``gradient`` one configuration at a
    time otherwise.

    Attributes
    ----------
    arms : ndarray of shape (n,) or None
        ∂d(L_q, R_q)/∂q.
    obstacles : ndarray of shape (n_arms, n_obstacles, n)
        ∂d(A_q, O_j)/∂q.
    """

    arms: np.ndarray | None
    obstacles: np.ndarray


@runtime_checkable
class Scene(Protocol):
    """What the potential field and the planners need from a scene."""

    n_joints: int
    n_arms: int
    n_obstacles: int
    has_arm_pair: bool
    #: Upper bound K [m/rad] of how fast any collision-pair distance (and any
    #: point of the robot's collision model) changes per unit of C-space
    #: motion, |Δd| ≤ K ‖Δq‖; for two arms moving together it bounds their
    #: relative motion. None if unknown.
    displacement_bound: float | None
    # Optional: ``query_cost_s``, a static hint of the typical time [s] one
    # configuration of a query takes (planners batch differently for expensive
    # scenes; results do not depend on it).
    # Optional: ``motion_bounds(delta)`` → (m, n_groups) bounds L_g(Δq) with
    # |d_g(q + sΔq) − d_g(q)| ≤ s L_g(Δq) for s ∈ [0, 1], one per column of
    # ``SceneQuery.group_clearance`` (see DualArmScene.motion_bounds).
    # Optional: ``gradients(q)`` → the SceneGradient of a batch q (m, n), with a
    # leading batch axis on ``arms`` (m, n) and ``obstacles`` (m, n_arms, n_obstacles, n)
    # (see PrimitiveScene.gradients).

    def query(self, q: np.ndarray) -> SceneQuery:
        """Check validity and compute distances for configurations of shape (m, n)."""

    def gradient(self, q: np.ndarray) -> SceneGradient:
        """Compute the distance gradients at one configuration of shape (n,)."""

"""Analytic scene of the conceptual example of [1] (Sec. IV-C, Figs. 4–5).

A two-link planar manipulator (links as capsules of radius ``link_radius``)
among circular obstacles. Distances are exact point–segment distances, the
gradients use the witness point on the link and its Jacobian,
∂d/∂q = nᵀ J_p(q), with n the unit normal from the obstacle centre to the
closest point p (the envelope theorem removes the motion of the witness
point along the link).
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..core.errors import InvalidParameterError
from ..core.scene import SceneGradient, SceneQuery

__all__ = ['PlanarArmScene']


def _perp(v: np.ndarray) -> np.ndarray:
    """Rotate planar vectors (…, 2) by +90°: ∂R(θ)p/∂θ = perp(p)."""
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


class PlanarArmScene:
    """Two-link planar arm among circles.

    Parameters
    ----------
    link_lengths : (float, float)
        l1, l2 [m].
    obstacles : sequence of (x, y, radius)
        Circular obstacles [m].
    base : (float, float)
        Position of the first joint [m].
    link_radius : float
        Half thickness of the links [m] (0 for ideal segments).
    """

    n_joints = 2
    n_arms = 1
    has_arm_pair = False

    def __init__(self, link_lengths: Sequence[float], obstacles: Sequence[Sequence[float]],
                 base: Sequence[float] = (0.0, 0.0), link_radius: float = 0.0) -> None:
        lengths = np.asarray(link_lengths, dtype=float)
        if lengths.shape != (2,) or np.any(lengths <= 0) or not np.all(np.isfinite(lengths)):
            raise InvalidParameterError(
                f'link_lengths={list(link_lengths)}: expected two positive lengths [m]')
        obs = np.asarray(obstacles, dtype=float).reshape(-1, 3) if len(obstacles) else \
            np.zeros((0, 3))
        if not np.all(np.isfinite(obs)) or np.any(obs[:, 2] <= 0):
            raise InvalidParameterError(
                'obstacles: expected rows (x, y, radius) with finite values and radius > 0')
        if not link_radius >= 0:
            raise InvalidParameterError(f'link_radius={link_radius!r}: expected >= 0 m')
        self.link_lengths = lengths
        self.obstacle_circles = obs
        self.base = np.asarray(base, dtype=float).reshape(2)
        self.link_radius = float(link_radius)
        self.n_obstacles = obs.shape[0]
        self._c_rel_base = (obs[:, 0] - self.base[0]) + 1j * (obs[:, 1] - self.base[1])
        self._inv_l1sq = 1.0 / lengths[0] ** 2
        self._inv_l2sq = 1.0 / lengths[1] ** 2
        self._reach_r = obs[:, 2] + float(link_radius)
        self._c_rel_base_col = self._c_rel_base[:, None]
        self._reach_r_col = self._reach_r[:, None]
        # a point of link 2 moves by ≤ (l1 + l2)|Δq1| + l2|Δq2| ≤ ‖(l1 + l2, l2)‖ ‖Δq‖
        self.displacement_bound = float(np.hypot(lengths.sum(), lengths[1]))

    def joint_positions(self, q: np.ndarray) -> np.ndarray:
        """Return base, elbow and tip positions, shape (m, 3, 2), for q of shape (m, 2)."""
        q = np.atleast_2d(q)
        a1 = q[:, 0]
        a2 = q[:, 0] + q[:, 1]
        p0 = np.broadcast_to(self.base, (q.shape[0], 2))
        p1 = p0 + self.link_lengths[0] * np.column_stack([np.cos(a1), np.sin(a1)])
        p2 = p1 + self.link_lengths[1] * np.column_stack([np.cos(a2), np.sin(a2)])
        return np.stack([p0, p1, p2], axis=1)

    def _witnesses(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Witness vectors p − c, shape (n_obs, m), of each link's closest point p to each centre.

        Planar points are complex numbers: a link of length l at absolute
        angle θ is l·e^{iθ}. The batches are small, so fewer numpy calls
        matter more than array sizes; obstacles along the first axis make the
        minimum over obstacles a reduction over contiguous rows.
        """
        l1, l2 = self.link_lengths
        z1 = l1 * np.exp(1j * q[:, 0])                      # base → elbow, (m,)
        z2 = z1 * (l2 / l1) * np.exp(1j * q[:, 1])          # elbow → tip
        rel0 = self._c_rel_base_col                         # c − base, (o, 1)
        # link 1: t = clip(Re((c − a) conj(D)) / |D|², 0, 1), e = a + tD − c
        t1 = np.minimum(np.maximum((rel0 * z1.conj()).real * self._inv_l1sq, 0.0), 1.0)
        e1 = t1 * z1 - rel0
        rel1 = rel0 - z1                                    # c − elbow, (o, m)
        t2 = np.minimum(np.maximum((rel1 * z2.conj()).real * self._inv_l2sq, 0.0), 1.0)
        e2 = t2 * z2 - rel1
        return e1, e2

    def _link_distances(self, q: np.ndarray):
        """Distances (m, n_obs) of each link to each obstacle and the witness vectors."""
        e1, e2 = (e.T for e in self._witnesses(q))
        return np.abs(e1) - self._reach_r, np.abs(e2) - self._reach_r, (e1, e2)

    def query(self, q: np.ndarray) -> SceneQuery:
        """Check validity and compute arm–obstacle distances for configurations (m, 2)."""
        if type(q) is not np.ndarray or q.ndim != 2 or q.dtype != np.float64:
            q = np.atleast_2d(np.asarray(q, dtype=float))
        if self.n_obstacles == 0:
            m = q.shape[0]
            return SceneQuery(np.ones(m, bool), None, np.zeros((m, 1, 0)), np.full(m, np.inf))
        e1, e2 = self._witnesses(q)
        # min over the links of |p − c| − (r_j + link radius), 0 in contact: (o, m)
        per_obstacle = np.maximum(np.minimum(np.abs(e1), np.abs(e2)) - self._reach_r_col, 0.0)
        clearance = per_obstacle.min(axis=0)
        return SceneQuery(clearance > 0.0, None, per_obstacle.T[:, None, :], clearance)

    def gradient(self, q: np.ndarray) -> SceneGradient:
        """∂d(arm, O_j)/∂q at one configuration, shape (1, n_obs, 2)."""
        q = np.asarray(q, dtype=float).reshape(1, 2)
        grad = np.zeros((1, self.n_obstacles, 2))
        if self.n_obstacles == 0:
            return SceneGradient(None, grad)
        dist1, dist2, (e1, e2) = self._link_distances(q)
        pts = self.joint_positions(q)[0]                    # base, elbow, tip
        centres = self.obstacle_circles[:, :2]
        for j in range(self.n_obstacles):
            on_second = dist2[0, j] < dist1[0, j]
            e = e2[0, j] if on_second else e1[0, j]
            diff = np.array([e.real, e.imag])               # p − c
            norm = np.linalg.norm(diff)
            if norm == 0.0:
                continue
            n = diff / norm
            p = centres[j] + diff
            # ∂p/∂q1 = perp(p − p0); ∂p/∂q2 = perp(p − p1) on link 2, 0 on link 1
            jac = np.zeros((2, 2))
            jac[:, 0] = _perp(p - pts[0])
            if on_second:
                jac[:, 1] = _perp(p - pts[1])
            grad[0, j] = n @ jac
        return SceneGradient(None, grad)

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

from .errors import InvalidParameterError
from .scene import SceneGradient, SceneQuery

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

    def joint_positions(self, q: np.ndarray) -> np.ndarray:
        """Return base, elbow and tip positions, shape (m, 3, 2), for q of shape (m, 2)."""
        q = np.atleast_2d(q)
        a1 = q[:, 0]
        a2 = q[:, 0] + q[:, 1]
        p0 = np.broadcast_to(self.base, (q.shape[0], 2))
        p1 = p0 + self.link_lengths[0] * np.column_stack([np.cos(a1), np.sin(a1)])
        p2 = p1 + self.link_lengths[1] * np.column_stack([np.cos(a2), np.sin(a2)])
        return np.stack([p0, p1, p2], axis=1)

    def _link_distances(self, q: np.ndarray):
        """Distances (m, 2 links, n_obs) and the closest points on the links.

        Written per coordinate on (m, n_obs) arrays: the batches are small,
        and numpy's per-call overhead dominates stacked (…, 2) arrays.
        """
        l1, l2 = self.link_lengths
        a1 = q[:, 0:1]
        a12 = a1 + q[:, 1:2]
        bx, by = self.base
        p1x = bx + l1 * np.cos(a1)
        p1y = by + l1 * np.sin(a1)
        d2x = l2 * np.cos(a12)
        d2y = l2 * np.sin(a12)
        cx = self.obstacle_circles[:, 0]
        cy = self.obstacle_circles[:, 1]
        r = self.obstacle_circles[:, 2] + self.link_radius
        # link 1 from the base: t = clip(((c − a)·D) / |D|², 0, 1)
        d1x, d1y = p1x - bx, p1y - by
        t1 = np.clip(((cx - bx) * d1x + (cy - by) * d1y) / (l1 * l1), 0.0, 1.0)
        e1x, e1y = bx + t1 * d1x - cx, by + t1 * d1y - cy
        t2 = np.clip(((cx - p1x) * d2x + (cy - p1y) * d2y) / (l2 * l2), 0.0, 1.0)
        e2x, e2y = p1x + t2 * d2x - cx, p1y + t2 * d2y - cy
        dist1 = np.sqrt(e1x * e1x + e1y * e1y) - r
        dist2 = np.sqrt(e2x * e2x + e2y * e2y) - r
        return dist1, dist2, (e1x, e1y, e2x, e2y)

    def query(self, q: np.ndarray) -> SceneQuery:
        """Check validity and compute arm–obstacle distances for configurations (m, 2)."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        if self.n_obstacles == 0:
            return SceneQuery(np.ones(q.shape[0], bool), None, np.zeros((q.shape[0], 1, 0)))
        dist1, dist2, _ = self._link_distances(q)
        per_obstacle = np.minimum(dist1, dist2)             # (m, o): min over links
        valid = per_obstacle.min(axis=1) > 0.0
        return SceneQuery(valid, None, np.maximum(per_obstacle, 0.0)[:, None, :])

    def gradient(self, q: np.ndarray) -> SceneGradient:
        """∂d(arm, O_j)/∂q at one configuration, shape (1, n_obs, 2)."""
        q = np.asarray(q, dtype=float).reshape(1, 2)
        grad = np.zeros((1, self.n_obstacles, 2))
        if self.n_obstacles == 0:
            return SceneGradient(None, grad)
        dist1, dist2, (e1x, e1y, e2x, e2y) = self._link_distances(q)
        pts = self.joint_positions(q)[0]                    # base, elbow, tip
        centres = self.obstacle_circles[:, :2]
        for j in range(self.n_obstacles):
            on_second = dist2[0, j] < dist1[0, j]
            diff = (np.array([e2x[0, j], e2y[0, j]]) if on_second
                    else np.array([e1x[0, j], e1y[0, j]]))  # p − c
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

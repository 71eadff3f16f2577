"""Potential field V(q) over the configuration space, Eqs. (2)–(6) of [1].

.. math::

    V(q) = V_{goal}(q) + V_{paths}(q) + V_{arms}(q) + V_{obs}(q)

The goal and demonstration terms are attractive (they vanish at q_goal and on
the demonstrations), the arm–arm and arm–obstacle terms are repulsive. All
distances in C are in rad, workspace distances in m.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .errors import InvalidProblemError
from .params import ParamsBase, param
from .scene import Scene, SceneQuery

__all__ = ['PotentialFieldParams', 'PotentialField', 'FieldEvaluation',
           'polyline_distances']


@dataclass(frozen=True)
class PotentialFieldParams(ParamsBase):
    """Strength λ and diffusion σ of each field term; defaults of Sec. IV-B of [1]."""

    goal_strength: float = param(0.1, 0.0, 1e6, 'λ_goal of Eq. (3)')
    goal_diffusion: float = param(0.1, 0.0, 1e6, 'σ_goal of Eq. (3) [1/rad²]')
    path_strength: float = param(0.1, 0.0, 1e6, 'λ_i of Eq. (4), same for every path')
    path_diffusion: float = param(7.0, 0.0, 1e6, 'σ_i of Eq. (4) [1/rad²]')
    arms_strength: float = param(0.3, 0.0, 1e6, 'λ_arms of Eq. (5)')
    arms_diffusion: float = param(10.0, 0.0, 1e6, 'σ_arms of Eq. (5) [1/m²]')
    obstacle_strength: float = param(0.3, 0.0, 1e6, 'λ_j of Eq. (6), same for every obstacle')
    obstacle_diffusion: float = param(10.0, 0.0, 1e6, 'σ_j of Eq. (6) [1/m²]')


@dataclass(frozen=True)
class FieldEvaluation:
    """V at a batch of configurations together with their validity.

    Attributes
    ----------
    value : ndarray of shape (m,)
        V(q) of Eq. (2), with colliding pairs taken at distance 0.
    valid : ndarray of shape (m,), bool
        Whether each configuration is collision-free (scene only).
    """

    value: np.ndarray
    valid: np.ndarray


def _check_demonstrations(demonstrations: Sequence[np.ndarray], n: int) -> list[np.ndarray]:
    paths = []
    for i, demo in enumerate(demonstrations):
        try:
            p = np.asarray(demo, dtype=float)
        except (TypeError, ValueError) as err:
            raise InvalidProblemError(f'demonstration {i}: not numeric ({err})') from err
        if p.ndim != 2 or p.shape[1] != n:
            raise InvalidProblemError(
                f'demonstration {i} has shape {p.shape}; expected (n_samples, {n})')
        if p.shape[0] < 1:
            raise InvalidProblemError(f'demonstration {i} has no samples')
        if not np.all(np.isfinite(p)):
            rows = np.flatnonzero(~np.all(np.isfinite(p), axis=1))
            raise InvalidProblemError(
                f'demonstration {i} has non-finite values in samples {rows[:5].tolist()}')
        paths.append(p)
    return paths


def polyline_distances(q: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray,
                       owner: np.ndarray, n_paths: int,
                       return_closest: bool = False):
    """Minimum Euclidean distance d(q, P_i) from configurations to polylines.

    Point–segment distance with clamped projection, vectorised over every
    segment of every path with matrix products (Eq. (4) of [1]).

    Parameters
    ----------
    q : ndarray of shape (m, n)
        Configurations.
    seg_a, seg_b : ndarray of shape (s, n)
        Segment end points of all paths, concatenated.
    owner : ndarray of shape (s,), int
        Index of the path each segment belongs to (sorted, contiguous).
    n_paths : int
        Number of paths |P|.
    return_closest : bool
        Also return the closest point on each path, shape (m, n_paths, n).

    Returns
    -------
    d : ndarray of shape (m, n_paths)
        Distances [rad].
    """
    d_vec = seg_b - seg_a                                  # (s, n)
    dd = np.einsum('ij,ij->i', d_vec, d_vec)               # |D|²
    safe_dd = np.where(dd > 0.0, dd, 1.0)
    qa = q @ d_vec.T - np.einsum('ij,ij->i', seg_a, d_vec)  # (q − a)·D
    t = np.clip(qa / safe_dd, 0.0, 1.0) * (dd > 0.0)
    # |q − a − tD|² = |q|² − 2 q·a + |a|² − 2t (q − a)·D + t²|D|²
    qq = np.einsum('ij,ij->i', q, q)[:, None]
    sq = qq - 2.0 * (q @ seg_a.T) + np.einsum('ij,ij->i', seg_a, seg_a) \
        - 2.0 * t * qa + t * t * dd
    np.maximum(sq, 0.0, out=sq)
    starts = np.flatnonzero(np.r_[True, owner[1:] != owner[:-1]])
    best = np.minimum.reduceat(sq, starts, axis=1)         # (m, n_paths)
    d = np.sqrt(best)
    if not return_closest:
        return d
    closest = np.empty((q.shape[0], n_paths, q.shape[1]))
    for i, s0 in enumerate(starts):
        s1 = starts[i + 1] if i + 1 < len(starts) else sq.shape[1]
        j = s0 + np.argmin(sq[:, s0:s1], axis=1)
        closest[:, i, :] = seg_a[j] + t[np.arange(q.shape[0]), j][:, None] * d_vec[j]
    return d, closest


class PotentialField:
    """V(q) of Eq. (2) of [1] and its gradient.

    Parameters
    ----------
    demonstrations : sequence of ndarray of shape (n_samples, n)
        Demonstration paths P_i in C [rad]; consecutive samples are joined by
        straight segments. A single-sample path acts as an attractive point.
    q_goal : ndarray of shape (n,)
        Goal configuration (attractor of Eq. 3).
    scene : Scene
        Provides the workspace distances of Eqs. (5)–(6).
    params : PotentialFieldParams, optional
        λ/σ of each term.
    """

    def __init__(self, demonstrations: Sequence[np.ndarray], q_goal: np.ndarray,
                 scene: Scene, params: PotentialFieldParams | None = None) -> None:
        self.params = params or PotentialFieldParams()
        self.scene = scene
        n = scene.n_joints
        self.q_goal = np.asarray(q_goal, dtype=float).reshape(-1)
        if self.q_goal.size != n or not np.all(np.isfinite(self.q_goal)):
            raise InvalidProblemError(
                f'q_goal {self.q_goal.tolist()}: expected {n} finite values')
        paths = _check_demonstrations(demonstrations, n)
        self.demonstrations = tuple(paths)
        seg_a, seg_b, owner = [], [], []
        for i, p in enumerate(paths):
            a = p[:-1] if len(p) > 1 else p
            b = p[1:] if len(p) > 1 else p
            seg_a.append(a)
            seg_b.append(b)
            owner.append(np.full(len(a), i))
        if paths:
            self._seg_a = np.concatenate(seg_a)
            self._seg_b = np.concatenate(seg_b)
            self._owner = np.concatenate(owner)
        self.n_paths = len(paths)

    # -- the four terms -------------------------------------------------------
    def _goal_and_paths(self, q: np.ndarray) -> np.ndarray:
        p = self.params
        diff = q - self.q_goal
        # V_goal = λ_goal (1 − exp(−σ_goal ‖q − q_goal‖²)), Eq. (3)
        v = p.goal_strength * (1.0 - np.exp(-p.goal_diffusion * np.einsum('ij,ij->i', diff, diff)))
        if self.n_paths:
            d = polyline_distances(q, self._seg_a, self._seg_b, self._owner, self.n_paths)
            # V_paths = Σ_i λ_i/|P| (1 − exp(−σ_i d(q, P_i)²)), Eq. (4)
            v = v + (p.path_strength / self.n_paths) * np.sum(
                1.0 - np.exp(-p.path_diffusion * d * d), axis=1)
        return v

    def _repulsive(self, sq: SceneQuery) -> np.ndarray:
        p = self.params
        m = sq.valid.shape[0]
        v = np.zeros(m)
        if sq.arms is not None:
            # V_arms = λ_arms exp(−σ_arms d(L_q, R_q)²), Eq. (5)
            v += p.arms_strength * np.exp(-p.arms_diffusion * sq.arms * sq.arms)
        n_obs = sq.obstacles.shape[2]
        if n_obs:
            # V_obs = Σ_j λ_j/|O| Σ_{arms} exp(−σ_j d(A_q, O_j)²), Eq. (6)
            v += (p.obstacle_strength / n_obs) * np.sum(
                np.exp(-p.obstacle_diffusion * sq.obstacles ** 2), axis=(1, 2))
        return v

    def evaluate(self, q: np.ndarray) -> FieldEvaluation:
        """V and validity for a batch of configurations (m, n), one scene query."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        sq = self.scene.query(q)
        return FieldEvaluation(self._goal_and_paths(q) + self._repulsive(sq), sq.valid)

    def value(self, q: np.ndarray) -> np.ndarray | float:
        """V(q) for one configuration (n,) → float, or a batch (m, n) → (m,)."""
        q = np.asarray(q, dtype=float)
        v = self.evaluate(q).value
        return float(v[0]) if q.ndim == 1 else v

    def gradient(self, q: np.ndarray) -> np.ndarray:
        """∇V(q) at one configuration, shape (n,).

        Analytic for every term: the goal and path terms differentiate Eqs.
        (3)–(4) with the closest point on each polyline held fixed (the
        distance is differentiable wherever the closest segment is unique);
        the repulsive terms use the scene's distance gradients,
        ∂/∂q λ e^{−σ d²} = −2 λ σ d e^{−σ d²} ∂d/∂q.
        """
        p = self.params
        q = np.asarray(q, dtype=float).reshape(-1)
        diff = q - self.q_goal
        g = 2.0 * p.goal_strength * p.goal_diffusion * np.exp(
            -p.goal_diffusion * diff @ diff) * diff
        if self.n_paths:
            d, closest = polyline_distances(q[None], self._seg_a, self._seg_b, self._owner,
                                            self.n_paths, return_closest=True)
            w = np.exp(-p.path_diffusion * d[0] ** 2)              # (n_paths,)
            g += (2.0 * p.path_strength * p.path_diffusion / self.n_paths) * (
                w[:, None] * (q - closest[0])).sum(axis=0)
        sq = self.scene.query(q[None])
        sg = self.scene.gradient(q)
        if sq.arms is not None and sg.arms is not None:
            d = sq.arms[0]
            g += -2.0 * p.arms_strength * p.arms_diffusion * d * np.exp(
                -p.arms_diffusion * d * d) * sg.arms
        n_obs = sq.obstacles.shape[2]
        if n_obs:
            d = sq.obstacles[0]                                      # (n_arms, n_obs)
            coef = -2.0 * (p.obstacle_strength / n_obs) * p.obstacle_diffusion * d * np.exp(
                -p.obstacle_diffusion * d * d)
            g += np.einsum('ao,aon->n', coef, sg.obstacles)
        return g

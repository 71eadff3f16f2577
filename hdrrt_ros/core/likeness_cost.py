r"""A likeness term for the motion cost of Eq. (1) of [1], and a smoothing stage for Q_L.

The paper's future work: use the operator's first-order behaviour *inside*
the planner, not only to score its output. This module turns the local index
Q_L (:mod:`hdrrt_ros.core.likeness_model`) into a cost that HD-RRT* can
minimise, and into an objective a path optimiser can climb.

Smooth per-sample score
-----------------------
Q_L scores each piece of a path by a rank: the conformal p-values p^x
(where), p^d (which way), p^θ (how it bends) are step functions of the
nearest-reference distance r, the direction density D and the turning angle
θ, and so is the final rank s of Fisher's T. :class:`SmoothLikeness` replaces
every empirical distribution F of the model by its piecewise-linear
interpolation F̃ through ``knots`` quantiles (exact at the knots, so
|F̃ − F| is at most the mass between two knots), which makes the same
quantity continuous and differentiable almost everywhere:

.. math::

    \tilde p^x = \frac{1 + N(1 − \tilde F_r(r))}{N + 1},\quad
    \tilde p^d = \frac{1 + N \tilde F_D(D)}{N + 1},\quad
    \tilde p^θ = \text{two-sided } \tilde F_θ(θ) \text{ recalibrated as } p^θ,

.. math::

    \tilde T = −2 \log(\tilde p^x \tilde p^d \tilde p^θ), \qquad
    \tilde s = \frac{1 + N(1 − \tilde F_T(\tilde T))}{N + 1}

with r = ‖x − r_{(1)}‖ and D = Σ_j k_j e^{κ(d̂·t_j − 1)} / Σ_j k_j over the
K nearest references (k_j = e^{−‖x − r_j‖² / 2h²}) exactly as in the model.
The gradients ∂s̃/∂x, ∂s̃/∂d, ∂s̃/∂θ follow by the chain rule
(:meth:`SmoothLikeness.score`): ∂r/∂x = (x − r_{(1)})/r,
∂k_j/∂x = −k_j (x − r_j)/h², ∂D/∂x = Σ_j ∂k_j/∂x (e_j − D) / Σ_j k_j,
∂D/∂d = κ (I − d̂d̂ᵀ) Σ_j k_j e_j t_j / (‖d‖ Σ_j k_j).

The likeness term of Eq. (1)
----------------------------
The motion cost of Eq. (1) of [1] gains a fourth term, the length of the
motion weighted by how atypical of the operator it is:

.. math::

    c(q_i, q_f) = ω_P c_P + ω_I c_I + ω_D c_D + ω_L \underbrace{∫_{q_i}^{q_f}
        \big(1 − \tilde s(q, d, ·)\big)\,dσ}_{c_L}

integrated by the midpoint rule on pieces of at most δ_L (``resolution`` of
:class:`LikenessTerm`, 0.5 rad), d = q_f − q_i. A straight motion has no
turning angle of its own (θ = 0 inside, a corner at its ends that depends on
the neighbouring motions), so c_L leaves it out: p̃^θ = ½, as Q_L does where
θ is undefined. c_L is computed only for motions whose points are valid (the
others are never used). The planner's tree may use a cheaper s̃ (approximate
neighbour queries, fewer neighbours: :class:`SmoothLikeness`); it is a
search bias, and every score of a result is the exact Q_L. Along a path
c_L = L − Σ w_i s̃_i ≈ L (1 − Q_L) without the turning term. c_L ≥ 0, so the
admissible bounds of HD-RRT* (ω_P‖·‖, ω_D|ΔV|) stay admissible; c_L depends
on the direction (p^d), so a motion and its reverse differ and the rewiring
uses the reversed cost (:attr:`~hdrrt_ros.core.cost.MotionBatch.cost_reverse`).
The weight follows the paper's rule for ω_Γ: ω_L = λ_L / c_L(q_start, q_goal)
with λ_L the ``likeness_weight`` of HD-RRT* (0: Eq. (1) as in [1], the
default; the planner is then unchanged).

The smoothing stage
-------------------
A planner's path is a polyline: between its corners θ = 0, below almost
every angle of the operator (p^θ small), so a raw tree path scores low
whatever the region it runs through. :func:`smooth_for_likeness` resamples
the path at the turning scale ℓ and climbs

.. math::

    J = \tilde Q − μ \frac{L − L_0}{L_0}, \qquad
    \tilde Q = \frac{\sum_k w_k \tilde s_k}{\sum_k w_k}

over its interior vertices x_k (direction x_{k+1} − x_{k−1}, turning angle
∠(x_k − x_{k−1}, x_{k+1} − x_k), weight the mean length of the two
segments; L₀ the input's length, μ = ``length_penalty``, which keeps the path
from detours toward the operator's motion). A step moves the path by
B Bᵀ ∇J, B the cubic B-splines over its arc length with knots
``basis_spacing`` apart, tapered to 0 at both ends: a smooth deformation,
so the path bends coherently as the operator does (with every vertex free
the optimiser raises Q_L by zig-zagging at scale ℓ instead:
docs/likeness_planning.md). The largest vertex move of a step grows by 1.5
on success and halves on failure; a tiny seeded perturbation (``jitter``)
starts it off the straight segments, where θ = 0 has no gradient. The end
points are fixed, every vertex is clipped to the joint limits (the box is
convex: so is every segment), and a step is kept only where the motions it
changes are certified collision-free by the caller's validity check
(vertices whose motions fail are put back, which restores motions known to
be valid). The path is re-spaced by arc length every ``respace_every``
accepted steps (re-checked likewise). The path of the best *exact* Q_L
(:func:`~hdrrt_ros.core.likeness_model.local_likeness`) is returned, never
one worse than the input.

The model used here is the planner's: it must be fitted on other free
movements than the model that scores the result (the bench's held-out split,
``docs/likeness_planning.md``), or the cost grades its own exam.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import math
import time
from typing import Callable

import numpy as np

from .errors import InvalidProblemError
from .likeness_model import LocalLikenessModel, local_likeness
from .params import ParamsBase, param
from .polyline import resample_polyline

__all__ = ['LikenessTerm', 'SmoothLikeness', 'LikenessSmoothingParams', 'SmoothingResult',
           'smooth_for_likeness', 'vertex_samples']

_LOG = logging.getLogger(__name__)


class _PiecewiseCdf:
    """F̃: the piecewise-linear interpolation of an empirical CDF through quantile knots.

    F̃(x) = share of the sample ≤ x at each knot (exact there), linear between
    knots, 0 below the first and 1 above the last; its slope is returned with it.
    """

    def __init__(self, sample: np.ndarray, knots: int) -> None:
        s = np.sort(np.asarray(sample, dtype=float))
        s = s[np.isfinite(s)]
        if s.size < 2:
            raise InvalidProblemError(f'a likeness distribution of {s.size} values; '
                                      'expected at least 2')
        x = np.unique(np.quantile(s, np.linspace(0.0, 1.0, knots)))
        # share of the sample ≤ x_k, exact at every knot
        f = np.searchsorted(s, x, side='right') / s.size
        self.x, self.f, self.n = x, f, s.size
        dx = np.diff(x)
        self._slope = np.diff(f) / dx

    def __call__(self, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        v = np.asarray(v, dtype=float)
        f = np.interp(v, self.x, self.f, left=0.0, right=1.0)
        k = np.clip(np.searchsorted(self.x, v, side='right') - 1, 0, self._slope.size - 1)
        inside = (v > self.x[0]) & (v < self.x[-1])
        slope = np.where(inside, self._slope[k], 0.0)
        return f, slope


def _p_large(cdf: _PiecewiseCdf, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """p̃ = (1 + N(1 − F̃(v))) / (N + 1) ('large is typical') and ∂p̃/∂v."""
    f, df = cdf(v)
    n = cdf.n
    return (1.0 + n * (1.0 - f)) / (n + 1.0), -n * df / (n + 1.0)


def _p_small(cdf: _PiecewiseCdf, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """p̃ = (1 + N F̃(v)) / (N + 1) ('small is typical') and ∂p̃/∂v."""
    f, df = cdf(v)
    n = cdf.n
    return (1.0 + n * f) / (n + 1.0), n * df / (n + 1.0)


class SmoothLikeness:
    """s̃: the per-sample score of Q_L made piecewise linear in its ranks (module docstring).

    Parameters
    ----------
    model : LocalLikenessModel
        A fitted model (the planner's split), one turning scale (L_θ = 1).
    knots : int
        Quantile knots of each interpolated distribution.
    neighbour_eps : float
        Approximation of the neighbour query (``cKDTree.query(eps=…)``: each
        neighbour within (1 + eps) of the true one); 0 = exact, as Q_L. The
        likeness term of the tree uses an approximate query (a search bias,
        cheaper by about 3× in 12-D); the smoothing stage and every score are exact.
    neighbours : int, optional
        K of the direction density D (default: the model's); the tree's term
        uses fewer (the kernel weights of the K nearest differ little at the
        model's bandwidth, and the query and D cost grow with K).

    Raises
    ------
    InvalidProblemError
        The model has L_θ > 1 turning scales (not supported here).
    """

    def __init__(self, model: LocalLikenessModel, *, knots: int = 257,
                 neighbour_eps: float = 0.0, neighbours: int | None = None) -> None:
        model._check_fitted()
        if len(model.turning_scales) != 1:
            raise InvalidProblemError(
                f'SmoothLikeness: the model has {len(model.turning_scales)} turning scales; '
                'the likeness cost supports one (turning_octaves = 1)')
        if knots < 2:
            raise InvalidProblemError(f'knots={knots}: expected >= 2')
        if not (math.isfinite(neighbour_eps) and neighbour_eps >= 0):
            raise InvalidProblemError(f'neighbour_eps={neighbour_eps!r}: expected >= 0')
        self.neighbour_eps = float(neighbour_eps)
        self.model = model
        self.turning_scale = model.turning_scales[0]
        self._r = _PiecewiseCdf(model.heldout_distance_, knots)
        self._d = _PiecewiseCdf(model.heldout_direction_, knots)
        self._t = _PiecewiseCdf(model.heldout_statistic_, knots)
        self._theta = _PiecewiseCdf(model.turning_[:, 0], knots)
        self._theta_t = _PiecewiseCdf(model._turning_statistic, knots)
        if neighbours is not None and neighbours < 1:
            raise InvalidProblemError(f'neighbours={neighbours}: expected >= 1')
        self._k = min(neighbours or model.params.neighbours, model.points_.shape[0])

    @property
    def n_joints(self) -> int:
        """Return n, the dimension of the configurations."""
        return self.model.n_joints

    def _p_turning(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """p̃^θ and ∂p̃^θ/∂θ; ½ and 0 where θ is NaN (no angle)."""
        p = np.full(theta.shape, 0.5)
        dp = np.zeros(theta.shape)
        ok = np.isfinite(theta)
        if not ok.any():
            return p, dp
        f, df = self._theta(theta[ok])
        n = self._theta.n
        lo, dlo = (1.0 + n * f) / (n + 1.0), n * df / (n + 1.0)
        hi, dhi = (1.0 + n * (1.0 - f)) / (n + 1.0), -n * df / (n + 1.0)
        # two-sided: min(1, 2 min(F⁻, F⁺))
        use_lo = lo <= hi
        two = 2.0 * np.where(use_lo, lo, hi)
        dtwo = 2.0 * np.where(use_lo, dlo, dhi)
        dtwo = np.where(two < 1.0, dtwo, 0.0)
        two = np.minimum(two, 1.0)
        # recalibrated as the model does: p^θ = share of references with T_θ ≥ −2 log p₂
        t_theta = -2.0 * np.log(two)
        pt, dpt = _p_large(self._theta_t, t_theta)
        p[ok] = pt
        dp[ok] = dpt * (-2.0 / two) * dtwo
        return p, dp

    def score(self, points: np.ndarray, directions: np.ndarray,
              turning: np.ndarray | None = None, *, gradient: bool = False):
        """Return s̃ at configurations x moving along d, bending by θ; optionally its gradient.

        Parameters
        ----------
        points : ndarray of shape (M, n)
            Configurations x [rad].
        directions : ndarray of shape (M, n)
            Directions d of motion (any length > 0; 0 scores as the model does).
        turning : ndarray of shape (M,), optional
            Turning angles θ at the model's scale ℓ [rad]; None or NaN: no
            angle (p̃^θ = ½).
        gradient : bool
            Also return ∂s̃/∂x (M, n), ∂s̃/∂d (M, n) and ∂s̃/∂θ (M,).

        Returns
        -------
        s : ndarray of shape (M,)
            s̃ ∈ (0, 1].
        (ds_dx, ds_dd, ds_dtheta) : tuple of ndarrays, only with ``gradient``
        """
        m = self.model
        x = np.atleast_2d(np.asarray(points, dtype=float))
        d = np.atleast_2d(np.asarray(directions, dtype=float))
        if x.shape != d.shape or x.shape[1] != m.n_joints:
            raise InvalidProblemError(f'points {x.shape} and directions {d.shape}: expected '
                                      f'equal shapes (M, {m.n_joints})')
        theta = (np.full(x.shape[0], np.nan) if turning is None
                 else np.asarray(turning, dtype=float).reshape(-1))
        if theta.shape != (x.shape[0],):
            raise InvalidProblemError(f'turning of shape {theta.shape}; expected '
                                      f'({x.shape[0]},)')
        dist, idx = self._query(x)
        return self._terms(x, d, theta, dist, idx, gradient)

    def _query(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        k = self._k
        dist, idx = self.model._tree.query(x, k=k, eps=self.neighbour_eps)
        return dist.reshape(-1, k), idx.reshape(-1, k)

    def score_pair(self, points: np.ndarray, directions: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
        """Return s̃ along d and along −d (no turning angle), with one neighbour query."""
        x = np.atleast_2d(np.asarray(points, dtype=float))
        d = np.atleast_2d(np.asarray(directions, dtype=float))
        dist, idx = self._query(x)
        m = self.model
        norm = np.linalg.norm(d, axis=1)
        moving = norm > 0
        d_hat = np.divide(d, norm[:, None], out=np.zeros_like(d), where=moving[:, None])
        # the terms of _terms shared by d and −d: k_j, d̂·t_j, p̃^x and p̃^θ(no angle)
        w = np.exp(-0.5 * dist ** 2 / m.bandwidth_ ** 2)
        cos = np.einsum('ikn,in->ik', m.tangents_[idx], d_hat)
        wsum = w.sum(axis=1)
        live = (wsum > 0) & moving
        p_x, _ = _p_large(self._r, dist[:, 0])
        p_t, _ = self._p_turning(np.full(1, np.nan))
        base = np.log(p_x) + math.log(float(p_t[0]))
        out = []
        for sign in (1.0, -1.0):
            big_d = np.zeros(x.shape[0])
            big_d[live] = np.sum(w[live] * np.exp(m.kappa_ * (sign * cos[live] - 1.0)),
                                 axis=1) / wsum[live]
            p_d, _ = _p_small(self._d, big_d)
            out.append(_p_large(self._t, -2.0 * (base + np.log(p_d)))[0])
        return out[0], out[1]

    def _terms(self, x: np.ndarray, d: np.ndarray, theta: np.ndarray, dist: np.ndarray,
               idx: np.ndarray, gradient: bool):
        m = self.model
        norm = np.linalg.norm(d, axis=1)
        moving = norm > 0
        d_hat = np.divide(d, norm[:, None], out=np.zeros_like(d), where=moving[:, None])
        h2 = m.bandwidth_ ** 2
        # k_j = exp(−r_j² / 2h²), e_j = exp(κ(d̂·t_j − 1)), D = Σ k e / Σ k
        w = np.exp(-0.5 * dist ** 2 / h2)
        tang = m.tangents_[idx]
        e = np.exp(m.kappa_ * (np.einsum('ikn,in->ik', tang, d_hat) - 1.0))
        wsum = w.sum(axis=1)
        live = (wsum > 0) & moving
        big_d = np.zeros(x.shape[0])
        big_d[live] = np.sum(w[live] * e[live], axis=1) / wsum[live]
        p_x, dp_x = _p_large(self._r, dist[:, 0])
        p_d, dp_d = _p_small(self._d, big_d)
        p_t, dp_t = self._p_turning(theta)
        stat = -2.0 * (np.log(p_x) + np.log(p_d) + np.log(p_t))
        s, ds_dstat = _p_large(self._t, stat)
        if not gradient:
            return s
        # ∂T/∂p = −2/p for each term
        g_r = ds_dstat * (-2.0 / p_x) * dp_x          # ∂s/∂r
        g_d = ds_dstat * (-2.0 / p_d) * dp_d          # ∂s/∂D
        g_t = ds_dstat * (-2.0 / p_t) * dp_t          # ∂s/∂θ
        nearest = m.points_[idx[:, 0]]
        r1 = np.maximum(dist[:, 0], 1e-300)
        ds_dx = g_r[:, None] * (x - nearest) / r1[:, None]
        ds_dd = np.zeros_like(d)
        if live.any():
            wl, el = w[live], e[live]
            diff = x[live, None, :] - m.points_[idx[live]]            # (M, K, n)
            # ∂D/∂x = Σ_j ∂k_j/∂x (e_j − D) / Σ k,  ∂k_j/∂x = −k_j (x − r_j)/h²
            coef = -wl * (el - big_d[live, None]) / h2
            dd_dx = np.einsum('ik,ikn->in', coef, diff) / wsum[live, None]
            ds_dx[live] += g_d[live, None] * dd_dx
            # ∂D/∂d = κ (I − d̂d̂ᵀ) Σ k e t / (‖d‖ Σ k)
            g_hat = m.kappa_ * np.einsum('ik,ikn->in', wl * el, tang[live]) / wsum[live, None]
            dh = d_hat[live]
            proj = g_hat - np.sum(g_hat * dh, axis=1)[:, None] * dh
            ds_dd[live] = g_d[live, None] * proj / norm[live, None]
        return s, (ds_dx, ds_dd, g_t)


class LikenessTerm:
    """c_L of straight motions, weighted by ω_L: the fourth term of Eq. (1) (module docstring).

    Parameters
    ----------
    smooth : SmoothLikeness
        s̃ of the planner's model.
    weight : float
        ω_L ≥ 0 (the cost adds ω_L c_L).
    resolution : float
        δ_L: c_L is integrated by the midpoint rule over pieces no longer than
        this [rad] (coarser than the δ of c_I: one neighbour query per piece,
        and the model's own references are δ_ref = 0.05 rad apart along
        motions that bend on a scale of tenths of a radian).
    """

    def __init__(self, smooth: SmoothLikeness, weight: float, *,
                 resolution: float = 0.5) -> None:
        if not (math.isfinite(weight) and weight >= 0):
            raise InvalidProblemError(f'likeness weight {weight!r}: expected >= 0')
        if not (math.isfinite(resolution) and resolution > 0):
            raise InvalidProblemError(f'likeness resolution {resolution!r}: expected > 0 rad')
        self.smooth = smooth
        self.weight = float(weight)
        self.resolution = float(resolution)

    def motions(self, q_from: np.ndarray, q_to: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        r"""Return c_L of the motions q_from[i] → q_to[i] and of their reverses, (m,) each.

        .. math::

            c_L = \sum_{k=1}^{p_i} \frac{‖Δq_i‖}{p_i}
                  \Big(1 − \tilde s\big(q_{from} + \tfrac{k − ½}{p_i} Δq_i,\; Δq_i\big)\Big),
            \quad p_i = ⌈‖Δq_i‖ / δ_L⌉

        (midpoint rule; the reverse uses −Δq_i at the same points).

        Parameters
        ----------
        q_from, q_to : ndarray of shape (m, n)
            Ends of the motions [rad].
        """
        q_from = np.atleast_2d(q_from)
        delta = np.atleast_2d(q_to) - q_from
        length = np.linalg.norm(delta, axis=1)
        pieces = np.maximum(1, np.ceil(length / self.resolution - 1e-9)).astype(np.intp)
        owner = np.repeat(np.arange(length.size), pieces)
        first = np.cumsum(pieces) - pieces
        frac = (np.arange(owner.size) - first[owner] + 0.5) / pieces[owner]
        points = q_from[owner] + frac[:, None] * delta[owner]
        s_fwd, s_rev = self.smooth.score_pair(points, delta[owner])
        h = (length / pieces)[owner]
        m = length.size
        fwd = np.bincount(owner, weights=h * (1.0 - s_fwd), minlength=m)
        rev = np.bincount(owner, weights=h * (1.0 - s_rev), minlength=m)
        return fwd, rev


class _NeighbourCache:
    """Exact K nearest references of points that move little between calls.

    Keeps, per point, the K' = K + ``spare`` nearest references of where the
    point was last queried (r_ref, their distance ρ to the K'-th). Any
    reference outside that set is at least ρ − ‖x − r_ref‖ from x, so the K
    nearest among the set are the true K nearest whenever the K-th of them
    is nearer than that; points where this fails are queried again. The
    result is that of the kd-tree query, at a fraction of its cost along an
    optimisation whose steps are small.
    """

    def __init__(self, smooth: SmoothLikeness, spare: int = 32) -> None:
        self.smooth = smooth
        n_ref = smooth.model.points_.shape[0]
        self.k = smooth._k
        self.kk = min(n_ref, self.k + spare)
        self.ref: np.ndarray | None = None

    def _refresh(self, x: np.ndarray, rows: np.ndarray) -> None:
        dist, idx = self.smooth.model._tree.query(x[rows], k=self.kk)
        dist, idx = dist.reshape(-1, self.kk), idx.reshape(-1, self.kk)
        self.ref[rows], self.cand[rows] = x[rows], idx
        # a set holding every reference: nothing outside it
        self.radius[rows] = np.inf if self.kk == self.smooth.model.points_.shape[0] \
            else dist[:, -1]

    def query(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return the distances (M, K) and indices (M, K) of the K nearest, nearest first."""
        if self.ref is None or self.ref.shape != x.shape:
            self.ref = np.empty_like(x)
            self.cand = np.empty((x.shape[0], self.kk), dtype=np.intp)
            self.radius = np.empty(x.shape[0])
            self._refresh(x, np.arange(x.shape[0]))
        pts = self.smooth.model.points_
        for _ in range(2):
            d = np.linalg.norm(x[:, None, :] - pts[self.cand], axis=2)
            part = np.argpartition(d, self.k - 1, axis=1)[:, :self.k]
            dk = np.take_along_axis(d, part, axis=1)
            order = np.argsort(dk, axis=1, kind='stable')
            part = np.take_along_axis(part, order, axis=1)
            dk = np.take_along_axis(dk, order, axis=1)
            moved = np.linalg.norm(x - self.ref, axis=1)
            stale = np.flatnonzero(~(dk[:, -1] < self.radius - moved))
            if not stale.size:
                break
            self._refresh(x, stale)
        return dk, np.take_along_axis(self.cand, part, axis=1)


def vertex_samples(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Return the samples of a polyline at its interior vertices: points, directions, θ, weights.

    Vertex k (1 ≤ k ≤ p − 2) moves along x_{k+1} − x_{k−1}, turns by
    θ_k = ∠(x_k − x_{k−1}, x_{k+1} − x_k) and weighs the mean length of its
    two segments.
    """
    u = x[1:-1] - x[:-2]
    v = x[2:] - x[1:-1]
    nu, nv = np.linalg.norm(u, axis=1), np.linalg.norm(v, axis=1)
    cos = np.sum(u * v, axis=1) / np.maximum(nu * nv, 1e-300)
    theta = np.arccos(np.clip(cos, -1.0, 1.0))
    theta[(nu == 0) | (nv == 0)] = np.nan
    return x[1:-1], x[2:] - x[:-2], theta, 0.5 * (nu + nv)


def _objective(smooth: SmoothLikeness, x: np.ndarray, gradient: bool,
               length_penalty: float = 0.0, length_0: float = 1.0,
               cache: _NeighbourCache | None = None):
    """J = Q̃ − μ (L − L₀)/L₀ over the interior vertices, and ∂J/∂x (p, n).

    Q̃ = Σ w_k s̃_k / Σ w_k; μ = ``length_penalty``, L₀ = ``length_0``.
    """
    pts, dirs, theta, w = vertex_samples(x)
    wsum = float(w.sum())
    seg = np.diff(x, axis=0)
    seg_len = np.linalg.norm(seg, axis=1)
    pen = length_penalty * (float(seg_len.sum()) - length_0) / length_0
    if cache is None:
        out = smooth.score(pts, dirs, theta, gradient=gradient)
    else:
        dist, idx = cache.query(pts)
        out = smooth._terms(pts, dirs, theta, dist, idx, gradient)
    if not gradient:
        return float(np.sum(w * out) / wsum) - pen
    s, (gx, gd, gt) = out
    q = float(np.sum(w * s) / wsum) - pen
    c = w / wsum                       # the weights are held fixed within a step
    g = np.zeros_like(x)
    if length_penalty > 0:
        # ∂L/∂x_k = û_{k−1} − û_k, û_k the unit vector of segment k
        unit = seg / np.maximum(seg_len, 1e-300)[:, None]
        g[1:] -= (length_penalty / length_0) * unit
        g[:-1] += (length_penalty / length_0) * unit
    g[1:-1] += c[:, None] * gx
    # d_k = x_{k+1} − x_{k−1}
    g[2:] += c[:, None] * gd
    g[:-2] -= c[:, None] * gd
    # θ_k = ∠(u, v), u = x_k − x_{k−1}, v = x_{k+1} − x_k:
    # ∂θ/∂u = −(v̂ − cos θ û)/(‖u‖ sin θ), ∂θ/∂v = −(û − cos θ v̂)/(‖v‖ sin θ)
    u = x[1:-1] - x[:-2]
    v = x[2:] - x[1:-1]
    nu = np.maximum(np.linalg.norm(u, axis=1), 1e-300)[:, None]
    nv = np.maximum(np.linalg.norm(v, axis=1), 1e-300)[:, None]
    uh, vh = u / nu, v / nv
    cos = np.sum(uh * vh, axis=1)[:, None]
    sin = np.sqrt(np.maximum(1.0 - cos ** 2, 0.0))
    ok = (sin > 1e-9) & np.isfinite(theta)[:, None]
    sin = np.where(ok, sin, 1.0)
    dth_du = np.where(ok, -(vh - cos * uh) / (nu * sin), 0.0)
    dth_dv = np.where(ok, -(uh - cos * vh) / (nv * sin), 0.0)
    gt = np.where(np.isfinite(gt), gt, 0.0)
    cu = (c * gt)[:, None]
    # u = x_k − x_{k−1}, v = x_{k+1} − x_k
    g[1:-1] += cu * (dth_du - dth_dv)
    g[:-2] -= cu * dth_du
    g[2:] += cu * dth_dv
    return q, g


@dataclass(frozen=True)
class LikenessSmoothingParams(ParamsBase):
    """Parameters of the smoothing stage (:func:`smooth_for_likeness`)."""

    iterations: int = param(300, 0, 1_000_000, 'gradient steps at most')
    initial_step: float = param(0.01, 1e-6, 1.0, 'largest vertex move of the first step '
                                '[rad]')
    max_step: float = param(0.05, 1e-6, 1.0, 'largest vertex move of any step [rad]')
    respace_every: int = param(10, 1, 1_000_000, 'accepted steps between re-spacings')
    jitter: float = param(1e-4, 0.0, 0.1, 'random start perturbation (breaks θ = 0, where '
                          'the angle has no gradient) [rad]')
    min_step: float = param(1e-5, 0.0, 1.0, 'stop when the step size falls below [rad]')
    length_penalty: float = param(1.0, 0.0, 1e6, 'μ: J = Q̃ − μ (L − L₀)/L₀, L₀ the input '
                                  'length (keeps the path from detours toward the operator\'s '
                                  'motion)')
    basis_spacing: float = param(0.1, 0.0, 100.0, 'knot spacing of the cubic B-spline '
                                 'basis the path is deformed in (0: every vertex free) [rad]')


@dataclass(frozen=True)
class SmoothingResult:
    """Outcome of :func:`smooth_for_likeness`.

    Attributes
    ----------
    path : ndarray of shape (p, n)
        The best path found (the input when nothing better was), [rad].
    q_l_before, q_l_after : float
        Exact Q_L of the input and of ``path`` with the planner's model.
    iterations, accepted, rejected_collision : int
        Steps tried, kept, and vertices put back because a motion failed.
    seconds : float
        Wall time of the stage [s].
    """

    path: np.ndarray
    q_l_before: float
    q_l_after: float
    iterations: int
    accepted: int
    rejected_collision: int
    seconds: float


def _respace(x: np.ndarray, spacing: float) -> np.ndarray:
    """Resample a polyline by arc length at about ``spacing``, keeping both ends."""
    seg = np.linalg.norm(np.diff(x, axis=0), axis=1)
    cum = np.r_[0.0, np.cumsum(seg)]
    n_seg = max(2, int(math.ceil(cum[-1] / spacing - 1e-9)))
    s = np.linspace(0.0, cum[-1], n_seg + 1)
    keep = np.r_[True, seg > 0]
    out = np.column_stack([np.interp(s, cum[keep], x[keep, j]) for j in range(x.shape[1])])
    out[0], out[-1] = x[0], x[-1]
    return out


def _bspline_basis(x: np.ndarray, spacing: float) -> np.ndarray | None:
    """Cubic B-splines over the arc length of x, knots ``spacing`` apart, 0 at both ends.

    Returns B of shape (p, m): a deformation B c moves every interior vertex
    smoothly and neither end; None when the path is too short for one basis
    function or ``spacing`` is 0.
    """
    if spacing <= 0:
        return None
    seg = np.linalg.norm(np.diff(x, axis=0), axis=1)
    s = np.r_[0.0, np.cumsum(seg)]
    n_int = int(math.ceil(s[-1] / spacing))
    if n_int < 2:
        return None
    u = s / s[-1] * n_int                       # knot units
    centres = np.arange(-1, n_int + 2)          # uniform cubic B-splines B((u − c))
    t = np.abs(u[:, None] - centres[None, :])
    b = np.where(t < 1, (4 - 6 * t ** 2 + 3 * t ** 3) / 6,
                 np.where(t < 2, (2 - t) ** 3 / 6, 0.0))
    # taper: the deformation vanishes at both ends (fixed q_start, q_goal)
    taper = np.sin(np.pi * s / s[-1])
    return b * taper[:, None]


def smooth_for_likeness(path: np.ndarray, smooth: SmoothLikeness,
                        motions_valid: Callable[[np.ndarray, np.ndarray], np.ndarray],
                        lower: np.ndarray, upper: np.ndarray, *,
                        params: LikenessSmoothingParams | None = None,
                        rng: np.random.Generator | None = None,
                        deadline: Callable[[], bool] | None = None) -> SmoothingResult:
    """Raise the Q_L of a valid path by smoothing it along ∇Q̃ (module docstring).

    Parameters
    ----------
    path : ndarray of shape (p, n)
        A valid path in C (every motion between its waypoints certified) [rad].
    smooth : SmoothLikeness
        s̃ of the planner's model.
    motions_valid : callable
        ``(q_from (m, n), q_to (m, n)) -> valid (m,)``: certified validity of
        straight motions (collision-free, within the joint limits), e.g.
        ``lambda a, b: cost.motions(a, b).valid``.
    lower, upper : ndarray of shape (n,)
        Joint limits [rad]; vertices are clipped to them.
    params : LikenessSmoothingParams, optional
        Step sizes, iterations, basis (defaults otherwise).
    rng : numpy.random.Generator, optional
        Source of the start perturbation (seeded by the planner: reproducible).
    deadline : callable, optional
        ``() -> bool``: stop when it returns True (the planner's time budget).

    Returns
    -------
    SmoothingResult
        Never a path with a lower exact Q_L than the input, and every motion
        of the returned path passed ``motions_valid``.
    """
    t0 = time.perf_counter()
    p = params or LikenessSmoothingParams()
    rng = rng or np.random.default_rng(0)
    path = np.asarray(path, dtype=float)
    model = smooth.model
    q_before = local_likeness(path, model)
    best_path, best_q = path, q_before
    x = _respace(path, smooth.turning_scale)
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    rejected = 0

    def stop() -> bool:
        return deadline is not None and deadline()

    def make_valid(x_new: np.ndarray, x_old: np.ndarray | None) -> np.ndarray | None:
        """x_new with the vertices of failing motions put back (x_old), or None.

        Only the motions with a moved end are checked (the others are those
        of x_old, valid); after putting vertices back, only the motions they
        touch are checked again.
        """
        nonlocal rejected
        if x_old is None:
            return x_new if motions_valid(x_new[:-1], x_new[1:]).all() else None
        original = x_new
        moved = np.any(x_new != x_old, axis=1)
        todo = np.flatnonzero(moved[:-1] | moved[1:])
        while todo.size:
            ok = motions_valid(x_new[todo], x_new[todo + 1])
            bad = todo[~ok]
            if not bad.size:
                return x_new
            back = np.unique(np.r_[bad, bad + 1])
            back = back[moved[back]]
            if not back.size:
                return None      # a motion of x_old fails: x_old was not valid
            rejected += int(back.size)
            if x_new is original:
                x_new = x_new.copy()     # the caller's candidate is left as it was
            x_new[back] = x_old[back]
            moved[back] = False
            # the motions touching a vertex put back, where one end still moved
            near = np.unique(np.r_[back - 1, back])
            near = near[(near >= 0) & (near < x_new.shape[0] - 1)]
            todo = near[moved[near] | moved[near + 1]]
        return x_new

    # the re-spaced path cuts the corners: checked like any change; where that fails,
    # the path cut at ℓ with every waypoint kept, each motion's cut checked too (a piece
    # of a certified motion need not certify on its own: clearances near 0)
    x = make_valid(x, None)
    if x is None:
        parts = [path[:1]]
        for a, b in zip(path[:-1], path[1:]):
            cut = resample_polyline(np.stack([a, b]), smooth.turning_scale)
            ok = len(cut) > 2 and bool(motions_valid(cut[:-1], cut[1:]).all())
            parts.append(cut[1:] if ok else b[None])
        x = np.vstack(parts)
    if p.jitter > 0 and x.shape[0] > 2:
        xj = x.copy()
        xj[1:-1] += p.jitter * rng.standard_normal(xj[1:-1].shape)
        xj = np.clip(xj, lower, upper)
        x = make_valid(xj, x)
    length_0 = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
    mu = p.length_penalty

    cache = _NeighbourCache(smooth)

    def objective(y: np.ndarray, gradient: bool):
        return _objective(smooth, y, gradient, mu, length_0, cache)

    q, g = objective(x, True)
    basis = _bspline_basis(x, p.basis_spacing)
    step = p.initial_step
    accepted = it = 0
    while it < p.iterations and step >= p.min_step and not stop():
        it += 1
        if basis is not None:
            # steepest ascent within the span of the basis: B Bᵀ ∇J
            g = basis @ (basis.T @ g)
        gmax = float(np.abs(g).max())
        if not gmax > 0:
            break
        cand = np.clip(x + (step / gmax) * g, lower, upper)
        cand[0], cand[-1] = x[0], x[-1]
        # J and ∇J at the candidate in one neighbour query (∇J serves the next step)
        q_c, g_c = objective(cand, True)
        if not q_c > q:
            step *= 0.5
            continue
        valid = make_valid(cand, x)
        if valid is None:
            step *= 0.5
            continue
        if valid is not cand:            # vertices put back: J and ∇J of what is kept
            q_c, g_c = objective(valid, True)
            if not q_c > q:
                step *= 0.5
                continue
        cand = valid
        accepted += 1
        if accepted % p.respace_every == 0:
            spaced = make_valid(_respace(cand, smooth.turning_scale), None)
            if spaced is not None:
                cand = spaced
                basis = _bspline_basis(cand, p.basis_spacing)
                q_c, g_c = objective(cand, True)
        x, q, g = cand, q_c, g_c
        step = min(p.max_step, 1.5 * step)
    exact = local_likeness(x, model)
    # every motion of x passed motions_valid on the way; checked once more as a whole
    if exact > best_q and bool(motions_valid(x[:-1], x[1:]).all()):
        best_path, best_q = x, exact
    seconds = time.perf_counter() - t0
    _LOG.debug('likeness smoothing: Q_L %.3f -> %.3f (planner model) in %d steps (%d kept), '
               '%.2f s', q_before, best_q, it, accepted, seconds)
    return SmoothingResult(best_path, q_before, best_q, it, accepted, rejected, seconds)

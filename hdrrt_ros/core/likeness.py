r"""Misalignment η (Eqs. 8–12, Alg. 2) and the human-likeness index Q_P (Eqs. 7, 13) of [1].

.. math::

    η = \frac{1}{π} \operatorname{acos}\big((1 − ρ) Φ_μ + ρ Φ_Σ\big),\qquad
    Q_P = 1 − \frac{1}{L} ∫_P η(q, \dot q)\, dq

with ρ = 1 − erf(μ·μ / √(2 μᵀΣμ)) (Eq. 10),
Φ_μ = sgn(v·μ) exp(−½ (w − μ)ᵀ Σ⁻¹ (w − μ)), w = (μ·μ / v·μ) v (Eq. 11) and
Φ_Σ = 2 v̂ᵀΣv̂ / u₁ᵀΣu₁ − 1 (Eq. 12).

Edge cases (none produces NaN): μ = 0 gives ρ = 1; v ⊥ μ gives Φ_μ = 0; a
singular Σ is regularised for the inverse of Eq. (11) with ε I,
ε = 1e-9·tr(Σ)/n + 1e-300; a Σ without variance (u₁ᵀΣu₁ = 0) gives Φ_Σ = 0.
A zero velocity has no direction: η is undefined and a ValueError is raised;
Q_P skips zero-length segments.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

from .errors import InvalidProblemError
from .polyline import path_pieces, subdivide
from .synergies import SynergyCells

__all__ = ['misalignment', 'misalignment_batch', 'human_likeness', 'evaluate_likeness',
           'LikenessReport', 'DEFAULT_STEP']

#: δ_Q, the step at which paths are resampled before Eq. (13) [rad].
DEFAULT_STEP = 0.01


def _prepare(mu: np.ndarray, sigma: np.ndarray):
    mu = np.asarray(mu, dtype=float).reshape(-1)
    sigma = np.asarray(sigma, dtype=float)
    n = mu.size
    if sigma.shape != (n, n):
        raise InvalidProblemError(f'sigma has shape {sigma.shape}; expected ({n}, {n})')
    if not (np.all(np.isfinite(mu)) and np.all(np.isfinite(sigma))):
        raise InvalidProblemError('mu and sigma must be finite')
    sigma = 0.5 * (sigma + sigma.T)
    mm = float(mu @ mu)
    s_mu = float(mu @ sigma @ mu)
    # ρ = 1 − erf(μ·μ / √(2 μᵀΣμ)), Eq. (10); ρ = 1 at μ = 0, 0 if Σ has no spread along μ
    if mm == 0.0:
        rho = 1.0
    elif s_mu <= 0.0:
        rho = 0.0
    else:
        rho = 1.0 - math.erf(mm / math.sqrt(2.0 * s_mu))
    eps = 1e-9 * max(float(np.trace(sigma)), 0.0) / n + 1e-300
    sigma_inv = np.linalg.inv(sigma + eps * np.eye(n))
    lam1 = float(np.linalg.eigvalsh(sigma)[-1])        # u₁ᵀΣu₁, largest eigenvalue
    return mu, sigma, mm, rho, sigma_inv, lam1


def misalignment_batch(v: np.ndarray, mu: np.ndarray, sigma: np.ndarray) -> np.ndarray:
    """η of Eq. (8) of [1] for many directions v (N, n) against one basis ¹S(μ, Σ).

    Parameters
    ----------
    v : ndarray of shape (N, n)
        Advance directions (only their direction matters); none may be 0.
    mu : ndarray of shape (n,)
        Barycenter μ of the first-order basis.
    sigma : ndarray of shape (n, n)
        Covariance Σ of the first-order basis.

    Returns
    -------
    ndarray of shape (N,)
        η ∈ [0, 1].
    """
    v = np.atleast_2d(np.asarray(v, dtype=float))
    mu, sigma, mm, rho, sigma_inv, lam1 = _prepare(mu, sigma)
    if v.shape[1] != mu.size:
        raise InvalidProblemError(f'v has {v.shape[1]} components; expected {mu.size}')
    norm = np.linalg.norm(v, axis=1)
    if np.any(norm == 0.0) or not np.all(np.isfinite(norm)):
        raise InvalidProblemError('misalignment: v must be finite and non-zero '
                                  '(a zero velocity has no direction)')
    v_hat = v / norm[:, None]
    # Φ_μ = sgn(v·μ) exp(−½ (w − μ)ᵀ Σ⁻¹ (w − μ)), w = (μ·μ / v·μ) v, Eq. (11)
    vm = v_hat @ mu
    phi_mu = np.zeros(v.shape[0])
    nz = vm != 0.0
    if mm > 0.0 and np.any(nz):
        w = (mm / vm[nz])[:, None] * v_hat[nz]
        dw = w - mu
        maha = np.einsum('ij,jk,ik->i', dw, sigma_inv, dw)
        phi_mu[nz] = np.sign(vm[nz]) * np.exp(-0.5 * maha)
    # Φ_Σ = 2 v̂ᵀΣv̂ / u₁ᵀΣu₁ − 1, Eq. (12)
    if lam1 > 0.0:
        phi_sigma = 2.0 * np.einsum('ij,jk,ik->i', v_hat, sigma, v_hat) / lam1 - 1.0
    else:
        phi_sigma = np.zeros(v.shape[0])
    # η = acos((1 − ρ) Φ_μ + ρ Φ_Σ) / π, Eq. (8)
    return np.arccos(np.clip((1.0 - rho) * phi_mu + rho * phi_sigma, -1.0, 1.0)) / np.pi


def misalignment(v: np.ndarray, mu: np.ndarray, sigma: np.ndarray) -> float:
    r"""Misalignment η ∈ [0, 1] of a direction v w.r.t. ¹S(μ, Σ), Eq. (8) of [1].

    .. math::

        η = \frac{1}{π}\operatorname{acos}\big((1 − ρ)Φ_μ + ρΦ_Σ\big)

    with ρ of Eq. (10), Φ_μ of Eq. (11) and Φ_Σ of Eq. (12).

    Parameters
    ----------
    v : array-like of shape (n,)
        Advance direction (a velocity or a path step); must be non-zero.
    mu : array-like of shape (n,)
        Barycenter μ of the first-order basis.
    sigma : array-like of shape (n, n)
        Covariance Σ of the first-order basis (may be singular).

    Returns
    -------
    float
        0 when v follows the synergies, 1 when it opposes them.

    Examples
    --------
    >>> import numpy as np
    >>> round(misalignment([1.0, 0.0], [10.0, 0.0], np.eye(2)), 6)
    0.0
    >>> round(misalignment([-1.0, 0.0], [10.0, 0.0], np.eye(2)), 6)
    1.0
    """
    v = np.asarray(v, dtype=float).reshape(1, -1)
    return float(misalignment_batch(v, mu, sigma)[0])


@dataclass(frozen=True)
class LikenessReport:
    """Q_P of a path with its per-segment breakdown.

    Attributes
    ----------
    q_p : float
        Human-likeness index Q_P ∈ [0, 1] (Eq. 13).
    segment_misalignment : ndarray of shape (p − 1,)
        Length-weighted mean η of each original segment (NaN for zero-length
        segments).
    outside_fraction : float
        Fraction of the path length outside B(⁰S_G) (η = 1 there).
    length : float
        L = Σ‖Δq‖₂ [rad].
    step : float or None
        Resampling step δ_Q, None for raw Eq. (13) on the vertices.
    """

    q_p: float
    segment_misalignment: np.ndarray
    outside_fraction: float
    length: float
    step: float | None


def evaluate_likeness(path: np.ndarray, cells: SynergyCells, *,
                      step: float | None = DEFAULT_STEP) -> LikenessReport:
    r"""Q_P of Eq. (7), evaluated as Eq. (13) of [1], with its breakdown.

    .. math::

        Q_P ≈ 1 − \sum_i η(q_i, q_{i+1} − q_i) \frac{‖q_{i+1} − q_i‖}{L}

    By default the path is first resampled at a fixed step δ_Q
    (``step`` = 0.01 rad) so that a long segment crossing several cells is
    scored by every cell it crosses; ``step=None`` evaluates Eq. (13) on the
    original vertices.

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints of a piecewise-linear joint path [rad], p ≥ 2.
    cells : SynergyCells
        Fitted first-order cells (FOSBASIS of Alg. 2).
    step : float or None
        δ_Q [rad].
    """
    path = np.asarray(path, dtype=float)
    delta, seg_len, length, moving, pieces = path_pieces(path, cells.n_joints, step, 'Q_P')
    # start of each piece
    points, piece_owner, _ = subdivide(path[moving], path[moving + 1], pieces, last=False)
    owner = moving[piece_owner]
    weight = (seg_len[moving] / pieces)[piece_owner]
    cell = cells.locate(points)
    eta = np.ones(owner.size)                               # outside B(⁰S_G): η = 1
    for c in np.unique(cell[cell >= 0]):
        sel = cell == c
        basis = cells.cells_[c][2]
        eta[sel] = misalignment_batch(delta[owner[sel]], basis.mean, basis.covariance)
    seg_eta = np.full(delta.shape[0], np.nan)
    sums = np.bincount(owner, weights=eta * weight, minlength=delta.shape[0])
    seg_eta[moving] = sums[moving] / seg_len[moving]
    # normalise by Σ weights (= L up to rounding) so an all-outside path is exactly 0
    q_p = float(np.sum((1.0 - eta) * weight)) / float(weight.sum())
    outside = float(np.sum(weight[cell < 0])) / length
    return LikenessReport(min(1.0, max(0.0, q_p)), seg_eta, outside, length, step)


def human_likeness(path: np.ndarray, cells: SynergyCells, *,
                   step: float | None = DEFAULT_STEP) -> float:
    """Human-likeness index Q_P ∈ [0, 1] of a joint path, Eqs. (7)/(13) of [1].

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints [rad].
    cells : SynergyCells
        First-order synergy cells fitted on human movements.
    step : float or None
        Resampling step δ_Q (0.01 rad); None for raw Eq. (13).

    Returns
    -------
    float
        1 for a path along the human synergies, 0 for one entirely outside
        B(⁰S_G) or opposed to them.
    """
    return evaluate_likeness(path, cells, step=step).q_p

r"""Local human-likeness index Q_L: a calibrated typicality of a path's motion.

A second index beside the paper's Q_P (:mod:`hdrrt_ros.core.likeness`, Eqs.
7–13 of [1], which stays the default). Q_P scores a direction against the
mean and covariance of the velocities of a whole cell: the free movements go
back and forth, so μ ≈ 0, ρ of Eq. (10) ≈ 1 and η is set by Φ_Σ of Eq. (12),
which is the same for v and −v; any direction inside B(⁰S_G) scores about
0.4. Q_L uses what Q_P leaves out: *where* in C the operator moves, *which
way* (the sign of the direction, not only its spread) and *how the direction
changes along the path* (the operator's bending of the path), all three
learnt from the operator's free movements, and it is calibrated on the
operator's own unseen motion: a sample's score is the share of held-out
operator motion that is less typical than it.

Model
-----
Inputs are those of the cells: the time-stamped configurations of the
operator's free movements, one trajectory per trial. Each trajectory is
resampled at a fixed arc-length step δ_ref (``reference_step``): reference
points r_j with unit tangents t_j (central differences of the resampled
polyline), the operator's speed s_j = ‖q̇‖ there and the turning angle θ_j
(below). Sampling by arc length instead of by time weights every instant by
its speed, so the reference set is the operator's motion *per unit path
length* — the measure the line integral of a path score is taken in — and
rest phases, whose velocity directions are sensor noise, carry no weight
(samples slower than ``min_speed`` are dropped as well). The magnitude of a
velocity is not a property of a geometric path; it is kept (s_j, and the
expected operator speed of every scored sample) but not scored.

A path is resampled at δ_Q (``step``, 0.01 rad as for Q_P); each piece i has
its midpoint x_i at arc length σ_i, unit direction d_i and length w_i. Three
features describe the motion at x_i; each is turned into a conformal p-value
against the same feature of *held-out* operator motion (the references of
one trajectory scored by a model of the others, for every trajectory in
turn; N held-out values, ranks counted with the usual +1; θ involves no
fitting, so all references serve):

* **Where** — the distance r_i(1) to the nearest reference (Euclidean in C,
  rad); p^x_i = (1 + #{held-out r ≥ r_i(1)}) / (N + 1), the share of held-out
  operator points that lie at least as far from the others' motion.
* **Which way** — with the K nearest references j ∈ N_K(x_i) at distances
  r_ij and kernel weights k_ij = exp(−r_ij² / 2h²), the von Mises–Fisher
  mixture density of the operator's direction at x_i,
  f(d | x) ∝ Σ_j k_ij C_p(κ) e^{κ d·t_j}, over its largest value C_p(κ) e^κ:

  .. math::

      D_i = \frac{\sum_j k_{ij}\, e^{κ (d_i·t_j − 1)}}{\sum_j k_{ij}} \in (0, 1]

  p^d_i = (1 + #{held-out D ≤ D_i}) / (N + 1). Reversing a path changes D
  wherever the operator moves one way.
* **How it bends** — the turning angle over chords of length ℓ
  (``turning_scale``),

  .. math::

      θ_i = \angle\big(γ(σ_i) − γ(σ_i − ℓ),\; γ(σ_i + ℓ) − γ(σ_i)\big)

  with γ the path by arc length (σ_i clamped to [ℓ, L − ℓ], so the ends use
  the nearest interior angle); θ/ℓ is the curvature of the path at scale ℓ.
  The reference angles θ_j are computed the same way on the operator's
  polylines. By default ℓ = δ_ref: the change of direction between two
  consecutive reference points, i.e. the operator's curvature at the very
  resolution at which the model describes the motion (no new constant). The
  operator neither moves in straight lines of C nor turns at random, so both
  tails are atypical: the two-sided
  p^θ_i = min(1, 2 min(F⁻, F⁺)), F⁻ = (1 + #{θ_j ≤ θ_i}) / (N_θ + 1),
  F⁺ = (1 + #{θ_j ≥ θ_i}) / (N_θ + 1). A path shorter than 2ℓ has no angle
  at scale ℓ; its p^θ is ½, the median p-value (it neither helps nor hurts).
  With ``turning_octaves`` L_θ > 1 the angles at ℓ_k = 2^k ℓ, k < L_θ, are
  combined per sample as below (Fisher's T over the scales, calibrated on
  the references) into one p^θ. θ is a property of the motion only where
  the capture's sample step is shorter than ℓ: along a longer step both
  chords lie on one straight piece of the capture polyline and θ = 0, so a
  coarse capture makes straight lines look typical (``hdrrt_validate``
  reports the share of the free movements' length in such steps).

The three are combined by Fisher's statistic and calibrated once more on the
held-out operator points, so the dependence between the terms does not bias
the result:

.. math::

    T_i = −2 \log(p^x_i\, p^d_i\, p^θ_i), \qquad
    s_i = \frac{1 + \#\{\text{held-out } T ≥ T_i\}}{N + 1}, \qquad
    Q_L = \frac{\sum_i w_i s_i}{\sum_i w_i}

* s_i ∈ (0, 1] is the share of the operator's unseen motion that is at most
  as typical as piece i (in where, which way and how it bends, jointly): for
  the operator's own unseen motion s is ≈ uniform on [0, 1] and Q_L ≈ ½;
  a path that is atypical in any one feature scores low, in several → 0.
  Fisher's statistic adds the evidence of the three features (each counts
  the same, whatever its dimension); the final rank makes s a calibrated
  share, not a product of p-values.
* A straight segment of C has θ = 0, below the operator's angles: a raw
  polyline scores low between its corners. Smoothing a planned path is what
  raises its p^θ; where and which way it goes still count.
* Q_L ∈ [0, 1]. There is no box gate (Q_P's η = 1 outside B(⁰S_G)): p^x
  already says where the operator moves, and held-out human motion often
  leaves the 95 % box of the other trials. The fraction of the path outside
  B(⁰S_G) of the same positions is reported.

Fitting (no free constant is tuned on the scored data): h and κ are fitted by
leaving one operator trajectory out at a time. d_(1) of every reference of
trajectory g to the references of the other trajectories gives the held-out
nearest distances r; h is their ``bandwidth_quantile`` quantile (the
median). κ maximises the mean held-out log-likelihood of the tangents t under
the vMF mixture of the other trajectories' neighbours (a grid of ``n_kappa``
values, log-spaced in [``kappa_min``, ``kappa_max``]), with the normalisation
C_p(κ) = κ^{p/2−1} / ((2π)^{p/2} I_{p/2−1}(κ)). The held-out r, D and T of
every reference (sorted) and its angles θ (at every scale) are stored for the
p-values. Fitting needs at least two trajectories with moving reference
points.

The model file sits beside the cells file it goes with,
``<cells stem>_likeness.npz`` (:func:`default_model_path`); the planning
pipeline and the evaluator load it from there when it exists
(:func:`load_beside_cells`), so Q_L is reported wherever Q_P is.

Queries use a kd-tree (``scipy.spatial.cKDTree``) over the references and
are evaluated in chunks of ``chunk`` samples, so memory is bounded by
chunk·K·n floats whatever the path length. Everything is deterministic.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
[2] V. Vovk, A. Gammerman, G. Shafer, "Algorithmic Learning in a Random
    World", Springer, 2005 (conformal p-values).
[3] R. A. Fisher, "Statistical Methods for Research Workers", 1925 (the
    combination −2 Σ log p).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
import logging
import math
from pathlib import Path
from typing import Sequence

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import ive

from .errors import InvalidProblemError, NotFittedError
from .likeness import DEFAULT_STEP
from .params import param, ParamsBase
from .polyline import path_pieces
from .synergies import (box_scale, finite_difference_velocities, load_bounded_npz,
                        ZeroOrderSynergies)

__all__ = ['LIKENESS_MODEL_FORMAT_VERSION', 'LocalLikenessParams', 'LocalLikenessModel',
           'LocalLikenessReport', 'evaluate_local_likeness', 'local_likeness',
           'default_model_path', 'load_beside_cells', 'turning_angles']

_LOG = logging.getLogger(__name__)

#: Version of the file written by :meth:`LocalLikenessModel.save`.
LIKENESS_MODEL_FORMAT_VERSION = 2
#: Largest model file :meth:`LocalLikenessModel.load` reads.
MAX_MODEL_FILE_BYTES = 64 * 1024 * 1024
_KIND = 'hdrrt_ros.local_likeness'

_PARAM_ORDER = ('reference_step', 'min_speed', 'neighbours', 'bandwidth_quantile',
                'kappa_min', 'kappa_max', 'n_kappa', 'turning_scale', 'turning_octaves',
                'box_coverage', 'chunk')


@dataclass(frozen=True)
class LocalLikenessParams(ParamsBase):
    """Parameters of the local likeness model (module docstring)."""

    reference_step: float = param(0.05, 1e-4, 10.0,
                                  'δ_ref: arc-length step of the reference points [rad]')
    min_speed: float = param(0.05, 0.0, 1e6, 'reference points where the operator is '
                             'slower are dropped (rest: direction is noise) [rad/s]')
    neighbours: int = param(32, 1, 1024, 'K nearest references per scored sample')
    bandwidth_quantile: float = param(0.5, 0.01, 1.0, 'h = this quantile of the held-out '
                                      'nearest-reference distances')
    kappa_min: float = param(0.5, 1e-3, 1e4, 'smallest κ of the fitting grid')
    kappa_max: float = param(200.0, 1e-3, 1e4, 'largest κ of the fitting grid')
    n_kappa: int = param(40, 1, 1000, 'κ values of the fitting grid (log-spaced)')
    turning_scale: float = param(0.05, 1e-3, 10.0, 'ℓ: chord of the turning angle θ '
                                 '(default δ_ref) [rad]')
    turning_octaves: int = param(1, 1, 12, 'L_θ: angles at ℓ_k = 2^k ℓ, k = 0 … L_θ − 1')
    box_coverage: float = param(0.95, 1e-6, 0.999999, 'Gaussian mass held by B(⁰S_G)')
    chunk: int = param(4096, 16, 1_000_000, 'samples per kd-tree query (bounds memory)')


def default_model_path(cells_file: str | Path) -> Path:
    """Return the model file that goes with a cells file: ``<stem>_likeness.npz``."""
    p = Path(cells_file)
    return p.with_name(p.stem + '_likeness.npz')


def load_beside_cells(cells_file: str | Path) -> 'LocalLikenessModel | None':
    """Load the model stored beside a cells file (:func:`default_model_path`), if any.

    Returns None when there is no such file (Q_L is then not computed, NaN in
    the metrics); a file that exists but cannot be read raises.

    Raises
    ------
    InvalidProblemError
        The file exists but is not a readable model of the current format version.
    """
    path = default_model_path(cells_file)
    return LocalLikenessModel.load(path) if path.is_file() else None


def _at_arc_length(q: np.ndarray, cum: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Points of the polyline q (cumulative arc length ``cum``) at arc lengths s."""
    keep = np.r_[True, np.diff(cum) > 0]
    ck, qk = cum[keep], q[keep]
    return np.column_stack([np.interp(s, ck, qk[:, j]) for j in range(q.shape[1])])


def turning_angles(q: np.ndarray, arc: np.ndarray, scale: float) -> np.ndarray:
    r"""Return the turning angle θ over chords of ℓ at arc lengths σ of a polyline.

    .. math::

        θ(σ) = \angle\big(γ(σ) − γ(σ − ℓ),\; γ(σ + ℓ) − γ(σ)\big),
        \quad σ \text{ clamped to } [ℓ, L − ℓ]

    Parameters
    ----------
    q : ndarray of shape (p, n)
        Waypoints of the polyline γ [rad].
    arc : ndarray of shape (M,)
        Arc lengths σ at which θ is wanted [rad].
    scale : float
        ℓ [rad], > 0.

    Returns
    -------
    ndarray of shape (M,)
        θ ∈ [0, π] [rad]; NaN everywhere when the length L < 2ℓ, and where a
        chord has zero length.
    """
    q = np.asarray(q, dtype=float)
    arc = np.asarray(arc, dtype=float)
    cum = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))]
    if not cum[-1] >= 2 * scale:
        return np.full(arc.shape, np.nan)
    s = np.clip(arc, scale, cum[-1] - scale)
    a, b, c = (_at_arc_length(q, cum, s + o) for o in (-scale, 0.0, scale))
    u, v = b - a, c - b
    nu, nv = np.linalg.norm(u, axis=1), np.linalg.norm(v, axis=1)
    ok = (nu > 0) & (nv > 0)
    cos = np.full(arc.shape, np.nan)
    cos[ok] = np.sum(u[ok] * v[ok], axis=1) / (nu[ok] * nv[ok])
    return np.arccos(np.clip(cos, -1.0, 1.0))


def _references(times: np.ndarray, q: np.ndarray, step: float, min_speed: float,
                scales: Sequence[float]
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Arc-length resampling of one trajectory: points, unit tangents, speeds, θ (·, L_θ)."""
    speed_t = np.linalg.norm(finite_difference_velocities(q, times), axis=1)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))]
    n = q.shape[1]
    if s[-1] < 2 * step:
        return np.empty((0, n)), np.empty((0, n)), np.empty(0), np.empty((0, len(scales)))
    targets = np.arange(0.0, s[-1], step)
    pts = _at_arc_length(q, s, targets)
    keep = np.r_[True, np.diff(s) > 0]
    t_at = np.interp(targets, s[keep], times[keep])
    speeds = np.interp(t_at, times, speed_t)
    theta = np.column_stack([turning_angles(q, targets, ell) for ell in scales])
    tang = np.gradient(pts, axis=0)
    norm = np.linalg.norm(tang, axis=1)
    ok = (norm > 0) & (speeds >= min_speed)
    return pts[ok], tang[ok] / norm[ok, None], speeds[ok], theta[ok]


def _log_vmf_norm(kappa: np.ndarray, p: int) -> np.ndarray:
    """Return log C_p(κ) of the von Mises–Fisher density on the unit sphere of R^p."""
    nu = p / 2.0 - 1.0
    # log I_ν(κ) = log ive(ν, κ) + κ (exponentially scaled Bessel function)
    log_bessel = np.log(ive(nu, kappa)) + kappa
    return nu * np.log(kappa) - (p / 2.0) * math.log(2 * math.pi) - log_bessel


def _p_at_least(sorted_ref: np.ndarray, x: np.ndarray) -> np.ndarray:
    """(1 + #{ref ≥ x}) / (N + 1): conformal p-value of 'large is typical'."""
    n = sorted_ref.size
    return (1.0 + n - np.searchsorted(sorted_ref, x, side='left')) / (n + 1.0)


def _p_at_most(sorted_ref: np.ndarray, x: np.ndarray) -> np.ndarray:
    """(1 + #{ref ≤ x}) / (N + 1): conformal p-value of 'small is typical'."""
    n = sorted_ref.size
    return (1.0 + np.searchsorted(sorted_ref, x, side='right')) / (n + 1.0)


def _p_two_sided(sorted_ref: np.ndarray, x: np.ndarray) -> np.ndarray:
    """min(1, 2 min(F⁻, F⁺)); ½ where x is NaN (no angle at this scale)."""
    x = np.asarray(x, dtype=float)
    out = np.full(x.shape, 0.5)
    ok = np.isfinite(x)
    lo = _p_at_most(sorted_ref, x[ok])
    hi = _p_at_least(sorted_ref, x[ok])
    out[ok] = np.minimum(1.0, 2.0 * np.minimum(lo, hi))
    return out


def _fisher(*p_values: np.ndarray) -> np.ndarray:
    """T = −2 Σ log p: Fisher's combination (large = atypical)."""
    return -2.0 * np.sum([np.log(np.asarray(v, dtype=float)) for v in p_values], axis=0)


class LocalLikenessModel:
    """Where, which way and how bending the operator moves in C; the index Q_L.

    The math is in the module docstring.

    Parameters
    ----------
    params : LocalLikenessParams, optional

    Attributes
    ----------
    points_ : ndarray of shape (N, n)
        Reference points r_j [rad].
    tangents_ : ndarray of shape (N, n)
        Unit tangents t_j of the operator's motion at r_j.
    speeds_ : ndarray of shape (N,)
        Operator speed ‖q̇‖ at r_j [rad/s].
    groups_ : ndarray of shape (N,)
        Index of the trajectory each reference comes from.
    bandwidth_ : float
        h [rad].
    kappa_ : float
        κ of the direction kernel.
    heldout_distance_, heldout_direction_, heldout_statistic_ : ndarrays
        Sorted held-out nearest distances r [rad], D and T of the references.
    turning_ : ndarray of shape (N, L_θ)
        Turning angles θ_j of the references at each scale [rad] (NaN: undefined).
    zero_order_ : ZeroOrderSynergies
        ⁰S_G of the positions (the box B(⁰S_G)).
    fit_notes_ : str
        How h and κ were obtained.
    """

    def __init__(self, params: LocalLikenessParams | None = None) -> None:
        self.params = params or LocalLikenessParams()

    # -- fitting ---------------------------------------------------------------
    def fit(self, trajectories: Sequence[tuple[np.ndarray, np.ndarray]]
            ) -> 'LocalLikenessModel':
        """Fit on time-stamped operator trajectories ``[(times (N,), positions (N, n)), …]``.

        The same inputs as the cells (:func:`~hdrrt_ros.core.synergies.fit_cells`):
        B(⁰S_G) is fitted on all positions, the references come from the
        trajectories one by one, h, κ and the held-out distributions by
        leaving one trajectory out.

        Raises
        ------
        InvalidProblemError
            No trajectory, inconsistent shapes, no moving reference point, or
            moving references in fewer than two trajectories.
        """
        p = self.params
        if not trajectories:
            raise InvalidProblemError('LocalLikenessModel.fit: no trajectory')
        pts, tang, spd, ang, grp, allq = [], [], [], [], [], []
        for g, (times, q) in enumerate(trajectories):
            q = np.asarray(q, dtype=float)
            times = np.asarray(times, dtype=float)
            if q.ndim != 2 or (allq and q.shape[1] != allq[0].shape[1]):
                raise InvalidProblemError(f'trajectory {g}: positions of shape {q.shape}')
            allq.append(q)
            r, t, s, th = _references(times, q, p.reference_step, p.min_speed,
                                      self.turning_scales)
            pts.append(r)
            tang.append(t)
            spd.append(s)
            ang.append(th)
            grp.append(np.full(len(r), g, dtype=np.intp))
        self.points_ = np.vstack(pts)
        self.tangents_ = np.vstack(tang)
        self.speeds_ = np.concatenate(spd)
        self.groups_ = np.concatenate(grp)
        theta = np.vstack(ang)
        n_ref = self.points_.shape[0]
        if n_ref < 2:
            raise InvalidProblemError(f'LocalLikenessModel.fit: {n_ref} moving reference '
                                      'points; expected at least 2')
        self.zero_order_ = ZeroOrderSynergies(box_coverage=p.box_coverage).fit(np.vstack(allq))
        if not np.all(np.any(np.isfinite(theta), axis=0)):
            raise InvalidProblemError('LocalLikenessModel.fit: no trajectory is longer than '
                                      f'2ℓ = {2 * self.turning_scales[-1]:g} rad (the '
                                      'largest turning scale)')
        self.turning_ = theta
        self._sort_turning()
        self._fit_constants(theta)
        self._tree = cKDTree(self.points_)
        _LOG.debug('LocalLikenessModel: %d references, h = %.4g, κ = %.4g', n_ref,
                   self.bandwidth_, self.kappa_)
        return self

    def _fit_constants(self, theta: np.ndarray) -> None:
        p = self.params
        groups = np.unique(self.groups_)
        if groups.size < 2:
            raise InvalidProblemError('LocalLikenessModel.fit: moving reference points in '
                                      f'{groups.size} trajectory; leaving one out needs 2')
        k = min(p.neighbours, min(int(np.sum(self.groups_ != g)) for g in groups))
        n_ref = self.points_.shape[0]
        dist_a, cos_a = np.empty((n_ref, k)), np.empty((n_ref, k))
        for g in groups:
            own = self.groups_ == g
            tree = cKDTree(self.points_[~own])
            d, idx = tree.query(self.points_[own], k=k)
            d, idx = d.reshape(-1, k), idx.reshape(-1, k)
            dist_a[own] = d
            cos_a[own] = np.einsum('ikn,in->ik', self.tangents_[~own][idx],
                                   self.tangents_[own])
        h = float(np.quantile(dist_a[:, 0], p.bandwidth_quantile))
        if not h > 0:
            h = p.reference_step
        self.bandwidth_ = h
        w = np.exp(-0.5 * (dist_a / h) ** 2)
        wsum = w.sum(axis=1)
        near = wsum > 1e-12
        wn = w[near] / wsum[near, None]
        n = self.points_.shape[1]
        grid = np.geomspace(p.kappa_min, max(p.kappa_max, p.kappa_min), p.n_kappa)
        # held-out log f(t) = log C_p(κ) + κ + log Σ_j k̃_j e^{κ (t·t_j − 1)}
        ll = [float(np.mean(np.log(np.sum(wn * np.exp(kap * (cos_a[near] - 1.0)), axis=1)
                                   + 1e-300))) + kap + float(_log_vmf_norm(np.array(kap), n))
              for kap in grid]
        self.kappa_ = float(grid[int(np.argmax(ll))])
        # held-out D_j (0 where no neighbour has weight), then the p-values and T
        direction = np.zeros(n_ref)
        direction[near] = np.sum(wn * np.exp(self.kappa_ * (cos_a[near] - 1.0)), axis=1)
        self.heldout_distance_ = np.sort(dist_a[:, 0])
        self.heldout_direction_ = np.sort(direction)
        stat = _fisher(_p_at_least(self.heldout_distance_, dist_a[:, 0]),
                       _p_at_most(self.heldout_direction_, direction),
                       self._p_turning(theta))
        self.heldout_statistic_ = np.sort(stat)
        self.fit_notes_ = (f'leave-one-trajectory-out over {groups.size} trajectories: h = '
                           f'{p.bandwidth_quantile:g} quantile of {n_ref} held-out '
                           f'nearest distances; κ maximises the held-out vMF log-likelihood '
                           f'of {int(near.sum())} tangents (grid {p.kappa_min:g}–'
                           f'{p.kappa_max:g}); turning angles of {n_ref} references at ℓ = '
                           f'{", ".join(f"{x:g}" for x in self.turning_scales)} rad')

    # -- queries ---------------------------------------------------------------
    def _check_fitted(self) -> None:
        if not hasattr(self, 'kappa_'):
            raise NotFittedError('LocalLikenessModel is not fitted: call fit() or load()')

    @property
    def n_joints(self) -> int:
        """Return the dimension n of the configurations the model describes."""
        self._check_fitted()
        return self.points_.shape[1]

    @property
    def turning_scales(self) -> tuple[float, ...]:
        """Return the chord lengths ℓ_k = 2^k ℓ_0 of the turning angles [rad]."""
        p = self.params
        return tuple(p.turning_scale * 2.0 ** k for k in range(p.turning_octaves))

    def _sort_turning(self) -> None:
        """Sorted θ per scale, and the sorted held-out statistic T_θ of the references."""
        self._turning_sorted = [np.sort(c[np.isfinite(c)]) for c in self.turning_.T]
        self._turning_statistic = np.sort(self._turning_fisher(self.turning_))

    def _turning_fisher(self, theta: np.ndarray) -> np.ndarray:
        # T_θ = −2 Σ_k log p^θ_k (two-sided per scale, ½ where undefined)
        return _fisher(*(_p_two_sided(ref, theta[:, k])
                         for k, ref in enumerate(self._turning_sorted)))

    def _p_turning(self, theta: np.ndarray) -> np.ndarray:
        """p^θ = (1 + #{references with T_θ ≥ T_θ,i}) / (N + 1)."""
        return _p_at_least(self._turning_statistic, self._turning_fisher(theta))

    def score_samples(self, points: np.ndarray, directions: np.ndarray,
                      turning: np.ndarray | None = None
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                 np.ndarray]:
        """Per-sample terms at configurations x (M, n) moving along directions d (M, n).

        ``turning`` (M, L_θ) holds θ_i at the scales :attr:`turning_scales`
        [rad] (:func:`turning_angles`); None or NaN entries mean "no angle at
        this scale" (p^θ_k = ½).

        Returns
        -------
        score, p_where, p_direction, p_turning, direction, expected_speed : ndarrays (M,)
            s_i, p^x_i, p^d_i, p^θ_i and D_i of the module docstring and the
            kernel-weighted operator speed near x_i [rad/s].
        """
        self._check_fitted()
        x = np.atleast_2d(np.asarray(points, dtype=float))
        d = np.atleast_2d(np.asarray(directions, dtype=float))
        if x.shape != d.shape or x.shape[1] != self.n_joints:
            raise InvalidProblemError(f'points {x.shape} and directions {d.shape}: expected '
                                      f'equal shapes (M, {self.n_joints})')
        m = x.shape[0]
        n_scales = len(self.turning_scales)
        theta = (np.full((m, n_scales), np.nan) if turning is None
                 else np.asarray(turning, dtype=float))
        if theta.shape != (m, n_scales):
            raise InvalidProblemError(f'turning of shape {theta.shape}; expected '
                                      f'({m}, {n_scales})')
        norm = np.linalg.norm(d, axis=1)
        d_hat = np.divide(d, norm[:, None], out=np.zeros_like(d), where=norm[:, None] > 0)
        nearest, dirn, speed = np.empty(m), np.empty(m), np.empty(m)
        k = min(self.params.neighbours, self.points_.shape[0])
        h2 = 2.0 * self.bandwidth_ ** 2
        for a in range(0, m, self.params.chunk):
            b = min(m, a + self.params.chunk)
            dist, idx = self._tree.query(x[a:b], k=k)
            dist, idx = dist.reshape(b - a, k), idx.reshape(b - a, k)
            nearest[a:b] = dist[:, 0]
            # k_ij = exp(−r_ij² / 2h²)
            w = np.exp(-dist ** 2 / h2)
            cos = np.einsum('ikn,in->ik', self.tangents_[idx], d_hat[a:b])
            # D_i = Σ k_ij e^{κ(d_i·t_j − 1)} / Σ k_ij
            wsum = w.sum(axis=1)
            num = np.sum(w * np.exp(self.kappa_ * (cos - 1.0)), axis=1)
            dirn[a:b] = np.divide(num, wsum, out=np.zeros(b - a), where=wsum > 0)
            speed[a:b] = np.divide(np.sum(w * self.speeds_[idx], axis=1), wsum,
                                   out=np.full(b - a, np.nan), where=wsum > 0)
        dirn[norm == 0] = 0.0
        p_x = _p_at_least(self.heldout_distance_, nearest)
        p_d = _p_at_most(self.heldout_direction_, dirn)
        p_t = self._p_turning(theta)
        # s_i = (1 + #{held-out m ≤ m_i}) / (N + 1)
        score = _p_at_least(self.heldout_statistic_, _fisher(p_x, p_d, p_t))
        return score, p_x, p_d, p_t, dirn, speed

    # -- persistence -----------------------------------------------------------
    def save(self, path: str | Path) -> None:
        """Store the model in a ``.npz`` file (no pickle; format version 2).

        Arrays (n = joints, N = references): ``version`` (2), ``kind``
        (``'hdrrt_ros.local_likeness'``), ``points``, ``tangents`` (N, n),
        ``speeds``, ``groups`` (N,), ``bandwidth``, ``kappa`` (), the sorted
        held-out ``heldout_distance``, ``heldout_direction``,
        ``heldout_statistic`` (N,) and ``turning`` (≤ N,), the box
        ``barycenter`` (n,), ``axes`` (n, n), ``variances`` (n,),
        ``box_coverage`` (), ``params`` (values in the order of
        ``_PARAM_ORDER``) and ``fit_notes`` (). :meth:`load` refuses other
        versions.
        """
        self._check_fitted()
        zo = self.zero_order_
        np.savez(path, version=np.array(LIKENESS_MODEL_FORMAT_VERSION), kind=np.array(_KIND),
                 points=self.points_, tangents=self.tangents_, speeds=self.speeds_,
                 groups=self.groups_, bandwidth=np.array(self.bandwidth_),
                 kappa=np.array(self.kappa_), heldout_distance=self.heldout_distance_,
                 heldout_direction=self.heldout_direction_,
                 heldout_statistic=self.heldout_statistic_, turning=self.turning_,
                 barycenter=zo.barycenter_, axes=zo.axes_,
                 variances=zo.variances_, box_coverage=np.array(zo.box_coverage),
                 params=np.array([float(getattr(self.params, f)) for f in _PARAM_ORDER]),
                 fit_notes=np.array(self.fit_notes_))

    @classmethod
    def load(cls, path: str | Path) -> 'LocalLikenessModel':
        """Load a model stored by :meth:`save`; errors name the file and the key."""
        d = load_bounded_npz(path, MAX_MODEL_FILE_BYTES, 'likeness model file')
        if str(d.get('kind', '')) != _KIND:
            raise InvalidProblemError(f'{path}: not a local likeness model file (kind '
                                      f'{str(d.get("kind", "missing"))!r})')
        version = int(d['version']) if 'version' in d and d['version'].shape == () else None
        if version != LIKENESS_MODEL_FORMAT_VERSION:
            raise InvalidProblemError(
                f'{path}: likeness model format version {version}; this hdrrt_ros reads '
                f'version {LIKENESS_MODEL_FORMAT_VERSION} (re-create it with hdrrt_validate '
                '--fit-only --save-model)')
        required = ('points', 'tangents', 'speeds', 'groups', 'bandwidth', 'kappa',
                    'heldout_distance', 'heldout_direction', 'heldout_statistic', 'turning',
                    'barycenter', 'axes', 'variances', 'box_coverage', 'params')
        missing = [k for k in required if k not in d]
        if missing:
            raise InvalidProblemError(f'{path}: likeness model file lacks {missing}')
        pv = d['params']
        if pv.shape != (len(_PARAM_ORDER),):
            raise InvalidProblemError(f'{path}: params has shape {pv.shape}')
        kinds = {f.name: type(f.default) for f in fields(LocalLikenessParams)}
        self = cls(LocalLikenessParams(**{k: kinds[k](x) for k, x in zip(_PARAM_ORDER, pv)}))
        n = d['barycenter'].size
        if d['points'].ndim != 2 or d['points'].shape[1] != n or \
                d['tangents'].shape != d['points'].shape:
            raise InvalidProblemError(f'{path}: points/tangents of shapes '
                                      f'{d["points"].shape}, {d["tangents"].shape}')
        n_ref = d['points'].shape[0]
        for key in ('speeds', 'groups', 'heldout_distance', 'heldout_direction',
                    'heldout_statistic'):
            if d[key].shape != (n_ref,):
                raise InvalidProblemError(f'{path}: {key} of shape {d[key].shape}; expected '
                                          f'({n_ref},)')
        if d['turning'].shape != (n_ref, len(self.turning_scales)):
            raise InvalidProblemError(f'{path}: turning of shape {d["turning"].shape}; '
                                      f'expected ({n_ref}, {len(self.turning_scales)})')
        self.points_, self.tangents_ = d['points'], d['tangents']
        self.speeds_, self.groups_ = d['speeds'], d['groups']
        self.bandwidth_, self.kappa_ = float(d['bandwidth']), float(d['kappa'])
        self.heldout_distance_ = d['heldout_distance']
        self.heldout_direction_ = d['heldout_direction']
        self.heldout_statistic_ = d['heldout_statistic']
        self.turning_ = d['turning']
        self._sort_turning()
        self.fit_notes_ = str(d.get('fit_notes', ''))
        zo = ZeroOrderSynergies(box_coverage=float(d['box_coverage']))
        zo.barycenter_, zo.axes_, zo.variances_ = d['barycenter'], d['axes'], d['variances']
        zo.explained_variance_ratio_ = zo.variances_ / zo.variances_.sum()
        zo.n_components_ = int(np.searchsorted(np.cumsum(zo.explained_variance_ratio_),
                                               zo.variance_threshold - 1e-12) + 1)
        zo.box_scale_ = box_scale(zo.box_coverage, n)
        zo.box_half_widths_ = zo.box_scale_ * np.sqrt(zo.variances_)
        self.zero_order_ = zo
        self._tree = cKDTree(self.points_)
        return self


@dataclass(frozen=True)
class LocalLikenessReport:
    """Q_L of a path with its per-sample breakdown.

    Attributes
    ----------
    q_l : float
        The local likeness index Q_L ∈ [0, 1].
    points : ndarray of shape (M, n)
        Midpoints x_i of the resampled pieces [rad].
    sample_score : ndarray of shape (M,)
        s_i ∈ (0, 1] (what a viewer colours the path by).
    proximity, direction, turning : ndarrays of shape (M,)
        The p-values p^x_i (where), p^d_i (which way), p^θ_i (how it bends).
    expected_speed : ndarray of shape (M,)
        Kernel-weighted operator speed near x_i [rad/s] (not scored).
    segment : ndarray of shape (M,)
        Index of the original segment each piece belongs to.
    segment_score : ndarray of shape (p − 1,)
        Length-weighted mean s of each original segment (NaN at zero length).
    outside_fraction : float
        Fraction of the length outside B(⁰S_G).
    length : float
        L [rad].
    turning_angle : ndarray of shape (M,)
        θ_i [rad] (NaN when L < 2ℓ).
    term_means : dict of str to float
        Length-weighted means of ``proximity``, ``direction`` and ``turning``
        (which feature decides Q_L).
    """

    q_l: float
    points: np.ndarray
    sample_score: np.ndarray
    proximity: np.ndarray
    direction: np.ndarray
    turning: np.ndarray
    expected_speed: np.ndarray
    segment: np.ndarray
    segment_score: np.ndarray
    outside_fraction: float
    length: float
    turning_angle: np.ndarray
    term_means: dict[str, float]


def evaluate_local_likeness(path: np.ndarray, model: LocalLikenessModel, *,
                            step: float | None = DEFAULT_STEP) -> LocalLikenessReport:
    r"""Q_L of a piecewise-linear path with its per-sample scores (module docstring).

    .. math::

        Q_L = \frac{1}{L}\sum_i w_i\, s_i

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints [rad], p ≥ 2, not all equal.
    model : LocalLikenessModel
        Fitted on the operator's free movements.
    step : float or None
        δ_Q: pieces no longer than this [rad]; None scores the segments as
        they are (one sample at each midpoint).

    Raises
    ------
    InvalidProblemError
        Wrong shape, NaN/inf, zero length or a bad step.
    """
    path = np.asarray(path, dtype=float)
    delta, seg_len, length, moving, pieces = path_pieces(path, model.n_joints, step, 'Q_L')
    owner = np.repeat(moving, pieces)
    first = np.r_[0, np.cumsum(pieces)[:-1]]
    j = np.arange(owner.size) - np.repeat(first, pieces)
    per = np.repeat(pieces, pieces)
    # midpoint of piece j of segment i: q_i + (j + ½)/pieces · Δq_i, at arc length σ
    frac = (j + 0.5) / per
    points = path[owner] + frac[:, None] * delta[owner]
    arc = np.r_[0.0, np.cumsum(seg_len)][owner] + frac * seg_len[owner]
    weight = seg_len[owner] / per
    theta = np.column_stack([turning_angles(path, arc, ell) for ell in model.turning_scales])
    score, p_x, p_d, p_t, _, speed = model.score_samples(points, delta[owner], theta)
    sums = np.bincount(owner, weights=score * weight, minlength=delta.shape[0])
    seg_score = np.full(delta.shape[0], np.nan)
    seg_score[moving] = sums[moving] / seg_len[moving]
    q_l = float(np.sum(score * weight) / np.sum(weight))
    inside = np.asarray(model.zero_order_.in_box(points), dtype=bool).reshape(-1)
    outside = float(np.sum(weight[~inside]) / np.sum(weight))
    return LocalLikenessReport(
        q_l=min(1.0, max(0.0, q_l)), points=points, sample_score=score, proximity=p_x,
        direction=p_d, turning=p_t, expected_speed=speed, segment=owner,
        segment_score=seg_score, outside_fraction=outside, length=length,
        turning_angle=theta,
        term_means={name: float(np.sum(v * weight) / np.sum(weight)) for name, v in
                    (('proximity', p_x), ('direction', p_d), ('turning', p_t))})


def local_likeness(path: np.ndarray, model: LocalLikenessModel, *,
                   step: float | None = DEFAULT_STEP) -> float:
    """Return the local likeness index Q_L ∈ [0, 1] of a joint path (module docstring)."""
    return evaluate_local_likeness(path, model, step=step).q_l

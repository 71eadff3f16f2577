r"""Local human-likeness index Q_L: where in C, and which way, the operator moves.

A second index beside the paper's Q_P (:mod:`hdrrt_ros.core.likeness`, Eqs.
7–13 of [1], which stays the default). Q_P scores a direction against the
mean and covariance of the velocities of a whole cell: the free movements go
back and forth, so μ ≈ 0, ρ of Eq. (10) ≈ 1 and η is set by Φ_Σ of Eq. (12),
which is the same for v and −v; any direction inside B(⁰S_G) scores about
0.4. Q_L uses what Q_P leaves out: the *direction* of the operator's
velocities (not only their spread), their distribution along the operator's
path (speed-weighted, see below), and *where* in C the operator moves.

Model
-----
Inputs are those of the cells: the time-stamped configurations of the
operator's free movements, one trajectory per trial. Each trajectory is
resampled at a fixed arc-length step δ_ref (``reference_step``): reference
points r_j with unit tangents t_j (central differences of the resampled
polyline) and the operator's speed s_j = ‖q̇‖ there. Sampling by arc length
instead of by time weights every instant by its speed, so the reference set is
the operator's direction distribution *per unit path length* — the measure the
line integral of a path score is taken in — and rest phases, whose velocity
directions are sensor noise, carry no weight (samples slower than
``min_speed`` are dropped as well). The magnitude of a velocity is not a
property of a geometric path; it is kept (s_j, and the expected operator speed
of every scored sample) but not scored.

A path is resampled at δ_Q (``step``, 0.01 rad as for Q_P); each piece i has
its midpoint x_i, unit direction d_i and length w_i. With the K nearest
references j ∈ N_K(x_i) at distances r_ij (Euclidean in C, rad) and kernel
weights k_ij = exp(−r_ij² / 2h²):

.. math::

    P_i = 1 - \hat F(r_{i(1)}), \qquad
    D_i = \frac{\sum_j k_{ij}\, e^{κ (d_i·t_j − 1)}}{\sum_j k_{ij}}, \qquad
    s_i = P_i\, D_i, \qquad
    Q_L = \frac{\sum_i w_i s_i}{\sum_i w_i}

* P_i ∈ [0, 1] is the proximity to the operator's motion: r_(1) is the
  distance to the nearest reference and F̂ the distribution of that distance
  for the operator's *own unseen* motion (below), so P_i is the fraction of
  held-out operator points that lie farther from the others' motion than x_i
  (≈ uniform on [0, 1] for human motion, → 0 far from it).
* D_i ∈ (0, 1] is the kernel estimate of the von Mises–Fisher mixture density
  of the operator's direction at x_i, f(d | x) ∝ Σ_j k_ij C_p(κ) e^{κ d·t_j},
  divided by its largest possible value C_p(κ) e^κ (all neighbours along d).
  It is direction-aware: reversing a path changes D wherever the operator
  moves one way; where the operator goes both ways both directions get half.
* Q_L ∈ [0, 1]; 1 = along the operator's own motion. There is no box gate
  (Q_P's η = 1 outside B(⁰S_G)): P already says where the operator moves, and
  held-out human motion often leaves the 95 % box of the other trials. The
  fraction of the path outside B(⁰S_G) of the same positions is reported.

Fitting (no free constant is tuned on the scored data): h and κ are fitted by
leaving one operator trajectory out at a time. d_(1) of every reference of
trajectory g to the references of the other trajectories gives the held-out
nearest distances: F̂ is their empirical distribution (stored as 101
quantiles, interpolated) and h their ``bandwidth_quantile`` quantile (the
median). κ
maximises the mean held-out log-likelihood of the tangents t under the vMF
mixture of the other trajectories' neighbours (a grid of ``n_kappa`` values,
log-spaced in [``kappa_min``, ``kappa_max``]), with the normalisation
C_p(κ) = κ^{p/2−1} / ((2π)^{p/2} I_{p/2−1}(κ)). Fitting needs at least two
trajectories with moving reference points.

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
"""

from __future__ import annotations

from dataclasses import dataclass, fields
import logging
import math
from pathlib import Path
from typing import Sequence
import zipfile

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import ive

from .errors import InvalidProblemError, NotFittedError
from .likeness import DEFAULT_STEP
from .params import param, ParamsBase
from .polyline import path_pieces
from .synergies import box_scale, finite_difference_velocities, ZeroOrderSynergies

__all__ = ['LIKENESS_MODEL_FORMAT_VERSION', 'LocalLikenessParams', 'LocalLikenessModel',
           'LocalLikenessReport', 'evaluate_local_likeness', 'local_likeness',
           'default_model_path', 'load_beside_cells']

_LOG = logging.getLogger(__name__)

#: Version of the file written by :meth:`LocalLikenessModel.save`.
LIKENESS_MODEL_FORMAT_VERSION = 1
#: Largest model file :meth:`LocalLikenessModel.load` reads.
MAX_MODEL_FILE_BYTES = 64 * 1024 * 1024
_KIND = 'hdrrt_ros.local_likeness'

#: Levels of the stored quantiles of F̂.
_LEVELS = np.linspace(0.0, 1.0, 101)

_PARAM_ORDER = ('reference_step', 'min_speed', 'neighbours', 'bandwidth_quantile',
                'kappa_min', 'kappa_max', 'n_kappa', 'box_coverage', 'chunk')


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
        The file exists but is not a readable model of format version 1.
    """
    path = default_model_path(cells_file)
    return LocalLikenessModel.load(path) if path.is_file() else None


def _references(times: np.ndarray, q: np.ndarray, step: float,
                min_speed: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Arc-length resampling of one trajectory: points, unit tangents, speeds."""
    speed_t = np.linalg.norm(finite_difference_velocities(q, times), axis=1)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))]
    if s[-1] < 2 * step:
        n = q.shape[1]
        return np.empty((0, n)), np.empty((0, n)), np.empty(0)
    targets = np.arange(0.0, s[-1], step)
    # s is non-decreasing; keep strictly increasing knots for the interpolation
    keep = np.r_[True, np.diff(s) > 0]
    sk, qk, tk = s[keep], q[keep], times[keep]
    pts = np.column_stack([np.interp(targets, sk, qk[:, j]) for j in range(q.shape[1])])
    t_at = np.interp(targets, sk, tk)
    speeds = np.interp(t_at, times, speed_t)
    tang = np.gradient(pts, axis=0)
    norm = np.linalg.norm(tang, axis=1)
    ok = (norm > 0) & (speeds >= min_speed)
    return pts[ok], tang[ok] / norm[ok, None], speeds[ok]


def _log_vmf_norm(kappa: np.ndarray, p: int) -> np.ndarray:
    """Return log C_p(κ) of the von Mises–Fisher density on the unit sphere of R^p."""
    nu = p / 2.0 - 1.0
    # log I_ν(κ) = log ive(ν, κ) + κ (exponentially scaled Bessel function)
    log_bessel = np.log(ive(nu, kappa)) + kappa
    return nu * np.log(kappa) - (p / 2.0) * math.log(2 * math.pi) - log_bessel


class LocalLikenessModel:
    """Where and which way the operator moves in C; the index Q_L (module docstring).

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
    distance_quantiles_ : ndarray of shape (101,)
        Quantiles (levels 0, 0.01, …, 1) of F̂ [rad].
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
        trajectories one by one, h and κ by leaving one trajectory out.

        Raises
        ------
        InvalidProblemError
            No trajectory, inconsistent shapes, or no moving reference point.
        """
        p = self.params
        if not trajectories:
            raise InvalidProblemError('LocalLikenessModel.fit: no trajectory')
        pts, tang, spd, grp, allq = [], [], [], [], []
        for g, (times, q) in enumerate(trajectories):
            q = np.asarray(q, dtype=float)
            times = np.asarray(times, dtype=float)
            if q.ndim != 2 or (allq and q.shape[1] != allq[0].shape[1]):
                raise InvalidProblemError(f'trajectory {g}: positions of shape {q.shape}')
            allq.append(q)
            r, t, s = _references(times, q, p.reference_step, p.min_speed)
            pts.append(r)
            tang.append(t)
            spd.append(s)
            grp.append(np.full(len(r), g, dtype=np.intp))
        self.points_ = np.vstack(pts)
        self.tangents_ = np.vstack(tang)
        self.speeds_ = np.concatenate(spd)
        self.groups_ = np.concatenate(grp)
        n_ref = self.points_.shape[0]
        if n_ref < 2:
            raise InvalidProblemError(f'LocalLikenessModel.fit: {n_ref} moving reference '
                                      'points; expected at least 2')
        self.zero_order_ = ZeroOrderSynergies(box_coverage=p.box_coverage).fit(np.vstack(allq))
        self._fit_constants(len(trajectories))
        self._tree = cKDTree(self.points_)
        _LOG.debug('LocalLikenessModel: %d references, h = %.4g, κ = %.4g', n_ref,
                   self.bandwidth_, self.kappa_)
        return self

    def _fit_constants(self, n_groups: int) -> None:
        p = self.params
        groups = np.unique(self.groups_)
        if groups.size < 2:
            raise InvalidProblemError('LocalLikenessModel.fit: moving reference points in '
                                      f'{groups.size} trajectory; leaving one out needs 2')
        k = p.neighbours
        dist, cos = [], []
        for g in groups:
            own = self.groups_ == g
            if not np.any(~own):
                continue
            tree = cKDTree(self.points_[~own])
            kk = min(k, int(np.sum(~own)))
            d, idx = tree.query(self.points_[own], k=kk)
            d, idx = d.reshape(-1, kk), idx.reshape(-1, kk)
            others = self.tangents_[~own]
            dist.append(d)
            cos.append(np.einsum('ikn,in->ik', others[idx], self.tangents_[own]))
        dist_a = np.vstack([x[:, :min(x.shape[1] for x in dist)] for x in dist])
        cos_a = np.vstack([x[:, :dist_a.shape[1]] for x in cos])
        self.distance_quantiles_ = np.quantile(dist_a[:, 0], _LEVELS)
        h = float(np.quantile(dist_a[:, 0], p.bandwidth_quantile))
        if not h > 0:
            h = p.reference_step
        self.bandwidth_ = h
        w = np.exp(-0.5 * (dist_a / h) ** 2)
        near = w.sum(axis=1) > 1e-12
        w = w[near] / w[near].sum(axis=1, keepdims=True)
        cos_a = cos_a[near]
        n = self.points_.shape[1]
        grid = np.geomspace(p.kappa_min, max(p.kappa_max, p.kappa_min), p.n_kappa)
        # held-out log f(t) = log C_p(κ) + κ + log Σ_j k̃_j e^{κ (t·t_j − 1)}
        ll = [float(np.mean(np.log(np.sum(w * np.exp(kap * (cos_a - 1.0)), axis=1)
                                   + 1e-300))) + kap + float(_log_vmf_norm(np.array(kap), n))
              for kap in grid]
        self.kappa_ = float(grid[int(np.argmax(ll))])
        self.fit_notes_ = (f'leave-one-trajectory-out over {groups.size} trajectories: h = '
                           f'{p.bandwidth_quantile:g} quantile of {dist_a.shape[0]} held-out '
                           f'nearest distances; κ maximises the held-out vMF log-likelihood '
                           f'of {int(near.sum())} tangents (grid {p.kappa_min:g}–'
                           f'{p.kappa_max:g})')

    # -- queries ---------------------------------------------------------------
    def _check_fitted(self) -> None:
        if not hasattr(self, 'kappa_'):
            raise NotFittedError('LocalLikenessModel is not fitted: call fit() or load()')

    @property
    def n_joints(self) -> int:
        """Return the dimension n of the configurations the model describes."""
        self._check_fitted()
        return self.points_.shape[1]

    def score_samples(self, points: np.ndarray, directions: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per-sample terms at configurations x (M, n) moving along d (M, n).

        Returns
        -------
        score, proximity, direction, expected_speed : ndarrays of shape (M,)
            s_i, P_i, D_i of the module docstring and the kernel-weighted
            operator speed near x_i [rad/s].
        """
        self._check_fitted()
        x = np.atleast_2d(np.asarray(points, dtype=float))
        d = np.atleast_2d(np.asarray(directions, dtype=float))
        if x.shape != d.shape or x.shape[1] != self.n_joints:
            raise InvalidProblemError(f'points {x.shape} and directions {d.shape}: expected '
                                      f'equal shapes (M, {self.n_joints})')
        norm = np.linalg.norm(d, axis=1)
        d_hat = np.divide(d, norm[:, None], out=np.zeros_like(d), where=norm[:, None] > 0)
        m = x.shape[0]
        prox, dirn, speed = np.empty(m), np.empty(m), np.empty(m)
        k = min(self.params.neighbours, self.points_.shape[0])
        h2 = 2.0 * self.bandwidth_ ** 2
        for a in range(0, m, self.params.chunk):
            b = min(m, a + self.params.chunk)
            dist, idx = self._tree.query(x[a:b], k=k)
            dist, idx = dist.reshape(b - a, k), idx.reshape(b - a, k)
            # k_ij = exp(−r_ij² / 2h²), P_i = 1 − F̂(r_(1))
            w = np.exp(-dist ** 2 / h2)
            prox[a:b] = 1.0 - np.interp(dist[:, 0], self.distance_quantiles_, _LEVELS)
            cos = np.einsum('ikn,in->ik', self.tangents_[idx], d_hat[a:b])
            # D_i = Σ k_ij e^{κ(d_i·t_j − 1)} / Σ k_ij
            wsum = w.sum(axis=1)
            num = np.sum(w * np.exp(self.kappa_ * (cos - 1.0)), axis=1)
            dirn[a:b] = np.divide(num, wsum, out=np.zeros(b - a), where=wsum > 0)
            speed[a:b] = np.divide(np.sum(w * self.speeds_[idx], axis=1), wsum,
                                   out=np.full(b - a, np.nan), where=wsum > 0)
        dirn[norm == 0] = 0.0
        return prox * dirn, prox, dirn, speed

    # -- persistence -----------------------------------------------------------
    def save(self, path: str | Path) -> None:
        """Store the model in a ``.npz`` file (no pickle; format version 1).

        Arrays (n = joints, N = references): ``version`` (1), ``kind``
        (``'hdrrt_ros.local_likeness'``), ``points``, ``tangents`` (N, n),
        ``speeds``, ``groups`` (N,), ``bandwidth``, ``kappa`` (),
        ``distance_quantiles`` (101,) of F̂, the box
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
                 kappa=np.array(self.kappa_), distance_quantiles=self.distance_quantiles_,
                 barycenter=zo.barycenter_, axes=zo.axes_,
                 variances=zo.variances_, box_coverage=np.array(zo.box_coverage),
                 params=np.array([float(getattr(self.params, f)) for f in _PARAM_ORDER]),
                 fit_notes=np.array(self.fit_notes_))

    @classmethod
    def load(cls, path: str | Path) -> 'LocalLikenessModel':
        """Load a model stored by :meth:`save`; errors name the file and the key."""
        try:
            size = Path(path).stat().st_size
            if size > MAX_MODEL_FILE_BYTES:
                raise InvalidProblemError(f'{path}: {size} bytes; a likeness model file is '
                                          f'expected to be at most {MAX_MODEL_FILE_BYTES}')
            if zipfile.is_zipfile(path):
                with zipfile.ZipFile(path) as archive:
                    unpacked = sum(info.file_size for info in archive.infolist())
                if unpacked > 4 * MAX_MODEL_FILE_BYTES:
                    raise InvalidProblemError(f'{path}: its arrays unpack to {unpacked} '
                                              'bytes')
            with np.load(path, allow_pickle=False) as data:
                d = {k: data[k] for k in data.files}
        except (OSError, ValueError, zipfile.BadZipFile, EOFError) as err:
            raise InvalidProblemError(f'{path}: not a readable likeness model ({err})') from err
        if str(d.get('kind', '')) != _KIND:
            raise InvalidProblemError(f'{path}: not a local likeness model file (kind '
                                      f'{str(d.get("kind", "missing"))!r})')
        version = int(d['version']) if 'version' in d and d['version'].shape == () else None
        if version != LIKENESS_MODEL_FORMAT_VERSION:
            raise InvalidProblemError(
                f'{path}: likeness model format version {version}; this hdrrt_ros reads '
                f'version {LIKENESS_MODEL_FORMAT_VERSION} (re-create it with hdrrt_validate '
                '--save-model)')
        required = ('points', 'tangents', 'speeds', 'groups', 'bandwidth', 'kappa',
                    'distance_quantiles',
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
        self.points_, self.tangents_ = d['points'], d['tangents']
        self.speeds_, self.groups_ = d['speeds'], d['groups']
        self.bandwidth_, self.kappa_ = float(d['bandwidth']), float(d['kappa'])
        self.distance_quantiles_ = d['distance_quantiles']
        if self.distance_quantiles_.shape != _LEVELS.shape:
            raise InvalidProblemError(f'{path}: distance_quantiles of shape '
                                      f'{self.distance_quantiles_.shape}; expected (101,)')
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
        s_i ∈ [0, 1] (what a viewer colours the path by).
    proximity, direction : ndarrays of shape (M,)
        P_i and D_i.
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
    """

    q_l: float
    points: np.ndarray
    sample_score: np.ndarray
    proximity: np.ndarray
    direction: np.ndarray
    expected_speed: np.ndarray
    segment: np.ndarray
    segment_score: np.ndarray
    outside_fraction: float
    length: float


def evaluate_local_likeness(path: np.ndarray, model: LocalLikenessModel, *,
                            step: float | None = DEFAULT_STEP) -> LocalLikenessReport:
    r"""Q_L of a piecewise-linear path with its per-sample scores (module docstring).

    .. math::

        Q_L = \frac{1}{L}\sum_i w_i\, P_i D_i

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
    # midpoint of piece j of segment i: q_i + (j + ½)/pieces · Δq_i
    points = path[owner] + ((j + 0.5) / per)[:, None] * delta[owner]
    weight = seg_len[owner] / per
    score, prox, dirn, speed = model.score_samples(points, delta[owner])
    sums = np.bincount(owner, weights=score * weight, minlength=delta.shape[0])
    seg_score = np.full(delta.shape[0], np.nan)
    seg_score[moving] = sums[moving] / seg_len[moving]
    q_l = float(np.sum(score * weight) / np.sum(weight))
    inside = np.asarray(model.zero_order_.in_box(points), dtype=bool).reshape(-1)
    outside = float(np.sum(weight[~inside]) / np.sum(weight))
    return LocalLikenessReport(min(1.0, max(0.0, q_l)), points, score, prox, dirn, speed,
                               owner, seg_score, outside, length)


def local_likeness(path: np.ndarray, model: LocalLikenessModel, *,
                   step: float | None = DEFAULT_STEP) -> float:
    """Return the local likeness index Q_L ∈ [0, 1] of a joint path (module docstring)."""
    return evaluate_local_likeness(path, model, step=step).q_l

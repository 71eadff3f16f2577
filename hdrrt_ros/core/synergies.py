"""Zero- and first-order synergies, the box B(⁰S_G) and its cells (Sec. III-B of [1]).

* Zero-order synergies ⁰S: PCA of configuration samples (barycenter b, axes
  u_j sorted by decreasing variance). B_k is spanned by the first k axes,
  k being the smallest number whose cumulative variance reaches 95 % of the
  total (Sec. IV-C). The box B(⁰S_G) is b ± λ σ_j along every axis, λ chosen
  so that the box holds ``box_coverage`` of a Gaussian:
  λ = Φ⁻¹((1 + coverage^{1/m}) / 2).
* First-order synergies ¹S(μ, Σ): mean and covariance of velocity samples.
* Cells: a kd-tree over B(⁰S_G) with axis-aligned midpoint splits in ⁰S
  coordinates, after [39] of [1]. A cell is split along the axis whose
  halves differ most, when each half keeps ≥ ``min_samples_per_dim``·m
  samples and their first-order bases differ significantly: the angle
  between the mean velocities μ_a, μ_b exceeds ``split_angle_deg`` (counted
  only when both means stand clear of the origin, ρ of Eq. (10) below
  ``max_rho``), or the shape distance √(m/2)·‖Σ_a/tr Σ_a − Σ_b/tr Σ_b‖_F of
  the covariances exceeds ``split_shape``. (For trace-normalised m×m
  covariances a given relative change of the eigenvalues moves the Frobenius
  norm by ∝ 1/√m; the factor √(m/2) makes the threshold mean the same shape
  change in any dimension, and is 1 for the planar motions of Fig. 2. Without
  it the 12-D free movements gave one cell: 0.16–0.36 at the root.) The
  defaults split the ray-shaped motion of Fig. 2 into 2 cells and the
  elliptic one into 8, and are used unchanged on real data.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
[39] N. García, J. Rosell, R. Suárez, "Motion planning using first-order
     synergies", IROS 2015.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
import logging
import math
from pathlib import Path
from statistics import NormalDist
from typing import Sequence
import zipfile

import numpy as np

from .errors import InvalidParameterError, InvalidProblemError, NotFittedError
from .params import ParamsBase, param
from .space import ConfigurationSpace, PlanningSpace

__all__ = ['CELLS_FORMAT_VERSION', 'ZeroOrderSynergies', 'FirstOrderBasis', 'CellParams',
           'SynergyCells', 'finite_difference_velocities', 'box_scale', 'fit_cells',
           'load_bounded_npz']

_LOG = logging.getLogger(__name__)


#: Version of the cells file written by :meth:`SynergyCells.save`.
CELLS_FORMAT_VERSION = 1
#: Largest cells file :meth:`SynergyCells.load` reads (the shipped one: 53 kB).
MAX_CELLS_FILE_BYTES = 64 * 1024 * 1024


def box_scale(coverage: float, m: int) -> float:
    """λ such that b ± λσ_j (m axes) holds ``coverage`` of a Gaussian.

    Each axis must hold coverage^{1/m}: λ = Φ⁻¹((1 + coverage^{1/m}) / 2)
    (≈ 2.24 for m = 2 and ≈ 2.86 for m = 12 at 95 %).
    """
    return NormalDist().inv_cdf((1.0 + coverage ** (1.0 / m)) / 2.0)


def _check_samples(x: np.ndarray, what: str, n: int | None = None) -> np.ndarray:
    try:
        x = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as err:
        raise InvalidProblemError(f'{what}: not numeric ({err})') from err
    if x.ndim != 2 or (n is not None and x.shape[1] != n):
        raise InvalidProblemError(
            f'{what} has shape {x.shape}; expected (n_samples, {n or "n_joints"})')
    if not np.all(np.isfinite(x)):
        rows = np.flatnonzero(~np.all(np.isfinite(x), axis=1))
        raise InvalidProblemError(f'{what} has non-finite values in rows {rows[:5].tolist()}')
    return x


def finite_difference_velocities(positions: np.ndarray, times: np.ndarray,
                                 smoothing_window: int = 1) -> np.ndarray:
    """Joint velocities of a time-stamped trajectory (central differences).

    Central differences inside, one-sided at the ends (``np.gradient`` with
    the sample times, so uneven sampling is handled). With
    ``smoothing_window`` > 1 the positions are first low-pass filtered by a
    centred moving average of that many samples (edges use the available
    samples).

    Parameters
    ----------
    positions : ndarray of shape (n_samples, n)
        Configurations [rad].
    times : ndarray of shape (n_samples,)
        Strictly increasing sample times [s].
    smoothing_window : int
        Moving-average length (odd; 1 = no filtering).
    """
    positions = _check_samples(positions, 'positions')
    times = np.asarray(times, dtype=float).reshape(-1)
    if times.size != positions.shape[0] or positions.shape[0] < 2:
        raise InvalidProblemError(
            f'times has {times.size} values for {positions.shape[0]} positions; '
            'expected one time per sample and at least 2 samples')
    if not np.all(np.diff(times) > 0):
        raise InvalidProblemError('times must be strictly increasing')
    if smoothing_window < 1 or smoothing_window % 2 == 0:
        raise InvalidParameterError(f'smoothing_window={smoothing_window}: expected odd >= 1')
    if smoothing_window > 1:
        kernel = np.ones(smoothing_window)
        counts = np.convolve(np.ones(len(times)), kernel, mode='same')
        positions = np.column_stack([np.convolve(c, kernel, mode='same') / counts
                                     for c in positions.T])
    return np.gradient(positions, times, axis=0)


class ZeroOrderSynergies:
    """PCA of configuration samples: the zero-order basis ⁰S and B(⁰S_G).

    Parameters
    ----------
    variance_threshold : float
        Cumulative explained variance that fixes k (0.95 in [1]).
    box_coverage : float
        Gaussian mass the box B(⁰S_G) holds (0.95).

    Attributes
    ----------
    barycenter_ : ndarray of shape (n,)
    axes_ : ndarray of shape (n, n)
        Columns u_j, sorted by decreasing variance, signs fixed so that the
        largest-magnitude entry of each axis is positive (deterministic).
    variances_ : ndarray of shape (n,)
    explained_variance_ratio_ : ndarray of shape (n,)
    n_components_ : int
        k of B_k.
    box_half_widths_ : ndarray of shape (n,)
        λ σ_j.
    """

    def __init__(self, *, variance_threshold: float = 0.95, box_coverage: float = 0.95) -> None:
        if not 0.0 < variance_threshold <= 1.0:
            raise InvalidParameterError(
                f'variance_threshold={variance_threshold!r}: expected in (0, 1]')
        if not 0.0 < box_coverage < 1.0:
            raise InvalidParameterError(f'box_coverage={box_coverage!r}: expected in (0, 1)')
        self.variance_threshold = variance_threshold
        self.box_coverage = box_coverage

    def fit(self, configurations: np.ndarray) -> 'ZeroOrderSynergies':
        """Fit ⁰S to configuration samples of shape (n_samples, n)."""
        x = _check_samples(configurations, 'configurations')
        if x.shape[0] < 2:
            raise InvalidProblemError('configurations: need at least 2 samples for PCA')
        m = x.shape[1]
        b = x.mean(axis=0)
        cov = np.cov(x - b, rowvar=False).reshape(m, m)
        variances, axes = np.linalg.eigh(cov)
        order = np.argsort(variances)[::-1]
        variances = np.maximum(variances[order], 0.0)
        axes = axes[:, order]
        # svd_flip-like sign convention: largest |entry| of each axis positive
        signs = np.sign(axes[np.argmax(np.abs(axes), axis=0), np.arange(m)])
        axes = axes * np.where(signs == 0, 1.0, signs)
        total = variances.sum()
        ratio = variances / total if total > 0 else np.full(m, 1.0 / m)
        k = int(np.searchsorted(np.cumsum(ratio), self.variance_threshold - 1e-12) + 1)
        self.barycenter_ = b
        self.axes_ = axes
        self.variances_ = variances
        self.explained_variance_ratio_ = ratio
        self.n_components_ = min(k, m)
        self.box_scale_ = box_scale(self.box_coverage, m)
        self.box_half_widths_ = self.box_scale_ * np.sqrt(variances)
        return self

    def _check_fitted(self) -> None:
        if not hasattr(self, 'axes_'):
            raise NotFittedError('ZeroOrderSynergies is not fitted: call fit() first')

    def transform(self, q: np.ndarray) -> np.ndarray:
        """Map configurations (…, n) to ⁰S coordinates c = (q − b) U."""
        self._check_fitted()
        return (np.asarray(q, dtype=float) - self.barycenter_) @ self.axes_

    def inverse_transform(self, c: np.ndarray) -> np.ndarray:
        """Map ⁰S coordinates (…, k ≤ n) back to configurations q = b + U c."""
        self._check_fitted()
        c = np.asarray(c, dtype=float)
        return self.barycenter_ + c @ self.axes_[:, :c.shape[-1]].T

    def in_box(self, q: np.ndarray) -> np.ndarray | bool:
        """Tell whether configurations lie in B(⁰S_G)."""
        c = self.transform(q)
        inside = np.all(np.abs(c) <= self.box_half_widths_ + 1e-12, axis=-1)
        return bool(inside) if np.ndim(inside) == 0 else inside

    def subspace(self, configuration_space: ConfigurationSpace,
                 k: int | None = None) -> PlanningSpace:
        """Return the planning subspace B_k: q = b + Σ_{j≤k} c_j u_j, c in the box.

        Parameters
        ----------
        configuration_space : ConfigurationSpace
            Joint space the subspace lives in (limits are checked in C).
        k : int, optional
            Number of synergies; ``n_components_`` (95 % variance) by default.
        """
        self._check_fitted()
        k = self.n_components_ if k is None else int(k)
        if not 1 <= k <= self.axes_.shape[0]:
            raise InvalidParameterError(f'k={k}: expected 1 <= k <= {self.axes_.shape[0]}')
        hw = np.maximum(self.box_half_widths_[:k], 1e-9)
        return PlanningSpace(configuration_space, origin=self.barycenter_,
                             basis=self.axes_[:, :k], lower=-hw, upper=hw, name=f'B_{k}')


@dataclass(frozen=True)
class FirstOrderBasis:
    """A first-order basis ¹S(μ, Σ): mean and covariance of velocity samples.

    Attributes
    ----------
    mean : ndarray of shape (n,)
        μ [rad/s].
    covariance : ndarray of shape (n, n)
        Σ, regularised: Σ + ε I with ε = ``regularization``·tr(Σ)/n (and a
        tiny absolute floor) so that Σ⁻¹ of Eq. (11) exists.
    n_samples : int
    """

    mean: np.ndarray
    covariance: np.ndarray
    n_samples: int

    @classmethod
    def from_velocities(cls, velocities: np.ndarray,
                        regularization: float = 1e-6) -> 'FirstOrderBasis':
        """Estimate μ and the regularised Σ from velocity samples (N, n)."""
        v = np.asarray(velocities, dtype=float)
        n = v.shape[1]
        mu = v.mean(axis=0)
        cov = np.cov(v, rowvar=False).reshape(n, n) if v.shape[0] > 1 else np.zeros((n, n))
        eps = regularization * max(float(np.trace(cov)) / n, 0.0) + 1e-12
        return cls(mu, cov + eps * np.eye(n), int(v.shape[0]))


_PARAM_ORDER = ('split_angle_deg', 'split_shape', 'max_rho', 'min_samples_per_dim',
                'max_depth', 'regularization', 'min_speed', 'box_coverage')


@dataclass(frozen=True)
class CellParams(ParamsBase):
    """Parameters of the first-order cell decomposition of B(⁰S_G)."""

    split_angle_deg: float = param(40.0, 0.0, 180.0,
                                   'split when the mean velocities differ by more [deg]')
    split_shape: float = param(0.5, 0.0, 10.0, 'split when the normalised covariances differ '
                               'by more (√(m/2)·Frobenius norm)')
    max_rho: float = param(0.5, 0.0, 1.0, 'the mean-direction test needs ρ (Eq. 10) below '
                           'this in both halves')
    min_samples_per_dim: int = param(10, 1, 100_000, 'a cell keeps >= this × m samples')
    max_depth: int = param(12, 0, 64, 'maximum depth of the kd-tree')
    regularization: float = param(1e-6, 0.0, 1.0, 'ridge on Σ relative to tr(Σ)/m')
    min_speed: float = param(1e-9, 0.0, 1e6, 'velocity samples slower than this are ignored '
                             '[rad/s]: η is undefined for v = 0')
    box_coverage: float = param(0.95, 1e-6, 0.999999, 'Gaussian mass held by B(⁰S_G)')


def load_bounded_npz(path: str | Path, max_bytes: int, what: str) -> dict[str, np.ndarray]:
    """Return the arrays of the ``.npz`` file ``path``, read within bounds.

    A file above ``max_bytes``, or whose arrays would decompress to more
    than 4 times that, is refused before reading; pickled objects are never
    loaded.

    Raises
    ------
    InvalidProblemError
        Naming the file: too large, or not a readable ``what``.
    """
    try:
        size = Path(path).stat().st_size
        if size > max_bytes:
            raise InvalidProblemError(f'{path}: {size} bytes; a {what} is expected to be at '
                                      f'most {max_bytes} bytes')
        if zipfile.is_zipfile(path):
            with zipfile.ZipFile(path) as archive:
                unpacked = sum(info.file_size for info in archive.infolist())
            if unpacked > 4 * max_bytes:
                raise InvalidProblemError(f'{path}: its arrays unpack to {unpacked} bytes; '
                                          f'expected at most {4 * max_bytes}')
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as err:
        raise InvalidProblemError(f'{path}: not a readable {what} ({err})') from err


class SynergyCells:
    """Cells of B(⁰S_G), each with its first-order basis; FOSBASIS(q) of Alg. 2.

    Parameters
    ----------
    params : CellParams, optional

    Attributes
    ----------
    zero_order_ : ZeroOrderSynergies
        ⁰S_G of the position samples (defines the box and the split axes).
    cells_ : list of (lower, upper, FirstOrderBasis)
        Leaves: bounds in ⁰S coordinates and basis.
    n_cells_ : int
    """

    def __init__(self, params: CellParams | None = None) -> None:
        self.params = params or CellParams()

    # -- fitting ---------------------------------------------------------------
    def fit(self, positions: np.ndarray, velocities: np.ndarray) -> 'SynergyCells':
        """Decompose B(⁰S_G) of ``positions`` using the ``velocities`` at them.

        Parameters
        ----------
        positions : ndarray of shape (N, n)
            Configuration samples q_t [rad].
        velocities : ndarray of shape (N, n)
            Velocity samples q̇_t at the same instants [rad/s].
        """
        q = _check_samples(positions, 'positions')
        v = _check_samples(velocities, 'velocities', q.shape[1])
        if v.shape[0] != q.shape[0]:
            raise InvalidProblemError(
                f'{v.shape[0]} velocity samples for {q.shape[0]} positions; expected equal')
        p = self.params
        self.zero_order_ = ZeroOrderSynergies(box_coverage=p.box_coverage).fit(q)
        c = self.zero_order_.transform(q)
        hw = self.zero_order_.box_half_widths_
        moving = np.linalg.norm(v, axis=1) > p.min_speed
        inside = np.all(np.abs(c) <= hw + 1e-12, axis=1) & moving
        c, v = c[inside], v[inside]
        m = q.shape[1]
        self._min_samples = p.min_samples_per_dim * m
        if c.shape[0] < self._min_samples:
            raise InvalidProblemError(
                f'only {c.shape[0]} moving samples inside B(⁰S_G); expected at least '
                f'{self._min_samples} (min_samples_per_dim × n)')
        # kd-tree as flat arrays: split axis (−1 = leaf), split value, children, leaf id
        self._axis: list[int] = []
        self._value: list[float] = []
        self._left: list[int] = []
        self._right: list[int] = []
        self._leaf: list[int] = []
        self.cells_: list[tuple[np.ndarray, np.ndarray, FirstOrderBasis]] = []
        self._build(c, v, -hw.copy(), hw.copy(), 0)
        self._finalise()
        _LOG.debug('SynergyCells: %d cells from %d samples', self.n_cells_, c.shape[0])
        return self

    def _basis(self, v: np.ndarray) -> FirstOrderBasis:
        return FirstOrderBasis.from_velocities(v, self.params.regularization)

    def _difference(self, a: FirstOrderBasis, b: FirstOrderBasis) -> float:
        """How much two first-order bases differ, in units of the split thresholds (> 1: split)."""
        p = self.params
        score = 0.0
        if _rho(a) < p.max_rho and _rho(b) < p.max_rho:
            cos = float(a.mean @ b.mean) / (np.linalg.norm(a.mean) * np.linalg.norm(b.mean))
            angle = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
            score = angle / p.split_angle_deg if p.split_angle_deg > 0 else np.inf
        ta, tb = np.trace(a.covariance), np.trace(b.covariance)
        if ta > 0 and tb > 0:
            m = a.covariance.shape[0]
            shape = math.sqrt(m / 2.0) * np.linalg.norm(a.covariance / ta - b.covariance / tb)
            score = max(score, shape / p.split_shape if p.split_shape > 0 else np.inf)
        return score

    def _build(self, c: np.ndarray, v: np.ndarray, lower: np.ndarray, upper: np.ndarray,
               depth: int) -> int:
        node = len(self._axis)
        self._axis.append(-1)
        self._value.append(0.0)
        self._left.append(-1)
        self._right.append(-1)
        self._leaf.append(-1)
        best = None
        if depth < self.params.max_depth and c.shape[0] >= 2 * self._min_samples:
            for axis in range(c.shape[1]):
                mid = 0.5 * (lower[axis] + upper[axis])
                left = c[:, axis] < mid
                n_left = int(left.sum())
                if min(n_left, c.shape[0] - n_left) < self._min_samples:
                    continue
                score = self._difference(self._basis(v[left]), self._basis(v[~left]))
                if best is None or score > best[0]:
                    best = (score, axis, mid, left)
        if best is None or best[0] <= 1.0:
            self._leaf[node] = len(self.cells_)
            self.cells_.append((lower.copy(), upper.copy(), self._basis(v)))
            return node
        _, axis, mid, left = best
        self._axis[node] = axis
        self._value[node] = mid
        up_l = upper.copy()
        up_l[axis] = mid
        lo_r = lower.copy()
        lo_r[axis] = mid
        self._left[node] = self._build(c[left], v[left], lower, up_l, depth + 1)
        self._right[node] = self._build(c[~left], v[~left], lo_r, upper, depth + 1)
        return node

    def _finalise(self) -> None:
        self._axis_a = np.asarray(self._axis, dtype=np.intp)
        self._value_a = np.asarray(self._value)
        self._left_a = np.asarray(self._left, dtype=np.intp)
        self._right_a = np.asarray(self._right, dtype=np.intp)
        self._leaf_a = np.asarray(self._leaf, dtype=np.intp)
        self.n_cells_ = len(self.cells_)
        self._means = np.stack([b.mean for _, _, b in self.cells_])
        self._covs = np.stack([b.covariance for _, _, b in self.cells_])

    # -- queries ---------------------------------------------------------------
    def _check_fitted(self) -> None:
        if not hasattr(self, 'n_cells_'):
            raise NotFittedError('SynergyCells is not fitted: call fit() or load() first')

    @property
    def n_joints(self) -> int:
        """Return the dimension n of the configurations the cells describe."""
        self._check_fitted()
        return self.zero_order_.barycenter_.size

    def locate(self, q: np.ndarray) -> np.ndarray:
        """Return the cell index of each configuration (m, n), −1 outside B(⁰S_G)."""
        self._check_fitted()
        q = np.atleast_2d(np.asarray(q, dtype=float))
        c = self.zero_order_.transform(q)
        inside = np.all(np.abs(c) <= self.zero_order_.box_half_widths_ + 1e-12, axis=1)
        node = np.zeros(q.shape[0], dtype=np.intp)
        active = np.flatnonzero(inside)
        while active.size:
            ax = self._axis_a[node[active]]
            internal = ax >= 0
            active = active[internal]
            if not active.size:
                break
            ax = ax[internal]
            go_left = c[active, ax] < self._value_a[node[active]]
            node[active] = np.where(go_left, self._left_a[node[active]],
                                    self._right_a[node[active]])
        out = self._leaf_a[node]
        out[~inside] = -1
        return out

    def basis(self, q: np.ndarray) -> FirstOrderBasis | None:
        """Return FOSBASIS(q) of Alg. 2 of [1]: the basis of q's cell, None outside."""
        i = int(self.locate(np.asarray(q, dtype=float)[None])[0])
        return None if i < 0 else self.cells_[i][2]

    # -- persistence -----------------------------------------------------------
    def save(self, path: str | Path) -> None:
        """Store the fitted cells in a ``.npz`` file (no pickle; format version 1).

        Arrays (m = joints, L = cells, N = tree nodes): ``version`` (1),
        ``barycenter`` (m,), ``axes`` (m, m, columns u_j), ``variances`` (m,)
        and ``box_coverage`` () of ⁰S_G; the kd-tree ``axis``, ``value``,
        ``left``, ``right``, ``leaf`` (N,) (split axis in ⁰S coordinates,
        split value, children, leaf index or −1); per cell ``lower``,
        ``upper`` (L, m) box bounds in ⁰S coordinates, ``means`` (L, m) and
        ``covs`` (L, m, m) of the first-order basis (μ, Σ of Eqs. 9–12),
        ``counts`` (L,) samples; ``params`` the :class:`CellParams` values in
        the order of ``_PARAM_ORDER``. :meth:`load` refuses other versions.
        """
        self._check_fitted()
        zo = self.zero_order_
        np.savez(path, version=np.array(CELLS_FORMAT_VERSION), barycenter=zo.barycenter_,
                 axes=zo.axes_,
                 variances=zo.variances_, box_coverage=np.array(zo.box_coverage),
                 axis=self._axis_a, value=self._value_a, left=self._left_a,
                 right=self._right_a, leaf=self._leaf_a,
                 lower=np.stack([lo for lo, _, _ in self.cells_]),
                 upper=np.stack([up for _, up, _ in self.cells_]),
                 means=self._means, covs=self._covs,
                 counts=np.array([b.n_samples for _, _, b in self.cells_]),
                 params=np.array([getattr(self.params, f) for f in _PARAM_ORDER]))

    @classmethod
    def load(cls, path: str | Path) -> 'SynergyCells':
        """Load cells stored by :meth:`save`; errors name the file and the key.

        Files above :data:`MAX_CELLS_FILE_BYTES`, or whose arrays would
        decompress to more than 4 times that, are refused before reading.
        """
        d = load_bounded_npz(path, MAX_CELLS_FILE_BYTES, 'cells file')
        required = ('barycenter', 'axes', 'variances', 'box_coverage', 'axis', 'value', 'left',
                    'right', 'leaf', 'lower', 'upper', 'means', 'covs', 'counts', 'params')
        missing = [k for k in required if k not in d]
        if missing:
            raise InvalidProblemError(f'{path}: cells file lacks {missing}')
        version = int(d['version']) if 'version' in d and d['version'].shape == () else None
        if version != CELLS_FORMAT_VERSION:
            raise InvalidProblemError(f'{path}: cells file format version {version}; this '
                                      f'hdrrt_ros reads version {CELLS_FORMAT_VERSION} '
                                      '(re-create it with synergy_report --cells)')
        pv = d['params']
        if pv.shape != (len(_PARAM_ORDER),):
            raise InvalidProblemError(f'{path}: params has shape {pv.shape}; expected '
                                      f'({len(_PARAM_ORDER)},)')
        kinds = {f.name: type(f.default) for f in fields(CellParams)}
        self = cls(CellParams(**{k: kinds[k](x) for k, x in zip(_PARAM_ORDER, pv)}))
        zo = ZeroOrderSynergies(box_coverage=float(d['box_coverage']))
        zo.barycenter_, zo.axes_, zo.variances_ = d['barycenter'], d['axes'], d['variances']
        total = zo.variances_.sum()
        zo.explained_variance_ratio_ = zo.variances_ / total
        zo.n_components_ = int(np.searchsorted(np.cumsum(zo.explained_variance_ratio_),
                                               zo.variance_threshold - 1e-12) + 1)
        zo.box_scale_ = box_scale(zo.box_coverage, zo.axes_.shape[0])
        zo.box_half_widths_ = zo.box_scale_ * np.sqrt(zo.variances_)
        self.zero_order_ = zo
        self._axis, self._value = list(d['axis']), list(d['value'])
        self._left, self._right, self._leaf = list(d['left']), list(d['right']), list(d['leaf'])
        self.cells_ = [(lo, up, FirstOrderBasis(mu, cov, int(n))) for lo, up, mu, cov, n in
                       zip(d['lower'], d['upper'], d['means'], d['covs'], d['counts'])]
        self._finalise()
        return self


def _rho(basis: FirstOrderBasis) -> float:
    """ρ of Eq. (10) of [1]: 1 at μ = 0, → 0 as μ leaves the origin."""
    mm = float(basis.mean @ basis.mean)
    s = float(basis.mean @ basis.covariance @ basis.mean)
    if mm == 0.0:
        return 1.0
    return 0.0 if s <= 0.0 else 1.0 - math.erf(mm / math.sqrt(2.0 * s))


def fit_cells(trajectories: Sequence[tuple[np.ndarray, np.ndarray]],
              params: CellParams | None = None, smoothing_window: int = 1) -> SynergyCells:
    """Fit cells to time-stamped trajectories ``[(times (N,), positions (N, n)), …]``."""
    qs, vs = [], []
    for times, positions in trajectories:
        qs.append(np.asarray(positions, dtype=float))
        vs.append(finite_difference_velocities(positions, times, smoothing_window))
    return SynergyCells(params).fit(np.vstack(qs), np.vstack(vs))

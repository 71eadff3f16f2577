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
import logging
from typing import Sequence

import numpy as np

from .errors import InvalidProblemError
from .params import ParamsBase, param
from .scene import Scene, SceneGradient, SceneQuery

try:
    from . import _polyline
except ImportError as err:            # pragma: no cover - depends on the build
    _polyline = None
    _KERNEL_IMPORT_ERROR = err

__all__ = ['PotentialFieldParams', 'PotentialField', 'FieldEvaluation',
           'Polylines', 'simplify_polyline', 'kernel_available']

_LOG = logging.getLogger(__name__)
#: Segments per chunk of the kernel's layout (``LANES`` in ``_polyline.c``).
_LANES = 8


def kernel_available() -> bool:
    """Whether the compiled point–polyline kernel ``hdrrt_ros.core._polyline`` imports."""
    return _polyline is not None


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
    path_tolerance: float = param(
        1e-9, 0.0, 1.0, 'drop demonstration samples within this distance of the segment '
        'joining their neighbours [rad]; d(q, P_i) changes by at most this much')


@dataclass(frozen=True)
class FieldEvaluation:
    """V at a batch of configurations together with their validity.

    Attributes
    ----------
    value : ndarray of shape (m,)
        V(q) of Eq. (2), with colliding pairs taken at distance 0.
    valid : ndarray of shape (m,), bool
        Whether each configuration is collision-free (scene only).
    clearance : ndarray of shape (m,) or None
        The scene's minimum distance over its collision pairs [m].
    group_clearance : ndarray of shape (m, n_groups) or None
        The scene's minimum distance per group of collision pairs [m], when
        it reports them (:attr:`SceneQuery.group_clearance`).
    """

    value: np.ndarray
    valid: np.ndarray
    clearance: np.ndarray | None = None
    group_clearance: np.ndarray | None = None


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


def simplify_polyline(p: np.ndarray, tolerance: float) -> np.ndarray:
    """Drop interior samples that lie within ``tolerance`` of the kept polyline.

    A greedy pass: sample i is dropped when every skipped sample stays within
    ``tolerance`` of the segment from the last kept sample to sample i + 1.
    With the default tolerance (1e-9 rad) only collinear samples go, so
    d(q, P_i) is unchanged; a larger tolerance bounds the change of d by it.
    """
    if len(p) <= 2:
        return p
    keep = [0]
    anchor = 0
    for i in range(1, len(p) - 1):
        a, b = p[anchor], p[i + 1]
        ab = b - a
        inner = p[anchor + 1:i + 1]
        denom = float(ab @ ab)
        t = np.clip((inner - a) @ ab / denom, 0.0, 1.0) if denom > 0 else np.zeros(len(inner))
        err = np.linalg.norm(inner - a - t[:, None] * ab, axis=1)
        if np.any(err > tolerance):
            keep.append(i)
            anchor = i
    keep.append(len(p) - 1)
    return p[keep]


class Polylines:
    """Demonstration polylines with the per-segment terms precomputed.

    d(q, P_i) of Eq. (4) of [1], the distance from a configuration to the
    nearest segment of each path, and the closest point, for batches of
    configurations: in the compiled kernel ``hdrrt_ros.core._polyline`` when
    it is built (``make build``), else in numpy. Both evaluate the same
    expression operation by operation (:meth:`distances`); they differ only
    in the summation order of the dot products 2D·q and 2a·q, which numpy
    leaves to the BLAS (its kernels differ between CPUs) and the kernel
    makes in index order with one fused multiply-add per term (as OpenBLAS's
    gemm does on x86-64 with FMA; not its gemv, numpy's path for a single
    configuration). So the squared distances agree to the rounding of those
    sums and the minimising segment is the same except between segments
    within that rounding of each other (both take the first of equal
    values); a row's kernel result does not depend on the batch it is in.
    The kernel's pruning is exact: a chunk of eight segments is skipped
    only when its bounding box proves that none of them can give the
    minimum or tie with it, so pruned and unpruned kernel results are the
    same bit for bit. A batch with a non-finite value goes to numpy.

    Parameters
    ----------
    paths : sequence of ndarray of shape (n_samples, n)
        The polylines P_i; a single-sample path is a point.
    kernel : bool, optional
        True: the compiled kernel (InvalidProblemError if it is not built);
        False: numpy; None (default): the kernel when it is built, else numpy
        (logged at DEBUG with the import error). :attr:`backend` says which.
    prune : bool
        Let the kernel skip chunks by their bounding boxes (the same result;
        False is for checks).

    Attributes
    ----------
    backend : {'kernel', 'numpy'}
        Which implementation answers.
    """

    def __init__(self, paths: Sequence[np.ndarray], kernel: bool | None = None,
                 prune: bool = True) -> None:
        seg_a, seg_b, owner = [], [], []
        for i, p in enumerate(paths):
            seg_a.append(p[:-1] if len(p) > 1 else p)
            seg_b.append(p[1:] if len(p) > 1 else p)
            owner.append(np.full(len(seg_a[-1]), i))
        self.n_paths = len(paths)
        self.seg_a = np.concatenate(seg_a)
        self.seg_b = np.concatenate(seg_b)
        self.owner = np.concatenate(owner)
        self.d_vec = self.seg_b - self.seg_a                        # D = b − a
        self.dd = np.einsum('ij,ij->i', self.d_vec, self.d_vec)      # |D|²
        self.inv_dd = np.divide(1.0, self.dd, out=np.zeros_like(self.dd),
                                where=self.dd > 0.0)
        self.a_d = np.einsum('ij,ij->i', self.seg_a, self.d_vec)     # a·D
        self.aa = np.einsum('ij,ij->i', self.seg_a, self.seg_a)      # |a|²
        self.starts = np.flatnonzero(np.r_[True, self.owner[1:] != self.owner[:-1]])
        # per-segment terms as columns: the distance matrix is laid out
        # (n_segments, m), so the minimum over each path's segments is a
        # reduction over contiguous rows
        self._dd_col = self.dd[:, None]
        self._aa_col = self.aa[:, None]
        # 2D, 2 a·D, 2a and 1/(2|D|²): scaling by 2 is exact in floating point, so
        # 2D·q − 2 a·D = 2 (q − a)·D and (2D·q)·(1/(2|D|²)) = (q − a)·D/|D|² bit for bit
        self._d_vec2 = 2.0 * self.d_vec
        self._a_d2_col = 2.0 * self.a_d[:, None]
        self._seg_a2 = 2.0 * self.seg_a
        self._inv_2dd_col = 0.5 * self.inv_dd[:, None]
        # points per block of the distance matrix: OpenBLAS runs a product of
        # n_segments·m·n multiply-adds above ~10⁶ on every core, where its threads'
        # synchronisation can cost more than the product (docs/design.md); blocks
        # of at most 2¹⁹ multiply-adds stay single-threaded and in cache
        self.block = max(8, (1 << 19) // max(1, self.seg_a.shape[0] * self.seg_a.shape[1]))
        self.prune = bool(prune)
        self._layout = None
        self._capsule = None
        self.backend = 'numpy'
        if kernel or kernel is None:
            reason = self._kernel_refusal()
            if reason is None:
                self._layout = self._kernel_layout()
                self.backend = 'kernel'
            elif kernel:
                raise InvalidProblemError(f'polyline kernel: {reason}')
            else:
                _LOG.debug('Polylines: %s; the distances of V_paths are computed in numpy',
                           reason)

    def _kernel_refusal(self) -> str | None:
        """Return why the kernel cannot answer for these polylines, or None."""
        if _polyline is None:
            return (f'hdrrt_ros.core._polyline does not import ({_KERNEL_IMPORT_ERROR}); '
                    'build the package (make build, with a C compiler and the Python headers)')
        n = self.seg_a.shape[1]
        if not 1 <= n <= 1000:
            return f'{n} dimensions: the kernel takes 1 to 1000'
        if not (np.all(np.abs(self.seg_a) <= 1e100) and np.all(np.abs(self.seg_b) <= 1e100)):
            return 'a polyline has a coordinate above 1e100 in magnitude (or not finite)'
        return None

    def _kernel_layout(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Build the kernel's index, pack and seg arrays (layout in ``_polyline.c``)."""
        n = self.seg_a.shape[1]
        ends = np.r_[self.starts[1:], self.seg_a.shape[0]]
        path_rows, chunk_rows = [], []
        for s0, s1 in zip(self.starts, ends):
            first = np.arange(s0, s1, _LANES)
            path_rows.append((len(chunk_rows), len(first)))
            chunk_rows.extend((int(j), int(min(_LANES, s1 - j))) for j in first)
        chunk_rows = np.asarray(chunk_rows, dtype=np.int32)
        # the segments of each chunk as LANES columns, padded with its last segment
        idx = chunk_rows[:, :1] + np.minimum(np.arange(_LANES), chunk_rows[:, 1:] - 1)
        ends_a, ends_b = self.seg_a[idx], self.seg_b[idx]            # (n_chunks, LANES, n)
        # the bounding box of the chunk's segments, widened far beyond the rounding of
        # D = b − a (a + D may differ from b by an ulp)
        lo = np.minimum(ends_a, ends_b).min(axis=1)
        hi = np.maximum(ends_a, ends_b).max(axis=1)
        lo = lo - 1e-12 * (1.0 + np.abs(lo))
        hi = hi + 1e-12 * (1.0 + np.abs(hi))
        columns = [lo, hi,
                   self._d_vec2[idx].transpose(0, 2, 1).reshape(len(idx), -1),
                   self._seg_a2[idx].transpose(0, 2, 1).reshape(len(idx), -1),
                   self._a_d2_col[idx, 0], self._aa_col[idx, 0], self._dd_col[idx, 0],
                   self._inv_2dd_col[idx, 0]]
        reach = float(np.max(np.linalg.norm(self.seg_a, axis=1)
                             + np.linalg.norm(self.d_vec, axis=1)))
        pack = np.concatenate([[reach * (1.0 + 1e-9)], np.hstack(columns).ravel()])
        index = np.concatenate([[n, self.n_paths, len(chunk_rows), self.seg_a.shape[0],
                                 _LANES], np.ravel(path_rows), chunk_rows.ravel()])
        seg = np.ascontiguousarray(np.hstack([self.seg_a, self.d_vec]))
        return index.astype(np.int32), np.ascontiguousarray(pack), seg

    def capsule(self):
        """Return the kernel's distances d(q, P_i) as a capsule for compiled callers, or None.

        ``_polyline.kernel`` of this layout (no closest points), for the
        motion evaluation of :mod:`hdrrt_ros.core.cost`; None when the
        distances are computed in numpy (:attr:`backend`).
        """
        if self._layout is None:
            return None
        if self._capsule is None:
            index, pack, seg = self._layout
            self._capsule = _polyline.kernel(index, pack, seg, self.prune)
        return self._capsule

    def _kernel(self, q: np.ndarray, closest: bool):
        """Return d (n_paths, m) and the closest points (m, n_paths, n) or None, from the kernel.

        None when the kernel declines the batch (a value that is not finite or
        above 1e100 in magnitude): the caller uses numpy.
        """
        q = np.ascontiguousarray(q, dtype=float)
        m, n = q.shape
        d = np.empty((self.n_paths, m))
        c = np.empty((m, self.n_paths, n)) if closest else None
        index, pack, seg = self._layout
        if _polyline.distances(index, pack, seg, q, d, c, self.prune) != 0:
            return None
        return d, c

    def _squared(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Squared distances (n_segments, m) from q (m, n) to every segment, and t."""
        qt = q.T
        # |q|² − 2 q·a + |a|² − t (2 (q − a)·D − t |D|²), operation by operation as
        # written, in place: four arrays of (n_segments, m) rather than thirteen (the
        # allocations cost more than the arithmetic); the numbers are those of the
        # expression bit for bit
        qa2 = self._d_vec2 @ qt
        qa2 -= self._a_d2_col                                        # 2 (q − a)·D
        t = qa2 * self._inv_2dd_col
        np.maximum(t, 0.0, out=t)                                    # np.clip is slower
        np.minimum(t, 1.0, out=t)
        sq = self._seg_a2 @ qt                                       # 2 q·a
        np.subtract((q * q).sum(axis=1), sq, out=sq)
        sq += self._aa_col
        qa2 -= t * self._dd_col                                      # 2 (q − a)·D − t |D|²
        qa2 *= t
        sq -= qa2
        return sq, t

    def distances(self, q: np.ndarray, return_closest: bool = False):
        """Minimum Euclidean distance d(q, P_i) from configurations to each polyline.

        Point–segment distance with clamped projection, vectorised over every
        segment of every path with matrix products (Eq. (4) of [1]):
        t = clip((q − a)·D / |D|², 0, 1) and
        |q − a − tD|² = |q|² − 2 q·a + |a|² − t (2 (q − a)·D − t |D|²).

        Parameters
        ----------
        q : ndarray of shape (m, n)
            Configurations.
        return_closest : bool
            Also return the closest point on each path, shape (m, n_paths, n).

        Returns
        -------
        d : ndarray of shape (m, n_paths)
            Distances [rad].
        closest : ndarray of shape (m, n_paths, n)
            With ``return_closest``: a + tD of the minimising segment of each
            path (the first of equal squared distances).
        """
        if self._layout is not None:
            out = self._kernel(q, return_closest)
            if out is not None:
                return (out[0].T, out[1]) if return_closest else out[0].T
        sq, t = self._squared(q)
        d = self._path_minimum(sq).T
        if not return_closest:
            return d
        closest = np.empty((q.shape[0], self.n_paths, q.shape[1]))
        cols = np.arange(q.shape[0])
        for i, s0 in enumerate(self.starts):
            s1 = self.starts[i + 1] if i + 1 < len(self.starts) else sq.shape[0]
            j = s0 + np.argmin(sq[s0:s1], axis=0)
            closest[:, i, :] = self.seg_a[j] + t[j, cols][:, None] * self.d_vec[j]
        return d, closest

    def distances_by_path(self, q: np.ndarray) -> np.ndarray:
        """Return d(q, P_i) as an array of shape (n_paths, m) (the field's layout).

        In numpy, computed in blocks of :attr:`block` configurations (see
        ``__init__``); the kernel takes any batch in one call.
        """
        if self._layout is not None:
            out = self._kernel(q, False)
            if out is not None:
                return out[0]
        m, block = q.shape[0], self.block
        if m <= block:
            return self._path_minimum(self._squared(q)[0])
        out = np.empty((self.n_paths, m))
        for s in range(0, m, block):
            out[:, s:s + block] = self._path_minimum(self._squared(q[s:s + block])[0])
        return out

    def _path_minimum(self, sq: np.ndarray) -> np.ndarray:
        """Square root of the minimum over each path's segments, (n_paths, m)."""
        if self.n_paths == 1:
            best = sq.min(axis=0, keepdims=True)
        else:
            best = np.minimum.reduceat(sq, self.starts, axis=0)
        return np.sqrt(np.maximum(best, 0.0))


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
    polyline_kernel : bool, optional
        The ``kernel`` of :class:`Polylines` for d(q, P_i) of Eq. (4): None
        (default) the compiled kernel when it is built, else numpy.
    """

    def __init__(self, demonstrations: Sequence[np.ndarray], q_goal: np.ndarray,
                 scene: Scene, params: PotentialFieldParams | None = None,
                 polyline_kernel: bool | None = None) -> None:
        self.params = params or PotentialFieldParams()
        self.scene = scene
        n = scene.n_joints
        self.q_goal = np.asarray(q_goal, dtype=float).reshape(-1)
        if self.q_goal.size != n or not np.all(np.isfinite(self.q_goal)):
            raise InvalidProblemError(
                f'q_goal {self.q_goal.tolist()}: expected {n} finite values')
        paths = _check_demonstrations(demonstrations, n)
        self.demonstrations = tuple(paths)
        self.n_paths = len(paths)
        self._polylines = Polylines(
            [simplify_polyline(p, self.params.path_tolerance) for p in paths],
            kernel=polyline_kernel) if paths else None

    @property
    def polylines(self) -> Polylines | None:
        """Return the (simplified) demonstration polylines of Eq. (4), None without paths."""
        return self._polylines

    @property
    def polyline_backend(self) -> str | None:
        """Return which implementation computes d(q, P_i): 'kernel', 'numpy' or None (no paths)."""
        return None if self._polylines is None else self._polylines.backend

    @property
    def n_segments(self) -> int:
        """Return the number of straight segments of the (simplified) demonstration paths."""
        return 0 if self._polylines is None else int(self._polylines.seg_a.shape[0])

    # -- the four terms -------------------------------------------------------
    def _goal_and_paths(self, q: np.ndarray) -> np.ndarray:
        p = self.params
        diff = q - self.q_goal
        # V_goal = λ_goal (1 − exp(−σ_goal ‖q − q_goal‖²)), Eq. (3)
        v = p.goal_strength * (1.0 - np.exp(-p.goal_diffusion * (diff * diff).sum(axis=1)))
        if self.n_paths:
            d = self._polylines.distances_by_path(q)                 # (n_paths, m)
            # V_paths = Σ_i λ_i/|P| (1 − exp(−σ_i d(q, P_i)²)), Eq. (4)
            v = v + (p.path_strength / self.n_paths) * (
                1.0 - np.exp(-p.path_diffusion * d * d)).sum(axis=0)
        return v

    def _repulsive(self, sq: SceneQuery) -> np.ndarray | float:
        """V_arms + V_obs (Eqs. 5–6) of a scene query, shape (m,), or 0.0 without terms."""
        p = self.params
        v = 0.0
        if sq.arms is not None:
            # V_arms = λ_arms exp(−σ_arms d(L_q, R_q)²), Eq. (5)
            v = p.arms_strength * np.exp(-p.arms_diffusion * sq.arms * sq.arms)
        obstacles = sq.obstacles
        n_obs = obstacles.shape[2]
        if n_obs:
            # V_obs = Σ_j λ_j/|O| Σ_{arms} exp(−σ_j d(A_q, O_j)²), Eq. (6)
            e = np.exp(-p.obstacle_diffusion * (obstacles * obstacles))
            v = v + (p.obstacle_strength / n_obs) * (
                e.sum(axis=(1, 2)) if obstacles.shape[1] > 1 else e.sum(axis=2)[:, 0])
        return v

    def evaluate(self, q: np.ndarray) -> FieldEvaluation:
        """V and validity for a batch of configurations (m, n), one scene query.

        ``q`` must be a float array of shape (m, n); other inputs are converted.
        """
        if type(q) is not np.ndarray or q.ndim != 2 or q.dtype != np.float64:
            q = np.atleast_2d(np.asarray(q, dtype=float))
        return self.evaluate_query(q, self.scene.query(q))

    def evaluate_query(self, q: np.ndarray, sq: SceneQuery) -> FieldEvaluation:
        """V and validity of configurations q (m, n) whose scene query ``sq`` is done."""
        return FieldEvaluation(self._goal_and_paths(q) + self._repulsive(sq), sq.valid,
                               sq.clearance, sq.group_clearance)

    def value(self, q: np.ndarray) -> np.ndarray | float:
        """V(q) for one configuration (n,) → float, or a batch (m, n) → (m,)."""
        q = np.asarray(q, dtype=float)
        v = self.evaluate(q).value
        return float(v[0]) if q.ndim == 1 else v

    def gradient(self, q: np.ndarray) -> np.ndarray:
        """∇V(q) at one configuration, shape (n,): :meth:`gradients` of one row."""
        return self.gradients(np.asarray(q, dtype=float).reshape(1, -1))[0]

    def gradients(self, q: np.ndarray) -> np.ndarray:
        r"""∇V(q) of Eq. (2) of [1] at a batch of configurations (m, n), shape (m, n).

        Analytic for every term: the goal and path terms differentiate Eqs.
        (3)–(4) with the closest point on each polyline held fixed (the
        distance is differentiable wherever the closest segment is unique);
        the repulsive terms (Eqs. 5–6) use the scene's distance gradients,

        .. math::

            ∂/∂q\, λ e^{−σ d²} = −2 λ σ d e^{−σ d²}\, ∂d/∂q.

        One scene query gives the distances d of the whole batch and one call
        of the scene's optional batched ``gradients(q)`` their gradients; a
        scene without it is asked one configuration at a time (``gradient``).
        Row i equals ∇V at ``q[i]`` alone up to floating-point rounding.
        """
        if type(q) is not np.ndarray or q.ndim != 2 or q.dtype != np.float64:
            q = np.atleast_2d(np.asarray(q, dtype=float))
        if not q.shape[0]:
            return np.zeros(q.shape)
        return self._gradients(q, self.scene.query(q))

    def evaluate_with_gradients(self, q: np.ndarray) -> tuple[FieldEvaluation, np.ndarray]:
        """V, validity (:meth:`evaluate`) and ∇V (:meth:`gradients`) of q (m, n), one scene query.

        ∇V is meaningful at the valid configurations only (the field is
        defined at free ones).
        """
        if type(q) is not np.ndarray or q.ndim != 2 or q.dtype != np.float64:
            q = np.atleast_2d(np.asarray(q, dtype=float))
        sq = self.scene.query(q)
        return self.evaluate_query(q, sq), self._gradients(q, sq)

    def _scene_gradients(self, q: np.ndarray) -> SceneGradient:
        """Return the scene's distance gradients of q (m, n), with a leading batch axis.

        From the scene's batched ``gradients`` when it has one (one call),
        otherwise from ``gradient`` one configuration at a time.
        """
        batched = getattr(self.scene, 'gradients', None)
        if callable(batched):
            return batched(q)
        rows = [self.scene.gradient(x) for x in q]
        arms = (None if not rows or rows[0].arms is None
                else np.stack([r.arms for r in rows]))
        obstacles = (np.stack([r.obstacles for r in rows]) if rows
                     else np.zeros((0, self.scene.n_arms, self.scene.n_obstacles,
                                    q.shape[1])))
        return SceneGradient(arms, obstacles)

    def _gradients(self, q: np.ndarray, sq: SceneQuery) -> np.ndarray:
        """∇V of configurations q (m, n) whose scene query ``sq`` is done, (m, n)."""
        p = self.params
        diff = q - self.q_goal
        # ∇V_goal = 2 λ_goal σ_goal e^{−σ_goal ‖q − q_goal‖²} (q − q_goal), Eq. (3)
        # (row-wise products in the order of a single configuration's dot product,
        # so that a row equals ∇V at that configuration alone, bit for bit)
        g = 2.0 * p.goal_strength * p.goal_diffusion * np.exp(np.matmul(
            (-p.goal_diffusion * diff)[:, None, :], diff[:, :, None])[:, 0, :]) * diff
        if self.n_paths:
            d, closest = self._polylines.distances(q, return_closest=True)
            # ∇V_paths = Σ_i 2 λ_i σ_i/|P| e^{−σ_i d_i²} (q − c_i(q)), Eq. (4)
            w = np.exp(-p.path_diffusion * d ** 2)                 # (m, n_paths)
            g += (2.0 * p.path_strength * p.path_diffusion / self.n_paths) * (
                w[:, :, None] * (q[:, None, :] - closest)).sum(axis=1)
        n_obs = sq.obstacles.shape[2]
        with_arms = sq.arms is not None
        if not (with_arms or n_obs):
            return g
        sg = self._scene_gradients(q)
        if with_arms and sg.arms is not None:
            d = sq.arms
            # −2 λ_arms σ_arms d e^{−σ_arms d²} ∂d(L_q, R_q)/∂q, Eq. (5)
            g += (-2.0 * p.arms_strength * p.arms_diffusion * d * np.exp(
                -p.arms_diffusion * d * d))[:, None] * sg.arms
        if n_obs:
            d = sq.obstacles                                         # (m, n_arms, n_obs)
            # Σ_j Σ_arms −2 λ_j/|O| σ_j d e^{−σ_j d²} ∂d(A_q, O_j)/∂q, Eq. (6)
            coef = -2.0 * (p.obstacle_strength / n_obs) * p.obstacle_diffusion * d * np.exp(
                -p.obstacle_diffusion * d * d)
            g += np.einsum('mao,maon->mn', coef, sg.obstacles)
        return g

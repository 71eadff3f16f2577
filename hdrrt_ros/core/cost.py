r"""Motion cost of Eq. (1) of [1], integrated numerically.

.. math::

    c(q_i, q_f) = ω_P \underbrace{‖q_f − q_i‖}_{c_P}
                + ω_I \underbrace{∫ V(q)\,dq}_{c_I}
                + ω_D \underbrace{∫ |∂V/∂q|\,dq}_{c_D}

Each straight motion is split into pieces no longer than the resolution δ;
V is evaluated at the piece ends (one batched scene query for every motion of
a call) and per piece c_P += length, c_I += ½(V_a + V_b)·length (trapezoid
rule) and c_D += |V_b − V_a| (total variation). Weights follow the paper's
rule ω_Γ = 1 / c_Γ(q_start, q_goal) of the straight start→goal motion.

With a :class:`~hdrrt_ros.core.likeness_cost.LikenessTerm` (``likeness``) the
cost gains the fourth term ω_L c_L of :mod:`hdrrt_ros.core.likeness_cost`
(the operator's local likeness along the motion); without one (the default)
it is Eq. (1) of [1] exactly, computed by the same operations.

Validity: a motion is valid when every point is inside the joint limits and
collision-free, and, when the scene gives clearances c and a displacement
bound K (‖Δp‖ ≤ K‖Δq‖ for every point of the robot), every piece of length h
is *certified*: c_a + c_b > K h guarantees that no configuration between its
ends touches anything (each is within reach of one end's clearance). Pieces
that cannot be certified are subdivided, in batched scene queries, down to
δ/64; what is still uncertain then counts as invalid. So a thin C-obstacle
between two sample points is never skipped, unlike a plain discrete check.

Compiled path: when the scene hands over a compiled kernel
(``scene.compiled_kernel()``, the primitive backend) and the demonstrations'
distances are compiled too (or there are none), a batch of motions is
evaluated in one call of ``hdrrt_ros.core._motion``: subdivision, the scene's
distances at the points not already known, V of Eqs. (2)–(6), c_P, c_I, c_D,
validity, the points' group clearances and which motions every piece of which
is certified by its ends. It is the Python path's arithmetic operation by
operation (the motion lengths, the bounds L_g and the weighted cost of a batch
are still computed here, with the BLAS, as before), with numpy's own exp loop;
the pieces their ends do not certify go through the same subdivision
(:meth:`MotionCost.certify`). A likeness term, a scene without a compiled
kernel (the exact backend, the planar scenes), a row the scene's lower bound
cannot decide or a value the kernels do not take all use the Python path.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import math
from typing import TYPE_CHECKING

import numpy as np

from .errors import InvalidParameterError
from .field import FieldEvaluation, PotentialField
from .metrics import unit_cost
from .polyline import piece_counts, subdivide
from .space import ConfigurationSpace

if TYPE_CHECKING:
    from .likeness_cost import LikenessTerm, SmoothLikeness

try:
    from . import _motion
except ImportError as err:            # pragma: no cover - depends on the build
    _motion = None
    _MOTION_IMPORT_ERROR = err

__all__ = ['MotionCost', 'MotionBatch', 'CostWeights', 'PathCost']

_LOG = logging.getLogger(__name__)
# the end points of a single motion's points
_FIRST, _LAST = np.array([0]), np.array([-1])


@dataclass(frozen=True)
class CostWeights:
    """Weights ω_P, ω_I, ω_D of Eq. (1)."""

    path: float
    integral: float
    variation: float

    def as_array(self) -> np.ndarray:
        """Return the weights as ``[ω_P, ω_I, ω_D]``."""
        return np.array([self.path, self.integral, self.variation])


@dataclass(frozen=True)
class MotionBatch:
    """Costs and validity of a batch of straight motions.

    Attributes
    ----------
    components : ndarray of shape (m, 3)
        (c_P, c_I, c_D) of each motion.
    cost : ndarray of shape (m,)
        Weighted cost c of Eq. (1) (with ω_L c_L when the cost has a likeness term).
    valid : ndarray of shape (m,), bool
        Every interpolated point within limits and collision-free and, once
        certified, every piece between them too.
    certified : bool
        Whether ``valid`` already includes the certification of the pieces
        (:meth:`MotionCost.motions` with ``certify=False`` defers it to
        :meth:`MotionCost.certify`, for motions that turn out to matter).
    end_values : ndarray of shape (m, 2) or None
        V at the start and end of each motion. The total variation c_D is at
        least |V(q_to) − V(q_from)| (triangle inequality, also for its sum over
        pieces), which gives planners an admissible bound on a motion's cost
        before evaluating it.
    likeness : ndarray of shape (m,) or None
        c_L of each motion (unweighted), only with a likeness term; NaN (and
        so NaN costs) for motions whose points are not valid, which are never
        used.
    cost_reverse : ndarray of shape (m,) or None
        Cost of the reversed motions q_to → q_from, only with a likeness term
        (c_L depends on the direction; without it c is symmetric and this is None).
    likeness_pending : ndarray of shape (m,), bool, or None
        Only from :meth:`MotionCost.motions` with ``lazy_likeness``: the motions
        whose ω_L c_L is not yet in ``cost`` and ``cost_reverse`` (there they
        are Eq. (1) without it, a lower bound since c_L ≥ 0);
        :meth:`MotionCost.add_likeness` adds it.
    """

    components: np.ndarray
    cost: np.ndarray
    valid: np.ndarray
    certified: bool = True
    points: np.ndarray | None = None          # interpolated points, concatenated
    clearance: np.ndarray | None = None       # their clearances (None: not certifiable)
    offsets: np.ndarray | None = None         # first point of each motion
    step: np.ndarray | None = None            # piece length of each motion
    pieces: np.ndarray | None = None          # number of pieces of each motion
    easy: np.ndarray | None = None            # every piece certified by its ends already
    piece_bound: np.ndarray | None = None     # (m, n_groups) bounds L_g of one piece
    end_values: np.ndarray | None = None      # (m, 2): V(q_from), V(q_to)
    likeness: np.ndarray | None = None        # (m,): c_L (likeness term only)
    cost_reverse: np.ndarray | None = None    # (m,): cost of q_to → q_from (likeness only)
    likeness_pending: np.ndarray | None = None  # (m,): c_L still to add (lazy batches)
    likeness_ends: tuple | None = None        # (q_from, q_to) of a lazy batch


@dataclass(frozen=True)
class PathCost:
    """Cost of a piecewise-linear path (sum of its motion costs)."""

    cost: float
    components: np.ndarray
    valid: bool
    length: float

    @property
    def unit_cost(self) -> float:
        """ĉ_P = c_P / L (Table I of [1]); NaN for a zero-length path."""
        return unit_cost(self.cost, self.length)


class MotionCost:
    """Cost of Eq. (1) over a potential field, with the motion validity check.

    Parameters
    ----------
    field : PotentialField
        V(q) of Eq. (2).
    configuration_space : ConfigurationSpace
        Joint limits (checked at every interpolated point).
    resolution : float
        Maximum piece length δ [rad] of the numerical integration and of
        the validity check.
    weights : CostWeights, optional
        ω_P, ω_I, ω_D. Use :meth:`with_straight_motion_weights` for the
        paper's rule.
    certify : bool
        Certify motions with clearances (when the scene offers them);
        ``False`` gives a plain discrete check at the resolution.
    likeness : LikenessTerm, optional
        The term ω_L c_L of :mod:`hdrrt_ros.core.likeness_cost`; None: Eq. (1)
        of [1] as it is.
    compiled : bool
        Use the compiled path when the scene and the field allow it (see the
        module's docstring); False: always the Python path (for checks).

    Attributes
    ----------
    scene_points : int
        Configurations sent to the scene so far.
    compiled_points : int
        Those of them sent by the compiled path (it does not go through
        ``scene.query``).
    """

    def __init__(self, field: PotentialField, configuration_space: ConfigurationSpace, *,
                 resolution: float = 0.05, weights: CostWeights | None = None,
                 certify: bool = True, likeness: 'LikenessTerm | None' = None,
                 compiled: bool = True) -> None:
        if not (np.isfinite(resolution) and resolution > 0):
            raise InvalidParameterError(f'resolution={resolution!r}: expected > 0 rad')
        self.field = field
        self.space = configuration_space
        self.resolution = float(resolution)
        self.weights = weights or CostWeights(1.0, 1.0, 1.0)
        self._w = self.weights.as_array()
        self._w_p, self._w_i, self._w_d = (float(w) for w in self._w)
        self.likeness = likeness
        self._fractions: dict[int, np.ndarray] = {}   # p ↦ (j / p), j = 0 … p, as a column
        self.scene_points = 0   # number of configurations sent to the scene
        self.compiled_points = 0
        self.compiled = bool(compiled)
        self._context_key = None          # (scene, likeness) the context was made for
        self._context_value = None
        scene = field.scene if field is not None else None
        bound = getattr(scene, 'displacement_bound', None)
        self._bound = float(bound) if certify and bound is not None else None
        # per-group, direction-dependent bounds when the scene offers them
        motion_bounds = getattr(scene, 'motion_bounds', None)
        self._motion_bounds = motion_bounds if self._bound is not None and callable(
            motion_bounds) else None

    @classmethod
    def with_straight_motion_weights(cls, field: PotentialField,
                                     configuration_space: ConfigurationSpace,
                                     q_start: np.ndarray, q_goal: np.ndarray, *,
                                     resolution: float = 0.05,
                                     likeness: 'SmoothLikeness | None' = None,
                                     likeness_weight: float = 0.0) -> 'MotionCost':
        """Build the cost with ω_Γ = 1 / c_Γ(q_start, q_goal) (Sec. IV-B of [1]).

        A component that is zero on the straight motion (e.g. c_D when V is
        constant along it) cannot be normalised this way: its weight falls
        back to 1 and a warning is logged. With ``likeness`` and
        ``likeness_weight`` λ_L > 0 the cost gets the likeness term with
        ω_L = λ_L / c_L(q_start, q_goal) (:mod:`hdrrt_ros.core.likeness_cost`);
        λ_L = 0 builds exactly the cost of Eq. (1) of [1].
        """
        probe = cls(field, configuration_space, resolution=resolution)
        comp = probe.motions(np.asarray(q_start, float)[None],
                             np.asarray(q_goal, float)[None]).components[0]
        w = []
        for name, c in zip(('c_P', 'c_I', 'c_D'), comp):
            if c > 1e-12:
                w.append(1.0 / c)
            else:
                _LOG.warning('MotionCost: %s(q_start, q_goal)=%g, weight falls back to 1',
                             name, c)
                w.append(1.0)
        term = None
        if likeness is not None and likeness_weight > 0:
            from .likeness_cost import LikenessTerm
            c_l = LikenessTerm(likeness, 1.0).motions(np.asarray(q_start, float)[None],
                                                      np.asarray(q_goal, float)[None])[0][0]
            if not c_l > 1e-12:
                _LOG.warning('MotionCost: c_L(q_start, q_goal)=%g, ω_L falls back to λ_L', c_l)
                c_l = 1.0
            term = LikenessTerm(likeness, likeness_weight / float(c_l))
        return cls(field, configuration_space, resolution=resolution,
                   weights=CostWeights(*(float(x) for x in w)), likeness=term)

    def motions(self, q_from: np.ndarray, q_to: np.ndarray, *,
                certify: bool = True, known_from: FieldEvaluation | None = None,
                known_to: FieldEvaluation | None = None,
                lazy_likeness: bool = False) -> MotionBatch:
        """Costs and validity of the straight motions q_from[i] → q_to[i].

        Parameters
        ----------
        q_from, q_to : ndarray of shape (m, n)
            Start and end configurations [rad].
        certify : bool
            Certify the pieces now. With ``False`` only the interpolated
            points are checked and :meth:`certify` finishes the check for the
            motions that are used (lazy collision checking).
        known_from, known_to : FieldEvaluation, optional
            ``field.evaluate`` of q_from (m rows) or of q_to (m rows, or one
            row shared by every motion), when the caller has it already (a
            planner keeps it for its tree nodes): those end points are not
            sent to the scene again. Costs, validity and certification are
            those of evaluating them here.
        lazy_likeness : bool
            With a likeness term and several motions: leave ω_L c_L out of the
            costs for now (``likeness_pending``); :meth:`add_likeness` adds it
            to the motions that turn out to matter, with the same result.
        """
        if type(q_from) is not np.ndarray or q_from.ndim != 2 or q_from.dtype != np.float64:
            q_from = np.atleast_2d(np.asarray(q_from, dtype=float))
        if type(q_to) is not np.ndarray or q_to.ndim != 2 or q_to.dtype != np.float64:
            q_to = np.atleast_2d(np.asarray(q_to, dtype=float))
        m = q_from.shape[0]
        context = self._context() if self.compiled else None
        if context is not None:
            batch = self._compiled_motions(context, q_from, q_to, certify, known_from,
                                           known_to)
            if batch is not None:
                return batch
        if m == 1:
            return self._one_motion(q_from[0], q_to[0], certify, known_from, known_to)
        delta = q_to - q_from
        length = np.sqrt(np.einsum('ij,ij->i', delta, delta))
        pieces = piece_counts(length, self.resolution)
        # points of motion i: q_from + (j / p_i) Δq_i, j = 0 … p_i
        counts = pieces + 1
        ends = counts.cumsum()
        offsets = ends - counts
        points, owner, _ = subdivide(q_from, q_to, pieces)
        if known_from is None and known_to is None:
            evaluation = self.field.evaluate(points)
            self.scene_points += points.shape[0]
        else:
            evaluation = self._evaluate_with_ends(points, offsets, ends - 1, known_from,
                                                  known_to)
        # the joint-limit box is convex: a motion is inside iff both ends are
        lower, upper = self.space.lower, self.space.upper
        inside = ((q_from >= lower) & (q_from <= upper) & (q_to >= lower)
                  & (q_to <= upper)).all(axis=1)
        valid = np.logical_and.reduceat(evaluation.valid, offsets) & inside
        v = evaluation.value
        step = length / pieces
        comp = np.empty((m, 3))
        comp[:, 0] = length
        # c_I: trapezoid rule, piece length × (Σ V − ½ (V_first + V_last))
        comp[:, 1] = step * (np.add.reduceat(v, offsets) - 0.5 * (v[offsets] + v[ends - 1]))
        # c_D: total variation Σ |V_b − V_a| over the pieces of each motion
        # (the difference across two motions is zeroed)
        dv = np.empty_like(v)
        np.abs(v[1:] - v[:-1], out=dv[:-1])
        dv[ends - 1] = 0.0
        comp[:, 2] = np.add.reduceat(dv, offsets)
        clearance, piece_bound = self._clearance_and_bounds(evaluation, delta, pieces)
        certifiable = clearance is not None
        easy = None
        if certifiable:
            # motions whose every piece (k, k + 1) passes c_k + c_{k+1} > L (per
            # group) at once; the pair (ends − 1, ends) straddles two motions and
            # is ignored
            piece_ok = np.empty(points.shape[0], dtype=bool)
            if piece_bound is None:
                np.greater(clearance[:-1] + clearance[1:], self._bound * step[owner[:-1]],
                           out=piece_ok[:-1])
            else:
                piece_ok[:-1] = (clearance[:-1] + clearance[1:]
                                 > piece_bound[owner[:-1]]).all(axis=1)
            piece_ok[ends - 1] = True
            easy = np.logical_and.reduceat(piece_ok, offsets)
        end_values = np.column_stack([v[offsets], v[ends - 1]])
        cost = comp @ self._w
        c_l = cost_rev = pending = ends = None
        if self.likeness is not None:
            # c_L of the motions whose points are valid (the others are never used: NaN)
            c_l = np.full(m, np.nan)
            if lazy_likeness:
                cost_rev, pending, ends = cost.copy(), valid.copy(), (q_from, q_to)
            else:
                c_l_rev = np.full(m, np.nan)
                if valid.any():
                    c_l[valid], c_l_rev[valid] = self.likeness.motions(q_from[valid],
                                                                       q_to[valid])
                cost_rev = cost + self.likeness.weight * c_l_rev
                cost = cost + self.likeness.weight * c_l
        batch = MotionBatch(comp, cost, valid, not certifiable, points,
                            clearance, offsets, step, pieces, easy, piece_bound, end_values,
                            c_l, cost_rev, pending, ends)
        if certifiable and certify:
            self.certify(batch, np.arange(m))
            return MotionBatch(comp, batch.cost, valid, True, end_values=end_values,
                               likeness=c_l, cost_reverse=cost_rev, likeness_pending=pending,
                               likeness_ends=ends)
        return batch

    @property
    def backend(self) -> str:
        """Return which path evaluates motions: 'compiled' or 'python' (module docstring)."""
        return 'compiled' if self.compiled and self._context() is not None else 'python'

    def _context(self):
        """Return the compiled path's context for the field's current scene, or None.

        Made once per scene (a planner or a profiler may wrap the field's
        scene after this cost is built). None — the Python path — without the
        extension, with a likeness term, without per-group certification
        (the scene's group clearances and ``motion_bounds``), for a scene
        without ``compiled_kernel`` (or one that returns None), or for
        demonstration distances computed in numpy.
        """
        field = self.field
        scene = field.scene if field is not None else None
        key = (scene, self.likeness)
        if self._context_key is not None and key[0] is self._context_key[0] \
                and key[1] is self._context_key[1]:
            return self._context_value
        self._context_key, self._context_value = key, self._make_context(scene)
        return self._context_value

    def _make_context(self, scene):
        """Build the compiled path's context (see :meth:`_context`), or None."""
        if _motion is None or self.likeness is not None or self._motion_bounds is None \
                or not isinstance(self.field, PotentialField):
            return None
        kernel = getattr(scene, 'compiled_kernel', None)
        kernel = kernel() if callable(kernel) else None
        if kernel is None:
            return None
        capsule, col_arms, col_obstacles = kernel
        polylines = None
        if self.field.n_paths:
            polylines = self.field.polylines.capsule()
            if polylines is None:
                return None
        p, n_obs = self.field.params, int(col_obstacles.size // 2)
        coef = np.array([
            p.goal_strength, p.goal_diffusion,
            p.path_strength / self.field.n_paths if self.field.n_paths else 0.0,
            p.path_diffusion, p.arms_strength, p.arms_diffusion,
            p.obstacle_strength / n_obs if n_obs else 0.0, p.obstacle_diffusion,
            self.resolution, self._w_p, self._w_i, self._w_d], dtype=np.float64)
        cols = np.concatenate([[col_arms, n_obs], np.asarray(col_obstacles).reshape(-1)])
        return _motion.context(capsule, polylines, coef, cols.astype(np.int32),
                               np.ascontiguousarray(self.field.q_goal, dtype=np.float64),
                               np.ascontiguousarray(self.space.lower, dtype=np.float64),
                               np.ascontiguousarray(self.space.upper, dtype=np.float64))

    def _compiled_motions(self, context, q_from: np.ndarray, q_to: np.ndarray, certify: bool,
                          known_from: FieldEvaluation | None,
                          known_to: FieldEvaluation | None) -> MotionBatch | None:
        """:meth:`motions` (or :meth:`_one_motion`) in one compiled call; None: declined.

        The motion lengths and the bounds L_g(Δq) are computed here as the
        Python path computes them (einsum, or one dot product for a single
        motion; ``scene.motion_bounds``), so are the weighted costs of a batch
        (``comp @ ω``); the rest is ``_motion.motions``.
        """
        if not q_from.flags.c_contiguous:
            q_from = np.ascontiguousarray(q_from)
        if not q_to.flags.c_contiguous:
            q_to = np.ascontiguousarray(q_to)
        m = q_from.shape[0]
        delta = q_to - q_from
        single = m == 1
        if single:
            d = delta[0]
            length = np.array([math.sqrt(float(d @ d))])
        else:
            length = np.sqrt(np.einsum('ij,ij->i', delta, delta))
        bounds = self._motion_bounds(delta)
        if type(bounds) is not np.ndarray or not bounds.flags.c_contiguous:
            bounds = np.ascontiguousarray(bounds, dtype=np.float64)
        out = _motion.motions(context, q_from, q_to, length, bounds, known_from, known_to,
                              single)
        if out is None:
            return None
        (comp, cost, valid, end_values, easy, points, clearance, offsets, step, pieces,
         piece_bound, n_fresh) = out
        self.scene_points += n_fresh
        self.compiled_points += n_fresh
        if single:
            if certify:
                if valid[0] and not easy[0]:
                    p = int(pieces[0])
                    valid[0] = not self._uncertified(
                        points, clearance, np.arange(p), np.full(p, step[0]),
                        piece_bound.repeat(p, axis=0)).any()
                return MotionBatch(comp, cost, valid, True, end_values=end_values)
            return MotionBatch(comp, cost, valid, False, points, clearance, offsets, step,
                               pieces, easy, piece_bound, end_values)
        cost = comp @ self._w
        batch = MotionBatch(comp, cost, valid, False, points, clearance, offsets, step,
                            pieces, easy, piece_bound, end_values)
        if certify:
            self.certify(batch, np.arange(m))
            return MotionBatch(comp, cost, valid, True, end_values=end_values)
        return batch

    def add_likeness(self, batch: MotionBatch, which: np.ndarray) -> None:
        """Add ω_L c_L to the pending motions ``which`` of a lazy batch, in place.

        ``cost``, ``cost_reverse`` and ``likeness`` of those motions become
        what :meth:`motions` computes without ``lazy_likeness`` (the same
        operations). A batch without pending motions is left as it is.
        """
        if batch.likeness_pending is None:
            return
        which = np.asarray(which, dtype=np.intp)
        todo = which[batch.likeness_pending[which]]
        if not todo.size:
            return
        q_from, q_to = batch.likeness_ends
        fwd, rev = self.likeness.motions(q_from[todo], q_to[todo])
        w = self.likeness.weight
        batch.likeness[todo] = fwd
        batch.cost_reverse[todo] = batch.cost[todo] + w * rev
        batch.cost[todo] = batch.cost[todo] + w * fwd
        batch.likeness_pending[todo] = False

    def _evaluate_with_ends(self, points: np.ndarray, first: np.ndarray, last: np.ndarray,
                            known_from: FieldEvaluation | None,
                            known_to: FieldEvaluation | None) -> FieldEvaluation:
        """``field.evaluate(points)`` where the first/last points of the motions are known.

        Only the other points go to the field (and the scene); the known rows
        are copied in. Evaluations without clearances (a scene that has none)
        give none.
        """
        need = np.ones(points.shape[0], dtype=bool)
        if known_from is not None:
            need[first] = False
        if known_to is not None:
            need[last] = False
        n_need = int(need.sum())
        fresh = self.field.evaluate(points[need]) if n_need else None
        self.scene_points += n_need
        parts = [e for e in (fresh, known_from, known_to) if e is not None]
        value = np.empty(points.shape[0])
        valid = np.empty(points.shape[0], dtype=bool)
        with_clearance = all(e.clearance is not None for e in parts)
        with_groups = with_clearance and all(e.group_clearance is not None for e in parts)
        clearance = np.empty(points.shape[0]) if with_clearance else None
        groups = (np.empty((points.shape[0], parts[0].group_clearance.shape[1]))
                  if with_groups else None)
        for rows, e in ((need, fresh), (first, known_from), (last, known_to)):
            if e is None:
                continue
            value[rows], valid[rows] = e.value, e.valid
            if clearance is not None:
                clearance[rows] = e.clearance
            if groups is not None:
                groups[rows] = e.group_clearance
        return FieldEvaluation(value, valid, clearance, groups)

    def _one_motion(self, q_a: np.ndarray, q_b: np.ndarray, certify: bool,
                    known_from: FieldEvaluation | None = None,
                    known_to: FieldEvaluation | None = None) -> MotionBatch:
        """:meth:`motions` for a single motion with scalar bookkeeping (the hot path)."""
        delta = q_b - q_a
        length = math.sqrt(float(delta @ delta))
        p = max(1, math.ceil(length / self.resolution - 1e-9))
        frac = self._fractions.get(p)
        if frac is None:
            frac = self._fractions.setdefault(p, (np.arange(p + 1) / p)[:, None])
        points = q_a + frac * delta
        if known_from is None and known_to is None:
            evaluation = self.field.evaluate(points)
            self.scene_points += p + 1
        else:
            evaluation = self._evaluate_with_ends(points, _FIRST, _LAST, known_from, known_to)
        v = evaluation.value
        lower, upper = self.space.lower, self.space.upper
        valid = bool(evaluation.valid.all()) and bool(
            ((q_a >= lower) & (q_a <= upper) & (q_b >= lower) & (q_b <= upper)).all())
        step = length / p
        c_i = step * (float(v.sum()) - 0.5 * float(v[0] + v[-1]))
        c_d = float(np.abs(v[1:] - v[:-1]).sum())
        comp = np.array([[length, c_i, c_d]])
        cost = np.array([self._w_p * length + self._w_i * c_i + self._w_d * c_d])
        c_l = cost_rev = None
        if self.likeness is not None:
            # c_L only for a motion whose points are valid (NaN otherwise: never used)
            c_l, c_l_rev = ((np.array([np.nan]), np.array([np.nan])) if not valid
                            else self.likeness.motions(q_a[None], q_b[None]))
            cost_rev = cost + self.likeness.weight * c_l_rev
            cost = cost + self.likeness.weight * c_l
        clearance, piece_bound = self._clearance_and_bounds(evaluation, delta[None],
                                                            np.array([p]))
        certifiable = clearance is not None
        if certifiable and certify:
            # certified at once when every piece passes c_a + c_b > K h (per group)
            bound = self._bound * step if piece_bound is None else piece_bound[0]
            if valid and not (clearance[:-1] + clearance[1:] > bound).all():
                valid = not self._uncertified(
                    points, clearance, np.arange(p), np.full(p, step),
                    None if piece_bound is None else piece_bound.repeat(p, axis=0)).any()
            return MotionBatch(comp, cost, np.array([valid]), True,
                               end_values=np.array([[v[0], v[-1]]]), likeness=c_l,
                               cost_reverse=cost_rev)
        return MotionBatch(comp, cost, np.array([valid]), not certifiable, points,
                           clearance, np.zeros(1, dtype=np.intp), np.array([step]),
                           np.array([p]), None, piece_bound, np.array([[v[0], v[-1]]]),
                           c_l, cost_rev)

    def _clearance_and_bounds(self, evaluation, delta: np.ndarray, pieces: np.ndarray):
        """Clearances of the points and the bound L of one piece of each motion.

        Returns ``(None, None)`` when motions cannot be certified, ``(c (P,),
        None)`` with the scalar bound K h, or ``(c (P, G), L (m, G))`` with the
        scene's per-group bounds L_g(Δq)/p of a piece.
        """
        if self._bound is None or evaluation.clearance is None:
            return None, None
        if self._motion_bounds is None or evaluation.group_clearance is None:
            return evaluation.clearance, None
        return evaluation.group_clearance, self._motion_bounds(delta) / pieces[:, None]

    def certify(self, batch: MotionBatch, which: np.ndarray) -> np.ndarray:
        """Certify the pieces of the motions ``which`` of a batch; return their validity.

        Updates ``batch.valid`` in place for those motions. A batch without
        clearances (scene without a displacement bound) is returned as is.
        """
        which = np.asarray(which, dtype=np.intp)
        if batch.clearance is None or not which.size:
            return batch.valid[which]
        todo = which[batch.valid[which]]
        if batch.easy is not None:
            todo = todo[~batch.easy[todo]]
        if todo.size:
            n_pieces = batch.pieces[todo]
            first = n_pieces.cumsum() - n_pieces
            motion = np.arange(todo.size).repeat(n_pieces)
            a = batch.offsets[todo][motion] + (np.arange(motion.size) - first[motion])
            failed = self._uncertified(
                batch.points, batch.clearance, a, batch.step[todo][motion],
                None if batch.piece_bound is None else batch.piece_bound[todo][motion])
            if failed.any():
                batch.valid[todo[np.unique(motion[failed])]] = False
        return batch.valid[which]

    def _uncertified(self, points: np.ndarray, clearance: np.ndarray, a: np.ndarray,
                     h: np.ndarray, piece_bound: np.ndarray | None = None) -> np.ndarray:
        """Pieces (points[a], points[a + 1]) between free points that cannot be certified.

        A piece of length h is certified free when c_a + c_b > K h, or, with
        the scene's per-group bounds L_g of the piece (``piece_bound``, shape
        (len(a), G), clearances (P, G)), when c_a,g + c_b,g > L_g for every
        group g: d_g(q(s)) ≥ max(c_a,g − s L_g, c_b,g − (1 − s) L_g) > 0 on the
        whole piece. Others are split, in one batched scene query per round,
        into sub-pieces short enough to be certified by their ends'
        clearances (n ≈ max_g 2 L_g / (c_a,g + c_b,g), sub-pieces of at least
        δ/64), until every sub-piece is certified or found in collision; a
        sub-piece still uncertain at δ/64 is reported as failed (conservative).
        On the compiled path (per-group bounds) the same rounds run in one
        call of ``_motion.uncertified``, with the same scene batches.
        """
        if piece_bound is not None and self.compiled:
            context = self._context()
            if context is not None:
                out = _motion.uncertified(context, np.ascontiguousarray(points),
                                          np.ascontiguousarray(clearance),
                                          np.ascontiguousarray(a, dtype=np.intp),
                                          np.ascontiguousarray(h, dtype=np.float64),
                                          np.ascontiguousarray(piece_bound))
                if out is not None:
                    failed, sent = out
                    self.scene_points += sent
                    self.compiled_points += sent
                    return failed
        if piece_bound is None:
            clearance = clearance[:, None]
            piece_bound = self._bound * h[:, None]
            grouped = False
        else:
            grouped = True
        unsure = (clearance[a] + clearance[a + 1] <= piece_bound).any(axis=1)
        failed = np.zeros(a.size, dtype=bool)
        if not unsure.any():
            return failed
        piece = unsure.nonzero()[0]
        qa, qb = points[a[piece]], points[a[piece] + 1]
        ca, cb = clearance[a[piece]], clearance[a[piece] + 1]
        hh, bb = h[piece], piece_bound[piece]
        min_h = self.resolution / 64.0
        while piece.size:
            # number of sub-pieces: enough for the ends' clearances, at most down to δ/64
            need = (2.0 * bb / np.maximum(ca + cb, 1e-300)).max(axis=1)
            n_sub = np.minimum(np.ceil(need), np.ceil(hh / min_h)).astype(np.intp)
            n_sub = np.maximum(n_sub, 2)
            pts, owner, frac = subdivide(qa, qb, n_sub)
            first = (n_sub + 1).cumsum() - (n_sub + 1)
            inner = (frac > 0.0) & (frac < 1.0)
            sq = self.field.scene.query(pts[inner])
            self.scene_points += int(inner.sum())
            ok_p = np.ones(owner.size, dtype=bool)
            ok_p[inner] = sq.valid                      # inside the limits: convex box
            clear = np.empty((owner.size, ca.shape[1]))
            clear[inner] = sq.group_clearance if grouped else sq.clearance[:, None]
            ends = first + n_sub
            clear[first], clear[ends] = ca, cb
            hit = ~np.logical_and.reduceat(ok_p, first)
            failed[piece[hit]] = True
            # sub-pieces k → k + 1 of pieces that are still alive
            is_start = np.ones(owner.size, dtype=bool)
            is_start[ends] = False
            sub_a = is_start.nonzero()[0]
            sub_h = (hh / n_sub)[owner[sub_a]]
            sub_b = (bb / n_sub[:, None])[owner[sub_a]]
            open_ = ~hit[owner[sub_a]] & (clear[sub_a] + clear[sub_a + 1] <= sub_b).any(axis=1)
            too_fine = open_ & (sub_h <= min_h * (1 + 1e-9))
            failed[piece[owner[sub_a[too_fine]]]] = True
            open_ &= ~too_fine & ~failed[piece[owner[sub_a]]]
            sub = sub_a[open_]
            piece = piece[owner[sub]]
            qa, qb = pts[sub], pts[sub + 1]
            ca, cb, hh, bb = clear[sub], clear[sub + 1], sub_h[open_], sub_b[open_]
        return failed

    def motions_valid(self, q_from: np.ndarray, q_to: np.ndarray) -> np.ndarray:
        """Certified validity of the straight motions q_from[i] → q_to[i], without costs.

        The same points, limits and certification as :meth:`motions` (so the
        same verdicts), without evaluating V or the likeness term: one scene
        query of the points, then the pieces that their ends' clearances do
        not certify. Returns a bool array of shape (m,).
        """
        q_from = np.atleast_2d(np.asarray(q_from, dtype=float))
        q_to = np.atleast_2d(np.asarray(q_to, dtype=float))
        m = q_from.shape[0]
        delta = q_to - q_from
        length = np.sqrt(np.einsum('ij,ij->i', delta, delta))
        pieces = piece_counts(length, self.resolution)
        counts = pieces + 1
        offsets = counts.cumsum() - counts
        points, _, _ = subdivide(q_from, q_to, pieces)
        sq = self.field.scene.query(points)
        self.scene_points += points.shape[0]
        evaluation = FieldEvaluation(np.zeros(points.shape[0]), sq.valid, sq.clearance,
                                     sq.group_clearance)
        lower, upper = self.space.lower, self.space.upper
        inside = ((q_from >= lower) & (q_from <= upper) & (q_to >= lower)
                  & (q_to <= upper)).all(axis=1)
        valid = np.logical_and.reduceat(evaluation.valid, offsets) & inside
        clearance, piece_bound = self._clearance_and_bounds(evaluation, delta, pieces)
        if clearance is None:
            return valid
        batch = MotionBatch(np.zeros((m, 3)), np.zeros(m), valid, False, points, clearance,
                            offsets, length / pieces, pieces, None, piece_bound)
        return self.certify(batch, np.arange(m))

    def path(self, path: np.ndarray) -> PathCost:
        """Cost of a piecewise-linear path given as waypoints (p, n)."""
        path = np.atleast_2d(np.asarray(path, dtype=float))
        if path.shape[0] < 2:
            return PathCost(0.0, np.zeros(3), bool(np.all(self.space.contains(path))), 0.0)
        batch = self.motions(path[:-1], path[1:])
        comp = batch.components.sum(axis=0)
        return PathCost(float(batch.cost.sum()), comp, bool(np.all(batch.valid)),
                        float(comp[0]))

    def states_valid(self, q: np.ndarray) -> np.ndarray:
        """Check configurations (m, n): within limits and collision-free."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        self.scene_points += q.shape[0]
        return self.field.scene.query(q).valid & self.space.contains(q)

    def evaluate_states(self, q: np.ndarray) -> tuple[FieldEvaluation | None, np.ndarray]:
        """Return ``field.evaluate(q)`` for configurations (m, n) and their validity.

        Valid = within the limits and collision-free (:meth:`states_valid`);
        the evaluation can be handed back to :meth:`motions` as
        ``known_from``/``known_to``. It is None when no configuration is
        valid (V is then not computed: one scene query, as ``states_valid``).
        """
        q = np.atleast_2d(np.asarray(q, dtype=float))
        context = self._context() if self.compiled else None
        if context is not None:
            out = _motion.evaluate(context, np.ascontiguousarray(q))
            if out is not None:
                value, scene_valid, low_min, low, inside = out
                self.scene_points += q.shape[0]
                self.compiled_points += q.shape[0]
                valid = scene_valid & inside
                if not valid.any():
                    return None, valid
                return FieldEvaluation(value, scene_valid, low_min, low), valid
        self.scene_points += q.shape[0]
        sq = self.field.scene.query(q)
        valid = sq.valid & self.space.contains(q)
        if not valid.any():
            return None, valid
        return self.field.evaluate_query(q, sq), valid

    def motion_lower_bound(self, length: np.ndarray, v_from: np.ndarray,
                           v_to: np.ndarray | float) -> np.ndarray:
        r"""Admissible bound on the cost of Eq. (1) of [1] of straight motions, without them.

        .. math::

            c(q_a, q_b) ≥ ω_P ‖q_b − q_a‖ + ω_D |V(q_b) − V(q_a)|

        since c_I ≥ 0 (V ≥ 0) and the total variation c_D, as computed here
        (Σ |V_{k+1} − V_k| over the pieces), is at least |V_b − V_a|.

        Parameters
        ----------
        length : ndarray of shape (m,)
            ‖q_b − q_a‖ [rad].
        v_from, v_to : ndarray of shape (m,) or float
            V at the ends (e.g. ``MotionBatch.end_values``).
        """
        return self._w_p * length + self._w_d * np.abs(v_to - v_from)

    def lower_bound(self, q: np.ndarray, q_goal: np.ndarray) -> np.ndarray | float:
        """Admissible cost-to-go h(q) = ω_P ‖q_goal − q‖ (c_I, c_D ≥ 0)."""
        d = np.linalg.norm(np.asarray(q_goal) - np.asarray(q), axis=-1)
        return self.weights.path * d

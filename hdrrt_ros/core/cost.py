r"""Motion cost of Eq. (1) of [1], integrated numerically.

.. math::

    c(q_i, q_f) = ω_P \underbrace{‖q_f − q_i‖}_{c_P}
                + ω_I \underbrace{∫ V(q)\,dq}_{c_I}
                + ω_D \underbrace{∫ |∂V/∂q|\,dq}_{c_D}

Each straight motion is split into pieces no longer than the resolution δ;
V is evaluated at the piece ends (one batched scene query for every motion of
a call) and per piece c_P += length, c_I += ½(V_a + V_b)·length (trapezoid
rule) and c_D += |V_b − V_a| (total variation). The same points decide
validity: a motion is valid when every point is inside the joint limits and
collision-free. Weights follow the paper's rule ω_Γ = 1 / c_Γ(q_start, q_goal)
of the straight start→goal motion.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import math

import numpy as np

from .errors import InvalidParameterError
from .field import PotentialField
from .metrics import unit_cost
from .space import ConfigurationSpace

__all__ = ['MotionCost', 'MotionBatch', 'CostWeights', 'PathCost']

_LOG = logging.getLogger(__name__)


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
        Weighted cost c of Eq. (1).
    valid : ndarray of shape (m,), bool
        Every interpolated point within limits and collision-free.
    """

    components: np.ndarray
    cost: np.ndarray
    valid: np.ndarray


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
    """

    def __init__(self, field: PotentialField, configuration_space: ConfigurationSpace, *,
                 resolution: float = 0.05, weights: CostWeights | None = None) -> None:
        if not (np.isfinite(resolution) and resolution > 0):
            raise InvalidParameterError(f'resolution={resolution!r}: expected > 0 rad')
        self.field = field
        self.space = configuration_space
        self.resolution = float(resolution)
        self.weights = weights or CostWeights(1.0, 1.0, 1.0)
        self._w = self.weights.as_array()
        self.scene_points = 0   # number of configurations sent to the scene

    @classmethod
    def with_straight_motion_weights(cls, field: PotentialField,
                                     configuration_space: ConfigurationSpace,
                                     q_start: np.ndarray, q_goal: np.ndarray, *,
                                     resolution: float = 0.05) -> 'MotionCost':
        """Build the cost with ω_Γ = 1 / c_Γ(q_start, q_goal) (Sec. IV-B of [1]).

        A component that is zero on the straight motion (e.g. c_D when V is
        constant along it) cannot be normalised this way: its weight falls
        back to 1 and a warning is logged.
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
        return cls(field, configuration_space, resolution=resolution,
                   weights=CostWeights(*(float(x) for x in w)))

    def motions(self, q_from: np.ndarray, q_to: np.ndarray) -> MotionBatch:
        """Costs and validity of the straight motions q_from[i] → q_to[i].

        Parameters
        ----------
        q_from, q_to : ndarray of shape (m, n)
            Start and end configurations [rad].
        """
        q_from = np.atleast_2d(np.asarray(q_from, dtype=float))
        q_to = np.atleast_2d(np.asarray(q_to, dtype=float))
        m = q_from.shape[0]
        delta = q_to - q_from
        if m == 1:
            return self._single_motion(q_from[0], delta[0])
        length = np.sqrt(np.einsum('ij,ij->i', delta, delta))
        pieces = np.maximum(1, np.ceil(length / self.resolution - 1e-9)).astype(np.intp)
        # points of motion i: q_from + (j / p_i) Δq_i, j = 0 … p_i
        counts = pieces + 1
        ends = np.cumsum(counts)
        offsets = ends - counts
        owner = np.repeat(np.arange(m), counts)
        frac = (np.arange(ends[-1]) - offsets[owner]) / pieces[owner]
        points = q_from[owner] + frac[:, None] * delta[owner]
        evaluation = self.field.evaluate(points)
        self.scene_points += points.shape[0]
        ok = evaluation.valid & self.space.contains(points)
        valid = np.logical_and.reduceat(ok, offsets)
        v = evaluation.value
        # c_I: trapezoid rule, piece length × (Σ V − ½ (V_first + V_last))
        c_i = (length / pieces) * (np.add.reduceat(v, offsets)
                                   - 0.5 * (v[offsets] + v[ends - 1]))
        # c_D: total variation Σ |V_b − V_a| over the pieces of each motion
        dv = np.zeros_like(v)
        dv[:-1] = np.abs(np.diff(v))
        dv[ends - 1] = 0.0
        c_d = np.add.reduceat(dv, offsets)
        comp = np.column_stack([length, c_i, c_d])
        return MotionBatch(comp, comp @ self._w, valid)

    def _single_motion(self, q_from: np.ndarray, delta: np.ndarray) -> MotionBatch:
        """:meth:`motions` for one motion, with fewer numpy calls (the hot path)."""
        length = math.sqrt(float(delta @ delta))
        pieces = max(1, math.ceil(length / self.resolution - 1e-9))
        points = q_from + (np.arange(pieces + 1) / pieces)[:, None] * delta
        evaluation = self.field.evaluate(points)
        self.scene_points += pieces + 1
        v = evaluation.value
        valid = bool(evaluation.valid.all()) and bool(self.space.contains(points).all())
        c_i = (length / pieces) * (float(v.sum()) - 0.5 * (v[0] + v[-1]))
        c_d = float(np.abs(np.diff(v)).sum())
        comp = np.array([[length, c_i, c_d]])
        return MotionBatch(comp, comp @ self._w, np.array([valid]))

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

    def lower_bound(self, q: np.ndarray, q_goal: np.ndarray) -> np.ndarray | float:
        """Admissible cost-to-go h(q) = ω_P ‖q_goal − q‖ (c_I, c_D ≥ 0)."""
        d = np.linalg.norm(np.asarray(q_goal) - np.asarray(q), axis=-1)
        return self.weights.path * d

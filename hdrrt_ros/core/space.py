"""Configuration space C and the affine planning spaces planners work in.

A planner never works on joint vectors directly: it works in the coordinates
``x`` of a :class:`PlanningSpace`, an affine map ``q = origin + basis @ x``
with box bounds on ``x``. The full joint space is the identity map; the
synergy subspace B_k of [1] (Sec. IV-C) is ``q = b + U_k c``. Because the
basis is orthonormal, distances and step lengths in ``x`` equal those in C.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .errors import InvalidParameterError, InvalidProblemError

__all__ = ['ConfigurationSpace', 'PlanningSpace', 'SIDES']

#: Arms of a dual-arm robot, in the order of its joint vector (left arm's joints first).
SIDES = ('left', 'right')


class ConfigurationSpace:
    """Box-bounded joint space C ⊂ R^n with named joints.

    Parameters
    ----------
    lower, upper : array-like of shape (n_joints,)
        Joint limits [rad].
    joint_names : sequence of str, optional
        Joint names; defaults to ``joint_0 … joint_{n-1}``.
    """

    def __init__(self, lower: Sequence[float], upper: Sequence[float],
                 joint_names: Sequence[str] | None = None) -> None:
        lower_ = np.asarray(lower, dtype=float).reshape(-1)
        upper_ = np.asarray(upper, dtype=float).reshape(-1)
        if lower_.shape != upper_.shape or lower_.size == 0:
            raise InvalidParameterError(
                f'joint limits: lower has shape {lower_.shape}, upper {upper_.shape}; '
                'expected two non-empty vectors of equal length')
        if not (np.all(np.isfinite(lower_)) and np.all(np.isfinite(upper_))):
            raise InvalidParameterError('joint limits must be finite numbers')
        if np.any(upper_ <= lower_):
            bad = np.flatnonzero(upper_ <= lower_).tolist()
            raise InvalidParameterError(
                f'joint limits: upper <= lower for joint indices {bad}')
        names = list(joint_names) if joint_names is not None else [
            f'joint_{i}' for i in range(lower_.size)]
        if len(names) != lower_.size or len(set(names)) != len(names):
            raise InvalidParameterError(
                f'joint_names {names}: expected {lower_.size} distinct names')
        self.lower = lower_
        self.upper = upper_
        self.joint_names = tuple(names)
        self.lower.setflags(write=False)
        self.upper.setflags(write=False)

    @property
    def dim(self) -> int:
        """Return the number of joints n."""
        return self.lower.size

    def contains(self, q: np.ndarray) -> np.ndarray | bool:
        """Whether ``q`` (shape (n,) or (m, n)) lies within the joint limits."""
        q = np.asarray(q, dtype=float)
        inside = np.all((q >= self.lower) & (q <= self.upper), axis=-1)
        return bool(inside) if q.ndim == 1 else inside

    def check_configuration(self, q: Sequence[float], what: str = 'q') -> np.ndarray:
        """Validate a configuration and return it as a float array.

        Raises
        ------
        InvalidProblemError
            If ``q`` has the wrong size, contains NaN/inf or violates a limit;
            the message names ``what``, the joint and the limit.
        """
        try:
            q_ = np.asarray(q, dtype=float).reshape(-1)
        except (TypeError, ValueError) as err:
            raise InvalidProblemError(f'{what}: not a numeric vector ({err})') from err
        if q_.size != self.dim:
            raise InvalidProblemError(
                f'{what} has {q_.size} values; expected {self.dim} '
                f'(joints {list(self.joint_names)})')
        if not np.all(np.isfinite(q_)):
            bad = [self.joint_names[i] for i in np.flatnonzero(~np.isfinite(q_))]
            raise InvalidProblemError(f'{what} has non-finite values at joints {bad}')
        outside = np.flatnonzero((q_ < self.lower) | (q_ > self.upper))
        if outside.size:
            i = int(outside[0])
            raise InvalidProblemError(
                f'{what}: joint {self.joint_names[i]}={q_[i]:.6g} rad is outside its '
                f'limits [{self.lower[i]:.6g}, {self.upper[i]:.6g}]')
        return q_

    def full_space(self) -> 'PlanningSpace':
        """Return the identity planning space: plan in the whole of C."""
        n = self.dim
        return PlanningSpace(self, origin=np.zeros(n), basis=np.eye(n),
                             lower=self.lower, upper=self.upper, name='C')


class PlanningSpace:
    """Affine planning coordinates ``q = origin + basis @ x`` with a box on x.

    Parameters
    ----------
    configuration_space : ConfigurationSpace
        The joint space C the lifted configurations live in.
    origin : ndarray of shape (n,)
        Affine offset b [rad].
    basis : ndarray of shape (n, k)
        Orthonormal columns (e.g. the first k zero-order synergies u_j).
    lower, upper : ndarray of shape (k,)
        Bounds of the planning coordinates.
    name : str
        ``'C'`` for the full space, ``'B_k'`` for a synergy subspace.
    """

    def __init__(self, configuration_space: ConfigurationSpace, *, origin: np.ndarray,
                 basis: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                 name: str) -> None:
        basis = np.asarray(basis, dtype=float)
        n = configuration_space.dim
        if basis.ndim != 2 or basis.shape[0] != n or not 1 <= basis.shape[1] <= n:
            raise InvalidParameterError(
                f'basis has shape {basis.shape}; expected ({n}, k) with 1 <= k <= {n}')
        if not np.allclose(basis.T @ basis, np.eye(basis.shape[1]), atol=1e-8):
            raise InvalidParameterError('basis columns must be orthonormal')
        self.configuration_space = configuration_space
        self.origin = np.asarray(origin, dtype=float).reshape(n)
        self.basis = basis
        self.lower = np.asarray(lower, dtype=float).reshape(basis.shape[1])
        self.upper = np.asarray(upper, dtype=float).reshape(basis.shape[1])
        if np.any(self.upper <= self.lower):
            raise InvalidParameterError('planning-space bounds: upper <= lower')
        self.name = name
        self.is_identity = (basis.shape[1] == n and np.array_equal(basis, np.eye(n))
                            and not np.any(self.origin))

    @property
    def dim(self) -> int:
        """Return the dimension k of the planning coordinates."""
        return self.basis.shape[1]

    def lift(self, x: np.ndarray) -> np.ndarray:
        """Map planning coordinates (k,) or (m, k) to configurations in C."""
        x = np.asarray(x, dtype=float)
        if self.is_identity:
            return x
        return self.origin + x @ self.basis.T

    def project(self, q: np.ndarray) -> np.ndarray:
        """Orthogonal projection of configurations onto the planning coordinates."""
        q = np.asarray(q, dtype=float)
        if self.is_identity:
            return q
        return (q - self.origin) @ self.basis

    def project_gradient(self, grad_q: np.ndarray) -> np.ndarray:
        """Chain rule for gradients: ∂f/∂x = basisᵀ ∂f/∂q."""
        return grad_q if self.is_identity else grad_q @ self.basis

    def sample_uniform(self, rng: np.random.Generator, n: int | None = None) -> np.ndarray:
        """Uniform samples in the coordinate box, shape (k,) or (n, k)."""
        size = self.dim if n is None else (n, self.dim)
        return rng.uniform(self.lower, self.upper, size=size)

    def scaled(self, factor: float) -> 'PlanningSpace':
        """Return a copy whose box has its half-widths times ``factor`` (> 0), same centre."""
        if not (math.isfinite(factor) and factor > 0.0):
            raise InvalidParameterError(f'box scale {factor!r}: expected a finite factor > 0')
        centre, half = (self.lower + self.upper) / 2.0, (self.upper - self.lower) / 2.0
        return PlanningSpace(self.configuration_space, origin=self.origin, basis=self.basis,
                             lower=centre - factor * half, upper=centre + factor * half,
                             name=self.name)

    def including(self, points: np.ndarray) -> 'PlanningSpace':
        """Return a copy whose box is enlarged to contain ``points`` (m, k)."""
        points = np.atleast_2d(points)
        return PlanningSpace(self.configuration_space, origin=self.origin,
                             basis=self.basis,
                             lower=np.minimum(self.lower, points.min(axis=0)),
                             upper=np.maximum(self.upper, points.max(axis=0)),
                             name=self.name)

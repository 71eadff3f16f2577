r"""Analytic inverse kinematics of Universal Robots arms (UR3, UR5, UR10).

The human wrist poses of [1] (Sec. III-A) are mapped onto the two UR5 arms by
solving the inverse kinematics of each arm at every sample. A UR arm has up to
eight solutions per pose. This module gives all of them in closed form
(Hawkins [2]), labels each one with its *branch* and follows one branch
continuously along a trajectory.

Kinematics
----------
The standard DH convention of the UR data sheets: the transform from the DH
base frame 0 to the DH flange frame 6 is

.. math::

    T_{06}(θ) = \prod_{i=1}^{6} R_z(θ_i)\, T_z(d_i)\, T_x(a_i)\, R_x(α_i),

with a_1 = a_4 = a_5 = a_6 = 0, d_2 = d_3 = 0 and
α = (π/2, 0, 0, π/2, −π/2, 0). Joints 2, 3 and 4 are parallel.

Branches
--------
The Jacobian determinant of a UR arm factors as (Hawkins [2])

.. math::

    \det J = a_2 a_3 \sin θ_3 \sin θ_5\,
              (a_2 \cos θ_2 + a_3 \cos(θ_2 + θ_3) + d_5 \sin(θ_2 + θ_3 + θ_4)),

and the sign of each factor labels a branch, so every branch is a connected,
singularity-free region of joint space and a smooth joint path away from the
singularities never changes its label:

* ``shoulder`` = sign(x_1 · o_5), the last factor: whether the point o_5 (the
  origin of DH frame 5, where the wrist-1 and wrist-2 axes meet the wrist-2
  common normal) lies on the +x_1 or the −x_1 side of the plane through the
  base axis and the shoulder-lift axis. It is the choice between the two
  solutions θ_1 = φ + atan2(d_4, ±√(r² − d_4²)) of the base angle, with
  (r, φ) the polar coordinates of o_5 about the base axis. The shoulder
  singularity is r = |d_4| (the two choices merge); r < |d_4| is unreachable.
* ``elbow`` = sign(sin θ_3): +1 for θ_3 ∈ (0, π). When the forearm reaches
  toward −x_1 (x_1 · (o_3 − o_1) < 0; in 93 % of random UR5 poses this is the
  shoulder −1 side), elbow +1 puts the elbow on the +z_0 side of the line
  from the shoulder o_1 to the wrist o_3 ("elbow up" with the base upright);
  toward +x_1 it is the other way round. The elbow singularity is the
  stretched or folded arm, sin θ_3 = 0.
* ``wrist`` = sign(sin θ_5): the wrist "flip". The wrist singularity is
  sin θ_5 = 0, where the axes of joints 2, 3, 4 and 6 are parallel and only
  θ_4 ± θ_6 is determined; the solver then keeps θ_6 of a reference
  configuration (the previous sample) and solves θ_4 for it.

On a singularity the label is the one of the construction (the sign chosen in
the closed form); :func:`branch_of` maps a zero factor to +1.

Joint ranges of UR arms are ±2π: every angle has two or three equivalents
within the limits. The closed form returns principal values;
:func:`nearest_equivalent` picks, per joint, the 2π-equivalent nearest to a
reference within the limits.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
[2] K. P. Hawkins, "Analytic inverse kinematics for the Universal Robots
    UR-5/UR-10 arms", Georgia Institute of Technology, technical report, 2013.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import itertools
import logging
import math
from typing import Any, NamedTuple

import numpy as np

from ..core.errors import HdrrtError, InvalidParameterError
from ..core.params import param, ParamsBase

__all__ = ['Branch', 'branch_of', 'BRANCHES', 'DhParams', 'IkError', 'IkSolutions',
           'nearest_equivalent', 'NotUrLikeError', 'pose_error', 'UR10', 'UR3', 'UR5', 'ur5_fk',
           'ur5_ik', 'ur_fk', 'ur_ik', 'ur_jacobian', 'UrIkParams']


_LOG = logging.getLogger(__name__)
_TWO_PI = 2.0 * math.pi
_ALPHA = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)


class IkError(HdrrtError, ValueError):
    """A pose, joint vector or kinematic description given to the IK is malformed."""


class NotUrLikeError(IkError):
    """A kinematic chain (URDF/pinocchio model) does not have the UR structure."""


# --------------------------------------------------------------------------------------------
# DH parameters and branches
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class DhParams:
    """DH lengths of a UR arm (standard DH, α = (π/2, 0, 0, π/2, −π/2, 0)).

    Parameters
    ----------
    d1, a2, a3, d4, d5, d6 : float
        The non-zero DH lengths of the UR data sheets [m] (a2, a3 < 0 for the
        UR family).
    name : str
        Model name, quoted in messages.
    """

    d1: float
    a2: float
    a3: float
    d4: float
    d5: float
    d6: float
    name: str = 'UR'

    def __post_init__(self) -> None:
        for key in ('d1', 'a2', 'a3', 'd4', 'd5', 'd6'):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, (int, float)) \
                    or not math.isfinite(value):
                raise InvalidParameterError(
                    f'DhParams({self.name}).{key}={value!r}: expected a finite length [m]')
        if self.a2 == 0.0 or self.a3 == 0.0:
            raise InvalidParameterError(
                f'DhParams({self.name}): a2={self.a2}, a3={self.a3}; the closed form needs '
                'two non-zero link lengths')

    @property
    def d(self) -> np.ndarray:
        """Return d_1 … d_6 [m]."""
        return np.array([self.d1, 0.0, 0.0, self.d4, self.d5, self.d6])

    @property
    def a(self) -> np.ndarray:
        """Return a_1 … a_6 [m]."""
        return np.array([0.0, self.a2, self.a3, 0.0, 0.0, 0.0])

    @property
    def alpha(self) -> np.ndarray:
        """Return α_1 … α_6 [rad]."""
        return np.array(_ALPHA)


#: UR5 of the UR data sheet (the arms of [1]).
UR5 = DhParams(d1=0.089159, a2=-0.425, a3=-0.39225, d4=0.10915, d5=0.09465, d6=0.0823,
               name='UR5')
#: UR3 of the UR data sheet.
UR3 = DhParams(d1=0.1519, a2=-0.24365, a3=-0.21325, d4=0.11235, d5=0.08535, d6=0.0819,
               name='UR3')
#: UR10 of the UR data sheet.
UR10 = DhParams(d1=0.1273, a2=-0.612, a3=-0.5723, d4=0.163941, d5=0.1157, d6=0.0922,
                name='UR10')


class Branch(NamedTuple):
    """IK branch: signs (+1/−1) of the three Jacobian factors (module docstring)."""

    shoulder: int
    elbow: int
    wrist: int

    @property
    def index(self) -> int:
        """Return the row of this branch in :data:`BRANCHES` and in IK outputs."""
        return 4 * (self.shoulder < 0) + 2 * (self.elbow < 0) + (self.wrist < 0)

    @classmethod
    def coerce(cls, value: Any) -> 'Branch':
        """Build a branch from a Branch, a row index or three signs."""
        if isinstance(value, Branch):
            return value
        if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
            if not 0 <= int(value) < 8:
                raise IkError(f'branch index {value!r}: expected 0 … 7')
            return BRANCHES[int(value)]
        try:
            signs = tuple(int(s) for s in value)
        except (TypeError, ValueError) as err:
            raise IkError(f'branch {value!r}: expected a Branch, an index 0 … 7 or three '
                          'signs (shoulder, elbow, wrist)') from err
        if len(signs) != 3 or any(s not in (-1, 1) for s in signs):
            raise IkError(f'branch {value!r}: expected three signs ±1 '
                          '(shoulder, elbow, wrist)')
        return cls(*signs)

    def __str__(self) -> str:
        """Return e.g. ``shoulder+ elbow- wrist+``."""
        def sign(v: int) -> str:
            return '+' if v > 0 else '-'
        return f'shoulder{sign(self.shoulder)} elbow{sign(self.elbow)} wrist{sign(self.wrist)}'


#: The eight branches in the row order of the IK outputs.
BRANCHES: tuple[Branch, ...] = tuple(
    Branch(s, e, w) for s, e, w in itertools.product((1, -1), repeat=3))
_BRANCH_TABLE = np.array(BRANCHES, dtype=int)
_BRANCH_TABLE.setflags(write=False)


@dataclass(frozen=True)
class UrIkParams(ParamsBase):
    """Tolerances of the closed form and of the damped-least-squares refinement."""

    reach_tol_m: float = param(
        1e-9, 0.0, 1e-3, 'Targets outside the reachable set by less than this are clipped '
        'onto it [m]')
    wrist_singular_tol: float = param(
        1e-10, 0.0, 1e-3, 'Below this |sin θ5| the wrist is singular and θ6 is taken from the '
        'reference configuration')
    rotation_weight_m: float = param(
        0.1, 1e-6, 10.0, 'Length that weighs rotation errors against position errors in the '
        'refinement [m/rad]')
    dls_damping: float = param(
        1e-3, 1e-9, 1.0, 'Damping λ of the damped least squares Δθ = Jᵀ(JJᵀ + λ²I)⁻¹e')
    dls_max_iterations: int = param(50, 1, 10_000, 'Iteration budget of the refinement')
    verify_tol: float = param(
        1e-9, 1e-15, 1e-3, 'Max pose error [m, rad] accepted when matching a URDF chain to the '
        'DH model')


_DEFAULT_PARAMS = UrIkParams()


# --------------------------------------------------------------------------------------------
# Forward kinematics and Jacobian
# --------------------------------------------------------------------------------------------

def _dh_matrix(theta: np.ndarray, d: float, a: float, alpha: float) -> np.ndarray:
    """Return R_z(θ) T_z(d) T_x(a) R_x(α) for a batch of θ, shape (..., 4, 4)."""
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    if abs(ca) < 1e-15:
        ca = 0.0
    if abs(sa) < 1e-15:
        sa = 0.0
    out = np.zeros(np.shape(theta) + (4, 4))
    out[..., 0, 0] = ct
    out[..., 0, 1] = -st * ca
    out[..., 0, 2] = st * sa
    out[..., 0, 3] = a * ct
    out[..., 1, 0] = st
    out[..., 1, 1] = ct * ca
    out[..., 1, 2] = -ct * sa
    out[..., 1, 3] = a * st
    out[..., 2, 1] = sa
    out[..., 2, 2] = ca
    out[..., 2, 3] = d
    out[..., 3, 3] = 1.0
    return out


def _rigid_inverse(T: np.ndarray) -> np.ndarray:
    """Invert rigid transforms (..., 4, 4)."""
    out = np.zeros_like(T)
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum('...ij,...j->...i', Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def _check_joints(q: Any, what: str = 'q') -> np.ndarray:
    """Validate joint vectors of shape (6,) or (N, 6)."""
    try:
        q_ = np.asarray(q, dtype=float)
    except (TypeError, ValueError) as err:
        raise IkError(f'{what}: expected numbers, got {type(q).__name__}') from err
    if q_.ndim not in (1, 2) or q_.shape[-1] != 6:
        raise IkError(f'{what} has shape {q_.shape}; expected (6,) or (n_samples, 6)')
    if not np.all(np.isfinite(q_)):
        bad = np.flatnonzero(~np.all(np.isfinite(q_.reshape(-1, 6)), axis=1))
        raise IkError(f'{what}: NaN or inf in sample(s) {bad[:10].tolist()}')
    return q_


def _check_poses(T: Any, what: str = 'T') -> np.ndarray:
    """Validate homogeneous transforms of shape (4, 4) or (N, 4, 4)."""
    try:
        T_ = np.asarray(T, dtype=float)
    except (TypeError, ValueError) as err:
        raise IkError(f'{what}: expected numbers, got {type(T).__name__}') from err
    if T_.ndim not in (2, 3) or T_.shape[-2:] != (4, 4):
        raise IkError(f'{what} has shape {T_.shape}; expected (4, 4) or (n_samples, 4, 4)')
    flat = T_.reshape(-1, 4, 4)
    bad = ~np.all(np.isfinite(flat), axis=(1, 2))
    if np.any(bad):
        raise IkError(f'{what}: NaN or inf in pose(s) {np.flatnonzero(bad)[:10].tolist()}')
    R = flat[:, :3, :3]
    ortho = np.max(np.abs(np.einsum('nji,njk->nik', R, R) - np.eye(3)), axis=(1, 2))
    det = np.linalg.det(R)
    bottom = np.max(np.abs(flat[:, 3] - np.array([0.0, 0.0, 0.0, 1.0])), axis=1)
    bad = (ortho > 1e-6) | (det < 0) | (bottom > 1e-9)
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        raise IkError(
            f'{what}[{i}] is not a rigid transform (|RᵀR − I| = {ortho[i]:.2e}, det R = '
            f'{det[i]:.6f}, bottom row {flat[i, 3].tolist()}); expected a rotation matrix and '
            f'the bottom row [0, 0, 0, 1] ({int(np.sum(bad))} bad pose(s))')
    return T_


def _fk_frames(theta: np.ndarray, dh: DhParams) -> np.ndarray:
    """Return T_00 … T_06 of a batch, shape (..., 7, 4, 4)."""
    d, a, alpha = dh.d, dh.a, dh.alpha
    frames = np.empty(theta.shape[:-1] + (7, 4, 4))
    frames[..., 0, :, :] = np.eye(4)
    for i in range(6):
        frames[..., i + 1, :, :] = frames[..., i, :, :] @ _dh_matrix(
            theta[..., i], d[i], a[i], alpha[i])
    return frames


def ur_fk(q: Any, dh: DhParams = UR5) -> np.ndarray:
    """Compute the forward kinematics T_06(θ), DH base → DH flange.

    Parameters
    ----------
    q : array-like of shape (6,) or (n_samples, 6)
        DH joint angles θ_1 … θ_6 [rad].
    dh : DhParams
        Arm lengths (default UR5).

    Returns
    -------
    ndarray of shape (4, 4) or (n_samples, 4, 4)
        Homogeneous transforms [m].
    """
    theta = _check_joints(q)
    return _fk_frames(theta, dh)[..., 6, :, :]


def ur_jacobian(q: Any, dh: DhParams = UR5) -> np.ndarray:
    """Compute the geometric Jacobian of the DH flange, in the DH base frame.

    Column i is (z_{i−1} × (o_6 − o_{i−1}), z_{i−1}): the linear velocity of
    the flange origin and the angular velocity per unit θ̇_i.

    Parameters
    ----------
    q : array-like of shape (6,) or (n_samples, 6)
        DH joint angles [rad].
    dh : DhParams
        Arm lengths.

    Returns
    -------
    ndarray of shape (6, 6) or (n_samples, 6, 6)
        Rows (v_x, v_y, v_z, ω_x, ω_y, ω_z) [m/rad, 1].
    """
    return _jacobian_from_frames(_fk_frames(_check_joints(q), dh))


def _jacobian_from_frames(frames: np.ndarray) -> np.ndarray:
    z = frames[..., :6, :3, 2]
    o = frames[..., :6, :3, 3]
    p = frames[..., 6:7, :3, 3]
    lin = np.cross(z, p - o)
    return np.concatenate([np.swapaxes(lin, -1, -2), np.swapaxes(z, -1, -2)], axis=-2)


def branch_of(q: Any, dh: DhParams = UR5) -> np.ndarray:
    """Label joint configurations with their branch (module docstring).

    Parameters
    ----------
    q : array-like of shape (6,) or (n_samples, 6)
        DH joint angles [rad].
    dh : DhParams
        Arm lengths.

    Returns
    -------
    ndarray of int, shape (3,) or (n_samples, 3)
        Signs (shoulder, elbow, wrist); a zero factor counts as +1.
    """
    th = _check_joints(q)
    t2, t3, t4 = th[..., 1], th[..., 2], th[..., 3]
    shoulder = dh.a2 * np.cos(t2) + dh.a3 * np.cos(t2 + t3) + dh.d5 * np.sin(t2 + t3 + t4)
    factors = np.stack([shoulder, np.sin(t3), np.sin(th[..., 4])], axis=-1)
    return np.where(factors >= 0, 1, -1)


def pose_error(T: np.ndarray, T_target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the position error [m] and rotation angle error [rad] of poses.

    The angle of R_targetᵀ R is computed as atan2(|sin|, cos), exact also for
    tiny errors.

    Parameters
    ----------
    T, T_target : ndarray of shape (..., 4, 4)
        Reached and desired poses.
    """
    pos = np.linalg.norm(T[..., :3, 3] - T_target[..., :3, 3], axis=-1)
    R = np.einsum('...ji,...jk->...ik', T_target[..., :3, :3], T[..., :3, :3])
    vee = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0],
                    R[..., 1, 0] - R[..., 0, 1]], axis=-1)
    rot = np.arctan2(0.5 * np.linalg.norm(vee, axis=-1),
                     0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1.0))
    return pos, rot


# --------------------------------------------------------------------------------------------
# Closed-form inverse kinematics
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class IkSolutions:
    """All eight IK solutions of one pose or of a batch of poses.

    Attributes
    ----------
    q : ndarray of shape (8, 6) or (n_samples, 8, 6)
        Joint angles per branch (row order of :data:`BRANCHES`) [rad]; NaN
        rows where the branch cannot reach the pose.
    valid : ndarray of bool, shape (8,) or (n_samples, 8)
        The branch reaches the pose (within the joint limits, if given).
    wrist_singular : ndarray of bool, shape (8,) or (n_samples, 8)
        |sin θ5| below the tolerance: θ6 was taken from the reference.
    """

    q: np.ndarray
    valid: np.ndarray
    wrist_singular: np.ndarray
    branches: np.ndarray = field(default_factory=lambda: _BRANCH_TABLE)


def _ik_dh(T: np.ndarray, dh: DhParams, theta_ref: np.ndarray | None,
           params: UrIkParams, clip: bool = False
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve a batch (N, 4, 4) in closed form; return q (N, 8, 6), valid, wrist_singular.

    With ``clip`` every out-of-reach quantity is clipped onto the boundary
    (shoulder: r = |d_4|, elbow: |cos θ_3| = 1): the rows are then all finite
    and approximate unreachable poses with the orientation kept.
    """
    n = T.shape[0]
    tol = math.inf if clip else params.reach_tol_m
    if theta_ref is None:
        theta_ref = np.zeros((n, 6))
    signs = np.array([1.0, -1.0])
    p6 = T[:, :3, 3]
    z6 = T[:, :3, 2]
    # o_5 = p_6 − d_6 z_6 (α_6 = 0, so z_5 = z_6)
    p5 = p6 - dh.d6 * z6
    r2 = p5[:, 0] ** 2 + p5[:, 1] ** 2
    r = np.sqrt(r2)
    phi = np.arctan2(p5[:, 1], p5[:, 0])
    # θ_1 = φ + atan2(d_4, ±√(r² − d_4²)): o_5 · z_1 = d_4 with z_1 = (sin θ_1, −cos θ_1, 0)
    h2 = r2 - dh.d4 ** 2
    reach_sh = r >= abs(dh.d4) - tol
    h = np.sqrt(np.maximum(h2, 0.0))
    theta1 = phi[:, None] + np.arctan2(np.full((n, 1), dh.d4), signs[None, :] * h[:, None])
    on_axis = r <= tol          # only reachable when |d_4| ≤ tol: θ_1 is free
    theta1 = np.where(on_axis[:, None], theta_ref[:, :1], theta1)                  # (N, 2)
    s1, c1 = np.sin(theta1), np.cos(theta1)
    # z_1 expressed in the flange frame: u = R_06ᵀ z_1 = (s5 c6, −s5 s6, c5)
    z1 = np.stack([s1, -c1, np.zeros_like(s1)], axis=-1)                             # (N, 2, 3)
    u = np.einsum('nji,nsj->nsi', T[:, :3, :3], z1)
    s5_abs = np.hypot(u[..., 0], u[..., 1])
    theta5 = np.arctan2(signs[None, None, :] * s5_abs[..., None], u[..., 2:3])    # (N, 2, 2)
    s5 = np.sin(theta5)
    singular = np.abs(s5) <= params.wrist_singular_tol
    s5_safe = np.where(singular, 1.0, s5)
    theta6 = np.arctan2(-u[..., None, 1] / s5_safe, u[..., None, 0] / s5_safe)
    theta6 = np.where(singular, theta_ref[:, None, None, 5], theta6)
    # T_14 = T_01⁻¹ T_06 T_56⁻¹ T_45⁻¹
    T01 = _dh_matrix(theta1, dh.d1, 0.0, _ALPHA[0])                                # (N, 2, 4, 4)
    T45 = _dh_matrix(theta5, dh.d5, 0.0, _ALPHA[4])                                # (N, 2, 2, ...)
    T56 = _dh_matrix(theta6, dh.d6, 0.0, _ALPHA[5])
    T16 = _rigid_inverse(T01) @ T[:, None]
    T14 = T16[:, :, None] @ _rigid_inverse(T56) @ _rigid_inverse(T45)       # (N, 2, 2, 4, 4)
    px, py = T14[..., 0, 3], T14[..., 1, 3]
    theta234 = np.arctan2(T14[..., 1, 0], T14[..., 0, 0])
    # planar 2R: |p|² = a_2² + a_3² + 2 a_2 a_3 cos θ_3
    rho2 = px ** 2 + py ** 2
    rho = np.sqrt(rho2)
    c3 = (rho2 - dh.a2 ** 2 - dh.a3 ** 2) / (2.0 * dh.a2 * dh.a3)
    slack = tol * (rho + tol) / abs(dh.a2 * dh.a3)
    reach_el = np.abs(c3) <= 1.0 + slack
    c3 = np.clip(c3, -1.0, 1.0)
    s3_abs = np.sqrt(1.0 - c3 ** 2)
    theta3 = np.arctan2(signs * s3_abs[..., None], c3[..., None])                   # (N, 2, 2, 2)
    # θ_2 = atan2(p_y, p_x) − atan2(a_3 sin θ_3, a_2 + a_3 cos θ_3)
    theta2 = (np.arctan2(py, px)[..., None]
              - np.arctan2(dh.a3 * np.sin(theta3), dh.a2 + dh.a3 * c3[..., None]))
    theta4 = theta234[..., None] - theta2 - theta3
    # axes (N, shoulder, wrist, elbow) → rows (shoulder, elbow, wrist)
    shape = theta3.shape
    q = np.stack([
        np.broadcast_to(theta1[:, :, None, None], shape),
        theta2, theta3, theta4,
        np.broadcast_to(theta5[..., None], shape),
        np.broadcast_to(theta6[..., None], shape),
    ], axis=-1)
    q = np.swapaxes(q, 2, 3).reshape(n, 8, 6)
    valid = np.broadcast_to(reach_sh[:, None, None, None], shape) \
        & np.broadcast_to(reach_el[..., None], shape)
    valid = np.swapaxes(valid, 2, 3).reshape(n, 8)
    sing = np.swapaxes(np.broadcast_to(singular[..., None], shape), 2, 3).reshape(n, 8)
    q = (q + math.pi) % _TWO_PI - math.pi
    q = np.where(valid[..., None], q, np.nan)
    return q, valid, sing


def nearest_equivalent(q: Any, q_ref: Any, lower: Any, upper: Any,
                       tol: float = 1e-12) -> tuple[np.ndarray, np.ndarray]:
    """Pick, per joint, the 2π-equivalent of q nearest to q_ref within the limits.

    Parameters
    ----------
    q : array-like of shape (..., 6)
        Joint angles [rad] (NaN propagates).
    q_ref : array-like broadcastable to q
        Reference angles, e.g. the previous sample [rad].
    lower, upper : array-like of shape (6,)
        Joint limits [rad].
    tol : float
        Slack on the limits [rad].

    Returns
    -------
    q_out : ndarray, same shape as q
        The chosen equivalents [rad].
    within : ndarray of bool, shape q.shape[:-1]
        Every joint has an equivalent within the limits.
    """
    q = np.asarray(q, dtype=float)
    lower = np.asarray(lower, dtype=float)
    upper = np.asarray(upper, dtype=float)
    out = q + _TWO_PI * np.round((np.asarray(q_ref, dtype=float) - q) / _TWO_PI)
    above = out > upper + tol
    out = np.where(above, out - _TWO_PI * np.ceil((out - upper - tol) / _TWO_PI), out)
    below = out < lower - tol
    out = np.where(below, out + _TWO_PI * np.ceil((lower - tol - out) / _TWO_PI), out)
    with np.errstate(invalid='ignore'):
        within = np.all((out >= lower - tol) & (out <= upper + tol), axis=-1)
    return out, within


def ur_ik(T: Any, dh: DhParams = UR5, *, q_ref: Any = None,
          limits: tuple[Any, Any] | None = None,
          params: UrIkParams | None = None) -> IkSolutions:
    """Solve the inverse kinematics of a UR arm in closed form (Hawkins [2]).

    Parameters
    ----------
    T : array-like of shape (4, 4) or (n_samples, 4, 4)
        Desired DH flange poses in the DH base frame [m].
    dh : DhParams
        Arm lengths (default UR5).
    q_ref : array-like of shape (6,) or (n_samples, 6), optional
        Reference configuration [rad]: gives θ_6 where the wrist is singular
        (0 if omitted) and, with ``limits``, the 2π-equivalents chosen.
    limits : (lower, upper), optional
        Joint limits [rad], arrays of shape (6,). With limits, every joint is
        moved to its 2π-equivalent nearest to ``q_ref`` (or 0) within them and a
        solution without one is invalid. Without, angles are in [−π, π).
    params : UrIkParams, optional
        Tolerances.

    Returns
    -------
    IkSolutions
        Eight rows per pose in the order of :data:`BRANCHES`.
    """
    params = params or _DEFAULT_PARAMS
    T_ = _check_poses(T)
    single = T_.ndim == 2
    Tb = T_.reshape(-1, 4, 4)
    ref = None
    if q_ref is not None:
        ref = np.broadcast_to(_check_joints(q_ref, 'q_ref'), (Tb.shape[0], 6))
    q, valid, sing = _ik_dh(Tb, dh, ref, params)
    if limits is not None:
        lower, upper = _check_limits(limits)
        base = np.zeros((Tb.shape[0], 6)) if ref is None else ref
        q, within = nearest_equivalent(q, base[:, None, :], lower, upper)
        valid = valid & within
        q = np.where(valid[..., None], q, np.nan)
    if single:
        return IkSolutions(q[0], valid[0], sing[0])
    return IkSolutions(q, valid, sing)


def ur5_fk(q: Any) -> np.ndarray:
    """Compute the UR5 forward kinematics: :func:`ur_fk` with ``dh=UR5``."""
    return ur_fk(q, UR5)


def ur5_ik(T: Any, **kwargs: Any) -> IkSolutions:
    """Solve the UR5 inverse kinematics: :func:`ur_ik` with ``dh=UR5``."""
    return ur_ik(T, UR5, **kwargs)


def _check_limits(limits: tuple[Any, Any]) -> tuple[np.ndarray, np.ndarray]:
    try:
        lower = np.asarray(limits[0], dtype=float).reshape(-1)
        upper = np.asarray(limits[1], dtype=float).reshape(-1)
    except (TypeError, ValueError, IndexError) as err:
        raise IkError('limits: expected (lower, upper), two arrays of 6 angles [rad]') from err
    if lower.shape != (6,) or upper.shape != (6,) or not np.all(np.isfinite(lower)) \
            or not np.all(np.isfinite(upper)) or np.any(upper <= lower):
        raise IkError(f'limits: lower={lower.tolist()}, upper={upper.tolist()}; expected two '
                      'finite arrays of 6 angles [rad] with lower < upper')
    return lower, upper

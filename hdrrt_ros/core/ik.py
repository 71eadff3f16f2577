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
from typing import Any, NamedTuple, Sequence

import numpy as np

from .errors import HdrrtError, InvalidParameterError
from .params import param, ParamsBase

__all__ = [
    'BRANCHES',
    'Branch',
    'BranchIk',
    'DhParams',
    'IkError',
    'IkSolutions',
    'IkTrajectory',
    'NotUrLikeError',
    'UR10',
    'UR3',
    'UR5',
    'UrIkParams',
    'UrKinematics',
    'branch_of',
    'nearest_equivalent',
    'pose_error',
    'solve_trajectory',
    'ur5_fk',
    'ur5_ik',
    'ur_fk',
    'ur_ik',
    'ur_jacobian',
]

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


# --------------------------------------------------------------------------------------------
# Trajectories
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class IkTrajectory:
    """Joint trajectory of one arm solved sample by sample.

    Attributes
    ----------
    q : ndarray of shape (n_samples, 6)
        Joint angles in the chain's convention [rad]; never NaN. An unreachable
        sample holds the previous reported q (before the first reachable one:
        ``q_seed``, else the first reachable sample, else zeros within the
        limits), or the damped-least-squares refinement of it when requested.
    branch : ndarray of int, shape (n_samples, 3)
        Branch of each reported q: the label of the closed-form row; a held
        sample keeps the previous label, a refined one gets :func:`branch_of`.
    reachable : ndarray of bool, shape (n_samples,)
        An exact solution of the followed branch exists within the limits.
    refined : ndarray of bool, shape (n_samples,)
        q comes from the damped-least-squares refinement.
    wrist_singular : ndarray of bool, shape (n_samples,)
        θ6 was kept from the previous sample (|sin θ5| below tolerance).
    residual_pos_m, residual_rot_rad : ndarray of shape (n_samples,)
        Pose error of FK(q) against the target [m], [rad].
    step_rad : ndarray of shape (n_samples,)
        max_j |q_k,j − q_k−1,j| (from ``q_seed`` for k = 0, else 0) [rad].
    initial_branch : Branch
        Branch of the first reachable sample.
    """

    q: np.ndarray
    branch: np.ndarray
    reachable: np.ndarray
    refined: np.ndarray
    wrist_singular: np.ndarray
    residual_pos_m: np.ndarray
    residual_rot_rad: np.ndarray
    step_rad: np.ndarray
    initial_branch: Branch

    @property
    def n_unreachable(self) -> int:
        """Return the number of samples without an exact solution."""
        return int(np.count_nonzero(~self.reachable))

    @property
    def branch_switches(self) -> int:
        """Return the number of consecutive samples whose branches differ."""
        if len(self.branch) < 2:
            return 0
        return int(np.count_nonzero(np.any(self.branch[1:] != self.branch[:-1], axis=1)))

    @property
    def max_step_rad(self) -> float:
        """Return the largest joint step of the trajectory [rad]."""
        return float(np.max(self.step_rad)) if len(self.step_rad) else 0.0


# --------------------------------------------------------------------------------------------
# A UR chain in URDF coordinates
# --------------------------------------------------------------------------------------------

class UrKinematics:
    """A UR arm as it appears in a URDF: T_urdf(q) = A · T_06(s ⊙ q + o) · B.

    Parameters
    ----------
    dh : DhParams
        Arm lengths.
    base_from_dh : array-like of shape (4, 4), optional
        A: pose of the DH base frame in the URDF base frame (identity).
    flange_to_tool : array-like of shape (4, 4), optional
        B: pose of the URDF tool frame in the DH flange frame (identity).
    joint_sign, joint_offset : array-like of shape (6,), optional
        θ = s ⊙ q + o maps URDF joint values to DH angles (ones, zeros).
    lower, upper : array-like of shape (6,), optional
        Joint limits of q [rad] (±2π).
    joint_names : sequence of str, optional
        Names of the six joints, in chain order.
    params : UrIkParams, optional
        Tolerances.
    """

    def __init__(self, dh: DhParams = UR5, *, base_from_dh: Any = None,
                 flange_to_tool: Any = None, joint_sign: Any = None, joint_offset: Any = None,
                 lower: Any = None, upper: Any = None,
                 joint_names: Sequence[str] | None = None,
                 params: UrIkParams | None = None) -> None:
        self.dh = dh
        self.params = params or _DEFAULT_PARAMS
        self.base_from_dh = np.eye(4) if base_from_dh is None else _check_poses(
            base_from_dh, 'base_from_dh').reshape(4, 4).copy()
        self.flange_to_tool = np.eye(4) if flange_to_tool is None else _check_poses(
            flange_to_tool, 'flange_to_tool').reshape(4, 4).copy()
        self.joint_sign = np.ones(6) if joint_sign is None else np.asarray(
            joint_sign, dtype=float).reshape(-1)
        if self.joint_sign.shape != (6,) or not np.all(np.abs(self.joint_sign) == 1.0):
            raise IkError(f'joint_sign={self.joint_sign.tolist()}: expected six values ±1')
        self.joint_offset = np.zeros(6) if joint_offset is None else _check_joints(
            joint_offset, 'joint_offset').reshape(6).copy()
        self.lower, self.upper = _check_limits((
            np.full(6, -_TWO_PI) if lower is None else lower,
            np.full(6, _TWO_PI) if upper is None else upper))
        self.joint_names = tuple(joint_names) if joint_names is not None else tuple(
            f'joint_{i + 1}' for i in range(6))
        if len(self.joint_names) != 6:
            raise IkError(f'joint_names {list(self.joint_names)}: expected six names')
        self._A_inv = _rigid_inverse(self.base_from_dh)
        self._B_inv = _rigid_inverse(self.flange_to_tool)
        #: max pose error of the model against the source chain (set by from_pinocchio)
        self.verified_error: float | None = None

    # -- conversions -----------------------------------------------------------------------
    def to_dh(self, q: Any) -> np.ndarray:
        """Map URDF joint values q to DH angles θ = s ⊙ q + o."""
        return self.joint_sign * np.asarray(q, dtype=float) + self.joint_offset

    def from_dh(self, theta: Any) -> np.ndarray:
        """Map DH angles θ to URDF joint values q = s ⊙ (θ − o)."""
        return self.joint_sign * (np.asarray(theta, dtype=float) - self.joint_offset)

    def tool_to_flange_pose(self, T: np.ndarray) -> np.ndarray:
        """Map URDF tool poses (…, 4, 4) to DH flange poses A⁻¹ T B⁻¹."""
        return self._A_inv @ T @ self._B_inv

    # -- kinematics ------------------------------------------------------------------------
    def fk(self, q: Any) -> np.ndarray:
        """Compute the URDF tool pose in the URDF base frame, (4, 4) or (n_samples, 4, 4)."""
        q_ = _check_joints(q)
        return self.base_from_dh @ _fk_frames(self.to_dh(q_), self.dh)[..., 6, :, :] \
            @ self.flange_to_tool

    def branch_of(self, q: Any) -> np.ndarray:
        """Label URDF joint values with their branch, (3,) or (n_samples, 3)."""
        return branch_of(self.to_dh(_check_joints(q)), self.dh)

    def ik(self, T: Any, q_ref: Any = None) -> IkSolutions:
        """Solve all eight branches for URDF tool poses.

        Parameters
        ----------
        T : array-like of shape (4, 4) or (n_samples, 4, 4)
            Tool poses in the URDF base frame [m].
        q_ref : array-like of shape (6,) or (n_samples, 6), optional
            Reference joint values [rad] (θ6 at the wrist singularity and the
            2π-equivalents); 0 if omitted.

        Returns
        -------
        IkSolutions
            URDF joint values within the limits (invalid rows are NaN).
        """
        T_ = _check_poses(T)
        single = T_.ndim == 2
        Tb = self.tool_to_flange_pose(T_.reshape(-1, 4, 4))
        ref = np.zeros((Tb.shape[0], 6)) if q_ref is None else np.broadcast_to(
            _check_joints(q_ref, 'q_ref'), (Tb.shape[0], 6))
        theta, valid, sing = _ik_dh(Tb, self.dh, self.to_dh(ref), self.params)
        q, within = nearest_equivalent(self.from_dh(theta), ref[:, None, :], self.lower,
                                       self.upper)
        valid = valid & within
        q = np.where(valid[..., None], q, np.nan)
        if single:
            return IkSolutions(q[0], valid[0], sing[0])
        return IkSolutions(q, valid, sing)

    def refine(self, T: Any, q_start: Any) -> np.ndarray:
        """Move q toward a tool pose by damped least squares (for slightly unreachable poses).

        Levenberg–Marquardt on ‖e_p‖² + (ℓ‖e_r‖)², ℓ = ``params.rotation_weight_m``:
        Δq = Jᵀ(JJᵀ + λ²I)⁻¹ e with the tool Jacobian J (from :func:`ur_jacobian`),
        the joint limits enforced by clipping. A step leaving the branch of
        ``q_start`` is halved until it stays inside; it is accepted if it lowers
        the error (λ shrinks tenfold), else λ grows tenfold. The result is therefore the closest
        approach within the start branch, typically the arm stretched to the
        elbow singularity for a target beyond reach.

        Parameters
        ----------
        T : array-like of shape (4, 4)
            Tool pose in the URDF base frame [m].
        q_start : array-like of shape (6,)
            Start joint values [rad], e.g. the previous sample.

        Returns
        -------
        ndarray of shape (6,)
            Refined joint values [rad].
        """
        T_ = _check_poses(T).reshape(4, 4)
        target = self._A_inv @ T_                               # tool pose in the DH base
        q = np.clip(_check_joints(q_start, 'q_start').reshape(6).copy(), self.lower, self.upper)
        weight = np.array([1.0, 1.0, 1.0] + [self.params.rotation_weight_m] * 3)
        start_branch = branch_of(self.to_dh(q), self.dh)
        # second start: the closed form of the branch clipped onto its reach boundary
        # (orientation exact); a stretched elbow is a stationary point that Gauss–Newton
        # approaches only slowly from inside
        theta_c, _, _ = _ik_dh(self.tool_to_flange_pose(T_)[None], self.dh,
                               self.to_dh(q)[None], self.params, clip=True)
        theta_c = _project_on_branch(theta_c[0, Branch(*start_branch).index], start_branch)
        q_clip, _ = nearest_equivalent(self.from_dh(theta_c), q, self.lower, self.upper)
        q_clip = np.clip(q_clip, self.lower, self.upper)

        def residual(q_: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            frames = _fk_frames(self.to_dh(q_), self.dh)
            tool = frames[6] @ self.flange_to_tool
            e_r = _rotation_vector(target[:3, :3] @ tool[:3, :3].T)
            return weight * np.concatenate([target[:3, 3] - tool[:3, 3], e_r]), frames

        e, frames = residual(q)
        cost = float(e @ e)
        if np.array_equal(branch_of(self.to_dh(q_clip), self.dh), start_branch):
            e_c, frames_c = residual(q_clip)
            if float(e_c @ e_c) < cost:
                q, e, frames, cost = q_clip, e_c, frames_c, float(e_c @ e_c)
        lam = self.params.dls_damping
        for _ in range(self.params.dls_max_iterations):
            J = _jacobian_from_frames(frames) * self.joint_sign[None, :]
            # the tool point moves as v_t = v_6 + ω × (p_t − p_6)
            lever = frames[6, :3, :3] @ self.flange_to_tool[:3, 3]
            J[:3] -= np.cross(lever[None, :], J[3:].T).T
            J *= weight[:, None]
            dq = J.T @ np.linalg.solve(J @ J.T + lam ** 2 * np.eye(6), e)
            # stay inside the start branch, whose boundary is a singularity: project θ3
            # and θ5 onto it (sin θ = 0, nudged inside), halve the step for the shoulder
            for _ in range(30):
                theta_new = _project_on_branch(self.to_dh(np.clip(q + dq, self.lower,
                                                                  self.upper)), start_branch)
                q_new = np.clip(self.from_dh(theta_new), self.lower, self.upper)
                same = np.array_equal(branch_of(self.to_dh(q_new), self.dh), start_branch)
                if same:
                    break
                dq = 0.5 * dq
            e_new, frames_new = residual(q_new)
            cost_new = float(e_new @ e_new)
            if cost_new < cost and same:
                converged = cost - cost_new <= 1e-9 * cost or np.max(np.abs(dq)) < 1e-12
                q, e, frames, cost = q_new, e_new, frames_new, cost_new
                lam = max(lam / 10.0, 1e-9)
                if converged or cost < 1e-24:
                    break
            else:
                lam *= 10.0
                if lam > 1e3:
                    break
        return q

    def solve_trajectory(self, T_targets: Any, *, branch: Any = None, q_seed: Any = None,
                         switch_branches: bool = False,
                         unreachable: str = 'hold') -> IkTrajectory:
        """Solve a sequence of tool poses continuously on one IK branch.

        The first sample takes the solution of ``branch`` (nearest ``q_seed``
        among the 2π-equivalents) or, without a branch, the solution nearest
        ``q_seed`` among all eight. Every later sample takes the solution of the
        same branch nearest the previous q (2π-equivalents within the limits);
        with ``switch_branches`` the nearest of all eight instead, and every
        change of branch is counted.

        Parameters
        ----------
        T_targets : array-like of shape (n_samples, 4, 4)
            Tool poses in the URDF base frame [m].
        branch : Branch, int or (int, int, int), optional
            Branch to follow (required without ``q_seed``).
        q_seed : array-like of shape (6,), optional
            Configuration before the first sample [rad].
        switch_branches : bool
            Follow the nearest solution of any branch instead of one branch.
        unreachable : {'hold', 'refine'}
            q reported for an unreachable sample: the previous q, or the
            damped-least-squares refinement (:meth:`refine`) started from it.
            Either way the sample is flagged in ``reachable``.

        Returns
        -------
        IkTrajectory
            Joint values, flags, residuals (FK of q against the target) and steps.

        Notes
        -----
        On one branch a path through a singularity cannot continue smoothly:
        beyond the wrist singularity the same branch is (θ4 ± π, −θ5, θ6 ± π).
        Such a crossing shows as a jump in ``step_rad`` (never as a branch
        switch); with ``switch_branches`` it is a branch switch and no jump.
        Check both ``branch_switches`` and ``max_step_rad``.
        """
        if unreachable not in ('hold', 'refine'):
            raise IkError(f"unreachable={unreachable!r}: expected 'hold' or 'refine'")
        T_ = _check_poses(T_targets, 'T_targets')
        if T_.ndim != 3 or T_.shape[0] == 0:
            raise IkError(f'T_targets has shape {T_.shape}; expected (n_samples, 4, 4) with '
                          'n_samples >= 1')
        seed = None if q_seed is None else _check_joints(q_seed, 'q_seed').reshape(-1)
        if seed is not None and seed.shape != (6,):
            raise IkError(f'q_seed has shape {seed.shape}; expected (6,)')
        wanted = None if branch is None else Branch.coerce(branch)
        if wanted is None and seed is None:
            raise IkError('solve_trajectory: give a branch, a q_seed or both')
        n = T_.shape[0]
        Tb = self.tool_to_flange_pose(T_)
        theta_all, valid_all, sing_all = _ik_dh(Tb, self.dh, None, self.params)
        q_all = self.from_dh(theta_all)

        q_out = np.zeros((n, 6))
        labels = np.zeros((n, 3), dtype=int)
        reachable = np.zeros(n, dtype=bool)
        refined = np.zeros(n, dtype=bool)
        singular = np.zeros(n, dtype=bool)
        q_prev = seed
        row = None if wanted is None else wanted.index
        pending = []                       # unreachable samples before any q is known
        for k in range(n):
            if q_prev is None:
                # no reference yet: principal values, followed branch only
                cand, within = nearest_equivalent(q_all[k, row], np.zeros(6), self.lower,
                                                  self.upper)
                ok = valid_all[k, row] and within
                if ok and sing_all[k, row]:
                    cand, ok = self._resolve_singular(Tb[k], row, np.zeros(6))
                if not ok:
                    pending.append(k)
                    continue
                q_out[k], labels[k], reachable[k] = cand, _BRANCH_TABLE[row], True
                singular[k] = sing_all[k, row]
                q_prev = cand
                continue
            rows = np.arange(8) if (switch_branches or row is None) else np.array([row])
            cand, within = nearest_equivalent(q_all[k, rows], q_prev, self.lower, self.upper)
            ok = valid_all[k, rows] & within
            if np.any(ok):
                dist = np.where(ok, np.sum((cand - q_prev) ** 2, axis=1), np.inf)
                j = int(np.argmin(dist))
                best, best_row = cand[j], int(rows[j])
                if sing_all[k, best_row]:
                    best, good = self._resolve_singular(Tb[k], best_row, q_prev)
                    singular[k] = True
                    if not good:
                        ok[:] = False
                if np.any(ok):
                    if row is None:
                        row = best_row
                    q_out[k], labels[k], reachable[k] = best, _BRANCH_TABLE[best_row], True
                    q_prev = best
                    continue
            # unreachable: hold (keeping the label) or refine from the previous q
            refined[k] = unreachable == 'refine'
            if refined[k]:
                q_out[k] = self.refine(T_[k], q_prev)
                labels[k] = self.branch_of(q_out[k])
            else:
                q_out[k] = q_prev
                labels[k] = labels[k - 1] if k > 0 else self.branch_of(q_prev)
            q_prev = q_out[k]
        if pending:
            if seed is not None:
                fill, fill_label = seed, self.branch_of(seed)
            elif np.any(reachable):
                first = int(np.flatnonzero(reachable)[0])
                fill, fill_label = q_out[first], labels[first]
            else:
                fill = np.clip(np.zeros(6), self.lower, self.upper)
                fill_label = self.branch_of(fill)
            for k in pending:
                refined[k] = unreachable == 'refine'
                if refined[k]:
                    q_out[k] = self.refine(T_[k], fill)
                    labels[k] = self.branch_of(q_out[k])
                else:
                    q_out[k], labels[k] = fill, fill_label
        if np.any(~reachable):
            _LOG.debug('solve_trajectory: %d of %d samples unreachable in %s',
                       int(np.count_nonzero(~reachable)), n,
                       wanted if wanted is not None else 'any branch')
        pos, rot = pose_error(self.fk(q_out), T_)
        step = np.zeros(n)
        step[1:] = np.max(np.abs(np.diff(q_out, axis=0)), axis=1)
        if seed is not None:
            step[0] = float(np.max(np.abs(q_out[0] - seed)))
        first = int(np.flatnonzero(reachable)[0]) if np.any(reachable) else 0
        initial = Branch(*(int(v) for v in labels[first]))
        return IkTrajectory(q=q_out, branch=labels, reachable=reachable, refined=refined,
                            wrist_singular=singular, residual_pos_m=pos, residual_rot_rad=rot,
                            step_rad=step, initial_branch=initial)

    def _resolve_singular(self, T_flange: np.ndarray, row: int,
                          q_ref: np.ndarray) -> tuple[np.ndarray, bool]:
        """Re-solve one singular-wrist pose with θ6 taken from q_ref."""
        theta, valid, _ = _ik_dh(T_flange[None], self.dh, self.to_dh(q_ref)[None], self.params)
        q, within = nearest_equivalent(self.from_dh(theta[0, row]), q_ref, self.lower,
                                       self.upper)
        return q, bool(valid[0, row] and within)

    # -- construction from a pinocchio model --------------------------------------------------
    @classmethod
    def from_pinocchio(cls, model: Any, base_frame: str, tool_frame: str,
                       joint_names: Sequence[str], dh: DhParams = UR5, *,
                       params: UrIkParams | None = None,
                       rng: np.random.Generator | None = None) -> 'UrKinematics':
        """Match a UR chain of a pinocchio model to the DH model.

        Finds A (URDF base → DH base), B (DH flange → URDF tool) and the joint
        signs and offsets θ = s ⊙ q + o such that
        T_base→tool(q) = A · T_06(θ) · B, from the joint axes at q = 0: the DH
        frames are rebuilt joint by joint from the axis lines (z_{i−1} along
        axis i, x_i along the common normal, d_i and a_i from ``dh``), with the
        conventions o_1 = o_6 = 0 (A and B absorb them) and, among equivalent
        assignments, the fewest negative signs. The result is verified at
        random q against pinocchio to ``params.verify_tol``.

        Parameters
        ----------
        model : pinocchio.Model
            Kinematic model (e.g. ``pin.buildModelFromXML(urdf)``).
        base_frame, tool_frame : str
            Frame names of the arm base and of the tool.
        joint_names : sequence of str
            The six revolute joints from base to tool.
        dh : DhParams
            Expected arm lengths.
        params : UrIkParams, optional
            Tolerances.
        rng : numpy.random.Generator, optional
            Draws the verification configurations (seed 0 by default).

        Raises
        ------
        NotUrLikeError
            If a frame or joint is missing, the joints are not six revolute
            joints in chain order between the frames, or their axes do not fit
            the DH lengths of ``dh``.
        """
        import pinocchio as pin     # only this constructor needs pinocchio

        params = params or UrIkParams()
        rng = rng if rng is not None else np.random.default_rng(0)
        chain = _PinChain(pin, model, base_frame, tool_frame, list(joint_names))
        lines = chain.axis_lines()
        T_zero = chain.relative_pose(np.zeros(6))
        candidates, why = _rebuild_dh_frames(lines, dh, tol=1e-6)
        if not candidates:
            raise NotUrLikeError(
                f'{chain.where}: the joint axes do not fit the {dh.name} DH model: {why}')
        q_test = rng.uniform(np.maximum(chain.lower, -math.pi),
                             np.minimum(chain.upper, math.pi), (16, 6))
        T_test = np.array([chain.relative_pose(q) for q in q_test])
        best_err = math.inf
        for signs, offsets, A, F6 in candidates:
            B = _rigid_inverse(F6) @ T_zero
            kin = cls(dh, base_from_dh=A, flange_to_tool=B, joint_sign=signs,
                      joint_offset=offsets, lower=chain.lower, upper=chain.upper,
                      joint_names=chain.joint_names, params=params)
            pos, rot = pose_error(kin.fk(q_test), T_test)
            err = float(max(np.max(pos), np.max(rot)))
            best_err = min(best_err, err)
            if err <= params.verify_tol:
                kin.verified_error = err
                _LOG.debug('from_pinocchio: %s matched, signs %s, offsets %s, error %.2e',
                           chain.where, signs.tolist(), offsets.tolist(), err)
                return kin
        raise NotUrLikeError(
            f'{chain.where}: the DH model reproduces the chain only to {best_err:.3e} '
            f'(m or rad) at random q, expected <= {params.verify_tol:g}; check the DH lengths '
            f'({dh.name}) and that the joints are the ones of one UR arm in order')


def solve_trajectory(T_targets: Any, *, branch: Any = None, q_seed: Any = None,
                     limits: tuple[Any, Any] | None = None, dh: DhParams = UR5,
                     switch_branches: bool = False, unreachable: str = 'hold',
                     params: UrIkParams | None = None) -> IkTrajectory:
    """Solve DH flange poses continuously on one branch (:meth:`UrKinematics.solve_trajectory`).

    Parameters
    ----------
    T_targets : array-like of shape (n_samples, 4, 4)
        DH flange poses in the DH base frame [m].
    branch, q_seed, switch_branches, unreachable
        As in :meth:`UrKinematics.solve_trajectory`.
    limits : (lower, upper), optional
        Joint limits [rad] (±2π).
    dh : DhParams
        Arm lengths.
    params : UrIkParams, optional
        Tolerances.
    """
    lower, upper = limits if limits is not None else (None, None)
    kin = UrKinematics(dh, lower=lower, upper=upper, params=params)
    return kin.solve_trajectory(T_targets, branch=branch, q_seed=q_seed,
                                switch_branches=switch_branches, unreachable=unreachable)


# --------------------------------------------------------------------------------------------
# One pose, one branch, plain floats (the live recorder's per-sample path)
# --------------------------------------------------------------------------------------------

class BranchIk:
    """Closed-form IK of one branch for one pose near a previous q, in plain Python floats.

    The per-sample step of :meth:`UrKinematics.solve_trajectory` for the
    common case, without its batch machinery: only the followed branch's
    closed form is evaluated (the formulas of :func:`ur_ik`, with the signs of
    ``branch``), the 2π-equivalent nearest ``q_previous`` within the limits is
    taken (:func:`nearest_equivalent`) and the residual is the pose error of
    the DH forward kinematics of that q against the target. The
    numpy batch path costs ~1 ms per pose in array set-up; this one ~30 µs.

    :meth:`solve` returns None whenever the batch path would do more than
    this: the pose is out of reach of the branch or has no equivalent within
    the limits (``hold``/``refine`` handling), the wrist is singular (θ6
    taken from the reference), or an input is not finite. The caller then
    runs :meth:`UrKinematics.solve_trajectory` on that sample, so the result
    is the same q in every case (a test asserts it on whole trials).

    Parameters
    ----------
    kinematics : UrKinematics
        The arm (DH lengths, base and tool transforms, joint signs, offsets, limits).
    branch : Branch, int or (int, int, int)
        The branch to follow.
    """

    def __init__(self, kinematics: 'UrKinematics', branch: Any) -> None:
        kin = kinematics
        self.kinematics = kin
        self.branch = Branch.coerce(branch)
        dh = kin.dh
        self._dh = (dh.d1, dh.a2, dh.a3, dh.d4, dh.d5, dh.d6)
        self._d = tuple(float(v) for v in dh.d)
        self._a = tuple(float(v) for v in dh.a)
        self._ca = tuple(0.0 if abs(math.cos(v)) < 1e-15 else math.cos(v) for v in _ALPHA)
        self._sa = tuple(0.0 if abs(math.sin(v)) < 1e-15 else math.sin(v) for v in _ALPHA)
        self._A_inv = kin._A_inv[:3].tolist()
        self._B_inv = kin._B_inv[:3].tolist()
        self._p_B = kin.flange_to_tool[:3, 3].tolist()
        self._sign = kin.joint_sign.tolist()
        self._offset = kin.joint_offset.tolist()
        self._lower = kin.lower.tolist()
        self._upper = kin.upper.tolist()
        p = kin.params
        self._reach_tol = p.reach_tol_m
        self._wrist_tol = p.wrist_singular_tol

    def solve(self, R_tool: Sequence[Sequence[float]], p_tool: Sequence[float],
              q_previous: Sequence[float]) -> tuple[list[float], float, float] | None:
        """Solve one URDF tool pose on the branch, nearest the previous joint values.

        Parameters
        ----------
        R_tool : 3 × 3 nested sequence of float
            Tool orientation in the URDF base frame (rows).
        p_tool : sequence of 3 float
            Tool position in the URDF base frame [m].
        q_previous : sequence of 6 float
            The previous joint values [rad].

        Returns
        -------
        (q, residual_pos_m, residual_rot_rad) or None
            The joint values (list of 6) [rad] and the pose error of their
            forward kinematics [m], [rad]; None when the batch path must decide
            (class notes).
        """
        d1, a2, a3, d4, d5, d6 = self._dh
        tol = self._reach_tol
        sh, el, wr = self.branch
        # DH flange pose Tb = A⁻¹ T B⁻¹
        A, B = self._A_inv, self._B_inv
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R_tool
        px_, py_, pz_ = p_tool
        # T B⁻¹: rotation R R_B⁻¹, translation R p_B⁻¹ + p
        Tr = []
        for r0, r1, r2, pt in ((r00, r01, r02, px_), (r10, r11, r12, py_),
                               (r20, r21, r22, pz_)):
            Tr.append((r0 * B[0][0] + r1 * B[1][0] + r2 * B[2][0],
                       r0 * B[0][1] + r1 * B[1][1] + r2 * B[2][1],
                       r0 * B[0][2] + r1 * B[1][2] + r2 * B[2][2],
                       r0 * B[0][3] + r1 * B[1][3] + r2 * B[2][3] + pt))
        Tb = [[A[i][0] * Tr[0][j] + A[i][1] * Tr[1][j] + A[i][2] * Tr[2][j] for j in range(4)]
              for i in range(3)]
        for i in range(3):
            Tb[i][3] += A[i][3]
        if not all(math.isfinite(v) for row in Tb for v in row):
            return None
        # o_5 = p_6 − d_6 z_6
        x5 = Tb[0][3] - d6 * Tb[0][2]
        y5 = Tb[1][3] - d6 * Tb[1][2]
        r2 = x5 * x5 + y5 * y5
        r = math.sqrt(r2)
        if not r >= abs(d4) - tol or r <= tol:
            return None                               # shoulder out of reach (or on the axis)
        # θ_1 = φ + atan2(d_4, ±√(r² − d_4²))
        h = math.sqrt(max(r2 - d4 * d4, 0.0))
        t1 = math.atan2(y5, x5) + math.atan2(d4, sh * h)
        s1, c1 = math.sin(t1), math.cos(t1)
        # u = R_06ᵀ z_1, z_1 = (sin θ_1, −cos θ_1, 0)
        u0 = Tb[0][0] * s1 - Tb[1][0] * c1
        u1 = Tb[0][1] * s1 - Tb[1][1] * c1
        u2 = Tb[0][2] * s1 - Tb[1][2] * c1
        t5 = math.atan2(wr * math.hypot(u0, u1), u2)
        s5, c5 = math.sin(t5), math.cos(t5)
        if abs(s5) <= self._wrist_tol:
            return None                               # θ_6 from the reference: batch path
        t6 = math.atan2(-u1 / s5, u0 / s5)
        s6, c6 = math.sin(t6), math.cos(t6)
        # T_16 = T_01⁻¹ Tb (rows 0 and 1), T_14 = T_16 T_46⁻¹ with
        # R_46 row 0 = (c5 c6, −c5 s6, −s5) and T_46⁻¹ translation (d5 s6, d5 c6, −d6)
        row0 = [c1 * Tb[0][j] + s1 * Tb[1][j] for j in range(4)]
        row1 = Tb[2][:3] + [Tb[2][3] - d1]
        e0, e1, e2 = c5 * c6, -c5 * s6, -s5
        f0, f1, f2 = d5 * s6, d5 * c6, -d6
        m00 = row0[0] * e0 + row0[1] * e1 + row0[2] * e2
        m10 = row1[0] * e0 + row1[1] * e1 + row1[2] * e2
        px = row0[0] * f0 + row0[1] * f1 + row0[2] * f2 + row0[3]
        py = row1[0] * f0 + row1[1] * f1 + row1[2] * f2 + row1[3]
        t234 = math.atan2(m10, m00)
        # planar 2R: |p|² = a_2² + a_3² + 2 a_2 a_3 cos θ_3
        rho2 = px * px + py * py
        rho = math.sqrt(rho2)
        c3 = (rho2 - a2 * a2 - a3 * a3) / (2.0 * a2 * a3)
        if not abs(c3) <= 1.0 + tol * (rho + tol) / abs(a2 * a3):
            return None                               # elbow out of reach
        c3 = min(1.0, max(-1.0, c3))
        t3 = math.atan2(el * math.sqrt(1.0 - c3 * c3), c3)
        t2 = math.atan2(py, px) - math.atan2(a3 * math.sin(t3), a2 + a3 * c3)
        t4 = t234 - t2 - t3
        # principal values, URDF joints, nearest 2π-equivalents within the limits
        q = []
        for theta, s, o, ref, low, high in zip((t1, t2, t3, t4, t5, t6), self._sign,
                                               self._offset, q_previous, self._lower,
                                               self._upper):
            v = s * ((theta + math.pi) % _TWO_PI - math.pi - o)
            v += _TWO_PI * round((ref - v) / _TWO_PI)
            if v > high + 1e-12:
                v -= _TWO_PI * math.ceil((v - high - 1e-12) / _TWO_PI)
            if v < low - 1e-12:
                v += _TWO_PI * math.ceil((low - 1e-12 - v) / _TWO_PI)
            if not low - 1e-12 <= v <= high + 1e-12:
                return None                           # no equivalent within the limits
            q.append(v)
        pos, rot = self._residual(q, Tb)
        return q, pos, rot

    def _residual(self, q: list[float], Tb: list[list[float]]) -> tuple[float, float]:
        """Return the pose error of FK(q) against the DH flange target, as :func:`pose_error`.

        With T = A T_06 B and the target A Tb B: position error
        ‖(R_06 − R_b) p_B + p_06 − p_b‖, rotation angle of R_bᵀ R_06.
        """
        M = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]
        for i, (v, s, o) in enumerate(zip(q, self._sign, self._offset)):
            theta = s * v + o
            ct, st = math.cos(theta), math.sin(theta)
            a, d, ca, sa = self._a[i], self._d[i], self._ca[i], self._sa[i]
            # M ← M R_z(θ) T_z(d) T_x(a) R_x(α), row by row
            for row in M:
                x = row[0] * ct + row[1] * st
                y = row[1] * ct - row[0] * st
                row[3] += a * x + row[2] * d
                row[0], row[1], row[2] = x, y * ca + row[2] * sa, row[2] * ca - y * sa
        pB = self._p_B
        err = [(M[i][0] - Tb[i][0]) * pB[0] + (M[i][1] - Tb[i][1]) * pB[1]
               + (M[i][2] - Tb[i][2]) * pB[2] + M[i][3] - Tb[i][3] for i in range(3)]
        pos = math.sqrt(err[0] * err[0] + err[1] * err[1] + err[2] * err[2])
        # E = R_bᵀ R_06: angle from its trace and skew part
        E = [[Tb[0][i] * M[0][j] + Tb[1][i] * M[1][j] + Tb[2][i] * M[2][j] for j in range(3)]
             for i in range(3)]
        vx, vy, vz = E[2][1] - E[1][2], E[0][2] - E[2][0], E[1][0] - E[0][1]
        rot = math.atan2(0.5 * math.sqrt(vx * vx + vy * vy + vz * vz),
                         0.5 * (E[0][0] + E[1][1] + E[2][2] - 1.0))
        return pos, rot


def _project_on_branch(theta: np.ndarray, branch: np.ndarray, margin: float = 1e-9
                       ) -> np.ndarray:
    """Move θ3 and θ5 that left the elbow and wrist signs of branch back onto the boundary."""
    theta = theta.copy()
    for label, j in ((branch[1], 2), (branch[2], 4)):
        if (1 if math.sin(theta[j]) >= 0 else -1) != label:
            k = round(theta[j] / math.pi)
            # sin(kπ + ε) has the sign of (−1)^k ε
            theta[j] = k * math.pi + label * (-1) ** (k % 2) * margin
    return theta


def _rotation_vector(R: np.ndarray) -> np.ndarray:
    """Return the rotation vector (axis · angle) of a rotation matrix."""
    vee = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s = np.linalg.norm(vee)
    c = 0.5 * (np.trace(R) - 1.0)
    angle = math.atan2(s, c)
    if s < 1e-12:
        if c > 0:
            return vee
        # angle ≈ π: axis from the symmetric part
        M = 0.5 * (R + np.eye(3))
        axis = M[:, int(np.argmax(np.diag(M)))]
        return angle * axis / np.linalg.norm(axis)
    return vee * (angle / s)


# --------------------------------------------------------------------------------------------
# Matching a URDF chain to the DH model
# --------------------------------------------------------------------------------------------

class _PinChain:
    """Six revolute joints of a pinocchio model between two frames."""

    def __init__(self, pin: Any, model: Any, base_frame: str, tool_frame: str,
                 joint_names: list[str]) -> None:
        self.pin, self.model = pin, model
        self.data = model.createData()
        self.where = f'chain {base_frame} → {tool_frame}'
        for frame in (base_frame, tool_frame):
            if not model.existFrame(frame):
                raise NotUrLikeError(f'{self.where}: the model has no frame {frame!r}')
        if len(joint_names) != 6:
            raise NotUrLikeError(f'{self.where}: joint_names {joint_names}: expected six names')
        self.base_id = model.getFrameId(base_frame)
        self.tool_id = model.getFrameId(tool_frame)
        self.joint_ids = []
        for name in joint_names:
            if not model.existJointName(name):
                raise NotUrLikeError(f'{self.where}: the model has no joint {name!r}')
            jid = model.getJointId(name)
            joint = model.joints[jid]
            if joint.nq != 1 or joint.nv != 1:
                raise NotUrLikeError(
                    f'{self.where}: joint {name!r} is a {joint.shortname()} with nq={joint.nq}; '
                    'expected a revolute joint (URDF type "revolute", not "continuous")')
            self.joint_ids.append(jid)
        tool_parent = model.frames[self.tool_id].parentJoint
        base_parent = model.frames[self.base_id].parentJoint
        support = list(model.supports[tool_parent])
        if base_parent not in support:
            raise NotUrLikeError(f'{self.where}: {base_frame!r} is not on the path from the '
                                 f'root to {tool_frame!r}')
        between = support[support.index(base_parent) + 1:]
        if between != self.joint_ids:
            names = [model.names[j] for j in between]
            raise NotUrLikeError(
                f'{self.where}: the joints between the frames are {names}; expected exactly '
                f'{joint_names} in this order')
        self.joint_names = tuple(joint_names)
        self.idx_q = [model.joints[j].idx_q for j in self.joint_ids]
        self.idx_v = [model.joints[j].idx_v for j in self.joint_ids]
        lower = np.array([model.lowerPositionLimit[i] for i in self.idx_q])
        upper = np.array([model.upperPositionLimit[i] for i in self.idx_q])
        bad = ~np.isfinite(lower) | ~np.isfinite(upper) | (upper <= lower)
        self.lower = np.where(bad, -_TWO_PI, lower)
        self.upper = np.where(bad, _TWO_PI, upper)
        self.q_neutral = pin.neutral(model)

    def _full(self, q: np.ndarray) -> np.ndarray:
        q_full = self.q_neutral.copy()
        q_full[self.idx_q] = q
        return q_full

    def relative_pose(self, q: np.ndarray) -> np.ndarray:
        """Return base⁻¹ · tool at the six joint values q."""
        pin = self.pin
        pin.framesForwardKinematics(self.model, self.data, self._full(q))
        oMb = self.data.oMf[self.base_id].homogeneous
        oMt = self.data.oMf[self.tool_id].homogeneous
        return _rigid_inverse(oMb) @ oMt

    def axis_lines(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Return (point, unit direction) of each joint axis in the base frame at q = 0."""
        pin = self.pin
        q_full = self._full(np.zeros(6))
        pin.computeJointJacobians(self.model, self.data, q_full)
        pin.updateFramePlacements(self.model, self.data)
        bMo = _rigid_inverse(self.data.oMf[self.base_id].homogeneous)
        lines = []
        for name, jid, iv in zip(self.joint_names, self.joint_ids, self.idx_v):
            J = pin.getJointJacobian(self.model, self.data, jid, pin.ReferenceFrame.LOCAL)
            v, w = J[:3, iv], J[3:, iv]
            if np.linalg.norm(v) > 1e-9 or abs(np.linalg.norm(w) - 1.0) > 1e-9:
                raise NotUrLikeError(
                    f'{self.where}: joint {name!r} moves as (v={v.tolist()}, ω={w.tolist()}) '
                    'in its frame; expected a pure rotation about a unit axis')
            oMi = self.data.oMi[jid].homogeneous
            bMi = bMo @ oMi
            lines.append((bMi[:3, 3].copy(), bMi[:3, :3] @ w))
        return lines


def _foot(point: np.ndarray, line: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Return the closest point of a line (p, unit ω) to a point."""
    p, w = line
    return p + w * float(np.dot(point - p, w))


def _angle_deg(u: np.ndarray, v: np.ndarray) -> float:
    return math.degrees(math.acos(float(np.clip(np.dot(u, v), -1.0, 1.0))))


def _frame(x: np.ndarray, z: np.ndarray, o: np.ndarray) -> np.ndarray:
    F = np.eye(4)
    F[:3, 0], F[:3, 1], F[:3, 2], F[:3, 3] = x, np.cross(z, x), z, o
    return F


def _x_from_axes(z_prev: np.ndarray, z: np.ndarray, alpha: float) -> np.ndarray:
    """Return x_i from z_{i−1} and z_i = cos α z_{i−1} − sin α (z_{i−1} × x_i)."""
    w = (math.cos(alpha) * z_prev - z) / math.sin(alpha)
    return np.cross(w, z_prev)


_Candidate = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _rebuild_dh_frames(lines: list[tuple[np.ndarray, np.ndarray]], dh: DhParams,
                       tol: float) -> tuple[list[_Candidate], str]:
    """Rebuild the DH frames F_0 … F_6 from the joint axis lines at q = 0.

    Returns the candidates (signs, offsets, F_0 = A, F_6) sorted by preference
    (fewest negative signs, smallest offsets) and, when none fits, the reason.
    """
    d, a, alpha = dh.d, dh.a, dh.alpha
    results: list[_Candidate] = []
    reasons: list[tuple[int, str]] = []

    def fail(depth: int, text: str) -> None:
        reasons.append((depth, text))

    for s1, s2 in itertools.product((1.0, -1.0), repeat=2):
        z0, z1 = s1 * lines[0][1], s2 * lines[1][1]
        if abs(float(np.dot(z0, z1)) - math.cos(alpha[0])) > tol:
            # report real misfits only, not a wrong sign choice
            if abs(abs(float(np.dot(z0, z1))) - abs(math.cos(alpha[0]))) > tol:
                fail(1, f'axes 1 and 2 make {_angle_deg(z0, z1):.4f}°, expected '
                        f'{math.degrees(alpha[0]):.1f}°')
            continue
        x1 = _x_from_axes(z0, z1, alpha[0])
        # o_1 = o_0 + d_1 z_0 + a_1 x_1 on axis 2, o_0 = P_1 + t z_0 on axis 1
        p1, p2, w2 = lines[0][0], lines[1][0], lines[1][1]
        D = np.eye(3) - np.outer(w2, w2)
        base = p1 + d[0] * z0 + a[0] * x1 - p2
        Dz = D @ z0
        t = -float(np.dot(Dz, D @ base)) / float(np.dot(Dz, Dz))
        o0 = p1 + t * z0
        o1 = o0 + d[0] * z0 + a[0] * x1
        gap = float(np.linalg.norm(o1 - _foot(o1, lines[1])))
        if gap > tol:
            fail(1, f'axes 1 and 2 are {gap:.6f} m apart, expected a_1 = {a[0]} m')
            continue
        frames = [_frame(x1, z0, o0), _frame(x1, z1, o1)]
        stack = [(frames, [s1, s2], [0.0])]
        while stack:
            frames, signs, offsets = stack.pop()
            i = len(frames) - 1      # next: F_{i+1}, from F_i and joint i + 1 (0-based i)
            if i == 6:
                results.append((np.array(signs), np.array(offsets + [0.0]), frames[0],
                                frames[6]))
                continue
            F = frames[-1]
            x_prev, z_prev, o_prev = F[:3, 0], F[:3, 2], F[:3, 3]
            y_prev = F[:3, 1]
            c = o_prev + d[i] * z_prev
            if i == 5:
                # last frame: θ_6 offset 0 by convention
                F6 = F @ _dh_matrix(np.array(0.0), d[5], a[5], alpha[5])
                stack.append((frames + [F6], signs, offsets))
                continue
            for s in (1.0, -1.0):
                z = s * lines[i + 1][1]
                if abs(float(np.dot(z_prev, z)) - math.cos(alpha[i])) > tol:
                    if abs(abs(float(np.dot(z_prev, z))) - abs(math.cos(alpha[i]))) > tol:
                        fail(i + 1, f'axes {i + 1} and {i + 2} make '
                                    f'{_angle_deg(z_prev, z):.4f}°, expected '
                                    f'{math.degrees(alpha[i]):.1f}°')
                    continue
                if abs(math.sin(alpha[i])) > 0.5:
                    x = _x_from_axes(z_prev, z, alpha[i])
                else:
                    foot = _foot(c, lines[i + 1])
                    x = (foot - c) / a[i]
                    if abs(float(np.linalg.norm(x)) - 1.0) * abs(a[i]) > tol:
                        fail(i + 1, f'parallel axes {i + 1} and {i + 2} are '
                                    f'{np.linalg.norm(foot - c):.6f} m apart, expected |a_{i + 1}|'
                                    f' = {abs(a[i])} m')
                        continue
                    x = x / np.linalg.norm(x)
                o = c + a[i] * x
                gap = float(np.linalg.norm(o - _foot(o, lines[i + 1])))
                if gap > tol:
                    fail(i + 1, f'the DH origin of frame {i} misses axis {i + 2} by {gap:.6f} m '
                                f'(d_{i + 1} = {d[i]}, a_{i + 1} = {a[i]})')
                    continue
                offset = math.atan2(float(np.dot(x, y_prev)), float(np.dot(x, x_prev)))
                stack.append((frames + [_frame(x, z, o)], signs + [s], offsets + [offset]))
    results.sort(key=lambda r: (int(np.sum(r[0] < 0)), float(np.sum(np.abs(r[1])))))
    if results:
        return results, ''
    deepest = max(depth for depth, _ in reasons)
    texts = sorted({text for depth, text in reasons if depth == deepest})
    return [], '; '.join(texts[:3])

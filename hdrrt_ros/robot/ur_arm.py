"""A UR arm as it appears in a URDF, and inverse kinematics along trajectories.

:class:`UrKinematics` places the closed-form kinematics of
:mod:`hdrrt_ros.robot.ur_kinematics` in a URDF chain,
T_urdf(q) = A · T_06(s ⊙ q + o) · B, and solves whole trajectories on one
branch (:meth:`UrKinematics.solve_trajectory`, :class:`IkTrajectory`);
:class:`BranchIk` is its per-sample fast path for live mapping.
:meth:`UrKinematics.from_pinocchio` reads A, B, s and o from a pinocchio model
(:mod:`hdrrt_ros.robot.ur_dh`).
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any, Sequence

import numpy as np

from .ur_dh import _PinChain, _rebuild_dh_frames
from .ur_kinematics import (_ALPHA, _BRANCH_TABLE, _check_joints, _check_limits, _check_poses,
                            _DEFAULT_PARAMS, _fk_frames, _ik_dh, _jacobian_from_frames, _LOG,
                            _rigid_inverse, _TWO_PI, Branch, branch_of, DhParams, IkError,
                            IkSolutions, nearest_equivalent, NotUrLikeError, pose_error, UR5,
                            UrIkParams)

__all__ = ['BranchIk', 'IkTrajectory', 'JointLimitError', 'solve_trajectory', 'UrKinematics']


class JointLimitError(IkError):
    """A continuous joint trajectory would leave the joint limits: a 2π jump is refused.

    Attributes
    ----------
    sample : int
        Index of the refused sample.
    joint : str
        Name of the joint.
    """

    def __init__(self, message: str, *, sample: int, joint: str) -> None:
        super().__init__(message)
        self.sample = sample
        self.joint = joint


class _LimitWrap(Exception):
    """Internal: the nearest equivalent of a joint left the limits at one sample."""

    def __init__(self, sample: int, joint: int, previous: float, wrapped: float) -> None:
        super().__init__(sample, joint)
        self.sample, self.joint = sample, joint
        self.previous, self.wrapped = previous, wrapped
        # the equivalent nearest the previous value (outside the limits)
        self.continuous = wrapped + _TWO_PI * round((previous - wrapped) / _TWO_PI)
        self.direction = 1 if self.continuous > wrapped else -1


def _check_no_wrap(sample: int, q: np.ndarray, q_prev: np.ndarray) -> None:
    """Raise :class:`_LimitWrap` if a joint of q is not the equivalent nearest q_prev.

    The nearest 2π-equivalent is never more than π away; a larger step means
    the limits forced the other one.
    """
    step = np.abs(q - q_prev)
    if np.any(step > math.pi + 1e-9):
        j = int(np.argmax(step))
        raise _LimitWrap(sample, j, float(q_prev[j]), float(q[j]))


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

        A joint never jumps by 2π. When the equivalent nearest the previous q
        lies beyond a joint limit (a wrist turning past +2π), the trajectory
        is solved again from the other equivalent of its first sample (start
        2π lower or higher on that joint), so that the whole motion fits in
        the range; a motion that needs more than the range, or that continues
        from ``q_seed``, is refused with :class:`JointLimitError`.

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

        Raises
        ------
        JointLimitError
            Naming the sample and the joint where the continuous motion would
            leave the joint limits and no start within the limits avoids it.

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
        Tb = self.tool_to_flange_pose(T_)
        theta_all, valid_all, sing_all = _ik_dh(Tb, self.dh, None, self.params)
        q_all = self.from_dh(theta_all)
        # The first sample takes the equivalents nearest start_ref (zeros). When the
        # continuous motion later leaves the limits of joint j, the whole trajectory is
        # solved again with start_ref[j] moved by 2π away from that limit; a motion
        # that leaves both ends of a joint's range is refused.
        start_ref = np.zeros(6)
        moved: set[tuple[int, int]] = set()
        while True:
            try:
                return self._follow(T_, Tb, q_all, valid_all, sing_all, wanted, seed,
                                    start_ref, switch_branches, unreachable)
            except _LimitWrap as wrap:
                key = (wrap.joint, wrap.direction)
                if seed is not None or (wrap.joint, -wrap.direction) in moved or key in moved:
                    raise self._wrap_error(wrap, seed is not None) from None
                moved.add(key)
                start_ref = start_ref.copy()
                start_ref[wrap.joint] -= wrap.direction * _TWO_PI

    def _wrap_error(self, wrap: '_LimitWrap', seeded: bool) -> 'JointLimitError':
        """Return the error refusing a 2π jump at one sample and joint."""
        j = wrap.joint
        name = self.joint_names[j]
        limit = self.upper[j] if wrap.direction > 0 else self.lower[j]
        why = ('the trajectory continues from q_seed, so it cannot be moved by 2π'
               if seeded else 'the motion turns this joint across both ends of its range '
                              f'[{self.lower[j]:.4f}, {self.upper[j]:.4f}] rad')
        return JointLimitError(
            f'sample {wrap.sample}: joint {name} would leave its limit {limit:.4f} rad '
            f'(continuing from {wrap.previous:.4f} rad, the nearest equivalent is '
            f'{wrap.continuous:.4f} rad); the equivalent within the limits, {wrap.wrapped:.4f} '
            f'rad, is a jump of {abs(wrap.wrapped - wrap.previous):.3f} rad, so the sample is '
            f'refused: {why}', sample=wrap.sample, joint=name)

    def _follow(self, T_: np.ndarray, Tb: np.ndarray, q_all: np.ndarray,
                valid_all: np.ndarray, sing_all: np.ndarray, wanted: Branch | None,
                seed: np.ndarray | None, start_ref: np.ndarray, switch_branches: bool,
                unreachable: str) -> IkTrajectory:
        """Follow the closed-form solutions sample by sample (:meth:`solve_trajectory`).

        Raises
        ------
        _LimitWrap
            At the first sample whose nearest equivalent leaves the limits, so that the
            only equivalent within them is a jump of more than π on some joint.
        """
        n = T_.shape[0]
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
                cand, within = nearest_equivalent(q_all[k, row], start_ref, self.lower,
                                                  self.upper)
                ok = valid_all[k, row] and within
                if ok and sing_all[k, row]:
                    cand, ok = self._resolve_singular(Tb[k], row, start_ref)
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
                    _check_no_wrap(k, best, q_prev)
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
        import pinocchio as pin  # only this constructor needs pinocchio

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
    this: the pose is out of reach of the branch or its equivalent nearest
    ``q_previous`` is beyond a limit (``hold``/``refine`` handling, or the
    :class:`JointLimitError` of a 2π jump), the wrist is singular (θ6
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
            if not low - 1e-12 <= v <= high + 1e-12:
                # the nearest equivalent is beyond a limit: the batch path refuses it
                # (JointLimitError) rather than jump by 2π
                return None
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

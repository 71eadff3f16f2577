r"""Bars of a mapped motion: accuracy, reachability, branch switches, continuity.

:class:`MappingReport` (one :class:`SideReport` per arm) measures a mapped
trial: samples within the position/rotation tolerances of the scaled wrist
pose, unreachable samples, IK branch switches, the continuity bar

.. math::

    \max_j |Δθ_{k,j}| ≤ c \max(Δφ_k,\; ‖Δw_k‖ / L_{human}) + ε,
    \quad c = 2,\; ε = 0.001\ \text{rad}

(:func:`continuity_bar`), the step against the arm's first-order response
J(q̄)⁻¹Δx, the elbow angle against the human's, joint speeds and their
slow-down factors.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Mapping

import numpy as np

__all__ = ['continuity_bar', 'MappingReport', 'rotation_steps', 'SideReport']


# --------------------------------------------------------------------------------------------
# Continuity bar and small helpers
# --------------------------------------------------------------------------------------------

def rotation_steps(rotations: np.ndarray) -> np.ndarray:
    """Return the angle [rad] of each step R_{k−1}ᵀ R_k of a rotation sequence (F − 1,)."""
    relative = np.einsum('fji,fjk->fik', rotations[:-1], rotations[1:])
    cos = 0.5 * (np.trace(relative, axis1=1, axis2=2) - 1.0)
    sin = 0.5 * np.linalg.norm(np.stack([relative[:, 2, 1] - relative[:, 1, 2],
                                         relative[:, 0, 2] - relative[:, 2, 0],
                                         relative[:, 1, 0] - relative[:, 0, 1]], axis=1), axis=1)
    return np.arctan2(sin, cos)


def continuity_bar(hand_rotation: np.ndarray, wrist: np.ndarray, arm_length_m: float, *,
                   factor: float = 2.0, slack_rad: float = 1e-3) -> np.ndarray:
    r"""Return the largest joint step allowed at each step by the continuity bar.

    .. math::

        b_k = c \max(Δφ_k,\; ‖w_k − w_{k−1}‖ / L) + ε,

    with Δφ_k the rotation angle between the hand orientations k−1 and k.
    The mapping is continuous at step k when max_j |θ_{k,j} − θ_{k−1,j}| ≤ b_k.

    Parameters
    ----------
    hand_rotation : ndarray of shape (F, 3, 3)
        Human hand orientations.
    wrist : ndarray of shape (F, 3)
        Human wrist positions [m].
    arm_length_m : float
        L, the human arm length (upper arm + forearm) [m].
    factor, slack_rad : float
        c and ε [rad].

    Returns
    -------
    ndarray of shape (F − 1,)
        b_k for k = 1 … F − 1 [rad].
    """
    displacement = np.linalg.norm(np.diff(wrist, axis=0), axis=1) / arm_length_m
    return factor * np.maximum(rotation_steps(hand_rotation), displacement) + slack_rad


def _log3(rotations: np.ndarray) -> np.ndarray:
    """Return the rotation vectors of rotation matrices (…, 3, 3) → (…, 3), angles < π."""
    axis = np.stack([rotations[..., 2, 1] - rotations[..., 1, 2],
                     rotations[..., 0, 2] - rotations[..., 2, 0],
                     rotations[..., 1, 0] - rotations[..., 0, 1]], axis=-1)
    sin = 0.5 * np.linalg.norm(axis, axis=-1)
    cos = 0.5 * (np.trace(rotations, axis1=-2, axis2=-1) - 1.0)
    angle = np.arctan2(sin, cos)
    factor = np.where(sin > 1e-12, 0.5 * angle / np.where(sin > 1e-12, sin, 1.0), 0.5)
    return factor[..., None] * axis


def _unit(v: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(norm > 0.0, norm, 1.0)


# --------------------------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SideReport:
    """Bars of one arm over one mapped trial (module docstring, item 5).

    Attributes
    ----------
    side : str
    branch : str
        The IK branch followed.
    n_samples : int
    within_tolerance : int
        Samples whose FK is within the position and rotation tolerances of the
        target (reachable ones only).
    misses : tuple of int
        The other samples (indices into the mapped samples): every miss.
    unreachable : int
        Samples without an exact IK solution on the branch.
    max_position_residual_m, max_rotation_residual_rad : float
        Largest residuals over the trial.
    branch_switches : int
        Consecutive samples whose branch labels (of the mapped q) differ.
    continuity_violations : int
        Steps with max_j |Δθ_j| above the continuity bar.
    continuity_worst_ratio : float
        max_k of max_j |Δθ_{k,j}| / b_k (≤ 1 when the bar is met).
    continuity_worst_step : int
        k of that ratio (the step from sample k − 1 to k).
    kinematic_step_error : float
        max_k ‖Δθ_k − J(q̄_k)⁻¹ Δx_k‖_∞ / max(‖Δθ_k‖_∞, 10⁻⁶): how far the worst
        step is from the arm's first-order response to the target motion Δx_k
        (translation and rotation vector between targets k − 1 and k; J the
        tool Jacobian at the midpoint q̄_k). Small (≈ 10⁻³ on the shipped
        data) when every step is a continuous motion of the IK solution; near
        1 for a jump (a branch flip or a singularity crossing).
    discontinuous_steps : int
        Steps whose deviation exceeds ``kinematic_step_tolerance``: jumps of
        the mapping, whatever the bar says.
    max_joint_step_rad : float
        Largest |θ_{k,j} − θ_{k−1,j}| over the trial [rad].
    max_step_index : int
        k of that step (from sample k − 1 to k; 0 for a single sample).
    joint_jumps : int
        Steps with max_j |Δθ_{k,j}| above ``max_joint_step_rad`` of the
        mapping parameters.
    elbow_angle_mean_deg, elbow_angle_max_deg : float
        Angle between the robot's shoulder → elbow direction (frames
        ``shoulder_link`` → ``forearm_link``) and the human's [deg].
    max_joint_speed_rad_s : float
        Largest |Δθ_j| / Δt over the trial [rad/s].
    max_speed_joint : str
        The joint where it occurs.
    slowdown_factor : float
        max(1, max_j max_k |θ̇_{k,j}| / θ̇_max,j): the time scaling that brings
        every joint within its speed limit.
    min_abs_sin_wrist, min_abs_sin_elbow : float
        Smallest |sin θ_5| (wrist singularity at 0) and |sin θ_3| (stretched
        or folded elbow at 0) over the trial: the singularity margins.
    """

    side: str
    branch: str
    n_samples: int
    within_tolerance: int
    misses: tuple
    unreachable: int
    max_position_residual_m: float
    max_rotation_residual_rad: float
    branch_switches: int
    continuity_violations: int
    continuity_worst_ratio: float
    continuity_worst_step: int
    kinematic_step_error: float
    discontinuous_steps: int
    max_joint_step_rad: float
    max_step_index: int
    joint_jumps: int
    elbow_angle_mean_deg: float
    elbow_angle_max_deg: float
    max_joint_speed_rad_s: float
    max_speed_joint: str
    slowdown_factor: float
    min_abs_sin_wrist: float
    min_abs_sin_elbow: float

    @property
    def within_fraction(self) -> float:
        """Return the fraction of samples within tolerance."""
        return self.within_tolerance / self.n_samples if self.n_samples else 1.0

    def failed_bars(self, min_fraction: float = 1.0) -> tuple[str, ...]:
        """Return one line per bar this arm misses (empty when it meets them all).

        The bars of a right mapping: at least ``min_fraction`` of the samples
        within tolerance, no IK branch switch, no discontinuous step (every
        step within ``kinematic_step_tolerance`` of J⁻¹Δx) and no joint step
        above ``max_joint_step_rad``. The continuity bar c·max(Δφ, ‖Δw‖/L) + ε
        is reported (:attr:`continuity_violations`) but is no bar: a step
        above it that equals J⁻¹Δx is the arm's own Jacobian gain, not a jump.
        """
        out = []
        if self.within_fraction < min_fraction:
            out.append(f'{self.side} accuracy: {100.0 * self.within_fraction:.2f} % of the '
                       f'samples within tolerance ({self.unreachable} unreachable), expected '
                       f'>= {100.0 * min_fraction:g} %')
        if self.branch_switches:
            out.append(f'{self.side} branch: {self.branch_switches} IK branch switch(es), '
                       'expected none')
        if self.discontinuous_steps:
            out.append(f'{self.side} continuity: {self.discontinuous_steps} step(s) deviate from '
                       f'J⁻¹Δx (worst {100.0 * self.kinematic_step_error:.1f} %), expected none')
        if self.joint_jumps:
            out.append(f'{self.side} joint steps: {self.joint_jumps} step(s) above the largest '
                       f'joint step allowed, the worst {self.max_joint_step_rad:.3f} rad at '
                       f'sample {self.max_step_index}')
        return tuple(out)

    def meets(self, min_fraction: float = 1.0) -> bool:
        """Tell whether this arm meets the bars (:meth:`failed_bars` is empty)."""
        return not self.failed_bars(min_fraction)

    @property
    def continuous(self) -> bool:
        """Tell whether the mapped motion has no jump: no branch switch, no discontinuous step."""
        return self.branch_switches == 0 and self.discontinuous_steps == 0


@dataclass(frozen=True)
class MappingReport:
    """Bars of one mapped trial, per arm, and the time the mapping took.

    Attributes
    ----------
    trial : str
    segment : (int, int) or None
        First and last sample of ``motion`` mapped (inclusive), None for the
        whole trial.
    n_samples : int
    duration_s : float
        n_samples × frame time [s].
    scale : float
        σ used.
    sides : mapping 'left'/'right' → SideReport
    elapsed_s : float
        Wall-clock time of the mapping (targets, IK, FK, report) [s].
    """

    trial: str
    segment: tuple | None
    n_samples: int
    duration_s: float
    scale: float
    sides: Mapping[str, SideReport]
    elapsed_s: float

    @property
    def realtime_factor(self) -> float:
        """Return duration / elapsed: how many times faster than real time the mapping ran."""
        return self.duration_s / self.elapsed_s if self.elapsed_s > 0 else math.inf

    @property
    def slowdown_factor(self) -> float:
        """Return the slow-down factor of the dual-arm motion (the larger of the two arms)."""
        return max(r.slowdown_factor for r in self.sides.values())

    def failed_bars(self, min_fraction: float = 1.0) -> tuple[str, ...]:
        """Return the bars missed by either arm (:meth:`SideReport.failed_bars`)."""
        return tuple(line for r in self.sides.values() for line in r.failed_bars(min_fraction))

    def meets(self, min_fraction: float = 1.0) -> bool:
        """Tell whether both arms meet the bars (:meth:`SideReport.meets`)."""
        return not self.failed_bars(min_fraction)

    def rows(self) -> list[dict]:
        """Return one flat dict per arm (for CSV and markdown tables)."""
        out = []
        for side, r in self.sides.items():
            row = {'trial': self.trial,
                   'segment': '' if self.segment is None else f'{self.segment[0]}-'
                                                              f'{self.segment[1]}',
                   'side': side, 'samples': r.n_samples, 'duration_s': self.duration_s,
                   'scale': self.scale, 'within_pct': 100.0 * r.within_fraction,
                   'misses': len(r.misses), 'unreachable': r.unreachable,
                   'max_pos_residual_mm': 1e3 * r.max_position_residual_m,
                   'max_rot_residual_deg': math.degrees(r.max_rotation_residual_rad),
                   'branch': r.branch, 'branch_switches': r.branch_switches,
                   'continuity_violations': r.continuity_violations,
                   'continuity_worst_ratio': r.continuity_worst_ratio,
                   'kinematic_step_error': r.kinematic_step_error,
                   'discontinuous_steps': r.discontinuous_steps,
                   'max_joint_step_rad': r.max_joint_step_rad,
                   'max_step_index': r.max_step_index, 'joint_jumps': r.joint_jumps,
                   'elbow_mean_deg': r.elbow_angle_mean_deg,
                   'elbow_max_deg': r.elbow_angle_max_deg,
                   'max_joint_speed_rad_s': r.max_joint_speed_rad_s,
                   'max_speed_joint': r.max_speed_joint, 'slowdown': r.slowdown_factor,
                   'min_abs_sin_wrist': r.min_abs_sin_wrist,
                   'min_abs_sin_elbow': r.min_abs_sin_elbow,
                   'elapsed_ms': 1e3 * self.elapsed_s, 'realtime_x': self.realtime_factor}
            out.append(row)
        return out

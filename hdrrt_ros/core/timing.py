"""Time parameterisation of planned paths under joint velocity and acceleration limits.

A planner returns a geometric path: waypoints joined by straight segments,
each checked for collisions. A robot needs a trajectory: positions,
velocities and accelerations against time, at rest at both ends and within
the joint limits. This module makes one with TOPP-RA [2] (the ``toppra``
package) in three steps:

1. **Geometric path.** Consecutive duplicate waypoints are dropped; the others
   are interpolated by a cubic spline q(s) (toppra's ``SplineInterpolator``,
   scipy ``CubicSpline`` with ``bc_type='clamped'``: q'(s) = 0 at both ends),
   with s the cumulative joint-space chord length [rad]. A two-point path is
   the straight segment itself.
2. **Time-optimal parameterisation.** TOPP-RA finds the fastest path velocity
   ṡ(s) with ṡ = 0 at both ends subject to |q̇_j| = |q'_j ṡ| ≤ v_j and
   |q̈_j| = |q'_j s̈ + q''_j ṡ²| ≤ a_j at its grid points (toppra's proposed
   grid plus the waypoints); ``ParametrizeConstAccel`` (s̈ constant between
   grid points, the profile of toppra's ``ParametrizeConstAccel``) turns it
   into t ↦ s.
3. **Limit check.** The constraints hold at TOPP-RA's grid points only; in
   between, the accelerations can exceed a_j by a few per cent
   (docs/design.md). The trajectory is
   evaluated on a dense time grid (four points per grid interval) and, when
   a limit is exceeded, slowed down uniformly,
   t → k t with k = max(1, max_j |q̇_j|/v_j, √(max_j |q̈_j|/a_j)), which divides
   the velocities by k and the accelerations by k². The factor is reported
   as :attr:`TimedTrajectory.time_stretch`. The returned samples are checked
   again and slowed down further in the rare case one is still above.

The spline leaves the straight segments the planner checked (it rounds, and
can overshoot, corners). :func:`time_parameterize_checked` samples the
geometric spline densely (joint step ≤ a resolution) — the trajectory visits
exactly these configurations, the timing only changes when — and, where a
sample collides, inserts the midpoints of the geometric segments holding
the colliding samples (points of the checked segments, so valid) and tries
again, for a bounded number of rounds.

Scaling factors follow MoveIt: ``max_velocity_scaling_factor`` and
``max_acceleration_scaling_factor`` in (0, 1] multiply the limits; 0 means
1.0 (the default).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
[2] H. Pham, Q.-C. Pham, "A new approach to time-optimal path
    parameterization based on reachability analysis", IEEE T-RO 34(3), 2018.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import math
from typing import Any, Callable, Union

import numpy as np
import toppra
import toppra.algorithm
import toppra.constraint

from .errors import HdrrtError, InvalidParameterError, InvalidProblemError
from .polyline import subdivide
from .scene import Scene
from .space import ConfigurationSpace

__all__ = [
    'JointLimits', 'JointLimitsError', 'TimedTrajectory', 'TimingError',
    'TrajectoryRepairError',
    'sample_path_densely', 'scaling_factor', 'time_parameterize',
    'time_parameterize_checked',
]

_LOG = logging.getLogger(__name__)

#: Waypoints closer than this (max-norm) [rad] are duplicates.
DUPLICATE_TOLERANCE = 1e-9
#: Relative tolerance of the final limit check (floating-point noise only).
LIMIT_TOLERANCE = 1e-9

#: A validity test of configurations: a Scene (``query(q).valid``) or a
#: callable mapping (m, n) configurations to (m,) booleans (True = free).
Validity = Union[Scene, Callable[[np.ndarray], np.ndarray]]


class JointLimitsError(HdrrtError, ValueError):
    """A joint limits file is unreadable, incomplete or inconsistent with the URDF."""


class TimingError(HdrrtError, RuntimeError):
    """TOPP-RA could not time-parameterise a path."""


class TrajectoryRepairError(TimingError):
    """The time-parameterised path still collides after the allowed repair rounds."""


# -- joint limits ---------------------------------------------------------------------
@dataclass(frozen=True)
class JointLimits:
    """Velocity and acceleration limits of named joints.

    Attributes
    ----------
    joint_names : tuple of str
        Joint order of the arrays.
    velocity : ndarray of shape (n,)
        Maximum joint speed |q̇_j| [rad/s].
    acceleration : ndarray of shape (n,)
        Maximum joint acceleration |q̈_j| [rad/s²].
    source : str
        Where the numbers come from (file name), quoted in messages.
    """

    joint_names: tuple[str, ...]
    velocity: np.ndarray
    acceleration: np.ndarray
    source: str = ''

    def __post_init__(self) -> None:
        n = len(self.joint_names)
        for what in ('velocity', 'acceleration'):
            arr = np.array(getattr(self, what), dtype=float)
            if arr.shape != (n,) or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
                raise JointLimitsError(
                    f'{self.source or "JointLimits"}: {what} must be {n} positive finite '
                    f'numbers (one per joint of {list(self.joint_names)}), got {arr.tolist()}')
            arr.setflags(write=False)
            object.__setattr__(self, what, arr)
        object.__setattr__(self, 'joint_names', tuple(self.joint_names))

    @property
    def n_joints(self) -> int:
        """Return the number of joints."""
        return len(self.joint_names)

    def scaled(self, velocity_scaling: float = 1.0,
               acceleration_scaling: float = 1.0) -> 'JointLimits':
        """Return the limits times MoveIt-style scaling factors (see :func:`scaling_factor`)."""
        kv = scaling_factor(velocity_scaling, 'velocity_scaling')
        ka = scaling_factor(acceleration_scaling, 'acceleration_scaling')
        return JointLimits(self.joint_names, self.velocity * kv, self.acceleration * ka,
                           self.source)


def scaling_factor(value: Any, name: str = 'scaling factor') -> float:
    """Validate a MoveIt scaling factor: a number in (0, 1], 0 meaning 1.0.

    Raises
    ------
    InvalidParameterError
        Naming ``name`` for a non-number, NaN, a negative value or one above 1.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise InvalidParameterError(f'{name}={value!r}: expected a number in (0, 1] '
                                    '(0 means 1.0, as in MoveIt)')
    value = float(value)
    if not math.isfinite(value) or value < 0.0 or value > 1.0:
        raise InvalidParameterError(f'{name}={value!r}: expected a number in (0, 1] '
                                    '(0 means 1.0, as in MoveIt)')
    return 1.0 if value == 0.0 else value


# -- trajectories -----------------------------------------------------------------------
@dataclass(frozen=True)
class TimedTrajectory:
    """A time-parameterised path, sampled.

    Attributes
    ----------
    joint_names : tuple of str
    times : ndarray of shape (m,)
        Time from start [s], strictly increasing from 0.
    positions, velocities, accelerations : ndarray of shape (m, n)
        q [rad], q̇ [rad/s], q̈ [rad/s²] at ``times``; q̇ = 0 at both ends.
    waypoints : ndarray of shape (p, n)
        Geometric waypoints the spline interpolates (duplicates removed,
        repair waypoints included).
    waypoint_times : ndarray of shape (p,)
        Time at which the trajectory passes each waypoint [s].
    limits : JointLimits
        The scaled limits the trajectory respects.
    time_stretch : float
        Uniform slow-down k ≥ 1 applied after TOPP-RA to meet the limits
        between its grid points (1.0: none needed).
    repair_rounds : int
        Rounds of waypoint insertion of :func:`time_parameterize_checked`
        (0: none needed or not checked).
    added_waypoints : int
        Waypoints inserted by the repair.
    timing : str
        ``'time_optimal'`` (TOPP-RA, this module) or ``'human'``
        (:mod:`hdrrt_ros.core.human_timing`).
    notes : tuple of str
        What the timing had to do (limits that bound, blends reduced, a fallback).
    """

    joint_names: tuple[str, ...]
    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    waypoints: np.ndarray
    waypoint_times: np.ndarray
    limits: JointLimits
    time_stretch: float = 1.0
    repair_rounds: int = 0
    added_waypoints: int = 0
    timing: str = 'time_optimal'
    notes: tuple = ()

    @property
    def duration(self) -> float:
        """Total time [s]."""
        return float(self.times[-1])


@dataclass(frozen=True)
class _GeometricPath:
    """Deduplicated waypoints, their path coordinates s and the spline q(s)."""

    waypoints: np.ndarray
    s: np.ndarray
    spline: Any     # toppra.SplineInterpolator (None for a single point)

    @property
    def length(self) -> float:
        return float(self.s[-1])


def _check_path(path: Any, n_joints: int) -> np.ndarray:
    try:
        arr = np.array(path, dtype=float)
    except (TypeError, ValueError) as err:
        raise InvalidProblemError(f'path: not numeric ({err})') from err
    if arr.ndim == 1 and arr.size == n_joints:
        arr = arr[None]
    if arr.ndim != 2 or arr.shape[1] != n_joints or arr.shape[0] == 0:
        raise InvalidProblemError(f'path has shape {arr.shape}; expected (p, {n_joints}) '
                                  'waypoints with p ≥ 1, in the order of the limits\' joints')
    bad = np.flatnonzero(~np.all(np.isfinite(arr), axis=1))
    if bad.size:
        raise InvalidProblemError(f'path: non-finite values in waypoints {bad[:5].tolist()}')
    return arr


def _dedup(waypoints: np.ndarray) -> np.ndarray:
    """Drop waypoints equal (max-norm ≤ DUPLICATE_TOLERANCE) to the previous one kept."""
    keep = [0]
    for i in range(1, len(waypoints)):
        if np.max(np.abs(waypoints[i] - waypoints[keep[-1]])) > DUPLICATE_TOLERANCE:
            keep.append(i)
    out = waypoints[keep]
    if len(keep) > 1 and keep[-1] != len(waypoints) - 1:
        out[-1] = waypoints[-1]      # end exactly at the path's last point
    return out


def _geometric_path(waypoints: np.ndarray) -> _GeometricPath:
    """Interpolate waypoints by a clamped cubic spline in chord-length s."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(waypoints, axis=0), axis=1))])
    spline = toppra.SplineInterpolator(s, waypoints, bc_type='clamped') \
        if len(waypoints) > 1 else None
    return _GeometricPath(waypoints, s, spline)


def sample_path_densely(spline: Any, knots: np.ndarray, resolution: float,
                        max_refinements: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """Sample a spline q(s) so that consecutive samples differ by ≤ resolution in every joint.

    Parameters
    ----------
    spline : callable
        q(s) for arrays of s, returning (m, n).
    knots : ndarray of shape (p,)
        Increasing path coordinates that must be sampled (the waypoints).
    resolution : float
        Maximum joint step |Δq_j| between consecutive samples [rad].
    max_refinements : int
        Subdivision passes allowed (each one is normally enough).

    Returns
    -------
    s : ndarray of shape (m,)
    q : ndarray of shape (m, n)
    """
    length = float(knots[-1] - knots[0])
    base = np.linspace(knots[0], knots[-1], max(2, math.ceil(length / resolution) + 1))
    s = np.union1d(knots, base)
    for _ in range(max_refinements):
        q = np.asarray(spline(s))
        step = np.abs(np.diff(q, axis=0)).max(axis=1)
        bad = np.flatnonzero(step > resolution)
        if not bad.size:
            return s, q
        # one piece more than the joint step needs: the spline is not straight
        pieces = np.ceil(step[bad] / resolution).astype(np.intp) + 1
        inner, _, _ = subdivide(s[bad], s[bad + 1], pieces, first=False, last=False)
        s = np.union1d(s, inner)
    raise TimingError(f'dense sampling of the path did not reach joint steps ≤ {resolution} '
                      f'rad in {max_refinements} refinements')


def _gridpoints(geo: _GeometricPath, max_err: float = 1e-3, max_seg_length: float = 0.05,
                min_points: int = 100, max_iterations: int = 30) -> np.ndarray:
    """TOPP-RA grid points on the path, including the waypoints.

    toppra's ``propose_gridpoints`` rule (its defaults, as ``TOPPRA`` uses
    them), vectorised: halve every interval longer than ``max_seg_length``
    or whose estimated interpolation error ½ max_j |q''_j(s_mid)| Δs² exceeds
    ``max_err``, then halve all until there are ``min_points``.
    """
    grid = np.union1d(np.linspace(geo.s[0], geo.s[-1], 2), geo.s)
    for _ in range(max_iterations):
        ds = np.diff(grid)
        mid = grid[:-1] + 0.5 * ds
        err = 0.5 * np.abs(np.asarray(geo.spline(mid, 2))).max(axis=1) * ds ** 2
        split = (ds > max_seg_length) | (err > max_err)
        if not split.any():
            break
        grid = np.union1d(grid, mid[split])
    else:
        raise TimingError(f'no TOPP-RA grid met the error bound {max_err} in {max_iterations} '
                          'halvings (path too curved)')
    while len(grid) < min_points:
        grid = np.union1d(grid, grid[:-1] + 0.5 * np.diff(grid))
    return grid


def _toppra_trajectory(geo: _GeometricPath, limits: JointLimits
                       ) -> '_ConstantAccelerationProfile':
    """Run TOPP-RA on the geometric path; return its time parameterisation."""
    vlim = np.column_stack([-limits.velocity, limits.velocity])
    alim = np.column_stack([-limits.acceleration, limits.acceleration])
    grid = _gridpoints(geo)     # holds every waypoint's s exactly
    instance = toppra.algorithm.TOPPRA(
        [toppra.constraint.JointVelocityConstraint(vlim),
         toppra.constraint.JointAccelerationConstraint(alim)],
        geo.spline, gridpoints=grid, parametrizer='ParametrizeConstAccel')
    trajectory = instance.compute_trajectory(0.0, 0.0)
    if trajectory is None:
        raise TimingError(f'TOPP-RA found no parameterisation of the {len(geo.waypoints)}-'
                          f'waypoint path (return code {instance.problem_data.return_code})')
    return _ConstantAccelerationProfile(geo.spline, instance.problem_data.gridpoints,
                                        instance.problem_data.sd_vec, trajectory)


class _ConstantAccelerationProfile:
    """TOPP-RA's solution ṡ_i at grid points s_i, with s̈ constant in between.

    The same profile as toppra's ``ParametrizeConstAccel``, evaluated with
    numpy in one pass instead of its per-sample Python loop:
    u_i = (ṡ_{i+1}² − ṡ_i²) / 2Δs_i, Δt_i = 2Δs_i / (ṡ_i + ṡ_{i+1}), and at
    τ = t − t_i: s = s_i + ṡ_i τ + ½u_i τ², ṡ = ṡ_i + u_i τ, s̈ = u_i. The
    joints follow q̇ = q'(s) ṡ and q̈ = q''(s) ṡ² + q'(s) s̈.
    """

    def __init__(self, spline: Any, gridpoints: np.ndarray, sd: np.ndarray,
                 reference: Any = None) -> None:
        self.spline = spline
        #: toppra's own trajectory object (tests compare it with this one)
        self.reference = reference
        self.ss = np.asarray(gridpoints, dtype=float)
        self.sd = np.asarray(sd, dtype=float)
        ds = np.diff(self.ss)
        self.u = 0.5 * (self.sd[1:] ** 2 - self.sd[:-1] ** 2) / ds
        with np.errstate(divide='ignore'):
            dt = 2.0 * ds / (self.sd[:-1] + self.sd[1:])
        if not np.all(np.isfinite(dt)):
            raise TimingError('TOPP-RA stops the path at an interior point (zero path '
                              'velocity on both ends of a grid interval)')
        self.t = np.concatenate([[0.0], np.cumsum(dt)])

    @property
    def duration(self) -> float:
        """Return the total time [s]."""
        return float(self.t[-1])

    def grid_times(self, s: np.ndarray) -> np.ndarray:
        """Return the times [s] at which the path passes grid points ``s`` (exact members)."""
        return self.t[np.searchsorted(self.ss, s)]

    def __call__(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return q, q̇, q̈ of shape (m, n) at ``times`` in [0, duration]."""
        times = np.clip(np.asarray(times, dtype=float), 0.0, self.duration)
        i = np.clip(np.searchsorted(self.t, times, side='right') - 1, 0, len(self.u) - 1)
        tau = times - self.t[i]
        u = self.u[i]
        sd = np.maximum(self.sd[i] + u * tau, 0.0)
        s = np.clip(self.ss[i] + self.sd[i] * tau + 0.5 * u * tau ** 2, self.ss[0], self.ss[-1])
        d1 = np.asarray(self.spline(s, 1))
        q = np.asarray(self.spline(s))
        qd = d1 * sd[:, None]
        qdd = np.asarray(self.spline(s, 2)) * (sd ** 2)[:, None] + d1 * u[:, None]
        return q, qd, qdd


def _sample_times(duration: float, sample_period: float,
                  max_points: int | None = None) -> np.ndarray:
    """Uniform times from 0 to duration with a period ≤ sample_period (both ends included).

    With ``max_points``, at most that many times: the period then grows to
    duration / (max_points - 1) for a long duration.
    """
    n = max(1, math.ceil(duration / sample_period - 1e-9))
    if max_points is not None:
        n = min(n, max_points - 1)
    times = np.linspace(0.0, duration, n + 1)
    return times


def _parameterize(geo: _GeometricPath, limits: JointLimits, sample_period: float | None,
                  repair_rounds: int = 0, added: int = 0,
                  max_points: int | None = None) -> TimedTrajectory:
    n = limits.n_joints
    if geo.spline is None:
        zero = np.zeros((1, n))
        return TimedTrajectory(limits.joint_names, np.zeros(1), geo.waypoints.copy(), zero,
                               zero.copy(), geo.waypoints.copy(), np.zeros(1), limits)
    profile = _toppra_trajectory(geo, limits)
    duration = profile.duration
    if not (math.isfinite(duration) and duration > 0.0):
        raise TimingError(f'TOPP-RA returned a duration of {duration} s')
    # dense check: the grid points and four points inside each grid interval
    dense = np.union1d(np.linspace(0.0, duration, 4 * len(profile.ss) + 1), profile.t)
    _, qd, qdd = profile(dense)
    v_ratio = float(np.max(np.abs(qd) / limits.velocity))
    a_ratio = float(np.max(np.abs(qdd) / limits.acceleration))
    # t → k t divides q̇ by k and q̈ by k²
    stretch = max(1.0, v_ratio, math.sqrt(a_ratio))
    if stretch > 1.0:
        stretch *= 1.0 + LIMIT_TOLERANCE
        _LOG.debug('timing: slowed down by %.4f (max |v|/v_max %.4f, |a|/a_max %.4f)',
                   stretch, v_ratio, a_ratio)
    wp_tau = profile.grid_times(geo.s)
    wp_tau[-1] = duration
    for _ in range(4):
        total = duration * stretch
        if sample_period is None:
            times = wp_tau * stretch
        else:
            times = _sample_times(total, sample_period, max_points)
        times[-1] = total
        positions, velocities, accelerations = profile(times / stretch)
        velocities /= stretch
        accelerations /= stretch ** 2
        # the returned samples themselves: slow down further if one is (rarely) above
        ratio = max(float(np.max(np.abs(velocities) / limits.velocity)),
                    math.sqrt(float(np.max(np.abs(accelerations) / limits.acceleration))))
        if ratio <= 1.0:
            break
        stretch *= ratio * (1.0 + LIMIT_TOLERANCE)
    else:
        raise TimingError('time parameterisation exceeds the limits after the slow-down '
                          f'(stretch {stretch:.6f}, ratio {ratio:.6f}); report this path')
    # exact ends: the path's first and last waypoints, at rest
    positions[0], positions[-1] = geo.waypoints[0], geo.waypoints[-1]
    velocities[0] = velocities[-1] = 0.0
    wp_times = wp_tau * stretch
    return TimedTrajectory(limits.joint_names, times, positions, velocities, accelerations,
                           geo.waypoints.copy(), wp_times, limits, stretch, repair_rounds,
                           added)


def _check_max_points(max_points: int | None) -> int | None:
    if max_points is None:
        return None
    if isinstance(max_points, bool) or not isinstance(max_points, (int, np.integer)) or \
            max_points < 2:
        raise InvalidParameterError(f'max_points={max_points!r}: expected an integer >= 2, '
                                    'or None for no bound')
    return int(max_points)


def _check_period(sample_period: float | None) -> float | None:
    if sample_period is None:
        return None
    if isinstance(sample_period, bool) or not isinstance(sample_period, (int, float)) or \
            not math.isfinite(sample_period) or sample_period <= 0:
        raise InvalidParameterError(f'sample_period={sample_period!r}: expected a positive '
                                    'number of seconds, or None to sample at the waypoints')
    return float(sample_period)


def time_parameterize(path: np.ndarray, limits: JointLimits, velocity_scaling: float = 1.0,
                      acceleration_scaling: float = 1.0,
                      sample_period: float | None = 0.01,
                      max_points: int | None = None) -> TimedTrajectory:
    """Time-parameterise a geometric path with TOPP-RA under scaled joint limits.

    The waypoints are interpolated by a clamped cubic spline (see the module
    docstring); the trajectory starts and ends at rest at the path's first and
    last waypoints and respects |q̇_j| ≤ k_v v_j and |q̈_j| ≤ k_a a_j.

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints [rad] in the order of ``limits.joint_names``. Consecutive
        duplicates are dropped. A single point (or all points equal) gives
        a one-sample trajectory at t = 0 with zero velocity and acceleration.
    limits : JointLimits
        Velocity v [rad/s] and acceleration a [rad/s²] limits.
    velocity_scaling, acceleration_scaling : float
        MoveIt scaling factors k_v, k_a in (0, 1]; 0 means 1.0.
    sample_period : float or None
        Output period [s]: uniform samples from 0 to the duration with a period
        ≤ this (both ends included); ``None`` samples at the waypoints.
    max_points : int or None
        Most samples of the trajectory (≥ 2): when duration / sample_period
        would give more, the period grows to duration / (max_points - 1).
        ``None``: no bound.

    Returns
    -------
    TimedTrajectory

    Raises
    ------
    InvalidParameterError
        For a scaling factor outside [0, 1] or a bad sample period.
    InvalidProblemError
        For a path of the wrong shape or with NaN/inf.
    TimingError
        If TOPP-RA fails.
    """
    scaled = limits.scaled(velocity_scaling, acceleration_scaling)
    period = _check_period(sample_period)
    points = _check_max_points(max_points)
    waypoints = _dedup(_check_path(path, limits.n_joints))
    return _parameterize(_geometric_path(waypoints), scaled, period, max_points=points)


def _validity_function(validity: Validity, space: ConfigurationSpace | None
                       ) -> Callable[[np.ndarray], np.ndarray]:
    if hasattr(validity, 'query'):
        def free(q: np.ndarray) -> np.ndarray:
            return np.asarray(validity.query(q).valid, dtype=bool)
    elif callable(validity):
        def free(q: np.ndarray) -> np.ndarray:
            return np.asarray(validity(q), dtype=bool)
    else:
        raise InvalidParameterError(f'validity={validity!r}: expected a Scene (with query) '
                                    'or a callable (m, n) → (m,) bool')

    def check(q: np.ndarray) -> np.ndarray:
        ok = free(q)
        if ok.shape != (len(q),):
            raise InvalidParameterError(f'validity returned shape {ok.shape} for {len(q)} '
                                        f'configurations; expected ({len(q)},) booleans')
        if space is not None:
            ok = ok & np.asarray(space.contains(q), dtype=bool)
        return ok
    return check


def _check_rounds(max_rounds: int) -> int:
    if isinstance(max_rounds, bool) or not isinstance(max_rounds, int) or max_rounds < 0:
        raise InvalidParameterError(f'max_rounds={max_rounds!r}: expected an integer ≥ 0')
    return max_rounds


def _valid_waypoints(path: Any, n_joints: int,
                     check: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """Return the path's waypoints without duplicates; raise if one of them is invalid."""
    waypoints = _dedup(_check_path(path, n_joints))
    bad_wp = np.flatnonzero(~check(waypoints))
    if bad_wp.size:
        raise InvalidProblemError(
            f'path: waypoint(s) {bad_wp[:5].tolist()} (after removing duplicates) are in '
            'collision or outside the joint limits; the planner\'s path must be valid')
    return waypoints


def time_parameterize_checked(path: np.ndarray, limits: JointLimits, validity: Validity, *,
                              velocity_scaling: float = 1.0, acceleration_scaling: float = 1.0,
                              sample_period: float | None = 0.01, resolution: float = 0.01,
                              max_rounds: int = 8,
                              space: ConfigurationSpace | None = None,
                              max_points: int | None = None) -> TimedTrajectory:
    """Time-parameterise a path and repair it where the spline leaves free space.

    The geometric spline (the configurations the trajectory visits) is
    sampled with joint steps ≤ ``resolution`` and each sample is tested.
    Where samples collide, the midpoint of each straight segment holding a
    colliding sample is inserted as a waypoint, which pulls the spline
    towards the segments the planner checked, and the test is repeated, up
    to ``max_rounds`` rounds. The check is discrete, at the resolution.

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints [rad] of a collision-free piecewise-linear path.
    limits : JointLimits
        Velocity [rad/s] and acceleration [rad/s²] limits before scaling.
    validity : Scene or callable
        ``Scene.query(q).valid`` (e.g. :class:`DualArmScene`) or a function
        (m, n) → (m,) bool, True where collision-free.
    velocity_scaling, acceleration_scaling, sample_period, max_points
        As in :func:`time_parameterize`.
    resolution : float
        Maximum joint step of the dense check [rad].
    max_rounds : int
        Repair rounds allowed (0: check only).
    space : ConfigurationSpace, optional
        Joint-limit box; samples outside count as invalid.

    Returns
    -------
    TimedTrajectory
        With ``repair_rounds`` and ``added_waypoints`` set.

    Raises
    ------
    InvalidProblemError
        If a waypoint of the input path itself is invalid (no repair can help).
    TrajectoryRepairError
        If samples still collide after ``max_rounds`` rounds; the message gives
        the rounds, the waypoints added and where the collisions are.
    """
    scaled = limits.scaled(velocity_scaling, acceleration_scaling)
    period = _check_period(sample_period)
    points = _check_max_points(max_points)
    if not (isinstance(resolution, (int, float)) and math.isfinite(resolution)
            and resolution > 0):
        raise InvalidParameterError(f'resolution={resolution!r}: expected a positive number '
                                    'of radians')
    _check_rounds(max_rounds)
    check = _validity_function(validity, space)
    waypoints = _valid_waypoints(path, limits.n_joints, check)
    n_input = len(waypoints)
    for round_ in range(max_rounds + 1):
        geo = _geometric_path(waypoints)
        if geo.spline is None:
            break
        s, q = sample_path_densely(geo.spline, geo.s, resolution)
        colliding = np.flatnonzero(~check(q))
        if not colliding.size:
            break
        segments = np.unique(np.clip(np.searchsorted(geo.s, s[colliding], side='right') - 1,
                                     0, len(waypoints) - 2))
        _LOG.debug('timing: round %d, %d colliding samples on segments %s', round_,
                   colliding.size, segments.tolist())
        if round_ == max_rounds:
            raise TrajectoryRepairError(
                f'time-parameterised path still collides after {max_rounds} repair rounds '
                f'({len(waypoints) - n_input} waypoints added to {n_input}): '
                f'{colliding.size} of {len(s)} dense samples (resolution {resolution} rad) '
                f'on segments {segments[:10].tolist()} of {len(waypoints) - 1}, path '
                f'coordinate s ∈ [{s[colliding[0]]:.4f}, {s[colliding[-1]]:.4f}] of '
                f'{geo.length:.4f} rad; first colliding q = '
                f'{np.round(q[colliding[0]], 4).tolist()}')
        mids = 0.5 * (waypoints[segments] + waypoints[segments + 1])
        waypoints = np.insert(waypoints, segments + 1, mids, axis=0)
    return _parameterize(geo, scaled, period, round_, len(waypoints) - n_input, points)

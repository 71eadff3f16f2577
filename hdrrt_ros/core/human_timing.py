r"""Human-like timing of planned paths, learned from the demonstrations' approach phases.

A human point-to-point reach starts and ends at rest with one smooth,
single-peaked speed (Flash and Hogan [2]: the minimum-jerk bell). This
module learns that timing from the mapped demonstrations and applies it to
planned paths; :mod:`hdrrt_ros.core.timing` keeps the time-optimal TOPP-RA
timing (``time_optimal``).

**The demonstrations' timing.** For each approach phase (times t, mapped
12-joint motion q) :func:`demonstration_timing` smooths q (Savitzky-Golay,
``smoothing_s`` wide), takes the joint speed ‖q̇‖₂, its length L = ∫‖q̇‖dt
[rad] and duration T [s], and the normalised profile

.. math:: \sigma(\tau) = \lVert \dot q(\tau T) \rVert \, T / L,
          \qquad \tau \in [0, 1], \quad \int_0^1 \sigma\, d\tau = 1 .

**The model** (:class:`HumanTimingModel`) has two parts:

* the profile, a beta bell σ(τ) = τ^(α−1)(1−τ)^(β−1) / B(α, β), zero with
  zero slope at both ends for α, β ≥ 2; (α, β) = (3, 3) is the
  minimum-jerk bell 30τ²(1−τ)² of [2]; ``fitted`` fits (α, β) to the mean
  profile of the demonstrations by least squares;
* the duration rule T(L): ``linear`` T = a + bL (Fitts-like, in the
  joint-space length), ``power`` T = cL^p, or ``constant`` T = mean T.
  Beyond the demonstrated lengths [L_min, L_max] the rule is not
  extrapolated: T/L is held at its value at the nearest end (the mean speed
  of the nearest demonstrated length), so T/L of a timed path always lies
  in the rule's range over the demonstrated lengths.

:func:`fit_human_timing` fits every candidate, runs a leave-one-out test
(each demonstration predicted from the others) against TOPP-RA's profile
(the time-optimal timing of the held-out path under the joint limits) and
a constant speed (T = L / mean speed of the others), and keeps the
candidate with the best mean score: the profile (family, and the mean's
smoothing) with the largest mean correlation with the held-out σ, the
measure the evaluator and the bars use (the RMS of σ is reported beside it);
the duration rule with the smallest mean |ΔT|.

**Timing a path** (:func:`time_parameterize_human`): a piecewise-linear
path has velocity corners, so one smooth speed along it would need infinite
accelerations, and a tight curve needs large normal accelerations κℓ̇² at
a human speed. The geometry stage makes C² curves and keeps the one the
limits let move fastest:

* the corners blended (:class:`BlendedPath`): a clamped cubic B-spline
  whose control polygon is the path with two extra points at distance d_i
  before and after each corner. Where four consecutive control points are
  collinear the curve *is* the planner's segment, so the curve leaves the
  checked segments only within d_i of a corner (by at most d_i/3); where it
  collides, the blends of the corners concerned are halved;
* smoothing splines (:class:`SmoothedPath`): least-squares cubic B-splines
  of 1–3 spans through the path, and through the path after random
  shortcuts (:func:`shortcut_path`), their ends fixed at the path's; they
  spread the path's turns over its length; where one collides, it is
  pulled back onto the certified path there (larger weights) and refined.

Each curve is sampled at joint steps ≤ the resolution and checked with the
scene (bounded rounds). Along the curve's arc length ℓ the timing is
ℓ(t) = L F(t/T) with F the profile's CDF, so ‖q̇‖ = ℓ̇ = (L/T) σ(t/T)
exactly. If a limit |q̇_j| ≤ k_v v_j or |q̈_j| ≤ k_a a_j binds, the whole
trajectory is slowed down uniformly, t → k t (velocities / k,
accelerations / k²), and the factor is reported.

**Timing metrics** (:func:`timing_metrics`) of a trajectory: the
correlation of its normalised speed profile with the demonstrations' mean,
the peak/mean speed, the dimensionless jerk (T⁵/L²)∫‖q⃛‖²dt (720 for a
minimum-jerk reach along a straight line [3]) and T/L against the
demonstrations'.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
[2] T. Flash, N. Hogan, "The coordination of arm movements: an
    experimentally confirmed mathematical model", J. Neurosci. 5(7), 1985.
[3] N. Hogan, D. Sternad, "Sensitivity of smoothness measures to movement
    duration, amplitude, and arrests", J. Motor Behavior 41(6), 2009.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import logging
import math
from typing import Any, Mapping, Sequence

import numpy as np
from scipy import interpolate, optimize, signal, special

from .errors import HdrrtError, InvalidParameterError, InvalidProblemError
from .timing import (JointLimits, LIMIT_TOLERANCE, TimedTrajectory, TimingError,
                     TrajectoryRepairError, Validity, _check_max_points, _check_period,
                     _check_rounds, _sample_times, _valid_waypoints, _validity_function,
                     sample_path_densely, time_parameterize)

__all__ = [
    'BlendedPath', 'DemonstrationTiming', 'DURATION_RULES', 'GEOMETRIES', 'HumanTimingModel',
    'MEAN_SMOOTHINGS', 'LeaveOneOutReport', 'PROFILE_FAMILIES', 'SmoothedPath', 'TIMING_HUMAN',
    'TIMING_MODES', 'TIMING_TIME_OPTIMAL', 'TimingMetrics', 'TimingModelError', 'beta_profile',
    'demonstration_peaks', 'demonstration_timing', 'fit_human_timing', 'load_timing_model',
    'model_yaml', 'rest_profile', 'shortcut_path', 'speed_profile', 'time_parameterize_human',
    'timing_metrics',
]

_LOG = logging.getLogger(__name__)

#: Timing modes of a plan request.
TIMING_HUMAN = 'human'
TIMING_TIME_OPTIMAL = 'time_optimal'
TIMING_MODES = (TIMING_HUMAN, TIMING_TIME_OPTIMAL)
#: Profile candidates: the demonstrations' mean (tabulated), the minimum-jerk
#: bell, a beta bell fitted to the mean.
PROFILE_FAMILIES = ('mean', 'minimum_jerk', 'fitted')
#: Duration rules T(L).
DURATION_RULES = ('linear', 'power', 'constant')
#: Points of the normalised time grid τ of the profiles.
PROFILE_POINTS = 101
#: Smoothings (Legendre degree, end taper) of the ``mean`` family tried by the leave-one-out.
MEAN_SMOOTHINGS = tuple((d, w) for d in (2, 4, 8) for w in (0.05, 0.1, 0.15, 0.2))
#: Bounds of the beta bell's exponents (≥ 2: zero speed and zero slope at both ends).
BETA_BOUNDS = (2.0, 40.0)


class TimingModelError(HdrrtError, ValueError):
    """A human timing model cannot be fitted or read (too few or bad demonstrations, bad file)."""


# -- profiles -----------------------------------------------------------------------------
def _tau_grid(n: int = PROFILE_POINTS) -> np.ndarray:
    return np.linspace(0.0, 1.0, n)


def beta_profile(tau: np.ndarray, alpha: float, beta: float) -> np.ndarray:
    """Return the beta bell σ(τ) = τ^(α−1)(1−τ)^(β−1) / B(α, β) (∫σ = 1 on [0, 1])."""
    tau = np.clip(np.asarray(tau, dtype=float), 0.0, 1.0)
    return np.exp((alpha - 1) * np.log(np.maximum(tau, 1e-300))
                  + (beta - 1) * np.log(np.maximum(1 - tau, 1e-300))
                  - special.betaln(alpha, beta)) * ((tau > 0) & (tau < 1))


def _beta_slope(tau: np.ndarray, alpha: float, beta: float) -> np.ndarray:
    """Return dσ/dτ of the beta bell."""
    tau = np.clip(np.asarray(tau, dtype=float), 1e-12, 1 - 1e-12)
    return beta_profile(tau, alpha, beta) * ((alpha - 1) / tau - (beta - 1) / (1 - tau))


def _normalise(profile: np.ndarray, tau: np.ndarray) -> np.ndarray:
    area = float(np.trapezoid(profile, tau))
    if not area > 0:
        raise TimingModelError('speed profile has no area (a motion at rest)')
    return profile / area


def speed_profile(times: np.ndarray, speed: np.ndarray,
                  n: int = PROFILE_POINTS) -> tuple[np.ndarray, float, float]:
    """Return the normalised profile σ on τ ∈ [0, 1] (n points), the length L and duration T.

    Parameters
    ----------
    times : ndarray of shape (m,)
        Increasing times [s].
    speed : ndarray of shape (m,)
        ‖q̇‖ [rad/s] at ``times``.
    n : int
        Points of the τ grid.
    """
    times = np.asarray(times, dtype=float)
    speed = np.asarray(speed, dtype=float)
    duration = float(times[-1] - times[0])
    if not duration > 0:
        raise TimingModelError(f'speed profile over a duration of {duration} s')
    length = float(np.trapezoid(speed, times))
    tau = _tau_grid(n)
    sigma = np.interp(tau, (times - times[0]) / duration, speed) * duration / max(length, 1e-300)
    return _normalise(sigma, tau), length, duration


@dataclass(frozen=True)
class DemonstrationTiming:
    """The timing of one demonstration (see :func:`demonstration_timing`).

    Attributes
    ----------
    name : str
    duration : float
        T [s].
    length : float
        L = ∫‖q̇‖dt of the smoothed motion [rad].
    profile : ndarray of shape (PROFILE_POINTS,)
        σ on the τ grid.
    q : ndarray of shape (m, n)
        The smoothed motion [rad] (for the TOPP-RA comparison).
    times : ndarray of shape (m,)
    """

    name: str
    duration: float
    length: float
    profile: np.ndarray = field(repr=False)
    q: np.ndarray = field(repr=False)
    times: np.ndarray = field(repr=False)


def demonstration_timing(name: str, times: np.ndarray, q: np.ndarray,
                         smoothing_s: float = 0.1) -> DemonstrationTiming:
    """Return the duration, length and normalised speed profile of a demonstration.

    q is smoothed by a Savitzky-Golay filter (cubic, ``smoothing_s`` wide,
    at least 5 samples) that also gives q̇; the capture noise would
    otherwise inflate L and roughen σ.

    Raises
    ------
    TimingModelError
        For fewer than 8 samples or times that are not strictly increasing.
    """
    times, q, h, window = _savgol_window(times, q, smoothing_s, f'{name}: ')
    q_s = signal.savgol_filter(q, window, 3, axis=0, mode='interp')
    qd = signal.savgol_filter(q, window, 3, deriv=1, delta=h, axis=0, mode='interp')
    sigma, length, duration = speed_profile(times, np.linalg.norm(qd, axis=1))
    return DemonstrationTiming(name, duration, length, sigma, q_s, times - times[0])


def _savgol_window(times: np.ndarray, q: np.ndarray, smoothing_s: float, what: str
                   ) -> tuple[np.ndarray, np.ndarray, float, int]:
    """Check a sampled motion and return it with its sample period and filter window.

    The window of the Savitzky-Golay filters: odd, at least 5 samples and
    ``smoothing_s`` wide, at most the motion's length.

    Raises
    ------
    TimingModelError
        For fewer than 8 samples or times that are not strictly increasing
        (the message starts with ``what``).
    """
    times = np.asarray(times, dtype=float)
    q = np.asarray(q, dtype=float)
    if len(times) < 8 or q.shape[0] != len(times):
        raise TimingModelError(f'{what}{len(times)} samples; a timing needs at least 8')
    dt = np.diff(times)
    if not np.all(dt > 0):
        raise TimingModelError(f'{what}times are not strictly increasing')
    h = float(np.median(dt))
    window = max(5, int(round(smoothing_s / h)) | 1)
    if window > len(times):
        window = len(times) if len(times) % 2 else len(times) - 1
    return times, q, h, window


def demonstration_peaks(times: np.ndarray, q: np.ndarray, smoothing_s: float = 0.1
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Return the largest |q̇_j| [rad/s] and |q̈_j| [rad/s²] of a demonstration, per joint.

    The derivatives of the Savitzky-Golay filter (cubic, ``smoothing_s``
    wide, as in :func:`demonstration_timing`); a wider window gives a lower
    bound of the peaks that is less sensitive to the capture noise.

    Returns
    -------
    velocity, acceleration : ndarray of shape (n,)

    Raises
    ------
    TimingModelError
        For fewer than 8 samples or times that are not strictly increasing.
    """
    times, q, h, window = _savgol_window(times, q, smoothing_s, '')
    qd = signal.savgol_filter(q, window, 3, deriv=1, delta=h, axis=0, mode='interp')
    qdd = signal.savgol_filter(q, window, 3, deriv=2, delta=h, axis=0, mode='interp')
    return np.abs(qd).max(axis=0), np.abs(qdd).max(axis=0)


def rest_profile(profile: np.ndarray, taper: float = 0.1, degree: int = 8) -> np.ndarray:
    """Return a profile smoothed and brought to rest at both ends (the ``mean`` family).

    The profile (on the τ grid) is fitted by a Legendre polynomial of
    ``degree`` (least squares; it drops the capture's joint-space jitter),
    clipped at 0, multiplied by sin²(πτ/2w) within w = ``taper`` of each end
    (zero speed and zero slope at τ = 0 and 1) and normalised to ∫σ = 1.
    """
    tau = _tau_grid(len(profile))
    fit = np.polynomial.legendre.Legendre.fit(tau, profile, degree)(tau)
    ramp = np.ones_like(tau)
    for x in (tau, 1.0 - tau):
        inside = x < taper
        ramp[inside] *= np.sin(0.5 * np.pi * x[inside] / taper) ** 2
    return _normalise(np.maximum(fit, 0.0) * ramp, tau)


def _fit_beta(mean_profile: np.ndarray) -> tuple[float, float]:
    """Least-squares (α, β) of a beta bell to a normalised profile on the τ grid."""
    tau = _tau_grid(len(mean_profile))
    m = float(np.trapezoid(tau * mean_profile, tau))
    v = float(np.trapezoid((tau - m) ** 2 * mean_profile, tau))
    c = max(m * (1 - m) / max(v, 1e-9) - 1, 2.0)
    lo, hi = BETA_BOUNDS
    x0 = np.clip([m * c, (1 - m) * c], lo + 1e-6, hi - 1e-6)
    res = optimize.least_squares(lambda x: beta_profile(tau, *x) - mean_profile, x0,
                                 bounds=([lo, lo], [hi, hi]))
    return float(res.x[0]), float(res.x[1])


# -- duration rules -----------------------------------------------------------------------
def _fit_duration(rule: str, lengths: np.ndarray, durations: np.ndarray) -> tuple[float, ...]:
    if rule == 'linear':
        if len(lengths) < 2 or np.ptp(lengths) == 0:
            return (float(np.mean(durations)), 0.0)
        b, a = np.polyfit(lengths, durations, 1)
        return (float(a), float(b))
    if rule == 'power':
        if len(lengths) < 2 or np.ptp(lengths) == 0:
            return (float(np.mean(durations)), 0.0)
        p, logc = np.polyfit(np.log(lengths), np.log(durations), 1)
        return (float(math.exp(logc)), float(p))
    if rule == 'constant':
        return (float(np.mean(durations)),)
    raise InvalidParameterError(f'duration rule {rule!r}: expected one of {list(DURATION_RULES)}')


def _rule_duration(rule: str, coefficients: Sequence[float], length: float) -> float:
    if rule == 'linear':
        return coefficients[0] + coefficients[1] * length
    if rule == 'power':
        return coefficients[0] * length ** coefficients[1]
    return coefficients[0]


# -- the model ----------------------------------------------------------------------------
@dataclass(frozen=True)
class HumanTimingModel:
    """Duration rule T(L) and speed profile σ(τ) of human reaches (module docstring).

    Attributes
    ----------
    profile_family : str
        One of :data:`PROFILE_FAMILIES`: ``mean`` follows :func:`rest_profile`
        of the demonstrations' mean (tabulated, ``profile_values``), the
        others a beta bell.
    alpha, beta : float
        The bell's exponents (3, 3 for ``minimum_jerk``; a fitted bell's for
        ``mean``, unused).
    duration_rule : str
        One of :data:`DURATION_RULES`.
    duration_coefficients : tuple of float
        (a, b) of T = a + bL, (c, p) of T = cL^p, or (T̄,).
    length_range : (float, float)
        Demonstrated lengths [L_min, L_max] [rad].
    duration_per_length_range : (float, float)
        Demonstrated T/L [min, max] [s/rad].
    mean_profile : ndarray of shape (PROFILE_POINTS,)
        The demonstrations' mean normalised profile (the evaluator's reference).
    demonstrations : tuple of str
        Names of the demonstrations fitted.
    """

    profile_family: str
    alpha: float
    beta: float
    duration_rule: str
    duration_coefficients: tuple
    length_range: tuple
    duration_per_length_range: tuple
    mean_profile: np.ndarray = field(repr=False)
    demonstrations: tuple = ()
    profile_values: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if self.profile_family not in PROFILE_FAMILIES:
            raise TimingModelError(f'profile_family={self.profile_family!r}: expected one of '
                                   f'{list(PROFILE_FAMILIES)}')
        self._tabulate()
        lo, hi = BETA_BOUNDS
        if not (lo <= self.alpha <= hi and lo <= self.beta <= hi):
            raise TimingModelError(f'alpha={self.alpha}, beta={self.beta}: expected both in '
                                   f'[{lo}, {hi}]')
        if self.duration_rule not in DURATION_RULES:
            raise TimingModelError(f'duration_rule={self.duration_rule!r}: expected one of '
                                   f'{list(DURATION_RULES)}')
        l_lo, l_hi = (float(v) for v in self.length_range)
        if not 0 < l_lo <= l_hi:
            raise TimingModelError(f'length_range={self.length_range}: expected 0 < min ≤ max')
        mp = np.asarray(self.mean_profile, dtype=float)
        if mp.ndim != 1 or mp.size < 3 or not np.all(np.isfinite(mp)):
            raise TimingModelError('mean_profile: expected a finite 1-D profile')
        mp.setflags(write=False)
        object.__setattr__(self, 'mean_profile', mp)
        object.__setattr__(self, 'length_range', (l_lo, l_hi))
        object.__setattr__(self, 'duration_coefficients',
                           tuple(float(c) for c in self.duration_coefficients))
        object.__setattr__(self, 'duration_per_length_range',
                           tuple(float(c) for c in self.duration_per_length_range))
        object.__setattr__(self, 'demonstrations', tuple(self.demonstrations))
        for end in (l_lo, l_hi):
            if not _rule_duration(self.duration_rule, self.duration_coefficients, end) > 0:
                raise TimingModelError(f'duration rule {self.duration_rule} '
                                       f'{self.duration_coefficients} gives T ≤ 0 at L = {end}')

    def duration(self, length: float) -> float:
        """Return T(L) [s]; beyond the demonstrated lengths T/L is held at the nearest end."""
        l_lo, l_hi = self.length_range
        if length <= 0:
            return 0.0
        end = min(max(length, l_lo), l_hi)
        t_end = _rule_duration(self.duration_rule, self.duration_coefficients, end)
        return t_end if end == length else t_end / end * length

    def _tabulate(self) -> None:
        if self.profile_family != 'mean':
            object.__setattr__(self, '_table', None)
            return
        values = self.profile_values
        if values is None:
            raise TimingModelError("profile_family 'mean' needs profile_values")
        values = np.asarray(values, dtype=float)
        if values.ndim != 1 or values.size < 5 or not np.all(np.isfinite(values)) \
                or np.any(values < 0) or values[0] != 0 or values[-1] != 0:
            raise TimingModelError('profile_values: expected ≥ 5 finite values ≥ 0, zero at '
                                   'both ends (a profile at rest)')
        values.setflags(write=False)
        object.__setattr__(self, 'profile_values', values)
        tau = np.linspace(0.0, 1.0, values.size)
        # PCHIP: C¹, keeps σ ≥ 0 between non-negative values
        sigma = interpolate.PchipInterpolator(tau, values / np.trapezoid(values, tau))
        cdf = sigma.antiderivative()
        total = float(cdf(1.0))
        fine = np.linspace(0.0, 1.0, 4001)
        object.__setattr__(self, '_table', (sigma, cdf, total, fine, cdf(fine) / total))

    def profile(self, tau: np.ndarray) -> np.ndarray:
        """Return σ(τ)."""
        if self._table is not None:
            sigma, _, total, _, _ = self._table
            return np.maximum(sigma(np.clip(tau, 0.0, 1.0)), 0.0) / total
        return beta_profile(tau, self.alpha, self.beta)

    def cdf(self, tau: np.ndarray) -> np.ndarray:
        """Return F(τ) = ∫₀^τ σ."""
        if self._table is not None:
            _, cdf, total, _, _ = self._table
            return np.clip(cdf(np.clip(tau, 0.0, 1.0)) / total, 0.0, 1.0)
        return special.betainc(self.alpha, self.beta, np.clip(tau, 0.0, 1.0))

    def inverse_cdf(self, fraction: np.ndarray) -> np.ndarray:
        """Return τ with F(τ) = fraction."""
        if self._table is not None:
            _, _, _, fine, f_fine = self._table
            return np.interp(np.clip(fraction, 0.0, 1.0), f_fine, fine)
        return special.betaincinv(self.alpha, self.beta, np.clip(fraction, 0.0, 1.0))

    def slope(self, tau: np.ndarray) -> np.ndarray:
        """Return dσ/dτ."""
        if self._table is not None:
            sigma, _, total, _, _ = self._table
            return sigma.derivative()(np.clip(tau, 0.0, 1.0)) / total
        return _beta_slope(tau, self.alpha, self.beta)

    # -- files ------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """Return the model as plain YAML-able values."""
        return {
            'profile_family': self.profile_family,
            'alpha': round(self.alpha, 6), 'beta': round(self.beta, 6),
            'duration_rule': self.duration_rule,
            'duration_coefficients': [round(c, 6) for c in self.duration_coefficients],
            'length_range': [round(v, 6) for v in self.length_range],
            'duration_per_length_range': [round(v, 6) for v in self.duration_per_length_range],
            'mean_profile': [round(float(v), 6) for v in self.mean_profile],
            'demonstrations': list(self.demonstrations),
            **({'profile_values': [round(float(v), 6) for v in self.profile_values]}
               if self.profile_values is not None else {}),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = 'timing model'
                  ) -> HumanTimingModel:
        """Build a model from :meth:`to_dict`'s values.

        Raises
        ------
        TimingModelError
            Naming ``source`` and the missing or bad key.
        """
        if not isinstance(data, Mapping):
            raise TimingModelError(f'{source}: expected a mapping, got {type(data).__name__}')
        keys = ('profile_family', 'alpha', 'beta', 'duration_rule', 'duration_coefficients',
                'length_range', 'duration_per_length_range', 'mean_profile')
        missing = [k for k in keys if k not in data]
        if missing:
            raise TimingModelError(f'{source}: missing keys {missing}')
        try:
            return cls(str(data['profile_family']), float(data['alpha']), float(data['beta']),
                       str(data['duration_rule']), tuple(data['duration_coefficients']),
                       tuple(data['length_range']), tuple(data['duration_per_length_range']),
                       np.asarray(data['mean_profile'], dtype=float),
                       tuple(data.get('demonstrations', ())),
                       None if data.get('profile_values') is None
                       else np.asarray(data['profile_values'], dtype=float))
        except (TypeError, ValueError) as err:
            if isinstance(err, TimingModelError):
                raise TimingModelError(f'{source}: {err}') from err
            raise TimingModelError(f'{source}: {err}') from err


# -- leave-one-out ------------------------------------------------------------------------
@dataclass(frozen=True)
class LeaveOneOutReport:
    """Errors of each candidate on each held-out demonstration.

    Attributes
    ----------
    names : tuple of str
        Held-out demonstrations, in order.
    profile_rms : dict of str to ndarray of shape (d,)
        RMS of σ_pred − σ on the τ grid, per profile candidate (the families,
        ``toppra`` and ``constant_speed``).
    profile_correlation : dict of str to ndarray of shape (d,)
        Pearson correlation of σ_pred with σ (NaN for a constant prediction).
    duration_error : dict of str to ndarray of shape (d,)
        |T_pred − T| [s] per duration candidate (the rules, ``toppra`` and
        ``constant_speed``).
    durations, lengths : ndarray of shape (d,)
        The held-out T [s] and L [rad].
    predicted_durations : dict of str to ndarray of shape (d,)
    profile_choice, duration_choice : str
        The candidates kept (profile: the largest mean correlation; duration: the
        smallest mean |ΔT|).
    mean_smoothing : (int, float)
        Legendre degree and end taper of the ``mean`` family (of
        :data:`MEAN_SMOOTHINGS`, the largest mean correlation); its errors are those of
        ``mean`` in ``profile_rms``, each smoothing's under ``mean_d<degree>_w<taper>``.
    mean_correlation : ndarray of shape (d,) or None
        Correlation of each demonstration's σ with the mean σ of all of them
        (the evaluator's reference): how closely one human phase follows it.
    """

    names: tuple
    profile_rms: dict
    profile_correlation: dict
    duration_error: dict
    durations: np.ndarray
    lengths: np.ndarray
    predicted_durations: dict
    profile_choice: str
    duration_choice: str
    mean_smoothing: tuple = (4, 0.1)
    mean_correlation: np.ndarray | None = None


def _correlation(a: np.ndarray, b: np.ndarray) -> float:
    a = np.asarray(a, dtype=float) - np.mean(a)
    b = np.asarray(b, dtype=float) - np.mean(b)
    den = math.sqrt(float(np.dot(a, a) * np.dot(b, b)))
    return float(np.dot(a, b) / den) if den > 0 else math.nan


def _toppra_timing(demo: DemonstrationTiming, limits: JointLimits,
                   stride: int) -> tuple[np.ndarray, float]:
    """Return the normalised profile and duration of TOPP-RA along a demonstration's path."""
    path = demo.q[::stride]
    if len(demo.q) - 1 not in range(0, len(demo.q), stride):
        path = np.vstack([path, demo.q[-1]])
    traj = time_parameterize(path, limits, sample_period=0.002)
    sigma, _, duration = speed_profile(traj.times, np.linalg.norm(traj.velocities, axis=1))
    return sigma, duration


def _smoothing_key(degree: int, taper: float) -> str:
    return f'mean_d{degree}_w{taper:g}'


def _profile_candidates(train: Sequence[DemonstrationTiming]) -> dict[str, np.ndarray]:
    mean = _normalise(np.mean([d.profile for d in train], axis=0), _tau_grid())
    tau = _tau_grid()
    alpha, beta = _fit_beta(mean)
    smoothed = {_smoothing_key(d, w): rest_profile(mean, w, d) for d, w in MEAN_SMOOTHINGS}
    return {**smoothed, 'minimum_jerk': beta_profile(tau, 3.0, 3.0),
            'fitted': beta_profile(tau, alpha, beta)}


def fit_human_timing(demos: Sequence[DemonstrationTiming], limits: JointLimits | None = None,
                     *, toppra_stride: int = 4
                     ) -> tuple[HumanTimingModel, LeaveOneOutReport | None]:
    """Fit the human timing model and select its candidates by leave-one-out (module docstring).

    Parameters
    ----------
    demos : sequence of DemonstrationTiming
        At least two demonstrations (one for the fit alone, no test).
    limits : JointLimits, optional
        Joint limits of the TOPP-RA baseline; None leaves it out.
    toppra_stride : int
        The baseline times every ``toppra_stride``-th sample of a smoothed
        demonstration (a spline through all of them follows its residual
        noise).

    Returns
    -------
    model : HumanTimingModel
        The kept candidates, fitted on all demonstrations.
    report : LeaveOneOutReport or None
        None for a single demonstration.

    Raises
    ------
    TimingModelError
        For no demonstration.
    """
    demos = list(demos)
    if not demos:
        raise TimingModelError('no demonstration to fit a timing model to')
    lengths = np.array([d.length for d in demos])
    durations = np.array([d.duration for d in demos])
    report = None
    profile_choice, duration_choice = 'fitted', 'linear'
    smoothing = (4, 0.1)
    if len(demos) >= 2:
        names = tuple(d.name for d in demos)
        smoothing_keys = [_smoothing_key(d, w) for d, w in MEAN_SMOOTHINGS]
        p_rms: dict[str, list] = {k: [] for k in (*PROFILE_FAMILIES, *smoothing_keys,
                                                  'toppra', 'constant_speed')}
        p_cor: dict[str, list] = {k: [] for k in p_rms}
        d_pred: dict[str, list] = {k: [] for k in (*DURATION_RULES, 'toppra', 'constant_speed')}
        for i, held in enumerate(demos):
            train = [d for j, d in enumerate(demos) if j != i]
            tl, td = lengths[np.arange(len(demos)) != i], durations[np.arange(len(demos)) != i]
            preds = _profile_candidates(train)
            preds['constant_speed'] = np.ones(PROFILE_POINTS)
            if limits is not None:
                preds['toppra'], t_toppra = _toppra_timing(held, limits, toppra_stride)
            for key in p_rms:
                if key not in preds:
                    p_rms[key].append(math.nan)
                    p_cor[key].append(math.nan)
                    continue
                diff = preds[key] - held.profile
                p_rms[key].append(float(np.sqrt(np.mean(diff ** 2))))
                p_cor[key].append(_correlation(preds[key], held.profile))
            for rule in DURATION_RULES:
                coef = _fit_duration(rule, tl, td)
                model = _model_for(rule, coef, tl, td, train)
                d_pred[rule].append(model.duration(held.length))
            d_pred['constant_speed'].append(held.length / float(np.mean(tl / td)))
            d_pred['toppra'].append(t_toppra if limits is not None else math.nan)
        d_err = {k: np.abs(np.array(v) - durations) for k, v in d_pred.items()}
        all_mean = _normalise(np.mean([d.profile for d in demos], axis=0), _tau_grid())
        # the mean family's smoothing, then the family: the one whose shape follows the
        # held-out profiles best (the correlation the evaluator reports)
        best = max(range(len(MEAN_SMOOTHINGS)),
                   key=lambda j: np.nanmean(p_cor[smoothing_keys[j]]))
        smoothing = MEAN_SMOOTHINGS[best]
        p_rms['mean'], p_cor['mean'] = p_rms[smoothing_keys[best]], p_cor[smoothing_keys[best]]
        profile_choice = max(PROFILE_FAMILIES, key=lambda k: np.nanmean(p_cor[k]))
        duration_choice = min(DURATION_RULES, key=lambda k: np.mean(d_err[k]))
        report = LeaveOneOutReport(
            names, {k: np.array(v) for k, v in p_rms.items()},
            {k: np.array(v) for k, v in p_cor.items()}, d_err, durations, lengths,
            {k: np.array(v) for k, v in d_pred.items()}, profile_choice, duration_choice,
            smoothing, np.array([_correlation(d.profile, all_mean) for d in demos]))
    coef = _fit_duration(duration_choice, lengths, durations)
    model = _model_for(duration_choice, coef, lengths, durations, demos, profile_choice,
                       smoothing)
    return model, report


def _model_for(rule: str, coef: Sequence[float], lengths: np.ndarray, durations: np.ndarray,
               demos: Sequence[DemonstrationTiming], family: str = 'minimum_jerk',
               smoothing: tuple = (4, 0.1)) -> HumanTimingModel:
    mean = _normalise(np.mean([d.profile for d in demos], axis=0), _tau_grid())
    alpha, beta = (3.0, 3.0) if family == 'minimum_jerk' else _fit_beta(mean)
    values = rest_profile(mean, smoothing[1], smoothing[0]) if family == 'mean' else None
    ratio = durations / lengths
    lo, hi = float(lengths.min()), float(lengths.max())
    if _rule_duration(rule, coef, lo) <= 0 or _rule_duration(rule, coef, hi) <= 0:
        rule, coef = 'constant', (float(np.mean(durations)),)   # a rule that extrapolates < 0
    return HumanTimingModel(family, alpha, beta, rule, tuple(coef), (lo, hi),
                            (float(ratio.min()), float(ratio.max())), mean,
                            tuple(d.name for d in demos), values)


# -- curves to be timed -------------------------------------------------------------------
class _ArcLengthCurve:
    """A C² curve q(u), u ∈ [0, 1], with its arc-length table (the base of the timed curves).

    Subclasses set ``waypoints``, ``corner_u`` and call :meth:`_tabulate`.
    """

    #: Curve samples per B-spline span of the arc-length table.
    SAMPLES_PER_SPAN = 64

    waypoints: np.ndarray
    corner_u: np.ndarray

    def _tabulate(self, spline: interpolate.BSpline) -> None:
        k = spline.k
        self.spline = spline
        self._d1 = spline.derivative(1)
        self._d2 = spline.derivative(2) if k >= 2 else None
        self.knots = np.unique(spline.t)
        spans = len(self.knots) - 1
        u = np.union1d(np.linspace(0.0, 1.0, spans * self.SAMPLES_PER_SPAN + 1), self.knots)
        speed = np.linalg.norm(self._d1(u), axis=1)
        if np.min(speed) <= 1e-9 * max(1.0, float(np.max(speed))):
            raise TimingError(f'{type(self).__name__} has a point of zero parametric speed (a '
                              'sharp corner or a reversal): it cannot be timed along its length')
        ell = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(u))])
        self._u, self._ell = u, ell
        self.length = float(ell[-1])

    def u_of_length(self, ell: np.ndarray) -> np.ndarray:
        """Return the parameter u at arc length ℓ [rad] (table inversion)."""
        return np.interp(ell, self._ell, self._u)

    def length_of_u(self, u: np.ndarray) -> np.ndarray:
        """Return the arc length ℓ(u) [rad]."""
        return np.interp(u, self._u, self._ell)

    def derivatives(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return q, q_u, q_uu at ``u``, each of shape (m, n)."""
        u = np.clip(u, 0.0, 1.0)
        d2 = self._d2(u) if self._d2 is not None else np.zeros((len(u), self.waypoints.shape[1]))
        return self.spline(u), self._d1(u), d2

    def table_u(self) -> np.ndarray:
        """Return the parameters of the arc-length table (dense, all knots)."""
        return self._u


class BlendedPath(_ArcLengthCurve):
    """A piecewise-linear path with its corners blended by a cubic B-spline (module docstring).

    Parameters
    ----------
    waypoints : ndarray of shape (p, n)
        Deduplicated waypoints [rad].
    blend : ndarray of shape (p − 2,)
        d_i [rad] of each interior corner (0: the corner is kept sharp, which
        no smooth speed can pass; only a fallback).

    Attributes
    ----------
    spline : scipy.interpolate.BSpline
        q(u), u ∈ [0, 1].
    length : float
        Arc length of the curve [rad].
    corner_u : ndarray of shape (p − 2,)
        Parameter of the curve's point nearest each corner.
    """

    def __init__(self, waypoints: np.ndarray, blend: np.ndarray) -> None:
        w = np.asarray(waypoints, dtype=float)
        blend = np.asarray(blend, dtype=float)
        seg = np.diff(w, axis=0)
        seg_len = np.linalg.norm(seg, axis=1)
        unit = seg / seg_len[:, None]
        points = [w[0]]
        owners = [-1]
        for i in range(1, len(w) - 1):
            d = float(blend[i - 1])
            if d > 0:
                points += [w[i] - d * unit[i - 1], w[i], w[i] + d * unit[i]]
                owners += [i - 1, i - 1, i - 1]
            else:   # a sharp corner: a triple control point
                points += [w[i], w[i], w[i]]
                owners += [i - 1, i - 1, i - 1]
        points.append(w[-1])
        owners.append(-1)
        ctrl = np.array(points)
        m = len(ctrl)
        k = 3 if m >= 4 else m - 1
        inner = np.linspace(0.0, 1.0, m - k + 1)
        knots = np.concatenate([[0.0] * k, inner, [1.0] * k])
        self.waypoints = w
        self.blend = blend
        self.control_points = ctrl
        # each corner's middle control point sits at the knot of its Greville abscissa
        greville = np.array([knots[j + 1:j + k + 1].mean() for j in range(m)])
        owners = np.array(owners)
        self.corner_u = np.array([greville[np.flatnonzero(owners == c)[1]]
                                  for c in range(len(w) - 2)])
        self._tabulate(interpolate.BSpline(knots, ctrl, k))

    def corners_of(self, u: np.ndarray) -> np.ndarray:
        """Return the corners (0-based interior waypoint index) whose blend holds ``u``."""
        if not len(self.corner_u):
            return np.zeros(0, dtype=np.intp)
        return np.unique(np.argmin(np.abs(np.asarray(u)[:, None] - self.corner_u[None]), axis=1))

    def deviation(self) -> float:
        """Return the largest distance of the curve's table points from the polyline [rad]."""
        from .polyline import resample_polyline   # noqa: PLC0415 - local, rarely used
        q = self.spline(self._u)
        poly = resample_polyline(self.waypoints, 0.005)
        best = np.full(len(q), np.inf)
        for chunk in np.array_split(np.arange(len(poly)), max(1, len(poly) // 500)):
            d = np.linalg.norm(q[:, None, :] - poly[None, chunk, :], axis=2).min(axis=1)
            best = np.minimum(best, d)
        return float(best.max())


def _initial_blend(waypoints: np.ndarray, fraction: float, max_blend: float) -> np.ndarray:
    seg_len = np.linalg.norm(np.diff(waypoints, axis=0), axis=1)
    return np.minimum(max_blend, fraction * np.minimum(seg_len[:-1], seg_len[1:]))


class SmoothedPath(_ArcLengthCurve):
    r"""A least-squares cubic B-spline through a piecewise-linear path (the smoothing stage).

    The path is resampled every ``step`` rad of its length; with x_i the
    normalised arc length of sample p_i, the spline q(u) with ``n_spans``
    uniform spans (clamped, cubic) minimises

    .. math:: \sum_i w_i \lVert q(x_i) - p_i \rVert^2

    with its first and last control points fixed at the path's ends, so that
    q(0) and q(1) are the path's start and goal exactly. Few spans give a
    curve whose turns spread over the whole path (a small curvature, so small
    normal accelerations κℓ̇² at the speed of a human profile); it can cut
    the path's detours, so it is re-checked densely and refined where it
    collides (:func:`time_parameterize_human`): the weights of the samples
    near a collision are raised (the curve is pulled back onto the certified
    path there) and the spans are doubled every third round.

    Parameters
    ----------
    waypoints : ndarray of shape (p, n)
        Deduplicated waypoints [rad], p ≥ 2.
    n_spans : int
        Spans of the B-spline, ≥ 1.
    weights : ndarray of shape (m,), optional
        w_i of the samples (:meth:`samples`); None = all 1.
    step : float
        Resampling step [rad].

    Attributes
    ----------
    spline : scipy.interpolate.BSpline
        q(u), u ∈ [0, 1].
    length : float
        Arc length of the curve [rad].
    corner_u : ndarray of shape (p − 2,)
        x of each interior waypoint (where the curve passes near it).
    sample_u : ndarray of shape (m,)
        x_i of the samples.
    """

    def __init__(self, waypoints: np.ndarray, n_spans: int, weights: np.ndarray | None = None,
                 step: float = 0.02) -> None:
        from .polyline import resample_polyline   # noqa: PLC0415 - the one resampling
        w = np.asarray(waypoints, dtype=float)
        if isinstance(n_spans, bool) or not isinstance(n_spans, (int, np.integer)) \
                or n_spans < 1:
            raise InvalidParameterError(f'n_spans={n_spans!r}: expected an integer ≥ 1')
        total = float(np.linalg.norm(np.diff(w, axis=0), axis=1).sum())
        # at least 9 samples, so that every span has points to fit
        samples = resample_polyline(w, min(step, total / 8))
        ell = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(samples, axis=0),
                                                              axis=1))])
        x = ell / ell[-1]
        seg = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(w, axis=0), axis=1))])
        # at least 4 samples per span (Schoenberg-Whitney: a unique least-squares fit)
        n_spans = int(min(n_spans, max(1, (len(x) - 1) // 4)))
        inner = np.linspace(0.0, 1.0, n_spans + 1)
        knots = np.concatenate([[0.0] * 3, inner, [1.0] * 3])
        wts = np.ones(len(x)) if weights is None else np.asarray(weights, dtype=float)
        if wts.shape != x.shape:
            raise InvalidParameterError(f'weights of shape {wts.shape}: expected ({len(x)},)')
        if not np.all(wts > 0):
            raise InvalidParameterError('weights: expected positive numbers')
        # least squares with the end control points fixed (q(0), q(1) the path's ends):
        # Σ w_i ‖B_i c − p_i‖², c_0 = w_0, c_last = w_last
        design = interpolate.BSpline.design_matrix(x, knots, 3).toarray()
        target = samples - np.outer(design[:, 0], w[0]) - np.outer(design[:, -1], w[-1])
        root = np.sqrt(wts)[:, None]
        inner_c = np.linalg.lstsq(design[:, 1:-1] * root, target * root, rcond=None)[0]
        ctrl = np.vstack([w[0], inner_c, w[-1]])
        self.waypoints = w
        self.n_spans = n_spans
        self.sample_u = x
        self.weights = wts
        self.corner_u = seg[1:-1] / seg[-1]
        self._tabulate(interpolate.BSpline(knots, ctrl, 3))

    def samples_near(self, u: np.ndarray, width: float) -> np.ndarray:
        """Return a mask of the samples within ``width`` of arc length [rad] of any of ``u``."""
        du = width / self.length
        x = self.sample_u
        near = np.zeros(len(x), dtype=bool)
        for chunk in np.array_split(np.asarray(u, dtype=float), max(1, len(u) // 256)):
            near |= np.min(np.abs(x[:, None] - chunk[None]), axis=1) <= du
        return near


def _segment_free(check: Any, a: np.ndarray, b: np.ndarray, resolution: float) -> bool:
    """Tell whether the segment a → b is valid at joint steps ≤ resolution (coarse to fine)."""
    pieces = max(1, math.ceil(float(np.max(np.abs(b - a))) / resolution))
    inner = np.arange(1, pieces)
    # every 8th point first, then the ones between: a collision is usually found early
    order = np.concatenate([inner[(inner - 1) % 8 == r] for r in (4, 0, 6, 2, 5, 1, 7, 3)])
    for chunk in np.array_split(order, max(1, len(order) // 32)):
        if chunk.size and not np.all(check(a + (chunk / pieces)[:, None] * (b - a))):
            return False
    return True


def shortcut_path(waypoints: np.ndarray, check: Any, resolution: float, tries: int,
                  rng: np.random.Generator) -> np.ndarray:
    """Return the path with random shortcuts that are valid at joint steps ≤ ``resolution``.

    Each try draws two arc lengths ℓ_a < ℓ_b along the current path; if the
    straight segment between the points there is valid (``check`` on every
    point at joint steps ≤ resolution), it replaces the path between them.
    The result starts and ends where the path does, and its segments are
    valid where the input's were (a segment is kept or replaced by a
    checked one).

    Parameters
    ----------
    waypoints : ndarray of shape (p, n)
        Valid, deduplicated waypoints [rad].
    check : callable
        (m, n) → (m,) bool validity.
    resolution : float
        Joint step of the segment check [rad].
    tries : int
        Shortcut attempts, ≥ 0.
    rng : numpy.random.Generator
        Source of the arc lengths (a fixed seed gives a fixed result).
    """
    w = np.asarray(waypoints, dtype=float).copy()
    for _ in range(tries):
        ell = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(w, axis=0), axis=1))])
        la, lb = np.sort(rng.uniform(0.0, ell[-1], 2))
        ia = min(int(np.searchsorted(ell, la, side='right')) - 1, len(w) - 2)
        ib = min(int(np.searchsorted(ell, lb, side='right')) - 1, len(w) - 2)
        if ia == ib:   # on one segment: nothing to cut
            continue
        qa = w[ia] + (la - ell[ia]) / (ell[ia + 1] - ell[ia]) * (w[ia + 1] - w[ia])
        qb = w[ib] + (lb - ell[ib]) / (ell[ib + 1] - ell[ib]) * (w[ib + 1] - w[ib])
        if _segment_free(check, qa, qb, resolution):
            w = np.vstack([w[:ia + 1], qa, qb, w[ib + 1:]])
            w = w[np.concatenate([[True], np.linalg.norm(np.diff(w, axis=0), axis=1) > 1e-9])]
    return w


# -- timing -------------------------------------------------------------------------------
class _HumanProfile:
    """ℓ(t) = L F(t/T) along a blended path, and q, q̇, q̈ at times."""

    def __init__(self, curve: BlendedPath, model: HumanTimingModel, duration: float) -> None:
        self.curve, self.model, self.duration = curve, model, duration

    def __call__(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        T, L = self.duration, self.curve.length
        tau = np.clip(np.asarray(times, dtype=float) / T, 0.0, 1.0)
        # ℓ = L F(τ), ℓ̇ = (L/T) σ(τ), ℓ̈ = (L/T²) σ'(τ)
        ell = L * self.model.cdf(tau)
        ell_d = L / T * self.model.profile(tau)
        ell_dd = L / T ** 2 * self.model.slope(tau)
        return self.at_length(ell, ell_d, ell_dd)

    def at_length(self, ell: np.ndarray, ell_d: np.ndarray, ell_dd: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        u = self.curve.u_of_length(ell)
        q, qu, quu = self.curve.derivatives(u)
        speed = np.linalg.norm(qu, axis=1)
        # u̇ = ℓ̇/‖q_u‖, ü = ℓ̈/‖q_u‖ − ℓ̇ u̇ (q_u·q_uu)/‖q_u‖³
        ud = ell_d / speed
        udd = ell_dd / speed - ell_d * ud * np.einsum('ij,ij->i', qu, quu) / speed ** 3
        qd = qu * ud[:, None]
        qdd = quu * (ud ** 2)[:, None] + qu * udd[:, None]
        return q, qd, qdd

    def times_of_u(self, u: np.ndarray) -> np.ndarray:
        """Return the times [s] at which the curve passes the parameters ``u``."""
        frac = self.curve.length_of_u(u) / self.curve.length
        return self.duration * self.model.inverse_cdf(frac)


#: Geometry stages of :func:`time_parameterize_human`.
GEOMETRIES = ('smooth', 'blend')
#: Spans of the smoothing splines' first rounds (:class:`SmoothedPath`), one candidate each.
SMOOTHING_SPANS = (1, 2, 3)
#: Arc length [rad] either side of a collision whose samples' weights a refinement raises.
SMOOTHING_PULL_WIDTH = 0.3
#: Weight factor of a refinement round.
SMOOTHING_PULL = 10.0
#: Shortcut attempts before the shortcut path is smoothed (fixed seed: deterministic).
SHORTCUT_TRIES = 15


def _blended_curve(waypoints: np.ndarray, check: Any, resolution: float, max_rounds: int,
                   blend_fraction: float, max_blend: float) -> tuple[BlendedPath, int, int]:
    """Return the corner-blended curve that passes the dense check, its rounds and halvings.

    Raises
    ------
    TrajectoryRepairError
        If it still collides after ``max_rounds`` rounds of halving the blends.
    """
    blend = _initial_blend(waypoints, blend_fraction, max_blend)
    halved = 0
    for round_ in range(max_rounds + 1):
        curve = BlendedPath(waypoints, blend)
        u_dense, q = sample_path_densely(curve.spline, curve.knots, resolution)
        colliding = np.flatnonzero(~check(q))
        if not colliding.size:
            return curve, round_, halved
        corners = curve.corners_of(u_dense[colliding])
        if round_ == max_rounds:
            break
        blend = blend.copy()
        blend[corners] *= 0.5
        halved += len(corners)
    raise TrajectoryRepairError(
        f'blended path still collides after {max_rounds} rounds of halving the '
        f'blends: {colliding.size} of {len(q)} dense samples (resolution '
        f'{resolution} rad) near corners {corners[:10].tolist()} of '
        f'{len(waypoints) - 2}')


@dataclass
class _Candidate:
    """A collision-free curve and the human timing's duration along it before sampling."""

    label: str
    curve: _ArcLengthCurve
    rounds: int
    profile: _HumanProfile
    duration0: float
    v_ratio: float
    a_ratio: float
    velocity: np.ndarray
    acceleration: np.ndarray
    binding_tau: float

    @property
    def stretch(self) -> float:
        """Return the uniform slow-down k ≥ 1 the limits need."""
        return max(1.0, self.v_ratio, math.sqrt(self.a_ratio))

    @property
    def total(self) -> float:
        """Return the duration after the uniform slow-down [s]."""
        return self.duration0 * self.stretch


def _candidate(label: str, curve: _ArcLengthCurve, rounds: int, model: HumanTimingModel,
               scaled: JointLimits) -> _Candidate:
    duration0 = model.duration(curve.length)
    profile = _HumanProfile(curve, model, duration0)
    # dense limit check: every arc-length table point and a uniform time grid
    dense_t = np.union1d(profile.times_of_u(curve.table_u()), np.linspace(0.0, duration0, 2001))
    _, qd, qdd = profile(dense_t)
    v_all = np.abs(qd) / scaled.velocity
    a_all = np.abs(qdd) / scaled.acceleration
    v, a = v_all.max(axis=0), a_all.max(axis=0)
    where = dense_t[np.argmax(v_all.max(axis=1) if v.max() >= math.sqrt(a.max())
                              else a_all.max(axis=1))] / duration0
    return _Candidate(label, curve, rounds, profile, duration0, float(v.max()), float(a.max()),
                      v, a, float(where))


def _colliding_samples(check: Any, q: np.ndarray, stride: int = 8) -> np.ndarray:
    """Return indices of colliding samples: of every ``stride``-th one if any collides, else all.

    A curve is accepted only when every sample is valid; a colliding one is
    refined near its colliding samples, which the coarse pass locates well
    enough (their pull width is much longer than ``stride`` samples).
    """
    coarse = np.arange(0, len(q), stride)
    bad = coarse[~check(q[coarse])]
    if bad.size:
        return bad
    rest = np.setdiff1d(np.arange(len(q)), coarse)
    return rest[~check(q[rest])] if rest.size else rest


def _smoothed_candidates(bases: Sequence[tuple[str, np.ndarray]], check: Any, resolution: float,
                         max_rounds: int, model: HumanTimingModel, scaled: JointLimits,
                         bound: float) -> list[_Candidate]:
    """Return the collision-free smoothing splines that can beat ``bound`` [s] (fastest last).

    The first-round curves of every base path and span count are timed first
    (no scene query) and tried fastest first. A curve whose timing is no
    faster than the best collision-free one so far is not checked, and its
    refinement stops there (a refinement pulls the curve towards the path,
    which seldom makes it faster).
    """
    starts = []
    for label, base in bases:
        for spans in SMOOTHING_SPANS:
            try:
                curve = SmoothedPath(base, spans)
            except TimingError:   # a reversal: not a curve to time
                continue
            starts.append(_candidate(label, curve, 0, model, scaled))
    kept: list[_Candidate] = []
    for cand in sorted(starts, key=lambda c: c.total):
        curve = cand.curve
        n_spans, weights = curve.n_spans, curve.weights
        for round_ in range(max_rounds + 1):
            if round_:
                try:
                    curve = SmoothedPath(curve.waypoints, n_spans, weights)
                except TimingError:
                    break
                cand = _candidate(cand.label, curve, round_, model, scaled)
            if not cand.total < bound:
                break
            u_dense, q = sample_path_densely(curve.spline, curve.knots, resolution)
            colliding = _colliding_samples(check, q)
            if not colliding.size:
                kept.append(cand)
                bound = cand.total
                break
            weights = curve.weights.copy()
            weights[curve.samples_near(u_dense[colliding], SMOOTHING_PULL_WIDTH)] *= \
                SMOOTHING_PULL
            n_spans = curve.n_spans * 2 if round_ % 3 == 2 else curve.n_spans
    return kept


def time_parameterize_human(path: np.ndarray, limits: JointLimits, validity: Validity,
                            model: HumanTimingModel, *, velocity_scaling: float = 1.0,
                            acceleration_scaling: float = 1.0,
                            sample_period: float | None = 0.01, resolution: float = 0.01,
                            max_rounds: int = 8, space: Any = None,
                            max_points: int | None = None, blend_fraction: float = 0.49,
                            max_blend: float = 1.0, geometry: str = 'smooth',
                            shortcut_tries: int = SHORTCUT_TRIES) -> TimedTrajectory:
    """Time a path like the demonstrations: smooth or blend it, then follow the human profile.

    The geometry stage makes a C² curve from the piecewise-linear path, each
    candidate densely re-checked (joint steps ≤ ``resolution``) and repaired
    where it collides:

    * ``blend``: the corner-blended curve (:class:`BlendedPath`), blends
      halved where it collides;
    * ``smooth`` (default): the candidates are the corner-blended curve, the
      smoothing spline of the path (:class:`SmoothedPath`, refined where it
      collides) and the smoothing spline of the path after
      ``shortcut_tries`` random shortcuts (:func:`shortcut_path`, seed 0);
      each smoothing spline starts from 1, 2 and 3 spans
      (:data:`SMOOTHING_SPANS`); the candidate with the shortest trajectory
      after the uniform slow-down is kept (a smaller curvature lets the
      limits bind less).

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints [rad] of a collision-free piecewise-linear path.
    limits : JointLimits
        Velocity [rad/s] and acceleration [rad/s²] limits before scaling.
    validity : Scene or callable
        As in :func:`hdrrt_ros.core.timing.time_parameterize_checked`.
    model : HumanTimingModel
        The duration rule and speed profile.
    velocity_scaling, acceleration_scaling, sample_period, max_points, resolution, space
        As in :func:`hdrrt_ros.core.timing.time_parameterize_checked`.
    max_rounds : int
        Repair rounds of each candidate where its curve collides.
    blend_fraction : float
        Initial d_i as a fraction of the shorter adjacent segment, in (0, 0.5).
    max_blend : float
        Largest initial d_i [rad].
    geometry : str
        One of :data:`GEOMETRIES`.
    shortcut_tries : int
        Shortcut attempts of the ``smooth`` stage (0: no shortcut candidate).

    Returns
    -------
    TimedTrajectory
        ``timing='human'``; ``time_stretch`` > 1 when a limit bound (the
        uniform slow-down); ``repair_rounds`` the kept curve's repair
        rounds; ``waypoints`` the waypoints of the kept curve (the
        shortcut path's, if kept); ``notes`` says all three.

    Raises
    ------
    InvalidProblemError
        If a waypoint of the input path is invalid.
    TrajectoryRepairError
        If every candidate still collides after ``max_rounds`` rounds (the
        caller falls back to the time-optimal timing).
    TimingError
        If the path cannot be timed along its length.
    """
    scaled = limits.scaled(velocity_scaling, acceleration_scaling)
    period = _check_period(sample_period)
    points = _check_max_points(max_points)
    if not 0.0 < blend_fraction < 0.5:
        raise InvalidParameterError(f'blend_fraction={blend_fraction!r}: expected a number '
                                    'in (0, 0.5)')
    if geometry not in GEOMETRIES:
        raise InvalidParameterError(f'geometry={geometry!r}: expected one of {list(GEOMETRIES)}')
    if isinstance(shortcut_tries, bool) or not isinstance(shortcut_tries, int) \
            or shortcut_tries < 0:
        raise InvalidParameterError(f'shortcut_tries={shortcut_tries!r}: expected an integer '
                                    '≥ 0')
    _check_rounds(max_rounds)
    check = _validity_function(validity, space)
    waypoints = _valid_waypoints(path, limits.n_joints, check)
    n = limits.n_joints
    if len(waypoints) == 1:
        zero = np.zeros((1, n))
        return TimedTrajectory(limits.joint_names, np.zeros(1), waypoints.copy(), zero,
                               zero.copy(), waypoints.copy(), np.zeros(1), scaled,
                               timing=TIMING_HUMAN)
    candidates: list[_Candidate] = []
    notes = []
    blend_error: TrajectoryRepairError | None = None
    try:
        curve, rounds, halved = _blended_curve(waypoints, check, resolution, max_rounds,
                                               blend_fraction, max_blend)
        candidates.append(_candidate('corners blended', curve, rounds, model, scaled))
        if halved:
            notes.append(f'corner blends halved {halved} times in {rounds} rounds where the '
                         'curve collided')
    except TrajectoryRepairError as err:
        if geometry == 'blend':
            raise
        blend_error = err
    if geometry == 'smooth':
        bases = [('smoothed', waypoints)]
        if shortcut_tries and len(waypoints) > 2:
            short = shortcut_path(waypoints, check, resolution, shortcut_tries,
                                  np.random.default_rng(0))
            if len(short) != len(waypoints) or not np.array_equal(short, waypoints):
                bases.append(('shortcut and smoothed', short))
        bound = min((c.total for c in candidates), default=math.inf)
        candidates += _smoothed_candidates(bases, check, resolution, max_rounds, model, scaled,
                                           bound)
        if not candidates:
            raise TrajectoryRepairError(f'no smoothing spline passes the dense check after '
                                        f'{max_rounds} rounds, and {blend_error}')
    best = min(candidates, key=lambda c: c.total)
    curve, round_, profile, duration0 = best.curve, best.rounds, best.profile, best.duration0
    v_ratio, a_ratio = best.v_ratio, best.a_ratio
    if best.label != 'corners blended':
        notes = [f'path {best.label} (least-squares cubic B-spline of {curve.n_spans} '
                 f'span(s), {round_} refinement round(s); the fastest collision-free '
                 f'candidate curve): {curve.length:.3f} rad']
    stretch = best.stretch
    if stretch > 1.0:
        stretch *= 1.0 + LIMIT_TOLERANCE
    which = 'velocity' if v_ratio >= math.sqrt(a_ratio) else 'acceleration'
    j = int(np.argmax(best.velocity if which == 'velocity' else best.acceleration))
    for _ in range(4):
        total = duration0 * stretch
        if period is None:
            times = profile.times_of_u(np.concatenate([[0.0], curve.corner_u, [1.0]])) * stretch
        else:
            times = _sample_times(total, period, points)
        times[-1] = total
        positions, velocities, accelerations = profile(times / stretch)
        velocities /= stretch
        accelerations /= stretch ** 2
        # the returned samples and their differences (a client may check either)
        dt = np.diff(times)[:, None] if len(times) > 1 else np.ones((0, 1))
        ratio = max(float(np.max(np.abs(velocities) / scaled.velocity)),
                    math.sqrt(float(np.max(np.abs(accelerations) / scaled.acceleration))),
                    float(np.max(np.abs(np.diff(positions, axis=0)) / dt / scaled.velocity,
                                 initial=0.0)),
                    math.sqrt(float(np.max(np.abs(np.diff(velocities, axis=0)) / dt
                                           / scaled.acceleration, initial=0.0))))
        if ratio <= 1.0:
            break
        stretch *= ratio * (1.0 + LIMIT_TOLERANCE)
    else:
        raise TimingError('human timing exceeds the limits after the slow-down '
                          f'(stretch {stretch:.6f}, ratio {ratio:.6f}); report this path')
    if stretch > 1.0:
        notes.append(f'{which} limit of {limits.joint_names[j]} binds (at t/T = '
                     f'{best.binding_tau:.3f}): human timing slowed down uniformly by '
                     f'{stretch:.3f} ({duration0:.2f} s -> {duration0 * stretch:.2f} s)')
    positions[0], positions[-1] = waypoints[0], waypoints[-1]
    velocities[0] = velocities[-1] = 0.0
    wp_u = np.concatenate([[0.0], curve.corner_u, [1.0]])
    wp_times = profile.times_of_u(wp_u) * stretch
    return TimedTrajectory(scaled.joint_names, times, positions, velocities, accelerations,
                           curve.waypoints.copy(), wp_times, scaled, stretch, round_,
                           0, timing=TIMING_HUMAN, notes=tuple(notes))


# -- metrics ------------------------------------------------------------------------------
@dataclass(frozen=True)
class TimingMetrics:
    """Timing metrics of a trajectory (module docstring); NaN where undefined.

    Attributes
    ----------
    profile_correlation : float
        Pearson correlation of σ with the demonstrations' mean profile.
    peak_to_mean_speed : float
        max ‖q̇‖ / (L/T).
    dimensionless_jerk : float
        (T⁵/L²) ∫‖q⃛‖² dt.
    duration : float
        T [s].
    path_length : float
        L [rad] of the trajectory's positions.
    duration_per_length : float
        T/L [s/rad].
    demonstrated_duration_per_length : (float, float)
        [min, max] of the demonstrations' T/L [s/rad].
    profile : ndarray of shape (PROFILE_POINTS,)
        σ on the τ grid.
    """

    profile_correlation: float
    peak_to_mean_speed: float
    dimensionless_jerk: float
    duration: float
    path_length: float
    duration_per_length: float
    demonstrated_duration_per_length: tuple
    profile: np.ndarray = field(repr=False)

    @property
    def within_demonstrated(self) -> bool:
        """Tell whether T/L lies in the demonstrations' [min, max]."""
        lo, hi = self.demonstrated_duration_per_length
        return bool(lo <= self.duration_per_length <= hi)


def timing_metrics(times: np.ndarray, positions: np.ndarray,
                   velocities: np.ndarray | None = None,
                   model: HumanTimingModel | None = None) -> TimingMetrics:
    """Return the timing metrics of trajectory samples (module docstring).

    Parameters
    ----------
    times : ndarray of shape (m,)
        Strictly increasing [s], m ≥ 3.
    positions : ndarray of shape (m, n)
        q [rad].
    velocities : ndarray of shape (m, n), optional
        q̇ [rad/s]; None (or a wrong shape) = central differences of the
        positions.
    model : HumanTimingModel, optional
        Gives the demonstrations' mean profile and T/L range; None: NaN
        correlation and range.

    Raises
    ------
    InvalidProblemError
        For fewer than 3 samples, times not strictly increasing, or a path of
        length 0.
    """
    t = np.asarray(times, dtype=float)
    q = np.asarray(positions, dtype=float)
    if len(t) < 3 or q.shape[0] != len(t):
        raise InvalidProblemError(f'timing metrics need ≥ 3 samples with positions; got '
                                  f'{len(t)} times and {q.shape[0]} positions')
    if not np.all(np.diff(t) > 0):
        raise InvalidProblemError('timing metrics: times are not strictly increasing')
    v = None if velocities is None else np.asarray(velocities, dtype=float)
    if v is None or v.shape != q.shape or not np.all(np.isfinite(v)):
        v = np.gradient(q, t, axis=0)
    duration = float(t[-1] - t[0])
    length = float(np.linalg.norm(np.diff(q, axis=0), axis=1).sum())
    if not length > 0:
        raise InvalidProblemError('timing metrics: the trajectory does not move (length 0)')
    speed = np.linalg.norm(v, axis=1)
    sigma, _, _ = speed_profile(t, speed)
    # q⃛ = d²q̇/dt²
    jerk = np.gradient(np.gradient(v, t, axis=0), t, axis=0)
    dlj = duration ** 5 / length ** 2 * float(np.trapezoid(np.sum(jerk ** 2, axis=1), t))
    corr = _correlation(sigma, np.interp(_tau_grid(), np.linspace(0, 1, len(model.mean_profile)),
                                         model.mean_profile)) if model is not None else math.nan
    rng = model.duration_per_length_range if model is not None else (math.nan, math.nan)
    return TimingMetrics(corr, float(speed.max() / (length / duration)), dlj, duration, length,
                         duration / length, tuple(rng), sigma)


def load_timing_model(path: Any) -> HumanTimingModel:
    """Read a model file written by :func:`write_timing_model` (YAML).

    Raises
    ------
    TimingModelError
        For an unreadable or incomplete file (named).
    """
    import yaml   # noqa: PLC0415 - files only
    try:
        with open(path, encoding='utf-8') as f:
            data = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as err:
        raise TimingModelError(f'{path}: cannot read the timing model ({err})') from err
    return HumanTimingModel.from_dict((data or {}).get('human_timing', data), str(path))


def model_yaml(model: HumanTimingModel, report: LeaveOneOutReport | None,
               header: str = '') -> str:
    """Return the YAML text of a model file (the model and its leave-one-out summary)."""
    import yaml   # noqa: PLC0415 - files only
    data: dict[str, Any] = {'human_timing': model.to_dict()}
    if report is not None:
        data['leave_one_out'] = {
            'held_out': list(report.names),
            'profile_rms': {k: [round(float(x), 4) for x in v]
                            for k, v in report.profile_rms.items()},
            'profile_correlation': {k: [round(float(x), 4) for x in v]
                                    for k, v in report.profile_correlation.items()},
            'duration_error_s': {k: [round(float(x), 4) for x in v]
                                 for k, v in report.duration_error.items()},
            'profile_choice': report.profile_choice,
            'duration_choice': report.duration_choice,
            'mean_smoothing': {'degree': int(report.mean_smoothing[0]),
                               'taper': float(report.mean_smoothing[1])},
        }
    return header + yaml.safe_dump(data, sort_keys=False, width=100)

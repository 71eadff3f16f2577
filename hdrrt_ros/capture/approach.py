r"""Approach phases of bimanual task demonstrations (Sec. IV-D of [1]).

Two steps cut a task execution into its approach phase, rest to rest:

1. :func:`segment_approach` finds, in an
   :class:`~hdrrt_ros.capture.motion.ArmMotion`, the *reach*: from the rest
   pose (hands down) to the two-handed working pose in front of the chest,
   from the wrist positions.
2. :func:`segment_rest_to_rest` moves both ends to rest in the mapped joint
   motion, the convention of motor-control studies: movement onset and offset
   where the joint speed is below a fraction θ (8 %) of its peak. With
   s(t) = ‖mm_9(q̇)(t)‖ the speed of the 12 joints after a 9-sample moving
   mean (:func:`joint_speed`), the phase [a, b] starts and ends *in* rest:
   the mean of s over its first and its last 5 % (:func:`edge_speed_ratios`,
   the measure of the task's bar) at most θ times its peak. The onset is the
   last such window before the reach's speed peak; the offset the first one
   after the wrists arrive, within ``max_settle_s``. A subject who never
   rests there gets the quietest window instead, flagged
   (``rest_at_start``/``rest_at_end`` False) and reported, never hidden.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np

from ..core.errors import InvalidParameterError
from ..core.params import param, ParamsBase
from .bvh import MocapError, SIDES
from .motion import ArmMotion

__all__ = ['ApproachParams', 'ApproachSegment', 'edge_speed_ratios', 'joint_speed', 'RestParams',
           'RestToRestSegment', 'segment_approach', 'segment_rest_to_rest']


# --------------------------------------------------------------------------------------------
# Task phases
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ApproachParams(ParamsBase):
    """Thresholds of :func:`segment_approach` (rest → working pose of a bimanual task)."""

    rest_window_s: float = param(0.25, 0.0, 10.0, 'initial window whose median wrist '
                                                  'position is the rest position [s]')
    start_fraction: float = param(0.25, 0.0, 1.0, 'both wrists nearer the rest position than '
                                                  'this fraction of their working distance: '
                                                  'still at rest')
    arrive_fraction: float = param(0.75, 0.0, 2.0, 'both wrists farther than this fraction of '
                                                   'their working distance: arrived')
    hold_s: float = param(0.25, 0.0, 10.0, 'time both wrists must stay arrived, which rejects '
                                           'the turning points of arm swings [s]')
    slow_speed_m_s: float = param(0.2, 0.0, 10.0, 'both wrists slower than this: slowed '
                                                  'down [m/s]')
    min_forward_m: float = param(0.1, -1.0, 1.0, 'both wrists at least this far in front of '
                                                 'the shoulders at the end [m]')

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.start_fraction < self.arrive_fraction:
            raise InvalidParameterError(
                f'ApproachParams: start_fraction={self.start_fraction} must be below '
                f'arrive_fraction={self.arrive_fraction}')


class ApproachSegment(NamedTuple):
    """Sample indices of an approach phase: ``motion.times[start]`` to ``motion.times[end]``."""

    start: int
    end: int


def segment_approach(motion: ArmMotion, params: ApproachParams | None = None
                     ) -> ApproachSegment:
    r"""Find the approach from the rest pose to the two-handed working pose.

    The bolt and screwing demonstrations (62_01, 62_02, 62_23, 62_04, 62_05)
    go rest → approach → manipulate → retreat. With w_s(t) the filtered wrist
    position of side s, w̄_s its median over the first ``rest_window_s`` (the
    rest position) and

    .. math::

        ρ_s(t) = \frac{‖w_s(t) − \bar w_s‖}{\operatorname{median}_t ‖w_s(t) − \bar w_s‖}

    the distance from rest relative to the working distance (the
    manipulation phase fills most of a trial, so the median over the trial
    is the distance of the working pose), the rule is:

    1. *arrived*: both ρ_s ≥ ``arrive_fraction`` for at least ``hold_s``
       (this rejects the turning points of the arm swings before 62_04 and
       62_05);
    2. *end*: the first sample from the arrival on with both wrists arrived
       and slower than ``slow_speed_m_s`` (central differences of the
       filtered positions): both hands have arrived and slowed down;
    3. *start*: the last sample before the arrival with both ρ_s below
       ``start_fraction`` (both hands still near rest), moved back to the
       preceding local minimum of max_s ρ_s: the moment the leading hand
       leaves the rest pose.

    The working pose must lie in front of the body: both wrists at x ≥
    ``min_forward_m`` at the end.

    Parameters
    ----------
    motion : ArmMotion
        A task demonstration (filtered, see :func:`arm_motion`).
    params : ApproachParams, optional
        Thresholds of the rule (defaults as measured on the 5 demonstrations).

    Returns
    -------
    ApproachSegment
        ``(start, end)`` sample indices into ``motion.times`` and the pose
        arrays (file frame = index + ``motion.first_frame``).

    Raises
    ------
    MocapError
        When the trial has no such phase (no arrival, no rest before it, or
        a working pose that is not in front).
    """
    params = params or ApproachParams()
    t = motion.times
    n_rest = max(1, int(np.count_nonzero(t < t[0] + params.rest_window_s)))
    rho, speed = [], []
    for side in SIDES:
        wrist = motion.arms[side].wrist
        # distance from the rest position, relative to the working distance
        distance = np.linalg.norm(wrist - np.median(wrist[:n_rest], axis=0), axis=1)
        working = float(np.median(distance))
        if working < 1e-3:
            raise MocapError(motion.source, f'the {side} wrist hardly leaves its rest position '
                                            f'(median distance {working * 1e3:.2f} mm): no '
                                            'approach to segment')
        rho.append(distance / working)
        speed.append(np.linalg.norm(np.gradient(wrist, t, axis=0), axis=1))
    lower, upper = np.minimum(*rho), np.maximum(*rho)
    arrived = lower >= params.arrive_fraction
    n_hold = max(1, int(round(params.hold_s / motion.frame_time)))
    held = (np.lib.stride_tricks.sliding_window_view(arrived, n_hold).all(axis=1)
            if n_hold <= arrived.size else np.zeros(0, dtype=bool))
    if not held.any():
        raise MocapError(motion.source, f'no working pose: the wrists are never both beyond '
                                        f'{params.arrive_fraction:.0%} of their working '
                                        f'distance for {params.hold_s} s')
    arrival = int(np.argmax(held))
    slow = arrived & (np.maximum(*speed) < params.slow_speed_m_s)
    slow[:arrival] = False
    if not slow.any():
        raise MocapError(motion.source, f'the hands never slow down below '
                                        f'{params.slow_speed_m_s} m/s after arriving at '
                                        f't = {t[arrival]:.3f} s')
    end = int(np.argmax(slow))
    at_rest = np.flatnonzero(upper[:arrival] < params.start_fraction)
    if at_rest.size == 0:
        raise MocapError(motion.source, f'the trial does not start at rest: the wrists are '
                                        f'never both within {params.start_fraction:.0%} of '
                                        f'their working distance before t = {t[arrival]:.3f} s')
    start = int(at_rest[-1])
    while start > 0 and upper[start - 1] < upper[start]:
        start -= 1
    forward = [float(motion.arms[side].wrist[end, 0]) for side in SIDES]
    if min(forward) < params.min_forward_m:
        raise MocapError(motion.source, f'the pose at t = {t[end]:.3f} s is not in front of '
                                        f'the body: wrist x = {forward[0]:.3f} m (left), '
                                        f'{forward[1]:.3f} m (right), expected '
                                        f'>= {params.min_forward_m} m')
    return ApproachSegment(start, end)


# --------------------------------------------------------------------------------------------
# Rest to rest
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RestParams(ParamsBase):
    """Thresholds of :func:`segment_rest_to_rest` (module docstring, step 2)."""

    rest_fraction: float = param(0.08, 1e-3, 1.0, 'at rest: mean joint speed over an edge '
                                                  'window at most this fraction θ of the '
                                                  'phase peak')
    edge_fraction: float = param(0.05, 1e-3, 0.5, 'edge window of a phase, as a fraction of '
                                                  'its samples')
    smoothing_samples: int = param(9, 1, 1001, 'moving mean of the joint velocities (odd)')
    max_settle_s: float = param(0.5, 0.0, 60.0, 'the approach ends at most this long after '
                                                'the wrists arrive [s]')

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.smoothing_samples % 2 == 0:
            raise InvalidParameterError(f'RestParams: smoothing_samples='
                                        f'{self.smoothing_samples} must be odd')


class RestToRestSegment(NamedTuple):
    """An approach phase cut rest to rest (:func:`segment_rest_to_rest`).

    Attributes
    ----------
    start, end : int
        First and last sample (inclusive), indices into the trial.
    peak_speed : float
        Peak joint speed of the phase, max s [rad/s].
    start_ratio, end_ratio : float
        Mean speed over the first and the last edge window of the phase over
        its peak (:func:`edge_speed_ratios` of the phase alone).
    rest_at_start, rest_at_end : bool
        A window at rest (ratio ≤ θ on the trial's speed) was found; False:
        the quietest window was taken.
    reach : ApproachSegment
        The wrist rule's reach the cut started from.
    """

    start: int
    end: int
    peak_speed: float
    start_ratio: float
    end_ratio: float
    rest_at_start: bool
    rest_at_end: bool
    reach: ApproachSegment


def _moving_mean(x: np.ndarray, window: int) -> np.ndarray:
    """Return the centred moving mean of the rows of x (edges: the samples available)."""
    if window <= 1 or len(x) == 0:
        return x
    kernel = np.ones(window)
    counts = np.convolve(np.ones(len(x)), kernel, mode='same')
    return np.column_stack([np.convolve(c, kernel, mode='same') / counts for c in x.T])


def joint_speed(q: np.ndarray, times: np.ndarray, smoothing_samples: int = 9) -> np.ndarray:
    """Return s = ‖mm(q̇)‖, the joint speed after a moving mean of the velocities (F,).

    q̇ by central differences (one-sided at the ends, ``np.gradient`` with the
    sample times), then a centred moving mean of ``smoothing_samples``
    samples per joint (edges: the samples available), then the Euclidean
    norm over the joints.

    Parameters
    ----------
    q : ndarray of shape (F, n)
        Joint values [rad] (F ≥ 2).
    times : ndarray of shape (F,)
        Strictly increasing sample times [s].
    smoothing_samples : int
        Moving-mean length (odd).

    Returns
    -------
    ndarray of shape (F,)
        [rad/s].
    """
    q = np.asarray(q, dtype=float)
    times = np.asarray(times, dtype=float).reshape(-1)
    if q.ndim != 2 or q.shape[0] < 2 or times.shape != (q.shape[0],) \
            or not np.all(np.diff(times) > 0):
        raise InvalidParameterError(f'joint_speed: q {q.shape} and times {times.shape}: expected '
                                    '(F, n) and strictly increasing (F,), F >= 2')
    return np.linalg.norm(_moving_mean(np.gradient(q, times, axis=0), smoothing_samples), axis=1)


def edge_speed_ratios(q: np.ndarray, times: np.ndarray, *, edge_fraction: float = 0.05,
                      smoothing_samples: int = 9) -> tuple[float, float]:
    r"""Return how fast a phase starts and ends, relative to its peak joint speed.

    .. math::

        r_{start} = \frac{\operatorname{mean}_{k < w} s_k}{\max_k s_k}, \qquad
        r_{end} = \frac{\operatorname{mean}_{k ≥ F − w} s_k}{\max_k s_k}, \qquad
        w = \max(1, \operatorname{round}(0.05 F)),

    with s = :func:`joint_speed` of the phase alone. A phase that starts and
    ends at rest has both ratios at most 0.1.

    Parameters
    ----------
    q : ndarray of shape (F, n)
        The phase's joint values [rad].
    times : ndarray of shape (F,)
        Its sample times [s].
    edge_fraction : float
        w / F.
    smoothing_samples : int
        As for :func:`joint_speed`.
    """
    s = joint_speed(q, times, smoothing_samples)
    w = max(1, int(round(edge_fraction * len(s))))
    peak = float(s.max())
    if peak <= 0.0:
        return 0.0, 0.0
    return float(s[:w].mean() / peak), float(s[-w:].mean() / peak)


def segment_rest_to_rest(q: np.ndarray, times: np.ndarray, reach: Sequence[int],
                         params: RestParams | None = None) -> RestToRestSegment:
    r"""Cut an approach phase rest to rest in the mapped joint motion (module docstring).

    With s the trial's :func:`joint_speed`, k the sample of its peak within
    the reach [a₀, b₀], w the edge window (``edge_fraction`` of the phase,
    iterated to the phase found) and m_i the mean of s over [i, i + w):

    * offset b: the first b ≥ b₀ (within ``max_settle_s``) with
      m_{b−w+1} ≤ θ max s[k..b]; else the b of the smallest ratio;
    * onset a: the last a ≤ k − w with m_a ≤ θ max s[k..b]; else the a of the
      smallest m.

    Parameters
    ----------
    q : ndarray of shape (F, 12)
        The whole trial, mapped [rad].
    times : ndarray of shape (F,)
        Its sample times [s].
    reach : (int, int)
        The reach, e.g. :func:`segment_approach` of the trial.
    params : RestParams, optional
        θ, the edge window, the smoothing and the settling time.

    Returns
    -------
    RestToRestSegment

    Raises
    ------
    MocapError
        When the reach is not within the trial.
    """
    p = params or RestParams()
    s = joint_speed(q, times, p.smoothing_samples)
    n = len(s)
    a0, b0 = (int(v) for v in reach)
    if not 0 <= a0 <= b0 < n:
        raise MocapError('joint motion', f'reach {tuple(reach)} is not within the {n} samples')
    k = a0 + int(np.argmax(s[a0:b0 + 1]))
    cumulative = np.concatenate([[0.0], np.cumsum(s)])
    frame_time = float(np.median(np.diff(times)))
    hi = min(n - 1, b0 + int(round(p.max_settle_s / frame_time)))
    w = max(1, int(round(p.edge_fraction * (b0 - a0 + 1))))
    for _ in range(32):
        window_mean = (cumulative[w:] - cumulative[:-w]) / w     # mean s[i:i + w]
        ends = np.arange(max(b0, k + w - 1), hi + 1)
        if ends.size == 0:
            ends = np.array([min(n - 1, max(b0, k))])
        peak = np.maximum.accumulate(s[k:ends[-1] + 1])[ends - k]
        ratio = window_mean[np.maximum(ends - w + 1, 0)] / peak
        resting = np.flatnonzero(ratio <= p.rest_fraction)
        rest_at_end = resting.size > 0
        b = int(ends[resting[0]] if rest_at_end else ends[np.argmin(ratio)])
        phase_peak = float(s[k:b + 1].max())
        before = window_mean[:max(k - w + 1, 1)]
        resting = np.flatnonzero(before <= p.rest_fraction * phase_peak)
        rest_at_start = resting.size > 0 and k - w + 1 > 0
        a = int(resting[-1]) if rest_at_start else int(np.argmin(before))
        w_new = max(1, int(round(p.edge_fraction * (b - a + 1))))
        if w_new == w:
            break
        w = w_new
    start_ratio, end_ratio = edge_speed_ratios(q[a:b + 1], times[a:b + 1],
                                               edge_fraction=p.edge_fraction,
                                               smoothing_samples=p.smoothing_samples)
    return RestToRestSegment(a, b, float(s[a:b + 1].max()), start_ratio, end_ratio,
                             bool(rest_at_start), bool(rest_at_end), ApproachSegment(a0, b0))

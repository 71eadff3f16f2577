"""Approach phases of bimanual task demonstrations (Sec. IV-D of [1]).

:func:`segment_approach` finds, in an :class:`~hdrrt_ros.capture.motion.ArmMotion`,
the approach phase of a task: from the rest pose (hands down) to the
two-handed working pose in front of the chest.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..core.errors import InvalidParameterError
from ..core.params import param, ParamsBase
from .bvh import MocapError, SIDES
from .motion import ArmMotion

__all__ = ['ApproachParams', 'ApproachSegment', 'segment_approach']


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

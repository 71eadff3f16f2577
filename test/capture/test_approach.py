"""Approach phases cut rest to rest: joint speed, edge ratios, onset and offset."""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.capture.approach import (edge_speed_ratios, joint_speed, RestParams,
                                        segment_rest_to_rest)
from hdrrt_ros.core.errors import InvalidParameterError

RATE = 120.0


def _minimum_jerk(n: int) -> np.ndarray:
    s = np.linspace(0.0, 1.0, n)
    return 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5


def _trial(before: str = 'rest', rng_seed: int = 0) -> tuple[np.ndarray, np.ndarray, int, int]:
    """Return (q, times, reach start, reach end): [before] 0.6 s, a 1 s reach, rest, work."""
    rng = np.random.default_rng(rng_seed)
    direction = rng.normal(size=12)
    n_before, n_reach, n_rest, n_work = 72, 120, 60, 120
    drift = np.zeros(12)
    if before == 'rest':
        lead = np.zeros((n_before, 12))
    else:   # never still: the arms drift at 40 % of the reach's peak speed until it ends
        drift = 0.4 * 1.875 * direction / RATE        # per sample (reach peak: 1.875 / 1 s)
        lead = (np.arange(n_before) - n_before)[:, None] * drift
    reach = _minimum_jerk(n_reach)[:, None] * direction + np.arange(n_reach)[:, None] * drift
    rest = np.repeat(reach[-1:], n_rest, axis=0)
    t_work = np.arange(n_work) / RATE
    work = reach[-1] + 0.05 * np.sin(2 * np.pi * 2.0 * t_work)[:, None] * direction
    q = np.vstack([lead, reach, rest, work])
    times = np.arange(len(q)) / RATE
    return q, times, n_before, n_before + n_reach - 1


def test_joint_speed_is_the_norm_of_the_smoothed_velocity():
    times = np.arange(50) / RATE
    v = np.array([0.3, -0.4] + [0.0] * 10)
    q = times[:, None] * v
    assert np.allclose(joint_speed(q, times), 0.5)
    with pytest.raises(InvalidParameterError):
        joint_speed(q[:1], times[:1])


def test_edge_ratios_of_a_reach_from_rest_to_rest():
    n = 240
    q = np.vstack([np.zeros((20, 12)), _minimum_jerk(n)[:, None] * np.ones(12),
                   np.ones((20, 12))])
    times = np.arange(len(q)) / RATE
    start, end = edge_speed_ratios(q, times)
    assert start < 0.05 and end < 0.05
    # cut in mid-motion: both ends fast
    start, end = edge_speed_ratios(q[60:220], times[60:220])
    assert start > 0.2 and end > 0.2


def test_a_reach_from_rest_is_cut_in_rest_at_both_ends():
    q, times, a0, b0 = _trial('rest')
    cut = segment_rest_to_rest(q, times, (a0 + 10, b0 - 10))    # the wrist rule is inexact
    assert cut.rest_at_start and cut.rest_at_end
    # onset and offset where the speed crosses θ = 8 % of the peak (inside the reach's slow
    # start and end), never later
    s = joint_speed(q, times)
    moving = np.flatnonzero(s > 0.08 * s.max())
    assert a0 <= cut.start <= moving[0] and moving[moving < b0 + 30][-1] <= cut.end < b0 + 60
    assert cut.start_ratio <= 0.1 and cut.end_ratio <= 0.1
    assert cut.peak_speed == pytest.approx(joint_speed(q, times).max(), rel=1e-6)
    # the working motion after the rest is not part of the approach
    assert cut.end < b0 + 60 + 1


def test_a_trial_without_rest_before_the_reach_is_flagged():
    q, times, a0, b0 = _trial('swing')
    cut = segment_rest_to_rest(q, times, (a0, b0))
    assert not cut.rest_at_start and cut.rest_at_end
    assert cut.start < a0 and cut.start_ratio > 0.1     # reported as it is, not hidden
    assert cut.start_ratio == pytest.approx(edge_speed_ratios(q[cut.start:cut.end + 1],
                                                              times[cut.start:cut.end + 1])[0])
    # a stricter threshold moves nothing that is at rest
    strict = segment_rest_to_rest(q, times, (a0, b0), RestParams(rest_fraction=0.02))
    assert strict.end >= cut.end


def test_rest_params_are_checked():
    with pytest.raises(InvalidParameterError):
        RestParams(smoothing_samples=8)
    with pytest.raises(InvalidParameterError):
        RestParams(rest_fraction=0.0)

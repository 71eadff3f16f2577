"""Segment subdivision: piece counts, points, resampled polylines."""

from __future__ import annotations

import numpy as np

from hdrrt_ros.core.polyline import piece_counts, resample_polyline, subdivide


def test_piece_counts_round_exact_multiples_down_and_give_zero_length_one_piece():
    assert piece_counts(np.array([0.0, 0.3, 0.30000000001, 0.05]), 0.1).tolist() == \
        [1, 3, 3, 1]
    assert piece_counts(np.array([0.31]), 0.1).tolist() == [4]


def test_subdivide_gives_the_ends_it_is_asked_for():
    a, b = np.zeros((2, 2)), np.array([[1.0, 0.0], [0.0, 2.0]])
    points, owner, frac = subdivide(a, b, np.array([2, 4]))
    assert owner.tolist() == [0, 0, 0, 1, 1, 1, 1, 1]
    assert frac.tolist() == [0, 0.5, 1, 0, 0.25, 0.5, 0.75, 1]
    assert np.allclose(points[:3], [[0, 0], [0.5, 0], [1, 0]])
    inner, owner, _ = subdivide(a, b, np.array([2, 4]), first=False, last=False)
    assert owner.tolist() == [0, 1, 1, 1] and np.allclose(inner[0], [0.5, 0])
    starts, _, frac = subdivide(np.array([0.0]), np.array([3.0]), np.array([3]), last=False)
    assert starts.tolist() == [0.0, 1.0, 2.0] and frac.tolist() == [0, 1 / 3, 2 / 3]


def test_resample_polyline_keeps_every_waypoint_within_the_step():
    rng = np.random.default_rng(3)
    w = rng.normal(size=(6, 12))
    dense = resample_polyline(w, 0.05)
    gaps = np.linalg.norm(np.diff(dense, axis=0), axis=1)
    assert gaps.max() <= 0.05 + 1e-12
    for q in w:                 # a + 1·(b − a): b up to rounding
        assert np.min(np.abs(dense - q).max(axis=1)) <= 1e-12
    assert resample_polyline(w[:1], 0.05).shape == (1, 12)

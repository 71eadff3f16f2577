"""Misalignment η (Eqs. 8–12, Alg. 2) and Q_P (Eqs. 7/13) of [1]."""

from __future__ import annotations

import numpy as np
import pytest

import hdrrt_ros
from hdrrt_ros.core.errors import InvalidProblemError
from hdrrt_ros.core.likeness import evaluate_likeness, misalignment_batch
from hdrrt_ros.core.synergies import SynergyCells


def test_public_api_at_top_level():
    assert hdrrt_ros.misalignment is not None and hdrrt_ros.human_likeness is not None


def test_known_answers():
    sigma = np.diag([4.0, 1.0])
    far = np.array([50.0, 0.0])
    # v ∥ μ far from the origin → η ≈ 0; v = −μ → η ≈ 1
    assert hdrrt_ros.misalignment(far, far, sigma) == pytest.approx(0.0, abs=1e-6)
    assert hdrrt_ros.misalignment(-far, far, sigma) == pytest.approx(1.0, abs=1e-6)
    # μ = 0: η depends on Σ only; v ∥ u₁ → 0, v ∥ u_m → acos(2λ_m/λ₁ − 1)/π
    zero = np.zeros(2)
    assert hdrrt_ros.misalignment([3.0, 0.0], zero, sigma) == pytest.approx(0.0, abs=1e-12)
    expected = np.arccos(2 * 1.0 / 4.0 - 1) / np.pi
    assert hdrrt_ros.misalignment([0.0, 2.0], zero, sigma) == pytest.approx(expected)
    # η only depends on the direction of v
    assert hdrrt_ros.misalignment([1.0, 0.3], [1.0, 0.5], sigma) == pytest.approx(
        hdrrt_ros.misalignment([10.0, 3.0], [1.0, 0.5], sigma))


def test_rotated_basis_gives_same_eta(rng):
    theta = 0.7
    rot = np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])
    mu, sigma = np.array([1.0, 0.4]), np.array([[2.0, 0.3], [0.3, 0.5]])
    for v in rng.normal(size=(10, 2)):
        assert hdrrt_ros.misalignment(rot @ v, rot @ mu, rot @ sigma @ rot.T) == \
            pytest.approx(hdrrt_ros.misalignment(v, mu, sigma), abs=1e-12)


@pytest.mark.parametrize('v, mu, sigma', [
    ([0.0, 1.0], [1.0, 0.0], np.eye(2)),                      # v ⊥ μ
    ([1.0, 1.0], [0.0, 0.0], np.eye(2)),                      # μ = 0
    ([1.0, 0.2], [1.0, 0.0], np.diag([1.0, 0.0])),            # singular Σ
    ([1.0, 0.2], [1.0, 0.0], np.zeros((2, 2))),               # Σ = 0
    ([1.0, 0.2], [0.0, 0.0], np.zeros((2, 2))),               # μ = 0 and Σ = 0
    ([1.0, 1e-9], [1e-12, 0.0], np.diag([1e-30, 1e-30])),     # near-singular
])
def test_edge_cases_give_no_nan(v, mu, sigma):
    eta = hdrrt_ros.misalignment(v, mu, sigma)
    assert np.isfinite(eta) and 0.0 <= eta <= 1.0


def test_zero_velocity_and_bad_shapes_are_errors():
    with pytest.raises(InvalidProblemError, match='non-zero'):
        hdrrt_ros.misalignment([0.0, 0.0], [1.0, 0.0], np.eye(2))
    with pytest.raises(InvalidProblemError, match='sigma has shape'):
        hdrrt_ros.misalignment([1.0, 0.0], [1.0, 0.0], np.eye(3))
    with pytest.raises(InvalidProblemError, match='finite'):
        misalignment_batch([[1.0, 0.0]], [np.nan, 0.0], np.eye(2))


@pytest.fixture(scope='module')
def line_cells():
    """Fit cells to a noisy motion along +x (one direction of travel)."""
    rng = np.random.default_rng(3)
    t = np.linspace(0, 4, 800)
    q = np.column_stack([np.linspace(-1, 1, 800), 0.05 * np.sin(7 * t)])
    v = np.gradient(q, t, axis=0) + rng.normal(scale=0.01, size=q.shape)
    return SynergyCells().fit(q, v)


def test_q_p_along_against_and_outside(line_cells):
    along = np.array([[-0.8, 0.0], [0.8, 0.0]])
    assert hdrrt_ros.human_likeness(along, line_cells) > 0.95
    assert hdrrt_ros.human_likeness(along[::-1], line_cells) < 0.05
    outside = np.array([[5.0, 5.0], [6.0, 5.0]])
    assert hdrrt_ros.human_likeness(outside, line_cells) == 0.0
    report = evaluate_likeness(np.array([[-0.8, 0.0], [0.8, 0.0], [5.0, 5.0]]), line_cells)
    assert 0.0 < report.outside_fraction < 1.0
    assert report.segment_misalignment.shape == (2,)


def test_resampled_and_raw_agree_on_short_segments(line_cells):
    s = np.linspace(-0.8, 0.8, 400)
    path = np.column_stack([s, 0.03 * np.sin(4 * s)])
    raw = hdrrt_ros.human_likeness(path, line_cells, step=None)
    resampled = hdrrt_ros.human_likeness(path, line_cells)
    assert resampled == pytest.approx(raw, abs=1e-3)


def test_long_segment_is_scored_by_every_cell_it_crosses():
    """A ray-shaped motion: two cells; one straight segment crossing both."""
    q = np.vstack([np.column_stack([np.linspace(-2, 0, 300), np.zeros(300)]),
                   np.column_stack([np.linspace(0, 2, 300), np.linspace(0, 2, 300)])])
    v = np.gradient(q, axis=0) + np.random.default_rng(0).normal(scale=1e-3, size=q.shape)
    cells = SynergyCells().fit(q, v)
    assert cells.n_cells_ == 2
    path = np.array([[-1.5, 0.0], [1.5, 0.0]])
    raw = evaluate_likeness(path, cells, step=None)
    resampled = evaluate_likeness(path, cells)
    # raw Eq. (13) scores the whole segment in the first cell; resampling does not
    assert resampled.q_p < raw.q_p


def test_bad_paths_are_rejected(line_cells):
    with pytest.raises(InvalidProblemError, match='expected \\(n_waypoints >= 2, 2\\)'):
        hdrrt_ros.human_likeness(np.zeros((1, 2)), line_cells)
    with pytest.raises(InvalidProblemError, match='zero length'):
        hdrrt_ros.human_likeness(np.zeros((3, 2)), line_cells)
    with pytest.raises(InvalidProblemError, match='NaN'):
        hdrrt_ros.human_likeness(np.array([[0.0, 0.0], [np.nan, 1.0]]), line_cells)

"""The local likeness index Q_L (hdrrt_ros.core.likeness_model)."""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.core.errors import InvalidProblemError, NotFittedError
from hdrrt_ros.core.likeness_model import (default_model_path, evaluate_local_likeness,
                                           load_beside_cells,
                                           LocalLikenessModel, LocalLikenessParams,
                                           local_likeness, turning_angles)


def _circles(rng, n_trials=4, n=3):
    """Noisy counter-clockwise circles in the first two joints, 1 rad radius, 1 Hz."""
    out = []
    for _ in range(n_trials):
        t = np.arange(0.0, 3.0, 1 / 120)
        q = np.zeros((t.size, n))
        phase = rng.uniform(0, 2 * np.pi)
        q[:, 0] = np.cos(2 * np.pi * t + phase)
        q[:, 1] = np.sin(2 * np.pi * t + phase)
        q += 0.01 * rng.normal(size=q.shape)
        out.append((t, q))
    return out


@pytest.fixture
def model(rng):
    return LocalLikenessModel().fit(_circles(rng))


def _arc(reverse=False, radius=1.0, n=3):
    a = np.linspace(0.0, 2.0, 60)
    q = np.zeros((a.size, n))
    q[:, 0], q[:, 1] = radius * np.cos(a), radius * np.sin(a)
    return q[::-1] if reverse else q


def test_direction_and_place_matter(model):
    along = local_likeness(_arc(), model)
    assert 0.0 <= along <= 1.0
    # reversed: same place, opposite direction of the operator's motion
    assert local_likeness(_arc(reverse=True), model) < 0.2 * along
    # same direction, far from where the operator moves
    assert local_likeness(_arc(radius=3.0), model) < 0.2 * along
    # across the circle (radial): near the motion but orthogonal to it
    radial = np.column_stack([np.linspace(0.8, 1.2, 20), np.zeros(20), np.zeros(20)])
    assert local_likeness(radial, model) < 0.5 * along


def test_fitted_constants_and_notes(model):
    assert model.bandwidth_ > 0 and model.kappa_ > 1.0
    for sorted_ in (model.heldout_distance_, model.heldout_direction_,
                    model.heldout_statistic_):
        assert sorted_.shape == (model.points_.shape[0],) and np.all(np.diff(sorted_) >= 0)
    assert model.turning_.shape == (model.points_.shape[0], 1)
    assert 'leave-one-trajectory-out over 4' in model.fit_notes_
    assert np.allclose(np.linalg.norm(model.tangents_, axis=1), 1.0)
    # arc-length references: ≈ one per reference_step of path
    assert model.points_.shape[0] == pytest.approx(4 * 3 * 2 * np.pi / 0.05, rel=0.1)


def test_report_breakdown(model):
    path = _arc()
    r = evaluate_local_likeness(path, model)
    assert r.sample_score.shape == r.proximity.shape == r.direction.shape == r.turning.shape
    assert r.turning_angle.shape == (r.sample_score.size, 1)
    assert set(r.term_means) == {'proximity', 'direction', 'turning'}
    assert r.points.shape == (r.sample_score.size, 3)
    assert r.segment_score.shape == (path.shape[0] - 1,)
    assert np.all((r.sample_score >= 0) & (r.sample_score <= 1))
    w = np.linalg.norm(np.diff(path, axis=0), axis=1)
    assert np.sum(r.segment_score * w) / w.sum() == pytest.approx(r.q_l)
    assert np.all(r.expected_speed > 0)     # ≈ 2π rad/s on the circle
    assert np.median(r.expected_speed) == pytest.approx(2 * np.pi, rel=0.1)
    assert r.length == pytest.approx(2.0, rel=1e-3)
    # raw segments and a resampled path give close numbers on short segments
    assert local_likeness(path, model, step=None) == pytest.approx(r.q_l, abs=0.05)


def test_deterministic_and_chunking(rng):
    data = _circles(rng)
    a = LocalLikenessModel().fit(data)
    b = LocalLikenessModel(LocalLikenessParams(chunk=16)).fit(data)
    assert local_likeness(_arc(), a) == local_likeness(_arc(), b)


def test_save_load_round_trip(model, tmp_path):
    path = tmp_path / 'cells_likeness.npz'
    model.save(path)
    loaded = LocalLikenessModel.load(path)
    assert loaded.kappa_ == model.kappa_ and loaded.params == model.params
    assert local_likeness(_arc(), loaded) == local_likeness(_arc(), model)
    assert default_model_path('config/cells/free.npz').name == 'free_likeness.npz'


def test_load_refuses_other_files(model, tmp_path):
    bad = tmp_path / 'bad.npz'
    np.savez(bad, version=np.array(1))
    with pytest.raises(InvalidProblemError, match='not a local likeness model'):
        LocalLikenessModel.load(bad)
    np.savez(bad, version=np.array(1), kind=np.array('hdrrt_ros.local_likeness'))
    with pytest.raises(InvalidProblemError, match='format version 1'):
        LocalLikenessModel.load(bad)
    (tmp_path / 'junk.npz').write_bytes(b'junk')
    with pytest.raises(InvalidProblemError, match='not a readable'):
        LocalLikenessModel.load(tmp_path / 'junk.npz')


def test_errors(model, rng):
    with pytest.raises(NotFittedError):
        local_likeness(_arc(), LocalLikenessModel())
    with pytest.raises(InvalidProblemError, match='needs 2'):
        LocalLikenessModel().fit(_circles(rng, n_trials=1))
    with pytest.raises(InvalidProblemError, match='shape'):
        local_likeness(np.zeros((5, 2)), model)
    with pytest.raises(InvalidProblemError, match='zero length'):
        local_likeness(np.zeros((5, 3)), model)
    with pytest.raises(InvalidProblemError, match='NaN'):
        local_likeness(np.full((5, 3), np.nan), model)


def test_model_file_beside_the_cells(model, tmp_path):
    cells = tmp_path / 'free.npz'
    assert load_beside_cells(cells) is None           # no model file: Q_L is not computed
    model.save(tmp_path / 'free_likeness.npz')
    assert load_beside_cells(cells).kappa_ == model.kappa_


def test_turning_angles_known_answers():
    corner = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    # at the corner the two chords are orthogonal; far from it both lie on one leg
    theta = turning_angles(corner, np.array([0.5, 1.0, 1.5]), 0.2)
    assert theta[1] == pytest.approx(np.pi / 2)
    assert theta[0] == pytest.approx(0.0) and theta[2] == pytest.approx(0.0)
    back = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]])
    assert turning_angles(back, np.array([1.0]), 0.2)[0] == pytest.approx(np.pi)
    # shorter than 2ℓ: no angle at this scale
    assert np.all(np.isnan(turning_angles(corner, np.array([0.5]), 1.5)))
    # the ends use the nearest interior angle
    assert turning_angles(corner, np.array([0.0]), 1.0)[0] == pytest.approx(np.pi / 2)


def test_calibrated_on_unseen_operator_motion(rng):
    """Unseen operator motion scores about ½; straight or jagged motion in the same place low."""
    data = _circles(rng, n_trials=6)
    model = LocalLikenessModel().fit(data[:5])
    unseen = local_likeness(data[5][1], model)
    assert 0.3 < unseen < 0.7
    # a chord of the circle: where the operator moves, but straight
    chord = np.column_stack([np.linspace(-0.7, 0.7, 50), np.full(50, 0.7), np.zeros(50)])
    assert local_likeness(chord, model) < 0.5 * unseen
    # a random walk of 0.05 rad steps along the circle: jagged
    steps = rng.normal(size=(60, 3))
    walk = np.cumsum(0.05 * steps / np.linalg.norm(steps, axis=1, keepdims=True), axis=0)
    walk += data[5][1][0]
    assert local_likeness(walk, model) < 0.5 * unseen


def test_more_turning_scales(rng):
    model = LocalLikenessModel(LocalLikenessParams(turning_octaves=3)).fit(_circles(rng))
    assert model.turning_scales == pytest.approx((0.05, 0.1, 0.2))
    r = evaluate_local_likeness(_arc(), model)
    assert r.turning_angle.shape == (r.sample_score.size, 3)
    assert 0.0 < r.q_l <= 1.0

"""Zero-order synergies, B_k and the first-order cells (Sec. III-B of [1], Fig. 2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hdrrt_ros.core.errors import InvalidProblemError, NotFittedError
from hdrrt_ros.core.space import ConfigurationSpace
from hdrrt_ros.core.synergies import (CellParams, SynergyCells, ZeroOrderSynergies, box_scale,
                                      finite_difference_velocities)


def ray_motion(n=400):
    """Sample Fig. 2 (left): a ray bent by 60°, a bell-shaped speed on each leg."""
    s = np.linspace(0, 1, n // 2)
    speed = np.sin(np.pi * s) + 0.05
    arc = np.cumsum(speed) / speed.sum() * 2
    leg1 = np.column_stack([arc - 2, np.zeros_like(s)])
    leg2 = np.outer(arc, [np.cos(np.pi / 3), np.sin(np.pi / 3)])
    q = np.vstack([leg1, leg2])
    return q, finite_difference_velocities(q, np.arange(len(q)) * 0.01)


def ellipse_motion(n=400, a=2.0, b=1.0, noise=0.0):
    """Sample Fig. 2 (right): a clockwise ellipse."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    q = np.column_stack([a * np.cos(-t), b * np.sin(-t)])
    v = np.gradient(q, t, axis=0)
    return q, v + noise * np.random.default_rng(0).normal(size=v.shape)


def test_box_scale_values():
    assert box_scale(0.95, 2) == pytest.approx(2.236, abs=2e-3)
    assert box_scale(0.95, 12) == pytest.approx(2.86, abs=1e-2)


def test_pca_round_trip_and_k(rng):
    basis = np.linalg.qr(rng.normal(size=(5, 5)))[0]
    coeffs = rng.normal(size=(2000, 5)) * np.array([3.0, 1.0, 0.1, 0.05, 0.01])
    q = 0.5 + coeffs @ basis.T
    zo = ZeroOrderSynergies().fit(q)
    assert zo.n_components_ == 2                      # 9 + 1 of 9 + 1 + 0.0126: > 95 %
    np.testing.assert_allclose(zo.inverse_transform(zo.transform(q)), q, atol=1e-10)
    assert abs(zo.axes_[:, 0] @ basis[:, 0]) == pytest.approx(1.0, abs=1e-3)
    assert np.all(np.diff(zo.variances_) <= 0)
    # deterministic signs: the largest entry of each axis is positive
    assert np.all(zo.axes_[np.argmax(np.abs(zo.axes_), axis=0), range(5)] > 0)
    assert 0.9 < np.mean(zo.in_box(q)) < 1.0
    cs = ConfigurationSpace([-10] * 5, [10] * 5)
    space = zo.subspace(cs)
    assert space.dim == 2 and space.name == 'B_2'
    x = space.sample_uniform(rng, 10)
    np.testing.assert_allclose(space.project(space.lift(x)), x, atol=1e-12)


def test_ray_gives_two_cells_and_ellipse_about_eight():
    assert SynergyCells().fit(*ray_motion()).n_cells_ == 2
    assert SynergyCells().fit(*ellipse_motion()).n_cells_ == 8
    for kwargs in (dict(n=2000), dict(a=1.5), dict(a=3.0), dict(noise=0.05)):
        assert 7 <= SynergyCells().fit(*ellipse_motion(**kwargs)).n_cells_ <= 10


def test_cells_of_the_ellipse_follow_the_motion():
    cells = SynergyCells().fit(*ellipse_motion())
    # clockwise: at the top (0, 1) the motion goes +x, at the bottom −x
    top, bottom = cells.basis(np.array([0.1, 1.0])), cells.basis(np.array([-0.1, -1.0]))
    assert top.mean[0] > 0 > bottom.mean[0]
    assert cells.basis(np.array([40.0, 0.0])) is None
    assert cells.locate(np.array([[40.0, 0.0], [0.1, 1.0]]))[0] == -1


def test_save_and_load_round_trip(tmp_path, monkeypatch):
    cells = SynergyCells().fit(*ellipse_motion())
    cells.save(tmp_path / 'cells.npz')
    loaded = SynergyCells.load(tmp_path / 'cells.npz')
    q = np.random.default_rng(1).uniform(-3, 3, (200, 2))
    np.testing.assert_array_equal(loaded.locate(q), cells.locate(q))
    assert loaded.params == cells.params
    (tmp_path / 'truncated.npz').write_bytes((tmp_path / 'cells.npz').read_bytes()[:200])
    with pytest.raises(InvalidProblemError, match='truncated.npz'):
        SynergyCells.load(tmp_path / 'truncated.npz')
    import zipfile
    from hdrrt_ros.core import synergies
    monkeypatch.setattr(synergies, 'MAX_CELLS_FILE_BYTES', 1024 * 1024)
    with zipfile.ZipFile(tmp_path / 'bomb.npz', 'w', zipfile.ZIP_DEFLATED) as bomb:
        bomb.writestr('axes.npy', b'\0' * (5 * 1024 * 1024))    # 5 MB of zeros in ~5 kB
    with pytest.raises(InvalidProblemError, match='bomb.npz: its arrays unpack to'):
        SynergyCells.load(tmp_path / 'bomb.npz')
    (tmp_path / 'bad.npz').write_bytes(b'not a zip')
    with pytest.raises(InvalidProblemError, match='bad.npz'):
        SynergyCells.load(tmp_path / 'bad.npz')
    with np.load(tmp_path / 'cells.npz') as data:
        arrays = {k: data[k] for k in data.files}
    np.savez(tmp_path / 'v2.npz', **{**arrays, 'version': np.array(2)})
    with pytest.raises(InvalidProblemError, match=r'v2.npz: cells file format version 2'):
        SynergyCells.load(tmp_path / 'v2.npz')


SHIPPED_CELLS = Path(__file__).resolve().parents[2] / 'config' / 'cells' / 'free_movements.npz'


def test_shipped_cells_load_and_score_the_demonstrations():
    cells = SynergyCells.load(SHIPPED_CELLS)
    assert len(cells.cells_) == 87 and cells.zero_order_.axes_.shape == (12, 12)
    assert cells.params == CellParams()          # made with the defaults, unchanged
    from hdrrt_ros.core.likeness import human_likeness
    from hdrrt_ros.io.demonstrations import load_trial
    trial = load_trial(SHIPPED_CELLS.parents[2] / 'bags' / 'demonstrations' / '62_04_approach')
    assert 0.0 <= human_likeness(trial.q, cells) <= 1.0


def test_velocities_are_exact_for_quadratics():
    t = np.sort(np.random.default_rng(2).uniform(0, 1, 50))
    q = np.column_stack([t ** 2, 3 * t])
    v = finite_difference_velocities(q, t)
    np.testing.assert_allclose(v[1:-1, 0], 2 * t[1:-1], atol=1e-9)
    np.testing.assert_allclose(v[:, 1], 3.0, atol=1e-9)
    with pytest.raises(InvalidProblemError, match='strictly increasing'):
        finite_difference_velocities(q, t[::-1])


def test_errors():
    with pytest.raises(NotFittedError):
        SynergyCells().locate(np.zeros((1, 2)))
    with pytest.raises(InvalidProblemError, match='moving samples'):
        SynergyCells().fit(np.zeros((5, 2)) + np.arange(5)[:, None], np.ones((5, 2)))
    with pytest.raises(InvalidProblemError, match='velocities has shape'):
        SynergyCells().fit(np.zeros((50, 2)), np.zeros((50, 3)))

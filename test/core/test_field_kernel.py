"""The compiled point–polyline kernel of the field (d(q, P_i) of Eq. 4 of [1]) against numpy.

``Polylines`` evaluates the same expression in ``hdrrt_ros.core._polyline``
and in numpy; the two differ only in the summation order of two dot products
(numpy's is the BLAS's). Bounds asserted here, for configurations with
|q| ≲ 10 rad: squared distances within 1e-12 absolute, distances above
0.1 rad within 1e-12 relative, closest points within 1e-12 away from the
polylines (within 1e-6 on them, where d ~ 1e-8 is rounding); the kernel with
and without its pruning bit for bit.
"""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.core import field as field_module
from hdrrt_ros.core.errors import InvalidProblemError
from hdrrt_ros.core.field import Polylines, PotentialField, PotentialFieldParams, simplify_polyline
from hdrrt_ros.core.scene import SceneGradient, SceneQuery


@pytest.fixture(scope='module')
def shipped():
    """Load the planner's demonstration polylines (bags/demonstrations, the task's tolerance)."""
    from hdrrt_ros.pipeline.planning import PlanningConfig, PlanningPipeline, TASK_FIELD

    pipeline = PlanningPipeline(PlanningConfig())
    q_start, q_goal = pipeline.default_query()
    paths = [simplify_polyline(p, TASK_FIELD.path_tolerance) for p in pipeline.demonstrations]
    return paths, q_start, q_goal, pipeline.demonstrations


def _random_polylines(rng, n, n_paths=3):
    """Random walks in n dimensions with repeated samples (zero-length segments) and a point."""
    paths = []
    for i in range(n_paths):
        p = np.cumsum(rng.normal(size=(int(rng.integers(2, 60)), n)) * 0.2, axis=0)
        repeat = rng.integers(0, len(p), 3)
        p = np.insert(p, repeat, p[repeat], axis=0)                    # degenerate segments
        paths.append(p)
    paths.append(rng.normal(size=(1, n)))                               # a single-sample path
    return paths


def _on_segments(rng, paths, m):
    """Points on the segments of the paths (t uniform in [0, 1], endpoints included)."""
    segs = [(p[j], p[j + 1]) for p in paths for j in range(len(p) - 1)]
    pick = rng.integers(0, len(segs), m)
    t = rng.uniform(0.0, 1.0, m)
    t[:m // 5] = 0.0
    t[m // 5:2 * m // 5] = 1.0
    return np.array([a + ti * (b - a) for (a, b), ti in zip((segs[i] for i in pick), t)])


def _compare(kernel, numpy_, q):
    """Assert the kernel's distances and closest points against numpy's; return d²'s max gap."""
    d_k, c_k = kernel.distances(q, return_closest=True)
    d_n, c_n = numpy_.distances(q, return_closest=True)
    assert d_k.shape == d_n.shape and c_k.shape == c_n.shape
    gap = float(np.max(np.abs(d_k ** 2 - d_n ** 2), initial=0.0))
    assert gap <= 1e-12
    far = d_n > 0.1
    np.testing.assert_allclose(d_k[far], d_n[far], rtol=1e-12, atol=0)
    on = (d_n <= 1e-6)[:, :, None]
    np.testing.assert_allclose(np.where(on, 0.0, c_k - c_n), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.where(on, c_k - c_n, 0.0), 0.0, atol=1e-6)
    # the closest point is at the distance
    np.testing.assert_allclose(np.linalg.norm(q[:, None, :] - c_k, axis=2), d_k,
                               rtol=1e-9, atol=1e-6)
    np.testing.assert_array_equal(kernel.distances_by_path(q), d_k.T)
    return gap


def test_kernel_is_built():
    # make build compiles hdrrt_ros/core/_polyline.c (setup.py ext_modules)
    assert field_module.kernel_available()
    assert Polylines([np.zeros((2, 3))]).backend == 'kernel'
    assert Polylines([np.zeros((2, 3))], kernel=False).backend == 'numpy'


def test_kernel_matches_numpy_on_the_shipped_demonstrations(shipped):
    paths, q_start, q_goal, _ = shipped
    kernel, numpy_ = Polylines(paths), Polylines(paths, kernel=False)
    unpruned = Polylines(paths, prune=False)
    assert kernel.seg_a.shape[0] > 300
    rng = np.random.default_rng(0)
    gaps, equal, total = [], 0, 0
    for m in [1, 2, 3, 8, 11, 46, 66, 200, 1000]:
        # around the start→goal segment (where the planner samples) and on the polylines
        near = q_start + rng.uniform(0, 1, (m, 1)) * (q_goal - q_start) \
            + rng.normal(0.0, 0.5, (m, q_start.size))
        for q in (near, _on_segments(rng, paths, m)):
            gaps.append(_compare(kernel, numpy_, q))
            d_k, c_k = kernel.distances(q, return_closest=True)
            d_u, c_u = unpruned.distances(q, return_closest=True)
            np.testing.assert_array_equal(d_k, d_u)
            np.testing.assert_array_equal(c_k, c_u)
            equal += int(np.sum(d_k == numpy_.distances(q)))
            total += d_k.size
    assert max(gaps) <= 1e-12 and equal > 0


@pytest.mark.parametrize('n', [1, 2, 3, 7, 12, 14])
def test_kernel_matches_numpy_on_random_polylines(n):
    rng = np.random.default_rng(100 + n)
    for _ in range(4):
        paths = _random_polylines(rng, n)
        kernel, numpy_ = Polylines(paths), Polylines(paths, kernel=False)
        unpruned = Polylines(paths, prune=False)
        for m in rng.integers(1, 1001, 3):
            q = np.vstack([rng.normal(size=(m, n)) * 2.0, _on_segments(rng, paths, m)])
            _compare(kernel, numpy_, q)
            np.testing.assert_array_equal(kernel.distances(q), unpruned.distances(q))


def test_a_row_is_the_same_alone_and_in_any_batch(shipped):
    # numpy's BLAS sums one configuration (gemv) otherwise than a batch (gemm); the
    # kernel sums every row alike
    paths, q_start, q_goal, _ = shipped
    kernel = Polylines(paths)
    rng = np.random.default_rng(5)
    q = q_start + rng.normal(0.0, 0.5, (200, q_start.size))
    d, c = kernel.distances(q, return_closest=True)
    for i in range(0, 200, 7):
        d_i, c_i = kernel.distances(q[i:i + 1], return_closest=True)
        np.testing.assert_array_equal(d_i[0], d[i])
        np.testing.assert_array_equal(c_i[0], c[i])
    np.testing.assert_array_equal(kernel.distances(q[50:120]), d[50:120])


def test_portable_and_simd_variants_agree_bit_for_bit(shipped):
    from hdrrt_ros.core import _polyline

    paths, q_start, _, _ = shipped
    kernel = Polylines(paths)
    rng = np.random.default_rng(6)
    q = np.vstack([q_start + rng.normal(0.0, 0.5, (300, q_start.size)),
                   _on_segments(rng, paths, 100)])
    simd = _polyline.use_simd(True)
    assert simd == (_polyline.SIMD != 'none')
    try:
        fast = kernel.distances(q, return_closest=True)
        assert not _polyline.use_simd(False)
        portable = kernel.distances(q, return_closest=True)
    finally:
        _polyline.use_simd(True)
    np.testing.assert_array_equal(fast[0], portable[0])
    np.testing.assert_array_equal(fast[1], portable[1])


def test_degenerate_polylines_and_batches():
    # a path of one repeated sample (every segment of zero length), a point, no rows
    rng = np.random.default_rng(7)
    paths = [np.zeros((5, 4)), np.ones((1, 4)), np.array([[0.0, 0, 0, 0], [1.0, 0, 0, 0]])]
    kernel, numpy_ = Polylines(paths), Polylines(paths, kernel=False)
    q = rng.normal(size=(30, 4))
    _compare(kernel, numpy_, q)
    np.testing.assert_allclose(kernel.distances(q)[:, 0], np.linalg.norm(q, axis=1),
                               rtol=1e-12)
    assert kernel.distances(np.zeros((0, 4))).shape == (0, 3)
    d, c = kernel.distances(np.zeros((0, 4)), return_closest=True)
    assert d.shape == (0, 3) and c.shape == (0, 3, 4)
    # a non-contiguous batch is copied, not misread
    wide = rng.normal(size=(20, 8))
    np.testing.assert_array_equal(kernel.distances(wide[:, ::2]),
                                  kernel.distances(np.ascontiguousarray(wide[:, ::2])))


def test_non_finite_configurations_fall_back_to_numpy():
    paths = [np.array([[0.0, 0.0], [1.0, 0.0]])]
    kernel, numpy_ = Polylines(paths), Polylines(paths, kernel=False)
    q = np.array([[0.5, 1.0], [np.nan, 0.0], [np.inf, 0.0]])
    with np.errstate(invalid='ignore'):
        np.testing.assert_array_equal(kernel.distances(q), numpy_.distances(q))
        np.testing.assert_array_equal(kernel.distances(q, return_closest=True)[1],
                                      numpy_.distances(q, return_closest=True)[1])
    assert np.isnan(kernel.distances(q[1:2])).all()


def test_kernel_is_refused_when_asked_for_and_unavailable(monkeypatch):
    monkeypatch.setattr(field_module, '_polyline', None)
    monkeypatch.setattr(field_module, '_KERNEL_IMPORT_ERROR', ImportError('not built'),
                        raising=False)
    paths = [np.zeros((3, 2))]
    assert Polylines(paths).backend == 'numpy'
    with pytest.raises(InvalidProblemError, match='does not import .*not built.*make build'):
        Polylines(paths, kernel=True)


class _NoScene:
    """A scene without repulsive terms: V and ∇V are the goal and path terms alone."""

    n_arms, n_obstacles, has_arm_pair = 1, 0, False

    def __init__(self, n):
        self.n_joints = n

    def query(self, q):
        return SceneQuery(np.ones(len(q), bool), None, np.zeros((len(q), 1, 0)))

    def gradient(self, q):
        return SceneGradient(None, np.zeros((1, 0, self.n_joints)))


def test_field_values_and_gradients_with_and_without_the_kernel(shipped, conceptual):
    _, q_start, q_goal, demos = shipped
    rng = np.random.default_rng(3)
    params = PotentialFieldParams(path_tolerance=0.005, path_strength=1.0)
    cases = [(demos, q_goal, _NoScene(q_goal.size), params,
              q_start + rng.uniform(0, 1, (300, 1)) * (q_goal - q_start)
              + rng.normal(0.0, 0.5, (300, q_goal.size))),
             (conceptual.demonstrations, conceptual.q_goal, conceptual.scene,
              conceptual.field_params, rng.uniform(-3.0, 3.0, (300, 2)))]
    for demonstrations, goal, scene, p, q in cases:
        with_kernel = PotentialField(demonstrations, goal, scene, p, polyline_kernel=True)
        without = PotentialField(demonstrations, goal, scene, p, polyline_kernel=False)
        assert (with_kernel.polyline_backend, without.polyline_backend) == ('kernel', 'numpy')
        v_k, v_n = with_kernel.value(q), without.value(q)
        np.testing.assert_allclose(v_k, v_n, rtol=1e-12, atol=0)
        free = with_kernel.evaluate(q).valid
        g_k, g_n = with_kernel.gradients(q[free]), without.gradients(q[free])
        scale = np.maximum(np.linalg.norm(g_n, axis=1), 1e-300)
        assert np.max(np.linalg.norm(g_k - g_n, axis=1) / scale) <= 1e-12
        for x in q[free][:5]:                                       # one row at a time
            np.testing.assert_allclose(with_kernel.gradient(x), without.gradient(x),
                                       rtol=1e-12, atol=1e-15)

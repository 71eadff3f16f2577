"""Shared fixtures: the shipped conceptual scenario and a small planar problem."""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.scenarios import load_conceptual


@pytest.fixture(scope='session')
def conceptual():
    """Load the frozen conceptual example of config/conceptual_example.yaml."""
    return load_conceptual()


@pytest.fixture()
def rng():
    """Return an explicit, seeded random generator."""
    return np.random.default_rng(12345)


def free_samples(scene, rng, n, low=-3.0, high=3.0):
    """Draw N collision-free configurations of a planar scene."""
    out = []
    while len(out) < n:
        q = rng.uniform(low, high, (4 * n, scene.n_joints))
        out.extend(q[scene.query(q).valid])
    return np.asarray(out[:n])


def densely_valid(path, cost, step=0.01):
    """Re-check a path densely, never trusting the planner."""
    pts = [path[:1]]
    for a, b in zip(path[:-1], path[1:]):
        k = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        pts.append(a + np.outer(np.arange(1, k + 1) / k, b - a))
    return bool(np.all(cost.states_valid(np.vstack(pts))))

"""Shared fixtures and the one skip rule for tests that need the interface package.

``hdrrt_interfaces`` (msg/srv/action) exists only in the colcon install space.
A test module that imports it is collected only where it is importable: run
outside colcon without the install space on the path (plain pytest from the
source tree), such a module is reported as skipped with the reason below;
under ``colcon test`` (``COLCON`` in the environment) a failing import is a
failure, never a skip.
"""

from __future__ import annotations

import os
import re

import numpy as np
import pytest

from hdrrt_ros.scenarios import load_conceptual

_IMPORTS_INTERFACES = re.compile(r'^\s*(from|import)\s+hdrrt_interfaces\b', re.M)


def _interfaces_error() -> str | None:
    """Return why hdrrt_interfaces cannot be imported, or None if it can."""
    try:
        import hdrrt_interfaces.action  # noqa: F401
        import hdrrt_interfaces.msg  # noqa: F401
        import hdrrt_interfaces.srv  # noqa: F401
    except ImportError as exc:
        return str(exc)
    return None


_INTERFACES_ERROR = None if 'COLCON' in os.environ else _interfaces_error()


class _NeedsInterfaces(pytest.Module):
    """A test module that imports hdrrt_interfaces where it cannot be imported."""

    def collect(self):
        pytest.skip(f'hdrrt_interfaces is not importable ({_INTERFACES_ERROR}): it is built '
                    'into the colcon install space; run these tests with `make test` (colcon '
                    'test) or after `. install/setup.bash`')


def pytest_pycollect_makemodule(module_path, parent):
    """Skip, as one module, every test module that imports the missing interfaces."""
    if _INTERFACES_ERROR is not None and _IMPORTS_INTERFACES.search(module_path.read_text()):
        return _NeedsInterfaces.from_parent(parent, path=module_path)
    return None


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

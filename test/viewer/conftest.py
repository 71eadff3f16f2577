"""Fixtures of the viewer tests: a headless Chromium, the assets, planned trajectories.

The browser tests need Debian's ``chromium`` (or ``HDRRT_CHROMIUM``). Without
it they skip and say so; with ``HDRRT_REQUIRE_BROWSER=1`` (set by
``.ci/run``) a missing browser fails them instead.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from hdrrt_ros.viewer.headless import HeadlessBrowser, find_chromium
from hdrrt_ros.viewer.motions import load_bag_motion
from hdrrt_ros.viewer.session import load_assets

REPO = Path(__file__).resolve().parents[2]
DEMONSTRATIONS = REPO / 'bags' / 'demonstrations'


def _domain_id() -> int:
    return 1 + os.getpid() % 100


os.environ['ROS_DOMAIN_ID'] = str(_domain_id())


@pytest.fixture(scope='session')
def assets():
    """Robot, task scene and scorer, loaded once."""
    return load_assets()


@pytest.fixture(scope='session')
def browser():
    """Start a headless Chromium, or skip (fail under HDRRT_REQUIRE_BROWSER=1)."""
    exe = find_chromium()
    if exe is None:
        why = ('no Chromium: the browser tests need it (Debian: apt-get install chromium, '
               'or set HDRRT_CHROMIUM)')
        if os.environ.get('HDRRT_REQUIRE_BROWSER') == '1':
            pytest.fail(f'{why}; HDRRT_REQUIRE_BROWSER=1 makes this a failure')
        pytest.skip(why)
    with HeadlessBrowser(exe, width=960, height=640) as b:
        yield b


def write_planned(path: Path, *cases: tuple[str, np.ndarray, np.ndarray]) -> Path:
    """Write a ``trajectories.npz`` as ``dual_arm_demo`` does, from (label, times, positions)."""
    names = load_bag_motion(DEMONSTRATIONS / '62_04_approach').joint_names
    arrays = {}
    for i, (_, times, positions) in enumerate(cases):
        arrays.update({f'case{i}_times': times, f'case{i}_positions': positions,
                       f'case{i}_velocities': np.gradient(positions, times, axis=0),
                       f'case{i}_q_p': np.array([np.nan, np.nan])})
    np.savez(path, joint_names=np.array(names), labels=np.array([c[0] for c in cases]),
             **arrays)
    return path


@pytest.fixture(scope='session')
def planned_npz(tmp_path_factory):
    """Two planned-looking trajectories (start -> goal of two demonstrations, 2 s and 3 s)."""
    out = tmp_path_factory.mktemp('planned') / 'trajectories.npz'
    cases = []
    for label, trial, duration in (('plan in C', '62_04_approach', 2.0),
                                   ('plan in B_k', '62_05_approach', 3.0)):
        m = load_bag_motion(DEMONSTRATIONS / trial)
        idx = np.linspace(0, len(m.times_s) - 1, 40).round().astype(int)
        cases.append((label, np.linspace(0.0, duration, len(idx)), m.positions[idx]))
    return write_planned(out, *cases)


@pytest.fixture()
def ros_context():
    """Provide an initialised rclpy context, shut down after the test."""
    import rclpy
    context = rclpy.Context()
    rclpy.init(context=context)
    yield context
    rclpy.shutdown(context=context)

"""The dual-arm demo end to end: planner and evaluator processes, a client, checked results.

The demo tool starts both nodes, plans the assembly task in C and in B_k and
lets the evaluator score the trajectories. This test runs it with the OMPL
RRTConnect baseline (fast and robust) and checks what came back independently
of the nodes' code: the trajectory starts at the task's start and ends at its
goal, stays within the joint limits, is collision-free when sampled densely
with the collision model, has strictly increasing times, and its Q_P (from
``~/evaluate`` and from ``~/human_likeness``) equals the library's
``evaluate_likeness`` of the geometric path.
"""

from __future__ import annotations

import os
from pathlib import Path
import subprocess
import sys

import numpy as np

import hdrrt_interfaces  # noqa: F401

from hdrrt_ros.robot.scene import load_assembly_task
from hdrrt_ros.core.likeness import evaluate_likeness
from hdrrt_ros.io.resources import find_share_file
from hdrrt_ros.core.synergies import SynergyCells

REPO = Path(__file__).resolve().parents[2]


def _dense(path: np.ndarray, step: float = 0.01) -> np.ndarray:
    pieces = [path[:1]]
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        pieces.append(a + np.linspace(0.0, 1.0, n + 1)[1:, None] * (b - a))
    return np.vstack(pieces)


def test_demo_plans_and_scores_the_assembly_task(tmp_path):
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    out = tmp_path / 'demo'
    run = subprocess.run([sys.executable, '-m', 'hdrrt_ros.tools.dual_arm_demo',
                          '--planner', 'RRTConnect', '--c-budget', '10', '--bk-budget', '10',
                          '--out', str(out)],
                         env=env, cwd=str(REPO), capture_output=True, text=True, timeout=180)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    assert 'nodes stopped (exit codes: planner 0, evaluator 0)' in run.stdout
    for name in ('demo.md', 'assembly_snapshots.png', 'assembly_trajectories.png',
                 'demonstration_snapshots.png', 'viewer.html'):
        assert (out / name).stat().st_size > 0, name
    task = load_assembly_task()
    scene, robot = task.scene, task.scene.robot
    cells = SynergyCells.load(find_share_file('config/cells/free_movements.npz'))
    data = np.load(out / 'trajectories.npz')
    assert list(data['joint_names']) == list(robot.joint_names)
    assert len(data['labels']) == 2
    for i in range(2):
        times, q = data[f'case{i}_times'], data[f'case{i}_positions']
        assert times[0] == 0.0 and np.all(np.diff(times) > 0.0)
        np.testing.assert_allclose(q[0], task.q_start, atol=1e-6)
        np.testing.assert_allclose(q[-1], task.q_goal, atol=1e-6)
        np.testing.assert_allclose(data[f'case{i}_velocities'][[0, -1]], 0.0, atol=1e-9)
        cs = robot.configuration_space()
        assert np.all(cs.contains(q))
        assert np.all(scene.query(_dense(q)).valid)
        q_p = evaluate_likeness(q, cells).q_p
        assert 0.0 <= q_p <= 1.0
        np.testing.assert_allclose(data[f'case{i}_q_p'], q_p, atol=1e-9)
    # the 3D viewer file: both planned paths, drawn and moved by the slider in a real browser
    viewer = out / 'viewer.html'
    assert f'3D viewer: {viewer}' in run.stdout
    _check_viewer_file(viewer, out / 'trajectories.npz')


def _check_viewer_file(viewer: Path, trajectories: Path) -> None:
    from hdrrt_ros.viewer.headless import check_robots_move, find_chromium, HeadlessBrowser
    from hdrrt_ros.viewer.session import robot_boxes
    assert viewer.stat().st_size > 100_000
    exe = find_chromium()
    if exe is None:
        assert os.environ.get('HDRRT_REQUIRE_BROWSER') != '1', \
            'no Chromium, and HDRRT_REQUIRE_BROWSER=1 requires the browser check'
        print(f'no Chromium: {viewer} not checked in a browser (apt-get install chromium)')
        return
    boxes = robot_boxes([trajectories])
    assert list(boxes(640, 480)) == ['RRTConnect in C', 'RRTConnect in B_k']
    with HeadlessBrowser(exe, width=960, height=640) as browser:
        page = browser.open(viewer.resolve().as_uri())
        failed = check_robots_move(page, boxes)
        assert not failed, failed
        assert page.errors == [], page.errors

"""The viewer in a real headless Chromium: it renders the robots, the slider moves them, no errors.

Checked as a user's browser shows it: the page of ``hdrrt_view`` serving a
shipped demonstration and planned trajectories, and the self-contained file
``dual_arm_demo`` writes (``viewer.html``). For each robot, its screen box
(the initial camera's projection of its links over the whole motion) must
hold coloured (not white or grey-grid) pixels, and two screenshots at two
slider positions must differ there. The JavaScript console must stay free of
errors.
"""

from __future__ import annotations

import os
from pathlib import Path
import re
import subprocess
import sys
import time

from hdrrt_ros.viewer.headless import check_robots_move
from hdrrt_ros.viewer.session import robot_boxes, write_viewer_html

REPO = Path(__file__).resolve().parents[2]
DEMO = REPO / 'bags' / 'demonstrations' / '62_04_approach'


def _serve(args: list[str]) -> tuple[subprocess.Popen, str]:
    """Start ``hdrrt_view`` on a free port; return the process and the page's address."""
    proc = subprocess.Popen([sys.executable, '-m', 'hdrrt_ros.tools.view', *args, '--port', '0'],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            cwd=str(REPO), env=dict(os.environ))
    lines = []
    deadline = time.monotonic() + 90.0
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line)
        m = re.search(r'serving (http://127\.0\.0\.1:\d+)', line)
        if m:
            return proc, m.group(1)
    proc.kill()
    raise AssertionError('hdrrt_view did not serve: ' + ''.join(lines))


def _stop(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(15)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def test_served_page_of_a_demonstration_and_planned_paths(browser, assets, planned_npz, tmp_path):
    sources = [str(DEMO), str(planned_npz)]
    proc, url = _serve(sources)
    try:
        page = browser.open(url)
        failed = check_robots_move(page, robot_boxes(sources, assets=assets), save_to=tmp_path)
        assert not failed, failed
        assert page.errors == [], page.errors
    finally:
        _stop(proc)


def test_the_demo_viewer_file_shows_both_planned_paths(browser, assets, planned_npz, tmp_path):
    # the file dual_arm_demo writes next to its trajectories.npz, by the same call
    html = write_viewer_html(tmp_path / 'viewer.html', [planned_npz], assets=assets)
    page = browser.open(html.resolve().as_uri())
    assert page.evaluate('window.__VISER_EMBED_DATA__ !== undefined')    # no server
    boxes = robot_boxes([planned_npz], assets=assets)
    seen = boxes(640, 480)
    assert list(seen) == ['plan in C', 'plan in B_k']
    (a0, _, a1, _), (b0, _, b1, _) = seen.values()
    assert a1 <= b0 or b1 <= a0, seen                      # two robots, side by side
    failed = check_robots_move(page, boxes)
    assert not failed, failed
    assert page.errors == [], page.errors

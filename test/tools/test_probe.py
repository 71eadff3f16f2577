"""hdrrt_probe against a planner it starts: every request of the bursts gets an answer.

The probe runs in a child process (its own ROS context and this test's
ROS_DOMAIN_ID); the test asserts its exit code (every request answered with
an expected code) and the answer counts it prints, never its times.
"""

from __future__ import annotations

import os
from pathlib import Path
import re
import subprocess
import sys

from hdrrt_interfaces.srv import PlanPath  # noqa: F401 - skip rule of test/conftest.py

REPO = Path(__file__).resolve().parents[2]


def test_bursts_and_oversize_requests_are_all_answered_with_their_codes():
    env = dict(os.environ)
    env['ROS_DOMAIN_ID'] = str(1 + os.getpid() % 100)
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    run = subprocess.run([sys.executable, '-m', 'hdrrt_ros.tools.probe', '--start', '--quick'],
                         cwd=REPO, env=env, capture_output=True, text=True, timeout=900)
    out = run.stdout + run.stderr
    assert run.returncode == 0, out
    bursts = re.findall(r'^burst (\S+) (\d+)x(\d+): (\d+)/(\d+) answered', out, re.M)
    assert {(b[0], b[1], b[2]) for b in bursts} == {
        ('~/plan', '1', '40'), ('~/plan', '4', '5'), ('~/plan', '4', '20'),
        ('~/plan_path', '1', '40')}, out
    for _, n_clients, per_client, answered, sent in bursts:
        assert int(answered) == int(sent) == int(n_clients) * int(per_client), out
    assert re.search(r"^80000 joint names, one request at a time: codes \['-17'\], ", out,
                     re.M), out
    # the planner logs each answer's time since the request arrived (when its executor
    # began to take it) and since the client sent it: the probe finds them for every phase
    assert len(re.findall(r'^  in the node, from arrival to answer: refusals n=[1-9]', out,
                          re.M)) == 3, out
    assert re.search(r'^  from the client.s write \(the middleware.s timestamp\) to answer: '
                     r'n=3:', out, re.M), out
    assert re.search(r'^velocity scaling 1e-6: code (1|-2), ', out, re.M), out

"""Evaluator probe: bursts and oversize inputs against a running evaluator, with the figures.

Starts ``python -m hdrrt_ros.nodes.evaluator_node`` with ``config/evaluator.yaml``
(or probes a running one with ``--running``) and measures, from this process:

* bursts of ``~/evaluate`` requests sent at once (1 x 40, 4 x 5, 4 x 20, half of
  them refusals): how many are answered, and the p99 round trip of the
  refusals;
* an 80k-name trajectory, and a 2-point path of Δ = 1e6 rad: the code and the
  round trip of each answer, and the evaluator's RSS (with its scoring
  process, ``/proc``) just before and after each;
* the evaluator's RSS after a first scored request and at the end.

The figures are printed; they are measurements of this machine, not
assertions (the tests assert answers and codes only). Usage::

    python -m hdrrt_ros.tools.evaluator_probe
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import subprocess
import sys
import threading
import time
from typing import Sequence

import numpy as np

__all__ = ['main']

REPO = Path(__file__).resolve().parents[2]


def main(argv: Sequence[str] | None = None) -> int:
    """Run the probe; return the exit code (0, or 1 when a request went unanswered)."""
    ap = argparse.ArgumentParser(prog='evaluator_probe', description=__doc__.split('\n\n')[0])
    ap.add_argument('--running', action='store_true',
                    help='probe the evaluator already running (no RSS figures)')
    ap.add_argument('--timeout', type=float, default=120.0, help='wait per answer [s]')
    ap.add_argument('--client-depth', type=int, default=1000,
                    help='response queue depth of the probe\'s clients (default 1000)')
    args = ap.parse_args(argv)

    import rclpy
    from builtin_interfaces.msg import Time
    from hdrrt_interfaces.srv import EvaluatePath
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
    from trajectory_msgs.msg import JointTrajectory

    from ..nodes.messages import trajectory_to_msg
    from ..pipeline.evaluation import DEFAULT_JOINT_NAMES
    from .soak import tree_rss_mb

    proc = None
    if not args.running:
        env = dict(os.environ)
        env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
        proc = subprocess.Popen([sys.executable, '-m', 'hdrrt_ros.nodes.evaluator_node',
                                 '--ros-args', '--params-file',
                                 str(REPO / 'config' / 'evaluator.yaml')],
                                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rclpy.init()
    rng = np.random.default_rng(1)
    q = np.cumsum(rng.normal(0.0, 0.01, (200, 12)), axis=0)
    good = trajectory_to_msg(DEFAULT_JOINT_NAMES, 0.01 * np.arange(200), q, stamp=Time(sec=1))
    refused = JointTrajectory(joint_names=list(DEFAULT_JOINT_NAMES))        # no points
    names = JointTrajectory(joint_names=[f'j{i}' for i in range(80_000)])
    far = trajectory_to_msg(DEFAULT_JOINT_NAMES, [0.0, 1.0],
                            np.vstack([np.zeros(12), np.r_[1e6, np.zeros(11)]]))
    nodes = [rclpy.create_node(f'evaluator_probe_{k}') for k in range(4)]
    # the clients' response queues hold a whole burst (rclpy's default keeps 10)
    qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=args.client_depth,
                     reliability=ReliabilityPolicy.RELIABLE)
    clients = [n.create_client(EvaluatePath, '/evaluator/evaluate', qos_profile=qos)
               for n in nodes]
    executors = []
    for n in nodes:
        e = SingleThreadedExecutor()
        e.add_node(n)
        executors.append(e)
    lost = 0
    try:
        deadline = time.monotonic() + args.timeout
        while not all(c.service_is_ready() for c in clients):
            if time.monotonic() > deadline:
                print('evaluator_probe: the evaluator did not come up', file=sys.stderr)
                return 1
            executors[0].spin_once(timeout_sec=0.05)

        def call(k: int, msgs: list) -> list[tuple[int, float]]:
            sent = [(time.monotonic(), clients[k].call_async(EvaluatePath.Request(trajectory=m)))
                    for m in msgs]
            done: dict[int, float] = {}
            end = time.monotonic() + args.timeout
            while len(done) < len(sent) and time.monotonic() < end:
                executors[k].spin_once(timeout_sec=0.01)
                for i, (_, f) in enumerate(sent):
                    if i not in done and f.done():
                        done[i] = time.monotonic()
            return [(f.result().error_code.val if f.done() else 0, done[i] - t0 if i in done
                     else float('nan')) for i, (t0, f) in enumerate(sent)]

        # a first scored request: the scoring process is up before memory is measured
        (warm_code, _), = call(0, [good])
        rss0 = tree_rss_mb(proc.pid) if proc else float('nan')
        print(f'first request: code {warm_code}; evaluator RSS {rss0:.1f} MB', flush=True)
        for clients_n, size in ((1, 40), (4, 5), (4, 20)):
            out: list[list] = [[] for _ in range(clients_n)]
            batch = [refused if i % 2 == 0 else good for i in range(size)]
            threads = [threading.Thread(target=lambda k=k: out.__setitem__(k, call(k, batch)))
                       for k in range(clients_n)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            answers = [a for o in out for a in o]
            answered = sum(1 for code, _ in answers if code != 0)
            lost += len(answers) - answered
            refusals = np.array([dt for o in out for i, (_, dt) in enumerate(o) if i % 2 == 0])
            print(f'burst {clients_n} x {size}: {answered}/{len(answers)} answered; refusal '
                  f'round trip p50 {1e3 * np.nanpercentile(refusals, 50):.1f} ms, p99 '
                  f'{1e3 * np.nanpercentile(refusals, 99):.1f} ms', flush=True)
        for what, msg in (('80k names', names), ('delta 1e6 rad', far)):
            before = tree_rss_mb(proc.pid) if proc else float('nan')
            (code, dt), = call(0, [msg])
            after = tree_rss_mb(proc.pid) if proc else float('nan')
            lost += code == 0
            print(f'{what}: code {code}, round trip {1e3 * dt:.1f} ms; evaluator RSS '
                  f'{before:.1f} -> {after:.1f} MB ({after - before:+.1f} MB)', flush=True)
        if proc:
            print(f'evaluator RSS {rss0:.1f} -> {tree_rss_mb(proc.pid):.1f} MB over the probe',
                  flush=True)
    finally:
        for e, n in zip(executors, nodes):
            e.shutdown(timeout_sec=1.0)
            n.destroy_node()
        rclpy.try_shutdown()
        if proc is not None:
            proc.terminate()
            proc.wait(timeout=30)
    return 1 if lost else 0


if __name__ == '__main__':
    sys.exit(main())

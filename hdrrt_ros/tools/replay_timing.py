"""Replay timing report: how closely ``hdrrt_replay`` and a subscriber follow a bag's schedule.

Runs ``hdrrt_replay BAG`` as a child process into a subscriber in this process
(raw subscriptions on every topic of the bag) and prints:

* the player's own lateness (publish time minus schedule; its summary line);
* the reception deviation: receive time minus the schedule (log time / rate),
  up to a constant offset per topic, as p50/p90/p99/max [ms];
* the message counts, sent and received.

These are figures of this machine at the time of the run (the tests assert
only behaviour); ``docs/recording.md`` records some. Usage::

    python -m hdrrt_ros.tools.replay_timing bags/raw/62_01 --rate 1 --runs 3
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import subprocess
import sys
import time
from typing import Sequence

import numpy as np

__all__ = ['main', 'measure']


def measure(bag: Path, rate: float = 1.0) -> dict[str, object]:
    """Replay ``bag`` once into a subscriber here; return the figures of one run."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from ..io.playback import iter_serialized, plan_replay, ReplayOptions
    from ..nodes.replay_node import message_class

    plan = plan_replay(bag, ReplayOptions(rate=rate))
    schedule: dict[str, list[int]] = {t.name: [] for t in plan.topics}
    for topic, t_log, _ in iter_serialized(plan):
        schedule[topic].append(t_log)
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node('replay_timing', context=context)
    received: dict[str, list[int]] = {t.name: [] for t in plan.topics}
    qos = QoSProfile(depth=10_000, reliability=ReliabilityPolicy.RELIABLE)

    def keep(topic: str):
        return lambda raw: received[topic].append(time.monotonic_ns())

    subs = [node.create_subscription(message_class(t.msgtype), t.name, keep(t.name), qos,
                                     raw=True) for t in plan.topics]
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    proc = subprocess.Popen([sys.executable, '-m', 'hdrrt_ros.nodes.replay_node', str(bag),
                             '--rate', str(rate), '--progress', '0'],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=dict(os.environ))
    try:
        while proc.poll() is None:
            executor.spin_once(timeout_sec=0.005)
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            executor.spin_once(timeout_sec=0.005)
        out = proc.stdout.read() if proc.stdout else ''
    finally:
        del subs
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.shutdown(context=context)
    deviations = []
    for topic, recv in received.items():
        log = np.asarray(schedule[topic][:len(recv)], dtype=np.int64)
        r = np.asarray(recv, dtype=np.int64)
        if r.size:
            d = (r - r[0]) - (log - log[0]) / rate
            deviations.append(d - np.median(d))
    dev = np.abs(np.concatenate(deviations)) * 1e-6 if deviations else np.zeros(0)
    lateness = next((line.strip() for line in out.splitlines() if 'lateness' in line), '')
    return {'sent': sum(len(v) for v in schedule.values()),
            'received': sum(len(v) for v in received.values()), 'player': lateness,
            'reception_ms': np.percentile(dev, [50, 90, 99, 100]) if dev.size else None,
            'exit_code': proc.returncode}


def main(argv: Sequence[str] | None = None) -> int:
    """Print the timing figures of ``--runs`` replays of a bag; return the exit code."""
    ap = argparse.ArgumentParser(prog='replay_timing', description=__doc__.split('\n\n')[0])
    ap.add_argument('bag', type=Path, help='bag directory')
    ap.add_argument('--rate', type=float, default=1.0, help='replay rate (default 1)')
    ap.add_argument('--runs', type=int, default=1, help='number of replays (default 1)')
    args = ap.parse_args(argv)
    for k in range(args.runs):
        m = measure(args.bag, args.rate)
        rec = m['reception_ms']
        figures = ('reception deviation p50/p90/p99/max '
                   + '/'.join(f'{v:.2f}' for v in rec) + ' ms') if rec is not None else ''
        print(f'run {k + 1}: {m["received"]}/{m["sent"]} messages received, exit '
              f'{m["exit_code"]}; player: {m["player"]}; {figures}', flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())

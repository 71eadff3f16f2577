"""Soak test of the planner and evaluator nodes (not run in CI).

Starts ``planner`` and ``evaluator`` as child processes (``python -m``, with
``config/planner.yaml`` and ``config/evaluator.yaml``), then, from one client
process, sends ``--plans`` mixed plan requests (about half valid: RRTConnect,
or HD-RRT* with a short budget; the others with one defect of
``docs/error_codes.md``) and ``--evaluations`` evaluations (a third through
``~/evaluate``, the rest published on the evaluator's topic at up to
``--rate`` trajectories/s, 200 points each, one in ten malformed). It keeps
the load going until both counts are reached and at least ``--minutes`` have
passed, samples the resident memory (VmRSS in ``/proc``) of both nodes every
5 s, and prints:

* answers per error code (plans and evaluations);
* latencies: the budget overrun of plans that ran their whole budget
  (``metrics.planning_time - allowed_planning_time``, target ≤ 100 ms) and
  the answer time of refusals and of ``~/evaluate``;
* memory growth of each node between minute 1 and the end (target
  ≤ 20 MB between minutes 1 and 5).

Usage::

    python -m hdrrt_ros.tools.soak                      # 1000 plans, 10 000 evaluations
    python -m hdrrt_ros.tools.soak --plans 200 --evaluations 2000 --minutes 2

Needs the built interfaces (``. install/setup.bash``). Exit code 0 when the
targets are met, 1 when not, 2 when a node could not start or died.
"""

from __future__ import annotations

import argparse
from collections import Counter
import math
import os
from pathlib import Path
import signal
import subprocess
import sys
import time
from typing import Sequence

import numpy as np

REPO = Path(__file__).resolve().parents[2]
__all__ = ['main', 'rss_mb', 'start_node']


def rss_mb(pid: int) -> float:
    """Return the resident set size of process ``pid`` [MB] (NaN if it is gone)."""
    try:
        for line in Path(f'/proc/{pid}/status').read_text().splitlines():
            if line.startswith('VmRSS:'):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return math.nan


def start_node(module: str, params: str, log: Path) -> subprocess.Popen:
    """Start ``python -m module`` with ``config/<params>`` of this tree; log to ``log``."""
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    with log.open('w') as out:
        return subprocess.Popen([sys.executable, '-m', module, '--ros-args', '--params-file',
                                 str(REPO / 'config' / params)],
                                cwd=REPO, env=env, stdout=out, stderr=subprocess.STDOUT)


def _percentiles(values: Sequence[float]) -> str:
    if not values:
        return 'none'
    a = 1000 * np.asarray(values)
    return (f'n={a.size} median {np.median(a):.0f} ms, p95 {np.percentile(a, 95):.0f} ms, '
            f'max {a.max():.0f} ms')


def _parse(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--plans', type=int, default=1000, help='plan requests to send')
    parser.add_argument('--evaluations', type=int, default=10_000,
                        help='trajectories to evaluate (service and topic)')
    parser.add_argument('--minutes', type=float, default=5.0,
                        help='least duration; memory growth from minute 1 to the end')
    parser.add_argument('--rate', type=float, default=100.0,
                        help='trajectories/s published on the evaluator topic')
    parser.add_argument('--hdrrt-budget', type=float, default=0.3,
                        help='budget of the valid HD-RRT* requests [s]')
    parser.add_argument('--seed', type=int, default=1, help='seed of the request mix')
    parser.add_argument('--log-dir', type=Path, default=Path('/tmp/hdrrt_soak'),
                        help='where the nodes\' logs are written')
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:  # noqa: C901 - one linear script
    """Run the soak test; return 0 when the targets are met (module docstring)."""
    args = _parse(argv)
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory

    from hdrrt_interfaces.srv import EvaluatePath, PlanPath

    from ..robot.scene import load_assembly_task
    from ..pipeline.error_codes import ErrorCode
    from ..pipeline.evaluation import DEFAULT_JOINT_NAMES
    from ..nodes.messages import trajectory_to_msg

    args.log_dir.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    task = load_assembly_task()
    names = list(task.scene.robot.joint_names)
    cs = task.scene.robot.configuration_space()
    samples = rng.uniform(cs.lower, cs.upper, (300, cs.dim))
    colliding = samples[~task.scene.query(samples).valid]

    procs = {'planner': start_node('hdrrt_ros.nodes.planner_node', 'planner.yaml',
                                   args.log_dir / 'planner.log'),
             'evaluator': start_node('hdrrt_ros.nodes.evaluator_node', 'evaluator.yaml',
                                     args.log_dir / 'evaluator.log')}
    rclpy.init()
    node = rclpy.create_node('hdrrt_soak')
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    plan = node.create_client(PlanPath, '/planner/plan')
    evaluate = node.create_client(EvaluatePath, '/evaluator/evaluate')
    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    pub = node.create_publisher(JointTrajectory, '/planner/planned_trajectory', qos)
    code = 0
    try:
        deadline = time.monotonic() + 60.0
        while not (plan.service_is_ready() and evaluate.service_is_ready()):
            for name, p in procs.items():
                if p.poll() is not None:
                    print(f'{name} exited with {p.returncode}; see {args.log_dir}')
                    return 2
            if time.monotonic() > deadline:
                print('the nodes did not start within 60 s')
                return 2
            executor.spin_once(timeout_sec=0.1)

        def joint_state(q, order=None) -> JointState:
            order = order if order is not None else range(len(names))
            return JointState(name=[names[i] for i in order],
                              position=[float(q[i]) for i in order])

        def plan_request(i: int) -> tuple[PlanPath.Request, str]:
            msg = PlanPath.Request()
            msg.start = joint_state(task.q_start, rng.permutation(len(names)))
            msg.goal = joint_state(task.q_goal)
            msg.seed = int(rng.integers(1, 2 ** 31))
            msg.planner_id, msg.allowed_planning_time = 'RRTConnect', 5.0
            kind = ['valid', 'hdrrt', 'bad_budget', 'bad_planner', 'unknown_joint',
                    'nan', 'collision', 'outside'][i % 8]
            if kind == 'hdrrt':
                msg.planner_id, msg.allowed_planning_time = 'HDRRTstar', args.hdrrt_budget
            elif kind == 'bad_budget':
                msg.allowed_planning_time = float(rng.choice([0.0, -1.0, 1e9, math.nan]))
            elif kind == 'bad_planner':
                msg.planner_id = 'PRM'
            elif kind == 'unknown_joint':
                msg.goal.name[3] = 'left_gripper_joint'
            elif kind == 'nan':
                msg.goal.position[5] = math.nan
            elif kind == 'collision':
                msg.goal = joint_state(colliding[i % len(colliding)])
            elif kind == 'outside':
                q = task.q_goal.copy()
                q[2] = cs.upper[2] + 1.0
                msg.goal = joint_state(q)
            return msg, kind

        q0 = task.q_start
        trajectories = [trajectory_to_msg(
            DEFAULT_JOINT_NAMES, 0.01 * np.arange(200),
            q0 + np.cumsum(rng.normal(0.0, 0.005, (200, 12)), axis=0)) for _ in range(10)]
        bad = JointTrajectory(joint_names=list(DEFAULT_JOINT_NAMES))   # no points

        plan_codes: Counter[str] = Counter()
        eval_codes: Counter[str] = Counter()
        overruns: list[float] = []
        refusal_latency: list[float] = []
        eval_latency: list[float] = []
        rss: dict[str, list[tuple[float, float]]] = {k: [] for k in procs}
        plans_sent = evaluations = published = 0
        plan_pending = eval_pending = None
        t0 = time.monotonic()
        next_rss = t0
        next_pub = t0
        service_calls = 0
        while True:
            now = time.monotonic()
            elapsed = now - t0
            if now >= next_rss:
                for name, p in procs.items():
                    rss[name].append((elapsed, rss_mb(p.pid)))
                next_rss += 5.0
            dead = [n for n, p in procs.items() if p.poll() is not None]
            if dead:
                print(f'{dead} died during the soak; see {args.log_dir}')
                return 2
            done = (plans_sent >= args.plans and evaluations >= args.evaluations
                    and plan_pending is None and eval_pending is None)
            if done and elapsed >= 60.0 * args.minutes:
                break
            # plans: one at a time (the queue itself is exercised by the tests)
            if plan_pending is None and (plans_sent < args.plans
                                         or elapsed < 60.0 * args.minutes):
                msg, kind = plan_request(plans_sent)
                plan_pending = (time.monotonic(), msg, kind, plan.call_async(msg))
                plans_sent += 1
            elif plan_pending is not None and plan_pending[3].done():
                sent_at, msg, kind, future = plan_pending
                res = future.result()
                latency = time.monotonic() - sent_at
                name = ErrorCode(res.error_code.val).name
                plan_codes[name] += 1
                if name == 'TIMED_OUT':
                    overruns.append(res.metrics.planning_time - msg.allowed_planning_time)
                elif kind not in ('valid', 'hdrrt'):
                    refusal_latency.append(latency)
                plan_pending = None
            # evaluations: a third through the service, the rest on the topic at --rate
            want = evaluations < args.evaluations or elapsed < 60.0 * args.minutes
            if eval_pending is not None and eval_pending[1].done():
                eval_latency.append(time.monotonic() - eval_pending[0])
                eval_codes[ErrorCode(eval_pending[1].result().error_code.val).name] += 1
                eval_pending = None
            traj = bad if evaluations % 10 == 9 else trajectories[evaluations % 10]
            if want and eval_pending is None and 3 * service_calls <= evaluations:
                eval_pending = (time.monotonic(), evaluate.call_async(
                    EvaluatePath.Request(trajectory=traj)))
                service_calls += 1
                evaluations += 1
            elif want and now >= next_pub:
                pub.publish(traj)
                published += 1
                evaluations += 1
                next_pub = max(next_pub + 1.0 / args.rate, now - 0.1)
            executor.spin_once(timeout_sec=0.001)

        elapsed = time.monotonic() - t0
        print(f'soak: {elapsed / 60:.1f} min, {plans_sent} plan requests, {evaluations} '
              f'evaluations ({published} on the topic, {evaluations - published} through '
              f'~/evaluate)')
        print(f'plan answers by code: {dict(sorted(plan_codes.items()))}')
        print(f'~/evaluate answers by code: {dict(sorted(eval_codes.items()))}')
        over = max(overruns) if overruns else math.nan
        print(f'budget overrun of TIMED_OUT plans: {_percentiles(overruns)} (target <= 100 ms)')
        print(f'refusal answer time: {_percentiles(refusal_latency)}')
        print(f'~/evaluate answer time: {_percentiles(eval_latency)}')
        ok = not overruns or over <= 0.1
        for name, series in rss.items():
            after = [m for t, m in series if t >= 60.0]
            start = after[0] if after else math.nan
            growth = series[-1][1] - start
            print(f'{name} RSS: {series[0][1]:.1f} MB at start, {start:.1f} MB at minute 1, '
                  f'{series[-1][1]:.1f} MB at {series[-1][0] / 60:.1f} min: growth '
                  f'{growth:+.1f} MB (target <= 20 MB)')
            ok = ok and not growth > 20.0
        code = 0 if ok else 1
        print('targets met' if ok else 'targets NOT met')
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        for name, p in procs.items():
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        for name, p in procs.items():
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        summary = [line for line in (args.log_dir / 'evaluator.log').read_text().splitlines()
                   if 'shutdown:' in line]
        if summary:
            print(f'evaluator {summary[-1].split("]: ", 1)[-1]}')
    return code


if __name__ == '__main__':
    sys.exit(main())

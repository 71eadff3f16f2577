"""Soak test of the planner and evaluator nodes at their defaults (not run in CI).

Starts ``planner`` and ``evaluator`` as child processes (``python -m``, with
``config/planner.yaml`` and ``config/evaluator.yaml``) and runs four clients
for ``--minutes``, each a node of its own in its own thread (request QoS
depth 1000, so a lost answer is the server's):

1. **mixed plans**, one at a time: about half valid (RRTConnect, or HD-RRT*
   with ``--hdrrt-budget``), the others with one defect of
   ``docs/error_codes.md``;
2. **bursts**: every ``--burst-period`` s, ``--burst-size`` valid HD-RRT*
   requests (0.5 s budgets) at once; each must be answered (planned or
   "busy");
3. **oversize**: every 2 s a request of 80 000 joint names or a planner id of
   100 000 characters (refused INVALID_ROBOT_STATE / INVALID_GROUP_NAME);
4. **evaluations**: one ``~/evaluate`` at a time and trajectories published
   on the evaluator's topic at up to ``--rate``/s (200 points, one in ten
   malformed).

Every ``--restart-period`` s the evaluator is killed (SIGKILL, a crash) and
started again. The evaluation client pauses from before the kill (nothing
pending) until the new evaluator serves: the killed server stays in the ROS
graph until its participant's lease ends (Fast DDS: 20 s), and while it is
there ``service_is_ready()`` is true and a request sent before the client's
writer has matched the new server reaches only the dead one. So the soak
starts the new evaluator once the killed one has left the graph (at most
``--lease-timeout`` s), waits for its start-up log line, and the client
sends again 1 s after ``service_is_ready()`` (the response side's matching).
A request without an answer within ``--answer-timeout`` s is *unanswered*:
each is printed with its client, its send time and its place among the
evaluator events (kills, the killed server leaving the graph, starts,
start-up lines), which are printed too. A node that dies otherwise is a
*crash*. The resident memory (VmRSS in ``/proc``; the evaluator with its
scoring process) is sampled every 5 s. Printed: answers per client and
code, unanswered requests, crashes, restarts and scoring processes left
behind, the budget overrun of HD-RRT* plans (``metrics.planning_time -
allowed_planning_time``), the answer times of refusals, and the RSS per
minute.

Memory diagnosis: ``--memory-report PERIOD`` makes the planner log its RSS,
glibc's heap (in use, free in arenas) and, with ``--tracemalloc FRAMES``,
Python's traced memory and the sites grown most
(:mod:`hdrrt_ros.nodes.memory`); ``--planner-param
memory.malloc_arena_max:=0`` and ``memory.trim_after_request:=false`` run
the planner without its heap bounds, for comparison.

Targets (exit 0 when all are met, 1 when not, 2 when a node could not
start): 0 crashes, 0 unanswered, planner RSS growth ≤ 20 MB from minute
``--rss-from`` to the end, budget overrun p99 ≤ 100 ms.

Usage::

    python -m hdrrt_ros.tools.soak --minutes 30          # the soak of record
    python -m hdrrt_ros.tools.soak --minutes 3 --restart-period 60
    python -m hdrrt_ros.tools.soak --minutes 10 --memory-report 30 --tracemalloc 3 \
        --planner-param memory.trim_after_request:=false   # where does RSS grow?

Needs the built interfaces (``. install/setup.bash``).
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
import threading
import time
from typing import Any, Callable, Sequence

import numpy as np

REPO = Path(__file__).resolve().parents[2]
EVALUATE_SERVICE = '/evaluator/evaluate'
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


def children(pid: int) -> list[int]:
    """Return the process ids of the children of ``pid`` (empty if it is gone)."""
    try:
        return [int(c) for c in
                Path(f'/proc/{pid}/task/{pid}/children').read_text().split()]
    except OSError:
        return []


def tree_rss_mb(pid: int) -> float:
    """Return the RSS of ``pid`` and its children [MB] (the evaluator and its worker)."""
    return rss_mb(pid) + sum(rss_mb(c) for c in children(pid) if not math.isnan(rss_mb(c)))


def start_node(module: str, params: str, log: Path, overrides: Sequence[str] = (),
               env: dict[str, str] | None = None) -> subprocess.Popen:
    """Start ``python -m module`` with ``config/<params>`` of this tree; log to ``log``.

    ``overrides`` are ``name:=value`` parameters (``-p``) after the file; ``env``
    adds environment variables.
    """
    environ = dict(os.environ, **(env or {}))
    environ['PYTHONPATH'] = os.pathsep.join([str(REPO), environ.get('PYTHONPATH', '')])
    command = [sys.executable, '-m', module, '--ros-args', '--params-file',
               str(REPO / 'config' / params)]
    for item in overrides:
        command += ['-p', item]
    with log.open('w') as out:
        return subprocess.Popen(command, cwd=REPO, env=environ, stdout=out,
                                stderr=subprocess.STDOUT)


def _percentiles(values: Sequence[float]) -> str:
    if not values:
        return 'none'
    a = 1000 * np.asarray(values)
    return (f'n={a.size} median {np.median(a):.0f} ms, p95 {np.percentile(a, 95):.0f} ms, '
            f'p99 {np.percentile(a, 99):.0f} ms, max {a.max():.0f} ms')


def _parse(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog='hdrrt_soak', description=__doc__.split('\n')[0])
    parser.add_argument('--minutes', type=float, default=30.0, help='duration [min]')
    parser.add_argument('--rate', type=float, default=20.0,
                        help='trajectories published per second on the evaluator\'s topic')
    parser.add_argument('--hdrrt-budget', type=float, default=0.3,
                        help='budget of the mixed client\'s HD-RRT* requests [s]')
    parser.add_argument('--burst-size', type=int, default=20, help='requests per burst')
    parser.add_argument('--burst-period', type=float, default=60.0, help='between bursts [s]')
    parser.add_argument('--restart-period', type=float, default=300.0,
                        help='between evaluator kills and restarts [s]; 0: none')
    parser.add_argument('--lease-timeout', type=float, default=60.0,
                        help='longest wait for a killed evaluator to leave the ROS graph '
                             'before the new one starts [s]')
    parser.add_argument('--answer-timeout', type=float, default=120.0,
                        help='a request unanswered for this long is lost [s]')
    parser.add_argument('--rss-from', type=float, default=5.0,
                        help='minute from which RSS growth is measured')
    parser.add_argument('--planner-param', action='append', default=[], metavar='NAME:=VALUE',
                        help='override a planner parameter (repeatable), e.g. '
                             'memory.malloc_arena_max:=0')
    parser.add_argument('--memory-report', type=float, default=0.0, metavar='PERIOD',
                        help='the planner logs its RSS, malloc heap and (with '
                             '--tracemalloc) Python\'s traced memory every PERIOD s '
                             '(HDRRT_MEMORY_REPORT, nodes/memory.py); 0: off')
    parser.add_argument('--tracemalloc', type=int, default=0, metavar='FRAMES',
                        help='with --memory-report: tracemalloc with FRAMES frames and the '
                             'ten sites grown most (slows the planner down severalfold)')
    parser.add_argument('--seed', type=int, default=1, help='seed of the request mix')
    parser.add_argument('--log-dir', type=Path, default=Path('/tmp/hdrrt_soak'),
                        help='node logs go here')
    return parser.parse_args(argv)


class _Tally:
    """Thread-safe counts of one soak run."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.codes: dict[str, Counter[str]] = {}
        self.unanswered: Counter[str] = Counter()
        self.unexpected: list[str] = []
        self.overruns: list[float] = []
        self.refusal_s: list[float] = []
        self.evaluate_s: list[float] = []
        self.published = 0
        self.t0 = time.monotonic()
        #: (time since t0 [s], what): evaluator kills, starts, start-up lines, resumes
        self.events: list[tuple[float, str]] = []
        #: one line per unanswered request: client, send time, place among the events
        self.lost_lines: list[str] = []

    def answer(self, client: str, code: str) -> None:
        with self.lock:
            self.codes.setdefault(client, Counter())[code] += 1

    def event(self, what: str) -> None:
        """Note what happened to the evaluator now (killed, started, serving)."""
        with self.lock:
            self.events.append((time.monotonic() - self.t0, what))

    def lost(self, client: str, sent: float, what: str = '') -> None:
        """Count an unanswered request of ``client`` sent at ``sent`` (monotonic)."""
        with self.lock:
            self.unanswered[client] += 1
            t = sent - self.t0
            before = [(te, e) for te, e in self.events if te <= t]
            after = [(te, e) for te, e in self.events if te > t]
            place = (f'{t - before[-1][0]:.2f} s after {before[-1][1]}' if before
                     else 'before any evaluator event')
            if after:
                place += f', {after[0][0] - t:.2f} s before {after[0][1]}'
            self.lost_lines.append(f'{client}{" " + what if what else ""}: sent at '
                                   f'{t:.2f} s, {place}')


def _wait_for_line(log: Path, text: str, proc: subprocess.Popen, timeout_s: float) -> bool:
    """Wait until ``log`` holds ``text`` (or ``proc`` exits, or the timeout); tell which."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and proc.poll() is None:
        if log.exists() and text in log.read_text(errors='replace'):
            return True
        time.sleep(0.1)
    return False


def _wait_until(done: Callable[[], bool], timeout_s: float) -> bool:
    """Poll ``done()`` every 0.1 s until it is true or the timeout; tell which."""
    deadline = time.monotonic() + timeout_s
    while not done():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.1)
    return True


def _code_name(response: Any) -> str:
    from ..pipeline.error_codes import ErrorCode
    try:
        return ErrorCode(response.error_code.val).name
    except ValueError:
        return str(response.error_code.val)


def main(argv: Sequence[str] | None = None) -> int:  # noqa: C901 - one linear script
    """Run the soak test; return 0 when the targets are met (module docstring)."""
    args = _parse(argv)
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory

    from hdrrt_interfaces.srv import EvaluatePath, PlanPath

    from ..robot.scene import load_assembly_task
    from ..pipeline.evaluation import DEFAULT_JOINT_NAMES
    from ..nodes.messages import trajectory_to_msg
    from .probe import burst, oversize_request, plan_request as probe_request, ProbeClient

    args.log_dir.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    task = load_assembly_task()
    names = list(task.scene.robot.joint_names)
    cs = task.scene.robot.configuration_space()
    samples = rng.uniform(cs.lower, cs.upper, (300, cs.dim))
    colliding = samples[~task.scene.query(samples).valid]

    report_env = {}
    if args.memory_report > 0:
        report_env = {'HDRRT_MEMORY_REPORT': str(args.memory_report),
                      'HDRRT_TRACEMALLOC': str(args.tracemalloc)}
    planner = start_node('hdrrt_ros.nodes.planner_node', 'planner.yaml',
                         args.log_dir / 'planner.log', args.planner_param, report_env)
    evaluator_logs = [args.log_dir / 'evaluator_0.log']
    evaluator = start_node('hdrrt_ros.nodes.evaluator_node', 'evaluator.yaml',
                           evaluator_logs[0])
    tally = _Tally()
    stop = threading.Event()
    eval_run = threading.Event()     # set: the evaluation client may send
    eval_idle = threading.Event()    # set: the evaluation client has nothing pending
    eval_run.set()
    clients = [ProbeClient(f'hdrrt_soak_{k}') for k in range(3)]

    def joint_state(q, order=None) -> JointState:
        order = order if order is not None else range(len(names))
        return JointState(name=[names[i] for i in order], position=[float(q[i]) for i in order])

    def mixed_request(i: int, r: np.random.Generator) -> tuple[PlanPath.Request, str]:
        msg = PlanPath.Request()
        msg.start = joint_state(task.q_start, r.permutation(len(names)))
        msg.goal = joint_state(task.q_goal)
        msg.seed = int(r.integers(1, 2 ** 31))
        msg.planner_id, msg.allowed_planning_time = 'RRTConnect', 5.0
        kind = ['valid', 'hdrrt', 'bad_budget', 'bad_planner', 'unknown_joint',
                'nan', 'collision', 'outside'][i % 8]
        if kind == 'hdrrt':
            msg.planner_id, msg.allowed_planning_time = 'HDRRTstar', args.hdrrt_budget
        elif kind == 'bad_budget':
            msg.allowed_planning_time = float(r.choice([0.0, -1.0, 1e9, math.nan]))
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

    def guarded(body: Callable[[], None], name: str) -> Callable[[], None]:
        def run() -> None:
            try:
                body()
            except Exception as err:   # noqa: BLE001 - reported, the soak fails
                with tally.lock:
                    tally.unexpected.append(f'{name} client: {type(err).__name__}: {err}')
                stop.set()
        return run

    def mixed() -> None:
        r = np.random.default_rng(args.seed + 1)
        i = 0
        while not stop.is_set():
            msg, kind = mixed_request(i, r)
            i += 1
            sent = time.monotonic()
            response, dt = clients[0].call(msg, args.answer_timeout)
            if response is None:
                tally.lost('mixed', sent, kind)
                continue
            code = _code_name(response)
            tally.answer('mixed', code)
            with tally.lock:
                if kind == 'hdrrt' and code in ('SUCCESS', 'TIMED_OUT'):
                    tally.overruns.append(response.metrics.planning_time
                                          - msg.allowed_planning_time)
                elif kind not in ('valid', 'hdrrt'):
                    tally.refusal_s.append(dt)

    def bursts() -> None:
        k = 0
        while not stop.wait(args.burst_period):
            sent = time.monotonic()
            result = burst(clients[1:2], args.burst_size,
                           lambda i: probe_request(names, task.q_start, task.q_goal,
                                                   budget_s=0.5, seed=1 + k * 1000 + i),
                           label=f'burst {k}', timeout_s=args.answer_timeout)
            k += 1
            for code, n in result.codes.items():
                for _ in range(n):
                    tally.answer('bursts', code)
            for _ in range(result.sent - result.answered):
                tally.lost('bursts', sent, f'burst {k - 1}')
            with tally.lock:
                tally.unexpected += result.unexpected

    def oversize() -> None:
        names_request = oversize_request(names, task.q_start, 80_000)
        string_request = probe_request(names, task.q_start, task.q_goal)
        string_request.planner_id = 'X' * 100_000
        expected = {0: 'INVALID_ROBOT_STATE', 1: 'INVALID_GROUP_NAME'}
        i = 0
        while not stop.wait(2.0):
            sent = time.monotonic()
            response, _ = clients[2].call(names_request if i % 2 == 0 else string_request,
                                          args.answer_timeout)
            if response is None:
                tally.lost('oversize', sent, ['80 000 names', 'long planner id'][i % 2])
            else:
                code = _code_name(response)
                tally.answer('oversize', code)
                if code != expected[i % 2]:
                    with tally.lock:
                        tally.unexpected.append(f'oversize: {code}: {response.message[:80]}')
            i += 1

    def evaluations() -> None:
        rclpy_context = rclpy.Context()
        rclpy.init(context=rclpy_context)
        node = rclpy.create_node('hdrrt_soak_evaluations', context=rclpy_context)
        executor = SingleThreadedExecutor(context=rclpy_context)
        executor.add_node(node)
        deep = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000,
                          reliability=ReliabilityPolicy.RELIABLE)
        evaluate = node.create_client(EvaluatePath, EVALUATE_SERVICE, qos_profile=deep)
        pub = node.create_publisher(JointTrajectory, '/planner/planned_trajectory', QoSProfile(
            depth=10, reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL))
        q0 = task.q_start
        r = np.random.default_rng(args.seed + 2)
        trajectories = [trajectory_to_msg(
            DEFAULT_JOINT_NAMES, 0.01 * np.arange(200),
            q0 + np.cumsum(r.normal(0.0, 0.005, (200, 12)), axis=0)) for _ in range(10)]
        bad = JointTrajectory(joint_names=list(DEFAULT_JOINT_NAMES))   # no points
        pending = None
        ready_since: float | None = None
        n = 0
        next_pub = time.monotonic()
        try:
            while not stop.is_set():
                now = time.monotonic()
                if pending is not None and pending[1].done():
                    tally.answer('evaluate', _code_name(pending[1].result()))
                    with tally.lock:
                        tally.evaluate_s.append(now - pending[0])
                    pending = None
                elif pending is not None and now - pending[0] > args.answer_timeout:
                    tally.lost('evaluate', pending[0], pending[2])
                    pending = None
                if pending is None and not eval_run.is_set():
                    ready_since = None          # settle again after the restart
                    eval_idle.set()
                    executor.spin_once(timeout_sec=0.1)
                    continue
                eval_idle.clear()
                if not evaluate.service_is_ready():
                    ready_since = None
                    executor.spin_once(timeout_sec=0.1)
                    continue
                if ready_since is None:
                    tally.event('evaluation client sees the service')
                    # discovery: the server's request reader can be matched before its
                    # response writer has matched this client, and an answer sent then is
                    # dropped by the middleware; a request is sent 1 s after the service
                    # appeared (rclpy's service_is_ready sees only the request side)
                    ready_since = now
                if now - ready_since < 1.0:
                    executor.spin_once(timeout_sec=0.1)
                    continue
                traj = bad if n % 10 == 9 else trajectories[n % 10]
                if pending is None:
                    pending = (now, evaluate.call_async(EvaluatePath.Request(trajectory=traj)),
                               f'request {n} ({"no points" if traj is bad else "200 points"})')
                    n += 1
                elif now >= next_pub:
                    pub.publish(traj)
                    with tally.lock:
                        tally.published += 1
                    n += 1
                    next_pub = max(next_pub + 1.0 / args.rate, now - 0.1)
                executor.spin_once(timeout_sec=0.005)
        finally:
            node.destroy_node()
            rclpy.shutdown(context=rclpy_context)

    crashes: list[str] = []
    restarts = orphans = 0
    rss: dict[str, list[tuple[float, float]]] = {'planner': [], 'evaluator': []}
    code = 0
    threads: list[threading.Thread] = []
    try:
        if not all(c.wait_ready(120.0) for c in clients):
            print(f'the planner did not start within 120 s; see {args.log_dir}')
            return 2
        threads = [threading.Thread(target=guarded(body, name), name=name) for name, body in
                   (('mixed', mixed), ('bursts', bursts), ('oversize', oversize),
                    ('evaluations', evaluations))]
        for t in threads:
            t.start()
        t0 = tally.t0 = time.monotonic()
        next_restart = t0 + args.restart_period if args.restart_period > 0 else math.inf
        while not stop.is_set():
            elapsed = time.monotonic() - t0
            rss['planner'].append((elapsed, rss_mb(planner.pid)))
            rss['evaluator'].append((elapsed, tree_rss_mb(evaluator.pid)))
            if planner.poll() is not None:
                crashes.append(f'planner exited with {planner.returncode}')
                break
            if evaluator.poll() is not None:
                crashes.append(f'evaluator exited with {evaluator.returncode}')
                break
            if elapsed >= 60.0 * args.minutes:
                break
            if time.monotonic() >= next_restart:
                k = restarts + 1
                eval_run.clear()
                eval_idle.wait(args.answer_timeout)
                workers = children(evaluator.pid)
                tally.event(f'kill {k}')
                evaluator.kill()
                evaluator.wait()
                time.sleep(2.0)           # the scoring process ends within a second
                orphans += sum(1 for w in workers if Path(f'/proc/{w}').exists()
                               and 'Z' not in Path(f'/proc/{w}/stat').read_text().split()[2])
                # the killed server stays in the graph until its participant's lease ends
                # (Fast DDS: 20 s): a client's service_is_ready() stays true and a request
                # sent before the client's writer matched the new server goes to the dead
                # one only. Start the new evaluator once the old one has left the graph, so
                # that service_is_ready() in the evaluation client means the new one.
                left = _wait_until(   # the graph is kept by the middleware's own threads
                    lambda: clients[0].node.count_services(EVALUATE_SERVICE) == 0,
                    args.lease_timeout)
                tally.event(f'the killed server of kill {k} left the graph' if left else
                            f'the killed server of kill {k} still in the graph after '
                            f'{args.lease_timeout:g} s')
                evaluator_logs.append(args.log_dir / f'evaluator_{len(evaluator_logs)}.log')
                evaluator = start_node('hdrrt_ros.nodes.evaluator_node', 'evaluator.yaml',
                                       evaluator_logs[-1])
                restarts += 1
                tally.event(f'start {k}')
                _wait_for_line(evaluator_logs[-1], 'publishing on', evaluator, 120.0)
                tally.event(f'start-up line {k}')
                eval_run.set()
                next_restart += args.restart_period
            time.sleep(5.0)
        stop.set()
        for t in threads:
            t.join(timeout=args.answer_timeout + 30.0)
        elapsed = time.monotonic() - t0

        print(f'soak: {elapsed / 60:.1f} min, planner + evaluator at their defaults, 4 clients')
        total = 0
        for client, codes in sorted(tally.codes.items()):
            total += sum(codes.values())
            print(f'  {client}: {sum(codes.values())} answered: {dict(sorted(codes.items()))}')
        lost = sum(tally.unanswered.values())
        print(f'answered {total}, unanswered {lost} {dict(tally.unanswered) or ""}; '
              f'{tally.published} trajectories published on the topic')
        for line in tally.lost_lines:
            print(f'  unanswered: {line}')
        print('evaluator events [s since the clients started]: ' + '; '.join(
            f'{t:.1f} {what}' for t, what in tally.events))
        print(f'crashes {len(crashes)} {crashes or ""}; evaluator restarts {restarts} '
              f'(SIGKILL), scoring processes left behind {orphans}')
        if tally.unexpected:
            print(f'UNEXPECTED answers or errors ({len(tally.unexpected)}): '
                  f'{tally.unexpected[:5]}')
        overrun_p99 = (float(np.percentile(tally.overruns, 99)) if tally.overruns
                       else math.nan)
        print(f'budget overrun of HD-RRT* plans: {_percentiles(tally.overruns)} '
              f'(target p99 <= 100 ms)')
        print(f'refusal answer time (mixed client): {_percentiles(tally.refusal_s)}')
        print(f'~/evaluate answer time: {_percentiles(tally.evaluate_s)}')
        print('RSS per minute [MB] (evaluator: with its scoring process; restarted every '
              f'{args.restart_period:g} s):')
        print('| minute | planner | evaluator |\n|---|---|---|')
        for minute in range(int(elapsed // 60) + 1):
            row = []
            for name in ('planner', 'evaluator'):
                at = [m for t, m in rss[name] if t >= 60.0 * minute]
                row.append(f'{at[0]:.1f}' if at else '-')
            print(f'| {minute} | {row[0]} | {row[1]} |')
        after = [m for t, m in rss['planner'] if t >= 60.0 * args.rss_from]
        growth = (rss['planner'][-1][1] - after[0]) if after else math.nan
        print(f'planner RSS growth from minute {args.rss_from:g} to the end: {growth:+.1f} MB '
              f'(target <= 20 MB)')
        ok = (not crashes and lost == 0 and not tally.unexpected and not growth > 20.0
              and not overrun_p99 > 0.1)
        code = 0 if ok else 1
        print('targets met' if ok else 'targets NOT met')
    finally:
        stop.set()
        eval_run.set()
        for t in threads:
            t.join(timeout=10.0)
        for c in clients:
            c.close()
        for p in (planner, evaluator):
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        for p in (planner, evaluator):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        for log in evaluator_logs:
            summary = [line for line in log.read_text(errors='replace').splitlines()
                       if 'shutdown:' in line] if log.exists() else []
            if summary:
                print(f'{log.name}: {summary[-1].split("]: ", 1)[-1]}')
    return code


if __name__ == '__main__':
    sys.exit(main())

"""Probe a running planner node with bursts and oversize requests; print the figures.

Usage::

    hdrrt_probe --start                  # start a planner (config/planner.yaml), probe it
    hdrrt_probe --pid 12345              # probe the running /planner (its RSS from /proc)
    hdrrt_probe --start --quick          # fewer refusals timed (what the test suite runs)

Every client is a node of its own (own context and executor, in its own
thread), with a request QoS deep enough for its burst, so a lost answer is
the server's. The probe sends:

1. **Bursts** of valid HD-RRT* requests (budget ``--budget``) to
   ``~/plan``: 1 client × 40, 4 × 5 and 4 × 20 at once, and 1 × 40 action
   goals to ``~/plan_path``. Each must get an
   answer: planned (SUCCESS, TIMED_OUT), or refused FAILURE "busy: …".
2. **Refusals while a plan runs and oversize requests arrive:** one client
   keeps a long plan running, another, in a process of its own (so that its
   serialisation, about 20-60 ms of GIL per request, does not delay the
   timing client's), sends requests of ``--oversize-names`` joint names back
   to back, and a third sends ``--refusals`` requests with an unknown planner
   id one after the other (``--quick``: 20); their round trips give the p99.
3. **Oversize:** the round trip of one request with ``--oversize-names``
   names (refused INVALID_ROBOT_STATE by the size bound).
4. **Tiny scaling:** an RRTConnect request with velocity and acceleration
   scaling 1e-6: its code, trajectory points, the time from the end of
   planning to the answer, and the planner's RSS growth (with ``--pid`` or
   ``--start``).

Exit code 0 when every request got an answer with an expected code, 1 when
not, 2 when the planner could not be reached. Times are printed, not judged:
they depend on the machine's load.
"""

from __future__ import annotations

import argparse
from collections import Counter
from dataclasses import dataclass, field
import math
import os
from pathlib import Path
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from typing import Any, Callable, Sequence

import numpy as np

from .soak import REPO, rss_mb, start_node

__all__ = ['BurstResult', 'ProbeClient', 'burst', 'conversion_breakdown', 'main',
           'oversize_request', 'plan_request', 'refusal_round_trips']

#: Codes a valid request may get in a burst: planned, or refused busy.
BURST_CODES = ('SUCCESS', 'TIMED_OUT', 'FAILURE')


class ProbeClient:
    """A client node of its own: plan service and action, deep request QoS.

    Parameters
    ----------
    name : str
        Node name.
    planner : str
        The planner node's fully qualified name (``/planner``).
    depth : int
        History depth of the client's request and response QoS.
    """

    def __init__(self, name: str, planner: str = '/planner', depth: int = 1000) -> None:
        import rclpy
        from rclpy.action import ActionClient
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        from hdrrt_interfaces.action import PlanPath as PlanPathAction
        from hdrrt_interfaces.srv import PlanPath

        self._rclpy = rclpy
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        qos = QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE)
        self.plan = self.node.create_client(PlanPath, f'{planner}/plan', qos_profile=qos)
        self.action = ActionClient(self.node, PlanPathAction, f'{planner}/plan_path',
                                   goal_service_qos_profile=qos,
                                   result_service_qos_profile=qos,
                                   cancel_service_qos_profile=qos)

    def wait_ready(self, timeout_s: float) -> bool:
        """Wait for the plan service and the action server; tell whether both are up."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.plan.service_is_ready() and self.action.server_is_ready():
                return True
            self.executor.spin_once(timeout_sec=0.1)
        return False

    def spin_until(self, done: Callable[[], bool], timeout_s: float) -> bool:
        """Spin until ``done()`` or the timeout; tell whether ``done()`` became true."""
        deadline = time.monotonic() + timeout_s
        while not done():
            if time.monotonic() > deadline:
                return False
            self.executor.spin_once(timeout_sec=0.02)
        return True

    def call(self, request: Any, timeout_s: float) -> tuple[Any, float]:
        """Send one plan request; return (response or None, round trip [s])."""
        t0 = time.perf_counter()
        future = self.plan.call_async(request)
        self.spin_until(future.done, timeout_s)
        return (future.result() if future.done() else None), time.perf_counter() - t0

    def close(self) -> None:
        """Destroy the node and shut its context down."""
        self.action.destroy()
        self.node.destroy_node()
        self._rclpy.shutdown(context=self.context)


@dataclass
class BurstResult:
    """Answers of one burst.

    Attributes
    ----------
    label : str
    sent, answered : int
    codes : Counter
        Answers by error-code name (``FAILURE`` answers all start ``busy:``
        when ``unexpected`` is empty).
    unexpected : list of str
        Answers with a code outside :data:`BURST_CODES`, or a FAILURE that
        is not "busy".
    seconds : float
        From the first request sent to the last answer [s].
    """

    label: str
    sent: int = 0
    answered: int = 0
    codes: Counter = field(default_factory=Counter)
    unexpected: list = field(default_factory=list)
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        """Tell whether every request got an expected answer."""
        return self.answered == self.sent and not self.unexpected

    def line(self) -> str:
        """Return the burst's figures on one line."""
        codes = ', '.join(f'{k} {v}' for k, v in sorted(self.codes.items()))
        return (f'{self.label}: {self.answered}/{self.sent} answered '
                f'({100 * self.answered / max(1, self.sent):.0f} %) in {self.seconds:.1f} s; '
                f'{codes}' + (f'; UNEXPECTED {self.unexpected[:3]}' if self.unexpected else ''))


def _names_and_task():
    from ..robot.scene import load_assembly_task
    task = load_assembly_task()
    return list(task.scene.robot.joint_names), task


def _joint_state(names: Sequence[str], q: np.ndarray):
    from sensor_msgs.msg import JointState
    return JointState(name=list(names), position=[float(x) for x in q])


def plan_request(names: Sequence[str], q_start: np.ndarray, q_goal: np.ndarray, *,
                 planner_id: str = 'HDRRTstar', budget_s: float = 0.5, seed: int = 1,
                 scaling: float = 0.0):
    """Return a PlanPath request from q_start to q_goal."""
    from hdrrt_interfaces.srv import PlanPath
    request = PlanPath.Request()
    request.start = _joint_state(names, q_start)
    request.goal = _joint_state(names, q_goal)
    request.planner_id = planner_id
    request.allowed_planning_time = float(budget_s)
    request.seed = int(seed)
    request.max_velocity_scaling_factor = float(scaling)
    request.max_acceleration_scaling_factor = float(scaling)
    return request


def oversize_request(names: Sequence[str], q_start: np.ndarray, n_names: int):
    """Return a request whose goal has ``n_names`` joint names (the robot's, repeated)."""
    from sensor_msgs.msg import JointState
    request = plan_request(names, q_start, q_start)
    repeated = (list(names) * (n_names // len(names) + 1))[:n_names]
    request.goal = JointState(name=repeated, position=[0.0] * n_names)
    return request


def _check(response: Any, result: BurstResult, expected: Sequence[str]) -> None:
    from ..pipeline.error_codes import ErrorCode
    result.answered += 1
    try:
        name = ErrorCode(response.error_code.val).name
    except ValueError:
        name = str(response.error_code.val)
    result.codes[name] += 1
    if name not in expected or (name == 'FAILURE' and not response.message.startswith('busy:')):
        result.unexpected.append(f'{name}: {response.message[:80]}')


def burst(clients: Sequence[ProbeClient], per_client: int, make_request: Callable[[int], Any],
          *, label: str, timeout_s: float, action: bool = False,
          expected: Sequence[str] = BURST_CODES) -> BurstResult:
    """Send ``per_client`` requests from every client at once; collect every answer.

    Each client sends its requests without waiting (``call_async``, or
    ``send_goal_async`` then ``get_result_async`` with ``action``) from its
    own thread, then spins until all are answered or ``timeout_s`` passed.
    """
    result = BurstResult(label, sent=len(clients) * per_client)
    lock = threading.Lock()
    t0 = time.perf_counter()

    def run(k: int, client: ProbeClient) -> None:
        answers: list[Any] = []
        pending: list[Any] = []
        for i in range(per_client):
            request = make_request(k * per_client + i)
            if action:
                pending.append(client.action.send_goal_async(_goal(request)))
            else:
                future = client.plan.call_async(request)
                future.add_done_callback(lambda f: answers.append(f.result()))
        if action:
            results: list[Any] = []

            def accepted() -> bool:
                return all(f.done() for f in pending)
            client.spin_until(accepted, timeout_s)
            for f in pending:
                handle = f.result() if f.done() else None
                if handle is not None and handle.accepted:
                    handle.get_result_async().add_done_callback(
                        lambda r: results.append(r.result().result))
            client.spin_until(lambda: len(results) == per_client, timeout_s)
            answers = results
        else:
            client.spin_until(lambda: len(answers) == per_client, timeout_s)
        with lock:
            for response in answers:
                _check(response, result, expected)

    threads = [threading.Thread(target=run, args=(k, c)) for k, c in enumerate(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    result.seconds = time.perf_counter() - t0
    return result


def refusal_round_trips(refuser: ProbeClient, make_refused: Callable[[], Any], n: int, *,
                        expected: str, timeout_s: float = 10.0) -> tuple[list[float], list[str]]:
    """Send ``n`` refused requests one after the other; return round trips and wrong codes."""
    from ..pipeline.error_codes import ErrorCode
    times, wrong = [], []
    for _ in range(n):
        response, dt = refuser.call(make_refused(), timeout_s)
        if response is None:
            wrong.append('no answer')
            continue
        times.append(dt)
        if ErrorCode(response.error_code.val).name != expected:
            wrong.append(f'{response.error_code.val}: {response.message[:80]}')
    return times, wrong


def _goal(request: Any):
    """Return the action goal with the fields of a PlanPath service request."""
    from hdrrt_interfaces.action import PlanPath as PlanPathAction
    goal = PlanPathAction.Goal()
    for slot in request.get_fields_and_field_types():
        setattr(goal, slot, getattr(request, slot))
    return goal


class _LongPlan:
    """A long action plan on its own client, spun in a thread, cancelled by :meth:`stop`."""

    def __init__(self, client: ProbeClient, request: Any) -> None:
        self._client = client
        self._done = threading.Event()
        self._handle = client.action.send_goal_async(_goal(request))
        self._thread = threading.Thread(target=self._spin)
        self._thread.start()

    def _spin(self) -> None:
        self._client.spin_until(self._done.is_set, 300.0)

    def stop(self) -> None:
        """Cancel the plan and wait for its result."""
        handle = self._handle.result() if self._handle.done() else None
        self._done.set()
        self._thread.join()
        if handle is not None and handle.accepted:
            self._client.spin_until(handle.cancel_goal_async().done, 10.0)
            self._client.spin_until(handle.get_result_async().done, 30.0)


def node_times_ms(log: Path, code: str, contains: str,
                  since_arrival: bool = False, offset: int = 0,
                  since_sent: bool = False) -> list[float]:
    """Return the times the planner logged for its answers with ``code`` [s].

    The node logs ``<CODE> in <t> ms (<a> ms since arrival, <w> ms since
    sent): <message>`` per ``~/plan`` request: ``t`` from the start of its
    callback (after rclpy built the request object), ``a`` from the request's
    arrival in the node (when the executor began to take it, before that
    conversion), ``w`` from the client's write (the middleware's timestamp:
    the client's serialisation and the transport included).
    ``since_arrival`` returns the ``a`` values, ``since_sent`` the ``w``
    values; ``offset`` skips the log's first bytes (the lines of earlier
    steps).
    """
    pattern = re.compile(rf'{code} in ([0-9.]+) ms(?: \(([0-9.]+) ms since arrival'
                         rf'(?:, ([0-9.]+) ms since sent)?\))?: .*{re.escape(contains)}')
    try:
        text = log.read_bytes()[offset:].decode(errors='replace')
    except OSError:
        return []
    group = 3 if since_sent else 2 if since_arrival else 1
    return [float(m[group]) / 1000 for m in pattern.finditer(text) if m[group] is not None]


def conversion_times(request: Any, n: int = 5) -> list[float]:
    """Time rclpy's conversion of a serialised request into Python objects, ``n`` times [s].

    ``deserialize_message`` does what a service's take does after the
    middleware: CDR into the C message, then into Python objects (holding the
    GIL), before any node code runs.
    """
    from rclpy.serialization import deserialize_message, serialize_message
    data = serialize_message(request)
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        deserialize_message(data, type(request))
        times.append(time.perf_counter() - t0)
    return times


def conversion_breakdown(names: Sequence[str], q_start: np.ndarray, n_names: int,
                         n: int = 15) -> dict[str, list[float]]:
    """Time rclpy's conversion of the oversize request's parts, ``n`` times each [s].

    Keys: ``'names and positions'`` (the whole request), ``'names only'``,
    ``'positions only'``, ``'the names' bytes as one uint8[]'`` (the same CDR
    bytes without a string per name: the middleware's share) and ``'Python str
    objects alone'`` (``bytes.decode`` of every name into a list: the Python
    objects' share, without rclpy).
    """
    from sensor_msgs.msg import JointState
    from std_msgs.msg import UInt8MultiArray

    full = oversize_request(names, q_start, n_names)
    names_only = oversize_request(names, q_start, n_names)
    names_only.goal = JointState(name=list(full.goal.name))
    positions_only = oversize_request(names, q_start, n_names)
    positions_only.goal = JointState(position=list(full.goal.position))
    blob = UInt8MultiArray(data=b''.join(s.encode() for s in full.goal.name))

    def timed(msg: Any) -> list[float]:
        return conversion_times(msg, n)

    encoded = [s.encode() for s in full.goal.name]
    decode = []
    for _ in range(n):
        t0 = time.perf_counter()
        [b.decode() for b in encoded]
        decode.append(time.perf_counter() - t0)
    return {'names and positions': timed(full), 'names only': timed(names_only),
            'positions only': timed(positions_only),
            "the names' bytes as one uint8[]": timed(blob),
            'Python str objects alone': decode}


def _log_size(log: Path | None) -> int:
    try:
        return log.stat().st_size if log is not None else 0
    except OSError:
        return 0


def _flood(planner: str, n_names: int) -> int:
    """Send oversize requests back to back until stdin closes; print the codes (a child)."""
    names, task = _names_and_task()
    client = ProbeClient('hdrrt_probe_flood', planner)
    stop = threading.Event()
    threading.Thread(target=lambda: (sys.stdin.read(), stop.set()), daemon=True).start()
    codes: Counter[str] = Counter()
    try:
        if not client.wait_ready(60.0):
            print('not ready', flush=True)
            return 2
        request = oversize_request(names, task.q_start, n_names)
        print('ready', flush=True)
        while not stop.is_set():
            response, _ = client.call(request, 30.0)
            codes['none' if response is None else str(response.error_code.val)] += 1
    finally:
        client.close()
    print(' '.join(f'{k}:{v}' for k, v in codes.items()), flush=True)
    return 0


class _Flooder:
    """The oversize client in a process of its own (``hdrrt_probe --flood``)."""

    def __init__(self, planner: str, n_names: int) -> None:
        env = dict(os.environ)
        env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
        self.proc = subprocess.Popen(
            [sys.executable, '-m', 'hdrrt_ros.tools.probe', '--flood', '--planner', planner,
             '--oversize-names', str(n_names)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env)
        self.ready = self.proc.stdout.readline().strip() == 'ready'

    def stop(self) -> Counter[str]:
        """End the flood; return the codes of its answers ('none': unanswered)."""
        out, _ = self.proc.communicate(input='', timeout=120)
        return Counter({k: int(v) for k, v in (item.split(':') for item in out.split())})


def _ms(values: Sequence[float]) -> str:
    if not values:
        return 'none'
    a = 1000 * np.asarray(values)
    return (f'n={a.size}: median {np.median(a):.1f} ms, p99 {np.percentile(a, 99):.1f} ms, '
            f'max {a.max():.1f} ms')


def _parse(argv: Sequence[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog='hdrrt_probe', description=__doc__.split('\n')[0])
    ap.add_argument('--planner', default='/planner', help='fully qualified planner node name')
    ap.add_argument('--pid', type=int, default=None, help='planner process id (for its RSS)')
    ap.add_argument('--log', type=Path, default=None,
                    help="the planner's log, for the times it logs per answer")
    ap.add_argument('--start', action='store_true',
                    help='start a planner node (config/planner.yaml) and probe it')
    ap.add_argument('--budget', type=float, default=0.5, help='budget of burst requests [s]')
    ap.add_argument('--refusals', type=int, default=200, help='refusals timed in step 2')
    ap.add_argument('--oversize-names', type=int, default=80_000,
                    help='joint names of the oversize requests')
    ap.add_argument('--quick', action='store_true', help='20 refusals per phase')
    ap.add_argument('--steps', default='bursts,refusals,oversize,scaling',
                    help='steps to run, comma-separated (default: all four)')
    ap.add_argument('--timeout', type=float, default=120.0,
                    help='longest wait for the answers of one burst [s]')
    ap.add_argument('--flood', action='store_true',
                    help='(internal) be the oversize client of step 2 until stdin closes')
    return ap.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the probe (module docstring); return its exit code."""
    args = _parse(argv)
    if args.flood:
        return _flood(args.planner, args.oversize_names)
    proc = None
    pid = args.pid
    log = Path(tempfile.gettempdir()) / f'hdrrt_probe_planner_{os.getpid()}.log'
    if args.start:
        proc = start_node('hdrrt_ros.nodes.planner_node', 'planner.yaml', log)
        pid = proc.pid
        print(f'hdrrt_probe: started the planner (pid {pid}, log {log})', flush=True)
    try:
        return _probe(args, pid, log if args.start else args.log)
    finally:
        if proc is not None and proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()


def _probe(args: argparse.Namespace, pid: int | None,  # noqa: C901 - one script
           log: Path | None) -> int:
    names, task = _names_and_task()
    q_start, q_goal = task.q_start, task.q_goal
    clients = [ProbeClient(f'hdrrt_probe_{k}', args.planner) for k in range(6)]
    failures: list[str] = []
    try:
        if not clients[0].wait_ready(60.0):
            print(f'hdrrt_probe: no {args.planner}/plan service and action within 60 s')
            return 2
        for c in clients[1:]:
            c.wait_ready(10.0)

        def valid(i: int):
            return plan_request(names, q_start, q_goal, budget_s=args.budget, seed=1 + i)

        steps = set(args.steps.split(','))
        # 1. bursts
        shapes = ((1, 40), (4, 5), (4, 20)) if 'bursts' in steps else ()
        for n_clients, per_client in shapes:
            r = burst(clients[:n_clients], per_client, valid, timeout_s=args.timeout,
                      label=f'burst ~/plan {n_clients}x{per_client}')
            print(r.line(), flush=True)
            failures += [] if r.ok else [r.label]
        if 'bursts' in steps:
            r = burst(clients[:1], 40, valid, timeout_s=args.timeout, action=True,
                      label='burst ~/plan_path 1x40')
            print(r.line(), flush=True)
            failures += [] if r.ok else [r.label]

        # 2. refusals while a plan runs, then also while oversize requests arrive
        def refused():
            return plan_request(names, q_start, q_goal, planner_id='PRM')

        n = 20 if args.quick else args.refusals
        # the idle node first: the baseline of this machine's load, in this process
        for phase in ('idle', 'plan', 'flood') if 'refusals' in steps else ():
            with_flood = phase == 'flood'
            mark = _log_size(log)
            long_plan = None if phase == 'idle' else _LongPlan(clients[1], plan_request(
                names, q_start, q_goal, budget_s=120.0, seed=7))
            flooder = _Flooder(args.planner, args.oversize_names) if with_flood else None
            if flooder is not None and not flooder.ready:
                failures.append('flood client')
            time.sleep(1.0)
            times, wrong = refusal_round_trips(clients[3], refused, n,
                                               expected='INVALID_GROUP_NAME')
            flood_codes = flooder.stop() if flooder is not None else Counter()
            if long_plan is not None:
                long_plan.stop()
            oversize_answers = list(flood_codes.elements())
            what = {'idle': 'the node is idle (baseline)', 'plan': 'a plan runs',
                    'flood': f'a plan runs and {len(oversize_answers)} requests of '
                             f'{args.oversize_names} names arrive'}[phase]
            print(f'refusals while {what}: {_ms(times)}', flush=True)
            if log is not None:
                print('  in the node, from arrival to answer: refusals '
                      + _ms(node_times_ms(log, 'INVALID_GROUP_NAME', 'planner_id=', True, mark))
                      + (f'; {args.oversize_names}-name requests '
                         + _ms(node_times_ms(log, 'INVALID_ROBOT_STATE', 'joint names; expected',
                                             True, mark)) if with_flood else ''), flush=True)
            bad_oversize = [a for a in oversize_answers if a != '-17']
            if wrong or bad_oversize:
                failures.append('refusals')
                print(f'  wrong answers: {wrong[:3]} {bad_oversize[:3]}')

        # 3. one oversize request, idle node
        if 'oversize' in steps:
            time.sleep(1.0)        # the flood's last requests are answered by now
            mark = _log_size(log)
            codes, round_trips = [], []
            for _ in range(3 if args.quick else 10):
                response, dt = clients[0].call(
                    oversize_request(names, q_start, args.oversize_names), 30.0)
                codes.append(None if response is None else response.error_code.val)
                round_trips.append(dt)
                time.sleep(0.2)
            code = next((c for c in codes if c != -17), -17)
            print(f'{args.oversize_names} joint names, one request at a time: codes '
                  f'{sorted(set(map(str, codes)))}, round trip {_ms(round_trips)}: '
                  f'{"" if response is None else response.message[:100]}', flush=True)
            if log is not None:
                print('  in the node, from arrival to answer: ' + _ms(node_times_ms(
                    log, 'INVALID_ROBOT_STATE', 'joint names; expected', True, mark)), flush=True)
                print('  from the client\'s write (the middleware\'s timestamp) to answer: '
                      + _ms(node_times_ms(log, 'INVALID_ROBOT_STATE', 'joint names; expected',
                                          offset=mark, since_sent=True)), flush=True)
            big = oversize_request(names, q_start, args.oversize_names)
            print(f'  rclpy\'s conversion of that request alone, in this process now: '
                  f'{_ms(conversion_times(big))}', flush=True)
            for label, times in conversion_breakdown(names, q_start,
                                                     args.oversize_names).items():
                print(f'    {label}: {_ms(times)}', flush=True)
            if code != -17:
                failures.append('oversize')

        # 4. tiny scaling factors
        if 'scaling' in steps:
            rss0 = rss_mb(pid) if pid is not None else math.nan
            response, dt = clients[0].call(plan_request(
                names, q_start, q_goal, planner_id='RRTConnect', budget_s=5.0, seed=3,
                scaling=1e-6), 60.0)
            rss1 = rss_mb(pid) if pid is not None else math.nan
            if response is None:
                failures.append('scaling')
                print('velocity scaling 1e-6: no answer')
            else:
                after_planning = dt - response.metrics.planning_time
                print(f'velocity scaling 1e-6: code {response.error_code.val}, '
                      f'{len(response.trajectory.points)} points, answered {after_planning:.2f} s '
                      f'after planning ({dt:.2f} s round trip), planner RSS {rss0:.0f} → '
                      f'{rss1:.0f} MB ({rss1 - rss0:+.1f} MB)', flush=True)
                if response.error_code.val not in (1, -2):
                    failures.append('scaling')
        if log is not None:
            print('in the node (from its callback to the answer, the log): unknown planner '
                  f'{_ms(node_times_ms(log, "INVALID_GROUP_NAME", "planner_id="))}; '
                  f'{args.oversize_names} names '
                  f'{_ms(node_times_ms(log, "INVALID_ROBOT_STATE", "joint names; expected"))}',
                  flush=True)
    finally:
        for c in clients:
            c.close()
    print('hdrrt_probe: ' + ('every request answered with an expected code' if not failures
                             else f'FAILED: {failures}'))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())

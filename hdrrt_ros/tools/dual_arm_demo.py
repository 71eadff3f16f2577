r"""The product's main job end to end: plan the dual-arm assembly task over ROS 2 and score it.

Starts the planner and the evaluator nodes as separate processes, waits for
their services, calls ``/planner/plan`` (``hdrrt_interfaces/srv/PlanPath``)
from this process for the assembly task of ``config/assembly_task.yaml`` with
HD-RRT* in the whole joint space C and in the synergy subspace B_k (short
budgets; the paper's 100 s / 10 s belong to the benchmark), lets the
evaluator score each planned trajectory (its ``~/human_likeness`` topic, fed
by the planner's ``~/planned_trajectory``, and its ``~/evaluate`` service),
prints a table, writes pictures (stick-figure snapshots of the paths like
Fig. 6 of [1], joint trajectories), the received trajectories
(``trajectories.npz``), a 3D viewer of both paths that opens in a browser
without a server (``viewer.html``, see ``hdrrt_view``) and shuts everything
down.

Usage::

    hdrrt_demo [--c-budget 10] [--bk-budget 5] [--seed 2] [--planner ID] [--out results/demo]

The ROS domain is ``ROS_DOMAIN_ID`` when set, else one derived from the
process id (so that a demo never talks to other ROS processes on the
machine). Exit code 0 when both plans succeed and are scored, 1 otherwise,
2 on bad arguments or when a node does not start.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
import math
import os
from pathlib import Path
import signal
import subprocess
import sys
import threading
import time
from typing import Sequence

import numpy as np

__all__ = ['main', 'DemoCase', 'DemoResult']

PLANNER = 'planner'
EVALUATOR = 'evaluator'


@dataclass(frozen=True)
class DemoCase:
    """One planning request of the demo."""

    label: str
    space: str
    budget_s: float


@dataclass
class DemoResult:
    """What one case produced."""

    case: DemoCase
    code: int = 0
    code_name: str = ''
    message: str = ''
    metrics: dict = field(default_factory=dict)
    trajectory: object = None
    q_p_service: float = math.nan
    q_p_topic: float = math.nan
    wall_s: float = math.nan


def _log(text: str) -> None:
    print(text, flush=True)


def _start_node(module: str, params: Path, log_path: Path) -> subprocess.Popen:
    """Start a node module of this package as a child process (its output to log_path)."""
    cmd = [sys.executable, '-m', module, '--ros-args', '--params-file', str(params)]
    log = open(log_path, 'w', encoding='utf-8')
    env = dict(os.environ, PYTHONUNBUFFERED='1')
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env,
                            start_new_session=True)


def _stop(processes: dict[str, subprocess.Popen], timeout_s: float = 10.0) -> dict[str, int]:
    """SIGINT every child, wait, SIGKILL stragglers; return their exit codes."""
    for proc in processes.values():
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
    codes = {}
    deadline = time.monotonic() + timeout_s
    for name, proc in processes.items():
        try:
            codes[name] = proc.wait(max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            proc.kill()
            codes[name] = proc.wait()
    return codes


def _joint_state(names: Sequence[str], q: np.ndarray):
    from sensor_msgs.msg import JointState
    return JointState(name=list(names), position=[float(v) for v in q])


def _table(results: Sequence[DemoResult]) -> list[str]:
    rows = ['| case | result | planning time [s] | first solution [s] | iterations | '
            'length [rad] | cost c_P | Q_P (evaluate) | Q_P (topic) |',
            '|---|---|---|---|---|---|---|---|---|']
    for r in results:
        m = r.metrics

        def f(key: str, fmt: str = '{:.3f}') -> str:
            v = m.get(key, math.nan)
            return 'n/a' if v is None or (isinstance(v, float) and math.isnan(v)) \
                else fmt.format(v)
        rows.append(f'| {r.case.label} | {r.code_name} | {f("planning_time")} | '
                    f'{f("time_to_first_solution")} | {f("iterations", "{:d}")} | '
                    f'{f("path_length")} | {f("path_cost")} | '
                    f'{"n/a" if math.isnan(r.q_p_service) else f"{r.q_p_service:.3f}"} | '
                    f'{"n/a" if math.isnan(r.q_p_topic) else f"{r.q_p_topic:.3f}"} |')
    return rows


def _demonstration_figure(task, robot, boxes, out: Path) -> Path | None:
    """Draw the demonstration the task's start and goal come from, human beside robot."""
    import yaml

    from ..core.errors import HdrrtError
    from ..io.resources import find_share_file
    from ..viewer.motions import load_bag_motion
    from .dual_arm_figures import demonstration_snapshots
    source = (yaml.safe_load(Path(task.path).read_text(encoding='utf-8')) or {}).get(
        'start_goal_source')
    if not source:
        return None
    try:
        motion = load_bag_motion(find_share_file(f'bags/demonstrations/{source}/metadata.yaml'
                                                 ).parent)
    except (HdrrtError, OSError, ValueError, KeyError) as err:
        _log(f'  no demonstration picture ({source}): {err}')
        return None
    if motion.human is None:
        return None
    index = [list(motion.joint_names).index(n) for n in robot.joint_names]
    return demonstration_snapshots(
        robot, motion.positions[:, index], motion.human.points, out,
        scale=motion.human.scale, boxes=boxes,
        title=f'demonstration {source}: the human (orange) beside the robot it is mapped '
              'onto (blue), at key frames; table in grey')


def run(args: argparse.Namespace) -> int:
    """Run the demo; see the module docstring."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from hdrrt_interfaces.msg import HumanLikeness
    from hdrrt_interfaces.srv import EvaluatePath, PlanPath

    from ..robot.scene import load_assembly_task
    from ..pipeline.error_codes import ErrorCode
    from ..io.resources import find_share_file
    from ..nodes.messages import path_from_trajectory
    from .dual_arm_figures import dual_arm_snapshots, joint_trajectory_figure
    from ..core.errors import HdrrtError
    from ..viewer.session import write_viewer_html

    os.environ.setdefault('ROS_DOMAIN_ID', str(1 + os.getpid() % 100))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    task = load_assembly_task()
    robot = task.scene.robot
    names = list(robot.joint_names)
    _log(f'dual-arm demo: task {task.name} ({task.path.name}, sha256 {task.sha256[:12]}…), '
         f'ROS_DOMAIN_ID={os.environ["ROS_DOMAIN_ID"]}, outputs in {out}/')
    processes = {
        PLANNER: _start_node('hdrrt_ros.nodes.planner_node',
                             find_share_file('config/planner.yaml'), out / 'planner.log'),
        EVALUATOR: _start_node('hdrrt_ros.nodes.evaluator_node',
                               find_share_file('config/evaluator.yaml'), out / 'evaluator.log'),
    }
    _log(f'started planner (pid {processes[PLANNER].pid}) and evaluator '
         f'(pid {processes[EVALUATOR].pid}); logs: {out}/planner.log, {out}/evaluator.log')
    context = rclpy.Context()
    rclpy.init(context=context, args=[])
    node = rclpy.create_node('dual_arm_demo', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    scored: dict[tuple[int, int], float] = {}
    lock = threading.Lock()

    def on_likeness(msg: HumanLikeness) -> None:
        with lock:
            scored[(msg.trajectory_stamp.sec, msg.trajectory_stamp.nanosec)] = msg.human_likeness

    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    node.create_subscription(HumanLikeness, f'/{EVALUATOR}/human_likeness', on_likeness, qos)
    plan = node.create_client(PlanPath, f'/{PLANNER}/plan')
    evaluate = node.create_client(EvaluatePath, f'/{EVALUATOR}/evaluate')
    results: list[DemoResult] = []
    status = 0
    try:
        deadline = time.monotonic() + args.start_timeout
        for client, what in ((plan, 'planner'), (evaluate, 'evaluator')):
            while not client.wait_for_service(timeout_sec=1.0):
                dead = [n for n, p in processes.items() if p.poll() is not None]
                if dead or time.monotonic() > deadline:
                    why = f'{dead} exited' if dead else f'no answer in {args.start_timeout:g} s'
                    _log(f'error: the {what} service is not available ({why}); see the logs '
                         f'in {out}/')
                    return 2
                _log(f'  waiting for the {what} …')
        name = args.planner or 'HD-RRT*'
        cases = [DemoCase(f'{name} in C', 'full', args.c_budget),
                 DemoCase(f'{name} in B_k', 'synergy', args.bk_budget)]
        for case in cases:
            request = PlanPath.Request(
                start=_joint_state(names, task.q_start), goal=_joint_state(names, task.q_goal),
                planner_id=args.planner, planning_space=case.space,
                allowed_planning_time=float(case.budget_s), stop_at_first_solution=False,
                max_velocity_scaling_factor=1.0, max_acceleration_scaling_factor=1.0,
                seed=int(args.seed))
            _log(f'planning: {case.label}, budget {case.budget_s:g} s …')
            t0 = time.monotonic()
            future = plan.call_async(request)
            last = t0
            while not future.done():
                executor.spin_once(timeout_sec=0.1)
                if time.monotonic() - last > 2.0:
                    last = time.monotonic()
                    _log(f'  … {last - t0:.0f} s')
                if time.monotonic() - t0 > case.budget_s + args.answer_slack:
                    _log(f'error: no answer {args.answer_slack:g} s after the budget')
                    return 1
            response = future.result()
            result = DemoResult(case, code=int(response.error_code.val),
                                wall_s=time.monotonic() - t0, message=response.message)
            try:
                result.code_name = ErrorCode(result.code).name
            except ValueError:
                result.code_name = str(result.code)
            m = response.metrics
            result.metrics = {k: getattr(m, k) for k in m.get_fields_and_field_types()}
            results.append(result)
            _log(f'  {result.code_name}: {response.message}')
            if result.code != ErrorCode.SUCCESS:
                status = 1
                continue
            result.trajectory = response.trajectory
            answer = evaluate.call_async(EvaluatePath.Request(trajectory=response.trajectory))
            while not answer.done():
                executor.spin_once(timeout_sec=0.1)
            ev = answer.result()
            if ev.error_code.val == ErrorCode.SUCCESS:
                result.q_p_service = float(ev.human_likeness)
            else:
                _log(f'  evaluate: {ev.message}')
                status = 1
            stamp = (response.trajectory.header.stamp.sec,
                     response.trajectory.header.stamp.nanosec)
            wait_until = time.monotonic() + 10.0
            while time.monotonic() < wait_until:
                with lock:
                    if stamp in scored:
                        result.q_p_topic = scored[stamp]
                        break
                executor.spin_once(timeout_sec=0.1)
            if math.isnan(result.q_p_topic):
                _log('  no HumanLikeness message for this trajectory within 10 s')
                status = 1
        _log('')
        for line in _table(results):
            _log(line)
        paths, timed, arrays = {}, {}, {}
        for i, r in enumerate(results):
            if r.trajectory is None:
                continue
            times, positions = path_from_trajectory(r.trajectory, names)
            velocities = np.array([p.velocities for p in r.trajectory.points])
            paths[r.case.label] = positions
            timed[r.case.label] = (times, positions, velocities)
            arrays.update({f'case{i}_times': times, f'case{i}_positions': positions,
                           f'case{i}_velocities': velocities,
                           f'case{i}_q_p': np.array([r.q_p_service, r.q_p_topic])})
        # the planned trajectories as received, for checks outside this tool
        np.savez(out / 'trajectories.npz', joint_names=np.array(names),
                 labels=np.array([r.case.label for r in results]), **arrays)
        if paths:
            table = next((o for o in task.scene.obstacles if o.name == 'table'), None)
            boxes = [] if table is None or table.kind != 'box' else \
                [(table.placement[:3, 3], np.asarray(table.size))]
            fig = dual_arm_snapshots(robot, paths, out / 'assembly_snapshots.png', boxes=boxes,
                                     title=f'assembly task ({task.name}): planned paths, '
                                           'start dark → goal light')
            traj = joint_trajectory_figure(timed, names, out / 'assembly_trajectories.png',
                                           velocity_limit=robot.velocity_limit)
            demo = _demonstration_figure(task, robot, boxes, out / 'demonstration_snapshots.png')
            _log(f'\npictures: {fig}, {traj}' + (f', {demo}' if demo else ''))
            try:
                viewer = write_viewer_html(out / 'viewer.html', [out / 'trajectories.npz'])
            except (HdrrtError, OSError, ValueError) as err:
                _log(f'error: no 3D viewer file: {err}')
                status = 1
            else:
                _log(f'3D viewer: {viewer} (open it in a browser, no server needed; or serve '
                     f'it: python -m hdrrt_ros.tools.view {out / "trajectories.npz"})')
        (out / 'demo.md').write_text('\n'.join(_table(results)) + '\n', encoding='utf-8')
        _log(f'table: {out / "demo.md"}')
    finally:
        node.destroy_node()
        rclpy.shutdown(context=context)
        codes = _stop(processes)
        _log(f'nodes stopped (exit codes: planner {codes[PLANNER]}, evaluator '
             f'{codes[EVALUATOR]})')
    return status


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_demo`` console script."""
    ap = argparse.ArgumentParser(prog='hdrrt_demo', description=__doc__.split('\n\n')[0])
    ap.add_argument('--c-budget', type=float, default=10.0, help='planning time in C [s]')
    ap.add_argument('--bk-budget', type=float, default=5.0, help='planning time in B_k [s]')
    ap.add_argument('--seed', type=int, default=2,
                    help='seed of both plans (README: success rates over seeds 1-10)')
    ap.add_argument('--planner', default='',
                    help="planner id ('' = HD-RRT*; OMPL baselines: RRTConnect, RRT, ...)")
    ap.add_argument('--out', default='results/demo', help='output folder')
    ap.add_argument('--start-timeout', type=float, default=60.0,
                    help='time the nodes get to offer their services [s]')
    ap.add_argument('--answer-slack', type=float, default=30.0,
                    help='time after the budget a plan answer may take [s]')
    args = ap.parse_args(argv)
    for name in ('c_budget', 'bk_budget', 'start_timeout', 'answer_slack'):
        if not getattr(args, name) > 0:
            ap.error(f'--{name.replace("_", "-")} must be > 0')
    return run(args)


if __name__ == '__main__':
    sys.exit(main())

r"""Load and latency test of the recorder node: 120 Hz tracker pairs in, mapped states out.

Publishes N seconds of tracker samples (both wrists, both elbows and the
gloves, all stamped with the publish time) taken from a raw tracker bag
(``hdrrt_bvh2bag``) or a BVH file, receives the recorder's mapped
``sensor_msgs/JointState`` messages and reports how many sample pairs were
mapped and published and the latency from the publish stamp to the reception
of the mapped message (percentiles). The recorder's header stamp is the
trackers' stamp, so latency = receive time − header stamp on one clock.

The trial is played forward and backward (ping-pong) when N exceeds its
length, so the motion stays continuous. With ``--start-recorder`` the script
starts the recorder as a child process (calibration from the source), else it
assumes one is running; ``--record`` also records a bag during the run.

Exit code 0 when the load bars hold (≥ 99 % of the pairs mapped and
published, p99 latency ≤ 20 ms), 3 when not, 2 on errors.

Usage::

    hdrrt_recorder_load bags/raw/62_01 --duration 30 --start-recorder --record \
        --output-dir /tmp/recordings
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
import os
from pathlib import Path
import signal
import subprocess
import sys
import tempfile
import threading
import time
from typing import Any, Sequence

import numpy as np
import yaml

from ..core.errors import HdrrtError
from ..core.space import SIDES

__all__ = ['TrackerTrial', 'LoadResult', 'load_trial', 'pose_message', 'glove_message',
           'process_cpu_s', 'run_load', 'start_recorder', 'main']

PARTS = ('wrist', 'elbow')
MIN_MAPPED_FRACTION = 0.99
MAX_P99_LATENCY_S = 0.020


@dataclass(frozen=True, eq=False)
class TrackerTrial:
    """Tracker samples of one trial in the thorax frame.

    Attributes
    ----------
    name : str
        Trial name (bag directory or BVH stem).
    times_s : ndarray of shape (n_samples,)
        Sample times from the first sample [s].
    positions : dict of str to ndarray of shape (n_samples, 3)
        ``'left_wrist'``, ``'left_elbow'``, … positions [m].
    quaternions_xyzw : dict of str to ndarray of shape (n_samples, 4)
        Orientations (unit, scalar last) of the same keys.
    calibration : dict
        Subject calibration (:meth:`Calibration.to_mapping` layout).
    frame_id : str
        Frame of the poses (``thorax``).
    """

    name: str
    times_s: np.ndarray
    positions: dict[str, np.ndarray]
    quaternions_xyzw: dict[str, np.ndarray]
    calibration: dict
    frame_id: str = 'thorax'

    @property
    def n_samples(self) -> int:
        """Return the number of samples."""
        return int(self.times_s.shape[0])

    @property
    def rate_hz(self) -> float:
        """Return the mean sample rate [Hz]."""
        if self.n_samples < 2:
            return 0.0
        return float((self.n_samples - 1) / (self.times_s[-1] - self.times_s[0]))

    def write_calibration(self, path: str | os.PathLike[str]) -> Path:
        """Write the calibration file of the recorder (``calibration_file``); return it.

        The bag stores the calibration in the calibration file format
        (:meth:`~hdrrt_ros.capture.mapping.Calibration.to_mapping`); it is
        validated and written as is.
        """
        from ..capture.calibration import Calibration
        calibration = Calibration.from_mapping(self.calibration,
                                               where=f'{self.name} calibration')
        out = Path(path)
        calibration.to_yaml(out)
        return out


def load_trial(source: str | os.PathLike[str]) -> TrackerTrial:
    """Read the tracker samples and calibration of a raw tracker bag or a BVH file.

    Raises
    ------
    HdrrtError
        The bag lacks a wrist topic or the calibration, or the BVH is malformed.
    """
    from ..io.bags import bag_topics, read_custom_metadata, read_poses
    from ..io.errors import BagDataError
    path = Path(source)
    positions: dict[str, np.ndarray] = {}
    quats: dict[str, np.ndarray] = {}
    if path.is_dir():
        topics = bag_topics(path)
        times = None
        frame = 'thorax'
        for side in SIDES:
            for part in PARTS:
                topic = f'/tracker/{side}_{part}'
                if topic not in topics and part == 'elbow':
                    continue
                series = read_poses(path, topic)
                if times is None:
                    times, frame = series.times_s, series.frame_id
                elif series.times_s.shape != times.shape:
                    raise BagDataError(f'{path}: {topic} has {series.times_s.size} samples, '
                                       f'the left wrist {times.size}; expected one per sample')
                positions[f'{side}_{part}'] = series.positions
                quats[f'{side}_{part}'] = series.quaternions_xyzw
        text = read_custom_metadata(path).get('hdrrt_ros/calibration')
        if not text:
            raise BagDataError(f'{path}: no hdrrt_ros/calibration in the custom data; '
                               f'expected a raw tracker bag written by bvh2bag')
        assert times is not None
        return TrackerTrial(path.name, times - times[0], positions, quats,
                            yaml.safe_load(text), frame)
    from scipy.spatial.transform import Rotation

    from ..capture.motion import load_arm_motion
    from .bvh2bag import calibration_of
    motion = load_arm_motion(path)
    for side in SIDES:
        arm = motion.arms[side]
        positions[f'{side}_wrist'] = np.asarray(arm.wrist)
        quats[f'{side}_wrist'] = Rotation.from_matrix(arm.hand_rotation).as_quat()
        positions[f'{side}_elbow'] = np.asarray(arm.elbow)
        quats[f'{side}_elbow'] = np.tile([0.0, 0.0, 0.0, 1.0], (motion.n_samples, 1))
    return TrackerTrial(motion.trial, np.asarray(motion.times), positions, quats,
                        calibration_of(motion))


def pose_message(stamp_ns: int, frame_id: str, position: Any, quaternion_xyzw: Any) -> Any:
    """Build a ``geometry_msgs/msg/PoseStamped`` (rclpy message)."""
    from geometry_msgs.msg import PoseStamped
    msg = PoseStamped()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(int(stamp_ns), 10**9)
    msg.header.frame_id = frame_id
    p = msg.pose.position
    p.x, p.y, p.z = (float(v) for v in position)
    o = msg.pose.orientation
    o.x, o.y, o.z, o.w = (float(v) for v in quaternion_xyzw)
    return msg


def glove_message(stamp_ns: int) -> Any:
    """Build a glove ``sensor_msgs/msg/JointState`` without joints (the CMU data has none)."""
    from sensor_msgs.msg import JointState
    msg = JointState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(int(stamp_ns), 10**9)
    return msg


def ping_pong(n_samples: int, n_out: int) -> np.ndarray:
    """Return sample indices playing 0 … n−1 … 0 … repeatedly, ``n_out`` of them."""
    if n_samples < 2:
        return np.zeros(n_out, dtype=int)
    period = 2 * (n_samples - 1)
    k = np.arange(n_out) % period
    return np.where(k < n_samples, k, period - k)


@dataclass
class LoadResult:
    """Outcome of :func:`run_load`.

    Attributes
    ----------
    sent : int
        Sample pairs published.
    received : int
        Mapped joint states received whose stamp is one of the sent pairs'.
    latencies_s : ndarray of shape (received,)
        Receive time − header stamp of each [s].
    recorder_latencies_s : ndarray of shape (received,)
        Source timestamp of each mapped message (when the recorder published it,
        from DDS) − header stamp [s]: the recorder's share of the latency.
    publish_lag_s : ndarray of shape (sent,)
        How late each pair was published against its 120 Hz schedule [s].
    recording : str
        The recorder's stop_recording answer ('' when not recording).
    joint_names : tuple of str
        Names of the received joint states.
    recorder_cpu_s : float
        CPU time (user + system, all threads) of the recorder from the first
        pair to the end of the settle time [s]; NaN without ``recorder_pid``.
    """

    sent: int = 0
    received: int = 0
    latencies_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    recorder_latencies_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    publish_lag_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    recording: str = ''
    joint_names: tuple[str, ...] = ()
    recorder_cpu_s: float = float('nan')

    @property
    def mapped_fraction(self) -> float:
        """Return received / sent."""
        return self.received / self.sent if self.sent else 0.0

    def percentile_ms(self, q: float, recorder_only: bool = False) -> float:
        """Return the q-th latency percentile [ms] (NaN without data)."""
        values = self.recorder_latencies_s if recorder_only else self.latencies_s
        if values.size == 0:
            return float('nan')
        return float(np.percentile(values, q) * 1e3)

    @property
    def passed(self) -> bool:
        """Return whether the load bars hold (mapped fraction and p99 latency)."""
        return (self.mapped_fraction >= MIN_MAPPED_FRACTION
                and self.percentile_ms(99) <= MAX_P99_LATENCY_S * 1e3)

    def report(self) -> str:
        """Return the printed report."""
        lag = self.publish_lag_s
        lines = [
            f'sent {self.sent} pairs, received {self.received} mapped joint states '
            f'({100 * self.mapped_fraction:.2f} %; bar >= {100 * MIN_MAPPED_FRACTION:g} %)',
            'latency publish stamp -> mapped message received [ms]: ' + ', '.join(
                f'p{q:g} {self.percentile_ms(q):.2f}' for q in (50, 90, 99, 99.9))
            + f', max {self.percentile_ms(100):.2f} (bar p99 <= {MAX_P99_LATENCY_S * 1e3:g})',
            'of which publish stamp -> recorder published (DDS source stamp) [ms]: ' + ', '.join(
                f'p{q:g} {self.percentile_ms(q, True):.2f}' for q in (50, 90, 99, 99.9))
            + f', max {self.percentile_ms(100, True):.2f}',
            f'publisher lag behind schedule [ms]: p50 {np.percentile(lag, 50) * 1e3:.2f}, '
            f'p99 {np.percentile(lag, 99) * 1e3:.2f}, max {lag.max() * 1e3:.2f}'
            if lag.size else 'publisher lag: no samples',
        ]
        if self.recorder_cpu_s == self.recorder_cpu_s and self.sent:
            lines.append(f'recorder CPU during the run: {self.recorder_cpu_s:.2f} s, '
                         f'{1e3 * self.recorder_cpu_s / self.sent:.3f} ms per pair')
        if self.recording:
            lines.append(f'recording: {self.recording}')
        lines.append('PASS' if self.passed else 'FAIL')
        return '\n'.join(lines)


def _call(client: Any, timeout_s: float) -> Any:
    from std_srvs.srv import Trigger
    if not client.wait_for_service(timeout_sec=timeout_s):
        raise TimeoutError(f'service {client.srv_name} not available after {timeout_s:g} s')
    future = client.call_async(Trigger.Request())
    deadline = time.monotonic() + timeout_s
    while not future.done():
        if time.monotonic() > deadline:
            raise TimeoutError(f'service {client.srv_name} did not answer in {timeout_s:g} s')
        time.sleep(0.005)
    return future.result()


def run_load(trial: TrackerTrial, *, duration_s: float, rate_hz: float = 120.0,
             node_name: str = 'recorder', publish_topic: str = '/demonstration/joint_states',
             record: bool = False, discovery_timeout_s: float = 20.0,
             settle_s: float = 1.0, context: Any = None,
             recorder_pid: int | None = None) -> LoadResult:
    """Publish ``duration_s`` of tracker pairs at ``rate_hz`` and measure the recorder.

    rclpy must be initialised (``context`` or the default one). The calling
    thread publishes the pairs on a fixed schedule (messages built beforehand,
    stamped with the wall clock when sent); an executor in a background thread
    receives the mapped states.

    Parameters
    ----------
    trial : TrackerTrial
        Samples to send (played forward and backward when too short).
    duration_s : float
        Seconds of data to send [s].
    rate_hz : float
        Pair rate [Hz].
    node_name : str
        Name of the recorder (its services are ``/<node_name>/start_recording``, …).
    publish_topic : str
        The recorder's ``publish_topic``.
    record : bool
        Record a bag during the run (start before, stop after).
    discovery_timeout_s, settle_s : float
        Longest wait for the recorder; wait after the last pair [s].
    context : rclpy.Context, optional
        Context of the measuring node.
    recorder_pid : int, optional
        Process id of the recorder: its CPU time from the first pair to the end
        of the settle time is reported (``recorder_cpu_s``).
    """
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import JointState
    from std_srvs.srv import Trigger

    node = rclpy.create_node('recorder_load', context=context)
    qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
    pubs = {f'{s}_{p}': node.create_publisher(PoseStamped, f'/tracker/{s}_{p}', qos)
            for s in SIDES for p in PARTS if f'{s}_{p}' in trial.positions}
    gloves = {s: node.create_publisher(JointState, f'/glove/{s}', qos) for s in SIDES}
    received: dict[int, tuple[int, int]] = {}
    names: list[tuple[str, ...]] = []

    def mapped_callback(msg: JointState, info: Any) -> None:
        t = time.time_ns()
        received[msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec] = (
            t, int(info.get('source_timestamp', 0)))
        if not names:
            names.append(tuple(msg.name))

    node.create_subscription(JointState, publish_topic, mapped_callback, 1000)
    start = node.create_client(Trigger, f'/{node_name}/start_recording')
    stop = node.create_client(Trigger, f'/{node_name}/stop_recording')
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    result = LoadResult()
    try:
        deadline = time.monotonic() + discovery_timeout_s
        while not (all(p.get_subscription_count() > 0 for p in pubs.values())
                   and node.count_publishers(publish_topic) > 0):
            if time.monotonic() > deadline:
                raise TimeoutError(f'no recorder after {discovery_timeout_s:g} s: tracker '
                                   f'topics or {publish_topic} not matched')
            time.sleep(0.05)
        time.sleep(0.2)
        if record:
            answer = _call(start, discovery_timeout_s)
            if not answer.success:
                raise HdrrtError(f'start_recording refused: {answer.message}')
        n = max(1, int(round(duration_s * rate_hz)))
        order = ping_pong(trial.n_samples, n)
        sent_stamps = np.zeros(n, dtype=np.int64)
        lag = np.zeros(n)
        period_ns = int(round(1e9 / rate_hz))
        # messages built once (the publisher thread only stamps and sends them)
        poses = {key: [pose_message(0, trial.frame_id, trial.positions[key][i],
                                    trial.quaternions_xyzw[key][i])
                       for i in range(trial.n_samples)] for key in pubs}
        glove = glove_message(0)
        cpu_start = process_cpu_s(recorder_pid) if recorder_pid is not None else float('nan')
        t0 = time.monotonic_ns() + 50_000_000
        for k in range(n):
            due = t0 + k * period_ns
            wait = (due - time.monotonic_ns()) / 1e9
            if wait > 0:
                time.sleep(wait)
            lag[k] = (time.monotonic_ns() - due) / 1e9
            stamp = time.time_ns()
            sec, nanosec = divmod(stamp, 10**9)
            i = int(order[k])
            glove.header.stamp.sec, glove.header.stamp.nanosec = sec, nanosec
            for side in SIDES:
                for part in PARTS:
                    key = f'{side}_{part}'
                    if key in pubs:
                        msg = poses[key][i]
                        msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
                        pubs[key].publish(msg)
                gloves[side].publish(glove)
            sent_stamps[k] = stamp
        time.sleep(settle_s)
        if recorder_pid is not None:
            result.recorder_cpu_s = process_cpu_s(recorder_pid) - cpu_start
        if record:
            answer = _call(stop, discovery_timeout_s)
            result.recording = answer.message if answer.success else \
                f'stop_recording refused: {answer.message}'
        got = [received[s] for s in sent_stamps.tolist() if s in received]
        stamps = np.array([s for s in sent_stamps.tolist() if s in received], dtype=np.int64)
        result.sent = n
        result.received = len(got)
        result.latencies_s = (np.array([g[0] for g in got], dtype=np.int64) - stamps) / 1e9
        result.recorder_latencies_s = (np.array([g[1] for g in got], dtype=np.int64)
                                       - stamps) / 1e9
        result.publish_lag_s = lag
        result.joint_names = names[0] if names else ()
        return result
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()


def process_cpu_s(pid: int) -> float:
    """Return the CPU time (user + system) of a process from /proc [s]; NaN elsewhere."""
    try:
        fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')
    except (OSError, IndexError, ValueError):
        return float('nan')


def start_recorder(calibration_file: str | os.PathLike[str],
                   output_dir: str | os.PathLike[str], *,
                   params_file: str | os.PathLike[str] | None = None,
                   extra_args: Sequence[str] = (), env: dict[str, str] | None = None,
                   stdout: Any = None, stderr: Any = None) -> subprocess.Popen:
    """Start ``python -m hdrrt_ros.nodes.recorder_node`` as a child process.

    The command is ``… --ros-args [--params-file F] -p recording.calibration_file:=…
    -p recording.output_dir:=… extra_args…`` (``-p`` overrides the parameter file).
    """
    cmd = [sys.executable, '-m', 'hdrrt_ros.nodes.recorder_node', '--ros-args',
           *(['--params-file', str(params_file)] if params_file is not None else []),
           '-p', f'recording.calibration_file:={calibration_file}',
           '-p', f'recording.output_dir:={output_dir}',
           *extra_args]
    return subprocess.Popen(cmd, env=env if env is not None else dict(os.environ),
                            stdout=stdout, stderr=stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_recorder_load`` console script; return the exit code."""
    ap = argparse.ArgumentParser(prog='hdrrt_recorder_load', description=__doc__.split('\n\n')[0])
    ap.add_argument('source', type=Path, help='raw tracker bag directory or BVH file')
    ap.add_argument('--duration', type=float, default=10.0, help='seconds of data to send')
    ap.add_argument('--rate', type=float, default=120.0, help='sample pair rate [Hz]')
    ap.add_argument('--start-recorder', action='store_true',
                    help='start the recorder as a child process (else assume it runs)')
    ap.add_argument('--record', action='store_true', help='record a bag during the run')
    ap.add_argument('--output-dir', type=Path, default=None,
                    help='bag folder of a started recorder (default: a temporary folder)')
    ap.add_argument('--node-name', default='recorder', help='name of a running recorder')
    ap.add_argument('--publish-topic', default='/demonstration/joint_states',
                    help="the recorder's publish_topic")
    ap.add_argument('--save', type=Path, default=None,
                    help='write the per-pair latencies to this .npz file')
    ap.add_argument('--params-file', type=Path, default=None,
                    help='parameter file of a started recorder (e.g. config/recorder.yaml)')
    ap.add_argument('--recorder-arg', action='append', default=[],
                    help='extra --ros-args argument for a started recorder (repeatable)')
    args = ap.parse_args(argv)
    if not (args.duration > 0 and args.rate > 0):
        print('recorder_load: --duration and --rate must be > 0', file=sys.stderr)
        return 2
    import rclpy
    child = None
    tmp = tempfile.TemporaryDirectory(prefix='recorder_load-')
    try:
        trial = load_trial(args.source)
        print(f'{trial.name}: {trial.n_samples} samples at {trial.rate_hz:.1f} Hz, sending '
              f'{args.duration:g} s at {args.rate:g} Hz', flush=True)
        if args.start_recorder:
            calib = trial.write_calibration(Path(tmp.name) / 'calibration.yaml')
            out = args.output_dir or Path(tmp.name) / 'bags'
            child = start_recorder(calib, out, params_file=args.params_file,
                                   extra_args=args.recorder_arg)
        rclpy.init()
        try:
            result = run_load(trial, duration_s=args.duration, rate_hz=args.rate,
                              node_name=args.node_name, publish_topic=args.publish_topic,
                              record=args.record,
                              recorder_pid=child.pid if child is not None else None)
        finally:
            rclpy.try_shutdown()
        print(result.report(), flush=True)
        if args.save is not None:
            np.savez(args.save, sent=result.sent, latencies_s=result.latencies_s,
                     recorder_latencies_s=result.recorder_latencies_s,
                     publish_lag_s=result.publish_lag_s)
        return 0 if result.passed else 3
    except (HdrrtError, OSError, TimeoutError) as err:
        print(f'recorder_load: {err}', file=sys.stderr)
        return 2
    finally:
        if child is not None:
            child.send_signal(signal.SIGINT)
            try:
                child.wait(timeout=20)
            except subprocess.TimeoutExpired:
                child.kill()
            print(f'recorder exited with code {child.returncode}', flush=True)
        tmp.cleanup()


if __name__ == '__main__':
    sys.exit(main())

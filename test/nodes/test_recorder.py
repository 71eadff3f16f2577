"""Recorder node: end-to-end runs with real rclpy processes, parameters and signals.

The end-to-end tests start ``python -m hdrrt_ros.nodes.recorder_node`` as a child
process (with this test process's ROS_DOMAIN_ID, see conftest.py), publish the
tracker poses of a real CMU trial (a raw tracker bag written by bvh2bag), call
the Trigger services and check the published joint states against the offline
mapping of the same samples and the recorded bag. Every wait is on an event, with a
generous deadline: the tests assert behaviour, never timing (the ROS-free parts are
tested in test/capture/test_live.py).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest
import yaml

from hdrrt_ros.capture.live import RecorderError
from hdrrt_ros.core.errors import HdrrtError
from hdrrt_ros.nodes.recorder_node import DEMONSTRATION_TOPIC
from hdrrt_ros.nodes.runtime import EXIT_CONFIGURATION_ERROR

#: The CMU motion capture shipped with the package (gzip-compressed BVH files).
DATA = Path(__file__).resolve().parents[2] / 'data' / 'mocap'
REPO = Path(__file__).resolve().parents[2]
TRIAL = '79_08'
SIDES = ('left', 'right')
MS = 1_000_000
STARTUP_TIMEOUT_S = 30.0
EXIT_TIMEOUT_S = 60.0
EVENT_TIMEOUT_S = 120.0   # generous: the machine is shared; a wait ends at its event


# --------------------------------------------------------------------------------------------
# End to end (real processes)
# --------------------------------------------------------------------------------------------


@pytest.fixture(scope='module')
def trial(tmp_path_factory):
    """Write the raw tracker bag of the trial at 120 Hz and load it, with its calibration."""
    from hdrrt_ros.tools.bvh2bag import write_tracker_bag
    from hdrrt_ros.tools.recorder_load import load_trial
    out = tmp_path_factory.mktemp('raw')
    bag, _ = write_tracker_bag(DATA / f'{TRIAL}.bvh.gz', out, 120.0)
    tracker = load_trial(bag)
    calibration = tracker.write_calibration(out / 'calibration.yaml')
    from hdrrt_ros.io.bags import read_poses
    stamps = np.round(read_poses(bag, '/tracker/left_wrist').times_s * 1e9).astype(np.int64)
    return tracker, calibration, stamps


def _offline(calibration: Path, last: int) -> np.ndarray:
    """Map samples 0..last of the trial offline (the whole-trajectory mapping)."""
    from hdrrt_ros.capture.mapping import map_motion
    from hdrrt_ros.capture.motion import load_arm_motion
    from hdrrt_ros.capture.live import LiveMapper
    live = LiveMapper(str(calibration))
    mapped = map_motion(load_arm_motion(DATA / f'{TRIAL}.bvh.gz'), live.robot, live.calibration,
                        live.params, segment=(0, last))
    assert all(mapped.report.sides[s].unreachable == 0 for s in SIDES)
    return np.asarray(mapped.q)


class Recorder:
    """The recorder as a child process, with its console output in files."""

    def __init__(self, tmp: Path, calibration: Path | str, *args: str, name='rec',
                 params_file: Path | None = None) -> None:
        from hdrrt_ros.tools.recorder_load import start_recorder
        env = dict(os.environ)
        env['ROS_DOMAIN_ID'] = os.environ['ROS_DOMAIN_ID']     # set by conftest.py
        env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
        self.out_dir = tmp / 'bags'
        self.log = tmp / f'{name}.log'
        self._log = self.log.open('w')
        self.proc = start_recorder(calibration, self.out_dir, params_file=params_file,
                                   extra_args=args, env=env, stdout=self._log,
                                   stderr=subprocess.STDOUT)

    def wait(self, timeout: float = EXIT_TIMEOUT_S) -> int:
        try:
            return self.proc.wait(timeout=timeout)
        finally:
            self._log.close()

    def stop(self, sig: int = signal.SIGINT) -> int:
        self.proc.send_signal(sig)
        return self.wait()

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(timeout=EXIT_TIMEOUT_S)
        self._log.close()

    def text(self) -> str:
        return self.log.read_text()


class Client:
    """Test-side node: tracker publishers, a mapped-state subscriber, the two services."""

    def __init__(self, context) -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from geometry_msgs.msg import PoseStamped
        from sensor_msgs.msg import JointState
        from std_srvs.srv import Trigger
        self.node = rclpy.create_node('recorder_test', context=context)
        self.pubs = {f'{s}_{p}': self.node.create_publisher(PoseStamped, f'/tracker/{s}_{p}',
                                                            100)
                     for s in SIDES for p in ('wrist', 'elbow')}
        self.gloves = {s: self.node.create_publisher(JointState, f'/glove/{s}', 100)
                       for s in SIDES}
        self.received: list = []
        self.sub = self.node.create_subscription(JointState, DEMONSTRATION_TOPIC,
                                                 self.received.append, 1000)
        self.start = self.node.create_client(Trigger, '/recorder/start_recording')
        self.stop = self.node.create_client(Trigger, '/recorder/stop_recording')
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)

    def spin_until(self, predicate, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > deadline:
                raise AssertionError(f'timed out after {timeout:g} s waiting for {what}')
            self.executor.spin_once(timeout_sec=0.02)

    def wait_for_recorder(self, recorder: Recorder) -> None:
        def ready():
            if recorder.proc.poll() is not None:
                raise AssertionError(f'recorder exited with {recorder.proc.returncode}:\n'
                                     f'{recorder.text()}')
            return (self.start.service_is_ready() and self.stop.service_is_ready()
                    and all(p.get_subscription_count() > 0 for p in self.pubs.values())
                    and self.sub.get_publisher_count() > 0)
        self.spin_until(ready, STARTUP_TIMEOUT_S, 'the recorder to come up')

    def call(self, client):
        from std_srvs.srv import Trigger
        future = client.call_async(Trigger.Request())
        self.spin_until(future.done, 10.0, f'{client.srv_name}')
        return future.result()

    def publish(self, key: str, stamp_ns: int, position, quaternion, frame='thorax') -> None:
        from hdrrt_ros.tools.recorder_load import pose_message
        self.pubs[key].publish(pose_message(stamp_ns, frame, position, quaternion))

    def publish_sample(self, tracker, i: int, stamp_ns: int, **override) -> None:
        """Publish sample i (wrist, elbow and glove per side); override[key] = (p, q, frame)."""
        from hdrrt_ros.tools.recorder_load import glove_message
        for side in SIDES:
            for part in ('wrist', 'elbow'):
                key = f'{side}_{part}'
                p, q, frame = override.get(key, (tracker.positions[key][i],
                                                 tracker.quaternions_xyzw[key][i], 'thorax'))
                self.publish(key, stamp_ns, p, q, frame)
            self.gloves[side].publish(glove_message(stamp_ns))

    def play(self, tracker, indices, stamps, rate_hz: float = 120.0) -> None:
        """Publish samples at rate_hz, spinning in between (received states accumulate)."""
        t0 = time.monotonic()
        for k, (i, stamp) in enumerate(zip(indices, stamps)):
            while time.monotonic() < t0 + k / rate_hz:
                self.executor.spin_once(timeout_sec=0.001)
            self.publish_sample(tracker, int(i), int(stamp))

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()


def _stamp_ns(msg) -> int:
    return msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec


def test_maps_publishes_records_and_survives_bad_input(ros_context, trial, tmp_path):
    from hdrrt_ros.io.bags import bag_topics, read_custom_metadata, read_joint_states
    from hdrrt_ros.io.demonstrations import load_trial as load_demonstration
    tracker, calibration, stamps = trial
    n = 120                                                   # 1 s of the trial
    dt = int(stamps[1] - stamps[0])
    recorder = Recorder(tmp_path, calibration)
    client = Client(ros_context)
    try:
        client.wait_for_recorder(recorder)
        idle = client.call(client.stop)
        assert not idle.success and 'not recording' in idle.message
        started = client.call(client.start)
        assert started.success, started.message
        bag = Path(started.message.split('recording to ', 1)[1])
        again = client.call(client.start)
        assert not again.success and 'already recording' in again.message
        client.play(tracker, range(n), stamps[:n])

        # bad input, stamped after the good samples: each is a counted rejection
        t = [int(stamps[n - 1]) + k * dt for k in range(1, 7)]
        lw = (tracker.positions['left_wrist'][n], tracker.quaternions_xyzw['left_wrist'][n])
        client.publish_sample(tracker, n, t[0],
                              left_wrist=((math.nan, 0.0, 0.0), lw[1], 'thorax'))
        client.publish_sample(tracker, n, t[1], right_wrist=(lw[0], lw[1], 'world'))
        client.publish_sample(tracker, n, t[2], left_wrist=(lw[0], (0.0, 0.0, 0.0, 2.0),
                                                            'thorax'))
        far = ((3.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), 'thorax')
        client.publish_sample(tracker, n, t[3], left_wrist=far, right_wrist=far)
        client.publish('left_wrist', int(stamps[0]), *lw)     # stamp goes backwards
        from sensor_msgs.msg import JointState
        glove = JointState(name=['index'], position=[math.nan])
        glove.header.stamp.sec, glove.header.stamp.nanosec = divmod(t[4] - dt // 2, 10**9)
        client.gloves['left'].publish(glove)
        client.publish_sample(tracker, n, t[4])               # good again: still alive
        client.spin_until(lambda: len(client.received) >= n + 1, EVENT_TIMEOUT_S,
                          f'{n + 1} mapped joint states')
        stopped = client.call(client.stop)
        assert stopped.success, stopped.message
        assert str(bag) in stopped.message and f'{n + 1} mapped joint states' in stopped.message

        # published joint states: count, names, stamps, values = offline mapping
        from hdrrt_ros.robot.description import ARM_JOINTS
        names = tuple(f'{s}_{j}' for s in SIDES for j in ARM_JOINTS)
        got = client.received
        assert len(got) == n + 1
        assert all(tuple(m.name) == names for m in got)
        assert [_stamp_ns(m) for m in got] == [int(s) for s in stamps[:n]] + [t[4]]
        q_live = np.array([m.position for m in got])
        q_offline = _offline(calibration, n)
        np.testing.assert_allclose(q_live, q_offline, atol=1e-9)

        # the bag: topics, counts, custom data, same values
        topics = bag_topics(bag)
        assert topics[DEMONSTRATION_TOPIC] == ('sensor_msgs/msg/JointState', n + 1)
        # rejected raw messages are not recorded: left wrist NaN, quaternion, backwards;
        # right wrist wrong frame; the NaN glove
        expected = {'/tracker/left_wrist': n + 3, '/tracker/right_wrist': n + 4,
                    '/tracker/left_elbow': n + 5, '/tracker/right_elbow': n + 5,
                    '/glove/left': n + 5, '/glove/right': n + 5}
        assert {k: topics[k][1] for k in expected} == expected
        series = read_joint_states(bag, DEMONSTRATION_TOPIC)
        np.testing.assert_array_equal(series.positions, q_live)
        assert series.names == names
        custom = read_custom_metadata(bag)
        assert custom['hdrrt_ros/calibration_file'] == calibration.read_text()
        raw_cal = yaml.safe_load(custom['hdrrt_ros/calibration'])       # as bvh2bag's
        file_cal = yaml.safe_load(calibration.read_text())
        assert raw_cal['format_version'] == 1
        assert raw_cal['left']['shoulder'] == file_cal['left']['shoulder']
        assert raw_cal['right']['forearm_m'] == file_cal['right']['forearm_m']
        assert yaml.safe_load(custom['hdrrt_ros/mapping'])['scale'] > 1.0
        rec = yaml.safe_load(custom['hdrrt_ros/recording'])
        assert rec['counts']['rejected'] == {
            'non_finite': 2, 'frame_id': 1, 'quaternion': 1, 'stamp': 1, 'unmatched': 3,
            'unreachable': 1, 'mapping_error': 0, 'malformed': 0}
        assert rec['counts']['mapped'] == n + 1 and rec['counts']['pairs'] == n + 2
        assert rec['counts']['elbows_used'] >= n
        assert 0.0 < rec['elbow_angle_deg']['left']['mean'] < 90.0
        assert load_demonstration(bag).role == 'demonstration'
        assert not (bag / 'custom_data.yaml').exists()

        # a second recording, ended by SIGINT: finalised, nothing lost
        started = client.call(client.start)
        assert started.success, started.message
        bag2 = Path(started.message.split('recording to ', 1)[1])
        m = 30
        client.play(tracker, range(n + 1, n + 1 + m), stamps[n + 1:n + 1 + m] + 4 * dt)
        client.spin_until(lambda: len(client.received) >= n + 1 + m, EVENT_TIMEOUT_S,
                          'the second part')
        assert recorder.stop(signal.SIGINT) == 0
        assert (bag2 / 'metadata.yaml').is_file() and not (bag2 / 'custom_data.yaml').exists()
        assert bag_topics(bag2)[DEMONSTRATION_TOPIC][1] == m
        assert yaml.safe_load(read_custom_metadata(bag2)['hdrrt_ros/recording'])[
            'counts']['mapped'] == m
        log = recorder.text()
        assert 'shutdown:' in log and f'{n + 1 + m} mapped' in log and 'unmatched=3' in log
    finally:
        client.close()
        recorder.kill()


def test_sigterm_finalises_the_bag(ros_context, trial, tmp_path):
    from hdrrt_ros.io.bags import bag_topics, read_joint_states
    tracker, calibration, stamps = trial
    # max_wait_s: a pair is never dropped because this process was descheduled between
    # its two samples (this test is about finalising, not about the synchroniser)
    recorder = Recorder(tmp_path, calibration, '-p', 'recording.bag_prefix:=term',
                        '-p', 'recording.executor:=single_threaded',
                        '-p', 'recording.max_wait_s:=5.0',
                        params_file=REPO / 'config' / 'recorder.yaml')
    client = Client(ros_context)
    try:
        client.wait_for_recorder(recorder)
        started = client.call(client.start)
        assert started.success, started.message
        bag = Path(started.message.split('recording to ', 1)[1])
        assert bag.name.startswith('term_')
        m = 40
        client.play(tracker, range(m), stamps[:m])
        client.spin_until(lambda: len(client.received) >= m, EVENT_TIMEOUT_S,
                          f'{m} mapped joint states')
        assert recorder.stop(signal.SIGTERM) == 0
        topics = bag_topics(bag)                 # metadata.yaml written, MCAP finalised
        assert topics[DEMONSTRATION_TOPIC][1] == m and topics['/tracker/right_wrist'][1] == m
        series = read_joint_states(bag, DEMONSTRATION_TOPIC)
        q_live = np.array([msg.position for msg in client.received])
        np.testing.assert_array_equal(series.positions, q_live)
        assert 'shutdown:' in recorder.text() and 'executor single_threaded' in recorder.text()
        # the recorded bag is a raw tracker bag: mapped offline as map_bag does (with the
        # calibration the bag carries, hand alignment included), same values
        from hdrrt_ros.capture.calibrate import calibration_from_bag
        from hdrrt_ros.capture.mapping import load_mapping_params, Mapper
        from hdrrt_ros.robot.model import DualArmRobot
        from hdrrt_ros.capture.trackers import arm_motion_from_bag
        motion = arm_motion_from_bag(bag)
        assert calibration_from_bag(bag).has_hand_alignment
        mapper = Mapper(DualArmRobot(), calibration_from_bag(bag), load_mapping_params())
        np.testing.assert_allclose(mapper.map_motion(motion).q, q_live, atol=1e-9)
    finally:
        client.close()
        recorder.kill()


@pytest.mark.parametrize('case', ['output_dir', 'calibration', 'parameter', 'old_name'])
def test_bad_configuration_fails_at_start(tmp_path, case):
    blocker = tmp_path / 'not_a_dir'
    blocker.write_text('x')
    calibration = tmp_path / 'calibration.yaml'
    calibration.write_text(yaml.safe_dump({
        'format_version': 1,
        'left': {'shoulder': [0.0, 0.18, 0.0], 'upper_arm_m': 0.3, 'forearm_m': 0.2},
        'right': {'shoulder': [0.0, -0.18, 0.0], 'upper_arm_m': 0.3, 'forearm_m': 0.2}}))
    args, expected = {
        'output_dir': (['-p', f'recording.output_dir:={blocker / "bags"}'],
                       str(blocker / 'bags')),
        'calibration': ([], str(tmp_path / 'missing.yaml')),
        'parameter': (['-p', 'recording.sync_tolerance_s:=-1.0'], 'sync_tolerance_s'),
        'old_name': (['-p', 'sync_tolerance_s:=0.002'],
                     'sync_tolerance_s -> recording.sync_tolerance_s'),
    }[case]
    recorder = Recorder(tmp_path, tmp_path / 'missing.yaml' if case == 'calibration'
                        else calibration, *args)
    try:
        code = recorder.wait(STARTUP_TIMEOUT_S)
    finally:
        recorder.kill()
    text = recorder.text()
    assert code == EXIT_CONFIGURATION_ERROR, text
    assert expected in text and 'Traceback' not in text, text


def test_sigkill_keeps_what_was_flushed_and_reindex_recovers(ros_context, trial, tmp_path):
    from hdrrt_ros.io.bags import bag_topics, read_custom_metadata, reindex
    tracker, calibration, stamps = trial
    recorder = Recorder(tmp_path, calibration, '-p', 'recording.max_wait_s:=5.0')
    client = Client(ros_context)
    try:
        client.wait_for_recorder(recorder)
        started = client.call(client.start)
        assert started.success, started.message
        bag = Path(started.message.split('recording to ', 1)[1])
        m = 300                                                  # 2.5 s at 120 Hz
        client.play(tracker, range(m), stamps[:m])
        client.spin_until(lambda: len(client.received) >= m, EVENT_TIMEOUT_S,
                          f'{m} mapped joint states')
        # every state was written to the bag before it was published: wait (the event) until
        # a flush has put all of them in the file, as a copy of it recovers them

        def flushed() -> bool:
            probe = tmp_path / 'probe'
            shutil.rmtree(probe, ignore_errors=True)
            shutil.copytree(bag, probe)
            time.sleep(0.2)
            try:
                return reindex(probe).message_counts.get(DEMONSTRATION_TOPIC, 0) >= m
            except HdrrtError:
                return False
        client.spin_until(flushed, EVENT_TIMEOUT_S, 'a flush of the bag after the last state')
        recorder.proc.send_signal(signal.SIGKILL)
        assert recorder.wait() == -signal.SIGKILL
        assert not (bag / 'metadata.yaml').exists()
        report = reindex(bag)                      # python -m hdrrt_ros.io.bags reindex BAG
        assert report.message_counts[DEMONSTRATION_TOPIC] == m
        assert bag_topics(bag)['/tracker/left_wrist'][1] == m
        assert read_custom_metadata(bag)['hdrrt_ros/calibration_file'] == \
            calibration.read_text()
    finally:
        client.close()
        recorder.kill()


def test_runtime_parameters_are_validated(ros_context, trial, tmp_path):
    from rclpy.parameter import Parameter
    from hdrrt_ros.nodes.recorder_node import RecorderNode
    _, calibration, _ = trial
    node = RecorderNode(context=ros_context, parameter_overrides=[
        Parameter('recording.calibration_file', value=str(calibration)),
        Parameter('recording.output_dir', value=str(tmp_path / 'bags'))])
    try:
        desc = node.describe_parameter('recording.sync_tolerance_s')
        assert desc.floating_point_range[0].to_value == 1.0 and not desc.read_only
        assert node.describe_parameter('recording.output_dir').read_only
        ok = node.set_parameters([Parameter('recording.sync_tolerance_s', value=0.002)])[0]
        assert ok.successful and node.params.sync_tolerance_s == 0.002
        assert node._sync.tolerance_ns == 2 * MS
        assert not node.set_parameters([Parameter('recording.output_dir',
                                                  value='/')])[0].successful
        assert not node.set_parameters([Parameter('recording.max_wait_s',
                                                  value=-1.0)])[0].successful
        assert node.params.max_wait_s == 1.0
        with pytest.raises(RecorderError, match='not recording'):
            node.stop_recording()
        path = node.start_recording()
        assert node.bag_path == path and path.parent == tmp_path / 'bags'
    finally:
        node.destroy_node()                       # finalises the open bag
    assert (path / 'metadata.yaml').is_file()

"""The recording commands of the README (= docs/recording.md), run as written, one process each.

Recorder (subject 62's shipped calibration, the defaults of config/recorder.yaml),
``hdrrt_replay bags/raw/62_01`` with its defaults, then the stop (SIGINT), and
``hdrrt_bag info`` of the bag. The commands are read from the README's marked block
(docs/recording.md must hold the same block), so the documents and this test cannot
drift apart. ``HOME`` is a temporary directory: the
default ``recording.output_dir`` (``~/hdrrt_ros/demonstrations``) lands there.

Bars: the recorder maps and publishes every pose pair of the raw bag (100 %), the
replay reports every message as published while a subscriber was matched, and the
recorded joint states equal the offline mapping ``bags/mapped/62_01`` to 1e-9 rad.
Every wait is on an event (a log line, a process exit) with a generous deadline.
"""

from __future__ import annotations

import os
from pathlib import Path
import subprocess
import time

import numpy as np
import pytest
import yaml

from hdrrt_ros.io.bags import bag_topics, read_custom_metadata, read_joint_states, read_poses

REPO = Path(__file__).resolve().parents[2]
DOCS = (REPO / 'README.md', REPO / 'docs' / 'recording.md')
SCRIPTS = REPO / 'install' / 'hdrrt_ros' / 'lib' / 'hdrrt_ros'
RAW = REPO / 'bags' / 'raw' / '62_01'
MAPPED = REPO / 'bags' / 'mapped' / '62_01'
TOPIC = '/demonstration/joint_states'
EVENT_TIMEOUT_S = 300.0      # generous: the machine is shared; every wait ends at its event

pytestmark = pytest.mark.skipif(not (SCRIPTS / 'recorder').is_file(),
                                reason=f'console scripts not built in {SCRIPTS} (make build)')


def _block(doc: Path) -> list[str]:
    """Return the command lines of a document's marked block."""
    block = doc.read_text().split('<!-- recording-commands', 1)[1].split('```', 2)[1]
    return [line.strip() for line in block.strip().splitlines()]


def _commands() -> list[str]:
    """Return the README's recording commands (docs/recording.md holds the same)."""
    readme, doc = (_block(d) for d in DOCS)
    assert readme == doc, f'README.md and docs/recording.md differ: {readme} != {doc}'
    return readme


def _env(home: Path) -> dict[str, str]:
    env = dict(os.environ)                                    # ROS_DOMAIN_ID from conftest.py
    env['PATH'] = os.pathsep.join([str(SCRIPTS), env['PATH']])
    env['HOME'] = str(home)
    env['RCUTILS_COLORIZED_OUTPUT'] = '0'
    return env


def _wait_for(predicate, timeout: float, what: str, proc: subprocess.Popen, log: Path) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if proc.poll() is not None:
            raise AssertionError(f'{what}: the recorder exited with {proc.returncode}:\n'
                                 f'{log.read_text()}')
        if time.monotonic() > deadline:
            raise AssertionError(f'timed out after {timeout:g} s waiting for {what}:\n'
                                 f'{log.read_text()}')
        time.sleep(0.1)


def test_the_documented_commands_record_every_pose_pair(tmp_path):
    record, replay, stop = _commands()
    assert record.startswith('recorder ') and replay.startswith('hdrrt_replay ')
    assert stop == 'kill -INT $RECORDER_PID'
    env = _env(tmp_path)
    log = tmp_path / 'recorder.log'
    with log.open('w') as out:
        recorder = subprocess.Popen(['bash', '-c', f'exec {record}'], cwd=REPO, env=env,
                                    stdout=out, stderr=subprocess.STDOUT)
    try:
        # as a user would: start the replay once the recorder says it records
        _wait_for(lambda: 'recording to ' in log.read_text(), EVENT_TIMEOUT_S,
                  'the recorder to start recording', recorder, log)
        played = subprocess.run(['bash', '-c', replay], cwd=REPO, env=env, text=True,
                                capture_output=True, timeout=EVENT_TIMEOUT_S)
        assert played.returncode == 0, played.stdout + played.stderr
        counts = {t: c for t, (_, c) in bag_topics(RAW).items()}
        for topic, n in counts.items():
            line = f'{topic}: {n} messages, {n} while a subscriber was matched'
            assert line in played.stdout, played.stdout
        pairs = counts['/tracker/left_wrist']
        stopped = subprocess.run(['bash', '-c', stop], cwd=REPO, text=True, capture_output=True,
                                 env=dict(env, RECORDER_PID=str(recorder.pid)), timeout=60)
        assert stopped.returncode == 0, stopped.stderr
        assert recorder.wait(timeout=EVENT_TIMEOUT_S) == 0, log.read_text()
    finally:
        if recorder.poll() is None:
            recorder.kill()
            recorder.wait(timeout=60)
    text = log.read_text()
    assert 'Traceback' not in text, text
    bags = sorted((tmp_path / 'hdrrt_ros' / 'demonstrations').glob('demonstration_*'))
    assert len(bags) == 1, text
    bag = bags[0]
    info = subprocess.run(['bash', '-c', f'hdrrt_bag info {bag}'], cwd=REPO, env=env,
                          text=True, capture_output=True, timeout=EVENT_TIMEOUT_S)
    assert info.returncode == 0 and TOPIC in info.stdout, info.stdout + info.stderr

    # 100 % of the pose pairs mapped and published, the raw topics recorded in full
    recorded = bag_topics(bag)
    assert recorded[TOPIC][1] == pairs, (recorded, text)
    for topic, n in counts.items():
        assert recorded[topic][1] == n, (topic, recorded)
    rec = yaml.safe_load(read_custom_metadata(bag)['hdrrt_ros/recording'])['counts']
    assert rec['pairs'] == rec['mapped'] == rec['published'] == pairs, rec
    assert all(n == 0 for n in rec['rejected'].values()), rec

    # the recorded joint states are the offline mapping, stamp for stamp
    live = read_joint_states(bag, TOPIC)
    offline = read_joint_states(MAPPED, TOPIC)
    assert live.names == offline.names
    np.testing.assert_array_equal(np.round(live.times_s * 1e9),
                                  np.round(read_poses(RAW, '/tracker/left_wrist').times_s * 1e9))
    # (map_bag stamps its bag from float seconds: equal to the float's resolution)
    np.testing.assert_allclose(live.times_s, offline.times_s, rtol=0, atol=1e-6)
    assert np.max(np.abs(live.positions - offline.positions)) <= 1e-9

"""Shared data of the bag tests: topics, joint names, custom data, a demo trajectory."""

from __future__ import annotations

from pathlib import Path

from mcap.reader import make_reader
import numpy as np
import yaml

from hdrrt_ros.io import bags

ROOT = Path(__file__).resolve().parents[3]


JS_TOPIC = '/demonstration/joint_states'


POSE_TOPIC = '/tracker/left_wrist'


NAMES = [f'{side}_joint_{i}' for side in ('left', 'right') for i in range(1, 7)]


CALIBRATION = 'subject: 62\nshoulder_left: [0.0, 0.18, 0.0]\narm_length_m: 0.62\n'


REPORT = 'samples: 300\nunreachable: 0\nmax_residual_mm: 0.3\n'


def trajectory(rng, n=300, rate_hz=30.0):
    t = 1.5 + np.arange(n) / rate_hz
    q = np.cumsum(rng.normal(scale=0.01, size=(n, 12)), axis=0)
    dq = np.gradient(q, t, axis=0)
    return t, q, dq


def unit_quaternions(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def bag_metadata(path):
    return yaml.safe_load((Path(path) / 'metadata.yaml').read_text())[
        'rosbag2_bagfile_information']


def mcap_decoded(path):
    """Decode every message with the mcap package's reader and the Jazzy typestore."""
    store = bags.typestore()
    out = {}
    with open(Path(path) / f'{Path(path).name}.mcap', 'rb') as fh:
        reader = make_reader(fh)
        assert reader.get_header().profile == 'ros2'
        for schema, channel, message in reader.iter_messages(log_time_order=True):
            assert channel.message_encoding == 'cdr'
            msg = store.deserialize_cdr(message.data, schema.name)
            out.setdefault(channel.topic, []).append((message.log_time, schema.name, msg))
    return out

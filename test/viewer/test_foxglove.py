"""The Foxglove export: an MCAP file with the robot description and the transforms."""

from __future__ import annotations

from pathlib import Path

from mcap.reader import make_reader
import numpy as np
from rosbags.typesys import get_typestore, Stores

from hdrrt_ros.viewer.foxglove import TOPICS, write_mcap
from hdrrt_ros.viewer.motions import load_bag_motion, load_trajectories

REPO = Path(__file__).resolve().parents[2]


def _read(path: Path):
    with open(path, 'rb') as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        messages = [(channel.topic, schema.name, message.log_time, message.data)
                    for schema, channel, message in reader.iter_messages()]
    return summary, messages


def test_a_planned_trajectory_as_mcap_has_description_and_transforms_per_sample(
        tmp_path, assets, planned_npz):
    motion = assets.scorer(load_trajectories(planned_npz)[1])
    urdf = assets.urdf_path.read_text(encoding='utf-8')
    path = write_mcap(tmp_path / 'plan.mcap', motion, assets.robot, urdf)
    summary, messages = _read(path)
    assert summary.statistics.message_count == len(messages)
    channels = {c.topic: c for c in summary.channels.values()}
    expected = {t: m for t, m in TOPICS.items() if t != '/hdrrt/human'}
    assert set(channels) == set(expected)
    for topic, msgtype in expected.items():
        schema = summary.schemas[channels[topic].schema_id]
        assert (schema.name, schema.encoding) == (msgtype, 'ros2msg')
        assert channels[topic].message_encoding == 'cdr'
        assert schema.data.decode().strip(), topic
    ts = get_typestore(Stores.ROS2_JAZZY)
    (description,) = [d for t, _, _, d in messages if t == '/robot_description']
    assert ts.deserialize_cdr(description, 'std_msgs/msg/String').data == urdf
    tf = [(lt, d) for t, _, lt, d in messages if t == '/tf']
    # one transform message per trajectory sample, at the sample times
    assert len(tf) == len(motion.times_s)
    times = (np.array([lt for lt, _ in tf]) - tf[0][0]) * 1e-9
    np.testing.assert_allclose(times, motion.times_s, atol=1e-9)
    msg = ts.deserialize_cdr(tf[-1][1], 'tf2_msgs/msg/TFMessage')
    children = {t.child_frame_id: t for t in msg.transforms}
    assert set(children) == set(assets.robot.links) - {'torso'}
    # composing the chain torso -> ... -> left_tool0 gives the tool's position at the end
    frame, chain = 'left_tool0', []
    while frame != 'torso':
        chain.append(children[frame])
        frame = children[frame].header.frame_id
    m = np.eye(4)
    for t in reversed(chain):
        import pinocchio as pin
        q = t.transform.rotation
        r = pin.Quaternion(q.w, q.x, q.y, q.z).toRotationMatrix()
        step = np.eye(4)
        step[:3, :3] = r
        step[:3, 3] = [t.transform.translation.x, t.transform.translation.y,
                       t.transform.translation.z]
        m = m @ step
    tool = assets.robot.points(motion.positions[-1:], motion.joint_names, ['left_tool0'])[0, 0]
    np.testing.assert_allclose(m[:3, 3], tool, atol=1e-9)
    eta = [ts.deserialize_cdr(d, 'std_msgs/msg/Float64').data
           for t, _, _, d in messages if t == '/hdrrt/eta']
    np.testing.assert_allclose(eta, motion.eta)


def test_a_demonstration_as_mcap_carries_the_human(tmp_path, assets):
    motion = load_bag_motion(REPO / 'bags' / 'demonstrations' / '62_01_approach')
    path = write_mcap(tmp_path / 'demo.mcap', motion, assets.robot,
                      assets.urdf_path.read_text(encoding='utf-8'))
    summary, messages = _read(path)
    counts = summary.statistics.channel_message_counts
    by_topic = {c.topic: counts[c.id] for c in summary.channels.values()}
    assert by_topic['/hdrrt/human'] == by_topic['/tf'] == len(motion.times_s)
    assert '/hdrrt/eta' not in by_topic                      # not scored

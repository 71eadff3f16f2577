r"""A motion as an MCAP file for Foxglove or Lichtblick: robot description, transforms, markers.

:func:`write_mcap` writes one :class:`~hdrrt_ros.viewer.motions.Motion` as a
plain MCAP file of ROS 2 messages (schema encoding ``ros2msg``, message
encoding ``cdr``), the way a ``ros2 bag record`` of a robot playing it would
look:

========================  ================================  =====================================
topic                     type                              content
========================  ================================  =====================================
``/robot_description``    ``std_msgs/msg/String``           the URDF, once at the start
``/tf``                   ``tf2_msgs/msg/TFMessage``        every link from its parent link, one
                                                            message per motion sample (stamped
                                                            with the sample time)
``/joint_states``         ``sensor_msgs/msg/JointState``    the joint positions, per sample
``/hdrrt/paths``          ``visualization_msgs/msg/         the tool-flange paths (``LINE_LIST``
                          MarkerArray``                     coloured by η) and a text with Q_P,
                                                            once
``/hdrrt/eta``            ``std_msgs/msg/Float64``          η of the segment starting at each
                                                            sample (scored motions only)
``/hdrrt/human``          ``visualization_msgs/msg/Marker`` the human's arms (``LINE_LIST`` in
                                                            frame ``human``), per sample
========================  ================================  =====================================

Open the file in Foxglove (or Lichtblick); in a 3D panel add the URDF layer
from the topic ``/robot_description`` and pick ``torso`` as the display frame.
Times start at ``start_time_ns`` (1 s by default).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin

from .geometry import RobotGeometry
from .motions import HumanFigure, Motion, eta_colours

__all__ = ['write_mcap', 'TOPICS']

#: Topic → ROS 2 message type of the files :func:`write_mcap` writes.
TOPICS = {
    '/robot_description': 'std_msgs/msg/String',
    '/tf': 'tf2_msgs/msg/TFMessage',
    '/joint_states': 'sensor_msgs/msg/JointState',
    '/hdrrt/paths': 'visualization_msgs/msg/MarkerArray',
    '/hdrrt/eta': 'std_msgs/msg/Float64',
    '/hdrrt/human': 'visualization_msgs/msg/Marker',
}
#: Placement of the human figure's frame in ``torso`` [m] (beside the robot).
HUMAN_OFFSET = (0.0, -1.4, 0.55)


def _parents(robot: RobotGeometry) -> dict[str, str]:
    """Parent link of every link but the root (the link of its parent joint's frame chain)."""
    model = robot.model
    out = {}
    for link in robot.links:
        fid = model.getFrameId(link)
        parent = model.frames[fid].parentFrame
        while parent != 0 and model.frames[parent].type != pin.FrameType.BODY:
            parent = model.frames[parent].parentFrame
        if parent != 0 and parent != fid:
            out[link] = model.frames[parent].name
    return out


def write_mcap(path: str | Path, motion: Motion, robot: RobotGeometry, urdf_text: str, *,
               start_time_ns: int = 1_000_000_000) -> Path:
    """Write ``motion`` as an MCAP file of ROS 2 messages (see the module docstring).

    Parameters
    ----------
    path : str or Path
        Output ``.mcap`` file (overwritten).
    motion : Motion
        Timed joint motion; its ``eta`` colours the paths when present.
    robot : RobotGeometry
        The robot the transforms are computed with.
    urdf_text : str
        The URDF published on ``/robot_description``.
    start_time_ns : int
        Log and header time of the first sample [ns].

    Returns
    -------
    Path
    """
    from mcap.writer import Writer
    from rosbags.typesys import Stores, get_typestore
    ts = get_typestore(Stores.ROS2_JAZZY)
    T = ts.types
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    parents = _parents(robot)
    index = {link: k for k, link in enumerate(robot.links)}
    poses = robot.link_poses(motion.positions, motion.joint_names)
    stamps = start_time_ns + np.rint(motion.times_s * 1e9).astype(np.int64)

    def time_msg(ns: int):
        return T['builtin_interfaces/msg/Time'](sec=int(ns // 1_000_000_000),
                                                nanosec=int(ns % 1_000_000_000))

    def header(ns: int, frame: str):
        return T['std_msgs/msg/Header'](stamp=time_msg(ns), frame_id=frame)

    def transform(ns: int, parent: str, child: str, m: np.ndarray):
        x, y, z, w = pin.Quaternion(m[:3, :3]).coeffs()
        return T['geometry_msgs/msg/TransformStamped'](
            header=header(ns, parent), child_frame_id=child,
            transform=T['geometry_msgs/msg/Transform'](
                translation=T['geometry_msgs/msg/Vector3'](x=float(m[0, 3]), y=float(m[1, 3]),
                                                           z=float(m[2, 3])),
                rotation=T['geometry_msgs/msg/Quaternion'](x=float(x), y=float(y), z=float(z),
                                                           w=float(w))))

    def point(p):
        return T['geometry_msgs/msg/Point'](x=float(p[0]), y=float(p[1]), z=float(p[2]))

    def colour(rgb, a: float = 1.0):
        return T['std_msgs/msg/ColorRGBA'](r=rgb[0] / 255.0, g=rgb[1] / 255.0, b=rgb[2] / 255.0,
                                           a=a)

    identity_pose = T['geometry_msgs/msg/Pose'](
        position=point((0.0, 0.0, 0.0)),
        orientation=T['geometry_msgs/msg/Quaternion'](x=0.0, y=0.0, z=0.0, w=1.0))
    duration = T['builtin_interfaces/msg/Duration'](sec=0, nanosec=0)
    M = T['visualization_msgs/msg/Marker']

    def marker(ns: int, frame: str, name: str, ident: int, kind: int, points, colours,
               scale: float, text: str = '', position=(0.0, 0.0, 0.0)):
        pose = identity_pose if text == '' else T['geometry_msgs/msg/Pose'](
            position=point(position), orientation=identity_pose.orientation)
        return M(header=header(ns, frame), ns=name, id=ident, type=kind, action=M.ADD,
                 pose=pose, scale=T['geometry_msgs/msg/Vector3'](x=scale, y=scale, z=scale),
                 color=colour((255, 255, 255)), lifetime=duration, frame_locked=False,
                 points=[point(p) for p in points], colors=[colour(c) for c in colours],
                 texture_resource='', texture=T['sensor_msgs/msg/CompressedImage'](
                     header=header(ns, ''), format='', data=np.zeros(0, dtype=np.uint8)),
                 uv_coordinates=[], text=text, mesh_resource='',
                 mesh_file=T['visualization_msgs/msg/MeshFile'](
                     filename='', data=np.zeros(0, dtype=np.uint8)),
                 mesh_use_embedded_materials=False)

    with open(path, 'wb') as f:
        writer = Writer(f)
        writer.start(profile='ros2', library='hdrrt_ros')
        channels = {}
        for topic, msgtype in TOPICS.items():
            if topic == '/hdrrt/eta' and motion.eta is None:
                continue
            if topic == '/hdrrt/human' and motion.human is None:
                continue
            text, _ = ts.generate_msgdef(msgtype, ros_version=2)
            schema = writer.register_schema(name=msgtype, encoding='ros2msg',
                                            data=text.encode())
            channels[topic] = writer.register_channel(topic=topic, message_encoding='cdr',
                                                      schema_id=schema)

        def put(topic: str, ns: int, msg, msgtype: str | None = None) -> None:
            data = ts.serialize_cdr(msg, msgtype or TOPICS[topic])
            writer.add_message(channel_id=channels[topic], log_time=int(ns),
                               publish_time=int(ns), data=bytes(data))

        t0 = int(stamps[0])
        put('/robot_description', t0, T['std_msgs/msg/String'](data=urdf_text))
        eta = motion.eta
        seg_rgb = eta_colours(eta) if eta is not None else np.full(
            (max(len(stamps) - 1, 0), 3), 90, dtype=np.uint8)
        markers = []
        for k, frame in enumerate(('left_tool0', 'right_tool0')):
            pts = poses[:, index[frame], :3, 3]
            seg = np.stack([pts[:-1], pts[1:]], axis=1).reshape(-1, 3)
            markers.append(marker(t0, 'torso', f'path/{frame}', k, M.LINE_LIST, seg,
                                  np.repeat(seg_rgb, 2, axis=0), 0.01))
        label = motion.label + ('' if math.isnan(motion.q_p) else f'  Q_P {motion.q_p:.3f}')
        markers.append(marker(t0, 'torso', 'label', 2, M.TEXT_VIEW_FACING, [], [], 0.06,
                              text=label, position=(0.0, 0.0, 1.05)))
        put('/hdrrt/paths', t0, T['visualization_msgs/msg/MarkerArray'](markers=markers))
        human_offset = np.eye(4)
        human_offset[:3, 3] = HUMAN_OFFSET
        for i, ns in enumerate(stamps):
            ns = int(ns)
            tfs = [transform(ns, parents[link], link,
                             np.linalg.solve(poses[i, index[parents[link]]], poses[i, k]))
                   for k, link in enumerate(robot.links) if link in parents]
            if motion.human is not None:
                tfs.append(transform(ns, 'torso', 'human', human_offset))
            put('/tf', ns, T['tf2_msgs/msg/TFMessage'](transforms=tfs))
            put('/joint_states', ns, T['sensor_msgs/msg/JointState'](
                header=header(ns, ''), name=list(motion.joint_names),
                position=np.ascontiguousarray(motion.positions[i], dtype=np.float64),
                velocity=np.zeros(0), effort=np.zeros(0)))
            if eta is not None and i < len(eta):
                put('/hdrrt/eta', ns, T['std_msgs/msg/Float64'](
                    data=float(eta[i]) if not math.isnan(eta[i]) else math.nan))
            if motion.human is not None:
                h: HumanFigure = motion.human
                bones = np.array([[h.points[i, a], h.points[i, b]] for a, b in h.BONES])
                put('/hdrrt/human', ns, marker(ns, 'human', 'human', 0, M.LINE_LIST,
                                               bones.reshape(-1, 3) * h.scale,
                                               [(40, 40, 40)] * (2 * len(bones)), 0.025))
        writer.finish()
    return path

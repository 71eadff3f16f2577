"""The URDF of the dual-UR5 robot, generated from ``config/robot/dual_ur5.yaml``.

The YAML is the single source of the dual-UR5 robot of [1] (Fig. 1): UR5
numbers, limits, shoulder mounts and the collision primitives.
:func:`generate_urdf` writes the kinematics, the position/velocity/effort
limits, the UR5 inertials, simple visuals (cylinders, spheres, boxes) that
draw exactly the collision capsules, and ``<collision>`` elements that are the
planner's collision model (:class:`~hdrrt_ros.robot.model.DualArmRobot`): the
same primitives in the same links and placements. URDF has no capsule: a
capsule is a cylinder that pinocchio reads as a capsule (listed under the
link's ``<collision_checking>``, an element other readers ignore) plus a
sphere at each end, so cylinder ∪ spheres is the capsule for MoveIt and RViz
too. Objects held in the hands are not in the URDF: they belong to the task
scene and are attached to the tool frames (docs/urdf.md). Acceleration limits
cannot be expressed in URDF: they stay in the YAML. The command ``urdf_gen``
(:mod:`hdrrt_ros.tools.urdf_gen`) writes or checks ``urdf/dual_ur5.urdf``.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import functools
import math
from typing import Callable, Sequence

import numpy as np

from .description import (ARM_JOINTS, matrix_to_rpy, RobotDescription, RobotDescriptionError,
                          rotation_z_to, ShapeSpec, SIDES)

__all__ = ['generate_urdf']

_HALF_PI = math.pi / 2
_MATERIALS = {'torso_grey': '0.70 0.70 0.72 1', 'ur_blue': '0.35 0.55 0.80 1',
              'ur_grey': '0.82 0.82 0.84 1', 'hand_black': '0.15 0.15 0.15 1'}


def _fmt(v: float) -> str:
    """Shortest round-trip text of a number, with -0 and tiny noise printed as 0."""
    v = float(v)
    if abs(v) < 1e-15:
        return '0'
    text = repr(v)
    return text[:-2] if text.endswith('.0') else text


def _vec(values: Sequence[float]) -> str:
    return ' '.join(_fmt(v) for v in values)


def _origin(xyz: Sequence[float], rpy: Sequence[float] = (0.0, 0.0, 0.0)) -> str:
    return f'<origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>'


def _visuals(shape: ShapeSpec, material: str, indent: str) -> list[str]:
    """Return URDF <visual> elements drawing a shape (a capsule as cylinder + two spheres)."""
    t = shape.placement
    xyz, rpy = t[:3, 3], matrix_to_rpy(t[:3, :3])
    out = []

    def visual(origin: str, geometry: str) -> None:
        out.extend([f'{indent}<visual>', f'{indent}  {origin}',
                    f'{indent}  <geometry>{geometry}</geometry>',
                    f'{indent}  <material name="{material}"/>', f'{indent}</visual>'])

    s = shape.size
    if shape.kind == 'sphere':
        visual(_origin(xyz), f'<sphere radius="{_fmt(s[0])}"/>')
    elif shape.kind == 'box':
        visual(_origin(xyz, rpy), f'<box size="{_vec(s)}"/>')
    elif shape.kind == 'cylinder':
        visual(_origin(xyz, rpy), f'<cylinder radius="{_fmt(s[0])}" length="{_fmt(s[1])}"/>')
    elif shape.kind == 'capsule':
        a, b, r = shape.segment()
        if s[1] > 0:
            visual(_origin(xyz, rpy), f'<cylinder radius="{_fmt(r)}" length="{_fmt(s[1])}"/>')
        for end in (a, b) if s[1] > 0 else (a,):
            visual(_origin(end), f'<sphere radius="{_fmt(r)}"/>')
    else:
        raise RobotDescriptionError(f'shape {shape.name!r}: a {shape.kind} has no URDF visual')
    return out


def _collisions(shape: ShapeSpec, indent: str) -> tuple[list[str], list[str]]:
    """Return the URDF <collision> elements of a shape and the capsule names among them.

    A capsule is a ``<cylinder>`` named after the shape, which pinocchio reads
    as a coal capsule when the link lists it under ``<collision_checking>``,
    plus a sphere at each end (``<name>_end_a``, ``<name>_end_b``): their
    union is the capsule for a URDF reader that ignores that element (MoveIt,
    RViz); for pinocchio the spheres lie inside the capsule and change no
    distance.
    """
    t = shape.placement
    xyz, rpy = t[:3, 3], matrix_to_rpy(t[:3, :3])
    out: list[str] = []

    def collision(name: str, origin: str, geometry: str) -> None:
        out.extend([f'{indent}<collision name="{name}">', f'{indent}  {origin}',
                    f'{indent}  <geometry>{geometry}</geometry>', f'{indent}</collision>'])

    s = shape.size
    if shape.kind == 'sphere' or (shape.kind == 'capsule' and s[1] == 0):
        collision(shape.name, _origin(xyz), f'<sphere radius="{_fmt(s[0])}"/>')
        return out, []
    if shape.kind == 'box':
        collision(shape.name, _origin(xyz, rpy), f'<box size="{_vec(s)}"/>')
        return out, []
    if shape.kind == 'cylinder':
        collision(shape.name, _origin(xyz, rpy),
                  f'<cylinder radius="{_fmt(s[0])}" length="{_fmt(s[1])}"/>')
        return out, []
    if shape.kind == 'capsule':
        a, b, r = shape.segment()
        collision(shape.name, _origin(xyz, rpy),
                  f'<cylinder radius="{_fmt(r)}" length="{_fmt(s[1])}"/>')
        for suffix, end in (('a', a), ('b', b)):
            collision(f'{shape.name}_end_{suffix}', _origin(end), f'<sphere radius="{_fmt(r)}"/>')
        return out, [shape.name]
    raise RobotDescriptionError(f'shape {shape.name!r}: a {shape.kind} has no URDF collision')


def _shape_elements(shapes: Sequence[ShapeSpec], material: Callable[[ShapeSpec], str],
                    indent: str) -> list[str]:
    """Return the visuals and the collision elements of one link's shapes."""
    lines: list[str] = []
    capsules: list[str] = []
    for s in shapes:
        lines += _visuals(s, material(s), indent)
    for s in shapes:
        elements, names = _collisions(s, indent)
        lines += elements
        capsules += names
    if capsules:
        lines.append(f'{indent}<collision_checking>')
        lines += [f'{indent}  <capsule name="{name}"/>' for name in capsules]
        lines.append(f'{indent}</collision_checking>')
    return lines


def _inertial(node: dict | None, indent: str) -> list[str]:
    if not node:
        return []
    ixx, iyy, izz = node['inertia']
    return [f'{indent}<inertial>', f'{indent}  {_origin(node["com"])}',
            f'{indent}  <mass value="{_fmt(node["mass"])}"/>',
            f'{indent}  <inertia ixx="{_fmt(ixx)}" ixy="0" ixz="0" iyy="{_fmt(iyy)}" iyz="0" '
            f'izz="{_fmt(izz)}"/>', f'{indent}</inertial>']


def _arm_joints(d: RobotDescription) -> list[tuple[str, str, str, tuple, tuple, tuple]]:
    """UR5 chain of ur_description: (joint, parent, child, xyz, rpy, axis) without prefix."""
    u = d.ur5
    return [
        ('shoulder_pan_joint', 'base_link', 'shoulder_link',
         (0, 0, u['shoulder_height']), (0, 0, 0), (0, 0, 1)),
        ('shoulder_lift_joint', 'shoulder_link', 'upper_arm_link',
         (0, u['shoulder_offset'], 0), (0, _HALF_PI, 0), (0, 1, 0)),
        ('elbow_joint', 'upper_arm_link', 'forearm_link',
         (0, -u['elbow_offset'], u['upper_arm_length']), (0, 0, 0), (0, 1, 0)),
        ('wrist_1_joint', 'forearm_link', 'wrist_1_link',
         (0, 0, u['forearm_length']), (0, _HALF_PI, 0), (0, 1, 0)),
        ('wrist_2_joint', 'wrist_1_link', 'wrist_2_link',
         (0, u['wrist_1_length'], 0), (0, 0, 0), (0, 0, 1)),
        ('wrist_3_joint', 'wrist_2_link', 'wrist_3_link',
         (0, 0, u['wrist_2_length']), (0, 0, 0), (0, 1, 0)),
    ]


def _arm_material(link: str, side: str, shape: ShapeSpec) -> str:
    if link == 'tool0':
        return 'hand_black'
    short = shape.name[len(side) + 1:]
    return 'ur_blue' if short in ('base', 'shoulder', 'wrist_1', 'wrist_3') else 'ur_grey'


def generate_urdf(description: RobotDescription) -> str:
    """Return the URDF text of the dual-UR5 robot described by the YAML.

    Link and joint names: ``torso`` (root), then per side ``{side}_base_link``
    … ``{side}_wrist_3_link``, ``{side}_tool0`` (tool flange, ur_description's
    tool0) and ``{side}_base`` (the UR controller's base frame, base_link
    turned by π about z); joints ``{side}_shoulder_pan_joint`` … and the
    fixed ``{side}_mount_joint`` (torso → base_link). Collision elements
    are named after the description's shapes (``left_upper_arm``, ``neck``;
    a capsule's end spheres ``<name>_end_a``/``<name>_end_b``) and come after
    the link's visuals, in the description's order.
    """
    d = description
    lim = d.position_limit
    ind = '  '
    lines = ['<?xml version="1.0"?>',
             '<!-- Generated by hdrrt_ros.tools.urdf_gen from config/robot/dual_ur5.yaml',
             f'     (sha256 {d.sha256}). Do not edit: edit the YAML and regenerate. -->',
             f'<robot name="{d.name}">']
    for name, rgba in _MATERIALS.items():
        lines.append(f'{ind}<material name="{name}"><color rgba="{rgba}"/></material>')
    # torso with the torso/head shapes and a visual-only bracket to each shoulder mount
    lines.append(f'{ind}<link name="torso">')
    lines += _shape_elements(d.torso_shapes, lambda s: 'torso_grey', ind * 2)
    for side in SIDES:
        mount = d.mount_placement(side)[:3, 3]
        inner = np.array([mount[0], math.copysign(0.12, mount[1]), mount[2]])
        bracket = ShapeSpec(f'{side}_bracket', 'cylinder', 'torso', np.eye(4), (0.03, 1.0))
        axis = mount - inner
        length = float(np.linalg.norm(axis))
        if length > 1e-9:
            rot = np.eye(4)
            rot[:3, :3] = rotation_z_to(axis / length)
            rot[:3, 3] = 0.5 * (mount + inner)
            bracket = ShapeSpec(bracket.name, 'cylinder', 'torso', rot, (0.03, length))
            lines += _visuals(bracket, 'torso_grey', ind * 2)
    lines.append(f'{ind}</link>')
    arm_shapes: dict[str, list[ShapeSpec]] = {}
    for s in d.arm_shapes:
        arm_shapes.setdefault(s.frame, []).append(s)
    for side in SIDES:
        mount = d.mount_placement(side)
        lines += [f'{ind}<joint name="{side}_mount_joint" type="fixed">',
                  f'{ind * 2}<parent link="torso"/>', f'{ind * 2}<child link="{side}_base_link"/>',
                  f'{ind * 2}{_origin(mount[:3, 3], matrix_to_rpy(mount[:3, :3]))}',
                  f'{ind}</joint>']
        links = ['base_link'] + [j[2] for j in _arm_joints(d)] + ['tool0']
        for link in links:
            lines.append(f'{ind}<link name="{side}_{link}">')
            shapes = [s.with_frame(f'{side}_{s.name}', f'{side}_{s.frame}')
                      for s in arm_shapes.get(link, [])]
            lines += _shape_elements(shapes, functools.partial(_arm_material, link, side),
                                     ind * 2)
            lines += _inertial(d.inertial.get(link), ind * 2)
            lines.append(f'{ind}</link>')
        for k, (joint, parent, child, xyz, rpy, axis) in enumerate(_arm_joints(d)):
            assert joint == ARM_JOINTS[k]
            lines += [f'{ind}<joint name="{side}_{joint}" type="revolute">',
                      f'{ind * 2}<parent link="{side}_{parent}"/>',
                      f'{ind * 2}<child link="{side}_{child}"/>',
                      f'{ind * 2}{_origin(xyz, rpy)}', f'{ind * 2}<axis xyz="{_vec(axis)}"/>',
                      f'{ind * 2}<limit lower="{_fmt(-lim)}" upper="{_fmt(lim)}" '
                      f'effort="{_fmt(d.effort_limit[k])}" '
                      f'velocity="{_fmt(d.velocity_limit[k])}"/>',
                      f'{ind}</joint>']
        lines += [f'{ind}<joint name="{side}_tool0_fixed_joint" type="fixed">',
                  f'{ind * 2}<parent link="{side}_wrist_3_link"/>',
                  f'{ind * 2}<child link="{side}_tool0"/>',
                  f'{ind * 2}{_origin((0, d.ur5["wrist_3_length"], 0), (-_HALF_PI, 0, 0))}',
                  f'{ind}</joint>',
                  f'{ind}<link name="{side}_base"/>',
                  f'{ind}<joint name="{side}_base_fixed_joint" type="fixed">',
                  f'{ind * 2}<parent link="{side}_base_link"/>',
                  f'{ind * 2}<child link="{side}_base"/>',
                  f'{ind * 2}{_origin((0, 0, 0), (0, 0, math.pi))}',
                  f'{ind}</joint>']
    lines.append('</robot>')
    return '\n'.join(lines) + '\n'

r"""Geometry of the dual-UR5 and its task scene as placed primitives, for drawing.

A :class:`RobotGeometry` reads ``urdf/dual_ur5.urdf`` with pinocchio: the
kinematic tree (the same one the planner uses), the ``<visual>`` primitives
with their material colours and, when the URDF has them, the ``<collision>``
primitives. A URDF without ``<collision>`` elements is drawn with the
simplified collision model of the robot description
(``config/robot/dual_ur5.yaml``: capsules, a box and a sphere), the shapes the
planner checks; :attr:`RobotGeometry.collision_source` says which.

Every primitive is placed in one link frame; :meth:`RobotGeometry.link_poses`
gives the placement of every link frame in the ``torso`` frame for a batch of
configurations, so a drawing moves link frames only.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import pinocchio as pin

__all__ = ['Primitive', 'RobotGeometry', 'primitive_from_shape', 'scene_primitives']

#: Colour of collision primitives (RGBA, 0–1): one translucent orange for all.
COLLISION_RGBA = (1.0, 0.55, 0.1, 0.55)
#: Colours of the task scene: table and held objects (RGBA, 0–1).
TABLE_RGBA = (0.62, 0.47, 0.33, 1.0)
HELD_RGBA = (0.85, 0.72, 0.2, 1.0)


@dataclass(frozen=True)
class Primitive:
    """One drawable primitive, placed in a link frame.

    Attributes
    ----------
    name : str
        Unique within its set (visual, collision or scene).
    link : str
        Frame it is attached to (``torso`` for static ones).
    kind : str
        ``box`` (size = lx, ly, lz), ``sphere`` (radius,), ``cylinder``
        (radius, length) or ``capsule`` (radius, length); cylinder and
        capsule axes are the z axis of ``placement``.
    size : tuple of float
        Dimensions [m] as listed for ``kind``.
    placement : ndarray of shape (4, 4)
        Primitive frame in ``link``.
    rgba : tuple of float
        Colour and opacity, each in [0, 1].
    """

    name: str
    link: str
    kind: str
    size: tuple
    placement: np.ndarray
    rgba: tuple


def _pin_primitive(name: str, link: str, geometry, placement: np.ndarray,
                   rgba: Sequence[float]) -> Primitive | None:
    """Convert a coal primitive of a pinocchio GeometryObject; None for other kinds."""
    kind = type(geometry).__name__
    rgba = tuple(float(c) for c in rgba)
    if kind == 'Box':
        return Primitive(name, link, 'box', tuple(2.0 * np.asarray(geometry.halfSide)),
                         placement, rgba)
    if kind == 'Sphere':
        return Primitive(name, link, 'sphere', (float(geometry.radius),), placement, rgba)
    if kind in ('Cylinder', 'Capsule'):
        return Primitive(name, link, kind.lower(),
                         (float(geometry.radius), 2.0 * float(geometry.halfLength)),
                         placement, rgba)
    return None


def primitive_from_shape(spec, rgba: Sequence[float]) -> Primitive | None:
    """Convert a :class:`~hdrrt_ros.robot.description.ShapeSpec`; None for a halfspace.

    Parameters
    ----------
    spec : ShapeSpec
        A shape of the robot description or of a scene file.
    rgba : sequence of 4 float
        Colour and opacity in [0, 1].
    """
    if spec.kind not in ('box', 'sphere', 'cylinder', 'capsule'):
        return None
    return Primitive(spec.name, spec.frame, spec.kind, tuple(float(s) for s in spec.size),
                     np.asarray(spec.placement, dtype=float), tuple(float(c) for c in rgba))


def scene_primitives(scene) -> tuple[Primitive, ...]:
    """Obstacles (torso frame) and held objects (tool frames) of a task scene.

    Parameters
    ----------
    scene : DualArmScene
        A loaded task scene (e.g. ``load_assembly_task().scene``).
    """
    out = [primitive_from_shape(o, TABLE_RGBA) for o in scene.obstacles]
    out += [primitive_from_shape(h, HELD_RGBA) for h in scene.held_objects]
    return tuple(p for p in out if p is not None)


class RobotGeometry:
    """Kinematic tree and drawable primitives of the dual-UR5 robot.

    Parameters
    ----------
    urdf_path : str or Path
        The robot's URDF (``urdf/dual_ur5.urdf``).
    description_shapes : sequence of ShapeSpec, optional
        Collision shapes of the robot description with their full frame
        names (:attr:`DualArmRobot.shapes`); drawn as the collision geometry
        when the URDF has no ``<collision>`` elements.

    Attributes
    ----------
    model : pinocchio.Model
    links : tuple of str
        Link frames (pinocchio BODY frames), the nodes a drawing moves.
    visual, collision : tuple of Primitive
        Primitives placed in those frames.
    collision_source : str
        ``urdf``, ``description`` or ``none``.
    """

    def __init__(self, urdf_path: str | Path, description_shapes: Sequence = ()) -> None:
        urdf = str(urdf_path)
        self.model = pin.buildModelFromUrdf(urdf)
        self._data = self.model.createData()
        self.links = tuple(f.name for f in self.model.frames if f.type == pin.FrameType.BODY)
        self._link_ids = tuple(int(self.model.getFrameId(n)) for n in self.links)
        self.visual = self._from_urdf(urdf, pin.GeometryType.VISUAL, None)
        collision = self._from_urdf(urdf, pin.GeometryType.COLLISION, COLLISION_RGBA)
        if collision:
            self.collision_source = 'urdf'
        else:
            collision = tuple(p for p in (primitive_from_shape(s, COLLISION_RGBA)
                                          for s in description_shapes) if p is not None)
            self.collision_source = 'description' if collision else 'none'
        self.collision = collision
        self._q_index: dict[str, int] = {}
        for j in range(1, self.model.njoints):
            if self.model.joints[j].nq == 1:
                self._q_index[self.model.names[j]] = self.model.joints[j].idx_q

    def _from_urdf(self, urdf: str, kind, rgba) -> tuple[Primitive, ...]:
        gm = pin.buildGeomFromUrdf(self.model, urdf, kind)
        out = []
        for g in gm.geometryObjects:
            frame = self.model.frames[g.parentFrame]
            # g.placement is in the parent joint's frame: re-express it in the link frame
            placement = (frame.placement.inverse() * g.placement).homogeneous
            p = _pin_primitive(g.name, frame.name, g.geometry, placement,
                               g.meshColor if rgba is None else rgba)
            if p is not None:
                out.append(p)
        return tuple(out)

    def configuration(self, positions: np.ndarray, joint_names: Sequence[str]) -> np.ndarray:
        """Map joint vectors named ``joint_names`` to pinocchio's q (missing joints at 0).

        Parameters
        ----------
        positions : ndarray of shape (p, m)
            Joint positions [rad], columns named by ``joint_names``.
        joint_names : sequence of m str
            URDF joint names of the columns.

        Returns
        -------
        ndarray of shape (p, nq)
        """
        positions = np.atleast_2d(np.asarray(positions, dtype=float))
        unknown = [n for n in joint_names if n not in self._q_index]
        if unknown:
            raise ValueError(f'joints {unknown} are not in the URDF; expected some of '
                             f'{sorted(self._q_index)}')
        if positions.shape[1] != len(joint_names):
            raise ValueError(f'positions have {positions.shape[1]} columns for '
                             f'{len(joint_names)} joint names')
        q = np.zeros((positions.shape[0], self.model.nq))
        q[:, [self._q_index[n] for n in joint_names]] = positions
        return q

    def link_poses(self, positions: np.ndarray, joint_names: Sequence[str]) -> np.ndarray:
        """Placements of every link frame in ``torso`` for a batch of configurations.

        Parameters
        ----------
        positions : ndarray of shape (p, m)
            Joint positions [rad], columns named by ``joint_names``.
        joint_names : sequence of m str
            URDF joint names of the columns.

        Returns
        -------
        ndarray of shape (p, len(links), 4, 4)
        """
        q = self.configuration(positions, joint_names)
        out = np.empty((q.shape[0], len(self.links), 4, 4))
        for i, qi in enumerate(q):
            pin.framesForwardKinematics(self.model, self._data, qi)
            for k, fid in enumerate(self._link_ids):
                out[i, k] = self._data.oMf[fid].homogeneous
        return out

    def points(self, positions: np.ndarray, joint_names: Sequence[str],
               frames: Sequence[str]) -> np.ndarray:
        """Origins of ``frames`` in ``torso`` for a batch of configurations.

        Returns
        -------
        ndarray of shape (p, len(frames), 3) [m]
        """
        index = [self.links.index(f) for f in frames]
        return self.link_poses(positions, joint_names)[:, index][..., :3, 3]

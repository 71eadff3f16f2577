"""Scene provider of the potential field (Eqs. 5–6 of [1]) for the dual-UR5 robot.

:class:`DualArmScene` implements :class:`~hdrrt_ros.core.scene.Scene` with
pinocchio and coal: the robot's collision model (:mod:`hdrrt_ros.robot.model`),
obstacles fixed in the torso frame (spheres, capsules, boxes, cylinders,
half-spaces) and objects held in the hands. Held objects count as part of
their hand's arm: d(L_q, R_q) of Eq. (5) includes them, and so does
d(A_q, O_j) of Eq. (6).

The collision pairs are split into groups, each with its own
``GeometryData`` whose other pairs are deactivated: the left–right group
(Eq. 5), one group per (arm, obstacle) (Eq. 6) and the remaining self pairs
(arm × own arm, arm × torso/head, held object × torso/own arm) in four
sub-groups per arm (see :func:`_self_kind`), each with its own motion bound
(:meth:`DualArmScene.motion_bounds`) for certifying motions. One
``computeDistances`` per group returns the index of its closest pair, so a
query costs a few C++ calls per configuration and no Python loop over pairs.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pinocchio as pin

from ..core.errors import InvalidProblemError
from ..core.scene import SceneGradient, SceneQuery
from ..io.files import load_yaml_mapping
from ..io.resources import find_share_file
from .description import parse_shape, RobotDescriptionError, ShapeSpec, SIDES
from .model import DualArmRobot

__all__ = ['SceneFileError', 'DualArmScene', 'AssemblyTask', 'load_assembly_task',
           'load_scene']

_OBSTACLE_SHAPES = ('sphere', 'capsule', 'box', 'cylinder', 'halfspace')
_HELD_SHAPES = ('sphere', 'capsule', 'box', 'cylinder')


class SceneFileError(RobotDescriptionError):
    """A scene YAML file is malformed or inconsistent with the robot."""


@dataclass
class _Group:
    """Collision pairs whose minimum distance is one output of a query."""

    name: str
    pairs: np.ndarray           # indices into the geometry model's collision pairs
    data: Any                   # pinocchio.GeometryData with only these pairs active
    results: list               # its distanceResults (live references)


class DualArmScene:
    """Dual-UR5 robot, obstacles and held objects as a :class:`Scene`.

    Parameters
    ----------
    robot : DualArmRobot, optional
        The robot (the shipped URDF and description by default).
    obstacles : sequence of ShapeSpec
        Obstacles O_j, frame ``torso`` (x forward, y left, z up).
    held_objects : sequence of ShapeSpec
        Objects rigidly attached to a frame of one arm (e.g. ``left_tool0``);
        they are checked against the other arm and its objects, the
        obstacles, the torso/head and the links of their own arm not on the
        joint they are attached to.
    name : str
        Name used in messages.
    gjk_tolerance : float
        Tolerance [m] of coal's GJK/EPA (pairs without a closed-form
        distance: boxes, cylinders); coal's default is 1e-6.

    Attributes
    ----------
    n_joints, n_arms, has_arm_pair, n_obstacles
        As the :class:`~hdrrt_ros.core.scene.Scene` protocol asks (12, 2, True).
    displacement_bound : float
        K [m/rad] with |d_ab(q') − d_ab(q)| ≤ K ‖q' − q‖₂ for every collision
        pair (a, b) and ‖p(q') − p(q)‖ ≤ K ‖q' − q‖₂ for every point of the
        model; see :meth:`arm_reach_bounds`.
    point_displacement_bound : float
        The bound for single points only, max over the arms of ‖r‖₂.
    pairs : tuple of (str, str)
        Every collision pair checked, as geometry names.
    """

    n_joints = 12
    n_arms = 2
    has_arm_pair = True
    #: Typical time of one configuration in :meth:`query` [s] (30–90 µs measured on
    #: the assembly task, 2-core machine): a batching hint for planners.
    query_cost_s = 5e-5

    def __init__(self, robot: DualArmRobot | None = None,
                 obstacles: Sequence[ShapeSpec] = (), held_objects: Sequence[ShapeSpec] = (),
                 name: str = 'dual_arm_scene', gjk_tolerance: float = 1e-9) -> None:
        self.robot = robot or DualArmRobot()
        self.name = name
        r = self.robot
        self.model = r.model
        gm = r.geometry_model.copy()
        self.geometry_model = gm
        self.obstacles = tuple(obstacles)
        self.held_objects = tuple(held_objects)
        names = [o.name for o in gm.geometryObjects]
        for spec in self.obstacles + self.held_objects:
            if spec.name in names:
                raise SceneFileError(f'{name}: shape name {spec.name!r} is used twice '
                                     f'(robot shapes: {names})')
            names.append(spec.name)
        self._shapes = dict(r.shapes)
        self._shapes.update({spec.name: spec for spec in self.obstacles + self.held_objects})
        for o in self.obstacles:
            if o.frame != 'torso':
                raise SceneFileError(f'{name}: obstacle {o.name!r} is in frame {o.frame!r}; '
                                     'expected torso')
            r.add_shape(gm, o)
        held_side = {}
        for h in self.held_objects:
            side = h.frame.split('_', 1)[0]
            if side not in SIDES or not r.model.existFrame(h.frame):
                raise SceneFileError(
                    f'{name}: held object {h.name!r} attached to {h.frame!r}; expected a '
                    'frame of one arm, e.g. left_tool0 or right_tool0')
            held_side[h.name] = side
            r.add_shape(gm, h)
        self.held_side = held_side
        self.n_obstacles = len(self.obstacles)
        self.obstacle_names = tuple(o.name for o in self.obstacles)
        joint = {o.name: o.parentJoint for o in gm.geometryObjects}
        arm = {s: list(r.arm_geometries[s]) for s in SIDES}
        for h, s in held_side.items():
            arm[s].append(h)
        self.arm_bodies = {s: tuple(v) for s, v in arm.items()}
        other = {'left': 'right', 'right': 'left'}
        groups: dict[str, list[tuple[str, str]]] = {'arms': [], 'self': []}
        for a, b in r.self_collision_pairs():
            side_a, side_b = a.split('_', 1)[0], b.split('_', 1)[0]
            both_arms = side_a in SIDES and side_b in SIDES and side_a != side_b
            groups['arms' if both_arms else 'self'].append((a, b))
        for h, s in held_side.items():
            groups['arms'] += [(h, b) for b in r.arm_geometries[other[s]]]
            groups['arms'] += [(h, g) for g, sg in held_side.items()
                               if sg == other[s] and s == 'left']
            groups['self'] += [(h, t) for t in r.torso_geometries]
            groups['self'] += [(h, b) for b in r.arm_geometries[s] if joint[b] != joint[h]]
        # self pairs by (side, chain joint of the deeper body): each sub-group gets
        # its own motion bound, with only the joints between the two bodies
        tables = self._reach_tables()
        chains = {s: [r.model.getJointId(n) for n in r.joint_names if n.startswith(s + '_')]
                  for s in SIDES}
        on_chain = {j: (s, i) for s, chain in chains.items() for i, j in enumerate(chain)}
        q_index = {s: [i for i, n in enumerate(r.joint_names) if n.startswith(s + '_')]
                   for s in SIDES}
        self_groups: dict[str, list[tuple[str, str]]] = {}
        self._self_bounds: dict[str, np.ndarray] = {}
        for a, b in groups.pop('self'):
            ia = on_chain.get(joint[a], (None, -1))
            ib = on_chain.get(joint[b], (None, -1))
            (side, deep), (_, shallow) = (ia, ib) if ia[1] >= ib[1] else (ib, ia)
            gname = f'self:{side}:{_self_kind(shallow, deep)}'
            self_groups.setdefault(gname, []).append((a, b))
            # |Δd| ≤ Σ_{shallow < k ≤ deep} R[k, deep] |Δq_k|: only the joints between
            # the bodies change their relative placement
            vec = self._self_bounds.setdefault(gname, np.zeros(12))
            ks = np.arange(shallow + 1, deep + 1)
            idx = np.asarray(q_index[side])[ks]
            vec[idx] = np.maximum(vec[idx], tables[side][ks, deep])
        groups = {'arms': groups['arms'], **self_groups,
                  **{k: v for k, v in groups.items() if k != 'arms'}}
        for s in SIDES:
            for o in self.obstacle_names:
                groups[f'{s}:{o}'] = [(b, o) for b in self.arm_bodies[s]]
        self._check_static(groups)
        pairs: list[tuple[str, str]] = []
        self._groups: dict[str, _Group] = {}
        for gname, plist in groups.items():
            start = len(pairs)
            for a, b in plist:
                gm.addCollisionPair(pin.CollisionPair(gm.getGeometryId(a), gm.getGeometryId(b)))
                pairs.append((a, b))
            self._groups[gname] = _Group(gname, np.arange(start, len(pairs)), None, [])
        self.pairs = tuple(pairs)
        n_pairs = len(pairs)
        for g in self._groups.values():
            gd = pin.GeometryData(gm)
            active = np.zeros(n_pairs, dtype=bool)
            active[g.pairs] = True
            for k in np.flatnonzero(~active):
                gd.deactivateCollisionPair(int(k))
            for req in gd.distanceRequests:
                # GJK/EPA (boxes, cylinders) stop at 1e-6 by default: tighter, so that
                # distances are smooth to ~1e-9 m and gradients check against differences
                req.gjk_tolerance = gjk_tolerance
                req.epa_tolerance = gjk_tolerance
            g.data, g.results = gd, list(gd.distanceResults)
        self._active = [g for g in self._groups.values() if g.pairs.size]
        col = {g.name: i for i, g in enumerate(self._active)}
        self._col_arms = col.get('arms')
        self._col_obstacles = np.array([[col.get(f'{s}:{o}', -1) for o in self.obstacle_names]
                                        for s in SIDES], dtype=np.intp).reshape(2, -1)
        self._data = r.create_data()
        self._full_data = pin.GeometryData(gm)
        for req in self._full_data.distanceRequests:
            req.gjk_tolerance = req.epa_tolerance = gjk_tolerance
        self._pair_joints = np.array([[joint[a], joint[b]] for a, b in pairs], dtype=np.intp)
        self._to_pin = r._to_pin
        self._identity_order = bool(np.all(self._to_pin == np.arange(12)))
        reach = self.arm_reach_bounds()
        k_arm = {s: float(np.linalg.norm(reach[s])) for s in SIDES}
        self.point_displacement_bound = max(k_arm.values())
        # a left–right pair: |Δd| ≤ K_L‖Δq_L‖ + K_R‖Δq_R‖ ≤ √(K_L² + K_R²) ‖Δq‖ (Cauchy–Schwarz)
        self.displacement_bound = float(np.hypot(k_arm['left'], k_arm['right']))
        # motion_bounds: L_g(Δq) = Σ_k M[k, g] |Δq_k|, one column per active group
        arm_rows = {}
        for side in SIDES:
            arm_rows[side] = np.zeros(12)
            arm_rows[side][q_index[side]] = reach[side]
        bound_matrix = np.zeros((12, len(self._active)))
        for c, g in enumerate(self._active):
            if g.name == 'arms':
                bound_matrix[:, c] = arm_rows['left'] + arm_rows['right']
            elif g.name in self._self_bounds:
                bound_matrix[:, c] = self._self_bounds[g.name]
            else:
                bound_matrix[:, c] = arm_rows[g.name.split(':', 1)[0]]
        self._bound_matrix = bound_matrix

    # -- construction helpers ------------------------------------------------------
    def _check_static(self, groups: dict) -> None:
        """Reject obstacles that touch the torso, head or a base (every q would be invalid)."""
        r = self.robot
        gm = self.geometry_model
        fixed = list(r.torso_geometries) + [r.arm_geometries[s][0] for s in SIDES]
        fixed = [f for f in fixed
                 if gm.geometryObjects[gm.getGeometryId(f)].parentJoint == 0]
        probe = gm.copy()
        probe.removeAllCollisionPairs()
        checks = [(o, f) for o in self.obstacle_names for f in fixed]
        for o, f in checks:
            probe.addCollisionPair(pin.CollisionPair(probe.getGeometryId(o),
                                                     probe.getGeometryId(f)))
        if not checks:
            return
        gd = pin.GeometryData(probe)
        data = r.create_data()
        pin.computeDistances(r.model, data, probe, gd, pin.neutral(r.model))
        for (o, f), res in zip(checks, gd.distanceResults):
            if res.min_distance <= 0.0:
                raise SceneFileError(
                    f'{self.name}: obstacle {o!r} intersects the robot\'s {f!r} (fixed to the '
                    f'torso; penetration {-res.min_distance:.3f} m): every configuration would '
                    'be in collision')

    def arm_reach_bounds(self) -> dict[str, np.ndarray]:
        """Return r_k [m] per arm: a bound on every model point's distance from joint axis k.

        A point p of a link moves, along any C-space segment, with
        ṗ = Σ_k ω_k × (p − o_k) q̇_k, and |ω_k × (p − o_k)| = dist(p, axis_k) ≤ r_k,
        so ‖Δp‖ ≤ Σ_k r_k |Δq_k| ≤ ‖r‖₂ ‖Δq‖₂ (Cauchy–Schwarz). r_k comes from
        the chain: p − o_k = Σ_{i=k+1}^{j} (o_i − o_{i−1}) + (p − o_j) for a point
        on joint j; each joint offset is a constant vector of its parent link,
        so its norm bounds its contribution. While the joints after k keep
        their axes parallel to axis k (shoulder_lift, elbow, wrist_1 of a UR5),
        the offsets' components along that axis never change the distance to
        it, and only their perpendicular norm is added. Shapes add the
        distance of their farthest point from their joint origin (capsule end
        + radius; bounding sphere for boxes and cylinders). Held objects are
        included. Within one arm the same bound holds for the distance of any
        two of its bodies (it only depends on the joints between them), and a
        left–right pair changes by at most K_L‖Δq_L‖ + K_R‖Δq_R‖.
        """
        return {side: table.max(axis=1) for side, table in self._reach_tables().items()}

    def _reach_tables(self) -> dict[str, np.ndarray]:
        """Return R[k, i] per arm: r_k of :meth:`arm_reach_bounds` for the shapes on joint i.

        R[k, i] = 0 for i < k; r_k = max_i R[k, i].
        """
        r = self.robot
        model = r.model
        gm = self.geometry_model
        data = model.createData()
        pin.forwardKinematics(model, data, pin.neutral(model))
        out = {}
        for side in SIDES:
            chain = [model.getJointId(n) for n in r.joint_names if n.startswith(side + '_')]
            origin = [data.oMi[j].translation.copy() for j in chain]
            axis = [data.oMi[j].rotation @ _joint_axis(model, j) for j in chain]
            # shape points (world, q = 0) and radii per chain joint
            shapes: dict[int, list[tuple[np.ndarray, float]]] = {j: [] for j in chain}
            for obj in gm.geometryObjects:
                if obj.parentJoint not in shapes:
                    continue
                spec = self._shapes[obj.name]
                a, b, rad = spec.segment()
                pts = [_shape_point(data, obj, spec, x) for x in (a, b)]
                shapes[obj.parentJoint].append((np.array(pts), rad))
            table = np.zeros((len(chain), len(chain)))
            for k in range(len(chain)):
                ak = axis[k]
                parallel = True
                acc = 0.0
                for i in range(k, len(chain)):
                    if i > k:
                        step = origin[i] - origin[i - 1]
                        if parallel:
                            step = step - (step @ ak) * ak
                        acc += float(np.linalg.norm(step))
                        parallel = parallel and abs(abs(axis[i] @ ak) - 1.0) < 1e-9
                    for pts, rad in shapes[chain[i]]:
                        rel = pts - origin[i]
                        if parallel:
                            rel = rel - np.outer(rel @ ak, ak)
                        table[k, i] = max(table[k, i],
                                          acc + float(np.max(np.linalg.norm(rel, axis=1))) + rad)
            out[side] = table
        return out

    # -- Scene protocol ------------------------------------------------------------------
    def _configurations(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.ndim == 1:
            q = q[None]
        if q.ndim != 2 or q.shape[1] != 12:
            raise InvalidProblemError(
                f'{self.name}: q has shape {q.shape}; expected (m, 12) joint values '
                f'({self.robot.joint_names[0]} … {self.robot.joint_names[-1]})')
        if not np.isfinite(q).all():
            rows = np.flatnonzero(~np.isfinite(q).all(axis=1))
            raise InvalidProblemError(f'{self.name}: non-finite q in rows {rows[:5].tolist()}')
        return q if self._identity_order else self.robot.to_pinocchio(q)

    def group_distances(self, q: np.ndarray) -> np.ndarray:
        """Return the signed minimum distance [m] of each active pair group, shape (m, n_groups).

        Negative values are penetration depths (coal). Group order: ``arms``,
        the self sub-groups ``self:{side}:{shoulder,torso,arm,wrist}``, then
        ``{side}:{obstacle}`` (see :attr:`group_names`).
        """
        qp = self._configurations(q)
        model, data, gm = self.model, self._data, self.geometry_model
        groups = self._active
        out = np.empty((qp.shape[0], len(groups)))
        fk, update, distances = pin.forwardKinematics, pin.updateGeometryPlacements, \
            pin.computeDistances
        for i in range(qp.shape[0]):
            fk(model, data, qp[i])
            row = out[i]
            for g, grp in enumerate(groups):
                update(model, data, gm, grp.data)
                row[g] = grp.results[distances(gm, grp.data)].min_distance
        return out

    @property
    def group_names(self) -> tuple[str, ...]:
        """Names of the columns of :meth:`group_distances`."""
        return tuple(g.name for g in self._active)

    def query(self, q: np.ndarray) -> SceneQuery:
        """Check validity and compute the distances of Eqs. (5)–(6) of [1] for q (m, 12).

        Returns
        -------
        SceneQuery
            ``arms`` (m,) = d(L_q, R_q) over every left–right pair (held
            objects with their hand's arm), ``obstacles`` (m, 2, n_obstacles)
            = d(A_q, O_j), ``clearance`` (m,) = minimum over every pair,
            colliding pairs at 0 and their configurations invalid.
        """
        d = self.group_distances(q)
        low = d.min(axis=1)
        valid = low > 0.0
        np.maximum(d, 0.0, out=d)
        arms = d[:, self._col_arms] if self._col_arms is not None else np.full(len(d), np.inf)
        obstacles = d[:, self._col_obstacles] if self.n_obstacles else np.zeros((len(d), 2, 0))
        return SceneQuery(valid, arms, obstacles, np.maximum(low, 0.0), d)

    def motion_bounds(self, delta: np.ndarray) -> np.ndarray:
        r"""Bound how much each group distance changes along straight motions, (m, n_groups).

        For the motion q → q + Δq and every s ∈ [0, 1],
        |d_g(q + sΔq) − d_g(q)| ≤ s L_g(Δq), where d_g is the minimum distance of
        group g (the columns of :meth:`group_distances` and of
        ``SceneQuery.group_clearance``) and, with the per-joint reach r_k of
        :meth:`arm_reach_bounds`,

        .. math::

            K_A(Δq) = \sum_{k \in A} r_k |Δq_k|, \qquad
            L_g = \begin{cases} K_L + K_R & \text{left–right pairs}\\
                  \max_{(a, b) \in g} \sum_{a < k \le b} R_{kb} |Δq_k|
                    & \text{self pairs of arm } A\\
                  K_A & \text{arm } A \text{ – obstacle} \end{cases}

        For a self pair, body a is on chain joint a (−1: torso, head, base)
        and body b on joint b > a: only the joints between them change their
        relative placement, and R_kb (:meth:`_reach_tables`) bounds how far the
        shapes on joint b are from axis k; a sub-group takes the largest
        coefficient of its pairs per joint (an upper bound of the max). Each
        bound is at most :attr:`displacement_bound`·‖Δq‖ (Cauchy–Schwarz) and
        usually much smaller: it uses the motion's direction and only the
        joints that move the group's bodies. All are linear in |Δq|:
        L = |Δq| M with a fixed (12, n_groups) matrix M.

        Parameters
        ----------
        delta : ndarray of shape (m, 12)
            Motion vectors Δq [rad], in the order of the robot's joint names.

        Returns
        -------
        ndarray of shape (m, n_groups)
            L_g(Δq) [m].
        """
        return np.abs(delta) @ self._bound_matrix

    def gradient(self, q: np.ndarray) -> SceneGradient:
        """Gradients ∂d/∂q of d(L_q, R_q) and d(A_q, O_j) at one configuration q (12,).

        For the closest pair of a distance, with witness points p_1 on body 1
        and p_2 on body 2 and the unit normal n from p_1 to p_2 (coal), the
        distance d = nᵀ(p_2 − p_1) changes as ∂d/∂q = nᵀ(J_{p_2} − J_{p_1}), where
        J_p is the Jacobian of the body-fixed point p (the witness points' own
        sliding on the surfaces does not change d to first order). With
        pinocchio's WORLD joint Jacobian J = [J_v; J_ω], nᵀJ_p = nᵀJ_v + (p × n)ᵀJ_ω.
        Distances are smooth only while the closest pair and its witness
        features do not switch; at a switch this is one of the one-sided
        gradients.
        """
        group_gradient = self._group_gradient_at(q)
        arms = group_gradient(self._active[self._col_arms]) if self._col_arms is not None \
            else None
        obstacles = np.zeros((2, self.n_obstacles, 12))
        for s in range(2):
            for o in range(self.n_obstacles):
                obstacles[s, o] = group_gradient(self._active[self._col_obstacles[s, o]])
        return SceneGradient(arms, obstacles)

    def group_gradients(self, q: np.ndarray) -> np.ndarray:
        """Gradients ∂d_g/∂q of every group distance at one configuration q (12,), (n_groups, 12).

        Rows in the order of :attr:`group_names` (the columns of
        :meth:`group_distances`), each computed as in :meth:`gradient` from its
        closest pair's witness points (for a pair in contact: coal's
        penetration normal and points).
        """
        group_gradient = self._group_gradient_at(q)
        return np.array([group_gradient(g) for g in self._active])

    def _group_gradient_at(self, q: np.ndarray):
        """Return grp → ∂d/∂q (12,) of a group's closest pair at q (Jacobians made once)."""
        qp = self._configurations(np.asarray(q, dtype=float).reshape(1, -1))[0]
        model, data, gm = self.model, self._data, self.geometry_model
        pin.computeJointJacobians(model, data, qp)
        jac: dict[int, np.ndarray] = {}

        def point_row(joint: int, p: np.ndarray, n: np.ndarray) -> np.ndarray:
            if joint == 0:
                return np.zeros(model.nv)
            if joint not in jac:
                jac[joint] = pin.getJointJacobian(model, data, int(joint), pin.WORLD)
            j = jac[joint]
            return n @ j[:3] + np.cross(p, n) @ j[3:]

        def group_gradient(grp: _Group) -> np.ndarray:
            pin.updateGeometryPlacements(model, data, gm, grp.data)
            k = pin.computeDistances(gm, grp.data)
            res = grp.results[k]
            n = np.asarray(res.normal)
            j1, j2 = self._pair_joints[k]
            g = point_row(j2, res.getNearestPoint2(), n) - point_row(j1, res.getNearestPoint1(), n)
            return g if self._identity_order else self.robot.from_pinocchio(g)

        return group_gradient

    # -- diagnostics ---------------------------------------------------------------------
    def pair_distances(self, q: np.ndarray) -> np.ndarray:
        """Return the signed distance [m] of every pair of :attr:`pairs`, shape (m, n_pairs)."""
        qp = self._configurations(q)
        gd = self._full_data
        results = list(gd.distanceResults)
        out = np.empty((qp.shape[0], len(self.pairs)))
        for i, x in enumerate(qp):
            pin.computeDistances(self.model, self._data, self.geometry_model, gd, x)
            out[i] = [r.min_distance for r in results]
        return out

    def colliding_pairs(self, q: np.ndarray) -> list[tuple[str, str, float]]:
        """Return the pairs in contact at one configuration: (name_a, name_b, distance ≤ 0)."""
        d = self.pair_distances(np.asarray(q, dtype=float).reshape(1, -1))[0]
        return [(*self.pairs[k], float(d[k])) for k in np.flatnonzero(d <= 0.0)]

    def check_collision_free(self, q: np.ndarray, what: str = 'q') -> np.ndarray:
        """Verify that one configuration (12,) is within limits and collision-free.

        Held objects are part of the check. Returns q as a float array.

        Raises
        ------
        InvalidProblemError
            Naming ``what``, the joint outside its limits or the colliding
            pairs with their penetration depths.
        """
        q = self.robot.check_q(q, what)
        if q.ndim != 1:
            raise InvalidProblemError(f'{what}: expected one configuration of 12 values')
        q = self.robot.configuration_space().check_configuration(q, what)
        hits = self.colliding_pairs(q)
        if hits:
            text = ', '.join(f'{a}–{b} ({-d * 1000:.1f} mm deep)' for a, b, d in hits[:8])
            more = f' and {len(hits) - 8} more' if len(hits) > 8 else ''
            raise InvalidProblemError(f'{what} is in collision in scene {self.name!r}: '
                                      f'{text}{more}')
        return q


def _self_kind(shallow: int, deep: int) -> str:
    """Sub-group of a self pair from the chain indices (0 = shoulder pan) of its bodies.

    ``shallow`` is −1 for the torso, head or an arm's base. Few sub-groups (each
    costs a distance call per configuration), split where the bound differs
    most: bodies moved by the shoulder joints only (the shoulder housings next
    to the torso, ~30 mm at the task's start and goal), other bodies against
    the torso, wrist-area pairs (only the wrist joints move them relative to
    each other) and the remaining pairs within an arm.
    """
    if shallow < 0:
        return 'shoulder' if deep <= 1 else 'torso'
    return 'wrist' if shallow >= 2 else 'arm'


def _joint_axis(model: pin.Model, joint: int) -> np.ndarray:
    """Return the unit rotation axis of a revolute joint in its own frame."""
    short = model.joints[joint].shortname()
    for suffix, axis in (('RX', (1.0, 0.0, 0.0)), ('RY', (0.0, 1.0, 0.0)),
                         ('RZ', (0.0, 0.0, 1.0))):
        if short.endswith(suffix):
            return np.array(axis)
    if hasattr(model.joints[joint], 'axis'):
        a = np.asarray(model.joints[joint].axis, dtype=float)
        return a / np.linalg.norm(a)
    raise InvalidProblemError(f'joint {model.names[joint]!r} ({short}) is not revolute')


def _shape_point(data: pin.Data, obj: Any, spec: ShapeSpec, x: np.ndarray) -> np.ndarray:
    """Return the world position of a point x given in a shape's link frame (data's q)."""
    # obj.placement = joint ← frame ← shape; spec.placement = frame ← shape
    joint_from_shape = obj.placement
    shape_from_x = pin.SE3(spec.placement).inverse().act(x)
    return data.oMi[obj.parentJoint].act(joint_from_shape.act(shape_from_x))


# -- scene files -----------------------------------------------------------------------
@dataclass(frozen=True)
class AssemblyTask:
    """A dual-arm task scene as loaded from YAML (the assembly task of [1] by default).

    Attributes
    ----------
    name : str
    path : Path
        Source file; ``sha256`` is its hash (results are tied to it).
    scene : DualArmScene
    q_start, q_goal : ndarray of shape (12,) or None
        Verified within limits and collision-free (held objects included)
        when given.
    description : str
    """

    name: str
    path: Path
    sha256: str
    scene: DualArmScene
    q_start: np.ndarray | None
    q_goal: np.ndarray | None
    description: str = ''


def _scene_error(path: Path, key: str, msg: str) -> SceneFileError:
    return SceneFileError(f'{path}: {key}: {msg}')


def load_scene(path: str | Path, robot: DualArmRobot | None = None
               ) -> tuple[DualArmScene, dict, str]:
    """Build a :class:`DualArmScene` from a scene YAML file.

    The file has ``format_version: 1``, ``name``, optional ``robot``
    (``description`` and ``urdf``, paths inside the package share or
    absolute), ``obstacles`` (shapes in the torso frame, see
    :func:`~hdrrt_ros.robot.model.parse_shape`) and ``held_objects`` (shapes
    with ``attached_to: left_tool0`` or another arm frame; the placement is in
    that frame).

    Returns
    -------
    scene : DualArmScene
    data : dict
        The parsed YAML.
    sha256 : str
        Hash of the file.

    Raises
    ------
    SceneFileError
        Naming the file and field of a missing, unknown or wrong entry.
    """
    path = Path(path)
    try:
        data, digest = load_yaml_mapping(path, error=RobotDescriptionError)
    except RobotDescriptionError as err:
        raise SceneFileError(str(err)) from err
    if data.get('format_version') != 1:
        raise _scene_error(path, 'format_version',
                           f'expected 1, got {data.get("format_version")!r}')
    known = {'format_version', 'name', 'description', 'robot', 'frame', 'obstacles',
             'held_objects', 'q_start', 'q_goal', 'start_goal_source', 'notes'}
    unknown = sorted(set(data) - known)
    if unknown:
        raise _scene_error(path, '(top level)', f'unknown key(s) {unknown}; expected some of '
                                                f'{sorted(known)}')
    if data.get('frame', 'torso') != 'torso':
        raise _scene_error(path, 'frame', f'expected torso, got {data.get("frame")!r}')
    if robot is None:
        node = data.get('robot') or {}
        if not isinstance(node, dict):
            raise _scene_error(path, 'robot', 'expected a mapping {description, urdf}')

        def locate(key: str, default: str) -> Path:
            raw = node.get(key, default)
            if not isinstance(raw, str):
                raise _scene_error(path, f'robot.{key}', f'expected a path, got {raw!r}')
            p = Path(raw)
            if p.is_absolute():
                return p
            try:
                return find_share_file(raw, RobotDescriptionError)
            except RobotDescriptionError as err:
                raise _scene_error(path, f'robot.{key}', str(err)) from err

        try:
            robot = DualArmRobot(locate('urdf', 'urdf/dual_ur5.urdf'),
                                 locate('description', 'config/robot/dual_ur5.yaml'))
        except RobotDescriptionError as err:
            raise _scene_error(path, 'robot', str(err)) from err
    where = str(path)
    obstacles, held = [], []
    for key, allowed, out in (('obstacles', _OBSTACLE_SHAPES, obstacles),
                              ('held_objects', _HELD_SHAPES, held)):
        nodes = data.get(key) or []
        if not isinstance(nodes, list):
            raise _scene_error(path, key, f'expected a list of shapes, got {nodes!r}')
        for i, n in enumerate(nodes):
            k = f'{key}[{i}]'
            try:
                if key == 'obstacles':
                    out.append(parse_shape(where, k, n, frame='torso', allowed=allowed))
                else:
                    frame = n.get('attached_to') if isinstance(n, dict) else None
                    if not isinstance(frame, str) or not robot.model.existFrame(frame) \
                            or frame.split('_', 1)[0] not in SIDES:
                        raise _scene_error(path, f'{k}.attached_to',
                                           f'expected a frame of one arm such as left_tool0 or '
                                           f'right_tool0, got {frame!r}')
                    out.append(parse_shape(where, k, n, frame=frame, allowed=allowed,
                                           extra_keys=('attached_to',)))
            except SceneFileError:
                raise
            except RobotDescriptionError as err:
                raise SceneFileError(str(err)) from err
    try:
        scene = DualArmScene(robot, obstacles, held, name=str(data.get('name', path.stem)))
    except SceneFileError as err:
        raise SceneFileError(f'{path}: {err}') from err
    return scene, data, digest


def load_assembly_task(path: str | Path | None = None,
                       robot: DualArmRobot | None = None) -> AssemblyTask:
    """Load a task scene (``config/assembly_task.yaml`` by default) and verify its start/goal.

    ``q_start`` and ``q_goal`` are optional (``null``): 12 joint values [rad]
    in the order of :attr:`DualArmRobot.joint_names`; when given, each must
    be within the joint limits and collision-free with the held objects.

    Raises
    ------
    SceneFileError
        Naming the file and field: a malformed entry, or a start/goal outside
        the limits or in collision (with the colliding pairs).
    """
    if path is None:
        path = find_share_file('config/assembly_task.yaml', RobotDescriptionError)
    path = Path(path)
    scene, data, digest = load_scene(path, robot)
    q = {}
    for key in ('q_start', 'q_goal'):
        raw = data.get(key)
        if raw is None:
            q[key] = None
            continue
        try:
            q[key] = scene.check_collision_free(raw, key)
        except InvalidProblemError as err:
            raise _scene_error(path, key, str(err)) from err
    return AssemblyTask(name=scene.name, path=path, sha256=digest, scene=scene,
                        q_start=q['q_start'], q_goal=q['q_goal'],
                        description=str(data.get('description', '')))

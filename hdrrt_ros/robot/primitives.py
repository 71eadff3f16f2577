"""Batched scene backend: the collision model's own primitives, compiled.

:class:`PrimitiveScene` answers the :class:`~hdrrt_ros.core.scene.Scene`
protocol for a :class:`~hdrrt_ros.robot.scene.DualArmScene` with a small C
kernel (``_primitives.c``) instead of pinocchio + coal, for a whole batch of
configurations in one call. The model is the scene's own: the capsules of the
robot description, the torso box, neck and head, the obstacles and the held
objects, with the same collision pairs and groups (:func:`primitive_model`
flattens them into two arrays; ``config/robot/assembly_task_primitives.yaml``
is the generated, reviewable form for the shipped task).

Distances, per collision group, for each configuration:

* sphere and capsule pairs (every robot link): closed form, exact;
* a sphere or capsule against a box (torso, table): exact, from the convex
  piecewise-quadratic distance of a segment to a box;
* anything against a half-space: exact, the body's deepest point along −n;
* pairs with a cylinder (the held objects): exact in closed form when the
  closest point lies on the cylinder's lateral surface (or on a box face),
  else GJK, which returns both an upper bound ‖v‖ and a lower bound w·v̂ of
  the distance, within 1e-7 m of each other.

So each group gets a *best estimate* (exact up to 1e-7 m; the field's
distances, Eqs. 5–6 of [1]) and a *lower bound* of the exact minimum (1e-9 m
below the estimate for closed-form pairs), which decides validity and
certifies motions with the exact model's per-group bounds
(:meth:`motion_bounds`): if low_g(q) ≤ d_g(q) and |d_g(q + sΔq) − d_g(q)| ≤
s L_g(Δq), then low_g(q) − s L_g(Δq) > 0 proves the exact model free along
the motion. A configuration whose lower bound says contact while its estimate
says free (within 1e-7 m of contact) is decided by pinocchio + coal.

Pruning is exact: a pair is evaluated only when its bounding spheres allow a
distance below the group's best estimate so far.

The gradients of the estimates, which ∇V of Eqs. (5)–(6) needs, come from the
same kernel (:meth:`PrimitiveScene.group_gradients`): the witness points of
each group's minimising pair (closed form, or a second GJK to a 1e-12 m gap
for the pairs whose distance is GJK's) and the joint axes of the kernel's own
forward kinematics; the exact scene answers only a configuration whose
witness points the kernel cannot resolve (:meth:`PrimitiveScene.gradients`).

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import hashlib
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from ..core.errors import InvalidProblemError
from ..core.scene import SceneGradient, SceneQuery

try:
    from . import _primitives
except ImportError as err:            # pragma: no cover - depends on the build
    _primitives = None
    _IMPORT_ERROR = err

__all__ = ['GroupGradients', 'PrimitiveModel', 'PrimitiveScene', 'primitive_model',
           'model_document', 'kernel_available']

#: Primitive kinds in the kernel's numbering.
KINDS = ('sphere', 'capsule', 'box', 'cylinder', 'halfspace')
_SPHERE, _CAPSULE, _BOX, _CYLINDER, _HALFSPACE = range(5)
_BODY_STRIDE = 16
#: status of a group gradient the kernel leaves to the exact scene (see group_gradients)
_UNRESOLVED = 3
_AXES = {'RX': 0, 'RY': 1, 'RZ': 2}


def kernel_available() -> bool:
    """Whether the compiled kernel ``hdrrt_ros.robot._primitives`` imports."""
    return _primitives is not None


@dataclass(frozen=True)
class PrimitiveModel:
    """A scene's collision model flattened for the kernel.

    Attributes
    ----------
    joint_names : tuple of str
        Joints in tree order (each after its parent).
    body_names, body_kinds : tuple of str
        Every shape, and its kind (``sphere``, ``capsule``, ``box``, ``cylinder``).
    group_names : tuple of str
        The collision groups, in the order of ``DualArmScene.group_names``.
    pairs : tuple of (str, str, str)
        (body a, body b, group) of every pair checked, grouped.
    mi : ndarray of int32
        Header [n_joints, n_bodies, n_pairs, n_groups, n_q], then
        [parent, q index, axis] per joint, [kind, joint] per body and
        [a, b, group] per pair (kind(a) ≤ kind(b)).
    md : ndarray of float64
        Per joint its placement in the parent (R row-major, t), 12 values;
        per body 16 values in its joint's frame: sphere (centre, radius),
        capsule (a, b, radius, half length), box (R, t, half extents,
        bounding radius), cylinder (R with the axis as column 2, t, radius,
        half length, bounding radius), half-space (unit normal n, offset d:
        the solid n·x ≤ d).
    """

    joint_names: tuple
    body_names: tuple
    body_kinds: tuple
    group_names: tuple
    pairs: tuple
    mi: np.ndarray
    md: np.ndarray

    @property
    def n_groups(self) -> int:
        """Return the number of collision groups (columns of the kernel output)."""
        return len(self.group_names)

    def digest(self) -> str:
        """SHA-256 of the arrays (identifies the model in benchmarks and files)."""
        h = hashlib.sha256(self.mi.tobytes())
        h.update(self.md.tobytes())
        return h.hexdigest()


def _body_record(geometry, placement: pin.SE3) -> tuple[int, np.ndarray]:
    """Kernel kind and the 16 values of a coal shape placed in its joint frame."""
    import coal

    rec = np.zeros(_BODY_STRIDE)
    rot, pos = placement.rotation, placement.translation
    if isinstance(geometry, coal.Sphere):
        rec[:3], rec[3] = pos, geometry.radius
        return _SPHERE, rec
    if isinstance(geometry, coal.Capsule):
        half = geometry.halfLength
        rec[:3] = placement.act(np.array([0.0, 0.0, -half]))
        rec[3:6] = placement.act(np.array([0.0, 0.0, half]))
        rec[6], rec[7] = geometry.radius, half
        return _CAPSULE, rec
    if isinstance(geometry, coal.Box):
        rec[:9], rec[9:12], rec[12:15] = rot.reshape(-1), pos, geometry.halfSide
        rec[15] = float(np.linalg.norm(geometry.halfSide))
        return _BOX, rec
    if isinstance(geometry, coal.Cylinder):
        rec[:9], rec[9:12] = rot.reshape(-1), pos
        rec[12], rec[13] = geometry.radius, geometry.halfLength
        rec[14] = float(np.hypot(geometry.radius, geometry.halfLength))
        return _CYLINDER, rec
    if isinstance(geometry, coal.Halfspace):
        # n·x_local ≤ d with x = R x_local + t: (R n)·x ≤ d + (R n)·t
        normal = rot @ np.asarray(geometry.n, dtype=float)
        rec[:3], rec[3] = normal, float(geometry.d) + float(normal @ pos)
        return _HALFSPACE, rec
    raise InvalidProblemError(
        f'primitive backend: shape {type(geometry).__name__} is not supported (sphere, '
        'capsule, box, cylinder and half-space are); use scene_backend "exact" for this '
        'scene')


def primitive_model(scene) -> PrimitiveModel:
    """Flatten a :class:`~hdrrt_ros.robot.scene.DualArmScene` into a :class:`PrimitiveModel`.

    The joints, shapes, collision pairs and groups are read from the scene's
    pinocchio model and geometry model (obstacles and held objects included),
    so the primitive model follows the robot description and the scene file
    by construction.

    Raises
    ------
    InvalidProblemError
        A joint that is not a revolute joint about x, y or z, or a shape that
        is not a sphere, capsule, box, cylinder or half-space (a mesh, say).
    """
    model, gm = scene.model, scene.geometry_model
    if model.nq != scene.n_joints or model.nv != scene.n_joints:
        raise InvalidProblemError(f'{scene.name}: primitive backend needs one revolute joint '
                                  f'per configuration value (nq={model.nq})')
    joints_i, joints_d, joint_names = [], [], []
    for j in range(1, model.njoints):
        short = model.joints[j].shortname()
        axis = _AXES.get(short[-2:]) if short.startswith('JointModelR') else None
        if axis is None:
            raise InvalidProblemError(
                f'{scene.name}: joint {model.names[j]!r} is {short}; the primitive backend '
                'handles revolute joints about x, y or z only (use scene_backend "exact")')
        placement = model.jointPlacements[j]
        joints_i += [model.parents[j] - 1, model.idx_qs[j], axis]
        joints_d += [*placement.rotation.reshape(-1), *placement.translation]
        joint_names.append(model.names[j])
    names = [o.name for o in gm.geometryObjects]
    kinds, bodies_i, bodies_d = [], [], []
    for o in gm.geometryObjects:
        kind, rec = _body_record(o.geometry, o.placement)
        kinds.append(kind)
        bodies_i += [kind, o.parentJoint - 1]
        bodies_d += list(rec)
    index = {n: i for i, n in enumerate(names)}
    pairs_i, pairs = [], []
    group_names = scene.group_names
    for g, gname in enumerate(group_names):
        rows = []
        for k in scene._groups[gname].pairs:
            a, b = (index[n] for n in scene.pairs[k])
            if kinds[a] > kinds[b]:
                a, b = b, a
            rows.append((kinds[b] > _CAPSULE, a, b))
        for _, a, b in sorted(rows, key=lambda row: row[0]):   # stable: capsules first
            pairs_i += [a, b, g]
            pairs.append((names[a], names[b], gname))
    header = [model.njoints - 1, len(names), len(pairs), len(group_names), model.nq]
    return PrimitiveModel(
        joint_names=tuple(joint_names), body_names=tuple(names),
        body_kinds=tuple(KINDS[k] for k in kinds), group_names=tuple(group_names),
        pairs=tuple(pairs),
        mi=np.array(header + joints_i + bodies_i + pairs_i, dtype=np.int32),
        md=np.array(joints_d + bodies_d, dtype=np.float64))


def model_document(model: PrimitiveModel, sources: dict[str, str]) -> dict:
    """Return the model as a YAML-ready mapping (the generated ``config/robot/*_primitives.yaml``).

    ``sources`` names the files it was generated from with their SHA-256.
    Numbers are written with ``repr`` (round-trip exact).
    """
    nj, nb = int(model.mi[0]), int(model.mi[1])
    ji = model.mi[5:5 + 3 * nj].reshape(nj, 3)
    bi = model.mi[5 + 3 * nj:5 + 3 * nj + 2 * nb].reshape(nb, 2)
    jd = model.md[:12 * nj].reshape(nj, 12)
    bd = model.md[12 * nj:].reshape(nb, _BODY_STRIDE)
    used = {_SPHERE: 4, _CAPSULE: 8, _BOX: 16, _CYLINDER: 15, _HALFSPACE: 4}

    def floats(x):
        return [float(v) for v in x]

    groups: dict[str, list] = {}
    for a, b, g in model.pairs:
        groups.setdefault(g, []).append([a, b])
    return {
        'format_version': 1,
        'generated_by': 'python -m hdrrt_ros.tools.primitives_gen',
        'sources': dict(sources),
        'sha256': model.digest(),
        'joints': [{'name': n, 'parent': (model.joint_names[p] if p >= 0 else None),
                    'q_index': int(q), 'axis': 'xyz'[int(ax)],
                    'placement': floats(jd[i])}
                   for i, (n, (p, q, ax)) in enumerate(zip(model.joint_names, ji))],
        'bodies': [{'name': n, 'kind': KINDS[int(k)],
                    'joint': (model.joint_names[j] if j >= 0 else None),
                    'values': floats(bd[i, :used[int(k)]])}
                   for i, (n, (k, j)) in enumerate(zip(model.body_names, bi))],
        'groups': [{'name': g, 'pairs': groups.get(g, [])} for g in model.group_names],
    }


class GroupGradients(NamedTuple):
    """Every group's distance and gradient for a batch (:meth:`PrimitiveScene.group_gradients`).

    Attributes
    ----------
    distance : ndarray of shape (m, n_groups)
        Best estimates [m], clamped at 0 (as ``group_bounds``).
    gradient : ndarray of shape (m, n_groups, n)
        ∂distance/∂q [m/rad], 0 where ``status`` is 2 or 3.
    status : ndarray of int32, shape (m, n_groups)
        0 closed-form witness points, 1 GJK witness points, 2 contact,
        3 unresolved, 4 skipped (not asked for).
    pair : ndarray of int32, shape (m, n_groups)
        The minimising pair, an index into ``PrimitiveModel.pairs`` (−1:
        skipped).
    n_unresolved : int
        The number of configurations with a group of status 3.
    """

    distance: np.ndarray
    gradient: np.ndarray
    status: np.ndarray
    pair: np.ndarray
    n_unresolved: int


class PrimitiveScene:
    """A :class:`~hdrrt_ros.core.scene.Scene` computed by the primitive kernel.

    Parameters
    ----------
    exact : DualArmScene
        The exact scene (pinocchio + coal). Its model is flattened once; it
        gives :meth:`motion_bounds`, decides the configurations the lower
        bounds cannot (:attr:`fallbacks`) and the gradients the kernel leaves
        unresolved (:attr:`gradient_fallbacks`).

    Attributes
    ----------
    model : PrimitiveModel
    fallbacks : int
        Configurations sent to the exact scene by :meth:`query` so far.
    gradient_fallbacks : int
        Configurations sent to the exact scene by :meth:`gradients` so far.

    Raises
    ------
    InvalidProblemError
        The kernel is not built, or the scene has a shape or joint the
        kernel does not handle.
    """

    n_arms = 2
    has_arm_pair = True
    #: Typical time of one configuration in :meth:`query` [s] (a batching hint).
    query_cost_s = 5e-6

    def __init__(self, exact) -> None:
        if _primitives is None:
            raise InvalidProblemError(
                'scene backend "primitives": the compiled kernel hdrrt_ros.robot._primitives '
                f'does not import ({_IMPORT_ERROR}); build the package (make build, with a C '
                'compiler and the Python headers) or use scene_backend "exact"')
        self.exact = exact
        self.name = exact.name
        self.robot = exact.robot
        self.n_joints = exact.n_joints
        self.n_obstacles = exact.n_obstacles
        self.obstacle_names = exact.obstacle_names
        self.displacement_bound = exact.displacement_bound
        self.point_displacement_bound = exact.point_displacement_bound
        self.model = primitive_model(exact)
        self.group_names = self.model.group_names
        col = {g: i for i, g in enumerate(self.group_names)}
        self._col_arms = col.get('arms')
        self._col_obstacles = np.array(
            [[col[f'{s}:{o}'] for o in exact.obstacle_names] for s in ('left', 'right')],
            dtype=np.intp).reshape(2, -1)
        flat = self._col_obstacles.reshape(-1)
        # obstacle columns side-major and contiguous: a view instead of a copy
        self._obstacle_slice = (slice(int(flat[0]), int(flat[0]) + flat.size)
                                if flat.size and np.all(np.diff(flat) == 1) else None)
        self._mi, self._md = self.model.mi, self.model.md
        # the pairs as the kernel reads them, made once (not on every call)
        self._table = _primitives.pair_table(self._mi, self._md)
        self._capsule = None          # compiled_kernel(), made on first use
        self._n_groups = self.model.n_groups
        self._identity_order = exact._identity_order
        self.fallbacks = 0
        self.gradient_fallbacks = 0
        # the groups the field's gradient uses: d(L_q, R_q) and every d(A_q, O_j)
        self._col_obstacles_flat = self._col_obstacles.reshape(-1)
        self._all_groups = np.ones(self._n_groups, dtype=bool)
        self._field_groups = np.zeros(self._n_groups, dtype=bool)
        self._field_groups[self._col_obstacles_flat] = True
        if self._col_arms is not None:
            self._field_groups[self._col_arms] = True

    def _kernel_input(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return q as a C-contiguous (m, n) float64 array, and in the kernel's joint order."""
        if type(q) is not np.ndarray or q.dtype != np.float64 or not q.flags.c_contiguous:
            q = np.ascontiguousarray(q, dtype=np.float64)
        if q.ndim == 1:
            q = q[None]
        if q.ndim != 2 or q.shape[1] != self.n_joints:
            raise InvalidProblemError(
                f'{self.name}: q has shape {q.shape}; expected (m, {self.n_joints}) joint '
                f'values ({self.robot.joint_names[0]} … {self.robot.joint_names[-1]})')
        qk = q if self._identity_order else np.ascontiguousarray(self.robot.to_pinocchio(q))
        return q, qk

    def _kernel(self, q: np.ndarray):
        """One kernel call: (q in model order, est, low, low_min, valid, n_unsure)."""
        q, qk = self._kernel_input(q)
        m = q.shape[0]
        est = np.empty((m, self._n_groups))
        low = np.empty((m, self._n_groups))
        low_min = np.empty(m)
        valid = np.empty(m, dtype=bool)
        n_unsure = _primitives.distances(self._mi, self._md, self._table, qk, est, low, low_min,
                                         valid)
        if n_unsure < 0:
            rows = np.flatnonzero(~np.isfinite(q).all(axis=1))
            raise InvalidProblemError(f'{self.name}: non-finite q in rows {rows[:5].tolist()}')
        return q, est, low, low_min, valid, n_unsure

    def group_bounds(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each group's minimum distance [m] for q (m, n): (estimate, lower bound).

        Both of shape (m, n_groups), columns as :attr:`group_names`, clamped
        at 0 (contact); ``low ≤ max(exact, 0) ≤ est`` where exact is the
        signed distance of ``DualArmScene.group_distances``. No exact
        fallback here.
        """
        return self._kernel(q)[1:3]

    def query(self, q: np.ndarray) -> SceneQuery:
        """Check validity and compute the distances of Eqs. (5)–(6) of [1] for q (m, n).

        Returns
        -------
        SceneQuery
            ``arms`` and ``obstacles`` from the best estimates; ``clearance``
            and ``group_clearance`` are lower bounds (0 in contact), for
            certifying motions; ``valid`` is the exact model's verdict (the
            exact scene decides the configurations within the bounds' gap of
            contact, :attr:`fallbacks`).
        """
        q, est, low, low_min, valid, n_unsure = self._kernel(q)
        if n_unsure:
            rows = np.flatnonzero(~valid & (est.min(axis=1) > 0.0))
            exact = self.exact.group_distances(q[rows])
            np.maximum(exact, 0.0, out=exact)
            est[rows] = low[rows] = exact
            low_min[rows] = exact.min(axis=1)
            valid[rows] = low_min[rows] > 0.0
            self.fallbacks += rows.size
        m = est.shape[0]
        arms = est[:, self._col_arms] if self._col_arms is not None else np.full(m, np.inf)
        if self._obstacle_slice is not None:
            obstacles = est[:, self._obstacle_slice].reshape(m, 2, self.n_obstacles)
        else:
            obstacles = est[:, self._col_obstacles]
        return SceneQuery(valid, arms, obstacles, low_min, low)

    def compiled_kernel(self) -> tuple | None:
        """Return the kernel for compiled callers: (capsule, arms column, obstacle columns).

        The capsule (``_primitives.kernel``) gives other extensions what
        :meth:`group_bounds` gives (estimates, lower bounds, their minimum and
        the kernel's verdict, with the count of rows the exact scene must
        decide), for configurations in the order of the robot's joint names;
        the columns say where d(L_q, R_q) (−1: none) and d(A_q, O_j) (an int32
        array (2, n_obstacles), left arm first) are, as :meth:`query` reads
        them. None when the robot's joint order is not the kernel's: callers
        then go through :meth:`query`.
        """
        if not self._identity_order:
            return None
        if self._capsule is None:
            self._capsule = _primitives.kernel(self._mi, self._md, self._table)
        return (self._capsule, -1 if self._col_arms is None else int(self._col_arms),
                self._col_obstacles.astype(np.int32))

    def motion_bounds(self, delta: np.ndarray) -> np.ndarray:
        """Per-group bounds L_g(Δq) of the exact scene (see ``DualArmScene.motion_bounds``)."""
        return self.exact.motion_bounds(delta)

    def group_gradients(self, q: np.ndarray, groups: np.ndarray | None = None
                        ) -> GroupGradients:
        r"""Each group's distance and its gradient ∂d_g/∂q for q (m, n), one kernel call.

        For the closest pair of group g, with witness points p_a, p_b on the
        two bodies' cores (segment, box or cylinder; a sphere's or capsule's
        radius is subtracted along u) and u = (p_a − p_b)/‖p_a − p_b‖, the
        distance d_g = ‖p_a − p_b‖ − r_a − r_b changes as

        .. math::

            \frac{∂d_g}{∂q_j} = u^T \left(\frac{∂p_a}{∂q_j} − \frac{∂p_b}{∂q_j}\right),
            \qquad \frac{∂p}{∂q_j} = ω_j × (p − o_j)

        for the revolute joints j on each body's chain (world axis ω_j,
        origin o_j, from the kernel's own forward kinematics); the witness
        points' sliding on the surfaces does not change d_g to first order.
        This is the derivative of the distances of Eqs. (5)–(6) of [1] that
        ∇V needs. The witness points are closed form for every pair the
        distances are (``status`` 0); for a pair whose distance comes from
        GJK they are the support points of a second GJK run to a duality gap
        of 1e-12 m (``status`` 1). As in the exact scene, the gradient is
        one of the one-sided ones where the closest pair or feature switches.

        Parameters
        ----------
        q : ndarray of shape (m, n) or (n,)
            Configurations [rad], in the order of the robot's joint names.
        groups : ndarray of bool, shape (n_groups,), optional
            The groups to compute (all by default); the others are skipped.

        Returns
        -------
        GroupGradients
            ``distance`` (m, n_groups): the kernel's best estimates, clamped
            at 0, the same numbers as :meth:`group_bounds`' estimates (NaN
            for a skipped group); ``gradient`` (m, n_groups, n) [m/rad];
            ``status`` (m, n_groups): 0 closed form, 1 from GJK, 2 contact
            (distance 0: gradient 0), 3 unresolved (no unique direction, or
            the witness points disagree with the estimate: gradient 0, see
            :meth:`gradients`), 4 skipped; ``pair`` (m, n_groups): the index
            of the minimising pair in ``model.pairs`` (−1 if skipped). No
            exact fallback here.
        """
        q, qk = self._kernel_input(q)
        m, ng = q.shape[0], self._n_groups
        est = np.empty((m, ng))
        grad = np.empty((m, ng, self.n_joints))
        status = np.empty((m, ng), dtype=np.int32)
        pair = np.empty((m, ng), dtype=np.int32)
        if groups is None:
            mask = self._all_groups
        elif type(groups) is np.ndarray and groups.dtype == np.bool_ and groups.shape == (ng,):
            mask = groups
        else:
            mask = np.ascontiguousarray(groups, dtype=bool)
            if mask.shape != (ng,):
                raise InvalidProblemError(f'{self.name}: groups has shape {mask.shape}; '
                                          f'expected ({ng},), one flag per group of group_names')
        n_unresolved = _primitives.gradients(self._mi, self._md, self._table, qk, mask, est,
                                             grad, status, pair)
        if n_unresolved < 0:
            rows = np.flatnonzero(~np.isfinite(q).all(axis=1))
            raise InvalidProblemError(f'{self.name}: non-finite q in rows {rows[:5].tolist()}')
        if not self._identity_order:
            grad = self.robot.from_pinocchio(grad)
        return GroupGradients(est, grad, status, pair, n_unresolved)

    def gradients(self, q: np.ndarray) -> SceneGradient:
        """Gradients of d(L_q, R_q) and d(A_q, O_j) (Eqs. 5–6 of [1]) for a batch q (m, n).

        From :meth:`group_gradients` of those groups only. A configuration
        where one of them is unresolved by the kernel (status 3: no unique
        direction, or witness points that disagree with the estimate) is
        sent whole to the exact scene (:attr:`gradient_fallbacks`); one in
        contact (distance 0) keeps the gradient 0, which the field multiplies
        by d = 0 anyway (∂/∂d λ e^{−σd²} = −2λσd e^{−σd²}).

        Returns
        -------
        SceneGradient
            With a leading batch axis: ``arms`` (m, n), ``obstacles``
            (m, n_arms, n_obstacles, n) [m/rad].
        """
        gg = self.group_gradients(q, self._field_groups)
        grad, m = gg.gradient, gg.gradient.shape[0]
        arms = grad[:, self._col_arms] if self._col_arms is not None else None
        if self._obstacle_slice is not None:
            obstacles = grad[:, self._obstacle_slice].reshape(m, 2, self.n_obstacles,
                                                              self.n_joints)
        else:
            obstacles = grad[:, self._col_obstacles_flat].reshape(m, 2, self.n_obstacles,
                                                                  self.n_joints)
        if gg.n_unresolved:
            rows = np.flatnonzero((gg.status == _UNRESOLVED).any(axis=1))
            q2 = np.asarray(q, dtype=float).reshape(m, self.n_joints)
            for i in rows:
                exact = self.exact.gradient(q2[i])
                if arms is not None:
                    arms[i] = exact.arms
                obstacles[i] = exact.obstacles
            self.gradient_fallbacks += rows.size
        return SceneGradient(arms, obstacles)

    def gradient(self, q: np.ndarray) -> SceneGradient:
        """Gradients of d(L_q, R_q) and d(A_q, O_j) at one configuration q (n,), by the kernel.

        :meth:`gradients` for one configuration: ``arms`` (n,), ``obstacles``
        (n_arms, n_obstacles, n). The exact scene answers only where the
        kernel leaves a used distance unresolved (:attr:`gradient_fallbacks`).
        """
        if type(q) is not np.ndarray or q.ndim != 1:
            q = np.asarray(q, dtype=float).reshape(-1)
        g = self.gradients(q)
        return SceneGradient(None if g.arms is None else g.arms[0], g.obstacles[0])

    def check_collision_free(self, q: np.ndarray, what: str = 'q') -> np.ndarray:
        """Verify one configuration with the exact scene (limits, collisions)."""
        return self.exact.check_collision_free(q, what)

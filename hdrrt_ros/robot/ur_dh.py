"""Matching a URDF chain of six revolute joints to the DH model of a UR arm.

Used by :meth:`hdrrt_ros.robot.ur_arm.UrKinematics.from_pinocchio`: the joint
axes of a pinocchio model at q = 0 are rebuilt as DH frames and compared with
the DH parameters of :mod:`hdrrt_ros.robot.ur_kinematics`.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np

from .ur_kinematics import _dh_matrix, _rigid_inverse, _TWO_PI, DhParams, NotUrLikeError

__all__ = []


# --------------------------------------------------------------------------------------------
# Matching a URDF chain to the DH model
# --------------------------------------------------------------------------------------------

class _PinChain:
    """Six revolute joints of a pinocchio model between two frames."""

    def __init__(self, pin: Any, model: Any, base_frame: str, tool_frame: str,
                 joint_names: list[str]) -> None:
        self.pin, self.model = pin, model
        self.data = model.createData()
        self.where = f'chain {base_frame} → {tool_frame}'
        for frame in (base_frame, tool_frame):
            if not model.existFrame(frame):
                raise NotUrLikeError(f'{self.where}: the model has no frame {frame!r}')
        if len(joint_names) != 6:
            raise NotUrLikeError(f'{self.where}: joint_names {joint_names}: expected six names')
        self.base_id = model.getFrameId(base_frame)
        self.tool_id = model.getFrameId(tool_frame)
        self.joint_ids = []
        for name in joint_names:
            if not model.existJointName(name):
                raise NotUrLikeError(f'{self.where}: the model has no joint {name!r}')
            jid = model.getJointId(name)
            joint = model.joints[jid]
            if joint.nq != 1 or joint.nv != 1:
                raise NotUrLikeError(
                    f'{self.where}: joint {name!r} is a {joint.shortname()} with nq={joint.nq}; '
                    'expected a revolute joint (URDF type "revolute", not "continuous")')
            self.joint_ids.append(jid)
        tool_parent = model.frames[self.tool_id].parentJoint
        base_parent = model.frames[self.base_id].parentJoint
        support = list(model.supports[tool_parent])
        if base_parent not in support:
            raise NotUrLikeError(f'{self.where}: {base_frame!r} is not on the path from the '
                                 f'root to {tool_frame!r}')
        between = support[support.index(base_parent) + 1:]
        if between != self.joint_ids:
            names = [model.names[j] for j in between]
            raise NotUrLikeError(
                f'{self.where}: the joints between the frames are {names}; expected exactly '
                f'{joint_names} in this order')
        self.joint_names = tuple(joint_names)
        self.idx_q = [model.joints[j].idx_q for j in self.joint_ids]
        self.idx_v = [model.joints[j].idx_v for j in self.joint_ids]
        lower = np.array([model.lowerPositionLimit[i] for i in self.idx_q])
        upper = np.array([model.upperPositionLimit[i] for i in self.idx_q])
        bad = ~np.isfinite(lower) | ~np.isfinite(upper) | (upper <= lower)
        self.lower = np.where(bad, -_TWO_PI, lower)
        self.upper = np.where(bad, _TWO_PI, upper)
        self.q_neutral = pin.neutral(model)

    def _full(self, q: np.ndarray) -> np.ndarray:
        q_full = self.q_neutral.copy()
        q_full[self.idx_q] = q
        return q_full

    def relative_pose(self, q: np.ndarray) -> np.ndarray:
        """Return base⁻¹ · tool at the six joint values q."""
        pin = self.pin
        pin.framesForwardKinematics(self.model, self.data, self._full(q))
        oMb = self.data.oMf[self.base_id].homogeneous
        oMt = self.data.oMf[self.tool_id].homogeneous
        return _rigid_inverse(oMb) @ oMt

    def axis_lines(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Return (point, unit direction) of each joint axis in the base frame at q = 0."""
        pin = self.pin
        q_full = self._full(np.zeros(6))
        pin.computeJointJacobians(self.model, self.data, q_full)
        pin.updateFramePlacements(self.model, self.data)
        bMo = _rigid_inverse(self.data.oMf[self.base_id].homogeneous)
        lines = []
        for name, jid, iv in zip(self.joint_names, self.joint_ids, self.idx_v):
            J = pin.getJointJacobian(self.model, self.data, jid, pin.ReferenceFrame.LOCAL)
            v, w = J[:3, iv], J[3:, iv]
            if np.linalg.norm(v) > 1e-9 or abs(np.linalg.norm(w) - 1.0) > 1e-9:
                raise NotUrLikeError(
                    f'{self.where}: joint {name!r} moves as (v={v.tolist()}, ω={w.tolist()}) '
                    'in its frame; expected a pure rotation about a unit axis')
            oMi = self.data.oMi[jid].homogeneous
            bMi = bMo @ oMi
            lines.append((bMi[:3, 3].copy(), bMi[:3, :3] @ w))
        return lines


def _foot(point: np.ndarray, line: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Return the closest point of a line (p, unit ω) to a point."""
    p, w = line
    return p + w * float(np.dot(point - p, w))


def _angle_deg(u: np.ndarray, v: np.ndarray) -> float:
    return math.degrees(math.acos(float(np.clip(np.dot(u, v), -1.0, 1.0))))


def _frame(x: np.ndarray, z: np.ndarray, o: np.ndarray) -> np.ndarray:
    F = np.eye(4)
    F[:3, 0], F[:3, 1], F[:3, 2], F[:3, 3] = x, np.cross(z, x), z, o
    return F


def _x_from_axes(z_prev: np.ndarray, z: np.ndarray, alpha: float) -> np.ndarray:
    """Return x_i from z_{i−1} and z_i = cos α z_{i−1} − sin α (z_{i−1} × x_i)."""
    w = (math.cos(alpha) * z_prev - z) / math.sin(alpha)
    return np.cross(w, z_prev)


_Candidate = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _rebuild_dh_frames(lines: list[tuple[np.ndarray, np.ndarray]], dh: DhParams,
                       tol: float) -> tuple[list[_Candidate], str]:
    """Rebuild the DH frames F_0 … F_6 from the joint axis lines at q = 0.

    Returns the candidates (signs, offsets, F_0 = A, F_6) sorted by preference
    (fewest negative signs, smallest offsets) and, when none fits, the reason.
    """
    d, a, alpha = dh.d, dh.a, dh.alpha
    results: list[_Candidate] = []
    reasons: list[tuple[int, str]] = []

    def fail(depth: int, text: str) -> None:
        reasons.append((depth, text))

    for s1, s2 in itertools.product((1.0, -1.0), repeat=2):
        z0, z1 = s1 * lines[0][1], s2 * lines[1][1]
        if abs(float(np.dot(z0, z1)) - math.cos(alpha[0])) > tol:
            # report real misfits only, not a wrong sign choice
            if abs(abs(float(np.dot(z0, z1))) - abs(math.cos(alpha[0]))) > tol:
                fail(1, f'axes 1 and 2 make {_angle_deg(z0, z1):.4f}°, expected '
                        f'{math.degrees(alpha[0]):.1f}°')
            continue
        x1 = _x_from_axes(z0, z1, alpha[0])
        # o_1 = o_0 + d_1 z_0 + a_1 x_1 on axis 2, o_0 = P_1 + t z_0 on axis 1
        p1, p2, w2 = lines[0][0], lines[1][0], lines[1][1]
        D = np.eye(3) - np.outer(w2, w2)
        base = p1 + d[0] * z0 + a[0] * x1 - p2
        Dz = D @ z0
        t = -float(np.dot(Dz, D @ base)) / float(np.dot(Dz, Dz))
        o0 = p1 + t * z0
        o1 = o0 + d[0] * z0 + a[0] * x1
        gap = float(np.linalg.norm(o1 - _foot(o1, lines[1])))
        if gap > tol:
            fail(1, f'axes 1 and 2 are {gap:.6f} m apart, expected a_1 = {a[0]} m')
            continue
        frames = [_frame(x1, z0, o0), _frame(x1, z1, o1)]
        stack = [(frames, [s1, s2], [0.0])]
        while stack:
            frames, signs, offsets = stack.pop()
            i = len(frames) - 1      # next: F_{i+1}, from F_i and joint i + 1 (0-based i)
            if i == 6:
                results.append((np.array(signs), np.array(offsets + [0.0]), frames[0],
                                frames[6]))
                continue
            F = frames[-1]
            x_prev, z_prev, o_prev = F[:3, 0], F[:3, 2], F[:3, 3]
            y_prev = F[:3, 1]
            c = o_prev + d[i] * z_prev
            if i == 5:
                # last frame: θ_6 offset 0 by convention
                F6 = F @ _dh_matrix(np.array(0.0), d[5], a[5], alpha[5])
                stack.append((frames + [F6], signs, offsets))
                continue
            for s in (1.0, -1.0):
                z = s * lines[i + 1][1]
                if abs(float(np.dot(z_prev, z)) - math.cos(alpha[i])) > tol:
                    if abs(abs(float(np.dot(z_prev, z))) - abs(math.cos(alpha[i]))) > tol:
                        fail(i + 1, f'axes {i + 1} and {i + 2} make '
                                    f'{_angle_deg(z_prev, z):.4f}°, expected '
                                    f'{math.degrees(alpha[i]):.1f}°')
                    continue
                if abs(math.sin(alpha[i])) > 0.5:
                    x = _x_from_axes(z_prev, z, alpha[i])
                else:
                    foot = _foot(c, lines[i + 1])
                    x = (foot - c) / a[i]
                    if abs(float(np.linalg.norm(x)) - 1.0) * abs(a[i]) > tol:
                        fail(i + 1, f'parallel axes {i + 1} and {i + 2} are '
                                    f'{np.linalg.norm(foot - c):.6f} m apart, expected |a_{i + 1}|'
                                    f' = {abs(a[i])} m')
                        continue
                    x = x / np.linalg.norm(x)
                o = c + a[i] * x
                gap = float(np.linalg.norm(o - _foot(o, lines[i + 1])))
                if gap > tol:
                    fail(i + 1, f'the DH origin of frame {i} misses axis {i + 2} by {gap:.6f} m '
                                f'(d_{i + 1} = {d[i]}, a_{i + 1} = {a[i]})')
                    continue
                offset = math.atan2(float(np.dot(x, y_prev)), float(np.dot(x, x_prev)))
                stack.append((frames + [_frame(x, z, o)], signs + [s], offsets + [offset]))
    results.sort(key=lambda r: (int(np.sum(r[0] < 0)), float(np.sum(np.abs(r[1])))))
    if results:
        return results, ''
    deepest = max(depth for depth, _ in reasons)
    texts = sorted({text for depth, text in reasons if depth == deepest})
    return [], '; '.join(texts[:3])

"""Figures of dual-arm paths: stick-figure snapshots (like Fig. 6 of [1]) and joint trajectories.

Used by ``mapping_report`` (human vs robot) and by the dual-arm demo (planned
paths). matplotlib is imported inside the functions (Agg backend), so
importing this module stays cheap.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..capture.bvh import SIDES
from ..robot.model import DualArmRobot

__all__ = ['STICK_LINKS', 'robot_sticks', 'dual_arm_snapshots', 'demonstration_snapshots',
           'joint_trajectory_figure']

#: Robot links drawn as a stick figure, base to tool.
STICK_LINKS = ('base_link', 'shoulder_link', 'upper_arm_link', 'forearm_link', 'wrist_1_link',
               'wrist_2_link', 'wrist_3_link', 'tool0')
_SIDE_COLOUR = {'left': 'tab:blue', 'right': 'tab:red'}
_VIEWS = (('side view', 0, 'x forward [m]'), ('front view', 1, 'y left [m]'))


def robot_sticks(robot: DualArmRobot, q: np.ndarray) -> dict[str, np.ndarray]:
    """Return the stick-figure points of each arm for one configuration, (8, 3) per side [m]."""
    frames = [f'{side}_{link}' for side in SIDES for link in STICK_LINKS]
    points = robot.frame_positions(np.asarray(q, dtype=float), frames)
    n = len(STICK_LINKS)
    return {side: points[i * n:(i + 1) * n] for i, side in enumerate(SIDES)}


def _pyplot():
    """Return matplotlib's pyplot with the file-only Agg backend."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    return plt


def _save(fig, out: Path, title: str) -> Path:
    """Title, lay out, write and close a figure; return its path."""
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    _pyplot().close(fig)
    return out


def _draw_robot(ax, robot: DualArmRobot, q: np.ndarray, axis: int, colour) -> None:
    sticks = robot_sticks(robot, q)
    for side in SIDES:
        ax.plot(sticks[side][:, axis], sticks[side][:, 2], '-o', color=colour, ms=2.5, lw=1.8)
    bases = np.array([sticks['left'][0], sticks['right'][0]])
    ax.plot(bases[:, axis], bases[:, 2], '-', color='0.6', lw=3)
    ax.plot([0.0, 0.0], [0.0, bases[:, 2].mean()], '-', color='0.6', lw=3)


def _draw_boxes(ax, boxes: Sequence[tuple[np.ndarray, np.ndarray]], axis: int) -> None:
    from matplotlib.patches import Rectangle
    for centre, size in boxes:
        ax.add_patch(Rectangle((centre[axis] - size[axis] / 2, centre[2] - size[2] / 2),
                               size[axis], size[2], facecolor='0.85', edgecolor='0.5', lw=0.8,
                               zorder=0))


def dual_arm_snapshots(robot: DualArmRobot, paths: Mapping[str, np.ndarray], out: Path, *,
                       snapshots: int = 5, boxes: Sequence[tuple[np.ndarray, np.ndarray]] = (),
                       title: str = '') -> Path:
    """Save stick-figure snapshots of dual-arm paths, one row per path (side and front views).

    Parameters
    ----------
    robot : DualArmRobot
        The robot (forward kinematics of the stick figures).
    paths : mapping label → ndarray of shape (p, 12)
        Joint paths [rad]; each is resampled to ``snapshots`` configurations
        equally spaced in joint-space arc length (start and goal included).
    out : Path
        PNG file to write.
    snapshots : int
        Stick figures per path, coloured from dark (start) to light (goal).
    boxes : sequence of (centre (3,), size (3,))
        Axis-aligned boxes drawn in grey (e.g. the table), torso frame [m].
    title : str
        Figure title.

    Returns
    -------
    Path
        ``out``.
    """
    plt = _pyplot()
    if not paths:
        raise ValueError('dual_arm_snapshots: no path to draw')
    fig, axes = plt.subplots(len(paths), 2, figsize=(10.5, 4.6 * len(paths)), squeeze=False)
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, snapshots))
    for row, (label, path) in enumerate(paths.items()):
        path = np.asarray(path, dtype=float)
        s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))]
        picks = np.interp(np.linspace(0.0, s[-1], snapshots), s, np.arange(len(path)))
        tools = robot.frame_positions(path, [f'{side}_tool0' for side in SIDES])
        for col, (view, axis, xlabel) in enumerate(_VIEWS):
            ax = axes[row, col]
            _draw_boxes(ax, boxes, axis)
            for i, side in enumerate(SIDES):
                ax.plot(tools[:, i, axis], tools[:, i, 2], color=_SIDE_COLOUR[side], lw=1.6,
                        label=f'{side} tool0')
            for pick, colour in zip(picks, colours):
                k = int(np.floor(pick))
                t = pick - k
                q = path[k] if k + 1 >= len(path) else (1 - t) * path[k] + t * path[k + 1]
                _draw_robot(ax, robot, q, axis, colour)
            ax.set_title(f'{label} ({view}, torso frame)', fontsize=10)
            ax.set_xlabel(xlabel)
            ax.set_ylabel('z up [m]')
            ax.set_aspect('equal', adjustable='datalim')
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc='lower right')
    return _save(fig, out, title)


def demonstration_snapshots(robot: DualArmRobot, positions: np.ndarray, human: np.ndarray,
                            out: Path, *, scale: float = 1.0, key_frames: int = 4,
                            boxes: Sequence[tuple[np.ndarray, np.ndarray]] = (),
                            human_offset_m: float = 1.3, title: str = '') -> Path:
    """Save a demonstration at key frames: the human's arms beside the robot they map onto.

    One column per key frame (equally spaced in time, first and last
    included), side view above and front view below. In each panel the
    robot's stick figure stands at the origin of the torso frame and the
    human's (shoulders, elbows, wrists; left arm solid, right dashed) beside
    it, ``human_offset_m`` along −y in the front view and 0.9 m behind it in
    the side view, drawn at the mapping's scale σ with the thorax origin at
    the height of the robot's shoulder mounts, so that both compare in size. The boxes
    (the table) are drawn in both views.

    Parameters
    ----------
    robot : DualArmRobot
        The robot (forward kinematics).
    positions : ndarray of shape (p, 12)
        The mapped joint motion [rad], in ``robot.joint_names`` order.
    human : ndarray of shape (p, 6, 3)
        Per sample: left shoulder, elbow, wrist, right shoulder, elbow,
        wrist in the thorax frame (x forward, y left, z up) [m].
    out : Path
        PNG file to write.
    scale : float
        σ, robot size over human size.
    key_frames : int
        Number of columns, ≥ 2.
    boxes : sequence of (centre (3,), size (3,))
        Axis-aligned boxes in the torso frame [m] (e.g. the table).
    human_offset_m : float
        Distance of the human from the robot along −y [m].
    title : str
        Figure title.

    Returns
    -------
    Path
        ``out``.
    """
    positions = np.asarray(positions, dtype=float)
    human = np.asarray(human, dtype=float)
    if positions.ndim != 2 or human.shape != (len(positions), 6, 3) or key_frames < 2:
        raise ValueError(f'demonstration_snapshots: positions {positions.shape} and human '
                         f'{human.shape} must be (p, 12) and (p, 6, 3), key_frames >= 2')
    plt = _pyplot()
    picks = np.linspace(0, len(positions) - 1, key_frames).round().astype(int)
    height = robot_sticks(robot, positions[0])['left'][0, 2]
    # beside the robot: along -y in the front view, behind it (-x) in the side view
    shifts = (np.array([-0.9, 0.0, height]), np.array([0.0, -human_offset_m, height]))
    fig, axes = plt.subplots(2, key_frames, figsize=(3.2 * key_frames, 6.4), squeeze=False)
    for col, k in enumerate(picks):
        for row, (view, axis, xlabel) in enumerate(_VIEWS):
            ax = axes[row, col]
            _draw_boxes(ax, boxes, axis)
            _draw_robot(ax, robot, positions[k], axis, 'tab:blue')
            shift = shifts[row]
            pts = scale * human[k] + shift
            for idx, style in (([0, 1, 2], '-o'), ([3, 4, 5], '--o')):
                ax.plot(pts[idx, axis], pts[idx, 2], style, color='tab:orange', ms=2.5, lw=1.8)
            ax.plot(pts[[0, 3], axis], pts[[0, 3], 2], '-', color='0.3', lw=2.5)
            ax.plot([shift[axis], shift[axis]], [shift[2] - 0.45 * scale, shift[2]], '-',
                    color='0.3', lw=2.5)
            ax.set_title(f'{view}, sample {k} of {len(positions) - 1}', fontsize=9)
            ax.set_xlabel(xlabel, fontsize=8)
            if col == 0:
                ax.set_ylabel('z up [m]', fontsize=8)
            ax.set_aspect('equal', adjustable='datalim')
            ax.grid(alpha=0.3)
    axes[0, 0].plot([], [], '-', color='tab:blue', label='robot (mapped)')
    axes[0, 0].plot([], [], '-', color='tab:orange', label=f'human, left (×σ = {scale:.2f})')
    axes[0, 0].plot([], [], '--', color='tab:orange', label='human, right')
    axes[0, 0].legend(fontsize=7, loc='lower left')
    return _save(fig, out, title)


def joint_trajectory_figure(trajectories: Mapping[str, tuple[np.ndarray, np.ndarray, np.ndarray]],
                            joint_names: Sequence[str], out: Path, *,
                            velocity_limit: np.ndarray | None = None, title: str = '') -> Path:
    """Save positions and velocities over time of time-parameterised trajectories.

    Parameters
    ----------
    trajectories : mapping label → (times (N,), positions (N, n), velocities (N, n))
        One column of plots per trajectory [s], [rad], [rad/s].
    joint_names : sequence of str
        n names (the legend).
    out : Path
        PNG file to write.
    velocity_limit : ndarray of shape (n,), optional
        Drawn as dashed lines at ±max (the smallest limit).
    title : str
        Figure title.

    Returns
    -------
    Path
        ``out``.
    """
    plt = _pyplot()
    if not trajectories:
        raise ValueError('joint_trajectory_figure: no trajectory to draw')
    fig, axes = plt.subplots(2, len(trajectories), figsize=(6.0 * len(trajectories), 7.0),
                             squeeze=False, sharex='col')
    colours = plt.cm.tab20(np.linspace(0.0, 1.0, len(joint_names)))
    for col, (label, (times, positions, velocities)) in enumerate(trajectories.items()):
        for j, name in enumerate(joint_names):
            axes[0, col].plot(times, positions[:, j], color=colours[j], lw=1.2, label=name)
            axes[1, col].plot(times, velocities[:, j], color=colours[j], lw=1.2)
        if velocity_limit is not None:
            vmax = float(np.min(velocity_limit))
            for sign in (-1.0, 1.0):
                axes[1, col].axhline(sign * vmax, color='0.4', ls='--', lw=0.8)
        axes[0, col].set_title(label, fontsize=10)
        axes[0, col].set_ylabel('position [rad]')
        axes[1, col].set_ylabel('velocity [rad/s]')
        axes[1, col].set_xlabel('time from start [s]')
        for ax in axes[:, col]:
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=6, ncol=2, loc='best')
    return _save(fig, out, title)

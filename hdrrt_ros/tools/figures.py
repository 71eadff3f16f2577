"""Figures: the conceptual example as in Figs. 4–5 of [1]."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.planners.base import PlanResult
from ..core.polyline import resample_polyline
from ..scenarios.loader import ConceptualScenario

__all__ = ['conceptual_figure']


def conceptual_figure(scenario: ConceptualScenario, result: PlanResult, path: Path,
                      grid: int = 240) -> Path:
    """Workspace view (Fig. 4), V(q) with demonstrations and with tree + solution (Fig. 5).

    Brighter colours are lower V(q), C-obstacles are black, as in the paper.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    cs = scenario.configuration_space
    field = scenario.field()
    g1 = np.linspace(cs.lower[0], cs.upper[0], grid)
    g2 = np.linspace(cs.lower[1], cs.upper[1], grid)
    q1, q2 = np.meshgrid(g1, g2, indexing='xy')
    pts = np.column_stack([q1.ravel(), q2.ravel()])
    ev = field.evaluate(pts)
    v = np.ma.masked_array(ev.value.reshape(grid, grid), ~ev.valid.reshape(grid, grid))
    extent = [cs.lower[0], cs.upper[0], cs.lower[1], cs.upper[1]]
    cmap = matplotlib.colormaps['magma_r'].copy()
    cmap.set_bad('black')

    fig, axes = plt.subplots(1, 3, figsize=(16, 5.4))
    # (a) workspace
    ax = axes[0]
    for x, y, r in scenario.scene.obstacle_circles:
        ax.add_patch(plt.Circle((x, y), r, color='0.3'))
    if result.path is not None:
        dense = resample_polyline(result.path, 0.25)
        colours = plt.cm.viridis(np.linspace(0, 1, len(dense)))
        for q, col in zip(dense, colours):
            j = scenario.scene.joint_positions(q[None])[0]
            ax.plot(j[:, 0], j[:, 1], '-o', color=col, lw=2, ms=3, alpha=0.8)
    for q, col, name in ((scenario.q_start, 'tab:green', 'start'),
                         (scenario.q_goal, 'tab:red', 'goal')):
        j = scenario.scene.joint_positions(q[None])[0]
        ax.plot(j[:, 0], j[:, 1], '-o', color=col, lw=4, label=name)
    reach = scenario.scene.link_lengths.sum() * 1.1
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_aspect('equal')
    ax.set_title('Workspace: obstacles and the solution (Fig. 4)')
    ax.legend(loc='lower left')
    # (b) V(q) with demonstrations
    for ax in axes[1:]:
        im = ax.imshow(v, origin='lower', extent=extent, cmap=cmap, aspect='equal')
        ax.plot(*scenario.q_start, 'o', color='tab:green', ms=9)
        ax.plot(*scenario.q_goal, '*', color='tab:red', ms=13)
        ax.set_xlabel(f'{cs.joint_names[0]} [rad]')
        ax.set_ylabel(f'{cs.joint_names[1]} [rad]')
    for d in scenario.demonstrations:
        axes[1].plot(d[:, 0], d[:, 1], '-', color='tab:cyan', lw=2)
    axes[1].set_title('V(q), C-obstacles (black) and demonstrations')
    fig.colorbar(im, ax=axes[1], fraction=0.046, pad=0.04, label='V(q)')
    # (c) tree and solution
    ax = axes[2]
    if result.tree_nodes is not None:
        nodes, parents = result.tree_nodes, result.tree_parents
        child = np.flatnonzero(parents >= 0)
        segs = np.stack([nodes[parents[child]], nodes[child]], axis=1)
        ax.add_collection(LineCollection(segs, colors='tab:blue', linewidths=0.4, alpha=0.6))
    if result.path is not None:
        ax.plot(result.path[:, 0], result.path[:, 1], '-', color='tab:green', lw=2.5)
    ax.set_title(f'{result.planner}: tree ({result.tree_size} nodes) and solution, '
                 f'c = {result.cost:.3f}')
    fig.suptitle(f'Conceptual example of [1] ({scenario.path.name}, '
                 f'sha256 {scenario.sha256[:12]}…)')
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

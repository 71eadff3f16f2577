"""The one definition of each path metric used by tables, services and nodes.

* path length L = Σ‖Δq‖₂ [rad] (Eq. 13 of [1] uses it for Q_P);
* joint movement Σ‖Δq‖₁ [rad], the paper's "summation of joint movements",
  printed beside L for comparison with Tables I–III;
* unit cost ĉ_P = c_P / L;
* tree-growing success = valid / attempted extensions (n/a for planners
  without an extend step), see :attr:`PlanResult.tree_growing_success`.
"""

from __future__ import annotations

import numpy as np

__all__ = ['path_length', 'joint_movement', 'unit_cost']


def path_length(path: np.ndarray) -> float:
    """L = Σ_i ‖q_{i+1} − q_i‖₂ of waypoints (p, n) [rad]."""
    path = np.asarray(path, dtype=float)
    if path.ndim != 2 or path.shape[0] < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def joint_movement(path: np.ndarray) -> float:
    """Σ_i ‖q_{i+1} − q_i‖₁ of waypoints (p, n) [rad]: the summed joint motion."""
    path = np.asarray(path, dtype=float)
    if path.ndim != 2 or path.shape[0] < 2:
        return 0.0
    return float(np.abs(np.diff(path, axis=0)).sum())


def unit_cost(cost: float, length: float) -> float:
    """ĉ_P = c_P / L (Table I of [1]); NaN for a zero-length path."""
    return cost / length if length > 0 else float('nan')

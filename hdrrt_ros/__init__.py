"""hdrrt_ros: human-like motion planning by demonstration for dual-arm robots.

The package top level is ROS-free: importing it never loads rclpy. The ROS 2
nodes live in :mod:`hdrrt_ros.nodes` and are imported only by their entry
points.

Public API
----------
misalignment(v, mu, sigma) -> float
    η ∈ [0, 1] of Eq. (8) of [1] (with Eqs. 10–12).
human_likeness(path, cells) -> float
    Q_P ∈ [0, 1] of Eqs. (7)/(13) of [1].

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from .core.likeness import evaluate_likeness, human_likeness, misalignment
from .core.synergies import SynergyCells, ZeroOrderSynergies

__all__ = ['SynergyCells', 'ZeroOrderSynergies', 'evaluate_likeness', 'human_likeness',
           'misalignment']

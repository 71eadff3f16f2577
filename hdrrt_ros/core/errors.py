"""Exceptions raised by the hdrrt_ros core.

Failing to find a path is not an error: planners report it as a
:class:`~hdrrt_ros.core.planners.base.PlannerStatus`. Exceptions are kept for
misuse: invalid parameters, malformed problems or unfitted models.
"""

from __future__ import annotations

__all__ = [
    'HdrrtError',
    'InvalidParameterError',
    'InvalidProblemError',
    'NotFittedError',
]


class HdrrtError(Exception):
    """Base class of every error raised on purpose by hdrrt_ros."""


class InvalidParameterError(HdrrtError, ValueError):
    """A parameter or configuration value is outside its documented range."""


class InvalidProblemError(HdrrtError, ValueError):
    """A planning problem or input data set is malformed or infeasible.

    Examples: a start configuration outside the joint limits or in
    collision, a demonstration with NaN or the wrong number of joints.
    """


class NotFittedError(HdrrtError, RuntimeError):
    """A model (synergies, cells) is used before ``fit`` was called."""

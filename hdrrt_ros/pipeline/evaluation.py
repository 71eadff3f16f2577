"""Human-likeness evaluation of joint paths: what the evaluator node runs (Eqs. 7-13 of [1]).

The evaluator node converts each ``trajectory_msgs/JointTrajectory`` into the
geometric path it scores (positions matched to the cells' joints by name,
:func:`hdrrt_ros.nodes.messages.path_from_trajectory`); this module holds
everything else, without ROS:

* :class:`EvaluatorParams`: the node's parameters (ROS namespace
  ``evaluation``), among them the size bounds of every input;
* :func:`load_cells`: the first-order synergy cells of the evaluation;
* :class:`TrajectoryScorer`: the size checks (before any conversion work) and
  Q_P of a path of shape ``(p, n)``, resampled at δ_Q;
* :func:`load_timing_model_file` and :func:`score_timing`: the timing metrics
  of :mod:`hdrrt_ros.core.human_timing` beside the path indices (NaN where a
  trajectory has too few points to time; never a refusal).

A refused input raises :class:`~hdrrt_ros.pipeline.error_codes.CodedError`
with the code of its answer. The checks run in this order, so an input with
several defects gets the code of the first (the evaluator's table in
``docs/nodes.md``):

1. more joint names than ``max_joint_names``: INVALID_ROBOT_STATE;
2. more points than ``max_points``: INVALID_MOTION_PLAN;
3. the conversion of the message (names, NaN, times; done by the node);
4. a path of length 0 (Q_P divides by L): INVALID_MOTION_PLAN;
5. a length that is not finite, or more resampled points than
   ``max_samples``: INVALID_MOTION_PLAN;
6. an error while scoring (a bug): FAILURE.

Checks 1, 2 and 5 bound the work and memory of one input before it is done:
checks 1-2 cost O(1) and check 5 O(p n), so an oversize input is refused at
once.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass
import os
from pathlib import Path
import zipfile

import numpy as np

from ..core.errors import HdrrtError, InvalidParameterError
from ..core.human_timing import (HumanTimingModel, load_timing_model, timing_metrics,
                                 TimingMetrics)
from ..core.likeness import DEFAULT_STEP, evaluate_likeness, LikenessReport
from ..core.likeness_model import (evaluate_local_likeness, load_beside_cells,
                                   LocalLikenessModel, LocalLikenessReport)
from ..core.params import param, ParamsBase
from ..core.synergies import SynergyCells
from ..io.resources import find_share_file
from .error_codes import CodedError, ErrorCode

__all__ = [
    'DEFAULT_CELLS_FILE',
    'DEFAULT_JOINT_NAMES',
    'EvaluatorError',
    'EvaluatorParams',
    'RUNTIME_PARAMETERS',
    'TrajectoryScorer',
    'load_cells',
    'load_local_model',
    'load_timing_model_file',
    'resampled_points',
    'score_timing',
]

DEFAULT_CELLS_FILE = 'config/cells/free_movements.npz'
"""Cells shipped with the package (the mapped free movements), share-relative."""
DEFAULT_TIMING_MODEL_FILE = 'config/timing/human_timing.yaml'
"""Human timing model shipped with the package (hdrrt_regenerate writes it), share-relative."""
DEFAULT_JOINT_NAMES = tuple(f'{side}_{joint}_joint' for side in ('left', 'right') for joint in (
    'shoulder_pan', 'shoulder_lift', 'elbow', 'wrist_1', 'wrist_2', 'wrist_3'))
"""The 12 joints of :class:`~hdrrt_ros.robot.model.DualArmRobot`, in its order (a test checks)."""
RUNTIME_PARAMETERS = frozenset({'resample_step', 'raw_vertices', 'max_points', 'max_joint_names',
                                'max_samples', 'log_throttle_s'})
"""Parameters that may change while the node runs (all others are read-only)."""


class EvaluatorError(HdrrtError):
    """The evaluator cannot start: invalid parameters or an unusable cells file."""


@dataclass(frozen=True)
class EvaluatorParams(ParamsBase):
    """Parameters of the evaluator node: ROS parameters ``evaluation.<field>``."""

    cells_file: str = param('', None, None,
                            'first-order synergy cells (.npz of SynergyCells.save, format '
                            "version 1); '' for the shipped " + DEFAULT_CELLS_FILE)
    joint_names: tuple[str, ...] = param(DEFAULT_JOINT_NAMES, None, None,
                                         'joints of the cells, in their column order; '
                                         'incoming joints are matched by name')
    trajectory_topics: tuple[str, ...] = param(('/planner/planned_trajectory',), None, None,
                                               'trajectory_msgs/JointTrajectory topics to '
                                               'score')
    durability: str = param('transient_local', None, None,
                            'durability of the trajectory subscriptions: transient_local '
                            'gets the trajectories a transient-local publisher started '
                            'earlier still holds (volatile publishers need volatile)',
                            choices=('transient_local', 'volatile'))
    resample_step: float = param(DEFAULT_STEP, 1e-6, 10.0,
                                 'δ_Q: step at which the geometric path is resampled before '
                                 'Eq. (13) [rad]')
    raw_vertices: bool = param(False, None, None,
                               'score Eq. (13) on the trajectory points as they are (no '
                               'resampling; resample_step ignored)')
    queue_depth: int = param(100, 1, 10_000,
                             'depth of the trajectory subscriptions (also the number of '
                             'trajectories a restarted evaluator gets from a transient-local '
                             'publisher, at most its history) and of ~/human_likeness')
    service_queue_depth: int = param(100, 1, 10_000,
                                     'requests of ~/evaluate the middleware holds while one '
                                     'is scored (a burst up to this size is answered in full)')
    max_joint_names: int = param(64, 1, 100_000,
                                 'trajectories naming more joints are refused at once '
                                 '(INVALID_ROBOT_STATE)')
    max_points: int = param(100_000, 1, 10_000_000,
                            'trajectories with more points are refused at once '
                            '(INVALID_MOTION_PLAN)')
    max_samples: int = param(100_000, 1, 100_000_000,
                             'paths that resample into more points (about L / δ_Q) are '
                             'refused before resampling (INVALID_MOTION_PLAN): bounds the '
                             'time and memory of one evaluation')
    timing_model_file: str = param('', None, None,
                                   "human timing model (the demonstrations' mean speed profile "
                                   "and T/L range of the timing metrics); '' for the shipped "
                                   + DEFAULT_TIMING_MODEL_FILE + "; 'none' = no model (NaN "
                                   'correlation and range)')
    log_throttle_s: float = param(1.0, 0.0, 3600.0,
                                  'at most one rejection log line per topic in this time [s]')

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ('joint_names', 'trajectory_topics'):
            value = getattr(self, name)
            if isinstance(value, str) or not all(isinstance(v, str) for v in value):
                raise InvalidParameterError(f'EvaluatorParams.{name}={value!r}: expected a '
                                            f'list of strings')
            object.__setattr__(self, name, tuple(value))
        names = self.joint_names
        if not names or len(set(names)) != len(names) or not all(names):
            raise InvalidParameterError(f'EvaluatorParams.joint_names={list(names)}: expected '
                                        f'distinct non-empty joint names')
        if len(names) > self.max_joint_names:
            raise InvalidParameterError(f'EvaluatorParams.max_joint_names='
                                        f'{self.max_joint_names} is below the {len(names)} '
                                        f'joint_names; expected at least {len(names)}')
        for topic in self.trajectory_topics:
            if not topic or topic.endswith('/') or any(c.isspace() for c in topic):
                raise InvalidParameterError(
                    f'EvaluatorParams.trajectory_topics: {topic!r} is not a ROS topic name; '
                    f"expected e.g. '/planner/planned_trajectory'")
        if len(set(self.trajectory_topics)) != len(self.trajectory_topics):
            raise InvalidParameterError(f'EvaluatorParams.trajectory_topics='
                                        f'{list(self.trajectory_topics)}: duplicate topics')

    @property
    def step(self) -> float | None:
        """Return δ_Q for :func:`~hdrrt_ros.core.likeness.evaluate_likeness` (None: raw)."""
        return None if self.raw_vertices else self.resample_step


def load_cells(cells_file: str, n_joints: int) -> tuple[SynergyCells, Path]:
    """Load the synergy cells of ``cells_file`` ('' = the shipped ones); return (cells, path).

    Raises
    ------
    EvaluatorError
        The file does not exist, is not a cells file, or describes another
        number of joints than ``n_joints``; the message names the file.
    """
    if cells_file:
        path = Path(os.path.expanduser(cells_file))
        if not path.is_file():
            raise EvaluatorError(f'cells_file {str(path)!r}: no such file; expected a .npz '
                                 f'written by SynergyCells.save (synergy_report --cells)')
    else:
        path = find_share_file(DEFAULT_CELLS_FILE, EvaluatorError)
    try:
        cells = SynergyCells.load(path)
    except HdrrtError as err:
        raise EvaluatorError(f'cells_file {str(path)!r}: {err}') from err
    except (zipfile.BadZipFile, EOFError, KeyError, OSError, ValueError) as err:
        # SynergyCells.load lets zipfile's errors of a corrupt/truncated .npz through
        raise EvaluatorError(f'cells_file {str(path)!r}: not a readable cells file '
                             f'({type(err).__name__}: {err}); expected a .npz written by '
                             f'SynergyCells.save (synergy_report --cells)') from err
    if cells.n_joints != n_joints:
        raise EvaluatorError(f'cells_file {str(path)!r}: cells of {cells.n_joints} joints; '
                             f'expected {n_joints} (one per joint_names entry)')
    return cells, path


def resampled_points(path: np.ndarray, step: float | None) -> float:
    """Return how many points :func:`evaluate_likeness` resamples ``path`` into (as a float).

    Each moving segment of length ``l`` gives ``max(1, ceil(l / δ_Q))`` points
    (one with ``step=None``). Computed in floating point, so a huge length
    gives a huge (or infinite) count instead of an overflow.

    Parameters
    ----------
    path : ndarray of shape (p, n)
        Waypoints [rad].
    step : float or None
        δ_Q [rad]; None: the vertices as they are.
    """
    with np.errstate(over='ignore', invalid='ignore'):
        seg_len = np.linalg.norm(np.diff(path, axis=0), axis=1)
        moving = seg_len[seg_len > 0.0]
        if step is None:
            return float(moving.size)
        return float(np.sum(np.maximum(1.0, np.ceil(moving / step - 1e-9))))


def load_local_model(cells_path: Path, n_joints: int) -> LocalLikenessModel | None:
    """Load the Q_L model beside the cells file (``<stem>_likeness.npz``), None if absent.

    Raises
    ------
    EvaluatorError
        The file exists but is unreadable or of another number of joints.
    """
    try:
        model = load_beside_cells(cells_path)
    except HdrrtError as err:
        raise EvaluatorError(f'Q_L model beside {str(cells_path)!r}: {err}') from err
    if model is not None and model.n_joints != n_joints:
        raise EvaluatorError(f'Q_L model beside {str(cells_path)!r}: {model.n_joints} joints; '
                             f'expected {n_joints}')
    return model


def load_timing_model_file(timing_model_file: str) -> HumanTimingModel | None:
    """Load the timing model ('' = the shipped one, 'none' = None).

    Raises
    ------
    EvaluatorError
        The file is missing, unreadable or incomplete (named).
    """
    if timing_model_file == 'none':
        return None
    try:
        if timing_model_file:
            path = Path(os.path.expanduser(timing_model_file))
            if not path.is_absolute():
                path = find_share_file(timing_model_file)
        else:
            path = find_share_file(DEFAULT_TIMING_MODEL_FILE)
        return load_timing_model(path)
    except HdrrtError as err:
        raise EvaluatorError(f'timing_model_file={timing_model_file!r}: {err}') from err


def score_timing(times: np.ndarray, path: np.ndarray,
                 model: HumanTimingModel | None) -> TimingMetrics | None:
    """Return the timing metrics of a scored trajectory; None when it cannot be timed.

    From the points' times and positions alone (velocities by differences):
    a trajectory of fewer than 3 points, or at rest, has none.
    """
    try:
        return timing_metrics(times, path, None, model)
    except HdrrtError:
        return None


class TrajectoryScorer:
    """Q_P of a joint path, with the size bounds of the evaluator (module docstring).

    Parameters
    ----------
    cells : SynergyCells
        First-order synergy cells (FOSBASIS of Alg. 2 of [1]).
    step : float or None
        δ_Q [rad]; None scores Eq. (13) on the raw points.
    max_joint_names, max_points, max_samples : int
        Bounds of checks 1, 2 and 5.
    model : LocalLikenessModel, optional
        Q_L model (:mod:`hdrrt_ros.core.likeness_model`); None = no Q_L.
    """

    def __init__(self, cells: SynergyCells, *, step: float | None = DEFAULT_STEP,
                 max_joint_names: int = 64, max_points: int = 100_000,
                 max_samples: int = 100_000, model: LocalLikenessModel | None = None) -> None:
        self.cells = cells
        self.model = model
        self.step = step
        self.max_joint_names = max_joint_names
        self.max_points = max_points
        self.max_samples = max_samples

    @classmethod
    def from_params(cls, cells: SynergyCells, params: EvaluatorParams,
                    model: LocalLikenessModel | None = None) -> TrajectoryScorer:
        """Return a scorer with the step and bounds of ``params``."""
        return cls(cells, step=params.step, max_joint_names=params.max_joint_names,
                   max_points=params.max_points, max_samples=params.max_samples, model=model)

    def score_local(self, path: np.ndarray) -> LocalLikenessReport | None:
        """Return Q_L of a path :meth:`score` accepted; None without a model.

        Raises
        ------
        CodedError
            FAILURE on an error of the core while scoring.
        """
        if self.model is None:
            return None
        try:
            return evaluate_local_likeness(path, self.model, step=self.step)
        except HdrrtError as err:
            raise CodedError(ErrorCode.FAILURE, f'trajectory cannot be scored: {err}') from err

    def check_size(self, n_joint_names: int, n_points: int) -> None:
        """Refuse an input naming too many joints or holding too many points (checks 1, 2).

        Raises
        ------
        CodedError
            INVALID_ROBOT_STATE (names) or INVALID_MOTION_PLAN (points), the
            bound and its parameter named.
        """
        if n_joint_names > self.max_joint_names:
            raise CodedError(ErrorCode.INVALID_ROBOT_STATE,
                             f'trajectory names {n_joint_names} joints; expected at most '
                             f'max_joint_names={self.max_joint_names} (the evaluation needs '
                             f'the {self.cells.n_joints} joints of the cells)')
        if n_points > self.max_points:
            raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                             f'trajectory has {n_points} points; expected at most '
                             f'max_points={self.max_points}')

    def score(self, path: np.ndarray) -> LikenessReport:
        """Return Q_P of ``path`` (checks 4-6 of the module docstring).

        Parameters
        ----------
        path : ndarray of shape (p, n)
            Finite joint positions [rad], columns in the cells' joint order.

        Raises
        ------
        CodedError
            A path of length 0, of a length that is not finite, or that
            resamples into more than ``max_samples`` points
            (INVALID_MOTION_PLAN); an error of the core while scoring (FAILURE).
        """
        path = np.asarray(path, dtype=float)
        if path.shape[0] < 2 or not np.any(path[1:] != path[:-1]):
            raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                             f'trajectory has {path.shape[0]} point(s) and path length 0: '
                             f'Q_P is undefined (Eq. (13) of [1] divides by the length); '
                             f'expected a path through at least two distinct configurations')
        samples = resampled_points(path, self.step)
        if not np.isfinite(samples) or samples > self.max_samples:
            with np.errstate(over='ignore', invalid='ignore'):
                length = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
            step = 'the vertices' if self.step is None else f'δ_Q = {self.step:g} rad'
            raise CodedError(ErrorCode.INVALID_MOTION_PLAN,
                             f'trajectory path length {length:.6g} rad resamples into '
                             f'{samples:.6g} points at {step}; expected at most '
                             f'max_samples={self.max_samples} (a finite path of at most '
                             f'about max_samples x δ_Q rad)')
        try:
            return evaluate_likeness(path, self.cells, step=self.step)
        except HdrrtError as err:
            raise CodedError(ErrorCode.FAILURE, f'trajectory cannot be scored: {err}') from err

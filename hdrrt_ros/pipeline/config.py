"""What the planning pipeline loads, its request defaults and the request-size bounds.

:class:`PlanningConfig` is the ROS namespace ``planning`` of the planner node:
files (robot, scene, demonstrations, cells), the defaults of requests that
leave a field empty, the bounds a request must respect (budget, sizes,
trajectory points) and the queue. The planner ids, planning spaces and the
task's HD-RRT* and field parameters are named here once.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.errors import HdrrtError, InvalidParameterError
from ..core.field import PotentialFieldParams
from ..core.human_timing import TIMING_HUMAN, TIMING_MODES
from ..core.params import param, ParamsBase
from ..core.planners.hdrrt_star import HdrrtStarParams

__all__ = ['HDRRT_SEED_RANGE', 'MAX_TRAJECTORY_DURATION_S', 'OMPL_SEED_RANGE',
           'PLANNER_HDRRT_STAR', 'PLANNER_IDS', 'SEED_RANGE', 'SPACE_FULL', 'SPACE_SYNERGY',
           'SPACES', 'SCENE_EXACT', 'SCENE_PRIMITIVES', 'SCENE_BACKENDS', 'TASK_FIELD',
           'TASK_HDRRT_STAR', 'PlanningConfig', 'PlanningSetupError']

#: Planner id of HD-RRT* (srv/PlanPath ``PLANNER_HDRRT_STAR``): planner ids follow OMPL's
#: and MoveIt's class-name style ('RRTstar', 'BITstar'), so HD-RRT* is 'HDRRTstar'.
PLANNER_HDRRT_STAR = 'HDRRTstar'
#: Accepted planner ids: HD-RRT* and the OMPL baselines by class name.
PLANNER_IDS = (PLANNER_HDRRT_STAR, 'RRT', 'RRTConnect', 'RRTstar', 'InformedRRTstar',
               'BITstar')
#: Planning spaces (srv/PlanPath ``SPACE_FULL``, ``SPACE_SYNERGY``).
SPACE_FULL = 'full'
SPACE_SYNERGY = 'synergy'
SPACES = (SPACE_FULL, SPACE_SYNERGY)
#: Scene backends of the planners: pinocchio + coal, or the primitive kernel
#: (:mod:`hdrrt_ros.robot.primitives`, same model and verdicts, distances within 1e-7 m).
SCENE_EXACT = 'exact'
SCENE_PRIMITIVES = 'primitives'
SCENE_BACKENDS = (SCENE_PRIMITIVES, SCENE_EXACT)

#: HD-RRT* parameters for the dual-arm assembly task: the paper's α, β, γ, with the
#: task-dependent ε = 1.0 rad (Sec. IV-B of [1]; why this value: docs/design.md).
TASK_HDRRT_STAR = HdrrtStarParams(step_size=1.0)
#: Field parameters for the task: the paper's λ/σ; the demonstration polylines simplified
#: within 5 mrad (V changes by at most 2.3·λ·tolerance; figures: docs/design.md).
TASK_FIELD = PotentialFieldParams(path_tolerance=0.005)
#: Longest trajectory a trajectory_msgs/JointTrajectory holds [s] (int32 seconds).
MAX_TRAJECTORY_DURATION_S = 2 ** 31 - 1
#: Seeds drawn for requests without one: valid for HD-RRT* and OMPL alike.
SEED_RANGE = (1, 2 ** 31 - 1)
#: Seeds an OMPL planner accepts.
OMPL_SEED_RANGE = (1, 2 ** 32 - 1)
#: Seeds HD-RRT* accepts.
HDRRT_SEED_RANGE = (0, 2 ** 63 - 1)


class PlanningSetupError(HdrrtError):
    """The pipeline cannot be built: a file or parameter of the configuration is wrong."""


@dataclass(frozen=True)
class PlanningConfig(ParamsBase):
    """What the planning pipeline loads and its request defaults (ROS namespace ``planning``).

    File paths are absolute or relative to the package share (install space
    first, then the source tree, :mod:`hdrrt_ros.io.resources`). The
    HD-RRT* parameters (α, β, γ, ε) and the field's λ/σ are the separate
    :class:`HdrrtStarParams` and :class:`PotentialFieldParams`.
    """

    scene_file: str = param('config/assembly_task.yaml', None, None,
                            'task scene YAML (obstacles, held objects, start/goal)')
    urdf_file: str = param('', None, None,
                           'robot URDF; "" = the one named by the scene file')
    robot_description_file: str = param(
        '', None, None, 'robot description YAML (collision shapes); "" = the scene\'s')
    scene_backend: str = param(
        SCENE_PRIMITIVES, None, None,
        'scene queries of the planners (HD-RRT* and OMPL alike): "primitives" = the '
        'compiled kernel of the collision model, "exact" = pinocchio + coal; returned paths '
        'are re-checked with pinocchio + coal either way', choices=SCENE_BACKENDS)
    joint_limits_file: str = param('', None, None,
                                   'MoveIt joint_limits.yaml; "" = config/joint_limits.yaml')
    demonstrations: tuple = param(('bags/demonstrations',), None, None,
                                  'demonstration bags, or folders of bags')
    demonstration_roles: tuple = param(('demonstration', 'task_*'), None, None,
                                       'keep trials with these roles ("x*": prefix)')
    cells_file: str = param('config/cells/free_movements.npz', None, None,
                            'first-order synergy cells for Q_P; "" = no Q_P')
    likeness_cost_file: str = param(
        'config/cells/free_movements_likeness_plan.npz', None, None,
        'Q_L model of the likeness term of HD-RRT* (hdrrt_star.likeness_weight > 0), fitted '
        'on the planning split of the free movements (the other split scores); "" = none: '
        'requests with likeness_weight > 0 are refused; read at start')
    synergy_variance: float = param(0.95, 0.01, 1.0,
                                    'explained variance that fixes k of B_k (0.95 in [1])')
    synergy_dimension: int = param(0, 0, 12, 'k of B_k; 0 = from synergy_variance')
    synergy_box_scale: float = param(
        1.0, 0.1, 100.0, 'B_k is sampled in the synergy box B(⁰S_G) with its half-widths times '
        'this factor, then widened to hold the projections of start and goal (1: the box of '
        '[1]); the likeness indices keep the cells\' box')
    cost_resolution: float = param(0.1, 1e-4, 1.0,
                                   'δ: integration step of Eq. (1) [rad] (motions are '
                                   'certified collision-free whatever δ)')
    sampling_margin: float = param(
        0.5, -1.0, 100.0, 'C is sampled in the box of the demonstrations, start and goal '
                          'widened by this margin and clipped to the joint limits [rad] (the '
                          'task region of [1]); < 0: the whole joint-limit box')
    default_planner: str = param(PLANNER_HDRRT_STAR, None, None,
                                 'planner of requests with an empty planner id',
                                 choices=PLANNER_IDS)
    default_space: str = param(SPACE_FULL, None, None,
                               'space of requests with an empty planning space',
                               choices=SPACES)
    default_time_limit_s: float = param(10.0, 1e-3, 3600.0,
                                        'budget of requests that give none [s]')
    max_time_limit_s: float = param(300.0, 1e-3, 86400.0, 'largest budget accepted [s]')
    ompl_range: float = param(1.0, 0.0, 100.0,
                              'OMPL range (max extension) [rad]; 0 = OMPL\'s default')
    ompl_simplify: bool = param(False, None, None,
                                'shorten OMPL paths (simplifyMax); off: raw paths as in [1]')
    default_timing: str = param(
        TIMING_HUMAN, None, None,
        'timing of requests with an empty timing: "human" = duration and speed profile '
        'learned from the demonstrations (hdrrt_ros.core.human_timing), "time_optimal" = '
        'TOPP-RA', choices=TIMING_MODES)
    timing_model_file: str = param('config/timing/human_timing.yaml', None, None,
                                   'human timing model (hdrrt_regenerate writes it); '
                                   '"" = none: "human" requests are refused')
    timing_resolution: float = param(0.01, 1e-4, 1.0,
                                     'joint step of the dense re-check of the timed path [rad]')
    trajectory_sample_period: float = param(0.02, 1e-3, 1.0,
                                            'time step of the trajectory samples [s]')
    timing_repair_rounds: int = param(8, 0, 100,
                                      'waypoint-insertion rounds where the spline collides')
    field_cache_size: int = param(8, 1, 1000, 'potential fields kept (one per goal)')
    progress_period_s: float = param(0.5, 0.01, 60.0, 'period of progress reports [s]')
    max_queued_requests: int = param(2, 0, 64,
                                     'valid plan requests waiting behind the running one; '
                                     'more are refused with FAILURE "busy: ..."')
    max_request_joints: int = param(64, 12, 100_000,
                                    'largest number of names, positions, velocities or '
                                    'efforts in a request\'s start or goal; more are '
                                    'refused at once')
    max_string_length: int = param(256, 16, 100_000,
                                   'longest joint name, planner id, planning space or frame '
                                   'id of a request [characters]; longer are refused at once')
    max_trajectory_points: int = param(2000, 2, 10_000_000,
                                       'most points of a planned trajectory: a long one '
                                       '(small scaling factors) is sampled with a period '
                                       'above trajectory_sample_period to stay within it')
    action_result_timeout_s: int = param(60, 1, 3600,
                                         'how long the action keeps a finished goal\'s result '
                                         'for ~/plan_path get_result calls [s]')
    request_queue_depth: int = param(1000, 10, 100_000,
                                     'requests the middleware keeps for the plan service '
                                     'and the action before the node takes them (their '
                                     'QoS history depth)')
    trajectory_history: int = param(100, 1, 10_000,
                                    'planned trajectories ~/planned_trajectory keeps for '
                                    'subscribers that join later (transient local): an '
                                    'evaluator restarted after a crash scores the plans made '
                                    'while it was down, up to this many')

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ('demonstrations', 'demonstration_roles'):
            value = getattr(self, name)
            if isinstance(value, str):
                value = (value,)
            if not isinstance(value, (list, tuple)) or \
                    not all(isinstance(v, str) and v for v in value):
                raise InvalidParameterError(
                    f'PlanningConfig.{name}={value!r}: expected a list of non-empty strings')
            object.__setattr__(self, name, tuple(value))
        if not self.demonstrations:
            raise InvalidParameterError('PlanningConfig.demonstrations is empty: give at '
                                        'least one bag or folder of bags')
        if self.default_time_limit_s > self.max_time_limit_s:
            raise InvalidParameterError(
                f'PlanningConfig.default_time_limit_s={self.default_time_limit_s} exceeds '
                f'max_time_limit_s={self.max_time_limit_s}')

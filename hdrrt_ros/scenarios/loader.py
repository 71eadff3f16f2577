"""Load scenario YAML files into frozen, validated scenario objects.

Every error names the file and the key path that is wrong and what was
expected; nothing is silently defaulted except the documented optional keys.
"""

from __future__ import annotations

from dataclasses import dataclass
import hashlib
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..core.cost import MotionCost
from ..core.errors import HdrrtError, InvalidParameterError
from ..core.field import PotentialField, PotentialFieldParams
from ..robot.planar import PlanarArmScene
from ..core.planners.base import PlanningProblem
from ..core.planners.hdrrt_star import HdrrtStarParams
from ..core.polyline import resample_polyline
from ..io.resources import find_share_file
from ..core.space import ConfigurationSpace, PlanningSpace

__all__ = ['ScenarioError', 'ConceptualScenario', 'load_conceptual', 'find_config',
           'resample_polyline']

_MAX_FILE_BYTES = 16 * 1024 * 1024


class ScenarioError(HdrrtError, ValueError):
    """A scenario file is unreadable, malformed or inconsistent."""


def find_config(name: str) -> Path:
    """Locate a file shipped in ``config/``: install space first, then source tree.

    Parameters
    ----------
    name : str
        File name inside ``share/hdrrt_ros/config`` (e.g.
        ``'conceptual_example.yaml'``).
    """
    return find_share_file(f'config/{name}', ScenarioError)


def _load_yaml(path: Path) -> tuple[dict, str]:
    try:
        raw = path.read_bytes()
    except OSError as err:
        raise ScenarioError(f'{path}: cannot read ({err.strerror})') from err
    if len(raw) > _MAX_FILE_BYTES:
        raise ScenarioError(f'{path}: {len(raw)} bytes, larger than the '
                            f'{_MAX_FILE_BYTES} accepted')
    try:
        data = yaml.safe_load(raw)
    except yaml.YAMLError as err:
        raise ScenarioError(f'{path}: invalid YAML ({err})') from err
    if not isinstance(data, dict):
        raise ScenarioError(f'{path}: expected a mapping at the top level')
    return data, hashlib.sha256(raw).hexdigest()


class _Fields:
    """Typed access to nested YAML keys with errors naming file and key path."""

    def __init__(self, path: Path, data: dict) -> None:
        self.path = path
        self.data = data

    def error(self, key: str, msg: str) -> ScenarioError:
        return ScenarioError(f'{self.path}: {key}: {msg}')

    def get(self, key: str, default: Any = ...) -> Any:
        node: Any = self.data
        for part in key.split('.'):
            if not isinstance(node, dict) or part not in node:
                if default is not ...:
                    return default
                raise self.error(key, 'missing')
            node = node[part]
        return node

    def vector(self, key: str, size: int | None = None, value: Any = ...) -> np.ndarray:
        raw = self.get(key) if value is ... else value
        try:
            v = np.asarray(raw, dtype=float)
        except (TypeError, ValueError) as err:
            raise self.error(key, f'expected a list of numbers, got {raw!r}') from err
        if v.ndim != 1 or (size is not None and v.size != size):
            raise self.error(key, f'expected a list of {size or "some"} numbers, got {raw!r}')
        if not np.all(np.isfinite(v)):
            raise self.error(key, f'non-finite value in {raw!r}')
        return v

    def number(self, key: str, default: Any = ..., positive: bool = False,
               value: Any = ...) -> float:
        raw = self.get(key, default) if value is ... else value
        if isinstance(raw, bool) or not isinstance(raw, (int, float)) or not np.isfinite(raw):
            raise self.error(key, f'expected a finite number, got {raw!r}')
        if positive and raw <= 0:
            raise self.error(key, f'expected a positive number, got {raw!r}')
        return float(raw)

    def params(self, key: str, cls: type) -> Any:
        raw = self.get(key, {})
        if raw is None:
            raw = {}
        if not isinstance(raw, dict):
            raise self.error(key, 'expected a mapping of parameter names to values')
        try:
            return cls.from_mapping(raw, where=f'{self.path}: {key}')
        except InvalidParameterError as err:
            raise ScenarioError(str(err)) from err


@dataclass(frozen=True)
class ConceptualScenario:
    """The conceptual example of [1] (Sec. IV-C), as loaded from YAML.

    Attributes
    ----------
    name : str
    path : Path
        Source file; ``sha256`` is its hash (results are tied to it).
    scene : PlanarArmScene
    configuration_space : ConfigurationSpace
    demonstrations : tuple of ndarray of shape (n_samples, 2)
    demonstration_names : tuple of str
    q_start, q_goal : ndarray of shape (2,)
    planner_params : HdrrtStarParams
    field_params : PotentialFieldParams
    cost_resolution : float
        δ of the motion cost and validity checks [rad].
    """

    name: str
    path: Path
    sha256: str
    scene: PlanarArmScene
    configuration_space: ConfigurationSpace
    demonstrations: tuple
    demonstration_names: tuple
    demonstration_waypoints: tuple
    q_start: np.ndarray
    q_goal: np.ndarray
    planner_params: HdrrtStarParams
    field_params: PotentialFieldParams
    cost_resolution: float

    def field(self) -> PotentialField:
        """Build the potential field V(q) of Eq. (2) for this scenario."""
        return PotentialField(self.demonstrations, self.q_goal, self.scene, self.field_params)

    def cost(self, field: PotentialField | None = None) -> MotionCost:
        """Build the motion cost of Eq. (1) with the paper's straight-motion weights."""
        return MotionCost.with_straight_motion_weights(
            field or self.field(), self.configuration_space, self.q_start, self.q_goal,
            resolution=self.cost_resolution)

    def problem(self, space: PlanningSpace | None = None,
                cost: MotionCost | None = None) -> PlanningProblem:
        """Build the planning problem, in C unless another planning space is given."""
        return PlanningProblem(space or self.configuration_space.full_space(),
                               cost or self.cost(), self.q_start, self.q_goal)


def load_conceptual(path: str | Path | None = None) -> ConceptualScenario:
    """Load and validate the conceptual-example scenario.

    Parameters
    ----------
    path : str or Path, optional
        YAML file; the shipped ``config/conceptual_example.yaml`` by default.

    Raises
    ------
    ScenarioError
        Naming the file and key for a missing or wrong field, a demonstration
        with the wrong dimension or NaN, or a start/goal outside the limits or
        in collision.
    """
    path = Path(path) if path is not None else find_config('conceptual_example.yaml')
    data, digest = _load_yaml(path)
    f = _Fields(path, data)
    robot_type = f.get('robot.type')
    if robot_type != 'planar_two_link':
        raise f.error('robot.type', f'expected "planar_two_link", got {robot_type!r}')
    names = f.get('robot.joint_names', ['q1', 'q2'])
    if not (isinstance(names, list) and len(names) == 2
            and all(isinstance(n, str) for n in names)):
        raise f.error('robot.joint_names', f'expected two names, got {names!r}')
    try:
        cs = ConfigurationSpace(f.vector('robot.joint_limits.lower', 2),
                                f.vector('robot.joint_limits.upper', 2), names)
    except InvalidParameterError as err:
        raise f.error('robot.joint_limits', str(err)) from err
    obstacles = f.get('obstacles')
    if not isinstance(obstacles, list):
        raise f.error('obstacles', 'expected a list of {name, center, radius}')
    circles = []
    for i, o in enumerate(obstacles):
        key = f'obstacles[{i}]'
        if not isinstance(o, dict):
            raise f.error(key, 'expected a mapping {name, center, radius}')
        centre = f.vector(f'{key}.center', 2, o.get('center'))
        r = f.number(f'{key}.radius', positive=True, value=o.get('radius'))
        circles.append((centre[0], centre[1], r))
    try:
        scene = PlanarArmScene(f.vector('robot.link_lengths', 2), circles,
                               base=f.vector('robot.base', 2, f.get('robot.base', [0, 0])),
                               link_radius=f.number('robot.link_radius', 0.0))
    except InvalidParameterError as err:
        raise f.error('robot', str(err)) from err
    step = f.number('demonstrations.sample_step', 0.05, positive=True)
    paths = f.get('demonstrations.paths')
    if not isinstance(paths, list) or not paths:
        raise f.error('demonstrations.paths', 'expected a non-empty list of paths')
    demos, demo_names, demo_waypoints = [], [], []
    for i, p in enumerate(paths):
        key = f'demonstrations.paths[{i}]'
        if not isinstance(p, dict) or 'waypoints' not in p:
            raise f.error(key, 'expected a mapping with "waypoints"')
        try:
            w = np.asarray(p['waypoints'], dtype=float)
        except (TypeError, ValueError) as err:
            raise f.error(f'{key}.waypoints', 'expected a list of [q1, q2] pairs') from err
        if w.ndim != 2 or w.shape[1] != cs.dim or w.shape[0] < 2:
            raise f.error(f'{key}.waypoints',
                          f'shape {w.shape}: expected at least 2 waypoints of {cs.dim} joints')
        if not np.all(np.isfinite(w)):
            raise f.error(f'{key}.waypoints', 'contains NaN or inf')
        demos.append(resample_polyline(w, step))
        demo_waypoints.append(w)
        demo_names.append(str(p.get('name', f'demo_{i}')))
    q = {}
    for what in ('q_start', 'q_goal'):
        v = f.vector(what, cs.dim)
        try:
            cs.check_configuration(v, what)
        except HdrrtError as err:
            raise f.error(what, str(err)) from err
        if not scene.query(v[None]).valid[0]:
            raise f.error(what, f'{v.tolist()} is in collision with an obstacle')
        q[what] = v
    return ConceptualScenario(
        name=str(f.get('name', path.stem)), path=path, sha256=digest, scene=scene,
        configuration_space=cs, demonstrations=tuple(demos),
        demonstration_names=tuple(demo_names), demonstration_waypoints=tuple(demo_waypoints),
        q_start=q['q_start'], q_goal=q['q_goal'],
        planner_params=f.params('planner', HdrrtStarParams),
        field_params=f.params('field', PotentialFieldParams),
        cost_resolution=f.number('cost.resolution', 0.05, positive=True))

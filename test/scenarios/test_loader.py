"""The conceptual scenario file and the loader's error messages."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from hdrrt_ros.scenarios import ScenarioError, load_conceptual


def test_shipped_scene_is_the_papers_setting(conceptual):
    scene, cs = conceptual.scene, conceptual.configuration_space
    assert scene.n_obstacles == 3 and len(conceptual.demonstrations) == 3
    # the straight start→goal motion is in collision (Figs. 4–5)
    line = np.linspace(conceptual.q_start, conceptual.q_goal, 500)
    assert not np.all(scene.query(line).valid)
    # the demonstrations are not collision-free either, as in the paper
    assert sum(not np.all(scene.query(d).valid) for d in conceptual.demonstrations) >= 2
    assert np.all([cs.contains(d).all() for d in conceptual.demonstrations])
    assert len(conceptual.sha256) == 64
    assert conceptual.planner_params.step_size == 0.3


def _write(tmp_path, data):
    p = tmp_path / 'scene.yaml'
    p.write_text(yaml.safe_dump(data))
    return p


@pytest.fixture()
def raw(conceptual):
    return yaml.safe_load(conceptual.path.read_text())


@pytest.mark.parametrize('mutate, message', [
    (lambda d: d.pop('q_goal'), 'q_goal: missing'),
    (lambda d: d.__setitem__('q_start', [0.0]), 'q_start: expected a list of 2 numbers'),
    (lambda d: d.__setitem__('q_start', [9.0, 0.0]), 'q_start: .*outside its limits'),
    (lambda d: d.__setitem__('q_start', [-0.5, 0.0]), 'q_start: .*in collision'),
    (lambda d: d['demonstrations']['paths'][1].__setitem__('waypoints', [[0, 0, 0], [1, 1, 1]]),
     r'demonstrations.paths\[1\].waypoints: shape \(2, 3\)'),
    (lambda d: d['demonstrations']['paths'][0]['waypoints'][2].__setitem__(0, float('nan')),
     r'demonstrations.paths\[0\].waypoints: contains NaN'),
    (lambda d: d['obstacles'][0].__setitem__('radius', -1), r'obstacles\[0\].radius'),
    (lambda d: d['planner'].__setitem__('goal_bias', 2.0), r'planner: .*goal_bias=2.0'),
    (lambda d: d['planner'].__setitem__('epsilon', 0.2), 'unknown parameter.*epsilon'),
    (lambda d: d['robot'].__setitem__('type', 'scara'), 'robot.type'),
])
def test_bad_fields_are_named(tmp_path, raw, mutate, message):
    mutate(raw)
    with pytest.raises(ScenarioError, match=message) as info:
        load_conceptual(_write(tmp_path, raw))
    assert 'scene.yaml' in str(info.value)


def test_unreadable_and_invalid_files(tmp_path):
    with pytest.raises(ScenarioError, match='cannot read'):
        load_conceptual(tmp_path / 'missing.yaml')
    bad = tmp_path / 'bad.yaml'
    bad.write_text('q_start: [1, 2\n')
    with pytest.raises(ScenarioError, match='invalid YAML'):
        load_conceptual(bad)
    bad.write_text('- 1\n- 2\n')
    with pytest.raises(ScenarioError, match='mapping at the top level'):
        load_conceptual(bad)

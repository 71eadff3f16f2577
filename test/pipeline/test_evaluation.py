"""Evaluation without ROS: parameters, cells, the scorer's size bounds and Q_P of a path."""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path
import tracemalloc

import numpy as np
import pytest
import yaml

from hdrrt_ros.core.errors import InvalidParameterError
from hdrrt_ros.core.likeness import evaluate_likeness
from hdrrt_ros.core.synergies import SynergyCells
from hdrrt_ros.pipeline.error_codes import CodedError, ErrorCode
from hdrrt_ros.pipeline.evaluation import (DEFAULT_JOINT_NAMES, EvaluatorParams, load_cells,
                                           resampled_points, TrajectoryScorer)

REPO = Path(__file__).resolve().parents[2]
DEMONSTRATION = REPO / 'bags' / 'demonstrations' / '62_04_approach'


@pytest.fixture(scope='module')
def cells() -> SynergyCells:
    return load_cells('', len(DEFAULT_JOINT_NAMES))[0]


@pytest.fixture(scope='module')
def path() -> np.ndarray:
    from hdrrt_ros.io.demonstrations import load_trial
    return load_trial(DEMONSTRATION, joint_names=DEFAULT_JOINT_NAMES).q


def test_parameter_file_holds_the_defaults():
    from hdrrt_ros.robot.description import ARM_JOINTS, SIDES
    doc = yaml.safe_load((REPO / 'config' / 'evaluator.yaml').read_text())
    values = doc['evaluator']['ros__parameters']['evaluation']
    assert set(values) == {f.name for f in fields(EvaluatorParams)}
    assert EvaluatorParams(**values) == EvaluatorParams()
    assert DEFAULT_JOINT_NAMES == tuple(f'{s}_{j}' for s in SIDES for j in ARM_JOINTS)


def test_parameters_are_checked():
    with pytest.raises(InvalidParameterError, match='trajectory_topics'):
        EvaluatorParams(trajectory_topics=['bad topic'])
    with pytest.raises(InvalidParameterError, match='joint_names'):
        EvaluatorParams(joint_names=['a', 'a'])
    with pytest.raises(InvalidParameterError, match='resample_step'):
        EvaluatorParams(resample_step=0.0)
    with pytest.raises(InvalidParameterError, match='max_joint_names=4 is below the 12'):
        EvaluatorParams(max_joint_names=4)
    assert EvaluatorParams(raw_vertices=True).step is None


def test_scorer_scores_the_path_as_the_library(cells, path):
    scorer = TrajectoryScorer.from_params(cells, EvaluatorParams())
    report = scorer.score(path)
    assert 0.0 <= report.q_p <= 1.0 and report.q_p == evaluate_likeness(path, cells).q_p
    raw = TrajectoryScorer(cells, step=None).score(path)
    assert raw.q_p == evaluate_likeness(path, cells, step=None).q_p


def test_resampled_points_counts_the_pieces_of_delta_q(cells, path):
    length = evaluate_likeness(path, cells).length
    for step in (0.01, 0.05):
        n = resampled_points(path, step)          # sum over segments of ceil(l / δ_Q)
        assert length / step <= n <= length / step + path.shape[0]
    assert resampled_points(path, None) == path.shape[0] - 1
    assert resampled_points(np.array([[0.0] * 12, [1e300] * 12]), 0.01) == np.inf


def _refusal(call, *args) -> CodedError:
    with pytest.raises(CodedError) as info:
        call(*args)
    assert 'expected' in str(info.value)
    return info.value


def test_size_bounds_refuse_at_once_with_their_code(cells, path):
    scorer = TrajectoryScorer(cells, max_joint_names=64, max_points=1000, max_samples=100_000)
    scorer.check_size(12, 1000)
    err = _refusal(scorer.check_size, 80_000, 2)
    assert err.code is ErrorCode.INVALID_ROBOT_STATE and 'max_joint_names=64' in str(err)
    err = _refusal(scorer.check_size, 12, 1001)
    assert err.code is ErrorCode.INVALID_MOTION_PLAN and 'max_points=1000' in str(err)
    for what, q in [('one point', path[:1]), ('length 0', path[[0, 0, 0]])]:
        err = _refusal(scorer.score, q)
        assert err.code is ErrorCode.INVALID_MOTION_PLAN and 'path length 0' in str(err), what
    # a 2-point path of Δ rad resamples into ~Δ/δ_Q points: refused before resampling
    for delta in (1e6, 1e300, np.finfo(float).max):
        q = np.zeros((2, 12))
        q[1, 0] = delta
        tracemalloc.start()
        err = _refusal(scorer.score, q)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert err.code is ErrorCode.INVALID_MOTION_PLAN and 'max_samples=100000' in str(err)
        assert peak < 1_000_000, (delta, peak)      # nothing of the size of the path
    # the bound is on the samples, not on the points: a long path is refused, a short one not
    assert resampled_points(path, 0.01) < 100_000
    scorer.max_samples = int(resampled_points(path, 0.01)) - 1
    assert _refusal(scorer.score, path).code is ErrorCode.INVALID_MOTION_PLAN
    scorer.max_samples += 1
    assert scorer.score(path).q_p == evaluate_likeness(path, cells).q_p


def test_a_core_error_while_scoring_is_failure(cells, path):
    scorer = TrajectoryScorer(cells)
    err = _refusal(scorer.score, path[:, :5])          # wrong number of joints for the cells
    assert err.code is ErrorCode.FAILURE and 'cannot be scored' in str(err)


def test_timing_metrics_of_the_evaluator(tmp_path):
    from hdrrt_ros.pipeline.evaluation import (EvaluatorError, load_timing_model_file,
                                               score_timing)
    model = load_timing_model_file('')          # the shipped model
    assert load_timing_model_file('none') is None
    with pytest.raises(EvaluatorError, match='timing_model_file'):
        load_timing_model_file(str(tmp_path / 'missing.yaml'))
    t = np.linspace(0.0, 2.0, 201)
    x = 10 * (t / 2) ** 3 - 15 * (t / 2) ** 4 + 6 * (t / 2) ** 5
    q = np.outer(x, np.linspace(0.1, 1.2, 12))
    timing = score_timing(t, q, model)
    assert timing.duration == pytest.approx(2.0)
    assert timing.peak_to_mean_speed == pytest.approx(1.875, rel=1e-3)
    assert -1.0 <= timing.profile_correlation <= 1.0
    assert timing.demonstrated_duration_per_length == model.duration_per_length_range
    assert score_timing(t[:2], q[:2], model) is None        # too few points to time
    assert score_timing(t, np.zeros_like(q), model) is None  # at rest

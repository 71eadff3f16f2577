"""The scoring worker process: the same numbers and refusals as in-process, and restarts."""

from __future__ import annotations

from pathlib import Path
import threading

import numpy as np
import pytest

from hdrrt_ros.pipeline.error_codes import CodedError, ErrorCode
from hdrrt_ros.pipeline.evaluation import (DEFAULT_JOINT_NAMES, EvaluatorParams, load_cells,
                                           load_local_model, TrajectoryScorer)
from hdrrt_ros.pipeline.scoring import ScoringProcess

REPO = Path(__file__).resolve().parents[2]
DEMONSTRATION = REPO / 'bags' / 'demonstrations' / '62_04_approach'


@pytest.fixture(scope='module')
def scorer() -> TrajectoryScorer:
    cells, cells_path = load_cells('', len(DEFAULT_JOINT_NAMES))
    return TrajectoryScorer.from_params(cells, EvaluatorParams(),
                                        load_local_model(cells_path, len(DEFAULT_JOINT_NAMES)))


@pytest.fixture(scope='module')
def path() -> np.ndarray:
    from hdrrt_ros.io.demonstrations import load_trial
    return load_trial(DEMONSTRATION, joint_names=DEFAULT_JOINT_NAMES).q


def test_worker_scores_as_in_process_and_refuses_with_the_same_code(scorer, path):
    worker = ScoringProcess(scorer)
    try:
        report, local = worker.score(path)
        expected = scorer.score(path)
        assert report.q_p == expected.q_p and report.length == expected.length
        np.testing.assert_array_equal(report.segment_misalignment,
                                      expected.segment_misalignment)
        expected_local = scorer.score_local(path)
        assert (local is None) == (expected_local is None)
        if local is not None:
            assert local.q_l == expected_local.q_l
        with pytest.raises(CodedError) as err:
            worker.score(np.zeros((3, len(DEFAULT_JOINT_NAMES))))    # path length 0
        assert err.value.code is ErrorCode.INVALID_MOTION_PLAN and 'length 0' in str(err.value)
        # a new scorer (a parameter change) applies to the next path
        worker.set_scorer(TrajectoryScorer(scorer.cells, step=scorer.step, max_samples=2,
                                           model=scorer.model))
        with pytest.raises(CodedError, match='max_samples=2'):
            worker.score(path)
        # callers in several threads are served one at a time, each its own answer
        worker.set_scorer(scorer)
        answers: list[float] = []
        threads = [threading.Thread(target=lambda: answers.append(worker.score(path)[0].q_p))
                   for _ in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(timeout=300.0)
        assert answers == [expected.q_p] * 3
    finally:
        worker.close()
    assert worker.worker_pid() is None

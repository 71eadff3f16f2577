"""Helpers of hdrrt_validate: the AUC and the random path families."""

from __future__ import annotations

import numpy as np
import pytest

from hdrrt_ros.core.synergies import ZeroOrderSynergies
from hdrrt_ros.tools.validate import (_length, random_walk_path, report, roc_auc, Row,
                                      uniform_box_path)


def test_roc_auc_known_answers():
    assert roc_auc([2, 3], [0, 1]) == 1.0
    assert roc_auc([0, 1], [2, 3]) == 0.0
    assert roc_auc([1, 1], [1, 1]) == 0.5         # ties count one half
    assert roc_auc([1, 3], [2]) == 0.5
    assert np.isnan(roc_auc([], [1]))


def test_random_families_are_length_matched_and_in_the_box(rng):
    zo = ZeroOrderSynergies().fit(rng.normal(size=(500, 4)) * [1.0, 0.5, 0.2, 0.1])
    uni = uniform_box_path(zo, 3.0, rng)
    assert _length(uni) == pytest.approx(3.0)
    assert np.all(zo.in_box(uni))
    walk = random_walk_path(zo, zo.barycenter_, 1.0, 0.05, rng)
    assert _length(walk) == pytest.approx(1.0)
    assert walk.shape == (21, 4) and np.all(zo.in_box(walk))


def test_report_lists_both_indices_and_bars():
    rows = [Row('free_1s', 'human', 't', i, 1.0, 1.0, 0.2, 0.9) for i in range(3)]
    rows += [Row('free_1s', 'uniform_box', 't', i, 1.0, 1.0, 0.4, 0.1) for i in range(3)]
    rows += [Row('approach', 'human', 'd', 0, 1.0, 1.0, 0.3, 0.5),
             Row('approach', 'ompl:RRT', 'd', 1, 1.0, 1.0, 0.3, 0.2)]
    md, auc = report(rows, ['note'], 'T')
    assert auc[('free_1s', 'uniform_box', 'q_l')] == 1.0
    assert auc[('free_1s', 'uniform_box', 'q_p')] == 0.0
    assert auc[('approach', 'ompl', 'q_l')] == 1.0
    assert '| free_1s | uniform_box | 3 | 3 | 0.000 | 1.000 |' in md


def test_report_lists_each_term_of_the_local_index():
    rows = [Row('free_1s', 'human', 't', i, 1.0, 1.0, 0.2, 0.9, 0.5, 0.6, 0.7)
            for i in range(3)]
    rows += [Row('free_1s', 'random_walk', 't', i, 1.0, 1.0, 0.4, 0.1, 0.5, 0.1, 0.8)
             for i in range(3)]
    md, auc = report(rows, [], 'T')
    assert auc[('free_1s', 'random_walk', 'where')] == 0.5       # ties: no separation
    assert auc[('free_1s', 'random_walk', 'direction')] == 1.0
    assert auc[('free_1s', 'random_walk', 'turning')] == 0.0
    assert '| free_1s | random_walk | 0.500 | 1.000 | 0.000 |' in md

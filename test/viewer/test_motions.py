"""What the viewer plays: demonstrations with the human, planned trajectories, η and colours."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hdrrt_ros.core.likeness import evaluate_likeness
from hdrrt_ros.core.synergies import SynergyCells
from hdrrt_ros.viewer.motions import (ETA_ANCHORS, NAN_RGB, eta_colours, load_bag_motion,
                                      load_motions, sample_at, score_motion)

REPO = Path(__file__).resolve().parents[2]
DEMONSTRATIONS = REPO / 'bags' / 'demonstrations'


def test_a_demonstration_comes_with_the_human_arms_from_its_raw_bag():
    m = load_bag_motion(DEMONSTRATIONS / '62_04_approach')
    assert m.positions.shape == (307, 12) and m.times_s[0] == 0.0
    assert np.all(np.diff(m.times_s) > 0)
    assert m.human is not None and m.human.points.shape == (307, 6, 3)
    assert 1.3 < m.human.scale < 1.6                      # σ of the mapping report
    # forearm lengths of the subject's calibration (0.1995 m and 0.2026 m), ±1 cm
    forearm = np.linalg.norm(m.human.points[:, [2, 5]] - m.human.points[:, [1, 4]], axis=2)
    np.testing.assert_allclose(forearm.mean(axis=0), [0.1995, 0.2026], atol=0.01)


def test_planned_trajectories_load_every_case(planned_npz):
    motions = load_motions(planned_npz)
    assert [m.label for m in motions] == ['plan in C', 'plan in B_k']
    assert motions[1].duration_s == 3.0 and motions[0].positions.shape == (40, 12)


def test_eta_per_segment_is_the_likeness_breakdown(assets):
    m = load_bag_motion(DEMONSTRATIONS / '62_05_approach')
    scored = assets.scorer(m)
    cells = SynergyCells.load(REPO / 'config' / 'cells' / 'free_movements.npz')
    report = evaluate_likeness(m.positions, cells)
    np.testing.assert_allclose(scored.eta, report.segment_misalignment, rtol=0, atol=1e-12)
    assert abs(scored.q_p - report.q_p) < 1e-12
    still = score_motion(m.__class__('still', np.array([0.0, 1.0]), m.positions[[0, 0]],
                                     m.joint_names), cells, m.joint_names)
    assert np.isnan(still.q_p) and np.isnan(still.eta).all()


def test_eta_colours_run_from_green_through_yellow_to_red():
    colours = eta_colours([0.0, 0.5, 1.0, np.nan, -1.0, 2.0])
    assert [tuple(c) for c in colours[:3]] == [a[1] for a in ETA_ANCHORS]
    assert tuple(colours[3]) == NAN_RGB
    assert tuple(colours[4]) == ETA_ANCHORS[0][1] and tuple(colours[5]) == ETA_ANCHORS[-1][1]
    ramp = eta_colours(np.linspace(0.0, 1.0, 101)).astype(int)
    assert np.all(np.diff(ramp[:, 0] - ramp[:, 1]) >= 0)       # ever redder


def test_sample_at_clamps_and_interpolates():
    t = np.array([0.0, 1.0, 3.0])
    assert sample_at(t, -1.0) == (0, 0, 0.0) and sample_at(t, 5.0) == (2, 2, 0.0)
    assert sample_at(t, 2.0) == (1, 2, 0.5)


def test_the_human_is_the_one_the_robot_was_mapped_from(assets):
    # the mapping puts each tool flange at S_robot + σ (w − S_human): the figure's wrists,
    # shoulders and σ must reproduce the mapped robot's tools sample by sample
    for trial in ('62_04_approach', '62_23_approach'):
        m = load_bag_motion(DEMONSTRATIONS / trial)
        tools = assets.robot.points(m.positions, m.joint_names, ['left_tool0', 'right_tool0'])
        shoulders = assets.robot.points(m.positions[:1], m.joint_names,
                                        ['left_shoulder_link', 'right_shoulder_link'])[0]
        for k, wrist in ((0, 2), (1, 5)):
            target = shoulders[k] + m.human.scale * (m.human.points[:, wrist]
                                                     - m.human.points[:, 3 * k])
            np.testing.assert_allclose(target, tools[:, k], atol=1e-5)

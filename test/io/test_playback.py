"""The plan of a replay without ROS: options, topic selection, window, offered QoS."""

from __future__ import annotations

from pathlib import Path

import pytest

from hdrrt_ros.io.playback import (DEFAULT_WAIT_FOR_SUBSCRIBERS_S, iter_serialized, plan_replay,
                                   ReplayError, ReplayOptions)

REPO = Path(__file__).resolve().parents[2]
BAG = REPO / 'bags' / 'raw' / '62_01'
TRACKERS = tuple(f'/tracker/{s}_{p}' for s in ('left', 'right') for p in ('wrist', 'elbow'))
NS = 1_000_000_000


def test_plan_selects_topics_and_window():
    plan = plan_replay(BAG, ReplayOptions(topics=('/glove/left', '/tracker/left_wrist'),
                                          start_offset_s=2.0, duration_s=0.5))
    assert [t.name for t in plan.topics] == ['/glove/left', '/tracker/left_wrist']
    assert [t.count for t in plan.topics] == [1082, 1082]
    assert all(len(t.offered) == 1 for t in plan.topics)
    assert plan.start_ns - plan.bag_start_ns == 2 * NS and plan.stop_ns - plan.start_ns == NS // 2
    assert {t.name for t in plan_replay(BAG, ReplayOptions()).topics} == {
        *TRACKERS, '/glove/left', '/glove/right'}
    window = list(iter_serialized(plan))
    assert len(window) == 2 * 60 and all(plan.start_ns <= t < plan.stop_ns for _, t, _ in window)
    assert [t for _, t, _ in window] == sorted(t for _, t, _ in window)


def test_options_are_checked():
    assert ReplayOptions().wait_for_subscribers_s == DEFAULT_WAIT_FOR_SUBSCRIBERS_S > 0
    with pytest.raises(ReplayError, match='--rate: 0'):
        ReplayOptions(rate=0)
    with pytest.raises(ReplayError, match='--wait-for-subscribers: -1'):
        ReplayOptions(wait_for_subscribers_s=-1)
    with pytest.raises(ReplayError, match='no message to play'):
        plan_replay(BAG, ReplayOptions(start_offset_s=60.0))

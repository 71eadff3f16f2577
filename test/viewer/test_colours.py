"""The paths in the scene are coloured by their per-segment η (read from the scene state)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hdrrt_ros.viewer.app import MotionViewer
from hdrrt_ros.viewer.motions import eta_colours, load_bag_motion

REPO = Path(__file__).resolve().parents[2]
DEMONSTRATIONS = REPO / 'bags' / 'demonstrations'


def _scene_colours(viewer: MotionViewer, node: str) -> np.ndarray:
    """Colours of a line-segments node as the server's scene state holds them (sent to clients)."""
    buffer = viewer.server._websock_server._broadcast_buffer
    with buffer.buffer_lock:
        messages = list(buffer.message_from_id.values())
    found = [m for m in messages if getattr(m, 'name', None) == node
             and type(m).__name__ == 'LineSegmentsMessage']
    assert found, f'no line segments {node!r} in the scene'
    colours = np.asarray(found[-1].props.colors)
    updates = [m for m in messages if type(m).__name__ == 'SceneNodeUpdateMessage'
               and m.name == node and 'colors' in m.updates]
    if updates:
        colours = np.asarray(updates[-1].updates['colors'])
    return colours.reshape(-1, 2, 3)


def test_path_colours_follow_the_per_segment_eta(assets):
    motion = assets.scorer(load_bag_motion(DEMONSTRATIONS / '62_04_approach'))
    eta = motion.eta
    assert np.nanmax(eta) - np.nanmin(eta) > 0.2                 # a path with contrast
    with MotionViewer(assets.robot, assets.scene_primitives, port=0) as viewer:
        viewer.add_motion(motion)
        for frame in ('left_tool0', 'right_tool0'):
            colours = _scene_colours(viewer, f'/motion_0/path/{frame}')
            assert colours.shape == (len(motion.times_s) - 1, 2, 3)
            np.testing.assert_array_equal(colours[:, 0], colours[:, 1])
            np.testing.assert_array_equal(colours[:, 0], eta_colours(eta))
            np.testing.assert_array_equal(viewer.path_colours(0, frame), eta_colours(eta))
            redness = colours[:, 0, 0].astype(int) - colours[:, 0, 1].astype(int)
            ok = ~np.isnan(eta)
            order = np.argsort(eta[ok], kind='stable')
            assert np.all(np.diff(redness[ok][order]) >= -1)     # redder as η grows (±rounding)
            assert redness[ok][order][-1] - redness[ok][order][0] > 100

r"""``hdrrt_view``: see demonstrations and planned paths move, in a browser 3D scene.

Usage::

    hdrrt_view SOURCE... [--layout side|overlay] [--geometry visual|collision|both]
               [--host 127.0.0.1] [--port 8080]
    hdrrt_view --live [--topic /planner/planned_trajectory]... [SOURCE...]
    hdrrt_view SOURCE... --html OUT.html          # one self-contained file, no server
    hdrrt_view SOURCE... --mcap OUT_DIR           # Foxglove/Lichtblick: one .mcap per motion

A SOURCE is a mapped or demonstration bag directory (e.g.
``bags/demonstrations/62_04_approach``: the robot motion, and the human's
arms from the raw tracker bag it was mapped from) or the ``trajectories.npz``
that ``dual_arm_demo`` writes (every planned trajectory in it). Several
sources play side by side, or overlaid with ``--layout overlay``. Each path
is coloured by its per-segment η (Eq. 8 of [1]; green along the human
synergies, red against them) and labelled with Q_P.

The server binds to 127.0.0.1 unless ``--host`` says otherwise; the command
prints the address and serves until Ctrl-C. ``--live`` subscribes to the
planner's ``/planner/planned_trajectory`` (or the ``--topic`` given) and shows
each trajectory when it arrives; only this mode loads rclpy.

Exit codes: 0 on success (or Ctrl-C), 1 when a source cannot be read, 2 on
bad arguments.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import re
import sys
from typing import Sequence

__all__ = ['main']


def _safe(label: str) -> str:
    return re.sub(r'[^A-Za-z0-9_.-]+', '_', label).strip('_') or 'motion'


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_view`` console script."""
    from ..viewer.app import GEOMETRY_MODES, LAYOUTS
    from ..viewer.live import DEFAULT_TOPIC
    ap = argparse.ArgumentParser(prog='hdrrt_view', description=__doc__.split('\n\n')[0])
    ap.add_argument('sources', nargs='*', help='bag directories or trajectories.npz files')
    ap.add_argument('--live', action='store_true',
                    help=f'show trajectories published on --topic (default {DEFAULT_TOPIC})')
    ap.add_argument('--topic', action='append', default=None,
                    help='JointTrajectory topic for --live (repeatable)')
    ap.add_argument('--layout', choices=LAYOUTS, default='side')
    ap.add_argument('--geometry', choices=GEOMETRY_MODES, default='visual')
    ap.add_argument('--host', default='127.0.0.1', help='address to bind (default loopback)')
    ap.add_argument('--port', type=int, default=8080, help='port (next free one if taken)')
    ap.add_argument('--fps', type=float, default=30.0, help='playback/recording frame rate')
    ap.add_argument('--scene', default=None, help='task scene YAML (default: assembly task)')
    ap.add_argument('--cells', default=None, help='synergy cells .npz (default: shipped)')
    ap.add_argument('--no-score', action='store_true', help='do not compute η and Q_P')
    ap.add_argument('--html', default=None, metavar='OUT.html',
                    help='write a self-contained HTML viewer and exit')
    ap.add_argument('--mcap', default=None, metavar='OUT_DIR',
                    help='write one Foxglove-ready .mcap per motion into OUT_DIR and exit')
    args = ap.parse_args(argv)
    if not args.sources and not args.live:
        ap.error('give at least one SOURCE, or --live')
    if args.live and (args.html or args.mcap):
        ap.error('--live serves a page; it cannot be combined with --html or --mcap')
    if not args.fps > 0:
        ap.error('--fps must be > 0')
    from ..viewer.motions import load_motions
    from ..viewer.session import load_assets, view, write_viewer_html
    assets = load_assets(args.scene, args.cells, score=not args.no_score)
    try:
        motions = []
        for s in args.sources:
            motions.extend(load_motions(s))
    except (OSError, ValueError, KeyError) as err:
        print(f'hdrrt_view: cannot read a source: {err}', file=sys.stderr)
        return 1
    if assets.scorer is not None:
        motions = [assets.scorer(m) for m in motions]
    for m in motions:
        q_p = 'n/a' if m.q_p != m.q_p else f'{m.q_p:.3f}'
        print(f'{m.label}: {len(m.times_s)} samples, {m.duration_s:.2f} s, Q_P {q_p}'
              + (', with the human' if m.human is not None else ''))
    if args.html:
        out = write_viewer_html(args.html, motions, assets=assets, layout=args.layout,
                                geometry=args.geometry, fps=args.fps)
        print(f'viewer: {out} (open it in a browser; no server needed)')
        return 0
    if args.mcap:
        from ..viewer.foxglove import write_mcap
        urdf = assets.urdf_path.read_text(encoding='utf-8')
        for m in motions:
            out = write_mcap(Path(args.mcap) / f'{_safe(m.label)}.mcap', m, assets.robot, urdf)
            print(f'mcap: {out}')
        return 0
    viewer = view(motions, assets=assets, host=args.host, port=args.port, layout=args.layout,
                  geometry=args.geometry, fps=args.fps)
    live = None
    if args.live:
        from ..viewer.live import LiveTrajectories
        live = LiveTrajectories(viewer, args.topic or [DEFAULT_TOPIC], scorer=assets.scorer,
                                on_motion=lambda topic, m: print(
                                    f'{topic}: showing {m.label} ({len(m.times_s)} points)',
                                    flush=True)).start()
        print(f'live: listening on {", ".join(live.topics)}', flush=True)
    print(f'hdrrt_view: serving {viewer.url} (Ctrl-C to stop)', flush=True)
    try:
        viewer.serve_forever()
    finally:
        if live is not None:
            live.close()
    return 0


if __name__ == '__main__':
    sys.exit(main())

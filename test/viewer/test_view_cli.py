"""The ``hdrrt_view`` command: HTML and MCAP files, bad arguments, no rclpy outside live mode."""

from __future__ import annotations

import os
from pathlib import Path
import subprocess
import sys

from hdrrt_ros.tools import view

REPO = Path(__file__).resolve().parents[2]
DEMO = REPO / 'bags' / 'demonstrations' / '62_04_approach'


def test_html_and_mcap_files_of_a_demonstration_and_planned_paths(tmp_path, capsys, planned_npz):
    html = tmp_path / 'v.html'
    assert view.main([str(DEMO), str(planned_npz), '--html', str(html)]) == 0
    text = html.read_text(encoding='utf-8')
    assert '__VISER_EMBED_DATA__' in text and len(text) > 100_000
    out = capsys.readouterr().out
    assert f'viewer: {html}' in out and '62_04_approach: 307 samples' in out
    assert 'with the human' in out and 'plan in B_k' in out
    assert view.main([str(DEMO), '--mcap', str(tmp_path / 'mcap')]) == 0
    assert (tmp_path / 'mcap' / '62_04_approach.mcap').stat().st_size > 10_000


def test_bad_arguments_and_sources(tmp_path, capsys):
    for argv in ([], ['--live', '--html', 'x.html'], [str(DEMO), '--fps', '0']):
        try:
            view.main(argv)
        except SystemExit as exc:
            assert exc.code == 2, argv
        else:
            raise AssertionError(f'{argv} did not exit')
    (tmp_path / 'notes.txt').write_text('x')
    assert view.main([str(tmp_path / 'notes.txt'), '--no-score', '--html',
                      str(tmp_path / 'v.html')]) == 1
    assert 'cannot read a source' in capsys.readouterr().err


def test_viewer_modules_do_not_load_rclpy():
    code = ('import sys; import hdrrt_ros.viewer, hdrrt_ros.viewer.app, '
            'hdrrt_ros.viewer.foxglove, hdrrt_ros.viewer.headless, hdrrt_ros.viewer.live, '
            'hdrrt_ros.tools.view; '
            "assert 'rclpy' not in sys.modules, 'rclpy loaded'")
    done = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=120, env=dict(os.environ), check=False)
    assert done.returncode == 0, done.stderr

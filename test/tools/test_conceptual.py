"""The Table I console tool end to end (short runs, fresh processes)."""

from __future__ import annotations

import csv

from hdrrt_ros.tools.conceptual import main


def test_table_writes_csv_and_markdown(tmp_path):
    rc = main(['table', '--runs', '2', '--time-limit', '1', '--out', str(tmp_path),
               '--quiet'])
    assert rc == 0
    rows = list(csv.DictReader((tmp_path / 'table1.csv').open()))
    assert [r['case'] for r in rows].count('HD-RRT*') == 2
    assert [r['case'] for r in rows].count('RRTstar (OMPL)') == 2
    for r in rows:
        if r['solved'] == 'True':
            assert r['dense_valid'] == 'True'
            assert float(r['path_length']) <= float(r['joint_movement']) + 1e-9
    md = (tmp_path / 'table1.md').read_text()
    assert 'sha256' in md and 'HD-RRT* (paper, Table I)' in md


def test_bad_scenario_is_a_clear_error(tmp_path, capsys):
    bad = tmp_path / 'bad.yaml'
    bad.write_text('name: x\n')
    assert main(['table', '--scenario', str(bad), '--runs', '1', '--out', str(tmp_path)]) == 2
    assert 'robot.type: missing' in capsys.readouterr().err

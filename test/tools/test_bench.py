"""The Tables II/III benchmark runner: a tiny run end to end, resume, determinism, case f/c.

The OMPL cases, the artificial path and (in the small suite) HD-RRT* in C
and B_k run with iteration budgets, each OMPL run in a fresh process.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
from pathlib import Path
import shutil
import sys

import numpy as np
import pytest

from hdrrt_ros.core.metrics import path_length
from hdrrt_ros.pipeline.planning import PlanningConfig, PlanningPipeline
from hdrrt_ros.tools import bench
from hdrrt_ros.tools.runs import dense_path_valid, read_jsonl, run_jobs

REPO = Path(__file__).resolve().parents[2]
ITERATIONS = 30
# the same fields for the same seed; times (and messages quoting them) differ
_SAME = ('case', 'run', 'seed', 'status', 'solved', 'iterations', 'tree_size', 'path_length',
         'joint_movement', 'cost', 'human_likeness', 'waypoints', 'dimension', 'space')


def _same(a, b) -> bool:
    return all(getattr(a, f) == getattr(b, f)
               or (isinstance(getattr(a, f), float) and np.isnan(getattr(a, f))
                   and np.isnan(getattr(b, f))) for f in _SAME)


@pytest.fixture(scope='module')
def tiny(tmp_path_factory):
    """Two runs of e) and of OMPL RRTConnect in C on the local pool."""
    out = tmp_path_factory.mktemp('bench')
    rc = bench.main(['--cases', 'e,RRTConnect', '--runs', '2', '--iterations',
                     str(ITERATIONS), '--out', str(out), '--quiet'])
    assert rc == 0
    return out


@pytest.fixture(scope='module')
def pipeline():
    return PlanningPipeline()


def test_tiny_run_writes_every_output(tiny):
    rows = list(csv.DictReader((tiny / 'runs.csv').open()))
    assert [(r['case'], r['run']) for r in rows] == [
        ('e', '0'), ('e', '1'), ('RRTConnect', '0'), ('RRTConnect', '1')]
    for column in ('time_to_first_solution_s', 'planning_time_s', 'path_length',
                   'joint_movement', 'cost', 'unit_cost', 'tree_growing_success',
                   'human_likeness', 'solved', 'dense_valid', 'seed', 'space', 'dimension'):
        assert column in rows[0]
    assert 'progress' not in rows[0]
    for r in rows:
        assert r['tree_growing_success'] == 'nan'          # no extend step: n/a
        if r['solved'] == 'True':
            assert r['dense_valid'] == 'True'
            assert 0.0 <= float(r['human_likeness']) <= 1.0
        if r['case'] != 'f':
            assert int(r['iterations']) <= ITERATIONS + 1
    assert {r['space'] for r in rows if r['case'] == 'RRTConnect'} == {'C'}
    e_space = {r['space'] for r in rows if r['case'] == 'e'}
    assert len(e_space) == 1 and e_space.pop().startswith('B_')
    summary = list(csv.DictReader((tiny / 'summary.csv').open()))
    assert {s['metric'] for s in summary} >= {'human_likeness', 'time_to_first_solution_s',
                                              'cost', 'tree_growing_success'}
    md = (tiny / 'tables.md').read_text()
    for f in (REPO / 'config/assembly_task.yaml', REPO / 'config/cells/free_movements.npz'):
        assert hashlib.sha256(f.read_bytes()).hexdigest() in md
    assert 'e) RRT (OMPL) in B_k' in md and 'Q_P' in md
    for png in ('box_qp.png', 'box_time_first_solution.png', 'cost_over_time.png'):
        assert (tiny / png).read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


def test_resume_skips_finished_runs_and_reruns_are_identical(tiny, tmp_path, capsys):
    out = tmp_path / 'resume'
    shutil.copytree(tiny, out)
    original = {r.key: r for r in read_jsonl(out / 'runs.jsonl')}
    lines = (out / 'runs.jsonl').read_text().splitlines()
    kept = [ln for ln in lines if json.loads(ln)['case'] != 'e' or json.loads(ln)['run'] == 0]
    assert len(kept) == len(lines) - 1
    # a crash while writing leaves a torn last line: it is dropped and its run redone
    (out / 'runs.jsonl').write_text('\n'.join(kept) + '\n{"case": "e", "ru')
    args = ['--cases', 'e,RRTConnect', '--runs', '2', '--iterations', str(ITERATIONS),
            '--out', str(out), '--quiet']
    assert bench.main(args) == 2                           # refuses to overwrite
    assert '--resume' in capsys.readouterr().err
    assert bench.main(args + ['--resume']) == 0
    assert '1 runs to do (3 already in' in capsys.readouterr().err
    again = {r.key: r for r in read_jsonl(out / 'runs.jsonl')}
    assert again.keys() == original.keys()
    for key, rec in original.items():
        assert _same(rec, again[key]), key
    # other settings than the interrupted run's are refused
    assert bench.main(args[:-1] + ['--resume', '--iterations', '31']) == 2


def test_artificial_path_leaves_the_box_and_is_collision_free(pipeline):
    q_start, q_goal = pipeline.default_query()
    cost = bench.scoring_cost(pipeline, q_start, q_goal)
    found = bench.artificial_path(pipeline, cost, q_start, q_goal)
    assert found.q_m is not None
    assert not pipeline.cells.zero_order_.in_box(found.q_m)

    np.testing.assert_array_equal(found.path[[0, -1]], np.stack([q_start, q_goal]))
    assert cost.path(found.path).valid                     # certified motions
    assert dense_path_valid(found.path, cost.states_valid, 0.005)
    # the case-f record: the same path again (deterministic search), scored
    record = bench.run_artificial({'case': 'f', 'run': 0}, pipeline)
    assert record.solved and record.dense_valid and record.waypoints == 3
    assert record.path_length == path_length(found.path)
    assert record.outside_box > 0 and 0 <= record.human_likeness <= 1
    assert np.isfinite(record.cost) and np.isnan(record.planning_time_s)


def test_case_c_subspace_is_4d_and_not_b_k(pipeline):
    pooled = PlanningPipeline(bench.pooled_config(PlanningConfig()))
    assert pooled.subspace.dim == 4
    assert {t.name for t in pooled.trials} > {'62_01', '62_14', '62_18'}
    basis_c, basis_e = pooled.subspace.basis, pipeline.subspace.basis
    # projectors onto the two spans differ (not only a different k)
    k = min(basis_c.shape[1], basis_e.shape[1])
    p_c, p_e = basis_c[:, :k] @ basis_c[:, :k].T, basis_e[:, :k] @ basis_e[:, :k].T
    assert np.linalg.norm(p_c - p_e) > 0.1
    assert not np.allclose(pooled.subspace.origin, pipeline.subspace.origin)


def test_bad_case_is_a_clear_error(tmp_path, capsys):
    assert bench.main(['--cases', 'a,zz', '--out', str(tmp_path)]) == 2
    assert "unknown cases ['zz']" in capsys.readouterr().err


def _ray():
    extra = os.environ.get('HDRRT_RAY_PATH')       # e.g. a pip --target folder
    if extra and extra not in sys.path:
        sys.path.append(extra)
    try:
        import ray
    except ImportError:
        return None
    return ray


def test_ray_backend_matches_the_local_pool(tiny, monkeypatch):
    ray = _ray()
    if ray is None:
        pytest.skip('ray is not importable (optional extra: pip install ".[ray]")')
    # Ray's workers are new interpreters: they need the package and Ray on their path
    paths = [str(REPO), os.environ.get('HDRRT_RAY_PATH', ''), os.environ.get('PYTHONPATH', '')]
    monkeypatch.setenv('PYTHONPATH', os.pathsep.join(p for p in paths if p))
    local = {r.key: r for r in read_jsonl(tiny / 'runs.jsonl') if r.case == 'e'}
    # one job keeps the test short: run 1 of e) (seed 2), against the pool's run 1
    jobs = bench.make_jobs(['e'], 2, iterations=ITERATIONS)[1:]
    # run_jobs starts a Ray instance of its own (address 'local', own temporary directory
    # and namespace: never another instance on the machine, whatever RAY_ADDRESS says),
    # within a bounded time, and stops it at the end
    monkeypatch.delenv('RAY_ADDRESS', raising=False)
    try:
        got = []
        refs = run_jobs(bench.run_case, jobs, progress=False, ray_address='local',
                        processes=2, on_record=got.append, timeout_s=120.0,
                        ray_start_timeout_s=120.0)
        assert [r.key for r in refs] == [r.key for r in got] == [('e', 1)]
        for r in refs:
            assert _same(r, local[r.key]), r.key
        assert not ray.is_initialized()
    finally:
        if ray.is_initialized():
            ray.shutdown()


def test_small_suite_solves_a_b_and_f_with_valid_paths(tmp_path):
    # The CI run: N = 2, short deterministic budgets (1300 iterations: 3-6 s per run
    # here), seeds 2 and 3; a), b) and f) must succeed and every path pass the runner's own
    # dense re-check from start to goal (dense_valid); planners that find nothing would be
    # reported in the tables, not failed
    out = tmp_path / 'small'
    assert bench.main(['--cases', 'a,b,f', '--runs', '2', '--seed0', '2', '--iterations',
                       '1300', '--out', str(out), '--quiet']) == 0
    records = read_jsonl(out / 'runs.jsonl')
    assert sorted((r.case, r.run) for r in records) == [('a', 0), ('a', 1), ('b', 0),
                                                        ('b', 1), ('f', 0)]
    for r in records:
        assert r.solved and r.dense_valid, (r.case, r.run, r.message)
        assert 0.0 <= r.human_likeness <= 1.0 and r.path_length > 0.0
    assert {r.dimension for r in records if r.case == 'a'} == {12}
    assert {r.dimension for r in records if r.case == 'b'} == {6}
    table = (out / 'tables.md').read_text()
    assert 'a) HD-RRT* in C' in table and 'b) HD-RRT* in B_k' in table
    # the anytime summary: best cost at the first solution, at 10 s and at the end
    assert 'Anytime' in table
    summaries = {s.case: s for s in bench.anytime_summary(records)}
    assert set(summaries) == {'a', 'b'}                   # f) is not planned
    for s in summaries.values():
        ends = [r.planner_cost for r in records if r.case == s.case]
        # the last progress sample is the tree's cost (edge costs summed as the edges were
        # made, plus the connectors); planner_cost is Eq. (1) evaluated again on the returned
        # path: the two evaluations differ (1.1e-8 relative measured for b) on this task)
        assert np.allclose(s.final, ends, rtol=1e-6)
        assert np.all(s.final <= s.first + 1e-12) and np.all(s.improvement >= -1e-12)
        known = np.isfinite(s.at_checkpoint)
        assert np.all(s.at_checkpoint[known] >= s.final[known] - 1e-12)


def test_likeness_row_is_scored_with_the_held_out_split(tmp_path):
    # HD-RRT* + likeness in C: iteration budgets (tree, then the smoothing's own steps), its
    # path passes the dense re-check and Q_L comes from the held-out model of the header
    out = tmp_path / 'likeness'
    assert bench.main(['--cases', 'a+likeness', '--runs', '1', '--seed0', '3',
                       '--iterations', '400', '--out', str(out), '--quiet']) == 0
    (r,) = read_jsonl(out / 'runs.jsonl')
    assert r.solved and r.dense_valid, r.message
    assert 'smoothed for Q_L' in r.message and 0.0 <= r.local_likeness <= 1.0
    settings = json.loads((out / 'settings.json').read_text())
    assert settings['likeness_model'] == bench.LIKENESS_SCORING_MODEL
    assert 'free_movements_likeness_score.npz' in (out / 'tables.md').read_text()
    assert bench.anytime_summary([r]) == []


def test_merge_writes_one_table_of_separate_folders(tiny, tmp_path, capsys):
    lines = (tiny / 'runs.jsonl').read_text().splitlines()
    parts = []
    for case in ('e', 'RRTConnect'):
        part = tmp_path / case
        part.mkdir()
        shutil.copy(tiny / 'settings.json', part / 'settings.json')
        (part / 'runs.jsonl').write_text(
            '\n'.join(ln for ln in lines if json.loads(ln)['case'] == case) + '\n')
        parts.append(str(part))
    out = tmp_path / 'merged'
    assert bench.main(['--merge', *parts, '--out', str(out)]) == 0
    table = (out / 'tables.md').read_text()
    assert 'e) RRT (OMPL) in B_k' in table and 'RRTConnect (OMPL) in C' in table
    assert all(f'`{p}`' in table for p in parts) and 'e ×2' in table
    merged = list(csv.DictReader((out / 'runs.csv').open()))
    assert [(r['case'], r['run']) for r in merged] == [
        ('e', '0'), ('e', '1'), ('RRTConnect', '0'), ('RRTConnect', '1')]
    capsys.readouterr()
    # the same case twice, or runs of another scene, are refused with the reason
    assert bench.main(['--merge', parts[0], parts[0], '--out', str(out)]) == 2
    assert 'is in both' in capsys.readouterr().err
    settings = json.loads((tiny / 'settings.json').read_text())
    settings['scene_sha256'] = '0' * 64
    (Path(parts[1]) / 'settings.json').write_text(json.dumps(settings))
    assert bench.main(['--merge', *parts, '--out', str(out)]) == 2
    assert 'one scene' in capsys.readouterr().err


def test_paired_simplify_run_measures_both_rows_like_separate_runs(tiny, tmp_path, capsys):
    """Measure the raw and the '+simplify' row with one run per seed.

    The raw row equals an unpaired run of the same seed; the simplified one is
    no longer than it.
    """
    out = tmp_path / 'paired'
    args = ['--cases', 'RRTConnect,RRTConnect+simplify', '--runs', '2', '--iterations',
            str(ITERATIONS), '--out', str(out), '--quiet']
    assert bench.main(args) == 0
    assert '2 runs to do (0 already in' in capsys.readouterr().err
    records = {r.key: r for r in read_jsonl(out / 'runs.jsonl')}
    assert set(records) == {(c, i) for c in ('RRTConnect', 'RRTConnect+simplify')
                            for i in (0, 1)}
    separate = {r.key: r for r in read_jsonl(tiny / 'runs.jsonl')}
    assert any(r.solved for r in separate.values() if r.case == 'RRTConnect')
    for i in (0, 1):
        raw, simple = records[('RRTConnect', i)], records[('RRTConnect+simplify', i)]
        assert _same(raw, separate[('RRTConnect', i)])
        assert (raw.seed, raw.iterations, raw.solved) == \
            (simple.seed, simple.iterations, simple.solved)
        if not raw.solved:
            continue
        assert raw.dense_valid and simple.dense_valid
        assert raw.time_to_first_solution_s == simple.time_to_first_solution_s
        assert simple.path_length <= raw.path_length + 1e-9
        assert raw.planning_time_s <= simple.planning_time_s
        assert np.isnan(raw.trajectory_duration) and simple.trajectory_duration > 0
    # half a pair (the raw row missing) is measured again whole, without duplicates
    lines = (out / 'runs.jsonl').read_text().splitlines()
    kept = [ln for ln in lines if (json.loads(ln)['case'], json.loads(ln)['run'])
            != ('RRTConnect', 1)]
    (out / 'runs.jsonl').write_text('\n'.join(kept) + '\n')
    assert bench.main(args + ['--resume']) == 0
    assert '1 runs to do (1 already in' in capsys.readouterr().err
    keys = [r.key for r in read_jsonl(out / 'runs.jsonl')]
    assert sorted(keys) == sorted(records) and len(keys) == len(set(keys))
    for key, rec in records.items():
        assert _same(rec, {r.key: r for r in read_jsonl(out / 'runs.jsonl')}[key]), key

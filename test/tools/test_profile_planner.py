"""The HD-RRT* profile of the assembly task (hdrrt_profile): shares and first solutions."""

from __future__ import annotations

import json
import math

from hdrrt_ros.tools import profile_planner


def test_profile_run_shares_add_up_and_count_scene_points():
    parts = profile_planner.profile_run('B_k', iterations=25, step_size=0.6, resolution=0.1,
                                        path_tolerance=0.005, seed=3)
    assert parts.iterations == 25 and parts.tree_size >= 1
    assert set(parts.seconds) == set(profile_planner.PARTS)
    assert all(v >= 0.0 for v in parts.seconds.values())
    assert math.isclose(sum(parts.share(p) for p in profile_planner.PARTS), 1.0, rel_tol=1e-6)
    # every step of the planner's logic is timed (25 iterations sample, steer and wire)
    steps = ('sampling', 'nearest', 'steering', 'choose_parent')
    assert all(parts.seconds[p] > 0.0 for p in steps)
    assert parts.scene_points > 25 and parts.seconds['scene'] > 0.0
    text = profile_planner.format_parts(parts)
    assert 'it/s' in text and 'planner: rewiring' in text and 'against scene queries' in text


def test_main_writes_the_report(tmp_path, capsys):
    out = tmp_path / 'profile.json'
    assert profile_planner.main(['--space', 'B_k', '--profile-iterations', '10', '--seeds', '1',
                                 '--time-limit', '0.5', '--json', str(out)]) == 0
    text = capsys.readouterr().out
    assert 'scene queries' in text and 'first solutions' in text
    report = json.loads(out.read_text())
    entry = report['spaces']['B_k']
    assert entry['profile']['iterations'] == 10
    assert entry['summary']['runs'] == 1 and len(entry['runs']) == 1


def test_main_passes_planner_parameters_and_compares_a_planner(tmp_path, capsys):
    out = tmp_path / 'profile.json'
    assert profile_planner.main(['--space', 'C', '--profile-iterations', '0', '--seeds', '2',
                                 '--time-limit', '2', '--param', 'bidirectional=true',
                                 '--param', 'goal_bias=0.1', '--compare-planner',
                                 'RRTConnect', '--json', str(out)]) == 0
    text = capsys.readouterr().out
    assert 'HDRRTstar / RRTConnect' in text and 'HD-RRT* in [1]: 1.35 s' in text
    assert text.count('HD-RRT* in [1]') == 1          # not on RRTConnect's line
    report = json.loads(out.read_text())
    assert report['planner_params'] == {'bidirectional': True, 'goal_bias': 0.1}
    entry = report['spaces']['C']
    for key in ('summary', 'summary_RRTConnect'):
        s = entry[key]
        assert s['runs'] == 2 and 0.0 <= s['within_1s'] <= 1.0
        assert s['dense_valid'] == round(s['success'] * s['runs'])
    assert math.isfinite(entry['median_ratio']) or entry['summary']['success'] < 1
    assert profile_planner.main(['--param', 'no_such=1']) == 2
    assert 'unknown parameter' in capsys.readouterr().err
    assert profile_planner.main(['--param', 'goal_bias']) == 2


def test_iteration_work_is_recorded_and_replayed_three_ways():
    work, setup = profile_planner.record_iteration_work(
        'C', iterations=20, step_size=1.0, resolution=0.1, path_tolerance=0.005, seed=0)
    assert len(work.calls) == len(work.gradient_points) == 20
    # before the first solution (seed 0: after 79 iterations) every iteration steers and
    # evaluates its extension motion
    assert all(len(calls) >= 1 for calls in work.calls)
    ab = profile_planner.iteration_work_ab(work, setup, repeats=1)
    assert ab['iterations'] == 20 and ab['motions_per_iteration'] >= 1.0
    assert ab['motions_calls_per_iteration'] <= ab['motions_per_iteration']
    assert all(us > 0.0 for us in ab['us_per_iteration'].values())
    # the same costs and gradients whichever way they are computed
    assert ab['max_rel_cost_difference'] <= 1e-12
    assert ab['max_rel_gradient_difference'] <= 1e-12


def test_polyline_ab_replays_the_calls_with_the_kernel_and_numpy(capsys):
    work, setup = profile_planner.record_iteration_work(
        'C', iterations=15, step_size=1.0, resolution=0.1, path_tolerance=0.005, seed=0)
    assert setup.field.polyline_backend == 'kernel'
    ab = profile_planner.polyline_ab(work, setup, repeats=1)
    assert ab['iterations'] == 15 and ab['calls'] >= 15 and ab['segments'] > 300
    assert set(ab['us_per_call']) == {'v_paths', 'closest', 'v', 'iteration'}
    assert all(ab['us_per_call'][mode][b] > 0.0 for mode in ('v_paths', 'v', 'iteration')
               for b in ('kernel', 'numpy'))
    # the same numbers from both (batches: bit for bit on gemm-summing BLAS; rounding else)
    agree = ab['agreement']
    assert agree['v_paths'] <= 1e-12 and agree['v'] <= 1e-12 and agree['iteration'] <= 1e-9
    assert agree['closest'] <= 1e-12 and agree['v_paths_bit_equal'] > 0.5
    assert profile_planner.main(['--space', 'C', '--profile-iterations', '0', '--seeds', '0',
                                 '--polyline-ab-iterations', '5']) == 0
    assert 'v_paths' in capsys.readouterr().out

"""The committed bags, cells and tables equal a fresh regeneration from data/mocap."""

from __future__ import annotations

from pathlib import Path

import yaml

from hdrrt_ros.capture.bvh import bvh_files, bvh_name
from hdrrt_ros.io.bags import read_custom_metadata
from hdrrt_ros.tools import regenerate
from hdrrt_ros.tools.regenerate import compare_trees, DEMONSTRATIONS

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / 'data' / 'mocap'
#: Regenerated in full by the test (the whole data set takes minutes): a demonstration
#: (whole trial and approach), the free movement of subject 62, a same-operator free
#: movement and a subject-79 free movement.
SUBSET = ('62_04', '62_22', '62_12', '79_08')
BAG_STEPS = ('calibration', 'raw', 'mapped', 'demonstrations')


def _trials() -> list[str]:
    return sorted(Path(bvh_name(f)).stem for f in bvh_files(DATA))


def test_committed_bags_of_a_subset_equal_a_fresh_regeneration(tmp_path):
    (tmp_path / 'bags').mkdir()
    failures = regenerate.regenerate(DATA, tmp_path, trials=SUBSET, steps=BAG_STEPS,
                                     log=lambda line: None)
    assert failures == []
    assert sorted(p.name for p in (tmp_path / 'bags' / 'demonstrations').iterdir()) == \
        ['62_04_approach']
    assert compare_trees(ROOT, tmp_path, steps=BAG_STEPS, trials=SUBSET) == []


def test_committed_calibrations_task_cells_and_model_equal_a_fresh_fit(capsys):
    # the operator calibrations from their calibration motions, the task's start and goal
    # (and the primitive model) from its demonstration, synergy_report (both operators'
    # cells) and the Q_L model on the committed bags, as hdrrt_regenerate runs them
    assert regenerate.main(['--check', '--steps', 'calibration', 'task', 'cells',
                            'likeness']) == 0, capsys.readouterr().err
    # the first cell-count row is the single cell B(⁰S_G)
    table = (ROOT / 'docs' / 'synergies' / 'synergies.md').read_text()
    first = next(line for line in table.splitlines() if line.startswith('| 0 | '))
    assert first.split('|')[4].strip() == '1'


def test_committed_timing_model_equals_a_fresh_fit(capsys, tmp_path):
    # timing_report on the committed demonstration bags, as hdrrt_regenerate runs it
    assert regenerate.main(['--check', '--steps', 'timing']) == 0, capsys.readouterr().err
    # a changed model is a difference
    for name in ('bags', 'config/timing', 'docs/timing'):
        (tmp_path / name).mkdir(parents=True)
    for name in ('config/timing/human_timing.yaml', 'docs/timing/timing_loo.md'):
        (tmp_path / name).write_text((ROOT / name).read_text())
    model = yaml.safe_load((tmp_path / 'config/timing/human_timing.yaml').read_text())
    model['human_timing']['duration_coefficients'][0] += 0.01
    (tmp_path / 'config/timing/human_timing.yaml').write_text(
        yaml.safe_dump(model, sort_keys=False))
    diff = compare_trees(ROOT, tmp_path, steps=('timing',))
    assert len(diff) == 1 and 'duration_coefficients' in diff[0]


def test_every_trial_of_the_data_has_its_bags_and_they_meet_the_bars():
    trials = _trials()
    sums = dict(reversed(line.split()) for line in
                (DATA / 'SHA256SUMS').read_text().splitlines() if line.strip())
    bags = ROOT / 'bags'
    assert sorted(p.name for p in (bags / 'raw').iterdir() if p.is_dir()) == trials
    mapped = sorted(p.name for p in (bags / 'mapped').iterdir() if p.is_dir())
    # a trial without a mapped bag is one the mapping refuses, and docs/mapping says why
    report = (ROOT / 'docs' / 'mapping' / 'mapping_bars.md').read_text()
    refused = sorted(set(trials) - set(mapped))
    assert set(mapped) <= set(trials) and all(t.startswith('79_') for t in refused)
    for trial in refused:
        assert f'{trial}: REFUSED by the mapping' in report or f'| {trial} |' in report, trial
    trials = mapped
    assert sorted(p.name for p in (bags / 'demonstrations').iterdir() if p.is_dir()) == \
        sorted(f'{t}_approach' for t in DEMONSTRATIONS)
    for trial in trials:
        custom = read_custom_metadata(bags / 'raw' / trial)
        source = yaml.safe_load(custom['hdrrt_ros/source'])
        # every raw bag carries its operator's calibration file, hand alignment included
        subject = trial.split('_')[0]
        assert yaml.safe_load(custom['hdrrt_ros/calibration']) == yaml.safe_load(
            (ROOT / 'config' / 'calibration' / f'subject{subject}.yaml').read_text()), trial
        assert source['sha256'] == sums[f'{trial}.bvh'], trial
        report = yaml.safe_load(
            read_custom_metadata(bags / 'mapped' / trial)['hdrrt_ros/mapping_report'])
        assert report['meets_bars'] and report['failed_bars'] == [], trial
        for arm in report['arms']:
            assert arm['kinematic_step_error'] < 0.05 and arm['max_joint_step_rad'] < 1.0
            assert arm['branch_switches'] == 0

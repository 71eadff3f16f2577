"""Regenerate everything derived from the shipped motion capture, or check that it is up to date.

The one entry point for the data products of the repository, all made from
``data/mocap`` (the CMU BVH trials) with the shipped parameters
(``config/mapping.yaml``, the default mocap filter and cell parameters):

1. ``calibration``: ``config/calibration/subject<id>.yaml``, each operator's
   calibration from its own calibration motion (:data:`OPERATOR_CALIBRATIONS`:
   62_22 for subject 62, 79_69 for subject 79;
   :func:`~hdrrt_ros.capture.calibrate.calibration_from_bvh`: shoulders,
   lengths, hand alignment);
2. ``raw``: ``bags/raw/<trial>``, the raw tracker bags (:func:`bvh2bag.write_tracker_bag`,
   120 Hz, 6 Hz low-pass) of every trial, each carrying its operator's
   calibration from step 1;
3. ``mapped``: ``bags/mapped/<trial>``, every raw bag mapped onto the dual UR5
   with the calibration it carries (:func:`map_bag.map_tracker_bag`);
4. ``demonstrations``: ``bags/demonstrations/<trial>_approach``, the approach
   phases of the assembly task's demonstrations (:data:`DEMONSTRATIONS`), cut
   rest to rest;
5. ``task``: the assembly task's start and goal (``config/assembly_task.yaml``,
   its ``start_goal_source`` demonstration's first and last sample:
   :func:`task_endpoints.set_endpoints`, checked on loading) and the primitive
   backend's model file ``config/robot/assembly_task_primitives.yaml``
   (:func:`primitives_gen.render`);
6. ``cells``: the first-order cells of each operator's free movements,
   ``config/cells/free_movements.npz`` (subject 62, the task operator: the
   default) and ``config/cells/free_movements_79.npz``, with their reports
   ``docs/synergies/`` and ``docs/synergies/operator_79/`` (``synergy_report``
   on the bags just made);
7. ``likeness``: ``config/cells/free_movements_likeness.npz``, the Q_L model of
   the default cells' free movements (``hdrrt_validate --fit-only
   --save-model``), and the two models of the split of the same trials
   (:data:`LIKENESS_SPLITS`: alternate trials in name order):
   ``free_movements_likeness_plan.npz``, the model of HD-RRT*'s likeness term,
   and ``free_movements_likeness_score.npz``, the held-out one that scores it
   (``hdrrt_bench --likeness-model``);
8. ``timing``: ``config/timing/human_timing.yaml`` and ``docs/timing/timing_loo.md``
   (``timing_report``: the human timing model fitted to the demonstration bags
   just made, with its leave-one-out test);
9. ``docs``: ``docs/mapping/`` (``mapping_report``: bars per trial, figure of
   62_04).

Each bag is written to a scratch folder first and replaces the old one only
when complete; a trial that the mapping refuses (a joint that would jump by
2π, or a missed mapping bar) keeps its raw bag, gets no mapped bag and is
reported, and the batch goes on. ``--check`` regenerates into a scratch folder instead and compares
with the repository: every message of every topic (payload fields to
``--atol``, 1e-9 by default; the bag files' write times are not compared) and
the custom data (YAML values to the same tolerance).

Usage::

    hdrrt_regenerate                      # in a clone: rewrite bags/, cells, docs tables
    hdrrt_regenerate --check              # compare a fresh regeneration with the clone
    hdrrt_regenerate --trials 62_04 79_08 --steps raw mapped demonstrations

Exit status: 0 when everything was regenerated (or ``--check`` found no
difference; refused trials are reported on stderr), 1 when a demonstration,
a tool or a step failed or a difference was found, 2 on a usage error.
"""

from __future__ import annotations

import argparse
import contextlib
from contextlib import redirect_stdout
import csv
import dataclasses
import io
import math
from pathlib import Path
import shutil
import sys
import tempfile
from typing import Any, Callable, Iterable, Sequence

import numpy as np
import yaml

from ..capture.bvh import bvh_files, bvh_name, default_mocap_dir
from ..capture.calibrate import calibration_from_bvh
from ..capture.calibration import (Calibration, OPERATOR_CALIBRATION_PATTERN,
                                   OPERATOR_CALIBRATIONS)
from ..capture.motion import MocapParams
from ..core.errors import HdrrtError
from ..io.bags import bag_topics, read_custom_metadata, read_messages
from ..robot.model import DualArmRobot
from ..io.demonstrations import load_trial
from ..robot.scene import load_assembly_task
from . import (mapping_report, primitives_gen, synergy_report, task_endpoints, timing_report,
               validate)
from .bvh2bag import write_tracker_bag
from .map_bag import map_tracker_bag, min_within_fraction, write_demonstration_bag

__all__ = ['compare_bags', 'compare_trees', 'DEMONSTRATIONS', 'main', 'regenerate', 'STEPS']

#: The steps, in order.
STEPS = ('calibration', 'raw', 'mapped', 'demonstrations', 'task', 'cells', 'likeness', 'timing',
         'docs')
#: The bolt and screwing trials whose approach phases are the assembly task's demonstrations.
DEMONSTRATIONS = ('62_01', '62_02', '62_23', '62_04', '62_05')
#: Sample rate [Hz] and low-pass cut-off [Hz] of the raw bags (bvh2bag's defaults).
RAW_RATE_HZ = 120.0
CUTOFF_HZ = 6.0
#: Demonstration drawn in docs/mapping.
FIGURE_TRIAL = '62_04'
#: The default cells (the task operator's free movements) and their report folder.
CELLS_FILE = Path('config/cells/free_movements.npz')
#: Cells of each operator: subject id → (cells file, report folder); the first is the default.
OPERATOR_CELLS = {'62': (CELLS_FILE, Path('docs/synergies')),
                  '79': (Path('config/cells/free_movements_79.npz'),
                         Path('docs/synergies/operator_79'))}
#: The Q_L model of the default cells (``<cells stem>_likeness.npz`` beside them).
LIKENESS_FILE = Path('config/cells/free_movements_likeness.npz')
#: The split of the task operator's free movements (sorted by name, alternate trials):
#: the likeness term of HD-RRT* is fitted on 'plan', its paths are scored on 'score'.
LIKENESS_SPLITS = {
    'plan': (Path('config/cells/free_movements_likeness_plan.npz'),
             ('62_03', '62_08', '62_10', '62_12', '62_21')),
    'score': (Path('config/cells/free_movements_likeness_score.npz'),
              ('62_07', '62_09', '62_11', '62_13', '62_22')),
}
#: The operator of the default cells.
TASK_OPERATOR = '62'
#: The assembly task and the primitive backend's model of it.
TASK_FILE = Path('config/assembly_task.yaml')
PRIMITIVES_FILE = Path('config/robot/assembly_task_primitives.yaml')
#: The human timing model fitted to the demonstrations.
TIMING_FILE = Path('config/timing/human_timing.yaml')


def _set_task_endpoints(out: Path, log: Callable[[str], None]) -> list[str]:
    """Set the task's start and goal from its ``start_goal_source`` demo; rewrite the model."""
    task_file = out / TASK_FILE
    try:
        text = task_file.read_text(encoding='utf-8')
        source = (yaml.safe_load(text) or {}).get('start_goal_source')
        if not isinstance(source, str) or not source:
            raise RegenerationError(f'{task_file}: no start_goal_source (the demonstration '
                                    'whose first and last samples are the start and goal)')
        trial = load_trial(out / 'bags' / 'demonstrations' / source)
        task_file.write_text(task_endpoints.set_endpoints(
            text, trial.name, np.round(trial.q[0], 6), np.round(trial.q[-1], 6)),
            encoding='utf-8')
        try:
            load_assembly_task(task_file)
            model = primitives_gen.render(task_file)
        except HdrrtError:
            task_file.write_text(text, encoding='utf-8')
            raise
        (out / PRIMITIVES_FILE).parent.mkdir(parents=True, exist_ok=True)
        (out / PRIMITIVES_FILE).write_text(model, encoding='utf-8')
    except (HdrrtError, OSError, yaml.YAMLError) as err:
        log(f'task: FAILED: {err}')
        return [f'task: {err}']
    log(f'task: {task_file} start and goal from {trial.name}; {out / PRIMITIVES_FILE}')
    return []


def calibration_file(subject: str) -> Path:
    """Return the calibration file of an operator relative to a clone's root."""
    return Path(OPERATOR_CALIBRATION_PATTERN.format(subject=subject))


def _subject_of(trial: str) -> str:
    """Return the subject of a CMU trial name (``'62'`` for ``'62_04'``)."""
    return trial.split('_', 1)[0]


class RegenerationError(HdrrtError):
    """The data folder, the output folder or a step's input is unusable."""


def _replace(src: Path, dst: Path) -> None:
    """Move a finished bag (or file) onto its place, removing what was there."""
    if dst.is_dir():
        shutil.rmtree(dst)
    elif dst.exists():
        dst.unlink()
    dst.parent.mkdir(parents=True, exist_ok=True)
    shutil.move(str(src), str(dst))


def _prune(folder: Path, keep: Iterable[str], log: Callable[[str], None]) -> None:
    """Remove the bags of ``folder`` that are not in ``keep`` (trials no longer in the data)."""
    keep = set(keep)
    if not folder.is_dir():
        return
    for p in sorted(folder.iterdir()):
        if p.is_dir() and (p / 'metadata.yaml').is_file() and p.name not in keep:
            shutil.rmtree(p)
            log(f'removed {p} (no such trial in the data)')


def regenerate(data: Path, out: Path, *, trials: Sequence[str] | None = None,
               steps: Sequence[str] = STEPS,
               log: Callable[[str], None] = print,
               refused: list[str] | None = None) -> list[str]:
    """Regenerate the data products of ``out`` (a clone's root) from ``data``.

    Parameters
    ----------
    data : Path
        Folder of BVH trials (``.bvh`` or ``.bvh.gz``) with its ``manifest.csv``.
    out : Path
        Root the products are written under (``bags/``, ``config/calibration/``,
        ``config/cells/``, ``docs/``).
    trials : sequence of str, optional
        Regenerate the bags of these trials only (e.g. ``['62_04']``); all by
        default, in which case bags of trials no longer in ``data`` are removed.
    steps : sequence of str
        A subset of :data:`STEPS`.
    log : callable
        Receives one line per product.
    refused : list, optional
        Receives one line per trial whose mapping is refused (a joint that
        would jump by 2π, or a missed mapping bar): it keeps its raw bag and
        has no mapped bag (an old one is removed). Not a failure: the trial
        cannot be mapped with the shipped parameters, and ``docs/mapping``
        says why. A demonstration that cannot be mapped is a failure.

    Returns
    -------
    list of str
        One line per demonstration, tool or step that failed (empty when all
        succeeded).

    Raises
    ------
    RegenerationError
        Unknown steps or trials, or no BVH file in ``data``.
    """
    unknown = sorted(set(steps) - set(STEPS))
    if unknown:
        raise RegenerationError(f'unknown step(s) {unknown}; expected some of {list(STEPS)}')
    files = {Path(bvh_name(f)).stem: f for f in bvh_files(data)}
    if not files:
        raise RegenerationError(f'{data}: no .bvh or .bvh.gz file')
    if trials is not None:
        missing = sorted(set(trials) - set(files))
        if missing:
            raise RegenerationError(f'trial(s) {missing} not in {data}; it has '
                                    f'{sorted(files)}')
        files = {t: files[t] for t in sorted(trials)}
    bags = out / 'bags'
    failures: list[str] = []
    robot = DualArmRobot() if {'mapped', 'demonstrations'} & set(steps) else None
    with tempfile.TemporaryDirectory(prefix='.regenerate-', dir=out) as scratch_dir:
        scratch = Path(scratch_dir)
        params = MocapParams(cutoff_hz=CUTOFF_HZ)
        if 'calibration' in steps:
            every = {Path(bvh_name(f)).stem: f for f in bvh_files(data)}
            for subject, trial in OPERATOR_CALIBRATIONS.items():
                if trial not in every:
                    failures.append(f'calibration {subject}: its calibration motion {trial} is '
                                    f'not in {data}')
                    log(f'calibration: subject {subject} FAILED: no {trial} in {data}')
                    continue
                target = out / calibration_file(subject)
                target.parent.mkdir(parents=True, exist_ok=True)
                calibration_from_bvh(every[trial], params).to_yaml(target)
                log(f'calibration: {every[trial].name} -> {target}')
        if 'raw' in steps:
            calibrations: dict[str, Calibration] = {}
            for trial, bvh in files.items():
                subject = _subject_of(trial)
                if subject not in calibrations:
                    path = out / calibration_file(subject)
                    if not path.is_file():
                        raise RegenerationError(
                            f'{path}: no calibration of operator {subject} (trial {trial}); run '
                            'the calibration step first')
                    calibrations[subject] = Calibration.from_yaml(path)
                path, samples = write_tracker_bag(bvh, scratch / 'raw', RAW_RATE_HZ, params,
                                                  calibration=calibrations[subject])
                _replace(path, bags / 'raw' / trial)
                log(f'raw: {bvh.name} -> {bags / "raw" / trial} ({samples} samples)')
            if trials is None:
                _prune(bags / 'raw', files, log)
        for step, names, approach in (('mapped', list(files), False),
                                      ('demonstrations',
                                       [t for t in DEMONSTRATIONS if t in files], True)):
            if step not in steps:
                continue
            for trial in names:
                raw = bags / 'raw' / trial
                try:
                    path, mapped, custom = map_tracker_bag(raw, None, approach=approach,
                                                           robot=robot)
                    misses = mapped.report.failed_bars(min_within_fraction(approach))
                    if misses:
                        raise RegenerationError('bars NOT met: ' + '; '.join(misses))
                    tmp = write_demonstration_bag(scratch / step / path.name, mapped, custom)
                except HdrrtError as err:
                    name = f'{trial}_approach' if approach else trial
                    stale = bags / step / name
                    if stale.exists():
                        shutil.rmtree(stale)
                    if approach:
                        # the task's demonstrations must all be there
                        failures.append(f'{step} {trial}: {err}')
                        log(f'{step}: {trial} FAILED: {err}')
                    else:
                        # a trial the mapping refuses is a fact of the data: reported, the
                        # batch goes on, and --check compares which trials have bags
                        if refused is not None:
                            refused.append(f'{trial}: {err}')
                        log(f'{step}: {trial} REFUSED by the mapping, no bag: {err}')
                    continue
                _replace(tmp, bags / step / path.name)
                log(f'{step}: {raw} -> {bags / step / path.name} ({mapped.n_samples} samples)')
            if trials is None:
                _prune(bags / step, [f'{t}_approach' if approach else t for t in names], log)
    if 'task' in steps:
        failures += _set_task_endpoints(out, log)
    # the report tools run in ``out`` with the paths of the README's command lines, so
    # that what they write (e.g. "Saved to `config/cells/free_movements.npz`") is the same
    # wherever ``out`` is
    data = data.resolve()
    with contextlib.chdir(out):
        if 'cells' in steps:
            for subject, (cells, report) in OPERATOR_CELLS.items():
                failures += _run_tool(
                    'cells', synergy_report.main,
                    ['--demonstrations', 'bags/demonstrations', '--free', 'bags/mapped',
                     '--operator', subject, '--tasks', 'bags/mapped', '--out', str(report),
                     '--cells', str(cells)], log)
        if 'likeness' in steps:
            failures += _run_tool(
                'likeness', validate.main,
                ['--free', 'bags/mapped', '--free-roles', *synergy_report.FREE_ROLES,
                 '--operator', TASK_OPERATOR, '--fit-only', '--save-model', str(LIKENESS_FILE)],
                log)
            for split_file, split_trials in LIKENESS_SPLITS.values():
                failures += _run_tool(
                    'likeness', validate.main,
                    ['--free', 'bags/mapped', '--free-roles', *synergy_report.FREE_ROLES,
                     '--operator', TASK_OPERATOR, '--trials', *split_trials, '--fit-only',
                     '--save-model', str(split_file)], log)
        if 'timing' in steps:
            failures += _run_tool(
                'timing', timing_report.main,
                ['--demonstrations', 'bags/demonstrations', '--model', str(TIMING_FILE),
                 '--out', 'docs/timing'], log)
        if 'docs' in steps:
            failures += _run_tool(
                'docs', mapping_report.main,
                ['--data', str(data), '--out', 'docs/mapping', '--demo', FIGURE_TRIAL,
                 '--calibrations', str(calibration_file(TASK_OPERATOR).parent)], log)
    return failures


def _run_tool(step: str, tool: Callable[[list[str]], int], argv: list[str],
              log: Callable[[str], None]) -> list[str]:
    """Run a report tool quietly; return its failure line, if any."""
    buffer = io.StringIO()
    with redirect_stdout(buffer):
        rc = tool(argv)
    if rc != 0:
        log(f'{step}: FAILED (exit {rc}):\n{buffer.getvalue()}')
        return [f'{step}: {tool.__module__} exited with {rc}']
    log(f'{step}: {tool.__module__.rsplit(".", 1)[-1]} {" ".join(argv)}')
    return []


# --------------------------------------------------------------------------------------------
# Comparison
# --------------------------------------------------------------------------------------------

def _flatten(value: Any, prefix: str = '') -> Iterable[tuple[str, Any]]:
    """Yield (field path, leaf) of a message, a YAML value or an array."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        for f in dataclasses.fields(value):
            yield from _flatten(getattr(value, f.name), f'{prefix}.{f.name}')
    elif isinstance(value, dict):
        yield (f'{prefix}{{keys}}', tuple(value))
        for k, v in value.items():
            yield from _flatten(v, f'{prefix}.{k}')
    elif isinstance(value, np.ndarray) and value.dtype.kind in 'biuf':
        yield (prefix, value)
    elif isinstance(value, (list, tuple, np.ndarray)):
        yield (f'{prefix}[len]', len(value))
        for i, v in enumerate(value):
            yield from _flatten(v, f'{prefix}[{i}]')
    else:
        yield (prefix, value)


def _differ(a: Any, b: Any, atol: float) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape != b.shape or not np.allclose(a, b, rtol=0.0, atol=atol, equal_nan=True)
    if isinstance(a, bool) or isinstance(b, bool):
        return a != b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return not (math.isclose(a, b, rel_tol=0.0, abs_tol=atol)
                    or (math.isnan(a) and math.isnan(b)))
    return a != b


def _compare_values(a: Any, b: Any, where: str, atol: float, limit: int = 5) -> list[str]:
    fa, fb = list(_flatten(a)), list(_flatten(b))
    if [k for k, _ in fa] != [k for k, _ in fb]:
        only = sorted(set(k for k, _ in fa) ^ set(k for k, _ in fb))[:limit]
        return [f'{where}: different fields ({only})']
    out = []
    for (key, x), (_, y) in zip(fa, fb):
        if _differ(x, y, atol):
            out.append(f'{where}{key}: {x!r} != {y!r}')
            if len(out) >= limit:
                break
    return out


def compare_bags(expected: Path, actual: Path, *, atol: float = 1e-9) -> list[str]:
    """Return the differences between two bags (empty when they are equal).

    Topics, types and counts must be equal; then every message, in log-time
    order: log time exactly, every payload field to ``atol`` (numbers) or
    exactly (text). The custom data are compared as YAML values to ``atol``.
    The bags' write times (metadata ``starting_time``, file times) are not.
    """
    out: list[str] = []
    ta, tb = bag_topics(expected), bag_topics(actual)
    if ta != tb:
        return [f'{actual}: topics {tb} != {ta} of {expected}']
    for topic in ta:
        ma, mb = read_messages(expected, topic), read_messages(actual, topic)
        for k, ((t1, m1), (t2, m2)) in enumerate(zip(ma, mb)):
            if t1 != t2:
                out.append(f'{actual} {topic} message {k}: log time {t2} != {t1}')
            out += _compare_values(m1, m2, f'{actual} {topic} message {k}', atol)
            if len(out) >= 5:
                return out
    ca, cb = read_custom_metadata(expected), read_custom_metadata(actual)
    if sorted(ca) != sorted(cb):
        return out + [f'{actual}: custom data keys {sorted(cb)} != {sorted(ca)}']
    for key in ca:
        out += _compare_values(yaml.safe_load(ca[key]), yaml.safe_load(cb[key]),
                               f'{actual} custom data {key}', atol)
    return out


def _bag_names(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir()
                  if (p / 'metadata.yaml').is_file()) if folder.is_dir() else []


def compare_trees(expected: Path, actual: Path, *, steps: Sequence[str] = STEPS,
                  trials: Sequence[str] | None = None, atol: float = 1e-9) -> list[str]:
    """Compare the products of two roots (:func:`regenerate`'s ``out``); return the differences.

    Bags of the ``raw``, ``mapped`` and ``demonstrations`` steps (those of
    ``trials`` only, if given), the operator calibrations (YAML values to
    ``atol``), the cells and Q_L model files (arrays to ``atol``) and the docs
    tables (markdown and CSV text, exactly), the task file (text, exactly) and
    the primitive model (numbers to ``atol``, without its digest).
    """
    out: list[str] = []
    for step in ('raw', 'mapped', 'demonstrations'):
        if step not in steps:
            continue
        a, b = expected / 'bags' / step, actual / 'bags' / step
        names_a, names_b = _bag_names(a), _bag_names(b)
        if trials is not None:
            wanted = {t if step != 'demonstrations' else f'{t}_approach' for t in trials}
            names_a = [n for n in names_a if n in wanted]
            names_b = [n for n in names_b if n in wanted]
        if names_a != names_b:
            out.append(f'bags/{step}: {names_b} regenerated, {names_a} in {expected}')
        for name in sorted(set(names_a) & set(names_b)):
            out += compare_bags(a / name, b / name, atol=atol)
    if 'calibration' in steps:
        for subject in OPERATOR_CALIBRATIONS:
            name = calibration_file(subject)
            out += _compare_files(expected / name, actual / name, name, atol, _yaml_value)
    if 'cells' in steps:
        for cells, report in OPERATOR_CELLS.values():
            out += _compare_files(expected / cells, actual / cells, cells, atol, _arrays)
            name = report / 'synergies.md'
            out += _compare_files(expected / name, actual / name, name, atol, _text)
    if 'likeness' in steps:
        out += _compare_files(expected / LIKENESS_FILE, actual / LIKENESS_FILE, LIKENESS_FILE,
                              atol, _arrays)
        for split_file, _ in LIKENESS_SPLITS.values():
            out += _compare_files(expected / split_file, actual / split_file, split_file,
                                  atol, _arrays)
    if 'task' in steps:
        out += _compare_files(expected / TASK_FILE, actual / TASK_FILE, TASK_FILE, atol, _text)
        out += _compare_files(expected / PRIMITIVES_FILE, actual / PRIMITIVES_FILE,
                              PRIMITIVES_FILE, atol, _model)
    if 'timing' in steps:
        out += _compare_files(expected / TIMING_FILE, actual / TIMING_FILE, TIMING_FILE, atol,
                              _yaml_value)
        name = Path('docs/timing/timing_loo.md')
        out += _compare_files(expected / name, actual / name, name, atol, _text)
    if 'docs' in steps:
        # the mapping tables carry the time the mapping took: compared without it
        name = 'docs/mapping/mapping_bars.csv'
        if _untimed_rows(expected / name) != _untimed_rows(actual / name):
            out.append(f'{name}: differs from a fresh regeneration (timings excluded)')
    return out


def _yaml_value(path: Path) -> Any:
    return yaml.safe_load(path.read_text(encoding='utf-8'))


def _model(path: Path) -> Any:
    # the model's own digest hashes the arrays' bits: numbers decide (primitives_gen --check)
    doc = yaml.safe_load(path.read_text(encoding='utf-8'))
    if isinstance(doc, dict):
        doc.pop('sha256', None)
    return doc


def _text(path: Path) -> str:
    return path.read_text(encoding='utf-8')


def _arrays(path: Path) -> dict:
    with np.load(path, allow_pickle=False) as f:
        # 0-d arrays (text, numbers) as their value
        return {key: f[key].item() if f[key].ndim == 0 else f[key] for key in sorted(f.files)}


def _compare_files(expected: Path, actual: Path, name: Path, atol: float,
                   read: Callable[[Path], Any]) -> list[str]:
    """Compare one product file (YAML values, arrays to ``atol``, or text exactly)."""
    for path in (expected, actual):
        if not path.is_file():
            return [f'{name}: missing in {path.parents[len(name.parts) - 1]}']
    a, b = read(expected), read(actual)
    if isinstance(a, str):
        return [] if a == b else [f'{name}: differs from a fresh regeneration']
    return _compare_values(a, b, str(name), atol)


def _untimed_rows(path: Path) -> list[dict]:
    with path.open(newline='') as fh:
        return [{k: v for k, v in row.items() if k not in ('elapsed_ms', 'realtime_x')}
                for row in csv.DictReader(fh)]


def _seed_inputs(clone: Path, fresh: Path, steps: Sequence[str]) -> None:
    """Copy into ``fresh`` the bags a partial regeneration reads but does not make."""
    needed = set()
    if {'mapped', 'demonstrations'} & set(steps):
        needed.add('raw')
    if 'cells' in steps:
        needed |= {'mapped', 'demonstrations'}
    if 'likeness' in steps:
        needed.add('mapped')
    if 'task' in steps:
        needed.add('demonstrations')
        (fresh / TASK_FILE).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(clone / TASK_FILE, fresh / TASK_FILE)
    if 'timing' in steps:
        needed.add('demonstrations')
    for step in sorted(needed - set(steps)):
        shutil.copytree(clone / 'bags' / step, fresh / 'bags' / step)
    if 'raw' in steps and 'calibration' not in steps:
        for subject in OPERATOR_CALIBRATIONS:
            name = calibration_file(subject)
            if (clone / name).is_file():
                (fresh / name).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(clone / name, fresh / name)


# --------------------------------------------------------------------------------------------
# Console script
# --------------------------------------------------------------------------------------------

def _repository_root() -> Path:
    """Return the clone this module lives in (its folder holding data/ and bags/)."""
    return Path(__file__).resolve().parents[2]


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_regenerate`` console script (exit status: module docstring)."""
    ap = argparse.ArgumentParser(prog='hdrrt_regenerate', description=__doc__.split('\n\n')[0])
    ap.add_argument('--data', type=Path, default=None,
                    help='BVH folder (default: the shipped data/mocap)')
    ap.add_argument('--out', type=Path, default=None,
                    help='root of the products: bags/, config/cells/, docs/ (default: the '
                         'clone holding this package)')
    ap.add_argument('--trials', nargs='+', default=None, help='only these trials (e.g. 62_04)')
    ap.add_argument('--steps', nargs='+', default=list(STEPS), choices=STEPS,
                    help='the steps to run (default: all)')
    ap.add_argument('--check', action='store_true',
                    help='regenerate into a scratch folder and compare with --out instead')
    ap.add_argument('--atol', type=float, default=1e-9,
                    help='tolerance of numbers in --check (default: 1e-9)')
    args = ap.parse_args(argv)
    try:
        data = args.data if args.data is not None else default_mocap_dir()
        out = args.out if args.out is not None else _repository_root()
        if not (out / 'bags').is_dir():
            raise RegenerationError(f'{out}: no bags/ folder; expected the root of a clone '
                                    '(pass --out)')
        refused: list[str] = []
        if not args.check:
            failures = regenerate(data, out, trials=args.trials, steps=args.steps,
                                  refused=refused)
        else:
            with tempfile.TemporaryDirectory(prefix='hdrrt-regenerate-') as tmp:
                fresh = Path(tmp)
                (fresh / 'bags').mkdir()
                _seed_inputs(out, fresh, args.steps)
                failures = regenerate(data, fresh, trials=args.trials, steps=args.steps,
                                      log=lambda line: None, refused=refused)
                failures += compare_trees(out, fresh, steps=args.steps, trials=args.trials,
                                          atol=args.atol)
    except (HdrrtError, OSError) as err:
        print(f'hdrrt_regenerate: {err}', file=sys.stderr)
        return 2
    for line in refused:
        print(f'hdrrt_regenerate: refused by the mapping (no mapped bag): {line}',
              file=sys.stderr)
    for line in failures:
        print(f'hdrrt_regenerate: {line}', file=sys.stderr)
    if not failures and args.check:
        print(f'hdrrt_regenerate: {out} equals a fresh regeneration from {data}')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())

"""Regenerate everything derived from the shipped motion capture, or check that it is up to date.

The one entry point for the data products of the repository, all made from
``data/mocap`` (the CMU BVH trials) with the shipped parameters
(``config/mapping.yaml``, the default mocap filter and cell parameters):

1. ``raw``: ``bags/raw/<trial>``, the raw tracker bags (:func:`bvh2bag.write_tracker_bag`,
   120 Hz, 6 Hz low-pass) of every trial;
2. ``mapped``: ``bags/mapped/<trial>``, every raw bag mapped onto the dual UR5
   (:func:`map_bag.map_tracker_bag`);
3. ``demonstrations``: ``bags/demonstrations/<trial>_approach``, the approach
   phases of the assembly task's demonstrations (:data:`DEMONSTRATIONS`);
4. ``cells``: ``config/cells/free_movements.npz`` and ``docs/synergies/``
   (``synergy_report`` on the bags just made);
5. ``timing``: ``config/timing/human_timing.yaml`` and ``docs/timing/timing_loo.md``
   (``timing_report``: the human timing model fitted to the demonstration bags
   just made, with its leave-one-out test);
6. ``docs``: ``docs/mapping/`` (``mapping_report``: bars per trial, figure of
   62_04).

Each bag is written to a scratch folder first and replaces the old one only
when complete; a trial that misses a mapping bar keeps no mapped bag and is
reported. ``--check`` regenerates into a scratch folder instead and compares
with the repository: every message of every topic (payload fields to
``--atol``, 1e-9 by default; the bag files' write times are not compared) and
the custom data (YAML values to the same tolerance).

Usage::

    hdrrt_regenerate                      # in a clone: rewrite bags/, cells, docs tables
    hdrrt_regenerate --check              # compare a fresh regeneration with the clone
    hdrrt_regenerate --trials 62_04 79_08 --steps raw mapped demonstrations

Exit status: 0 when everything was regenerated (or ``--check`` found no
difference), 1 when a trial failed or a difference was found, 2 on a usage
error.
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
from ..capture.motion import MocapParams
from ..core.errors import HdrrtError
from ..io.bags import bag_topics, read_custom_metadata, read_messages
from ..robot.model import DualArmRobot
from . import mapping_report, synergy_report, timing_report
from .bvh2bag import write_tracker_bag
from .map_bag import map_tracker_bag, min_within_fraction, write_demonstration_bag

__all__ = ['compare_bags', 'compare_trees', 'DEMONSTRATIONS', 'main', 'regenerate', 'STEPS']

#: The steps, in order.
STEPS = ('raw', 'mapped', 'demonstrations', 'cells', 'timing', 'docs')
#: The bolt and screwing trials whose approach phases are the assembly task's demonstrations.
DEMONSTRATIONS = ('62_01', '62_02', '62_23', '62_04', '62_05')
#: Sample rate [Hz] and low-pass cut-off [Hz] of the raw bags (bvh2bag's defaults).
RAW_RATE_HZ = 120.0
CUTOFF_HZ = 6.0
#: Demonstration drawn in docs/mapping.
FIGURE_TRIAL = '62_04'
CELLS_FILE = Path('config/cells/free_movements.npz')
TIMING_FILE = Path('config/timing/human_timing.yaml')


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
               log: Callable[[str], None] = print) -> list[str]:
    """Regenerate the data products of ``out`` (a clone's root) from ``data``.

    Parameters
    ----------
    data : Path
        Folder of BVH trials (``.bvh`` or ``.bvh.gz``) with its ``manifest.csv``.
    out : Path
        Root the products are written under (``bags/``, ``config/cells/``, ``docs/``).
    trials : sequence of str, optional
        Regenerate the bags of these trials only (e.g. ``['62_04']``); all by
        default, in which case bags of trials no longer in ``data`` are removed.
    steps : sequence of str
        A subset of :data:`STEPS`.
    log : callable
        Receives one line per product.

    Returns
    -------
    list of str
        One line per trial or step that failed (empty when all succeeded).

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
        if 'raw' in steps:
            params = MocapParams(cutoff_hz=CUTOFF_HZ)
            for trial, bvh in files.items():
                path, samples = write_tracker_bag(bvh, scratch / 'raw', RAW_RATE_HZ, params)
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
                    failures.append(f'{step} {trial}: {err}')
                    log(f'{step}: {trial} FAILED: {err}')
                    continue
                _replace(tmp, bags / step / path.name)
                log(f'{step}: {raw} -> {bags / step / path.name} ({mapped.n_samples} samples)')
            if trials is None:
                _prune(bags / step, [f'{t}_approach' if approach else t for t in names], log)
    # the report tools run in ``out`` with the paths of the README's command lines, so
    # that what they write (e.g. "Saved to `config/cells/free_movements.npz`") is the same
    # wherever ``out`` is
    data = data.resolve()
    with contextlib.chdir(out):
        if 'cells' in steps:
            failures += _run_tool(
                'cells', synergy_report.main,
                ['--demonstrations', 'bags/demonstrations', '--free', 'bags/mapped',
                 '--tasks', 'bags/mapped', '--out', 'docs/synergies',
                 '--cells', str(CELLS_FILE)], log)
        if 'timing' in steps:
            failures += _run_tool(
                'timing', timing_report.main,
                ['--demonstrations', 'bags/demonstrations', '--model', str(TIMING_FILE),
                 '--out', 'docs/timing'], log)
        if 'docs' in steps:
            failures += _run_tool(
                'docs', mapping_report.main,
                ['--data', str(data), '--out', 'docs/mapping', '--demo', FIGURE_TRIAL], log)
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
    ``trials`` only, if given), the cells file (arrays to ``atol``) and the
    docs tables (markdown and CSV text, exactly).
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
    if 'cells' in steps:
        with np.load(expected / CELLS_FILE) as fa, np.load(actual / CELLS_FILE) as fb:
            if sorted(fa.files) != sorted(fb.files):
                out.append(f'{CELLS_FILE}: arrays {sorted(fb.files)} != {sorted(fa.files)}')
            else:
                for key in fa.files:
                    out += _compare_values(fa[key], fb[key], f'{CELLS_FILE}[{key}]', atol)
    if 'cells' in steps:
        name = 'docs/synergies/synergies.md'
        if (expected / name).read_text() != (actual / name).read_text():
            out.append(f'{name}: differs from a fresh regeneration')
    if 'timing' in steps:
        out += _compare_values(yaml.safe_load((expected / TIMING_FILE).read_text()),
                               yaml.safe_load((actual / TIMING_FILE).read_text()),
                               str(TIMING_FILE), atol)
        name = 'docs/timing/timing_loo.md'
        if (expected / name).read_text() != (actual / name).read_text():
            out.append(f'{name}: differs from a fresh regeneration')
    if 'docs' in steps:
        # the mapping tables carry the time the mapping took: compared without it
        name = 'docs/mapping/mapping_bars.csv'
        if _untimed_rows(expected / name) != _untimed_rows(actual / name):
            out.append(f'{name}: differs from a fresh regeneration (timings excluded)')
    return out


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
    if 'timing' in steps:
        needed.add('demonstrations')
    for step in sorted(needed - set(steps)):
        shutil.copytree(clone / 'bags' / step, fresh / 'bags' / step)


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
        if not args.check:
            failures = regenerate(data, out, trials=args.trials, steps=args.steps)
        else:
            with tempfile.TemporaryDirectory(prefix='hdrrt-regenerate-') as tmp:
                fresh = Path(tmp)
                (fresh / 'bags').mkdir()
                _seed_inputs(out, fresh, args.steps)
                failures = regenerate(data, fresh, trials=args.trials, steps=args.steps,
                                      log=lambda line: None)
                failures += compare_trees(out, fresh, steps=args.steps, trials=args.trials,
                                          atol=args.atol)
    except (HdrrtError, OSError) as err:
        print(f'hdrrt_regenerate: {err}', file=sys.stderr)
        return 2
    for line in failures:
        print(f'hdrrt_regenerate: {line}', file=sys.stderr)
    if not failures and args.check:
        print(f'hdrrt_regenerate: {out} equals a fresh regeneration from {data}')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())

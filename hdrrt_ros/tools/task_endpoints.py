"""Set the assembly task's start and goal from a demonstration (Sec. IV-D of [1]).

The task's start q_start is the rest pose and its goal q_goal the working pose
of one demonstration: the first and the last sample of its approach phase,
cut rest to rest (``map_bag --approach``). This tool writes them, with
``start_goal_source``, into the task file in place (the rest of the file,
comments included, is kept), then loads the task, which checks that both are
within the limits and collision-free with the held objects, and prints their
clearances and the share of the straight start → goal motion in collision.

Usage::

    hdrrt_task_endpoints bags/demonstrations/62_23_approach --task config/assembly_task.yaml

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import re
import sys
from typing import Sequence

import numpy as np

from ..core.errors import HdrrtError
from ..io.demonstrations import load_trial
from ..robot.scene import load_assembly_task

__all__ = ['main', 'set_endpoints']

_START_RE = re.compile(r'^q_start: \[[^\]]*\]\n', re.MULTILINE)
_GOAL_RE = re.compile(r'^q_goal: \[[^\]]*\]\n', re.MULTILINE)
_SOURCE_RE = re.compile(r'^start_goal_source: .*\n', re.MULTILINE)


def _joint_lines(key: str, q: np.ndarray) -> str:
    values = [f'{v:.6f}' for v in q]
    indent = ' ' * (len(key) + 3)
    return (f'{key}: [' + ', '.join(values[:6]) + ',\n' + indent
            + ', '.join(values[6:]) + ']\n')


def set_endpoints(text: str, source: str, q_start: np.ndarray, q_goal: np.ndarray) -> str:
    """Return the task file text with ``start_goal_source``, ``q_start`` and ``q_goal`` replaced.

    Raises
    ------
    HdrrtError
        If the text lacks one of the three keys.
    """
    for key, pattern in (('q_start', _START_RE), ('q_goal', _GOAL_RE),
                         ('start_goal_source', _SOURCE_RE)):
        if len(pattern.findall(text)) != 1:
            raise HdrrtError(f'the task file has no single top-level {key!r} line')
    text = _SOURCE_RE.sub(lambda _: f'start_goal_source: {source}\n', text)
    text = _START_RE.sub(lambda _: _joint_lines('q_start', q_start), text)
    return _GOAL_RE.sub(lambda _: _joint_lines('q_goal', q_goal), text)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hdrrt_task_endpoints`` console script."""
    ap = argparse.ArgumentParser(prog='hdrrt_task_endpoints', description=__doc__.split('\n\n')[0])
    ap.add_argument('demonstration', type=Path, help='demonstration bag (an approach phase)')
    ap.add_argument('--task', type=Path, default=Path('config/assembly_task.yaml'),
                    help='task file to update in place')
    args = ap.parse_args(argv)
    try:
        trial = load_trial(args.demonstration)
        old = args.task.read_text(encoding='utf-8')
        q_start, q_goal = np.round(trial.q[0], 6), np.round(trial.q[-1], 6)
        args.task.write_text(set_endpoints(old, trial.name, q_start, q_goal), encoding='utf-8')
        try:
            task = load_assembly_task(args.task)
        except HdrrtError:
            args.task.write_text(old, encoding='utf-8')
            raise
        clearance = task.scene.query(np.stack([task.q_start, task.q_goal])).clearance
        s = np.linspace(0.0, 1.0, 201)[:, None]
        straight = task.scene.query(task.q_start + s * (task.q_goal - task.q_start)).valid
    except (HdrrtError, OSError) as err:
        print(f'hdrrt_task_endpoints: {err}', file=sys.stderr)
        return 2
    print(f'{args.task}: start and goal from {trial.name} ({len(trial.q)} samples); clearance '
          f'{1e3 * clearance[0]:.0f} mm at the start, {1e3 * clearance[1]:.0f} mm at the goal; '
          f'the straight start -> goal motion is {100 * (1 - straight.mean()):.0f} % in '
          'collision')
    return 0


if __name__ == '__main__':
    sys.exit(main())

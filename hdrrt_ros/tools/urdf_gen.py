"""Generate ``urdf/dual_ur5.urdf`` from ``config/robot/dual_ur5.yaml``.

The generator is :func:`hdrrt_ros.robot.urdf.generate_urdf`.

Usage::

    python -m hdrrt_ros.tools.urdf_gen              # rewrite urdf/dual_ur5.urdf
    python -m hdrrt_ros.tools.urdf_gen --check      # exit 1 if it is stale
    python -m hdrrt_ros.tools.urdf_gen -o out.urdf --description my_robot.yaml
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys
from typing import Sequence

from ..robot.description import RobotDescription, RobotDescriptionError
from ..robot.urdf import generate_urdf

__all__ = ['default_output', 'main']


def default_output() -> Path:
    """Return ``urdf/dual_ur5.urdf`` of the source tree this module belongs to."""
    return Path(__file__).resolve().parents[2] / 'urdf' / 'dual_ur5.urdf'


def main(argv: Sequence[str] | None = None) -> int:
    """Write (or, with ``--check``, verify) the URDF; return the exit status."""
    parser = argparse.ArgumentParser(prog='hdrrt_urdf_gen', description=__doc__.split('\n')[0])
    parser.add_argument('--description', type=Path, default=None,
                        help='robot YAML (default: config/robot/dual_ur5.yaml)')
    parser.add_argument('-o', '--output', type=Path, default=None,
                        help='URDF to write (default: urdf/dual_ur5.urdf of the source tree)')
    parser.add_argument('--check', action='store_true',
                        help='do not write; exit 1 if the output differs from the generated text')
    args = parser.parse_args(argv)
    try:
        text = generate_urdf(RobotDescription.from_yaml(args.description))
    except RobotDescriptionError as err:
        print(f'urdf_gen: {err}', file=sys.stderr)
        return 2
    out = args.output or default_output()
    if args.check:
        current = out.read_text() if out.is_file() else None
        if current != text:
            print(f'urdf_gen: {out} is stale; run python -m hdrrt_ros.tools.urdf_gen',
                  file=sys.stderr)
            return 1
        print(f'urdf_gen: {out} is up to date')
        return 0
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    print(f'urdf_gen: wrote {out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())

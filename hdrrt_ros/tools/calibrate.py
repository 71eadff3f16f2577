"""``hdrrt_calibrate``: write a subject calibration file from a raw tracker bag or a BVH file.

Usage::

    hdrrt_calibrate bags/raw/62_01 -o config/calibration/subject62.yaml
    hdrrt_calibrate /data/mocap/79_02.bvh -o subject79.yaml --force

The file is what the recorder's ``recording.calibration_file`` takes
(:mod:`hdrrt_ros.capture.calibrate`). Exit codes: 0 written, 2 bad input (a
source that is not a bag or BVH file, or holds no calibration; an existing
output without ``--force``).
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys
from typing import Sequence

from ..capture.calibrate import write_calibration
from ..core.errors import HdrrtError

__all__ = ['main']


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``hdrrt_calibrate``; return the exit code (0 or 2)."""
    ap = argparse.ArgumentParser(prog='hdrrt_calibrate', description=__doc__.split('\n\n')[0])
    ap.add_argument('source', type=Path, help='raw tracker bag directory or BVH file')
    ap.add_argument('-o', '--output', type=Path, required=True, help='calibration YAML to write')
    ap.add_argument('--force', action='store_true', help='replace an existing output file')
    args = ap.parse_args(argv)
    try:
        calibration = write_calibration(args.source, args.output, overwrite=args.force)
    except HdrrtError as err:
        print(f'hdrrt_calibrate: error: {err}', file=sys.stderr)
        return 2
    lengths = ', '.join(f'{s} {calibration.upper_arm_m[s]:.3f} + {calibration.forearm_m[s]:.3f} m'
                        for s in ('left', 'right'))
    print(f'hdrrt_calibrate: wrote {args.output} (subject {calibration.subject!r}, arms '
          f'{lengths})')
    return 0


if __name__ == '__main__':
    sys.exit(main())

"""``hdrrt_calibrate``: write an operator calibration file from a BVH calibration motion or a bag.

From a BVH file (the operator's calibration motion): mean shoulders, segment
lengths and the hand alignment onto the anatomical hand frame; from a raw
tracker bag: the calibration it carries.

Usage::

    hdrrt_calibrate data/mocap/62_22.bvh.gz -o config/calibration/subject62.yaml --force
    hdrrt_calibrate bags/raw/79_08 -o subject79.yaml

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

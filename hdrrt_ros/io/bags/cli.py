"""The ``hdrrt_bag`` command: inspect (``info``) or recover (``reindex``) a bag directory."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
import sys

from ..errors import BagError
from .common import METADATA_FILE
from .reader import bag_topics, read_custom_metadata
from .recovery import reindex

__all__ = ['main']


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``info`` or ``reindex`` command on a bag directory; return the exit code."""
    parser = argparse.ArgumentParser(
        prog='hdrrt_bag',
        description='Inspect or recover rosbag2 (MCAP) bags without ROS.')
    sub = parser.add_subparsers(dest='command', required=True)
    sub.add_parser('info', help='topics, message counts and custom metadata keys').add_argument(
        'bag', help='bag directory')
    sub.add_parser('reindex', help='rebuild metadata.yaml (and repair an unfinished MCAP), '
                   'e.g. after the recorder was killed').add_argument('bag',
                                                                      help='bag directory')
    args = parser.parse_args(argv)
    try:
        if args.command == 'info':
            for topic, (msgtype, count) in bag_topics(args.bag).items():
                print(f'{topic}  {msgtype}  {count} messages')
            keys = sorted(read_custom_metadata(args.bag))
            print(f'custom metadata: {", ".join(keys) if keys else "(none)"}')
        else:
            report = reindex(args.bag)
            for problem in report.problems:
                print(f'repaired {problem}')
            for topic, count in report.message_counts.items():
                print(f'{topic}  {count} messages')
            print(f'{report.path / METADATA_FILE} written; {report.dropped_bytes} bytes of '
                  f'incomplete records dropped')
    except BagError as err:
        print(f'error: {err}', file=sys.stderr)
        return 1
    return 0

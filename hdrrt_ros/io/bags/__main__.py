"""``python -m hdrrt_ros.io.bags``: the ``hdrrt_bag`` command."""

import sys

from .cli import main

sys.exit(main())

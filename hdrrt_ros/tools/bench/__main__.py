"""``python -m hdrrt_ros.tools.bench``: the ``hdrrt_bench`` command line."""

import sys

from .cli import main

sys.exit(main())

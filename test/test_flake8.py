# Copyright 2025 hdrrt_ros maintainers
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

"""Code style check of the whole package with ament_flake8.

flake8 runs its checks in a multiprocessing pool that forks the calling
process; by the time this test runs, the pytest process may hold ROS 2
(DDS) threads of earlier tests, and forking it crashed flake8's workers
(segmentation faults while garbage-collecting rclpy objects). So ament_flake8
runs in a fresh interpreter of its own.
"""

from pathlib import Path
import subprocess
import sys

import pytest

ROOT = Path(__file__).resolve().parents[1]
# Generated or third-party trees at the repository root that are not ours.
EXCLUDED = ('build', 'install', 'log', '.venv')
_RUN = """
import sys
from ament_flake8.main import main_with_errors
rc, errors = main_with_errors(argv=sys.argv[1:])
print('\\n'.join(errors))
sys.exit(rc)
"""


@pytest.mark.flake8
@pytest.mark.linter
def test_flake8():
    argv = [str(ROOT), '--exclude'] + [str(ROOT / name) for name in EXCLUDED]
    run = subprocess.run([sys.executable, '-c', _RUN, *argv], capture_output=True,
                         text=True, timeout=600)
    assert run.returncode == 0, \
        'Found code style errors / warnings:\n' + run.stdout[-20000:] + run.stderr[-5000:]

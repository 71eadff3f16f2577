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

"""Docstring check of the whole package with ament_pep257."""

from pathlib import Path

from ament_pep257.main import main
import pytest

ROOT = Path(__file__).resolve().parents[1]
# Generated or third-party trees at the repository root that are not ours.
EXCLUDED = ('build', 'install', 'log', '.venv')


@pytest.mark.linter
@pytest.mark.pep257
def test_pep257():
    # The ament convention, except that our numpy-style docstrings (the style of
    # numpy, scikit-learn and pinocchio's Python code) start the summary on the
    # first line (D212, not D213) and end with a numpy section (no D413).
    argv = [str(ROOT), '--add-ignore', 'D213', 'D413', '--add-select', 'D212',
            '--exclude'] + [str(ROOT / name) for name in EXCLUDED]
    rc = main(argv=argv)
    assert rc == 0, 'Found code style errors / warnings'

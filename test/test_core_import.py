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

"""The package top level and its core import without loading rclpy."""

import subprocess
import sys

CODE = "import hdrrt_ros, hdrrt_ros.core, sys; assert 'rclpy' not in sys.modules"


def test_core_imports_without_rclpy():
    # A fresh interpreter: this pytest process may already have imported rclpy.
    done = subprocess.run(
        [sys.executable, '-c', CODE],
        capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr

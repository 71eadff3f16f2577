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

"""The ROS-free layers import without ROS, and no layer imports one above it.

Every module of each layer is imported in a fresh interpreter (this pytest
process may already hold rclpy). After the imports, no ``rclpy``,
``rosidl*``, ``*_msgs``/``*_srvs``/``*_interfaces`` message module and no
module of a higher layer may be loaded. The layers, lowest first: core (the
paper), io (files, bags), robot, capture and scenarios, pipeline, viewer (whose live
mode loads rclpy when it runs, never at import).
"""

import json
from pathlib import Path
import pkgutil
import subprocess
import sys

PACKAGE = Path(__file__).resolve().parents[1] / 'hdrrt_ros'

#: ROS-free layers and their rank: a layer may import only layers of a lower or equal rank.
LAYERS = {'core': 0, 'io': 1, 'robot': 2, 'capture': 3, 'scenarios': 3, 'pipeline': 4,
          'viewer': 5}
#: Layers that use ROS (never imported by the ones above).
ROS_LAYERS = ('nodes', 'tools')

CHECK = r'''
import importlib, json, sys
layers = json.loads(sys.argv[1])        # [[layer, rank, [modules]], ...], lowest rank first
rank = json.loads(sys.argv[2])
for layer, mine, mods in layers:
    for m in mods:
        importlib.import_module(m)
        ros = sorted(n for n in sys.modules if n.split('.')[0] == 'rclpy'
                     or n.split('.')[0].startswith('rosidl')
                     or n.split('.')[0].endswith(('_msgs', '_srvs', '_interfaces')))
        up = sorted(n for n in sys.modules if n.startswith('hdrrt_ros.')
                    and rank.get(n.split('.')[1], 99) > mine)
        if ros or up:
            print(json.dumps({'layer': layer, 'module': m, 'ros': ros[:5],
                              'higher_layers': up[:5]}))
            sys.exit(0)
print(json.dumps(None))
'''


def _modules(layer: str) -> list[str]:
    path = PACKAGE / layer
    names = [f'hdrrt_ros.{layer}']
    names += [m.name for m in pkgutil.walk_packages([str(path)], prefix=f'hdrrt_ros.{layer}.')
              if not m.name.rsplit('.', 1)[-1].startswith('_')]
    return sorted(names)


def test_every_package_folder_has_a_layer():
    folders = {p.name for p in PACKAGE.iterdir()
               if p.is_dir() and (p / '__init__.py').exists()}
    assert folders <= set(LAYERS) | set(ROS_LAYERS), folders


def test_layers_import_no_ros_and_no_higher_layer():
    # One fresh interpreter, lowest layer first: a module of a higher layer or of ROS
    # loaded right after importing a module of layer L was pulled in by that module.
    layers = [[name, rank, (['hdrrt_ros'] if name == 'core' else []) + _modules(name)]
              for name, rank in sorted(LAYERS.items(), key=lambda item: item[1])]
    assert all(len(mods) > 1 for _, _, mods in layers), layers
    rank = dict(LAYERS, nodes=9, tools=9)
    done = subprocess.run(
        [sys.executable, '-c', CHECK, json.dumps(layers), json.dumps(rank)],
        capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    bad = json.loads(done.stdout.strip().splitlines()[-1])
    assert bad is None, f'{bad["layer"]}: {bad}'

"""Setup script of the hdrrt_ros ament_python package."""

import os
from glob import glob

from setuptools import find_packages, setup

package_name = 'hdrrt_ros'


def tree(folder):
    """Return data_files entries installing every file under folder.

    Subfolders are kept: ``config/a/b.yaml`` is installed to
    ``share/hdrrt_ros/config/a/b.yaml``. A missing folder yields nothing.
    """
    entries = {}
    for path in sorted(glob(os.path.join(folder, '**', '*'), recursive=True)):
        if os.path.isfile(path):
            destination = os.path.join('share', package_name, os.path.dirname(path))
            entries.setdefault(destination, []).append(path)
    return sorted(entries.items())


setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ] + tree('config') + tree('bags') + tree('data') + tree('launch') + tree('urdf'),
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='hdrrt_ros maintainers',
    maintainer_email='hdrrt-ros@users.noreply.github.com',
    description=(
        'Human-like motion planning by demonstration for anthropomorphic dual-arm '
        'robots: HD-RRT* and the human-likeness index Q_P.'
    ),
    license='Apache-2.0',
    # ray: the optional distributed backend of hdrrt-bench (--ray ADDRESS), not a default
    # dependency; `make test` installs it beside the venv to test that backend.
    extras_require={'test': ['pytest'], 'ray': ['ray==2.60.0']},
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            'conceptual = hdrrt_ros.tools.conceptual:main',
            'mocap_report = hdrrt_ros.tools.mocap_report:main',
            'hdrrt_bag = hdrrt_ros.io.bags.cli:main',
            'bvh2bag = hdrrt_ros.tools.bvh2bag:main',
            'map_bag = hdrrt_ros.tools.map_bag:main',
            'hdrrt_regenerate = hdrrt_ros.tools.regenerate:main',
            'mapping_report = hdrrt_ros.tools.mapping_report:main',
            'synergy_report = hdrrt_ros.tools.synergy_report:main',
            'recorder = hdrrt_ros.nodes.recorder_node:main',
            'recorder_load = hdrrt_ros.tools.recorder_load:main',
            'urdf_gen = hdrrt_ros.tools.urdf_gen:main',
            'hdrrt_replay = hdrrt_ros.nodes.replay_node:main',
            'evaluator = hdrrt_ros.nodes.evaluator_node:main',
            'planner = hdrrt_ros.nodes.planner_node:main',
            'dual_arm_demo = hdrrt_ros.tools.dual_arm_demo:main',
            'hdrrt-bench = hdrrt_ros.tools.bench:main',
            'hdrrt_profile = hdrrt_ros.tools.profile_planner:main',
            'hdrrt_soak = hdrrt_ros.tools.soak:main',
            'hdrrt_calibrate = hdrrt_ros.tools.calibrate:main',
            'hdrrt_view = hdrrt_ros.tools.view:main',
        ],
    },
)

"""Setup script of the hdrrt_ros ament_python package."""

import os
import sys
from glob import glob

from setuptools import Extension, find_packages, setup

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


def ros_prefix():
    """Return the ROS 2 prefix whose headers and libraries rcl's C API comes from.

    The first of ``AMENT_PREFIX_PATH`` and the running Python's prefix (the
    venv of the ROS 2 wheels) that holds ``include/rcl/rcl/service.h`` and
    ``lib/librcl.so``; None when there is none.
    """
    candidates = os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) + [sys.prefix]
    for prefix in candidates:
        if (prefix and os.path.isfile(os.path.join(prefix, 'include', 'rcl', 'rcl', 'service.h'))
                and os.path.isfile(os.path.join(prefix, 'lib', 'librcl.so'))):
            return prefix
    return None


def numpy_include():
    """Return numpy's C header folder (the motion extension uses numpy's C API)."""
    import numpy
    return numpy.get_include()


def take_extension():
    """Return the extension of hdrrt_ros.nodes.fast_take, built against rcl's C API.

    Without a ROS 2 prefix (a build without ROS) there is none, and the
    nodes fall back to rclpy's own take, saying so when they start.
    """
    prefix = ros_prefix()
    if prefix is None:
        print('hdrrt_ros: no ROS 2 prefix with rcl headers (AMENT_PREFIX_PATH, sys.prefix): '
              'hdrrt_ros.nodes._take is not built', file=sys.stderr)
        return []
    include = os.path.join(prefix, 'include')
    lib = os.path.join(prefix, 'lib')
    return [Extension('hdrrt_ros.nodes._take', ['hdrrt_ros/nodes/_take.c'],
                      include_dirs=sorted(os.path.join(include, d) for d in os.listdir(include)
                                          if os.path.isdir(os.path.join(include, d))),
                      library_dirs=[lib], runtime_library_dirs=[lib],
                      libraries=['rcl', 'rcutils', 'rosidl_runtime_c',
                                 'rosidl_typesupport_introspection_c'],
                      extra_compile_args=['-O2', '-std=c11'])]


# the headers the compiled extensions share: a change rebuilds them
_KERNEL_HEADERS = ['hdrrt_ros/core/_kernel_api.h', 'hdrrt_ros/core/_buffers.h']


setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*']),
    # The primitive scene backend's kernel (hdrrt_ros.robot.primitives): plain C against
    # the Python headers, no other dependency; `setup.py develop` (colcon's symlink
    # install) builds it in place next to its source. -fno-math-errno: sqrt inlines to one
    # instruction (the kernel never reads errno; results are unchanged). -ffp-contract=off:
    # its AVX2 variant (chosen at run time) computes the same numbers as the portable one.
    # The nodes' service take (hdrrt_ros.nodes.fast_take): rcl's C API from the ROS 2
    # prefix, so that oversize requests are counted before rclpy converts them.
    # The field's point–polyline distances (hdrrt_ros.core.field.Polylines): plain C
    # against the Python headers, like the primitives kernel; -ffp-contract=off keeps
    # every multiply and add rounded on its own, as numpy's elementwise operations are.
    # The motion cost's compiled path (hdrrt_ros.core.cost, _motion.c): against the Python
    # and numpy headers (numpy's arrays and its own exp loop); it calls the two kernels
    # above through capsules (hdrrt_ros/core/_kernel_api.h).
    ext_modules=[Extension('hdrrt_ros.robot._primitives', ['hdrrt_ros/robot/_primitives.c'],
                           depends=_KERNEL_HEADERS,
                           extra_compile_args=['-O3', '-std=c11', '-fno-math-errno',
                                               '-ffp-contract=off']),
                 Extension('hdrrt_ros.core._polyline', ['hdrrt_ros/core/_polyline.c'],
                           depends=_KERNEL_HEADERS,
                           extra_compile_args=['-O3', '-std=c11', '-fno-math-errno',
                                               '-ffp-contract=off']),
                 Extension('hdrrt_ros.core._motion', ['hdrrt_ros/core/_motion.c'],
                           depends=_KERNEL_HEADERS,
                           include_dirs=[numpy_include()],
                           extra_compile_args=['-O3', '-std=c11', '-fno-math-errno',
                                               '-ffp-contract=off'])]
    + take_extension(),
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
    # ray: the optional distributed backend of hdrrt_bench (--ray ADDRESS), not a default
    # dependency; `make test` installs it beside the venv to test that backend.
    extras_require={'test': ['pytest'], 'ray': ['ray==2.60.0']},
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            # nodes: the node's name
            'planner = hdrrt_ros.nodes.planner_node:main',
            'evaluator = hdrrt_ros.nodes.evaluator_node:main',
            'recorder = hdrrt_ros.nodes.recorder_node:main',
            # every other program: hdrrt_<name>
            'hdrrt_replay = hdrrt_ros.nodes.replay_node:main',
            'hdrrt_bag = hdrrt_ros.io.bags.cli:main',
            'hdrrt_bench = hdrrt_ros.tools.bench.cli:main',
            'hdrrt_profile = hdrrt_ros.tools.profile_planner:main',
            'hdrrt_soak = hdrrt_ros.tools.soak:main',
            'hdrrt_calibrate = hdrrt_ros.tools.calibrate:main',
            'hdrrt_view = hdrrt_ros.tools.view:main',
            'hdrrt_probe = hdrrt_ros.tools.probe:main',
            'hdrrt_regenerate = hdrrt_ros.tools.regenerate:main',
            'hdrrt_conceptual = hdrrt_ros.tools.conceptual:main',
            'hdrrt_demo = hdrrt_ros.tools.dual_arm_demo:main',
            'hdrrt_bvh2bag = hdrrt_ros.tools.bvh2bag:main',
            'hdrrt_map_bag = hdrrt_ros.tools.map_bag:main',
            'hdrrt_mapping_report = hdrrt_ros.tools.mapping_report:main',
            'hdrrt_synergy_report = hdrrt_ros.tools.synergy_report:main',
            'hdrrt_timing_probe = hdrrt_ros.tools.timing_probe:main',
            'hdrrt_timing_report = hdrrt_ros.tools.timing_report:main',
            'hdrrt_mocap_report = hdrrt_ros.tools.mocap_report:main',
            'hdrrt_urdf_gen = hdrrt_ros.tools.urdf_gen:main',
            'hdrrt_recorder_load = hdrrt_ros.tools.recorder_load:main',
            'hdrrt_primitives_gen = hdrrt_ros.tools.primitives_gen:main',
            'hdrrt_scene_bench = hdrrt_ros.tools.scene_backend_bench:main',
            'hdrrt_validate = hdrrt_ros.tools.validate:main',
            'hdrrt_task_endpoints = hdrrt_ros.tools.task_endpoints:main',
            # older names, kept as aliases (docs, scripts and the Makefile use them)
            'hdrrt-bench = hdrrt_ros.tools.bench.cli:main',
            'conceptual = hdrrt_ros.tools.conceptual:main',
            'dual_arm_demo = hdrrt_ros.tools.dual_arm_demo:main',
            'bvh2bag = hdrrt_ros.tools.bvh2bag:main',
            'map_bag = hdrrt_ros.tools.map_bag:main',
            'mapping_report = hdrrt_ros.tools.mapping_report:main',
            'synergy_report = hdrrt_ros.tools.synergy_report:main',
            'mocap_report = hdrrt_ros.tools.mocap_report:main',
            'urdf_gen = hdrrt_ros.tools.urdf_gen:main',
            'recorder_load = hdrrt_ros.tools.recorder_load:main',
        ],
    },
)

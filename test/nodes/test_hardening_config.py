"""Bad configuration files stop each node at start: file and field named, no traceback.

Every case starts the node as a real process (``python -m
hdrrt_ros.nodes.<node> --ros-args ...``) with one bad file; all processes of
the module start at once and each exits within a few seconds. Expected: the
node's configuration exit code (the same for every node, see docs/nodes.md), exactly
one FATAL line naming the file and the field or what is wrong, no Python
traceback. (rcl itself adds an ``[ERROR] [rcl]`` line for an unparsable
``--params-file``.)
"""

from __future__ import annotations

import os
from pathlib import Path
import subprocess
import sys
import time

import pytest
import yaml

try:
    import rclpy  # noqa: F401
except ImportError as exc:  # pragma: no cover - depends on the environment
    if 'COLCON' in os.environ:
        raise
    pytest.skip(f'rclpy is not importable ({exc}); source install/setup.bash',
                allow_module_level=True)

from hdrrt_ros.nodes.runtime import EXIT_CONFIGURATION_ERROR  # noqa: E402 - after the skip

REPO = Path(__file__).resolve().parents[2]
TIMEOUT_S = 300.0     # generous, for all processes together: the machine is shared
MODULES = {'planner': 'hdrrt_ros.nodes.planner_node',
           'evaluator': 'hdrrt_ros.nodes.evaluator_node',
           'recorder': 'hdrrt_ros.nodes.recorder_node'}
EXIT_CODES = {node: EXIT_CONFIGURATION_ERROR for node in MODULES}
CALIBRATION = {'format_version': 1,
               'left': {'shoulder': [0.0, 0.18, 0.0], 'upper_arm_m': 0.3, 'forearm_m': 0.2},
               'right': {'shoulder': [0.0, -0.18, 0.0], 'upper_arm_m': 0.3, 'forearm_m': 0.2}}


def _files(tmp: Path) -> dict[str, Path]:
    """Write the bad files; return them by name."""
    f = {}
    f['params'] = tmp / 'params.yaml'
    f['params'].write_text('node:\n  ros__parameters:\n    x: [1, 2\n')
    f['syntax'] = tmp / 'syntax.yaml'
    f['syntax'].write_text('format_version: 1\nobstacles: [a, b\nq_start: c\n')
    scene = yaml.safe_load((REPO / 'config' / 'assembly_task.yaml').read_text())
    scene['obstacles'][0].pop('size', None)
    scene['obstacles'][0]['radius'] = -1.0
    f['scene'] = tmp / 'scene.yaml'
    f['scene'].write_text(yaml.safe_dump(dict(scene, format_version=2)))
    f['urdf'] = tmp / 'garbage.urdf'
    f['urdf'].write_text('<robot name="x"><link name="a"></robot>\n')
    urdf = (REPO / 'urdf' / 'dual_ur5.urdf').read_text()
    f['urdf_joints'] = tmp / 'joints.urdf'
    f['urdf_joints'].write_text(urdf.replace('"left_wrist_2_joint"', '"left_wrist_x_joint"'))
    limits = yaml.safe_load((REPO / 'config' / 'joint_limits.yaml').read_text())
    limits['joint_limits']['right_elbow_joint']['max_acceleration'] = -3.0
    f['limits'] = tmp / 'joint_limits.yaml'
    f['limits'].write_text(yaml.safe_dump(limits))
    f['cells'] = tmp / 'cells.npz'
    f['cells'].write_bytes(b'PK\x03\x04 not a zip file')
    demos = tmp / 'demos' / 'killed'
    demos.mkdir(parents=True)
    (demos / 'killed.mcap').write_bytes(b'\x89MCAP0\r\n')
    f['demos'] = demos.parent
    f['calibration'] = tmp / 'calibration.yaml'
    f['calibration'].write_text(yaml.safe_dump(CALIBRATION))
    bad = dict(CALIBRATION, left=dict(CALIBRATION['left'], upper_arm_m='long'))
    f['bad_calibration'] = tmp / 'bad_calibration.yaml'
    f['bad_calibration'].write_text(yaml.safe_dump(bad))
    f['deep_calibration'] = tmp / 'deep_calibration.yaml'
    f['deep_calibration'].write_text('[' * 5000 + ']' * 5000)
    f['old_params'] = tmp / 'old_params.yaml'
    f['old_params'].write_text(yaml.safe_dump({'recorder': {'ros__parameters': {
        'calibration_file': str(f['calibration'])}}}))
    f['mapping'] = tmp / 'mapping.yaml'
    f['mapping'].write_text('mapping:\n  no_such_parameter: 1\n')
    return f


#: case -> (node, arguments builder, texts the output must hold)
CASES = {
    'planner-params_file': ('planner', lambda f: ['--params-file', f['params']],
                            ["Couldn't parse params file", 'params.yaml']),
    'planner-scene_syntax': ('planner', lambda f: ['-p', f'planning.scene_file:={f["syntax"]}'],
                             ['syntax.yaml', 'invalid YAML', 'line 2']),
    'planner-scene_field': ('planner', lambda f: ['-p', f'planning.scene_file:={f["scene"]}'],
                            ['scene.yaml', 'format_version', 'expected 1']),
    'planner-urdf_xml': ('planner', lambda f: ['-p', f'planning.urdf_file:={f["urdf"]}'],
                         ['garbage.urdf', 'not well-formed XML at line 1']),
    'planner-urdf_joints': ('planner',
                            lambda f: ['-p', f'planning.urdf_file:={f["urdf_joints"]}'],
                            ['joints.urdf', "joint 'left_wrist_2_joint' missing"]),
    'planner-joint_limits': ('planner',
                             lambda f: ['-p', f'planning.joint_limits_file:={f["limits"]}'],
                             ['joint_limits.yaml', 'right_elbow_joint.max_acceleration']),
    'planner-cells': ('planner', lambda f: ['-p', f'planning.cells_file:={f["cells"]}'],
                      ['cells.npz', 'not a readable cells file']),
    'planner-demonstrations': ('planner',
                               lambda f: ['-p', f'planning.demonstrations:=["{f["demos"]}"]'],
                               ['demonstrations:', 'killed/metadata.yaml: missing',
                                'reindex']),
    'evaluator-params_file': ('evaluator', lambda f: ['--params-file', f['params']],
                              ["Couldn't parse params file", 'params.yaml']),
    'evaluator-cells': ('evaluator', lambda f: ['-p', f'evaluation.cells_file:={f["cells"]}'],
                        ['cells.npz', 'not a readable cells file']),
    'evaluator-old_name': ('evaluator', lambda f: ['-p', 'resample_step:=0.02'],
                           ['resample_step -> evaluation.resample_step', 'docs/migration.md']),
    'recorder-old_params_file': ('recorder', lambda f: ['--params-file', f['old_params']],
                                 ['calibration_file -> recording.calibration_file']),
    'recorder-old_name': ('recorder', lambda f: ['-p', 'output_dir:=/tmp'],
                          ['output_dir -> recording.output_dir', 'docs/migration.md']),
    'recorder-params_file': ('recorder', lambda f: ['--params-file', f['params']],
                             ["Couldn't parse params file", 'params.yaml']),
    'recorder-calibration_field': (
        'recorder', lambda f: ['-p', f'recording.calibration_file:={f["bad_calibration"]}'],
        ['bad_calibration.yaml', 'left', 'upper_arm_m']),
    'recorder-calibration_nested': (
        'recorder', lambda f: ['-p', f'recording.calibration_file:={f["deep_calibration"]}'],
        ['deep_calibration.yaml', 'nested too deeply']),
    'recorder-mapping_file': (
        'recorder', lambda f: ['-p', f'recording.calibration_file:={f["calibration"]}',
                               '-p', f'recording.mapping_file:={f["mapping"]}'],
        ['mapping.yaml', 'no_such_parameter']),
    'recorder-output_dir': (
        'recorder', lambda f: ['-p', f'recording.calibration_file:={f["calibration"]}',
                               '-p', 'recording.output_dir:=/proc/hdrrt_ros_bags'],
        ["output_dir '/proc/hdrrt_ros_bags' is not a writable directory"]),
}


@pytest.fixture(scope='module')
def outcomes(tmp_path_factory):
    """Start every case at once; return case -> (exit code, output)."""
    tmp = tmp_path_factory.mktemp('config')
    files = _files(tmp)
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join([str(REPO), env.get('PYTHONPATH', '')])
    env['RCUTILS_COLORIZED_OUTPUT'] = '0'
    procs = {}
    for case, (node, args, _) in CASES.items():
        log = (tmp / f'{case}.log').open('w')
        cmd = [sys.executable, '-m', MODULES[node], '--ros-args',
               *[str(a) for a in args(files)]]
        procs[case] = (subprocess.Popen(cmd, env=env, cwd=tmp, stdout=log,
                                        stderr=subprocess.STDOUT), log)
    out = {}
    deadline = time.monotonic() + TIMEOUT_S
    try:
        for case, (proc, log) in procs.items():
            try:
                code = proc.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                code = None
            log.close()
            out[case] = (code, (tmp / f'{case}.log').read_text())
    finally:
        for proc, _ in procs.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    return out


@pytest.mark.parametrize('case', sorted(CASES))
def test_bad_file_fails_fast_naming_file_and_field(outcomes, case):
    node, _, expected = CASES[case]
    code, text = outcomes[case]
    assert code == EXIT_CODES[node], f'{case}: exit code {code}\n{text}'
    assert 'Traceback' not in text, text
    fatal = [line for line in text.splitlines() if '[FATAL]' in line]
    assert len(fatal) == 1, text
    assert f'[{node}]' in fatal[0], fatal
    for part in expected:
        assert part in fatal[0], (part, fatal[0])

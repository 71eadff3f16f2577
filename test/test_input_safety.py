"""Safety of inputs: no eval, shell or pickle; bounded parsers; no paths in requests.

* The package source is parsed (``ast``, so comments and docstrings that
  mention e.g. "pickle" do not count) and every call or import that would
  run or unpickle input is refused: ``eval``/``exec``/``compile``/
  ``__import__``, ``os.system``/``os.popen``/``os.exec*``/``os.spawn*``,
  ``shell=True``, ``yaml.load``/``unsafe_load``/``full_load`` and PyYAML's
  unsafe loaders, ``pickle``/``marshal``/``shelve``/``dill``, and
  ``allow_pickle=True``. Subprocesses get argument lists, never a string.
* Every YAML configuration loader refuses an oversized file without reading
  it, a directory, a syntax error and a document nested too deeply for
  PyYAML's recursive constructor, each as its own error class naming the
  file; the URDF loader refuses a non-XML file before pinocchio sees it.
* The interface definitions carry no file path: paths come only from
  parameters.
"""

from __future__ import annotations

import ast
import os
from pathlib import Path
import re

import numpy as np
import pytest

from hdrrt_ros.robot.scene import load_assembly_task, SceneFileError
from hdrrt_ros.core.errors import HdrrtError, InvalidParameterError
from hdrrt_ros.capture.calibration import Calibration, CalibrationError
from hdrrt_ros.capture.mapping import load_mapping_params
from hdrrt_ros.io.files import MAX_YAML_BYTES
from hdrrt_ros.io.resources import find_share_file
from hdrrt_ros.robot.description import RobotDescription, RobotDescriptionError
from hdrrt_ros.robot.model import DualArmRobot
from hdrrt_ros.core.timing import JointLimitsError
from hdrrt_ros.robot.limits import load_joint_limits, MAX_JOINT_LIMITS_BYTES

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / 'hdrrt_ros'
INTERFACES = ROOT / 'interfaces' / 'hdrrt_interfaces'

_FORBIDDEN_NAMES = {'eval', 'exec', 'compile', '__import__'}
_FORBIDDEN_ATTRIBUTES = {
    ('os', 'system'), ('os', 'popen'), ('yaml', 'load'), ('yaml', 'unsafe_load'),
    ('yaml', 'full_load'), ('yaml', 'load_all'), ('yaml', 'unsafe_load_all'),
    ('yaml', 'Loader'), ('yaml', 'UnsafeLoader'), ('yaml', 'FullLoader'),
}
_FORBIDDEN_MODULES = {'pickle', 'cPickle', 'marshal', 'shelve', 'dill', 'cloudpickle'}
_SUBPROCESS_CALLS = {'Popen', 'run', 'call', 'check_call', 'check_output'}


def _violations(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding='utf-8'), filename=str(path))
    out = []

    def at(node: ast.AST, what: str) -> None:
        out.append(f'{path.relative_to(ROOT)}:{node.lineno}: {what}')

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split('.')[0] in _FORBIDDEN_MODULES:
                    at(node, f'import {alias.name}')
        elif isinstance(node, ast.ImportFrom):
            if (node.module or '').split('.')[0] in _FORBIDDEN_MODULES:
                at(node, f'from {node.module} import ...')
        elif isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            pair = (node.value.id, node.attr)
            if pair in _FORBIDDEN_ATTRIBUTES or (
                    node.value.id == 'os' and re.match(r'^(exec|spawn)', node.attr)):
                at(node, '.'.join(pair))
        elif isinstance(node, ast.Call):
            func = node.func
            if isinstance(func, ast.Name) and func.id in _FORBIDDEN_NAMES:
                at(node, f'{func.id}()')
            for kw in node.keywords:
                if kw.arg in ('shell', 'allow_pickle') and not (
                        isinstance(kw.value, ast.Constant) and kw.value.value is False):
                    at(node, f'{kw.arg}={ast.unparse(kw.value)}')
            name = func.attr if isinstance(func, ast.Attribute) else getattr(func, 'id', '')
            owner = func.value.id if isinstance(func, ast.Attribute) and isinstance(
                func.value, ast.Name) else ''
            if owner == 'subprocess' and name in _SUBPROCESS_CALLS and node.args and isinstance(
                    node.args[0], (ast.Constant, ast.JoinedStr, ast.BinOp)):
                at(node, f'subprocess.{name} with a command string')
    return out


def test_package_source_runs_no_input():
    files = sorted(PACKAGE.rglob('*.py'))
    assert len(files) > 30, files
    found = [v for f in files for v in _violations(f)]
    assert not found, 'unsafe constructs in the package:\n' + '\n'.join(found)


def test_the_checker_finds_what_it_forbids(tmp_path):
    bad = tmp_path / 'bad.py'
    bad.write_text('import pickle\nimport os, subprocess, yaml\nimport numpy as np\n'
                   'eval("1")\nexec("x = 1")\nos.system("ls")\nyaml.load(s, Loader=yaml.Loader)\n'
                   'np.load(f, allow_pickle=True)\nsubprocess.run("ls", shell=True)\n'
                   'subprocess.Popen(f"ls {x}")\nos.execv("/bin/ls", [])\n'
                   'from marshal import loads\n')
    global ROOT
    saved, ROOT = ROOT, tmp_path
    try:
        found = _violations(bad)
    finally:
        ROOT = saved
    kinds = ' '.join(found)
    for what in ('import pickle', 'eval()', 'exec()', 'os.system', 'yaml.load', 'yaml.Loader',
                 'allow_pickle=True', 'shell=True', 'command string', 'os.execv', 'marshal'):
        assert what in kinds, (what, found)
    ok = tmp_path / 'ok.py'
    ok.write_text('"""Never pickle, never eval()."""\nimport yaml\nimport numpy as np\n'
                  'yaml.safe_load(s)\nnp.load(f, allow_pickle=False)\nx.eval()\n')
    assert _violations(ok) == []


def _interface_fields() -> list[tuple[str, str, str]]:
    out = []
    for f in sorted(INTERFACES.glob('*/*.*')):
        if f.suffix not in ('.msg', '.srv', '.action'):
            continue
        for line in f.read_text().splitlines():
            line = line.split('#', 1)[0].strip()
            if not line or line == '---' or '=' in line:
                continue  # blank, separator or constant
            typ, name = line.split()[:2]
            out.append((f.name, typ, name))
    return out


def test_no_request_carries_a_file_path():
    """File paths come only from parameters: no interface field names a path/file/dir/URL."""
    fields = _interface_fields()
    assert len(fields) > 20, fields
    strings = [(f, n) for f, t, n in fields if t.startswith('string')]
    assert ('PlanPath.srv', 'planner_id') in strings   # the parser sees the string fields
    pathlike = [(f, n) for f, n in strings
                if re.search(r'path|file|dir|folder|url|uri|bag|yaml|urdf', n, re.I)]
    assert not pathlike, f'string fields that look like paths: {pathlike}'


# -- bounded, failure-specific YAML loaders ---------------------------------------------------

def _limits(path: Path) -> object:
    return load_joint_limits(path, ['left_shoulder_pan_joint'])


LOADERS = {
    'robot description': (RobotDescription.from_yaml, RobotDescriptionError, MAX_YAML_BYTES),
    'scene': (load_assembly_task, SceneFileError, MAX_YAML_BYTES),
    'calibration': (Calibration.from_yaml, CalibrationError, 1024 * 1024),
    'mapping parameters': (load_mapping_params, InvalidParameterError, 1024 * 1024),
    'joint limits': (_limits, JointLimitsError, MAX_JOINT_LIMITS_BYTES),
}
BAD_YAML = {
    'syntax': (lambda cap: b'a: [1, 2\nb: c\n', r'invalid YAML .*line 2'),
    'nested': (lambda cap: b'[' * 5000 + b']' * 5000, 'nested too deeply'),
    'oversized': (lambda cap: b'a: ' + b'x' * cap + b'\n', 'at most'),
    'binary': (lambda cap: b'\x00\x01\x02\xff', '.'),
}


@pytest.mark.parametrize('kind', sorted(BAD_YAML))
@pytest.mark.parametrize('loader', sorted(LOADERS))
def test_yaml_loaders_refuse_bad_files_naming_them(tmp_path, loader, kind):
    load, error, cap = LOADERS[loader]
    content, match = BAD_YAML[kind]
    path = tmp_path / f'{kind}.yaml'
    path.write_bytes(content(cap))
    with pytest.raises(error, match=match) as info:
        load(path)
    assert str(path) in str(info.value)
    assert '\n' not in str(info.value)          # one log line


@pytest.mark.parametrize('loader', sorted(LOADERS))
def test_yaml_loaders_refuse_directories_and_missing_files(tmp_path, loader):
    load, error, _ = LOADERS[loader]
    with pytest.raises(error, match='not a regular file'):
        load(tmp_path)
    with pytest.raises(error, match='cannot read .*No such file'):
        load(tmp_path / 'missing.yaml')


@pytest.mark.skipif(not Path('/dev/zero').exists(), reason='needs /dev/zero')
def test_a_device_is_not_read():
    with pytest.raises(SceneFileError, match='not a regular file'):
        load_assembly_task('/dev/zero')


@pytest.mark.parametrize('content, match', [
    (b'', 'not well-formed XML at line 1'),
    (b'<robot name="x"><link name="a"></robot>', r'not well-formed XML at line 1, column \d+'),
    (b'\x89PNG\r\n\x1a\n' + bytes(64), 'not well-formed XML'),
    (b'<sdf version="1.6"><model name="x"/></sdf>', r'root element <sdf>; expected a URDF'),
])
def test_urdf_that_is_not_xml_is_refused_before_pinocchio(tmp_path, content, match):
    path = tmp_path / 'robot.urdf'
    path.write_bytes(content)
    with pytest.raises(RobotDescriptionError, match=match) as info:
        DualArmRobot(path)
    assert str(path) in str(info.value)


def test_urdf_without_the_joints_names_the_joint(tmp_path):
    text = find_share_file('urdf/dual_ur5.urdf').read_text()
    path = tmp_path / 'robot.urdf'
    path.write_text(text.replace('"right_elbow_joint"', '"right_knee_joint"'))
    with pytest.raises(RobotDescriptionError, match="joint 'right_elbow_joint' missing"):
        DualArmRobot(path)


def test_plan_request_joint_name_lists_are_answered_with_a_bounded_message():
    try:
        from hdrrt_ros.nodes.messages import MessageError, positions_by_name
    except ImportError as exc:  # pragma: no cover - depends on the environment
        if 'COLCON' in os.environ:
            raise
        pytest.skip(f'ROS message packages are not importable ({exc}); source '
                    f'install/setup.bash')
    joints = [f'{s}_{j}' for s in ('left', 'right') for j in (
        'shoulder_pan_joint', 'shoulder_lift_joint', 'elbow_joint', 'wrist_1_joint',
        'wrist_2_joint', 'wrist_3_joint')]
    n = 100_000
    names = [f'joint_{i}' for i in range(n)]
    with pytest.raises(MessageError) as info:
        positions_by_name(names, np.zeros(n), joints, what='start')
    assert 'unknown joint name' in str(info.value) and f'{n} in all' in str(info.value)
    assert len(str(info.value)) < 2000, len(str(info.value))
    assert isinstance(info.value, HdrrtError)

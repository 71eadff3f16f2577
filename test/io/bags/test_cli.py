"""io/bags/cli.py: the hdrrt_bag command; the package imports without rclpy."""

from __future__ import annotations

import subprocess
import sys

import pytest

from hdrrt_ros.io import bags

from bagdata import JS_TOPIC, ROOT


def test_command_line(demo_bag, tmp_path, capsys):
    path, _ = demo_bag
    assert bags.main(['info', str(path)]) == 0
    out = capsys.readouterr().out
    assert f'{JS_TOPIC}  {bags.JOINT_STATE}  300 messages' in out
    assert 'calibration, mapping_report' in out
    assert bags.main(['reindex', str(path)]) == 0
    assert 'metadata.yaml written' in capsys.readouterr().out
    assert bags.main(['info', str(tmp_path / 'nope')]) == 1
    assert 'error: ' in capsys.readouterr().err


def test_help_names_the_command(capsys):
    with pytest.raises(SystemExit):
        bags.main(['--help'])
    assert capsys.readouterr().out.startswith('usage: hdrrt_bag ')


def test_io_layer_imports_without_rclpy():
    code = ("import sys, hdrrt_ros.io, hdrrt_ros.io.bags; "
            "assert 'rclpy' not in sys.modules, 'rclpy loaded'")
    done = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=120, check=False, cwd=ROOT)
    assert done.returncode == 0, done.stderr

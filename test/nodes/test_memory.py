"""The node processes' heap controls and the opt-in memory report (nodes/memory.py)."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

from hdrrt_ros.core.errors import InvalidParameterError
from hdrrt_ros.nodes import memory
from hdrrt_ros.nodes.memory import MemoryParams, MemoryReport

glibc = pytest.mark.skipif(memory.malloc_info() is None, reason='needs glibc (mallinfo2)')


def test_params_default_on_and_validated():
    assert MemoryParams().malloc_arena_max == 2
    assert MemoryParams().trim_after_request is True
    with pytest.raises(InvalidParameterError, match='malloc_arena_max'):
        MemoryParams(malloc_arena_max=-1)
    assert 'glibc default' in memory.apply_malloc_params(MemoryParams(malloc_arena_max=0))


@glibc
def test_trim_returns_freed_heap_pages():
    # many small blocks freed in the middle of the heap stay with malloc until trimmed
    blocks = [bytearray(4000) for _ in range(20_000)]
    keep = blocks[-1]
    del blocks
    before = memory.malloc_info()
    memory.trim_malloc()
    after = memory.malloc_info()
    assert after.in_use <= before.in_use + 2 ** 20
    assert after.free <= before.free
    assert keep


@glibc
def test_arena_limit_applies_in_a_fresh_process():
    # process-wide: checked in a child, whose threads then share at most two arenas
    code = textwrap.dedent('''
        import threading
        from hdrrt_ros.nodes.memory import MemoryParams, apply_malloc_params
        print(apply_malloc_params(MemoryParams(malloc_arena_max=2)))
        def work():
            for _ in range(200):
                b = [bytearray(256) for _ in range(100)]
        threads = [threading.Thread(target=work) for _ in range(8)]
        [t.start() for t in threads]
        [t.join() for t in threads]
        import ctypes, ctypes.util
        libc = ctypes.CDLL(ctypes.util.find_library('c'))
        libc.malloc_stats()
    ''')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=120, check=True)
    assert 'at most 2' in out.stdout
    arenas = out.stderr.count('Arena ')
    assert 1 <= arenas <= 2, out.stderr


def test_report_line_and_tracemalloc_diff():
    lines: list[str] = []
    report = MemoryReport(3600.0, lines.append, trace_frames=1)
    try:
        first = report.line()
        grown = [bytearray(1000) for _ in range(2000)]
        second = report.line()
    finally:
        report.stop()
        import tracemalloc
        tracemalloc.stop()
    assert first.startswith('memory: RSS ') and 'Python traced' in first
    assert 'grown since the first report' in second and 'test_memory.py' in second
    assert grown


def test_report_from_environment(monkeypatch):
    monkeypatch.delenv('HDRRT_MEMORY_REPORT', raising=False)
    assert memory.memory_report_from_env(print) is None
    monkeypatch.setenv('HDRRT_MEMORY_REPORT', 'soon')
    with pytest.raises(InvalidParameterError, match='HDRRT_MEMORY_REPORT'):
        memory.memory_report_from_env(print)
    monkeypatch.setenv('HDRRT_MEMORY_REPORT', '-1')
    with pytest.raises(InvalidParameterError, match='period'):
        memory.memory_report_from_env(print)
    monkeypatch.setenv('HDRRT_MEMORY_REPORT', '3600')
    report = memory.memory_report_from_env(print)
    assert report is not None and report.period_s == 3600.0
    report.stop()


def test_dds_profile_is_loaded_unless_the_environment_decides():
    import xml.etree.ElementTree as ET

    env: dict[str, str] = {}
    assert 'allocated per sample' in memory.dds_memory_env(env)
    assert env['RMW_FASTRTPS_USE_QOS_FROM_XML'] == '1'
    root = ET.parse(env['FASTRTPS_DEFAULT_PROFILES_FILE']).getroot()
    policies = [e.text for e in root.iter() if e.tag.endswith('historyMemoryPolicy')]
    assert policies == ['DYNAMIC', 'DYNAMIC']
    for given in ({'HDRRT_DDS_DYNAMIC_MEMORY': '0'},
                  {'RMW_IMPLEMENTATION': 'rmw_cyclonedds_cpp'},
                  {'FASTRTPS_DEFAULT_PROFILES_FILE': '/etc/my_profile.xml'},
                  {'RMW_FASTRTPS_USE_QOS_FROM_XML': '0'}):
        env = dict(given)
        memory.dds_memory_env(env)
        assert env == given

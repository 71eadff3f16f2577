"""A node process's heap: glibc's malloc arenas, trimming, and an opt-in memory report.

A long-running node serves requests from several executor threads. glibc
gives threads that contend for the heap arenas of their own (up to eight per
core) and returns freed memory of an arena to the system only from its top,
so a process whose threads allocate and free large numpy buffers can keep
resident memory that Python no longer uses. :class:`MemoryParams` (ROS
namespace ``memory``) bounds that: ``malloc_arena_max`` arenas
(``mallopt(M_ARENA_MAX)``, set when the node starts, before its executor
threads exist) and ``trim_after_request`` (``malloc_trim(0)`` after each
plan, returning every arena's free pages). Both need glibc;
elsewhere they do nothing and the node logs that once.

The middleware's buffers: rmw_fastrtps keeps every pooled sample buffer of
a reader or writer at the largest sample it has held, so a service that
gets bursts of small requests and, now and then, a huge one (80 000 joint
names: 2.9 MB) ends up with every buffer of its pool at the huge size, and
a transient-local topic's history of trajectories grows towards its depth x
the largest trajectory. :func:`dds_memory_env` makes the planner process
load ``config/middleware/fastdds_dynamic_memory.xml`` (history memory
policy DYNAMIC: a buffer per sample, at its size, freed with it) before
rclpy starts, unless the environment names a Fast DDS profile of its own,
uses another RMW, or sets ``HDRRT_DDS_DYNAMIC_MEMORY=0``.

Debugging a growth (``docs/hardening.md``, soak): the environment variable
``HDRRT_MEMORY_REPORT=<period s>`` makes the node log one line per period
with its RSS, glibc's heap in use and free (``mallinfo2``) and, when
``HDRRT_TRACEMALLOC=<frames>`` is set too, Python's traced memory and the
ten sites whose traced memory grew most since the first report
(``tracemalloc`` snapshot diff; tracing slows Python down severalfold, so it
is for diagnosis only).
"""

from __future__ import annotations

import ctypes
import ctypes.util
from dataclasses import dataclass
import os
from pathlib import Path
import threading
import tracemalloc
from typing import Callable, NamedTuple

from ..core.errors import HdrrtError, InvalidParameterError
from ..core.params import param, ParamsBase

__all__ = ['DDS_PROFILE', 'MallocInfo', 'MemoryParams', 'MemoryReport',
           'apply_malloc_params', 'dds_memory_env', 'limit_malloc_arenas', 'malloc_info',
           'memory_report_from_env', 'rss_mb', 'trim_malloc']

#: ``mallopt`` option of glibc's ``<malloc.h>``: the largest number of arenas.
_M_ARENA_MAX = -8


#: Fast DDS profile of the planner process, relative to the package share.
DDS_PROFILE = 'config/middleware/fastdds_dynamic_memory.xml'
_PROFILE_VARIABLES = ('FASTRTPS_DEFAULT_PROFILES_FILE', 'FASTDDS_DEFAULT_PROFILES_FILE',
                      'RMW_FASTRTPS_USE_QOS_FROM_XML')


def dds_memory_env(environ: dict[str, str] | None = None) -> str:
    """Make this process's Fast DDS allocate sample buffers per sample (module docstring).

    Sets ``FASTRTPS_DEFAULT_PROFILES_FILE`` to :data:`DDS_PROFILE` and
    ``RMW_FASTRTPS_USE_QOS_FROM_XML=1`` (so rmw_fastrtps leaves the profile's
    history memory policy in place) in ``environ`` (``os.environ`` by
    default), which must happen before rclpy starts. Nothing is changed when
    ``HDRRT_DDS_DYNAMIC_MEMORY`` is ``0``, ``RMW_IMPLEMENTATION`` names another
    middleware, or the environment already sets one of those variables.
    Returns a phrase for the node's start-up log line.
    """
    env = os.environ if environ is None else environ
    if env.get('HDRRT_DDS_DYNAMIC_MEMORY', '1').strip() == '0':
        return 'DDS sample buffers: middleware default (HDRRT_DDS_DYNAMIC_MEMORY=0)'
    rmw = env.get('RMW_IMPLEMENTATION', '').strip()
    if rmw not in ('', 'rmw_fastrtps_cpp'):
        return f'DDS sample buffers: {rmw}\'s default'
    given = [name for name in _PROFILE_VARIABLES if env.get(name)]
    if given:
        return f'DDS sample buffers: the environment\'s Fast DDS profile ({", ".join(given)})'
    try:
        from ..io.resources import find_share_file
        profile = find_share_file(DDS_PROFILE)
    except HdrrtError as err:
        return f'DDS sample buffers: middleware default ({err})'
    env['FASTRTPS_DEFAULT_PROFILES_FILE'] = str(profile)
    env['RMW_FASTRTPS_USE_QOS_FROM_XML'] = '1'
    return f'DDS sample buffers: allocated per sample ({profile.name})'


@dataclass(frozen=True)
class MemoryParams(ParamsBase):
    """How a node bounds its heap (ROS namespace ``memory``, read once at start)."""

    malloc_arena_max: int = param(2, 0, 64,
                                  'glibc malloc arenas of the process (mallopt M_ARENA_MAX), '
                                  'set at start; 0 keeps glibc\'s default of 8 per core')
    trim_after_request: bool = param(True, None, None,
                                     'return the heap\'s free pages to the system '
                                     '(malloc_trim) after each plan')


class MallocInfo(NamedTuple):
    """glibc's heap figures (``mallinfo2``) [bytes]."""

    arena: int
    """Obtained from the system by sbrk/arena growth (not mmapped chunks)."""
    mmapped: int
    """In chunks mmapped on their own (large allocations)."""
    in_use: int
    """Allocated and not freed (arenas)."""
    free: int
    """Freed but kept by the arenas."""


class _Mallinfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in
                ('arena', 'ordblks', 'smblks', 'hblks', 'hblkhd', 'usmblks', 'fsmblks',
                 'uordblks', 'fordblks', 'keepcost')]


def _libc() -> ctypes.CDLL | None:
    name = ctypes.util.find_library('c')
    try:
        libc = ctypes.CDLL(name) if name else None
    except OSError:
        return None
    if libc is None or not all(hasattr(libc, f) for f in ('mallopt', 'malloc_trim')):
        return None
    return libc


_LIBC = _libc()


def limit_malloc_arenas(count: int) -> bool:
    """Set glibc's largest number of malloc arenas (``mallopt(M_ARENA_MAX, count)``).

    Arenas that exist stay; threads started later share at most ``count``.
    Returns False when the C library is not glibc or refuses the value.
    """
    if _LIBC is None:
        return False
    return bool(_LIBC.mallopt(ctypes.c_int(_M_ARENA_MAX), ctypes.c_int(int(count))))


def trim_malloc() -> bool:
    """Return the free pages of every malloc arena to the system (``malloc_trim(0)``).

    Returns whether glibc released memory (False also without glibc).
    """
    if _LIBC is None:
        return False
    return bool(_LIBC.malloc_trim(ctypes.c_size_t(0)))


def malloc_info() -> MallocInfo | None:
    """Return glibc's heap figures summed over the arenas, or None without ``mallinfo2``."""
    if _LIBC is None or not hasattr(_LIBC, 'mallinfo2'):
        return None
    _LIBC.mallinfo2.restype = _Mallinfo2
    m = _LIBC.mallinfo2()
    return MallocInfo(arena=m.arena, mmapped=m.hblkhd, in_use=m.uordblks, free=m.fordblks)


def apply_malloc_params(params: MemoryParams) -> str:
    """Apply ``malloc_arena_max`` now; return a phrase for the node's start-up log line."""
    trim = 'trim after each plan' if params.trim_after_request else 'no trim'
    if params.malloc_arena_max == 0:
        return f'malloc arenas: glibc default, {trim}'
    if not limit_malloc_arenas(params.malloc_arena_max):
        return (f'malloc arenas: NOT limited to {params.malloc_arena_max} (not glibc), '
                f'{trim}')
    return f'malloc arenas: at most {params.malloc_arena_max}, {trim}'


def rss_mb(pid: int | None = None) -> float:
    """Return the resident set size of process ``pid`` (this one by default) [MB], NaN if gone."""
    try:
        for line in Path(f'/proc/{pid or os.getpid()}/status').read_text().splitlines():
            if line.startswith('VmRSS:'):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return float('nan')


def _rss_parts_mb() -> dict[str, float]:
    """Return this process's RSS split into anonymous, file-backed and shared memory [MB]."""
    parts = {}
    try:
        for line in Path('/proc/self/status').read_text().splitlines():
            key = line.split(':')[0]
            if key in ('RssAnon', 'RssFile', 'RssShmem'):
                parts[key[3:].lower()] = int(line.split()[1]) / 1024
    except OSError:
        pass
    return parts


class MemoryReport:
    """Log this process's memory every ``period_s`` from a daemon thread (diagnosis only).

    Parameters
    ----------
    period_s : float
        Between two lines [s].
    log : callable
        Takes one line (e.g. a node logger's ``info``).
    trace_frames : int
        0: no tracemalloc. Otherwise tracemalloc is started with that many
        frames per trace, and each line adds Python's traced memory and the
        ten sites that grew most since the first line.
    """

    def __init__(self, period_s: float, log: Callable[[str], None],
                 trace_frames: int = 0) -> None:
        if not period_s > 0:
            raise ValueError(f'memory report period must be > 0 s, got {period_s}')
        self.period_s = period_s
        self._log = log
        self._frames = int(trace_frames)
        self._baseline: tracemalloc.Snapshot | None = None
        self._stop = threading.Event()
        if self._frames > 0 and not tracemalloc.is_tracing():
            tracemalloc.start(self._frames)
        self._thread = threading.Thread(target=self._run, name='memory_report', daemon=True)
        self._thread.start()

    def line(self) -> str:
        """Return one report: RSS, heap and, when tracing, the tracemalloc snapshot diff."""
        text = f'memory: RSS {rss_mb():.1f} MB'
        parts = _rss_parts_mb()
        if parts:
            text += ' (' + ', '.join(f'{k} {v:.1f}' for k, v in parts.items()) + ')'
        info = malloc_info()
        if info is not None:
            text += (f', malloc in use {info.in_use / 2**20:.1f} MB, free in arenas '
                     f'{info.free / 2**20:.1f} MB, arenas {info.arena / 2**20:.1f} MB, '
                     f'mmapped {info.mmapped / 2**20:.1f} MB')
        if tracemalloc.is_tracing():
            current, peak = tracemalloc.get_traced_memory()
            text += f'; Python traced {current / 2**20:.1f} MB (peak {peak / 2**20:.1f} MB)'
            snapshot = tracemalloc.take_snapshot().filter_traces(
                [tracemalloc.Filter(False, tracemalloc.__file__)])
            if self._baseline is None:
                self._baseline = snapshot
            else:
                top = snapshot.compare_to(self._baseline, 'traceback')[:10]
                text += '; grown since the first report: ' + ' | '.join(
                    f'{s.size_diff / 1024:+.0f} KiB ({s.count_diff:+d}) at '
                    + ' < '.join(f'{Path(f.filename).name}:{f.lineno}'
                                 for f in s.traceback[:3])
                    for s in top)
        return text

    def _run(self) -> None:
        while not self._stop.wait(self.period_s):
            try:
                self._log(self.line())
            except Exception as err:   # noqa: BLE001 - a report must not end the node
                self._log(f'memory report failed: {type(err).__name__}: {err}')

    def stop(self) -> None:
        """End the report thread (within one period)."""
        self._stop.set()


def memory_report_from_env(log: Callable[[str], None]) -> MemoryReport | None:
    """Start a :class:`MemoryReport` if ``HDRRT_MEMORY_REPORT`` is set (module docstring).

    Raises
    ------
    InvalidParameterError
        ``HDRRT_MEMORY_REPORT`` or ``HDRRT_TRACEMALLOC`` is not a number, or the
        period is not positive (the node then stops at start, naming them).
    """
    period = os.environ.get('HDRRT_MEMORY_REPORT', '').strip()
    if not period:
        return None
    frames = os.environ.get('HDRRT_TRACEMALLOC', '').strip() or '0'
    try:
        return MemoryReport(float(period), log, trace_frames=int(frames))
    except ValueError as err:
        raise InvalidParameterError(
            f'environment HDRRT_MEMORY_REPORT={period!r}, HDRRT_TRACEMALLOC={frames!r}: '
            f'expected a period > 0 [s] and a frame count: {err}') from err

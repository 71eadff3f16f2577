#!/usr/bin/env python3
"""Point the ROS 2 wheels' exported CMake files at this venv's Python and numpy headers.

The ``ros-*`` message wheels on PyPI are built in a manylinux container, and
their ``share/<pkg>/cmake/export_<pkg>__rosidl_generator_pyExport.cmake`` files
keep that container's include directories, e.g.
``/opt/python/cp311-cp311/include/python3.11`` and
``/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include``.
CMake refuses to configure a package that links these targets (any interface
package, e.g. ``hdrrt_interfaces``) because the directories do not exist. This
script replaces them with the include directories of the interpreter that runs
it and of the numpy it imports. It is idempotent: a second run finds nothing to
replace. Run it with the venv's interpreter after every ``pip install``::

    .venv/bin/python tools/fix_wheel_cmake.py            # fixes .venv/share
    .venv/bin/python tools/fix_wheel_cmake.py --check    # exit 1 if unfixed

The Makefile's venv step does this. Any Python 3 version works: the container
paths are matched for every ``cpXY``, and the replacements come from
``sysconfig`` and ``numpy.get_include()``.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import sysconfig
from pathlib import Path

#: The manylinux container's Python include directory, for any CPython 3.x.
PYTHON_INCLUDE = re.compile(r'/opt/python/cp3\d+-cp3\d+t?/include/python3\.\d+t?')
#: The manylinux container's numpy include directory (numpy 2: ``_core``; 1.x: ``core``).
NUMPY_INCLUDE = re.compile(
    r'/opt/python/cp3\d+-cp3\d+t?/lib/python3\.\d+t?/site-packages/numpy/_?core/include')
#: Anything else from the container that would still break CMake after the fix.
LEFTOVER = re.compile(r'/opt/python/cp3\d+[^";)\s]*')


class FixError(Exception):
    """A header directory is missing or a container path is left after the fix."""


def include_dirs() -> tuple[str, str]:
    """Return the real (Python, numpy) include directories of this interpreter.

    Raises
    ------
    FixError
        When ``Python.h`` or numpy's headers are not installed.
    """
    python_inc = sysconfig.get_paths()['include']
    if not os.path.isfile(os.path.join(python_inc, 'Python.h')):
        raise FixError(
            f'{python_inc}/Python.h not found: the Python development headers of '
            f'{sys.executable} (Python {sys.version_info[0]}.{sys.version_info[1]}) are '
            f'needed to build interface packages; install them (Debian/Ubuntu: '
            f'apt-get install python3-dev, or python{sys.version_info[0]}.'
            f'{sys.version_info[1]}-dev) and rerun')
    try:
        import numpy
    except ImportError as exc:
        raise FixError(f'numpy does not import in {sys.executable} ({exc}): install the '
                       f'requirements into this venv first') from exc
    numpy_inc = numpy.get_include()
    if not os.path.isfile(os.path.join(numpy_inc, 'numpy', 'arrayobject.h')):
        raise FixError(f'{numpy_inc}/numpy/arrayobject.h not found: numpy '
                       f'{numpy.__version__} in {sys.executable} ships no C headers')
    return python_inc, numpy_inc


def cmake_files(prefix: Path) -> list[Path]:
    """Return every ``*.cmake`` file under ``<prefix>/share``, sorted."""
    return sorted(p for p in (prefix / 'share').rglob('*.cmake') if p.is_file())


def fix(prefix: Path, *, check: bool = False) -> list[Path]:
    """Replace the container include directories in the CMake files under a prefix.

    Parameters
    ----------
    prefix
        The venv (or any install prefix) whose ``share/**/*.cmake`` to fix.
    check
        Only report: change nothing.

    Returns
    -------
    list of Path
        The files that were changed (``check``: that need a change).

    Raises
    ------
    FixError
        When the headers are missing, or a container path other than the two
        known ones remains in a file.
    """
    python_inc, numpy_inc = include_dirs()
    changed = []
    for path in cmake_files(prefix):
        text = path.read_text(encoding='utf-8')
        if '/opt/python/' not in text:
            continue
        new = NUMPY_INCLUDE.sub(numpy_inc.replace('\\', '/'), text)
        new = PYTHON_INCLUDE.sub(python_inc.replace('\\', '/'), new)
        left = LEFTOVER.search(new)
        if left:
            raise FixError(f'{path}: container path {left.group(0)!r} is neither the Python '
                           f'nor the numpy include directory; this script does not know '
                           f'what to replace it with')
        if new != text:
            changed.append(path)
            if not check:
                tmp = path.with_name(path.name + '.tmp')
                tmp.write_text(new, encoding='utf-8')
                os.replace(tmp, path)
    return changed


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('--prefix', type=Path, default=Path(sys.prefix),
                        help='install prefix to fix (default: this interpreter\'s, %(default)s)')
    parser.add_argument('--check', action='store_true',
                        help='change nothing; exit 1 when a file still needs the fix')
    args = parser.parse_args(argv)
    if not (args.prefix / 'share').is_dir():
        print(f'error: {args.prefix}/share does not exist: pass the venv with --prefix',
              file=sys.stderr)
        return 2
    try:
        changed = fix(args.prefix, check=args.check)
    except FixError as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    verb = 'need the fix' if args.check else 'fixed'
    print(f'fix_wheel_cmake: {len(changed)} CMake file(s) under {args.prefix}/share {verb}')
    return 1 if args.check and changed else 0


if __name__ == '__main__':
    sys.exit(main())

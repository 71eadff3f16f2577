"""Bounded readers of configuration files: one YAML reader for every loader.

Every configuration loader (robot description, scene, calibration, mapping
parameters, joint limits, recorder) reads its file with :func:`load_yaml_file`:
the size is capped before anything is read into memory, directories and
devices are refused, and syntax errors or input nested too deeply for PyYAML
are raised as the caller's own error class, naming the file.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
import tempfile
from typing import Any

import yaml

from ..core.errors import HdrrtError

__all__ = ['ConfigFileError', 'MAX_YAML_BYTES', 'check_writable_dir', 'read_bounded', 'parse_yaml',
           'load_yaml_file', 'load_yaml_mapping']

MAX_YAML_BYTES = 4 * 1024 * 1024
"""Largest YAML configuration file accepted by :func:`load_yaml_file` (4 MiB)."""


class ConfigFileError(HdrrtError, ValueError):
    """A configuration file is unreadable, too large or not valid YAML."""


def read_bounded(path: str | Path, *, max_bytes: int,
                 error: type[HdrrtError] | None = None, what: str = 'file') -> bytes:
    """Read a regular file of at most ``max_bytes`` bytes (never more into memory).

    Parameters
    ----------
    path : str or Path
        The file.
    max_bytes : int
        Size cap; a larger file is refused without being read.
    error : type of HdrrtError, optional
        Exception raised (built from one message naming the file);
        :class:`ConfigFileError` by default.
    what : str
        What the file is, for the message (``'calibration'``).

    Raises
    ------
    HdrrtError
        Of class ``error``: the file is missing, a directory or device,
        unreadable, or larger than ``max_bytes``.
    """
    error = error or ConfigFileError
    path = Path(path)
    try:
        if path.exists() and not path.is_file():
            raise error(f'{path}: not a regular file; expected a {what}')
        with path.open('rb') as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as err:
        raise error(f'{path}: cannot read the {what} ({err.strerror or err})') from err
    if len(raw) > max_bytes:
        raise error(f'{path}: more than {max_bytes} bytes; a {what} has at most {max_bytes} '
                    f'(size cap against runaway input)')
    return raw


def parse_yaml(raw: bytes | str, where: str, error: type[HdrrtError] | None = None) -> Any:
    """Parse a YAML document with ``yaml.safe_load``, any failure raised as ``error``.

    Besides syntax errors this catches input that makes PyYAML's recursive
    constructor fail (e.g. 20 000 nested ``[``: ``RecursionError``).

    Raises
    ------
    HdrrtError
        Of class ``error`` (:class:`ConfigFileError` by default), the
        message starting with ``where``.
    """
    error = error or ConfigFileError
    try:
        return yaml.safe_load(raw)
    except yaml.YAMLError as err:
        detail = ' '.join(str(err).split())  # PyYAML's messages span several lines
        raise error(f'{where}: invalid YAML ({detail})') from err
    except (RecursionError, MemoryError) as err:
        raise error(f'{where}: YAML nested too deeply or too large to parse '
                    f'({type(err).__name__})') from err


def load_yaml_file(path: str | Path, *, error: type[HdrrtError] | None = None,
                   max_bytes: int = MAX_YAML_BYTES, what: str = 'YAML file') -> tuple[Any, bytes]:
    """Read and parse a YAML file of bounded size; return the document and the raw bytes.

    The one YAML reader of the configuration loaders (robot description,
    scene, calibration, mapping parameters, joint limits, recorder):
    :func:`read_bounded` then :func:`parse_yaml`.

    Raises
    ------
    HdrrtError
        Of class ``error`` (:class:`ConfigFileError` by default),
        naming the file.
    """
    raw = read_bounded(path, max_bytes=max_bytes, error=error, what=what)
    return parse_yaml(raw, str(path), error), raw


def load_yaml_mapping(path: str | Path, *, error: type[HdrrtError] | None = None
                      ) -> tuple[dict, str]:
    """Read a YAML file whose top level is a mapping; return it and its SHA-256.

    Raises
    ------
    HdrrtError
        Of class ``error`` (:class:`ConfigFileError` by default), naming the
        file if it cannot be read, is larger than ``max_bytes``, is not YAML
        or not a mapping.
    """
    error = error or ConfigFileError
    data, raw = load_yaml_file(path, error=error)
    if not isinstance(data, dict):
        raise error(f'{path}: expected a mapping at the top level')
    return data, hashlib.sha256(raw).hexdigest()


def check_writable_dir(path: str | Path, *, what: str = 'directory',
                       error: type[HdrrtError] | None = None) -> Path:
    """Create ``path`` (``~`` expanded) if needed and check that a file can be written in it.

    Parameters
    ----------
    path : str or Path
        The directory.
    what : str
        What the directory is (the parameter name, ``'recording.output_dir'``),
        for the message.
    error : type of HdrrtError, optional
        Exception raised; :class:`ConfigFileError` by default.

    Returns
    -------
    Path
        The absolute directory.

    Raises
    ------
    HdrrtError
        Of class ``error``, naming the path and the OS error.
    """
    error = error or ConfigFileError
    out = Path(os.path.expanduser(path)).absolute()
    try:
        out.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix='.write-probe-', dir=out)
        os.close(fd)
        os.unlink(probe)
    except OSError as err:
        raise error(f'{what} {str(out)!r} is not a writable directory '
                    f'({err.strerror or err}); set {what} to a directory this process may '
                    f'write to') from err
    return out

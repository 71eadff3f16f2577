"""Subject calibration files from recorded data: a raw tracker bag or a BVH calibration motion.

The recorder needs the subject's calibration (shoulder positions in the
thorax frame, upper-arm and forearm lengths: :class:`Calibration`) before it
can map anything. This module writes it from what a capture session leaves:

* a **raw tracker bag** (``bvh2bag``'s, or one the recorder wrote): its
  ``hdrrt_ros/calibration`` custom data, validated;
* a **BVH file** of the operator's calibration motion (CMU 62_22 "dynamic
  calibration" for subject 62, 79_69 for subject 79):
  :func:`~hdrrt_ros.capture.calibration.operator_calibration` on it (mean
  shoulder positions, segment lengths and the hand alignment onto the
  anatomical hand frame). That file is the operator's one calibration:
  ``bvh2bag`` stores it in every raw bag of the operator, ``map_bag`` maps
  with the calibration a bag carries and the recorder takes it as its
  ``calibration_file`` (``config/calibration/subject62.yaml``, ``subject79.yaml``).

The console script is ``hdrrt_calibrate SOURCE -o FILE``.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..core.errors import HdrrtError
from .bvh import bvh_name
from .calibration import Calibration, CalibrationError, operator_calibration
from .motion import load_arm_motion, MocapParams

__all__ = ['CALIBRATION_KEY', 'calibration_from_bag', 'calibration_from_bvh', 'calibrate',
           'write_calibration']

CALIBRATION_KEY = 'hdrrt_ros/calibration'
"""Custom-data key of the subject calibration in raw tracker bags and recorded bags."""


def calibration_from_bag(bag: str | os.PathLike[str]) -> Calibration:
    """Return the calibration stored in a bag's custom data.

    Raises
    ------
    HdrrtError
        The bag cannot be read, or holds no (valid) ``hdrrt_ros/calibration``;
        the message names the bag.
    """
    from ..io.bags import custom_yaml_mapping, read_custom_metadata
    path = Path(bag)
    data = custom_yaml_mapping(path, read_custom_metadata(path), CALIBRATION_KEY,
                               required=True)
    return Calibration.from_mapping(data, where=f'{path} {CALIBRATION_KEY}')


def calibration_from_bvh(bvh: str | os.PathLike[str],
                         params: MocapParams | None = None) -> Calibration:
    """Calibrate the operator on a BVH calibration motion (shoulders, lengths, hand alignment).

    :func:`~hdrrt_ros.capture.calibration.operator_calibration` of the motion
    (filtered with ``params``, the default mocap parameters otherwise).

    Raises
    ------
    HdrrtError
        The BVH file is missing or malformed.
    """
    path = Path(bvh)
    calibration = operator_calibration(
        [load_arm_motion(path, params)],
        source=f'{bvh_name(path)} (hdrrt_calibrate: mean shoulders and segment lengths; hand '
               'alignment onto the anatomical hand frame)')
    return Calibration.from_mapping(calibration.to_mapping(), where=str(path))


def calibrate(source: str | os.PathLike[str]) -> Calibration:
    """Return the calibration of a bag directory or a ``.bvh`` or ``.bvh.gz`` file.

    Raises
    ------
    CalibrationError
        ``source`` is neither a directory nor a ``.bvh``/``.bvh.gz`` file.
    HdrrtError
        From :func:`calibration_from_bag` or :func:`calibration_from_bvh`.
    """
    path = Path(source)
    if path.is_dir():
        return calibration_from_bag(path)
    if path.name.lower().endswith(('.bvh', '.bvh.gz')):
        return calibration_from_bvh(path)
    raise CalibrationError(f'{path}: expected a raw tracker bag directory (metadata.yaml + '
                           f'.mcap) or a .bvh or .bvh.gz file')


def write_calibration(source: str | os.PathLike[str], output: str | os.PathLike[str], *,
                      overwrite: bool = False) -> Calibration:
    """Write the calibration of ``source`` to ``output`` (the recorder's calibration file).

    Parameters
    ----------
    source : path
        Raw tracker bag directory or BVH file.
    output : path
        YAML file to write (format of :meth:`Calibration.to_yaml`).
    overwrite : bool
        Replace an existing file.

    Returns
    -------
    Calibration
        What was written.

    Raises
    ------
    HdrrtError
        Unreadable source, an existing ``output`` without ``overwrite``, or a
        file that cannot be written.
    """
    out = Path(output)
    if out.exists() and not overwrite:
        raise HdrrtError(f'{out} exists; give --force to replace it')
    calibration = calibrate(source)
    calibration.to_yaml(out)
    return calibration

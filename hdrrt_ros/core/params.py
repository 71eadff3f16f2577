"""Declarative, validated parameter sets.

Each algorithm has one frozen dataclass of parameters. Defaults, ranges and
descriptions are declared once, as field metadata, in the manner of OMPL's
``declareParam`` range strings; ``__post_init__`` validates every field. ROS
nodes generate their parameter declarations from the same metadata.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
import math
from typing import Any

from .errors import InvalidParameterError

__all__ = ['param', 'ParamsBase', 'describe']


def param(default: Any, low: float | None, high: float | None, doc: str,
          choices: tuple[str, ...] | None = None) -> Any:
    """Declare a parameter field with its admissible range and a description.

    Parameters
    ----------
    default : Any
        Default value.
    low, high : float or None
        Inclusive bounds for numbers (``None``: unbounded on that side).
    doc : str
        One-line description, with the unit in brackets.
    choices : tuple of str, optional
        Admissible values of a string parameter.
    """
    return field(default=default,
                 metadata={'range': (low, high), 'doc': doc, 'choices': choices})


@dataclass(frozen=True)
class ParamsBase:
    """Base of the parameter dataclasses: validates ranges after init."""

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            meta = f.metadata
            if not meta:
                continue
            choices = meta.get('choices')
            if choices is not None:
                if value not in choices:
                    raise InvalidParameterError(
                        f'{type(self).__name__}.{f.name}={value!r} is not one of '
                        f'{list(choices)}')
                continue
            if isinstance(f.default, bool):
                if not isinstance(value, bool):
                    raise InvalidParameterError(
                        f'{type(self).__name__}.{f.name}={value!r}: expected a bool')
                continue
            if isinstance(f.default, (int, float)):
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    raise InvalidParameterError(
                        f'{type(self).__name__}.{f.name}={value!r}: expected a number')
                if isinstance(f.default, int) and not isinstance(value, int):
                    if float(value).is_integer():
                        object.__setattr__(self, f.name, int(value))
                        value = int(value)
                    else:
                        raise InvalidParameterError(
                            f'{type(self).__name__}.{f.name}={value!r}: expected an integer')
                if not math.isfinite(value):
                    raise InvalidParameterError(
                        f'{type(self).__name__}.{f.name}={value!r}: expected a finite number')
                low, high = meta['range']
                if (low is not None and value < low) or (high is not None and value > high):
                    raise InvalidParameterError(
                        f'{type(self).__name__}.{f.name}={value!r} is not in '
                        f'[{low}, {high}]')

    @classmethod
    def from_mapping(cls, values: dict[str, Any] | None, *, where: str = '') -> 'ParamsBase':
        """Build an instance from a mapping, rejecting unknown keys.

        Parameters
        ----------
        values : dict or None
            Field values; missing fields keep their defaults.
        where : str
            Name of the source (file and key) quoted in error messages.
        """
        values = dict(values or {})
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise InvalidParameterError(
                f'{where or cls.__name__}: unknown parameter(s) {unknown}; '
                f'expected some of {sorted(known)}')
        try:
            return cls(**values)
        except InvalidParameterError as err:
            raise InvalidParameterError(f'{where}: {err}' if where else str(err)) from err


def describe(params_cls: type) -> list[tuple[str, Any, str, tuple]]:
    """Return ``(name, default, doc, range)`` for each field of a params class."""
    return [(f.name, f.default, f.metadata.get('doc', ''), f.metadata.get('range'))
            for f in fields(params_cls)]

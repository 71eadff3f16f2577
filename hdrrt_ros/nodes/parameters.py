"""ROS 2 parameters generated from the core's parameter dataclasses.

Each core algorithm declares its parameters once, in a frozen dataclass with
range and description metadata (:mod:`hdrrt_ros.core.params`). Nodes declare
them from there, under a namespace (``hdrrt_star.step_size``, …), with
``ParameterDescriptor`` ranges, and validate every change by building a new
instance (``dataclasses.replace``): the dataclass's own validation is the
single source of truth, and its message becomes the ``reason`` of a refused
change.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Callable

from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                SetParametersResult)
from rclpy.node import Node
from rclpy.parameter import Parameter

from ..core.errors import HdrrtError

__all__ = ['descriptor_for', 'declare_params', 'ParamsBinding']

_BIG = 1e300
_BIG_INT = 2 ** 62


def descriptor_for(f: dataclasses.Field) -> ParameterDescriptor:
    """Build a ``ParameterDescriptor`` (type hint, range, description) for a field."""
    meta = f.metadata or {}
    doc = meta.get('doc', '')
    low, high = meta.get('range', (None, None))
    d = ParameterDescriptor(name=f.name, description=doc)
    if isinstance(f.default, bool) or meta.get('choices'):
        if meta.get('choices'):
            d.additional_constraints = f'one of {list(meta["choices"])}'
        return d
    if isinstance(f.default, int):
        d.integer_range = [IntegerRange(
            from_value=int(low) if low is not None else -_BIG_INT,
            to_value=int(high) if high is not None else _BIG_INT, step=0)]
    elif isinstance(f.default, float):
        d.floating_point_range = [FloatingPointRange(
            from_value=float(low) if low is not None else -_BIG,
            to_value=float(high) if high is not None else _BIG, step=0.0)]
    return d


def declare_params(node: Node, namespace: str, params: Any) -> None:
    """Declare every field of a parameter dataclass instance as ``namespace.field``."""
    node.declare_parameters(namespace, [
        (f.name, getattr(params, f.name), descriptor_for(f))
        for f in dataclasses.fields(params)])


class ParamsBinding:
    """Keep a frozen parameter dataclass in sync with a node's ROS parameters.

    Parameters
    ----------
    node : rclpy.node.Node
        The node that owns the parameters.
    namespace : str
        Prefix of the ROS parameter names (``'hdrrt_star'``).
    params : ParamsBase
        Initial values (e.g. loaded from ``config/*.yaml`` by the launch
        system, or the dataclass defaults).
    on_change : callable, optional
        Called with the new instance after an accepted change.

    Attributes
    ----------
    value : ParamsBase
        The current, validated parameter set.
    """

    def __init__(self, node: Node, namespace: str, params: Any,
                 on_change: Callable[[Any], None] | None = None) -> None:
        self._node = node
        self._prefix = namespace + '.'
        self._names = {f.name for f in dataclasses.fields(params)}
        declare_params(node, namespace, params)
        # the values ROS holds now (overrides from YAML/launch applied)
        current = {n: node.get_parameter(self._prefix + n).value for n in self._names}
        try:
            self.value = dataclasses.replace(params, **current)
        except HdrrtError as err:
            raise HdrrtError(f'{node.get_name()}: invalid parameter in {namespace}: {err}') \
                from err
        self._on_change = on_change
        node.add_on_set_parameters_callback(self._validate)
        node.add_post_set_parameters_callback(self._apply)

    def _changes(self, parameters: list[Parameter]) -> dict[str, Any]:
        return {p.name[len(self._prefix):]: p.value for p in parameters
                if p.name.startswith(self._prefix) and p.name[len(self._prefix):] in self._names}

    def _validate(self, parameters: list[Parameter]) -> SetParametersResult:
        changes = self._changes(parameters)
        if not changes:
            return SetParametersResult(successful=True)
        try:
            dataclasses.replace(self.value, **changes)
        except (HdrrtError, TypeError) as err:
            return SetParametersResult(successful=False, reason=str(err))
        return SetParametersResult(successful=True)

    def _apply(self, parameters: list[Parameter]) -> None:
        changes = self._changes(parameters)
        if changes:
            self.value = dataclasses.replace(self.value, **changes)
            if self._on_change is not None:
                self._on_change(self.value)

"""ROS 2 parameters generated from the core's parameter dataclasses.

Each core algorithm declares its parameters once, in a frozen dataclass with
range and description metadata (:mod:`hdrrt_ros.core.params`). Nodes declare
them from there, under a namespace (``hdrrt_star.step_size``, …), with
``ParameterDescriptor`` ranges, and validate every change by building a new
instance (``dataclasses.replace``): the dataclass's own validation is the
single source of truth, and its message becomes the ``reason`` of a refused
change.

Parameters that are read once at start are declared ``read_only`` (rclpy then
refuses a change itself). Parameters renamed when a node's parameters got
their namespace are refused at start by :func:`refuse_renamed`, naming the new
names (the mapping is in ``docs/migration.md``).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Callable, Collection, Mapping

from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                SetParametersResult)
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.parameter import Parameter

from ..core.errors import HdrrtError, InvalidParameterError

__all__ = ['descriptor_for', 'declare_params', 'ParamsBinding', 'refuse_renamed']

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


def _ros_value(value: Any) -> Any:
    return list(value) if isinstance(value, tuple) else value


def declare_params(node: Node, namespace: str, params: Any,
                   read_only: Collection[str] = ()) -> None:
    """Declare every field of a parameter dataclass instance as ``namespace.field``.

    Fields named in ``read_only`` get read-only descriptors. An override of a
    wrong type (``-p ns.x:=text`` for a number) is an :class:`InvalidParameterError`
    naming the parameter.
    """
    declared = []
    for f in dataclasses.fields(params):
        descriptor = descriptor_for(f)
        descriptor.read_only = f.name in read_only
        declared.append((f.name, _ros_value(getattr(params, f.name)), descriptor))
    try:
        node.declare_parameters(namespace, declared)
    except ParameterException as err:
        raise InvalidParameterError(f'{node.get_name()}: invalid parameter override: {err}') \
            from err


def refuse_renamed(node: Node, renamed: Mapping[str, str]) -> None:
    """Refuse overrides (``--params-file``, ``-p``) of parameters known by an old name.

    Parameters
    ----------
    node : rclpy.node.Node
        The node, before its parameters are declared.
    renamed : mapping of str to str
        Old name → new name.

    Raises
    ------
    InvalidParameterError
        Naming each old parameter given and its new name.
    """
    # rclpy keeps the overrides of undeclared parameters only in this attribute
    overrides = getattr(node, '_parameter_overrides', {}) or {}
    old = sorted(name for name in overrides if name in renamed)
    if old:
        pairs = ', '.join(f'{name} -> {renamed[name]}' for name in old)
        raise InvalidParameterError(
            f'{node.get_name()}: parameter(s) {old} were renamed; use {pairs} (the whole '
            f'mapping is in docs/migration.md)')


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
    read_only : collection of str, optional
        Fields read once at start (read-only ROS parameters).

    Attributes
    ----------
    value : ParamsBase
        The current, validated parameter set.
    """

    def __init__(self, node: Node, namespace: str, params: Any,
                 on_change: Callable[[Any], None] | None = None, *,
                 read_only: Collection[str] = ()) -> None:
        self._node = node
        self._prefix = namespace + '.'
        self._names = {f.name for f in dataclasses.fields(params)}
        declare_params(node, namespace, params, read_only)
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

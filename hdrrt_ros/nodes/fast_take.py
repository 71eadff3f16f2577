"""Service requests counted before they are converted into Python objects.

rclpy takes a service's requests one at a time and converts each into Python
objects while it holds the GIL. For a request of 80 000 joint names that is
10-20 ms of one ``str`` per name before any node code runs, and every request
of the service behind it waits for it; the size bounds of the node cannot make
it cheaper, since they run on the converted message.

:func:`take_request` takes a request through rcl's C API instead (the
extension ``hdrrt_ros.nodes._take``): the middleware's CDR into the request's C
struct and a count of every sequence and string in it, with the GIL released.
Only a request whose sequences all have at most ``limit`` elements becomes its
Python message; a larger one becomes a :class:`SizedMessage`, which has the
request's fields with the lengths it counted and nothing else, so that the
node's size checks (:func:`~hdrrt_ros.pipeline.requests.check_request_size`)
refuse it with the message they give for the converted request.
:func:`send_response` answers a request taken this way.

Without the extension (a build without a ROS 2 prefix: see setup.py),
:func:`available` is False and the nodes use rclpy's take.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Iterator

try:
    from . import _take
    IMPORT_ERROR: ImportError | None = None
except ImportError as err:     # no ROS 2 prefix at build time: rclpy's take instead
    _take = None
    IMPORT_ERROR = err

__all__ = ['IMPORT_ERROR', 'SizedMessage', 'SizedSequence', 'Taken', 'available',
           'send_response', 'take_request']


def available() -> bool:
    """Return whether the extension is built (else :data:`IMPORT_ERROR` says why not)."""
    return _take is not None


class SizedSequence(Sequence):
    """A sequence field of an unconverted request: its length, no elements.

    Its elements were never converted; reading one raises, so that code which
    would need them cannot mistake the stand-in for the message.
    """

    def __init__(self, length: int, longest_string: int = 0) -> None:
        self._length = int(length)
        self.longest_string = int(longest_string)

    def __len__(self) -> int:
        return self._length

    def __getitem__(self, index: Any) -> Any:
        raise TypeError(f'the {self._length} elements of this sequence were not converted '
                        '(the request is beyond the size bounds): only its length is known')

    def __iter__(self) -> Iterator[Any]:
        return self.__getitem__(0)

    def __repr__(self) -> str:
        return f'SizedSequence({self._length})'


class SizedMessage:
    """The fields of an unconverted request, as lengths (see the module docstring).

    ``sizes`` maps field paths (``'goal.name'``) to ``(kind, longest, total,
    longest string)`` as :func:`take_request` counts them: a sequence field
    becomes a :class:`SizedSequence` of its length, a string field a string
    of its length (spaces: its characters were never converted), and a
    nested message a :class:`SizedMessage` of its own fields. Fields inside
    sequences of messages (``'points[].positions'``) are only in ``sizes``.
    """

    def __init__(self, sizes: dict[str, tuple[str, int, int, int]],
                 type_name: str = 'request') -> None:
        self.sizes = dict(sizes)
        self._type_name = type_name
        nested: dict[str, dict[str, tuple[str, int, int, int]]] = {}
        for path, (kind, longest, _total, longest_string) in self.sizes.items():
            head, dot, rest = path.partition('.')
            if not head or '[]' in head:
                continue
            if dot:
                nested.setdefault(head, {})[rest] = (kind, longest, _total, longest_string)
            elif kind == 'sequence':
                setattr(self, head, SizedSequence(longest, longest_string))
            else:
                setattr(self, head, ' ' * longest)
        for head, inner in nested.items():
            setattr(self, head, SizedMessage(inner, f'{type_name}.{head}'))

    def __repr__(self) -> str:
        return f'SizedMessage({self._type_name}: {self.sizes})'


@dataclass
class Taken:
    """One request taken by :func:`take_request`."""

    request: Any
    """The Python request, or a :class:`SizedMessage` when it was beyond the limit."""
    converted: bool
    """Whether ``request`` is the converted message."""
    sizes: dict[str, tuple[str, int, int, int]]
    """Every field's (kind, longest, total, longest string): see :class:`SizedMessage`."""
    request_id: bytes
    """The middleware's id of the request, for :func:`send_response`."""
    sent_ns: int | None
    """The middleware's timestamp of the request (the client's write) [ns]."""


def take_request(service: Any, request_type: type, limit: int) -> Taken | None:
    """Take one request of an rclpy service; convert it only within ``limit``.

    Parameters
    ----------
    service : rclpy.service.Service
        The service (its handle is held while the request is taken).
    request_type : type
        The service's request class (``srv_type.Request``).
    limit : int
        The most elements a sequence of a converted request may have.

    Returns
    -------
    Taken or None
        None when no request was waiting.

    Raises
    ------
    RuntimeError
        When rcl fails to take (its message), or the extension is not built.
    """
    if _take is None:
        raise RuntimeError(f'hdrrt_ros.nodes._take is not built ({IMPORT_ERROR}); '
                           'rebuild hdrrt_ros with a ROS 2 prefix (make build)')
    with service.handle:
        taken = _take.take_request(service.handle.pointer, request_type, int(limit))
    if taken is None:
        return None
    request, sizes, request_id, source_ns, received_ns = taken
    sizes.pop('', None)
    converted = request is not None
    if not converted:
        request = SizedMessage(sizes, request_type.__name__)
    return Taken(request, converted, sizes, request_id, received_ns or source_ns or None)


def send_response(service: Any, response: Any, request_id: bytes) -> None:
    """Answer a request taken by :func:`take_request` (rcl's send, the GIL released).

    Raises
    ------
    TypeError
        When ``response`` is not the service's response type.
    RuntimeError
        When rcl fails to send (its message).
    """
    if not isinstance(response, service.srv_type.Response):
        raise TypeError(f'expected a {service.srv_type.Response.__name__} response, got '
                        f'{type(response).__name__}')
    with service.handle:
        _take.send_response(service.handle.pointer, service.srv_type.Response, response,
                            request_id)

"""The lifecycle that every node's console script shares, and a log throttle.

rclpy is initialised without its own signal handlers: SIGINT and SIGTERM set a
flag that ends the spin loop between two callbacks (within 0.1 s), so a node
shuts down through its own code (cancel running plans, finalise a bag, log its
counts) and exits 0. Further signals are ignored while it shuts down, so
finalising is never interrupted. rclpy's own SIGINT handler would raise
``KeyboardInterrupt`` wherever the main thread is (e.g. between publishing a
mapped state and writing it to the bag).

Exit codes (every node: planner, evaluator, recorder):

* :data:`EXIT_OK` (0): stopped by SIGINT/SIGTERM;
* :data:`EXIT_CONFIGURATION_ERROR` (2): bad configuration, one FATAL line
  naming the file or parameter, never a traceback: a ``--params-file`` rcl
  cannot parse, or an :class:`~hdrrt_ros.core.errors.HdrrtError` while the
  node is built (a missing file, a bad field, a parameter of an old name).
  2 is also what argparse and ``hdrrt_replay`` use for bad input.

:class:`ArrivalTimedExecutor` tells a service callback when its request
arrived in the node (:func:`request_arrival_ns`), so that the node can log
the time from arrival, which includes rclpy's conversion of the request into
Python objects (about 20-30 ms for 80 000 joint names on an idle core) before
any node code runs, and when the client wrote it (:func:`request_sent_ns`).
"""

from __future__ import annotations

from collections import Counter
import signal
import threading
import time
from typing import Any, Callable, Sequence

import rclpy
from rclpy.exceptions import InvalidHandle
from rclpy.executors import (await_or_execute, Executor, ExternalShutdownException,
                             MultiThreadedExecutor)
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from ..core.errors import HdrrtError
from . import fast_take

__all__ = ['ArrivalTimedExecutor', 'EXIT_CONFIGURATION_ERROR', 'EXIT_OK', 'Throttle',
           'request_arrival_ns', 'request_sent_ns', 'run_node']

EXIT_OK = 0
"""Exit code of a node stopped by SIGINT/SIGTERM."""
EXIT_CONFIGURATION_ERROR = 2
"""Exit code of a node that cannot start: bad parameters or configuration files."""


_ARRIVAL = threading.local()


def request_arrival_ns() -> int | None:
    """Return when the request this thread serves arrived in the node [ns, system clock].

    That is when the executor, woken by the middleware, began to take the
    complete request (before rclpy converts it into Python objects). Set by
    :class:`ArrivalTimedExecutor` for the duration of a service callback
    (compare with :func:`time.time_ns`); None elsewhere.
    """
    return getattr(_ARRIVAL, 'ns', None)


def request_sent_ns() -> int | None:
    """Return when the client wrote the request this thread serves [ns, system clock].

    The middleware's timestamp of the request (``rmw_service_info_t``):
    rmw_fastrtps fills ``received_timestamp`` with the writer's source
    timestamp, so the time from it includes the client's serialisation and
    the transport, not only the node's work. None outside a service callback
    or when the middleware gives no timestamp.
    """
    return getattr(_ARRIVAL, 'sent_ns', None)


class ArrivalTimedExecutor(MultiThreadedExecutor):
    """A MultiThreadedExecutor whose service callbacks know their request's arrival time.

    It takes service requests as rclpy's executor does (the same take, call
    and response). It keeps, in the thread that runs the callback, the time
    it began to take the request, for :func:`request_arrival_ns`, and the
    middleware's timestamp of it (``received_timestamp``, else
    ``source_timestamp``), for :func:`request_sent_ns`. Action services are
    served by rclpy as usual (no arrival time).

    A service given to :meth:`bound_requests` is taken with
    :func:`~hdrrt_ros.nodes.fast_take.take_request` instead: its requests are
    counted before they are converted, and a request with a sequence beyond
    the bound reaches the callback as a
    :class:`~hdrrt_ros.nodes.fast_take.SizedMessage`, which the callback must
    refuse by its sizes.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._bounds: dict[int, tuple[Any, Callable[[], int]]] = {}

    def bound_requests(self, service: Any, limit: Callable[[], int]) -> bool:
        """Convert only the requests of ``service`` whose sequences have ≤ ``limit()`` elements.

        ``limit`` is read at every take (a parameter may change it). Returns
        False, and changes nothing, when ``hdrrt_ros.nodes._take`` is not
        built (:data:`~hdrrt_ros.nodes.fast_take.IMPORT_ERROR` says why):
        the service keeps rclpy's take.
        """
        if not fast_take.available():
            return False
        self._bounds[id(service)] = (service, limit)
        return True

    def _take_service(self, srv: Any) -> Any:
        bound = self._bounds.get(id(srv))
        if bound is not None and bound[0] is srv:
            return self._take_bounded(srv, bound[1]())
        arrival = time.time_ns()
        try:
            with srv.handle:
                request, header = srv.handle.service_take_request(srv.srv_type.Request)
        except InvalidHandle:      # the service was destroyed: nothing to do (as rclpy)
            return None
        sent = (getattr(header, 'received_timestamp', 0)
                or getattr(header, 'source_timestamp', 0) or None)

        async def execute() -> None:
            if header is None:
                return
            _ARRIVAL.ns, _ARRIVAL.sent_ns = arrival, sent
            try:
                response = await await_or_execute(srv.callback, request,
                                                  srv.srv_type.Response())
            finally:
                _ARRIVAL.ns = _ARRIVAL.sent_ns = None
            srv.send_response(response, header)
        return execute

    def _take_bounded(self, srv: Any, limit: int) -> Any:
        arrival = time.time_ns()
        try:
            taken = fast_take.take_request(srv, srv.srv_type.Request, limit)
        except InvalidHandle:      # the service was destroyed: nothing to do (as rclpy)
            return None

        async def execute() -> None:
            if taken is None:      # nothing was waiting after all (as rclpy)
                return
            _ARRIVAL.ns, _ARRIVAL.sent_ns = arrival, taken.sent_ns
            try:
                response = await await_or_execute(srv.callback, taken.request,
                                                  srv.srv_type.Response())
            finally:
                _ARRIVAL.ns = _ARRIVAL.sent_ns = None
            fast_take.send_response(srv, response, taken.request_id)
        return execute


class Throttle:
    """Allow one log line per key and period; count the lines it suppressed.

    Parameters
    ----------
    period_s : float
        Shortest time between two lines of one key [s]; 0 lets every line through.
    clock : callable, optional
        Monotonic time [s] (``time.monotonic``).
    """

    def __init__(self, period_s: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.period_s = period_s
        self._clock = clock
        self._last: dict[str, float] = {}
        self._suppressed: Counter[str] = Counter()

    def __call__(self, key: str) -> int | None:
        """Return None to suppress, else the number of lines suppressed since the last one."""
        now = self._clock()
        last = self._last.get(key)
        if last is not None and now - last < self.period_s:
            self._suppressed[key] += 1
            return None
        self._last[key] = now
        return self._suppressed.pop(key, 0)


def run_node(name: str, make_node: Callable[[], Node],
             make_executor: Callable[[Node], Executor], *,
             args: Sequence[str] | None = None,
             configuration_exit_code: int = EXIT_CONFIGURATION_ERROR,
             before_shutdown: Callable[[Node, Executor | None], None] | None = None) -> int:
    """Build a node, spin it until SIGINT/SIGTERM, shut it down; return the exit code.

    Parameters
    ----------
    name : str
        Logger name of the FATAL line of a configuration error.
    make_node : callable
        Builds the node (after ``rclpy.init``); an :class:`HdrrtError` it
        raises is a configuration error.
    make_executor : callable
        Builds the executor for the node (the node is added to it here).
    args : sequence of str, optional
        Command-line arguments for ``rclpy.init`` (``--ros-args …``).
    configuration_exit_code : int
        Exit code of a configuration error.
    before_shutdown : callable, optional
        Called with the node and the executor (None if it was not built)
        before the executor and the node are destroyed, e.g. to cancel running
        work or log counts.

    Returns
    -------
    int
        :data:`EXIT_OK` after a signal, ``configuration_exit_code`` after a
        configuration error.
    """
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except RuntimeError as err:  # rclpy's RCLError, e.g. a --params-file that is not YAML
        rclpy.logging.get_logger(name).fatal(' '.join(str(err).split()))
        return configuration_exit_code
    stop = threading.Event()

    def request_stop(signum: int, frame: Any) -> None:
        stop.set()

    previous = {sig: signal.signal(sig, request_stop) for sig in (signal.SIGINT, signal.SIGTERM)}
    node = executor = None
    code = EXIT_OK
    try:
        node = make_node()
        executor = make_executor(node)
        executor.add_node(node)
        while not stop.is_set() and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except HdrrtError as err:
        rclpy.logging.get_logger(name).fatal(str(err))
        code = configuration_exit_code
    finally:
        for sig in previous:
            signal.signal(sig, signal.SIG_IGN)   # shutting down (a bag) must not be interrupted
        try:
            if node is not None and before_shutdown is not None:
                before_shutdown(node, executor)
            if executor is not None:
                executor.shutdown(timeout_sec=5.0)
            if node is not None:
                node.destroy_node()
            rclpy.try_shutdown()
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)
    return code

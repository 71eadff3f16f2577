"""The lifecycle that the planner and evaluator console scripts share.

rclpy is initialised without its own signal handlers: SIGINT and SIGTERM set a
flag that ends the spin loop between two callbacks (within 0.1 s), so a node
shuts down through its own code (cancel running plans, log its counts) and
exits 0. Configuration errors (a ``--params-file`` rcl cannot parse, or an
:class:`~hdrrt_ros.core.errors.HdrrtError` while the node is built: a missing
file, a bad field) are one FATAL line naming the file or field and the node's
configuration exit code, never a traceback.
"""

from __future__ import annotations

import signal
import threading
from typing import Any, Callable, Sequence

import rclpy
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from ..core.errors import HdrrtError

__all__ = ['run_node']


def run_node(name: str, make_node: Callable[[], Node],
             make_executor: Callable[[Node], Executor], *,
             args: Sequence[str] | None = None, configuration_exit_code: int = 1,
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
        0 after a signal, ``configuration_exit_code`` after a configuration
        error.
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
    code = 0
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
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        if node is not None and before_shutdown is not None:
            before_shutdown(node, executor)
        if executor is not None:
            executor.shutdown(timeout_sec=5.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code

"""First-come first-served admission of plans: one runs, a bounded number waits.

Plans are served one at a time (OMPL's seed and log state are process-wide);
a request beyond the queue's capacity is refused at once with FAILURE
"busy: …", and a waiting request whose cancel event is set leaves at once
with PREEMPTED.
"""

from __future__ import annotations

from collections import deque
import threading
import time
from typing import Callable

from .error_codes import CodedError, ErrorCode

__all__ = ['PlanQueue']


class PlanQueue:
    """First-come first-served admission of plans: one runs, at most ``capacity()`` wait.

    ``enter`` returns a ticket once it is the ticket's turn (or raises a
    :class:`CodedError`: FAILURE "busy" when the queue is full, PREEMPTED
    when the cancel event is set while waiting); ``leave`` hands the turn to
    the next ticket. Waiting threads poll their cancel event every
    ``poll_s``, so a cancelled or shut-down request leaves the queue at once.
    """

    def __init__(self, capacity: Callable[[], int], poll_s: float = 0.05) -> None:
        self._capacity = capacity
        self._poll_s = poll_s
        self._cond = threading.Condition()
        self._tickets: deque[object] = deque()
        self.refused = 0

    def __len__(self) -> int:
        with self._cond:
            return len(self._tickets)

    def enter(self, cancel: threading.Event | None) -> object:
        """Queue a request and wait for its turn; return its ticket."""
        ticket = object()
        with self._cond:
            capacity = self._capacity()
            if len(self._tickets) > capacity:
                self.refused += 1
                raise CodedError(
                    ErrorCode.FAILURE,
                    f'busy: one plan is running and {len(self._tickets) - 1} are waiting '
                    f'(max_queued_requests={capacity}); expected at most {capacity + 1} '
                    'requests at a time: try again when an answer has arrived')
            self._tickets.append(ticket)
            t0 = time.perf_counter()
            while self._tickets[0] is not ticket:
                if cancel is not None and cancel.is_set():
                    self._tickets.remove(ticket)
                    self._cond.notify_all()
                    raise CodedError(ErrorCode.PREEMPTED,
                                     f'cancelled while waiting for its turn '
                                     f'({time.perf_counter() - t0:.3f} s in the queue)')
                self._cond.wait(self._poll_s)
        return ticket

    def leave(self, ticket: object) -> None:
        """End the turn of ``ticket`` (the running request)."""
        with self._cond:
            if self._tickets and self._tickets[0] is ticket:
                self._tickets.popleft()
            else:   # pragma: no cover - a ticket leaves once, after its turn
                self._tickets.remove(ticket)
            self._cond.notify_all()

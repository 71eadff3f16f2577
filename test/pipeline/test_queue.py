"""The plan queue: one runs, a bounded number waits, the rest is refused busy at once."""

from __future__ import annotations

import threading

import pytest

from hdrrt_ros.pipeline.error_codes import CodedError, ErrorCode
from hdrrt_ros.pipeline.queue import PlanQueue


def test_full_queue_refuses_busy_and_a_cancelled_waiter_leaves():
    queue = PlanQueue(lambda: 1, poll_s=0.01)
    running = queue.enter(None)
    cancel = threading.Event()
    outcome = {}

    def wait():
        try:
            outcome['ticket'] = queue.enter(cancel)
        except CodedError as err:
            outcome['error'] = err

    waiter = threading.Thread(target=wait)
    waiter.start()
    while len(queue) < 2:
        pass
    with pytest.raises(CodedError) as err:
        queue.enter(None)
    assert err.value.code is ErrorCode.FAILURE and str(err.value).startswith('busy:')
    assert queue.refused == 1
    cancel.set()
    waiter.join(timeout=10.0)
    assert outcome['error'].code is ErrorCode.PREEMPTED
    queue.leave(running)
    assert len(queue) == 0


def test_waiters_are_served_in_arrival_order():
    queue = PlanQueue(lambda: 2, poll_s=0.01)
    first = queue.enter(None)
    order = []

    def wait(k):
        ticket = queue.enter(None)
        order.append(k)
        queue.leave(ticket)

    threads = []
    for k in range(2):
        threads.append(threading.Thread(target=wait, args=(k,)))
        threads[-1].start()
        while len(queue) < k + 2:
            pass
    queue.leave(first)
    for t in threads:
        t.join(timeout=10.0)
    assert order == [0, 1]

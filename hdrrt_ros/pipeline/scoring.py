"""Score paths in a worker process: the evaluator's own threads keep the GIL for ROS.

Q_L (:func:`~hdrrt_ros.core.likeness_model.evaluate_local_likeness`) of a
200-point path costs about 0.1 s of Python holding the GIL. Run in the
evaluator's process, it delays every other callback (the take of the next
request, a refusal, the answer) by a GIL switch interval per hand-over: a
refusal waits behind the scoring of the requests around it.
:class:`ScoringProcess` runs :meth:`TrajectoryScorer.score
<hdrrt_ros.pipeline.evaluation.TrajectoryScorer.score>` and
:meth:`~hdrrt_ros.pipeline.evaluation.TrajectoryScorer.score_local` in one
worker process instead (``spawn``), one path at a time; the calling thread
waits without the GIL.

Contracts:

* Paths are scored one at a time, in the order the callers get the lock:
  at most one resampled path is in memory, as in-process.
* The scorer is sent to the worker once per :meth:`ScoringProcess.set_scorer`
  (about 2.4 MB pickled with the Q_L model), not per path.
* A refusal of the scorer (a :class:`~.error_codes.CodedError`) comes back as
  the same code and message. A worker that dies (killed, out of memory) turns
  the path being scored into FAILURE naming the cause, and the next path
  starts a new worker.
* The worker ends within a second of its parent (it watches its parent
  process id), so a node that is killed leaves no process behind; it ignores
  SIGINT (the parent shuts it down in :meth:`ScoringProcess.close`).
"""

from __future__ import annotations

import concurrent.futures as cf
from concurrent.futures.process import BrokenProcessPool
import multiprocessing as mp
import os
import signal
import threading
import time
from typing import Any

import numpy as np

from ..core.likeness import LikenessReport
from ..core.likeness_model import LocalLikenessReport
from .error_codes import CodedError, ErrorCode

__all__ = ['ScoringProcess']

_PARENT_POLL_S = 1.0
_WORKER: dict[str, Any] = {}     # in the worker: {'token': int, 'scorer': TrajectoryScorer}


def _init_worker(parent: int) -> None:
    """Tie the worker's life to its parent's process; leave SIGINT to the parent."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)

    def watch() -> None:
        # not PR_SET_PDEATHSIG: it fires when the parent *thread* that started the worker
        # ends, and the node's executor threads come and go
        while os.getppid() == parent:
            time.sleep(_PARENT_POLL_S)
        os._exit(1)

    threading.Thread(target=watch, name='parent-watch', daemon=True).start()


def _score_in_worker(token: int, scorer: Any, path: np.ndarray | None) -> tuple:
    """Worker side: install ``scorer`` if given, then score ``path`` (None: only install).

    Returns ``('ok', report, local)`` or ``('refused', code, message)``; a
    scorer that is not the one of ``token`` is ``('stale',)``.
    """
    if scorer is not None:
        _WORKER['token'], _WORKER['scorer'] = token, scorer
    if _WORKER.get('token') != token:
        return ('stale',)
    if path is None:
        return ('ok', None, None)
    scorer = _WORKER['scorer']
    try:
        return ('ok', scorer.score(path), scorer.score_local(path))
    except CodedError as err:
        return ('refused', int(err.code), str(err))


class ScoringProcess:
    """A worker process scoring paths with a :class:`~.evaluation.TrajectoryScorer`.

    Parameters
    ----------
    scorer : TrajectoryScorer
        The scorer of the first paths (:meth:`set_scorer` replaces it).

    The worker is started at once (its start, about 1-2 s, overlaps the
    node's); :meth:`score` waits for it the first time.
    """

    def __init__(self, scorer: Any) -> None:
        self._lock = threading.Lock()          # the worker: one path at a time
        self._scorer_lock = threading.Lock()   # _scorer and _token (held for microseconds)
        self._scorer = scorer
        self._token = 0
        self._sent: int | None = None
        self._pool: cf.ProcessPoolExecutor | None = None
        self._warmup: cf.Future | None = None
        with self._lock:
            self._start()

    def _start(self) -> None:
        """Start a worker and send it the scorer (``_lock`` held)."""
        self._pool = cf.ProcessPoolExecutor(max_workers=1, mp_context=mp.get_context('spawn'),
                                            initializer=_init_worker,
                                            initargs=(os.getpid(),))
        with self._scorer_lock:
            token, scorer = self._token, self._scorer
        self._warmup = self._pool.submit(_score_in_worker, token, scorer, None)
        self._sent = token

    def set_scorer(self, scorer: Any) -> None:
        """Score the next paths with ``scorer`` (sent to the worker with the next path).

        Does not wait for the path being scored.
        """
        with self._scorer_lock:
            self._scorer = scorer
            self._token += 1

    def score(self, path: np.ndarray) -> tuple[LikenessReport, LocalLikenessReport | None]:
        """Return Q_P and Q_L of ``path``, computed in the worker (one path at a time).

        Raises
        ------
        CodedError
            The scorer's refusals (code and message as in-process); FAILURE
            when the worker died while scoring (a new one scores the next).
        """
        with self._lock:
            if self._pool is None:
                self._start()
            with self._scorer_lock:
                token, scorer = self._token, self._scorer
            send = scorer if self._sent != token else None
            try:
                out = self._pool.submit(_score_in_worker, token, send, path).result()
                if out[0] == 'stale':    # the worker was replaced since the scorer was sent
                    out = self._pool.submit(_score_in_worker, token, scorer, path).result()
                self._sent = token
            except BrokenProcessPool as err:
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = None
                raise CodedError(ErrorCode.FAILURE,
                                 f'the scoring process died while scoring this trajectory '
                                 f'({err}); a new one scores the next') from err
        if out[0] == 'refused':
            raise CodedError(ErrorCode(out[1]), out[2])
        return out[1], out[2]

    def worker_pid(self) -> int | None:
        """Return the worker's process id (None before it started)."""
        pool = self._pool
        if pool is None:
            return None
        if self._warmup is not None:
            self._warmup.result()
        processes = list(getattr(pool, '_processes', {}).keys())
        return processes[0] if processes else None

    def close(self) -> None:
        """Stop the worker (waits for the path being scored)."""
        with self._lock:
            if self._pool is not None:
                self._pool.shutdown(wait=True, cancel_futures=True)
                self._pool = None

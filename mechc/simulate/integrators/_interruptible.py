"""Calling a jitted time loop so that Ctrl-C stops it within a step.

Python runs signal handlers only between bytecodes of the main thread, never inside a
numba call, so a loop called from the main thread ignores Ctrl-C until it ends. The
loops are compiled with ``nogil=True`` and take an ``interrupt`` flag (a 1-element
int64 array) as their last argument, which they read once per step. Here the loop runs
in a worker thread while the main thread waits on an event in short slices; a
``KeyboardInterrupt`` there sets the flag, the loop ends with code 9 (interrupted)
keeping every row computed, and the caller gets a normal result.

Why an event and not ``Thread.join``: in CPython 3.11 a ``KeyboardInterrupt`` raised
inside ``join`` marks the still-running thread as stopped (``_wait_for_tstate_lock``
releases its state lock), so the next ``join`` returns at once and the buffers would be
read while the loop still writes them (seen: 0 rows after Ctrl-C).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

import numpy as np

# The main thread wakes this often while it waits; an interrupt is seen at once (the
# signal interrupts the wait), this only bounds the wait if it is not.
_WAIT_SLICE_SECONDS = 0.05


def run_interruptibly(loop: Callable[..., Any], *arguments: Any) -> None:
    """``loop(*arguments, interrupt)`` such that Ctrl-C (``KeyboardInterrupt``) ends it with code 9.

    Any other exception that reaches the waiting thread (``SystemExit``) stops the loop
    the same way and is re-raised once the loop has returned; an exception raised by
    the loop itself (a numba compile error) is re-raised here.
    """
    interrupt = np.zeros(1, dtype=np.int64)
    if threading.current_thread() is not threading.main_thread():
        loop(*arguments, interrupt)  # signals reach only the main thread: nothing to forward
        return
    failures: list[BaseException] = []
    done = threading.Event()

    def work() -> None:
        try:
            loop(*arguments, interrupt)
        except BaseException as error:  # re-raised in the calling thread
            failures.append(error)
        finally:
            done.set()

    worker = threading.Thread(target=work, name="mechc-time-loop", daemon=True)
    worker.start()
    try:
        while not done.wait(_WAIT_SLICE_SECONDS):
            pass
    except KeyboardInterrupt:
        interrupt[0] = 1
        done.wait()
    except BaseException:
        interrupt[0] = 1
        done.wait()
        raise
    worker.join()
    if failures:
        raise failures[0]

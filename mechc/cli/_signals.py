"""SIGTERM ends a command the way Ctrl-C does, so that its clean-up runs.

By default SIGTERM kills the process on the spot: a temporary output file being
written stays behind. The handler installed here raises ``KeyboardInterrupt`` in the
main thread instead, so every ``finally`` block runs (temporary files are removed, a
running simulation stops and keeps its rows, exactly as for Ctrl-C), and the command
exits with 128 + the signal number, as a shell reports a process ended by it.
"""

from __future__ import annotations

import signal

_received = {"signal": int(signal.SIGINT)}


def install_termination_handler() -> None:
    """Turn SIGTERM into ``KeyboardInterrupt`` (main thread only, as Python requires)."""

    def terminate(signum, frame):
        _received["signal"] = signum
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, terminate)


def interrupted_exit_code() -> int:
    """128 + the signal that interrupted the command: 130 for Ctrl-C, 143 for SIGTERM."""
    return 128 + _received["signal"]

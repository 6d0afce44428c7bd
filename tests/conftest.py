"""Shared test setup: one cache of generated modules for the whole session."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"

# Generated modules and numba's machine code are cached across test runs (and
# keyed by content, so a stale entry is never reused); CI starts from an empty one.
os.environ.setdefault("MECHC_CACHE_DIR", str(ROOT / ".mechc_cache"))

# The catalogue of invalid models is walked by test_bad_models.py, not run as checks by the
# mechc pytest plugin (`pytest tests/` names the directory that holds them).
collect_ignore_glob = ["bad_models/*.yaml"]


@pytest.fixture(scope="session")
def compiled_models():
    """Compile each shipped model once per session: name -> CompiledModel."""
    from mechc.pipeline import compile_model

    cache: dict[str, object] = {}

    def get(name: str):
        if name not in cache:
            cache[name] = compile_model(MODELS / f"{name}.yaml")
        return cache[name]

    return get


def default_sigint() -> None:
    """``preexec_fn`` of a subprocess a test sends Ctrl-C (SIGINT): SIGINT as at a terminal. A shell that
    runs the suite in the background (``cmd &`` in a script) starts it with SIGINT ignored, and a Python
    started so installs no ``KeyboardInterrupt`` handler: the test's Ctrl-C would never arrive."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)

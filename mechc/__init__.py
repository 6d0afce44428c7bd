"""mechc: a declarative model compiler for mechanical systems.

The public Python API (see README, "Python API")::

    import mechc
    model = mechc.compile_model("models/pendulum.yaml")
    run = model.simulate(parameters={"l": 2.0}, duration=5.0)
    run.times, run.column("theta"), run.outcome

Heavy libraries (sympy, symengine, numba, rerun) are imported only when a
function that needs them is called, so ``import mechc`` stays cheap.
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["__version__", "compile_model", "load_model", "run_model", "MechcError", "ModelError"]

from .errors import MechcError as MechcError
from .errors import ModelError as ModelError


def load_model(path):
    """Read and validate a model file; returns the validated model (no symbolic work)."""
    from .pipeline import load_model as _load

    return _load(path)


def compile_model(path_or_model, **options):
    """Load, validate, derive and compile a model; returns a ``CompiledModel``."""
    from .pipeline import compile_model as _compile

    return _compile(path_or_model, **options)


def run_model(path, **overrides):
    """Compile (or load from the cache) and simulate a model file; returns a ``Trajectory``."""
    from .pipeline import run_model as _run

    return _run(path, **overrides)

"""Stage 5: equations of motion -> one generated, numba-compiled, cached Python module.

The module holds the model's kernels and, pasted beside them, the integrator
loops: numba caches a jitted loop only when it calls the right-hand side as a
module-level global, so the loops must live in the same module as ``rhs``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import __version__
from .cache import content_hash, module_name_for
from .compiled_model import CompiledModel
from .initial_state import initial_state
from .module_loader import GENERATED_HEADER, default_cache_dir, import_module_file, load_generated_module, module_path


def _loop_sources() -> str:
    """The integrator loops; ``observe_all`` comes from the kernels (numpy over rows, no JIT)."""
    from ..simulate.generated_source import loop_sources

    return loop_sources()


def module_source(eom, digest: str) -> str:
    """The whole generated module for ``eom``: layout constants, kernels, loops."""
    from .kernels import kernel_sources, observed_names  # symengine: only on a cache miss
    from .structure_kernels import structure_constants, structure_kernel_sources

    names = observed_names(eom)
    constants = [
        f"MECHC_VERSION = {__version__!r}",
        f"CONTENT_HASH = {digest!r}",
        f"FORMULATION = {eom.formulation!r}",
        f"N_STATE = {len(eom.state)}",
        f"N_UNKNOWN = {len(eom.solve.unknowns) if eom.solve is not None else 0}",
        f"N_MASS = {len(eom.mass_matrix) if eom.mass_matrix is not None else 0}",
        f"COORDINATE_NAMES = {tuple(eom.coordinate_names)!r}",
        f"WARNINGS = {tuple(w.format() for w in eom.warnings)!r}",
        f"N_PARAM = {len(eom.parameters)}",
        f"N_EVENT = {len(eom.stop_conditions)}",
        f"N_OBSERVED = {len(names)}",
        f"STATE_NAMES = {tuple(eom.state_names)!r}",
        f"PARAMETER_NAMES = {tuple(eom.parameter_names)!r}",
        f"OBSERVED_NAMES = {tuple(names)!r}",
        f"EVENT_NAMES = {tuple(s.name for s in eom.stop_conditions)!r}",
        f"EVENT_DIRECTIONS = {tuple(int(s.direction) for s in eom.stop_conditions)!r}",
        *structure_constants(eom),
    ]
    from .constraint_kernels import constraint_sources

    kernels = "\n\n".join([kernel_sources(eom), structure_kernel_sources(eom), constraint_sources(eom)])
    return GENERATED_HEADER + "\n".join(constants) + "\n\n\n" + kernels + "\n\n" + _loop_sources()


def generate(eom, model, *, cache_dir: Path | None = None) -> CompiledModel:
    """Write, import and wrap the generated module of ``eom`` (numba compiles lazily, cached)."""
    digest = content_hash(model)
    name = module_name_for(model, digest)
    module = load_generated_module(module_source(eom, digest), cache_dir=cache_dir, module_name=name)
    return _compiled(module, model, digest, eom)


def load_cached(model, *, cache_dir: Path | None = None) -> CompiledModel | None:
    """The compiled model from the cache, without deriving anything, or None on a miss."""
    digest = content_hash(model)
    name = module_name_for(model, digest)
    path = module_path(Path(cache_dir) if cache_dir is not None else default_cache_dir(), name)
    if not path.exists():
        return None
    module = import_module_file(path, name)
    if getattr(module, "CONTENT_HASH", None) != digest:
        return None
    return _compiled(module, model, digest, None)


def _compiled(module, model, digest: str, eom) -> CompiledModel:
    coordinates = model.coordinates
    units = {name: p.unit for name, p in model.parameters.items() if p.unit}
    units.update({name: c.unit for name, c in coordinates.items() if c.unit})
    defaults = np.array([p.value for p in model.parameters.values()], dtype=np.float64)
    directions = np.array(module.EVENT_DIRECTIONS, dtype=np.int64)
    defaults.setflags(write=False)
    state = initial_state(model, module, defaults)
    state.setflags(write=False)
    directions.setflags(write=False)
    return CompiledModel(
        name=model.name,
        module=module,
        state_names=tuple(module.STATE_NAMES),
        parameter_names=tuple(module.PARAMETER_NAMES),
        parameter_defaults=defaults,
        initial_state=state,
        observed_names=tuple(module.OBSERVED_NAMES),
        event_names=tuple(module.EVENT_NAMES),
        event_directions=directions,
        settings=model.simulation,
        units=units,
        source_text=model.source.text,
        content_hash=digest,
        model=model,
        equations=eom,
    )

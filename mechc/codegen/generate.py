"""Stage 5: equations of motion -> one generated, cached Python module of the model's kernels.

The module holds the model's layout and its kernels (docs/architecture.md, stage
``mechc.codegen``); :class:`~mechc.codegen.native.ModelKernels` compiles each kernel with
numba when a run first needs it, and numba caches the machine code beside the module.
The integrator drivers are not in it: they are compiled once for every model
(``mechc.simulate.driver_module``) and call these kernels as first-class functions.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from .. import __version__
from .cache import content_hash, module_name_for
from .compiled_model import CompiledModel
from .initial_state import initial_state
from .module_loader import GENERATED_HEADER, load_cached_module, load_generated_module


def module_source(eom, digest: str, *, warnings_for: str | None = None) -> str:
    """The whole generated module for ``eom``: layout constants and kernels.

    ``warnings_for`` is the ``located_in`` fingerprint of the model file the warnings
    were located in (their text holds its name, lines and columns, which the cache key
    leaves out: a warm start from another file or after an edit outside the key
    derives again instead of showing stale places).
    """
    from .kernels import kernel_sources  # symengine: only on a cache miss
    from .observe_kernel import observed_names
    from .rhs_kernel import rate_count
    from .structure_kernels import structure_constants, structure_kernel_names, structure_kernel_sources

    names = observed_names(eom)
    constants = [
        f"MECHC_VERSION = {__version__!r}",
        f"CONTENT_HASH = {digest!r}",
        f"FORMULATION = {eom.formulation!r}",
        f"N_STATE = {len(eom.state)}",
        f"N_UNKNOWN = {len(eom.solve.unknowns) if eom.solve is not None else 0}",
        f"N_MASS = {eom.mass_size}",
        f"COORDINATE_NAMES = {tuple(eom.coordinate_names)!r}",
        f"WARNINGS = {tuple(w.format() for w in eom.warnings)!r}",
        f"WARNINGS_FOR = {warnings_for if eom.warnings else None!r}",
        f"N_PARAM = {len(eom.parameters)}",
        f"N_EVENT = {len(eom.stop_conditions)}",
        f"N_OBSERVED = {len(names)}",
        f"N_RATES = {rate_count(eom)}",
        f"KERNELS = {_kernel_names(eom) + structure_kernel_names(eom)!r}",
        f"STATE_NAMES = {tuple(eom.state_names)!r}",
        f"PARAMETER_NAMES = {tuple(eom.parameter_names)!r}",
        f"OBSERVED_NAMES = {tuple(names)!r}",
        f"EVENT_NAMES = {tuple(s.name for s in eom.stop_conditions)!r}",
        f"EVENT_DIRECTIONS = {tuple(int(s.direction) for s in eom.stop_conditions)!r}",
        *structure_constants(eom),
    ]
    from .constraint_kernels import constraint_sources

    kernels = "\n\n".join([kernel_sources(eom), structure_kernel_sources(eom), constraint_sources(eom)])
    return GENERATED_HEADER + "\n".join(constants) + "\n\n\n" + kernels


def _kernel_names(eom) -> tuple[str, ...]:
    """The kernels of the calling convention (``kernel_abi``) the module defines, besides the structure ones."""
    names = ("rhs", "observe")
    if eom.stop_conditions:
        names += ("events",)
    if eom.layout.invariants:
        names += ("project",)
    return names


def generate(eom, model, *, cache_dir: Path | None = None) -> CompiledModel:
    """Write, import and wrap the generated module of ``eom`` (numba compiles lazily, cached)."""
    digest = content_hash(model)
    name = module_name_for(model, digest)
    source = module_source(eom, digest, warnings_for=located_in(model))
    module = load_generated_module(source, cache_dir=cache_dir, module_name=name)
    return _compiled(module, model, digest, eom)


def load_cached(model, *, cache_dir: Path | None = None) -> CompiledModel | None:
    """The compiled model from the cache, without deriving anything, or None on a miss.

    A miss also when the module found was written for another key (a prefix
    collision), or holds warnings located in another file or text than ``model``'s.
    """
    digest = content_hash(model)
    module = load_cached_module(cache_dir, module_name_for(model, digest))
    if module is None or getattr(module, "CONTENT_HASH", None) != digest:
        return None
    if getattr(module, "WARNINGS", ()) and getattr(module, "WARNINGS_FOR", None) != located_in(model):
        return None
    return _compiled(module, model, digest, None)


def located_in(model) -> str:
    """Fingerprint of the file name and text that diagnostics of ``model`` point into."""
    source = model.source
    return hashlib.sha256(f"{source.file}\0{source.text}".encode("utf-8")).hexdigest()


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

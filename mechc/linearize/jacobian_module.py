"""The Jacobian kernel of a model: generated on demand into a module of its own, cached like the others.

The module ``<model module>_jacobian`` is derived, written and compiled only when a model is
linearised or trimmed (never by ``simulate``), from a copy of the model whose inputs carry
perturbation parameters (:mod:`.inputs`). It is keyed by the model's content hash, so the
model's own module, its cache key and its trajectories are untouched; a warm start imports it
and numba loads its machine code from the cache.
"""

from __future__ import annotations

import ctypes
import time
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

import numpy as np

from ..codegen.cache import content_hash, module_name_for
from ..codegen.module_loader import GENERATED_HEADER, load_cached_module, load_generated_module

_POINTER = ctypes.POINTER(ctypes.c_double)


@dataclass
class JacobianKernel:
    """``evaluate(t, x, p, groups)`` -> (code, rows, d rows / d (x, p)) of one model.

    Columns are the state, then the extended parameters (the model's, then one ``input:<name>``
    per input); columns of groups not computed (not asked for, or not in this variant) are NaN.

    The kernel runs as machine code compiled from :mod:`.jacobian_ir` (column loops as SIMD
    lanes; every tree model) when the module is in its subset, else as the module's numba
    function (``numba_reason`` says why); both compute the same numbers, bit for bit.
    """

    module: ModuleType
    seconds: dict = field(default_factory=dict)
    _native: object = None
    numba_reason: str | None = None

    @property
    def native(self):
        """The compiled kernel of :mod:`.jacobian_native` (pointer arguments; ``wanted`` as float64),
        or None when the module's numba function is used; compiled, or loaded from its cache, on first use."""
        if self.numba_reason is None and self._native is None:
            from .jacobian_native import native_jacobian

            started = time.perf_counter()
            self._native, reason = native_jacobian(self.module)
            self.numba_reason = reason if self._native is None else ""
            self.seconds["native"] = time.perf_counter() - started
        return self._native

    @property
    def state_names(self) -> tuple[str, ...]:
        return tuple(self.module.STATE_NAMES)

    @property
    def parameter_names(self) -> tuple[str, ...]:
        """The model's parameters, then one ``input:<name>`` per input."""
        return tuple(self.module.PARAMETER_NAMES)

    @property
    def groups(self) -> tuple[str, ...]:
        return tuple(name for name, _, _ in self.module.GROUPS)

    @property
    def n_state(self) -> int:
        return int(self.module.N_STATE)

    def evaluate(self, t: float, x: np.ndarray, p: np.ndarray, groups=None):
        module = self.module
        names = self.groups
        groups = names if groups is None else tuple(groups)
        unknown = set(groups) - set(names)
        if unknown:
            raise ValueError(f"no column group {sorted(unknown)} in this Jacobian kernel; it has {names}")
        wanted = np.array([name in groups for name in names], dtype=np.int64)
        x = np.ascontiguousarray(x, dtype=np.float64).reshape(-1)
        p = np.ascontiguousarray(p, dtype=np.float64).reshape(-1)
        if x.size != module.N_STATE or p.size != module.N_PARAM:
            raise ValueError(f"x needs {module.N_STATE} values and p {module.N_PARAM}; got {x.size} and {p.size}")
        value = np.empty(module.N_ROW)
        out = np.full((module.N_ROW, module.N_STATE + module.N_PARAM), np.nan)
        started = time.perf_counter()
        native = self.native
        if native is not None:
            flags = wanted.astype(np.float64)
            code = int(native.ctypes(float(t), *[a.ctypes.data_as(_POINTER) for a in (x, p, flags, value, out)]))
            self.seconds.setdefault("first_call", time.perf_counter() - started)
            return code, value, out
        if "first_call" not in self.seconds:
            from ..codegen.scalar_typing import install

            install()  # scalar arithmetic typed without numpy's ufunc search (compile time)
        code = int(module.jacobian(float(t), x, p, wanted, value, out))
        self.seconds.setdefault("first_call", time.perf_counter() - started)
        return code, value, out


# Bumped when the generated text changes for the same model (2: the _sign helper; 3: locals assigned once,
# running sums, partials that are steps read), so a cached module is rebuilt.
JACOBIAN_FORMAT = 3


def module_text(eom, digest: str, n_model_param: int, with_parameters: bool) -> str:
    """The whole module: its layout constants, then the kernel."""
    from .jacobian_source import column_groups, jacobian_source, row_expressions

    _, rows = row_expressions(eom)
    layout = eom.layout
    constants = [
        f"CONTENT_HASH = {digest!r}",
        f"JACOBIAN_FORMAT = {JACOBIAN_FORMAT}",
        f"N_STATE = {len(eom.state)}",
        f"N_PARAM = {len(eom.parameters)}",
        f"N_ROW = {len(rows)}",
        f"N_POSITION = {layout.nq}",
        f"N_VELOCITY = {layout.nv}",
        f"STATE_NAMES = {tuple(eom.state_names)!r}",
        f"PARAMETER_NAMES = {tuple(eom.parameter_names)!r}",
        f"OUTPUT_NAMES = {tuple(eom.outputs)!r}",
        f"INPUT_NAMES = {tuple(eom.inputs)!r}",
        f"INVARIANTS = {tuple((row.level, row.name, row.kind) for row in layout.invariants)!r}",
        f"ROW_NAMES = {tuple(rows)!r}",
        f"GROUPS = {tuple(column_groups(eom, n_model_param, with_parameters))!r}",
    ]
    source = jacobian_source(eom, n_model_param, with_parameters=with_parameters)
    return GENERATED_HEADER + "\n".join(constants) + "\n\n" + source


def jacobian_kernel(model, *, cache_dir: Path | None = None, parameters: bool = False) -> JacobianKernel:
    """The Jacobian kernel of the validated ``model``: imported from the cache, or derived and generated.

    ``parameters``: the variant that also differentiates by the model's parameters (a trim with
    free parameters); otherwise by the state and the inputs only.
    """
    digest = content_hash(model)
    name = module_name_for(model, digest) + ("_jacobian_p" if parameters else "_jacobian")
    seconds = {}
    started = time.perf_counter()
    module = load_cached_module(cache_dir, name)
    if (module is None or getattr(module, "CONTENT_HASH", None) != digest
            or getattr(module, "JACOBIAN_FORMAT", None) != JACOBIAN_FORMAT):  # fmt: skip
        from ..pipeline import derive_model
        from .inputs import with_input_perturbations

        eom = derive_model(with_input_perturbations(model))
        seconds["derive"] = time.perf_counter() - started
        text = module_text(eom, digest, len(model.parameters), parameters)
        module = load_generated_module(text, cache_dir=cache_dir, module_name=name)
    seconds["load"] = time.perf_counter() - started
    return JacobianKernel(module, seconds)

"""The mechc pipeline, one stage per line (see docs/architecture.md).

    source   -> load_source       YAML with line numbers            (mechc.source)
    model    -> validate          pydantic + cross references        (mechc.schema)
    system   -> build_system      the symbolic mechanical system     (mechc.system)
    eom      -> derive            by the dynamics kind -> EoM        (mechc.derive)
    compiled -> generate          CSE -> Python -> numba, cached     (mechc.codegen)
    checked  -> check_equations   M > 0, constraint rank, x0         (mechc.check)
    run      -> simulate          integrators, events, outcomes      (mechc.simulate)
    files    -> write_rrd/...     rerun, CSV, Parquet                (mechc.log)
"""

from __future__ import annotations

from pathlib import Path

from .errors import ModelError
from .schema import ValidModel, validate
from .source import load_source


def load_model(path: str | Path) -> ValidModel:
    """Stages 1–2: read and validate a model file (no symbolic work, no heavy imports)."""
    source = load_source(path)
    return validate(source)


def derive_model(model: ValidModel):
    """Stages 3–4: the equations of motion of a validated model, within the size budget."""
    from .derive import derive
    from .derive.size_budget import check_derived_size
    from .system import build_system

    system = build_system(model)
    eom = derive(system, location=model.location)
    check_derived_size(eom, model)
    if getattr(model, "tables", None):
        from dataclasses import replace

        from .system.table_lookup import helper_tables

        eom = replace(eom, tables=helper_tables(model.tables))
    return eom


def compile_model(path_or_model, *, cache_dir: Path | None = None, use_cache: bool = True):
    """Stages 1–5 and the checks of the equations: a ``CompiledModel`` ready to simulate, from the cache when warm."""
    from .check import check_equations
    from .codegen import generate, load_cached

    model = path_or_model if isinstance(path_or_model, ValidModel) else load_model(path_or_model)
    compiled = load_cached(model, cache_dir=cache_dir) if use_cache else None
    if compiled is None:
        eom = derive_model(model)
        compiled = generate(eom, model, cache_dir=cache_dir)
    check_equations(compiled, model)
    return compiled


def run_model(path: str | Path, *, cache_dir: Path | None = None, **overrides):
    """Stages 1–6: compile and simulate with ``overrides`` (see ``mechc.simulate.simulate``)."""
    from .simulate import simulate

    return simulate(compile_model(path, cache_dir=cache_dir), **overrides)


__all__ = ["load_model", "derive_model", "compile_model", "run_model", "ModelError"]

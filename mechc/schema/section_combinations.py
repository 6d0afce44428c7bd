"""Which combinations of a file's sections make a model: each one that no dynamics spec holds, refused.

A model has one energy source (``ENERGY_SOURCES``); `bodies` derive a Lagrangian; constraints
enter through the multipliers of Lagrange's equations (4.87) only; IDA-PBC is written for the
mechanical form (4.190). Each refusal is a located error on the file's sections, reported
before ``dynamics.assemble_dynamics`` builds the spec, which then cannot fail on a combination.
"""

from __future__ import annotations

from typing import Any

from ..errors import Diagnostic
from .expressions import ExpressionReader
from .mechanism import has_spherical_joint

ENERGY_SOURCES = ("lagrangian", "hamiltonian", "port_hamiltonian", "vehicle")


def refuse_combinations(reader: ExpressionReader) -> bool:
    """Report every combination of sections that no dynamics spec can hold; True when there is none.

    The refusals: one energy source (`lagrangian`, `hamiltonian`, `port_hamiltonian`) and
    coordinates except for `port_hamiltonian` (which has states); `bodies` derive a
    Lagrangian; `formulation: hamiltonian` transforms a Lagrangian; constraints only on a
    Lagrangian kind without controller or Legendre transform; a controller not on a
    port-Hamiltonian model, and `H_d` only on a `hamiltonian` plant.
    """
    before = len(reader.diagnostics)
    data = reader.source.data
    given = [key for key in ENERGY_SOURCES if data.get(key) is not None]
    _refuse_energy_sources(reader, given)
    if data.get("formulation", "lagrange") == "hamiltonian" and "lagrangian" not in given and given:
        reader.diagnostics.append(Diagnostic(
            f"`formulation: hamiltonian` applies to a `lagrangian` model; this model has `{given[0]}`",
            reader.source.span(("formulation",)),
            "remove `formulation:` (a `hamiltonian` model is already in (q, p))",
        ))  # fmt: skip
    if isinstance(data.get("constraints"), list) and data["constraints"]:
        _refuse_constraints(reader)
    if isinstance(data.get("controller"), dict):
        _refuse_controller(reader)
    return len(reader.diagnostics) == before


def has_bodies(data: dict) -> bool:
    """Whether the file has a non-empty `bodies:` section (it derives a Lagrangian)."""
    return isinstance(data.get("bodies"), dict) and bool(data["bodies"])


def _mapping(data: Any, key: str) -> dict:
    value = data.get(key) if isinstance(data, dict) else None
    return value if isinstance(value, dict) else {}


def _refuse_energy_sources(reader: ExpressionReader, given: list[str]) -> None:
    source, data = reader.source, reader.source.data
    if given and given[0] != "lagrangian" and has_bodies(data):
        reader.diagnostics.append(Diagnostic(
            f"`bodies` derive a Lagrangian; they do not combine with `{given[0]}`", source.key_span((given[0],)),
            f"remove `{given[0]}`, or describe the system without `bodies`",
        ))  # fmt: skip
    if not given and not data.get("bodies"):
        reader.diagnostics.append(Diagnostic(
            "missing required field `lagrangian`", source.span(()),
            "add `lagrangian:` with `kinetic:` and `potential:`, or with `L:` (or describe `bodies`)",
        ))  # fmt: skip
    for extra in given[1:]:
        reader.diagnostics.append(Diagnostic(
            f"give one energy source: `{given[0]}` or `{extra}`, not both", source.key_span((extra,)),
            "a model has exactly one of `lagrangian`, `hamiltonian`, `port_hamiltonian` and `vehicle`",
        ))  # fmt: skip
    if "vehicle" in given:
        if "coordinates" in data:
            reader.diagnostics.append(Diagnostic(
                "a vehicle model has the states η and ν of its `vehicle:` section, not `coordinates`",
                source.key_span(("coordinates",)), "remove `coordinates:`; give initial values in `vehicle: initial:`",
            ))  # fmt: skip
    elif "port_hamiltonian" in given:
        if _mapping(data, "coordinates"):
            reader.diagnostics.append(Diagnostic(
                "a port-Hamiltonian model has `states`, not `coordinates`", source.key_span(("coordinates",)),
                "move the coordinates into `port_hamiltonian: states:` with their initial values",
            ))  # fmt: skip
    elif "coordinates" not in data and not has_spherical_joint(data):
        reader.diagnostics.append(Diagnostic(
            "missing required field `coordinates`", source.span(()),
            "add e.g. `coordinates: {x: {initial: 0.0, rate: 0.0}}`",
        ))  # fmt: skip


_WITHOUT_CONSTRAINTS = {
    "hamiltonian": "a `hamiltonian` model",
    "port_hamiltonian": "a `port_hamiltonian` model",
    "controller": "a `controller`",
    "vehicle": "a `vehicle`",
}


def _refuse_constraints(reader: ExpressionReader) -> None:
    """Constraints enter through the multipliers of Lagrange's equations (4.87) only."""
    data = reader.source.data
    present = [what for key, what in _WITHOUT_CONSTRAINTS.items() if data.get(key) is not None]
    if data.get("formulation") == "hamiltonian":
        present.append("`formulation: hamiltonian`")
    for what in present:
        reader.diagnostics.append(Diagnostic(
            f"constraints work with Lagrangian models only; they cannot be combined with {what}",
            reader.source.key_span(("constraints",)),
            "eliminate the constraints with independent coordinates, or model the system with `lagrangian` "
            "(or `bodies`) without a controller",
        ))  # fmt: skip


def _refuse_controller(reader: ExpressionReader) -> None:
    """IDA-PBC is written for the mechanical form (4.190); `H_d` replaces the whole H of a `hamiltonian` plant."""
    source, data = reader.source, reader.source.data
    if data.get("port_hamiltonian") is not None:
        reader.diagnostics.append(Diagnostic(
            "IDA-PBC here is for the mechanical form (4.190): give the plant as `hamiltonian` or `lagrangian`",
            source.key_span(("controller",)), "write the plant with coordinates and `hamiltonian: H:`",
        ))  # fmt: skip
        return
    if data.get("vehicle") is not None:
        reader.diagnostics.append(Diagnostic(
            "IDA-PBC is not available for a `vehicle`", source.key_span(("controller",)),
            "write the control law in `vehicle: forces:` (or `point_forces:`)",
        ))  # fmt: skip
        return
    loc = ("controller", "ida_pbc")
    if _mapping(_mapping(data, "controller"), "ida_pbc").get("H_d") is not None and data.get("hamiltonian") is None:
        reader.diagnostics.append(Diagnostic(
            "`H_d` needs a `hamiltonian` plant; a `lagrangian` plant takes `V_d`", source.key_span((*loc, "H_d")),
            "write `V_d:` (the desired potential energy)",
        ))  # fmt: skip

"""The quantities mechc derives and logs next to the user's columns, and the names they take.

Every model logs T, V, E, H, the power of the forces and the energy-balance residual
(notes eq. 4.163). A ``hamiltonian:`` or ``port_hamiltonian:`` model also logs dH/dt,
the supplied and dissipated power and the power-balance residual of eq. (4.174), and
the collocated output y = gᵀ∂H/∂x of each port input u as ``y_<u>`` (4.173); a
``controller:`` logs the desired energy H_d (4.193).

These share one table with the model's columns: the coordinates (or states), the
inputs and the outputs (and the controls). A user column of the same name would make
two columns with one name, so it is refused, located at the declaration. Parameters
and definitions are not columns, so they may reuse these names (``T`` as a period).
"""

from __future__ import annotations

from typing import Any

from ..errors import Diagnostic
from ..source import SourceDocument

CORE = {
    "T": "the kinetic energy T",
    "V": "the potential energy V",
    "E": "the energy E = T + V",
    "H": "the Hamiltonian H",
    "power": "the power of the generalised forces",
    "power_residual": "the energy-balance residual dH/dt − power",
}
HAMILTONIAN = {
    "dH_dt": "dH/dt along the motion (eq. 4.174)",
    "supplied_power": "the supplied power yᵀu + ∂Hᵀf (eq. 4.174)",
    "dissipated_power": "the dissipated power ∂HᵀR∂H (eq. 4.174)",
    "power_balance_residual": "the residual of the power balance (eq. 4.174)",
}
CONTROLLED = {"H_d": "the desired closed-loop energy H_d (eq. 4.193)"}


def _mapping(data: Any, key: str) -> dict:
    value = data.get(key) if isinstance(data, dict) else None
    return value if isinstance(value, dict) else {}


def derived_quantities(data: dict) -> dict[str, str]:
    """Reserved column name -> what mechc logs under it, for the model ``data``."""
    reserved = dict(CORE)
    port = _mapping(data, "port_hamiltonian")
    if isinstance(data.get("hamiltonian"), dict) or port:
        reserved.update(HAMILTONIAN)
        for u in port.get("inputs") or []:
            if isinstance(u, str):
                reserved[f"y_{u}"] = f"the output y of the port input `{u}` (eq. 4.173)"
    if isinstance(data.get("controller"), dict):
        reserved.update(CONTROLLED)
    return reserved


def _user_columns(data: dict) -> list[tuple[str, tuple, str]]:
    """(name, location of its key, kind) of every column the user names."""
    columns = [(str(name), (section, name), kind)
               for section, kind in (("coordinates", "coordinate"), ("inputs", "input"), ("outputs", "output"))
               for name in _mapping(data, section)]  # fmt: skip
    columns += [(str(x), ("port_hamiltonian", "states", x), "state")
                for x in _mapping(_mapping(data, "port_hamiltonian"), "states")]  # fmt: skip
    controls = _mapping(_mapping(data, "controller"), "ida_pbc").get("controls")
    for k, c in enumerate(controls if isinstance(controls, list) else []):
        if isinstance(c, str):
            columns.append((c, ("controller", "ida_pbc", "controls", k), "control"))
    return columns


def refuse_derived_quantity_names(source: SourceDocument, diagnostics: list[Diagnostic]) -> None:
    """A located error for each user column named like a derived quantity of this model."""
    reserved = derived_quantities(source.data)
    for name, loc, kind in _user_columns(source.data):
        if name in reserved:
            span = source.span(loc) if kind == "control" else source.key_span(loc)
            diagnostics.append(Diagnostic(
                f"{kind} `{name}` takes the name of a logged quantity: `{name}` is {reserved[name]}", span,
                f"rename the {kind}, e.g. `{name}_{kind}`; mechc writes its own column `{name}`",
            ))  # fmt: skip

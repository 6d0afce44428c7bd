"""The dynamics of a model: one of a closed set of formulations, chosen once, at validation.

Every validated model carries exactly one of these frozen specs as ``ValidModel.dynamics``;
``mechc.formulations.FORMULATIONS`` maps its ``kind`` to the stage functions that build
the symbolic system and derive the equations of motion. Later stages dispatch on
``kind`` (or ``isinstance``) and never probe for optional sections.

==================  ===========================================================  ===========  ==========
kind                what it is                                                   constraints  controller
==================  ===========================================================  ===========  ==========
``lagrangian``      L(t, q, q̇) or T − V with forces Q′ (notes eq. 4.79)          yes          as plant
``bodies``          a tree of rigid bodies (+ hand-written L terms), eq. 4.55   yes          as plant
``hamiltonian``     H(t, q, p), damping D, forces Q (eqs. 4.147, 4.177)          no           as plant
``legendre``        a Lagrangian plant simulated in (q, p) (eq. 4.149)           no           as plant
``port_hamiltonian``ẋ = (J − R)∇H + g u (eq. 4.172)                             no           no
``ida_pbc``         a plant above (not port-Hamiltonian) with IDA-PBC (4.196)   no           it is one
``vehicle``         Newton–Euler in body velocities: η̇ = J(η)ν, M ν̇ = τ − Cν    no           no
                    − Dν − g (3.77–3.84)
==================  ===========================================================  ===========  ==========

Constraints are a field of the two Lagrangian kinds only, and a controller is the
``ida_pbc`` wrapper of its plant, so a combination the table refuses cannot be built:
the wrappers check their plant at construction. The located error a user sees for each
refused combination comes earlier, from ``refuse_combinations`` on the file's sections.
A Newton–Euler vehicle (state η, ν with η̇ = J(η) ν) is the ``vehicle`` spec and its row
of the dispatch table.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, Union

from ..errors import Diagnostic
from ..expr import Expression
from .expressions import ExpressionReader
from .mechanism import has_spherical_joint
from .hamiltonian_sections import HamiltonianSection, HamiltonianSections, IdaPbcSection, PortHamiltonianSection

KINDS = ("lagrangian", "bodies", "hamiltonian", "legendre", "port_hamiltonian", "ida_pbc", "vehicle")
ENERGY_SOURCES = ("lagrangian", "hamiltonian", "port_hamiltonian", "vehicle")


@dataclass(frozen=True)
class Constraint:
    """A named constraint: ``kind`` "holonomic" (f(t, q) = 0) or "nonholonomic" (G q̇ + G_t = 0).

    ``alpha`` and ``beta`` are its Baumgarte gains in 1/s (see ``mechc.derive.constrained_lagrange``);
    ``index`` is its position in the file's ``constraints:`` list.
    """

    name: str
    kind: Literal["holonomic", "nonholonomic"]
    expression: Expression
    index: int
    alpha: float = 10.0
    beta: float = 10.0


@dataclass(frozen=True)
class LagrangianEnergy:
    """The `lagrangian:` section: T (and V), or L, each possibly absent (then 0; with `bodies`, extra terms)."""

    kinetic: Expression | None = None
    potential: Expression | None = None
    lagrangian: Expression | None = None

    @property
    def key(self) -> str:
        """The key of `lagrangian:` that gave the energy, for located errors: ``L`` or ``kinetic``."""
        return "L" if self.lagrangian is not None else "kinetic"


@dataclass(frozen=True)
class Lagrangian:
    """L(t, q, q̇) in generalised coordinates, forces Q′ by coordinate, constraints (eqs. 4.79, 4.87)."""

    energy: LagrangianEnergy
    forces: Mapping[str, Expression] = field(default_factory=dict)
    constraints: tuple[Constraint, ...] = ()
    kind: Literal["lagrangian"] = field(default="lagrangian", init=False)


@dataclass(frozen=True)
class Bodies:
    """A tree of rigid bodies (``schema.mechanism.Mechanism``) plus hand-written `lagrangian` terms."""

    mechanism: Any  # a ``Mechanism``
    energy: LagrangianEnergy = field(default_factory=LagrangianEnergy)
    forces: Mapping[str, Expression] = field(default_factory=dict)
    constraints: tuple[Constraint, ...] = ()
    kind: Literal["bodies"] = field(default="bodies", init=False)


@dataclass(frozen=True)
class Hamiltonian:
    """H(t, q, p) with initial momenta and damping D (``section``), and forces Q on the momenta (eq. 4.148)."""

    section: HamiltonianSection
    forces: Mapping[str, Expression] = field(default_factory=dict)
    kind: Literal["hamiltonian"] = field(default="hamiltonian", init=False)


@dataclass(frozen=True)
class LegendreTransform:
    """A Lagrangian plant (`formulation: hamiltonian`) simulated in (q, p) with p = ∂L/∂q̇ (eq. 4.142)."""

    plant: Lagrangian | Bodies
    kind: Literal["legendre"] = field(default="legendre", init=False)

    def __post_init__(self) -> None:
        _require_plant(self, (Lagrangian, Bodies))


@dataclass(frozen=True)
class PortHamiltonian:
    """ẋ = (J − R) ∂H/∂x + g u with its states (eq. 4.172)."""

    section: PortHamiltonianSection
    kind: Literal["port_hamiltonian"] = field(default="port_hamiltonian", init=False)


@dataclass(frozen=True)
class IdaPbc:
    """A plant closed by the IDA-PBC controller of ``controller`` (eqs. 4.190–4.196, 4.208–4.209)."""

    plant: Lagrangian | Bodies | Hamiltonian | LegendreTransform
    controller: IdaPbcSection
    kind: Literal["ida_pbc"] = field(default="ida_pbc", init=False)

    def __post_init__(self) -> None:
        _require_plant(self, (Lagrangian, Bodies, Hamiltonian, LegendreTransform))
        if self.controller.H_d is not None and not isinstance(self.plant, Hamiltonian):
            raise ValueError("an IDA-PBC controller with H_d needs a Hamiltonian plant")


@dataclass(frozen=True)
class Vehicle:
    """A Newton–Euler vehicle (``schema.vehicle_section.VehicleSection``): η̇ = J(η) ν, eqs. 3.77–3.84."""

    section: Any  # a ``VehicleSection``
    kind: Literal["vehicle"] = field(default="vehicle", init=False)


Dynamics = Union[Lagrangian, Bodies, Hamiltonian, LegendreTransform, PortHamiltonian, IdaPbc, Vehicle]
MechanicalPlant = Union[Lagrangian, Bodies]


def _require_plant(wrapper, allowed: tuple[type, ...]) -> None:
    """A wrapper takes only the plants it was written for, and never one with constraints."""
    if not isinstance(wrapper.plant, allowed):
        raise TypeError(f"{type(wrapper).__name__} cannot wrap a {type(wrapper.plant).__name__} plant")
    if constraints_of(wrapper.plant):
        raise ValueError(f"{type(wrapper).__name__} cannot wrap a plant with constraints")


def plant_of(dynamics: Dynamics) -> Dynamics:
    """The innermost plant: ``dynamics`` without its IDA-PBC and Legendre wrappers."""
    while isinstance(dynamics, (IdaPbc, LegendreTransform)):
        dynamics = dynamics.plant
    return dynamics


def simulated_plant(dynamics: Dynamics) -> Dynamics:
    """The plant as it is simulated: ``dynamics`` without its IDA-PBC wrapper (a Legendre transform stays)."""
    return dynamics.plant if isinstance(dynamics, IdaPbc) else dynamics


def constraints_of(dynamics: Dynamics) -> tuple[Constraint, ...]:
    """The constraints of ``dynamics``: those of a Lagrangian kind, none for every other kind."""
    return dynamics.constraints if isinstance(dynamics, (Lagrangian, Bodies)) else ()


def mechanism_of(dynamics: Dynamics):
    """The ``Mechanism`` of a model built from bodies (possibly controlled or Legendre-transformed), or None."""
    plant = plant_of(dynamics)
    return plant.mechanism if isinstance(plant, Bodies) else None


def assemble_dynamics(
    data: dict, *, energies: Mapping[str, Expression], forces: Mapping[str, Expression],
    constraints: tuple[Constraint, ...], mechanism, sections: HamiltonianSections, vehicle=None,
) -> Dynamics | None:  # fmt: skip
    """The spec of a file whose combination of sections ``refuse_combinations`` accepted.

    None when a part it needs did not parse (its problem is reported already).
    """
    given = [key for key in ENERGY_SOURCES if data.get(key) is not None]
    dynamics: Dynamics | None
    if "vehicle" in given:
        return Vehicle(vehicle) if vehicle is not None else None
    if "port_hamiltonian" in given:
        dynamics = PortHamiltonian(sections.port_hamiltonian) if sections.port_hamiltonian is not None else None
    elif "hamiltonian" in given:
        dynamics = Hamiltonian(sections.hamiltonian, dict(forces)) if sections.hamiltonian is not None else None
    else:
        energy = LagrangianEnergy(energies.get("kinetic"), energies.get("potential"), energies.get("L"))
        if _has_bodies(data):
            dynamics = Bodies(mechanism, energy, dict(forces), constraints) if mechanism is not None else None
        else:
            dynamics = Lagrangian(energy, dict(forces), constraints)
        if dynamics is not None and data.get("formulation") == "hamiltonian":
            dynamics = LegendreTransform(dynamics)
    if dynamics is not None and isinstance(data.get("controller"), dict):
        dynamics = IdaPbc(dynamics, sections.ida_pbc) if sections.ida_pbc is not None else None
    return dynamics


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


def _has_bodies(data: dict) -> bool:
    return isinstance(data.get("bodies"), dict) and bool(data["bodies"])


def _mapping(data: Any, key: str) -> dict:
    value = data.get(key) if isinstance(data, dict) else None
    return value if isinstance(value, dict) else {}


def _refuse_energy_sources(reader: ExpressionReader, given: list[str]) -> None:
    source, data = reader.source, reader.source.data
    if given and given[0] != "lagrangian" and _has_bodies(data):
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

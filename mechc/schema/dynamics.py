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
refused combination comes earlier, from ``refuse_combinations`` on the file's sections
(``section_combinations.py``).
A Newton–Euler vehicle (state η, ν with η̇ = J(η) ν) is the ``vehicle`` spec and its row
of the dispatch table.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, Union

from ..expr import Expression
from .hamiltonian_sections import HamiltonianSection, HamiltonianSections, IdaPbcSection, PortHamiltonianSection
from .section_combinations import ENERGY_SOURCES, has_bodies

# Defined in section_combinations.py, still importable from here (the documented entry point).
from .section_combinations import refuse_combinations as refuse_combinations

KINDS = ("lagrangian", "bodies", "hamiltonian", "legendre", "port_hamiltonian", "ida_pbc", "vehicle")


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
        if has_bodies(data):
            dynamics = Bodies(mechanism, energy, dict(forces), constraints) if mechanism is not None else None
        else:
            dynamics = Lagrangian(energy, dict(forces), constraints)
        if dynamics is not None and data.get("formulation") == "hamiltonian":
            dynamics = LegendreTransform(dynamics)
    if dynamics is not None and isinstance(data.get("controller"), dict):
        dynamics = IdaPbc(dynamics, sections.ida_pbc) if sections.ida_pbc is not None else None
    return dynamics

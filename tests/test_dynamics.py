"""One dynamics spec per model: the closed set of kinds, the dispatch table, and the refused combinations.

Validation turns the sections of a file into exactly one spec of ``mechc.schema.dynamics``;
the stages dispatch on its kind through ``mechc.formulations.FORMULATIONS``. Constraints are a
field of the Lagrangian kinds only and a controller wraps its plant, so the wrappers refuse,
at construction, the plants a file cannot combine with them either.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from mechc.errors import ModelError
from mechc.pipeline import load_model
from mechc.schema import validate
from mechc.schema.dynamics import (
    KINDS,
    Bodies,
    Constraint,
    Hamiltonian,
    IdaPbc,
    Lagrangian,
    LagrangianEnergy,
    LegendreTransform,
    PortHamiltonian,
    constraints_of,
    mechanism_of,
    plant_of,
)
from mechc.source import load_source_text

MODELS = Path(__file__).resolve().parent.parent / "models"

# The kind of every shipped model, wrappers outside in.
SHIPPED = {
    "pendulum": ("lagrangian",),
    "pendulum_cartesian": ("lagrangian",),
    "rolling_disk": ("lagrangian",),
    "double_pendulum_bodies": ("bodies",),
    "puck_on_incline": ("bodies",),
    "pendulum_hamiltonian": ("hamiltonian",),
    "mass_spring_2dof_phs": ("port_hamiltonian",),
    "double_pendulum_ida_pbc": ("ida_pbc", "legendre", "lagrangian"),
    "energy_shaping_full": ("ida_pbc", "hamiltonian"),
    "energy_shaping_underactuated": ("ida_pbc", "hamiltonian"),
}


def _kinds(dynamics) -> tuple[str, ...]:
    kinds = [dynamics.kind]
    while isinstance(dynamics, (IdaPbc, LegendreTransform)):
        dynamics = dynamics.plant
        kinds.append(dynamics.kind)
    return tuple(kinds)


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_each_shipped_model_has_one_spec_of_its_kind(name):
    model = load_model(MODELS / f"{name}.yaml")
    assert _kinds(model.dynamics) == SHIPPED[name]
    assert model.dynamics.kind in KINDS


def test_constraints_and_bodies_are_found_through_the_spec():
    cartesian = load_model(MODELS / "pendulum_cartesian.yaml")
    assert [c.name for c in constraints_of(cartesian.dynamics)] == ["rod"]
    assert mechanism_of(cartesian.dynamics) is None
    bodies = load_model(MODELS / "double_pendulum_bodies.yaml")
    assert mechanism_of(bodies.dynamics) is bodies.dynamics.mechanism
    controlled = load_model(MODELS / "double_pendulum_ida_pbc.yaml")
    assert isinstance(plant_of(controlled.dynamics), Lagrangian) and constraints_of(controlled.dynamics) == ()


def test_the_dispatch_table_covers_exactly_the_kinds():
    from mechc.formulations import FORMULATIONS

    assert set(FORMULATIONS) == set(KINDS)
    assert all(callable(f.build) and callable(f.derive) for f in FORMULATIONS.values())


def test_only_lagrangian_kinds_have_constraints():
    for spec in (Lagrangian, Bodies):
        assert "constraints" in {f.name for f in dataclasses.fields(spec)}
    for spec in (Hamiltonian, LegendreTransform, PortHamiltonian, IdaPbc):
        assert "constraints" not in {f.name for f in dataclasses.fields(spec)}


def _controller(*, H_d=None):
    from mechc.schema.hamiltonian_sections import IdaPbcSection

    return IdaPbcSection(G=(), controls=(), V_d=None if H_d else object(), H_d=H_d, D_d=None, equilibrium={})


def test_wrappers_refuse_what_no_file_may_combine():
    rod = Constraint("rod", "holonomic", object(), 0)
    constrained = Lagrangian(LagrangianEnergy(), {}, (rod,))
    free = Lagrangian(LagrangianEnergy())
    port = PortHamiltonian(section=object())
    with pytest.raises(ValueError, match="constraints"):
        LegendreTransform(constrained)
    with pytest.raises(ValueError, match="constraints"):
        IdaPbc(constrained, _controller())
    with pytest.raises(TypeError, match="PortHamiltonian"):
        IdaPbc(port, _controller())
    with pytest.raises(TypeError, match="IdaPbc"):
        LegendreTransform(IdaPbc(free, _controller()))
    with pytest.raises(ValueError, match="H_d"):
        IdaPbc(free, _controller(H_d=object()))
    assert IdaPbc(LegendreTransform(free), _controller()).plant.plant is free


_PENDULUM = """\
mechc: 1
name: combination
parameters: {l: 1.0}
coordinates:
  x: 0.6
  y: 0.8
"""
_LAGRANGIAN = "lagrangian: {kinetic: 0.5*(x_dot**2 + y_dot**2), potential: -9.81*y}\n"
_HAMILTONIAN = "hamiltonian: {H: (p_x**2 + p_y**2)/2 - 9.81*y}\n"
_CONSTRAINT = "constraints: [{name: rod, holonomic: sqrt(x**2 + y**2) - l}]\n"
_CONTROLLER = "controller: {ida_pbc: {G: [[1], [0]], controls: [u], V_d: x**2 + y**2, equilibrium: {x: 0, y: 0}}}\n"
_SIMULATE = "simulate: {duration: 1.0, dt: 0.1}\n"

# Every combination refused today, with the start of its message (each is also in tests/bad_models, 71 and 340-347).
REFUSED = {
    "constraints + formulation: hamiltonian": (
        "formulation: hamiltonian\n" + _LAGRANGIAN + _CONSTRAINT, "constraints work with Lagrangian models only"),
    "constraints + hamiltonian": (_HAMILTONIAN + _CONSTRAINT, "constraints work with Lagrangian models only"),
    "constraints + controller": (_LAGRANGIAN + _CONSTRAINT + _CONTROLLER, "constraints work with Lagrangian models only"),
    "formulation: hamiltonian + hamiltonian": ("formulation: hamiltonian\n" + _HAMILTONIAN,
                                               "`formulation: hamiltonian` applies to a `lagrangian` model"),
    "two energy sources": (_LAGRANGIAN + _HAMILTONIAN, "give one energy source"),
    "H_d on a lagrangian plant": (
        _LAGRANGIAN + _CONTROLLER.replace("V_d: x**2 + y**2", "H_d: x**2 + y**2"), "`H_d` needs a `hamiltonian` plant"),
}


@pytest.mark.parametrize("case", sorted(REFUSED))
def test_each_refused_combination_is_a_located_error(case):
    sections, message = REFUSED[case]
    with pytest.raises(ModelError) as caught:
        validate(load_source_text(_PENDULUM + sections + _SIMULATE))
    found = [d for d in caught.value.diagnostics if d.message.startswith(message)]
    assert found and all(d.span is not None and d.span.line > 0 for d in found), caught.value


@pytest.mark.parametrize("sections, kinds", [
    (_LAGRANGIAN + _CONSTRAINT, ("lagrangian",)),
    ("formulation: hamiltonian\n" + _LAGRANGIAN + _CONTROLLER, ("ida_pbc", "legendre", "lagrangian")),
    (_HAMILTONIAN + _CONTROLLER, ("ida_pbc", "hamiltonian")),
])
def test_allowed_combinations_validate(sections, kinds):
    model = validate(load_source_text(_PENDULUM + sections + _SIMULATE))
    assert _kinds(model.dynamics) == kinds

"""The Legendre transform of a Lagrangian model: simulate in (q, p) (notes eqs. 4.135–4.149).

    p = ∂L/∂q̇ = M(q) q̇ + p₀(q)        (4.142; p₀ = ∂L/∂q̇ at q̇ = 0)
    q̇ = ∂H/∂p,   ṗ = −∂H/∂q + Q′ = ∂L/∂q |_(q, q̇) + Q′        (4.144–4.148)

M is not inverted symbolically: the kernel solves M(q) q̇ = p − p₀(q) for q̇ (a
``LinearSolve`` with the mass matrix, LDLᵀ) and evaluates ∂L/∂q at that q̇, which is
−∂H/∂q by eq. (4.144). H = pᵀq̇ − L (4.141) is logged, with q̇ as ``<q>_dot``.

A controller on the plant (IDA-PBC, eq. 4.196, ``derive.ida_pbc``) has added its forces to
Q′ and its logged quantities to the system before this derivation.
"""

from __future__ import annotations

from dataclasses import replace

import symengine as se

from ..errors import Diagnostic, ModelError
from ..system import MechanicalSystem
from .equations_of_motion import EnergyBalance, EquationsOfMotion, LinearSolve
from .state_layout import StateLayout
from .lagrange import _require_rate_independent_mass
from ..system.internal_symbols import internal_symbol


def derive_legendre(system: MechanicalSystem, *, location=None) -> EquationsOfMotion:
    """State (q, p); solve M(q) q̇ = p − p₀(q), then ṗ = ∂L/∂q(q, q̇) + Q′ (4.144–4.148)."""
    q, qd, t, L = system.coordinates, system.rates, system.time, system.lagrangian
    n = len(q)
    zero = se.Integer(0)
    momentum_expressions = [L.diff(rate) for rate in qd]
    mass = [[momentum_expressions[i].diff(qd[j]) for j in range(n)] for i in range(n)]
    _require_rate_independent_mass(system, mass, location)
    at_rest = {rate: zero for rate in qd}
    p0 = [e.xreplace(at_rest) for e in momentum_expressions]
    momentum_names = tuple(f"p_{name}" for name in system.coordinate_names)
    taken = set(system.parameter_names) | set(system.coordinate_names) | set(system.inputs) | set(system.outputs)
    for name in momentum_names:
        if name in taken:
            raise ModelError(Diagnostic(
                f"`{name}` is the momentum of coordinate `{name[2:]}` in `formulation: hamiltonian` and cannot be declared",
                location(("formulation",)) if location else None, f"rename `{name}`",
            )).with_stage("deriving (legendre)")  # fmt: skip
    momenta = tuple(se.Symbol(name) for name in momentum_names)
    velocities = tuple(internal_symbol("legendre_velocity", name) for name in system.coordinate_names)
    to_solved = dict(zip(qd, velocities))

    def at_solved(expression):
        return expression.xreplace(to_solved)

    forces = [at_solved(f) for f in system.forces]
    momentum_rates = [at_solved(L.diff(q[i])) + forces[i] for i in range(n)]
    lagrangian = at_solved(L)
    hamiltonian = sum((momenta[i] * velocities[i] for i in range(n)), zero) - lagrangian
    gradient = tuple(-at_solved(L.diff(q[i])) for i in range(n)) + velocities  # ∂H/∂q = −∂L/∂q (4.144), ∂H/∂p = q̇
    observed = {f"{name}_dot": v for name, v in zip(system.coordinate_names, velocities)}
    # Quantities of (q, q̇) such as a controller's H_d and β, at the solved q̇; point accelerations
    # need q̈, which the (q, p) form does not solve for, so they are not logged here.
    accelerations = set(system.accelerations)
    observed.update({k: at_solved(v) for k, v in system.observed_extra.items() if not accelerations & v.free_symbols})
    return EquationsOfMotion(
        formulation="legendre",
        name=system.name,
        time=t,
        state=tuple(q) + momenta,
        state_names=system.coordinate_names + momentum_names,
        coordinate_names=system.coordinate_names,
        parameters=system.parameters,
        parameter_names=system.parameter_names,
        solve=LinearSolve(
            unknowns=velocities,
            unknown_names=tuple(f"{name}_dot" for name in system.coordinate_names),
            matrix=tuple(tuple(row) for row in mass),
            rhs=tuple(momenta[i] - p0[i] for i in range(n)),
            positive_definite=True,
        ),
        rates=velocities + tuple(momentum_rates),
        kinetic=at_solved(system.kinetic),
        potential=system.potential,
        hamiltonian=hamiltonian,
        energy_balance=EnergyBalance(
            supplied=sum((velocities[i] * forces[i] for i in range(n)), zero),
            explicit_time=-L.diff(t).xreplace(to_solved),
            gradient=gradient,
            time_derivative=-L.diff(t).xreplace(to_solved),
        ),
        inputs={k: at_solved(v) for k, v in system.inputs.items()},
        outputs={k: at_solved(v) for k, v in system.outputs.items()},
        stop_conditions=tuple(replace(s, expression=at_solved(s.expression)) for s in system.stop_conditions),
        observed_extra=observed,
        initial_momenta=tuple(momentum_expressions),
        mass_matrix=tuple(tuple(row) for row in mass),
        layout=StateLayout(positions=tuple(q), others=momenta),
    )

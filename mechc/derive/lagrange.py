"""Euler–Lagrange equations in mass-matrix form (notes eq. 4.79).

For L(t, q, q̇) the equations d/dt ∂L/∂q̇ − ∂L/∂q = Q′ expand to

    M(t, q) q̈ = Q′ + ∂L/∂q − (∂²L/∂q̇∂q) q̇ − ∂²L/∂q̇∂t,     M = ∂²L/∂q̇∂q̇,

which holds when T is quadratic in the rates (M independent of q̇). The product
(∂²L/∂q̇∂q) q̇ is the directional derivative of p = ∂L/∂q̇ along q̇, taken as one
derivative d/dε p(q + ε q̇, q̇) at ε = 0 instead of n² partial derivatives.
"""

from __future__ import annotations

from functools import partial

import symengine as se

from ..errors import Diagnostic, ModelError
from ..system import MechanicalSystem
from ..system.deferred import Deferred, pending, same, stored
from .equations_of_motion import EnergyBalance, EquationsOfMotion, LinearSolve, TreeEnergy
from .state_layout import StateLayout
from ..system.internal_symbols import internal_symbol


def derive_lagrange(system: MechanicalSystem, *, location=None) -> EquationsOfMotion:
    """Derive M q̈ = f with p = ∂L/∂q̇ (4.142), H = pᵀq̇ − L (4.141) and the power balance (4.161)."""
    if system.attitudes:
        return _derive_with_attitudes(system, location=location)
    q, qd, t = system.coordinates, system.rates, system.time
    n = len(q)
    if _statement_deferred(system):
        return _derive_tree(system)
    L = system.lagrangian
    if system.momenta is not None:  # from bodies: p = Σ Jᵀ M_body v and M = Σ Jᵀ M_body J
        momenta, mass = list(system.momenta), [list(row) for row in system.mass_matrix]
    else:
        momenta = [L.diff(rate) for rate in qd]
        mass = [[None] * n for _ in range(n)]
        for i in range(n):
            for j in range(i, n):
                mass[i][j] = mass[j][i] = momenta[i].diff(qd[j])
    _require_rate_independent_mass(system, mass, location)

    epsilon = internal_symbol("lagrange_epsilon")
    shift = {q[j]: q[j] + epsilon * qd[j] for j in range(n)}
    forcing = []
    for i in range(n):
        if system.bias_forces is not None:  # from bodies, by d'Alembert: M q̈ + h = Q
            forcing.append(system.forces[i] - system.bias_forces[i])
            continue
        along_rates = momenta[i].xreplace(shift).diff(epsilon).xreplace({epsilon: se.Integer(0)})
        forcing.append(system.forces[i] + L.diff(q[i]) - along_rates - momenta[i].diff(t))

    # Internal symbols: a user parameter may be called `theta_ddot`; these never collide with it.
    accelerations = tuple(internal_symbol("lagrange_ddot", name) for name in system.coordinate_names)
    hamiltonian = system.hamiltonian
    if hamiltonian is None:
        hamiltonian = sum((momenta[i] * qd[i] for i in range(n)), se.Integer(0)) - L
    recursive = _recursive_solve(system)
    balance = EnergyBalance(
        supplied=sum((qd[i] * system.forces[i] for i in range(n)), se.Integer(0)),
        explicit_time=-L.diff(t),
        gradient=None,  # H(t, q, q̇) is explicit: the kernel differentiates it along ẋ
        time_derivative=hamiltonian.diff(t),
    )
    matrix = tuple(tuple(row) for row in mass)
    return _equations(system, accelerations, recursive, matrix=matrix, rhs=tuple(forcing),
                      kinetic=system.kinetic, hamiltonian=hamiltonian, balance=balance)  # fmt: skip


def _statement_deferred(system: MechanicalSystem) -> bool:
    """A tree of bodies whose expanded T, H, M and f nothing has built, and in which nothing moves with t."""
    return pending(system, "mass_matrix") and not system.tree.depends_on_time


def _derive_tree(system: MechanicalSystem) -> EquationsOfMotion:
    """``derive_lagrange`` for a tree of bodies, its statement still deferred (``system/deferred.py``).

    The same equations, field for field: M = ∂²T/∂q̇² and f = Q′ − h of M q̈ = f (M q̈ + h = Q′ by
    d'Alembert), T and H as the system holds them, built when read; the kernels take q̈ from the
    articulated-body recursion and T, H from the tree energy. Nothing in T, V or H moves with t
    (``RigidBodyTree.depends_on_time``), so ∂L/∂t = ∂H/∂t = 0 without the expansion.
    """
    qd, n = system.rates, len(system.coordinates)
    zero = se.Integer(0)
    mass = Deferred(partial(_mass_rows, system))
    accelerations = tuple(internal_symbol("lagrange_ddot", name) for name in system.coordinate_names)
    recursive = _recursive_solve(system)
    balance = EnergyBalance(
        supplied=sum((qd[i] * system.forces[i] for i in range(n)), zero),
        explicit_time=-zero,  # −∂L/∂t
        gradient=None,
        time_derivative=zero,  # ∂H/∂t
    )
    return _equations(system, accelerations, recursive, matrix=mass, rhs=Deferred(partial(_tree_forcing, system)),
                      kinetic=stored(system, "kinetic"), hamiltonian=stored(system, "hamiltonian"), balance=balance)  # fmt: skip


def _equations(system: MechanicalSystem, accelerations, recursive, *, matrix, rhs, kinetic, hamiltonian,
               balance) -> EquationsOfMotion:  # fmt: skip
    """The ``EquationsOfMotion`` of M q̈ = f in (q, q̇), from the system and what the derivation computed
    (``matrix`` and ``rhs`` as tuples, or deferred for a tree whose statement nothing has built)."""
    q, qd = system.coordinates, system.rates
    return EquationsOfMotion(
        formulation="lagrange",
        name=system.name,
        time=system.time,
        state=tuple(q) + tuple(qd),
        state_names=system.coordinate_names + system.rate_names,
        coordinate_names=system.coordinate_names,
        parameters=system.parameters,
        parameter_names=system.parameter_names,
        solve=LinearSolve(
            unknowns=accelerations,
            unknown_names=tuple(f"{name}_ddot" for name in system.coordinate_names),
            matrix=matrix,
            rhs=rhs,
            positive_definite=True,
        ),
        rates=tuple(qd) + accelerations,
        kinetic=kinetic,
        potential=system.potential,
        hamiltonian=hamiltonian,
        energy_balance=balance,
        inputs=system.inputs,
        outputs=system.outputs,
        stop_conditions=system.stop_conditions,
        observed_extra={k: e.xreplace(dict(zip(system.accelerations, accelerations)))
                        for k, e in system.observed_extra.items()},  # fmt: skip
        body_poses=system.body_poses,
        recursive_solve=recursive,
        tree_energy=_tree_energy(system, recursive),
        mass_matrix=matrix,
        layout=StateLayout(positions=tuple(q), velocities=tuple(qd)),
    )


def _mass_rows(system: MechanicalSystem) -> tuple:
    return tuple(tuple(row) for row in system.mass_matrix)


def _tree_forcing(system: MechanicalSystem) -> tuple:
    return tuple(system.forces[i] - system.bias_forces[i] for i in range(len(system.coordinates)))


def _derive_with_attitudes(system: MechanicalSystem, *, location=None) -> EquationsOfMotion:
    """Kane's equations M(q) u̇ + h(q, u) = Q in the velocities u = (q̇, ω) of a tree with quaternion attitudes.

    The positions are (q, quaternions) with q̇ = N(q) u, N = diag(I, ½ Ξ(q_b), …) (``state_layout``); M, h and
    Q come from the bodies with the partial velocities ∂v/∂u (``system/rigid_bodies.py``), the power of the
    forces is uᵀQ, and each quaternion keeps |q_b|² − 1 = 0, an invariant of the layout (projection).
    """
    from ..kinematics.quaternion import xi
    from .state_layout import unit_norm

    positions, velocities, t = system.positions, system.velocities, system.time
    mass = [list(row) for row in system.mass_matrix]
    _require_rate_independent_mass(system, mass, location)
    n, nq = len(velocities), len(positions)
    zero, half = se.Integer(0), se.Rational(1, 2)
    kinematics = [[zero] * n for _ in range(nq)]
    for i in range(len(system.coordinates)):
        kinematics[i][i] = se.Integer(1)
    row, column = len(system.coordinates), len(system.coordinates)
    invariants = []
    for attitude in system.attitudes:
        for k, entries in enumerate(xi(attitude.quaternion)):
            for j, e in enumerate(entries):
                kinematics[row + k][column + j] = half * e
        invariants.append(unit_norm(attitude.body + "_attitude", attitude.quaternion, positions))
        row, column = row + 4, column + 3
    layout = StateLayout(positions=positions, velocities=velocities,
                         kinematics=tuple(map(tuple, kinematics)), invariants=tuple(invariants))  # fmt: skip
    forcing = tuple(system.forces[i] - system.bias_forces[i] for i in range(n))
    accelerations = system.accelerations
    unknown_names = tuple(f"{name}_ddot" for name in system.coordinate_names) + tuple(
        f"{name}_dot" for a in system.attitudes for name in a.angular_velocity_names)
    L = system.lagrangian
    balance = EnergyBalance(
        supplied=sum((u * f for u, f in zip(velocities, system.forces)), zero),
        explicit_time=-L.diff(t),
        gradient=None,
        time_derivative=system.hamiltonian.diff(t),
    )
    return EquationsOfMotion(
        formulation="lagrange",
        name=system.name,
        time=t,
        state=layout.state,
        state_names=system.position_names + system.velocity_names,
        coordinate_names=system.coordinate_names,
        parameters=system.parameters,
        parameter_names=system.parameter_names,
        solve=LinearSolve(unknowns=accelerations, unknown_names=unknown_names, matrix=tuple(map(tuple, mass)),
                          rhs=forcing, positive_definite=True),  # fmt: skip
        rates=layout.position_rates() + accelerations,
        kinetic=system.kinetic,
        potential=system.potential,
        hamiltonian=system.hamiltonian,
        energy_balance=balance,
        inputs=system.inputs,
        outputs=system.outputs,
        stop_conditions=system.stop_conditions,
        observed_extra=dict(system.observed_extra),
        body_poses=system.body_poses,
        recursive_solve=None,
        mass_matrix=tuple(map(tuple, mass)),
        layout=layout,
    )


def _recursive_solve(system: MechanicalSystem):
    """q̈ by the articulated-body algorithm, for a tree of bodies on free joint coordinates.

    The joint forces are τ = Q′ + ∂L₀/∂q, from the system as it is now (with any forces a
    controller added after the bodies were built)."""
    if system.tree is None:
        return None
    from .articulated_body import articulated_body_solve

    tree, L0 = system.tree, system.tree.hand_written
    used = L0.free_symbols
    tau = tuple(f + (L0.diff(c) if c in used else se.Integer(0)) for f, c in zip(system.forces, system.coordinates))
    return articulated_body_solve(tree.bodies, system.coordinates, system.rates, system.time, tree.gravity, tau)


def _tree_energy(system: MechanicalSystem, recursive) -> TreeEnergy | None:
    """T and H by the recursion's velocities, when the system's T and H are still those the tree
    was built with (nothing replaced them since; see ``RigidBodyTree``)."""
    tree = system.tree
    if recursive is None or recursive.kinetic is None or tree.hamiltonian_rest is None:
        return None
    if not same(stored(system, "kinetic"), tree.kinetic) or not same(stored(system, "hamiltonian"), tree.hamiltonian):
        return None
    return TreeEnergy(recursive.kinetic_steps, recursive.kinetic, tree.kinetic_rest, tree.hamiltonian_rest)


def _require_rate_independent_mass(system: MechanicalSystem, mass, location) -> None:
    """The mass-matrix form needs T quadratic in the rates: M = ∂²L/∂q̇² free of q̇.

    Nothing to check for a tree of bodies whose hand-written L₀ has no rates (``system.tree``):
    every body's velocity is J(q, t) q̇ + b(q, t), so M = Σ Jᵀ M_body J has no q̇ in it (the
    check walked every entry of M: 0.7 s of the derivation of a 40-link chain)."""
    if system.tree is not None:
        return
    rates = set(system.rates)
    problems = []
    for i, row in enumerate(mass):
        for j, entry in enumerate(row[: i + 1]):
            used = rates & set(entry.free_symbols)
            if used:
                names = ", ".join(sorted(f"`{r}`" for r in map(str, used)))
                pair = system.coordinate_names[i], system.coordinate_names[j]
                problems.append(
                    Diagnostic(
                        f"the kinetic energy is not quadratic in the rates: ∂²L/∂{pair[0]}_dot∂{pair[1]}_dot "
                        f"depends on {names}",
                        location(("lagrangian", system.energy_key)) if location else None,
                        "the mass-matrix form M(q) q̈ = f needs T = ½ q̇ᵀ M(q) q̇ (+ terms linear in q̇)",
                    )
                )
                break
    if problems:
        raise ModelError(problems).with_stage("deriving (lagrange)")

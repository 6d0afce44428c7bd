"""Newton–Euler vehicle equations in body-fixed velocities (notes eqs. 2.117, 3.77–3.84).

    η̇ = J(η) ν                                                   (2.117, 3.77)
    (M_RB + M_A) ν̇ = τ − (C_RB(ν) + C_A(ν)) ν − D(ν) ν − g(η)    (3.78, 3.82, 3.84)

M_RB (3.79) and C_RB (3.80) from m, r_C/B and I_B; M_A, C_A, D and g from the force blocks
(``vehicle_forces.py``); the vehicle's DOF keep their rows and columns. M ν̇ = b is solved in
the kernel: LDLᵀ when M is symmetric, else LU without pivoting (sym(M) is positive definite, checked
at validation and before each run; a manoeuvring model's published M_A often is not symmetric).

Attitude: a unit quaternion q = (w, x, y, z) with q̇ = ½ Ξ(q) ω + k (1 − |q|²) q — Poisson
kinematics (2.88) in quaternion form and a stabilising term that pulls |q| back to 1 at the rate
k = ``QUATERNION_NORM_GAIN`` without changing the motion on |q| = 1 (the norm is logged); or ZYX
Euler angles with T(Θ) (2.87), stopped where |cos θ| falls to 1e-3 from either side.

Actuators are further states δ with their own first-order rates (``vehicle_system.py``).

Energy: T = ½ νᵀ sym(M) ν (3.85 with M_RB), V(η) of the restoring block, H = T + V. Along the
motion dH/dt = νᵀ(τ − D ν) − νᵀ skew(M) ν̇ since νᵀ C ν = 0 (C skew-symmetric, checked here
symbolically) and νᵀ g = dV/dt; that is ``power``, and ``power_residual`` = dH/dt − power ≈ 0.
"""

from __future__ import annotations

import symengine as se

from ..errors import Diagnostic, ModelError
from ..kinematics import quaternion
from ..kinematics.vehicle_matrices import (
    added_mass_coriolis, euler_kinematics, is_skew_symmetric, restrict, rigid_body_coriolis, rigid_body_mass,
)  # fmt: skip
from ..schema.vehicle_states import EULER, QUATERNION, VELOCITIES
from ..system.internal_symbols import internal_symbol
from ..system.rigid_bodies import euler_singularity_stops
from ..system.vehicle_system import VehicleSystem
from .equations_of_motion import EnergyBalance, EquationsOfMotion, LinearSolve
from .state_layout import StateLayout, unit_norm
from .vehicle_forces import applied, damping, restoring

QUATERNION_NORM_GAIN = se.Integer(1)  # k of the stabilising term, 1/s: a drift of |q| decays as e^(−2kt)
ZERO = se.Integer(0)
_ETA_INDEX = {"x": 0, "y": 1, "z": 2, "phi": 3, "theta": 4, "psi": 5}


def derive_newton_euler(system: VehicleSystem, *, location=None) -> EquationsOfMotion:
    """The vehicle's equations of motion, energies and body-frame outputs (module docstring)."""
    section, build = system.section, system.build
    axes = [VELOCITIES.index(n) for n in system.velocity_names]
    nu, nu6, n = system.velocities, system.nu6, len(system.velocities)
    m, r_c, I_b = system.mass, system.centre_of_mass, system.inertia_b

    added = [[ZERO] * 6 for _ in range(6)]
    if section.added_mass is not None:
        for a, i in enumerate(axes):
            for b, j in enumerate(axes):
                added[i][j] = build(section.added_mass[a][b])
    symmetric_added = [[(added[i][j] + added[j][i]) / 2 for j in range(6)] for i in range(6)]
    coriolis6 = [list(row) for row in rigid_body_coriolis(m, r_c, I_b, nu6)]
    if section.added_mass is not None and section.added_mass_coriolis:
        c_a = added_mass_coriolis(symmetric_added, nu6)
        coriolis6 = [[coriolis6[i][j] + c_a[i][j] for j in range(6)] for i in range(6)]
    mass6 = rigid_body_mass(m, r_c, I_b)
    M = [[mass6[i][j] + added[i][j] for j in axes] for i in axes]
    C = restrict(coriolis6, axes)
    if not is_skew_symmetric(C):  # pragma: no cover - 3.80 and C_A are skew by construction
        where = location(("vehicle",)) if location else None
        raise ModelError(Diagnostic("C(ν) is not skew-symmetric", where, "report this: C_RB + C_A must be −Cᵀ (3.80)")
                         ).with_stage("deriving (newton-euler)")  # fmt: skip

    rotation, position_rates, kinematics_rows, invariants = _kinematics(system)
    down = system.symbols.get("z", ZERO)
    g6, potential = restoring(system, rotation, down)
    tau6, damping6 = applied(system), damping(system)
    rhs = tuple(tau6[i] + damping6[i] - g6[i] - sum((C[a][b] * nu[b] for b in range(n)), ZERO)
                for a, i in enumerate(axes))  # fmt: skip

    # Internal symbols, not dummies: a dummy's hash depends on the dummies made before it (internal_symbols.py).
    accelerations = tuple(internal_symbol("newton_euler", f"{name}_dot") for name in system.velocity_names)
    symmetric = all(se.expand(M[i][j] - M[j][i]) == 0 for i in range(n) for j in range(i + 1, n))
    solve = LinearSolve(unknowns=accelerations, unknown_names=tuple(f"{v}_dot" for v in system.velocity_names),
                        matrix=tuple(tuple(row) for row in M), rhs=rhs, positive_definite=symmetric,
                        positive_real=not symmetric)  # fmt: skip  (sym(M) > 0: checked at validation, run start)

    M_sym = [[(M[i][j] + M[j][i]) / 2 for j in range(n)] for i in range(n)]
    kinetic = sum((nu[i] * M_sym[i][j] * nu[j] for i in range(n) for j in range(n)), ZERO) / 2
    skew_work = sum((nu[i] * (M[i][j] - M[j][i]) / 2 * accelerations[j] for i in range(n) for j in range(n)), ZERO)
    supplied = sum((nu[a] * (tau6[i] + damping6[i]) for a, i in enumerate(axes)), ZERO) - skew_work
    hamiltonian = kinetic + potential

    accel6 = dict(zip(system.velocity_names, accelerations))
    nudot6 = tuple(accel6.get(v, ZERO) for v in VELOCITIES)
    gravity = build(section.gravity) if section.gravity is not None else ZERO
    observed = _observed(system, rotation, nu6, nudot6, gravity)
    stops = system.stop_conditions
    if system.attitude == "euler" and len(axes) == 6:
        stops = stops + euler_singularity_stops("vehicle", system.symbols["theta"])
    state = system.positions + system.velocities + system.actuators
    return EquationsOfMotion(
        formulation="newton_euler", name=system.name, time=system.time, state=state,
        state_names=system.position_names + system.velocity_names + tuple(str(a) for a in system.actuators),
        coordinate_names=(),
        parameters=system.parameters, parameter_names=system.parameter_names, solve=solve,
        rates=tuple(position_rates) + accelerations + system.actuator_rates,
        kinetic=kinetic, potential=potential, hamiltonian=hamiltonian,
        energy_balance=EnergyBalance(supplied=supplied, explicit_time=ZERO, gradient=None, time_derivative=ZERO),
        inputs=system.inputs, outputs=system.outputs, stop_conditions=stops, observed_extra=observed,
        mass_matrix=tuple(tuple(row) for row in M) if symmetric else None,
        layout=StateLayout(positions=system.positions, velocities=system.velocities,
                           others=system.actuators, kinematics=kinematics_rows, invariants=invariants),
    )  # fmt: skip


def _kinematics(system: VehicleSystem):
    """R_b^n, η̇ (with the stabilising term of a quaternion), N = ∂η̇/∂ν on the unit sphere, invariants."""
    nu6 = system.nu6
    symbols = system.symbols
    rotation = system.rotation
    if system.attitude == "quaternion" and QUATERNION[0] in system.position_names:
        q = tuple(symbols[c] for c in QUATERNION)
        xi = quaternion.xi(q)
        linear = tuple(sum((rotation[i][j] * nu6[j] for j in range(3)), ZERO) for i in range(3))
        poisson = tuple(sum((xi[i][j] * nu6[3 + j] for j in range(3)), ZERO) / 2 for i in range(4))
        norm_drift = 1 - sum((c * c for c in q), ZERO)
        rates = linear + tuple(poisson[i] + QUATERNION_NORM_GAIN * norm_drift * q[i] for i in range(4))
        exact = linear + poisson
        invariants = (unit_norm("attitude", q, system.positions),)
    else:
        phi, theta, psi = system.angles
        full = euler_kinematics((phi, theta, psi), nu6)
        rates = exact = tuple(full[_ETA_INDEX[name]] for name in system.position_names)
        invariants = ()
    rows = tuple(tuple(e.diff(v) for v in system.velocities) for e in exact)
    return rotation, rates, rows, invariants


def _observed(system: VehicleSystem, rotation, nu6, nudot6, gravity) -> dict:
    """R, the Euler angles and |q| of a quaternion, and the specific force at B in body axes.

    Specific force (what an accelerometer at B reads): f = v̇ + ω × v − Rᵀ (0, 0, g)."""
    observed = {}
    if system.attitude == "quaternion" and QUATERNION[0] in system.position_names:
        observed.update(zip(EULER, system.angles))
        observed["quaternion_norm"] = se.sqrt(sum((system.symbols[c] ** 2 for c in QUATERNION), ZERO))
    for i in range(3):
        for j in range(3):
            observed[f"R_{i + 1}{j + 1}"] = rotation[i][j]
    v, w = nu6[:3], nu6[3:]
    omega_cross_v = (w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2], w[0] * v[1] - w[1] * v[0])
    for k, axis in enumerate("xyz"):
        observed[f"specific_force_{axis}"] = nudot6[k] + omega_cross_v[k] - rotation[2][k] * gravity
    return observed

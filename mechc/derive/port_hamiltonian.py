"""Port-Hamiltonian systems with dissipation (PCHD), notes eqs. 4.172–4.176.

    ẋ = (J(x) − R(x)) ∂H/∂x + g(x) u + f,       y = g(x)ᵀ ∂H/∂x        (4.172, 4.173)

so that along the motion (J = −Jᵀ drops out)

    dH/dt = −∂Hᵀ R ∂H + yᵀu + ∂Hᵀ f + ∂H/∂t                             (4.174)

``f`` carries the generalised forces Q of a canonical Hamiltonian model, f = (0, Q)
(eq. 4.148), and the forces G β synthesised by IDA-PBC. There is no linear solve:
the rates are explicit. Logged besides H: dH/dt, the supplied power yᵀu (+ ∂Hᵀf),
the dissipated power ∂HᵀR∂H and, per port input, the output y.
"""

from __future__ import annotations

import symengine as se

from ..system import PortHamiltonianSystem
from .equations_of_motion import EnergyBalance, EquationsOfMotion, HamiltonianStructure
from .state_layout import StateLayout
from .structure_checks import check_positive_semidefinite, check_skew_symmetric, energy_maximum_warning


def derive_port_hamiltonian(system: PortHamiltonianSystem, *, location=None) -> EquationsOfMotion:
    """ẋ = (J − R)∇H + g u + f with the power balance (4.174) in ``energy_balance``."""
    x, H, N = system.state, system.hamiltonian, len(system.state)
    zero = se.Integer(0)
    section = "hamiltonian" if system.kind == "hamiltonian" else "port_hamiltonian"

    def where(*key):
        return location((section, *key)) if location else None

    values = system.parameter_values
    if system.kind == "port_hamiltonian":
        check_skew_symmetric(system.J, system.state_names, where("J"))
        check_positive_semidefinite(system.R, "R", system.state_names, x, system.parameters, values,
                                    system.initial_state, where("R"))  # fmt: skip
    elif system.damping is not None:
        n = system.n_coordinates
        check_positive_semidefinite(system.damping, "D", system.state_names, x, system.parameters, values,
                                    system.initial_state, where("D"))  # fmt: skip
    warnings = energy_maximum_warning(H, x, system.state_names, system.parameters, values, system.initial_state,
                                      where("H"))  # fmt: skip

    gradient = [H.diff(xi) for xi in x]
    structure = [[system.J[i][j] - system.R[i][j] for j in range(N)] for i in range(N)]
    m = len(system.port_inputs)
    port = [sum((system.g[i][k] * system.port_inputs[k] for k in range(m)), zero) for i in range(N)]
    force = list(system.force)
    forcing = [port[i] + force[i] for i in range(N)]
    rates = [sum((structure[i][j] * gradient[j] for j in range(N)), zero) + forcing[i] for i in range(N)]

    outputs_y = {
        f"y_{name}": sum((system.g[i][k] * gradient[i] for i in range(N)), zero)
        for k, name in enumerate(system.port_input_names)
    }
    supplied_ports = sum((outputs_y[f"y_{u}"] * system.port_inputs[k] for k, u in enumerate(system.port_input_names)),
                         zero)  # fmt: skip
    supplied_forces = sum((gradient[i] * force[i] for i in range(N)), zero)
    dissipated = sum((gradient[i] * system.R[i][j] * gradient[j] for i in range(N) for j in range(N)), zero)
    explicit_time = H.diff(system.time)
    supplied = supplied_ports + supplied_forces
    dH_dt = sum((gradient[i] * rates[i] for i in range(N)), zero) + explicit_time
    observed = {
        "dH_dt": dH_dt,
        "supplied_power": supplied,
        "dissipated_power": dissipated,
        "power_balance_residual": dH_dt - (supplied - dissipated + explicit_time),
        **outputs_y,
        **system.observed_extra,
    }
    n = system.n_coordinates
    if n:
        at_rest = {p: zero for p in x[n:]}
        potential = H.subs(at_rest)
        kinetic = H - potential
    else:
        potential, kinetic = H, zero  # a general state has no kinetic/potential split: E = V = H
    free = [set(r.free_symbols) for r in rates]
    separable = bool(n) and all(not (free[i] & set(x[:n])) for i in range(n)) and all(
        not (free[i] & set(x[n:])) for i in range(n, N)
    )
    return EquationsOfMotion(
        formulation=system.kind,
        name=system.name,
        time=system.time,
        state=tuple(x),
        state_names=system.state_names,
        coordinate_names=system.coordinate_names,
        parameters=system.parameters,
        parameter_names=system.parameter_names,
        solve=None,
        rates=tuple(rates),
        kinetic=kinetic,
        potential=potential,
        hamiltonian=H,
        energy_balance=EnergyBalance(
            supplied=supplied - dissipated,
            explicit_time=explicit_time,
            gradient=tuple(gradient),
            time_derivative=explicit_time,
        ),
        inputs=system.inputs,
        outputs=system.outputs,
        stop_conditions=system.stop_conditions,
        observed_extra=observed,
        warnings=tuple(warnings),
        layout=StateLayout(positions=tuple(x[:n]), others=tuple(x[n:])),
        structure=HamiltonianStructure(
            gradient=tuple(gradient),
            structure=tuple(tuple(row) for row in structure),
            forcing=tuple(forcing),
            separable=separable,
            n_coordinates=n,
        ),
    )

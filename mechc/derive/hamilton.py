"""Hamilton's canonical equations for an explicit H(t, q, p) (notes eqs. 4.147–4.148, 4.177).

    q̇ = ∂H/∂p,        ṗ = −∂H/∂q − D ∂H/∂p + Q

There is no linear solve: the rates are explicit in (q, p). This is the port-Hamiltonian
form (4.179) with the canonical J (4.166), R = diag(0, D) and f = (0, Q), so the
derivation is that of :mod:`.port_hamiltonian`; a controller adds its IDA-PBC forces
G β to Q (eq. 4.190) and logs H_d and the controls.
"""

from __future__ import annotations

import symengine as se

from ..system import PortHamiltonianSystem
from .equations_of_motion import EquationsOfMotion
from .ida_pbc import hamiltonian_plant_law
from .port_hamiltonian import derive_port_hamiltonian


def derive_hamilton(system: PortHamiltonianSystem, *, location=None) -> EquationsOfMotion:
    """Hamilton's equations in x = (q, p), with IDA-PBC forces when the model has a controller."""
    if system.controller is None:
        return derive_port_hamiltonian(system, location=location)
    n = system.n_coordinates
    law = hamiltonian_plant_law(
        system.controller,
        H=system.hamiltonian,
        coordinates=system.state[:n],
        momenta=system.state[n:],
        damping=system.damping,
        coordinate_names=system.coordinate_names,
        location=location,
    )
    extra_force = (se.Integer(0),) * n + law.forces
    observed = {"H_d": law.desired_energy, **law.controls}
    return derive_port_hamiltonian(system, location=location, extra_force=extra_force, extra_observed=observed)

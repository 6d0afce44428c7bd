"""Hamilton's canonical equations for an explicit H(t, q, p) (notes eqs. 4.147–4.148, 4.177).

    q̇ = ∂H/∂p,        ṗ = −∂H/∂q − D ∂H/∂p + Q

There is no linear solve: the rates are explicit in (q, p). This is the port-Hamiltonian
form (4.179) with the canonical J (4.166), R = diag(0, D) and f = (0, Q), so the
derivation is that of :mod:`.port_hamiltonian`; a controller (``derive.ida_pbc``) has
added its IDA-PBC forces G β to Q (eq. 4.190) and H_d and the controls to the logged
quantities before.
"""

from __future__ import annotations

from ..system import PortHamiltonianSystem
from .equations_of_motion import EquationsOfMotion
from .port_hamiltonian import derive_port_hamiltonian


def derive_hamilton(system: PortHamiltonianSystem, *, location=None) -> EquationsOfMotion:
    """Hamilton's equations in x = (q, p)."""
    return derive_port_hamiltonian(system, location=location)

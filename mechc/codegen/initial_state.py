"""The initial state of models whose state is not (q, q̇): no symbolic imports (used on warm starts)."""

from __future__ import annotations

import numpy as np


def hamiltonian_initial_state(model, module, defaults: np.ndarray):
    """x(0) of a Hamiltonian, port-Hamiltonian or Legendre-transformed model; None for Lagrange."""
    sections = getattr(model, "hamiltonian_sections", None)
    if sections is None:
        return None
    if sections.port_hamiltonian is not None:
        return list(sections.port_hamiltonian.states.values())
    q0 = [c.initial for c in model.coordinates.values()]
    if sections.hamiltonian is not None:
        return q0 + [sections.hamiltonian.momenta.get(q, 0.0) for q in model.coordinates]
    if sections.formulation == "hamiltonian" and getattr(module, "HAS_INITIAL_MOMENTA", False):
        lagrange_state = np.array(q0 + [c.rate for c in model.coordinates.values()], dtype=np.float64)
        momenta = np.zeros(len(q0))
        module.initial_momenta(0.0, lagrange_state, defaults, momenta)
        return q0 + list(momenta)
    return None

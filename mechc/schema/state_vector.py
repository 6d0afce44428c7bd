"""The state vector and the invariant rows of a validated model, known before any derivation.

The derivation (``mechc.derive``) names the states and sets up the invariants; this module gives
the same names and rows from the validated spec alone (pure Python, no symengine), so that
validation can check the names other sections use (the ``trim:`` section). A test holds it
equal to the compiled model's ``STATE_NAMES`` and invariant rows for every shipped model.

======================  =====================================================  =====================================
kind                    states x                                               invariant rows
======================  =====================================================  =====================================
``lagrangian``          q, then q_dot                                          2 per holonomic constraint (f, ḟ),
``bodies``              q, each quaternion body's ``<b>_qw..qz``, q_dot, then  1 per nonholonomic one (eq. 4.4);
                        its ``<b>_wx..wz`` (bodies in tree order)              1 unit norm per quaternion body
``hamiltonian``,        q, then p_q                                            none
``legendre``
``port_hamiltonian``    the section's ``states``                               none
``ida_pbc``             those of its plant                                     those of its plant (none)
``vehicle``             η (x, y, z, qw..qz or phi, theta, psi), ν, actuators   1 unit norm with a quaternion
======================  =====================================================  =====================================
"""

from __future__ import annotations

from .dynamics import Bodies, Hamiltonian, IdaPbc, Lagrangian, LegendreTransform, PortHamiltonian, Vehicle
from .dynamics import constraints_of
from .hamiltonian_sections import momentum_name
from .names import rate_name


def state_names(model) -> tuple[str, ...]:
    """The names of x, in the order of the compiled model's ``state_names``."""
    dynamics = model.dynamics
    while isinstance(dynamics, IdaPbc):
        dynamics = dynamics.plant
    coordinates = tuple(model.coordinates)
    if isinstance(dynamics, (Hamiltonian, LegendreTransform)):
        return coordinates + tuple(momentum_name(q) for q in coordinates)
    if isinstance(dynamics, PortHamiltonian):
        return tuple(dynamics.section.states)
    if isinstance(dynamics, Vehicle):
        return tuple(dynamics.section.state_names) + tuple(a.name for a in dynamics.section.actuators)
    rates = tuple(rate_name(q) for q in coordinates)
    attitudes = [decl.joint.state_names(decl.name) for decl in _quaternion_bodies(dynamics)]
    return coordinates + tuple(n for a in attitudes for n in a[:4]) + rates + tuple(n for a in attitudes for n in a[4:])


def invariant_rows(model) -> tuple[str, ...]:
    """One label per invariant row, in the compiled order: ``position:<c>`` of each holonomic constraint and
    each quaternion's ``position:<body>_attitude``, then ``velocity:<c>`` of every constraint."""
    dynamics = model.dynamics
    if isinstance(dynamics, Vehicle):
        return ("position:attitude",) if dynamics.section.attitude == "quaternion" else ()
    if not isinstance(dynamics, (Lagrangian, Bodies)):
        return ()
    constraints = constraints_of(dynamics)
    position = [f"position:{c.name}" for c in constraints if c.kind == "holonomic"]
    velocity = [f"velocity:{c.name}" for c in constraints]
    norms = [f"position:{decl.name}_attitude" for decl in _quaternion_bodies(dynamics)]
    return tuple(position + norms + velocity)


def _quaternion_bodies(dynamics) -> list:
    if not isinstance(dynamics, Bodies):
        return []
    return [decl for decl in dynamics.mechanism.bodies if decl.joint.attitude == "quaternion"]

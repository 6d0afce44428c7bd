"""The symbolic mechanical system: symbols, Lagrangian, forces and observed quantities.

This is the validated model turned into symengine objects; it knows nothing of
YAML and nothing of how equations are derived from it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from .deferred import BuildsDeferred


@dataclass(frozen=True)
class StopExpression:
    """A stop condition: the run ends where ``expression`` crosses zero in ``direction``."""

    name: str
    expression: Any
    direction: int


@dataclass(frozen=True)
class ConstraintExpression:
    """A constraint ``expression`` = 0: "holonomic" f(t, q) (eq. 4.2) or "nonholonomic" (eq. 4.4).

    ``alpha`` and ``beta`` are its Baumgarte gains (1/s).
    """

    name: str
    kind: str
    expression: Any
    alpha: float
    beta: float
    index: int = 0


@dataclass(frozen=True)
class MechanicalSystem(BuildsDeferred):
    """A holonomic system in generalised coordinates ``q`` with rates ``q_dot``.

    ``lagrangian`` is L(t, q, q_dot) (notes eq. 4.78); ``kinetic`` and ``potential`` are
    T and V when the model gives them (otherwise V = -L at rest and T = L + V);
    ``forces`` are the non-conservative generalised forces Q' of eq. (4.79), one per
    coordinate. Inputs and definitions are already substituted into every expression;
    ``inputs`` keeps them by name so that they can be logged. ``energy_key`` names the
    model's key that gave the energies (``kinetic`` or ``L``), for located errors.
    ``dynamics`` is the spec the system was built from (``schema.dynamics``); ``symbols``
    maps every name the model's expressions use to its symengine object. From a tree of bodies,
    ``lagrangian``, ``kinetic``, ``hamiltonian``, ``mass_matrix``, ``momenta`` and ``bias_forces``
    are built when first read (``deferred.py``).
    """

    name: str
    time: Any
    coordinates: tuple[Any, ...]
    rates: tuple[Any, ...]
    coordinate_names: tuple[str, ...]
    parameters: tuple[Any, ...]
    parameter_names: tuple[str, ...]
    lagrangian: Any
    kinetic: Any
    potential: Any
    forces: tuple[Any, ...]
    inputs: dict[str, Any]
    outputs: dict[str, Any]
    stop_conditions: tuple[StopExpression, ...]
    dynamics: Any = None  # the model's spec (``schema.dynamics``): its ``kind`` picks the derivation
    symbols: Mapping[str, Any] = field(default_factory=dict)  # every name of the model's expressions
    energy_key: str = "kinetic"
    controller: Any = None  # an IdaPbcTarget: IDA-PBC forces (eq. 4.196) join Q′ before deriving
    constraints: tuple[ConstraintExpression, ...] = ()
    # From `bodies` (system/rigid_bodies.py): M and p = ∂L/∂q̇ precomputed, so that Lagrange
    # need not differentiate T twice; point accelerations use the placeholders ``accelerations``.
    mass_matrix: tuple | None = None
    momenta: tuple | None = None
    hamiltonian: Any = None  # pᵀq̇ − L when it has a smaller form than the sum
    accelerations: tuple = ()
    observed_extra: dict = field(default_factory=dict)
    body_poses: dict = field(default_factory=dict)
    body_shapes: dict = field(default_factory=dict)
    # From `bodies`: h of M q̈ + h = Q (velocity, gravity and hand-written-L terms, kinematics/dalembert.py).
    bias_forces: tuple | None = None
    # From `bodies`, when the hand-written L₀ has no rates: the tree for the articulated-body
    # algorithm (derive/articulated_body.py decides whether it applies).
    tree: Any = None
    # From `bodies` with quaternion attitudes (spherical or quaternion free joints): the positions and
    # velocities beyond q and q̇ (``attitudes``), so that x = (q, quaternions, q̇, ω) with q̇ = N(q) u.
    attitudes: tuple["AttitudeStates", ...] = ()

    @property
    def rate_names(self) -> tuple[str, ...]:
        return tuple(f"{name}_dot" for name in self.coordinate_names)

    @property
    def positions(self) -> tuple[Any, ...]:
        """q and every attitude quaternion (w, x, y, z), in this order."""
        return self.coordinates + tuple(s for a in self.attitudes for s in a.quaternion)

    @property
    def velocities(self) -> tuple[Any, ...]:
        """q̇ and every attitude's body angular velocity ω."""
        return self.rates + tuple(s for a in self.attitudes for s in a.angular_velocity)

    @property
    def position_rates(self) -> tuple[Any, ...]:
        """q̇ of the positions: q̇, then ½ Ξ(q) ω of every quaternion."""
        from ..kinematics.quaternion import xi

        out = list(self.rates)
        for a in self.attitudes:
            out += [sum((e * w for e, w in zip(row, a.angular_velocity)), 0) / 2 for row in xi(a.quaternion)]
        return tuple(out)

    @property
    def position_names(self) -> tuple[str, ...]:
        return self.coordinate_names + tuple(n for a in self.attitudes for n in a.quaternion_names)

    @property
    def velocity_names(self) -> tuple[str, ...]:
        return self.rate_names + tuple(n for a in self.attitudes for n in a.angular_velocity_names)


@dataclass(frozen=True)
class AttitudeStates:
    """The state symbols of one body's quaternion attitude: q = (w, x, y, z) and ω^b relative to the parent."""

    body: str
    quaternion: tuple[Any, ...]
    angular_velocity: tuple[Any, ...]

    @property
    def quaternion_names(self) -> tuple[str, ...]:
        return tuple(str(s) for s in self.quaternion)

    @property
    def angular_velocity_names(self) -> tuple[str, ...]:
        return tuple(str(s) for s in self.angular_velocity)

"""The one output type of every formulation: equations of motion with a linear solve.

Lagrange, Hamilton, Newton–Euler and port-Hamiltonian derivations all produce an
:class:`EquationsOfMotion`; code generation consumes only this type.

The state derivative is given in two steps, as the generated kernel computes it:

1. an optional :class:`LinearSolve`, ``A(t, x, p) v = b(t, x, p)``, solved
   numerically at run time for the unknowns ``v`` (for Lagrange: ``M q̈ = f``,
   notes eq. 4.79, with ``v = q̈``; with constraints the augmented system of
   eq. 4.87 with ``v = (q̈, λ)``; for a Legendre transform ``M q̇ = p``, eq. 4.149);
2. ``rates``: ``ẋ_i`` as expressions of ``t, x, p`` and ``v``.

Nothing is inverted symbolically. ``layout`` says what the state is: positions q,
velocities v with q̇ = N(q) v, other states, and the invariants with their residuals
and Jacobians (:mod:`.state_layout`), from which projection and the constraint kernels
are generated.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..system.deferred import BuildsDeferred, Deferred, stored
from .state_layout import StateLayout


@dataclass(frozen=True)
class LinearSolve(BuildsDeferred):
    """``A v = b`` for the unknowns ``v``, solved in the kernel.

    ``positive_definite``: A is symmetric positive definite (a mass matrix), solved by
    LDLᵀ, and a pivot that is not positive is reported as a singular mass matrix
    (code 5). Otherwise A is solved by LU with partial pivoting, and a zero pivot is
    reported as singular constraints (code 6).

    ``positive_real``: A is not symmetric but its symmetric part ½(A + Aᵀ) is positive definite
    (a vehicle's M_RB + M_A with published, non-symmetric added mass). Every leading block of such
    an A is non-singular, so small systems are solved by LU without pivoting as straight-line code.

    ``saddle_point = m > 0`` says more: the last m unknowns are multipliers and
    ``A = [[M, −Gᵀ], [G, 0]]`` with M symmetric positive definite (notes eq. 4.87).
    Small systems are then solved through the Schur complement: LDLᵀ of M, then of
    S = G M⁻¹ Gᵀ (singular S: code 6), as straight-line code without allocation.
    """

    unknowns: tuple[Any, ...]
    unknown_names: tuple[str, ...]
    matrix: tuple[tuple[Any, ...], ...]
    rhs: tuple[Any, ...]
    positive_definite: bool = True
    saddle_point: int = 0
    positive_real: bool = False

    def __post_init__(self) -> None:
        if self.saddle_point and self.positive_definite:
            raise ValueError("a saddle-point system [[M, -Gᵀ], [G, 0]] is not positive definite")
        if self.positive_real and (self.positive_definite or self.saddle_point):
            raise ValueError("`positive_real` is for a non-symmetric A (a symmetric one is `positive_definite`)")


@dataclass(frozen=True)
class EnergyBalance:
    """What the power balance dH/dt = supplied + explicit_time (notes eqs. 4.161–4.162) needs.

    ``supplied`` is q̇ᵀQ′, the power of the non-conservative forces; ``explicit_time`` is
    ∂H/∂t = −∂L/∂t; ``gradient`` is ∂H/∂x along the state, ``time_derivative`` is ∂H/∂t.
    The residual dH/dt − (supplied + explicit_time), with dH/dt = ∂H/∂x·ẋ + ∂H/∂t, is
    identically zero for correctly derived equations.

    ``gradient`` None says that the Hamiltonian is an explicit function of (t, x): the
    kernel then takes ∂H/∂x·ẋ as one directional derivative d/dε H(t, x + ε ẋ) at ε = 0
    instead of 2n partial derivatives (n = 20 chain: 3,600 operations instead of 14,000).
    """

    supplied: Any
    explicit_time: Any
    gradient: tuple[Any, ...] | None
    time_derivative: Any


@dataclass(frozen=True)
class HamiltonianStructure:
    """ẋ = S(t, x) ∇H(x) + f(t, x) with S = J − R: what the structure-preserving integrators need.

    ``gradient`` is ∂H/∂x (explicit in x); ``structure`` the matrix S = J − R (eq. 4.172);
    ``forcing`` f = g u + (0, Q) (eqs. 4.148, 4.172). ``separable``: x = (q, p) with
    q̇ free of q and ṗ free of p (H = T(p) + V(q), Störmer–Verlet applies);
    ``n_coordinates`` is n of x = (q, p), 0 for a general port-Hamiltonian state.
    """

    gradient: tuple[Any, ...]
    structure: tuple[tuple[Any, ...], ...]
    forcing: tuple[Any, ...]
    separable: bool
    n_coordinates: int


@dataclass(frozen=True)
class TreeEnergy:
    """T and H of a tree of bodies as the observe kernel evaluates them, in O(n) named steps.

    ``steps`` (symbol, expression) in order end in ``kinetic``, T of the bodies
    (½ Σ vᵀ I v of the articulated-body recursion's velocities); then T = kinetic +
    ``kinetic_rest`` and H = kinetic + ``hamiltonian_rest`` (V of gravity − L₀), equal to the
    ``EquationsOfMotion``'s expanded ``kinetic`` and ``hamiltonian``, which stay the statement.
    """

    steps: tuple[tuple[Any, Any], ...]
    kinetic: Any
    kinetic_rest: Any
    hamiltonian_rest: Any


@dataclass(frozen=True)
class EquationsOfMotion(BuildsDeferred):
    """``A v = b`` (optional), then ``ẋ = rates(t, x, p, v)``; plus energies and observed quantities.

    ``observed_extra`` holds further logged quantities that may use the unknowns
    ``v`` (for example constraint forces λ), name -> expression. ``warnings`` are
    ``Diagnostic``s (severity "warning") found while deriving; they are stored in the
    generated module so that a warm start still shows them.
    """

    formulation: str
    name: str
    time: Any
    state: tuple[Any, ...]
    state_names: tuple[str, ...]
    coordinate_names: tuple[str, ...]
    parameters: tuple[Any, ...]
    parameter_names: tuple[str, ...]
    solve: LinearSolve | None
    rates: tuple[Any, ...]
    kinetic: Any
    potential: Any
    hamiltonian: Any
    energy_balance: EnergyBalance
    inputs: dict[str, Any]
    outputs: dict[str, Any]
    stop_conditions: tuple[Any, ...]
    observed_extra: dict[str, Any] = field(default_factory=dict)
    warnings: tuple[Any, ...] = ()
    structure: HamiltonianStructure | None = None
    initial_momenta: tuple[Any, ...] = ()  # Legendre transform: p(q, q̇) for the initial state (eq. 4.142)
    constraints: Any = None  # ConstraintRows (mechc.derive.constrained_lagrange) when constrained
    body_poses: dict[str, Any] = field(default_factory=dict)  # body -> (R, r) in the world, for the 3D view
    # The solve's unknowns by the articulated-body algorithm (a RecursiveSolve): how the rhs kernel
    # evaluates M q̈ = f of a tree of bodies in O(n) (derive/articulated_body.py).
    recursive_solve: Any = None
    # T and H of that tree as the observe kernel evaluates them (a TreeEnergy), None otherwise.
    tree_energy: TreeEnergy | None = None
    # M = ∂²T/∂q̇² (eq. 4.79), the mass matrix of the velocities, or None for a formulation without one
    # (an explicit H(q, p), a port-Hamiltonian state). With constraints the solve's matrix is the KKT
    # matrix [[M, −Gᵀ], [G, 0]] (eq. 4.87); M is what must be positive definite.
    mass_matrix: tuple[tuple[Any, ...], ...] | None = None
    # x = (q, v, z) with q̇ = N(q) v and the invariants (constraint rows, unit norms): ``state_layout.py``.
    layout: StateLayout | None = None
    # Tables looked up by a compiled helper (codegen/table_helpers.py): (name, grids, values, outside).
    tables: tuple = ()

    def __post_init__(self) -> None:
        if self.layout is None:
            object.__setattr__(self, "layout", StateLayout(positions=(), others=tuple(self.state)))
        if tuple(self.layout.state) != tuple(self.state):
            raise ValueError("the layout's (positions, velocities, others) must be the state, in its order")

    @property
    def mass_size(self) -> int:
        """n of the n×n mass matrix (0 without one), read without building a deferred M."""
        mass = stored(self, "mass_matrix")
        if type(mass) is Deferred and not mass.built:
            return len(self.layout.velocities)  # deferred only by derive_lagrange, where M is n×n in q̇
        return len(self.mass_matrix) if self.mass_matrix is not None else 0

    @property
    def energy(self) -> Any:
        """Total energy E = T + V."""
        return self.kinetic + self.potential

    @property
    def forcing(self) -> tuple[Any, ...]:
        """The right-hand side b of the linear solve (for Lagrange, f of M q̈ = f)."""
        return self.solve.rhs if self.solve is not None else ()

    @property
    def uses_unknowns_after_solve(self) -> bool:
        """True when something besides ẋ needs the unknowns v (then they are recomputed for logging)."""
        if self.solve is None:
            return False
        unknowns = set(self.solve.unknowns)
        return any(unknowns & set(e.free_symbols) for e in self.observed_extra.values())

    def observed(self) -> dict[str, Any]:
        """Every logged quantity but the power residual (which needs ẋ): name -> expression."""
        quantities = {
            "T": self.kinetic,
            "V": self.potential,
            "E": self.energy,
            "H": self.hamiltonian,
            "power": self.energy_balance.supplied,
        }
        quantities.update(self.inputs)
        quantities.update(self.outputs)
        quantities.update(self.observed_extra)
        return quantities

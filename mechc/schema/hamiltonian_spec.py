"""The `hamiltonian:`, `port_hamiltonian:` and `controller:` sections (notes eqs. 4.147-4.209).

Read and checked by ``hamiltonian_sections.py``.
"""

from __future__ import annotations

from pydantic import Field

from .field_types import Expression, InitialValue, Matrix, _Spec


class HamiltonianSpec(_Spec):
    """A model given by its Hamiltonian H(t, q, p) in the coordinates and their momenta `p_<q>` (eqs. 4.147-4.148)."""

    H: Expression = Field(
        description="The Hamiltonian H(t, q, p); the momentum of coordinate `q` is written `p_q`. Names: parameters, "
        "coordinates, momenta `p_<q>`, definitions, inputs, `t`, `pi`, `e`."
    )
    momenta: dict[str, InitialValue] = Field(
        default_factory=dict,
        description="Initial momenta: coordinate name -> p(0), a number or an expression of the parameters (default 0).",
    )
    D: Matrix | None = Field(
        None, description="Damping matrix D(q, p), n x n, symmetric >= 0: p_dot gets -D dH/dp (eq. 4.177)."
    )


class PortHamiltonianSpec(_Spec):
    """x_dot = (J(x) - R(x)) dH/dx + g(x) u, y = g(x)^T dH/dx (eqs. 4.172-4.173)."""

    states: dict[str, InitialValue] = Field(
        description="State variables x: name -> initial value, a number or an expression of the parameters."
    )
    H: Expression = Field(description="The stored energy H(x). Names: parameters, states, definitions, inputs, `t`.")
    J: Matrix = Field(description="Interconnection matrix J(x), square, skew-symmetric.")
    R: Matrix | None = Field(None, description="Dissipation matrix R(x), square, symmetric >= 0 (default 0).")
    g: Matrix | None = Field(None, description="Input matrix g(x): one row per state, one column per input.")
    inputs: list[str] = Field(
        default_factory=list, description="Names of the inputs u (entries of the `inputs:` section), one per column of g."
    )


class IdaPbcSpec(_Spec):
    """Energy shaping and damping injection for the mechanical form (eqs. 4.190-4.196, 4.208-4.209)."""

    G: Matrix = Field(description="Input matrix G(q, p): one row per coordinate, one column per control.")
    controls: list[str] = Field(description="Names of the control forces, one per column of G (logged).")
    V_d: Expression | None = Field(None, description="Desired potential energy V_d(q); H_d = T + V_d (eq. 4.193).")
    H_d: Expression | None = Field(None, description="Desired Hamiltonian H_d(q, p), instead of `V_d`.")
    D_d: Matrix | None = Field(None, description="Desired damping D_d, n x n (default: the plant's damping D).")
    equilibrium: dict[str, Expression] = Field(
        description="The desired equilibrium q*: coordinate name -> expression of the parameters."
    )


class ControllerSpec(_Spec):
    """A controller synthesised by mechc."""

    ida_pbc: IdaPbcSpec = Field(description="Interconnection and damping assignment passivity-based control.")

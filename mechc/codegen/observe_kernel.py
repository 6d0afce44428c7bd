"""``observe(t, x, p, rates, out)``: the observed quantities at one stored row, from the rates there.

``observe`` evaluates the observed quantities (T, V, E, H, the power balance, inputs,
outputs, extras) at one stored row from the rates there; for a tree of bodies T and dT/dt
come from the articulated-body recursion's named steps, dT/dt in forward mode
(``directional_derivative``), so the kernel is O(n) for a chain of n bodies.
"""

from __future__ import annotations

import symengine as se

from ..derive import EquationsOfMotion
from ..system.internal_symbols import internal_symbol
from .directional_derivative import forward_derivative
from .kernel_writer import KernelWriter, symbolic
from .partial_sums import running_sums


OBSERVED_ENERGY_NAMES = ("T", "V", "E", "H", "power", "power_residual")


def observed_names(eom: EquationsOfMotion) -> tuple[str, ...]:
    return OBSERVED_ENERGY_NAMES + tuple(eom.inputs) + tuple(eom.outputs) + tuple(eom.observed_extra)


def observe_source(eom: EquationsOfMotion, writer: KernelWriter) -> str:
    """``observe(t, x, p, rates, out)``: the observed quantities at one row, given the rates there.

    ``rates`` is what ``rhs`` wrote at (t, x): ẋ, then the logged unknowns v.
    """
    balance = eom.energy_balance
    n = len(eom.state)
    named = list(eom.inputs.values()) + list(eom.outputs.values()) + list(eom.observed_extra.values())
    known = {}
    if eom.uses_unknowns_after_solve:
        known = {symbol: f"rates[{n + i}]" for i, symbol in enumerate(eom.solve.unknowns)}
    lines, loaded = [], set()
    tree = eom.tree_energy if balance.gradient is None else None
    if tree is None:  # (a tree's expanded T and H are the statement, not read here: system/deferred.py)
        kinetic, energy, hamiltonian = eom.kinetic, eom.energy, eom.hamiltonian
    if balance.gradient is None:  # ∂H/∂x·ẋ = d/dε H(t, x + ε ẋ) at ε = 0, with ẋ = rates[:n]
        directions = tuple(internal_symbol("observe_xdot", str(i)) for i in range(n))
        known = {**known, **{d: f"rates[{i}]" for i, d in enumerate(directions)}}
        if tree is not None:  # a tree of bodies: T_bodies and its rate by the recursion's named steps
            lines, kinetic, energy, hamiltonian, rate = _tree_energy_lines(eom, writer, tree, directions, known, loaded)
            rest = tree.hamiltonian_rest
        else:
            rest = eom.hamiltonian
        epsilon = internal_symbol("observe_epsilon")
        shifted = symbolic(rest).xreplace({x: x + epsilon * d for x, d in zip(eom.state, directions)})
        along = [shifted.diff(epsilon).xreplace({epsilon: se.Integer(0)})]
        if tree is not None:
            along = [along[0] + rate]
    else:
        along = list(balance.gradient)
    expressions = [
        kinetic,
        eom.potential,
        energy,
        hamiltonian,
        balance.supplied,
        balance.explicit_time,
        balance.time_derivative,
        *along,
        *named,
    ]
    body, results = writer.body(expressions, known=known, loaded=loaded)
    lines += body
    T, V, E, H, supplied, explicit_time, dH_dt = results[:7]
    gradient = results[7 : 7 + len(along)]
    values = results[7 + len(along) :]
    if balance.gradient is None:
        rate = gradient[0]
    else:
        rate = " + ".join(f"{g}*rates[{i}]" for i, g in enumerate(gradient)) or "0.0"
    body = [
        *lines,
        f"    out[0] = {T}",
        f"    out[1] = {V}",
        f"    out[2] = {E}",
        f"    out[3] = {H}",
        f"    out[4] = {supplied}",
        "    # dH/dt along the motion minus the power it should equal (notes eq. 4.161)",
        f"    out[5] = ({rate} + {dH_dt}) - ({supplied} + {explicit_time})",
    ]
    body += [f"    out[{6 + k}] = {value}" for k, value in enumerate(values)]
    return "\n".join(["def observe(t, x, p, rates, out):", *body, "    return 0"])


def _tree_energy_lines(eom: EquationsOfMotion, writer: KernelWriter, tree, directions, known: dict, loaded: set):
    """Lines computing T_bodies (``_kT``) and its rate along ẋ (``_kdT``) from the recursion's
    steps, the rate in forward mode (``directional_derivative``); and T, E, H and dT_bodies/dt
    as expressions of them (``known`` gets their names)."""
    direction = dict(zip(eom.state, directions))
    steps = running_sums(tree.steps)
    rate_steps, rate = forward_derivative(steps, tree.kinetic, direction)
    lines, (value, value_rate) = writer.sequence(steps + rate_steps, [tree.kinetic, rate], prefix="_k",
                                                 loaded=loaded, known=known)  # fmt: skip
    lines += [f"    _kT = {value}", f"    _kdT = {value_rate}"]
    bodies, bodies_rate = internal_symbol("observe_T_bodies"), internal_symbol("observe_T_bodies_dot")
    known.update({bodies: "_kT", bodies_rate: "_kdT"})
    kinetic = bodies + symbolic(tree.kinetic_rest)
    return lines, kinetic, kinetic + symbolic(eom.potential), bodies + symbolic(tree.hamiltonian_rest), bodies_rate

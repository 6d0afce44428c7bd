"""T, H and dH/dt of a tree of bodies as the observe kernel evaluates them (``TreeEnergy``).

For a tree on free joint coordinates the observe kernel takes T = Σ ½ m|v_C|² + ½ ωᵀI_Cω from
the articulated-body recursion's velocities (O(n) named steps) and dT/dt along the motion by
forward-mode differentiation of those steps, instead of the expanded T and the derivative of
the expanded H (notes eqs. 4.48, 4.141, 4.161). These must be the same numbers as the expanded
expressions, which stay the statement of the equations; and the kernel must stay linear in n.
"""

from __future__ import annotations

import ast

import numpy as np
import pytest
import symengine as se

from benchmarks.n_link_bodies import n_link_bodies_yaml
from mechc.codegen.kernel_writer import KernelWriter
from mechc.codegen.observe_kernel import observe_source
from mechc.pipeline import compile_model, derive_model, load_model
from mechc.schema import validate
from mechc.source import load_source_text

from .conftest import MODELS
from .test_articulated_body import BRANCHED_TREE, ROTOR

# The same quantities by two evaluation orders in double precision (values of order 1-100).
AGREEMENT_RTOL = 1e-9


def _model(text: str):
    return validate(load_source_text(text))


def _value(expression, values: dict) -> float:
    expression = expression if isinstance(expression, se.Basic) else se.Integer(int(expression))
    return float(expression.xreplace({s: se.RealDouble(v) for s, v in values.items() if s in expression.free_symbols}))


def _reference(eom, t: float, x: np.ndarray, p: np.ndarray, rates: np.ndarray) -> dict:
    """T, E, H and dH/dt along ẋ = rates from the expanded expressions of ``eom``."""
    values = {eom.time: t, **dict(zip(eom.state, x)), **dict(zip(eom.parameters, p))}
    epsilon = se.Dummy("epsilon")
    shifted = eom.hamiltonian.xreplace({s: s + epsilon * float(r) for s, r in zip(eom.state, rates)})
    along = shifted.diff(epsilon).xreplace({epsilon: se.Integer(0)})
    return {"T": _value(eom.kinetic, values), "E": _value(eom.energy, values), "H": _value(eom.hamiltonian, values),
            "dH": _value(along, values) + _value(eom.energy_balance.time_derivative, values),
            "power": _value(eom.energy_balance.supplied, values) + _value(eom.energy_balance.explicit_time, values)}  # fmt: skip


@pytest.mark.parametrize(
    "source", [BRANCHED_TREE, n_link_bodies_yaml(5), MODELS / "free_rigid_body.yaml", MODELS / "double_pendulum_bodies.yaml"],
    ids=["branched_tree", "chain_5", "free_rigid_body", "double_pendulum_bodies"],
)
def test_observe_of_a_tree_gives_the_expanded_energies_and_power_balance(source, tmp_path):
    model = load_model(source) if not isinstance(source, str) else _model(source)
    eom = derive_model(model)
    assert eom.tree_energy is not None  # every one is a tree on free joint coordinates
    compiled = compile_model(model, cache_dir=tmp_path)
    names = list(compiled.observed_names)
    rng = np.random.default_rng(7)
    p = compiled.parameters()
    for _ in range(5):
        t = float(rng.uniform(0, 2))
        x = compiled.initial_state + rng.normal(scale=0.7, size=len(compiled.state_names))
        out = np.empty(len(names))
        assert compiled.kernels.observe(t, x, p, out) == 0
        _, rates = compiled.kernels.rates(t, x, p)
        want = _reference(eom, t, x, p, rates[: len(x)])
        for key in ("T", "E", "H"):
            assert out[names.index(key)] == pytest.approx(want[key], rel=AGREEMENT_RTOL, abs=1e-12), key
        # power_residual = dH/dt along the motion − the power of the forces: the same in both evaluations
        scale = max(1.0, abs(want["dH"]), abs(want["power"]))
        assert out[names.index("power_residual")] == pytest.approx(want["dH"] - want["power"], abs=AGREEMENT_RTOL * scale)


def test_a_tree_with_a_hand_written_kinetic_energy_keeps_the_expanded_form():
    eom = derive_model(_model(ROTOR))
    assert eom.recursive_solve is None and eom.tree_energy is None


def _operations(n: int) -> int:
    eom = derive_model(_model(n_link_bodies_yaml(n)))
    tree = ast.parse(observe_source(eom, KernelWriter(eom)))
    return sum(isinstance(node, (ast.BinOp, ast.UnaryOp, ast.Call)) for node in ast.walk(tree))


def test_observe_of_a_chain_grows_linearly_with_its_length():
    """Twice the links, twice the operations (the expanded T and its derivative grew 3.5× per doubling)."""
    assert _operations(24) <= 2.2 * _operations(12)

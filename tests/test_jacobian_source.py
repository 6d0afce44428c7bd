"""The generated Jacobian kernel: its form (what numba's compile time depends on) and its values
against Pinocchio's analytical derivatives of the articulated-body algorithm."""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import numpy as np
import pytest

from mechc.codegen.cache import content_hash
from mechc.linearize.inputs import with_input_perturbations
from mechc.linearize.jacobian_module import module_text
from mechc.pipeline import derive_model, load_model
from mechc.schema import validate
from mechc.source import load_source_text

sys.path.insert(0, str(Path(__file__).parent.parent / "benchmarks"))
from n_link_bodies import n_link_bodies_yaml  # noqa: E402

MODELS = Path(__file__).parent.parent / "models"
# Pinocchio and mechc evaluate the same recursion in a different order: rounding only.
PINOCCHIO_AGREEMENT = 1e-9


def _chain(n: int):
    return validate(load_source_text(n_link_bodies_yaml(n), file=f"n_link_bodies_{n}.yaml"))


def _kernel_function(model) -> ast.FunctionDef:
    text = module_text(derive_model(with_input_perturbations(model)), content_hash(model), len(model.parameters), False)
    tree = ast.parse(text)
    return next(node for node in tree.body if isinstance(node, ast.FunctionDef) and node.name == "jacobian")


SOLVES = {"chain": lambda: _chain(4), "double_pendulum": lambda: load_model(MODELS / "double_pendulum.yaml"),
          "pendulum_cartesian": lambda: load_model(MODELS / "pendulum_cartesian.yaml")}  # fmt: skip


@pytest.mark.parametrize("name", SOLVES)
def test_every_local_of_the_jacobian_kernel_is_assigned_once_without_branches(name):
    """A name assigned in two places (the same tangent in two column loops) or a conditional
    expression makes numba's SSA reconstruction rename it through every block (39 % of the
    n = 10 chain's compile time)."""
    function = _kernel_function(SOLVES[name]())
    assigned: dict[str, int] = {}
    for node in ast.walk(function):
        assert not isinstance(node, ast.IfExp), ast.unparse(node)
        if isinstance(node, ast.Assign):
            for target in node.targets:
                if isinstance(target, ast.Name):
                    assigned[target.id] = assigned.get(target.id, 0) + 1
    twice = sorted(name for name, count in assigned.items() if count > 1)
    assert twice == []


def test_chain_angle_sums_are_running_sums_in_the_jacobian():
    """cos(θ₁ + … + θ_k) of link k: one addition per link (and per tangent), not k − 1."""
    function = _kernel_function(_chain(6))
    for node in ast.walk(function):
        if isinstance(node, ast.Call):
            for argument in node.args:
                terms = 1
                while isinstance(argument, ast.BinOp) and isinstance(argument.op, ast.Add):
                    terms, argument = terms + 1, argument.left
                assert terms < 3, ast.unparse(node)


def test_a_partial_that_is_a_step_or_its_negation_is_read_not_assigned():
    """∂cos u/∂u = −sin u is the negation of the step sin's; ∂(−a b)/∂a = −b: no statements of their own."""
    function = _kernel_function(_chain(6))
    steps: dict[str, str] = {}
    for node in function.body:
        if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name):
            name, value = node.targets[0].id, node.value
            if name.startswith(("_g", "_h")):
                negated = value.operand if isinstance(value, ast.UnaryOp) and isinstance(value.op, ast.USub) else None
                if isinstance(value, ast.BinOp) and isinstance(value.op, ast.Mult) and ast.unparse(value.left) == "-1.0":
                    negated = value.right
                assert not isinstance(negated, ast.Name), ast.unparse(node)
                assert ast.unparse(value) not in steps, (ast.unparse(node), steps.get(ast.unparse(value)))
            steps.setdefault(ast.unparse(value), name)


def _pinocchio_chain(n: int):
    import pinocchio as pin

    model = pin.Model()
    parent, l = 0, 1.0 / n
    for k in range(n):
        placement = pin.SE3(np.eye(3), np.array([0.0, -l if k else 0.0, 0.0]))
        joint = model.addJoint(parent, pin.JointModelRZ(), placement, f"theta{k + 1}")
        model.appendBodyToJoint(joint, pin.Inertia(1.0, np.array([0.0, -l, 0.0]), np.zeros((3, 3))), pin.SE3.Identity())
        parent = joint
    model.gravity.linear = np.array([0.0, -9.81, 0.0])
    return model


@pytest.mark.parametrize("n", [4, 8])  # l = 1/n exact in the YAML's six digits
def test_chain_jacobian_agrees_with_pinocchio_aba_derivatives(n, tmp_path):
    pin = pytest.importorskip("pinocchio")
    from mechc.linearize.jacobian_module import jacobian_kernel
    from mechc.linearize.linearisation import extended_parameters
    from mechc.pipeline import compile_model

    model = _chain(n)
    compiled = compile_model(model)
    kernel = jacobian_kernel(model)
    rng = np.random.default_rng(n)
    q, v = rng.uniform(-1.0, 1.0, n), rng.uniform(-2.0, 2.0, n)
    code, value, J = kernel.evaluate(0.0, np.concatenate([q, v]), extended_parameters(compiled, kernel))
    assert code == 0
    chain = _pinocchio_chain(n)
    data = chain.createData()
    pin.computeABADerivatives(chain, data, q, v, np.zeros(n))
    expected = np.hstack([data.ddq_dq, data.ddq_dv])
    assert np.abs(J[n : 2 * n, : 2 * n] - expected).max() <= PINOCCHIO_AGREEMENT * np.abs(expected).max()
    assert np.allclose(J[:n, :2 * n], np.hstack([np.zeros((n, n)), np.eye(n)]), rtol=0, atol=0)

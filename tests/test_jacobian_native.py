"""The Jacobian kernel compiled from LLVM IR with SIMD column blocks (linearize/jacobian_ir.py) against
the numba kernel of the same module: the same numbers bit for bit, the same status codes."""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import numpy as np
import pytest

from mechc.linearize.jacobian_module import jacobian_kernel
from mechc.linearize.linearisation import extended_parameters
from mechc.pipeline import compile_model, load_model
from mechc.schema import validate
from mechc.source import load_source_text

ROOT = Path(__file__).parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from n_link_bodies import n_link_bodies_yaml  # noqa: E402


def _chain(n: int):
    return validate(load_source_text(n_link_bodies_yaml(n), file=f"n_link_bodies_{n}.yaml"))


def _numba(kernel, t, x, p, groups):
    """What the module's numba function computes, called as before the IR translation."""
    from mechc.codegen.scalar_typing import install

    install()
    module = kernel.module
    wanted = np.array([name in groups for name in kernel.groups], dtype=np.int64)
    value = np.empty(module.N_ROW)
    out = np.full((module.N_ROW, module.N_STATE + module.N_PARAM), np.nan)
    code = int(module.jacobian(float(t), np.ascontiguousarray(x, dtype=float), p, wanted, value, out))
    return code, value, out


def _states(kernel, x0, count: int, seed: int):
    rng = np.random.default_rng(seed)
    return [x0] + [x0 + rng.uniform(-1.0, 1.0, x0.size) for _ in range(count)]


# chain n = 7: groups of 7 columns in blocks of 4 (the last block overlaps the one before);
# the others are shipped tree models (articulated-body recursion), with outputs and invariants.
IR_MODELS = {"chain7": lambda: _chain(7), "chain2": lambda: _chain(2),
             "spherical_pendulum": lambda: load_model(ROOT / "models" / "spherical_pendulum.yaml"),
             "planar_manipulator": lambda: load_model(ROOT / "models" / "planar_manipulator.yaml")}  # fmt: skip


@pytest.mark.parametrize("name", IR_MODELS)
def test_ir_jacobian_equals_the_numba_kernel_bit_for_bit(name):
    model = IR_MODELS[name]()
    compiled = compile_model(model)
    kernel = jacobian_kernel(model)
    assert kernel.native is not None, kernel.numba_reason
    p = extended_parameters(compiled, kernel)
    x0 = np.asarray(compiled.initial_state, dtype=float)
    every = kernel.groups
    for x in _states(kernel, x0, 4, seed=len(name)):
        for groups in (every, every[:1], every[1:]):
            code, value, out = kernel.evaluate(0.3, x, p, groups)
            expected = _numba(kernel, 0.3, x, p, groups)
            assert code == expected[0] == 0
            assert np.array_equal(value, expected[1])
            assert np.array_equal(out, expected[2], equal_nan=True)  # NaN in the columns not asked for
            assert np.array_equal(np.signbit(out), np.signbit(expected[2]))  # to the sign of the zeros


def test_a_nan_state_or_a_singular_recursion_gives_the_numba_kernels_code():
    model = _chain(3)
    compiled = compile_model(model)
    kernel = jacobian_kernel(model)
    assert kernel.native is not None
    p = extended_parameters(compiled, kernel)
    x = np.asarray(compiled.initial_state, dtype=float).copy()
    x[1] = np.nan
    code, _, _ = kernel.evaluate(0.0, x, p)
    assert code == _numba(kernel, 0.0, x, p, kernel.groups)[0] == 5
    massless = p.copy()
    massless[: len(model.parameters)] = 0.0  # zero masses and lengths: the articulated inertias vanish
    code, _, _ = kernel.evaluate(0.0, np.asarray(compiled.initial_state, dtype=float), massless)
    assert code == _numba(kernel, 0.0, np.asarray(compiled.initial_state, dtype=float), massless, kernel.groups)[0] == 5


def test_the_lu_solve_of_a_non_tree_model_stays_numba():
    model = load_model(ROOT / "models" / "pendulum_cartesian.yaml")
    kernel = jacobian_kernel(model)
    assert kernel.native is None
    assert "LU solve" in kernel.numba_reason


def test_the_ir_kernel_is_cached_as_object_code_beside_its_module():
    from mechc.codegen.object_cache import MAGIC

    model = _chain(5)
    kernel = jacobian_kernel(model)
    assert kernel.native is not None
    entry = Path(kernel.module.__file__).with_suffix(".jacobian.native")
    assert entry.is_file() and entry.read_bytes().startswith(MAGIC)


def test_column_loops_outside_the_subset_are_refused():
    from mechc.linearize.jacobian_ir import Unsupported, check

    def function(body: str) -> ast.FunctionDef:
        text = f"def jacobian(t, x, p, wanted, value, out):\n    _a = x[0]\n{body}\n    return 0\n"
        return ast.parse(text).body[0]

    check(function("    for j in range(0, 3):\n        d_a = (j == 1) * 1.0\n        out[0, j] = _a * d_a"))
    for body, reason in [
        ("    for j in range(0, 3):\n        out[0, 1] = 0.0", "only out[row, j]"),
        ("    for j in range(0, 3):\n        d = math.sin(_a)", "math.sin"),
        ("    for j in range(0, 3):\n        d = (j < 1) * 1.0", "only `j == k`"),
        ("    for j in range(0, 3):\n        _a = 1.0", "also a local"),
        ("    for j in range(0, x[0]):\n        d = 1.0", "the loop"),
        ("    A = np.empty((2, 2))", "LU solve"),
    ]:  # fmt: skip
        with pytest.raises(Unsupported, match=reason.replace("[", r"\[").replace("(", r"\(")):
            check(function(body))

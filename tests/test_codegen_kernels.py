"""The generated kernels equal ``sympy.lambdify`` of the same expressions at random states.

The oracle: the symbolic equations (converted to sympy) are lambdified and the
linear system M q̈ = f solved with numpy; mechc's kernel evaluates the CSE'd
source and solves by LDLᵀ. Both round differently, never more than a few ulps
times the condition number of M.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mechc.codegen import generate
from mechc.pipeline import derive_model, load_model

from .conftest import MODELS

# Different evaluation order (CSE, LDLᵀ vs LU) changes rounding only: relative 1e-10
# leaves room for the condition numbers of these small mass matrices (< 1e3).
KERNEL_RTOL = 1e-10
KERNEL_ATOL = 1e-12
STATES_PER_MODEL = 25

MODEL_NAMES = ["pendulum", "damped_pendulum", "double_pendulum", "mass_spring_2dof", "cylinder_on_slope"]


@pytest.fixture(scope="module", params=MODEL_NAMES)
def case(request):
    model = load_model(MODELS / f"{request.param}.yaml")
    eom = derive_model(model)
    compiled = generate(eom, model)
    symbols = [s._sympy_() for s in (eom.time, *eom.state, *eom.parameters)]
    n = len(eom.coordinate_names)
    M = sp.Matrix(n, n, lambda i, j: eom.mass_matrix[i][j]._sympy_())
    f = sp.Matrix([e._sympy_() for e in eom.forcing])
    oracle = {
        "M": sp.lambdify(symbols, M, "numpy"),
        "f": sp.lambdify(symbols, f, "numpy"),
        "observed": sp.lambdify(symbols, [e._sympy_() for e in eom.observed().values()], "numpy"),
    }
    return compiled, eom, oracle


def _random_states(compiled, rng):
    for _ in range(STATES_PER_MODEL):
        t = rng.uniform(0.0, 10.0)
        x = rng.uniform(-2.0, 2.0, size=len(compiled.state_names))
        p = compiled.parameter_defaults * rng.uniform(0.5, 2.0, size=len(compiled.parameter_defaults))
        yield t, x, p


def test_rhs_equals_lambdified_solution(case):
    compiled, eom, oracle = case
    rng = np.random.default_rng(20261213)
    n = len(eom.coordinate_names)
    for t, x, p in _random_states(compiled, rng):
        dx = np.empty_like(x)
        assert compiled.kernels.rhs(t, x, p, dx) == 0
        args = (t, *x, *p)
        expected_acceleration = np.linalg.solve(np.array(oracle["M"](*args), dtype=float),
                                                np.array(oracle["f"](*args), dtype=float).ravel())
        np.testing.assert_allclose(dx[:n], x[n:], rtol=0, atol=0)
        np.testing.assert_allclose(dx[n:], expected_acceleration, rtol=KERNEL_RTOL, atol=KERNEL_ATOL)


def test_mass_matrix_equals_lambdified(case):
    compiled, eom, oracle = case
    rng = np.random.default_rng(7)
    for t, x, p in _random_states(compiled, rng):
        expected = np.array(oracle["M"](t, *x, *p), dtype=float)
        np.testing.assert_allclose(compiled.mass_matrix_at(x, p, t), expected, rtol=KERNEL_RTOL, atol=KERNEL_ATOL)


def test_observed_quantities_equal_lambdified(case):
    """T, V, E, H, q̇ᵀQ′, inputs and outputs at one row (the jitted per-row kernel)."""
    compiled, eom, oracle = case
    rng = np.random.default_rng(11)
    names = list(eom.observed())
    out = np.empty(len(compiled.observed_names))
    for t, x, p in _random_states(compiled, rng):
        assert compiled.kernels.observe(t, x, p, out) == 0
        expected = np.array(oracle["observed"](t, *x, *p), dtype=float)
        got = np.array([out[compiled.observed_names.index(name)] for name in names])
        np.testing.assert_allclose(got, expected, rtol=KERNEL_RTOL, atol=KERNEL_ATOL)


def test_power_residual_vanishes_for_derived_equations(case):
    """dH/dt from ∂H/∂x·ẋ equals q̇ᵀQ′ − ∂L/∂t (eq. 4.161) at any state, not only on trajectories."""
    compiled, _, _ = case
    rng = np.random.default_rng(3)
    out = np.empty(len(compiled.observed_names))
    for t, x, _ in _random_states(compiled, rng):
        compiled.kernels.observe(t, x, compiled.parameter_defaults, out)
        residual = out[compiled.observed_names.index("power_residual")]
        assert abs(residual) <= 1e-9 * (1.0 + abs(out[compiled.observed_names.index("E")]))


def test_events_equal_stop_expressions():
    model = load_model(MODELS / "cylinder_on_slope.yaml")
    compiled = generate(derive_model(model), model)
    x = np.array([12.5, 0.3])
    out = np.empty(1)
    compiled.kernels.events(0.0, x, compiled.parameter_defaults, out)
    values = dict(zip(compiled.parameter_names, compiled.parameter_defaults))
    assert out[0] == pytest.approx(values["ell"] / values["r"] - 12.5, rel=1e-15)


@pytest.mark.parametrize("name", ["pendulum_cartesian", "rolling_disk", "two_particles_rigid"])
def test_schur_complement_solve_equals_general_lu(name, tmp_path):
    """The straight-line Schur-complement solve of [[M, −Gᵀ], [G, 0]] (eq. 4.87) equals LU with pivoting."""
    from dataclasses import replace

    from mechc.codegen.generate import module_source
    from mechc.codegen.module_loader import load_generated_module
    from mechc.codegen.native import ModelKernels

    model = load_model(MODELS / f"{name}.yaml")
    eom = derive_model(model)
    assert eom.solve.saddle_point > 0
    schur = generate(eom, model)
    general = replace(eom, solve=replace(eom.solve, saddle_point=0))
    lu = ModelKernels(load_generated_module(module_source(general, "0" * 64), cache_dir=tmp_path, module_name=f"lu_{name}"))
    rng = np.random.default_rng(5)
    for t, x, p in _random_states(schur, rng):
        fast, oracle = np.empty_like(x), np.empty_like(x)
        assert schur.kernels.rhs(t, x, p, fast) == 0
        assert lu.rhs(t, x, p, oracle) == 0
        np.testing.assert_allclose(fast, oracle, rtol=KERNEL_RTOL, atol=KERNEL_ATOL)

"""Exact linearisation, modes and trim against closed forms and a central difference of the compiled rhs."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from mechc.errors import ModelError
from mechc.linearize import linearize, trim
from mechc.pipeline import compile_model, load_model
from mechc.source import load_source_text
from mechc.schema import validate

MODELS = sorted((Path(__file__).parent.parent / "models").glob("*.yaml"))


def _compiled(text: str, name: str = "test.yaml"):
    return compile_model(validate(load_source_text(text, file=name)))


MSD = """\
mechc: 1
name: msd
parameters:
  m: {value: 1.0, unit: kg}
  k: {value: 1.0e5, unit: N/m}
  c: {value: 100.0, unit: N s/m}
coordinates:
  x: {initial: 0.0, unit: m}
inputs:
  F: 0.0
lagrangian:
  kinetic: 0.5*m*x_dot**2
  potential: 0.5*k*x**2
forces:
  x: -c*x_dot + F
outputs:
  spring_force: {expression: -k*x, unit: N}
simulate: {duration: 1.0, dt: 0.01}
"""

CART_POLE = """\
mechc: 1
name: cart_pole
parameters: {M: 2.0, m: 0.5, l: 0.8, g: 9.81}
coordinates:
  s: {initial: 0.0}
  theta: {initial: 0.0}
inputs:
  F: 0.0
lagrangian:
  kinetic: 0.5*(M + m)*s_dot**2 + m*l*s_dot*theta_dot*cos(theta) + 0.5*m*l**2*theta_dot**2
  potential: m*g*l*cos(theta)
forces:
  s: F
simulate: {duration: 1.0, dt: 0.01}
"""


def test_pendulum_eigenvalues_are_plus_minus_i_sqrt_g_over_l():
    compiled = compile_model("models/pendulum.yaml")
    g, l = (compiled.parameter_defaults[compiled.parameter_names.index(n)] for n in ("g", "l"))
    model = linearize(compiled, x=np.zeros(2))
    eigenvalues = sorted(model.eigenvalues(), key=lambda v: v.imag)
    assert np.allclose(eigenvalues, [-1j * math.sqrt(g / l), 1j * math.sqrt(g / l)], atol=1e-12, rtol=1e-14)
    assert model.state_names == ("theta", "theta_dot")
    assert model.state_units == ("rad", "rad/s")


def test_mass_spring_damper_natural_frequency_and_damping_ratio():
    model = linearize(_compiled(MSD), x=np.zeros(2))
    (mode,) = model.modes()
    assert mode.natural_frequency == pytest.approx(316.227766, rel=1e-8)  # sqrt(k/m)
    assert mode.damping_ratio == pytest.approx(100 / (2 * math.sqrt(1e5)), rel=1e-12)  # c / (2 sqrt(k m)) = 0.158
    assert round(mode.damping_ratio, 3) == 0.158
    assert np.allclose(model.B, [[0.0], [1.0]]) and model.input_names == ("F",)
    assert np.allclose(model.C, [[-1e5, 0.0]]) and np.allclose(model.D, [[0.0]])
    system = model.to_statespace()
    assert system.ninputs == 1 and system.nstates == 2
    assert np.allclose(sorted(np.abs(system.poles())), [math.sqrt(1e5)] * 2)


def test_two_dof_mass_spring_frequencies_from_the_notes():
    """Two masses joined by one spring (notes Example 2): ω = 0 and ω² = K (m1 + m2) / (m1 m2)."""
    compiled = compile_model("models/mass_spring_2dof.yaml")
    values = dict(zip(compiled.parameter_names, compiled.parameter_defaults))
    m1, m2, K = values["m1"], values["m2"], values["K"]
    model = linearize(compiled)
    frequencies = sorted(mode.natural_frequency for mode in model.modes())
    assert frequencies[-1] == pytest.approx(math.sqrt(K * (m1 + m2) / (m1 * m2)), rel=1e-12)
    assert frequencies[0] == pytest.approx(0.0, abs=1e-9)


def test_cart_pole_upright_unstable_eigenvalue_closed_form():
    """Upright (θ = 0 with V = m g l cos θ): λ² = g (M + m) / (M l), the other pair at 0."""
    model = linearize(_compiled(CART_POLE), x=np.zeros(4))
    M, m, l, g = 2.0, 0.5, 0.8, 9.81
    largest = max(model.eigenvalues(), key=lambda v: v.real)
    assert largest.real == pytest.approx(math.sqrt(g * (M + m) / (M * l)), rel=1e-12)
    assert abs(largest.imag) < 1e-12
    assert np.allclose(model.B[:, 0], [0, 0, 1 / M, -1 / (M * l)])


def test_cartesian_pendulum_is_linearised_in_independent_coordinates():
    compiled = compile_model("models/pendulum_cartesian.yaml")
    values = dict(zip(compiled.parameter_names, compiled.parameter_defaults))
    x = np.zeros(len(compiled.state_names))
    x[compiled.state_names.index("y")] = values["l"]  # y is the depth below the pivot: hanging
    model = linearize(compiled, x=x)
    assert model.state_names == ("x", "x_dot") and len(model.reduced_from) == 4
    assert np.allclose(sorted(model.eigenvalues().imag), [-math.sqrt(values["g"] / values["l"]), math.sqrt(values["g"] / values["l"])])


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.stem)
def test_jacobian_agrees_with_a_central_difference_of_the_compiled_rhs(path):
    from mechc.linearize.jacobian_module import jacobian_kernel
    from mechc.linearize.linearisation import extended_parameters

    compiled = compile_model(path)
    kernel = jacobian_kernel(compiled.model)
    rng = np.random.default_rng(7)
    x = np.array(compiled.initial_state) + 0.05 * rng.standard_normal(len(compiled.initial_state))
    p = extended_parameters(compiled, kernel)
    code, value, J = kernel.evaluate(0.3, x, p)
    assert code == 0
    n = len(x)

    def f(y):
        out = np.empty(n)
        assert compiled.kernels.rhs(0.3, y, compiled.parameter_defaults, out) == 0
        return out

    assert np.allclose(value[:n], f(x), rtol=1e-13, atol=1e-13)
    fd = np.empty((n, n))
    for j in range(n):
        h = 1e-5 * max(1.0, abs(x[j]))
        up, down = x.copy(), x.copy()
        up[j] += h
        down[j] -= h
        fd[:, j] = (f(up) - f(down)) / (2 * h)
    scale = max(np.abs(fd).max(), 1.0)
    assert np.abs(J[:n, :n] - fd).max() <= 1e-7 * scale


def test_trim_finds_the_upright_pendulum_and_the_force_that_holds_a_spring():
    compiled = _compiled(MSD.replace("F: 0.0", "F: 0.0").replace("outputs:", "trim:\n  zero: [x_dot]\n  free: [F]\noutputs:"))
    x = np.array([0.01, 0.0])
    result = trim(compiled, x=x)
    assert result.free["F"] == pytest.approx(1e5 * 0.01, rel=1e-10)  # k x
    assert result.largest_residual < 1e-9


def test_trim_frees_a_parameter_and_a_state():
    """A pendulum held by a torque A at θ: m g l sin θ = A, with A or θ the free variable."""
    text = """\
mechc: 1
name: held_pendulum
parameters: {m: 2.0, g: 9.81, l: 0.5, A: 1.0}
coordinates:
  theta: {initial: 0.3}
inputs:
  tau: A
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: -m*g*l*cos(theta)
forces:
  theta: tau
simulate: {duration: 1.0, dt: 0.01}
"""
    compiled = _compiled(text)
    by_parameter = trim(compiled, zero=["theta_dot"], free=["A"])
    assert by_parameter.free["A"] == pytest.approx(2.0 * 9.81 * 0.5 * math.sin(0.3), rel=1e-12)
    by_angle = trim(compiled, zero=["theta_dot"], free=["theta"])
    assert by_angle.free["theta"] == pytest.approx(math.asin(1.0 / (2.0 * 9.81 * 0.5)), rel=1e-12)


def test_trim_refuses_a_non_square_problem_with_its_location():
    text = MSD.replace("outputs:", "trim:\n  zero: [x_dot]\n  free: [F, c]\noutputs:")
    with pytest.raises(ModelError) as raised:
        trim(_compiled(text))
    (d,) = raised.value.diagnostics
    assert "2 free variables for 1 equation;" in d.message and d.span.line == 18


def test_default_trim_of_the_cartesian_pendulum_finds_it_hanging_on_its_rod():
    """No `trim:` section, two constraint rows (the rod f = sqrt(x² + y²) − l, eq. 1.12, and its rate):
    the derivatives of the independent states are zeroed, the dependent ones follow, and the point is the
    hanging bob x = 0, y = l (y downwards) at rest, from the start θ = 0.5 rad."""
    result = trim(load_compiled("models/pendulum_cartesian.yaml"))
    x, y, x_dot, y_dot = result.x
    assert abs(x) < 1e-10 and y == pytest.approx(1.0, abs=1e-12) and abs(x_dot) < 1e-12 and abs(y_dot) < 1e-12
    assert set(result.residual) == {"d(x)/dt", "d(y)/dt", "d(x_dot)/dt", "d(y_dot)/dt", "position:rod", "velocity:rod"}
    assert result.largest_residual <= 1e-10


QUATERNION_VEHICLE = """\
mechc: 1
name: moored_body
parameters: {m: 2.0, k: 3.0, kr: 1.5, c: 4.0}
vehicle:
  mass: m
  inertia: [1.0, 2.0, 2.5]
  initial: {x: 0.3, y: -0.2, z: 0.1, phi: 0.4, theta: -0.2, psi: 0.3, u: 0.1, r: -0.2}
  forces: {X: -k*x - c*u, Y: -k*y - c*v, Z: -k*z - c*w, K: -kr*qx - c*p, M: -kr*qy - c*q, N: -kr*qz - c*r}
simulate: {duration: 1.0, dt: 0.01}
"""


def test_default_trim_of_a_quaternion_vehicle_finds_its_isolated_rest_point():
    """13 states and the unit-norm row: one quaternion component is dependent, the 12 other derivatives
    vanish; springs on the position and on the quaternion's vector part (damped) leave one equilibrium,
    η = 0 with q = ±(1, 0, 0, 0) and ν = 0, which the solve reaches from a displaced, moving start."""
    compiled = _compiled(QUATERNION_VEHICLE)
    result = trim(compiled)
    state = dict(zip(compiled.state_names, result.x))
    assert abs(abs(state["qw"]) - 1.0) < 1e-12
    assert max(abs(v) for name, v in state.items() if name != "qw") < 1e-10
    assert len(result.residual) == len(state) + 1 and result.largest_residual <= 1e-10


def test_default_trim_of_the_heavy_top_is_refused_as_not_isolated():
    """Turning the top about the vertical moves no weight: its equilibria form a family, not a point."""
    with pytest.raises(ModelError) as raised:
        trim(load_compiled("models/heavy_top.yaml"))
    assert "singular" in raised.value.diagnostics[0].message and "square" not in raised.value.diagnostics[0].message


def load_compiled(path: str):
    return compile_model(load_model(path))


def test_jacobian_module_leaves_the_model_module_and_its_key_alone(tmp_path):
    from mechc.codegen.cache import content_hash

    model = load_model("models/damped_pendulum.yaml")
    before = content_hash(model)
    compiled = compile_model(model, cache_dir=tmp_path)
    names = {p.name for p in tmp_path.glob("*.py")}
    linearize(compiled, cache_dir=tmp_path)
    assert content_hash(model) == before
    added = {p.name for p in tmp_path.glob("*.py")} - names
    assert len(added) == 1 and next(iter(added)).endswith("_jacobian.py")


def test_linearize_command_writes_json_and_npz(tmp_path):
    from typer.testing import CliRunner

    from mechc.cli import app

    path = tmp_path / "msd.yaml"
    path.write_text(MSD)
    result = CliRunner().invoke(app, ["linearize", str(path), "--json", str(tmp_path / "l.json"), "--npz", str(tmp_path / "l.npz")])
    assert result.exit_code == 0, result.output
    assert "316.228" in result.output
    data = json.loads((tmp_path / "l.json").read_text())
    assert data["A"] == [[0.0, 1.0], [-1e5, -100.0]] and data["states"][0] == {"name": "x", "unit": "m"}
    assert np.load(tmp_path / "l.npz")["B"].tolist() == [[0.0], [1.0]]
    bad = CliRunner().invoke(app, ["trim", str(path)])  # default: every state free, all derivatives zero
    assert bad.exit_code == 0, bad.output


def test_mode_recording_moves_the_bodies_along_each_mode_shape(tmp_path):
    from mechc.linearize.mode_recording import mode_trajectory, write_mode_recording

    compiled = compile_model("models/double_pendulum_bodies.yaml")
    model = linearize(compiled, x=np.zeros(4))
    trajectory, legend = mode_trajectory(compiled, model, amplitude=0.1)
    assert len(legend) == 2 and "mode 1" in legend[0]
    slow = model.modes()[0]
    first = trajectory.times <= 2 * 2 * math.pi / slow.natural_frequency + 1e-12
    angles = trajectory.states[first][:, :2]
    assert np.abs(angles).max() == pytest.approx(0.1, rel=1e-3)  # the largest position entry is the amplitude
    ratio = angles[np.argmax(np.abs(angles[:, 0])), 1] / angles[np.argmax(np.abs(angles[:, 0])), 0]
    shape = slow.shape[:2] / slow.shape[0]
    assert ratio == pytest.approx(float(np.real(shape[1])), rel=1e-6)  # θ2/θ1 of the in-phase mode
    path = write_mode_recording(compiled, model, tmp_path / "modes.rrd")
    assert path.stat().st_size > 10_000


def test_latex_gives_a_and_b_as_formulas_for_one_coordinate():
    import sympy

    from mechc.linearize.symbolic import latex_of, symbolic_matrices

    model = load_model("models/damped_pendulum.yaml")
    A, B, state, names = symbolic_matrices(model)
    g, l, m, c, theta = sympy.symbols("g l m c theta")
    assert sympy.simplify(A - sympy.Matrix([[0, 1], [-g * sympy.cos(theta) / l, -c / (m * l**2)]])) == sympy.zeros(2, 2)
    assert sympy.simplify(B - sympy.Matrix([0, 1 / (m * l**2)])) == sympy.zeros(2, 1) and names == ["tau"]
    assert "\\cos" in latex_of(model)
    assert latex_of(load_model("models/double_pendulum.yaml")) is None  # two coordinates: numbers at the point instead

"""The state layout x = (q, v, z) of EquationsOfMotion: q̇ = N(q) v with nq ≠ nv, and invariants.

The centre piece builds by hand the equations of a torque-free rigid body with a unit
quaternion attitude q = (w, x, y, z) (nq = 4) and the body angular velocity ω (nv = 3):

    q̇ = ½ Ξ(q) ω                        (q̇ = ½ q ⊗ (0, ω); the notes stop at the Poisson
                                          equation 2.88 and leave quaternions to Stevens and Lewis)
    I ω̇ + S(ω) I ω = 0                   (Euler's equation in the body frame, notes eq. 3.57)

with the unit-norm invariant |q|² − 1 = 0, generates its kernels, and integrates a
symmetric top (I1 = I2 ≠ I3). Its body-frame ω precesses about the symmetry axis at
Ω = (I3 − I1)/I1 ω3 with ω3 constant (eq. 3.57 with I1 = I2), the angular momentum in the
world R(q) I ω is constant, and the projection onto the invariant keeps |q| = 1.
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest
import symengine as se

from mechc.codegen.compiled_model import CompiledModel
from mechc.codegen.generate import module_source
from mechc.codegen.module_loader import load_generated_module
from mechc.derive.equations_of_motion import EnergyBalance, EquationsOfMotion, LinearSolve
from mechc.derive.state_layout import StateLayout, unit_norm
from mechc.pipeline import derive_model, load_model
from mechc.schema.valid_model import SimulationSettings
from mechc.simulate import simulate
from mechc.simulate.integrators import RK4

I1, I3 = 0.5, 1.25  # symmetric top: I1 = I2
OMEGA0 = np.array([0.6, -0.2, 3.0])  # rad/s, body frame
Q0 = np.array([np.cos(0.35), np.sin(0.35) * 0.6, 0.0, np.sin(0.35) * 0.8])  # a unit quaternion
STEP, DURATION = 2e-3, 10.0
COARSE_STEP = 0.05
# RK4 at h = 2e-3 with |ω| ≈ 3 rad/s: global error ~ (h |ω|)^4 t ≈ 1e-9; the bound leaves room.
CLOSED_FORM_ATOL = 1e-7
# The projection leaves |q| − 1 at round-off of a few Gauss–Newton updates.
UNIT_NORM_ATOL = 1e-13


def _xi(w, x, y, z):
    """Ξ(q) of q̇ = ½ Ξ(q) ω: the quaternion product q ⊗ (0, ω) as a 4 × 3 matrix."""
    return ((-x, -y, -z), (w, -z, y), (z, w, -x), (-y, x, w))


def _rotation(q: np.ndarray) -> np.ndarray:
    """R(q) from the body to the world for rows of unit quaternions (w, x, y, z)."""
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)  # fmt: skip


def symmetric_top_equations() -> EquationsOfMotion:
    """The torque-free rigid body with q = (w, x, y, z), v = ω, N(q) = ½ Ξ(q) and |q| = 1, by hand."""
    t = se.Symbol("t")
    q = tuple(se.Symbol(f"q_{c}") for c in "wxyz")
    omega = tuple(se.Symbol(f"omega_{k}") for k in (1, 2, 3))
    inertia = (se.Symbol("I1"), se.Symbol("I2"), se.Symbol("I3"))
    half = se.Rational(1, 2)
    N = tuple(tuple(half * e for e in row) for row in _xi(*q))
    layout = StateLayout(positions=q, velocities=omega, kinematics=N, invariants=(unit_norm("attitude", q, q),))
    momentum = tuple(i * w for i, w in zip(inertia, omega))
    gyroscopic = (omega[1] * momentum[2] - omega[2] * momentum[1], omega[2] * momentum[0] - omega[0] * momentum[2],
                  omega[0] * momentum[1] - omega[1] * momentum[0])  # S(ω) I ω  # fmt: skip
    zero = se.Integer(0)
    mass = tuple(tuple(inertia[i] if i == j else zero for j in range(3)) for i in range(3))
    accelerations = tuple(se.Dummy(f"omega_{k}_dot") for k in (1, 2, 3))
    kinetic = half * sum((i * w * w for i, w in zip(inertia, omega)), zero)
    return EquationsOfMotion(
        formulation="newton_euler",
        name="symmetric_top",
        time=t,
        state=layout.state,
        state_names=tuple(str(s) for s in layout.state),
        coordinate_names=tuple(str(s) for s in q),
        parameters=inertia,
        parameter_names=("I1", "I2", "I3"),
        solve=LinearSolve(accelerations, ("omega_1_dot", "omega_2_dot", "omega_3_dot"), mass,
                          tuple(-g for g in gyroscopic)),  # fmt: skip
        rates=layout.position_rates() + accelerations,
        kinetic=kinetic,
        potential=zero,
        hamiltonian=kinetic,
        energy_balance=EnergyBalance(supplied=zero, explicit_time=zero, gradient=None, time_derivative=zero),
        inputs={},
        outputs={},
        stop_conditions=(),
        mass_matrix=mass,
        layout=layout,
    )


@pytest.fixture(scope="module")
def top(tmp_path_factory):
    eom = symmetric_top_equations()
    source = module_source(eom, "0" * 64)
    name = "mechc_test_symmetric_top_" + hashlib.sha256(source.encode()).hexdigest()[:16]
    module = load_generated_module(source, cache_dir=tmp_path_factory.mktemp("top"), module_name=name)
    defaults = np.array([I1, I1, I3])
    return CompiledModel(
        name="symmetric_top", module=module, state_names=eom.state_names, parameter_names=eom.parameter_names,
        parameter_defaults=defaults, initial_state=np.concatenate([Q0, OMEGA0]), observed_names=tuple(module.OBSERVED_NAMES),
        event_names=(), event_directions=np.zeros(0, dtype=np.int64),
        settings=SimulationSettings(duration=DURATION, dt=0.05, integrator="rk4", step=STEP), units={},
        source_text="", content_hash="0" * 64,
    )  # fmt: skip


def test_the_layout_has_four_positions_three_velocities_and_one_position_invariant(top):
    module = top.module
    assert (module.N_STATE, module.N_POSITION, module.N_VELOCITY) == (7, 4, 3)
    assert (module.N_POSITION_ROW, module.N_VELOCITY_ROW, module.N_CONSTRAINT) == (1, 0, 0)
    assert module.POSITION_ROW_NAMES == ("attitude",)


def test_projection_moves_the_quaternion_onto_the_unit_sphere_and_leaves_omega(top):
    x = np.concatenate([1.3 * Q0, OMEGA0])
    assert top.kernels.project(0.0, x, top.parameter_defaults) == 0
    np.testing.assert_allclose(np.linalg.norm(x[:4]), 1.0, rtol=0, atol=UNIT_NORM_ATOL)
    np.testing.assert_allclose(x[:4], Q0, rtol=0, atol=1e-12)  # Δq ∥ q: the same direction
    np.testing.assert_array_equal(x[4:], OMEGA0)  # no velocity rows: ω is not touched


@pytest.fixture(scope="module")
def runs(top):
    return {projected: simulate(top, integrator=RK4(step=STEP), constraint_projection=projected)
            for projected in (True, False)}  # fmt: skip


def test_body_rates_precess_at_the_closed_form_rate(runs):
    run = runs[True]
    assert run.outcome.ok, run.outcome_detail
    t, omega = run.times, run.states[:, 4:]
    precession = (I3 - I1) / I1 * OMEGA0[2]  # Ω = (I3 − I1)/I1 ω3 (eq. 3.57 with I1 = I2)
    transverse = (OMEGA0[0] + 1j * OMEGA0[1]) * np.exp(1j * precession * t)
    np.testing.assert_allclose(omega[:, 0], transverse.real, rtol=0, atol=CLOSED_FORM_ATOL)
    np.testing.assert_allclose(omega[:, 1], transverse.imag, rtol=0, atol=CLOSED_FORM_ATOL)
    np.testing.assert_allclose(omega[:, 2], OMEGA0[2], rtol=0, atol=CLOSED_FORM_ATOL)
    assert abs(precession * t[-1]) > 4 * np.pi  # several precession periods


def test_attitude_keeps_the_angular_momentum_fixed_in_the_world(runs):
    """L = R(q) I ω is constant: what q̇ = ½ Ξ(q) ω must give for the quaternion to be the attitude."""
    run = runs[True]
    momentum = np.einsum("kij,kj->ki", _rotation(run.states[:, :4]), run.states[:, 4:] * np.array([I1, I1, I3]))
    np.testing.assert_allclose(momentum, np.broadcast_to(momentum[0], momentum.shape), rtol=0, atol=1e-7)


def test_projection_keeps_the_quaternion_unit(top, runs):
    assert np.abs(np.linalg.norm(runs[True].states[:, :4], axis=1) - 1.0).max() <= UNIT_NORM_ATOL
    # At a coarse step (h |ω| ≈ 0.15) RK4 visibly leaves the sphere; the projection brings it back every step.
    coarse = {projected: simulate(top, integrator=RK4(step=COARSE_STEP), dt=COARSE_STEP, constraint_projection=projected)
              for projected in (True, False)}  # fmt: skip
    off = {k: np.abs(np.linalg.norm(run.states[:, :4], axis=1) - 1.0).max() for k, run in coarse.items()}
    assert off[False] > 1e-7 and off[True] <= UNIT_NORM_ATOL, off  # 8.7e-7 measured without projection


def test_energy_is_conserved_and_the_power_residual_is_zero(runs):
    run = runs[True]
    energy = run.column("E")
    np.testing.assert_allclose(energy, energy[0], rtol=1e-8)  # RK4: (h |ω|)^4 ≈ 1e-9
    np.testing.assert_allclose(run.column("power_residual"), 0.0, atol=1e-9)


def test_lagrangian_layouts_have_identity_kinematics_and_constraint_rows():
    from pathlib import Path

    models = Path(__file__).resolve().parent.parent / "models"
    eom = derive_model(load_model(models / "pendulum_cartesian.yaml"))
    layout = eom.layout
    assert layout.kinematics is None and layout.position_rates() == layout.velocities
    assert (layout.nq, layout.nv, layout.others) == (2, 2, ())
    assert [(r.name, r.level) for r in layout.invariants] == [("rod", "position"), ("rod", "velocity")]
    hamiltonian = derive_model(load_model(models / "pendulum_hamiltonian.yaml")).layout
    assert (hamiltonian.nq, hamiltonian.nv, len(hamiltonian.others)) == (1, 0, 1)
    port = derive_model(load_model(models / "mass_spring_2dof_phs.yaml")).layout
    assert (port.nq, port.nv, len(port.others)) == (0, 0, 4)


def test_a_layout_with_more_positions_than_velocities_needs_its_kinematics():
    q, v = se.symbols("a b c d"), se.symbols("u1 u2 u3")
    with pytest.raises(ValueError, match="give N"):
        StateLayout(positions=q, velocities=v)
    with pytest.raises(ValueError, match="4 × 3"):
        StateLayout(positions=q, velocities=v, kinematics=((1, 0, 0),) * 3)


def test_a_vehicle_state_fits_the_layout_and_a_holonomic_row_gets_its_velocity_jacobian():
    """Planar vehicle η = (x, y, ψ), ν = (u, v, r) body velocities, η̇ = J(ψ) ν: the row f = y − c has
    ḟ = ∂f/∂η J ν = sin ψ u + cos ψ v, so its velocity row is ∂f/∂η J = (sin ψ, cos ψ, 0)."""
    x, y, psi, u, v, r, c = se.symbols("x y psi u v r c")
    J = ((se.cos(psi), -se.sin(psi), 0), (se.sin(psi), se.cos(psi), 0), (0, 0, 1))
    layout = StateLayout(positions=(x, y, psi), velocities=(u, v, r), kinematics=J)
    assert layout.position_rates() == (se.cos(psi) * u - se.sin(psi) * v, se.sin(psi) * u + se.cos(psi) * v, r)
    f = y - c
    row = layout.velocity_jacobian([f.diff(s) for s in layout.positions])
    assert [se.expand(e - g) for e, g in zip(row, (se.sin(psi), se.cos(psi), 0))] == [0, 0, 0]

"""``simulate`` end to end on hand-written kernels: how runs end, what they keep, overrides, errors."""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np
import pytest

from mechc.codegen.module_loader import GENERATED_HEADER, load_generated_module
from mechc.codegen.native import ModelKernels
from mechc.errors import SimulationError
from mechc.simulate import RK4, Dopri5, Outcome, integrator_from_name, output_times, simulate

BLOW_UP_TIME_TOL = 1e-6  # x' = x^2 blows up at t = 1; a run at rtol 1e-8 ends within ~1e-9 of it

KERNELS = """
N_STATE = 2
N_PARAM = 3
N_RATES = 2
N_EVENT = 1
N_OBSERVED = 1
KERNELS = ("rhs", "events", "observe")


def rhs(t, x, p, dx):
    # p = [omega, growth, singular_at]: omega^2 for an oscillator in (x0, x1), growth for
    # x0' = x0^2 (blows up), and the mass matrix 'fails' once x0 reaches singular_at (0: never).
    if p[2] > 0.0 and x[0] >= p[2]:
        return 5
    if p[1] != 0.0:
        dx[0] = p[1] * x[0] * x[0]
        dx[1] = 0.0
        return 0
    dx[0] = x[1]
    dx[1] = -p[0] * p[0] * x[0]
    return 0


def events(t, x, p, out):
    out[0] = x[0] + 2.0
    return 0


def observe(t, x, p, rates, out):
    out[0] = 0.5 * x[1] * x[1] + 0.5 * p[0] * p[0] * x[0] * x[0]
    return 0
"""


@dataclass(frozen=True)
class FakeCompiledModel:
    """The attributes of a ``CompiledModel`` that ``simulate`` reads."""

    kernels: ModelKernels
    name: str = "oscillator"
    state_names: tuple[str, ...] = ("q", "q_dot")
    parameter_names: tuple[str, ...] = ("omega", "growth", "singular_at")
    parameter_defaults: dict[str, float] = field(default_factory=lambda: {"omega": 1.0, "growth": 0.0, "singular_at": 0.0})
    initial_state: tuple[float, ...] = (1.0, 0.0)
    observed_names: tuple[str, ...] = ("E",)
    event_names: tuple[str, ...] = ("below_minus_two",)
    event_directions: tuple[int, ...] = (-1,)
    settings: SimpleNamespace = field(
        default_factory=lambda: SimpleNamespace(duration=2.0, dt=0.1, integrator="rk4", step=0.01, rtol=1e-8, atol=1e-10, max_steps=None)
    )
    units: dict[str, str] = field(default_factory=lambda: {"q": "m"})
    source_text: str = "name: oscillator\n"

    @property
    def module(self):
        return self.kernels.module


@pytest.fixture(scope="module")
def model(request):
    cache_dir = request.config.cache.mkdir("mechc-simulate-modules")
    module = load_generated_module(GENERATED_HEADER + KERNELS, cache_dir=cache_dir, module_name="mechc_test_outcomes")
    return FakeCompiledModel(ModelKernels(module))


BOTH = ["rk4", "dopri5"]


def test_finished_run_matches_the_oscillator_and_its_energy(model):
    run = simulate(model, parameters={"omega": 2.0}, integrator="dopri5")
    assert run.outcome is Outcome.finished and run.outcome_time == 2.0
    np.testing.assert_allclose(run.times, np.linspace(0.0, 2.0, 21))
    np.testing.assert_allclose(run.column("q"), np.cos(2.0 * run.times), atol=1e-7)
    np.testing.assert_allclose(run.column("E"), 2.0, rtol=1e-7)  # E = omega^2 / 2 at q = 1
    assert run.parameters["omega"] == 2.0 and isinstance(run.integrator, Dopri5)
    assert run.units == {"q": "m"} and run.source_text == "name: oscillator\n" and run.mechc_version


def test_parameter_override_changes_the_result_without_recompiling(model):
    from mechc.simulate.driver_module import compiled_versions

    simulate(model)  # compile (or load) once
    signatures = compiled_versions()
    slow, fast = simulate(model, parameters={"omega": 1.0}), simulate(model, parameters={"omega": 3.0})
    np.testing.assert_allclose(slow.column("q"), np.cos(slow.times), atol=1e-8)
    np.testing.assert_allclose(fast.column("q"), np.cos(3.0 * fast.times), atol=1e-6)
    assert compiled_versions() == signatures
    assert model.kernels.compile_seconds.keys() == {"rhs", "events", "observe"}  # each compiled once


@pytest.mark.parametrize("name", BOTH)
def test_finite_time_blow_up_keeps_rows_and_ends_on_a_finite_state(model, name):
    run = simulate(model, parameters={"growth": 1.0}, integrator=name, initial_state={"q": 1.0}, duration=3.0)
    assert run.outcome in (Outcome.non_finite_state, Outcome.step_size_underflow)
    assert np.all(np.isfinite(run.states))
    np.testing.assert_allclose(run.times[:10], np.arange(10) * 0.1)
    np.testing.assert_allclose(run.column("q")[:10], 1.0 / (1.0 - run.times[:10]), rtol=1e-5)
    assert run.times[-1] == run.outcome_time and run.column("q")[-1] > 1e10
    # The numerical solution lags the exact one by about the tolerance, RK4's by a step or two.
    slack = BLOW_UP_TIME_TOL if name == "dopri5" else 3 * model.settings.step
    assert abs(run.outcome_time - 1.0) < slack


def test_non_finite_state_names_the_variable(model):
    run = simulate(model, parameters={"growth": 1.0}, integrator=RK4(step=0.05), duration=3.0)
    assert run.outcome is Outcome.non_finite_state
    assert run.outcome_detail == "variable `q` became NaN, infinite or beyond ±1e150"


@pytest.mark.parametrize("name", BOTH)
def test_singular_mass_matrix_keeps_the_rows_before_it(model, name):
    run = simulate(model, parameters={"singular_at": 0.5}, initial_state=[0.0, 1.0], integrator=name)
    singular_time = math.asin(0.5)  # q = sin t reaches 0.5
    assert run.outcome is Outcome.singular_mass_matrix
    kept = run.times[:-1]
    np.testing.assert_allclose(kept, np.arange(len(kept)) * 0.1, atol=1e-12)
    assert kept[-1] == pytest.approx(0.5) and run.column("q")[-1] < 0.5
    np.testing.assert_allclose(run.column("q"), np.sin(run.times), atol=1e-7)
    if name == "dopri5":  # rejected trials close in on the singular configuration
        assert run.column("q")[-1] == pytest.approx(0.5, abs=1e-12)
        assert run.outcome_time == pytest.approx(singular_time, abs=1e-9)


def test_max_steps_keeps_the_rows_up_to_there(model):
    run = simulate(model, max_steps=55)
    assert run.outcome is Outcome.max_steps_reached and run.steps == 55
    np.testing.assert_allclose(run.times, [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55], atol=1e-12)
    assert "max_steps=55" in run.outcome_detail and "raise --max-steps" in run.message
    assert "larger --step" in run.message and "adaptive" not in run.message


def test_max_steps_under_dopri5_does_not_suggest_an_adaptive_integrator(model):
    run = simulate(model, max_steps=5, integrator="dopri5")
    assert run.outcome is Outcome.max_steps_reached
    assert "raise --max-steps" in run.message and "--rtol/--atol" in run.message
    assert "use an adaptive integrator" not in run.message


@pytest.mark.parametrize("name", BOTH)
def test_stop_condition_outcome_names_the_condition(model, name):
    run = simulate(model, initial_state={"q": 3.0}, integrator=name, duration=3.0)  # q = 3 cos t falls through -2
    crossing = math.acos(-2.0 / 3.0)
    assert run.outcome is Outcome.stop_condition
    assert run.outcome_detail == "stop condition `below_minus_two`"
    assert run.outcome_time == pytest.approx(crossing, abs=1e-8) and run.times[-1] == run.outcome_time
    assert run.column("q")[-1] == pytest.approx(-2.0, abs=1e-8)


def test_output_times_end_exactly_at_the_duration():
    np.testing.assert_array_equal(output_times(1.0, 0.1), np.linspace(0.0, 1.0, 11))
    np.testing.assert_allclose(output_times(1.0, 0.3), [0.0, 0.3, 0.6, 0.9, 1.0])
    np.testing.assert_array_equal(output_times(0.5, 2.0), [0.0, 0.5])


def test_unknown_parameter_is_refused_with_a_suggestion(model):
    with pytest.raises(SimulationError, match=r"unknown parameter `omga`; did you mean `omega`\?"):
        simulate(model, parameters={"omga": 2.0})


@pytest.mark.parametrize("value", [math.nan, math.inf, "fast"])
def test_non_finite_parameter_is_refused(model, value):
    with pytest.raises(SimulationError, match="parameter `omega` must be a finite number"):
        simulate(model, parameters={"omega": value})


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: RK4(step=-0.1), r"RK4\(step=...\) must be a positive finite number or None; got step=-0.1"),
        (lambda: Dopri5(rtol=math.nan), r"got rtol=nan. Use e.g. Dopri5\(rtol=1e-8\)"),
        (lambda: Dopri5(min_factor=2.0), r"min_factor=...\) must be in \(0, 1\]"),
        (lambda: integrator_from_name("dopri"), r"unknown integrator `dopri`.*Did you mean `dopri5`\?"),
        (lambda: integrator_from_name("rk4", rtol=1e-6), r"integrator `rk4` takes the settings step; got rtol"),
    ],
)
def test_integrator_settings_are_checked_at_construction(make, message):
    with pytest.raises(SimulationError, match=message):
        make()


def test_integrator_names_become_objects_with_their_settings():
    assert integrator_from_name("rk4", step=0.01) == RK4(step=0.01)
    assert integrator_from_name("DOPRI5", rtol=1e-6, atol=None) == Dopri5(rtol=1e-6)


def test_importing_mechc_simulate_does_not_import_numba():
    code = "import sys, mechc.simulate; from mechc.simulate import simulate; print('numba' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"


def test_a_run_beyond_max_memory_is_refused_before_it_runs(model):
    with pytest.raises(SimulationError, match=r"would store 200,002 rows .* more than the memory budget of 977 KiB"):
        simulate(model, dt=1e-5, duration=2.0, max_memory=1e6)


def test_observed_quantities_of_a_long_run_are_computed_in_chunks_alike(model):
    run = simulate(model, dt=2e-5, duration=2.0, integrator="dopri5")  # 100001 rows: several observe chunks
    assert len(run.times) == 100001
    np.testing.assert_allclose(run.column("E"), 0.5, rtol=1e-7)  # E = omega^2 q0^2 / 2 throughout

"""Integrators against closed forms: convergence order, tolerance, dense output, stop conditions, caching."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from mechc.codegen.module_loader import GENERATED_HEADER, load_generated_module
from mechc.codegen.native import ModelKernels
from mechc.simulate import RK4, Dopri5
from mechc.simulate.integrators import AbstractIntegrator

OMEGA = 1.3  # not 1, so that a mix-up of omega and omega**2 shows
G = 9.81
ORDER_SLACK_RK4 = 0.2  # fitted slopes wobble by ~0.1 before round-off sets in
ORDER_SLACK_DOPRI5 = 0.3
TOLERANCE_FACTOR = 10.0  # DOPRI5's global error is a few times rtol on a short run
EVENT_TIME_TOL = 1e-10  # both methods are exact for a quadratic; bisection to ~1e-13

# Hand-written kernels in the calling convention of mechc.codegen.kernel_abi (plain functions of t and pointers).
OSCILLATOR = """
N_STATE = 2
N_PARAM = 1
N_RATES = 2
N_EVENT = 0
N_OBSERVED = 1
KERNELS = ("rhs", "observe")


def rhs(t, x, p, dx):
    dx[0] = x[1]
    dx[1] = -p[0] * p[0] * x[0]
    return 0


def observe(t, x, p, rates, out):
    out[0] = 0.5 * x[1] * x[1] + 0.5 * p[0] * p[0] * x[0] * x[0]
    return 0
"""

FALLING_BODY = """
N_STATE = 2
N_PARAM = 1
N_RATES = 2
N_EVENT = 1
N_OBSERVED = 1
KERNELS = ("rhs", "observe", "events")


def rhs(t, x, p, dx):
    dx[0] = x[1]
    dx[1] = -p[0]
    return 0


def events(t, x, p, out):
    out[0] = x[0]
    return 0


def observe(t, x, p, rates, out):
    out[0] = rates[1]
    return 0
"""


def build(kernels: str, cache_dir, module_name: str) -> ModelKernels:
    return ModelKernels(load_generated_module(GENERATED_HEADER + kernels, cache_dir=cache_dir, module_name=module_name))


@pytest.fixture(scope="module")
def cache_dir(request):
    # Persistent between runs (pytest's cache folder): numba's on-disk cache makes reruns fast.
    return request.config.cache.mkdir("mechc-integrator-modules")


@pytest.fixture(scope="module")
def oscillator(cache_dir):
    return build(OSCILLATOR, cache_dir, "mechc_test_oscillator")


@pytest.fixture(scope="module")
def falling_body(cache_dir):
    return build(FALLING_BODY, cache_dir, "mechc_test_falling_body")


def final_error(module, integrator: AbstractIntegrator, t_end: float = 10.0) -> float:
    result = integrator.run(module, np.array([1.0, 0.0]), np.array([OMEGA]), np.array([0.0, t_end]), 10**7, np.zeros(0))
    assert result.status == 0 and result.times[-1] == t_end
    return abs(result.states[-1, 0] - math.cos(OMEGA * t_end))


def observed_order(errors: list[float], steps: list[float]) -> float:
    slope, _ = np.polyfit(np.log(steps), np.log(errors), 1)
    return float(slope)


def test_rk4_converges_with_order_4(oscillator):
    steps = [10.0 / n for n in (200, 283, 400, 566, 800)]  # omega h <= 0.065: asymptotic
    errors = [final_error(oscillator, RK4(step=h)) for h in steps]
    assert observed_order(errors, steps) == pytest.approx(4.0, abs=ORDER_SLACK_RK4)


def test_dopri5_with_fixed_steps_converges_with_order_5(oscillator):
    steps = [10.0 / n for n in (25, 35, 50, 71, 100)]
    # A tolerance no step can fail and factors pinned to 1 keep every step at first_step.
    fixed = [Dopri5(rtol=1e3, atol=1e3, first_step=h, min_factor=1.0, max_factor=1.0) for h in steps]
    errors = [final_error(oscillator, integrator) for integrator in fixed]
    assert observed_order(errors, steps) == pytest.approx(5.0, abs=ORDER_SLACK_DOPRI5)


def test_dopri5_meets_its_tolerance_and_error_shrinks_with_it(oscillator):
    errors = [final_error(oscillator, Dopri5(rtol=rtol, atol=rtol)) for rtol in (1e-6, 1e-8, 1e-10)]
    for rtol, error in zip((1e-6, 1e-8, 1e-10), errors):
        assert error < TOLERANCE_FACTOR * rtol  # |x| <= 1 here
    assert errors[0] > errors[1] > errors[2]


def test_dopri5_dense_output_between_steps_matches_exact_solution(oscillator):
    t_out = np.linspace(0.0, 10.0, 1001)
    rtol = 1e-8
    result = Dopri5(rtol=rtol, atol=rtol).run(oscillator, np.array([1.0, 0.0]), np.array([OMEGA]), t_out, 10**6, np.zeros(0))
    assert result.status == 0
    assert result.steps < len(t_out) / 4  # most rows come from the dense output, not from step ends
    np.testing.assert_array_equal(result.times, t_out)
    exact = np.column_stack([np.cos(OMEGA * t_out), -OMEGA * np.sin(OMEGA * t_out)])
    assert np.abs(result.states - exact).max() < TOLERANCE_FACTOR * rtol * OMEGA


def test_rk4_lands_exactly_on_output_times_with_a_step_that_does_not_divide_dt(oscillator):
    t_out = np.linspace(0.0, 1.0, 11)
    result = RK4(step=0.03).run(oscillator, np.array([1.0, 0.0]), np.array([OMEGA]), t_out, 10**6, np.zeros(0))
    np.testing.assert_array_equal(result.times, t_out)
    np.testing.assert_allclose(result.states[:, 0], np.cos(OMEGA * t_out), atol=1e-6)


INTEGRATORS = [RK4(step=0.01), Dopri5()]


def run_falling(module, integrator, height, velocity, directions, t_end=2.0):
    t_out = np.linspace(0.0, t_end, 201)
    return integrator.run(module, np.array([height, velocity]), np.array([G]), t_out, 10**6, np.array(directions))


@pytest.mark.parametrize("integrator", INTEGRATORS, ids=lambda i: i.name)
def test_stop_condition_is_located_at_the_impact_time(falling_body, integrator):
    height = 2.0
    result = run_falling(falling_body, integrator, height, 0.0, [-1])
    impact = math.sqrt(2.0 * height / G)
    assert result.status == 1 and result.event_index == 0
    assert abs(result.t_stop - impact) < EVENT_TIME_TOL
    assert result.times[-1] == result.t_stop
    assert abs(result.states[-1, 0]) < 1e-9
    assert result.states[-1, 1] == pytest.approx(-G * impact, rel=1e-9)
    assert np.all(result.times[:-1] < impact) and np.all(np.diff(result.times) > 0)


@pytest.mark.parametrize("integrator", INTEGRATORS, ids=lambda i: i.name)
def test_rising_only_stop_condition_ignores_a_falling_crossing(falling_body, integrator):
    result = run_falling(falling_body, integrator, 2.0, 0.0, [+1])
    assert result.status == 0 and result.times[-1] == 2.0
    assert result.states[-1, 0] == pytest.approx(2.0 - G * 2.0**2 / 2, rel=1e-9)


@pytest.mark.parametrize("integrator", INTEGRATORS, ids=lambda i: i.name)
def test_zero_at_the_start_does_not_fire_but_the_return_does(falling_body, integrator):
    velocity = 3.0
    result = run_falling(falling_body, integrator, 0.0, velocity, [0])
    assert result.status == 1
    assert abs(result.t_stop - 2.0 * velocity / G) < EVENT_TIME_TOL


CACHE_PROBE = """
import json, sys
import numpy as np
from pathlib import Path
from mechc.codegen.module_loader import import_module_file
from mechc.codegen.native import ModelKernels
from mechc.simulate import RK4
from mechc.simulate.driver_module import entry_point

kernels = ModelKernels(import_module_file(Path(sys.argv[1]), sys.argv[2]))
RK4(step=0.1).run(kernels, np.array([1.0, 0.0]), np.array([1.0]), np.array([0.0, 1.0]), 100, np.zeros(0), observe=True)
driver = entry_point("rk4_driver_c")
print(json.dumps({"driver": [int(driver.from_cache), int(not driver.from_cache)],
                  "rhs_from_cache": kernels.machine("rhs").cache_hits, "numba": "numba" in sys.modules}))
"""


def test_drivers_compile_once_for_every_model_and_process(tmp_path):
    """The second process loads the driver and the kernels from mechc's object cache, without numba; a
    different model in a third process still pays no driver compile (the driver lives in MECHC_CACHE_DIR)."""
    from mechc.codegen.module_loader import write_module

    env = {**os.environ, "MECHC_CACHE_DIR": str(tmp_path / "cache")}
    paths = {name: write_module(GENERATED_HEADER + text, cache_dir=tmp_path / "models", module_name=name)
             for name, text in (("mechc_test_probe_oscillator", OSCILLATOR), ("mechc_test_probe_falling", FALLING_BODY))}

    def probe(name: str) -> dict:
        done = subprocess.run([sys.executable, "-c", textwrap.dedent(CACHE_PROBE), str(paths[name]), name], env=env,
                              capture_output=True, text=True, check=True)  # fmt: skip
        return json.loads(done.stdout.strip().splitlines()[-1])

    first = probe("mechc_test_probe_oscillator")
    assert first["driver"] == [0, 1] and first["rhs_from_cache"] == 0  # compiles the driver and the kernels
    again = probe("mechc_test_probe_oscillator")
    assert again["driver"] == [1, 0] and again["rhs_from_cache"] == 1  # loads both
    assert first["numba"] and not again["numba"]
    other = probe("mechc_test_probe_falling")
    assert other["driver"] == [1, 0] and other["rhs_from_cache"] == 0  # a new model: its kernels only

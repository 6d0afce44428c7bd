"""The cache of generated modules: a warm start derives and compiles nothing.

Each test runs fresh Python processes on a private cache directory, as a user's
second ``mechc simulate`` would.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

from .conftest import MODELS

PROBE = r"""
import json, sys, numpy as np
from mechc.pipeline import compile_model
compiled = compile_model(sys.argv[1])
overrides = json.loads(sys.argv[2])
run = compiled.simulate(integrator="rk4", duration=0.5, parameters=overrides)
from mechc.simulate.driver_module import entry_point
driver = entry_point("rk4_driver_c")  # the driver's machine code: from mechc's object cache, or compiled now
print(json.dumps({
    "derived": compiled.equations is not None,
    "module": compiled.module.__file__,
    "cache_hits": int(driver.from_cache),
    "cache_misses": int(not driver.from_cache),
    "rhs_from_cache": compiled.kernels.machine("rhs").cache_hits,
    "numba": "numba" in sys.modules,
    "theta_end": float(run.column(run.state_names[0])[-1]),
    "rows_sha256": __import__("hashlib").sha256(run.times.tobytes() + run.states.tobytes() + run.observed.tobytes()).hexdigest(),
}))
"""


def _probe(cache_dir, model, overrides=None):
    env = {**os.environ, "MECHC_CACHE_DIR": str(cache_dir)}
    done = subprocess.run(
        [sys.executable, "-c", PROBE, str(model), json.dumps(overrides or {})],
        env=env, capture_output=True, text=True, check=True,
    )
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_second_process_reuses_module_and_machine_code(tmp_path):
    model = MODELS / "pendulum.yaml"
    cold = _probe(tmp_path, model)
    warm = _probe(tmp_path, model)
    assert cold["derived"] and cold["cache_misses"] == 1 and cold["rhs_from_cache"] == 0
    assert not warm["derived"], "a warm start must not derive the equations again"
    assert warm["module"] == cold["module"]
    assert warm["cache_hits"] == 1 and warm["cache_misses"] == 0 and warm["rhs_from_cache"] == 1
    assert cold["numba"] and not warm["numba"], "a warm run loads its machine code without numba"
    # numba's machine code (cold: compiled in this process) and the same object code loaded without numba
    # (warm) give the same times, states and observed quantities, bit for bit
    assert warm["rows_sha256"] == cold["rows_sha256"]
    assert warm["theta_end"] == cold["theta_end"]


def test_parameter_override_does_not_recompile(tmp_path):
    model = MODELS / "pendulum.yaml"
    first = _probe(tmp_path, model)
    longer = _probe(tmp_path, model, {"l": 4.0})
    assert not longer["derived"] and longer["cache_misses"] == 0 and longer["rhs_from_cache"] == 1
    assert longer["module"] == first["module"]
    assert longer["theta_end"] != first["theta_end"]  # the override reached the kernel
    assert len(list(tmp_path.glob("mechc_pendulum_*.py"))) == 1


def test_changed_expression_gets_a_new_module(tmp_path):
    model = MODELS / "pendulum.yaml"
    changed = tmp_path / "pendulum_changed.yaml"
    changed.write_text(model.read_text().replace("potential: m*g*l*(1 - cos(theta))", "potential: 2*m*g*l*(1 - cos(theta))"))
    first = _probe(tmp_path / "cache", model)
    second = _probe(tmp_path / "cache", changed)
    assert second["derived"] and second["module"] != first["module"]
    assert second["theta_end"] != first["theta_end"]
    # A new model's first run pays for its own kernels only: the integrator driver comes from the cache.
    assert second["cache_hits"] == 1 and second["cache_misses"] == 0 and second["rhs_from_cache"] == 0


def test_changed_initial_condition_reuses_the_module(tmp_path):
    model = MODELS / "pendulum.yaml"
    moved = tmp_path / "pendulum_moved.yaml"
    moved.write_text(model.read_text().replace("initial: 0.5", "initial: 0.7"))
    _probe(tmp_path / "cache", model)
    warm = _probe(tmp_path / "cache", moved)
    assert not warm["derived"] and warm["cache_misses"] == 0


WARNED = """mechc: 1
name: energy_with_a_maximum
parameters: {k: 1.0}
coordinates:
  x: {initial: 0.1}
hamiltonian:
  momenta: {x: 0.0}
  H: -(p_x**2/2 + k*x**2/2)
simulate: {duration: 0.1, dt: 0.05, integrator: rk4}
"""


def test_warnings_of_a_warm_start_point_into_the_current_file(tmp_path):
    """The key leaves out comments and the file name, but the warnings kept in the module name both."""
    from mechc.pipeline import compile_model

    cache = tmp_path / "cache"
    first, moved, other = tmp_path / "a.yaml", tmp_path / "b.yaml", tmp_path / "c.yaml"
    first.write_text(WARNED)
    moved.write_text("# two lines of comments\n#\n" + WARNED)
    other.write_text(WARNED)
    (warning,) = compile_model(first, cache_dir=cache).warnings
    assert f"{first}:8:" in warning and "negative definite" in warning
    (warning,) = compile_model(moved, cache_dir=cache).warnings
    assert f"{moved}:10:" in warning
    (warning,) = compile_model(other, cache_dir=cache).warnings
    assert f"{other}:8:" in warning
    assert len(list(cache.glob("mechc_*.py"))) == 1, "the same key: one module, rebuilt for its warnings"

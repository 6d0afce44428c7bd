"""A warm ``mechc simulate`` (module and kernels cached) imports nothing symbolic, and no numba.

On a cache hit nothing is derived, so symengine, sympy and the symbolic stages (``mechc.system``,
``mechc.derive``, the symbolic ``mechc.kinematics``) are not needed: not for the initial state, the checks at
the initial state, the run, or writing a CSV with the bodies' pose columns. Importing them cost
about 0.1 s of every warm start (symengine alone 30-60 ms).
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from .conftest import MODELS, ROOT

# mechc.kinematics is loaded lazily: its numeric submodules (quaternion, gimbal_lock) are light.
SYMBOLIC = ("symengine", "sympy", "mechc.system", "mechc.derive", "mechc.kinematics.tree", "mechc.kinematics.inertia",
            "mechc.kinematics.rotation", "mechc.kinematics.rigid_body_energy", "mechc.kinematics.euler_rates",
            "mechc.codegen.kernels", "mechc.codegen.kernel_writer", "mechc.codegen.rhs_kernel",
            "mechc.codegen.observe_kernel")  # fmt: skip
COMPILERS = ("numba", "scipy")


def _warm_modules(argv: list[str], wanted: tuple[str, ...], *, warm_up: list[str] | None = None):
    """Run ``mechc argv`` once to fill the cache (or ``warm_up``), then again in a fresh interpreter:
    (its standard output, its standard error, which of the modules ``wanted`` it imported)."""
    command = [sys.executable, "-m", "mechc", *(warm_up or argv)]
    first = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    assert first.returncode == 0, first.stdout[-2000:] + first.stderr[-2000:]
    code = (
        "import sys\n"
        "from mechc.cli import app\n"
        f"try:\n    app({argv!r})\nexcept SystemExit as done:\n    assert not done.code, done.code\n"
        f"print('LOADED', [m for m in {wanted!r} if m in sys.modules])\n"  # a package's submodule imports the package
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    return done.stdout, done.stderr


def _simulate_argv(name: str, tmp_path) -> list[str]:
    return ["simulate", str(MODELS / f"{name}.yaml"), "--duration", "0.05", "--no-rrd", "--csv",
            str(tmp_path / "run.csv"), "-q"]  # fmt: skip


@pytest.mark.parametrize("name", ["double_pendulum_bodies", "pendulum", "planar_manipulator",
                                  "free_rigid_body", "free_rigid_body_quaternion", "heavy_top"])  # fmt: skip
def test_a_warm_simulate_imports_no_symbolic_stage(name, tmp_path):
    """Free joints too: the start check at the Euler-angle singularity and a quaternion attitude's initial
    state read numbers (``kinematics/gimbal_lock.py``, ``kinematics/quaternion.py``), not symengine."""
    output, _ = _warm_modules(_simulate_argv(name, tmp_path), SYMBOLIC)
    assert "LOADED []" in output
    assert (tmp_path / "run.csv").stat().st_size > 0


@pytest.mark.parametrize("name", ["double_pendulum_bodies", "pendulum", "planar_manipulator"])
def test_a_warm_simulate_imports_neither_numba_nor_scipy(name, tmp_path):
    """The kernels' and the driver's machine code load from mechc's object cache with llvmlite alone
    (``codegen/native_loader.py``): importing numba (and scipy, which numba imports) cost 0.4-0.6 s."""
    output, errors = _warm_modules(_simulate_argv(name, tmp_path), COMPILERS)
    assert "LOADED []" in output, output
    assert "warning" not in errors
    assert (tmp_path / "run.csv").stat().st_size > 0


def test_a_warm_check_of_every_shipped_model_imports_neither_numba_nor_scipy():
    """Every shipped model, constrained ones too: ``project`` is a numba cfunc whose object code mechc keeps
    (``codegen/kept_cfunc.py``), so a warm ``mechc check models/`` (one process: ``-j 1``) loads every kernel
    and driver with llvmlite alone, and passes every check."""
    argv = ["check", str(MODELS), "-j", "1"]
    output, errors = _warm_modules(argv, COMPILERS + SYMBOLIC + ("pyarrow.dataset",),
                                   warm_up=["check", str(MODELS), "-j", "2"])  # fmt: skip
    assert "LOADED []" in output, output[-2000:]  # nor symengine, nor pyarrow.dataset (55 ms, not needed to read a file)
    assert " 0 failed" in output and "warning" not in errors


def test_a_warm_simulate_does_not_assemble_the_driver_module(tmp_path):
    """The kept driver entries are found by a key of mechc's own digest (``native_driver``): a warm run reads
    no integrator's source (``inspect.getsource`` of every step and helper) to build the driver module's text."""
    argv = _simulate_argv("pendulum", tmp_path)
    _warm_modules(argv, ())
    code = (
        "import inspect, sys\n"
        "from mechc.cli import app\n"
        "from mechc.simulate import driver_module\n"
        f"try:\n    app({argv!r})\nexcept SystemExit as done:\n    assert not done.code, done.code\n"
        "print('BUILT', driver_module.driver_module_source.cache_info().currsize)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert "BUILT 0" in done.stdout, done.stdout + done.stderr

"""A warm ``mechc simulate`` (module and kernels cached) imports nothing symbolic, and no numba.

On a cache hit nothing is derived, so symengine, sympy and the symbolic stages (``mechc.system``,
``mechc.derive``, ``mechc.kinematics``) are not needed: not for the initial state, the checks at
the initial state, the run, or writing a CSV with the bodies' pose columns. Importing them cost
about 0.1 s of every warm start (symengine alone 30-60 ms).
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from .conftest import MODELS, ROOT

SYMBOLIC = ("symengine", "sympy", "mechc.system", "mechc.derive", "mechc.kinematics", "mechc.codegen.kernels")


@pytest.mark.parametrize("name", ["double_pendulum_bodies", "pendulum", "planar_manipulator"])
def test_a_warm_simulate_imports_no_symbolic_stage(name, tmp_path):
    argv = ["simulate", str(MODELS / f"{name}.yaml"), "--duration", "0.05", "--no-rrd", "--csv",
            str(tmp_path / "run.csv"), "-q"]  # fmt: skip
    subprocess.run([sys.executable, "-m", "mechc", *argv], check=True, cwd=ROOT, capture_output=True)  # warms the cache
    code = (
        "import sys\n"
        "from mechc.cli import app\n"
        f"try:\n    app({argv!r})\nexcept SystemExit as done:\n    assert not done.code, done.code\n"
        f"print('SYMBOLIC', [m for m in {SYMBOLIC!r} if m in sys.modules])\n"
    )
    output = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    assert "SYMBOLIC []" in output
    assert (tmp_path / "run.csv").stat().st_size > 0


COMPILERS = ("numba", "scipy")


@pytest.mark.parametrize("name", ["double_pendulum_bodies", "pendulum", "planar_manipulator"])
def test_a_warm_simulate_imports_neither_numba_nor_scipy(name, tmp_path):
    """The kernels' and the driver's machine code load from mechc's object cache with llvmlite alone
    (``codegen/native_loader.py``): importing numba (and scipy, which numba imports) cost 0.4-0.6 s."""
    argv = ["simulate", str(MODELS / f"{name}.yaml"), "--duration", "0.05", "--no-rrd", "--csv",
            str(tmp_path / "run.csv"), "-q"]  # fmt: skip
    subprocess.run([sys.executable, "-m", "mechc", *argv], check=True, cwd=ROOT, capture_output=True)  # warms the cache
    code = (
        "import sys\n"
        "from mechc.cli import app\n"
        f"try:\n    app({argv!r})\nexcept SystemExit as done:\n    assert not done.code, done.code\n"
        f"print('LOADED', sorted({{m.partition('.')[0] for m in sys.modules}} & set({COMPILERS!r})))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert "LOADED []" in done.stdout, done.stdout
    assert "warning" not in done.stderr
    assert (tmp_path / "run.csv").stat().st_size > 0


def test_a_warm_check_of_every_shipped_model_imports_neither_numba_nor_scipy():
    """Every shipped model, constrained ones too: ``project`` is a numba cfunc whose object code mechc keeps
    (``codegen/kept_cfunc.py``), so a warm ``mechc check models/`` (one process: ``-j 1``) loads every kernel
    and driver with llvmlite alone, and passes every check."""
    warm_up = subprocess.run([sys.executable, "-m", "mechc", "check", str(MODELS), "-j", "2"], cwd=ROOT,
                             capture_output=True, text=True)  # fmt: skip
    assert warm_up.returncode == 0, warm_up.stdout[-2000:] + warm_up.stderr[-2000:]
    code = (
        "import sys\n"
        "from mechc.cli import app\n"
        f"try:\n    app(['check', {str(MODELS)!r}, '-j', '1'])\nexcept SystemExit as done:\n    assert not done.code, done.code\n"
        f"print('LOADED', sorted({{m.partition('.')[0] for m in sys.modules}} & set({COMPILERS!r})))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert "LOADED []" in done.stdout, done.stdout[-2000:]
    assert " 0 failed" in done.stdout and "warning" not in done.stderr

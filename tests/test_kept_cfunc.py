"""Kernels numba compiles as cfuncs (``project``) keep their object code in mechc's cache (codegen/kept_cfunc.py).

A warm process loads it with llvmlite alone (no numba), and the projection it computes is
the cold process's bit for bit (the same machine code); a damaged, edited or foreign file is
refused with a warning and compiled again. The kernel allocates nothing (its scratch arrays
are on the stack, ``codegen/stack_array.py``), so no numba runtime is needed to run it.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from .conftest import ROOT
from .constrained_particles import four_rods

PROJECT_SCRIPT = r"""
import json, sys
import numpy as np
from mechc.pipeline import compile_model
compiled = compile_model(sys.argv[1])
kernels = compiled.kernels
x = np.array(compiled.initial_state, dtype=float)
x += np.linspace(0.01, 0.03, x.size)  # off the constraints, positions and velocities
code = kernels.project(0.0, x, np.asarray(compiled.parameter_defaults, dtype=float))
machine = kernels.machine("project")
print(json.dumps({"hits": machine.cache_hits, "code": code, "x": [v.hex() for v in x], "file": compiled.module.__file__,
                  "numba": "numba" in sys.modules, "straight": kernels.is_straight_line("project")}))
"""


def _run(model: Path, cache: Path):
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    done = subprocess.run([sys.executable, "-c", PROJECT_SCRIPT, str(model)], capture_output=True, text=True,
                          env=env, timeout=900)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1]), done.stderr


def test_project_object_code_is_kept_loaded_without_numba_and_rebuilt_when_damaged(tmp_path):
    model, cache = four_rods(tmp_path), tmp_path / "cache"  # four rows of each kind: the loops, a cfunc
    cold, _ = _run(model, cache)
    assert not cold["straight"] and cold["hits"] == 0 and cold["code"] == 0
    entry = Path(cold["file"]).with_suffix(".project.native")
    assert entry.is_file() and oct(entry.stat().st_mode & 0o777) == "0o600"
    from mechc.codegen.kept_cfunc import allocates

    header, _, payload = entry.read_bytes().partition(b"\n")
    assert not allocates(payload[: int(header.split()[4])])
    warm, stderr = _run(model, cache)
    assert warm["hits"] == 1 and not warm["numba"] and "warning" not in stderr
    assert warm["x"] == cold["x"]  # the same machine code: bit for bit
    original = entry.read_bytes()
    damaged = {
        "truncated": original[: len(original) // 2],
        "edited": original[:-10] + bytes(b ^ 0xFF for b in original[-10:]),
        "foreign": header.replace(header.split()[2], b"0" * 64) + b"\n" + payload,
    }
    for kind, data in damaged.items():
        entry.write_bytes(data)
        again, stderr = _run(model, cache)
        assert f"compiling the kernel again: its cached machine code {entry} cannot be used" in stderr, kind
        assert again["hits"] == 0 and again["numba"] and again["x"] == cold["x"], kind
        assert entry.read_bytes().partition(b"\n")[0].split()[2] == header.split()[2], kind
    rebuilt, stderr = _run(model, cache)
    assert rebuilt["hits"] == 1 and not rebuilt["numba"] and rebuilt["x"] == cold["x"] and "warning" not in stderr


def test_machine_code_that_allocates_is_recognised():
    """``np.empty`` in a cfunc calls numba's allocator: such object code is never kept (it needs numba's runtime)."""
    from numba import cfunc, types

    from mechc.codegen.kept_cfunc import allocates
    from mechc.codegen.stack_array import stack_matrix, stack_vector

    def heap(x):
        a = np.empty(3)
        a[0] = x
        return a[0]

    def stack(x):
        a = stack_vector(3)
        m = stack_matrix(2, 3)
        a[0] = x
        m[1, 2] = a[0] * 2.0
        return m[1, 2] + m.shape[1]

    objects = {}
    for function in (heap, stack):
        compiled = cfunc(types.float64(types.float64))(function)
        objects[function.__name__] = compiled._library.serialize_using_object_code()[2][0]
        assert compiled.ctypes(1.5) == {"heap": 1.5, "stack": 6.0}[function.__name__]
    assert allocates(objects["heap"]) and not allocates(objects["stack"])

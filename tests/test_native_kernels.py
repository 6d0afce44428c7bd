"""Kernels compiled from LLVM IR (codegen/llvm_kernel.py, object_cache.py) against numba's cfuncs of the same source.

The acceptance rule: for every shipped model and every kernel the IR path compiles, the
outputs are bit for bit those of ``numba.cfunc(..., error_model="numpy")`` of the same
function, at many random states (and at states with NaN, ±0, huge and tiny values, where
the semantics of comparisons, negation, ``max``/``min`` and ``abs`` show).

One exception, NaN's sign and payload: NaN is NaN in the same entries, but which NaN
is not compared. IEEE 754 leaves it unspecified and so does LLVM: x86 returns the first
operand's NaN when both are NaN, and LLVM commutes the operands of ``fadd``/``fmul`` as
register allocation likes. (Measured on the first case seen, double_pendulum_bodies at
x₂ = 1e300: the optimised IR of both paths has the same data flow for every stored value,
and ``inf - inf`` came out 0x7ff8... in one and 0xfff8... in the other.)
"""

from __future__ import annotations

import ast
import ctypes
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mechc.codegen.kernel_abi import OBSERVE_KERNEL, signature_of
from mechc.codegen.llvm_kernel import Unsupported, check, translate

ROOT = Path(__file__).resolve().parent.parent
MODELS = sorted(p.stem for p in (ROOT / "models").glob("*.yaml"))
STATES = 200  # random states per kernel
_POINTER = ctypes.POINTER(ctypes.c_double)


def _numba_cfunc(compiled, name):
    from numba import cfunc

    return cfunc(signature_of(name), error_model="numpy")(getattr(compiled.module, name))


def _outputs(kernel, name, n_out, t, x, p, rates):
    """(code, out, x after) of one call; ``out`` starts as NaN-free garbage so unwritten entries compare too."""
    x = x.copy()
    out = np.full(max(n_out, 1), 12345.678)
    pointers = [x, p] + ([rates, out] if name == OBSERVE_KERNEL else [out])
    code = kernel.ctypes(t, *[a.ctypes.data_as(_POINTER) for a in pointers])
    return code, out, x


def _size(kernels, name):
    n = kernels.n_state
    return {"rhs": kernels.n_rates, "events": kernels.n_event, "project": 0, "observe": kernels.n_observed,
            "hamiltonian_gradient": n, "structure": n * n + n}[name]  # fmt: skip


def _random_states(rng, compiled, count):
    """States and parameters around the model's own (scaled, shifted, a few special values)."""
    x0 = np.asarray(compiled.initial_state, dtype=float)
    p0 = np.asarray(compiled.parameter_defaults, dtype=float)
    for k in range(count):
        x = x0 * rng.uniform(0.5, 1.5, x0.shape) + rng.normal(0.0, 1.0, x0.shape)
        p = p0 * rng.uniform(0.8, 1.2, p0.shape)
        if k % 10 == 9:  # special values where semantics differ: NaN, signed zeros, extremes
            x[rng.integers(0, x.size)] = rng.choice([np.nan, 0.0, -0.0, 1e300, -1e-310, np.inf])
        yield float(rng.uniform(-5.0, 5.0)), x, p


@pytest.mark.parametrize("model", MODELS)
def test_ir_kernels_equal_numba_cfuncs_bit_for_bit(compiled_models, model):
    from numba.core.ccallback import CFunc

    compiled = compiled_models(model)
    kernels = compiled.kernels
    straight = [name for name in kernels.names if kernels.is_straight_line(name)]
    assert "rhs" in straight or kernels.numba_reasons.get("rhs"), "rhs is neither straight-line nor explained"
    rng = np.random.default_rng(abs(hash(model)) % 2**32)
    for name in straight:
        ours, reference = kernels.native(name), _numba_cfunc(compiled, name)
        assert not isinstance(ours, CFunc), f"{name} of {model} is still a numba cfunc"
        n_out = _size(kernels, name)
        for t, x, p in _random_states(rng, compiled, STATES):
            rates = rng.normal(0.0, 2.0, kernels.n_rates)
            got = _outputs(ours, name, n_out, t, x, p, rates)
            want = _outputs(reference, name, n_out, t, x, p, rates)
            assert got[0] == want[0], f"{model}.{name}: code {got[0]} != {want[0]} at x={x.tolist()}"
            for a, b in zip(got[1:], want[1:]):
                different = _different_bits(a, b)
                assert not different.any(), (
                    f"{model}.{name} differs at x={x.tolist()}, entries {np.flatnonzero(different).tolist()}: "
                    f"{a[different].tolist()} != {b[different].tolist()}"
                )


def _different_bits(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Entries whose bits differ, where a NaN equals any NaN (see the module docstring)."""
    nan = np.isnan(a) & np.isnan(b)
    return (a.view(np.int64) != b.view(np.int64)) & ~nan


def _compile(source: str, name: str = "f", pointers: int = 3):
    """A kernel ``name`` of ``source`` through the IR path and through numba, for the semantic corner tests."""
    from numba import cfunc, types

    from mechc.codegen.native_loader import MachineCode, c_function
    from mechc.codegen.object_cache import first_class

    tree = ast.parse(source)
    functions = {f.name: f for f in tree.body}
    import llvmlite.binding as ll
    from numba.core.compiler_lock import global_compiler_lock
    from numba.core.registry import cpu_target

    symbol = f"mechc_test_{abs(hash(source))}"
    library = cpu_target.target_context.codegen().create_library(symbol)
    with global_compiler_lock:
        library.add_llvm_module(ll.parse_assembly(translate(functions[name], symbol, helpers=functions)))
        library.finalize()
        address = library.get_pointer_to_function(symbol)
    signature = types.int64(types.float64, *[types.CPointer(types.float64)] * pointers)
    ours = first_class(MachineCode(address, c_function(address, pointers), 0, keep=library), signature)
    from numba import njit

    namespace = {"math": math}
    exec(compile(tree, "<kernel>", "exec"), namespace)  # test source written here, not user text
    if "_sign" in namespace:
        namespace["_sign"] = njit(error_model="numpy")(namespace["_sign"])
    return ours, cfunc(signature, error_model="numpy")(namespace[name])


SIGN = "\ndef _sign(value):\n    if value > 0.0:\n        return 1.0\n    if value < 0.0:\n        return -1.0\n    return 0.0\n"

CORNERS = '''
def f(t, x, p, out):
    a = x[0]
    b = x[1]
    c = a < b
    out[0] = -a
    out[1] = max(a, b)
    out[2] = min(a, b, 2)
    out[3] = abs(a)
    out[4] = (1.0 if (c == True) else 2.0) if False else (3 if a else -4.5)
    out[5] = a ** b
    out[6] = math.atan2(a, b) + math.sqrt(a) + math.sin(b) * math.exp(-a) / math.tan(b)
    out[7] = _sign(a)
    out[15] = a if c else (b if a > 1.0 else (2.0 if not b <= 0.5 else t))
    out[8] = 1.0 if c == True else 0.0
    out[9] = 1.0 if a != b else 0.0
    out[10] = 2 * a - 1 / b + t
    out[11] = +a
    d = 0.0
    d += a
    d -= b
    d *= 3
    d /= b
    out[12] = d
    out[13] = math.log(a) + math.asin(b) + math.acos(b) + math.atan(a) + math.sinh(b) + math.cosh(b) + math.tanh(a)
    if not a > 0.0:
        return 5
    if b >= a:
        out[14] = 1.0
    else:
        out[14] = 2.0
    return 0
''' + SIGN


def test_corner_semantics_equal_numba():
    """NaN, signed zeros, infinities through every construct of the subset: the same bits and codes."""
    ours, reference = _compile(CORNERS)
    values = [np.nan, 0.0, -0.0, 1.0, -1.0, 0.5, -0.5, np.inf, -np.inf, 1e308, 5e-324, 3.0]
    for a in values:
        for b in values:
            results = []
            for kernel in (ours, reference):
                x, p, out = np.array([a, b]), np.zeros(1), np.full(16, 7.0)
                code = kernel.ctypes(0.25, *[v.ctypes.data_as(_POINTER) for v in (x, p, out)])
                results.append((code, out))
            assert results[0][0] == results[1][0], (a, b)
            assert not _different_bits(results[0][1], results[1][1]).any(), (a, b, results)


@pytest.mark.parametrize(
    "source, reason",
    [
        ("def f(t, x, p, out):\n    for i in range(3):\n        out[i] = 0.0\n    return 0", "statement"),
        ("def f(t, x, p, out):\n    out[0] = 2 * 3\n    return 0", "not float arithmetic"),
        ("def f(t, x, p, out):\n    out[0] = x[0] ** 2\n    return 0", "int operand"),
        ("def f(t, x, p, out):\n    A = np.empty(3)\n    return 0", "call"),
        ("def f(t, x, p, out):\n    out[0] = x[0]", "does not end in `return`"),
        ("def f(t, x, p, out):\n    out[0] = _sign(x[0])\n    return 0", "call"),  # no known _sign helper
        ("def f(t, x, p, out):\n    out[0] = g\n    return 0", "read before"),
        ("def f(t, x, p, out):\n    out[0] = x[-1]\n    return 0", "non-negative"),
        ("def f(t, x, p, out):\n    return x[0]", "int literal"),
    ],
)
def test_constructs_outside_the_subset_are_refused(source, reason):
    """The subset is decided from the source: numba compiles what the translator does not know."""
    with pytest.raises(Unsupported, match=reason):
        check(ast.parse(source).body[0])


def test_kernels_with_loops_stay_numba_cfuncs(tmp_path):
    """``project`` of four rows or more (loops, array helpers) is compiled by numba (``numba_reasons``), its
    object code kept by mechc (``kept_cfunc.py``); ``rhs`` through the IR path. (Three rows of each kind at
    most are written out without loops: ``test_unrolled_projection.py``.)"""
    from mechc.pipeline import compile_model

    from .constrained_particles import four_rods

    kernels = compile_model(four_rods(tmp_path)).kernels
    assert kernels.is_straight_line("rhs") and kernels.is_straight_line("observe")
    assert not kernels.is_straight_line("project") and "project" in kernels.numba_reasons
    from numba.core.ccallback import CFunc

    from mechc.codegen.native_loader import MachineCode

    assert isinstance(kernels.machine("project"), MachineCode) and not isinstance(kernels.native("rhs"), CFunc)
    assert Path(kernels.module.__file__).with_suffix(".project.native").is_file()


CACHE_SCRIPT = r"""
import json, sys
from mechc.pipeline import compile_model
compiled = compile_model(sys.argv[1])
rhs = compiled.kernels.native("rhs")
import numpy as np
x = compiled.initial_state.copy(); out = np.empty(compiled.kernels.n_rates)
code = compiled.kernels.rhs(0.0, x, compiled.parameter_defaults, out)
print(json.dumps({"hits": rhs.cache_hits, "straight": compiled.kernels.is_straight_line("rhs"),
                  "file": compiled.module.__file__, "out": out.tolist(), "code": code}))
"""


def _run(model: Path, cache: Path):
    import json

    env = dict(os.environ, MECHC_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    result = subprocess.run([sys.executable, "-c", CACHE_SCRIPT, str(model)], capture_output=True, text=True,
                            env=env, timeout=600)  # fmt: skip
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1]), result.stderr


def test_object_code_is_cached_and_corrupt_or_foreign_entries_are_rebuilt(tmp_path):
    """A later process loads the object code; a truncated, edited, foreign or planted file is refused and rebuilt."""
    model, cache = ROOT / "models" / "pendulum.yaml", tmp_path / "cache"
    first, _ = _run(model, cache)
    assert first["straight"] and first["hits"] == 0
    entry = Path(first["file"]).with_suffix(".rhs.native")
    assert entry.is_file() and oct(entry.stat().st_mode & 0o777) == "0o600"
    warm, stderr = _run(model, cache)
    assert warm["hits"] == 1 and warm["out"] == first["out"] and "warning" not in stderr
    original = entry.read_bytes()
    header, _, payload = original.partition(b"\n")
    damaged = {
        "truncated": original[: len(original) // 2],
        "edited": header + b"\n" + payload[:100] + bytes([payload[100] ^ 1]) + payload[101:],
        "foreign": header.replace(header.split()[2], b"0" * 64) + b"\n" + payload,
        "garbage": b"\x7fELF not a mechc kernel",
    }
    for kind, data in damaged.items():
        entry.write_bytes(data)
        again, stderr = _run(model, cache)
        assert again["hits"] == 0 and again["out"] == first["out"], kind
        assert "cannot be used" in stderr, kind
        assert entry.read_bytes().partition(b"\n")[0].split()[2] == header.split()[2], kind
    entry.write_bytes(original)
    os.chmod(entry, 0o666)  # writable by others: not trusted
    again, stderr = _run(model, cache)
    assert again["hits"] == 0 and "writable by other users" in stderr
    if os.geteuid() == 0:  # root can play another user
        os.chown(entry, 54321, 54321)
        again, stderr = _run(model, cache)
        assert again["hits"] == 0 and "owned by another user" in stderr
        assert entry.stat().st_uid == os.geteuid()


WARM_SCRIPT = r"""
import json, sys
import mechc.codegen.native as native
def refuse(*arguments, **keywords):
    raise AssertionError("the kernel's source was read again")
native.check = native._function = refuse  # deciding the subset again would call these
from mechc.pipeline import compile_model
compiled = compile_model(sys.argv[1])
kernel = compiled.kernels.machine(sys.argv[2] if len(sys.argv) > 2 else "rhs")
print(json.dumps({"hits": kernel.cache_hits, "decided": sorted(compiled.kernels._decided)}))
"""


def test_a_kept_kernel_loads_by_its_key_without_reading_its_source(tmp_path):
    """Warm, the kept object code of a straight-line kernel is found by its key (which covers the module's text
    and the translator): the kernel's source is not parsed and checked against the subset again."""
    model, cache = ROOT / "models" / "pendulum.yaml", tmp_path / "cache"
    _run(model, cache)
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    result = subprocess.run([sys.executable, "-c", WARM_SCRIPT, str(model)], capture_output=True, text=True,
                            env=env, timeout=600)  # fmt: skip
    assert result.returncode == 0, result.stderr
    import json

    assert json.loads(result.stdout.strip().splitlines()[-1]) == {"hits": 1, "decided": []}


def test_a_kept_cfunc_kernel_loads_by_its_key_without_reading_its_source(tmp_path):
    """Warm, the kept object code of ``project`` (a numba cfunc kept by mechc) is found by the key in its
    file's header too: its source is not parsed, neither to try the straight-line subset nor to see that
    it allocates nothing."""
    import json

    model, cache = ROOT / "models" / "pendulum_cartesian.yaml", tmp_path / "cache"
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    cold = subprocess.run([sys.executable, "-m", "mechc", "simulate", str(model), "--duration", "0.01", "--project", "--no-rrd", "-q"],
                          capture_output=True, text=True, env=env, timeout=900)  # fmt: skip
    assert cold.returncode == 0, cold.stderr
    result = subprocess.run([sys.executable, "-c", WARM_SCRIPT, str(model), "project"], capture_output=True,
                            text=True, env=env, timeout=600)  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout.strip().splitlines()[-1]) == {"hits": 1, "decided": []}


def test_concurrent_processes_writing_one_entry_leave_a_whole_file(tmp_path):
    """Two cold processes compile the same kernel at once: both run, and the entry left is whole and loadable."""
    import json

    model, cache = ROOT / "models" / "double_pendulum.yaml", tmp_path / "cache"
    _run(model, cache)  # the generated module, so both processes below only compile the kernel
    for entry in cache.glob("*.native"):
        entry.unlink()
    env = dict(os.environ, MECHC_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    processes = [subprocess.Popen([sys.executable, "-c", CACHE_SCRIPT, str(model)], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True, env=env) for _ in range(2)]  # fmt: skip
    results = []
    for process in processes:
        stdout, stderr = process.communicate(timeout=600)
        assert process.returncode == 0, stderr
        results.append(json.loads(stdout.strip().splitlines()[-1]))
    assert results[0]["out"] == results[1]["out"]
    warm, stderr = _run(model, cache)
    assert warm["hits"] == 1 and "warning" not in stderr and warm["out"] == results[0]["out"]
    assert not list(cache.glob(".*.tmp"))

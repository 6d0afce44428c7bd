"""The drivers' C entry points (``simulate/driver_entry.py``): machine code that needs none of numba's runtime.

A warm run loads an entry point's object code with llvmlite alone and calls it through
ctypes, without numba's runtime initialised: so the machine code must never allocate
(NRT_MemInfo_alloc / NRT_Allocate), reshape (numba_attempt_nocopy_reshape) or otherwise
need more than the symbols of the exception path of numba's cfunc wrapper and of the
first-class function call with a null address, which the drivers never take.
"""

from __future__ import annotations

import functools
import re

import numpy as np
import pytest

from mechc.simulate.driver_entry import KINDS, driver_parameters, entry_source, pack
from mechc.simulate.integrators.names import registered_integrators

# Declared by every entry: numba's cfunc wrapper reports an exception of the function it wraps
# (GIL, PyErr_*, the exception's pickled description), and a call of a first-class function whose
# address is null asks Python for one (PyImport_ImportModule ... PyLong_AsVoidPtr). Neither happens:
# the drivers raise nothing (error_model="numpy") and every kernel address is a real one. Nothing of
# numba's runtime (NRT_*): the entries and what they call are compiled without it (_nrt=False).
EXCEPTION_PATH = {
    "numba_gil_ensure", "numba_gil_release", "numba_do_raise",
    "numba_unpickle", "numba_runtime_build_excinfo_struct", "Py_DecRef", "PyErr_Clear", "PyErr_SetNone",
    "PyErr_SetString", "PyErr_WriteUnraisable", "PyImport_ImportModule", "PyObject_GetAttrString",
    "PyObject_CallFunctionObjArgs", "PyLong_AsVoidPtr", "PyUnicode_FromString", "PyBytes_FromStringAndSize",
}  # fmt: skip
MATH = {"sqrt", "pow", "log10", "floor", "fabs"}


@functools.lru_cache(maxsize=None)
def _compiled(name: str):
    """The entry point ``name`` compiled through numba in this process (whatever mechc's object cache holds)."""
    from mechc.simulate.driver_module import _compiled_cfunc

    return _compiled_cfunc(name)


@pytest.mark.parametrize("integrator", registered_integrators(), ids=lambda cls: cls.name)
def test_an_entry_point_declares_no_allocation_and_no_reshape(integrator):
    text = _compiled(integrator.DRIVER + "_c").inspect_llvm()
    declared = {name for name in re.findall(r'^declare [^@]*@"?([\w.$]+)', text, re.M) if not name.startswith("llvm.")}
    assert not declared - EXCEPTION_PATH - MATH, f"{integrator.name}: {sorted(declared - EXCEPTION_PATH - MATH)}"


@pytest.mark.parametrize("integrator", registered_integrators(), ids=lambda cls: cls.name)
def test_every_driver_parameter_has_a_kind(integrator):
    parameters = driver_parameters(integrator.DRIVER_SOURCE, integrator.DRIVER)
    assert parameters[-1] == "interrupt" and "work" in parameters
    assert set(parameters) <= KINDS.keys()


def test_pack_lays_out_addresses_pointers_shapes_and_numbers():
    xs = np.zeros((3, 2))
    flag = np.zeros(1, dtype=np.int64)
    words, numbers = pack(("rhs", "xs", "h", "max_steps", "interrupt"), (1234, xs, 0.5, 7, flag))
    assert words.tolist() == [1234, xs.ctypes.data, 3, 2, 7, flag.ctypes.data, 1]
    assert numbers.tolist() == [0.5, 0.0]


def test_pack_refuses_an_array_the_machine_code_would_misread():
    with pytest.raises(TypeError, match="C-contiguous 2-D float64"):
        pack(("xs",), (np.zeros((3, 2)).T,))
    with pytest.raises(TypeError, match="1-D int64"):
        pack(("event_dir",), (np.zeros(2),))


@pytest.mark.parametrize("integrator", registered_integrators(), ids=lambda cls: cls.name)
def test_every_function_an_entry_calls_is_compiled_once(integrator):
    """One signature per step and helper: no call passes a literal (numba compiled ``write_row`` for
    ``Literal[int](0)`` and again for int64, ``rk4_step`` for ``Literal[bool](True)`` and for bool)."""
    from numba.core.registry import CPUDispatcher

    from mechc.codegen.lazy_jit import materialize
    from mechc.simulate.driver_module import driver_module

    _compiled(integrator.DRIVER + "_c")
    module = materialize(driver_module())
    for name, function in vars(module).items():
        if isinstance(function, CPUDispatcher) and function.py_func.__module__ == module.__name__:
            assert len(function.signatures) <= 1, f"{name}: {function.signatures}"


def test_the_entry_is_the_driver_itself_under_its_parameters():
    source = (
        "@njit\n"
        "def step(x):\n"
        "    return 1\n\n\n"
        "@njit\n"
        "def demo_driver(rhs, x0, xs, h, max_steps):\n"
        '    """Docstring."""\n'
        "    xs[0, 0] = step(x0) * h\n"
        "    # a comment\n"
        "    rhs(h, address(x0), address(x0), address(x0))\n"
    )
    text = entry_source(source, "demo_driver")
    assert text.startswith("@njit\ndef step(x):\n    return 1\n")  # the rest of the source stays
    assert "def demo_driver(" not in text and "Docstring" not in text
    entry = text[text.index("def demo_driver_c(words, numbers):") :].splitlines()
    assert entry[2:] == [
        "    rhs = kernel_at(words[0])",
        "    x0 = float_vector(words[1], words[2])",
        "    xs = float_matrix(words[3], words[4], words[5])",
        "    h = numbers[0]",
        "    max_steps = words[6]",
        "    xs[0, 0] = step(x0) * h",
        "    # a comment",
        "    rhs(h, address(x0), address(x0), address(x0))",
        "    return 0",
    ]
    words, numbers = pack(("rhs", "x0", "xs", "h", "max_steps"), (7, np.zeros(2), np.zeros((3, 4)), 0.5, 9))
    assert words.tolist()[2] == 2 and words.tolist()[4:] == [3, 4, 9] and numbers.tolist()[0] == 0.5


def test_a_driver_that_returns_or_takes_the_entry_names_is_refused():
    with pytest.raises(ValueError, match="must not return"):
        entry_source("def demo_driver(h):\n    if h:\n        return\n    h = 1\n", "demo_driver")
    with pytest.raises(ValueError, match="`words` and `numbers`"):
        entry_source("def demo_driver(h):\n    words = h\n", "demo_driver")
    with pytest.raises(ValueError, match="defines no `other_driver`"):
        entry_source("def demo_driver(h):\n    h = 1\n", "other_driver")


def test_the_stand_ins_for_absent_kernels_compile_in_each_process_without_numba_files_or_locks(tmp_path):
    """A run passes the drivers ``absent_kernel`` (returns NO_STRUCTURE = 7, the code a driver reports when a
    Hamiltonian structure is asked of a model without one) and ``absent_observe`` (returns 0). They are
    compiled from LLVM IR in the process: on an empty cache no numba is imported and nothing is written
    (they were numba cfuncs under a compile lock, which every cold worker's first model waited on)."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from mechc.codegen.native_loader import c_function\n"
        "from mechc.simulate.driver_module import NO_STRUCTURE, absent_kernel, absent_observe\n"
        "x = (c_function(absent_kernel(), 3)(0.5, None, None, None), c_function(absent_observe(), 4)(0.5, None, None, None, None))\n"
        "print('RESULT', x == (NO_STRUCTURE, 0), NO_STRUCTURE, absent_kernel() == absent_kernel(), 'numba' in sys.modules)\n"
    )  # fmt: skip
    cache = tmp_path / "cache"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={**__import__("os").environ, "MECHC_CACHE_DIR": str(cache)}).stdout  # fmt: skip
    assert "RESULT True 7 True False" in out
    assert not cache.exists() or not [p for p in cache.rglob("*") if p.is_file()]


def test_threads_that_ask_for_the_stand_ins_at_once_get_one_of_each():
    """A sweep's threads start their runs together; the engine defines each stand-in's symbol once."""
    import subprocess
    import sys

    code = (
        "import threading\n"
        "from mechc.simulate.driver_module import absent_kernel, absent_observe\n"
        "barrier, found = threading.Barrier(8), []\n"
        "def ask():\n    barrier.wait()\n    found.append((absent_kernel(), absent_observe()))\n"
        "threads = [threading.Thread(target=ask) for _ in range(8)]\n"
        "[t.start() for t in threads]\n[t.join() for t in threads]\n"
        "print('FOUND', len(found), len(set(found)), all(a and b and a != b for a, b in found))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "FOUND 8 1 True" in out

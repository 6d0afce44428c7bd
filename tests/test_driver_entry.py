"""The drivers' C entry points (``simulate/driver_entry.py``): machine code that needs none of numba's runtime.

A warm run loads an entry point's object code with llvmlite alone and calls it through
ctypes, without numba's runtime initialised: so the machine code must never allocate
(NRT_MemInfo_alloc / NRT_Allocate), reshape (numba_attempt_nocopy_reshape) or otherwise
need more than the symbols of the exception path of numba's cfunc wrapper and of the
first-class function call with a null address, which the drivers never take.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from mechc.simulate.driver_entry import KINDS, driver_parameters, pack
from mechc.simulate.integrators.names import registered_integrators

# Declared by every entry: numba's cfunc wrapper reports an exception of the function it wraps
# (GIL, PyErr_*, the exception's pickled description), and a call of a first-class function whose
# address is null asks Python for one (PyImport_ImportModule ... PyLong_AsVoidPtr). Neither happens:
# the drivers raise nothing (error_model="numpy") and every kernel address is a real one.
EXCEPTION_PATH = {
    "NRT_MemInfo_call_dtor", "NRT_Free", "numba_gil_ensure", "numba_gil_release", "numba_do_raise",
    "numba_unpickle", "numba_runtime_build_excinfo_struct", "Py_DecRef", "PyErr_Clear", "PyErr_SetNone",
    "PyErr_SetString", "PyErr_WriteUnraisable", "PyImport_ImportModule", "PyObject_GetAttrString",
    "PyObject_CallFunctionObjArgs", "PyLong_AsVoidPtr", "PyUnicode_FromString", "PyBytes_FromStringAndSize",
}  # fmt: skip
MATH = {"sqrt", "pow", "log10", "floor", "fabs"}


@pytest.mark.parametrize("integrator", registered_integrators(), ids=lambda cls: cls.name)
def test_an_entry_point_declares_no_allocation_and_no_reshape(integrator):
    from mechc.simulate.driver_module import _compiled_cfunc

    text = _compiled_cfunc(integrator.DRIVER + "_c").inspect_llvm()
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

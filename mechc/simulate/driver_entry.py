"""The C entry point of an integrator driver: machine code called with raw pointers, no numba at run time.

Every driver of the driver module (``mechc.simulate.driver_module``) gets a companion
``<driver>_c``, a ``numba.cfunc`` of the C signature

    int64 <driver>_c(int64 *words, float64 *numbers)

``words`` holds, in the order of the driver's parameters, each kernel's machine-code address
(``kernel`` / ``observe``, the KERNEL/OBSERVE signatures of ``codegen/kernel_abi.py``), each
array's data pointer followed by its shape (``f1``/``i1``: 1-D float64/int64, ``f2``: 2-D
float64) and each integer; ``numbers`` holds the float arguments. The entry builds
``carray`` views of the buffers (no reference counting: their meminfo is NULL), turns each
address into a numba first-class function (an intrinsic: inttoptr, no Python object) and
calls the driver itself: one implementation of every integrator, however it is reached.
The drivers allocate nothing (their scratch is the ``work`` buffer Python passes) and raise
nothing (``error_model="numpy"``), so the entry's machine code needs none of numba's
runtime and ``mechc.simulate.native_driver`` can run it from its object code alone.

:func:`pack` lays the arguments of a driver out as ``words`` and ``numbers``; the caller
keeps the arrays alive during the call. The kinds of the parameters come from their names
(:data:`KINDS`), the same names in every driver.
"""

from __future__ import annotations

import ast

import numpy as np

KINDS = {
    **dict.fromkeys(("rhs", "events", "project", "gradient", "structure"), "kernel"),
    "observe": "observe",
    **dict.fromkeys(("x0", "p", "t_out", "ts", "info", "controller", "work"), "f1"),
    **dict.fromkeys(("xs", "obs", "work_rows", "work_matrix", "work_dense"), "f2"),
    **dict.fromkeys(("event_dir", "interrupt"), "i1"),
    **dict.fromkeys(("h", "tol", "rtol", "atol", "h0"), "f"),
    **dict.fromkeys(("max_steps", "projection", "n_rates", "n_coordinate"), "i"),
}
ENTRY_SUFFIX = "_c"

ENTRY_HELPERS = '''
@intrinsic
def kernel_at(typingctx, address):
    """The KERNEL-signature first-class function at machine-code address ``address`` (int64)."""
    return _function_at(KERNEL, address)


@intrinsic
def observe_at(typingctx, address):
    """The OBSERVE-signature first-class function at machine-code address ``address`` (int64)."""
    return _function_at(OBSERVE, address)


def _function_at(signature, address):
    if address != types.int64:
        return None
    function_type = types.FunctionType(signature)

    def codegen(context, builder, sig, arguments):
        value = cgutils.create_struct_proxy(function_type)(context, builder)
        value.c_addr = builder.inttoptr(arguments[0], cgutils.voidptr_t)
        value.py_addr = cgutils.voidptr_t(None)
        value.jit_addr = cgutils.voidptr_t(None)
        return value._getvalue()

    return function_type(address), codegen


@intrinsic
def float_pointer(typingctx, address):
    """``address`` (int64) as a float64*."""
    return _pointer_at(types.float64, address)


@intrinsic
def int_pointer(typingctx, address):
    """``address`` (int64) as an int64*."""
    return _pointer_at(types.int64, address)


def _pointer_at(dtype, address):
    if address != types.int64:
        return None
    pointer = types.CPointer(dtype)

    def codegen(context, builder, sig, arguments):
        return builder.inttoptr(arguments[0], context.get_value_type(pointer))

    return pointer(address), codegen
'''


def driver_parameters(source: str, driver: str) -> tuple[str, ...]:
    """The parameter names of ``def driver(...)`` in ``source`` (an integrator's ``DRIVER_SOURCE``)."""
    for node in ast.parse(source).body:
        if isinstance(node, ast.FunctionDef) and node.name == driver:
            return tuple(a.arg for a in node.args.args)
    raise ValueError(f"the driver source defines no `{driver}`")


def entry_source(driver: str, parameters: tuple[str, ...]) -> str:
    """The text of ``<driver>_c`` (see the module docstring): a plain function, which
    ``driver_module`` compiles as ``cfunc(ENTRY)`` when a run first needs it (a decorator
    would compile every driver when the module is imported)."""
    word = number = 0
    arguments = []
    for name in parameters:
        kind = KINDS[name]
        if kind in ("kernel", "observe"):
            arguments.append(f"{kind}_at(words[{word}])")
            word += 1
        elif kind in ("f1", "i1"):
            pointer = "float_pointer" if kind == "f1" else "int_pointer"
            arguments.append(f"carray({pointer}(words[{word}]), (words[{word + 1}],))")
            word += 2
        elif kind == "f2":
            arguments.append(f"carray(float_pointer(words[{word}]), (words[{word + 1}], words[{word + 2}]))")
            word += 3
        elif kind == "i":
            arguments.append(f"words[{word}]")
            word += 1
        else:
            arguments.append(f"numbers[{number}]")
            number += 1
    call = ",\n        ".join(arguments)
    return (f"def {driver}{ENTRY_SUFFIX}(words, numbers):\n"
            f'    """C entry point of `{driver}` (mechc/simulate/driver_entry.py)."""\n'
            f"    {driver}(\n        {call},\n    )\n    return 0\n")  # fmt: skip


def pack(parameters: tuple[str, ...], arguments: tuple) -> tuple[np.ndarray, np.ndarray]:
    """(words, numbers) of a call of the driver with ``parameters`` on ``arguments``.

    Kernels are given by their machine-code address (int); arrays must already be C-contiguous
    in their kind's dtype (``integrators/_buffers.loop_arguments``), which is checked.
    """
    if len(parameters) != len(arguments):
        raise TypeError(f"the driver takes {len(parameters)} arguments; got {len(arguments)}")
    words: list[int] = []
    numbers: list[float] = []
    for name, value in zip(parameters, arguments):
        kind = KINDS[name]
        if kind in ("kernel", "observe", "i"):
            words.append(int(value))
        elif kind == "f":
            numbers.append(float(value))
        else:
            dtype, ndim = (np.int64, 1) if kind == "i1" else (np.float64, 2 if kind == "f2" else 1)
            if not isinstance(value, np.ndarray) or value.dtype != dtype or value.ndim != ndim \
                    or not value.flags.c_contiguous or not value.flags.writeable:  # fmt: skip
                raise TypeError(f"driver argument `{name}` must be a writable C-contiguous {ndim}-D "
                                f"{np.dtype(dtype).name} array")  # fmt: skip
            words.append(value.ctypes.data)
            words.extend(value.shape)
    return np.array(words, dtype=np.int64), np.array(numbers + [0.0], dtype=np.float64)

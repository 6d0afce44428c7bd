"""The C entry point of an integrator driver: machine code called with raw pointers, no numba at run time.

Every driver of the driver module (``mechc.simulate.driver_module``) is compiled as
``<driver>_c``, a ``numba.cfunc`` of the C signature

    int64 <driver>_c(int64 *words, float64 *numbers)

``words`` holds, in the order of the driver's parameters, each kernel's machine-code address
(``kernel`` / ``observe``, the KERNEL/OBSERVE signatures of ``codegen/kernel_abi.py``), each
array's data pointer followed by its shape (``f1``/``i1``: 1-D float64/int64, ``f2``: 2-D
float64) and each integer; ``numbers`` holds the float arguments. The entry is the driver's
own text (:func:`entry_source`) under a prologue that binds each parameter: views of the
buffers (``float_vector`` ...: ``carray``'s views, made by intrinsics since the entries are
compiled without numba's runtime; their meminfo is NULL, nothing counts references), each
address as a numba first-class function (an intrinsic: inttoptr, no Python object), each
number. So there is one implementation of every integrator, typed, lowered and optimised once,
in the entry; a driver that were a numba function of its own, called by the entry, would be
compiled twice over (its own machine code, never run, then again inside the entry: measured,
20 % of a driver's compile), and numba's IR inlining of it costs more than it saves.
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
def float_vector(typingctx, address, size):
    """The C-contiguous float64 array of ``size`` entries at ``address`` (int64 each)."""
    return _array_at(types.float64, address, size)


@intrinsic
def int_vector(typingctx, address, size):
    """The C-contiguous int64 array of ``size`` entries at ``address`` (int64 each)."""
    return _array_at(types.int64, address, size)


@intrinsic
def float_matrix(typingctx, address, rows, columns):
    """The C-contiguous (``rows``, ``columns``) float64 array at ``address`` (int64 each)."""
    return _array_at(types.float64, address, rows, columns)


def _array_at(dtype, address, *sizes):
    """A view of the memory at ``address``, as ``carray`` makes it: no meminfo (nothing counts references)."""
    if address != types.int64 or any(size != types.int64 for size in sizes):
        return None
    array = types.Array(dtype, len(sizes), "C")

    def codegen(context, builder, sig, arguments):
        view = context.make_array(array)(context, builder)
        itemsize = context.get_abi_sizeof(context.get_data_type(dtype))
        strides = []
        stride = cgutils.intp_t(itemsize)
        for size in reversed(arguments[1:]):
            strides.insert(0, stride)
            stride = builder.mul(stride, size)
        data = builder.inttoptr(arguments[0], context.get_data_type(dtype).as_pointer())
        populate_array(view, data=data, shape=list(arguments[1:]), strides=strides, itemsize=itemsize, meminfo=None)
        return view._getvalue()

    return array(address, *sizes), codegen
'''


def driver_parameters(source: str, driver: str) -> tuple[str, ...]:
    """The parameter names of ``def driver(...)`` in ``source`` (an integrator's ``DRIVER_SOURCE``)."""
    for node in ast.parse(source).body:
        if isinstance(node, ast.FunctionDef) and node.name == driver:
            return tuple(a.arg for a in node.args.args)
    raise ValueError(f"the driver source defines no `{driver}`")


def entry_source(source: str, driver: str) -> str:
    """``source`` (an integrator's ``DRIVER_SOURCE``) with ``def driver(...)`` made its C entry ``<driver>_c``.

    The entry is a plain function, which ``driver_module`` compiles as ``cfunc(ENTRY)`` when a run
    first needs it (a decorator would compile every driver when the module is imported): the
    prologue binds every parameter from ``words`` and ``numbers`` (module docstring), then the
    driver's body follows as written, then ``return 0``. So a driver must not ``return`` (nor
    name ``words`` or ``numbers``); its decorator line goes, the rest of ``source`` stays.
    """
    lines = source.splitlines()
    node = next((n for n in ast.parse(source).body if isinstance(n, ast.FunctionDef) and n.name == driver), None)
    if node is None:
        raise ValueError(f"the driver source defines no `{driver}`")
    if any(isinstance(inner, ast.Return) for inner in ast.walk(node)):
        raise ValueError(f"`{driver}` must not return: its entry point returns 0 after the driver's last line")
    if any(isinstance(inner, ast.Name) and inner.id in ("words", "numbers") for inner in ast.walk(node)):
        raise ValueError(f"`{driver}` must not use the names `words` and `numbers`: they are its entry's parameters")
    body = node.body
    if isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) and len(body) > 1:
        body = body[1:]  # the docstring
    word = number = 0
    prologue = []
    for name in (a.arg for a in node.args.args):
        kind = KINDS[name]
        if kind in ("kernel", "observe"):
            value = f"{kind}_at(words[{word}])"
            word += 1
        elif kind in ("f1", "i1"):
            value = f"{'float' if kind == 'f1' else 'int'}_vector(words[{word}], words[{word + 1}])"
            word += 2
        elif kind == "f2":
            value = f"float_matrix(words[{word}], words[{word + 1}], words[{word + 2}])"
            word += 3
        elif kind == "i":
            value = f"words[{word}]"
            word += 1
        else:
            value = f"numbers[{number}]"
            number += 1
        prologue.append(f"    {name} = {value}")
    first = node.decorator_list[0].lineno if node.decorator_list else node.lineno
    entry = [f"def {driver}{ENTRY_SUFFIX}(words, numbers):",
             f'    """C entry point of `{driver}` (mechc/simulate/driver_entry.py): its parameters, then its body."""',
             *prologue, *lines[body[0].lineno - 1 : node.end_lineno], "    return 0"]  # fmt: skip
    return "\n".join(lines[: first - 1] + entry + lines[node.end_lineno :]) + "\n"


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

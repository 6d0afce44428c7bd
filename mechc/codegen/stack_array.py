"""Scratch arrays on the machine stack for generated kernels: no heap allocation, no numba runtime.

``stack_vector(n)`` and ``stack_matrix(rows, cols)`` (integer literals) are numba
intrinsics that reserve n (rows × cols) float64 in the calling function's stack frame
(one ``alloca`` in its entry block, so a call inside a loop reuses the same memory) and
return a C-contiguous array over it with no meminfo: nothing is allocated or freed, so the
compiled kernel needs none of numba's runtime (``NRT_MemInfo_alloc*``) and its object code
loads with llvmlite alone (``native_loader.py``). The values are not initialised (as
``np.empty``), and the array must not outlive the kernel (it never does: the kernels
return an int).

Generated modules name them through :mod:`mechc.codegen.lazy_jit` (``stack_vector``,
``stack_matrix`` placeholders that :func:`~mechc.codegen.lazy_jit.materialize` replaces by
these), so importing a module imports no numba.
"""

from __future__ import annotations

from numba import types
from numba.core import cgutils
from numba.extending import intrinsic
from numba.np.arrayobj import make_array, populate_array


def _stack_array(context, builder, array_type, dims: tuple[int, ...]):
    """The array value of ``array_type`` over a fresh entry-block ``alloca`` of prod(dims) float64."""
    element = context.get_data_type(types.float64)
    count = 1
    for d in dims:
        count *= d
    data = cgutils.alloca_once(builder, element, size=context.get_constant(types.intp, max(count, 1)))
    itemsize = context.get_abi_sizeof(element)
    strides, stride = [], itemsize
    for d in reversed(dims):
        strides.insert(0, stride)
        stride *= d
    array = make_array(array_type)(context, builder)
    populate_array(
        array,
        data=data,
        shape=[context.get_constant(types.intp, d) for d in dims],
        strides=[context.get_constant(types.intp, s) for s in strides],
        itemsize=context.get_constant(types.intp, itemsize),
        meminfo=None,
    )
    return array._getvalue()


@intrinsic(prefer_literal=True)
def stack_vector(typingctx, n):
    """float64[n] on the stack (``n`` an integer literal)."""
    if not isinstance(n, types.IntegerLiteral):
        return None
    size = int(n.literal_value)
    array_type = types.Array(types.float64, 1, "C")

    def codegen(context, builder, signature, arguments):
        return _stack_array(context, builder, array_type, (size,))

    return array_type(n), codegen


@intrinsic(prefer_literal=True)
def stack_matrix(typingctx, rows, cols):
    """float64[rows, cols] (C order) on the stack (integer literals)."""
    if not (isinstance(rows, types.IntegerLiteral) and isinstance(cols, types.IntegerLiteral)):
        return None
    shape = (int(rows.literal_value), int(cols.literal_value))
    array_type = types.Array(types.float64, 2, "C")

    def codegen(context, builder, signature, arguments):
        return _stack_array(context, builder, array_type, shape)

    return array_type(rows, cols), codegen

"""The Jacobian kernel in machine code from :mod:`.jacobian_ir`, cached as object code beside its module.

:func:`native_jacobian` parses the ``jacobian`` function of a generated Jacobian module, and
when it is in the subset of :mod:`.jacobian_ir` (every tree model: the articulated-body
recursion, straight-line) compiles its IR with numba's code generator through
:func:`mechc.codegen.object_cache.native_kernel`: the ``.native`` file, its key, trust and
atomic-write rules are the object cache's. The key covers the module's text, this module's and
the translator's source and the lane count (the machine's features are in the cache's own key).
A kernel outside the subset (the LU solve of a non-tree model) returns None with the reason,
and the numba kernel of the module is used.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path
from types import ModuleType

@functools.lru_cache(maxsize=1)
def signature():
    """``int64(float64, float64* x5)``: t, x, p, wanted (0.0/1.0 per group), value, out."""
    from numba import types

    from .jacobian_ir import POINTERS

    return types.int64(types.float64, *[types.CPointer(types.float64)] * POINTERS)


def native_jacobian(module: ModuleType) -> tuple[object | None, str]:
    """(the compiled kernel, "") or (None, why the module's numba kernel is used instead)."""
    from .jacobian_ir import POINTERS, Unsupported, check, lanes, translate

    digest, path = getattr(module, "__mechc_sha256__", None), getattr(module, "__file__", None)
    loader = getattr(module, "__loader__", None)
    if digest is None or path is None or loader is None:
        return None, "the module's source is not known"
    try:
        tree = ast.parse(loader.get_data(path).decode("utf-8"))
    except (OSError, AttributeError, UnicodeDecodeError, SyntaxError) as error:
        return None, f"the module's source cannot be read ({error})"
    functions = {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}
    function = functions.get("jacobian")
    if function is None:
        return None, "no `def jacobian` in the module"
    helpers = {"_sign": functions["_sign"]} if "_sign" in functions else {}
    try:
        check(function, helpers=helpers)
    except Unsupported as reason:
        return None, str(reason)
    from ..codegen.object_cache import entry_key, entry_path, native_kernel

    width, columns = lanes(), int(module.N_STATE) + int(module.N_PARAM)
    name = f"jacobian-simd{width}"  # the key also covers mechc's own source (the translator) and the toolchain
    kernel = native_kernel(entry_path(Path(path), "jacobian"), entry_key(digest, name), POINTERS,
                           lambda symbol: translate(function, symbol, columns, width, helpers=helpers))  # fmt: skip
    return kernel, ""

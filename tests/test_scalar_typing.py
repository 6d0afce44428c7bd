"""numba's numpy operator template refuses scalar operands before searching numpy's ufunc loops."""

from __future__ import annotations

import numpy as np
import pytest


def test_scalar_operands_skip_the_ufunc_search_and_arrays_still_use_it(monkeypatch):
    from numba.core import types
    from numba.core.typing import npydecl
    from numba.core.typing.context import Context

    from mechc.codegen.scalar_typing import install

    install()
    template = type("Mul", (npydecl.NumpyRulesArrayOperator,), {"key": __import__("operator").mul})(Context())
    searched = []
    original = npydecl.ufunc_find_matching_loop
    monkeypatch.setattr(npydecl, "ufunc_find_matching_loop", lambda *a: searched.append(a) or original(*a))
    assert template.generic((types.float64, types.float64), {}) is None
    assert searched == []
    array = types.Array(types.float64, 1, "C")
    assert template.generic((array, types.float64), {}).return_type == array
    assert len(searched) == 1


def test_kernels_compiled_after_install_compute_the_same_numbers():
    from numba import njit

    from mechc.codegen.scalar_typing import install

    install()

    @njit
    def mixed(a, x):
        return (a * a - 1.5 / a) ** 2 + x * a

    x = np.arange(3.0)
    np.testing.assert_array_equal(mixed(1.25, x), (1.25 * 1.25 - 1.5 / 1.25) ** 2 + x * 1.25)
    assert mixed(2.0, 1.0) == pytest.approx((4.0 - 0.75) ** 2 + 2.0)

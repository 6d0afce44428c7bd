"""The checks of the derived equations (``mechc.check``) use M = ∂²T/∂q̇², never the KKT matrix.

With constraints the linear solve is [[M, −Gᵀ], [G, 0]] [q̈; λ] = [f; c] (notes eq. 4.87);
that matrix can be regular while M is singular, and the kernel's Schur-complement solve
needs M⁻¹. So a coordinate without inertia is refused at the coordinate with or without
constraints, on a cold and on a warm (cached) start.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mechc.errors import ModelError
from mechc.pipeline import compile_model

ROOT = Path(__file__).resolve().parent.parent
CONSTRAINED_WITHOUT_INERTIA = ROOT / "tests" / "bad_models" / "348_constrained_coordinate_without_inertia.yaml"


def test_the_mass_matrix_of_a_constrained_model_is_m_not_the_kkt_matrix(tmp_path):
    compiled = compile_model(ROOT / "models" / "pendulum_cartesian.yaml", cache_dir=tmp_path)
    m = dict(zip(compiled.parameter_names, compiled.parameter_defaults))["m"]
    np.testing.assert_array_equal(compiled.mass_matrix_at(), m * np.eye(2))  # T = ½ m (ẋ² + ẏ²)


@pytest.mark.parametrize("start", ["cold", "warm"])
def test_a_constrained_coordinate_without_inertia_is_refused_at_the_coordinate(tmp_path, start):
    if start == "warm":
        with pytest.raises(ModelError):
            compile_model(CONSTRAINED_WITHOUT_INERTIA, cache_dir=tmp_path)  # writes the module to the cache
    with pytest.raises(ModelError) as caught:
        compile_model(CONSTRAINED_WITHOUT_INERTIA, cache_dir=tmp_path)
    (diagnostic,) = caught.value.diagnostics
    assert "coordinate `y` has no inertia" in diagnostic.message
    assert diagnostic.span.line_text.strip().startswith("y:")
    assert "checking the equations (mass matrix)" in str(caught.value)

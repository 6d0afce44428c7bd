"""The ``project`` kernel of one position row and one velocity row at most, written out without loops
(``codegen/unrolled_projection.py``): a straight-line kernel that computes bit for bit what the loops of
the general kernel (``constraint_kernels.PROJECT``, numba's cfunc) compute, including the iterations
that stop early, the ones that do not converge, and the singular ones (code 6)."""

from __future__ import annotations

import numpy as np

from mechc.codegen.unrolled_projection import fits
from mechc.pipeline import compile_model

from .conftest import MODELS


def _states(compiled, rng) -> list[np.ndarray]:
    """Off the constraints by 1e-12 to 0.3 (positions and velocities), far off (twice the state: six
    iterations do not reach round-off), and the zero state (J = 0 for a unit norm: singular)."""
    x0 = np.asarray(compiled.initial_state, dtype=np.float64)
    states = [x0 + scale * rng.standard_normal(x0.size) for scale in (1e-12, 1e-6, 1e-3, 1e-2, 0.3) for _ in range(4)]
    return states + [2.0 * x0 + 0.1, np.zeros_like(x0), x0]


def test_the_unrolled_projection_is_the_loops_bit_for_bit(compiled_models, tmp_path, monkeypatch):
    from mechc.codegen import constraint_kernels

    unrolled = {}
    for path in sorted(MODELS.glob("*.yaml")):
        compiled = compiled_models(path.stem)
        module = compiled.module
        if compiled.kernels.has("project") and fits(module.N_POSITION_ROW, module.N_VELOCITY_ROW):
            unrolled[path.stem] = compiled
    # every shipped model that projects a quaternion attitude, and the single-constraint ones
    assert {"heavy_top", "free_rigid_body_quaternion", "projectile_ned", "pendulum_cartesian"} <= set(unrolled)
    monkeypatch.setattr(constraint_kernels, "fits", lambda h, m: False)  # the general kernel, in its own cache
    rng = np.random.default_rng(20261215)
    codes = set()
    for name, compiled in unrolled.items():
        loops = compile_model(MODELS / f"{name}.yaml", cache_dir=tmp_path)
        assert compiled.kernels.is_straight_line("project"), name
        assert not loops.kernels.is_straight_line("project") and "def project" in open(loops.module.__file__).read()
        p = np.asarray(compiled.parameter_defaults, dtype=np.float64)
        for x in _states(compiled, rng):
            a, b = x.copy(), x.copy()
            code = compiled.kernels.project(0.25, a, p)
            assert code == loops.kernels.project(0.25, b, p), (name, x)
            assert a.tobytes() == b.tobytes(), (name, x, a - b)
            codes.add(code)
    assert codes == {0, 6}  # both ends of the singularity test were taken


def test_more_rows_keep_the_loops():
    assert fits(1, 0) and fits(0, 1) and fits(1, 1)
    assert not fits(2, 0) and not fits(0, 2) and not fits(0, 0)

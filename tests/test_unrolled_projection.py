"""The ``project`` kernel of at most three position rows and three velocity rows, written out without loops
(``codegen/unrolled_projection.py``): a straight-line kernel that computes bit for bit what the loops of
the general kernel (``constraint_kernels.PROJECT``, numba's cfunc) compute, including the iterations
that stop early, the ones that do not converge, the LU's row exchanges, and the singular states (code 6)."""

from __future__ import annotations

import numpy as np

from mechc.codegen.unrolled_projection import MOST_ROWS, fits
from mechc.pipeline import compile_model

from .conftest import MODELS
from .constrained_particles import particles as _particles
from .constrained_particles import rod as _rod


def _states(compiled, rng) -> list[np.ndarray]:
    """Off the constraints by 1e-12 to 1 (positions and velocities), far off (twice the state: six
    iterations do not reach round-off), and the zero state (J = 0 for a unit norm or a rod: singular)."""
    x0 = np.asarray(compiled.initial_state, dtype=np.float64)
    scales = (1e-12, 1e-6, 1e-3, 1e-2, 0.3, 1.0)
    states = [x0 + scale * rng.standard_normal(x0.size) for scale in scales for _ in range(6)]
    # every entry scaled by 10^(-3..0): rows of very different sizes, so that the LU exchanges rows
    states += [x0 * 10.0 ** rng.uniform(-3.0, 0.0, x0.size) + 1e-3 * rng.standard_normal(x0.size) for _ in range(40)]
    return states + [2.0 * x0 + 0.1, np.zeros_like(x0), x0]


def test_the_unrolled_projection_is_the_loops_bit_for_bit(compiled_models, tmp_path, monkeypatch):
    from mechc.codegen import constraint_kernels

    written = tmp_path / "models"
    written.mkdir()
    paths = {path.stem: path for path in sorted(MODELS.glob("*.yaml"))}
    # two rods and a plane on three particles (3 rows of each kind: a 3 x 3 LU), a rod and a plane (2)
    paths["triangle"] = _particles(written, "triangle", 3, [_rod(1, 2), _rod(2, 3), "z1 - 0.1*x3"])
    paths["rod_on_a_plane"] = _particles(written, "rod_on_a_plane", 2, [_rod(1, 2), "z1"])
    unrolled = {}
    for name, path in paths.items():
        compiled = compiled_models(name) if path.parent == MODELS else compile_model(path)
        module = compiled.module
        if compiled.kernels.has("project") and fits(module.N_POSITION_ROW, module.N_VELOCITY_ROW):
            unrolled[name] = compiled
    # every shipped model that projects a quaternion attitude, the single-constraint ones, two velocity rows
    assert {"heavy_top", "free_rigid_body_quaternion", "projectile_ned", "pendulum_cartesian", "rolling_disk",
            "triangle", "rod_on_a_plane"} <= set(unrolled)  # fmt: skip
    assert (unrolled["triangle"].module.N_POSITION_ROW, unrolled["triangle"].module.N_VELOCITY_ROW) == (3, 3)
    monkeypatch.setattr(constraint_kernels, "fits", lambda h, m: False)  # the general kernel, in its own cache
    rng = np.random.default_rng(20261215)
    codes = set()
    for name, compiled in unrolled.items():
        loops = compile_model(paths[name], cache_dir=tmp_path / "loops")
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
    assert _exchanges(unrolled["triangle"], _states(unrolled["triangle"], np.random.default_rng(20261215))) >= {0, 1}


def _exchanges(compiled, states) -> set[int]:
    """The columns of the LU in which the states made the Python twin of the unrolled kernel exchange rows
    (the lines ``swap = a_<j>_0`` it ran): the comparison above covered those branches too."""
    import inspect
    import re
    import sys

    function = compiled.module.project
    lines, first = inspect.getsourcelines(function)
    sites = {first + k: int(m.group(1)) for k, line in enumerate(lines) if (m := re.fullmatch(r"\s*swap = a_(\d)_0\s*", line))}
    columns: set[int] = set()

    def trace(frame, event, _argument):
        if frame.f_code is function.__code__ and event == "line" and frame.f_lineno in sites:
            columns.add(sites[frame.f_lineno])
        return trace

    p, out = np.asarray(compiled.parameter_defaults, dtype=np.float64), np.zeros(1)
    sys.settrace(trace)
    try:
        with np.errstate(all="ignore"):
            for x in states:
                function(0.25, x.copy(), p, out)
    finally:
        sys.settrace(None)
    return columns


def test_more_rows_keep_the_loops():
    assert MOST_ROWS == 3 and fits(1, 0) and fits(0, 1) and fits(3, 3)
    assert not fits(4, 0) and not fits(0, 4) and not fits(0, 0)

"""The `tables:` section: 1-D and 2-D linear interpolation compiled into the kernels.

Each table is checked against an independent interpolation (numpy's ``interp``, scipy's
``RegularGridInterpolator``) along a trajectory that sweeps its input across and beyond the
grid, for every declared end behaviour; a CSV time series drives a mass whose velocity has a
closed form; a tabulated potential gives the harmonic oscillator's period and keeps E. CSV
problems are reported at their line and column of the CSV file, and the data is in the cache key.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from mechc.codegen.cache import content_hash
from mechc.errors import ModelError
from mechc.pipeline import compile_model, load_model
from mechc.simulate import Dopri5, Outcome

GRID = [-1.0, -0.25, 0.5, 2.0]
VALUES = [0.5, -1.0, 2.0, 1.0]
SWEEP = """\
mechc: 1
name: sweep
coordinates:
  s: {{initial: -2.0, rate: 1.0}}     # s = -2 + t sweeps the grid [-1, 2] and beyond
tables:
  f:
    input: s
    x: {grid}
    values: {values}
    outside: {outside}
  g:
    input: [s, 0.5*s - 0.2]
    x: [-1.5, 0.0, 1.0]
    y: [-1.0, -0.5, 0.5]
    values: [[1.0, 2.0, 0.0], [-1.0, 0.5, 3.0], [2.0, 2.5, -2.0]]
    outside: {outside}
lagrangian: {{kinetic: 0.5*s_dot**2}}
outputs: {{f_out: f, g_out: g}}
simulate: {{duration: 5.0, dt: 0.01, integrator: dopri5, rtol: 1.0e-12, atol: 1.0e-12}}
"""


def _model(tmp_path, text, name="model.yaml", files=None):
    for file, content in (files or {}).items():
        (tmp_path / file).write_text(content)
    path = tmp_path / name
    path.write_text(text)
    return path


def _extrapolated(x, grid, values):
    inside = np.interp(x, grid, values)
    low = values[0] + (values[1] - values[0]) * (x - grid[0]) / (grid[1] - grid[0])
    high = values[-1] + (values[-1] - values[-2]) * (x - grid[-1]) / (grid[-1] - grid[-2])
    return np.where(x < grid[0], low, np.where(x > grid[-1], high, inside))


@pytest.mark.parametrize("outside", ["clamp", "extrapolate"])
def test_one_and_two_dimensional_tables_interpolate_linearly_with_the_declared_ends(tmp_path, outside):
    path = _model(tmp_path, SWEEP.format(grid=GRID, values=VALUES, outside=outside))
    run = compile_model(path).simulate()
    assert run.outcome is Outcome.finished, run.outcome_detail
    s = run.column("s")
    np.testing.assert_allclose(s, -2.0 + run.times, atol=1e-12)
    expected = np.interp(s, GRID, VALUES) if outside == "clamp" else _extrapolated(s, np.array(GRID), np.array(VALUES))
    np.testing.assert_allclose(run.column("f_out"), expected, atol=1e-12)
    x, y = np.array([-1.5, 0.0, 1.0]), np.array([-1.0, -0.5, 0.5])
    z = np.array([[1.0, 2.0, 0.0], [-1.0, 0.5, 3.0], [2.0, 2.5, -2.0]])
    points = np.column_stack([s, 0.5 * s - 0.2])
    if outside == "clamp":
        points = np.column_stack([np.clip(points[:, 0], x[0], x[-1]), np.clip(points[:, 1], y[0], y[-1])])
    bilinear = RegularGridInterpolator((x, y), z, method="linear", bounds_error=False, fill_value=None)
    np.testing.assert_allclose(run.column("g_out"), bilinear(points), atol=1e-12)
    assert s.min() < GRID[0] and s.max() > GRID[-1]  # both ends were left


def test_an_error_table_stops_the_run_where_its_input_leaves_the_grid(tmp_path):
    text = SWEEP.format(grid=GRID, values=VALUES, outside="error").replace("initial: -2.0", "initial: -0.5")
    run = compile_model(_model(tmp_path, text)).simulate()
    # s = -0.5 + t leaves g's first grid [-1.5, 1] at t = 1.5, before f's [-1, 2] at t = 2.5
    assert run.outcome is Outcome.stop_condition and run.outcome_detail.endswith("`g_outside`")
    assert run.times[-1] == pytest.approx(1.5, abs=1e-9)


def test_a_start_outside_an_error_table_is_refused_at_its_input(tmp_path):
    path = _model(tmp_path, SWEEP.format(grid=GRID, values=VALUES, outside="error"))
    with pytest.raises(ModelError, match="the run starts outside table `f`: its input `s` is not in"):
        compile_model(path)


FORCED = """\
mechc: 1
name: forced
parameters: {{m: 2.0}}
coordinates: {{x: {{initial: 0.0, rate: 0.0}}}}
tables:
  push:
    input: t
    file: {file}
    columns: [time, force]
    outside: clamp
inputs: {{F: push}}
lagrangian: {{kinetic: 0.5*m*x_dot**2}}
forces: {{x: F}}
simulate: {{duration: 3.0, dt: 0.05, integrator: dopri5, rtol: 1.0e-12, atol: 1.0e-12, max_step: 0.05}}
"""
TENT = "time,force\n# a tent of height 4 N on [0, 2] s\n0,0\n1,4\n2,0\n"


def test_a_csv_time_series_drives_the_model(tmp_path):
    """F(t) = 4t on [0, 1], 4(2 − t) on [1, 2], 0 after (clamped): m v = ∫F dt = 2t², 4 − 2(2 − t)², 4."""
    run = compile_model(_model(tmp_path, FORCED.format(file="push.csv"), files={"push.csv": TENT})).simulate()
    t, v = run.times, run.column("x_dot")
    momentum = np.where(t <= 1, 2 * t**2, np.where(t <= 2, 4 - 2 * (2 - t) ** 2, 4.0))
    np.testing.assert_allclose(2.0 * v, momentum, atol=1e-9)
    np.testing.assert_allclose(run.column("F"), np.interp(t, [0, 1, 2], [0, 4, 0]), atol=1e-12)


def test_the_csv_content_is_in_the_cache_key(tmp_path):
    path = _model(tmp_path, FORCED.format(file="push.csv"), files={"push.csv": TENT})
    first = content_hash(load_model(path))
    assert content_hash(load_model(path)) == first
    (tmp_path / "push.csv").write_text(TENT.replace("1,4", "1,5"))
    assert content_hash(load_model(path)) != first


@pytest.mark.parametrize(
    ("content", "line", "column", "message"),
    [
        ("time,force\n0,0\n1,4,7\n2,0\n", 3, 5, "this row has 3 cells, the header 2"),
        ("time,force\n0,0\n1,four\n2,0\n", 3, 3, "the table value `four` is not a number"),
        ("time,force\n0,0\n1,inf\n2,0\n", 3, 3, "the table value `inf` is not finite"),
        ("time,force\n0,0\n2,4\n1,0\n", 4, 1, "the `x` grid is not strictly increasing: 1 after 2"),
    ],
)
def test_bad_csv_values_are_reported_at_their_line_and_column(tmp_path, content, line, column, message):
    path = _model(tmp_path, FORCED.format(file="push.csv"), files={"push.csv": content})
    with pytest.raises(ModelError) as raised:
        load_model(path)
    (diagnostic,) = [d for d in raised.value.diagnostics if message in d.message]
    assert diagnostic.span.file.endswith("push.csv") and (diagnostic.span.line, diagnostic.span.column) == (line, column)
    assert diagnostic.format().startswith(f"{tmp_path / 'push.csv'}:{line}:{column}: error:")


def test_an_unknown_column_is_reported_at_the_columns_list(tmp_path):
    path = _model(tmp_path, FORCED.format(file="push.csv").replace("[time, force]", "[time, thrust]"),
                  files={"push.csv": TENT})  # fmt: skip
    with pytest.raises(ModelError, match="the table file `push.csv` has no column `thrust`") as raised:
        load_model(path)
    assert "`time`, `force`" in raised.value.diagnostics[0].hint


@pytest.mark.parametrize("name", ["/etc/passwd", "sub/../../x.csv", "link.csv"])
def test_a_table_file_must_stay_in_the_model_folder(tmp_path, name):
    outside = tmp_path / "outside.csv"
    outside.write_text(TENT)
    folder = tmp_path / "model"
    folder.mkdir()
    os.symlink(outside, folder / "link.csv")
    path = _model(folder, FORCED.format(file=name))
    with pytest.raises(ModelError, match="cannot read the table file"):
        load_model(path)


POTENTIAL = """\
mechc: 1
name: tabulated_spring
parameters: {{m: 1.0}}
coordinates: {{x: {{initial: 1.0, rate: 0.0}}}}
tables:
  spring_energy:                  # V = k x²/2 with k = 4 N/m, sampled
    input: x
    x: {grid}
    values: {values}
    outside: extrapolate
lagrangian: {{kinetic: 0.5*m*x_dot**2, potential: spring_energy}}
simulate:
  duration: 3.2
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-12
  atol: 1.0e-14
  max_step: 0.002
  stop_when: [{{name: turned, expression: x_dot, direction: rising}}]
"""


def test_a_tabulated_potential_is_differentiated_into_its_force(tmp_path):
    """V from 31 samples of 2x² (every 0.1 m) is piecewise linear, V = V_k + b_k (x − x_k): the force −dV/dx is the
    slope −b_k, and the half period from rest at x = 0.95 to x = −0.95 has the closed form
    Σ_k √m (√w_k − √w_(k+1))/b_k, w = 2(E − V) at the segment ends; E is conserved."""
    grid = [round(-1.5 + 0.1 * k, 10) for k in range(31)]
    values = [2.0 * g * g for g in grid]
    text = POTENTIAL.format(grid=grid, values=values).replace("initial: 1.0", "initial: 0.95")
    run = compile_model(_model(tmp_path, text)).simulate()
    assert run.outcome is Outcome.stop_condition
    start = 0.95  # between grid points: the turning points ±0.95 are not where the force jumps
    energy_level = float(np.interp(start, grid, values))
    points = [-start] + [g for g in grid if -start < g < start] + [start]
    half_period = 0.0
    for a, b in zip(points[:-1], points[1:]):  # time across each piece of a segment, from x = −0.95 to 0.95
        slope = (np.interp(b, grid, values) - np.interp(a, grid, values)) / (b - a)
        w0, w1 = 2 * (energy_level - np.interp(a, grid, values)), 2 * (energy_level - np.interp(b, grid, values))
        half_period += abs(math.sqrt(max(w0, 0.0)) - math.sqrt(max(w1, 0.0))) / abs(slope)
    assert abs(half_period / (math.pi / 2) - 1) > 1e-3  # the chords shift it visibly from π√(m/k)/... = π/2
    assert run.outcome_time == pytest.approx(half_period, rel=1e-9)  # x_dot turns from − to + at x = −0.95
    energy = run.column("E")
    # The force jumps at each of the 20 grid points crossed, where dopri5's local error is of low order.
    np.testing.assert_allclose(energy, energy[0], rtol=1e-9)


def test_tables_need_a_declared_end_behaviour_and_a_grid(tmp_path):
    text = SWEEP.format(grid=GRID, values=VALUES, outside="clamp").replace("    outside: clamp\n  g:", "  g:", 1)
    with pytest.raises(ModelError, match="missing required field `outside` in table `f`"):
        load_model(_model(tmp_path, text))


def test_a_long_time_series_is_looked_up_by_the_compiled_helper(tmp_path):
    """1000 samples of F = 4t − 3t² (clamped after 3 s), looked up by the compiled helper: F agrees with numpy's interp
    and m v with the exact integral of the chords between the samples."""
    times = np.linspace(0.0, 3.0, 1000)
    csv = "time,force\n" + "".join(f"{float(t)!r},{float(4 * t - 3 * t * t)!r}\n" for t in times)
    path = _model(tmp_path, FORCED.format(file="long.csv").replace("duration: 3.0", "duration: 4.0"),
                  files={"long.csv": csv})  # fmt: skip
    compiled = compile_model(path)
    assert "_table_push" in compiled.module.__dict__  # the helper, not 1000 conditionals
    run = compiled.simulate()
    t = run.times
    np.testing.assert_allclose(run.column("F"), np.interp(t, times, 4 * times - 3 * times**2), atol=1e-12)
    samples = 4 * times - 3 * times**2
    cumulative = np.concatenate([[0.0], np.cumsum(np.diff(times) * (samples[1:] + samples[:-1]) / 2)])
    k = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
    d, h = np.minimum(t, 3.0) - times[k], times[k + 1] - times[k]
    interpolant = cumulative[k] + samples[k] * d + (samples[k + 1] - samples[k]) * d * d / (2 * h)  # ∫ of the chords
    exact = interpolant + samples[-1] * np.maximum(t - 3.0, 0.0)  # F(3) = −15 held after the last sample
    # dopri5 steps over many kinks of F (one every 3 ms): 3.6e-8 measured near t = 2, 1e-12 elsewhere.
    np.testing.assert_allclose(2.0 * run.column("x_dot"), exact, rtol=0, atol=1e-7)
    smooth = np.where(t <= 3, 2 * t**2 - t**3, -9 - 15 * (t - 3))  # ∫(4t − 3t²) dt: the chords sit below it
    assert 1e-6 < np.abs(2.0 * run.column("x_dot") - smooth).max() < 2e-5  # by ~h² |F''| t / 12


def test_a_large_two_dimensional_table_matches_scipy(tmp_path):
    x, y = np.linspace(-1.5, 1.0, 8), np.linspace(-1.0, 0.5, 9)
    z = np.cos(3 * x)[:, None] * np.sin(2 * y)[None, :] + x[:, None]
    text = SWEEP.format(grid=GRID, values=VALUES, outside="extrapolate")
    text = text.replace("x: [-1.5, 0.0, 1.0]", f"x: {x.tolist()}").replace("y: [-1.0, -0.5, 0.5]", f"y: {y.tolist()}")
    text = text.replace("values: [[1.0, 2.0, 0.0], [-1.0, 0.5, 3.0], [2.0, 2.5, -2.0]]", f"values: {z.tolist()}")
    compiled = compile_model(_model(tmp_path, text))
    assert "_table_g" in compiled.module.__dict__ and "_table_f" not in compiled.module.__dict__  # 72 values vs 4
    run = compiled.simulate()
    s = run.column("s")
    bilinear = RegularGridInterpolator((x, y), z, method="linear", bounds_error=False, fill_value=None)
    np.testing.assert_allclose(run.column("g_out"), bilinear(np.column_stack([s, 0.5 * s - 0.2])), atol=1e-12)


def test_a_large_table_in_a_potential_is_refused_for_want_of_a_derivative(tmp_path):
    grid = [round(-1.5 + 0.01 * k, 10) for k in range(301)]  # 301 values: a helper, without a derivative
    text = POTENTIAL.format(grid=grid, values=[2.0 * g * g for g in grid])
    with pytest.raises(ModelError, match="the derivative of the table `spring_energy`"):
        compile_model(_model(tmp_path, text))


def test_a_two_dimensional_table_file_is_a_grid(tmp_path):
    """First row: a corner cell, then the y grid; each further row: its x, then one value per y."""
    grid = "s \\ u,-1.0,-0.5,0.5\n-1.5,1.0,2.0,0.0\n0.0,-1.0,0.5,3.0\n1.0,2.0,2.5,-2.0\n"
    text = SWEEP.format(grid=GRID, values=VALUES, outside="extrapolate")
    text = text.replace("""    x: [-1.5, 0.0, 1.0]
    y: [-1.0, -0.5, 0.5]
    values: [[1.0, 2.0, 0.0], [-1.0, 0.5, 3.0], [2.0, 2.5, -2.0]]
""", "    file: grid.csv\n")
    run = compile_model(_model(tmp_path, text, files={"grid.csv": grid})).simulate()
    s = run.column("s")
    z = np.array([[1.0, 2.0, 0.0], [-1.0, 0.5, 3.0], [2.0, 2.5, -2.0]])
    bilinear = RegularGridInterpolator((np.array([-1.5, 0.0, 1.0]), np.array([-1.0, -0.5, 0.5])), z,
                                       method="linear", bounds_error=False, fill_value=None)  # fmt: skip
    np.testing.assert_allclose(run.column("g_out"), bilinear(np.column_stack([s, 0.5 * s - 0.2])), atol=1e-12)
    (tmp_path / "grid.csv").write_text(grid.replace("0.0,-1.0,0.5,3.0", "0.0,-1.0,0.5"))
    with pytest.raises(ModelError, match="this row has 3 cells, the header 4") as raised:
        load_model(tmp_path / "model.yaml")
    assert raised.value.diagnostics[0].span.line == 3

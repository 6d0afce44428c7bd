"""Possible and impossible mass properties of bodies (notes §3.5, eqs. 3.35–3.44).

Inertias of real mass distributions (point clouds, flat ones, collinear ones) pass the check,
at rounding, also when moved to another point with the parallel axis theorem (3.42); a
negative moment, a triangle inequality broken or a negative mass is a located error at
validation (default parameters) and before a run (the run's parameters and initial state).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mechc.errors import ModelError
from mechc.schema.mass_properties import inertia_problem, symmetric_eigenvalues
from mechc.source import load_source_text
from mechc.schema import validate

MODELS = Path(__file__).parent.parent / "models"


def _cloud_inertia(points: np.ndarray, masses: np.ndarray) -> np.ndarray:
    """I_C = Σ m (rᵀr 𝟙 − r rᵀ) about the centre of mass of point masses (3.35)."""
    r = points - masses @ points / masses.sum()
    return sum(m * (v @ v * np.eye(3) - np.outer(v, v)) for m, v in zip(masses, r))


def test_jacobi_eigenvalues_match_lapack():
    rng = np.random.default_rng(7)
    matrices = [rng.normal(size=(3, 3)) for _ in range(200)]
    matrices = [a + a.T for a in matrices] + [np.diag([0.0, 1.0, 1.0]), np.zeros((3, 3)), np.eye(3) * 1e-20]
    rotation = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    matrices.append(rotation @ np.diag([2.0, 2.0, 5.0]) @ rotation.T)  # a repeated eigenvalue, not diagonal
    for a in matrices:
        expected = np.linalg.eigvalsh(a)
        np.testing.assert_allclose(symmetric_eigenvalues(a.tolist()), expected, rtol=0,
                                   atol=4e-15 * max(np.max(np.abs(expected)), 1e-300))  # fmt: skip


@pytest.mark.parametrize("kind", ["solid", "flat", "rod", "point"])
def test_inertias_of_mass_distributions_pass(kind):
    """Random clouds of positive point masses; flat ones (z = 0: I1 + I2 = I3) and collinear ones (I1 = 0,
    I2 = I3) sit on the boundary and pass at rounding, also after a random rotation of the body frame."""
    rng = np.random.default_rng({"solid": 1, "flat": 2, "rod": 3, "point": 4}[kind])
    for _ in range(200):
        n = {"solid": 6, "flat": 5, "rod": 4, "point": 1}[kind]
        points = rng.normal(size=(n, 3)) * rng.uniform(0.01, 10.0, size=3)
        if kind == "flat":
            points[:, 2] = 0.0
        elif kind == "rod":
            points[:, 1:] = 0.0
        rotation = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        inertia = rotation @ _cloud_inertia(points, rng.uniform(0.1, 5.0, size=n)) @ rotation.T
        assert inertia_problem(inertia.tolist()) is None, np.linalg.eigvalsh(inertia)


def test_triangle_slack_is_twice_the_second_moment():
    """I1 + I2 − I3 = 2 ∫ z² dm in the principal axes: a cloud at height ±h above its plane has slack 2 m h²."""
    points = np.array([[1.0, 0, 0.1], [-1.0, 0, 0.1], [0, 2.0, -0.1], [0, -2.0, -0.1]])  # principal axes x, y, z
    low, middle, high = symmetric_eigenvalues(_cloud_inertia(points, np.ones(4)).tolist())
    assert low + middle - high == pytest.approx(2 * 4 * 0.1**2, rel=1e-12)


@pytest.mark.parametrize(
    ("moments", "what"),
    [
        ([-0.01, 0.02, 0.02], "not positive semi-definite"),
        ([1.0, 1.0, 3.0], "breaks the triangle inequality I1 + I2 >= I3"),
        ([1.0, 1.0, 2.0 + 1e-6], "breaks the triangle inequality"),
        ([0.0, 0.0, 1.0], "breaks the triangle inequality"),  # a "rod" with one moment only
    ],
)
def test_impossible_moments_are_refused(moments, what):
    problem = inertia_problem(np.diag(moments).tolist())
    assert problem is not None and what in problem[0]


def test_parallel_axis_rounding_is_no_violation():
    """A rod along x (I_C = diag(0, m L²/12, m L²/12)) given about a joint at −(L/2, d, 0) from its centre
    (eq. 3.42 by hand: moments [m d², m L²/3, m L²/3 + m d²], product Ixy = m L d/2): moved back, I_C's zero
    moment comes out as rounding of m |r|²-sized terms, which the tolerance accepts (exact arithmetic is on the
    boundary)."""
    rng = np.random.default_rng(11)
    for _ in range(100):
        m, L, d = rng.uniform(0.1, 10.0), rng.uniform(0.1, 10.0), rng.uniform(0.1, 10.0)
        text = _body_model(inertia="{about: origin, moments: [m*d**2, m*L**2/3, m*L**2/3 + m*d**2], "
                                   "products: [m*L*d/2, 0, 0]}",
                           centre="[L/2, d, 0]", parameters=f"{{m: {m!r}, L: {L!r}, d: {d!r}}}")  # fmt: skip
        validate(load_source_text(text, file="rod.yaml"))


def _body_model(*, inertia: str, centre: str = "[0, 0, 0]", parameters: str = "{m: 1.0}", coordinate: str = "q",
                mass: str = "m") -> str:  # fmt: skip
    return f"""\
mechc: 1
name: one_body
parameters: {parameters}
coordinates: {{q: 0.5}}
bodies:
  body:
    joint: {{type: revolute, axis: [0, 0, 1], coordinate: {coordinate}}}
    mass: {mass}
    centre_of_mass: {centre}
    inertia: {inertia}
simulate: {{duration: 0.1, dt: 0.01}}
"""


def _refused(text: str) -> ModelError:
    with pytest.raises(ModelError) as raised:
        validate(load_source_text(text, file="body.yaml"))
    return raised.value


def test_a_shipped_model_with_an_impossible_edit_is_refused_at_its_inertia():
    """planar_manipulator's rod link2 [0, I, I] is on the boundary; doubling one moment breaks I1 + I2 >= I3."""
    text = (MODELS / "planar_manipulator.yaml").read_text()
    edited = text.replace("moments: [0, m2*l2**2/12, m2*l2**2/12]", "moments: [0, m2*l2**2/12, m2*l2**2/6]")
    assert edited != text
    error = _refused(edited)
    (diagnostic,) = error.diagnostics
    assert "the inertia of `link2` about its centre of mass breaks the triangle inequality" in diagnostic.message
    assert diagnostic.span.line == next(k for k, line in enumerate(edited.splitlines(), 1) if "m2*l2**2/6" in line)


def test_constant_symmetric_entries_of_other_spelling_are_accepted():
    """`0.5` and `1/2` are one number: the symmetry check compares constants by value."""
    validate(load_source_text(_body_model(inertia="{about: centre_of_mass, matrix: [[2, 0.5, 0], [1/2, 2, 0], "
                                                  "[0, 0, 3]]}"), file="body.yaml"))  # fmt: skip


def test_an_indefinite_full_matrix_is_refused_at_the_matrix():
    error = _refused(_body_model(inertia="{about: centre_of_mass, matrix: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}"))
    assert "is not positive semi-definite: its principal moments are -1, 1, 3" in error.diagnostics[0].message
    assert "Ixy² <= Ixx Iyy" in error.diagnostics[0].hint


def test_an_inertia_of_the_coordinates_is_checked_at_the_initial_state(tmp_path):
    """I_zz = 1 − q is unknown at validation (it moves with q) and negative at q0 = 1.5: refused before a run."""
    from mechc.pipeline import compile_model

    text = _body_model(inertia="{about: centre_of_mass, moments: [1, 1, 1 - q]}").replace("q: 0.5", "q: 1.5")
    validate(load_source_text(text, file="body.yaml"))  # depends on q: not checked at validation
    path = tmp_path / "body.yaml"
    path.write_text(text)
    with pytest.raises(ModelError) as raised:
        compile_model(path)
    assert "not positive semi-definite: its principal moments are -0.5, 1, 1" in str(raised.value)


@pytest.fixture(scope="module")
def plate(tmp_path_factory):
    """A plate with moments of parameters (1, 1, 1.5 at the defaults: possible)."""
    from mechc.pipeline import compile_model

    path = tmp_path_factory.mktemp("plate") / "plate.yaml"
    path.write_text(_body_model(inertia="{about: centre_of_mass, moments: [Ix, Iy, Iz]}",
                                parameters="{m: 1.0, Ix: 1.0, Iy: 1.0, Iz: 1.5}"))  # fmt: skip
    return compile_model(path)


def test_run_parameters_that_break_the_triangle_inequality_are_refused(plate):
    assert plate.simulate(parameters={"Iz": 2.0}, duration=0.05).outcome.ok  # I1 + I2 = I3: a flat plate
    with pytest.raises(ModelError) as raised:
        plate.simulate(parameters={"Iz": 3.0})
    (diagnostic,) = raised.value.diagnostics
    assert "breaks the triangle inequality I1 + I2 >= I3 of principal moments: 1, 1, 3" in diagnostic.message
    assert "with this run's Iz = 3" in diagnostic.message
    line = plate.model.source.text.splitlines()[diagnostic.span.line - 1]
    assert line[diagnostic.span.column - 1:].startswith("[Ix, Iy, Iz]")  # the `moments` of the file


def test_set_of_a_negative_mass_exits_2_with_the_located_message(plate):
    from typer.testing import CliRunner

    from mechc.cli import app

    path = Path(plate.model.source.file)
    result = CliRunner().invoke(app, ["simulate", str(path), "--set", "m=-2", "--no-rrd", "-q"])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    assert f"{path}:8:11:" in result.output and "the mass of `body` is negative (-2), with this run's m = -2" in result.output


def test_a_run_started_at_the_euler_singularity_is_refused(compiled_models):
    """The model's own start is checked at compile time; a start given to the run is checked before it."""
    compiled = compiled_models("free_rigid_body")
    with pytest.raises(ModelError, match="starts at the Euler-angle singularity"):
        compiled.simulate(initial_state={"theta": math.pi / 2 - 2e-4})
    assert compiled.simulate(initial_state={"theta": math.pi / 2 - 2e-3}, duration=0.01).outcome.ok

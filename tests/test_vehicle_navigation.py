"""A `vehicle:` in a NED world with a geodetic origin (issue #12 item 5, notes §2.17).

The vehicle is the tracked body ``vehicle``: its states x, y, z (north, east, down) get WGS-84 latitude,
longitude, height and ECEF columns, checked against pymap3d to 1e-9 deg / 1e-6 m. The recording draws it
in 3D with ``ViewCoordinates.FRD``: its logged pose is (x, y, z) and a rotation equal to R_z(ψ) R_y(θ) R_x(φ)
of the logged ZYX angles (an independent route from the quaternion states), its shape the solid ellipsoid
of its inertia, and its track on the map.
"""

from __future__ import annotations

import numpy as np
import pyarrow as pa
import pytest

from mechc.errors import ModelError
from mechc.log import write_rrd
from mechc.log.table import table_columns
from mechc.pipeline import compile_model
from mechc.schema import validate
from mechc.source import load_source_text

from .test_log_rrd import read_entity

pm = pytest.importorskip("pymap3d")
DEGREES = 1e-9
METRES = 1e-6

# A tumbling, coasting ellipsoid: semi-axes (3, 2, 1) m, m = 5 kg -> I_C = m (b² + c², a² + c², a² + b²) / 5
# = diag(5, 10, 13), its centre 0.2 m ahead of B: I_B = I_C + m (rᵀr 𝟙 − r rᵀ) = diag(5, 10.2, 13.2) (eq. 3.42).
TUMBLER = """\
mechc: 1
name: tumbler
parameters: {m: 5.0}
vehicle:
  mass: m
  centre_of_mass: [0.2, 0, 0]
  inertia: [5.0, 10.2, 13.2]
  initial: {x: 10.0, y: -4.0, z: -50.0, u: 30.0, v: 20.0, w: -5.0, p: 0.3, q: 1.1, r: 0.4, psi: 0.5}
navigation:
  origin: {latitude: 63.4305, longitude: 10.3951, height: 12.0}
simulate: {duration: 20.0, dt: 0.05}
"""


def _rotation_zyx(phi, theta, psi):
    """R_z(ψ) R_y(θ) R_x(φ) by multiplying the three elementary rotations (eqs. 2.57-2.64)."""
    c, s = np.cos, np.sin
    Rx = np.array([[1, 0, 0], [0, c(phi), -s(phi)], [0, s(phi), c(phi)]])
    Ry = np.array([[c(theta), 0, s(theta)], [0, 1, 0], [-s(theta), 0, c(theta)]])
    Rz = np.array([[c(psi), -s(psi), 0], [s(psi), c(psi), 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def _rotation_of_xyzw(q):
    x, y, z, w = np.asarray(q, dtype=np.float64) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])  # fmt: skip


@pytest.fixture(scope="module")
def tumbler():
    compiled = compile_model(validate(load_source_text(TUMBLER, file="tumbler.yaml")))
    return compiled, compiled.simulate()


def test_the_vehicle_gets_geodetic_columns_of_its_ned_position(tumbler):
    compiled, run = tumbler
    columns = table_columns(run, model=compiled)
    o = compiled.model.navigation
    x, y, z = run.column("x"), run.column("y"), run.column("z")
    assert np.ptp(x) > 100 and np.ptp(y) > 10 and np.ptp(z) > 10  # it really travels (its ν turns as it tumbles)
    lat, lon, h = pm.ned2geodetic(x, y, z, o.latitude, o.longitude, o.height)
    np.testing.assert_allclose(columns["vehicle.latitude"], lat, rtol=0, atol=DEGREES)
    np.testing.assert_allclose(columns["vehicle.longitude"], lon, rtol=0, atol=DEGREES)
    np.testing.assert_allclose(columns["vehicle.height"], h, rtol=0, atol=METRES)
    for key, theirs in zip(("ecef_x", "ecef_y", "ecef_z"), pm.ned2ecef(x, y, z, o.latitude, o.longitude, o.height)):
        np.testing.assert_allclose(columns[f"vehicle.{key}"], theirs, rtol=0, atol=METRES)
    assert columns["vehicle.height"][0] == pytest.approx(12.0 + 50.0, abs=1e-3)  # z = -50: 50 m up


def test_the_recording_draws_the_vehicle_at_its_pose_in_ned_and_its_track_on_a_map(tumbler, tmp_path, monkeypatch):
    pytest.importorskip("rerun")
    from rerun.chunk import RrdReader

    monkeypatch.delenv("RERUN", raising=False)
    compiled, run = tumbler
    reader = RrdReader(write_rrd(run, tmp_path / "tumbler.rrd", model=compiled))
    coordinates = read_entity(reader, "/world", static=True)["ViewCoordinates:xyz"].to_pylist()[-1]
    assert list(np.ravel(coordinates)) == [5, 3, 2]  # Forward, Right, Down: x north, y east, z down (FRD)
    poses = read_entity(reader, "/world/vehicle", static=False).sort_by("step")
    steps = np.array(poses["step"].to_pylist())
    translations = np.array([row[0] for row in poses["Transform3D:translation"].to_pylist()])
    quaternions = np.array([row[0] for row in poses["Transform3D:quaternion"].to_pylist()])
    np.testing.assert_array_equal(steps, np.arange(len(run.times)))
    ned = np.column_stack([run.column("x"), run.column("y"), run.column("z")])
    np.testing.assert_allclose(translations, ned, rtol=1e-7, atol=1e-6)  # (stored as float32)
    phi, theta, psi = run.column("phi"), run.column("theta"), run.column("psi")
    assert np.ptp(phi) > 1.0 and np.ptp(psi) > 1.0  # it tumbles
    for k in range(0, len(steps), 7):
        np.testing.assert_allclose(_rotation_of_xyzw(quaternions[k]), _rotation_zyx(phi[k], theta[k], psi[k]),
                                   atol=1e-6)  # fmt: skip
    shape = read_entity(reader, "/world/vehicle/shape", static=True)
    half = np.ravel(shape["Ellipsoids3D:half_sizes"].to_pylist()[-1])
    Q = _rotation_of_xyzw(np.ravel(shape["Ellipsoids3D:quaternions"].to_pylist()[-1]))
    np.testing.assert_allclose(Q @ np.diag(half**2) @ Q.T, np.diag([9.0, 4.0, 1.0]), atol=1e-5)  # axes 3, 2, 1 m
    np.testing.assert_allclose(np.ravel(shape["Ellipsoids3D:centers"].to_pylist()[-1]), [0.2, 0, 0], atol=1e-7)
    path = read_entity(reader, "/world/paths/vehicle", static=True)["LineStrips3D:strips"].to_pylist()[-1][0]
    np.testing.assert_allclose(np.array(path), ned, rtol=1e-7, atol=1e-5)
    columns = table_columns(run, model=compiled)
    track = read_entity(reader, "/map/vehicle/track", static=True)["GeoLineStrings:line_strings"].to_pylist()[-1][0]
    np.testing.assert_allclose(np.array(track)[:, 0], columns["vehicle.latitude"], atol=1e-12)
    np.testing.assert_allclose(np.array(track)[:, 1], columns["vehicle.longitude"], atol=1e-12)
    assert "GeoPoints:positions" in read_entity(reader, "/map/vehicle", static=False).column_names
    [blueprint] = reader.blueprints()
    names = set()
    for chunk in reader.stream(store=blueprint).to_chunks():
        table = pa.Table.from_batches([chunk.to_record_batch()])
        if "ViewBlueprint:class_identifier" in table.column_names:
            names.update(str(v[0]) for v in table["ViewBlueprint:class_identifier"].to_pylist() if v)
    assert "Map" in names and "3D" in names, names


def test_the_ellipsoid_of_a_rotated_inertia_lies_along_its_principal_axes():
    from mechc.log.rerun_vehicle import inertia_ellipsoid

    c, s = np.cos(0.7), np.sin(0.7)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.array([[1, 0, 0], [0, c, s], [0, -s, c]])
    inertia = R @ np.diag([5.0, 10.0, 13.0]) @ R.T  # products of inertia: the ellipsoid (3, 2, 1) turned by R
    half, axes = inertia_ellipsoid(5.0, inertia)
    assert np.linalg.det(axes) == pytest.approx(1.0)
    np.testing.assert_allclose(axes @ np.diag(half**2) @ axes.T, R @ np.diag([9.0, 4.0, 1.0]) @ R.T, atol=1e-12)


def test_a_vehicle_without_navigation_is_still_drawn_in_ned(tmp_path, monkeypatch):
    pytest.importorskip("rerun")
    from rerun.chunk import RrdReader

    monkeypatch.delenv("RERUN", raising=False)
    text = TUMBLER.replace("navigation:\n  origin: {latitude: 63.4305, longitude: 10.3951, height: 12.0}\n", "")
    compiled = compile_model(validate(load_source_text(text, file="tumbler.yaml")))
    run = compiled.simulate(duration=1.0)
    assert not any(k.startswith("vehicle.") for k in table_columns(run, model=compiled))
    reader = RrdReader(write_rrd(run, tmp_path / "plain.rrd", model=compiled))
    coordinates = read_entity(reader, "/world", static=True)["ViewCoordinates:xyz"].to_pylist()[-1]
    assert list(np.ravel(coordinates)) == [5, 3, 2]
    assert len(read_entity(reader, "/world/vehicle", static=False)) > 0


def test_navigation_bodies_with_a_vehicle_are_refused_where_written():
    text = TUMBLER.replace("height: 12.0}\n", "height: 12.0}\n  bodies: [hull]\n")
    with pytest.raises(ModelError, match="a `vehicle:` model has none") as e:
        validate(load_source_text(text, file="tumbler.yaml"))
    (diagnostic,) = e.value.diagnostics
    assert diagnostic.span.line == 11 and "the vehicle itself is tracked" in diagnostic.hint


def test_the_naval_vessel_sails_north_north_east_in_the_kattegat_rolled_and_yawed(compiled_models, tmp_path,
                                                                                    monkeypatch):
    """4-DOF (Euler φ, ψ; θ = 0, z = 0): the pose is R_z(ψ) R_x(φ); the track heads ψ_d = 20° east of north."""
    pytest.importorskip("rerun")
    from rerun.chunk import RrdReader

    monkeypatch.delenv("RERUN", raising=False)
    compiled = compiled_models("naval_vessel_4dof")
    run = compiled.simulate(duration=200.0)
    columns = table_columns(run, model=compiled)
    o = compiled.model.navigation
    assert (o.latitude, o.longitude) == (56.7, 11.9)
    x, y = run.column("x"), run.column("y")
    lat, lon, h = pm.ned2geodetic(x, y, np.zeros_like(x), o.latitude, o.longitude, o.height)
    np.testing.assert_allclose(columns["vehicle.latitude"], lat, rtol=0, atol=DEGREES)
    np.testing.assert_allclose(columns["vehicle.longitude"], lon, rtol=0, atol=DEGREES)
    np.testing.assert_allclose(columns["vehicle.height"], h, rtol=0, atol=METRES)
    # The last 50 s on the settled heading: the track's bearing on the map is ψ_d = 20° (to 0.5°).
    late = run.times >= 150.0
    north = np.radians(np.ptp(columns["vehicle.latitude"][late])) * 6.36e6  # metres per radian here (~N + h)
    east = np.radians(np.ptp(columns["vehicle.longitude"][late])) * 6.39e6 * np.cos(np.radians(o.latitude))
    assert np.degrees(np.arctan2(east, north)) == pytest.approx(20.0, abs=0.5)
    reader = RrdReader(write_rrd(run, tmp_path / "vessel.rrd", model=compiled))
    poses = read_entity(reader, "/world/vehicle", static=False).sort_by("step")
    quaternions = np.array([row[0] for row in poses["Transform3D:quaternion"].to_pylist()])
    phi, psi = run.column("phi"), run.column("psi")
    assert np.abs(phi).max() > np.radians(0.4)  # it heels in the turn
    shape = read_entity(reader, "/world/vehicle/shape", static=True)
    half = np.ravel(shape["Ellipsoids3D:half_sizes"].to_pylist()[-1])
    Q = _rotation_of_xyzw(np.ravel(shape["Ellipsoids3D:quaternions"].to_pylist()[-1]))
    longest = Q[:, np.argmax(half)]
    assert abs(longest[0]) > 0.99 and 2 * half.max() == pytest.approx(48.66, abs=0.01)  # along x: the ship is 51.5 m
    for k in range(0, len(quaternions), 97):
        np.testing.assert_allclose(_rotation_of_xyzw(quaternions[k]), _rotation_zyx(phi[k], 0.0, psi[k]), atol=1e-6)

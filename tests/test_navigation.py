"""Navigation frames (notes §2.17): NED positions to ECEF and WGS-84 latitude, longitude and height.

``mechc.kinematics.geodetic`` (eqs. 2.113–2.114) is checked against pymap3d, an independent
implementation, to 1e-9 degrees and 1e-6 m over positions up to 100 km from the origin, at origins
from the equator to near the poles; ``models/projectile_ned.yaml`` (a ball thrown in a NED world) follows
its closed-form parabola and gets geodetic columns and a map track, with the 3D view in NED (z down).
"""

from __future__ import annotations

import math

import numpy as np
import pyarrow as pa
import pytest

from mechc.errors import ModelError
from mechc.kinematics.geodetic import (GeodeticOrigin, ecef_to_geodetic, geodetic_columns, geodetic_to_ecef,
                                       ned_rotation)  # fmt: skip
from mechc.log import write_rrd
from mechc.log.table import table_columns
from mechc.pipeline import load_model

from .conftest import MODELS
from .test_log_rrd import read_entity

pm = pytest.importorskip("pymap3d")
DEGREES = 1e-9  # the bounds
METRES = 1e-6
ORIGINS = [GeodeticOrigin(63.4305, 10.3951, 12.0), GeodeticOrigin(0.0, -75.0, -30.0),
           GeodeticOrigin(-33.9, 151.2, 500.0), GeodeticOrigin(89.5, 170.0, 3000.0)]  # fmt: skip


@pytest.mark.parametrize("origin", ORIGINS, ids=lambda o: f"lat{o.latitude}")
def test_ned_to_geodetic_and_ecef_agree_with_pymap3d(origin):
    rng = np.random.default_rng(12)
    north, east = rng.uniform(-1e5, 1e5, (2, 2000))
    down = rng.uniform(-1.2e4, 2e3, 2000)
    ours = geodetic_columns(north, east, down, origin)
    lat, lon, h = pm.ned2geodetic(north, east, down, origin.latitude, origin.longitude, origin.height)
    x, y, z = pm.ned2ecef(north, east, down, origin.latitude, origin.longitude, origin.height)
    np.testing.assert_allclose(ours["latitude"], lat, rtol=0, atol=DEGREES)
    longitude_error = (ours["longitude"] - lon + 180.0) % 360.0 - 180.0
    assert np.abs(longitude_error).max() <= DEGREES
    np.testing.assert_allclose(ours["height"], h, rtol=0, atol=METRES)
    for k, theirs in zip(("ecef_x", "ecef_y", "ecef_z"), (x, y, z)):
        np.testing.assert_allclose(ours[k], theirs, rtol=0, atol=METRES)


def test_geodetic_to_ecef_is_eq_2_113_and_its_inverse_round_trips():
    """Eq. 2.113 at known points, and ecef_to_geodetic(geodetic_to_ecef(·)) = identity to 1e-12°, 1e-8 m."""
    x, y, z = geodetic_to_ecef(0.0, 0.0, 0.0)
    assert (x, y, z) == (6378137.0, 0.0, 0.0)
    x, y, z = geodetic_to_ecef(90.0, 0.0, 0.0)
    assert abs(x) < 1e-9 and z == pytest.approx(6356752.314245, abs=1e-6)  # r_p of WGS-84
    rng = np.random.default_rng(5)
    lat, lon, h = rng.uniform(-89.9, 89.9, 500), rng.uniform(-180, 180, 500), rng.uniform(-1e3, 1e5, 500)
    back = ecef_to_geodetic(*geodetic_to_ecef(lat, lon, h))
    np.testing.assert_allclose(back[0], lat, atol=1e-12)
    np.testing.assert_allclose(back[1], lon, atol=1e-12)
    np.testing.assert_allclose(back[2], h, atol=1e-8)


def test_the_ned_rotation_is_eq_2_114_a_rotation_with_down_towards_the_centre():
    R = ned_rotation(63.4, 10.4)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-15)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-15)
    up = np.array(geodetic_to_ecef(63.4, 10.4, 1.0)) - np.array(geodetic_to_ecef(63.4, 10.4, 0.0))
    np.testing.assert_allclose(R[:, 2], -up, atol=1e-9)  # the down axis is the ellipsoid's inner normal


@pytest.fixture(scope="module")
def thrown(compiled_models):
    compiled = compiled_models("projectile_ned")
    return compiled, compiled.simulate()


def test_the_ball_follows_its_parabola_in_ned_and_lands_on_time(thrown):
    _, run = thrown
    v = run.parameters
    t = run.times
    np.testing.assert_allclose(run.column("north"), 30.0 * t, atol=1e-9)
    np.testing.assert_allclose(run.column("east"), 20.0 * t, atol=1e-9)
    np.testing.assert_allclose(run.column("down"), -1.5 - 40.0 * t + 0.5 * v["g"] * t**2, atol=1e-9)  # z down
    landing = (40.0 + math.sqrt(40.0**2 + 2 * v["g"] * 1.5)) / v["g"]
    assert run.outcome_time == pytest.approx(landing, abs=1e-9)
    np.testing.assert_allclose(run.column("ball_wz"), 12.0, atol=1e-12)  # a sphere keeps its spin


def test_the_tables_get_geodetic_columns_of_the_tracked_body(thrown):
    compiled, run = thrown
    columns = table_columns(run, model=compiled)
    o = compiled.model.navigation
    lat, lon, h = pm.ned2geodetic(run.column("north"), run.column("east"), run.column("down"),
                                  o.latitude, o.longitude, o.height)  # fmt: skip
    np.testing.assert_allclose(columns["ball.latitude"], lat, rtol=0, atol=DEGREES)
    np.testing.assert_allclose(columns["ball.longitude"], lon, rtol=0, atol=DEGREES)
    np.testing.assert_allclose(columns["ball.height"], h, rtol=0, atol=METRES)
    assert columns["ball.height"][0] == pytest.approx(12.0 + 1.5, abs=1e-6)  # 1.5 m above the origin: down = -1.5
    assert columns["ball.latitude"][-1] > o.latitude and columns["ball.longitude"][-1] > o.longitude  # north-east


def test_the_recording_shows_ned_with_z_down_and_the_track_on_a_map(thrown, tmp_path, monkeypatch):
    rr = pytest.importorskip("rerun")
    from rerun.chunk import RrdReader

    monkeypatch.delenv("RERUN", raising=False)
    compiled, run = thrown
    reader = RrdReader(write_rrd(run, tmp_path / "thrown.rrd", model=compiled))
    coordinates = read_entity(reader, "/world", static=True)["ViewCoordinates:xyz"].to_pylist()[-1]
    assert list(np.ravel(coordinates)) == [5, 3, 2]  # ViewDir Forward, Right, Down: x north, y east, z down (FRD)
    track = read_entity(reader, "/map/ball/track", static=True)["GeoLineStrings:line_strings"].to_pylist()[-1][0]
    columns = table_columns(run, model=compiled)
    np.testing.assert_allclose(np.array(track)[:, 0], columns["ball.latitude"], atol=1e-12)
    points = read_entity(reader, "/map/ball", static=False)
    assert len(points) > 0 and "GeoPoints:positions" in points.column_names
    [blueprint] = reader.blueprints()
    names = set()
    for chunk in reader.stream(store=blueprint).to_chunks():
        table = pa.Table.from_batches([chunk.to_record_batch()])
        if "ViewBlueprint:class_identifier" in table.column_names:
            names.update(str(v[0]) for v in table["ViewBlueprint:class_identifier"].to_pylist() if v)
    assert "Map" in names and "3D" in names, names


NED_BASE = """\
mechc: 1
name: drone
parameters: {{m: 1.0, g: 9.81}}
coordinates: {{xn: 0.0, ye: 0.0, zd: 0.0}}
bodies:
  frame:
    joint: {{type: free, coordinates: [xn, ye, zd]}}
    mass: m
    inertia: {{about: centre_of_mass, moments: [1, 1, 2]}}
gravity: {gravity}
navigation:
  origin: {{latitude: 10.0, longitude: 20.0}}
{extra}simulate: {{duration: 1.0, dt: 0.01}}
"""


def test_upward_gravity_in_a_ned_world_is_refused_at_gravity(tmp_path):
    path = tmp_path / "drone.yaml"
    path.write_text(NED_BASE.format(gravity="[0, 0, -g]", extra=""))
    with pytest.raises(ModelError, match=r"the world is North-East-Down \(z points down\), but gravity is \[0, 0, -9.81\]") as e:
        load_model(path)
    (diagnostic,) = e.value.diagnostics
    assert diagnostic.span.line == 10 and "gravity: [0, 0, g]" in diagnostic.hint


def test_an_unknown_tracked_body_is_refused(tmp_path):
    path = tmp_path / "drone.yaml"
    path.write_text(NED_BASE.format(gravity="[0, 0, g]", extra="").replace(
        "  origin: {latitude: 10.0, longitude: 20.0}", "  origin: {latitude: 10.0, longitude: 20.0}\n  bodies: [fram]"))
    with pytest.raises(ModelError, match="unknown body `fram`") as e:
        load_model(path)
    assert "did you mean `frame`" in e.value.diagnostics[0].hint


def test_the_origin_is_a_runtime_field_of_the_cache_key(tmp_path):
    from mechc.codegen.cache import content_hash

    path = tmp_path / "drone.yaml"
    path.write_text(NED_BASE.format(gravity="[0, 0, g]", extra=""))
    first = content_hash(load_model(path))
    path.write_text(NED_BASE.format(gravity="[0, 0, g]", extra="").replace("latitude: 10.0", "latitude: 11.0"))
    assert content_hash(load_model(path)) == first  # the origin shapes no code: the writers read it

"""The 3D view of a recording, read back headless: framing, links drawn as segments, one colour per body."""

from __future__ import annotations

import math

import numpy as np
import pyarrow as pa
import pytest

from mechc.log import write_rrd
from mechc.log.colours import shade
from mechc.schema.dynamics import mechanism_of

from .test_log_rrd import read_entity

rr = pytest.importorskip("rerun")
from rerun.chunk import RrdReader  # noqa: E402

FLOAT32 = 1e-6  # points and transforms are stored as float32


@pytest.fixture(autouse=True)
def strict(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    monkeypatch.delenv("RERUN", raising=False)
    rr.set_strict_mode(True)
    yield
    rr.set_strict_mode(False)


def _recording(compiled_models, tmp_path, name, **run):
    compiled = compiled_models(name)
    trajectory = compiled.simulate(**run)
    return compiled, trajectory, RrdReader(write_rrd(trajectory, tmp_path / f"{name}.rrd", model=compiled))


def _views(reader):
    """Blueprint views by display name: their components (EyeControls3D:position, ViewContents:query ...)."""
    [blueprint] = reader.blueprints()
    by_path: dict[str, dict] = {}
    for chunk in reader.stream(store=blueprint).to_chunks():
        table = pa.Table.from_batches([chunk.to_record_batch()])
        path = str(chunk.entity_path)
        view = "/".join(path.split("/")[:3])
        if path.startswith("/view/"):
            entry = by_path.setdefault(view, {})
            for column in table.column_names:
                if ":" in column:
                    entry[column] = table[column].to_pylist()[-1][0] if table[column].to_pylist()[-1] else None
    return {entry["ViewBlueprint:display_name"]: entry for entry in by_path.values()
            if "ViewBlueprint:display_name" in entry}  # fmt: skip


def _poses(reader, body):
    """(translation (rows, 3), rotation (rows, 3, 3)) of ``/world/<body>`` from its Transform3D rows."""
    table = read_entity(reader, f"/world/{body}", static=False).sort_by("step")
    translation = np.array(table["Transform3D:translation"].combine_chunks().to_pylist()).reshape(-1, 3)
    x, y, z, w = np.array(table["Transform3D:quaternion"].combine_chunks().to_pylist()).reshape(-1, 4).T
    R = np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
                  np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
                  np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], 1)  # fmt: skip
    return translation, R


def _static(reader, entity, component):
    return read_entity(reader, entity, static=True)[component].to_pylist()[-1]


def _rgb(packed):
    return ((packed >> 24) & 255, (packed >> 16) & 255, (packed >> 8) & 255)


def _in_view(view, points, aspect):
    """Normalised device coordinates of ``points`` seen from the view's default eye (rerun: fov_y = 55°)."""
    eye, target, up = (np.array(view[f"EyeControls3D:{k}"]) for k in ("position", "look_target", "eye_up"))
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    d = points - eye
    depth = d @ forward
    tangent = math.tan(math.radians(55.0) / 2)
    return depth, (d @ right) / (depth * tangent * aspect), (d @ true_up) / (depth * tangent), forward


@pytest.mark.parametrize("name", ["planar_manipulator", "double_pendulum_bodies", "spherical_pendulum"])
def test_default_camera_sees_every_body_and_point_over_the_run(compiled_models, tmp_path, name):
    """Every body origin and every point, at every stored row, lies inside the default view (aspect 1.25, the
    layout's 3D view on a 1920 x 1080 screen); a planar motion is seen along the normal of its plane (z)."""
    compiled, run, reader = _recording(compiled_models, tmp_path, name)
    positions = [_poses(reader, body)[0] for body in compiled.module.BODY_NAMES]
    for point in mechanism_of(compiled.model.dynamics).points:
        table = read_entity(reader, f"/world/points/{point.name}", static=False)
        positions.append(np.array(table["Points3D:positions"].combine_chunks().flatten().to_pylist()).reshape(-1, 3))
    everything = np.concatenate(positions)
    assert len(everything) >= len(run.times) * len(compiled.module.BODY_NAMES)
    view = _views(reader)["Bodies"]
    depth, x, y, forward = _in_view(view, everything, aspect=1.25)
    assert np.all(depth > 0)
    assert np.max(np.abs(x)) <= 1.0 and np.max(np.abs(y)) <= 1.0
    assert max(np.max(np.abs(x)), np.max(np.abs(y))) > 0.6, "the motion fills the view, not a corner of it"
    if name != "spherical_pendulum":
        np.testing.assert_allclose(np.abs(forward), [0.0, 0.0, 1.0], atol=1e-9)
        np.testing.assert_allclose(view["EyeControls3D:eye_up"], [0.0, 1.0, 0.0])  # against gravity -y
    else:
        assert abs(forward[2]) < 0.99, "a spatial motion is seen obliquely"


def test_massless_rods_are_segments_from_joint_to_child_joint(compiled_models, tmp_path):
    """double_pendulum_bodies: rod 1 is drawn pivot -> bob 1 and rod 2 bob 1 -> bob 2; at a sampled row the
    world ends are (l1 sin θ1, −l1 cos θ1) and that plus (l2 sin(θ1+θ2), −l2 cos(θ1+θ2)) (notes eq. 2.102)."""
    _, run, reader = _recording(compiled_models, tmp_path, "double_pendulum_bodies", duration=2.0)
    l1 = l2 = 1.0
    k = 1234
    theta1, theta2 = run.column("theta1")[k], run.column("theta2")[k]
    bob1 = np.array([l1 * math.sin(theta1), -l1 * math.cos(theta1), 0.0])
    bob2 = bob1 + [l2 * math.sin(theta1 + theta2), -l2 * math.cos(theta1 + theta2), 0.0]
    for body, start, end in [("rod1", np.zeros(3), bob1), ("rod2", bob1, bob2)]:
        [segment] = _static(reader, f"/world/{body}/link", "LineStrips3D:strips")
        translation, R = _poses(reader, body)
        world = np.array(segment) @ R[k].T + translation[k]
        np.testing.assert_allclose(world, [start, end], atol=FLOAT32)
        assert _static(reader, f"/world/{body}/link", "LineStrips3D:radii")[0] > 0.01  # visibly thick


def test_a_body_its_path_and_its_series_share_one_colour(compiled_models, tmp_path):
    """Bob 1 hangs on rod 1: the rod's ball, its link, the path of bob 1, θ1 and θ̇1 all have rod 1's colour,
    and bob 1's plotted position components are shades of it; rod 2 has another colour."""
    _, _, reader = _recording(compiled_models, tmp_path, "double_pendulum_bodies", duration=1.0)
    colours = {}
    for body, point, coordinate in [("rod1", "bob1", "theta1"), ("rod2", "bob2", "theta2")]:
        hue = _rgb(_static(reader, f"/world/{body}/shape", "Ellipsoids3D:colors")[0])
        assert _rgb(_static(reader, f"/world/{body}/link", "LineStrips3D:colors")[0]) == hue
        assert _rgb(_static(reader, f"/world/paths/{point}", "LineStrips3D:colors")[0]) == hue
        assert _rgb(_static(reader, f"/coordinates/{coordinate}", "SeriesLines:colors")[0]) == hue
        assert _rgb(_static(reader, f"/rates/{coordinate}_dot", "SeriesLines:colors")[0]) == hue
        for k, axis in enumerate("xyz"):
            series = _rgb(_static(reader, f"/outputs/{point}_{axis}", "SeriesLines:colors")[0])
            assert series == shade(hue, k, 3)
        colours[body] = hue
    assert colours["rod1"] != colours["rod2"]


def test_shapes_are_solid_and_points_are_markers(compiled_models, tmp_path):
    """planar_manipulator: both rods are solid capsules (FillMode 3 = solid) with a radius, the tool a marker."""
    _, _, reader = _recording(compiled_models, tmp_path, "planar_manipulator", duration=1.0)
    for body, length in [("link1", 1.0), ("link2", 0.8)]:
        shape = read_entity(reader, f"/world/{body}/shape", static=True).to_pylist()[-1]
        assert shape["Capsules3D:fill_mode"] == [3]
        assert shape["Capsules3D:lengths"] == [pytest.approx(length)]
        assert shape["Capsules3D:radii"][0] >= 0.03 * length
    assert _static(reader, "/world/points/tool", "Points3D:radii")[0] > 0.05
    assert read_entity(reader, "/world/frame/axes", static=True).num_rows == 1
    [pivot] = _static(reader, "/world/frame/pivots", "Points3D:positions")
    np.testing.assert_allclose(pivot, [0.0, 0.0, 0.0])

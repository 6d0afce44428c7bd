"""Panels by kind and unit, colours per body, legends that hide no data (pure Python, no rerun)."""

from __future__ import annotations

import numpy as np
import pytest

from mechc.log.colours import PALETTE, shade
from mechc.log.legend_placement import place_legend
from mechc.log.series_layout import ModelFacts, panels

MANIPULATOR = ModelFacts(
    coordinates=("psi1", "psi2"),
    units={"psi1": "rad", "psi2": "rad"},
    bodies=("link1", "link2"),
    coordinate_body={"psi1": "link1", "psi2": "link2"},
    point_body={"tool": "link2"},
)
MANIPULATOR_STATE = ("psi1", "psi2", "psi1_dot", "psi2_dot")
MANIPULATOR_OBSERVED = ("T", "V", "E", "H", "power", "power_residual") + tuple(
    f"tool_{k}{a}" for k in ("", "v", "a") for a in "xyz"
)
CARTESIAN_OBSERVED = ("T", "V", "E", "H", "power", "power_residual", "theta", "rod", "rod_position_residual",
                      "rod_velocity_residual")  # fmt: skip


def _by_title(layout):
    return {panel.title: [s.column for s in panel.series] for panel in layout}


def test_cartesian_pendulum_panels_by_kind_and_unit():
    """x, y in metres, their rates in m/s; the constraint force λ and its residuals in a constraints group;
    the residual of the power balance apart from E; the angle output on its own."""
    layout = panels(("x", "y", "x_dot", "y_dot"), CARTESIAN_OBSERVED, ModelFacts(units={"x": "m", "y": "m"}))
    assert _by_title(layout) == {
        "Coordinates (m)": ["x", "y"],
        "Rates (m/s)": ["x_dot", "y_dot"],
        "Energy": ["T", "V", "E", "H"],
        "Power": ["power"],
        "Power balance residual": ["power_residual"],
        "Constraint forces λ": ["rod"],
        "Constraint residuals": ["rod_position_residual", "rod_velocity_residual"],
        "Outputs": ["theta"],
    }
    [force] = [s for p in layout for s in p.series if s.column == "rod"]
    assert force.entity == ("constraints", "lambda_rod") and force.label == "lambda_rod"


def test_manipulator_outputs_by_kind_and_every_column_once():
    layout = panels(MANIPULATOR_STATE, MANIPULATOR_OBSERVED, MANIPULATOR)
    titles = _by_title(layout)
    assert titles["Coordinates (rad)"] == ["psi1", "psi2"] and titles["Rates (rad/s)"] == ["psi1_dot", "psi2_dot"]
    assert titles["Positions"] == ["tool_x", "tool_y", "tool_z"]
    assert titles["Velocities"] == ["tool_vx", "tool_vy", "tool_vz"]
    assert titles["Accelerations"] == ["tool_ax", "tool_ay", "tool_az"]
    columns = [c for cs in titles.values() for c in cs]
    assert sorted(columns) == sorted(MANIPULATOR_STATE + MANIPULATOR_OBSERVED)


def test_units_split_coordinates_and_rates():
    """A cylinder on a slope in (x [m], q [rad]): two coordinate panels, two rate panels."""
    layout = panels(("x", "q", "x_dot", "q_dot"), ("T", "V", "E", "H", "power", "power_residual"),
                    ModelFacts(coordinates=("x", "q"), units={"x": "m", "q": "rad"}))  # fmt: skip
    titles = _by_title(layout)
    assert titles["Coordinates (m)"] == ["x"] and titles["Coordinates (rad)"] == ["q"]
    assert titles["Rates (m/s)"] == ["x_dot"] and titles["Rates (rad/s)"] == ["q_dot"]


def test_declared_output_units_and_names():
    """An output with a declared unit goes by the unit; without one by its name (force, speed, q_dot)."""
    facts = ModelFacts(coordinates=("q",), units={"q": "rad", "stretch": "m", "lift": "N"}, inputs=frozenset({"u"}))
    observed = ("T", "V", "E", "H", "power", "power_residual", "u", "stretch", "lift", "spring_force",
                "forward_speed", "q_dot", "bob_vx", "mystery")  # fmt: skip
    titles = _by_title(panels(("q", "p_q"), observed, facts))
    assert titles["Momenta"] == ["p_q"] and titles["Inputs"] == ["u"]
    assert titles["Positions (m)"] == ["stretch"] and titles["Forces (N)"] == ["lift"]
    assert titles["Forces"] == ["spring_force"] and titles["Velocities"] == ["forward_speed", "bob_vx"]
    assert titles["Rates (rad/s)"] == ["q_dot"] and titles["Outputs"] == ["mystery"]


def test_one_colour_per_body_and_distinct_series_in_a_panel():
    """A body's coordinate, rate and points share its hue (shades of it); no other series takes a body's hue;
    series in one panel are distinguishable; the assignment is the same every time."""
    layout = panels(MANIPULATOR_STATE, MANIPULATOR_OBSERVED, MANIPULATOR)
    colour = {s.column: s.colour for p in layout for s in p.series}
    link1, link2 = PALETTE[0], PALETTE[1]
    assert colour["psi1"] == colour["psi1_dot"] == link1
    assert colour["psi2"] == colour["psi2_dot"] == link2
    for k, axis in enumerate("xyz"):
        assert colour[f"tool_{axis}"] == shade(link2, k, 3)
    assert {colour[n] for n in ("T", "V", "E", "H", "power", "power_residual")}.isdisjoint({link1, link2})
    for panel in layout:
        assert len({s.colour for s in panel.series}) == len(panel.series), panel.title
    assert panels(MANIPULATOR_STATE, MANIPULATOR_OBSERVED, MANIPULATOR) == layout


def test_models_without_bodies_group_outputs_by_prefix():
    """bob1_x, bob1_y share a hue (two shades), bob2_* another."""
    observed = ("T", "V", "E", "H", "power", "power_residual", "bob1_x", "bob1_y", "bob2_x", "bob2_y")
    [positions] = [p for p in panels(("a", "b", "a_dot", "b_dot"), observed, ModelFacts()) if p.title == "Positions"]
    colours = [s.colour for s in positions.series]
    assert colours == [shade(PALETTE[0], 0, 2), shade(PALETTE[0], 1, 2), shade(PALETTE[1], 0, 2),
                       shade(PALETTE[1], 1, 2)]  # fmt: skip


def test_bad_groups_are_refused():
    with pytest.raises(ValueError, match="must be one of"):
        panels(("x", "x_dot"), ("T", "drive"), ModelFacts(), {"drive": "forces"})
    with pytest.raises(ValueError, match="not observed"):
        panels(("x", "x_dot"), ("T",), ModelFacts(), {"nothing": "inputs"})


def _box_is_empty(times, columns, placement, labels, width, height, samples=20_000):
    """Densely resampled lines (linear between rows) never enter the legend box in the plot's unit square."""
    from mechc.log import legend_placement as lp

    values = np.stack(columns)
    low, high = (placement.value_range if placement.value_range else (None, None))
    data_low, data_high = values.min(), values.max()
    span = data_high - data_low
    if low is None:
        low, high = data_low - lp.AUTO_MARGIN * span, data_high + lp.AUTO_MARGIN * span
    box_w = (lp.LEGEND_SWATCH + lp.LEGEND_CHAR * max(map(len, labels))) / width
    box_h = (lp.LEGEND_PADDING + lp.LEGEND_ROW * len(labels)) / height
    dense = np.linspace(times[0], times[-1], samples)
    u = (dense - times[0]) / (times[-1] - times[0])
    for column in columns:
        v = (np.interp(dense, times, column) - low) / (high - low)
        in_u = u <= box_w if placement.corner.startswith("Left") else u >= 1 - box_w
        in_v = v >= 1 - box_h if placement.corner.endswith("Top") else v <= box_h
        if np.any(in_u & in_v):
            return False
    return True


@pytest.mark.parametrize("case", ["decaying", "rising", "filling", "spike"])
def test_legend_hides_no_data(case):
    """The chosen corner (or the room made above the data) holds no part of any line."""
    t = np.linspace(0.0, 10.0, 2001)
    columns = {
        "decaying": [np.exp(-t) * np.cos(5 * t), 0.5 * np.exp(-t)],  # quiet on the right: a right corner
        "rising": [t, 0.5 * t],  # empty top left and bottom right
        "filling": [np.sin(7 * t), np.cos(7 * t), np.sin(3 * t)],  # every corner crossed: room above
        "spike": [np.where(np.abs(t - 1.0) < 0.006, -1.0, 0.01 * np.sin(t))],  # one row reaches the bottom left
    }[case]
    labels = [f"series_{k}" for k in range(len(columns))]
    placement = place_legend(t, columns, labels, width=500, height=200)
    assert _box_is_empty(t, columns, placement, labels, 500, 200), placement
    if case == "filling":
        assert placement.value_range is not None and placement.value_range[1] > 1.05
    if case == "decaying":
        assert placement.corner.startswith("Right") and placement.value_range is None


def test_points_of_one_body_get_turns_of_its_hue():
    """The puck's centre keeps the puck's hue, its rim takes the hue turned by POINT_TURN: each point's path and
    components are told apart while both read as the puck's."""
    import colorsys

    from mechc.log.colours import POINT_TURN
    from mechc.log.series_layout import owner_colours

    facts = ModelFacts(coordinates=("x", "theta"), bodies=("puck",), coordinate_body={"x": "puck", "theta": "puck"},
                       point_body={"centre": "puck", "rim": "puck"})  # fmt: skip
    observed = ("T", "V", "E", "H", "power", "power_residual") + tuple(
        f"{p}_{k}" for p in ("centre", "rim") for k in ("x", "y", "z"))
    colours = owner_colours(("x", "theta", "x_dot", "theta_dot"), observed, facts)
    assert colours["centre"] == colours["puck"] == PALETTE[0]
    hue = lambda c: colorsys.rgb_to_hls(*(v / 255 for v in c))[0] * 360  # noqa: E731
    assert (hue(colours["rim"]) - hue(colours["puck"])) % 360 == pytest.approx(POINT_TURN, abs=1.0)
    [positions] = [p for p in panels(("x", "theta", "x_dot", "theta_dot"), observed, facts) if p.title == "Positions"]
    assert len({s.colour for s in positions.series}) == 6
    assert [s.colour for s in positions.series][3:] == [shade(colours["rim"], k, 3) for k in range(3)]


def test_declared_output_units_reach_the_panels(tmp_path):
    """`outputs: {stretch: {expression: 2*x, unit: m}}` validates to output_units and lands in `Positions (m)`;
    the bare form keeps working."""
    from types import SimpleNamespace

    from mechc.log.model_facts import model_facts
    from mechc.pipeline import load_model

    path = tmp_path / "spring.yaml"
    path.write_text("""mechc: 1
name: spring
parameters: {m: 1.0, k: 4.0}
coordinates:
  x: {initial: 0.2, unit: m}
lagrangian: {kinetic: 0.5*m*x_dot**2, potential: 0.5*k*x**2}
outputs:
  stretch: {expression: 2*x, unit: m, description: twice the displacement}
  pull: {expression: -k*x, unit: N}
  square: x**2
simulate: {duration: 1.0, dt: 0.01}
""", encoding="utf-8")  # fmt: skip
    model = load_model(path)
    assert model.output_units == {"stretch": "m", "pull": "N"}
    assert {name: e.text for name, e in model.outputs.items()} == {"stretch": "2*x", "pull": "-k*x", "square": "x**2"}
    facts = model_facts(SimpleNamespace(model=model, coordinate_names=("x",), units={"x": "m", "m": "kg"}))
    titles = _by_title(panels(("x", "x_dot"), ("T", "V", "E", "H", "power", "power_residual", "stretch", "pull",
                                               "square"), facts))  # fmt: skip
    assert titles["Positions (m)"] == ["stretch"] and titles["Forces (N)"] == ["pull"]
    assert titles["Outputs"] == ["square"] and titles["Coordinates (m)"] == ["x"]

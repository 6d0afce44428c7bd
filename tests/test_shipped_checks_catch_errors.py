"""The `checks:` of the bodies and vehicle models catch a wrong model: a deliberately broken copy of a
shipped model fails the checks that state the physics it breaks, and only those (and its golden run).

* heavy top with its centre of mass at 2 l instead of l: the closed forms use A' = A + m l², so the
  vertical momentum L_z and the lower nutation turning point fail; E, the spin ω3 and the upper turning
  point (released with θ̇ = 0 from θ0) still hold;
* naval vessel with twice the surge drag X_u|u|: the steady speed is √(1e5/3920), not √(1e5/1960);
* quadrotor with twice the rotors' drag torque in the yaw moment: the yaw loop's damping ratio is
  0.7·√2 = 0.99, so the 4.60 % overshoot of ζ = 0.7 is gone, but the heading still settles at 30°;
* projectile with gravity counted twice: it lands early (the stop is outside the closed-form time) and
  leaves the ballistic path down(t), while north and east stay uniform and E stays conserved.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from typer.testing import CliRunner

from mechc.cli import app

from .conftest import MODELS


def _broken(tmp_path: Path, name: str, old: str, new: str) -> Path:
    """A copy of a shipped model with one edit, its committed reference beside it."""
    text = (MODELS / f"{name}.yaml").read_text()
    assert text.count(old) == 1, old
    target = tmp_path / f"{name}.yaml"
    target.write_text(text.replace(old, new))
    (tmp_path / "golden").mkdir()
    shutil.copy(MODELS / "golden" / f"{name}.parquet", tmp_path / "golden" / f"{name}.parquet")
    return target


def _statuses(path: Path) -> dict[str, str]:
    """check name -> ok / FAILED for one model (exit 1: some check failed)."""
    result = CliRunner().invoke(app, ["check", "-j", "1", str(path)])
    assert "Traceback" not in result.output and result.exit_code == 1, result.output
    found = {}
    for line in result.output.splitlines():
        parts = line.split(": ", 3)
        if len(parts) == 4 and parts[2] in ("ok", "FAILED"):
            found[parts[1]] = parts[2]
    return found


def _failed(statuses: dict[str, str]) -> set[str]:
    """The failed checks other than the golden signals."""
    return {name for name, s in statuses.items() if s == "FAILED" and not name.startswith("golden[")}


def test_a_heavy_top_with_the_wrong_centre_of_mass_fails_L_z_and_the_lower_turning_point(tmp_path):
    statuses = _statuses(_broken(tmp_path, "heavy_top", "centre_of_mass: [0, 0, l]", "centre_of_mass: [0, 0, 2*l]"))
    assert _failed(statuses) == {"vertical_momentum_conserved", "lower_turning_point"}
    assert all(statuses[n] == "ok" for n in ("energy_conserved", "spin_conserved", "upper_turning_point"))
    assert any(n.startswith("golden[") and s == "FAILED" for n, s in statuses.items())


def test_a_vessel_with_twice_the_surge_drag_fails_the_steady_speed(tmp_path):
    statuses = _statuses(_broken(tmp_path, "naval_vessel_4dof", "X_h: X_uau*u*abs(u)", "X_h: 2*X_uau*u*abs(u)"))
    assert "steady_surge_speed" in _failed(statuses)
    assert statuses["settles_on_the_desired_heading"] == "ok"  # the autopilot still turns it to 20 deg
    assert statuses["golden[u]"] == "FAILED"


def test_a_quadrotor_with_a_wrong_yaw_mixer_fails_only_the_heading_overshoot(tmp_path):
    statuses = _statuses(_broken(tmp_path, "quadrotor", "N: k_m*(T_1", "N: 2*k_m*(T_1"))
    assert _failed(statuses) == {"heading_overshoot"}
    assert statuses["heading_settles"] == "ok" and statuses["altitude_overshoot"] == "ok"


def test_a_projectile_with_gravity_counted_twice_lands_at_the_wrong_time_and_place(tmp_path):
    statuses = _statuses(_broken(tmp_path, "projectile_ned", "gravity: [0, 0, g]", "gravity: [0, 0, 2*g]"))
    assert {"outcome", "down_ballistic", "apex", "range_north"} <= _failed(statuses)
    assert all(statuses[n] == "ok" for n in ("north_uniform", "east_uniform", "energy_conserved", "spin_constant"))

"""`mechc check` on models with `checks:`: broken models fail the right check, golden runs,
reports for CI, reproducibility and the defaults every model gets."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import pytest
from typer.testing import CliRunner

from mechc.cli import app

from .conftest import MODELS, ROOT


def _copy(tmp_path: Path, name: str, old: str | None = None, new: str | None = None, golden: bool = True) -> Path:
    """A copy of a shipped model (optionally edited), with its committed reference beside it."""
    text = (MODELS / f"{name}.yaml").read_text()
    if old is not None:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    target = tmp_path / f"{name}.yaml"
    target.write_text(text)
    if golden:
        (tmp_path / "golden").mkdir(exist_ok=True)
        shutil.copy(MODELS / "golden" / f"{name}.parquet", tmp_path / "golden" / f"{name}.parquet")
    return target


def without_checks(text: str) -> str:
    """A model's text without its `checks:` section (it stands before `simulate:`)."""
    import re

    return re.sub(r"^checks:.*?(?=^simulate:)", "", text, flags=re.S | re.M)


def _check(*args: str):
    result = CliRunner().invoke(app, ["check", "-j", "1", *args])
    assert "Traceback" not in result.output, result.output
    return result


def _lines(output: str, status: str) -> dict[str, str]:
    """check name -> its line, for the lines with ``status`` (ok / FAILED)."""
    found = {}
    for line in output.splitlines():
        parts = line.split(": ", 3)
        if len(parts) == 4 and parts[2] == status:
            found[parts[1]] = line
    return found


def test_every_shipped_model_passes_its_checks_at_one_job():
    result = _check(str(MODELS / "pendulum.yaml"), str(MODELS / "cylinder_on_slope_dependent.yaml"))
    assert result.exit_code == 0, result.output
    ok = _lines(result.output, "ok")
    assert {"outcome", "finite", "power_balance", "energy_conserved", "lambda_eq_4_107", "golden[theta]"} <= set(ok)


def test_a_flipped_friction_sign_fails_the_energy_checks(tmp_path):
    broken = _copy(tmp_path, "damped_pendulum", "theta: -c*theta_dot + tau", "theta: c*theta_dot + tau")
    result = _check(str(broken))
    assert result.exit_code == 1, result.output
    failed = _lines(result.output, "FAILED")
    assert {"friction_only_takes_energy", "energy_never_above_the_start", "energy_dissipated"} <= set(failed)
    assert "golden[theta]" in failed and "largest excursion at t = " in failed["golden[theta]"]
    assert "sections changed: forces" in result.output
    # the located line is the check's `name:` line in the model file
    line = broken.read_text().splitlines().index("    - name: friction_only_takes_energy   # with tau = 0, dE/dt = "
                                                 "theta_dot Q = -c theta_dot^2 <= 0 (eq. 4.162)") + 1
    assert failed["friction_only_takes_energy"].startswith(f"{broken}:{line}: ")
    assert _lines(result.output, "ok").keys() >= {"outcome", "finite", "power_balance"}


def test_a_changed_parameter_fails_only_the_golden_run(tmp_path):
    changed = _copy(tmp_path, "pendulum", "l: {value: 1.0,", "l: {value: 1.05,")
    result = _check(str(changed))
    assert result.exit_code == 1, result.output
    failed = _lines(result.output, "FAILED")
    assert set(failed) == {"golden[theta]", "golden[theta_dot]"}  # the closed forms use l and still hold
    assert "outside the band" in failed["golden[theta]"]
    assert "sections changed: parameters" in result.output


def test_a_loose_integrator_fails_the_declared_energy_bound():
    result = _check(str(MODELS / "pendulum.yaml"), "--rtol", "1e-3", "--atol", "1e-6")
    assert result.exit_code == 1
    assert "energy_conserved" in _lines(result.output, "FAILED")


def test_the_right_cylinder_lambda_sign_is_checked(tmp_path):
    # eq. 4.107 has lambda = -m g sin(alpha)/2: a slope tilted the other way gives the wrong sign and the
    # closed form check fails at every row, as does the expected stop (the cylinder rolls off the top).
    broken = _copy(tmp_path, "cylinder_on_slope_dependent", "potential: m*g*(ell - q1)*sin(alpha)",
                   "potential: -m*g*(ell - q1)*sin(alpha)")  # fmt: skip
    result = _check(str(broken))
    failed = _lines(result.output, "FAILED")
    assert result.exit_code == 1 and {"lambda_eq_4_107", "rolls_as_eq_4_108", "outcome"} <= set(failed)


def test_a_model_without_checks_gets_the_defaults_and_an_early_stop_fails_them(tmp_path):
    text = without_checks((MODELS / "pendulum.yaml").read_text())
    plain = tmp_path / "plain.yaml"
    plain.write_text(text)
    result = _check(str(plain))
    assert result.exit_code == 0 and set(_lines(result.output, "ok")) == {"outcome", "finite", "power_balance"}
    stopped = tmp_path / "stopped.yaml"
    stopped.write_text(text + "  stop_when:\n    - {name: back, expression: theta, direction: falling}\n")
    result = _check(str(stopped))
    assert result.exit_code == 1
    assert "expected finished" in _lines(result.output, "FAILED")["outcome"]


def test_missing_unreadable_and_foreign_references_are_invalid_with_a_hint(tmp_path):
    model = _copy(tmp_path, "pendulum", golden=False)
    result = _check(str(model))
    assert result.exit_code == 2
    assert "no reference run" in result.output and f"mechc check --record {model}" in result.output
    assert "energy_conserved: ok" in result.output  # the other checks still ran
    (tmp_path / "golden").mkdir()
    (tmp_path / "golden" / "pendulum.parquet").write_bytes(b"not parquet at all")
    result = _check(str(model))
    assert result.exit_code == 2 and "cannot read the reference run" in result.output
    import pyarrow as pa
    import pyarrow.parquet as pq

    pq.write_table(pa.table({"t": [0.0, 1.0]}), tmp_path / "golden" / "pendulum.parquet")
    result = _check(str(model))
    assert result.exit_code == 2 and "has no golden format" in result.output


def test_record_then_exact_rerun_in_a_new_process_is_bit_identical(tmp_path):
    model = _copy(tmp_path, "mass_spring_2dof", golden=False)
    assert _check(str(model), "--record").exit_code == 0
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    rerun = subprocess.run([sys.executable, "-m", "mechc", "check", "-j", "1", "--exact", str(model)],
                           capture_output=True, text=True, env=environment, timeout=600)  # fmt: skip
    assert rerun.returncode == 0, rerun.stdout + rerun.stderr
    assert "max |run − reference| = 0)" in rerun.stdout
    assert " of 1 model: " in rerun.stdout.splitlines()[-1] and " 0 invalid models " in rerun.stdout  # counted in English


def test_two_runs_of_a_model_are_bit_identical(compiled_models):
    from mechc.simulate import simulate

    compiled = compiled_models("double_pendulum_bodies")
    first, second = simulate(compiled), simulate(compiled)
    assert np.array_equal(first.times, second.times)
    assert np.array_equal(first.states, second.states) and np.array_equal(first.observed, second.observed)


def test_junit_json_and_github_annotations(tmp_path):
    broken = _copy(tmp_path, "damped_pendulum", "theta: -c*theta_dot + tau", "theta: c*theta_dot + tau")
    junit, report = tmp_path / "checks.xml", tmp_path / "checks.json"
    result = _check(str(MODELS / "pendulum.yaml"), str(broken), "--junit", str(junit), "--json", str(report),
                    "--annotations", "github")  # fmt: skip
    assert result.exit_code == 1
    suites = ET.parse(junit).getroot()
    cases = suites.findall("./testsuite/testcase")
    failures = suites.findall("./testsuite/testcase/failure")
    assert len(cases) == int(suites.get("tests")) and len(failures) == int(suites.get("failures")) >= 3
    text = next(f.text for f in failures if "friction_only_takes_energy" in f.text)
    assert text.startswith(f"{broken}:") and text.split(":")[1].isdigit()
    data = json.loads(report.read_text())
    assert data["format"] == 1 and data["summary"]["failed"] == len(failures)
    assert [m["passed"] for m in data["models"]] == [True, False]
    annotations = [line for line in result.output.splitlines() if line.startswith("::error ")]
    assert len(annotations) == len(failures)
    assert any(a.startswith(f"::error file={broken},line=") and "friction_only_takes_energy" in a for a in annotations)


def test_directories_are_searched_for_model_files_and_parallel_runs_match_one_job(tmp_path):
    (tmp_path / "sub").mkdir()
    _copy(tmp_path / "sub", "pendulum")
    _copy(tmp_path, "mass_spring_2dof")
    (tmp_path / "notes.yaml").write_text("title: not a model\n")
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    outputs = []
    for jobs in ("1", "2"):
        run = subprocess.run([sys.executable, "-m", "mechc", "check", "-j", jobs, str(tmp_path)], capture_output=True,
                             text=True, env=environment, timeout=600)  # fmt: skip
        assert run.returncode == 0, run.stdout + run.stderr
        outputs.append([line for line in run.stdout.splitlines() if ": ok: " in line])
    assert outputs[0] == outputs[1] and len(outputs[0]) > 10
    assert any("sub/pendulum.yaml" in line for line in outputs[0]) and not any("notes" in l for l in outputs[0])


def test_the_tube_allows_a_shift_in_time_near_a_steep_edge_only_within_time_tolerance():
    from mechc.regression.tube import excess, tube

    dt = 0.01
    times = np.arange(0, 2 + dt / 2, dt)
    reference = np.where(times < 1.0, 0.0, 1.0)  # a step at t = 1
    shifted = np.where(times < 1.0 + 2 * dt, 0.0, 1.0)  # the same step two samples later
    wide = tube(reference, dt, rtol=0.0, atol=1e-9, time_tolerance=2 * dt)
    narrow = tube(reference, dt, rtol=0.0, atol=1e-9, time_tolerance=dt)
    assert np.max(excess(shifted, wide)) <= 0
    over = excess(shifted, narrow)
    assert np.argmax(over) == 101 and np.max(over) == pytest.approx(1.0 - 1e-9)  # at t = 1.01, by the whole step
    exact = tube(reference, dt, rtol=0.0, atol=0.0, time_tolerance=0.0)
    assert np.max(excess(reference, exact)) == 0 and np.max(excess(reference + 1e-15, exact)) > 0


def _plugin_entry_point_installed() -> bool:
    from importlib.metadata import entry_points

    return any(e.value == "mechc.regression.pytest_plugin" for e in entry_points(group="pytest11"))


def _pytest(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    # Installed (`pip install -e .`), pytest loads the plugin by its pytest11 entry point; naming it
    # again with -p would register it twice. Not installed (a bare checkout), the test names it.
    load = [] if _plugin_entry_point_installed() else ["-p", "mechc.regression.pytest_plugin"]
    command = [sys.executable, "-m", "pytest", *load, "-p", "no:cacheprovider", "-q", "-rA", *args]
    return subprocess.run(command, capture_output=True, text=True, env=environment, timeout=600, cwd=cwd)


def test_the_pytest_plugin_collects_each_check_as_an_item(tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    _copy(models, "pendulum")
    _copy(models, "damped_pendulum", "theta: -c*theta_dot + tau", "theta: c*theta_dot + tau")
    (tmp_path / "pyproject.toml").write_text("[tool.pytest.ini_options]\n")
    run = _pytest("models", cwd=tmp_path)
    assert run.returncode == 1, run.stdout + run.stderr
    assert "PASSED models/pendulum.yaml::energy_conserved" in run.stdout
    assert "PASSED models/pendulum.yaml::golden" in run.stdout
    assert "FAILED models/damped_pendulum.yaml::friction_only_takes_energy" in run.stdout
    assert "check `friction_only_takes_energy` failed: max(power) = " in run.stdout
    assert "PASSED models/damped_pendulum.yaml::finite" in run.stdout
    # --mechc-record writes the references again; afterwards the edited model passes its golden item
    recorded = _pytest("models/damped_pendulum.yaml", "--mechc-record", cwd=tmp_path)
    assert "PASSED models/damped_pendulum.yaml::golden" in recorded.stdout, recorded.stdout
    plain = _pytest(cwd=tmp_path)  # nothing named on the command line: no model is collected
    assert "models/" not in plain.stdout


def test_report_dir_has_an_overlay_recording_and_a_markdown_summary(tmp_path):
    broken = _copy(tmp_path, "pendulum", "l: {value: 1.0,", "l: {value: 1.05,")
    review = tmp_path / "review"
    result = _check(str(broken), str(MODELS / "mass_spring_2dof.yaml"), "--report", str(review))
    assert result.exit_code == 1
    summary = (review / "summary.md").read_text()
    assert "**2 of" in summary and "| `golden[theta]` |" in summary and "pendulum.rrd" in summary
    assert "sections changed: parameters" in summary
    assert sorted(p.name for p in review.iterdir()) == ["pendulum.rrd", "summary.md"]  # passing models get none
    from rerun.chunk import RrdReader

    from .test_log_rrd import read_entity

    reader = RrdReader(review / "pendulum.rrd")
    golden, run, deviation = (read_entity(reader, f"/{kind}/theta") for kind in ("golden", "run", "deviation"))
    low, high = read_entity(reader, "/band/theta/low"), read_entity(reader, "/band/theta/high")
    assert golden.num_rows == run.num_rows == deviation.num_rows == low.num_rows == high.num_rows > 100
    assert read_entity(reader, "/checks/golden[theta]").num_rows == 1


def test_the_readme_checks_example_is_the_shipped_models_and_the_golden_size_is_true():
    import re

    import yaml

    readme = (ROOT / "README.md").read_text()
    block = re.search(r"<!-- readme-checks -->\s*```yaml\n(.*?)```", readme, re.S).group(1)
    shown = yaml.safe_load(block)["checks"]
    shipped = yaml.safe_load((MODELS / "cylinder_on_slope_dependent.yaml").read_text())["checks"]
    assert shown["outcome"] == shipped["outcome"] and shown["golden"] == shipped["golden"]
    by_name = {item["name"]: item for item in shipped["expect"]}
    assert all(by_name[item["name"]] == item for item in shown["expect"])
    files = sorted((MODELS / "golden").glob("*.parquet"))
    assert {p.stem for p in files} <= {p.stem for p in MODELS.glob("*.yaml")}
    stated = re.search(r"The (\d+)\s+references of the shipped models .*? take ([\d,]+) bytes", readme, re.S)
    assert int(stated.group(1)) == len(files)
    assert int(stated.group(2).replace(",", "")) == sum(p.stat().st_size for p in files)
    assert "mechc check models/ --junit" in re.search(r"<!-- test-command -->\s*```bash\n(.*?)```", readme, re.S)[1]


@pytest.mark.parametrize("before, model", [(["free_rigid_body", "pendulum_cartesian"], "spherical_pendulum"),
                                           (["naval_vessel_4dof"], "quadrotor")])  # vehicles: Newton-Euler
def test_a_model_generates_the_same_module_whatever_was_compiled_before(tmp_path, before, model):
    # symengine orders terms by hash; dummies' hashes came from a process-wide counter, so the
    # module (and the last bits of every run) depended on the models compiled before it: which
    # also made a cold `mechc check -j 2` print other rows than -j 1 (its workers compile other models first).
    script = """
import pathlib, sys
from mechc.codegen import generate
from mechc.pipeline import derive_model, load_model
out = pathlib.Path(sys.argv[1])
for k, name in enumerate(sys.argv[2:]):
    model = load_model(f"models/{name}.yaml")
    generate(derive_model(model), model, cache_dir=out / str(k))
"""
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    texts = []
    for seed, names in (("1", [model]), ("2", [*before, model])):
        out = tmp_path / seed
        subprocess.run([sys.executable, "-c", script, str(out), *names], check=True, cwd=ROOT, timeout=900,
                       env={**environment, "PYTHONHASHSEED": seed})  # fmt: skip
        (module,) = (out / str(len(names) - 1)).glob(f"mechc_{model}_*.py")
        texts.append(module.read_text())
    assert texts[0] == texts[1]


def test_an_empty_golden_section_takes_the_defaults(tmp_path):
    model = tmp_path / "pendulum.yaml"
    text = (MODELS / "pendulum.yaml").read_text()
    golden = next(line for line in text.splitlines() if line.startswith("  golden:"))
    model.write_text(text.replace(golden, "  golden:"))
    result = _check(str(model), "--record")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "golden" / "pendulum.parquet").is_file()
    result = _check(str(model))
    assert result.exit_code == 0 and {"golden[theta]", "golden[theta_dot]"} <= set(_lines(result.output, "ok"))


def test_reference_sections_are_only_those_the_model_sets():
    """A reference names the sections a model file uses: one that a later mechc adds to the format
    (e.g. `vehicle`, `tables`) and the model leaves unset must not read as "sections changed"."""
    from mechc.pipeline import load_model
    from mechc.regression.golden import Reference, changed_sections, section_hashes

    sections = section_hashes(load_model(MODELS / "pendulum.yaml").spec)
    assert {"parameters", "coordinates", "lagrangian", "simulate"} <= set(sections)
    assert not {"vehicle", "tables", "sweep", "navigation", "bodies"} & set(sections)
    recorded = Reference(np.zeros(1), {}, {"sections": dict(sections)})
    assert changed_sections(recorded, sections) == []
    edited = dict(sections, lagrangian="0" * 16)
    assert changed_sections(recorded, edited) == ["lagrangian"]


_BODY_CHECKS = """\
    - name: ball_ground_track          # no force across gravity: |(x, y)| = |v0_xy| t = sqrt(30^2 + 20^2) t
      quantity: sqrt(ball.x**2 + ball.y**2)
      equals: sqrt(30**2 + 20**2)*t
      rtol: 1.0e-9
      atol: 1.0e-9
    - name: ball_falls_as_g_t2_over_2  # z + 40 t = -1.5 + g t^2 / 2, the body origin against its closed form
      quantity: ball.z + 40*t
      equals: -1.5 + g*t**2/{half}
      rtol: 1.0e-9
      atol: 1.0e-9
    - name: ball_apex                  # the highest point of the body, a reduction of a body expression
      quantity: -ball.z
      reduction: max
      equals: 1.5 + 40**2/(2*g)
      atol: 2.0e-4
    - name: ball_spin_is_its_body_rate
      quantity: ball.wz - ball.body_wz + ball.wx**2 + ball.wy**2
      equals: 0
      atol: 1.0e-9
"""


def test_body_columns_inside_check_expressions_follow_the_projectiles_closed_form(tmp_path):
    """A ball thrown in NED (z down) from r0 = (0, 0, -1.5) m at v0 = (30, 20, -40) m/s: its body
    origin is r0 + v0 t + g t²/2 e_z (notes sec. 2.17), read through the body columns `ball.*`."""
    from mechc.regression import check_model

    anchor = "    - name: energy_conserved              # E = m |v0|^2/2"
    path = _copy(tmp_path, "projectile_ned", anchor, _BODY_CHECKS.format(half=2) + anchor)
    report = check_model(path)
    assert report.error is None, report.error
    results = {r.name: r for r in report.results}
    for name in ("ball_ground_track", "ball_falls_as_g_t2_over_2", "ball_apex", "ball_spin_is_its_body_rate"):
        assert results[name].passed, results[name].message
    assert results["ball_apex"].value == pytest.approx(1.5 + 40**2 / (2 * 9.81), abs=2e-4)
    # The wrong closed form (g t² instead of g t²/2) fails that check, by g t²/2 at the landing (329 m).
    broken = check_model(_copy(tmp_path, "projectile_ned", anchor, _BODY_CHECKS.format(half=1) + anchor))
    failed = {r.name: r for r in broken.results if not r.passed}
    assert set(failed) == {"ball_falls_as_g_t2_over_2"}, [r.message for r in failed.values()]
    assert "breaks the bound" in failed["ball_falls_as_g_t2_over_2"].message


def test_an_unknown_body_column_inside_a_check_expression_is_located_and_lists_the_columns(tmp_path):
    anchor = "    - name: energy_conserved              # E = m |v0|^2/2"
    check = "    - {name: low, quantity: 2*ball.zz, reduction: max, below: 0}\n"
    path = _copy(tmp_path, "projectile_ned", anchor, check + anchor)
    result = _check(str(path))
    assert result.exit_code == 2
    assert f"{path}:" in result.output and "unknown column `ball.zz`" in result.output
    assert "did you mean `ball.z`?" in result.output and "for each body (`ball`): `.x`, `.y`, `.z`" in result.output

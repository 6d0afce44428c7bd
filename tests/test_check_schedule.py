"""`mechc check -j N`: the order the workers get the models in, the per-driver compile lock, and
results that do not depend on -j."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree as ET

from mechc.regression.schedule import Dispatcher, Job, estimate, order

from .conftest import MODELS, ROOT


def _text(integrator: str | None, size: int = 0, bodies: int = 0) -> str:
    body = "".join(f"  b{k}: {{mass: 1}}\n" for k in range(bodies))
    simulate = f"simulate:\n  integrator: {integrator}\n" if integrator else "simulate:\n  duration: 1.0\n"
    return f"mechc: 1\nname: m\ndescription: '{'a' * size}'\n" + (f"bodies:\n{body}" if bodies else "") + simulate


def test_the_estimate_reads_the_integrator_and_grows_with_the_text_and_the_bodies():
    from mechc.schema.integrators import DEFAULT

    assert estimate(_text(None))[0] == DEFAULT and estimate(_text("rk4"))[0] == "rk4"
    assert estimate(_text("rk4"))[1] == estimate(_text("rk4") + "# a long comment costs nothing\n")[1]
    assert estimate(_text("rk4", 100))[1] > estimate(_text("rk4"))[1]
    assert estimate(_text("rk4", bodies=2))[1] > 2 * estimate(_text("rk4", bodies=0))[1]
    assert estimate("mechc: [unclosed\n") == (None, 0.0)


def test_a_run_that_projects_with_loops_costs_its_projection_kernel_more():
    """Projection after every step (a quaternion attitude: spherical joint, free joint with three coordinates;
    constraints with ``constraint_projection: true``) over more than three rows: numba compiles the loops,
    1 s. Three rows of each kind are written out straight (``unrolled_projection.py``): no more cost."""
    from mechc.regression.schedule import PROJECTION_COST

    head = "mechc: 1\nname: m\nsimulate:\n  duration: 1.0\n"
    free = "{joint: {type: free, coordinates: [x, y, z]}}"
    euler = head + "bodies:\n  b: {joint: {type: free, coordinates: [x, y, z, a, b, c]}}\n"
    three = head + "bodies:\n" + "".join(f"  b{k}: {free}\n" for k in range(3))
    four = head + "bodies:\n" + "".join(f"  b{k}: {free}\n" for k in range(4))
    told = head + "bodies:\n  b: {joint: {type: spherical}}\n" + "".join(
        f"  c{k}: {{joint: {{type: free, attitude: quaternion}}}}\n" for k in range(3))
    rows = lambda n: "constraints: [" + ", ".join("{expression: x}" for _ in range(n)) + "]\n"  # noqa: E731
    constrained = "mechc: 1\n" + rows(4) + "simulate:\n  constraint_projection: true\n"
    few = "mechc: 1\n" + rows(3) + "simulate:\n  constraint_projection: true\n"
    plain = "mechc: 1\n" + rows(4) + "simulate:\n  constraint_projection: false\n"
    size = lambda text: len("".join(text.split())) * (1 + text.count("joint:"))  # noqa: E731
    for text, loops in ((euler, False), (three, False), (four, True), (told, True), (constrained, True),
                        (few, False), (plain, False)):  # fmt: skip
        assert estimate(text)[1] == size(text) + (PROJECTION_COST if loops else 0.0), text


def test_the_estimate_says_loops_for_exactly_the_shipped_models_whose_runs_project_with_loops(compiled_models):
    """The estimate reads the file; the run decides from the compiled model (``simulate.run``), and the
    kernel is the loops when it is not a straight-line one."""
    import yaml

    from mechc.regression.schedule import _projects
    from mechc.simulate.run import _has_attitudes

    for path in sorted(MODELS.glob("*.yaml")):
        compiled = compiled_models(path.stem)
        runs_project = bool(compiled.settings.constraint_projection or _has_attitudes(compiled))
        loops = compiled.kernels.has("project") and not compiled.kernels.is_straight_line("project")
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        assert _projects(data.get("simulate", {}), data.get("bodies", {}), data) == (runs_project and loops), path.name


def test_an_energy_shaping_controller_costs_its_derivation_more():
    from mechc.regression.schedule import CONTROLLER_COST

    plain = "mechc: 1\nname: m\nhamiltonian: {expression: p**2/2}\n"
    shaped = plain + "controller: {type: ida_pbc}\n"
    assert estimate(shaped)[1] == len("".join(shaped.split())) + CONTROLLER_COST
    assert estimate(plain)[1] == len("".join(plain.split()))


def test_drivers_first_the_most_used_first_each_by_its_cheapest_model_then_longest_first():
    found = [Job(0, "dopri5", 5.0), Job(1, "rk4", 9.0), Job(2, "dopri5", 1.0), Job(3, "dopri5", 7.0),
             Job(4, "rk4", 2.0), Job(5, None, 0.0), Job(6, "stormer_verlet", 3.0)]  # fmt: skip
    assert [j.index for j in order(found)] == [2, 4, 6, 1, 3, 0, 5]


def test_a_free_worker_gets_a_model_whose_driver_is_ready_or_unclaimed_before_one_that_would_wait():
    found = [Job(0, "dopri5", 1.0), Job(1, "dopri5", 8.0), Job(2, "dopri5", 7.0), Job(3, "rk4", 2.0), Job(4, "rk4", 6.0)]
    dispatcher = Dispatcher(found)
    first, second = dispatcher.next(), dispatcher.next()
    assert (first.index, second.index) == (0, 3)  # each compiles one driver
    dispatcher.finished(second, ran=True)  # rk4 is ready, dopri5 still compiling: rk4's other model, not dopri5's longest
    assert dispatcher.next().index == 4
    assert dispatcher.next().index == 1  # nothing else left: it compiles its kernels, then waits on the lock
    dispatcher.finished(first, ran=False)  # model 0 was invalid: dopri5 is not known to be compiled
    assert dispatcher.next().index == 2 and not dispatcher


_PROBE = ("import fcntl, sys\ntry:\n    fcntl.flock(open(sys.argv[1], 'a'), fcntl.LOCK_EX | fcntl.LOCK_NB)\n"
          "except BlockingIOError:\n    sys.exit(3)\n")  # another process holds the lock: exit 3


def _held(lock: Path) -> bool:
    """Whether another process holds ``lock`` (tried from a new process, without waiting)."""
    return subprocess.run([sys.executable, "-c", _PROBE, str(lock)]).returncode == 3


def test_the_driver_compile_lock_is_held_across_processes():
    from mechc.simulate import driver_module
    from mechc.simulate.native_driver import module_name

    with driver_module._compile_lock("rk4_driver"):  # the lock of the current driver module (older ones may be there)
        lock = Path(os.environ["MECHC_CACHE_DIR"]) / "locks" / f"{module_name()}.rk4_driver.lock"
        assert _held(lock)
    assert not _held(lock)  # released


def test_a_generated_module_is_checked_and_written_under_its_lock(tmp_path, monkeypatch):
    """Two processes that both found no module would both write it, the second replacing the first's
    file, whose mtime numba stamps its cache entries with (a cold `mechc check -j 2` compiled the
    drivers again): the look and the write happen under the module's lock."""
    from mechc.codegen import module_loader

    held, real = [], module_loader._write

    def write(source, path, name):
        held.append(_held(tmp_path / "locks" / "mechc_race.lock"))
        return real(source, path, name)

    monkeypatch.setattr(module_loader, "_write", write)
    source = module_loader.GENERATED_HEADER + "X = 1\n"
    path = module_loader.write_module(source, cache_dir=tmp_path, module_name="mechc_race")
    before = os.stat(path)
    module_loader.write_module(source, cache_dir=tmp_path, module_name="mechc_race")
    after = os.stat(path)
    assert held == [True, True] and (after.st_ino, after.st_mtime_ns) == (before.st_ino, before.st_mtime_ns)
    assert not _held(tmp_path / "locks" / "mechc_race.lock")


def _check(directory: Path, jobs: str, out: Path) -> tuple[int, list[str]]:
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    run = subprocess.run([sys.executable, "-m", "mechc", "check", "-j", jobs, str(directory),
                          "--json", str(out / f"j{jobs}.json"), "--junit", str(out / f"j{jobs}.xml")],
                         capture_output=True, text=True, env=environment, timeout=900)  # fmt: skip
    lines = run.stdout.splitlines()
    assert lines[-1].startswith(tuple("0123456789")) and " checks of " in lines[-1], run.stdout + run.stderr
    return run.returncode, lines[:-1]  # the last line holds the elapsed time


def _without_times(data):
    if isinstance(data, dict):
        return {k: _without_times(v) for k, v in data.items() if k not in ("seconds", "time", "timestamp")}
    if isinstance(data, list):
        return [_without_times(v) for v in data]
    return data


def test_the_lines_json_and_junit_are_the_same_whatever_j_although_the_workers_take_other_orders(tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    # Five integrators, a failing model and an invalid one: -j 2 runs them drivers first, then longest first.
    for name in ("pendulum", "mass_spring_2dof", "pendulum_hamiltonian", "mass_spring_2dof_hamiltonian",
                 "double_pendulum_bodies", "energy_shaping_underactuated", "rigid_rod_pendulum"):  # fmt: skip
        (models / f"{name}.yaml").write_text((MODELS / f"{name}.yaml").read_text())
    wrong = "  expect:\n    - {name: wrong_on_purpose, quantity: E, reduction: final, below: -1.0e+6}\n"
    (models / "pendulum.yaml").write_text((MODELS / "pendulum.yaml").read_text().replace("  expect:\n", wrong, 1))
    (models / "aaa_invalid.yaml").write_text("mechc: 1\nname: bad\nparameters: {m: 1}\ncoordinates: {x: {initial: 0}}\n"
                                             "lagrangian: {kinetic: 0.5*m*x_dot**2, potential: k*x**2}\n")  # fmt: skip
    for name in ("pendulum", "mass_spring_2dof", "pendulum_hamiltonian", "mass_spring_2dof_hamiltonian",
                 "double_pendulum_bodies", "energy_shaping_underactuated", "rigid_rod_pendulum"):  # fmt: skip
        golden = MODELS / "golden" / f"{name}.parquet"
        if golden.exists():
            (models / "golden").mkdir(exist_ok=True)
            (models / "golden" / golden.name).write_bytes(golden.read_bytes())
    (code1, lines1), (code2, lines2) = _check(models, "1", tmp_path), _check(models, "2", tmp_path)
    assert code1 == code2 == 2  # the invalid model
    assert lines1 == lines2 and len(lines1) > 60
    assert lines1[0] == f"{models / 'aaa_invalid.yaml'}: INVALID (see above)"
    assert sum(": FAILED: " in line for line in lines1) == 1 and "wrong_on_purpose" in next(l for l in lines1 if "FAILED" in l)
    j1, j2 = (json.loads((tmp_path / f"j{j}.json").read_text()) for j in "12")
    assert _without_times(j1) == _without_times(j2)
    x1, x2 = (ET.parse(tmp_path / f"j{j}.xml").getroot() for j in "12")
    strip = lambda root: [(e.tag, {k: v for k, v in e.attrib.items() if k not in ("time", "timestamp")}, e.text)
                          for e in root.iter()]  # fmt: skip
    assert strip(x1) == strip(x2)


def test_the_workers_are_forked_before_the_files_are_read_so_their_imports_overlap_it(tmp_path, monkeypatch):
    import multiprocessing

    from typer.testing import CliRunner

    from mechc.cli import app
    from mechc.regression import discover as discovery

    seen = []

    def discover(paths):
        seen.append(len(multiprocessing.active_children()))  # the workers of -j 2, already running
        return []

    monkeypatch.setattr(discovery, "discover", discover)
    result = CliRunner().invoke(app, ["check", "-j", "2", str(tmp_path)])
    assert result.exit_code == 2 and "no model files" in result.output
    assert seen == [2] and not multiprocessing.active_children()  # and shut down when nothing is found


def test_at_most_as_many_workers_as_paths_when_all_are_files(tmp_path):
    from mechc.cli.check import _most_workers

    one = tmp_path / "a.yaml"
    assert _most_workers([one], 4) == 1 and _most_workers([one, one], 4) == 2 and _most_workers([one] * 9, 4) == 4
    assert _most_workers([tmp_path], 4) == 4 and _most_workers([one, tmp_path], 3) == 3  # a directory: any number


def test_a_directory_with_one_model_checks_the_same_at_j_2_its_workers_left_unused(tmp_path):
    (tmp_path / "pendulum.yaml").write_text((MODELS / "pendulum.yaml").read_text())
    (tmp_path / "golden").mkdir()
    (tmp_path / "golden" / "pendulum.parquet").write_bytes((MODELS / "golden" / "pendulum.parquet").read_bytes())
    (code1, lines1), (code2, lines2) = _check(tmp_path, "1", tmp_path), _check(tmp_path, "2", tmp_path)
    assert code1 == code2 == 0 and lines1 == lines2 and len(lines1) > 3

"""The cache key covers everything that shapes generated code, and nothing that is a runtime input.

The key is a hash of the whole canonical model minus the runtime fields declared in
``mechc.schema.runtime_fields``. Three kinds of evidence:

* the edits a user reported served stale results give a new key and the new physics;
* every leaf of every shipped model, mutated, changes the key unless it is declared
  runtime (hashing only, no compiling);
* changing every runtime field of a shipped model leaves its generated module
  byte-identical (so leaving them out of the key is right).
"""

from __future__ import annotations

import copy
import math
import os

import numpy as np
import pytest
import yaml

from mechc.codegen.cache import content_hash
from mechc.errors import ModelError
from mechc.pipeline import compile_model, derive_model
from mechc.schema import validate
from mechc.schema.runtime_fields import canonical_data, is_runtime, runtime_fields
from mechc.source import load_source_text

from .conftest import MODELS

SHIPPED = sorted(path.name for path in MODELS.glob("*.yaml"))


def _valid(text: str, file: str = "<edited>"):
    return validate(load_source_text(text, file))


def _edited(name: str, old: str, new: str) -> str:
    text = (MODELS / name).read_text()
    assert text.count(old) == 1, f"{old!r} must occur once in {name}"
    return text.replace(old, new)


# --- the reported edits: a new key and the new result ---------------------------------------------

PLANAR = "planar_manipulator.yaml"
PLANAR_EDITS = {
    "mass": ("mass: m1", "mass: 3*m1"),
    "gravity": ("gravity: [0, -g, 0]", "gravity: [-g, 0, 0]"),
    "offset": ("offset: [l1, 0, 0]", "offset: [0.5*l1, 0, 0]"),
    "axis": ("axis: [0, 0, 1], coordinate: psi2", "axis: [0, 0, -1], coordinate: psi2"),
    "centre_of_mass": ("centre_of_mass: [l1/2, 0, 0]", "centre_of_mass: [l1/3, 0, 0]"),
    "shape": ("shape: {type: rod, length: l1}", "shape: {type: rod, length: 2*l1}"),
    "inertia": ("moments: [0, m2*l2**2/12, m2*l2**2/12]", "moments: [0, m2*l2**2/3, m2*l2**2/3]"),
    "point": ("position: [l2, 0, 0]", "position: [l2/2, 0, 0]"),
    "load": ("torque: [0, 0, tau]", "torque: [0, 0, tau + 2]"),
    "parent": ("parent: link1", "parent: world"),
}


@pytest.fixture(scope="module")
def planar_cache(tmp_path_factory):
    """One cache shared by the original and every edit, as a user editing the file would have."""
    return tmp_path_factory.mktemp("planar_cache")


def _at_start(compiled):
    """q_ddot, the observed quantities by name and M at the initial state with the default parameters."""
    x0, p = compiled.initial_state.copy(), compiled.parameter_defaults.copy()
    # The generated kernels are plain Python functions (numba compiles them for a run): evaluated
    # as Python here, so that each edit costs no compile.
    rates = np.zeros(compiled.kernels.n_rates)
    assert compiled.module.rhs(0.0, x0, p, rates) == 0
    dx = rates[: len(x0)]
    observed = np.zeros(len(compiled.observed_names))
    compiled.module.observe(0.0, x0, p, rates, observed)
    n = len(compiled.coordinate_names)
    return dx[n:], dict(zip(compiled.observed_names, observed)), compiled.mass_matrix_at()


def _planar_physics(edit: str, before, after) -> None:
    """What each edit must do to the two-link arm at rest at (psi1, psi2) = (0.4, 0.9) (gravity -y)."""
    m1, m2, l1, l2, g = 2.0, 1.5, 1.0, 0.8, 9.81
    a, b = 0.4, 0.9
    (qdd0, out0, M0), (qdd1, out1, M1) = before, after
    elbow = np.array([l1 * math.cos(a), l1 * math.sin(a)])
    tool1 = np.array([out1["tool_x"], out1["tool_y"]])
    if edit == "mass":  # V gains 2 m1 g y_c1, y_c1 = l1/2 sin(psi1)
        assert out1["V"] - out0["V"] == pytest.approx(2 * m1 * g * l1 / 2 * math.sin(a))
    elif edit == "gravity":  # V = g * sum m x_c
        x_c1, x_c2 = l1 / 2 * math.cos(a), l1 * math.cos(a) + l2 / 2 * math.cos(a + b)
        assert out1["V"] == pytest.approx(g * (m1 * x_c1 + m2 * x_c2))
    elif edit == "offset":
        expected = 0.5 * elbow + l2 * np.array([math.cos(a + b), math.sin(a + b)])
        assert tool1 == pytest.approx(expected)
    elif edit == "axis":  # link 2 turns the other way
        assert tool1 == pytest.approx(elbow + l2 * np.array([math.cos(a - b), math.sin(a - b)]))
    elif edit == "centre_of_mass":
        assert out1["V"] - out0["V"] == pytest.approx(m1 * g * (l1 / 3 - l1 / 2) * math.sin(a))
    elif edit == "shape":  # rod inertia m L^2 / 12 about its centre: L -> 2 L adds m1 l1^2 / 4 to M_11
        assert M1 - M0 == pytest.approx(np.array([[m1 * l1**2 / 4, 0.0], [0.0, 0.0]]))
    elif edit == "inertia":  # Izz of link 2 grows by m2 l2^2 (1/3 - 1/12), seen by both joints
        assert M1 - M0 == pytest.approx(np.full((2, 2), m2 * l2**2 / 4))
    elif edit == "point":
        assert tool1 == pytest.approx(elbow + l2 / 2 * np.array([math.cos(a + b), math.sin(a + b)]))
    elif edit == "load":  # 2 N m more on link 1: M (q_ddot' - q_ddot) = (2, 0)
        assert M0 @ (qdd1 - qdd0) == pytest.approx(np.array([2.0, 0.0]))
    elif edit == "parent":  # link 2 hangs from the world at (l1, 0, 0), psi2 absolute
        assert tool1 == pytest.approx(np.array([l1 + l2 * math.cos(b), l2 * math.sin(b)]))
    else:  # pragma: no cover
        raise AssertionError(edit)


@pytest.mark.parametrize("edit", sorted(PLANAR_EDITS))
def test_each_edit_of_the_planar_manipulator_gives_a_new_key_and_the_new_physics(edit, planar_cache, tmp_path):
    original_text = (MODELS / PLANAR).read_text()
    edited_text = _edited(PLANAR, *PLANAR_EDITS[edit])
    original, edited = _valid(original_text, str(MODELS / PLANAR)), _valid(edited_text)
    assert content_hash(edited) != content_hash(original)
    before = compile_model(original, cache_dir=planar_cache)
    after = compile_model(edited, cache_dir=planar_cache)
    assert after.module.__file__ != before.module.__file__
    _planar_physics(edit, _at_start(before), _at_start(after))


@pytest.fixture(scope="module")
def bodies_cache(tmp_path_factory):
    return tmp_path_factory.mktemp("bodies_cache")


def _final_state(model, cache_dir):
    run = compile_model(model, cache_dir=cache_dir).simulate(integrator="rk4", duration=1.0, dt=0.1)
    assert run.outcome.ok
    return np.array([run.column(name)[-1] for name in run.state_names])


def test_heavier_second_bob_changes_the_double_pendulum_trajectory(bodies_cache):
    name = "double_pendulum_bodies.yaml"
    original = _valid((MODELS / name).read_text(), str(MODELS / name))
    heavier = _valid(_edited(name, "mass: m2", "mass: 3*m2"))
    assert content_hash(heavier) != content_hash(original)
    first, second = _final_state(original, bodies_cache), _final_state(heavier, bodies_cache)
    assert not np.allclose(first, second, rtol=1e-6, atol=1e-9)


def test_flipped_gravity_mirrors_the_initial_acceleration_and_changes_the_trajectory(bodies_cache):
    name = "double_pendulum_bodies.yaml"
    original = _valid((MODELS / name).read_text(), str(MODELS / name))
    flipped = _valid(_edited(name, "gravity: [0, -g, 0]", "gravity: [0, g, 0]"))
    assert content_hash(flipped) != content_hash(original)
    down, up = compile_model(original, cache_dir=bodies_cache), compile_model(flipped, cache_dir=bodies_cache)
    assert not np.any(down.initial_state[2:]), "the model starts at rest"
    # At rest q_ddot = -M^-1 dV/dq, and V is linear in g: flipping g flips q_ddot.
    assert _at_start(up)[0] == pytest.approx(-_at_start(down)[0])
    assert not np.allclose(_final_state(original, bodies_cache), _final_state(flipped, bodies_cache), atol=1e-6)


# --- every field of every shipped model -----------------------------------------------------------

MAX_TRIES = 6


def _leaves(node, path=()):
    """(path, value) of every scalar under ``node`` (dicts, lists and scalars as read from YAML)."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _leaves(value, (*path, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _leaves(value, (*path, index))
    else:
        yield path, node


def _field(path) -> str:
    return next((step for step in reversed(path) if isinstance(step, str)), "")


def _string_pool() -> dict[str, list[str]]:
    """Strings seen under each field name in the shipped models: other valid choices for a field."""
    pool: dict[str, set[str]] = {}
    for name in SHIPPED:
        for path, value in _leaves(yaml.safe_load((MODELS / name).read_text())):
            if isinstance(value, str) and len(value) < 40:
                pool.setdefault(_field(path), set()).add(value)
    return {field: sorted(values) for field, values in pool.items()}


def _mutations(value, field: str, pool):
    """Other values for a leaf, most likely valid first."""
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, int):
        return [value + 1, value + 2, 2 * value + 3]
    if isinstance(value, float):
        return [value + 1.0, 0.5 * value + 0.25, 2.0 * value + 3.0]
    if isinstance(value, str):
        others = [s for s in pool.get(field, ()) if s != value]
        return [f"2*({value})", f"({value}) + 1", *others, f"{value}_x"]
    return [1.0, "x"]  # an empty (null) field


def _set(data, path, value):
    changed = copy.deepcopy(data)
    node = changed
    for step in path[:-1]:
        node = node[step]
    node[path[-1]] = value
    return changed


def _key_of(data):
    try:
        model = _valid(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    except ModelError:
        return None
    return content_hash(model), model


def _exists(data, path) -> bool:
    node = data
    for step in path:
        try:
            node = node[step]
        except (KeyError, IndexError, TypeError):
            return False
    return True


def _fields_to_mutate(data, dump):
    """Every leaf of the file, and every defaulted leaf of the canonical model whose parent is in the file."""
    yield from _leaves(data)
    for path, value in _leaves(dump):
        if not _exists(data, path) and isinstance(_parent(data, path), dict):
            yield path, value


def _parent(data, path):
    node = data
    for step in path[:-1]:
        try:
            node = node[step]
        except (KeyError, IndexError, TypeError):
            return None
    return node


@pytest.mark.parametrize("name", SHIPPED)
def test_every_field_either_changes_the_key_or_is_declared_runtime(name):
    pool = _string_pool()
    data = yaml.safe_load((MODELS / name).read_text())
    base_key, base = _key_of(data)
    patterns = runtime_fields(canonical_data(base.spec))
    wrong, tested, runtime_tested = [], 0, 0
    for path, value in _fields_to_mutate(data, canonical_data(base.spec)):
        for mutation in _mutations(value, _field(path), pool)[:MAX_TRIES]:
            outcome = _key_of(_set(data, path, mutation))
            if outcome is None:
                continue  # an invalid model: this mutation says nothing about the key
            tested += 1
            runtime = is_runtime(path, patterns)
            runtime_tested += runtime
            if (outcome[0] == base_key) != runtime:
                wrong.append(f"{'.'.join(map(str, path))}: {value!r} -> {mutation!r} "
                             f"({'runtime, key changed' if runtime else 'shapes code, key unchanged'})")  # fmt: skip
            break
    assert not wrong, "\n".join(wrong)
    assert tested >= 10 and runtime_tested >= 3, (tested, runtime_tested)


# --- runtime fields do not shape the generated module ---------------------------------------------


@pytest.mark.parametrize("name", SHIPPED)
def test_changing_every_runtime_field_leaves_the_generated_module_unchanged(name):
    pool = _string_pool()
    data = yaml.safe_load((MODELS / name).read_text())
    base_key, base = _key_of(data)
    dump = canonical_data(base.spec)
    patterns = runtime_fields(dump)
    changed, count = data, 0
    for path, value in list(_fields_to_mutate(data, dump)):
        if not is_runtime(path, patterns):
            continue
        for mutation in _mutations(value, _field(path), pool)[:MAX_TRIES]:
            candidate = _set(changed, path, mutation)
            if _key_of(candidate) is not None:
                changed, count = candidate, count + 1
                break
    key, model = _key_of(changed)
    assert count >= 3
    assert key == base_key
    assert _in_fresh_process(_generated_text, model) == _in_fresh_process(_generated_text, base)


def _generated_text(model) -> str:
    from mechc.codegen.generate import module_source

    return module_source(derive_model(model), "k")


def _in_fresh_process(function, *args) -> str:
    """``function(*args)`` in a forked child: both sides of a comparison start from the same process state.

    (The text of a derivation depends on the symbols created before it in the process,
    e.g. the numbering of symengine's dummies, so two derivations in one process differ.)
    """
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        status = 1
        try:
            os.close(read)
            with os.fdopen(write, "wb") as out:
                out.write(function(*args).encode())
            status = 0
        finally:
            os._exit(status)
    os.close(write)
    with os.fdopen(read, "rb") as pipe:
        data = pipe.read()
    _, status = os.waitpid(pid, 0)
    assert status == 0, "the child failed"
    return data.decode()


def test_the_generator_digest_covers_every_module_of_mechc():
    """Any source file of the package (the drivers, the printer, the schema ...) is part of the key."""
    from pathlib import Path

    import mechc
    from mechc.codegen.generator_digest import generator_files

    root = Path(mechc.__file__).parent
    covered = {path.relative_to(root).as_posix() for path in generator_files()}
    for path in root.rglob("*.py"):
        assert path.relative_to(root).as_posix() in covered
    assert {"simulate/driver_source.py", "simulate/driver_module.py", "codegen/kernel_abi.py"} <= covered


def test_every_source_file_of_mechc_is_in_every_key_of_kept_machine_code(monkeypatch):
    """Edit any one file of the package (one byte more): the key of the generated module and of every kind of
    object code mechc keeps changes - the drivers' entries and their module's name (its text is assembled
    from these files), the straight-line kernels' and the kept cfunc kernels' (the Jacobian's is a
    straight-line kernel's: ``object_cache.entry_key``). All go through ``object_cache.machine_code_key``. Derived from the package, not from a hand-kept list of "the files that shape machine code",
    which forgot the typing extensions and the compile flags of the drivers."""
    from pathlib import Path

    from mechc.codegen import generator_digest as digest_module
    from mechc.codegen import kept_cfunc, object_cache
    from mechc.simulate import native_driver

    def keys() -> tuple:
        digest_module.generator_digest.cache_clear()
        object_cache._toolchain.cache_clear()
        return (digest_module.generator_digest(), native_driver.entry_key("rk4_driver_c"),
                native_driver.module_name(),  # so another mechc's driver files are never met as foreign
                object_cache.entry_key("m", "rhs"), kept_cfunc.entry_key("m", "project"))  # fmt: skip

    original = keys()
    read_bytes = Path.read_bytes
    for edited in digest_module.generator_files():
        monkeypatch.setattr(Path, "read_bytes", lambda self, e=edited: read_bytes(self) + (b"#" if self == e else b""))
        changed = keys()
        assert all(a != b for a, b in zip(original, changed)), edited
    monkeypatch.setattr(Path, "read_bytes", read_bytes)
    assert keys() == original

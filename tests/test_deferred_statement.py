"""The expanded statement of a tree of bodies (T, H, M, p, h and f) is built only when something reads it.

The kernels of a tree take q̈ from the articulated-body recursion and T, H from the tree energy, so
compiling and simulating one never expands T or differentiates it (``system/deferred.py``); reading
a field builds it, and what it holds then is exactly what an eager derivation gives.
"""

from __future__ import annotations

import pytest

from benchmarks.n_link_bodies import n_link_bodies_yaml
from mechc.codegen.generate import module_source
from mechc.derive import derive
from mechc.derive.size_budget import check_derived_size
from mechc.pipeline import compile_model, derive_model, load_model
from mechc.schema import validate
from mechc.source import load_source_text
from mechc.system import build_system
from mechc.system.deferred import pending

from .conftest import MODELS
from .test_articulated_body import BRANCHED_TREE

SYSTEM_STATEMENT = ("lagrangian", "kinetic", "hamiltonian", "mass_matrix", "momenta", "bias_forces")
TREES = [BRANCHED_TREE, n_link_bodies_yaml(5), MODELS / "free_rigid_body.yaml", MODELS / "double_pendulum_bodies.yaml"]
TREE_IDS = ["branched_tree", "chain_5", "free_rigid_body", "double_pendulum_bodies"]


def _model(source):
    return load_model(source) if not isinstance(source, str) else validate(load_source_text(source))


def _unbuilt(eom) -> list[str]:
    return [name for obj, name in ((eom, "kinetic"), (eom, "hamiltonian"), (eom, "mass_matrix"),
                                   (eom.solve, "matrix"), (eom.solve, "rhs")) if pending(obj, name)]  # fmt: skip


@pytest.mark.parametrize("source", TREES, ids=TREE_IDS)
def test_deriving_checking_and_generating_a_tree_builds_no_expanded_statement(source, monkeypatch):
    import mechc.system.rigid_bodies as rigid_bodies

    expansions = []
    expand = rigid_bodies.rigid_body_energy
    monkeypatch.setattr(rigid_bodies, "rigid_body_energy", lambda *a, **k: expansions.append(1) or expand(*a, **k))
    model = _model(source)
    system = build_system(model)
    eom = derive(system, location=model.location)
    check_derived_size(eom, model)
    module_source(eom, "digest")
    assert expansions == []  # T, M and p of the bodies by their velocity Jacobians: never computed
    assert [name for name in SYSTEM_STATEMENT if not pending(system, name)] == []
    assert _unbuilt(eom) == ["kinetic", "hamiltonian", "mass_matrix", "matrix", "rhs"]


def test_compiling_and_simulating_a_chain_builds_no_expanded_statement(tmp_path):
    path = tmp_path / "chain.yaml"
    path.write_text(n_link_bodies_yaml(4, duration=0.05))
    compiled = compile_model(path, cache_dir=tmp_path / "cache")  # with the checks at the initial state
    run = compiled.simulate()
    assert len(run.times) > 1
    assert _unbuilt(compiled.equations) == ["kinetic", "hamiltonian", "mass_matrix", "matrix", "rhs"]


@pytest.mark.parametrize("source", TREES, ids=TREE_IDS)
def test_the_statement_built_when_read_is_the_eager_one(source):
    model = _model(source)
    deferred = derive(build_system(model), location=model.location)
    eager_system = build_system(model)
    for name in SYSTEM_STATEMENT:  # read: built before deriving, so derive_lagrange takes them as they are
        getattr(eager_system, name)
    eager = derive(eager_system, location=model.location)
    assert _unbuilt(eager) == []
    # −∂L/∂t and ∂H/∂t of the eager derivation, which the deferred one takes as zero (nothing moves with t)
    assert eager.energy_balance == deferred.energy_balance
    assert eager.energy_balance.explicit_time == 0 and eager.energy_balance.time_derivative == 0
    assert deferred.solve.matrix == eager.solve.matrix and deferred.solve.rhs == eager.solve.rhs
    assert deferred.mass_matrix == eager.mass_matrix
    assert deferred.kinetic == eager.kinetic and deferred.hamiltonian == eager.hamiltonian
    assert deferred.potential == eager.potential and deferred.rates == eager.rates
    assert deferred.tree_energy == eager.tree_energy and deferred.recursive_solve == eager.recursive_solve
    assert _unbuilt(deferred) == []


def test_a_tree_moving_with_time_is_derived_eagerly_with_its_time_derivative():
    text = n_link_bodies_yaml(2).replace("gravity: [0, -g, 0]", "gravity: [0, -g*(1 + sin(t)/10), 0]")
    model = validate(load_source_text(text))
    system = build_system(model)
    assert system.tree.depends_on_time
    eom = derive_model(model)
    assert _unbuilt(eom) == []
    assert eom.energy_balance.explicit_time != 0  # −∂L/∂t of the varying gravity, not assumed zero
    assert eom.recursive_solve is not None and eom.tree_energy is not None


def test_a_deferred_statement_pickles_as_its_value():
    import pickle

    eom = derive_model(_model(n_link_bodies_yaml(3)))
    copy = pickle.loads(pickle.dumps(eom.solve))
    assert copy.matrix == eom.solve.matrix and not pending(copy, "matrix")

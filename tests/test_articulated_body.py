"""The articulated-body algorithm (derive/articulated_body.py) against the Lagrange route.

The rhs kernel of a tree of bodies computes q̈ by Featherstone's articulated-body
recursion (Newton–Euler, notes §3.6), not by solving M q̈ = f. The two are independent
derivations of the same equations: M and f come from the body Jacobians and d'Alembert
(notes eqs. 4.48–4.52, 4.79), the recursion from spatial velocities, articulated inertias
and forces. Here both are evaluated numerically at random states, step by step, and q̈
must agree; the compiled kernel must agree with both, and report a singular mass matrix
where the Lagrange route does.
"""

from __future__ import annotations

import textwrap
from dataclasses import replace

import numpy as np
import pytest
import symengine as se

from benchmarks.n_link_bodies import n_link_bodies_yaml
from mechc.codegen.generate import module_source
from mechc.codegen.module_loader import load_generated_module
from mechc.pipeline import derive_model, load_model

from .conftest import MODELS

# q̈ from two derivations, both in double precision: agreement to round-off of O(10) operations
# per entry on values of order 1–100 (measured below 1e-12 relative).
AGREEMENT_RTOL = 1e-9

# A tree that uses every feature the recursion handles: a slider on a tilted axis (prismatic,
# axis normalised), two branches on it with a non-axis-aligned revolute joint and ZYX and
# axis-angle joint placements, full inertia matrices with products, a body welded on by a fixed
# joint, loads in the body and world frames, a hand-written spring and a damping force, and
# gravity along no axis.
BRANCHED_TREE = """
mechc: 1
name: branched_tree
parameters: {m0: 2.0, m1: 0.7, m2: 1.1, m3: 0.4, l: 0.6, k: 3.0, c: 0.2, F: 0.5, T: 0.3, g: 9.81,
             a: 0.3, b: -0.4, yaw: 0.25}
coordinates: {s: 0.1, q1: 0.4, q2: -0.7}
bodies:
  slider:
    joint: {type: prismatic, axis: [1, 1, 0], coordinate: s}
    offset: [0.1, 0, 0.2]
    mass: m0
    centre_of_mass: [0.05, 0, 0.02]
    inertia: {about: centre_of_mass, moments: [0.02, 0.03, 0.04], products: [0.001, -0.002, 0.003]}
  arm:
    parent: slider
    joint: {type: revolute, axis: [0, 1, 1], coordinate: q1}
    offset: [0, 0.1, 0]
    orientation: {zyx: [a, b, yaw]}
    mass: m1
    centre_of_mass: [l/2, 0.01, -0.02]
    inertia:
      about: centre_of_mass
      matrix: [[0.01, 0.001, 0.0], [0.001, 0.03, -0.002], [0.0, -0.002, 0.025]]
  hand:
    parent: arm
    joint: {type: fixed}
    offset: [l, 0, 0]
    orientation: {axis: [0, 0, 1], angle: pi/5}
    mass: m3
    centre_of_mass: [0.05, 0.02, 0]
    inertia: {about: centre_of_mass, moments: [0.001, 0.002, 0.0015]}
  flap:
    parent: slider
    joint: {type: revolute, axis: [1, 0, 0], coordinate: q2}
    offset: [0, -0.1, 0.05]
    orientation: {axis: [0, 1, 0], angle: 0.3}
    mass: m2
    centre_of_mass: [0, 0, -l]
    inertia: {about: centre_of_mass, moments: [0.05, 0.05, 0.01], products: [0.0, 0.004, 0.0]}
gravity: [0.5, -1.0, -g]
lagrangian:
  potential: k/2*s**2 + k/4*(q1 - 0.2)**2
forces:
  q2: -c*q2_dot
loads:
  push: {body: hand, point: [0.1, 0, 0], force: [F, 0, -F*q1_dot], frame: body}
  twist: {body: flap, torque: [T*sin(t), 0, 0.5*T], frame: world}
simulate: {duration: 1.0, dt: 0.01}
"""

PRESCRIBED = """
mechc: 1
name: prescribed
parameters: {m: 1.0, l: 1.0, g: 9.81}
coordinates: {q: 0.3}
bodies:
  driven:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: 0.5*sin(t)}
    mass: m
    centre_of_mass: [l, 0, 0]
  free:
    parent: driven
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    offset: [l, 0, 0]
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
simulate: {duration: 1.0, dt: 0.01}
"""

ROTOR = """
mechc: 1
name: rotor
parameters: {m: 1.0, l: 1.0, g: 9.81, J: 0.1}
coordinates: {q: 0.3}
bodies:
  link:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
lagrangian:
  kinetic: J/2*q_dot**2
simulate: {duration: 1.0, dt: 0.01}
"""

MASSLESS_TIP = """
mechc: 1
name: massless_tip
parameters: {m: 1.0, l: 1.0, g: 9.81, m_tip: 0.0}
coordinates: {q1: 0.3, q2: 0.1}
bodies:
  link:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}
    mass: m
    centre_of_mass: [l, 0, 0]
  tip:
    parent: link
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q2}
    offset: [l, 0, 0]
    mass: m_tip
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
simulate: {duration: 1.0, dt: 0.01}
"""

# IDA-PBC on a pendulum built from bodies: the controller's forces are added after the bodies
# (derive/legendre.py), and must reach the recursion's joint forces.
SHAPED_PENDULUM = """
mechc: 1
name: body_pendulum_shaped
parameters: {m: 1.0, l: 1.0, g: 9.81, K: 5.0, d: 1.0, qs: 0.8}
coordinates: {q: 0.2}
bodies:
  link:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    centre_of_mass: [0, -l, 0]
gravity: [0, -g, 0]
controller:
  ida_pbc:
    G: [[1]]
    controls: [u]
    V_d: K/2*(q - qs)**2
    D_d: [[d]]
    equilibrium: {q: qs}
simulate: {duration: 10.0, dt: 0.01}
"""

# A puck on a planar joint held on the line y = 0 against gravity along −y.
PUCK_ON_A_LINE = """
mechc: 1
name: puck_on_a_line
parameters: {m: 0.7, g: 9.81, r: 0.1}
coordinates: {x: {initial: 0.0, rate: 0.5}, y: 0.0, theta: {initial: 0.0, rate: 2.0}}
bodies:
  puck:
    joint: {type: planar, coordinates: [x, y, theta]}
    mass: m
    inertia: shape
    shape: {type: cylinder, radius: r, length: 0.02, axis: z}
gravity: [0, -g, 0]
constraints:
  - name: line
    holonomic: y
simulate: {duration: 2.0, dt: 0.01, integrator: dopri5}
"""

SHIPPED = ["planar_manipulator", "double_pendulum_bodies", "spherical_pendulum", "rigid_rod_pendulum",
           "free_rigid_body", "puck_on_incline"]  # fmt: skip


def _model(tmp_path, name, text):
    path = tmp_path / f"{name}.yaml"
    path.write_text(textwrap.dedent(text))
    return load_model(path)


def _values(model, eom, rng):
    """Symbol -> number at a random state, the model's parameters and a random time."""
    n = len(eom.coordinate_names)
    state = np.concatenate([rng.uniform(-1.2, 1.2, n), rng.uniform(-2.0, 2.0, n)])
    values = {eom.time: se.RealDouble(float(rng.uniform(0, 3)))}
    values.update((s, se.RealDouble(float(v))) for s, v in zip(eom.state, state))
    values.update((s, se.RealDouble(model.parameters[name].value)) for s, name in zip(eom.parameters, eom.parameter_names))
    return values, state


def _lagrange_accelerations(eom, values) -> np.ndarray:
    """q̈ = M⁻¹ f with M and f of the Lagrange/d'Alembert route, evaluated numerically."""
    n = len(eom.solve.unknowns)
    M = np.array([[float(eom.solve.matrix[i][j].xreplace(values)) for j in range(n)] for i in range(n)])
    f = np.array([float(se.sympify(e).xreplace(values)) for e in eom.solve.rhs])
    return np.linalg.solve(M, f)


def _recursive_accelerations(recursive, values) -> tuple[np.ndarray, np.ndarray]:
    """q̈ and the pivots D_i of the articulated-body recursion, evaluated step by step."""
    known = dict(values)
    for symbol, expression in recursive.steps:
        known[symbol] = se.RealDouble(float(expression.xreplace(known)))
    evaluate = lambda e: float(se.sympify(e).xreplace(known))  # noqa: E731
    return np.array([evaluate(v) for v in recursive.values]), np.array([evaluate(d) for d in recursive.pivots])


def _recursive_mass_matrix(recursive, values) -> np.ndarray:
    """M from the composite-rigid-body steps, evaluated step by step."""
    known = dict(values)
    for symbol, expression in recursive.mass_steps:
        known[symbol] = se.RealDouble(float(expression.xreplace(known)))
    n = int(round((np.sqrt(8 * len(recursive.mass_entries) + 1) - 1) / 2))
    M = np.zeros((n, n))
    entries = iter(recursive.mass_entries)
    for i in range(n):
        for j in range(i + 1):
            M[i, j] = M[j, i] = float(se.sympify(next(entries)).xreplace(known))
    return M


def _assert_agree(model, eom, seed, states=6):
    """q̈ of the articulated-body recursion equals M⁻¹f, and M of the composite-rigid-body
    recursion equals M of the body Jacobians (4.52), at random states."""
    rng = np.random.default_rng(seed)
    n = len(eom.solve.unknowns)
    for _ in range(states):
        values, _ = _values(model, eom, rng)
        expected = _lagrange_accelerations(eom, values)
        recursive, pivots = _recursive_accelerations(eom.recursive_solve, values)
        assert np.all(pivots > 0)
        scale = max(1.0, float(np.max(np.abs(expected))))
        np.testing.assert_allclose(recursive, expected, rtol=0, atol=AGREEMENT_RTOL * scale)
        M = np.array([[float(eom.solve.matrix[i][j].xreplace(values)) for j in range(n)] for i in range(n)])
        np.testing.assert_allclose(_recursive_mass_matrix(eom.recursive_solve, values), M, rtol=0,
                                   atol=AGREEMENT_RTOL * max(1.0, float(np.max(np.abs(M)))))  # fmt: skip


@pytest.mark.parametrize("name", SHIPPED)
def test_recursion_equals_lagrange_for_the_shipped_mechanisms(name):
    """Every shipped tree of bodies takes the recursion, and its q̈ equals M⁻¹f (4.79) at random states."""
    model = load_model(MODELS / f"{name}.yaml")
    eom = derive_model(model)
    assert eom.recursive_solve is not None
    _assert_agree(model, eom, seed=sum(map(ord, name)))


def test_recursion_equals_lagrange_on_a_branched_tree_with_every_feature(tmp_path):
    """Prismatic on a tilted axis, branches, a skew revolute axis, a fixed joint, loads, springs, damping."""
    model = _model(tmp_path, "branched_tree", BRANCHED_TREE)
    eom = derive_model(model)
    assert eom.recursive_solve is not None
    _assert_agree(model, eom, seed=7, states=10)


@pytest.mark.parametrize("n", [1, 4, 9])
def test_recursion_equals_lagrange_on_the_n_link_chain(tmp_path, n):
    model = _model(tmp_path, f"chain{n}", n_link_bodies_yaml(n))
    eom = derive_model(model)
    _assert_agree(model, eom, seed=n)


def _spatial_chain_yaml(n: int) -> str:
    """n links in 3D, joint axes cycling through x, y, z and (0, 1, 1)/√2, full inertias, offsets
    off the axes: world rotations that do not merge into one angle."""
    axes = ["[1, 0, 0]", "[0, 1, 0]", "[0, 0, 1]", "[0, 1, 1]"]
    lines = ["mechc: 1", f"name: spatial_chain_{n}", "parameters:", "  g: 9.81"]
    lines += [f"  m{k}: {1.0 + 0.1 * k}" for k in range(1, n + 1)]
    lines += ["coordinates:"] + [f"  q{k}: {0.1 * k:.2f}" for k in range(1, n + 1)]
    lines.append("bodies:")
    for k in range(1, n + 1):
        lines += [f"  b{k}:", f"    parent: {'world' if k == 1 else f'b{k - 1}'}",
                  f"    joint: {{type: revolute, axis: {axes[k % 4]}, coordinate: q{k}}}"]  # fmt: skip
        lines += ["    offset: [0.1, 0, -0.3]"] if k > 1 else []
        lines += [f"    mass: m{k}", "    centre_of_mass: [0.05, 0.02, -0.15]",
                  "    inertia: {about: centre_of_mass, moments: [0.01, 0.02, 0.015], products: [0.001, 0.002, -0.001]}"]  # fmt: skip
    return "\n".join(lines + ["gravity: [0, 0, -g]", "simulate: {duration: 1.0, dt: 0.01}"]) + "\n"


def test_recursion_equals_lagrange_on_a_spatial_chain(tmp_path):
    """Six links turning about x, y, z and a skew axis in turn (measured at twelve links: 5e-13)."""
    model = _model(tmp_path, "spatial_chain", _spatial_chain_yaml(6))
    _assert_agree(model, derive_model(model), seed=11, states=4)


def test_the_recursion_is_linear_in_n(tmp_path):
    """O(n): every link of the planar chain adds the same number of steps (the Lagrange route's
    M alone has n(n+1)/2 entries, each a sum over the links below)."""
    counts = {n: len(derive_model(_model(tmp_path, f"chain{n}", n_link_bodies_yaml(n))).recursive_solve.steps)
              for n in (5, 10, 20)}  # fmt: skip
    assert (counts[20] - counts[10]) == 2 * (counts[10] - counts[5])


@pytest.mark.parametrize("text", [PRESCRIBED, ROTOR], ids=["prescribed_joint", "hand_written_kinetic"])
def test_trees_the_recursion_does_not_cover_keep_the_linear_solve(tmp_path, text):
    """A joint on an expression of t (prescribed motion) or a hand-written T(q̇): M q̈ = f is solved."""
    eom = derive_model(_model(tmp_path, "other", text))
    assert eom.recursive_solve is None
    assert eom.solve is not None


def test_controller_forces_reach_the_recursion(tmp_path):
    """IDA-PBC (eq. 4.196) adds its forces after the bodies are built: the recursion's q̈ equals
    M⁻¹f with them, and the shaped equilibrium q* (4.199) is one: q̈(q*, 0) = 0."""
    model = _model(tmp_path, "shaped", SHAPED_PENDULUM)
    eom = derive_model(model)
    assert eom.recursive_solve is not None
    _assert_agree(model, eom, seed=5)
    values, _ = _values(model, eom, np.random.default_rng(0))
    values.update({eom.state[0]: se.RealDouble(0.8), eom.state[1]: se.RealDouble(0.0)})
    qdd, _ = _recursive_accelerations(eom.recursive_solve, values)
    assert abs(qdd[0]) < 1e-12


def test_a_constrained_tree_solves_the_saddle_point_system(tmp_path):
    """Bodies with a constraint keep the saddle-point solve (eq. 4.87): the puck stays on y = 0,
    the multiplier is the normal force m g, x moves uniformly and the spin is constant."""
    from mechc.pipeline import compile_model

    path = tmp_path / "puck_on_a_line.yaml"
    path.write_text(PUCK_ON_A_LINE)
    eom = derive_model(load_model(path))
    assert eom.recursive_solve is None and eom.solve.saddle_point == 1
    run = compile_model(path).simulate()
    m, g = 0.7, 9.81
    assert np.max(np.abs(run.column("y"))) < 1e-12
    np.testing.assert_allclose(run.column("line"), m * g, rtol=1e-12)
    np.testing.assert_allclose(run.column("x"), 0.5 * run.times, atol=1e-12)
    np.testing.assert_allclose(run.column("theta_dot"), 2.0, rtol=1e-12)


def _module(eom, tmp_path, name):
    """The compiled kernels of ``eom``'s generated module (``kernels.rhs(t, x, p, dx)`` calls the machine code)."""
    from mechc.codegen.native import ModelKernels

    module = load_generated_module(module_source(eom, name), cache_dir=tmp_path / name, module_name=f"mechc_test_aba_{name}")
    return ModelKernels(module)


def _parameters(model, eom):
    return np.array([model.parameters[name].value for name in eom.parameter_names])


def test_compiled_kernel_uses_the_recursion_and_agrees_with_the_linear_solve(tmp_path):
    """The generated rhs (recursion) equals the one generated from M and f (LDLᵀ) at random states."""
    model = _model(tmp_path, "branched_tree", BRANCHED_TREE)
    eom = derive_model(model)
    with_recursion = _module(eom, tmp_path, "tree_recursion")
    with_solve = _module(replace(eom, recursive_solve=None), tmp_path, "tree_solve")
    assert "_a0 = " in module_source(eom, "x") and "_a0 = " not in module_source(replace(eom, recursive_solve=None), "x")
    rng = np.random.default_rng(3)
    p = _parameters(model, eom)
    for _ in range(5):
        x = np.concatenate([rng.uniform(-1.2, 1.2, 3), rng.uniform(-2, 2, 3)])
        t = float(rng.uniform(0, 3))
        a, b = np.empty(6), np.empty(6)
        assert with_recursion.rhs(t, x, p, a) == 0
        assert with_solve.rhs(t, x, p, b) == 0
        np.testing.assert_allclose(a, b, rtol=1e-11, atol=1e-12)
        M_recursion, M_solve = np.empty((3, 3)), np.empty((3, 3))
        with_recursion.module.mass_matrix(t, x, p, M_recursion)
        with_solve.module.mass_matrix(t, x, p, M_solve)
        np.testing.assert_allclose(M_recursion, M_solve, rtol=1e-12, atol=1e-14)


def test_a_massless_tip_is_a_singular_mass_matrix_both_ways(tmp_path):
    """D = 0 where a subtree has no inertia about its axis (here a tip of mass m_tip = 0): code 5,
    as the LDLᵀ pivot of M; a tip massless by construction (mass: 0) keeps the linear solve."""
    model = _model(tmp_path, "massless_tip", MASSLESS_TIP)
    eom = derive_model(model)
    assert eom.recursive_solve is not None
    x = np.array([0.3, 0.1, 0.2, -0.4])
    p = _parameters(model, eom)
    assert _module(eom, tmp_path, "tip_recursion").rhs(0.0, x, p, np.empty(4)) == 5
    assert _module(replace(eom, recursive_solve=None), tmp_path, "tip_solve").rhs(0.0, x, p, np.empty(4)) == 5
    p[eom.parameter_names.index("m_tip")] = 0.5
    a, b = np.empty(4), np.empty(4)
    assert _module(eom, tmp_path, "tip_recursion").rhs(0.0, x, p, a) == 0
    assert _module(replace(eom, recursive_solve=None), tmp_path, "tip_solve").rhs(0.0, x, p, b) == 0
    np.testing.assert_allclose(a, b, rtol=1e-11)
    zero = derive_model(_model(tmp_path, "zero_tip", MASSLESS_TIP.replace("mass: m_tip", "mass: 0")))
    assert zero.recursive_solve is None

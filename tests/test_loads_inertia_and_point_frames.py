"""Body features beyond the shipped models: loads given in the body frame, inertia about the
body origin, and points expressed in another body's frame.

* A load's `frame: body` means its force and torque are in body coordinates: the generalised
  force is the virtual work Q_i = F · ∂r_P/∂q_i + τ^b · ∂ω^b/∂q̇_i (eq. 4.13), here checked
  against hand computations and against the same load written in world coordinates.
* `inertia: {about: origin}` is moved to the centre of mass with the parallel axis theorem
  I_O = I_C − m S²(c) (eq. 3.42): the same body written both ways has the same M(q).
* A point with `frame: <body>` logs r and ṙ relative to that body, in its coordinates.
"""

from __future__ import annotations

import math
import textwrap

import numpy as np
import sympy

from mechc.pipeline import compile_model, derive_model, load_model


def _derive(tmp_path, name, text):
    path = tmp_path / f"{name}.yaml"
    path.write_text(textwrap.dedent(text))
    return derive_model(load_model(path))


def _plain(expression):
    """A symengine expression as sympy, its symbols replaced by plain ones of the same name."""
    e = expression._sympy_()
    return e.xreplace({s: sympy.Symbol(s.name) for s in e.free_symbols})


def _zero(expression) -> bool:
    return sympy.simplify(expression) == 0


TILTED_JOINT = """
mechc: 1
name: tilted_{frame}
parameters: {{m: 1.3, l: 0.7, g: 9.81, tau: 0.4, a: 0.3, b: 0.5, c: 0.2}}
coordinates: {{q: 0.1}}
bodies:
  link:
    joint: {{type: revolute, axis: [0, 0, 1], coordinate: q}}
    orientation: {{zyx: [a, b, c]}}
    mass: m
    centre_of_mass: [l/2, 0, 0]
    inertia: {{about: centre_of_mass, moments: [m*l**2/50, m*l**2/12, m*l**2/11]}}
gravity: [0, 0, -g]
loads:
  motor: {{body: link, torque: {torque}, frame: {frame}}}
simulate: {{duration: 1.0, dt: 0.01}}
"""
# The joint axis R_o e_z in the world: the last column of R_z(c) R_y(b) R_x(a) (eq. 2.64).
WORLD_AXIS = "[tau*(cos(c)*sin(b)*cos(a) + sin(c)*sin(a)), tau*(sin(c)*sin(b)*cos(a) - cos(c)*sin(a)), tau*cos(b)*cos(a)]"


def test_body_frame_torque_about_the_joint_axis_equals_the_world_frame_one(tmp_path):
    """τ e_z in the body frame of a link turning about its z axis is τ R_o e_z in the world: Q = τ both ways."""
    body = _derive(tmp_path, "body", TILTED_JOINT.format(frame="body", torque="[0, 0, tau]"))
    world = _derive(tmp_path, "world", TILTED_JOINT.format(frame="world", torque=WORLD_AXIS))
    tau = sympy.Symbol("tau")
    f_body, f_world = _plain(body.forcing[0]), _plain(world.forcing[0])
    assert _zero(f_body - f_world)
    assert _zero(sympy.diff(f_body, tau) - 1)  # Q = τ: the whole torque works on q
    assert _zero(_plain(body.mass_matrix[0][0]) - _plain(world.mass_matrix[0][0]))


TWO_LINKS_PUSHED = """
mechc: 1
name: two_links_pushed
parameters: {m1: 1.0, m2: 0.8, l1: 1.0, l2: 0.6, F1: 0.0, F2: 0.0}
coordinates: {q1: 0.3, q2: 0.5}
bodies:
  link1:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}
    mass: m1
    centre_of_mass: [l1/2, 0, 0]
  link2:
    parent: link1
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q2}
    offset: [l1, 0, 0]
    mass: m2
    centre_of_mass: [l2/2, 0, 0]
loads:
  push: {body: link2, point: [l2, 0, 0], force: [F1, F2, 0], frame: body}
simulate: {duration: 1.0, dt: 0.01}
"""


def test_body_frame_force_on_a_rotating_link_is_its_virtual_work(tmp_path):
    """F^b = (F1, F2, 0) at the tip of link 2 (4.13), by hand: the world force R_z(q1+q2) F^b at
    r_P = l1 e(q1) + l2 e(q1+q2) has moments Q1 = (r_P × F)_z = l1 (F1 sin q2 + F2 cos q2) + l2 F2 about
    the base and Q2 = (r_P/A × F)_z = l2 F2 about the elbow."""
    eom = _derive(tmp_path, "pushed", TWO_LINKS_PUSHED)
    F1, F2, l1, l2, q2 = sympy.symbols("F1 F2 l1 l2 q2")
    expected = [l1 * (F1 * sympy.sin(q2) + F2 * sympy.cos(q2)) + l2 * F2, l2 * F2]
    for i in range(2):
        f = _plain(eom.forcing[i])
        Q = sympy.diff(f, F1) * F1 + sympy.diff(f, F2) * F2  # f is affine in the load
        assert _zero(Q - expected[i]), (i, Q)


SPATIAL_BODY = """
mechc: 1
name: spatial_{about}
parameters: {{m: 1.7, cx: 0.1, cy: -0.2, cz: -0.6, Ixx: 0.05, Iyy: 0.07, Izz: 0.03, Ixy: 0.004, Ixz: -0.002,
              Iyz: 0.003, g: 9.81}}
coordinates: {{alpha: 0.4, beta: -0.3}}
bodies:
  gimbal:
    joint: {{type: revolute, axis: [1, 0, 0], coordinate: alpha}}
    mass: 0
  box:
    parent: gimbal
    joint: {{type: revolute, axis: [0, 1, 0], coordinate: beta}}
    mass: m
    centre_of_mass: [cx, cy, cz]
    inertia: {inertia}
gravity: [0, 0, -g]
simulate: {{duration: 1.0, dt: 0.01}}
"""
# Principal moments 0.0296, 0.0493, 0.0710: a possible body (the products 0.01, -0.004, 0.006 gave 0.0288, 0.0460,
# 0.0752, which break I1 + I2 >= I3 and are refused).
ABOUT_CENTRE = "{about: centre_of_mass, moments: [Ixx, Iyy, Izz], products: [Ixy, Ixz, Iyz]}"
# I_O = I_C + m (cᵀc 𝟙 − c cᵀ), written out by hand (3.42 with −S²(c) = cᵀc 𝟙 − c cᵀ).
ABOUT_ORIGIN = """
      about: origin
      matrix:
        - [Ixx + m*(cy**2 + cz**2), -Ixy - m*cx*cy, -Ixz - m*cx*cz]
        - [-Ixy - m*cx*cy, Iyy + m*(cx**2 + cz**2), -Iyz - m*cy*cz]
        - [-Ixz - m*cx*cz, -Iyz - m*cy*cz, Izz + m*(cx**2 + cy**2)]"""


def test_inertia_about_the_origin_is_moved_by_the_parallel_axis_theorem(tmp_path):
    """The same body with I_C or with I_O = I_C − m S²(c) (3.42) has the same M(q) and f, symbolically."""
    centre = _derive(tmp_path, "centre", SPATIAL_BODY.format(about="centre", inertia=ABOUT_CENTRE))
    origin = _derive(tmp_path, "origin", SPATIAL_BODY.format(about="origin", inertia=ABOUT_ORIGIN))
    for i in range(2):
        assert _zero(_plain(centre.forcing[i]) - _plain(origin.forcing[i]))
        for j in range(2):
            assert _zero(_plain(centre.mass_matrix[i][j]) - _plain(origin.mass_matrix[i][j])), (i, j)
    # the comparison is sensitive to the whole matrix: the products of inertia enter M
    entries = [_plain(centre.mass_matrix[i][j]) for i in range(2) for j in range(2)]
    for product in sympy.symbols("Ixy Ixz Iyz"):
        assert any(sympy.diff(e, product) != 0 for e in entries), product


ELBOW_VIEW = """
mechc: 1
name: elbow_view
parameters: {m1: 1.0, m2: 0.8, l1: 1.0, l2: 0.6}
coordinates: {q1: 0.3, q2: 0.5}
bodies:
  link1:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}
    mass: m1
    centre_of_mass: [l1/2, 0, 0]
  link2:
    parent: link1
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q2}
    offset: [l1, 0, 0]
    mass: m2
    centre_of_mass: [l2/2, 0, 0]
points:
  tip_seen_from_link1: {body: link2, position: [l2, 0, 0], frame: link1}
  tip: {body: link2, position: [l2, 0, 0]}
simulate: {duration: 1.0, dt: 0.01}
"""


def test_a_point_in_another_bodys_frame_moves_with_the_relative_coordinate_only(tmp_path):
    """Seen from link 1 the tip is at (l1 + l2 cos q2, l2 sin q2, 0) (2.102 with R_1 dropped) and moves
    with q̇2 only: ṙ = l2 q̇2 (−sin q2, cos q2, 0), whatever q1 and q̇1 are."""
    path = tmp_path / "elbow_view.yaml"
    path.write_text(textwrap.dedent(ELBOW_VIEW))
    compiled = compile_model(path)
    p = compiled.parameters()
    l1, l2 = 1.0, 0.6
    rng = np.random.default_rng(11)
    for q1, q2, w1, w2 in rng.uniform(-2, 2, size=(10, 4)):
        out = np.empty(len(compiled.observed_names))
        compiled.kernels.observe(0.0, np.array([q1, q2, w1, w2]), p, out)
        seen = dict(zip(compiled.observed_names, out))
        local = [seen[f"tip_seen_from_link1_{c}"] for c in ("x", "y", "z", "vx", "vy", "vz")]
        expected = [l1 + l2 * math.cos(q2), l2 * math.sin(q2), 0.0, -l2 * w2 * math.sin(q2), l2 * w2 * math.cos(q2), 0.0]
        np.testing.assert_allclose(local, expected, rtol=0, atol=1e-14)
        world = np.array([seen[f"tip_{c}"] for c in "xyz"])  # the world view rotates the local one by R_z(q1)
        c, s = math.cos(q1), math.sin(q1)
        np.testing.assert_allclose(world, [c * local[0] - s * local[1], s * local[0] + c * local[1], 0.0], atol=1e-14)

"""The articulated-body algorithm: q̈ of a tree of rigid bodies in O(n), without forming M.

Newton–Euler for each body about its joint point (notes eqs. 3.64 and 3.73), written with
spatial (6-D) vectors and solved along the tree, as in Featherstone, *Rigid Body Dynamics
Algorithms* (2008), Table 7.1:

1. outwards, parents first: velocities v_i = X_i v_λ + S_i q̇_i, velocity-product
   accelerations c_i = v_i × S_i q̇_i and bias forces p_i = v_i ×* I_i v_i;
2. inwards, children first: the articulated inertia I^A_i and bias force p^A_i of the
   subtree, with U_i = I^A_i S_i, D_i = S_iᵀ U_i and u_i = τ_i − S_iᵀ p^A_i passed to the
   parent as X_iᵀ (I^A_i − U_i U_iᵀ/D_i) X_i and X_iᵀ (p^A_i + I^a_i c_i + U_i u_i/D_i);
3. outwards again: q̈_i = (u_i − U_iᵀ (X_i a_λ + c_i))/D_i, a_i = X_i a_λ + c_i + S_i q̈_i,
   with the world's acceleration −g, which puts gravity on every body at once.

It solves the same equations M q̈ + h = Q as the Lagrange/d'Alembert route
(``system/rigid_bodies.py``), which stays the statement of the equations (for
``mechc equations`` and linearisation, built only when read: ``system/deferred.py``); this is
how the kernel evaluates them. M q̈ = f costs O(n³) there (entries of M and an LDLᵀ); here every quantity is a
named intermediate of a few operations, so the kernel is O(n) straight-line code.

Coordinates: each joint's spatial vectors are taken at its origin with the world's axes,
so that the transform from a parent to a child is a translation r (in world axes) and no
rotation is applied along the passes; the rotations enter once per body, in S_i and I_i.
The time of the kernel is its longest chain of dependent operations (D_i → 1/D_i → the
parent's D), so the passes are arranged for that chain to be short (see pass 2).

Free and planar joints become chains of single-axis joints through massless frames:
free = translations x, y, z, then rotations about z (ψ), y (θ), x (φ) (ZYX, eq. 2.64),
planar = translations x, y, then the rotation about z, as ``kinematics/tree.py`` places
them. D_i ≥ S_iᵀ I_i S_i ≥ 0; D_i is zero only where the subtree has no inertia about the
joint's axis, and the kernel reports that as a singular mass matrix.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import symengine as se

from ..kinematics._linear import IDENTITY, ZERO, ZERO_VECTOR, add, cross, mat_mul, mat_vec, transpose
from ..kinematics.rotation import skew
from ..kinematics.tree import Body, ChainRotation, parents_first
from ..system.internal_symbols import internal_symbol

_X, _Y, _Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)


@dataclass(frozen=True)
class RecursiveSolve:
    """The unknowns of ``M q̈ = f`` computed by a recursion instead of a linear solve.

    ``steps`` are (symbol, expression) assignments in evaluation order, each using only
    the state, parameters, time and earlier symbols; ``values`` give each unknown (in the
    order of the linear solve's unknowns); the kernel reports a singular mass matrix
    when a ``pivots`` symbol is not positive. Steps no value needs are already dropped.
    """

    steps: tuple[tuple[Any, Any], ...]
    pivots: tuple[Any, ...]
    values: tuple[Any, ...]
    # M itself by the composite-rigid-body recursion, for the mass-matrix kernel (the checks at
    # the initial state): its own steps, and M[i][j] for i ≥ j in the order (0,0), (1,0), (1,1), ...
    mass_steps: tuple[tuple[Any, Any], ...] = ()
    mass_entries: tuple[Any, ...] = ()
    # T of the bodies, ½ Σ v_iᵀ I_i v_i over the recursion's spatial velocities (frame-invariant,
    # so the same T as eq. 4.48 of the expanded form): its own steps and the symbol they end in.
    kinetic_steps: tuple[tuple[Any, Any], ...] = ()
    kinetic: Any = None


@dataclass(frozen=True)
class _Node:
    """One single-axis (or fixed) joint and what it carries, in world-aligned axes at its origin.

    ``origin``: the node origin minus the parent node's, in world axes (the only transform
    between nodes is this translation); ``axis``: S, None for a fixed joint; ``inertia``: the
    6×6 spatial inertia about the node origin in world axes, None when massless."""

    parent: int | None
    origin: tuple
    axis: tuple | None
    coordinate: int | None  # index into q
    inertia: tuple | None
    # the body's mass, centre of mass (from the node origin) and I_C, in world axes: for T
    mass: Any = None
    centre: tuple | None = None
    inertia_c: tuple | None = None


def tree_nodes(record: "_Recorder", bodies: Sequence[Body], coordinates: Sequence, time) -> list[_Node] | None:
    """The bodies as single-axis nodes, parents first; None when a joint does not move on one
    coordinate of its own (prescribed motion, a coordinate shared or unused) or a placement or
    mass property moves (depends on q or t)."""
    index = {q: k for k, q in enumerate(coordinates)}
    moving = set(coordinates) | {time}
    used: set[int] = set()
    for body in bodies:
        constants = (*body.offset, *(e for row in body.orientation for e in row), body.mass, *body.centre_of_mass,
                     *(e for row in body.inertia for e in row))  # fmt: skip
        if any(isinstance(c, se.Basic) and moving & c.free_symbols for c in constants):
            return None
        for c in body.joint.coordinates:
            if c not in index or index[c] in used:
                return None
            used.add(index[c])
    if len(used) != len(coordinates):
        return None
    nodes: list[_Node] = []
    frames: list[ChainRotation] = []
    last: dict[str | None, int | None] = {None: None}  # body -> its last node
    for body in parents_first(bodies):
        last[body.name] = _add_body(record, nodes, frames, last[body.parent], body, index)
    return nodes


def _add_body(record, nodes: list[_Node], frames: list, parent: int | None, body: Body, index: dict) -> int:
    joint = body.joint
    q = [index[c] for c in joint.coordinates]
    coords = joint.coordinates
    if joint.kind == "revolute":
        chain = [("revolute", joint.axis, coords[0], q[0])]
    elif joint.kind == "prismatic":
        chain = [("prismatic", joint.axis, coords[0], q[0])]
    elif joint.kind == "planar":
        chain = [("prismatic", _X, coords[0], q[0]), ("prismatic", _Y, coords[1], q[1]), ("revolute", _Z, coords[2], q[2])]
    elif joint.kind == "free":
        x, y, z, phi, theta, psi = coords
        chain = [("prismatic", _X, x, q[0]), ("prismatic", _Y, y, q[1]), ("prismatic", _Z, z, q[2]),
                 ("revolute", _Z, psi, q[5]), ("revolute", _Y, theta, q[4]), ("revolute", _X, phi, q[3])]  # fmt: skip
    else:  # fixed
        chain = [("fixed", None, None, None)]
    for k, (kind, axis, value, coordinate) in enumerate(chain):
        above = frames[parent] if parent is not None else ChainRotation(IDENTITY)
        offset = tuple(body.offset) if k == 0 else ZERO_VECTOR
        # R_p R_o: the joint frame's axes in the world (named, so that products stay short)
        placed = _named(record, above.then_matrix(body.orientation)) if k == 0 else above
        placed_matrix = record.matrix(placed.matrix())
        parent_matrix = record.matrix(above.matrix())
        unit = tuple(se.Integer(a) if isinstance(a, int) else a for a in axis) if axis is not None else None
        shift = mat_vec(parent_matrix, offset)
        rotation = placed
        if kind == "revolute":
            rotation = _named(record, placed.then_axis(axis, value))
            motion = record.vector(mat_vec(placed_matrix, unit)) + ZERO_VECTOR
        elif kind == "prismatic":
            direction = record.vector(mat_vec(placed_matrix, unit))
            shift = add(shift, tuple(value * d for d in direction))
            motion = ZERO_VECTOR + direction
        else:
            motion = None
        frames.append(rotation)
        inertia = mass = centre = inertia_c = None
        if k == len(chain) - 1:
            R = record.matrix(rotation.matrix())
            mass, centre, inertia_c = body.mass, mat_vec(R, body.centre_of_mass), mat_mul(R, mat_mul(body.inertia, transpose(R)))
            inertia = _spatial_inertia(record, mass, centre, inertia_c)
        nodes.append(_Node(parent, record.vector(shift), motion, coordinate, inertia, mass, centre, inertia_c))
        parent = len(nodes) - 1
    return parent


def _named(record, rotation: ChainRotation) -> ChainRotation:
    """``rotation`` with its folded product named, so that the next product is of named entries
    (a chain of k rotations about different axes stays k small products, not one deep one)."""
    return ChainRotation(record.matrix(rotation.folded), rotation.axis, rotation.angle)


def _spatial_inertia(record, mass, centre, inertia_c) -> tuple | None:
    """[[I_C − m c×c×, m c×], [−m c×, m 1]] about the node origin (Featherstone eq. 2.63)."""
    if mass == ZERO and all(e == ZERO for row in inertia_c for e in row):
        return None
    cx = skew(record.vector(centre))
    m_cx = tuple(tuple(record(mass * e) for e in row) for row in cx)
    rot = tuple(tuple(inertia_c[i][j] - sum((m_cx[i][k] * cx[k][j] for k in range(3)), ZERO) for j in range(3)) for i in range(3))
    mass_block = tuple(tuple(mass if i == j else ZERO for j in range(3)) for i in range(3))
    return _blocks(record.symmetric(rot), m_cx, transpose(m_cx), mass_block)


def _blocks(A, B, Bt, C) -> tuple:
    return tuple(tuple(A[i]) + tuple(B[i]) for i in range(3)) + tuple(tuple(Bt[i]) + tuple(C[i]) for i in range(3))


class _Recorder:
    """Names every non-trivial intermediate, so that expressions stay a few operations deep."""

    def __init__(self) -> None:
        self.steps: list[tuple[Any, Any]] = []
        self.named: dict = {}

    def matrix(self, matrix):
        """A 3×3 matrix with named entries, the same names each time the same matrix is asked for."""
        return tuple(tuple(self(e) for e in row) for row in matrix)

    def __call__(self, value):
        value = value if isinstance(value, se.Basic) else se.Integer(value)
        if value.is_Number or value.is_Symbol or (-value).is_Symbol:
            return value
        if value in self.named:
            return self.named[value]
        symbol = internal_symbol("aba", str(len(self.steps)))
        self.steps.append((symbol, value))
        self.named[value] = symbol
        return symbol

    def vector(self, values):
        return tuple(self(v) for v in values)

    def symmetric(self, matrix):
        """Name the upper triangle of a symmetric matrix and mirror it."""
        n = len(matrix)
        named = [[None] * n for _ in range(n)]
        for i in range(n):
            for j in range(i, n):
                named[i][j] = named[j][i] = self(matrix[i][j])
        return tuple(tuple(row) for row in named)


def _motion(r, m):
    """X m for the motion vector m = (ω; v) seen from a point r further on: (ω; v − r × ω)."""
    w, v = m[:3], m[3:]
    return tuple(w) + tuple(a - b for a, b in zip(v, cross(r, w)))


def _force_to_parent(r, f):
    """Xᵀ f: the force (n; f) at the node origin, seen from the parent's origin: (n + r × f; f)."""
    return add(f[:3], cross(r, f[3:])) + tuple(f[3:])


def _inertia_to_parent(record: _Recorder, r, inertia):
    """Xᵀ I X for the shift r of the origin (Featherstone eq. 2.66 without rotation):
    B' = B + r× C, A' = A + r× Bᵀ − B' r×, C' = C."""
    A = [row[:3] for row in inertia[:3]]
    B = [row[3:] for row in inertia[:3]]
    C = [row[3:] for row in inertia[3:]]
    if all(c == ZERO for c in r):
        return inertia
    rx = skew(r)
    B_shift = tuple(tuple(record(e) for e in row) for row in _sum(B, mat_mul(rx, C)))
    A_shift = _sum(_sum(A, mat_mul(rx, transpose(B))), _neg(mat_mul(B_shift, rx)))
    return _blocks(A_shift, B_shift, transpose(B_shift), C)


def _sum(P, Q):
    return tuple(tuple(a + b for a, b in zip(p, q)) for p, q in zip(P, Q))


def _neg(P):
    return tuple(tuple(-a for a in p) for p in P)


def _cross_motion(v, m):
    """v × m for motion vectors (Featherstone eq. 2.31)."""
    w, u = v[:3], v[3:]
    return cross(w, m[:3]) + add(cross(w, m[3:]), cross(u, m[:3]))


def _cross_force(v, f):
    """v ×* f for a motion v and a force f (Featherstone eq. 2.32)."""
    w, u = v[:3], v[3:]
    return add(cross(w, f[:3]), cross(u, f[3:])) + cross(w, f[3:])


def _mat6_vec(M, v):
    return tuple(sum((M[i][j] * v[j] for j in range(6) if M[i][j] != ZERO and v[j] != ZERO), ZERO) for i in range(6))


def _dot6(u, v):
    return sum((a * b for a, b in zip(u, v) if a != ZERO and b != ZERO), ZERO)


def articulated_body_solve(bodies: Sequence[Body], coordinates, rates, time, gravity, joint_forces) -> RecursiveSolve | None:
    """q̈ of the tree by the articulated-body algorithm, τ = ``joint_forces`` (Q + ∂L₀/∂q); None
    when the tree does not have one free coordinate per joint axis (see ``tree_nodes``)."""
    record = _Recorder()
    nodes = tree_nodes(record, bodies, coordinates, time)
    if nodes is None:
        return None
    n = len(nodes)
    velocity, bias_acc, inertia, bias = [None] * n, [None] * n, [None] * n, [None] * n
    zero6 = tuple(tuple(ZERO for _ in range(6)) for _ in range(6))
    for k, node in enumerate(nodes):  # pass 1, outwards
        parent_v = velocity[node.parent] if node.parent is not None else ZERO_VECTOR + ZERO_VECTOR
        v = _motion(node.origin, parent_v) if any(c != ZERO for c in parent_v) else ZERO_VECTOR + ZERO_VECTOR
        if node.axis is not None:
            joint_v = tuple(a * rates[node.coordinate] for a in node.axis)
            bias_acc[k] = record.vector(_cross_motion(v, joint_v))
            v = tuple(a + b for a, b in zip(v, joint_v))
        else:
            bias_acc[k] = ZERO_VECTOR + ZERO_VECTOR
        velocity[k] = v = record.vector(v)
        inertia[k] = node.inertia if node.inertia is not None else zero6
        bias[k] = record.vector(_cross_force(v, _mat6_vec(node.inertia, v))) if node.inertia is not None else ZERO_VECTOR + ZERO_VECTOR
    # Pass 2, inwards: the contributions of each node's children are collected before it.
    # Written for a short chain of dependent operations from a node to its parent (the time of
    # the kernel is that chain): Xᵀ I^a X = Xᵀ I^A X − w wᵀ/D with w = Xᵀ U, and
    # Xᵀ p^a = Xᵀ (p^A + I^A c) + w (u − Uᵀc)/D, so everything but the last multiply-add is
    # computed while 1/D is.
    D, h, g = [None] * n, [None] * n, [None] * n
    incoming_inertia: list[list] = [[] for _ in range(n)]
    incoming_bias: list[list] = [[] for _ in range(n)]
    for k in reversed(range(n)):
        node = nodes[k]
        # own + Σ moved first, then − Σ w wᵀ/D: the terms that wait for the children's 1/D come last
        rigid = record.symmetric(_sum_all(inertia[k], [moved for moved, _ in incoming_inertia[k]]))
        IA = record.symmetric(_sum_all(rigid, [projection for _, projection in incoming_inertia[k]]))
        rigid_bias = record.vector(tuple(sum(parts, ZERO) for parts in zip(bias[k], *(c for c, _ in incoming_bias[k]))))
        pA = record.vector(tuple(sum(parts, ZERO) for parts in zip(rigid_bias, *(p for _, p in incoming_bias[k]))))
        moved_bias = tuple(a + b for a, b in zip(pA, _mat6_vec(IA, bias_acc[k])))  # p^A + I^A c
        if node.axis is not None:
            U = record.vector(_mat6_vec(IA, node.axis))
            D[k] = record(_dot6(node.axis, U))
            if D[k] == ZERO:  # a subtree without inertia about its axis: M is singular for every q
                return None
            u = record(joint_forces[node.coordinate] - _dot6(node.axis, pA))
            inverse = record(1 / D[k])
            along = _unit_index(node.axis)
            scaled = record.vector(tuple(se.Integer(1) if i == along else e * inverse for i, e in enumerate(U)))
            # q̈ = (u − Uᵀa')/D with a' = X a_λ + c: h − gᵀ a_λ (pass 3), h = (u − Uᵀc)/D, g = Xᵀ U/D
            h[k] = coefficient = record((u - _dot6(U, bias_acc[k])) * inverse)
            g[k] = record.vector(_force_to_parent(node.origin, scaled))
            if node.parent is None:
                continue
            w = record.vector(_force_to_parent(node.origin, U))
            # named apart, so that only the last operation waits for 1/D
            moved = record.symmetric(_inertia_to_parent(record, node.origin, IA))
            projection = tuple(tuple(-(w[i] * w[j]) * inverse for j in range(6)) for i in range(6))
            carried = record.vector(_force_to_parent(node.origin, record.vector(moved_bias)))
            carried_projection = tuple(b * coefficient for b in w)
        else:
            if node.parent is None:
                continue
            moved = _inertia_to_parent(record, node.origin, IA)
            projection = tuple(tuple(ZERO for _ in range(6)) for _ in range(6))
            carried = _force_to_parent(node.origin, record.vector(moved_bias))
            carried_projection = ZERO_VECTOR + ZERO_VECTOR
        incoming_inertia[node.parent].append((moved, projection))
        incoming_bias[node.parent].append((carried, carried_projection))
    # Pass 3, outwards: the world accelerates at −g (gravity acts on every body through it).
    world = ZERO_VECTOR + tuple(-x for x in gravity)
    # With a_λ = a'_λ + S_λ q̈_λ, q̈ = h − gᵀa_λ = (h − gᵀa'_λ) − (gᵀS_λ) q̈_λ: only the last
    # multiply-add waits for the parent's q̈ (a'_λ = X a_λλ + c_λ was known a link earlier).
    before, acceleration, joint_acc = [None] * n, [None] * n, [None] * n
    values: dict[int, Any] = {}
    for k, node in enumerate(nodes):
        parent = node.parent
        parent_a = acceleration[parent] if parent is not None else world
        before[k] = record.vector(tuple(x + c for x, c in zip(_motion(node.origin, parent_a), bias_acc[k])))  # X a_λ + c
        if node.axis is None:
            acceleration[k] = before[k]
            continue
        if parent is not None and joint_acc[parent] is not None:
            known = record(h[k] - _dot6(g[k], before[parent]))
            qdd = record(known - record(_dot6(g[k], nodes[parent].axis)) * joint_acc[parent])
        else:
            qdd = record(h[k] - _dot6(g[k], parent_a))
        joint_acc[k] = values[node.coordinate] = qdd
        acceleration[k] = record.vector(tuple(x + s * qdd for x, s in zip(before[k], node.axis)))
    ordered = tuple(values[i] for i in range(len(coordinates)))
    pivots = tuple(D[k] for k in range(n) if D[k] is not None)
    mass = _composite_rigid_body(record, nodes, inertia, len(coordinates))
    kinetic = _kinetic_energy(record, nodes, velocity)  # recorded last: the steps above stay as they were
    return RecursiveSolve(_needed(record.steps, ordered + pivots), pivots, ordered, _needed(record.steps, mass), mass,
                          _needed(record.steps, (kinetic,)), kinetic)  # fmt: skip


def _kinetic_energy(record: _Recorder, nodes: list[_Node], velocity: list) -> Any:
    """T = Σ ½ m |v_C|² + ½ ωᵀ I_C ω (eq. 4.48) over the bodies, with v_C = v + ω × c from each
    node's spatial velocity (ω; v) at its origin and the centre of mass c from there, all in world
    axes: O(n) named steps instead of the O(n²)-term expansion of T."""
    parts = []
    for node, v in zip(nodes, velocity):
        if node.inertia is None:
            continue
        w, u = v[:3], v[3:]
        centre = record.vector(add(u, cross(w, record.vector(node.centre))))
        part = node.mass * _dot3(centre, centre)
        inertia_c = tuple(tuple(record(e) for e in row) for row in node.inertia_c)
        part += _dot3(w, tuple(_dot3(row, w) for row in inertia_c))
        parts.append(record(part))
    return record(se.Add(*parts) / 2) if parts else se.Integer(0)


def _dot3(u, v):
    return sum((a * b for a, b in zip(u, v) if a != ZERO and b != ZERO), ZERO)


def _composite_rigid_body(record: _Recorder, nodes: list[_Node], inertia: list, n: int) -> tuple:
    """M by the composite-rigid-body algorithm (Featherstone Table 6.2): the composite inertia
    I^c of each subtree, F = I^c S_k carried towards the root, M_jk = S_jᵀ F on the way: O(n²)
    named steps where the expanded entries of a spatial chain grow like n⁴."""
    composite = [None] * len(nodes)
    incoming: list[list] = [[] for _ in nodes]
    for k in reversed(range(len(nodes))):
        composite[k] = record.symmetric(_sum_all(inertia[k], incoming[k]))
        if nodes[k].parent is not None:
            incoming[nodes[k].parent].append(_inertia_to_parent(record, nodes[k].origin, composite[k]))
    M = [[ZERO] * n for _ in range(n)]
    for k, node in enumerate(nodes):
        if node.axis is None:
            continue
        force = record.vector(_mat6_vec(composite[k], node.axis))
        M[node.coordinate][node.coordinate] = record(_dot6(node.axis, force))
        below, j = k, node.parent
        while j is not None:
            force = record.vector(_force_to_parent(nodes[below].origin, force))
            if nodes[j].axis is not None:
                a, b = sorted((node.coordinate, nodes[j].coordinate), reverse=True)
                M[a][b] = record(_dot6(nodes[j].axis, force))
            below, j = j, nodes[j].parent
    return tuple(M[i][j] for i in range(n) for j in range(i + 1))


def _unit_index(axis) -> int | None:
    """m when ``axis`` is the unit vector e_m, else None."""
    nonzero = [i for i, a in enumerate(axis) if a != ZERO]
    return nonzero[0] if len(nonzero) == 1 and axis[nonzero[0]] == 1 else None


def _sum_all(own, incoming):
    total = own
    for extra in incoming:
        total = _sum(total, extra)
    return total


def _needed(steps, roots) -> tuple:
    """The steps that ``roots`` depend on, in order (the others are dead: e.g. out-of-plane
    terms of a planar chain)."""
    definitions = dict(steps)
    needed: set = set()
    stack = [s for r in roots for s in (r.free_symbols if isinstance(r, se.Basic) else ())]
    while stack:
        s = stack.pop()
        if s in needed or s not in definitions:
            continue
        needed.add(s)
        stack.extend(definitions[s].free_symbols)
    return tuple((s, e) for s, e in steps if s in needed)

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

The bodies become single-axis nodes with world-aligned spatial vectors at their origins
(``spatial_tree.py``: free and planar joints are chains of such joints through massless
frames), so that a parent-to-child transform is a translation (``spatial_algebra.py``).
The time of the kernel is its longest chain of dependent operations (D_i → 1/D_i → the
parent's D), so the passes are arranged for that chain to be short (see pass 2).

D_i ≥ S_iᵀ I_i S_i ≥ 0; D_i is zero only where the subtree has no inertia about the
joint's axis, and the kernel reports that as a singular mass matrix. M itself comes from the
composite-rigid-body algorithm on the same nodes (``composite_rigid_body.py``), every step
named (``named_steps.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import symengine as se

from ..kinematics._linear import ZERO, ZERO_VECTOR, add, cross
from ..kinematics.tree import Body
from .composite_rigid_body import composite_rigid_body
from .named_steps import Recorder, needed_steps
from .spatial_algebra import (cross_force, cross_motion, dot6, force_to_parent, inertia_to_parent, mat6_vec,
                              motion_transform, sum_all)
from .spatial_tree import JointNode
from .spatial_tree import tree_nodes as tree_nodes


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


def articulated_body_solve(bodies: Sequence[Body], coordinates, rates, time, gravity, joint_forces) -> RecursiveSolve | None:
    """q̈ of the tree by the articulated-body algorithm, τ = ``joint_forces`` (Q + ∂L₀/∂q); None
    when the tree does not have one free coordinate per joint axis (see ``tree_nodes``)."""
    record = Recorder()
    nodes = tree_nodes(record, bodies, coordinates, time)
    if nodes is None:
        return None
    n = len(nodes)
    velocity, bias_acc, inertia, bias = [None] * n, [None] * n, [None] * n, [None] * n
    zero6 = tuple(tuple(ZERO for _ in range(6)) for _ in range(6))
    for k, node in enumerate(nodes):  # pass 1, outwards
        parent_v = velocity[node.parent] if node.parent is not None else ZERO_VECTOR + ZERO_VECTOR
        v = motion_transform(node.origin, parent_v) if any(c != ZERO for c in parent_v) else ZERO_VECTOR + ZERO_VECTOR
        if node.axis is not None:
            joint_v = tuple(a * rates[node.coordinate] for a in node.axis)
            bias_acc[k] = record.vector(cross_motion(v, joint_v))
            v = tuple(a + b for a, b in zip(v, joint_v))
        else:
            bias_acc[k] = ZERO_VECTOR + ZERO_VECTOR
        velocity[k] = v = record.vector(v)
        inertia[k] = node.inertia if node.inertia is not None else zero6
        bias[k] = record.vector(cross_force(v, mat6_vec(node.inertia, v))) if node.inertia is not None else ZERO_VECTOR + ZERO_VECTOR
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
        rigid = record.symmetric(sum_all(inertia[k], [moved for moved, _ in incoming_inertia[k]]))
        IA = record.symmetric(sum_all(rigid, [projection for _, projection in incoming_inertia[k]]))
        rigid_bias = record.vector(tuple(sum(parts, ZERO) for parts in zip(bias[k], *(c for c, _ in incoming_bias[k]))))
        pA = record.vector(tuple(sum(parts, ZERO) for parts in zip(rigid_bias, *(p for _, p in incoming_bias[k]))))
        moved_bias = tuple(a + b for a, b in zip(pA, mat6_vec(IA, bias_acc[k])))  # p^A + I^A c
        if node.axis is not None:
            U = record.vector(mat6_vec(IA, node.axis))
            D[k] = record(dot6(node.axis, U))
            if D[k] == ZERO:  # a subtree without inertia about its axis: M is singular for every q
                return None
            u = record(joint_forces[node.coordinate] - dot6(node.axis, pA))
            inverse = record(1 / D[k])
            along = _unit_index(node.axis)
            scaled = record.vector(tuple(se.Integer(1) if i == along else e * inverse for i, e in enumerate(U)))
            # q̈ = (u − Uᵀa')/D with a' = X a_λ + c: h − gᵀ a_λ (pass 3), h = (u − Uᵀc)/D, g = Xᵀ U/D
            h[k] = coefficient = record((u - dot6(U, bias_acc[k])) * inverse)
            g[k] = record.vector(force_to_parent(node.origin, scaled))
            if node.parent is None:
                continue
            w = record.vector(force_to_parent(node.origin, U))
            # named apart, so that only the last operation waits for 1/D
            moved = record.symmetric(inertia_to_parent(record, node.origin, IA))
            projection = tuple(tuple(-(w[i] * w[j]) * inverse for j in range(6)) for i in range(6))
            carried = record.vector(force_to_parent(node.origin, record.vector(moved_bias)))
            carried_projection = tuple(b * coefficient for b in w)
        else:
            if node.parent is None:
                continue
            moved = inertia_to_parent(record, node.origin, IA)
            projection = tuple(tuple(ZERO for _ in range(6)) for _ in range(6))
            carried = force_to_parent(node.origin, record.vector(moved_bias))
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
        before[k] = record.vector(tuple(x + c for x, c in zip(motion_transform(node.origin, parent_a), bias_acc[k])))  # X a_λ + c
        if node.axis is None:
            acceleration[k] = before[k]
            continue
        if parent is not None and joint_acc[parent] is not None:
            known = record(h[k] - dot6(g[k], before[parent]))
            qdd = record(known - record(dot6(g[k], nodes[parent].axis)) * joint_acc[parent])
        else:
            qdd = record(h[k] - dot6(g[k], parent_a))
        joint_acc[k] = values[node.coordinate] = qdd
        acceleration[k] = record.vector(tuple(x + s * qdd for x, s in zip(before[k], node.axis)))
    ordered = tuple(values[i] for i in range(len(coordinates)))
    pivots = tuple(D[k] for k in range(n) if D[k] is not None)
    mass = composite_rigid_body(record, nodes, inertia, len(coordinates))
    kinetic = _kinetic_energy(record, nodes, velocity)  # recorded last: the steps above stay as they were
    return RecursiveSolve(needed_steps(record.steps, ordered + pivots), pivots, ordered, needed_steps(record.steps, mass), mass,
                          needed_steps(record.steps, (kinetic,)), kinetic)  # fmt: skip


def _kinetic_energy(record: Recorder, nodes: list[JointNode], velocity: list) -> Any:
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


def _unit_index(axis) -> int | None:
    """m when ``axis`` is the unit vector e_m, else None."""
    nonzero = [i for i, a in enumerate(axis) if a != ZERO]
    return nonzero[0] if len(nonzero) == 1 and axis[nonzero[0]] == 1 else None

"""The composite-rigid-body algorithm: the mass matrix M of a tree of bodies in O(n²) named steps.

The rhs kernel of such a tree never forms M (``articulated_body.py``); the mass-matrix kernel
(the checks at the initial state) evaluates it by this recursion, on the same nodes and spatial
algebra (Featherstone, Table 6.2).
"""

from __future__ import annotations

from ..kinematics._linear import ZERO
from .named_steps import Recorder
from .spatial_algebra import dot6, force_to_parent, inertia_to_parent, mat6_vec, sum_all
from .spatial_tree import JointNode


def composite_rigid_body(record: Recorder, nodes: list[JointNode], inertia: list, n: int) -> tuple:
    """M by the composite-rigid-body algorithm (Featherstone Table 6.2): the composite inertia
    I^c of each subtree, F = I^c S_k carried towards the root, M_jk = S_jᵀ F on the way: O(n²)
    named steps where the expanded entries of a spatial chain grow like n⁴."""
    composite = [None] * len(nodes)
    incoming: list[list] = [[] for _ in nodes]
    for k in reversed(range(len(nodes))):
        composite[k] = record.symmetric(sum_all(inertia[k], incoming[k]))
        if nodes[k].parent is not None:
            incoming[nodes[k].parent].append(inertia_to_parent(record, nodes[k].origin, composite[k]))
    M = [[ZERO] * n for _ in range(n)]
    for k, node in enumerate(nodes):
        if node.axis is None:
            continue
        force = record.vector(mat6_vec(composite[k], node.axis))
        M[node.coordinate][node.coordinate] = record(dot6(node.axis, force))
        below, j = k, node.parent
        while j is not None:
            force = record.vector(force_to_parent(nodes[below].origin, force))
            if nodes[j].axis is not None:
                a, b = sorted((node.coordinate, nodes[j].coordinate), reverse=True)
                M[a][b] = record(dot6(nodes[j].axis, force))
            below, j = j, nodes[j].parent
    return tuple(M[i][j] for i in range(n) for j in range(i + 1))

"""Named expressions that use each other: self-references, cycles, topological order."""

from __future__ import annotations

import heapq
from typing import Mapping


def find_cycles(uses: Mapping[str, frozenset[str]]) -> list[list[str]]:
    """Each cycle once, as a path ``[a, b, a]``, in the order the names are declared.

    ``uses[name]`` is the set of names in ``uses`` that ``name`` refers to;
    self-references are left out (they are reported on their own).
    """
    cycles: list[list[str]] = []
    reported: set[frozenset[str]] = set()
    finished: set[str] = set()
    index = {name: position for position, name in enumerate(uses)}

    def ordered(names: frozenset[str]) -> list[str]:
        return sorted((name for name in names if name in index), key=index.__getitem__)

    for start in uses:
        if start in finished:
            continue
        path, on_path = [start], {start}
        pending = [iter(ordered(uses[start]))]
        while pending:  # depth-first, with an explicit stack: chains may be long
            used = next(pending[-1], None)
            if used is None:
                done = path.pop()
                on_path.discard(done)
                finished.add(done)
                pending.pop()
            elif used in on_path:
                cycle = path[path.index(used) :] + [used]
                if used != path[-1] and frozenset(cycle) not in reported:
                    reported.add(frozenset(cycle))
                    cycles.append(cycle)
            elif used not in finished:
                path.append(used)
                on_path.add(used)
                pending.append(iter(ordered(uses[used])))
    return cycles


def topological_order(uses: Mapping[str, frozenset[str]]) -> list[str]:
    """Names so that each comes after those it uses; otherwise in declaration order.

    Names on a cycle (already reported as an error) come last, in declaration order.
    """
    index = {name: position for position, name in enumerate(uses)}
    waiting = {name: len(uses[name] - {name}) for name in uses}
    users: dict[str, list[str]] = {name: [] for name in uses}
    for name in uses:
        for used in uses[name] - {name}:
            users[used].append(name)
    ready = [index[name] for name, count in waiting.items() if count == 0]
    heapq.heapify(ready)
    order: list[str] = []
    names = list(uses)
    while ready:
        name = names[heapq.heappop(ready)]
        order.append(name)
        for user in users[name]:
            waiting[user] -= 1
            if waiting[user] == 0:
                heapq.heappush(ready, index[user])
    placed = set(order)
    return order + [name for name in uses if name not in placed]


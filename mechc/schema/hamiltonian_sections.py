"""The Hamiltonian sections of a model: `hamiltonian`, `port_hamiltonian` and `controller`.

Read from the raw data like the rest of the cross-reference pass, so every problem is
reported with its place in the file. What is checked here is structure that needs no
symbolic work: names and shapes of matrices. Which sections go together is checked by
``schema.dynamics``; skew-symmetry of J, definiteness of R and the IDA-PBC conditions
are checked while deriving.

The momentum of coordinate ``q`` is the state variable ``p_q`` (notes eq. 4.142); a
declared name of that form is refused in a model that has momenta, as names ending
in ``_dot`` are refused for rates.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..errors import Diagnostic
from ..expr import Expression
from .expressions import ExpressionReader
from .names import KIND, NAMED_SECTIONS, name_problem

MOMENTUM_PREFIX = "p_"


def momentum_name(coordinate: str) -> str:
    """The state variable of the momentum conjugate to ``coordinate``: ``theta`` -> ``p_theta``."""
    return MOMENTUM_PREFIX + coordinate


Matrix = tuple[tuple[Expression, ...], ...]


@dataclass(frozen=True)
class HamiltonianSection:
    """H(t, q, p), initial momenta by coordinate, and the damping matrix D of eq. (4.177)."""

    H: Expression
    momenta: dict[str, float]
    damping: Matrix | None = None


@dataclass(frozen=True)
class PortHamiltonianSection:
    """x_dot = (J - R) dH/dx + g u (eq. 4.172); ``inputs`` name the entries of u."""

    states: dict[str, float]
    H: Expression
    J: Matrix
    R: Matrix | None
    g: Matrix | None
    inputs: tuple[str, ...]


@dataclass(frozen=True)
class IdaPbcSection:
    """The desired energy (``V_d`` or ``H_d``), damping ``D_d``, input matrix ``G`` and q*."""

    G: Matrix
    controls: tuple[str, ...]
    V_d: Expression | None
    H_d: Expression | None
    D_d: Matrix | None
    equilibrium: dict[str, Expression]


@dataclass(frozen=True)
class HamiltonianSections:
    """The Hamiltonian sections of one model, parsed (each None when absent or unparsable).

    ``schema.dynamics.assemble_dynamics`` turns them into the model's dynamics spec.
    """

    hamiltonian: HamiltonianSection | None = None
    port_hamiltonian: PortHamiltonianSection | None = None
    ida_pbc: IdaPbcSection | None = None


def _mapping(data: Any, key: str) -> dict:
    value = data.get(key) if isinstance(data, dict) else None
    return value if isinstance(value, dict) else {}


def state_names(data: dict) -> list[str]:
    """The names a Hamiltonian or port-Hamiltonian model adds to what expressions may use."""
    if isinstance(data.get("hamiltonian"), dict):
        return [momentum_name(q) for q in _mapping(data, "coordinates")]
    return [str(x) for x in _mapping(_mapping(data, "port_hamiltonian"), "states")]


def visible_names(data: dict, signals: set[str], rates: set[str]) -> set[str]:
    """Names visible in expressions: without the rates and with the momenta or states, in (q, p) models."""
    if isinstance(data.get("hamiltonian"), dict) or isinstance(data.get("port_hamiltonian"), dict):
        return (signals - rates) | set(state_names(data))
    return signals


def read_hamiltonian_sections(
    reader: ExpressionReader, names: dict[str, set[str]], visible: set[str], initial: dict[str, float]
) -> HamiltonianSections:
    """Check and parse the Hamiltonian sections (their combinations are checked by ``schema.dynamics``).

    ``initial`` holds the initial values (momenta, states) evaluated at the default
    parameters (``initial_values.read_initial_values``).
    """
    source, data = reader.source, reader.source.data
    declared = set().union(*names.values())
    sections = HamiltonianSections()
    coordinates = list(_mapping(data, "coordinates"))
    n = len(coordinates)
    if isinstance(data.get("hamiltonian"), dict):
        raw = data["hamiltonian"]
        _refuse_momentum_collisions(reader, declared, coordinates)
        for q in _mapping(raw, "momenta"):
            if q not in coordinates:
                reader.diagnostics.append(Diagnostic(
                    f"initial momentum of unknown coordinate `{q}`", source.key_span(("hamiltonian", "momenta", q)),
                    "momenta are given per coordinate: " + ", ".join(f"`{c}`" for c in coordinates),
                ))  # fmt: skip
        H = reader.read(("hamiltonian", "H"), raw.get("H"), visible)
        damping = _matrix(reader, ("hamiltonian", "D"), raw.get("D"), visible, (n, n), "n x n (n coordinates)")
        momenta = {q: initial[momentum_name(q)] for q in _mapping(raw, "momenta") if momentum_name(q) in initial}
        if H is not None:
            sections = _replace(sections, hamiltonian=HamiltonianSection(H, momenta, damping))
    if isinstance(data.get("port_hamiltonian"), dict):
        sections = _replace(sections,
                            port_hamiltonian=_read_port_hamiltonian(reader, names, declared, visible, initial))
    if isinstance(data.get("controller"), dict) and data.get("port_hamiltonian") is None:
        sections = _replace(sections, ida_pbc=_read_ida_pbc(reader, declared, visible, coordinates, names))
    return sections


def _replace(sections: HamiltonianSections, **changes) -> HamiltonianSections:
    from dataclasses import replace

    return replace(sections, **changes)


def _refuse_momentum_collisions(reader: ExpressionReader, declared: set[str], coordinates: list[str]) -> None:
    for q in coordinates:
        name = momentum_name(q)
        if name in declared:
            section = next(s for s in NAMED_SECTIONS if name in _mapping(reader.source.data, s))
            reader.diagnostics.append(Diagnostic(
                f"`{name}` is the momentum of coordinate `{q}` and cannot be declared as {KIND[section]}",
                reader.source.key_span((section, name)),
                f"rename the {KIND[section]}: `{name}` is written for the momentum conjugate to `{q}`",
            ))  # fmt: skip


def _read_port_hamiltonian(reader, names, declared, visible, initial) -> PortHamiltonianSection | None:
    source, raw = reader.source, reader.source.data["port_hamiltonian"]
    states = _mapping(raw, "states")
    for x in states:
        problem = name_problem(str(x))
        if problem is None and x in declared:
            problem = (f"`{x}` is a state and cannot also be declared elsewhere", "rename one of them")
        if problem is not None:
            reader.diagnostics.append(Diagnostic(problem[0], source.key_span(("port_hamiltonian", "states", x)), problem[1]))
    if not states:
        reader.diagnostics.append(Diagnostic(
            "a port-Hamiltonian model needs at least one state", source.key_span(("port_hamiltonian",)),
            "add e.g. `states: {q: 0.0, p: 0.0}` under `port_hamiltonian:`",
        ))  # fmt: skip
    inputs = [u for u in raw.get("inputs") or [] if isinstance(u, str)]
    for k, u in enumerate(inputs):
        if u not in names["inputs"]:
            reader.diagnostics.append(Diagnostic(
                f"port input `{u}` is not declared in `inputs:`", source.span(("port_hamiltonian", "inputs", k)),
                f"add `{u}: <expression>` under `inputs:` (use 0.0 for an open port)",
            ))  # fmt: skip
    N = len(states)
    H = reader.read(("port_hamiltonian", "H"), raw.get("H"), visible)
    J = _matrix(reader, ("port_hamiltonian", "J"), raw.get("J"), visible, (N, N), "N x N (N states)")
    R = _matrix(reader, ("port_hamiltonian", "R"), raw.get("R"), visible, (N, N), "N x N (N states)")
    g = _matrix(reader, ("port_hamiltonian", "g"), raw.get("g"), visible, (N, len(inputs)),
                "N x m (N states, m inputs)")  # fmt: skip
    if inputs and raw.get("g") is None:
        reader.diagnostics.append(Diagnostic(
            "port inputs need an input matrix `g`", source.key_span(("port_hamiltonian", "inputs")),
            "add `g:` with one row per state and one column per input",
        ))  # fmt: skip
    if H is None or J is None:
        return None
    return PortHamiltonianSection({str(x): initial[str(x)] for x in states if str(x) in initial},
                                  H, J, R, g, tuple(inputs))  # fmt: skip


def _read_ida_pbc(reader, declared, visible, coordinates, names) -> IdaPbcSection | None:
    source, data = reader.source, reader.source.data
    raw = _mapping(data["controller"], "ida_pbc")
    loc = ("controller", "ida_pbc")
    n = len(coordinates)
    controls = [c for c in raw.get("controls") or [] if isinstance(c, str)]
    for k, c in enumerate(controls):
        problem = name_problem(c)
        if problem is None and c in declared | set(visible):
            problem = (f"control `{c}` is already a name of the model", "choose a new name for the control force")
        if problem is not None:
            reader.diagnostics.append(Diagnostic(problem[0], source.span((*loc, "controls", k)), problem[1]))
    given = [key for key in ("V_d", "H_d") if raw.get(key) is not None]
    if len(given) != 1:
        where = source.key_span((*loc, "H_d")) if len(given) == 2 else source.key_span(loc)
        reader.diagnostics.append(Diagnostic(
            "give the desired energy as `V_d` or as `H_d`, exactly one", where,
            "`V_d: ...` shapes the potential only (H_d = T + V_d, eq. 4.193)",
        ))  # fmt: skip
    visible_q = visible - {c + "_dot" for c in coordinates}
    V_d = reader.read((*loc, "V_d"), raw.get("V_d"), visible_q)
    H_d = reader.read((*loc, "H_d"), raw.get("H_d"), visible)
    G = _matrix(reader, (*loc, "G"), raw.get("G"), visible, (n, len(controls)), "n x m (n coordinates, m controls)")
    D_d = _matrix(reader, (*loc, "D_d"), raw.get("D_d"), visible, (n, n), "n x n (n coordinates)")
    equilibrium = {}
    for q in coordinates:
        if q not in _mapping(raw, "equilibrium"):
            reader.diagnostics.append(Diagnostic(
                f"the equilibrium gives no value for coordinate `{q}`", source.key_span((*loc, "equilibrium")),
                f"add `{q}: <value>` under `equilibrium:`",
            ))  # fmt: skip
    for q, value in _mapping(raw, "equilibrium").items():
        if q not in coordinates:
            reader.diagnostics.append(Diagnostic(
                f"equilibrium of unknown coordinate `{q}`", source.key_span((*loc, "equilibrium", q)),
                "the equilibrium is given per coordinate: " + ", ".join(f"`{c}`" for c in coordinates),
            ))  # fmt: skip
            continue
        expression = reader.read((*loc, "equilibrium", q), value, names["parameters"])
        if expression is not None:
            equilibrium[q] = expression
    if G is None or (V_d is None and H_d is None) or len(equilibrium) != n:
        return None
    return IdaPbcSection(G, tuple(controls), V_d, H_d, D_d, equilibrium)


def _matrix(reader: ExpressionReader, loc: tuple, value: Any, visible, shape: tuple[int, int], rule: str):
    """A list of rows of expressions of ``shape``; a wrong shape is reported at the matrix."""
    if value is None or not isinstance(value, list) or not all(isinstance(row, list) for row in value):
        return None  # absent, or pydantic reports the type
    rows, columns = shape
    got = (len(value), len(value[0]) if value else 0)
    ragged = any(len(row) != got[1] for row in value)
    if got != shape or ragged:
        what = "rows of different lengths" if ragged else f"{got[0]} x {got[1]}"
        reader.diagnostics.append(Diagnostic(
            f"`{loc[-1]}` must be {rule} = {rows} x {columns}; got {what}", reader.source.span(loc),
            f"write {rows} rows of {columns} entries each",
        ))  # fmt: skip
        return None
    parsed = [[reader.read((*loc, i, j), entry, visible) for j, entry in enumerate(row)] for i, row in enumerate(value)]
    if any(e is None for row in parsed for e in row):
        return None
    return tuple(tuple(row) for row in parsed)

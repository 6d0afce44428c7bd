"""The names a model declares, and the sections of named expressions (definitions, inputs).

Each name of ``parameters``, ``coordinates``, ``definitions``, ``inputs`` ... is checked
(``names.name_problem``: a valid identifier, not a function or a rate's spelling) and may be
declared once, in one section; a model needs a coordinate (or a spherical joint). A section
of named expressions is parsed in the names visible to it, its self-references and cycles
refused, and returned in dependency order (what an expression uses comes first).
"""

from __future__ import annotations

from ..errors import Diagnostic
from ..expr import Expression
from ..source import SourceDocument
from .dependencies import find_cycles, topological_order
from .expressions import ExpressionReader
from .mechanism import has_spherical_joint
from .names import KIND, NAMED_SECTIONS, article, name_problem


def declared_names(source: SourceDocument, diagnostics: list[Diagnostic]) -> dict[str, set[str]]:
    """The valid names of each section; bad and duplicate names are reported."""
    first: dict[str, tuple[str, str]] = {}
    names: dict[str, set[str]] = {}
    for section in NAMED_SECTIONS:
        names[section] = set()
        for name in section_of(source.data, section):
            span = source.key_span((section, name))
            problem = name_problem(name)
            if problem is not None:
                diagnostics.append(Diagnostic(problem[0], span, problem[1]))
            elif name in first:
                earlier, where = first[name]
                diagnostics.append(
                    Diagnostic(
                        f"`{name}` is declared twice: as {article(KIND[section])} "
                        f"and as {article(KIND[earlier])} on line {where}",
                        span,
                        "each name may be declared once, in one section: rename one of them",
                    )
                )
                names[section].add(name)  # still known, so its uses are not reported too
            else:
                first[name] = (section, str(source.key_span((section, name)).line))
                names[section].add(name)
    coordinates = source.data.get("coordinates", ...)
    if (coordinates is None or coordinates == {}) and not has_spherical_joint(source.data):
        diagnostics.append(
            Diagnostic(
                "a model needs at least one coordinate",
                source.key_span(("coordinates",)),
                "add e.g. `x: {initial: 0.0, rate: 0.0}` under `coordinates:`",
            )
        )
    return names


def named_expressions(
    reader: ExpressionReader, section: str, declared: set[str], visible: set[str]
) -> dict[str, Expression]:
    """Definitions or inputs: parsed, self-references and cycles reported, in dependency order."""
    kind = KIND[section]
    parsed: dict[str, Expression] = {}
    for name, value in section_of(reader.source.data, section).items():
        if name in declared:
            expression = reader.read((section, name), value, visible)
            if expression is not None:
                parsed[name] = expression
    uses = {name: expression.names & parsed.keys() for name, expression in parsed.items()}
    for name, expression in parsed.items():
        reader.refuse_names(
            (section, name), expression, {name}, f"{kind} `{name}` refers to itself",
            f"{article(kind)} cannot use itself; write its expression in full",
        )  # fmt: skip
    for cycle in find_cycles(uses):
        span = reader.name_span((section, cycle[0]), parsed[cycle[0]], cycle[1])
        reader.diagnostics.append(
            Diagnostic(
                f"{section} form a cycle: " + " -> ".join(cycle),
                span,
                f"{article(kind)} cannot depend on itself, directly or through other {section}",
            )
        )
    return {name: parsed[name] for name in topological_order(uses)}


def section_of(data: dict, key: str) -> dict:
    value = data.get(key)
    return value if isinstance(value, dict) else {}

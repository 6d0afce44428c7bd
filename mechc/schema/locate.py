"""Map a pydantic error ``loc`` to the place in the model file it is about.

Pydantic's locs contain union tags (``("parameters", "m", "short")``) and, for a
missing field, the name of the field that is not there.  The loc is walked
through the data: tags are dropped, and what remains splits into the part that
exists in the file and the missing rest.
"""

from __future__ import annotations

from typing import Any

from ..errors import SourceSpan
from ..source import SourceDocument
from .names import KIND

_UNION_TAGS = frozenset({"short", "mapping"})


def split_loc(data: Any, loc: tuple) -> tuple[tuple, tuple]:
    """(the longest part of ``loc`` present in ``data``, tags removed; the missing rest)."""
    present: list = []
    value = data
    for position, element in enumerate(loc):
        if isinstance(value, dict) and isinstance(element, str) and element in value:
            value = value[element]
        elif isinstance(value, list) and isinstance(element, int) and 0 <= element < len(value):
            value = value[element]
        elif element in _UNION_TAGS:
            continue
        else:
            return tuple(present), tuple(item for item in loc[position:] if item not in _UNION_TAGS)
        present.append(element)
    return tuple(present), ()


def value_span(source: SourceDocument, loc: tuple) -> SourceSpan:
    """Where the value at a (pydantic) loc is, or its deepest existing parent."""
    present, _ = split_loc(source.data, loc)
    return source.span(present)


def missing_span(source: SourceDocument, present: tuple) -> SourceSpan:
    """Where to report a field missing from the mapping at ``present``: that mapping's key."""
    return source.key_span(present) if present else source.span(())


def subject(loc: tuple) -> str:
    """How a message names the value at ``loc``: "parameter `m`", "`simulate.dt`", ..."""
    if not loc:
        return "the model"
    head, rest = loc[0], loc[1:]
    if head in KIND and rest:
        named = f"{KIND[head]} `{rest[0]}`"
        if len(rest) == 1 or (head == "parameters" and rest[1:] == ("value",)):
            return named
        return f"`{dotted(rest[1:])}` of {named}"
    if head == "forces" and rest:
        return f"force on coordinate `{rest[0]}`"
    if head == "simulate" and len(rest) >= 2 and rest[0] == "stop_when" and isinstance(rest[1], int):
        named = f"stop condition {rest[1] + 1}"
        return named if len(rest) == 2 else f"`{dotted(rest[2:])}` of {named}"
    return f"`{dotted(loc)}`"


def dotted(loc: tuple) -> str:
    """``("simulate", "stop_when", 0, "name")`` -> ``simulate.stop_when[0].name``."""
    text = ""
    for element in loc:
        text += f"[{element}]" if isinstance(element, int) else (f".{element}" if text else str(element))
    return text

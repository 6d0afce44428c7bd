"""The catalogue of Python constructs that expressions refuse, as data.

Each entry states the rule and, where there is an obvious fix, the fix.  The
builder (``builder.py``) consults these tables for anything outside its
whitelist; a construct missing here is still refused, with a generic message.
"""

from __future__ import annotations

import ast
import difflib
import unicodedata
from typing import Collection

Refusal = tuple[str, "str | None"]

NODES: dict[type, Refusal] = {
    ast.Attribute: ("attribute access `{source}` is not allowed", None),
    ast.Subscript: ("subscripts `{source}` are not allowed", None),
    ast.Slice: ("slices are not allowed", None),
    ast.Lambda: ("`lambda` is not allowed", "define a named expression under `definitions`"),
    ast.IfExp: (
        "`... if ... else ...` is not allowed",
        "use `where(condition, value_if_true, value_if_false)`",
    ),
    ast.ListComp: ("list comprehensions are not allowed", None),
    ast.SetComp: ("set comprehensions are not allowed", None),
    ast.DictComp: ("dict comprehensions are not allowed", None),
    ast.GeneratorExp: ("generator expressions are not allowed", None),
    ast.List: ("lists `[...]` are not allowed", "use `(...)` to group"),
    ast.Tuple: ("tuples are not allowed", "commas only separate function arguments, e.g. `atan2(y, x)`"),
    ast.Set: ("sets `{...}` are not allowed", "use `(...)` to group"),
    ast.Dict: ("dicts `{...}` are not allowed", "use `(...)` to group"),
    ast.JoinedStr: ("f-strings are not allowed", None),
    ast.FormattedValue: ("f-strings are not allowed", None),
    ast.NamedExpr: (
        "assignment expressions `:=` are not allowed",
        "define a named expression under `definitions`",
    ),
    ast.Await: ("`await` is not allowed", None),
    ast.Yield: ("`yield` is not allowed", None),
    ast.YieldFrom: ("`yield from` is not allowed", None),
    ast.Starred: ("`*` unpacking is not allowed", None),
}

BINARY_OPERATORS: dict[type, str] = {
    ast.Add: "+",
    ast.Sub: "-",
    ast.Mult: "*",
    ast.Div: "/",
    ast.Pow: "**",
}

REFUSED_BINARY_OPERATORS: dict[type, tuple[str, str, str | None]] = {
    ast.BitXor: (
        "^",
        "`^` is not a power operator (in Python it is bitwise exclusive or)",
        "use `**` for powers, e.g. `x**2`",
    ),
    ast.FloorDiv: ("//", "floor division `//` is not supported", "use `/`"),
    ast.Mod: ("%", "the remainder operator `%` is not supported", None),
    ast.MatMult: ("@", "matrix multiplication `@` is not supported", "use `*`"),
    ast.BitAnd: ("&", "bitwise `&` is not supported", "combine conditions with `and`"),
    ast.BitOr: ("|", "bitwise `|` is not supported", "combine conditions with `or`"),
    ast.LShift: ("<<", "bit shift `<<` is not supported", None),
    ast.RShift: (">>", "bit shift `>>` is not supported", None),
}

UNARY_OPERATORS: dict[type, str] = {ast.USub: "-", ast.UAdd: "+"}

REFUSED_UNARY_OPERATORS: dict[type, Refusal] = {
    ast.Invert: ("bitwise `~` is not supported", "negate a condition with `not`"),
}

COMPARE_OPERATORS: dict[type, str] = {
    ast.Lt: "<",
    ast.LtE: "<=",
    ast.Gt: ">",
    ast.GtE: ">=",
    ast.Eq: "==",
    ast.NotEq: "!=",
}

REFUSED_COMPARE_OPERATORS: dict[type, Refusal] = {
    ast.Is: ("`is` is not supported", "use `==`"),
    ast.IsNot: ("`is not` is not supported", "use `!=`"),
    ast.In: ("`in` is not supported", None),
    ast.NotIn: ("`not in` is not supported", None),
}

LITERALS: dict[type, Refusal] = {
    bool: ("`{source}` is not a number", "write a comparison such as `x > 0`, or 1 and 0"),
    complex: ("complex numbers are not supported", None),
    str: ("strings are not allowed in expressions", None),
    bytes: ("strings are not allowed in expressions", None),
    type(None): ("`None` is not a number", None),
    type(Ellipsis): ("`...` is not allowed", None),
}

COMPARISON_OUTSIDE_WHERE: Refusal = (
    "a comparison is only allowed as the condition of `where(condition, a, b)`",
    "put it inside `where(...)`, e.g. `where(x > 0, x, 0)`",
)


def did_you_mean(name: str, candidates: Collection[str]) -> str | None:
    """``did you mean `theta`?`` for the closest candidate, or None if none is close."""
    close = difflib.get_close_matches(name, sorted(candidates), n=1)
    return f"did you mean `{close[0]}`?" if close else None


def ascii_spelling(name: str) -> str | None:
    """``theta`` for ``θ``: the ASCII spelling of a name written with Greek letters."""
    spelled = []
    for character in name:
        if character.isascii():
            spelled.append(character)
            continue
        words = unicodedata.name(character, "").split()
        if len(words) != 4 or words[0] != "GREEK" or words[2] != "LETTER":
            return None
        letter = {"LAMDA": "lam"}.get(words[3], words[3].lower())
        spelled.append(letter.capitalize() if words[1] == "CAPITAL" else letter)
    return "".join(spelled)

"""The rules for the names a model declares, and what each kind of name may see."""

from __future__ import annotations

import difflib
import keyword
import re
from typing import Iterable

TIME = "t"
CONSTANTS = ("pi", "e")
FUNCTIONS = (
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
    "exp", "log", "sqrt", "abs", "sign", "min", "max", "where",
)  # fmt: skip
RESERVED = frozenset((TIME, *CONSTANTS, *FUNCTIONS))
RATE_SUFFIX = "_dot"
MAX_NAME_LENGTH = 64
NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]*")

NAMED_SECTIONS = ("parameters", "coordinates", "definitions", "inputs", "outputs", "tables")
"""Sections whose keys declare names; a name is declared in at most one of them."""

KIND = {
    "parameters": "parameter",
    "coordinates": "coordinate",
    "definitions": "definition",
    "inputs": "input",
    "outputs": "output",
    "tables": "table",
}


def article(word: str) -> str:
    """``a parameter``, ``an input``."""
    return ("an " if word[:1] in "aeiou" else "a ") + word


def rate_name(coordinate: str) -> str:
    """The name of a coordinate's rate in expressions: ``theta`` -> ``theta_dot``."""
    return coordinate + RATE_SUFFIX


def name_problem(name: str) -> tuple[str, str | None] | None:
    """Why ``name`` cannot be declared (message, hint), or ``None`` if it can."""
    if not NAME_PATTERN.fullmatch(name):
        if not name.isascii():
            return f"`{name}` is not an ASCII name", "use only the letters A-Z and a-z, digits and `_`"
        suggestion = re.sub(r"[^A-Za-z0-9_]", "_", name).lstrip("_0123456789")
        hint = f"try `{suggestion}`" if suggestion and NAME_PATTERN.fullmatch(suggestion) else None
        return f"`{name}` is not a valid name: start with a letter, then letters, digits or `_`", hint
    if len(name) > MAX_NAME_LENGTH:
        return f"`{name[:20]}...` is longer than {MAX_NAME_LENGTH} characters", "use a shorter name"
    if keyword.iskeyword(name):
        return f"`{name}` is a Python keyword and cannot be a name", f"try `{name}_`"
    if name == TIME:
        return "`t` is the time and cannot be declared", "choose another name, e.g. `t0` or `tau`"
    if name in CONSTANTS:
        return f"`{name}` is the constant {name} and cannot be declared", f"choose another name, e.g. `{name}_`"
    if name in FUNCTIONS:
        return f"`{name}` is the function {name}() and cannot be declared", f"choose another name, e.g. `{name}_`"
    if name.endswith(RATE_SUFFIX):
        return (
            f"`{name}` ends in `{RATE_SUFFIX}`, which is reserved for rates of coordinates",
            f"the rate of a coordinate `q` is written `q{RATE_SUFFIX}` without being declared",
        )
    return None


def did_you_mean(name: str, candidates: Iterable[str]) -> str | None:
    """``did you mean `theta`?`` for the closest candidate, if one is close."""
    matches = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.6)
    return f"did you mean `{matches[0]}`?" if matches else None

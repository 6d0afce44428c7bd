"""Plain scalars read by the YAML 1.2 core schema, and the YAML 1.1 forms that disagree refused.

PyYAML implements YAML 1.1, where ``1:30`` is 90 (base 60), ``010`` is 8 (octal),
``0b101`` is 5, ``1_000`` is 1000 and ``yes``/``no``/``on``/``off`` are booleans. YAML
1.2 (editors' YAML language server, most other tools) reads ``010`` as 10 and the
others as text. A model must mean the same to every tool, so:

* plain scalars resolve by the YAML 1.2 core schema (``null``, ``true``/``false``,
  decimal, ``0o`` octal and ``0x`` hexadecimal integers, floats with an optional
  exponent such as ``1e-8``, ``.inf``, ``.nan``); timestamps and merge keys are gone;
* a plain value that YAML 1.1 reads as a number or boolean and YAML 1.2 reads
  differently is refused with both readings and the fix: write the number you mean,
  or quote the value if it is text (:func:`yaml11_disagreement`);
* a float literal beyond the float range (``1e400``) is refused rather than read as
  infinity.

Keys are not affected: a key is a name, and mechc takes its source text.
"""

from __future__ import annotations

import math
import re

import yaml
from yaml.constructor import SafeConstructor
from yaml.nodes import ScalarNode

TAG = "tag:yaml.org,2002:"
_CORE_RESOLVERS = (
    (TAG + "null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
    (TAG + "bool", r"^(?:true|True|TRUE|false|False|FALSE)$", list("tTfF")),
    (TAG + "int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", list("-+0123456789")),
    (
        TAG + "float",
        r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$",
        list("-+0123456789."),
    ),
)
_YAML11_FORMS = (  # why YAML 1.1 reads a value as it does, by the look of the value
    (re.compile(r"^[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+"), "base 60"),
    (re.compile(r"^[-+]?0b"), "binary"),
    (re.compile(r"^[-+]?0x"), "hexadecimal"),
    (re.compile(r"^[-+]?0[0-9_]+$"), "octal"),
    (re.compile(r"_"), "digits grouped with `_`"),
)


def install_core_schema(loader_class: type[yaml.SafeLoader]) -> None:
    """Give ``loader_class`` the implicit resolvers of the YAML 1.2 core schema (and only those)."""
    loader_class.yaml_implicit_resolvers = {}
    for tag, pattern, first in _CORE_RESOLVERS:
        loader_class.add_implicit_resolver(tag, re.compile(pattern), first)


def construct_int(node: ScalarNode) -> int:
    """A YAML 1.2 core integer: decimal, ``0o`` octal or ``0x`` hexadecimal."""
    text = node.value
    if text.startswith("0o"):
        return int(text[2:], 8)
    if text.startswith("0x"):
        return int(text[2:], 16)
    return int(text)


def construct_float(node: ScalarNode) -> float:
    """A YAML 1.2 core float; ``ValueError`` for a literal beyond the float range (``1e400``)."""
    text = node.value
    special = text.lstrip("+-").lower()
    if special in (".inf", ".nan"):
        value = math.inf if special == ".inf" else math.nan
        return -value if text.startswith("-") else value
    value = float(text)
    if math.isinf(value):
        raise ValueError(f"`{text}` is beyond the range of a float (about ±1.8e308)")
    return value


def yaml11_disagreement(loader: yaml.SafeLoader, node: ScalarNode, value: object) -> tuple[str, str] | None:
    """(message, hint) when YAML 1.1 reads the plain scalar ``node`` as another number or boolean than ``value``."""
    text = node.value
    tag = _yaml11_tag(text)
    if tag not in (TAG + "int", TAG + "float", TAG + "bool"):
        return None
    construct = {"int": SafeConstructor.construct_yaml_int, "float": SafeConstructor.construct_yaml_float,
                 "bool": SafeConstructor.construct_yaml_bool}[tag.removeprefix(TAG)]  # fmt: skip
    try:
        old = construct(loader, ScalarNode(tag, text, node.start_mark, node.end_mark))
    except (ValueError, yaml.YAMLError):
        return None
    if _same(old, value):
        return None
    form = next((f" ({name})" for pattern, name in _YAML11_FORMS if pattern.search(text)), "")
    message = f"`{text}` is {_reading(old)} in YAML 1.1{form} but {_reading(value)} in YAML 1.2: YAML tools disagree on it"
    numbers = [v for v in (value, old) if isinstance(v, (int, float)) and not isinstance(v, bool)]
    if isinstance(old, bool):
        meant = f"write `{str(old).lower()}`"
    else:
        meant = "write " + " or ".join(f"`{_shown(v)}`" for v in dict.fromkeys(numbers)) + ", the number you mean"
    return message, f"{meant}, or quote `'{text}'` if it is text"


def _yaml11_tag(text: str) -> str:
    """The tag PyYAML's YAML 1.1 resolvers give the plain scalar ``text``."""
    resolvers = yaml.SafeLoader.yaml_implicit_resolvers
    candidates = resolvers.get(text[0] if text else "", []) + resolvers.get(None, [])
    return next((tag for tag, pattern in candidates if pattern.match(text)), TAG + "str")


def _same(old: object, new: object) -> bool:
    if isinstance(old, float) and isinstance(new, float) and math.isnan(old) and math.isnan(new):
        return True
    return type(old) is type(new) and old == new


def _reading(value: object) -> str:
    if isinstance(value, bool):
        return f"the boolean `{str(value).lower()}`"
    if isinstance(value, (int, float)):
        return f"the number {_shown(value)}"
    if value is None:
        return "null"
    return "text"


def _shown(value: object) -> str:
    return str(value)

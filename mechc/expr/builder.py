"""The whitelist: turns a Python ``ast`` into mechc's expression tree or refuses it.

Anything not handled here explicitly is refused (``refusals.py`` words the
message).  Numbers are values, comparisons and ``and``/``or``/``not`` are
conditions; a condition is accepted only as the first argument of ``where``,
or as the whole expression when the caller asks for a condition.
"""

from __future__ import annotations

import ast
from typing import Collection, NoReturn

from . import refusals
from .constants import check_power, read_number
from .errors import ExpressionError
from .limits import MAX_DEPTH, MAX_NODES, MAX_NUMBER_LENGTH
from .positions import SourcePositions
from .tree import Binary, Call, Compare, Logical, Name, Node, Not, Unary
from .vocabulary import CONDITIONAL, CONSTANTS, FUNCTIONS, TIME

_SPLIT = "split it into named definitions"
_ASCII = "use ASCII letters, digits and `_` (generated code and CSV headers need ASCII)"


class TreeBuilder:
    """Builds the tree of one expression; ``used`` collects the names it refers to."""

    def __init__(
        self,
        text: str,
        positions: SourcePositions,
        *,
        declared: Collection[str],
        allow_comparisons: bool,
    ):
        self._text = text
        self._positions = positions
        self._variables = _Variables(declared)
        self._allow_comparisons = allow_comparisons
        self._ascii = text.isascii()
        self._count = 0
        self.used: set[str] = set()

    def build(self, body: ast.expr) -> Node:
        """The tree of the whole expression."""
        if isinstance(body, ast.Tuple) and not body.elts:
            raise ExpressionError("the expression is empty", 0, len(self._text))
        if self._allow_comparisons and _is_condition(body):
            return self._condition(body, 1)
        return self._value(body, 1)

    def _fail(self, node: ast.AST, message: str, hint: str | None = None) -> NoReturn:
        offset, length = self._positions.node_span(node)
        raise ExpressionError(message, offset, length, hint)

    def _source(self, node: ast.AST, limit: int = 40) -> str:
        offset, length = self._positions.node_span(node)
        source = self._text[offset : offset + length]
        return source if len(source) <= limit else source[: limit - 3] + "..."

    def _enter(self, node: ast.AST, depth: int) -> dict[str, int]:
        if depth > MAX_DEPTH:
            self._fail(node, f"the expression is nested more than {MAX_DEPTH} deep", _SPLIT)
        self._count += 1
        if self._count > MAX_NODES:
            self._fail(node, f"the expression has more than {MAX_NODES} parts", _SPLIT)
        offset, length = self._positions.node_span(node)
        return {"offset": offset, "length": length}

    def _value(self, node: ast.expr, depth: int) -> Node:
        if isinstance(node, ast.BinOp):
            return self._chain(node, depth)
        if _is_condition(node):
            self._misplaced_condition(node)
        where = self._enter(node, depth)
        if isinstance(node, ast.Constant):
            source = self._source(node, limit=MAX_NUMBER_LENGTH + 1)
            return read_number(node.value, source, **where)
        if isinstance(node, ast.Name):
            return self._name(node, where)
        if isinstance(node, ast.UnaryOp):
            symbol = refusals.UNARY_OPERATORS.get(type(node.op))
            if symbol is None:
                message, hint = refusals.REFUSED_UNARY_OPERATORS.get(
                    type(node.op), ("this operator is not supported", None)
                )
                raise ExpressionError(message, where["offset"], 1, hint)
            return Unary(symbol, self._value(node.operand, depth + 1), **where)
        if isinstance(node, ast.Call):
            return self._call(node, depth, where)
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            return self._dotted(node, where)
        generic = (f"`{type(node).__name__}` is not allowed in expressions", None)
        message, hint = refusals.NODES.get(type(node), generic)
        self._fail(node, message.replace("{source}", self._source(node)), hint)

    def _chain(self, node: ast.BinOp, depth: int) -> Node:
        # ((a + b) - c) * d: the left spine is a loop, not a recursion.
        spine: list[ast.BinOp] = []
        while isinstance(node, ast.BinOp):
            spine.append(node)
            node = node.left
        spine.reverse()
        places = [self._enter(link, depth) for link in spine]
        value = self._value(node, depth)
        for link, where in zip(spine, places):
            symbol = self._binary_operator(link)
            value = Binary(symbol, value, self._value(link.right, depth + 1), **where)
            if symbol == "**":
                check_power(value, self._text, self._variables)
        return value

    def _binary_operator(self, node: ast.BinOp) -> str:
        symbol = refusals.BINARY_OPERATORS.get(type(node.op))
        if symbol is not None:
            return symbol
        spelling, message, hint = refusals.REFUSED_BINARY_OPERATORS.get(
            type(node.op), ("", "this operator is not supported", None)
        )
        self._fail_between(node.left, node.right, spelling, message, hint, whole=node)

    def _fail_between(
        self,
        left: ast.AST,
        right: ast.AST,
        spelling: str,
        message: str,
        hint: str | None,
        *,
        whole: ast.AST,
    ) -> NoReturn:
        """Point at the operator ``spelling`` between two operands (or at ``whole``)."""
        left_offset, left_length = self._positions.node_span(left)
        right_offset, _ = self._positions.node_span(right)
        gap = self._text[left_offset + left_length : right_offset]
        found = gap.find(spelling) if spelling else -1
        if found < 0:
            self._fail(whole, message, hint)
        raise ExpressionError(message, left_offset + left_length + found, len(spelling), hint)

    def _name(self, node: ast.Name, where: dict[str, int]) -> Name:
        self._require_ascii(node)
        name = node.id
        if name in self._variables:
            self.used.add(name)
            return Name(name, **where)
        if name in CONSTANTS:
            return Name(name, **where)
        if name in FUNCTIONS:
            example = "where(x > 0, x, 0)" if name == CONDITIONAL else f"{name}(x)"
            self._fail(node, f"`{name}` is a function; call it with arguments", f"e.g. `{example}`")
        known = set(self._variables.declared) | {TIME} | set(CONSTANTS) | set(FUNCTIONS)
        offset, length = self._positions.node_span(node)
        raise ExpressionError(f"unknown name `{name}`", offset, length, refusals.did_you_mean(name, known), name=name)

    def _dotted(self, node: ast.Attribute, where: dict[str, int]) -> Name:
        """``body.x``: one name when it is declared (the body columns a summary reads), else refused."""
        self._require_ascii(node)
        name = f"{node.value.id}.{node.attr}"  # type: ignore[attr-defined]
        if name in self._variables:
            self.used.add(name)
            return Name(name, **where)
        dotted = [n for n in self._variables.declared if "." in n]
        if not dotted:  # no column of this kind here: model expressions have no attributes
            self._fail(node, f"attribute access `{self._source(node)}` is not allowed")
        raise ExpressionError(f"unknown column `{name}`", where["offset"], where["length"],
                              refusals.did_you_mean(name, dotted), name=name)  # fmt: skip

    def _require_ascii(self, node: ast.AST) -> None:
        # Python reads identifiers in NFKC form, so check the text, not node.id.
        if self._ascii:
            return
        source = self._source(node, limit=1000)
        if not source.isascii():
            spelled = refusals.ascii_spelling(source)
            hint = _ASCII + (f"; write `{spelled}`" if spelled else "")
            self._fail(node, f"unknown name `{source}`: names must be ASCII", hint)

    def _call(self, node: ast.Call, depth: int, where: dict[str, int]) -> Call:
        function = node.func
        if isinstance(function, ast.Attribute):
            self._fail(function, f"attribute access `{self._source(function)}` is not allowed")
        if not isinstance(function, ast.Name):
            self._fail(function, "only the built-in functions can be called, by name", "e.g. `sin(x)`")
        self._require_ascii(function)
        name = function.id
        if name not in FUNCTIONS:
            if name in self._variables or name in CONSTANTS:
                self._fail(function, f"`{name}` is not a function", f"write `{name}*(...)` to multiply")
            hint = refusals.did_you_mean(name, FUNCTIONS) or "the functions are " + ", ".join(FUNCTIONS)
            self._fail(function, f"unknown function `{name}`", hint)
        for keyword in node.keywords:
            if keyword.arg is None:
                self._fail(keyword, "`**` unpacking is not allowed")
            by_position = f"pass arguments by position, e.g. `{name}(...)`"
            self._fail(keyword, "keyword arguments are not supported", by_position)
        for argument in node.args:
            if isinstance(argument, ast.Starred):
                self._fail(argument, "`*` unpacking is not allowed")
        arity = FUNCTIONS[name]
        if not arity.accepts(len(node.args)):
            hint = "`where(condition, value_if_true, value_if_false)`" if name == CONDITIONAL else None
            self._fail(node, f"`{name}` takes {arity.describe()}, got {len(node.args)}", hint)
        if name == CONDITIONAL:
            condition, if_true, if_false = node.args
            args = (
                self._condition(condition, depth + 1),
                self._value(if_true, depth + 1),
                self._value(if_false, depth + 1),
            )
        else:
            args = tuple(self._value(argument, depth + 1) for argument in node.args)
        return Call(name, args, **where)

    def _condition(self, node: ast.expr, depth: int) -> Node:
        if not _is_condition(node):
            self._value(node, depth)  # refusals inside the operand come first
            message = "expected a condition such as `x > 0`, got a number"
            self._fail(node, message, "compare it, e.g. `x > 0`")
        where = self._enter(node, depth)
        if isinstance(node, ast.Compare):
            return self._compare(node, depth, where)
        if isinstance(node, ast.BoolOp):
            operator = "and" if isinstance(node.op, ast.And) else "or"
            operands = tuple(self._condition(value, depth + 1) for value in node.values)
            return Logical(operator, operands, **where)
        return Not(self._condition(node.operand, depth + 1), **where)

    def _compare(self, node: ast.Compare, depth: int, where: dict[str, int]) -> Node:
        operands = [self._value(node.left, depth + 1)]
        symbols = []
        previous = node.left
        for operator, comparator in zip(node.ops, node.comparators):
            symbol = refusals.COMPARE_OPERATORS.get(type(operator))
            if symbol is None:
                message, hint = refusals.REFUSED_COMPARE_OPERATORS[type(operator)]
                spelling = message.split("`")[1]
                self._fail_between(previous, comparator, spelling, message, hint, whole=node)
            symbols.append(symbol)
            operands.append(self._value(comparator, depth + 1))
            previous = comparator
        if len(symbols) == 1:
            return Compare(symbols[0], operands[0], operands[1], **where)
        # a < b < c is a < b and b < c; b is one node shared by both comparisons.
        comparisons = tuple(
            Compare(symbol, left, right, offset=left.offset, length=_end(right) - left.offset)
            for symbol, left, right in zip(symbols, operands, operands[1:])
        )
        return Logical("and", comparisons, **where)

    def _misplaced_condition(self, node: ast.expr) -> NoReturn:
        if self._allow_comparisons:
            as_number = "turn it into a number with `where(condition, 1, 0)`"
            self._fail(node, "a condition cannot be used as a number", as_number)
        self._fail(node, *refusals.COMPARISON_OUTSIDE_WHERE)


def _is_condition(node: ast.expr) -> bool:
    negation = isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not)
    return negation or isinstance(node, (ast.Compare, ast.BoolOp))


def _end(node: Node) -> int:
    return node.offset + node.length


class _Variables:
    """The declared names and ``t``, without copying the declared names.

    A model with thousands of definitions parses thousands of expressions against
    the same names: a copy per expression would make validation quadratic.
    """

    def __init__(self, declared: Collection[str]):
        self.declared = declared

    def __contains__(self, name: object) -> bool:
        return name == TIME or name in self.declared

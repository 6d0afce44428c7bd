"""The expression tree: frozen nodes that mechc builds from the parsed text.

Every node carries ``offset`` and ``length``, in characters of the expression
text, for error messages; positions take no part in equality (nor in
``repr``), so ``Binary("+", Name("a"), Name("b"))`` equals the tree of
``a + b`` wherever it stands.  Passes over a tree recurse only into non-left
children and walk the left spine of a ``Binary`` chain in a loop
(:func:`left_spine`), so a long sum ``a + b + c + ...`` costs no recursion
depth.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterator, Literal, Union

UnaryOp = Literal["-", "+"]
BinaryOp = Literal["+", "-", "*", "/", "**"]
CompareOp = Literal["<", "<=", ">", ">=", "==", "!="]
LogicalOp = Literal["and", "or"]


@dataclass(frozen=True)
class _Node:
    offset: int = field(default=0, kw_only=True, compare=False, repr=False)
    length: int = field(default=0, kw_only=True, compare=False, repr=False)


@dataclass(frozen=True)
class Number(_Node):
    """A numeric literal; ``text`` is its exact decimal spelling, ``value`` the float."""

    value: float
    text: str


@dataclass(frozen=True)
class Name(_Node):
    """A declared name, ``t``, or one of the constants ``pi`` and ``e``."""

    id: str


@dataclass(frozen=True)
class Unary(_Node):
    """``-operand`` or ``+operand``."""

    op: UnaryOp
    operand: Node


@dataclass(frozen=True)
class Binary(_Node):
    """``left op right`` for the arithmetic operators ``+ - * / **``."""

    op: BinaryOp
    left: Node
    right: Node


@dataclass(frozen=True)
class Call(_Node):
    """A call of a built-in function (see ``vocabulary.FUNCTIONS``)."""

    function: str
    args: tuple[Node, ...]


@dataclass(frozen=True)
class Compare(_Node):
    """``left op right``, a condition; ``a < b < c`` is read as ``a < b and b < c``."""

    op: CompareOp
    left: Node
    right: Node


@dataclass(frozen=True)
class Logical(_Node):
    """``operands[0] and operands[1] and ...`` (or ``or``) over conditions."""

    op: LogicalOp
    operands: tuple[Node, ...]


@dataclass(frozen=True)
class Not(_Node):
    """``not operand`` over a condition."""

    operand: Node


Node = Union[Number, Name, Unary, Binary, Call, Compare, Logical, Not]


def is_condition(node: Node) -> bool:
    """True for nodes whose value is true or false rather than a number."""
    return isinstance(node, (Compare, Logical, Not))


@dataclass(frozen=True)
class Expression:
    """A parsed expression: its text, its tree and the names it uses.

    ``names`` holds every declared name used and ``t`` if used, but not the
    constants ``pi`` and ``e`` (unless declared names shadow them).
    """

    text: str
    root: Node
    names: frozenset[str]

    @property
    def is_condition(self) -> bool:
        """True when the expression is a condition (comparison, and, or, not)."""
        return is_condition(self.root)


def children(node: Node) -> tuple[Node, ...]:
    """The direct children of a node, left to right."""
    if isinstance(node, (Binary, Compare)):
        return (node.left, node.right)
    if isinstance(node, (Unary, Not)):
        return (node.operand,)
    if isinstance(node, Call):
        return node.args
    if isinstance(node, Logical):
        return node.operands
    return ()


def walk(node: Node) -> Iterator[Node]:
    """Every node of the tree, parents before children, without recursion."""
    stack = [node]
    while stack:
        current = stack.pop()
        yield current
        stack.extend(reversed(children(current)))


def left_spine(node: Node) -> tuple[Node, list[Binary]]:
    """Split ``((a op b) op c) op d`` into ``a`` and its ``Binary`` nodes, innermost first.

    Folding ``value = f(a)`` and then ``value = op(value, f(right))`` along the
    list evaluates the chain in a loop instead of by recursion.
    """
    spine: list[Binary] = []
    while isinstance(node, Binary):
        spine.append(node)
        node = node.left
    spine.reverse()
    return node, spine

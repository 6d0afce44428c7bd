"""The values the finiteness pass follows, and the part it refuses.

A constant part of an expression has one of three kinds of value (see
``expr/finiteness.py`` for how each is followed):

* ``exact``: a Fraction, rational arithmetic on literals as symengine does it;
* ``approximate``: a float with a bound on its absolute error, once ``pi``, ``e``
  or a function enters;
* ``defaults``: a float at the default values of the parameters it depends on.

A part that is not a finite real number is a :class:`Problem`; the pass stops at
the first one by raising :class:`Refused`.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from .tree import Node

EXACT, APPROXIMATE, DEFAULTS = "exact", "approximate", "defaults"


@dataclass(frozen=True)
class Value:
    """A constant value: exact (``number`` a Fraction), approximate (a float within ``error``),
    or a float at the default parameter values (``parameters`` it depends on)."""

    kind: str
    number: Fraction | float
    error: float = 0.0
    parameters: frozenset[str] = frozenset()

    @property
    def as_float(self) -> float:
        return float(self.number)


@dataclass(frozen=True)
class Problem:
    """A part of an expression that is not a finite real number: where, and why."""

    node: Node
    reason: str
    parameters: frozenset[str] = frozenset()  # empty: a constant; else the defaults it was evaluated at

    @property
    def at_defaults(self) -> bool:
        return bool(self.parameters)


class Refused(Exception):
    """The first part found that is not a finite real number: ``problem`` says where and why."""

    def __init__(self, problem: Problem):
        self.problem = problem

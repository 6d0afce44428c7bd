"""Find the constant parts of an expression that are not finite real numbers.

symengine folds every part of an expression that has no free names while it
builds it, exactly: ``log(0)`` and ``tan(pi/2)`` become complex infinity,
``sqrt(-1)`` becomes ``I`` and ``1e300*1e300`` an integer beyond the float
range, and no kernel can compute with those. This pass refuses them at
validation, pointing at the innermost such part, before any symbolic work.

Values are followed in three kinds:

* exact: rational arithmetic on literals, as symengine does it (``0.1`` is
  1/10, so ``1/(1 - 0.9999999999999999)`` is 10**16, not a division by zero);
* approximate: a float with a bound on its absolute error, once ``pi``, ``e``
  or a function enters. A value whose error bound covers zero may be exactly
  zero for symengine (``cos(pi/2)`` is 0 exactly), so dividing by it, taking
  its logarithm or ``tan`` at ``pi/2`` is refused;
* at the defaults: a part that uses parameters (and no state) is evaluated in
  floats at the parameters' default values. Parameters are runtime inputs, so
  such a part is only reported when it is not finite at the defaults, and only
  where it is evaluated: ``where(m > 1, log(m - 1), 0)`` is fine for ``m = 1``.

Everything that uses a coordinate, a rate, ``t`` or another state is not
constant and is not checked here (the code printer refuses non-finite results
of simplification, such as ``1/(x - x)``).

This module walks the tree and holds the rules at the defaults; the values and the
refused part are in ``constant_value.py``, the exact arithmetic in ``exact_arithmetic.py``
and the error bounds of the approximate values in ``error_bounds.py``.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Callable

from .constant_value import APPROXIMATE as APPROXIMATE
from .constant_value import DEFAULTS as DEFAULTS
from .constant_value import EXACT as EXACT
from .constant_value import Problem as Problem
from .constant_value import Refused
from .constant_value import Value as Value
from .error_bounds import APPROXIMATE_FUNCTIONS, FLOAT_BINARY, ULP, approximate_binary, domain_problem
from .evaluate import COMPARISONS, FLOAT_FUNCTIONS
from .exact_arithmetic import FAMILY, IDENTITY, exact_binary, gathered, magnitude
from .tree import Binary, Call, Compare, Expression, Logical, Name, Node, Not, Number, Unary, left_spine

_CONSTANTS = {"pi": math.pi, "e": math.e}

Lookup = Callable[[str], "Value | None"]


def check_finite(expression: Expression, lookup: Lookup) -> tuple[Value | None, Problem | None]:
    """The constant value of ``expression`` (None if it varies) and its first non-finite part.

    ``lookup(name)`` gives the value of a declared name: a :class:`Value` for
    parameters (kind ``defaults``) and constant definitions, None for anything
    that varies (coordinates, rates, ``t``, states).
    """

    def name_value(name: str) -> Value | None:
        if name in expression.names:
            return lookup(name)
        return Value(APPROXIMATE, _CONSTANTS[name], _CONSTANTS[name] * ULP)

    evaluator = _Evaluator(name_value, expression.text)
    try:
        value = evaluator.value(expression.root, reachable=True)
        if value is not None and value.kind == EXACT:
            evaluator.approximate(expression.root, value)  # the folded constant must be a float
        return value, None
    except Refused as refused:
        return None, refused.problem


class _Evaluator:
    def __init__(self, lookup: Callable[[str], Value | None], text: str):
        self.lookup = lookup
        self.text = text
        self.coefficients: dict[int, tuple[str, Fraction]] = {}  # id of a varying run -> its exact number

    def source(self, node: Node, limit: int = 40) -> str:
        source = self.text[node.offset : node.offset + node.length].strip()
        return source if len(source) <= limit else source[: limit - 3] + "..."

    def division(self, divisor: Node) -> str:
        text = self.source(divisor)
        return "divides by zero" if text == "0" else f"divides by `{text}`, which is zero"

    # -- failures ---------------------------------------------------------------------------

    def fail(self, node: Node, reason: str, operands: tuple[Value | None, ...], reachable: bool) -> None:
        """Refuse ``node``, unless it depends on parameters and is not evaluated at the defaults."""
        parameters = frozenset().union(*(v.parameters for v in operands if v is not None))
        if parameters and not reachable:
            raise _Unreachable
        raise Refused(Problem(node, reason, parameters))

    # -- conversions ------------------------------------------------------------------------

    def approximate(self, node: Node, value: Value) -> Value:
        """``value`` as a float (exact values are rounded, as code generation will)."""
        if value.kind != EXACT:
            return value
        try:
            number = float(value.number)
        except OverflowError:
            number = math.inf
        if not math.isfinite(number):
            raise Refused(Problem(node, f"is about {magnitude(value.number)}, beyond the float range (±1.8e308)"))
        return Value(APPROXIMATE, number, 0.0 if Fraction(number) == value.number else abs(number) * ULP)

    # -- evaluation -------------------------------------------------------------------------

    def value(self, node: Node, *, reachable: bool) -> Value | None:
        try:
            return self._value(node, reachable)
        except _Unreachable:
            return None

    def _value(self, node: Node, reachable: bool) -> Value | None:
        if isinstance(node, Number):
            return Value(EXACT, Fraction(node.text))
        if isinstance(node, Name):
            return self.lookup(node.id)
        if isinstance(node, Binary):
            return self.chain(node, reachable)
        if isinstance(node, Unary):
            operand = self.value(node.operand, reachable=reachable)
            if node.op == "+":
                return operand
            if operand is None:  # -x is (-1)*x: a product's coefficient changes sign
                self.coefficients[id(node)] = ("product", -self.coefficient(node.operand, None, "product"))
                return None
            return Value(operand.kind, -operand.number, operand.error, operand.parameters)
        if isinstance(node, Call):
            return self.call(node, reachable)
        if isinstance(node, (Compare, Logical, Not)):
            self.truth(node, reachable)
            return None
        raise TypeError(f"not an expression node: {node!r}")

    def chain(self, node: Binary, reachable: bool) -> Value | None:
        """``a op b op c ...`` in a loop; also the numbers symengine gathers into one coefficient.

        ``theta*1e300*1e300`` is ``1e600*theta`` for symengine although no part of
        the text is constant: the exact numbers of a run of ``+ -`` (or ``* /``)
        are summed (multiplied) here too, and must give a float.
        """
        first, chain = left_spine(node)
        value, left_node = self.value(first, reachable=reachable), first
        family, coefficient = None, None
        for link in chain:
            link_family = FAMILY[link.op]
            if link_family != family:
                family = link_family
                coefficient = self.coefficient(left_node, value, family)
            right = self.value(link.right, reachable=reachable)
            if coefficient is not None:
                number = self.coefficient(link.right, right, family)
                coefficient = None if number is None else gathered(link.op, coefficient, number)
            value = self.binary(link, link.op, (left_node, value), (link.right, right), reachable)
            if value is None and coefficient is not None:
                self.approximate(link, Value(EXACT, coefficient))
                if family == "product" and coefficient == 0:
                    value = Value(EXACT, coefficient)  # 0*x is 0 for symengine: 1/(0*x) divides by zero
                else:
                    self.coefficients[id(link)] = (family, coefficient)
            left_node = link
        return value

    def coefficient(self, node: Node, value: Value | None, family: str | None) -> Fraction | None:
        """The exact number ``node`` adds to a run of ``family``: itself if exact, the coefficient
        of a varying run of the same family (symengine merges (2e300*x)*(3e300*y) into 6e600*x*y),
        the identity for anything else, or None where no exact number is followed."""
        if family is None:
            return None
        if value is not None:
            return value.number if value.kind == EXACT else IDENTITY[family]
        merged = self.coefficients.get(id(node))
        return merged[1] if merged is not None and merged[0] == family else IDENTITY[family]

    def binary(self, node, op, left, right, reachable) -> Value | None:
        (left_node, a), (right_node, b) = left, right
        if a is None or b is None:
            for child, value in (left, right):  # a constant operand of a varying part is folded alone
                if value is not None and value.kind == EXACT:
                    self.approximate(child, value)
            if op == "/" and b is not None and abs(b.as_float) <= b.error:  # exactly zero at the defaults
                self.fail(node, self.division(right_node), (b,), reachable)
            if op == "**" and a is not None and a.as_float <= a.error:
                # d(a**x) = a**x*log(a)*dx: complex infinity for a = 0, complex for a < 0
                base = "zero" if abs(a.as_float) <= a.error else "a negative number"
                reason = f"raises {base} to a power that varies (its derivative holds the logarithm of {base})"
                self.fail(node, reason, (a,), reachable)
            return None
        division = self.division(right_node) if op == "/" else ""
        if a.kind == EXACT and b.kind == EXACT:
            return exact_binary(node, op, a, b, division)
        integer_exponent = b.kind == EXACT and b.number.denominator == 1
        a, b = self.approximate(left_node, a), self.approximate(right_node, b)
        if a.parameters or b.parameters:
            return self.at_defaults(node, FLOAT_BINARY[op], (a, b), reachable)
        return approximate_binary(node, op, a, b, division, integer_exponent)

    def at_defaults(self, node, function, operands: tuple[Value, ...], reachable: bool) -> Value | None:
        """``function`` of the operands' floats at the default parameter values."""
        parameters = frozenset().union(*(v.parameters for v in operands))
        try:
            value = function(*(v.as_float for v in operands))
        except ZeroDivisionError:
            self.fail(node, "divides by zero", operands, reachable)
        except OverflowError:
            self.fail(node, "is beyond the float range (±1.8e308)", operands, reachable)
        except ValueError:
            self.fail(node, "is not a real number (outside the domain of the function)", operands, reachable)
        if not math.isfinite(value):
            self.fail(node, "is not finite", operands, reachable)
        return Value(DEFAULTS, value, 0.0, parameters)

    # -- functions --------------------------------------------------------------------------

    def call(self, node: Call, reachable: bool) -> Value | None:
        if node.function == "where":
            return self.where(node, reachable)
        args = [self.value(argument, reachable=reachable) for argument in node.args]
        if any(a is None for a in args):
            for child, value in zip(node.args, args):
                if value is not None and value.kind == EXACT:
                    self.approximate(child, value)
            return None
        args = [self.approximate(child, a) for child, a in zip(node.args, args)]
        if any(a.parameters for a in args):
            exact = tuple(Value(a.kind, a.number, 0.0, a.parameters) for a in args)
            refusal = domain_problem(node.function, exact)
            if refusal is not None:
                self.fail(node, refusal, exact, reachable)
            return self.at_defaults(node, FLOAT_FUNCTIONS[node.function], tuple(args), reachable)
        return APPROXIMATE_FUNCTIONS[node.function](node, *args)

    def where(self, node: Call, reachable: bool) -> Value | None:
        condition, if_true, if_false = node.args
        truth = self.truth(condition, reachable)
        true_value = self.value(if_true, reachable=reachable and truth is not False)
        false_value = self.value(if_false, reachable=reachable and truth is not True)
        for child, value in ((if_true, true_value), (if_false, false_value)):
            if value is not None and value.kind == EXACT:
                self.approximate(child, value)
        if truth is None:
            return None
        return true_value if truth else false_value

    def truth(self, node: Node, reachable: bool) -> bool | None:
        """True or False when a condition is decided by constants (or the defaults), else None."""
        if isinstance(node, Compare):
            left = self.value(node.left, reachable=reachable)
            right = self.value(node.right, reachable=reachable)
            if left is None or right is None:
                return None
            left, right = self.approximate(node.left, left), self.approximate(node.right, right)
            if left.as_float == right.as_float and left.error == right.error == 0.0:
                return COMPARISONS[node.op](0.0, 0.0)
            if abs(left.as_float - right.as_float) <= left.error + right.error:
                return None  # too close to tell how symengine decides it
            return COMPARISONS[node.op](left.as_float, right.as_float)
        if isinstance(node, Not):
            truth = self.truth(node.operand, reachable)
            return None if truth is None else not truth
        if isinstance(node, Logical):
            truths = [self.truth(operand, reachable) for operand in node.operands]
            decisive = node.op == "or"  # True decides `or`, False decides `and`
            if decisive in truths:
                return decisive
            return None if None in truths else not decisive
        value = self.value(node, reachable=reachable)  # a number as a condition: validation refuses it
        return None if value is None else bool(value.as_float)


class _Unreachable(Exception):
    """A part that depends on parameters failed where the defaults do not evaluate it."""

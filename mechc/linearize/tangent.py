"""Forward-mode differentiation of a straight-line program, as generated source.

A program is a list of assignments ``s_k = e_k(inputs, s_<k)`` (what common-subexpression
elimination, or the articulated-body recursion, gives). Its tangent along a direction is
``ṡ_k = Σ_a (∂e_k/∂a) ȧ`` over the free symbols ``a`` of ``e_k`` (the chain rule, one
assignment at a time). The local partials ``∂e_k/∂a`` are numbers at the operating point:
they are computed once, with the program, and the tangent program that runs once per
direction is a sparse linear recursion over them. A symbol whose tangent is identically
zero (a constant, the time) is dropped statically.
"""

from __future__ import annotations

import itertools

import symengine as se

from ..codegen.printer import PythonPrinter, bounded_statements
from ..errors import Diagnostic, ModelError
from .derivative import derivative

_FRESH = itertools.count()


def basic(value):
    """Symbolic form of a kernel expression (plain Python zeros appear for absent terms)."""
    return value if isinstance(value, se.Basic) else se.Integer(int(value))


class TangentProgram:
    """Primal lines (with the local partials) of programs added in order, sharing one namespace,
    and their tangent lines for a chosen set of seeded inputs.

    ``differentiable`` holds every symbol whose tangent may be non-zero (the inputs that can be
    seeded, then every assignment that depends on one); ``chain`` the tangent recursion as
    (symbol, [(argument, coefficient source)]), in order. Every symbol is printed by its own
    name, so names are unique across the kernel.
    """

    def __init__(self, names: dict, inputs):
        self.names = dict(names)
        self.differentiable = set(inputs)
        self.primal: list[str] = []
        self.chain: list[tuple] = []
        self.printer = PythonPrinter(self.names)
        self._pending: list = []

    def _fresh(self, prefix: str):
        symbol = se.Symbol(f"{prefix}{next(_FRESH)}")
        self.names[symbol] = symbol.name
        return symbol

    def assign(self, steps, *, cse: bool = False, prefix: str = "_s") -> None:
        """Append the assignments ``steps`` [(symbol, expression)], optionally through CSE first."""
        symbols = [s for s, _ in steps]
        expressions = [basic(e) for _, e in steps]
        if cse:
            replacements, reduced = se.cse(expressions) if expressions else ([], [])
        else:
            replacements, reduced = [], expressions
        replacements, reduced = bounded_statements(list(replacements), list(reduced))
        renaming = {}
        program = []
        for symbol, expression in replacements:
            fresh = self._fresh(prefix)
            renaming[symbol] = fresh
            program.append((fresh, expression.xreplace(renaming) if renaming else expression))
        for symbol, expression in zip(symbols, reduced):
            if symbol not in self.names:
                self.names[symbol] = symbol.name
            program.append((symbol, expression.xreplace(renaming) if renaming else expression))
        self._differentiate(program)

    def outputs(self, expressions, *, prefix: str = "_o") -> list:
        """Assign each of ``expressions`` (through CSE) to a fresh symbol; those symbols."""
        symbols = [self._fresh(prefix) for _ in expressions]
        self.assign(list(zip(symbols, expressions)), cse=True, prefix=prefix + "c")
        return symbols

    def input(self, symbol) -> None:
        """Declare ``symbol`` (assigned by code outside the program, e.g. a solve) as differentiable."""
        self.names.setdefault(symbol, symbol.name)
        self.differentiable.add(symbol)

    def _differentiate(self, program) -> None:
        for symbol, expression in program:
            self.primal.append(f"    {self.names[symbol]} = {self.printer(expression)}")
            terms = []
            for argument in sorted(expression.free_symbols & self.differentiable, key=lambda s: s.name):
                try:
                    partial = derivative(expression, argument)
                except RuntimeError as error:  # a function without a derivative rule
                    raise _underived(f"{expression}"[:80], str(error)) from None
                if partial != 0:
                    terms.append((argument, partial))
            if terms:
                self.differentiable.add(symbol)
                self._pending.append((symbol, terms))
        self._flush()

    def _flush(self) -> None:
        pending, self._pending = self._pending, []
        non_constant = []
        for symbol, terms in pending:
            for argument, partial in terms:
                _refuse_underived(partial, symbol)
                if not partial.is_Number:
                    non_constant.append(partial)
        replacements, reduced = se.cse(non_constant) if non_constant else ([], [])
        replacements, reduced = bounded_statements(list(replacements), list(reduced))
        renaming = {}
        for symbol, expression in replacements:
            fresh = self._fresh("_h")
            renaming[symbol] = fresh
            self.primal.append(f"    {fresh.name} = {self.printer(expression.xreplace(renaming))}")
        values = iter(reduced)
        for symbol, terms in pending:
            coefficients = []
            for argument, partial in terms:
                if partial.is_Number:
                    coefficients.append((argument, self.printer(partial), False))
                    continue
                value = next(values).xreplace(renaming)
                if value.is_Symbol:
                    coefficients.append((argument, self.names[value], True))
                    continue
                g = self._fresh("_g")
                self.primal.append(f"    {g.name} = {self.printer(value)}")
                coefficients.append((argument, g.name, True))
            self.chain.append((symbol, coefficients))

    def mark(self) -> int:
        """The position in the tangent recursion, for ``tangent_lines(..., start, end)``."""
        return len(self.chain)

    def tangent_lines(self, active: dict, start: int = 0, end: int | None = None, *, value=str,
                      indent: str = "        ") -> list[str]:  # fmt: skip
        """Tangent lines of the recursion between two marks, given ``active`` (symbol -> tangent name of
        each symbol whose tangent is non-zero for this seed set), which is extended in place.

        ``value(name)`` is the source that reads a primal local (the partials) where the lines run."""
        lines = []
        for symbol, coefficients in self.chain[start:end]:
            parts = []
            for argument, coefficient, is_name in coefficients:
                if argument not in active:
                    continue
                tangent = active[argument]
                if is_name:
                    coefficient = value(coefficient)
                parts.append(tangent if coefficient == "1.0" else f"{coefficient} * {tangent}")
            if parts:
                active[symbol] = "d" + self.names[symbol]
                lines.append(f"{indent}{active[symbol]} = " + " + ".join(parts))
        return lines


def _refuse_underived(partial, symbol) -> None:
    """A derivative symengine could not take (a function without a derivative rule) is a located refusal."""
    text = str(partial)
    if "Derivative" in text or "Subs(" in text:
        raise _underived(text[:80], "no derivative rule")


def _underived(text: str, why: str) -> ModelError:
    return ModelError([Diagnostic(
        f"while linearising: an expression has no derivative mechc can take ({why}): {text}",
        None,
        hint="linearisation needs differentiable equations; replace the function near the operating point",
    )])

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

from ..codegen.printer import PythonPrinter
from ..codegen.statement_bounds import bounded_statements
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
    (symbol, [(argument, coefficient source, is a name, negated)]), in order. Every symbol is
    printed by its own name, so names are unique across the kernel. A partial that is ± a symbol
    or ± an expression the program already assigned is read from it (``_named``): numba spends
    about a millisecond of compile time per statement, and −sin u of ∂cos u/∂u is a step already.
    """

    def __init__(self, names: dict, inputs):
        self.names = dict(names)
        self.differentiable = set(inputs)
        self.primal: list[str] = []
        self.chain: list[tuple] = []
        self.printer = PythonPrinter(self.names)
        self._pending: list = []
        self.known: dict = {}  # expression -> the symbol assigned it (a partial that is one is read, not recomputed)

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
            if not expression.is_Atom:
                self.known.setdefault(expression, symbol)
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
                if not partial.is_Number and self._named(partial) is None:
                    non_constant.append(partial)
        replacements, reduced = se.cse(non_constant) if non_constant else ([], [])
        replacements, reduced = bounded_statements(list(replacements), list(reduced))
        renaming = {}
        for symbol, expression in replacements:
            expression = expression.xreplace(renaming)
            named = self._named(expression)
            if named is not None:  # ± a symbol: read where used, no statement
                renaming[symbol] = -named[0] if named[1] else named[0]
                continue
            fresh = self._fresh("_h")
            renaming[symbol] = fresh
            self.primal.append(f"    {fresh.name} = {self.printer(expression)}")
        values = iter(reduced)
        for symbol, terms in pending:
            coefficients = []
            for argument, partial in terms:
                if partial.is_Number:
                    negative = partial.is_negative
                    coefficients.append((argument, self.printer(-partial if negative else partial), False, negative))
                    continue
                named = self._named(partial)
                if named is not None:
                    coefficients.append((argument, self.names[named[0]], True, named[1]))
                    continue
                value = next(values).xreplace(renaming)
                named = self._named(value)
                if named is not None:
                    coefficients.append((argument, self.names[named[0]], True, named[1]))
                    continue
                g = self._fresh("_g")
                self.primal.append(f"    {g.name} = {self.printer(value)}")
                self.known.setdefault(value, g)
                coefficients.append((argument, g.name, True, False))
            self.chain.append((symbol, coefficients))

    def _named(self, value):
        """(symbol, negated) when ``value`` is ± a symbol or ± an expression the program already
        assigned (∂cos u/∂u = −sin u is the negation of a step): no statement of its own."""
        if value.is_Symbol:
            return value, False
        if value in self.known:
            return self.known[value], False
        negated = -value
        if negated.is_Symbol:
            return negated, True
        if negated in self.known:
            return self.known[negated], True
        return None

    def mark(self) -> int:
        """The position in the tangent recursion, for ``tangent_lines(..., start, end)``."""
        return len(self.chain)

    def tangent_lines(self, active: dict, start: int = 0, end: int | None = None, *, value=str,
                      indent: str = "        ", prefix: str = "d") -> list[str]:  # fmt: skip
        """Tangent lines of the recursion between two marks, given ``active`` (symbol -> tangent name of
        each symbol whose tangent is non-zero for this seed set), which is extended in place.

        ``value(name)`` is the source that reads a primal local (the partials) where the lines run;
        a tangent is named ``prefix`` + the primal's name (a prefix per column group keeps every
        local assigned once, so numba's SSA reconstruction has nothing to rename)."""
        lines = []
        for symbol, coefficients in self.chain[start:end]:
            parts = []
            for argument, coefficient, is_name, negative in coefficients:
                if argument not in active:
                    continue
                tangent = active[argument]
                if is_name:
                    coefficient = value(coefficient)
                term = tangent if coefficient == "1.0" else f"{coefficient} * {tangent}"
                parts.append((" - " if negative else " + ") + term)
            if parts:
                active[symbol] = prefix + self.names[symbol]
                text = "".join(parts)
                text = "-" + text[3:] if text.startswith(" - ") else text[3:]
                lines.append(f"{indent}{active[symbol]} = {text}")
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

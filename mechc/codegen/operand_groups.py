"""Long sums and products as balanced bracketed groups of at most ``CHUNK`` operands.

Source that Python cannot compile is never produced: sums and products of many
terms are printed as balanced groups of at most ``CHUNK`` operands (CPython's
compiler recurses once per operand of ``a + b + c + ...`` and fails beyond
about a thousand).
"""

from __future__ import annotations

CHUNK = 16
"""Operands of one flat sum or product in the source; more are grouped in brackets."""


def joined(pieces: list[str], joiner: str) -> str:
    """``a*b*c`` for few pieces; balanced bracketed groups of at most ``CHUNK`` for many."""
    while len(pieces) > CHUNK:
        pieces = ["(" + joiner.join(pieces[i : i + CHUNK]) + ")" for i in range(0, len(pieces), CHUNK)]
    return joiner.join(pieces)


def signed_sum(terms: list[tuple[bool, str]]) -> str:
    """``(a - b + c)`` from (negative, text) pairs; balanced groups of at most ``CHUNK`` for many."""
    while len(terms) > CHUNK:
        terms = [(False, _flat_sum(terms[i : i + CHUNK])) for i in range(0, len(terms), CHUNK)]
    return _flat_sum(terms)


def _flat_sum(terms: list[tuple[bool, str]]) -> str:
    text = ""
    for negative, piece in terms:
        if not text:
            text = f"-{piece}" if negative else piece
        else:
            text += f" - {piece}" if negative else f" + {piece}"
    return f"({text})"


def group_levels(count: int) -> int:
    """How many levels of bracketed groups ``joined`` and ``signed_sum`` print for ``count`` operands."""
    levels = 1
    while count > CHUNK:
        count = -(-count // CHUNK)
        levels += 1
    return levels

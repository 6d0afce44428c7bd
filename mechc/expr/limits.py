"""Size limits on expression text, each with the attack or accident it stops.

Model files arrive in pull requests that CI runs, so an expression must not be
able to exhaust the C stack, memory or time of the machine that parses it.
Every limit is far above what a hand-written mechanical model needs.
"""

from __future__ import annotations

MAX_TEXT_LENGTH = 200_000
"""Characters in one expression: bounds the time of every later pass; the
largest generated expression we have seen is a few thousand characters."""

MAX_DEPTH = 100
"""Nesting of brackets (checked by a scan before ``ast.parse``, so that a
pathological ``((((...`` cannot overflow the C stack of CPython's parser) and
of the tree (unary operators, calls, right operands): every pass over the tree
recurses at most this deep.  A chain ``a + b + c + ...`` counts as one level."""

MAX_NODES = 50_000
"""Nodes in one tree: bounds memory and the size of the symbolic expression
built from it (a long flat sum is the legitimate large case)."""

MAX_EXPONENT = 64
"""Largest ``|exponent|`` of ``**`` when the exponent is a constant: stops
``9**9**9`` from making symengine compute an integer with 370 million digits.
Powers of coordinates in mechanics are small (``x**2``, ``x**4``)."""

MAX_NUMBER_LENGTH = 100
"""Characters in one numeric literal: a float holds 17 significant digits, and
the exact rational built from the text should stay small."""

MAX_NESTING = 100
"""Nesting of an expression with its definitions written out, the same limit as for one
expression (``MAX_DEPTH``); a run of ``+``/``-`` or ``*``/``/`` counts once, as symengine
flattens it. 5,000 definitions that each wrap the previous one in a function nest 5,000
deep; the symbolic stages (symengine, and sympy for ``mechc equations``) follow such a
chain by recursion, which must not run out. The shipped models nest at most 20 deep."""

MAX_EXPRESSION_SIZE = 250_000
"""The default budget on the size of a model's equations, in operations: each
expression with its definitions written out, the estimate of its derivative, and
the derived equations counted once per distinct subexpression (what common-
subexpression elimination leaves). The largest models we ship or benchmark stay
below 60,000 (a 12-link spatial chain of bodies: 58,000). Raise it with the
environment variable ``MECHC_MAX_EXPRESSION_SIZE``; the model file cannot, so that
a model from a pull request cannot lift the limit that protects the CI machine."""

EXPRESSION_SIZE_VARIABLE = "MECHC_MAX_EXPRESSION_SIZE"


def expression_size_budget() -> int:
    """The budget in operations: ``$MECHC_MAX_EXPRESSION_SIZE`` or ``MAX_EXPRESSION_SIZE``.

    Raises ``MechcError`` (reported without a traceback) when the variable is set
    to anything but a positive whole number.
    """
    import os

    from ..errors import MechcError

    text = os.environ.get(EXPRESSION_SIZE_VARIABLE, "").strip().replace("_", "")
    if not text:
        return MAX_EXPRESSION_SIZE
    if not text.isdigit() or int(text) < 1 or len(text) > 18:
        raise MechcError(
            f"{EXPRESSION_SIZE_VARIABLE} must be a positive whole number of operations "
            f"(default {MAX_EXPRESSION_SIZE}), got {os.environ[EXPRESSION_SIZE_VARIABLE][:40]!r}"
        )
    return int(text)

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

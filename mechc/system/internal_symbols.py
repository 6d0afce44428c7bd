"""Symbols mechc makes for itself while deriving and generating code.

They are plain symbols with names no model can declare (a declared name starts with a
letter; these start with ``_mechc_``), not ``symengine.Dummy``: a dummy's hash comes from
a counter of every dummy created before it in the process, and symengine orders the
terms of sums and products by hash, so with dummies the generated source (and the
rounding of every result) depended on which models the process had compiled before.
With these, a model generates the same module in every process, and its runs are
bit-identical after the cache is rebuilt. ``site`` keeps the symbols of different
stages apart, as dummies were.
"""

from __future__ import annotations

import symengine as se


def internal_symbol(site: str, name: str = "") -> se.Symbol:
    """The symbol ``_mechc_<site>[_<name>]`` (never a declared name)."""
    return se.Symbol(f"_mechc_{site}_{name}" if name else f"_mechc_{site}")

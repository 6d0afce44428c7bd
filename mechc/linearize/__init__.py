"""Equilibria, trim and exact linearisation (issue 14): ``linearize``, ``trim``, ``LinearModel``, modes.

Heavy work (deriving, generating and compiling the Jacobian kernel) happens on the first call only.
"""

from __future__ import annotations


def linearize(*args, **kwargs):
    from .linearisation import linearize as run

    return run(*args, **kwargs)


def trim(*args, **kwargs):
    from .trim_problem import trim as run

    return run(*args, **kwargs)


__all__ = ["linearize", "trim"]

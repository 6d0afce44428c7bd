"""The expression language of model files: parse, inspect, evaluate, build symbolically.

This is the security boundary of mechc: model text is parsed with
``ast.parse`` and walked against a whitelist; nothing is ever evaluated by
Python.  Importing this package is cheap (no sympy, no symengine); the
symengine builder is in :mod:`mechc.expr.symbolic` and loaded on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

from .errors import ExpressionError as ExpressionError
from .evaluate import evaluate as evaluate
from .parser import parse_expression as parse_expression
from .tree import Binary as Binary
from .tree import Call as Call
from .tree import Compare as Compare
from .tree import Expression as Expression
from .tree import Logical as Logical
from .tree import Name as Name
from .tree import Node as Node
from .tree import Not as Not
from .tree import Number as Number
from .tree import Unary as Unary
from .tree import walk as walk
from .vocabulary import CONSTANTS as CONSTANTS
from .vocabulary import FUNCTIONS as FUNCTIONS
from .vocabulary import TIME as TIME

if TYPE_CHECKING:
    import symengine


def to_symengine(expression: Expression, symbols: Mapping[str, "symengine.Basic"]) -> "symengine.Basic":
    """The symengine object of ``expression``; see :func:`mechc.expr.symbolic.to_symengine`."""
    from .symbolic import to_symengine as _to_symengine

    return _to_symengine(expression, symbols)

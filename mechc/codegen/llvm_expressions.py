"""Expressions of a straight-line kernel as LLVM IR, each construct as numba lowers it.

:class:`ExpressionTranslator` holds the kernel's names (``t``, its pointers, the types and
``alloca`` slots of its locals) and lowers one expression at a time to (type, LLVM value);
:class:`mechc.codegen.llvm_kernel.Translator` adds the statements. With ``ir`` None nothing is
built: the types are inferred and the subset checked (the same ``Unsupported``).

Each construct is lowered as numba lowers it (``numba/cpython/numbers.py``,
``mathimpl.py``, ``builtins.py``, error_model="numpy", no fastmath), so the machine code
computes bit for bit what the numba cfunc computes:

* an int literal meeting a float is converted to float64 (numba's ``sitofp`` of a constant);
  arithmetic on two ints is refused (numba would do int64 arithmetic);
* ``a / b`` is ``fdiv`` (no zero check under error_model="numpy"); ``a ** b`` is ``llvm.pow``
  for two floats (numba unrolls an int-literal exponent: refused);
* ``-a`` is ``fsub -0.0, a``; ``<, <=, >, >=, ==`` are ordered comparisons and ``!=``
  unordered, so ``not a > 0.0`` is true for NaN; ``bool == bool`` compares the bits;
  the truth of a float is ``a != 0.0`` unordered (NaN is true);
* ``math.sin, cos, exp, log`` and ``abs``/``math.fabs`` are LLVM intrinsics; ``sqrt, tan,
  asin, acos, atan, sinh, cosh, tanh, log1p, expm1, atan2`` calls of libm declared
  ``readonly nounwind`` (``cgutils.insert_pure_function``);
* ``max(a, b, ...)`` folds left with ``select(b > acc, b, acc)`` (``min`` with ``<``),
  Python's order for NaN; ``_sign(v)`` is 1.0 if v > 0, −1.0 if v < 0, else 0.0;
* ``a if c else b`` evaluates only the branch taken (branches and a phi, as numba does).
"""

from __future__ import annotations

import ast

from .solve_helpers import SIGN_FUNCTION

FLOAT, INT, BOOL = "float64", "int64", "bool"
# Calls of ``math`` lowered to LLVM intrinsics, and to libm functions (mathimpl.py).
_INTRINSICS = {"sin": "llvm.sin", "cos": "llvm.cos", "exp": "llvm.exp", "log": "llvm.log", "fabs": "llvm.fabs"}
_LIBM = {name: name for name in ("sqrt", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "log1p", "expm1")}
_ORDERED = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "=="}
# The operators of float arithmetic (binary, and in ``name op= e``).
ARITHMETIC = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)


class Unsupported(Exception):
    """The kernel uses a construct outside the subset (the message says which); numba compiles it."""


class ExpressionTranslator:
    """The kernel's names and its expressions as (type, LLVM value or None); with ``ir`` None only types.

    ``builder`` stays None (types and the subset only) unless the subclass lowering the statements
    builds IR; it then also sets ``llvm_function``, ``arguments``, ``entry`` and ``double``, ``i64``, ``i1``.
    """

    def __init__(self, function: ast.FunctionDef, helpers: dict, ir):
        self.function, self.ir = function, ir
        arguments = function.args
        if arguments.posonlyargs or arguments.kwonlyargs or arguments.vararg or arguments.kwarg or arguments.defaults:
            raise Unsupported("only plain positional arguments")
        names = [a.arg for a in arguments.args]
        if len(names) < 2:
            raise Unsupported("a kernel takes t and at least one pointer")
        self.time, self.pointers = names[0], {name: i + 1 for i, name in enumerate(names[1:])}
        self.sign_allowed = "_sign" in helpers and ast.dump(helpers["_sign"]) == ast.dump(
            ast.parse(SIGN_FUNCTION).body[0]  # the only `_sign` a kernel may call
        )
        self.types: dict[str, str] = {}
        self.slots: dict[str, object] = {}
        self.builder = None

    # ---- expressions: (type, llvm value or None)

    def _expression(self, node):
        method = getattr(self, f"_{type(node).__name__}", None)
        if method is None:
            raise Unsupported(f"the expression `{ast.unparse(node)}`")
        return method(node)

    def _Constant(self, node):
        value = node.value
        if type(value) is bool:
            return BOOL, self._constant(BOOL, value)
        if type(value) is int:
            if not -(2**63) <= value < 2**63:
                raise Unsupported(f"the int literal {value} does not fit int64")
            return INT, value  # a Python int until it meets a float (then converted, as numba's sitofp)
        if type(value) is float:
            return FLOAT, self._constant(FLOAT, value)
        raise Unsupported(f"the literal {value!r}")

    def _Name(self, node):
        if node.id == self.time:
            return FLOAT, self.arguments[0] if self.builder is not None else None
        if node.id in self.pointers:
            raise Unsupported(f"the pointer `{node.id}` used as a value")
        kind = self.types.get(node.id)
        if kind is None:
            raise Unsupported(f"`{node.id}` is read before it is assigned (or is a global)")
        if self.builder is None:
            return kind, None
        return kind, self.builder.load(self.slots[node.id])

    def _Subscript(self, node):
        pointer = self._element(node)
        return FLOAT, self.builder.load(pointer) if self.builder is not None else None

    def _element(self, node):
        """The address of ``ptr[k]`` (getitem/setitem of a CPointer in numba: a gep)."""
        if not (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name) and node.value.id in self.pointers):
            raise Unsupported(f"`{ast.unparse(node)}`: only argument pointers are indexed")
        index = node.slice
        if not (isinstance(index, ast.Constant) and type(index.value) is int and 0 <= index.value < 2**31):
            raise Unsupported(f"`{ast.unparse(node)}`: the index must be a non-negative int literal")
        if self.builder is None:
            return None
        base = self.arguments[self.pointers[node.value.id]]
        return self.builder.gep(base, [self.ir.Constant(self.i64, index.value)])

    def _BinOp(self, node):
        if not isinstance(node.op, ARITHMETIC):
            raise Unsupported(f"the operator of `{ast.unparse(node)}`")
        left_kind, left = self._expression(node.left)
        right_kind, right = self._expression(node.right)
        if BOOL in (left_kind, right_kind) or (left_kind == INT and right_kind == INT):
            raise Unsupported(f"`{ast.unparse(node)}` is not float arithmetic")
        if isinstance(node.op, ast.Pow) and INT in (left_kind, right_kind):
            raise Unsupported(f"`{ast.unparse(node)}`: a power with an int operand")
        if self.builder is None:
            return FLOAT, None
        left, right = self._float(left_kind, left), self._float(right_kind, right)
        b = self.builder
        if isinstance(node.op, ast.Add):
            return FLOAT, b.fadd(left, right)
        if isinstance(node.op, ast.Sub):
            return FLOAT, b.fsub(left, right)
        if isinstance(node.op, ast.Mult):
            return FLOAT, b.fmul(left, right)
        if isinstance(node.op, ast.Div):
            return FLOAT, b.fdiv(left, right)
        return FLOAT, b.call(self._intrinsic("llvm.pow", 2), [left, right])

    def _UnaryOp(self, node):
        kind, value = self._expression(node.operand)
        if isinstance(node.op, ast.Not):
            if kind == INT:
                raise Unsupported(f"`{ast.unparse(node)}` of an int")
            return BOOL, self.builder.not_(self._truth(kind, value)) if self.builder is not None else None
        if kind == BOOL or not isinstance(node.op, (ast.USub, ast.UAdd)):
            raise Unsupported(f"`{ast.unparse(node)}`")
        if kind == INT:
            return INT, (-value if isinstance(node.op, ast.USub) else value)
        if self.builder is None or isinstance(node.op, ast.UAdd):
            return FLOAT, value
        return FLOAT, self.builder.fsub(self._constant(FLOAT, -0.0), value)

    def _Compare(self, node):
        if len(node.ops) != 1:
            raise Unsupported(f"the chained comparison `{ast.unparse(node)}`")
        op = type(node.ops[0])
        left_kind, left = self._expression(node.left)
        right_kind, right = self._expression(node.comparators[0])
        if BOOL in (left_kind, right_kind):
            if left_kind != right_kind or op not in (ast.Eq, ast.NotEq):
                raise Unsupported(f"`{ast.unparse(node)}` compares a bool with something else than a bool")
            if self.builder is None:
                return BOOL, None
            return BOOL, self.builder.icmp_unsigned("==" if op is ast.Eq else "!=", left, right)
        if left_kind == INT and right_kind == INT:
            raise Unsupported(f"`{ast.unparse(node)}` compares two ints")
        if op not in _ORDERED and op is not ast.NotEq:
            raise Unsupported(f"the comparison `{ast.unparse(node)}`")
        if self.builder is None:
            return BOOL, None
        left, right = self._float(left_kind, left), self._float(right_kind, right)
        if op is ast.NotEq:
            return BOOL, self.builder.fcmp_unordered("!=", left, right)
        return BOOL, self.builder.fcmp_ordered(_ORDERED[op], left, right)

    def _IfExp(self, node):
        condition_kind, condition = self._expression(node.test)
        if self.builder is None:
            kinds = {self._expression(node.body)[0], self._expression(node.orelse)[0]}
            return self._joined(kinds, node), None
        condition = self._truth(condition_kind, condition)
        b, function = self.builder, self.llvm_function
        then, otherwise, merge = (function.append_basic_block(n) for n in ("then", "else", "merge"))
        b.cbranch(condition, then, otherwise)
        branches = []
        for block, branch in ((then, node.body), (otherwise, node.orelse)):
            b.position_at_end(block)
            kind, value = self._expression(branch)
            branches.append((kind, value, b.block))  # the block it ended in (a nested `if` moves it)
            b.branch(merge)
        kind = self._joined({k for k, _, _ in branches}, node)
        b.position_at_end(merge)
        phi = b.phi(self.i1 if kind == BOOL else self.double)
        for branch_kind, value, block in branches:
            phi.add_incoming(self._float(branch_kind, value), block)
        return kind, phi

    def _Call(self, node):
        if node.keywords:
            raise Unsupported(f"the call `{ast.unparse(node)}` with keywords")
        name = ast.unparse(node.func)
        arguments = [self._expression(a) for a in node.args]
        kinds = [k for k, _ in arguments]
        if BOOL in kinds:
            raise Unsupported(f"`{name}` of a bool")
        if name.startswith("math.") and name[5:] in _INTRINSICS or name == "abs":
            self._arity(node, 1)
            if name == "abs" and kinds[0] == INT:
                raise Unsupported("`abs` of an int")
            intrinsic = _INTRINSICS["fabs" if name == "abs" else name[5:]]
            return FLOAT, self._call(lambda: self._intrinsic(intrinsic, 1), arguments)
        if name.startswith("math.") and name[5:] in _LIBM:
            self._arity(node, 1)
            return FLOAT, self._call(lambda: self._libm(name[5:], 1), arguments)
        if name == "math.atan2":
            self._arity(node, 2)
            return FLOAT, self._call(lambda: self._libm("atan2", 2), arguments)
        if name in ("max", "min") and len(arguments) >= 2:
            if all(k == INT for k in kinds):
                raise Unsupported(f"`{name}` of ints")
            if self.builder is None:
                return FLOAT, None
            accumulator = self._float(*arguments[0])
            for kind, value in arguments[1:]:
                value = self._float(kind, value)
                pred = self.builder.fcmp_ordered(">" if name == "max" else "<", value, accumulator)
                accumulator = self.builder.select(pred, value, accumulator)
            return FLOAT, accumulator
        if name == "_sign" and self.sign_allowed:
            self._arity(node, 1)
            if self.builder is None:
                return FLOAT, None
            value = self._float(*arguments[0])
            b, zero = self.builder, self._constant(FLOAT, 0.0)
            negative = b.select(b.fcmp_ordered("<", value, zero), self._constant(FLOAT, -1.0), zero)
            return FLOAT, b.select(b.fcmp_ordered(">", value, zero), self._constant(FLOAT, 1.0), negative)
        raise Unsupported(f"the call `{ast.unparse(node)}`")

    # ---- helpers

    def _arity(self, node, count: int) -> None:
        if len(node.args) != count:
            raise Unsupported(f"`{ast.unparse(node)}` takes {count} argument(s)")

    def _call(self, declare, arguments):
        if self.builder is None:
            return None
        return self.builder.call(declare(), [self._float(k, v) for k, v in arguments])

    def _joined(self, kinds: set, node) -> str:
        if kinds == {BOOL}:
            return BOOL
        if BOOL in kinds:
            raise Unsupported(f"`{ast.unparse(node)}` mixes bool and number")
        if kinds == {INT}:
            raise Unsupported(f"`{ast.unparse(node)}` is an int")
        return FLOAT

    def _float(self, kind: str, value):
        if kind == INT:
            return self.ir.Constant(self.double, float(value))  # = sitofp of the constant, round to nearest
        return value

    def _constant(self, kind: str, value):
        if self.builder is None:
            return None
        return self.ir.Constant(self.i1 if kind == BOOL else self.double, value)

    def _truth(self, kind: str, value):
        if kind == BOOL:
            return value
        if kind == INT:
            raise Unsupported("the truth of an int")
        if self.builder is None:
            return None
        return self.builder.fcmp_unordered("!=", value, self._constant(FLOAT, 0.0))

    def _intrinsic(self, name: str, count: int):
        module = self.llvm_function.module
        return module.declare_intrinsic(name, [self.double])

    def _libm(self, name: str, count: int):
        module = self.llvm_function.module
        function = module.globals.get(name)
        if function is None:
            kind = self.ir.FunctionType(self.double, [self.double] * count)
            function = self.ir.Function(module, kind, name=name)
            function.attributes.add("readonly")
            function.attributes.add("nounwind")
        return function

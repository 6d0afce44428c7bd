"""A straight-line kernel's Python source as LLVM IR, with numba's semantics and no numba typing.

A generated kernel (``rhs``, ``observe`` ...) is mostly thousands of float operations
in the calling convention of :mod:`mechc.codegen.kernel_abi`. numba spends about 1 ms of
CPU per operation typing and lowering it; :func:`translate` writes the same operations,
in the order of the source, as LLVM IR directly, which numba's own code generator then
optimises and compiles (:mod:`mechc.codegen.object_cache`).

The subset (anything else raises :class:`Unsupported`, and the kernel stays a numba
cfunc; the decision depends on the source only):

* statements: ``name = e``, ``name op= e``, ``ptr[k] = e`` (k a non-negative int
  literal, ptr an argument after ``t``), ``if e: ... else: ...``, ``return <int literal>``,
  docstrings and ``pass``; every path ends in ``return``;
* expressions of type float64, int64 (literals only) or bool: literals, locals, ``t``,
  ``ptr[k]``; ``+ - * /`` and ``**`` of floats; unary ``-``, ``+``, ``not``; one comparison;
  ``a if c else b``; ``math.<f>``, ``abs``, ``max``, ``min`` and the module's ``_sign``.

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
* ``a if c else b`` evaluates only the branch taken (branches and a phi, as numba does);
* locals live in ``alloca`` slots of the entry block, as in numba's lowering, and LLVM's
  passes turn them into registers.
"""

from __future__ import annotations

import ast

from .solve_helpers import SIGN_FUNCTION

FLOAT, INT, BOOL = "float64", "int64", "bool"
# Calls of ``math`` lowered to LLVM intrinsics, and to libm functions (mathimpl.py).
_INTRINSICS = {"sin": "llvm.sin", "cos": "llvm.cos", "exp": "llvm.exp", "log": "llvm.log", "fabs": "llvm.fabs"}
_LIBM = {name: name for name in ("sqrt", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "log1p", "expm1")}
_ORDERED = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "=="}
_ARITHMETIC = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)


class Unsupported(Exception):
    """The kernel uses a construct outside the subset (the message says which); numba compiles it."""


def translate(function: ast.FunctionDef, symbol: str, *, helpers: dict[str, ast.FunctionDef] | None = None) -> str:
    """LLVM IR text of ``function`` as ``i64 @symbol(double t, double* ...)``; ``Unsupported`` outside the subset."""
    from llvmlite import ir

    return str(Translator(function, helpers or {}, ir).module(symbol))


def check(function: ast.FunctionDef, *, helpers: dict[str, ast.FunctionDef] | None = None) -> None:
    """Raise ``Unsupported`` exactly when :func:`translate` would, without building IR (no llvmlite)."""
    Translator(function, helpers or {}, None).check()


class Translator:
    """One pass over the statements; with ``ir`` None it only infers types and checks the subset."""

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

    # ---- entry points

    def check(self) -> None:
        if not self._block(self.function.body):
            raise Unsupported("a path of the kernel does not end in `return`")

    def module(self, symbol: str):
        ir = self.ir
        module = ir.Module(name=symbol)
        self.double, self.i64, self.i1 = ir.DoubleType(), ir.IntType(64), ir.IntType(1)
        pointer = self.double.as_pointer()
        kind = ir.FunctionType(self.i64, [self.double] + [pointer] * len(self.pointers))
        self.llvm_function = ir.Function(module, kind, name=symbol)
        self.arguments = list(self.llvm_function.args)
        self.entry = self.llvm_function.append_basic_block("entry")
        body = self.llvm_function.append_basic_block("body")
        self.builder = ir.IRBuilder(body)
        self.check()
        ir.IRBuilder(self.entry).branch(body)
        return module

    # ---- statements

    def _block(self, statements: list) -> bool:
        """Lower ``statements``; whether the block ended in a return."""
        for index, statement in enumerate(statements):
            if self._statement(statement):
                if index != len(statements) - 1:
                    raise Unsupported("statements after `return`")
                return True
        return False

    def _statement(self, node) -> bool:
        if isinstance(node, ast.Return):
            if not (isinstance(node.value, ast.Constant) and type(node.value.value) is int):
                raise Unsupported("`return` of anything but an int literal")
            if self.builder is not None:
                self.builder.ret(self.ir.Constant(self.i64, node.value.value))
            return True
        if isinstance(node, ast.Assign):
            if len(node.targets) != 1:
                raise Unsupported("chained assignment")
            self._assign(node.targets[0], node.value)
            return False
        if isinstance(node, ast.AugAssign):
            if not isinstance(node.target, ast.Name) or not isinstance(node.op, _ARITHMETIC):
                raise Unsupported(f"augmented assignment `{ast.unparse(node)}`")
            binary = ast.BinOp(left=ast.Name(id=node.target.id, ctx=ast.Load()), op=node.op, right=node.value)
            self._assign(node.target, binary)
            return False
        if isinstance(node, ast.If):
            return self._if(node)
        if isinstance(node, ast.Pass) or (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)
                                          and isinstance(node.value.value, str)):  # fmt: skip
            return False
        raise Unsupported(f"the statement `{ast.unparse(node).splitlines()[0]}`")

    def _assign(self, target, value) -> None:
        if isinstance(target, ast.Name):
            if target.id == self.time or target.id in self.pointers:
                raise Unsupported(f"assignment to the argument `{target.id}`")
            kind, result = self._expression(value)
            if kind == INT:
                raise Unsupported(f"an int local `{target.id}`")
            known = self.types.setdefault(target.id, kind)
            if known != kind:
                raise Unsupported(f"`{target.id}` holds both {known} and {kind}")
            if self.builder is not None:
                slot = self.slots.get(target.id)
                if slot is None:
                    slot = self.slots[target.id] = self._alloca(kind, target.id)
                self.builder.store(result, slot)
            return
        pointer = self._element(target)
        kind, result = self._expression(value)
        if kind == BOOL:
            raise Unsupported("a bool stored into a float64 buffer")
        if self.builder is not None:
            self.builder.store(self._float(kind, result), pointer)

    def _if(self, node: ast.If) -> bool:
        kind, condition = self._expression(node.test)
        if self.builder is None:
            returned = self._block(node.body)
            return self._block(node.orelse) and returned if node.orelse else False
        condition = self._truth(kind, condition)
        if not node.orelse:
            with self.builder.if_then(condition):
                self._block(node.body)
            return False
        with self.builder.if_else(condition) as (then, otherwise):
            with then:
                returned = self._block(node.body)
            with otherwise:
                returned = self._block(node.orelse) and returned
        if returned:  # both branches returned: the merge block is unreachable
            self.builder.unreachable()
        return returned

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
        if not isinstance(node.op, _ARITHMETIC):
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

    def _alloca(self, kind: str, name: str):
        b = self.ir.IRBuilder(self.entry)
        return b.alloca(self.i1 if kind == BOOL else self.double, name=name)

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
